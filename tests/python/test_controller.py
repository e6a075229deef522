"""uvs.Controller: ticks with a known rig pose, online calibration, people, and bad input."""

import numpy as np
import pytest

import uvs

F, W, H = 554.26, 640, 480
K = np.array([[F, 0, W / 2], [0, F, H / 2], [0, 0, 1.0]])
Q0 = np.array([0.0, 0.1, 1.8, 0.0, -0.5, 0.0])
DT = 0.001


def rig():
    return uvs.StereoRig(K, K, np.eye(3), [-0.2, 0.0, 0.0], size=(W, H))


def look_at(eye, target):
    z = (target - eye) / np.linalg.norm(target - eye)
    x = np.cross(z, [0, 0, 1.0])
    x /= np.linalg.norm(x)
    T = np.eye(4)
    T[:3, :3] = np.column_stack([x, np.cross(z, x), z])
    T[:3, 3] = eye
    return T


BASE_T_CAM = look_at(np.array([2.1, -0.1, 1.0]), np.array([0.55, 0.0, 0.6]))


def target_pixels(p_base, side=0.08):
    """Corners of a target marker at p_base facing the camera (its z axis towards the rig)."""
    cam_T_base = np.linalg.inv(BASE_T_CAM)
    centre = cam_T_base[:3, :3] @ p_base + cam_T_base[:3, 3]
    h = side / 2
    corners = centre + np.array([[-h, -h, 0], [h, -h, 0], [h, h, 0], [-h, h, 0.0]])
    return rig().project(corners)


def person(x, y):
    """A Kinect v2 skeleton (25, 3) of a person standing upright at (x, y)."""
    j = np.zeros((25, 3))
    j[:, 0], j[:, 1] = x, y
    j[:, 2] = np.linspace(0.05, 1.7, 25)
    return j


def test_tracks_a_target_with_a_known_rig_and_returns_finite_commands():
    robot = uvs.RobotModel.tx90()
    # The marker faces the rig, which stands beyond the arm's reach: track it directly (no
    # standoff, which would put the goal between the marker and the rig; tested below).
    ctrl = uvs.Controller(
        robot,
        rig(),
        {"fixed_base_T_cam": BASE_T_CAM, "table_height": None, "tracking_standoff": 0.0},
    )
    np.testing.assert_allclose(ctrl.base_T_cam, BASE_T_CAM, atol=1e-12)
    target = robot.fk(Q0)[:3, 3] + [0.0, 0.1, 0.05]
    left, right = target_pixels(target)
    q = Q0.copy()
    start = robot.fk(Q0)[:3, 3]
    lo, hi = robot.limits.T
    for k in range(1500):
        t = k * DT
        camera = None
        if k % 33 == 0:
            camera = {"t_capture": t, "target_left": left, "target_right": right}
        out = ctrl.step(t, q, camera=camera)
        assert out["q_cmd"].shape == (6,) and out["qdot_cmd"].dtype == np.float64
        assert np.all(np.isfinite(out["q_cmd"])) and np.all(np.isfinite(out["qdot_cmd"]))
        assert np.all(out["q_cmd"] >= lo) and np.all(out["q_cmd"] <= hi)
        assert np.all(np.abs(out["qdot_cmd"]) <= robot.velocity_limits + 1e-9)
        assert out["fault"] is None
        # The diagnostics' flange is FK at the command before this tick's step.
        np.testing.assert_allclose(out["flange"], robot.fk(q), atol=1e-9)
        q = out["q_cmd"]  # a perfect robot
    assert out["mode"] == "tracking" and ctrl.mode == "tracking"
    assert out["calibration"] == "calibrated"
    np.testing.assert_allclose(out["target_base"], target, atol=2e-3)
    # The goal is the target, or a stand-off from it along the marker's face normal (the
    # marker faces the rig: its normal is minus the optical axis), and the flange has come most
    # of the way to it.
    goal = out["mass_goal"]
    normal = -BASE_T_CAM[:3, 2]
    offset = goal - target
    assert np.linalg.norm(np.cross(offset, normal)) <= 0.02 * max(np.linalg.norm(offset), 1e-3)
    assert offset @ normal >= -1e-9
    flange = robot.fk(q)[:3, 3]
    assert np.linalg.norm(flange - goal) < 0.25 * np.linalg.norm(start - goal)
    assert out["min_table_distance"] == np.inf  # no table
    assert out["min_human_distance"] == np.inf


def test_without_a_fixed_pose_it_explores_to_calibrate():
    robot = uvs.RobotModel.tx90()
    ctrl = uvs.Controller(robot, rig())
    assert ctrl.base_T_cam is None
    q = Q0.copy()
    for k in range(300):
        out = ctrl.step(k * DT, q)
        q = out["q_cmd"]
    assert out["mode"] == "uncalibrated" and out["calibration"] == "uncalibrated"
    assert out["base_T_cam"] is None and out["target_base"] is None
    # The exploration moves the arm although no target is known.
    assert np.linalg.norm(robot.fk(q)[:3, 3] - robot.fk(Q0)[:3, 3]) > 1e-3
    assert np.linalg.norm(out["mass_goal"] - robot.fk(Q0)[:3, 3]) > 1e-3
    assert np.isfinite(out["min_table_distance"])


def test_a_person_inside_the_protective_distance_stops_the_arm():
    robot = uvs.RobotModel.tx90()
    ctrl = uvs.Controller(robot, rig(), {"fixed_base_T_cam": BASE_T_CAM, "protective_distance": 0.3})
    flange = robot.fk(Q0)[:3, 3]
    far = ctrl.step(0.0, Q0, skeleton=(0.0, [person(flange[0] + 2.0, flange[1])]))
    assert far["mode"] != "stopped" and far["min_human_distance"] > 0.3
    near = ctrl.step(DT, Q0, skeleton=(DT, [person(flange[0] + 0.25, flange[1])]))
    assert near["min_human_distance"] < 0.3
    assert near["mode"] == "stopped"


def approach_stop_distance(config):
    """Walk a person at 1.5 m/s towards the still arm (skeleton frames at 30 Hz); return the
    true distance at which the controller stopped the arm, and the shortfalls it reported."""
    robot = uvs.RobotModel.tx90()
    ctrl = uvs.Controller(robot, rig(), {"fixed_base_T_cam": BASE_T_CAM, **config})
    flange = robot.fk(Q0)[:3, 3]
    shortfalls = []
    for k in range(1000):
        t = k * DT
        # The skeleton's axis 0.9 m beyond the flange at first, then closing at 1.5 m/s.
        x = flange[0] + 0.9 - 1.5 * t
        skeleton = (t, [person(x, flange[1])]) if k % 33 == 0 else None
        out = ctrl.step(t, Q0, skeleton=skeleton)
        shortfalls.append(out["separation_shortfall"])
        if out["mode"] == "stopped":
            return out["min_human_distance"], shortfalls
    raise AssertionError("never stopped")


def test_a_person_walking_in_stops_the_arm_before_the_protective_distance():
    # Speed and separation: the protective separation grows with the person's closing speed
    # (0.10 m + 1.5 m/s × 0.1 s at the default reaction time), so the arm stops well before
    # the person is inside the protective distance; with no reaction time, only at it.
    early, shortfalls = approach_stop_distance({})
    late, _ = approach_stop_distance({"reaction_time": 0.0})
    assert early > 0.18, early
    assert 0.05 < late <= 0.10, late
    assert shortfalls[0] < 0 < shortfalls[-1], (shortfalls[0], shortfalls[-1])
    with pytest.raises(ValueError, match="reaction_time_s"):
        uvs.Controller(uvs.RobotModel.tx90(), rig(), {"reaction_time": -0.1})
    with pytest.raises(ValueError, match="stopping_deceleration_mps2"):
        uvs.Controller(uvs.RobotModel.tx90(), rig(), {"stopping_deceleration": 0.0})


def test_bad_joint_values_are_a_safe_stop_not_an_exception():
    robot = uvs.RobotModel.tx90()
    ctrl = uvs.Controller(robot, rig(), {"fixed_base_T_cam": BASE_T_CAM})
    ctrl.step(0.0, Q0)
    q = Q0.copy()
    q[2] = np.nan
    out = ctrl.step(DT, q)
    assert out["fault"] == "bad_joint_state"
    assert np.all(np.isfinite(out["q_cmd"])) and np.all(np.isfinite(out["qdot_cmd"]))
    assert ctrl.step(2 * DT, Q0)["fault"] is None
    # A skeleton with an untracked (NaN) joint is no fault: the joint is bounded, and counted.
    partial = person(3.0, 0.0)
    partial[7] = np.nan
    out = ctrl.step(3 * DT, Q0, skeleton=(3 * DT, [partial]))
    assert out["fault"] is None and out["untracked_joints"] == 1
    assert np.all(np.isfinite(out["q_cmd"]))


def test_config_keys_are_checked():
    robot, r = uvs.RobotModel.tx90(), rig()
    with pytest.raises(ValueError, match='unknown key "gain"'):
        uvs.Controller(robot, r, {"gain": 1.0})
    with pytest.raises(ValueError, match="safety_filter"):
        uvs.Controller(robot, r, {"safety_filter": "lp"})
    with pytest.raises(TypeError, match="protective_distance"):
        uvs.Controller(robot, r, {"protective_distance": "near"})
    with pytest.raises(ValueError, match="protective_distance_m"):
        uvs.Controller(robot, r, {"protective_distance": -1.0})
    with pytest.raises(ValueError, match=r"fixed_base_T_cam: expected shape \(4, 4\)"):
        uvs.Controller(robot, r, {"fixed_base_T_cam": np.eye(3)})
    with pytest.raises(ValueError, match="not a rigid transform"):
        uvs.Controller(robot, r, {"fixed_base_T_cam": 2 * np.eye(4)})
    with pytest.raises(ValueError, match="dt_s"):
        uvs.Controller(robot, r, {"dt": 0.0})
    with pytest.raises(TypeError):
        uvs.Controller(robot, r, [("dt", 0.001)])
    with pytest.raises(TypeError, match="keys must be strings"):
        uvs.Controller(robot, r, {1: 0.001})
    with pytest.raises(ValueError, match="target_side"):
        uvs.Controller(robot, r, {"target_side": 0.0})
    c = uvs.Controller(robot, r, {"safety_filter": "none", "dt": 0.002, "marker_side": 0.05})
    assert c.dt == 0.002


def test_step_rejects_bad_shapes_and_keys():
    robot = uvs.RobotModel.tx90()
    ctrl = uvs.Controller(robot, rig(), {"fixed_base_T_cam": BASE_T_CAM})
    with pytest.raises(ValueError, match=r"q: expected shape \(6\)"):
        ctrl.step(0.0, np.zeros(5))
    with pytest.raises(ValueError, match=r"target_left.*expected shape \(4, 2\)"):
        ctrl.step(0.0, Q0, camera={"t_capture": 0.0, "target_left": np.zeros((3, 2))})
    with pytest.raises(ValueError, match='unknown key "target"'):
        ctrl.step(0.0, Q0, camera={"t_capture": 0.0, "target": np.zeros((4, 2))})
    with pytest.raises(ValueError, match="missing key \"t_capture\""):
        ctrl.step(0.0, Q0, camera={"target_left": np.zeros((4, 2))})
    with pytest.raises(ValueError, match="infinite pixel"):
        ctrl.step(0.0, Q0, camera={"t_capture": 0.0, "marker_left": np.full((20, 2), np.inf)})
    with pytest.raises(ValueError, match=r"skeleton person 0: expected shape \(25, 3\)"):
        ctrl.step(0.0, Q0, skeleton=(0.0, [np.zeros((24, 3))]))
    with pytest.raises(ValueError, match="at most 2"):
        ctrl.step(0.0, Q0, skeleton=(0.0, [person(3, 0)] * 3))
    with pytest.raises(TypeError):
        ctrl.step(0.0, Q0, skeleton=np.zeros((25, 3)))
    # Nothing above reached the controller: its first tick is still ahead.
    out = ctrl.step(0.0, Q0)
    np.testing.assert_allclose(out["q_cmd"], Q0, atol=1e-2)


@pytest.mark.parametrize("standoff", [0.0, 0.2])
def test_tracking_standoff_puts_the_goal_in_front_of_the_marker(standoff):
    robot = uvs.RobotModel.tx90()
    ctrl = uvs.Controller(
        robot,
        rig(),
        {"fixed_base_T_cam": BASE_T_CAM, "table_height": None, "tracking_standoff": standoff},
    )
    target = robot.fk(Q0)[:3, 3] + [0.0, 0.1, 0.05]
    left, right = target_pixels(target)
    q = Q0.copy()
    for k in range(300):
        camera = None
        if k % 33 == 0:
            camera = {"t_capture": k * DT, "target_left": left, "target_right": right}
        out = ctrl.step(k * DT, q, camera=camera)
        q = out["q_cmd"]
    assert out["mode"] == "tracking"
    # The marker faces the rig: its normal is minus the optical axis.
    normal = -BASE_T_CAM[:3, 2]
    offset = out["mass_goal"] - target
    assert abs(np.linalg.norm(offset) - standoff) < 5e-3, offset
    if standoff > 0:
        assert offset @ normal > 0.99 * standoff
    with pytest.raises(TypeError):
        uvs.Controller(robot, rig(), {"tracking_standoff": "far"})


@pytest.mark.parametrize("timeout", [0.0, -1.0, float("nan")])
def test_verify_timeout_must_be_a_positive_time(timeout):
    with pytest.raises(ValueError, match="verify_timeout_s"):
        uvs.Controller(uvs.RobotModel.tx90(), rig(), {"verify_timeout": timeout})
    # Infinity (never) and a positive time are accepted.
    uvs.Controller(uvs.RobotModel.tx90(), rig(), {"verify_timeout": float("inf")})
    uvs.Controller(uvs.RobotModel.tx90(), rig(), {"verify_timeout": 2.5})


def test_no_command_before_the_first_valid_reading():
    """A bad first reading commanded the all-zero (stretched, singular) pose; now there is no
    command until a valid one arrives, and then it starts at the arm's pose."""
    robot = uvs.RobotModel.tx90()
    ctrl = uvs.Controller(robot, rig(), {"fixed_base_T_cam": BASE_T_CAM})
    bad = Q0.copy()
    bad[2] = np.nan
    for k, (t, q, fault) in enumerate([(0.0, bad, "bad_joint_state"),
                                       (float("nan"), Q0, "bad_time")]):
        out = ctrl.step(t, q)
        assert out["q_cmd"] is None and out["qdot_cmd"] is None, k
        assert out["fault"] == fault
    out = ctrl.step(0.01, Q0)
    assert out["fault"] is None
    np.testing.assert_allclose(out["q_cmd"], Q0, atol=1e-12)


def test_a_person_with_an_untracked_joint_still_stops_the_arm():
    robot = uvs.RobotModel.tx90()
    ctrl = uvs.Controller(robot, rig(), {"fixed_base_T_cam": BASE_T_CAM})
    flange = robot.fk(Q0)[:3, 3]
    body = person(flange[0] + 0.15, flange[1])
    out = ctrl.step(0.0, Q0, skeleton=(0.0, [body]))
    assert out["mode"] == "stopped" and out["untracked_joints"] == 0
    lost = body.copy()
    lost[11] = np.nan  # the right hand
    out = ctrl.step(0.033, Q0, skeleton=(0.033, [lost]))
    assert out["mode"] == "stopped"
    assert out["untracked_joints"] == 1 and out["unplaced_people"] == 0
    assert out["min_human_distance"] < 0.1
