// The stepwise policy: its samples have the GMR covariance times the scale, and its score is the
// gradient of its log-density with respect to the velocity means (checked by finite differences
// of the density of the same draw under shifted means).
#include "imitate/adapt/stepwise_policy.hpp"

#include <gtest/gtest.h>

#include "imitate/core/default_model.hpp"

namespace imitate {
namespace {

struct Fixture {
  std::shared_ptr<const ArmModel> arm = std::make_shared<const ArmModel>(ArmModel::hoap3());
  ReachingTask task = ReachingTask::paperDefault();
  std::unique_ptr<Problem> problem;
  Fixture() {
    DefaultModelOptions o;
    o.demos.count = 8;
    VelocityModel model = learnDefaultModel(*arm, task, o);
    problem = std::make_unique<Problem>(arm, model, ProblemOptions::paper(),
                                        task.startPostures(*arm)[3], task.goalPosture(*arm));
  }
};

// log rho of the drawn modulation m + eps under the profile of `params`.
double logDensityOfDraw(const Problem& p, const StepwisePolicy& pol, const Eigen::VectorXd& base,
                        const Eigen::MatrixXd& eps, const Eigen::VectorXd& params) {
  Eigen::MatrixXd m0(p.dim(), p.steps()), m1(p.dim(), p.steps());
  p.profile(base, m0);
  p.profile(params, m1);
  const Eigen::MatrixXd drawn = m0 + eps;
  return pol.logDensity(drawn - m1);
}

TEST(StepwisePolicy, ScoreMatchesFiniteDifferencesOfTheLogDensity) {
  Fixture f;
  const Problem& p = *f.problem;
  StepwisePolicyOptions o;
  o.scale = 0.7;
  const StepwisePolicy pol(p, o);
  Rng rng(3);
  Eigen::MatrixXd eps(p.dim(), p.steps()), score(p.components(), p.dim());
  pol.sample(rng, eps);
  pol.score(eps, 1.0, score);
  const Eigen::VectorXd base = p.initialParameters();
  const double h = 1e-6;
  double max_rel = 0.0;
  for (int k = 0; k < p.components(); ++k) {
    for (int j = 0; j < p.dim(); ++j) {
      Eigen::VectorXd plus = base, minus = base;
      plus[k * p.dim() + j] += h;
      minus[k * p.dim() + j] -= h;
      const double fd =
          (logDensityOfDraw(p, pol, base, eps, plus) - logDensityOfDraw(p, pol, base, eps, minus)) /
          (2 * h);
      const double rel = std::abs(fd - score(k, j)) / std::max(1.0, std::abs(score(k, j)));
      max_rel = std::max(max_rel, rel);
    }
  }
  EXPECT_LT(max_rel, 1e-5);
}

TEST(StepwisePolicy, SamplesHaveTheScaledGmrCovariance) {
  Fixture f;
  const Problem& p = *f.problem;
  StepwisePolicyOptions o;
  o.scale = 2.0;
  const StepwisePolicy pol(p, o);
  Rng rng(11);
  const int k = p.steps() / 3, draws = 20000;
  Eigen::MatrixXd eps(p.dim(), p.steps());
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(p.dim(), p.dim());
  for (int d = 0; d < draws; ++d) {
    pol.sample(rng, eps);
    sum += eps.col(k) * eps.col(k).transpose();
  }
  const Eigen::MatrixXd expected = 4.0 * Eigen::MatrixXd(p.table().covariance(k));
  const Eigen::MatrixXd empirical = sum / draws;
  EXPECT_LT((empirical - expected).norm() / expected.norm(), 0.05);
  // After T (gamma = 0) there is no exploration by default.
  EXPECT_TRUE(eps.col(p.steps() - 1).isZero());
  EXPECT_LT(pol.exploredSteps(), p.steps());
}

TEST(StepwisePolicy, ZeroScaleGivesZeroNoiseAndFiniteScore) {
  Fixture f;
  StepwisePolicyOptions o;
  o.scale = 0.0;
  const StepwisePolicy pol(*f.problem, o);
  Rng rng(1);
  Eigen::MatrixXd eps(f.problem->dim(), f.problem->steps());
  Eigen::MatrixXd score(f.problem->components(), f.problem->dim());
  pol.sample(rng, eps);
  EXPECT_LT(eps.cwiseAbs().maxCoeff(), 1e-3);  // only the variance floor remains
  pol.score(eps, 0.99, score);
  EXPECT_TRUE(score.allFinite());
}

}  // namespace
}  // namespace imitate
