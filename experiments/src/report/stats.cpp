// Statistics of the report (stats.hpp) and describe() of report.hpp.
#include "stats.hpp"

#include <algorithm>
#include <cmath>

namespace imitate::report {

namespace {

double medianOf(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return kNaN;
  double m = 0, mean = 0, s = 0, p = 0;
  describe(std::move(v), m, mean, s, p);
  return m;
}

}  // namespace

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

GroupStats statsOver(const Group& g, const std::vector<int>& starts) {
  std::vector<const Cell*> cs;
  for (const Cell* c : g.cells)
    if (starts.empty() || std::find(starts.begin(), starts.end(), c->start) != starts.end())
      cs.push_back(c);
  return computeStats(g.label, 0, cs);
}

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

const Group* mainLearner(const Results& r) {
  if (const Group* nac = findGroup(r, "nac")) return nac;
  const auto l = learningGroups(r);
  return l.empty() ? nullptr : l.front();
}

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

}  // namespace imitate::report

namespace imitate {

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

}  // namespace imitate
