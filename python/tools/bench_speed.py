#!/usr/bin/env python3
# (In python/tools/, not python/: run from python/, the source package python/haptic would shadow the built one.)
"""Speed of fast runs driven from Python, as multiples of real time, beside
the CLI's (`haptic run SCENE --fast`): with the scene's C++ stabilizer, with
and without the per-tick log, and with a plain spring written in Python.

    PYTHONPATH=build/python /usr/bin/python3 python/tools/bench_speed.py [--scene S] [--duration 20] [--repeat 5]

Each figure is the best of --repeat runs (the least disturbed by other
load on the machine). The CLI figure is what it prints ("Nx real time"),
from its own wall clock around the servo loop; the Python figures use the
engine's report, taken the same way, and the wall time of the whole call.
"""
import argparse
import os
import pathlib
import re
import subprocess
import sys
import time

import haptic

ROOT = pathlib.Path(__file__).resolve().parents[2]


class PySpring(haptic.Stabilizer):
    """plain spring K*e along each contact normal (Python)"""

    def compute(self, tick):
        fx = fy = fz = 0.0
        for c in tick.contacts:
            if c.depth_m > 0.0:
                n = c.normal
                f = c.stiffness * c.depth_m  # N
                fx += f * n[0]
                fy += f * n[1]
                fz += f * n[2]
        return (fx, fy, fz)


def cli_speed(cli, scene, duration, record):
    args = [cli, "run", scene, "--fast", "--duration", f"{duration} s"]
    if record:
        args += ["--record", os.devnull]
    out = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    return float(re.search(r"\(([0-9.]+)x real time\)", out).group(1))


def python_speed(scene, duration, record, stabilizer=None):
    engine = haptic.Engine.from_scene(haptic.load_scene(scene), stabilizer=stabilizer)
    start = time.perf_counter()
    engine.run(duration, fast=True, record=record)
    whole = time.perf_counter() - start
    return engine.report["realtime_factor"], duration / whole


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default=str(ROOT / "scenes" / "perf" / "flat_wall_hand.json"))
    parser.add_argument("--duration", type=float, default=20.0, help="simulated s per run")
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--cli", default=str(ROOT / "build" / "bin" / "haptic"))
    args = parser.parse_args()
    haptic.register_stabilizer("py_spring_speed", PySpring)

    rows = []
    for record in (False, True):
        tag = "with the log" if record else "no log"
        c = max(cli_speed(args.cli, args.scene, args.duration, record) for _ in range(args.repeat))
        p = max((python_speed(args.scene, args.duration, record) for _ in range(args.repeat)),
                key=lambda x: x[0])
        rows.append((f"CLI, C++ stabilizer, {tag}", c, None))
        rows.append((f"Python, C++ stabilizer, {tag}", p[0], p[1]))
        rows.append((f"  Python / CLI", p[0] / c, None))
    short = min(args.duration, 5.0)  # the Python spring is slow: a shorter run
    s = max((python_speed(args.scene, short, False, "py_spring_speed") for _ in range(max(1, args.repeat // 2))),
            key=lambda x: x[0])
    rows.append(("Python, Python plain spring, no log", s[0], s[1]))

    print(f"scene {args.scene}, {args.duration:g} s simulated per run, best of {args.repeat}")
    print(f"{'what':45s} {'x real time (loop)':>19s} {'x real time (call)':>19s}")
    for what, loop, call in rows:
        if what.strip().startswith("Python / CLI"):
            print(f"{what:45s} {loop:18.3f}")
        else:
            print(f"{what:45s} {loop:18.0f}x {'' if call is None else f'{call:18.0f}x'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
