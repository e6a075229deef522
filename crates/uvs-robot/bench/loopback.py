#!/usr/bin/env python3
"""The 1 kHz loop of `uvs-cli run` against `uvs-cli robot-sim` on loopback: loop period
percentiles, lateness, deadline misses, overrun halts, the joint state's age and the link's
counters, per run and as medians.

    cargo build --release -p uvs-cli
    python3 crates/uvs-robot/bench/loopback.py [--duration 30] [--repeats 3] [--bin PATH]

Each run starts a fresh robot-sim on two free loopback ports and plays the default scenario
with simulated cameras and skeleton (data/cells/loopback.toml with those ports); robot-sim is
stopped after each run. Both processes share the machine, as they do in the tests.
"""

import argparse
import json
import signal
import socket
import statistics
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
FIELDS = [
    ("loop period p50 (us)", lambda s: s["timing"]["loop_period_p50_us"]),
    ("loop period p99 (us)", lambda s: s["timing"]["loop_period_p99_us"]),
    ("loop period max (us)", lambda s: s["timing"]["loop_period_max_us"]),
    ("lateness p99 (us)", lambda s: s["timing"]["loop_lateness_p99_us"]),
    ("controller tick p99 (us)", lambda s: s["timing"]["controller_tick_p99_us"]),
    ("deadline misses per 1000 ticks", lambda s: 1000 * s["timing"]["deadline_misses"] / s["ticks"]),
    ("ticks halted for overruns", lambda s: s["timing"]["overrun_halts"]),
    ("state age p99 (ms)", lambda s: s["link"]["state_age_p99_ms"]),
    ("points refused (FAILURE)", lambda s: s["link"]["replies_failure"]),
]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def one_run(binary, duration, tmp, i):
    motion, state = free_port(), free_port()
    sim = subprocess.Popen([binary, "robot-sim", "--motion-port", str(motion), "--state-port",
                            str(state)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert sim.stdout.readline().startswith("robot-sim:"), "robot-sim did not start"
        cell = Path(tmp) / f"cell-{i}.toml"
        text = (ROOT / "data" / "cells" / "loopback.toml").read_text()
        text = text.replace("motion_port = 11000", f"motion_port = {motion}")
        text = text.replace("state_port = 11002", f"state_port = {state}")
        cell.write_text(text)
        out = Path(tmp) / f"run-{i}"
        subprocess.run([binary, "run", "--cell", str(cell), "--duration", str(duration),
                        "--out", str(out), "--quiet"], check=True, timeout=duration + 120)
        return json.loads((out / "summary.json").read_text())
    finally:
        sim.send_signal(signal.SIGTERM)
        sim.communicate(timeout=10)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--duration", type=float, default=30.0)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--bin", default=str(ROOT / "target" / "release" / "uvs-cli"))
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        runs = [one_run(a.bin, a.duration, tmp, i) for i in range(a.repeats)]
    width = max(len(name) for name, _ in FIELDS)
    print(f"{'':{width}}  " + "  ".join(f"run {i + 1:>2}" for i in range(len(runs))) + "    median")
    for name, get in FIELDS:
        values = [get(s) for s in runs]
        print(f"{name:{width}}  " + "  ".join(f"{v:6.1f}" for v in values)
              + f"  {statistics.median(values):8.1f}")


if __name__ == "__main__":
    main()
