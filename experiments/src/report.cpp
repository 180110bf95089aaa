// The report of an experiment directory (see report.hpp): report.md, written from the parts in
// report/ — the results grouped (results), their statistics (stats), the tables and the summary
// files (tables, format), the figures (figures, gnuplot, plot_style, scene_draw) and the paper's
// reference numbers (paper_reference, paper_section).
//
// Trials to success are the first_success_trial of the successful cells; failed cells count in
// the success rate only. The "capped" columns count every failed cell as the trial cap (the
// header's budget.trials, else the largest trial count seen), as the paper's cap of 10,000 did.
// Statistics over no successful cell are NaN (empty in the CSV, null in the JSON, "–" in the
// markdown).
#include "imitate/experiments/report.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "imitate/experiments/paper_reference.hpp"
#include "problem_options_json.hpp"
#include "report/figures.hpp"
#include "report/format.hpp"
#include "report/paper_section.hpp"
#include "report/results.hpp"
#include "report/stats.hpp"
#include "report/suite_report.hpp"
#include "report/tables.hpp"

namespace imitate {

using namespace report;  // NOLINT: this file is the report's top
namespace fs = std::filesystem;

ReportOutcome writeReport(const std::string& dir) {
  const PaperReference& paper = builtinPaperReference();
  const Results r = loadResults(dir);
  if (isSuiteResults(r)) return writeSuiteReport(dir, r);
  ReportOutcome out;
  const fs::path root(dir);
  out.report_path = (root / "report.md").string();

  const Summary summary = summarize(r);
  out.methods = summary.methods;
  out.per_start = summary.per_start;
  out.method_table = methodTable(summary, r.cap);
  writeSummaryCsv(root / "summary.csv", summary);
  writeSummaryJson(root / "summary.json", r, summary);

  // Analysis for the text.
  const Group* ref = findGroup(r, kReference);
  const std::vector<int> ds_ok = dsSuccessStarts(r, ref), ds_fail = dsFailStarts(r, ref);
  const auto learners = learningGroups(r);

  // Figures.
  const bool gnuplot = gnuplotAvailable();
  std::vector<Figure> figures;
  std::string scene_note;
  {
    const FigureMaker fm(dir, gnuplot);
    const SceneDraw scene = loadSceneDraw(dir);
    scene_note = scene.note;
    const FigureInputs in{fm, r, scene, groupStyles(r), ds_ok, ds_fail, chosenStarts(r.starts)};
    figures.push_back(figProfile(fm, dir));
    figures.push_back(figPaths(in));
    figures.push_back(figTrialsPerStart(in));
    figures.push_back(figTrajectories(in));
    figures.push_back(figHistograms(in));
    figures.push_back(figComparison(in));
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
      md << " That is every start from " << ds_ok.front()
         << " upwards (the paper: " << paper.conference.ds_alone_succeeds_from << " and above).";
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

  md << paperSection(r, paper, ds_ok, ds_fail);

  md << "## Figures\n\n";
  if (!gnuplot) {
    md << "gnuplot was not found (or IMITATE_NO_GNUPLOT is set): the figures were skipped. Their "
          "data and gnuplot scripts are in `figures/`; render them there with "
          "`gnuplot -e \"fmt='png'\" <name>.gp` (or `fmt='svg'`).\n\n";
  }
  if (!scene_note.empty()) md << "Scene: " << scene_note << ".\n\n";
  md << report::figureList(figures, gnuplot);
  writeText(out.report_path, md.str());
  return out;
}

}  // namespace imitate
