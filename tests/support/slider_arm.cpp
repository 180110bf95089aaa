#include "support/slider_arm.hpp"

#include "imitate/collision/collision_world.hpp"
#include "imitate/collision/obstacle.hpp"

namespace imitate::test {

namespace {
Eigen::Isometry3d posed(const Eigen::Vector3d& t, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = rpyToRotation(rpy);
  p.translation() = t;
  return p;
}
}  // namespace

std::shared_ptr<const CollisionWorld> sliderArmWorld() {
  JointSpec yaw, pitch, slide, wrist;
  yaw.name = "yaw";
  yaw.offset = Eigen::Vector3d(0, 0, 0.1);
  pitch.name = "pitch";
  pitch.offset = Eigen::Vector3d(0, 0, 0.2);
  pitch.rotation = rpyToRotation(Eigen::Vector3d(M_PI / 2, 0, 0));
  pitch.lower = -2.2;
  pitch.upper = 2.2;
  slide.name = "slide";
  slide.type = JointType::kPrismatic;
  slide.axis = Eigen::Vector3d::UnitX();
  slide.offset = Eigen::Vector3d(0.2, 0, 0);
  slide.lower = 0.0;
  slide.upper = 0.15;
  wrist.name = "wrist";
  wrist.offset = Eigen::Vector3d(0.05, 0, 0);
  wrist.rotation = rpyToRotation(Eigen::Vector3d(1.3, -0.2, 0.1));
  wrist.lower = -3.0;
  wrist.upper = 3.0;
  ArmModel arm("slider", {yaw, pitch, slide, wrist}, Eigen::Vector3d(0.25, 0, 0),
               posed(Eigen::Vector3d(0.05, -0.02, 0.0), Eigen::Vector3d(0, 0, 0.3)));
  ArmGeometry g;
  g.links = {
      LinkShape::capsule("upper", 1, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.2, 0, 0), 0.03),
      LinkShape::capsule("slider", 2, Eigen::Vector3d(-0.05, 0, 0), Eigen::Vector3d(0.05, 0, 0),
                         0.025),
      LinkShape::capsule("finger", 3, Eigen::Vector3d(0.05, 0.02, 0),
                         Eigen::Vector3d(0.22, 0.02, 0.02), 0.015),
      LinkShape::sphere("hand", 3, Eigen::Vector3d(0.25, 0, 0), 0.03)};
  std::vector<Obstacle> obstacles{
      Obstacle::box("block", Eigen::Vector3d(0.3, 0.15, 0.35), Eigen::Vector3d(0.08, 0.12, 0.05),
                    Eigen::Vector3d(0.3, -0.2, 0.5)),
      Obstacle::sphere("ball", Eigen::Vector3d(0.05, 0.35, 0.45), 0.05),
      Obstacle::capsule("rod", Eigen::Vector3d(-0.2, -0.25, 0.3), 0.02, 0.3,
                        Eigen::Vector3d(0.4, 1.2, 0.0))};
  return std::make_shared<const CollisionWorld>(std::move(arm), std::move(g), std::move(obstacles));
}

}  // namespace imitate::test
