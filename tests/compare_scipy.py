#!/usr/bin/env python3
"""Time scipy.signal.lsim on HalfCar's 8-state model against halfcar's own exact stepping.

Both integrate the same input the same way: the road sampled every dt and joined by straight
lines (lsim's default interp=True is a first-order hold, and so is halfcar), so besides the
speed ratio the script prints how far apart the two answers are (they should agree to
rounding). Both timings are taken in this run, best of several repeats, because this machine
is noisy.

    python3 tests/compare_scipy.py [--halfcar target/release/halfcar] [--dt 0.001]

halfcar's time is its own measurement of the core simulation (`simulate --timing`), without
process start-up or CSV formatting; lsim's is the call alone.
"""

import argparse
import io
import json
import os
import re
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from scipy import signal


def default_binary() -> str:
    root = Path(__file__).resolve().parent.parent
    target = Path(os.environ.get("CARGO_TARGET_DIR", root / "target"))
    return str(target / "release" / "halfcar")


def run(binary: str, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([binary, *args], capture_output=True, text=True, check=True)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--halfcar", default=default_binary(), help="path of the halfcar binary")
    parser.add_argument("--dt", default="0.001", help="time step, s")
    parser.add_argument("--duration", default="5", help="simulated time, s")
    parser.add_argument("--repeats", type=int, default=7)
    args = parser.parse_args()

    model = json.loads(run(args.halfcar, "statespace").stdout)
    system = signal.StateSpace(*(np.array(model[k]) for k in ("A", "B", "C", "D")))
    columns = ["time"] + model["outputs"]
    inputs = [columns.index(k) for k in model["inputs"]]

    ours = []
    for _ in range(args.repeats):
        result = run(args.halfcar, "simulate", "--csv", "--dt", args.dt, "--duration", args.duration, "--timing")
        match = re.search(r"took ([0-9.]+) s \(([0-9.]+) ns per step\)", result.stderr)
        if not match:
            print(f"could not read halfcar's timing from: {result.stderr!r}", file=sys.stderr)
            return 1
        ours.append(float(match.group(1)))
    data = np.loadtxt(io.StringIO(result.stdout), delimiter=",", skiprows=1)
    t, u, y_ours = data[:, 0], data[:, inputs], data[:, 1:]
    steps = len(t) - 1

    theirs = []
    for _ in range(args.repeats):
        start = time.perf_counter()
        _, y_lsim, _ = signal.lsim(system, u, t, X0=np.zeros(system.A.shape[0]), interp=True)
        theirs.append(time.perf_counter() - start)

    scale = np.max(np.abs(y_ours), axis=0)
    scale[scale == 0] = 1.0
    worst = np.max(np.abs(y_lsim - y_ours) / scale)
    ours_ns, theirs_ns = min(ours) / steps * 1e9, min(theirs) / steps * 1e9
    print(f"{steps} steps of {args.dt} s, best of {args.repeats}")
    print(f"halfcar (core):      {ours_ns:10.1f} ns/step")
    print(f"scipy.signal.lsim:   {theirs_ns:10.1f} ns/step")
    print(f"ratio lsim/halfcar:  {theirs_ns / ours_ns:10.1f}")
    print(f"largest difference:  {worst:10.2e} of each signal's peak")
    return 0


if __name__ == "__main__":
    sys.exit(main())
