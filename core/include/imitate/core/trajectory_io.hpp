// CSV output of trajectories and GMR profiles, the formats the CLI and the report share.
//   trajectory: t,q_0..q_{n-1},dq_0..dq_{n-1}[,x,y,z]  (rad, rad/s, hand position in m)
//   profile:    t,mean_0..mean_{n-1},cov_0_0,cov_0_1,..,cov_{n-1}_{n-1}  (row-major covariance)
#pragma once

#include <iosfwd>
#include <string>

#include "imitate/core/arm_model.hpp"
#include "imitate/core/gmr.hpp"
#include "imitate/core/modulated_ds.hpp"

namespace imitate {

/// Writes the trajectory; with `arm` it adds the hand position x,y,z of every sample.
void writeTrajectoryCsv(const Trajectory& traj, const ArmModel* arm, std::ostream& out);
void writeTrajectoryCsv(const Trajectory& traj, const ArmModel* arm, const std::string& path);

/// Writes the GMR table's mean and covariance at each of its times.
void writeProfileCsv(const GmrTable& table, std::ostream& out);
void writeProfileCsv(const GmrTable& table, const std::string& path);

}  // namespace imitate
