"""Section 5's speed-ups (a benchmark, not a test), measured in one run:

    tools/bench_adaptive.sh [--resolution 320] [--shadow-map-size 1024] [--repeats 2] [--quick]
                            [--only scenes|sweep|split] [--sweep-resolution W] [--sweep-shadow-map-size N]
                            [--budget SECONDS] [--scenes a,b]

Runs inside Blender (tools/blender -b) so that the bundled .blend scenes go
through the addon's own export. For each bundled scene it prints the
shadow-visibility time (discontinuity + selection + visibility + pull-push
stages, wall time up to glFinish) and the whole-frame time of ADAPTIVE against
SSM and HARD, with each of section 5's strategies alone as well; then the
frame time against the light size over a 16-fold range (the default scene's
light scaled 0.25x to 4x) relative to each method's smallest light, with
one shadow map per light (light_split 1, as in the paper's section 5), with
ADAPTIVE's computed pixels and its kernel width at the HSM level it reads,
which section 5 keeps bounded; last the automatic light split of section 8
against one map per light. All ratios come from the same process and the
same context.

Section 5 pays off where kernels exceed tk and penumbrae span more than
s_min pixels: the sweep can run at a larger image and map
(--sweep-resolution, --sweep-shadow-map-size) than the per-scene table. A
method skips the larger lights once its next frame, predicted from its last
growth, would take longer than --budget seconds (its cost only grows).
"""
import argparse
import os
import statistics
import sys
import time

import bpy
import numpy as np

sys.stdout.reconfigure(line_buffering=True)

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SCENES = os.path.join(ROOT, "blend_scenes")

from adaptive_ssm import export, session  # noqa: E402

# One shadow map per light, as in the paper's section 5 and 7 (light_split 1);
# the split of section 8 is measured on its own at the end.
VARIANTS = {
    "HARD": dict(method="HARD"),
    "SSM": dict(method="SSM", light_split=1),
    "ADAPTIVE": dict(method="ADAPTIVE", light_split=1),
    "5.1 only": dict(method="ADAPTIVE", screen_adaptive=False, light_split=1),
    "5.2 only": dict(method="ADAPTIVE", light_adaptive=False, light_split=1),
}
SHADOW_STAGES = ("discontinuity", "selection", "visibility", "pull_push")


def render_times(ctx, scene, camera, kw):
    """One frame: its wall seconds, its shadow stages' and each stage's
    (stage_times, ms)."""
    t0 = time.perf_counter()
    result = ctx.render(scene, camera, stage_times=True, **kw)
    frame = time.perf_counter() - t0
    stage = result["stats"]["stage_ms"]
    return frame, sum(stage.get(k, 0.0) for k in SHADOW_STAGES) / 1e3, stage


def measure_rounds(ctx, jobs, repeats, warm_up=True):
    """Median (frame, shadow, {stage: seconds}) of each job, a dict key ->
    (scene, camera, kw). Each job renders once to warm up (shader compilation,
    uploads) unless warm_up is False (the caller has rendered them); then
    `repeats` rounds render every job once, in an order reversed from round
    to round, so that this machine's drift over the run (20% over minutes)
    falls on every job alike instead of on the last ones."""
    for scene, camera, kw in jobs.values() if warm_up else ():
        ctx.render(scene, camera, **kw)
    times = {key: [] for key in jobs}
    order = list(jobs)
    for r in range(repeats):
        for key in (order if r % 2 == 0 else order[::-1]):
            times[key].append(render_times(ctx, *jobs[key]))

    def stages(t):
        names = set().union(*(st for _, _, st in t))
        return {k: statistics.median(st.get(k, 0.0) for _, _, st in t) / 1e3 for k in names}
    return {key: (statistics.median(f for f, _, _ in t), statistics.median(s for _, s, _ in t), stages(t))
            for key, t in times.items()}


def ratio_by_stage(a, b):
    """a's frame over b's as 1 plus each stage's difference over b's frame
    (the time outside every stage as "other"): where a's extra time goes."""
    other = (a[0] - sum(a[2].values())) - (b[0] - sum(b[2].values()))
    terms = {k: (a[2].get(k, 0.0) - b[2].get(k, 0.0)) / b[0] for k in sorted(set(a[2]) | set(b[2]))}
    terms["other"] = other / b[0]
    return "1 + " + " + ".join(f"{k} {v:.2f}" for k, v in sorted(terms.items(), key=lambda kv: -abs(kv[1]))
                               if abs(v) >= 0.005)


def section5_work(debug):
    """Penumbra pixels, computed ones and the mean kernel width (texels) at
    the HSM level read, floor(lambda), over the computed pixels."""
    pen = debug[..., 0] == 2
    done = pen & (debug[..., 3] > 0)
    level_kernel = debug[..., 2] / 2.0 ** np.floor(debug[..., 1])
    return int(pen.sum()), int(done.sum()), float(level_kernel[done].mean()) if done.any() else 0.0


def exported(name, width, height, light_scale=1.0, warm_size=None):
    """The scene and its camera at width x height; with warm_size, also the
    same camera at that (small) size for the warm-up render."""
    bpy.ops.wm.open_mainfile(filepath=os.path.join(SCENES, name + ".blend"))
    for light in bpy.data.lights:
        if light.type == "AREA":
            light.size *= light_scale
            light.size_y *= light_scale
    depsgraph = bpy.context.evaluated_depsgraph_get()
    native = session.native_module()
    scene, _, _ = export.export_scene(native, depsgraph)
    camera = export.export_camera(native, depsgraph, width, height)
    if warm_size:
        return scene, camera, export.export_camera(native, depsgraph, *warm_size)
    return scene, camera


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--resolution", type=int, default=320, help="image width (height 3/4 of it)")
    ap.add_argument("--shadow-map-size", type=int, default=1024)
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--quick", action="store_true", help="tiny sizes, one scene (the smoke test)")
    ap.add_argument("--only", choices=("scenes", "sweep", "split"), help="run one part (default: all three)")
    ap.add_argument("--scenes", help="the per-scene table's scenes, comma separated (default: every bundled one)")
    ap.add_argument("--sweep-resolution", type=int, help="image width of the light-size sweep (default --resolution)")
    ap.add_argument("--sweep-shadow-map-size", type=int, help="shadow maps of the sweep (default --shadow-map-size)")
    ap.add_argument("--budget", type=float, default=60.0,
                    help="seconds: the sweep skips a method's larger lights once its next frame, predicted "
                         "from the last growth, would take longer")
    a = ap.parse_args(argv)
    if a.quick:
        a.resolution, a.shadow_map_size, a.repeats = 64, 256, 1
        a.sweep_resolution = a.sweep_shadow_map_size = None
    w, h = a.resolution, a.resolution * 3 // 4
    ctx = session.native_module().Context()
    gpu = gpu_device(ctx)
    print(f"device: {ctx.gl_renderer} ({'GPU' if gpu else 'CPU rasteriser: ratios only'}); median of {a.repeats} "
          "rounds, each rendering every variant of a table once")

    if a.only in (None, "scenes"):
        per_scene(ctx, a, w, h, gpu)
    if a.only in (None, "sweep"):
        light_size_sweep(ctx, a)
    if a.only in (None, "split"):
        light_split(ctx, a, w, h)
    ctx.close()


def per_scene(ctx, a, w, h, gpu):
    names = ["large_penumbra"] if a.quick else sorted(f[:-6] for f in os.listdir(SCENES) if f.endswith(".blend"))
    if a.scenes:
        names = [n for n in a.scenes.split(",") if n in names]
    print(f"\nper scene ({w}x{h}, shadow maps {a.shadow_map_size}^2): shadow-visibility time and whole-frame "
          "time, ratios")
    cols = ["vis A/SSM", "vis A/HARD", "frame A/SSM", "frame A/HARD", "frame 5.1/SSM", "frame 5.2/SSM"]
    print(f"{'scene':16s}" + "".join(f"{c:>15s}" for c in cols))
    for name in names:
        scene, camera = exported(name, w, h)
        t = measure_rounds(ctx, {v: (scene, camera, dict(kw, shadow_map_size=a.shadow_map_size))
                                 for v, kw in VARIANTS.items()}, a.repeats)
        cells = [t["ADAPTIVE"][1] / t["SSM"][1], t["ADAPTIVE"][1] / t["HARD"][1],
                 t["ADAPTIVE"][0] / t["SSM"][0], t["ADAPTIVE"][0] / t["HARD"][0],
                 t["5.1 only"][0] / t["SSM"][0], t["5.2 only"][0] / t["SSM"][0]]
        print(f"{name:16s}" + "".join(f"{c:14.2f}x" for c in cells))
        print(f"{'':16s}frame A/HARD by stage: {ratio_by_stage(t['ADAPTIVE'], t['HARD'])}")
        if gpu:
            print(f"{'':16s}" + "".join(f"{v}: {1e3 * f:.2f} ms  " for v, (f, _, _) in t.items()))


def light_size_sweep(ctx, a):
    """Frame time against the light size (16-fold) on the default scene."""
    w = a.sweep_resolution or a.resolution
    h = w * 3 // 4
    size = a.sweep_shadow_map_size or a.shadow_map_size
    scales = (0.25, 1.0) if a.quick else (0.25, 0.5, 1.0, 2.0, 4.0)
    name = "large_penumbra" if a.quick else "default"
    print(f"\nlight size ({name} scene, {w}x{h}, shadow maps {size}^2, tk {engine_default('kernel_threshold')}, "
          f"s_min {engine_default('s_min')}): frame time / the same method's at the smallest light")
    # A first pass, one frame each from the smallest light up, decides which
    # frames fit the budget (the next predicted from the last growth: over
    # it, this light and the larger ones are skipped, as they only grow) and
    # counts ADAPTIVE's work; then the timed rounds alternate every light and
    # method (measure_rounds), without the debug output.
    methods = ("HARD", "SSM", "ADAPTIVE")
    first = {m: [] for m in methods}
    jobs, work = {}, []
    for s in scales:
        scene, camera, warm = exported(name, w, h, s, warm_size=(32, 24))
        for m, ts in first.items():
            growth = ts[-1] / ts[-2] if len(ts) > 1 and ts[-1] is not None else 1.0
            if ts and (ts[-1] is None or ts[-1] * max(growth, 1.0) > a.budget):
                ts.append(None)
                continue
            kw = dict(VARIANTS[m], shadow_map_size=size)
            ctx.render(scene, warm, **kw)
            t0 = time.perf_counter()
            result = ctx.render(scene, camera, debug=m == "ADAPTIVE", **kw)
            ts.append(time.perf_counter() - t0)
            if m == "ADAPTIVE":
                work.append(section5_work(result["debug"]))
            jobs[(m, s)] = (scene, camera, kw)
    t = measure_rounds(ctx, jobs, a.repeats, warm_up=False)
    rows = {m: [t[(m, s)][0] if (m, s) in t else None for s in scales] for m in methods}
    print(f"{'method':10s}" + "".join(f"{str(s) + 'x':>10s}" for s in scales))
    for m, ts in rows.items():
        print(f"{m:10s}" + "".join(f"{t / ts[0]:9.2f}x" if t is not None else f"{'> budget':>10s}" for t in ts))
    print(f"{'':10s}ADAPTIVE's work: penumbra pixels, computed (section 5.2), kernel width at the level read (5.1)")
    for s, (pen, done, kernel) in zip(scales, work):
        print(f"{'':10s}{str(s) + 'x':>6s}: {pen:7d} penumbra, {done:7d} computed ({done / max(pen, 1):4.0%}), "
              f"kernel {kernel:5.1f} texels")
    if gpu_device(ctx):
        print(f"{'':10s}" + "  ".join(f"{m}: " + ", ".join(f"{1e3 * t:.1f}" if t else "-" for t in ts) + " ms"
                                    for m, ts in rows.items()))


def light_split(ctx, a, w, h):
    """Section 8's light split (the default, automatic): frame time against
    one map per light for the same method, on the large-penumbra scene."""
    scene, camera = exported("large_penumbra", w, h)
    print(f"\nlight split (large_penumbra, {w}x{h}, shadow maps {a.shadow_map_size}^2): frame time with the "
          "automatic split / with one map per light")
    t = measure_rounds(ctx, {(m, split): (scene, camera, dict(method=m, light_split=split,
                                                               shadow_map_size=a.shadow_map_size))
                             for m in ("SSM", "ADAPTIVE") for split in (1, 0)}, a.repeats)
    for m in ("SSM", "ADAPTIVE"):
        print(f"{m:10s}{t[(m, 0)][0] / t[(m, 1)][0]:9.2f}x")


def gpu_device(ctx):
    return "llvmpipe" not in ctx.gl_renderer.lower()


def engine_default(prop):
    return bpy.types.Scene.bl_rna.properties["adaptive_ssm"].fixed_type.properties[prop].default


main()
