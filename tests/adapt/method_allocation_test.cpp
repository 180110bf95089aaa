// Heap allocations per trial of each adapt method's loop on the default problem (start 15, block
// contact), measured by support/trial_allocations.hpp and printed for the record. Asserted only
// where the loop is ours alone: NAC's trials (either critic layout) allocate nothing beyond the
// doubling growth of the Summary's history. PI^BB's and PoWER's trials allocate nothing either;
// their updates (once per population or per trial batch) still build Eigen temporaries, an
// eigendecomposition and a new sampler, about 17 allocations per PI^BB update, which is per
// generation, not per rollout. The pagmo algorithms (cmaes, xnes) go through pagmo's population
// and fitness interface, whose vectors (a std::vector per fitness value) exist by its design.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "imitate/adapt/adapt_registry.hpp"
#include "imitate/adapt/nac.hpp"
#include "support/alloc_counter.hpp"
#include "support/default_problem.hpp"
#include "support/trial_allocations.hpp"

namespace imitate {
namespace {

constexpr long kShort = 40, kLong = 120;

const Problem& problem() {
  static const auto p = test::defaultProblem(15).problem;
  return *p;
}

test::TrialAllocations measure(const Method& m) {
  const test::TrialAllocations a = test::measureTrialAllocations(m, problem(), kShort, kLong);
  std::cout << "[ alloc    ] " << a.report() << "\n";
  ::testing::Test::RecordProperty("own_allocations_per_trial", std::to_string(a.ownPerTrial()));
  ::testing::Test::RecordProperty("outside_allocations_per_trial",
                                  std::to_string(a.foreignPerTrial()));
  return a;
}

// The history vector grows by doubling: a few reallocations per run, none per trial.
void expectOnlyHistoryGrowth(const test::TrialAllocations& a) {
  ASSERT_GT(a.trials_long, a.trials_short) << a.report();
  EXPECT_LE(a.own_long - a.own_short, 4) << a.report();
}

TEST(AdaptMethodAllocation, Nac) {
  const NacMethod m;
  expectOnlyHistoryGrowth(measure(m));
}

TEST(AdaptMethodAllocation, NacSharedCritic) {
  NacOptions o;
  o.shared_critic = true;
  const NacMethod m(o, "nac-shared");
  expectOnlyHistoryGrowth(measure(m));
}

TEST(AdaptMethodAllocation, Pibb) {
  const auto m = makeAdaptPolicyMethod("pibb", {});
  const test::TrialAllocations a = measure(*m);
  ASSERT_GT(a.trials_long, a.trials_short) << a.report();
  // The covariance update of each generation, amortised over its population (see above).
  EXPECT_LE(a.ownPerTrial(), 2.0) << a.report();
}

TEST(AdaptMethodAllocation, Power) {
  const auto m = makeAdaptPolicyMethod("power", {});
  const test::TrialAllocations a = measure(*m);
  ASSERT_GT(a.trials_long, a.trials_short) << a.report();
  EXPECT_LE(a.ownPerTrial(), 0.5) << a.report();
}

TEST(AdaptMethodAllocation, PagmoCmaes) {
  const auto m = makeAdaptPolicyMethod("cmaes", {});
  const test::TrialAllocations a = measure(*m);
  EXPECT_GT(a.trials_long, a.trials_short) << a.report();
}

TEST(AdaptMethodAllocation, PagmoXnes) {
  const auto m = makeAdaptPolicyMethod("xnes", {});
  const test::TrialAllocations a = measure(*m);
  EXPECT_GT(a.trials_long, a.trials_short) << a.report();
}

}  // namespace
}  // namespace imitate
