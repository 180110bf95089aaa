// How many heap allocations a method's per-trial loop makes: solve() twice with the same seed,
// once with a short and once with a long trial budget (never stopping at success), and the
// difference in allocations over the difference in trials. Whatever a run allocates once (its
// workspaces, its Summary) cancels; what is left is the marginal cost of one more trial, split
// into our own code's and the outside libraries' (support/alloc_counter.hpp).
#pragma once

#include <cstdint>
#include <string>

namespace imitate {
class Method;
class Problem;
}  // namespace imitate

namespace imitate::test {

struct TrialAllocations {
  std::string method;
  long trials_short = 0, trials_long = 0;    ///< trials the two runs made
  long own_short = 0, own_long = 0;          ///< our code's allocations in each run
  long foreign_short = 0, foreign_long = 0;  ///< the outside libraries' allocations
  /// Our code's allocations per extra trial (NaN when both runs made as many trials).
  double ownPerTrial() const;
  /// The outside libraries' allocations per extra trial.
  double foreignPerTrial() const;
  /// One line for the test log.
  std::string report() const;
};

/// Runs `method` on `problem` with budgets of `short_trials` and `long_trials` trials, both with
/// Rng(seed) and stop_at_success off, counting allocations around each whole solve().
TrialAllocations measureTrialAllocations(const Method& method, const Problem& problem,
                                         long short_trials, long long_trials,
                                         std::uint64_t seed = 1);

}  // namespace imitate::test
