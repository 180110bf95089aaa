// Pieces every `imitate` subcommand shares: parsing of vectors and time grids, JSON output, and
// the model/task resolution rules.
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <vector>

#include "imitate/core/option_schema.hpp"
#include "imitate/core/velocity_model.hpp"

namespace imitate::cli {

/// "a,b,c" -> vector; throws InputError naming `what` on a bad number.
Eigen::VectorXd parseVector(const std::string& text, const std::string& what);
/// "a:b:n" -> n equally spaced times from a to b.
Eigen::VectorXd parseTimeGrid(const std::string& text);
/// One time per line (or a CSV whose first column is t, with an optional header).
Eigen::VectorXd readTimesFile(const std::string& path);

/// The check of a number flag: the text must be a number (an integer for kInteger) in `range`,
/// and for an integer also fit the flag's type, between `type_lo` and `type_hi`. A bad value
/// reads "--budget: expected an integer in [1, inf), got '0'" (CLI11 prefixes the flag name),
/// the wording of every other option (option_text::expected). An accepted value is rewritten to
/// its plain form ("2e3" -> "2000"), so the flag's conversion takes what the check took; add it
/// with ->transform() (CLI11's ->check() would discard the rewrite).
CLI::Validator numberCheck(OptionKind kind, const OptionRange& range, const std::string& unit,
                           double type_lo, double type_hi);

/// numberCheck for a flag of type T (an integral type or double).
template <class T>
CLI::Validator inRange(const OptionRange& range, const std::string& unit = "") {
  static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>);
  if constexpr (std::is_integral_v<T>)
    return numberCheck(OptionKind::kInteger, range, unit,
                       static_cast<double>(std::numeric_limits<T>::lowest()),
                       static_cast<double>(std::numeric_limits<T>::max()));
  else
    return numberCheck(OptionKind::kReal, range, unit, -OptionRange::kInf, OptionRange::kInf);
}

nlohmann::json toJson(const Eigen::VectorXd& v);
/// Prints the JSON document on stdout (one line, then a newline) and flushes.
void printJson(const nlohmann::json& j);

/// Registers a subcommand's callback; errors inside become "imitate <name>: error: ..." on stderr
/// and exit code 1 (the CLI11 usage errors keep their own codes).
void addCommand(CLI::App& app, CLI::App* sub, std::function<void()> run);

void registerPipelineCommands(CLI::App& app);

}  // namespace imitate::cli

#include "imitate/experiments/problem_setup.hpp"

namespace imitate::cli {

/// Flags shared by every command that builds a Problem (reproduce, adapt, problem, evaluate).
/// The problem options' flags are generated from problemSetupOptionTable(): one flag per option,
/// `--settle-time` for `settle_time`.
struct ProblemFlags {
  std::string scene, model, start, goal;
  int start_index = 0;
  bool no_arm = false;
  /// The text given for each row of problemSetupOptionTable() (empty: not given).
  std::vector<std::string> option_values;

  void add(CLI::App* sub, bool allow_no_arm = true);
  /// Throws InputError naming the flag for a bad value.
  ProblemSetup toSetup() const;
  /// An option's value as text after parsing ("block" for contact when not given).
  std::string option(const std::string& name) const;
};

/// The JSON object of a rollout's outcome: final_distance, success, steps, collided,
/// min_clearance (null when unknown), reward and its parts.
nlohmann::json rolloutJson(const Rollout& r);

void registerRolloutCommands(CLI::App& app);
void registerAdaptCommand(CLI::App& app);
void registerProblemCommands(CLI::App& app);
void registerExperimentCommands(CLI::App& app);

}  // namespace imitate::cli
