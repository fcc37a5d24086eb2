# Plots that are quick and say what they show: PNG by default, SVG on request
# and small, titles with K in N/mm and each verdict, axes in the user's units,
# Z-width bars that mark a censored search as a bound.
import math

from conftest import FLAT_SURFACE


def test_png_by_default_svg_on_request_each_under_500_kB(haptic, tmp_path):
    png = tmp_path / "png"
    r = haptic("bench", FLAT_SURFACE, "--stiffness", "5 N/mm", "--stabilizers", "none,sfa", "--set", "duration=2 s",
               "--no-progress", "--plots", png)
    assert r.rc == 0, r.err
    assert sorted(p.name for p in png.iterdir() if p.is_file()) == [
        "flat_surface_5Nmm_loops.png", "flat_surface_5Nmm_time.png"]
    # Every stabilizer of the paper scene, 10 s each: the largest figure the paper command draws.
    svg = tmp_path / "svg"
    r = haptic("bench", FLAT_SURFACE, "--stiffness", "5 N/mm", "--no-progress", "--plots", svg, "--plot-format", "svg")
    assert r.rc == 0, r.err
    figures = sorted(p for p in svg.iterdir() if p.is_file())
    assert [p.name for p in figures] == ["flat_surface_5Nmm_loops.svg", "flat_surface_5Nmm_time.svg"]
    for figure in figures:
        assert figure.stat().st_size < 500_000, f"{figure.name}: {figure.stat().st_size} bytes"


def test_titles_give_k_in_n_per_mm_and_each_verdict(haptic, tmp_path):
    r = haptic("bench", FLAT_SURFACE, "--stiffness", "5 N/mm", "--stabilizers", "none,sfa", "--set", "duration=4 s",
               "--no-progress", "--plots", tmp_path)
    assert r.rc == 0, r.err
    script = (tmp_path / "data" / "flat_surface_5Nmm_png.gp").read_text()
    assert "title 'flat_surface, K = 5 N/mm, on PHANToM Premium 1.5 (dashed: K)'" in script
    assert "set title 'none: NO bouncing'" in script and "set title 'sfa: stable'" in script
    assert "set ylabel 'k_d [N/mm]'" in script and "set ylabel 'penetration e [mm]'" in script


def test_map_axes_in_the_units_they_were_written_in(haptic, tmp_path):
    r = haptic("map", FLAT_SURFACE, "--x", "operator.grip_damping=0.5:1:2 N*s/m", "--y",
               "objects.0.material.stiffness=1:2:2 N/mm", "--stabilizers", "none", "--duration", "0.5 s",
               "--no-progress", "--plots", tmp_path)
    assert r.rc == 0, r.err
    assert r.out.startswith("none (x: operator.grip_damping [N*s/m], y: objects.0.material.stiffness [N/mm];")
    assert "           2  " in r.out and "x from 0.5 to 1" in r.out
    script = (tmp_path / "data" / "map_none_png.gp").read_text()
    assert "set ylabel 'objects.0.material.stiffness [N/mm]'" in script
    assert "set ytics ('1' 0, '2' 1)" in script and "set xtics ('0.5' 0, '1' 1)" in script
    assert (tmp_path / "map_none.png").is_file()


def test_zwidth_bars_mark_a_censored_search(haptic, tmp_path):
    # sfa is stable at the top of the search (K_max is a bound, >= 10 N/mm); none is bracketed.
    r = haptic("zwidth", FLAT_SURFACE, "--stabilizers", "sfa,none", "--operators", "2", "--steps", "1",
               "--k-max", "10 N/mm", "--duration", "2 s", "--no-progress", "--plots", tmp_path)
    assert r.rc == 0, r.err
    rows = {}
    block = None
    for line in (tmp_path / "data" / "zwidth_PHANToM_Premium_1_5.dat").read_text().split("\n"):
        if line.startswith("# ") and "N/mm" not in line:
            block = line[2:]
        elif line and not line.startswith("#"):
            rows[block] = [float(v) for v in line.split()]
    sfa, none = rows["sfa"], rows["none"]
    # B K_max K_max_censored K_unstable below_bottom felt felt_q1 felt_q3 bound
    assert math.isnan(sfa[1]) and sfa[2] == 10 and math.isnan(sfa[3])
    assert none[1] > 0 and math.isnan(none[2]) and none[3] > none[1]
    assert sfa[5] > 0  # the stiffness the hands felt at K_max, drawn beside it
    script = (tmp_path / "data" / "zwidth_PHANToM_Premium_1_5_png.gp").read_text()
    assert "set key outside bottom center horizontal" in script
    assert "title 'stable at the search top: K_max >= this'" in script and "sprintf('>= %g', $3)" in script
    assert "title 'felt k_d at K_max (median, IQR)'" in script
    assert (tmp_path / "zwidth_PHANToM_Premium_1_5.png").is_file()


def test_zwidth_over_damping_marks_both_censored_ends(haptic, tmp_path):
    # none is unstable at 20 N/mm already (K_max < the search bottom); sfa is stable at 50 N/mm (>= the top).
    r = haptic("zwidth", FLAT_SURFACE, "--stabilizers", "none, sfa", "--damping", "0,0.2 N*s/m", "--operators", "2",
               "--steps", "1", "--k-min", "20 N/mm", "--k-max", "50 N/mm", "--duration", "2 s", "--no-progress",
               "--plots", tmp_path)
    assert r.rc == 0, r.err
    blocks, block = {}, None
    for line in (tmp_path / "data" / "zwidth_PHANToM_Premium_1_5.dat").read_text().split("\n"):
        if line.startswith("# ") and "N/mm" not in line:
            block = line[2:]
        elif line and not line.startswith("#"):
            blocks.setdefault(block, []).append([float(v) for v in line.split()])
    assert [row[4] for row in blocks["none"]] == [20, 20] and all(math.isnan(row[1]) for row in blocks["none"])
    assert [row[2] for row in blocks["sfa"]] == [50, 50]
    script = (tmp_path / "data" / "zwidth_PHANToM_Premium_1_5_png.gp").read_text()
    assert "using 1:5 with points pt 11 ps 2 lt 1 title 'none: < (search bottom)'" in script
    assert "using 1:3 with points pt 9 ps 2 lt 2 title 'sfa: >= (search top)'" in script
    # The key beside the plot, not under it where the x label is.
    assert "set key outside right top vertical" in script and "set key outside bottom" not in script


def test_claim_maps_in_mm_and_mm_per_s(haptic, tmp_path):
    r = haptic("claims", "search", "tests/fixtures/scenes/claims/search.json", "--no-progress", "--maps", tmp_path)
    assert r.rc == 0, r.err
    scripts = sorted(tmp_path.glob("*.gp"))
    assert scripts
    text = scripts[0].read_text()
    assert "landing speed [mm/s]" in text and "[m/s]" not in text
    column = 0 if "set xlabel 'landing speed" in text else 1
    speeds = [float(line.split()[column]) for line in scripts[0].with_suffix(".dat").read_text().split("\n")[1:] if line]
    assert speeds and min(speeds) >= 20 and max(speeds) <= 300  # the fixture's 20-300 mm/s, drawn in mm/s
