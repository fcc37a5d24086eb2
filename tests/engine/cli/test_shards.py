# Z-width and maps in slices (--shard I/N), as a cluster runs them: the
# slices merged are the unsplit run's JSON byte for byte, and a merge that
# cannot be right (a slice twice or missing, another scene or options, a bad
# shard) says so, naming the file.
import json

from conftest import FLAT_SURFACE

# Two profiles x two stabilizers = four (profile, stabilizer) pairs, each over two B.
ZWIDTH = ("zwidth", FLAT_SURFACE, "--devices", "phantom_premium_1_5,phantom_omni", "--stabilizers", "none,sfa",
          "--damping", "0,0.2 N*s/m", "--operators", "2", "--steps", "1", "--k-min", "1 N/mm", "--k-max",
          "10 N/mm", "--duration", "1 s", "--jobs", "1", "--no-progress")
# Two stabilizers x three y = six rows of two points.
MAP = ("map", FLAT_SURFACE, "--x", "operator.grip_damping=0.5:1:2 N*s/m", "--y",
       "objects.0.material.stiffness=1:5:3 N/mm", "--stabilizers", "none,sfa", "--duration", "0.5 s", "--jobs", "1",
       "--no-progress")


def run_ok(haptic, *args):
    r = haptic(*args)
    assert r.rc == 0, r.out + r.err
    return r


def slices(haptic, command, tmp_path, count):
    files = []
    for i in range(1, count + 1):
        out = tmp_path / f"{command[0]}_{i}.json"
        run_ok(haptic, *command, "--shard", f"{i}/{count}", "--json", out)
        files.append(out)
    return files


def refused(result, message):
    assert result.rc == 1, result.out + result.err
    assert result.lines() == ["haptic: error: " + message]


def merged_equals_unsplit(haptic, command, tmp_path, files, message):
    merged = tmp_path / "merged.json"
    r = run_ok(haptic, command[0], "merge", merged, *files)
    assert r.out == message.format(merged) + "\n"
    single = tmp_path / "single.json"
    run_ok(haptic, *command, "--json", single)
    assert merged.read_bytes() == single.read_bytes()
    return json.loads(merged.read_text())


def test_zwidth_slices_merge_into_the_unsplit_run(haptic, tmp_path):
    # Three slices of four pairs: uneven, so one slice holds two pairs.
    files = slices(haptic, ZWIDTH, tmp_path, 3)
    assert [len(json.loads(f.read_text())["cells"]) for f in files] == [4, 2, 2]  # pairs 0 and 3, 1, 2; both B
    merged = merged_equals_unsplit(haptic, ZWIDTH, tmp_path, files, "merged 8 cells from 3 slices into {}")
    assert "shard" not in merged["zwidth"]


def test_map_slices_merge_into_the_unsplit_map(haptic, tmp_path):
    files = slices(haptic, MAP, tmp_path, 4)
    first = json.loads(files[0].read_text())
    # Slice 1 of 4 holds rows 0 and 4: none at the lowest y, sfa at the middle one.
    assert [(p["stabilizer"], p["y"]) for p in first["points"]] == [("none", 1000.0)] * 2 + [("sfa", 3000.0)] * 2
    merged_equals_unsplit(haptic, MAP, tmp_path, files, "merged 12 points from 4 slices into {}")


def test_a_merge_that_cannot_be_right_names_the_file(haptic, tmp_path):
    a, b = slices(haptic, MAP, tmp_path, 2)
    out = tmp_path / "merged.json"
    refused(haptic("map", "merge", out, a, b, a),
            f"map merge: point 0 appears in more than one input ({a} and {a}); give each slice once")
    refused(haptic("map", "merge", out, a),
            "map merge: 6 of 12 points are missing (point 2, 3, 6, 7, 10, 11); give every slice")
    other = tmp_path / "other.json"
    run_ok(haptic, *MAP[:-5], "--duration", "0.4 s", "--jobs", "1", "--no-progress", "--shard", "2/2", "--json", other)
    refused(haptic("map", "merge", out, a, other),
            f"map merge: {other} comes from another map request than {a} (duration differs)")
    # Another stabilizer list: the first place the requests differ is named.
    zwidth_a = tmp_path / "z1.json"
    zwidth_b = tmp_path / "z2.json"
    run_ok(haptic, *ZWIDTH, "--shard", "1/2", "--json", zwidth_a)
    run_ok(haptic, *ZWIDTH[:4], "--stabilizers", "none,damping", *ZWIDTH[6:], "--shard", "2/2", "--json", zwidth_b)
    refused(haptic("zwidth", "merge", out, zwidth_a, zwidth_b),
            f"zwidth merge: {zwidth_b} comes from another Z-width request than {zwidth_a} (stabilizers.1 differs)")
    # A file of another kind given to a merge, and a slice whose shard was edited.
    refused(haptic("zwidth", "merge", out, a),
            f'zwidth merge: {a}: not the JSON of `haptic zwidth --json` (no "zwidth" or no "cells")')
    refused(haptic("bench", "merge", out, zwidth_a),
            f'bench merge: {zwidth_a}: not the JSON of `haptic bench --json` (no "bench" matrix or no "runs")')
    edited = tmp_path / "edited.json"
    doc = json.loads(a.read_text())
    doc["map"]["shard"] = "3/2"
    edited.write_text(json.dumps(doc))
    refused(haptic("map", "merge", out, edited, b),
            f'map merge: {edited}: its "shard" is "3/2", not "I/N" with 1 <= I <= N (a file of `--shard I/N`?)')
    assert not out.exists()


def test_a_bad_shard_is_refused_before_anything_runs(haptic):
    refused(haptic(*ZWIDTH, "--shard", "2of3"), '--shard: expected I/N (for example 2/8), found "2of3"')
    refused(haptic(*MAP, "--shard", "4/3"), "--shard 4/3: need 1 <= I <= N (slices are numbered from 1)")
    refused(haptic("zwidth", "--no-progress"), "zwidth: give a scene file (or `zwidth merge OUT IN...`)")
    refused(haptic("map", FLAT_SURFACE, "--x", "operator.grip_damping=0.5:1:2 N*s/m"),
            "map: --y is required: PATH=LO:HI[:N] with the unit")
