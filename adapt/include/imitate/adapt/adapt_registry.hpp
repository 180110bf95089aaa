// The policy-improvement methods beyond the paper's eNAC, by registry name. The experiments
// layer's method registry asks here first for these names.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "imitate/core/method.hpp"

namespace imitate {

/// {"pibb", "power", "cmaes", "xnes"}.
std::vector<std::string> adaptPolicyMethodNames();
/// The method of `name` with `options` (keys of its toMap(); InputError for a bad key or value),
/// or nullptr when `name` is not one of adaptPolicyMethodNames().
std::unique_ptr<Method> makeAdaptPolicyMethod(const std::string& name,
                                              const std::map<std::string, std::string>& options);

}  // namespace imitate
