"""One render of the open scene for tools/compare.py, timed inside Blender:

    blender -b SCENE.blend --python tools/render_one.py -- --engine CYCLES|EEVEE|ADAPTIVE_SSM \\
        --out OUT.exr [--samples N] [--method M] [--no-shadows] [--scale PERCENT] \\
        [--shadow-map-size N] [--light-samples N] [--device AUTO|GPU|CPU] [--resolution W H] [--warm]
        [--threads N] [--repeats N]

Writes OUT.exr (multilayer for ADAPTIVE_SSM: Combined and Visibility) and
OUT.json with the render's wall seconds (Blender's start-up excluded) and,
for this engine, its stats. --warm renders once before the timed render
(shader compilation, uploads and scene sync excluded from the time);
--repeats N times N renders and records the median (this engine's
frame_seconds and render_seconds too), each one's time in seconds_each.
"""
import argparse
import json
import os
import statistics
import sys
import time

import bpy

from assm_tools import render_setup

ap = argparse.ArgumentParser()
ap.add_argument("--engine", required=True, choices=["CYCLES", "EEVEE", "ADAPTIVE_SSM"])
ap.add_argument("--out", required=True)
ap.add_argument("--samples", type=int, default=64)
ap.add_argument("--method", default="SSM")
ap.add_argument("--no-shadows", action="store_true")
ap.add_argument("--scale", type=int)
ap.add_argument("--shadow-map-size", type=int)
ap.add_argument("--light-samples", type=int)
ap.add_argument("--device", choices=["AUTO", "GPU", "CPU"])
ap.add_argument("--resolution", type=int, nargs=2)
ap.add_argument("--warm", action="store_true")
ap.add_argument("--repeats", type=int, default=1, help="timed renders; the record holds their median")
ap.add_argument("--threads", type=int, help="Blender's render threads (Performance > Threads, fixed)")
a = ap.parse_args(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [])

sc = bpy.context.scene
render_setup.common(sc, resolution=a.resolution, scale=a.scale)
stats_path = a.out + ".stats.json"
if a.engine == "CYCLES":
    render_setup.cycles(sc, a.samples, no_shadows=a.no_shadows)
elif a.engine == "EEVEE":
    render_setup.eevee(sc, a.samples)
else:
    sc.render.engine = "ADAPTIVE_SSM"
    s = sc.adaptive_ssm
    s.method = a.method
    if a.shadow_map_size:
        s.shadow_map_size = a.shadow_map_size
    if a.light_samples:
        s.light_samples = a.light_samples
    if a.device:
        s.device = a.device
    s.stats_path = stats_path
render_setup.exr_output(sc, a.out, multilayer=a.engine == "ADAPTIVE_SSM")
if a.threads:
    sc.render.threads_mode = "FIXED"
    sc.render.threads = a.threads
if a.warm:
    bpy.ops.render.render(write_still=False)
seconds, stats = [], []
for _ in range(max(1, a.repeats)):
    start = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    seconds.append(time.perf_counter() - start)
    if a.engine == "ADAPTIVE_SSM" and os.path.exists(stats_path):
        stats.append(json.load(open(stats_path)))
if not os.path.exists(a.out):
    sys.exit(f"{a.engine} wrote no image")
record = {"engine": a.engine, "seconds": statistics.median(seconds), "seconds_each": seconds, "samples": a.samples}
if stats:
    record["stats"] = dict(stats[-1], **{k: statistics.median(s[k] for s in stats)
                                         for k in ("frame_seconds", "render_seconds")})
json.dump(record, open(a.out + ".json", "w"), indent=2)
