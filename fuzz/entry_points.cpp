#include "entry_points.hpp"

#include <sstream>

#include "evaluate_line.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/core/demonstrations.hpp"
#include "imitate/core/error.hpp"
#include "imitate/core/velocity_model.hpp"
#include "imitate/experiments/experiment_spec.hpp"
#include "imitate/experiments/problem_setup.hpp"
#include "imitate/experiments/solution_library.hpp"

namespace imitate::fuzz {

void demonstrationsCsv(const std::string& text) {
  std::istringstream in(text);
  (void)parseDemoCsv(in, "fuzz.csv");
}

// No folder: a relative urdf path would be looked up from the working directory.
void sceneYaml(const std::string& text) { (void)parseScene(text, "fuzz.yaml", ""); }

void experimentSpec(const std::string& text) { (void)parseExperimentSpec(text, "fuzz.yaml", ""); }

void suiteFamily(const std::string& text) {
  const SuiteFamily f = parseSuiteFamily(text, "fuzz.yaml");
  for (const auto& arm : f.arms)
    for (int d = 1; d <= 3; ++d) (void)resolveFamilyScene(f, arm, 1, d);
}

void solutionLibrary(const std::string& text) {
  const SolutionLibrary lib = SolutionLibrary::parse(text, "fuzz.jsonl");
  for (const auto& e : lib.entries())
    for (ProposalKind k : {ProposalKind::kNearest, ProposalKind::kRegression})
      (void)lib.propose(e.family, e.arm, e.features, k);
}

void modelJson(const std::string& text) { (void)velocityModelFromJson(text, "fuzz.json"); }

void problemJson(const std::string& text) { (void)setupFromDescriptionText(text, "fuzz.json"); }

void evaluateLine(const std::string& text) {
  const cli::EvaluateRequest req = cli::parseEvaluateLine(text, 1, 6, 3, 2);
  // The answer is written back as a line of text, whatever the request held.
  if (!req.error.is_null()) throw InputError(cli::answerText(req.error));
  (void)cli::answerText(req.id);
}

const std::vector<Target>& targets() {
  static const std::vector<Target> all = {
      {"demonstrations_csv", demonstrationsCsv},
      {"scene_yaml", sceneYaml},
      {"experiment_spec", experimentSpec},
      {"suite_family", suiteFamily},
      {"solution_library", solutionLibrary},
      {"model_json", modelJson},
      {"problem_json", problemJson},
      {"evaluate_line", evaluateLine},
  };
  return all;
}

}  // namespace imitate::fuzz
