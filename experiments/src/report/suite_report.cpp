// The report of a benchmark suite's results (suite.hpp): per family and arm, per method, the
// success rate, trials to success as percentiles (over the successes, and with every failure
// counted as the cap), wall time, imitation fidelity, clearance and hand path length; how far
// the suite discriminates between the main methods; an overall ranking; figures per family; and
// the per-cell records as CSV. Internal to the report (suite_report.hpp).
#include "suite_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "figures.hpp"
#include "format.hpp"
#include "gnuplot.hpp"
#include "imitate/experiments/plot_style.hpp"

namespace imitate::report {

namespace fs = std::filesystem;

namespace {

// The methods the issue compares for discrimination.
const std::vector<std::string>& focusMethods() {
  static const std::vector<std::string> m = {"nac",   "cmaes",   "pibb", "nlopt:LN_COBYLA",
                                             "ipopt", "ompl+nac"};
  return m;
}

// Linear interpolation between order statistics (numpy's default); NaN for no values.
double percentile(std::vector<double> v, double p) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const double pos = p / 100.0 * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

struct Row {
  std::string method;
  long cells = 0, successes = 0;
  double success_rate = kNaN;
  double t50 = kNaN, t90 = kNaN, t98 = kNaN;  // trials to success, successes only
  double c50 = kNaN, c90 = kNaN, c98 = kNaN;  // failures at the cap
  double w50 = kNaN, w98 = kNaN;              // wall time [s], all cells
  double fidelity = kNaN, deviation = kNaN, clearance = kNaN, path_length = kNaN;  // medians
};

Row rowOf(const std::string& method, const std::vector<const Cell*>& cells, double cap) {
  Row r;
  r.method = method;
  r.cells = static_cast<long>(cells.size());
  std::vector<double> t, capped, wall, fid, dev, clr, len;
  for (const Cell* c : cells) {
    wall.push_back(c->wall);
    capped.push_back(c->success ? static_cast<double>(c->first_success_trial) : cap);
    if (!c->success) continue;
    ++r.successes;
    t.push_back(static_cast<double>(c->first_success_trial));
    if (std::isfinite(c->fidelity)) fid.push_back(c->fidelity);
    if (std::isfinite(c->deviation)) dev.push_back(c->deviation);
    if (std::isfinite(c->clearance)) clr.push_back(c->clearance);
    if (std::isfinite(c->path_length)) len.push_back(c->path_length);
  }
  if (r.cells) r.success_rate = static_cast<double>(r.successes) / static_cast<double>(r.cells);
  r.t50 = percentile(t, 50);
  r.t90 = percentile(t, 90);
  r.t98 = percentile(t, 98);
  r.c50 = percentile(capped, 50);
  r.c90 = percentile(capped, 90);
  r.c98 = percentile(capped, 98);
  r.w50 = percentile(wall, 50);
  r.w98 = percentile(wall, 98);
  r.fidelity = percentile(fid, 50);
  r.deviation = percentile(dev, 50);
  r.clearance = percentile(clr, 50);
  r.path_length = percentile(len, 50);
  return r;
}

struct Block {
  std::string family, arm;
  std::vector<Row> rows;  // in method order
  const Row* find(const std::string& m) const {
    for (const Row& r : rows)
      if (r.method == m) return &r;
    return nullptr;
  }
};

// Better first: higher success rate, then fewer capped median trials, then fewer p90.
bool better(const Row& a, const Row& b) {
  if (a.success_rate != b.success_rate) return a.success_rate > b.success_rate;
  if (a.c50 != b.c50) return a.c50 < b.c50;
  return a.c90 < b.c90;
}

// Trial counts: "2,000" rather than "2e+03"; three significant digits below 100.
std::string trialsText(double v) { return std::isnan(v) || v < 100 ? sig(v, 3) : thousands(v); }

std::string pct(double v) { return std::isnan(v) ? "–" : fmt(100.0 * v, 0) + "%"; }

std::string methodTableOf(const Block& b) {
  std::ostringstream md;
  md << "| method | success | trials p50 / p90 / p98 | capped p50 / p90 / p98 | wall p50 / p98 [s] "
        "| fidelity [rad/s] | deviation | clearance [mm] | hand path [m] |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : b.rows) {
    md << "| `" << mdEscape(r.method) << "` | " << r.successes << "/" << r.cells << " ("
       << pct(r.success_rate) << ") | " << trialsText(r.t50) << " / " << trialsText(r.t90) << " / "
       << trialsText(r.t98) << " | " << trialsText(r.c50) << " / " << trialsText(r.c90) << " / "
       << trialsText(r.c98) << " | " << sig(r.w50, 2) << " / " << sig(r.w98, 2) << " | "
       << fmt(r.fidelity, 3) << " | " << fmt(r.deviation, 2) << " | " << fmt(1000 * r.clearance, 1)
       << " | " << fmt(r.path_length, 3) << " |\n";
  }
  return md.str();
}

// "#1f77b4" -> "#1f77b4" as gnuplot wants it.
std::string gpColor(const MethodStyle& s) { return "'" + s.color + "'"; }

Figure figSuccess(const FigureMaker& fm, const std::string& family,
                  const std::vector<const Block*>& blocks,
                  const std::vector<std::string>& methods) {
  Figure f{"suite_" + family + "_success", "", false, ""};
  std::ostringstream d;
  d << "# method";
  for (const Block* b : blocks) d << " " << b->arm;
  d << "\n";
  for (const auto& m : methods) {
    d << '"' << m << '"';
    for (const Block* b : blocks) {
      const Row* r = b->find(m);
      d << ' ' << dat(r ? 100.0 * r->success_rate : kNaN);
    }
    d << '\n';
  }
  fm.writeFile(f.name + ".dat", d.str());
  std::ostringstream g;
  g << fm.preamble(f.name, 1100, 520) << "set title "
    << gpString("Family '" + family + "': success rate per method") << "\n"
    << "set ylabel 'success [%]'\nset yrange [0:105]\nset grid ytics\n"
    << "set style data histograms\nset style histogram clustered gap 1\n"
    << "set style fill solid 0.85 border -1\nset boxwidth 0.9\n"
    << "set xtics rotate by -40 font 'Sans,9' nomirror\nset key top right\n";
  const char* colors[] = {"#4c72b0", "#dd8452", "#55a868", "#c44e52"};
  g << "plot ";
  for (size_t i = 0; i < blocks.size(); ++i)
    g << (i ? ", " : "") << "'" << f.name << ".dat' u " << i + 2 << (i ? "" : ":xtic(1)")
      << " lc rgb '" << colors[i % 4] << "' title " << gpString(blocks[i]->arm);
  g << "\n";
  f.rendered = fm.render(f.name, g.str());
  f.caption = "Family '" + family + "': the share of instances each method solved within the " +
              "cap, one bar per arm.";
  return f;
}

Figure figTrials(const FigureMaker& fm, const std::string& family,
                 const std::vector<const Block*>& blocks, const std::vector<std::string>& methods,
                 const std::map<std::string, std::vector<const Cell*>>& cells, double cap,
                 const std::vector<MethodStyle>& styles) {
  Figure f{"suite_" + family + "_trials", "", false, ""};
  // One data block per (arm, method): the capped trials of its cells.
  std::ostringstream d;
  int block = 0;
  std::ostringstream plot;
  const double n = static_cast<double>(blocks.size());
  for (size_t a = 0; a < blocks.size(); ++a) {
    for (size_t m = 0; m < methods.size(); ++m) {
      const auto it = cells.find(family + "|" + blocks[a]->arm + "|" + methods[m]);
      if (it == cells.end() || it->second.empty()) continue;
      d << "# " << blocks[a]->arm << " " << methods[m] << "\n";
      for (const Cell* c : it->second)
        d << dat(c->success ? static_cast<double>(c->first_success_trial) : cap) << "\n";
      d << "\n\n";
      const double x = static_cast<double>(m) + (static_cast<double>(a) - (n - 1) / 2) * 0.38;
      plot << (block ? ", \\\n     " : "") << "'" << f.name << ".dat' index " << block << " u ("
           << x << "):1 w boxplot lc rgb " << gpColor(styles[m]) << " fs "
           << (a == 0 ? "solid 0.5" : "pattern 4") << " notitle";
      ++block;
    }
  }
  if (block == 0) {
    f.skipped = "no cells";
    return f;
  }
  fm.writeFile(f.name + ".dat", d.str());
  std::ostringstream g;
  g << fm.preamble(f.name, 1100, 560) << "set title "
    << gpString("Family '" + family + "': trials to success, failures at the cap (" +
                thousands(cap) + "); per method, " +
                (blocks.size() > 1 ? "left box " + blocks[0]->arm + " (solid), right box " +
                                         blocks[1]->arm + " (hatched)"
                                   : blocks[0]->arm))
    << "\nset ylabel 'trials (log scale)'\nset logscale y\nset yrange [0.7:" << cap * 1.6
    << "]\nset grid ytics\nset style boxplot outliers pointtype 7\nset pointsize 0.4\n"
    << "set boxwidth 0.32\nset xrange [-0.7:" << static_cast<double>(methods.size()) - 0.3
    << "]\nset xtics rotate by -40 font 'Sans,9' nomirror (";
  for (size_t m = 0; m < methods.size(); ++m)
    g << (m ? ", " : "") << gpString(methods[m]) << " " << m;
  g << ")\nplot " << plot.str() << "\n";
  f.rendered = fm.render(f.name, g.str());
  f.caption = "Family '" + family +
              "': box plots of the trials to the first success on a log axis, every failed "
              "instance counted as the cap (the top line).";
  return f;
}

Figure figFidelity(const FigureMaker& fm, const std::string& family,
                   const std::vector<const Block*>& blocks, const std::vector<std::string>& methods,
                   const std::map<std::string, std::vector<const Cell*>>& cells,
                   const std::vector<MethodStyle>& styles) {
  Figure f{"suite_" + family + "_fidelity", "", false, ""};
  std::ostringstream d, plot;
  int block = 0;
  for (size_t a = 0; a < blocks.size(); ++a) {
    for (size_t m = 0; m < methods.size(); ++m) {
      const auto it = cells.find(family + "|" + blocks[a]->arm + "|" + methods[m]);
      if (it == cells.end()) continue;
      std::ostringstream rows;
      int count = 0;
      for (const Cell* c : it->second) {
        if (!c->success || !std::isfinite(c->fidelity)) continue;
        rows << std::max<long>(1, c->first_success_trial) << ' ' << dat(c->fidelity) << '\n';
        ++count;
      }
      if (!count) continue;
      d << "# " << blocks[a]->arm << " " << methods[m] << "\n" << rows.str() << "\n\n";
      plot << (block ? ", \\\n     " : "") << "'" << f.name << ".dat' index " << block
           << " u 1:2 w p pt " << (a == 0 ? styles[m].point_type : 6) << " ps 0.9 lc rgb "
           << gpColor(styles[m]) << " title "
           << gpString(methods[m] + (blocks.size() > 1 ? " (" + blocks[a]->arm + ")" : ""));
      ++block;
    }
  }
  if (block == 0) {
    f.skipped = "no successful cell";
    return f;
  }
  fm.writeFile(f.name + ".dat", d.str());
  std::ostringstream g;
  g << fm.preamble(f.name, 1100, 620) << "set title "
    << gpString("Family '" + family + "': imitation fidelity against trials (successful cells)")
    << "\nset xlabel 'trials to success (log scale)'\nset logscale x\n"
    << "set ylabel 'RMS executed - demonstrated velocity [rad/s]'\nset grid\n"
    << "set key outside right top vertical font 'Sans,8'\nplot " << plot.str() << "\n";
  f.rendered = fm.render(f.name, g.str());
  f.caption = "Family '" + family +
              "': each successful cell's trials to success against the RMS deviation of its "
              "executed joint velocities from the demonstrated ones (lower is more faithful).";
  return f;
}

}  // namespace

bool isSuiteResults(const Results& r) {
  return r.header.contains("spec") && r.header["spec"].is_object() &&
         r.header["spec"].contains("suite");
}

ReportOutcome writeSuiteReport(const std::string& dir, const Results& r) {
  ReportOutcome out;
  const fs::path root(dir);
  out.report_path = (root / "report.md").string();
  const json spec = r.header.value("spec", json::object());
  const double cap = r.cap;

  // Methods in the spec's order, then any other; families and arms in the order of the spec.
  std::vector<std::string> methods;
  if (spec.contains("methods") && spec["methods"].is_array())
    for (const auto& m : spec["methods"]) methods.push_back(text(m, "name"));
  for (const Cell& c : r.cells)
    if (std::find(methods.begin(), methods.end(), c.method) == methods.end())
      methods.push_back(c.method);
  std::vector<std::string> families, arms;
  if (spec["suite"].contains("families"))
    for (const auto& f : spec["suite"]["families"]) families.push_back(text(f, "name"));
  if (spec["suite"].contains("arms"))
    for (const auto& a : spec["suite"]["arms"]) arms.push_back(a.get<std::string>());
  std::map<std::string, std::vector<const Cell*>> cells;  // "family|arm|method"
  for (const Cell& c : r.cells) {
    if (std::find(families.begin(), families.end(), c.family) == families.end())
      families.push_back(c.family);
    if (std::find(arms.begin(), arms.end(), c.arm) == arms.end()) arms.push_back(c.arm);
    cells[c.family + "|" + c.arm + "|" + c.method].push_back(&c);
  }
  std::vector<Block> blocks;
  for (const auto& f : families)
    for (const auto& a : arms) {
      Block b{f, a, {}};
      for (const auto& m : methods) {
        const auto it = cells.find(f + "|" + a + "|" + m);
        if (it != cells.end()) b.rows.push_back(rowOf(m, it->second, cap));
      }
      if (!b.rows.empty()) blocks.push_back(std::move(b));
    }

  // The instances' generation figures (DIR/instances/stats.json, when the run generated them).
  json gen = json::object();
  {
    std::ifstream in(root / "instances" / "stats.json");
    if (in) {
      try {
        in >> gen;
      } catch (const std::exception&) {
        gen = json::object();
      }
    }
  }
  std::map<std::string, json> gen_by;
  if (gen.contains("families") && gen["families"].is_array())
    for (const auto& g : gen["families"]) gen_by[text(g, "family") + "|" + text(g, "arm")] = g;

  // summary.csv (per family, arm and method) and cells.csv (per cell).
  {
    std::ostringstream csv;
    csv << "family,arm,method,cells,successes,success_rate,trials_p50,trials_p90,trials_p98,"
           "capped_p50,capped_p90,capped_p98,wall_p50_s,wall_p98_s,fidelity_rms_median,"
           "deviation_median,min_clearance_median_m,hand_path_length_median_m\n";
    for (const Block& b : blocks)
      for (const Row& w : b.rows)
        csv << csvField(b.family) << ',' << csvField(b.arm) << ',' << csvField(w.method) << ','
            << w.cells << ',' << w.successes << ',' << num(w.success_rate) << ',' << num(w.t50)
            << ',' << num(w.t90) << ',' << num(w.t98) << ',' << num(w.c50) << ',' << num(w.c90)
            << ',' << num(w.c98) << ',' << num(w.w50) << ',' << num(w.w98) << ',' << num(w.fidelity)
            << ',' << num(w.deviation) << ',' << num(w.clearance) << ',' << num(w.path_length)
            << '\n';
    writeText(root / "summary.csv", csv.str());
    std::ostringstream cc;
    cc << "family,arm,instance,method,run,status,success,trials,capped_trials,rollouts,wall_time_s,"
          "fidelity_rms,deviation,min_clearance_m,hand_path_length_m,final_distance\n";
    for (const Cell& c : r.cells)
      cc << csvField(c.family) << ',' << csvField(c.arm) << ',' << csvField(c.instance) << ','
         << csvField(c.method) << ',' << c.run << ',' << csvField(c.status) << ','
         << (c.success ? 1 : 0) << ',' << (c.success ? c.first_success_trial : -1) << ','
         << (c.success ? static_cast<double>(c.first_success_trial) : cap) << ',' << c.rollouts
         << ',' << num(c.wall) << ',' << num(c.fidelity) << ',' << num(c.deviation) << ','
         << num(c.clearance) << ',' << num(c.path_length) << ',' << num(c.final_distance) << '\n';
    writeText(root / "cells.csv", cc.str());
  }

  // Discrimination among the focus methods, and the ranking.
  std::ostringstream disc;
  disc << "| family | arm | best (capped p50) | worst (capped p50) | trial ratio | success: best / "
          "worst | success gap | discriminates |\n|---|---|---|---|---|---|---|---|\n";
  int discriminating = 0;
  std::map<std::string, int> best_count;
  std::map<std::string, std::vector<double>> ranks;
  json jblocks = json::array();
  for (const Block& b : blocks) {
    std::vector<const Row*> focus;
    for (const auto& m : focusMethods())
      if (const Row* w = b.find(m)) focus.push_back(w);
    if (focus.size() >= 2) {
      const Row* best = *std::min_element(
          focus.begin(), focus.end(), [](const Row* x, const Row* y) { return better(*x, *y); });
      const Row* worst = *std::max_element(
          focus.begin(), focus.end(), [](const Row* x, const Row* y) { return better(*x, *y); });
      double hi = 0, lo = 1;
      for (const Row* w : focus) {
        hi = std::max(hi, w->success_rate);
        lo = std::min(lo, w->success_rate);
      }
      double cmin = focus[0]->c50, cmax = focus[0]->c50;
      for (const Row* w : focus) {
        cmin = std::min(cmin, w->c50);
        cmax = std::max(cmax, w->c50);
      }
      const double ratio = cmax / std::max(1.0, cmin);
      const bool yes = ratio >= 10.0 || hi - lo >= 0.2;
      discriminating += yes;
      disc << "| " << b.family << " | " << b.arm << " | `" << best->method << "` ("
           << trialsText(best->c50) << ") | `" << worst->method << "` (" << trialsText(worst->c50)
           << ") | " << fmt(ratio, 1) << "x | " << pct(best->success_rate) << " / "
           << pct(worst->success_rate) << " | " << fmt(100 * (hi - lo), 0) << " points | "
           << (yes ? "yes" : "no") << " |\n";
      ++best_count[best->method];
      jblocks.push_back({{"family", b.family},
                         {"arm", b.arm},
                         {"best", best->method},
                         {"worst", worst->method},
                         {"trial_ratio", jnum(ratio)},
                         {"success_gap", jnum(hi - lo)},
                         {"discriminates", yes}});
    }
    std::vector<const Row*> all;
    for (const Row& w : b.rows)
      if (w.method != kReference) all.push_back(&w);
    std::sort(all.begin(), all.end(), [](const Row* x, const Row* y) { return better(*x, *y); });
    for (size_t i = 0; i < all.size(); ++i) {
      // Ties share the mean of their places.
      size_t j = i;
      while (j + 1 < all.size() && !better(*all[i], *all[j + 1]) && !better(*all[j + 1], *all[i]))
        ++j;
      for (size_t k = i; k <= j; ++k)
        ranks[all[k]->method].push_back(static_cast<double>(i + j) / 2 + 1);
      i = j;
    }
  }
  struct Rank {
    std::string method;
    double mean_rank;
    long cells, successes;
    int firsts;
  };
  std::vector<Rank> ranking;
  for (const auto& [m, v] : ranks) {
    double s = 0;
    for (double x : v) s += x;
    long cl = 0, su = 0;
    for (const Block& b : blocks)
      if (const Row* w = b.find(m)) {
        cl += w->cells;
        su += w->successes;
      }
    int firsts = 0;
    for (const Block& b : blocks) {
      const Row* top = nullptr;
      for (const Row& w : b.rows)
        if (w.method != kReference && (!top || better(w, *top))) top = &w;
      const Row* mine = b.find(m);
      firsts += top && mine && !better(*top, *mine);
    }
    ranking.push_back({m, s / static_cast<double>(v.size()), cl, su, firsts});
  }
  std::sort(ranking.begin(), ranking.end(), [](const Rank& a, const Rank& b) {
    return a.mean_rank != b.mean_rank ? a.mean_rank < b.mean_rank : a.method < b.method;
  });

  // Figures.
  const bool gnuplot = gnuplotAvailable();
  std::vector<Figure> figures;
  {
    const FigureMaker fm(dir, gnuplot);
    const std::vector<MethodStyle> styles = methodStyles(methods);
    for (const auto& f : families) {
      std::vector<const Block*> fb;
      for (const Block& b : blocks)
        if (b.family == f) fb.push_back(&b);
      if (fb.empty()) continue;
      figures.push_back(figSuccess(fm, f, fb, methods));
      figures.push_back(figTrials(fm, f, fb, methods, cells, cap, styles));
      figures.push_back(figFidelity(fm, f, fb, methods, cells, styles));
    }
    out.figures = gnuplot && std::any_of(figures.begin(), figures.end(),
                                         [](const Figure& x) { return x.rendered; });
  }

  // summary.json
  {
    json j;
    j["format"] = "imitate-suite-summary/1";
    j["cap"] = cap;
    j["discriminating_blocks"] = discriminating;
    j["discrimination"] = jblocks;
    json rows = json::array();
    for (const Block& b : blocks)
      for (const Row& w : b.rows)
        rows.push_back({{"family", b.family},
                        {"arm", b.arm},
                        {"method", w.method},
                        {"cells", w.cells},
                        {"successes", w.successes},
                        {"success_rate", jnum(w.success_rate)},
                        {"trials", {jnum(w.t50), jnum(w.t90), jnum(w.t98)}},
                        {"capped_trials", {jnum(w.c50), jnum(w.c90), jnum(w.c98)}},
                        {"wall_time_s", {jnum(w.w50), jnum(w.w98)}},
                        {"fidelity_rms_median", jnum(w.fidelity)},
                        {"deviation_median", jnum(w.deviation)},
                        {"min_clearance_median", jnum(w.clearance)},
                        {"hand_path_length_median", jnum(w.path_length)}});
    j["rows"] = rows;
    json rk = json::array();
    for (const Rank& k : ranking)
      rk.push_back({{"method", k.method}, {"mean_rank", k.mean_rank}, {"firsts", k.firsts}});
    j["ranking"] = rk;
    writeText(root / "summary.json", j.dump(2) + "\n");
  }

  // report.md
  std::ostringstream md;
  md << "# Benchmark suite report: " << text(spec, "name", "suite") << "\n\n"
     << "From `" << r.path << "` (" << r.cells.size() << " cell records";
  if (r.dropped_lines) md << "; " << r.dropped_lines << " line(s) that were not JSON ignored";
  if (r.duplicates) md << "; " << r.duplicates << " duplicate cell record(s) ignored";
  md << "). Per-cell records: `results.jsonl` and `cells.csv`; per family, arm and method: "
        "`summary.csv` and `summary.json`; the instances: `instances/` (one scene file each).\n\n";
  md << "## Provenance\n\n";
  for (const char* k : {"host", "cpu", "started", "git_revision", "workers", "mpi_ranks"})
    md << "- " << k << ": " << text(r.header, k, "unknown") << "\n";
  md << "- Budget per cell: " << thousands(cap)
     << " trials; runs per instance and method: " << text(spec, "runs", "?")
     << "; base seed: " << text(spec, "seed", "?") << "\n\n";

  md << "## Instances\n\n"
     << "Each kept instance was certified: start and goal free, the DS alone fails from it, and a "
        "collision-free joint path exists (RRTConnect, re-checked finer). The DS-alone failure "
        "share is over the valid draws, before the path certificate.\n\n"
     << "| family | arm | instances | draws | invalid | DS alone succeeds | no path | DS-alone "
        "failure share | generation [s] |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const Block& b : blocks) {
    std::set<std::string> inst;
    for (const auto& m : methods) {
      const auto it = cells.find(b.family + "|" + b.arm + "|" + m);
      if (it != cells.end())
        for (const Cell* c : it->second) inst.insert(c->instance);
    }
    const auto g = gen_by.find(b.family + "|" + b.arm);
    md << "| " << b.family << " | " << b.arm << " | " << inst.size() << " | ";
    if (g != gen_by.end())
      md << text(g->second, "draws") << " | " << text(g->second, "invalid") << " | "
         << text(g->second, "ds_succeeds") << " | " << text(g->second, "no_path") << " | "
         << pct(number(g->second, "ds_fail_share")) << " | "
         << fmt(number(g->second, "wall_time_s"), 1) << " |\n";
    else
      md << "– | – | – | – | – | – |\n";
  }
  md << "\n";

  md << "## Does the suite discriminate?\n\n"
     << "Among `nac`, `cmaes`, `pibb`, `nlopt:LN_COBYLA`, `ipopt` and `ompl+nac`: the best and the "
        "worst by success rate, then by the median trials with failures at the cap; the ratio of "
        "the largest to the smallest such median; the largest success-rate gap. A block "
        "discriminates with a 10x ratio or a 20-point gap. "
     << discriminating << " of " << blocks.size() << " family-arm blocks do.\n\n"
     << disc.str() << "\n";

  md << "## Overall ranking\n\n"
     << "Per family and arm, the methods (not `ds-only`) are ranked by success rate, then by the "
        "median trials with failures at the cap; ties share places. Mean rank over the "
        "blocks, and the number of blocks where the method is first (ties count for each).\n\n"
     << "| # | method | mean rank | first in | success |\n|---|---|---|---|---|\n";
  for (size_t i = 0; i < ranking.size(); ++i)
    md << "| " << i + 1 << " | `" << ranking[i].method << "` | " << fmt(ranking[i].mean_rank, 2)
       << " | " << ranking[i].firsts << " | " << ranking[i].successes << "/" << ranking[i].cells
       << " |\n";
  md << "\n";
  out.method_table = "| # | method | mean rank | first in | success |\n|---|---|---|---|---|\n";
  for (size_t i = 0; i < ranking.size(); ++i)
    out.method_table += "| " + std::to_string(i + 1) + " | `" + ranking[i].method + "` | " +
                        fmt(ranking[i].mean_rank, 2) + " | " + std::to_string(ranking[i].firsts) +
                        " | " + std::to_string(ranking[i].successes) + "/" +
                        std::to_string(ranking[i].cells) + " |\n";

  md << "## Per family\n\n"
     << "Trials to success over the successful cells; \"capped\" counts every failure as the cap "
        "("
     << thousands(cap)
     << "). Wall time over all cells. Fidelity: the RMS over the used "
        "steps and joints of the executed joint velocity minus the demonstrated (GMR) one; "
        "deviation: the reward's deviation part; clearance: the exact minimum clearance; hand "
        "path: its length. Those four are medians over the successful cells.\n\n";
  for (const Block& b : blocks)
    md << "### " << b.family << ", " << b.arm << "\n\n" << methodTableOf(b) << "\n";

  md << "## Figures\n\n";
  if (!gnuplot)
    md << "gnuplot was not found (or IMITATE_NO_GNUPLOT is set): the figures were skipped; their "
          "data and scripts are in `figures/`.\n\n";
  md << figureList(figures, gnuplot);
  writeText(out.report_path, md.str());
  return out;
}

}  // namespace imitate::report
