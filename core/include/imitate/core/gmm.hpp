// Gaussian mixture model over column vectors (paper eq. 1-4), fitted by EM with a deterministic
// initialisation. In imitate the vectors are v = [t; xi_dot]: time first, then velocities.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <string>
#include <vector>

namespace imitate {

/// How EM starts.
enum class GmmInit {
  kTimeSlices,  ///< split the data into K equal slices of dimension 0 (time): the field's default
  kKMeans,      ///< Lloyd's k-means started from the time-slice centres (still deterministic)
};

struct GmmFitOptions {
  int components = 6;                   ///< K, number of Gaussians
  GmmInit init = GmmInit::kTimeSlices;  ///< initialisation
  int max_iterations = 500;             ///< EM iterations at most
  double tolerance = 1e-6;              ///< stop when the log-likelihood per sample gains less
  /// Covariance regulariser: this fraction of each dimension's data variance is added to the
  /// diagonal of every covariance after each M-step (scale-free; 0 disables it).
  double regularization = 1e-4;
  /// Absolute floor added to every covariance diagonal [squared data units], so a dimension with
  /// zero variance in the data still gives invertible covariances.
  double min_variance = 1e-10;
  int kmeans_iterations = 50;  ///< Lloyd iterations for GmmInit::kKMeans
  /// Threads for EM's E- and M-steps (split by component and by sample; >= 1). The fit is bit
  /// for bit the same for any count: every sum keeps its order.
  int threads = 1;

  bool isValid(std::string* error) const;
};

/// What EM did.
struct GmmFitReport {
  int iterations = 0;
  bool converged = false;
  std::vector<double> log_likelihood;  ///< total log-likelihood after each iteration
};

class Gmm {
 public:
  struct Component {
    double prior = 0.0;          ///< pi_k, the weights sum to 1
    Eigen::VectorXd mean;        ///< mu_k, dim D
    Eigen::MatrixXd covariance;  ///< Sigma_k, D x D, symmetric positive definite
  };

  Gmm() = default;
  /// Checks dimensions, priors (positive, summing to 1 within 1e-6, then renormalised) and that
  /// each covariance is symmetric positive definite; throws std::invalid_argument otherwise.
  explicit Gmm(std::vector<Component> components);

  int size() const { return static_cast<int>(components_.size()); }
  int dim() const { return size() ? static_cast<int>(components_[0].mean.size()) : 0; }
  const std::vector<Component>& components() const { return components_; }
  const Component& component(int k) const { return components_[k]; }

  /// log N(x; mu_k, Sigma_k), x of dim D.
  double logGaussian(int k, const Eigen::Ref<const Eigen::VectorXd>& x) const;
  /// log p(x) (eq. 1), computed with log-sum-exp.
  double logDensity(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  /// Sum of log p over the columns of data (D x M).
  double logLikelihood(const Eigen::Ref<const Eigen::MatrixXd>& data) const;
  /// Free parameters: K-1 priors, K*D means, K*D(D+1)/2 covariance entries.
  int freeParameters() const;
  /// Bayesian information criterion -2 log L + p log M (lower is better).
  double bic(const Eigen::Ref<const Eigen::MatrixXd>& data) const;

  /// EM on data (D x M, one sample per column). Throws InputError when the data cannot support
  /// the model (fewer samples than 2 K, a non-finite value, an empty dimension count).
  static Gmm fit(const Eigen::Ref<const Eigen::MatrixXd>& data, const GmmFitOptions& options = {},
                 GmmFitReport* report = nullptr);

 private:
  std::vector<Component> components_;
  std::vector<Eigen::LLT<Eigen::MatrixXd>> chol_;
  std::vector<double> log_norm_;  // log(pi_k) - 0.5 (D log 2 pi + log |Sigma_k|)
};

}  // namespace imitate
