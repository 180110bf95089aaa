"""solve() for every registered method: a small budget is honoured, the summary is whole, the
same seed gives the same result, and unknown methods and options raise listing the valid ones."""

import numpy as np
import pytest

import imitate

STATUSES = {"success", "budget_exhausted", "time_limit", "converged", "invalid_start",
            "invalid_goal", "no_solution", "failure", "cancelled", "stalled"}


def small_options(name):
    if name.startswith("ompl:"):
        return {"planning_time": 0.2, "simplify_time": 0.05}
    if name == "ompl+nac":
        return {"planning_time": 0.2, "ompl.simplify_time": 0.05}
    return None


@pytest.mark.parametrize("name", imitate.methods())
def test_every_method_runs_within_its_budget(paper_problem, name):
    # Ipopt's trial is an accepted iterate, and each costs a finite-difference gradient
    # (2 x 24 + 1 rollouts): 12 rollouts buy none.
    budget = 60 if name == "ipopt" else 12
    s = imitate.solve(paper_problem, name, budget=budget, seed=3, options=small_options(name))
    assert s.method.split(":")[0] == name.split(":")[0]
    assert s.status in STATUSES, s.status
    assert 1 <= s.trials <= budget, s.message
    assert s.rollouts <= budget
    assert len(s.history["reward"]) == s.trials
    assert s.history["trial"][0] == 1
    assert s.best_params.shape == (paper_problem.parameter_count,)
    assert np.isfinite(s.best_reward)
    assert s.rollout is not None and s.trajectory["q"].shape[1] == paper_problem.dim
    assert s.success == (s.first_success_trial > 0)
    if s.success:
        assert s.rollout.success and s.history["success"][s.first_success_trial - 1]


def test_the_same_seed_gives_the_same_result(paper_problem):
    a = imitate.solve(paper_problem, "cmaes", budget=200, seed=11)
    b = imitate.solve(paper_problem, "cmaes", budget=200, seed=11)
    c = imitate.solve(paper_problem, "cmaes", budget=200, seed=12)
    assert a.trials == b.trials and a.seed == 11
    np.testing.assert_array_equal(a.best_params, b.best_params)
    np.testing.assert_array_equal(a.history["reward"], b.history["reward"])
    assert not np.array_equal(a.history["reward"], c.history["reward"])


def test_a_success_is_a_success_of_the_problem(paper_problem):
    s = imitate.solve(paper_problem, "cmaes", budget=2000, seed=1)
    assert s.success and s.status == "success"
    r = paper_problem.evaluate(s.best_params)
    assert r.success and r.reward == s.rollout.reward


def test_a_method_needing_other_problem_options_gets_them(paper_problem):
    s = imitate.solve(paper_problem, "nac-no-ds", budget=5, seed=1)
    assert s.trials == 5
    none = imitate.Problem(options={"contact": "none"})
    with pytest.raises(ValueError, match="needs a problem with a contact model"):
        imitate.solve(none, "ompl:RRTConnect:projected", budget=5)


def test_continue_after_success_and_caps(paper_problem):
    free = imitate.Problem(start=20)
    s = imitate.solve(free, "pibb", budget=30, seed=1, stop_at_success=False)
    assert s.trials == 30 and s.success
    t = imitate.solve(paper_problem, "cmaes", budget=100000, seed=1, max_time=1e-9)
    assert t.status == "time_limit" and t.trials == 0


def test_bad_method_names_and_options_raise(paper_problem):
    with pytest.raises(ValueError, match="unknown method 'foo'; valid: ds-only, nac"):
        imitate.solve(paper_problem, "foo")
    with pytest.raises(ValueError, match="unknown option 'sigma' for nac; valid:"):
        imitate.solve(paper_problem, "nac", options={"sigma": 1})
    with pytest.raises(ValueError, match="exploration"):
        imitate.solve(paper_problem, "nac", options={"exploration": -1.0})
    with pytest.raises(ValueError, match="max_trials"):
        imitate.solve(paper_problem, "nac", budget=0)
    with pytest.raises(TypeError):
        imitate.solve(paper_problem, "nac", options={"exploration": None})


def test_ctrl_c_cancels_a_long_solve_and_batch(paper_problem):
    import _thread
    import threading
    import time

    for work in (lambda: imitate.solve(paper_problem, "nac", budget=10**9, seed=1,
                                       stop_at_success=False),
                 lambda: paper_problem.evaluate_batch(
                     np.tile(paper_problem.initial_parameters, (300_000, 1)), threads=2)):
        timer = threading.Timer(0.3, _thread.interrupt_main)
        timer.start()
        t0 = time.perf_counter()
        with pytest.raises(KeyboardInterrupt):
            work()
        timer.join()
        assert time.perf_counter() - t0 < 10.0
    # The problem still works afterwards.
    assert imitate.solve(paper_problem, "cmaes", budget=5, seed=1).trials == 5
