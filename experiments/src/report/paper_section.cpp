// The report's "Paper's reference" section (paper_section.hpp): the paper's numbers, from
// specs/paper_reference.yaml, beside ours.
#include "paper_section.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "format.hpp"
#include "stats.hpp"

namespace imitate::report {

std::string paperSection(const Results& r, const PaperReference& paper,
                         const std::vector<int>& ds_ok, const std::vector<int>& ds_fail) {
  const json spec = r.header.contains("spec") ? r.header["spec"] : json::object();
  const Group* ref = findGroup(r, kReference);
  const auto learners = learningGroups(r);
  const Group* nac = findGroup(r, "nac");
  const Group* nods = findGroup(r, "nac-no-ds");
  std::ostringstream md;
  const auto& pc = paper.conference;
  const auto& pj = paper.journal;
  md << "## Paper's reference\n\n"
     << "### " << pc.title << " (" << pc.venue << ")\n\n"
     << "| quantity | paper | ours |\n|---|---|---|\n";
  md << "| protocol | " << pc.starts << " starts × " << pc.runs << " runs, cap "
     << thousands(pc.trial_cap) << " trials | " << r.starts.size() << " starts × "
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
    md << "| typical trials to success (Fig. 5) | about " << thousands(pc.typical_trials_to_success)
       << " | " << ours << " |\n";
  }
  md << "| starts where the DS alone succeeds | " << pc.ds_alone_succeeds_from << " and above | "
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
    md << "| hardest starts | " << pc.hardest_starts << " | " << (ours.empty() ? "–" : ours)
       << " |\n";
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
    md << "| starts with at least one run failing within the cap (Fig. 8) | "
       << pc.starts_with_a_failing_run << " | " << ours << " |\n\n";
  }
  md << "### " << pj.title << " (" << pj.venue << "; " << pj.runs << " runs per start, cap "
     << thousands(pj.trial_cap) << ")\n\n"
     << "| quantity | paper | ours |\n|---|---|---|\n";
  {
    const GroupStats a = nac ? statsOver(*nac, {}) : GroupStats{};
    md << "| trials to a first success | about " << thousands(pj.trials_to_first_success) << " | "
       << (nac ? "nac mean " + fmt(a.trials_mean, 0) + ", median " + fmt(a.trials_median, 0)
               : std::string("–"))
       << " |\n";
    md << "| trials to convergence | " << thousands(pj.trials_to_convergence)
       << " | not measured (the learning stops at the first success) |\n";
    const GroupStats b = nods ? statsOver(*nods, {}) : GroupStats{};
    const double ratio = (nac && nods && a.trials_mean > 0) ? b.trials_mean / a.trials_mean : kNaN;
    md << "| mean trials, DS + RL | " << thousands(pj.mean_trials_ds_rl) << " | "
       << (nac ? "nac " + fmt(a.trials_mean, 1) : std::string("–")) << " |\n";
    md << "| mean trials, RL without the DS | " << thousands(pj.mean_trials_rl_without_ds) << " | "
       << (nods ? "nac-no-ds " + fmt(b.trials_mean, 1) : std::string("–")) << " |\n";
    md << "| ratio (without DS / with DS) | " << sig(pj.ratio_without_to_with_ds, 3) << " ("
       << thousands(pj.mean_trials_rl_without_ds) << " / " << thousands(pj.mean_trials_ds_rl)
       << " = " << fmt(pj.mean_trials_rl_without_ds / pj.mean_trials_ds_rl, 2) << ") | ";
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

  return md.str();
}

}  // namespace imitate::report
