#include "imitate/baselines/ipopt_method.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>
#include <tuple>

#include "imitate/baselines/ghost_programme.hpp"
#include "imitate/core/error.hpp"

namespace imitate {

// ---- status mapping -------------------------------------------------------------------------

Status ipoptStatus(int code, ForcedStop forced) {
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
  switch (static_cast<Ipopt::ApplicationReturnStatus>(code)) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
    case Ipopt::Feasible_Point_Found:
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return Status::kConverged;
    case Ipopt::Infeasible_Problem_Detected:
      return Status::kNoSolution;
    case Ipopt::Maximum_Iterations_Exceeded:
      return Status::kBudgetExhausted;
    case Ipopt::Maximum_CpuTime_Exceeded:
      return Status::kTimeLimit;
    default:
      return Status::kFailure;
  }
}

std::string ipoptStatusName(int code) {
  switch (static_cast<Ipopt::ApplicationReturnStatus>(code)) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "Unknown(" + std::to_string(code) + ")";
}

// ---- options --------------------------------------------------------------------------------

const OptionTable<IpoptOptions>& ipoptOptionTable() {
  static const OptionTable<IpoptOptions> table = [] {
    using R = OptionRange;
    using O = IpoptOptions;
    OptionTable<O> t("ipopt");
    t.real("bound_radius", &O::bound_radius, R::above(0.0), "rad/s",
           "Half-width of the box around the initial means");
    t.real("init_perturbation", &O::init_perturbation, R::atLeast(0.0), "rad/s",
           "Std of the seeded start perturbation; 0: none");
    t.integer("constraint_points", &O::constraint_points, R::closed(1, 1e6), "",
              "M, clearance constraints (segments of the N steps)");
    t.flag("segment_min", &O::segment_min, "c_i: min over the segment (true) or its last posture");
    t.real("clearance_margin", &O::clearance_margin, R::any(), "m",
           "Required clearance of every constrained posture");
    t.real("final_margin", &O::final_margin, R::rightOpen(0.0, 1.0), "",
           "The final-distance bound is (1 - final_margin) success_epsilon");
    t.real("clearance_horizon", &O::clearance_horizon, R::above(0.0).withInf(), "m",
           "Clearances above this need not be exact; inf: always exact");
    t.real("fd_step", &O::fd_step, R::above(0.0), "rad/s", "Forward-difference step");
    t.integer("threads", &O::threads, R::closed(1, 256), "",
              "Threads for the finite-difference rollouts");
    t.real("tol", &O::tol, R::above(0.0), "", "Ipopt's tol");
    t.real("acceptable_tol", &O::acceptable_tol, R::above(0.0), "", "Ipopt's acceptable_tol");
    t.integer("max_iter", &O::max_iter, R::closed(0, 1e8), "", "Ipopt's max_iter");
    t.integer("lbfgs_memory", &O::lbfgs_memory, R::closed(1, 1000), "",
              "Ipopt's limited_memory_max_history");
    t.choice("mu_strategy", &O::mu_strategy, std::vector<std::string>{"monotone", "adaptive"},
             "Ipopt's mu_strategy");
    return t;
  }();
  return table;
}

bool IpoptOptions::isValid(std::string* error) const {
  return ipoptOptionTable().validate(*this, error);
}

void IpoptOptions::set(const std::string& key, const std::string& value) {
  ipoptOptionTable().set(*this, key, value);
}

std::map<std::string, std::string> IpoptOptions::toMap() const {
  return ipoptOptionTable().toMap(*this);
}

GhostProgrammeOptions IpoptOptions::ghostOptions() const {
  GhostProgrammeOptions g;
  g.constraint_points = constraint_points;
  g.segment_min = segment_min;
  g.clearance_horizon = clearance_horizon;
  g.final_margin = final_margin;
  return g;
}

IpoptMethod::IpoptMethod(IpoptOptions options) : options_(std::move(options)) {
  std::string why;
  if (!options_.isValid(&why)) throw InputError(why);
}

namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr Number kIpoptInf = 1e19;  // Ipopt's default nlp_{lower,upper}_bound_inf

// MUMPS (the linear solver) is not thread-safe: at most one thread runs Ipopt's code (and so
// MUMPS) at any time in the process. A solve holds the lock, and its callbacks release it while
// they evaluate (IpoptUnlocked), so rollouts of solves on different threads run in parallel; the
// solves' numbers do not depend on that (each instance's state is its own).
std::mutex& ipoptMutex() {
  static std::mutex m;
  return m;
}

// Releases the Ipopt lock for a callback's scope and takes it back on leaving (the callback runs
// on the thread that holds it, inside OptimizeTNLP).
struct IpoptUnlocked {
  IpoptUnlocked() { ipoptMutex().unlock(); }
  ~IpoptUnlocked() { ipoptMutex().lock(); }
  IpoptUnlocked(const IpoptUnlocked&) = delete;
  IpoptUnlocked& operator=(const IpoptUnlocked&) = delete;
};

/// The TNLP: ghost evaluations with caching and forward differences, the budget, and the trial
/// check of every iterate.
class GhostNlp : public Ipopt::TNLP {
 public:
  GhostNlp(const Problem& problem, const GhostProgramme& ghost, const IpoptOptions& o,
           const Budget& budget, TrialBook& book, Summary& summary, Eigen::VectorXd x0,
           Eigen::VectorXd lo, Eigen::VectorXd hi)
      : problem_(problem),
        ghost_(ghost),
        o_(o),
        budget_(budget),
        book_(book),
        s_(summary),
        x0_(std::move(x0)),
        lo_(std::move(lo)),
        hi_(std::move(hi)),
        n_(problem.parameterCount()),
        m_(ghost.constraints()),
        trial_ws_(problem.makeWorkspace()) {
    for (int t = 0; t < o_.threads; ++t) scratch_.push_back(ghost_.makeWorkspace());
    g_.resize(m_);
    grad_.resize(n_);
    jac_.resize(m_, n_);
    fd_f_.resize(n_);
    fd_g_.resize(m_, n_);
    final_x_ = x0_;
    final_g_ = Eigen::VectorXd::Constant(m_, std::numeric_limits<double>::quiet_NaN());
  }

  ForcedStop forced() const { return forced_; }
  std::exception_ptr error() const { return error_; }
  long ghostRollouts() const { return ghost_rollouts_; }
  long gradients() const { return gradients_; }
  long iterations() const { return iterations_; }
  const Eigen::VectorXd& finalX() const { return final_x_; }
  double finalObjective() const { return final_f_; }
  const Eigen::VectorXd& finalG() const { return final_g_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = n_;
    m = m_;
    nnz_jac_g = n_ * m_;
    nnz_h_lag = 0;  // limited-memory Hessian
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = lo_[i];
      x_u[i] = hi_[i];
    }
    g_l[0] = -kIpoptInf;
    g_u[0] = ghost_.finalBound();
    for (Index i = 1; i < m; ++i) {
      g_l[i] = o_.clearance_margin;
      g_u[i] = kIpoptInf;
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (init_z || init_lambda) return false;  // no warm start
    if (init_x)
      for (Index i = 0; i < n; ++i) x[i] = x0_[i];
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& obj_value) override {
    return guarded([&] {
      if (!ensurePoint(x, n)) return false;
      obj_value = f_;
      return true;
    });
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    return guarded([&] {
      if (!ensureGradient(x, n)) return false;
      for (Index i = 0; i < n; ++i) grad_f[i] = grad_[i];
      markIterate(x, n);
      return true;
    });
  }

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    return guarded([&] {
      if (!ensurePoint(x, n)) return false;
      for (Index i = 0; i < m; ++i) g[i] = g_[i];
      return true;
    });
  }

  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    if (!values) {  // structure: dense, row by row
      Index e = 0;
      for (Index r = 0; r < m; ++r)
        for (Index c = 0; c < n; ++c, ++e) {
          iRow[e] = r;
          jCol[e] = c;
        }
      return true;
    }
    return guarded([&] {
      if (!ensureGradient(x, n)) return false;
      Index e = 0;
      for (Index r = 0; r < m; ++r)
        for (Index c = 0; c < n; ++c, ++e) values[e] = jac_(r, c);
      markIterate(x, n);
      return true;
    });
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    return guarded([&] {
      iterations_ = iter;
      if (forced_ != ForcedStop::kNone) return false;
      if (pending_) {
        pending_ = false;
        if (!checkTrial(pending_x_)) return false;
      }
      if (book_.timeUp()) {
        stop(ForcedStop::kTimeLimit);
        return false;
      }
      return true;
    });
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index m, const Number* g, const Number*, Number obj_value,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    // After a refused evaluation Ipopt's last values are not meaningful: keep the last iterate's.
    if (forced_ == ForcedStop::kNone && !error_) {
      final_x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
      final_g_ = Eigen::Map<const Eigen::VectorXd>(g, m);
      final_f_ = obj_value;
    }
    // The last point Ipopt reports is normally an iterate already tried; if not, try it.
    guarded([&] {
      if (forced_ == ForcedStop::kNone && !(have_checked_ && checked_x_ == final_x_))
        checkTrial(final_x_);
      return true;
    });
  }

 private:
  template <class F>
  bool guarded(F&& f) {
    if (error_) return false;
    // The rollouts run outside the Ipopt lock: only Ipopt's own code (MUMPS among it) is
    // serialised, so solves on other threads factorise while this one evaluates.
    const IpoptUnlocked unlocked;
    try {
      return f();
    } catch (...) {
      // Exceptions must not unwind through Ipopt: stop, and rethrow after OptimizeTNLP.
      error_ = std::current_exception();
      return false;
    }
  }

  void stop(ForcedStop why) {
    if (forced_ == ForcedStop::kNone) forced_ = why;
  }
  ForcedStop outOfBudget() const {
    return book_.timeUp() ? ForcedStop::kTimeLimit : ForcedStop::kBudget;
  }
  long remainingRollouts() const { return budget_.rolloutCap() - s_.rollouts; }

  static bool same(const Eigen::VectorXd& a, const Number* x, Index n) {
    return a.size() == n && std::equal(x, x + n, a.data());
  }

  bool ensurePoint(const Number* x, Index n) {
    if (have_point_ && same(point_x_, x, n)) return true;
    if (forced_ != ForcedStop::kNone) return false;
    if (!book_.canRollout()) {
      stop(outOfBudget());
      return false;
    }
    point_x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    have_point_ = false;
    have_gradient_ = false;
    ghost_.evaluate(point_x_, scratch_[0], f_, g_);
    book_.countRollout();
    ++ghost_rollouts_;
    have_point_ = true;
    return true;
  }

  bool ensureGradient(const Number* x, Index n) {
    if (!ensurePoint(x, n)) return false;
    if (have_gradient_) return true;
    if (remainingRollouts() < n_ || !book_.canRollout()) {
      stop(outOfBudget());
      return false;
    }
    // Forward differences, stepping backwards at an upper bound so no point leaves the box.
    auto one = [&](int i, GhostProgramme::Workspace& s, Eigen::VectorXd& xp) {
      xp = point_x_;
      const double h = point_x_[i] + o_.fd_step <= hi_[i] ? o_.fd_step : -o_.fd_step;
      xp[i] += h;
      double fi;
      ghost_.evaluate(xp, s, fi, fd_g_.col(i));
      fd_f_[i] = fi;
      steps_used_[i] = h;
    };
    steps_used_.resize(n_);
    const int T = std::min<int>(o_.threads, n_);
    if (T <= 1) {
      Eigen::VectorXd xp(n_);
      for (int i = 0; i < n_; ++i) one(i, scratch_[0], xp);
    } else {
      std::vector<std::thread> pool;
      std::vector<std::exception_ptr> errors(T);
      for (int t = 0; t < T; ++t) {
        pool.emplace_back([&, t] {
          try {
            Eigen::VectorXd xp(n_);
            for (int i = t; i < n_; i += T) one(i, scratch_[t], xp);
          } catch (...) {
            errors[t] = std::current_exception();
          }
        });
      }
      for (auto& th : pool) th.join();
      for (auto& e : errors)
        if (e) std::rethrow_exception(e);
    }
    for (int i = 0; i < n_; ++i) {
      book_.countRollout();
      grad_[i] = (fd_f_[i] - f_) / steps_used_[i];
      jac_.col(i) = (fd_g_.col(i) - g_) / steps_used_[i];
    }
    ghost_rollouts_ += n_;
    ++gradients_;
    have_gradient_ = true;
    return true;
  }

  void markIterate(const Number* x, Index n) {
    // Gradients are evaluated at iterates only: the point cache holds this iterate's values.
    final_x_ = point_x_;
    final_f_ = f_;
    final_g_ = g_;
    if (have_checked_ && same(checked_x_, x, n)) return;
    pending_x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    pending_ = true;
  }

  /// The problem's own rollout of x as a trial; false when the run must stop.
  bool checkTrial(const Eigen::VectorXd& x) {
    if (!book_.canTrial()) {
      stop(outOfBudget());
      return false;
    }
    checked_x_ = x;
    have_checked_ = true;
    const Rollout& r = problem_.evaluate(x, *trial_ws_);
    if (book_.recordTrial(x, r)) {
      stop(ForcedStop::kSuccess);
      return false;
    }
    return true;
  }

  const Problem& problem_;
  const GhostProgramme& ghost_;
  const IpoptOptions& o_;
  const Budget& budget_;
  TrialBook& book_;
  Summary& s_;
  Eigen::VectorXd x0_, lo_, hi_;
  int n_, m_;
  std::unique_ptr<ProblemWorkspace> trial_ws_;
  std::vector<GhostProgramme::Workspace> scratch_;

  bool have_point_ = false, have_gradient_ = false;
  Eigen::VectorXd point_x_, g_, grad_, fd_f_, steps_used_;
  double f_ = 0.0;
  Eigen::MatrixXd jac_, fd_g_;

  bool pending_ = false, have_checked_ = false;
  Eigen::VectorXd pending_x_, checked_x_;

  ForcedStop forced_ = ForcedStop::kNone;
  std::exception_ptr error_;
  long ghost_rollouts_ = 0, gradients_ = 0, iterations_ = 0;
  Eigen::VectorXd final_x_, final_g_;
  double final_f_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace

Summary IpoptMethod::solve(const Problem& problem, const Budget& budget, Rng& rng) const {
  Summary s;
  s.method = name();
  TrialBook book(budget, s);
  const int n = problem.parameterCount();
  Eigen::VectorXd lo, hi;
  problem.parameterBounds(options_.bound_radius, lo, hi);
  Eigen::VectorXd x0 = problem.initialParameters();
  if (options_.init_perturbation > 0.0)
    for (int i = 0; i < n; ++i) x0[i] += options_.init_perturbation * rng.normal();
  x0 = x0.cwiseMax(lo).cwiseMin(hi);

  const GhostProgramme ghost(problem, options_.ghostOptions());
  GhostNlp* nlp = new GhostNlp(problem, ghost, options_, budget, book, s, x0, lo, hi);
  const Ipopt::SmartPtr<Ipopt::TNLP> tnlp = nlp;  // owns it; `nlp` stays valid while it lives

  Ipopt::ApplicationReturnStatus status;
  {
    std::lock_guard<std::mutex> lock(ipoptMutex());
    // No console journal: Ipopt prints nothing (print_level and sb are set as well).
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false, false);
    app->RethrowNonIpoptException(false);
    Ipopt::SmartPtr<Ipopt::OptionsList> opts = app->Options();
    opts->SetIntegerValue("print_level", 0);
    opts->SetStringValue("sb", "yes");
    opts->SetStringValue("linear_solver", "mumps");
    opts->SetStringValue("hessian_approximation", "limited-memory");
    opts->SetIntegerValue("limited_memory_max_history", options_.lbfgs_memory);
    opts->SetNumericValue("tol", options_.tol);
    opts->SetNumericValue("acceptable_tol", options_.acceptable_tol);
    opts->SetIntegerValue("max_iter", options_.max_iter);
    opts->SetStringValue("mu_strategy", options_.mu_strategy);
    if (budget.max_wall_time_s > 0.0)
      opts->SetNumericValue("max_cpu_time", std::max(budget.max_wall_time_s, 1e-3));
    status = app->Initialize("");  // "": read no ipopt.opt from the working directory
    if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(tnlp);
  }
  if (nlp->error()) std::rethrow_exception(nlp->error());

  const Status mapped = ipoptStatus(status, nlp->forced());
  const std::string code = ipoptStatusName(status);
  std::string message;
  switch (mapped) {
    case Status::kBudgetExhausted:
      message = nlp->forced() == ForcedStop::kBudget
                    ? "rollout budget exhausted without success (Ipopt: " + code + ")"
                    : "Ipopt iteration limit reached without success (" + code + ")";
      break;
    case Status::kTimeLimit:
      message = "wall-time cap reached (Ipopt: " + code + ")";
      break;
    case Status::kConverged:
      message = "Ipopt converged without a successful trial (" + code + ")";
      break;
    case Status::kNoSolution:
      message = "Ipopt: the ghost problem is locally infeasible (" + code + ")";
      break;
    default:
      message = "Ipopt failed: " + code;
      break;
  }
  s.final_params = nlp->finalX();
  s.properties["ipopt_status"] = static_cast<double>(status);
  s.properties["forced_stop"] = static_cast<double>(static_cast<int>(nlp->forced()));
  s.properties["iterations"] = static_cast<double>(nlp->iterations());
  s.properties["ghost_rollouts"] = static_cast<double>(nlp->ghostRollouts());
  s.properties["gradients"] = static_cast<double>(nlp->gradients());
  s.properties["constraints"] = static_cast<double>(ghost.constraints());
  s.properties["final_objective"] = nlp->finalObjective();
  const Eigen::VectorXd& g = nlp->finalG();
  s.properties["final_ghost_distance"] = g.size() ? g[0] : std::nan("");
  s.properties["final_ghost_clearance"] =
      g.size() > 1 ? g.tail(g.size() - 1).minCoeff() : std::numeric_limits<double>::infinity();
  book.finish(mapped, message);
  return s;
}

}  // namespace imitate
