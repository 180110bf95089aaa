"""imitate: obstacle-aware imitation learning, from Python.

A robot arm learns a reaching movement from demonstrations (a GMM over time and joint
velocities, GMR modulating a spring-damper dynamical system); when an obstacle blocks it, a
method (eNAC, CMA-ES, NLopt, Ipopt, OMPL, ...) adapts the GMM's velocity means.

Arrays are NumPy float64, one row per sample: a trajectory's postures have shape (N + 1, n), a
demonstration's samples (M, d), a parameter vector (K * n,), a batch of them (B, K * n).

    import imitate
    problem = imitate.Problem(scene="paper", start=1)
    rollout = problem.evaluate(problem.initial_parameters)
    summary = imitate.solve(problem, method="cmaes", budget=500, seed=1)

Errors: bad input raises ValueError with the library's message (naming the file, line or
field), a missing file FileNotFoundError, a wrong type TypeError.
"""

import json as _json

import numpy as _numpy  # noqa: F401  (fail at import, not at the first array, without NumPy)
import operator as _operator
import os as _os

from ._imitate import (  # noqa: F401
    __version__,
    Arm,
    Demonstrations,
    Model,
    Problem,
    Rollout,
    Scene,
    SolutionLibrary,
    Summary,
    gmr,
    learn,
    methods,
    problem_option_names,
    solve,
    synthetic_demos,
    write_report,
)

__all__ = [
    "__version__", "Arm", "Demonstrations", "Model", "Problem", "Rollout", "Scene", "Summary",
    "check", "gmr", "learn", "load_results", "methods", "problem_option_names", "read_demos",
    "run_experiment", "run_transfer", "scene_from_dict", "solve", "SolutionLibrary",
    "synthetic_demos", "write_demos", "write_report",
]


def read_demos(path):
    """The demonstrations of a CSV file (columns demo, t, then one per dimension)."""
    return Demonstrations.read(_os.fspath(path))


def write_demos(demos, path):
    """Writes demonstrations (a Demonstrations or a list of (t, x) pairs) as CSV."""
    if not isinstance(demos, Demonstrations):
        demos = Demonstrations(list(demos))
    demos.write(_os.fspath(path))


def scene_from_dict(d, base_dir=""):
    """A Scene from a dict with the keys of the scene YAML (JSON is YAML)."""
    if not isinstance(d, dict):
        raise TypeError("scene_from_dict: expected a dict, got %s" % type(d).__name__)
    return Scene.from_yaml(_json.dumps(d), "<dict>", _os.fspath(base_dir))


Scene.from_dict = staticmethod(scene_from_dict)


def check(scene, q):
    """The arm at posture q (n,) in the scene (a Scene, path, built-in name or dict): whether it
    collides (with obstacles or itself), the smallest signed distance, the nearest link and
    obstacle, every shape in world coordinates. A dict."""
    return _as_scene(scene).check(q)


def _as_scene(scene):
    if isinstance(scene, Scene):
        return scene
    if isinstance(scene, dict):
        return scene_from_dict(scene)
    if isinstance(scene, (str, _os.PathLike)):
        name = _os.fspath(scene)
        if name in Scene.builtin_names() and not _os.path.exists(name):
            return Scene.builtin(name)
        return Scene.load(name)
    raise TypeError("scene: expected an imitate.Scene, a path, a built-in name or a dict")


def run_experiment(spec=None, out=None, jobs=0, resume=False, quick=False, report=True,
                   progress=False):
    """Runs an experiment: methods x starts x runs cells on `jobs` threads (0: one per core),
    appending each finished cell to out/results.jsonl, then (report=True) writes the report.

    spec: None (the built-in paper protocol), a spec YAML path, or a dict with the spec's keys
    (relative paths in it resolve against the working directory). quick: the spec's quick variant. resume: skip the cells already
    in out/results.jsonl. The same seed gives the same records for any jobs. Returns a dict of
    counts, the wall time and the paths written."""
    if out is None:
        raise ValueError("out: expected a results directory")
    path, text, base = "", "", ""
    if isinstance(spec, dict):
        text, base = _json.dumps(spec), _os.getcwd()
    elif spec is not None:
        path = _os.fspath(spec)
    jobs = _operator.index(jobs)  # an integer; TypeError for 2.5 or "2"
    if not 0 <= jobs <= 1024:
        raise ValueError("jobs: expected an integer in [0, 1024], got %d" % jobs)
    return _imitate._run_experiment(path, text, base, _os.fspath(out), jobs, bool(resume),
                                    bool(quick), bool(report), bool(progress))


def run_transfer(spec, out, jobs=0, quick=False, min_library=10, same_method_library=False):
    """Reuse when the obstacle moves (`imitate suite transfer`): each instance of the suite
    spec's families learned cold and warm-started from the solutions of the instances before it.
    Writes out/transfer.md, transfer.jsonl, transfer.csv and library.jsonl (SolutionLibrary.load
    reads it); returns a dict with the rows (one per run), the wall time and those paths."""
    jobs = _operator.index(jobs)
    if not 0 <= jobs <= 1024:
        raise ValueError("jobs: expected an integer in [0, 1024], got %d" % jobs)
    return _imitate._run_transfer(_os.fspath(spec), _os.fspath(out), jobs, bool(quick),
                                  _operator.index(min_library), bool(same_method_library))


def load_results(dir, with_header=False):
    """The cell records of dir/results.jsonl as a list of dicts, one per finished cell, in file
    order (a torn last line from a killed run is left out). with_header=True returns
    (header, records), the header being the experiment's description (a dict, or None)."""
    header, records, _dropped = _imitate._read_results(_os.fspath(dir))
    out = [_json.loads(r) for r in records]
    if with_header:
        return (_json.loads(header) if header else None), out
    return out


from . import _imitate  # noqa: E402
