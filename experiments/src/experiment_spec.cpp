#include "imitate/experiments/experiment_spec.hpp"

#include "imitate/collision/scene.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "imitate/core/error.hpp"
#include "imitate/core/stable_hash.hpp"
#include "imitate/experiments/solution_library.hpp"
#include "problem_options_json.hpp"
#include "yaml_fields.hpp"

namespace imitate {

namespace {

using namespace yaml_fields;  // NOLINT: the shared field readers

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

std::vector<MethodSpec> parseMethods(const Ctx& c, const YAML::Node& ms, const std::string& field) {
  std::vector<MethodSpec> out;
  if (!ms.IsSequence() || ms.size() == 0)
    throw InputError(c.where(ms, field) + " must be a non-empty list");
  for (size_t i = 0; i < ms.size(); ++i) {
    const std::string f = field + "[" + std::to_string(i) + "]";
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
    out.push_back(m);
  }
  return out;
}

std::vector<std::string> names(const Ctx& c, const YAML::Node& n, const std::string& field) {
  if (!n.IsSequence() || n.size() == 0)
    throw InputError(c.where(n, field) + " must be a non-empty list of names");
  std::vector<std::string> out;
  for (size_t i = 0; i < n.size(); ++i)
    out.push_back(scalar<std::string>(c, n[i], field + "[" + std::to_string(i) + "]"));
  return out;
}

SuiteSpec parseSuite(const Ctx& c, const YAML::Node& n, const std::string& base_dir) {
  SuiteSpec su;
  checkKeys(
      c, n, "suite",
      {"families", "arms", "instances", "max_draws", "certify", "method_options", "instances_dir"});
  if (!n["families"]) throw InputError(c.where(n, "suite") + ": missing field 'families'");
  for (const auto& f : names(c, n["families"], "suite.families")) {
    const bool is_path =
        f.find('/') != std::string::npos || (f.size() > 5 && f.substr(f.size() - 5) == ".yaml");
    std::filesystem::path p =
        is_path ? std::filesystem::path(f) : std::filesystem::path("families") / (f + ".yaml");
    if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
    try {
      su.families.push_back(loadSuiteFamily(p.string()));
    } catch (const InputError& e) {
      throw InputError(c.where(n["families"], "suite.families") + ": " + e.what());
    }
    for (size_t k = 0; k + 1 < su.families.size(); ++k)
      if (su.families[k].name == su.families.back().name)
        throw InputError(c.where(n["families"], "suite.families") + ": family '" +
                         su.families.back().name + "' is listed twice");
  }
  if (n["arms"]) su.arms = names(c, n["arms"], "suite.arms");
  for (const auto& a : su.arms) {
    try {
      (void)armModelScene(a);
    } catch (const InputError& e) {
      throw InputError(c.where(n["arms"], "suite.arms") + ": " + e.what());
    }
    for (const auto& fam : su.families)
      if (std::find(fam.arms.begin(), fam.arms.end(), a) == fam.arms.end())
        throw InputError(c.where(n["arms"], "suite.arms") + ": family '" + fam.name + "' (" +
                         fam.source + ") has no template for arm '" + a + "'");
  }
  if (n["instances"])
    su.instances = static_cast<int>(integer(c, n["instances"], "suite.instances", 1, 100000));
  if (n["max_draws"])
    su.max_draws = static_cast<int>(integer(c, n["max_draws"], "suite.max_draws", 0, 10000000));
  if (n["certify"]) {
    const YAML::Node& ce = n["certify"];
    checkKeys(c, ce, "suite.certify", {"planning_time", "validity_checks", "attempts", "recheck"});
    if (ce["planning_time"]) {
      su.certify.planning_time_s = number(c, ce["planning_time"], "suite.certify.planning_time");
      if (!(su.certify.planning_time_s > 0))
        throw InputError(c.where(ce["planning_time"], "suite.certify.planning_time") +
                         " must be > 0");
    }
    if (ce["validity_checks"])
      su.certify.validity_checks =
          integer(c, ce["validity_checks"], "suite.certify.validity_checks", 1, 1000000000);
    if (ce["attempts"])
      su.certify.attempts =
          static_cast<int>(integer(c, ce["attempts"], "suite.certify.attempts", 1, 1000));
    if (ce["recheck"]) {
      su.certify.recheck_resolution = number(c, ce["recheck"], "suite.certify.recheck");
      if (!(su.certify.recheck_resolution > 0))
        throw InputError(c.where(ce["recheck"], "suite.certify.recheck") + " must be > 0");
    }
  }
  if (n["method_options"]) {
    const YAML::Node& mo = n["method_options"];
    if (!mo.IsMap()) throw InputError(c.where(mo, "suite.method_options") + " must be a mapping");
    for (const auto& arm : mo) {
      const std::string a = keyText(c, arm.first, "suite.method_options");
      const std::string fa = "suite.method_options." + a;
      if (!arm.second.IsMap()) throw InputError(c.where(arm.second, fa) + " must be a mapping");
      for (const auto& m : arm.second) {
        const std::string name = keyText(c, m.first, fa);
        const std::string fm = fa + "." + name;
        if (!m.second.IsMap()) throw InputError(c.where(m.second, fm) + " must be a mapping");
        auto& opts = su.method_options[a][name];
        for (const auto& kv : m.second) {
          const std::string key = keyText(c, kv.first, fm);
          opts[key] = scalar<std::string>(c, kv.second, fm + "." + key);
        }
        MethodSpec probe{name, opts};
        try {
          (void)makeMethod(probe);
        } catch (const InputError& e) {
          throw InputError(c.where(m.second, fm) + ": " + e.what());
        }
      }
    }
  }
  if (n["instances_dir"]) {
    const std::filesystem::path d(
        scalar<std::string>(c, n["instances_dir"], "suite.instances_dir"));
    su.instances_dir =
        d.is_absolute() ? d.string() : (std::filesystem::path(base_dir) / d).string();
  }
  return su;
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
             "methods", "quick", "suite", "warm_start"});
  if (root["suite"])
    for (const char* k : {"scene", "starts"})
      if (root[k])
        throw InputError(c.where(root[k], k) +
                         " is not for a suite: its instances bring their own scenes and starts");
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
  if (root["methods"]) s.methods = parseMethods(c, root["methods"], "methods");
  if (root["suite"]) s.suite = parseSuite(c, root["suite"], base_dir);
  if (root["warm_start"]) {
    const YAML::Node& w = root["warm_start"];
    checkKeys(c, w, "warm_start", {"library", "proposal"});
    if (!root["suite"])
      throw InputError(c.where(w, "warm_start") +
                       " needs a 'suite' section (proposals come from an instance's features)");
    if (!w["library"]) throw InputError(c.where(w, "warm_start") + ": missing field 'library'");
    s.warm_start_library =
        resolvePath(base_dir, scalar<std::string>(c, w["library"], "warm_start.library"));
    if (w["proposal"]) {
      s.warm_start_proposal = scalar<std::string>(c, w["proposal"], "warm_start.proposal");
      try {
        (void)parseProposalKind(s.warm_start_proposal);
      } catch (const InputError& e) {
        throw InputError(c.where(w["proposal"], "warm_start.proposal") + ": " + e.what());
      }
    }
  }
  if (root["quick"]) {
    const YAML::Node& q = root["quick"];
    checkKeys(c, q, "quick", {"starts", "runs", "budget", "suite", "methods"});
    if (q["suite"]) {
      if (!root["suite"])
        throw InputError(c.where(q["suite"], "quick.suite") + " needs a 'suite' section");
      const YAML::Node& qs = q["suite"];
      checkKeys(c, qs, "quick.suite", {"families", "arms", "instances"});
      if (qs["families"]) s.quick_families = names(c, qs["families"], "quick.suite.families");
      if (qs["arms"]) s.quick_arms = names(c, qs["arms"], "quick.suite.arms");
      if (qs["instances"])
        s.quick_instances =
            static_cast<int>(integer(c, qs["instances"], "quick.suite.instances", 1, 100000));
      for (const auto& f : s.quick_families) {
        bool found = false;
        for (const auto& fam : s.suite->families) found = found || fam.name == f;
        if (!found)
          throw InputError(c.where(qs["families"], "quick.suite.families") + ": '" + f +
                           "' is not one of the suite's families");
      }
      for (const auto& a : s.quick_arms)
        if (std::find(s.suite->arms.begin(), s.suite->arms.end(), a) == s.suite->arms.end())
          throw InputError(c.where(qs["arms"], "quick.suite.arms") + ": '" + a +
                           "' is not one of the suite's arms");
    }
    if (q["methods"]) s.quick_methods = parseMethods(c, q["methods"], "quick.methods");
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
  if (!quick_methods.empty()) methods = quick_methods;
  if (suite) {
    if (!quick_families.empty()) {
      std::vector<SuiteFamily> keep;
      for (const auto& f : suite->families)
        if (std::find(quick_families.begin(), quick_families.end(), f.name) != quick_families.end())
          keep.push_back(f);
      suite->families = keep;
    }
    if (!quick_arms.empty()) suite->arms = quick_arms;
    if (quick_instances > 0) suite->instances = quick_instances;
    generated.reset();
  }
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
  if (suite) {
    nlohmann::json fams = nlohmann::json::array();
    for (const auto& f : suite->families)
      fams.push_back({{"name", f.name}, {"file", f.source}, {"hash", fnv1a64Hex(f.text)}});
    j["suite"] = {{"families", fams},
                  {"arms", suite->arms},
                  {"instances", suite->instances},
                  {"max_draws", suite->maxDraws()},
                  {"certify",
                   {{"planning_time", suite->certify.planning_time_s},
                    {"validity_checks", suite->certify.validity_checks},
                    {"attempts", suite->certify.attempts},
                    {"recheck", suite->certify.recheck_resolution}}},
                  {"method_options", suite->method_options},
                  {"instances_dir", suite->instances_dir}};
    j.erase("scene");
    j.erase("starts");
    j.erase("custom_starts");
  }
  if (!warm_start_library.empty())
    j["warm_start"] = {{"library", warm_start_library},
                       {"library_hash",
                        [&] {
                          std::ifstream in(warm_start_library);
                          std::stringstream ss;
                          ss << in.rdbuf();
                          return fnv1a64Hex(ss.str());
                        }()},
                       {"proposal", warm_start_proposal}};
  return j.dump();
}

}  // namespace imitate
