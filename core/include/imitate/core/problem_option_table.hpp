// The one description of every Problem option (name, unit, default, range, help): the DS, the
// reward, the success rule and the exploration variance. The CLI flags, the experiment spec's
// `problem:` section, the problem file and the records' provenance are all driven from it (the
// experiments layer adds the contact model, which is not a core option). To add a problem
// option: add the field to its struct with its default, and one line to the table in
// core/src/problem_option_table.cpp.
#pragma once

#include "imitate/core/option_schema.hpp"
#include "imitate/core/problem.hpp"

namespace imitate {

/// dt, alpha, beta, horizon, settle_time, max_settle_time, settle_tolerance, settle_speed,
/// ds_mode, stop_at_contact (DsOptions::isValid uses it).
const OptionTable<DsOptions>& dsOptionTable();
/// c1, c2, c3, scale_final_by_steps (RewardOptions::isValid uses it).
const OptionTable<RewardOptions>& rewardOptionTable();
/// The DS and reward tables plus success_epsilon and variance. record_hand_path is not in it:
/// it changes what a rollout records, not the problem.
const OptionTable<ProblemOptions>& problemOptionTable();

}  // namespace imitate
