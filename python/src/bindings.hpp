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

/// A scene and where it came from: a file (its path, so relative URDF paths resolve) or text.
struct PyScene {
  std::shared_ptr<const Scene> scene;
  std::string path;  ///< the file or built-in name; empty when made from text
  std::string yaml;  ///< the text; empty when made from a file or a built-in name
};

void bindCore(py::module_& m);         // demonstrations, models, GMR, arms
void bindScene(py::module_& m);        // scenes, posture checks
void bindProblem(py::module_& m);      // problems, rollouts, methods, solve
void bindExperiments(py::module_& m);  // experiment runs, results, reports

}  // namespace imitate::py_bind
