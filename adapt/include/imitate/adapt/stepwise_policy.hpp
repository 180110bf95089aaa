// The paper's stochastic policy (eq. 12): at every control step the modulation term of the
// command is drawn from N(profile(t), scale^2 S(t)), S(t) the GMR covariance (eq. 7). Only the
// velocity means mu_k are parameters, and the profile is linear in them
// (profile(t) = offset(t) + sum_k h_k(t) mu_k), so the score of Gaussian k's mean is
//   d/d mu_k log rho = h_k(t) (scale^2 S(t))^-1 (drawn - profile(t)).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "imitate/core/problem.hpp"
#include "imitate/core/random.hpp"

namespace imitate {

struct StepwisePolicyOptions {
  double scale = 1.0;  ///< exploration factor multiplying the GMR std (dimensionless)
  /// Explore only while gamma(t) > 0 (t < T): after T the modulation has no effect, and noise
  /// there would only add variance to the gradient estimate.
  bool explore_until_duration = true;
  double variance_floor = 1e-8;  ///< added to S(t)'s diagonal [(rad/s)^2]
  bool isValid(std::string* error) const;
};

class StepwisePolicy {
 public:
  StepwisePolicy(const Problem& problem, const StepwisePolicyOptions& options);

  int dim() const { return n_; }
  int steps() const { return steps_; }
  int components() const { return K_; }
  /// Number of steps that carry exploration.
  int exploredSteps() const { return explored_; }

  /// Draws the exploration eps (n x N) = drawn - profile; zero on unexplored steps.
  void sample(Rng& rng, Eigen::Ref<Eigen::MatrixXd> eps) const;
  /// Score of every Gaussian's mean (K x n): sum_t discount^t h_k(t) C(t)^-1 eps_t.
  void score(const Eigen::Ref<const Eigen::MatrixXd>& eps, double discount,
             Eigen::Ref<Eigen::MatrixXd> out) const;
  /// log rho of eps (sum over explored steps of the Gaussian log-density).
  double logDensity(const Eigen::Ref<const Eigen::MatrixXd>& eps) const;
  /// The policy covariance C(t_k) = scale^2 S(t_k) + floor I.
  const Eigen::MatrixXd& covariance(int k) const { return cov_[k]; }

 private:
  int n_, K_, steps_, explored_;
  Eigen::MatrixXd h_;                  // K x N
  std::vector<Eigen::MatrixXd> cov_;   // C(t_k)
  std::vector<Eigen::MatrixXd> chol_;  // lower Cholesky factor of C(t_k)
  std::vector<Eigen::MatrixXd> inv_;   // C(t_k)^-1
  std::vector<double> log_norm_;       // -0.5 (n log 2 pi + log |C|)
  std::vector<char> explore_;          // step k carries exploration
  mutable Eigen::VectorXd z_, y_;      // scratch (the policy is used by one thread)
};

}  // namespace imitate
