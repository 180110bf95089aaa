// PI^BB (Stulp & Sigaud 2012, "Path integral policy improvement with covariance matrix
// adaptation"): black-box policy improvement in the space of the GMM's velocity means.
//
// Each update draws `population` parameter vectors theta_i = mean + eps_i, eps_i ~ N(0, Sigma),
// and rolls each out (one trial each; the budget and the first success are checked per trial).
// Costs c_i = -reward_i; weights w_i = exp(-h (c_i - c_min) / (c_max - c_min)), normalised (equal
// when all costs are equal). mean += sum_i w_i eps_i. With covariance adaptation, Sigma becomes
// decay * sum_i w_i eps_i eps_i' (the weighted covariance of the perturbations), then floored so
// that Sigma >= floor * Sigma_0 (in the Loewner order, via the eigenvalues of Sigma_0^-1/2 Sigma
// Sigma_0^-1/2). Without adaptation Sigma = max(decay^u, floor) Sigma_0 after u updates.
#pragma once

#include <map>
#include <string>

#include "imitate/adapt/parameter_exploration.hpp"
#include "imitate/core/method.hpp"

namespace imitate {

struct PibbOptions {
  /// Sigma_0. Tuned on the default scene with the paper protocol's DS options (dt 0.02 s; starts
  /// 3, 9, 16; seeds 1-12): 1.5 with floor 0.5 ->
  /// median 51 / 4.5 / 1 trials; 3 -> fewer trials at start 3 but a larger deviation.
  ExplorationOptions explore{1.5, false, 0.1};
  int population = 10;            ///< rollouts per update (>= 2)
  double eliteness = 10.0;        ///< h (> 0)
  bool adapt_covariance = true;   ///< weighted-covariance update (PI^BB-CMA); false: decay only
  double covariance_floor = 0.5;  ///< Sigma >= floor Sigma_0, in [0, 1] (0.1: start 3 ~5x slower)
  double decay = 1.0;             ///< factor on Sigma per update, in (0, 1]

  bool isValid(std::string* error) const;
  /// Sets a field by its toMap() key; throws InputError listing the valid keys for an unknown one.
  void set(const std::string& key, const std::string& value);
  std::map<std::string, std::string> toMap() const;
};

/// The one description of PibbOptions' fields (set, toMap and isValid are views of it).
const OptionTable<PibbOptions>& pibbOptionTable();

class PibbMethod : public Method {
 public:
  explicit PibbMethod(PibbOptions options = {}, std::string name = "pibb");
  std::string name() const override { return name_; }
  std::map<std::string, std::string> options() const override { return options_.toMap(); }
  Summary solve(const Problem& problem, const Budget& budget, Rng& rng) const override;

 private:
  PibbOptions options_;
  std::string name_;
};

}  // namespace imitate
