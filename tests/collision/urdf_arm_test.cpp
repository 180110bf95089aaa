// Tests of the URDF/SRDF arm loader against independent truth: the Panda's facts checked with an
// independent parser (collision/robots/panda/README.md), transform compositions written out here
// from the URDF's own numbers, central finite differences, the SRDF's disable_collisions list
// counted by hand, and the built-in HOAP-3 arm written as URDF (tests/data/hoap3.urdf), which
// must load into exactly ArmModel::hoap3() and ArmGeometry::hoap3(). Bad files must give an
// InputError naming the file and the element.
#include "imitate/collision/urdf_arm.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <set>

#include "imitate/collision/collision_world.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/collision/scene_contact.hpp"
#include "imitate/core/default_model.hpp"
#include "imitate/core/error.hpp"
#include "imitate/core/problem.hpp"
#include "imitate/core/random.hpp"

namespace imitate {
namespace {

using ::testing::HasSubstr;

const std::string kPandaDir = IMITATE_SOURCE_DIR "/collision/robots/panda/";
const std::string kHoap3Urdf = IMITATE_SOURCE_DIR "/tests/data/hoap3.urdf";

// URDF's origin: translation xyz, then rotation rpy = Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Isometry3d origin(double x, double y, double z, double roll = 0, double pitch = 0,
                         double yaw = 0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

Eigen::Isometry3d rotation(double angle, const Eigen::Vector3d& axis) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(angle, axis));
}

Eigen::Isometry3d translation(const Eigen::Vector3d& v) {
  return Eigen::Isometry3d(Eigen::Translation3d(v));
}

// Uniform postures within the limits (a continuous joint within one turn).
Eigen::VectorXd randomPosture(const ArmModel& arm, std::mt19937& rng) {
  Eigen::VectorXd q(arm.dof());
  for (int i = 0; i < arm.dof(); ++i) {
    const double lo = std::isfinite(arm.limits().lower[i]) ? arm.limits().lower[i] : -M_PI;
    const double hi = std::isfinite(arm.limits().upper[i]) ? arm.limits().upper[i] : M_PI;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

double poseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

// The 6 x n Jacobian against central differences of the hand point (rows 0-2) and of the last
// joint frame's orientation (rows 3-5, the rotation vector of R(q + h) R(q - h)^T over 2h).
void expectJacobianMatchesFiniteDifferences(const ArmModel& arm, const Eigen::VectorXd& q) {
  ArmData data(arm), plus(arm), minus(arm);
  arm.computeJacobian(q, data);
  const int n = arm.dof();
  const double h = 1e-6;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    arm.forwardKinematics(qp, plus);
    arm.forwardKinematics(qm, minus);
    const Eigen::Vector3d linear = (plus.points.col(n) - minus.points.col(n)) / (2 * h);
    const Eigen::AngleAxisd turn(plus.frames.back().linear() *
                                 minus.frames.back().linear().transpose());
    const Eigen::Vector3d angular = turn.angle() * turn.axis() / (2 * h);
    EXPECT_LT((data.jacobian.block<3, 1>(0, i) - linear).norm(), 1e-8)
        << arm.joints()[i].name << ": " << data.jacobian.block<3, 1>(0, i).transpose() << " vs "
        << linear.transpose();
    EXPECT_LT((data.jacobian.block<3, 1>(3, i) - angular).norm(), 1e-8)
        << arm.joints()[i].name << ": " << data.jacobian.block<3, 1>(3, i).transpose() << " vs "
        << angular.transpose();
  }
}

bool hasPair(const ArmGeometry& g, const std::string& a, const std::string& b) {
  const int i = g.find(a), k = g.find(b);
  for (const auto& p : g.self_pairs)
    if ((p.first == i && p.second == k) || (p.first == k && p.second == i)) return true;
  return false;
}

// ---- the Panda ---------------------------------------------------------------------------------

// The Panda's joint origins as written in panda.urdf (xyz, rpy); every joint turns about its z.
struct Origin {
  double x, y, z, roll, pitch, yaw;
};
constexpr double kHalfPi = 1.5707963267948966;  // as written in the URDF
const Origin kPandaJoints[7] = {{0, 0, 0.333, 0, 0, 0},
                                {0, 0, 0, -kHalfPi, 0, 0},
                                {0, -0.316, 0, kHalfPi, 0, 0},
                                {0.0825, 0, 0, kHalfPi, 0, 0},
                                {-0.0825, 0.384, 0, -kHalfPi, 0, 0},
                                {0, 0, 0, kHalfPi, 0, 0},
                                {0.088, 0, 0, kHalfPi, 0, 0}};
// panda_link7 -> panda_link8 -> panda_hand -> panda_hand_tcp (fixed joints).
Eigen::Isometry3d pandaLink7ToHand() {
  return origin(0, 0, 0.107) * origin(0, 0, 0, 0, 0, -0.7853981633974483);
}
Eigen::Isometry3d pandaLink7ToTcp() { return pandaLink7ToHand() * origin(0, 0, 0.1034); }

const Eigen::VectorXd& pandaDefault() {
  static const Eigen::VectorXd q =
      (Eigen::VectorXd(7) << 0, -0.785398, 0, -2.35619, 0, 1.5707, 0.785398).finished();
  return q;
}

TEST(UrdfArmTest, PandaJointsAndLimitsAreTheDocumentedOnes) {
  const UrdfArm panda = pandaArm();
  const ArmModel& arm = panda.arm;
  EXPECT_EQ(arm.name(), "panda");
  ASSERT_EQ(arm.dof(), 7);
  const double lower[7] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
  const double upper[7] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  for (int i = 0; i < 7; ++i) {
    const JointSpec& j = arm.joints()[i];
    EXPECT_EQ(j.name, "panda_joint" + std::to_string(i + 1));
    EXPECT_EQ(j.type, JointType::kRevolute);
    EXPECT_EQ(j.axis, Eigen::Vector3d::UnitZ());
    EXPECT_EQ(j.lower, lower[i]) << j.name;
    EXPECT_EQ(j.upper, upper[i]) << j.name;
    // Nothing folds into the arm joints' origins: the URDF's numbers, unchanged.
    const Origin& o = kPandaJoints[i];
    EXPECT_EQ(j.offset, Eigen::Vector3d(o.x, o.y, o.z)) << j.name;
  }
  EXPECT_EQ(arm.joints()[0].rotation, Eigen::Matrix3d::Identity());  // rpy 0 0 0: exactly
  EXPECT_EQ(panda.urdf_source, "<builtin panda>");
  EXPECT_EQ(panda.srdf_source, "<builtin panda>");
  EXPECT_EQ(panda.disabled_pairs.size(), 35u);
  EXPECT_EQ(panda.disabled_pairs.front(),
            (std::pair<std::string, std::string>("panda_hand", "panda_leftfinger")));
}

TEST(UrdfArmTest, PandaDefaultPostureAndToolPoint) {
  const UrdfArm panda = pandaArm();
  ASSERT_EQ(panda.postures.count("default"), 1u);
  EXPECT_EQ(panda.postures.at("default"), pandaDefault());
  ArmData data(panda.arm);
  panda.arm.forwardKinematics(pandaDefault(), data);
  EXPECT_LT((data.points.col(7) - Eigen::Vector3d(0.3069, 0, 0.4869)).norm(), 1e-3)
      << data.points.col(7).transpose();
  const Eigen::Isometry3d tool = panda.arm.toolPose(data);
  EXPECT_LT((tool.translation() - data.points.col(7)).norm(), 1e-15);
  EXPECT_LT((tool.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-3)
      << tool.linear().col(2).transpose();
  EXPECT_LT((panda.arm.handPosition(pandaDefault()) - data.points.col(7)).norm(), 1e-15);
}

TEST(UrdfArmTest, PandaForwardKinematicsIsTheUrdfTransformComposition) {
  UrdfArmOptions options;
  options.base = origin(0.3, -0.2, 0.75, 0.1, -0.2, 1.0);
  const UrdfArm panda = pandaArm(options);
  ArmData data(panda.arm);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = randomPosture(panda.arm, rng);
    panda.arm.forwardKinematics(q, data);
    Eigen::Isometry3d frame = options.base;
    for (int i = 0; i < 7; ++i) {
      const Origin& o = kPandaJoints[i];
      frame = frame * origin(o.x, o.y, o.z, o.roll, o.pitch, o.yaw) *
              rotation(q[i], Eigen::Vector3d::UnitZ());
      EXPECT_LT(poseError(data.frames[i], frame), 1e-12) << "joint " << i + 1;
      EXPECT_LT((data.points.col(i) - frame.translation()).norm(), 1e-12);
    }
    const Eigen::Isometry3d tcp = frame * pandaLink7ToTcp();
    EXPECT_LT(poseError(panda.arm.toolPose(data), tcp), 1e-12);
    EXPECT_LT((data.points.col(7) - tcp.translation()).norm(), 1e-12);
  }
}

TEST(UrdfArmTest, PandaJacobianMatchesFiniteDifferences) {
  const UrdfArm panda = pandaArm();
  std::mt19937 rng(11);
  for (int trial = 0; trial < 3; ++trial)
    expectJacobianMatchesFiniteDifferences(panda.arm, randomPosture(panda.arm, rng));
  expectJacobianMatchesFiniteDifferences(panda.arm, pandaDefault());
}

TEST(UrdfArmTest, PandaShapesAreThirteenCapsulesFingersIncluded) {
  const UrdfArm panda = pandaArm();
  const ArmGeometry& g = panda.geometry;
  const std::vector<std::pair<std::string, int>> expected = {
      {"panda_link0", -1},     {"panda_link1", 0},   {"panda_link2", 1},   {"panda_link3", 2},
      {"panda_link4", 3},      {"panda_link5#0", 4}, {"panda_link5#1", 4}, {"panda_link6", 5},
      {"panda_link7#0", 6},    {"panda_link7#1", 6}, {"panda_hand", 6},    {"panda_leftfinger", 6},
      {"panda_rightfinger", 6}};
  ASSERT_EQ(g.links.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(g.links[i].name, expected[i].first);
    EXPECT_EQ(g.links[i].body, expected[i].second) << expected[i].first;
    EXPECT_EQ(g.links[i].type, LinkShapeType::kCapsule) << expected[i].first;
  }
  EXPECT_EQ(g.links[6].link, "panda_link5");
  std::string why;
  EXPECT_TRUE(g.isValid(panda.arm, &why)) << why;

  // The capsule ends are the sphere centres as written, a the nearer to the link's origin.
  const LinkShape& link0 = g.links[0];  // cylinder rpy (0, pi/2, 0) between x = -0.06 and -0.09
  EXPECT_EQ(link0.a, Eigen::Vector3d(-0.06, 0, 0.06));
  EXPECT_EQ(link0.b, Eigen::Vector3d(-0.09, 0, 0.06));
  EXPECT_EQ(link0.radius, 0.09);
  const LinkShape& link7b = g.links[9];  // cylinder rpy (1.57, 0, -0.785): within the tolerance
  EXPECT_EQ(link7b.a, Eigen::Vector3d(0.036464466, 0.036464466, 0.09));
  EXPECT_EQ(link7b.b, Eigen::Vector3d(0.043535534, 0.043535534, 0.09));
  EXPECT_EQ(link7b.radius, 0.045);
  // The hand hangs from link 7 through two fixed joints; equidistant spheres: document order.
  const Eigen::Isometry3d hand = pandaLink7ToHand();
  EXPECT_LT((g.links[10].a - hand * Eigen::Vector3d(0, -0.075, 0.03)).norm(), 1e-15);
  EXPECT_LT((g.links[10].b - hand * Eigen::Vector3d(0, 0.075, 0.03)).norm(), 1e-15);
  // The fingers, off the chain, at the SRDF default opening 0.001 m (the right one mimics).
  const Eigen::Isometry3d left =
      hand * origin(0, 0, 0.0584) * translation(0.001 * Eigen::Vector3d::UnitY());
  const Eigen::Isometry3d right =
      hand * origin(0, 0, 0.0584) * translation(0.001 * -Eigen::Vector3d::UnitY());
  EXPECT_LT((g.links[11].a - left * Eigen::Vector3d(0, 0.015, 0.015)).norm(), 1e-15);
  EXPECT_LT((g.links[11].b - left * Eigen::Vector3d(0, 0.015, 0.045)).norm(), 1e-15);
  EXPECT_LT((g.links[12].a - right * Eigen::Vector3d(0, -0.015, 0.015)).norm(), 1e-15);
  EXPECT_LT((g.links[12].b - right * Eigen::Vector3d(0, -0.015, 0.045)).norm(), 1e-15);
  EXPECT_EQ(g.links[11].radius, 0.015);
}

TEST(UrdfArmTest, CapsuleToleranceDecidesWhatMerges) {
  // link7's small cylinder and the hand's are rotated by 1.57, not pi/2: their end caps miss
  // the spheres by ~4e-6 m and ~6e-5 m, so at 1e-6 each stays a cylinder and two spheres.
  UrdfArmOptions options;
  options.capsule_tolerance = 1e-6;
  const ArmGeometry g = pandaArm(options).geometry;
  EXPECT_EQ(g.links.size(), 17u);
  const int k = g.find("panda_link7#1");
  ASSERT_GE(k, 0);
  EXPECT_EQ(g.links[k].type, LinkShapeType::kCylinder);
  EXPECT_EQ(g.links[k + 1].type, LinkShapeType::kSphere);
  EXPECT_EQ(g.links[k + 2].type, LinkShapeType::kSphere);
  EXPECT_EQ(g.links[k + 2].name, "panda_link7#3");
  EXPECT_EQ(g.links[g.find("panda_link7#0")].type, LinkShapeType::kCapsule);
  EXPECT_EQ(g.links[g.find("panda_hand#0")].type, LinkShapeType::kCylinder);
}

TEST(UrdfArmTest, PandaSelfPairsSkipAdjacentBodiesAndTheSrdfList) {
  const UrdfArm panda = pandaArm();
  const ArmGeometry& g = panda.geometry;
  std::set<std::pair<std::string, std::string>> disabled;
  for (const auto& d : panda.disabled_pairs) {
    disabled.insert(d);
    disabled.emplace(d.second, d.first);
  }
  for (const auto& [i, k] : g.self_pairs) {
    ASSERT_LT(i, k);
    EXPECT_GE(std::abs(g.links[i].body - g.links[k].body), 2)
        << g.links[i].name << " - " << g.links[k].name;
    EXPECT_EQ(disabled.count({g.links[i].link, g.links[k].link}), 0u)
        << g.links[i].name << " - " << g.links[k].name;
  }
  // Counted by hand from panda.srdf: link pairs two or more bodies apart and not disabled are
  // link0, link1 and link2 each with link5 (2 shapes), link6, link7 (2), hand and both fingers
  // (8 shape pairs each), and link5 (2 shapes) with both fingers (4): 28. link3 and link4 are
  // disabled against everything that far away.
  EXPECT_EQ(g.self_pairs.size(), 28u);
  EXPECT_TRUE(hasPair(g, "panda_link1", "panda_link5#0"));
  EXPECT_TRUE(hasPair(g, "panda_link1", "panda_link5#1"));
  EXPECT_TRUE(hasPair(g, "panda_link0", "panda_hand"));
  EXPECT_TRUE(hasPair(g, "panda_link5#1", "panda_rightfinger"));
  EXPECT_FALSE(hasPair(g, "panda_link0", "panda_link1"));       // adjacent, and disabled
  EXPECT_FALSE(hasPair(g, "panda_link0", "panda_link2"));       // disabled ("Never")
  EXPECT_FALSE(hasPair(g, "panda_link5#0", "panda_link7#0"));   // disabled ("Default")
  EXPECT_FALSE(hasPair(g, "panda_link7#0", "panda_hand"));      // same body
  EXPECT_FALSE(hasPair(g, "panda_link6", "panda_leftfinger"));  // adjacent bodies
  UrdfArmOptions options;
  options.self_collision = false;
  EXPECT_TRUE(pandaArm(options).geometry.self_pairs.empty());
}

TEST(UrdfArmTest, ShippedFilesLoadLikeTheBuiltInPanda) {
  const UrdfArm built_in = pandaArm();
  const UrdfArm loaded = loadUrdfArm(kPandaDir + "panda.urdf", kPandaDir + "panda.srdf");
  EXPECT_EQ(loaded.urdf_source, kPandaDir + "panda.urdf");
  EXPECT_EQ(loaded.arm.jointNames(), built_in.arm.jointNames());
  EXPECT_EQ(loaded.geometry.links, built_in.geometry.links);
  EXPECT_EQ(loaded.geometry.self_pairs, built_in.geometry.self_pairs);
  EXPECT_EQ(loaded.postures, built_in.postures);
  EXPECT_EQ(loaded.arm.tip().matrix(), built_in.arm.tip().matrix());
  // Without the SRDF nothing names the end effector: the leaf behind the most movable joints
  // is a finger (7 arm joints + panda_finger_joint1; the right finger's joint is a mimic).
  const UrdfArm bare = loadUrdfArm(kPandaDir + "panda.urdf", "");
  EXPECT_EQ(bare.arm.dof(), 8);
  EXPECT_EQ(bare.arm.joints().back().name, "panda_finger_joint1");
  EXPECT_EQ(bare.arm.joints().back().type, JointType::kPrismatic);
  EXPECT_TRUE(bare.postures.empty());
  EXPECT_TRUE(bare.srdf_source.empty());
}

// ---- a small arm with every joint kind ----------------------------------------------------------

// A prismatic, a continuous and a revolute joint, with fixed joints before, between and after
// them, and rotated origins.
const char* const kMixedUrdf = R"(<?xml version="1.0"?>
<robot name="mixed">
  <link name="root">
    <collision><origin xyz="0 0 0.01"/><geometry><box size="0.3 0.2 0.02"/></geometry></collision>
  </link>
  <link name="mount"/>
  <link name="carriage">
    <collision>
      <origin xyz="0 0 0.02" rpy="0.1 0 0"/>
      <geometry><cylinder radius="0.03" length="0.08"/></geometry>
    </collision>
  </link>
  <link name="spacer">
    <collision><origin xyz="0.02 0 0"/><geometry><box size="0.04 0.05 0.06"/></geometry></collision>
  </link>
  <link name="rotor">
    <collision><origin xyz="0 0 0.05"/><geometry><sphere radius="0.02"/></geometry></collision>
  </link>
  <link name="bracket"/>
  <link name="wrist"/>
  <link name="tool">
    <collision><geometry><sphere radius="0.015"/></geometry></collision>
  </link>
  <joint name="base_mount" type="fixed">
    <parent link="root"/><child link="mount"/>
    <origin xyz="0.1 0 0.2" rpy="0 0 0.3"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="mount"/><child link="carriage"/>
    <origin xyz="0 0 0.05" rpy="0.2 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.2" upper="0.3" effort="10" velocity="1"/>
  </joint>
  <joint name="spacer_joint" type="fixed">
    <parent link="carriage"/><child link="spacer"/>
    <origin xyz="0.1 0 0" rpy="0 0.4 0"/>
  </joint>
  <joint name="spin" type="continuous">
    <parent link="spacer"/><child link="rotor"/>
    <origin xyz="0 0 0.1" rpy="0.1 0.2 0.3"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="bracket_joint" type="fixed">
    <parent link="rotor"/><child link="bracket"/>
    <origin xyz="0.05 0 0"/>
  </joint>
  <joint name="wrist_joint" type="revolute">
    <parent link="bracket"/><child link="wrist"/>
    <origin xyz="0 0.1 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="wrist"/><child link="tool"/>
    <origin xyz="0 0 0.08" rpy="0 0.5 0"/>
  </joint>
</robot>
)";

UrdfArm mixedArm(const UrdfArmOptions& options = {}) {
  return parseUrdfArm(kMixedUrdf, "mixed.urdf", "", "", options);
}

TEST(UrdfArmTest, FixedJointsFoldIntoTheNextOriginAndTheTip) {
  UrdfArmOptions options;
  options.base = origin(0, 0.5, 0.1, 0, 0, 0.7);
  const UrdfArm mixed = mixedArm(options);
  const ArmModel& arm = mixed.arm;
  ASSERT_EQ(arm.dof(), 3);
  EXPECT_EQ(arm.jointNames(), (std::vector<std::string>{"slide", "spin", "wrist_joint"}));
  EXPECT_EQ(arm.joints()[0].type, JointType::kPrismatic);
  EXPECT_EQ(arm.joints()[0].lower, -0.2);
  EXPECT_EQ(arm.joints()[0].upper, 0.3);
  EXPECT_EQ(arm.joints()[1].type, JointType::kRevolute);
  EXPECT_EQ(arm.joints()[1].lower, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(arm.joints()[1].upper, std::numeric_limits<double>::infinity());
  // Only translations fold into the wrist: its rotation stays exactly the identity.
  EXPECT_EQ(arm.joints()[2].rotation, Eigen::Matrix3d::Identity());
  EXPECT_EQ(arm.joints()[2].offset, Eigen::Vector3d(0.05, 0.1, 0));

  const Eigen::Isometry3d mount = origin(0.1, 0, 0.2, 0, 0, 0.3);
  const Eigen::Isometry3d spacer = origin(0.1, 0, 0, 0, 0.4, 0);
  ArmData data(arm);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = randomPosture(arm, rng);
    arm.forwardKinematics(q, data);
    const Eigen::Isometry3d f0 = options.base * mount * origin(0, 0, 0.05, 0.2, 0, 0) *
                                 translation(q[0] * Eigen::Vector3d::UnitZ());
    const Eigen::Isometry3d f1 =
        f0 * spacer * origin(0, 0, 0.1, 0.1, 0.2, 0.3) * rotation(q[1], Eigen::Vector3d::UnitY());
    const Eigen::Isometry3d f2 =
        f1 * origin(0.05, 0, 0) * origin(0, 0.1, 0) * rotation(q[2], Eigen::Vector3d::UnitX());
    EXPECT_LT(poseError(data.frames[0], f0), 1e-12);
    EXPECT_LT(poseError(data.frames[1], f1), 1e-12);
    EXPECT_LT(poseError(data.frames[2], f2), 1e-12);
    EXPECT_LT(poseError(arm.toolPose(data), f2 * origin(0, 0, 0.08, 0, 0.5, 0)), 1e-12);
  }

  // Shapes by body, then link: root's box on the base, carriage's cylinder and spacer's box on
  // the slide, rotor's sphere on the spin joint, the tool's sphere on the wrist.
  const ArmGeometry& g = mixed.geometry;
  ASSERT_EQ(g.links.size(), 5u);
  EXPECT_EQ(g.links[0].name, "root");
  EXPECT_EQ(g.links[0].type, LinkShapeType::kBox);
  EXPECT_EQ(g.links[0].body, -1);
  EXPECT_EQ(g.links[0].size, Eigen::Vector3d(0.3, 0.2, 0.02));
  EXPECT_EQ(g.links[0].pose.matrix(), origin(0, 0, 0.01).matrix());
  EXPECT_EQ(g.links[1].name, "carriage");
  EXPECT_EQ(g.links[1].type, LinkShapeType::kCylinder);
  EXPECT_EQ(g.links[1].body, 0);
  EXPECT_EQ(g.links[1].radius, 0.03);
  EXPECT_EQ(g.links[1].length, 0.08);
  EXPECT_LT(poseError(g.links[1].pose, origin(0, 0, 0.02, 0.1, 0, 0)), 1e-15);
  EXPECT_EQ(g.links[2].name, "spacer");
  EXPECT_EQ(g.links[2].body, 0);
  EXPECT_LT(poseError(g.links[2].pose, spacer * origin(0.02, 0, 0)), 1e-15);
  EXPECT_EQ(g.links[3].name, "rotor");
  EXPECT_EQ(g.links[3].type, LinkShapeType::kSphere);
  EXPECT_EQ(g.links[3].body, 1);
  EXPECT_EQ(g.links[3].a, Eigen::Vector3d(0, 0, 0.05));
  EXPECT_EQ(g.links[4].name, "tool");
  EXPECT_EQ(g.links[4].body, 2);
  EXPECT_LT((g.links[4].a - Eigen::Vector3d(0, 0, 0.08)).norm(), 1e-15);
  // Two or more bodies apart: root-rotor, root-tool, carriage-tool, spacer-tool.
  EXPECT_EQ(g.self_pairs, (std::vector<std::pair<int, int>>{{0, 3}, {0, 4}, {1, 4}, {2, 4}}));
}

TEST(UrdfArmTest, MixedJacobianMatchesFiniteDifferences) {
  const UrdfArm mixed = mixedArm();
  std::mt19937 rng(5);
  for (int trial = 0; trial < 3; ++trial)
    expectJacobianMatchesFiniteDifferences(mixed.arm, randomPosture(mixed.arm, rng));
}

// ---- HOAP-3 ------------------------------------------------------------------------------------

TEST(UrdfArmTest, Hoap3UrdfIsExactlyTheBuiltInArm) {
  const UrdfArm loaded = loadUrdfArm(kHoap3Urdf, "");
  const ArmModel expected = ArmModel::hoap3();
  const ArmModel& arm = loaded.arm;
  EXPECT_EQ(arm.name(), expected.name());
  ASSERT_EQ(arm.dof(), expected.dof());
  for (int i = 0; i < arm.dof(); ++i) {
    const JointSpec& a = arm.joints()[i];
    const JointSpec& e = expected.joints()[i];
    EXPECT_EQ(a.name, e.name);
    EXPECT_EQ(a.offset, e.offset) << a.name;
    EXPECT_EQ(a.axis, e.axis) << a.name;
    EXPECT_EQ(a.rotation, e.rotation) << a.name;
    EXPECT_EQ(a.type, e.type) << a.name;
    EXPECT_EQ(a.lower, e.lower) << a.name;
    EXPECT_EQ(a.upper, e.upper) << a.name;
  }
  EXPECT_EQ(arm.limits().lower, expected.limits().lower);
  EXPECT_EQ(arm.limits().upper, expected.limits().upper);
  EXPECT_EQ(arm.limits().margin, expected.limits().margin);
  EXPECT_EQ(arm.reach(), expected.reach());
  EXPECT_EQ(arm.handOffset(), expected.handOffset());
  EXPECT_EQ(arm.tip().matrix(), expected.tip().matrix());
  ArmData a(arm), e(expected);
  std::mt19937 rng(13);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = randomPosture(expected, rng);
    arm.computeJacobian(q, a);
    expected.computeJacobian(q, e);
    EXPECT_EQ(a.points, e.points);
    EXPECT_EQ(a.jacobian, e.jacobian);
    for (int i = 0; i < arm.dof(); ++i) EXPECT_EQ(a.frames[i].matrix(), e.frames[i].matrix());
  }
  const ArmGeometry hoap3 = ArmGeometry::hoap3();
  EXPECT_EQ(loaded.geometry.links, hoap3.links);
  for (size_t i = 0; i < hoap3.links.size() && i < loaded.geometry.links.size(); ++i) {
    const LinkShape& l = loaded.geometry.links[i];
    const LinkShape& h = hoap3.links[i];
    EXPECT_EQ(l.name, h.name);
    EXPECT_EQ(l.body, h.body) << l.name;
    EXPECT_EQ(l.type, h.type) << l.name;
    EXPECT_EQ(l.a, h.a) << l.name;
    EXPECT_EQ(l.b, h.b) << l.name;
    EXPECT_EQ(l.radius, h.radius) << l.name;
  }
  EXPECT_TRUE(loaded.geometry.self_pairs.empty());
  EXPECT_TRUE(hoap3.self_pairs.empty());
}

// ---- bad input ---------------------------------------------------------------------------------

// Throws an InputError and returns its message (fails the test otherwise).
template <typename F>
std::string inputError(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
    return "";
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

// root -> j1 -> a -> j2 -> b, a sphere on b; `j1` and `j2` are the joints' XML bodies.
std::string twoJoints(const std::string& j1, const std::string& j2,
                      const std::string& b_collision =
                          "<collision><geometry><sphere radius=\"0.1\"/></geometry></collision>") {
  return R"(<robot name="two">
  <link name="root"/>
  <link name="a"/>
  <link name="b">)" +
         b_collision + R"(</link>
  <joint name="j1" )" +
         j1 + R"(<parent link="root"/><child link="a"/></joint>
  <joint name="j2" )" +
         j2 + R"(<parent link="a"/><child link="b"/></joint>
</robot>
)";
}
const std::string kRevolute =
    R"(type="revolute"><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>)";
const std::string kFixed = R"(type="fixed"><origin xyz="0 0 0.1"/>)";

UrdfArm parse(const std::string& urdf, const std::string& name, const std::string& srdf = "",
              const UrdfArmOptions& options = {}) {
  return parseUrdfArm(urdf, name, srdf, srdf.empty() ? "" : "test.srdf", options);
}

// The paper scene with the URDF HOAP-3 in place of the built-in arm: every rollout (the learned
// model's, and noisy ones from all 23 starts, with the FCL contact model blocking) is the same,
// bit for bit.
TEST(UrdfArmTest, Hoap3UrdfGivesIdenticalRollouts) {
  const Scene builtin = Scene::paperDefault();
  Scene urdf = builtin;
  UrdfArm loaded = loadUrdfArm(kHoap3Urdf, "");
  urdf.arm = loaded.arm;
  urdf.geometry = loaded.geometry;
  const VelocityModel model = learnDefaultModel(builtin.arm, builtin.task);
  EXPECT_EQ(velocityModelToJson(learnDefaultModel(urdf.arm, urdf.task)),
            velocityModelToJson(model));
  auto problemOn = [&](const Scene& s, int start) {
    auto world = std::make_shared<const CollisionWorld>(s);
    return std::make_unique<Problem>(std::make_shared<const ArmModel>(s.arm), model,
                                     ProblemOptions::paper(), s.task.startPostures(s.arm)[start],
                                     s.task.goalPosture(s.arm),
                                     std::make_shared<SceneContactModel>(world));
  };
  Rng rng(17);
  for (int start = 0; start < builtin.task.startCount(); ++start) {
    const auto a = problemOn(builtin, start), b = problemOn(urdf, start);
    auto wa = a->makeWorkspace();
    auto wb = b->makeWorkspace();
    Eigen::MatrixXd noise(a->dim(), a->steps());
    for (int i = 0; i < noise.size(); ++i) noise.data()[i] = 0.05 * rng.normal();
    for (const bool noisy : {false, true}) {
      const Rollout& ra = noisy ? a->evaluate(a->initialParameters(), noise, *wa)
                                : a->evaluate(a->initialParameters(), *wa);
      const Rollout& rb = noisy ? b->evaluate(b->initialParameters(), noise, *wb)
                                : b->evaluate(b->initialParameters(), *wb);
      EXPECT_TRUE(ra.traj.q == rb.traj.q) << "start " << start + 1;
      EXPECT_EQ(ra.reward.total, rb.reward.total) << "start " << start + 1;
      EXPECT_EQ(ra.collided, rb.collided);
      EXPECT_EQ(ra.min_clearance, rb.min_clearance);
    }
  }
}

TEST(UrdfArmTest, TheTwoJointFixtureLoads) {
  const UrdfArm arm = parse(twoJoints(kRevolute, kFixed), "ok.urdf");
  EXPECT_EQ(arm.arm.dof(), 1);
  EXPECT_EQ(arm.arm.handOffset(), Eigen::Vector3d(0, 0, 0.1));
}

TEST(UrdfArmTest, UrdfThatDoesNotParseNamesTheFile) {
  const std::string msg =
      inputError([] { parse("<robot name=\"x\"><link name=\"a\">", "broken.urdf"); });
  EXPECT_THAT(msg, HasSubstr("broken.urdf"));
  EXPECT_THAT(msg, HasSubstr("does not parse"));
  // A joint whose child link does not exist: urdfdom's reason is passed on.
  const std::string dangling = inputError([] {
    parse(R"(<robot name="x"><link name="a"/><joint name="j" type="fixed">
      <parent link="a"/><child link="ghost"/></joint></robot>)",
          "dangling.urdf");
  });
  EXPECT_THAT(dangling, HasSubstr("dangling.urdf"));
  EXPECT_THAT(dangling, HasSubstr("ghost"));
}

TEST(UrdfArmTest, UnknownOrUnconnectedLinksAreErrors) {
  UrdfArmOptions options;
  options.base_link = "nope";
  EXPECT_THAT(inputError([&] { pandaArm(options); }),
              HasSubstr("<builtin panda>: base link 'nope' is not a link of robot 'panda'"));
  options = {};
  options.tip_link = "nope";
  EXPECT_THAT(inputError([&] { pandaArm(options); }), HasSubstr("tip link 'nope'"));
  options.base_link = "panda_link3";
  options.tip_link = "panda_link1";
  EXPECT_THAT(inputError([&] { pandaArm(options); }),
              HasSubstr("<builtin panda>: chain does not connect: 'panda_link1' is not below "
                        "'panda_link3'"));
}

TEST(UrdfArmTest, ChainJointsMustBeSupportedAndLimited) {
  // No <limit>: urdfdom rejects the file, naming the joint.
  std::string msg = inputError(
      [] { parse(twoJoints(R"(type="revolute"><axis xyz="0 0 1"/>)", kFixed), "nolimit.urdf"); });
  EXPECT_THAT(msg, HasSubstr("nolimit.urdf"));
  EXPECT_THAT(msg, HasSubstr("j1"));
  // lower >= upper (a <limit> without lower and upper means 0 and 0).
  msg = inputError([] {
    parse(twoJoints(R"(type="revolute"><limit lower="1" upper="1" effort="1" velocity="1"/>)",
                    kFixed),
          "badlimit.urdf");
  });
  EXPECT_THAT(msg, HasSubstr("badlimit.urdf:"));
  EXPECT_THAT(msg, HasSubstr("joint 'j1': <limit> needs finite lower < upper"));
  msg = inputError([] {
    parse(twoJoints(R"(type="prismatic"><limit effort="1" velocity="1"/>)", kFixed),
          "nolimits.urdf");
  });
  EXPECT_THAT(msg, HasSubstr("joint 'j1': <limit>"));
  // A mimic joint on the chain.
  msg = inputError([] {
    parse(twoJoints(kRevolute, kRevolute + R"(<mimic joint="j1" multiplier="2"/>)"), "mimic.urdf");
  });
  EXPECT_THAT(msg, HasSubstr("mimic.urdf:"));
  EXPECT_THAT(msg, HasSubstr("joint 'j2': a mimic joint"));
  // Floating and planar joints on the chain.
  msg = inputError([] { parse(twoJoints(R"(type="floating">)", kRevolute), "floating.urdf"); });
  EXPECT_THAT(msg, HasSubstr("floating.urdf:"));
  EXPECT_THAT(msg, HasSubstr("joint 'j1': a floating joint on the chain is not supported"));
  msg = inputError(
      [] { parse(twoJoints(kRevolute, R"(type="planar"><axis xyz="0 0 1"/>)"), "planar.urdf"); });
  EXPECT_THAT(msg, HasSubstr("joint 'j2': a planar joint"));
  // Only fixed joints.
  msg = inputError([] { parse(twoJoints(kFixed, kFixed), "rigid.urdf"); });
  EXPECT_THAT(msg, HasSubstr("rigid.urdf: the chain 'root' -> 'b' has no movable"));
  // A zero axis.
  msg = inputError(
      [] { parse(twoJoints(R"(type="continuous"><axis xyz="0 0 0"/>)", kFixed), "axis.urdf"); });
  EXPECT_THAT(msg, HasSubstr("joint 'j1': <axis>"));
}

TEST(UrdfArmTest, MeshesAndBadSizesAreErrors) {
  std::string msg = inputError([] {
    parse(twoJoints(kRevolute, kFixed,
                    R"(<collision><geometry><mesh filename="b.stl"/></geometry></collision>)"),
          "mesh.urdf");
  });
  EXPECT_THAT(msg, HasSubstr("mesh.urdf:"));
  EXPECT_THAT(msg, HasSubstr("link 'b': mesh geometry 'b.stl' is not supported (use spheres, "
                             "boxes, cylinders or capsules)"));
  msg = inputError([] {
    parse(twoJoints(kRevolute, kFixed,
                    R"(<collision><geometry><sphere radius="0"/></geometry></collision>)"),
          "zero.urdf");
  });
  EXPECT_THAT(msg, HasSubstr("zero.urdf:"));
  EXPECT_THAT(msg, HasSubstr("link 'b': sphere radius must be positive"));
  msg = inputError([] {
    parse(twoJoints(kRevolute, kFixed,
                    R"(<collision><geometry><box size="0.1 -0.1 0.1"/></geometry></collision>)"),
          "box.urdf");
  });
  EXPECT_THAT(msg, HasSubstr("link 'b': box size y must be positive"));
}

TEST(UrdfArmTest, NonFiniteNumbersAreErrors) {
  std::string msg = inputError(
      [] { parse(twoJoints(kRevolute, R"(type="fixed"><origin xyz="0 0 nan"/>)"), "nan.urdf"); });
  EXPECT_THAT(msg, HasSubstr("nan.urdf"));
  EXPECT_THAT(msg, HasSubstr("j2"));
  msg = inputError([] {
    parse(twoJoints(R"(type="revolute"><limit lower="-inf" upper="1" effort="1" velocity="1"/>)",
                    kFixed),
          "inf.urdf");
  });
  EXPECT_THAT(msg, HasSubstr("inf.urdf"));
  EXPECT_THAT(msg, HasSubstr("j1"));
  msg = inputError([] {
    parse(twoJoints(kRevolute, kFixed,
                    R"(<collision><geometry><sphere radius="inf"/></geometry></collision>)"),
          "radius.urdf");
  });
  // urdfdom drops a <collision> it cannot read and carries on: its logged reason is an error.
  EXPECT_THAT(msg, HasSubstr("radius.urdf: urdfdom rejected part of the URDF"));
  EXPECT_THAT(msg, HasSubstr("[b]"));
  msg = inputError([] {
    parse(twoJoints(kRevolute, kFixed), "ok.urdf",
          R"(<robot name="two"><group_state name="home" group="arm">
               <joint name="j1" value="nan"/></group_state></robot>)");
  });
  EXPECT_THAT(msg, HasSubstr("test.srdf:2: group_state 'home': joint 'j1': value 'nan' is not "
                             "a finite number"));
}

TEST(UrdfArmTest, SrdfErrorsNameTheFileAndTheElement) {
  const std::string urdf = twoJoints(kRevolute, kFixed);
  std::string msg = inputError([&] { parse(urdf, "ok.urdf", "<robot><group_state"); });
  EXPECT_THAT(msg, HasSubstr("test.srdf"));
  EXPECT_THAT(msg, HasSubstr("the SRDF does not parse"));
  msg = inputError([&] {
    parse(urdf, "ok.urdf",
          R"(<robot name="two">
  <group_state name="home" group="arm"><joint name="jx" value="0"/></group_state>
</robot>)");
  });
  EXPECT_THAT(msg, HasSubstr("test.srdf:2: group_state 'home': joint 'jx' is not a joint of "
                             "robot 'two' of ok.urdf"));
  msg = inputError([&] {
    parse(urdf, "ok.urdf",
          R"(<robot name="two">
  <disable_collisions link1="a" link2="lx" reason="Never"/>
</robot>)");
  });
  EXPECT_THAT(msg, HasSubstr("test.srdf:2: disable_collisions: link 'lx' is not a link"));
  msg = inputError([&] {
    parse(urdf, "ok.urdf", R"(<robot name="two"><end_effector name="e" group="g"/></robot>)");
  });
  EXPECT_THAT(msg, HasSubstr("test.srdf:1: <end_effector>: attribute 'parent_link' is missing"));
  msg = inputError([&] {
    parse(urdf, "ok.urdf",
          R"(<robot name="two"><group_state name="far" group="arm">
               <joint name="j1" value="2"/></group_state></robot>)");
  });
  EXPECT_THAT(msg, HasSubstr("test.srdf:2: group_state 'far': joint 'j1': value 2 is outside"));
}

TEST(UrdfArmTest, SrdfPosturesAndEndEffector) {
  // Two leaves equally deep: without a tip link the choice is an error listing both ...
  const std::string fork = R"(<robot name="fork">
  <link name="root"/><link name="left"><collision><geometry><sphere radius="0.1"/></geometry>
  </collision></link><link name="right"/>
  <joint name="jl" type="continuous"><parent link="root"/><child link="left"/></joint>
  <joint name="jr" type="continuous"><parent link="root"/><child link="right"/></joint>
</robot>)";
  const std::string msg = inputError([&] { parse(fork, "fork.urdf"); });
  EXPECT_THAT(msg, HasSubstr("fork.urdf: no tip link given: the leaves 'left', 'right'"));
  // ... which the SRDF's end effector settles; a state's missing chain joints are at 0.
  const UrdfArm arm = parse(fork, "fork.urdf", R"(<robot name="fork">
  <group_state name="turned" group="g"><joint name="jr" value="0.5"/></group_state>
  <group_state name="other" group="g"><joint name="jl" value="0.25"/></group_state>
  <end_effector name="e" parent_link="right" group="g"/>
</robot>)");
  EXPECT_EQ(arm.arm.jointNames(), std::vector<std::string>{"jr"});
  EXPECT_EQ(arm.postures.at("turned"), Eigen::VectorXd::Constant(1, 0.5));
  EXPECT_EQ(arm.postures.at("other"), Eigen::VectorXd::Zero(1));
  // The off-chain sphere on `left` rides on the base.
  ASSERT_EQ(arm.geometry.links.size(), 1u);
  EXPECT_EQ(arm.geometry.links[0].body, -1);
}

TEST(UrdfArmTest, LoadNamesAMissingFile) {
  EXPECT_THAT(inputError([] { loadUrdfArm("/nonexistent/arm.urdf", ""); }),
              HasSubstr("/nonexistent/arm.urdf"));
  EXPECT_THAT(inputError([] { loadUrdfArm(kHoap3Urdf, "/nonexistent/arm.srdf"); }),
              HasSubstr("/nonexistent/arm.srdf"));
}

}  // namespace
}  // namespace imitate

namespace imitate {
namespace {

// Self-collision on the Panda: its SRDF default posture is free, a posture folded onto itself
// collides, and a pair the SRDF disables (panda_link5 / panda_link7, "Default": they overlap
// at the default posture) is ignored.
TEST(UrdfArmSelfCollisionTest, PandaDefaultIsFreeFoldedCollidesDisabledPairsIgnored) {
  const UrdfArm panda = pandaArm();
  const CollisionWorld world(panda.arm, panda.geometry, {});
  auto ws = world.makeWorkspace();
  const Eigen::VectorXd home = panda.postures.at("default");
  EXPECT_FALSE(world.collides(home, ws));
  EXPECT_GT(world.distance(home, ws).self_distance, 0.0);
  // Shoulder back, elbow fully bent, wrist turned back toward the shoulder.
  const Eigen::VectorXd folded =
      (Eigen::VectorXd(7) << 0.0, 1.2, 0.0, -3.0, 0.0, 3.7, 0.0).finished();
  EXPECT_TRUE(world.collides(folded, ws));
  const DistanceResult d = world.distance(folded, ws);
  EXPECT_LT(d.self_distance, 0.0);
  EXPECT_EQ(d.distance, std::numeric_limits<double>::infinity());  // no obstacles at all
  // Every shape pair of link5 and link7, which the SRDF disables, added back by hand.
  ArmGeometry all = panda.geometry;
  std::vector<int> link5, link7;
  for (size_t i = 0; i < all.links.size(); ++i) {
    if (all.links[i].linkName() == "panda_link5") link5.push_back(static_cast<int>(i));
    if (all.links[i].linkName() == "panda_link7") link7.push_back(static_cast<int>(i));
  }
  ASSERT_EQ(link5.size(), 2u);
  ASSERT_EQ(link7.size(), 2u);
  for (const auto& [i, j] : panda.geometry.self_pairs) {
    const bool disabled =
        (std::count(link5.begin(), link5.end(), i) && std::count(link7.begin(), link7.end(), j)) ||
        (std::count(link7.begin(), link7.end(), i) && std::count(link5.begin(), link5.end(), j));
    EXPECT_FALSE(disabled) << all.links[i].name << " / " << all.links[j].name;
  }
  for (int i : link5)
    for (int j : link7) all.self_pairs.emplace_back(std::min(i, j), std::max(i, j));
  const CollisionWorld unfiltered(panda.arm, all, {});
  auto wu = unfiltered.makeWorkspace();
  // Bending the wrist (joint 6) from the default posture, link7 meets link5 somewhere: there the
  // unfiltered world collides and the SRDF-filtered one does not.
  int found = 0;
  for (double q6 = -0.0175; q6 <= 3.7525; q6 += 0.05) {
    Eigen::VectorXd q = home;
    q[5] = q6;
    if (unfiltered.collides(q, wu) && !world.collides(q, ws)) {
      ++found;
      EXPECT_LT(unfiltered.distance(q, wu).self_distance, 0.0);
      EXPECT_GT(world.distance(q, ws).self_distance, 0.0);
    }
  }
  EXPECT_GT(found, 0);
}

}  // namespace
}  // namespace imitate
