// NumPy <-> Eigen conversions for the bindings, with errors a Python user can act on: a wrong
// shape names the argument and the expected shape, NaN is refused where the library would
// silently produce numbers from it. Python arrays are time-major (one row per sample); the
// library's matrices are column-per-sample, so the conversions transpose where noted.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <string>

namespace imitate::py_bind {

namespace py = pybind11;

/// A float64 C-contiguous copy-or-view of `obj`; ValueError "<name>: expected an array of
/// numbers" when it is not convertible.
py::array_t<double, py::array::c_style | py::array::forcecast> asArray(py::handle obj,
                                                                       const std::string& name);

/// A 1-D vector of `size` entries (-1: any); `finite` refuses NaN and inf.
Eigen::VectorXd toVector(py::handle obj, const std::string& name, long size = -1,
                         bool finite = true);
/// A 2-D array rows x cols (-1: any) as an Eigen matrix of the same layout (row i = row i).
Eigen::MatrixXd toMatrix(py::handle obj, const std::string& name, long rows = -1, long cols = -1,
                         bool finite = true);

py::array_t<double> fromVector(const Eigen::Ref<const Eigen::VectorXd>& v);
/// Same layout: an r x c Eigen matrix to an (r, c) array.
py::array_t<double> fromMatrix(const Eigen::Ref<const Eigen::MatrixXd>& m);
/// Transposed: an r x c Eigen matrix (column per sample) to a (c, r) array (row per sample).
py::array_t<double> fromColumns(const Eigen::Ref<const Eigen::MatrixXd>& m);

/// "(3,)", "(N, 4)": a shape as the messages write it.
std::string shapeText(long rows, long cols = -2);

/// Raises FileNotFoundError "<what> '<path>' does not exist" unless `path` names a file.
void requireFile(const std::string& path, const std::string& what);

/// The text an option table takes for a Python value: bool -> true/false, int, float (shortest
/// round trip, inf), str as given. TypeError for anything else.
std::string optionText(py::handle value, const std::string& key);

}  // namespace imitate::py_bind
