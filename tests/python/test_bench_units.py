# haptic.bench returns the report's names and states their units the same
# way the CLI's JSON does (one naming rule for both).
import json
import subprocess

import haptic
from conftest import FLAT_SURFACE


def test_bench_runs_carry_the_reports_units(cli, tmp_path):
    runs = haptic.bench(FLAT_SURFACE, stabilizers=["sfa"], stiffness="5 N/mm", set={"duration": "1 s"})
    assert runs.units["displayed_stiffness"] == "N/m"
    assert runs.units == runs.report["units"]
    numeric = {k for run in runs for k, v in run.items() if isinstance(v, (int, float)) and not isinstance(v, bool)}
    assert numeric <= set(runs.units)
    out = tmp_path / "bench.json"
    subprocess.run([cli, "bench", FLAT_SURFACE, "--stabilizers", "sfa", "--stiffness", "5 N/mm", "--set",
                    "duration=1 s", "--json", str(out), "--no-progress"], check=True, capture_output=True)
    assert json.loads(out.read_text())["units"] == runs.units
