#!/usr/bin/python3
"""Reference optimisers against the project's methods of the same name (issue 17, section 1).

Drives `imitate evaluate` (one long-lived process per start: JSON lines in, JSON lines out) with
outside implementations of three algorithms and counts the evaluations up to and including the
first successful one (the answer's "success" field), with a cap:

  COBYLA       scipy.optimize.minimize(method="COBYLA"), rhobeg = STEP; scipy 1.10's COBYLA
               takes no bounds, so the box is passed as 2P linear inequality constraints
               (NLopt's COBYLA has it as bounds). tol (the final trust radius) 1e-4.
  Nelder-Mead  scipy.optimize.minimize(method="Nelder-Mead", bounds=box), initial simplex
               x0 and x0 + STEP e_i (x0 - STEP e_i where that leaves the box); scipy's
               xatol = fatol = 1e-4.
  CMA-ES       the `cmaes` package (Debian python3-cmaes) CMA(mean=x0, sigma=STEP,
               bounds=box), its default population 4 + floor(3 ln P); or, without the
               package, a plain (mu/mu_w, lambda) CMA-ES written below (same defaults,
               samples clipped into the box).

STEP is a fraction of the box width: the box is `imitate problem`'s suggested bounds, the
model's means +- bound_radius (1 rad/s), width 2 rad/s; the default fraction 0.25 ("a quarter
of the box", CMA-ES's usual rule sigma0 = width / 4) gives STEP = 0.5 rad/s; the default also
runs 0.125 (a quarter of the radius, 0.25 rad/s), a table row each (--step-fractions).

Start points, each method as the project starts it:
  COBYLA, Nelder-Mead: the means plus N(0, 0.02^2) per parameter (the project's NLopt
      init_perturbation), clipped into the box, drawn from numpy's generator seeded k (not the
      project's draws: the same amount, other numbers).
  CMA-ES: the means themselves, evaluated first (the project's cmaes also spends its first
      trial on the means); seed k drives the sampling.
An algorithm that stops on its own tolerance before success counts as a failure, as the
project's methods do (no restarts on either side, except that the project's cmaes restarts
when pagmo reaches its xtol; that is its documented behaviour).

Ours: `imitate adapt --method M --start-index S --seed k --budget CAP`, field
first_success_trial (-1: no success), with the project's defaults; --ours-set ALG=key=value
(repeatable) passes `--set key=value` to that algorithm's runs, to try other settings, e.g.
the defaults before they were scaled to the box (README, Baseline defaults):
--ours-set COBYLA=initial_step=0.1 --ours-set Nelder-Mead=initial_step=0.1
--ours-set CMA-ES=isotropic=false.

The table: per start and algorithm, the median evaluations to success with failures counted at
the cap, and the success count, for the reference and ours, and ours / reference.
A measurement for the closing notes, not a test (it takes minutes). Run from the work tree
root, after building: /usr/bin/python3 scripts/compare_reference_optimizers.py
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
import scipy
import scipy.optimize

try:
    import cmaes as cmaes_pkg
except ImportError:  # the package is optional: a plain CMA-ES below stands in for it
    cmaes_pkg = None

OURS = {"COBYLA": "nlopt:LN_COBYLA", "Nelder-Mead": "nlopt:LN_NELDERMEAD", "CMA-ES": "cmaes"}


class Stop(Exception):
    """Ends a reference run: at the first success or at the cap."""


class Evaluator:
    """One `imitate evaluate` process; counts evaluations and raises Stop at success / cap."""

    def __init__(self, imitate, start, extra):
        self.proc = subprocess.Popen([imitate, "evaluate", "--start-index", str(start)] + extra,
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True,
                                     bufsize=1)
        self.reset(1)

    def reset(self, cap):
        self.cap, self.count, self.first_success = cap, 0, None

    def batch(self, xs):
        """Scores the points in order; stops (Stop) right after the first success or the cap."""
        xs = list(xs)[: self.cap - self.count]
        for x in xs:
            self.proc.stdin.write(json.dumps([float(v) for v in x]) + "\n")
        self.proc.stdin.flush()
        fs = []
        for _ in xs:
            answer = json.loads(self.proc.stdout.readline())
            if "error" in answer:
                raise RuntimeError("imitate evaluate: " + answer["error"])
            self.count += 1
            fs.append(-answer["reward"])
            if answer["success"] and self.first_success is None:
                self.first_success = self.count
        if self.first_success is not None or self.count >= self.cap:
            raise Stop()
        return fs

    def __call__(self, x):
        return self.batch([x])[0]

    def close(self):
        self.proc.stdin.close()
        self.proc.wait()


# The paper protocol's DS options (experiments/specs/paper.yaml): the starts' calibration (the DS
# alone fails from 1-16) and the README's table are for them, not the library defaults.
PAPER_FLAGS = ["--dt=0.02", "--alpha=8", "--beta=2", "--horizon=fixed", "--settle-time=1"]


def problem_description(imitate, start, extra):
    with tempfile.NamedTemporaryFile(suffix=".json") as f:
        subprocess.run([imitate, "problem", "--start-index", str(start), "--out", f.name] + extra,
                       check=True, stdout=subprocess.DEVNULL)
        p = json.load(open(f.name))["parameters"]
    return np.array(p["initial"]), np.array(p["lower"]), np.array(p["upper"])


def run_cobyla(ev, x0, lo, hi, step, cap):
    box = {"type": "ineq", "fun": lambda x: np.concatenate([x - lo, hi - x])}
    # Stop, raised inside the Fortran callback, makes f2py print two lines on stderr: hide them.
    saved = os.dup(2)
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), 2)
            scipy.optimize.minimize(ev, x0, method="COBYLA", constraints=[box],
                                    options={"rhobeg": step, "maxiter": cap, "tol": 1e-4})
    finally:
        os.dup2(saved, 2)
        os.close(saved)


def run_nelder_mead(ev, x0, lo, hi, step, cap):
    simplex = [x0.copy()]
    for i in range(len(x0)):
        v = x0.copy()
        v[i] = v[i] + step if v[i] + step <= hi[i] else v[i] - step
        simplex.append(v)
    scipy.optimize.minimize(ev, x0, method="Nelder-Mead", bounds=list(zip(lo, hi)),
                            options={"initial_simplex": np.array(simplex), "maxfev": cap,
                                     "maxiter": cap, "xatol": 1e-4, "fatol": 1e-4})


def plain_cmaes(ev, x0, lo, hi, sigma, seed):
    """(mu/mu_w, lambda)-CMA-ES with the standard defaults (Hansen, 'The CMA Evolution
    Strategy: A Tutorial', 2016), samples clipped into the box. Runs until ev raises Stop."""
    rng = np.random.default_rng(seed)
    n = len(x0)
    lam = 4 + int(3 * math.log(n))
    mu = lam // 2
    w = np.log(mu + 0.5) - np.log(np.arange(1, mu + 1))
    w /= w.sum()
    mueff = 1.0 / (w ** 2).sum()
    cc = (4 + mueff / n) / (n + 4 + 2 * mueff / n)
    cs = (mueff + 2) / (n + mueff + 5)
    c1 = 2 / ((n + 1.3) ** 2 + mueff)
    cmu = min(1 - c1, 2 * (mueff - 2 + 1 / mueff) / ((n + 2) ** 2 + mueff))
    damps = 1 + 2 * max(0, math.sqrt((mueff - 1) / (n + 1)) - 1) + cs
    chin = math.sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n))
    m, C, pc, ps, g = x0.copy(), np.eye(n), np.zeros(n), np.zeros(n), 0
    while True:
        d2, B = np.linalg.eigh(C)
        D = np.sqrt(np.maximum(d2, 1e-20))
        z = rng.standard_normal((lam, n))
        y = z @ (B * D).T
        xs = np.clip(m + sigma * y, lo, hi)
        y = (xs - m) / sigma  # the steps actually taken
        f = np.array(ev.batch(xs))
        order = np.argsort(f)[:mu]
        yw = w @ y[order]
        m = m + sigma * yw
        invsqrtC = B @ np.diag(1 / D) @ B.T
        ps = (1 - cs) * ps + math.sqrt(cs * (2 - cs) * mueff) * invsqrtC @ yw
        g += 1
        hsig = np.linalg.norm(ps) / math.sqrt(1 - (1 - cs) ** (2 * g)) / chin < 1.4 + 2 / (n + 1)
        pc = (1 - cc) * pc + hsig * math.sqrt(cc * (2 - cc) * mueff) * yw
        C = ((1 - c1 - cmu) * C + c1 * (np.outer(pc, pc) + (1 - hsig) * cc * (2 - cc) * C)
             + cmu * (y[order].T * w) @ y[order])
        sigma *= math.exp((cs / damps) * (np.linalg.norm(ps) / chin - 1))


def run_cmaes(ev, x0, lo, hi, step, seed):
    ev(x0)  # the means first, as the project's cmaes
    if cmaes_pkg is None:
        plain_cmaes(ev, x0, lo, hi, step, seed)
        return
    opt = cmaes_pkg.CMA(mean=x0.copy(), sigma=step, bounds=np.stack([lo, hi], axis=1), seed=seed)
    while True:
        xs = [opt.ask() for _ in range(opt.population_size)]
        fs = ev.batch(xs)
        opt.tell(list(zip(xs, fs)))
        if opt.should_stop():
            return


def reference(ev, algorithm, x_means, lo, hi, step, seed, cap, perturbation):
    ev.reset(cap)
    rng = np.random.default_rng(seed)
    x0 = np.clip(x_means + perturbation * rng.standard_normal(len(x_means)), lo, hi)
    try:
        if algorithm == "COBYLA":
            run_cobyla(ev, x0, lo, hi, step, cap)
        elif algorithm == "Nelder-Mead":
            run_nelder_mead(ev, x0, lo, hi, step, cap)
        else:
            run_cmaes(ev, x_means.copy(), lo, hi, step, seed)
    except Stop:
        pass
    return ev.first_success


def ours(imitate, algorithm, start, seed, cap, extra, sets):
    cmd = [imitate, "adapt", "--method", OURS[algorithm], "--start-index", str(start), "--seed",
           str(seed), "--budget", str(cap)] + extra
    for kv in sets:
        cmd += ["--set", kv]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    k = json.loads(out)["first_success_trial"]
    return k if k > 0 else None


def median_at_cap(results, cap):
    return statistics.median([cap if r is None else r for r in results])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--imitate", default="build/release/experiments/imitate")
    ap.add_argument("--starts", default="1,8,16", help="1-based starts (DS-failing: 1-16)")
    ap.add_argument("--seeds", type=int, default=10, help="seeds 1..N")
    ap.add_argument("--cap", type=int, default=2000, help="evaluations per run")
    ap.add_argument("--algorithms", default="COBYLA,Nelder-Mead,CMA-ES")
    ap.add_argument("--step-fractions", default="0.25,0.125",
                    help="reference initial step / sigma as fractions of the box width, "
                         "comma-separated (one table row each)")
    ap.add_argument("--perturbation", type=float, default=0.02,
                    help="std of the start perturbation of COBYLA / Nelder-Mead [rad/s]")
    ap.add_argument("--problem-flag", action="append", default=[],
                    help="extra flag for imitate problem/evaluate/adapt, e.g. --problem-flag=--contact=penalty")
    ap.add_argument("--library-defaults", action="store_true",
                    help="use the library's DS defaults instead of the paper protocol's "
                         "(" + " ".join(PAPER_FLAGS) + ", the calibration the README table "
                         "was measured with)")
    ap.add_argument("--ours-set", action="append", default=[], metavar="ALG=KEY=VALUE",
                    help="--set KEY=VALUE for the project's runs of ALG (default: none)")
    ap.add_argument("--json", help="write every run's count here")
    a = ap.parse_args()
    if not a.library_defaults:
        a.problem_flag = PAPER_FLAGS + a.problem_flag
    starts = [int(s) for s in a.starts.split(",")]
    algorithms = a.algorithms.split(",")
    fractions = [float(f) for f in a.step_fractions.split(",")]
    ours_sets = {alg: [] for alg in algorithms}
    for item in a.ours_set:
        alg, _, kv = item.partition("=")
        if alg not in ours_sets or "=" not in kv:
            ap.error(f"--ours-set {item}: expected ALG=KEY=VALUE with ALG one of {algorithms}")
        ours_sets[alg].append(kv)
    seeds = range(1, a.seeds + 1)
    t0 = time.time()
    print(f"# scipy {scipy.__version__}; CMA-ES: "
          f"{'cmaes ' + cmaes_pkg.__version__ if cmaes_pkg else 'the plain one in this script'}; "
          f"cap {a.cap}; seeds 1-{a.seeds}; reference step = {a.step_fractions} x box width; "
          f"ours: {a.ours_set or 'defaults'}",
          file=sys.stderr)
    rows, record = [], []
    for start in starts:
        x_means, lo, hi = problem_description(a.imitate, start, a.problem_flag)
        width = float(np.median(hi - lo))
        ev = Evaluator(a.imitate, start, a.problem_flag)
        for alg in algorithms:
            our = [ours(a.imitate, alg, start, k, a.cap, a.problem_flag, ours_sets[alg])
                   for k in seeds]
            om = median_at_cap(our, a.cap)
            for fraction in fractions:
                step = fraction * width
                ref = [reference(ev, alg, x_means, lo, hi, step, k, a.cap, a.perturbation)
                       for k in seeds]
                rm = median_at_cap(ref, a.cap)
                rows.append((start, alg, step, rm, sum(r is not None for r in ref), om,
                             sum(r is not None for r in our), om / rm))
                record.append({"start": start, "algorithm": alg, "step": step, "reference": ref,
                               "ours": our})
                print(f"# start {start} {alg} step {step:g}: reference {ref}, ours {our} "
                      f"({time.time() - t0:.0f} s)", file=sys.stderr)
        ev.close()
    n = a.seeds
    print(f"| start | algorithm | ref step | ref median evals | ref successes | ours median evals "
          f"| ours successes | ours / ref |")
    print("|---|---|---|---|---|---|---|---|")
    for start, alg, step, rm, rs, om, os_, ratio in rows:
        print(f"| {start} | {alg} | {step:g} | {rm:g} | {rs}/{n} | {om:g} | {os_}/{n} "
              f"| {ratio:.2f} |")
    print(f"\nmedians count a run without success at the cap ({a.cap}); "
          f"total {time.time() - t0:.0f} s")
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"cap": a.cap, "step_fractions": fractions, "ours_set": a.ours_set,
                       "runs": record}, f)


if __name__ == "__main__":
    main()
