// The self-contained problem file of `imitate problem` / `imitate evaluate --problem`.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "imitate/collision/scene.hpp"
#include "imitate/core/error.hpp"
#include "imitate/core/stable_hash.hpp"
#include "imitate/experiments/problem_setup.hpp"
#include "problem_options_json.hpp"

namespace imitate {

using nlohmann::json;

namespace {

// 2: the options moved into one "options" object, named as in problemSetupOptionTable().
constexpr const char* kFormat = "imitate-problem/3";
// Format 2 predates the DS's horizon options: its rollouts all had the fixed horizon.
constexpr const char* kFormat2 = "imitate-problem/2";

json vec(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

json matrix(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (int r = 0; r < m.rows(); ++r) {
    std::vector<double> row(m.cols());
    for (int c = 0; c < m.cols(); ++c) row[c] = m(r, c);
    rows.push_back(row);
  }
  return rows;
}

std::string readText(const std::string& path, const char* what) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open " + what);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Everything that determines the rollouts, and nothing else (no file names).
json content(const ProblemSetup& setup, const ResolvedProblem& rp) {
  const Problem& p = *rp.problem;
  const ProblemOptions& o = p.options();
  json c;
  c["format"] = kFormat;
  c["use_arm"] = setup.use_arm;
  if (setup.use_arm) {
    std::string yaml = setup.scene_yaml;
    if (yaml.empty() && !setup.scene_path.empty()) {
      const auto names = Scene::builtinNames();
      const bool builtin = std::find(names.begin(), names.end(), setup.scene_path) != names.end() &&
                           !std::ifstream(setup.scene_path);
      yaml =
          builtin ? Scene::builtinYaml(setup.scene_path) : readText(setup.scene_path, "scene file");
    }
    c["scene_yaml"] = yaml.empty() ? json(nullptr) : json(yaml);
  }
  c["model"] = json::parse(velocityModelToJson(p.model()));
  c["start"] = vec(p.start());
  c["goal"] = vec(p.goal());
  // The options the Problem was built with (the pure DS has no contact model).
  ProblemSetup used = setup;
  used.options = o;
  if (!setup.use_arm) used.contact = ContactChoice::kNone;
  c["options"] = problemOptionsJson(used);
  return c;
}

}  // namespace

std::string problemHash(const ProblemSetup& setup, const ResolvedProblem& resolved) {
  return fnv1a64Hex(content(setup, resolved).dump());
}

std::string describeProblem(const ProblemSetup& setup, const ResolvedProblem& rp,
                            double bound_radius) {
  const Problem& p = *rp.problem;
  json d = content(setup, rp);
  d["hash"] = fnv1a64Hex(d.dump());
  Eigen::VectorXd lo, hi;
  p.parameterBounds(bound_radius, lo, hi);
  json cov = json::array();
  for (int k = 0; k < p.components(); ++k) cov.push_back(matrix(p.explorationCovariance(k)));
  d["parameters"] = {{"count", p.parameterCount()},
                     {"components", p.components()},
                     {"dim", p.dim()},
                     {"layout",
                      "row-major K x n: index k * n + j is mu_k (velocity mean of "
                      "Gaussian k) for joint j [rad/s]"},
                     {"names", p.parameterNames()},
                     {"initial", vec(p.initialParameters())},
                     {"lower", vec(lo)},
                     {"upper", vec(hi)},
                     {"bound_radius", bound_radius},
                     {"exploration_covariance", cov}};
  d["steps"] = p.steps();
  d["dt"] = p.ds().dt();
  d["duration"] = p.model().duration;
  d["sources"] = {{"scene", rp.scene_source}, {"model", rp.model_source}};
  d["success"] = "final_distance < success_epsilon [rad] and no contact";
  return d.dump(2);
}

ProblemSetup setupFromDescription(const std::string& path) {
  return setupFromDescriptionText(readText(path, "problem file"), path);
}

ProblemSetup setupFromDescriptionText(const std::string& text, const std::string& path) {
  json d;
  try {
    d = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number like 1e999
    throw InputError(path + ": malformed JSON: " + e.what());
  }
  auto need = [&](const char* key) -> const json& {
    if (!d.is_object() || !d.contains(key))
      throw InputError(path + ": missing field '" + key + "'");
    return d[key];
  };
  const bool format2 = need("format") == kFormat2;
  if (need("format") != kFormat && !format2)
    throw InputError(path + ": field 'format' must be '" + std::string(kFormat) + "' (or '" +
                     kFormat2 + "')");
  if (format2 && need("options").is_object() && !d["options"].contains("horizon")) {
    // A format-2 file means the fixed horizon; the converge options then play no part.
    const ProblemOptions defaults;
    d["options"]["horizon"] = "fixed";
    d["options"]["max_settle_time"] = defaults.ds.max_settle_time;
    d["options"]["settle_tolerance"] = defaults.ds.settle_tolerance;
    d["options"]["settle_speed"] = defaults.ds.settle_speed;
  }
  ProblemSetup s;
  try {
    s.use_arm = need("use_arm").get<bool>();
    if (s.use_arm && need("scene_yaml").is_string())
      s.scene_yaml = d["scene_yaml"].get<std::string>();
    s.model_json = need("model").dump();
    auto v = [&](const char* key) {
      const auto x = need(key).get<std::vector<double>>();
      return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(x.data(), x.size()));
    };
    s.start = v("start");
    s.goal = v("goal");
    setProblemOptions(s, need("options"), path + ": field 'options'", /*require_all=*/true);
    std::string why;
    if (!problemSetupOptionTable().validate(s, &why)) throw InputError(path + ": " + why);
  } catch (const json::exception& e) {
    throw InputError(path + ": " + e.what());
  }
  const ResolvedProblem rp = resolveProblem(s);
  const std::string h = problemHash(s, rp);
  // (A format-2 file's hash covered the options it had, so it cannot be checked any more.)
  if (!format2 && d.contains("hash") && d["hash"] != h)
    throw InputError(path + ": field 'hash' (" + d["hash"].dump() +
                     ") does not match the content (" + h + "): the file was edited");
  return s;
}

}  // namespace imitate
