#include "imitate/experiments/experiment_spec.hpp"

#include "imitate/collision/scene.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "imitate/core/error.hpp"
#include "problem_options_json.hpp"

namespace imitate {

namespace {

const char* kDefaultYaml =
    R"(# The paper's protocol (IROS 2007, section III-A2): the box task with one obstacle, 23 starts
# on a vertical line (1 = lowest), 12 runs per start, a cap of 10,000 trials; every method of the
# comparison on the same starts, seeds and budget.
name: paper
scene: default
demos: {count: 26, seed: 1}
model: {components: 6, samples: 100, init: slices}
problem: {contact: block, dt: 0.02, alpha: 8.0, beta: 2.0, horizon: fixed, settle_time: 1.0,
          ds_mode: modulated, stop_at_contact: true, c1: 0.05, c2: 20.0, c3: 200.0,
          scale_final_by_steps: false, success_epsilon: 0.01, variance: paper}
starts: all
runs: 12
budget: {trials: 10000, rollouts: 0, wall_time_s: 0}
seed: 1
methods:
  - ds-only
  - nac
  - nac-no-ds
  - nlopt:LN_COBYLA
  - nlopt:LN_SBPLX
  - nlopt:GN_CRS2_LM
  - ipopt
  - ompl:RRTConnect:projected
  - ompl+nac
  - pibb
  - power
  - cmaes
  - xnes
  # Reactive avoidance by DS modulation (Khansari-Zadeh and Billard 2012): zero trials, and
  # CMA-ES learning the means with modulation in every rollout.
  - modulation
  - modulation+cmaes
quick: {starts: {indices: [1, 9, 16, 20]}, runs: 2, budget: {trials: 2000}}
)";

struct Ctx {
  std::string source;
  std::string where(const YAML::Node& n, const std::string& field) const {
    const auto m = n.Mark();
    std::string s = source;
    if (m.line >= 0) s += ":" + std::to_string(m.line + 1);
    return s + ": field '" + field + "'";
  }
};

// A mapping's key as text: a list, a mapping or a null as a key is an error, not a
// yaml-cpp conversion exception.
std::string keyText(const Ctx& c, const YAML::Node& key, const std::string& parent) {
  if (!key.IsScalar())
    throw InputError(c.where(key, parent.empty() ? "(top level)" : parent) +
                     " has a key that is not a name (" +
                     (key.IsSequence() ? "a list"
                      : key.IsMap()    ? "a mapping"
                                       : "empty") +
                     ")");
  return key.Scalar();
}

void checkKeys(const Ctx& c, const YAML::Node& map, const std::string& field,
               const std::set<std::string>& allowed) {
  if (!map.IsMap()) throw InputError(c.where(map, field) + " must be a mapping");
  for (const auto& kv : map) {
    const std::string key = keyText(c, kv.first, field);
    if (!allowed.count(key)) {
      std::string valid;
      for (const auto& a : allowed) valid += (valid.empty() ? "" : ", ") + a;
      throw InputError(c.where(kv.first, field.empty() ? key : field + "." + key) +
                       " is unknown; valid: " + valid);
    }
  }
}

template <typename T>
T scalar(const Ctx& c, const YAML::Node& n, const std::string& field) {
  if (!n.IsScalar()) throw InputError(c.where(n, field) + " must be a scalar");
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(c.where(n, field) + " has the wrong type: '" + n.Scalar() + "'");
  }
}

double number(const Ctx& c, const YAML::Node& n, const std::string& field) {
  const double v = scalar<double>(c, n, field);
  if (!std::isfinite(v)) throw InputError(c.where(n, field) + " is not finite");
  return v;
}

long integer(const Ctx& c, const YAML::Node& n, const std::string& field, long lo, long hi) {
  const double v = number(c, n, field);
  if (v != std::floor(v) || v < lo || v > hi)
    throw InputError(c.where(n, field) + " must be an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  return static_cast<long>(v);
}

Eigen::VectorXd vector(const Ctx& c, const YAML::Node& n, const std::string& field, int size) {
  if (!n.IsSequence() || (size > 0 && static_cast<int>(n.size()) != size))
    throw InputError(c.where(n, field) + " must be a list of " +
                     (size > 0 ? std::to_string(size) + " " : "") + "numbers");
  Eigen::VectorXd v(n.size());
  for (size_t i = 0; i < n.size(); ++i)
    v[i] = number(c, n[i], field + "[" + std::to_string(i) + "]");
  return v;
}

StartSelection parseStarts(const Ctx& c, const YAML::Node& n, const std::string& field) {
  StartSelection sel;
  if (n.IsScalar()) {
    if (n.Scalar() != "all") throw InputError(c.where(n, field) + " must be 'all' or a mapping");
    return sel;
  }
  checkKeys(c, n, field, {"indices", "line", "points", "postures"});
  if (n.size() != 1)
    throw InputError(c.where(n, field) + " takes exactly one of indices, line, points, postures");
  if (n["indices"]) {
    const YAML::Node& l = n["indices"];
    if (!l.IsSequence() || l.size() == 0)
      throw InputError(c.where(l, field + ".indices") + " must be a non-empty list");
    for (size_t i = 0; i < l.size(); ++i)
      sel.indices.push_back(static_cast<int>(integer(c, l[i], field + ".indices", 1, 100000)));
    return sel;
  }
  ReachingTask task = ReachingTask::paperDefault();
  task.start_points.clear();
  task.start_postures.clear();
  if (n["line"]) {
    const YAML::Node& l = n["line"];
    checkKeys(c, l, field + ".line", {"from", "to", "count"});
    for (const char* k : {"from", "to", "count"})
      if (!l[k]) throw InputError(c.where(l, field + ".line") + ": missing field '" + k + "'");
    task.line_from = vector(c, l["from"], field + ".line.from", 3);
    task.line_to = vector(c, l["to"], field + ".line.to", 3);
    task.line_count = static_cast<int>(integer(c, l["count"], field + ".line.count", 1, 100000));
  } else if (n["points"]) {
    const YAML::Node& l = n["points"];
    if (!l.IsSequence() || l.size() == 0)
      throw InputError(c.where(l, field + ".points") + " must be a non-empty list");
    for (size_t i = 0; i < l.size(); ++i)
      task.start_points.push_back(vector(c, l[i], field + ".points[" + std::to_string(i) + "]", 3));
  } else {
    const YAML::Node& l = n["postures"];
    if (!l.IsSequence() || l.size() == 0)
      throw InputError(c.where(l, field + ".postures") + " must be a non-empty list");
    for (size_t i = 0; i < l.size(); ++i)
      task.start_postures.push_back(
          vector(c, l[i], field + ".postures[" + std::to_string(i) + "]", 0));
  }
  sel.override_starts = task;
  return sel;
}

void parseBudget(const Ctx& c, const YAML::Node& n, const std::string& field, Budget& b) {
  checkKeys(c, n, field, {"trials", "rollouts", "wall_time_s"});
  if (n["trials"]) b.max_trials = integer(c, n["trials"], field + ".trials", 1, 1000000000);
  if (n["rollouts"]) b.max_rollouts = integer(c, n["rollouts"], field + ".rollouts", 0, 1000000000);
  if (n["wall_time_s"]) {
    b.max_wall_time_s = number(c, n["wall_time_s"], field + ".wall_time_s");
    if (b.max_wall_time_s < 0)
      throw InputError(c.where(n["wall_time_s"], field + ".wall_time_s") + " must be >= 0");
  }
}

std::string resolvePath(const std::string& base_dir, const std::string& p) {
  if (p.empty() || p == "default") return "";
  // A built-in scene's name stays a name (resolveScene knows it).
  for (const auto& name : Scene::builtinNames())
    if (p == name) return p;
  const std::filesystem::path path(p);
  return path.is_absolute() ? p : (std::filesystem::path(base_dir) / path).string();
}

}  // namespace

const char* defaultExperimentYaml() { return kDefaultYaml; }

ExperimentSpec parseExperimentSpec(const std::string& yaml, const std::string& source,
                                   const std::string& base_dir) {
  const Ctx c{source};
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) +
                     ": YAML syntax error: " + e.msg);
  }
  ExperimentSpec s;
  s.source = source;
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  checkKeys(c, root, "",
            {"name", "scene", "demos", "model", "problem", "starts", "runs", "budget", "seed",
             "methods", "quick"});
  if (root["name"]) s.name = scalar<std::string>(c, root["name"], "name");
  if (root["scene"])
    s.setup.scene_path = resolvePath(base_dir, scalar<std::string>(c, root["scene"], "scene"));
  if (root["demos"]) {
    const YAML::Node& d = root["demos"];
    checkKeys(c, d, "demos", {"count", "seed", "csv"});
    if (d["csv"])
      s.setup.demos_csv = resolvePath(base_dir, scalar<std::string>(c, d["csv"], "demos.csv"));
    if (d["count"])
      s.setup.default_model.demos.count =
          static_cast<int>(integer(c, d["count"], "demos.count", 1, 100000));
    if (d["seed"])
      s.setup.default_model.demo_seed =
          static_cast<std::uint64_t>(integer(c, d["seed"], "demos.seed", 0, (1L << 62)));
  }
  if (root["model"]) {
    const YAML::Node& m = root["model"];
    checkKeys(c, m, "model", {"file", "components", "samples", "init", "regularization"});
    if (m["file"])
      s.setup.model_path = resolvePath(base_dir, scalar<std::string>(c, m["file"], "model.file"));
    if (m["components"])
      s.setup.default_model.fit.components =
          static_cast<int>(integer(c, m["components"], "model.components", 1, 1000));
    if (m["samples"])
      s.setup.default_model.align.samples =
          static_cast<int>(integer(c, m["samples"], "model.samples", 0, 1000000));
    if (m["regularization"])
      s.setup.default_model.fit.regularization =
          number(c, m["regularization"], "model.regularization");
    if (m["init"]) {
      const std::string init = scalar<std::string>(c, m["init"], "model.init");
      if (init != "slices" && init != "kmeans")
        throw InputError(c.where(m["init"], "model.init") + " must be slices or kmeans");
      s.setup.default_model.fit.init = init == "kmeans" ? GmmInit::kKMeans : GmmInit::kTimeSlices;
    }
  }
  if (root["problem"]) {
    // Keys and values are the problem option table's (problem_options.hpp).
    const YAML::Node& p = root["problem"];
    const auto& table = problemSetupOptionTable();
    if (!p.IsMap()) throw InputError(c.where(p, "problem") + " must be a mapping");
    for (const auto& kv : p) {
      const std::string key = keyText(c, kv.first, "problem");
      const std::string field = "problem." + key;
      if (!table.has(key))
        throw InputError(c.where(kv.first, field) + " is unknown; valid: " + table.keyList());
      const std::string text = scalar<std::string>(c, kv.second, field);
      try {
        table.set(s.setup, key, text);
      } catch (const InputError& e) {
        throw InputError(c.where(kv.second, field) + ": " + e.what());
      }
    }
    std::string why;
    if (!table.validate(s.setup, &why)) throw InputError(c.where(p, "problem") + ": " + why);
  }
  if (root["starts"]) s.starts = parseStarts(c, root["starts"], "starts");
  if (root["runs"]) s.runs = static_cast<int>(integer(c, root["runs"], "runs", 1, 100000));
  if (root["budget"]) parseBudget(c, root["budget"], "budget", s.budget);
  if (root["seed"])
    s.seed = static_cast<std::uint64_t>(integer(c, root["seed"], "seed", 0, (1L << 62)));
  if (root["methods"]) {
    const YAML::Node& ms = root["methods"];
    if (!ms.IsSequence() || ms.size() == 0)
      throw InputError(c.where(ms, "methods") + " must be a non-empty list");
    for (size_t i = 0; i < ms.size(); ++i) {
      const std::string f = "methods[" + std::to_string(i) + "]";
      MethodSpec m;
      if (ms[i].IsScalar()) {
        m.name = ms[i].Scalar();
      } else {
        checkKeys(c, ms[i], f, {"name", "options"});
        if (!ms[i]["name"]) throw InputError(c.where(ms[i], f) + ": missing field 'name'");
        m.name = scalar<std::string>(c, ms[i]["name"], f + ".name");
        if (ms[i]["options"]) {
          const YAML::Node& o = ms[i]["options"];
          if (!o.IsMap()) throw InputError(c.where(o, f + ".options") + " must be a mapping");
          for (const auto& kv : o) {
            const std::string key = keyText(c, kv.first, f + ".options");
            m.options[key] = scalar<std::string>(c, kv.second, f + ".options." + key);
          }
        }
      }
      try {
        (void)makeMethod(m);  // validates the name and the options now, not mid-run
      } catch (const InputError& e) {
        throw InputError(c.where(ms[i], f) + ": " + e.what());
      }
      s.methods.push_back(m);
    }
  }
  if (root["quick"]) {
    const YAML::Node& q = root["quick"];
    checkKeys(c, q, "quick", {"starts", "runs", "budget"});
    if (q["starts"]) s.quick_starts = parseStarts(c, q["starts"], "quick.starts");
    if (q["runs"]) s.quick_runs = static_cast<int>(integer(c, q["runs"], "quick.runs", 1, 100000));
    if (q["budget"]) {
      Budget b = s.budget;
      parseBudget(c, q["budget"], "quick.budget", b);
      s.quick_budget = b;
    }
  }
  if (s.methods.empty()) throw InputError(source + ": field 'methods' is missing or empty");
  return s;
}

ExperimentSpec loadExperimentSpec(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open experiment spec");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseExperimentSpec(ss.str(), path, std::filesystem::path(path).parent_path().string());
}

ExperimentSpec defaultExperimentSpec() {
  return parseExperimentSpec(kDefaultYaml, "built-in paper spec");
}

void ExperimentSpec::makeQuick() {
  if (quick_starts) starts = *quick_starts;
  runs = quick_runs;
  if (quick_budget) budget = *quick_budget;
  name += "-quick";
}

std::string ExperimentSpec::toJson() const {
  nlohmann::json j;
  j["name"] = name;
  j["scene"] = setup.scene_path.empty() ? "default" : setup.scene_path;
  j["model"] = setup.model_path.empty() ? "default" : setup.model_path;
  j["demos"] = {{"count", setup.default_model.demos.count},
                {"seed", setup.default_model.demo_seed},
                {"csv", setup.demos_csv}};
  j["fit"] = {{"components", setup.default_model.fit.components},
              {"samples", setup.default_model.align.samples},
              {"init", setup.default_model.fit.init == GmmInit::kKMeans ? "kmeans" : "slices"},
              {"regularization", setup.default_model.fit.regularization}};
  j["problem"] = problemOptionsJson(setup);
  j["starts"] = starts.indices.empty() ? nlohmann::json("all") : nlohmann::json(starts.indices);
  j["custom_starts"] = starts.override_starts.has_value();
  j["runs"] = runs;
  j["budget"] = {{"trials", budget.max_trials},
                 {"rollouts", budget.max_rollouts},
                 {"wall_time_s", budget.max_wall_time_s}};
  j["seed"] = seed;
  nlohmann::json ms = nlohmann::json::array();
  for (const auto& m : methods) ms.push_back({{"name", m.name}, {"options", m.options}});
  j["methods"] = ms;
  return j.dump();
}

}  // namespace imitate
