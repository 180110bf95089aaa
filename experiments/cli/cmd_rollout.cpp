// Subcommands that run or inspect the arm in its scene: reproduce, check, scene.
#include <fstream>
#include <iostream>

#include "cli_common.hpp"
#include "imitate/collision/collision_world.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/core/error.hpp"
#include "imitate/core/trajectory_io.hpp"

namespace imitate::cli {

namespace {
struct ReproduceArgs {
  ProblemFlags problem;
  std::string out;
};
struct CheckArgs {
  std::string scene, q;
};
struct SceneArgs {
  std::string scene, out;
};
}  // namespace

void registerRolloutCommands(CLI::App& app) {
  {
    auto a = std::make_shared<ReproduceArgs>();
    auto* sub = app.add_subcommand(
        "reproduce",
        "Reproduce the learned movement with the modulated DS (no learning) and print a JSON "
        "summary: final_distance, success, steps, collided, min_clearance, reward.");
    a->problem.add(sub);
    sub->add_option("--out", a->out, "Trajectory CSV t,q_*,dq_*[,x,y,z]");
    addCommand(app, sub, [a]() {
      const ResolvedProblem rp = resolveProblem(a->problem.toSetup());
      auto ws = rp.problem->makeWorkspace();
      const Rollout& r = rp.problem->evaluate(rp.problem->initialParameters(), *ws);
      if (!a->out.empty()) writeTrajectoryCsv(r.traj, rp.problem->arm(), a->out);
      nlohmann::json j = rolloutJson(r);
      j["model"] = rp.model_source;
      if (rp.scene) j["scene"] = rp.scene_source;
      j["contact"] = a->problem.no_arm ? "none" : a->problem.contact;
      j["start"] = toJson(rp.problem->start());
      j["goal"] = toJson(rp.problem->goal());
      printJson(j);
    });
  }
}

}  // namespace imitate::cli
