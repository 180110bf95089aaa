// Statistics of groups of cells, and the questions the report asks of the results (where the
// DS alone succeeds, which starts are hardest). Internal to the report.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "imitate/experiments/report.hpp"
#include "results.hpp"

namespace imitate::report {

/// Trials to success with every failed cell counted as the trial cap (the paper's statistic).
struct Capped {
  double median = kNaN, mean = kNaN, std = kNaN;
};

GroupStats computeStats(const std::string& label, int start, const std::vector<const Cell*>& cells);
/// NaN for the reference (one rollout, not a search under the cap) and for no cells.
Capped cappedStats(const std::vector<const Cell*>& cells, double cap);
/// The cells of g at one start.
std::vector<const Cell*> cellsAt(const Group& g, int start);
/// The statistics of g over the given starts (all starts when empty).
GroupStats statsOver(const Group& g, const std::vector<int>& starts);

/// The first group named `name`, or null.
const Group* findGroup(const Results& r, const std::string& name);
/// Every group but the reference.
std::vector<const Group*> learningGroups(const Results& r);
/// The group named "nac", else the first learning group, else null.
const Group* mainLearner(const Results& r);
/// The cell of g at `start` with a stored hand path, run 1 preferred; null if none.
const Cell* pathCell(const Group& g, int start);

/// Starts from which the reference succeeds in every one of its cells there.
std::vector<int> dsSuccessStarts(const Results& r, const Group* ref);
/// Starts from which the reference fails in at least one cell.
std::vector<int> dsFailStarts(const Results& r, const Group* ref);
/// Six starts for Figs. 7 and 8: the paper-like 1, 5, 9, 13, 16, 20 when all are there, else
/// six spread evenly over the starts present.
std::vector<int> chosenStarts(const std::vector<int>& starts);

/// "lower", "middle" or "upper" third of `starts` ("" for fewer than 3 starts).
std::string startRegion(int start, const std::vector<int>& starts);
/// The distinct regions of `some`, comma-separated.
std::string regions(const std::vector<int>& some, const std::vector<int>& starts);

/// How hard each start is for one method: the starts where every run failed, and the others
/// ranked by the mean trials with failures at the cap (hardest first).
struct Hardness {
  std::vector<int> all_failed;
  std::vector<std::pair<GroupStats, double>> ranked;  // stats, capped mean
};
Hardness hardness(const Results& r, const Group& g);

}  // namespace imitate::report
