// The episodic natural actor-critic's critic (paper eq. 15-23): least squares over episodes of
//   phi' [v; w] ~ r,  phi = [1; psi],  psi = sum_t discount^t grad log rho_t,
// with sufficient statistics A += phi phi', b += phi r. w estimates the natural gradient of the
// expected return (compatible function approximation), v the value of the start state.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <vector>

namespace imitate {

class EnacCritic {
 public:
  /// \param dim    dimension of psi (and w)
  /// \param ridge  relative Tikhonov term: A + ridge (trace(A) / (dim + 1) + 1e-300) I is solved,
  ///               so a singular A (no exploration) gives w = 0, never NaN
  EnacCritic(int dim, double ridge);

  int dim() const { return dim_; }
  /// Episodes since the last reset (forgetting keeps the count).
  long episodes() const { return episodes_; }
  void add(const Eigen::Ref<const Eigen::VectorXd>& psi, double reward);
  /// Solves for [v; w]; returns false (and w = 0) when there is no episode yet.
  bool solve(Eigen::Ref<Eigen::VectorXd> w, double* v = nullptr);
  /// A, b *= beta (eq. 22-23).
  void forget(double beta);
  void reset();
  const Eigen::MatrixXd& A() const { return A_; }
  const Eigen::VectorXd& b() const { return b_; }

 private:
  int dim_;
  double ridge_;
  long episodes_ = 0;
  Eigen::MatrixXd A_, M_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;  // kept so that solve() reuses its storage per episode
  Eigen::VectorXd b_, phi_, x_;
};

/// The paper's convergence test of w: over a window h, the angle between w_{e+tau} and
/// w_{e-tau} stays under epsilon. Implemented as: each of the last h estimates lies within
/// epsilon (radians) of the estimate h trials before it.
class GradientConvergence {
 public:
  GradientConvergence(int window, double epsilon);
  /// Adds the newest estimate; returns true when the test holds.
  bool push(const Eigen::Ref<const Eigen::VectorXd>& w);
  void reset();
  /// Angle between a and b [rad]; pi/2 when either is (numerically) zero.
  static double angle(const Eigen::Ref<const Eigen::VectorXd>& a,
                      const Eigen::Ref<const Eigen::VectorXd>& b);

 private:
  int window_;
  double epsilon_;
  // The last window + 1 estimates, in a ring whose slots are reused (no allocation per push):
  // next_ is the slot the next push overwrites, which is the oldest once count_ = window + 1.
  std::vector<Eigen::VectorXd> ring_;
  int count_ = 0;
  int next_ = 0;
  int streak_ = 0;
};

}  // namespace imitate
