"""Ctrl-C stops a long sweep: KeyboardInterrupt within a moment, nothing half-written.

Each test runs a sweep in a child Python (1600 elastic cells at a tolerance 100 times tighter
than the default, ~15 s on two cores; or 900 rigid ones at the tightest tolerance allowed, ~4 s),
sends it SIGINT a second after it starts, and times its exit.
"""

import json
import signal
import subprocess
import sys
import time

import pytest

# 900 rigid cells at tolerance 1e-9: ~4 s on two threads (2026-12-15, after the piecewise-linear
# wake; at 2e-7 they now take under a second and the sweep finished before the signal), so a
# resume after a second's work has most to do.
RIGID = {"name": "big", "plate": "paper-steel", "u_m_s": 24.0, "modes": 2,
         "numerics": {"tolerance": 1e-9},
         "alpha_deg": {"from": 0.5, "to": 20.0, "count": 30},
         "v_m_s": {"from": 0.5, "to": 10.0, "count": 30}}

CHILD = f"RIGID = {RIGID!r}\n" + r"""
import signal, sys, time
import plate_impact
# A child started from a non-interactive shell may inherit SIGINT ignored; a notebook's kernel
# and an interactive Python have Python's own handler, which raises KeyboardInterrupt.
signal.signal(signal.SIGINT, signal.default_int_handler)
spec = {"name": "big", "plate": "paper-steel", "u_m_s": 24.0, "modes": 7,
        "numerics": {"tolerance": 2e-8},
        "alpha_deg": {"from": 4.0, "to": 12.0, "count": 40},
        "v_m_s": {"from": 1.0, "to": 9.0, "count": 40}}
if sys.argv[2] == "rigid":
    spec = RIGID
out = sys.argv[1] or None
print("started", flush=True)
try:
    plate_impact.sweep(spec, out_dir=out, threads=2)
except KeyboardInterrupt as e:
    print("KeyboardInterrupt:", e, flush=True)
    raise
print("finished", flush=True)
"""

# From SIGINT to exit: the cells in flight finish (an elastic cell takes ~0.1 s, a few times
# that on a loaded machine) and the signal is seen within 50 ms; 10 s leaves room for a CI
# machine busy with other builds.
EXIT_WITHIN_S = 10.0


def interrupt(out, kind="elastic"):
    p = subprocess.Popen([sys.executable, "-c", CHILD, str(out or ""), kind],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert p.stdout.readline() == "started\n"
    time.sleep(1.0)
    sent = time.monotonic()
    p.send_signal(signal.SIGINT)
    try:
        stdout, stderr = p.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        p.kill()
        pytest.fail("the sweep went on after SIGINT")
    took = time.monotonic() - sent
    assert "finished" not in stdout.splitlines(), stdout
    assert "KeyboardInterrupt" in stdout and "KeyboardInterrupt" in stderr, (stdout, stderr)
    # Python's exit status for a KeyboardInterrupt that ends the program.
    assert p.returncode in (130, -signal.SIGINT), (p.returncode, stderr)
    assert took < EXIT_WITHIN_S, took
    return stdout


def test_ctrl_c_stops_a_sweep_in_memory():
    interrupt(None)


def test_ctrl_c_keeps_the_finished_cells_in_the_checkpoint(tmp_path):
    out = tmp_path / "out"
    said = interrupt(out)
    assert "cells saved in" in said and "resume=True" in said, said
    # No result, no half-written file: the checkpoint alone, each line a whole cell.
    assert sorted(p.name for p in out.iterdir()) == ["big.partial.jsonl"]
    lines = (out / "big.partial.jsonl").read_text().splitlines()
    records = [json.loads(line) for line in lines]
    assert 1 < len(records) < 1601
    saved = int(said.split("interrupted: ")[1].split(" of ")[0])
    assert len(records) == saved + 1                      # a header line, then one per cell


def test_a_sweep_interrupted_and_resumed_is_the_sweep_never_interrupted(tmp_path):
    import plate_impact

    out = tmp_path / "out"
    said = interrupt(out, "rigid")
    saved = int(said.split("interrupted: ")[1].split(" of ")[0])
    assert 0 < saved < 900, said
    resumed = plate_impact.sweep(RIGID, threads=2, out_dir=out, resume=True)
    assert resumed.to_json() == plate_impact.sweep(RIGID, threads=2).to_json()
    assert sorted(p.name for p in out.iterdir()) == ["big.csv", "big.json", "big.svg"]
