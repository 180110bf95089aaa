// Collision costs: a distance and a collide query per posture (culling on and off), the
// contact model's step on a walk of small DS-like steps, and whole 200-step rollouts of the
// paper's problem with and without the contact model; obstacle counts 1, 2, 8 and 32 (and 128 for
// the rollouts).
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "imitate/collision/collision_world.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/collision/scene_contact.hpp"
#include "imitate/core/default_model.hpp"
#include "imitate/core/problem.hpp"
#include "imitate/core/random.hpp"

namespace {
using namespace imitate;

// 0: no obstacle (the floor of the cost); 1: the plate; 2: the plate and the box (the paper scene);
// 8, 32 and 128: plus random shapes around the arm's workspace.
Scene sceneWith(int obstacles) {
  Scene s = Scene::paperDefault();
  if (obstacles == 1) s.box_is_obstacle = false;
  Rng rng(deriveSeed(99, static_cast<std::uint64_t>(obstacles)));
  // Clutter never contains a start or the goal posture, so every rollout can begin.
  std::vector<Eigen::VectorXd> keep = s.task.startPostures(s.arm);
  keep.push_back(s.task.goalPosture(s.arm));
  for (int k = 2; k < obstacles; ++k) {
    const std::string name = "o" + std::to_string(k);
    for (int attempt = 0; attempt < 1000; ++attempt) {
      const Eigen::Vector3d c(rng.uniform(-0.2, 0.3), rng.uniform(-0.35, 0.2),
                              rng.uniform(-0.3, 0.25));
      const Eigen::Vector3d rpy(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
      Obstacle o = k % 3 == 0   ? Obstacle::box(name, c, Eigen::Vector3d(0.01, 0.06, 0.04), rpy)
                   : k % 3 == 1 ? Obstacle::sphere(name, c, 0.02)
                                : Obstacle::capsule(name, c, 0.01, 0.05, rpy);
      const CollisionWorld one(s.arm, s.geometry, {o});
      CollisionWorkspace ws(one);
      bool free = true;
      for (const auto& q : keep) free = free && one.distance(q, ws).distance > 0.005;
      if (free) {
        s.obstacles.push_back(o);
        break;
      }
    }
  }
  return s;
}

std::shared_ptr<const CollisionWorld> worldWith(int obstacles) {
  const Scene s = sceneWith(std::max(obstacles, 1));
  if (obstacles == 0)
    return std::make_shared<CollisionWorld>(s.arm, s.geometry, std::vector<Obstacle>{});
  return std::make_shared<CollisionWorld>(s.arm, s.geometry, s.allObstacles());
}

std::vector<Eigen::VectorXd> randomPostures(const ArmModel& arm, int count) {
  Rng rng(5);
  std::vector<Eigen::VectorXd> qs;
  for (int i = 0; i < count; ++i) {
    Eigen::VectorXd q(arm.dof());
    for (int j = 0; j < arm.dof(); ++j)
      q[j] = rng.uniform(arm.limits().lower[j], arm.limits().upper[j]);
    qs.push_back(q);
  }
  return qs;
}

void BM_Distance(benchmark::State& state) {
  const auto world = worldWith(static_cast<int>(state.range(0)));
  const QueryOptions opt{state.range(1) != 0};
  const auto qs = randomPostures(world->arm(), 1024);
  CollisionWorkspace ws(*world);
  DistanceResult out;
  size_t i = 0;
  long narrow = 0;
  for (auto _ : state) {
    world->distance(qs[i++ & 1023], ws, out, opt);
    narrow += out.narrow_phase;
    benchmark::DoNotOptimize(out.distance);
  }
  state.counters["obstacles"] = world->obstacleCount();
  state.counters["fcl/query"] = static_cast<double>(narrow) / state.iterations();
}
BENCHMARK(BM_Distance)->ArgsProduct({{1, 2, 8, 32}, {0, 1}})->ArgNames({"obstacles", "cull"});

void BM_Collides(benchmark::State& state) {
  const auto world = worldWith(static_cast<int>(state.range(0)));
  const QueryOptions opt{state.range(1) != 0};
  const auto qs = randomPostures(world->arm(), 1024);
  CollisionWorkspace ws(*world);
  size_t i = 0;
  const long narrow0 = ws.narrowPhaseCalls();
  for (auto _ : state) benchmark::DoNotOptimize(world->collides(qs[i++ & 1023], ws, opt));
  state.counters["obstacles"] = world->obstacleCount();
  state.counters["fcl/query"] =
      static_cast<double>(ws.narrowPhaseCalls() - narrow0) / state.iterations();
}
BENCHMARK(BM_Collides)->ArgsProduct({{1, 2, 8, 32}, {0, 1}})->ArgNames({"obstacles", "cull"});

// The contact model's clearance refresh: per-link clearances exact below a 2 cm horizon.
void BM_LinkClearances(benchmark::State& state) {
  const auto world = worldWith(static_cast<int>(state.range(0)));
  const QueryOptions opt{true, state.range(1) != 0};
  const auto qs = randomPostures(world->arm(), 1024);
  CollisionWorkspace ws(*world);
  Eigen::VectorXd out(world->linkCount());
  size_t i = 0;
  const long narrow0 = ws.narrowPhaseCalls();
  for (auto _ : state) {
    world->linkClearances(qs[i++ & 1023], ws, 0.02, false, out, opt);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["obstacles"] = world->obstacleCount();
  state.counters["fcl/query"] =
      static_cast<double>(ws.narrowPhaseCalls() - narrow0) / state.iterations();
}
BENCHMARK(BM_LinkClearances)
    ->ArgsProduct({{1, 2, 8, 32}, {0, 1}})
    ->ArgNames({"obstacles", "closed_form"});

// Forward kinematics alone, the floor of every query.
void BM_ForwardKinematics(benchmark::State& state) {
  const ArmModel arm = ArmModel::hoap3();
  const auto qs = randomPostures(arm, 1024);
  ArmData data(arm);
  size_t i = 0;
  for (auto _ : state) {
    arm.forwardKinematics(qs[i++ & 1023], data);
    benchmark::DoNotOptimize(data.points.data());
  }
}
BENCHMARK(BM_ForwardKinematics);

// A DS-like walk: toward a random goal posture at 0.02 rad per step (about 3-5 mm of hand
// motion), a new goal every 100 steps; blocked steps end where the contact model says.
void BM_ContactStep(benchmark::State& state) {
  const auto world = worldWith(static_cast<int>(state.range(0)));
  ContactOptions o;
  o.mode = static_cast<ContactMode>(state.range(1));
  const SceneContactModel model(world, o);
  auto ws = model.makeWorkspace();
  const auto goals = randomPostures(world->arm(), 1024);
  const JointLimits& lim = world->arm().limits();
  Eigen::VectorXd pos = Scene::paperDefault().task.rest, next = pos;
  model.clearance(*ws, pos);
  StepContact info;
  long k = 0;
  for (auto _ : state) {
    const Eigen::VectorXd& goal = goals[(k++ / 100) & 1023];
    const double dist = (goal - pos).norm();
    next = pos + std::min(0.02, dist) / std::max(dist, 1e-12) * (goal - pos);
    next = next.cwiseMax(lim.lower).cwiseMin(lim.upper);
    const double s = model.step(*ws, pos, next, info);
    if (s < 1.0) next = pos + s * (next - pos);
    pos = next;
    benchmark::DoNotOptimize(info.clearance);
  }
  const ContactCounters& c = SceneContactModel::counters(*ws);
  state.counters["obstacles"] = world->obstacleCount();
  state.counters["certified"] = static_cast<double>(c.certified) / c.steps;
  state.counters["cuts"] = static_cast<double>(c.cuts) / c.steps;
  state.counters["fcl/step"] =
      static_cast<double>(SceneContactModel::narrowPhaseCalls(*ws)) / c.steps;
  state.SetLabel(contactModeName(o.mode));
}
BENCHMARK(BM_ContactStep)
    ->ArgsProduct({{0, 1, 2, 8, 32}, {static_cast<int>(ContactMode::kBlock)}})
    ->Args({2, static_cast<int>(ContactMode::kPenalty)})
    ->Args({2, static_cast<int>(ContactMode::kGhost)})
    ->ArgNames({"obstacles", "mode"});

// 64 exploration-noise matrices (dim x steps, std 0.05) for problem p, from `seed`.
std::vector<Eigen::MatrixXd> explorationNoise(const Problem& p, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Eigen::MatrixXd> noise;
  for (int r = 0; r < 64; ++r) {
    Eigen::MatrixXd e(p.dim(), p.steps());
    for (int i = 0; i < e.size(); ++i) e.data()[i] = 0.05 * rng.normal();
    noise.push_back(e);
  }
  return noise;
}

// The contact model's work per rollout of a benchmark's workspace: the share of certified steps,
// steps, steps only the directional certificate proved free, clearance refreshes, sweep samples
// and FCL calls.
void reportContactWork(benchmark::State& state, const ContactWorkspace& ws) {
  const ContactCounters& c = SceneContactModel::counters(ws);
  const auto per_rollout = [&](long v) { return static_cast<double>(v) / state.iterations(); };
  state.counters["certified"] = static_cast<double>(c.certified) / std::max(1L, c.steps);
  state.counters["steps/rollout"] = per_rollout(c.steps);
  state.counters["planes/rollout"] = per_rollout(c.plane_certified);
  state.counters["refresh/rollout"] = per_rollout(c.refreshes);
  state.counters["samples/rollout"] = per_rollout(c.samples);
  state.counters["ahead/rollout"] = per_rollout(c.ahead_refreshes);
  state.counters["fcl/rollout"] = per_rollout(SceneContactModel::narrowPhaseCalls(ws));
}

// Whole rollouts of the paper problem (learned default model, start `start`), the policy's
// exploration drawn afresh for each of 64 pre-drawn rollouts, with or without the contact model.
struct RolloutFixture {
  ArmModel arm = ArmModel::hoap3();
  ReachingTask task = ReachingTask::paperDefault();
  VelocityModel model = learnDefaultModel(arm, task);
};
const RolloutFixture& rolloutFixture() {
  static const RolloutFixture f;
  return f;
}

void BM_Rollout(benchmark::State& state) {
  const auto& f = rolloutFixture();
  const int start = static_cast<int>(state.range(0));
  const int obstacles = static_cast<int>(state.range(1));
  std::shared_ptr<const ContactModel> contact;
  if (obstacles > 0) contact = std::make_shared<SceneContactModel>(worldWith(obstacles));
  const Problem p(std::make_shared<const ArmModel>(f.arm), f.model, ProblemOptions::paper(),
                  f.task.startPostures(f.arm)[start], f.task.goalPosture(f.arm), contact);
  auto ws = p.makeWorkspace();
  const std::vector<Eigen::MatrixXd> noise = explorationNoise(p, 3);
  size_t r = 0;
  long contacts = 0;
  for (auto _ : state) {
    const Rollout& out = p.evaluate(p.initialParameters(), noise[r++ & 63], *ws);
    contacts += out.collided;
    benchmark::DoNotOptimize(out.reward.total);
  }
  state.counters["start"] = start + 1;
  state.counters["obstacles"] = obstacles;
  state.counters["collided"] = static_cast<double>(contacts) / state.iterations();
  state.counters["rollouts/s"] =
      benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
  if (ws->contact) {
    reportContactWork(state, *ws->contact);
  }
}
BENCHMARK(BM_Rollout)
    ->ArgsProduct({{0, 11, 22}, {0, 1, 2, 8, 32, 128}})
    ->ArgNames({"start", "obstacles"})
    ->Unit(benchmark::kMicrosecond);

// Every start of the paper scene (obstacles 2) and unchecked (0), one start per benchmark: the
// issue's "no start above 2.5x the unchecked rollout" is checked over all 23, not only 1, 12, 23.
BENCHMARK(BM_Rollout)
    ->Name("BM_RolloutEachStart")
    ->ArgsProduct({benchmark::CreateDenseRange(0, 22, 1), {0, 2}})
    ->ArgNames({"start", "obstacles"})
    ->Unit(benchmark::kMicrosecond);

// The experiment's mix: the 23 starts in turn, each with fresh exploration, in the paper scene
// (obstacles 2), with 30 random shapes added (32), or without contact (0).
void BM_RolloutAllStarts(benchmark::State& state) {
  const auto& f = rolloutFixture();
  const int obstacles = static_cast<int>(state.range(0));
  std::shared_ptr<const ContactModel> contact;
  if (obstacles > 0) contact = std::make_shared<SceneContactModel>(worldWith(obstacles));
  std::vector<std::unique_ptr<Problem>> problems;
  std::vector<std::unique_ptr<ProblemWorkspace>> workspaces;
  for (const auto& start : f.task.startPostures(f.arm)) {
    problems.push_back(std::make_unique<Problem>(std::make_shared<const ArmModel>(f.arm), f.model,
                                                 ProblemOptions::paper(), start,
                                                 f.task.goalPosture(f.arm), contact));
    workspaces.push_back(problems.back()->makeWorkspace());
  }
  const std::vector<Eigen::MatrixXd> noise = explorationNoise(*problems[0], 4);
  size_t r = 0;
  long contacts = 0;
  for (auto _ : state) {
    const size_t k = r % problems.size();
    const Problem& p = *problems[k];
    const Rollout& out = p.evaluate(p.initialParameters(), noise[r++ & 63], *workspaces[k]);
    contacts += out.collided;
    benchmark::DoNotOptimize(out.reward.total);
  }
  state.counters["obstacles"] = obstacles;
  state.counters["collided"] = static_cast<double>(contacts) / state.iterations();
  state.counters["rollouts/s"] =
      benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RolloutAllStarts)
    ->Arg(0)
    ->Arg(2)
    ->Arg(32)
    ->ArgName("obstacles")
    ->Unit(benchmark::kMicrosecond);

// Cost against the number of steps: the same movement (start 12, the paper scene or no contact)
// sampled with dt = 0.04, 0.02, 0.01, 0.005 s (about 100, 200, 400, 800 steps).
void BM_RolloutSteps(benchmark::State& state) {
  const auto& f = rolloutFixture();
  const int steps_wanted = static_cast<int>(state.range(0));
  const int obstacles = static_cast<int>(state.range(1));
  std::shared_ptr<const ContactModel> contact;
  if (obstacles > 0) contact = std::make_shared<SceneContactModel>(worldWith(obstacles));
  ProblemOptions o = ProblemOptions::paper();
  o.ds.dt = (f.model.duration + o.ds.settle_time) / steps_wanted;
  const Problem p(std::make_shared<const ArmModel>(f.arm), f.model, o,
                  f.task.startPostures(f.arm)[11], f.task.goalPosture(f.arm), contact);
  auto ws = p.makeWorkspace();
  for (auto _ : state)
    benchmark::DoNotOptimize(p.evaluate(p.initialParameters(), *ws).reward.total);
  state.counters["steps"] = p.steps();
  state.counters["obstacles"] = obstacles;
  state.counters["rollouts/s"] =
      benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RolloutSteps)
    ->ArgsProduct({{100, 200, 400, 800}, {0, 2}})
    ->ArgNames({"steps", "obstacles"})
    ->Unit(benchmark::kMicrosecond);

// The Panda (7 DOF, 13 capsules, its self-collision pairs) on the built-in `panda` scene: whole
// 200-step rollouts from start `start` with fresh exploration, with the contact model (obstacles
// and self-collision, block mode) or unchecked (no contact model). The target: >= 20,000
// checked rollouts/s on one thread, and checked/unchecked <= 3.
struct PandaFixture {
  Scene scene = Scene::builtin("panda");
  VelocityModel model = learnDefaultModel(scene.arm, scene.task);
};
const PandaFixture& pandaFixture() {
  static const PandaFixture f;
  return f;
}

void BM_PandaRollout(benchmark::State& state) {
  const auto& f = pandaFixture();
  const int start = static_cast<int>(state.range(0));
  const bool checked = state.range(1) != 0;
  std::shared_ptr<const ContactModel> contact;
  std::shared_ptr<const CollisionWorld> world;
  if (checked) {
    world = std::make_shared<const CollisionWorld>(f.scene);
    contact = std::make_shared<SceneContactModel>(world);
  }
  const Problem p(std::make_shared<const ArmModel>(f.scene.arm), f.model, ProblemOptions::paper(),
                  f.scene.task.startPostures(f.scene.arm)[start],
                  f.scene.task.goalPosture(f.scene.arm), contact);
  auto ws = p.makeWorkspace();
  const std::vector<Eigen::MatrixXd> noise = explorationNoise(p, 5);
  size_t r = 0;
  long contacts = 0;
  for (auto _ : state) {
    const Rollout& out = p.evaluate(p.initialParameters(), noise[r++ & 63], *ws);
    contacts += out.collided;
    benchmark::DoNotOptimize(out.reward.total);
  }
  state.counters["start"] = start + 1;
  state.counters["checked"] = checked;
  state.counters["steps"] = p.steps();
  state.counters["collided"] = static_cast<double>(contacts) / state.iterations();
  state.counters["rollouts/s"] =
      benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
  if (checked) {
    state.counters["self_pairs"] = world->selfPairCount();
    reportContactWork(state, *ws->contact);
  }
}
BENCHMARK(BM_PandaRollout)
    ->ArgsProduct({{0, 11, 22}, {0, 1}})
    ->ArgNames({"start", "checked"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
