#!/usr/bin/env python3
"""What the MCAP log costs: real-time factor of `uvs-cli simulate` with and without the log,
side by side, and the log's size per simulated minute.

    cargo build --release -p uvs-cli
    python3 crates/uvs-cli/bench/log_overhead.py [--scenario default] [--duration 20] [--repeats 3]

Runs alternate (no log, log, no log, log, ...) so that load from other processes hits both
alike; the table gives the median real-time factor of each (from summary.json: simulated time
over the wall time of the episode loop, the recorder included) and the MCAP size.
"""

import argparse
import json
import statistics
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", default="default")
    ap.add_argument("--duration", type=float, default=20.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--bin", default=str(ROOT / "target" / "release" / "uvs-cli"))
    a = ap.parse_args()
    rtf = {"without log": [], "with log": []}
    sizes = []
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(a.repeats):
            for label, extra in (("without log", ["--no-log"]), ("with log", [])):
                out = Path(tmp) / f"{label.replace(' ', '-')}-{i}"
                subprocess.run(
                    [a.bin, "simulate", "--scenario", a.scenario, "--seed", str(a.seed),
                     "--duration", str(a.duration), "--out", str(out), "--quiet", *extra],
                    check=True,
                )
                s = json.loads((out / "summary.json").read_text())
                rtf[label].append(s["timing"]["realtime_factor"])
                if not extra:
                    sizes.append((out / "run.mcap").stat().st_size)
    med = {k: statistics.median(v) for k, v in rtf.items()}
    mb_per_min = statistics.median(sizes) / 1e6 * 60.0 / a.duration
    print(f"scenario {a.scenario}, {a.duration:g} s simulated, {a.repeats} runs each (median)")
    print(f"  {'':<24}{'real-time factor':>18}")
    for k, v in med.items():
        print(f"  {k:<24}{v:>18.2f}   runs: {', '.join(f'{x:.2f}' for x in rtf[k])}")
    print(f"  log overhead            {100 * (1 - med['with log'] / med['without log']):>17.1f} %")
    print(f"  MCAP size               {mb_per_min:>14.1f} MB per simulated minute")


if __name__ == "__main__":
    main()
