#!/usr/bin/env python3
"""Runs `imitate adapt` for methods x starts x seeds and prints a markdown table:
success rate, median and mean trials (and rollouts) to success, median wall time per run.
With --property NAME (repeatable) also the median of that Summary property over all runs
(e.g. planning_time_s or ompl.planning_time_s for the OMPL methods); --continue runs to the
budget instead of stopping at the first success. Any method `imitate adapt --method` knows
works (NAC and its variants, the pagmo, NLopt, Ipopt and OMPL baselines, ompl+nac).
A development tool for the closing notes; the experiment harness supersedes it."""
import argparse, concurrent.futures as cf, json, statistics, subprocess, sys

ap = argparse.ArgumentParser()
ap.add_argument("--imitate", default="build/release/experiments/imitate")
ap.add_argument("--methods", default="nac,nac-shared,nac-no-ds")
ap.add_argument("--starts", default="5,12,16")
ap.add_argument("--seeds", type=int, default=12)
ap.add_argument("--budget", type=int, default=10000)
ap.add_argument("--jobs", type=int, default=2)
ap.add_argument("--set", action="append", default=[])
ap.add_argument("--json", help="write every summary here")
ap.add_argument("--continue", dest="keep_going", action="store_true", help="do not stop at the first success")
ap.add_argument("--property", action="append", default=[], help="also print the median of this Summary property")
a = ap.parse_args()

def run(m, s, seed):
    cmd = [a.imitate, "adapt", "--method", m, "--start-index", str(s), "--seed", str(seed), "--budget", str(a.budget)]
    for kv in a.set:
        cmd += ["--set", kv]
    if a.keep_going:
        cmd.append("--continue")
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        return {"method": m, "start": s, "seed": seed, "error": p.stderr.strip()}
    d = json.loads(p.stdout)
    d["start"] = s
    return d

def props(rs):
    out = ""
    for p in a.property:
        v = [r["properties"][p] for r in rs if p in r.get("properties", {})]
        out += f" {statistics.median(v):.4g} |" if v else " - |"
    return out

cells = [(m, s, seed) for m in a.methods.split(",") for s in map(int, a.starts.split(",")) for seed in range(1, a.seeds + 1)]
with cf.ThreadPoolExecutor(a.jobs) as ex:
    results = list(ex.map(lambda c: run(*c), cells))
if a.json:
    json.dump(results, open(a.json, "w"), indent=1)
print("| method | start | success | median trials | mean trials | median rollouts | median wall s | median reward |" + "".join(f" median {p} |" for p in a.property))
print("|---|---|---|---|---|---|---|---|" + "---|" * len(a.property))
for m in a.methods.split(","):
    for s in list(map(int, a.starts.split(","))) + ["all"]:
        rs = [r for r in results if r["method"] == m and (s == "all" or r["start"] == s)]
        errs = [r for r in rs if "error" in r]
        ok = [r for r in rs if r.get("success")]
        tr = [r["trials"] for r in ok]
        ro = [r["rollouts"] for r in ok]
        wt = [r["wall_time_s"] for r in rs if "wall_time_s" in r]
        rw = [r["reward"] for r in ok if r.get("reward") is not None]
        f = lambda v, fn: f"{fn(v):.0f}" if v else "-"
        print(f"| {m} | {s} | {len(ok)}/{len(rs)}{' (' + str(len(errs)) + ' errors)' if errs else ''} | {f(tr, statistics.median)} | {f(tr, statistics.mean)} | {f(ro, statistics.median)} | {statistics.median(wt) if wt else float('nan'):.3f} | {statistics.median(rw) if rw else float('nan'):.3f} |" + props(rs))
for r in results:
    if "error" in r:
        print("error:", r["method"], r["start"], r["seed"], r["error"][:200], file=sys.stderr)
