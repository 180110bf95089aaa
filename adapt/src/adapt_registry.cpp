#include "imitate/adapt/adapt_registry.hpp"

#include "imitate/adapt/pagmo_methods.hpp"
#include "imitate/adapt/pibb.hpp"
#include "imitate/adapt/power.hpp"

namespace imitate {

std::vector<std::string> adaptPolicyMethodNames() { return {"pibb", "power", "cmaes", "xnes"}; }

std::unique_ptr<Method> makeAdaptPolicyMethod(const std::string& name,
                                              const std::map<std::string, std::string>& options) {
  if (name == "pibb") {
    PibbOptions o;
    for (const auto& [k, v] : options) o.set(k, v);
    return std::make_unique<PibbMethod>(o);
  }
  if (name == "power") {
    PowerOptions o;
    for (const auto& [k, v] : options) o.set(k, v);
    return std::make_unique<PowerMethod>(o);
  }
  if (isPagmoAlgorithm(name)) {
    PagmoOptions o;
    o.algorithm = name;
    for (const auto& [k, v] : options) o.set(k, v);
    return std::make_unique<PagmoMethod>(o);
  }
  return nullptr;
}

}  // namespace imitate
