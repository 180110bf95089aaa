"""An outside optimiser on the imitate Problem, in process: SciPy's COBYLA (or Nelder-Mead)
minimises -reward over the GMM's velocity means, stopping at the first successful rollout.
Then the library's own COBYLA (NLopt's, `imitate.solve(problem, "nlopt:LN_COBYLA")`) runs on
the same problem, from the same box and with the same initial step, for comparison.

    PYTHONPATH=build/release/python python3 examples/python/scipy_optimiser.py --start 1

The parameters are the K x n velocity means, flattened row-major to a vector of K*n. Both
optimisers stay in the box of the initial means +- 1 rad/s (problem.bounds(1.0)) and start
with a step (rhobeg, NLopt's initial_step) of a quarter of the box's width.

--seed S perturbs the start point: the optimisers start from the model's own means plus
Gaussian noise of std 0.02 rad/s per parameter (the std of the library's init_perturbation),
clipped to the box. The SciPy run draws the noise from numpy.random.default_rng(S); the
library draws its own from its generator seeded with S, so the two start from different
points. --seed 0 starts both from the model's means unperturbed (the same point).
"""

import argparse
import time

import numpy as np
import scipy.optimize

import imitate

PERTURBATION = 0.02  # std of the start perturbation [rad/s]; the library's default too


class _Stop(Exception):
    """Raised from the objective to end SciPy's run: a success, or the budget spent."""


def scipy_minimise(problem, method, x0, lower, upper, rhobeg, max_evals):
    """Runs scipy.optimize.minimize on -reward. Returns (evaluations, rollout, why, seconds):
    the first successful rollout, or the best one if none succeeded, and why the run ended."""
    evaluations = 0
    best = None

    def objective(x):
        nonlocal evaluations, best
        if evaluations == max_evals:
            raise _Stop("budget")
        evaluations += 1
        rollout = problem.evaluate(x)
        if best is None or rollout.success or rollout.reward > best.reward:
            best = rollout
        if rollout.success:
            raise _Stop("success")
        return -rollout.reward

    t0 = time.perf_counter()
    try:
        if method == "COBYLA":
            # SciPy 1.10's COBYLA takes no bounds: the box is its inequality constraints.
            # Its Fortran core prints "capi_return is NULL / Call-back ... failed." on stderr
            # when the objective raises; that is the early stop, not an error.
            box = {"type": "ineq", "fun": lambda x: np.concatenate([x - lower, upper - x])}
            result = scipy.optimize.minimize(objective, x0, method="COBYLA", constraints=[box],
                                             options={"rhobeg": rhobeg, "maxiter": max_evals})
        else:
            # SciPy's default simplex steps 5% of each coordinate (tiny for means near 0):
            # take rhobeg along each axis instead.
            simplex = np.clip(np.vstack([x0, x0 + rhobeg * np.eye(x0.size)]), lower, upper)
            result = scipy.optimize.minimize(objective, x0, method="Nelder-Mead",
                                             bounds=list(zip(lower, upper)),
                                             options={"initial_simplex": simplex,
                                                      "maxfev": max_evals})
        why = "scipy: " + result.message  # SciPy's own stop: converged, or its limit
    except _Stop as stop:
        why = str(stop)
    return evaluations, best, why, time.perf_counter() - t0


def line(name, evaluations, rollout, seconds, why=""):
    """One summary line. A collided rollout of the default contact model ('block') stops just
    before the contact, so its min clearance is small but positive: read collided too."""
    yes_no = {True: "yes", False: "no"}
    text = ("%-18s evaluations %4d, success %-3s, final distance %.4f rad, "
            "min clearance %.3f mm, collided %-3s, %.3f s" %
            (name + ":", evaluations, yes_no[rollout.success], rollout.final_distance,
             1000.0 * rollout.min_clearance, yes_no[rollout.collided], seconds))
    return text + (" (stop: %s)" % why if why else "")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scene", default="paper",
                        help="a built-in scene (paper, panda) or a scene YAML (default: paper)")
    parser.add_argument("--start", type=int, default=1,
                        help="1-based start index on the scene's start line (default: 1)")
    parser.add_argument("--method", choices=["COBYLA", "Nelder-Mead"], default="COBYLA",
                        help="the SciPy method (default: COBYLA)")
    parser.add_argument("--max-evals", type=int, default=2000,
                        help="the budget of rollouts of each optimiser (default: 2000)")
    parser.add_argument("--seed", type=int, default=1,
                        help="perturbation of the start point: means + N(0, 0.02^2) per "
                             "parameter, clipped to the box; 0: none (default: 1)")
    args = parser.parse_args()
    if args.max_evals < 1:
        parser.error("--max-evals: expected an integer >= 1")
    if args.seed < 0:
        parser.error("--seed: expected an integer >= 0")

    problem = imitate.Problem(scene=args.scene, start=args.start)
    lower, upper = problem.bounds(1.0)
    rhobeg = 0.25 * float(np.min(upper - lower))
    x0 = problem.initial_parameters
    if args.seed > 0:
        noise = np.random.default_rng(args.seed).standard_normal(problem.parameter_count)
        x0 = np.clip(x0 + PERTURBATION * noise, lower, upper)
    print("problem: scene %s, start %d, %d parameters (%d x %d means), box +-1 rad/s, "
          "rhobeg %.2f rad/s, seed %d" % (args.scene, args.start, problem.parameter_count,
                                          problem.components, problem.dim, rhobeg, args.seed))
    t0 = time.perf_counter()
    ds = problem.evaluate(problem.initial_parameters)  # the model's own means: no adaptation
    print(line("DS alone", 1, ds, time.perf_counter() - t0))

    evaluations, rollout, why, seconds = scipy_minimise(problem, args.method, x0, lower, upper,
                                                        rhobeg, args.max_evals)
    print(line("scipy " + args.method, evaluations, rollout, seconds, why))

    summary = imitate.solve(problem, "nlopt:LN_COBYLA", budget=args.max_evals, seed=args.seed,
                            options={"bound_radius": 1.0, "initial_step": rhobeg,
                                     "init_perturbation": PERTURBATION if args.seed else 0.0})
    print(line("nlopt:LN_COBYLA", summary.trials, summary.rollout, summary.wall_time_s,
               summary.status))


if __name__ == "__main__":
    main()
