#include "imitate/baselines/nlopt_method.hpp"

#include <nlopt.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <exception>
#include <memory>
#include <mutex>

#include "imitate/core/error.hpp"

namespace imitate {

const char* toString(ForcedStop reason) {
  switch (reason) {
    case ForcedStop::kNone:
      return "none";
    case ForcedStop::kSuccess:
      return "success";
    case ForcedStop::kBudget:
      return "budget";
    case ForcedStop::kTimeLimit:
      return "time_limit";
  }
  return "unknown";
}

// ---- algorithm names ------------------------------------------------------------------------

const std::vector<std::string>& nloptAlgorithmNames() {
  // NLopt's own names (nlopt_algorithm_to_string), so the table is exactly the library's.
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (int a = 0; a < NLOPT_NUM_ALGORITHMS; ++a)
      v.emplace_back(nlopt_algorithm_to_string(static_cast<nlopt_algorithm>(a)));
    return v;
  }();
  return names;
}

namespace {

std::string joinedNames(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

nlopt_algorithm algorithmOf(const std::string& name) {
  const auto& names = nloptAlgorithmNames();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    throw InputError("unknown NLopt algorithm '" + name + "'; valid: " + joinedNames(names));
  return static_cast<nlopt_algorithm>(it - names.begin());
}

bool compiledIn(const std::string& name) {
  return std::strstr(nlopt_algorithm_name(algorithmOf(name)), "NOT COMPILED") == nullptr;
}

bool inList(const std::string& name, std::initializer_list<const char*> list) {
  for (const char* x : list)
    if (name == x) return true;
  return false;
}

// NLopt's random generator is process-wide state of its API: see the header.
std::mutex& nloptRandomMutex() {
  static std::mutex m;
  return m;
}

struct OptDeleter {
  void operator()(nlopt_opt o) const { nlopt_destroy(o); }
};
using OptPtr = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, OptDeleter>;

}  // namespace

bool isNloptAlgorithm(const std::string& name) {
  const auto& names = nloptAlgorithmNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool nloptAlgorithmIsStochastic(const std::string& name) {
  return inList(name, {"GN_DIRECT_L_RAND", "GN_DIRECT_L_RAND_NOSCAL", "GD_STOGO_RAND", "LN_PRAXIS",
                       "GN_CRS2_LM", "GN_MLSL", "GD_MLSL", "GN_MLSL_LDS", "GD_MLSL_LDS", "G_MLSL",
                       "G_MLSL_LDS", "GN_ISRES", "GN_ESCH"});
}

bool nloptAlgorithmNeedsGradient(const std::string& name) {
  return name.rfind("LD_", 0) == 0 || name.rfind("GD_", 0) == 0;
}

bool nloptAlgorithmUsesLocal(const std::string& name) {
  return inList(name,
                {"GN_MLSL", "GD_MLSL", "GN_MLSL_LDS", "GD_MLSL_LDS", "G_MLSL", "G_MLSL_LDS",
                 "LN_AUGLAG", "LD_AUGLAG", "LN_AUGLAG_EQ", "LD_AUGLAG_EQ", "AUGLAG", "AUGLAG_EQ"});
}

const std::vector<std::string>& nloptListedAlgorithms() {
  static const std::vector<std::string> v = {
      "LN_COBYLA",  "LN_BOBYQA",  "LN_NEWUOA_BOUND", "LN_NELDERMEAD", "LN_SBPLX",
      "LN_PRAXIS",  "GN_CRS2_LM", "GN_ISRES",        "GN_ESCH",       "GN_DIRECT_L",
      "G_MLSL_LDS", "LD_LBFGS",   "LD_SLSQP",        "LD_MMA"};
  return v;
}

// ---- status mapping -------------------------------------------------------------------------

Status nloptStatus(int result, ForcedStop forced) {
  switch (forced) {
    case ForcedStop::kSuccess:
      return Status::kSuccess;
    case ForcedStop::kBudget:
      return Status::kBudgetExhausted;
    case ForcedStop::kTimeLimit:
      return Status::kTimeLimit;
    case ForcedStop::kNone:
      break;
  }
  switch (result) {
    case NLOPT_MAXEVAL_REACHED:
      return Status::kBudgetExhausted;
    case NLOPT_MAXTIME_REACHED:
      return Status::kTimeLimit;
    case NLOPT_SUCCESS:
    case NLOPT_STOPVAL_REACHED:
    case NLOPT_FTOL_REACHED:
    case NLOPT_XTOL_REACHED:
      return Status::kConverged;
    default:
      return Status::kFailure;  // negative codes, and anything unknown
  }
}

std::string nloptResultName(int result) {
  const char* s = nlopt_result_to_string(static_cast<nlopt_result>(result));
  return s ? std::string("NLOPT_") + s : "NLOPT_UNKNOWN(" + std::to_string(result) + ")";
}

// ---- options --------------------------------------------------------------------------------

const OptionTable<NloptOptions>& nloptOptionTable() {
  static const OptionTable<NloptOptions> table = [] {
    using R = OptionRange;
    OptionTable<NloptOptions> t("nlopt");
    t.choice("local", &NloptOptions::local, nloptAlgorithmNames(),
             "Local optimiser of the algorithms that run one (MLSL, AUGLAG)");
    t.real("bound_radius", &NloptOptions::bound_radius, R::above(0.0), "rad/s",
           "Half-width of the box around the initial means");
    t.real("initial_step", &NloptOptions::initial_step, R::atLeast(0.0), "rad/s",
           "NLopt's initial step, at most bound_radius / 2; 0: NLopt's own heuristic. Default "
           "0.5: a quarter of the default box's width, the reference rule and NLopt's own choice "
           "there (0.1 made COBYLA and Nelder-Mead converge against the plate from start 1)");
    t.real("init_perturbation", &NloptOptions::init_perturbation, R::atLeast(0.0), "rad/s",
           "Std of the seeded start perturbation; 0: none");
    t.real("xtol_rel", &NloptOptions::xtol_rel, R::atLeast(0.0), "",
           "Relative parameter tolerance (0 disables it)");
    t.real("xtol_abs", &NloptOptions::xtol_abs, R::atLeast(0.0), "rad/s",
           "Absolute parameter tolerance (0 disables it)");
    t.real("ftol_rel", &NloptOptions::ftol_rel, R::atLeast(0.0), "",
           "Relative objective tolerance (0 disables it)");
    t.real("ftol_abs", &NloptOptions::ftol_abs, R::atLeast(0.0), "",
           "Absolute objective tolerance in reward units (0 disables it)");
    t.real("stopval", &NloptOptions::stopval, R::any().withInf(), "",
           "Stop when the objective (-reward) falls below this; -inf disables it");
    t.choice("gradient", &NloptOptions::gradient,
             std::vector<std::pair<std::string, FiniteDifference>>{
                 {"forward", FiniteDifference::kForward}, {"central", FiniteDifference::kCentral}},
             "Finite-difference gradient estimate");
    t.real("fd_step", &NloptOptions::fd_step, R::above(0.0), "rad/s", "Finite-difference step");
    t.integer("population", &NloptOptions::population, R::closed(0, 1e6), "",
              "Population of CRS2/ISRES/ESCH/MLSL; 0: NLopt's default");
    t.check([](const NloptOptions& o) {
      return nloptAlgorithmUsesLocal(o.local) || !compiledIn(o.local)
                 ? "local must be a compiled-in algorithm that needs no local optimiser (got " +
                       o.local + ")"
                 : std::string();
    });
    return t;
  }();
  return table;
}

bool NloptOptions::isValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!isNloptAlgorithm(algorithm))
    return fail("unknown NLopt algorithm '" + algorithm +
                "'; valid: " + joinedNames(nloptAlgorithmNames()));
  if (!compiledIn(algorithm))
    return fail("NLopt algorithm " + algorithm + " is not compiled into this NLopt build");
  return nloptOptionTable().validate(*this, error);
}

void NloptOptions::set(const std::string& key, const std::string& value) {
  nloptOptionTable().set(*this, key, value);
}

std::map<std::string, std::string> NloptOptions::toMap() const {
  return nloptOptionTable().toMap(*this);
}

// ---- the method -----------------------------------------------------------------------------

NloptMethod::NloptMethod(NloptOptions options) : options_(std::move(options)) {
  std::string why;
  if (!options_.isValid(&why)) throw InputError(why);
}

namespace {

// What the objective callback needs; NLopt passes it back as f_data.
struct NloptRun {
  const Problem* problem = nullptr;
  ProblemWorkspace* ws = nullptr;
  TrialBook* book = nullptr;
  const Summary* summary = nullptr;
  long rollout_cap = 0;
  nlopt_opt opt = nullptr;
  bool central = true;
  double h = 1e-3;
  ForcedStop forced = ForcedStop::kNone;
  double last_f = HUGE_VAL;
  /// The smallest objective of the trials NLopt asked for: its minf is not reliable after a
  /// forced stop (COBYLA stopped in its first evaluation leaves it unset, measured 4.7e257).
  double best_f = HUGE_VAL;
  long gradients = 0;
  std::exception_ptr error;
  Eigen::VectorXd xp;

  void stop(ForcedStop why) {
    if (forced == ForcedStop::kNone) forced = why;
    nlopt_force_stop(opt);
  }
  ForcedStop outOfBudget() const {
    return book->timeUp() ? ForcedStop::kTimeLimit : ForcedStop::kBudget;
  }
  double objectiveAt(const Eigen::VectorXd& x) {
    const double f = -problem->evaluate(x, *ws).reward.total;
    book->countRollout();
    return f;
  }
};

double nloptObjective(unsigned n, const double* x, double* grad, void* data) {
  NloptRun& run = *static_cast<NloptRun*>(data);
  if (grad) std::fill(grad, grad + n, 0.0);
  try {
    // After a forced stop NLopt (or a local optimiser inside MLSL) may still call: no rollout.
    if (run.forced != ForcedStop::kNone || run.error) {
      nlopt_force_stop(run.opt);
      return run.last_f;
    }
    if (!run.book->canTrial()) {
      run.stop(run.outOfBudget());
      return run.last_f;
    }
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    const Rollout& r = run.problem->evaluate(xv, *run.ws);
    const double f = -r.reward.total;
    run.last_f = f;
    run.best_f = std::min(run.best_f, f);
    if (run.book->recordTrial(xv, r)) {
      run.stop(ForcedStop::kSuccess);
      return f;
    }
    if (!grad) return f;
    const long cost = static_cast<long>(n) * (run.central ? 2 : 1);
    if (run.rollout_cap - run.summary->rollouts < cost) {
      run.stop(ForcedStop::kBudget);
      return f;
    }
    for (unsigned i = 0; i < n; ++i) {
      if (!run.book->canRollout()) {  // only the wall time can end it here
        std::fill(grad, grad + n, 0.0);
        run.stop(run.outOfBudget());
        return f;
      }
      run.xp = xv;
      run.xp[i] = x[i] + run.h;
      const double fp = run.objectiveAt(run.xp);
      if (run.central) {
        run.xp[i] = x[i] - run.h;
        const double fm = run.objectiveAt(run.xp);
        grad[i] = (fp - fm) / (2.0 * run.h);
      } else {
        grad[i] = (fp - f) / run.h;
      }
    }
    ++run.gradients;
    return f;
  } catch (...) {
    // Exceptions must not cross NLopt's C frames: stop, and rethrow after nlopt_optimize.
    run.error = std::current_exception();
    nlopt_force_stop(run.opt);
    return HUGE_VAL;
  }
}

void applyTolerances(nlopt_opt o, const NloptOptions& opt, int n) {
  nlopt_set_xtol_rel(o, opt.xtol_rel);
  if (opt.xtol_abs > 0.0) nlopt_set_xtol_abs1(o, opt.xtol_abs);
  nlopt_set_ftol_rel(o, opt.ftol_rel);
  nlopt_set_ftol_abs(o, opt.ftol_abs);
  if (opt.initial_step > 0.0) {
    // BOBYQA refuses a step larger than half the box: keep every algorithm's step inside it.
    std::vector<double> dx(n, std::min(opt.initial_step, 0.5 * opt.bound_radius));
    nlopt_set_initial_step(o, dx.data());
  }
}

}  // namespace

Summary NloptMethod::solve(const Problem& problem, const Budget& budget, Rng& rng) const {
  Summary s;
  s.method = name();
  TrialBook book(budget, s);
  const int n = problem.parameterCount();
  Eigen::VectorXd lo, hi;
  problem.parameterBounds(options_.bound_radius, lo, hi);

  // The seeded start: the model's means plus a small perturbation, inside the box.
  Eigen::VectorXd x = problem.initialParameters();
  if (options_.init_perturbation > 0.0)
    for (int i = 0; i < n; ++i) x[i] += options_.init_perturbation * rng.normal();
  x = x.cwiseMax(lo).cwiseMin(hi);
  const unsigned long nlopt_seed = static_cast<unsigned long>(rng.next());

  const nlopt_algorithm alg = algorithmOf(options_.algorithm);
  OptPtr opt(nlopt_create(alg, static_cast<unsigned>(n)));
  IMITATE_CHECK(opt != nullptr, "nlopt_create failed for " + options_.algorithm);
  auto ws = problem.makeWorkspace();
  NloptRun run;
  run.problem = &problem;
  run.ws = ws.get();
  run.book = &book;
  run.summary = &s;
  run.rollout_cap = budget.rolloutCap();
  run.opt = opt.get();
  run.central = options_.gradient == FiniteDifference::kCentral;
  run.h = options_.fd_step;
  run.xp.resize(n);

  nlopt_set_min_objective(opt.get(), nloptObjective, &run);
  nlopt_set_lower_bounds(opt.get(), lo.data());
  nlopt_set_upper_bounds(opt.get(), hi.data());
  applyTolerances(opt.get(), options_, n);
  if (std::isfinite(options_.stopval)) nlopt_set_stopval(opt.get(), options_.stopval);
  // A safety net only: the objective enforces the budget exactly before every rollout.
  nlopt_set_maxeval(opt.get(), static_cast<int>(std::min<long>(budget.max_trials, INT_MAX)));
  // No nlopt_set_maxtime: NLopt's clock is not the TrialBook's, and two clocks can disagree
  // by a fraction of a millisecond (a run stopped "at the cap" with wall_time_s just under
  // it). The objective checks the book's one clock before every rollout instead.
  if (options_.population > 0)
    nlopt_set_population(opt.get(), static_cast<unsigned>(options_.population));
  const bool uses_local = nloptAlgorithmUsesLocal(options_.algorithm);
  if (uses_local) {
    OptPtr local(nlopt_create(algorithmOf(options_.local), static_cast<unsigned>(n)));
    IMITATE_CHECK(local != nullptr, "nlopt_create failed for " + options_.local);
    applyTolerances(local.get(), options_, n);
    nlopt_set_local_optimizer(opt.get(), local.get());  // NLopt keeps a copy
  }
  const bool stochastic = nloptAlgorithmIsStochastic(options_.algorithm) ||
                          (uses_local && nloptAlgorithmIsStochastic(options_.local));

  double minf = HUGE_VAL;
  nlopt_result result;
  if (stochastic) {
    std::lock_guard<std::mutex> lock(nloptRandomMutex());
    nlopt_srand(nlopt_seed);
    result = nlopt_optimize(opt.get(), x.data(), &minf);
  } else {
    result = nlopt_optimize(opt.get(), x.data(), &minf);
  }
  if (run.error) std::rethrow_exception(run.error);

  const Status status = nloptStatus(result, run.forced);
  std::string message;
  const std::string code = nloptResultName(result);
  switch (status) {
    case Status::kBudgetExhausted:
      message = "rollout budget exhausted without success (" + code + ")";
      break;
    case Status::kTimeLimit:
      message = "wall-time cap reached (" + code + ")";
      break;
    case Status::kConverged:
      message = "NLopt converged without success (" + code + ")";
      break;
    case Status::kFailure: {
      const char* err = nlopt_get_errmsg(opt.get());
      message = "NLopt failed: " + code + (err ? std::string(": ") + err : std::string());
      break;
    }
    default:
      message = code;
      break;
  }
  s.final_params = x;
  s.properties["nlopt_result"] = static_cast<double>(result);
  s.properties["forced_stop"] = static_cast<double>(static_cast<int>(run.forced));
  s.properties["nlopt_evaluations"] = static_cast<double>(nlopt_get_numevals(opt.get()));
  s.properties["gradient_evaluations"] = static_cast<double>(run.gradients);
  s.properties["final_objective"] = run.forced != ForcedStop::kNone ? run.best_f : minf;
  book.finish(status, message);
  return s;
}

}  // namespace imitate
