// PibbMethod: options, a smooth test problem with a known optimum (the final position is linear
// in the means), the default scene from starts where the DS alone fails, the exact budget, and
// determinism for a seed.
#include "imitate/adapt/pibb.hpp"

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

TEST(PibbOptions, DefaultsAreValidAndSetValidates) {
  PibbOptions o;
  std::string why;
  EXPECT_TRUE(o.isValid(&why)) << why;
  PibbOptions p;
  for (const auto& [k, v] : o.toMap()) p.set(k, v);
  EXPECT_EQ(p.toMap(), o.toMap());
  p.set("population", "20");
  p.set("exploration", "2");
  EXPECT_EQ(p.population, 20);
  EXPECT_EQ(p.explore.exploration, 2.0);
  try {
    p.set("lambda", "3");
    FAIL() << "unknown key accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown option 'lambda' for pibb"));
    EXPECT_THAT(e.what(), HasSubstr("eliteness"));
    EXPECT_THAT(e.what(), HasSubstr("covariance_floor"));
  }
  EXPECT_THROW(p.set("population", "1"), InputError);
  EXPECT_THROW(p.set("decay", "x"), InputError);
  o.decay = 1.5;
  EXPECT_FALSE(o.isValid(&why));
  EXPECT_THAT(why, HasSubstr("decay"));
  EXPECT_THROW(PibbMethod{o}, InputError);
}

TEST(PibbMethod, SolvesTheQuadraticToTolerance) {
  const auto p = quadraticProblem();
  PibbOptions o;
  o.explore.exploration = 1.0;
  o.covariance_floor = 1e-6;
  const PibbMethod m(o);
  Budget budget;
  budget.max_trials = 3000;
  for (std::uint64_t seed : {1, 2}) {
    Rng rng(seed);
    const Summary s = m.solve(*p, budget, rng);
    ASSERT_EQ(s.status, Status::kSuccess) << s.briefReport();
    EXPECT_GT(s.trials, 10);  // not a lucky first draw
    ASSERT_TRUE(s.final_rollout.has_value());
    EXPECT_LT(s.final_rollout->final_distance, 1e-3);
    EXPECT_GT(s.best_reward, -p->options().reward.c2 * 1e-3);
  }
}

TEST(PibbMethod, SucceedsOnTheDefaultSceneWhereTheDsAloneFails) {
  const PibbMethod m;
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

TEST(PibbMethod, BudgetIsExact) {
  const auto p = quadraticProblem(1e-15);  // success is out of reach: the budget decides
  Budget budget;
  budget.max_trials = 53;  // not a multiple of the population
  Rng rng(4);
  const Summary s = PibbMethod().solve(*p, budget, rng);
  EXPECT_EQ(s.trials, 53);
  EXPECT_EQ(s.status, Status::kBudgetExhausted);
  EXPECT_EQ(s.rollouts, 53);
  EXPECT_EQ(s.rollouts, s.trials);
  EXPECT_EQ(static_cast<long>(s.history.size()), s.trials);
}

TEST(PibbMethod, SameSeedSameResultBitForBit) {
  const auto p = sceneProblem(3);
  Budget budget;
  budget.max_trials = 60;
  Rng a(11), b(11), c(12);
  const PibbMethod m;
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
