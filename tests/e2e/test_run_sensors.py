"""End-to-end tests of `uvs-cli run` with live sensors: cameras replayed from image files and a
skeleton tracker sending JSON over UDP on loopback, against `robot-sim`. The images are drawn
here with PyPI's OpenCV from a known target pose through a known rig, so the run's detections
are checked against OpenCV's own detector on the same files, and its target estimate against
the pose the images were drawn from. Every server is started here on 127.0.0.1 and stopped
here, and every wait is bounded.
"""

import json
import socket
import subprocess
import threading
import time
from pathlib import Path

import cv2
import numpy as np
from mcap.reader import make_reader

from test_cli import BIN, ROOT, cli  # noqa: F401  (BIN: the binary must exist)
from test_robot_cli import free_port, robot_sim  # noqa: F401  (the fixture)

RIG = ROOT / "data" / "rigs" / "webcams-640x480.toml"
FPS = 30.0
SIDE = 0.08  # the target marker's black square (m): the controller's default
# The target in the left camera's frame (m), facing the cameras.
TARGET_CAM = np.array([0.06, -0.04, 1.1])


def rig_cameras():
    import tomllib
    rig = tomllib.loads(RIG.read_text())
    cams = [(np.array(rig[s]["K"]), np.array(rig[s]["distortion"])) for s in ("left", "right")]
    return cams, np.array(rig["stereo"]["R_lr"]), np.array(rig["stereo"]["t_lr_m"])


def marker_corners_cam(centre):
    """The target's corners in the left camera's frame, in OpenCV's order (top-left first) for a
    marker that faces the camera upright."""
    h = SIDE / 2
    return np.array([centre + d for d in ([-h, -h, 0], [h, -h, 0], [h, h, 0], [-h, h, 0])])


def draw(K, dist, corners_cam_frame, size=(640, 480)):
    """An image of the marker with id 0 (DICT_4X4_50) at the given corners (this camera's
    frame), drawn by a homography of the printed marker into the projected corners."""
    px, _ = cv2.projectPoints(corners_cam_frame, np.zeros(3), np.zeros(3), K, dist)
    px = px.reshape(4, 2).astype(np.float32)
    marker = cv2.aruco.generateImageMarker(
        cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_4X4_50), 0, 240)
    pad = 80
    printed = cv2.copyMakeBorder(marker, pad, pad, pad, pad, cv2.BORDER_CONSTANT, value=255)
    # The black square's outer edges (pixel centres at integers: its first pixel spans
    # pad - 0.5 to pad + 0.5).
    a, b = pad - 0.5, pad + 240 - 0.5
    src = np.float32([[a, a], [b, a], [b, b], [a, b]])
    H = cv2.getPerspectiveTransform(src, px)
    # Distortion bends the marker's edges only slightly at this size; the corners are exact.
    image = cv2.warpPerspective(printed, H, size, flags=cv2.INTER_AREA, borderValue=170)
    return image, px


def write_sequence(folder, K, dist, corners, frames, t0=12.5):
    folder.mkdir(parents=True)
    times = []
    for k in range(frames):
        image, px = draw(K, dist, corners)
        name = f"{k:04d}.png"
        cv2.imwrite(str(folder / name), image)
        times.append(f"{name},{t0 + k / FPS:.6f}")
    (folder / "times.csv").write_text("\n".join(times) + "\n")
    return px


def person(x):
    """A person standing upright at (x, 0.8) m in the base frame: 25 Kinect v2 joints."""
    j = np.zeros((25, 3))
    j[:, 0] = x
    j[:, 1] = 0.8
    heights = np.linspace(0.9, 1.7, 25)
    j[:, 2] = heights
    j[3] = [x, 0.8, 1.75]  # head
    return j


def test_run_with_image_files_and_a_udp_skeleton(tmp_path, robot_sim):
    (Kl, dl), (Kr, dr), R_lr, t_lr = (*rig_cameras()[0], *rig_cameras()[1:])
    corners_left = marker_corners_cam(TARGET_CAM)
    corners_right = corners_left @ R_lr.T + t_lr
    frames = 150
    px_left = write_sequence(tmp_path / "left", Kl, dl, corners_left, frames)
    write_sequence(tmp_path / "right", Kr, dr, corners_right, frames)
    port = free_port()
    sim = robot_sim()
    cell = tmp_path / "cell.toml"
    cell.write_text(f"""
[robot]
motion_port = {sim.motion}
state_port = {sim.state}
[script]
scenario = "default"
[rig]
file = "{RIG}"
[cameras]
source = "files"
left = "left"
right = "right"
exposure_latency_s = 0.03
[skeleton]
source = "udp"
port = {port}
""")
    out = tmp_path / "run"
    p = subprocess.Popen([str(BIN), "run", "--cell", str(cell), "--duration", "6", "--out",
                          str(out), "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True)
    # The tracker: a person 0.8 m in front of the robot, at 30 Hz with UNIX capture times
    # 20 ms old, until the run ends.
    sent = []
    done = threading.Event()

    def tracker():
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            while not done.is_set():
                j = person(0.8)
                msg = {"t_s": time.time() - 0.02, "joints": j.tolist()}
                s.sendto(json.dumps(msg).encode(), ("127.0.0.1", port))
                sent.append(msg)
                time.sleep(1 / 30)

    thread = threading.Thread(target=tracker)
    thread.start()
    try:
        stdout, stderr = p.communicate(timeout=90)
    finally:
        done.set()
        thread.join()
    assert p.returncode == 0, stderr
    s = json.loads((out / "summary.json").read_text())
    # What the sources were, and what a run without a truth of target and rig cannot grade.
    assert s["sources"] == {"cameras": "live", "skeleton": "live"}
    assert s["tracking"]["rms_mm"] is None and s["calibration"]["workspace_error_mm"] is None
    cams = s["cameras"]
    # 150 pairs at 30 fps fit the 6 s run; a few may be dropped on a busy machine, none refused.
    assert cams["source"] == "files" and cams["ended"] is True, cams
    assert cams["pairs"] == frames and cams["delivered"] + cams["dropped"] == frames, cams
    assert cams["dropped"] <= 3, cams
    sk = s["skeleton"]
    assert sk["refused"] == 0 and sk["refused_clock"] == 0, sk
    assert sk["delivered"] >= 0.8 * 30 * 5, sk

    with open(out / "run.mcap", "rb") as f:
        msgs = list(make_reader(f).iter_messages(topics=["/uvs/camera", "/uvs/tick"]))
    camera = [json.loads(m.data) for _, c, m in msgs if c.topic == "/uvs/camera"]
    ticks = [json.loads(m.data) for _, c, m in msgs if c.topic == "/uvs/tick"]
    delivered = [c["delivered"] for c in camera if c["delivered"]]
    assert len(delivered) == cams["delivered"]
    # The run's corners are OpenCV's (PyPI's detector, sub-pixel corners as uvs sets them) on
    # the same files, and within a fraction of a pixel of where the images drew them.
    params = cv2.aruco.DetectorParameters()
    params.cornerRefinementMethod = cv2.aruco.CORNER_REFINE_SUBPIX
    params.cornerRefinementWinSize = 3
    ref = cv2.aruco.ArucoDetector(cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_4X4_50), params)
    found, ids, _ = ref.detectMarkers(cv2.imread(str(tmp_path / "left" / "0000.png"),
                                                 cv2.IMREAD_GRAYSCALE))
    assert ids is not None and list(ids.ravel()) == [0]
    run_corners = np.array(delivered[0]["target_left"])
    assert np.abs(run_corners - found[0].reshape(4, 2)).max() < 0.05
    assert np.abs(run_corners - px_left).max() < 0.5
    # Capture times keep the files' spacing (times.csv) on the run's clock.
    t = np.array([d["t_capture_s"] for d in delivered])
    steps = np.round(np.diff(t) * FPS)
    assert np.allclose(np.diff(t), steps / FPS, atol=1e-6)
    # The target estimate (the filter, left camera frame) is where the images were drawn from:
    # triangulated at 1.1 m with a 0.2 m baseline.
    late = [k["controller"]["target_cam"] for k in ticks if k["t_s"] > 3.0
            and k["controller"].get("target_cam")]
    assert late
    p_cam = np.array(late[-1]["p_cam"])
    assert np.linalg.norm(p_cam - TARGET_CAM) < 0.01, p_cam
    # The person is the one the tracker sent: its head as logged, and the controller's distance
    # to it agrees with the log's (both from the same skeleton).
    heads = [k["person_head"] for k in ticks if k["t_s"] > 1.0]
    assert heads and np.allclose(heads[-1], person(0.8)[3], atol=1e-6)
    pairs = [(k["min_human_m"], k["controller"]["min_human_distance_m"]) for k in ticks
             if k["t_s"] > 1.0 and k["min_human_m"] is not None
             and k["controller"].get("min_human_distance_m") is not None]
    assert pairs
    assert max(abs(a - b) for a, b in pairs) < 0.05, pairs[:5]
    assert s["safety"]["min_human_distance_m"] is not None
    # `report` re-derives the same summary from the log.
    rep = cli("report", out / "run.mcap", "--out", tmp_path / "rep")
    assert rep.returncode == 0, rep.stderr
    assert "equals the one the run logged" in rep.stdout


def test_live_sensor_keys_are_checked(tmp_path):
    port = free_port()  # nobody listens: every error must come before the robot is needed
    head = f"[robot]\nmotion_port = {port}\nstate_port = {port}\nconnect_timeout_s = 0.5\n"
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    for text, needle in [
        ('[cameras]\nsource = "files"\nleft = "nowhere"\nright = "nowhere"\n', "cameras"),
        ('[cameras]\nsource = "devices"\nleft = "left.png"\nright = "1"\n', "cameras.left"),
        ('[cameras]\nsource = "files"\nleft = "a"\n', "cameras.right"),
        ('[cameras]\nsource = "none"\nleft = "0"\n', "cameras.left"),
        ('[cameras]\nsource = "files"\nleft = "a"\nright = "b"\nfps = 0.0\n', "cameras.fps"),
        ('[skeleton]\nsource = "file"\n', "skeleton.file"),
        ('[skeleton]\nsource = "udp"\nfile = "x.jsonl"\n', "skeleton.file"),
        ('[skeleton]\nsource = "udp"\nlatency_s = -1.0\n', "skeleton.latency_s"),
        ('[skeleton]\nsource = "kinect"\n', "source"),
    ]:
        path = tmp_path / "cell.toml"
        path.write_text(head + text)
        p = cli("run", "--cell", path, "--out", tmp_path / "bad", timeout=30)
        assert p.returncode == 2, (text, p.stderr)
        assert needle in p.stderr and len(p.stderr.strip().splitlines()) == 1, (text, p.stderr)
        assert not (tmp_path / "bad").exists()


def test_the_tx90_template_parses_and_names_its_missing_camera(tmp_path):
    """The template for a real cell: every key parses; here it stops at the first camera, which
    this machine does not have (before any connection: its host is replaced by loopback)."""
    text = (ROOT / "data" / "cells" / "tx90-template.toml").read_text()
    port = free_port()
    text = text.replace('host = "192.168.0.254"', 'host = "127.0.0.1"')
    text = text.replace("motion_port = 11000", f"motion_port = {port}")
    text = text.replace("state_port = 11002", f"state_port = {port}")
    text = text.replace("connect_timeout_s = 10.0", "connect_timeout_s = 0.5")
    assert "192.168" not in text
    path = tmp_path / "cell.toml"
    path.write_text(text)
    p = cli("run", "--cell", path, "--out", tmp_path / "out", timeout=30)
    assert p.returncode == 2
    if Path("/dev/video0").exists():
        assert "no joint state from the robot" in p.stderr or "cameras" in p.stderr, p.stderr
    else:
        assert "cameras.left: `0`: there is no /dev/video0" in p.stderr, p.stderr
