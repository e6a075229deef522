"""Batch calibration against simulated truth (seeded)."""

import numpy as np
import pytest

import uvs

RNG = np.random.default_rng(3)
F, W, H = 554.26, 640, 480
K = np.array([[F, 0, W / 2], [0, F, H / 2], [0, 0, 1.0]])


def rig():
    return uvs.StereoRig(K, K, np.eye(3), [-0.2, 0.0, 0.0], size=(W, H))


def look_at(eye, target):
    z = (target - eye) / np.linalg.norm(target - eye)
    x = np.cross(z, [0, 0, 1.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    T = np.eye(4)
    T[:3, :3] = np.column_stack([x, y, z])
    T[:3, 3] = eye
    return T


def rotation_error_deg(A, B):
    c = (np.trace(A[:3, :3].T @ B[:3, :3]) - 1) / 2
    return np.degrees(np.arccos(np.clip(c, -1, 1)))


def simulate(n, sigma=0.3):
    base_T_cam = look_at(np.array([2.2, 0.2, 1.1]), np.array([0.6, 0.0, 0.7]))
    p_base = np.array([0.6, 0.0, 0.7]) + RNG.uniform(-0.2, 0.2, size=(n, 3))
    cam_T_base = np.linalg.inv(base_T_cam)
    p_cam = p_base @ cam_T_base[:3, :3].T + cam_T_base[:3, 3]
    x_l, x_r = rig().project(p_cam)
    return base_T_cam, p_base, x_l + RNG.normal(0, sigma, x_l.shape), x_r + RNG.normal(0, sigma, x_r.shape)


def test_maximum_likelihood_beats_svd_and_reports_its_uncertainty():
    errors = {"ml": [], "svd": []}
    for _ in range(30):
        truth, p_base, x_l, x_r = simulate(60)
        for method in ("ml", "svd"):
            T, report = uvs.calibrate_extrinsics(rig(), p_base, x_l, x_r, method=method)
            assert T.shape == (4, 4) and np.allclose(T[3], [0, 0, 0, 1])
            errors[method].append(rotation_error_deg(T, truth))
            if method == "ml":
                assert report["rotation_std_deg"].shape == (3,)
                assert report["rms_reprojection_px"] < 0.6
                assert report["points_used"] == 60
    ml, svd = np.median(errors["ml"]), np.median(errors["svd"])
    print(f"median rotation error over 30 trials: ML {ml:.3f} deg, SVD {svd:.3f} deg")
    assert ml < 0.5 * svd
    assert ml < 0.2


def test_noise_free_calibration_is_exact():
    truth, p_base, x_l, x_r = simulate(20, sigma=0.0)
    T, _ = uvs.calibrate_extrinsics(rig(), p_base, x_l, x_r)
    np.testing.assert_allclose(T, truth, atol=1e-8)


def test_bad_input_is_a_value_error():
    _, p_base, x_l, x_r = simulate(10)
    with pytest.raises(ValueError, match=r"x_right: expected shape \(10, 2\)"):
        uvs.calibrate_extrinsics(rig(), p_base, x_l, x_r[:5])
    with pytest.raises(ValueError, match="method"):
        uvs.calibrate_extrinsics(rig(), p_base, x_l, x_r, method="tsai")
    line = np.outer(np.linspace(0, 1, 10), [0.1, 0.0, 0.0]) + [0.6, 0.0, 0.7]
    with pytest.raises(ValueError, match="no estimate"):
        uvs.calibrate_extrinsics(rig(), line, x_l, x_r)
    with pytest.raises(ValueError, match="K_left"):
        uvs.StereoRig(np.eye(2), K, np.eye(3), [-0.2, 0, 0], size=(W, H))
    with pytest.raises(ValueError, match="R_LR is not a rotation"):
        uvs.StereoRig(K, K, 2 * np.eye(3), [-0.2, 0, 0], size=(W, H))
