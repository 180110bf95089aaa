"""Arm kinematics: the Jacobian against finite differences of FK, IK reaching what FK says, the
Panda from its URDF, and a URDF of the HOAP-3 arm equal to the built-in one."""

import os

import numpy as np
import pytest

import imitate


@pytest.mark.parametrize("arm", [imitate.Arm.hoap3(), imitate.Arm.panda()], ids=["hoap3", "panda"])
def test_jacobian_is_the_derivative_of_fk(arm):
    rng = np.random.default_rng(5)
    lo, hi = arm.lower, arm.upper
    for _ in range(5):
        q = lo + (hi - lo) * rng.uniform(0.1, 0.9, arm.dof)
        J = arm.jacobian(q)
        assert J.shape == (6, arm.dof)
        h = 1e-6
        for i in range(arm.dof):
            dq = np.zeros(arm.dof)
            dq[i] = h
            col = (arm.fk(q + dq) - arm.fk(q - dq)) / (2 * h)
            np.testing.assert_allclose(J[:3, i], col, atol=1e-7)
            # Angular rows: the tool frame's rotation R(q + h e_i) R(q - h e_i)^T ~ exp(2h [w]x).
            Rp, Rm = arm.tool_pose(q + dq)[:3, :3], arm.tool_pose(q - dq)[:3, :3]
            A = Rp @ Rm.T
            W = (A - A.T) / (4 * h)  # antisymmetric part: [w]x to O(h^2)
            np.testing.assert_allclose(J[3:, i], [W[2, 1], W[0, 2], W[1, 0]], atol=1e-6)
        T = arm.tool_pose(q)
        assert T.shape == (4, 4)
        np.testing.assert_allclose(T[:3, 3], arm.fk(q), atol=1e-12)
        np.testing.assert_allclose(T[:3, :3] @ T[:3, :3].T, np.eye(3), atol=1e-12)
        pts = arm.joint_positions(q)
        assert pts.shape == (arm.dof + 1, 3)
        np.testing.assert_allclose(pts[-1], arm.fk(q), atol=1e-12)


@pytest.mark.parametrize("arm", [imitate.Arm.hoap3(), imitate.Arm.panda()], ids=["hoap3", "panda"])
def test_ik_reaches_a_point_fk_reached(arm):
    rng = np.random.default_rng(9)
    lo, hi = arm.lower, arm.upper
    for _ in range(5):
        q = lo + (hi - lo) * rng.uniform(0.2, 0.8, arm.dof)
        target = arm.fk(q)
        sol = arm.ik(target)
        assert np.all(sol >= lo - 1e-12) and np.all(sol <= hi + 1e-12)
        np.testing.assert_allclose(arm.fk(sol), target, atol=1e-5)
    with pytest.raises(ValueError, match="reach"):
        arm.ik(np.array([10.0, 0.0, 0.0]))


def test_the_panda_is_the_urdf_in_the_shared_data(shared_dir):
    d = os.path.join(shared_dir, "external-data", "panda")
    import pathlib
    arm = imitate.Arm.from_urdf(pathlib.Path(d) / "panda.urdf", pathlib.Path(d) / "panda.srdf")
    builtin = imitate.Arm.panda()
    assert arm.dof == builtin.dof == 7
    assert arm.joint_names == ["panda_joint%d" % i for i in range(1, 8)]
    np.testing.assert_allclose(arm.lower, builtin.lower)
    # Documented limits of the Panda (Franka's datasheet, in the URDF): joint 4 is [-3.0718, -0.0698].
    assert arm.lower[3] == pytest.approx(-3.0718) and arm.upper[3] == pytest.approx(-0.0698)
    q = 0.5 * (arm.lower + arm.upper)
    np.testing.assert_allclose(arm.fk(q), builtin.fk(q), atol=1e-12)


def test_a_urdf_of_the_hoap3_arm_is_the_builtin_arm(source_dir):
    arm = imitate.Arm.from_urdf(os.path.join(source_dir, "tests", "data", "hoap3.urdf"))
    ref = imitate.Arm.hoap3()
    rng = np.random.default_rng(1)
    for _ in range(5):
        q = ref.lower + (ref.upper - ref.lower) * rng.uniform(0, 1, ref.dof)
        np.testing.assert_allclose(arm.fk(q), ref.fk(q), atol=1e-9)


def test_bad_postures_are_refused_with_the_shape():
    arm = imitate.Arm.hoap3()
    with pytest.raises(ValueError, match=r"q: expected shape \(4,\), got \(3,\)"):
        arm.fk(np.zeros(3))
    with pytest.raises(ValueError, match=r"q: expected shape \(4,\), got \(2, 2\)"):
        arm.jacobian(np.zeros((2, 2)))
    with pytest.raises(ValueError, match=r"q\[2\] is NaN"):
        arm.fk(np.array([0.0, 0.0, np.nan, 0.0]))
    with pytest.raises(TypeError, match="q: expected an array of numbers, got str"):
        arm.fk("abc")
    with pytest.raises(TypeError, match="q: expected real numbers, got dtype complex128"):
        arm.fk(np.zeros(4) + 1j)
    with pytest.raises(TypeError, match="expected real numbers"):
        arm.fk(np.array(["0.1", "0.2", "0.3", "0.4"]))
    with pytest.raises(FileNotFoundError):
        imitate.Arm.from_urdf("/nonexistent/robot.urdf")
