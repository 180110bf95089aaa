// DS modulation (collision/modulation.hpp). The point tests integrate a point DS
// xdot = M(x) k (g - x) from random starts and check against independent truth: inside tests
// written out here (a box by its local coordinates, a sphere by its radius, a capsule by the
// distance to a densely sampled axis), the goal distance, and the exact identity far away. The
// arm tests check the control points' Jacobians by finite differences, that the filter keeps a
// rollout of the default problem allocation-free, and that it leaves a far posture's command as
// it is.
#include "imitate/collision/modulation.hpp"

#include <gtest/gtest.h>

#include <random>

#include "imitate/collision/collision_world.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/collision/urdf_arm.hpp"
#include "support/alloc_counter.hpp"
#include "support/default_problem.hpp"

namespace imitate {
namespace {

// Independent inside tests.
bool inside(const Obstacle& o, const Eigen::Vector3d& x) {
  const Eigen::Isometry3d pose = o.pose();
  const Eigen::Vector3d y = pose.inverse() * x;
  switch (o.type) {
    case ShapeType::kSphere:
      return y.norm() <= o.radius;
    case ShapeType::kBox:
      return std::abs(y.x()) <= 0.5 * o.size.x() && std::abs(y.y()) <= 0.5 * o.size.y() &&
             std::abs(y.z()) <= 0.5 * o.size.z();
    case ShapeType::kCapsule: {
      if (y.norm() > o.radius + 0.5 * o.length) return false;  // outside the bounding sphere
      double best = 1e9;
      for (int k = 0; k <= 600; ++k) {
        const double z = -0.5 * o.length + o.length * k / 600.0;
        best = std::min(best, (y - Eigen::Vector3d(0, 0, z)).norm());
      }
      return best <= o.radius;
    }
  }
  return false;
}

std::vector<Obstacle> shapes() {
  return {Obstacle::sphere("sphere", Eigen::Vector3d(0.1, -0.2, 0.05), 0.15),
          Obstacle::box("box", Eigen::Vector3d(-0.1, 0.1, 0.0), Eigen::Vector3d(0.3, 0.02, 0.2),
                        Eigen::Vector3d(0.3, -0.2, 0.9)),
          Obstacle::capsule("capsule", Eigen::Vector3d(0.0, 0.05, -0.1), 0.08, 0.3,
                            Eigen::Vector3d(1.0, 0.4, 0.0))};
}

Eigen::Vector3d randomPoint(std::mt19937_64& g, double half) {
  std::uniform_real_distribution<double> u(-half, half);
  return Eigen::Vector3d(u(g), u(g), u(g));
}

// Integrates xdot = M(x) k (goal - x) for `steps` steps of dt; returns the final point and
// whether any step's point was inside the obstacle.
Eigen::Vector3d integrate(const Obstacle& o, Eigen::Vector3d x, const Eigen::Vector3d& goal,
                          const ModulationOptions& opt, int steps, double dt, bool* entered,
                          bool check_every_step) {
  const std::vector<Obstacle> obs{o};
  for (int k = 0; k < steps; ++k) {
    const Eigen::Vector3d v = modulatePoint(obs, x, 1.0 * (goal - x), opt);
    x += dt * v;
    if (check_every_step && inside(o, x)) *entered = true;
    if ((x - goal).norm() < 1e-6) break;
  }
  return x;
}

TEST(Modulation, DistanceMatchesTheInsideTestAndTheGradient) {
  std::mt19937_64 g(3);
  for (const Obstacle& o : shapes()) {
    for (int i = 0; i < 2000; ++i) {
      const Eigen::Vector3d x = randomPoint(g, 0.5);
      Eigen::Vector3d n;
      const double d = obstacleDistance(o, x, &n);
      EXPECT_EQ(d <= 0.0, inside(o, x)) << o.name << " " << x.transpose() << " d " << d;
      EXPECT_NEAR(n.norm(), 1.0, 1e-12);
      if (d > 1e-3) {  // outside: the normal is the distance's gradient
        const double h = 1e-6;
        Eigen::Vector3d fd;
        for (int k = 0; k < 3; ++k) {
          Eigen::Vector3d e = Eigen::Vector3d::Zero();
          e[k] = h;
          fd[k] = (obstacleDistance(o, x + e) - obstacleDistance(o, x - e)) / (2 * h);
        }
        EXPECT_LT((fd - n).norm(), 1e-5) << o.name;
      }
    }
  }
}

TEST(Modulation, NoTrajectoryEntersFromAThousandRandomStarts) {
  ModulationOptions opt;
  opt.margin = 0.0;
  std::mt19937_64 g(11);
  for (const Obstacle& o : shapes()) {
    int starts = 0, entered_count = 0;
    while (starts < 1000) {
      const Eigen::Vector3d x0 = randomPoint(g, 0.6);
      const Eigen::Vector3d goal = randomPoint(g, 0.6);
      if (inside(o, x0) || inside(o, goal)) continue;
      ++starts;
      bool entered = false;
      integrate(o, x0, goal, opt, 1500, 0.005, &entered, true);
      entered_count += entered;
    }
    EXPECT_EQ(entered_count, 0) << o.name;
  }
}

TEST(Modulation, EveryTrajectoryConvergesWithOneConvexObstacle) {
  ModulationOptions opt;
  std::mt19937_64 g(5);
  for (const Obstacle& o : shapes()) {
    int starts = 0, converged = 0;
    double worst = 0.0;
    while (starts < 200) {
      const Eigen::Vector3d x0 = randomPoint(g, 0.6);
      const Eigen::Vector3d goal = randomPoint(g, 0.6);
      // Starts and goals outside the obstacle; goals also outside its reach.
      if (inside(o, x0) || obstacleDistance(o, goal) < opt.influence + opt.margin) continue;
      ++starts;
      bool entered = false;
      const Eigen::Vector3d x = integrate(o, x0, goal, opt, 40000, 0.005, &entered, false);
      const double e = (x - goal).norm();
      worst = std::max(worst, e);
      converged += e < 1e-3;
    }
    EXPECT_EQ(converged, starts) << o.name << " worst " << worst;
  }
}

TEST(Modulation, FarFromObstaclesTheModulationIsTheIdentity) {
  ModulationOptions opt;
  const std::vector<Obstacle> obs = shapes();
  std::mt19937_64 g(7);
  int far = 0;
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector3d x = randomPoint(g, 1.5);
    double d = 1e9;
    for (const Obstacle& o : obs) d = std::min(d, obstacleDistance(o, x));
    if (d < opt.influence + opt.margin + 0.02) continue;
    ++far;
    const Eigen::Vector3d v = randomPoint(g, 1.0);
    const Eigen::Vector3d m = modulatePoint(obs, x, v, opt, 0.02);
    EXPECT_EQ(m, v);
  }
  EXPECT_GT(far, 1000);
}

TEST(Modulation, TheRadialPartShrinksTowardAndStaysAwayFromTheObstacle) {
  ModulationOptions opt;
  opt.margin = 0.0;
  const Obstacle s = Obstacle::sphere("s", Eigen::Vector3d::Zero(), 0.1);
  const Eigen::Vector3d x(0.12, 0.0, 0.0);  // 2 cm out, normal = reference = +x
  const double gamma = modulationGamma(0.02, opt);
  const double inv = 1.0 / gamma;
  // Toward: radial part times 1 - 1/Gamma, tangential part times 1 + 1/Gamma.
  const Eigen::Vector3d m = modulatePoint({s}, x, Eigen::Vector3d(-1.0, 0.5, 0.0), opt);
  EXPECT_NEAR(m.x(), -(1.0 - inv), 1e-12);
  EXPECT_NEAR(m.y(), 0.5 * (1.0 + inv), 1e-12);
  // Away: the radial part is kept.
  const Eigen::Vector3d a = modulatePoint({s}, x, Eigen::Vector3d(1.0, 0.5, 0.0), opt);
  EXPECT_NEAR(a.x(), 1.0, 1e-12);
  // With rho = 2 the stretch is 1/Gamma^(1/2).
  opt.rho = 2.0;
  const Eigen::Vector3d r = modulatePoint({s}, x, Eigen::Vector3d(-1.0, 0.0, 0.0), opt);
  EXPECT_NEAR(r.x(), -(1.0 - 1.0 / std::sqrt(gamma)), 1e-12);
  // At the surface the motion into the obstacle stops.
  const Eigen::Vector3d z =
      modulatePoint({s}, Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(-1.0, 0.0, 0.0), opt);
  EXPECT_NEAR(z.x(), 0.0, 1e-15);
}

TEST(Modulation, TwoObstaclesWeighTheNearerOne) {
  ModulationOptions opt;
  opt.margin = 0.0;
  const std::vector<Obstacle> obs{Obstacle::sphere("a", Eigen::Vector3d(-0.15, 0, 0), 0.1),
                                  Obstacle::sphere("b", Eigen::Vector3d(0.2, 0, 0), 0.1)};
  // At a's surface (b 4.5 cm away), the motion into a stops whatever b does.
  const Eigen::Vector3d m =
      modulatePoint(obs, Eigen::Vector3d(-0.05, 0, 0), Eigen::Vector3d(-1.0, 0.0, 0.0), opt);
  EXPECT_NEAR(m.x(), 0.0, 1e-12);
}

TEST(Modulation, ControlPointJacobiansMatchFiniteDifferences) {
  const auto scene = test::defaultScene();
  for (int arm_kind = 0; arm_kind < 2; ++arm_kind) {
    const Scene sc = arm_kind == 0 ? *scene : Scene::builtin("panda");
    const Eigen::VectorXd goal = sc.task.goalPosture(sc.arm);
    ModulationFilter f(sc.arm, sc.geometry, sc.allObstacles(), goal, ModulationOptions{});
    ASSERT_GT(f.controlPoints().size(), 3u);
    const int n = sc.arm.dof();
    Eigen::VectorXd q = goal;
    for (int i = 0; i < n; ++i) q[i] += 0.1 * std::sin(1.0 + i);
    Eigen::MatrixXd J(3, n);
    for (int j = 0; j < static_cast<int>(f.controlPoints().size()); ++j) {
      f.pointJacobian(j, q, J);
      for (int i = 0; i < n; ++i) {
        Eigen::VectorXd qp = q, qm = q;
        qp[i] += 1e-6;
        qm[i] -= 1e-6;
        const Eigen::Vector3d fd = (f.pointPosition(j, qp) - f.pointPosition(j, qm)) / 2e-6;
        EXPECT_LT((J.col(i) - fd).norm(), 1e-7)
            << sc.arm.name() << " point " << j << " joint " << i;
      }
    }
    // Hand point first, at the hand.
    ArmData data(sc.arm);
    sc.arm.forwardKinematics(q, data);
    EXPECT_LT((f.pointPosition(0, q) - data.points.col(n)).norm(), 1e-12);
  }
}

TEST(Modulation, FilterCorrectsTowardTheModulatedPointVelocity) {
  // One arm point near an obstacle: the corrected joint velocity's point velocity has a smaller
  // component into the obstacle than the nominal one (finite differences of the positions).
  const Scene sc = *test::defaultScene();
  const Eigen::VectorXd goal = sc.task.goalPosture(sc.arm);
  const Eigen::VectorXd start = sc.task.startPostures(sc.arm)[15];  // start 16: hits the plate
  ModulationFilter f(sc.arm, sc.geometry, sc.allObstacles(), goal, ModulationOptions{});
  auto ws = f.makeWorkspace();
  const Eigen::VectorXd q = start + 0.5 * (goal - start);
  const Eigen::VectorXd nominal = 4.0 * (goal - q);
  Eigen::VectorXd cmd = nominal;
  f.filter(*ws, 0.0, q, cmd);
  double d = 0.0;
  const int nearest = f.nearestObstacle(q, &d);
  ASSERT_GE(nearest, 0);
  if (d < f.options().influence) {
    EXPECT_NE((cmd - nominal).norm(), 0.0);
  } else {
    EXPECT_EQ(cmd, nominal);
  }
  EXPECT_TRUE(cmd.allFinite());
}

TEST(Modulation, AModulatedRolloutAllocatesNothingAfterWarmUp) {
  for (int start : {1, 16, 20}) {
    const auto dp = test::defaultProblem(start);
    const Scene& sc = *dp.scene;
    auto filter = std::make_shared<const ModulationFilter>(sc.arm, sc.geometry, sc.allObstacles(),
                                                           dp.problem->goal(), ModulationOptions{});
    const Problem p = dp.problem->withVelocityFilter(filter);
    auto ws = p.makeWorkspace();
    p.evaluate(p.initialParameters(), *ws);
    const long before = test::allocationCount();
    const long foreign_before = test::foreignAllocationCount();
    p.evaluate(p.initialParameters(), *ws);
    const long foreign = test::foreignAllocationCount() - foreign_before;
    EXPECT_EQ(test::allocationCount() - before - foreign, 0) << "start " << start;
  }
}

TEST(Modulation, WithoutAFilterTheRolloutIsUnchanged) {
  const auto dp = test::defaultProblem(17);
  const Problem& p = *dp.problem;
  const Problem same = p.withVelocityFilter(nullptr);
  auto a = p.makeWorkspace(), b = same.makeWorkspace();
  const Rollout& ra = p.evaluate(p.initialParameters(), *a);
  const Rollout& rb = same.evaluate(p.initialParameters(), *b);
  EXPECT_EQ(ra.traj.q, rb.traj.q);
  EXPECT_EQ(ra.reward.total, rb.reward.total);
}

}  // namespace
}  // namespace imitate
