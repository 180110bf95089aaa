// Tests of the Gaussian mixture model and its EM fit: densities against an independent pdf,
// monotone EM, recovery of a known mixture, BIC, and degenerate data.
#include "imitate/core/gmm.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "imitate/core/error.hpp"
#include "imitate/core/random.hpp"

namespace imitate {
namespace {

using ::testing::HasSubstr;

// An independent multivariate normal density: Gaussian elimination for the determinant and the
// quadratic form, no Eigen decompositions.
double directLogPdf(const Eigen::VectorXd& x, const Eigen::VectorXd& mu, const Eigen::MatrixXd& s) {
  const int d = static_cast<int>(x.size());
  std::vector<std::vector<double>> a(d, std::vector<double>(d + 1));
  for (int i = 0; i < d; ++i) {
    for (int j = 0; j < d; ++j) a[i][j] = s(i, j);
    a[i][d] = x[i] - mu[i];
  }
  double logdet = 0.0;
  for (int c = 0; c < d; ++c) {  // SPD: no pivoting needed
    logdet += std::log(a[c][c]);
    for (int r = c + 1; r < d; ++r) {
      const double f = a[r][c] / a[c][c];
      for (int j = c; j <= d; ++j) a[r][j] -= f * a[c][j];
    }
  }
  std::vector<double> z(d);  // back substitution: z = S^-1 (x - mu)
  for (int r = d - 1; r >= 0; --r) {
    double v = a[r][d];
    for (int j = r + 1; j < d; ++j) v -= a[r][j] * z[j];
    z[r] = v / a[r][r];
  }
  double q = 0.0;
  for (int i = 0; i < d; ++i) q += (x[i] - mu[i]) * z[i];
  return -0.5 * (d * std::log(2 * M_PI) + logdet + q);
}

double directLogLikelihood(const std::vector<Gmm::Component>& comps, const Eigen::MatrixXd& data) {
  double ll = 0.0;
  for (int j = 0; j < data.cols(); ++j) {
    double p = 0.0;
    for (const auto& c : comps)
      p += c.prior * std::exp(directLogPdf(data.col(j), c.mean, c.covariance));
    ll += std::log(p);
  }
  return ll;
}

Eigen::MatrixXd spd(const Eigen::MatrixXd& a, double eps) {
  return a * a.transpose() + eps * Eigen::MatrixXd::Identity(a.rows(), a.rows());
}

// The known mixture over [t; v0; v1]: three components separated along dimension 0 (time), as the
// GMM over [t; velocity] is.
std::vector<Gmm::Component> knownMixture() {
  std::vector<Gmm::Component> c(3);
  c[0].prior = 0.2;
  c[0].mean = Eigen::Vector3d(0.0, 0.0, 1.0);
  c[0].covariance = Eigen::Matrix3d{{0.25, 0.05, 0.0}, {0.05, 0.3, -0.1}, {0.0, -0.1, 0.2}};
  c[1].prior = 0.5;
  c[1].mean = Eigen::Vector3d(3.0, 2.0, -1.0);
  c[1].covariance = Eigen::Matrix3d{{0.4, -0.2, 0.1}, {-0.2, 0.5, 0.0}, {0.1, 0.0, 0.3}};
  c[2].prior = 0.3;
  c[2].mean = Eigen::Vector3d(6.0, -1.0, 0.5);
  c[2].covariance = Eigen::Matrix3d{{0.3, 0.0, 0.15}, {0.0, 0.2, 0.05}, {0.15, 0.05, 0.6}};
  return c;
}

Eigen::MatrixXd sample(const std::vector<Gmm::Component>& comps, int m, std::uint64_t seed) {
  Rng rng(seed);
  const int d = static_cast<int>(comps[0].mean.size());
  Eigen::MatrixXd data(d, m);
  for (int j = 0; j < m; ++j) {
    const double u = rng.uniform();
    size_t k = 0;
    double acc = comps[0].prior;
    while (k + 1 < comps.size() && u >= acc) acc += comps[++k].prior;
    Eigen::VectorXd z(d);
    for (int i = 0; i < d; ++i) z[i] = rng.normal();
    const Eigen::MatrixXd L = comps[k].covariance.llt().matrixL();
    data.col(j) = comps[k].mean + L * z;
  }
  return data;
}

std::vector<Gmm::Component> sortedByTime(const Gmm& g) {
  std::vector<Gmm::Component> c = g.components();
  std::sort(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.mean[0] < b.mean[0]; });
  return c;
}

TEST(Gmm, DensitiesMatchAnIndependentPdf) {
  Rng rng(1);
  for (int trial = 0; trial < 5; ++trial) {
    const int d = 1 + trial, K = 1 + trial % 3;
    std::vector<Gmm::Component> comps(K);
    double total = 0;
    for (auto& c : comps) {
      c.prior = 0.2 + rng.uniform();
      total += c.prior;
      c.mean = Eigen::VectorXd::Random(d);
      Eigen::MatrixXd a(d, d);
      for (int i = 0; i < d * d; ++i) a(i) = rng.normal();
      c.covariance = spd(a, 0.1);
    }
    for (auto& c : comps) c.prior /= total;
    const Gmm g(comps);
    ASSERT_EQ(g.size(), K);
    ASSERT_EQ(g.dim(), d);
    Eigen::MatrixXd pts(d, 20);
    for (int i = 0; i < pts.size(); ++i) pts(i) = 2 * rng.normal();
    for (int j = 0; j < pts.cols(); ++j) {
      double p = 0;
      for (int k = 0; k < K; ++k) {
        const double lg = directLogPdf(pts.col(j), comps[k].mean, comps[k].covariance);
        EXPECT_NEAR(g.logGaussian(k, pts.col(j)), lg, 1e-10 * (1 + std::abs(lg)));
        p += comps[k].prior * std::exp(lg);
      }
      EXPECT_NEAR(g.logDensity(pts.col(j)), std::log(p), 1e-10 * (1 + std::abs(std::log(p))));
    }
    EXPECT_NEAR(g.logLikelihood(pts), directLogLikelihood(comps, pts), 1e-9);
  }
}

TEST(Gmm, LogDensityStaysFiniteFarAway) {
  std::vector<Gmm::Component> c(2);
  c[0] = {0.5, Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity() * 1e-4};
  c[1] = {0.5, Eigen::Vector2d(1, 0), Eigen::Matrix2d::Identity() * 1e-4};
  const Gmm g(c);
  const double lp = g.logDensity(Eigen::Vector2d(100, 0));  // exp underflows in both components
  EXPECT_TRUE(std::isfinite(lp));
  EXPECT_NEAR(lp, directLogPdf(Eigen::Vector2d(100, 0), c[1].mean, c[1].covariance) + std::log(0.5),
              1e-6 * std::abs(lp));
}

TEST(Gmm, ConstructorRejectsInvalidComponents) {
  auto good = knownMixture();
  EXPECT_NO_THROW(Gmm{good});
  auto priors = good;
  priors[0].prior = 0.3;  // sums to 1.1
  EXPECT_THROW(Gmm{priors}, std::invalid_argument);
  auto npd = good;
  npd[1].covariance(0, 0) = -1.0;
  EXPECT_THROW(Gmm{npd}, std::invalid_argument);
  auto asym = good;
  asym[2].covariance(0, 1) += 0.1;
  EXPECT_THROW(Gmm{asym}, std::invalid_argument);
  auto dims = good;
  dims[1].mean = Eigen::Vector2d(0, 0);
  EXPECT_THROW(Gmm{dims}, std::invalid_argument);
  EXPECT_THROW(Gmm{std::vector<Gmm::Component>{}}, std::invalid_argument);
}

// The constructor accepts covariances symmetric within 1e-9 (relative) and symmetrises them.
//
// EXPECTED TO FAIL with core as of this writing: core/src/gmm.cpp:57,
// `c.covariance = 0.5 * (c.covariance + c.covariance.transpose());`, reads the transpose of the
// matrix it is overwriting (Eigen aliasing): in column-major order the lower entry becomes the
// mean and the upper one then 3/4 a_ij + 1/4 a_ji, so an asymmetry of e shrinks to e/4 but stays.
// EM's covariances carry ulp-level asymmetries, so the stored model is not symmetric and a JSON
// save/load round trip is not bit-exact. Fix: `.eval()` the right-hand side (or use a temporary).
TEST(Gmm, ConstructorSymmetrisesCovariances) {
  Eigen::Matrix3d c;
  c << 1.0, 0.2, 0.1,         //
      0.2 + 4e-10, 1.0, 0.3,  //
      0.1, 0.3 - 4e-10, 1.0;
  const Gmm g(std::vector<Gmm::Component>{{1.0, Eigen::Vector3d::Zero(), c}});
  const Eigen::MatrixXd& s = g.component(0).covariance;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(s(i, j), s(j, i)) << i << "," << j;
      EXPECT_NEAR(s(i, j), 0.5 * (c(i, j) + c(j, i)), 1e-16) << i << "," << j;
    }
}

TEST(GmmFit, OptionsDefaultsAreValidAndChecked) {
  std::string why;
  EXPECT_TRUE(GmmFitOptions{}.isValid(&why)) << why;
  GmmFitOptions bad;
  bad.components = 0;
  EXPECT_FALSE(bad.isValid(&why));
  EXPECT_THAT(why, HasSubstr("components"));
  EXPECT_THROW(Gmm::fit(Eigen::MatrixXd::Random(2, 50), bad), std::invalid_argument);
}

TEST(GmmFit, OneComponentIsTheSampleMomentsPlusTheRegulariser) {
  const Eigen::MatrixXd data = sample(knownMixture(), 500, 3);
  GmmFitOptions opt;
  opt.components = 1;
  opt.regularization = 1e-2;
  opt.min_variance = 1e-3;
  const Gmm g = Gmm::fit(data, opt);
  const int m = static_cast<int>(data.cols());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int j = 0; j < m; ++j) mean += data.col(j);
  mean /= m;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int j = 0; j < m; ++j) cov += (data.col(j) - mean) * (data.col(j) - mean).transpose();
  cov /= m;  // maximum likelihood (biased) covariance
  const Eigen::Vector3d var = cov.diagonal();
  cov.diagonal() += opt.regularization * var + Eigen::Vector3d::Constant(opt.min_variance);
  EXPECT_NEAR(g.component(0).prior, 1.0, 1e-12);
  EXPECT_NEAR((g.component(0).mean - mean).norm(), 0.0, 1e-10);
  EXPECT_NEAR((g.component(0).covariance - cov).norm(), 0.0, 1e-10);
}

TEST(GmmFit, LogLikelihoodNeverDecreases) {
  const Eigen::MatrixXd data = sample(knownMixture(), 2000, 4);
  for (int K : {3, 5}) {
    for (GmmInit init : {GmmInit::kTimeSlices, GmmInit::kKMeans}) {
      GmmFitOptions opt;
      opt.components = K;
      opt.init = init;
      opt.regularization = 0.0;  // plain EM, whose log-likelihood is monotone
      opt.min_variance = 1e-12;
      opt.tolerance = 0.0;
      opt.max_iterations = 150;
      GmmFitReport rep;
      const Gmm g = Gmm::fit(data, opt, &rep);
      ASSERT_GE(rep.log_likelihood.size(), 5u) << "K " << K;
      EXPECT_EQ(rep.iterations, static_cast<int>(rep.log_likelihood.size()));
      for (size_t i = 1; i < rep.log_likelihood.size(); ++i) {
        const double a = rep.log_likelihood[i - 1], b = rep.log_likelihood[i];
        EXPECT_GE(b, a - 1e-9 * std::abs(a)) << "K " << K << " iteration " << i;
      }
      // The last recorded value is the log-likelihood of the returned model, or of the one before
      // its final M-step when EM stopped at max_iterations: the returned model is at least as good.
      EXPECT_GE(g.logLikelihood(data),
                rep.log_likelihood.back() - 1e-9 * std::abs(rep.log_likelihood.back()));
    }
  }
}

void expectRecovered(const Gmm& g, const std::vector<Gmm::Component>& truth, int m) {
  ASSERT_EQ(g.size(), static_cast<int>(truth.size()));
  const auto got = sortedByTime(g);
  for (size_t k = 0; k < truth.size(); ++k) {
    // Priors: the standard error sqrt(p (1 - p) / M) is at most 0.007 at M = 5000; 0.03 is > 4 of
    // them.
    EXPECT_NEAR(got[k].prior, truth[k].prior, 0.03) << "component " << k;
    // Means: 5 standard errors sqrt(S_ii / (pi_k M)) of the sample mean of each component.
    for (int i = 0; i < 3; ++i) {
      const double se = std::sqrt(truth[k].covariance(i, i) / (truth[k].prior * m));
      EXPECT_NEAR(got[k].mean[i], truth[k].mean[i], 5 * se) << "component " << k << " dim " << i;
    }
    // Covariances: entries within 0.1 (relative standard errors ~ sqrt(2 / N_k) <= 4.5%).
    EXPECT_LT((got[k].covariance - truth[k].covariance).cwiseAbs().maxCoeff(), 0.1)
        << "component " << k << "\n"
        << got[k].covariance;
  }
}

TEST(GmmFit, RecoversAKnownMixtureWithTimeSlices) {
  const auto truth = knownMixture();
  const int m = 5000;
  const Eigen::MatrixXd data = sample(truth, m, 5);
  GmmFitOptions opt;
  opt.components = 3;
  GmmFitReport rep;
  const Gmm g = Gmm::fit(data, opt, &rep);
  EXPECT_TRUE(rep.converged);
  expectRecovered(g, truth, m);
  // The fit is at least as likely as the truth on its own training data (up to EM's tolerance).
  EXPECT_GT(g.logLikelihood(data), directLogLikelihood(truth, data) - 1e-3 * m);
}

TEST(GmmFit, RecoversAKnownMixtureWithKMeans) {
  const auto truth = knownMixture();
  const int m = 5000;
  const Eigen::MatrixXd data = sample(truth, m, 6);
  GmmFitOptions opt;
  opt.components = 3;
  opt.init = GmmInit::kKMeans;
  const Gmm g = Gmm::fit(data, opt);
  expectRecovered(g, truth, m);
}

TEST(GmmFit, IsDeterministic) {
  const Eigen::MatrixXd data = sample(knownMixture(), 1000, 8);
  GmmFitOptions opt;
  opt.components = 4;
  const Gmm a = Gmm::fit(data, opt), b = Gmm::fit(data, opt);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(a.component(k).prior, b.component(k).prior);
    EXPECT_EQ(a.component(k).mean, b.component(k).mean);
    EXPECT_EQ(a.component(k).covariance, b.component(k).covariance);
  }
}

// The threaded EM is the one-thread EM bit for bit: every iteration's log-likelihood and the
// final parameters, for thread counts that do and do not divide K and the sample blocks, with
// both initialisations (the sample count, 1,000, is not a multiple of the 64-sample block).
TEST(GmmFit, ThreadsGiveTheSameFitBitForBit) {
  const Eigen::MatrixXd data = sample(knownMixture(), 1000, 9);
  for (const GmmInit init : {GmmInit::kTimeSlices, GmmInit::kKMeans}) {
    GmmFitOptions opt;
    opt.components = 5;
    opt.init = init;
    GmmFitReport one_rep;
    const Gmm one = Gmm::fit(data, opt, &one_rep);
    for (const int threads : {2, 3, 8}) {
      opt.threads = threads;
      GmmFitReport rep;
      const Gmm g = Gmm::fit(data, opt, &rep);
      EXPECT_EQ(rep.iterations, one_rep.iterations) << threads;
      EXPECT_EQ(rep.log_likelihood, one_rep.log_likelihood) << threads;
      for (int k = 0; k < 5; ++k) {
        EXPECT_EQ(g.component(k).prior, one.component(k).prior) << threads << " " << k;
        EXPECT_EQ(g.component(k).mean, one.component(k).mean) << threads << " " << k;
        EXPECT_EQ(g.component(k).covariance, one.component(k).covariance) << threads << " " << k;
      }
    }
  }
  GmmFitOptions bad;
  bad.threads = 0;
  std::string why;
  EXPECT_FALSE(bad.isValid(&why));
  EXPECT_THAT(why, HasSubstr("threads"));
}

TEST(Gmm, BicIsMinusTwoLogLikelihoodPlusParametersTimesLogM) {
  const auto truth = knownMixture();
  const Eigen::MatrixXd data = sample(truth, 700, 9);
  const Gmm g(truth);
  // K = 3, D = 3: 2 free priors, 9 mean entries, 3 * 6 covariance entries.
  const int p = 2 + 9 + 18;
  EXPECT_EQ(g.freeParameters(), p);
  const double ll = directLogLikelihood(truth, data);
  EXPECT_NEAR(g.bic(data), -2.0 * ll + p * std::log(700.0), 1e-8 * std::abs(ll));
  // BIC prefers the true K on data from it.
  GmmFitOptions opt;
  double best = std::numeric_limits<double>::infinity();
  int best_k = 0;
  const Eigen::MatrixXd big = sample(truth, 3000, 10);
  for (int K = 1; K <= 5; ++K) {
    opt.components = K;
    const double b = Gmm::fit(big, opt).bic(big);
    if (b < best) {
      best = b;
      best_k = K;
    }
  }
  EXPECT_EQ(best_k, 3);
}

TEST(GmmFit, TooFewSamplesThrowInputError) {
  GmmFitOptions opt;
  opt.components = 5;
  const Eigen::MatrixXd data = Eigen::MatrixXd::Random(2, 9);  // 9 < 2 K
  try {
    Gmm::fit(data, opt);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("9 samples"));
  }
  EXPECT_THROW(Gmm::fit(Eigen::MatrixXd::Zero(0, 20), opt), InputError);
}

TEST(GmmFit, NonFiniteSampleThrowsInputErrorNamingIt) {
  Eigen::MatrixXd data = sample(knownMixture(), 100, 11);
  data(1, 37) = std::nan("");
  try {
    Gmm::fit(data);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("sample 37"));
  }
  data(1, 37) = 0.0;
  data(2, 12) = -std::numeric_limits<double>::infinity();
  try {
    Gmm::fit(data);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("sample 12"));
  }
}

TEST(GmmFit, ZeroVarianceDimensionGivesFiniteModel) {
  Eigen::MatrixXd data = sample(knownMixture(), 600, 12);
  data.row(2).setConstant(2.5);  // e.g. a joint that never moves
  for (double reg : {0.0, 1e-4}) {
    GmmFitOptions opt;
    opt.components = 3;
    opt.regularization = reg;  // with 0, only min_variance keeps the covariances invertible
    GmmFitReport rep;
    const Gmm g = Gmm::fit(data, opt, &rep);
    for (const auto& c : g.components()) {
      EXPECT_TRUE(std::isfinite(c.prior));
      EXPECT_TRUE(c.mean.allFinite());
      EXPECT_TRUE(c.covariance.allFinite());
      EXPECT_NEAR(c.mean[2], 2.5, 1e-9);
      EXPECT_GE(c.covariance(2, 2), opt.min_variance * 0.999);
    }
    for (double ll : rep.log_likelihood) EXPECT_TRUE(std::isfinite(ll));
    EXPECT_TRUE(std::isfinite(g.logLikelihood(data)));
  }
  // Without any floor a zero-variance dimension cannot be fitted: a clear error, not NaN.
  GmmFitOptions none;
  none.regularization = 0.0;
  none.min_variance = 0.0;
  EXPECT_THROW(Gmm::fit(data, none), InputError);
}

}  // namespace
}  // namespace imitate
