// imitate._imitate: the C++ library for Python. The user-facing module is python/imitate, which
// re-exports these names and adds the few helpers that are easier in Python.
#include <stdexcept>

#include "bindings.hpp"
#include "imitate/core/error.hpp"

PYBIND11_MODULE(_imitate, m) {
  namespace py = pybind11;
  m.doc() = "Obstacle-aware imitation learning (the C++ library imitate)";
  m.attr("__version__") = IMITATE_VERSION;
  // The library's bad-input error (a file, line or field named in the message) is a ValueError;
  // std::invalid_argument and std::domain_error already are, out_of_range is an IndexError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const imitate::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  imitate::py_bind::bindCore(m);
  imitate::py_bind::bindScene(m);
  imitate::py_bind::bindProblem(m);
  imitate::py_bind::bindExperiments(m);
}
