// Demonstrations, GMM models, GMR and arm kinematics.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include <fstream>
#include <sstream>

#include "bindings.hpp"
#include "convert.hpp"
#include "imitate/collision/urdf_arm.hpp"
#include "imitate/core/demonstrations.hpp"
#include "imitate/core/gmm.hpp"
#include "imitate/core/gmr.hpp"

namespace imitate::py_bind {

namespace {

using ArmPtr = std::shared_ptr<ArmModel>;  // pybind11 holders cannot be const; never mutated
using ModelPtr = std::shared_ptr<VelocityModel>;

DemoSet demosFromPython(const py::object& demos_in, const py::object& names) {
  DemoSet set;
  if (py::isinstance<py::str>(demos_in) || !py::isinstance<py::sequence>(demos_in))
    throw py::type_error("demos: expected a sequence of (t, x) pairs");
  const py::sequence demos = py::reinterpret_borrow<py::sequence>(demos_in);
  if (demos.size() == 0) throw py::value_error("demos: expected at least one (t, x) pair");
  int id = 0;
  for (const py::handle item : demos) {
    const std::string where = "demos[" + std::to_string(id) + "]";
    if (!py::isinstance<py::tuple>(item) && !py::isinstance<py::list>(item))
      throw py::value_error(where + ": expected a pair (t, x): t of shape (M,), x of shape (M, d)");
    const py::sequence pair = py::reinterpret_borrow<py::sequence>(item);
    if (pair.size() != 2)
      throw py::value_error(where + ": expected a pair (t, x), got " + std::to_string(pair.size()) +
                            " items");
    Demonstration d;
    d.id = id + 1;
    d.t = toVector(pair[0], where + ".t");
    const Eigen::MatrixXd x = toMatrix(pair[1], where + ".x", d.t.size(), -1);
    d.x = x.transpose();
    set.demos.push_back(std::move(d));
    ++id;
  }
  const int dim = static_cast<int>(set.demos[0].x.rows());
  if (names.is_none()) {
    for (int j = 0; j < dim; ++j) set.names.push_back("q" + std::to_string(j));
  } else {
    if (py::isinstance<py::str>(names) || !py::isinstance<py::sequence>(names))
      throw py::type_error("names: expected a sequence of " + std::to_string(dim) + " strings");
    for (const py::handle n : names) {
      if (!py::isinstance<py::str>(n))
        throw py::type_error("names: expected strings, got " +
                             py::str(py::type::of(n).attr("__name__")).cast<std::string>());
      set.names.push_back(n.cast<std::string>());
    }
  }
  set.validate("demos");
  return set;
}

py::dict modelDict(const VelocityModel& m) {
  const int K = m.gmm.size(), D = m.gmm.dim();
  py::array_t<double> priors(K), means({K, D}), covs({K, D, D});
  for (int k = 0; k < K; ++k) {
    const auto& c = m.gmm.component(k);
    priors.mutable_data()[k] = c.prior;
    for (int i = 0; i < D; ++i) {
      means.mutable_data()[k * D + i] = c.mean[i];
      for (int j = 0; j < D; ++j) covs.mutable_data()[(k * D + i) * D + j] = c.covariance(i, j);
    }
  }
  py::dict d;
  d["priors"] = priors;
  d["means"] = means;
  d["covariances"] = covs;
  return d;
}

Eigen::VectorXd midPosture(const ArmModel& arm) {
  const JointLimits& l = arm.limits();
  Eigen::VectorXd q(arm.dof());
  for (int i = 0; i < q.size(); ++i)
    q[i] = std::isfinite(l.lower[i]) && std::isfinite(l.upper[i]) ? 0.5 * (l.lower[i] + l.upper[i])
                                                                  : 0.0;
  return q;
}

}  // namespace

void bindCore(py::module_& m) {
  // ---- demonstrations -----------------------------------------------------------------------
  py::class_<DemoSet>(m, "Demonstrations",
                      "A set of demonstrations: each a pair (t, x), t of shape (M,) [s] strictly "
                      "increasing, x of shape (M, d) (one row per sample). All share d and the "
                      "dimension names.")
      .def(py::init(&demosFromPython), py::arg("demos"), py::arg("names") = py::none(),
           "Demonstrations([(t, x), ...], names=None): names default to q0..q{d-1}.")
      .def_static(
          "read",
          [](const std::filesystem::path& path) {
            requireFile(path.string(), "demonstrations file");
            return readDemoCsv(path.string());
          },
          py::arg("path"),
          "Reads the demonstrations CSV (columns demo, t, then one per dimension).")
      .def(
          "write",
          [](const DemoSet& s, const std::filesystem::path& path) {
            writeDemoCsv(s, path.string());
          },
          py::arg("path"), "Writes the demonstrations CSV.")
      .def(
          "to_csv",
          [](const DemoSet& s) {
            std::ostringstream out;
            writeDemoCsv(s, out);
            return out.str();
          },
          "The CSV text.")
      .def_static(
          "from_csv",
          [](const std::string& text, const std::string& source) {
            std::istringstream in(text);
            return parseDemoCsv(in, source);
          },
          py::arg("text"), py::arg("source") = "<string>", "Parses CSV text.")
      .def_property_readonly("names", [](const DemoSet& s) { return s.names; })
      .def_property_readonly("dim", &DemoSet::dim)
      .def_property_readonly("total_samples", &DemoSet::totalSamples)
      .def("__len__", [](const DemoSet& s) { return s.demos.size(); })
      .def(
          "__getitem__",
          [](const DemoSet& s, long i) {
            const long n = static_cast<long>(s.demos.size());
            if (i < 0) i += n;
            if (i < 0 || i >= n) throw py::index_error("demonstration index out of range");
            const Demonstration& d = s.demos[static_cast<size_t>(i)];
            return py::make_tuple(fromVector(d.t), fromColumns(d.x));
          },
          "(t of shape (M,), x of shape (M, d))")
      .def("__repr__", [](const DemoSet& s) {
        return "<imitate.Demonstrations: " + std::to_string(s.demos.size()) +
               " demos, d=" + std::to_string(s.dim()) + ">";
      });

  // ---- models ---------------------------------------------------------------------------------
  py::class_<VelocityModel, ModelPtr>(
      m, "Model",
      "A GMM over [t; joint velocities] learned from demonstrations: K components of dimension "
      "D = 1 + n. Immutable.")
      .def_static(
          "load",
          [](const std::filesystem::path& path) {
            requireFile(path.string(), "model file");
            return std::make_shared<VelocityModel>(loadVelocityModel(path.string()));
          },
          py::arg("path"), "Reads a model JSON (as written by `imitate learn` or save()).")
      .def_static(
          "from_json",
          [](const std::string& text, const std::string& source) {
            return std::make_shared<VelocityModel>(velocityModelFromJson(text, source));
          },
          py::arg("text"), py::arg("source") = "<string>")
      .def(
          "save",
          [](const VelocityModel& v, const std::filesystem::path& path) {
            saveVelocityModel(v, path.string());
          },
          py::arg("path"))
      .def("to_json", [](const VelocityModel& v) { return velocityModelToJson(v); })
      .def_readonly("duration", &VelocityModel::duration, "T, the demonstrated duration [s]")
      .def_readonly("names", &VelocityModel::names)
      .def_property_readonly("dim", &VelocityModel::outputDim, "n, the number of joints")
      .def_property_readonly("components", [](const VelocityModel& v) { return v.gmm.size(); })
      .def_property_readonly(
          "priors", [](const VelocityModel& v) { return py::object(modelDict(v)["priors"]); },
          "(K,)")
      .def_property_readonly(
          "means", [](const VelocityModel& v) { return py::object(modelDict(v)["means"]); },
          "(K, D): row k is [mu_t, mu_v]")
      .def_property_readonly(
          "covariances",
          [](const VelocityModel& v) { return py::object(modelDict(v)["covariances"]); },
          "(K, D, D)")
      .def("__repr__", [](const VelocityModel& v) {
        return "<imitate.Model: K=" + std::to_string(v.gmm.size()) +
               ", n=" + std::to_string(v.outputDim()) + ", T=" + std::to_string(v.duration) + " s>";
      });

  m.def(
      "learn",
      [](const DemoSet& demos, int components, const std::string& init, int max_iterations,
         double tolerance, double regularization, double duration, int samples) {
        GmmFitOptions fit;
        fit.components = components;
        if (init == "time-slices")
          fit.init = GmmInit::kTimeSlices;
        else if (init == "kmeans")
          fit.init = GmmInit::kKMeans;
        else
          throw py::value_error("init: expected 'time-slices' or 'kmeans', got '" + init + "'");
        fit.max_iterations = max_iterations;
        fit.tolerance = tolerance;
        fit.regularization = regularization;
        std::string why;
        if (!fit.isValid(&why)) throw py::value_error(why);
        if (!(duration >= 0.0)) throw py::value_error("duration: expected a number >= 0 [s]");
        if (samples < 0) throw py::value_error("samples: expected an integer >= 0");
        const AlignmentOptions align{duration, samples};
        VelocityModel model;
        {
          py::gil_scoped_release release;
          model = learnVelocityModel(demos, fit, align);
        }
        return std::make_shared<VelocityModel>(std::move(model));
      },
      py::arg("demos"), py::arg("components") = GmmFitOptions{}.components,
      py::arg("init") = "time-slices", py::arg("max_iterations") = GmmFitOptions{}.max_iterations,
      py::arg("tolerance") = GmmFitOptions{}.tolerance,
      py::arg("regularization") = GmmFitOptions{}.regularization, py::arg("duration") = 0.0,
      py::arg("samples") = 0,
      "Fits a K-component GMM over [t; velocities] of the demonstrations, aligned to a common "
      "duration (0: their mean) and sample count (0: their mean count). EM, deterministic.");

  m.def(
      "gmr",
      [](const VelocityModel& model, py::handle times, const std::string& variance) {
        const Eigen::VectorXd t = toVector(times, "times");
        GmrVariance v;
        if (variance == "paper")
          v = GmrVariance::kPaper;
        else if (variance == "exact")
          v = GmrVariance::kExact;
        else
          throw py::value_error("variance: expected 'paper' or 'exact', got '" + variance + "'");
        const Gmr g(model.gmm);
        const int n = model.outputDim();
        py::array_t<double> mean({static_cast<long>(t.size()), static_cast<long>(n)});
        py::array_t<double> cov(
            {static_cast<long>(t.size()), static_cast<long>(n), static_cast<long>(n)});
        Eigen::VectorXd mu(n);
        Eigen::MatrixXd c(n, n);
        for (long i = 0; i < t.size(); ++i) {
          g.evaluate(t[i], mu, c, v);
          for (int a = 0; a < n; ++a) {
            mean.mutable_data()[i * n + a] = mu[a];
            for (int b = 0; b < n; ++b) cov.mutable_data()[(i * n + a) * n + b] = c(a, b);
          }
        }
        return py::make_tuple(mean, cov);
      },
      py::arg("model"), py::arg("times"), py::arg("variance") = "paper",
      "Gaussian mixture regression of the velocities at `times` (N,): (mean (N, n), covariance "
      "(N, n, n)). variance 'paper' is eq. 7 as printed, 'exact' the mixture's total variance.");

  // ---- arms -----------------------------------------------------------------------------------
  py::class_<ArmModel, ArmPtr>(m, "Arm",
                               "A serial arm's kinematics: FK, Jacobian and IK of its tool point. "
                               "Joint vectors have shape (n,) [rad, or m for prismatic joints].")
      .def_static(
          "hoap3", []() { return std::make_shared<ArmModel>(ArmModel::hoap3()); },
          "The HOAP-3-like 4-DOF arm of the paper.")
      .def_static(
          "panda", []() { return std::make_shared<ArmModel>(pandaArm().arm); },
          "The Franka Emika Panda (7 DOF), from the URDF shipped with the library.")
      .def_static(
          "from_urdf",
          [](const std::filesystem::path& urdf_path, const std::filesystem::path& srdf_path,
             const std::string& base_link, const std::string& tip_link) {
            const std::string urdf = urdf_path.string(), srdf = srdf_path.string();
            requireFile(urdf, "URDF file");
            if (!srdf.empty()) requireFile(srdf, "SRDF file");
            UrdfArmOptions o;
            o.base_link = base_link;
            o.tip_link = tip_link;
            return std::make_shared<ArmModel>(loadUrdfArm(urdf, srdf, o).arm);
          },
          py::arg("urdf"), py::arg("srdf") = "", py::arg("base_link") = "",
          py::arg("tip_link") = "",
          "The chain from base_link to tip_link of a URDF (defaults: the root; the SRDF's end "
          "effector or the deepest leaf).")
      .def_property_readonly("name", &ArmModel::name)
      .def_property_readonly("dof", &ArmModel::dof)
      .def_property_readonly("joint_names", &ArmModel::jointNames)
      .def_property_readonly(
          "lower", [](const ArmModel& a) { return fromVector(a.limits().lower); },
          "(n,) lower joint limits")
      .def_property_readonly(
          "upper", [](const ArmModel& a) { return fromVector(a.limits().upper); },
          "(n,) upper joint limits")
      .def_property_readonly("reach", &ArmModel::reach, "an upper bound of the tool's reach [m]")
      .def(
          "fk",
          [](const ArmModel& a, py::handle q) {
            const Eigen::Vector3d p = a.handPosition(toVector(q, "q", a.dof()));
            return fromVector(p);
          },
          py::arg("q"), "The tool point's world position (3,) [m] at posture q (n,).")
      .def(
          "tool_pose",
          [](const ArmModel& a, py::handle q) {
            ArmData data(a);
            a.forwardKinematics(toVector(q, "q", a.dof()), data);
            return fromMatrix(a.toolPose(data).matrix());
          },
          py::arg("q"), "The tool frame's world pose as a (4, 4) homogeneous matrix.")
      .def(
          "joint_positions",
          [](const ArmModel& a, py::handle q) {
            ArmData data(a);
            a.forwardKinematics(toVector(q, "q", a.dof()), data);
            return fromColumns(data.points);
          },
          py::arg("q"), "(n + 1, 3): the joint origins, then the tool point [m].")
      .def(
          "jacobian",
          [](const ArmModel& a, py::handle q) {
            ArmData data(a);
            a.computeJacobian(toVector(q, "q", a.dof()), data);
            return fromMatrix(data.jacobian);
          },
          py::arg("q"), "(6, n) geometric Jacobian of the tool point: linear rows, then angular.")
      .def(
          "ik",
          [](const ArmModel& a, py::handle target, py::handle seed, double tolerance,
             int max_iterations) {
            IkOptions o;
            o.tolerance = tolerance;
            o.max_iterations = max_iterations;
            std::string why;
            if (!o.isValid(&why)) throw py::value_error(why);
            const Eigen::VectorXd s =
                seed.is_none() ? midPosture(a) : toVector(seed, "seed", a.dof());
            const Eigen::Vector3d t = toVector(target, "target", 3);
            return fromVector(a.inverseKinematics(t, s, o));
          },
          py::arg("target"), py::arg("seed") = py::none(),
          py::arg("tolerance") = IkOptions{}.tolerance,
          py::arg("max_iterations") = IkOptions{}.max_iterations,
          "A posture (n,) within the limits whose tool point is at target (3,) [m] (damped least "
          "squares from seed, default the middle of the limits, then further seeds). ValueError "
          "when the target is out of reach.")
      .def("__repr__", [](const ArmModel& a) {
        return "<imitate.Arm " + a.name() + ": " + std::to_string(a.dof()) + " joints>";
      });
}

}  // namespace imitate::py_bind
