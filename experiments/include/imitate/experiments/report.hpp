// The report of an experiment directory: summary.csv, summary.json, report.md with the tables,
// and figures made with gnuplot (PNG and SVG) when gnuplot is installed.
#pragma once

#include <string>
#include <vector>

namespace imitate {

/// Statistics of one group of cells (one method, or one method at one start).
struct GroupStats {
  std::string method;
  int start = 0;  ///< 0: all starts
  long cells = 0;
  long successes = 0;
  double success_rate = 0.0;  ///< successes / cells
  // Over the successful cells: trials (or rollouts) to the first success.
  double trials_median = 0.0, trials_mean = 0.0, trials_std = 0.0, trials_p90 = 0.0;
  double rollouts_median = 0.0, rollouts_mean = 0.0;
  double wall_median_s = 0.0, wall_mean_s = 0.0;  ///< over all cells
  double reward_median = 0.0;     ///< final reward, over the successful cells (NaN if none)
  double clearance_median = 0.0;  ///< minimum clearance [m], over the successful cells
};

struct ReportOutcome {
  std::string report_path;            ///< DIR/report.md
  std::string method_table;           ///< the per-method markdown table
  std::vector<GroupStats> methods;    ///< per method
  std::vector<GroupStats> per_start;  ///< per method and start
  bool figures = false;               ///< gnuplot ran
};

/// Median, mean, sample std (n - 1) and the 90th percentile (linear interpolation between
/// order statistics, as numpy's default) of v; zeros when v is empty.
void describe(std::vector<double> v, double& median, double& mean, double& std, double& p90);

/// Reads DIR/results.jsonl (a torn last line is ignored) and writes the report files under DIR.
/// Throws InputError when DIR has no results.
ReportOutcome writeReport(const std::string& dir);

}  // namespace imitate
