#include "imitate/core/problem_option_table.hpp"

namespace imitate {

const OptionTable<DsOptions>& dsOptionTable() {
  static const OptionTable<DsOptions> table = [] {
    using R = OptionRange;
    OptionTable<DsOptions> t("ds");
    t.real("dt", &DsOptions::dt, R::leftOpen(0.0, 1.0), "s", "Control step");
    t.real("settle_time", &DsOptions::settle_time, R::atLeast(0.0), "s",
           "Horizon beyond the demonstrated duration T; steps = round((T + settle_time) / dt)");
    t.real("alpha", &DsOptions::alpha, R::above(0.0), "1/s", "DS damping gain (alpha dt <= 1)");
    t.real("beta", &DsOptions::beta, R::above(0.0), "1/s",
           "DS stiffness gain (beta dt <= 1; alpha / 4 is critical damping)");
    t.choice("ds_mode", &DsOptions::mode,
             std::vector<std::pair<std::string, DsMode>>{{"modulated", DsMode::kModulated},
                                                         {"profile-only", DsMode::kProfileOnly}},
             "modulated: the paper's DS; profile-only: the profile commanded directly (the 'RL "
             "without the DS' ablation)");
    t.flag("stop_at_contact", &DsOptions::stop_at_contact,
           "With a blocking contact model the arm stays where the first contact stopped it");
    t.check([](const DsOptions& o) {
      return o.alpha * o.dt <= 1.0
                 ? std::string()
                 : "alpha dt must be <= 1 (alpha " + option_text::formatReal(o.alpha) +
                       " 1/s, dt " + option_text::formatReal(o.dt) + " s)";
    });
    t.check([](const DsOptions& o) {
      return o.beta * o.dt <= 1.0
                 ? std::string()
                 : "beta dt must be <= 1 (beta " + option_text::formatReal(o.beta) + " 1/s, dt " +
                       option_text::formatReal(o.dt) + " s)";
    });
    return t;
  }();
  return table;
}

const OptionTable<RewardOptions>& rewardOptionTable() {
  static const OptionTable<RewardOptions> table = [] {
    using R = OptionRange;
    OptionTable<RewardOptions> t("reward");
    t.real("c1", &RewardOptions::c1, R::atLeast(0.0), "1/(rad/s)",
           "Reward weight of the deviation from the first trial's profile");
    t.real("c2", &RewardOptions::c2, R::atLeast(0.0), "1/rad",
           "Reward weight of the final joint-space distance to the goal");
    t.real("c3", &RewardOptions::c3, R::atLeast(0.0), "1/m",
           "Reward weight of the penetration depth per step (penalty contact)");
    t.flag("scale_final_by_steps", &RewardOptions::scale_final_by_steps,
           "Multiply the c2 term by the number of steps, as eq. 13 is printed");
    return t;
  }();
  return table;
}

const OptionTable<ProblemOptions>& problemOptionTable() {
  static const OptionTable<ProblemOptions> table = [] {
    OptionTable<ProblemOptions> t("problem");
    t.include(&ProblemOptions::ds, dsOptionTable());
    t.include(&ProblemOptions::reward, rewardOptionTable());
    t.real("success_epsilon", &ProblemOptions::success_epsilon, OptionRange::above(0.0), "rad",
           "Success: final joint-space distance to the goal below this (and no contact)");
    t.choice("variance", &ProblemOptions::variance,
             std::vector<std::pair<std::string, GmrVariance>>{{"paper", GmrVariance::kPaper},
                                                              {"exact", GmrVariance::kExact}},
             "The GMR covariance S(t) exploration uses: paper (eq. 7 as printed) or exact (the "
             "mixture's law of total variance)");
    return t;
  }();
  return table;
}

}  // namespace imitate
