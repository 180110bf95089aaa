// The scene as line segments for the figures (scene_draw.hpp).
#include "scene_draw.hpp"

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "format.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/core/error.hpp"

namespace imitate::report {

namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;
// A shape whose bounding radius exceeds this [m] would dwarf the task in the figures.
constexpr double kLargestDrawn = 0.5;

Point toPoint(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

std::vector<Segment> boxEdges(const Eigen::Vector3d& c, const Eigen::Vector3d& size,
                              const Eigen::Matrix3d& R) {
  std::vector<Segment> e;
  auto corner = [&](int i) {
    const Eigen::Vector3d local((i & 1 ? 0.5 : -0.5) * size.x(), (i & 2 ? 0.5 : -0.5) * size.y(),
                                (i & 4 ? 0.5 : -0.5) * size.z());
    return toPoint(c + R * local);
  };
  for (int i = 0; i < 8; ++i)
    for (int bit = 1; bit < 8; bit <<= 1)
      if (!(i & bit)) e.emplace_back(corner(i), corner(i | bit));
  return e;
}

// A circle of radius r about c in the plane spanned by a and b (unit, orthogonal).
void circle(std::vector<Segment>& e, const Eigen::Vector3d& c, double r, const Eigen::Vector3d& a,
            const Eigen::Vector3d& b, double from = 0.0, double to = 2.0 * kPi) {
  const int n = 36;
  for (int k = 0; k < n; ++k) {
    const double t0 = from + (to - from) * k / n, t1 = from + (to - from) * (k + 1) / n;
    e.emplace_back(toPoint(c + r * (std::cos(t0) * a + std::sin(t0) * b)),
                   toPoint(c + r * (std::cos(t1) * a + std::sin(t1) * b)));
  }
}

std::vector<Segment> edges(const Obstacle& o) {
  const Eigen::Matrix3d R = rpyToRotation(o.rpy);
  std::vector<Segment> e;
  switch (o.type) {
    case ShapeType::kBox:
      e = boxEdges(o.center, o.size, R);
      break;
    case ShapeType::kSphere:
      circle(e, o.center, o.radius, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
      circle(e, o.center, o.radius, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ());
      circle(e, o.center, o.radius, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
      break;
    case ShapeType::kCapsule: {
      const double r = o.radius;
      const Eigen::Vector3d ax = R.col(2), ux = R.col(0), uy = R.col(1);
      const Eigen::Vector3d a = o.center - 0.5 * o.length * ax, b = o.center + 0.5 * o.length * ax;
      circle(e, a, r, ux, uy);
      circle(e, b, r, ux, uy);
      for (int k = 0; k < 4; ++k) {
        const double t = k * kPi / 2;
        const Eigen::Vector3d d = r * (std::cos(t) * ux + std::sin(t) * uy);
        e.emplace_back(toPoint(a + d), toPoint(b + d));
      }
      circle(e, b, r, ux, ax, 0.0, kPi);
      circle(e, b, r, uy, ax, 0.0, kPi);
      circle(e, a, r, ux, -ax, 0.0, kPi);
      circle(e, a, r, uy, -ax, 0.0, kPi);
      break;
    }
  }
  return e;
}

}  // namespace

SceneDraw loadSceneDraw(const std::string& dir) {
  SceneDraw s;
  const fs::path p = fs::path(dir) / "scene.json";
  if (!fs::exists(p)) {
    s.note = "DIR/scene.json is absent: the obstacles are not drawn";
    return s;
  }
  SceneShapes shapes;
  try {
    shapes = loadSceneJson(p.string());
  } catch (const InputError& e) {
    s.note = std::string(e.what()) + ": the obstacles are not drawn";
    return s;
  }
  s.loaded = true;
  if (shapes.target) s.target = toPoint(*shapes.target);
  // The obstacles the collision world held; the task box as the task defines it only when the
  // box was no obstacle (the obstacle "box" is the task box with its top lowered to the target).
  std::vector<Obstacle> drawn = shapes.obstacles;
  std::set<std::string> seen;
  for (const auto& o : drawn) seen.insert(o.name);
  if (shapes.task_box && !seen.count(shapes.task_box->name)) drawn.push_back(*shapes.task_box);
  std::vector<std::string> left_out;
  for (const auto& o : drawn) {
    if (o.boundingRadius() > kLargestDrawn) {
      left_out.push_back(o.name);
      continue;
    }
    s.shapes.push_back(edges(o));
    s.names.push_back(o.name);
  }
  if (!left_out.empty()) {
    s.note = "large shapes not drawn:";
    for (const auto& n : left_out) s.note += " " + n;
  }
  return s;
}

std::string segmentsData(const std::vector<std::vector<Segment>>& shapes) {
  std::ostringstream s;
  for (const auto& shape : shapes) {
    for (const auto& [a, b] : shape) {
      s << dat(a[0]) << ' ' << dat(a[1]) << ' ' << dat(a[2]) << ' ' << dat(b[0] - a[0]) << ' '
        << dat(b[1] - a[1]) << ' ' << dat(b[2] - a[2]) << '\n';
    }
  }
  return s.str();
}

}  // namespace imitate::report
