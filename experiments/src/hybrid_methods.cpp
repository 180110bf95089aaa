#include "imitate/experiments/hybrid_methods.hpp"

#include <algorithm>

#include "imitate/adapt/nac.hpp"
#include "imitate/baselines/ompl_method.hpp"
#include "imitate/core/error.hpp"

namespace imitate {

namespace {

// The options of ompl+nac: planner, planning_time, ompl.<key> and nac.<key>.
struct OmplNacOptions {
  OmplOptions ompl;
  NacOptions nac;
};

const OptionTable<OmplNacOptions>& omplNacOptionTable() {
  static const OptionTable<OmplNacOptions> table = [] {
    OptionTable<OmplNacOptions> t("ompl+nac");
    t.choice(
        "planner", [](auto& o) -> auto& { return o.ompl.planner; }, omplPlannerNames(),
        "The OMPL planner of the planning phase");
    t.include(&OmplNacOptions::ompl, omplOptionTable(), "ompl.",
              {{"planning_time", "planning_time"}});
    t.include(&OmplNacOptions::nac, nacOptionTable(), "nac.");
    return t;
  }();
  return table;
}

class OmplNacMethod : public Method {
 public:
  explicit OmplNacMethod(const OmplNacOptions& options)
      : options_(options), ompl_(options.ompl), nac_(options.nac, "nac") {}

  std::string name() const override { return "ompl+nac"; }
  ProblemRequirements requirements() const override { return ompl_.requirements(); }

  std::map<std::string, std::string> options() const override {
    return omplNacOptionTable().toMap(options_);
  }

  Summary solve(const Problem& problem, const Budget& budget, Rng& rng) const override {
    Summary s = ompl_.solve(problem, budget, rng);
    s.method = name();
    std::map<std::string, double> props;
    for (const auto& [k, v] : s.properties) props["ompl." + k] = v;
    props["hybrid_planning_trials"] = static_cast<double>(s.trials);
    const bool seeded =
        s.properties.count("path_found") && s.properties.at("path_found") > 0.0 && s.trials > 0;
    props["hybrid_seeded_from_plan"] = seeded ? 1.0 : 0.0;
    s.properties = props;
    if (s.status == Status::kInvalidStart || s.status == Status::kInvalidGoal ||
        s.status == Status::kCancelled || (s.success() && budget.stop_at_success))
      return s;

    // What is left of the budget for NAC.
    Budget rest = budget;
    rest.max_trials = budget.max_trials - s.trials;
    rest.max_rollouts = budget.rolloutCap() - s.rollouts;
    if (budget.max_wall_time_s > 0.0) rest.max_wall_time_s = budget.max_wall_time_s - s.wall_time_s;
    if (rest.max_trials < 1 || rest.max_rollouts < 1 ||
        (budget.max_wall_time_s > 0.0 && rest.max_wall_time_s <= 0.0)) {
      if (!s.success()) {
        const bool time = budget.max_wall_time_s > 0.0 && rest.max_wall_time_s <= 0.0;
        s.status = time ? Status::kTimeLimit : Status::kBudgetExhausted;
        s.message = "budget spent in the planning phase";
      }
      return s;
    }
    const Eigen::VectorXd start = seeded ? s.final_params : problem.initialParameters();
    const Summary n = nac_.solveFrom(problem, start, rest, rng);

    Summary out = s;
    out.status = n.status;
    out.message = "nac after " + std::to_string(s.trials) + " planning trial(s): " + n.message;
    out.trials = s.trials + n.trials;
    out.rollouts = s.rollouts + n.rollouts;
    out.wall_time_s = s.wall_time_s + n.wall_time_s;
    if (s.first_success_trial < 0 && n.first_success_trial >= 0) {
      out.first_success_trial = s.trials + n.first_success_trial;
      out.first_success_rollout = s.rollouts + n.first_success_rollout;
    }
    for (TrialRecord r : n.history) {
      r.trial += s.trials;
      out.history.push_back(r);
    }
    const bool nac_better =
        n.final_rollout &&
        (!s.final_rollout || (n.final_rollout->success && !s.final_rollout->success) ||
         (n.final_rollout->success == s.final_rollout->success && n.best_reward > s.best_reward));
    if (nac_better) {
      out.best_params = n.best_params;
      out.best_reward = n.best_reward;
      out.final_rollout = n.final_rollout;
    }
    if (s.success()) {  // stop_at_success was off: the planning phase's success stands
      out.status = Status::kSuccess;
    }
    out.final_params = n.final_params;
    for (const auto& [k, v] : n.properties) out.properties["nac." + k] = v;
    return out;
  }

 private:
  OmplNacOptions options_;
  OmplMethod ompl_;
  NacMethod nac_;
};

}  // namespace

std::vector<std::string> hybridMethodNames() { return {"ompl+nac"}; }

std::unique_ptr<Method> makeHybridMethod(const std::string& name,
                                         const std::map<std::string, std::string>& options) {
  if (name != "ompl+nac") return nullptr;
  OmplNacOptions o;
  o.ompl.scoring = OmplScoring::kProjected;
  omplNacOptionTable().setAll(o, options);
  std::string why;
  if (!omplNacOptionTable().validate(o, &why)) throw InputError(why);
  return std::make_unique<OmplNacMethod>(o);
}

}  // namespace imitate
