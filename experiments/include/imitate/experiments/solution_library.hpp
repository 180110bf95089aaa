// Reuse when the obstacle moves (issue 19): a library of adapted solutions keyed by the scene's
// parameters, and warm-start proposals for a new instance from it.
//
// An entry stores, after a successful adaptation on a suite instance (suite.hpp), the instance's
// features (the values its family template drew, in a fixed layout per family and arm: obstacle
// poses and sizes, the box and target offsets, the start), the start posture, and the adapted
// GMM velocity means. The file is JSON lines, one entry per line:
//
//   {"format": "imitate-solution/1", "family": "plate", "arm": "hoap3", "instance":
//    "plate/hoap3/004", "method": "cmaes", "features": [...], "start": [...], "means": [...],
//    "trials": 12, "verified": true}
//
// `verified`: a deterministic rollout of the means succeeds on the instance (a method whose
// trials explore around the means, such as NAC, may succeed with a rollout its means alone do
// not reproduce).
//
// Proposals for features x (same family and arm, same layout), each feature scaled by its
// standard deviation over the stored entries (1 where that is zero):
//  - nearest:    the means of the entry nearest to x (among equally near ones, e.g. one instance
//                solved by several methods: a verified one, then the fewest trials);
//  - regression: Gaussian-process regression (the posterior mean, squared-exponential kernel,
//                length scale the median pairwise distance of the stored features, a 1e-9
//                relative nugget) over [features -> means] around the entries' mean; it
//                interpolates, so it is exact on stored instances.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace imitate {

struct StoredSolution {
  std::string family, arm, instance, method;
  std::vector<double> features;  ///< the instance's drawn values (SuiteInstance::features)
  std::vector<double> start;     ///< start posture [rad]
  std::vector<double> means;     ///< adapted velocity means, row-major K x n [rad/s]
  long trials = 0;               ///< trials the adaptation took
  bool verified = false;         ///< a deterministic rollout of `means` succeeds
};

enum class ProposalKind { kNearest, kRegression };
/// "nearest" or "regression"; throws InputError for another name.
ProposalKind parseProposalKind(const std::string& name);
const char* toString(ProposalKind k);

class SolutionLibrary {
 public:
  /// Throws InputError when the entry's features or means disagree in size with the entries
  /// already stored for its family and arm, or hold non-finite values.
  void add(StoredSolution s);
  const std::vector<StoredSolution>& entries() const { return entries_; }
  /// Entries of a family and arm.
  long count(const std::string& family, const std::string& arm) const;

  /// The proposal for features `x`; throws InputError when there is no entry of that family and
  /// arm or the layout differs. `nearest` (may be null) gets the nearest entry's index.
  Eigen::VectorXd propose(const std::string& family, const std::string& arm,
                          const std::vector<double>& x, ProposalKind kind,
                          int* nearest = nullptr) const;

  /// The library as JSON lines.
  std::string toJsonLines() const;
  /// Writes the file whole (to a temporary, then renamed).
  void save(const std::string& path) const;
  /// Parses JSON lines; errors name `source` and the line.
  static SolutionLibrary parse(const std::string& text, const std::string& source);
  static SolutionLibrary load(const std::string& path);

 private:
  std::vector<StoredSolution> entries_;
};

}  // namespace imitate
