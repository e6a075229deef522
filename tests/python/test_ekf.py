"""The target filter from Python, against simulated truth (seeded)."""

import numpy as np

import uvs

RNG = np.random.default_rng(11)
F, W, H = 554.26, 640, 480
K = np.array([[F, 0, W / 2], [0, F, H / 2], [0, 0, 1.0]])


def test_filter_beats_raw_triangulation_and_rejects_bad_frames():
    rig = uvs.StereoRig(K, K, np.eye(3), [-0.2, 0.0, 0.0], size=(W, H))
    P_l, P_r = rig.projection_matrices()
    ekf = uvs.TargetEkf(rig, pixel_sigma=0.3)
    raw, filtered = [], []
    for k in range(300):
        t = k / 30.0
        truth = np.array([0.2 * np.sin(0.5 * t), 0.1 * np.cos(0.4 * t), 1.8 + 0.2 * np.sin(0.3 * t)])
        x_l, x_r = rig.project(truth[None])
        x_l = x_l[0] + RNG.normal(0, 0.3, 2)
        x_r = x_r[0] + RNG.normal(0, 0.3, 2)
        ekf.predict_to(t)
        outcome = ekf.update(t, x_l, x_r)
        assert outcome in ("initialised", "accepted"), outcome
        e = ekf.estimate()
        if k > 30:
            filtered.append(np.linalg.norm(e["p_cam"] - truth))
            raw.append(np.linalg.norm(uvs.triangulate(P_l, P_r, x_l[None], x_r[None])[0] - truth))
    rms = lambda v: float(np.sqrt(np.mean(np.square(v))))
    print(f"RMS error: EKF {rms(filtered) * 1e3:.2f} mm, raw triangulation {rms(raw) * 1e3:.2f} mm")
    assert rms(filtered) < 0.8 * rms(raw)
    assert ekf.update(t, np.array([np.nan, 1.0]), None) == "non_finite"
    assert ekf.update(t, x_l + 40.0, x_r) == "gated"
    counts = ekf.counters()
    assert counts["non_finite"] == 1 and counts["gated"] == 1 and counts["initialised"] == 1
    assert ekf.estimate()["cov_p_cam"].shape == (3, 3)
