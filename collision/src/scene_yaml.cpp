// The YAML scene loader (schema in scene.hpp).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <map>
#include <sstream>

#include "imitate/collision/scene.hpp"
#include "imitate/collision/urdf_arm.hpp"
#include "imitate/core/error.hpp"
#include "scene_check.hpp"

namespace imitate {

namespace {

// Reads typed fields and turns every problem into an InputError naming source, line and field.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  std::string where(const YAML::Node& node) const {
    const YAML::Mark m = node.Mark();
    if (m.line < 0) return source_ + ": ";
    return source_ + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": ";
  }
  [[noreturn]] void fail(const YAML::Node& node, const std::string& field,
                         const std::string& msg) const {
    throw InputError(where(node) + field + ": " + msg);
  }

  // Remembers where a field is, for checks made after parsing.
  void record(const std::string& field, const YAML::Node& node) { marks_[field] = where(node); }
  std::string locate(std::string field) const {
    while (true) {
      if (auto it = marks_.find(field); it != marks_.end()) return it->second;
      const auto cut = field.find_last_of(".[");
      if (cut == std::string::npos || cut == 0) return source_ + ": ";
      field.resize(cut);
    }
  }

  void expectMap(const YAML::Node& node, const std::string& field) const {
    if (!node.IsMap()) fail(node, field, "expected a map");
  }
  // Fails on any key of `node` not in `allowed`.
  void keys(const YAML::Node& node, const std::string& field,
            std::initializer_list<const char*> allowed) const {
    expectMap(node, field);
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string key = it->first.Scalar();
      bool ok = false;
      std::string list;
      for (const char* a : allowed) {
        ok = ok || key == a;
        list += (list.empty() ? "" : ", ") + std::string(a);
      }
      if (!ok)
        fail(it->first, (field.empty() ? "" : field + ".") + key,
             "unknown field (valid: " + list + ")");
    }
  }
  YAML::Node required(const YAML::Node& parent, const char* key, const std::string& field) const {
    const YAML::Node n = parent[key];
    if (!n) fail(parent, field, "missing (required)");
    return n;
  }

  double number(const YAML::Node& node, const std::string& field) const {
    double v = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, v))
      fail(node, field, "expected a number");
    if (!std::isfinite(v)) fail(node, field, "must be finite");
    return v;
  }
  double positive(const YAML::Node& node, const std::string& field) const {
    const double v = number(node, field);
    if (!(v > 0.0)) fail(node, field, "must be positive, got " + node.Scalar());
    return v;
  }
  int integer(const YAML::Node& node, const std::string& field) const {
    int v = 0;
    if (!node.IsScalar() || !YAML::convert<int>::decode(node, v))
      fail(node, field, "expected an integer");
    return v;
  }
  bool boolean(const YAML::Node& node, const std::string& field) const {
    bool v = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, v))
      fail(node, field, "expected true or false");
    return v;
  }
  std::string text(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(node, field, "expected a string");
    return node.Scalar();
  }
  Eigen::VectorXd vector(const YAML::Node& node, const std::string& field, int size) const {
    if (!node.IsSequence())
      fail(node, field, "expected a list of " + std::to_string(size) + " numbers");
    if (static_cast<int>(node.size()) != size)
      fail(node, field,
           "expected " + std::to_string(size) + " numbers, got " + std::to_string(node.size()));
    Eigen::VectorXd v(size);
    for (int i = 0; i < size; ++i) v[i] = number(node[i], field + "[" + std::to_string(i) + "]");
    return v;
  }
  Eigen::Vector3d vec3(const YAML::Node& node, const std::string& field) const {
    return vector(node, field, 3);
  }
  Eigen::Vector3d positive3(const YAML::Node& node, const std::string& field) const {
    const Eigen::Vector3d v = vec3(node, field);
    if (!(v.minCoeff() > 0.0)) {
      std::ostringstream s;
      s << "must be positive, got [" << v.x() << ", " << v.y() << ", " << v.z() << "]";
      fail(node, field, s.str());
    }
    return v;
  }
  template <typename Fn>
  void sequence(const YAML::Node& node, const std::string& field, Fn fn) const {
    if (!node.IsSequence()) fail(node, field, "expected a list");
    for (size_t i = 0; i < node.size(); ++i) fn(node[i], field + "[" + std::to_string(i) + "]");
  }

 private:
  std::string source_;
  std::map<std::string, std::string> marks_;
};

Obstacle readObstacle(Reader& r, const YAML::Node& node, const std::string& field) {
  r.expectMap(node, field);
  r.record(field, node);
  Obstacle o;
  o.name = r.text(r.required(node, "name", field + ".name"), field + ".name");
  const YAML::Node type = r.required(node, "type", field + ".type");
  try {
    o.type = parseShapeType(r.text(type, field + ".type"));
  } catch (const InputError& e) {
    r.fail(type, field + ".type", e.what());
  }
  switch (o.type) {
    case ShapeType::kBox:
      r.keys(node, field, {"name", "type", "center", "rpy", "size"});
      o.size = r.positive3(r.required(node, "size", field + ".size"), field + ".size");
      break;
    case ShapeType::kSphere:
      r.keys(node, field, {"name", "type", "center", "rpy", "radius"});
      o.radius = r.positive(r.required(node, "radius", field + ".radius"), field + ".radius");
      break;
    case ShapeType::kCapsule:
      r.keys(node, field, {"name", "type", "center", "rpy", "radius", "length"});
      o.radius = r.positive(r.required(node, "radius", field + ".radius"), field + ".radius");
      o.length = r.positive(r.required(node, "length", field + ".length"), field + ".length");
      break;
  }
  o.center = r.vec3(r.required(node, "center", field + ".center"), field + ".center");
  if (const YAML::Node rpy = node["rpy"]) o.rpy = r.vec3(rpy, field + ".rpy");
  return o;
}

Eigen::Isometry3d readPose(Reader& r, const YAML::Node& base, const std::string& field) {
  r.keys(base, field, {"position", "rpy"});
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (const YAML::Node p = base["position"]) pose.translation() = r.vec3(p, field + ".position");
  if (const YAML::Node rpy = base["rpy"])
    pose.linear() = rpyToRotation(r.vec3(rpy, field + ".rpy"));
  return pose;
}

// A path in a scene file, relative to the file's folder.
std::string resolvePath(const std::string& path, const std::string& scene_dir) {
  if (path.empty() || path[0] == '/' || scene_dir.empty()) return path;
  return scene_dir + "/" + path;
}

void useUrdfArm(Scene& scene, UrdfArm urdf, const std::string& name) {
  scene.arm = std::move(urdf.arm);
  scene.geometry = std::move(urdf.geometry);
  scene.arm_name = name;
  const auto it = urdf.postures.find("default");
  scene.task.rest = it != urdf.postures.end()
                        ? it->second
                        : Eigen::VectorXd(0.5 * (scene.arm.limits().lower.cwiseMax(-M_PI) +
                                                 scene.arm.limits().upper.cwiseMin(M_PI)));
}

// `arm: hoap3`, `arm: panda`, or a map: {builtin: hoap3|panda, base, radii} or
// {urdf, srdf, base_link, tip_link, self_collision, base}.
void readArm(Reader& r, const YAML::Node& node, Scene& scene, const std::string& scene_dir) {
  r.record("arm", node);
  std::string builtin = "hoap3";
  if (node.IsScalar()) {
    builtin = r.text(node, "arm");
  } else {
    r.keys(node, "arm",
           {"builtin", "base", "radii", "urdf", "srdf", "base_link", "tip_link", "self_collision"});
    if (const YAML::Node b = node["builtin"]) builtin = r.text(b, "arm.builtin");
  }
  const bool is_map = node.IsMap();
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  if (is_map && node["base"]) base = readPose(r, node["base"], "arm.base");
  if (is_map && node["urdf"]) {
    if (node["builtin"]) r.fail(node["builtin"], "arm.builtin", "give either builtin or urdf");
    UrdfArmOptions o;
    o.base = base;
    if (const YAML::Node v = node["base_link"]) o.base_link = r.text(v, "arm.base_link");
    if (const YAML::Node v = node["tip_link"]) o.tip_link = r.text(v, "arm.tip_link");
    if (const YAML::Node v = node["self_collision"])
      o.self_collision = r.boolean(v, "arm.self_collision");
    const std::string urdf = resolvePath(r.text(node["urdf"], "arm.urdf"), scene_dir);
    const std::string srdf =
        node["srdf"] ? resolvePath(r.text(node["srdf"], "arm.srdf"), scene_dir) : "";
    try {
      useUrdfArm(scene, loadUrdfArm(urdf, srdf, o), "urdf:" + urdf);
    } catch (const InputError& e) {
      r.fail(node["urdf"], "arm.urdf", e.what());
    }
  } else if (builtin == "panda") {
    UrdfArmOptions o;
    o.base = base;
    if (is_map && node["self_collision"])
      o.self_collision = r.boolean(node["self_collision"], "arm.self_collision");
    useUrdfArm(scene, pandaArm(o), "panda");
  } else if (builtin == "hoap3") {
    if (is_map && (node["base_link"] || node["tip_link"] || node["srdf"]))
      r.fail(node, "arm", "base_link, tip_link and srdf need urdf");
    scene.arm = ArmModel::hoap3(base);
    scene.arm_name = "hoap3";
  } else {
    r.fail(is_map ? node["builtin"] : node, is_map ? "arm.builtin" : "arm",
           "unknown arm '" + builtin + "' (valid: hoap3, panda, or a map with urdf: FILE)");
  }
  const YAML::Node radii = is_map ? node["radii"] : YAML::Node();
  if (is_map && radii) {
    r.expectMap(radii, "arm.radii");
    r.record("arm.radii", radii);
    for (auto it = radii.begin(); it != radii.end(); ++it) {
      const std::string name = it->first.Scalar();
      const std::string field = "arm.radii." + name;
      const int k = scene.geometry.find(name);
      if (k < 0 || !scene.geometry.links[k].isRound()) {
        std::string list;
        for (const auto& l : scene.geometry.links)
          if (l.isRound()) list += (list.empty() ? "" : ", ") + l.name;
        r.fail(it->first, field, "unknown link (valid: " + list + ")");
      }
      scene.geometry.links[k].radius = r.positive(it->second, field);
    }
  }
}

void readStarts(Reader& r, const YAML::Node& node, ReachingTask& task, int dof) {
  r.keys(node, "starts", {"line", "points", "postures"});
  r.record("starts", node);
  if (node.size() != 1) r.fail(node, "starts", "give exactly one of line, points, postures");
  if (const YAML::Node line = node["line"]) {
    r.keys(line, "starts.line", {"from", "to", "count"});
    r.record("starts.line", line);
    task.line_from = r.vec3(r.required(line, "from", "starts.line.from"), "starts.line.from");
    task.line_to = r.vec3(r.required(line, "to", "starts.line.to"), "starts.line.to");
    const YAML::Node count = r.required(line, "count", "starts.line.count");
    task.line_count = r.integer(count, "starts.line.count");
    // Every start is solved (IK) and checked when the scene loads: a huge count would hang.
    constexpr int kMaxLineStarts = 10000;
    if (task.line_count < 1 || task.line_count > kMaxLineStarts)
      r.fail(count, "starts.line.count",
             "must be in [1, " + std::to_string(kMaxLineStarts) + "], got " + count.Scalar());
  } else if (const YAML::Node points = node["points"]) {
    r.sequence(points, "starts.points", [&](const YAML::Node& p, const std::string& field) {
      r.record(field, p);
      task.start_points.push_back(r.vec3(p, field));
    });
    if (task.start_points.empty()) r.fail(points, "starts.points", "must not be empty");
  } else {
    const YAML::Node postures = node["postures"];
    r.sequence(postures, "starts.postures", [&](const YAML::Node& p, const std::string& field) {
      r.record(field, p);
      task.start_postures.push_back(r.vector(p, field, dof));
    });
    if (task.start_postures.empty()) r.fail(postures, "starts.postures", "must not be empty");
  }
}

}  // namespace

Scene parseScene(const std::string& yaml_text, const std::string& source) {
  return parseScene(yaml_text, source, "");
}

Scene parseScene(const std::string& yaml_text, const std::string& source,
                 const std::string& scene_dir) {
  Reader r(source);
  YAML::Node loaded;
  try {
    loaded = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
  }
  const YAML::Node& root = loaded;
  Scene scene = Scene::paperDefault();
  scene.obstacles.clear();  // omitted obstacles mean none
  if (root.IsNull()) {
    detail::checkScene(scene, [&](const std::string& f) { return r.locate(f); });
    return scene;
  }
  r.keys(root, "", {"arm", "rest", "table", "box", "target", "obstacles", "starts"});

  if (const YAML::Node arm = root["arm"]) readArm(r, arm, scene, scene_dir);
  if (const YAML::Node rest = root["rest"]) {
    r.record("rest", rest);
    scene.task.rest = r.vector(rest, "rest", scene.arm.dof());
  }
  if (const YAML::Node table = root["table"]) {
    r.keys(table, "table", {"height"});
    r.record("table", table);
    scene.table_height = r.number(r.required(table, "height", "table.height"), "table.height");
  }
  ReachingTask& task = scene.task;
  if (const YAML::Node box = root["box"]) {
    r.keys(box, "box", {"center", "size", "obstacle"});
    r.record("box", box);
    if (const YAML::Node c = box["center"]) task.box_center = r.vec3(c, "box.center");
    if (const YAML::Node s = box["size"]) task.box_size = r.positive3(s, "box.size");
    if (const YAML::Node o = box["obstacle"]) scene.box_is_obstacle = r.boolean(o, "box.obstacle");
    r.record("target", box);  // a default target is derived from the box
  }
  if (const YAML::Node target = root["target"]) {
    task.target = r.vec3(target, "target");
    r.record("target", target);
  } else {
    task.target = task.box_center;
    task.target.z() += 0.5 * task.box_size.z() + detail::targetAboveBox();
  }
  if (const YAML::Node obstacles = root["obstacles"]) {
    if (!obstacles.IsNull()) {
      r.sequence(obstacles, "obstacles", [&](const YAML::Node& o, const std::string& field) {
        scene.obstacles.push_back(readObstacle(r, o, field));
      });
    }
  }
  if (const YAML::Node starts = root["starts"]) readStarts(r, starts, task, scene.arm.dof());

  detail::checkScene(scene, [&](const std::string& f) { return r.locate(f); });
  return scene;
}

Scene loadScene(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the scene file");
  std::stringstream text;
  text << in.rdbuf();
  const auto slash = path.find_last_of('/');
  return parseScene(text.str(), path, slash == std::string::npos ? "." : path.substr(0, slash));
}

}  // namespace imitate
