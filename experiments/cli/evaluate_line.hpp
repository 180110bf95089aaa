// The line protocol of `imitate evaluate`: one JSON request per input line, one JSON answer per
// line out. Shared by the CLI and the fuzzer (fuzz/), so both run the same parser.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

namespace imitate::cli {

/// One input line, read: the parameter vector to evaluate, or the answer to send instead.
struct EvaluateRequest {
  nlohmann::json id;       ///< the request's "id" (null when absent or for a bare array)
  Eigen::VectorXd params;  ///< parameter_count finite numbers (when error is null)
  nlohmann::json error;    ///< {"id", "line", "error"} when the line is not a valid request
};

/// Reads `line` (input line number `seq`): {"id": any, "params": [...]} or a bare array of
/// `components` x `dim` = `parameter_count` finite numbers. Never throws on bad input: a bad
/// line gives an error answer naming the line and what is wrong with it.
EvaluateRequest parseEvaluateLine(const std::string& line, long seq, int parameter_count,
                                  int components, int dim);

/// `text` with every byte that is not part of well-formed UTF-8 written as \xNN, so an error
/// message quoting a bad line is itself valid text.
std::string printableUtf8(const std::string& text);

/// One answer as one line of text. Total: no answer can end the session (a path given on the
/// command line may hold any bytes).
std::string answerText(const nlohmann::json& answer);

}  // namespace imitate::cli
