"""Forward kinematics and Jacobians against Pinocchio on the TX90 and on example-robot-data's UR5."""

import numpy as np
import pinocchio as pin
import pytest

import uvs

RNG = np.random.default_rng(20261213)


def random_q(model: uvs.RobotModel, n: int) -> np.ndarray:
    lim = np.clip(model.limits, -np.pi, np.pi)
    return RNG.uniform(lim[:, 0], lim[:, 1], size=(n, model.dof))


def pinocchio_pair(urdf, tip: str):
    model = pin.buildModelFromUrdf(str(urdf))
    return model, model.createData(), model.getFrameId(tip)


@pytest.mark.parametrize(
    "which, tip",
    [("tx90", "flange"), ("ur5", "tool0")],
)
def test_fk_and_jacobian_equal_pinocchio(which, tip, tx90_urdf, ur5_urdf):
    urdf = tx90_urdf if which == "tx90" else ur5_urdf
    robot = uvs.RobotModel.from_urdf(urdf, tip=tip)
    pmodel, pdata, fid = pinocchio_pair(urdf, tip)
    assert pmodel.nq == robot.dof == 6
    assert [pmodel.names[i] for i in range(1, pmodel.njoints)] == robot.joint_names
    worst_fk = worst_jac = 0.0
    for q in random_q(robot, 500):
        pin.framesForwardKinematics(pmodel, pdata, q)
        expected = pdata.oMf[fid].homogeneous
        worst_fk = max(worst_fk, np.abs(robot.fk(q) - expected).max())
        jac = pin.computeFrameJacobian(pmodel, pdata, q, fid, pin.LOCAL_WORLD_ALIGNED)
        worst_jac = max(worst_jac, np.abs(robot.jacobian(q) - jac).max())
    assert worst_fk < 1e-12, worst_fk
    assert worst_jac < 1e-12, worst_jac


@pytest.mark.parametrize("which", ["tx90", "ur5"])
def test_every_link_pose_equals_pinocchio(which, tx90_urdf, ur5_urdf):
    urdf, tip = (tx90_urdf, "flange") if which == "tx90" else (ur5_urdf, "tool0")
    robot = uvs.RobotModel.from_urdf(urdf, tip=tip)
    pmodel, pdata, _ = pinocchio_pair(urdf, tip)
    for q in random_q(robot, 50):
        pin.framesForwardKinematics(pmodel, pdata, q)
        poses = robot.link_poses(q)
        assert poses.shape == (len(robot.link_names), 4, 4)
        for name, pose in zip(robot.link_names, poses):
            fid = pmodel.getFrameId(name, pin.BODY)
            assert np.abs(pose - pdata.oMf[fid].homogeneous).max() < 1e-12, name


def test_tx90_builtin_equals_the_data_file(tx90_urdf):
    a, b = uvs.RobotModel.tx90(), uvs.RobotModel.from_urdf(tx90_urdf)
    q = random_q(a, 1)[0]
    assert np.array_equal(a.fk(q), b.fk(q))
    np.testing.assert_allclose(a.fk(np.zeros(6))[:3, 3], [0.05, 0.05, 1.428], atol=1e-12)


def test_ur5_tree_needs_a_tip(ur5_urdf):
    # The UR5 description branches (ee_link, tool0, base): no tip is ambiguous.
    with pytest.raises(ValueError, match="choose a tip"):
        uvs.RobotModel.from_urdf(ur5_urdf)


def test_ik_round_trip_through_pinocchio(tx90_urdf):
    robot = uvs.RobotModel.tx90()
    pmodel, pdata, fid = pinocchio_pair(tx90_urdf, "flange")
    for q in random_q(robot, 100):
        pin.framesForwardKinematics(pmodel, pdata, q)
        target = pdata.oMf[fid].homogeneous
        res = robot.ik(target, np.clip(q + 0.2, robot.limits[:, 0], robot.limits[:, 1]))
        assert res.status == "converged", res
        assert np.all(res.q >= robot.limits[:, 0]) and np.all(res.q <= robot.limits[:, 1])
        pin.framesForwardKinematics(pmodel, pdata, res.q)
        assert np.linalg.norm(pdata.oMf[fid].translation - target[:3, 3]) <= 1e-6
