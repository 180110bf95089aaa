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
  z_.resize(n_);
  y_.resize(n_);
}

void StepwisePolicy::sample(Rng& rng, Eigen::Ref<Eigen::MatrixXd> eps) const {
  checkSize("StepwisePolicy::sample rows", n_, eps.rows());
  checkSize("StepwisePolicy::sample cols", steps_, eps.cols());
  for (int k = 0; k < steps_; ++k) {
    for (int i = 0; i < n_; ++i) z_[i] = rng.normal();
    eps.col(k).noalias() = chol_[k] * z_;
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
  for (int k = 0; k < steps_; ++k) {
    y_.noalias() = inv_[k] * eps.col(k);
    out.noalias() += (w * h_.col(k)) * y_.transpose();
    w *= discount;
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
