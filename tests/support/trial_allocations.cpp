#include "support/trial_allocations.hpp"

#include <cstdio>
#include <limits>

#include "imitate/core/method.hpp"
#include "imitate/core/random.hpp"
#include "support/alloc_counter.hpp"

namespace imitate::test {

namespace {
double perTrial(long a, long b, long ta, long tb) {
  if (tb == ta) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(b - a) / static_cast<double>(tb - ta);
}

// One solve() with a trial cap; the Summary is destroyed inside the counted span.
void countedRun(const Method& method, const Problem& problem, long trials, std::uint64_t seed,
                long& trials_made, long& own, long& foreign) {
  Budget budget;
  budget.max_trials = trials;
  budget.stop_at_success = false;
  Rng rng(seed);
  const long total0 = allocationCount(), foreign0 = foreignAllocationCount();
  {
    const Summary s = method.solve(problem, budget, rng);
    trials_made = s.trials;
  }
  foreign = foreignAllocationCount() - foreign0;
  own = allocationCount() - total0 - foreign;
}
}  // namespace

double TrialAllocations::ownPerTrial() const {
  return perTrial(own_short, own_long, trials_short, trials_long);
}

double TrialAllocations::foreignPerTrial() const {
  return perTrial(foreign_short, foreign_long, trials_short, trials_long);
}

std::string TrialAllocations::report() const {
  char b[320];
  std::snprintf(b, sizeof b,
                "%s: %ld -> %ld trials; own allocations %ld -> %ld (%.3g per trial), outside "
                "libraries %ld -> %ld (%.3g per trial)",
                method.c_str(), trials_short, trials_long, own_short, own_long, ownPerTrial(),
                foreign_short, foreign_long, foreignPerTrial());
  return b;
}

TrialAllocations measureTrialAllocations(const Method& method, const Problem& problem,
                                         long short_trials, long long_trials, std::uint64_t seed) {
  TrialAllocations out;
  out.method = method.name();
  countedRun(method, problem, short_trials, seed, out.trials_short, out.own_short,
             out.foreign_short);
  countedRun(method, problem, long_trials, seed, out.trials_long, out.own_long, out.foreign_long);
  return out;
}

}  // namespace imitate::test
