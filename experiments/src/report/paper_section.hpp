// The report's "Paper's reference" section: the numbers of the conference paper and of its
// journal version (specs/paper_reference.yaml) beside ours. Internal to the report.
#pragma once

#include <string>
#include <vector>

#include "imitate/experiments/paper_reference.hpp"
#include "results.hpp"

namespace imitate::report {

/// The section's markdown, "## Paper's reference" and its two tables.
std::string paperSection(const Results& r, const PaperReference& paper,
                         const std::vector<int>& ds_ok, const std::vector<int>& ds_fail);

}  // namespace imitate::report
