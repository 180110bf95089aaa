#include "convert.hpp"

#include <cmath>
#include <filesystem>

#include "imitate/core/option_schema.hpp"

namespace imitate::py_bind {

namespace {
[[noreturn]] void valueError(const std::string& message) { throw py::value_error(message); }

void checkFinite(const double* data, long count, const std::string& name, long cols) {
  for (long i = 0; i < count; ++i) {
    if (std::isfinite(data[i])) continue;
    const std::string where =
        cols > 0 ? "[" + std::to_string(i / cols) + ", " + std::to_string(i % cols) + "]"
                 : "[" + std::to_string(i) + "]";
    valueError(name + where + " is " + (std::isnan(data[i]) ? "NaN" : "infinite") +
               "; expected finite numbers");
  }
}
}  // namespace

std::string shapeText(long rows, long cols) {
  auto dim = [](long d, const char* any) { return d < 0 ? std::string(any) : std::to_string(d); };
  if (cols == -2) return "(" + dim(rows, "N") + ",)";
  return "(" + dim(rows, "N") + ", " + dim(cols, "M") + ")";
}

py::array_t<double, py::array::c_style | py::array::forcecast> asArray(py::handle obj,
                                                                       const std::string& name) {
  if (obj.is_none() || py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj))
    throw py::type_error(name + ": expected an array of numbers, got " +
                         py::str(py::type::of(obj).attr("__name__")).cast<std::string>());
  // Real numbers only: NumPy would cast complex (dropping the imaginary part), strings (parsing
  // them) and dates to float64 without a word.
  py::object arr;
  try {
    arr = py::module_::import("numpy").attr("asarray")(obj);
  } catch (py::error_already_set& e) {
    if (e.matches(PyExc_MemoryError)) throw;
    throw py::value_error(name + ": expected an array of numbers (" + std::string(e.what()) + ")");
  }
  const std::string kind = py::str(arr.attr("dtype").attr("kind")).cast<std::string>();
  if (kind != "i" && kind != "u" && kind != "f")
    throw py::type_error(name + ": expected real numbers, got dtype " +
                         py::str(arr.attr("dtype")).cast<std::string>());
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(arr);
  if (!a) throw py::value_error(name + ": expected an array of numbers");
  return a;
}

Eigen::VectorXd toVector(py::handle obj, const std::string& name, long size, bool finite) {
  const auto a = asArray(obj, name);
  if (a.ndim() != 1 || (size >= 0 && a.shape(0) != size)) {
    std::string got = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) got += (i ? ", " : "") + std::to_string(a.shape(i));
    got += a.ndim() == 1 ? ",)" : ")";
    valueError(name + ": expected shape " + shapeText(size) + ", got " + got);
  }
  Eigen::VectorXd v(a.shape(0));
  for (long i = 0; i < v.size(); ++i) v[i] = a.data()[i];
  if (finite) checkFinite(v.data(), v.size(), name, 0);
  return v;
}

Eigen::MatrixXd toMatrix(py::handle obj, const std::string& name, long rows, long cols,
                         bool finite) {
  const auto a = asArray(obj, name);
  if (a.ndim() != 2 || (rows >= 0 && a.shape(0) != rows) || (cols >= 0 && a.shape(1) != cols)) {
    std::string got = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) got += (i ? ", " : "") + std::to_string(a.shape(i));
    got += a.ndim() == 1 ? ",)" : ")";
    valueError(name + ": expected shape " + shapeText(rows, cols) + ", got " + got);
  }
  const long r = a.shape(0), c = a.shape(1);
  if (finite) checkFinite(a.data(), r * c, name, c);
  Eigen::MatrixXd m(r, c);
  for (long i = 0; i < r; ++i)
    for (long j = 0; j < c; ++j) m(i, j) = a.data()[i * c + j];
  return m;
}

py::array_t<double> fromVector(const Eigen::Ref<const Eigen::VectorXd>& v) {
  py::array_t<double> a(v.size());
  for (long i = 0; i < v.size(); ++i) a.mutable_data()[i] = v[i];
  return a;
}

py::array_t<double> fromMatrix(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  py::array_t<double> a({m.rows(), m.cols()});
  double* out = a.mutable_data();
  for (long i = 0; i < m.rows(); ++i)
    for (long j = 0; j < m.cols(); ++j) out[i * m.cols() + j] = m(i, j);
  return a;
}

py::array_t<double> fromColumns(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  py::array_t<double> a({m.cols(), m.rows()});
  double* out = a.mutable_data();
  for (long j = 0; j < m.cols(); ++j)
    for (long i = 0; i < m.rows(); ++i) out[j * m.rows() + i] = m(i, j);
  return a;
}

void requireFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) return;
  const std::string message = what + " '" + path + "' does not exist";
  PyErr_SetString(PyExc_FileNotFoundError, message.c_str());
  throw py::error_already_set();
}

std::string optionText(py::handle value, const std::string& key) {
  const py::module_ np = py::module_::import("numpy");
  if (py::isinstance<py::array>(value))
    throw py::type_error(key + ": expected a bool, int, float or str, got an array");
  if (py::isinstance<py::bool_>(value) || py::isinstance(value, np.attr("bool_")))
    return py::cast<bool>(py::bool_(py::reinterpret_borrow<py::object>(value))) ? "true" : "false";
  if (PyIndex_Check(value.ptr())) {  // int and NumPy's integers
    const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
    if (!index) throw py::error_already_set();
    return py::str(index).cast<std::string>();
  }
  if (py::isinstance<py::float_>(value) || py::isinstance(value, np.attr("floating"))) {
    const double v = py::cast<double>(py::float_(py::reinterpret_borrow<py::object>(value)));
    if (std::isnan(v)) throw py::value_error(key + ": expected a number, got NaN");
    return option_text::formatReal(v);
  }
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  throw py::type_error(key + ": expected a bool, int, float or str, got " +
                       py::str(py::type::of(value).attr("__name__")).cast<std::string>());
}

}  // namespace imitate::py_bind
