// The learned model of a task: a GMM over [t; xi_dot] plus the demonstrated duration T, and its
// JSON file format:
//   {"duration": T, "input_dim": 1, "output_dim": n, "names": [...optional...],
//    "components": [{"prior": p, "mean": [t, v_0..v_{n-1}], "covariance": [[...], ...]}]}
#pragma once

#include <string>
#include <vector>

#include "imitate/core/demonstrations.hpp"
#include "imitate/core/gmm.hpp"

namespace imitate {

struct VelocityModel {
  double duration = 0.0;           ///< T, the demonstrated duration [s]
  std::vector<std::string> names;  ///< output names (q0.. by default), size n
  Gmm gmm;                         ///< over v = [t; xi_dot], dimension 1 + n

  int outputDim() const { return gmm.dim() - 1; }
};

/// Aligns the demos, differentiates them and fits the GMM over [t; velocity].
VelocityModel learnVelocityModel(const DemoSet& demos, const GmmFitOptions& fit = {},
                                 const AlignmentOptions& align = {},
                                 GmmFitReport* report = nullptr);

void saveVelocityModel(const VelocityModel& model, const std::string& path);
/// Throws InputError naming the file and the offending field (or the JSON parse position).
VelocityModel loadVelocityModel(const std::string& path);
std::string velocityModelToJson(const VelocityModel& model);
VelocityModel velocityModelFromJson(const std::string& text, const std::string& source);

}  // namespace imitate
