// NloptMethod: options and names, the status mapping, every listed algorithm on a test problem
// with a known optimum (quadratic_problem.hpp), exact budgets (finite-difference rollouts
// included), seeds and determinism, and the default scene from a start where the DS alone fails.
#include "imitate/baselines/nlopt_method.hpp"
#include "imitate/baselines/ompl_method.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlopt.h>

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

// The default scene from start 15, where the DS alone collides with the plate.
const test::DefaultProblem& sceneProblem() {
  static const test::DefaultProblem rp = [] {
    test::DefaultProblemSetup setup;
    setup.start_index = 15;
    return test::defaultProblem(setup);
  }();
  return rp;
}

NloptMethod method(const std::string& algorithm, std::map<std::string, std::string> options = {}) {
  NloptOptions o;
  o.algorithm = algorithm;
  for (const auto& [k, v] : options) o.set(k, v);
  return NloptMethod(o);
}

// ---- options, names, statuses ---------------------------------------------------------------

TEST(NloptOptions, DefaultsAreValidAndRoundTripThroughText) {
  NloptOptions o;
  std::string why;
  EXPECT_TRUE(o.isValid(&why)) << why;
  NloptOptions p;
  p.algorithm = "GN_ISRES";
  for (const auto& [k, v] : o.toMap()) p.set(k, v);
  EXPECT_EQ(p.toMap(), o.toMap());
  p.set("gradient", "forward");
  p.set("local", "LN_BOBYQA");
  p.set("population", "40");
  EXPECT_EQ(p.gradient, FiniteDifference::kForward);
  EXPECT_EQ(p.local, "LN_BOBYQA");
  EXPECT_EQ(p.population, 40);
}

TEST(NloptOptions, BadKeysAndValuesAreInputErrors) {
  NloptOptions o;
  try {
    o.set("xtol", "1");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown option 'xtol'"));
    EXPECT_THAT(e.what(), HasSubstr("xtol_rel"));
    EXPECT_THAT(e.what(), HasSubstr("bound_radius"));
  }
  EXPECT_THROW(o.set("bound_radius", "wide"), InputError);
  EXPECT_THROW(o.set("gradient", "backward"), InputError);
  EXPECT_THROW(o.set("local", "LN_NOPE"), InputError);
  o.bound_radius = -1.0;
  std::string why;
  EXPECT_FALSE(o.isValid(&why));
  EXPECT_THAT(why, HasSubstr("bound_radius"));
  NloptOptions q;
  q.local = "G_MLSL";  // a local optimiser cannot need one itself
  EXPECT_FALSE(q.isValid(&why));
}

TEST(NloptAlgorithms, NamesAreExactlyNlopt27s) {
  const auto& names = nloptAlgorithmNames();
  ASSERT_EQ(names.size(), static_cast<size_t>(NLOPT_NUM_ALGORITHMS));
  EXPECT_EQ(names[NLOPT_GN_DIRECT], "GN_DIRECT");
  EXPECT_EQ(names[NLOPT_LN_COBYLA], "LN_COBYLA");
  EXPECT_EQ(names[NLOPT_G_MLSL_LDS], "G_MLSL_LDS");
  EXPECT_EQ(names[NLOPT_LD_SLSQP], "LD_SLSQP");
  EXPECT_EQ(names[NLOPT_GN_ESCH], "GN_ESCH");
  EXPECT_EQ(names[NLOPT_GN_AGS], "GN_AGS");
  for (const auto& a : nloptListedAlgorithms()) EXPECT_TRUE(isNloptAlgorithm(a)) << a;
  EXPECT_FALSE(isNloptAlgorithm("LN_COBYLAX"));
  EXPECT_TRUE(nloptAlgorithmNeedsGradient("LD_MMA"));
  EXPECT_FALSE(nloptAlgorithmNeedsGradient("LN_SBPLX"));
  EXPECT_TRUE(nloptAlgorithmIsStochastic("GN_CRS2_LM"));
  EXPECT_FALSE(nloptAlgorithmIsStochastic("LN_BOBYQA"));
  EXPECT_TRUE(nloptAlgorithmUsesLocal("G_MLSL_LDS"));
}

TEST(NloptMethod, UnknownAlgorithmListsTheValidNames) {
  NloptOptions o;
  o.algorithm = "LN_FOO";
  try {
    NloptMethod m(o);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown NLopt algorithm 'LN_FOO'"));
    EXPECT_THAT(e.what(), HasSubstr("LN_COBYLA"));
    EXPECT_THAT(e.what(), HasSubstr("GN_DIRECT_L"));
    EXPECT_THAT(e.what(), HasSubstr("LD_SLSQP"));
  }
  try {
    makeBaselineMethod("nlopt:LN_FOO", {});
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("LN_FOO"));
    EXPECT_THAT(e.what(), HasSubstr("GN_ISRES"));
  }
}

TEST(NloptMethod, AlgorithmsNotCompiledInAreRejectedAtConstruction) {
  NloptOptions o;
  o.algorithm = "GD_STOGO";  // NOT COMPILED in the Debian build
  if (std::string(nlopt_algorithm_name(NLOPT_GD_STOGO)).find("NOT COMPILED") == std::string::npos)
    GTEST_SKIP() << "StoGO is compiled into this NLopt";
  EXPECT_THROW(NloptMethod{o}, InputError);
}

TEST(BaselineRegistry, NamesOptionsAndChaining) {
  const auto names = baselineMethodNames();
  EXPECT_THAT(names, ::testing::Contains("nlopt:LN_COBYLA"));
  EXPECT_THAT(names, ::testing::Contains("nlopt:G_MLSL_LDS"));
  EXPECT_THAT(names, ::testing::Contains("ipopt"));
  EXPECT_EQ(names.size(), nloptListedAlgorithms().size() + 1 + 2 * omplListedPlanners().size());
  EXPECT_EQ(makeBaselineMethod("nac", {}), nullptr);
  EXPECT_EQ(makeBaselineMethod("ds-only", {}), nullptr);
  const auto m = makeBaselineMethod("nlopt:GN_ISRES", {{"bound_radius", "0.5"}});
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->name(), "nlopt:GN_ISRES");
  EXPECT_EQ(m->options().at("bound_radius"), "0.5");
  EXPECT_EQ(m->options().count("algorithm"), 0u);
  try {
    makeBaselineMethod("nlopt:LN_COBYLA", {{"radius", "1"}});
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown option 'radius'"));
    EXPECT_THAT(e.what(), HasSubstr("bound_radius"));
  }
  // An algorithm outside the listed ones is still accepted by its NLopt name.
  EXPECT_NE(makeBaselineMethod("nlopt:LD_CCSAQ", {}), nullptr);
}

TEST(NloptStatus, MapsEveryReturnCode) {
  using F = ForcedStop;
  EXPECT_EQ(nloptStatus(NLOPT_FORCED_STOP, F::kSuccess), Status::kSuccess);
  EXPECT_EQ(nloptStatus(NLOPT_FORCED_STOP, F::kBudget), Status::kBudgetExhausted);
  EXPECT_EQ(nloptStatus(NLOPT_FORCED_STOP, F::kTimeLimit), Status::kTimeLimit);
  EXPECT_EQ(nloptStatus(NLOPT_FORCED_STOP, F::kNone), Status::kFailure);
  EXPECT_EQ(nloptStatus(NLOPT_MAXEVAL_REACHED, F::kNone), Status::kBudgetExhausted);
  EXPECT_EQ(nloptStatus(NLOPT_MAXTIME_REACHED, F::kNone), Status::kTimeLimit);
  EXPECT_EQ(nloptStatus(NLOPT_SUCCESS, F::kNone), Status::kConverged);
  EXPECT_EQ(nloptStatus(NLOPT_STOPVAL_REACHED, F::kNone), Status::kConverged);
  EXPECT_EQ(nloptStatus(NLOPT_FTOL_REACHED, F::kNone), Status::kConverged);
  EXPECT_EQ(nloptStatus(NLOPT_XTOL_REACHED, F::kNone), Status::kConverged);
  EXPECT_EQ(nloptStatus(NLOPT_FAILURE, F::kNone), Status::kFailure);
  EXPECT_EQ(nloptStatus(NLOPT_INVALID_ARGS, F::kNone), Status::kFailure);
  EXPECT_EQ(nloptStatus(NLOPT_OUT_OF_MEMORY, F::kNone), Status::kFailure);
  EXPECT_EQ(nloptStatus(NLOPT_ROUNDOFF_LIMITED, F::kNone), Status::kFailure);
  // The forced reason wins: NLopt reports a forced stop however the objective ended it.
  EXPECT_EQ(nloptStatus(NLOPT_XTOL_REACHED, F::kSuccess), Status::kSuccess);
  EXPECT_EQ(nloptResultName(NLOPT_XTOL_REACHED), "NLOPT_XTOL_REACHED");
  EXPECT_STREQ(toString(ForcedStop::kBudget), "budget");
}

// ---- the test problem with a known optimum --------------------------------------------------

TEST(QuadraticProblem, TheKnownOptimumIsTheBestPoint) {
  const QuadraticCase& c = quadratic();
  const Problem& p = *c.problem;
  ASSERT_EQ(p.parameterCount(), 4);
  auto ws = p.makeWorkspace();
  const Rollout& r = p.evaluate(c.optimum, *ws);
  EXPECT_LT(r.final_distance, 1e-12);
  EXPECT_TRUE(r.success);
  const double c1 = p.options().reward.c1;
  EXPECT_NEAR(c.best_reward, -c1 * (c.constant + c.g.norm() / p.ds().dt()), 1e-12);
  // The initial means are far from it.
  EXPECT_NEAR(p.evaluate(p.initialParameters(), *ws).final_distance, c.g.norm(), 1e-12);
  Rng rng(3);
  Eigen::VectorXd lo, hi;
  p.parameterBounds(1.0, lo, hi);
  for (int i = 0; i < 2000; ++i) {
    Eigen::VectorXd x(4);
    for (int j = 0; j < 4; ++j) x[j] = rng.uniform(lo[j], hi[j]);
    if (i % 2) x = c.optimum + 0.01 * (x - c.optimum);  // also points close to it
    EXPECT_LE(p.evaluate(x, *ws).reward.total, c.best_reward + 1e-12);
  }
}

class NloptListed : public ::testing::TestWithParam<std::string> {};

// Every listed algorithm reaches the optimum set (|q_N - goal| < epsilon, the success criterion)
// and stops there.
TEST_P(NloptListed, ReachesTheKnownOptimumOfTheTestProblem) {
  const QuadraticCase& c = quadratic();
  const NloptMethod m = method(GetParam());
  Budget b;
  b.max_trials = 20000;
  Rng rng(1);
  const Summary s = m.solve(*c.problem, b, rng);
  ASSERT_EQ(s.status, Status::kSuccess) << s.briefReport() << ": " << s.message;
  EXPECT_LE(s.rollouts, b.max_trials);
  EXPECT_EQ(s.first_success_rollout, s.rollouts);
  ASSERT_TRUE(s.final_rollout);
  EXPECT_LT(s.final_rollout->final_distance, c.problem->options().success_epsilon);
  EXPECT_EQ(s.history.size(), static_cast<size_t>(s.trials));
  EXPECT_TRUE(s.history.back().success);
}

// Without stopping at success (and without NLopt's own tolerances, which stop the simplex methods
// early at the kink of |q_N - goal|), every listed algorithm gets close to the optimal reward.
// The initial step is the former default 0.1 rad/s: this checks how close a run gets, and on this
// kinked objective COBYLA and PRAXIS started with the default 0.5 (a quarter of the box, which
// serves the first success on the scenes) end 12-75% and 0-34% below the optimal value over
// seeds 1-8 (COBYLA stops ROUNDOFF_LIMITED after ~2,000 rollouts either way), against at most
// 2.1% and 2.9% with 0.1; BOBYQA, Nelder-Mead and Sbplx end within 4% with either (seed 2 here).
TEST_P(NloptListed, ApproachesTheOptimalRewardWhenRunOn) {
  const QuadraticCase& c = quadratic();
  const NloptMethod m =
      method(GetParam(), {{"xtol_rel", "0"}, {"ftol_rel", "0"}, {"initial_step", "0.1"}});
  Budget b;
  b.max_trials = 20000;
  b.stop_at_success = false;
  Rng rng(2);
  const Summary s = m.solve(*c.problem, b, rng);
  EXPECT_LE(s.rollouts, b.max_trials);
  EXPECT_EQ(s.status, Status::kSuccess) << s.message;
  // Within 2% of the optimal value: the objective's slope is c2 = 20 per rad of final distance,
  // so this is a final distance of about 1 mrad with the deviation at its optimum. ESCH (an
  // evolution strategy without step-size adaptation) stalls at about 4% of it: 5% for it.
  const double tol = GetParam() == "GN_ESCH" ? 0.05 : 0.02;
  EXPECT_GE(s.best_reward, c.best_reward - tol * std::abs(c.best_reward))
      << GetParam() << " best " << s.best_reward << " optimum " << c.best_reward << " after "
      << s.rollouts << " rollouts: " << s.message;
  EXPECT_LE(s.best_reward, c.best_reward + 1e-9);
}

// With 50 rollouts and no stop at success, no algorithm spends more than 50, finite differences
// included (on the 24 parameters of the default scene a central gradient costs 48).
TEST_P(NloptListed, NeverSpendsMoreThanTheBudget) {
  const Problem& p = *sceneProblem().problem;
  const NloptMethod m = method(GetParam());
  Budget b;
  b.max_trials = 50;
  b.stop_at_success = false;
  Rng rng(4);
  const Summary s = m.solve(p, b, rng);
  EXPECT_LE(s.rollouts, 50) << s.message;
  EXPECT_LE(s.trials, 50);
  EXPECT_GE(s.trials, 1);
  EXPECT_NE(s.status, Status::kFailure) << s.message;
  // The stopping budget also holds on the small problem, where gradients are cheaper.
  Rng rng2(4);
  const Summary q = m.solve(*quadratic().problem, b, rng2);
  EXPECT_LE(q.rollouts, 50) << q.message;
}

INSTANTIATE_TEST_SUITE_P(Listed, NloptListed, ::testing::ValuesIn(nloptListedAlgorithms()),
                         [](const auto& info) { return info.param; });

// ---- budgets, gradients, seeds --------------------------------------------------------------

TEST(NloptMethod, GradientRolloutsCountAndAGradientTheBudgetCannotPayIsNotStarted) {
  const QuadraticCase& c = quadratic();  // 4 parameters: central 8 rollouts, forward 4
  Budget b;
  b.max_trials = 20;
  b.stop_at_success = false;
  {
    Rng rng(1);
    const Summary s = method("LD_LBFGS").solve(*c.problem, b, rng);
    // Trials 1 and 2 with their gradients (9 + 9), trial 3 without (the 8 would exceed 20).
    EXPECT_EQ(s.rollouts, 19);
    EXPECT_EQ(s.trials, 3);
    EXPECT_EQ(s.status, Status::kBudgetExhausted) << s.message;
    EXPECT_EQ(s.properties.at("gradient_evaluations"), 2.0);
  }
  {
    Rng rng(1);
    const Summary s = method("LD_LBFGS", {{"gradient", "forward"}}).solve(*c.problem, b, rng);
    EXPECT_EQ(s.rollouts, 20);  // 4 x (1 + 4)
    EXPECT_EQ(s.trials, 4);
    EXPECT_EQ(s.status, Status::kBudgetExhausted) << s.message;
  }
  {
    // A separate rollout cap limits finite differences too.
    Budget r = b;
    r.max_trials = 1000;
    r.max_rollouts = 30;
    Rng rng(1);
    const Summary s = method("LD_SLSQP").solve(*c.problem, r, rng);
    EXPECT_LE(s.rollouts, 30);
    EXPECT_EQ(s.status, Status::kBudgetExhausted) << s.message;
  }
}

TEST(NloptMethod, DerivativeFreeRunsUseTheBudgetExactly) {
  Budget b;
  b.max_trials = 37;
  b.stop_at_success = false;
  Rng rng(1);
  const Summary s = method("GN_ISRES").solve(*quadratic().problem, b, rng);
  EXPECT_EQ(s.rollouts, 37);
  EXPECT_EQ(s.trials, 37);
  EXPECT_EQ(s.status, s.first_success_trial > 0 ? Status::kSuccess : Status::kBudgetExhausted);
  EXPECT_THAT(s.message, HasSubstr(s.first_success_trial > 0 ? "success" : "budget"));
}

TEST(NloptMethod, WallTimeCapIsATimeLimit) {
  // A box too small to reach the goal, a huge budget and 50 ms: the cap ends the run.
  Budget b;
  b.max_trials = 100000000;
  b.max_wall_time_s = 0.05;
  Rng rng(1);
  const NloptMethod m =
      method("GN_ISRES", {{"bound_radius", "0.01"}, {"xtol_rel", "0"}, {"ftol_rel", "0"}});
  const Summary s = m.solve(*quadratic().problem, b, rng);
  EXPECT_EQ(s.status, Status::kTimeLimit) << s.message;
  EXPECT_GE(s.wall_time_s, 0.05);
  EXPECT_LT(s.wall_time_s, 1.0);
  EXPECT_GT(s.trials, 10);
  // A cap already over before the first rollout: no trial at all.
  b.max_wall_time_s = 1e-9;
  Rng rng2(1);
  const Summary t = method("LN_COBYLA").solve(*quadratic().problem, b, rng2);
  EXPECT_EQ(t.status, Status::kTimeLimit) << t.message;
  EXPECT_EQ(t.trials, 0);
}

TEST(NloptMethod, SeedsPerturbTheStartAndRunsAreDeterministic) {
  const Problem& p = *quadratic().problem;
  Budget b;
  b.max_trials = 200;
  auto run = [&](const NloptMethod& m, std::uint64_t seed) {
    Rng rng(seed);
    return m.solve(p, b, rng);
  };
  const NloptMethod cobyla = method("LN_COBYLA");
  const Summary a = run(cobyla, 5), a2 = run(cobyla, 5), c = run(cobyla, 6);
  EXPECT_EQ(a.trials, a2.trials);
  EXPECT_EQ(a.best_params, a2.best_params);
  EXPECT_NE(a.best_params, c.best_params);
  // No perturbation: every seed starts at the model's means.
  const NloptMethod fixed = method("LN_COBYLA", {{"init_perturbation", "0"}});
  EXPECT_EQ(run(fixed, 1).best_params, run(fixed, 2).best_params);
}

TEST(NloptMethod, StochasticAlgorithmsAreDeterministicPerSeedAcrossThreads) {
  const Problem& p = *quadratic().problem;
  Budget b;
  b.max_trials = 300;
  b.stop_at_success = false;
  for (const std::string alg : {"GN_CRS2_LM", "GN_ESCH", "LN_PRAXIS"}) {
    const NloptMethod m = method(alg);
    Summary ref[2];
    for (int seed = 0; seed < 2; ++seed) {
      Rng rng(10 + seed);
      ref[seed] = m.solve(p, b, rng);
    }
    EXPECT_NE(ref[0].best_params, ref[1].best_params) << alg;
    // Both seeds again, in parallel threads: NLopt's generator must not leak between them.
    Summary par[2];
    std::thread t0([&] {
      Rng rng(10);
      par[0] = m.solve(p, b, rng);
    });
    std::thread t1([&] {
      Rng rng(11);
      par[1] = m.solve(p, b, rng);
    });
    t0.join();
    t1.join();
    for (int seed = 0; seed < 2; ++seed) {
      EXPECT_EQ(par[seed].best_params, ref[seed].best_params) << alg << " seed " << seed;
      EXPECT_EQ(par[seed].best_reward, ref[seed].best_reward) << alg;
    }
  }
}

TEST(NloptMethod, SummaryBookkeeping) {
  Budget b;
  b.max_trials = 5000;
  Rng rng(1);
  const NloptMethod m = method("LN_SBPLX");
  const Summary s = m.solve(*quadratic().problem, b, rng);
  EXPECT_EQ(s.method, "nlopt:LN_SBPLX");
  EXPECT_EQ(s.status, Status::kSuccess);
  EXPECT_EQ(s.best_params.size(), 4);
  EXPECT_EQ(s.final_params.size(), 4);
  EXPECT_GT(s.wall_time_s, 0.0);
  EXPECT_EQ(s.properties.at("forced_stop"), static_cast<double>(ForcedStop::kSuccess));
  EXPECT_EQ(s.properties.at("nlopt_result"), static_cast<double>(NLOPT_FORCED_STOP));
  Eigen::VectorXd lo, hi;
  quadratic().problem->parameterBounds(1.0, lo, hi);
  EXPECT_TRUE((s.best_params.array() >= lo.array()).all());
  EXPECT_TRUE((s.best_params.array() <= hi.array()).all());
}

TEST(NloptMethod, ConvergesWithoutSuccessIsConverged) {
  // A box too small to reach the goal: the solver converges against the bounds.
  Budget b;
  b.max_trials = 5000;
  Rng rng(1);
  const Summary s =
      method("LN_BOBYQA", {{"bound_radius", "0.05"}}).solve(*quadratic().problem, b, rng);
  EXPECT_EQ(s.status, Status::kConverged) << s.message;
  EXPECT_THAT(s.message, HasSubstr("NLOPT_"));
  EXPECT_LT(s.rollouts, 5000);
  ASSERT_TRUE(s.final_rollout);
  EXPECT_FALSE(s.final_rollout->success);
}

// ---- the default scene ----------------------------------------------------------------------

TEST(NloptMethod, CobylaFindsACollisionFreeSuccessWhereTheDsAloneFails) {
  const test::DefaultProblem& rp = sceneProblem();
  const Problem& p = *rp.problem;
  auto ws = p.makeWorkspace();
  ASSERT_FALSE(p.evaluate(p.initialParameters(), *ws).success) << "the DS alone succeeds";
  Budget b;
  b.max_trials = 3000;
  Rng rng(1);
  const Summary s = method("LN_COBYLA").solve(p, b, rng);
  ASSERT_EQ(s.status, Status::kSuccess) << s.message;
  EXPECT_LE(s.rollouts, 3000);
  ASSERT_TRUE(s.final_rollout);
  EXPECT_TRUE(s.final_rollout->success);
  EXPECT_FALSE(s.final_rollout->collided);
  EXPECT_EQ(s.final_rollout->contact_steps, 0);
  EXPECT_GE(s.final_rollout->min_clearance, 0.0);
  // The success replays: the best parameters give the same rollout.
  const Rollout& again = p.evaluate(s.best_params, *ws);
  EXPECT_TRUE(again.success);
  // And collision-free by an independent check of every posture against the scene.
  const CollisionWorld world(*rp.scene);
  auto cws = world.makeWorkspace();
  for (int k = 0; k <= p.steps(); ++k) EXPECT_FALSE(world.collides(again.traj.q.col(k), cws)) << k;
}

}  // namespace
}  // namespace imitate
