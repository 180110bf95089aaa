// Tests of the modulated dynamical system (paper eq. 8-11, footnote 1): gamma, the update
// equations against an independent re-implementation, convergence to the goal from many starts
// with a learned profile, the joint limits, the profile-only ablation and the contact hook.
#include "imitate/core/modulated_ds.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "imitate/core/error.hpp"

#include <cmath>
#include <cstdio>
#include <memory>

#include "imitate/core/gmr.hpp"
#include "imitate/core/random.hpp"
#include "imitate/core/reaching_task.hpp"
#include "imitate/core/synthetic_demonstrator.hpp"
#include "imitate/core/velocity_model.hpp"

namespace imitate {
namespace {

// The DS of DESIGN.md written out independently, for unbounded limits (L = 1, no clamp) and no
// contact: returns the n x (N + 1) postures.
Eigen::MatrixXd referenceRollout(const DsOptions& o, double T, const Eigen::MatrixXd& profile,
                                 const Eigen::VectorXd& start, const Eigen::VectorXd& goal) {
  const int N = static_cast<int>(profile.cols()), n = static_cast<int>(start.size());
  Eigen::MatrixXd q(n, N + 1);
  q.col(0) = start;
  Eigen::VectorXd vel = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < N; ++k) {
    const double t = k * o.dt;
    const double s = std::max((T - t) / T, 0.0);
    const double g = s * s;
    Eigen::VectorXd cmd(n);
    for (int i = 0; i < n; ++i) {
      const double acc = o.alpha * (-vel[i] + o.beta * (goal[i] - q(i, k)));  // eq. 8
      const double v_ds = vel[i] + o.dt * acc;                                // eq. 9
      // eq. 10; the profile-only ablation commands the profile until T, then nothing.
      cmd[i] = o.mode == DsMode::kModulated ? (1 - g) * v_ds + g * profile(i, k)
                                            : (t < T ? profile(i, k) : 0.0);
    }
    q.col(k + 1) = q.col(k) + o.dt * cmd;
    vel = cmd;  // the robot moves as commanded when nothing limits it
  }
  return q;
}

TEST(DsOptions, DefaultsAreValidAndChecked) {
  std::string why;
  EXPECT_TRUE(DsOptions{}.isValid(&why)) << why;
  DsOptions o;
  o.alpha = 1.0 / o.dt + 1.0;  // alpha dt > 1: the per-step gain leaves [0, 1]
  EXPECT_FALSE(o.isValid(&why));
  EXPECT_THAT(why, ::testing::HasSubstr("alpha"));
  EXPECT_THROW(ModulatedDs(o, JointLimits::unbounded(2), 1.0), std::invalid_argument);
  o = DsOptions{};
  o.dt = 0.0;
  EXPECT_FALSE(o.isValid(nullptr));
  EXPECT_THROW(ModulatedDs(DsOptions{}, JointLimits::unbounded(2), 0.0), std::invalid_argument);
  EXPECT_THROW(ModulatedDs(DsOptions{}, JointLimits::unbounded(2), std::nan("")),
               std::invalid_argument);
}

TEST(ModulatedDs, StepsAndControlTimes) {
  DsOptions o;
  o.dt = 0.02;
  o.horizon = DsHorizon::kFixed;
  o.settle_time = 1.0;
  {
    // The converge horizon's capacity: round((T + max_settle_time) / dt).
    DsOptions c = o;
    c.horizon = DsHorizon::kConverge;
    c.max_settle_time = 4.0;
    EXPECT_EQ(ModulatedDs(c, JointLimits::unbounded(3), 3.0).steps(), 350);
  }
  const ModulatedDs ds(o, JointLimits::unbounded(3), 3.0);
  EXPECT_EQ(ds.steps(), 200);  // round((3 + 1) / 0.02)
  EXPECT_EQ(ds.dim(), 3);
  const Eigen::VectorXd t = ds.controlTimes();
  ASSERT_EQ(t.size(), 200);
  EXPECT_EQ(t[0], 0.0);
  EXPECT_NEAR(t[199], 199 * 0.02, 1e-12);
}

TEST(ModulatedDs, GammaIsOneAtStartZeroFromTAndMonotone) {
  const double T = 2.5;
  const ModulatedDs ds(DsOptions{}, JointLimits::unbounded(1), T);
  EXPECT_EQ(ds.gamma(0.0), 1.0);
  EXPECT_EQ(ds.gamma(T), 0.0);
  for (double t : {T + 1e-12, T + 0.01, 1.5 * T, 2 * T, 10 * T, 1e9})
    EXPECT_EQ(ds.gamma(t), 0.0) << t;
  // max((T - t)/T, 0)^2, not max(((T - t)/T)^2, 0) which rises again after T.
  EXPECT_NEAR(ds.gamma(T / 2), 0.25, 1e-15);
  EXPECT_NEAR(ds.gamma(T / 4), 0.5625, 1e-15);
  double prev = ds.gamma(0.0);
  for (int i = 1; i <= 1000; ++i) {
    const double t = 3 * T * i / 1000.0;
    const double g = ds.gamma(t);
    EXPECT_LE(g, prev) << t;
    if (t < T) {
      EXPECT_LT(g, prev) << t;  // strictly decreasing before T
    }
    EXPECT_GE(g, 0.0);
    prev = g;
  }
}

TEST(ModulatedDs, MatchesTheReferenceEquationsIn2D) {
  Rng rng(41);
  for (DsMode mode : {DsMode::kModulated, DsMode::kProfileOnly}) {
    DsOptions o;
    o.mode = mode;
    o.horizon = DsHorizon::kFixed;  // every step of the horizon, as the reference runs
    o.dt = 0.01;
    o.alpha = 20.0;
    o.beta = 5.0;
    const double T = 1.3;
    const ModulatedDs ds(o, JointLimits::unbounded(2), T);
    Eigen::MatrixXd profile(2, ds.steps());
    for (int k = 0; k < ds.steps(); ++k) {
      profile(0, k) = std::sin(3.0 * k * o.dt);
      profile(1, k) = -1.0 + rng.normal() * 0.1;
    }
    const Eigen::Vector2d start(1.0, -2.0), goal(0.5, 0.3);
    DsWorkspace ws(2, ds.steps());
    ds.run(profile, start, goal, ws);
    const Eigen::MatrixXd ref = referenceRollout(o, T, profile, start, goal);
    EXPECT_NEAR((ws.traj.q - ref).cwiseAbs().maxCoeff(), 0.0, 1e-12);
    for (int k = 0; k <= ds.steps(); ++k) EXPECT_NEAR(ws.traj.t[k], k * o.dt, 1e-12);
    // dq: zero at the start, then each step's velocity.
    EXPECT_EQ(ws.traj.dq.col(0).norm(), 0.0);
    for (int k = 0; k < ds.steps(); ++k)
      EXPECT_NEAR((ws.traj.dq.col(k + 1) - (ref.col(k + 1) - ref.col(k)) / o.dt).norm(), 0.0, 1e-9);
  }
}

TEST(ModulatedDs, PureDsIn2DConvergesToTheGoal) {
  // No modulation (zero profile): the spring-damper alone, critically damped (beta = alpha / 4).
  DsOptions o;
  o.horizon = DsHorizon::kFixed;
  o.dt = 0.01;
  o.alpha = 8.0;
  o.beta = 2.0;
  o.settle_time = 5.0;
  const ModulatedDs ds(o, JointLimits::unbounded(2), 1.0);
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(2, ds.steps());
  DsWorkspace ws(2, ds.steps());
  Rng rng(42);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector2d start(rng.uniform(-5, 5), rng.uniform(-5, 5));
    const Eigen::Vector2d goal(rng.uniform(-5, 5), rng.uniform(-5, 5));
    const DsRunStats stats = ds.run(zero, start, goal, ws);
    EXPECT_FALSE(stats.contact);
    EXPECT_LT((ws.traj.q.col(ds.steps()) - goal).norm(), 1e-3 * (1 + (start - goal).norm()));
    // The first step commands the (zero) profile only: gamma(0) = 1.
    EXPECT_EQ((ws.traj.q.col(1) - start).norm(), 0.0);
    // A critically damped spring does not overshoot much: the distance to the goal never grows
    // by more than a few percent of the initial one.
    const double d0 = (start - goal).norm();
    for (int k = 0; k <= ds.steps(); ++k)
      ASSERT_LE((ws.traj.q.col(k) - goal).norm(), 1.05 * d0) << "trial " << trial << " k " << k;
  }
}

TEST(ModulatedDs, ProfileOnlyIntegratesTheProfile) {
  DsOptions o;
  o.mode = DsMode::kProfileOnly;
  o.dt = 0.02;
  const ModulatedDs ds(o, JointLimits::unbounded(3), 2.0);
  Rng rng(43);
  Eigen::MatrixXd profile(3, ds.steps());
  for (int i = 0; i < profile.size(); ++i) profile(i) = rng.normal();
  const Eigen::Vector3d start(0.1, -0.2, 0.3);
  const Eigen::Vector3d goal(5, 5, 5);  // ignored in this mode
  DsWorkspace ws(3, ds.steps());
  ds.run(profile, start, goal, ws);
  Eigen::Vector3d q = start;
  // The profile until T = 2 s, then no motion (GMR beyond T only extrapolates).
  for (int k = 0; k < ds.steps(); ++k) {
    const Eigen::Vector3d cmd =
        k * o.dt < 2.0 ? Eigen::Vector3d(profile.col(k)) : Eigen::Vector3d::Zero();
    q += o.dt * cmd;
    ASSERT_NEAR((ws.traj.q.col(k + 1) - q).norm(), 0.0, 1e-12) << k;
    ASSERT_NEAR((ws.traj.dq.col(k + 1) - cmd).norm(), 0.0, 1e-10) << k;
  }
}

TEST(ModulatedDs, JointLimitsAreNeverPassed) {
  // A profile that pushes every joint out of its range, in both modes, with a goal at the limit.
  JointLimits lim;
  lim.lower = Eigen::Vector2d(-1.0, -0.5);
  lim.upper = Eigen::Vector2d(1.0, 0.5);
  lim.margin = 0.2;
  for (DsMode mode : {DsMode::kModulated, DsMode::kProfileOnly}) {
    DsOptions o;
    o.mode = mode;
    const ModulatedDs ds(o, lim, 1.0);
    Eigen::MatrixXd profile(2, ds.steps());
    profile.row(0).setConstant(20.0);
    profile.row(1).setConstant(-20.0);
    DsWorkspace ws(2, ds.steps());
    ds.run(profile, Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.0, -0.5), ws);
    for (int k = 0; k <= ds.steps(); ++k) ASSERT_TRUE(lim.contains(ws.traj.q.col(k))) << k;
    // And the joints do get to the limits they are pushed to.
    EXPECT_GT(ws.traj.q(0, ds.steps()), 0.95);
    EXPECT_LT(ws.traj.q(1, ds.steps()), -0.45);
  }
}

TEST(ModulatedDs, RunChecksSizes) {
  const ModulatedDs ds(DsOptions{}, JointLimits::unbounded(2), 1.0);
  DsWorkspace ws(2, ds.steps());
  const Eigen::MatrixXd p = Eigen::MatrixXd::Zero(2, ds.steps());
  const Eigen::Vector2d s(0, 0);
  EXPECT_THROW(ds.run(Eigen::MatrixXd::Zero(2, ds.steps() - 1), s, s, ws), std::invalid_argument);
  EXPECT_THROW(ds.run(Eigen::MatrixXd::Zero(3, ds.steps()), s, s, ws), std::invalid_argument);
  EXPECT_THROW(ds.run(p, Eigen::Vector3d(0, 0, 0), s, ws), std::invalid_argument);
  EXPECT_THROW(ds.run(p, s, Eigen::Vector3d(0, 0, 0), ws), std::invalid_argument);
  DsWorkspace small(2, ds.steps() - 1);
  EXPECT_THROW(ds.run(p, s, s, small), std::invalid_argument);
  EXPECT_NO_THROW(ds.run(p, s, s, ws));
}

// ---- The contact hook ----

// A wall at q0 = wall. Blocking: the arm may move up to it (the fraction of the step that stays on
// this side) and stops there. Penalty (not blocking): every step is taken, and the depth beyond the
// wall is reported. Clearance = wall - q0.
class WallContact : public ContactModel {
 public:
  WallContact(double wall, bool blocking) : wall_(wall), blocking_(blocking) {}
  std::unique_ptr<ContactWorkspace> makeWorkspace() const override {
    return std::make_unique<ContactWorkspace>();
  }
  double step(ContactWorkspace&, const Eigen::Ref<const Eigen::VectorXd>& from,
              const Eigen::Ref<const Eigen::VectorXd>& to, StepContact& info) const override {
    ++calls;
    info = StepContact{};
    double s = 1.0;
    if (to[0] > wall_) {
      info.contact = true;
      if (blocking_) {
        s = to[0] > from[0] ? std::max(0.0, (wall_ - from[0]) / (to[0] - from[0])) : 0.0;
      } else {
        info.penetration = to[0] - wall_;
      }
    }
    info.clearance = wall_ - (from[0] + s * (to[0] - from[0]));
    return s;
  }
  double clearance(ContactWorkspace&, const Eigen::Ref<const Eigen::VectorXd>& q) const override {
    return wall_ - q[0];
  }
  bool blocks() const override { return blocking_; }
  int linkCount() const override { return 1; }
  void linkClearances(ContactWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q, double,
                      bool, Eigen::Ref<Eigen::VectorXd> out) const override {
    out[0] = clearance(ws, q);
  }
  bool collides(ContactWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q) const override {
    return clearance(ws, q) <= 0.0;
  }
  // The "arm" is the point q itself.
  double displacementBound(const Eigen::Ref<const Eigen::VectorXd>& from,
                           const Eigen::Ref<const Eigen::VectorXd>& to) const override {
    return (to - from).norm();
  }
  mutable int calls = 0;

 private:
  double wall_;
  bool blocking_;
};

TEST(ModulatedDs, BlockingContactStopsTheArmForGood) {
  DsOptions o;
  o.dt = 0.01;
  ASSERT_TRUE(o.stop_at_contact);  // the documented default
  const ModulatedDs ds(o, JointLimits::unbounded(2), 1.0);
  const WallContact wall(0.4, true);
  auto cws = wall.makeWorkspace();
  DsWorkspace ws(2, ds.steps());
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(2, ds.steps());
  const DsRunStats stats =
      ds.run(zero, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), ws, &wall, cws.get());
  EXPECT_TRUE(stats.contact);
  ASSERT_GE(stats.first_contact_step, 0);
  EXPECT_EQ(stats.contact_steps, 1);
  // Nothing is checked once the arm is held.
  EXPECT_EQ(wall.calls, stats.first_contact_step + 1);
  EXPECT_EQ(stats.penetration_sum, 0.0);
  EXPECT_NEAR(stats.min_clearance, 0.0, 1e-9);
  for (int k = 0; k <= ds.steps(); ++k) ASSERT_LE(ws.traj.q(0, k), 0.4 + 1e-12) << k;
  // Before the contact step the wall is not reached; from it on the whole arm (the free joint
  // included: the fraction scales the whole step) stays where it touched, at rest.
  for (int k = 0; k <= stats.first_contact_step; ++k) EXPECT_LT(ws.traj.q(0, k), 0.4);
  const int touch = stats.first_contact_step + 1;
  EXPECT_NEAR(ws.traj.q(0, touch), 0.4, 1e-12);
  for (int k = touch; k <= ds.steps(); ++k) {
    ASSERT_EQ(ws.traj.q.col(k), ws.traj.q.col(touch)) << k;
    if (k > touch) {
      ASSERT_EQ(ws.traj.dq.col(k).norm(), 0.0) << k;
    }
  }
  // Without the wall, the same run does not stop at 0.4.
  const DsRunStats free = ds.run(zero, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), ws);
  EXPECT_FALSE(free.contact);
  EXPECT_EQ(free.first_contact_step, -1);
  EXPECT_GT(ws.traj.q(0, ds.steps()), 0.9);
  EXPECT_THROW(ds.run(zero, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), ws, &wall, nullptr),
               std::invalid_argument);
}

TEST(ModulatedDs, ReplayWithoutContactReproducesTheRunExactly) {
  // A run's own postures, replayed, give back the same postures and velocities bit for bit: the
  // path scorer and the DS share one scoring of a trajectory.
  DsOptions o;
  const ModulatedDs ds(o, JointLimits::unbounded(2), 1.0);
  DsWorkspace ws(2, ds.steps()), again(2, ds.steps());
  Eigen::MatrixXd profile(2, ds.steps());
  for (int k = 0; k < ds.steps(); ++k) profile.col(k) << std::sin(0.1 * k), 0.5;
  ds.run(profile, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, -1), ws);
  const DsRunStats stats = ds.replay(ws.traj.q, again);
  EXPECT_FALSE(stats.contact);
  EXPECT_EQ(again.traj.q, ws.traj.q);
  EXPECT_EQ(again.traj.t, ws.traj.t);
  for (int k = 1; k <= ds.steps(); ++k)
    EXPECT_NEAR((again.traj.dq.col(k) - ws.traj.dq.col(k)).norm(), 0.0, 1e-12) << k;
}

TEST(ModulatedDs, ReplayStopsABlockedPathAtTheWallForGood) {
  DsOptions o;
  o.dt = 0.01;
  const ModulatedDs ds(o, JointLimits::unbounded(2), 1.0);
  const WallContact wall(0.4, true);
  auto cws = wall.makeWorkspace();
  DsWorkspace ws(2, ds.steps());
  // A straight line from 0 to 1 in q0 over the horizon: it crosses the wall at 0.4.
  Eigen::MatrixXd path(2, ds.steps() + 1);
  for (int k = 0; k <= ds.steps(); ++k)
    path.col(k) << static_cast<double>(k) / ds.steps(), 0.25 * k / ds.steps();
  const DsRunStats stats = ds.replay(path, ws, &wall, cws.get());
  ASSERT_TRUE(stats.contact);
  EXPECT_EQ(stats.contact_steps, 1);
  int first_beyond = 0;  // the first posture of the path beyond the wall
  while (path(0, first_beyond) <= 0.4) ++first_beyond;
  EXPECT_EQ(stats.first_contact_step, first_beyond - 1);
  const int touch = stats.first_contact_step + 1;
  for (int k = 0; k < touch; ++k) EXPECT_EQ(ws.traj.q.col(k), path.col(k)) << k;
  EXPECT_NEAR(ws.traj.q(0, touch), 0.4, 1e-12);
  for (int k = touch; k <= ds.steps(); ++k) ASSERT_EQ(ws.traj.q.col(k), ws.traj.q.col(touch)) << k;
  // Penalty: the path is taken as given, and the depth is summed.
  const WallContact soft(0.4, false);
  auto sws = soft.makeWorkspace();
  const DsRunStats pass = ds.replay(path, ws, &soft, sws.get());
  EXPECT_EQ(ws.traj.q, path);
  EXPECT_EQ(pass.contact_steps, ds.steps() - first_beyond + 1);
  EXPECT_GT(pass.penetration_sum, 0.0);
  // Bad input.
  Eigen::MatrixXd bad = path;
  bad(1, 7) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ds.replay(bad, ws), InputError);
  EXPECT_THROW(ds.replay(path.leftCols(ds.steps()), ws), std::invalid_argument);
}

TEST(ContactModel, MotionFreeChecksPosturesAtTheResolution) {
  const WallContact wall(0.4, true);
  auto cws = wall.makeWorkspace();
  Eigen::Vector2d scratch;
  EXPECT_TRUE(
      wall.motionFree(*cws, Eigen::Vector2d(0, 0), Eigen::Vector2d(0.39, 3), 0.01, scratch));
  EXPECT_FALSE(
      wall.motionFree(*cws, Eigen::Vector2d(0, 0), Eigen::Vector2d(0.41, 0), 0.01, scratch));
  // A motion that pokes through the wall and back is caught when the resolution is fine enough.
  EXPECT_FALSE(
      wall.motionFree(*cws, Eigen::Vector2d(0.35, 0), Eigen::Vector2d(0.45, 0), 0.02, scratch));
  EXPECT_THROW(wall.motionFree(*cws, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), 0.0, scratch),
               std::invalid_argument);
}

TEST(ModulatedDs, WithoutStopAtContactTheArmMayLeaveTheWall) {
  // Profile only: push q0 into the wall for 0.6 s, then pull it back.
  DsOptions o;
  o.dt = 0.01;
  o.mode = DsMode::kProfileOnly;
  o.horizon = DsHorizon::kFixed;
  o.settle_time = 0.0;  // T = 1.5 s: the profile is commanded on every step
  Eigen::MatrixXd profile;
  for (bool stop : {true, false}) {
    o.stop_at_contact = stop;
    const ModulatedDs ds(o, JointLimits::unbounded(2), 1.5);
    profile.setZero(2, ds.steps());
    for (int k = 0; k < ds.steps(); ++k) profile(0, k) = k < 60 ? 1.0 : -1.0;
    const WallContact wall(0.4, true);
    auto cws = wall.makeWorkspace();
    DsWorkspace ws(2, ds.steps());
    const DsRunStats stats =
        ds.run(profile, Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 0), ws, &wall, cws.get());
    EXPECT_TRUE(stats.contact);
    for (int k = 0; k <= ds.steps(); ++k) ASSERT_LE(ws.traj.q(0, k), 0.4 + 1e-12) << k;
    if (stop) {
      EXPECT_NEAR(ws.traj.q(0, ds.steps()), 0.4, 1e-12);
    } else {
      EXPECT_EQ(wall.calls, ds.steps());
      // In contact from about 0.4 s to 0.6 s, then free again and back: 0.4 - 0.9 s * 1 rad/s.
      EXPECT_NEAR(stats.contact_steps, 20, 2);
      EXPECT_NEAR(ws.traj.q(0, ds.steps()), 0.4 - 0.9, 0.02);
    }
  }
}

TEST(ModulatedDs, PenaltyContactLetsTheArmThroughAndSumsTheDepth) {
  DsOptions o;
  o.dt = 0.01;
  o.mode = DsMode::kProfileOnly;
  o.horizon = DsHorizon::kFixed;
  o.settle_time = 0.0;
  const ModulatedDs ds(o, JointLimits::unbounded(1), 2.0);
  const Eigen::MatrixXd profile = Eigen::MatrixXd::Ones(1, ds.steps());  // 1 rad/s for 2 s
  const WallContact wall(0.505, false);                                  // between two steps' ends
  auto cws = wall.makeWorkspace();
  DsWorkspace ws(1, ds.steps());
  const DsRunStats stats =
      ds.run(profile, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), ws, &wall, cws.get());
  EXPECT_EQ(wall.calls, ds.steps());
  EXPECT_NEAR(ws.traj.q(0, ds.steps()), 2.0, 1e-9);  // not stopped
  // Steps ending beyond the wall: q = 0.51 .. 2.00, 150 steps, depths 0.005 .. 1.495.
  EXPECT_EQ(stats.contact_steps, 150);
  EXPECT_EQ(stats.first_contact_step, 50);
  EXPECT_NEAR(stats.penetration_sum, 0.01 * (51 + 200) * 150 / 2 - 150 * 0.505, 1e-9);
  EXPECT_NEAR(stats.min_clearance, 0.505 - 2.0, 1e-9);
}

// ---- The horizon: converge (the default) or fixed ----

// A smooth random 2-D modulation profile for `ds`.
Eigen::MatrixXd randomProfile(const ModulatedDs& ds, Rng& rng, double scale) {
  Eigen::MatrixXd p(ds.dim(), ds.steps());
  for (int i = 0; i < ds.dim(); ++i) {
    const double a = rng.normal() * scale, b = rng.normal() * scale, w = rng.uniform(1.0, 6.0);
    for (int k = 0; k < ds.steps(); ++k) p(i, k) = a + b * std::sin(w * k * ds.dt());
  }
  return p;
}

TEST(ModulatedDs, ConvergeHorizonIsTheFixedRunCutAtSettlingThenHeld) {
  Rng rng(45);
  DsOptions c;  // library defaults: the converge horizon
  ASSERT_EQ(c.horizon, DsHorizon::kConverge);
  DsOptions f = c;
  f.horizon = DsHorizon::kFixed;
  f.settle_time = c.max_settle_time;  // the same capacity
  const double T = 1.2;
  const ModulatedDs cds(c, JointLimits::unbounded(2), T), fds(f, JointLimits::unbounded(2), T);
  ASSERT_EQ(cds.steps(), fds.steps());
  const int N = cds.steps();
  DsWorkspace cws(2, N), fws(2, N);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::MatrixXd profile = randomProfile(cds, rng, 1.0);
    const Eigen::Vector2d start(rng.uniform(-2, 2), rng.uniform(-2, 2));
    const Eigen::Vector2d goal(rng.uniform(-2, 2), rng.uniform(-2, 2));
    const DsRunStats cs = cds.run(profile, start, goal, cws);
    const DsRunStats fs = fds.run(profile, start, goal, fws);
    EXPECT_EQ(fs.steps, N);
    const int used = cs.steps;
    ASSERT_LT(used, N) << "trial " << trial << ": settled early";
    EXPECT_GE(used * c.dt, T - 1e-12);
    // Up to the settling step the runs are the same, bit for bit.
    EXPECT_EQ(cws.traj.q.leftCols(used + 1), fws.traj.q.leftCols(used + 1));
    EXPECT_EQ(cws.traj.dq.leftCols(used + 1), fws.traj.dq.leftCols(used + 1));
    // Settled there, and not one step earlier (after T).
    const auto settledAt = [&](const DsWorkspace& w, int k) {
      return k * c.dt >= T &&
             (w.traj.q.col(k) - goal).cwiseAbs().maxCoeff() <= c.settle_tolerance &&
             w.traj.dq.col(k).cwiseAbs().maxCoeff() <= c.settle_speed;
    };
    EXPECT_TRUE(settledAt(cws, used));
    EXPECT_FALSE(settledAt(cws, used - 1));
    // Beyond it the posture is held at rest, on the same clock.
    for (int k = used + 1; k <= N; ++k) {
      ASSERT_EQ(cws.traj.q.col(k), cws.traj.q.col(used)) << k;
      ASSERT_EQ(cws.traj.dq.col(k).norm(), 0.0) << k;
      ASSERT_NEAR(cws.traj.t[k], k * c.dt, 1e-12) << k;
    }
    // The used part as a trajectory of its own.
    const Trajectory head = cws.traj.leading(used);
    EXPECT_EQ(head.steps(), used);
    EXPECT_EQ(head.q, cws.traj.q.leftCols(used + 1));
    EXPECT_LT((cws.traj.q.col(N) - goal).norm(), std::sqrt(2.0) * c.settle_tolerance);
  }
}

TEST(ModulatedDs, ConvergeHorizonStopsAtTheCap) {
  DsOptions o;
  o.max_settle_time = 0.5;
  o.settle_tolerance = 1e-300;  // never settled
  const double T = 1.0;
  const ModulatedDs ds(o, JointLimits::unbounded(2), T);
  EXPECT_EQ(ds.steps(), static_cast<int>(std::lround((T + 0.5) / o.dt)));
  DsWorkspace ws(2, ds.steps());
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(2, ds.steps());
  const DsRunStats s = ds.run(zero, Eigen::Vector2d(1.0, -1.0), Eigen::Vector2d(0.0, 0.0), ws);
  EXPECT_EQ(s.steps, ds.steps());
  EXPECT_NEAR(ws.traj.t[ds.steps()], T + 0.5, 1e-9);
  // The profile-only ablation has no DS to settle: it always runs to the cap.
  DsOptions p;
  p.mode = DsMode::kProfileOnly;
  const ModulatedDs pds(p, JointLimits::unbounded(2), T);
  DsWorkspace pws(2, pds.steps());
  const Eigen::MatrixXd pzero = Eigen::MatrixXd::Zero(2, pds.steps());
  const Eigen::Vector2d at(0.0, 0.0);
  EXPECT_EQ(pds.run(pzero, at, at, pws).steps, pds.steps());
  // replay() scores a given path of the full capacity.
  EXPECT_EQ(pds.replay(pws.traj.q, pws).steps, pds.steps());
}

// ---- The HOAP-3 task with a learned profile, no obstacle ----

class LearnedReaching : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    arm_ = std::make_unique<ArmModel>(ArmModel::hoap3());
    const ReachingTask task = ReachingTask::paperDefault();
    const DemoSet demos = synthesizeDemonstrations(*arm_, task, DemonstratorOptions{}, 1);
    model_ = std::make_unique<VelocityModel>(learnVelocityModel(demos));
    goal_ = task.goalPosture(*arm_);
    starts_ = task.startPostures(*arm_);
  }
  static void TearDownTestSuite() {
    arm_.reset();
    model_.reset();
  }

  // Runs from every start; returns the worst final distance and checks the limits on the way.
  static double worstFinalDistance(const DsOptions& o, const std::vector<Eigen::VectorXd>& starts) {
    const ModulatedDs ds(o, arm_->limits(), model_->duration);
    const GmrTable tab = Gmr(model_->gmm).table(ds.controlTimes());
    DsWorkspace ws(4, ds.steps());
    double worst = 0.0;
    for (size_t s = 0; s < starts.size(); ++s) {
      ds.run(tab.mean, starts[s], goal_, ws);
      for (int k = 0; k <= ds.steps(); ++k) {
        EXPECT_TRUE(arm_->limits().contains(ws.traj.q.col(k))) << "start " << s << " step " << k;
        if (!arm_->limits().contains(ws.traj.q.col(k))) return INFINITY;
      }
      worst = std::max(worst, (ws.traj.q.col(ds.steps()) - goal_).norm());
    }
    return worst;
  }

  static std::unique_ptr<ArmModel> arm_;
  static std::unique_ptr<VelocityModel> model_;
  static Eigen::VectorXd goal_;
  static std::vector<Eigen::VectorXd> starts_;
};
std::unique_ptr<ArmModel> LearnedReaching::arm_;
std::unique_ptr<VelocityModel> LearnedReaching::model_;
Eigen::VectorXd LearnedReaching::goal_;
std::vector<Eigen::VectorXd> LearnedReaching::starts_;

TEST_F(LearnedReaching, TaskStartsReachTheGoalWithDefaultOptions) {
  ASSERT_EQ(starts_.size(), 23u);
  // Measured: 0.0015 rad at worst with the defaults (dt 0.005 s, converge horizon).
  const double worst = worstFinalDistance(DsOptions{}, starts_);
  std::printf("task starts: worst final distance %.6f rad\n", worst);
  EXPECT_LT(worst, 0.01);
}

TEST_F(LearnedReaching, RandomStartsAcrossTheJointRangeReachTheGoal) {
  Rng rng(44);
  std::vector<Eigen::VectorXd> starts;
  for (int s = 0; s < 300; ++s) {
    Eigen::VectorXd q(4);
    for (int i = 0; i < 4; ++i)
      q[i] = rng.uniform(arm_->limits().lower[i], arm_->limits().upper[i]);
    starts.push_back(q);
  }
  // The joint extremes too: every corner of the joint box.
  for (int c = 0; c < 16; ++c) {
    Eigen::VectorXd q(4);
    for (int i = 0; i < 4; ++i)
      q[i] = (c >> i) & 1 ? arm_->limits().upper[i] : arm_->limits().lower[i];
    starts.push_back(q);
  }
  // The converge horizon runs until settled: no settle time to tune (with the former fixed
  // second the worst of 1000 random starts ended 0.0112 rad from the goal). Measured:
  // 0.0018 rad at worst.
  const double worst = worstFinalDistance(DsOptions{}, starts);
  std::printf("random starts: worst final distance %.6f rad\n", worst);
  EXPECT_LT(worst, 0.01);
}

// Issue 17: the DS reaches every goal inside the joint limits. 1,000 start/goal pairs drawn
// uniformly inside the HOAP-3's limits, the library defaults (converge horizon), the learned T,
// each under a zero profile, a smooth random profile (up to ~1 rad/s) and the learned GMR
// profile: every run ends within epsilon = 0.01 rad of its goal and never leaves the limits.
// Before the L fix (the slow-down band starts at the goal when the goal is in the band) and the
// converge horizon, 17 of 30 such pairs missed by up to 0.072 rad. Measured (3,000 runs):
// 0.0019 rad at worst (the tolerance, 1e-3 rad per joint, bounds it by 0.002), settled within
// 855 of the 1,605 steps (4.3 s; T = 3.03 s).
TEST_F(LearnedReaching, ThousandRandomStartGoalPairsInsideTheLimitsAllConverge) {
  const DsOptions o;  // library defaults
  const JointLimits& lim = arm_->limits();
  const ModulatedDs ds(o, lim, model_->duration);
  const GmrTable tab = Gmr(model_->gmm).table(ds.controlTimes());
  DsWorkspace ws(4, ds.steps());
  Rng rng(1017);
  const auto uniform = [&] {
    Eigen::VectorXd q(4);
    for (int i = 0; i < 4; ++i) q[i] = rng.uniform(lim.lower[i], lim.upper[i]);
    return q;
  };
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(4, ds.steps());
  double worst = 0.0;
  int most_steps = 0, runs = 0;
  for (int pair = 0; pair < 1000; ++pair) {
    const Eigen::VectorXd start = uniform(), goal = uniform();
    const Eigen::MatrixXd random = randomProfile(ds, rng, 0.5);
    for (const Eigen::MatrixXd* profile : {&zero, &random, &tab.mean}) {
      const DsRunStats s = ds.run(*profile, start, goal, ws);
      ++runs;
      const double d = (ws.traj.q.col(ds.steps()) - goal).norm();
      ASSERT_LT(d, 0.01) << "pair " << pair << " goal " << goal.transpose() << " start "
                         << start.transpose();
      for (int k = 0; k <= ds.steps(); ++k)
        ASSERT_TRUE(lim.contains(ws.traj.q.col(k))) << "pair " << pair << " step " << k;
      worst = std::max(worst, d);
      most_steps = std::max(most_steps, s.steps);
    }
  }
  std::printf(
      "%d runs: worst final distance %.6f rad, at most %d of %d steps (%.3f s of T + %.3f"
      " s)\n",
      runs, worst, most_steps, ds.steps(), most_steps * o.dt, model_->duration + o.max_settle_time);
  RecordProperty("worst_final_distance", std::to_string(worst));
  RecordProperty("most_steps_used", std::to_string(most_steps));
  EXPECT_LT(most_steps, ds.steps());  // every run settled before the cap
}

}  // namespace
}  // namespace imitate
