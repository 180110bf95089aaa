// Tests of the arm's collision geometry: the documented HOAP-3 defaults and validation.
#include "imitate/collision/arm_geometry.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace imitate {
namespace {

using ::testing::HasSubstr;

TEST(ArmGeometryTest, Hoap3DefaultsAreTheDocumentedOnes) {
  const ArmGeometry g = ArmGeometry::hoap3();
  ASSERT_EQ(g.links.size(), 3u);
  EXPECT_EQ(g.links[0], (LinkShape{"upper_arm", 2, 3, 0.025}));
  EXPECT_EQ(g.links[1], (LinkShape{"forearm", 3, 4, 0.020}));
  EXPECT_EQ(g.links[2], (LinkShape{"hand", 4, 4, 0.025}));
  EXPECT_TRUE(g.links[2].isSphere());
  EXPECT_EQ(g.find("forearm"), 1);
  EXPECT_EQ(g.find("elbow"), -1);
  EXPECT_DOUBLE_EQ(g.handRadius(ArmModel::hoap3()), 0.025);
  std::string why;
  EXPECT_TRUE(g.isValid(ArmModel::hoap3(), &why)) << why;
}

TEST(ArmGeometryTest, CapsulesMustJoinPointsOfOneRigidBody) {
  // Shoulder (point 2) to hand (point 4): its length changes with the elbow angle.
  ArmGeometry g;
  g.links = {{"shoulder_to_hand", 2, 4, 0.02}};
  std::string why;
  EXPECT_FALSE(g.isValid(ArmModel::hoap3(), &why));
  EXPECT_THAT(why, HasSubstr("rigid"));
  // Point 0 to point 3 spans joints 1 and 2, but their offsets are zero: still rigid.
  g.links = {{"upper", 0, 3, 0.02}};
  EXPECT_TRUE(g.isValid(ArmModel::hoap3(), &why)) << why;
}

TEST(ArmGeometryTest, ValidationNamesTheProblem) {
  const ArmModel arm = ArmModel::hoap3();
  std::string why;
  ArmGeometry g = ArmGeometry::hoap3();
  g.links[1].to_point = 5;
  EXPECT_FALSE(g.isValid(arm, &why));
  EXPECT_THAT(why, HasSubstr("0..4"));
  g = ArmGeometry::hoap3();
  g.links[2].radius = 0.0;
  EXPECT_FALSE(g.isValid(arm, &why));
  EXPECT_THAT(why, HasSubstr("radius"));
  g = ArmGeometry::hoap3();
  g.links[2].name = "forearm";
  EXPECT_FALSE(g.isValid(arm, &why));
  EXPECT_THAT(why, HasSubstr("duplicate"));
  EXPECT_FALSE(ArmGeometry{}.isValid(arm, &why));
}

}  // namespace
}  // namespace imitate
