#include "imitate/core/reward.hpp"

#include <cmath>

#include "imitate/core/error.hpp"
#include "imitate/core/problem_option_table.hpp"

namespace imitate {

bool RewardOptions::isValid(std::string* error) const {
  return rewardOptionTable().validate(*this, error);
}

RewardParts computeReward(const RewardOptions& options,
                          const Eigen::Ref<const Eigen::MatrixXd>& velocities,
                          const Eigen::Ref<const Eigen::MatrixXd>& first_profile,
                          double final_distance, double penetration_sum) {
  const long steps = first_profile.cols();
  checkSize("computeReward velocities cols (steps + 1)", steps + 1, velocities.cols());
  checkSize("computeReward velocities rows", first_profile.rows(), velocities.rows());
  double dev = 0.0;
  for (long k = 0; k < steps; ++k) dev += (velocities.col(k + 1) - first_profile.col(k)).norm();
  RewardParts r;
  r.deviation = -options.c1 * dev;
  r.goal_term = -options.c2 * final_distance *
                (options.scale_final_by_steps ? static_cast<double>(steps) : 1.0);
  r.penetration = -options.c3 * penetration_sum;
  r.total = r.deviation + r.goal_term + r.penetration;
  return r;
}

std::map<std::string, double> RewardParts::labelled() const {
  return {{"deviation", deviation}, {"goal_term", goal_term}, {"penetration", penetration}};
}

}  // namespace imitate
