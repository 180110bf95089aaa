// The arm's collision geometry: shapes attached rigidly to the arm's bodies (its base and the
// frame of each joint, as forward kinematics computes them), and the pairs of shapes checked
// against each other for self-collision.
//
// Spheres and capsules are the fast path: every query on them has a closed form or an exact FCL
// routine. Boxes and cylinders (from URDF) go to FCL as themselves; the closed-form culling sees
// them through their bounding capsule.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "imitate/core/arm_model.hpp"

namespace imitate {

/// HOAP-3 link radii [m]: the one place these numbers live. The upper arm and the hand are
/// about 5 cm thick, the forearm about 4 cm.
inline constexpr double kHoap3UpperArmRadius = 0.025;  ///< capsule shoulder -> elbow
inline constexpr double kHoap3ForearmRadius = 0.020;   ///< capsule elbow -> hand point
inline constexpr double kHoap3HandRadius = 0.025;      ///< sphere about the hand point

enum class LinkShapeType { kSphere, kCapsule, kBox, kCylinder };

/// "sphere", "capsule", "box" or "cylinder".
const char* linkShapeTypeName(LinkShapeType type);

/// One collision shape on one body of the arm. Body -1 is the arm's base (world pose
/// ArmModel::base()); body i is the frame of joint i (ArmData::frames[i]), which moves with
/// joints 0..i.
struct LinkShape {
  std::string name;  ///< unique among the arm's shapes (e.g. "forearm", "panda_link5#1")
  /// The URDF link the shape belongs to (self-collision pairs and SRDF filters are per link);
  /// empty means `name`.
  std::string link;
  int body = -1;
  LinkShapeType type = LinkShapeType::kCapsule;
  /// Sphere: centre `a`. Capsule: the segment a-b. In the body frame [m].
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0.0;  ///< sphere, capsule and cylinder radius [m]
  /// Box and cylinder: the shape's centre pose in the body frame (a cylinder's axis is its z).
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box edge lengths [m]
  double length = 0.0;                             ///< cylinder length [m]

  static LinkShape sphere(std::string name, int body, const Eigen::Vector3d& center, double radius);
  static LinkShape capsule(std::string name, int body, const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b, double radius);
  static LinkShape box(std::string name, int body, const Eigen::Isometry3d& pose,
                       const Eigen::Vector3d& size);
  static LinkShape cylinder(std::string name, int body, const Eigen::Isometry3d& pose,
                            double radius, double length);

  bool isSphere() const { return type == LinkShapeType::kSphere; }
  /// Sphere or capsule: the shapes with closed-form distances.
  bool isRound() const { return type == LinkShapeType::kSphere || type == LinkShapeType::kCapsule; }
  const std::string& linkName() const { return link.empty() ? name : link; }
  /// A capsule containing the shape, in the body frame: the shape itself for spheres (a == b)
  /// and capsules; for a box, its longest axis and the half-diagonal of the other two; for a
  /// cylinder, its axis (length/2 either side of its centre) and its radius.
  void boundingCapsule(Eigen::Vector3d& a, Eigen::Vector3d& b, double& radius) const;
  bool operator==(const LinkShape& o) const;
};

struct ArmGeometry {
  std::vector<LinkShape> links;
  /// Shape pairs checked against each other (indices into `links`, first < second). Pairs on
  /// the same body never need checking (they never move relative to each other).
  std::vector<std::pair<int, int>> self_pairs;

  /// HOAP-3 right arm (ArmModel::hoap3()): "upper_arm" capsule shoulder -> elbow on the
  /// shoulder-yaw frame (body 2), radius kHoap3UpperArmRadius; "forearm" capsule elbow -> hand
  /// point on the elbow frame (body 3), kHoap3ForearmRadius; "hand" sphere about the hand point
  /// (body 3), kHoap3HandRadius. No self-collision pairs (the model has no torso).
  static ArmGeometry hoap3();

  /// Index of the shape called `name`, -1 if none.
  int find(const std::string& name) const;
  /// How far the geometry about the hand point reaches beyond it [m]: the largest radius of the
  /// round shapes on the last body whose core comes within their radius of the hand point
  /// (HOAP-3: the hand sphere's radius), 0 if none.
  double handRadius(const ArmModel& arm) const;
  /// Checks at least one shape, unique non-empty names, bodies in -1..arm.dof()-1, positive
  /// finite sizes, finite poses, and self pairs in range, ordered, distinct and on different
  /// bodies.
  bool isValid(const ArmModel& arm, std::string* error) const;
};

}  // namespace imitate
