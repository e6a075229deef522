"""uvs.OnlineCalibrator against a simulated cell: a known base_T_cam, FK poses of a moving
TX90, and the marker corners projected through the rig with pixel noise (seeded)."""

import numpy as np
import pytest

import uvs

F, W, H = 554.26, 640, 480  # 60 deg horizontal field of view at 640 px
K = np.array([[F, 0, W / 2], [0, F, H / 2], [0, 0, 1.0]])
Q0 = np.array([0.0, 0.1, 1.8, 0.0, -0.5, 0.0])
SIDE = 0.06
FLANGE_T_MARKER = np.eye(4)
FLANGE_T_MARKER[2, 3] = 0.01  # 10 mm in front of the flange
FRAME_S = 1 / 30


def rig():
    return uvs.StereoRig(K, K, np.eye(3), [-0.2, 0.0, 0.0], size=(W, H))


def look_at(eye, target):
    """base_T_cam of a camera at `eye` looking at `target` (OpenCV axes: z forward, y down)."""
    z = (target - eye) / np.linalg.norm(target - eye)
    x = np.cross(z, [0, 0, 1.0])
    x /= np.linalg.norm(x)
    T = np.eye(4)
    T[:3, :3] = np.column_stack([x, np.cross(z, x), z])
    T[:3, 3] = eye
    return T


def corners_flange():
    h = SIDE / 2
    marker = np.array([[-h, h, 0], [h, h, 0], [h, -h, 0], [-h, -h, 0.0]])
    return marker @ FLANGE_T_MARKER[:3, :3].T + FLANGE_T_MARKER[:3, 3]


def joints(t):
    """A smooth exploratory motion about Q0: every joint on its own sinusoid."""
    amp = np.array([0.35, 0.25, 0.3, 0.5, 0.4, 0.5])
    freq = np.array([0.11, 0.17, 0.13, 0.23, 0.19, 0.29])
    return Q0 + amp * np.sin(2 * np.pi * freq * t + np.arange(6))


def pixels(robot, rig_, base_T_cam, q, rng, sigma):
    base_T_flange = robot.fk(q)
    p_base = corners_flange() @ base_T_flange[:3, :3].T + base_T_flange[:3, 3]
    cam_T_base = np.linalg.inv(base_T_cam)
    p_cam = p_base @ cam_T_base[:3, :3].T + cam_T_base[:3, 3]
    left, right = rig_.project(p_cam)
    return left + rng.normal(0, sigma, left.shape), right + rng.normal(0, sigma, right.shape)


def rotation_error_deg(A, B):
    c = (np.trace(A[:3, :3].T @ B[:3, :3]) - 1) / 2
    return np.degrees(np.arccos(np.clip(c, -1, 1)))


def workspace_error_mm(A, B, centre):
    """Largest difference of the two maps over points within 0.2 m of `centre`."""
    pts = centre + 0.2 * np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    pa = pts @ A[:3, :3].T + A[:3, 3]
    pb = pts @ B[:3, :3].T + B[:3, 3]
    return 1e3 * np.max(np.linalg.norm(pa - pb, axis=1))


class Cell:
    def __init__(self, seed, sigma=0.3, **config):
        self.robot = uvs.RobotModel.tx90()
        self.rig = rig()
        flange = self.robot.fk(Q0)[:3, 3]
        direction = np.array([1.0, 0.25, 0.35])
        self.base_T_cam = look_at(flange + 1.75 * direction / np.linalg.norm(direction), flange)
        self.rng = np.random.default_rng(seed)
        self.sigma = sigma
        self.cal = uvs.OnlineCalibrator(
            self.rig, self.robot, marker_side=SIDE, flange_T_marker=FLANGE_T_MARKER, pixel_sigma=0.3, **config
        )
        self.t = 0.0
        self.cal.push_joints(0.0, joints(0.0))

    def run(self, seconds, until=None):
        """Frames at 30 Hz, joints at 100 Hz; returns the updates."""
        updates = []
        end = self.t + seconds
        while self.t < end:
            t_frame = self.t + FRAME_S
            for t in np.linspace(self.t, t_frame, 4)[1:]:
                self.cal.push_joints(t, joints(t))
            self.t = t_frame
            left, right = pixels(self.robot, self.rig, self.base_T_cam, joints(t_frame), self.rng, self.sigma)
            updates.append(self.cal.observe(t_frame, left, right))
            if until is not None and until(self.cal):
                break
        return updates


def test_converges_to_the_simulated_truth_and_reports_its_uncertainty():
    cell = Cell(seed=11)
    assert cell.cal.state == "uncalibrated" and cell.cal.base_T_cam is None and cell.cal.estimate() is None
    cell.run(40.0, until=lambda c: c.state == "calibrated")
    cal = cell.cal
    assert cal.state == "calibrated", f"not calibrated after {cell.t:.1f} s: {cal.conditioning()}"
    states = [(a, b) for _, a, b in cal.transitions]
    assert states[0] == ("uncalibrated", "collecting") and states[-1] == ("collecting", "calibrated")
    assert cal.transitions_total == len(states)
    assert cal.pair_count >= 20 and cal.conditioning()["well_conditioned"]
    est = cal.estimate()
    T = cal.base_T_cam
    assert T.shape == (4, 4) and T.dtype == np.float64
    np.testing.assert_array_equal(T, est["base_T_cam"])
    rot = rotation_error_deg(T, cell.base_T_cam)
    ws = workspace_error_mm(T, cell.base_T_cam, cell.robot.fk(Q0)[:3, 3])
    print(f"calibrated at t = {cell.t:.2f} s with {cal.pair_count} pairs: {rot:.3f} deg, {ws:.2f} mm")
    assert rot < 0.3
    assert ws < 3.0
    # The reported uncertainty is consistent with the actual error (within 5 sigma per axis).
    err_t = 1e3 * (T[:3, 3] - cell.base_T_cam[:3, 3])
    assert np.all(np.abs(err_t) < 5 * est["translation_std_mm"] + 0.5)
    assert est["covariance"].shape == (9, 9)
    assert np.all(np.linalg.eigvalsh(est["covariance"][:6, :6]) > 0)
    assert 0.15 < est["rms_reprojection_px"] < 0.5


def so3_exp(w):
    """Rotation matrices of the rotation vectors w (n, 3)."""
    theta = np.linalg.norm(w, axis=1)[:, None, None]
    k = np.zeros((len(w), 3, 3))
    k[:, 0, 1], k[:, 0, 2], k[:, 1, 2] = -w[:, 2], w[:, 1], -w[:, 0]
    k -= np.transpose(k, (0, 2, 1))
    t = np.maximum(theta, 1e-12)
    return np.eye(3) + np.sin(t) / t * k + (1 - np.cos(t)) / t**2 * (k @ k)


def test_an_imprecise_candidate_is_held_back_and_the_prediction_is_the_mapping_error():
    # A limit no estimate meets, and no patience: the calibrator keeps asking for exploration.
    cell = Cell(seed=11, max_predicted_error=1e-6, imprecise_patience=np.inf)
    updates = cell.run(20.0)
    cal = cell.cal
    assert cal.state == "collecting" and cal.estimate() is None
    assert "imprecise" in [u["reestimation"] for u in updates]
    assert cal.conditioning()["well_conditioned"] and cal.needs_exploration
    assert cal.imprecise_candidate > 1e-6
    # The default limit (2 mm over the TX90's front box) is met, and the prediction is what
    # pose errors drawn from the reported covariance do to the box's points (numpy Monte Carlo,
    # the estimate's convention: R exp(w), t + R v).
    cell = Cell(seed=11)
    cell.run(40.0, until=lambda c: c.state == "calibrated")
    cal = cell.cal
    assert cal.imprecise_candidate is None
    box = np.array([[0.2, -0.6, 0.0], [1.0, 0.6, 1.2]])
    predicted = cal.predicted_error()
    assert predicted == cal.predicted_error(box) and 0 < predicted <= 2e-3
    est = cal.estimate()
    T, cov = est["base_T_cam"], est["covariance"][:6, :6]
    rng = np.random.default_rng(3)
    n = 20000
    d = rng.multivariate_normal(np.zeros(6), cov, size=n)
    p = box[0] + rng.random((n, 3)) * (box[1] - box[0])
    R, t = T[:3, :3], T[:3, 3]
    p_cam = (p - t) @ R
    moved = np.einsum("ij,njk,nk->ni", R, so3_exp(d[:, 3:]), p_cam) + t + d[:, :3] @ R.T
    monte_carlo = np.sqrt(np.mean(np.sum((moved - p) ** 2, axis=1)))
    print(f"predicted {1e3 * predicted:.3f} mm, numpy Monte Carlo {1e3 * monte_carlo:.3f} mm")
    assert abs(monte_carlo / predicted - 1) < 0.03
    with pytest.raises(ValueError, match="workspace"):
        cal.predicted_error(box[::-1])
    with pytest.raises(ValueError, match="max_predicted_error"):
        Cell(seed=1, max_predicted_error=0.0)


def test_a_moved_rig_is_detected_and_recalibrated():
    cell = Cell(seed=5)
    cell.run(40.0, until=lambda c: c.state == "calibrated")
    assert cell.cal.state == "calibrated"
    # The rig is picked up and put down 3 cm and 3 deg away.
    moved = cell.base_T_cam.copy()
    a = np.radians(3.0)
    moved[:3, :3] = moved[:3, :3] @ np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
    moved[:3, 3] += [0.03, 0.0, 0.0]
    cell.base_T_cam = moved
    t_moved = cell.t
    updates = cell.run(2.5 * FRAME_S)
    assert [u["state"] for u in updates] == ["suspect", "suspect", "recalibrating"]
    assert updates[0]["frame_test"]["consistent"] is False
    cell.run(40.0, until=lambda c: c.state == "calibrated")
    assert cell.cal.state == "calibrated"
    assert any(t > t_moved and to == "recalibrating" for t, _, to in cell.cal.transitions)
    assert rotation_error_deg(cell.cal.base_T_cam, moved) < 0.3


def test_observe_pose_needs_no_history_and_missing_corners_are_nan_rows():
    cell = Cell(seed=2, sigma=0.0)
    cal = uvs.OnlineCalibrator(cell.rig, cell.robot, marker_side=SIDE, flange_T_marker=FLANGE_T_MARKER)
    left, right = pixels(cell.robot, cell.rig, cell.base_T_cam, Q0, cell.rng, 0.0)
    left[1] = np.nan  # corner 1 not seen in the left image
    u = cal.observe_pose(cell.robot.fk(Q0), 0.5, left, right)
    assert u["pair"] == "added" and u["state"] == "collecting"
    assert u["conditioning"]["pairs"] == 1 and not u["conditioning"]["well_conditioned"]
    assert cal.transitions == [(0.5, "uncalibrated", "collecting")]
    assert cal.observe_pose(cell.robot.fk(Q0), 0.6)["pair"] == "no_corners"
    cal.reset(1.0)
    assert cal.state == "uncalibrated" and cal.pair_count == 0 and cal.state_since == 1.0


def test_bad_input_is_a_value_error():
    robot, r = uvs.RobotModel.tx90(), rig()
    cal = uvs.OnlineCalibrator(r, robot)
    with pytest.raises(ValueError, match=r"q: expected shape \(6\)"):
        cal.push_joints(0.0, np.zeros(5))
    cal.push_joints(0.0, Q0)
    with pytest.raises(ValueError, match="not after"):
        cal.push_joints(0.0, Q0)
    good = np.full((4, 2), 300.0)
    with pytest.raises(ValueError, match=r"left: expected shape \(4, 2\)"):
        cal.observe(0.0, np.zeros((3, 2)), good)
    with pytest.raises(ValueError, match="infinite pixel"):
        bad = good.copy()
        bad[2, 0] = np.inf
        cal.observe(0.0, good, bad)
    with pytest.raises(ValueError, match="outside the joint history"):
        cal.observe(5.0, good, good)
    with pytest.raises(ValueError, match="not a rigid transform"):
        cal.observe_pose(2 * np.eye(4), 0.0, good, good)
    with pytest.raises(ValueError, match="not finite"):
        cal.observe_pose(np.eye(4), np.nan, good, good)
    with pytest.raises(ValueError, match="side_m"):
        uvs.OnlineCalibrator(r, robot, marker_side=-0.06)
    with pytest.raises(ValueError, match="flange_T_marker"):
        uvs.OnlineCalibrator(r, robot, flange_T_marker=np.eye(3))
    with pytest.raises(ValueError, match="min_pairs"):
        uvs.OnlineCalibrator(r, robot, capacity=10, min_pairs=20)
    with pytest.raises(ValueError, match="pixel_sigma"):
        uvs.OnlineCalibrator(r, robot, pixel_sigma=0.0)
    with pytest.raises(TypeError):
        uvs.OnlineCalibrator(r, robot, capacity="many")


@pytest.mark.parametrize("name", ["capacity", "min_pairs", "consecutive_failures",
                                  "confirm_frames", "history_len"])
@pytest.mark.parametrize("value,error", [(-1, ValueError), (2**64, ValueError),
                                         (2.5, TypeError), ("many", TypeError)])
def test_counts_out_of_range_are_value_errors(name, value, error):
    robot, r = uvs.RobotModel.tx90(), rig()
    with pytest.raises(error, match=name):
        uvs.OnlineCalibrator(r, robot, **{name: value})
    # The same keyword with a good value builds.
    uvs.OnlineCalibrator(r, robot, **{name: 50})


@pytest.mark.parametrize("value", [-1, 2**64])
def test_ik_iterations_out_of_range_are_value_errors(value):
    robot = uvs.RobotModel.tx90()
    q = np.array([0.0, 0.3, 1.2, 0.0, 0.8, 0.0])
    with pytest.raises(ValueError, match="max_iterations"):
        robot.ik(robot.fk(q), q, max_iterations=value)
    assert robot.ik(robot.fk(q), q, max_iterations=5).status == "converged"
