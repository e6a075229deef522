#!/usr/bin/env python3
"""What `--live` and a browser viewer cost: real-time factor of `uvs-cli simulate` with the
log only, with `--live` and nobody watching, and with the viewer page open in headless Chromium,
side by side; and the page's frame rate on a log and on a live run.

    cargo build --release -p uvs-cli && make setup
    .venv/bin/python crates/uvs-cli/bench/live_overhead.py [--duration 60] [--repeats 3]

The runs are not paced (`--speed 1000`: the episode runs as fast as the machine allows, so the
real-time factor shows what the live channels take from it). They alternate so that other load
hits all alike. With a viewer, the page connects about a second into the run (the time to start
`view` and load the page); the browser (SwiftShader, on the CPU) competes with the episode for the
machine's cores, which is most of what a viewer costs here. Not part of the test suite.
"""

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT / "tests" / "e2e"))
from browser import Browser  # noqa: E402


def started(bin_, args, pattern, stream):
    p = subprocess.Popen([bin_, *map(str, args)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True)
    for line in getattr(p, stream):
        if pattern in line:
            return p, line.split(pattern, 1)[1].split()[0]
    raise RuntimeError(f"{args}: no '{pattern}' line ({p.wait()})")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", default="default")
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--bin", default=str(ROOT / "target" / "release" / "uvs-cli"))
    a = ap.parse_args()
    labels = ("log only", "--live, no viewer", "--live, browser viewer")
    rtf = {k: [] for k in labels}
    live_fps = []
    browser = Browser()
    try:
        with tempfile.TemporaryDirectory() as tmp:
            for i in range(a.repeats):
                for label in labels:
                    out = Path(tmp) / f"{i}-{labels.index(label)}"
                    args = ["simulate", "--scenario", a.scenario, "--seed", a.seed, "--duration",
                            a.duration, "--out", out, "--quiet", "--speed", 1000]
                    if label == "log only":
                        subprocess.run([a.bin, *map(str, args)], check=True)
                    else:
                        sim, ws = started(a.bin, [*args, "--live", "127.0.0.1:0"], "live: ",
                                          "stderr")
                        view = None
                        if label == "--live, browser viewer":
                            view, url = started(a.bin, ["view", ws, "--port", 0], "view: ",
                                                "stdout")
                            browser.goto(url)
                            fps = 0.0
                            while sim.poll() is None:
                                fps = browser.eval("window.uvs ? uvs.fps : 0") or fps
                                browser.pump(0.5)
                            live_fps.append(fps)
                        sim.wait()
                        if view:
                            view.send_signal(2)
                            view.wait()
                    s = json.loads((out / "summary.json").read_text())
                    rtf[label].append(s["timing"]["realtime_factor"])
            # The page on a log: load time and frame rate while it plays at 1x.
            log = Path(tmp) / "0-0" / "run.mcap"
            view, url = started(a.bin, ["view", log, "--port", 0], "view: ", "stdout")
            t0 = time.monotonic()
            browser.goto(url)
            browser.wait_for("window.uvs && uvs.ready", timeout_s=300)
            load_s = time.monotonic() - t0
            browser.eval("uvs.play()")
            browser.pump(6.0)
            log_fps = browser.eval("uvs.fps")
            log_mb = log.stat().st_size / 1e6
            view.send_signal(2)
            view.wait()
    finally:
        browser.close()
    print(f"scenario {a.scenario}, {a.duration:g} s simulated, unpaced, {a.repeats} runs each")
    print(f"  {'':<26}{'real-time factor (median)':>26}   runs")
    base = statistics.median(rtf["log only"])
    for k, v in rtf.items():
        m = statistics.median(v)
        print(f"  {k:<26}{m:>18.2f} ({100 * (m / base - 1):+.0f} %)   {', '.join(f'{x:.2f}' for x in v)}")
    print(f"  page frame rate, live run: {', '.join(f'{x:.1f}' for x in live_fps)} fps")
    print(f"  page on the log ({log_mb:.0f} MB): loaded in {load_s:.1f} s, "
          f"{log_fps:.1f} fps playing at 1x")


if __name__ == "__main__":
    main()
