// Scenes (YAML files, text or built-in names), posture checks and synthetic demonstrations.
#include <pybind11/stl.h>

#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bindings.hpp"
#include "convert.hpp"
#include "imitate/core/synthetic_demonstrator.hpp"
#include "imitate/experiments/problem_setup.hpp"

namespace imitate::py_bind {

namespace {

py::array_t<double> postures(const std::vector<Eigen::VectorXd>& qs, int n) {
  py::array_t<double> a({static_cast<long>(qs.size()), static_cast<long>(n)});
  for (size_t i = 0; i < qs.size(); ++i)
    for (int j = 0; j < n; ++j) a.mutable_data()[i * n + j] = qs[i][j];
  return a;
}

py::object jsonLoads(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

}  // namespace

bool isBuiltinSceneName(const std::string& path) {
  const auto names = Scene::builtinNames();
  return std::find(names.begin(), names.end(), path) != names.end() &&
         !std::filesystem::exists(path);
}

PyScene sceneSource(const std::string& path) {
  if (isBuiltinSceneName(path))
    return PyScene{nullptr, Scene::builtinYaml(path), std::filesystem::current_path().string(),
                   path};
  requireFile(path, "scene file");
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return PyScene{nullptr, text.str(), std::filesystem::absolute(path).parent_path().string(), path};
}

void bindScene(py::module_& m) {
  py::class_<PyScene>(m, "Scene",
                      "A scene: the arm, the task (box, target, starts) and the obstacles. "
                      "Immutable. Make one with Scene.load, Scene.from_yaml, Scene.from_dict or "
                      "Scene.builtin.")
      .def_static(
          "load",
          [](const std::filesystem::path& path) {
            requireFile(path.string(), "scene file");
            PyScene s = sceneSource(path.string());
            s.scene = std::make_shared<const Scene>(parseScene(s.yaml, s.source, s.dir));
            return s;
          },
          py::arg("path"), "Reads and validates a scene YAML file.")
      .def_static(
          "builtin",
          [](const std::string& name) {
            auto scene = std::make_shared<const Scene>(Scene::builtin(name));
            return PyScene{scene, Scene::builtinYaml(name),
                           std::filesystem::current_path().string(), name};
          },
          py::arg("name") = "paper", "A built-in scene: 'paper' (HOAP-3) or 'panda'.")
      .def_static("builtin_names", &Scene::builtinNames)
      .def_static(
          "from_yaml",
          [](const std::string& text, const std::string& source,
             const std::filesystem::path& base_dir) {
            const std::string dir = base_dir.empty() ? std::filesystem::current_path().string()
                                                     : std::filesystem::absolute(base_dir).string();
            return PyScene{std::make_shared<const Scene>(parseScene(text, source, dir)), text, dir,
                           source};
          },
          py::arg("text"), py::arg("source") = "<string>", py::arg("base_dir") = "",
          "Parses scene YAML; relative URDF/SRDF paths resolve against base_dir (default: the "
          "working directory at this call).")
      .def_property_readonly("arm_name", [](const PyScene& s) { return s.scene->arm_name; })
      .def_property_readonly(
          "arm", [](const PyScene& s) { return std::make_shared<ArmModel>(s.scene->arm); })
      .def_property_readonly(
          "starts",
          [](const PyScene& s) {
            return postures(s.scene->task.startPostures(s.scene->arm), s.scene->arm.dof());
          },
          "(S, n): the start postures, lowest first (Problem's start=1 is row 0)")
      .def_property_readonly(
          "goal",
          [](const PyScene& s) { return fromVector(s.scene->task.goalPosture(s.scene->arm)); },
          "(n,): the goal posture (IK of the target)")
      .def_property_readonly("target",
                             [](const PyScene& s) { return fromVector(s.scene->task.target); })
      .def_property_readonly("obstacle_names",
                             [](const PyScene& s) {
                               std::vector<std::string> names;
                               for (const auto& o : s.scene->allObstacles())
                                 names.push_back(o.name);
                               return names;
                             })
      .def_property_readonly("source", [](const PyScene& s) { return s.source; })
      .def_property_readonly(
          "yaml", [](const PyScene& s) { return s.yaml; }, "the scene's YAML text")
      .def(
          "resolved", [](const PyScene& s) { return jsonLoads(sceneToJson(*s.scene)); },
          "The resolved scene as a dict: every obstacle (with the box and the table), the box "
          "and target, the starts as postures and hand points, the goal posture, the arm's "
          "links. A description (what `imitate scene` prints), not scene YAML keys.")
      .def(
          "check",
          [](const PyScene& s, py::handle q) {
            const Eigen::VectorXd v = toVector(q, "q", s.scene->arm.dof());
            return jsonLoads(postureReportJson(*s.scene, v));
          },
          py::arg("q"),
          "The arm at posture q (n,) in the scene: collision (obstacles or self), the smallest "
          "signed distance, the nearest link and obstacle, every shape in world coordinates.")
      .def("__repr__", [](const PyScene& s) {
        return "<imitate.Scene " + s.source + ": arm " + s.scene->arm_name + ", " +
               std::to_string(s.scene->allObstacles().size()) + " obstacles>";
      });

  m.def(
      "synthetic_demos",
      [](const py::object& scene, int count, double duration, double sample_rate,
         std::uint64_t seed) {
        std::shared_ptr<const Scene> sc;
        if (scene.is_none()) {
          sc = std::make_shared<const Scene>(Scene::paperDefault());
        } else if (py::isinstance<PyScene>(scene)) {
          sc = scene.cast<const PyScene&>().scene;
        } else if (py::isinstance<py::str>(scene)) {
          sc = resolveScene(scene.cast<std::string>());  // a built-in name or a file
        } else {
          throw py::type_error("scene: expected an imitate.Scene, a path or a built-in name");
        }
        DemonstratorOptions o;
        o.count = count;
        o.duration = duration;
        o.sample_rate = sample_rate;
        std::string why;
        if (!o.isValid(&why)) throw py::value_error(why);
        py::gil_scoped_release release;
        return synthesizeDemonstrations(sc->arm, sc->task, o, seed);
      },
      py::arg("scene") = py::none(), py::arg("count") = DemonstratorOptions{}.count,
      py::arg("duration") = DemonstratorOptions{}.duration,
      py::arg("sample_rate") = DemonstratorOptions{}.sample_rate, py::arg("seed") = 1,
      "The synthetic demonstrator's reaching movements in the scene (default: the paper's), as "
      "the default model is learned from: Demonstrations of joint postures.");
}

}  // namespace imitate::py_bind
