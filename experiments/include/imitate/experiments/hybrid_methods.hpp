// Hybrid methods that chain a baseline with NAC (the registry chains to makeHybridMethod).
//
// "ompl+nac": an OMPL planner (projected scoring, see baselines/ompl_method.hpp) plans a
// collision-free path and projects it onto the GMM's velocity means; when that trial already
// succeeds the run ends there, otherwise NacMethod::solveFrom starts from the projected means
// (from the model's own means when no path was found) with what is left of the budget. One
// Summary covers both phases: trials, rollouts and wall time add up, the history is concatenated
// (NAC's trials renumbered after the planning phase's), the best trial is the better of the two
// phases, and the properties carry both phases' figures under "ompl." and "nac." prefixes plus
// "hybrid_planning_trials" and "hybrid_seeded_from_plan".
//
// Options: planner (default RRTConnect), planning_time [s], ompl.<key> (any OmplOptions key) and
// nac.<key> (any NacOptions key).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "imitate/core/method.hpp"

namespace imitate {

/// The hybrid names: "ompl+nac".
std::vector<std::string> hybridMethodNames();

/// Builds the hybrid `name` with `options`; nullptr when `name` is not a hybrid. Throws InputError
/// for an unknown option key (listing the valid ones), an unknown planner or a bad value. The
/// planner queries the Problem's contact model (requirements()).
std::unique_ptr<Method> makeHybridMethod(const std::string& name,
                                         const std::map<std::string, std::string>& options);

}  // namespace imitate
