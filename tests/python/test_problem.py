"""Problems from Python: evaluate() equals `imitate evaluate` bit for bit, evaluate_batch on two
threads equals the sequential loop, the GIL is released during a batch, and bad input raises
with the expected shape or the option named."""

import json
import math
import threading
import time

import numpy as np
import pytest

import imitate


def perturbed(problem, count, seed, scale=0.3):
    rng = np.random.default_rng(seed)
    return problem.initial_parameters + scale * rng.standard_normal((count, problem.parameter_count))


def test_evaluate_equals_the_cli_bit_for_bit(cli, tmp_path):
    path = tmp_path / "p.json"
    cli(["problem", "--scene", "paper", "--start-index", "3", "--contact", "penalty", "--c3", "50",
         "--out", str(path)])
    problem = imitate.Problem.load(str(path))
    direct = imitate.Problem(scene="paper", start=3, options={"contact": "penalty", "c3": 50})
    assert problem.hash == direct.hash
    X = perturbed(problem, 12, seed=4)
    lines = "".join(json.dumps({"id": i, "params": list(map(float, x))}) + "\n"
                    for i, x in enumerate(X))
    answers = [json.loads(l) for l in cli(["evaluate", "--problem", str(path)], input=lines)
               .stdout.splitlines()]
    assert len(answers) == 12
    for x, a in zip(X, answers):
        for p in (problem, direct):
            r = p.evaluate(x)
            assert r.reward == a["reward"]
            assert r.reward_parts == a["parts"]
            assert r.final_distance == a["final_distance"]
            assert r.success == a["success"] and r.collided == a["collided"]
            if a["min_clearance"] is None:
                assert math.isinf(r.min_clearance)
            else:
                assert r.min_clearance == a["min_clearance"]


def test_batch_on_two_threads_equals_the_sequential_loop(paper_problem):
    X = perturbed(paper_problem, 64, seed=1)
    batch = paper_problem.evaluate_batch(X, threads=2)
    assert set(batch) == {"reward", "success", "final_distance", "min_clearance", "collided"}
    for key in batch:
        assert batch[key].shape == (64,)
    for i, x in enumerate(X):
        r = paper_problem.evaluate(x)
        assert batch["reward"][i] == r.reward
        assert batch["final_distance"][i] == r.final_distance
        assert batch["min_clearance"][i] == r.min_clearance
        assert bool(batch["success"][i]) == r.success
        assert bool(batch["collided"][i]) == r.collided
    one = paper_problem.evaluate_batch(X, threads=1)
    np.testing.assert_array_equal(one["reward"], batch["reward"])
    empty = paper_problem.evaluate_batch(np.zeros((0, paper_problem.parameter_count)))
    assert empty["reward"].shape == (0,)


def test_the_gil_is_released_during_a_batch(paper_problem):
    X = perturbed(paper_problem, 6000, seed=2)
    ticks = []
    running = threading.Event()
    done = threading.Event()

    def counter():
        running.set()
        while not done.is_set():
            ticks.append(time.perf_counter())

    t = threading.Thread(target=counter)
    t.start()
    running.wait()
    t0 = time.perf_counter()
    paper_problem.evaluate_batch(X, threads=1)
    t1 = time.perf_counter()
    done.set()
    t.join()
    during = [x for x in ticks if t0 < x < t1]
    # Held GIL: the counter would get at most a few switch intervals' worth of ticks.
    assert t1 - t0 > 0.02
    assert len(during) > 1000, (len(during), t1 - t0)


def test_the_rollout_has_its_trajectory_hand_and_scores(paper_problem):
    r = paper_problem.evaluate(paper_problem.initial_parameters)
    n, N = paper_problem.dim, paper_problem.steps
    traj = r.trajectory
    assert traj["q"].shape == (N + 1, n) and traj["dq"].shape == (N + 1, n)
    assert traj["t"].shape == (N + 1,)
    np.testing.assert_array_equal(traj["q"][0], paper_problem.start)
    assert r.hand.shape == (N + 1, 3)
    np.testing.assert_allclose(r.hand[-1], paper_problem.arm.fk(traj["q"][-1]), atol=1e-12)
    assert not r.success  # the DS alone fails from start 1 of the paper's scene
    assert r.reward == pytest.approx(sum(r.reward_parts.values()), abs=1e-12)
    assert r.final_distance == pytest.approx(np.linalg.norm(traj["q"][-1] - paper_problem.goal))
    assert r.steps == N  # blocked: the converge horizon runs to its cap
    # A start the DS succeeds from (21-23 under the library defaults; 17-23 with the paper's
    # options): its own trajectory, scored as a path, is the rollout.
    free = imitate.Problem(scene="paper", start=23)
    ds = free.evaluate(free.initial_parameters)
    assert ds.success
    # The converge horizon (the default) ended it early; the trajectory is the used steps.
    assert ds.steps < free.steps and ds.trajectory["q"].shape == (ds.steps + 1, free.dim)
    assert ds.hand.shape == (ds.steps + 1, 3)
    paper = imitate.Problem(scene="paper", start=17,
                            options={"dt": 0.02, "alpha": 8, "beta": 2, "horizon": "fixed",
                                     "settle_time": 1})
    ps = paper.evaluate(paper.initial_parameters)
    assert ps.success and ps.steps == paper.steps and ps.trajectory["q"].shape[0] == paper.steps + 1
    again = free.evaluate_path(ds.trajectory["q"])
    assert again.final_distance == ds.final_distance and again.success
    np.testing.assert_array_equal(again.trajectory["q"], ds.trajectory["q"])
    assert paper_problem.profile(paper_problem.initial_parameters).shape == (N, n)
    np.testing.assert_array_equal(paper_problem.profile(paper_problem.initial_parameters),
                                  paper_problem.first_profile)
    lo, hi = paper_problem.bounds(0.5)
    np.testing.assert_allclose(hi - lo, 1.0)
    assert paper_problem.exploration_covariance(0).shape == (n, n)
    assert len(paper_problem.parameter_names) == paper_problem.parameter_count


def test_describe_and_load_round_trip(paper_problem, tmp_path):
    path = tmp_path / "p.json"
    path.write_text(paper_problem.describe())
    back = imitate.Problem.load(str(path))
    assert back.hash == paper_problem.hash
    x = perturbed(paper_problem, 1, seed=9)[0]
    assert back.evaluate(x).reward == paper_problem.evaluate(x).reward


def test_the_panda_and_the_pure_ds(tmp_path):
    panda = imitate.Problem(scene="panda", start=1)
    assert panda.dim == 7 and panda.parameter_count == panda.components * 7
    assert panda.evaluate(panda.initial_parameters).hand.shape[1] == 3
    model = panda.model
    pure = imitate.Problem(model=model, start=np.zeros(7), goal=0.1 * np.ones(7), use_arm=False)
    r = pure.evaluate(pure.initial_parameters)
    assert r.hand is None and math.isinf(r.min_clearance)
    assert pure.scene is None and pure.arm is None


def test_bad_input_raises_with_a_clear_message(paper_problem, tmp_path):
    p = paper_problem
    with pytest.raises(ValueError, match=r"x: expected shape \(24,\), got \(23,\)"):
        p.evaluate(np.zeros(23))
    x = p.initial_parameters.copy()
    x[5] = np.nan
    with pytest.raises(ValueError, match=r"x\[5\] is NaN"):
        p.evaluate(x)
    with pytest.raises(ValueError, match=r"X: expected shape \(N, 24\)"):
        p.evaluate_batch(np.zeros((3, 23)))
    with pytest.raises(ValueError, match=r"X: expected shape \(N, 24\)"):
        p.evaluate_batch(np.zeros(24))
    X = perturbed(p, 4, seed=1)
    X[2, 7] = np.inf
    with pytest.raises(ValueError, match=r"X\[2, 7\] is not finite"):
        p.evaluate_batch(X, threads=2)
    with pytest.raises(ValueError, match=r"exploration: expected shape \(%d, 4\)" % p.steps):
        p.evaluate(p.initial_parameters, exploration=np.zeros((3, 4)))
    with pytest.raises(ValueError, match="unknown option 'settle' for problem; valid: .*settle_time"):
        imitate.Problem(options={"settle": 1.0})
    with pytest.raises(ValueError, match="settle_time"):
        imitate.Problem(options={"settle_time": -1.0})
    with pytest.raises(ValueError, match="contact"):
        imitate.Problem(options={"contact": "bounce"})
    with pytest.raises(ValueError, match="NaN"):
        imitate.Problem(options={"alpha": float("nan")})
    with pytest.raises(TypeError):
        imitate.Problem(options={"alpha": [1, 2]})
    with pytest.raises(ValueError, match="start"):
        imitate.Problem(start=0)
    with pytest.raises(ValueError, match="start"):
        imitate.Problem(start=99)
    with pytest.raises(ValueError, match=r"start: expected shape \(N,\)"):
        imitate.Problem(start=np.zeros((2, 2)))
    inside = imitate.Scene.builtin("paper").arm.ik(np.array([0.17, -0.10, -0.161]),
                                                   seed=imitate.Scene.builtin("paper").starts[0])
    with pytest.raises(ValueError, match="inside an obstacle"):
        imitate.Problem(start=inside)
    with pytest.raises(FileNotFoundError):
        imitate.Problem.load(str(tmp_path / "none.json"))
    with pytest.raises(FileNotFoundError):
        imitate.Problem(scene=str(tmp_path / "none.yaml"))
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "imitate-problem/2"')
    with pytest.raises(ValueError, match="bad.json"):
        imitate.Problem.load(str(bad))


def test_any_array_layout_and_numpy_scalars_give_the_same_numbers(paper_problem):
    p = paper_problem
    X = perturbed(p, 6, seed=3)
    wide = np.zeros((6, 2 * p.parameter_count))
    wide[:, ::2] = X  # a strided view
    fortran = np.asfortranarray(X)
    ref = p.evaluate_batch(X)["reward"]
    np.testing.assert_array_equal(p.evaluate_batch(wide[:, ::2])["reward"], ref)
    np.testing.assert_array_equal(p.evaluate_batch(fortran)["reward"], ref)
    assert p.evaluate(wide[0, ::2]).reward == ref[0]
    assert p.evaluate(list(X[1])).reward == ref[1]
    assert p.evaluate(X[2].astype(np.float32)).reward == p.evaluate(
        X[2].astype(np.float32).astype(np.float64)).reward
    # NumPy scalars as options and start indices; arrays are not scalars.
    a = imitate.Problem(start=np.int64(2), options={"settle_time": np.float32(0.5), "c1": np.float64(0.02)})
    assert a.options["settle_time"] == "0.5" and a.options["c1"] == "0.02"
    np.testing.assert_array_equal(a.start, imitate.Scene.builtin("paper").starts[1])
    with pytest.raises(TypeError, match="settle_time: expected a bool, int, float or str, got an array"):
        imitate.Problem(options={"settle_time": np.array(1.5)})
    with pytest.raises(TypeError, match="expected real numbers"):
        p.evaluate(p.initial_parameters.astype(complex))
