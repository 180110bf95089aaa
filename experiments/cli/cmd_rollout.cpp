// Subcommands that run or inspect the arm in its scene: reproduce, check, scene.
#include <fstream>
#include <iostream>

#include "cli_common.hpp"
#include "imitate/collision/collision_world.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/core/error.hpp"
#include "imitate/core/trajectory_io.hpp"
#include "imitate/experiments/problem_setup.hpp"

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
      if (!a->out.empty()) writeTrajectoryCsv(r.usedTrajectory(), rp.problem->arm(), a->out);
      nlohmann::json j = rolloutJson(r);
      j["model"] = rp.model_source;
      if (rp.scene) j["scene"] = rp.scene_source;
      j["contact"] = a->problem.no_arm ? "none" : a->problem.option("contact");
      j["start"] = toJson(rp.problem->start());
      j["goal"] = toJson(rp.problem->goal());
      printJson(j);
    });
  }
  {
    auto a = std::make_shared<CheckArgs>();
    auto* sub = app.add_subcommand(
        "check",
        "Collision check of one posture: JSON with collision (obstacles or self), signed "
        "distance (negative: penetration depth), the nearest link and obstacle, every collision "
        "shape in world coordinates (capsules as a, b, radius, named after their URDF link), the "
        "hand position, and each self-collision pair with its distance.");
    sub->add_option("--scene", a->scene,
                    "Scene YAML, or a built-in scene: paper (the default) or panda");
    sub->add_option("--q", a->q, "Posture q0,q1,... [rad] (use --q=... for negative values)")
        ->required();
    addCommand(app, sub, [a]() {
      auto scene = resolveScene(a->scene);
      const Eigen::VectorXd q = parseVector(a->q, "--q");
      if (q.size() != scene->arm.dof())
        throw InputError("--q: expected " + std::to_string(scene->arm.dof()) +
                         " joint values, got " + std::to_string(q.size()));
      nlohmann::json j = nlohmann::json::parse(postureReportJson(*scene, q));
      printJson(j);
    });
  }
  {
    auto a = std::make_shared<SceneArgs>();
    auto* sub = app.add_subcommand(
        "scene",
        "Write the resolved scene as JSON: obstacles, target, starts as joint vectors, goal "
        "posture, the arm geometry, and the arm at the goal posture in world coordinates "
        "(at_goal: every shape, the hand, the self-collision pairs with their distances).");
    sub->add_option("--scene", a->scene,
                    "Scene YAML, or a built-in scene: paper (the default) or panda");
    sub->add_option("--out", a->out, "Output JSON")->required();
    addCommand(app, sub, [a]() {
      auto scene = resolveScene(a->scene);
      std::ofstream out(a->out);
      if (!out) throw InputError(a->out + ": cannot open for writing");
      out << sceneToJson(*scene) << '\n';
      if (!out) throw InputError(a->out + ": write failed");
      printJson({{"obstacles", scene->allObstacles().size()},
                 {"starts", scene->task.startCount()},
                 {"out", a->out}});
    });
  }
}

}  // namespace imitate::cli
