#include "imitate/adapt/nac.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "imitate/adapt/enac_critic.hpp"
#include "imitate/core/error.hpp"

namespace imitate {

bool NacOptions::isValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (!(exploration >= 0.0 && std::isfinite(exploration)))
    return fail("nac: exploration must be >= 0");
  if (!(alpha_learn > 0.0 && alpha_learn <= 1.0)) return fail("nac: alpha_learn must be in (0, 1]");
  if (!(forget >= 0.0 && forget <= 1.0)) return fail("nac: forget must be in [0, 1]");
  if (window < 1) return fail("nac: window must be >= 1");
  if (!(angle_epsilon > 0.0 && angle_epsilon <= M_PI))
    return fail("nac: angle_epsilon must be in (0, pi]");
  if (!(discount > 0.0 && discount <= 1.0)) return fail("nac: discount must be in (0, 1]");
  if (!(ridge >= 0.0)) return fail("nac: ridge must be >= 0");
  if (!(max_step >= 0.0)) return fail("nac: max_step must be >= 0");
  return true;
}

namespace {
double parseDouble(const std::string& key, const std::string& v) {
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(d))
    throw InputError("option '" + key + "': '" + v + "' is not a number");
  return d;
}
bool parseBool(const std::string& key, const std::string& v) {
  if (v == "true" || v == "1" || v == "yes" || v == "on") return true;
  if (v == "false" || v == "0" || v == "no" || v == "off") return false;
  throw InputError("option '" + key + "': '" + v + "' is not a boolean (true/false)");
}
std::string fmt(double d) {
  std::ostringstream o;
  o.precision(12);
  o << d;
  return o.str();
}
}  // namespace

void NacOptions::set(const std::string& key, const std::string& value) {
  if (key == "exploration")
    exploration = parseDouble(key, value);
  else if (key == "alpha_learn")
    alpha_learn = parseDouble(key, value);
  else if (key == "forget")
    forget = parseDouble(key, value);
  else if (key == "window") {
    const double d = parseDouble(key, value);
    if (d != std::floor(d) || d < 1 || d > 1e6)
      throw InputError("option 'window' must be an integer >= 1");
    window = static_cast<int>(d);
  } else if (key == "angle_epsilon")
    angle_epsilon = parseDouble(key, value);
  else if (key == "discount")
    discount = parseDouble(key, value);
  else if (key == "ridge")
    ridge = parseDouble(key, value);
  else if (key == "shared_critic")
    shared_critic = parseBool(key, value);
  else if (key == "max_step")
    max_step = parseDouble(key, value);
  else if (key == "explore_until_duration")
    explore_until_duration = parseBool(key, value);
  else {
    std::string keys;
    for (const auto& kv : toMap()) keys += (keys.empty() ? "" : ", ") + kv.first;
    throw InputError("unknown option '" + key + "' for nac; valid: " + keys);
  }
}

std::map<std::string, std::string> NacOptions::toMap() const {
  return {{"exploration", fmt(exploration)},
          {"alpha_learn", fmt(alpha_learn)},
          {"forget", fmt(forget)},
          {"window", std::to_string(window)},
          {"angle_epsilon", fmt(angle_epsilon)},
          {"discount", fmt(discount)},
          {"ridge", fmt(ridge)},
          {"shared_critic", shared_critic ? "true" : "false"},
          {"max_step", fmt(max_step)},
          {"explore_until_duration", explore_until_duration ? "true" : "false"}};
}

NacMethod::NacMethod(NacOptions options, std::string name)
    : options_(options), name_(std::move(name)) {
  std::string why;
  if (!options_.isValid(&why)) throw InputError(why);
}

Summary NacMethod::solve(const Problem& problem, const Budget& budget, Rng& rng) const {
  return solveFrom(problem, problem.initialParameters(), budget, rng);
}

Summary NacMethod::solveFrom(const Problem& problem, const Eigen::VectorXd& initial,
                             const Budget& budget, Rng& rng) const {
  checkSize("NacMethod initial parameters", problem.parameterCount(), initial.size());
  Summary s;
  s.method = name_;
  TrialBook book(budget, s);
  const int n = problem.dim(), K = problem.components(), N = problem.steps();
  StepwisePolicyOptions po;
  po.scale = options_.exploration;
  po.explore_until_duration = options_.explore_until_duration;
  const StepwisePolicy policy(problem, po);
  auto ws = problem.makeWorkspace();

  Eigen::VectorXd params = initial;
  Eigen::MatrixXd eps(n, N), score(K, n);
  const int groups = options_.shared_critic ? 1 : K;
  const int gdim = options_.shared_critic ? K * n : n;
  std::vector<EnacCritic> critics(groups, EnacCritic(gdim, options_.ridge));
  std::vector<GradientConvergence> tests(
      groups, GradientConvergence(options_.window, options_.angle_epsilon));
  Eigen::VectorXd psi(gdim), w(gdim), step(gdim);
  // The step cap is relative to the size of the model's velocity means.
  double mean_scale = 0.0;
  for (int k = 0; k < K; ++k) mean_scale += initial.segment(k * n, n).norm() / K;
  long updates = 0;
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajor score_rows(K, n);  // the shared critic's score, row-major, reused every trial

  while (book.canTrial()) {
    policy.sample(rng, eps);
    const Rollout& r = problem.evaluate(params, eps, *ws);
    if (book.recordTrial(params, r)) break;
    policy.score(eps, options_.discount, score);
    for (int g = 0; g < groups; ++g) {
      if (options_.shared_critic) {
        score_rows = score;
        psi = Eigen::Map<const Eigen::VectorXd>(score_rows.data(), K * n);
      } else {
        psi = score.row(g).transpose();
      }
      critics[g].add(psi, r.reward.total);
      critics[g].solve(w);
      if (!tests[g].push(w)) continue;
      step = options_.alpha_learn * w;
      if (options_.max_step > 0.0) {
        const double cap = options_.max_step * std::max(mean_scale, 1e-12);
        const double norm = step.norm() / (options_.shared_critic ? std::sqrt(double(K)) : 1.0);
        if (norm > cap) step *= cap / norm;
      }
      if (options_.shared_critic) {
        params += step;
      } else {
        params.segment(g * n, n) += step;
      }
      critics[g].forget(options_.forget);
      tests[g].reset();
      ++updates;
    }
  }
  s.final_params = params;
  s.properties["updates"] = static_cast<double>(updates);
  book.finish(Status::kBudgetExhausted, "trial budget exhausted without success");
  return s;
}

}  // namespace imitate
