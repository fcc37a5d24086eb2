# `haptic perf --workloads [--against OTHER]`: each workload of a file runs as
# a child process of this binary (and of the other one), and the two outputs
# are compared without their wall-time lines. The times themselves are the
# machine's: only that they are there, and positive, is checked.
import json
import stat

from conftest import FIXTURES, cli_path

SMALL = str(FIXTURES / "workloads_small.json")


def test_each_workload_is_timed_and_compared_with_the_other_binary(haptic, tmp_path):
    report = tmp_path / "workloads.json"
    run = haptic("perf", "--workloads", "--workloads-file", SMALL, "--against", cli_path(), "--json", report)
    assert run.rc == 0, run.err
    rows = {line.split()[0]: line.split() for line in run.out.splitlines()[3:] if line[:1].isalpha() and " " in line}
    assert set(rows) >= {"validate_flat_wall", "bench_two_runs"}
    # The same binary twice: the same results, the bench's wall-time line aside.
    assert rows["validate_flat_wall"][-1] == "yes" and rows["bench_two_runs"][-1] == "yes"
    figures = json.loads(report.read_text())
    assert figures["kind"] == "haptic perf --workloads"
    assert [w["name"] for w in figures["workloads"]] == ["validate_flat_wall", "bench_two_runs"]
    for w in figures["workloads"]:
        for run_figures in (w, w["before"]):
            assert run_figures["wall_s"] > 0 and run_figures["cpu_s"] >= 0 and run_figures["max_rss_MiB"] > 0
        assert w["same_results"] is True


def test_other_results_are_flagged(haptic, tmp_path):
    # A stand-in "other binary" that prints something else for every command.
    other = tmp_path / "other_haptic"
    other.write_text("#!/bin/sh\necho 'not the same results'\n")
    other.chmod(other.stat().st_mode | stat.S_IXUSR)
    run = haptic("perf", "--workloads", "--workloads-file", SMALL, "--against", other)
    assert run.rc == 0, run.err
    flags = [line.split()[-1] for line in run.out.splitlines() if line.startswith(("validate_flat_wall", "bench_two"))]
    assert flags == ["NO", "NO"]


def test_bad_workloads_and_binaries_are_named(haptic, tmp_path):
    failing = tmp_path / "failing.json"
    failing.write_text(json.dumps({"workloads": [{"name": "missing_scene", "args": ["validate", "no/such.json"]}]}))
    run = haptic("perf", "--workloads", "--workloads-file", failing)
    assert run.rc == 1 and run.out == ""
    assert run.lines() == [f"haptic: error: workload missing_scene ({cli_path()}): `haptic validate no/such.json` "
                           "exited with 1 (run it by hand to see why)"]
    nameless = tmp_path / "nameless.json"
    nameless.write_text(json.dumps({"workloads": [{"args": ["validate"]}]}))
    run = haptic("perf", "--workloads", "--workloads-file", nameless)
    assert run.lines() == [f"haptic: error: {nameless}: workloads.0.name: a workload needs a name (a string)"]
    missing = tmp_path / "no_haptic"
    run = haptic("perf", "--workloads", "--workloads-file", SMALL, "--against", missing)
    assert run.rc == 1 and run.out == ""
    assert run.lines() == [f"haptic: error: --against {missing}: no such binary; nothing was run"]
    run = haptic("perf", "--workloads", "--collision")
    assert run.lines() == ["haptic: error: --workloads times whole commands; measure --collision or --servo in a run "
                           "of their own"]


def test_against_without_workloads_measures_the_other_binary_with_the_same_options(haptic):
    run = haptic("perf", "scenes/flat_wall.json", "--against", cli_path())
    assert run.rc == 0, run.err
    table = run.out[run.out.index(f"Against {cli_path()}"):].splitlines()
    assert table[1].split()[:5] == ["figure", "base", "now", "now/base", "speed-up"]
    assert any(line.startswith("simulation flat_wall ns_per_tick") for line in table)
