// The reward of paper eq. 13, in labelled parts:
//   r = -c1 sum_{k=1..N} |dq_k - m1(t_{k-1})| - c2 |q_N - goal| - c3 sum_k penetration_k
// dq_k is the robot's velocity over step k, m1 the profile of the first trial (the GMR of the
// unadapted model), |.| the Euclidean norm. The paper writes the final-distance term inside the
// sum over t, which only rescales c2: here it is counted once, and `scale_final_by_steps`
// multiplies it by N to match the printed form. The penetration term exists only with the
// penalty contact model. N is the number of steps the rollout used: all of the horizon under
// the fixed horizon, up to the settling step under the converge horizon (Problem passes only the
// used columns).
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>

namespace imitate {

struct RewardOptions {
  double c1 = 0.05;   ///< weight of the deviation from the first trial's profile [1/(rad/s)]
  double c2 = 20.0;   ///< weight of the final joint-space distance to the goal [1/rad]
  double c3 = 200.0;  ///< weight of the penetration depth, per step (penalty model) [1/m]
  bool scale_final_by_steps = false;  ///< multiply the c2 term by N, as eq. 13 is printed
  bool isValid(std::string* error) const;
};

/// The labelled parts of one rollout's reward; each part is <= 0 and total is their sum.
struct RewardParts {
  double deviation = 0.0;    ///< -c1 sum |dq - m1|
  double goal_term = 0.0;    ///< -c2 |q_N - goal| (times N when scaled); Rollout::final_distance is
                             ///< |q_N - goal| itself
  double penetration = 0.0;  ///< -c3 sum penetration
  double total = 0.0;
  /// The parts by the names records and JSON answers use: "deviation", "goal_term",
  /// "penetration" (total not included).
  std::map<std::string, double> labelled() const;
};

/// Computes the parts from a trajectory's velocities (n x (N+1), column 0 unused), the first
/// trial's profile (n x N), the final distance and the penetration sum. Allocation-free.
RewardParts computeReward(const RewardOptions& options,
                          const Eigen::Ref<const Eigen::MatrixXd>& velocities,
                          const Eigen::Ref<const Eigen::MatrixXd>& first_profile,
                          double final_distance, double penetration_sum);

}  // namespace imitate
