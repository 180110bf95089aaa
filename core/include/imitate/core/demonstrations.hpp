// Demonstrated trajectories: CSV input and output, velocities by finite differences, and time
// alignment to a common duration.
//
// CSV format (long): header `demo,t,<name0>,<name1>,...`, one row per sample; `demo` is an
// integer id, t in seconds, the other columns in the data's units (radians for joint angles; any
// dimension works, task-space data too). Rows of one demo must be contiguous with increasing t.
#pragma once

#include <Eigen/Core>
#include <iosfwd>
#include <string>
#include <vector>

namespace imitate {

/// One demonstration: samples of a d-dimensional signal.
struct Demonstration {
  int id = 0;
  Eigen::VectorXd t;  ///< sample times [s], strictly increasing, dim m
  Eigen::MatrixXd x;  ///< d x m, column j is the sample at t[j]

  int samples() const { return static_cast<int>(t.size()); }
  double duration() const { return t.size() ? t[t.size() - 1] - t[0] : 0.0; }
};

/// A set of demonstrations of the same signal.
struct DemoSet {
  std::vector<std::string> names;  ///< one per dimension (q0, q1, ... or x0, x1, ...)
  std::vector<Demonstration> demos;

  int dim() const { return static_cast<int>(names.size()); }
  int totalSamples() const;
  /// Throws InputError unless every demo has >= 2 samples, d rows, finite values and strictly
  /// increasing times. `source` names the origin (a file) in the message.
  void validate(const std::string& source = "demonstrations") const;
};

/// Reads a long-format CSV. Throws InputError naming the file and line for a missing or bad
/// header, a ragged row, a non-numeric or non-finite field, non-contiguous or non-increasing
/// samples, and a demo with fewer than 2 samples.
DemoSet readDemoCsv(const std::string& path);
DemoSet parseDemoCsv(std::istream& in, const std::string& source);
void writeDemoCsv(const DemoSet& set, const std::string& path);
void writeDemoCsv(const DemoSet& set, std::ostream& out);

/// Velocities of x over t by finite differences: central inside, one-sided (second order when
/// possible) at the ends. Returns d x m.
Eigen::MatrixXd finiteDifference(const Eigen::VectorXd& t, const Eigen::MatrixXd& x);

/// Resamples a demo to `samples` points on [0, duration] by linear interpolation over
/// normalised time, so every demo lasts `duration` seconds. Times start at 0.
Demonstration alignToDuration(const Demonstration& demo, double duration, int samples);

/// Options of the preparation of GMM training data from a demo set.
struct AlignmentOptions {
  double duration = 0.0;  ///< common duration T [s]; 0 uses the mean demo duration
  int samples = 0;        ///< samples per aligned demo; 0 keeps the mean sample count
};

/// Aligns every demo to the common duration and stacks [t; dx/dt] columns for the GMM:
/// (1 + d) x (sum of samples). `duration_out` receives T.
Eigen::MatrixXd velocityTrainingData(const DemoSet& set, const AlignmentOptions& options,
                                     double* duration_out = nullptr);

}  // namespace imitate
