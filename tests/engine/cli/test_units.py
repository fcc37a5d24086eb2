# Units at the edges, always explicit: on the command line a dimensional value
# carries its unit, or is refused with the unit and an example before anything
# runs (a bare 0 stays allowed).
from conftest import FLAT_SURFACE, FLAT_WALL, fixture


def refused(result, message):
    assert result.rc == 1, result.out + result.err
    assert result.lines() == ["haptic: error: " + message]
    assert result.out == ""  # nothing ran


def test_a_bare_number_in_set_for_a_stabilizer_stiffness_is_refused(haptic):
    refused(haptic("validate", FLAT_WALL, "--set", "stabilizer.plugin=sfa", "--set", "stabilizer.kv=0.8"),
            'scenes/flat_wall.json: --set stabilizer.kv=0.8: a stiffness needs its unit on the command line '
            '(bare, 0.8 would be 0.8 N/m), e.g. --set stabilizer.kv="0.8 N/mm"')
    refused(haptic("run", FLAT_WALL, "--fast", "--set", "stabilizer.plugin=extended_sfa", "--set", 'stabilizer.kv="0.8"'),
            'scenes/flat_wall.json: --set stabilizer.kv="0.8": a stiffness needs its unit on the command line '
            '(bare, 0.8 would be 0.8 N/m), e.g. --set stabilizer.kv="0.8 N/mm"')
    ok = haptic("run", FLAT_WALL, "--fast", "--set", "stabilizer.plugin=sfa", "--set", "stabilizer.kv=0.8 N/mm")
    assert ok.rc == 0, ok.err


def test_set_finds_the_key_in_every_table(haptic):
    # An object's, a material's, the scene's own, the device plugin's (a vector), the simulated operator's.
    refused(haptic("validate", FLAT_WALL, "--set", "objects.0.material.stiffness=800"),
            'scenes/flat_wall.json: --set objects.0.material.stiffness=800: a stiffness needs its unit on the command '
            'line (bare, 800 would be 800 N/m), e.g. --set objects.0.material.stiffness="800 N/mm"')
    refused(haptic("validate", FLAT_WALL, "--set", "duration=2"),
            'scenes/flat_wall.json: --set duration=2: a time needs its unit on the command line (bare, 2 would be 2 s), '
            'e.g. --set duration="2 s"')
    refused(haptic("validate", FLAT_WALL, "--set", "device.initial_position=[0, 0.005, 0]"),
            "scenes/flat_wall.json: --set device.initial_position=[0, 0.005, 0]: each length needs its unit on the "
            'command line (bare, the numbers would be m), e.g. --set \'device.initial_position=["0 mm", "0.005 mm", '
            '"0 mm"]\'')
    # An element written with its unit keeps it in the example.
    refused(haptic("validate", FLAT_WALL, "--set", 'device.initial_position=["0 mm", 0.005, 0]'),
            "scenes/flat_wall.json: --set device.initial_position=[\"0 mm\", 0.005, 0]: each length needs its unit on "
            'the command line (bare, the numbers would be m), e.g. --set \'device.initial_position=["0 mm", "0.005 mm", '
            '"0 mm"]\'')
    # A scene's list of one device is checked as well as a list of several.
    refused(haptic("validate", fixture("one_device_list.json"), "--set", "devices.0.stabilizer.kv=0.8"),
            'tests/engine/cli/fixtures/one_device_list.json: --set devices.0.stabilizer.kv=0.8: a stiffness needs its '
            'unit on the command line (bare, 0.8 would be 0.8 N/m), e.g. --set devices.0.stabilizer.kv="0.8 N/mm"')
    refused(haptic("validate", FLAT_WALL, "--set", "operator.force.1=-1"),
            'scenes/flat_wall.json: --set operator.force.1=-1: a force needs its unit on the command line (bare, -1 '
            'would be -1 N), e.g. --set operator.force.1="-1 N"')
    # A bare 0 is 0 in every unit; a dimensionless key takes a bare number.
    assert haptic("validate", FLAT_WALL, "--set", "objects.0.material.damping=0").rc == 0
    assert haptic("validate", FLAT_WALL, "--set", "objects.0.material.friction=0.3").rc == 0


def test_a_bare_stiffness_list_is_refused_and_one_with_a_unit_runs(haptic):
    refused(haptic("bench", FLAT_WALL, "--stiffness", "1,5", "--no-progress"),
            '--stiffness "1,5": a stiffness needs its unit on the command line (bare, 1,5 would be 1,5 N/m), '
            'e.g. --stiffness "1,5 N/mm"')
    ok = haptic("bench", FLAT_WALL, "--stabilizers", "none", "--stiffness", "1,5 N/mm", "--set", "duration=0.3 s",
                "--no-progress")
    assert ok.rc == 0, ok.err
    assert "\n1.00      none" in ok.out and "\n5.00      none" in ok.out  # N/mm, not 0.00 and 0.01


def test_durations_take_a_unit_and_give_no_conversion_error(haptic):
    ok = haptic("run", FLAT_WALL, "--fast", "--duration", "1s")
    assert ok.rc == 0, ok.err
    assert ok.out.startswith("flat_wall: 1000 ticks, 1.000 s simulated")
    refused(haptic("run", FLAT_WALL, "--fast", "--duration", "1"),
            '--duration "1": a time needs its unit on the command line (bare, 1 would be 1 s), e.g. --duration "1 s"')
    refused(haptic("zwidth", FLAT_SURFACE, "--duration", "2"),
            '--duration "2": a time needs its unit on the command line (bare, 2 would be 2 s), e.g. --duration "2 s"')
    refused(haptic("soak", FLAT_SURFACE, "--swap-every", "5"),
            '--swap-every "5": a time needs its unit on the command line (bare, 5 would be 5 s), e.g. --swap-every "5 s"')


def test_search_and_map_ranges_take_their_units(haptic):
    refused(haptic("zwidth", FLAT_SURFACE, "--damping", "0,0.2"),
            '--damping "0,0.2": a damping needs its unit on the command line (bare, 0,0.2 would be 0,0.2 N*s/m), '
            'e.g. --damping "0,0.2 N*s/m"')
    refused(haptic("zwidth", FLAT_SURFACE, "--k-max", "50"),
            '--k-max "50": a stiffness needs its unit on the command line (bare, 50 would be 50 N/m), '
            'e.g. --k-max "50 N/mm"')
    refused(haptic("map", FLAT_SURFACE, "--x", "operator.grip_damping=0.1:5:2 N*s/m", "--y",
                   "objects.0.material.stiffness=500:20000:2"),
            '--y objects.0.material.stiffness=500:20000:2: a stiffness needs its unit on the command line (bare, '
            '500:20000:2 would be 500:20000:2 N/m), e.g. --y objects.0.material.stiffness="500:20000:2 N/mm"')
    refused(haptic("map", FLAT_SURFACE, "--x", "operator.grip_damping=0.1:5", "--y",
                   "objects.0.material.stiffness=0.5:20 N/mm"),
            '--x operator.grip_damping=0.1:5: a damping needs its unit on the command line (bare, 0.1:5 would be '
            '0.1:5 N*s/m), e.g. --x operator.grip_damping="0.1:5 N*s/m"')
    # A unit written at one end is the other's too; a unit of the wrong kind is refused.
    refused(haptic("map", FLAT_SURFACE, "--x", "operator.grip_damping=0.1:5 N*s/m", "--y",
                   "objects.0.material.stiffness=0.5 N/mm:1 mm"),
            "--y objects.0.material.stiffness=0.5 N/mm:1 mm: 0.5 N/mm and 1 mm are not the same kind of quantity")
    refused(haptic("map", FLAT_SURFACE, "--x", "operator.grip_damping=0.1:5 N*s/m", "--y",
                   "objects.0.material.stiffness=1:10 mm"),
            "--y objects.0.material.stiffness=1:10 mm: objects.0.material.stiffness is a stiffness (N/m), the range is "
            "in mm (a length (m))")
