#include "imitate/core/reward.hpp"

#include <cmath>

#include "imitate/core/error.hpp"

namespace imitate {

bool RewardOptions::isValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (!(c1 >= 0.0 && std::isfinite(c1))) return fail("RewardOptions.c1 must be >= 0");
  if (!(c2 >= 0.0 && std::isfinite(c2))) return fail("RewardOptions.c2 must be >= 0");
  if (!(c3 >= 0.0 && std::isfinite(c3))) return fail("RewardOptions.c3 must be >= 0");
  return true;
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
