// The experiment harness: run a spec, read its records back, write its report.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include "bindings.hpp"
#include "convert.hpp"
#include "imitate/experiments/experiment_spec.hpp"
#include "imitate/experiments/report.hpp"
#include "imitate/experiments/results_reader.hpp"
#include "imitate/experiments/runner.hpp"
#include "interruptible.hpp"

namespace imitate::py_bind {

void bindExperiments(py::module_& m) {
  m.def(
      "_run_experiment",
      [](const std::string& spec_path, const std::string& spec_yaml, const std::string& base_dir,
         const std::string& out, int jobs, bool resume, bool quick, bool report, bool progress) {
        ExperimentSpec spec;
        if (!spec_yaml.empty()) {
          spec = parseExperimentSpec(spec_yaml, "<string>", base_dir.empty() ? "." : base_dir);
        } else if (spec_path.empty()) {
          spec = defaultExperimentSpec();
        } else {
          requireFile(spec_path, "experiment spec");
          spec = loadExperimentSpec(spec_path);
        }
        if (quick) spec.makeQuick();
        if (out.empty()) throw py::value_error("out: expected a results directory");
        if (jobs < 0 || jobs > 1024)
          throw py::value_error("jobs: expected an integer in [0, 1024], got " +
                                std::to_string(jobs));
        RunnerOptions o;
        o.out_dir = out;
        o.jobs = jobs;
        o.resume = resume;
        o.progress = progress;
        std::atomic<bool> stop{false};
        o.stop = &stop;
        RunOutcome r;
        ReportOutcome rep;
        runInterruptible(stop, [&] {
          r = runExperiment(spec, o);
          if (report && !r.interrupted) rep = writeReport(out);
        });
        py::dict d;
        d["cells_total"] = r.cells_total;
        d["cells_skipped"] = r.cells_skipped;
        d["cells_run"] = r.cells_run;
        d["successes"] = r.successes;
        d["interrupted"] = r.interrupted;
        d["wall_time_s"] = r.wall_time_s;
        d["results"] = (std::filesystem::path(out) / "results.jsonl").string();
        d["report"] = rep.report_path.empty() ? py::object(py::none()) : py::cast(rep.report_path);
        return d;
      },
      py::arg("spec_path"), py::arg("spec_yaml"), py::arg("base_dir"), py::arg("out"),
      py::arg("jobs"), py::arg("resume"), py::arg("quick"), py::arg("report"), py::arg("progress"));

  m.def(
      "_read_results",
      [](const std::string& dir) {
        const std::string path = (std::filesystem::path(dir) / "results.jsonl").string();
        requireFile(path, "results file");
        const StoredResults s = readResults(path);
        std::vector<std::string> records;
        records.reserve(s.records.size());
        for (const auto& r : s.records) records.push_back(r.text);
        return py::make_tuple(s.header, records, s.droppedLines());
      },
      py::arg("dir"));

  m.def(
      "write_report",
      [](const std::filesystem::path& dir_path) {
        const std::string dir = dir_path.string();
        requireFile((std::filesystem::path(dir) / "results.jsonl").string(), "results file");
        ReportOutcome rep;
        {
          py::gil_scoped_release release;
          rep = writeReport(dir);
        }
        py::dict d;
        d["report"] = rep.report_path;
        d["method_table"] = rep.method_table;
        d["figures"] = rep.figures;
        return d;
      },
      py::arg("dir"),
      "Writes summary.csv, summary.json, report.md and the figures for a results directory.");
}

}  // namespace imitate::py_bind
