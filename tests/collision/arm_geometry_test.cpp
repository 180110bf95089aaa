// Tests of the arm's collision geometry: the documented HOAP-3 defaults and validation.
#include "imitate/collision/arm_geometry.hpp"

#include <gmock/gmock.h>

#include <gtest/gtest.h>
#include <cmath>

namespace imitate {
namespace {

using ::testing::HasSubstr;

TEST(ArmGeometryTest, Hoap3DefaultsAreTheDocumentedOnes) {
  const ArmGeometry g = ArmGeometry::hoap3();
  ASSERT_EQ(g.links.size(), 3u);
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  EXPECT_EQ(g.links[0],
            LinkShape::capsule("upper_arm", 2, o, Eigen::Vector3d(0, 0, -0.111), 0.025));
  EXPECT_EQ(g.links[1], LinkShape::capsule("forearm", 3, o, Eigen::Vector3d(0, 0, -0.171), 0.020));
  EXPECT_EQ(g.links[2], LinkShape::sphere("hand", 3, Eigen::Vector3d(0, 0, -0.171), 0.025));
  EXPECT_TRUE(g.links[2].isSphere());
  EXPECT_TRUE(g.self_pairs.empty());
  EXPECT_EQ(g.find("forearm"), 1);
  EXPECT_EQ(g.find("elbow"), -1);
  EXPECT_DOUBLE_EQ(g.handRadius(ArmModel::hoap3()), 0.025);
  std::string why;
  EXPECT_TRUE(g.isValid(ArmModel::hoap3(), &why)) << why;
}

TEST(ArmGeometryTest, ShapesSitWhereForwardKinematicsPutsTheirBody) {
  // The HOAP-3 capsules join the joint origins and the hand point ArmData::points holds.
  const ArmModel arm = ArmModel::hoap3();
  const ArmGeometry g = ArmGeometry::hoap3();
  ArmData d(arm);
  arm.forwardKinematics((Eigen::VectorXd(4) << 0.4, -0.3, 0.5, -0.9).finished(), d);
  EXPECT_EQ(d.frames[2] * g.links[0].a, d.points.col(2));
  EXPECT_LT((d.frames[2] * g.links[0].b - d.points.col(3)).norm(), 1e-15);
  EXPECT_EQ(d.frames[3] * g.links[1].b, d.points.col(4));
  EXPECT_EQ(d.frames[3] * g.links[2].a, d.points.col(4));
}

TEST(ArmGeometryTest, BoundingCapsulesContainBoxesAndCylinders) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.1, 0, 0);
  pose.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const LinkShape box = LinkShape::box("b", 0, pose, Eigen::Vector3d(0.02, 0.08, 0.04));
  Eigen::Vector3d a, b;
  double r = 0.0;
  box.boundingCapsule(a, b, r);
  EXPECT_NEAR((b - a).norm(), 0.08, 1e-15);       // the longest edge
  EXPECT_NEAR(r, std::hypot(0.01, 0.02), 1e-15);  // half-diagonal of the other two
  const LinkShape cyl = LinkShape::cylinder("c", 0, pose, 0.03, 0.2);
  cyl.boundingCapsule(a, b, r);
  EXPECT_NEAR((b - a).norm(), 0.2, 1e-15);
  EXPECT_NEAR((0.5 * (a + b) - pose.translation()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(((b - a).normalized() - pose.linear().col(2)).norm(), 0.0, 1e-12);
  EXPECT_EQ(r, 0.03);
}

TEST(ArmGeometryTest, ValidationNamesTheProblem) {
  const ArmModel arm = ArmModel::hoap3();
  std::string why;
  ArmGeometry g = ArmGeometry::hoap3();
  g.links[1].body = 4;
  EXPECT_FALSE(g.isValid(arm, &why));
  EXPECT_THAT(why, HasSubstr("-1..3"));
  g = ArmGeometry::hoap3();
  g.links[2].radius = 0.0;
  EXPECT_FALSE(g.isValid(arm, &why));
  EXPECT_THAT(why, HasSubstr("radius"));
  g = ArmGeometry::hoap3();
  g.links[2].name = "forearm";
  EXPECT_FALSE(g.isValid(arm, &why));
  EXPECT_THAT(why, HasSubstr("duplicate"));
  g = ArmGeometry::hoap3();
  g.self_pairs = {{1, 2}};  // forearm and hand share the elbow's frame
  EXPECT_FALSE(g.isValid(arm, &why));
  EXPECT_THAT(why, HasSubstr("one body"));
  g.self_pairs = {{0, 3}};
  EXPECT_FALSE(g.isValid(arm, &why));
  g.self_pairs = {{0, 2}, {0, 2}};
  EXPECT_FALSE(g.isValid(arm, &why));
  EXPECT_THAT(why, HasSubstr("duplicate"));
  g = ArmGeometry::hoap3();
  g.links[0].b.x() = std::nan("");
  EXPECT_FALSE(g.isValid(arm, &why));
  EXPECT_THAT(why, HasSubstr("non-finite"));
  EXPECT_FALSE(ArmGeometry{}.isValid(arm, &why));
}

}  // namespace
}  // namespace imitate
