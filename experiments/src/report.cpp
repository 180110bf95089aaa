// The report of an experiment directory (see report.hpp).
//
// Reads DIR/results.jsonl (the first header; every "cell" record; lines that are not JSON, such
// as a torn last line, are skipped and counted), groups the cells by method (name + options) and
// by (method, start), and writes:
//   DIR/summary.csv, DIR/summary.json  the statistics of every group
//   DIR/report.md                      provenance, tables, the paper's reference, the figures
//   DIR/figures/<fig>.{dat,gp,png,svg} one gnuplot script and its data per figure; the scripts
//                                      are kept (rerun: gnuplot -e "fmt='svg'" <fig>.gp)
//
// Trials to success are the first_success_trial of the successful cells; failed cells count in
// the success rate only. The "capped" columns count every failed cell as the trial cap (the
// header's budget.trials, else the largest trial count seen), as the paper's cap of 10,000 did.
// Statistics over no successful cell are NaN (empty in the CSV, null in the JSON, "–" in the
// markdown).
//
// gnuplot is found with `command -v gnuplot`; the environment variable IMITATE_NO_GNUPLOT=1 (any
// value but "" and "0") makes the report behave as if gnuplot were missing (the tests use it).
// Without gnuplot the data and scripts are still written and report.md says the figures were
// skipped.
#include "imitate/experiments/report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <locale>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "imitate/collision/obstacle.hpp"
#include "imitate/core/demonstrations.hpp"
#include "imitate/core/error.hpp"
#include "problem_options_json.hpp"

namespace imitate {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kReference = "ds-only";
constexpr double kPi = 3.14159265358979323846;
using Point = std::array<double, 3>;
using Segment = std::pair<Point, Point>;

// ---------------------------------------------------------------------------------------------
// Reading

struct Cell {
  std::string key, method, status, message;
  json options = json::object();
  int start = 0, run = 0;
  bool success = false;
  long trials = 0, rollouts = 0, first_success_trial = -1, first_success_rollout = -1;
  double wall = kNaN, final_distance = kNaN, clearance = kNaN, reward = kNaN;
  std::vector<double> history;
  int history_stride = 1;
  std::vector<Point> path;
  int group = -1;

  double trialsToSuccess() const {
    return static_cast<double>(first_success_trial > 0 ? first_success_trial : trials);
  }
  double rolloutsToSuccess() const {
    return static_cast<double>(first_success_rollout > 0 ? first_success_rollout : rollouts);
  }
};

struct Group {
  std::string name, label;
  json options = json::object();
  std::vector<const Cell*> cells;
  bool reference() const { return name == kReference; }
};

// Groups point into `cells`: a Results moves (the vector keeps its buffer) but never copies.
struct Results {
  Results() = default;
  Results(Results&&) = default;
  Results(const Results&) = delete;
  Results& operator=(const Results&) = delete;

  std::string path;
  json header = json::object();
  std::vector<Cell> cells;
  std::vector<Group> groups;
  std::vector<int> starts;
  long dropped_lines = 0, duplicates = 0, extra_headers = 0;
  double cap = 0.0;  // trial cap for the capped statistics
};

double number(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return kNaN;
  return it->get<double>();
}

long integer(const json& j, const char* key, long fallback) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return fallback;
  return static_cast<long>(it->get<double>());
}

std::string text(const json& j, const char* key, const std::string& fallback = "") {
  const auto it = j.find(key);
  if (it == j.end()) return fallback;
  if (it->is_string()) return it->get<std::string>();
  if (it->is_null()) return fallback;
  return it->dump();
}

json normalisedOptions(const json& o) { return o.is_object() ? o : json::object(); }

std::string groupKey(const std::string& name, const json& options) {
  return name + "|" + normalisedOptions(options).dump();
}

std::string optionsText(const json& o) {
  std::string s;
  for (auto it = o.begin(); it != o.end(); ++it) {
    if (!s.empty()) s += ", ";
    s += it.key() + "=" + (it->is_string() ? it->get<std::string>() : it->dump());
  }
  return s;
}

Cell parseCell(const json& j) {
  Cell c;
  c.key = text(j, "key");
  c.method = text(j, "method", "?");
  c.options = normalisedOptions(j.value("options", json::object()));
  c.start = static_cast<int>(integer(j, "start", 0));
  c.run = static_cast<int>(integer(j, "run", 0));
  c.status = text(j, "status", "unknown");
  c.message = text(j, "message");
  const auto s = j.find("success");
  c.success = (s != j.end() && s->is_boolean()) ? s->get<bool>() : c.status == "success";
  c.trials = integer(j, "trials", 0);
  c.rollouts = integer(j, "rollouts", 0);
  c.first_success_trial = integer(j, "first_success_trial", -1);
  c.first_success_rollout = integer(j, "first_success_rollout", -1);
  c.wall = number(j, "wall_time_s");
  c.final_distance = number(j, "final_distance");
  c.clearance = number(j, "min_clearance");
  c.reward = number(j, "reward");
  if (const auto h = j.find("reward_history"); h != j.end() && h->is_array()) {
    for (const auto& v : *h) c.history.push_back(v.is_number() ? v.get<double>() : kNaN);
  }
  c.history_stride = std::max(1, static_cast<int>(integer(j, "reward_history_stride", 1)));
  if (const auto p = j.find("hand_path"); p != j.end() && p->is_array()) {
    for (const auto& q : *p) {
      if (q.is_array() && q.size() == 3 && q[0].is_number() && q[1].is_number() && q[2].is_number())
        c.path.push_back({q[0].get<double>(), q[1].get<double>(), q[2].get<double>()});
    }
  }
  if (c.key.empty())
    c.key =
        groupKey(c.method, c.options) + "|" + std::to_string(c.start) + "|" + std::to_string(c.run);
  return c;
}

Results readResults(const std::string& dir) {
  Results r;
  r.path = (fs::path(dir) / "results.jsonl").string();
  std::ifstream in(r.path, std::ios::binary);
  if (!in) throw InputError(r.path + ": cannot open the results file (no results in " + dir + ")");
  bool have_header = false;
  std::set<std::string> keys;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const json j = json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || !j.is_object()) {
      ++r.dropped_lines;
      continue;
    }
    const std::string type = text(j, "type");
    if (type == "header") {
      if (!have_header) {
        r.header = j;
        have_header = true;
      } else {
        ++r.extra_headers;
      }
    } else if (type == "cell") {
      Cell c = parseCell(j);
      if (!keys.insert(c.key).second) {
        ++r.duplicates;  // the same cell twice (concatenated files): keep the first
        continue;
      }
      r.cells.push_back(std::move(c));
    }
  }
  if (r.cells.empty()) throw InputError(r.path + ": no cell record");

  // Groups: the spec's method order first, then the others in order of appearance. A cell may
  // record its method's resolved options (the defaults too), so a spec entry matches the first
  // group of its name whose options include the entry's.
  std::map<std::string, int> index;
  for (auto& c : r.cells) {
    const std::string k = groupKey(c.method, c.options);
    if (!index.count(k)) {
      Group g;
      g.name = c.method;
      g.options = c.options;
      r.groups.push_back(g);
      index[k] = static_cast<int>(r.groups.size()) - 1;
    }
    c.group = index[k];
  }
  std::vector<int> order;
  auto includes = [](const json& all, const json& some) {
    for (auto it = some.begin(); it != some.end(); ++it)
      if (!all.contains(it.key()) || all[it.key()] != *it) return false;
    return true;
  };
  if (r.header.contains("spec") && r.header["spec"].contains("methods") &&
      r.header["spec"]["methods"].is_array()) {
    for (const auto& m : r.header["spec"]["methods"]) {
      const std::string name =
          m.is_string() ? m.get<std::string>() : (m.is_object() ? text(m, "name") : "");
      const json opts =
          m.is_object() ? normalisedOptions(m.value("options", json::object())) : json::object();
      for (size_t g = 0; g < r.groups.size(); ++g) {
        if (r.groups[g].name != name || !includes(r.groups[g].options, opts)) continue;
        if (std::find(order.begin(), order.end(), static_cast<int>(g)) != order.end()) continue;
        order.push_back(static_cast<int>(g));
        break;
      }
    }
  }
  for (size_t g = 0; g < r.groups.size(); ++g)
    if (std::find(order.begin(), order.end(), static_cast<int>(g)) == order.end())
      order.push_back(static_cast<int>(g));
  {
    std::vector<Group> sorted;
    std::vector<int> where(r.groups.size());
    for (size_t k = 0; k < order.size(); ++k) {
      sorted.push_back(r.groups[static_cast<size_t>(order[k])]);
      where[static_cast<size_t>(order[k])] = static_cast<int>(k);
    }
    r.groups = std::move(sorted);
    for (auto& c : r.cells) c.group = where[static_cast<size_t>(c.group)];
  }
  for (const auto& c : r.cells) r.groups[static_cast<size_t>(c.group)].cells.push_back(&c);
  // Labels: the name, plus the options that tell apart the groups of the same name.
  for (auto& g : r.groups) {
    std::set<std::string> differing;
    for (const auto& o : r.groups) {
      if (&o == &g || o.name != g.name) continue;
      for (auto it = g.options.begin(); it != g.options.end(); ++it)
        if (!o.options.contains(it.key()) || o.options[it.key()] != *it) differing.insert(it.key());
      for (auto it = o.options.begin(); it != o.options.end(); ++it)
        if (!g.options.contains(it.key())) differing.insert(it.key());
    }
    g.label = g.name;
    if (differing.empty()) continue;
    json shown = json::object();
    for (const auto& k : differing)
      shown[k] = g.options.contains(k) ? g.options[k] : json("(default)");
    g.label += " [" + optionsText(shown) + "]";
  }

  std::set<int> starts;
  for (const auto& c : r.cells) starts.insert(c.start);
  r.starts.assign(starts.begin(), starts.end());

  double cap = 0.0;
  if (r.header.contains("spec") && r.header["spec"].contains("budget"))
    cap = number(r.header["spec"]["budget"], "trials");
  if (!(cap > 0.0)) {
    cap = 0.0;
    for (const auto& c : r.cells) cap = std::max(cap, static_cast<double>(c.trials));
  }
  r.cap = cap;
  return r;
}

// ---------------------------------------------------------------------------------------------
// Statistics

struct Capped {
  double median = kNaN, mean = kNaN, std = kNaN;
};

double medianOf(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return kNaN;
  double m = 0, mean = 0, s = 0, p = 0;
  describe(std::move(v), m, mean, s, p);
  return m;
}

GroupStats computeStats(const std::string& label, int start,
                        const std::vector<const Cell*>& cells) {
  GroupStats g;
  g.method = label;
  g.start = start;
  g.cells = static_cast<long>(cells.size());
  std::vector<double> trials, rollouts, wall, reward, clearance;
  for (const Cell* c : cells) {
    if (std::isfinite(c->wall)) wall.push_back(c->wall);
    if (!c->success) continue;
    ++g.successes;
    trials.push_back(c->trialsToSuccess());
    rollouts.push_back(c->rolloutsToSuccess());
    reward.push_back(c->reward);
    clearance.push_back(c->clearance);
  }
  g.success_rate =
      g.cells > 0 ? static_cast<double>(g.successes) / static_cast<double>(g.cells) : 0.0;
  double unused = 0.0;
  if (g.successes > 0) {
    describe(trials, g.trials_median, g.trials_mean, g.trials_std, g.trials_p90);
    describe(rollouts, g.rollouts_median, g.rollouts_mean, unused, unused);
  } else {
    g.trials_median = g.trials_mean = g.trials_std = g.trials_p90 = kNaN;
    g.rollouts_median = g.rollouts_mean = kNaN;
  }
  if (!wall.empty()) {
    describe(wall, g.wall_median_s, g.wall_mean_s, unused, unused);
  } else {
    g.wall_median_s = g.wall_mean_s = kNaN;
  }
  g.reward_median = medianOf(reward);
  g.clearance_median = medianOf(clearance);
  return g;
}

Capped cappedStats(const std::vector<const Cell*>& cells, double cap) {
  Capped out;
  // The reference is one rollout, not a search under the trial cap.
  if (cells.empty() || cells.front()->method == kReference) return out;
  std::vector<double> v;
  for (const Cell* c : cells) v.push_back(c->success ? c->trialsToSuccess() : cap);
  double p90 = 0.0;
  describe(v, out.median, out.mean, out.std, p90);
  return out;
}

std::vector<const Cell*> cellsAt(const Group& g, int start) {
  std::vector<const Cell*> out;
  for (const Cell* c : g.cells)
    if (c->start == start) out.push_back(c);
  return out;
}

// Mean trials of the successful cells of g at the given starts (all starts when empty).
GroupStats statsOver(const Group& g, const std::vector<int>& starts) {
  std::vector<const Cell*> cs;
  for (const Cell* c : g.cells)
    if (starts.empty() || std::find(starts.begin(), starts.end(), c->start) != starts.end())
      cs.push_back(c);
  return computeStats(g.label, 0, cs);
}

// ---------------------------------------------------------------------------------------------
// Formatting

std::string fmt(double v, int decimals) {
  if (!std::isfinite(v)) return "–";
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s << std::fixed << std::setprecision(decimals) << v;
  return s.str();
}

std::string sig(double v, int digits) {  // significant digits, for values of any scale
  if (!std::isfinite(v)) return "–";
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s << std::setprecision(digits) << v;
  return s.str();
}

std::string num(double v) {  // for CSV and data files; NaN -> ""
  if (!std::isfinite(v)) return "";
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s << std::setprecision(10) << v;
  return s.str();
}

std::string dat(double v) {  // for gnuplot data files
  if (!std::isfinite(v)) return "NaN";
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s << std::setprecision(9) << v;
  return s.str();
}

json jnum(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string thousands(double v) {
  if (!std::isfinite(v)) return "–";
  std::string s = fmt(std::round(v), 0);
  const bool neg = !s.empty() && s[0] == '-';
  std::string digits = neg ? s.substr(1) : s, out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return (neg ? "-" : "") + out;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

std::string mdEscape(const std::string& s) {
  std::string out;
  for (char ch : s) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

std::string gpString(const std::string& s) {  // a single-quoted gnuplot string
  std::string out = "'";
  for (char ch : s) out += ch == '\'' ? std::string("''") : std::string(1, ch);
  return out + "'";
}

std::string gpDoubleQuoted(
    const std::string& s) {  // a double-quoted gnuplot string; \n breaks lines
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '\n')
      out += "\\n";
    else if (ch == '"' || ch == '\\')
      out += std::string("\\") + ch;
    else
      out += ch;
  }
  return out + "\"";
}

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char ch : s) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

// "1–3, 5, 7–9"
std::string ranges(const std::vector<int>& v) {
  std::string out;
  for (size_t i = 0; i < v.size();) {
    size_t j = i;
    while (j + 1 < v.size() && v[j + 1] == v[j] + 1) ++j;
    if (!out.empty()) out += ", ";
    out += std::to_string(v[i]);
    if (j > i) out += "–" + std::to_string(v[j]);
    i = j + 1;
  }
  return out.empty() ? "none" : out;
}

std::string successText(const GroupStats& g) {
  return std::to_string(g.successes) + "/" + std::to_string(g.cells) + " (" +
         fmt(100.0 * g.success_rate, 1) + "%)";
}

// ---------------------------------------------------------------------------------------------
// Scene (DIR/scene.json) as line segments for the figures

struct SceneDraw {
  bool loaded = false;
  std::string note;  // why it was not loaded, or what was left out
  std::vector<std::vector<Segment>> shapes;
  std::vector<std::string> names;
  std::optional<Point> target;
};

std::optional<Point> point3(const json& j) {
  if (!j.is_array() || j.size() != 3) return std::nullopt;
  for (const auto& v : j)
    if (!v.is_number()) return std::nullopt;
  return Point{j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

Point toPoint(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

std::vector<Segment> boxEdges(const Eigen::Vector3d& c, const Eigen::Vector3d& size,
                              const Eigen::Matrix3d& R) {
  std::vector<Segment> e;
  auto corner = [&](int i) {
    const Eigen::Vector3d local((i & 1 ? 0.5 : -0.5) * size.x(), (i & 2 ? 0.5 : -0.5) * size.y(),
                                (i & 4 ? 0.5 : -0.5) * size.z());
    return toPoint(c + R * local);
  };
  for (int i = 0; i < 8; ++i)
    for (int bit = 1; bit < 8; bit <<= 1)
      if (!(i & bit)) e.emplace_back(corner(i), corner(i | bit));
  return e;
}

// A circle of radius r about c in the plane spanned by a and b (unit, orthogonal).
void circle(std::vector<Segment>& e, const Eigen::Vector3d& c, double r, const Eigen::Vector3d& a,
            const Eigen::Vector3d& b, double from = 0.0, double to = 2.0 * kPi) {
  const int n = 36;
  for (int k = 0; k < n; ++k) {
    const double t0 = from + (to - from) * k / n, t1 = from + (to - from) * (k + 1) / n;
    e.emplace_back(toPoint(c + r * (std::cos(t0) * a + std::sin(t0) * b)),
                   toPoint(c + r * (std::cos(t1) * a + std::sin(t1) * b)));
  }
}

SceneDraw loadScene(const std::string& dir) {
  SceneDraw s;
  const fs::path p = fs::path(dir) / "scene.json";
  if (!fs::exists(p)) {
    s.note = "DIR/scene.json is absent: the obstacles are not drawn";
    return s;
  }
  std::ifstream in(p);
  const json j = json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    s.note = p.string() + " is not valid JSON: the obstacles are not drawn";
    return s;
  }
  s.loaded = true;
  if (j.contains("target")) s.target = point3(j["target"]);
  std::vector<json> shapes;
  if (j.contains("box") && j["box"].is_object()) {
    json b = j["box"];
    b["type"] = "box";
    if (!b.contains("name")) b["name"] = "box";
    shapes.push_back(b);
  }
  if (j.contains("obstacles") && j["obstacles"].is_array())
    for (const auto& o : j["obstacles"]) shapes.push_back(o);
  std::set<std::string> seen;
  std::vector<std::string> left_out;
  for (const auto& o : shapes) {
    if (!o.is_object()) continue;
    const std::string name = text(o, "name", "obstacle");
    const std::string type = text(o, "type", "box");
    const auto c = o.contains("center") ? point3(o["center"]) : std::nullopt;
    if (!c) continue;
    const Eigen::Vector3d center((*c)[0], (*c)[1], (*c)[2]);
    Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
    if (o.contains("rpy"))
      if (const auto r = point3(o["rpy"])) rpy = Eigen::Vector3d((*r)[0], (*r)[1], (*r)[2]);
    const Eigen::Matrix3d R = rpyToRotation(rpy);
    std::vector<Segment> e;
    double extent = 0.0;
    if (type == "box") {
      const auto sz = o.contains("size") ? point3(o["size"]) : std::nullopt;
      if (!sz) continue;
      const Eigen::Vector3d size((*sz)[0], (*sz)[1], (*sz)[2]);
      extent = size.norm() / 2;
      e = boxEdges(center, size, R);
    } else if (type == "sphere") {
      const double r = number(o, "radius");
      if (!(r > 0)) continue;
      extent = r;
      circle(e, center, r, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
      circle(e, center, r, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ());
      circle(e, center, r, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
    } else if (type == "capsule") {
      const double r = number(o, "radius"), len = number(o, "length");
      if (!(r > 0) || !(len >= 0)) continue;
      extent = r + len / 2;
      const Eigen::Vector3d ax = R.col(2), ux = R.col(0), uy = R.col(1);
      const Eigen::Vector3d a = center - 0.5 * len * ax, b = center + 0.5 * len * ax;
      circle(e, a, r, ux, uy);
      circle(e, b, r, ux, uy);
      for (int k = 0; k < 4; ++k) {
        const double t = k * kPi / 2;
        const Eigen::Vector3d d = r * (std::cos(t) * ux + std::sin(t) * uy);
        e.emplace_back(toPoint(a + d), toPoint(b + d));
      }
      circle(e, b, r, ux, ax, 0.0, kPi);
      circle(e, b, r, uy, ax, 0.0, kPi);
      circle(e, a, r, ux, -ax, 0.0, kPi);
      circle(e, a, r, uy, -ax, 0.0, kPi);
    } else {
      continue;
    }
    if (extent > 0.5) {  // a table or a wall: it would dwarf the task
      left_out.push_back(name);
      continue;
    }
    if (!seen.insert(name).second) continue;  // "box" both as the task box and as an obstacle
    s.shapes.push_back(std::move(e));
    s.names.push_back(name);
  }
  if (!left_out.empty()) {
    s.note = "large shapes not drawn:";
    for (const auto& n : left_out) s.note += " " + n;
  }
  return s;
}

// ---------------------------------------------------------------------------------------------
// Figures

const std::array<const char*, 8> kColors = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                            "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
const std::array<const char*, 8> kColorNames = {"blue",   "red",   "green", "purple",
                                                "orange", "brown", "pink",  "cyan"};

bool gnuplotAvailable() {
  if (const char* e = std::getenv("IMITATE_NO_GNUPLOT"); e && *e && std::string(e) != "0")
    return false;
  return std::system("command -v gnuplot >/dev/null 2>&1") == 0;
}

bool hasPngCairo() {
  FILE* p = ::popen("gnuplot -e 'set terminal' </dev/null 2>&1", "r");
  if (!p) return false;
  std::string out;
  char buf[4096];
  size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  ::pclose(p);
  return out.find("pngcairo") != std::string::npos;
}

struct Figure {
  std::string name;     // file stem
  std::string caption;  // markdown caption
  bool rendered = false;
  std::string skipped;  // why it was not made (empty: it was made)
};

class FigureMaker {
 public:
  FigureMaker(const std::string& dir, bool gnuplot)
      : dir_(fs::path(dir) / "figures"), gnuplot_(gnuplot) {
    fs::create_directories(dir_);
    if (gnuplot_) {
      pngcairo_ = hasPngCairo();
      std::ofstream(dir_ / "gnuplot.log", std::ios::trunc) << "";
    }
  }
  const fs::path& dir() const { return dir_; }
  bool gnuplot() const { return gnuplot_; }

  void writeFile(const std::string& file, const std::string& content) const {
    std::ofstream out(dir_ / file, std::ios::trunc);
    out << content;
    if (!out) throw InputError((dir_ / file).string() + ": write failed");
  }

  std::string preamble(const std::string& name, int w, int h) const {
    std::ostringstream s;
    s << "# " << name << ": written by `imitate report`. Edit freely; rerun in this folder with\n"
      << "#   gnuplot -e \"fmt='png'\" " << name << ".gp     (or fmt='svg')\n"
      << "if (!exists(\"fmt\")) fmt = 'png'\n"
      << "set encoding utf8\n"
      << "if (fmt eq 'svg') {\n"
      << "  set terminal svg size " << w << "," << h
      << " dynamic noenhanced font 'Sans,11' background rgb 'white'\n"
      << "  set output '" << name << ".svg'\n"
      << "} else {\n";
    if (pngcairo_)
      s << "  set terminal pngcairo size " << w << "," << h << " noenhanced font 'Sans,11'\n";
    else
      s << "  set terminal png size " << w << "," << h << " noenhanced\n";
    s << "  set output '" << name << ".png'\n"
      << "}\n"
      << "set datafile missing 'NaN'\n";
    return s.str();
  }

  // Writes NAME.gp and renders the PNG and the SVG; true when both exist and are non-empty.
  bool render(const std::string& name, const std::string& script) const {
    writeFile(name + ".gp", script);
    if (!gnuplot_) return false;
    bool ok = true;
    for (const char* f : {"png", "svg"}) {
      const fs::path out = dir_ / (name + "." + f);
      std::error_code ec;
      fs::remove(out, ec);
      const std::string cmd = "cd " + shellQuote(dir_.string()) + " && gnuplot -e \"fmt='" + f +
                              "'\" " + shellQuote(name + ".gp") + " </dev/null >>gnuplot.log 2>&1";
      const int rc = std::system(cmd.c_str());
      ok = ok && rc == 0 && fs::exists(out) && fs::file_size(out) > 0;
    }
    return ok;
  }

 private:
  fs::path dir_;
  bool gnuplot_ = false;
  bool pngcairo_ = false;
};

std::string segmentsData(const std::vector<std::vector<Segment>>& shapes) {
  std::ostringstream s;
  for (const auto& shape : shapes) {
    for (const auto& [a, b] : shape) {
      s << dat(a[0]) << ' ' << dat(a[1]) << ' ' << dat(a[2]) << ' ' << dat(b[0] - a[0]) << ' '
        << dat(b[1] - a[1]) << ' ' << dat(b[2] - a[2]) << '\n';
    }
  }
  return s.str();
}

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

const Cell* pathCell(const Group& g, int start) {
  const Cell* any = nullptr;
  for (const Cell* c : g.cells) {
    if (c->start != start || c->path.empty()) continue;
    if (c->run == 1) return c;
    if (!any) any = c;
  }
  return any;
}

const Group* findGroup(const Results& r, const std::string& name) {
  for (const auto& g : r.groups)
    if (g.name == name) return &g;
  return nullptr;
}

std::vector<const Group*> learningGroups(const Results& r) {
  std::vector<const Group*> out;
  for (const auto& g : r.groups)
    if (!g.reference()) out.push_back(&g);
  return out;
}

// Six starts for Figs. 7 and 8: the paper-like 1, 5, 9, 13, 16, 20 when all are there, else six
// spread evenly over the starts present.
std::vector<int> chosenStarts(const std::vector<int>& starts) {
  const std::vector<int> preferred = {1, 5, 9, 13, 16, 20};
  if (std::all_of(preferred.begin(), preferred.end(), [&](int s) {
        return std::find(starts.begin(), starts.end(), s) != starts.end();
      }))
    return preferred;
  if (starts.size() <= 6) return starts;
  std::vector<int> out;
  const double n = static_cast<double>(starts.size() - 1);
  for (int i = 0; i < 6; ++i) {
    const int k = static_cast<int>(std::lround(i * n / 5.0));
    if (out.empty() || out.back() != starts[static_cast<size_t>(k)])
      out.push_back(starts[static_cast<size_t>(k)]);
  }
  return out;
}

// Starts from which the reference (ds-only) succeeds in every one of its cells there.
std::vector<int> dsSuccessStarts(const Results& r, const Group* ref) {
  std::vector<int> out;
  if (!ref) return out;
  for (int s : r.starts) {
    const auto cs = cellsAt(*ref, s);
    if (!cs.empty() && std::all_of(cs.begin(), cs.end(), [](const Cell* c) { return c->success; }))
      out.push_back(s);
  }
  return out;
}

std::vector<int> dsFailStarts(const Results& r, const Group* ref) {
  std::vector<int> out;
  if (!ref) return out;
  for (int s : r.starts) {
    const auto cs = cellsAt(*ref, s);
    if (!cs.empty() && std::any_of(cs.begin(), cs.end(), [](const Cell* c) { return !c->success; }))
      out.push_back(s);
  }
  return out;
}

// Fig. 3: demonstrations and the GMR profile.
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

// Fig. 5: hand paths of ds-only and of one adapted run, and that run's reward per trial.
Figure figPaths(const FigureMaker& fm, const Results& r, const SceneDraw& scene) {
  Figure f{"fig5_paths", "", false, ""};
  const Group* ref = findGroup(r, kReference);
  const Group* nac = findGroup(r, "nac");
  if (!nac) {
    const auto l = learningGroups(r);
    if (!l.empty()) nac = l.front();
  }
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
    << "      '" << f.name << "_paths.dat' index 1 w l lw 3 lc rgb '" << kColors[0] << "' title "
    << gpString((nac->label) + " (after " + thousands(learned->trialsToSuccess()) + " trials)");
  if (scene.target)
    g << ", \\\n      '" << f.name
      << "_scene.dat' index 1 w p pt 6 ps 2 lw 2 lc rgb '#d62728' title 'target'";
  g << "\n";
  g << "set title 'reward per trial'\nset origin 0.55, 0.04\nset size 0.45, 0.86\nset xlabel "
       "'trial'\n"
       "set ylabel 'reward'\nunset zlabel\nset xtics autofreq\nset ytics autofreq\nset grid\nunset "
       "key\n";
  if (learned->first_success_trial > 0)
    g << "set arrow 1 from " << learned->first_success_trial << ", graph 0 to "
      << learned->first_success_trial << ", graph 1 nohead dt 3 lc rgb '#2ca02c'\n"
      << "set label 1 'first success' at " << learned->first_success_trial
      << ", graph 0.05 right offset -0.5,0 tc rgb '#2ca02c'\n";
  g << "plot '" << f.name << "_reward.dat' u 1:2 w l lw 1.5 lc rgb '" << kColors[0] << "' title "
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
      "; right, that run's reward per trial (the learning stops at the first success).";
  return f;
}

// Fig. 6: mean and std of trials to success per start, one series per learning method.
Figure figTrialsPerStart(const FigureMaker& fm, const Results& r, const std::vector<int>& ds_ok) {
  Figure f{"fig6_trials_per_start", "", false, ""};
  const auto methods = learningGroups(r);
  if (methods.empty()) {
    f.skipped = "no learning method in the results";
    return f;
  }
  std::ostringstream d;
  d << "# start";
  for (const Group* g : methods) d << " | " << g->label << ": mean std successes cells";
  d << "\n";
  for (int s : r.starts) {
    d << s;
    for (const Group* g : methods) {
      const GroupStats st = computeStats(g->label, s, cellsAt(*g, s));
      d << ' ' << dat(st.trials_mean) << ' ' << dat(st.trials_std) << ' ' << st.successes << ' '
        << st.cells;
    }
    d << '\n';
  }
  fm.writeFile(f.name + ".dat", d.str());
  std::ostringstream g;
  g << fm.preamble(f.name, 900, 600);
  g << "set title 'Trials to success per start (mean ± std over the successful runs)'\n"
    << "set xlabel 'start position (1 = lowest)'\nset ylabel 'trials to the first success'\n"
    << "set xrange [" << r.starts.front() - 0.7 << ":" << r.starts.back() + 0.7 << "]\n"
    << "set xtics 1\nset grid ytics\nset key outside top center horizontal\nset yrange [0:*]\n";
  int obj = 1;
  for (int s : ds_ok)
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
  g << "plot ";
  const double m = static_cast<double>(methods.size());
  for (size_t i : shown) {
    const double off = (static_cast<double>(i) - (m - 1) / 2) * 0.18;
    g << (i != shown.front() ? ", \\\n     " : "") << "'" << f.name << ".dat' u ($1+(" << off
      << ")):" << 2 + 4 * i << ":" << 3 + 4 * i << " w yerrorbars pt 7 ps 1 lw 1.5 lc rgb '"
      << kColors[i % kColors.size()] << "' title " << gpString((methods[i]->label));
  }
  if (!ds_ok.empty())
    g << ", \\\n     keyentry w boxes fs solid fc rgb '#e8e8e8' title 'the DS alone succeeds'";
  g << "\n";
  f.rendered = fm.render(f.name, g.str());
  f.caption =
      "Mirrors the paper's Fig. 6: mean and standard deviation of the trials to the first success "
      "at "
      "each start (over the successful runs; failed runs only lower the success counts of the "
      "table), one "
      "series per learning method; shaded starts are those from which the DS alone succeeds.";
  return f;
}

// Fig. 7: hand paths from six starts.
Figure figTrajectories(const FigureMaker& fm, const Results& r, const SceneDraw& scene,
                       const std::vector<int>& six) {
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
  std::ostringstream g;
  const double height = 400.0 * rws + 180.0;  // pixels: 120 at the bottom for the legend
  g << fm.preamble(f.name, 420 * cols + 40, static_cast<int>(height));
  g << "set multiplot layout " << rws << "," << cols << " margins 0.07, 0.98, "
    << dat(120.0 / height) << ", " << dat(1.0 - 55.0 / height) << " spacing 0.07, "
    << dat(75.0 / height) << " title "
    << gpString("Hand paths from " + std::to_string(starts.size()) + " starts")
    << " font 'Sans,13'\n"
    << "set size ratio -1\nset grid\nunset xlabel\nset ylabel 'z [m]'\n"
    << "set xrange [" << dat(smin - pad) << ":" << dat(smax + pad) << "]\n"
    << "set yrange [" << dat(zmin - pad) << ":" << dat(zmax + pad) << "]\n"
    << "unset key\n";
  std::string legend = "DS alone: dashed black";
  for (size_t i = 0; i < methods.size(); ++i)
    legend += "; " + methods[i]->label + " run 1: " + kColorNames[i % kColorNames.size()];
  legend += "\ndotted: that run failed; grey: obstacle edges; circle: target";
  if (proj.short_label != proj.label) legend += "; s: " + proj.label;
  g << "set label 1 " << gpDoubleQuoted(legend) << " at screen 0.5, screen " << dat(28.0 / height)
    << " center font 'Sans,10'\n";
  for (size_t k = 0; k < starts.size(); ++k) {
    std::string title = "start " + std::to_string(starts[k]) + ":";
    for (const auto& [sidx, c] : blocks[k])
      if (sidx >= 0)
        title +=
            " " + methods[static_cast<size_t>(sidx)]->label + (c->success ? " ok," : " failed,");
    if (title.back() == ',') title.pop_back();
    if (k == 1) g << "unset label 1\n";
    if (k == static_cast<size_t>((rws - 1) * cols))
      g << "set xlabel " << gpString(proj.short_label) << " font 'Sans,9'\n";
    g << "set title " << gpString((title)) << " font 'Sans,10'\n";
    g << "plot '" << f.name
      << "_scene.dat' index 0 u 1:2:3:4 w vectors nohead lc rgb '#777777' lw 1 "
      << (k == 0 ? "title 'obstacles'" : "notitle") << ", \\\n     '" << f.name
      << "_scene.dat' index 1 w p pt 6 ps 1.5 lc rgb '#d62728' "
      << (k == 0 ? "title 'target'" : "notitle");
    for (size_t b = 0; b < blocks[k].size(); ++b) {
      const auto [sidx, c] = blocks[k][b];
      g << ", \\\n     '" << f.name << "_paths.dat' index " << block_index[k][b] << " w l ";
      if (sidx < 0)
        g << "dt 2 lw 2 lc rgb 'black' " << (k == 0 ? "title 'DS alone'" : "notitle");
      else
        g << (c->success ? "lw 2 " : "lw 1 dt 3 ") << "lc rgb '"
          << kColors[static_cast<size_t>(sidx) % kColors.size()] << "' "
          << (k == 0 ? "title " + gpString((methods[static_cast<size_t>(sidx)]->label))
                     : std::string("notitle"));
    }
    g << "\n";
  }
  g << "unset multiplot\n";
  f.rendered = fm.render(f.name, g.str());
  f.caption = "Mirrors the paper's Fig. 7: the hand paths from the starts " + ranges(starts) +
              ", projected on the vertical plane through the start towards the target, with the "
              "obstacles' edges; "
              "the DS alone dashed, run 1 of each learning method solid (dotted when that run "
              "failed; the paper "
              "left failed runs out).";
  return f;
}

// Fig. 8: histograms of the trials to success at six starts, failures as a bar at the cap.
Figure figHistograms(const FigureMaker& fm, const Results& r, const std::vector<int>& six) {
  Figure f{"fig8_histograms", "", false, ""};
  const Group* nac = findGroup(r, "nac");
  if (!nac) {
    const auto l = learningGroups(r);
    if (!l.empty()) nac = l.front();
  }
  if (!nac) {
    f.skipped = "no learning method in the results";
    return f;
  }
  std::vector<int> starts;
  for (int s : six)
    if (!cellsAt(*nac, s).empty()) starts.push_back(s);
  if (starts.empty()) {
    f.skipped = "no " + nac->label + " cells at the chosen starts";
    return f;
  }
  const double cap = r.cap > 0 ? r.cap : 1.0;
  const int bins = 20;
  const double w = cap / bins;
  std::ostringstream d;
  d << "# per start two index blocks: histogram (bin centre, count; bin width " << dat(w)
    << ") and the failures (at cap + 2 bin widths)\n";
  std::vector<std::string> titles;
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
      const int b = std::clamp(static_cast<int>((c->trialsToSuccess() - 1e-9) / w), 0, bins - 1);
      most = std::max(most, ++count[static_cast<size_t>(b)]);
    }
    most = std::max(most, fails);
    d << "# start " << s << "\n";
    for (int b = 0; b < bins; ++b)
      d << dat((b + 0.5) * w) << ' ' << count[static_cast<size_t>(b)] << '\n';
    d << "\n\n" << dat(cap + 2 * w) << ' ' << fails << "\n\n\n";
    titles.push_back("start " + std::to_string(s) + ": " +
                     std::to_string(cs.size() - static_cast<size_t>(fails)) + "/" +
                     std::to_string(cs.size()) + " succeeded");
  }
  fm.writeFile(f.name + ".dat", d.str());
  const int cols = starts.size() > 3 ? 3 : static_cast<int>(starts.size());
  const int rws = (static_cast<int>(starts.size()) + cols - 1) / cols;
  std::ostringstream g;
  g << fm.preamble(f.name, 420 * cols + 40, 340 * rws + 80);
  g << "set multiplot layout " << rws << "," << cols << " title "
    << gpString("Trials to success, " + (nac->label) + " (cap " + thousands(cap) +
                "; red: failed within the cap)")
    << " font 'Sans,13'\n"
    << "set style fill solid 0.7 border lc rgb '#333333'\nset boxwidth " << dat(0.9 * w)
    << " absolute\n"
    << "set xrange [0:" << dat(cap + 3 * w) << "]\nset yrange [0:" << most + 0.5
    << "]\nset grid ytics\n"
    << "set xtics 0, " << dat(cap / 4) << ", " << dat(cap)
    << " font 'Sans,9'\nset xtics add ('fail' " << dat(cap + 2 * w) << ")\n"
    << "set arrow 1 from " << dat(cap) << ", graph 0 to " << dat(cap)
    << ", graph 1 nohead dt 2 lc rgb '#999999'\n"
    << "set xlabel 'trials to the first success' font 'Sans,9'\nset ylabel 'runs'\nset ytics "
    << std::max(1, (most + 7) / 8) << "\nunset key\n";
  for (size_t k = 0; k < starts.size(); ++k) {
    g << "set title " << gpString(titles[k]) << " font 'Sans,10'\n"
      << "plot '" << f.name << ".dat' index " << 2 * k << " u 1:2 w boxes lc rgb '" << kColors[0]
      << "', \\\n"
      << "     '' index " << 2 * k + 1 << " u 1:2 w boxes lc rgb '#d62728'\n";
  }
  g << "unset multiplot\n";
  f.rendered = fm.render(f.name, g.str());
  f.caption = "Mirrors the paper's Fig. 8: histograms of the trials to the first success of " +
              nac->label + " at the starts " + ranges(starts) + " (bins of " + thousands(w) +
              " trials); the red bar at the right counts the runs that failed within the cap.";
  return f;
}

// One chart across methods: success rate and median trials / rollouts to success.
Figure figComparison(const FigureMaker& fm, const Results& r, const std::vector<int>& ds_fail) {
  Figure f{"fig_comparison", "", false, ""};
  // "Hard" starts: those where the DS alone fails (all starts when there is no ds-only).
  const bool split = findGroup(r, kReference) && !ds_fail.empty();
  std::ostringstream d;
  d << "# index label success_rate_all_percent success_rate_hard_percent trials_median_hard "
       "rollouts_median_hard\n"
    << "# hard: "
    << (split ? "the starts where the DS alone fails: " + ranges(ds_fail)
              : std::string("all starts"))
    << "\n";
  bool any_median = false;
  for (size_t i = 0; i < r.groups.size(); ++i) {
    const GroupStats all = statsOver(r.groups[i], {});
    const GroupStats hard = split ? statsOver(r.groups[i], ds_fail) : all;
    any_median = any_median || std::isfinite(hard.trials_median);
    d << i << " \"" << r.groups[i].label << "\" " << dat(100.0 * all.success_rate) << ' '
      << dat(100.0 * hard.success_rate) << ' ' << dat(hard.trials_median) << ' '
      << dat(hard.rollouts_median) << '\n';
  }
  fm.writeFile(f.name + ".dat", d.str());
  const std::string hard_text = split ? "where the DS alone fails" : "all starts";
  const int w = std::max(1000, 130 * static_cast<int>(r.groups.size()) * 2 + 200);
  std::ostringstream g;
  g << fm.preamble(f.name, w, 600);
  g << "set multiplot layout 1,2 title 'Methods compared' font 'Sans,13'\n"
    << "set style fill solid 0.75 border lc rgb '#333333'\nset grid ytics\nset key top left font "
       "'Sans,9'\n"
    << "set xrange [-0.6:" << static_cast<double>(r.groups.size()) - 0.4 << "]\n"
    << "set xtics rotate by -30 font 'Sans,9'\n"
    << "set title 'success rate'\nset ylabel 'success rate [%]'\nset yrange [0:115]\nset ytics 0, "
       "20, 100\n";
  if (split) {
    g << "set boxwidth 0.36\n"
      << "plot '" << f.name << ".dat' u ($1-0.19):3:xtic(2) w boxes lc rgb '" << kColors[0]
      << "' title 'all starts', \\\n"
      << "     '' u ($1+0.19):4 w boxes lc rgb '" << kColors[3] << "' title " << gpString(hard_text)
      << ", \\\n"
      << "     '' u ($1-0.19):3:(sprintf('%.0f%%', $3)) w labels offset 0,0.7 font 'Sans,8' "
         "notitle, \\\n"
      << "     '' u ($1+0.19):4:(sprintf('%.0f%%', $4)) w labels offset 0,0.7 font 'Sans,8' "
         "notitle\n";
  } else {
    g << "set boxwidth 0.6\n"
      << "plot '" << f.name << ".dat' u 1:3:xtic(2) w boxes lc rgb '" << kColors[0]
      << "' notitle, \\\n"
      << "     '' u 1:3:(sprintf('%.0f%%', $3)) w labels offset 0,0.7 font 'Sans,9' notitle\n";
  }
  g << "set title "
    << gpString("to the first success, " + hard_text + " (median over the successful runs)")
    << " font 'Sans,10'\nset ylabel 'count (log scale)'\nset ytics autofreq\nset logscale y\nset "
       "boxwidth 0.35\n";
  if (any_median) {
    g << "set yrange [0.8:*]\n"
      << "plot '" << f.name << ".dat' u ($1-0.18):5:xtic(2) w boxes lc rgb '" << kColors[0]
      << "' title 'trials', \\\n"
      << "     '' u ($1+0.18):6 w boxes lc rgb '" << kColors[4] << "' title 'rollouts'\n";
  } else {
    g << "set yrange [1:10]\nset label 1 'no successful run' at graph 0.5, graph 0.5 center\n"
      << "plot '" << f.name << ".dat' u 1:(1):xtic(2) w points pt 0 lc rgb 'white' notitle\n";
  }
  g << "unset multiplot\n";
  f.rendered = fm.render(f.name, g.str());
  f.caption =
      "Across methods (no paper counterpart): left, the success rate" +
      std::string(split ? " over all starts and over the starts where the DS alone fails" : "") +
      "; right, the median trials and rollouts to the first success over the successful runs" +
      (split ? " at the starts where the DS alone fails" : "") + " (log scale).";
  return f;
}

// ---------------------------------------------------------------------------------------------
// Tables

std::string methodTable(const std::vector<GroupStats>& methods, const std::vector<Capped>& capped,
                        double cap) {
  std::ostringstream s;
  s << "| method | cells | success | trials median | trials mean | trials std | trials p90 | "
       "trials mean, "
       "fail = "
    << thousands(cap)
    << " | rollouts median | wall median [s] | reward median | min. clearance median [mm] |\n"
    << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (size_t i = 0; i < methods.size(); ++i) {
    const GroupStats& g = methods[i];
    s << "| " << mdEscape(g.method) << " | " << g.cells << " | " << successText(g) << " | "
      << fmt(g.trials_median, 1) << " | " << fmt(g.trials_mean, 1) << " | " << fmt(g.trials_std, 1)
      << " | " << fmt(g.trials_p90, 1) << " | " << fmt(capped[i].mean, 1) << " | "
      << fmt(g.rollouts_median, 1) << " | " << sig(g.wall_median_s, 3) << " | "
      << sig(g.reward_median, 4) << " | " << sig(1000.0 * g.clearance_median, 3) << " |\n";
  }
  return s.str();
}

std::string perStartTable(const Results& r) {
  const Group* ref = findGroup(r, kReference);
  const auto methods = learningGroups(r);
  std::ostringstream s;
  s << "| start |";
  if (ref) s << " DS alone |";
  for (const Group* g : methods)
    s << ' ' << mdEscape(g->label) << " success | " << mdEscape(g->label) << " trials mean ± std |";
  s << "\n|---:|";
  if (ref) s << ":---:|";
  for (size_t i = 0; i < methods.size(); ++i) s << "---:|---:|";
  s << "\n";
  for (int st : r.starts) {
    s << "| " << st << " |";
    if (ref) {
      const auto cs = cellsAt(*ref, st);
      const long ok = std::count_if(cs.begin(), cs.end(), [](const Cell* c) { return c->success; });
      if (cs.empty())
        s << " – |";
      else if (cs.size() == 1)
        s << (ok ? " success |" : " fail |");
      else
        s << ' ' << ok << '/' << cs.size() << " |";
    }
    for (const Group* g : methods) {
      const GroupStats gs = computeStats(g->label, st, cellsAt(*g, st));
      if (gs.cells == 0) {
        s << " – | – |";
        continue;
      }
      s << ' ' << gs.successes << '/' << gs.cells << " | ";
      if (gs.successes > 0)
        s << fmt(gs.trials_mean, 1) << " ± " << fmt(gs.trials_std, 1) << " |";
      else
        s << "– |";
    }
    s << "\n";
  }
  return s.str();
}

std::string startRegion(int start, const std::vector<int>& starts) {
  if (starts.size() < 3) return "";
  const auto pos =
      static_cast<double>(std::find(starts.begin(), starts.end(), start) - starts.begin());
  const double frac = pos / static_cast<double>(starts.size() - 1);
  return frac < 1.0 / 3 ? "lower" : (frac <= 2.0 / 3 ? "middle" : "upper");
}

std::string regions(const std::vector<int>& some, const std::vector<int>& starts) {
  std::vector<std::string> out;
  for (int s : some) {
    const std::string r = startRegion(s, starts);
    if (!r.empty() && std::find(out.begin(), out.end(), r) == out.end()) out.push_back(r);
  }
  std::string t;
  for (const auto& r : out) t += (t.empty() ? "" : ", ") + r;
  return t;
}

// How hard each start is for one method: the starts where every run failed, and the others
// ranked by the mean trials with failures at the cap (hardest first).
struct Hardness {
  std::vector<int> all_failed;
  std::vector<std::pair<GroupStats, double>> ranked;  // stats, capped mean
};

Hardness hardness(const Results& r, const Group& g) {
  Hardness h;
  for (int s : r.starts) {
    const auto cs = cellsAt(g, s);
    if (cs.empty()) continue;
    const GroupStats st = computeStats(g.label, s, cs);
    if (st.successes == 0)
      h.all_failed.push_back(s);
    else
      h.ranked.emplace_back(st, cappedStats(cs, r.cap).mean);
  }
  std::stable_sort(h.ranked.begin(), h.ranked.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  return h;
}

json statsJson(const GroupStats& g, const Capped& c) {
  return {{"method", g.method},
          {"start", g.start},
          {"cells", g.cells},
          {"successes", g.successes},
          {"success_rate", jnum(g.success_rate)},
          {"trials_median", jnum(g.trials_median)},
          {"trials_mean", jnum(g.trials_mean)},
          {"trials_std", jnum(g.trials_std)},
          {"trials_p90", jnum(g.trials_p90)},
          {"rollouts_median", jnum(g.rollouts_median)},
          {"rollouts_mean", jnum(g.rollouts_mean)},
          {"wall_median_s", jnum(g.wall_median_s)},
          {"wall_mean_s", jnum(g.wall_mean_s)},
          {"reward_median", jnum(g.reward_median)},
          {"clearance_median", jnum(g.clearance_median)},
          {"trials_capped_median", jnum(c.median)},
          {"trials_capped_mean", jnum(c.mean)},
          {"trials_capped_std", jnum(c.std)}};
}

std::string csvRow(const GroupStats& g, const Capped& c) {
  std::ostringstream s;
  s << csvField(g.method) << ',' << g.start << ',' << g.cells << ',' << g.successes << ','
    << num(g.success_rate) << ',' << num(g.trials_median) << ',' << num(g.trials_mean) << ','
    << num(g.trials_std) << ',' << num(g.trials_p90) << ',' << num(g.rollouts_median) << ','
    << num(g.rollouts_mean) << ',' << num(g.wall_median_s) << ',' << num(g.wall_mean_s) << ','
    << num(g.reward_median) << ',' << num(g.clearance_median) << ',' << num(c.median) << ','
    << num(c.mean) << ',' << num(c.std) << '\n';
  return s.str();
}

void writeText(const fs::path& p, const std::string& content) {
  std::ofstream out(p, std::ios::trunc | std::ios::binary);
  out << content;
  if (!out) throw InputError(p.string() + ": write failed");
}

}  // namespace

// ---------------------------------------------------------------------------------------------

void describe(std::vector<double> v, double& median, double& mean, double& std, double& p90) {
  median = mean = std = p90 = 0.0;
  if (v.empty()) return;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  double sum = 0.0;
  for (double x : v) sum += x;
  mean = sum / static_cast<double>(n);
  if (n >= 2) {
    double ss = 0.0;
    for (double x : v) ss += (x - mean) * (x - mean);
    std = std::sqrt(ss / static_cast<double>(n - 1));
  }
  const double rank = 0.9 * static_cast<double>(n - 1);
  const size_t lo = static_cast<size_t>(std::floor(rank));
  const double frac = rank - static_cast<double>(lo);
  p90 = lo + 1 < n ? v[lo] + frac * (v[lo + 1] - v[lo]) : v[lo];
}

ReportOutcome writeReport(const std::string& dir) {
  const Results r = readResults(dir);
  ReportOutcome out;
  const fs::path root(dir);
  out.report_path = (root / "report.md").string();

  // Statistics.
  std::vector<Capped> capped_methods, capped_starts;
  for (const auto& g : r.groups) {
    out.methods.push_back(computeStats(g.label, 0, g.cells));
    capped_methods.push_back(cappedStats(g.cells, r.cap));
  }
  for (const auto& g : r.groups) {
    for (int s : r.starts) {
      const auto cs = cellsAt(g, s);
      if (cs.empty()) continue;
      out.per_start.push_back(computeStats(g.label, s, cs));
      capped_starts.push_back(cappedStats(cs, r.cap));
    }
  }
  out.method_table = methodTable(out.methods, capped_methods, r.cap);

  // summary.csv and summary.json.
  {
    std::ostringstream csv;
    csv << "method,start,cells,successes,success_rate,trials_median,trials_mean,trials_std,trials_"
           "p90,"
           "rollouts_median,rollouts_mean,wall_median_s,wall_mean_s,reward_median,clearance_median,"
           "trials_capped_median,trials_capped_mean,trials_capped_std\n";
    for (size_t i = 0; i < out.methods.size(); ++i)
      csv << csvRow(out.methods[i], capped_methods[i]);
    for (size_t i = 0; i < out.per_start.size(); ++i)
      csv << csvRow(out.per_start[i], capped_starts[i]);
    writeText(root / "summary.csv", csv.str());

    json j;
    j["format"] = "imitate-summary/1";
    j["results"] = r.path;
    for (const char* k :
         {"host", "cpu", "git_revision", "started", "workers", "mpi_ranks", "versions", "spec"})
      j[k] = r.header.contains(k) ? r.header[k] : json(nullptr);
    j["cells"] = r.cells.size();
    j["dropped_lines"] = r.dropped_lines;
    j["duplicate_cells"] = r.duplicates;
    j["trial_cap"] = r.cap;
    j["trials_definition"] =
        "first_success_trial of the successful cells; *_capped_*: failed cells counted as "
        "trial_cap";
    j["methods"] = json::array();
    for (size_t i = 0; i < out.methods.size(); ++i)
      j["methods"].push_back(statsJson(out.methods[i], capped_methods[i]));
    j["per_start"] = json::array();
    for (size_t i = 0; i < out.per_start.size(); ++i)
      j["per_start"].push_back(statsJson(out.per_start[i], capped_starts[i]));
    writeText(root / "summary.json", j.dump(2) + "\n");
  }

  // Analysis for the text.
  const Group* ref = findGroup(r, kReference);
  const std::vector<int> ds_ok = dsSuccessStarts(r, ref), ds_fail = dsFailStarts(r, ref);
  const auto learners = learningGroups(r);
  const Group* nac = findGroup(r, "nac");
  const Group* nods = findGroup(r, "nac-no-ds");

  // Figures.
  const bool gnuplot = gnuplotAvailable();
  std::vector<Figure> figures;
  std::string scene_note;
  {
    FigureMaker fm(dir, gnuplot);
    const SceneDraw scene = loadScene(dir);
    scene_note = scene.note;
    const std::vector<int> six = chosenStarts(r.starts);
    figures.push_back(figProfile(fm, dir));
    figures.push_back(figPaths(fm, r, scene));
    figures.push_back(figTrialsPerStart(fm, r, ds_ok));
    figures.push_back(figTrajectories(fm, r, scene, six));
    figures.push_back(figHistograms(fm, r, six));
    figures.push_back(figComparison(fm, r, ds_fail));
    out.figures = gnuplot && std::any_of(figures.begin(), figures.end(),
                                         [](const Figure& f) { return f.rendered; });
  }

  // report.md
  const json& h = r.header;
  const json spec = h.contains("spec") ? h["spec"] : json::object();
  std::ostringstream md;
  md << "# Experiment report" << (spec.contains("name") ? ": " + text(spec, "name") : std::string())
     << "\n\n";
  md << "Obstacle-aware imitation learning: the reproduction of the paper's box-task statistics "
        "from `"
     << r.path << "` (" << r.cells.size() << " cell records";
  if (r.dropped_lines)
    md << "; " << r.dropped_lines << " line(s) that were not JSON ignored, e.g. a torn last line";
  if (r.duplicates) md << "; " << r.duplicates << " duplicate cell record(s) ignored";
  if (r.extra_headers)
    md << "; the run was resumed " << r.extra_headers << " time(s), the first header is used";
  md << ").\n\n";

  md << "## Provenance\n\n";
  auto field = [&](const char* label, const char* key) {
    md << "- " << label << ": " << (h.contains(key) ? text(h, key) : std::string("unknown"))
       << "\n";
  };
  field("Host", "host");
  field("CPU", "cpu");
  field("Started", "started");
  field("Git revision", "git_revision");
  field("Workers", "workers");
  field("MPI ranks", "mpi_ranks");
  if (h.contains("versions") && h["versions"].is_object()) {
    md << "- Versions:";
    bool first = true;
    for (auto it = h["versions"].begin(); it != h["versions"].end(); ++it) {
      md << (first ? " " : ", ") << it.key() << " "
         << (it->is_string() ? it->get<std::string>() : it->dump());
      first = false;
    }
    md << "\n";
  }
  if (spec.contains("budget")) {
    const json& b = spec["budget"];
    md << "- Budget per cell: " << thousands(number(b, "trials")) << " trials";
    if (number(b, "rollouts") > 0) md << ", " << thousands(number(b, "rollouts")) << " rollouts";
    if (number(b, "wall_time_s") > 0) md << ", " << fmt(number(b, "wall_time_s"), 1) << " s";
    md << "\n";
  }
  md << "- Runs per start and method: "
     << (spec.contains("runs") ? text(spec, "runs") : std::string("unknown")) << "\n";
  md << "- Starts: " << (spec.contains("starts") ? text(spec, "starts") : std::string("unknown"))
     << " (in the results: " << ranges(r.starts) << ", " << r.starts.size() << " starts)\n";
  if (spec.contains("seed")) md << "- Base seed: " << text(spec, "seed") << "\n";
  if (spec.contains("problem"))
    md << "- Problem: " << problemOptionsProvenance(spec["problem"]) << "\n";
  md << "- Methods: ";
  for (size_t i = 0; i < r.groups.size(); ++i)
    md << (i ? ", " : "") << "`" << r.groups[i].name << "`"
       << (r.groups[i].options.empty() ? "" : " (" + optionsText(r.groups[i].options) + ")");
  md << "\n\n";

  md << "## Per method\n\n"
     << "Trials (rollouts) to success: the trial (rollout) of the first success, over the "
        "successful cells; "
        "failed cells count in the success rate only. The column \"trials mean, fail = "
     << thousands(r.cap)
     << "\" counts every failed cell as the cap instead, as the paper's statistics did with their "
        "cap of 10,000 "
        "(summary.csv has its median, mean and std as `trials_capped_*`). Wall time is over all "
        "cells; the "
        "reward (the final rollout's) and the minimum clearance (negative: penetration) over the "
        "successful cells.\n\n"
     << out.method_table << "\n";
  md << "Outcomes by status:\n\n";
  for (const auto& g : r.groups) {
    std::map<std::string, int> st;
    for (const Cell* c : g.cells) ++st[c->status];
    md << "- " << g.label << ":";
    bool first = true;
    for (const auto& [k, v] : st) {
      md << (first ? " " : ", ") << k << " " << v;
      first = false;
    }
    md << "\n";
  }
  md << "\n";

  md << "## Per start (the paper's Fig. 6)\n\n"
     << "Start 1 is the lowest. For each learning method: successful runs / runs, and the mean ± "
        "sample std "
        "of the trials to the first success over the successful runs.\n\n"
     << perStartTable(r) << "\n";

  md << "## Where the DS alone suffices\n\n";
  if (!ref) {
    md << "The results hold no `" << kReference << "` cells.\n\n";
  } else {
    md << "The DS alone (`" << kReference << "`) succeeds from the start"
       << (ds_ok.size() == 1 ? " " : "s ") << ranges(ds_ok) << " and fails from the start"
       << (ds_fail.size() == 1 ? " " : "s ") << ranges(ds_fail) << ".";
    if (!ds_ok.empty() && !ds_fail.empty() && ds_ok.front() > ds_fail.back())
      md << " That is every start from " << ds_ok.front() << " upwards (the paper: 17 and above).";
    md << "\n\n";
  }

  md << "## Hardest starts\n\n"
     << "Ranked by the mean trials to success with every failed run counted as the cap ("
     << thousands(r.cap) << "), so both failures and slow successes count.\n\n";
  for (const Group* g : learners) {
    const Hardness hd = hardness(r, *g);
    md << "- " << g->label << ":";
    if (!hd.all_failed.empty())
      md << " every run failed at the start" << (hd.all_failed.size() == 1 ? " " : "s ")
         << ranges(hd.all_failed)
         << (startRegion(hd.all_failed.front(), r.starts).empty()
                 ? ""
                 : " (" + regions(hd.all_failed, r.starts) + ")")
         << (hd.ranked.empty() ? "" : "; then");
    for (size_t i = 0; i < hd.ranked.size() && i < 3; ++i) {
      const GroupStats& st = hd.ranked[i].first;
      const std::string region = startRegion(st.start, r.starts);
      md << (i ? ";" : "") << " start " << st.start << (region.empty() ? "" : " (" + region + ")")
         << ", " << st.successes << "/" << st.cells << " succeeded, capped mean "
         << fmt(hd.ranked[i].second, 1);
    }
    md << "\n";
  }
  md << "\n";

  md << "## Paper's reference\n\n"
     << "### Conference version (the paper in this repository)\n\n"
     << "| quantity | paper | ours |\n|---|---|---|\n";
  md << "| protocol | 23 starts × 12 runs, cap 10,000 trials | " << r.starts.size() << " starts × "
     << (spec.contains("runs") ? text(spec, "runs") : std::string("?")) << " runs, cap "
     << thousands(r.cap) << " trials |\n";
  {
    std::string ours = "–";
    if (nac) {
      const GroupStats need = statsOver(*nac, ds_fail);
      const GroupStats all = statsOver(*nac, {});
      ours = "nac median " + fmt(all.trials_median, 0) + " over all starts";
      if (ref && !ds_fail.empty())
        ours += ", " + fmt(need.trials_median, 0) + " where the DS alone fails";
    }
    md << "| typical trials to success (Fig. 5) | about 750 | " << ours << " |\n";
  }
  md << "| starts where the DS alone succeeds | 17 and above | "
     << (ref ? ranges(ds_ok) : std::string("–")) << " |\n";
  {
    std::string ours;
    for (const Group* g : learners) {
      const Hardness hd = hardness(r, *g);
      std::string t;
      if (!hd.all_failed.empty()) {
        const std::string reg = regions(hd.all_failed, r.starts);
        t = "every run failed at " + ranges(hd.all_failed) + (reg.empty() ? "" : " (" + reg + ")");
      }
      if (!hd.ranked.empty()) {
        const int st = hd.ranked.front().first.start;
        const std::string reg = startRegion(st, r.starts);
        t += (t.empty() ? "start " : ", then start ") + std::to_string(st) +
             (reg.empty() ? "" : " (" + reg + ")");
      }
      if (!t.empty()) ours += (ours.empty() ? "" : "; ") + g->label + ": " + t;
    }
    md << "| hardest starts | the middle ones (text; Fig. 6's caption says the lower ones) | "
       << (ours.empty() ? "–" : ours) << " |\n";
  }
  {
    std::string ours = "–";
    if (nac) {
      int with_fail = 0, n = 0;
      std::vector<int> all_ok;
      const std::vector<int>& consider = (ref && !ds_fail.empty()) ? ds_fail : r.starts;
      for (int s : consider) {
        const auto cs = cellsAt(*nac, s);
        if (cs.empty()) continue;
        ++n;
        if (std::any_of(cs.begin(), cs.end(), [](const Cell* c) { return !c->success; }))
          ++with_fail;
        else
          all_ok.push_back(s);
      }
      ours = "nac: " + std::to_string(with_fail) + " of " + std::to_string(n) + " starts" +
             ((ref && !ds_fail.empty()) ? " where the DS alone fails" : "") +
             " (every run succeeded at: " + ranges(all_ok) + ")";
    }
    md << "| starts with at least one run failing within the cap (Fig. 8) | every start | " << ours
       << " |\n\n";
  }
  md << "### Journal version (Advanced Robotics 2007; 22 runs per start, cap 100,000)\n\n"
     << "| quantity | paper | ours |\n|---|---|---|\n";
  {
    const GroupStats a = nac ? statsOver(*nac, {}) : GroupStats{};
    md << "| trials to a first success | about 330 | "
       << (nac ? "nac mean " + fmt(a.trials_mean, 0) + ", median " + fmt(a.trials_median, 0)
               : std::string("–"))
       << " |\n";
    md << "| trials to convergence | 1,370 | not measured (the learning stops at the first "
          "success) |\n";
    const GroupStats b = nods ? statsOver(*nods, {}) : GroupStats{};
    const double ratio = (nac && nods && a.trials_mean > 0) ? b.trials_mean / a.trials_mean : kNaN;
    md << "| mean trials, DS + RL | 1,253 | "
       << (nac ? "nac " + fmt(a.trials_mean, 1) : std::string("–")) << " |\n";
    md << "| mean trials, RL without the DS | 3,495 | "
       << (nods ? "nac-no-ds " + fmt(b.trials_mean, 1) : std::string("–")) << " |\n";
    md << "| ratio (without DS / with DS) | 2.8 (3,495 / 1,253 = 2.79) | ";
    if (std::isfinite(ratio))
      md << fmt(ratio, 2) << " over the successful runs";
    else
      md << "– over the successful runs ("
         << (nac && nods ? "a method without success" : "nac or nac-no-ds absent") << ")";
    if (nac && nods) {
      const Capped ca = cappedStats(nac->cells, r.cap), cb = cappedStats(nods->cells, r.cap);
      md << "; " << fmt(ca.mean > 0 ? cb.mean / ca.mean : kNaN, 2) << " with failures at the cap";
      if (ref && !ds_fail.empty()) {
        const GroupStats na = statsOver(*nac, ds_fail), nb = statsOver(*nods, ds_fail);
        md << "; " << fmt(na.trials_mean > 0 ? nb.trials_mean / na.trials_mean : kNaN, 2)
           << " at the starts where the DS alone fails";
      }
    }
    md << " |\n\n";
    md << "Our success rates beside these: "
       << (nac ? "nac " + successText(a) : std::string("nac –")) << ", "
       << (nods ? "nac-no-ds " + successText(b) : std::string("nac-no-ds –")) << ".\n\n";
  }

  md << "## Figures\n\n";
  if (!gnuplot) {
    md << "gnuplot was not found (or IMITATE_NO_GNUPLOT is set): the figures were skipped. Their "
          "data and gnuplot scripts are in `figures/`; render them there with "
          "`gnuplot -e \"fmt='png'\" <name>.gp` (or `fmt='svg'`).\n\n";
  }
  if (!scene_note.empty()) md << "Scene: " << scene_note << ".\n\n";
  for (const auto& f : figures) {
    if (!f.skipped.empty()) {
      md << "- `" << f.name << "` skipped: " << f.skipped << ".\n\n";
      continue;
    }
    if (!gnuplot) continue;
    if (!f.rendered) {
      md << "- `" << f.name
         << "`: gnuplot failed (see `figures/gnuplot.log`; the script is `figures/" << f.name
         << ".gp`).\n\n";
      continue;
    }
    md << "![" << f.name << "](figures/" << f.name << ".png)\n\n*" << f.caption
       << "* (SVG: `figures/" << f.name << ".svg`)\n\n";
  }
  writeText(out.report_path, md.str());
  return out;
}

}  // namespace imitate
