// The paper's reinforcement-learning module: episodic Natural Actor-Critic adapting the GMM's
// velocity means (section II-C, eq. 12-23), behind the shared Method interface.
//
// Each trial draws a noisy modulation from the stepwise policy, rolls it out, and adds the
// episode to the critics. With one critic per Gaussian (the paper's "applied separately on each
// mu_k"), Gaussian k's mean is updated mu_k += alpha_learn w_k when its w_k has converged, and its
// statistics are forgotten by beta. The shared variant (textbook eNAC) runs one critic over all
// means. The reward (c1, c2, c3) and the success epsilon are the Problem's, identical for every
// method; the trial cap is the Budget's (10,000 by default, as in the paper).
#pragma once

#include <map>
#include <string>

#include "imitate/adapt/stepwise_policy.hpp"
#include "imitate/core/method.hpp"
#include "imitate/core/option_schema.hpp"

namespace imitate {

struct NacOptions {
  /// Policy std as a multiple of the GMR std (eq. 7). Tuned on the default scene with the paper
  /// protocol's DS options (dt 0.02 s; seeds 1-4,
  /// 10,000-trial cap, window 3): with alpha_learn 0.1, scale 1 needs ~1,700 trials at start 9,
  /// 2 ~270, 3 ~110, and none of them succeeds below start 8 (the arm meets the plate early and
  /// the final distance barely changes); scale 5 with alpha_learn 1 succeeds from starts 1-7 too
  /// (start 1: 4/4, median 1,502 trials; start 5: 2/4) at the price of a larger deviation.
  double exploration = 5.0;
  double alpha_learn = 1.0;    ///< learning rate of eq. 21 (dimensionless, in (0, 1])
  double forget = 0.9;         ///< beta of eq. 22-23, in [0, 1]
  int window = 3;              ///< h: trials over which w must be stable (5 -> ~2x slower)
  double angle_epsilon = 0.2;  ///< epsilon of the convergence test [rad]
  double discount = 1.0;       ///< the discount of eq. 15-16 (not the gamma(t) of eq. 11)
  double ridge = 1e-6;         ///< relative ridge of the critic's solve
  bool shared_critic = false;  ///< one critic over all means instead of one per Gaussian
  /// Largest change of one Gaussian's mean per update, as a multiple of the norm of the model's
  /// mean velocities (0 disables the cap; guards against a wild early gradient).
  double max_step = 0.0;
  bool explore_until_duration = true;  ///< see StepwisePolicyOptions

  bool isValid(std::string* error) const;
  /// Sets a field from text by its name (the keys of toMap()); throws InputError listing the
  /// valid keys for an unknown one, or naming the key for a bad value.
  void set(const std::string& key, const std::string& value);
  std::map<std::string, std::string> toMap() const;
};

/// The one description of NacOptions' fields (set, toMap and isValid are views of it).
const OptionTable<NacOptions>& nacOptionTable();

class NacMethod : public Method {
 public:
  /// `ds_mode` kProfileOnly is the journal's ablation "RL without the DS" (registry name
  /// nac-no-ds): its Problem must command the profile directly (requirements()).
  explicit NacMethod(NacOptions options = {}, std::string name = "nac",
                     DsMode ds_mode = DsMode::kModulated);
  std::string name() const override { return name_; }
  ProblemRequirements requirements() const override;
  std::map<std::string, std::string> options() const override { return options_.toMap(); }
  Summary solve(const Problem& problem, const Budget& budget, Rng& rng) const override;
  /// As solve, from `initial` parameters instead of the model's own (for hybrids).
  Summary solveFrom(const Problem& problem, const Eigen::VectorXd& initial, const Budget& budget,
                    Rng& rng) const;

 private:
  NacOptions options_;
  std::string name_;
  DsMode ds_mode_;
};

}  // namespace imitate
