# The engine from Python: run() against `haptic run --record`, the Python
# plain spring against the C++ one, tick() in an application's own loop,
# swaps and material changes through the servo channel, the real-time refusal.
import csv
import subprocess
import threading

import numpy as np
import pytest

import haptic
from conftest import FLAT_SURFACE, FLAT_WALL


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header, values = rows[0], np.array([[float(v) for v in row] for row in rows[1:]])
    return {name: values[:, i] for i, name in enumerate(header)}


def same_bits(a, b):
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    both_nan = np.isnan(a) & np.isnan(b)
    return a.shape == b.shape and bool(np.all((a.view(np.uint64) == b.view(np.uint64)) | both_nan))


@pytest.mark.parametrize("scene_file, extra", [(FLAT_WALL, []), (FLAT_SURFACE, ["--stabilizer", "sfa"])])
def test_run_equals_cli_record_to_the_last_bit(cli, tmp_path, scene_file, extra):
    out = tmp_path / "cli.csv"
    subprocess.run([cli, "run", scene_file, "--fast", "--record", str(out), "--duration", "3 s"] + extra,
                   check=True, capture_output=True)
    expected = read_csv(out)
    engine = haptic.Engine.from_scene(haptic.load_scene(scene_file),
                                      stabilizer=extra[1] if extra else None)
    log = engine.run(3.0, fast=True)
    assert list(log) == list(expected)
    assert all(isinstance(v, np.ndarray) and v.dtype == np.float64 for v in log.values())
    assert len(log["time_s"]) == 3000
    for name in expected:
        assert same_bits(log[name], expected[name]), name
    assert np.max(log["penetration_m"]) > 0  # the scene touches the wall: forces were compared
    assert engine.report["ticks"] == 3000 and engine.report["stop_reason"] == ""


def test_python_spring_gives_the_cpp_forces():
    scene = haptic.load_scene(FLAT_SURFACE, set={"objects.0.material.stiffness": "3 N/mm"})
    cpp = haptic.Engine.from_scene(scene, stabilizer="none").run(4.0)
    py = haptic.Engine.from_scene(scene, stabilizer="py_spring").run(4.0)
    assert np.max(cpp["penetration_m"]) > 1e-4
    for axis in "xyz":
        for name in (f"f{axis}_cmd_N", f"f{axis}_N"):
            assert np.max(np.abs(py[name] - cpp[name])) <= 1e-12, name
    assert np.max(np.abs(py["stabilizer.force_N"] - cpp["stabilizer.force_N"])) <= 1e-12
    assert np.array_equal(py["contact"], cpp["contact"])


def test_tick_loop_matches_run_and_channel_applies_a_swap():
    scene = haptic.load_scene(FLAT_WALL)
    reference = haptic.Engine.from_scene(scene).run(1.0)
    engine = haptic.Engine.from_scene(scene)
    rows = []
    for _ in range(1000):
        assert engine.tick()
        rows.append(engine.record_row())
    rows = np.array(rows)
    for i, name in enumerate(engine.columns):
        assert same_bits(rows[:, i], reference[name]), name
    assert engine.last["time_s"] == pytest.approx(reference["time_s"][-1])
    # A swap through the channel lands at the next tick boundary.
    engine.swap_stabilizer("py_spring")
    assert engine.tick()
    engine.stop()


def test_material_change_goes_through_the_channel():
    scene = haptic.load_scene(FLAT_WALL)
    soft = haptic.Engine.from_scene(scene)
    stiff = haptic.Engine.from_scene(scene)
    stiff.set_material("floor", stiffness=4000.0)  # from 800 N/m
    a = [soft.tick() and soft.last["applied_force"][1] for _ in range(1500)]
    b = [stiff.tick() and stiff.last["applied_force"][1] for _ in range(1500)]
    assert max(b) > max(a) * 1.5  # the stiffer wall pushed harder
    with pytest.raises(IndexError):
        stiff.set_material(7, stiffness=1.0)


def test_python_exception_stops_the_engine_with_its_message():
    class Broken(haptic.Stabilizer):
        def compute(self, tick):
            if tick.contacts:
                raise ValueError("no force today")
            return (0.0, 0.0, 0.0)
    haptic.register_stabilizer("py_broken", Broken)
    engine = haptic.Engine.from_scene(haptic.load_scene(FLAT_WALL), stabilizer="py_broken")
    log = engine.run(2.0)
    assert "no force today" in engine.fault and "py_broken" in engine.fault
    assert engine.report["stop_reason"] == engine.fault
    assert len(log["time_s"]) < 2000
    assert log["fy_N"][-1] == 0.0


def test_realtime_loop_refuses_a_python_stabilizer():
    engine = haptic.Engine.from_scene(haptic.load_scene(FLAT_WALL), stabilizer="py_spring")
    with pytest.raises(haptic.Error, match="real-time servo loop cannot run a Python stabilizer"):
        engine.run(0.1, fast=False)


def test_realtime_run_releases_the_gil():
    engine = haptic.Engine.from_scene(haptic.load_scene(FLAT_WALL))
    counted = []
    done = threading.Event()

    def count():  # a Python thread that can only make progress while the loop has let go of the GIL
        n = 0
        while not done.is_set():
            n += 1
        counted.append(n)

    t = threading.Thread(target=count)
    t.start()
    log = engine.run(0.3, fast=False)
    done.set()
    t.join()
    assert len(log["time_s"]) == 300
    assert counted[0] > 1000
    assert engine.report["realtime"] is True
