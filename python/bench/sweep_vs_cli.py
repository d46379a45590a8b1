"""Issue 12's acceptance: a 12 x 12 rigid sweep from Python takes no more than 1.1x the CLI's
time for the same file. Not a test: wall times on a shared 2-core machine are noisy, so this
alternates the two many times and reports medians and CPU times.

    python python/bench/sweep_vs_cli.py [--cli target/release/plate-impact] [--reps 15] [--threads 2]

Timed, each as a fresh process (what a user waits for):
  cli     `plate-impact sweep FILE --out-dir D --quiet` (writes JSON, SVG, CSV, checkpoint)
  py      `python -c "import plate_impact; plate_impact.sweep(FILE)"` (interpreter, import, sweep)
  py-out  the same with out_dir=D (the CLI's files too)
and, in this process, the call `plate_impact.sweep(FILE)` alone (import done).
"""

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

# 12 x 12 over [P] Figure 2(a)'s range, the rigid plate (fig2a-rigid at a coarser grid).
SPEC = {
    "name": "rigid-12x12", "plate": "paper-steel", "u_m_s": 24.0, "modes": 2,
    "alpha_deg": {"from": 0.5, "to": 20.0, "count": 12},
    "v_m_s": {"from": 0.5, "to": 10.0, "count": 12},
}


def timed(cmd):
    """(wall s, CPU s of the child) of one run of cmd."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", default=str(Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target")) / "release" / "plate-impact"))
    ap.add_argument("--reps", type=int, default=15)
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    import plate_impact

    with tempfile.TemporaryDirectory() as d:
        spec = Path(d) / "rigid-12x12.json"
        spec.write_text(json.dumps(SPEC))
        n = str(a.threads)
        cmds = {
            "cli": [a.cli, "sweep", str(spec), "--out-dir", f"{d}/cli", "--quiet", "--threads", n],
            "py": [sys.executable, "-c",
                   f"import plate_impact; plate_impact.sweep({str(spec)!r}, threads={n})"],
            "py-out": [sys.executable, "-c",
                       f"import plate_impact; plate_impact.sweep({str(spec)!r}, threads={n}, "
                       f"out_dir={d + '/py'!r})"],
        }
        # Same bytes first: the comparison is of the same work.
        subprocess.run(cmds["cli"], check=True, stdout=subprocess.DEVNULL)
        assert plate_impact.sweep(spec, threads=a.threads).to_json() == (Path(d) / "cli" / "rigid-12x12.json").read_text()
        res = {k: [] for k in [*cmds, "call"]}
        for _ in range(a.reps):
            for k, c in cmds.items():
                res[k].append(timed(c))
            t = time.perf_counter()
            plate_impact.sweep(spec, threads=a.threads)
            res["call"].append((time.perf_counter() - t, float("nan")))
    load = os.getloadavg()[0]
    print(f"{a.reps} alternating repetitions, {a.threads} threads, load average {load:.1f}, {os.cpu_count()} cores")
    cli_wall = statistics.median(w for w, _ in res["cli"])
    cli_cpu = statistics.median(c for _, c in res["cli"])
    for k, v in res.items():
        w = statistics.median(x for x, _ in v)
        c = statistics.median(x for _, x in v)
        cpu = "" if c != c else f"  CPU {c:.3f} s ({c / cli_cpu:.3f}x)"
        print(f"{k:7s} wall median {w:.3f} s (min {min(x for x, _ in v):.3f}), {w / cli_wall:.3f}x the CLI{cpu}")


if __name__ == "__main__":
    main()
