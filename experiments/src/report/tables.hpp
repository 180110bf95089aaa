// The report's tables: the per-method and per-start statistics as markdown, summary.csv and
// summary.json. Internal to the report.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "results.hpp"
#include "stats.hpp"

namespace imitate::report {

/// Every group's statistics over all its cells, and per start, each with its capped statistics.
struct Summary {
  std::vector<GroupStats> methods, per_start;
  std::vector<Capped> capped_methods, capped_starts;
};
Summary summarize(const Results& r);

/// The per-method markdown table.
std::string methodTable(const Summary& s, double cap);
/// The per-start markdown table (the paper's Fig. 6 as numbers).
std::string perStartTable(const Results& r);

void writeSummaryCsv(const std::filesystem::path& path, const Summary& s);
void writeSummaryJson(const std::filesystem::path& path, const Results& r, const Summary& s);

}  // namespace imitate::report
