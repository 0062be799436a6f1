"""Smoke tests of the comparison and benchmark tools at tiny sizes, through
their shell wrappers as a user runs them: they run, and what they write holds
sane values (the real measurements are not tests)."""
import json
import os
import re
import subprocess

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def test_compare_writes_metrics_and_a_report(tmp_path):
    out = tmp_path / "cmp"
    p = subprocess.run(
        [os.path.join(ROOT, "tools", "compare.sh"),
         os.path.join(ROOT, "blend_scenes", "contact.blend"), str(out), "--scale", "8",
         "--methods", "HARD,SSM", "--shadow-map-size", "128", "--cycles-samples", "4",
         "--reference-samples", "16", "--eevee-samples", "1"],
        capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
    assert re.search(r"\[\d+/\d+\] SSM: [\d.]+ s", p.stdout)  # a progress line per render
    rows = json.loads((out / "metrics.json").read_text())
    by = {r["method"]: r for r in rows}
    assert {"HARD", "SSM", "Cycles 4"} <= set(by)
    for r in rows:
        for key in ("method", "samples", "seconds", "rmse", "psnr", "ssim", "vis_rmse", "vis_bias"):
            assert key in r
        assert r["seconds"] > 0 and r["rmse"] >= 0 and 0 < r["ssim"] <= 1 and 0 <= r["vis_rmse"] < 0.5
    assert by["SSM"]["vis_rmse"] < by["HARD"]["vis_rmse"]  # soft shadows are closer to Cycles
    page = (out / "report.html").read_text()
    for img in re.findall(r'src="([^"]+)"', page):
        assert (out / img).stat().st_size > 0, img
    assert "error_vs_time.png" in page and "<table>" in page


def test_bench_prints_ratio_tables_and_a_plot(tmp_path):
    plot = tmp_path / "bench.png"
    p = subprocess.run([os.path.join(ROOT, "tools", "bench.sh"), "--quick",
                        "--repeats", "1", "--methods", "HARD,SSM", "--plot", str(plot)],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
    for sweep in ("light size", "triangles", "resolution", "shadow map"):
        assert sweep in p.stdout
    ratios = [float(x) for x in re.findall(r"([\d.]+)x", p.stdout)]
    assert len(ratios) == 4 * 2 * 2 and all(r > 0 for r in ratios)
    assert plot.stat().st_size > 0


def test_bench_adaptive_prints_the_light_size_sweep_and_section5_work():
    p = subprocess.run([os.path.join(ROOT, "tools", "bench_adaptive.sh"), "--quick", "--only", "sweep"],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "per scene" not in p.stdout and "light split" not in p.stdout  # --only
    rows = {m: [float(x) for x in re.findall(r"([\d.]+)x", line)]
            for line in p.stdout.splitlines() for m in ("HARD", "SSM", "ADAPTIVE") if line.startswith(m)}
    assert set(rows) == {"HARD", "SSM", "ADAPTIVE"}
    assert all(len(r) == 2 and r[0] == 1.0 and r[1] > 0 for r in rows.values())
    work = re.findall(r"(\d+) penumbra, +(\d+) computed .* kernel +([\d.]+) texels", p.stdout)
    assert len(work) == 2
    for pen, done, kernel in work:
        assert 0 < int(done) <= int(pen) and float(kernel) > 0


def test_bench_adaptive_splits_the_ratio_to_hard_by_stage():
    p = subprocess.run([os.path.join(ROOT, "tools", "bench_adaptive.sh"), "--quick", "--only", "scenes"],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
    row = next(line for line in p.stdout.splitlines() if line.startswith("large_penumbra"))
    ratio = [float(x) for x in re.findall(r"([\d.]+)x", row)][3]  # frame A/HARD
    split = re.search(r"frame A/HARD by stage: 1 \+ (.*)", p.stdout).group(1)
    terms = dict((k, float(v)) for k, v in re.findall(r"([a-z_]+) (-?[\d.]+)", split))
    # Every stage's difference over HARD's frame, less the terms under 0.005
    # left out, adds up to the ratio; ADAPTIVE's extra time is mostly its
    # visibility stage.
    assert abs(1.0 + sum(terms.values()) - ratio) < 0.1, (ratio, terms)
    assert terms["visibility"] > 0.5 * (ratio - 1.0), terms


def test_backends_renders_random_scenes_on_both_backends():
    # Four random scenes (a sun, a point light with a radius, an ellipse and
    # a disk; HARD and ADAPTIVE): each agrees between the backends and
    # between thread counts, and a scene's seed renders it again.
    cmd = [os.path.join(ROOT, "tools", "backends.sh"), "--first", "2", "--count", "4"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
    rows = [line for line in p.stdout.splitlines() if re.match(r" *\d+ [A-Z]", line)]
    assert [int(r.split()[0]) for r in rows] == [2, 3, 4, 5]
    assert all(" ok" in r for r in rows), p.stdout
    assert "0 of 4 scenes flagged" in p.stdout
    again = subprocess.run(cmd[:1] + ["--first", "3", "--count", "1"], capture_output=True, text=True, timeout=600)
    assert again.returncode == 0 and rows[1].split("}")[0] in again.stdout  # the same method, map and light


def test_backends_agree_where_occluders_lie_behind_the_receivers_plane():
    # Point and spot lights with a radius back-project onto the disk facing
    # each receiver: in these scenes samples closer to the map than the
    # receiver lie behind its plane parallel to that disk, where a plain
    # back-projection lifts them through the receiver by an unbounded
    # factor (float and double then differed by up to 0.67). Bounded lifts
    # agree within the backends' 1e-4.
    p = subprocess.run([os.path.join(ROOT, "tools", "backends.sh"), "--seeds", "153,363,141"],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
    rows = [line for line in p.stdout.splitlines() if re.match(r" *\d+ [A-Z]", line)]
    assert [int(r.split()[0]) for r in rows] == [153, 363, 141]
    assert all("'radius'" in r and " ok" in r for r in rows), p.stdout
    assert "0 of 3 scenes flagged" in p.stdout
    bad = subprocess.run([os.path.join(ROOT, "tools", "backends.sh"), "--seeds", "1,x"], capture_output=True, text=True)
    assert bad.returncode == 2 and "whole numbers" in bad.stderr


def test_stability_measures_a_pan_and_a_light_move(tmp_path):
    out = tmp_path / "stab"
    p = subprocess.run([os.path.join(ROOT, "tools", "stability.sh"), "contact", str(out),
                        "--frames", "3", "--resolution", "48", "--engines", "ADAPTIVE,ADAPTIVE_ALL,HARD,C16"],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
    m = json.loads((out / "metrics.json").read_text())
    assert m["frames"] == 3 and m["command"].startswith("tools/stability.sh")
    for mode, count in (("pan", "pairs"), ("light", "triples")):
        for label in ("ADAPTIVE", "HARD", "C16"):
            r = m[mode][label]
            assert r[count] == (2 if mode == "pan" else 1)
            assert 0.0 <= r["mean"] < 0.5 and 0.0 <= r["p99"] <= 1.0
    # A one-pixel pan moves no receiver's hard shadow; Cycles' 16 samples
    # change from frame to frame.
    assert m["pan"]["HARD"]["max"] < 1e-6 and m["pan"]["ADAPTIVE"]["mean"] <= m["pan"]["ADAPTIVE"]["max"]
    assert m["pan"]["C16"]["mean"] > m["pan"]["ADAPTIVE"]["mean"]
    assert 0.0 < m["pan"]["ADAPTIVE"]["computed_share"] <= 1.0
    # ADAPTIVE_ALL computes every penumbra pixel: the same pass, 5.2 off.
    assert m["pan"]["ADAPTIVE_ALL"]["pairs"] == 2 and "computed_share" not in m["pan"]["ADAPTIVE_ALL"]
    # The orbit's errors against REFERENCE: REFERENCE's own is 0, so it has
    # no row; the others' change measures how their error moves.
    assert "REFERENCE" not in m["orbit_error"]
    for label in ("ADAPTIVE", "HARD", "C16"):
        r = m["orbit_error"][label]
        assert r["pairs"] == 2 and r["compared"] > 0 and 0.0 <= r["mean"] <= r["max"] <= 1.0
    assert (out / "stability.png").stat().st_size > 0 and (out / "worst_pair.png").stat().st_size > 0
    # Where the reading resolves REFERENCE: a subset of the orbit's receivers.
    for label in ("ADAPTIVE", "HARD", "C16"):
        r, whole = m["orbit_resolved"][label], m["orbit"][label]
        assert 0 < r["compared"] <= whole["compared"] and 0.0 < r["compared_share"] <= 1.0
        assert r["max"] <= whole["max"] + 1e-9
    assert "REFERENCE" not in m["orbit_resolved"]
    # REFERENCE's own change under the orbit is the measure's error, the
    # floor of every engine's row.
    floor = m["orbit"]["REFERENCE"]
    assert floor["pairs"] == 2 and 0.0 <= floor["mean"] <= floor["max"] <= 1.0


def _stability_module():
    import importlib
    import sys
    for path in (os.path.join(ROOT, "tools"), os.path.join(ROOT, "tools", "lib")):
        if path not in sys.path:
            sys.path.insert(0, path)
    return importlib.import_module("stability")


def test_orbit_resolved_receivers_leave_out_where_reference_moves():
    """A still camera: the reading is exact, so REFERENCE's change is its
    own, and the receivers where it changes are left out of the measure."""
    import numpy as np
    s = _stability_module()
    h, w = 6, 8
    proj = np.array([[1.0, 0, 0, 0], [0, 1.0, 0, 0], [0, 0, -1.0, -0.2], [0, 0, -1.0, 0]])
    cameras = [{"projection": proj.tolist(), "world": np.eye(4).tolist()}] * 2
    depths = [np.full((h, w), 5.0)] * 2
    seen = np.ones((h, w), bool)
    ref = [(np.full((h, w), 0.5), seen), (np.full((h, w), 0.5), seen)]
    ref[1][0][2, 3] = 0.6  # the measure's error at one receiver
    engine = [(np.full((h, w), 0.4), seen), (np.full((h, w), 0.4), seen)]
    engine[1][0][2, 3] = 0.5
    engine[1][0][4, 5] = 0.41
    readings = s.orbit_readings(depths, cameras)
    resolved = s.resolved_receivers(s.orbit_changes(ref, depths, readings), s.RESOLVED)
    assert not resolved[0][2, 3] and resolved[0][4, 5]
    changes = s.orbit_changes(engine, depths, readings)
    everywhere = s.orbit_metrics(changes)
    kept = s.orbit_metrics(changes, resolved)
    assert abs(everywhere["max"] - 0.1) < 1e-9 and abs(kept["max"] - 0.01) < 1e-9
    assert kept["compared"] == everywhere["compared"] - 1
    assert abs(kept["compared_share"] - kept["compared"] / everywhere["compared"]) < 1e-12


def test_bench_device_scaling_prints_each_scene_with_the_cores_it_had(tmp_path):
    p = subprocess.run(
        [os.path.join(ROOT, "tools", "bench_device.sh"), "--scaling", "--scenes", "contact", "--resolution", "64",
         "--out", str(tmp_path / "bd")],
        capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
    row = next(line for line in p.stdout.splitlines() if line.startswith("contact"))
    ratios = [float(v.rstrip("x")) for v in row.split()[1:]]
    assert len(ratios) == 8, row  # native, frame, F12, rest, GL 1, GL 2, bound, cores
    assert all(r > 0.2 for r in ratios[:4]), row  # 1 thread over 2: no frame took five times longer on two
    assert 0.3 < ratios[7] <= 2.6, row  # what two processes of a loop got, out of 2
