#include "imitate/collision/obstacle.hpp"

#include <cmath>

#include "imitate/core/error.hpp"

namespace imitate {

const char* shapeTypeName(ShapeType type) {
  switch (type) {
    case ShapeType::kBox:
      return "box";
    case ShapeType::kSphere:
      return "sphere";
    case ShapeType::kCapsule:
      return "capsule";
  }
  return "unknown";
}

ShapeType parseShapeType(const std::string& name) {
  if (name == "box") return ShapeType::kBox;
  if (name == "sphere") return ShapeType::kSphere;
  if (name == "capsule") return ShapeType::kCapsule;
  throw InputError("unknown shape type '" + name + "' (valid: box, sphere, capsule)");
}

Eigen::Matrix3d rpyToRotation(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Obstacle Obstacle::box(std::string name, const Eigen::Vector3d& center, const Eigen::Vector3d& size,
                       const Eigen::Vector3d& rpy) {
  Obstacle o;
  o.name = std::move(name);
  o.type = ShapeType::kBox;
  o.center = center;
  o.size = size;
  o.rpy = rpy;
  return o;
}

Obstacle Obstacle::sphere(std::string name, const Eigen::Vector3d& center, double radius) {
  Obstacle o;
  o.name = std::move(name);
  o.type = ShapeType::kSphere;
  o.center = center;
  o.radius = radius;
  return o;
}

Obstacle Obstacle::capsule(std::string name, const Eigen::Vector3d& center, double radius,
                           double length, const Eigen::Vector3d& rpy) {
  Obstacle o;
  o.name = std::move(name);
  o.type = ShapeType::kCapsule;
  o.center = center;
  o.radius = radius;
  o.length = length;
  o.rpy = rpy;
  return o;
}

Eigen::Isometry3d Obstacle::pose() const {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = rpyToRotation(rpy);
  p.translation() = center;
  return p;
}

double Obstacle::boundingRadius() const {
  switch (type) {
    case ShapeType::kBox:
      return 0.5 * size.norm();
    case ShapeType::kSphere:
      return radius;
    case ShapeType::kCapsule:
      return 0.5 * length + radius;
  }
  return 0.0;
}

bool Obstacle::isValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = "obstacle '" + name + "': " + m;
    return false;
  };
  if (name.empty()) return fail("name must not be empty");
  const std::string limit =
      " (at most " + std::to_string(static_cast<int>(kMaxSceneExtent)) + " m)";
  if (!center.allFinite()) return fail("center must be finite");
  if (center.cwiseAbs().maxCoeff() > kMaxSceneExtent)
    return fail("center must lie within the scene's extent" + limit);
  if (!rpy.allFinite()) return fail("rpy must be finite");
  switch (type) {
    case ShapeType::kBox:
      if (!(size.allFinite() && size.minCoeff() > 0.0)) return fail("size must be positive");
      if (size.maxCoeff() > kMaxSceneExtent) return fail("size is too large" + limit);
      break;
    case ShapeType::kSphere:
      if (!(std::isfinite(radius) && radius > 0.0)) return fail("radius must be positive");
      if (radius > kMaxSceneExtent) return fail("radius is too large" + limit);
      break;
    case ShapeType::kCapsule:
      if (!(std::isfinite(radius) && radius > 0.0)) return fail("radius must be positive");
      if (!(std::isfinite(length) && length > 0.0)) return fail("length must be positive");
      if (radius > kMaxSceneExtent || length > kMaxSceneExtent)
        return fail("radius and length must not be too large" + limit);
      break;
  }
  return true;
}

bool Obstacle::operator==(const Obstacle& o) const {
  return name == o.name && type == o.type && center == o.center && rpy == o.rpy && size == o.size &&
         radius == o.radius && length == o.length;
}

}  // namespace imitate
