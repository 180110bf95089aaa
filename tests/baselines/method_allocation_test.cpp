// Heap allocations per trial of the baselines' loops on the default problem (start 15, block
// contact), measured by support/trial_allocations.hpp. They are printed, not bounded: NLopt
// (its C API), Ipopt (its TNLP callbacks and MUMPS) and OMPL (states, planner data, path
// simplification) allocate inside their own iterations, which we do not control. What is ours in
// each loop, the rollout through Problem::evaluate, allocates nothing (collision/
// problem_allocation_test.cpp); the test only checks that the longer budget ran longer. An OMPL
// run plans once and scores a handful of candidates, so it makes as many trials under either
// budget: its line reports the allocations of one whole run (planning, validity checks and
// scoring), the per-trial figure is undefined there.
#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <string>

#include "imitate/baselines/baseline_registry.hpp"
#include "support/default_problem.hpp"
#include "support/trial_allocations.hpp"

namespace imitate {
namespace {

const test::DefaultProblem& defaultCase() {
  static const test::DefaultProblem c = test::defaultProblem(15);
  return c;
}

void measure(const std::string& name, const std::map<std::string, std::string>& options,
             long short_trials, long long_trials, bool runs_longer = true) {
  const auto m = makeBaselineMethod(name, options);
  ASSERT_NE(m, nullptr) << name;
  const test::TrialAllocations a =
      test::measureTrialAllocations(*m, *defaultCase().problem, short_trials, long_trials);
  std::cout << "[ alloc    ] " << a.report() << "\n";
  ::testing::Test::RecordProperty("own_allocations_per_trial", std::to_string(a.ownPerTrial()));
  ::testing::Test::RecordProperty("outside_allocations_per_trial",
                                  std::to_string(a.foreignPerTrial()));
  if (runs_longer) {
    EXPECT_GT(a.trials_long, a.trials_short) << a.report();
  }
  EXPECT_GT(a.trials_long, 0) << a.report();
}

TEST(BaselineMethodAllocation, NloptCobyla) { measure("nlopt:LN_COBYLA", {}, 40, 120); }

TEST(BaselineMethodAllocation, Ipopt) { measure("ipopt", {}, 100, 300); }

TEST(BaselineMethodAllocation, OmplRrtConnect) {
  measure("ompl:RRTConnect:projected", {{"planning_time", "0.5"}}, 40, 120, false);
}

}  // namespace
}  // namespace imitate
