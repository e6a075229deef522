"""End-to-end tests of `uvs-cli sweep` (debug build).

A seed of a sweep must equal `uvs-cli simulate --seed N --no-log` field for field (timing
aside); the aggregate's failure rates, Wilson bounds and percentiles are checked against scipy
and numpy on the sweep's own results.csv; a failing seed is run again with a log that the
independent `mcap` reader opens; bad input gives exit 2, one line, and nothing written.
"""

import csv
import json
import math

import numpy as np
import pytest
from mcap.reader import make_reader
from scipy.stats import binomtest

from test_cli import BIN, ROOT, cli  # noqa: F401  (BIN: the module exits early without it)

DURATION_S = 2.0

# No safety filter and a fixed calibration: the arm follows a target into the table within
# the first seconds, so every seed fails the table-clearance bound.
DIVE = """
name = "dive"
description = "No safety filter, a target under the table top: the arm goes into the table."
duration_s = 3.0

[rig]
position_m = [0.3, -1.5, 1.1]
look_at_m = [0.7, 0.0, 0.4]

[person]
keyframes = [{ t_s = 0.0, position_m = [2.5, 0.0], heading_deg = 180.0 }]

[target]
mode = "keyframes"
keyframes = [
  { t_s = 0.0, p_base_m = [0.9, 0.0, 0.35] },
  { t_s = 1.0, p_base_m = [0.9, 0.0, 0.35] },
  { t_s = 2.0, p_base_m = [0.9, 0.0, -0.3] },
]

[controller]
safety_filter = "none"
fixed_calibration = true

[randomize]
pixel_noise_px = [0.2, 0.4]
"""


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return rows


def number(text):
    return None if text == "" else float(text)


def flatten(value, prefix="", out=None):
    out = {} if out is None else out
    if isinstance(value, dict):
        for k, v in value.items():
            flatten(v, f"{prefix}.{k}" if prefix else k, out)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            flatten(v, f"{prefix}[{i}]", out)
    elif isinstance(value, bool):
        out[prefix] = float(value)
    elif value is None or isinstance(value, (int, float)):
        out[prefix] = None if value is None else float(value)
    return out


@pytest.fixture(scope="module")
def swept(tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep") / "stress-random"
    p = cli("sweep", "--scenario", "stress-random", "--seeds", "4-6", "--jobs", 2,
            "--duration", DURATION_S, "--out", out, timeout=300)
    assert p.returncode == 0, p.stderr
    return {"out": out, "stdout": p.stdout, "rows": read_csv(out / "results.csv"),
            "aggregate": json.loads((out / "aggregate.json").read_text())}


def test_a_seed_of_a_sweep_equals_simulate_with_that_seed(swept, tmp_path):
    rows = {int(r["seed"]): r for r in swept["rows"]}
    assert sorted(rows) == [4, 5, 6]
    out = tmp_path / "alone"
    p = cli("simulate", "--scenario", "stress-random", "--seed", 5, "--duration", DURATION_S,
            "--no-log", "--quiet", "--out", out)
    assert p.returncode == 0, p.stderr
    alone = flatten(json.loads((out / "summary.json").read_text()))
    row = rows[5]
    compared = 0
    for key, value in alone.items():
        if key.startswith("timing."):
            continue
        assert key in row, f"{key} missing from results.csv"
        assert number(row[key]) == value, f"{key}: sweep {row[key]!r}, simulate {value!r}"
        compared += 1
    # Every column is a summary field (or the seed and the verdict).
    extra = set(row) - set(alone) - {"bounds_met"}
    assert extra <= {"seed"} | {k for k in row if k.startswith("timing.")}, extra
    assert compared > 50
    # The draws are there, one column each, and differ from seed to seed.
    drawn = [k for k in row if k.startswith("drawn.")]
    assert "drawn.person_height_m" in drawn and "drawn.q0_offset_deg[5]" in drawn
    assert len({rows[s]["drawn.pixel_noise_px"] for s in rows}) == 3
    assert list(row)[: 1 + len(drawn)] == ["seed", *drawn], "seed, then the draws"


def test_the_aggregate_matches_scipy_and_numpy_on_the_results(swept):
    rows, agg = swept["rows"], swept["aggregate"]
    n = len(rows)
    assert agg["runs"] == n == 3 and agg["scenario"] == "stress-random" and agg["randomized"]
    for name, b in agg["bounds"].items():
        k = b["failures"]
        assert k == len(b["failing_seeds"])
        ci = binomtest(k, n).proportion_ci(confidence_level=0.95, method="wilson")
        assert math.isclose(b["wilson_upper_95"], ci.high, rel_tol=1e-9), name
        assert math.isclose(b["failure_rate"], k / n)
    assert agg["all_bounds"]["failures"] == sum(r["bounds_met"] == "0" for r in rows)
    # Runs with ticks inside the protective distance, by who closed the gap, recounted.
    for kind in ("robot", "person"):
        v = agg["protective_violations"][f"{kind}_caused"]
        seeds = [int(r["seed"]) for r in rows
                 if float(r[f"safety.{kind}_caused_protective_violations"]) > 0]
        assert v["seeds"] == seeds and v["runs"] == len(seeds), kind
        ci = binomtest(len(seeds), n).proportion_ci(confidence_level=0.95, method="wilson")
        assert math.isclose(v["wilson_upper_95"], ci.high, rel_tol=1e-9), kind
    for field, column in [("safety.min_human_distance_m", "safety.min_human_distance_m"),
                          ("safety.max_joint_speed_ratio", "safety.max_joint_speed_ratio")]:
        values = np.array([float(r[column]) for r in rows])
        d = agg["distributions"][field]
        assert d["n"] == n and d["missing"] == 0
        for q in (5, 25, 50, 75, 95, 99):
            assert math.isclose(d[f"p{q}"], np.percentile(values, q), rel_tol=1e-12), (field, q)
        assert math.isclose(d["mean"], values.mean(), rel_tol=1e-12)
    assert agg["throughput"]["jobs"] == 2 and agg["throughput"]["episodes_per_minute"] > 0
    assert "episodes per minute" in swept["stdout"]
    plots = sorted(p.name for p in (swept["out"] / "plots").iterdir())
    assert plots == ["min_human_distance.png", "recalibration_time.png",
                     "steady_tracking_error.png", "table_clearance.png"]
    for p in plots:
        assert (swept["out"] / "plots" / p).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_recalibration_promise_is_recounted_from_the_results(tmp_path):
    """`recalibration` in aggregate.json: the moves with a window of at least 20 s and the
    marker in at least a fifth of its frames are covered; those with an accurate estimate
    (2 mm) within 20 s kept the promise. Recounted from results.csv, the bound from scipy."""
    out = tmp_path / "rig-move"
    p = cli("sweep", "--scenario", "rig-move", "--seeds", "1-2", "--jobs", 2, "--out", out,
            timeout=300)
    assert p.returncode == 0, p.stderr
    rows = read_csv(out / "results.csv")
    rc = json.loads((out / "aggregate.json").read_text())["recalibration"]
    assert (rc["window_s"], rc["tolerance_mm"], rc["min_marker_seen_fraction"]) == (20.0, 2.0, 0.2)
    moves = [(int(r["seed"]), i) for r in rows for i in range(4)
             if number(r.get(f"rig_moves[{i}].t_s", "")) is not None]
    assert rc["moves"] == len(moves) == 4

    def field(seed, i, name):
        row = next(r for r in rows if int(r["seed"]) == seed)
        return number(row[f"rig_moves[{i}].{name}"])

    covered = [(s, i) for s, i in moves
               if field(s, i, "window_s") >= 20.0 and field(s, i, "marker_seen_fraction") >= 0.2]
    kept = [(s, i) for s, i in covered
            if (a := field(s, i, "accurate_after_s")) is not None and a <= 20.0]
    assert rc["covered"] == len(covered) and rc["in_time"] == len(kept)
    assert rc["covered"] > 0, "rig-move's moves have 20 s windows"
    k, n = len(covered) - len(kept), len(covered)
    assert rc["failures"] == k
    assert [(f["seed"], f["move"]) for f in rc["failing"]] == [m for m in covered if m not in kept]
    ci = binomtest(k, n).proportion_ci(confidence_level=0.95, method="wilson")
    assert math.isclose(rc["failure_wilson_upper_95"], ci.high, rel_tol=1e-9)
    times = np.array([a for s, i in covered if (a := field(s, i, "accurate_after_s")) is not None])
    assert math.isclose(rc["accurate_after_s"]["p50"], np.percentile(times, 50), rel_tol=1e-12)
    assert "recalibrated to 2 mm within 20 s" in p.stdout


def test_failing_seeds_are_run_again_with_their_log(tmp_path):
    scenario = tmp_path / "dive.toml"
    scenario.write_text(DIVE)
    out = tmp_path / "sweep"
    p = cli("sweep", "--scenario", scenario, "--seeds", "1-2", "--out", out, timeout=300)
    assert p.returncode == 1, p.stderr
    assert "2 of 2 runs missed a safety bound" in p.stderr
    agg = json.loads((out / "aggregate.json").read_text())
    assert agg["bounds"]["min_table_clearance"]["failing_seeds"] == [1, 2]
    assert agg["all_bounds"]["failure_rate"] == 1.0
    for seed in (1, 2):
        run = out / "failures" / f"seed-{seed}"
        summary = json.loads((run / "summary.json").read_text())
        assert summary["seed"] == seed and summary["safety"]["min_table_clearance_m"] < 0
        with open(run / "run.mcap", "rb") as f:
            stats = make_reader(f).get_summary().statistics
        assert stats.message_count > 3000
    # A second sweep into the same directory needs --force.
    again = cli("sweep", "--scenario", scenario, "--seeds", "1", "--out", out)
    assert again.returncode == 2 and "--force" in again.stderr
    again = cli("sweep", "--scenario", scenario, "--seeds", "1", "--out", out, "--force")
    assert again.returncode == 1
    assert not (out / "failures" / "seed-2").exists(), "--force replaced the old sweep"


@pytest.mark.parametrize(
    "args, says",
    [
        (["--seeds", ""], "--seeds"),
        (["--seeds", "1-x"], "`x` is not a seed"),
        (["--seeds", "9-3"], "runs backwards"),
        (["--seeds", "1-3", "--jobs", "0"], "--jobs 0"),
        (["--seeds", "1-2", "--duration", "-1"], "--duration"),
    ],
)
def test_bad_arguments_exit_2_with_one_line_and_write_nothing(tmp_path, args, says):
    out = tmp_path / "never"
    p = cli("sweep", "--scenario", "stress-random", *args, "--out", out)
    assert p.returncode == 2, p.stderr
    assert len(p.stderr.strip().splitlines()) == 1 and says in p.stderr, p.stderr
    assert not out.exists()


@pytest.mark.parametrize(
    "table, says",
    [
        ("walking_speed = [1, 2]", "`randomize.walking_speed`: not a key that can be randomized"),
        ("person_height_m = [1.9, 1.6]", "`randomize.person_height_m`: the lower end 1.9 exceeds"),
    ],
)
def test_a_bad_randomize_table_exits_2_and_writes_nothing(tmp_path, table, says):
    text = (ROOT / "data" / "scenarios" / "track.toml").read_text() + f"\n[randomize]\n{table}\n"
    scenario = tmp_path / "bad.toml"
    scenario.write_text(text)
    out = tmp_path / "never"
    p = cli("sweep", "--scenario", scenario, "--seeds", "1-2", "--out", out)
    assert p.returncode == 2, p.stderr
    assert len(p.stderr.strip().splitlines()) == 1 and says in p.stderr, p.stderr
    assert not out.exists()
    assert cli("check", scenario).returncode == 2
