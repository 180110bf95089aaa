// Problems assembled on the default scene: the calibration of the paper's setting, thread
// safety of evaluate() with collision, and bad starts.
#include "imitate/experiments/problem_setup.hpp"
#include "imitate/experiments/problem_options.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <thread>

#include "imitate/collision/scene.hpp"
#include "imitate/core/error.hpp"
#include "imitate/core/random.hpp"

namespace imitate {
namespace {

// The paper protocol's options (experiments/specs/paper.yaml: dt 0.02 s, alpha 8 /s, beta 2 /s,
// a fixed settle second) are the calibration of the scene's starts.
TEST(DefaultScene, DsAloneFailsFromTheLowStartsAndSucceedsFromTheTopOnes) {
  ProblemSetup s;
  s.options = ProblemOptions::paper();
  const ProblemFactory f(s);
  ASSERT_EQ(f.startCount(), 23);
  std::string pattern;
  for (int i = 1; i <= 23; ++i) {
    const auto p = f.make(i, s.options);
    auto ws = p->makeWorkspace();
    const Rollout& r = p->evaluate(p->initialParameters(), *ws);
    pattern += r.success ? 'S' : (r.collided ? 'c' : 'f');
    if (i <= 16) {
      EXPECT_FALSE(r.success) << "start " << i;
      EXPECT_TRUE(r.collided) << "start " << i;  // blocked, as in the paper
      EXPECT_GT(r.final_distance, p->options().success_epsilon) << "start " << i;
    } else {
      EXPECT_TRUE(r.success) << "start " << i << " final distance " << r.final_distance;
    }
  }
  // The paper: "For position 17 and bigger, the DS is sufficient to find a solution."
  EXPECT_EQ(pattern, "ccccccccccccccccSSSSSSS");
}

// With the library defaults (dt 0.005 s, alpha 12 /s, beta 3 /s, converge horizon) the DS
// alone follows the demonstrations more closely, and so into the plate from more starts: it fails
// (blocked) from starts 1-20 and succeeds from 21-23. Pinned: a change is worth a look.
TEST(DefaultScene, DsAlonePatternUnderTheLibraryDefaults) {
  ProblemSetup s;  // library defaults
  const ProblemFactory f(s);
  std::string pattern;
  for (int i = 1; i <= 23; ++i) {
    const auto p = f.make(i, s.options);
    auto ws = p->makeWorkspace();
    const Rollout& r = p->evaluate(p->initialParameters(), *ws);
    pattern += r.success ? 'S' : (r.collided ? 'c' : 'f');
  }
  std::printf("DS alone, library defaults: %s\n", pattern.c_str());
  EXPECT_EQ(pattern, "ccccccccccccccccccccSSS");
}

TEST(Problem, ParallelEvaluateWithCollisionMatchesSerialBitForBit) {
  ProblemSetup s;
  const ProblemFactory f(s);
  const auto p = f.make(12, s.options);
  std::vector<Eigen::VectorXd> params;
  Rng rng(5);
  for (int i = 0; i < 64; ++i) {
    Eigen::VectorXd x = p->initialParameters();
    for (int j = 0; j < x.size(); ++j) x[j] += 0.2 * rng.normal();
    params.push_back(x);
  }
  std::vector<double> serial(params.size()), par(params.size());
  std::vector<Eigen::MatrixXd> serial_q(params.size()), par_q(params.size());
  {
    auto ws = p->makeWorkspace();
    for (size_t i = 0; i < params.size(); ++i) {
      serial[i] = p->evaluate(params[i], *ws).reward.total;
      serial_q[i] = ws->rollout.traj.q;
    }
  }
  std::vector<std::thread> pool;
  for (int t = 0; t < 4; ++t) {
    pool.emplace_back([&, t]() {
      auto ws = p->makeWorkspace();
      for (size_t i = t; i < params.size(); i += 4) {
        par[i] = p->evaluate(params[i], *ws).reward.total;
        par_q[i] = ws->rollout.traj.q;
      }
    });
  }
  for (auto& th : pool) th.join();
  for (size_t i = 0; i < params.size(); ++i) {
    EXPECT_EQ(serial[i], par[i]) << i;
    EXPECT_TRUE((serial_q[i].array() == par_q[i].array()).all()) << i;
  }
}

TEST(Problem, StartOrGoalInsideAnObstacleIsAnInputError) {
  const Scene scene = Scene::paperDefault();
  // A posture whose hand sits inside the box (the box is an obstacle below the target).
  ArmData data(scene.arm);
  const Eigen::Vector3d inside = scene.task.box_center;
  const Eigen::VectorXd q = scene.arm.inverseKinematics(inside, scene.task.rest);
  ProblemSetup s;
  s.start = q;
  try {
    resolveProblem(s);
    FAIL() << "a start inside the box was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("inside an obstacle"), std::string::npos) << e.what();
  }
  ProblemSetup g;
  g.start_index = 20;
  g.goal = q;
  EXPECT_THROW(resolveProblem(g), InputError);
}

TEST(Problem, PenaltyAndGhostReportTheCollisionTheBlockModelStops) {
  for (const char* mode : {"block", "penalty", "ghost"}) {
    ProblemSetup s;
    s.start_index = 8;
    problemSetupOptionTable().set(s, "contact", mode);
    const auto p = resolveProblem(s).problem;
    auto ws = p->makeWorkspace();
    const Rollout& r = p->evaluate(p->initialParameters(), *ws);
    EXPECT_TRUE(r.collided) << mode;
    EXPECT_FALSE(r.success) << mode;
    const std::string m = mode;
    if (m == "penalty") {
      EXPECT_LT(r.reward.penetration, 0.0);
    }
    if (m != "block") {
      EXPECT_LT(r.min_clearance, 0.0) << mode;
    } else {
      EXPECT_GT(r.final_distance, 0.1);
    }
  }
}

}  // namespace
}  // namespace imitate
