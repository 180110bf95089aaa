#include "imitate/experiments/runner.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "git_revision.hpp"  // (generated at build time: IMITATE_GIT_REVISION)
#include "imitate/collision/scene.hpp"
#include "imitate/core/default_model.hpp"
#include "imitate/core/error.hpp"
#include "imitate/core/gmr.hpp"
#include "imitate/core/stable_hash.hpp"
#include "imitate/core/synthetic_demonstrator.hpp"
#include "imitate/core/trajectory_io.hpp"
#include "imitate/core/velocity_model.hpp"
#include "imitate/experiments/record.hpp"
#include "imitate/experiments/results_reader.hpp"
#include "imitate/experiments/solution_library.hpp"
#include "imitate/experiments/warm_start.hpp"
#include "runner_internal.hpp"

namespace imitate {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {
const SuiteInstance* suiteInstance(const ExperimentSpec& spec, const Cell& c) {
  if (!spec.suite) return nullptr;
  if (!spec.generated) throw InputError(spec.source + ": the suite's instances are not prepared");
  return &spec.generated->instances.at(static_cast<size_t>(c.start - 1));
}
}  // namespace

std::string cellKey(const ExperimentSpec& spec, const Cell& c) {
  if (const SuiteInstance* inst = suiteInstance(spec, c)) {
    const MethodSpec m = suiteMethod(spec, c.method, inst->arm);
    return m.name + "|" + json(m.options).dump() + "|" + inst->id + "|" + std::to_string(c.run);
  }
  const MethodSpec& m = spec.methods.at(c.method);
  return m.name + "|" + json(m.options).dump() + "|" + std::to_string(c.start) + "|" +
         std::to_string(c.run);
}

std::uint64_t cellSeed(const ExperimentSpec& spec, const Cell& c) {
  if (const SuiteInstance* inst = suiteInstance(spec, c))
    return deriveSeed(spec.seed, "instance=" + inst->id + "/run=" + std::to_string(c.run));
  return deriveSeed(spec.seed,
                    "start=" + std::to_string(c.start) + "/run=" + std::to_string(c.run));
}

std::vector<Cell> experimentCells(const ExperimentSpec& spec, int start_count) {
  std::vector<int> starts = spec.suite ? std::vector<int>() : spec.starts.indices;
  if (starts.empty())
    for (int i = 1; i <= start_count; ++i) starts.push_back(i);
  for (int s : starts)
    if (s < 1 || s > start_count)
      throw InputError(spec.source + ": field 'starts': start " + std::to_string(s) +
                       " is out of range (the scene has " + std::to_string(start_count) + ")");
  std::vector<Cell> cells;
  for (int m = 0; m < static_cast<int>(spec.methods.size()); ++m)
    for (int s : starts)
      for (int r = 1; r <= spec.runs; ++r) cells.push_back({m, s, r});
  return cells;
}

namespace {

std::string hostName() {
  char b[256] = {0};
  if (::gethostname(b, sizeof b - 1) != 0) return "unknown";
  return b;
}

std::string cpuName() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

}  // namespace

std::string isoNow() {
  const std::time_t t = std::time(nullptr);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return b;
}

ExperimentContext::ExperimentContext(const ExperimentSpec& s) : spec(s) {
  if (spec.suite) {
    if (!spec.generated) throw InputError(spec.source + ": the suite's instances are not prepared");
    // One model per arm (learned once), one factory per instance; the arm picks the variant.
    std::map<std::string, std::string> models;
    std::map<std::string, int> variants;
    for (const SuiteInstance& inst : spec.generated->instances) {
      if (!models.count(inst.arm)) {
        const Scene base = Scene::builtin(armModelScene(inst.arm));
        models[inst.arm] =
            velocityModelToJson(learnDefaultModel(base.arm, base.task, spec.setup.default_model));
        variants[inst.arm] = static_cast<int>(variants.size());
        std::vector<std::unique_ptr<Method>> ms;
        for (int m = 0; m < static_cast<int>(spec.methods.size()); ++m)
          ms.push_back(makeMethod(suiteMethod(spec, m, inst.arm)));
        methods.push_back(std::move(ms));
      }
      ProblemSetup setup = spec.setup;
      setup.scene_path.clear();
      setup.scene_yaml = inst.scene_yaml;
      setup.model_path.clear();
      setup.demos_csv.clear();
      setup.model_json = models[inst.arm];
      try {
        factories.push_back(std::make_unique<ProblemFactory>(setup));
      } catch (const InputError& e) {
        throw InputError("suite instance " + inst.id + ": " + e.what());
      }
      tasks.push_back({static_cast<int>(factories.size()) - 1, 1, variants[inst.arm]});
    }
  } else {
    factories.push_back(std::make_unique<ProblemFactory>(spec.setup, spec.starts.override_starts));
    for (int i = 1; i <= factories[0]->startCount(); ++i) tasks.push_back({0, i, 0});
    std::vector<std::unique_ptr<Method>> ms;
    for (const MethodSpec& m : spec.methods) ms.push_back(makeMethod(m));
    methods.push_back(std::move(ms));
  }
  cells = experimentCells(spec, static_cast<int>(tasks.size()));
  if (!spec.warm_start_library.empty()) {
    const SolutionLibrary lib = SolutionLibrary::load(spec.warm_start_library);
    const ProposalKind kind = parseProposalKind(spec.warm_start_proposal);
    for (const SuiteInstance& inst : spec.generated->instances) {
      try {
        proposals.push_back(lib.propose(inst.family, inst.arm, inst.features, kind));
      } catch (const InputError& e) {
        throw InputError(spec.warm_start_library + ": instance " + inst.id + ": " + e.what());
      }
    }
  }
  // Build every Problem up front (cheap), so workers only read. Each Problem is built as its
  // method requires (Method::requirements()).
  for (const Cell& c : cells) {
    const std::string key = std::to_string(c.method) + "|" + std::to_string(c.start);
    if (problems.count(key)) continue;
    const Task& t = tasks[static_cast<size_t>(c.start - 1)];
    const ProblemRequirements req =
        methods[static_cast<size_t>(t.variant)][c.method]->requirements();
    ProblemOptions o = spec.setup.options;
    req.apply(o);
    auto problem = factories[static_cast<size_t>(t.factory)]->make(t.start, o);
    req.check(*problem, spec.methods[c.method].name);
    problems[key] = std::move(problem);
  }
}

std::string ExperimentContext::headerLine(int workers, int ranks) const {
  json h;
  h["type"] = "header";
  h["format"] = "imitate-results/1";
  h["spec"] = json::parse(spec.toJson());
  h["spec_hash"] = fnv1a64Hex(spec.toJson());
  h["started"] = isoNow();
  h["host"] = hostName();
  h["cpu"] = cpuName();
  h["workers"] = workers;
  h["mpi_ranks"] = ranks;
  h["git_revision"] = IMITATE_GIT_REVISION;
  h["versions"] = {
      {"imitate", "0.1.0"},
      {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                    "." + std::to_string(EIGEN_MINOR_VERSION)},
      {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                            std::to_string(NLOHMANN_JSON_VERSION_MINOR)},
      {"compiler", __VERSION__}};
  h["cells"] = cells.size();
  return h.dump();
}

// Runs one cell; returns its record line, or "" when it was cancelled.
std::string ExperimentContext::runCell(const Cell& c, const std::atomic<bool>* stop) const {
  const auto& problem = problems.at(std::to_string(c.method) + "|" + std::to_string(c.start));
  const Task& t = tasks[static_cast<size_t>(c.start - 1)];
  const Method* method = methods[static_cast<size_t>(t.variant)][c.method].get();
  Budget budget = spec.budget;
  budget.cancel = stop;
  const std::uint64_t seed = cellSeed(spec, c);
  Rng rng(seed);
  Summary s;
  if (!proposals.empty()) {
    // A non-owning view of the shared method for the wrapper.
    const std::shared_ptr<const Method> inner(method, [](const Method*) {});
    s = WarmStartMethod(inner, proposals[static_cast<size_t>(c.start - 1)])
            .solve(*problem, budget, rng);
  } else {
    s = method->solve(*problem, budget, rng);
  }
  if (s.status == Status::kCancelled) return "";
  CellInfo info;
  info.key = cellKey(spec, c);
  info.method = spec.methods[c.method].name;
  info.options = method->options();
  info.start = c.start;
  info.run = c.run;
  info.seed = seed;
  info.keep_path = c.run == 1;
  if (spec.suite) {
    const SuiteInstance& inst = spec.generated->instances.at(static_cast<size_t>(c.start - 1));
    info.suite = true;
    info.family = inst.family;
    info.arm = inst.arm;
    info.instance = inst.id;
  }
  return cellRecord(info, s, *problem);
}

// The inputs the report's figures need, written once (they are deterministic): the resolved
// scene, the demonstrations the default model was learned from, and the model's GMR profile.
void writeInputs(const ExperimentContext& ctx, const std::string& dir) {
  const fs::path d(dir);
  if (ctx.spec.suite) return;  // each instance is its own scene file (DIR/instances)
  const ProblemFactory& factory = *ctx.factories.front();
  if (!fs::exists(d / "scene.json")) {
    std::ofstream(d / "scene.json") << sceneToJson(factory.scene()) << '\n';
  }
  if (!fs::exists(d / "model.json"))
    saveVelocityModel(factory.model(), (d / "model.json").string());
  if (!fs::exists(d / "profile.csv")) {
    const VelocityModel& m = factory.model();
    const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(151, 0.0, m.duration);
    writeProfileCsv(Gmr(m.gmm).table(t), (d / "profile.csv").string());
  }
  if (!fs::exists(d / "demos.csv") && !ctx.spec.setup.demos_csv.empty()) {
    fs::copy_file(ctx.spec.setup.demos_csv, d / "demos.csv");
  } else if (!fs::exists(d / "demos.csv") && ctx.spec.setup.model_path.empty() &&
             ctx.spec.setup.model_json.empty()) {
    const Scene& sc = factory.scene();
    const auto& dm = ctx.spec.setup.default_model;
    writeDemoCsv(synthesizeDemonstrations(sc.arm, sc.task, dm.demos, dm.demo_seed),
                 (d / "demos.csv").string());
  }
}

std::string prepareOutput(const ExperimentContext& ctx, const RunnerOptions& o, int workers,
                          int ranks, std::set<std::string>& done, long& skipped) {
  if (o.out_dir.empty()) throw InputError("--out DIR is required");
  fs::create_directories(o.out_dir);
  writeInputs(ctx, o.out_dir);
  const std::string path = (fs::path(o.out_dir) / "results.jsonl").string();
  const bool exists = fs::exists(path) && fs::file_size(path) > 0;
  if (exists && !o.resume)
    throw InputError(path +
                     " already holds results: pass --resume to continue it, or another --out");
  if (exists) {
    // A line that is not JSON, other than a torn last one, is an error naming it: only a killed
    // write is repaired.
    const StoredResults st = readResults(path, OnBadLine::kThrow);
    dropTornLastLine(st);
    if (st.torn_last_line)
      std::cerr << "resume: dropped 1 torn line at the end of " << path << "\n";
    if (!st.header.empty()) {
      const json h = json::parse(st.header);
      if (h.value("spec", json()) != json::parse(ctx.spec.toJson()))
        throw InputError(path + " was written by a different experiment spec; use another --out");
    }
    std::set<std::string> keys;
    for (const Cell& c : ctx.cells) keys.insert(cellKey(ctx.spec, c));
    for (const auto& r : st.records) {
      const std::string k = json::parse(r.text).value("key", "");
      if (keys.count(k)) done.insert(k);
    }
    skipped = static_cast<long>(done.size());
    if (st.header.empty()) Appender(path).append(ctx.headerLine(workers, ranks));
  } else {
    Appender(path).append(ctx.headerLine(workers, ranks));
  }
  return path;
}

void checkOutputFree(const RunnerOptions& o) {
  if (o.out_dir.empty()) throw InputError("--out DIR is required");
  const fs::path path = fs::path(o.out_dir) / "results.jsonl";
  if (!o.resume && fs::exists(path) && fs::file_size(path) > 0)
    throw InputError(path.string() +
                     " already holds results: pass --resume to continue it, or another --out");
}

RunOutcome runExperiment(const ExperimentSpec& spec_in, const RunnerOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  int jobs =
      o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  ExperimentSpec spec = spec_in;
  if (spec.suite && !spec.generated) {
    checkOutputFree(o);
    prepareSuiteInstances(spec, jobs, o.out_dir, /*write=*/true, o.progress ? &std::cerr : nullptr);
  }
  const ExperimentContext ctx(spec);
  RunOutcome out;
  out.cells_total = static_cast<long>(ctx.cells.size());
  std::set<std::string> done;
  const std::string path = prepareOutput(ctx, o, jobs, 1, done, out.cells_skipped);
  std::vector<Cell> todo;
  for (const Cell& c : ctx.cells)
    if (!done.count(cellKey(spec, c))) todo.push_back(c);
  Appender results(path);
  Progress progress(out.cells_total, out.cells_skipped, o.progress, o.progress_interval_s);
  std::atomic<size_t> next{0};
  std::atomic<long> ran{0};
  std::mutex err_mu;
  std::string first_error;
  auto stopping = [&] { return o.stop && o.stop->load(); };
  auto worker = [&]() {
    for (;;) {
      if (stopping()) return;
      const size_t i = next.fetch_add(1);
      if (i >= todo.size()) return;
      try {
        const std::string line = ctx.runCell(todo[i], o.stop);
        if (line.empty()) return;  // cancelled
        results.append(line);
        ++ran;
        progress.cellDone(json::parse(line).value("success", false));
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(err_mu);
        if (first_error.empty()) first_error = cellKey(spec, todo[i]) + ": " + e.what();
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < std::min<int>(jobs, std::max<size_t>(todo.size(), 1)); ++w)
    pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  progress.finish();
  if (!first_error.empty()) throw InputError("experiment cell failed: " + first_error);
  out.cells_run = ran;
  out.successes = progress.successes();
  out.interrupted = stopping() && out.cells_skipped + out.cells_run < out.cells_total;
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace imitate
