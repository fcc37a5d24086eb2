# Stabilizer labels (a plugin with settings, such as sfa_budget) work from any
# scene, not only the paper's, and are listed.
from conftest import FLAT_WALL


def test_a_standard_label_runs_in_a_scene_without_a_bench_section(haptic):
    r = haptic("bench", FLAT_WALL, "--stabilizers", "sfa,sfa_budget,extended_sfa_literal", "--set", "duration=0.3 s",
               "--no-progress")
    assert r.rc == 0, r.err
    rows = [line.split()[1] for line in r.out.split("\n")[3:6]]
    assert rows == ["sfa", "sfa_budget", "extended_sfa_literal"]


def test_the_labels_are_listed(haptic):
    r = haptic("bench", "labels")
    assert r.rc == 0, r.err
    rows = r.out.split("\n")
    assert rows[0].split() == ["label", "plugin", "settings"]
    assert 'sfa_budget                 sfa           {"offset_update":"energy_budget"}' in rows
    scene = haptic("bench", "labels", "scenes/paper/flat_surface.json")
    assert 'sfa_budget                 sfa           {"kv":"0.8 N/mm","offset_update":"energy_budget"}' in scene.out.split("\n")
