// Fig. 3 of the report: the demonstrations and the GMR velocity profile (figures.hpp).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "figures.hpp"
#include "format.hpp"
#include "imitate/core/demonstrations.hpp"

namespace imitate::report {

namespace fs = std::filesystem;

Figure figProfile(const FigureMaker& fm, const std::string& dir) {
  Figure f{"fig3_profile", "", false, ""};
  const fs::path demos_path = fs::path(dir) / "demos.csv",
                 profile_path = fs::path(dir) / "profile.csv";
  if (!fs::exists(demos_path) || !fs::exists(profile_path)) {
    f.skipped = "DIR/demos.csv or DIR/profile.csv is absent";
    return f;
  }
  // The profile: t, mean_0..mean_{n-1}, cov_0_0..cov_{n-1}_{n-1}.
  std::ifstream in(profile_path);
  std::string line;
  std::vector<std::string> head;
  if (!std::getline(in, line)) {
    f.skipped = profile_path.string() + " is empty";
    return f;
  }
  {
    std::stringstream ss(line);
    std::string h;
    while (std::getline(ss, h, ',')) head.push_back(h);
  }
  std::map<std::string, size_t> col;
  for (size_t i = 0; i < head.size(); ++i) col[head[i]] = i;
  int n = 0;
  while (col.count("mean_" + std::to_string(n))) ++n;
  if (!col.count("t") || n == 0) {
    f.skipped = profile_path.string() + ": expected the header t,mean_0,...,cov_0_0,...";
    return f;
  }
  for (int i = 0; i < n; ++i) {
    const std::string c = "cov_" + std::to_string(i) + "_" + std::to_string(i);
    if (!col.count(c)) {
      f.skipped = profile_path.string() + ": no column " + c;
      return f;
    }
  }
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, ',')) v.push_back(std::strtod(field.c_str(), nullptr));
    if (v.size() != head.size()) {
      f.skipped = profile_path.string() + ": a ragged row";
      return f;
    }
    rows.push_back(v);
  }
  if (rows.size() < 2) {
    f.skipped = profile_path.string() + ": fewer than 2 rows";
    return f;
  }
  DemoSet demos;
  try {
    demos = readDemoCsv(demos_path.string());
  } catch (const std::exception& e) {
    f.skipped = e.what();
    return f;
  }
  if (demos.dim() != n) {
    f.skipped = "demos.csv has " + std::to_string(demos.dim()) + " dimensions, profile.csv " +
                std::to_string(n);
    return f;
  }
  const double t0 = rows.front()[col["t"]], T = rows.back()[col["t"]];
  std::ostringstream dd;
  dd << "# demonstration velocities (finite differences), each demo time-aligned to the profile's "
        "duration: t v_0 .. v_"
     << n - 1 << "\n";
  for (const auto& d : demos.demos) {
    Demonstration a = T > 0 ? alignToDuration(d, T, d.samples()) : d;
    const Eigen::MatrixXd v = finiteDifference(a.t, a.x);
    dd << "# demo " << d.id << "\n";
    for (int k = 0; k < a.samples(); ++k) {
      dd << dat(a.t[k]);
      for (int i = 0; i < n; ++i) dd << ' ' << dat(v(i, k));
      dd << '\n';
    }
    dd << '\n';
  }
  std::ostringstream gd;
  gd << "# GMR profile: t, then per joint i: mean_i, mean_i - 2 sd_i, mean_i + 2 sd_i\n";
  for (const auto& r : rows) {
    gd << dat(r[col["t"]]);
    for (int i = 0; i < n; ++i) {
      const double m = r[col["mean_" + std::to_string(i)]];
      const double sd =
          std::sqrt(std::max(0.0, r[col["cov_" + std::to_string(i) + "_" + std::to_string(i)]]));
      gd << ' ' << dat(m) << ' ' << dat(m - 2 * sd) << ' ' << dat(m + 2 * sd);
    }
    gd << '\n';
  }
  fm.writeFile(f.name + "_demos.dat", dd.str());
  fm.writeFile(f.name + "_gmr.dat", gd.str());
  const int cols = n > 1 ? 2 : 1, rws = (n + cols - 1) / cols;
  std::ostringstream g;
  g << fm.preamble(f.name, 1000, 320 * rws + 60);
  g << "set multiplot layout " << rws << "," << cols
    << " title 'Demonstrations (grey) and the GMR velocity profile with its ±2σ band' font "
       "'Sans,13'\n"
    << "set grid\nset xlabel 't [s]'\nset key top right font 'Sans,9'\nset xrange [" << dat(t0)
    << ":" << dat(T) << "]\n";
  for (int i = 0; i < n; ++i) {
    const std::string jn = i < static_cast<int>(demos.names.size())
                               ? demos.names[static_cast<size_t>(i)]
                               : "q" + std::to_string(i);
    g << "set title " << gpString("joint " + std::to_string(i) + " (" + (jn) + ")") << "\n"
      << "set ylabel 'velocity [rad/s]'\n"
      << "plot '" << f.name << "_gmr.dat' u 1:" << 3 + 3 * i << ":" << 4 + 3 * i
      << " w filledcurves fc rgb '#9ecae1' fs transparent solid 0.5 noborder title '±2σ', \\\n"
      << "     '" << f.name << "_demos.dat' u 1:" << 2 + i << " w l lc rgb '#999999' lw 0.7 "
      << (i == 0 ? "title 'demonstrations'" : "notitle") << ", \\\n"
      << "     '" << f.name << "_gmr.dat' u 1:" << 2 + 3 * i
      << " w l lc rgb '#08519c' lw 2.5 title 'GMR mean'\n";
  }
  g << "unset multiplot\n";
  f.rendered = fm.render(f.name, g.str());
  f.caption =
      "Mirrors the paper's Fig. 3: the demonstrations' joint velocities (finite differences, "
      "time-aligned "
      "to the profile's duration) and the GMR profile (mean and ±2 standard deviations, the square "
      "root of the diagonal of its covariance), one panel per joint.";
  return f;
}

}  // namespace imitate::report
