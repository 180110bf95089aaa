// The experiment spec: defaults, the quick variant, and validation errors that name the line
// and the field.
#include "imitate/experiments/experiment_spec.hpp"

#include <gtest/gtest.h>

#include "imitate/core/error.hpp"
#include "imitate/core/synthetic_demonstrator.hpp"

#include <filesystem>
#include <fstream>

namespace imitate {
namespace {

std::string errorOf(const std::string& yaml) {
  try {
    parseExperimentSpec(yaml, "spec.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ExperimentSpec, DefaultIsThePapersProtocol) {
  const ExperimentSpec s = defaultExperimentSpec();
  EXPECT_EQ(s.runs, 12);
  EXPECT_EQ(s.budget.max_trials, 10000);
  EXPECT_TRUE(s.starts.indices.empty());  // all 23 starts of the default scene
  ASSERT_GE(s.methods.size(), 2u);
  EXPECT_EQ(s.methods[0].name, "ds-only");
  EXPECT_EQ(s.methods[1].name, "nac");
  ExperimentSpec q = s;
  q.makeQuick();
  EXPECT_LT(q.runs, s.runs);
  EXPECT_FALSE(q.starts.indices.empty());
  EXPECT_LT(q.budget.max_trials, s.budget.max_trials);
}

TEST(ExperimentSpec, ShippedFileEqualsTheBuiltInDefault) {
  const ExperimentSpec file =
      loadExperimentSpec(IMITATE_SOURCE_DIR "/experiments/specs/paper.yaml");
  EXPECT_EQ(file.toJson(), defaultExperimentSpec().toJson());
}

TEST(ExperimentSpec, ParsesEveryField) {
  const ExperimentSpec s = parseExperimentSpec(R"(
name: small
demos: {count: 10, seed: 4}
model: {components: 5, samples: 80, init: kmeans}
problem: {contact: penalty, success_epsilon: 0.02, c1: 0.1}
starts: {indices: [2, 7]}
runs: 3
budget: {trials: 500, rollouts: 600, wall_time_s: 5}
seed: 9
methods: [ds-only, {name: nac, options: {alpha_learn: 0.2}}]
)",
                                               "s.yaml");
  EXPECT_EQ(s.name, "small");
  EXPECT_EQ(s.setup.default_model.demos.count, 10);
  EXPECT_EQ(s.setup.default_model.fit.components, 5);
  EXPECT_EQ(s.setup.default_model.fit.init, GmmInit::kKMeans);
  EXPECT_EQ(s.setup.contact, ContactChoice::kPenalty);
  EXPECT_DOUBLE_EQ(s.setup.options.success_epsilon, 0.02);
  EXPECT_EQ(s.starts.indices, (std::vector<int>{2, 7}));
  EXPECT_EQ(s.budget.max_rollouts, 600);
  EXPECT_EQ(s.seed, 9u);
  EXPECT_EQ(s.methods[1].options.at("alpha_learn"), "0.2");
}

TEST(ExperimentSpec, ErrorsNameTheLineAndTheField) {
  struct Case {
    std::string yaml, expect;
  };
  const Case cases[] = {
      {"runs: 3\nbogus: 1\nmethods: [nac]\n", "spec.yaml:2: field 'bogus' is unknown"},
      {"methods: [nac]\nruns: many\n", "spec.yaml:2: field 'runs'"},
      {"methods: [nac]\nbudget: {trials: -5}\n", "field 'budget.trials'"},
      {"methods: [nac]\nstarts: {indices: []}\n",
       "spec.yaml:2: field 'starts.indices' must be a non-empty list"},
      {"methods:\n  - nac\n  - nope\n", "spec.yaml:3: field 'methods[1]': unknown method 'nope'"},
      {"methods:\n  - {name: nac, options: {alpha: 1}}\n",
       "spec.yaml:2: field 'methods[0]': unknown option 'alpha'"},
      {"methods: [nac]\nproblem: {contact: sticky}\n", "field 'problem.contact'"},
      {"methods: [nac\n", "spec.yaml:2: YAML syntax error"},
      {"runs: 2\n", "field 'methods' is missing"},
      {"methods: [nac]\nstarts: {line: {from: [0, 0], to: [0, 0, 1], count: 3}}\n",
       "field 'starts.line.from'"},
  };
  for (const auto& c : cases) {
    const std::string e = errorOf(c.yaml);
    EXPECT_NE(e.find(c.expect), std::string::npos) << "yaml:\n" << c.yaml << "\nerror: " << e;
  }
}

TEST(ExperimentSpec, DemosFromACsvFileTrainTheModel) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / "imitate_spec_demos";
  fs::create_directories(dir);
  const ArmModel arm = ArmModel::hoap3();
  DemonstratorOptions o;
  o.count = 8;
  writeDemoCsv(synthesizeDemonstrations(arm, ReachingTask::paperDefault(), o, 5),
               (dir / "demos.csv").string());
  std::ofstream(dir / "spec.yaml")
      << "demos: {csv: demos.csv}\nmodel: {components: 4}\nmethods: [ds-only]\n";
  const ExperimentSpec s = loadExperimentSpec((dir / "spec.yaml").string());
  EXPECT_EQ(s.setup.demos_csv, (dir / "demos.csv").string());  // relative to the spec file
  const ProblemFactory f(s.setup);
  EXPECT_EQ(f.model().gmm.size(), 4);
  EXPECT_EQ(f.model().outputDim(), 4);
  std::ofstream(dir / "bad.yaml") << "demos: {csv: missing.csv}\nmethods: [ds-only]\n";
  EXPECT_THROW(ProblemFactory(loadExperimentSpec((dir / "bad.yaml").string()).setup), InputError);
}

}  // namespace
}  // namespace imitate
