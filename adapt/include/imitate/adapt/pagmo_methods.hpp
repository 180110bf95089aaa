// CMA-ES and xNES from pagmo2 (2.18) adapting the GMM's velocity means, behind the Method
// interface. pagmo stays out of this header.
//
// The Problem is wrapped as a pagmo problem: fitness = -reward, bounds = the Problem's suggested
// box (Problem::parameterBounds(bound_radius)). Every fitness evaluation is a trial (TrialBook);
// the run stops exactly at the budget or at the first success by a private exception thrown from
// inside the fitness call and caught around evolve. The first trial evaluates the model's own
// means; the initial population is `population` copies of it (no further evaluations), so both
// algorithms start their search distribution at those means. The initial step: pagmo scales
// its sampling by the box width w = 2 bound_radius, so sigma0 = sigma / w when isotropic (the
// default: sigma 0.5 rad/s, sigma0 = 0.25, a quarter of the default box), or s / w with s =
// exploration x the RMS std of the GMM's exploration covariance (parameter_exploration.hpp)
// when not, clamped to [1e-6, 1]. Without force_bounds the box only sets that scale (samples may
// leave it). When pagmo stops on its own (xtol), the run restarts from the best point found with
// fresh seeds (the budget still counts every evaluation); it ends with Status::kConverged only if
// a restart evaluates nothing. Seeds (population and algorithm, per restart) come from the run's
// Rng; pagmo's own normal draws then come from its seeded std::mt19937, so a run is reproducible
// for a seed with the same standard library. Summary::final_params is the best point found.
// The wrapped problem declares pagmo::thread_safety::none (its fitness writes the run's
// TrialBook); a PagmoMethod itself holds no run state, so solves on separate threads are fine.
#pragma once

#include <map>
#include <string>

#include "imitate/adapt/parameter_exploration.hpp"
#include "imitate/core/method.hpp"

namespace imitate {

struct PagmoOptions {
  std::string algorithm = "cmaes";  ///< cmaes | xnes (set by the name, not an option key)
  /// Initial step (see above). Default isotropic with sigma 0.5 rad/s: sigma0 = 0.25, a quarter
  /// of the default box's width (2 bound_radius = 2 rad/s), CMA-ES's usual rule and the
  /// reference CMA-ES's setting in scripts/compare_reference_optimizers.py (pagmo's own default
  /// sigma0 is 0.5, half the box). For another bound_radius, sigma = bound_radius / 2 keeps the
  /// rule. isotropic=false is the former default: exploration 1.5 x the RMS std of the GMM's
  /// covariances, 0.15 rad/s on the default scene (sigma0 0.073, ~3.4x smaller), which took a
  /// median of 58 evaluations to success at start 1 against 11 for the reference CMA-ES; 1.5 was
  /// tuned there (the paper protocol's DS options, dt 0.02 s; starts 3, 9, 16; seeds 1-12: median
  /// ~35 / 12 / 2.5 trials; 1 -> ~67 at 3).
  ExplorationOptions explore{1.5, true, 0.5};
  double bound_radius = 1.0;  ///< box: initial means +- radius [rad/s] (> 0)
  int population = 0;         ///< individuals per generation; 0: 4 + floor(3 ln P) (>= 5)
  bool force_bounds = false;  ///< clip samples into the box (pagmo's force_bounds)
  double xtol = 1e-8;         ///< pagmo's step tolerance before a restart [rad/s]

  bool isValid(std::string* error) const;
  /// Sets a field by its toMap() key; throws InputError listing the valid keys for an unknown one.
  void set(const std::string& key, const std::string& value);
  std::map<std::string, std::string> toMap() const;
};

/// The one description of PagmoOptions' fields (set, toMap and isValid are views of it).
const OptionTable<PagmoOptions>& pagmoOptionTable();

/// "cmaes", "xnes".
bool isPagmoAlgorithm(const std::string& name);

class PagmoMethod : public Method {
 public:
  /// Throws InputError for an unknown algorithm or invalid options.
  explicit PagmoMethod(PagmoOptions options = {});
  std::string name() const override { return options_.algorithm; }
  std::map<std::string, std::string> options() const override { return options_.toMap(); }
  Summary solve(const Problem& problem, const Budget& budget, Rng& rng) const override;

 private:
  PagmoOptions options_;
};

}  // namespace imitate
