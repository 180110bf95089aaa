#include "imitate/core/problem_option_table.hpp"

namespace imitate {

const OptionTable<DsOptions>& dsOptionTable() {
  static const OptionTable<DsOptions> table = [] {
    using R = OptionRange;
    OptionTable<DsOptions> t("ds");
    t.real("dt", &DsOptions::dt, R::leftOpen(0.0, 1.0), "s",
           "Control step (default 0.005 s, with alpha 12 /s and beta 3 /s: the default gains "
           "reproduce a demonstrated shape; the paper's protocol uses 0.02 s, 8 /s, 2 /s)");
    t.real("alpha", &DsOptions::alpha, R::above(0.0), "1/s",
           "DS damping gain (alpha dt <= 1; default 12 /s: with beta = alpha / 4 the DS settles "
           "within about 1 s of T while gamma still lets the profile shape the motion)");
    t.real("beta", &DsOptions::beta, R::above(0.0), "1/s",
           "DS stiffness gain (beta dt <= 1; alpha / 4 is critical damping)");
    t.choice("horizon", &DsOptions::horizon,
             std::vector<std::pair<std::string, DsHorizon>>{{"converge", DsHorizon::kConverge},
                                                            {"fixed", DsHorizon::kFixed}},
             "converge: a rollout ends once settled at the goal after T (settle_tolerance, "
             "settle_speed), at most max_settle_time beyond T; fixed: exactly settle_time beyond "
             "T (the paper's protocol)");
    t.real("settle_time", &DsOptions::settle_time, R::atLeast(0.0), "s",
           "Fixed horizon beyond the demonstrated duration T; steps = round((T + settle_time) / "
           "dt)");
    t.real("max_settle_time", &DsOptions::max_settle_time, R::atLeast(0.0), "s",
           "Converge horizon's cap beyond T; steps (the capacity) = round((T + max_settle_time) / "
           "dt)");
    t.real("settle_tolerance", &DsOptions::settle_tolerance, R::above(0.0), "rad",
           "Converge horizon: settled when every joint is this close to the goal (and slower "
           "than settle_speed)");
    t.real("settle_speed", &DsOptions::settle_speed, R::above(0.0), "rad/s",
           "Converge horizon: settled when every joint moves slower than this (and is within "
           "settle_tolerance of the goal)");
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
