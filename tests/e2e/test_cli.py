"""End-to-end tests of the uvs-cli binary (debug build: `cargo test --no-run` builds it).

The MCAP log is read back with the independent Python `mcap` reader; `report` must rebuild the
same summary.json from it; every bad input gives exit code 2 and a one-line message naming the
key or path, and leaves no output behind.
"""

import json
import re
import os
import signal
import subprocess
import time
from pathlib import Path

import pytest
from mcap.reader import make_reader

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(os.environ.get("UVS_CLI", ROOT / "target" / "debug" / "uvs-cli"))
TRACK = (ROOT / "data" / "scenarios" / "track.toml").read_text()
DURATION_S = 2.0
TICKS = 2000

if not BIN.exists():
    pytest.exit(f"{BIN} not found: run `cargo test --no-run` (or `make test-e2e`) first", returncode=2)


def cli(*args, cwd=None, timeout=120):
    return subprocess.run(
        [str(BIN), *map(str, args)],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=timeout,
    )


def read_mcap(path):
    with open(path, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        messages = [(s, c, m) for s, c, m in reader.iter_messages()]
    return summary, messages


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("run") / "human-avoid"
    started = time.monotonic()
    p = cli("simulate", "--scenario", "human-avoid", "--seed", 3, "--duration", DURATION_S,
            "--out", out)
    assert p.returncode == 0, p.stderr
    summary, messages = read_mcap(out / "run.mcap")
    return {
        "out": out,
        "stdout": p.stdout,
        "stderr": p.stderr,
        "wall_s": time.monotonic() - started,
        "summary": summary,
        "messages": messages,
        "json": json.loads((out / "summary.json").read_text()),
    }


def by_topic(messages, topic):
    return [(s, c, m) for s, c, m in messages if c.topic == topic]


def test_outputs_are_written(run):
    out = run["out"]
    assert (out / "run.mcap").stat().st_size > 0
    s = run["json"]
    assert s["scenario"] == "human-avoid" and s["seed"] == 3
    assert s["ticks"] == TICKS and s["duration_s"] == pytest.approx(DURATION_S)
    for key in ("tracking", "calibration", "rig_moves", "safety", "timing", "modes"):
        assert key in s
    plots = sorted(p.name for p in (out / "plots").glob("*.png"))
    assert plots == sorted(["calibration.png", "trajectories.png", "distances.png",
                            "tracking.png", "joints.png", "forces.png"])
    for p in (out / "plots").glob("*.png"):
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_summary_table_marks_every_bound(run):
    table = run["stdout"]
    for bound in ("min human distance", "min table clearance", "contacts = 0",
                  "joint limit violations = 0", "max joint speed / limit <= 1"):
        line = next(l for l in table.splitlines() if bound in l)
        # This run keeps every bound (its summary.json says so, value by value, in
        # test_summary_agrees_with_the_table): the table must say "met", not merely mark it.
        assert line.rstrip().endswith("met") and not line.rstrip().endswith("NOT MET"), line
    assert table_line(table, "all safety bounds").rstrip().endswith(" met")
    assert "results in" in table


def table_line(table, label):
    return next(l for l in table.splitlines() if l.strip().startswith(label))


def test_summary_agrees_with_the_table(run):
    """The verdicts follow from summary.json's numbers against the bounds."""
    s, table = run["json"]["safety"], run["stdout"]
    assert s["min_human_distance_m"] >= 0.1 and s["contacts"] == 0
    assert s["min_table_clearance_m"] >= 0 and s["min_self_distance_m"] >= 0
    assert s["joint_limit_violations"] == 0 and s["max_joint_speed_ratio"] <= 1
    assert f'{s["min_human_distance_m"]:.3f} m' in table_line(table, "min human distance")


def test_channels_schemas_and_counts(run):
    summary, messages = run["summary"], run["messages"]
    expected = {
        "/uvs/run": "uvs.Run",
        "/uvs/tick": "uvs.Tick",
        "/uvs/camera": "uvs.Camera",
        "/uvs/events": "uvs.Event",
        "/uvs/summary": "uvs.Summary",
        "/tf": "foxglove.FrameTransforms",
        "/scene": "foxglove.SceneUpdate",
    }
    channels = {c.topic: c for c in summary.channels.values()}
    assert set(channels) == set(expected)
    for topic, name in expected.items():
        c = channels[topic]
        schema = summary.schemas[c.schema_id]
        assert schema.name == name
        assert schema.encoding == "jsonschema" and c.message_encoding == "json"
        assert json.loads(schema.data)["title"] == name
    counts = summary.statistics.channel_message_counts
    by_name = {c.topic: counts.get(cid, 0) for cid, c in summary.channels.items()}
    assert by_name["/uvs/tick"] == TICKS
    assert by_name["/uvs/run"] == 1 and by_name["/uvs/summary"] == 1
    assert abs(by_name["/tf"] - 30 * DURATION_S) <= 1
    assert by_name["/scene"] == by_name["/tf"]
    assert by_name["/uvs/camera"] > 0
    # The stream agrees with the statistics, and every tick is there once, in order.
    ticks = by_topic(messages, "/uvs/tick")
    assert len(ticks) == TICKS
    indices = [json.loads(m.data)["index"] for _, _, m in ticks]
    assert indices == list(range(TICKS))
    assert [m.log_time for _, _, m in ticks[:3]] == [0, 1_000_000, 2_000_000]
    # Chunked, zstd, indexed.
    assert summary.chunk_indexes and all(ci.compression == "zstd" for ci in summary.chunk_indexes)
    assert all(ci.message_index_offsets for ci in summary.chunk_indexes)


def test_tick_holds_what_the_controller_did(run):
    _, _, m = by_topic(run["messages"], "/uvs/tick")[500]
    t = json.loads(m.data)
    for key in ("q", "qd", "q_measured", "q_cmd", "qdot_cmd"):
        assert len(t[key]) == 6
    c = t["controller"]
    assert set(c["forces"]) >= {"attraction", "elbow", "wrist", "table", "base_column",
                                "self_collision", "human", "obstacle", "total"}
    for key in ("mass_x", "mass_v", "mass_goal", "min_human_distance_m", "filter", "ik",
                "calibration", "target_cam"):
        assert key in c
    assert t["mode"] in ("uncalibrated", "calibrating", "tracking", "suspect", "recalibrating",
                         "holding", "stopped")


def test_tf_parses_as_frame_transforms(run):
    info = json.loads(by_topic(run["messages"], "/uvs/run")[0][2].data)
    tf = by_topic(run["messages"], "/tf")
    want = set(info["link_names"]) | {"flange", "camera_left", "camera_right", "target",
                                      "virtual_mass"}
    for _, _, m in tf:
        msg = json.loads(m.data)
        frames = set()
        for t in msg["transforms"]:
            assert t["parent_frame_id"] == "base"
            assert isinstance(t["timestamp"]["sec"], int) and 0 <= t["timestamp"]["nsec"] < 10**9
            assert all(isinstance(t["translation"][k], float) for k in "xyz")
            q = t["rotation"]
            assert abs(sum(q[k] ** 2 for k in "xyzw") - 1) < 1e-9
            frames.add(t["child_frame_id"])
        assert want <= frames, want - frames


def test_scene_parses_as_scene_update(run):
    _, _, m = by_topic(run["messages"], "/scene")[10]
    msg = json.loads(m.data)
    ids = {e["id"] for e in msg["entities"]}
    assert ids == {"robot", "human", "cell", "markers", "forces"}
    robot = next(e for e in msg["entities"] if e["id"] == "robot")
    assert robot["frame_id"] == "base" and robot["cylinders"] and robot["spheres"]
    for c in robot["cylinders"]:
        assert set(c) >= {"pose", "size", "color", "bottom_scale", "top_scale"}
    human = next(e for e in msg["entities"] if e["id"] == "human")
    assert human["cylinders"]


def test_report_reproduces_the_summary(run, tmp_path):
    p = cli("report", run["out"] / "run.mcap", "--out", tmp_path / "rep")
    assert p.returncode == 0, p.stderr
    assert json.loads((tmp_path / "rep" / "summary.json").read_text()) == run["json"]
    assert "equals the one the run logged" in p.stdout
    assert len(list((tmp_path / "rep" / "plots").glob("*.png"))) == 6
    logged = json.loads(by_topic(run["messages"], "/uvs/summary")[0][2].data)
    assert logged == run["json"]


def test_a_plot_font_that_cannot_be_read_is_a_warning(run, tmp_path):
    env = dict(os.environ, UVS_PLOT_FONT=str(tmp_path / "no-such-font.ttf"))
    p = subprocess.run([str(BIN), "report", str(run["out"] / "run.mcap"), "--out",
                        str(tmp_path / "rep"), "--quiet"], capture_output=True, text=True,
                       env=env, timeout=120)
    assert p.returncode == 0, p.stderr
    assert "warning: UVS_PLOT_FONT=" in p.stderr and "no-such-font.ttf" in p.stderr, p.stderr
    # The system font draws them instead.
    assert len(list((tmp_path / "rep" / "plots").glob("*.png"))) == 6


def test_uvs_profile_prints_a_table_of_the_parts(tmp_path):
    env = dict(os.environ, UVS_PROFILE="1")
    p = subprocess.run([str(BIN), "simulate", "--scenario", "track", "--duration", "0.2",
                        "--out", str(tmp_path / "p"), "--quiet", "--no-log"],
                       capture_output=True, text=True, env=env, timeout=120)
    assert p.returncode == 0, p.stderr
    rows = {m.group(1).strip(): float(m.group(3)) for m in re.finditer(
        r"^  (.+?)\s+(\d+\.\d+) s\s+(\d+\.\d) %$", p.stderr, flags=re.M)}
    assert {"controller", "physics", "sensors"} <= set(rows), p.stderr
    assert abs(sum(rows.values()) - 100.0) < 1.0, rows


def test_refuses_to_overwrite_without_force(run):
    mcap = run["out"] / "run.mcap"
    before = mcap.stat().st_mtime_ns
    p = cli("simulate", "--scenario", "human-avoid", "--duration", 0.1, "--out", run["out"])
    assert p.returncode == 2
    assert "--force" in p.stderr and len(p.stderr.strip().splitlines()) == 1
    assert mcap.stat().st_mtime_ns == before


def test_force_overwrites(tmp_path):
    out = tmp_path / "again"
    for extra in ([], ["--force"]):
        p = cli("simulate", "--scenario", "track", "--duration", 0.1, "--out", out, "--quiet",
                *extra)
        assert p.returncode == 0, p.stderr
        assert p.stdout == "" and p.stderr == ""
    assert json.loads((out / "summary.json").read_text())["ticks"] == 100


def test_ctrl_c_finishes_the_log(tmp_path):
    out = tmp_path / "interrupted"
    proc = subprocess.Popen([str(BIN), "simulate", "--scenario", "track", "--duration", "60",
                             "--out", out], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    deadline = time.monotonic() + 30
    while not (out / "run.mcap").exists() and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(1.0)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert "interrupted" in err
    summary, messages = read_mcap(out / "run.mcap")  # finished: summary section present
    assert summary is not None and summary.statistics is not None
    s = json.loads((out / "summary.json").read_text())
    assert 0 < s["ticks"] < 60_000
    assert len(by_topic(messages, "/uvs/tick")) == s["ticks"]
    assert json.loads(by_topic(messages, "/uvs/summary")[0][2].data) == s


def write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text)
    return p


def write_bytes(tmp_path, name, data):
    p = tmp_path / name
    p.write_bytes(data)
    return p


TX90 = (ROOT / "data" / "robots" / "tx90.urdf").read_text()


def with_urdf(urdf, robot="q0_deg = [0.0, 15.0, 85.0, 0.0, 80.0, 0.0]"):
    head, rest = TRACK.split("\n[rig]", 1)
    return f'{head}\n[robot]\nurdf = "{urdf}"\n{robot}\n\n[rig]{rest}'


# The TX90 with every collision shape a mesh (as many URDFs ship them).
MESHES_ONLY = re.sub(r"<geometry><(cylinder|box|sphere)[^>]*/></geometry>",
                     '<geometry><mesh filename="package://tx90/link.dae"/></geometry>', TX90)


BAD = {
    "unknown scenario": (lambda d: ["--scenario", "no-such-scenario"], "no-such-scenario"),
    "unknown key": (lambda d: ["--scenario", write(d, "k.toml", TRACK.replace(
        "seed_default = 2", "seed_default = 2\nbogus_key = 1"))], "bogus_key"),
    "wrong type": (lambda d: ["--scenario", write(d, "t.toml", TRACK.replace(
        "duration_s = 30.0", 'duration_s = "long"'))], "duration_s"),
    "out of range": (lambda d: ["--scenario", write(d, "r.toml", TRACK.replace(
        "duration_s = 30.0", "duration_s = -5.0"))], "duration_s"),
    "nested out of range": (lambda d: ["--scenario", write(d, "n.toml", TRACK.replace(
        'mode = "in_hand"', 'mode = "sideways"'))], "target"),
    "missing urdf": (lambda d: ["--scenario", write(d, "u.toml", with_urdf("missing.urdf"))],
                     "robot.urdf"),
    "broken urdf": (lambda d: [
        "--scenario", write(d, "b.toml", with_urdf(str(write(d, "x.urdf", "<robot name=")))),
    ], "robot.urdf"),
    # Regressions of the fail-safe review: a multi-byte character next to a bad value panicked
    # in the error's formatting (exit 101); invalid UTF-8 is an error too.
    "non-ASCII key": (lambda d: ["--scenario", write(d, "a.toml", TRACK.replace(
        "[rig]", "[rig]\ncamer𝄞 = 3"))], "a.toml"),
    "non-ASCII value": (lambda d: ["--scenario", write(d, "v.toml", TRACK.replace(
        "duration_s = 30.0", "duration_s = é30"))], "duration_s"),
    "invalid UTF-8": (lambda d: ["--scenario", write_bytes(d, "i.toml", TRACK.encode().replace(
        b"seed_default", b"seed\xff_default"))], "i.toml"),
    # A negative collision radius removed the link from every distance check.
    "negative collision radius": (lambda d: [
        "--scenario", write(d, "g.toml", with_urdf(str(write(d, "g.urdf", TX90.replace(
            '<cylinder radius="0.075" length="0.24"/>',
            '<cylinder radius="-0.075" length="0.24"/>')))))], "link_4"),
    # A URDF arm: its start is required (the TX90's would be applied to it); base and tip
    # only with a URDF; a chain with no usable collision geometry is refused (every distance
    # would read "nobody near").
    "urdf without q0": (lambda d: ["--scenario", write(d, "q.toml", with_urdf(
        str(ROOT / "data" / "robots" / "tx90.urdf"), robot=""))], "robot.q0_deg"),
    "q0 of the wrong length": (lambda d: ["--scenario", write(d, "l.toml", with_urdf(
        str(ROOT / "data" / "robots" / "tx90.urdf"), robot="q0_deg = [0.0, 10.0]"))],
        ("l.toml", "robot.q0_deg: 2 value(s) for the robot's 6 joints")),
    "tip without urdf": (lambda d: ["--scenario", write(d, "t2.toml", TRACK.replace(
        "\n[rig]", '\n[robot]\ntip = "link_6"\n\n[rig]', 1))], "robot.tip"),
    "unknown tip": (lambda d: ["--scenario", write(d, "t3.toml", with_urdf(
        str(ROOT / "data" / "robots" / "tx90.urdf"),
        robot='q0_deg = [0.0, 15.0, 85.0, 0.0, 80.0, 0.0]\ntip = "no_such_link"'))],
        "no_such_link"),
    "meshes only": (lambda d: ["--scenario", write(d, "m.toml", with_urdf(
        str(write(d, "m.urdf", MESHES_ONLY))))], "no usable collision geometry"),
    "missing mesh": (lambda d: ["--scenario", write(d, "ms.toml", with_urdf(
        str(write(d, "ms.urdf", MESHES_ONLY.replace(".dae", ".stl")))))],
        "not found in robot.package_dirs"),
    "bad duration": (lambda d: ["--scenario", "track", "--duration", -1], "--duration"),
    "unwritable out": (lambda d: ["--scenario", "track", "--out", "/proc/uvs-e2e/run"],
                       "--out /proc/uvs-e2e/run"),
    "out under a file": (lambda d: ["--scenario", "track", "--out",
                                    write(d, "file", "x") / "run"], "--out"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_input(case, tmp_path):
    args, key = BAD[case]
    argv = args(tmp_path)
    if "--out" not in argv:
        argv += ["--out", tmp_path / "out"]
    p = cli("simulate", *argv, "--duration", 0.1) if "--duration" not in argv else cli(
        "simulate", *argv)
    assert p.returncode == 2, (p.stdout, p.stderr)
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1, p.stderr
    keys = key if isinstance(key, tuple) else (key,)
    assert lines[0].startswith("error: ") and all(k in lines[0] for k in keys), lines[0]
    assert "panicked" not in p.stderr
    assert not (tmp_path / "out").exists()


def test_scenarios_lists_the_builtins():
    p = cli("scenarios")
    assert p.returncode == 0
    names = [l.split()[0] for l in p.stdout.splitlines()]
    assert names[0] == "default" and {"track", "rig-move", "human-avoid", "stress"} <= set(names)
    assert all(len(l.split(maxsplit=1)) == 2 for l in p.stdout.splitlines())


def test_check(tmp_path):
    ok = cli("check", ROOT / "data" / "scenarios" / "default.toml")
    assert ok.returncode == 0 and ": ok:" in ok.stdout
    bad = cli("check", write(tmp_path, "k.toml", TRACK.replace("[rig]", "[rig]\nfocal = 3")))
    assert bad.returncode == 2 and "focal" in bad.stderr
    assert len(bad.stderr.strip().splitlines()) == 1


def test_demo_still_runs():
    p = cli("demo", "--duration", 1, "--pairs", 20)
    assert p.returncode == 0, p.stderr
    assert "rotation error" in p.stdout


@pytest.mark.parametrize("flag,value", [("--pairs", 10_001), ("--pairs", 2),
                                        ("--duration", 3601), ("--duration", "nan")])
def test_demo_sizes_are_bounded(flag, value):
    p = cli("demo", flag, value)
    assert p.returncode == 2 and flag in p.stderr, p.stderr
    assert len(p.stderr.strip().splitlines()) == 1 and "panicked" not in p.stderr


def mcap_records(data):
    """(opcode, offset) of the top-level records after the magic."""
    out, pos = [], 8
    while pos + 9 <= len(data):
        out.append((data[pos], pos))
        pos += 9 + int.from_bytes(data[pos + 1:pos + 9], "little")
    return out


def test_report_survives_damaged_logs(run, tmp_path):
    """Damaged logs: a length of 2^64 - 1 in the first chunk (nothing readable: an error in one
    line, exit 2, nothing written); the same in the message index after it (the review's crash:
    the MCAP reader panicked, exit 101; now the ticks before the damage are reported, with a
    warning); and a log cut in half (a run killed mid-write)."""
    good = (run["out"] / "run.mcap").read_bytes()
    records = mcap_records(good)

    def with_length(opcode, value):
        data = bytearray(good)
        pos = next(p for op, p in records if op == opcode)
        data[pos + 1:pos + 9] = value.to_bytes(8, "little")
        return bytes(data)

    huge = write_bytes(tmp_path, "huge.mcap", with_length(0x06, (1 << 64) - 1))
    p = cli("report", huge, "--out", tmp_path / "rep", "--quiet")
    assert p.returncode == 2, p.stderr
    assert len(p.stderr.strip().splitlines()) == 1 and "damaged" in p.stderr, p.stderr
    assert "panicked" not in p.stderr
    assert not (tmp_path / "rep").exists()
    index = write_bytes(tmp_path, "index.mcap", with_length(0x07, (1 << 64) - 1))
    cut = write_bytes(tmp_path, "cut.mcap", good[:len(good) // 2])
    for log in (index, cut):
        out = tmp_path / log.stem
        p = cli("report", log, "--out", out, "--quiet")
        assert p.returncode == 0, p.stderr
        lines = p.stderr.strip().splitlines()
        assert lines[0].startswith("warning: ") and "damaged" in lines[0], p.stderr
        assert "panicked" not in p.stderr
        s = json.loads((out / "summary.json").read_text())
        assert 0 < s["ticks"] < TICKS, s["ticks"]


def test_the_exit_code_is_the_verdict(tmp_path):
    """Exit 1 when a safety bound is not met (every file still written), for `simulate` and for
    `report` on its log; exit 0 when every bound is met (the other tests)."""
    text = (ROOT / "data" / "scenarios" / "human-avoid.toml").read_text()
    # A protective distance the person is always inside: the bound cannot be met.
    path = tmp_path / "too-close.toml"
    path.write_text(text.replace('name = "human-avoid"', 'name = "too-close"')
                    + '\n[controller]\nprotective_distance_m = 0.9\n')
    out = tmp_path / "run"
    p = cli("simulate", "--scenario", path, "--duration", 1.0, "--out", out)
    assert p.returncode == 1, p.stderr
    assert "NOT MET" in p.stdout and "exit 1" in p.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["safety"]["min_human_distance_m"] < 0.9 and s["ticks"] == 1000
    assert (out / "run.mcap").exists() and (out / "plots").is_dir()
    r = cli("report", out / "run.mcap", "--out", tmp_path / "rep", "--quiet")
    assert r.returncode == 1, r.stderr
    # Every tick inside the protective distance is the arm's doing or the person's, each entry
    # is listed and logged as an event (read with the independent reader) naming the same part,
    # and the report derives the same figures from the log.
    safety = s["safety"]
    inside = safety["robot_caused_protective_violations"] \
        + safety["person_caused_protective_violations"]
    entries = safety["protective_entries"]
    assert entries and safety["protective_entry_count"] == len(entries)
    assert inside == round(sum(e["duration_s"] for e in entries) * 1000)
    assert inside > 0 and entries[0]["t_s"] < 0.05, entries
    assert all(e["min_distance_m"] < 0.9 for e in entries)
    assert safety["max_robot_speed_near_person_mps"] >= 0
    _, messages = read_mcap(out / "run.mcap")
    events = [json.loads(m.data) for _, c, m in messages if c.topic == "/uvs/events"]
    logged = [(e["t_s"], e["part"]) for e in events if e["kind"] == "protective_entered"]
    assert logged == [(e["t_s"], e["part"]) for e in entries]
    assert json.loads((tmp_path / "rep" / "summary.json").read_text())["safety"] == safety


def test_a_closed_stdout_does_not_stop_the_run(tmp_path):
    """`uvs-cli simulate | head -1`: nobody reads stdout any more; the run still finishes its
    log and summary and exits 0, without a panic."""
    out = tmp_path / "run"
    # A pipe whose reading end is closed before the run writes a line: every write fails.
    read_end, write_end = os.pipe()
    os.close(read_end)
    p = subprocess.Popen([str(BIN), "simulate", "--scenario", "default", "--duration", "1",
                          "--out", str(out)], stdout=write_end, stderr=subprocess.PIPE)
    os.close(write_end)
    _, err = p.communicate(timeout=120)
    assert p.returncode == 0, err
    assert b"panicked" not in err
    s = json.loads((out / "summary.json").read_text())
    assert s["ticks"] == 1000
    rep = cli("report", out / "run.mcap", "--out", tmp_path / "rep")
    assert rep.returncode == 0 and "equals the one the run logged" in rep.stdout


def test_report_keeps_what_is_there_unless_forced(tmp_path):
    """`report` into a directory that holds a summary (a run's own: `run` adds its link figures
    there) refuses, before reading the log, unless --force; it lists only what it wrote. A
    forced re-run with --no-log leaves no empty plots/."""
    out = tmp_path / "run"
    assert cli("simulate", "--scenario", "default", "--duration", 0.5, "--out", out,
               "--quiet").returncode == 0
    before = (out / "summary.json").read_text()
    p = cli("report", out / "run.mcap")
    assert p.returncode == 2 and "summary.json: already there" in p.stderr, p.stderr
    assert len(p.stderr.strip().splitlines()) == 1
    assert (out / "summary.json").read_text() == before
    p = cli("report", out / "run.mcap", "--force")
    assert p.returncode == 0, p.stderr
    assert "summary.json" in p.stdout and "run.mcap  " not in p.stdout
    p = cli("simulate", "--scenario", "default", "--duration", 0.5, "--out", out, "--force",
            "--no-log", "--quiet")
    assert p.returncode == 0, p.stderr
    assert not (out / "plots").exists() and not (out / "run.mcap").exists()


def ascii_stl_box(half):
    """An ASCII STL of the box with these half extents (m), centred on its frame."""
    hx, hy, hz = half
    v = [(sx * hx, sy * hy, sz * hz) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    faces = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1),
             (2, 3, 7), (2, 7, 6), (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)]
    lines = ["solid box"]
    for f in faces:
        lines += ["facet normal 0 0 0", "outer loop"]
        lines += [f"vertex {v[i][0]} {v[i][1]} {v[i][2]}" for i in f]
        lines += ["endloop", "endfacet"]
    return "\n".join(lines + ["endsolid box"]) + "\n"


def test_a_urdf_with_stl_collision_meshes_runs_with_real_distances(tmp_path):
    """The TX90 with its forearm's collision cylinder replaced by an STL mesh, found through
    `robot.package_dirs`: `check` reports the mesh's capsule, and a run computes distances."""
    pkg = tmp_path / "pkgs" / "tx90_meshes" / "meshes"
    pkg.mkdir(parents=True)
    (pkg / "forearm.stl").write_text(ascii_stl_box((0.07, 0.07, 0.2)))
    collision = ('<collision>\n      <origin xyz="0 0 0.22" rpy="0 0 0"/>\n'
                 '      <geometry><cylinder radius="0.075" length="0.24"/>')
    assert TX90.count(collision) == 1
    urdf = TX90.replace(collision, collision.replace(
        '<cylinder radius="0.075" length="0.24"/>',
        '<mesh filename="package://tx90_meshes/meshes/forearm.stl"/>'))
    assert urdf != TX90
    (tmp_path / "arm.urdf").write_text(urdf)
    scenario = tmp_path / "meshes.toml"
    scenario.write_text(with_urdf("arm.urdf", robot='q0_deg = [0.0, 15.0, 85.0, 0.0, 80.0, 0.0]\n'
                                  'package_dirs = ["pkgs"]'))
    p = cli("check", scenario)
    assert p.returncode == 0, p.stderr
    assert "(1 fitted to meshes, 0 meshes skipped)" in p.stdout, p.stdout
    out = tmp_path / "run"
    p = cli("simulate", "--scenario", scenario, "--duration", 1.0, "--out", out, "--no-log")
    assert p.returncode == 0, p.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["safety"]["min_self_distance_m"] is not None
    assert s["safety"]["min_table_clearance_m"] is not None



def test_a_calibration_that_cannot_finish_says_why(tmp_path):
    """The rig looks away from the arm (at the floor behind the tripod): the cameras never see
    the marker, the first calibration cannot finish, and 20 s after it began the run says why,
    on stderr and as a `calibration_stalled` event in the log."""
    blind = TRACK.replace("look_at_m = [0.7, 0.0, 0.4]", "look_at_m = [0.3, -3.0, 0.0]")
    assert blind != TRACK
    out = tmp_path / "blind"
    p = cli("simulate", "--scenario", write(tmp_path, "blind.toml", blind), "--duration", 21,
            "--out", out)
    assert p.returncode == 0, p.stderr
    lines = [line for line in p.stderr.splitlines() if "calibration unfinished" in line]
    assert len(lines) == 1, p.stderr
    assert "(marker_rarely_seen)" in lines[0] and "0 % of the frames" in lines[0], lines[0]
    with open(out / "run.mcap", "rb") as f:
        events = [json.loads(m.data) for _, _, m in
                  make_reader(f).iter_messages(topics=["/uvs/events"])]
    stalls = [e for e in events if e["kind"] == "calibration_stalled"]
    assert len(stalls) == 1 and stalls[0]["reason"] == "marker_rarely_seen", stalls
    assert stalls[0]["marker_seen_fraction"] == 0.0
    assert 19.9 < stalls[0]["t_s"] < 20.2, stalls
    summary = json.loads((out / "summary.json").read_text())
    assert summary["calibration"]["time_to_first_s"] is None
