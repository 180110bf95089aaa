// Warm starts (warm_start.hpp).
#include "imitate/experiments/warm_start.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "imitate/core/error.hpp"

namespace imitate {

WarmStartMethod::WarmStartMethod(std::shared_ptr<const Method> inner, Eigen::VectorXd proposal)
    : inner_(std::move(inner)), proposal_(std::move(proposal)) {
  if (!inner_) throw InputError("warm start: no method");
  if (!proposal_.allFinite()) throw InputError("warm start: the proposal is not finite");
}

Summary WarmStartMethod::solve(const Problem& problem, const Budget& budget, Rng& rng) const {
  const auto t0 = std::chrono::steady_clock::now();
  const Problem warm = problem.withInitialParameters(proposal_);  // checks the size
  Summary s;
  s.method = inner_->name();
  TrialRecord first;
  {
    TrialBook book(budget, s);
    if (!book.canTrial()) {
      book.finish(Status::kBudgetExhausted, "no trial left for the proposal");
      return s;
    }
    auto ws = warm.makeWorkspace();
    const Rollout& r = warm.evaluate(proposal_, *ws);
    book.recordTrial(proposal_, r);
    first = s.history.back();
    if (r.success) {
      book.finish(Status::kSuccess, "the proposal succeeded");
      s.final_params = proposal_;
      s.properties["warm_start"] = 1;
      s.properties["warm_start_proposal_success"] = 1;
      return s;
    }
  }
  const Summary proposal_only = s;
  Budget rest = budget;
  rest.max_trials = budget.max_trials - 1;
  if (budget.max_rollouts > 0) rest.max_rollouts = budget.max_rollouts - 1;
  if (rest.max_trials < 1 || (budget.max_rollouts > 0 && rest.max_rollouts < 1)) {
    s.status = Status::kBudgetExhausted;
    s.message = "the proposal failed and the budget is spent";
    return s;
  }
  if (budget.max_wall_time_s > 0) {
    const double used =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rest.max_wall_time_s = std::max(1e-9, budget.max_wall_time_s - used);
  }
  Summary in = inner_->solve(warm, rest, rng);
  in.trials += 1;
  in.rollouts += 1;
  if (in.first_success_trial > 0) in.first_success_trial += 1;
  if (in.first_success_rollout > 0) in.first_success_rollout += 1;
  for (auto& t : in.history) t.trial += 1;
  in.history.insert(in.history.begin(), first);
  if (!in.final_rollout && proposal_only.final_rollout) {
    in.final_rollout = proposal_only.final_rollout;
    in.best_params = proposal_;
  }
  in.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  in.properties["warm_start"] = 1;
  in.properties["warm_start_proposal_success"] = 0;
  return in;
}

Eigen::VectorXd loadWarmStartMeans(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": cannot open the warm-start file");
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::stringstream rest;
  rest << in.rdbuf();
  nlohmann::json j;
  try {
    // A whole JSON document, or JSON lines (the first line).
    j = nlohmann::json::parse(line + "\n" + rest.str());
  } catch (const std::exception&) {
    try {
      j = nlohmann::json::parse(line);
    } catch (const std::exception& e) {
      throw InputError(path + ":1: not JSON (" + e.what() + ")");
    }
  }
  if (!j.is_object() || !j.contains("means") || !j["means"].is_array())
    throw InputError(path + ": field 'means' (a list of numbers) is missing");
  Eigen::VectorXd v(static_cast<Eigen::Index>(j["means"].size()));
  for (size_t i = 0; i < j["means"].size(); ++i) {
    if (!j["means"][i].is_number())
      throw InputError(path + ": field 'means[" + std::to_string(i) + "]' is not a number");
    v[static_cast<Eigen::Index>(i)] = j["means"][i].get<double>();
  }
  if (!v.allFinite()) throw InputError(path + ": field 'means' holds a non-finite value");
  return v;
}

}  // namespace imitate
