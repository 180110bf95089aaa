// The baselines' part of the method registry: turns "nlopt:<ALGORITHM>" or "ipopt" plus
// key=value options into a Method. The experiments registry chains to it (nullptr: not a
// baseline name), so the names below are also what `imitate adapt --method` accepts.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "imitate/core/method.hpp"

namespace imitate {

/// The baseline names: "nlopt:<ALGORITHM>" for the listed NLopt algorithms
/// (nloptListedAlgorithms()), then "ipopt", then "ompl:<Planner>:projected" and
/// "ompl:<Planner>:direct" for the listed OMPL planners (omplListedPlanners()). Every other NLopt
/// 2.7 algorithm is accepted too (nloptAlgorithmNames()), and so is every planner of
/// omplPlannerNames(), with or without the scoring suffix ("ompl:RRTConnect" is projected).
std::vector<std::string> baselineMethodNames();

/// Builds the baseline `name` with `options` (the --set pairs). Returns nullptr when `name` is not
/// a baseline ("nlopt:" or "ompl:" prefix, or "ipopt"); throws InputError for an unknown NLopt
/// algorithm (listing the valid ones), an unknown option key (listing the valid keys) or a bad
/// value. A method gets all it needs from the Problem it solves (Method::requirements()).
std::unique_ptr<Method> makeBaselineMethod(const std::string& name,
                                           const std::map<std::string, std::string>& options);

}  // namespace imitate
