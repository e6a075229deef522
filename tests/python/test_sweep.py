"""uvs.sweep: the local backend equals uvs.simulate seed by seed, a local Ray cluster gives the
same summaries, sweep_frame flattens them, and bad arguments are refused before anything runs.

Ray runs on loopback only: single-node mode (RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER=0 binds every
Ray process to 127.0.0.1; without it Ray uses the machine's outward address), no usage
statistics, no dashboard. The variables are set before Ray is imported.
"""

import os

os.environ["RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"] = "0"
os.environ["RAY_USAGE_STATS_ENABLED"] = "0"

import pandas as pd  # noqa: E402
import pytest  # noqa: E402
import ray  # noqa: E402

import uvs  # noqa: E402

DURATION = 1.5
SEEDS = [11, 7, 12]


def without_timing(summary):
    return {k: v for k, v in summary.items() if k != "timing"}


@pytest.fixture(scope="module")
def local():
    return uvs.sweep("stress-random", SEEDS, duration=DURATION, jobs=2)


@pytest.fixture(scope="module")
def local_ray():
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        yield ray
    finally:
        ray.shutdown()


def test_the_local_backend_equals_simulate_seed_by_seed(local):
    assert [s["seed"] for s in local] == SEEDS, "in the order given"
    for seed, summary in zip(SEEDS, local):
        alone = uvs.simulate("stress-random", seed=seed, duration=DURATION, keep_every=0).summary
        assert without_timing(summary) == without_timing(alone)
        assert summary["drawn"] and summary["drawn"] == alone["drawn"]
    assert local[0]["drawn"] != local[1]["drawn"]


def test_a_local_ray_cluster_gives_the_same_summaries(local, local_ray):
    assert local_ray.is_initialized()
    # Two chunks on two CPUs, and one task per seed.
    for jobs in (2, 3):
        remote = uvs.sweep("stress-random", SEEDS, duration=DURATION, backend="ray", jobs=jobs)
        assert [without_timing(s) for s in remote] == [without_timing(s) for s in local]


def test_sweep_frame_has_a_row_per_seed_and_a_column_per_field(local):
    frame = uvs.sweep_frame("stress-random", SEEDS, duration=DURATION, jobs=2)
    assert isinstance(frame, pd.DataFrame)
    assert list(frame.index) == SEEDS
    for seed, summary in zip(SEEDS, local):
        row = frame.loc[seed]
        assert row["drawn.person_height_m"] == summary["drawn"]["person_height_m"]
        assert row["safety.min_table_clearance_m"] == summary["safety"]["min_table_clearance_m"]
        assert row["ticks"] == summary["ticks"]


@pytest.mark.parametrize(
    "kwargs, error, says",
    [
        ({"seeds": []}, ValueError, "seeds: empty"),
        ({"seeds": [1, -2]}, ValueError, "seeds[1]"),
        ({"seeds": [1, "2"]}, TypeError, "seeds[1]"),
        ({"seeds": [1], "jobs": 0}, ValueError, "jobs"),
        ({"seeds": [1], "duration": -1.0}, ValueError, "duration"),
        ({"seeds": [1], "backend": "spark"}, ValueError, "backend"),
        ({"seeds": [1], "backend": "ray", "jobs": 0}, ValueError, "jobs"),
        ({"seeds": [1], "backend": "ray", "duration": float("nan")}, ValueError, "duration"),
        ({"seeds": [1], "scenario": "no-such-scenario"}, ValueError, "no-such-scenario"),
    ],
)
def test_bad_arguments_are_refused_before_anything_runs(kwargs, error, says):
    args = {"scenario": "stress-random", "duration": DURATION, **kwargs}
    scenario, seeds = args.pop("scenario"), args.pop("seeds")
    with pytest.raises(error, match=says.replace("[", r"\[").replace("]", r"\]")):
        uvs.sweep(scenario, seeds, **args)
