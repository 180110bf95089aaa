// The model every command uses when none is given: learned from the default synthetic
// demonstrations of the task, deterministically (same options and seed, same model).
#pragma once

#include <cstdint>

#include "imitate/core/synthetic_demonstrator.hpp"
#include "imitate/core/velocity_model.hpp"

namespace imitate {

struct DefaultModelOptions {
  DemonstratorOptions demos;    ///< the synthetic demonstrator's settings (26 demos)
  std::uint64_t demo_seed = 1;  ///< seed of the synthetic demonstrations
  GmmFitOptions fit;            ///< K = 6 Gaussians, time-slice initialisation
  /// Demos are aligned to their mean duration and resampled to 100 samples each (EM cost).
  AlignmentOptions align{0.0, 100};
};

/// Synthesises the demonstrations and learns the velocity model from them.
VelocityModel learnDefaultModel(const ArmModel& arm, const ReachingTask& task,
                                const DefaultModelOptions& options = {});

}  // namespace imitate
