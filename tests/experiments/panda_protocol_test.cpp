// The Panda end to end: the built-in `panda` scene (the URDF arm with self-collision, a table, a
// box and a calibrated plate) gives the paper's DS-alone pattern, and the Panda spec's --quick
// protocol runs every default-protocol method on it, in process, on two threads.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include <unistd.h>  // getpid: a scratch directory per process

#include "imitate/collision/scene.hpp"
#include "imitate/core/problem.hpp"
#include "imitate/experiments/experiment_spec.hpp"
#include "imitate/experiments/problem_setup.hpp"
#include "imitate/experiments/runner.hpp"

namespace imitate {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

TEST(PandaScene, IsTheUrdfArmWithSelfCollisionOnATable) {
  const Scene s = Scene::builtin("panda");
  EXPECT_EQ(s.arm_name, "panda");
  EXPECT_EQ(s.arm.dof(), 7);
  EXPECT_EQ(s.task.startCount(), 23);
  EXPECT_FALSE(s.geometry.self_pairs.empty());
  ASSERT_TRUE(s.table_height.has_value());
  // The file the library compiled in is the one in the source tree.
  const Scene f = loadScene(IMITATE_SOURCE_DIR "/collision/scenes/panda.yaml");
  EXPECT_EQ(f.allObstacles().size(), s.allObstacles().size());
  EXPECT_EQ(f.task.goalPosture(f.arm), s.task.goalPosture(s.arm));
  // The text problem.json embeds for a built-in scene parses back to the same scene.
  const Scene t = parseScene(Scene::builtinYaml("panda"), "embedded");
  EXPECT_EQ(t.task.goalPosture(t.arm), s.task.goalPosture(s.arm));
  const Scene paper = parseScene(Scene::builtinYaml("paper"), "embedded");
  EXPECT_EQ(paper.task.goalPosture(paper.arm),
            Scene::paperDefault().task.goalPosture(Scene::paperDefault().arm));
}

// As in the paper's Fig. 4: the learned movement alone fails from the lower starts (1-16: the
// plate, and for 1-11 the box's side too) and succeeds from the upper ones (17-23).
TEST(PandaScene, TheDsAloneFailsFromTheLowerStartsAndSucceedsFromTheUpperOnes) {
  for (int i = 1; i <= 23; ++i) {
    ProblemSetup setup;
    setup.options = ProblemOptions::paper();  // the panda spec's calibration
    setup.scene_path = "panda";
    setup.start_index = i;
    const ResolvedProblem rp = resolveProblem(setup);
    auto ws = rp.problem->makeWorkspace();
    const Rollout& r = rp.problem->evaluate(rp.problem->initialParameters(), *ws);
    EXPECT_EQ(r.success, i >= 17) << "start " << i << ": final distance " << r.final_distance;
  }
}

TEST(PandaProtocol, TheQuickSpecRunsEveryDefaultMethod) {
  ExperimentSpec spec = loadExperimentSpec(IMITATE_SOURCE_DIR "/experiments/specs/panda.yaml");
  const ExperimentSpec paper = defaultExperimentSpec();
  ASSERT_EQ(spec.methods.size(), paper.methods.size());  // every method of the default protocol
  spec.makeQuick();
  const fs::path dir =
      fs::temp_directory_path() / ("imitate_panda_protocol_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  RunnerOptions o;
  o.out_dir = dir.string();
  o.jobs = 2;
  o.progress = false;
  const RunOutcome out = runExperiment(spec, o);
  ASSERT_FALSE(out.interrupted);
  std::ifstream in(dir / "results.jsonl");
  std::map<std::string, std::map<int, int>> successes;  // method -> start -> successful runs
  std::map<std::string, int> cells;
  std::string line;
  while (std::getline(in, line)) {
    const json r = json::parse(line);
    if (r.value("type", "") == "header") continue;
    const std::string m = r.at("method").get<std::string>();
    ++cells[m];
    successes[m][r.at("start").get<int>()] += r.at("success").get<bool>() ? 1 : 0;
  }
  ASSERT_EQ(cells.size(), spec.methods.size());
  for (const auto& [m, n] : cells) EXPECT_EQ(n, 8) << m;  // 4 starts x 2 runs
  // The DS alone keeps its pattern on the quick starts 1, 9, 16, 20.
  EXPECT_EQ(successes["ds-only"], (std::map<int, int>{{1, 0}, {9, 0}, {16, 0}, {20, 2}}));
  // Every adapting method solves every cell within the quick budget (2,000 trials); only the
  // ablation without the DS (nac-no-ds, which fails on HOAP-3 too) does not.
  // The OMPL planners stop at a wall-time cap per attempt (planning_time, simplify_time): under
  // a sanitizer, ~10x slower, their outcome depends on the machine, so there they only run.
#ifdef IMITATE_SANITIZED  // gcc's and clang's ASan builds alike
  const bool timed_ok = false;
#else
  const bool timed_ok = true;
#endif
  for (const auto& [m, by_start] : successes) {
    // The zero-trial modulation fails Panda starts 1-6 (the fingers meet the box's side wall);
    // modulation+cmaes learns on top of it and must solve every cell.
    if (m == "ds-only" || m == "nac-no-ds" || m == "modulation") continue;
    if (!timed_ok && m.find("ompl") != std::string::npos) continue;
    int total = 0;
    for (const auto& [start, k] : by_start) total += k;
    EXPECT_EQ(total, 8) << m;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace imitate
