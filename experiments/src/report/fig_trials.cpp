// Fig. 6, Fig. 8 and the comparison chart of the report: trials to success, on log axes
// (figures.hpp). The counts span 1 (a method that needs one trial) to the cap (10,000 in the
// paper), so a linear axis puts every method but the slowest on its zero line.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "figures.hpp"
#include "format.hpp"
#include "stats.hpp"

namespace imitate::report {

namespace {

// "#1f77b4" as the integer gnuplot's `lc rgb variable` reads.
long rgbValue(const std::string& hex) { return std::strtol(hex.c_str() + 1, nullptr, 16); }

}  // namespace

std::vector<MethodStyle> groupStyles(const Results& r) {
  std::vector<std::string> names;
  for (const auto& g : r.groups) names.push_back(g.name);
  return methodStyles(names);
}

// Fig. 6: mean and std of trials to success per start, one series per learning method.
Figure figTrialsPerStart(const FigureInputs& in) {
  const FigureMaker& fm = in.maker;
  const Results& r = in.results;
  Figure f{"fig6_trials_per_start", "", false, ""};
  const auto methods = learningGroups(r);
  if (methods.empty()) {
    f.skipped = "no learning method in the results";
    return f;
  }
  // Columns per method: mean, the error bar's ends (mean - std clipped at 1 trial, which a log
  // axis can show, and mean + std), successes, cells.
  std::ostringstream d;
  d << "# start";
  for (const Group* g : methods)
    d << " | " << g->label << ": mean max(1,mean-std) mean+std successes cells";
  d << "\n";
  for (int s : r.starts) {
    d << s;
    for (const Group* g : methods) {
      const GroupStats st = computeStats(g->label, s, cellsAt(*g, s));
      d << ' ' << dat(st.trials_mean) << ' ' << dat(std::max(1.0, st.trials_mean - st.trials_std))
        << ' ' << dat(st.trials_mean + st.trials_std) << ' ' << st.successes << ' ' << st.cells;
    }
    d << '\n';
  }
  fm.writeFile(f.name + ".dat", d.str());
  std::ostringstream g;
  g << fm.preamble(f.name, 1000, 650);
  g << "set title 'Trials to success per start (mean ± std over the successful runs)'\n"
    << "set xlabel 'start position (1 = lowest)'\n"
    << "set ylabel 'trials to the first success (log scale)'\n"
    << "set xrange [" << r.starts.front() - 0.7 << ":" << r.starts.back() + 0.7 << "]\n"
    << "set xtics 1\nset logscale y\nset yrange [0.7:*]\nset grid ytics mytics\n"
    << "set key outside right top vertical font 'Sans,9'\n";
  int obj = 1;
  for (int s : in.ds_ok)
    g << "set object " << obj++ << " rect from " << s - 0.5 << ", graph 0 to " << s + 0.5
      << ", graph 1 fc rgb '#e8e8e8' fs solid noborder behind\n";
  std::string none;
  std::vector<size_t> shown;
  for (size_t i = 0; i < methods.size(); ++i) {
    if (std::any_of(methods[i]->cells.begin(), methods[i]->cells.end(),
                    [](const Cell* c) { return c->success; }))
      shown.push_back(i);
    else
      none += (none.empty() ? "" : ", ") + methods[i]->label;
  }
  if (!none.empty())
    g << "set label 2 " << gpString("no successful run: " + none)
      << " at graph 0.02, graph 0.96 font 'Sans,9'\n";
  if (shown.empty()) {
    f.skipped = "no learning method has a successful run";
    return f;
  }
  // The methods side by side within ±0.4 of their start, so starts do not overlap.
  const double m = static_cast<double>(methods.size());
  const double spacing = std::min(0.18, 0.8 / std::max(1.0, m));
  g << "plot ";
  for (size_t i : shown) {
    const MethodStyle& st = in.style(*methods[i]);
    const double off = (static_cast<double>(i) - (m - 1) / 2) * spacing;
    const size_t c = 2 + 5 * i;
    g << (i != shown.front() ? ", \\\n     " : "") << "'" << f.name << ".dat' u ($1+(" << off
      << ")):" << c << ":" << c + 1 << ":" << c + 2 << " w yerrorbars pt " << st.point_type
      << " ps 1.2 lw 1.5 lc rgb '" << st.color << "' title " << gpString(methods[i]->label);
  }
  if (!in.ds_ok.empty())
    g << ", \\\n     keyentry w boxes fs solid fc rgb '#e8e8e8' title 'the DS alone succeeds'";
  g << "\n";
  f.rendered = fm.render(f.name, g.str());
  f.caption =
      "Mirrors the paper's Fig. 6: mean and standard deviation of the trials to the first success "
      "at each start on a log axis (over the successful runs; failed runs only lower the success "
      "counts of the table; a bar's lower end is clipped at 1 trial), one series per learning "
      "method; shaded starts are those from which the DS alone succeeds.";
  return f;
}

// Fig. 8: histograms of the trials to success at six starts on a log axis (logarithmic bins
// from 1 trial to the cap), failures as a bar beyond the cap.
Figure figHistograms(const FigureInputs& in) {
  const FigureMaker& fm = in.maker;
  const Results& r = in.results;
  Figure f{"fig8_histograms", "", false, ""};
  const Group* nac = mainLearner(r);
  if (!nac) {
    f.skipped = "no learning method in the results";
    return f;
  }
  std::vector<int> starts;
  for (int s : in.six)
    if (!cellsAt(*nac, s).empty()) starts.push_back(s);
  if (starts.empty()) {
    f.skipped = "no " + nac->label + " cells at the chosen starts";
    return f;
  }
  const double cap = r.cap > 0 ? r.cap : 1.0;
  const int bins = 20;
  // Bin k holds [edge(k), edge(k+1)); the edges run from 1 to the cap (at least 10).
  const double top = std::max(cap, 10.0);
  auto edge = [&](double k) { return std::pow(top, k / bins); };
  // The failures: one bin's width, a bin beyond the cap's bin.
  const double fail_lo = edge(bins + 1), fail_hi = edge(bins + 2);
  std::ostringstream d;
  d << "# per start two index blocks: the histogram (bin from, bin to, count; " << bins
    << " logarithmic bins from 1 to " << dat(top) << " trials) and the failures (a bin beyond "
    << "the cap)\n";
  std::vector<std::string> titles;
  std::vector<int> failures;
  int most = 1;
  for (int s : starts) {
    std::vector<int> count(bins, 0);
    int fails = 0;
    const auto cs = cellsAt(*nac, s);
    for (const Cell* c : cs) {
      if (!c->success) {
        ++fails;
        continue;
      }
      const double t = std::max(1.0, c->trialsToSuccess());
      const int b =
          std::clamp(static_cast<int>(std::floor(bins * std::log(t) / std::log(top))), 0, bins - 1);
      most = std::max(most, ++count[static_cast<size_t>(b)]);
    }
    most = std::max(most, fails);
    failures.push_back(fails);
    d << "# start " << s << "\n";
    for (int b = 0; b < bins; ++b)
      d << dat(edge(b)) << ' ' << dat(edge(b + 1)) << ' ' << count[static_cast<size_t>(b)] << '\n';
    d << "\n\n" << dat(fail_lo) << ' ' << dat(fail_hi) << ' ' << fails << "\n\n\n";
    titles.push_back("start " + std::to_string(s) + ": " +
                     std::to_string(cs.size() - static_cast<size_t>(fails)) + "/" +
                     std::to_string(cs.size()) + " succeeded");
  }
  fm.writeFile(f.name + ".dat", d.str());
  const MethodStyle& style = in.style(*nac);
  const int cols = starts.size() > 3 ? 3 : static_cast<int>(starts.size());
  const int rws = (static_cast<int>(starts.size()) + cols - 1) / cols;
  std::ostringstream g;
  g << fm.preamble(f.name, 420 * cols + 40, 340 * rws + 80);
  g << "set multiplot layout " << rws << "," << cols << " title "
    << gpString("Trials to success, " + nac->label + " (cap " + thousands(cap) +
                "; red: failed within the cap)")
    << " font 'Sans,13'\n"
    << "set style fill solid 0.7 border lc rgb '#333333'\n"
    << "set logscale x\nset xrange [1:" << dat(edge(bins + 3)) << "]\nset yrange [0:" << most + 0.9
    << "]\nset grid ytics\n"
    << "set xtics font 'Sans,9'\n"
    << "set arrow 1 from " << dat(cap) << ", graph 0 to " << dat(cap)
    << ", graph 1 nohead dt 2 lc rgb '#999999'\n"
    << "set xlabel 'trials to the first success (log scale)' font 'Sans,9'\nset ylabel 'runs'\n"
    << "set ytics " << std::max(1, (most + 7) / 8) << "\nunset key\n";
  // boxxyerror draws each bin between its edges, which `boxes` cannot do on a log axis.
  for (size_t k = 0; k < starts.size(); ++k) {
    g << "set title " << gpString(titles[k]) << " font 'Sans,10'\n"
      << "plot '" << f.name << ".dat' index " << 2 * k
      << " u (sqrt($1*$2)):($3/2):1:2:(0):3 w boxxyerror lc rgb '" << style.color << "', \\\n"
      << "     '' index " << 2 * k + 1
      << " u (sqrt($1*$2)):($3/2):1:2:(0):3 w boxxyerror lc rgb '#d62728'";
    if (failures[k] > 0)
      g << ", \\\n     '' index " << 2 * k + 1
        << " u (sqrt($1*$2)):3:('failed') w labels offset 0,0.6 font 'Sans,8' tc rgb '#d62728'";
    g << "\n";
  }
  g << "unset multiplot\n";
  f.rendered = fm.render(f.name, g.str());
  f.caption = "Mirrors the paper's Fig. 8: histograms of the trials to the first success of " +
              nac->label + " at the starts " + ranges(starts) + " on a log axis (" +
              std::to_string(bins) + " logarithmic bins from 1 to " + thousands(top) +
              " trials); the red bar at the right counts the runs that failed within the cap.";
  return f;
}

// One chart across methods: success rate (top) and median trials / rollouts to success
// (bottom), one colour per method, the labels rotated so the chart stays narrow.
Figure figComparison(const FigureInputs& in) {
  const FigureMaker& fm = in.maker;
  const Results& r = in.results;
  Figure f{"fig_comparison", "", false, ""};
  // "Hard" starts: those where the DS alone fails (all starts when there is no ds-only).
  const bool split = findGroup(r, kReference) && !in.ds_fail.empty();
  std::ostringstream d;
  d << "# index label color success_rate_all_percent success_rate_hard_percent "
       "trials_median_hard rollouts_median_hard\n"
    << "# hard: "
    << (split ? "the starts where the DS alone fails: " + ranges(in.ds_fail)
              : std::string("all starts"))
    << "\n";
  bool any_median = false;
  for (size_t i = 0; i < r.groups.size(); ++i) {
    const GroupStats all = statsOver(r.groups[i], {});
    const GroupStats hard = split ? statsOver(r.groups[i], in.ds_fail) : all;
    any_median = any_median || std::isfinite(hard.trials_median);
    d << i << " \"" << r.groups[i].label << "\" " << rgbValue(in.styles[i].color) << ' '
      << dat(100.0 * all.success_rate) << ' ' << dat(100.0 * hard.success_rate) << ' '
      << dat(hard.trials_median) << ' ' << dat(hard.rollouts_median) << '\n';
  }
  fm.writeFile(f.name + ".dat", d.str());
  const std::string hard_text = split ? "where the DS alone fails" : "all starts";
  const int n = static_cast<int>(r.groups.size());
  const int w = std::clamp(300 + 70 * n, 900, 1600);
  std::ostringstream g;
  g << fm.preamble(f.name, w, 1000);
  g << "set multiplot layout 2,1 title 'Methods compared' font 'Sans,13'\n"
    << "set border lc rgb '#333333'\nset grid ytics\nset key above horizontal font 'Sans,9'\n"
    << "set xrange [-0.6:" << static_cast<double>(n) - 0.4 << "]\n"
    << "set xtics rotate by 40 right font 'Sans,9' nomirror\nset bmargin 9\n"
    << "set title 'success rate'\nset ylabel 'success rate [%]'\nset yrange [0:115]\n"
    << "set ytics 0, 20, 100\n";
  const std::string bars = ".dat' u ($1-0.19):";
  if (split) {
    g << "set boxwidth 0.36\n"
      << "plot '" << f.name << bars << "4:(0.36):3:xtic(2) w boxes lc rgb variable fs solid 0.85 "
      << "notitle, \\\n"
      << "     '' u ($1+0.19):5:(0.36):3 w boxes lc rgb variable fs pattern 4 notitle, \\\n"
      << "     '' u ($1-0.19):4:(sprintf('%.0f%%', $4)) w labels offset 0,0.7 font 'Sans,8' "
         "notitle, \\\n"
      << "     '' u ($1+0.19):5:(sprintf('%.0f%%', $5)) w labels offset 0,0.7 font 'Sans,8' "
         "notitle, \\\n"
      << "     keyentry w boxes lc rgb '#666666' fs solid 0.85 title 'all starts', \\\n"
      << "     keyentry w boxes lc rgb '#666666' fs pattern 4 title " << gpString(hard_text)
      << "\n";
  } else {
    g << "set boxwidth 0.6\n"
      << "plot '" << f.name << ".dat' u 1:4:(0.6):3:xtic(2) w boxes lc rgb variable fs solid 0.85 "
      << "notitle, \\\n"
      << "     '' u 1:4:(sprintf('%.0f%%', $4)) w labels offset 0,0.7 font 'Sans,9' notitle\n";
  }
  g << "set title "
    << gpString("to the first success, " + hard_text + " (median over the successful runs)")
    << " font 'Sans,10'\nset ylabel 'count (log scale)'\nset ytics autofreq\nset logscale y\n"
    << "set boxwidth 0.36\n";
  if (any_median) {
    g << "set yrange [0.8:*]\n"
      << "plot '" << f.name << bars << "6:(0.36):3:xtic(2) w boxes lc rgb variable fs solid 0.85 "
      << "notitle, \\\n"
      << "     '' u ($1+0.19):7:(0.36):3 w boxes lc rgb variable fs pattern 4 notitle, \\\n"
      << "     keyentry w boxes lc rgb '#666666' fs solid 0.85 title 'trials', \\\n"
      << "     keyentry w boxes lc rgb '#666666' fs pattern 4 title 'rollouts'\n";
  } else {
    g << "set yrange [1:10]\nset label 1 'no successful run' at graph 0.5, graph 0.5 center\n"
      << "plot '" << f.name << ".dat' u 1:(1):xtic(2) w points pt 0 lc rgb 'white' notitle\n";
  }
  g << "unset multiplot\n";
  f.rendered = fm.render(f.name, g.str());
  f.caption =
      "Across methods (no paper counterpart), each in its own colour: top, the success rate" +
      std::string(split ? " over all starts (solid) and over the starts where the DS alone "
                          "fails (hatched)"
                        : "") +
      "; bottom, the median trials (solid) and rollouts (hatched) to the first success over "
      "the successful runs" +
      (split ? " at the starts where the DS alone fails" : "") + " (log scale).";
  return f;
}

}  // namespace imitate::report
