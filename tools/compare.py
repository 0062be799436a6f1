"""Side-by-side comparison of one scene: every method of this engine, Cycles at
several sample counts and EEVEE at several TAA sample counts, against a
high-sample Cycles reference. Writes OUTDIR/metrics.json and OUTDIR/report.html.
Run through tools/compare.sh (see --help)."""
import argparse
import json
import os
import sys

import numpy as np

from assm_tools import ROOT, TOOLS, imaging, report
from assm_tools.renders import cached, digest, engine_methods, render

def metrics(image, vis, ref, unshadowed, mask):
    """RMSE and PSNR (OpenImageIO's compare), SSIM (scikit-image), and the
    visibility error against Cycles' ratio over lit pixels."""
    import OpenImageIO as oiio
    from skimage.metrics import structural_similarity

    def buf(a):
        a = np.ascontiguousarray(a[..., :3], np.float32)
        b = oiio.ImageBuf(oiio.ImageSpec(a.shape[1], a.shape[0], 3, oiio.FLOAT))
        b.set_pixels(oiio.ROI(), a)
        return b

    c = oiio.ImageBufAlgo.compare(buf(image), buf(ref), 1.0, 1.0)
    peak = float(np.percentile(imaging.luminance(ref), 99.5))
    ssim = structural_similarity(np.clip(image[..., :3] / peak, 0, 1), np.clip(ref[..., :3] / peak, 0, 1),
                                 channel_axis=2, data_range=1.0)
    cycles_vis = imaging.visibility_ratio(ref, unshadowed, mask)
    d = vis[mask] - cycles_vis[mask]
    return {"rmse": float(c.rms_error), "psnr": float(c.PSNR), "ssim": float(ssim),
            "vis_rmse": float(np.sqrt(np.mean(d ** 2))), "vis_bias": float(np.mean(d))}


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("scene")
    ap.add_argument("outdir")
    ap.add_argument("--methods", help="engine methods, comma separated (default: all the engine has)")
    ap.add_argument("--cycles-samples", default="16,64,256")
    ap.add_argument("--reference-samples", type=int, default=2048)
    ap.add_argument("--eevee-samples", default="1,16,64")
    ap.add_argument("--scale", type=int, help="resolution percentage (default: the scene's own)")
    ap.add_argument("--shadow-map-size", type=int, help="override the scene's shadow map size")
    ap.add_argument("--light-samples", type=int, help="override REFERENCE's light samples")
    a = ap.parse_args()

    scene = os.path.abspath(a.scene)
    if not os.path.exists(scene):
        sys.exit(f"no such scene: {scene}")
    out = os.path.abspath(a.outdir)
    images = os.path.join(out, "images")
    os.makedirs(images, exist_ok=True)
    cache = os.path.join(ROOT, "out", "cache", "compare")
    os.makedirs(cache, exist_ok=True)
    base = digest(scene, os.path.join(TOOLS, "lib", "assm_tools", "render_setup.py"), os.path.join(TOOLS, "render_one.py"),
                  extra=f"scale={a.scale}")

    methods = a.methods.split(",") if a.methods else engine_methods()
    cycles_spp = [int(s) for s in a.cycles_samples.split(",") if s]
    eevee_spp = [int(s) for s in a.eevee_samples.split(",") if s]
    jobs = [("reference", "CYCLES", dict(samples=a.reference_samples)),
            ("unshadowed", "CYCLES", dict(samples=a.reference_samples, no_shadows=True))]
    jobs += [(f"Cycles {n}", "CYCLES", dict(samples=n)) for n in cycles_spp]
    jobs += [(f"EEVEE {n}", "EEVEE", dict(samples=n)) for n in eevee_spp]
    jobs += [(m, "ADAPTIVE_SSM", dict(method=m, shadow_map_size=a.shadow_map_size,
                                      light_samples=a.light_samples)) for m in methods]

    results = {}
    for i, (label, engine, kw) in enumerate(jobs, 1):
        path = os.path.join(images, label.replace(" ", "_") + ".exr")
        try:
            if engine == "CYCLES":  # cached by scene content and settings
                key = f"{base}_{label.replace(' ', '_')}_{kw['samples']}"
                rec = cached(cache, key, path, lambda p: render(scene, p, engine, scale=a.scale, **kw))
            else:
                rec = render(scene, path, engine, scale=a.scale, **kw)
            results[label] = (engine, kw, rec, path)
            print(f"[{i}/{len(jobs)}] {label}: {rec['seconds']:.1f} s", flush=True)
        except RuntimeError as e:
            print(f"[{i}/{len(jobs)}] {label}: skipped: {e}", flush=True)
            if label in ("reference", "unshadowed"):
                sys.exit("the Cycles reference is needed for every metric: stopping")

    ref = imaging.read_layers(results["reference"][3])["Combined"]
    unshadowed = imaging.read_layers(results["unshadowed"][3])["Combined"]
    mask = imaging.lit_mask(unshadowed)
    rows = []
    for label, (engine, kw, rec, path) in results.items():
        if label in ("reference", "unshadowed"):
            continue
        layers = imaging.read_layers(path)
        image = layers["Combined"]
        vis = layers["Visibility"][..., 0] if "Visibility" in layers else \
            imaging.visibility_ratio(image, unshadowed, mask)
        row = {"method": label, "engine": engine, "samples": kw.get("samples") if engine != "ADAPTIVE_SSM" else None,
               "seconds": rec["seconds"]}
        row.update(metrics(image, vis, ref, unshadowed, mask))
        if "stats" in rec:
            row["stage_ms"] = rec["stats"].get("stage_ms", {})
            row["gpu_ms"] = rec["stats"].get("gpu_ms", {})
        row["image"] = os.path.relpath(path, out)
        rows.append(row)
        print(f"    {label:14s} {row['seconds']:8.2f} s  rmse {row['rmse']:.4f}  psnr {row['psnr']:6.2f}  "
              f"ssim {row['ssim']:.4f}  vis_rmse {row['vis_rmse']:.4f}  vis_bias {row['vis_bias']:+.4f}")
    with open(os.path.join(out, "metrics.json"), "w") as f:
        json.dump(rows, f, indent=2)
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write(markdown_table(rows, a.reference_samples, " ".join(sys.argv[1:])))
    report.write(out, rows, ref, results["reference"][2], a.reference_samples, scene)
    print(f"wrote {os.path.join(out, 'metrics.json')}, table.md and {os.path.join(out, 'report.html')}")


def markdown_table(rows, reference_samples, args):
    """The metrics as a Markdown table, with the command that made it."""
    lines = [f"`tools/compare.sh {args}`; errors against Cycles at {reference_samples} samples.", "",
             "| method | seconds | RMSE | SSIM | visibility RMSE | visibility bias |", "|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['method']} | {r['seconds']:.2f} | {r['rmse']:.4f} | {r['ssim']:.4f} | "
                     f"{r['vis_rmse']:.4f} | {r['vis_bias']:+.4f} |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()
