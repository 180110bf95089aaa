// The report's figures, each mirroring one of the paper's (Figs. 3, 5-8) or comparing the
// methods; each writes its data and gnuplot script under DIR/figures and renders them (see
// gnuplot.hpp). Trials are on log axes; every method keeps its MethodStyle (plot_style.hpp) in
// every figure. Internal to the report.
#pragma once

#include <string>
#include <vector>

#include "gnuplot.hpp"
#include "imitate/experiments/plot_style.hpp"
#include "results.hpp"
#include "scene_draw.hpp"

namespace imitate::report {

struct FigureInputs {
  const FigureMaker& maker;
  const Results& results;
  const SceneDraw& scene;
  std::vector<MethodStyle> styles;  ///< one per results.groups entry
  std::vector<int> ds_ok, ds_fail;  ///< starts where the DS alone succeeds / fails
  std::vector<int> six;             ///< the starts of Figs. 7 and 8

  const MethodStyle& style(const Group& g) const {
    return styles[static_cast<size_t>(&g - results.groups.data())];
  }
};

/// The styles of r's groups (plot_style.hpp), by group name in group order.
std::vector<MethodStyle> groupStyles(const Results& r);

/// Fig. 3: the demonstrations' velocities and the GMR profile (DIR/demos.csv, DIR/profile.csv).
Figure figProfile(const FigureMaker& fm, const std::string& dir);
/// Fig. 5: the hand paths of the DS alone and of one adapted run, and that run's reward.
Figure figPaths(const FigureInputs& in);
/// Fig. 6: trials to success per start, one series per learning method.
Figure figTrialsPerStart(const FigureInputs& in);
/// Fig. 7: hand paths from six starts.
Figure figTrajectories(const FigureInputs& in);
/// Fig. 8: histograms of the trials to success at six starts.
Figure figHistograms(const FigureInputs& in);
/// Across methods: success rates and median trials / rollouts to success.
Figure figComparison(const FigureInputs& in);

}  // namespace imitate::report
