// NacMethod on the default scene: it succeeds from a start where the DS alone fails, it is
// deterministic for a seed, it keeps the budget exactly, and its options validate.
#include "imitate/adapt/nac.hpp"

#include <gtest/gtest.h>

#include "imitate/core/error.hpp"
#include "support/default_problem.hpp"

namespace imitate {
namespace {

std::shared_ptr<const Problem> defaultProblem(int start_index, DsMode mode = DsMode::kModulated) {
  test::DefaultProblemSetup s;
  s.start_index = start_index;
  s.options.ds.mode = mode;
  return test::defaultProblem(s).problem;
}

TEST(NacOptions, DefaultsAreValidAndSetValidates) {
  NacOptions o;
  std::string why;
  EXPECT_TRUE(o.isValid(&why)) << why;
  o.set("alpha_learn", "0.5");
  EXPECT_DOUBLE_EQ(o.alpha_learn, 0.5);
  o.set("shared_critic", "true");
  EXPECT_TRUE(o.shared_critic);
  try {
    o.set("learning_rate", "0.1");
    FAIL() << "unknown key accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("alpha_learn"), std::string::npos) << e.what();
  }
  EXPECT_THROW(o.set("window", "2.5"), InputError);
  EXPECT_THROW(o.set("forget", "abc"), InputError);
  o.alpha_learn = 2.0;
  EXPECT_FALSE(o.isValid(&why));
}

TEST(NacMethod, SucceedsWhereTheDsAloneFails) {
  const auto p = defaultProblem(15);
  auto ws = p->makeWorkspace();
  ASSERT_FALSE(p->evaluate(p->initialParameters(), *ws).success) << "start 15 must need learning";
  const NacMethod nac;
  Budget budget;  // the paper's cap of 10,000 trials
  for (std::uint64_t seed : {1, 2, 3}) {
    Rng rng(seed);
    const Summary s = nac.solve(*p, budget, rng);
    EXPECT_EQ(s.status, Status::kSuccess) << s.briefReport();
    EXPECT_EQ(s.first_success_trial, s.trials);
    ASSERT_TRUE(s.final_rollout.has_value());
    EXPECT_TRUE(s.final_rollout->success);
    EXPECT_FALSE(s.final_rollout->collided);
    EXPECT_LT(s.final_rollout->final_distance, p->options().success_epsilon);
    EXPECT_EQ(static_cast<long>(s.history.size()), s.trials);
    EXPECT_EQ(s.rollouts, s.trials);  // NAC spends one rollout per trial
  }
}

TEST(NacMethod, SameSeedSameTrialsBitForBit) {
  const auto p = defaultProblem(15);
  const NacMethod nac;
  Budget budget;
  budget.max_trials = 300;
  Rng a(42), b(42), c(43);
  const Summary s1 = nac.solve(*p, budget, a), s2 = nac.solve(*p, budget, b),
                s3 = nac.solve(*p, budget, c);
  ASSERT_EQ(s1.history.size(), s2.history.size());
  for (size_t i = 0; i < s1.history.size(); ++i) {
    ASSERT_EQ(s1.history[i].reward, s2.history[i].reward) << i;  // bit for bit
    ASSERT_EQ(s1.history[i].final_distance, s2.history[i].final_distance) << i;
  }
  EXPECT_EQ(s1.final_params, s2.final_params);
  EXPECT_NE(s1.history.back().reward, s3.history.back().reward);
}

TEST(NacMethod, BudgetIsExactAndContinueRunsToIt) {
  const auto p = defaultProblem(3);  // needs thousands of trials
  const NacMethod nac;
  Budget budget;
  budget.max_trials = 50;
  Rng rng(5);
  const Summary s = nac.solve(*p, budget, rng);
  EXPECT_EQ(s.trials, 50);
  EXPECT_EQ(s.rollouts, 50);
  EXPECT_EQ(s.status, Status::kBudgetExhausted);
  // Continue past the first success to the budget (start 21: the DS alone already succeeds).
  const auto easy = defaultProblem(21);
  budget.stop_at_success = false;
  budget.max_trials = 40;
  Rng rng2(5);
  const Summary c = nac.solve(*easy, budget, rng2);
  EXPECT_EQ(c.trials, 40);
  EXPECT_EQ(c.status, Status::kSuccess);
  EXPECT_GE(c.first_success_trial, 1);
}

TEST(NacMethod, SharedCriticAndNoDsVariantsRun) {
  const auto p = defaultProblem(15);
  NacOptions o;
  o.shared_critic = true;
  const NacMethod shared(o, "nac-shared");
  Budget budget;
  budget.max_trials = 200;
  Rng rng(1);
  const Summary s = shared.solve(*p, budget, rng);
  EXPECT_EQ(s.method, "nac-shared");
  EXPECT_GT(s.trials, 0);
  EXPECT_TRUE(s.final_params.allFinite());
  const auto nods = defaultProblem(15, DsMode::kProfileOnly);
  Rng rng2(1);
  const Summary t = NacMethod({}, "nac-no-ds").solve(*nods, budget, rng2);
  EXPECT_TRUE(t.final_params.allFinite());
}

TEST(NacMethod, ZeroExplorationGivesNoNaN) {
  const auto p = defaultProblem(9);
  NacOptions o;
  o.exploration = 0.0;
  Budget budget;
  budget.max_trials = 30;
  Rng rng(1);
  const Summary s = NacMethod(o).solve(*p, budget, rng);
  EXPECT_TRUE(s.final_params.allFinite());
  for (const auto& t : s.history) EXPECT_TRUE(std::isfinite(t.reward));
}

}  // namespace
}  // namespace imitate
