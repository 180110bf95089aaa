// A seeded synthetic demonstrator for the paper's box task. It stands in for the paper's 26
// kinesthetic recordings on the HOAP-3, which are not public.
//
// Each demonstration starts from a hand position drawn around the task's start line, and ends at
// a target drawn around the task's box: the box moves between demonstrations, as in the paper.
// The hand follows a cubic Bezier curve that rises from the start, passes above the box and comes
// down onto it vertically (the constraint the demonstrations teach), timed by a minimum-jerk
// (bell-shaped) speed profile along the curve's arc length. Joint angles come from IK warm-started
// along the path; a smooth random deviation that vanishes at both ends and small sensor noise
// are added in joint space.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "imitate/core/arm_model.hpp"
#include "imitate/core/demonstrations.hpp"
#include "imitate/core/reaching_task.hpp"

namespace imitate {

struct DemonstratorOptions {
  int count = 26;                ///< number of demonstrations (the paper's 26)
  double duration = 3.0;         ///< mean movement duration [s]
  double duration_spread = 0.3;  ///< durations uniform in duration +- this [s]
  double sample_rate = 100.0;    ///< samples per second [Hz]
  /// Half-widths of the uniform box the targets are drawn from, around the task's target [m].
  Eigen::Vector3d target_spread{0.03, 0.03, 0.0};
  /// Half-widths of the box the starts are drawn from, around the middle of the start line [m].
  Eigen::Vector3d start_spread{0.02, 0.02, 0.09};
  double lift = 0.05;          ///< rise of the first Bezier handle above the start [m]
  double approach = 0.09;      ///< height of the last Bezier handle above the target [m]
  double deviation = 0.01;     ///< amplitude of the smooth joint-space deviation [rad]
  double sensor_noise = 2e-4;  ///< std of white noise on every recorded angle [rad]
  bool isValid(std::string* error) const;
};

/// N demonstrations in joint space (names = the arm's joint names, angles in rad).
/// Throws InputError when a drawn start or target is out of reach.
DemoSet synthesizeDemonstrations(const ArmModel& arm, const ReachingTask& task,
                                 const DemonstratorOptions& options, std::uint64_t seed);

/// The hand path of one demonstration: the Bezier curve from `start` to `target`, sampled at
/// normalised times s (0..1) after minimum-jerk timing. Exposed for tests and plots.
Eigen::Matrix3Xd demonstrationHandPath(const Eigen::Vector3d& start, const Eigen::Vector3d& target,
                                       const DemonstratorOptions& options, int samples);

}  // namespace imitate
