# One naming rule for columns: the per-tick log puts the unit in the name
# (fx_N); a bench record keeps its names (displayed_stiffness, SI) and the
# report states every numeric field's unit under "units".
import json

from conftest import FLAT_SURFACE


def numeric_fields(record, prefix=""):
    for key, value in record.items():
        if isinstance(value, bool) or value is None:
            continue
        if isinstance(value, (int, float)):
            yield prefix + key
        elif isinstance(value, list) and value and all(isinstance(v, (int, float)) for v in value):
            yield prefix + key
        elif isinstance(value, dict):
            yield from numeric_fields(value, prefix + key + ".")
        elif isinstance(value, list):
            for item in value:
                if isinstance(item, dict):
                    yield from numeric_fields(item, prefix + key + ".")


def test_every_numeric_field_of_a_run_has_its_unit(haptic, tmp_path):
    out = tmp_path / "bench.json"
    r = haptic("bench", FLAT_SURFACE, "--stabilizers", "none,sfa", "--stiffness", "1,5 N/mm", "--operators", "2",
               "--set", "duration=2 s", "--no-progress", "--json", out)
    assert r.rc == 0, r.err
    report = json.loads(out.read_text())
    units = report["units"]
    assert units["displayed_stiffness"] == "N/m" and units["energy_generated"] == "J"
    assert units["objects.rate_hardness"] == "N/m" and units["operator.landing_speed"] == "m/s"
    fields = {f for run in report["runs"] for f in numeric_fields(run)}
    assert "operator.press_force" in fields and "objects.displayed_stiffness" in fields
    assert sorted(fields - set(units)) == []
