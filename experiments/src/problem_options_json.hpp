// The problem options as JSON (private to the experiments library): the spec's header record,
// the problem file and the report's provenance read and write them through the one table.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "imitate/experiments/problem_options.hpp"

namespace imitate {

/// {name: value} for every option: numbers as numbers, flags as booleans, choices as strings.
nlohmann::json problemOptionsJson(const ProblemSetup& setup);
/// Sets the options of `obj` (a JSON object) through the table. Unknown keys and bad values
/// throw InputError prefixed by `where`; with `require_all` a missing option does too.
void setProblemOptions(ProblemSetup& setup, const nlohmann::json& obj, const std::string& where,
                       bool require_all);
/// "contact block, dt 0.02 s, ..." in table order, for an options object as written above
/// (keys the table does not know are shown as they are, at the end).
std::string problemOptionsProvenance(const nlohmann::json& obj);

}  // namespace imitate
