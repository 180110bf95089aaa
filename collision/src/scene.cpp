#include "imitate/collision/scene.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "imitate/collision/collision_world.hpp"
#include "imitate/core/error.hpp"
#include "scene_check.hpp"
#include "scenes_builtin.hpp"

namespace imitate {

// ---- every number of the default scene, in one place ----------------------------------------
// The task itself (box, target 5 mm above the box's top, the 23-point start line, the IK rest
// posture) is ReachingTask::paperDefault() in core; the arm is ArmModel::hoap3() with the
// shoulder at the world origin, and its link radii are in arm_geometry.hpp.
namespace {
// The obstacle: a thin plate standing between the start line (x = 0.13, y = -0.15) and the box
// (0.20, -0.05), its thin side facing the start-to-box direction, which points at yaw
// atan2(0.10, 0.07) = 0.9601 rad. Calibrated (with the default model) so that, as in the paper,
// the DS alone fails from starts 1-16 and succeeds from 17-23: its top edge at z = -0.131 m
// catches the hand path of start 16 and lets start 17's pass. Starts 1-15 also run into the box's
// side wall: the DS from below the target's height does not come down onto the box from above.
constexpr const char* kPlateName = "plate";
constexpr double kPlateCenter[3] = {0.17, -0.10, -0.161};  // [m]
constexpr double kPlateSize[3] = {0.01, 0.10, 0.06};       // thickness, width, height [m]
constexpr double kPlateYaw = 0.96;                         // [rad], about world z

// The box obstacle's top lies this far below the hand sphere at the target [m].
constexpr double kBoxTopGap = 0.006;
// Thinnest box obstacle left after lowering its top [m]; a lower target is an input error.
constexpr double kMinBoxHeight = 0.001;
// Default target height above the box's top face when a scene file gives none [m].
constexpr double kTargetAboveBox = 0.005;
// The table: a slab this wide (x and y) and this thick, centred under the arm's base [m].
constexpr double kTableWidth = 2.0;
constexpr double kTableThickness = 0.02;
}  // namespace

double detail::targetAboveBox() { return kTargetAboveBox; }

Scene Scene::paperDefault() {
  Scene s;
  s.task = ReachingTask::paperDefault();
  s.obstacles.push_back(
      Obstacle::box(kPlateName, Eigen::Vector3d(kPlateCenter[0], kPlateCenter[1], kPlateCenter[2]),
                    Eigen::Vector3d(kPlateSize[0], kPlateSize[1], kPlateSize[2]),
                    Eigen::Vector3d(0.0, 0.0, kPlateYaw)));
  return s;
}

Scene Scene::builtin(const std::string& name) {
  if (name == "paper") return paperDefault();
  if (name == "panda") return parseScene(detail::kPandaSceneYaml, "builtin scene 'panda'");
  throw InputError("unknown built-in scene '" + name + "' (valid: paper, panda)");
}

std::vector<std::string> Scene::builtinNames() { return {"paper", "panda"}; }

std::string Scene::builtinYaml(const std::string& name) {
  if (name == "paper") return detail::kPaperSceneYaml;
  if (name == "panda") return detail::kPandaSceneYaml;
  throw InputError("unknown built-in scene '" + name + "' (valid: paper, panda)");
}

Obstacle Scene::boxObstacle() const {
  const Eigen::Vector3d half = 0.5 * task.box_size;
  const double bottom = task.box_center.z() - half.z();
  const double top = std::min(task.box_center.z() + half.z(),
                              task.target.z() - geometry.handRadius(arm) - kBoxTopGap);
  if (!(top - bottom >= kMinBoxHeight)) {
    std::ostringstream msg;
    msg << "target: z = " << task.target.z() << " m is too low: the hand (radius "
        << geometry.handRadius(arm) << " m) must stay " << kBoxTopGap
        << " m above the box obstacle, whose bottom is at z = " << bottom << " m";
    throw InputError(msg.str());
  }
  Eigen::Vector3d center = task.box_center, size = task.box_size;
  center.z() = 0.5 * (top + bottom);
  size.z() = top - bottom;
  return Obstacle::box("box", center, size);
}

Obstacle Scene::tableObstacle() const {
  checkArgument(table_height.has_value(), "Scene::tableObstacle: no table height");
  const Eigen::Vector3d base = arm.base().translation();
  return Obstacle::box("table",
                       Eigen::Vector3d(base.x(), base.y(), *table_height - 0.5 * kTableThickness),
                       Eigen::Vector3d(kTableWidth, kTableWidth, kTableThickness));
}

std::vector<Obstacle> Scene::allObstacles() const {
  std::vector<Obstacle> all = obstacles;
  if (box_is_obstacle) all.push_back(boxObstacle());
  if (table_height) all.push_back(tableObstacle());
  return all;
}

// ---- validation ----------------------------------------------------------------------------

namespace detail {

std::string startField(const ReachingTask& task, int i) {
  if (!task.start_postures.empty()) return "starts.postures[" + std::to_string(i) + "]";
  if (!task.start_points.empty()) return "starts.points[" + std::to_string(i) + "]";
  return "starts.line";
}

namespace {
std::string fmt(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}
}  // namespace

void checkScene(const Scene& scene, const FieldLocator& where) {
  auto fail = [&](const std::string& field, const std::string& msg) {
    throw InputError(where(field) + field + ": " + msg);
  };
  std::string why;
  if (!scene.geometry.isValid(scene.arm, &why)) fail("arm", why);
  std::set<std::string> names;
  for (size_t k = 0; k < scene.obstacles.size(); ++k) {
    const Obstacle& o = scene.obstacles[k];
    const std::string field = "obstacles[" + std::to_string(k) + "]";
    if (!o.isValid(&why)) fail(field, why);
    if (o.name == "box" || o.name == "table")
      fail(field + ".name", "'" + o.name + "' is reserved for the task box and the table");
    if (!names.insert(o.name).second) fail(field + ".name", "duplicate name '" + o.name + "'");
  }
  const ReachingTask& task = scene.task;
  const std::string extent =
      "must lie within " + std::to_string(static_cast<int>(kMaxSceneExtent)) + " m of the origin";
  if (!(scene.arm.base().translation().cwiseAbs().maxCoeff() <= kMaxSceneExtent))
    fail("arm.base.position", extent);
  if (!task.box_center.allFinite()) fail("box.center", "must be finite");
  if (task.box_center.cwiseAbs().maxCoeff() > kMaxSceneExtent) fail("box.center", extent);
  if (!(task.box_size.allFinite() && task.box_size.minCoeff() > 0.0))
    fail("box.size", "must be positive, got " + fmt(task.box_size));
  if (task.box_size.maxCoeff() > kMaxSceneExtent)
    fail("box.size", "is too large (at most " + std::to_string(static_cast<int>(kMaxSceneExtent)) +
                         " m), got " + fmt(task.box_size));
  if (!task.target.allFinite()) fail("target", "must be finite");
  if (task.target.cwiseAbs().maxCoeff() > kMaxSceneExtent) fail("target", extent);
  if (scene.table_height && !std::isfinite(*scene.table_height))
    fail("table.height", "must be finite");
  if (scene.table_height && std::abs(*scene.table_height) > kMaxSceneExtent)
    fail("table.height", extent);
  if (task.start_postures.empty() && task.start_points.empty() && task.line_count < 1)
    fail("starts.line.count", "must be >= 1");
  if (task.rest.size() != scene.arm.dof())
    fail("rest", "expected " + std::to_string(scene.arm.dof()) + " joint values");

  if (scene.box_is_obstacle) {
    try {
      scene.boxObstacle();
    } catch (const InputError& e) {
      throw InputError(where("target") + e.what());
    }
  }
  Eigen::VectorXd goal;
  try {
    goal = task.goalPosture(scene.arm);  // throws "target: ..." when out of reach
  } catch (const InputError& e) {
    throw InputError(where("target") + e.what());
  }

  const CollisionWorld world(scene);
  CollisionWorkspace ws(world);
  auto inside = [&](const Eigen::VectorXd& q) -> std::string {
    if (!world.collides(q, ws)) return {};
    const DistanceResult d = world.distance(q, ws);
    std::ostringstream msg;
    if (d.self_distance < d.distance) {
      for (const auto& sd : d.self)
        if (sd.distance == d.self_distance)
          msg << "in self-collision (links '" << sd.first << "' and '" << sd.second
              << "', penetration " << std::max(0.0, -sd.distance) << " m)";
      return msg.str();
    }
    msg << "inside obstacle '" << d.obstacle_name << "' (link '" << d.link_name << "', penetration "
        << std::max(0.0, -d.distance) << " m)";
    return msg.str();
  };
  if (const std::string hit = inside(goal); !hit.empty())
    fail("target", "the goal posture (hand at " + fmt(task.target) + ") is " + hit);

  // Starts given as hand points: out-of-reach points are reported at their own line.
  const Eigen::Vector3d shoulder = scene.arm.base().translation();
  for (size_t i = 0; i < task.start_points.size() && task.start_postures.empty(); ++i) {
    const double r = (task.start_points[i] - shoulder).norm();
    if (r > scene.arm.reach()) {
      std::ostringstream msg;
      msg << "start " << i + 1 << ": hand position " << fmt(task.start_points[i])
          << " is out of reach (" << r << " m from the shoulder, reach " << scene.arm.reach()
          << " m)";
      fail(startField(task, static_cast<int>(i)), msg.str());
    }
  }
  std::vector<Eigen::VectorXd> starts;
  try {
    starts = task.startPostures(scene.arm);
  } catch (const InputError& e) {
    fail("starts", e.what());
  }
  for (size_t i = 0; i < starts.size(); ++i) {
    if (const std::string hit = inside(starts[i]); !hit.empty()) {
      const Eigen::Vector3d hand = scene.arm.handPosition(starts[i]);
      fail(startField(task, static_cast<int>(i)),
           "start " + std::to_string(i + 1) + " (hand at " + fmt(hand) + ") is " + hit);
    }
  }
}

}  // namespace detail

void validateScene(const Scene& scene, const std::string& source) {
  detail::checkScene(scene, [&](const std::string&) { return source + ": "; });
}

// ---- JSON ----------------------------------------------------------------------------------

namespace {
nlohmann::json vec(const Eigen::Ref<const Eigen::VectorXd>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}
// Inverse of rpyToRotation (R = Rz(yaw) Ry(pitch) Rx(roll)).
Eigen::Vector3d rotationToRpy(const Eigen::Matrix3d& r) {
  return Eigen::Vector3d(std::atan2(r(2, 1), r(2, 2)), std::asin(std::clamp(-r(2, 0), -1.0, 1.0)),
                         std::atan2(r(1, 0), r(0, 0)));
}
}  // namespace

namespace {
// A link shape as defined, in its body's frame (body -1: the arm's base).
nlohmann::json linkShapeJson(const LinkShape& l) {
  nlohmann::json e = {{"name", l.name},
                      {"link", l.linkName()},
                      {"type", linkShapeTypeName(l.type)},
                      {"body", l.body}};
  if (l.isRound()) {
    e["a"] = vec(l.a);
    e["b"] = vec(l.b);
    e["radius"] = l.radius;
  } else {
    e["center"] = vec(l.pose.translation());
    e["rpy"] = vec(rotationToRpy(l.pose.linear()));
    if (l.type == LinkShapeType::kBox) {
      e["size"] = vec(l.size);
    } else {
      e["radius"] = l.radius;
      e["length"] = l.length;
    }
  }
  return e;
}
}  // namespace

namespace {
nlohmann::json finiteOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

nlohmann::json postureReport(const Scene& scene, const CollisionWorld& world,
                             const Eigen::VectorXd& q) {
  auto ws = world.makeWorkspace();
  const DistanceResult d = world.distance(q, ws);
  nlohmann::json j;
  j["q"] = vec(q);
  j["collision"] = world.collides(q, ws);
  j["distance"] = finiteOrNull(std::min(d.distance, d.self_distance));
  j["obstacle_distance"] = finiteOrNull(d.distance);
  j["nearest"] = d.link >= 0 && d.obstacle >= 0
                     ? nlohmann::json{{"link", std::string(d.link_name)},
                                      {"obstacle", std::string(d.obstacle_name)}}
                     : nlohmann::json();
  ArmData data(scene.arm);
  scene.arm.forwardKinematics(q, data);
  nlohmann::json shapes = nlohmann::json::array();
  for (size_t i = 0; i < scene.geometry.links.size(); ++i) {
    const LinkShape& l = scene.geometry.links[i];
    const Eigen::Isometry3d& frame = l.body < 0 ? scene.arm.base() : data.frames[l.body];
    nlohmann::json e = {{"name", l.name},
                        {"link", l.linkName()},
                        {"type", linkShapeTypeName(l.type)},
                        {"distance", finiteOrNull(d.links[i].distance)}};
    if (l.isRound()) {
      e["a"] = vec(frame * l.a);
      e["b"] = vec(frame * l.b);
      e["radius"] = l.radius;
    } else {
      const Eigen::Isometry3d pose = frame * l.pose;
      e["center"] = vec(pose.translation());
      e["rpy"] = vec(rotationToRpy(pose.linear()));
      if (l.type == LinkShapeType::kBox) {
        e["size"] = vec(l.size);
      } else {
        e["radius"] = l.radius;
        e["length"] = l.length;
      }
    }
    shapes.push_back(e);
  }
  j["links"] = shapes;
  j["hand"] = vec(data.points.col(scene.arm.dof()));
  nlohmann::json self = nlohmann::json::array();
  for (const auto& sd : d.self)
    self.push_back({{"first", std::string(sd.first)},
                    {"second", std::string(sd.second)},
                    {"distance", sd.distance}});
  j["self_collision"] = self;
  j["self_distance"] = finiteOrNull(d.self_distance);
  return j;
}
}  // namespace

std::string postureReportJson(const Scene& scene, const Eigen::Ref<const Eigen::VectorXd>& q) {
  if (q.size() != scene.arm.dof())
    throw InputError("posture: expected " + std::to_string(scene.arm.dof()) +
                     " joint values, got " + std::to_string(q.size()));
  if (!q.allFinite()) throw InputError("posture: joint values must be finite");
  const CollisionWorld world(scene);
  return postureReport(scene, world, q).dump(2);
}

std::string sceneToJson(const Scene& scene) {
  nlohmann::json j;
  const ArmModel& arm = scene.arm;
  nlohmann::json links = nlohmann::json::array();
  for (const auto& l : scene.geometry.links) links.push_back(linkShapeJson(l));
  j["arm"] = {{"name", arm.name()},
              {"source", scene.arm_name},
              {"joints", arm.jointNames()},
              {"base",
               {{"position", vec(arm.base().translation())},
                {"rpy", vec(rotationToRpy(arm.base().linear()))}}},
              {"links", links}};
  j["box"] = {{"center", vec(scene.task.box_center)},
              {"size", vec(scene.task.box_size)},
              {"obstacle", scene.box_is_obstacle}};
  j["target"] = vec(scene.task.target);
  j["table_height"] = scene.table_height ? nlohmann::json(*scene.table_height) : nlohmann::json();
  nlohmann::json obstacles = nlohmann::json::array();
  for (const auto& o : scene.allObstacles()) {
    nlohmann::json e = {{"name", o.name},
                        {"type", shapeTypeName(o.type)},
                        {"center", vec(o.center)},
                        {"rpy", vec(o.rpy)}};
    if (o.type == ShapeType::kBox) e["size"] = vec(o.size);
    if (o.type != ShapeType::kBox) e["radius"] = o.radius;
    if (o.type == ShapeType::kCapsule) e["length"] = o.length;
    obstacles.push_back(e);
  }
  j["obstacles"] = obstacles;
  nlohmann::json postures = nlohmann::json::array(), hands = nlohmann::json::array();
  for (const auto& q : scene.task.startPostures(arm)) {
    postures.push_back(vec(q));
    hands.push_back(vec(arm.handPosition(q)));
  }
  j["starts"] = {{"postures", postures}, {"hand", hands}};
  const Eigen::VectorXd goal = scene.task.goalPosture(arm);
  j["goal_posture"] = vec(goal);
  // The arm at the goal posture, in world coordinates (the same report as `imitate check`).
  j["at_goal"] = postureReport(scene, CollisionWorld(scene), goal);
  return j.dump(2);
}

}  // namespace imitate
