// Why a baseline stopped its solver from inside a callback (the solver's own return code then
// says only "stopped by the user"): the first success, the rollout or trial budget, or the
// wall-time cap. The NLopt and Ipopt status mappings take it next to the solver's code.
#pragma once

namespace imitate {

enum class ForcedStop {
  kNone,       ///< the solver stopped on its own
  kSuccess,    ///< a trial met the success criterion (with Budget::stop_at_success)
  kBudget,     ///< the next rollout (or the rollouts a gradient needs) would exceed the budget
  kTimeLimit,  ///< the wall-time cap ran out
};

/// "none", "success", "budget" or "time_limit".
const char* toString(ForcedStop reason);

}  // namespace imitate
