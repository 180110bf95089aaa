// The experiment spec: what `imitate experiment` runs. YAML, every field optional with the
// paper's protocol as the default (the built-in default is experiments/specs/paper.yaml):
//
//   name: paper                      # label in the records
//   scene: default                   # or a scene YAML path (relative to the spec file)
//   demos: {count: 26, seed: 1}      # synthetic demonstrator; or {csv: demos.csv} (the
//                                    #   model is then learned from that file)
//   model: {components: 6, samples: 100, init: slices}   # or {file: model.json}
//   problem: {contact: block, dt: 0.02, alpha: 8, beta: 2, horizon: fixed, settle_time: 1.0,
//             success_epsilon: 0.01, c1: 0.05, c2: 20, c3: 200}   # any key of
//                                    #   problemSetupOptionTable() (problem_options.hpp)
//   starts: all                      # or {indices: [1, 9, 16]}, {line: {from: [x,y,z],
//                                    #   to: [x,y,z], count: n}}, {points: [[x,y,z], ...]},
//                                    #   {postures: [[q0..q3], ...]}
//   runs: 12                         # runs per start and method
//   budget: {trials: 10000, rollouts: 0, wall_time_s: 0}
//   seed: 1                          # base seed; cell seeds derive from it
//   methods: [ds-only, nac, {name: nlopt:LN_COBYLA, options: {bound_radius: 1.0}}]
//   quick: {starts: {indices: [1, 9, 16, 20]}, runs: 2, budget: {trials: 2000}}
//
// A benchmark suite (suite.hpp) is a spec with a `suite:` section instead of `scene` and
// `starts`: methods x instances x runs; its quick variant may also narrow the suite and the
// methods: quick: {suite: {families: [plate], arms: [hoap3], instances: 1}, methods: [...]}.
// A suite spec may warm-start every cell: warm_start: {library: lib.jsonl, proposal: nearest}.
//
// Errors name the file, line and field.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "imitate/experiments/method_registry.hpp"
#include "imitate/experiments/problem_setup.hpp"
#include "imitate/experiments/suite.hpp"

namespace imitate {

struct StartSelection {
  std::vector<int> indices;                     ///< 1-based scene starts; empty: all
  std::optional<ReachingTask> override_starts;  ///< starts that replace the scene's
};

struct ExperimentSpec {
  std::string name = "paper";
  std::string source = "built-in";  ///< where the spec came from
  ProblemSetup setup;               ///< scene, model, demos, DS/reward/contact options
  StartSelection starts;
  int runs = 12;
  Budget budget;  ///< the paper's 10,000-trial cap by default
  std::uint64_t seed = 1;
  std::vector<MethodSpec> methods;
  // The --quick variant.
  std::optional<StartSelection> quick_starts;
  int quick_runs = 2;
  std::optional<Budget> quick_budget;
  // A benchmark suite (suite.hpp): instances replace the scene's starts.
  std::optional<SuiteSpec> suite;
  /// The suite's certified instances; set by prepareSuiteInstances() (the runner calls it).
  std::shared_ptr<const GeneratedSuite> generated;
  std::vector<std::string> quick_families, quick_arms;  ///< empty: keep
  int quick_instances = 0;                              ///< 0: keep
  std::vector<MethodSpec> quick_methods;                ///< empty: keep
  /// Warm starts (suite specs; warm_start.hpp, solution_library.hpp): `warm_start: {library:
  /// FILE, proposal: nearest|regression}` starts every cell from the library's proposal for its
  /// instance (entries of the instance's family and arm, any method). Empty: cold starts.
  std::string warm_start_library;
  std::string warm_start_proposal = "nearest";

  /// Applies the quick variant (fewer starts, runs and trials) in place.
  void makeQuick();
  /// The spec as canonical JSON text (for the header record and resume checks).
  std::string toJson() const;
};

/// The built-in default: the paper's protocol (23 starts x 12 runs, cap 10,000) with every
/// method of the comparison.
ExperimentSpec defaultExperimentSpec();
/// The default spec's text (the content of experiments/specs/paper.yaml).
const char* defaultExperimentYaml();
ExperimentSpec parseExperimentSpec(const std::string& yaml, const std::string& source,
                                   const std::string& base_dir = ".");
ExperimentSpec loadExperimentSpec(const std::string& path);

/// For a suite spec without instances: loads them from suite.instances_dir, or from
/// `out_dir`/instances when a previous run of the same spec wrote them there, or generates them
/// (on `jobs` threads) and, when `write` and `out_dir` is set, writes them to `out_dir`/instances.
/// Does nothing for a spec that is not a suite.
void prepareSuiteInstances(ExperimentSpec& spec, int jobs, const std::string& out_dir, bool write,
                           std::ostream* log = nullptr);

}  // namespace imitate
