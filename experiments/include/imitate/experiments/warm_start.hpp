// Warm starts (issue 19): any method, started from proposed velocity means instead of the
// demonstrated ones (solution_library.hpp makes proposals from earlier solutions).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "imitate/core/method.hpp"

namespace imitate {

/// Runs `inner` from `proposal`: the first trial is a deterministic rollout of the proposal
/// (counted against the budget); if it fails, `inner` runs with the rest of the budget on the
/// Problem whose initial parameters are the proposal (Problem::withInitialParameters; the
/// reward still measures the deviation from the demonstrated profile). Trials, rollouts and the
/// first success count the proposal's trial. Summary::properties gains "warm_start" (1) and
/// "warm_start_proposal_success" (1 when the proposal alone succeeded).
class WarmStartMethod : public Method {
 public:
  WarmStartMethod(std::shared_ptr<const Method> inner, Eigen::VectorXd proposal);
  std::string name() const override { return inner_->name(); }
  std::map<std::string, std::string> options() const override { return inner_->options(); }
  Summary solve(const Problem& problem, const Budget& budget, Rng& rng) const override;
  ProblemRequirements requirements() const override { return inner_->requirements(); }
  const Eigen::VectorXd& proposal() const { return proposal_; }

 private:
  std::shared_ptr<const Method> inner_;
  Eigen::VectorXd proposal_;
};

/// Reads velocity means from a JSON file: an object with "means" (a list of numbers), or JSON
/// lines whose first line is one (a solution library). Throws InputError naming the file.
Eigen::VectorXd loadWarmStartMeans(const std::string& path);

}  // namespace imitate
