#include "imitate/collision/arm_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "geometry_bounds.hpp"
#include "imitate/core/error.hpp"

namespace imitate {

const char* linkShapeTypeName(LinkShapeType type) {
  switch (type) {
    case LinkShapeType::kSphere:
      return "sphere";
    case LinkShapeType::kCapsule:
      return "capsule";
    case LinkShapeType::kBox:
      return "box";
    case LinkShapeType::kCylinder:
      return "cylinder";
  }
  return "unknown";
}

LinkShape LinkShape::sphere(std::string name, int body, const Eigen::Vector3d& center,
                            double radius) {
  LinkShape s;
  s.name = std::move(name);
  s.body = body;
  s.type = LinkShapeType::kSphere;
  s.a = s.b = center;
  s.radius = radius;
  s.pose = Eigen::Translation3d(center);
  return s;
}

LinkShape LinkShape::capsule(std::string name, int body, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, double radius) {
  LinkShape s;
  s.name = std::move(name);
  s.body = body;
  s.type = LinkShapeType::kCapsule;
  s.a = a;
  s.b = b;
  s.radius = radius;
  s.pose = Eigen::Translation3d(0.5 * (a + b));
  return s;
}

LinkShape LinkShape::box(std::string name, int body, const Eigen::Isometry3d& pose,
                         const Eigen::Vector3d& size) {
  LinkShape s;
  s.name = std::move(name);
  s.body = body;
  s.type = LinkShapeType::kBox;
  s.pose = pose;
  s.size = size;
  s.a = s.b = pose.translation();
  return s;
}

LinkShape LinkShape::cylinder(std::string name, int body, const Eigen::Isometry3d& pose,
                              double radius, double length) {
  LinkShape s;
  s.name = std::move(name);
  s.body = body;
  s.type = LinkShapeType::kCylinder;
  s.pose = pose;
  s.radius = radius;
  s.length = length;
  s.a = s.b = pose.translation();
  return s;
}

void LinkShape::boundingCapsule(Eigen::Vector3d& ca, Eigen::Vector3d& cb, double& r) const {
  switch (type) {
    case LinkShapeType::kSphere:
    case LinkShapeType::kCapsule:
      ca = a;
      cb = b;
      r = radius;
      return;
    case LinkShapeType::kBox: {
      int axis = 0;
      for (int k = 1; k < 3; ++k)
        if (size[k] > size[axis]) axis = k;
      const Eigen::Vector3d half = 0.5 * size;
      const Eigen::Vector3d along = pose.linear().col(axis) * half[axis];
      ca = pose.translation() - along;
      cb = pose.translation() + along;
      r = std::hypot(half[(axis + 1) % 3], half[(axis + 2) % 3]);
      return;
    }
    case LinkShapeType::kCylinder: {
      const Eigen::Vector3d along = pose.linear().col(2) * (0.5 * length);
      ca = pose.translation() - along;
      cb = pose.translation() + along;
      r = radius;
      return;
    }
  }
}

bool LinkShape::operator==(const LinkShape& o) const {
  return name == o.name && linkName() == o.linkName() && body == o.body && type == o.type &&
         a == o.a && b == o.b && radius == o.radius && pose.matrix() == o.pose.matrix() &&
         size == o.size && length == o.length;
}

ArmGeometry ArmGeometry::hoap3() {
  // ArmModel::hoap3(): joint 2 (shoulder yaw) sits at the shoulder, joint 3 (the elbow) 0.111 m
  // below it along the upper arm, and the hand point 0.171 m along the forearm.
  const ArmModel arm = ArmModel::hoap3();
  const Eigen::Vector3d elbow = arm.joints()[3].offset;
  const Eigen::Vector3d hand = arm.handOffset();
  ArmGeometry g;
  g.links = {
      LinkShape::capsule("upper_arm", 2, Eigen::Vector3d::Zero(), elbow, kHoap3UpperArmRadius),
      LinkShape::capsule("forearm", 3, Eigen::Vector3d::Zero(), hand, kHoap3ForearmRadius),
      LinkShape::sphere("hand", 3, hand, kHoap3HandRadius)};
  return g;
}

int ArmGeometry::find(const std::string& name) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == name) return static_cast<int>(i);
  return -1;
}

double ArmGeometry::handRadius(const ArmModel& arm) const {
  const int last = arm.dof() - 1;
  const Eigen::Vector3d hand = arm.handOffset();
  double r = 0.0;
  for (const auto& l : links) {
    if (l.body != last || !l.isRound()) continue;
    if (detail::segmentPointDistance(l.a, l.b, hand) <= l.radius + 1e-12) r = std::max(r, l.radius);
  }
  return r;
}

bool ArmGeometry::isValid(const ArmModel& arm, std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (links.empty()) return fail("ArmGeometry needs at least one link shape");
  std::set<std::string> names;
  const int n = arm.dof();
  for (const auto& l : links) {
    if (l.name.empty()) return fail("ArmGeometry: a link shape has an empty name");
    if (!names.insert(l.name).second)
      return fail("ArmGeometry: duplicate link shape '" + l.name + "'");
    const std::string what = "ArmGeometry: link shape '" + l.name + "'";
    if (l.body < -1 || l.body >= n)
      return fail(what + " needs a body in -1.." + std::to_string(n - 1));
    if (!(l.a.allFinite() && l.b.allFinite() && l.pose.matrix().allFinite()))
      return fail(what + " has a non-finite position");
    switch (l.type) {
      case LinkShapeType::kSphere:
      case LinkShapeType::kCapsule:
      case LinkShapeType::kCylinder:
        if (!(std::isfinite(l.radius) && l.radius > 0.0))
          return fail(what + " needs a positive radius");
        if (l.type == LinkShapeType::kCylinder && !(std::isfinite(l.length) && l.length > 0.0))
          return fail(what + " needs a positive length");
        break;
      case LinkShapeType::kBox:
        if (!(l.size.allFinite() && l.size.minCoeff() > 0.0))
          return fail(what + " needs positive edge lengths");
        break;
    }
  }
  std::set<std::pair<int, int>> seen;
  const int m = static_cast<int>(links.size());
  for (const auto& [i, j] : self_pairs) {
    if (!(i >= 0 && j > i && j < m))
      return fail("ArmGeometry: self-collision pair (" + std::to_string(i) + ", " +
                  std::to_string(j) + ") needs 0 <= first < second < " + std::to_string(m));
    if (links[i].body == links[j].body)
      return fail("ArmGeometry: self-collision pair '" + links[i].name + "' / '" + links[j].name +
                  "' is on one body");
    if (!seen.insert({i, j}).second)
      return fail("ArmGeometry: duplicate self-collision pair '" + links[i].name + "' / '" +
                  links[j].name + "'");
  }
  return true;
}

}  // namespace imitate
