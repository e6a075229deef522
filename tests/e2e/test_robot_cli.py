"""End-to-end tests of the robot link: `uvs-cli robot-sim` as a separate process on loopback,
`uvs-cli run` against it with simulated cameras and skeleton. The run's summary is compared
with `simulate` on the same script; faults (the controller killed and restarted, an e-stop,
Ctrl-C, no robot at all, bad cell files) must be survived as docs/robot.md says. Every server
is started here on 127.0.0.1 and stopped here, and every wait is bounded.
"""

import json
import signal
import socket
import subprocess
import time
from pathlib import Path

import pytest
from mcap.reader import make_reader

from test_cli import BIN, ROOT, cli  # noqa: F401  (BIN: the binary must exist)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class RobotSim:
    """`uvs-cli robot-sim` on two free loopback ports."""

    def __init__(self, *args, ports=None):
        self.motion, self.state = ports or (free_port(), free_port())
        self.p = subprocess.Popen(
            [str(BIN), "robot-sim", "--motion-port", str(self.motion), "--state-port",
             str(self.state), *map(str, args)],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = self.p.stdout.readline()
        assert line.startswith("robot-sim:"), (line, self.p.poll())
        assert f"127.0.0.1:{self.motion}" in line and f"127.0.0.1:{self.state}" in line

    def signal(self, sig):
        self.p.send_signal(sig)

    def stop(self):
        """SIGTERM (SIGKILL after 10 s); the exit code and what it printed."""
        if self.p.returncode is None:
            if self.p.poll() is None:
                self.p.send_signal(signal.SIGTERM)
            try:
                self.out, self.err = self.p.communicate(timeout=10)
            except subprocess.TimeoutExpired:
                self.p.kill()
                self.out, self.err = self.p.communicate()
        return self.p.returncode, getattr(self, "out", ""), getattr(self, "err", "")


@pytest.fixture
def robot_sim():
    sims = []

    def start(*args, ports=None):
        s = RobotSim(*args, ports=ports)
        sims.append(s)
        return s

    yield start
    for s in sims:
        s.stop()


def cell(tmp_path, sim, **robot):
    keys = {"motion_port": sim.motion, "state_port": sim.state, "connect_timeout_s": 5.0,
            **robot}
    lines = ["[robot]"] + [f"{k} = {json.dumps(v)}" for k, v in keys.items()]
    lines += ["[script]", 'scenario = "default"', "[cameras]", 'source = "simulated"',
              'mode = "projected"', "[skeleton]", 'source = "simulated"']
    path = tmp_path / "cell.toml"
    path.write_text("\n".join(lines) + "\n")
    return path


def ticks(out):
    with open(out / "run.mcap", "rb") as f:
        return [json.loads(m.data) for _, _, m in make_reader(f).iter_messages(topics=["/uvs/tick"])]


def start_run(path, out, duration):
    return subprocess.Popen(
        [str(BIN), "run", "--cell", str(path), "--duration", str(duration), "--out", str(out),
         "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def bounds_met(s):
    safety = s["safety"]
    return (safety["min_human_distance_m"] is None or safety["min_human_distance_m"] >= 0.1) \
        and safety["min_table_clearance_m"] >= 0 and safety["min_self_distance_m"] >= 0 \
        and safety["contacts"] == 0 and safety["joint_limit_violations"] == 0 \
        and safety["max_joint_speed_ratio"] <= 1


def test_run_over_tcp_calibrates_and_tracks_like_simulate(tmp_path, robot_sim):
    sim = robot_sim()
    out = tmp_path / "run"
    p = cli("run", "--cell", cell(tmp_path, sim), "--duration", 25, "--out", out, timeout=90)
    assert p.returncode == 0, p.stderr
    s = json.loads((out / "summary.json").read_text())
    ref_out = tmp_path / "sim"
    r = cli("simulate", "--scenario", "default", "--duration", 25, "--no-log", "--out", ref_out,
            "--quiet")
    assert r.returncode == 0, r.stderr
    ref = json.loads((ref_out / "summary.json").read_text())
    print("run", s["tracking"], s["calibration"]["time_to_first_s"], s["timing"], s["link"])
    print("simulate", ref["tracking"], ref["calibration"]["time_to_first_s"])
    assert bounds_met(s), s["safety"]
    assert s["tracking"]["rms_mm"] <= 1.5 * ref["tracking"]["rms_mm"]
    # The first calibration waits for the exploration to spread the pairs, which over TCP
    # depends on the machine's load: 4.9-9.6 s in the nine runs measured, simulate 5.4 s (1.8x
    # at worst), so the 1.5x is not held on every run here; 2x is.
    assert s["calibration"]["time_to_first_s"] <= 2.0 * ref["calibration"]["time_to_first_s"]
    assert s["calibration"]["workspace_error_mm"] <= max(1.5 * ref["calibration"]["workspace_error_mm"], 1.0)
    link = s["link"]
    assert link["points_sent"] > 0.9 * 250 * 25 * 0.5, link  # streamed most of the run
    # Every point taken on a quiet machine; a few refused if a busy one stalls robot-sim for
    # longer than its queue (40 ms).
    assert link["replies_failure"] <= 0.01 * link["points_sent"] and link["decode_errors"] == 0, link
    assert link["motion_reconnects"] == 0 and link["state_reconnects"] == 0, link
    assert link["standstill_at_end"] is True
    # Paced to the wall clock: behind, the loop catches up, so the run takes its duration. (Its
    # period percentiles depend on the machine's load — 690 µs median on a busy CI run, 1000 on
    # a quiet one — and are measured in crates/uvs-robot/bench/loopback.py, not asserted.)
    assert s["timing"]["realtime_factor"] == pytest.approx(1.0, abs=0.05)
    assert s["timing"]["loop_period_p50_us"] > 0
    # The calibration re-estimated on the worker thread; every job came back but the one the
    # end of the run may have caught in flight.
    t = s["timing"]
    assert t["calibration_jobs"] >= 1 and t["calibration_jobs_applied"] >= 1, t
    assert t["calibration_jobs"] - t["calibration_jobs_applied"] - t["calibration_jobs_stale"] in (0, 1), t
    # The log never made the loop wait for the disk (it holds messages back instead).
    assert t["log_waits"] == 0 and t["log_backlog_max"] >= 0, t
    # The log is a run log `report` can read: it re-derives the same summary.
    rep = cli("report", out / "run.mcap", "--out", tmp_path / "rep")
    assert rep.returncode == 0, rep.stderr
    assert "equals the one the run logged" in rep.stdout
    code, stdout, _ = sim.stop()
    assert code == 0 and "points taken" in stdout, stdout


def test_controller_killed_and_restarted_mid_run(tmp_path, robot_sim):
    sim = robot_sim()
    out = tmp_path / "run"
    run = start_run(cell(tmp_path, sim), out, 12)
    time.sleep(5.0)
    sim.p.kill()
    sim.stop()
    time.sleep(1.0)
    # The same ports again (a restarted controller), the arm where the simulator starts.
    robot_sim(ports=(sim.motion, sim.state))
    stdout, stderr = run.communicate(timeout=60)
    assert run.returncode == 0, stderr
    s = json.loads((out / "summary.json").read_text())
    link = s["link"]
    assert link["motion_reconnects"] >= 1 and link["state_reconnects"] >= 1, link
    rows = ticks(out)
    halted = [k for k, t in enumerate(rows) if t["controller"].get("halt") in ("link_down", "stale_state")]
    assert halted, "the loss of the link halted the arm"
    first, last = halted[0], halted[-1]
    # Halted from the moment the state stopped, for about the second it was gone (and until
    # fresh state came from the restarted controller).
    assert 0.9 <= rows[last]["t_s"] - rows[first]["t_s"] <= 4.0
    assert all(rows[k]["controller"].get("halt") for k in range(first, last + 1))
    # Resumed from a hold where the restarted robot is: no jump towards the old command.
    resumed = rows[last + 1]
    assert resumed["controller"].get("halt") is None
    jump = max(abs(a - b) for a, b in zip(resumed["q_cmd"], resumed["q"]))
    assert jump < 0.01, jump
    assert any(t["mode"] in ("tracking", "calibrating", "uncalibrated") for t in rows[last + 1:])


def test_an_e_stop_halts_and_its_release_resumes(tmp_path, robot_sim):
    sim = robot_sim()
    out = tmp_path / "run"
    run = start_run(cell(tmp_path, sim), out, 10)
    time.sleep(4.0)
    sim.signal(signal.SIGUSR1)
    time.sleep(2.0)
    sim.signal(signal.SIGUSR2)
    stdout, stderr = run.communicate(timeout=60)
    assert run.returncode == 0, stderr
    rows = ticks(out)
    stopped = [k for k, t in enumerate(rows) if t["controller"].get("halt") == "e_stopped"]
    assert stopped, "the e-stop was seen"
    first, last = stopped[0], stopped[-1]
    assert 1.5 <= rows[last]["t_s"] - rows[first]["t_s"] <= 2.5
    # While e-stopped, the arm (as reported) stands still after braking.
    settle = next(k for k in stopped if rows[k]["t_s"] >= rows[first]["t_s"] + 0.3)
    held = rows[settle]["q"]
    for k in range(settle, last):
        assert max(abs(a - b) for a, b in zip(rows[k]["q"], held)) < 2e-3
        assert rows[k]["mode"] == "stopped"
    assert any(t["controller"].get("halt") is None for t in rows[last + 1:]), "resumed"
    code, _, err = sim.stop()
    assert code == 0 and "e-stop engaged" in err and "e-stop released" in err


def test_ctrl_c_stops_the_arm_and_finishes_the_log(tmp_path, robot_sim):
    sim = robot_sim()
    out = tmp_path / "run"
    run = start_run(cell(tmp_path, sim), out, 60)
    time.sleep(4.0)
    run.send_signal(signal.SIGINT)
    stdout, stderr = run.communicate(timeout=30)
    assert run.returncode == 130, stderr
    assert "interrupted" in stderr
    s = json.loads((out / "summary.json").read_text())
    assert 2.0 < s["duration_s"] < 10.0
    assert s["link"]["standstill_at_end"] is True and s["link"]["stops_sent"] >= 1
    assert len(ticks(out)) == s["ticks"]


def test_no_robot_and_bad_cells_are_clear_errors(tmp_path):
    port = free_port()  # nobody listens there
    path = tmp_path / "cell.toml"
    path.write_text(f"[robot]\nmotion_port = {port}\nstate_port = {port}\nconnect_timeout_s = 1.0\n")
    started = time.monotonic()
    p = cli("run", "--cell", path, "--out", tmp_path / "none", timeout=30)
    assert p.returncode == 2 and "no joint state from the robot" in p.stderr, p.stderr
    assert time.monotonic() - started < 20
    assert not (tmp_path / "none").exists()
    for text, needle in [
        ("[robot]\nspeed = 3\n", "speed"),
        ("[robot]\nstream_rate_hz = 5000.0\n", "stream_rate_hz"),
        ("[robot]\n[cameras]\nsource = \"devices\"\n", "devices"),
        ("[robot]\n[cameras]\nsource = \"simulated\"\nmode = \"painted\"\n", "cameras.mode"),
        ("[robot]\nmodel = \"missing.urdf\"\n", "robot.model"),
        ("[robot]\n[script]\nscenario = \"nope\"\n", "script.scenario"),
        ("[robot]\n[rig]\nfile = \"missing.toml\"\n", "rig.file"),
    ]:
        path.write_text(text)
        p = cli("run", "--cell", path, "--out", tmp_path / "bad", timeout=30)
        assert p.returncode == 2, (text, p.stderr)
        assert needle in p.stderr and len(p.stderr.strip().splitlines()) == 1, (text, p.stderr)
        assert not (tmp_path / "bad").exists()


def test_robot_sim_refuses_bad_arguments():
    for args, needle in [(["--q0-deg", "1,2,3"], "--q0-deg"), (["--latency-ms", "-1"], "--latency-ms"),
                         (["--model", "missing.urdf"], "missing.urdf")]:
        p = cli("robot-sim", "--motion-port", 0, "--state-port", 0, *args, timeout=10)
        assert p.returncode == 2 and needle in p.stderr, (args, p.stderr)
