// Tests of the collision world: signed distances against closed-form cases (a sphere or capsule
// facing a box along each axis, at an edge, at a corner, in penetration; sphere and capsule
// obstacles), culling on/off giving identical answers, the lever-arm displacement bound, the
// linkClearances contract, parallel queries matching serial ones bit for bit, and the broad
// phase (per-link partitions kept across postures) against fresh and cull-off queries.
#include "imitate/collision/collision_world.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "imitate/collision/scene.hpp"
#include "imitate/core/random.hpp"
#include "support/alloc_counter.hpp"
#include "support/slider_arm.hpp"

namespace imitate {
namespace {

constexpr double kTol = 1e-6;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A one-joint "arm" whose single link is the capsule a-b of `radius` (a sphere when a == b),
// at q = 0, so a test can put a link exactly where it wants.
CollisionWorld probeWorld(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                          std::vector<Obstacle> obstacles) {
  JointSpec j;
  j.name = "spin";
  j.axis = Eigen::Vector3d::UnitZ();
  ArmGeometry g;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = a;
  double length = 0.1;
  if ((b - a).norm() > 0.0) {
    length = (b - a).norm();
    base.linear() = Eigen::Quaterniond::FromTwoVectors(-Eigen::Vector3d::UnitZ(), (b - a) / length)
                        .toRotationMatrix();
    g.links = {LinkShape::capsule("probe", 0, Eigen::Vector3d::Zero(),
                                  Eigen::Vector3d(0, 0, -length), radius)};
  } else {
    g.links = {LinkShape::sphere("probe", 0, Eigen::Vector3d::Zero(), radius)};
  }
  ArmModel arm("probe", {j}, Eigen::Vector3d(0, 0, -length), base);
  return CollisionWorld(std::move(arm), std::move(g), std::move(obstacles));
}

double probeDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                     const Obstacle& o, DistanceResult* out = nullptr) {
  const CollisionWorld w = probeWorld(a, b, radius, {o});
  CollisionWorkspace ws(w);
  const DistanceResult d = w.distance(Eigen::VectorXd::Zero(1), ws);
  // The probe's end points really are a and b.
  EXPECT_NEAR((d.links[0].a - a).norm(), 0.0, 1e-12);
  EXPECT_NEAR((d.links[0].b - b).norm(), 0.0, 1e-12);
  EXPECT_EQ(d.links[0].radius, radius);
  if (out) *out = d;
  // collides() agrees with the sign of the distance away from touching.
  if (std::abs(d.distance) > 1e-6) {
    EXPECT_EQ(w.collides(Eigen::VectorXd::Zero(1), ws), d.distance < 0);
  }
  return d.distance;
}

const Eigen::Vector3d kHalf(0.1, 0.15, 0.2);  // half extents of the test box

Obstacle testBox(const Eigen::Vector3d& rpy = Eigen::Vector3d::Zero(),
                 const Eigen::Vector3d& center = Eigen::Vector3d::Zero()) {
  return Obstacle::box("box", center, 2 * kHalf, rpy);
}

TEST(CollisionWorldTest, SphereFacingEachBoxFace) {
  const double r = 0.05, gap = 0.03;
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      Eigen::Vector3d c(0.02, -0.03, 0.01);  // somewhere over the face
      c[axis] = sign * (kHalf[axis] + r + gap);
      DistanceResult d;
      EXPECT_NEAR(probeDistance(c, c, r, testBox(), &d), gap, kTol) << axis << " " << sign;
      // Nearest points: on the face and on the sphere.
      Eigen::Vector3d on_face = c;
      on_face[axis] = sign * kHalf[axis];
      EXPECT_NEAR((d.links[0].point_on_obstacle - on_face).norm(), 0.0, 1e-5);
      EXPECT_NEAR((d.links[0].point_on_link - c).norm(), r, 1e-5);
    }
  }
}

TEST(CollisionWorldTest, CapsuleFacingEachBoxFace) {
  const double r = 0.02, gap = 0.015;
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      const int along = (axis + 1) % 3;  // the capsule lies parallel to the face
      Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
      a[axis] = b[axis] = sign * (kHalf[axis] + r + gap);
      a[along] = -0.05;
      b[along] = 0.05;
      EXPECT_NEAR(probeDistance(a, b, r, testBox()), gap, kTol) << axis << " " << sign;
      // Pointing straight at the face: the near end counts.
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      const Eigen::Vector3d near_end = (kHalf[axis] + r + gap) * n;
      EXPECT_NEAR(probeDistance(near_end, near_end + 0.1 * n, r, testBox()), gap, kTol);
    }
  }
}

TEST(CollisionWorldTest, EdgesAndCorners) {
  // Sphere off the (+x, +y) edge and off the (+x, +y, +z) corner.
  const double r = 0.05;
  Eigen::Vector3d edge(kHalf.x() + 0.06, kHalf.y() + 0.08, 0.0);
  EXPECT_NEAR(probeDistance(edge, edge, r, testBox()), 0.1 - r, kTol);
  Eigen::Vector3d corner = kHalf + Eigen::Vector3d(0.02, 0.04, 0.04);
  EXPECT_NEAR(probeDistance(corner, corner, r, testBox()), 0.06 - r, kTol);
  // Capsule parallel to the z edge at (-x, +y), and one pointing away from the (-x, -y, +z)
  // corner along its diagonal.
  const double rc = 0.02;
  const Eigen::Vector3d off(-kHalf.x() - 0.03, kHalf.y() + 0.04, 0.0);
  EXPECT_NEAR(probeDistance(off + Eigen::Vector3d(0, 0, -0.1), off + Eigen::Vector3d(0, 0, 0.1), rc,
                            testBox()),
              0.05 - rc, kTol);
  const Eigen::Vector3d c(-kHalf.x(), -kHalf.y(), kHalf.z());
  const Eigen::Vector3d diag = Eigen::Vector3d(-1, -1, 1).normalized();
  EXPECT_NEAR(probeDistance(c + 0.03 * diag, c + 0.13 * diag, rc, testBox()), 0.03 - rc, kTol);
}

TEST(CollisionWorldTest, PenetrationDepthIsNegativeDistance) {
  // Sphere into each face by 1 cm: FCL's analytic sphere-box intersection.
  const double r = 0.05, depth = 0.01;
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      Eigen::Vector3d c(0.01, 0.02, -0.01);
      c[axis] = sign * (kHalf[axis] + r - depth);
      EXPECT_NEAR(probeDistance(c, c, r, testBox()), -depth, kTol) << axis << " " << sign;
    }
  }
  // Centre inside the box, 2 cm under the +x face: depth 2 cm + r.
  const Eigen::Vector3d inside(kHalf.x() - 0.02, 0.0, 0.0);
  EXPECT_NEAR(probeDistance(inside, inside, r, testBox()), -(0.02 + r), kTol);
  // Capsule into the +y face by 5 mm: libccd's EPA.
  const double rc = 0.02;
  const double y = kHalf.y() + rc - 0.005;
  EXPECT_NEAR(
      probeDistance(Eigen::Vector3d(-0.05, y, 0.0), Eigen::Vector3d(0.05, y, 0.0), rc, testBox()),
      -0.005, kTol);
}

TEST(CollisionWorldTest, RotatedBoxGivesTheSameDistances) {
  Rng rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d rpy(rng.uniform(-3, 3), rng.uniform(-1.5, 1.5), rng.uniform(-3, 3));
    const Eigen::Vector3d center(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const Eigen::Isometry3d pose = testBox(rpy, center).pose();
    // The corner case of EdgesAndCorners, carried along with the box.
    const Eigen::Vector3d corner = pose * (kHalf + Eigen::Vector3d(0.02, 0.04, 0.04));
    EXPECT_NEAR(probeDistance(corner, corner, 0.05, testBox(rpy, center)), 0.01, kTol);
    const Eigen::Vector3d a = pose * Eigen::Vector3d(kHalf.x() + 0.035, -0.05, 0.0);
    const Eigen::Vector3d b = pose * Eigen::Vector3d(kHalf.x() + 0.035, 0.05, 0.0);
    EXPECT_NEAR(probeDistance(a, b, 0.02, testBox(rpy, center)), 0.015, kTol);
  }
}

TEST(CollisionWorldTest, SphereAndCapsuleObstacles) {
  const Obstacle ball = Obstacle::sphere("ball", Eigen::Vector3d(0.3, 0.0, 0.0), 0.05);
  // Capsule link along y passing 0.1 from the ball's centre.
  const Eigen::Vector3d a(0.3, -0.2, 0.1), b(0.3, 0.2, 0.1);
  EXPECT_NEAR(probeDistance(a, b, 0.02, ball), 0.1 - 0.05 - 0.02, kTol);
  // In penetration (exact, analytic): 0.04 from the centre.
  EXPECT_NEAR(
      probeDistance(a - Eigen::Vector3d(0, 0, 0.06), b - Eigen::Vector3d(0, 0, 0.06), 0.02, ball),
      0.04 - 0.07, kTol);
  // Capsule obstacle along z at x = 0.3; link segment along y at distance 0.12 in x.
  const Obstacle rod =
      Obstacle::capsule("rod", Eigen::Vector3d(0.3, 0.0, 0.0), 0.03, 0.2, Eigen::Vector3d::Zero());
  const Eigen::Vector3d c(0.42, -0.1, 0.05), d(0.42, 0.1, 0.05);
  EXPECT_NEAR(probeDistance(c, d, 0.02, rod), 0.12 - 0.05, kTol);
  // Beyond the rod's cap: nearest is the cap's end point (0.3, 0, 0.1).
  const Eigen::Vector3d e(0.3, -0.1, 0.2), f(0.3, 0.1, 0.2);
  EXPECT_NEAR(probeDistance(e, f, 0.02, rod), 0.1 - 0.05, kTol);
  // Capsule-capsule penetration is exact too.
  EXPECT_NEAR(
      probeDistance(Eigen::Vector3d(0.34, -0.1, 0.0), Eigen::Vector3d(0.34, 0.1, 0.0), 0.02, rod),
      0.04 - 0.05, kTol);
}

TEST(CollisionWorldTest, WithoutObstaclesEverythingIsFree) {
  const Scene s = Scene::paperDefault();
  const CollisionWorld w(s.arm, s.geometry, {});
  CollisionWorkspace ws(w);
  const Eigen::VectorXd q = s.task.rest;
  EXPECT_FALSE(w.collides(q, ws));
  const DistanceResult d = w.distance(q, ws);
  EXPECT_EQ(d.distance, std::numeric_limits<double>::infinity());
  EXPECT_EQ(d.link, -1);
  EXPECT_EQ(d.obstacle, -1);
  ASSERT_EQ(d.links.size(), 3u);
  EXPECT_EQ(d.links[1].name, "forearm");
}

// The paper scene plus a spread of shapes around the arm, for the randomised tests.
Scene clutteredScene() {
  Scene s = Scene::paperDefault();
  s.table_height = -0.3;
  Rng rng(11);
  for (int k = 0; k < 9; ++k) {
    const Eigen::Vector3d c(rng.uniform(-0.05, 0.3), rng.uniform(-0.3, 0.2),
                            rng.uniform(-0.3, 0.1));
    const Eigen::Vector3d rpy(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const std::string name = "o" + std::to_string(k);
    if (k % 3 == 0) {
      s.obstacles.push_back(Obstacle::box(
          name, c,
          Eigen::Vector3d(rng.uniform(0.01, 0.1), rng.uniform(0.01, 0.1), rng.uniform(0.01, 0.1)),
          rpy));
    } else if (k % 3 == 1) {
      s.obstacles.push_back(Obstacle::sphere(name, c, rng.uniform(0.01, 0.05)));
    } else {
      s.obstacles.push_back(
          Obstacle::capsule(name, c, rng.uniform(0.01, 0.03), rng.uniform(0.02, 0.1), rpy));
    }
  }
  return s;
}

Eigen::VectorXd randomPosture(const ArmModel& arm, Rng& rng) {
  Eigen::VectorXd q(arm.dof());
  for (int j = 0; j < arm.dof(); ++j)
    q[j] = rng.uniform(arm.limits().lower[j], arm.limits().upper[j]);
  return q;
}

TEST(CollisionWorldTest, CullingNeverChangesAnAnswer) {
  const CollisionWorld w(clutteredScene());
  ASSERT_EQ(w.obstacleCount(), 12);
  CollisionWorkspace ws_on(w), ws_off(w);
  Rng rng(3);
  DistanceResult on, off;
  int hits = 0;
  long narrow_on = 0, narrow_off = 0;
  Eigen::VectorXd c_on(w.linkCount()), c_off(w.linkCount());
  for (int t = 0; t < 3000; ++t) {
    const Eigen::VectorXd q = randomPosture(w.arm(), rng);
    w.distance(q, ws_on, on, {true});
    w.distance(q, ws_off, off, {false});
    narrow_on += on.narrow_phase;
    narrow_off += off.narrow_phase;
    ASSERT_EQ(on.distance, off.distance) << t;
    ASSERT_EQ(on.link, off.link) << t;
    ASSERT_EQ(on.obstacle, off.obstacle) << t;
    for (int i = 0; i < w.linkCount(); ++i) {
      ASSERT_EQ(on.links[i].distance, off.links[i].distance) << t << " link " << i;
      ASSERT_EQ(on.links[i].obstacle, off.links[i].obstacle) << t << " link " << i;
      ASSERT_EQ(on.links[i].point_on_link, off.links[i].point_on_link) << t;
      ASSERT_EQ(on.links[i].point_on_obstacle, off.links[i].point_on_obstacle) << t;
    }
    const bool col = w.collides(q, ws_on, {true, true});
    ASSERT_EQ(col, w.collides(q, ws_off, {false, false})) << t;
    ASSERT_EQ(col, w.collides(q, ws_on, {true, false})) << t;
    hits += col;
    const double inf = std::numeric_limits<double>::infinity();
    // Culled, FCL only: bit for bit; culled with closed forms: the same up to rounding.
    w.linkClearances(q, ws_on, inf, true, c_on, {true, false});
    w.linkClearances(q, ws_off, inf, true, c_off, {false, false});
    for (int i = 0; i < w.linkCount(); ++i) ASSERT_EQ(c_on[i], on.links[i].distance);
    ASSERT_EQ(c_on, c_off);
    w.linkClearances(q, ws_on, inf, true, c_on, {true, true});
    for (int i = 0; i < w.linkCount(); ++i) ASSERT_NEAR(c_on[i], c_off[i], 1e-9) << t;
  }
  // The sample covers both outcomes, and culling saves most narrow-phase calls.
  EXPECT_GT(hits, 100);
  EXPECT_LT(hits, 2900);
  EXPECT_LT(narrow_on * 3, narrow_off);
}

TEST(CollisionWorldTest, LinkClearancesAreExactBelowTheHorizonAndBoundsAbove) {
  const CollisionWorld w(clutteredScene());
  CollisionWorkspace ws(w);
  Rng rng(5);
  Eigen::VectorXd c(w.linkCount()), fast(w.linkCount());
  for (int t = 0; t < 1000; ++t) {
    const Eigen::VectorXd q = randomPosture(w.arm(), rng);
    const DistanceResult d = w.distance(q, ws);
    for (double horizon : {0.0, 0.01, 0.05}) {
      w.linkClearances(q, ws, horizon, true, c);
      w.linkClearances(q, ws, horizon, false, fast);
      for (int i = 0; i < w.linkCount(); ++i) {
        const double exact = d.links[i].distance;
        if (c[i] < horizon) {
          ASSERT_NEAR(c[i], exact, 1e-9) << t;  // closed form or FCL
        } else {
          ASSERT_LE(c[i], exact + 1e-5) << t;  // FCL's distance error
        }
        if (exact >= 0.0) {
          ASSERT_EQ(fast[i], c[i]) << t;
        } else {  // -inf, or the exact value where it costs nothing (closed forms)
          ASSERT_LE(fast[i], exact + 1e-9) << t;
        }
      }
    }
  }
}

TEST(CollisionWorldTest, LeverArmsBoundEveryPointDisplacement) {
  const Scene s = Scene::paperDefault();
  const CollisionWorld w(s);
  const Eigen::MatrixXd& lever = w.leverArms();
  ASSERT_EQ(lever.rows(), 3);
  ASSERT_EQ(lever.cols(), 4);
  // Upper arm: 0.111 for the shoulder joints, 0 for the elbow; forearm and hand: 0.282, 0.171.
  EXPECT_NEAR(lever(0, 0), 0.111, 1e-12);
  EXPECT_EQ(lever(0, 3), 0.0);
  EXPECT_NEAR(lever(1, 0), 0.282, 1e-12);
  EXPECT_NEAR(lever(2, 3), 0.171, 1e-12);
  ArmData d0(s.arm), d1(s.arm);
  Rng rng(9);
  for (int t = 0; t < 2000; ++t) {
    const Eigen::VectorXd q0 = randomPosture(s.arm, rng);
    const Eigen::VectorXd q1 = randomPosture(s.arm, rng);
    const Eigen::VectorXd dq = (q1 - q0).cwiseAbs();
    for (double u : {0.1, 0.5, 1.0}) {
      const Eigen::VectorXd qu = q0 + u * (q1 - q0);
      s.arm.forwardKinematics(q0, d0);
      s.arm.forwardKinematics(qu, d1);
      for (int i = 0; i < 3; ++i) {
        const LinkShape& l = s.geometry.links[i];
        const double bound = u * lever.row(i).dot(dq);
        for (double f : {0.0, 0.3, 1.0}) {
          const Eigen::Vector3d p0 = d0.frames[l.body] * ((1 - f) * l.a + f * l.b);
          const Eigen::Vector3d p1 = d1.frames[l.body] * ((1 - f) * l.a + f * l.b);
          ASSERT_LE((p1 - p0).norm(), bound + 1e-12) << t;
        }
      }
    }
  }
}

TEST(CollisionWorldTest, ParallelQueriesMatchSerialBitForBit) {
  const CollisionWorld w(clutteredScene());
  Rng rng(13);
  std::vector<Eigen::VectorXd> qs;
  for (int t = 0; t < 400; ++t) qs.push_back(randomPosture(w.arm(), rng));
  auto run = [&](CollisionWorkspace& ws, std::vector<double>& dist, std::vector<int>& col) {
    DistanceResult d;
    for (const auto& q : qs) {
      w.distance(q, ws, d);
      dist.push_back(d.distance);
      for (const auto& l : d.links) dist.push_back(l.distance);
      col.push_back(w.collides(q, ws));
    }
  };
  CollisionWorkspace serial_ws(w);
  std::vector<double> serial;
  std::vector<int> serial_col;
  run(serial_ws, serial, serial_col);
  constexpr int kThreads = 4;
  std::vector<std::vector<double>> dist(kThreads);
  std::vector<std::vector<int>> col(kThreads);
  std::vector<std::thread> threads;
  for (int k = 0; k < kThreads; ++k) {
    threads.emplace_back([&, k] {
      CollisionWorkspace ws(w);
      run(ws, dist[k], col[k]);
    });
  }
  for (auto& t : threads) t.join();
  for (int k = 0; k < kThreads; ++k) {
    ASSERT_EQ(dist[k].size(), serial.size());
    for (size_t i = 0; i < serial.size(); ++i) ASSERT_EQ(dist[k][i], serial[i]) << k << " " << i;
    EXPECT_EQ(col[k], serial_col);
  }
}

TEST(CollisionWorldTest, QueriesSettledInClosedFormAllocateNothing) {
  const CollisionWorld w(clutteredScene());
  CollisionWorkspace ws(w);
  Rng rng(19);
  std::vector<Eigen::VectorXd> qs;
  for (int t = 0; t < 500; ++t) qs.push_back(randomPosture(w.arm(), rng));
  Eigen::VectorXd c(w.linkCount());
  const long narrow0 = ws.narrowPhaseCalls();
  const long before = test::allocationCount();
  int hits = 0;
  for (const auto& q : qs) {
    hits += w.collides(q, ws);
    w.linkClearances(q, ws, 0.05, false, c);
  }
  EXPECT_EQ(test::allocationCount() - before, 0);
  EXPECT_EQ(ws.narrowPhaseCalls(), narrow0);  // nothing needed FCL
  EXPECT_GT(hits, 10);
}

// The cluttered scene and 60 more small shapes around the arm, so that every link has far
// obstacles for the broad phase to skip.
Scene crowdedScene() {
  Scene s = clutteredScene();
  Rng rng(23);
  for (int k = 0; k < 60; ++k) {
    const Eigen::Vector3d c(rng.uniform(-0.25, 0.35), rng.uniform(-0.4, 0.25),
                            rng.uniform(-0.35, 0.25));
    const Eigen::Vector3d rpy(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const std::string name = "c" + std::to_string(k);
    if (k % 3 == 0) {
      s.obstacles.push_back(Obstacle::box(name, c, Eigen::Vector3d(0.01, 0.05, 0.03), rpy));
    } else if (k % 3 == 1) {
      s.obstacles.push_back(Obstacle::sphere(name, c, 0.015));
    } else {
      s.obstacles.push_back(Obstacle::capsule(name, c, 0.01, 0.04, rpy));
    }
  }
  return s;
}

// Postures for the broad-phase tests: random ones in random order, then a walk of small steps
// (0.01 rad toward a new random goal every 50 steps) that now and then jumps back to an earlier
// posture of the walk.
std::vector<Eigen::VectorXd> broadPhasePostures(const ArmModel& arm, int random, int walk) {
  Rng rng(29);
  std::vector<Eigen::VectorXd> qs;
  for (int t = 0; t < random; ++t) qs.push_back(randomPosture(arm, rng));
  Eigen::VectorXd q = randomPosture(arm, rng), goal = q;
  const size_t walk0 = qs.size();
  for (int t = 0; t < walk; ++t) {
    if (t % 50 == 0) goal = randomPosture(arm, rng);
    if (t % 37 == 36) {
      q = qs[walk0 + static_cast<size_t>(rng.uniform(0.0, 1.0) * (qs.size() - walk0 - 1))];
    } else {
      const double dist = (goal - q).norm();
      if (dist > 0.0) q += std::min(0.01, dist) / dist * (goal - q);
    }
    qs.push_back(q);
  }
  return qs;
}

// The broad phase (cull on: a workspace that keeps its partitions across postures) against
// independent truth, for radii that make every obstacle far, the default, and every obstacle
// near: the values of a fresh workspace bit for bit (above the horizon too), below the horizon
// those of cull-off FCL queries (bit for bit without closed forms), above it valid lower bounds
// that are >= the horizon; collides() as with culling off.
TEST(CollisionWorldTest, BroadPhaseKeepsEveryAnswer) {
  const Scene scene = crowdedScene();
  const auto qs = broadPhasePostures(scene.arm, 60, 200);
  for (double radius : {0.0, CollisionWorldOptions{}.broad_phase_radius, 1.0}) {
    CollisionWorldOptions options;
    options.broad_phase_radius = radius;
    const CollisionWorld w(scene, options);
    ASSERT_EQ(w.obstacleCount(), 72);
    CollisionWorkspace ws(w), ws_off(w);
    const int nc = w.clearanceCount();
    Eigen::VectorXd c(nc), f(nc), off(nc), off_fast(nc);
    int hits = 0, exact = 0, bounded = 0;
    for (size_t t = 0; t < qs.size(); ++t) {
      const Eigen::VectorXd& q = qs[t];
      const bool col = w.collides(q, ws_off, {false, false});
      ASSERT_EQ(w.collides(q, ws, {true, true}), col) << radius << " " << t;
      ASSERT_EQ(w.collides(q, ws, {true, false}), col) << radius << " " << t;
      hits += col;
      // Cull off: every entry exact (FCL), whatever the horizon.
      w.linkClearances(q, ws_off, 0.0, true, off, {false, false});
      w.linkClearances(q, ws_off, 0.0, false, off_fast, {false, false});
      for (double horizon : {0.0, 0.01, 0.05}) {
        for (bool depth : {true, false}) {
          for (bool closed_form : {true, false}) {
            w.linkClearances(q, ws, horizon, depth, c, {true, closed_form});
            CollisionWorkspace fresh(w);
            w.linkClearances(q, fresh, horizon, depth, f, {true, closed_form});
            const Eigen::VectorXd& truth = depth ? off : off_fast;
            for (int i = 0; i < nc; ++i) {
              // Bit for bit, above the horizon too: the values depend on q alone.
              ASSERT_EQ(c[i], f[i]) << radius << " " << t << " " << horizon << " " << i;
              if (c[i] < horizon) {
                if (!closed_form) {
                  ASSERT_EQ(c[i], truth[i]) << radius << " " << t << " " << i;
                }
                ++exact;
              } else {
                ASSERT_GE(c[i], horizon) << radius << " " << t << " " << i;
                ASSERT_LE(c[i], truth[i] + 1e-5) << radius << " " << t << " " << i;  // FCL error
                ++bounded;
              }
            }
          }
        }
      }
    }
    EXPECT_GT(hits, 20) << radius;
    EXPECT_GT(exact, 1000) << radius;
    EXPECT_GT(bounded, 1000) << radius;
    EXPECT_EQ(ws_off.broadPhaseSkips(), 0);  // cull off looks at every pair
    EXPECT_EQ(ws_off.broadPhaseRebuilds(), 0);
  }
}

// On the walk, the broad phase skips most far pairs and remakes few partitions; each skipped
// pair is one the query did not look at.
TEST(CollisionWorldTest, BroadPhaseSkipsFarObstacles) {
  const CollisionWorld w(crowdedScene());
  const auto qs = broadPhasePostures(w.arm(), 0, 2000);
  CollisionWorkspace ws(w);
  Eigen::VectorXd c(w.clearanceCount());
  // Every query looks at every link (and self pair) afresh.
  const long link_pairs = static_cast<long>(qs.size()) * w.linkCount() * w.obstacleCount();
  const long self_pairs = static_cast<long>(qs.size()) * w.selfPairCount();
  for (const auto& q : qs) w.linkClearances(q, ws, 0.01, true, c);
  EXPECT_EQ(ws.pairTests() + ws.broadPhaseSkips(), link_pairs + self_pairs);
  EXPECT_GT(ws.broadPhaseSkips(), link_pairs / 2);
  EXPECT_LT(ws.broadPhaseRebuilds() * 10, static_cast<long>(qs.size()) * w.linkCount());
  // collides() alone, on a fresh workspace: the same accounting.
  CollisionWorkspace ws2(w);
  int hits = 0;
  for (const auto& q : qs) hits += w.collides(q, ws2);
  EXPECT_GT(ws2.broadPhaseSkips(), 0);
  EXPECT_GT(hits, 0);
  // A fresh workspace skips nothing on its first query (it makes its partitions).
  CollisionWorkspace ws3(w);
  w.linkClearances(qs[0], ws3, 0.01, true, c);
  EXPECT_EQ(ws3.broadPhaseSkips(), 0);
  EXPECT_EQ(ws3.broadPhaseRebuilds(), w.linkCount());
  EXPECT_EQ(ws3.pairTests(),
            static_cast<long>(w.linkCount()) * w.obstacleCount() + w.selfPairCount());
}

// linkPlanes reuses, at the posture it is asked for, the cheap bounds a clearance query
// (refineClearances) found there and the joint axes postureLevers found there: its planes must
// be the same, bit for bit, whatever the workspace was asked before (here: a refresh-like
// sequence at the same posture, queries at another posture first, and no query at all).
TEST(CollisionWorldTest, LinkPlanesDoNotDependOnTheWorkspacesPastQueries) {
  Scene scene = Scene::paperDefault();
  scene.obstacles.push_back(Obstacle::sphere("ball", Eigen::Vector3d(0.15, -0.2, -0.05), 0.03));
  scene.obstacles.push_back(Obstacle::capsule("rod", Eigen::Vector3d(0.1, -0.1, 0.05), 0.015, 0.2,
                                              Eigen::Vector3d(0.3, 1.2, 0.0)));
  const CollisionWorld w(scene);
  const int n = w.arm().dof(), nl = w.linkCount();
  ASSERT_GT(w.obstacleCount(), 2);
  const int max_planes = 2;  // (fewer than the obstacles: which ones depends on the bounds)
  struct Planes {
    std::vector<int> count;
    std::vector<double> off, slope, far;
    bool operator==(const Planes& o) const {
      return count == o.count && off == o.off && slope == o.slope && far == o.far;
    }
  };
  auto planesAt = [&](const Eigen::VectorXd& q, CollisionWorkspace& ws, double horizon) {
    Planes p{std::vector<int>(nl), std::vector<double>(2 * max_planes * nl, 0.0),
             std::vector<double>(2 * max_planes * n * nl, 0.0), std::vector<double>(nl)};
    for (int i = 0; i < nl; ++i)
      p.count[i] = w.linkPlanes(q, ws, i, horizon, max_planes, p.off.data() + 2 * max_planes * i,
                                p.slope.data() + 2 * max_planes * n * i, p.far[i]);
    return p;
  };
  CollisionWorkspace used(w), probe(w);
  Eigen::VectorXd bounds(w.clearanceCount());
  Eigen::MatrixXd levers(w.clearanceCount(), n);
  Rng rng(12);
  long compared = 0, with_planes = 0;
  Eigen::VectorXd before = randomPosture(w.arm(), rng);
  for (int k = 0; k < 200; ++k) {
    const Eigen::VectorXd q = randomPosture(w.arm(), rng);
    if (w.collides(q, probe, {false, false})) continue;
    for (const double horizon : {0.05, 0.2, kInf}) {
      CollisionWorkspace fresh(w);
      const Planes truth = planesAt(q, fresh, horizon);
      // As a refresh does it: clearances, then lever arms, then planes, all at q.
      bounds.setConstant(-kInf);
      w.refineClearances(q, used, horizon, false, bounds);
      w.postureLevers(q, used, levers);
      ASSERT_TRUE(planesAt(q, used, horizon) == truth) << k << " " << horizon;
      // Clearances and lever arms at another posture, then planes at q.
      bounds.setConstant(-kInf);
      w.refineClearances(before, used, horizon, false, bounds);
      w.postureLevers(before, used, levers);
      ASSERT_TRUE(planesAt(q, used, horizon) == truth) << k << " " << horizon;
      ++compared;
      for (int c : truth.count) with_planes += c > 0;
    }
    before = q;
  }
  EXPECT_GT(compared, 300);
  EXPECT_GT(with_planes, 300);
}

// CollisionWorld::linkPlanes: every plane bounds its link's signed distance to its obstacle
// from below, at the posture and, less the contact model's remainder
//   R = sum_j a_j sum_{k > j} L(i, k) a_k + sum_j L(i, j) a_j^2 / 2 + sum_j P(i, j) a_j^3 / 6
// (a = |dq|, L = leverArms(), P = postureLevers at the posture), after any joint move dq: checked
// against the exact (cull off, FCL) clearances of the moved arm, for the HOAP-3 among a box, a
// plate, a sphere and a capsule, for the Panda in its scene, and for the test arm with a
// prismatic slide and rotated joint origins (test::sliderArmWorld). For small moves the bound is
// also close to the truth (first order: the slopes are the derivatives).
TEST(CollisionWorldTest, LinkPlanesBoundTheMovedLinks) {
  Scene hoap = Scene::paperDefault();
  hoap.obstacles.push_back(Obstacle::sphere("ball", Eigen::Vector3d(0.15, -0.2, -0.05), 0.03));
  hoap.obstacles.push_back(Obstacle::capsule("rod", Eigen::Vector3d(0.1, -0.1, 0.05), 0.015, 0.2,
                                             Eigen::Vector3d(0.3, 1.2, 0.0)));
  const std::vector<std::pair<std::string, std::shared_ptr<const CollisionWorld>>> worlds{
      {"hoap3", std::make_shared<const CollisionWorld>(hoap)},
      {"panda", std::make_shared<const CollisionWorld>(Scene::builtin("panda"))},
      {"slider", test::sliderArmWorld()}};
  for (const auto& named : worlds) {
    const std::string& name = named.first;
    const CollisionWorld& w = *named.second;
    const int n = w.arm().dof(), nl = w.linkCount(), m = w.obstacleCount();
    ASSERT_LT(m, CollisionWorldOptions{}.broad_phase_min_obstacles);
    CollisionWorkspace ws(w), exact(w);
    const Eigen::MatrixXd& L = w.leverArms();
    Eigen::MatrixXd P(w.clearanceCount(), n);
    Eigen::VectorXd d(w.clearanceCount());
    std::vector<double> off(2 * m * nl), slope(2 * m * n * nl);
    Rng rng(7);
    long checked = 0, close = 0, small = 0;
    for (int postures = 0; postures < 40;) {
      const Eigen::VectorXd q0 = randomPosture(w.arm(), rng);
      if (w.collides(q0, exact, {false, false})) continue;
      ++postures;
      w.postureLevers(q0, ws, P);
      std::vector<int> planes(nl);
      for (int i = 0; i < nl; ++i) {
        double far = 0.0;
        planes[i] = w.linkPlanes(q0, ws, i, kInf, m, off.data() + 2 * m * i,
                                 slope.data() + 2 * m * n * i, far);
        ASSERT_EQ(planes[i], m) << name << " link " << i;  // all, as every one is free
        EXPECT_EQ(far, kInf);
      }
      for (int trial = 0; trial < 20; ++trial) {
        const double scale = trial < 10 ? 0.005 : 0.2;
        Eigen::VectorXd dq(n);
        for (int j = 0; j < n; ++j) dq[j] = rng.uniform(-scale, scale);
        w.linkClearances(q0 + dq, exact, kInf, true, d, {false, false});
        for (int i = 0; i < nl; ++i) {
          double rem = 0.0;
          for (int j = 0; j < n; ++j) {
            const double a = std::abs(dq[j]);
            for (int k = j + 1; k < n; ++k) rem += a * L(i, k) * std::abs(dq[k]);
            rem += L(i, j) * a * a / 2.0 + P(i, j) * a * a * a / 6.0;
          }
          double bound = kInf;
          for (int r = 0; r < 2 * planes[i]; ++r) {
            const double* g = slope.data() + static_cast<long>(2 * m * i + r) * n;
            bound = std::min(bound,
                             off[2 * m * i + r] + Eigen::Map<const Eigen::VectorXd>(g, n).dot(dq));
          }
          bound -= rem;
          ASSERT_LE(bound, d[i] + 1e-6) << name << " link " << i << " scale " << scale;
          ++checked;
          if (scale < 0.01) {
            ++small;
            close += d[i] - bound < 1e-3;
          }
        }
      }
    }
    EXPECT_GT(checked, 1000) << name;
    EXPECT_GT(close, small * 9 / 10) << name;
  }
}

TEST(CollisionWorldTest, MisuseThrows) {
  const Scene s = Scene::paperDefault();
  const CollisionWorld w(s), other(s);
  CollisionWorkspace ws(other);
  EXPECT_THROW(w.collides(s.task.rest, ws), std::invalid_argument);
  CollisionWorkspace mine(w);
  EXPECT_THROW(w.collides(Eigen::VectorXd::Zero(3), mine), std::invalid_argument);
  std::vector<Obstacle> dup = {Obstacle::sphere("a", Eigen::Vector3d::Zero(), 0.1),
                               Obstacle::sphere("a", Eigen::Vector3d::Ones(), 0.1)};
  EXPECT_THROW(CollisionWorld(s.arm, s.geometry, dup), std::invalid_argument);
  CollisionWorldOptions bad;
  bad.distance_tolerance = 0.0;
  std::string why;
  EXPECT_FALSE(bad.isValid(&why));
  EXPECT_TRUE(CollisionWorldOptions{}.isValid(&why));
}

}  // namespace
}  // namespace imitate
