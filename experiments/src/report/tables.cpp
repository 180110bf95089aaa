// The report's tables (tables.hpp).
#include "tables.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "format.hpp"

namespace imitate::report {

using nlohmann::json;

namespace {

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

}  // namespace

Summary summarize(const Results& r) {
  Summary out;
  for (const auto& g : r.groups) {
    out.methods.push_back(computeStats(g.label, 0, g.cells));
    out.capped_methods.push_back(cappedStats(g.cells, r.cap));
  }
  for (const auto& g : r.groups) {
    for (int s : r.starts) {
      const auto cs = cellsAt(g, s);
      if (cs.empty()) continue;
      out.per_start.push_back(computeStats(g.label, s, cs));
      out.capped_starts.push_back(cappedStats(cs, r.cap));
    }
  }
  return out;
}

std::string methodTable(const Summary& summary, double cap) {
  const std::vector<GroupStats>& methods = summary.methods;
  const std::vector<Capped>& capped = summary.capped_methods;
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

void writeSummaryCsv(const std::filesystem::path& path, const Summary& s) {
  std::ostringstream csv;
  csv << "method,start,cells,successes,success_rate,trials_median,trials_mean,trials_std,trials_"
         "p90,"
         "rollouts_median,rollouts_mean,wall_median_s,wall_mean_s,reward_median,clearance_median,"
         "trials_capped_median,trials_capped_mean,trials_capped_std\n";
  for (size_t i = 0; i < s.methods.size(); ++i) csv << csvRow(s.methods[i], s.capped_methods[i]);
  for (size_t i = 0; i < s.per_start.size(); ++i) csv << csvRow(s.per_start[i], s.capped_starts[i]);
  writeText(path, csv.str());
}

void writeSummaryJson(const std::filesystem::path& path, const Results& r, const Summary& s) {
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
  for (size_t i = 0; i < s.methods.size(); ++i)
    j["methods"].push_back(statsJson(s.methods[i], s.capped_methods[i]));
  j["per_start"] = json::array();
  for (size_t i = 0; i < s.per_start.size(); ++i)
    j["per_start"].push_back(statsJson(s.per_start[i], s.capped_starts[i]));
  writeText(path, j.dump(2) + "\n");
}

}  // namespace imitate::report
