#include "imitate/core/trajectory_io.hpp"

#include <fstream>
#include <iomanip>
#include <memory>

#include "imitate/core/error.hpp"

namespace imitate {

void writeTrajectoryCsv(const Trajectory& traj, const ArmModel* arm, std::ostream& out) {
  const int n = static_cast<int>(traj.q.rows());
  if (arm) checkSize("writeTrajectoryCsv: arm dof", arm->dof(), n);
  out << 't';
  for (int i = 0; i < n; ++i) out << ",q_" << i;
  for (int i = 0; i < n; ++i) out << ",dq_" << i;
  if (arm) out << ",x,y,z";
  out << '\n' << std::setprecision(12);
  std::unique_ptr<ArmData> data;
  if (arm) data = std::make_unique<ArmData>(*arm);
  for (int k = 0; k < traj.t.size(); ++k) {
    out << traj.t[k];
    for (int i = 0; i < n; ++i) out << ',' << traj.q(i, k);
    for (int i = 0; i < n; ++i) out << ',' << traj.dq(i, k);
    if (arm) {
      arm->forwardKinematics(traj.q.col(k), *data);
      const Eigen::Vector3d p = data->points.col(arm->dof());
      out << ',' << p.x() << ',' << p.y() << ',' << p.z();
    }
    out << '\n';
  }
}

void writeTrajectoryCsv(const Trajectory& traj, const ArmModel* arm, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot open for writing");
  writeTrajectoryCsv(traj, arm, out);
  if (!out) throw InputError(path + ": write failed");
}

void writeProfileCsv(const GmrTable& table, std::ostream& out) {
  const int n = table.outputDim();
  out << 't';
  for (int i = 0; i < n; ++i) out << ",mean_" << i;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) out << ",cov_" << i << '_' << j;
  out << '\n' << std::setprecision(12);
  for (int k = 0; k < table.steps(); ++k) {
    out << table.times[k];
    for (int i = 0; i < n; ++i) out << ',' << table.mean(i, k);
    const auto c = table.covariance(k);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) out << ',' << c(i, j);
    out << '\n';
  }
}

void writeProfileCsv(const GmrTable& table, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot open for writing");
  writeProfileCsv(table, out);
  if (!out) throw InputError(path + ": write failed");
}

}  // namespace imitate
