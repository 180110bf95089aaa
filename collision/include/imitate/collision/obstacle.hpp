// Static obstacles of a scene: boxes, spheres and capsules placed in the world. The collision
// world turns them into FCL shapes; the scene loader reads them from YAML.
#pragma once

#include <Eigen/Geometry>
#include <string>

namespace imitate {

enum class ShapeType { kBox, kSphere, kCapsule };

/// "box", "sphere" or "capsule".
const char* shapeTypeName(ShapeType type);
/// Inverse of shapeTypeName; throws InputError listing the valid names for an unknown one.
ShapeType parseShapeType(const std::string& name);

/// Rotation of roll-pitch-yaw angles [rad]: R = Rz(yaw) Ry(pitch) Rx(roll) (fixed world axes
/// x, then y, then z), the URDF convention.
Eigen::Matrix3d rpyToRotation(const Eigen::Vector3d& rpy);

/// The largest coordinate or size a scene's geometry may have [m]: beyond it FCL's GJK fails
/// (a 1e26 m box made it throw inside a distance query), and no robot scene comes near it.
inline constexpr double kMaxSceneExtent = 1e4;

struct Obstacle {
  std::string name;  ///< unique within a scene
  ShapeType type = ShapeType::kBox;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< centre of the shape [m, world]
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();     ///< orientation, roll-pitch-yaw [rad]
  Eigen::Vector3d size = Eigen::Vector3d::Zero();    ///< box edge lengths along local x, y, z [m]
  double radius = 0.0;                               ///< sphere or capsule radius [m]
  double length = 0.0;  ///< capsule: length of its cylinder along local z, caps excluded [m]

  static Obstacle box(std::string name, const Eigen::Vector3d& center, const Eigen::Vector3d& size,
                      const Eigen::Vector3d& rpy = Eigen::Vector3d::Zero());
  static Obstacle sphere(std::string name, const Eigen::Vector3d& center, double radius);
  static Obstacle capsule(std::string name, const Eigen::Vector3d& center, double radius,
                          double length, const Eigen::Vector3d& rpy = Eigen::Vector3d::Zero());

  /// World pose of the shape's local frame (origin at `center`, axes rotated by `rpy`).
  Eigen::Isometry3d pose() const;
  /// Radius of the smallest sphere about `center` that holds the shape [m].
  double boundingRadius() const;
  /// Checks a non-empty name, finite numbers and positive sizes of the fields the type uses, all
  /// within kMaxSceneExtent.
  bool isValid(std::string* error) const;

  bool operator==(const Obstacle& other) const;
  bool operator!=(const Obstacle& other) const { return !(*this == other); }
};

}  // namespace imitate
