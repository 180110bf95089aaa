// NLopt (2.7) as a baseline behind the shared Method interface: any NLopt algorithm, by its
// NLopt name ("LN_COBYLA", "GN_ISRES", "G_MLSL_LDS", ...), minimises the negative reward of a
// deterministic rollout of the Problem (its own contact model, no exploration noise) over the K x n
// velocity means, inside a box of +- bound_radius around the model's own means.
//
// Budget and stopping, the same as for NAC:
//  - every objective evaluation is a trial (TrialBook::recordTrial); a gradient (LD_*, GD_*
//    algorithms, or a derivative-based local optimiser) is estimated by finite differences whose
//    rollouts count against the rollout budget too (forward: K n rollouts, central: 2 K n);
//  - the run stops at the first successful trial (Budget::stop_at_success), before any rollout
//    the budget cannot pay for (a gradient the remaining budget cannot pay for is not started: its
//    point is still tried, then the run stops), at the wall-time cap, or at NLopt's own tolerances;
//    the rollout count never exceeds the budget. Stops from inside the objective use
//    nlopt_force_stop; later calls NLopt still makes return the last value without a rollout.
//
// Seeds: the run's Rng perturbs the start point by N(0, init_perturbation^2) per coordinate
// (clipped to the box), so deterministic algorithms differ between seeds; NLopt's own random
// generator (stochastic algorithms: CRS2, ISRES, ESCH, MLSL, PRAXIS, the *_RAND variants) is
// seeded with a number drawn from the same Rng. nlopt_srand is process-global state in NLopt's
// API (the Debian 2.7.1 build happens to keep it thread-local), so srand and optimize of a
// stochastic algorithm run under one static mutex: parallel runs stay deterministic, and
// stochastic NLopt runs are serialised across threads. Deterministic algorithms take no lock.
//
// NLopt headers stay in the implementation; algorithms are named by strings here.
#pragma once

#include <limits>
#include <map>
#include <string>
#include <vector>

#include "imitate/baselines/forced_stop.hpp"
#include "imitate/core/method.hpp"
#include "imitate/core/option_schema.hpp"

namespace imitate {

enum class FiniteDifference {
  kForward,  ///< (f(x + h e_i) - f(x)) / h: K n rollouts per gradient
  kCentral,  ///< (f(x + h e_i) - f(x - h e_i)) / 2h: 2 K n rollouts per gradient
};

struct NloptOptions {
  /// The NLopt algorithm without the "NLOPT_" prefix (one of nloptAlgorithmNames()).
  std::string algorithm = "LN_COBYLA";
  /// Local optimiser of the algorithms that run one (G_MLSL, G_MLSL_LDS, GN/GD_MLSL*, AUGLAG*).
  std::string local = "LN_COBYLA";
  double bound_radius = 1.0;  ///< half-width of the box around the initial means [rad/s]
  /// NLopt's initial step [rad/s], at most bound_radius / 2; 0: NLopt's own heuristic.
  /// Default 0.5: a quarter of the default box's width (2 bound_radius = 2 rad/s), the usual
  /// rule for a bounded search (scipy's rhobeg, CMA-ES's sigma0) and what NLopt's own heuristic
  /// picks in that box (0 gives the same runs there; it also follows a wider box). The cap makes
  /// a narrower box a quarter of its own width. The former default 0.1 made COBYLA and
  /// Nelder-Mead converge against the plate from start 1 (0/10, against 4/10 and 10/10 for
  /// scipy's with 0.5: scripts/compare_reference_optimizers.py).
  double initial_step = 0.5;
  double init_perturbation = 0.02;  ///< std of the seeded start perturbation [rad/s]; 0: none
  double xtol_rel = 1e-4;           ///< relative parameter tolerance (0 disables it)
  double xtol_abs = 0.0;            ///< absolute parameter tolerance [rad/s] (0 disables it)
  double ftol_rel = 1e-8;           ///< relative objective tolerance (0 disables it)
  double ftol_abs = 0.0;            ///< absolute objective tolerance [reward units] (0: off)
  /// Stop when the objective (-reward) falls below this; -inf disables it.
  double stopval = -std::numeric_limits<double>::infinity();
  FiniteDifference gradient = FiniteDifference::kCentral;  ///< gradient estimate
  double fd_step = 1e-3;                                   ///< finite-difference step [rad/s]
  int population = 0;  ///< population of CRS2/ISRES/ESCH/MLSL; 0: NLopt's default

  bool isValid(std::string* error) const;
  /// Sets a field from text by its name (the keys of toMap()); throws InputError listing the
  /// valid keys for an unknown one, naming the key for a bad value, or listing the valid
  /// algorithm names for an unknown `local`.
  void set(const std::string& key, const std::string& value);
  /// Every settable field (the algorithm is part of the method's name, not an option).
  std::map<std::string, std::string> toMap() const;
};

/// The one description of NloptOptions' fields (set, toMap and isValid are views of it).
const OptionTable<NloptOptions>& nloptOptionTable();

class NloptMethod : public Method {
 public:
  /// Throws InputError for an unknown algorithm (listing the valid names) or invalid options.
  explicit NloptMethod(NloptOptions options = {});
  /// "nlopt:<ALGORITHM>".
  std::string name() const override { return "nlopt:" + options_.algorithm; }
  std::map<std::string, std::string> options() const override { return options_.toMap(); }
  /// Summary::properties: "nlopt_result" (NLopt's return code), "forced_stop" (a ForcedStop as a
  /// number), "nlopt_evaluations", "gradient_evaluations", "final_objective".
  Summary solve(const Problem& problem, const Budget& budget, Rng& rng) const override;
  const NloptOptions& nloptOptions() const { return options_; }

 private:
  NloptOptions options_;
};

/// Every algorithm of NLopt 2.7, by its NLopt name without "NLOPT_" ("GN_DIRECT", ...,
/// "LN_COBYLA", ..., "GN_AGS"), in NLopt's enum order.
const std::vector<std::string>& nloptAlgorithmNames();
/// Whether `name` is one of nloptAlgorithmNames().
bool isNloptAlgorithm(const std::string& name);
/// Whether the algorithm draws from NLopt's random generator.
bool nloptAlgorithmIsStochastic(const std::string& name);
/// Whether the algorithm needs the objective's gradient (LD_*, GD_*).
bool nloptAlgorithmNeedsGradient(const std::string& name);
/// Whether the algorithm runs a subsidiary local optimiser (MLSL and AUGLAG families).
bool nloptAlgorithmUsesLocal(const std::string& name);
/// The algorithms the baseline comparison runs (the list).
const std::vector<std::string>& nloptListedAlgorithms();

/// Maps an NLopt return code (nlopt_result, as int) and the reason the objective forced a
/// stop onto the shared Status:
///   forced kSuccess -> kSuccess; forced kBudget or NLOPT_MAXEVAL_REACHED -> kBudgetExhausted;
///   forced kTimeLimit or NLOPT_MAXTIME_REACHED -> kTimeLimit; NLOPT_SUCCESS, STOPVAL, FTOL,
///   XTOL reached -> kConverged; negative codes (failure, invalid arguments, out of memory,
///   roundoff limited, a forced stop nobody asked for) -> kFailure.
Status nloptStatus(int nlopt_result, ForcedStop forced);
/// NLopt's name of a return code ("NLOPT_XTOL_REACHED", ...).
std::string nloptResultName(int nlopt_result);

}  // namespace imitate
