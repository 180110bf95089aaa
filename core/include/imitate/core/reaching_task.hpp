// The obstacle-free geometry of the paper's reaching task: where the box and its target point
// are, and where the movements start. Obstacles are added by imitate::collision's Scene.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "imitate/core/arm_model.hpp"

namespace imitate {

struct ReachingTask {
  Eigen::Vector3d box_center{0.20, -0.05, -0.15};  ///< centre of the box to reach [m, world]
  Eigen::Vector3d box_size{0.05, 0.05, 0.05};      ///< its edge lengths [m]
  /// Hand target [m]; by default 5 mm above the centre of the box's top face.
  Eigen::Vector3d target{0.20, -0.05, -0.12};
  /// Starts as hand positions on a line from `line_from` (start 1, the lowest in the paper) to
  /// `line_to`, `line_count` points equally spaced; ignored when `start_postures` is not empty.
  Eigen::Vector3d line_from{0.13, -0.15, -0.18};
  Eigen::Vector3d line_to{0.13, -0.15, 0.0};
  int line_count = 23;
  std::vector<Eigen::Vector3d> start_points;    ///< explicit hand positions (override the line)
  std::vector<Eigen::VectorXd> start_postures;  ///< explicit joint vectors (override both)
  /// Seed and null-space rest posture for IK [rad]: arm forward and out, elbow flexed.
  Eigen::VectorXd rest = (Eigen::VectorXd(4) << 0.8, -0.3, 0.0, -1.0).finished();

  /// The paper's setting (the defaults above).
  static ReachingTask paperDefault() { return ReachingTask{}; }

  int startCount() const;
  /// Hand positions of the starts (from FK when the starts are postures).
  std::vector<Eigen::Vector3d> startPoints(const ArmModel& arm) const;
  /// Start postures (IK from `rest` when the starts are hand positions); throws InputError naming
  /// the start that is out of reach.
  std::vector<Eigen::VectorXd> startPostures(const ArmModel& arm) const;
  /// Goal posture: IK of `target` from `rest`.
  Eigen::VectorXd goalPosture(const ArmModel& arm) const;
};

}  // namespace imitate
