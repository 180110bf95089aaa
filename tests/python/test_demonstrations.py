"""Demonstrations in and out: the CSV reader against the raw files of the real S-shape data,
arrays in, round trips, and the errors of bad input."""

import os

import numpy as np
import pytest

import imitate


def test_the_sshape_csv_holds_the_raw_files_samples(shared_dir):
    d = os.path.join(shared_dir, "external-data", "pbdlib-sshape")
    demos = imitate.read_demos(os.path.join(d, "sshape_demos.csv"))
    assert len(demos) == 4 and demos.dim == 2 and demos.names == ["x0", "x1"]
    for i in range(4):
        raw = np.loadtxt(os.path.join(d, "TrajGMM_posData_Sshape%d.txt" % (i + 1)))  # 2 x 100
        t, x = demos[i]
        assert t.shape == (100,) and x.shape == (100, 2)
        np.testing.assert_allclose(x, raw.T, rtol=1e-12)
        np.testing.assert_allclose(np.diff(t), 0.01, atol=1e-12)


def test_arrays_in_csv_out_and_back(tmp_path):
    rng = np.random.default_rng(3)
    pairs = [(np.linspace(0.0, 1.0, 11), rng.standard_normal((11, 3))) for _ in range(2)]
    demos = imitate.Demonstrations(tuple(pairs), names=("a", "b", "c"))
    path = tmp_path / "d.csv"
    imitate.write_demos(demos, path)
    back = imitate.read_demos(path)
    assert back.names == ["a", "b", "c"] and len(back) == 2
    for (t, x), (t2, x2) in zip(pairs, [back[0], back[1]]):
        np.testing.assert_allclose(t2, t, rtol=0, atol=1e-12)
        np.testing.assert_allclose(x2, x, rtol=1e-9)
    again = imitate.Demonstrations.from_csv(demos.to_csv())
    np.testing.assert_array_equal(again[1][1], back[1][1])
    assert back[-1][0].shape == (11,)
    with pytest.raises(IndexError):
        back[2]


def test_synthetic_demos_are_the_scenes_reaching_movements():
    demos = imitate.synthetic_demos(count=3, seed=7)
    assert len(demos) == 3 and demos.dim == 4
    again = imitate.synthetic_demos(count=3, seed=7)
    np.testing.assert_array_equal(demos[2][1], again[2][1])
    other = imitate.synthetic_demos(count=3, seed=8)
    assert not np.array_equal(demos[0][1], other[0][1])
    panda = imitate.synthetic_demos(imitate.Scene.builtin("panda"), count=2)
    assert panda.dim == 7


def test_bad_input_raises_with_the_field_named(tmp_path):
    t = np.linspace(0.0, 1.0, 5)
    with pytest.raises(ValueError, match=r"demos\[0\]\.x: expected shape \(5, M\)"):
        imitate.Demonstrations([(t, np.zeros((4, 2)))])
    with pytest.raises(ValueError, match=r"demos\[0\]\.x\[1, 0\] is NaN"):
        x = np.zeros((5, 2))
        x[1, 0] = np.nan
        imitate.Demonstrations([(t, x)])
    with pytest.raises(ValueError, match="pair"):
        imitate.Demonstrations([np.zeros((5, 2))])
    with pytest.raises(ValueError, match="at least one"):
        imitate.Demonstrations([])
    with pytest.raises(ValueError, match="increase strictly"):
        imitate.Demonstrations([(np.array([0.0, 0.2, 0.1, 0.3, 0.4]), np.zeros((5, 2)))])
    with pytest.raises(TypeError, match="names: expected a sequence of 2 strings"):
        imitate.Demonstrations([(t, np.zeros((5, 2)))], names="ab")
    with pytest.raises(TypeError, match="names: expected strings, got int"):
        imitate.Demonstrations([(t, np.zeros((5, 2)))], names=[1, 2])
    with pytest.raises(TypeError, match="demos: expected a sequence"):
        imitate.Demonstrations(42)
    with pytest.raises(FileNotFoundError, match="nowhere.csv"):
        imitate.read_demos(tmp_path / "nowhere.csv")
    bad = tmp_path / "bad.csv"
    bad.write_text("demo,t,q0\n0,0.0,1.0\n0,abc,2.0\n")
    with pytest.raises(ValueError, match="bad.csv.*3"):
        imitate.read_demos(bad)
