// Warm starts (warm_start.hpp): a method started from a stored instance's own solution succeeds
// in one trial; a failing proposal costs one trial and then the method runs from it exactly as
// on the Problem whose initial parameters are the proposal (the same seed, one trial less);
// the reward keeps the demonstrated reference; the means file reader.
#include "imitate/experiments/warm_start.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "imitate/core/error.hpp"
#include "imitate/experiments/method_registry.hpp"
#include "support/default_problem.hpp"

namespace imitate {
namespace {

Budget budget(long trials) {
  Budget b;
  b.max_trials = trials;
  return b;
}

TEST(WarmStart, FromTheInstancesOwnSolutionSucceedsInOneTrial) {
  const auto p = test::defaultProblem(3).problem;  // the DS alone fails from start 3
  auto ws = p->makeWorkspace();
  ASSERT_FALSE(p->evaluate(p->initialParameters(), *ws).success);
  const std::shared_ptr<const Method> cmaes = makeMethod({"cmaes", {}});
  Rng rng(5);
  const Summary cold = cmaes->solve(*p, budget(500), rng);
  ASSERT_TRUE(cold.success());
  ASSERT_GT(cold.first_success_trial, 1);
  ASSERT_TRUE(p->evaluate(cold.best_params, *ws).success);  // cmaes' trials are deterministic
  Rng rng2(5);
  const Summary warm = WarmStartMethod(cmaes, cold.best_params).solve(*p, budget(500), rng2);
  EXPECT_TRUE(warm.success());
  EXPECT_EQ(warm.trials, 1);
  EXPECT_EQ(warm.first_success_trial, 1);
  EXPECT_EQ(warm.properties.at("warm_start_proposal_success"), 1.0);
  EXPECT_EQ(warm.final_params, cold.best_params);
}

TEST(WarmStart, AFailingProposalCostsOneTrialThenTheMethodRunsFromIt) {
  const auto p = test::defaultProblem(5).problem;
  Eigen::VectorXd proposal = p->initialParameters();
  proposal.array() += 0.01;  // fails like the demonstration
  auto ws = p->makeWorkspace();
  ASSERT_FALSE(p->evaluate(proposal, *ws).success);
  const std::shared_ptr<const Method> pibb = makeMethod({"pibb", {}});
  Rng a(9), b(9);
  const Summary warm = WarmStartMethod(pibb, proposal).solve(*p, budget(400), a);
  // Direct: the method on the Problem started from the proposal, with one trial less.
  const Problem from = p->withInitialParameters(proposal);
  const Summary direct = pibb->solve(from, budget(399), b);
  EXPECT_EQ(warm.trials, direct.trials + 1);
  EXPECT_EQ(warm.success(), direct.success());
  if (direct.success()) {
    EXPECT_EQ(warm.first_success_trial, direct.first_success_trial + 1);
  }
  ASSERT_EQ(warm.history.size(), direct.history.size() + 1);
  EXPECT_FALSE(warm.history[0].success);
  EXPECT_EQ(warm.history[1].reward, direct.history[0].reward);
  EXPECT_EQ(warm.properties.at("warm_start_proposal_success"), 0.0);
}

TEST(WarmStart, TheRewardKeepsTheDemonstratedReference) {
  const auto p = test::defaultProblem(5).problem;
  Eigen::VectorXd x = p->initialParameters();
  x.array() += 0.05;
  const Problem w = p->withInitialParameters(x);
  EXPECT_EQ(w.initialParameters(), x);
  EXPECT_EQ(w.firstProfile(), p->firstProfile());
  auto wa = p->makeWorkspace();
  auto wb = w.makeWorkspace();
  EXPECT_EQ(p->evaluate(x, *wa).reward.total, w.evaluate(x, *wb).reward.total);
  EXPECT_THROW(p->withInitialParameters(Eigen::VectorXd::Zero(3)), InputError);
  Eigen::VectorXd bad = x;
  bad[0] = std::nan("");
  EXPECT_THROW(p->withInitialParameters(bad), InputError);
}

TEST(WarmStart, MeansFileReader) {
  const std::string dir = ::testing::TempDir() + "warm_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/a.json") << "{\"means\": [1, 2.5, -3]}\n";
  EXPECT_EQ(loadWarmStartMeans(dir + "/a.json"), Eigen::Vector3d(1, 2.5, -3));
  std::ofstream(dir + "/b.jsonl") << "{\"format\": \"imitate-solution/1\", \"means\": [4, 5]}\n"
                                  << "{\"means\": [6]}\n";
  EXPECT_EQ(loadWarmStartMeans(dir + "/b.jsonl"), Eigen::Vector2d(4, 5));
  std::ofstream(dir + "/c.json") << "{\"mean\": [1]}\n";
  EXPECT_THROW(loadWarmStartMeans(dir + "/c.json"), InputError);
  std::ofstream(dir + "/d.json") << "{\"means\": [1, \"x\"]}\n";
  EXPECT_THROW(loadWarmStartMeans(dir + "/d.json"), InputError);
  EXPECT_THROW(loadWarmStartMeans(dir + "/missing.json"), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace imitate
