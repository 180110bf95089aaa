// The arm's collision geometry: one capsule (or sphere) per link, placed between two of the
// points forward kinematics computes (ArmData::points: joint origins 0..n-1, hand point n).
#pragma once

#include <string>
#include <vector>

#include "imitate/core/arm_model.hpp"

namespace imitate {

/// HOAP-3 link radii [m]: the one place these numbers live. The upper arm and the hand are
/// about 5 cm thick, the forearm about 4 cm.
inline constexpr double kHoap3UpperArmRadius = 0.025;  ///< capsule shoulder (point 2) -> elbow (3)
inline constexpr double kHoap3ForearmRadius = 0.020;   ///< capsule elbow (3) -> hand point (4)
inline constexpr double kHoap3HandRadius = 0.025;      ///< sphere about the hand point (4)

/// A capsule of `radius` around the segment between columns `from_point` and `to_point` of
/// ArmData::points; a sphere about that point when from_point == to_point. Both points must be
/// on the same rigid body, so the segment's length does not depend on the posture.
struct LinkShape {
  std::string name;
  int from_point = 0;   ///< column of ArmData::points, 0..n
  int to_point = 0;     ///< column of ArmData::points, 0..n
  double radius = 0.0;  ///< [m]
  bool isSphere() const { return from_point == to_point; }
  bool operator==(const LinkShape& o) const {
    return name == o.name && from_point == o.from_point && to_point == o.to_point &&
           radius == o.radius;
  }
};

struct ArmGeometry {
  std::vector<LinkShape> links;

  /// HOAP-3 right arm: "upper_arm" capsule 2 -> 3 of radius kHoap3UpperArmRadius, "forearm"
  /// capsule 3 -> 4 of radius kHoap3ForearmRadius, "hand" sphere at 4 of radius
  /// kHoap3HandRadius (with ArmModel::hoap3(), points 0-2 are the shoulder, 3 the elbow, 4 the
  /// hand).
  static ArmGeometry hoap3();

  /// Index of the link called `name`, -1 if none.
  int find(const std::string& name) const;
  /// Largest radius of the links that touch the hand point (column arm.dof()) [m], 0 if none.
  double handRadius(const ArmModel& arm) const;
  /// Checks at least one link, unique non-empty names, point indices in 0..arm.dof(), positive
  /// radii, and that each capsule's length is the same at every corner of the joint box.
  bool isValid(const ArmModel& arm, std::string* error) const;
};

}  // namespace imitate
