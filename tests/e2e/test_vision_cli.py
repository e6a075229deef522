"""End-to-end tests of the camera commands of uvs-cli: `render-board` → `calibrate-rig` against
the rendered rig's truth and against PyPI's OpenCV calibrating the same images; `detect` on
image sequences with its MCAP read back by the `mcap` package; `simulate --camera rendered`
writing decodable images; the bad inputs (exit 2, one line, nothing half-written).
"""

import base64
import json
import shutil
import tomllib
from pathlib import Path

import cv2
import numpy as np
import pytest

from test_cli import BIN, ROOT, cli, read_mcap  # noqa: F401  (BIN: the binary must exist)

BOARD = ROOT / "data" / "boards" / "charuco-7x5.toml"
RIG = ROOT / "data" / "rigs" / "webcams-640x480.toml"
VIEWS = 30


@pytest.fixture(scope="module")
def rendered(tmp_path_factory):
    out = tmp_path_factory.mktemp("board") / "views"
    p = cli("render-board", "--board", BOARD, "--rig", RIG, "--views", VIEWS, "--seed", 3,
            "--out", out)
    assert p.returncode == 0, p.stderr
    return out


@pytest.fixture(scope="module")
def calibrated(rendered):
    rig_path = rendered.parent / "RIG.toml"
    p = cli("calibrate-rig", "--left", rendered / "left", "--right", rendered / "right",
            "--board", BOARD, "--out", rig_path)
    assert p.returncode == 0, p.stderr
    return tomllib.loads(rig_path.read_text()), p


def opencv_calibration(views):
    """PyPI OpenCV (5.x): ChArUco corners, each camera, then the pair, on the same images."""
    board_spec = tomllib.loads(BOARD.read_text())
    dictionary = cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, board_spec["dictionary"]))
    board = cv2.aruco.CharucoBoard((board_spec["squares_x"], board_spec["squares_y"]),
                                   board_spec["square_length_m"], board_spec["marker_length_m"],
                                   dictionary)
    detector = cv2.aruco.CharucoDetector(board)
    per_side = {"left": [], "right": []}
    names = sorted(p.name for p in (views / "left").iterdir())
    size = None
    for name in names:
        for side in ("left", "right"):
            img = cv2.imread(str(views / side / name), cv2.IMREAD_GRAYSCALE)
            size = img.shape[::-1]
            corners, ids, _, _ = detector.detectBoard(img)
            per_side[side].append({} if ids is None else
                                  {int(i): c.reshape(2) for i, c in zip(ids.ravel(), corners)})
    obj_all = board.getChessboardCorners()
    cams = {}
    for side in ("left", "right"):
        obj, img = [], []
        for view in per_side[side]:
            if len(view) >= 8:
                ids = sorted(view)
                obj.append(obj_all[ids].astype(np.float32))
                img.append(np.array([view[i] for i in ids], np.float32))
        rms, K, d, _, _ = cv2.calibrateCamera(obj, img, size, None, None,
                                              flags=cv2.CALIB_FIX_K3)
        cams[side] = (K, d.ravel())
    obj, il, ir = [], [], []
    for vl, vr in zip(per_side["left"], per_side["right"]):
        common = sorted(set(vl) & set(vr))
        if len(common) >= 8:
            obj.append(obj_all[common].astype(np.float32))
            il.append(np.array([vl[i] for i in common], np.float32))
            ir.append(np.array([vr[i] for i in common], np.float32))
    (Kl, dl), (Kr, dr) = cams["left"], cams["right"]
    out = cv2.stereoCalibrate(obj, il, ir, Kl, dl, Kr, dr, size, flags=cv2.CALIB_FIX_INTRINSIC)
    R, t = out[5], out[6]
    return cams, R, t.ravel()


def test_calibrate_rig_recovers_the_rendered_rig(rendered, calibrated):
    rig, p = calibrated
    truth = tomllib.loads((rendered / "rig-truth.toml").read_text())
    truth_file = tomllib.loads(RIG.read_text())
    assert np.allclose(truth["left"]["K"], truth_file["left"]["K"])
    assert rig["quality"]["views"] >= 20
    for side in ("left", "right"):
        K, Kt = np.array(rig[side]["K"]), np.array(truth[side]["K"])
        assert abs(K[0, 0] / Kt[0, 0] - 1) < 0.01, (side, K, Kt)
        assert abs(K[1, 1] / Kt[1, 1] - 1) < 0.01, (side, K, Kt)
        assert np.abs(K[:2, 2] - Kt[:2, 2]).max() < 4.0, (side, K, Kt)
        k1, k1t = rig[side]["distortion"][0], truth[side]["distortion"][0]
        assert abs(k1 - k1t) < 0.02, (side, k1, k1t)
        assert rig["quality"][f"{side}_rms_px"] < 0.5
    t, tt = np.array(rig["stereo"]["t_lr_m"]), np.array(truth["stereo"]["t_lr_m"])
    assert np.linalg.norm(t - tt) < 0.005, (t, tt)
    R, Rt = np.array(rig["stereo"]["R_lr"]), np.array(truth["stereo"]["R_lr"])
    angle = np.degrees(np.arccos(np.clip((np.trace(R.T @ Rt) - 1) / 2, -1, 1)))
    assert angle < 0.5, angle
    assert "wrote" in p.stdout


def test_calibrate_rig_agrees_with_opencv_python(rendered, calibrated):
    rig, _ = calibrated
    cams, R, t = opencv_calibration(rendered)
    for side in ("left", "right"):
        K = np.array(rig[side]["K"])
        Kcv, _ = cams[side]
        assert abs(K[0, 0] / Kcv[0, 0] - 1) < 0.01, (side, K, Kcv)
        assert np.abs(K[:2, 2] - Kcv[:2, 2]).max() < 4.0, (side, K, Kcv)
    assert np.linalg.norm(np.array(rig["stereo"]["t_lr_m"]) - t) < 0.005
    Rr = np.array(rig["stereo"]["R_lr"])
    angle = np.degrees(np.arccos(np.clip((np.trace(Rr.T @ R) - 1) / 2, -1, 1)))
    assert angle < 0.5


def test_the_calibrated_rig_file_loads_in_python(calibrated, rendered):
    import uvs  # the module `make test-python` installed

    rig = uvs.StereoRig.from_file(str(rendered.parent / "RIG.toml"))
    assert rig.baseline == pytest.approx(0.2, abs=0.005)


def test_calibrate_rig_refusals(rendered, tmp_path):
    # Too few views: 5 pairs.
    few = tmp_path / "few"
    for side in ("left", "right"):
        (few / side).mkdir(parents=True)
        for f in sorted((rendered / side).iterdir())[:5]:
            shutil.copy(f, few / side / f.name)
    out = tmp_path / "RIG.toml"
    p = cli("calibrate-rig", "--left", few / "left", "--right", few / "right", "--board", BOARD,
            "--out", out)
    assert p.returncode == 2
    assert len(p.stderr.strip().splitlines()) == 1 and "at least 10" in p.stderr, p.stderr
    assert not out.exists() and not list(tmp_path.glob("*.partial"))
    # Left and right of different lengths.
    (few / "right" / sorted(p.name for p in (few / "right").iterdir())[0]).unlink()
    p = cli("calibrate-rig", "--left", few / "left", "--right", few / "right", "--board", BOARD,
            "--out", out)
    assert p.returncode == 2 and "same number" in p.stderr, p.stderr
    # One view 12 times (one where both cameras see the whole board): the intrinsics are
    # unobservable.
    detector = cv2.aruco.CharucoDetector(cv2.aruco.CharucoBoard(
        (7, 5), 0.04, 0.03, cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_4X4_50)))

    def corners(path):
        c, _, _, _ = detector.detectBoard(cv2.imread(str(path), cv2.IMREAD_GRAYSCALE))
        return 0 if c is None else len(c)

    name = next(p.name for p in sorted((rendered / "left").iterdir())
                if corners(p) == 24 and corners(rendered / "right" / p.name) == 24)
    same = tmp_path / "same"
    for side in ("left", "right"):
        (same / side).mkdir(parents=True)
        for k in range(12):
            shutil.copy(rendered / side / name, same / side / f"view-{k:04}.png")
    p = cli("calibrate-rig", "--left", same / "left", "--right", same / "right", "--board",
            BOARD, "--out", out)
    assert p.returncode == 2 and "unobservable" in p.stderr, p.stderr
    assert not out.exists()


BAD_FILES = {
    "unknown board key": ("board", 'kind = "charuco"\nsquares_x = 7\nsquares_y = 5\n'
                          'square_length_m = 0.04\nmarker_length_m = 0.03\n'
                          'dictionary = "DICT_4X4_50"\ncolour = "red"\n', "colour"),
    "unknown dictionary": ("board", 'kind = "charuco"\nsquares_x = 7\nsquares_y = 5\n'
                           'square_length_m = 0.04\nmarker_length_m = 0.03\n'
                           'dictionary = "DICT_9X9"\n', "DICT_9X9"),
    "board wrong type": ("board", 'kind = "charuco"\nsquares_x = "seven"\nsquares_y = 5\n'
                         'square_length_m = 0.04\nmarker_length_m = 0.03\n'
                         'dictionary = "DICT_4X4_50"\n', "squares_x"),
    "rig K singular": ("rig", RIG.read_text().replace("[[560.0, 0.0, 318.0]",
                                                      "[[0.0, 0.0, 318.0]"), "left.K"),
    "rig unknown key": ("rig", RIG.read_text() + "\nexposure = 3\n", "exposure"),
}


@pytest.mark.parametrize("case", sorted(BAD_FILES))
def test_bad_board_and_rig_files(case, tmp_path):
    kind, text, named = BAD_FILES[case]
    bad = tmp_path / f"{kind}.toml"
    bad.write_text(text)
    out = tmp_path / "views"
    board, rig = (bad, RIG) if kind == "board" else (BOARD, bad)
    p = cli("render-board", "--board", board, "--rig", rig, "--views", 2, "--out", out)
    assert p.returncode == 2, p.stderr
    assert len(p.stderr.strip().splitlines()) == 1 and named in p.stderr, p.stderr
    assert not out.exists() and not (tmp_path / "views.partial").exists()


@pytest.mark.parametrize("source", ["missing-dir", "empty-dir", "not-a-video.avi", "9"])
def test_detect_refuses_sources_that_do_not_open(source, tmp_path):
    if source == "empty-dir":
        (tmp_path / source).mkdir()
    if source.endswith(".avi"):
        (tmp_path / source).write_bytes(b"not a video")
    src = source if source == "9" else tmp_path / source
    p = cli("detect", "--left", src, "--right", src, "--out", tmp_path / "out")
    assert p.returncode == 2, p.stderr
    assert len(p.stderr.strip().splitlines()) == 1, p.stderr
    assert not (tmp_path / "out" / "detect.mcap").exists()


def test_detect_unknown_dictionary(rendered, tmp_path):
    p = cli("detect", "--left", rendered / "left", "--right", rendered / "right",
            "--dictionary", "DICT_4X4_51")
    assert p.returncode == 2 and "DICT_4X4_51" in p.stderr and "DICT_4X4_50" in p.stderr


def test_detect_logs_images_detections_and_poses(rendered, tmp_path):
    out = tmp_path / "detect"
    p = cli("detect", "--left", rendered / "left", "--right", rendered / "right",
            "--rig", rendered / "rig-truth.toml", "--out", out, "--marker-length-m", 0.03,
            "--image-rate", 30)
    assert p.returncode == 0, p.stderr
    assert f"{VIEWS} deliveries ({VIEWS} pairs)" in p.stdout, p.stdout
    summary, messages = read_mcap(out / "detect.mcap")
    topics = {c.topic for _, c, _ in messages}
    assert {"/camera/left/image", "/camera/right/image", "/camera/left/annotations",
            "/camera/right/annotations", "/tf"} <= topics
    images = [json.loads(m.data) for _, c, m in messages if c.topic == "/camera/left/image"]
    assert len(images) == VIEWS
    img = cv2.imdecode(np.frombuffer(base64.b64decode(images[0]["data"]), np.uint8),
                       cv2.IMREAD_GRAYSCALE)
    assert img.shape == (480, 640)
    # The detections match PyPI OpenCV's on the same PNG: the same ids, the same marker within
    # 3 px. A ChArUco marker's corner sits a few pixels from a chessboard corner, inside both
    # refinement windows, and OpenCV 4.6 and 5.x settle differently there (measured on the view
    # with the largest markers, ~27 px: up to 2.6 px apart). On markers with a white margin,
    # as the tracked ones are, the two agree to 0.06 px RMS (tests/python/test_vision.py).
    params = cv2.aruco.DetectorParameters()  # uvs's defaults: sub-pixel corners, window 3
    params.cornerRefinementMethod = cv2.aruco.CORNER_REFINE_SUBPIX
    params.cornerRefinementWinSize = 3
    params.cornerRefinementMinAccuracy = 0.01
    ref = cv2.aruco.ArucoDetector(cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_4X4_50),
                                  params)
    found = []
    for k, path in enumerate(sorted((rendered / "left").iterdir())):
        corners, ids, _ = ref.detectMarkers(cv2.imread(str(path), cv2.IMREAD_GRAYSCALE))
        if ids is not None:
            side = np.mean([np.linalg.norm(c[0][1] - c[0][0]) for c in corners])
            found.append((side, k, corners, ids))
    side, k, corners, ids = max(found, key=lambda f: f[0])
    assert side >= 25, side
    annotations = [json.loads(m.data) for _, c, m in messages
                   if c.topic == "/camera/left/annotations"]
    ours = {int(t["text"]): np.array([[q["x"], q["y"]] for q in pts["points"]])
            for t, pts in zip(annotations[k]["texts"], annotations[k]["points"])}
    # uvs's defaults (a lower perimeter limit) may find a marker more.
    assert set(ids.ravel().tolist()) <= set(ours) and len(ours) >= 3
    for i, c in zip(ids.ravel(), corners):
        assert np.abs(ours[int(i)] - c.reshape(4, 2)).max() < 3.0, (i, ours[int(i)], c)
    # Triangulated marker poses: neighbouring markers of a row sit two squares apart, and each
    # measures its printed side.
    square = tomllib.loads(BOARD.read_text())["square_length_m"]
    gaps, sides = [], []
    for _, c, m in messages:
        if c.topic != "/tf":
            continue
        tf = {t["child_frame_id"]: t for t in json.loads(m.data)["transforms"]}
        sides += [t["side_m"] for t in tf.values()]
        for a, b in [(0, 1), (1, 2), (4, 5)]:  # same-row neighbours of the 7 × 5 layout
            if f"marker_{a}" in tf and f"marker_{b}" in tf:
                pa, pb = (np.array([tf[f"marker_{k}"]["translation"][x] for x in "xyz"])
                          for k in (a, b))
                gaps.append(np.linalg.norm(pa - pb))
    assert len(gaps) >= 20
    assert np.median(np.abs(np.array(gaps) - 2 * square)) < 0.002, np.median(gaps)
    # The sides come out 4 % short (median 28.8 mm of 30): the marker corners' refinement
    # towards the chessboard (above) moves them; the centres, which the gaps measure, stay.
    assert np.median(np.abs(np.array(sides) - 0.03)) < 0.003, np.median(sides)


def test_detect_pairs_by_capture_time(rendered, tmp_path):
    # The right camera's frames arrive 10 ms late, one of them (index 4) is missing: pairs
    # within half a period, the orphan left frame alone.
    for side, offset in (("left", 0.0), ("right", 0.010)):
        d = tmp_path / side
        d.mkdir()
        names = sorted(p.name for p in (rendered / side).iterdir())[:10]
        lines = []
        for k, name in enumerate(names):
            if side == "right" and k == 4:
                continue
            shutil.copy(rendered / side / name, d / name)
            lines.append(f"{name},{k / 30 + offset:.6f}")
        (d / "times.csv").write_text("\n".join(lines) + "\n")
    p = cli("detect", "--left", tmp_path / "left", "--right", tmp_path / "right")
    assert p.returncode == 0, p.stderr
    assert "10 deliveries (9 pairs)" in p.stdout, p.stdout
    assert "frames left 10, right 9" in p.stdout, p.stdout


def test_simulate_rendered_logs_images(tmp_path):
    out = tmp_path / "rendered"
    p = cli("simulate", "--scenario", "default", "--camera", "rendered", "--duration", 1.0,
            "--image-rate", 5, "--out", out, timeout=600)
    assert p.returncode == 0, p.stderr
    _, messages = read_mcap(out / "run.mcap")
    images = [json.loads(m.data) for _, c, m in messages if c.topic == "/camera/left/image"]
    assert 4 <= len(images) <= 6, len(images)
    img = cv2.imdecode(np.frombuffer(base64.b64decode(images[-1]["data"]), np.uint8),
                       cv2.IMREAD_GRAYSCALE)
    assert img.shape == (480, 640) and img.std() > 5  # a scene, not a blank frame
    annotations = [json.loads(m.data) for _, c, m in messages
                   if c.topic == "/camera/left/annotations"]
    assert len(annotations) == len(images)
    assert any(a["points"] for a in annotations), "the detector found no marker in 1 s"


def test_detect_stopped_by_an_unreadable_image_leaves_no_log(rendered, tmp_path):
    for side in ("left", "right"):
        (tmp_path / side).mkdir()
        for f in sorted((rendered / side).iterdir())[:4]:
            shutil.copy(f, tmp_path / side / f.name)
    bad = sorted((tmp_path / "right").iterdir())[2]
    bad.write_bytes(b"\x89PNG not really")
    out = tmp_path / "out"
    p = cli("detect", "--left", tmp_path / "left", "--right", tmp_path / "right", "--out", out)
    assert p.returncode == 2, p.stderr
    assert len(p.stderr.strip().splitlines()) == 1 and bad.name in p.stderr, p.stderr
    assert not (out / "detect.mcap").exists() and not (out / "detect.mcap.partial").exists()
