#include "imitate/core/reaching_task.hpp"

#include "imitate/core/error.hpp"

namespace imitate {

int ReachingTask::startCount() const {
  if (!start_postures.empty()) return static_cast<int>(start_postures.size());
  if (!start_points.empty()) return static_cast<int>(start_points.size());
  return line_count;
}

std::vector<Eigen::Vector3d> ReachingTask::startPoints(const ArmModel& arm) const {
  std::vector<Eigen::Vector3d> pts;
  if (!start_postures.empty()) {
    for (const auto& q : start_postures) pts.push_back(arm.handPosition(q));
  } else if (!start_points.empty()) {
    pts = start_points;
  } else {
    for (int i = 0; i < line_count; ++i) {
      const double s = line_count > 1 ? static_cast<double>(i) / (line_count - 1) : 0.0;
      pts.push_back(line_from + s * (line_to - line_from));
    }
  }
  return pts;
}

std::vector<Eigen::VectorXd> ReachingTask::startPostures(const ArmModel& arm) const {
  if (!start_postures.empty()) {
    for (size_t i = 0; i < start_postures.size(); ++i) {
      if (start_postures[i].size() != arm.dof())
        throw InputError("start " + std::to_string(i + 1) + ": expected " +
                         std::to_string(arm.dof()) + " joint values, got " +
                         std::to_string(start_postures[i].size()));
      if (!arm.limits().contains(start_postures[i], 1e-9))
        throw InputError("start " + std::to_string(i + 1) + " is outside the joint limits");
    }
    return start_postures;
  }
  std::vector<Eigen::VectorXd> qs;
  const auto pts = startPoints(arm);
  Eigen::VectorXd seed = rest;
  for (size_t i = 0; i < pts.size(); ++i) {
    try {
      // Warm-start from the neighbour so postures along the line vary smoothly.
      qs.push_back(arm.inverseKinematics(pts[i], seed));
      seed = qs.back();
    } catch (const InputError& e) {
      throw InputError("start " + std::to_string(i + 1) + ": " + e.what());
    }
  }
  return qs;
}

Eigen::VectorXd ReachingTask::goalPosture(const ArmModel& arm) const {
  try {
    return arm.inverseKinematics(target, rest);
  } catch (const InputError& e) {
    throw InputError(std::string("target: ") + e.what());
  }
}

}  // namespace imitate
