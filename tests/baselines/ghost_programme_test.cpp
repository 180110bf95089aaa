// GhostProgramme: the ghost rollout ignores contact, the segments cover every step once, the
// clearance constraints (from the Problem's contact model) match brute-force distance queries of
// an independent world.
#include "imitate/baselines/ghost_programme.hpp"

#include <gtest/gtest.h>

#include "imitate/collision/collision_world.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/core/random.hpp"
#include "support/default_problem.hpp"
#include "support/quadratic_problem.hpp"

namespace imitate {
namespace {

struct SceneCase {
  test::DefaultProblem rp;
  std::shared_ptr<const CollisionWorld> world;
};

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

TEST(GhostProgramme, WithoutClearanceSourceOnlyTheFinalDistanceIsConstrained) {
  const auto c = test::makeQuadraticCase();
  const GhostProgramme gp(*c.problem);
  EXPECT_EQ(gp.constraints(), 1);
  EXPECT_FALSE(gp.hasClearance());
  EXPECT_DOUBLE_EQ(gp.finalBound(), 0.8 * c.problem->options().success_epsilon);
  auto ws = gp.makeWorkspace();
  Eigen::VectorXd g(1);
  double f = 0.0;
  gp.evaluate(c.optimum, ws, f, g);
  auto pws = c.problem->makeWorkspace();
  const Rollout& r = c.problem->evaluate(c.optimum, *pws);
  EXPECT_DOUBLE_EQ(f, -r.reward.deviation);
  EXPECT_DOUBLE_EQ(g[0], r.final_distance);
  EXPECT_TRUE(std::isinf(gp.clearance(c.problem->start(), ws)));
}

TEST(GhostProgramme, SegmentsCoverEveryStepOnce) {
  const Problem& p = *scene().rp.problem;
  for (int m : {1, 7, 20, p.steps(), p.steps() + 50}) {
    GhostProgrammeOptions o;
    o.constraint_points = m;
    const GhostProgramme gp(p, o);
    ASSERT_EQ(gp.segments(), std::min(m, p.steps()));
    int next = 1;
    for (int i = 0; i < gp.segments(); ++i) {
      const auto [first, last] = gp.segment(i);
      EXPECT_EQ(first, next) << m << " " << i;
      EXPECT_GE(last, first);
      next = last + 1;
    }
    EXPECT_EQ(next, p.steps() + 1);
    o.segment_min = false;
    const GhostProgramme ends(p, o);
    for (int i = 0; i < ends.segments(); ++i)
      EXPECT_EQ(ends.segment(i).first, ends.segment(i).second);
  }
  EXPECT_THROW(GhostProgramme(p, GhostProgrammeOptions{0}), std::invalid_argument);
}

TEST(GhostProgramme, TheGhostPassesThroughAndTheConstraintsMatchBruteForce) {
  const SceneCase& sc = scene();
  const Problem& p = *sc.rp.problem;
  const GhostProgramme gp(p);
  ASSERT_EQ(gp.constraints(), 21);
  auto ws = gp.makeWorkspace();
  Eigen::VectorXd g(gp.constraints());
  double f = 0.0;
  gp.evaluate(p.initialParameters(), ws, f, g);
  // The block rollout stops at the plate; the ghost goes through it and reaches the goal.
  auto pws = p.makeWorkspace();
  const Rollout& blocked = p.evaluate(p.initialParameters(), *pws);
  EXPECT_TRUE(blocked.collided);
  EXPECT_LT(g[0], p.options().success_epsilon);
  EXPECT_LT(g[0], blocked.final_distance);
  EXPECT_LT(g.tail(20).minCoeff(), 0.0) << "the ghost should penetrate the plate";
  EXPECT_GE(f, 0.0);
  // Brute force: the exact signed distance of every ghost posture, minimised per segment.
  const Trajectory traj = ws.problem->rollout.traj;
  auto cws = sc.world->makeWorkspace();
  const double horizon = GhostProgrammeOptions{}.clearance_horizon;
  for (int i = 0; i < gp.segments(); ++i) {
    const auto [first, last] = gp.segment(i);
    double c = std::numeric_limits<double>::infinity();
    for (int k = first; k <= last; ++k)
      c = std::min(c, sc.world->distance(traj.q.col(k), cws, QueryOptions{false}).distance);
    if (c < horizon) {
      EXPECT_NEAR(g[1 + i], c, 1e-6) << "segment " << i;
    } else {
      EXPECT_GE(g[1 + i], horizon) << "segment " << i;
    }
  }
}

TEST(GhostProgramme, WithAnInfiniteHorizonEveryConstraintIsTheExactSegmentMinimum) {
  const SceneCase& sc = scene();
  const Problem& p = *sc.rp.problem;
  GhostProgrammeOptions o;
  o.clearance_horizon = std::numeric_limits<double>::infinity();
  const GhostProgramme gp(p, o);
  ASSERT_EQ(gp.constraints(), 21);
  auto ws = gp.makeWorkspace();
  auto cws = sc.world->makeWorkspace();
  Eigen::VectorXd g(21);
  double f = 0.0;
  Rng rng(5);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd mu = p.initialParameters();
    for (int i = 0; i < mu.size(); ++i) mu[i] += 0.2 * rng.normal();
    gp.evaluate(mu, ws, f, g);
    const Trajectory& traj = ws.problem->rollout.traj;
    for (int i = 0; i < gp.segments(); ++i) {
      const auto [first, last] = gp.segment(i);
      double c = std::numeric_limits<double>::infinity();
      for (int k = first; k <= last; ++k)
        c = std::min(c, sc.world->distance(traj.q.col(k), cws, QueryOptions{false}).distance);
      EXPECT_NEAR(g[1 + i], c, 1e-6) << "trial " << trial << " segment " << i;
    }
  }
}

}  // namespace
}  // namespace imitate
