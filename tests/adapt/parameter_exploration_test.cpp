// parameter_exploration: the default covariance equals the GMM's conditional velocity covariances
// computed directly from the components, the isotropic variant, the sampler's statistics and
// determinism, the PSD fallback, and the option text helpers.
#include "imitate/adapt/parameter_exploration.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "imitate/core/error.hpp"
#include "support/default_problem.hpp"

namespace imitate {
namespace {

std::shared_ptr<const Problem> sceneProblem() {
  static const std::shared_ptr<const Problem> p = [] {
    test::DefaultProblemSetup s;
    s.start_index = 9;
    return test::defaultProblem(s).problem;
  }();
  return p;
}

TEST(ParameterCovariance, IsBlockDiagonalConditionalCovarianceTimesScaleSquared) {
  const auto p = sceneProblem();
  const int n = p->dim(), K = p->components(), P = p->parameterCount();
  ExplorationOptions o;
  o.exploration = 2.5;
  const Eigen::MatrixXd cov = parameterCovariance(*p, o);
  ASSERT_EQ(cov.rows(), P);
  ASSERT_EQ(cov.cols(), P);
  for (int k = 0; k < K; ++k) {
    const Eigen::MatrixXd& S = p->model().gmm.component(k).covariance;  // over [t; v]
    const Eigen::MatrixXd Svv = S.bottomRightCorner(n, n);
    const Eigen::VectorXd Svt = S.block(1, 0, n, 1);
    const Eigen::MatrixXd cond = Svv - Svt * Svt.transpose() / S(0, 0);
    const Eigen::MatrixXd block = cov.block(k * n, k * n, n, n);
    EXPECT_LT((block - 6.25 * cond).cwiseAbs().maxCoeff(),
              1e-12 * (1.0 + cond.cwiseAbs().maxCoeff()))
        << "component " << k;
    for (int l = 0; l < K; ++l)
      if (l != k) {
        EXPECT_EQ(cov.block(k * n, l * n, n, n).cwiseAbs().maxCoeff(), 0.0);
      }
  }
  o.isotropic = true;
  o.sigma = 0.3;
  EXPECT_EQ(parameterCovariance(*p, o), Eigen::MatrixXd::Identity(P, P) * 0.09);
}

TEST(GaussianSampler, SampleCovarianceMatchesAndSeedsRepeat) {
  const auto p = sceneProblem();
  const Eigen::MatrixXd cov = parameterCovariance(*p, ExplorationOptions{});
  const GaussianSampler sampler(cov);
  EXPECT_LT((sampler.factor() * sampler.factor().transpose() - cov).cwiseAbs().maxCoeff(),
            1e-12 * cov.cwiseAbs().maxCoeff());
  const int P = sampler.dim(), M = 40000;
  Rng rng(7);
  Eigen::MatrixXd x(P, M);
  for (int i = 0; i < M; ++i) sampler.sample(rng, x.col(i));
  const Eigen::VectorXd mean = x.rowwise().mean();
  const Eigen::MatrixXd c = (x.colwise() - mean) * (x.colwise() - mean).transpose() / (M - 1);
  // Standard error of a covariance entry ~ sqrt((S_ii S_jj + S_ij^2) / M).
  for (int i = 0; i < P; ++i) {
    EXPECT_NEAR(mean[i], 0.0, 5.0 * std::sqrt(cov(i, i) / M)) << i;
    for (int j = 0; j < P; ++j) {
      const double se = std::sqrt((cov(i, i) * cov(j, j) + cov(i, j) * cov(i, j)) / M);
      EXPECT_NEAR(c(i, j), cov(i, j), 5.0 * se + 1e-15) << i << "," << j;
    }
  }
  Rng a(3), b(3);
  Eigen::VectorXd u(P), v(P);
  sampler.sample(a, u);
  sampler.sample(b, v);
  EXPECT_EQ(u, v);
}

TEST(GaussianSampler, SemidefiniteCovarianceAndBadInput) {
  Eigen::Matrix2d c;
  c << 1.0, 1.0, 1.0, 1.0;  // rank 1
  const GaussianSampler s(c);
  Rng rng(1);
  Eigen::VectorXd x(2);
  for (int i = 0; i < 10; ++i) {
    s.sample(rng, x);
    EXPECT_NEAR(x[0], x[1], 1e-9);
  }
  EXPECT_LT((s.factor() * s.factor().transpose() - c).cwiseAbs().maxCoeff(), 1e-12);
  Eigen::Matrix2d asym;
  asym << 1.0, 0.5, 0.0, 1.0;
  EXPECT_THROW(GaussianSampler{asym}, std::invalid_argument);
  EXPECT_THROW(GaussianSampler{Eigen::MatrixXd(2, 3)}, std::invalid_argument);
}

TEST(ExplorationOptions, SetValidatesAndReportsKeys) {
  ExplorationOptions o;
  std::string why;
  EXPECT_TRUE(o.isValid(&why)) << why;
  EXPECT_TRUE(o.set("sigma", "0.2"));
  EXPECT_TRUE(o.set("isotropic", "true"));
  EXPECT_FALSE(o.set("population", "3"));
  EXPECT_THROW(o.set("exploration", "big"), InputError);
  std::map<std::string, std::string> m;
  o.addTo(m);
  EXPECT_EQ(m.at("sigma"), "0.2");
  EXPECT_EQ(m.at("isotropic"), "true");
  o.exploration = 0.0;
  EXPECT_FALSE(o.isValid(&why));
  EXPECT_THROW(parameterCovariance(*sceneProblem(), o), InputError);
}

}  // namespace
}  // namespace imitate
