#include "imitate/adapt/stepwise_policy.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "imitate/core/error.hpp"

namespace imitate {

bool StepwisePolicyOptions::isValid(std::string* error) const {
  if (!(scale >= 0.0 && std::isfinite(scale))) {
    if (error) *error = "exploration scale must be >= 0";
    return false;
  }
  if (!(variance_floor > 0.0)) {
    if (error) *error = "variance_floor must be > 0";
    return false;
  }
  return true;
}

StepwisePolicy::StepwisePolicy(const Problem& problem, const StepwisePolicyOptions& options)
    : n_(problem.dim()), K_(problem.components()), steps_(problem.steps()) {
  std::string why;
  checkArgument(options.isValid(&why), why);
  const GmrTable& tab = problem.table();
  h_ = tab.h;
  explored_ = 0;
  for (int k = 0; k < steps_; ++k) {
    const double t = tab.times[k];
    const bool explore = !options.explore_until_duration || problem.ds().gamma(t) > 0.0;
    Eigen::MatrixXd c = options.scale * options.scale * Eigen::MatrixXd(tab.covariance(k));
    c = 0.5 * (c + c.transpose());
    c.diagonal().array() += options.variance_floor;
    Eigen::LLT<Eigen::MatrixXd> llt(c);
    if (llt.info() != Eigen::Success) {
      // Not positive definite after the floor: fall back to its diagonal.
      c = Eigen::MatrixXd(c.diagonal().cwiseMax(options.variance_floor).asDiagonal());
      llt.compute(c);
    }
    double logdet = 0.0;
    for (int i = 0; i < n_; ++i) logdet += 2.0 * std::log(llt.matrixL()(i, i));
    explore_.push_back(explore ? 1 : 0);
    if (explore) {
      ++explored_;
      cov_.push_back(c);
      chol_.push_back(llt.matrixL());
      inv_.push_back(llt.solve(Eigen::MatrixXd::Identity(n_, n_)));
      log_norm_.push_back(-0.5 * (n_ * std::log(2.0 * M_PI) + logdet));
    } else {
      cov_.push_back(Eigen::MatrixXd::Zero(n_, n_));
      chol_.push_back(Eigen::MatrixXd::Zero(n_, n_));
      inv_.push_back(Eigen::MatrixXd::Zero(n_, n_));
      log_norm_.push_back(0.0);
    }
  }
  z_.resize(static_cast<Eigen::Index>(n_) * steps_);
  y_.resize(n_);
}

namespace {
// out = m v for a small dense n x n matrix (column-major) and an n-vector: each entry summed over
// the columns in order from 0.0, then added to 0.0, as Eigen's matrix-vector kernel does with
// `noalias() =` (dst zeroed, then dst += 1 * sum), so the values are bit for bit Eigen's (a
// -0.0 sum becomes +0.0 there too); without Eigen's dynamic-size dispatch.
inline void smallMatVec(const Eigen::MatrixXd& m, const double* v, double* out) {
  const Eigen::Index n = m.rows();
  const double* a = m.data();
  for (Eigen::Index i = 0; i < n; ++i) {
    double acc = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) acc += a[j * n + i] * v[j];
    out[i] = 0.0 + acc;
  }
}
}  // namespace

void StepwisePolicy::sample(Rng& rng, Eigen::Ref<Eigen::MatrixXd> eps) const {
  checkSize("StepwisePolicy::sample rows", n_, eps.rows());
  checkSize("StepwisePolicy::sample cols", steps_, eps.cols());
  // Every step draws n normals, explored or not, so that the stream (and every later draw) does
  // not depend on how many steps explore; an unexplored step's are only skipped over (its
  // factor is zero, and Eigen's product of a zero factor was +0.0 in every entry).
  const auto n = static_cast<std::size_t>(n_);
  for (int k = 0; k < steps_;) {
    if (!explore_[k]) {
      rng.skipNormals(n);
      eps.col(k++).setZero();
      continue;
    }
    // A run of explored steps draws its normals in one call (step k's n, then step k + 1's...).
    int end = k;
    while (end < steps_ && explore_[end]) ++end;
    rng.normals(z_.data(), n * static_cast<std::size_t>(end - k));
    for (const double* z = z_.data(); k < end; ++k, z += n_)
      smallMatVec(chol_[k], z, eps.col(k).data());
  }
}

void StepwisePolicy::score(const Eigen::Ref<const Eigen::MatrixXd>& eps, double discount,
                           Eigen::Ref<Eigen::MatrixXd> out) const {
  checkSize("StepwisePolicy::score eps rows", n_, eps.rows());
  checkSize("StepwisePolicy::score eps cols", steps_, eps.cols());
  checkSize("StepwisePolicy::score out rows (K)", K_, out.rows());
  checkSize("StepwisePolicy::score out cols (n)", n_, out.cols());
  out.setZero();
  double w = 1.0;
  for (int k = 0; k < steps_; ++k, w *= discount) {
    // An unexplored step's inverse is zero: its terms are +-0.0, which change no entry (an entry
    // is never -0.0: it starts at +0.0, and a sum is -0.0 only of two -0.0).
    if (!explore_[k]) continue;
    smallMatVec(inv_[k], eps.col(k).data(), y_.data());
    // out += (w h_k) y^T, entry by entry as Eigen's outer product: (w h(c, k)) * y_j added.
    for (int j = 0; j < n_; ++j) {
      const double yj = y_[j];
      for (int c = 0; c < K_; ++c) out(c, j) += (w * h_(c, k)) * yj;
    }
  }
}

double StepwisePolicy::logDensity(const Eigen::Ref<const Eigen::MatrixXd>& eps) const {
  double s = 0.0;
  for (int k = 0; k < steps_; ++k) {
    if (log_norm_[k] == 0.0 && cov_[k].isZero()) continue;
    s += log_norm_[k] - 0.5 * eps.col(k).dot(inv_[k] * eps.col(k));
  }
  return s;
}

}  // namespace imitate
