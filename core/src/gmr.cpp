#include "imitate/core/gmr.hpp"

#include <cmath>

#include "imitate/core/error.hpp"

namespace imitate {

Gmr::Gmr(const Gmm& gmm) {
  checkArgument(gmm.dim() >= 2, "Gmr needs a mixture over [t; velocities] (dimension >= 2)");
  const int K = gmm.size();
  const int n = gmm.dim() - 1;
  prior_.resize(K);
  mu_t_.resize(K);
  var_t_.resize(K);
  mu_v_.resize(K, n);
  slope_.resize(K, n);
  for (int k = 0; k < K; ++k) {
    const auto& c = gmm.component(k);
    prior_[k] = c.prior;
    mu_t_[k] = c.mean[0];
    var_t_[k] = c.covariance(0, 0);
    mu_v_.row(k) = c.mean.tail(n).transpose();
    const Eigen::VectorXd s_vt = c.covariance.block(1, 0, n, 1);
    slope_.row(k) = (s_vt / var_t_[k]).transpose();
    cond_cov_.push_back(c.covariance.bottomRightCorner(n, n) - s_vt * s_vt.transpose() / var_t_[k]);
  }
}

void Gmr::responsibilities(double t, Eigen::Ref<Eigen::VectorXd> h) const {
  checkSize("Gmr::responsibilities h", components(), h.size());
  double mx = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < components(); ++k) {
    const double d = t - mu_t_[k];
    h[k] = std::log(prior_[k]) - 0.5 * (std::log(2.0 * M_PI * var_t_[k]) + d * d / var_t_[k]);
    mx = std::max(mx, h[k]);
  }
  h = (h.array() - mx).exp();
  h /= h.sum();
}

void Gmr::evaluate(double t, Eigen::Ref<Eigen::VectorXd> mean, Eigen::Ref<Eigen::MatrixXd> cov,
                   GmrVariance variance) const {
  const int n = outputDim();
  checkSize("Gmr::evaluate mean", n, mean.size());
  checkSize("Gmr::evaluate cov rows", n, cov.rows());
  checkSize("Gmr::evaluate cov cols", n, cov.cols());
  Eigen::VectorXd h(components());
  responsibilities(t, h);
  mean.setZero();
  cov.setZero();
  for (int k = 0; k < components(); ++k) {
    const Eigen::VectorXd mk = (mu_v_.row(k) + slope_.row(k) * (t - mu_t_[k])).transpose();
    mean += h[k] * mk;
    if (variance == GmrVariance::kPaper) {
      cov += h[k] * h[k] * cond_cov_[k];
    } else {
      cov += h[k] * (cond_cov_[k] + mk * mk.transpose());
    }
  }
  if (variance == GmrVariance::kExact) cov -= mean * mean.transpose();
}

GmrTable Gmr::table(const Eigen::VectorXd& times, GmrVariance variance) const {
  const int N = static_cast<int>(times.size());
  const int K = components(), n = outputDim();
  GmrTable tab;
  tab.times = times;
  tab.h.resize(K, N);
  tab.offset.resize(n, N);
  tab.mean.resize(n, N);
  tab.variance.resize(n * n, N);
  Eigen::VectorXd h(K), m(n);
  Eigen::MatrixXd c(n, n);
  for (int i = 0; i < N; ++i) {
    responsibilities(times[i], h);
    tab.h.col(i) = h;
    Eigen::VectorXd off = Eigen::VectorXd::Zero(n);
    for (int k = 0; k < K; ++k) off += h[k] * slope_.row(k).transpose() * (times[i] - mu_t_[k]);
    tab.offset.col(i) = off;
    evaluate(times[i], m, c, variance);
    tab.mean.col(i) = m;
    tab.variance.col(i) = Eigen::Map<const Eigen::VectorXd>(c.data(), n * n);
  }
  return tab;
}

void GmrTable::profile(const Eigen::Ref<const Eigen::MatrixXd>& means,
                       Eigen::Ref<Eigen::MatrixXd> out) const {
  checkSize("GmrTable::profile means rows (K)", components(), means.rows());
  checkSize("GmrTable::profile means cols (n)", outputDim(), means.cols());
  checkSize("GmrTable::profile out rows", outputDim(), out.rows());
  checkSize("GmrTable::profile out cols", steps(), out.cols());
  out = offset;
  out.noalias() += means.transpose() * h;
}

Eigen::Map<const Eigen::MatrixXd> GmrTable::covariance(int i) const {
  const int n = outputDim();
  return Eigen::Map<const Eigen::MatrixXd>(variance.col(i).data(), n, n);
}

}  // namespace imitate
