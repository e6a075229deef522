#!/usr/bin/env python3
"""Throughput of sweeps: episodes per minute of `uvs-cli sweep` with 1 and 2 jobs, and of
`uvs.sweep` from Python on the local backend (1 and 2 jobs) and on a local Ray (2 CPUs), on the
same seeds, in one run.

    cargo build --release -p uvs-cli && make python
    .venv/bin/python crates/uvs-cli/bench/sweep_throughput.py [--scenario stress-random] [--seeds 1-8] [--duration 20]

The CLI rows use the release binary; the Python rows use the installed wheel (`make python`
builds it with the tests' profile; `make python PY_PROFILE=release` for a release one), so
compare rows of one group with each other. Ray runs single-node on loopback.
"""

import argparse
import json
import os
import subprocess
import tempfile
import time
from pathlib import Path

os.environ.setdefault("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0")
os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")

ROOT = Path(__file__).resolve().parents[3]


def seeds_of(text):
    a, _, b = text.partition("-")
    return list(range(int(a), int(b or a) + 1))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", default="stress-random")
    ap.add_argument("--seeds", default="1-8")
    ap.add_argument("--duration", type=float, default=20.0)
    ap.add_argument("--bin", default=str(ROOT / "target" / "release" / "uvs-cli"))
    ap.add_argument("--no-python", action="store_true", help="the CLI rows only")
    a = ap.parse_args()
    seeds = seeds_of(a.seeds)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for jobs in (1, 2):
            out = Path(tmp) / f"cli-{jobs}"
            started = time.monotonic()
            subprocess.run(
                [a.bin, "sweep", "--scenario", a.scenario, "--seeds", a.seeds, "--duration",
                 str(a.duration), "--jobs", str(jobs), "--out", str(out), "--quiet"],
                check=False,
            )
            wall = time.monotonic() - started
            agg = json.loads((out / "aggregate.json").read_text())
            rows.append((f"uvs-cli sweep --jobs {jobs} (release)", agg["runs"], wall))
    if not a.no_python:
        import ray
        import uvs

        for jobs in (1, 2):
            started = time.monotonic()
            n = len(uvs.sweep(a.scenario, seeds, duration=a.duration, jobs=jobs))
            rows.append((f"uvs.sweep local, jobs={jobs} (installed wheel)", n, time.monotonic() - started))
        started = time.monotonic()
        ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
        ready = time.monotonic() - started
        started = time.monotonic()
        n = len(uvs.sweep(a.scenario, seeds, duration=a.duration, backend="ray"))
        rows.append((f"uvs.sweep ray, 2 CPUs (installed wheel; +{ready:.1f} s to start Ray)", n,
                     time.monotonic() - started))
        ray.shutdown()
    print(f"{a.scenario}, seeds {a.seeds}, {a.duration:g} s each")
    print(f"{'':60} {'runs':>5} {'wall s':>8} {'episodes/min':>13}")
    for label, n, wall in rows:
        print(f"{label:60} {n:>5} {wall:>8.1f} {n * 60 / wall:>13.1f}")


if __name__ == "__main__":
    main()
