// Baseline costs on the default scene from start 15 (24 parameters, 201 steps): the NLopt
// objective (one deterministic rollout with the blocking contact model), a whole NLopt run
// (objective plus NLopt's own work), and Ipopt's ghost evaluation (a contact-free rollout plus the
// segment clearances, exact or with the default horizon), with the finite-difference gradient of
// it that one Ipopt iteration pays.
#include <benchmark/benchmark.h>

#include "imitate/baselines/ghost_programme.hpp"
#include "imitate/baselines/ipopt_method.hpp"
#include "imitate/baselines/nlopt_method.hpp"
#include "imitate/collision/collision_world.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/collision/scene_contact.hpp"
#include "imitate/core/default_model.hpp"

namespace {
using namespace imitate;

struct Fixture {
  Scene scene = Scene::paperDefault();
  std::shared_ptr<const CollisionWorld> world = std::make_shared<const CollisionWorld>(scene);
  std::shared_ptr<const Problem> problem;
  std::shared_ptr<const Problem> free_problem;  ///< the same without a contact model
  Eigen::VectorXd mu;  ///< a point near the initial means, as a solver would ask for
  Fixture() {
    const VelocityModel model = learnDefaultModel(scene.arm, scene.task);
    const Eigen::VectorXd start = scene.task.startPostures(scene.arm)[14];
    const Eigen::VectorXd goal = scene.task.goalPosture(scene.arm);
    problem = std::make_shared<const Problem>(std::make_shared<const ArmModel>(scene.arm), model,
                                              ProblemOptions::paper(), start, goal,
                                              std::make_shared<const SceneContactModel>(world));
    free_problem =
        std::make_shared<const Problem>(std::make_shared<const ArmModel>(scene.arm), model,
                                        ProblemOptions::paper(), start, goal, nullptr);
    mu = problem->initialParameters();
    Rng rng(1);
    for (int i = 0; i < mu.size(); ++i) mu[i] += 0.05 * rng.normal();
  }
};
const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_NloptObjectiveRollout(benchmark::State& state) {
  const auto& f = fixture();
  auto ws = f.problem->makeWorkspace();
  for (auto _ : state) benchmark::DoNotOptimize(-f.problem->evaluate(f.mu, *ws).reward.total);
  state.counters["rollouts/s"] =
      benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_NloptObjectiveRollout);

// A whole run of `algorithm` for 500 rollouts without stopping at success.
void nloptRun(benchmark::State& state, const char* algorithm) {
  const auto& f = fixture();
  NloptOptions o;
  o.algorithm = algorithm;
  const NloptMethod m(o);
  Budget b;
  b.max_trials = 500;
  b.stop_at_success = false;
  long rollouts = 0;
  for (auto _ : state) {
    Rng rng(1);
    rollouts += m.solve(*f.problem, b, rng).rollouts;
  }
  state.counters["rollouts/s"] =
      benchmark::Counter(static_cast<double>(rollouts), benchmark::Counter::kIsRate);
}
void BM_NloptRunCobyla(benchmark::State& state) { nloptRun(state, "LN_COBYLA"); }
void BM_NloptRunIsres(benchmark::State& state) { nloptRun(state, "GN_ISRES"); }
void BM_NloptRunLbfgs(benchmark::State& state) { nloptRun(state, "LD_LBFGS"); }
BENCHMARK(BM_NloptRunCobyla)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NloptRunIsres)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NloptRunLbfgs)->Unit(benchmark::kMillisecond);

// Ipopt's ghost evaluation; range(0): constraint points M, range(1): 1 = exact clearances.
void BM_IpoptGhostEvaluation(benchmark::State& state) {
  const auto& f = fixture();
  GhostProgrammeOptions o;
  o.constraint_points = static_cast<int>(state.range(0));
  if (state.range(1)) o.clearance_horizon = std::numeric_limits<double>::infinity();
  const GhostProgramme gp(*f.problem, o);
  auto ws = gp.makeWorkspace();
  Eigen::VectorXd g(gp.constraints());
  double obj = 0.0;
  for (auto _ : state) {
    gp.evaluate(f.mu, ws, obj, g);
    benchmark::DoNotOptimize(g.data());
  }
  state.counters["rollouts/s"] =
      benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["postures/s"] = benchmark::Counter(static_cast<double>(f.problem->steps()),
                                                    benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_IpoptGhostEvaluation)->Args({20, 0})->Args({20, 1})->Args({201, 0});

// The ghost rollout alone (no clearance source: no clearance queries), for comparison.
void BM_IpoptGhostRolloutOnly(benchmark::State& state) {
  const auto& f = fixture();
  const GhostProgramme gp(*f.free_problem);
  auto ws = gp.makeWorkspace();
  Eigen::VectorXd g(gp.constraints());
  double obj = 0.0;
  for (auto _ : state) {
    gp.evaluate(f.mu, ws, obj, g);
    benchmark::DoNotOptimize(g.data());
  }
  state.counters["rollouts/s"] =
      benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_IpoptGhostRolloutOnly);

// Ipopt runs of 500 rollouts (one thread, then two for the finite differences).
void BM_IpoptRun(benchmark::State& state) {
  const auto& f = fixture();
  IpoptOptions o;
  o.threads = static_cast<int>(state.range(0));
  const IpoptMethod m(o);
  Budget b;
  b.max_trials = 500;
  b.stop_at_success = false;
  long rollouts = 0;
  for (auto _ : state) {
    Rng rng(1);
    rollouts += m.solve(*f.problem, b, rng).rollouts;
  }
  state.counters["rollouts/s"] =
      benchmark::Counter(static_cast<double>(rollouts), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_IpoptRun)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
