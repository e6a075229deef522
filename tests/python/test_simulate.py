"""uvs.simulate: uvs-sim's episode runner from Python, checked against the summary it returns and
against the kinematics of RobotModel (an independent path to the flange position)."""

import json
import pathlib

import numpy as np
import pytest

import uvs

# The fields of uvs_sim::metrics::Summary (summary.json), as documented in the stub.
SUMMARY_KEYS = {
    "scenario",
    "seed",
    "duration_s",
    "ticks",
    "tracking",
    "calibration",
    "rig_moves",
    "safety",
    "timing",
    "modes",
    "sources",
}
REPO = pathlib.Path(__file__).resolve().parents[2]
MODES = {"uncalibrated", "calibrating", "tracking", "suspect", "recalibrating", "holding", "stopped"}


@pytest.fixture(scope="module")
def run() -> uvs.SimulationResult:
    return uvs.simulate("track", seed=1, duration=1.0)


def test_shapes_and_time(run: uvs.SimulationResult) -> None:
    n, dof = 1000, uvs.RobotModel.tx90().dof
    assert run.t.shape == (n,)
    assert run.q.shape == (n, dof)
    assert run.q_cmd.shape == (n, dof)
    assert run.flange.shape == (n, 3)
    assert run.target.shape == (n, 3)
    assert run.mode.shape == (n,)
    assert run.min_human_distance.shape == (n,)
    for a in (run.t, run.q, run.q_cmd, run.flange, run.target, run.min_human_distance):
        assert a.dtype == np.float64
    assert run.t[0] == 0.0
    np.testing.assert_allclose(np.diff(run.t), 1e-3, rtol=0, atol=1e-12)
    assert np.isfinite(run.q).all() and np.isfinite(run.q_cmd).all()
    assert np.isfinite(run.flange).all() and np.isfinite(run.target).all()
    # Distances are true ones: positive, or inf without a person.
    assert (run.min_human_distance > 0).all()


def test_summary(run: uvs.SimulationResult) -> None:
    s = run.summary
    assert set(s) == SUMMARY_KEYS
    assert s["scenario"] == "track"
    assert s["seed"] == 1
    assert s["ticks"] == 1000
    assert s["duration_s"] == pytest.approx(1.0, abs=1e-9)
    assert set(s["modes"]) == MODES
    # A simulation's sensors are the simulator's: everything has a truth to grade against.
    assert s["sources"] == {"cameras": "simulated", "skeleton": "simulated"}
    assert sum(s["modes"].values()) == pytest.approx(1.0, abs=1e-9)
    # The per-tick modes add up to the summary's seconds.
    for name, seconds in s["modes"].items():
        assert np.count_nonzero(run.mode == name) * 1e-3 == pytest.approx(seconds, abs=1e-9)
    assert set(np.unique(run.mode)) <= MODES
    # The summary's smallest person distance is the series' minimum.
    finite = run.min_human_distance[np.isfinite(run.min_human_distance)]
    if finite.size:
        assert s["safety"]["min_human_distance_m"] == pytest.approx(finite.min(), abs=1e-12)
    else:
        assert s["safety"]["min_human_distance_m"] is None
    assert "ticks=1000" in repr(run)


def test_flange_is_fk_of_q(run: uvs.SimulationResult) -> None:
    model = uvs.RobotModel.tx90()
    fk = np.array([model.fk(q)[:3, 3] for q in run.q])
    np.testing.assert_allclose(run.flange, fk, rtol=0, atol=1e-9)


def test_same_seed_same_episode(run: uvs.SimulationResult) -> None:
    again = uvs.simulate("track", seed=1, duration=1.0)
    np.testing.assert_array_equal(again.q, run.q)
    np.testing.assert_array_equal(again.q_cmd, run.q_cmd)
    np.testing.assert_array_equal(again.mode, run.mode)


def test_unknown_scenario_raises() -> None:
    with pytest.raises(ValueError, match="no built-in scenario `nope`"):
        uvs.simulate("nope", duration=0.01)


def test_bad_scenario_file_raises(tmp_path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text("this is = = not toml\n")
    with pytest.raises(ValueError, match="bad.toml"):
        uvs.simulate(str(bad), duration=0.01)
    with pytest.raises(ValueError, match="cannot read"):
        uvs.simulate(str(tmp_path / "missing.toml"), duration=0.01)


def test_bad_duration_raises() -> None:
    with pytest.raises(ValueError, match="duration_s"):
        uvs.simulate("track", duration=-1.0)


def test_scenario_file_path() -> None:
    r = uvs.simulate(str(REPO / "data" / "scenarios" / "track.toml"), seed=1, duration=0.05)
    assert r.summary["ticks"] == 50
    assert r.q.shape[0] == 50


def test_out_writes_summary(tmp_path) -> None:
    out = tmp_path / "nested" / "run"
    r = uvs.simulate("track", seed=2, duration=0.05, out=out)
    written = json.loads((out / "summary.json").read_text())
    assert written == r.summary
    assert written["ticks"] == 50
    assert sorted(p.name for p in out.iterdir()) == ["summary.json"]


def test_out_unwritable_raises(tmp_path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(OSError, match="cannot create directory"):
        uvs.simulate("track", duration=0.01, out=blocker / "sub")


def test_path_objects_and_keep_every(tmp_path) -> None:
    path = REPO / "data" / "scenarios" / "track.toml"
    r = uvs.simulate(path, duration=0.1, keep_every=10)
    assert r.summary["ticks"] == 100
    assert r.t.shape == (10,) and r.q.shape == (10, 6)
    np.testing.assert_allclose(r.t, np.arange(10) * 0.01)
    none = uvs.simulate("track", duration=0.1, keep_every=0)
    assert none.t.shape == (0,) and none.summary["ticks"] == 100


@pytest.mark.parametrize("kwargs,name", [
    ({"seed": -1}, "seed"), ({"seed": 2**64}, "seed"), ({"keep_every": -1}, "keep_every"),
])
def test_out_of_range_integers_are_value_errors(kwargs, name) -> None:
    with pytest.raises(ValueError, match=name):
        uvs.simulate("track", duration=0.01, **kwargs)
