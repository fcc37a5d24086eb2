# `haptic perf --compare BASE.json`: a saved run is checked before anything
# is measured (a missing file, a file of another kind, scenes the base has and
# this run lacks), and a run against its own saved figures prints a ratio per
# figure. The ratios themselves are timings: only their presence is checked.
import json

from conftest import FLAT_WALL


def refused(result, message):
    assert result.rc == 1, result.out + result.err
    assert result.lines() == ["haptic: error: " + message]
    assert result.out == ""  # nothing measured


def test_a_missing_or_foreign_base_is_refused_before_the_run(haptic, tmp_path):
    missing = tmp_path / "base.json"
    refused(haptic("perf", FLAT_WALL, "--compare", missing),
            f"--compare {missing}: no such file (save one with `haptic perf --json {missing}`); nothing was run")
    report = tmp_path / "bench.json"
    report.write_text(json.dumps({"runs": [], "cells": []}))
    refused(haptic("perf", FLAT_WALL, "--compare", report),
            f"--compare {report}: not a `haptic perf --json` file (save one with `haptic perf --json {report}`)")
    collision = tmp_path / "collision.json"
    collision.write_text(json.dumps({"kind": "haptic perf --collision", "cases": [], "analytic_plane": {}}))
    refused(haptic("perf", FLAT_WALL, "--compare", collision),
            f"--compare {collision}: a `haptic perf --collision --json` file, and this run is `haptic perf`; "
            "compare like with like")


def test_a_run_against_its_saved_figures_prints_a_ratio_for_each(haptic, tmp_path):
    base = tmp_path / "base.json"
    saved = haptic("perf", FLAT_WALL, "--json", base)
    assert saved.rc == 0, saved.err
    figures = json.loads(base.read_text())
    assert figures["kind"] == "haptic perf"
    scene = figures["simulation"][0]["scene"]
    # Another scene than the base's: refused before the run, naming both.
    other = haptic("perf", "scenes/perf/flat_wall_hand.json", "--compare", base)
    assert other.rc == 1 and other.out == ""
    assert f"the base measured scene(s) {scene}, which this run does not (it measures flat_wall_hand)" in other.err
    again = haptic("perf", FLAT_WALL, "--compare", base)
    assert again.rc == 0, again.err
    table = again.out[again.out.index(f"Against {base}"):].splitlines()
    assert table[1].split()[:5] == ["figure", "base", "now", "now/base", "speed-up"]
    rows = {line.split()[2]: line.split() for line in table[3:] if line.startswith("simulation ")}
    assert set(rows) == {"sim_speed_x_realtime", "median_sim_speed_x_realtime", "ns_per_tick",
                         "cpu_x_realtime", "cpu_ns_per_tick",
                         "tick_compute_us.p50", "tick_compute_us.p99", "tick_compute_us.p99_9",
                         "tick_compute_us.max", "recorder.cpu_ns_per_tick", "recorder.cpu_ns_per_column"}
    # The base column is the saved figure; now/base is now divided by it.
    tick = rows["ns_per_tick"]
    assert float(tick[3]) == round(figures["simulation"][0]["ns_per_tick"], 3)
    assert abs(float(tick[5]) - float(tick[4]) / float(tick[3])) <= 1e-3 * float(tick[5]) + 1e-3
