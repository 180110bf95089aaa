// The MPI runner: rank 0 hands cells out one at a time to whichever worker asks, and writes
// every record; ranks 1.. compute. The records equal the thread runner's (each cell's result
// depends only on its seed), apart from the timing fields and the header's host fields.
#include <nlohmann/json.hpp>

#include "imitate/experiments/runner.hpp"
#include "runner_internal.hpp"

#ifdef IMITATE_WITH_MPI
#include <mpi.h>
#endif

namespace imitate {

#ifdef IMITATE_WITH_MPI

namespace {
constexpr int kTagWork = 1;    // rank 0 -> worker: cell index, or -1 to finish
constexpr int kTagResult = 2;  // worker -> rank 0: a record line ("" = ready / cancelled)

void sendString(const std::string& s, int dest, int tag) {
  MPI_Send(s.data(), static_cast<int>(s.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD);
}

std::string recvString(int& source, int tag) {
  MPI_Status st;
  MPI_Probe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &st);
  int count = 0;
  MPI_Get_count(&st, MPI_CHAR, &count);
  std::string s(static_cast<size_t>(count), '\0');
  MPI_Recv(s.data(), count, MPI_CHAR, st.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  source = st.MPI_SOURCE;
  return s;
}
}  // namespace

RunOutcome runExperimentMpi(const ExperimentSpec& spec_in, const RunnerOptions& o) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size < 2) return runExperiment(spec_in, o);
  const auto t0 = std::chrono::steady_clock::now();
  ExperimentSpec spec = spec_in;
  if (spec.suite && !spec.generated) {
    // Rank 0 generates and writes the instances; the others then read them (deterministic
    // either way, but generated once).
    std::string error;
    if (rank == 0) {
      try {
        checkOutputFree(o);
        prepareSuiteInstances(spec, 1, o.out_dir, /*write=*/true,
                              o.progress ? &std::cerr : nullptr);
      } catch (const std::exception& e) {
        error = e.what();
      }
    }
    int failed = error.empty() ? 0 : 1;
    MPI_Bcast(&failed, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (failed) {
      if (rank == 0) throw InputError(error);
      return RunOutcome{};
    }
    if (rank != 0) prepareSuiteInstances(spec, 1, o.out_dir, /*write=*/false);
  }
  const ExperimentContext ctx(spec);  // every rank builds the same problems
  RunOutcome out;
  out.cells_total = static_cast<long>(ctx.cells.size());
  if (rank != 0) {
    sendString("", 0, kTagResult);  // ready
    for (;;) {
      int index = -1;
      MPI_Recv(&index, 1, MPI_INT, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (index < 0) break;
      std::string line;
      try {
        line = ctx.runCell(ctx.cells[static_cast<size_t>(index)], o.stop);
      } catch (const std::exception& e) {
        line = nlohmann::json({{"type", "error"}, {"message", e.what()}}).dump();
      }
      sendString(line, 0, kTagResult);
    }
    return out;
  }
  std::set<std::string> done;
  const std::string path = prepareOutput(ctx, o, size - 1, size, done, out.cells_skipped);
  std::vector<int> todo;
  for (size_t i = 0; i < ctx.cells.size(); ++i)
    if (!done.count(cellKey(spec, ctx.cells[i]))) todo.push_back(static_cast<int>(i));
  Appender results(path);
  Progress progress(out.cells_total, out.cells_skipped, o.progress, o.progress_interval_s);
  size_t next = 0;
  int active = size - 1;
  std::string first_error;
  while (active > 0) {
    int source = -1;
    const std::string line = recvString(source, kTagResult);
    if (!line.empty()) {
      const auto j = nlohmann::json::parse(line);
      if (j.value("type", "") == "error") {
        if (first_error.empty()) first_error = j.value("message", "");
      } else {
        results.append(line);
        ++out.cells_run;
        progress.cellDone(j.value("success", false));
      }
    }
    const bool stop = (o.stop && o.stop->load()) || !first_error.empty();
    int index = (!stop && next < todo.size()) ? todo[next++] : -1;
    MPI_Send(&index, 1, MPI_INT, source, kTagWork, MPI_COMM_WORLD);
    if (index < 0) --active;
  }
  progress.finish();
  if (!first_error.empty()) throw InputError("experiment cell failed: " + first_error);
  out.successes = progress.successes();
  out.interrupted = out.cells_skipped + out.cells_run < out.cells_total;
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

#else

RunOutcome runExperimentMpi(const ExperimentSpec& spec, const RunnerOptions& o) {
  return runExperiment(spec, o);
}

#endif

}  // namespace imitate
