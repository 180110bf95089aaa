#include "imitate/baselines/ompl_method.hpp"

#include <ompl/base/Goal.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <Eigen/QR>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <mutex>
#include <stdexcept>

#include "imitate/core/error.hpp"
#include "ompl_planners.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace imitate {

namespace {

const char* scoringName(OmplScoring s) {
  return s == OmplScoring::kDirect ? "direct" : "projected";
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace
// ---- the OMPL plumbing -----------------------------------------------------------------------

namespace {

// The Problem's contact model, shared by the checker and the motion validator of one planning
// attempt.
class PlanContext {
 public:
  PlanContext(const ContactModel& contact, const Problem& problem, double extra, double resolution)
      : contact_(contact),
        start_(problem.start()),
        goal_(problem.goal()),
        extra_(extra),
        half_resolution_(0.5 * resolution),
        resolution_(resolution),
        n_(problem.dim()) {}

  int dim() const { return n_; }
  double resolution() const { return resolution_; }
  /// The lever-arm bound of the straight move a -> b [m].
  double bound(const Eigen::Ref<const Eigen::VectorXd>& a,
               const Eigen::Ref<const Eigen::VectorXd>& b) const {
    return contact_.displacementBound(a, b);
  }
  long checks() const { return checks_.load(std::memory_order_relaxed); }

  /// Collision-free, with `margin` of clearance unless q is the start or the goal itself.
  bool valid(const Eigen::Ref<const Eigen::VectorXd>& q) {
    checks_.fetch_add(1, std::memory_order_relaxed);
    Lease lease(*this);
    const bool endpoint = (q - start_).squaredNorm() < 1e-20 || (q - goal_).squaredNorm() < 1e-20;
    if (endpoint) return !contact_.collides(*lease.ws, q);
    // The extra clearance ramps up with the largest arm-point displacement from the nearer
    // endpoint, so a start or goal close to an obstacle stays reachable.
    const double from_end = std::min(bound(start_, q), bound(goal_, q));
    const double margin = half_resolution_ + std::min(extra_, from_end);
    lease.clearances->resize(contact_.linkCount());
    contact_.linkClearances(*lease.ws, q, margin, false, *lease.clearances);
    return lease.clearances->size() == 0 || lease.clearances->minCoeff() >= margin;
  }

 private:
  struct Slot {
    std::unique_ptr<ContactWorkspace> ws;
    std::unique_ptr<Eigen::VectorXd> clearances;
  };
  // Thread-safe scratch: a slot per concurrent caller, taken from and returned to a pool.
  struct Lease {
    explicit Lease(PlanContext& c) : ctx(c) {
      {
        std::lock_guard<std::mutex> lock(ctx.mutex_);
        if (!ctx.pool_.empty()) {
          slot = std::move(ctx.pool_.back());
          ctx.pool_.pop_back();
        }
      }
      if (!slot.ws) {
        slot.ws = ctx.contact_.makeWorkspace();
        slot.clearances = std::make_unique<Eigen::VectorXd>(ctx.contact_.linkCount());
      }
      ws = slot.ws.get();
      clearances = slot.clearances.get();
    }
    ~Lease() {
      std::lock_guard<std::mutex> lock(ctx.mutex_);
      ctx.pool_.push_back(std::move(slot));
    }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    PlanContext& ctx;
    Slot slot;
    ContactWorkspace* ws = nullptr;
    Eigen::VectorXd* clearances = nullptr;
  };

  const ContactModel& contact_;
  Eigen::VectorXd start_, goal_;
  double extra_, half_resolution_, resolution_;
  int n_;
  std::atomic<long> checks_{0};
  std::mutex mutex_;
  std::vector<Slot> pool_;
};

Eigen::Map<const Eigen::VectorXd> values(const ob::State* s, int n) {
  return {s->as<ob::RealVectorStateSpace::StateType>()->values, n};
}

class Checker : public ob::StateValidityChecker {
 public:
  Checker(const ob::SpaceInformationPtr& si, PlanContext& ctx)
      : ob::StateValidityChecker(si), ctx_(ctx) {}
  bool isValid(const ob::State* s) const override {
    return si_->satisfiesBounds(s) && ctx_.valid(values(s, ctx_.dim()));
  }

 private:
  PlanContext& ctx_;
};

// Subdivides a straight joint move so no arm point moves more than `resolution` between checked
// postures; s1 is taken as valid (OMPL's convention), s2 is checked.
class LeverMotionValidator : public ob::MotionValidator {
 public:
  LeverMotionValidator(const ob::SpaceInformationPtr& si, PlanContext& ctx)
      : ob::MotionValidator(si), ctx_(ctx) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    std::pair<ob::State*, double> unused(nullptr, 0.0);
    return checkMotion(s1, s2, unused);
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const int n = ctx_.dim();
    const Eigen::VectorXd a = values(s1, n), b = values(s2, n);
    const Eigen::VectorXd dq = b - a;
    const double bound = ctx_.bound(a, b);
    const int steps = std::max(1, static_cast<int>(std::ceil(bound / ctx_.resolution())));
    Eigen::VectorXd q(n);
    for (int i = 1; i <= steps; ++i) {
      const double f = static_cast<double>(i) / steps;
      q = a + f * dq;
      bool ok = true;
      for (int j = 0; j < n && ok; ++j) ok = std::isfinite(q[j]);
      if (!ok || !ctx_.valid(q) || (i == steps && !si_->satisfiesBounds(s2))) {
        const double lf = static_cast<double>(i - 1) / steps;
        if (last_valid.first) si_->getStateSpace()->interpolate(s1, s2, lf, last_valid.first);
        last_valid.second = lf;
        ++invalid_;
        return false;
      }
    }
    ++valid_;
    return true;
  }

 private:
  PlanContext& ctx_;
};

// Path length weighted by the joint distance to the DS-alone path: cost of a straight move
// = length * (1 + w (d(s1) + d(s2)) / 2); admissible heuristics are plain lengths.
class NominalObjective : public ob::OptimizationObjective {
 public:
  NominalObjective(const ob::SpaceInformationPtr& si, Eigen::MatrixXd nominal, double weight)
      : ob::OptimizationObjective(si), nominal_(std::move(nominal)), w_(weight) {
    description_ = "Nominal-path deviation";
    setCostToGoHeuristic(&ob::goalRegionCostToGo);
  }
  double deviation(const ob::State* s) const {
    const auto q = values(s, static_cast<int>(nominal_.rows()));
    return std::sqrt((nominal_.colwise() - q).colwise().squaredNorm().minCoeff());
  }
  ob::Cost stateCost(const ob::State* s) const override { return ob::Cost(deviation(s)); }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    const double len = si_->distance(s1, s2);
    return ob::Cost(len * (1.0 + 0.5 * w_ * (deviation(s1) + deviation(s2))));
  }
  ob::Cost motionCostHeuristic(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost(si_->distance(s1, s2));
  }

 private:
  Eigen::MatrixXd nominal_;
  double w_;
};

std::mutex& omplMutex() {
  static std::mutex m;
  return m;
}

double arcLength(const Eigen::MatrixXd& path) {
  double s = 0.0;
  for (int i = 1; i < path.cols(); ++i) s += (path.col(i) - path.col(i - 1)).norm();
  return s;
}

}  // namespace

// ---- the method ------------------------------------------------------------------------------

OmplMethod::OmplMethod(OmplOptions options) : options_(std::move(options)) {
  std::string why;
  if (!options_.isValid(&why)) throw InputError(why);
}

std::string OmplMethod::name() const {
  return "ompl:" + options_.planner + ":" + scoringName(options_.scoring);
}

OmplPlan OmplMethod::plan(const Problem& problem, unsigned seed, double time_cap,
                          const std::atomic<bool>* cancel) const {
  requirements().check(problem, name());
  const ContactModel& contact = *problem.contact();
  OmplPlan out;
  out.seed = seed == 0 ? 1u : seed;
  const int n = problem.dim();
  const double cap =
      time_cap > 0.0 ? std::min(time_cap, options_.planning_time) : options_.planning_time;
  const double t0 = now();

  // Start and goal first, without OMPL: a clear status, never a planner spinning on them.
  {
    auto ws = contact.makeWorkspace();
    out.validity_checks += 2;
    if (contact.collides(*ws, problem.start())) {
      out.status = Status::kInvalidStart;
      out.message = "the start posture is in collision";
      return out;
    }
    if (contact.collides(*ws, problem.goal())) {
      out.status = Status::kInvalidGoal;
      out.message = "the goal posture is in collision";
      return out;
    }
  }
  const JointLimits& limits = problem.ds().limits();
  for (int j = 0; j < n; ++j) {
    const double lo = limits.lower[j], hi = limits.upper[j];
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi))
      throw InputError("ompl: joint " + std::to_string(j) + " has no finite limits to plan in");
  }

  PlanContext ctx(contact, problem, options_.clearance, options_.resolution);
  // Everything that creates or uses OMPL's RNGs, and its global log level, under one lock.
  std::lock_guard<std::mutex> lock(omplMutex());
  ompl::msg::setLogLevel(options_.verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(out.seed);

  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (int j = 0; j < n; ++j) {
    bounds.setLow(j, limits.lower[j]);
    bounds.setHigh(j, limits.upper[j]);
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<Checker>(si, ctx));
  si->setMotionValidator(std::make_shared<LeverMotionValidator>(si, ctx));
  si->setup();

  ob::ScopedState<> start(space), goal(space);
  for (int j = 0; j < n; ++j) {
    start[j] = problem.start()[j];
    goal[j] = problem.goal()[j];
  }
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal, 1e-9);
  ob::OptimizationObjectivePtr objective;
  if (options_.objective == OmplObjective::kNominal) {
    auto ws = problem.makeWorkspace();
    objective = std::make_shared<NominalObjective>(
        si, problem.evaluate(problem.initialParameters(), *ws).traj.q, options_.nominal_weight);
  } else {
    objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  }
  pdef->setOptimizationObjective(objective);

  const ob::PlannerPtr planner = makeOmplPlanner(options_.planner, si);
  if (options_.range > 0.0 && planner->params().hasParam("range"))
    planner->params().setParam("range", option_text::formatReal(options_.range));
  planner->setProblemDefinition(pdef);
  planner->setup();

  const long max_checks = options_.max_validity_checks;
  auto stop = [&](double limit) {
    return [&ctx, cancel, max_checks, t0, limit] {
      return now() - t0 >= limit || (max_checks > 0 && ctx.checks() >= max_checks) ||
             (cancel != nullptr && cancel->load(std::memory_order_relaxed));
    };
  };
  const ob::PlannerStatus status = planner->solve(ob::PlannerTerminationCondition(stop(cap)));
  const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION && pdef->hasExactSolution();

  if (exact) {
    auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
    if (options_.simplify && options_.simplify_time > 0.0) {
      og::PathSimplifier simplifier(si, ob::GoalPtr(), objective);
      simplifier.simplify(path,
                          ob::PlannerTerminationCondition(stop(cap + options_.simplify_time)));
    }
    out.path.resize(n, static_cast<Eigen::Index>(path.getStateCount()));
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
      out.path.col(static_cast<Eigen::Index>(i)) = values(path.getState(i), n);
    out.path.col(0) = problem.start();
    out.path.col(out.path.cols() - 1) = problem.goal();
    out.status = Status::kSuccess;
    out.message = "exact path with " + std::to_string(out.path.cols()) + " waypoints";
    out.path_length = arcLength(out.path);
  } else {
    out.status = Status::kNoSolution;
    out.message =
        std::string("no exact path within the planning limits (OMPL: ") + status.asString() + ")";
  }
  planner->clear();
  out.validity_checks += ctx.checks();
  out.planning_time_s = now() - t0;
  return out;
}

Eigen::VectorXd OmplMethod::projectVelocitiesToMeans(const Problem& problem,
                                                     const Eigen::MatrixXd& V) {
  const GmrTable& table = problem.table();
  const int n = problem.dim(), K = problem.components(), N = table.steps();
  if (V.rows() != n || V.cols() != N)
    throw std::invalid_argument("projectVelocitiesToMeans: V must be " + std::to_string(n) + " x " +
                                std::to_string(N));
  // offset + M' H = V  <=>  H' M = (V - offset)'  (N x K times K x n), least squares by QR.
  const Eigen::MatrixXd rhs = (V - table.offset).transpose();
  const Eigen::MatrixXd M = table.h.transpose().colPivHouseholderQr().solve(rhs);
  Eigen::VectorXd params(K * n);
  for (int k = 0; k < K; ++k)
    for (int j = 0; j < n; ++j) params[k * n + j] = M(k, j);
  return params;
}

Trajectory OmplMethod::timeParameterise(const Problem& problem, const Eigen::MatrixXd& path) {
  const int n = problem.dim(), N = problem.steps();
  if (path.rows() != n || path.cols() < 1)
    throw std::invalid_argument("timeParameterise: the path must be n x m with m >= 1");
  Trajectory traj;
  traj.resize(n, N);
  const double dt = problem.ds().dt(), T = problem.ds().duration();
  std::vector<double> s(static_cast<std::size_t>(path.cols()), 0.0);
  for (int i = 1; i < path.cols(); ++i) s[i] = s[i - 1] + (path.col(i) - path.col(i - 1)).norm();
  const double total = s.back();
  std::size_t seg = 1;
  for (int k = 0; k <= N; ++k) {
    const double t = k * dt;
    traj.t[k] = t;
    const double tau = T > 0.0 ? std::clamp(t / T, 0.0, 1.0) : 1.0;
    const double sk = total * tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
    if (path.cols() == 1 || total <= 0.0) {
      traj.q.col(k) = path.col(path.cols() - 1);
    } else if (tau >= 1.0) {
      traj.q.col(k) = path.col(path.cols() - 1);
    } else {
      while (seg + 1 < s.size() && s[seg] < sk) ++seg;
      const double len = s[seg] - s[seg - 1];
      const double f = len > 0.0 ? std::clamp((sk - s[seg - 1]) / len, 0.0, 1.0) : 1.0;
      traj.q.col(k) = path.col(static_cast<Eigen::Index>(seg - 1)) +
                      f * (path.col(static_cast<Eigen::Index>(seg)) -
                           path.col(static_cast<Eigen::Index>(seg - 1)));
    }
  }
  traj.dq.col(0).setZero();
  for (int k = 1; k <= N; ++k) traj.dq.col(k) = (traj.q.col(k) - traj.q.col(k - 1)) / dt;
  return traj;
}

Summary OmplMethod::solve(const Problem& problem, const Budget& budget, Rng& rng) const {
  requirements().check(problem, name());
  Summary s;
  s.method = name();
  TrialBook book(budget, s);
  s.final_params = problem.initialParameters();
  double planning_time = 0.0;
  long checks = 0;
  bool path_found = false;
  int attempts = 0;
  Status fallback = Status::kNoSolution;
  std::string message;
  auto ws = problem.makeWorkspace();
  while (attempts < options_.attempts && book.canTrial()) {
    const unsigned seed = static_cast<unsigned>(rng.next() & 0xffffffffu);
    double cap = options_.planning_time;
    if (budget.max_wall_time_s > 0.0) cap = std::min(cap, budget.max_wall_time_s - book.elapsed());
    if (cap <= 0.0) break;
    const OmplPlan p = plan(problem, seed, cap, budget.cancel);
    if (attempts == 0) s.properties["ompl_seed"] = static_cast<double>(p.seed);
    ++attempts;
    planning_time += p.planning_time_s;
    checks += p.validity_checks;
    if (p.status == Status::kInvalidStart || p.status == Status::kInvalidGoal) {
      fallback = p.status;
      message = p.message;
      break;
    }
    if (p.status != Status::kSuccess) {
      fallback = Status::kNoSolution;
      message = p.message;
      continue;
    }
    path_found = true;
    s.properties["path_waypoints"] = static_cast<double>(p.path.cols());
    s.properties["path_length"] = p.path_length;
    if (!book.canTrial()) break;  // planning used up the time
    const Trajectory traj = timeParameterise(problem, p.path);
    bool stop = false;
    const Rollout* scored = nullptr;
    if (options_.scoring == OmplScoring::kDirect) {
      // The Problem scores the path itself: the same sweep, contact model, reward and success.
      const Rollout& r = problem.evaluatePath(traj.q, *ws);
      stop = book.recordTrial(problem.initialParameters(), r);
      scored = &r;
    } else {
      const Eigen::VectorXd means =
          projectVelocitiesToMeans(problem, traj.dq.block(0, 1, problem.dim(), problem.steps()));
      const Rollout& r = problem.evaluate(means, *ws);
      stop = book.recordTrial(means, r);
      s.final_params = means;
      scored = &r;
    }
    if (scored->success) {
      if (stop) break;
      continue;
    }
    fallback = Status::kNoSolution;
    char b[200];
    std::snprintf(b, sizeof b, "the planned path's %s rollout fails (final distance %.4g rad, %s)",
                  scoringName(options_.scoring), scored->final_distance,
                  scored->collided ? "collided" : "collision-free");
    message = b;
  }
  s.properties["planning_time_s"] = planning_time;
  s.properties["validity_checks"] = static_cast<double>(checks);
  s.properties["path_found"] = path_found ? 1.0 : 0.0;
  s.properties["attempts"] = attempts;
  if (attempts == 0) {
    fallback = Status::kBudgetExhausted;
    message = "no budget for a planning attempt";
  } else if (fallback == Status::kNoSolution && !book.canTrial() && attempts < options_.attempts &&
             path_found) {
    fallback = Status::kBudgetExhausted;
    message = "budget exhausted: " + message;
  }
  if (fallback == Status::kNoSolution && book.timeUp()) {
    fallback = Status::kBudgetExhausted;  // TrialBook::finish reports the wall-time cap
    message = "wall-time cap reached: " + message;
  }
  if (fallback == Status::kNoSolution && message.empty()) message = "no solution";
  if (s.best_params.size() == 0) s.best_params = s.final_params;
  book.finish(fallback, message);
  return s;
}

}  // namespace imitate
