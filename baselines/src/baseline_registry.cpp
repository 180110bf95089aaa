#include "imitate/baselines/baseline_registry.hpp"

#include "imitate/baselines/ipopt_method.hpp"
#include "imitate/baselines/nlopt_method.hpp"
#include "imitate/baselines/ompl_method.hpp"
#include "imitate/core/error.hpp"

namespace imitate {

std::vector<std::string> baselineMethodNames() {
  std::vector<std::string> names;
  for (const auto& a : nloptListedAlgorithms()) names.push_back("nlopt:" + a);
  names.push_back("ipopt");
  for (const auto& p : omplListedPlanners()) {
    names.push_back("ompl:" + p + ":projected");
    names.push_back("ompl:" + p + ":direct");
  }
  return names;
}

std::unique_ptr<Method> makeBaselineMethod(const std::string& name,
                                           const std::map<std::string, std::string>& options) {
  static const std::string kNlopt = "nlopt:";
  if (name.compare(0, kNlopt.size(), kNlopt) == 0) {
    NloptOptions o;
    o.algorithm = name.substr(kNlopt.size());
    if (!isNloptAlgorithm(o.algorithm)) {
      std::string valid;
      for (const auto& a : nloptAlgorithmNames()) valid += (valid.empty() ? "" : ", ") + a;
      throw InputError("unknown NLopt algorithm '" + o.algorithm + "' in method '" + name +
                       "'; valid: " + valid);
    }
    for (const auto& [k, v] : options) o.set(k, v);
    return std::make_unique<NloptMethod>(o);
  }
  if (name == "ipopt") {
    IpoptOptions o;
    for (const auto& [k, v] : options) o.set(k, v);
    return std::make_unique<IpoptMethod>(o);
  }
  OmplOptions ompl;
  if (parseOmplMethodName(name, ompl)) {
    for (const auto& [k, v] : options) ompl.set(k, v);
    return std::make_unique<OmplMethod>(ompl);
  }
  return nullptr;
}

}  // namespace imitate
