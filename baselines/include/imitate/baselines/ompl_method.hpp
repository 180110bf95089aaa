// OMPL (1.5) sampling-based planners as a baseline behind the shared Method interface:
// "ompl:<Planner>[:direct|:projected]" plans a collision-free joint-space path from the start to
// the goal, then scores it with the Problem's own reward, one of two ways:
//
//  - direct:    the path is time-parameterised to the demonstrated duration T with a bell-shaped
//               (minimum-jerk) speed profile along its joint-space arc length (the goal is held
//               after T); the postures at the N + 1 control times give the velocities by
//               differences, and Problem::evaluatePath() scores that joint path: the same sweep
//               checks, contact model, reward and success rule as every rollout. One trial.
//  - projected: (the default) the velocity means are fitted by least squares so that the GMR
//               profile follows the direct velocities (projectVelocitiesToMeans), and the normal DS
//               rollout Problem::evaluate() of those means is the trial: success is judged exactly
//               as for NAC. Summary::best_params / final_params are the projected means.
//
// Planning space: RealVectorStateSpace of dimension n bounded by the DS's joint limits. A state is
// valid when every link's clearance is at least resolution / 2 + min(clearance, D), D the largest
// arm-point displacement (lever-arm bound) from the nearer of start and goal, so the extra
// clearance fades in away from the endpoints (the start and the goal themselves need only be
// collision-free). The motion validator subdivides a straight
// joint-space move so that no arm point moves more than `resolution` between two checked
// postures (lever-arm bound, ContactModel::displacementBound), so every posture in between lies
// within resolution / 2 of a checked one, whose clearance covers it: an accepted motion is provably
// collision-free (up to the start and goal segments, which are checked at the same resolution).
// Validity checks are thread-safe (a mutex-protected pool of contact workspaces) and counted.
// Every query goes to the Problem's own contact model (ContactModel's posture and motion
// queries), so the planner sees exactly the geometry the rollouts see.
//
// Budget: planning stops at `planning_time` seconds, at `max_validity_checks` checks (0: no cap),
// at the Budget's wall-time cap or on Budget::cancel; rollouts and trials go through TrialBook.
// With attempts > 1 a failed attempt re-plans (a new seed) while the budget allows.
//
// Seeds: OMPL's RNG seeds every generator it creates from one process-global seed generator
// (ompl::RNG::setSeed). Each attempt draws a 32-bit seed from the run's Rng, and the whole
// attempt (setSeed, space and planner construction, planning, simplification) runs under one
// static mutex, so runs are reproducible per seed even when many run in parallel; OMPL planning is
// therefore serialised across threads (the scoring rollout is not). The first attempt's seed is
// Summary::properties["ompl_seed"]. OMPL's log level (global too) is set inside that lock on every
// plan: LOG_NONE, or LOG_INFO with verbose = true; it stays so after the plan.
//
// OMPL headers stay in the implementation.
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "imitate/core/method.hpp"
#include "imitate/core/option_schema.hpp"

namespace imitate {

enum class OmplScoring { kDirect, kProjected };
enum class OmplObjective {
  kLength,   ///< joint-space path length
  kNominal,  ///< length weighted by 1 + w d(q), d the joint distance to the DS-alone path
};

struct OmplOptions {
  std::string planner = "RRTConnect";             ///< one of omplPlannerNames() (part of the name)
  OmplScoring scoring = OmplScoring::kProjected;  ///< part of the name
  OmplObjective objective = OmplObjective::kLength;
  double planning_time = 1.0;    ///< per attempt [s]
  long max_validity_checks = 0;  ///< per attempt; 0: no cap
  double resolution = 0.005;     ///< largest arm-point motion between checked postures [m]
  double clearance = 0.0;        ///< extra clearance planned postures keep (see above) [m]
  bool simplify = true;          ///< OMPL's PathSimplifier after planning
  double simplify_time = 0.25;   ///< its time cap [s]
  double nominal_weight = 1.0;   ///< w of the nominal objective [1/rad]
  double range = 0.0;            ///< the planner's "range" parameter where it has one; 0: OMPL's
  /// Plan-and-score attempts while the budget allows (5: RRTConnect projected at start 3 goes
  /// from 4/12 to 12/12 successes, 2 rollouts median).
  int attempts = 5;
  bool verbose = false;  ///< OMPL's own console output

  bool isValid(std::string* error) const;
  /// Sets a field from text by its key (the keys of toMap()); throws InputError listing the valid
  /// keys for an unknown key, or naming the key for a bad value.
  void set(const std::string& key, const std::string& value);
  std::map<std::string, std::string> toMap() const;
};

/// The one description of OmplOptions' fields (set, toMap and isValid are views of it).
const OptionTable<OmplOptions>& omplOptionTable();

/// What one planning attempt produced (OmplMethod::plan).
struct OmplPlan {
  Status status = Status::kNoSolution;  ///< kSuccess when `path` is an exact solution
  std::string message;
  Eigen::MatrixXd path;          ///< n x m waypoints, start first, goal last (empty: none)
  double planning_time_s = 0.0;  ///< wall time of planning and simplification
  long validity_checks = 0;      ///< posture checks made (states and motion sub-postures)
  unsigned seed = 0;             ///< the ompl::RNG seed used
  double path_length = 0.0;      ///< joint-space arc length [rad]
};

class OmplMethod : public Method {
 public:
  /// Throws InputError for an unknown planner (listing the valid ones) or invalid options.
  /// solve() and plan() need a Problem with a contact model (requirements()): without one they
  /// throw InputError.
  explicit OmplMethod(OmplOptions options);
  /// "ompl:<Planner>:direct" or "ompl:<Planner>:projected".
  std::string name() const override;
  std::map<std::string, std::string> options() const override { return options_.toMap(); }
  /// Statuses: kSuccess; kInvalidStart / kInvalidGoal (in collision, checked before planning);
  /// kNoSolution (no exact path in time, or the scored path fails); kBudgetExhausted,
  /// kTimeLimit, kCancelled. Summary::properties: "ompl_seed", "planning_time_s",
  /// "validity_checks", "path_found", "path_waypoints", "path_length", "attempts".
  Summary solve(const Problem& problem, const Budget& budget, Rng& rng) const override;
  /// The validity checker is the Problem's contact model.
  ProblemRequirements requirements() const override {
    ProblemRequirements r;
    r.contact_model = true;
    return r;
  }
  const OmplOptions& omplOptions() const { return options_; }

  /// One planning attempt with ompl::RNG seed `seed` (0 is replaced by 1), within
  /// `time_cap` seconds (<= 0: planning_time) and the budget's cancel flag.
  OmplPlan plan(const Problem& problem, unsigned seed, double time_cap = 0.0,
                const std::atomic<bool>* cancel = nullptr) const;

  /// Least-squares velocity means (row-major K x n, Problem's parameter layout) whose GMR
  /// profile offset + M' h best matches V (n x N) in the Frobenius norm.
  static Eigen::VectorXd projectVelocitiesToMeans(const Problem& problem, const Eigen::MatrixXd& V);
  /// The minimum-jerk time parameterisation of `path` (n x m) over the problem's duration T,
  /// sampled at the N + 1 control times (goal held after T): t, q and dq (by differences,
  /// column 0 zero).
  static Trajectory timeParameterise(const Problem& problem, const Eigen::MatrixXd& path);

 private:
  OmplOptions options_;
};

/// The planners "ompl:<Planner>" accepts: RRTConnect, RRTstar, InformedRRTstar, PRMstar,
/// LazyPRMstar, BITstar, KPIECE1, and a few more of OMPL 1.5 (RRT, BiTRRT, PRM, LazyPRM, FMT,
/// ABITstar, BKPIECE1, LBKPIECE1, EST, BiEST, SBL, STRIDE).
const std::vector<std::string>& omplPlannerNames();
/// The planners the baseline comparison runs (the list).
const std::vector<std::string>& omplListedPlanners();
bool isOmplPlanner(const std::string& name);

/// Parses "ompl:<Planner>[:direct|:projected]" into options (planner and scoring); throws
/// InputError for an unknown planner (listing the valid ones) or scoring mode. Returns false when
/// `name` does not start with "ompl:".
bool parseOmplMethodName(const std::string& name, OmplOptions& options);

}  // namespace imitate
