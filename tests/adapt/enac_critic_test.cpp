// The critic against the analytic natural gradient of a linear-Gaussian problem with a
// quadratic reward, and its behaviour on singular statistics.
#include "imitate/adapt/enac_critic.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "imitate/core/random.hpp"

namespace imitate {
namespace {

// One-step episodes: a ~ N(theta, sigma^2 I) in d dims, r = -|a - a*|^2.
// J(theta) = -|theta - a*|^2 - d sigma^2, grad J = -2 (theta - a*), Fisher F = I / sigma^2,
// so the natural gradient is F^-1 grad J = -2 sigma^2 (theta - a*).
TEST(EnacCritic, ConvergesToTheAnalyticNaturalGradient) {
  const int d = 4;
  const double sigma = 0.3;
  Eigen::VectorXd theta(d), target(d);
  theta << 0.5, -0.2, 1.0, 0.0;
  target << 0.0, 0.3, 0.4, -0.6;
  const Eigen::VectorXd truth = -2.0 * sigma * sigma * (theta - target);
  EnacCritic critic(d, 0.0);
  Rng rng(7);
  Eigen::VectorXd a(d), psi(d), w(d);
  double angle_at_1000 = 0.0;
  for (int q = 1; q <= 20000; ++q) {
    for (int i = 0; i < d; ++i) a[i] = theta[i] + sigma * rng.normal();
    psi = (a - theta) / (sigma * sigma);  // score of the Gaussian mean
    critic.add(psi, -(a - target).squaredNorm());
    if (q == 1000) {
      critic.solve(w);
      angle_at_1000 = GradientConvergence::angle(w, truth);
    }
  }
  double v = 0.0;
  ASSERT_TRUE(critic.solve(w, &v));
  const double angle = GradientConvergence::angle(w, truth);
  // Measured (seed 7): 0.019 rad after 1,000 episodes, 0.0054 rad after 20,000.
  std::printf("angle after 1000: %.4f rad, after 20000: %.4f rad\n", angle_at_1000, angle);
  EXPECT_LT(angle_at_1000, 0.08);
  EXPECT_LT(angle, 0.02);
  EXPECT_NEAR(w.norm() / truth.norm(), 1.0, 0.03);
  // v estimates J(theta).
  const double J = -(theta - target).squaredNorm() - d * sigma * sigma;
  EXPECT_NEAR(v, J, 0.02 * std::abs(J));
}

TEST(EnacCritic, SingularStatisticsGiveZeroNotNaN) {
  EnacCritic critic(3, 1e-6);
  Eigen::VectorXd w(3);
  EXPECT_FALSE(critic.solve(w));  // no episode yet
  EXPECT_TRUE(w.isZero());
  for (int q = 0; q < 10; ++q) critic.add(Eigen::VectorXd::Zero(3), -1.0 - q);  // no exploration
  double v = 0.0;
  ASSERT_TRUE(critic.solve(w, &v));
  EXPECT_TRUE(w.allFinite());
  EXPECT_TRUE(w.isZero(1e-12));
  EXPECT_NEAR(v, -5.5, 1e-4);
  // No ridge at all: the pseudo-inverse fallback still gives finite numbers.
  EnacCritic bare(3, 0.0);
  for (int q = 0; q < 10; ++q) bare.add(Eigen::VectorXd::Zero(3), 2.0);
  bare.solve(w, &v);
  EXPECT_TRUE(w.allFinite());
  EXPECT_TRUE(std::isfinite(v));
}

TEST(EnacCritic, ForgettingScalesTheStatistics) {
  EnacCritic critic(2, 0.0);
  critic.add(Eigen::Vector2d(1.0, -2.0), 3.0);
  const Eigen::MatrixXd A = critic.A();
  critic.forget(0.5);
  EXPECT_TRUE(critic.A().isApprox(0.5 * A));
  EXPECT_DOUBLE_EQ(critic.b()[0], 1.5);
}

TEST(GradientConvergence, NeedsAStableWindow) {
  GradientConvergence test(3, 0.1);
  const Eigen::Vector2d a(1.0, 0.0), b(0.0, 1.0);
  // Fewer than window + 1 estimates: never converged.
  EXPECT_FALSE(test.push(a));
  EXPECT_FALSE(test.push(a));
  EXPECT_FALSE(test.push(a));
  // Now each new estimate is compared with the one 3 before it; 3 stable ones in a row pass.
  EXPECT_FALSE(test.push(a));
  EXPECT_FALSE(test.push(a));
  EXPECT_TRUE(test.push(a));
  test.reset();
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(test.push(i % 2 ? a : b));
  EXPECT_NEAR(GradientConvergence::angle(a, b), M_PI / 2, 1e-12);
  EXPECT_NEAR(GradientConvergence::angle(a, Eigen::Vector2d::Zero()), M_PI / 2, 1e-12);
}

}  // namespace
}  // namespace imitate
