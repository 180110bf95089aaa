// The report's view of results.jsonl: the cell records (read with the runner's reader,
// results_reader.hpp) grouped by method (name + options) in the spec's order, with the labels
// and the trial cap the tables use. Internal to the report.
#pragma once

#include <array>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace imitate::report {

using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// The method that is the reference, not a search: the DS alone.
constexpr const char* kReference = "ds-only";
using Point = std::array<double, 3>;

struct Cell {
  std::string key, method, status, message;
  json options = json::object();
  int start = 0, run = 0;
  bool success = false;
  long trials = 0, rollouts = 0, first_success_trial = -1, first_success_rollout = -1;
  double wall = kNaN, final_distance = kNaN, clearance = kNaN, reward = kNaN;
  std::vector<double> history;
  int history_stride = 1;
  std::vector<Point> path;
  int group = -1;
  // Suite cells (suite.hpp): the instance, and the solution's quality figures.
  std::string family, arm, instance;
  double fidelity = kNaN;     ///< RMS executed minus demonstrated velocity [rad/s]
  double deviation = kNaN;    ///< the reward's deviation part
  double path_length = kNaN;  ///< hand path length [m]

  double trialsToSuccess() const {
    return static_cast<double>(first_success_trial > 0 ? first_success_trial : trials);
  }
  double rolloutsToSuccess() const {
    return static_cast<double>(first_success_rollout > 0 ? first_success_rollout : rollouts);
  }
};

struct Group {
  std::string name, label;
  json options = json::object();
  std::vector<const Cell*> cells;
  bool reference() const { return name == kReference; }
};

// Groups point into `cells`: a Results moves (the vector keeps its buffer) but never copies.
struct Results {
  Results() = default;
  Results(Results&&) = default;
  Results(const Results&) = delete;
  Results& operator=(const Results&) = delete;

  std::string path;
  json header = json::object();
  std::vector<Cell> cells;
  std::vector<Group> groups;
  std::vector<int> starts;
  long dropped_lines = 0, duplicates = 0, extra_headers = 0;
  double cap = 0.0;  // trial cap for the capped statistics
};

/// Reads DIR/results.jsonl; lines that are not JSON objects and a torn last line are skipped
/// and counted. Throws InputError when the file is missing or holds no cell record.
Results loadResults(const std::string& dir);

/// j[key] as a number, NaN when absent or not a number.
double number(const json& j, const char* key);
/// j[key] as text: a string as is, another value as JSON, `fallback` when absent or null.
std::string text(const json& j, const char* key, const std::string& fallback = "");
/// "k1=v1, k2=v2" of a JSON object.
std::string optionsText(const json& options);

}  // namespace imitate::report
