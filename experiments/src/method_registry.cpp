#include "imitate/experiments/method_registry.hpp"

#include "imitate/adapt/adapt_registry.hpp"
#include "imitate/adapt/nac.hpp"
#include "imitate/baselines/baseline_registry.hpp"
#include "imitate/core/error.hpp"
#include "imitate/experiments/hybrid_methods.hpp"
#include "imitate/experiments/modulation_methods.hpp"

namespace imitate {

std::vector<std::string> methodNames() {
  std::vector<std::string> names{"ds-only", "nac", "nac-shared", "nac-no-ds"};
  for (const auto& n : adaptPolicyMethodNames()) names.push_back(n);
  for (const auto& n : baselineMethodNames()) names.push_back(n);
  for (const auto& n : hybridMethodNames()) names.push_back(n);
  for (const auto& n : modulationMethodNames()) names.push_back(n);
  return names;
}

namespace {
std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}
}  // namespace

std::pair<std::string, std::string> parseKeyValue(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set: expected key=value, got '" + text + "'");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

std::unique_ptr<Method> makeMethod(const MethodSpec& spec) {
  const std::string& n = spec.name;
  if (n == "ds-only") {
    if (!spec.options.empty())
      throw InputError("method ds-only takes no options (got '" + spec.options.begin()->first +
                       "')");
    return std::make_unique<DsOnlyMethod>();
  }
  if (n == "nac" || n == "nac-shared" || n == "nac-no-ds") {
    NacOptions o;
    if (n == "nac-shared") o.shared_critic = true;
    for (const auto& [k, v] : spec.options) o.set(k, v);
    std::string why;
    if (!o.isValid(&why)) throw InputError(why);
    return std::make_unique<NacMethod>(
        o, n, n == "nac-no-ds" ? DsMode::kProfileOnly : DsMode::kModulated);
  }
  if (auto m = makeAdaptPolicyMethod(n, spec.options)) return m;
  if (auto m = makeHybridMethod(n, spec.options)) return m;
  if (auto m = makeModulationMethod(n, spec.options)) return m;
  if (auto m = makeBaselineMethod(n, spec.options)) return m;
  throw InputError("unknown method '" + n + "'; valid: " + joined(methodNames()));
}

Summary DsOnlyMethod::solve(const Problem& problem, const Budget& budget, Rng& rng) const {
  (void)rng;
  Summary s;
  s.method = name();
  TrialBook book(budget, s);
  auto ws = problem.makeWorkspace();
  if (book.canTrial())
    book.recordTrial(problem.initialParameters(),
                     problem.evaluate(problem.initialParameters(), *ws));
  s.final_params = problem.initialParameters();
  book.finish(Status::kNoSolution, "the DS alone does not succeed from this start");
  return s;
}

}  // namespace imitate
