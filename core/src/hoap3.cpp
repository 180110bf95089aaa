// Every number of the default HOAP-3-like right arm, in one place (DESIGN.md, "The arm").
#include "imitate/core/arm_model.hpp"

namespace imitate {

namespace {
constexpr double kDeg = M_PI / 180.0;
// Fujitsu HOAP-3 manual, right arm, degrees; the manual advises software limits 1 degree inside.
constexpr double kSoftMargin = 1.0;
constexpr double kUpperArm = 0.111;  // shoulder to elbow [m]
constexpr double kForearm = 0.171;   // elbow to hand [m]
}  // namespace

ArmModel ArmModel::hoap3(const Eigen::Isometry3d& base) {
  auto joint = [](const char* name, Eigen::Vector3d offset, Eigen::Vector3d axis, double lo_deg,
                  double hi_deg) {
    JointSpec j;
    j.name = name;
    j.offset = offset;
    j.axis = axis;
    j.lower = (lo_deg + kSoftMargin) * kDeg;
    j.upper = (hi_deg - kSoftMargin) * kDeg;
    return j;
  };
  // World axes: x forward, y left, z up; at q = 0 the arm hangs down (-z).
  // Positive pitch swings the arm forward and up; positive roll brings it in toward the body
  // (+y), negative roll lifts it out to the right; yaw turns about the upper arm; negative elbow
  // angles flex the forearm forward.
  std::vector<JointSpec> joints{
      joint("shoulder_pitch", Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitY(), -91, 151),
      joint("shoulder_roll", Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), -96, 1),
      joint("shoulder_yaw", Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ(), -91, 91),
      joint("elbow", Eigen::Vector3d(0, 0, -kUpperArm), Eigen::Vector3d::UnitY(), -115, 1),
  };
  return ArmModel("hoap3_right_arm", std::move(joints), Eigen::Vector3d(0, 0, -kForearm), base);
}

}  // namespace imitate
