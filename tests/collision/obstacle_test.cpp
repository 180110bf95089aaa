// Tests of the obstacle shapes: type names, the roll-pitch-yaw convention, poses, bounding
// radii and validation.
#include "imitate/collision/obstacle.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "imitate/core/error.hpp"

namespace imitate {
namespace {

using ::testing::HasSubstr;

TEST(ObstacleTest, ShapeTypeNamesRoundTrip) {
  for (ShapeType t : {ShapeType::kBox, ShapeType::kSphere, ShapeType::kCapsule})
    EXPECT_EQ(parseShapeType(shapeTypeName(t)), t);
}

TEST(ObstacleTest, UnknownShapeTypeListsTheValidOnes) {
  try {
    parseShapeType("cylinder");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'cylinder'"));
    EXPECT_THAT(e.what(), HasSubstr("box, sphere, capsule"));
  }
}

TEST(ObstacleTest, RpyIsYawPitchRollAboutFixedAxes) {
  const double r = 0.3, p = -0.4, y = 1.1;
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_TRUE(rpyToRotation(Eigen::Vector3d(r, p, y)).isApprox(expected, 1e-15));
  // Yaw alone turns x toward y.
  const Eigen::Vector3d x =
      rpyToRotation(Eigen::Vector3d(0, 0, M_PI / 2)) * Eigen::Vector3d::UnitX();
  EXPECT_NEAR((x - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-15);
}

TEST(ObstacleTest, PoseHasCentreAndRotation) {
  const Obstacle o = Obstacle::box("b", Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0.1, 0.2, 0.3),
                                   Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(o.pose().translation(), Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(o.pose().linear().isApprox(rpyToRotation(o.rpy), 1e-15));
}

TEST(ObstacleTest, BoundingRadii) {
  EXPECT_DOUBLE_EQ(
      Obstacle::box("b", Eigen::Vector3d::Zero(), Eigen::Vector3d(2, 3, 6)).boundingRadius(), 3.5);
  EXPECT_DOUBLE_EQ(Obstacle::sphere("s", Eigen::Vector3d::Zero(), 0.2).boundingRadius(), 0.2);
  EXPECT_DOUBLE_EQ(Obstacle::capsule("c", Eigen::Vector3d::Zero(), 0.1, 0.4).boundingRadius(), 0.3);
}

TEST(ObstacleTest, ValidationNamesTheProblem) {
  std::string why;
  EXPECT_TRUE(Obstacle::sphere("s", Eigen::Vector3d::Zero(), 0.1).isValid(&why)) << why;
  EXPECT_FALSE(Obstacle::sphere("s", Eigen::Vector3d::Zero(), 0.0).isValid(&why));
  EXPECT_THAT(why, HasSubstr("radius"));
  EXPECT_FALSE(
      Obstacle::box("b", Eigen::Vector3d::Zero(), Eigen::Vector3d(0.1, -0.1, 0.1)).isValid(&why));
  EXPECT_THAT(why, HasSubstr("size"));
  EXPECT_FALSE(Obstacle::capsule("c", Eigen::Vector3d::Zero(), 0.1, 0.0).isValid(&why));
  EXPECT_THAT(why, HasSubstr("length"));
  EXPECT_FALSE(Obstacle::sphere("", Eigen::Vector3d::Zero(), 0.1).isValid(&why));
  EXPECT_THAT(why, HasSubstr("name"));
  EXPECT_FALSE(Obstacle::sphere("s", Eigen::Vector3d(0, std::nan(""), 0), 0.1).isValid(&why));
  EXPECT_THAT(why, HasSubstr("center"));
}

}  // namespace
}  // namespace imitate

namespace imitate {
namespace {

// Sizes and positions beyond kMaxSceneExtent are refused by name (a 1e26 m box, found by the
// scene_yaml fuzzer, made FCL's GJK throw inside a distance query).
TEST(ObstacleTest, AbsurdExtentsAreRefused) {
  std::string why;
  EXPECT_TRUE(
      Obstacle::box("b", Eigen::Vector3d::Zero(), Eigen::Vector3d(0.1, 9000.0, 0.1)).isValid(&why))
      << why;
  EXPECT_FALSE(
      Obstacle::box("b", Eigen::Vector3d::Zero(), Eigen::Vector3d(0.1, 1e26, 0.1)).isValid(&why));
  EXPECT_NE(why.find("obstacle 'b': size is too large"), std::string::npos) << why;
  EXPECT_FALSE(Obstacle::sphere("s", Eigen::Vector3d(0.0, 2e4, 0.0), 0.1).isValid(&why));
  EXPECT_NE(why.find("center"), std::string::npos) << why;
  EXPECT_FALSE(Obstacle::capsule("c", Eigen::Vector3d::Zero(), 0.1, 1e5).isValid(&why));
  EXPECT_NE(why.find("length"), std::string::npos) << why;
}

}  // namespace
}  // namespace imitate
