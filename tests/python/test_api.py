"""Shapes, types and errors of the Python API."""

import pathlib

import numpy as np
import pytest

import uvs

REPO = pathlib.Path(__file__).resolve().parents[2]


def test_robot_model_properties():
    r = uvs.RobotModel.tx90()
    assert r.dof == 6
    assert r.joint_names == [f"joint_{i}" for i in range(1, 7)]
    assert r.limits.shape == (6, 2) and r.limits.dtype == np.float64
    np.testing.assert_allclose(np.degrees(r.limits[1]), [-130, 147.5], atol=1e-6)
    assert r.velocity_limits.shape == (6,)
    assert r.link_names[0] == "base_link" and r.link_names[-1] == "flange"
    assert "dof=6" in repr(r)


def test_lists_and_ints_are_accepted_as_arrays():
    r = uvs.RobotModel.tx90()
    assert np.array_equal(r.fk([0, 0, 0, 0, 0, 0]), r.fk(np.zeros(6)))
    assert r.jacobian([0.1] * 6).shape == (6, 6)


@pytest.mark.parametrize("bad", [np.zeros(5), np.zeros((6, 1)), np.zeros(7)])
def test_wrong_q_shape_is_a_value_error(bad):
    r = uvs.RobotModel.tx90()
    with pytest.raises(ValueError, match=r"q: expected shape \(6\)"):
        r.fk(bad)
    with pytest.raises(ValueError, match=r"q: expected shape \(6\)"):
        r.jacobian(bad)


def test_nan_q_is_rejected():
    r = uvs.RobotModel.tx90()
    q = np.zeros(6)
    q[3] = np.nan
    with pytest.raises(ValueError, match="non-finite"):
        r.fk(q)


def test_ik_rejects_a_non_rigid_target_and_bad_settings():
    r = uvs.RobotModel.tx90()
    T = r.fk(np.full(6, 0.3))
    bad = T.copy()
    bad[0, 0] = 2.0
    with pytest.raises(ValueError, match="not a rigid transform"):
        r.ik(bad, np.zeros(6))
    with pytest.raises(ValueError, match="rotation_weight"):
        r.ik(T, np.zeros(6), rotation_weight=-1.0)
    res = r.ik(T, np.full(6, 0.2))
    assert res.status == "converged" and res.q.shape == (6,)
    assert "converged" in repr(res)


def test_ik_unreachable_reports_closest():
    r = uvs.RobotModel.tx90()
    T = np.eye(4)
    T[:3, 3] = [3.0, 0.0, 1.0]
    res = r.ik(T, np.full(6, 0.3))
    assert res.status == "unreachable"
    assert 1.8 < res.position_error < 2.2


def test_missing_and_malformed_files(tmp_path):
    with pytest.raises(FileNotFoundError, match="nowhere.urdf"):
        uvs.RobotModel.from_urdf(tmp_path / "nowhere.urdf")
    broken = tmp_path / "broken.urdf"
    broken.write_text("<robot name='x'><link name='a'>")
    with pytest.raises(ValueError, match="broken.urdf"):
        uvs.RobotModel.from_urdf(broken)
    with pytest.raises(ValueError, match="no link named 'hand'"):
        uvs.RobotModel.from_urdf(
            __import__("pathlib").Path(__file__).parents[2] / "data/robots/tx90.urdf", tip="hand"
        )


def test_invalid_collision_geometry_is_a_value_error_naming_the_link(tmp_path):
    """A negative radius silently removed the link from every distance check."""
    urdf = (REPO / "data" / "robots" / "tx90.urdf").read_text().replace(
        '<cylinder radius="0.075" length="0.24"/>', '<cylinder radius="-0.075" length="0.24"/>')
    path = tmp_path / "bad.urdf"
    path.write_text(urdf)
    with pytest.raises(ValueError, match=r"link_4.*radius -0\.075"):
        uvs.RobotModel.from_urdf(str(path))
