// PowerMethod: options, a smooth test problem with a known optimum (the final position is linear
// in the means), the default scene from starts where the DS alone fails, the exact budget, and
// determinism for a seed.
#include "imitate/adapt/power.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "imitate/core/error.hpp"
#include "support/default_problem.hpp"
#include "support/quadratic_problem.hpp"

namespace imitate {
namespace {

using ::testing::HasSubstr;

// The baselines' quadratic case (no arm, no contact, profile-only DS: q_N is affine in the means)
// with c1 = 0, so reward = -c2 |q_N - goal|, and a small success epsilon.
std::shared_ptr<const Problem> quadraticProblem(double epsilon = 1e-3) {
  const auto c = test::makeQuadraticCase();
  ProblemOptions o = c.problem->options();
  o.reward.c1 = 0.0;
  o.success_epsilon = epsilon;
  return std::make_shared<const Problem>(nullptr, c.problem->model(), o, c.problem->start(),
                                         c.problem->goal(), nullptr);
}

std::shared_ptr<const Problem> sceneProblem(int start) {
  test::DefaultProblemSetup s;
  s.start_index = start;
  return test::defaultProblem(s).problem;
}

TEST(PowerOptions, DefaultsAreValidAndSetValidates) {
  PowerOptions o;
  std::string why;
  EXPECT_TRUE(o.isValid(&why)) << why;
  PowerOptions p;
  for (const auto& [k, v] : o.toMap()) p.set(k, v);
  EXPECT_EQ(p.toMap(), o.toMap());
  p.set("importance", "20");
  p.set("isotropic", "true");
  EXPECT_EQ(p.importance, 20);
  EXPECT_TRUE(p.explore.isotropic);
  try {
    p.set("population", "3");
    FAIL() << "unknown key accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown option 'population' for power"));
    EXPECT_THAT(e.what(), HasSubstr("importance"));
    EXPECT_THAT(e.what(), HasSubstr("beta"));
  }
  EXPECT_THROW(p.set("importance", "0"), InputError);
  EXPECT_THROW(p.set("beta", "x"), InputError);
  o.beta = -1.0;
  EXPECT_FALSE(o.isValid(&why));
  EXPECT_THAT(why, HasSubstr("beta"));
  EXPECT_THROW(PowerMethod{o}, InputError);
}

// PoWER's covariance is fixed, so the test asks for the mean: it converges onto the optimum.
TEST(PowerMethod, SolvesTheQuadraticToTolerance) {
  const auto p = quadraticProblem(1e-15);  // no early success: the run spends the budget
  PowerOptions o;
  o.explore.exploration = 0.5;
  const PowerMethod m(o);
  Budget budget;
  budget.max_trials = 3000;
  auto ws = p->makeWorkspace();
  const double d0 = p->evaluate(p->initialParameters(), *ws).final_distance;
  for (std::uint64_t seed : {1, 2}) {
    Rng rng(seed);
    const Summary s = m.solve(*p, budget, rng);
    EXPECT_EQ(s.trials, 3000);
    const double d = p->evaluate(s.final_params, *ws).final_distance;
    EXPECT_LT(d, 1e-2 * d0) << "from " << d0;  // 1% of the initial error
    EXPECT_GT(s.best_reward, -p->options().reward.c2 * 1e-2 * d0);
  }
}

TEST(PowerMethod, SucceedsOnTheDefaultSceneWhereTheDsAloneFails) {
  const PowerMethod m;
  for (int start : {9, 5}) {
    const auto p = sceneProblem(start);
    auto ws = p->makeWorkspace();
    ASSERT_FALSE(p->evaluate(p->initialParameters(), *ws).success) << start;
    for (std::uint64_t seed : {1, 2, 3}) {
      Rng rng(seed);
      Budget budget;
      budget.max_trials = 2000;
      const Summary s = m.solve(*p, budget, rng);
      EXPECT_EQ(s.status, Status::kSuccess) << "start " << start << ": " << s.briefReport();
      EXPECT_EQ(s.first_success_trial, s.trials);
      EXPECT_EQ(s.rollouts, s.trials);
      ASSERT_TRUE(s.final_rollout.has_value());
      EXPECT_TRUE(s.final_rollout->success);
      EXPECT_FALSE(s.final_rollout->collided);
    }
  }
}

TEST(PowerMethod, BudgetIsExact) {
  const auto p = quadraticProblem(1e-15);  // success is out of reach: the budget decides
  Budget budget;
  budget.max_trials = 53;  // not a multiple of the population
  Rng rng(4);
  const Summary s = PowerMethod().solve(*p, budget, rng);
  EXPECT_EQ(s.trials, 53);
  EXPECT_EQ(s.status, Status::kBudgetExhausted);
  EXPECT_EQ(s.rollouts, 53);
  EXPECT_EQ(s.rollouts, s.trials);
  EXPECT_EQ(static_cast<long>(s.history.size()), s.trials);
}

TEST(PowerMethod, SameSeedSameResultBitForBit) {
  const auto p = sceneProblem(3);
  Budget budget;
  budget.max_trials = 60;
  Rng a(11), b(11), c(12);
  const PowerMethod m;
  const Summary s1 = m.solve(*p, budget, a), s2 = m.solve(*p, budget, b),
                s3 = m.solve(*p, budget, c);
  ASSERT_EQ(s1.history.size(), s2.history.size());
  for (size_t i = 0; i < s1.history.size(); ++i)
    ASSERT_EQ(s1.history[i].reward, s2.history[i].reward) << i;
  EXPECT_EQ(s1.final_params, s2.final_params);
  EXPECT_NE(s1.final_params, s3.final_params);
}

}  // namespace
}  // namespace imitate
