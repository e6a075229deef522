"""End-to-end tests of the live channels (`simulate --live`) and of the browser viewer
(`uvs-cli view`) in headless Chromium.

What a person would check, asserted on screenshots and on the counters the page exposes
(`window.uvs`, docs/viewer.md): the arm is drawn where the log says it is (its joints projected
with the page's documented default view, in Python), scrubbing the timeline by clicking it moves
the arm, a live run's frames keep arriving, and the console stays free of errors. The live
server is checked with a protocol client written here from the Foxglove WebSocket spec: what it
serves is byte for byte what the log holds. Every server is started here on 127.0.0.1 and
stopped here; every wait is bounded.
"""

import json
import os
import re
import signal
import socket
import struct
import subprocess
import threading
import time
from contextlib import contextmanager
from pathlib import Path

import cv2
import numpy as np
import pytest
from mcap.reader import make_reader
from websockets.sync.client import connect

from browser import HEIGHT, WIDTH, Browser
from test_cli import BIN, cli

# The page's default view (crates/uvs-cli/web/viewer.js, VIEW; docs/viewer.md).
VIEW_POSITION = np.array([0.5, 2.7, 1.6])
VIEW_TARGET = np.array([0.6, -0.2, 0.4])
VIEW_FOV_DEG = 45.0
# The arm's colour in the log's scene (0.95, 0.55, 0.1), as OpenCV hue (0-180): ~16.
ARM_HUE = (8, 24)
ARM_POINTS = ["link_2", "link_3", "link_4", "link_5", "flange"]


def tick_count(mcap_path):
    with open(mcap_path, "rb") as f:
        return sum(1 for _ in make_reader(f).iter_messages(topics=["/uvs/tick"]))


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def project(p):
    """Pixel of world point p in the default view (three.js: vertical fov, z up)."""
    f = VIEW_TARGET - VIEW_POSITION
    f /= np.linalg.norm(f)
    r = np.cross(f, [0.0, 0.0, 1.0])
    r /= np.linalg.norm(r)
    u = np.cross(r, f)
    d = np.asarray(p) - VIEW_POSITION
    x, y, z = d @ r, d @ u, d @ f
    t = np.tan(np.radians(VIEW_FOV_DEG) / 2)
    ndc = np.array([x / (z * t * WIDTH / HEIGHT), y / (z * t)])
    return np.array([(ndc[0] + 1) / 2 * WIDTH, (1 - ndc[1]) / 2 * HEIGHT])


def arm_mask(image):
    hsv = cv2.cvtColor(image, cv2.COLOR_BGR2HSV)
    h, s, v = hsv[..., 0], hsv[..., 1], hsv[..., 2]
    return (h >= ARM_HUE[0]) & (h <= ARM_HUE[1]) & (s > 90) & (v > 90)


def share_near(mask, center, radius=14):
    yy, xx = np.mgrid[0:HEIGHT, 0:WIDTH]
    disk = (xx - center[0]) ** 2 + (yy - center[1]) ** 2 <= radius**2
    return mask[disk].mean() if disk.any() else 0.0


def tf_frames(mcap_path):
    """[(t_s, {child: position})] of the log's /tf."""
    out = []
    with open(mcap_path, "rb") as f:
        for _, _, m in make_reader(f).iter_messages(topics=["/tf"]):
            msg = json.loads(m.data)
            out.append((m.log_time / 1e9, {
                tf["child_frame_id"]: np.array([tf["translation"][k] for k in "xyz"])
                for tf in msg["transforms"]}))
    return out


def at(frames, t):
    """The last /tf at or before t (what the page shows at t)."""
    return [f for f in frames if f[0] <= t + 1e-9][-1][1]


class Process:
    """A uvs-cli process whose first line on `stream` says where it listens."""

    def __init__(self, args, pattern, stream="stdout", timeout_s=60):
        self.p = subprocess.Popen([str(BIN), *map(str, args)], stdout=subprocess.PIPE,
                                  stderr=subprocess.PIPE, text=True)
        self.lines = {"stdout": [], "stderr": []}
        self.found = threading.Event()
        self.match = None
        for name in ("stdout", "stderr"):
            threading.Thread(target=self._read, args=(name, pattern if name == stream else None),
                             daemon=True).start()
        assert self.found.wait(timeout_s), (self.p.poll(), self.lines)
        assert self.match, self.lines

    def _read(self, name, pattern):
        for line in getattr(self.p, name):
            self.lines[name].append(line)
            if pattern and not self.found.is_set() and (m := re.search(pattern, line)):
                self.match = m.group(1)
                self.found.set()
        if pattern:
            self.found.set()

    def stop(self, timeout_s=30):
        if self.p.poll() is None:
            self.p.send_signal(signal.SIGINT)
        return self.p.wait(timeout=timeout_s)


@contextmanager
def viewer(source):
    v = Process(["view", source, "--port", 0], r"(http://127\.0\.0\.1:\d+/)")
    try:
        yield v.match
    finally:
        assert v.stop() == 0, v.lines


@pytest.fixture(scope="module")
def browser():
    b = Browser()
    yield b
    b.close()


@pytest.fixture(scope="module")
def log_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("view") / "default"
    p = cli("simulate", "--scenario", "default", "--seed", 1, "--duration", 6, "--out", out,
            "--quiet")
    assert p.returncode == 0, p.stderr
    return out / "run.mcap"


def clean(browser):
    browser.errors.clear()


def test_a_log_is_drawn_where_it_says_and_scrubbing_moves_the_arm(browser, log_run):
    frames = tf_frames(log_run)
    clean(browser)
    with viewer(log_run) as url:
        browser.goto(url)
        browser.wait_for("window.uvs && window.uvs.ready", timeout_s=90)
        duration = browser.eval("uvs.duration")
        assert abs(duration - 6.0) < 0.05, duration
        # Two times at which the flange is far apart on the screen.
        t1 = 1.0
        p1 = project(at(frames, t1)["flange"])
        t2 = max((t for t, _ in frames if 2.0 <= t <= 5.8),
                 key=lambda t: np.linalg.norm(project(at(frames, t)["flange"]) - p1))
        slider = browser.eval("(r => [r.left, r.top, r.width, r.height])"
                              "(document.getElementById('slider').getBoundingClientRect())")
        shots, shown = [], []
        for t in (t1, t2):
            # Click the timeline where t is, as a person would.
            browser.click(slider[0] + slider[2] * t / duration, slider[1] + slider[3] / 2)
            browser.pump(0.5)
            shown.append(browser.eval("uvs.t"))
            assert abs(shown[-1] - t) < 0.03 * duration, (t, shown[-1])
            browser.pump(0.3)
            shots.append(browser.screenshot())
        for image, t in zip(shots, shown):
            mask = arm_mask(image)
            joints = at(frames, t)
            near = {name: share_near(mask, project(joints[name])) for name in ARM_POINTS}
            # Each joint of the arm is drawn in the arm's colour where the view projects it.
            assert sum(share > 0.3 for share in near.values()) >= 4, (t, near)
        p2 = project(at(frames, shown[1])["flange"])
        assert np.linalg.norm(p2 - p1) > 60, (p1, p2)
        a, b = arm_mask(shots[0]), arm_mask(shots[1])
        # The arm's picture changed: a wide area is arm-coloured in one shot and not in the
        # other, and the flange's new place is one of those (its old place may be covered by
        # another link at t2).
        assert (a ^ b).sum() > 3000, (a ^ b).sum()
        assert share_near(b & ~a, p2) > 0.3 or share_near(a & ~b, p1) > 0.3, (p1, p2)
        if os.environ.get("UVS_VIEW_SHOTS"):
            for i, image in enumerate(shots):
                cv2.imwrite(os.path.join(os.environ["UVS_VIEW_SHOTS"], f"scrub-{i}.png"), image)
        assert browser.eval("uvs.errors") == []
    assert browser.errors == []


def test_the_timeline_plays_and_marks_the_events(browser, log_run):
    clean(browser)
    with viewer(log_run) as url:
        browser.goto(url)
        browser.wait_for("window.uvs && window.uvs.ready", timeout_s=90)
        with open(log_run, "rb") as f:
            events = [json.loads(m.data) for _, _, m in
                      make_reader(f).iter_messages(topics=["/uvs/events"])]
        marked = ("mode", "calibration", "rig_move_started", "rig_move_ended", "calibration_stalled",
                  "protective_entered", "contact")
        shown = [e for e in events if e["kind"] in marked]
        assert shown, events
        assert browser.eval("document.querySelectorAll('#marks i').length") == len(shown)
        browser.eval("uvs.seek(0.5), uvs.play()")
        before = time.monotonic()
        browser.pump(2.0)
        t = browser.eval("uvs.t")
        elapsed = time.monotonic() - before
        # Played at 1×: the time shown advanced with the wall clock (SwiftShader is slow; the
        # page steps by the frame's real duration, so fewer frames do not slow the clock).
        assert 0.5 + 0.5 * elapsed < t <= 0.5 + elapsed + 0.3, (t, elapsed)
        browser.eval("uvs.pause()")
        stopped = browser.eval("uvs.t")
        browser.pump(0.5)
        assert browser.eval("uvs.t") == stopped
    assert browser.errors == []


def test_a_moved_rig_shows_as_true_and_last_estimated_frusta_apart(browser, tmp_path):
    # rig-move: the rig is knocked at 15 s (0.1 m, 5 deg); while the arm recalibrates there is
    # no estimate, and the page draws the last one beside the true cameras.
    out = tmp_path / "rig-move"
    p = cli("simulate", "--scenario", "rig-move", "--seed", 1, "--duration", 18, "--out", out,
            "--quiet")
    assert p.returncode in (0, 1), p.stderr
    frames, estimates = [], []
    with open(out / "run.mcap", "rb") as f:
        for _, _, m in make_reader(f).iter_messages(topics=["/tf"]):
            tf = {x["child_frame_id"]: [x["translation"][k] for k in "xyz"]
                  for x in json.loads(m.data)["transforms"]}
            frames.append((m.log_time / 1e9, tf))
    before = at(frames, 14.0)
    assert "camera_left_estimate" in before
    during = [(t, tf) for t, tf in frames if 15.5 <= t <= 17.5 and "camera_left_estimate" not in tf]
    assert during, "no estimate-less stretch after the knock"
    t_during = during[len(during) // 2][0]
    last = [tf for t, tf in frames if t <= t_during and "camera_left_estimate" in tf][-1]
    clean(browser)
    with viewer(out / "run.mcap") as url:
        browser.goto(url)
        browser.wait_for("window.uvs && window.uvs.ready", timeout_s=90)
        browser.eval("uvs.seek(14.0)")
        shown = browser.eval("uvs.visibleFrames()")
        assert "camera_left_last" not in shown
        assert np.allclose(shown["camera_left_estimate"], before["camera_left_estimate"], atol=1e-6)
        assert np.linalg.norm(np.subtract(shown["camera_left_estimate"], shown["camera_left"])) < 0.005
        browser.eval(f"uvs.seek({t_during})")
        shown = browser.eval("uvs.visibleFrames()")
        assert "camera_left_estimate" not in shown, shown.keys()
        assert np.allclose(shown["camera_left"], at(frames, t_during)["camera_left"], atol=1e-6)
        assert np.allclose(shown["camera_left_last"], last["camera_left_estimate"], atol=1e-6)
        apart = np.linalg.norm(np.subtract(shown["camera_left_last"], shown["camera_left"]))
        assert apart > 0.05, apart
        # The knock is marked on the timeline.
        assert browser.eval("[...document.querySelectorAll('#marks i')]"
                            ".some(i => i.title.includes('rig_move_started'))")
    assert browser.errors == []


def live_simulate(tmp_path, *extra, duration=12):
    return Process(["simulate", "--scenario", "default", "--seed", 2, "--duration", duration,
                    "--out", tmp_path / "live", "--quiet", "--live", "127.0.0.1:0", *extra],
                   r"live: (ws://127\.0\.0\.1:\d+)", stream="stderr")


def test_a_live_run_is_followed_in_the_browser(browser, tmp_path):
    clean(browser)
    sim = live_simulate(tmp_path, duration=14)
    try:
        with viewer(sim.match) as url:
            browser.goto(url)
            browser.wait_for("window.uvs && window.uvs.ready", timeout_s=60)
            first = browser.eval("[uvs.scenes, uvs.t]")
            browser.pump(3.0)
            second = browser.eval("[uvs.scenes, uvs.t, uvs.fps, uvs.connected]")
            # At 30 Hz for 3 s of wall time the scene arrives ~90 times; the run is paced.
            assert second[0] - first[0] >= 45, (first, second)
            assert 1.5 < second[1] - first[1] < 4.5, (first, second)
            assert second[3] is True
            print(f"viewer: {second[2]:.1f} frames per second in headless Chromium (live)")
            assert arm_mask(browser.screenshot()).sum() > 2000
            status = browser.eval("document.getElementById('status').textContent")
            assert re.search(r"mode\s+(calibrating|tracking|stopped|holding)", status), status
            assert sim.p.wait(timeout=60) in (0, 1), sim.lines
            # The page sees the end of the run (after the messages still queued for it).
            browser.wait_for("uvs.connected === false", timeout_s=20)
    finally:
        sim.stop()
    # The log of a live run is whole.
    ticks = tick_count(tmp_path / "live" / "run.mcap")
    assert ticks == 14000
    assert browser.errors == []


class FoxgloveClient:
    """A Foxglove WebSocket client (foxglove.sdk.v1) written from the protocol's spec."""

    def __init__(self, url):
        self.ws = connect(url, subprotocols=["foxglove.sdk.v1"], open_timeout=5,
                          max_size=None).__enter__()
        assert self.ws.subprotocol == "foxglove.sdk.v1"
        self.channels, self.topic_of = {}, {}

    def text(self, timeout=5):
        while True:
            m = self.ws.recv(timeout=timeout)
            if isinstance(m, str):
                return json.loads(m)

    def subscribe(self, topics):
        while not set(topics) <= {c["topic"] for c in self.channels.values()}:
            op = self.text()
            if op["op"] == "advertise":
                self.channels.update({c["id"]: c for c in op["channels"]})
        subs = [{"id": i, "channelId": cid} for i, (cid, c) in enumerate(self.channels.items())
                if c["topic"] in topics]
        self.topic_of = {s["id"]: self.channels[s["channelId"]]["topic"] for s in subs}
        self.ws.send(json.dumps({"op": "subscribe", "subscriptions": subs}))

    def messages(self, seconds):
        out, deadline = [], time.monotonic() + seconds
        while (left := deadline - time.monotonic()) > 0:
            try:
                m = self.ws.recv(timeout=left)
            except TimeoutError:
                break
            if isinstance(m, bytes) and m[0] == 1:
                sub, ns = struct.unpack_from("<IQ", m, 1)
                out.append((self.topic_of[sub], ns, m[13:]))
        return out


def test_the_live_channels_serve_the_logs_own_messages(tmp_path):
    sim = live_simulate(tmp_path, duration=8)
    try:
        client = FoxgloveClient(sim.match)
        info = client.text()
        assert info["op"] == "serverInfo"
        client.subscribe(["/scene", "/tf", "/uvs/tick", "/uvs/events"])
        got = client.messages(4.0)
        client.ws.close()
        assert sim.p.wait(timeout=60) in (0, 1), sim.lines
    finally:
        sim.stop()
    with open(tmp_path / "live" / "run.mcap", "rb") as f:
        reader = make_reader(f)
        schemas = {c.topic: reader.get_summary().schemas[c.schema_id]
                   for c in reader.get_summary().channels.values()}
        logged = {}
        for _, c, m in reader.iter_messages():
            logged.setdefault((c.topic, m.log_time), []).append(m.data)
    # The same schema, by name and text, as the log's channel.
    for c in client.channels.values():
        s = schemas[c["topic"]]
        assert (c["schemaName"], c["schemaEncoding"], c["encoding"]) == (s.name, "jsonschema", "json")
        assert json.loads(c["schema"]) == json.loads(s.data)
    by_topic = {}
    for topic, ns, data in got:
        by_topic.setdefault(topic, []).append(ns)
        # Byte for byte the message the log holds at that time.
        assert data in logged[(topic, ns)], topic
    span = {t: (v[-1] - v[0]) / 1e9 for t, v in by_topic.items()}
    for topic in ("/scene", "/tf", "/uvs/tick"):
        rate = (len(by_topic[topic]) - 1) / span[topic]
        # /scene and /tf at 30 Hz as in the log; /uvs/tick decimated from 1 kHz to 30 Hz.
        assert 25 < rate < 35, (topic, rate)


def test_a_viewer_sending_garbage_does_not_disturb_the_run(tmp_path):
    sim = live_simulate(tmp_path, duration=6)
    try:
        bad = FoxgloveClient(sim.match)
        bad.text()
        for junk in ["not json", json.dumps({"op": "launchRockets"}), json.dumps([1, 2]),
                     json.dumps({"op": "subscribe", "subscriptions": [{"id": 1, "channelId": 999}]})]:
            bad.ws.send(junk)
        bad.ws.send(b"\x07\x00\xff garbage")
        good = FoxgloveClient(sim.match)
        good.text()
        good.subscribe(["/scene"])
        assert len(good.messages(1.5)) >= 20
        assert sim.p.wait(timeout=60) in (0, 1), sim.lines
    finally:
        sim.stop()
    ticks = tick_count(tmp_path / "live" / "run.mcap")
    assert ticks == 6000


def one_line_exit_2(p):
    assert p.returncode == 2, (p.returncode, p.stdout, p.stderr)
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1, p.stderr
    return lines[0]


def test_bad_input_is_one_line_and_exit_2(tmp_path, log_run):
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        port = busy.getsockname()[1]
        assert "--port" in one_line_exit_2(cli("view", log_run, "--port", port, timeout=30))
        line = one_line_exit_2(cli("simulate", "--duration", 1, "--out", tmp_path / "x",
                                   "--live", f"127.0.0.1:{port}", timeout=30))
        assert "--live" in line and "in use" in line, line
    assert "--live" in one_line_exit_2(cli("simulate", "--live", "localhost", "--out",
                                           tmp_path / "y", timeout=30))
    assert "add --live" in one_line_exit_2(cli("simulate", "--speed", 2, "--out", tmp_path / "z",
                                               timeout=30))
    assert "--speed" in one_line_exit_2(cli("simulate", "--live", "127.0.0.1:0", "--speed", 0,
                                            "--out", tmp_path / "z", timeout=30))
    assert "drop --no-log" in one_line_exit_2(cli("simulate", "--live", "127.0.0.1:0", "--no-log",
                                                  "--out", tmp_path / "z", timeout=30))
    assert "does not answer" in one_line_exit_2(cli("view", f"ws://127.0.0.1:{free_port()}",
                                                    "--port", 0, timeout=30))
    # An HTTP server that is not a Foxglove WebSocket server.
    with viewer(log_run) as url:
        line = one_line_exit_2(cli("view", url.replace("http", "ws"), "--port", 0, timeout=30))
        assert "not a Foxglove WebSocket server" in line, line
    assert "cannot read" in one_line_exit_2(cli("view", tmp_path / "missing.mcap", timeout=30))
    data = Path(log_run).read_bytes()
    for name, damaged in [("truncated", data[: len(data) // 2]),
                          ("garbled", data[:4096] + bytes(len(data) - 8192) + data[-4096:]),
                          ("text", b"hello\n")]:
        path = tmp_path / f"{name}.mcap"
        path.write_bytes(damaged)
        line = one_line_exit_2(cli("view", path, "--port", 0, timeout=30))
        assert str(path) in line, line


def test_a_stalled_viewer_does_not_hold_the_run_up(tmp_path):
    # As fast as the machine runs it (not paced to wall time), a viewer that subscribes to
    # everything and then reads nothing: its queue on the server drops the oldest, the log's
    # writer never waits for it, so the run finishes (a hang would be the timeout).
    sim = live_simulate(tmp_path, "--speed", 1000, duration=6)
    try:
        stalled = FoxgloveClient(sim.match)
        stalled.text()
        stalled.subscribe(["/scene", "/tf", "/uvs/tick", "/uvs/events", "/uvs/camera"])
        assert sim.p.wait(timeout=120) in (0, 1), sim.lines
    finally:
        sim.stop()
    ticks = tick_count(tmp_path / "live" / "run.mcap")
    assert ticks == 6000


def test_run_serves_live_too(tmp_path):
    from test_robot_cli import RobotSim, cell

    robot = RobotSim()
    try:
        run = Process(["run", "--cell", cell(tmp_path, robot), "--duration", 6, "--out",
                       tmp_path / "run", "--quiet", "--live", "127.0.0.1:0"],
                      r"live: (ws://127\.0\.0\.1:\d+)", stream="stderr")
        try:
            client = FoxgloveClient(run.match)
            client.text()
            client.subscribe(["/scene", "/uvs/tick"])
            got = client.messages(2.5)
            assert run.p.wait(timeout=60) in (0, 1), run.lines
        finally:
            run.stop()
    finally:
        robot.stop()
    scenes = [ns for topic, ns, _ in got if topic == "/scene"]
    # `run` is on the wall clock: about 30 scenes a second arrive.
    assert len(scenes) >= 45, len(scenes)
    assert any(topic == "/uvs/tick" for topic, _, _ in got)
