// `imitate experiment` and `imitate report`.
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "cli_common.hpp"
#include "imitate/core/error.hpp"
#include "imitate/experiments/report.hpp"
#include "imitate/experiments/runner.hpp"
#include "imitate/experiments/solution_library.hpp"
#include "imitate/experiments/transfer.hpp"

#ifdef IMITATE_WITH_MPI
#include <mpi.h>
#endif

namespace imitate::cli {

namespace {

// Signal handlers can only reach global state: this flag is the one piece of it, and it only
// asks the runner to stop.
std::atomic<bool> g_stop{false};
extern "C" void onSignal(int) { g_stop.store(true); }

struct ExperimentArgs {
  std::string config, out, warm_start, proposal = "nearest";
  bool quick = false, resume = false, mpi = false, no_report = false;
  int jobs = 0;
};

}  // namespace

void registerExperimentCommands(CLI::App& app) {
  {
    auto a = std::make_shared<ExperimentArgs>();
    auto* sub = app.add_subcommand(
        "experiment",
        "Run an experiment protocol (default: the paper's, 23 starts x 12 runs x every method, "
        "cap 10,000 trials) in parallel, appending each finished cell to DIR/results.jsonl, then "
        "write the report. Ctrl-C stops cleanly; --resume continues.");
    sub->add_option("--config", a->config,
                    "Experiment spec YAML (default: the built-in paper spec)");
    sub->add_flag("--quick", a->quick, "The spec's quick variant (fewer starts, runs and trials)");
    sub->add_option("--out", a->out, "Output directory")->required();
    sub->add_option("--jobs,-j", a->jobs, "Worker threads (default: the number of cores)")
        ->transform(inRange<int>(OptionRange::closed(0, 1024)));
    sub->add_flag("--resume", a->resume, "Skip the cells already in DIR/results.jsonl");
    sub->add_flag("--mpi", a->mpi, "Run under mpirun: rank 0 hands out cells and writes");
    sub->add_flag("--no-report", a->no_report, "Do not write the report at the end");
    sub->add_option("--warm-start", a->warm_start,
                    "Suite specs: start every cell from this solution library's proposal for its "
                    "instance (as the spec's warm_start: {library: FILE})");
    sub->add_option("--warm-start-proposal", a->proposal, "nearest or regression")
        ->capture_default_str();
    addCommand(app, sub, [a]() {
      ExperimentSpec spec =
          a->config.empty() ? defaultExperimentSpec() : loadExperimentSpec(a->config);
      if (!a->warm_start.empty()) {
        if (!spec.suite)
          throw InputError(
              "--warm-start needs a suite spec (proposals come from an instance's "
              "features)");
        (void)parseProposalKind(a->proposal);
        spec.warm_start_library = a->warm_start;
        spec.warm_start_proposal = a->proposal;
      }
      if (a->quick) spec.makeQuick();
      RunnerOptions o;
      o.out_dir = a->out;
      o.jobs = a->jobs;
      o.resume = a->resume;
      o.stop = &g_stop;
      std::signal(SIGINT, onSignal);
      std::signal(SIGTERM, onSignal);
      RunOutcome r;
      bool writer = true;
      if (a->mpi) {
#ifdef IMITATE_WITH_MPI
        int provided = 0;
        MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
        int rank = 0;
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
        writer = rank == 0;
        o.progress = writer;
        try {
          r = runExperimentMpi(spec, o);
        } catch (...) {
          MPI_Abort(MPI_COMM_WORLD, 1);
          throw;
        }
        MPI_Finalize();
#else
        throw InputError("--mpi: this build has no MPI support");
#endif
      } else {
        r = runExperiment(spec, o);
      }
      if (!writer) return;
      std::cerr << "experiment: " << r.cells_run << " cells run, " << r.cells_skipped
                << " already done, " << r.cells_total << " in all; " << r.wall_time_s << " s\n";
      if (r.interrupted) {
        std::cerr << "experiment: interrupted; continue with --resume --out " << a->out << "\n";
        std::exit(130);
      }
      if (!a->no_report) {
        const ReportOutcome rep = writeReport(a->out);
        std::cout << rep.method_table << std::flush;
        std::cerr << "report: " << rep.report_path
                  << (rep.figures ? "" : " (figures skipped: no gnuplot)") << "\n";
      }
    });
  }
  {
    struct SuiteArgs {
      std::string config, out;
      bool quick = false;
      int jobs = 0;
    };
    auto a = std::make_shared<SuiteArgs>();
    auto* suite = app.add_subcommand(
        "suite", "Benchmark suites: scene families with randomised, certified instances");
    suite->require_subcommand(1);
    auto* sub = suite->add_subcommand(
        "generate",
        "Generate and certify a suite's instances (start and goal free, the DS alone fails, a "
        "collision-free joint path exists) and write each as a self-contained scene file under "
        "DIR/<family>/<arm>/, with DIR/index.jsonl and DIR/stats.json");
    sub->add_option("--config", a->config,
                    "Suite spec YAML (e.g. experiments/suites/standard.yaml)")
        ->required();
    sub->add_option("--out", a->out, "Output directory")->required();
    sub->add_flag("--quick", a->quick, "The spec's quick variant (fewer families and instances)");
    sub->add_option("--jobs,-j", a->jobs, "Worker threads (default: the number of cores)")
        ->transform(inRange<int>(OptionRange::closed(0, 1024)));
    addCommand(app, sub, [a]() {
      ExperimentSpec spec = loadExperimentSpec(a->config);
      if (!spec.suite) throw InputError(a->config + ": not a suite spec (no 'suite' section)");
      if (a->quick) spec.makeQuick();
      const std::filesystem::path index = std::filesystem::path(a->out) / "index.jsonl";
      if (std::filesystem::exists(index))
        throw InputError(index.string() + " already exists; use another --out");
      const int jobs = a->jobs > 0
                           ? a->jobs
                           : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
      const GeneratedSuite g = generateSuite(spec, jobs, &std::cerr);
      writeSuite(g, a->out);
      std::cout << g.instances.size() << " instances written to " << a->out << " in "
                << g.wall_time_s << " s\n";
    });
  }
  {
    struct TransferArgs {
      std::string config, out;
      bool quick = false;
      int jobs = 0, min_library = 10;
      bool same_method = false;
    };
    auto a = std::make_shared<TransferArgs>();
    CLI::App* suite = app.get_subcommand("suite");
    auto* sub = suite->add_subcommand(
        "transfer",
        "Reuse when the obstacle moves: learn each instance of the suite's families cold and "
        "warm-started from the solutions of the instances before it (nearest and regression "
        "proposals); writes DIR/transfer.md, transfer.jsonl, transfer.csv and library.jsonl");
    sub->add_option("--config", a->config,
                    "Suite spec YAML (e.g. experiments/suites/transfer.yaml)")
        ->required();
    sub->add_option("--out", a->out, "Output directory")->required();
    sub->add_flag("--quick", a->quick, "The spec's quick variant");
    sub->add_option("--jobs,-j", a->jobs, "Worker threads (default: the number of cores)")
        ->transform(inRange<int>(OptionRange::closed(0, 1024)));
    sub->add_option("--min-library", a->min_library,
                    "The summary's instances have at least this many earlier solutions")
        ->capture_default_str()
        ->transform(inRange<int>(OptionRange::closed(0, 100000)));
    sub->add_flag("--same-method-library", a->same_method,
                  "A method's warm runs use only its own earlier solutions (default: every "
                  "method's)");
    addCommand(app, sub, [a]() {
      ExperimentSpec spec = loadExperimentSpec(a->config);
      if (a->quick) spec.makeQuick();
      TransferOptions o;
      o.same_method_library = a->same_method;
      o.out_dir = a->out;
      o.jobs = a->jobs;
      o.min_library = a->min_library;
      const TransferOutcome t = runTransfer(spec, o);
      std::ifstream md(std::filesystem::path(a->out) / "transfer.md");
      std::string line;
      while (std::getline(md, line) && line.rfind("## ", 0) != 0) std::cout << line << "\n";
      std::cerr << "transfer: " << t.rows.size() << " runs in " << t.wall_time_s << " s; "
                << (std::filesystem::path(a->out) / "transfer.md").string() << "\n";
    });
  }
  {
    auto dir = std::make_shared<std::string>();
    auto* sub = app.add_subcommand(
        "report",
        "Write summary.csv, summary.json, report.md and the figures for a results directory.");
    sub->add_option("dir", *dir, "Results directory (with results.jsonl)")->required();
    addCommand(app, sub, [dir]() {
      const ReportOutcome rep = writeReport(*dir);
      std::cout << rep.method_table << std::flush;
      std::cerr << "report: " << rep.report_path
                << (rep.figures ? "" : " (figures skipped: no gnuplot)") << "\n";
    });
  }
}

}  // namespace imitate::cli
