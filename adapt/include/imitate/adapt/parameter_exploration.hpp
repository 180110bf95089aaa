// Exploration in parameter space, shared by the episodic policy-improvement methods (PI^BB,
// PoWER, CMA-ES, xNES): the default covariance of the whole parameter vector (the K x n velocity
// means, row-major) and a seeded Gaussian sampler.
//
// Default covariance: block-diagonal, Gaussian k's n x n block is the GMM's conditional velocity
// covariance of component k (Problem::explorationCovariance(k), the demonstrations' variability)
// times exploration^2 (dimensionless scale). Isotropic variant: sigma^2 I, sigma in rad/s.
//
// ExplorationOptions' table is included by the option tables of these methods.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>

#include "imitate/core/option_schema.hpp"
#include "imitate/core/problem.hpp"
#include "imitate/core/random.hpp"

namespace imitate {

struct ExplorationOptions {
  double exploration = 1.0;  ///< scale of the GMM's conditional covariances (dimensionless, > 0)
  bool isotropic = false;    ///< sigma^2 I instead of the GMM's covariances
  double sigma = 0.1;        ///< isotropic std [rad/s], > 0

  bool isValid(std::string* error) const;
  /// Sets "exploration", "isotropic" or "sigma" from text; returns false for another key,
  /// throws InputError for a bad value.
  bool set(const std::string& key, const std::string& value);
  /// Adds the three keys to `out`.
  void addTo(std::map<std::string, std::string>& out) const;
};

/// The P x P exploration covariance (P = problem.parameterCount()) [(rad/s)^2].
Eigen::MatrixXd parameterCovariance(const Problem& problem, const ExplorationOptions& options);

/// Draws zero-mean Gaussian vectors with a given covariance: x = L z, L L' = covariance (Cholesky;
/// for a covariance that is only positive semi-definite, an eigen factor with clamped eigenvalues).
class GaussianSampler {
 public:
  /// Throws std::invalid_argument for a non-square, non-symmetric or non-finite matrix.
  explicit GaussianSampler(const Eigen::MatrixXd& covariance);
  int dim() const { return static_cast<int>(cov_.rows()); }
  const Eigen::MatrixXd& covariance() const { return cov_; }
  const Eigen::MatrixXd& factor() const { return factor_; }
  /// out (dim) = L z with z ~ N(0, I) drawn from rng (dim normal draws, in order).
  void sample(Rng& rng, Eigen::Ref<Eigen::VectorXd> out) const;
  /// The same draw with the caller's scratch `z` (dim) for the normals: no allocation, for
  /// per-trial loops.
  void sample(Rng& rng, Eigen::Ref<Eigen::VectorXd> out, Eigen::Ref<Eigen::VectorXd> z) const;

 private:
  Eigen::MatrixXd cov_, factor_;
};

/// exploration, isotropic, sigma.
const OptionTable<ExplorationOptions>& explorationOptionTable();

}  // namespace imitate
