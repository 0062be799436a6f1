"""The CPU and GPU backends against Cycles (a benchmark, not a test):

    tools/bench_device.sh [--resolution 512] [--scenes a,b,...] [--method ADAPTIVE]
                          [--cycles-samples 16,64] [--reference-samples 256] [--gpu-budget 120]
                          [--out out/bench_device]

Renders every bundled scene at RESOLUTION^2 with the engine's default
settings (2048^2 maps, automatic light split) on each backend and with
Cycles (direct light only, tools/lib/assm_tools/render_setup.py) at a few sample counts,
warm (shader compilation and scene sync excluded), each in its own Blender
process: this engine's time is the median of 3 renders, Cycles' one
render. Visibility RMSE is measured against a Cycles reference at
--reference-samples of the same image (the ratio of its render with and
without shadows; cached in out/cache/bench_device), over the pixels the
light reaches and away from geometric edges (tools/lib/assm_tools/imaging.py). A GPU
backend frame that runs past --gpu-budget seconds is stopped and reported
as over budget. Prints the table with frame times as ratios to Cycles at
the first sample count, and writes OUT/metrics.json.
"""
import argparse
import json
import os
import sys

import numpy as np

from assm_tools import ROOT, TOOLS, imaging, machine
from assm_tools import renders as compare


render = compare.render


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--resolution", type=int, default=512)
    ap.add_argument("--scenes", help="comma separated (default: every bundled scene)")
    ap.add_argument("--method", default="ADAPTIVE")
    ap.add_argument("--cycles-samples", default="16,64")
    ap.add_argument("--reference-samples", type=int, default=256)
    ap.add_argument("--gpu-budget", type=float, default=120.0, help="seconds per GPU-backend render")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "bench_device"))
    ap.add_argument("--markdown", help="also write the table as Markdown to this file")
    ap.add_argument("--from-json", help="format an earlier run's metrics.json (no rendering)")
    ap.add_argument("--scaling", action="store_true",
                    help="only the CPU backend's frame time with 1 thread against 2 (Blender's render threads)")
    ap.add_argument("--cpu-levels", action="store_true",
                    help="only the CPU backend's frame time in each build of the module this CPU runs "
                         "(x86-64, x86-64-v3, x86-64-v4: adaptive_ssm/native_builds.py)")
    a = ap.parse_args()
    if a.from_json:
        write_markdown(json.load(open(a.from_json)), a.markdown, a.from_json)
        return
    scenes_dir = os.path.join(ROOT, "blend_scenes")
    names = a.scenes.split(",") if a.scenes else sorted(f[:-6] for f in os.listdir(scenes_dir) if f.endswith(".blend"))
    res = (a.resolution, a.resolution)
    if a.scaling:
        scaling(a, names, scenes_dir, res)
        return
    if a.cpu_levels:
        cpu_levels(a, names, scenes_dir, res)
        return
    cache = os.path.join(ROOT, "out", "cache", "bench_device")
    images = os.path.join(a.out, "images")
    os.makedirs(cache, exist_ok=True)
    os.makedirs(images, exist_ok=True)
    spp = [int(s) for s in a.cycles_samples.split(",") if s]
    print(f"{a.resolution}x{a.resolution}, engine defaults, {a.method}; visibility RMSE against Cycles at "
          f"{a.reference_samples} samples; times of warm renders: this engine's the median of 3, Cycles' one", flush=True)
    header = ["CPU s", "GPU s"] + [f"C{n} s" for n in spp] + [f"CPU/C{spp[0]}", f"GPU/C{spp[0]}", "CPU/GPU"] + \
             ["CPU vis", "GPU vis"] + [f"C{n} vis" for n in spp]
    print(f"{'scene':16s}" + "".join(f"{h:>10s}" for h in header), flush=True)
    rows = []
    for name in names:
        scene = os.path.join(scenes_dir, name + ".blend")
        base = compare.digest(scene, os.path.join(TOOLS, "lib", "assm_tools", "render_setup.py"), extra=f"res={res}")
        refs = {}
        for label, kw in (("reference", {}), ("unshadowed", {"no_shadows": True})):
            key = f"{base}_{label}_{a.reference_samples}"
            path = os.path.join(images, f"{name}_{label}.exr")
            compare.cached(cache, key, path, lambda p, kw=kw: render(scene, p, "CYCLES", samples=a.reference_samples,
                                                                      resolution=res, **kw))
            refs[label] = imaging.read_layers(path)["Combined"]
        mask = imaging.lit_mask(refs["unshadowed"])
        truth = imaging.visibility_ratio(refs["reference"], refs["unshadowed"], mask)

        def vis_rmse(v):
            return float(np.sqrt(np.mean((v[mask] - truth[mask]) ** 2)))

        row = {"scene": name, "resolution": a.resolution}
        for device in ("CPU", "GPU"):
            path = os.path.join(images, f"{name}_{device}.exr")
            rec = render(scene, path, "ADAPTIVE_SSM", timeout=a.gpu_budget if device == "GPU" else None,
                         method=a.method, device=device, resolution=res, warm=True, repeats=3)
            if rec is None:
                row[device] = None
                continue
            vis = imaging.read_layers(path)["Visibility"][..., 0]
            row[device] = {"seconds": rec["seconds"], "vis_rmse": vis_rmse(vis),
                           "backend": rec.get("stats", {}).get("backend"),
                           "stage_ms": rec.get("stats", {}).get("stage_ms", {})}
        for n in spp:
            path = os.path.join(images, f"{name}_cycles{n}.exr")
            rec = render(scene, path, "CYCLES", samples=n, resolution=res, warm=True)
            image = imaging.read_layers(path)["Combined"]
            row[f"cycles{n}"] = {"seconds": rec["seconds"],
                                 "vis_rmse": vis_rmse(imaging.visibility_ratio(image, refs["unshadowed"], mask))}
        rows.append(row)

        def sec(k):
            return row[k]["seconds"] if row.get(k) else None

        def fmt(v, unit=""):
            return f"{v:9.2f}{unit}" if v is not None else f"{'> budget':>10s}"
        c0 = sec(f"cycles{spp[0]}")
        cells = [fmt(sec("CPU")), fmt(sec("GPU"))] + [fmt(sec(f"cycles{n}")) for n in spp]
        cells += [fmt(sec("CPU") / c0, "x"), fmt(sec("GPU") / c0 if sec("GPU") else None, "x"),
                  fmt(sec("CPU") / sec("GPU") if sec("GPU") else None, "x")]
        cells += [f"{row[k]['vis_rmse']:10.4f}" if row.get(k) else f"{'-':>10s}"
                  for k in ["CPU", "GPU"] + [f"cycles{n}" for n in spp]]
        print(f"{name:16s}" + "".join(cells), flush=True)
    with open(os.path.join(a.out, "metrics.json"), "w") as f:
        json.dump(rows, f, indent=2)
    print(f"wrote {os.path.join(a.out, 'metrics.json')}")
    if a.markdown:
        write_markdown(rows, a.markdown, " ".join(sys.argv[1:]))


# The stages GL runs, not the render threads: on a software GL (Mesa
# llvmpipe) its rasteriser threads and the read-backs' copies
# (native/render: the stage names of TimedStage). The G-buffer and the
# shadow maps are GL's only where the stats say so (raster_backend GPU;
# CPU: rasterised by the render threads, cpu/gbuffer_raster.h and
# cpu/map_raster.h); the read-backs are GL's wherever they run.
GL_READBACK_STAGES = ("readback_gbuffer", "readback_map")
GL_RASTER_STAGES = ("gbuffer", "shadow_map")
GL_STAGES = GL_READBACK_STAGES + GL_RASTER_STAGES


def gl_seconds(stats):
    """The native frame's seconds in GL's stages (GL_STAGES)."""
    gl_raster = stats.get("raster_backend", "GPU") == "GPU"
    stages = GL_READBACK_STAGES + (GL_RASTER_STAGES if gl_raster else ())
    return sum(stats.get("stage_ms", {}).get(k, 0.0) for k in stages) * 1e-3


def scaling(a, names, scenes_dir, res):
    """The CPU backend with 1 and with 2 render threads: three rounds that
    alternate the two (this machine's speed drifts over seconds), each a
    warm render in its own Blender process; the medians' ratio. The native
    frame is also split into its GL stages (GL_STAGES) and the rest, and
    the bound is the ratio the frame would reach if the rest scaled
    perfectly: frame(1) / (GL(2) + rest(1) / 2)."""
    images = os.path.join(a.out, "images")
    os.makedirs(images, exist_ok=True)
    print(f"CPU backend, {res[0]}x{res[1]}, engine defaults, {a.method}: time with 1 thread / with 2, of the "
          "native frame alone, of the engine's frame with its passes written into Blender's result, and of "
          "Blender's whole F12 render (EXR file and Blender's own work included, which do not use the render "
          "threads); medians of 3 warm renders each, the two thread counts alternating. Of the native frame: "
          "the rest beside GL's stages (" + ", ".join(GL_READBACK_STAGES) + ", and " + ", ".join(GL_RASTER_STAGES) +
          " where GL rasterised them), GL's stages in ms with 1 and 2 threads, and the bound: the native ratio were the rest to scale perfectly; "
          "cores: the fewest this machine gave two processes of a CPU loop just before and just after the scene's rounds "
          "(2.00 on an idle machine: lower, and a virtual machine's host took part of a core)", flush=True)
    print(f"{'scene':16s} {'native':>7s} {'frame':>7s} {'F12':>7s} {'rest':>7s} {'GL 1':>7s} {'GL 2':>7s} "
          f"{'bound':>7s} {'cores':>6s}", flush=True)
    for name in names:
        scene = os.path.join(scenes_dir, name + ".blend")
        native, frame, whole, gl = ({1: [], 2: []} for _ in range(4))
        free = machine.cores_free()
        for _ in range(3):
            for n in (1, 2):
                path = os.path.join(images, f"{name}_CPU_threads{n}.exr")
                rec = render(scene, path, "ADAPTIVE_SSM", method=a.method, device="CPU", resolution=res, warm=True,
                             threads=n)
                whole[n].append(rec["seconds"])
                stats = rec.get("stats", {})
                frame[n].append(stats.get("render_seconds", rec["seconds"]))
                native[n].append(stats.get("frame_seconds", rec["seconds"]))
                gl[n].append(gl_seconds(stats))
        free = min(free, machine.cores_free())
        m, f, w, g = ({n: float(np.median(v[n])) for n in v} for v in (native, frame, whole, gl))
        rest = {n: m[n] - g[n] for n in m}
        bound = m[1] / (g[2] + rest[1] / 2)
        print(f"{name:16s} {m[1] / m[2]:6.2f}x {f[1] / f[2]:6.2f}x {w[1] / w[2]:6.2f}x {rest[1] / rest[2]:6.2f}x "
              f"{g[1] * 1e3:7.1f} {g[2] * 1e3:7.1f} {bound:6.2f}x {free:6.2f}", flush=True)


def cpu_levels(a, names, scenes_dir, res):
    """The CPU backend in each build of the module this CPU runs, capped by
    ASSM_CPU_LEVEL: three rounds alternating the builds, each a warm render
    in its own Blender process; the medians of the native frame, and their
    ratios to the baseline build's."""
    from adaptive_ssm import native_builds
    staged = os.path.dirname(native_builds.__file__)
    levels = [level for level, module in reversed(native_builds.LEVELS)
              if module == "_native" or (native_builds.cpu_supports(level)
                                         and any(f.startswith(module + ".") for f in os.listdir(staged)))]
    images = os.path.join(a.out, "images")
    os.makedirs(images, exist_ok=True)
    print(f"CPU backend, {res[0]}x{res[1]}, engine defaults, {a.method}: the native frame in each build "
          "(median of 3 warm renders, the builds alternating), and its ratio to the baseline's", flush=True)
    print(f"{'scene':16s}" + "".join(f" {level:>20s}" for level in levels), flush=True)
    for name in names:
        scene = os.path.join(scenes_dir, name + ".blend")
        frames = {level: [] for level in levels}
        for _ in range(3):
            for level in levels:
                path = os.path.join(images, f"{name}_CPU_{level}.exr")
                rec = render(scene, path, "ADAPTIVE_SSM", method=a.method, device="CPU", resolution=res, warm=True,
                             env={"ASSM_CPU_LEVEL": level})
                stats = rec.get("stats", {})
                if stats.get("cpu_level") != level:
                    raise RuntimeError(f"asked for the {level} build, {stats.get('cpu_level')} ran")
                frames[level].append(stats["frame_seconds"])
        m = {level: float(np.median(v)) for level, v in frames.items()}
        print(f"{name:16s}" + "".join(f" {m[lv] * 1e3:9.1f} ms {m[lv] / m[levels[0]]:6.3f}x" for lv in levels),
              flush=True)


def write_markdown(rows, path, origin):
    """The table of one run: times as ratios to Cycles at 16 samples, RMSE."""
    spp = sorted(int(k[6:]) for k in rows[0] if k.startswith("cycles"))
    lines = [f"<!-- written by tools/bench_device.py ({origin}) -->",
             "| scene | CPU / Cycles-" + str(spp[0]) + " | GPU / Cycles-" + str(spp[0]) + " | CPU / GPU | " +
             " | ".join(f"Cycles-{n} s" for n in spp) + " | CPU vis RMSE | GPU vis RMSE | " +
             " | ".join(f"Cycles-{n} vis RMSE" for n in spp) + " |",
             "|" + "---|" * (4 + 2 * len(spp) + 2)]
    for r in rows:
        c0 = r[f"cycles{spp[0]}"]["seconds"]
        cpu, gpu = r.get("CPU"), r.get("GPU")
        lines.append(f"| {r['scene']} | {cpu['seconds'] / c0:.2f}x | " +
                     (f"{gpu['seconds'] / c0:.2f}x | {cpu['seconds'] / gpu['seconds']:.3f}x | " if gpu else
                      "over budget | | ") +
                     " | ".join(f"{r[f'cycles{n}']['seconds']:.2f}" for n in spp) + " | " +
                     f"{cpu['vis_rmse']:.4f} | " + (f"{gpu['vis_rmse']:.4f}" if gpu else "") + " | " +
                     " | ".join(f"{r[f'cycles{n}']['vis_rmse']:.4f}" for n in spp) + " |")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
