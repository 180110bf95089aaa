// Figs. 5 and 7 of the report: hand paths among the obstacles (figures.hpp).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "figures.hpp"
#include "format.hpp"
#include "stats.hpp"

namespace imitate::report {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Projection of 3-D points on the vertical plane through `origin` along the horizontal
// direction `u` (unit): (s, z).
struct Projection {
  Point origin{0, 0, 0};
  double ux = 1.0, uy = 0.0;
  std::string label = "x [m]";
  std::string short_label = "x [m]";
  std::pair<double, double> operator()(const Point& p) const {
    return {(p[0] - origin[0]) * ux + (p[1] - origin[1]) * uy, p[2]};
  }
};

}  // namespace

// Fig. 5: hand paths of ds-only and of one adapted run, and that run's reward per trial.
Figure figPaths(const FigureInputs& in) {
  const FigureMaker& fm = in.maker;
  const Results& r = in.results;
  const SceneDraw& scene = in.scene;
  Figure f{"fig5_paths", "", false, ""};
  const Group* ref = findGroup(r, kReference);
  const Group* nac = mainLearner(r);
  if (!nac) {
    f.skipped = "no learning method in the results";
    return f;
  }
  int chosen = 0;
  const Cell* learned = nullptr;
  const Cell* ds = nullptr;
  for (int pass = 0; pass < 2 && !learned; ++pass) {
    for (int s : r.starts) {
      const Cell* c = pathCell(*nac, s);
      if (!c || !c->success) continue;
      const Cell* d = ref ? pathCell(*ref, s) : nullptr;
      if (pass == 0 && (!d || d->success)) continue;  // first: where the DS alone fails
      chosen = s;
      learned = c;
      ds = d;
      break;
    }
  }
  if (!learned) {
    f.skipped = "no successful " + nac->label + " run with a stored hand path";
    return f;
  }
  std::ostringstream pd;
  pd << "# hand paths [m]: index 0 = " << kReference << ", index 1 = " << nac->label << " run "
     << learned->run << ", start " << chosen << "\n";
  auto writePath = [&](const Cell* c) {
    if (c)
      for (const auto& p : c->path) pd << dat(p[0]) << ' ' << dat(p[1]) << ' ' << dat(p[2]) << '\n';
    else
      pd << "NaN NaN NaN\n";
    pd << "\n\n";
  };
  writePath(ds);
  writePath(learned);
  fm.writeFile(f.name + "_paths.dat", pd.str());
  std::string target = "NaN NaN NaN\n";
  if (scene.target)
    target = dat((*scene.target)[0]) + " " + dat((*scene.target)[1]) + " " +
             dat((*scene.target)[2]) + "\n";
  fm.writeFile(f.name + "_scene.dat",
               "# index 0: obstacle edges as x y z dx dy dz [m]; index 1: the target\n" +
                   segmentsData(scene.shapes) +
                   (scene.shapes.empty() ? "NaN NaN NaN NaN NaN NaN\n" : "") + "\n\n" + target);
  std::ostringstream rd;
  rd << "# trial reward (every " << learned->history_stride << "-th trial)\n";
  for (size_t i = 0; i < learned->history.size(); ++i)
    rd << i * static_cast<size_t>(learned->history_stride) + 1 << ' ' << dat(learned->history[i])
       << '\n';
  if (learned->history.empty()) rd << "NaN NaN\n";
  fm.writeFile(f.name + "_reward.dat", rd.str());

  const MethodStyle& style = in.style(*nac);
  std::ostringstream g;
  g << fm.preamble(f.name, 1300, 600);
  // Look across the start-to-target direction, so that the detour shows in profile.
  double azimuth = 300.0;
  if (scene.target && !learned->path.empty()) {
    const double dx = (*scene.target)[0] - learned->path.front()[0],
                 dy = (*scene.target)[1] - learned->path.front()[1];
    if (std::hypot(dx, dy) > 1e-6)
      azimuth = std::fmod(180.0 + std::atan2(dy, dx) * 180.0 / kPi + 360.0, 360.0);
  }
  g << "set multiplot title "
    << gpString("Start " + std::to_string(chosen) + ": the DS alone and " + (nac->label) +
                " (run " + std::to_string(learned->run) + ")")
    << " font 'Sans,13'\n";
  g << "set view 72, " << fmt(azimuth, 0)
    << ", 1.35\nset view equal xyz\nset xyplane 0\nset xlabel 'x [m]'\n"
    << "set ylabel 'y [m]'\nset zlabel 'z [m]' rotate parallel\nset xtics 0.05\nset ytics "
       "0.05\nset ztics 0.05\n"
       "set key at screen 0.02, screen 0.9 left top font 'Sans,10'\n"
       "set title 'hand paths'\nset origin 0, 0\nset size 0.55, 0.92\n";
  g << "splot '" << f.name
    << "_scene.dat' index 0 u 1:2:3:4:5:6 w vectors nohead lc rgb '#555555' lw 1.2 "
    << (scene.shapes.empty() ? "notitle" : "title 'box and obstacle'") << ", \\\n"
    << "      '" << f.name << "_paths.dat' index 0 w l dt 2 lw 2 lc rgb 'black' title "
    << gpString("DS alone" + std::string(ds && !ds->success ? " (fails)" : "")) << ", \\\n"
    << "      '" << f.name << "_paths.dat' index 1 w lp lw 3 pt " << style.point_type
    << " pi 10 ps 1 lc rgb '" << style.color << "' title "
    << gpString((nac->label) + " (after " + thousands(learned->trialsToSuccess()) + " trials)");
  if (scene.target)
    g << ", \\\n      '" << f.name
      << "_scene.dat' index 1 w p pt 6 ps 2 lw 2 lc rgb '#d62728' title 'target'";
  g << "\n";
  g << "set title 'reward per trial'\nset origin 0.55, 0.04\nset size 0.45, 0.86\nset xlabel "
       "'trial (log scale)'\n"
       "set ylabel 'reward'\nunset zlabel\nset logscale x\nset xtics autofreq\nset ytics "
       "autofreq\nset grid\nunset key\n";
  if (learned->first_success_trial > 0)
    g << "set arrow 1 from " << learned->first_success_trial << ", graph 0 to "
      << learned->first_success_trial << ", graph 1 nohead dt 3 lc rgb '#2ca02c'\n"
      << "set label 1 'first success' at " << learned->first_success_trial
      << ", graph 0.05 right offset -0.5,0 tc rgb '#2ca02c'\n";
  g << "plot '" << f.name << "_reward.dat' u 1:2 w l lw 1.5 lc rgb '" << style.color << "' title "
    << gpString((nac->label)) << "\n";
  g << "unset multiplot\n";
  f.rendered = fm.render(f.name, g.str());
  f.caption =
      "Mirrors the paper's Fig. 5: left, the hand path of the DS alone (dashed) and of " +
      nac->label + " run " + std::to_string(learned->run) + " (solid) from start " +
      std::to_string(chosen) +
      (ds && !ds->success ? ", the lowest start where the DS alone fails and that run succeeds"
                          : ", the lowest start with a successful run") +
      (scene.loaded ? ", with the box and the obstacle" : " (no scene.json: obstacles not drawn)") +
      "; right, that run's reward per trial on a log axis (the learning stops at the first "
      "success).";
  return f;
}

// Fig. 7: hand paths from six starts.
Figure figTrajectories(const FigureInputs& in) {
  const FigureMaker& fm = in.maker;
  const Results& r = in.results;
  const SceneDraw& scene = in.scene;
  const std::vector<int>& six = in.six;
  Figure f{"fig7_trajectories", "", false, ""};
  const Group* ref = findGroup(r, kReference);
  const auto methods = learningGroups(r);
  std::vector<int> starts;
  for (int s : six) {
    bool any = ref && pathCell(*ref, s);
    for (const Group* g : methods) any = any || pathCell(*g, s);
    if (any) starts.push_back(s);
  }
  if (starts.empty()) {
    f.skipped = "no stored hand paths";
    return f;
  }
  // The plane: vertical, through the first start, along the horizontal start-to-target direction.
  Projection proj;
  const Cell* first = nullptr;
  for (int s : starts) {
    if (ref && (first = pathCell(*ref, s))) break;
    for (const Group* g : methods)
      if ((first = pathCell(*g, s))) break;
    if (first) break;
  }
  if (first && scene.target) {
    const Point o = first->path.front();
    const double dx = (*scene.target)[0] - o[0], dy = (*scene.target)[1] - o[1],
                 len = std::hypot(dx, dy);
    if (len > 1e-6) {
      proj.origin = {o[0], o[1], 0.0};
      proj.ux = dx / len;
      proj.uy = dy / len;
      proj.label = "horizontal distance from the start towards the target [m]";
      proj.short_label = "s [m]";
    }
  }
  double smin = 1e300, smax = -1e300, zmin = 1e300, zmax = -1e300;
  auto extend = [&](const Point& p) {
    const auto [s, z] = proj(p);
    smin = std::min(smin, s);
    smax = std::max(smax, s);
    zmin = std::min(zmin, z);
    zmax = std::max(zmax, z);
  };
  std::ostringstream pd;
  std::vector<std::vector<std::pair<int, const Cell*>>> blocks(starts.size());  // (series, cell)
  int index = 0;
  std::vector<std::vector<int>> block_index(starts.size());
  pd << "# hand paths projected on the vertical plane: s [m] z [m]; one index block per (start, "
        "method)\n";
  for (size_t k = 0; k < starts.size(); ++k) {
    for (int sidx = -1; sidx < static_cast<int>(methods.size()); ++sidx) {
      const Group* g = sidx < 0 ? ref : methods[static_cast<size_t>(sidx)];
      const Cell* c = g ? pathCell(*g, starts[k]) : nullptr;
      if (!c) continue;
      pd << "# index " << index << ": start " << starts[k] << ", " << g->label << " run " << c->run
         << (c->success ? " (success)" : " (failure)") << "\n";
      for (const auto& p : c->path) {
        extend(p);
        const auto [s, z] = proj(p);
        pd << dat(s) << ' ' << dat(z) << '\n';
      }
      pd << "\n\n";
      blocks[k].emplace_back(sidx, c);
      block_index[k].push_back(index++);
    }
  }
  std::ostringstream sd;
  sd << "# index 0: obstacle edges projected, s z ds dz [m]; index 1: the target\n";
  for (const auto& shape : scene.shapes) {
    for (const auto& [a, b] : shape) {
      extend(a);
      extend(b);
      const auto [s0, z0] = proj(a);
      const auto [s1, z1] = proj(b);
      sd << dat(s0) << ' ' << dat(z0) << ' ' << dat(s1 - s0) << ' ' << dat(z1 - z0) << '\n';
    }
  }
  if (scene.shapes.empty()) sd << "NaN NaN NaN NaN\n";
  sd << "\n\n";
  if (scene.target) {
    extend(*scene.target);
    const auto [s, z] = proj(*scene.target);
    sd << dat(s) << ' ' << dat(z) << '\n';
  } else {
    sd << "NaN NaN\n";
  }
  fm.writeFile(f.name + "_paths.dat", pd.str());
  fm.writeFile(f.name + "_scene.dat", sd.str());
  const double pad = 0.08 * std::max(smax - smin, zmax - zmin) + 1e-3;
  const int cols = starts.size() > 3 ? 3 : static_cast<int>(starts.size());
  const int rws = (static_cast<int>(starts.size()) + cols - 1) / cols;
  // The legend in words, four methods a line, below the panels.
  std::string legend = "DS alone: dashed black";
  for (size_t i = 0; i < methods.size(); ++i) {
    const MethodStyle& st = in.style(*methods[i]);
    legend += std::string(i % 4 == 3 ? ";\n" : "; ") + methods[i]->label +
              " run 1: " + st.color_name + ", " + st.marker;
  }
  legend += "\ndotted: that run failed; grey: obstacle edges; circle: target";
  if (proj.short_label != proj.label) legend += "; s: " + proj.label;
  const int legend_lines = static_cast<int>(std::count(legend.begin(), legend.end(), '\n')) + 1;
  const double legend_px = 18.0 * legend_lines + 30.0;
  std::ostringstream g;
  const double height = 400.0 * rws + 60.0 + legend_px;  // pixels
  g << fm.preamble(f.name, 420 * cols + 40, static_cast<int>(height));
  g << "set multiplot layout " << rws << "," << cols << " margins 0.07, 0.98, "
    << dat(legend_px / height) << ", " << dat(1.0 - 55.0 / height) << " spacing 0.07, "
    << dat(75.0 / height) << " title "
    << gpString("Hand paths from " + std::to_string(starts.size()) + " starts")
    << " font 'Sans,13'\n"
    << "set size ratio -1\nset grid\nunset xlabel\nset ylabel 'z [m]'\n"
    << "set xrange [" << dat(smin - pad) << ":" << dat(smax + pad) << "]\n"
    << "set yrange [" << dat(zmin - pad) << ":" << dat(zmax + pad) << "]\n"
    << "unset key\n";
  g << "set label 1 " << gpDoubleQuoted(legend) << " at screen 0.5, screen "
    << dat((legend_px - 10.0) / 2.0 / height) << " center font 'Sans,10'\n";
  for (size_t k = 0; k < starts.size(); ++k) {
    // "start 9: 11 of 12 ok; failed: a, b", the failures wrapped to fit a panel's width.
    int ok = 0, ran = 0;
    std::string failed;
    for (const auto& [sidx, c] : blocks[k]) {
      if (sidx < 0) continue;
      ++ran;
      if (c->success) {
        ++ok;
        continue;
      }
      const std::string& label = methods[static_cast<size_t>(sidx)]->label;
      const size_t line =
          failed.size() - (failed.rfind('\n') == std::string::npos ? 0 : failed.rfind('\n') + 1);
      failed += failed.empty() ? label : (line + label.size() > 36 ? ",\n" : ", ") + label;
    }
    std::string title = "start " + std::to_string(starts[k]) + ": " + std::to_string(ok) + " of " +
                        std::to_string(ran) + " ok";
    if (!failed.empty()) title += "; failed: " + failed;
    if (k == 1) g << "unset label 1\n";
    if (k == static_cast<size_t>((rws - 1) * cols))
      g << "set xlabel " << gpString(proj.short_label) << " font 'Sans,9'\n";
    g << "set title " << gpDoubleQuoted(title) << " font 'Sans,10'\n";
    g << "plot '" << f.name
      << "_scene.dat' index 0 u 1:2:3:4 w vectors nohead lc rgb '#777777' lw 1 "
      << (k == 0 ? "title 'obstacles'" : "notitle") << ", \\\n     '" << f.name
      << "_scene.dat' index 1 w p pt 6 ps 1.5 lc rgb '#d62728' "
      << (k == 0 ? "title 'target'" : "notitle");
    for (size_t b = 0; b < blocks[k].size(); ++b) {
      const auto [sidx, c] = blocks[k][b];
      g << ", \\\n     '" << f.name << "_paths.dat' index " << block_index[k][b];
      if (sidx < 0) {
        g << " w l dt 2 lw 2 lc rgb 'black' " << (k == 0 ? "title 'DS alone'" : "notitle");
      } else {
        const Group& m = *methods[static_cast<size_t>(sidx)];
        const MethodStyle& st = in.style(m);
        g << " w lp pt " << st.point_type << " pi 12 ps 0.8 "
          << (c->success ? "lw 2 " : "lw 1 dt 3 ") << "lc rgb '" << st.color << "' "
          << (k == 0 ? "title " + gpString(m.label) : std::string("notitle"));
      }
    }
    g << "\n";
  }
  g << "unset multiplot\n";
  f.rendered = fm.render(f.name, g.str());
  f.caption = "Mirrors the paper's Fig. 7: the hand paths from the starts " + ranges(starts) +
              ", projected on the vertical plane through the start towards the target, with the "
              "obstacles' edges; "
              "the DS alone dashed, run 1 of each learning method solid in its colour and marker "
              "(dotted when that run failed; the paper left failed runs out).";
  return f;
}

}  // namespace imitate::report
