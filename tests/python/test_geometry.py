"""Triangulation against OpenCV and registration against analytic truth."""

import cv2
import numpy as np
import pytest

import uvs

RNG = np.random.default_rng(7)


def rig():
    f, w, h = 554.26, 640, 480
    K = np.array([[f, 0, w / 2], [0, f, h / 2], [0, 0, 1.0]])
    R_lr, _ = cv2.Rodrigues(np.array([0.01, -0.07, 0.02]))
    t_lr = np.array([-0.2, 0.005, 0.01])
    P_l = K @ np.hstack([np.eye(3), np.zeros((3, 1))])
    P_r = K @ np.hstack([R_lr, t_lr[:, None]])
    return P_l, P_r


def project(P, X):
    x = (P @ np.hstack([X, np.ones((len(X), 1))]).T).T
    return x[:, :2] / x[:, 2:]


def test_triangulation_equals_opencv():
    P_l, P_r = rig()
    X = np.column_stack([RNG.uniform(-0.5, 0.5, 200), RNG.uniform(-0.4, 0.4, 200), RNG.uniform(1.0, 3.0, 200)])
    x_l, x_r = project(P_l, X), project(P_r, X)
    # Noise-free: both exact.
    ours = uvs.triangulate(P_l, P_r, x_l, x_r)
    h = cv2.triangulatePoints(P_l, P_r, x_l.T, x_r.T)
    theirs = (h[:3] / h[3]).T
    np.testing.assert_allclose(ours, X, atol=1e-9)
    np.testing.assert_allclose(ours, theirs, atol=1e-7)  # OpenCV's DLT works in float32 internally? no: float64, SVD
    # With 0.3 px noise the linear inhomogeneous and DLT estimators agree far inside the noise.
    nl, nr = x_l + RNG.normal(0, 0.3, x_l.shape), x_r + RNG.normal(0, 0.3, x_r.shape)
    ours = uvs.triangulate(P_l, P_r, nl, nr)
    h = cv2.triangulatePoints(P_l, P_r, nl.T, nr.T)
    theirs = (h[:3] / h[3]).T
    spread = np.linalg.norm(ours - X, axis=1)
    gap = np.linalg.norm(ours - theirs, axis=1)
    assert np.median(gap) < 0.05 * np.median(spread), (np.median(gap), np.median(spread))


def test_triangulate_shape_errors():
    P_l, P_r = rig()
    x = np.zeros((3, 2)) + 300
    with pytest.raises(ValueError, match=r"P_left: expected shape \(3, 4\)"):
        uvs.triangulate(P_l[:2], P_r, x, x)
    with pytest.raises(ValueError, match=r"x_right: expected shape \(3, 2\)"):
        uvs.triangulate(P_l, P_r, x, x[:2])
    with pytest.raises(ValueError, match="non-finite"):
        uvs.triangulate(P_l, P_r, np.full((3, 2), np.nan), x)


def random_rotation():
    q = RNG.normal(size=4)
    q /= np.linalg.norm(q)
    R, _ = cv2.Rodrigues(np.zeros(3))
    w, x, y, z = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def test_rigid_transform_maps_a_onto_b():
    for _ in range(100):
        R, t = random_rotation(), RNG.normal(size=3)
        A = RNG.normal(size=(20, 3))
        B = A @ R.T + t
        R_est, t_est = uvs.rigid_transform(A, B)
        np.testing.assert_allclose(R_est, R, atol=1e-10)
        np.testing.assert_allclose(t_est, t, atol=1e-10)
        assert np.isclose(np.linalg.det(R_est), 1.0)


def test_rigid_transform_errors():
    with pytest.raises(ValueError, match=r"B: expected shape \(4, 3\)"):
        uvs.rigid_transform(np.zeros((4, 3)), np.zeros((5, 3)))
    line = np.outer(np.linspace(0, 1, 5), [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="degenerate"):
        uvs.rigid_transform(line, line)
