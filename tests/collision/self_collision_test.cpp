// Tests of self-collision and of the general link shapes against independent truth: self-pair
// distances of round links against a brute-force segment-segment search, the self_pairs filter,
// boxes and cylinders on bodies against FCL with culling off and against analytic point-box and
// point-cylinder distances, the lever-arm bound with a prismatic joint and rotated joint origins,
// the clearance vector's self-pair entries, and a blocking contact model that stops an arm
// folding into itself. The arms are built here: a planar three-link arm and a spatial arm with a
// prismatic joint, two rotated joint origins, a box and a cylinder on the base, a box and a
// cylinder on moving bodies.
#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>
#include <limits>
#include <memory>

#include "imitate/collision/collision_world.hpp"
#include "imitate/collision/scene_contact.hpp"
#include "imitate/core/random.hpp"

namespace imitate {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::Isometry3d posed(const Eigen::Vector3d& t, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = rpyToRotation(rpy);
  p.translation() = t;
  return p;
}

JointSpec revolute(std::string name, const Eigen::Vector3d& offset, double lower = -M_PI,
                   double upper = M_PI) {
  JointSpec j;
  j.name = std::move(name);
  j.offset = offset;
  j.lower = lower;
  j.upper = upper;
  return j;
}

// Planar arm: three revolute joints about z, 0.3 m apart, a capsule of radius 3 cm along each
// body ("l0", "l1", "l2") and a sphere "tip" of radius 4 cm at the hand. Self pairs: l0 against
// l2 and l0 against the tip (adjacent capsules share a joint and always overlap there).
constexpr double kPlanarRadius = 0.03, kTipRadius = 0.04;

ArmModel planarArm() {
  const Eigen::Vector3d step(0.3, 0, 0);
  return ArmModel(
      "planar",
      {revolute("j0", Eigen::Vector3d::Zero()), revolute("j1", step), revolute("j2", step)}, step);
}

ArmGeometry planarGeometry(std::vector<std::pair<int, int>> pairs = {{0, 2}, {0, 3}}) {
  const Eigen::Vector3d o = Eigen::Vector3d::Zero(), end(0.3, 0, 0);
  ArmGeometry g;
  g.links = {LinkShape::capsule("l0", 0, o, end, kPlanarRadius),
             LinkShape::capsule("l1", 1, o, end, kPlanarRadius),
             LinkShape::capsule("l2", 2, o, end, kPlanarRadius),
             LinkShape::sphere("tip", 2, end, kTipRadius)};
  g.self_pairs = std::move(pairs);
  return g;
}

// Spatial arm: yaw on a pedestal, a pitch joint whose origin is rotated (URDF rpy), a prismatic
// slide, and a wrist joint with another rotated origin. Shapes: a box (pedestal) and a cylinder
// (post) on the base, capsules, a box on the slide, a cylinder, a sphere and a capsule on the
// wrist. The self pairs include every kind: round, box and cylinder against round, box against
// box and cylinder, cylinder against cylinder.
ArmModel spatialArm() {
  JointSpec yaw = revolute("yaw", Eigen::Vector3d(0, 0, 0.1));
  JointSpec pitch = revolute("pitch", Eigen::Vector3d(0, 0, 0.2), -2.2, 2.2);
  pitch.rotation = rpyToRotation(Eigen::Vector3d(M_PI / 2, 0, 0));
  JointSpec slide;
  slide.name = "slide";
  slide.type = JointType::kPrismatic;
  slide.axis = Eigen::Vector3d::UnitX();
  slide.offset = Eigen::Vector3d(0.2, 0, 0);
  slide.lower = 0.0;
  slide.upper = 0.1;
  JointSpec wrist = revolute("wrist", Eigen::Vector3d(0.05, 0, 0), -3.0, 3.0);
  wrist.rotation = rpyToRotation(Eigen::Vector3d(1.3, -0.2, 0.1));
  return ArmModel("spatial", {yaw, pitch, slide, wrist}, Eigen::Vector3d(0.28, 0, 0),
                  posed(Eigen::Vector3d(0.05, -0.02, 0.0), Eigen::Vector3d(0, 0, 0.3)));
}

enum SpatialLink { kPedestal, kColumn, kUpper, kSlider, kWristCyl, kHand, kFinger, kPost };

ArmGeometry spatialGeometry() {
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  ArmGeometry g;
  g.links = {
      LinkShape::box("pedestal", -1, posed(Eigen::Vector3d(0, 0, 0.05), Eigen::Vector3d::Zero()),
                     Eigen::Vector3d(0.3, 0.24, 0.1)),
      LinkShape::capsule("column", 0, o, Eigen::Vector3d(0, 0, 0.2), 0.04),
      LinkShape::capsule("upper", 1, o, Eigen::Vector3d(0.2, 0, 0), 0.03),
      LinkShape::box("slider", 2, posed(Eigen::Vector3d(0.02, 0, 0), Eigen::Vector3d(0.1, 0, 0.2)),
                     Eigen::Vector3d(0.12, 0.06, 0.05)),
      LinkShape::cylinder("wrist_cyl", 3,
                          posed(Eigen::Vector3d(0.05, 0, 0), Eigen::Vector3d(0, M_PI / 2, 0)),
                          0.025, 0.1),
      LinkShape::sphere("hand", 3, Eigen::Vector3d(0.28, 0, 0), 0.035),
      LinkShape::capsule("finger", 3, Eigen::Vector3d(0.1, 0.03, 0),
                         Eigen::Vector3d(0.26, 0.03, 0.02), 0.015),
      LinkShape::cylinder(
          "post", -1, posed(Eigen::Vector3d(0.18, 0.12, 0.3), Eigen::Vector3d::Zero()), 0.03, 0.4)};
  g.self_pairs = {
      {kPedestal, kSlider}, {kPedestal, kWristCyl}, {kPedestal, kHand}, {kPedestal, kFinger},
      {kColumn, kSlider},   {kColumn, kWristCyl},   {kColumn, kHand},   {kColumn, kFinger},
      {kUpper, kWristCyl},  {kUpper, kHand},        {kUpper, kFinger},  {kUpper, kPost},
      {kSlider, kPost},     {kWristCyl, kPost},     {kHand, kPost},     {kFinger, kPost}};
  return g;
}

// Three uniform draws, z first, then y, then x: the order in which a call's arguments are
// evaluated is unspecified (gcc: right to left, clang: left to right), and the counts measured
// below come from gcc's order, so every compiler must draw in that one.
Eigen::Vector3d uniform3(Rng& rng, double lx, double hx, double ly, double hy, double lz,
                         double hz) {
  const double z = rng.uniform(lz, hz);
  const double y = rng.uniform(ly, hy);
  const double x = rng.uniform(lx, hx);
  return {x, y, z};
}

// Boxes, spheres and capsules spread over the spatial arm's reach.
std::vector<Obstacle> spatialObstacles(std::uint64_t seed, int count) {
  Rng rng(seed);
  std::vector<Obstacle> obs;
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3d c = uniform3(rng, -0.5, 0.5, -0.5, 0.5, 0.15, 0.7);
    const Eigen::Vector3d rpy = uniform3(rng, -1, 1, -1, 1, -1, 1);
    const std::string name = "o" + std::to_string(k);
    if (k % 3 == 0) {
      obs.push_back(Obstacle::box(name, c, uniform3(rng, 0.02, 0.15, 0.02, 0.15, 0.02, 0.15), rpy));
    } else if (k % 3 == 1) {
      obs.push_back(Obstacle::sphere(name, c, rng.uniform(0.02, 0.08)));
    } else {
      const double length = rng.uniform(0.02, 0.2);  // as above: the last argument first
      const double radius = rng.uniform(0.01, 0.05);
      obs.push_back(Obstacle::capsule(name, c, radius, length, rpy));
    }
  }
  return obs;
}

Eigen::VectorXd randomPosture(const ArmModel& arm, Rng& rng) {
  Eigen::VectorXd q(arm.dof());
  for (int j = 0; j < arm.dof(); ++j)
    q[j] = rng.uniform(arm.limits().lower[j], arm.limits().upper[j]);
  return q;
}

const Eigen::Isometry3d& bodyFrame(const ArmModel& arm, const ArmData& d, int body) {
  return body < 0 ? arm.base() : d.frames[body];
}

// ---- independent truth ---------------------------------------------------------------------

// Minimum of a convex function on [lo, hi] by golden-section search (the smallest value seen,
// end points included).
template <class F>
double convexMin(F f, double lo, double hi) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double best = std::min(f(lo), f(hi));
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 60; ++it) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = f(x2);
    }
    best = std::min({best, f1, f2});
  }
  return best;
}

// Distance between the segments a-b and c-d by brute force: the minimum over a dense sampling
// of both segments (64 x 64 pairs), refined, because 1e-4 needs far denser sampling than that, by
// a nested golden-section search over both segment parameters (|p(s) - q(t)| is convex in
// (s, t), and so is its minimum over t as a function of s). Every value taken is the distance of
// an actual pair of points, so the result is an upper bound that converges to the minimum.
double bruteSegmentDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  auto p = [&](double s) -> Eigen::Vector3d { return a + s * (b - a); };
  auto q = [&](double t) -> Eigen::Vector3d { return c + t * (d - c); };
  constexpr int kN = 64;
  double best = kInf;
  for (int i = 0; i <= kN; ++i)
    for (int k = 0; k <= kN; ++k)
      best = std::min(best, (p(double(i) / kN) - q(double(k) / kN)).norm());
  auto over_t = [&](double s) {
    const Eigen::Vector3d ps = p(s);
    return convexMin([&](double t) { return (ps - q(t)).norm(); }, 0.0, 1.0);
  };
  return std::min(best, convexMin(over_t, 0.0, 1.0));
}

// Signed distance from point p to a box of half extents h centred at the origin of its frame.
double pointBoxSigned(const Eigen::Vector3d& p, const Eigen::Vector3d& h) {
  const Eigen::Vector3d q = p.cwiseAbs() - h;
  const double outside = q.cwiseMax(0.0).norm();
  return outside > 0.0 ? outside : q.maxCoeff();
}

// Signed distance from point p to a cylinder of radius r and length l along the z of its frame.
double pointCylinderSigned(const Eigen::Vector3d& p, double r, double l) {
  const double dr = std::hypot(p.x(), p.y()) - r, dz = std::abs(p.z()) - 0.5 * l;
  if (dr > 0.0 || dz > 0.0) return std::hypot(std::max(dr, 0.0), std::max(dz, 0.0));
  return std::max(dr, dz);
}

// World segment of a round shape (a == b for a sphere) at the posture `d` holds.
void worldSegment(const ArmModel& arm, const ArmData& d, const LinkShape& l, Eigen::Vector3d& a,
                  Eigen::Vector3d& b) {
  a = bodyFrame(arm, d, l.body) * l.a;
  b = bodyFrame(arm, d, l.body) * l.b;
}

// Self distance of two round shapes by brute force.
double bruteRoundPair(const ArmModel& arm, const ArmData& d, const LinkShape& l1,
                      const LinkShape& l2) {
  Eigen::Vector3d a, b, c, e;
  worldSegment(arm, d, l1, a, b);
  worldSegment(arm, d, l2, c, e);
  return bruteSegmentDistance(a, b, c, e) - l1.radius - l2.radius;
}

// Points of a shape in its body frame: the segment (the sphere's centre) of a round shape, the
// corners, edge and face points of a box, and rim, cap and side points of a cylinder.
std::vector<Eigen::Vector3d> shapePoints(const LinkShape& l, Rng& rng) {
  std::vector<Eigen::Vector3d> pts;
  switch (l.type) {
    case LinkShapeType::kSphere:
    case LinkShapeType::kCapsule:
      for (double f : {0.0, 0.25, 0.5, 0.8, 1.0}) pts.push_back((1 - f) * l.a + f * l.b);
      break;
    case LinkShapeType::kBox: {
      const Eigen::Vector3d h = 0.5 * l.size;
      for (int c = 0; c < 8; ++c)
        pts.push_back(l.pose * Eigen::Vector3d((c & 1 ? 1 : -1) * h.x(), (c & 2 ? 1 : -1) * h.y(),
                                               (c & 4 ? 1 : -1) * h.z()));
      for (int k = 0; k < 30; ++k) {  // random points on random faces
        Eigen::Vector3d u = uniform3(rng, -1, 1, -1, 1, -1, 1);
        const int axis = k % 3;
        u[axis] = rng.uniform() < 0.5 ? -1.0 : 1.0;
        pts.push_back(l.pose * u.cwiseProduct(h));
      }
      break;
    }
    case LinkShapeType::kCylinder:
      for (int k = 0; k < 40; ++k) {
        const double phi = rng.uniform(0, 2 * M_PI);
        double z = 0.5 * l.length * (k % 2 ? 1.0 : -1.0);  // rims
        double rho = l.radius;
        if (k % 4 == 2) z = rng.uniform(-0.5, 0.5) * l.length;      // side
        if (k % 4 == 3) rho = l.radius * std::sqrt(rng.uniform());  // cap
        pts.push_back(l.pose * Eigen::Vector3d(rho * std::cos(phi), rho * std::sin(phi), z));
      }
      break;
  }
  return pts;
}

// ---- tests -------------------------------------------------------------------------------

TEST(SelfCollisionTest, SpatialArmKinematicsMatchHandComposedTransforms) {
  // The truth below uses ArmModel's frames; check them once against transforms composed by hand
  // (offset, origin rotation, then the joint's own motion).
  const ArmModel arm = spatialArm();
  ArmData d(arm);
  Rng rng(1);
  for (int t = 0; t < 20; ++t) {
    const Eigen::VectorXd q = randomPosture(arm, rng);
    arm.forwardKinematics(q, d);
    Eigen::Isometry3d pose = arm.base();
    for (int j = 0; j < arm.dof(); ++j) {
      const JointSpec& js = arm.joints()[j];
      Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
      step.translation() = js.offset;
      step.linear() = js.rotation;
      Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
      if (js.type == JointType::kRevolute) {
        motion.linear() = Eigen::AngleAxisd(q[j], js.axis).toRotationMatrix();
      } else {
        motion.translation() = q[j] * js.axis;
      }
      pose = pose * step * motion;
      ASSERT_LT((pose.matrix() - d.frames[j].matrix()).norm(), 1e-12) << t << " " << j;
    }
  }
}

// Test 1: round self pairs against brute force, with cull on (closed form) and off (FCL).
void checkRoundPairs(const CollisionWorld& w, std::uint64_t seed, int postures, int* overlaps) {
  CollisionWorkspace ws_on(w), ws_off(w);
  ArmData d(w.arm());
  Rng rng(seed);
  DistanceResult on, off;
  const ArmGeometry& g = w.geometry();
  for (int t = 0; t < postures; ++t) {
    const Eigen::VectorXd q = randomPosture(w.arm(), rng);
    w.arm().forwardKinematics(q, d);
    w.distance(q, ws_on, on, {true, true});
    w.distance(q, ws_off, off, {false, false});
    ASSERT_EQ(on.self.size(), g.self_pairs.size());
    ASSERT_EQ(off.self.size(), g.self_pairs.size());
    for (size_t p = 0; p < g.self_pairs.size(); ++p) {
      const LinkShape& l1 = g.links[g.self_pairs[p].first];
      const LinkShape& l2 = g.links[g.self_pairs[p].second];
      if (!l1.isRound() || !l2.isRound()) continue;
      ASSERT_EQ(on.self[p].first, l1.name);
      ASSERT_EQ(on.self[p].second, l2.name);
      const double truth = bruteRoundPair(w.arm(), d, l1, l2);
      *overlaps += truth < 0.0;
      ASSERT_NEAR(on.self[p].distance, truth, 1e-4) << t << " " << l1.name << "|" << l2.name;
      ASSERT_NEAR(off.self[p].distance, truth, 1e-4) << t << " " << l1.name << "|" << l2.name;
      ASSERT_NEAR(on.self[p].distance, off.self[p].distance, 1e-6)
          << t << " " << l1.name << "|" << l2.name << " truth " << truth;
    }
  }
}

TEST(SelfCollisionTest, CapsulePairDistanceMatchesBruteForceCullOnAndOff) {
  // Capsules on non-adjacent bodies only: l0|l2 on the planar arm; column|finger (body 0 against
  // body 3) and upper|finger (body 1 against body 3, the slide and the rotated wrist origin
  // between them) on the spatial one.
  int overlaps = 0;
  {
    ArmGeometry g = planarGeometry({{0, 2}});
    const CollisionWorld w(planarArm(), g, {});
    checkRoundPairs(w, 21, 1500, &overlaps);
  }
  const int planar_overlaps = overlaps;
  {
    ArmGeometry g = spatialGeometry();
    g.self_pairs = {{kColumn, kFinger}, {kUpper, kFinger}};
    const CollisionWorld w(spatialArm(), g, {});
    checkRoundPairs(w, 22, 1500, &overlaps);
  }
  // Both samples cover penetration as well as separation.
  EXPECT_GT(planar_overlaps, 150);             // 323 of 1500
  EXPECT_GT(overlaps - planar_overlaps, 150);  // 306 of 1500 (two pairs)
  EXPECT_LT(overlaps, 1500);                   // separation too
}

TEST(SelfCollisionTest, RoundPairsWithSpheresMatchBruteForceCullOnAndOff) {
  // Sphere-capsule pairs (tip|l0; column|hand, upper|hand), overlapping postures included: FCL
  // (cull off) must report the same penetration depths as the closed form (cull on).
  int overlaps = 0;
  {
    ArmGeometry g = planarGeometry({{0, 3}});
    const CollisionWorld w(planarArm(), g, {});
    checkRoundPairs(w, 23, 1500, &overlaps);
  }
  const int planar_overlaps = overlaps;
  {
    ArmGeometry g = spatialGeometry();
    g.self_pairs = {{kColumn, kHand}, {kUpper, kHand}};
    const CollisionWorld w(spatialArm(), g, {});
    checkRoundPairs(w, 24, 1500, &overlaps);
  }
  EXPECT_GT(planar_overlaps, 80);             // 158 of 1500
  EXPECT_GT(overlaps - planar_overlaps, 80);  // 168 of 2 x 1500
}

// Test 2: collides() and the self_pairs filter.
TEST(SelfCollisionTest, CollidesSeesSelfPairsAndOnlyThem) {
  const Eigen::VectorXd folded = Eigen::Vector3d(0.0, 2.8, 2.8);
  const Eigen::VectorXd stretched = Eigen::Vector3d(0.3, 0.0, 0.0);
  const CollisionWorld w(planarArm(), planarGeometry(), {});
  ASSERT_EQ(w.obstacleCount(), 0);
  ASSERT_EQ(w.selfPairCount(), 2);
  ASSERT_EQ(w.clearanceCount(), 6);
  EXPECT_EQ(w.clearanceName(4), "l0|l2");
  EXPECT_EQ(w.clearanceName(5), "l0|tip");
  CollisionWorkspace ws(w);
  ArmData d(w.arm());
  // Folded: l2 crosses l0 (the tip stays clear of it). Stretched: nothing but the adjacent
  // capsules, which always overlap at their shared joint, comes close.
  w.arm().forwardKinematics(folded, d);
  const ArmGeometry g = planarGeometry();
  ASSERT_LT(bruteRoundPair(w.arm(), d, g.links[0], g.links[2]), -0.01);
  ASSERT_GT(bruteRoundPair(w.arm(), d, g.links[0], g.links[3]), 0.01);
  ASSERT_LT(bruteRoundPair(w.arm(), d, g.links[0], g.links[1]), 0.0);
  for (const QueryOptions o :
       {QueryOptions{true, true}, QueryOptions{true, false}, QueryOptions{false, false}}) {
    EXPECT_TRUE(w.collides(folded, ws, o));
    EXPECT_FALSE(w.collides(stretched, ws, o));
  }
  const DistanceResult df = w.distance(folded, ws);
  EXPECT_EQ(df.distance, kInf);  // no obstacles
  EXPECT_LT(df.self_distance, -0.01);
  EXPECT_GT(w.distance(stretched, ws).self_distance, 0.1);

  // The filter: a pair not listed never collides, however deep the overlap.
  const CollisionWorld tip_only(planarArm(), planarGeometry({{0, 3}}), {});
  const CollisionWorld none(planarArm(), planarGeometry({}), {});
  CollisionWorkspace ws_tip(tip_only), ws_none(none);
  for (const QueryOptions o : {QueryOptions{true, true}, QueryOptions{false, false}}) {
    EXPECT_FALSE(tip_only.collides(folded, ws_tip, o));
    EXPECT_FALSE(none.collides(folded, ws_none, o));
  }

  // Without obstacles collides() is exactly "some listed pair overlaps" (away from touching).
  Rng rng(31);
  int hits = 0, tip_hits = 0;
  for (int t = 0; t < 2000; ++t) {
    const Eigen::VectorXd q = randomPosture(w.arm(), rng);
    w.arm().forwardKinematics(q, d);
    const double d02 = bruteRoundPair(w.arm(), d, g.links[0], g.links[2]);
    const double d03 = bruteRoundPair(w.arm(), d, g.links[0], g.links[3]);
    ASSERT_FALSE(none.collides(q, ws_none)) << t;
    if (std::abs(d02) < 1e-4 || std::abs(d03) < 1e-4) continue;
    const bool expect = d02 < 0.0 || d03 < 0.0;
    for (const QueryOptions o :
         {QueryOptions{true, true}, QueryOptions{true, false}, QueryOptions{false, false}}) {
      ASSERT_EQ(w.collides(q, ws, o), expect) << t;
      ASSERT_EQ(tip_only.collides(q, ws_tip, o), d03 < 0.0) << t;
    }
    hits += expect;
    tip_hits += d03 < 0.0;
  }
  EXPECT_GT(hits, 200);  // 455 of 2000
  EXPECT_LT(hits, 1800);
  EXPECT_GT(tip_hits, 100);  // 224
}

// Test 3: boxes and cylinders on bodies against obstacles.
TEST(SelfCollisionTest, BoxAndCylinderLinksAgreeWithFclAndCollides) {
  const CollisionWorld w(spatialArm(), spatialGeometry(), spatialObstacles(41, 30));
  CollisionWorkspace ws_on(w), ws_off(w);
  Rng rng(42);
  DistanceResult on, off;
  int obstacle_hits = 0, self_hits = 0, free = 0;
  int general_near[3] = {0, 0, 0};  // moving box or cylinder within 1 cm of a box, sphere, capsule
  for (int t = 0; t < 2000; ++t) {
    const Eigen::VectorXd q = randomPosture(w.arm(), rng);
    w.distance(q, ws_on, on, {true, true});
    w.distance(q, ws_off, off, {false, false});
    ASSERT_NEAR(on.distance, off.distance, 1e-6) << t;
    for (int i = 0; i < w.linkCount(); ++i) {
      ASSERT_NEAR(on.links[i].distance, off.links[i].distance, 1e-6) << t << " " << i;
      ASSERT_EQ(on.links[i].obstacle, off.links[i].obstacle) << t << " " << i;
    }
    for (int p = 0; p < w.selfPairCount(); ++p)
      ASSERT_NEAR(on.self[p].distance, off.self[p].distance, 1e-6) << t << " " << p;
    ASSERT_NEAR(on.self_distance, off.self_distance, 1e-6) << t;
    const double d = std::min(off.distance, off.self_distance);
    if (std::abs(d) < 1e-4) continue;
    for (const QueryOptions o :
         {QueryOptions{true, true}, QueryOptions{true, false}, QueryOptions{false, false}}) {
      ASSERT_EQ(w.collides(q, ws_on, o), d <= 0.0)
          << t << " obstacles " << off.distance << " self " << off.self_distance;
    }
    obstacle_hits += off.distance < 0.0;
    self_hits += off.self_distance < 0.0;
    for (int i : {kSlider, kWristCyl})
      if (off.links[i].distance < 0.01)
        ++general_near[static_cast<int>(w.obstacles()[off.links[i].obstacle].type)];
    free += d > 0.0;
  }
  // Measured: 416 obstacle and 976 self overlaps, 708 free postures of 2000; a moving box or
  // cylinder near a box 121 times, a sphere 152, a capsule 202.
  EXPECT_GT(obstacle_hits, 200);
  EXPECT_GT(self_hits, 400);
  for (int k = 0; k < 3; ++k) EXPECT_GT(general_near[k], 60) << k;
  EXPECT_GT(free, 300);
}

TEST(SelfCollisionTest, BoxAndCylinderLinksAgainstASphereMatchPointDistances) {
  // One sphere obstacle placed at random around the slider box (body 2) or the wrist cylinder
  // (body 3), inside and outside: the analytic point-box and point-cylinder distances.
  const ArmModel arm = spatialArm();
  const ArmGeometry g = spatialGeometry();
  Rng rng(51);
  ArmData d(arm);
  int inside = 0;
  for (int t = 0; t < 600; ++t) {
    const Eigen::VectorXd q = randomPosture(arm, rng);
    arm.forwardKinematics(q, d);
    const int which = t % 2 ? kSlider : kWristCyl;
    const LinkShape& l = g.links[which];
    const Eigen::Isometry3d pose = bodyFrame(arm, d, l.body) * l.pose;
    const Eigen::Vector3d local = uniform3(rng, -0.12, 0.12, -0.08, 0.08, -0.1, 0.1);
    const double r = rng.uniform(0.005, 0.03);
    const std::vector<Obstacle> ball = {Obstacle::sphere("ball", pose * local, r)};
    const CollisionWorld w(arm, g, ball);
    CollisionWorkspace ws(w);
    const double truth = (which == kSlider ? pointBoxSigned(local, 0.5 * l.size)
                                           : pointCylinderSigned(local, l.radius, l.length)) -
                         r;
    inside += truth < 0.0;
    for (const QueryOptions o : {QueryOptions{true, true}, QueryOptions{false, false}}) {
      const DistanceResult res = w.distance(q, ws, o);
      ASSERT_NEAR(res.links[which].distance, truth, 1e-6) << t << " " << l.name;
      if (std::abs(truth) > 1e-4) {
        Eigen::VectorXd c(w.clearanceCount());
        w.linkClearances(q, ws, kInf, true, c, o);
        ASSERT_NEAR(c[which], truth, 1e-6) << t << " " << l.name;
      }
    }
  }
  EXPECT_GT(inside, 40);  // 80 of 600
  EXPECT_LT(inside, 560);
}

TEST(SelfCollisionTest, BoxAndCylinderLinksAgainstACapsuleMatchBruteForce) {
  // A capsule obstacle at random around the slider box or the wrist cylinder, its core segment
  // outside the shape: the signed distance is the minimum over the core segment of the
  // point-shape distance (convex along the segment) minus the radius, apart or overlapping.
  const ArmModel arm = spatialArm();
  const ArmGeometry g = spatialGeometry();
  Rng rng(53);
  ArmData d(arm);
  int used = 0, overlapping = 0;
  for (int t = 0; t < 800; ++t) {
    const Eigen::VectorXd q = randomPosture(arm, rng);
    arm.forwardKinematics(q, d);
    const int which = t % 2 ? kSlider : kWristCyl;
    const LinkShape& l = g.links[which];
    auto sdf = [&](const Eigen::Vector3d& p) {
      return which == kSlider ? pointBoxSigned(p, 0.5 * l.size)
                              : pointCylinderSigned(p, l.radius, l.length);
    };
    const Eigen::Vector3d c = uniform3(rng, -0.12, 0.12, -0.08, 0.08, -0.1, 0.1);
    const double dz = rng.normal(), dy = rng.normal(), dx = rng.normal();  // as uniform3
    const Eigen::Vector3d dir = Eigen::Vector3d(dx, dy, dz).normalized();
    const double len = rng.uniform(0.02, 0.15), r = rng.uniform(0.005, 0.03);
    const Eigen::Vector3d e1 = c - 0.5 * len * dir, e2 = c + 0.5 * len * dir;
    const double core = convexMin([&](double s) { return sdf(e1 + s * (e2 - e1)); }, 0.0, 1.0);
    if (core < 1e-3) continue;  // the core segment enters the shape: no simple truth
    // FCL measures against the capsule's core segment, so the box (a polytope against a
    // segment) is exact; GJK on the cylinder's round side converges slowly and stops up to
    // ~2e-5 m long (measured, with distance_tolerance 1e-7).
    const double truth = core - r;
    ++used;
    overlapping += truth < 0.0;
    // The obstacle's pose: local z along dir, in the world.
    const Eigen::Isometry3d pose = bodyFrame(arm, d, l.body) * l.pose;
    const Eigen::Matrix3d rot =
        pose.linear() *
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), dir).toRotationMatrix();
    const Eigen::Vector3d ypr = rot.eulerAngles(2, 1, 0);
    const Eigen::Vector3d rpy(ypr[2], ypr[1], ypr[0]);
    ASSERT_LT((rpyToRotation(rpy) - rot).norm(), 1e-9);
    const CollisionWorld w(arm, g, {Obstacle::capsule("rod", pose * c, r, len, rpy)});
    CollisionWorkspace ws(w);
    for (const QueryOptions o : {QueryOptions{true, true}, QueryOptions{false, false}}) {
      const DistanceResult res = w.distance(q, ws, o);
      ASSERT_NEAR(res.links[which].distance, truth, which == kSlider ? 1e-9 : 5e-5)
          << t << " " << l.name;
      if (std::abs(truth) > 1e-4) {
        ASSERT_EQ(w.collides(q, ws, o), std::min(res.distance, res.self_distance) <= 0.0) << t;
      }
    }
  }
  EXPECT_GT(used, 350);        // 724 of 800
  EXPECT_GT(overlapping, 60);  // 119
  EXPECT_LT(overlapping, used - 100);
}

// Test 4: the lever bound. A round link's row bounds its core (a capsule's segment, a sphere's
// centre), which is all its signed distances depend on: points on its surface may move further
// (by up to 12% on this arm: measured), so they are not sampled. Boxes and cylinders are sampled
// on their whole surface.
TEST(SelfCollisionTest, LeverArmsBoundEveryShapePointAndEverySelfDistance) {
  const CollisionWorld w(spatialArm(), spatialGeometry(), spatialObstacles(61, 9));
  const ArmModel& arm = w.arm();
  const ArmGeometry& g = w.geometry();
  const Eigen::MatrixXd& lever = w.leverArms();
  const int nl = w.linkCount();
  ASSERT_EQ(lever.rows(), w.clearanceCount());
  ASSERT_EQ(lever.cols(), arm.dof());
  EXPECT_EQ(lever.row(kPedestal).norm(), 0.0);  // on the base
  EXPECT_EQ(lever(kSlider, 2), 1.0);            // the slide moves the slider one for one
  EXPECT_EQ(lever(kColumn, 1), 0.0);            // the pitch does not move the column
  // A pair's row: the moved link's lever for a joint that moves one of the two, else 0.
  int relative = 0;
  for (int p = 0; p < w.selfPairCount(); ++p) {
    const auto [i, k] = g.self_pairs[p];
    for (int j = 0; j < arm.dof(); ++j) {
      const bool mi = lever(i, j) > 0.0, mk = lever(k, j) > 0.0;
      const double expected = mi == mk ? 0.0 : mi ? lever(i, j) : lever(k, j);
      EXPECT_EQ(lever(nl + p, j), expected) << p << " joint " << j;
      relative += mi && mk;
    }
  }
  EXPECT_GT(relative, 0);  // some joints move both links of a pair, and drop out of its row
  Rng rng(62);
  std::vector<std::vector<Eigen::Vector3d>> pts;
  for (const auto& l : g.links) pts.push_back(shapePoints(l, rng));
  CollisionWorkspace ws(w);
  ArmData d0(arm), du(arm);
  DistanceResult r0, ru;
  double tightest = 0.0;          // largest ratio of a box or cylinder point's motion to its bound
  double tightest_posture = 0.0;  // largest ratio of any point's motion to its posture bound
  for (int t = 0; t < 1000; ++t) {
    const Eigen::VectorXd q0 = randomPosture(arm, rng);
    Eigen::VectorXd q1 = randomPosture(arm, rng);
    if (t % 2) {  // short moves too, where the bound is tight
      q1 = q0 + 0.05 * (q1 - q0);
    }
    const Eigen::VectorXd dq = (q1 - q0).cwiseAbs();
    arm.forwardKinematics(q0, d0);
    w.distance(q0, ws, r0);
    // The posture bound at q0: sum_j dq_j (R(i, j) + sum_{k > j} L(i, k) dq_k).
    Eigen::MatrixXd posture(w.clearanceCount(), arm.dof());
    w.postureLevers(q0, ws, posture);
    EXPECT_TRUE((posture.array() <= lever.array() + 1e-12).all()) << t;
    auto postureBound = [&](int row, const Eigen::VectorXd& a) {
      double b = 0.0;
      for (int j = 0; j < arm.dof(); ++j) {
        double r = posture(row, j);
        for (int k = j + 1; k < arm.dof(); ++k) r += lever(row, k) * a[k];
        b += a[j] * r;
      }
      return b;
    };
    for (double u : {0.1, 0.5, 1.0}) {
      const Eigen::VectorXd qu = q0 + u * (q1 - q0);
      arm.forwardKinematics(qu, du);
      for (int i = 0; i < nl; ++i) {
        const LinkShape& l = g.links[i];
        const double bound = u * lever.row(i).dot(dq);
        const double pbound = postureBound(i, u * dq);
        for (const auto& p : pts[i]) {
          const double moved =
              (bodyFrame(arm, du, l.body) * p - bodyFrame(arm, d0, l.body) * p).norm();
          ASSERT_LE(moved, bound + 1e-12) << t << " " << l.name << " u " << u;
          ASSERT_LE(moved, pbound + 1e-12) << t << " " << l.name << " u " << u;
          if (pbound > 0.0) tightest_posture = std::max(tightest_posture, moved / pbound);
          if (!l.isRound() && bound > 0.0) tightest = std::max(tightest, moved / bound);
        }
      }
      w.distance(qu, ws, ru);
      // A link's clearance and a self pair's distance change by at most their row's bound.
      for (int i = 0; i < nl; ++i) {
        const double change = std::abs(ru.links[i].distance - r0.links[i].distance);
        ASSERT_LE(change, u * lever.row(i).dot(dq) + 1e-6) << t << " " << g.links[i].name;
        if (r0.links[i].distance > 0.0 && ru.links[i].distance > 0.0) {
          ASSERT_LE(change, postureBound(i, u * dq) + 1e-6) << t << " " << g.links[i].name;
        }
      }
      for (int p = 0; p < w.selfPairCount(); ++p) {
        const double bound = u * lever.row(nl + p).dot(dq);
        const double pbound = postureBound(nl + p, u * dq);
        const double change = std::abs(ru.self[p].distance - r0.self[p].distance);
        ASSERT_LE(change, bound + 1e-9) << t << " " << w.clearanceName(nl + p) << " u " << u;
        // The posture bound is checked on separations (exact from GJK); EPA's depths of a deep
        // cylinder overlap move by more than the shapes do, so the test keeps the static row there.
        if (r0.self[p].distance > 0.0 && ru.self[p].distance > 0.0) {
          ASSERT_LE(change, pbound + 1e-9) << t << " " << w.clearanceName(nl + p) << " u " << u;
        }
      }
    }
  }
  EXPECT_GT(tightest, 0.5);  // the sampled points do come near the bound (0.86)
  std::printf("tightest posture-bound ratio %.3f\n", tightest_posture);
  EXPECT_GT(tightest_posture, 0.5);  // and near the posture bound
}

// Test 5: the clearance vector's self-pair entries.
TEST(SelfCollisionTest, ClearancesCarryTheSelfPairsExactBelowTheHorizon) {
  const CollisionWorld w(spatialArm(), spatialGeometry(), spatialObstacles(71, 9));
  const int nl = w.linkCount(), np = w.selfPairCount();
  ASSERT_EQ(w.clearanceCount(), nl + np);
  CollisionWorkspace ws(w);
  Rng rng(72);
  Eigen::VectorXd c(w.clearanceCount());
  int below = 0, above = 0;
  for (int t = 0; t < 500; ++t) {
    const Eigen::VectorXd q = randomPosture(w.arm(), rng);
    for (const QueryOptions o :
         {QueryOptions{true, true}, QueryOptions{true, false}, QueryOptions{false, false}}) {
      const DistanceResult d = w.distance(q, ws, o);
      for (double horizon : {0.0, 0.02, 0.1, kInf}) {
        w.linkClearances(q, ws, horizon, true, c, o);
        for (int i = 0; i < nl; ++i) {
          if (c[i] < horizon) {
            ASSERT_NEAR(c[i], d.links[i].distance, 1e-9) << t << " link " << i;
          } else {
            ASSERT_LE(c[i], d.links[i].distance + 1e-5) << t << " link " << i;
          }
        }
        for (int p = 0; p < np; ++p) {
          const double exact = d.self[p].distance;
          const double v = c[nl + p];
          if (v < horizon) {
            ASSERT_NEAR(v, exact, 1e-9) << t << " " << w.clearanceName(nl + p) << " h " << horizon;
            ++below;
          } else {
            ASSERT_GE(v, horizon);
            ASSERT_LE(v, exact + 1e-9) << t << " " << w.clearanceName(nl + p) << " h " << horizon;
            ++above;
          }
          // Exact whenever the exact value is below the horizon.
          if (exact < horizon - 1e-9) {
            ASSERT_LT(v, horizon) << t << " " << p;
          }
        }
      }
    }
  }
  EXPECT_GT(below, 10000);  // 35832
  EXPECT_GT(above, 10000);  // 60168
}

// Test 6: a blocking contact model stops a self-collision.
TEST(SelfCollisionTest, BlockModeStopsTheArmFoldingIntoItself) {
  auto world = std::make_shared<const CollisionWorld>(planarArm(), planarGeometry(),
                                                      std::vector<Obstacle>{});
  const SceneContactModel model(world, ContactOptions{});
  ASSERT_TRUE(model.blocks());
  ASSERT_EQ(model.linkCount(), world->clearanceCount());
  auto ws = model.makeWorkspace();
  CollisionWorkspace cws(*world);
  const ArmGeometry g = planarGeometry();
  ArmData d(world->arm());
  auto self_gap = [&](const Eigen::VectorXd& q) {
    world->arm().forwardKinematics(q, d);
    return std::min(bruteRoundPair(world->arm(), d, g.links[0], g.links[2]),
                    bruteRoundPair(world->arm(), d, g.links[0], g.links[3]));
  };

  // A free motion, stretched to bent: taken whole.
  const Eigen::VectorXd a = Eigen::Vector3d(0.0, 0.2, -0.3), b = Eigen::Vector3d(0.5, 1.0, 1.0);
  StepContact info;
  EXPECT_EQ(model.step(*ws, a, b, info), 1.0);
  EXPECT_FALSE(info.contact);

  // Folding on into itself: stopped short, at a free posture that (nearly) touches.
  const Eigen::VectorXd folded = Eigen::Vector3d(0.5, 2.8, 2.8);
  ASSERT_LT(self_gap(folded), -0.01);
  const double s = model.step(*ws, b, folded, info);
  EXPECT_GT(s, 0.0);
  EXPECT_LT(s, 1.0);
  EXPECT_TRUE(info.contact);
  const Eigen::VectorXd end = b + s * (folded - b);
  EXPECT_FALSE(world->collides(end, cws));
  EXPECT_FALSE(world->collides(end, cws, {false, false}));
  const double gap = self_gap(end);
  EXPECT_GE(gap, 0.0);
  EXPECT_LT(gap, 1e-3);  // it stopped at the contact, not long before it
  EXPECT_NEAR(info.clearance, gap, 1e-6);
  // Pushing on from the rest posture goes nowhere.
  EXPECT_EQ(model.step(*ws, end, folded, info), 0.0);
  EXPECT_TRUE(info.contact);

  // Without the self pairs nothing stops the fold.
  {
    auto unpaired = std::make_shared<const CollisionWorld>(planarArm(), planarGeometry({}),
                                                           std::vector<Obstacle>{});
    const SceneContactModel free_model(unpaired, ContactOptions{});
    auto ws2 = free_model.makeWorkspace();
    EXPECT_EQ(free_model.step(*ws2, b, folded, info), 1.0);
    EXPECT_FALSE(info.contact);
  }
}

TEST(SelfCollisionTest, BlockModeStopsRandomMotionsAtTheFirstSelfContact) {
  // The spatial arm without obstacles: from a free posture toward one where some self pair
  // overlaps (round, box or cylinder pairs), the model stops at a free posture within a
  // millimetre of contact, and every posture it passed on the way is free.
  auto world = std::make_shared<const CollisionWorld>(spatialArm(), spatialGeometry(),
                                                      std::vector<Obstacle>{});
  const SceneContactModel model(world, ContactOptions{});
  CollisionWorkspace cws(*world);
  Rng rng(81);
  int blocked = 0, whole = 0;
  for (int t = 0; t < 150; ++t) {
    Eigen::VectorXd from = randomPosture(world->arm(), rng);
    while (world->collides(from, cws)) from = randomPosture(world->arm(), rng);
    const Eigen::VectorXd to = randomPosture(world->arm(), rng);
    auto ws = model.makeWorkspace();
    StepContact info;
    const double s = model.step(*ws, from, to, info);
    const Eigen::VectorXd end = from + s * (to - from);
    ASSERT_GE(s, 0.0);
    ASSERT_LE(s, 1.0);
    // Culling off: every pair from FCL.
    const DistanceResult d = world->distance(end, cws, {false, false});
    ASSERT_FALSE(world->collides(end, cws, {false, false})) << t;
    // (FCL's collide and distance routines may disagree by ~1e-8 m at a touching box and
    // cylinder.)
    ASSERT_GT(d.self_distance, -1e-6) << t;
    for (int k = 1; k <= 100; ++k) {
      const Eigen::VectorXd q = from + (s * k / 100.0) * (to - from);
      ASSERT_FALSE(world->collides(q, cws, {false, false})) << t << " " << k;
    }
    if (s < 1.0) {
      ++blocked;
      EXPECT_TRUE(info.contact) << t;
      EXPECT_LT(d.self_distance, 1e-3) << t;
      // A little further on, the arm does collide.
      const double beyond = std::min(1.0, s + 2e-3 / world->displacementBound(from, to));
      EXPECT_TRUE(world->collides(from + beyond * (to - from), cws)) << t;
    } else {
      ++whole;
      EXPECT_FALSE(world->collides(to, cws)) << t;
    }
  }
  EXPECT_GT(blocked, 40);  // 90 of 150
  EXPECT_GT(whole, 25);    // 60
}

}  // namespace
}  // namespace imitate
