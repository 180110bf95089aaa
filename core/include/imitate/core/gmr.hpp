// Gaussian mixture regression (paper eq. 5-7): the velocity profile conditioned on time.
//
// Only the velocity part of the means is ever adapted, so the responsibilities h_k(t) and the
// regression offsets do not change; GmrTable precomputes them on a time grid, and the profile
// for any set of velocity means is then one small matrix product.
#pragma once

#include <Eigen/Core>

#include "imitate/core/gmm.hpp"

namespace imitate {

/// Which conditional covariance to report.
enum class GmrVariance {
  kPaper,  ///< eq. 7 as printed: sum_k h_k^2 (S_k,vv - S_k,vt S_k,t^-1 S_k,tv)
  kExact,  ///< the mixture's law of total variance: sum_k h_k (S_k|t + m_k m_k') - m m'
};

/// GMR quantities precomputed on a fixed time grid.
struct GmrTable {
  Eigen::VectorXd times;     ///< N sample times [s]
  Eigen::MatrixXd h;         ///< K x N responsibilities h_k(t) (eq. 6), columns sum to 1
  Eigen::MatrixXd offset;    ///< n x N: sum_k h_k(t) S_k,vt S_k,t^-1 (t - mu_k,t)
  Eigen::MatrixXd mean;      ///< n x N: the profile of the model's own means (eq. 5)
  Eigen::MatrixXd variance;  ///< (n*n) x N: the n x n covariance at each time, column-major

  int steps() const { return static_cast<int>(times.size()); }
  int outputDim() const { return static_cast<int>(offset.rows()); }
  int components() const { return static_cast<int>(h.rows()); }

  /// The profile for velocity means `means` (K x n): out = offset + means' h (n x N).
  /// Allocation-free.
  void profile(const Eigen::Ref<const Eigen::MatrixXd>& means,
               Eigen::Ref<Eigen::MatrixXd> out) const;
  /// The n x n covariance at grid index i.
  Eigen::Map<const Eigen::MatrixXd> covariance(int i) const;
};

class Gmr {
 public:
  /// \param gmm  a mixture over v = [t; xi_dot] (dimension 1 + n, n >= 1): time is dimension 0.
  explicit Gmr(const Gmm& gmm);

  int components() const { return static_cast<int>(prior_.size()); }
  int outputDim() const { return static_cast<int>(mu_v_.cols()); }
  /// K x n velocity means mu_k,v of the model (the parameters adaptation changes).
  const Eigen::MatrixXd& velocityMeans() const { return mu_v_; }
  /// Conditional covariance of component k's velocity given time: S_vv - S_vt S_tv / S_tt.
  const Eigen::MatrixXd& conditionalCovariance(int k) const { return cond_cov_[k]; }

  /// h_k(t) (eq. 6) into h (dim K), with log-sum-exp so far-away times stay finite.
  void responsibilities(double t, Eigen::Ref<Eigen::VectorXd> h) const;
  /// Conditional mean (eq. 5, dim n) and covariance (n x n) at time t for the model's means.
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> mean, Eigen::Ref<Eigen::MatrixXd> cov,
                GmrVariance variance = GmrVariance::kPaper) const;
  /// Precomputes the GMR on `times` (N values, seconds).
  GmrTable table(const Eigen::VectorXd& times, GmrVariance variance = GmrVariance::kPaper) const;

 private:
  Eigen::VectorXd prior_, mu_t_, var_t_;  // K each
  Eigen::MatrixXd mu_v_;                  // K x n
  Eigen::MatrixXd slope_;                 // K x n: S_vt / S_tt
  std::vector<Eigen::MatrixXd> cond_cov_;
};

}  // namespace imitate
