"""uvs against peer libraries, both called from Python, in one run.

    .venv/bin/python bench/peers.py

Per-call medians (timeit-style: several repeats of a batch of calls, the median of the
per-call times) of the same work done by uvs and by a well-known library:

- Pinocchio: forward kinematics and the tip Jacobian of the TX90 (its URDF from data/);
  inverse kinematics, which Pinocchio does not provide: the peer is the standard CLIK loop
  (damped least squares on log6 of the pose error) written here in Python on Pinocchio calls,
  as Pinocchio's own examples do it;
- OpenCV: cv2.triangulatePoints (linear triangulation, then dehomogenised);
- coal: capsule-capsule distance (coal's collision objects are built once, outside the timing);
- numpy: SVD rigid registration (Kabsch) written in numpy;
- filterpy: one EKF predict + update of a 3-D point from stereo pixels (constant velocity),
  with the measurement model and its Jacobian written in numpy;
- OpenCV's ArUco (PyPI's cv2, another version than the Debian 4.6 uvs links): marker detection
  on a 640x480 frame with 4 markers, both with sub-pixel corner refinement (window 3).

Both sides pay the Python-call overhead (argument conversion, result allocation), so for the
small problems here the numbers compare whole calls from Python, not the Rust kernels (those
are in `cargo bench -p uvs-core`). Not part of the test suite; it takes well under a minute.
"""

from __future__ import annotations

import pathlib
import statistics
import sys
import time
import timeit

import numpy as np

import uvs

REPO = pathlib.Path(__file__).resolve().parents[1]
URDF = REPO / "data" / "robots" / "tx90.urdf"
REPEATS = 7
BATCH_S = 0.02  # each repeat runs a batch of calls lasting about this long


def per_call(fn) -> float:
    """Median time of one call of `fn` (s)."""
    timer = timeit.Timer(fn)
    number = 1
    while True:
        t = timer.timeit(number)
        if t >= BATCH_S or number >= 1 << 20:
            break
        number *= 2 if t <= 0 else max(2, int(BATCH_S / t * 1.2))
    return statistics.median(t / number for t in timer.repeat(REPEATS, number))


def fmt(s: float) -> str:
    if s < 1e-6:
        return f"{s * 1e9:.0f} ns"
    if s < 1e-3:
        return f"{s * 1e6:.2f} us"
    return f"{s * 1e3:.2f} ms"


ROWS: list[tuple[str, str, float, float, str]] = []


def row(task: str, peer: str, ours, theirs, note: str = "") -> None:
    ROWS.append((task, peer, per_call(ours), per_call(theirs), note))


# --- kinematics: Pinocchio ------------------------------------------------------------------
def kinematics() -> None:
    import pinocchio as pin

    robot = uvs.RobotModel.tx90()
    model = pin.buildModelFromUrdf(str(URDF))
    data = model.createData()
    fid = model.getFrameId("flange")
    rng = np.random.default_rng(0)
    q = rng.uniform(-1, 1, 6) * 0.8

    # Same answer first: the comparison is meaningless otherwise.
    pin.framesForwardKinematics(model, data, q)
    assert np.allclose(data.oMf[fid].homogeneous, robot.fk(q), atol=1e-9), "FK differs"
    J = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)
    assert np.allclose(J, robot.jacobian(q), atol=1e-9), "Jacobian differs"

    def pin_fk():
        pin.framesForwardKinematics(model, data, q)
        return data.oMf[fid].homogeneous

    row("FK tip pose (4x4)", "Pinocchio", lambda: robot.fk(q), pin_fk)
    row(
        "Jacobian (6x6, world-aligned)",
        "Pinocchio",
        lambda: robot.jacobian(q),
        lambda: pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED),
    )

    # IK: a reachable target, the seed 0.2 rad off in every joint.
    q_true = np.array([0.3, 0.2, 1.6, 0.4, -0.6, 0.5])
    T = robot.fk(q_true)
    q0 = q_true + 0.2
    target = pin.SE3(T[:3, :3], T[:3, 3])
    lo, hi = model.lowerPositionLimit, model.upperPositionLimit

    def clik(eps=1e-6, it_max=200, damp=1e-6):
        """CLIK, damped least squares, Pinocchio's tutorial loop (pose error in the tip frame)."""
        qk = q0.copy()
        for i in range(it_max):
            pin.framesForwardKinematics(model, data, qk)
            err = pin.log6(data.oMf[fid].actInv(target)).vector
            if np.linalg.norm(err) < eps:
                return qk, i
            Jl = pin.computeFrameJacobian(model, data, qk, fid, pin.LOCAL)
            Jl = -pin.Jlog6(data.oMf[fid].actInv(target)) @ Jl
            v = -Jl.T @ np.linalg.solve(Jl @ Jl.T + damp * np.eye(6), err)
            qk = np.clip(pin.integrate(model, qk, v), lo, hi)
        return qk, it_max

    q_pin, it_pin = clik()
    res = robot.ik(T, q0, position_tolerance=1e-6, rotation_tolerance=1e-6)
    assert res.status == "converged", res
    assert np.allclose(robot.fk(q_pin), T, atol=1e-5), "CLIK did not converge"
    row(
        "IK pose, seed 0.2 rad off",
        "Pinocchio + Python CLIK",
        lambda: robot.ik(T, q0, position_tolerance=1e-6, rotation_tolerance=1e-6),
        clik,
        f"iterations: uvs {res.iterations}, CLIK {it_pin}",
    )


# --- triangulation: OpenCV -------------------------------------------------------------------
F, W, H = 554.26, 640, 480
K = np.array([[F, 0, W / 2], [0, F, H / 2], [0, 0, 1.0]])
T_LR = np.array([-0.2, 0.0, 0.0])


def triangulation() -> None:
    import cv2

    rig = uvs.StereoRig(K, K, np.eye(3), T_LR, size=(W, H))
    Pl, Pr = rig.projection_matrices()
    rng = np.random.default_rng(1)
    for n in (1, 100):
        X = np.column_stack([rng.uniform(-0.3, 0.3, (n, 2)), rng.uniform(1.0, 2.0, n)])
        xl, xr = rig.project(X)
        xl_t, xr_t = np.ascontiguousarray(xl.T), np.ascontiguousarray(xr.T)

        def cv():
            h = cv2.triangulatePoints(Pl, Pr, xl_t, xr_t)
            return (h[:3] / h[3]).T

        assert np.allclose(cv(), uvs.triangulate(Pl, Pr, xl, xr), atol=1e-8), "triangulation differs"
        row(f"triangulate {n} point{'s' if n > 1 else ''}", "OpenCV", lambda: uvs.triangulate(Pl, Pr, xl, xr), cv)


# --- capsule distance: coal ------------------------------------------------------------------
def capsules() -> None:
    import coal

    a0, a1, ra = np.array([0.0, 0, 0]), np.array([0.4, 0.1, 0.3]), 0.06
    b0, b1, rb = np.array([0.3, -0.4, 0.6]), np.array([0.2, 0.4, 0.5]), 0.08

    def placement(p0, p1):
        """coal's capsule lies along its local z, centred: the pose of the axis p0-p1."""
        axis = p1 - p0
        z = axis / np.linalg.norm(axis)
        x = np.cross(z, [1.0, 0, 0])
        x /= np.linalg.norm(x)
        return coal.Transform3s(np.column_stack([x, np.cross(z, x), z]), (p0 + p1) / 2)

    def obj(p0, p1, r):
        return coal.CollisionObject(coal.Capsule(r, np.linalg.norm(p1 - p0)), placement(p0, p1))

    oa, ob = obj(a0, a1, ra), obj(b0, b1, rb)
    req, res = coal.DistanceRequest(), coal.DistanceResult()

    def co():
        res.clear()
        return coal.distance(oa, ob, req, res)

    d = uvs.capsule_distance(a0, a1, ra, b0, b1, rb)[0]
    assert abs(d - co()) < 1e-9, "capsule distance differs"
    row(
        "capsule-capsule distance",
        "coal",
        lambda: uvs.capsule_distance(a0, a1, ra, b0, b1, rb),
        co,
        "coal objects prebuilt",
    )

    def co_placed():
        # The same inputs as uvs (axis end points): place both capsules, then query.
        oa.setTransform(placement(a0, a1))
        ob.setTransform(placement(b0, b1))
        res.clear()
        return coal.distance(oa, ob, req, res)

    assert abs(d - co_placed()) < 1e-9, "capsule distance differs"
    row(
        "capsule-capsule from end points",
        "coal (+ numpy placement)",
        lambda: uvs.capsule_distance(a0, a1, ra, b0, b1, rb),
        co_placed,
        "coal poses set per call",
    )


# --- registration: numpy ---------------------------------------------------------------------
def kabsch(A, B):
    ca, cb = A.mean(axis=0), B.mean(axis=0)
    U, _, Vt = np.linalg.svd((A - ca).T @ (B - cb))
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(Vt.T @ U.T))])
    R = Vt.T @ D @ U.T
    return R, cb - R @ ca


def registration() -> None:
    rng = np.random.default_rng(2)
    A = rng.uniform(-0.5, 0.5, (100, 3))
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    R = q * np.sign(np.linalg.det(q))
    B = A @ R.T + [0.1, -0.2, 0.3] + rng.normal(0, 1e-3, A.shape)
    Ru, tu = uvs.rigid_transform(A, B)
    Rn, tn = kabsch(A, B)
    assert np.allclose(Ru, Rn, atol=1e-9) and np.allclose(tu, tn, atol=1e-9), "registration differs"
    row("rigid registration 100 pts", "numpy (Kabsch)", lambda: uvs.rigid_transform(A, B), lambda: kabsch(A, B))


# --- EKF step: filterpy ----------------------------------------------------------------------
def ekf() -> None:
    from filterpy.kalman import ExtendedKalmanFilter

    rig = uvs.StereoRig(K, K, np.eye(3), T_LR, size=(W, H))
    dt, sigma, psd = 1 / 30, 0.3, 1.0
    p = np.array([0.1, -0.05, 1.5])
    xl, xr = rig.project(p[None])
    left, right = xl[0], xr[0]

    ours = uvs.TargetEkf(rig, pixel_sigma=sigma, acceleration_psd=psd)
    ours.update(0.0, left, right)
    clock = [0.0]

    def uvs_step():
        clock[0] += dt
        ours.predict_to(clock[0])
        return ours.update(clock[0], left, right)

    def hx(x):
        X, Y, Z = x[:3]
        return np.array([F * X / Z + W / 2, F * Y / Z + H / 2, F * (X + T_LR[0]) / Z + W / 2, F * Y / Z + H / 2])

    def hjac(x):
        X, Y, Z = x[:3]
        Xr = X + T_LR[0]
        J = np.zeros((4, 6))
        J[0, 0], J[0, 2] = F / Z, -F * X / Z**2
        J[1, 1], J[1, 2] = F / Z, -F * Y / Z**2
        J[2, 0], J[2, 2] = F / Z, -F * Xr / Z**2
        J[3, 1], J[3, 2] = F / Z, -F * Y / Z**2
        return J

    theirs = ExtendedKalmanFilter(dim_x=6, dim_z=4)
    theirs.x = np.r_[p, 0, 0, 0]
    theirs.F = np.block([[np.eye(3), dt * np.eye(3)], [np.zeros((3, 3)), np.eye(3)]])
    q1 = np.array([[dt**3 / 3, dt**2 / 2], [dt**2 / 2, dt]]) * psd
    theirs.Q = np.kron(q1, np.eye(3))
    theirs.R = sigma**2 * np.eye(4)
    theirs.P = np.eye(6) * 0.01
    z = np.r_[left, right]

    def filterpy_step():
        theirs.predict()
        theirs.update(z, hjac, hx)

    assert uvs_step() == "accepted"
    filterpy_step()
    assert np.allclose(theirs.x[:3], ours.estimate()["p_cam"], atol=1e-3), "EKF estimates differ"
    row("EKF predict + update (stereo px)", "filterpy", uvs_step, filterpy_step, "6-state CV, 4-D measurement")


def markers() -> None:
    import cv2

    rng = np.random.default_rng(5)
    img = np.full((480, 640), 140, np.uint8)
    d = cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_4X4_50)
    for k, marker_id in enumerate((3, 11, 27, 40)):
        pattern = cv2.aruco.generateImageMarker(d, marker_id, 240, borderBits=1)
        tex = cv2.copyMakeBorder(pattern, 80, 80, 80, 80, cv2.BORDER_CONSTANT, value=255)
        side = 50 + 5 * k
        cx, cy = (k + 0.5) * 160, 240 + rng.uniform(-80, 80)
        outer = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], np.float32) * side * 400 / 480 + [cx, cy]
        src = np.array([[0, 0], [399, 0], [399, 399], [0, 399]], np.float32)
        H = cv2.getPerspectiveTransform(src, outer.astype(np.float32))
        warped = cv2.warpPerspective(tex, H, (640, 480), borderValue=0)
        cover = cv2.warpPerspective(np.full_like(tex, 255), H, (640, 480))
        img = np.where(cover > 0, warped, img).astype(np.uint8)
    img = cv2.GaussianBlur(img, (0, 0), 0.7)
    img = np.clip(img + rng.normal(0, 2.0, img.shape), 0, 255).astype(np.uint8)
    params = cv2.aruco.DetectorParameters()
    params.cornerRefinementMethod = cv2.aruco.CORNER_REFINE_SUBPIX
    params.cornerRefinementWinSize = 3
    params.cornerRefinementMinAccuracy = 0.01
    detector = cv2.aruco.ArucoDetector(d, params)
    ids, _ = uvs.detect_markers(img, "DICT_4X4_50")
    _, cv_ids, _ = detector.detectMarkers(img)
    assert sorted(ids.tolist()) == sorted(cv_ids.ravel().tolist()) == [3, 11, 27, 40], (ids, cv_ids)
    row(
        "ArUco detection 640x480, 4 markers",
        f"OpenCV {cv2.__version__} aruco",
        lambda: uvs.detect_markers(img, "DICT_4X4_50"),
        lambda: detector.detectMarkers(img),
        "uvs: Debian's OpenCV 4.6",
    )


def main() -> int:
    t0 = time.perf_counter()
    for part in (kinematics, triangulation, capsules, registration, ekf, markers):
        try:
            part()
        except ImportError as e:
            print(f"skipped {part.__name__}: {e}", file=sys.stderr)
    widths = (34, 24, 10, 10, 7)
    head = ("task", "peer", "uvs", "peer", "peer/uvs")
    print(" ".join(h.ljust(w) for h, w in zip(head, widths)) + " note")
    print("-" * (sum(widths) + len(widths) + 20))
    for task, peer, ours, theirs, note in ROWS:
        cells = (task, peer, fmt(ours), fmt(theirs), f"{theirs / ours:.2f}x")
        print(" ".join(c.ljust(w) for c, w in zip(cells, widths)) + " " + note)
    print(
        f"\nPer-call medians of {REPEATS} repeats, every call made from Python on both sides: the "
        "Python-call overhead\n(argument conversion, result allocation) is in both columns. "
        f"peer/uvs > 1 means uvs is faster. Total {time.perf_counter() - t0:.1f} s."
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
