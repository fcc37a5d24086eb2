# `haptic validate` shows what will run (every plugin key with its value, auto
# ones as derived for this device; every object's geometry in mm; the script
# against the scene's duration) and warns, as `run` does, about values that
# are valid but implausible, each with the figure and why.
from conftest import FLAT_SURFACE, FLAT_WALL, fixture


def test_every_plugin_key_with_its_value_auto_ones_as_derived(haptic):
    r = haptic("validate", FLAT_WALL, "--set", "stabilizer.plugin=sfa")
    assert r.rc == 0, r.err
    lines = r.out.split("\n")
    for expected in (
            "  stabilizer  sfa",
            "    kp                       1 N/mm                     auto, derived for this device",
            "    kv                       0.8 N/mm                   auto, derived for this device",
            "    path_hysteresis          0.03 mm                    auto, derived for this device",
            "    offset_update            first_sample               default",
            "    damping                  0.5 N*s/m                  ",
            "    workspace                [381, 267, 191] mm         ",
            "    initial_position         [0, 5, 0] mm               ",
            "    probe_radius             0 mm                       default"):
        assert expected in lines, expected


def test_every_object_in_mm(haptic):
    r = haptic("validate", fixture("box_in_metres.json"))
    assert r.rc == 0, r.err
    assert ("    block          box         size [10000, 100000, 100000] mm, at [0, 0, 0] mm; stiffness 1 N/mm, "
            "damping 0 N*s/m, friction 0") in r.out.split("\n")


def test_the_script_as_a_timeline_against_the_scene(haptic):
    r = haptic("validate", fixture("long_script.json"))
    assert r.rc == 0, r.err  # a release without a distance goes back 10 mm
    out = r.out.split("\n")
    start = out.index("  operator    hand, its script over the scene's 1 s:")
    assert out[start + 1:start + 6] == [
        "    seg  starts       lasts      does",
        "    0    0 s          0.25 s     approach 5 mm along [0, -1, 0] at 20 mm/s",
        "    1    0.25 s       5 s        hold still  (the scene ends 0.75 s into it)",
        "    2    5.25 s       0.5 s      release 10 mm along [0, 1, 0] at 20 mm/s (the default distance)  "
        "(after the scene's end: never runs)",
        "    end  5.75 s       -          the reference holds still"]
    paper = haptic("validate", FLAT_SURFACE).out.split("\n")
    assert ("    1    0.1 s        until felt press to 1.5 N along [0, -1, 0] at 20 mm/s, ends when felt (at most 50 mm, "
            "2.5 s)") in paper
    assert "    2    >= 0.1 s     2 s        hold still" in paper


def warnings(result):
    assert result.rc == 0, result.err
    return [line[len("haptic: warning: "):] for line in result.lines()]


def test_a_box_in_metres_and_a_start_inside_it(haptic):
    f = "tests/engine/cli/fixtures/box_in_metres.json"
    assert warnings(haptic("validate", fixture("box_in_metres.json"))) == [
        f"{f}: objects.0: the box is 10000 x 100000 x 100000 mm, larger than the device's workspace "
        '(381 x 267 x 191 mm) in every direction; "size" is written in bare numbers, which a scene reads as metres',
        f'{f}: device: the simulated handle starts at [0, 5, 0] mm, 5000 mm inside "block" (objects.0, a box): the '
        "first ticks push it out with up to 8.5 N"]


def test_a_stiffness_and_a_kv_in_n_per_m(haptic):
    f = "tests/engine/cli/fixtures/soft_wall.json"
    hint = ('; it is written as a bare number, which a scene reads as SI (N/m): for 0.8 N/mm write "0.8 N/mm"')
    assert warnings(haptic("validate", fixture("soft_wall.json"))) == [
        f"{f}: objects.0.material.stiffness: 0.0008 N/mm is below 10 N/m (0.01 N/mm), too soft to feel as a surface"
        + hint,
        f"{f}: stabilizer.kv: 0.0008 N/mm is below 10 N/m (0.01 N/mm), too soft to feel as a surface" + hint,
        f"{f}: stabilizer.kv: kv = 0.0008 N/mm is 1/1250 of kp = 1 N/mm (SFA renders k_v < k_p; the seed takes "
        "k_v = 0.8 k_p, and far below it a wall stays soft until the offset has grown)" + hint]


def test_a_stiffness_no_device_renders(haptic):
    assert warnings(haptic("validate", FLAT_WALL, "--set", "objects.0.material.stiffness=500 N/mm")) == [
        "scenes/flat_wall.json: objects.0.material.stiffness: 500 N/mm is above 100 N/mm, stiffer than an impedance "
        "device renders (this device's critical stiffness 2 b_m/T is 1 N/mm)"]


def test_a_script_longer_than_the_scene(haptic):
    assert warnings(haptic("validate", fixture("long_script.json"))) == [
        "tests/engine/cli/fixtures/long_script.json: operator.script: segment 2 (release) and what follows start at "
        "5.25 s, after the scene's duration of 1 s: they never run (raise duration, or shorten the script)"]


def test_run_warns_before_it_runs(haptic):
    r = haptic("run", fixture("soft_wall.json"), "--fast", "--duration", "0.1 s")
    assert r.rc == 0, r.err
    assert len(r.lines()) == 3 and all(line.startswith("haptic: warning: ") for line in r.lines())


def test_the_projects_scenes_are_quiet(haptic):
    for scene in ("scenes/flat_wall.json", "scenes/cylinder.json", "scenes/four_walls.json", "scenes/two_hands.json",
                  "scenes/chai3d_sphere.json", "scenes/mesh_torus.json", "scenes/paper/flat_surface.json",
                  "scenes/paper/cylinder.json", "scenes/paper/four_walls.json"):
        r = haptic("validate", scene)
        assert r.rc == 0 and r.err == "", scene + ": " + r.err
