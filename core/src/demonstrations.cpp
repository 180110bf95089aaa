#include "imitate/core/demonstrations.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "imitate/core/error.hpp"

namespace imitate {

int DemoSet::totalSamples() const {
  int n = 0;
  for (const auto& d : demos) n += d.samples();
  return n;
}

void DemoSet::validate(const std::string& source) const {
  if (names.empty()) throw InputError(source + ": no signal dimensions");
  if (demos.empty()) throw InputError(source + ": no demonstrations");
  for (const auto& d : demos) {
    const std::string who = source + ": demo " + std::to_string(d.id);
    if (d.samples() < 2)
      throw InputError(who + " has " + std::to_string(d.samples()) +
                       " sample(s); at least 2 are needed for velocities");
    if (d.x.rows() != dim() || d.x.cols() != d.samples())
      throw InputError(who + " has the wrong dimensions");
    if (!d.t.allFinite() || !d.x.allFinite()) throw InputError(who + " has non-finite values");
    for (int j = 1; j < d.samples(); ++j)
      if (!(d.t[j] > d.t[j - 1]))
        throw InputError(who + ": times must increase strictly (sample " + std::to_string(j) + ")");
  }
}

namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur.push_back(c);
    }
  }
  out.push_back(cur);
  for (auto& s : out) {
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t");
    s = b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  }
  return out;
}

double parseNumber(const std::string& field, const std::string& where, const std::string& column) {
  if (field.empty()) throw InputError(where + ": field '" + column + "' is empty");
  // No errno check: underflow (subnormals the writer produces) is fine, overflow gives inf,
  // which the finiteness check rejects.
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  if (end != field.c_str() + field.size())
    throw InputError(where + ": field '" + column + "' is not a number: '" + field + "'");
  if (!std::isfinite(v))
    throw InputError(where + ": field '" + column + "' is not finite: '" + field + "'");
  return v;
}

}  // namespace

DemoSet parseDemoCsv(std::istream& in, const std::string& source) {
  std::string line;
  int lineno = 0;
  // Header, skipping blank lines.
  while (std::getline(in, line)) {
    ++lineno;
    if (line.find_first_not_of(" \t\r") != std::string::npos) break;
  }
  if (in.fail() && line.empty()) throw InputError(source + ": empty file (expected a header)");
  const auto header = splitCsv(line);
  const std::string where0 = source + ":" + std::to_string(lineno);
  if (header.size() < 3 || header[0] != "demo" || header[1] != "t")
    throw InputError(where0 + ": header must be 'demo,t,<name0>,...' with at least one signal");
  DemoSet set;
  set.names.assign(header.begin() + 2, header.end());
  for (const auto& n : set.names)
    if (n.empty()) throw InputError(where0 + ": empty column name in header");
  const int d = set.dim();

  struct Pending {
    int id;
    std::vector<double> t;
    std::vector<double> x;
    int first_line;
  };
  std::vector<Pending> pending;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = source + ":" + std::to_string(lineno);
    const auto f = splitCsv(line);
    if (f.size() != header.size())
      throw InputError(where + ": expected " + std::to_string(header.size()) + " fields, got " +
                       std::to_string(f.size()));
    const double idv = parseNumber(f[0], where, "demo");
    if (idv != std::floor(idv) || std::abs(idv) > 1e9)
      throw InputError(where + ": field 'demo' must be an integer id: '" + f[0] + "'");
    const int id = static_cast<int>(idv);
    const double t = parseNumber(f[1], where, "t");
    if (pending.empty() || pending.back().id != id) {
      for (const auto& p : pending)
        if (p.id == id)
          throw InputError(where + ": rows of demo " + std::to_string(id) +
                           " are not contiguous (it started at line " +
                           std::to_string(p.first_line) + ")");
      pending.push_back({id, {}, {}, lineno});
    }
    Pending& p = pending.back();
    if (!p.t.empty() && !(t > p.t.back()))
      throw InputError(where + ": time " + f[1] + " of demo " + std::to_string(id) +
                       " does not increase");
    p.t.push_back(t);
    for (int k = 0; k < d; ++k) p.x.push_back(parseNumber(f[2 + k], where, set.names[k]));
  }
  if (pending.empty()) throw InputError(source + ": no data rows after the header");
  for (const auto& p : pending) {
    if (p.t.size() < 2)
      throw InputError(source + ":" + std::to_string(p.first_line) + ": demo " +
                       std::to_string(p.id) + " has only one sample; at least 2 are needed");
    Demonstration demo;
    demo.id = p.id;
    const int m = static_cast<int>(p.t.size());
    demo.t = Eigen::Map<const Eigen::VectorXd>(p.t.data(), m);
    demo.x = Eigen::Map<const Eigen::MatrixXd>(p.x.data(), d, m);
    set.demos.push_back(std::move(demo));
  }
  set.validate(source);
  return set;
}

DemoSet readDemoCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open demonstrations file");
  return parseDemoCsv(in, path);
}

void writeDemoCsv(const DemoSet& set, std::ostream& out) {
  out << "demo,t";
  for (const auto& n : set.names) out << ',' << n;
  out << '\n' << std::setprecision(17);
  for (const auto& d : set.demos) {
    for (int j = 0; j < d.samples(); ++j) {
      out << d.id << ',' << d.t[j];
      for (int k = 0; k < set.dim(); ++k) out << ',' << d.x(k, j);
      out << '\n';
    }
  }
}

void writeDemoCsv(const DemoSet& set, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot open for writing");
  writeDemoCsv(set, out);
  if (!out) throw InputError(path + ": write failed");
}

Eigen::MatrixXd finiteDifference(const Eigen::VectorXd& t, const Eigen::MatrixXd& x) {
  const int m = static_cast<int>(t.size());
  checkSize("finiteDifference x columns", m, x.cols());
  checkArgument(m >= 2, "finiteDifference needs at least 2 samples");
  Eigen::MatrixXd v(x.rows(), m);
  if (m == 2) {
    v.col(0) = v.col(1) = (x.col(1) - x.col(0)) / (t[1] - t[0]);
    return v;
  }
  // Non-uniform three-point formulas (second order at every sample).
  for (int j = 1; j < m - 1; ++j) {
    const double h1 = t[j] - t[j - 1], h2 = t[j + 1] - t[j];
    v.col(j) = (-h2 / (h1 * (h1 + h2))) * x.col(j - 1) + ((h2 - h1) / (h1 * h2)) * x.col(j) +
               (h1 / (h2 * (h1 + h2))) * x.col(j + 1);
  }
  {
    const double h1 = t[1] - t[0], h2 = t[2] - t[1];
    v.col(0) = (-(2 * h1 + h2) / (h1 * (h1 + h2))) * x.col(0) + ((h1 + h2) / (h1 * h2)) * x.col(1) -
               (h1 / (h2 * (h1 + h2))) * x.col(2);
  }
  {
    const double h1 = t[m - 2] - t[m - 3], h2 = t[m - 1] - t[m - 2];
    v.col(m - 1) = (h2 / (h1 * (h1 + h2))) * x.col(m - 3) - ((h1 + h2) / (h1 * h2)) * x.col(m - 2) +
                   ((2 * h2 + h1) / (h2 * (h1 + h2))) * x.col(m - 1);
  }
  return v;
}

Demonstration alignToDuration(const Demonstration& demo, double duration, int samples) {
  checkArgument(duration > 0.0, "alignToDuration: duration must be > 0");
  checkArgument(samples >= 2, "alignToDuration: samples must be >= 2");
  checkArgument(demo.samples() >= 2, "alignToDuration: demo needs >= 2 samples");
  Demonstration out;
  out.id = demo.id;
  out.t.resize(samples);
  out.x.resize(demo.x.rows(), samples);
  const double t0 = demo.t[0], span = demo.duration();
  int seg = 0;
  for (int j = 0; j < samples; ++j) {
    const double s = static_cast<double>(j) / (samples - 1);
    out.t[j] = s * duration;
    const double tq = t0 + s * span;
    while (seg < demo.samples() - 2 && demo.t[seg + 1] < tq) ++seg;
    const double a = (tq - demo.t[seg]) / (demo.t[seg + 1] - demo.t[seg]);
    const double w = std::min(1.0, std::max(0.0, a));
    out.x.col(j) = (1.0 - w) * demo.x.col(seg) + w * demo.x.col(seg + 1);
  }
  return out;
}

Eigen::MatrixXd velocityTrainingData(const DemoSet& set, const AlignmentOptions& options,
                                     double* duration_out) {
  set.validate();
  double duration = options.duration;
  if (duration <= 0.0) {
    duration = 0.0;
    for (const auto& d : set.demos) duration += d.duration();
    duration /= static_cast<double>(set.demos.size());
  }
  int samples = options.samples;
  if (samples <= 0)
    samples =
        static_cast<int>(std::lround(static_cast<double>(set.totalSamples()) / set.demos.size()));
  samples = std::max(samples, 2);
  const int d = set.dim();
  Eigen::MatrixXd data(1 + d, samples * static_cast<int>(set.demos.size()));
  int col = 0;
  for (const auto& demo : set.demos) {
    const Demonstration a = alignToDuration(demo, duration, samples);
    const Eigen::MatrixXd v = finiteDifference(a.t, a.x);
    data.block(0, col, 1, samples) = a.t.transpose();
    data.block(1, col, d, samples) = v;
    col += samples;
  }
  if (duration_out) *duration_out = duration;
  return data;
}

}  // namespace imitate
