// The one place that knows every method: turns a name such as "nac", "nac-no-ds" or
// "nlopt:LN_COBYLA" plus key=value options into a Method. What a method needs of its Problem
// (e.g. the "RL without the DS" ablation's profile-only DS) the method itself declares
// (Method::requirements()).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "imitate/core/method.hpp"

namespace imitate {

struct MethodSpec {
  std::string name;                            ///< registry name
  std::map<std::string, std::string> options;  ///< key=value settings (the --set pairs)
};

/// The names the registry accepts (families such as "nlopt:<ALGORITHM>" are listed with their
/// members).
std::vector<std::string> methodNames();

/// Builds the method; throws InputError listing the valid names for an unknown one, or the
/// valid keys for an unknown option. The method gets everything else from the Problem it
/// solves.
std::unique_ptr<Method> makeMethod(const MethodSpec& spec);

/// "key=value" -> (key, value); throws InputError naming the text otherwise.
std::pair<std::string, std::string> parseKeyValue(const std::string& text);

/// The trivial method "ds-only": one deterministic rollout of the model's own means.
class DsOnlyMethod : public Method {
 public:
  std::string name() const override { return "ds-only"; }
  std::map<std::string, std::string> options() const override { return {}; }
  Summary solve(const Problem& problem, const Budget& budget, Rng& rng) const override;
};

}  // namespace imitate
