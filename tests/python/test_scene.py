"""Scenes from files, text, dicts and built-in names; the posture check against the CLI and a
direct sphere-to-box distance; errors naming the line."""

import json
import os

import numpy as np
import pytest

import imitate

PAPER = {
    "box": {"center": [0.20, -0.05, -0.15], "size": [0.05, 0.05, 0.05]},
    "target": [0.20, -0.05, -0.12],
    "obstacles": [{"name": "plate", "type": "box", "center": [0.17, -0.10, -0.161],
                   "size": [0.01, 0.10, 0.06], "rpy": [0.0, 0.0, 0.96]}],
    "starts": {"line": {"from": [0.13, -0.15, -0.18], "to": [0.13, -0.15, 0.0], "count": 23}},
}


def sphere_to_box(center, radius, box_center, size, yaw):
    c, s = np.cos(yaw), np.sin(yaw)
    R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    local = R.T @ (np.asarray(center) - np.asarray(box_center))
    d = np.abs(local) - np.asarray(size) / 2
    outside = np.linalg.norm(np.maximum(d, 0))
    return outside + min(d.max(), 0) - radius


def test_builtin_dict_and_file_scenes_agree(source_dir):
    builtin = imitate.Scene.builtin("paper")
    from_dict = imitate.Scene.from_dict(PAPER)
    from_file = imitate.Scene.load(os.path.join(source_dir, "collision", "scenes", "paper.yaml"))
    for s in (from_dict, from_file):
        np.testing.assert_array_equal(s.starts, builtin.starts)
        np.testing.assert_array_equal(s.goal, builtin.goal)
    assert builtin.starts.shape == (23, 4) and builtin.arm.dof == 4
    assert builtin.obstacle_names == ["plate", "box"]
    panda = imitate.Scene.builtin("panda")
    assert panda.arm_name == "panda" and panda.starts.shape[1] == 7
    assert sorted(imitate.Scene.builtin_names()) == ["panda", "paper"]
    d = builtin.resolved()
    assert len(d["starts"]["hand"]) == 23


def test_check_equals_the_cli_and_a_direct_distance(cli):
    scene = imitate.Scene.builtin("paper")
    for i in (0, 11, 22):
        q = scene.starts[i]
        ours = imitate.check("paper", q)
        theirs = json.loads(cli(["check", "--scene", "paper",
                                 "--q=" + ",".join(repr(float(v)) for v in q)]).stdout)
        assert ours == theirs
        hand = next(l for l in ours["links"] if l["name"] == "hand")
        direct = sphere_to_box(hand["a"], hand["radius"], [0.17, -0.10, -0.161],
                               [0.01, 0.10, 0.06], 0.96)
        # The hand's distance to the plate (the nearest obstacle of the hand at these starts).
        assert hand["distance"] <= direct + 1e-9
        if ours["nearest"]["link"] == "hand" and ours["nearest"]["obstacle"] == "plate":
            assert hand["distance"] == pytest.approx(direct, abs=1e-7)


def test_a_posture_inside_the_plate_collides():
    scene = imitate.Scene.builtin("paper")
    arm = scene.arm
    q = arm.ik(np.array([0.17, -0.10, -0.161]), seed=scene.starts[0])
    r = scene.check(q)
    assert r["collision"] and r["distance"] < 0 and r["nearest"]["obstacle"] == "plate"


def test_bad_scenes_raise_naming_the_place(tmp_path):
    with pytest.raises(ValueError, match=r"<string>:3:1: YAML syntax error"):
        imitate.Scene.from_yaml("target: [0.2, 0.1, 0.0]\nobstacles: [{name: a, type: box,\n")
    with pytest.raises(ValueError, match="unknown"):
        imitate.Scene.from_dict(dict(PAPER, colour="red"))
    with pytest.raises(ValueError, match="target"):
        imitate.Scene.from_dict(dict(PAPER, target=[3.0, 0.0, 0.0]))
    with pytest.raises(FileNotFoundError, match="nowhere.yaml"):
        imitate.Scene.load(str(tmp_path / "nowhere.yaml"))
    with pytest.raises(ValueError, match="unknown built-in scene|valid"):
        imitate.Scene.builtin("moon")
    with pytest.raises(ValueError, match=r"q: expected shape \(4,\)"):
        imitate.Scene.builtin("paper").check(np.zeros(7))
    with pytest.raises(TypeError):
        imitate.check(42, np.zeros(4))


def test_a_problem_uses_the_scene_object_it_is_given(tmp_path, source_dir, monkeypatch):
    # Read once: overwriting the file afterwards does not change the scene a Problem gets.
    f = tmp_path / "s.yaml"
    f.write_text(imitate.Scene.builtin("paper").yaml)
    scene = imitate.Scene.load(f)
    f.write_text(imitate.Scene.builtin("panda").yaml)
    assert imitate.Problem(scene=scene).dim == scene.arm.dof == 4
    # A built-in stays built in even when a file of that name is in the working directory.
    monkeypatch.chdir(tmp_path)
    (tmp_path / "paper").write_text(imitate.Scene.builtin("panda").yaml)
    assert imitate.Problem(scene=imitate.Scene.builtin("paper")).dim == 4
    # Text with a relative URDF path resolves against base_dir, in the Problem too.
    urdf_dir = os.path.join(source_dir, "tests", "data")
    text = "arm: {urdf: hoap3.urdf}\n" + "\n".join(
        l for l in imitate.Scene.builtin("paper").yaml.splitlines() if not l.startswith(("arm:", "  base:", "  radii:")))
    s2 = imitate.Scene.from_yaml(text, "mine.yaml", base_dir=urdf_dir)
    assert s2.source == "mine.yaml" and s2.arm.dof == 4
    assert imitate.Problem(scene=s2).dim == 4
    # The scene a Problem reports can make the same Problem again.
    p = imitate.Problem(scene="panda", start=2)
    again = imitate.Problem(scene=p.scene, start=2)
    assert again.evaluate(again.initial_parameters).reward == p.evaluate(p.initial_parameters).reward
