// Core costs: one DS rollout (200 steps, 4 joints, K = 6), the GMR profile of a parameter
// vector, a Problem evaluation without contact, and EM on the default demonstrations.
#include <benchmark/benchmark.h>

#include "imitate/core/default_model.hpp"
#include "imitate/core/problem.hpp"

namespace {
using namespace imitate;

struct Fixture {
  ArmModel arm = ArmModel::hoap3();
  ReachingTask task = ReachingTask::paperDefault();
  VelocityModel model = learnDefaultModel(arm, task);
  Eigen::VectorXd start = task.startPostures(arm)[4];
  Eigen::VectorXd goal = task.goalPosture(arm);
};
const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_DsRollout200(benchmark::State& state) {
  const auto& f = fixture();
  const ModulatedDs ds(DsOptions::paper(), f.arm.limits(), f.model.duration);
  const Gmr gmr(f.model.gmm);
  const GmrTable tab = gmr.table(ds.controlTimes());
  Eigen::MatrixXd profile(4, ds.steps());
  tab.profile(gmr.velocityMeans(), profile);
  DsWorkspace ws(4, ds.steps());
  for (auto _ : state) {
    benchmark::DoNotOptimize(ds.run(profile, f.start, f.goal, ws));
    benchmark::ClobberMemory();
  }
  state.counters["steps"] = ds.steps();
  state.counters["K"] = f.model.gmm.size();
  state.counters["rollouts/s"] =
      benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_DsRollout200);

void BM_GmrProfile(benchmark::State& state) {
  const auto& f = fixture();
  const Problem p(std::make_shared<const ArmModel>(f.arm), f.model, ProblemOptions::paper(),
                  f.start, f.goal);
  Eigen::MatrixXd out(p.dim(), p.steps());
  for (auto _ : state) {
    p.profile(p.initialParameters(), out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_GmrProfile);

void BM_ProblemEvaluateNoContact(benchmark::State& state) {
  const auto& f = fixture();
  const Problem p(std::make_shared<const ArmModel>(f.arm), f.model, ProblemOptions::paper(),
                  f.start, f.goal);
  auto ws = p.makeWorkspace();
  for (auto _ : state)
    benchmark::DoNotOptimize(p.evaluate(p.initialParameters(), *ws).reward.total);
  state.counters["rollouts/s"] =
      benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ProblemEvaluateNoContact);

void BM_EmDefaultDemos(benchmark::State& state) {
  const auto& f = fixture();
  const DemoSet demos = synthesizeDemonstrations(f.arm, f.task, DemonstratorOptions{}, 1);
  const Eigen::MatrixXd data = velocityTrainingData(demos, AlignmentOptions{0.0, 100});
  for (auto _ : state) benchmark::DoNotOptimize(Gmm::fit(data).size());
  state.counters["samples"] = static_cast<double>(data.cols());
}
BENCHMARK(BM_EmDefaultDemos)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
