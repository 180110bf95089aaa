"""Learning and GMR: the regression against a direct NumPy evaluation of its formulas (eqs. 5-7)
on a model learned from the real S-shape demonstrations; save/load round trips."""

import os

import numpy as np
import pytest

import imitate


@pytest.fixture(scope="module")
def sshape_model(shared_dir):
    demos = imitate.read_demos(
        os.path.join(shared_dir, "external-data", "pbdlib-sshape", "sshape_demos.csv"))
    return imitate.learn(demos, components=5)


def direct_gmr(model, t, variance):
    pri, mu, cov = model.priors, model.means, model.covariances
    K = len(pri)
    w = np.array([pri[k] * np.exp(-0.5 * (t - mu[k, 0]) ** 2 / cov[k, 0, 0]) /
                  np.sqrt(2 * np.pi * cov[k, 0, 0]) for k in range(K)])
    h = w / w.sum()
    means = [mu[k, 1:] + cov[k, 1:, 0] / cov[k, 0, 0] * (t - mu[k, 0]) for k in range(K)]
    conds = [cov[k, 1:, 1:] - np.outer(cov[k, 1:, 0], cov[k, 0, 1:]) / cov[k, 0, 0]
             for k in range(K)]
    m = sum(h[k] * means[k] for k in range(K))
    if variance == "paper":
        S = sum(h[k] ** 2 * conds[k] for k in range(K))
    else:
        S = sum(h[k] * (conds[k] + np.outer(means[k], means[k])) for k in range(K)) - np.outer(m, m)
    return m, S


def test_the_learned_model_is_a_gmm_over_time_and_velocity(sshape_model):
    m = sshape_model
    assert m.components == 5 and m.dim == 2
    assert m.means.shape == (5, 3) and m.covariances.shape == (5, 3, 3) and m.priors.shape == (5,)
    assert abs(m.priors.sum() - 1.0) < 1e-12
    assert m.duration == pytest.approx(0.99, abs=1e-9)  # 100 samples at 0.01 s
    for c in m.covariances:
        np.testing.assert_allclose(c, c.T, atol=1e-12)
        assert np.linalg.eigvalsh(c).min() > 0


@pytest.mark.parametrize("variance", ["paper", "exact"])
def test_gmr_equals_the_direct_formula(sshape_model, variance):
    times = np.linspace(-0.1, 1.1, 37)
    mean, cov = imitate.gmr(sshape_model, times, variance=variance)
    assert mean.shape == (37, 2) and cov.shape == (37, 2, 2)
    for i, t in enumerate(times):
        m, S = direct_gmr(sshape_model, t, variance)
        np.testing.assert_allclose(mean[i], m, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(cov[i], S, rtol=1e-9, atol=1e-12)


def test_save_load_and_json_round_trip_exactly(sshape_model, tmp_path):
    path = tmp_path / "m.json"
    sshape_model.save(path)  # pathlib.Path or str
    back = imitate.Model.load(str(path))
    np.testing.assert_array_equal(back.means, sshape_model.means)
    np.testing.assert_array_equal(back.covariances, sshape_model.covariances)
    again = imitate.Model.from_json(sshape_model.to_json())
    np.testing.assert_array_equal(again.priors, sshape_model.priors)
    assert again.names == sshape_model.names


def test_learning_is_deterministic_and_checks_its_options():
    demos = imitate.synthetic_demos(count=4, seed=2)
    a, b = imitate.learn(demos, components=3), imitate.learn(demos, components=3)
    np.testing.assert_array_equal(a.means, b.means)
    with pytest.raises(ValueError, match="components"):
        imitate.learn(demos, components=0)
    with pytest.raises(ValueError, match="init"):
        imitate.learn(demos, init="random")
    with pytest.raises(ValueError, match="times"):
        imitate.gmr(a, [0.1, float("nan")])
    with pytest.raises(ValueError, match="variance"):
        imitate.gmr(a, [0.1], variance="wrong")
    with pytest.raises(ValueError):
        imitate.Model.from_json("{not json")
