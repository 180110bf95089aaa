// PoWER (Kober & Peters 2009, "Policy search for motor primitives in robotics"): episodic
// exploration in parameter space with a fixed covariance and reward-weighted importance sampling,
// adapting the GMM's velocity means.
//
// Each trial draws theta = mean + eps, eps ~ N(0, Sigma) (Sigma fixed: parameter_exploration.hpp),
// rolls it out, and keeps it if it is among the best `importance` rollouts seen so far. The mean
// then becomes mean += sum_i w_i (theta_i - mean) / sum_i w_i over the kept rollouts, i.e. their
// w-weighted average. PoWER needs positive, "improper probability"-like returns; the rewards here
// are <= 0, so they are transformed: w_i = exp(beta (r_i - r_max) / (r_max - r_min)) over the kept
// set (1 for the best, exp(-beta) for the worst kept; all 1 when the kept rewards are equal).
#pragma once

#include <map>
#include <string>

#include "imitate/adapt/parameter_exploration.hpp"
#include "imitate/core/method.hpp"

namespace imitate {

struct PowerOptions {
  /// Sigma. Tuned on the default scene with the paper protocol's DS options (dt 0.02 s; starts
  /// 3, 9, 16; seeds 1-12): 1.5 with importance 5 ->
  /// median 41.5 / 5 / 1 trials; 1 -> 150 at start 3; 3 -> a much larger deviation.
  ExplorationOptions explore{1.5, false, 0.1};
  int importance = 5;  ///< rollouts kept for importance sampling (>= 1; 10: start 3 ~1.5x slower)
  double beta = 10.0;  ///< sharpness of the return transform (>= 0; 0: plain average)

  bool isValid(std::string* error) const;
  /// Sets a field by its toMap() key; throws InputError listing the valid keys for an unknown one.
  void set(const std::string& key, const std::string& value);
  std::map<std::string, std::string> toMap() const;
};

/// The one description of PowerOptions' fields (set, toMap and isValid are views of it).
const OptionTable<PowerOptions>& powerOptionTable();

class PowerMethod : public Method {
 public:
  explicit PowerMethod(PowerOptions options = {}, std::string name = "power");
  std::string name() const override { return name_; }
  std::map<std::string, std::string> options() const override { return options_.toMap(); }
  Summary solve(const Problem& problem, const Budget& budget, Rng& rng) const override;

 private:
  PowerOptions options_;
  std::string name_;
};

}  // namespace imitate
