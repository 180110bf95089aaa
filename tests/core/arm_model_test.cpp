// Tests of ArmModel (FK, Jacobian, IK), the HOAP-3 numbers and the joint-limit factor L.
#include "imitate/core/arm_model.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "imitate/core/error.hpp"
#include "imitate/core/random.hpp"
#include "imitate/core/reaching_task.hpp"

namespace imitate {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::VectorXd randomPosture(const JointLimits& lim, Rng& rng, double inset = 0.0) {
  Eigen::VectorXd q(lim.dim());
  for (int i = 0; i < lim.dim(); ++i)
    q[i] = rng.uniform(lim.lower[i] + inset, lim.upper[i] - inset);
  return q;
}

// The vector v of a skew-symmetric matrix [v]x.
Eigen::Vector3d vee(const Eigen::Matrix3d& w) {
  return Eigen::Vector3d(0.5 * (w(2, 1) - w(1, 2)), 0.5 * (w(0, 2) - w(2, 0)),
                         0.5 * (w(1, 0) - w(0, 1)));
}

Eigen::Vector3d linearColumn(const ArmData& d, int i) { return d.jacobian.col(i).head<3>(); }
Eigen::Vector3d angularColumn(const ArmData& d, int i) { return d.jacobian.col(i).tail<3>(); }

// A general test arm with offsets and tilted axes on every joint, so that FD checks do not pass by
// the accident of the HOAP-3's zero offsets and axis-aligned joints.
ArmModel skewArm() {
  std::vector<JointSpec> joints(5);
  const Eigen::Vector3d axes[5] = {{0, 0, 1}, {0.3, 1, 0}, {1, -0.2, 0.5}, {0, 1, 0.1}, {1, 1, 1}};
  const Eigen::Vector3d offs[5] = {
      {0.01, 0, 0.05}, {0, 0.03, 0.1}, {0.12, 0, 0}, {0, -0.02, 0.2}, {0.05, 0.05, 0.05}};
  for (int i = 0; i < 5; ++i) {
    joints[i].name = "j" + std::to_string(i);
    joints[i].axis = axes[i];
    joints[i].offset = offs[i];
  }
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translate(Eigen::Vector3d(0.1, -0.2, 0.3));
  base.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  return ArmModel("skew", joints, Eigen::Vector3d(0.02, 0.1, -0.15), base);
}

TEST(Hoap3, NumbersMatchTheManual) {
  const ArmModel arm = ArmModel::hoap3();
  ASSERT_EQ(arm.dof(), 4);
  EXPECT_THAT(arm.jointNames(),
              ::testing::ElementsAre("shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow"));
  // Manual limits (DESIGN.md) with the advised 1 degree software margin.
  const double lo[4] = {-91, -96, -91, -115}, hi[4] = {151, 1, 91, 1};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(arm.limits().lower[i], (lo[i] + 1) * kDeg, 1e-12) << i;
    EXPECT_NEAR(arm.limits().upper[i], (hi[i] - 1) * kDeg, 1e-12) << i;
  }
  EXPECT_NEAR(arm.reach(), 0.111 + 0.171, 1e-12);
}

TEST(Hoap3, HandHangsStraightDownAtZero) {
  const ArmModel arm = ArmModel::hoap3();
  const Eigen::Vector3d p = arm.handPosition(Eigen::VectorXd::Zero(4));
  EXPECT_NEAR(p.x(), 0.0, 1e-12);
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
  EXPECT_NEAR(p.z(), -0.282, 1e-12);
  // The elbow (origin of joint 3) at the end of the upper arm.
  ArmData data(arm);
  arm.forwardKinematics(Eigen::VectorXd::Zero(4), data);
  EXPECT_NEAR((data.points.col(3) - Eigen::Vector3d(0, 0, -0.111)).norm(), 0.0, 1e-12);
}

TEST(Hoap3, BaseTransformMovesTheHand) {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translate(Eigen::Vector3d(0.1, 0.2, 0.3));
  const ArmModel arm = ArmModel::hoap3(base);
  const Eigen::Vector3d p = arm.handPosition(Eigen::VectorXd::Zero(4));
  EXPECT_NEAR((p - Eigen::Vector3d(0.1, 0.2, 0.3 - 0.282)).norm(), 0.0, 1e-12);
}

TEST(Hoap3, PositivePitchSwingsTheArmForward) {
  // The documented sign conventions: pitch forward (+x), negative roll out to the right (-y).
  const ArmModel arm = ArmModel::hoap3();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(4);
  q[0] = M_PI / 2;
  EXPECT_NEAR((arm.handPosition(q) - Eigen::Vector3d(0.282, 0, 0)).norm(), 0.0, 1e-12);
  q.setZero();
  q[1] = -M_PI / 2;
  EXPECT_NEAR((arm.handPosition(q) - Eigen::Vector3d(0, -0.282, 0)).norm(), 0.0, 1e-12);
}

void checkJacobianAgainstFiniteDifferences(const ArmModel& arm, std::uint64_t seed) {
  Rng rng(seed);
  ArmData data(arm), dp(arm), dm(arm);
  const int n = arm.dof();
  constexpr double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = randomPosture(arm.limits(), rng);
    arm.computeJacobian(q, data);
    // The Jacobian call must leave the same FK as forwardKinematics alone.
    ArmData fk(arm);
    arm.forwardKinematics(q, fk);
    ASSERT_NEAR((fk.points - data.points).norm(), 0.0, 1e-15);
    const Eigen::Matrix3d r_last = data.frames[n - 1].linear();
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      arm.forwardKinematics(qp, dp);
      arm.forwardKinematics(qm, dm);
      const Eigen::Vector3d lin = (dp.points.col(n) - dm.points.col(n)) / (2 * h);
      // Angular velocity of the hand frame: dR/dq R' = [w]x.
      const Eigen::Matrix3d dr = (dp.frames[n - 1].linear() - dm.frames[n - 1].linear()) / (2 * h);
      const Eigen::Vector3d ang = vee(dr * r_last.transpose());
      EXPECT_NEAR((linearColumn(data, i) - lin).norm(), 0.0, 1e-7)
          << "linear column " << i << " trial " << trial;
      EXPECT_NEAR((angularColumn(data, i) - ang).norm(), 0.0, 1e-7)
          << "angular column " << i << " trial " << trial;
      EXPECT_NEAR(angularColumn(data, i).norm(), 1.0, 1e-12) << "unit axis " << i;
    }
  }
}

TEST(ArmModel, JacobianMatchesCentralFiniteDifferencesHoap3) {
  checkJacobianAgainstFiniteDifferences(ArmModel::hoap3(), 11);
}

TEST(ArmModel, JacobianMatchesCentralFiniteDifferencesSkewArm) {
  checkJacobianAgainstFiniteDifferences(skewArm(), 12);
}

// forwardKinematics turns about an axis +-e_k without Eigen's general rotation matrix and
// product, and claims the same values. Against the plain chain of Eigen's own operations
// (translate, rotate by the origin rotation, rotate by AngleAxisd or translate along the axis),
// coefficient for coefficient with == (which only a zero's sign could tell apart): the HOAP-3
// (axes -e_y, e_x, -e_z, e_y), the skew arm (no unit axis), and an arm with all six signed unit
// axes, rotated origins and a prismatic joint; at random postures and at 0, +-pi/2 and pi on
// every joint.
TEST(ArmModel, ForwardKinematicsMatchesEigensOwnChainExactly) {
  auto reference = [](const ArmModel& arm, const Eigen::VectorXd& q,
                      std::vector<Eigen::Isometry3d>& frames) {
    Eigen::Isometry3d pose = arm.base();
    frames.clear();
    for (int i = 0; i < arm.dof(); ++i) {
      const JointSpec& j = arm.joints()[i];
      pose.translate(j.offset);
      if (j.rotation != Eigen::Matrix3d::Identity()) pose.rotate(j.rotation);
      if (j.type == JointType::kRevolute) {
        pose.rotate(Eigen::AngleAxisd(q[i], j.axis));
      } else {
        pose.translate(q[i] * j.axis);
      }
      frames.push_back(pose);
    }
    return pose * arm.handOffset();
  };
  std::vector<JointSpec> joints(7);
  const Eigen::Vector3d axes[7] = {-Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                   -Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(),
                                   -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                                   Eigen::Vector3d::UnitY()};
  for (int i = 0; i < 7; ++i) {
    joints[i].name = "u" + std::to_string(i);
    joints[i].axis = axes[i];
    joints[i].offset = Eigen::Vector3d(0.02 * i, 0.05, -0.03 * (i % 3));
    if (i % 2 == 1)
      joints[i].rotation =
          Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  }
  joints[6].type = JointType::kPrismatic;
  joints[6].lower = -0.1;
  joints[6].upper = 0.2;
  const ArmModel unit("units", joints, Eigen::Vector3d(0.1, 0, -0.05));
  Rng rng(31);
  long compared = 0;
  const ArmModel hoap = ArmModel::hoap3(), skew = skewArm();
  for (const ArmModel* arm : {&hoap, &skew, &unit}) {
    ArmData data(*arm);
    std::vector<Eigen::Isometry3d> frames;
    std::vector<Eigen::VectorXd> postures;
    for (int t = 0; t < 200; ++t) postures.push_back(randomPosture(arm->limits(), rng));
    for (const double v : {0.0, M_PI / 2, -M_PI / 2, M_PI})
      postures.push_back(Eigen::VectorXd::Constant(arm->dof(), v));
    for (const Eigen::VectorXd& q : postures) {
      const Eigen::Vector3d hand = reference(*arm, q, frames);
      arm->forwardKinematics(q, data);
      for (int i = 0; i < arm->dof(); ++i) {
        ASSERT_TRUE(data.frames[i].matrix() == frames[i].matrix())
            << arm->name() << " joint " << i << " at " << q.transpose();
        ASSERT_TRUE(data.points.col(i) == frames[i].translation()) << arm->name();
      }
      ASSERT_TRUE(data.points.col(arm->dof()) == hand) << arm->name();
      ++compared;
    }
  }
  EXPECT_EQ(compared, 3 * 204);
}

TEST(ArmModel, AngularJacobianIsTheWorldAxisOfEachJoint) {
  // HOAP-3 at q = 0 hangs down: the axes are the documented ones, in the world frame.
  const ArmModel arm = ArmModel::hoap3();
  ArmData data(arm);
  arm.computeJacobian(Eigen::VectorXd::Zero(4), data);
  const Eigen::Vector3d expected[4] = {-Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX(),
                                       -Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()};
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR((angularColumn(data, i) - expected[i]).norm(), 0.0, 1e-12) << i;
  // The yaw axis runs along the upper arm (-z when hanging): with the shoulder pitched forward by
  // 90 degrees the upper arm, and so the yaw axis, points forward (+x).
  Eigen::VectorXd q = Eigen::VectorXd::Zero(4);
  q[0] = M_PI / 2;
  arm.computeJacobian(q, data);
  EXPECT_NEAR((angularColumn(data, 0) - -Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((angularColumn(data, 2) - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
  // A general check: rotating about the world axis through the joint origin moves the hand by
  // the Jacobian's linear column.
  Rng rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd qr = randomPosture(arm.limits(), rng);
    arm.computeJacobian(qr, data);
    const Eigen::Vector3d p = data.points.col(4);
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d w = angularColumn(data, i);
      EXPECT_NEAR((linearColumn(data, i) - w.cross(p - data.points.col(i))).norm(), 0.0, 1e-12);
    }
  }
}

// The region the project's task and demonstrator use: the demonstrator's start box around the
// middle of the start line and its target box above the box, keeping only points within reach.
TEST(ArmModel, IkRoundTripOverTheTaskWorkspace) {
  const ArmModel arm = ArmModel::hoap3();
  const ReachingTask task = ReachingTask::paperDefault();
  const auto line = task.startPoints(arm);
  const Eigen::Vector3d mid = 0.5 * (line.front() + line.back());
  Rng rng(21);
  int tried = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Eigen::Vector3d p;
    if (trial % 2 == 0) {
      p = mid + Eigen::Vector3d(rng.uniform(-0.02, 0.02), rng.uniform(-0.02, 0.02),
                                rng.uniform(-0.09, 0.09));
    } else {
      p = task.target + Eigen::Vector3d(rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.03),
                                        rng.uniform(0.0, 0.1));
    }
    if (p.norm() > arm.reach() - 1e-3) continue;  // the shoulder is at the origin
    ++tried;
    Eigen::VectorXd sol;
    ASSERT_NO_THROW(sol = arm.inverseKinematics(p, task.rest)) << "trial " << trial;
    EXPECT_TRUE(arm.limits().contains(sol)) << "trial " << trial;
    EXPECT_LT((arm.handPosition(sol) - p).norm(), 1e-6) << "trial " << trial;
  }
  EXPECT_GT(tried, 350);
  for (const auto& p : line) {
    const Eigen::VectorXd sol = arm.inverseKinematics(p, task.rest);
    EXPECT_LT((arm.handPosition(sol) - p).norm(), 1e-6);
  }
}

// FK of a random posture, IK seeded 0.05 rad (per joint, std) away from it: the local DLS solve
// must converge. Postures are kept 5 degrees inside the limits with the elbow flexed by at least
// 20 degrees, away from the stretched-arm singularity (see IkFindsEveryReachableTarget).
TEST(ArmModel, IkRoundTripFromANearbySeed) {
  const ArmModel arm = ArmModel::hoap3();
  Rng rng(22);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd q = randomPosture(arm.limits(), rng, 5 * kDeg);
    q[3] = std::min(q[3], -20 * kDeg);
    const Eigen::Vector3d p = arm.handPosition(q);
    Eigen::VectorXd seed = q;
    for (int i = 0; i < 4; ++i) seed[i] += 0.05 * rng.normal();
    Eigen::VectorXd sol;
    ASSERT_NO_THROW(sol = arm.inverseKinematics(p, seed)) << "trial " << trial;
    EXPECT_TRUE(arm.limits().contains(sol));
    EXPECT_LT((arm.handPosition(sol) - p).norm(), 1e-6) << "trial " << trial;
  }
}

// The full spec: FK of uniformly random postures within the limits -> IK from the task's rest
// posture -> FK. Every target is reachable within the limits by construction, so the documented
// "not reachable within the joint limits" must never be thrown.
//
// EXPECTED TO FAIL with core as of this writing: about 11% of such targets are reported
// unreachable (229 of 2000 with seed 21). Two causes in ArmModel::solveIkFrom: the null-space
// pull toward `rest` together with the clamp to the limits stalls the solve with a joint pinned
// at a limit (residuals of mm to cm), and the fixed damping of 0.02 m converges too slowly near
// the workspace boundary (residuals ~1e-5 m after 300 iterations). See the test report.
TEST(ArmModel, IkFindsEveryReachableTarget) {
  const ArmModel arm = ArmModel::hoap3();
  const ReachingTask task = ReachingTask::paperDefault();
  Rng rng(21);
  int failures = 0;
  std::string first;
  constexpr int kTrials = 300;
  for (int trial = 0; trial < kTrials; ++trial) {
    const Eigen::VectorXd q = randomPosture(arm.limits(), rng);
    const Eigen::Vector3d p = arm.handPosition(q);
    try {
      const Eigen::VectorXd sol = arm.inverseKinematics(p, task.rest);
      EXPECT_LT((arm.handPosition(sol) - p).norm(), 1e-6) << "trial " << trial;
    } catch (const InputError& e) {
      if (failures++ == 0) first = e.what();
    }
  }
  EXPECT_EQ(failures, 0) << failures << " of " << kTrials
                         << " reachable targets reported unreachable; first: " << first;
}

TEST(ArmModel, IkSolvesTheTaskTarget) {
  const ArmModel arm = ArmModel::hoap3();
  const ReachingTask task = ReachingTask::paperDefault();
  const Eigen::VectorXd goal = task.goalPosture(arm);
  EXPECT_LT((arm.handPosition(goal) - task.target).norm(), 1e-6);
  EXPECT_TRUE(arm.limits().contains(goal));
}

TEST(ArmModel, IkTargetOutOfReachThrows) {
  const ArmModel arm = ArmModel::hoap3();
  const Eigen::Vector3d far(0.5, 0.0, 0.0);  // 0.5 m from the shoulder, the arm reaches 0.282 m
  try {
    arm.inverseKinematics(far, Eigen::VectorXd::Zero(4));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("out of reach"));
  }
}

TEST(ArmModel, IkRejectsBadArguments) {
  const ArmModel arm = ArmModel::hoap3();
  EXPECT_THROW(arm.inverseKinematics(Eigen::Vector3d(0.1, 0, -0.1), Eigen::VectorXd::Zero(3)),
               std::invalid_argument);
  IkOptions bad;
  bad.tolerance = 0.0;
  std::string why;
  EXPECT_FALSE(bad.isValid(&why));
  EXPECT_THAT(why, ::testing::HasSubstr("tolerance"));
  EXPECT_TRUE(IkOptions{}.isValid(nullptr));
  EXPECT_THROW(arm.inverseKinematics(Eigen::Vector3d(0.1, 0, -0.1), Eigen::VectorXd::Zero(4), bad),
               std::invalid_argument);
}

TEST(ArmModel, ForwardKinematicsChecksSize) {
  const ArmModel arm = ArmModel::hoap3();
  ArmData data(arm);
  EXPECT_THROW(arm.forwardKinematics(Eigen::VectorXd::Zero(5), data), std::invalid_argument);
}

// ---- The limit factor L ----

JointLimits testLimits() {
  JointLimits l;
  l.lower = Eigen::VectorXd::Constant(1, -1.0);
  l.upper = Eigen::VectorXd::Constant(1, 2.0);
  l.margin = 0.25;
  return l;
}

TEST(JointLimits, FactorIsOneInTheMiddle) {
  const JointLimits l = testLimits();
  for (double q : {-0.7, 0.0, 0.5, 1.7})
    for (double dir : {-1.0, 1.0}) EXPECT_EQ(l.factor(0, q, dir), 1.0) << q << " " << dir;
}

TEST(JointLimits, FactorIsZeroAtTheLimitWhenMovingTowardIt) {
  const JointLimits l = testLimits();
  EXPECT_EQ(l.factor(0, 2.0, +1.0), 0.0);
  EXPECT_EQ(l.factor(0, -1.0, -1.0), 0.0);
  // Beyond the limit too (it can only be reached by clamping error, but must not push further).
  EXPECT_EQ(l.factor(0, 2.1, +0.5), 0.0);
}

TEST(JointLimits, FactorIsOneWhenMovingAway) {
  const JointLimits l = testLimits();
  EXPECT_EQ(l.factor(0, 2.0, -1.0), 1.0);
  EXPECT_EQ(l.factor(0, -1.0, +1.0), 1.0);
  EXPECT_EQ(l.factor(0, 1.9, -1e-3), 1.0);
}

TEST(JointLimits, FactorIsContinuousAndMonotoneInTheBand) {
  const JointLimits l = testLimits();
  // Smoothstep over a band of 0.25 rad has slope at most 1.5 / 0.25 = 6 per rad.
  constexpr double dq = 1e-4;
  for (double dir : {-1.0, 1.0}) {
    double prev = l.factor(0, -1.0, dir);
    for (double q = -1.0 + dq; q <= 2.0 + 1e-12; q += dq) {
      const double f = l.factor(0, q, dir);
      ASSERT_GE(f, 0.0);
      ASSERT_LE(f, 1.0);
      ASSERT_LE(std::abs(f - prev), 6.0 * dq * 1.0001) << "jump at q = " << q << " dir " << dir;
      // Moving up, L falls toward the upper limit; moving down, it rises away from the lower one.
      if (dir > 0) {
        ASSERT_LE(f, prev + 1e-15) << q;
      } else {
        ASSERT_GE(f, prev - 1e-15) << q;
      }
      prev = f;
    }
  }
  // Strictly inside the band, strictly between 0 and 1.
  EXPECT_GT(l.factor(0, 1.9, +1.0), 0.0);
  EXPECT_LT(l.factor(0, 1.9, +1.0), 1.0);
  EXPECT_NEAR(l.factor(0, 2.0 - 0.125, +1.0), 0.5, 1e-12);  // smoothstep(1/2) = 1/2
}

// With a goal: a goal outside the band changes nothing; a goal inside it moves the start of the
// band toward that limit to the goal itself (issue 17: the DS crawled toward goals in the band).
TEST(JointLimits, AGoalOutsideTheBandLeavesTheFactorAlone) {
  const JointLimits l = testLimits();
  for (double goal : {-0.5, 0.0, 1.0, 1.74})
    for (double q = -1.0; q <= 2.0; q += 0.01)
      for (double dir : {-1.0, 1.0})
        ASSERT_EQ(l.factor(0, q, dir, goal), l.factor(0, q, dir)) << q << " " << dir << " " << goal;
}

TEST(JointLimits, AGoalInTheBandIsReachedAtFullSpeed) {
  const JointLimits l = testLimits();  // band 0.25 rad inside [-1, 2]
  const double goal = 1.9;             // 0.1 rad below the upper limit
  // Up to the goal, no slowing: the old factor was already < 1 from 1.75 on.
  for (double q : {1.0, 1.76, 1.85, 1.9}) EXPECT_EQ(l.factor(0, q, +1.0, goal), 1.0) << q;
  EXPECT_LT(l.factor(0, 1.85, +1.0), 0.7);  // smoothstep(0.6) = 0.648
  // Beyond the goal, the smoothstep over [goal, limit]: 1/2 half way, 0 at the limit.
  EXPECT_NEAR(l.factor(0, 1.95, +1.0, goal), 0.5, 1e-12);
  EXPECT_EQ(l.factor(0, 2.0, +1.0, goal), 0.0);
  // Continuous, at most 1.5 / 0.1 per rad.
  double prev = 1.0;
  for (double q = 1.5; q <= 2.0; q += 1e-4) {
    const double f = l.factor(0, q, +1.0, goal);
    ASSERT_LE(std::abs(f - prev), 15.0 * 1e-4 * 1.0001) << q;
    ASSERT_LE(f, prev + 1e-15) << q;
    prev = f;
  }
  // Near the lower limit, mirrored.
  EXPECT_EQ(l.factor(0, -0.95, -1.0, -0.95), 1.0);
  EXPECT_NEAR(l.factor(0, -0.975, -1.0, -0.95), 0.5, 1e-12);
  // Moving away from the limit is never slowed, and a goal exactly at the limit leaves only the
  // clamp.
  EXPECT_EQ(l.factor(0, 1.99, -1.0, goal), 1.0);
  EXPECT_EQ(l.factor(0, 1.99, +1.0, 2.0), 1.0);
}

TEST(JointLimits, UnboundedIsOneEverywhereAndContainsEverything) {
  const JointLimits l = JointLimits::unbounded(3);
  EXPECT_EQ(l.dim(), 3);
  for (double q : {-1e9, 0.0, 1e9})
    for (double dir : {-1.0, 1.0}) EXPECT_EQ(l.factor(1, q, dir), 1.0);
  EXPECT_TRUE(l.contains(Eigen::Vector3d(-1e300, 0, 1e300)));
}

TEST(JointLimits, ContainsRespectsTolerance) {
  const JointLimits l = testLimits();
  EXPECT_TRUE(l.contains(Eigen::VectorXd::Constant(1, 2.0)));
  EXPECT_FALSE(l.contains(Eigen::VectorXd::Constant(1, 2.0 + 1e-9)));
  EXPECT_TRUE(l.contains(Eigen::VectorXd::Constant(1, 2.0 + 1e-9), 1e-8));
  EXPECT_FALSE(l.contains(Eigen::VectorXd::Constant(1, std::nan(""))));
}

TEST(JointLimits, Hoap3BandFitsInsideEveryJoint) {
  const ArmModel arm = ArmModel::hoap3();
  const JointLimits& l = arm.limits();
  EXPECT_GT(l.margin, 0.0);
  EXPECT_LE(2 * l.margin, (l.upper - l.lower).minCoeff());
}

}  // namespace
}  // namespace imitate
