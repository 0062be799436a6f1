"""Temporal stability of the Visibility pass (a benchmark, not a test):

    tools/stability.sh SCENE [OUTDIR] [--frames 5] [--resolution 256]
                       [--engines ADAPTIVE,ADAPTIVE_ALL,HARD,C16,C1024,E16]
                       [--modes pan,orbit,light] [--set NAME=VALUE ...]

SCENE is a bundled scene's name or a .blend path. Each engine renders
short sequences in its own Blender process (tools/stability_render.py):
- pan: an orthographic camera moved by exactly one pixel a frame, so the
  image of every static receiver shifts by one whole pixel. The measure is
  the absolute change of visibility at the same receiver from frame to
  frame: mean, 99th percentile and maximum, over the receivers the lights
  reach, away from geometric edges.
- orbit: the perspective scene camera turned about the vertical through the
  scene's centre by 0.25 degrees a frame. Each receiver of frame f+1 is
  found in frame f through this engine's Depth pass and the cameras, and
  frame f's visibility read there bilinearly (where its four pixels hold
  the same surface): the same measures, with the resampling's own error
  (HARD's column shows it). A second table takes the same measure of each
  engine's error against REFERENCE (1024 hard shadow maps of the whole
  scene, the same light samples each frame: a deterministic image that
  does not move with the camera): |(v - ref)(f+1) - (v - ref)(f)|, read the
  same way. Detail that both render, such as the steps from facet to facet
  of a low-poly surface under grazing light, cancels with its resampling;
  what remains is how much the engine's error moves in the orbit. A third
  table takes the first measure only where it reads REFERENCE itself to
  within 0.005 (REFERENCE does not move, so its change is the measure's own
  error there), with the share of receivers kept. Both are left out with
  --no-reference (REFERENCE takes about 15 s a frame at 256^2 here).
- light: the camera still, the first light moving slowly and growing. The
  right answer changes smoothly, so the measure is the second difference in
  time |v(f+1) - 2 v(f) + v(f-1)|: its mean per frame, and the largest
  frame's over the median frame's (popping shows up as spikes).
Cycles' and EEVEE's visibility is their image over this engine's
unshadowed one (method NONE: the same receivers, noise-free, and equal to
Cycles' unshadowed light to 1%, tests/blender/test_cycles_units.py).
Cycles uses a new seed each frame, as an animation does: Cycles-1024's
frame-to-frame change is its noise floor.

Writes OUTDIR/metrics.json, OUTDIR/stability.png (the measure over frames
per engine) and OUTDIR/worst_pair.png (the frame pair of ADAPTIVE's largest
pan change: both frames and their difference x10).
"""
import argparse
import json
import os
import subprocess
import sys

import numpy as np

from assm_tools import ROOT, TOOLS, imaging
from assm_tools.renders import blender_command

# label: (engine, method or samples)
ENGINES = {"ADAPTIVE": ("ADAPTIVE_SSM", "ADAPTIVE"), "HARD": ("ADAPTIVE_SSM", "HARD"),
           "SSM": ("ADAPTIVE_SSM", "SSM"), "NONE": ("ADAPTIVE_SSM", "NONE"),
           "REFERENCE": ("ADAPTIVE_SSM", "REFERENCE"),
           "C16": ("CYCLES", 16), "C1024": ("CYCLES", 1024), "E16": ("EEVEE", 16)}
# Engines that are another with settings of their own: ADAPTIVE computing
# every penumbra pixel (section 5.2 off), what the measure gives without
# the sparse sampling and its reconstruction.
# REFERENCE's maps cover the whole scene, so that they stay still while the
# camera orbits.
# The orbit's third table: receivers where the measure reads REFERENCE to
# within this (the goals' 99th percentile of change).
RESOLVED = 0.005
# metrics.json's tables, in the order they are printed and plotted.
MODES = ("pan", "orbit", "orbit_error", "orbit_resolved", "light")
VARIANTS = {"ADAPTIVE_ALL": ("ADAPTIVE", ["screen_adaptive=False"]), "REFERENCE": ("REFERENCE", ["fit_to_view=False"])}
ENGINES.update({name: ENGINES[base] for name, (base, _) in VARIANTS.items()})


def render_sequence(scene, label, mode, a, out):
    engine, arg = ENGINES[label]
    args = ["--engine", engine, "--mode", mode, "--frames", str(a.frames), "--out", out,
            "--resolution", str(a.resolution), str(a.resolution)]
    args += ["--method", arg] if engine == "ADAPTIVE_SSM" else ["--samples", str(arg)]
    if engine == "ADAPTIVE_SSM":
        for item in a.set + VARIANTS.get(label, (None, []))[1]:
            args += ["--set", item]
    cmd = blender_command(engine) + ["-b", scene, "--python", os.path.join(TOOLS, "stability_render.py"),
                                             "--"] + args
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0 or not os.path.exists(os.path.join(out, "sequence.json")):
        tail = "\n".join((p.stdout + p.stderr).strip().splitlines()[-8:])
        raise RuntimeError(f"{label} could not render the {mode} sequence:\n{tail}")


def frames(out, n):
    return [imaging.read_layers(os.path.join(out, f"frame_{f:03d}.exr")) for f in range(n)]


def visibilities(label, layers, unshadowed):
    """Per frame: (visibility, mask of lit receivers away from edges)."""
    vs = []
    for f, (img, none) in enumerate(zip(layers, unshadowed)):
        mask = imaging.lit_mask(none["Combined"])
        if ENGINES[label][0] == "ADAPTIVE_SSM":
            v = img["Visibility"][..., 0]
        else:
            v = imaging.visibility_ratio(img["Combined"], none["Combined"], mask)
        vs.append((v, mask))
    return vs


def pan_metrics(vs, step=1):
    """Frame f's column j is frame f+1's column j - step (the camera moved
    right by `step` pixels)."""
    per_pair, pooled = [], []
    for (a, ma), (b, mb) in zip(vs, vs[1:]):
        m = ma[:, step:] & mb[:, :-step]
        d = np.abs(a[:, step:] - b[:, :-step])[m]
        per_pair.append(float(d.mean()) if d.size else 0.0)
        pooled.append(d)
    d = np.concatenate(pooled) if pooled else np.zeros(1)
    return {"pairs": len(per_pair), "mean": float(d.mean()), "p99": float(np.percentile(d, 99)),
            "max": float(d.max()), "per_pair_mean": per_pair}


def reproject(depth, cam_to, cam_from, w, h):
    """Where each pixel of the frame seen by `cam_to` (its Depth pass
    `depth`) was in the frame of `cam_from`: fractional pixel coordinates
    (x, y, top row 0) and that frame's depth of the point."""
    j, i = np.mgrid[0:h, 0:w]
    p_to = np.array(cam_to["projection"])
    ndc_x, ndc_y = (i + 0.5) / w * 2 - 1, 1 - (j + 0.5) / h * 2
    view = np.stack([ndc_x * depth / p_to[0, 0], ndc_y * depth / p_to[1, 1], -depth, np.ones_like(depth)], -1)
    world = view @ np.array(cam_to["world"]).T
    back = world @ np.linalg.inv(np.array(cam_from["world"])).T
    clip = back @ np.array(cam_from["projection"]).T
    z = -back[..., 2]
    x = (clip[..., 0] / clip[..., 3] + 1) / 2 * w - 0.5
    y = (1 - clip[..., 1] / clip[..., 3]) / 2 * h - 0.5
    return x, y, z


def orbit_readings(depths, cameras):
    """Per frame pair, where frame f+1's receivers lie in frame f: the
    bilinear reading's corner pixel and weights, whether it is inside the
    image, and the receiver's depth in frame f. The same for every engine."""
    readings = []
    for f in range(len(depths) - 1):
        h, w = depths[f].shape
        x, y, z = reproject(depths[f + 1], cameras[f + 1], cameras[f], w, h)
        x0, y0 = np.floor(x).astype(int), np.floor(y).astype(int)
        inside = (depths[f + 1] < 1e9) & (x0 >= 0) & (y0 >= 0) & (x0 < w - 1) & (y0 < h - 1)
        x0c, y0c = np.clip(x0, 0, w - 2), np.clip(y0, 0, h - 2)
        readings.append((x0c, y0c, x - x0c, y - y0c, inside, z))
    return readings


def orbit_changes(vs, depths, readings):
    """Per frame pair: |change| at frame f+1's receivers, with frame f's
    visibility read bilinearly there (orbit_readings), and where that
    reading holds (all four neighbours the same surface: depths within 1%)."""
    pairs = []
    for f, (x0c, y0c, fx, fy, inside, z) in enumerate(readings):
        (a, ma), (b, mb) = vs[f], vs[f + 1]
        ok = mb & inside
        va = np.zeros_like(a)
        for dy in (0, 1):
            for dx in (0, 1):
                yy, xx = y0c + dy, x0c + dx
                ok &= ma[yy, xx] & (np.abs(depths[f][yy, xx] - z) < 0.01 * z)
                va += (fx if dx else 1 - fx) * (fy if dy else 1 - fy) * a[yy, xx]
        pairs.append((np.abs(b - va), ok))
    return pairs


def orbit_metrics(changes, resolved=None):
    """The measures of orbit_changes' `changes`; with `resolved` (a mask per
    pair), only where it holds."""
    per_pair, pooled, held = [], [], 0
    for k, (change, ok) in enumerate(changes):
        keep = ok & resolved[k] if resolved is not None else ok
        d = change[keep]
        held += int(ok.sum())
        per_pair.append(float(d.mean()) if d.size else 0.0)
        pooled.append(d)
    d = np.concatenate(pooled) if pooled else np.zeros(0)
    if not d.size:
        d = np.zeros(1)
    return {"pairs": len(per_pair), "mean": float(d.mean()), "p99": float(np.percentile(d, 99)),
            "max": float(d.max()), "per_pair_mean": per_pair, "compared": int(d.size),
            "compared_share": float(sum(x.size for x in pooled) / held) if held else 0.0}


def resolved_receivers(ref_changes, tolerance):
    """Where the orbit's reading resolves REFERENCE (its orbit_changes) to
    `tolerance`: REFERENCE does not move with the camera, so its own
    |change| there is the measure's error (resampling, and the pixel's
    surface point moving within a pixel), which every engine's change
    includes where its image is as steep or as curved."""
    return [ok & (change <= tolerance) for change, ok in ref_changes]


def against(vs, ref):
    """Each frame's error against the reference, on the receivers both see."""
    return [(v - r, m & mr) for (v, m), (r, mr) in zip(vs, ref)]


def light_metrics(vs):
    series, pooled = [], []
    for (a, ma), (b, mb), (c, mc) in zip(vs, vs[1:], vs[2:]):
        m = ma & mb & mc
        d = np.abs(c - 2.0 * b + a)[m]
        series.append(float(d.mean()) if d.size else 0.0)
        pooled.append(d)
    d = np.concatenate(pooled) if pooled else np.zeros(1)
    median = float(np.median(series)) if series else 0.0
    return {"triples": len(series), "mean": float(d.mean()), "p99": float(np.percentile(d, 99)),
            "per_frame_mean": series, "spike_over_median": float(max(series) / median) if median > 0 else None}


def computed_share(out, n):
    shares = []
    for f in range(n):
        path = os.path.join(out, f"frame_{f:03d}.json")
        if os.path.exists(path):
            c = json.load(open(path)).get("counters", {})
            if c.get("pixels"):
                shares.append(c.get("computed_pixels", 0.0) / c["pixels"])
    return float(np.mean(shares)) if shares else None


def plot(metrics, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    modes = [m for m in MODES if m in metrics]
    fig, axes = plt.subplots(1, len(modes), figsize=(5 * len(modes), 3.2), squeeze=False)
    for ax, mode in zip(axes[0], modes):
        key = "per_frame_mean" if mode == "light" else "per_pair_mean"
        for label, m in metrics[mode].items():
            ax.plot(range(1, len(m[key]) + 1), m[key], marker="o", label=label)
        ax.set_yscale("log")
        ax.set_xlabel("frame triple" if mode == "light" else "frame pair")
        ax.set_title(f"{mode}: mean |change|" if mode != "light" else "light: mean |second difference|", fontsize=9)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def worst_pair(vs, path, step=1):
    worst, pair = -1.0, 0
    for k, ((a, ma), (b, mb)) in enumerate(zip(vs, vs[1:])):
        m = ma[:, step:] & mb[:, :-step]
        d = np.abs(a[:, step:] - b[:, :-step]) * m
        if d.max() > worst:
            worst, pair = float(d.max()), k
    a, b = vs[pair][0][:, step:], vs[pair + 1][0][:, :-step]
    diff = np.clip(np.abs(a - b) * 10.0, 0.0, 1.0)
    strip = np.concatenate([a, b, diff], axis=1)
    imaging.write_png(path, np.repeat(strip[..., None], 3, axis=2))
    return {"pair": pair, "max": worst}


INTRO = """# Temporal stability

A benchmark, not a test: how much the Visibility pass changes from frame to
frame where the right answer does not change (a camera move over static
receivers) or changes smoothly (a light that moves and grows). Produced by
`tools/stability.sh` (`tools/stability.py --help` describes the measures);
this page by its `--markdown` (or `--from-json` with a run's metrics.json).

- The pan moves an orthographic camera by exactly one pixel a frame, so
  each static receiver is compared with itself.
- The orbit reprojects each receiver through the Depth pass and bilinear
  interpolation, whose own error (largest at hard shadow edges: see HARD)
  is part of every row. Nor can it follow detail smaller than a pixel:
  where light grazes a smooth low-poly surface (the posts of `default`),
  each facet has its own share of the light, so visibility steps from facet
  to facet, and every engine that renders those steps, Cycles too, changes
  there under the orbit.
- REFERENCE's row of the orbit's first table is that error alone:
  REFERENCE does not change with the camera (below).
- The orbit's second table compares each engine's error against
  REFERENCE (1024 hard shadow maps of the whole scene, the same light
  samples every frame, maps that stay still while the camera moves) from
  frame to frame, read the same way: detail that the engine and REFERENCE
  both render, such as those facet steps, cancels with its resampling, and
  what is left is how much the engine's error moves with the camera.
- The orbit's third table keeps the receivers where the measure reads
  REFERENCE to within 0.005: REFERENCE does not move with the camera, so
  its own change is the measure's error. Where REFERENCE is steep or
  curved within a pixel (the contact shadows, the facet steps) the measure
  cannot tell an engine's change below that error; elsewhere it can.
- Cycles renders each frame with a new seed, so Cycles-1024's row is its
  noise floor; EEVEE is deterministic from frame to frame.
- ADAPTIVE_ALL is ADAPTIVE computing every penumbra pixel (section 5.2
  off): what the measure gives without 5.2's sparse sampling.
- "computed pixels": the share of pixels whose visibility section 5.2 lets
  the visibility pass compute (the rest is reconstructed), for ADAPTIVE.

"""


def write_markdown(m, path):
    """The tables of metrics.json `m` as Markdown, with the command."""
    lines = INTRO.splitlines() + [f"`{m['command']}`: `{m['scene']}` at {m['resolution']}x{m['resolution']}, "
                                  f"{m['frames']} frames.", ""]
    titles = {"pan": "Orthographic pan by one pixel a frame: |change| of visibility at the same receivers",
              "orbit": "Perspective orbit by 0.25 degrees a frame, reprojected: |change| at the same receivers",
              "orbit_error": "The same orbit: |change| of each engine's error against REFERENCE, reprojected",
              "orbit_resolved": "The same orbit: |change| where the reprojection reads REFERENCE to within "
                                f"{RESOLVED} (the share of receivers kept in the last column)",
              "light": "Light moving and growing: |second difference| of visibility in time"}
    for mode in MODES:
        if mode not in m:
            continue
        lines += [f"**{titles[mode]}**", ""]
        if mode == "light":
            lines += ["| engine | frame triples | mean | 99th percentile | largest frame / median frame |",
                      "|---|---|---|---|---|"]
            for label, r in m[mode].items():
                spike = f"{r['spike_over_median']:.2f}" if r["spike_over_median"] is not None else "-"
                lines.append(f"| {label} | {r['triples']} | {r['mean']:.5f} | {r['p99']:.4f} | {spike} |")
        else:
            last = "receivers kept" if mode == "orbit_resolved" else "computed pixels"
            lines += [f"| engine | frame pairs | mean | 99th percentile | max | {last} |",
                      "|---|---|---|---|---|---|"]
            for label, r in m[mode].items():
                key = "compared_share" if mode == "orbit_resolved" else "computed_share"
                share = f"{r[key]:.1%}" if key in r else "-"
                lines.append(f"| {label} | {r['pairs']} | {r['mean']:.5f} | {r['p99']:.4f} | {r['max']:.3f} | {share} |")
        lines.append("")
    with open(path, "w") as f:
        f.write("\n".join(lines))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene")
    ap.add_argument("out", nargs="?")
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--resolution", type=int, default=256)
    ap.add_argument("--engines", default="ADAPTIVE,ADAPTIVE_ALL,HARD,C16,C1024,E16")
    ap.add_argument("--modes", default="pan,orbit,light")
    ap.add_argument("--no-reference", action="store_true",
                    help="leave out the orbit's REFERENCE renders and its table of errors against them")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="an add-on setting for this engine's renders (scene.adaptive_ssm.NAME = VALUE)")
    ap.add_argument("--markdown", help="also write the tables as Markdown to this file")
    ap.add_argument("--from-json", help="format an earlier run's metrics.json (no rendering)")
    a = ap.parse_args()
    if a.from_json:
        write_markdown(json.load(open(a.from_json)), a.markdown or "/dev/stdout")
        return
    scene = a.scene if a.scene.endswith(".blend") else os.path.join(ROOT, "blend_scenes", a.scene + ".blend")
    if not os.path.exists(scene):
        sys.exit(f"no scene {scene}")
    name = os.path.splitext(os.path.basename(scene))[0]
    out = a.out or os.path.join(ROOT, "out", "stability", name)
    labels = [x for x in a.engines.split(",") if x]
    unknown = [x for x in labels if x not in ENGINES]
    if unknown or not labels or a.frames < 3:
        sys.exit(f"unknown engines {unknown} (known: {', '.join(ENGINES)})" if unknown
                 else "--engines: at least one" if not labels else "--frames: at least 3")
    metrics = {"scene": name, "frames": a.frames, "resolution": a.resolution,
               "command": "tools/stability.sh " + " ".join(sys.argv[1:])}
    for mode in a.modes.split(","):
        dirs = {}
        extra = ["REFERENCE"] if mode == "orbit" and not a.no_reference and "REFERENCE" not in labels else []
        for label in ["NONE"] + [x for x in labels if x != "NONE"] + extra:
            dirs[label] = os.path.join(out, mode, label)
            print(f"{mode}: {label} ...", flush=True)
            render_sequence(scene, label, mode, a, dirs[label])
        unshadowed = frames(dirs["NONE"], a.frames)
        if mode == "orbit":
            depths = [layers["Depth"][..., 0] for layers in unshadowed]
            cameras = json.load(open(os.path.join(dirs["NONE"], "sequence.json")))["cameras"]
            readings = orbit_readings(depths, cameras)
        metrics[mode] = {}
        seen, changes = {}, {}  # label: its frames' visibilities, read once; its orbit changes
        for label in labels:
            vs = seen[label] = visibilities(label, frames(dirs[label], a.frames), unshadowed)
            if mode == "pan":
                m = pan_metrics(vs)
            elif mode == "orbit":
                changes[label] = orbit_changes(vs, depths, readings)
                m = orbit_metrics(changes[label])
            else:
                m = light_metrics(vs)
            share = computed_share(dirs[label], a.frames) if label == "ADAPTIVE" else None
            if share is not None:
                m["computed_share"] = share
            if mode == "pan" and label == "ADAPTIVE":
                m["worst_pair"] = worst_pair(vs, os.path.join(out, "worst_pair.png"))
            metrics[mode][label] = m
        if mode == "orbit" and "REFERENCE" in dirs:
            ref = seen.get("REFERENCE") or visibilities("REFERENCE", frames(dirs["REFERENCE"], a.frames), unshadowed)
            metrics["orbit_error"] = {}
            for label in [x for x in labels if x != "REFERENCE"]:
                metrics["orbit_error"][label] = orbit_metrics(orbit_changes(against(seen[label], ref), depths,
                                                                            readings))
            ref_changes = changes.get("REFERENCE") or orbit_changes(ref, depths, readings)
            # REFERENCE does not move with the camera: its row is the measure's own error.
            metrics["orbit"].setdefault("REFERENCE", orbit_metrics(ref_changes))
            resolved = resolved_receivers(ref_changes, RESOLVED)
            metrics["orbit_resolved"] = {label: orbit_metrics(changes[label], resolved)
                                         for label in labels if label != "REFERENCE"}
    json.dump(metrics, open(os.path.join(out, "metrics.json"), "w"), indent=2)
    plot({k: v for k, v in metrics.items() if k in MODES}, os.path.join(out, "stability.png"))
    print(f"{name}, {a.resolution}^2, {a.frames} frames")
    if "pan" in metrics:
        print(f"pan by 1 px/frame ({a.frames - 1} pairs): |change| of visibility at the same receivers")
        for label, m in metrics["pan"].items():
            extra = f"  computed {m['computed_share']:.1%}" if "computed_share" in m else ""
            print(f"  {label:9s} mean {m['mean']:.5f}  p99 {m['p99']:.4f}  max {m['max']:.3f}{extra}")
    if "orbit" in metrics:
        print(f"orbit by 0.25 degrees/frame ({a.frames - 1} pairs): |change| at the same receivers, reprojected")
        for label, m in metrics["orbit"].items():
            print(f"  {label:9s} mean {m['mean']:.5f}  p99 {m['p99']:.4f}  max {m['max']:.3f}")
    if "orbit_error" in metrics:
        print(f"orbit, the error against REFERENCE: its |change|, reprojected")
        for label, m in metrics["orbit_error"].items():
            print(f"  {label:9s} mean {m['mean']:.5f}  p99 {m['p99']:.4f}  max {m['max']:.3f}")
    if "orbit_resolved" in metrics:
        print(f"orbit, where the reprojection reads REFERENCE to within {RESOLVED}: |change|")
        for label, m in metrics["orbit_resolved"].items():
            print(f"  {label:9s} mean {m['mean']:.5f}  p99 {m['p99']:.4f}  max {m['max']:.3f}  "
                  f"kept {m['compared_share']:.1%}")
    if "light" in metrics:
        print(f"light move ({a.frames - 2} triples): |second difference| in time")
        for label, m in metrics["light"].items():
            spike = m["spike_over_median"]
            print(f"  {label:9s} mean {m['mean']:.5f}  p99 {m['p99']:.4f}  largest/median frame "
                  f"{spike:.2f}" if spike is not None else f"  {label:9s} mean {m['mean']:.5f}")
    if a.markdown:
        write_markdown(metrics, a.markdown)
    print(f"wrote {out}/metrics.json, stability.png, worst_pair.png")


if __name__ == "__main__":
    main()
