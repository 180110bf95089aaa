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
#include "imitate/experiments/solution_library.hpp"
#include "imitate/experiments/transfer.hpp"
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

  py::class_<SolutionLibrary>(m, "SolutionLibrary",
                              "Adapted solutions keyed by their instance's features, and "
                              "warm-start proposals from them (solution_library.hpp).")
      .def(py::init<>())
      .def_static(
          "load",
          [](const std::filesystem::path& path) { return SolutionLibrary::load(path.string()); },
          py::arg("path"), "Reads a library (JSON lines imitate-solution/1).")
      .def(
          "save",
          [](const SolutionLibrary& l, const std::filesystem::path& p) { l.save(p.string()); },
          py::arg("path"))
      .def(
          "add",
          [](SolutionLibrary& l, const std::string& family, const std::string& arm,
             py::handle features, py::handle means, const std::string& instance,
             const std::string& method, py::handle start, long trials, bool verified) {
            StoredSolution s;
            s.family = family;
            s.arm = arm;
            s.instance = instance;
            s.method = method;
            const Eigen::VectorXd f = toVector(features, "features");
            const Eigen::VectorXd m = toVector(means, "means");
            s.features.assign(f.data(), f.data() + f.size());
            s.means.assign(m.data(), m.data() + m.size());
            if (!start.is_none()) {
              const Eigen::VectorXd q = toVector(start, "start");
              s.start.assign(q.data(), q.data() + q.size());
            }
            s.trials = trials;
            s.verified = verified;
            l.add(std::move(s));
          },
          py::arg("family"), py::arg("arm"), py::arg("features"), py::arg("means"),
          py::arg("instance") = "", py::arg("method") = "", py::arg("start") = py::none(),
          py::arg("trials") = 0, py::arg("verified") = false,
          "Stores a solution: the instance's features and the adapted means (K*n,).")
      .def(
          "propose",
          [](const SolutionLibrary& l, const std::string& family, const std::string& arm,
             py::handle features, const std::string& kind) {
            const Eigen::VectorXd f = toVector(features, "features");
            return fromVector(l.propose(family, arm,
                                        std::vector<double>(f.data(), f.data() + f.size()),
                                        parseProposalKind(kind)));
          },
          py::arg("family"), py::arg("arm"), py::arg("features"), py::arg("kind") = "nearest",
          "Initial means (K*n,) for an instance with these features: 'nearest' or 'regression'.")
      .def("count", &SolutionLibrary::count, py::arg("family"), py::arg("arm"))
      .def("__len__", [](const SolutionLibrary& l) { return l.entries().size(); })
      .def_property_readonly(
          "entries",
          [](const SolutionLibrary& l) {
            py::list out;
            for (const auto& e : l.entries()) {
              py::dict d;
              d["family"] = e.family;
              d["arm"] = e.arm;
              d["instance"] = e.instance;
              d["method"] = e.method;
              d["features"] = e.features;
              d["start"] = e.start;
              d["means"] = e.means;
              d["trials"] = e.trials;
              d["verified"] = e.verified;
              out.append(d);
            }
            return out;
          },
          "the entries as dicts");

  m.def(
      "_run_transfer",
      [](const std::string& spec_path, const std::string& out, int jobs, bool quick,
         int min_library, bool same_method) {
        requireFile(spec_path, "suite spec");
        ExperimentSpec spec = loadExperimentSpec(spec_path);
        if (quick) spec.makeQuick();
        TransferOptions o;
        o.out_dir = out;
        o.jobs = jobs;
        o.min_library = min_library;
        o.same_method_library = same_method;
        o.progress = false;
        TransferOutcome t;
        {
          py::gil_scoped_release release;
          t = runTransfer(spec, o);
        }
        py::list rows;
        for (const auto& r : t.rows) {
          py::dict d;
          d["family"] = r.family;
          d["arm"] = r.arm;
          d["instance"] = r.instance;
          d["index"] = r.index;
          d["method"] = r.method;
          d["mode"] = r.mode;
          d["library_size"] = r.library_size;
          d["success"] = r.success;
          d["trials"] = r.trials;
          d["proposal_success"] = r.proposal_success;
          rows.append(d);
        }
        py::dict d;
        d["rows"] = rows;
        d["wall_time_s"] = t.wall_time_s;
        d["report"] = (std::filesystem::path(out) / "transfer.md").string();
        d["library"] = (std::filesystem::path(out) / "library.jsonl").string();
        return d;
      },
      py::arg("spec_path"), py::arg("out"), py::arg("jobs"), py::arg("quick"),
      py::arg("min_library"), py::arg("same_method"));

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
