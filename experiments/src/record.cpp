#include "imitate/experiments/record.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace imitate {

using nlohmann::json;

namespace {
json finite(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
}  // namespace

bool isTimingField(const std::string& key) { return key == "wall_time_s"; }

std::string cellRecord(const CellInfo& info, const Summary& s, const Problem& problem) {
  json j;
  j["type"] = "cell";
  j["key"] = info.key;
  j["method"] = info.method;
  j["options"] = info.options;
  j["start"] = info.start;
  j["run"] = info.run;
  j["seed"] = info.seed;
  j["status"] = toString(s.status);
  j["success"] = s.success();
  j["message"] = s.message;
  j["trials"] = s.trials;
  j["rollouts"] = s.rollouts;
  j["first_success_trial"] = s.first_success_trial;
  j["first_success_rollout"] = s.first_success_rollout;
  j["wall_time_s"] = s.wall_time_s;
  if (info.suite) {
    j["family"] = info.family;
    j["arm"] = info.arm;
    j["instance"] = info.instance;
  }
  if (s.final_rollout) {
    const Rollout& r = *s.final_rollout;
    j["final_distance"] = r.final_distance;
    // Exact, from the postures: the rollout's own value is a cache-dependent lower bound above
    // the contact model's exact band.
    j["min_clearance"] = finite(problem.exactMinClearance(r.traj));
    j["collided"] = r.collided;
    j["reward"] = r.reward.total;
    j["reward_parts"] = r.reward.labelled();
    if (info.suite) {
      // Imitation fidelity: the RMS over the used steps and joints of the executed joint
      // velocity minus the demonstrated (GMR) velocity at the same time [rad/s].
      const Eigen::MatrixXd& m1 = problem.firstProfile();
      const int used = std::min<int>(r.steps, static_cast<int>(m1.cols()));
      double sq = 0;
      for (int k = 0; k < used; ++k) sq += (r.traj.dq.col(k + 1) - m1.col(k)).squaredNorm();
      j["fidelity_rms"] = used > 0 ? std::sqrt(sq / (used * static_cast<double>(m1.rows()))) : 0.0;
      double len = 0;
      if (problem.arm()) {
        const Eigen::Matrix3Xd hand = problem.handPath(r.usedTrajectory());
        for (Eigen::Index k = 1; k < hand.cols(); ++k)
          len += (hand.col(k) - hand.col(k - 1)).norm();
      }
      j["hand_path_length"] = len;
    }
    if (info.keep_path && problem.arm()) {
      const Eigen::Matrix3Xd hand = problem.handPath(r.usedTrajectory());
      const int n = static_cast<int>(hand.cols());
      const int stride = std::max(1, (n + kMaxPathPoints - 1) / kMaxPathPoints);
      json path = json::array();
      for (int k = 0; k < n; k += stride) path.push_back({hand(0, k), hand(1, k), hand(2, k)});
      if ((n - 1) % stride) path.push_back({hand(0, n - 1), hand(1, n - 1), hand(2, n - 1)});
      j["hand_path"] = path;
    }
  } else {
    j["final_distance"] = nullptr;
    j["min_clearance"] = nullptr;
    j["collided"] = nullptr;
    j["reward"] = nullptr;
  }
  const int n = static_cast<int>(s.history.size());
  const int stride = std::max(1, (n + kMaxHistoryPoints - 1) / kMaxHistoryPoints);
  std::vector<double> hist;
  for (int i = 0; i < n; i += stride) hist.push_back(s.history[i].reward);
  j["reward_history"] = hist;
  j["reward_history_stride"] = stride;
  for (const auto& [k, v] : s.properties) j["properties"][k] = v;
  return j.dump();
}

}  // namespace imitate
