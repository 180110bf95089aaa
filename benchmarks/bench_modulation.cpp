// The cost of DS modulation per control step (collision/modulation.hpp): one rollout of the
// default problem from start 20 without and with the modulation filter (the DS alone succeeds
// there, so both rollouts run all 201 steps with block contact; from a start where the plain DS
// hits the plate it stops there and costs little), the filter's own call, and the two timed in
// one run with their ratio (counter "ratio" = modulated / plain wall time per step). The Panda
// scene's start 20 likewise (argument panda:1).
#include <benchmark/benchmark.h>

#include <chrono>

#include "imitate/collision/collision_world.hpp"
#include "imitate/collision/modulation.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/collision/scene_contact.hpp"
#include "imitate/core/default_model.hpp"
#include "imitate/core/problem.hpp"

namespace {
using namespace imitate;

struct Fixture {
  Scene scene;
  std::shared_ptr<const Problem> plain, modulated;
  std::shared_ptr<const ModulationFilter> filter;
  Fixture(const Scene& s, int start_index) : scene(s) {
    const VelocityModel model = learnDefaultModel(scene.arm, scene.task);
    const Eigen::VectorXd start = scene.task.startPostures(scene.arm)[start_index - 1];
    const Eigen::VectorXd goal = scene.task.goalPosture(scene.arm);
    auto world = std::make_shared<const CollisionWorld>(scene);
    plain = std::make_shared<const Problem>(std::make_shared<const ArmModel>(scene.arm), model,
                                            ProblemOptions::paper(), start, goal,
                                            std::make_shared<const SceneContactModel>(world));
    filter = std::make_shared<const ModulationFilter>(
        scene.arm, scene.geometry, scene.allObstacles(), goal, ModulationOptions{});
    modulated = std::make_shared<const Problem>(plain->withVelocityFilter(filter));
  }
};
const Fixture& paper() {
  static const Fixture f(Scene::paperDefault(), 20);
  return f;
}
const Fixture& panda() {
  static const Fixture f(Scene::builtin("panda"), 20);
  return f;
}
const Fixture& pick(const benchmark::State& state) { return state.range(0) ? panda() : paper(); }

void perStep(benchmark::State& state, const Problem& p) {
  state.counters["us/step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * p.steps() * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_RolloutPlain(benchmark::State& state) {
  const Problem& p = *pick(state).plain;
  auto ws = p.makeWorkspace();
  for (auto _ : state)
    benchmark::DoNotOptimize(p.evaluate(p.initialParameters(), *ws).reward.total);
  perStep(state, p);
}
BENCHMARK(BM_RolloutPlain)->Arg(0)->Arg(1)->ArgName("panda");

void BM_RolloutModulated(benchmark::State& state) {
  const Problem& p = *pick(state).modulated;
  auto ws = p.makeWorkspace();
  for (auto _ : state)
    benchmark::DoNotOptimize(p.evaluate(p.initialParameters(), *ws).reward.total);
  perStep(state, p);
}
BENCHMARK(BM_RolloutModulated)->Arg(0)->Arg(1)->ArgName("panda");

// The filter alone at the start posture (in reach of the obstacles or not, as the start is).
void BM_ModulationFilterCall(benchmark::State& state) {
  const Fixture& f = pick(state);
  auto ws = f.filter->makeWorkspace();
  const Eigen::VectorXd q = f.plain->start() + 0.5 * (f.plain->goal() - f.plain->start());
  const Eigen::VectorXd v = f.plain->goal() - q;
  Eigen::VectorXd cmd(q.size());
  for (auto _ : state) {
    cmd = v;
    f.filter->filter(*ws, 0.0, q, cmd);
    benchmark::DoNotOptimize(cmd.data());
  }
  state.counters["control_points"] = static_cast<double>(f.filter->controlPoints().size());
}
BENCHMARK(BM_ModulationFilterCall)->Arg(0)->Arg(1)->ArgName("panda");

// Both rollouts in one run: the ratio of their times per step.
void BM_ModulationCostRatio(benchmark::State& state) {
  const Fixture& f = pick(state);
  auto wp = f.plain->makeWorkspace(), wm = f.modulated->makeWorkspace();
  using Clock = std::chrono::steady_clock;
  double tp = 0.0, tm = 0.0;
  for (auto _ : state) {
    const auto a = Clock::now();
    benchmark::DoNotOptimize(f.plain->evaluate(f.plain->initialParameters(), *wp).reward.total);
    const auto b = Clock::now();
    benchmark::DoNotOptimize(
        f.modulated->evaluate(f.modulated->initialParameters(), *wm).reward.total);
    const auto c = Clock::now();
    tp += std::chrono::duration<double>(b - a).count();
    tm += std::chrono::duration<double>(c - b).count();
  }
  const double steps = static_cast<double>(state.iterations()) * f.plain->steps();
  state.counters["plain_us_per_step"] = 1e6 * tp / steps;
  state.counters["modulated_us_per_step"] = 1e6 * tm / steps;
  state.counters["ratio"] = tm / tp;
}
BENCHMARK(BM_ModulationCostRatio)->Arg(0)->Arg(1)->ArgName("panda");

}  // namespace

BENCHMARK_MAIN();
