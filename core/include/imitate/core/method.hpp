// The one interface every method shares, NAC or baseline: solve(problem, budget, rng) ->
// Summary. Outcomes are statuses in the Summary; exceptions are for misuse and bad input.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "imitate/core/problem.hpp"
#include "imitate/core/random.hpp"

namespace imitate {

/// Outcome of a solve. Solver codes (NLopt, Ipopt, OMPL) map onto these.
enum class Status {
  kSuccess,          ///< a rollout met the success criterion
  kBudgetExhausted,  ///< the trial or rollout budget ran out first
  kTimeLimit,        ///< the wall-time cap ran out first
  kConverged,        ///< the method converged (its own tolerances) without success
  kInvalidStart,     ///< the start is infeasible (e.g. in collision)
  kInvalidGoal,      ///< the goal is infeasible
  kNoSolution,       ///< the method found nothing usable (e.g. a planner found no path)
  kFailure,          ///< the method failed (a solver error, a numerical failure)
  kCancelled,        ///< stopped from outside (Budget::cancel), e.g. on SIGINT
  /// A reactive method came to rest short of the goal without contact (a local minimum of DS
  /// modulation: a concave pocket, the arm's links against a plate); the properties say where.
  kStalled,
};
const char* toString(Status s);

/// What a run may spend. A trial is one rollout a method proposes as a candidate; rollouts also
/// count those spent on finite differences or line searches. Both caps are enforced exactly.
struct Budget {
  long max_trials = 10000;       ///< the paper's cap
  long max_rollouts = 0;         ///< 0: the same as max_trials
  double max_wall_time_s = 0.0;  ///< 0: no wall-time cap [s]
  bool stop_at_success = true;   ///< stop at the first successful rollout, as in the paper
  /// When set and true, the run stops before its next rollout with Status::kCancelled.
  const std::atomic<bool>* cancel = nullptr;
  long rolloutCap() const { return max_rollouts > 0 ? max_rollouts : max_trials; }
  bool isValid(std::string* error) const;
};

/// One trial's record (for --log and the reward history).
struct TrialRecord {
  long trial = 0;  ///< 1-based
  double reward = 0.0;
  double final_distance = 0.0;  ///< [rad]
  bool collided = false;
  bool success = false;
};

struct Summary {
  std::string method;
  Status status = Status::kFailure;
  std::string message;
  long trials = 0;
  long rollouts = 0;
  double wall_time_s = 0.0;
  long first_success_trial = -1;    ///< 1-based, -1 if never
  long first_success_rollout = -1;  ///< rollouts spent up to and including it, -1 if never
  Eigen::VectorXd best_params;      ///< parameters of the best trial (success first)
  double best_reward = -std::numeric_limits<double>::infinity();
  Eigen::VectorXd final_params;              ///< the method's parameters when it stopped
  std::vector<TrialRecord> history;          ///< every trial
  std::optional<Rollout> final_rollout;      ///< the successful rollout, or the best one
  std::map<std::string, double> properties;  ///< method-specific key figures

  bool success() const { return status == Status::kSuccess; }
  /// One line: method, status, trials, rollouts, time.
  std::string briefReport() const;
};

/// Counts rollouts against a budget and keeps the Summary's bookkeeping in one place, so every
/// method enforces the budget the same way.
class TrialBook {
 public:
  TrialBook(const Budget& budget, Summary& summary);
  /// True while another rollout may be spent (rollouts < cap, trials < cap, time left).
  bool canRollout() const;
  bool canTrial() const;
  /// Records a rollout that is not a trial (finite differences, line searches).
  void countRollout();
  /// Records a trial (also a rollout); returns true when the run should stop here (success with
  /// stop_at_success).
  bool recordTrial(const Eigen::Ref<const Eigen::VectorXd>& params, const Rollout& r);
  bool timeUp() const;
  bool cancelled() const;
  double elapsed() const;
  /// Sets status/message when the method ends on its own and fills the wall time.
  void finish(Status fallback, const std::string& message);

 private:
  Budget budget_;
  Summary& s_;
  double start_;
  bool have_success_ = false;
};

/// What a method needs of the Problem it solves. The harness and the CLI build the Problem to
/// match (apply()), and refuse a Problem that lacks what the method needs (check()), so no caller
/// needs to know a method by its name.
struct ProblemRequirements {
  /// The DS mode the method's rollouts need; unset: whatever the Problem's options say (e.g.
  /// DsMode::kProfileOnly for the "RL without the DS" ablation).
  std::optional<DsMode> ds_mode;
  /// The method queries the Problem's contact model itself (validity checks, clearances).
  bool contact_model = false;
  /// Sets what the method needs in `options`.
  void apply(ProblemOptions& options) const;
  /// Throws InputError naming `method` when `problem` lacks a contact model it needs or runs
  /// another DS mode than it needs.
  void check(const Problem& problem, const std::string& method) const;
};

class Method {
 public:
  virtual ~Method() = default;
  /// The registry name, e.g. "nac" or "nlopt:LN_COBYLA".
  virtual std::string name() const = 0;
  /// The method's options as key -> value text (for records and the JSON summary).
  virtual std::map<std::string, std::string> options() const = 0;
  /// Runs on `problem` within `budget`, drawing all randomness from `rng`.
  virtual Summary solve(const Problem& problem, const Budget& budget, Rng& rng) const = 0;
  /// What the method needs of the Problem; the default: nothing beyond evaluate().
  virtual ProblemRequirements requirements() const { return {}; }
};

}  // namespace imitate
