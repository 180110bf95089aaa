// The transfer experiment (issue 19): does reusing earlier solutions help when the obstacle
// moves? Over a suite family's instances in their fixed order (suite.hpp), each instance is
// learned by each method
//   - cold: from the demonstrated means, as everywhere else;
//   - warm: from a proposal (nearest and regression, solution_library.hpp) made from the library
//     of the cold solutions of the instances before it (every method's: what worked last time,
//     whoever found it; same family and arm), with the same seed as its cold run
//     (WarmStartMethod: the proposal is trial 1).
// Instance 1 has an empty library and is run cold only. The summary counts instances whose
// library held solutions of at least `min_library` earlier instances (the issue's "at least 10
// previously solved instances").
//
// Output under DIR: instances/ (the suite's), transfer.jsonl (one line per run: family, arm,
// instance, index, method, mode, library size, success, trials, proposal success, seed),
// library.jsonl (every cold solution, the library format), transfer.csv (the same rows) and
// transfer.md (the with/without table per family, arm and method, the proposal-alone success
// rate, and trials against library size).
#pragma once

#include <string>
#include <vector>

#include "imitate/experiments/experiment_spec.hpp"

namespace imitate {

struct TransferOptions {
  std::string out_dir;
  int jobs = 0;          ///< threads; 0: the number of cores
  int min_library = 10;  ///< the summary's instances have this many earlier solved instances
  bool progress = true;
  /// The library of a method's warm runs holds only that method's own earlier solutions.
  bool same_method_library = false;
};

struct TransferRow {
  std::string family, arm, instance, method, mode;  ///< mode: cold, nearest, regression
  int index = 0;                                    ///< 1-based within family and arm
  int library_size = 0;  ///< earlier instances solved (by any method) in the library; 0 for cold
  bool success = false;
  long trials = 0;                ///< to the first success, or all spent
  bool proposal_success = false;  ///< warm: the proposal alone succeeded (zero learning)
  std::uint64_t seed = 0;
};

struct TransferSummaryRow {
  std::string family, arm, method, mode;
  int instances = 0;  ///< with library size >= min_library
  int successes = 0;
  double median_trials = 0;  ///< failures at the cap
  int proposal_successes = 0;
};

struct TransferOutcome {
  std::vector<TransferRow> rows;
  std::vector<TransferSummaryRow> summary;
  double wall_time_s = 0;
};

/// Runs the transfer experiment of a suite spec (every method of spec.methods, every family and
/// arm of spec.suite). Throws InputError when the spec is not a suite or DIR holds results.
TransferOutcome runTransfer(ExperimentSpec spec, const TransferOptions& options);

}  // namespace imitate
