#include "imitate/adapt/power.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "imitate/core/error.hpp"

namespace imitate {

const OptionTable<PowerOptions>& powerOptionTable() {
  static const OptionTable<PowerOptions> table = [] {
    using R = OptionRange;
    OptionTable<PowerOptions> t("power");
    t.include(&PowerOptions::explore, explorationOptionTable());
    t.integer("importance", &PowerOptions::importance, R::closed(1, 1e9), "rollouts",
              "Rollouts kept for importance sampling");
    t.real("beta", &PowerOptions::beta, R::atLeast(0.0), "",
           "Sharpness of the return transform (0: plain average)");
    return t;
  }();
  return table;
}

bool PowerOptions::isValid(std::string* error) const {
  return powerOptionTable().validate(*this, error);
}

void PowerOptions::set(const std::string& key, const std::string& value) {
  powerOptionTable().set(*this, key, value);
}

std::map<std::string, std::string> PowerOptions::toMap() const {
  return powerOptionTable().toMap(*this);
}

PowerMethod::PowerMethod(PowerOptions options, std::string name)
    : options_(options), name_(std::move(name)) {
  std::string why;
  if (!options_.isValid(&why)) throw InputError(why);
}

Summary PowerMethod::solve(const Problem& problem, const Budget& budget, Rng& rng) const {
  Summary s;
  s.method = name_;
  TrialBook book(budget, s);
  const int P = problem.parameterCount();
  const GaussianSampler sampler(parameterCovariance(problem, options_.explore));
  auto ws = problem.makeWorkspace();

  struct Kept {
    double reward;
    long trial;
    Eigen::VectorXd theta;
  };
  std::vector<Kept> kept;  // sorted best first (ties: the earlier trial first)
  kept.reserve(options_.importance + 1);
  Eigen::VectorXd mean = problem.initialParameters();
  Eigen::VectorXd eps(P), theta(P), step(P), z(P);
  long trial = 0;
  while (book.canTrial()) {
    sampler.sample(rng, eps, z);
    theta = mean + eps;
    const Rollout& r = problem.evaluate(theta, *ws);
    ++trial;
    const double reward = r.reward.total;
    if (book.recordTrial(theta, r)) break;
    if (!std::isfinite(reward)) continue;
    // Insert into the importance set.
    const auto pos =
        std::find_if(kept.begin(), kept.end(), [&](const Kept& k) { return reward > k.reward; });
    if (static_cast<int>(pos - kept.begin()) < options_.importance) {
      kept.insert(pos, Kept{reward, trial, theta});
      if (static_cast<int>(kept.size()) > options_.importance) kept.pop_back();
    }
    // Reward-weighted update of the mean.
    const double rmax = kept.front().reward, rmin = kept.back().reward;
    const double span = rmax - rmin;
    double wsum = 0.0;
    step.setZero();
    for (const Kept& k : kept) {
      const double w = span > 0.0 ? std::exp(options_.beta * (k.reward - rmax) / span) : 1.0;
      step += w * (k.theta - mean);
      wsum += w;
    }
    mean += step / wsum;
  }
  s.final_params = mean;
  s.properties["kept"] = static_cast<double>(kept.size());
  book.finish(Status::kBudgetExhausted, "trial budget exhausted without success");
  return s;
}

}  // namespace imitate
