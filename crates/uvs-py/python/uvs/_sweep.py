"""Many seeds of one scenario: on this machine's cores, or one Ray task per chunk of seeds."""

from __future__ import annotations

import json
import math
import os
from typing import Any, Iterable

from . import _uvs


def _scenario_arg(scenario: Any) -> str:
    if isinstance(scenario, (str, os.PathLike)):
        return os.fspath(scenario)
    raise TypeError(f"scenario: expected a built-in name or a path, got {scenario!r}")


def _ray_chunk(scenario: str, seeds: list[int], duration: float | None) -> list[str]:
    # Runs on a Ray worker: one core, the episodes one after another.
    from uvs import _uvs as worker_uvs

    return worker_uvs._sweep_json(scenario, seeds, duration, 1)


def sweep(
    scenario: str | os.PathLike[str],
    seeds: Iterable[int],
    *,
    duration: float | None = None,
    backend: str = "local",
    jobs: int | None = None,
) -> list[dict[str, Any]]:
    """Run ``scenario`` once per seed; the summary dicts (as ``summary.json``), in seed order.

    ``backend="local"`` runs the episodes on ``jobs`` threads of this process (default: the
    machine's cores), the GIL released. ``backend="ray"`` submits one Ray task (one CPU) per
    chunk of seeds to the cluster ``ray.init`` connected to (a local Ray is started when
    none was); ``jobs`` is then the number of chunks (default: four per CPU of the cluster, at
    most one per seed). Either way a seed's summary equals ``uvs.simulate(scenario, seed,
    duration).summary`` and ``uvs-cli simulate --seed N --no-log``, field for field (timing
    aside). A randomized scenario's draws are in each summary's ``drawn``.

    A scenario file is read by every Ray worker from its path: on a cluster, use a built-in
    scenario or a path every node sees. Every seed's cell is drawn and checked here before any
    task is submitted.

    Raises ``ValueError`` for an unknown scenario, an invalid file, a seed out of range, an
    empty ``seeds``, ``jobs`` < 1, a bad ``duration`` or an unknown backend; ``TypeError`` for a
    seed that is not an integer; ``ImportError`` for ``backend="ray"`` without Ray
    (``pip install ./crates/uvs-py[ray]``).
    """
    scenario = _scenario_arg(scenario)
    seeds = list(seeds)
    if backend == "local":
        return [json.loads(s) for s in _uvs._sweep_json(scenario, seeds, duration, jobs)]
    if backend != "ray":
        raise ValueError(f"backend: expected 'local' or 'ray', got {backend!r}")
    try:
        import ray
    except ImportError as e:
        raise ImportError(
            "backend='ray' needs Ray: pip install ./crates/uvs-py[ray] (or pip install ray)"
        ) from e
    if jobs is not None and (isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1):
        raise ValueError(f"jobs: expected an integer of at least 1, got {jobs!r}")
    # Checked here, before the cluster is touched: the scenario, the seeds and every seed's
    # cell, the duration.
    _uvs._sweep_check(scenario, seeds, duration)
    if not ray.is_initialized():
        ray.init(include_dashboard=False, log_to_driver=False)
    if jobs is None:
        cpus = int(ray.cluster_resources().get("CPU", 1))
        jobs = 4 * max(cpus, 1)
    chunks = max(1, min(jobs, len(seeds)))
    size = math.ceil(len(seeds) / chunks)
    task = ray.remote(num_cpus=1)(_ray_chunk)
    refs = [
        task.remote(scenario, seeds[i : i + size], duration) for i in range(0, len(seeds), size)
    ]
    out: list[dict[str, Any]] = []
    for chunk in ray.get(refs):
        out.extend(json.loads(s) for s in chunk)
    return out


def _flatten(value: Any, prefix: str, out: dict[str, Any]) -> None:
    if isinstance(value, dict):
        for k, v in value.items():
            _flatten(v, f"{prefix}.{k}" if prefix else k, out)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            _flatten(v, f"{prefix}[{i}]", out)
    elif isinstance(value, bool):
        out[prefix] = int(value)
    elif value is None or isinstance(value, (int, float)):
        out[prefix] = math.nan if value is None else value


def sweep_frame(
    scenario: str | os.PathLike[str],
    seeds: Iterable[int],
    *,
    duration: float | None = None,
    backend: str = "local",
    jobs: int | None = None,
):
    """``sweep``'s summaries as a pandas DataFrame: one row per seed (index ``seed``), every
    numeric field a column named as in ``uvs-cli sweep``'s ``results.csv``
    (``safety.min_human_distance_m``, ``drawn.pixel_noise_px``, ``rig_moves[1].recalibrated_after_s``;
    NaN where a run has no value). Needs pandas."""
    try:
        import pandas as pd
    except ImportError as e:
        raise ImportError("sweep_frame needs pandas: pip install pandas") from e
    rows = []
    for summary in sweep(scenario, seeds, duration=duration, backend=backend, jobs=jobs):
        row: dict[str, Any] = {}
        _flatten(summary, "", row)
        rows.append(row)
    return pd.DataFrame(rows).set_index("seed")
