// Benchmark suites: families of scenes with randomised, certified instances (issue 14).
//
// A suite is an experiment spec with a `suite:` section (experiment_spec.hpp); `imitate
// experiment --config F` runs methods x instances x runs of it with the ordinary runner, and
// `imitate suite generate --config F --out DIR` writes the instances alone.
//
//   suite:
//     families: [plate, shelf]        # family files: a name is experiments/suites/families/
//                                     #   <name>.yaml beside the spec; or a path
//     arms: [hoap3, panda]            # the arms every family is generated for
//     instances: 20                   # kept instances per family and arm
//     max_draws: 400                  # draws per family and arm before giving up (0: 20 x)
//     certify: {planning_time: 10, validity_checks: 200000, attempts: 2, recheck: 0.001}
//     method_options:                 # per-arm method options merged over the spec's
//       panda: {nac: {exploration: 15}}
//     instances_dir: DIR              # optional: use the instances `suite generate` wrote
//
// A family file declares one scene template per arm:
//
//   family: plate
//   description: the paper's scene, the plate's pose perturbed
//   arms:
//     hoap3:
//       vars: {dz: {uniform: [-0.01, 0.01]}}          # drawn first, in order; "$dz" refers
//       scene: {...}                                   # a scene (scene.hpp) with placeholders
//
// Placeholders, anywhere in `vars` or `scene`: {uniform: [lo, hi]} (a number), {integer: [lo,
// hi]}, {choice: [a, b, ...]} (one of the items), {add: [a, b, ...]} (a sum), "$name" (a var).
// Two obstacle macros expand to primitives: {type: window_wall, name, center, size: [thickness,
// width, height], rpy, window: {offset: [dy, dz], size: [wy, wz]}} (a wall of up to four boxes
// around a window, offsets in the wall's own frame) and {type: random, name, count, region:
// {min, max}, types: [box, sphere], size: [lo, hi]} (count shapes, centres uniform in the
// region, box edges and sphere diameters uniform in [lo, hi], boxes at a random yaw).
//
// Certification: draw k of family f and arm a is resolved with Rng(deriveSeed(seed,
// "<f>/<a>/draw=<k>")) and kept when (1) the scene is valid (start and goal reachable and free:
// validateScene), (2) the DS alone (the arm's default model, the spec's problem options) fails
// from it, and (3) OMPL's RRTConnect finds a collision-free joint path within the certify budget
// (its own motion validator at 5 mm of arm-point motion) and the path passes a re-check at
// `recheck` metres of arm-point motion. The first `instances` kept draws, in draw order, are the
// instances, so they do not depend on --jobs. Every arm uses one model, learned from its built-in
// scene's default demonstrations (hoap3: the paper's scene, panda: the `panda` scene).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace imitate {

struct MethodSpec;
struct ExperimentSpec;

struct CertifyOptions {
  double planning_time_s = 10.0;      ///< per planning attempt [s] (a safety cap; checks end it)
  long validity_checks = 200000;      ///< per attempt: the deterministic cap
  int attempts = 2;                   ///< planning attempts per draw (new seeds)
  double recheck_resolution = 0.001;  ///< arm-point motion between re-checked postures [m]
};

/// One family file: a scene template per arm.
struct SuiteFamily {
  std::string name;
  std::string description;
  std::string source;             ///< the file
  std::string text;               ///< the file's text (templates are resolved from it)
  std::vector<std::string> arms;  ///< the arms it has a template for
};

struct SuiteSpec {
  std::vector<SuiteFamily> families;
  std::vector<std::string> arms = {"hoap3", "panda"};
  int instances = 20;
  int max_draws = 0;  ///< 0: 20 x instances
  CertifyOptions certify;
  /// arm -> method name -> options merged over the spec's own for that arm's instances.
  std::map<std::string, std::map<std::string, std::map<std::string, std::string>>> method_options;
  std::string instances_dir;  ///< pre-generated instances (index.jsonl); empty: generate
  int maxDraws() const { return max_draws > 0 ? max_draws : 20 * instances; }
};

/// A kept instance: a self-contained scene (primitives only) with one start.
struct SuiteInstance {
  std::string id;            ///< "<family>/<arm>/<index, 3 digits>"
  std::string family;        ///< family name
  std::string arm;           ///< hoap3 or panda
  int index = 0;             ///< 1-based within family and arm
  int draw = 0;              ///< the draw it came from (0-based)
  std::string scene_yaml;    ///< the resolved scene
  double plan_length = 0.0;  ///< the certifying path's joint-space length [rad]
  int plan_waypoints = 0;    ///< its waypoints
  /// The certifying joint path [rad], waypoint by waypoint (start first, goal last): a
  /// collision-free straight-line motion between consecutive waypoints.
  std::vector<std::vector<double>> certificate;
  double ds_final_distance = 0;  ///< the DS alone's final joint distance to the goal [rad]
  bool ds_collided = false;      ///< the DS alone touched an obstacle
  /// The values the draw drew, in template order (uniform and integer values, choice indices,
  /// the random macro's types, centres and sizes): the instance's features, a fixed layout per
  /// family and arm unless a count varies (solution_library.hpp uses them).
  std::vector<double> features;
};

/// Draw outcomes per family and arm.
struct SuiteFamilyStats {
  std::string family, arm;
  int draws = 0;        ///< draws resolved
  int invalid = 0;      ///< start or goal not reachable or not free
  int ds_succeeds = 0;  ///< the DS alone succeeded (not kept: needs no adaptation)
  int no_path = 0;      ///< the planner found no certified path
  int kept = 0;
  double wall_time_s = 0;
  std::string first_invalid;  ///< why the first invalid draw was invalid (for the log)
  /// The DS alone's failure share among the valid draws (before certification).
  double dsFailShare() const {
    const int valid = draws - invalid;
    return valid > 0 ? static_cast<double>(valid - ds_succeeds) / valid : 0.0;
  }
};

struct GeneratedSuite {
  std::vector<SuiteInstance> instances;  ///< family-major, then arm, then index
  std::vector<SuiteFamilyStats> stats;
  double wall_time_s = 0;
  /// FNV-1a 64 hex over every instance's id and scene text.
  std::string hash() const;
};

/// Reads a family file. Throws InputError naming the file, line and field.
SuiteFamily loadSuiteFamily(const std::string& path);
SuiteFamily parseSuiteFamily(const std::string& yaml, const std::string& source);

/// A resolved draw: the scene text and the values drawn (SuiteInstance::features).
struct ResolvedDraw {
  std::string scene_yaml;
  std::vector<double> features;
};
ResolvedDraw resolveFamilyDraw(const SuiteFamily& family, const std::string& arm,
                               std::uint64_t seed, int draw);
/// The resolved scene YAML of draw `draw` of `family` for `arm` (placeholders drawn, macros
/// expanded). Throws InputError for a bad template.
std::string resolveFamilyScene(const SuiteFamily& family, const std::string& arm,
                               std::uint64_t seed, int draw);

/// Generates and certifies the suite of `spec` (spec.suite must be set) on `jobs` threads.
/// `log` (may be null) gets a line per family and arm.
GeneratedSuite generateSuite(const ExperimentSpec& spec, int jobs, std::ostream* log = nullptr);

/// Writes DIR/index.jsonl (one line per instance: id, family, arm, index, draw, the file, the
/// certificate figures), DIR/stats.json and DIR/<family>/<arm>/<index>.yaml.
void writeSuite(const GeneratedSuite& suite, const std::string& dir);
/// Reads what writeSuite wrote (index.jsonl and the scene files).
GeneratedSuite loadSuite(const std::string& dir);

/// The method spec of spec.methods[m] for `arm`, with the suite's per-arm options merged in.
MethodSpec suiteMethod(const ExperimentSpec& spec, int m, const std::string& arm);

/// The built-in arm scene whose default demonstrations teach an arm's model ("paper" for hoap3).
std::string armModelScene(const std::string& arm);

}  // namespace imitate
