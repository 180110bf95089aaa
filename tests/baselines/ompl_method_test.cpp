// OmplMethod: every listed planner finds a path the world re-checks clean where the DS alone is
// blocked, the projection onto the GMR means is exact on its own span, invalid start and goal give
// their statuses at once, bad names list the valid ones, the budget holds, seeds reproduce.
#include "imitate/baselines/ompl_method.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "imitate/baselines/baseline_registry.hpp"
#include "imitate/collision/collision_world.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/core/error.hpp"
#include "imitate/core/random.hpp"
#include "support/default_problem.hpp"

namespace imitate {
namespace {

struct Case {
  test::DefaultProblem rp;
  std::shared_ptr<const CollisionWorld> world;
};

const Case& blocked(int start) {
  static std::map<int, Case> cases;
  auto it = cases.find(start);
  if (it == cases.end()) {
    test::DefaultProblemSetup setup;
    setup.start_index = start;
    Case c;
    c.rp = test::defaultProblem(setup);
    c.world = std::make_shared<const CollisionWorld>(*c.rp.scene);
    it = cases.emplace(start, std::move(c)).first;
  }
  return it->second;
}

// Every posture along the path, at most `resolution` of arm-point motion apart, is free.
bool pathIsClean(const CollisionWorld& world, const Eigen::MatrixXd& path, double resolution) {
  auto ws = world.makeWorkspace();
  for (int i = 0; i < path.cols(); ++i) {
    if (world.collides(path.col(i), ws)) return false;
    if (i == 0) continue;
    const Eigen::VectorXd dq = path.col(i) - path.col(i - 1);
    const int sub = static_cast<int>(
        std::ceil(world.displacementBound(path.col(i - 1), path.col(i)) / resolution));
    for (int s = 1; s < sub; ++s)
      if (world.collides(path.col(i - 1) + (static_cast<double>(s) / sub) * dq, ws)) return false;
  }
  return true;
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(OmplMethod, TheDsAloneIsBlockedFromTheTestStarts) {
  for (int start : {9, 12}) {
    const Problem& p = *blocked(start).rp.problem;
    auto ws = p.makeWorkspace();
    EXPECT_FALSE(p.evaluate(p.initialParameters(), *ws).success) << start;
  }
}

TEST(OmplMethod, EveryListedPlannerFindsAPathThatRechecksCleanTenTimesFiner) {
  for (int start : {9, 12}) {
    const Case& c = blocked(start);
    for (const auto& planner : omplListedPlanners()) {
#ifdef IMITATE_SANITIZED
      // Under ASan, Debian's uninstrumented libompl crashes in its informed sampler
      // (ProlateHyperspheroid, reached from RRTstar's solve): an Eigen template it calls resolves
      // to our instrumented copy. The Release suite covers these planners.
      if (planner == "RRTstar" || planner == "InformedRRTstar" || planner == "BITstar") continue;
#endif
      OmplOptions o;
      o.planner = planner;
      o.planning_time = planner == "RRTConnect" || planner == "KPIECE1" ? 2.0 : 0.6;
      const OmplMethod m(o);
      const auto t0 = std::chrono::steady_clock::now();
      const OmplPlan plan = m.plan(*c.rp.problem, 7);
      EXPECT_LT(seconds(t0), o.planning_time + o.simplify_time + 1.0) << planner;
      ASSERT_EQ(plan.status, Status::kSuccess)
          << planner << " from " << start << ": " << plan.message;
      ASSERT_GE(plan.path.cols(), 2);
      EXPECT_TRUE(plan.path.col(0).isApprox(c.rp.problem->start()));
      EXPECT_TRUE(plan.path.col(plan.path.cols() - 1).isApprox(c.rp.problem->goal()));
      EXPECT_GT(plan.validity_checks, 0);
      EXPECT_TRUE(pathIsClean(*c.world, plan.path, 0.1 * o.resolution))
          << planner << " from " << start;
    }
  }
}

TEST(OmplMethod, TheNominalObjectiveAndAClearanceStillGiveCleanPaths) {
  const Case& c = blocked(9);
  for (const char* planner : {"RRTstar", "RRTConnect"}) {
    OmplOptions o;
    o.planner = planner;
    const bool star = o.planner == "RRTstar";
    o.objective = star ? OmplObjective::kNominal : OmplObjective::kLength;
    o.clearance = star ? 0.0 : 0.01;
    o.planning_time = star ? 0.6 : 2.0;
    const OmplMethod m(o);
    const OmplPlan plan = m.plan(*c.rp.problem, 4);
    ASSERT_EQ(plan.status, Status::kSuccess) << planner << ": " << plan.message;
    EXPECT_TRUE(pathIsClean(*c.world, plan.path, 0.1 * o.resolution)) << planner;
  }
}

TEST(OmplMethod, ProjectionIsExactOnTheSpanOfTheGmrProfile) {
  const Problem& p = *blocked(9).rp.problem;
  Rng rng(3);
  for (int rep = 0; rep < 3; ++rep) {
    Eigen::VectorXd means(p.parameterCount());
    for (int i = 0; i < means.size(); ++i) means[i] = rng.uniform(-1.0, 1.0);
    Eigen::MatrixXd V(p.dim(), p.steps());
    p.profile(means, V);
    const Eigen::VectorXd back = OmplMethod::projectVelocitiesToMeans(p, V);
    EXPECT_LT((back - means).cwiseAbs().maxCoeff(), 1e-8);
  }
  EXPECT_THROW(OmplMethod::projectVelocitiesToMeans(p, Eigen::MatrixXd::Zero(p.dim(), 3)),
               std::invalid_argument);
}

TEST(OmplMethod, TimeParameterisationIsBellShapedAndHoldsTheGoal) {
  const Problem& p = *blocked(9).rp.problem;
  Eigen::MatrixXd path(p.dim(), 3);
  path.col(0) = p.start();
  path.col(2) = p.goal();
  path.col(1) = 0.5 * (p.start() + p.goal()) + Eigen::VectorXd::Constant(p.dim(), 0.1);
  const Trajectory traj = OmplMethod::timeParameterise(p, path);
  ASSERT_EQ(traj.steps(), p.steps());
  EXPECT_TRUE(traj.q.col(0).isApprox(p.start()));
  EXPECT_TRUE(traj.q.col(p.steps()).isApprox(p.goal()));
  const double T = p.ds().duration();
  double peak = 0.0;
  int peak_k = 0;
  for (int k = 1; k <= p.steps(); ++k) {
    const double speed = traj.dq.col(k).norm();
    if (traj.t[k] > T + p.ds().dt()) {
      EXPECT_EQ(speed, 0.0) << k;
    }
    if (speed > peak) {
      peak = speed;
      peak_k = k;
    }
  }
  EXPECT_NEAR(traj.t[peak_k], 0.5 * T, 0.1 * T);
  EXPECT_LT(traj.dq.col(1).norm(), 0.05 * peak);
}

TEST(OmplMethod, ProjectedAndDirectScoringRecordOneTrialEach) {
  const Case& c = blocked(9);
  for (auto scoring : {OmplScoring::kProjected, OmplScoring::kDirect}) {
    OmplOptions o;
    o.scoring = scoring;
    o.attempts = 1;  // one plan, one trial
    const OmplMethod m(o);
    Rng rng(1);
    const Summary s = m.solve(*c.rp.problem, Budget{}, rng);
    EXPECT_EQ(s.trials, 1) << m.name();
    EXPECT_EQ(s.rollouts, 1);
    ASSERT_EQ(s.history.size(), 1u);
    EXPECT_EQ(s.properties.at("path_found"), 1.0);
    EXPECT_TRUE(s.properties.count("ompl_seed"));
    ASSERT_TRUE(s.final_rollout.has_value());
    EXPECT_EQ(s.success(), s.final_rollout->success);
    if (scoring == OmplScoring::kDirect) {
      // The planned path is free and ends at the goal: the direct rollout succeeds.
      EXPECT_TRUE(s.success()) << s.message;
      EXPECT_FALSE(s.final_rollout->collided);
      EXPECT_LT(s.final_rollout->final_distance, 1e-9);
      EXPECT_GE(s.final_rollout->min_clearance, 0.0);
    } else {
      auto ws = c.rp.problem->makeWorkspace();
      const Rollout& r = c.rp.problem->evaluate(s.final_params, *ws);
      EXPECT_EQ(r.success, s.final_rollout->success);
      EXPECT_DOUBLE_EQ(r.reward.total, s.best_reward);
      EXPECT_EQ(s.best_params, s.final_params);
    }
  }
}

// A posture of the world that collides, found by a seeded search.
Eigen::VectorXd collidingPosture(const CollisionWorld& world, const Problem& p,
                                 std::uint64_t seed) {
  Rng rng(seed);
  auto ws = world.makeWorkspace();
  const JointLimits& lim = p.ds().limits();
  Eigen::VectorXd q(p.dim());
  for (int tries = 0; tries < 100000; ++tries) {
    for (int j = 0; j < p.dim(); ++j) q[j] = rng.uniform(lim.lower[j], lim.upper[j]);
    if (world.collides(q, ws)) return q;
  }
  ADD_FAILURE() << "no colliding posture found";
  return q;
}

TEST(OmplMethod, StartOrGoalInCollisionFailsAtOnce) {
  // The planner's geometry is the Problem's contact model, and a Problem with one refuses a start
  // or goal inside an obstacle at construction, naming it: nothing is planned. (A posture that
  // only touches passes the Problem and gets kInvalidStart / kInvalidGoal from plan().)
  const Case& c = blocked(9);
  const Eigen::VectorXd bad = collidingPosture(*c.world, *c.rp.problem, 5);
  for (bool bad_start : {true, false}) {
    test::DefaultProblemSetup setup;
    setup.start_index = 9;
    if (bad_start) {
      setup.start_index = 0;
      setup.start = bad;
    } else {
      setup.goal = bad;
    }
    const auto t0 = std::chrono::steady_clock::now();
    try {
      (void)test::defaultProblem(setup);
      ADD_FAILURE() << "no throw";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(bad_start ? "start" : "goal"), std::string::npos) << what;
      EXPECT_NE(what.find("inside an obstacle"), std::string::npos) << what;
    }
    EXPECT_LT(seconds(t0), 0.5);
  }
}

TEST(OmplMethod, BadNamesAndOptionsListTheValidOnes) {
  try {
    makeBaselineMethod("ompl:NoSuchPlanner", {});
    FAIL() << "no throw";
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const auto& p : omplListedPlanners()) EXPECT_NE(what.find(p), std::string::npos) << p;
  }
  EXPECT_THROW(makeBaselineMethod("ompl:RRTConnect:sideways", {}), InputError);
  try {
    makeBaselineMethod("ompl:RRTConnect", {{"no_such_key", "1"}});
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("planning_time"), std::string::npos) << e.what();
  }
  EXPECT_THROW(makeBaselineMethod("ompl:RRTConnect", {{"objective", "short"}}), InputError);
  EXPECT_THROW(makeBaselineMethod("ompl:RRTConnect", {{"planning_time", "0"}}), InputError);
  {  // the planner needs the Problem's contact model: without one, solving is refused
    auto m = makeBaselineMethod("ompl:RRTConnect", {});
    ASSERT_NE(m, nullptr);
    EXPECT_TRUE(m->requirements().contact_model);
    test::DefaultProblemSetup setup;
    setup.start_index = 9;
    setup.contact = "none";
    const test::DefaultProblem free = test::defaultProblem(setup);
    Rng rng(1);
    EXPECT_THROW(m->solve(*free.problem, Budget{}, rng), InputError);
  }
  EXPECT_EQ(makeBaselineMethod("nac", {}), nullptr);

  auto m = makeBaselineMethod("ompl:KPIECE1:direct", {{"objective", "nominal"}});
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->name(), "ompl:KPIECE1:direct");
  EXPECT_EQ(m->options().at("objective"), "nominal");
  EXPECT_EQ(makeBaselineMethod("ompl:RRTConnect", {})->name(), "ompl:RRTConnect:projected");
  // toMap round-trips through set.
  OmplOptions a, b;
  a.planning_time = 0.25;
  a.objective = OmplObjective::kNominal;
  a.attempts = 3;
  a.verbose = true;
  for (const auto& [k, v] : a.toMap()) b.set(k, v);
  EXPECT_EQ(a.toMap(), b.toMap());
  const auto names = baselineMethodNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "ompl:BITstar:direct"), names.end());
}

TEST(OmplMethod, BudgetIsRespected) {
  const Case& c = blocked(12);
  {  // a validity-check cap stops planning
    OmplOptions o;
    o.max_validity_checks = 50;
    o.planning_time = 5.0;
    const OmplMethod m(o);
    const OmplPlan plan = m.plan(*c.rp.problem, 3);
    EXPECT_EQ(plan.status, Status::kNoSolution) << plan.message;
    EXPECT_LT(plan.validity_checks, 2000);
    EXPECT_LT(plan.planning_time_s, 1.0);
  }
  {  // attempts stop at the trial cap
    OmplOptions o;
    o.attempts = 10;
    o.clearance = 0.0;
    const OmplMethod m(o);
    Budget b;
    b.max_trials = 2;
    b.stop_at_success = false;
    Rng rng(2);
    const Summary s = m.solve(*c.rp.problem, b, rng);
    EXPECT_LE(s.trials, 2);
    EXPECT_LE(s.rollouts, 2);
  }
  {  // the wall-time cap bounds planning of an optimising planner
    OmplOptions o;
    o.planner = "RRTstar";
    o.planning_time = 10.0;
    const OmplMethod m(o);
    Budget b;
    b.max_wall_time_s = 0.3;
    Rng rng(2);
    const auto t0 = std::chrono::steady_clock::now();
    const Summary s = m.solve(*c.rp.problem, b, rng);
    EXPECT_LT(seconds(t0), 0.3 + o.simplify_time + 0.5);
    EXPECT_LE(s.properties.at("planning_time_s"), 0.3 + o.simplify_time + 0.2);
  }
}

TEST(OmplMethod, SameSeedSameResult) {
  const Case& c = blocked(12);
  OmplOptions o;
  const OmplMethod m(o);
  Rng r1(11), r2(11);
  const Summary a = m.solve(*c.rp.problem, Budget{}, r1);
  const Summary b = m.solve(*c.rp.problem, Budget{}, r2);
  EXPECT_EQ(a.properties.at("ompl_seed"), b.properties.at("ompl_seed"));
  EXPECT_EQ(a.properties.at("path_waypoints"), b.properties.at("path_waypoints"));
  EXPECT_EQ(a.properties.at("path_length"), b.properties.at("path_length"));
  EXPECT_EQ(a.final_params, b.final_params);
  EXPECT_EQ(a.best_reward, b.best_reward);
  const OmplPlan p1 = m.plan(*c.rp.problem, 99), p2 = m.plan(*c.rp.problem, 99);
  EXPECT_EQ(p1.path, p2.path);
}

TEST(OmplMethod, ParallelRunsMatchSequentialOnes) {
  const Case& c = blocked(9);
  OmplOptions o;
  const OmplMethod m(o);  // RRTConnect: stops at its first path, so seeded runs repeat
  auto run = [&](std::uint64_t seed) {
    Rng rng(seed);
    return m.solve(*c.rp.problem, Budget{}, rng);
  };
  const Summary a = run(21), b = run(22);
  Summary pa, pb;
  std::thread t1([&] { pa = run(21); });
  std::thread t2([&] { pb = run(22); });
  t1.join();
  t2.join();
  EXPECT_EQ(a.properties.at("ompl_seed"), pa.properties.at("ompl_seed"));
  EXPECT_EQ(b.properties.at("ompl_seed"), pb.properties.at("ompl_seed"));
  EXPECT_EQ(a.status, pa.status);
  EXPECT_EQ(b.status, pb.status);
  EXPECT_EQ(a.properties.at("path_length"), pa.properties.at("path_length"));
  EXPECT_EQ(b.properties.at("path_length"), pb.properties.at("path_length"));
  EXPECT_EQ(a.final_params, pa.final_params);
  EXPECT_EQ(b.final_params, pb.final_params);
}

}  // namespace
}  // namespace imitate

namespace imitate {
namespace {

// Direct scoring is the Problem's own path score: the summary's rollout equals
// Problem::evaluatePath of the time-parameterised plan, field by field.
TEST(OmplMethod, DirectScoringIsTheProblemsPathScore) {
  const Case& c = blocked(12);
  const Problem& p = *c.rp.problem;
  OmplOptions o;
  o.scoring = OmplScoring::kDirect;
  o.attempts = 1;
  const OmplMethod m(o);
  Rng rng(4);
  const Summary s = m.solve(p, Budget{}, rng);
  ASSERT_TRUE(s.final_rollout);
  Rng again(4);
  const unsigned seed = static_cast<unsigned>(again.next() & 0xffffffffu);
  const OmplPlan plan = m.plan(p, seed);
  ASSERT_EQ(plan.status, Status::kSuccess) << plan.message;
  const Trajectory traj = OmplMethod::timeParameterise(p, plan.path);
  auto ws = p.makeWorkspace();
  const Rollout& r = p.evaluatePath(traj.q, *ws);
  EXPECT_EQ(s.final_rollout->traj.q, r.traj.q);
  EXPECT_EQ(s.final_rollout->reward.total, r.reward.total);
  EXPECT_EQ(s.final_rollout->final_distance, r.final_distance);
  EXPECT_EQ(s.final_rollout->success, r.success);
  EXPECT_EQ(s.success(), r.success);
}

}  // namespace
}  // namespace imitate
