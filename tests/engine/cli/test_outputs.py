# Every output path is checked (a file's folder) or created (a folder) before
# the first tick, with a clear error and nothing run: on a real rig a log with
# nowhere to go costs the session.
from conftest import FLAT_SURFACE, FLAT_WALL


def refused(result, message):
    assert result.rc == 1, result.out + result.err
    assert result.lines() == ["haptic: error: " + message]
    assert result.out == ""  # not one tick, not one run


def test_a_run_into_a_missing_folder_stops_before_the_first_tick(haptic, tmp_path):
    # Real time: the scene's 2 s would run before the log was written, had it started.
    log = tmp_path / "missing" / "x.csv"
    refused(haptic("run", FLAT_WALL, "--record", log),
            f"--record {log}: the folder {log.parent} does not exist (create it, or write elsewhere); nothing was run")
    report = tmp_path / "report.json"
    report.mkdir()
    refused(haptic("run", FLAT_WALL, "--fast", "--json", report),
            f"--json {report}: is a folder; give a file name; nothing was run")


def test_a_bench_into_a_missing_folder_fails_before_the_bench(haptic, tmp_path):
    out = tmp_path / "missing" / "bench.json"
    refused(haptic("bench", FLAT_SURFACE, "--no-progress", "--json", out),
            f"--json {out}: the folder {out.parent} does not exist (create it, or write elsewhere); nothing was run")
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    for option in ("--plots", "--csv"):
        refused(haptic("bench", FLAT_SURFACE, "--no-progress", option, blocker / "figures"),
                f"{option} {blocker / 'figures'}: cannot create the folder (Not a directory); nothing was run")
    refused(haptic("zwidth", FLAT_SURFACE, "--json", out),
            f"--json {out}: the folder {out.parent} does not exist (create it, or write elsewhere); nothing was run")
    refused(haptic("map", FLAT_SURFACE, "--x", "operator.grip_damping=0.1:5 N*s/m", "--y",
                   "objects.0.material.stiffness=0.5:20 N/mm", "--plots", blocker / "maps"),
            f"--plots {blocker / 'maps'}: cannot create the folder (Not a directory); nothing was run")
    refused(haptic("soak", FLAT_SURFACE, "--json", out),
            f"--json {out}: the folder {out.parent} does not exist (create it, or write elsewhere); nothing was run")


def test_a_folder_asked_for_is_created_and_a_checked_file_not_left_behind(haptic, tmp_path):
    plots = tmp_path / "new" / "plots"
    csv = tmp_path / "csv"
    report = tmp_path / "bench.json"
    ok = haptic("bench", FLAT_WALL, "--stabilizers", "none", "--set", "duration=0.2 s", "--no-progress",
                "--plots", plots, "--csv", csv, "--json", report)
    assert ok.rc == 0, ok.err
    assert plots.is_dir() and any(csv.iterdir()) and report.is_file()
    # A run that fails after the check leaves no empty file where its log would have gone.
    log = tmp_path / "log.csv"
    failed = haptic("run", FLAT_WALL, "--fast", "--record", log, "--stabilizer", "no_such_stabilizer")
    assert failed.rc == 1 and not log.exists()


def test_the_claims_search_and_the_report_check_their_outputs_first(haptic, tmp_path):
    out = tmp_path / "missing" / "regions.json"
    refused(haptic("claims", "search", FLAT_SURFACE, "--no-progress", "--json", out),
            f"--json {out}: the folder {out.parent} does not exist (create it, or write elsewhere); nothing was run")
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    for option in ("--maps", "--favourable"):
        refused(haptic("claims", "search", FLAT_SURFACE, "--no-progress", option, blocker / "d"),
                f"{option} {blocker / 'd'}: cannot create the folder (Not a directory); nothing was run")
    refused(haptic("report", FLAT_SURFACE, "--no-progress", "--out", blocker / "report"),
            f"--out {blocker / 'report'}: cannot create the folder (Not a directory); nothing was run")
    md = tmp_path / "missing" / "report.md"
    refused(haptic("report", FLAT_SURFACE, "--no-progress", "--markdown", md),
            f"--markdown {md}: the folder {md.parent} does not exist (create it, or write elsewhere); nothing was run")
