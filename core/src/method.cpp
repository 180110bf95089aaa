#include "imitate/core/method.hpp"

#include <chrono>
#include <cstdio>

#include "imitate/core/error.hpp"

namespace imitate {

const char* toString(Status s) {
  switch (s) {
    case Status::kSuccess:
      return "success";
    case Status::kBudgetExhausted:
      return "budget_exhausted";
    case Status::kTimeLimit:
      return "time_limit";
    case Status::kConverged:
      return "converged";
    case Status::kInvalidStart:
      return "invalid_start";
    case Status::kInvalidGoal:
      return "invalid_goal";
    case Status::kNoSolution:
      return "no_solution";
    case Status::kFailure:
      return "failure";
    case Status::kCancelled:
      return "cancelled";
    case Status::kStalled:
      return "stalled";
  }
  return "unknown";
}

bool Budget::isValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (max_trials < 1) return fail("Budget.max_trials must be >= 1");
  if (max_rollouts < 0) return fail("Budget.max_rollouts must be >= 0");
  if (!(max_wall_time_s >= 0.0)) return fail("Budget.max_wall_time_s must be >= 0");
  return true;
}

std::string Summary::briefReport() const {
  char b[256];
  std::snprintf(b, sizeof b, "%s: %s after %ld trials (%ld rollouts) in %.3f s", method.c_str(),
                toString(status), trials, rollouts, wall_time_s);
  return b;
}

namespace {
double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

TrialBook::TrialBook(const Budget& budget, Summary& summary)
    : budget_(budget), s_(summary), start_(now()) {
  std::string why;
  if (!budget_.isValid(&why)) throw std::invalid_argument(why);
}

double TrialBook::elapsed() const { return now() - start_; }

bool TrialBook::timeUp() const {
  return budget_.max_wall_time_s > 0.0 && elapsed() >= budget_.max_wall_time_s;
}

bool TrialBook::cancelled() const {
  return budget_.cancel != nullptr && budget_.cancel->load(std::memory_order_relaxed);
}

bool TrialBook::canRollout() const {
  return s_.rollouts < budget_.rolloutCap() && !timeUp() && !cancelled() &&
         !(have_success_ && budget_.stop_at_success);
}

bool TrialBook::canTrial() const { return canRollout() && s_.trials < budget_.max_trials; }

void TrialBook::countRollout() { ++s_.rollouts; }

bool TrialBook::recordTrial(const Eigen::Ref<const Eigen::VectorXd>& params, const Rollout& r) {
  ++s_.rollouts;
  ++s_.trials;
  s_.history.push_back({s_.trials, r.reward.total, r.final_distance, r.collided, r.success});
  // The best trial: a success beats any failure; then the higher reward.
  const bool better = !s_.final_rollout || (r.success && !s_.final_rollout->success) ||
                      (r.success == s_.final_rollout->success && r.reward.total > s_.best_reward);
  if (better) {
    s_.best_reward = r.reward.total;
    s_.best_params = params;
    s_.final_rollout = r;
  }
  if (r.success && !have_success_) {
    have_success_ = true;
    s_.first_success_trial = s_.trials;
    s_.first_success_rollout = s_.rollouts;
  }
  return have_success_ && budget_.stop_at_success;
}

void TrialBook::finish(Status fallback, const std::string& message) {
  s_.wall_time_s = elapsed();
  if (have_success_) {
    s_.status = Status::kSuccess;
    s_.message = "success at trial " + std::to_string(s_.first_success_trial);
    if (!budget_.stop_at_success) s_.message += " (continued to the budget)";
    return;
  }
  if (cancelled()) {
    s_.status = Status::kCancelled;
    s_.message = "cancelled";
    return;
  }
  if (fallback == Status::kBudgetExhausted && timeUp()) {
    s_.status = Status::kTimeLimit;
    s_.message = "wall-time cap reached";
    return;
  }
  s_.status = fallback;
  s_.message = message;
}

void ProblemRequirements::apply(ProblemOptions& options) const {
  if (ds_mode) options.ds.mode = *ds_mode;
}

void ProblemRequirements::check(const Problem& problem, const std::string& method) const {
  if (contact_model && problem.contact() == nullptr)
    throw InputError("method '" + method +
                     "' needs a problem with a contact model (a scene and contact other than "
                     "none)");
  if (ds_mode && problem.options().ds.mode != *ds_mode)
    throw InputError("method '" + method + "' needs a problem built for it (its DS mode differs)");
}

}  // namespace imitate
