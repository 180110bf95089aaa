// Grouping the cell records of results.jsonl for the report (results.hpp).
#include "results.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <utility>

#include "imitate/core/error.hpp"
#include "imitate/experiments/results_reader.hpp"

namespace imitate::report {

namespace fs = std::filesystem;

double number(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return kNaN;
  return it->get<double>();
}

std::string text(const json& j, const char* key, const std::string& fallback) {
  const auto it = j.find(key);
  if (it == j.end()) return fallback;
  if (it->is_string()) return it->get<std::string>();
  if (it->is_null()) return fallback;
  return it->dump();
}

std::string optionsText(const json& o) {
  std::string s;
  for (auto it = o.begin(); it != o.end(); ++it) {
    if (!s.empty()) s += ", ";
    s += it.key() + "=" + (it->is_string() ? it->get<std::string>() : it->dump());
  }
  return s;
}

namespace {

long integer(const json& j, const char* key, long fallback) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return fallback;
  return static_cast<long>(it->get<double>());
}

json normalisedOptions(const json& o) { return o.is_object() ? o : json::object(); }

std::string groupKey(const std::string& name, const json& options) {
  return name + "|" + normalisedOptions(options).dump();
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
  c.family = text(j, "family");
  c.arm = text(j, "arm");
  c.instance = text(j, "instance");
  c.fidelity = number(j, "fidelity_rms");
  c.path_length = number(j, "hand_path_length");
  if (const auto p = j.find("reward_parts"); p != j.end() && p->is_object())
    c.deviation = number(*p, "deviation");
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

}  // namespace

Results loadResults(const std::string& dir) {
  Results r;
  r.path = (fs::path(dir) / "results.jsonl").string();
  if (!fs::exists(r.path))
    throw InputError(r.path + ": cannot open the results file (no results in " + dir + ")");
  // The report reads what it can: a stray line is counted (summary.json, report.md), not fatal.
  const StoredResults stored = readResults(r.path, OnBadLine::kSkip);
  r.dropped_lines = stored.droppedLines();
  r.extra_headers = stored.extra_headers;
  if (!stored.header.empty()) r.header = json::parse(stored.header);
  std::set<std::string> keys;
  for (const ResultsLine& line : stored.records) {
    Cell c = parseCell(json::parse(line.text));
    if (!keys.insert(c.key).second) {
      ++r.duplicates;  // the same cell twice (concatenated files): keep the first
      continue;
    }
    r.cells.push_back(std::move(c));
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

}  // namespace imitate::report
