#include "imitate/core/gmm.hpp"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <functional>
#include <limits>
#include <mutex>
#include <thread>

#include "imitate/core/error.hpp"

namespace imitate {

bool GmmFitOptions::isValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (components < 1) return fail("GmmFitOptions.components must be >= 1");
  if (max_iterations < 1) return fail("GmmFitOptions.max_iterations must be >= 1");
  if (!(tolerance >= 0.0)) return fail("GmmFitOptions.tolerance must be >= 0");
  if (!(regularization >= 0.0)) return fail("GmmFitOptions.regularization must be >= 0");
  if (!(min_variance >= 0.0)) return fail("GmmFitOptions.min_variance must be >= 0");
  if (kmeans_iterations < 0) return fail("GmmFitOptions.kmeans_iterations must be >= 0");
  if (threads < 1) return fail("GmmFitOptions.threads must be >= 1");
  return true;
}

namespace {
constexpr double kLog2Pi = 1.8378770664093453;

double logSumExp(const Eigen::Ref<const Eigen::VectorXd>& a) {
  const double m = a.maxCoeff();
  if (!std::isfinite(m)) return m;
  return m + std::log((a.array() - m).exp().sum());
}
// A fixed team of threads for EM's phases: run(count, fn) calls fn(thread, i) for every i in
// [0, count), thread t taking the t-th contiguous share, and returns when all are done. The
// calling thread is thread 0. Each phase's results go to per-index slots, so the split does not
// change a value.
class Team {
 public:
  explicit Team(int threads) : size_(std::max(1, threads)) {
    for (int t = 1; t < size_; ++t) workers_.emplace_back([this, t] { loop(t); });
  }
  ~Team() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      stop_ = true;
      ++generation_;
    }
    start_.notify_all();
    for (auto& w : workers_) w.join();
  }
  Team(const Team&) = delete;
  Team& operator=(const Team&) = delete;
  int size() const { return size_; }

  void run(int count, const std::function<void(int, int)>& fn) {
    if (size_ == 1 || count <= 1) {
      for (int i = 0; i < count; ++i) fn(0, i);
      return;
    }
    {
      std::lock_guard<std::mutex> lock(mu_);
      fn_ = &fn;
      count_ = count;
      pending_ = size_ - 1;
      ++generation_;
    }
    start_.notify_all();
    share(0);
    std::unique_lock<std::mutex> lock(mu_);
    done_.wait(lock, [this] { return pending_ == 0; });
    fn_ = nullptr;
  }

 private:
  void share(int t) {
    const int lo = static_cast<int>(static_cast<long>(count_) * t / size_);
    const int hi = static_cast<int>(static_cast<long>(count_) * (t + 1) / size_);
    for (int i = lo; i < hi; ++i) (*fn_)(t, i);
  }
  void loop(int t) {
    long seen = 0;
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mu_);
        start_.wait(lock, [&] { return generation_ != seen; });
        seen = generation_;
        if (stop_) return;
      }
      share(t);
      bool last;
      {
        std::lock_guard<std::mutex> lock(mu_);
        last = --pending_ == 0;
      }
      if (last) done_.notify_one();
    }
  }

  int size_;
  std::vector<std::thread> workers_;
  std::mutex mu_;
  std::condition_variable start_, done_;
  const std::function<void(int, int)>* fn_ = nullptr;
  int count_ = 0, pending_ = 0;
  long generation_ = 0;
  bool stop_ = false;
};
}  // namespace

Gmm::Gmm(std::vector<Component> components) : components_(std::move(components)) {
  checkArgument(!components_.empty(), "Gmm needs at least one component");
  const int d = static_cast<int>(components_[0].mean.size());
  checkArgument(d >= 1, "Gmm: component means must have dimension >= 1");
  double total = 0.0;
  for (size_t k = 0; k < components_.size(); ++k) {
    const auto& c = components_[k];
    // The component's name is composed only when a check fails.
    const auto who = [k] { return "Gmm component " + std::to_string(k); };
    IMITATE_CHECK_SIZE(who() + " mean", d, c.mean.size());
    IMITATE_CHECK_SIZE(who() + " covariance rows", d, c.covariance.rows());
    IMITATE_CHECK_SIZE(who() + " covariance cols", d, c.covariance.cols());
    IMITATE_CHECK(c.prior > 0.0 && std::isfinite(c.prior), who() + ": prior must be > 0");
    IMITATE_CHECK(c.mean.allFinite() && c.covariance.allFinite(), who() + ": non-finite values");
    IMITATE_CHECK((c.covariance - c.covariance.transpose()).cwiseAbs().maxCoeff() <=
                      1e-9 * (1.0 + c.covariance.cwiseAbs().maxCoeff()),
                  who() + ": covariance is not symmetric");
    total += c.prior;
  }
  checkArgument(std::abs(total - 1.0) < 1e-6, "Gmm: priors must sum to 1");
  for (size_t k = 0; k < components_.size(); ++k) {
    auto& c = components_[k];
    c.prior /= total;
    c.covariance = (0.5 * (c.covariance + c.covariance.transpose())).eval();
    chol_.emplace_back(c.covariance);
    IMITATE_CHECK(chol_.back().info() == Eigen::Success,
                  "Gmm component " + std::to_string(k) + ": covariance is not positive definite");
    const auto& L = chol_.back().matrixL();
    double logdet = 0.0;
    for (int i = 0; i < d; ++i) logdet += 2.0 * std::log(L(i, i));
    log_norm_.push_back(std::log(c.prior) - 0.5 * (d * kLog2Pi + logdet));
  }
}

double Gmm::logGaussian(int k, const Eigen::Ref<const Eigen::VectorXd>& x) const {
  checkSize("Gmm::logGaussian x", dim(), x.size());
  const Eigen::VectorXd z = chol_[k].matrixL().solve(x - components_[k].mean);
  return log_norm_[k] - std::log(components_[k].prior) - 0.5 * z.squaredNorm();
}

double Gmm::logDensity(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  Eigen::VectorXd a(size());
  for (int k = 0; k < size(); ++k) a[k] = std::log(components_[k].prior) + logGaussian(k, x);
  return logSumExp(a);
}

double Gmm::logLikelihood(const Eigen::Ref<const Eigen::MatrixXd>& data) const {
  checkSize("Gmm::logLikelihood data rows", dim(), data.rows());
  double s = 0.0;
  for (int j = 0; j < data.cols(); ++j) s += logDensity(data.col(j));
  return s;
}

int Gmm::freeParameters() const {
  const int d = dim();
  return (size() - 1) + size() * d + size() * d * (d + 1) / 2;
}

double Gmm::bic(const Eigen::Ref<const Eigen::MatrixXd>& data) const {
  return -2.0 * logLikelihood(data) + freeParameters() * std::log(static_cast<double>(data.cols()));
}

Gmm Gmm::fit(const Eigen::Ref<const Eigen::MatrixXd>& data, const GmmFitOptions& options,
             GmmFitReport* report) {
  std::string why;
  if (!options.isValid(&why)) throw std::invalid_argument(why);
  const int d = static_cast<int>(data.rows());
  const int m = static_cast<int>(data.cols());
  const int K = options.components;
  if (d < 1) throw InputError("GMM training data has no dimensions");
  for (int j = 0; j < m; ++j)
    if (!data.col(j).allFinite())
      throw InputError("GMM training data: sample " + std::to_string(j) + " is not finite");
  if (m < 2 * K)
    throw InputError("GMM training data: " + std::to_string(m) + " samples cannot support " +
                     std::to_string(K) + " components (need at least " + std::to_string(2 * K) +
                     ")");

  const Eigen::VectorXd data_mean = data.rowwise().mean();
  const Eigen::VectorXd data_var =
      ((data.colwise() - data_mean).array().square().rowwise().sum() / m).matrix();
  const Eigen::VectorXd reg = (options.regularization * data_var).array() + options.min_variance;
  if (!(reg.minCoeff() > 0.0))
    throw InputError(
        "GMM training data: a dimension has zero variance and no covariance floor is set");

  // Initial assignment: equal slices of dimension 0 (time), as in the field's usual practice.
  std::vector<int> order(m);
  for (int j = 0; j < m; ++j) order[j] = j;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return data(0, a) < data(0, b); });
  Eigen::MatrixXd resp = Eigen::MatrixXd::Zero(K, m);  // responsibilities, K x M
  for (int r = 0; r < m; ++r) {
    const int k = std::min(K - 1, static_cast<int>(static_cast<long>(r) * K / m));
    resp(k, order[r]) = 1.0;
  }
  if (options.init == GmmInit::kKMeans) {
    // Lloyd iterations on data scaled by the per-dimension std, from the slice centres.
    const Eigen::ArrayXd scale = data_var.array().sqrt().max(1e-12);
    Eigen::MatrixXd z = (data.colwise() - data_mean).array().colwise() / scale;
    Eigen::MatrixXd centres = (z * resp.transpose()).array().rowwise() /
                              resp.rowwise().sum().transpose().array().max(1.0);
    std::vector<int> assign(m, -1);
    for (int it = 0; it < options.kmeans_iterations; ++it) {
      bool changed = false;
      for (int j = 0; j < m; ++j) {
        int best = 0;
        double bd = std::numeric_limits<double>::infinity();
        for (int k = 0; k < K; ++k) {
          const double dd = (z.col(j) - centres.col(k)).squaredNorm();
          if (dd < bd) {
            bd = dd;
            best = k;
          }
        }
        if (assign[j] != best) changed = true;
        assign[j] = best;
      }
      Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(d, K);
      Eigen::VectorXd cnt = Eigen::VectorXd::Zero(K);
      for (int j = 0; j < m; ++j) {
        sum.col(assign[j]) += z.col(j);
        cnt[assign[j]] += 1.0;
      }
      for (int k = 0; k < K; ++k)
        if (cnt[k] > 0) centres.col(k) = sum.col(k) / cnt[k];  // empty clusters keep their centre
      if (!changed) break;
    }
    resp.setZero();
    for (int j = 0; j < m; ++j) resp(assign[j], j) = 1.0;
  }

  std::vector<Component> comps(K);
  // Components (E- and M-step) and samples (the normalisation) are split over the team; each
  // thread has its own D x M scratch, reused across iterations (fresh buffers per call cost page
  // faults).
  Team team(std::min(options.threads, std::max(1, std::min(K, m / 64))));
  std::vector<Eigen::MatrixXd> centred(team.size(), Eigen::MatrixXd(d, m));
  std::vector<Eigen::MatrixXd> weighted(team.size(), Eigen::MatrixXd(d, m));
  Eigen::VectorXd nk(K);
  const std::function<void(int, int)> mstep_one = [&](int t, int k) {
    Component& c = comps[k];
    if (nk[k] < 1e-10) {
      // An empty component: restart it on the whole data with a tiny prior rather than NaN.
      c.prior = 1e-6;
      c.mean = data_mean;
      c.covariance = data_var.asDiagonal();
      c.covariance.diagonal() += reg;
      return;
    }
    c.prior = nk[k] / m;
    c.mean = data * resp.row(k).transpose() / nk[k];
    centred[t] = data.colwise() - c.mean;
    weighted[t] = centred[t].array().rowwise() * resp.row(k).array();
    c.covariance.noalias() = weighted[t] * centred[t].transpose();
    c.covariance /= nk[k];
    c.covariance.diagonal() += reg;
  };
  auto mstep = [&]() {
    nk = resp.rowwise().sum();
    team.run(K, mstep_one);
    double total = 0.0;
    for (auto& c : comps) total += c.prior;
    for (auto& c : comps) c.prior /= total;
  };

  mstep();
  GmmFitReport rep;
  Gmm model(comps);
  double prev = -std::numeric_limits<double>::infinity();
  Eigen::MatrixXd logp(K, m);
  Eigen::VectorXd lse(m);
  // E-step with log-sum-exp, batched per component, then each sample's normalisation; the
  // log-likelihood of the current model comes for free. Split by samples: thread t takes the
  // t-th contiguous share of the columns (each column's values do not depend on the split), so
  // the E-step needs no barrier of its own.
  const int shares = team.size();
  const std::function<void(int, int)> estep = [&](int t, int share) {
    const int lo = static_cast<int>(static_cast<long>(m) * share / shares);
    const int hi = static_cast<int>(static_cast<long>(m) * (share + 1) / shares);
    auto cen = centred[t].leftCols(hi - lo);
    for (int k = 0; k < K; ++k) {
      cen = data.middleCols(lo, hi - lo).colwise() - model.components_[k].mean;
      model.chol_[k].matrixL().solveInPlace(cen);
      logp.row(k).segment(lo, hi - lo) =
          (model.log_norm_[k] - 0.5 * cen.colwise().squaredNorm().array()).matrix();
    }
    for (int j = lo; j < hi; ++j) {
      lse[j] = logSumExp(logp.col(j));
      // Clamped so far-away samples give 0-ish weights, not denormals (which slow EM ~10x).
      resp.col(j) = (logp.col(j).array() - lse[j]).max(-700.0).exp();
    }
  };
  for (int it = 0; it < options.max_iterations; ++it) {
    team.run(shares, estep);
    double ll = 0.0;
    for (int j = 0; j < m; ++j) ll += lse[j];  // in sample order, as one thread would
    rep.log_likelihood.push_back(ll);
    rep.iterations = it + 1;
    if (std::isfinite(prev) && (ll - prev) <= options.tolerance * m) {
      rep.converged = true;
      break;
    }
    prev = ll;
    mstep();
    model = Gmm(comps);
  }
  if (report) *report = rep;
  return model;
}

}  // namespace imitate
