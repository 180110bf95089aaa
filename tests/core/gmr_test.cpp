// Tests of Gaussian mixture regression (paper eq. 5-7) against a slow direct evaluation written
// here with plain loops, against the analytic one-component case, and of GmrTable's linearity in
// the velocity means.
#include "imitate/core/gmr.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "imitate/core/random.hpp"

namespace imitate {
namespace {

// ---- The direct evaluation: eq. 5-7 from the components, plain loops, its own 1-D pdf. ----

double normalPdf(double t, double mu, double var) {
  return std::exp(-0.5 * (t - mu) * (t - mu) / var) / std::sqrt(2.0 * M_PI * var);
}

struct Direct {
  std::vector<double> h;                 // K
  std::vector<double> mean;              // n
  std::vector<std::vector<double>> cov;  // n x n
};

// `vmeans` (K x n) replaces the components' velocity means when given.
Direct directGmr(const Gmm& gmm, double t, GmrVariance variance,
                 const Eigen::MatrixXd* vmeans = nullptr) {
  const int K = gmm.size(), n = gmm.dim() - 1;
  Direct r;
  r.h.assign(K, 0.0);
  r.mean.assign(n, 0.0);
  r.cov.assign(n, std::vector<double>(n, 0.0));
  double total = 0.0;
  for (int k = 0; k < K; ++k) {
    const auto& c = gmm.component(k);
    r.h[k] = c.prior * normalPdf(t, c.mean[0], c.covariance(0, 0));  // eq. 6, numerator
    total += r.h[k];
  }
  for (int k = 0; k < K; ++k) r.h[k] /= total;
  std::vector<std::vector<double>> mk(K, std::vector<double>(n));
  for (int k = 0; k < K; ++k) {
    const auto& c = gmm.component(k);
    const double s_tt = c.covariance(0, 0);
    for (int i = 0; i < n; ++i) {
      const double mu_v = vmeans ? (*vmeans)(k, i) : c.mean[1 + i];
      mk[k][i] = mu_v + c.covariance(1 + i, 0) / s_tt * (t - c.mean[0]);  // eq. 5, term k
      r.mean[i] += r.h[k] * mk[k][i];
    }
  }
  for (int k = 0; k < K; ++k) {
    const auto& c = gmm.component(k);
    const double s_tt = c.covariance(0, 0);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double cond =
            c.covariance(1 + i, 1 + j) - c.covariance(1 + i, 0) * c.covariance(0, 1 + j) / s_tt;
        if (variance == GmrVariance::kPaper) {
          r.cov[i][j] += r.h[k] * r.h[k] * cond;  // eq. 7 as printed
        } else {
          r.cov[i][j] += r.h[k] * (cond + mk[k][i] * mk[k][j]);  // law of total variance
        }
      }
  }
  if (variance == GmrVariance::kExact)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) r.cov[i][j] -= r.mean[i] * r.mean[j];
  return r;
}

// A random mixture over [t; v] (dimension 1 + n) with time means spread over [0, 3].
Gmm randomMixture(int K, int n, Rng& rng) {
  std::vector<Gmm::Component> comps(K);
  double total = 0.0;
  for (int k = 0; k < K; ++k) {
    auto& c = comps[k];
    c.prior = 0.1 + rng.uniform();
    total += c.prior;
    c.mean.resize(1 + n);
    c.mean[0] = 3.0 * (k + rng.uniform()) / K;
    for (int i = 0; i < n; ++i) c.mean[1 + i] = 2.0 * rng.normal();
    Eigen::MatrixXd a(1 + n, 1 + n);
    for (int i = 0; i < a.size(); ++i) a(i) = rng.normal();
    a.row(0) *= 0.5;  // time spreads of ~0.5 s
    c.covariance = a * a.transpose() + 0.05 * Eigen::MatrixXd::Identity(1 + n, 1 + n);
  }
  for (auto& c : comps) c.prior /= total;
  return Gmm(comps);
}

double relErr(double a, double b) { return std::abs(a - b) / (1.0 + std::abs(b)); }

TEST(Gmr, MatchesDirectEvaluationOfEq5To7) {
  Rng rng(31);
  int checked = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const int K = 1 + trial % 6, n = 1 + trial % 4;
    const Gmm gmm = randomMixture(K, n, rng);
    const Gmr gmr(gmm);
    ASSERT_EQ(gmr.components(), K);
    ASSERT_EQ(gmr.outputDim(), n);
    for (GmrVariance mode : {GmrVariance::kPaper, GmrVariance::kExact}) {
      for (int s = 0; s < 15; ++s) {
        const double t = rng.uniform(-0.5, 3.5);
        const Direct d = directGmr(gmm, t, mode);
        Eigen::VectorXd h(K), mean(n);
        Eigen::MatrixXd cov(n, n);
        gmr.responsibilities(t, h);
        gmr.evaluate(t, mean, cov, mode);
        for (int k = 0; k < K; ++k) EXPECT_NEAR(h[k], d.h[k], 1e-12) << "trial " << trial;
        for (int i = 0; i < n; ++i) {
          EXPECT_LT(relErr(mean[i], d.mean[i]), 1e-11) << "trial " << trial << " t " << t;
          for (int j = 0; j < n; ++j)
            EXPECT_LT(relErr(cov(i, j), d.cov[i][j]), 1e-10) << "trial " << trial << " t " << t;
        }
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 30 * 2 * 15);
}

TEST(Gmr, OneComponentIsTheAnalyticConditional) {
  Eigen::Vector3d mu(1.0, 0.5, -2.0);
  Eigen::Matrix3d s;
  s << 0.5, 0.2, -0.1,  //
      0.2, 0.8, 0.3,    //
      -0.1, 0.3, 0.6;
  const Gmm gmm(std::vector<Gmm::Component>{{1.0, mu, s}});
  const Gmr gmr(gmm);
  // S_vv - S_vt S_tv / S_tt, written out.
  Eigen::Matrix2d cond;
  cond << 0.8 - 0.2 * 0.2 / 0.5, 0.3 - 0.2 * -0.1 / 0.5,  //
      0.3 - -0.1 * 0.2 / 0.5, 0.6 - 0.1 * 0.1 / 0.5;
  EXPECT_NEAR((gmr.conditionalCovariance(0) - cond).norm(), 0.0, 1e-14);
  EXPECT_NEAR(gmr.velocityMeans()(0, 0), 0.5, 0.0);
  EXPECT_NEAR(gmr.velocityMeans()(0, 1), -2.0, 0.0);
  for (double t : {-3.0, 0.0, 1.0, 2.7, 40.0}) {
    Eigen::VectorXd h(1), mean(2);
    Eigen::MatrixXd cov(2, 2);
    gmr.responsibilities(t, h);
    EXPECT_DOUBLE_EQ(h[0], 1.0);
    const Eigen::Vector2d expected(0.5 + 0.2 / 0.5 * (t - 1.0), -2.0 + -0.1 / 0.5 * (t - 1.0));
    for (GmrVariance mode : {GmrVariance::kPaper, GmrVariance::kExact}) {
      gmr.evaluate(t, mean, cov, mode);
      EXPECT_NEAR((mean - expected).norm(), 0.0, 1e-12) << t;
      // h = 1: eq. 7's h^2 weighting and the exact mixture variance both reduce to it.
      EXPECT_NEAR((cov - cond).norm(), 0.0, 1e-9 * (1 + expected.squaredNorm())) << t;
    }
  }
}

TEST(Gmr, PaperAndExactVarianceDifferOnDisagreeingComponents) {
  // Two components with the same time law but opposite velocities: at their common time the
  // mixture is bimodal; the exact variance includes the spread between the means, eq. 7 does not
  // (and even shrinks the conditional variances by h^2 = 1/4).
  std::vector<Gmm::Component> c(2);
  c[0] = {0.5, Eigen::Vector2d(1.0, 1.0), Eigen::Matrix2d::Identity() * 0.1};
  c[1] = {0.5, Eigen::Vector2d(1.0, -1.0), Eigen::Matrix2d::Identity() * 0.1};
  const Gmr gmr{Gmm(c)};
  Eigen::VectorXd m(1);
  Eigen::MatrixXd paper(1, 1), exact(1, 1);
  gmr.evaluate(1.0, m, paper, GmrVariance::kPaper);
  gmr.evaluate(1.0, m, exact, GmrVariance::kExact);
  EXPECT_NEAR(m[0], 0.0, 1e-15);
  EXPECT_NEAR(paper(0, 0), 2 * 0.25 * 0.1, 1e-15);
  EXPECT_NEAR(exact(0, 0), 0.1 + 1.0, 1e-14);
}

TEST(Gmr, ResponsibilitiesFiniteAndNormalisedFarOutside) {
  Rng rng(32);
  const Gmm gmm = randomMixture(6, 3, rng);
  const Gmr gmr(gmm);
  Eigen::VectorXd h(6), mean(3);
  Eigen::MatrixXd cov(3, 3);
  for (double t : {1e3, -1e3, 1e6}) {
    gmr.responsibilities(t, h);
    EXPECT_TRUE(h.allFinite()) << t;
    EXPECT_NEAR(h.sum(), 1.0, 1e-12) << t;
    EXPECT_GE(h.minCoeff(), 0.0);
    // Far away the component with the widest time spread wins (the direct formula would give 0/0
    // here; compare with the log-domain argmax instead).
    int widest = 0;
    double best = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < 6; ++k) {
      const auto& c = gmm.component(k);
      const double lp = std::log(c.prior) - 0.5 * std::log(c.covariance(0, 0)) -
                        0.5 * (t - c.mean[0]) * (t - c.mean[0]) / c.covariance(0, 0);
      if (lp > best) {
        best = lp;
        widest = k;
      }
    }
    EXPECT_NEAR(h[widest], 1.0, 1e-9) << t;
    for (GmrVariance mode : {GmrVariance::kPaper, GmrVariance::kExact}) {
      gmr.evaluate(t, mean, cov, mode);
      EXPECT_TRUE(mean.allFinite()) << t;
      EXPECT_TRUE(cov.allFinite()) << t;
    }
  }
}

TEST(GmrTable, MatchesEvaluateOnItsGrid) {
  Rng rng(33);
  const Gmm gmm = randomMixture(5, 4, rng);
  const Gmr gmr(gmm);
  const Eigen::VectorXd times = Eigen::VectorXd::LinSpaced(61, -0.5, 3.5);
  for (GmrVariance mode : {GmrVariance::kPaper, GmrVariance::kExact}) {
    const GmrTable tab = gmr.table(times, mode);
    ASSERT_EQ(tab.steps(), 61);
    ASSERT_EQ(tab.outputDim(), 4);
    ASSERT_EQ(tab.components(), 5);
    Eigen::MatrixXd own(4, 61);
    tab.profile(gmr.velocityMeans(), own);
    for (int i = 0; i < 61; ++i) {
      const Direct d = directGmr(gmm, times[i], mode);
      EXPECT_NEAR(tab.h.col(i).sum(), 1.0, 1e-12);
      for (int k = 0; k < 5; ++k) EXPECT_NEAR(tab.h(k, i), d.h[k], 1e-12);
      const auto cov = tab.covariance(i);
      for (int a = 0; a < 4; ++a) {
        EXPECT_LT(relErr(tab.mean(a, i), d.mean[a]), 1e-11);
        EXPECT_LT(relErr(own(a, i), d.mean[a]), 1e-11);  // profile of the model's own means
        for (int b = 0; b < 4; ++b) EXPECT_LT(relErr(cov(a, b), d.cov[a][b]), 1e-10);
      }
    }
  }
}

TEST(GmrTable, ProfileIsLinearInTheVelocityMeans) {
  Rng rng(34);
  for (int trial = 0; trial < 10; ++trial) {
    const int K = 2 + trial % 5, n = 1 + trial % 4;
    const Gmm gmm = randomMixture(K, n, rng);
    const Gmr gmr(gmm);
    const Eigen::VectorXd times = Eigen::VectorXd::LinSpaced(40, 0.0, 3.0);
    const GmrTable tab = gmr.table(times);
    // Modified means, as adaptation produces.
    Eigen::MatrixXd means = gmr.velocityMeans();
    for (int i = 0; i < means.size(); ++i) means(i) += 1.5 * rng.normal();
    Eigen::MatrixXd prof(n, 40);
    tab.profile(means, prof);
    // The reference: a Gmm whose velocity means were replaced, evaluated directly and by Gmr.
    std::vector<Gmm::Component> comps = gmm.components();
    for (int k = 0; k < K; ++k) comps[k].mean.tail(n) = means.row(k).transpose();
    const Gmm moved(comps);
    const Gmr moved_gmr(moved);
    Eigen::VectorXd m(n);
    Eigen::MatrixXd c(n, n);
    for (int i = 0; i < 40; ++i) {
      const Direct d = directGmr(gmm, times[i], GmrVariance::kPaper, &means);
      moved_gmr.evaluate(times[i], m, c);
      for (int a = 0; a < n; ++a) {
        EXPECT_LT(relErr(prof(a, i), d.mean[a]), 1e-11) << "trial " << trial;
        EXPECT_LT(relErr(prof(a, i), m[a]), 1e-11) << "trial " << trial;
      }
    }
    // Linearity proper: profile(a M1 + b M2) = a profile(M1) + b profile(M2) - (a + b - 1) offset.
    const Eigen::MatrixXd m2 = Eigen::MatrixXd::Random(K, n);
    Eigen::MatrixXd p2(n, 40), p12(n, 40);
    tab.profile(m2, p2);
    tab.profile(0.3 * means + 0.7 * m2, p12);
    EXPECT_NEAR((p12 - (0.3 * prof + 0.7 * p2)).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  }
}

TEST(GmrTable, ProfileChecksSizes) {
  Rng rng(35);
  const Gmr gmr(randomMixture(3, 2, rng));
  const GmrTable tab = gmr.table(Eigen::VectorXd::LinSpaced(10, 0, 1));
  Eigen::MatrixXd out(2, 10), bad_out(2, 9);
  EXPECT_THROW(tab.profile(Eigen::MatrixXd::Zero(2, 2), out), std::invalid_argument);
  EXPECT_THROW(tab.profile(Eigen::MatrixXd::Zero(3, 3), out), std::invalid_argument);
  EXPECT_THROW(tab.profile(Eigen::MatrixXd::Zero(3, 2), bad_out), std::invalid_argument);
  EXPECT_NO_THROW(tab.profile(Eigen::MatrixXd::Zero(3, 2), out));
}

TEST(Gmr, RejectsAOneDimensionalMixture) {
  const Gmm g(std::vector<Gmm::Component>{
      {1.0, Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Identity(1, 1)}});
  EXPECT_THROW(Gmr{g}, std::invalid_argument);
}

}  // namespace
}  // namespace imitate
