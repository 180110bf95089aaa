// IpoptMethod: options, the status mapping, the constrained optimum of a test problem with a known
// solution (quadratic_problem.hpp), the budget (ghost and finite-difference rollouts included),
// threads, and the default scene from a start where the DS alone fails.
#include "imitate/baselines/ipopt_method.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <coin/IpReturnCodes.hpp>

#include <thread>

#include "imitate/baselines/baseline_registry.hpp"
#include "imitate/collision/collision_world.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/core/error.hpp"
#include "support/default_problem.hpp"
#include "support/quadratic_problem.hpp"

namespace imitate {
namespace {

using test::makeQuadraticCase;
using test::QuadraticCase;
using ::testing::HasSubstr;

const QuadraticCase& quadratic() {
  static const QuadraticCase c = makeQuadraticCase();
  return c;
}

struct SceneCase {
  test::DefaultProblem rp;
  std::shared_ptr<const CollisionWorld> world;
};

// The default scene from start 15, where the DS alone collides with the plate.
const SceneCase& scene() {
  static const SceneCase c = [] {
    test::DefaultProblemSetup setup;
    setup.start_index = 15;
    SceneCase s;
    s.rp = test::defaultProblem(setup);
    s.world = std::make_shared<const CollisionWorld>(*s.rp.scene);
    return s;
  }();
  return c;
}

IpoptMethod ipopt(std::map<std::string, std::string> options = {}) {
  IpoptOptions o;
  for (const auto& [k, v] : options) o.set(k, v);
  return IpoptMethod(o);
}

TEST(IpoptOptions, DefaultsAreValidAndRoundTripThroughText) {
  IpoptOptions o;
  std::string why;
  EXPECT_TRUE(o.isValid(&why)) << why;
  IpoptOptions p;
  p.threads = 3;
  for (const auto& [k, v] : o.toMap()) p.set(k, v);
  EXPECT_EQ(p.toMap(), o.toMap());
  p.set("clearance_horizon", "inf");
  EXPECT_TRUE(std::isinf(p.clearance_horizon));
  p.set("segment_min", "false");
  EXPECT_FALSE(p.segment_min);
}

TEST(IpoptOptions, BadKeysAndValuesAreInputErrors) {
  IpoptOptions o;
  try {
    o.set("margin", "0.01");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown option 'margin'"));
    EXPECT_THAT(e.what(), HasSubstr("clearance_margin"));
    EXPECT_THAT(e.what(), HasSubstr("constraint_points"));
  }
  EXPECT_THROW(o.set("constraint_points", "2.5"), InputError);
  EXPECT_THROW(o.set("mu_strategy", "fast"), InputError);
  EXPECT_THROW(o.set("threads", "0"), InputError);
  o.final_margin = 1.0;
  std::string why;
  EXPECT_FALSE(o.isValid(&why));
  EXPECT_THAT(why, HasSubstr("final_margin"));
  EXPECT_THROW(IpoptMethod{o}, InputError);
  try {
    makeBaselineMethod("ipopt", {{"tolerance", "1"}});
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("acceptable_tol"));
  }
  const auto m = makeBaselineMethod("ipopt", {{"constraint_points", "10"}});
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->name(), "ipopt");
  EXPECT_EQ(m->options().at("constraint_points"), "10");
}

TEST(IpoptStatus, MapsEveryReturnStatus) {
  using F = ForcedStop;
  EXPECT_EQ(ipoptStatus(Ipopt::User_Requested_Stop, F::kSuccess), Status::kSuccess);
  EXPECT_EQ(ipoptStatus(Ipopt::User_Requested_Stop, F::kBudget), Status::kBudgetExhausted);
  EXPECT_EQ(ipoptStatus(Ipopt::User_Requested_Stop, F::kTimeLimit), Status::kTimeLimit);
  EXPECT_EQ(ipoptStatus(Ipopt::User_Requested_Stop, F::kNone), Status::kFailure);
  // A refused evaluation can end Ipopt in many ways; the callback's reason wins.
  EXPECT_EQ(ipoptStatus(Ipopt::Restoration_Failed, F::kBudget), Status::kBudgetExhausted);
  EXPECT_EQ(ipoptStatus(Ipopt::Invalid_Number_Detected, F::kBudget), Status::kBudgetExhausted);
  EXPECT_EQ(ipoptStatus(Ipopt::Solve_Succeeded, F::kNone), Status::kConverged);
  EXPECT_EQ(ipoptStatus(Ipopt::Solved_To_Acceptable_Level, F::kNone), Status::kConverged);
  EXPECT_EQ(ipoptStatus(Ipopt::Feasible_Point_Found, F::kNone), Status::kConverged);
  EXPECT_EQ(ipoptStatus(Ipopt::Search_Direction_Becomes_Too_Small, F::kNone), Status::kConverged);
  EXPECT_EQ(ipoptStatus(Ipopt::Infeasible_Problem_Detected, F::kNone), Status::kNoSolution);
  EXPECT_EQ(ipoptStatus(Ipopt::Maximum_Iterations_Exceeded, F::kNone), Status::kBudgetExhausted);
  EXPECT_EQ(ipoptStatus(Ipopt::Maximum_CpuTime_Exceeded, F::kNone), Status::kTimeLimit);
  for (int code :
       {Ipopt::Diverging_Iterates, Ipopt::Restoration_Failed, Ipopt::Error_In_Step_Computation,
        Ipopt::Not_Enough_Degrees_Of_Freedom, Ipopt::Invalid_Problem_Definition,
        Ipopt::Invalid_Option, Ipopt::Invalid_Number_Detected, Ipopt::Unrecoverable_Exception,
        Ipopt::NonIpopt_Exception_Thrown, Ipopt::Insufficient_Memory, Ipopt::Internal_Error})
    EXPECT_EQ(ipoptStatus(code, F::kNone), Status::kFailure) << ipoptStatusName(code);
  EXPECT_EQ(ipoptStatusName(Ipopt::Solve_Succeeded), "Solve_Succeeded");
  EXPECT_EQ(ipoptStatusName(Ipopt::Restoration_Failed), "Restoration_Failed");
}

// The constrained optimum min -deviation s.t. |q_N - goal| <= 0.8 epsilon has the known value
// c1 (C + (|g| - 0.8 epsilon) / dt); Ipopt converges to it.
TEST(IpoptMethod, ReachesTheKnownConstrainedOptimumOfTheTestProblem) {
  const QuadraticCase& c = quadratic();
  const Problem& p = *c.problem;
  const double r = 0.8 * p.options().success_epsilon;
  const double expected = c.constrainedDeviation(r);
  {  // the formula, checked at its optimiser through the Problem
    auto ws = p.makeWorkspace();
    const Rollout& at = p.evaluate(c.shiftTo(r), *ws);
    EXPECT_NEAR(at.final_distance, r, 1e-12);
    EXPECT_NEAR(-at.reward.deviation, expected, 1e-12);
  }
  Budget b;
  b.max_trials = 20000;
  b.stop_at_success = false;
  Rng rng(1);
  const Summary s = ipopt().solve(p, b, rng);
  EXPECT_EQ(s.properties.at("constraints"), 1.0);  // no contact model: no clearance
  EXPECT_EQ(s.properties.at("forced_stop"), static_cast<double>(ForcedStop::kNone));
  const int code = static_cast<int>(s.properties.at("ipopt_status"));
  EXPECT_TRUE(code == Ipopt::Solve_Succeeded || code == Ipopt::Solved_To_Acceptable_Level)
      << ipoptStatusName(code);
  EXPECT_EQ(s.status, Status::kSuccess) << s.message;  // its iterates met the criterion
  EXPECT_NEAR(s.properties.at("final_objective"), expected, 1e-4 * expected);
  EXPECT_LE(s.properties.at("final_ghost_distance"), r + 1e-6);
  auto ws = p.makeWorkspace();
  const Rollout& fin = p.evaluate(s.final_params, *ws);
  EXPECT_TRUE(fin.success);
  EXPECT_NEAR(-fin.reward.deviation, expected, 1e-4 * expected);
  // Every rollout counted: the ghost ones (point + finite differences) and the trials.
  EXPECT_EQ(s.rollouts, static_cast<long>(s.properties.at("ghost_rollouts")) + s.trials);
  EXPECT_LE(s.rollouts, b.max_trials);
}

TEST(IpoptMethod, StopsAtTheFirstSuccessfulIterate) {
  const QuadraticCase& c = quadratic();
  Budget b;
  b.max_trials = 20000;
  Rng rng(1);
  const Summary s = ipopt().solve(*c.problem, b, rng);
  ASSERT_EQ(s.status, Status::kSuccess) << s.message;
  EXPECT_EQ(s.first_success_rollout, s.rollouts);
  EXPECT_EQ(s.properties.at("forced_stop"), static_cast<double>(ForcedStop::kSuccess));
  EXPECT_TRUE(s.history.back().success);
  for (size_t i = 0; i + 1 < s.history.size(); ++i) EXPECT_FALSE(s.history[i].success);
  EXPECT_LT(s.rollouts, 200);  // a handful of iterations of 4 + 1 + 1 rollouts
}

TEST(IpoptMethod, NeverSpendsMoreThanTheBudget) {
  for (long cap : {1L, 5L, 24L, 25L, 26L, 50L, 77L}) {
    Budget b;
    b.max_trials = cap;
    b.stop_at_success = false;
    Rng rng(2);
    const Summary s = ipopt({}).solve(*scene().rp.problem, b, rng);
    EXPECT_LE(s.rollouts, cap) << s.message;
    EXPECT_EQ(s.status, s.first_success_trial > 0 ? Status::kSuccess : Status::kBudgetExhausted)
        << cap << ": " << s.message;
    if (cap >= 26) {  // a point, a 24-parameter gradient, then its trial
      EXPECT_GE(s.trials, 1);
    }
    Rng rng2(2);
    const Summary q = ipopt().solve(*quadratic().problem, b, rng2);
    EXPECT_LE(q.rollouts, cap) << q.message;
  }
}

TEST(IpoptMethod, FindsACollisionFreeSuccessWhereTheDsAloneFails) {
  const SceneCase& sc = scene();
  const Problem& p = *sc.rp.problem;
  auto ws = p.makeWorkspace();
  ASSERT_FALSE(p.evaluate(p.initialParameters(), *ws).success) << "the DS alone succeeds";
  Budget b;
  b.max_trials = 3000;
  Rng rng(1);
  const Summary s = ipopt({}).solve(p, b, rng);
  ASSERT_EQ(s.status, Status::kSuccess) << s.message;
  EXPECT_EQ(s.properties.at("constraints"), 21.0);
  EXPECT_LE(s.rollouts, 3000);
  ASSERT_TRUE(s.final_rollout);
  EXPECT_TRUE(s.final_rollout->success);
  EXPECT_FALSE(s.final_rollout->collided);
  EXPECT_GE(s.final_rollout->min_clearance, 0.0);
  const Rollout& again = p.evaluate(s.best_params, *ws);
  EXPECT_TRUE(again.success);
  auto cws = sc.world->makeWorkspace();
  for (int k = 0; k <= p.steps(); ++k)
    EXPECT_FALSE(sc.world->collides(again.traj.q.col(k), cws)) << k;
}

TEST(IpoptMethod, TheProblemsContactModelMeasuresClearanceExactlyWithAnInfiniteHorizon) {
  const Problem& p = *scene().rp.problem;
  Budget b;
  b.max_trials = 3000;
  Rng rng(1);
  const Summary s = ipopt({{"clearance_horizon", "inf"}}).solve(p, b, rng);
  EXPECT_EQ(s.properties.at("constraints"), 21.0);
  EXPECT_EQ(s.status, Status::kSuccess) << s.message;
  // The constrained clearance it reports is an exact distance of the independent world.
  ASSERT_TRUE(s.final_rollout);
  auto cws = scene().world->makeWorkspace();
  double smallest = std::numeric_limits<double>::infinity();
  for (int k = 1; k <= s.final_rollout->traj.steps(); ++k)
    smallest =
        std::min(smallest, scene().world->distance(s.final_rollout->traj.q.col(k), cws).distance);
  EXPECT_GT(smallest, 0.0);
}

TEST(IpoptMethod, ThreadsAndParallelSolvesGiveTheSameResult) {
  const Problem& p = *scene().rp.problem;
  Budget b;
  b.max_trials = 400;
  b.stop_at_success = false;
  Rng rng(3);
  const Summary one = ipopt({}).solve(p, b, rng);
  Rng rng2(3);
  const Summary two = ipopt({{"threads", "2"}}).solve(p, b, rng2);
  EXPECT_EQ(one.rollouts, two.rollouts);
  EXPECT_EQ(one.trials, two.trials);
  EXPECT_EQ(one.final_params, two.final_params);
  // Two solves at once (Ipopt's MUMPS is serialised inside): the same as alone.
  Summary par[2];
  std::thread t0([&] {
    Rng r(3);
    par[0] = ipopt({}).solve(p, b, r);
  });
  std::thread t1([&] {
    Rng r(3);
    par[1] = ipopt({}).solve(p, b, r);
  });
  t0.join();
  t1.join();
  for (const Summary& s : par) {
    EXPECT_EQ(s.rollouts, one.rollouts);
    EXPECT_EQ(s.final_params, one.final_params);
  }
}

TEST(IpoptMethod, SeedsPerturbTheStart) {
  const QuadraticCase& c = quadratic();
  Budget b;
  b.max_trials = 2000;
  auto run = [&](const IpoptMethod& m, std::uint64_t seed) {
    Rng rng(seed);
    return m.solve(*c.problem, b, rng);
  };
  const IpoptMethod m = ipopt();
  EXPECT_EQ(run(m, 4).best_params, run(m, 4).best_params);
  EXPECT_NE(run(m, 4).best_params, run(m, 5).best_params);
  const IpoptMethod fixed = ipopt({{"init_perturbation", "0"}});
  EXPECT_EQ(run(fixed, 4).best_params, run(fixed, 5).best_params);
}

TEST(IpoptMethod, WallTimeCapIsATimeLimit) {
  Budget b;
  b.max_trials = 100000;
  b.max_wall_time_s = 1e-9;
  Rng rng(1);
  const Summary s = ipopt({}).solve(*scene().rp.problem, b, rng);
  EXPECT_EQ(s.status, Status::kTimeLimit) << s.message;
  EXPECT_EQ(s.trials, 0);
}

}  // namespace
}  // namespace imitate
