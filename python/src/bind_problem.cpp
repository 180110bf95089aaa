// Problems, rollouts, the method registry and solve().
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <limits>
#include <thread>

#include "bindings.hpp"
#include "convert.hpp"
#include "imitate/core/method.hpp"
#include "imitate/core/problem.hpp"
#include "imitate/core/random.hpp"
#include "imitate/experiments/method_registry.hpp"
#include "imitate/experiments/problem_options.hpp"
#include "imitate/experiments/problem_setup.hpp"
#include "imitate/experiments/warm_start.hpp"
#include "interruptible.hpp"

namespace imitate::py_bind {

namespace {

/// A Problem with the setup it was built from (so solve() can rebuild it for a method that
/// needs other options) and one workspace for evaluate(), used under the GIL only.
struct PyProblem {
  ProblemSetup setup;
  ResolvedProblem resolved;
  std::shared_ptr<ProblemWorkspace> ws;

  const Problem& problem() const { return *resolved.problem; }
};

struct PyRollout {
  Rollout r;
  std::shared_ptr<const Problem> problem;
};

struct PySummary {
  Summary s;
  std::shared_ptr<const Problem> problem;
  std::uint64_t seed = 0;
  std::map<std::string, std::string> options;
};

PyProblem build(ProblemSetup setup) {
  PyProblem p;
  p.setup = std::move(setup);
  {
    py::gil_scoped_release release;
    p.resolved = resolveProblem(p.setup);
  }
  p.ws = p.resolved.problem->makeWorkspace();
  return p;
}

void setOptions(ProblemSetup& setup, const py::dict& options) {
  const auto& table = problemSetupOptionTable();
  for (const auto& [k, v] : options) {
    const std::string key = py::str(k).cast<std::string>();
    table.set(setup, key, optionText(v, key), "problem");
  }
  std::string why;
  if (!table.validate(setup, &why)) throw py::value_error(why);
}

PyProblem makeProblem(const py::object& scene, const py::object& model, const py::object& start,
                      const py::object& goal, const py::object& options, bool use_arm) {
  ProblemSetup s;
  s.use_arm = use_arm;
  if (py::isinstance<py::dict>(scene)) {  // the scene YAML's keys (JSON is YAML)
    s.scene_yaml = py::module_::import("json").attr("dumps")(scene).cast<std::string>();
  } else if (py::hasattr(scene, "__fspath__")) {
    s.scene_path = py::module_::import("os").attr("fspath")(scene).cast<std::string>();
    requireFile(s.scene_path, "scene file");
  } else if (py::isinstance<PyScene>(scene)) {
    const PyScene& ps = scene.cast<const PyScene&>();
    s.scene_yaml = ps.yaml;
    s.scene_dir = ps.dir;
  } else if (py::isinstance<py::str>(scene)) {
    s.scene_path = scene.cast<std::string>();
    if (!isBuiltinSceneName(s.scene_path)) requireFile(s.scene_path, "scene file");
  } else if (!scene.is_none()) {
    throw py::type_error("scene: expected an imitate.Scene, a path, a built-in name or a dict");
  }
  if (py::isinstance<VelocityModel>(model)) {
    s.model_json = velocityModelToJson(model.cast<const VelocityModel&>());
  } else if (py::isinstance<py::str>(model) || py::hasattr(model, "__fspath__")) {
    s.model_path = py::str(py::module_::import("os").attr("fspath")(model)).cast<std::string>();
    requireFile(s.model_path, "model file");
  } else if (!model.is_none()) {
    throw py::type_error("model: expected an imitate.Model, a path or None");
  }
  if (PyIndex_Check(start.ptr()) && !py::isinstance<py::bool_>(start) &&
      !py::isinstance<py::array>(start)) {  // int or a NumPy integer: a 1-based index
    const py::object as_int = py::reinterpret_steal<py::object>(PyNumber_Index(start.ptr()));
    if (!as_int) throw py::error_already_set();
    int overflow = 0;
    const long long index = PyLong_AsLongLongAndOverflow(as_int.ptr(), &overflow);
    if (overflow != 0 || index < 1 || index > std::numeric_limits<int>::max())
      throw py::value_error("start: a 1-based start index is an integer >= 1, got " +
                            py::str(start).cast<std::string>());
    s.start_index = static_cast<int>(index);
  } else if (!start.is_none()) {
    s.start = toVector(start, "start");
  }
  if (!goal.is_none()) s.goal = toVector(goal, "goal");
  if (!options.is_none()) setOptions(s, options.cast<py::dict>());
  if (use_arm && !s.start && s.start_index == 0) s.start_index = 1;
  return build(std::move(s));
}

py::dict historyDict(const std::vector<TrialRecord>& h) {
  const long n = static_cast<long>(h.size());
  py::array_t<long> trial(n);
  py::array_t<double> reward(n), dist(n);
  py::array_t<bool> collided(n), success(n);
  for (long i = 0; i < n; ++i) {
    trial.mutable_data()[i] = h[i].trial;
    reward.mutable_data()[i] = h[i].reward;
    dist.mutable_data()[i] = h[i].final_distance;
    collided.mutable_data()[i] = h[i].collided;
    success.mutable_data()[i] = h[i].success;
  }
  py::dict d;
  d["trial"] = trial;
  d["reward"] = reward;
  d["final_distance"] = dist;
  d["collided"] = collided;
  d["success"] = success;
  return d;
}

py::object trajectoryDict(const Trajectory& t) {
  py::dict d;
  d["t"] = fromVector(t.t);
  d["q"] = fromColumns(t.q);
  d["dq"] = fromColumns(t.dq);
  return std::move(d);
}

Budget makeBudget(long max_trials, long max_rollouts, double max_time, bool stop_at_success) {
  Budget b;
  b.max_trials = max_trials;
  b.max_rollouts = max_rollouts;
  b.max_wall_time_s = max_time;
  b.stop_at_success = stop_at_success;
  std::string why;
  if (!b.isValid(&why)) throw py::value_error(why);
  return b;
}

}  // namespace

void bindProblem(py::module_& m) {
  py::class_<PyRollout>(m, "Rollout", "One scored rollout of the modulated DS.")
      .def_property_readonly(
          "reward", [](const PyRollout& r) { return r.r.reward.total; },
          "the total reward (eq. 13)")
      .def_property_readonly(
          "reward_parts", [](const PyRollout& r) { return r.r.reward.labelled(); },
          "the reward's labelled parts: deviation, goal_term, penetration (they sum to reward)")
      .def_property_readonly("success", [](const PyRollout& r) { return r.r.success; })
      .def_property_readonly(
          "final_distance", [](const PyRollout& r) { return r.r.final_distance; },
          "|q_N - goal| [rad]")
      .def_property_readonly(
          "min_clearance", [](const PyRollout& r) { return r.r.min_clearance; },
          "the smallest clearance along the rollout [m]; inf without a contact model. A blocking "
          "contact model stops the arm at the surface, so a blocked rollout has a clearance near "
          "0 and collided=True")
      .def_property_readonly("collided", [](const PyRollout& r) { return r.r.collided; })
      .def_property_readonly("contact_steps", [](const PyRollout& r) { return r.r.contact_steps; })
      .def_property_readonly(
          "steps", [](const PyRollout& r) { return r.r.steps; },
          "steps the rollout used: N = Problem.steps, or fewer when the converge horizon settled")
      .def_property_readonly(
          "trajectory", [](const PyRollout& r) { return trajectoryDict(r.r.usedTrajectory()); },
          "dict: t (N + 1,) [s], q (N + 1, n) postures [rad], dq (N + 1, n) velocities [rad/s]; "
          "N the steps used")
      .def_property_readonly(
          "hand",
          [](const PyRollout& r) -> py::object {
            if (!r.problem->arm()) return py::none();
            return fromColumns(r.problem->handPath(r.r.usedTrajectory()));
          },
          "(N + 1, 3): the tool point's path [m]; None for the pure DS")
      .def("__repr__", [](const PyRollout& r) {
        return "<imitate.Rollout reward=" + std::to_string(r.r.reward.total) +
               " success=" + (r.r.success ? "True" : "False") +
               " final_distance=" + std::to_string(r.r.final_distance) + ">";
      });

  py::class_<PyProblem>(
      m, "Problem",
      "The problem every method optimises: the K x n velocity means of the GMM (flattened "
      "row-major, shape (K*n,)) -> a scored rollout of the DS on the scene. Immutable.")
      .def(py::init(&makeProblem), py::arg("scene") = py::none(), py::arg("model") = py::none(),
           py::arg("start") = py::none(), py::arg("goal") = py::none(),
           py::arg("options") = py::none(), py::arg("use_arm") = true,
           "Problem(scene=None, model=None, start=1, goal=None, options=None, use_arm=True).\n"
           "scene: a Scene, a YAML path or a built-in name ('paper', 'panda'); None: the paper's.\n"
           "model: a Model or a JSON path; None: learned from the default demonstrations.\n"
           "start: a 1-based index into the scene's starts (1 = lowest) or a posture (n,).\n"
           "goal: a posture (n,); None: IK of the scene's target.\n"
           "options: problem options by name, e.g. {'contact': 'penalty', 'settle_time': 1.0}; "
           "problem_option_names() lists them.")
      .def_static(
          "load",
          [](const std::filesystem::path& file) {
            const std::string path = file.string();
            requireFile(path, "problem file");
            return build(setupFromDescription(path));
          },
          py::arg("path"),
          "The problem of a JSON file written by `imitate problem` (hash checked).")
      .def_property_readonly("parameter_count",
                             [](const PyProblem& p) { return p.problem().parameterCount(); })
      .def_property_readonly("dim", [](const PyProblem& p) { return p.problem().dim(); })
      .def_property_readonly("components",
                             [](const PyProblem& p) { return p.problem().components(); })
      .def_property_readonly(
          "steps", [](const PyProblem& p) { return p.problem().steps(); },
          "N, the capacity: profiles, explorations and paths have N steps; a rollout may use "
          "fewer (Rollout.steps) under the converge horizon")
      .def_property_readonly("parameter_names",
                             [](const PyProblem& p) { return p.problem().parameterNames(); })
      .def_property_readonly(
          "initial_parameters",
          [](const PyProblem& p) { return fromVector(p.problem().initialParameters()); },
          "(K*n,) the model's own velocity means: the first trial")
      .def_property_readonly("start",
                             [](const PyProblem& p) { return fromVector(p.problem().start()); })
      .def_property_readonly("goal",
                             [](const PyProblem& p) { return fromVector(p.problem().goal()); })
      .def_property_readonly(
          "first_profile",
          [](const PyProblem& p) { return fromColumns(p.problem().firstProfile()); },
          "(N, n): the unadapted model's velocity profile, the reward's reference")
      .def_property_readonly(
          "options", [](const PyProblem& p) { return problemSetupOptionTable().toMap(p.setup); },
          "every problem option as text")
      .def_property_readonly(
          "scene",
          [](const PyProblem& p) -> py::object {
            if (!p.resolved.scene) return py::none();
            if (!p.setup.scene_yaml.empty())
              return py::cast(
                  PyScene{p.resolved.scene, p.setup.scene_yaml, p.setup.scene_dir, "<problem>"});
            // A path or built-in name: its text now (the scene itself is the one
            // resolved).
            PyScene s = sceneSource(p.setup.scene_path.empty() ? "paper" : p.setup.scene_path);
            s.scene = p.resolved.scene;
            return py::cast(s);
          })
      .def_property_readonly("model",
                             [](const PyProblem& p) {
                               // The holder must be non-const for pybind11; Model has no mutating
                               // method.
                               return std::shared_ptr<VelocityModel>(
                                   p.resolved.problem,
                                   const_cast<VelocityModel*>(&p.problem().model()));
                             })
      .def_property_readonly("arm",
                             [](const PyProblem& p) -> py::object {
                               if (!p.problem().arm()) return py::none();
                               return py::cast(std::shared_ptr<ArmModel>(
                                   p.resolved.problem, const_cast<ArmModel*>(p.problem().arm())));
                             })
      .def(
          "bounds",
          [](const PyProblem& p, double radius) {
            if (!(radius > 0.0)) throw py::value_error("radius: expected a number > 0 [rad/s]");
            Eigen::VectorXd lo, hi;
            p.problem().parameterBounds(radius, lo, hi);
            return py::make_tuple(fromVector(lo), fromVector(hi));
          },
          py::arg("radius") = 1.0,
          "(lower, upper), each (K*n,): the initial means +- radius [rad/s], the baselines' box")
      .def(
          "exploration_covariance",
          [](const PyProblem& p, int k) {
            if (k < 0 || k >= p.problem().components())
              throw py::index_error("component index out of range");
            return fromMatrix(p.problem().explorationCovariance(k));
          },
          py::arg("k"), "(n, n): Gaussian k's conditional velocity covariance [(rad/s)^2]")
      .def(
          "profile",
          [](const PyProblem& p, py::handle x) {
            const Problem& pr = p.problem();
            Eigen::MatrixXd out(pr.dim(), pr.steps());
            pr.profile(toVector(x, "x", pr.parameterCount()), out);
            return fromColumns(out);
          },
          py::arg("x"), "(N, n): the velocity profile of parameters x (K*n,)")
      .def(
          "evaluate",
          [](PyProblem& p, py::handle x, py::handle exploration) {
            const Problem& pr = p.problem();
            const Eigen::VectorXd v = toVector(x, "x", pr.parameterCount());
            if (exploration.is_none()) return PyRollout{pr.evaluate(v, *p.ws), p.resolved.problem};
            const Eigen::MatrixXd e =
                toMatrix(exploration, "exploration", pr.steps(), pr.dim()).transpose();
            return PyRollout{pr.evaluate(v, e, *p.ws), p.resolved.problem};
          },
          py::arg("x"), py::arg("exploration") = py::none(),
          "The rollout of parameters x (K*n,); with exploration (N, n) added to the profile, the "
          "stochastic policy's rollout. Deterministic. Holds the GIL (one rollout is tens of "
          "microseconds): Python threads calling it run one at a time; use evaluate_batch to "
          "run rollouts in parallel.")
      .def(
          "evaluate_path",
          [](PyProblem& p, py::handle path) {
            const Problem& pr = p.problem();
            const Eigen::MatrixXd given = toMatrix(path, "path", -1, pr.dim());
            const long rows = given.rows(), full = pr.steps() + 1L;
            if (rows < 1 || rows > full)
              throw py::value_error("path: expected shape " + shapeText(full, pr.dim()) +
                                    " or fewer rows, got (" + std::to_string(rows) + ", " +
                                    std::to_string(pr.dim()) + ")");
            // A shorter path (e.g. a rollout's used trajectory) holds its last posture.
            Eigen::MatrixXd q(pr.dim(), full);
            q.leftCols(rows) = given.transpose();
            for (long k = rows; k < full; ++k) q.col(k) = q.col(rows - 1);
            return PyRollout{pr.evaluatePath(q, *p.ws), p.resolved.problem};
          },
          py::arg("path"),
          "Scores a joint path (N + 1, n) (row 0 the start) exactly as a rollout is scored; a "
          "path of fewer rows (e.g. a rollout's trajectory, which has its used steps only) "
          "holds its last posture for the remaining steps.")
      .def(
          "evaluate_batch",
          [](const PyProblem& p, py::handle xs, int threads) {
            const Problem& pr = p.problem();
            const long P = pr.parameterCount();
            const auto a = asArray(xs, "X");
            if (a.ndim() != 2 || a.shape(1) != P)
              throw py::value_error("X: expected shape " + shapeText(-1, P) +
                                    " (one parameter "
                                    "vector per row), got ndim " +
                                    std::to_string(a.ndim()) +
                                    (a.ndim() >= 2
                                         ? " with " + std::to_string(a.shape(1)) + " columns"
                                         : std::string()));
            const long B = a.shape(0);
            for (long i = 0; i < B * P; ++i)
              if (!std::isfinite(a.data()[i]))
                throw py::value_error("X[" + std::to_string(i / P) + ", " + std::to_string(i % P) +
                                      "] is not finite");
            if (threads < 0 || threads > 1024)
              throw py::value_error("threads: expected an integer in [0, 1024], got " +
                                    std::to_string(threads));
            int workers = threads > 0
                              ? threads
                              : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
            workers = static_cast<int>(std::min<long>(workers, std::max<long>(B, 1)));
            // Row-major B x P is column-major P x B: column i is row i, no copy.
            const Eigen::Map<const Eigen::MatrixXd> X(a.data(), P, B);
            Eigen::VectorXd reward(B), dist(B), clear(B);
            std::vector<char> success(static_cast<size_t>(B)), collided(static_cast<size_t>(B));
            std::atomic<long> next{0};
            std::atomic<bool> stop{false};
            runInterruptible(stop, [&] {
              auto work = [&] {
                auto ws = pr.makeWorkspace();
                for (long i; !stop.load(std::memory_order_relaxed) && (i = next++) < B;) {
                  const Rollout& r = pr.evaluate(X.col(i), *ws);
                  reward[i] = r.reward.total;
                  dist[i] = r.final_distance;
                  clear[i] = r.min_clearance;
                  success[static_cast<size_t>(i)] = r.success;
                  collided[static_cast<size_t>(i)] = r.collided;
                }
              };
              std::vector<std::thread> pool;
              std::exception_ptr error;
              std::mutex mu;
              auto guarded = [&] {
                try {
                  work();
                } catch (...) {
                  std::lock_guard<std::mutex> lock(mu);
                  if (!error) error = std::current_exception();
                  stop = true;
                }
              };
              try {
                for (int w = 1; w < workers; ++w) pool.emplace_back(guarded);
              } catch (const std::system_error&) {  // no more threads: the ones started finish
                std::lock_guard<std::mutex> lock(mu);
                if (!error) error = std::current_exception();
                stop = true;
              }
              if (!stop) guarded();
              for (auto& t : pool) t.join();
              if (error) std::rethrow_exception(error);
            });
            py::array_t<bool> succ(B), coll(B);
            for (long i = 0; i < B; ++i) {
              succ.mutable_data()[i] = success[static_cast<size_t>(i)] != 0;
              coll.mutable_data()[i] = collided[static_cast<size_t>(i)] != 0;
            }
            py::dict d;
            d["reward"] = fromVector(reward);
            d["success"] = succ;
            d["final_distance"] = fromVector(dist);
            d["min_clearance"] = fromVector(clear);
            d["collided"] = coll;
            return d;
          },
          py::arg("X"), py::arg("threads") = 1,
          "Rollouts of every row of X (B, K*n) on `threads` threads (0: one per core), with the "
          "GIL released: a dict of (B,) arrays reward, success, final_distance, min_clearance, "
          "collided, in row order. The numbers do not depend on threads.")
      .def(
          "describe",
          [](const PyProblem& p, double bound_radius) {
            return describeProblem(p.setup, p.resolved, bound_radius);
          },
          py::arg("bound_radius") = 1.0,
          "The problem as the JSON text `imitate problem` writes (Problem.load reads it back).")
      .def_property_readonly("hash",
                             [](const PyProblem& p) { return problemHash(p.setup, p.resolved); })
      .def("__repr__", [](const PyProblem& p) {
        const Problem& pr = p.problem();
        return "<imitate.Problem: " + std::to_string(pr.components()) + " x " +
               std::to_string(pr.dim()) + " parameters, " + std::to_string(pr.steps()) + " steps>";
      });

  m.def(
      "problem_option_names", []() { return problemSetupOptionTable().keys(); },
      "The names Problem(options=...) takes.");
  m.def("methods", &methodNames, "The names solve() takes (families such as nlopt:<ALGORITHM>).");

  py::class_<PySummary>(m, "Summary", "What a method did on a problem.")
      .def_property_readonly("method", [](const PySummary& s) { return s.s.method; })
      .def_property_readonly("status",
                             [](const PySummary& s) { return std::string(toString(s.s.status)); })
      .def_property_readonly("success", [](const PySummary& s) { return s.s.success(); })
      .def_property_readonly("message", [](const PySummary& s) { return s.s.message; })
      .def_property_readonly("trials", [](const PySummary& s) { return s.s.trials; })
      .def_property_readonly("rollouts", [](const PySummary& s) { return s.s.rollouts; })
      .def_property_readonly("wall_time_s", [](const PySummary& s) { return s.s.wall_time_s; })
      .def_property_readonly(
          "first_success_trial", [](const PySummary& s) { return s.s.first_success_trial; },
          "1-based; -1 if never")
      .def_property_readonly(
          "best_params", [](const PySummary& s) { return fromVector(s.s.best_params); }, "(K*n,)")
      .def_property_readonly("best_reward", [](const PySummary& s) { return s.s.best_reward; })
      .def_property_readonly(
          "final_params", [](const PySummary& s) { return fromVector(s.s.final_params); }, "(K*n,)")
      .def_property_readonly(
          "history", [](const PySummary& s) { return historyDict(s.s.history); },
          "dict of (trials,) arrays: trial, reward, final_distance, collided, success")
      .def_property_readonly(
          "rollout",
          [](const PySummary& s) -> py::object {
            if (!s.s.final_rollout) return py::none();
            return py::cast(PyRollout{*s.s.final_rollout, s.problem});
          },
          "the successful rollout, or the best one; None if no trial ran")
      .def_property_readonly(
          "trajectory",
          [](const PySummary& s) -> py::object {
            if (!s.s.final_rollout) return py::none();
            return trajectoryDict(s.s.final_rollout->usedTrajectory());
          },
          "the rollout's trajectory dict (t, q, dq); None if no trial ran")
      .def_property_readonly("properties", [](const PySummary& s) { return s.s.properties; })
      .def_property_readonly("seed", [](const PySummary& s) { return s.seed; })
      .def_property_readonly(
          "options", [](const PySummary& s) { return s.options; }, "the method's options as text")
      .def("__repr__", [](const PySummary& s) {
        return "<imitate.Summary " + s.s.method + ": " + toString(s.s.status) + " after " +
               std::to_string(s.s.trials) + " trials>";
      });

  m.def(
      "solve",
      [](const PyProblem& problem, const std::string& method, long budget, std::uint64_t seed,
         const py::object& options, long max_rollouts, double max_time, bool stop_at_success,
         const py::object& warm_start) {
        MethodSpec spec{method, {}};
        if (!options.is_none())
          for (const auto& [k, v] : options.cast<py::dict>()) {
            const std::string key = py::str(k).cast<std::string>();
            spec.options[key] = optionText(v, key);
          }
        std::shared_ptr<const Method> meth = makeMethod(spec);
        const ProblemRequirements req = meth->requirements();
        // A method that needs other problem options (the profile-only DS of nac-no-ds) gets
        // the same problem rebuilt with them.
        ProblemSetup setup = problem.setup;
        req.apply(setup.options);
        const auto& table = problemSetupOptionTable();
        std::shared_ptr<const Problem> pr = problem.resolved.problem;
        if (table.toMap(setup) != table.toMap(problem.setup)) pr = build(setup).resolved.problem;
        req.check(*pr, meth->name());
        if (!warm_start.is_none())
          meth = std::make_shared<WarmStartMethod>(
              meth, toVector(warm_start, "warm_start", pr->parameterCount()));
        Budget b = makeBudget(budget, max_rollouts, max_time, stop_at_success);
        std::atomic<bool> cancel{false};
        b.cancel = &cancel;
        PySummary out;
        out.problem = pr;
        out.seed = seed;
        out.options = meth->options();
        runInterruptible(cancel, [&] {
          Rng rng(seed);
          out.s = meth->solve(*pr, b, rng);
        });
        return out;
      },
      py::arg("problem"), py::arg("method") = "nac", py::arg("budget") = Budget{}.max_trials,
      py::arg("seed") = 1, py::arg("options") = py::none(), py::arg("max_rollouts") = 0,
      py::arg("max_time") = 0.0, py::arg("stop_at_success") = true,
      py::arg("warm_start") = py::none(),
      "Runs a method of the registry (methods()) on the problem: at most `budget` trials "
      "(max_rollouts: rollouts, 0 = budget; max_time: wall seconds, 0 = none), stopping at the "
      "first success unless stop_at_success=False. The same seed gives the same result. "
      "options: the method's settings by name (ValueError lists the valid ones). warm_start: "
      "velocity means (K*n,) to start from (e.g. a SolutionLibrary proposal): trial 1 is their "
      "rollout, then the method runs from them. The GIL is released; Ctrl-C cancels.");

  m.def(
      "_time_cpp_loop",
      [](const PyProblem& p, py::handle xs) {
        const Problem& pr = p.problem();
        const Eigen::MatrixXd X = toMatrix(xs, "X", -1, pr.parameterCount()).transpose();
        py::gil_scoped_release release;
        auto ws = pr.makeWorkspace();
        const auto t0 = std::chrono::steady_clock::now();
        double sink = 0.0;
        for (long i = 0; i < X.cols(); ++i) sink += pr.evaluate(X.col(i), *ws).reward.total;
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return std::make_pair(s, sink);
      },
      py::arg("problem"), py::arg("X"),
      "Benchmark aid: (seconds, sum of rewards) of a plain C++ loop of rollouts over the rows "
      "of X on this thread, no Python in between (the reference evaluate_batch is measured "
      "against).");
}

}  // namespace imitate::py_bind
