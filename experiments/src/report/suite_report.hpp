// The report of a benchmark suite's results (suite.hpp). Internal to the report.
#pragma once

#include <string>

#include "imitate/experiments/report.hpp"
#include "results.hpp"

namespace imitate::report {

/// Whether the results' header names a suite spec.
bool isSuiteResults(const Results& r);
/// Writes DIR/report.md, summary.csv, summary.json, cells.csv and the figures of a suite run.
ReportOutcome writeSuiteReport(const std::string& dir, const Results& r);

}  // namespace imitate::report
