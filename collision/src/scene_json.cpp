// Reading back the shapes of sceneToJson's output (scene.hpp): the collision layer owns the
// scene JSON both ways, so the report draws what the collision world held.
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "imitate/collision/scene.hpp"
#include "imitate/core/error.hpp"

namespace imitate {

using nlohmann::json;

namespace {

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& msg) const {
    throw InputError(source_ + ": " + field + ": " + msg);
  }

  Eigen::Vector3d vec3(const json& j, const std::string& field) const {
    if (!j.is_array() || j.size() != 3) fail(field, "expected 3 numbers, got " + j.dump());
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      if (!j[static_cast<size_t>(i)].is_number())
        fail(field, "expected 3 numbers, got " + j.dump());
      v[i] = j[static_cast<size_t>(i)].get<double>();
    }
    return v;
  }

  double number(const json& o, const char* key, const std::string& field) const {
    const auto it = o.find(key);
    if (it == o.end() || !it->is_number()) fail(field + "." + key, "expected a number");
    return it->get<double>();
  }

  Obstacle obstacle(const json& o, const std::string& field) const {
    if (!o.is_object()) fail(field, "expected an object, got " + o.dump());
    const auto name = o.find("name");
    if (name == o.end() || !name->is_string()) fail(field + ".name", "expected a string");
    const auto type = o.find("type");
    if (type == o.end() || !type->is_string()) fail(field + ".type", "expected a string");
    if (!o.contains("center")) fail(field + ".center", "missing");
    ShapeType shape = ShapeType::kBox;
    try {
      shape = parseShapeType(type->get<std::string>());
    } catch (const InputError& e) {
      fail(field + ".type", e.what());
    }
    const Eigen::Vector3d center = vec3(o["center"], field + ".center");
    const Eigen::Vector3d rpy =
        o.contains("rpy") ? vec3(o["rpy"], field + ".rpy") : Eigen::Vector3d::Zero();
    Obstacle out;
    switch (shape) {
      case ShapeType::kBox:
        if (!o.contains("size")) fail(field + ".size", "missing");
        out = Obstacle::box(*name, center, vec3(o["size"], field + ".size"), rpy);
        break;
      case ShapeType::kSphere:
        out = Obstacle::sphere(*name, center, number(o, "radius", field));
        break;
      case ShapeType::kCapsule:
        out = Obstacle::capsule(*name, center, number(o, "radius", field),
                                number(o, "length", field), rpy);
        break;
    }
    std::string why;
    if (!out.isValid(&why)) fail(field, why);
    return out;
  }

 private:
  std::string source_;
};

}  // namespace

SceneShapes parseSceneJson(const std::string& json_text, const std::string& source) {
  const Reader r(source);
  const json j = json::parse(json_text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw InputError(source + ": not valid JSON");
  if (!j.is_object()) throw InputError(source + ": expected a JSON object");
  SceneShapes out;
  if (const auto o = j.find("obstacles"); o != j.end() && !o->is_null()) {
    if (!o->is_array()) r.fail("obstacles", "expected an array");
    for (size_t k = 0; k < o->size(); ++k)
      out.obstacles.push_back(r.obstacle((*o)[k], "obstacles[" + std::to_string(k) + "]"));
  }
  if (const auto b = j.find("box"); b != j.end() && !b->is_null()) {
    if (!b->is_object()) r.fail("box", "expected an object");
    if (!b->contains("center")) r.fail("box.center", "missing");
    if (!b->contains("size")) r.fail("box.size", "missing");
    Obstacle box = Obstacle::box("box", r.vec3((*b)["center"], "box.center"),
                                 r.vec3((*b)["size"], "box.size"));
    std::string why;
    if (!box.isValid(&why)) r.fail("box", why);
    out.task_box = box;
  }
  if (const auto t = j.find("target"); t != j.end() && !t->is_null())
    out.target = r.vec3(*t, "target");
  return out;
}

SceneShapes loadSceneJson(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the scene file");
  std::stringstream s;
  s << in.rdbuf();
  return parseSceneJson(s.str(), path);
}

}  // namespace imitate
