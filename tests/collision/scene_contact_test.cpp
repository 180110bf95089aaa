// Tests of the contact model the rollout uses: mode names and options, no tunnelling through a
// 1 cm plate in a 3 cm step (block stops it, penalty and ghost report it), the arm resting
// against an obstacle, agreement of block with a brute-force sweep, the clearance contract,
// the clearance cache (most steps need no query, and those allocate nothing), and whole DS
// rollouts in the paper scene.
#include "imitate/collision/scene_contact.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <iostream>
#include <thread>
#include <utility>
#include <vector>

#include "imitate/collision/arm_geometry.hpp"
#include "imitate/collision/obstacle.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/core/default_model.hpp"
#include "imitate/core/error.hpp"
#include "imitate/core/modulated_ds.hpp"
#include "imitate/core/problem.hpp"
#include "imitate/core/random.hpp"
#include "support/alloc_counter.hpp"
#include "support/slider_arm.hpp"

namespace imitate {
namespace {

using ::testing::HasSubstr;
constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::Vector3d rotationToRpy(const Eigen::Matrix3d& r) {
  return Eigen::Vector3d(std::atan2(r(2, 1), r(2, 2)), std::asin(-r(2, 0)),
                         std::atan2(r(1, 0), r(0, 0)));
}

// A 1 cm plate across the hand's path for an elbow-only step of 3 cm of hand motion, with thin
// links (5 mm radius) so both ends of the step are free: only the sweep meets the plate.
struct TunnelCase {
  Scene scene;
  std::shared_ptr<const CollisionWorld> world;
  Eigen::VectorXd q0, q1;
};

TunnelCase tunnelCase() {
  TunnelCase t;
  Scene& s = t.scene;
  s.obstacles.clear();
  s.box_is_obstacle = false;
  for (auto& l : s.geometry.links) l.radius = 0.005;
  t.q0 = s.task.rest;
  const double elbow_step = 0.03 / 0.171;  // rad: 3 cm of hand motion
  t.q1 = t.q0;
  t.q1[3] -= elbow_step;
  const Eigen::Vector3d h0 = s.arm.handPosition(t.q0), h1 = s.arm.handPosition(t.q1);
  const Eigen::Vector3d mid = s.arm.handPosition(0.5 * (t.q0 + t.q1));
  const Eigen::Vector3d u = (h1 - h0).normalized();
  Eigen::Matrix3d r;
  r.col(0) = u;
  r.col(1) = u.unitOrthogonal();
  r.col(2) = u.cross(r.col(1));
  s.obstacles.push_back(
      Obstacle::box("plate", mid, Eigen::Vector3d(0.01, 0.03, 0.03), rotationToRpy(r)));
  t.world = std::make_shared<CollisionWorld>(s);
  return t;
}

Eigen::VectorXd lerp(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double s) {
  return a + s * (b - a);
}

// What one step of a walk did with and without the directional certificate.
struct PlaneStep {
  double fraction = 0.0;  // where the arm ended (both models agree)
  bool contact = false;
  bool by_planes = false;  // the planes proved the step free
};

// One step q -> to with the directional certificate (`with`) and without it (`without`), for the
// PlaneCertificate* tests: both give the same fraction and contact, and a step only the planes
// proved free is free at `samples` sub-postures, its clearance at most `tolerance` above the
// exact one. `step` labels the failures.
void stepWithAndWithoutPlanes(const CollisionWorld& world, const SceneContactModel& with,
                              ContactWorkspace& ws_with, const SceneContactModel& without,
                              ContactWorkspace& ws_without, CollisionWorkspace& cw,
                              const Eigen::VectorXd& q, const Eigen::VectorXd& to, int samples,
                              double tolerance, long step, PlaneStep& out) {
  const long planes_before = SceneContactModel::counters(ws_with).plane_certified;
  StepContact a, b;
  const double sa = with.step(ws_with, q, to, a);
  const double sb = without.step(ws_without, q, to, b);
  ASSERT_EQ(sa, sb) << step;
  ASSERT_EQ(a.contact, b.contact) << step;
  out.fraction = sa;
  out.contact = a.contact;
  out.by_planes = SceneContactModel::counters(ws_with).plane_certified > planes_before;
  if (!out.by_planes) return;
  ASSERT_EQ(sa, 1.0);
  for (int k = 1; k <= samples; ++k)
    ASSERT_FALSE(world.collides(lerp(q, to, static_cast<double>(k) / samples), cw)) << step;
  Eigen::VectorXd exact(world.clearanceCount());
  world.linkClearances(to, cw, kInf, true, exact);
  ASSERT_LE(a.clearance, exact.minCoeff() + tolerance) << step;
}

// One step from -> to, its fraction in `s`: whether the directional certificate alone proved it
// free from the cache as it was (no refresh), for the single-joint tests.
bool planesAloneProved(const SceneContactModel& model, ContactWorkspace& ws,
                       const Eigen::VectorXd& from, const Eigen::VectorXd& to, StepContact& info,
                       double& s) {
  const ContactCounters before = SceneContactModel::counters(ws);
  s = model.step(ws, from, to, info);
  const ContactCounters& after = SceneContactModel::counters(ws);
  return after.refreshes == before.refreshes && after.plane_certified > before.plane_certified;
}

TEST(SceneContactTest, ModeNamesRoundTrip) {
  for (ContactMode m : {ContactMode::kBlock, ContactMode::kPenalty, ContactMode::kGhost})
    EXPECT_EQ(parseContactMode(contactModeName(m)), m);
  try {
    parseContactMode("bounce");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'bounce'"));
    EXPECT_THAT(e.what(), HasSubstr("block, penalty, ghost"));
  }
}

TEST(SceneContactTest, DefaultOptionsAreValidAndBadOnesAreNamed) {
  std::string why;
  EXPECT_TRUE(ContactOptions{}.isValid(&why)) << why;
  ContactOptions o;
  o.sweep_resolution = 0.0;
  EXPECT_FALSE(o.isValid(&why));
  EXPECT_THAT(why, HasSubstr("sweep_resolution"));
  o = ContactOptions{};
  o.contact_tolerance = 0.01;
  EXPECT_FALSE(o.isValid(&why));
  EXPECT_THAT(why, HasSubstr("contact_tolerance"));
  // Every other checked field, each bad value named (NaN and infinity where a finite number is
  // asked), and the model refuses them with the same message.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<std::string, std::function<void(ContactOptions&)>>> bad{
      {"exact_band", [](ContactOptions& c) { c.exact_band = -0.001; }},
      {"exact_band", [&](ContactOptions& c) { c.exact_band = nan; }},
      {"refresh_steps", [](ContactOptions& c) { c.refresh_steps = 0.5; }},
      {"refresh_steps", [](ContactOptions& c) { c.refresh_steps = kInf; }},
      {"certify_margin", [](ContactOptions& c) { c.certify_margin = -1e-6; }},
      {"certify_margin", [](ContactOptions& c) { c.certify_margin = kInf; }},
      {"plane_max_entries", [](ContactOptions& c) { c.plane_max_entries = -1; }},
      {"refresh_ahead", [](ContactOptions& c) { c.refresh_ahead = -0.25; }},
      {"refresh_ahead", [&](ContactOptions& c) { c.refresh_ahead = nan; }},
      {"ahead_steps", [](ContactOptions& c) { c.ahead_steps = -1.0; }},
      {"ahead_steps", [](ContactOptions& c) { c.ahead_steps = kInf; }},
  };
  const auto paper = std::make_shared<CollisionWorld>(Scene::paperDefault());
  for (const auto& [field, spoil] : bad) {
    ContactOptions c;
    spoil(c);
    EXPECT_FALSE(c.isValid(&why)) << field;
    EXPECT_THAT(why, HasSubstr("ContactOptions." + field));
    try {
      SceneContactModel model(paper, c);
      ADD_FAILURE() << field << " accepted by the model";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr(field));
    }
  }
  // The edges of the valid ranges are valid: no band, one step, no margin, no planes, no refresh
  // ahead.
  ContactOptions edge;
  edge.exact_band = 0.0;
  edge.refresh_steps = 1.0;
  edge.certify_margin = 0.0;
  edge.plane_max_entries = 0;
  edge.refresh_ahead = 0.0;
  edge.ahead_steps = 0.0;
  EXPECT_TRUE(edge.isValid(&why)) << why;
  EXPECT_THROW(SceneContactModel(nullptr), std::invalid_argument);
  const auto world = std::make_shared<CollisionWorld>(Scene::paperDefault());
  EXPECT_TRUE(SceneContactModel(world).blocks());
  o = ContactOptions{};
  o.mode = ContactMode::kPenalty;
  EXPECT_FALSE(SceneContactModel(world, o).blocks());
}

TEST(SceneContactTest, TheTunnelCaseIsReal) {
  const TunnelCase t = tunnelCase();
  CollisionWorkspace ws(*t.world);
  EXPECT_FALSE(t.world->collides(t.q0, ws));
  EXPECT_FALSE(t.world->collides(t.q1, ws));
  EXPECT_TRUE(t.world->collides(lerp(t.q0, t.q1, 0.5), ws));
  const double hand_motion =
      (t.scene.arm.handPosition(t.q1) - t.scene.arm.handPosition(t.q0)).norm();
  EXPECT_NEAR(hand_motion, 0.03, 1e-3);
}

TEST(SceneContactTest, BlockStopsATunnellingStep) {
  const TunnelCase t = tunnelCase();
  const SceneContactModel model(t.world);
  auto ws = model.makeWorkspace();
  StepContact info;
  const double s = model.step(*ws, t.q0, t.q1, info);
  EXPECT_TRUE(info.contact);
  EXPECT_GT(s, 0.0);
  EXPECT_LT(s, 0.5);
  CollisionWorkspace cw(*t.world);
  const Eigen::VectorXd end = lerp(t.q0, t.q1, s);
  EXPECT_FALSE(t.world->collides(end, cw));
  // It stopped at the obstacle: within the contact tolerance of the first contact.
  const double bmax = 0.171 * std::abs(t.q1[3] - t.q0[3]);
  EXPECT_TRUE(t.world->collides(lerp(t.q0, t.q1, s + 1.01 * 1e-4 / bmax), cw));
  const double exact = t.world->distance(end, cw).distance;
  EXPECT_GE(exact, 0.0);
  EXPECT_LT(exact, 1e-4);
  EXPECT_NEAR(info.clearance, exact, 1e-12);
  EXPECT_EQ(info.penetration, 0.0);
}

TEST(SceneContactTest, PenaltyAndGhostReportATunnellingStep) {
  const TunnelCase t = tunnelCase();
  for (ContactMode mode : {ContactMode::kPenalty, ContactMode::kGhost}) {
    ContactOptions o;
    o.mode = mode;
    const SceneContactModel model(t.world, o);
    auto ws = model.makeWorkspace();
    StepContact info;
    EXPECT_EQ(model.step(*ws, t.q0, t.q1, info), 1.0);
    EXPECT_EQ(info.contact, mode == ContactMode::kPenalty) << contactModeName(mode);
    EXPECT_LE(info.clearance, 0.0) << contactModeName(mode);
    EXPECT_EQ(info.penetration, 0.0);  // the end posture itself is free
  }
  // Checking only the step's end (a sweep resolution coarser than the step) would miss it.
  ContactOptions coarse;
  coarse.mode = ContactMode::kPenalty;
  coarse.sweep_resolution = 0.1;
  const SceneContactModel blind(t.world, coarse);
  auto ws = blind.makeWorkspace();
  StepContact info;
  blind.step(*ws, t.q0, t.q1, info);
  EXPECT_FALSE(info.contact);
}

TEST(SceneContactTest, PenaltyReportsPenetrationAtTheEnd) {
  const TunnelCase t = tunnelCase();
  ContactOptions o;
  o.mode = ContactMode::kPenalty;
  const SceneContactModel model(t.world, o);
  auto ws = model.makeWorkspace();
  StepContact info;
  const Eigen::VectorXd inside = lerp(t.q0, t.q1, 0.5);
  EXPECT_EQ(model.step(*ws, t.q0, inside, info), 1.0);
  EXPECT_TRUE(info.contact);
  CollisionWorkspace cw(*t.world);
  const double d = t.world->distance(inside, cw).distance;
  ASSERT_LT(d, 0.0);
  EXPECT_NEAR(info.penetration, -d, 1e-9);
  EXPECT_NEAR(info.clearance, d, 1e-9);
}

TEST(SceneContactTest, BlockedArmRestsAgainstTheObstacleAndCanLeave) {
  const TunnelCase t = tunnelCase();
  const SceneContactModel model(t.world);
  auto ws = model.makeWorkspace();
  CollisionWorkspace cw(*t.world);
  Eigen::VectorXd pos = t.q0;
  const Eigen::VectorXd dq = (t.q1 - t.q0) / 30.0;  // 1 mm of hand motion per step
  int contacts = 0, zero_steps = 0;
  EXPECT_GT(model.clearance(*ws, pos), 0.0);
  for (int k = 0; k < 60; ++k) {
    const Eigen::VectorXd next = pos + dq;
    StepContact info;
    const double s = model.step(*ws, pos, next, info);
    ASSERT_GE(s, 0.0);
    ASSERT_LE(s, 1.0);
    if (s < 1.0)
      pos = pos + s * (next - pos);  // as ModulatedDs::run does
    else
      pos = next;
    ASSERT_FALSE(t.world->collides(pos, cw)) << k;
    contacts += info.contact;
    zero_steps += s == 0.0;
    const double exact = t.world->distance(pos, cw).distance;
    if (info.clearance < model.options().exact_band) {
      ASSERT_NEAR(info.clearance, exact, 1e-9) << k;
    } else {
      ASSERT_LE(info.clearance, exact + 1e-9) << k;
    }
  }
  // The arm reached the plate after about 4 mm of hand motion and stayed there: at the first
  // contact along the path (found by brute force, 3 um of hand motion apart), within the
  // contact tolerance (0.1 mm of 30 mm).
  EXPECT_GT(contacts, 50);
  EXPECT_GT(zero_steps, 50);
  EXPECT_LT(t.world->distance(pos, cw).distance, 1e-4);
  double first = 1.0;
  for (int k = 1; k <= 10000; ++k) {
    if (t.world->collides(lerp(t.q0, t.q1, k / 10000.0), cw)) {
      first = k / 10000.0;
      break;
    }
  }
  const double reached = (pos[3] - t.q0[3]) / (t.q1[3] - t.q0[3]);
  EXPECT_LE(reached, first);
  EXPECT_GE(reached, first - 1e-4 / 0.03 - 1e-4);
  // Moving back away from the plate is free.
  StepContact info;
  EXPECT_EQ(model.step(*ws, pos, pos - dq, info), 1.0);
  EXPECT_FALSE(info.contact);
  EXPECT_GT(SceneContactModel::counters(*ws).cuts, 50);
}

// The paper scene with clutter around the arm, for the randomised checks.
std::shared_ptr<const CollisionWorld> clutteredWorld() {
  Scene s = Scene::paperDefault();
  Rng rng(21);
  for (int k = 0; k < 12; ++k) {
    const Eigen::Vector3d c(rng.uniform(-0.1, 0.3), rng.uniform(-0.3, 0.1),
                            rng.uniform(-0.3, 0.05));
    const std::string name = "o" + std::to_string(k);
    if (k % 2 == 0) {
      s.obstacles.push_back(Obstacle::box(name, c, Eigen::Vector3d(0.01, 0.12, 0.1),
                                          Eigen::Vector3d(0.3 * k, 0.2, -0.1 * k)));
    } else {
      s.obstacles.push_back(Obstacle::sphere(name, c, 0.04));
    }
  }
  return std::make_shared<CollisionWorld>(s.arm, s.geometry, s.allObstacles());
}

Eigen::VectorXd randomPosture(const ArmModel& arm, Rng& rng) {
  Eigen::VectorXd q(arm.dof());
  for (int j = 0; j < arm.dof(); ++j)
    q[j] = rng.uniform(arm.limits().lower[j], arm.limits().upper[j]);
  return q;
}

TEST(SceneContactTest, BlockAgreesWithABruteForceSweep) {
  const auto world = clutteredWorld();
  const SceneContactModel model(world);
  CollisionWorkspace cw(*world);
  const Eigen::MatrixXd& lever = world->leverArms();
  Rng rng(17);
  int steps = 0, cut = 0, agree = 0, missed = 0;
  while (steps < 300) {
    const Eigen::VectorXd q0 = randomPosture(world->arm(), rng);
    if (world->collides(q0, cw)) continue;
    Eigen::VectorXd q1 = q0;
    for (int j = 0; j < q1.size(); ++j) q1[j] += rng.uniform(-0.3, 0.3);
    ++steps;
    auto ws = model.makeWorkspace();  // a fresh cache, as if mid-rollout with no history
    StepContact info;
    const double s = model.step(*ws, q0, q1, info);
    const Eigen::VectorXd end = lerp(q0, q1, s);
    ASSERT_FALSE(world->collides(end, cw)) << steps;  // never ends inside
    ASSERT_EQ(info.contact, s < 1.0);
    // Brute force: 0.2 mm of point motion between samples.
    const double bmax = (lever * (q1 - q0).cwiseAbs()).maxCoeff();
    const int n = static_cast<int>(std::ceil(bmax / 2e-4));
    double first = -1.0;
    for (int k = 1; k <= n && first < 0; ++k)
      if (world->collides(lerp(q0, q1, static_cast<double>(k) / n), cw)) first = double(k) / n;
    if (first < 0) {
      missed += s < 1.0;  // a contact the brute force did not see
      continue;
    }
    ++cut;
    // The block lies within the contact tolerance (plus the brute force's own step) before it.
    if (s <= first + 1e-12 && s >= first - (1e-4 + 2e-4) / bmax) ++agree;
  }
  EXPECT_GT(cut, 40);
  EXPECT_EQ(missed, 0);
  // Grazing contacts thinner than the sweep resolution may pass unnoticed; all else agrees.
  EXPECT_GE(agree, cut * 95 / 100);
}

TEST(SceneContactTest, ClearanceIsExactInTheBandAndALowerBoundAbove) {
  const auto world = clutteredWorld();
  CollisionWorkspace cw(*world);
  const JointLimits& lim = world->arm().limits();
  for (ContactMode mode : {ContactMode::kBlock, ContactMode::kPenalty, ContactMode::kGhost}) {
    ContactOptions o;
    o.mode = mode;
    o.exact_band = 0.01;
    const SceneContactModel model(world, o);
    auto ws = model.makeWorkspace();
    Rng rng(23);
    Eigen::VectorXd pos = randomPosture(world->arm(), rng);
    while (world->collides(pos, cw)) pos = randomPosture(world->arm(), rng);
    model.clearance(*ws, pos);
    Eigen::VectorXd goal = randomPosture(world->arm(), rng);
    int exact_count = 0, contacts = 0;
    for (int k = 0; k < 3000; ++k) {
      // Walk toward a random goal, 0.03 rad per step, a new goal every 60 steps.
      if (k % 60 == 0) goal = randomPosture(world->arm(), rng);
      const Eigen::VectorXd d = goal - pos;
      const Eigen::VectorXd next =
          (pos + 0.03 * d / std::max(d.norm(), 1e-9)).cwiseMax(lim.lower).cwiseMin(lim.upper);
      StepContact info;
      const double s = model.step(*ws, pos, next, info);
      pos = s < 1.0 ? Eigen::VectorXd(pos + s * (next - pos)) : next;
      contacts += info.contact;
      const double exact = world->distance(pos, cw).distance;
      if (info.clearance < o.exact_band) {
        ++exact_count;
        // (A pass-through reports the clearance inside instead, see scene_contact.hpp.)
        const bool passed_through =
            mode != ContactMode::kBlock && info.clearance <= 0.0 && exact > 0.0;
        if (!passed_through) {
          ASSERT_NEAR(info.clearance, exact, 1e-9) << contactModeName(mode) << " " << k;
        }
      } else {
        ASSERT_LE(info.clearance, exact + 1e-9) << contactModeName(mode) << " " << k;
      }
    }
    EXPECT_GT(exact_count, 100) << contactModeName(mode);
    if (mode != ContactMode::kGhost) {
      EXPECT_GT(contacts, 50) << contactModeName(mode);
    }
  }
}

TEST(SceneContactTest, FreeSpaceStepsNeedNoQueryAndAllocateNothing) {
  const Scene s = Scene::paperDefault();
  const auto world = std::make_shared<CollisionWorld>(s);
  const SceneContactModel model(world);
  auto ws = model.makeWorkspace();
  // Small steps of the upper start's posture, well above the plate and the box.
  Eigen::VectorXd pos = s.task.startPostures(s.arm).back(), next = pos;
  model.clearance(*ws, pos);
  Rng rng(29);
  std::vector<Eigen::VectorXd> steps;
  for (int k = 0; k < 200; ++k) {
    Eigen::VectorXd d(4);
    for (int j = 0; j < 4; ++j) d[j] = rng.uniform(-0.004, 0.004);
    steps.push_back(d);
  }
  const long narrow0 = SceneContactModel::narrowPhaseCalls(*ws);
  const long before = test::allocationCount();
  StepContact info;
  for (const auto& d : steps) {
    next = pos + d;
    model.step(*ws, pos, next, info);
    pos = next;
  }
  const long allocated = test::allocationCount() - before;
  EXPECT_EQ(allocated, 0);
  EXPECT_EQ(SceneContactModel::narrowPhaseCalls(*ws), narrow0);
  const ContactCounters& c = SceneContactModel::counters(*ws);
  EXPECT_EQ(c.steps, 200);
  EXPECT_GT(c.certified, 150);
}

TEST(SceneContactTest, WorkspaceOfAnotherWorldIsRejected) {
  const auto a = std::make_shared<CollisionWorld>(Scene::paperDefault());
  const auto b = std::make_shared<CollisionWorld>(Scene::paperDefault());
  const SceneContactModel ma(a), mb(b);
  auto ws = mb.makeWorkspace();
  StepContact info;
  const Eigen::VectorXd q = Scene::paperDefault().task.rest;
  EXPECT_THROW(ma.step(*ws, q, q, info), std::invalid_argument);
}

// Whole DS rollouts (no modulation) from the paper's 23 starts, with the DS holding the arm
// at the first contact (its default) or pushing on against the obstacle.
TEST(SceneContactTest, DsRolloutsInThePaperSceneNeverEnterAnObstacle) {
  const Scene scene = Scene::paperDefault();
  const auto world = std::make_shared<CollisionWorld>(scene);
  const Eigen::VectorXd goal = scene.task.goalPosture(scene.arm);
  CollisionWorkspace cw(*world);
  ContactOptions ghost_options;
  ghost_options.mode = ContactMode::kGhost;
  const SceneContactModel block(world), ghost(world, ghost_options);
  for (bool stop : {true, false}) {
    DsOptions dso;
    dso.stop_at_contact = stop;
    const ModulatedDs ds(dso, scene.arm.limits(), 3.0);
    const Eigen::MatrixXd profile = Eigen::MatrixXd::Zero(4, ds.steps());
    auto bws = block.makeWorkspace();
    auto gws = ghost.makeWorkspace();
    DsWorkspace a(4, ds.steps()), b(4, ds.steps());
    int blocked = 0;
    for (const auto& start : scene.task.startPostures(scene.arm)) {
      const DsRunStats sb = ds.run(profile, start, goal, a, &block, bws.get());
      const DsRunStats sg = ds.run(profile, start, goal, b, &ghost, gws.get());
      double true_min = kInf;
      for (int k = 0; k <= ds.steps(); ++k) {
        ASSERT_FALSE(world->collides(a.traj.q.col(k), cw)) << k;
        true_min = std::min(true_min, world->distance(a.traj.q.col(k), cw).distance);
      }
      EXPECT_LE(sb.min_clearance, true_min + 1e-9);
      EXPECT_GE(sb.min_clearance, 0.0);
      if (!sb.contact) {
        // Nothing blocked: the same rollout as passing through (bit for bit), and no contact.
        EXPECT_EQ(a.traj.q, b.traj.q);
        EXPECT_GE(sg.min_clearance, 0.0);
      } else {
        ++blocked;
        EXPECT_LT(sg.min_clearance, 0.0);   // the ghost arm went through
        EXPECT_LT(sb.min_clearance, 1e-4);  // exact where the block stopped the arm
      }
    }
    // Most steps that are not pushing against an obstacle need no query.
    const ContactCounters& c = SceneContactModel::counters(*bws);
    EXPECT_GT(c.certified, (c.steps - c.cuts) * 3 / 4);
    std::cout << "[ info ] stop_at_contact " << stop << ": " << blocked
              << " of 23 starts blocked; certified " << c.certified << " of " << c.steps
              << " steps, refreshes " << c.refreshes << ", samples " << c.samples << ", cuts "
              << c.cuts << ", FCL calls " << SceneContactModel::narrowPhaseCalls(*bws) << "\n";
  }
}

// The same rollouts with culling off, or with FCL deciding every pair, or on other threads.
// The directional certificate (ContactOptions::plane_certificate) changes no answer: walks
// from every start of the paper scene (with a sphere and a capsule added) toward the goal, with
// noise, step for step with it on and off give the same fractions and contacts. The steps only
// the planes proved free are free on a fine grid, their clearance is a lower bound of the
// exact one, and with the planes fewer steps need a refresh (here most steps push against an
// obstacle, where neither certificate helps).
TEST(SceneContactTest, PlaneCertificateChangesNoAnswer) {
  Scene scene = Scene::paperDefault();
  scene.obstacles.push_back(Obstacle::sphere("ball", Eigen::Vector3d(0.16, -0.12, -0.1), 0.02));
  scene.obstacles.push_back(Obstacle::capsule("rod", Eigen::Vector3d(0.12, -0.16, -0.05), 0.01,
                                              0.12, Eigen::Vector3d(0.0, 1.3, 0.4)));
  const auto world = std::make_shared<CollisionWorld>(scene);
  ASSERT_LT(world->obstacleCount(), CollisionWorldOptions{}.broad_phase_min_obstacles);
  ContactOptions off;
  off.plane_certificate = false;
  const SceneContactModel with(world), without(world, off);
  auto ws_with = with.makeWorkspace(), ws_without = without.makeWorkspace();
  CollisionWorkspace cw(*world);
  const JointLimits& lim = scene.arm.limits();
  const Eigen::VectorXd goal = scene.task.goalPosture(scene.arm);
  Rng rng(5);
  long steps = 0, cuts = 0, by_planes = 0;
  for (const Eigen::VectorXd& start : scene.task.startPostures(scene.arm)) {
    for (int walk = 0; walk < 2; ++walk) {
      Eigen::VectorXd q = start;
      ASSERT_EQ(with.clearance(*ws_with, q), without.clearance(*ws_without, q));
      for (int t = 0; t < 120; ++t) {
        Eigen::VectorXd to = q + 0.04 * (goal - q);
        for (int j = 0; j < to.size(); ++j)
          to[j] = std::clamp(to[j] + 0.01 * rng.normal(), lim.lower[j], lim.upper[j]);
        PlaneStep st;
        ASSERT_NO_FATAL_FAILURE(stepWithAndWithoutPlanes(
            *world, with, *ws_with, without, *ws_without, cw, q, to, 8, 1e-6, steps, st));
        ++steps;
        cuts += st.contact;
        by_planes += st.by_planes;
        q = lerp(q, to, st.fraction);
      }
    }
  }
  const ContactCounters& c_with = SceneContactModel::counters(*ws_with);
  const ContactCounters& c_without = SceneContactModel::counters(*ws_without);
  EXPECT_GT(cuts, 50);
  EXPECT_GT(by_planes, steps / 10);
  EXPECT_EQ(c_without.plane_certified, 0);
  EXPECT_LT(c_with.refreshes, c_without.refreshes * 9 / 10);
  std::cout << steps << " steps, " << cuts << " cut, " << by_planes
            << " proved free by the planes; refreshes " << c_with.refreshes << " against "
            << c_without.refreshes << "\n";
}

// The directional certificate's remainder (Stepper::planeCheck) is derived for revolute joints
// and claims a prismatic joint only adds slack; it is also meant for any joint origins. The test
// arm with a prismatic slide and rotated origins (test::sliderArmWorld) walks at random among
// its obstacles: with the planes and without, step for step, the same fractions and contacts,
// and every step the planes proved free is free on a grid of 16 sub-postures with its clearance
// a lower bound of the exact one.
TEST(SceneContactTest, PlaneCertificateHoldsWithAPrismaticJointAndRotatedOrigins) {
  const auto world = test::sliderArmWorld();
  const ArmModel& arm = world->arm();
  ASSERT_LE(world->clearanceCount(), ContactOptions{}.plane_max_entries);
  ASSERT_LT(world->obstacleCount(), CollisionWorldOptions{}.broad_phase_min_obstacles);
  ContactOptions off;
  off.plane_certificate = false;
  const SceneContactModel with(world), without(world, off);
  auto ws_with = with.makeWorkspace(), ws_without = without.makeWorkspace();
  CollisionWorkspace cw(*world);
  const JointLimits& lim = arm.limits();
  auto uniform = [&](Rng& rng) {
    Eigen::VectorXd q(4);
    for (int j = 0; j < 4; ++j) q[j] = rng.uniform(lim.lower[j], lim.upper[j]);
    return q;
  };
  Rng rng(23);
  long steps = 0, cuts = 0, by_planes = 0, slid = 0;
  for (int walk = 0; walk < 60; ++walk) {
    Eigen::VectorXd q = uniform(rng);
    while (world->collides(q, cw)) q = uniform(rng);
    const Eigen::VectorXd goal = uniform(rng);
    ASSERT_EQ(with.clearance(*ws_with, q), without.clearance(*ws_without, q));
    for (int t = 0; t < 60; ++t) {
      Eigen::VectorXd to = q + 0.05 * (goal - q);
      for (int j = 0; j < 4; ++j)
        to[j] =
            std::clamp(to[j] + (j == 2 ? 0.004 : 0.02) * rng.normal(), lim.lower[j], lim.upper[j]);
      PlaneStep st;
      ASSERT_NO_FATAL_FAILURE(stepWithAndWithoutPlanes(*world, with, *ws_with, without, *ws_without,
                                                       cw, q, to, 16, 1e-9, steps, st));
      ++steps;
      cuts += st.contact;
      by_planes += st.by_planes;
      slid += st.by_planes && std::abs(to[2] - q[2]) > 1e-3;
      q = lerp(q, to, st.fraction);
    }
  }
  const ContactCounters& c_with = SceneContactModel::counters(*ws_with);
  EXPECT_GT(cuts, 20);
  EXPECT_GT(by_planes, 200);
  EXPECT_GT(slid, 100);  // (steps that moved the slide by over 1 mm)
  EXPECT_LT(c_with.refreshes, SceneContactModel::counters(*ws_without).refreshes);
  std::cout << steps << " steps, " << cuts << " cut, " << by_planes
            << " proved free by the planes (" << slid << " of them sliding); refreshes "
            << c_with.refreshes << " against " << SceneContactModel::counters(*ws_without).refreshes
            << "\n";
}

// The directional certificate's remainder past first order: with one joint moving, the lever
// bound's cross term (quad) is zero, and only sum_j L(i, j) a_j^2 / 2 covers the link's turn
// away from its first-order path (the end moves on a circle, not on its
// tangent). From planes made at q0 (a full refresh there), single-joint steps of 0.1-0.4 rad
// that only the planes prove free must be free on a fine grid and report a clearance at most
// the exact one at their end; so must the step back half way, whose largest move from q0 is at
// its start (the remainder is taken at a_max, not at the end's move).
TEST(SceneContactTest, PlaneCertificateCoversTheTurnOfASingleJoint) {
  for (const bool slider : {false, true}) {
    const auto world = slider ? test::sliderArmWorld()
                              : std::make_shared<const CollisionWorld>(Scene::paperDefault());
    const ArmModel& arm = world->arm();
    const SceneContactModel model(world);
    auto ws = model.makeWorkspace();
    CollisionWorkspace cw(*world);
    const JointLimits& lim = arm.limits();
    const int n = arm.dof();
    Eigen::VectorXd exact(world->clearanceCount());
    Rng rng(31);
    long tried = 0, by_planes = 0, back_by_planes = 0;
    double tightest = kInf;  // the smallest exact clearance less the reported one
    // A step only the planes proved free: free on a grid, its clearance a lower bound.
    auto checkFree = [&](const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                         const StepContact& info, const char* what) {
      for (int k = 1; k <= 32; ++k)
        ASSERT_FALSE(world->collides(lerp(from, to, k / 32.0), cw)) << what;
      world->linkClearances(to, cw, kInf, true, exact);
      ASSERT_LE(info.clearance, exact.minCoeff() + 1e-9)
          << (slider ? "slider " : "hoap3 ") << what << ": " << from.transpose() << " -> "
          << to.transpose();
      tightest = std::min(tightest, exact.minCoeff() - info.clearance);
    };
    for (int trial = 0; trial < 3000; ++trial) {
      Eigen::VectorXd q0(n);
      for (int j = 0; j < n; ++j) q0[j] = rng.uniform(lim.lower[j], lim.upper[j]);
      world->linkClearances(q0, cw, kInf, true, exact);
      if (!(exact.minCoeff() > 0.003 && exact.minCoeff() < 0.06)) continue;
      for (int j = 0; j < n; ++j) {
        for (const double theta : {-0.4, -0.2, -0.1, 0.1, 0.2, 0.4}) {
          Eigen::VectorXd to = q0;
          to[j] = std::clamp(q0[j] + theta, lim.lower[j], lim.upper[j]);
          model.clearance(*ws, q0);
          StepContact info;
          double s = 0.0;
          ++tried;
          if (!planesAloneProved(model, *ws, q0, to, info, s)) continue;
          ++by_planes;
          ASSERT_EQ(s, 1.0);
          ASSERT_NO_FATAL_FAILURE(checkFree(q0, to, info, "out"));
          // Back half way, from the same cache (no refresh since q0).
          Eigen::VectorXd back = q0;
          back[j] = 0.5 * (q0[j] + to[j]);
          StepContact back_info;
          double sb = 0.0;
          if (!planesAloneProved(model, *ws, to, back, back_info, sb)) continue;
          ++back_by_planes;
          ASSERT_EQ(sb, 1.0);
          ASSERT_NO_FATAL_FAILURE(checkFree(to, back, back_info, "back"));
        }
      }
    }
    EXPECT_GT(by_planes, 100) << slider;
    EXPECT_GT(back_by_planes, 100) << slider;
    EXPECT_GE(tightest, 0.0);
    std::cout << (slider ? "slider arm" : "HOAP-3") << ": " << tried << " single-joint steps, "
              << by_planes << " proved free by the planes, " << back_by_planes
              << " of their steps back too; least slack " << tightest << " m\n";
  }
}

// The remainder of the directional certificate is tight, so a test can catch one too small.
// A pendulum (one revolute joint about z) carries k spheres (radius 2 cm) at 30-33.5 cm from
// the axis, each facing a wide box inside its circle: turning the joint moves each sphere along
// the box's face to first order (its slope is 0), and only the turn's (1 - cos) part brings it
// closer, by d (1 - cos theta), which the remainder bounds by L theta^2 / 2 (L the lever arm,
// the sphere's distance from the joint's origin: a little over d). From
// planes made at q = 0, steps of 0.05-0.5 rad that the planes prove free must be free on a fine
// grid and report at most the exact clearance (and so must the step back half way). The grid
// of clearances includes steps that collide although a remainder half as large would prove
// them free. And a step from inside the box to near q = 0 reports the contact: its remainder is
// taken at the step's largest move from the cache posture (at its start), not at its end's.
// With one sphere the step runs the per-entry tail and, with eight, the eight-entry SIMD block;
// either way the generic step (stepWith<0>: a one-joint arm).
TEST(SceneContactTest, PlaneRemainderIsTightForATurnTowardAnObstacle) {
  const double radius = 0.02;
  for (const int spheres : {1, 8}) {
    long certified = 0, back_certified = 0, unsound_if_halved = 0, inside = 0;
    double tightest = kInf;  // the smallest exact clearance less the reported one
    for (int mm = 2; mm <= 30; ++mm) {
      const double c0 = 0.001 * mm;  // the nearest (innermost) sphere's clearance at q = 0 [m]
      JointSpec yaw;
      yaw.name = "yaw";
      ArmModel arm("pendulum", {yaw}, Eigen::Vector3d(0.3, 0, 0));
      ArmGeometry geometry;
      for (int k = 0; k < spheres; ++k)
        geometry.links.push_back(
            LinkShape::sphere("s" + std::to_string(k), 0,
                              Eigen::Vector3d(0.3 + 0.005 * k, 0, 0.02 * k - 0.07), radius));
      const double face = 0.3 - radius - c0;  // the box's face toward the spheres, x = face
      std::vector<Obstacle> obstacles{Obstacle::box("wall", Eigen::Vector3d(face - 0.05, 0, 0),
                                                    Eigen::Vector3d(0.1, 0.8, 0.4))};
      const auto world = std::make_shared<const CollisionWorld>(std::move(arm), std::move(geometry),
                                                                std::move(obstacles));
      ASSERT_EQ(world->clearanceCount(), spheres);
      const SceneContactModel model(world);
      auto ws = model.makeWorkspace();
      CollisionWorkspace cw(*world);
      Eigen::VectorXd exact(world->clearanceCount());
      const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(1);
      auto checkFree = [&](const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                           const StepContact& info) {
        for (int k = 1; k <= 64; ++k) ASSERT_FALSE(world->collides(lerp(from, to, k / 64.0), cw));
        world->linkClearances(to, cw, kInf, true, exact);
        ASSERT_LE(info.clearance, exact.minCoeff() + 1e-12)
            << spheres << " spheres, c0 " << c0 << ": " << from[0] << " -> " << to[0];
        tightest = std::min(tightest, exact.minCoeff() - info.clearance);
      };
      for (int step = -10; step <= 10; ++step) {
        if (step == 0) continue;
        const Eigen::VectorXd to = Eigen::VectorXd::Constant(1, 0.05 * step);
        // Whether half the remainder would prove the step free, and whether it collides.
        world->linkClearances(q0, cw, kInf, true, exact);
        bool half_passes = true;
        for (int k = 0; k < spheres; ++k)
          half_passes = half_passes && exact[k] - world->leverArms()(k, 0) * to[0] * to[0] / 4.0 >
                                           ContactOptions{}.certify_margin;
        if (half_passes && world->collides(to, cw)) ++unsound_if_halved;
        model.clearance(*ws, q0);
        StepContact info;
        double s = 0.0;
        if (!planesAloneProved(model, *ws, q0, to, info, s)) continue;
        ++certified;
        ASSERT_EQ(s, 1.0);
        ASSERT_NO_FATAL_FAILURE(checkFree(q0, to, info));
        const Eigen::VectorXd back = Eigen::VectorXd::Constant(1, 0.5 * to[0]);
        StepContact back_info;
        double sb = 0.0;
        if (!planesAloneProved(model, *ws, to, back, back_info, sb)) continue;
        ++back_certified;
        ASSERT_EQ(sb, 1.0);
        ASSERT_NO_FATAL_FAILURE(checkFree(to, back, back_info));
      }
      // A step that starts inside the box and ends near the cache posture: its largest move from
      // the cache is at its start, where the remainder is taken, so no certificate holds and the
      // step reports the contact (block: a start in collision).
      for (int step = -10; step <= 10; ++step) {
        const Eigen::VectorXd from = Eigen::VectorXd::Constant(1, 0.05 * step);
        if (!world->collides(from, cw)) continue;
        const Eigen::VectorXd to = Eigen::VectorXd::Constant(1, 0.1 * from[0]);
        model.clearance(*ws, q0);
        StepContact info;
        model.step(*ws, from, to, info);
        ++inside;
        ASSERT_TRUE(info.contact) << spheres << " spheres, c0 " << c0 << ": " << from[0];
      }
    }
    EXPECT_GT(inside, 50) << spheres;
    EXPECT_GT(certified, 100) << spheres;
    EXPECT_GT(back_certified, 100) << spheres;
    EXPECT_GT(unsound_if_halved, 10) << spheres;
    EXPECT_GE(tightest, 0.0);
    EXPECT_LT(tightest, 1e-4) << spheres;  // (the bound is nearly exact here)
    std::cout << spheres << " sphere(s): " << certified << " steps proved free by the planes, "
              << back_certified << " of their steps back too, " << unsound_if_halved
              << " colliding steps half the remainder would prove free; least slack " << tightest
              << " m\n";
  }
}

// The refresh ahead of the arm (ContactOptions::refresh_ahead) changes no answer: the learned
// model's rollouts from every start of the paper scene and of the Panda's, plain and noisy, are
// the same bit for bit with it off, at the default and far ahead (and the lower the start, the
// more of them the obstacle stops). Stepping along the rollouts again, every step that a cache
// made ahead proved free is free on a fine grid, with its clearance a lower bound of the exact one.
TEST(SceneContactTest, RefreshAheadChangesNoAnswer) {
  const Scene hoap = Scene::paperDefault(), panda = Scene::builtin("panda");
  // The HOAP-3 with and without the directional certificate; the Panda's 41 entries have none.
  for (const auto& config : {std::pair{hoap, true}, {hoap, false}, {panda, true}}) {
    // (Not a structured binding: the lambdas below capture them, which C++17 does not allow.)
    const Scene& scene = config.first;
    const bool planes = config.second;
    const auto world = std::make_shared<const CollisionWorld>(scene);
    const VelocityModel model = learnDefaultModel(scene.arm, scene.task);
    ContactOptions on;
    on.plane_certificate = planes;
    ContactOptions off = on, far = on;
    off.refresh_ahead = 0.0;
    far.refresh_ahead = 1.0;
    far.ahead_steps = 16.0;
    const auto reference = std::make_shared<const SceneContactModel>(world, off);
    const auto ahead = std::make_shared<const SceneContactModel>(world, on);
    const auto further = std::make_shared<const SceneContactModel>(world, far);
    CollisionWorkspace cw(*world);
    Eigen::VectorXd exact(world->clearanceCount());
    Rng rng(17);
    long steps = 0, collided = 0, checked = 0, ahead_refreshes = 0, default_ahead = 0;
    for (int start = 0; start < scene.task.startCount(); ++start) {
      auto problemWith = [&](std::shared_ptr<const SceneContactModel> contact) {
        return std::make_unique<Problem>(
            std::make_shared<const ArmModel>(scene.arm), model, ProblemOptions::paper(),
            scene.task.startPostures(scene.arm)[start], scene.task.goalPosture(scene.arm), contact);
      };
      const auto pr = problemWith(reference), pa = problemWith(ahead), pf = problemWith(further);
      auto wr = pr->makeWorkspace(), wa = pa->makeWorkspace(), wf = pf->makeWorkspace();
      Eigen::MatrixXd noise(pr->dim(), pr->steps());
      for (int i = 0; i < noise.size(); ++i) noise.data()[i] = 0.05 * rng.normal();
      for (const bool noisy : {false, true}) {
        auto run = [&](const Problem& p, ProblemWorkspace& w) -> const Rollout& {
          return noisy ? p.evaluate(p.initialParameters(), noise, w)
                       : p.evaluate(p.initialParameters(), w);
        };
        const Rollout& r = run(*pr, *wr);
        for (const Rollout* other : {&run(*pa, *wa), &run(*pf, *wf)}) {
          ASSERT_TRUE(other->traj.q == r.traj.q) << scene.arm_name << " start " << start + 1;
          ASSERT_EQ(other->collided, r.collided);
          ASSERT_EQ(other->contact_steps, r.contact_steps);
          ASSERT_EQ(other->reward.total, r.reward.total);
        }
        collided += r.collided;
        // Along the rollout again, step by step, with the far-ahead model.
        auto ws = further->makeWorkspace();
        further->clearance(*ws, r.traj.q.col(0));
        for (int k = 0; k < r.steps; ++k) {
          const auto from = r.traj.q.col(k), to = r.traj.q.col(k + 1);
          const ContactCounters before = SceneContactModel::counters(*ws);
          StepContact info;
          further->step(*ws, from, to, info);
          const ContactCounters& now = SceneContactModel::counters(*ws);
          ++steps;
          if (now.ahead_refreshes == before.ahead_refreshes) continue;
          ++ahead_refreshes;
          // Proved free by the cache made ahead: that refresh alone, no samples.
          if (now.refreshes != before.refreshes + 1 || now.samples != before.samples) continue;
          ++checked;
          for (int s = 1; s <= 8; ++s)
            ASSERT_FALSE(world->collides(lerp(from, to, s / 8.0), cw)) << k;
          world->linkClearances(to, cw, kInf, true, exact);
          ASSERT_LE(info.clearance, exact.minCoeff() + 1e-6) << k;
        }
      }
      default_ahead += SceneContactModel::counters(*wa->contact).ahead_refreshes;
    }
    EXPECT_GT(collided, 10) << scene.arm_name;
    // With the directional certificate as without it.
    EXPECT_GT(checked, 15) << scene.arm_name << (planes ? "" : " (no planes)");
    EXPECT_GT(default_ahead, 15) << scene.arm_name << (planes ? "" : " (no planes)");
    std::cout << scene.arm_name << (planes ? "" : " (no planes)") << ": " << steps
              << " steps stepped again, " << ahead_refreshes << " refreshes ahead, " << checked
              << " steps they proved free checked on a grid; " << collided << " of "
              << 2 * scene.task.startCount() << " rollouts stopped\n";
  }
}

TEST(SceneContactTest, OptionsAndThreadsDoNotChangeRollouts) {
  const Scene scene = Scene::paperDefault();
  const auto world = std::make_shared<CollisionWorld>(scene);
  const Eigen::VectorXd goal = scene.task.goalPosture(scene.arm);
  const auto starts = scene.task.startPostures(scene.arm);
  DsOptions dso;
  dso.stop_at_contact = false;
  const ModulatedDs ds(dso, scene.arm.limits(), 3.0);
  const Eigen::MatrixXd profile = Eigen::MatrixXd::Zero(4, ds.steps());
  auto run = [&](const SceneContactModel& model, std::vector<Eigen::MatrixXd>& out) {
    auto ws = model.makeWorkspace();
    DsWorkspace dw(4, ds.steps());
    for (const auto& s : starts) {
      ds.run(profile, s, goal, dw, &model, ws.get());
      out.push_back(dw.traj.q);
    }
  };
  const SceneContactModel reference(world);
  std::vector<Eigen::MatrixXd> ref;
  run(reference, ref);
  ContactOptions no_cull, fcl_only, no_ahead;
  no_cull.cull = false;
  fcl_only.closed_form = false;
  no_ahead.refresh_ahead = 0.0;
  for (const ContactOptions& o : {no_cull, fcl_only, no_ahead}) {
    std::vector<Eigen::MatrixXd> other;
    run(SceneContactModel(world, o), other);
    ASSERT_EQ(other.size(), ref.size());
    for (size_t i = 0; i < ref.size(); ++i)
      EXPECT_LT((other[i] - ref[i]).cwiseAbs().maxCoeff(), 1e-9) << "start " << i + 1;
  }
  constexpr int kThreads = 3;
  std::vector<std::vector<Eigen::MatrixXd>> par(kThreads);
  std::vector<std::thread> threads;
  for (int k = 0; k < kThreads; ++k) threads.emplace_back([&, k] { run(reference, par[k]); });
  for (auto& t : threads) t.join();
  for (int k = 0; k < kThreads; ++k) EXPECT_EQ(par[k], ref);
}

}  // namespace
}  // namespace imitate

namespace imitate {
namespace {

// The posture and motion queries planners and constraint methods use answer exactly as the
// world does, and the lever-arm bound is the matrix formula of CollisionWorld::leverArms.
TEST(SceneContactModel, PostureAndMotionQueriesAgreeWithTheWorld) {
  const Scene scene = Scene::paperDefault();
  const auto world = std::make_shared<const CollisionWorld>(scene);
  const SceneContactModel model(world);
  auto ws = model.makeWorkspace();
  auto cw = world->makeWorkspace();
  ASSERT_EQ(model.linkCount(), world->linkCount());
  Rng rng(11);
  const JointLimits& lim = scene.arm.limits();
  Eigen::VectorXd a(model.linkCount()), b(model.linkCount());
  int colliding = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    Eigen::VectorXd q(4), r(4);
    for (int j = 0; j < 4; ++j) {
      q[j] = lim.lower[j] + rng.uniform() * (lim.upper[j] - lim.lower[j]);
      r[j] = lim.lower[j] + rng.uniform() * (lim.upper[j] - lim.lower[j]);
    }
    const bool hit = model.collides(*ws, q);
    EXPECT_EQ(hit, world->collides(q, cw)) << trial;
    colliding += hit;
    model.linkClearances(*ws, q, 0.05, true, a);
    world->linkClearances(q, cw, 0.05, true, b);
    EXPECT_EQ(a, b) << trial;
    const double expected = (world->leverArms() * (r - q).cwiseAbs()).maxCoeff();
    EXPECT_NEAR(model.displacementBound(q, r), expected, 1e-12 * (1.0 + expected)) << trial;
    EXPECT_EQ(model.displacementBound(q, r), model.displacementBound(r, q)) << trial;
  }
  EXPECT_GT(colliding, 5);  // about 1.3% of the joint range collides
  EXPECT_LT(colliding, 990);
}

TEST(SceneContactModel, MotionFreeCatchesTheThinPlateASweepWouldTunnel) {
  const TunnelCase t = tunnelCase();
  const SceneContactModel model(t.world);
  auto ws = model.makeWorkspace();
  Eigen::VectorXd scratch(4);
  ASSERT_FALSE(model.collides(*ws, t.q0));
  ASSERT_FALSE(model.collides(*ws, t.q1));
  EXPECT_FALSE(model.motionFree(*ws, t.q0, t.q1, 0.005, scratch));
  // Away from the plate (the reverse elbow move) the motion is free.
  Eigen::VectorXd q2 = t.q0;
  q2[3] += 0.03 / 0.171;
  EXPECT_TRUE(model.motionFree(*ws, t.q0, q2, 0.005, scratch));
}

}  // namespace
}  // namespace imitate
