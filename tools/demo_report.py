"""Writes the demo's images (ours, Cycles, difference heat map) and prints the
render times and the error against Cycles. Used by tools/demo.sh."""
import argparse
import json
import os

import numpy as np

from assm_tools import imaging


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ours", required=True)
    ap.add_argument("--stats", required=True)
    ap.add_argument("--cycles", required=True)
    ap.add_argument("--cycles-unshadowed", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--name", default="ours", help="prefix of the written images")
    a = ap.parse_args()

    layers = imaging.read_layers(a.ours)
    ours, vis = layers["Combined"], layers["Visibility"][..., 0]
    cycles = imaging.read_layers(a.cycles)["Combined"]
    unshadowed = imaging.read_layers(a.cycles_unshadowed)["Combined"]
    stats = json.load(open(a.stats))
    cycles_info = json.load(open(a.cycles + ".json"))

    mask = imaging.lit_mask(unshadowed)
    rel = imaging.relative_rmse(ours, cycles, mask)
    cycles_vis = imaging.visibility_ratio(cycles, unshadowed, mask)
    vis_rmse = float(np.sqrt(np.mean((vis[mask] - cycles_vis[mask]) ** 2)))
    vis_bias = float(np.mean(vis[mask] - cycles_vis[mask]))

    imaging.write_png(os.path.join(a.out, f"{a.name}.png"), ours)
    imaging.write_png(os.path.join(a.out, "cycles.png"), cycles)
    # Half size, this engine on the left and Cycles on the right (docs/images/default.png).
    half = [img[: img.shape[0] // 2 * 2, : img.shape[1] // 2 * 2].reshape(
        img.shape[0] // 2, 2, img.shape[1] // 2, 2, -1).mean((1, 3)) for img in (ours, cycles)]
    gap = np.ones((half[0].shape[0], 4, half[0].shape[2]), np.float32)
    imaging.write_png(os.path.join(a.out, f"{a.name}_beside_cycles.png"), np.concatenate([half[0], gap, half[1]], 1))
    diff = np.abs(imaging.luminance(ours) - imaging.luminance(cycles))
    scale = float(np.percentile(imaging.luminance(cycles)[mask], 99))
    imaging.write_heatmap(os.path.join(a.out, f"{a.name}_difference.png"), diff / scale, 0.5,
                          f"|{a.name} - Cycles| luminance / 99th percentile of Cycles")

    gpu = ", ".join(f"{k} {v:.1f} ms" for k, v in sorted(stats["stage_ms"].items()))
    print(f"scene: {stats['scene']} at {stats['settings']['width']}x{stats['settings']['height']}, "
          f"method {stats['method']}, shadow map {stats['settings']['shadow_map_size']}^2, "
          f"on the {stats.get('backend', '?')} backend ({stats.get('cpu_level', '?')} build of the module)")
    print(f"Adaptive Soft Shadows: {stats['wall_seconds']:.2f} s in Blender "
          f"(export {stats['export_seconds']:.2f} s); stages: {gpu}")
    print(f"Cycles ({cycles_info['samples']} spp, direct light): {cycles_info['seconds']:.1f} s "
          f"(cached after the first run)")
    print(f"error against Cycles over lit pixels away from edges ({mask.mean():.0%} of the image): "
          f"relative RMSE {rel:.4f}; visibility RMSE {vis_rmse:.4f}, mean signed {vis_bias:+.4f}")
    print(f"images: {a.out}/{a.name}.png, cycles.png, {a.name}_difference.png, {a.name}_beside_cycles.png")


if __name__ == "__main__":
    main()
