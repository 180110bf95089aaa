#include "imitate/adapt/parameter_exploration.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

#include "imitate/core/error.hpp"

namespace imitate {

const OptionTable<ExplorationOptions>& explorationOptionTable() {
  static const OptionTable<ExplorationOptions> table = [] {
    OptionTable<ExplorationOptions> t("exploration");
    t.real("exploration", &ExplorationOptions::exploration, OptionRange::above(0.0), "",
           "Scale of the GMM's conditional velocity covariances");
    t.flag("isotropic", &ExplorationOptions::isotropic,
           "sigma^2 I instead of the GMM's covariances");
    t.real("sigma", &ExplorationOptions::sigma, OptionRange::above(0.0), "rad/s",
           "Isotropic exploration std");
    return t;
  }();
  return table;
}

bool ExplorationOptions::isValid(std::string* error) const {
  return explorationOptionTable().validate(*this, error);
}

bool ExplorationOptions::set(const std::string& key, const std::string& value) {
  if (!explorationOptionTable().has(key)) return false;
  explorationOptionTable().set(*this, key, value);
  return true;
}

void ExplorationOptions::addTo(std::map<std::string, std::string>& out) const {
  for (const auto& [k, v] : explorationOptionTable().toMap(*this)) out[k] = v;
}

Eigen::MatrixXd parameterCovariance(const Problem& problem, const ExplorationOptions& options) {
  std::string why;
  if (!options.isValid(&why)) throw InputError(why);
  const int n = problem.dim(), K = problem.components(), P = problem.parameterCount();
  if (options.isotropic) return Eigen::MatrixXd::Identity(P, P) * (options.sigma * options.sigma);
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(P, P);
  const double s2 = options.exploration * options.exploration;
  for (int k = 0; k < K; ++k) cov.block(k * n, k * n, n, n) = s2 * problem.explorationCovariance(k);
  return cov;
}

GaussianSampler::GaussianSampler(const Eigen::MatrixXd& covariance) : cov_(covariance) {
  if (cov_.rows() != cov_.cols() || cov_.rows() == 0)
    throw std::invalid_argument("GaussianSampler: the covariance must be square and not empty");
  if (!cov_.allFinite()) throw std::invalid_argument("GaussianSampler: non-finite covariance");
  const double scale = std::max(cov_.cwiseAbs().maxCoeff(), 1e-300);
  if ((cov_ - cov_.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale)
    throw std::invalid_argument("GaussianSampler: the covariance is not symmetric");
  cov_ = 0.5 * (cov_ + cov_.transpose());
  Eigen::LLT<Eigen::MatrixXd> llt(cov_);
  if (llt.info() == Eigen::Success) {
    factor_ = llt.matrixL();
  } else {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(cov_);
    if (es.info() != Eigen::Success)
      throw std::invalid_argument("GaussianSampler: eigen decomposition failed");
    factor_ = es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  }
}

void GaussianSampler::sample(Rng& rng, Eigen::Ref<Eigen::VectorXd> out) const {
  Eigen::VectorXd z(cov_.rows());
  sample(rng, out, z);
}

void GaussianSampler::sample(Rng& rng, Eigen::Ref<Eigen::VectorXd> out,
                             Eigen::Ref<Eigen::VectorXd> z) const {
  checkSize("GaussianSampler::sample z", cov_.rows(), z.size());
  for (Eigen::Index i = 0; i < z.size(); ++i) z[i] = rng.normal();
  out.noalias() = factor_ * z;
}

}  // namespace imitate
