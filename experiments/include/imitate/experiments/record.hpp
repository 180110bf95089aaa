// One self-describing JSON line per finished experiment cell (results.jsonl), OMPL-benchmark
// style: identity, seed, options, outcome, key figures and a subsampled reward history.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "imitate/core/method.hpp"

namespace imitate {

struct CellInfo {
  std::string key;
  std::string method;
  std::map<std::string, std::string> options;
  int start = 0;
  int run = 0;
  std::uint64_t seed = 0;
  bool keep_path = false;  ///< also store the final hand path (for the report's figures)
  // Suite cells (suite.hpp) also name their instance and carry the suite's quality figures.
  bool suite = false;
  std::string family, arm, instance;
};

/// Largest number of reward-history points a record keeps (longer histories are subsampled
/// with a stride; the stride is recorded).
constexpr int kMaxHistoryPoints = 250;
/// Hand-path points kept when CellInfo::keep_path.
constexpr int kMaxPathPoints = 60;

std::string cellRecord(const CellInfo& info, const Summary& s, const Problem& problem);

/// The fields that legitimately differ between two runs of the same cell (wall time, host).
bool isTimingField(const std::string& key);

}  // namespace imitate
