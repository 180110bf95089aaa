// Benchmark suites (suite.hpp): family templates, their resolution, certification and files.
#include "imitate/experiments/suite.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <thread>

#include "imitate/baselines/ompl_method.hpp"
#include "imitate/collision/obstacle.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/core/default_model.hpp"
#include "imitate/core/error.hpp"
#include "imitate/core/random.hpp"
#include "imitate/core/stable_hash.hpp"
#include "imitate/core/velocity_model.hpp"
#include "imitate/experiments/experiment_spec.hpp"
#include "imitate/experiments/problem_setup.hpp"
#include "parallel_for.hpp"
#include "yaml_fields.hpp"

namespace imitate {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace yaml_fields;  // NOLINT: the shared field readers

namespace {

std::string readFile(const std::string& path, const char* what) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError(path + ": cannot open " + what + " (not a file)");
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open " + what);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

YAML::Node loadYaml(const std::string& text, const std::string& source) {
  try {
    YAML::Node n = YAML::Load(text);
    return n;
  } catch (const YAML::ParserException& e) {
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) +
                     ": YAML syntax error: " + e.msg);
  }
}

std::string numberText(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

YAML::Node numberNode(double v) { return YAML::Node(numberText(v)); }

YAML::Node vec3Node(const Eigen::Vector3d& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (int i = 0; i < 3; ++i) n.push_back(numberNode(v[i]));
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

// Resolves placeholders with one draw's generator, in document order.
class Resolver {
 public:
  Resolver(const Ctx& c, Rng& rng) : c_(c), rng_(rng) {}

  void addVars(const YAML::Node& vars) {
    checkKeysAny(vars, "vars");
    for (const auto& kv : vars) {
      const std::string name = keyText(c_, kv.first, "vars");
      vars_[name] = resolve(kv.second, "vars." + name);
    }
  }

  YAML::Node resolve(const YAML::Node& n, const std::string& field) {
    if (n.IsScalar()) {
      const std::string& s = n.Scalar();
      if (!s.empty() && s[0] == '$') {
        const auto it = vars_.find(s.substr(1));
        if (it == vars_.end()) throw InputError(c_.where(n, field) + ": unknown var '" + s + "'");
        return YAML::Clone(it->second);
      }
      return YAML::Node(s);
    }
    if (n.IsSequence()) {
      YAML::Node out(YAML::NodeType::Sequence);
      for (size_t i = 0; i < n.size(); ++i)
        out.push_back(resolve(n[i], field + "[" + std::to_string(i) + "]"));
      if (n.Style() == YAML::EmitterStyle::Flow) out.SetStyle(YAML::EmitterStyle::Flow);
      return out;
    }
    if (n.IsMap()) {
      if (n.size() == 1) {
        const std::string key = keyText(c_, n.begin()->first, field);
        // A copy (a Node is a handle): the iterator's pair dies with the temporary iterator.
        const YAML::Node arg = n.begin()->second;
        if (key == "uniform") {
          const Eigen::VectorXd r = numbers(arg, field + ".uniform", 2);
          if (!(r[0] <= r[1])) throw InputError(c_.where(arg, field) + ": uniform needs lo <= hi");
          const double v = rng_.uniform(r[0], r[1]);
          features_.push_back(v);
          return numberNode(v);
        }
        if (key == "integer") {
          const Eigen::VectorXd r = numbers(arg, field + ".integer", 2);
          if (!(std::abs(r[0]) <= 1e9 && std::abs(r[1]) <= 1e9) || r[0] > r[1])
            throw InputError(c_.where(arg, field) + ": integer needs lo <= hi within +-1e9");
          const long lo = std::lround(r[0]), hi = std::lround(r[1]);
          const long v =
              lo + static_cast<long>(rng_.next() % static_cast<std::uint64_t>(hi - lo + 1));
          features_.push_back(static_cast<double>(v));
          return YAML::Node(std::to_string(v));
        }
        if (key == "choice") {
          if (!arg.IsSequence() || arg.size() == 0)
            throw InputError(c_.where(arg, field + ".choice") + " must be a non-empty list");
          const size_t i = static_cast<size_t>(rng_.next() % arg.size());
          features_.push_back(static_cast<double>(i));
          return resolve(arg[i], field + ".choice[" + std::to_string(i) + "]");
        }
        if (key == "add") {
          if (!arg.IsSequence() || arg.size() == 0)
            throw InputError(c_.where(arg, field + ".add") + " must be a non-empty list");
          double sum = 0;
          for (size_t i = 0; i < arg.size(); ++i) {
            const YAML::Node v = resolve(arg[i], field + ".add[" + std::to_string(i) + "]");
            sum += number(c_, v, field + ".add[" + std::to_string(i) + "]");
          }
          return numberNode(sum);
        }
      }
      YAML::Node out(YAML::NodeType::Map);
      for (const auto& kv : n) {
        const std::string key = keyText(c_, kv.first, field);
        out[key] = resolve(kv.second, field.empty() ? key : field + "." + key);
      }
      if (n.Style() == YAML::EmitterStyle::Flow) out.SetStyle(YAML::EmitterStyle::Flow);
      return out;
    }
    return YAML::Node();
  }

  Rng& rng() { return rng_; }
  /// Every value drawn so far, in order (uniform and integer values, choice indices).
  std::vector<double>& features() { return features_; }

 private:
  void checkKeysAny(const YAML::Node& n, const std::string& field) const {
    if (!n.IsMap()) throw InputError(c_.where(n, field) + " must be a mapping");
  }
  Eigen::VectorXd numbers(const YAML::Node& arg, const std::string& field, int size) {
    if (!arg.IsSequence() || static_cast<int>(arg.size()) != size)
      throw InputError(c_.where(arg, field) + " must be a list of " + std::to_string(size) +
                       " numbers");
    Eigen::VectorXd v(size);
    for (int i = 0; i < size; ++i)
      v[i] = number(c_, resolve(arg[i], field), field + "[" + std::to_string(i) + "]");
    return v;
  }

  const Ctx& c_;
  Rng& rng_;
  std::map<std::string, YAML::Node> vars_;
  std::vector<double> features_;
};

YAML::Node boxNode(const std::string& name, const Eigen::Vector3d& center,
                   const Eigen::Vector3d& size, const Eigen::Vector3d& rpy) {
  YAML::Node o(YAML::NodeType::Map);
  o["name"] = name;
  o["type"] = "box";
  o["center"] = vec3Node(center);
  o["size"] = vec3Node(size);
  o["rpy"] = vec3Node(rpy);
  o.SetStyle(YAML::EmitterStyle::Flow);
  return o;
}

// A wall of up to four boxes around a rectangular window (the macro `window_wall`).
void expandWindowWall(const Ctx& c, const YAML::Node& o, const std::string& f, YAML::Node& out) {
  checkKeys(c, o, f, {"name", "type", "center", "size", "rpy", "window"});
  for (const char* k : {"name", "center", "size", "window"})
    if (!o[k]) throw InputError(c.where(o, f) + ": missing field '" + k + "'");
  const std::string name = scalar<std::string>(c, o["name"], f + ".name");
  const Eigen::Vector3d center = vector(c, o["center"], f + ".center", 3);
  const Eigen::Vector3d size = vector(c, o["size"], f + ".size", 3);
  const Eigen::Vector3d rpy =
      o["rpy"] ? Eigen::Vector3d(vector(c, o["rpy"], f + ".rpy", 3)) : Eigen::Vector3d::Zero();
  const YAML::Node& w = o["window"];
  checkKeys(c, w, f + ".window", {"offset", "size"});
  const Eigen::Vector2d off = w["offset"]
                                  ? Eigen::Vector2d(vector(c, w["offset"], f + ".window.offset", 2))
                                  : Eigen::Vector2d::Zero();
  if (!w["size"]) throw InputError(c.where(w, f + ".window") + ": missing field 'size'");
  const Eigen::Vector2d ws = vector(c, w["size"], f + ".window.size", 2);
  const double hw = size.y() / 2, hh = size.z() / 2;
  const double y0 = off.x() - ws.x() / 2, y1 = off.x() + ws.x() / 2;
  const double z0 = off.y() - ws.y() / 2, z1 = off.y() + ws.y() / 2;
  if (!(size.minCoeff() > 0) || !(ws.minCoeff() > 0) || y0 < -hw || y1 > hw || z0 < -hh || z1 > hh)
    throw InputError(c.where(o, f) + ": the window must lie inside the wall, sizes positive");
  const Eigen::Matrix3d R = rpyToRotation(rpy);
  auto piece = [&](const char* part, double ya, double yb, double za, double zb) {
    if (yb - ya < 1e-6 || zb - za < 1e-6) return;
    const Eigen::Vector3d local(0.0, (ya + yb) / 2, (za + zb) / 2);
    out.push_back(boxNode(name + "_" + part, center + R * local,
                          Eigen::Vector3d(size.x(), yb - ya, zb - za), rpy));
  };
  piece("left", -hw, y0, -hh, hh);
  piece("right", y1, hw, -hh, hh);
  piece("bottom", y0, y1, -hh, z0);
  piece("top", y0, y1, z1, hh);
}

// `count` random boxes and spheres in a region (the macro `random`).
void expandRandom(const Ctx& c, const YAML::Node& o, const std::string& f, Rng& rng,
                  std::vector<double>& drawn, YAML::Node& out) {
  checkKeys(c, o, f, {"name", "type", "count", "region", "types", "size"});
  for (const char* k : {"name", "count", "region", "size"})
    if (!o[k]) throw InputError(c.where(o, f) + ": missing field '" + k + "'");
  const std::string name = scalar<std::string>(c, o["name"], f + ".name");
  const long count = integer(c, o["count"], f + ".count", 0, 1000);
  const YAML::Node& reg = o["region"];
  checkKeys(c, reg, f + ".region", {"min", "max"});
  if (!reg["min"] || !reg["max"])
    throw InputError(c.where(reg, f + ".region") + " needs min and max");
  const Eigen::Vector3d lo = vector(c, reg["min"], f + ".region.min", 3);
  const Eigen::Vector3d hi = vector(c, reg["max"], f + ".region.max", 3);
  const Eigen::VectorXd sz = vector(c, o["size"], f + ".size", 2);
  if (!((lo.array() <= hi.array()).all()) || !(sz[0] > 0) || !(sz[0] <= sz[1]))
    throw InputError(c.where(o, f) + ": needs region min <= max and 0 < size lo <= hi");
  std::vector<std::string> types = {"box", "sphere"};
  if (o["types"]) {
    types.clear();
    const YAML::Node& t = o["types"];
    if (!t.IsSequence() || t.size() == 0)
      throw InputError(c.where(t, f + ".types") + " must be a non-empty list");
    for (size_t i = 0; i < t.size(); ++i) {
      types.push_back(scalar<std::string>(c, t[i], f + ".types"));
      if (types.back() != "box" && types.back() != "sphere")
        throw InputError(c.where(t[i], f + ".types") + ": box or sphere");
    }
  }
  for (long i = 1; i <= count; ++i) {
    const size_t ti = static_cast<size_t>(rng.next() % types.size());
    const std::string& type = types[ti];
    drawn.push_back(static_cast<double>(ti));
    Eigen::Vector3d center;
    for (int a = 0; a < 3; ++a) drawn.push_back(center[a] = rng.uniform(lo[a], hi[a]));
    const std::string id = name + std::to_string(i);
    if (type == "sphere") {
      YAML::Node s(YAML::NodeType::Map);
      s["name"] = id;
      s["type"] = "sphere";
      s["center"] = vec3Node(center);
      const double d = rng.uniform(sz[0], sz[1]);
      drawn.push_back(d);
      s["radius"] = numberNode(d / 2);
      s.SetStyle(YAML::EmitterStyle::Flow);
      out.push_back(s);
    } else {
      Eigen::Vector3d size;
      for (int a = 0; a < 3; ++a) drawn.push_back(size[a] = rng.uniform(sz[0], sz[1]));
      const double yaw = rng.uniform(-3.14159265358979, 3.14159265358979);
      drawn.push_back(yaw);
      out.push_back(boxNode(id, center, size, Eigen::Vector3d(0, 0, yaw)));
    }
  }
}

YAML::Node expandObstacles(const Ctx& c, const YAML::Node& list, Rng& rng,
                           std::vector<double>& drawn) {
  if (!list.IsSequence()) throw InputError(c.where(list, "scene.obstacles") + " must be a list");
  YAML::Node out(YAML::NodeType::Sequence);
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node& o = list[i];
    const std::string f = "scene.obstacles[" + std::to_string(i) + "]";
    const std::string type = o.IsMap() && o["type"] ? o["type"].Scalar() : "";
    if (type == "window_wall") {
      expandWindowWall(c, o, f, out);
    } else if (type == "random") {
      expandRandom(c, o, f, rng, drawn, out);
    } else {
      YAML::Node copy = YAML::Clone(o);
      copy.SetStyle(YAML::EmitterStyle::Flow);
      out.push_back(copy);
    }
  }
  return out;
}

// One draw's outcome.
enum class DrawOutcome { kInvalid, kDsSucceeds, kNoPath, kKept };

struct DrawResult {
  DrawOutcome outcome = DrawOutcome::kInvalid;
  SuiteInstance instance;
  std::string why;
};

}  // namespace

std::string armModelScene(const std::string& arm) {
  if (arm == "hoap3") return "paper";
  if (arm == "panda") return "panda";
  throw InputError("unknown suite arm '" + arm + "' (valid: hoap3, panda)");
}

std::string GeneratedSuite::hash() const {
  std::string all;
  for (const auto& i : instances) all += i.id + "\n" + i.scene_yaml + "\n";
  return fnv1a64Hex(all);
}

SuiteFamily parseSuiteFamily(const std::string& yaml, const std::string& source) {
  const Ctx c{source};
  const YAML::Node root = loadYaml(yaml, source);
  if (!root.IsMap()) throw InputError(source + ": a family file must be a mapping");
  checkKeys(c, root, "", {"family", "description", "arms"});
  SuiteFamily f;
  f.source = source;
  f.text = yaml;
  if (!root["family"]) throw InputError(source + ": missing field 'family'");
  f.name = scalar<std::string>(c, root["family"], "family");
  if (f.name.empty() || f.name.find_first_of("/ \t") != std::string::npos)
    throw InputError(c.where(root["family"], "family") + " must be a name without '/' or spaces");
  if (root["description"])
    f.description = scalar<std::string>(c, root["description"], "description");
  if (!root["arms"] || !root["arms"].IsMap() || root["arms"].size() == 0)
    throw InputError(source + ": field 'arms' must map each arm to its template");
  for (const auto& kv : root["arms"]) {
    const std::string arm = keyText(c, kv.first, "arms");
    (void)armModelScene(arm);
    checkKeys(c, kv.second, "arms." + arm, {"vars", "scene"});
    if (!kv.second["scene"])
      throw InputError(c.where(kv.second, "arms." + arm) + ": missing field 'scene'");
    f.arms.push_back(arm);
  }
  // Resolve each template once, so a bad template fails now, not mid-generation.
  for (const auto& arm : f.arms) (void)resolveFamilyScene(f, arm, 1, 0);
  return f;
}

SuiteFamily loadSuiteFamily(const std::string& path) {
  return parseSuiteFamily(readFile(path, "family file"), path);
}

ResolvedDraw resolveFamilyDraw(const SuiteFamily& family, const std::string& arm,
                               std::uint64_t seed, int draw) {
  const Ctx c{family.source};
  const YAML::Node root = loadYaml(family.text, family.source);
  const YAML::Node t = root["arms"][arm];
  if (!t)
    throw InputError(family.source + ": family '" + family.name + "' has no arm '" + arm + "'");
  Rng rng(deriveSeed(seed, family.name + "/" + arm + "/draw=" + std::to_string(draw)));
  Resolver r(c, rng);
  if (t["vars"]) r.addVars(t["vars"]);
  YAML::Node scene = r.resolve(t["scene"], "scene");
  if (!scene.IsMap()) throw InputError(c.where(t["scene"], "scene") + " must be a mapping");
  if (scene["obstacles"])
    scene["obstacles"] = expandObstacles(c, scene["obstacles"], rng, r.features());
  YAML::Emitter e;
  e << scene;
  return {std::string(e.c_str()) + "\n", r.features()};
}

std::string resolveFamilyScene(const SuiteFamily& family, const std::string& arm,
                               std::uint64_t seed, int draw) {
  return resolveFamilyDraw(family, arm, seed, draw).scene_yaml;
}

MethodSpec suiteMethod(const ExperimentSpec& spec, int m, const std::string& arm) {
  MethodSpec ms = spec.methods.at(static_cast<size_t>(m));
  if (!spec.suite) return ms;
  const auto a = spec.suite->method_options.find(arm);
  if (a == spec.suite->method_options.end()) return ms;
  const auto o = a->second.find(ms.name);
  if (o == a->second.end()) return ms;
  for (const auto& [k, v] : o->second) ms.options[k] = v;
  return ms;
}

namespace {

DrawResult certifyDraw(const ExperimentSpec& spec, const SuiteFamily& fam, const std::string& arm,
                       int draw, const std::string& model_json) {
  const SuiteSpec& su = *spec.suite;
  DrawResult out;
  out.instance.family = fam.name;
  out.instance.arm = arm;
  out.instance.draw = draw;
  ResolvedDraw rd = resolveFamilyDraw(fam, arm, spec.seed, draw);
  out.instance.scene_yaml = std::move(rd.scene_yaml);
  out.instance.features = std::move(rd.features);
  ProblemSetup setup = spec.setup;
  setup.scene_path.clear();
  setup.scene_yaml = out.instance.scene_yaml;
  setup.model_path.clear();
  setup.demos_csv.clear();
  setup.model_json = model_json;
  std::shared_ptr<const Problem> problem;
  try {
    const ProblemFactory factory(setup);
    if (factory.startCount() != 1)
      throw InputError(fam.source + ": arm " + arm +
                       ": a family scene must have exactly one start");
    problem = factory.make(1, spec.setup.options);
  } catch (const InputError& e) {
    out.why = e.what();
    if (out.why.find("exactly one start") != std::string::npos) throw;
    return out;  // kInvalid
  }
  auto ws = problem->makeWorkspace();
  const Rollout& ds = problem->evaluate(problem->initialParameters(), *ws);
  out.instance.ds_final_distance = ds.final_distance;
  out.instance.ds_collided = ds.collided;
  if (ds.success) {
    out.outcome = DrawOutcome::kDsSucceeds;
    return out;
  }
  OmplOptions oo;
  oo.planner = "RRTConnect";
  oo.planning_time = su.certify.planning_time_s;
  oo.max_validity_checks = su.certify.validity_checks;
  const OmplMethod planner(oo);
  const ContactModel* contact = problem->contact();
  auto cws = contact->makeWorkspace();
  Eigen::VectorXd scratch(problem->dim());
  Rng rng(deriveSeed(spec.seed, fam.name + "/" + arm + "/plan=" + std::to_string(draw)));
  out.outcome = DrawOutcome::kNoPath;
  for (int a = 0; a < su.certify.attempts; ++a) {
    const unsigned seed = static_cast<unsigned>(rng.next() >> 33) | 1u;
    const OmplPlan plan = planner.plan(*problem, seed);
    if (plan.status != Status::kSuccess || plan.path.cols() < 2) continue;
    bool free = !contact->collides(*cws, plan.path.col(0));
    for (Eigen::Index k = 0; free && k + 1 < plan.path.cols(); ++k)
      free = contact->motionFree(*cws, plan.path.col(k), plan.path.col(k + 1),
                                 su.certify.recheck_resolution, scratch);
    if (!free) continue;
    out.outcome = DrawOutcome::kKept;
    out.instance.plan_length = plan.path_length;
    out.instance.plan_waypoints = static_cast<int>(plan.path.cols());
    for (Eigen::Index k = 0; k < plan.path.cols(); ++k)
      out.instance.certificate.emplace_back(plan.path.col(k).data(),
                                            plan.path.col(k).data() + plan.path.rows());
    return out;
  }
  return out;
}

}  // namespace

GeneratedSuite generateSuite(const ExperimentSpec& spec, int jobs, std::ostream* log) {
  if (!spec.suite) throw InputError(spec.source + ": not a suite (no 'suite' section)");
  const SuiteSpec& su = *spec.suite;
  const auto t0 = std::chrono::steady_clock::now();
  jobs = std::max(1, jobs);
  GeneratedSuite out;
  // One model per arm, from its built-in scene's default demonstrations.
  std::map<std::string, std::string> models;
  for (const auto& arm : su.arms) {
    const Scene base = Scene::builtin(armModelScene(arm));
    models[arm] =
        velocityModelToJson(learnDefaultModel(base.arm, base.task, spec.setup.default_model));
  }
  for (const SuiteFamily& fam : su.families) {
    for (const std::string& arm : su.arms) {
      if (std::find(fam.arms.begin(), fam.arms.end(), arm) == fam.arms.end())
        throw InputError(fam.source + ": family '" + fam.name + "' has no template for arm '" +
                         arm + "'");
      const auto f0 = std::chrono::steady_clock::now();
      SuiteFamilyStats st;
      st.family = fam.name;
      st.arm = arm;
      int next = 0;
      const int max_draws = su.maxDraws();
      while (st.kept < su.instances && next < max_draws) {
        // A batch of draws in parallel; their outcomes are used in draw order.
        const int batch = std::min(max_draws - next, std::max(2 * jobs, su.instances - st.kept));
        std::vector<DrawResult> res(static_cast<size_t>(batch));
        parallelFor(batch, jobs, [&](int i) {
          res[static_cast<size_t>(i)] = certifyDraw(spec, fam, arm, next + i, models[arm]);
        });
        for (int i = 0; i < batch && st.kept < su.instances; ++i) {
          DrawResult& d = res[static_cast<size_t>(i)];
          ++st.draws;
          switch (d.outcome) {
            case DrawOutcome::kInvalid:
              ++st.invalid;
              if (st.first_invalid.empty()) st.first_invalid = d.why;
              break;
            case DrawOutcome::kDsSucceeds:
              ++st.ds_succeeds;
              break;
            case DrawOutcome::kNoPath:
              ++st.no_path;
              break;
            case DrawOutcome::kKept: {
              ++st.kept;
              d.instance.index = st.kept;
              char id[16];
              std::snprintf(id, sizeof id, "%03d", st.kept);
              d.instance.id = fam.name + "/" + arm + "/" + id;
              out.instances.push_back(std::move(d.instance));
              break;
            }
          }
        }
        next += batch;
      }
      st.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - f0).count();
      if (log) {
        char line[256];
        std::snprintf(line, sizeof line,
                      "suite: %-8s %-6s %3d kept of %3d draws (%d invalid, %d DS alone succeeds, "
                      "%d no path); DS-alone failure share %.0f%%; %.1f s",
                      fam.name.c_str(), arm.c_str(), st.kept, st.draws, st.invalid, st.ds_succeeds,
                      st.no_path, 100.0 * st.dsFailShare(), st.wall_time_s);
        *log << line << (st.kept < su.instances ? "  (fewer than asked)" : "") << std::endl;
        if (!st.first_invalid.empty()) *log << "  first invalid draw: " << st.first_invalid << "\n";
      }
      if (st.kept == 0)
        throw InputError(fam.source + ": family '" + fam.name + "', arm " + arm +
                         ": no instance certified in " + std::to_string(st.draws) + " draws");
      out.stats.push_back(st);
    }
  }
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

void writeSuite(const GeneratedSuite& suite, const std::string& dir) {
  const fs::path root(dir);
  fs::create_directories(root);
  std::string index;
  for (const auto& i : suite.instances) {
    const fs::path rel = fs::path(i.family) / i.arm / (i.id.substr(i.id.rfind('/') + 1) + ".yaml");
    fs::create_directories(root / rel.parent_path());
    std::ofstream(root / rel) << "# imitate suite instance " << i.id << " (draw " << i.draw
                              << "): a self-contained scene (scene.hpp)\n"
                              << i.scene_yaml;
    json j = {{"id", i.id},
              {"family", i.family},
              {"arm", i.arm},
              {"index", i.index},
              {"draw", i.draw},
              {"file", rel.string()},
              {"plan_length", i.plan_length},
              {"plan_waypoints", i.plan_waypoints},
              {"ds_final_distance", i.ds_final_distance},
              {"ds_collided", i.ds_collided},
              {"features", i.features},
              {"certificate", i.certificate}};
    index += j.dump() + "\n";
  }
  json st = json::array();
  for (const auto& s : suite.stats)
    st.push_back({{"family", s.family},
                  {"arm", s.arm},
                  {"draws", s.draws},
                  {"invalid", s.invalid},
                  {"ds_succeeds", s.ds_succeeds},
                  {"no_path", s.no_path},
                  {"kept", s.kept},
                  {"ds_fail_share", s.dsFailShare()},
                  {"wall_time_s", s.wall_time_s}});
  std::ofstream(root / "stats.json")
      << json({{"hash", suite.hash()}, {"wall_time_s", suite.wall_time_s}, {"families", st}})
             .dump(2)
      << "\n";
  // The index last and by rename: a reader sees every instance or none.
  { std::ofstream(root / "index.jsonl.tmp") << index; }
  fs::rename(root / "index.jsonl.tmp", root / "index.jsonl");
}

GeneratedSuite loadSuite(const std::string& dir) {
  const fs::path root(dir);
  const std::string index_path = (root / "index.jsonl").string();
  std::ifstream in(index_path);
  if (!in) throw InputError(index_path + ": cannot open suite index");
  GeneratedSuite out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    const std::string where = index_path + ":" + std::to_string(n);
    json j;
    try {
      j = json::parse(line);
      SuiteInstance i;
      i.id = j.at("id").get<std::string>();
      i.family = j.at("family").get<std::string>();
      i.arm = j.at("arm").get<std::string>();
      i.index = j.at("index").get<int>();
      i.draw = j.at("draw").get<int>();
      i.plan_length = j.value("plan_length", 0.0);
      i.plan_waypoints = j.value("plan_waypoints", 0);
      i.ds_final_distance = j.value("ds_final_distance", 0.0);
      i.ds_collided = j.value("ds_collided", false);
      if (j.contains("features")) i.features = j.at("features").get<std::vector<double>>();
      if (j.contains("certificate"))
        i.certificate = j.at("certificate").get<std::vector<std::vector<double>>>();
      const std::string file = j.at("file").get<std::string>();
      std::string text = readFile((root / file).string(), "suite instance");
      // The writer's first line is a comment; the scene text is the rest.
      if (text.rfind("# imitate suite instance", 0) == 0) text = text.substr(text.find('\n') + 1);
      i.scene_yaml = text;
      out.instances.push_back(std::move(i));
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw InputError(where + ": not a suite index line (" + e.what() + ")");
    }
  }
  if (out.instances.empty()) throw InputError(index_path + ": no instances");
  std::ifstream st(root / "stats.json");
  if (st) {
    try {
      const json j = json::parse(st);
      out.wall_time_s = j.value("wall_time_s", 0.0);
      for (const auto& f : j.at("families")) {
        SuiteFamilyStats s;
        s.family = f.at("family").get<std::string>();
        s.arm = f.at("arm").get<std::string>();
        s.draws = f.value("draws", 0);
        s.invalid = f.value("invalid", 0);
        s.ds_succeeds = f.value("ds_succeeds", 0);
        s.no_path = f.value("no_path", 0);
        s.kept = f.value("kept", 0);
        s.wall_time_s = f.value("wall_time_s", 0.0);
        out.stats.push_back(s);
      }
    } catch (const std::exception& e) {
      throw InputError((root / "stats.json").string() + ": not a suite stats file (" + e.what() +
                       ")");
    }
  }
  return out;
}

}  // namespace imitate

namespace imitate {

void prepareSuiteInstances(ExperimentSpec& spec, int jobs, const std::string& out_dir, bool write,
                           std::ostream* log) {
  if (!spec.suite || spec.generated) return;
  const SuiteSpec& su = *spec.suite;
  auto wanted = [&](const SuiteInstance& i) {
    bool fam = false;
    for (const auto& f : su.families) fam = fam || f.name == i.family;
    return fam && std::find(su.arms.begin(), su.arms.end(), i.arm) != su.arms.end() &&
           i.index <= su.instances;
  };
  if (!su.instances_dir.empty()) {
    GeneratedSuite all = loadSuite(su.instances_dir);
    auto g = std::make_shared<GeneratedSuite>();
    for (auto& i : all.instances)
      if (wanted(i)) g->instances.push_back(std::move(i));
    if (g->instances.empty())
      throw InputError(su.instances_dir + ": no instance of the spec's families and arms");
    spec.generated = g;
    return;
  }
  const std::string hash = fnv1a64Hex(spec.toJson());
  const fs::path dir = out_dir.empty() ? fs::path() : fs::path(out_dir) / "instances";
  if (!out_dir.empty() && fs::exists(dir / "index.jsonl")) {
    std::ifstream in(dir / "spec_hash");
    std::string stored;
    std::getline(in, stored);
    if (stored != hash)
      throw InputError((dir / "index.jsonl").string() +
                       " holds the instances of another suite spec; use another --out");
    if (log) *log << "suite: instances from " << dir.string() << "\n";
    spec.generated = std::make_shared<GeneratedSuite>(loadSuite(dir.string()));
    return;
  }
  auto g = std::make_shared<GeneratedSuite>(generateSuite(spec, jobs, log));
  if (write && !out_dir.empty()) {
    fs::create_directories(dir);
    std::ofstream(dir / "spec_hash") << hash << "\n";
    writeSuite(*g, dir.string());
  }
  spec.generated = g;
}

}  // namespace imitate
