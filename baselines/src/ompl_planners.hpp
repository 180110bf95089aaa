// Private to the OMPL baseline: builds a planner of the catalogue by its name.
#pragma once

#include <ompl/base/Planner.h>

#include <string>

namespace imitate {

/// A planner of omplPlannerNames() on `si`; throws InputError listing the valid names otherwise.
ompl::base::PlannerPtr makeOmplPlanner(const std::string& name,
                                       const ompl::base::SpaceInformationPtr& si);

}  // namespace imitate
