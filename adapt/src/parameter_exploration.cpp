#include "imitate/adapt/parameter_exploration.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "imitate/core/error.hpp"

namespace imitate {

namespace option_text {
double toDouble(const std::string& key, const std::string& v) {
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(d))
    throw InputError("option '" + key + "': '" + v + "' is not a number");
  return d;
}
bool toBool(const std::string& key, const std::string& v) {
  if (v == "true" || v == "1" || v == "yes" || v == "on") return true;
  if (v == "false" || v == "0" || v == "no" || v == "off") return false;
  throw InputError("option '" + key + "': '" + v + "' is not a boolean (true/false)");
}
int toInt(const std::string& key, const std::string& v, int min_value) {
  const double d = toDouble(key, v);
  if (d != std::floor(d) || d < min_value || d > 1e9)
    throw InputError("option '" + key + "' must be an integer >= " + std::to_string(min_value));
  return static_cast<int>(d);
}
std::string format(double d) {
  std::ostringstream o;
  o.precision(12);
  o << d;
  return o.str();
}
std::string format(bool b) { return b ? "true" : "false"; }
void unknownKey(const std::string& method, const std::string& key,
                const std::map<std::string, std::string>& valid) {
  std::string keys;
  for (const auto& kv : valid) keys += (keys.empty() ? "" : ", ") + kv.first;
  throw InputError("unknown option '" + key + "' for " + method + "; valid: " + keys);
}
}  // namespace option_text

bool ExplorationOptions::isValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (!(exploration > 0.0 && std::isfinite(exploration))) return fail("exploration must be > 0");
  if (!(sigma > 0.0 && std::isfinite(sigma))) return fail("sigma must be > 0");
  return true;
}

bool ExplorationOptions::set(const std::string& key, const std::string& value) {
  if (key == "exploration")
    exploration = option_text::toDouble(key, value);
  else if (key == "isotropic")
    isotropic = option_text::toBool(key, value);
  else if (key == "sigma")
    sigma = option_text::toDouble(key, value);
  else
    return false;
  return true;
}

void ExplorationOptions::addTo(std::map<std::string, std::string>& out) const {
  out["exploration"] = option_text::format(exploration);
  out["isotropic"] = option_text::format(isotropic);
  out["sigma"] = option_text::format(sigma);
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
