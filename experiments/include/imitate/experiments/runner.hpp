// The experiment runner: methods x starts x runs cells on a thread pool (or MPI ranks), each
// finished cell appended to DIR/results.jsonl as one self-describing JSON line.
//
// Determinism: a cell's seed is deriveSeed(spec seed, "start=<i>/run=<r>") — the same for every
// method, so methods meet the same random numbers, and nothing depends on --jobs, ranks or the
// order of completion. Durability: each record is one write(2) of a whole line to a file opened
// for appending, so a SIGKILL loses at most the cells in flight; a torn last line is detected
// and dropped on --resume, and the cell is run again.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "imitate/experiments/experiment_spec.hpp"
#include "imitate/experiments/results_reader.hpp"  // readResults: what --resume reads

namespace imitate {

struct RunnerOptions {
  std::string out_dir;                      ///< everything is written under it
  int jobs = 0;                             ///< worker threads; 0: the number of cores
  bool resume = false;                      ///< skip the cells already in results.jsonl
  bool progress = true;                     ///< progress bar (terminal) or a line every few seconds
  const std::atomic<bool>* stop = nullptr;  ///< set by SIGINT/SIGTERM: stop cleanly
  double progress_interval_s = 5.0;         ///< plain progress line period when not on a terminal
};

struct RunOutcome {
  long cells_total = 0;
  long cells_skipped = 0;  ///< already in results.jsonl (resume)
  long cells_run = 0;
  long successes = 0;
  bool interrupted = false;
  double wall_time_s = 0.0;
};

/// One cell of the grid.
struct Cell {
  int method = 0;  ///< index into spec.methods
  int start = 1;   ///< 1-based start
  int run = 1;     ///< 1-based run
};

/// The cell's identity in records: "<method>|<options json>|<start>|<run>".
std::string cellKey(const ExperimentSpec& spec, const Cell& cell);
std::uint64_t cellSeed(const ExperimentSpec& spec, const Cell& cell);
/// The grid in its canonical order (method-major).
std::vector<Cell> experimentCells(const ExperimentSpec& spec, int start_count);

/// Runs in this process with a thread pool.
RunOutcome runExperiment(const ExperimentSpec& spec, const RunnerOptions& options);
/// Runs under MPI (rank 0 hands out cells and writes; the others compute). Call between
/// MPI_Init and MPI_Finalize; every rank calls it.
RunOutcome runExperimentMpi(const ExperimentSpec& spec, const RunnerOptions& options);

}  // namespace imitate
