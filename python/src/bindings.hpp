// The pieces of the `imitate._imitate` extension, one function per area, and the wrapper types
// shared between them. Every wrapper holds the library's immutable objects by shared_ptr, so a
// Python object keeps what it refers to alive.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "imitate/collision/scene.hpp"
#include "imitate/core/arm_model.hpp"
#include "imitate/core/velocity_model.hpp"

namespace imitate::py_bind {

namespace py = pybind11;

/// A scene with its YAML text, read once: a Problem made from it parses that text again (with
/// `dir` for relative URDF/SRDF paths), so it gets this scene even if the file changed or the
/// working directory moved since.
struct PyScene {
  std::shared_ptr<const Scene> scene;
  std::string yaml;    ///< the scene's text (a built-in's compiled-in text)
  std::string dir;     ///< absolute directory relative paths in `yaml` resolve against
  std::string source;  ///< the file, the built-in name, or what from_yaml was told
};

/// resolveScene's rule: `path` names a built-in scene and no file of that name exists.
bool isBuiltinSceneName(const std::string& path);
/// The text, directory and source of a scene file or built-in name as PyScene holds them, the
/// file read once (requireFile first); `scene` is left unset.
PyScene sceneSource(const std::string& path);

void bindCore(py::module_& m);         // demonstrations, models, GMR, arms
void bindScene(py::module_& m);        // scenes, posture checks
void bindProblem(py::module_& m);      // problems, rollouts, methods, solve
void bindExperiments(py::module_& m);  // experiment runs, results, reports

}  // namespace imitate::py_bind
