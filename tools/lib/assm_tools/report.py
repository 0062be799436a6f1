"""The HTML report of tools/compare.py: an image grid (each method and its
error heat map with a colour scale), error against time on log axes, and the
table."""
import html
import os

import numpy as np

from . import imaging


def write(out, rows, ref, ref_record, ref_samples, scene):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    png = os.path.join(out, "png")
    os.makedirs(png, exist_ok=True)
    imaging.write_png(os.path.join(png, "reference.png"), ref)
    peak = float(np.percentile(imaging.luminance(ref), 99))
    cells = []
    for r in rows:
        name = r["method"].replace(" ", "_")
        image = imaging.read_layers(os.path.join(out, r["image"]))["Combined"]
        imaging.write_png(os.path.join(png, name + ".png"), image)
        err = np.abs(imaging.luminance(image) - imaging.luminance(ref)) / max(peak, 1e-9)
        imaging.write_heatmap(os.path.join(png, name + "_error.png"), err, 0.25,
                              f"{r['method']}: |error| / 99th pct of reference")
        cells.append(f'<figure><img src="png/{name}.png"><img src="png/{name}_error.png">'
                     f'<figcaption>{html.escape(r["method"])}: {r["seconds"]:.2f} s, '
                     f'RMSE {r["rmse"]:.4f}</figcaption></figure>')

    # One picture of the whole grid, for documents: image and error per method.
    n = len(rows)
    cols = 4
    grid_rows = (n + 1 + cols - 1) // cols
    fig, axes = plt.subplots(2 * grid_rows, cols, figsize=(3.2 * cols, 2.6 * 2 * grid_rows), squeeze=False)
    for ax in axes.ravel():
        ax.set_axis_off()
    tiles = [("reference", ref, None)] + [
        (r["method"], imaging.read_layers(os.path.join(out, r["image"]))["Combined"], r) for r in rows]
    for k, (label, image, r) in enumerate(tiles):
        i, j = divmod(k, cols)
        srgb = np.clip(image[..., :3] / max(peak, 1e-9), 0, 1) ** (1 / 2.2)
        axes[2 * i, j].imshow(srgb)
        axes[2 * i, j].set_title(label if r is None else f"{label} ({r['seconds']:.1f} s)", fontsize=8)
        if r is not None:
            err = np.abs(imaging.luminance(image) - imaging.luminance(ref)) / max(peak, 1e-9)
            im = axes[2 * i + 1, j].imshow(err, cmap="inferno", vmin=0, vmax=0.25)
            axes[2 * i + 1, j].set_title(f"error, vis RMSE {r['vis_rmse']:.3f}", fontsize=7)
            fig.colorbar(im, ax=axes[2 * i + 1, j], fraction=0.04)
    fig.savefig(os.path.join(png, "grid.png"), bbox_inches="tight", dpi=80)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for engine, marker in (("ADAPTIVE_SSM", "o"), ("CYCLES", "s"), ("EEVEE", "^")):
        sel = [r for r in rows if r["engine"] == engine]
        if not sel:
            continue
        ax.scatter([r["seconds"] for r in sel], [max(r["vis_rmse"], 1e-4) for r in sel], marker=marker,
                   label={"ADAPTIVE_SSM": "this engine", "CYCLES": "Cycles", "EEVEE": "EEVEE"}[engine])
        for r in sel:
            ax.annotate(r["method"], (r["seconds"], max(r["vis_rmse"], 1e-4)), fontsize=7,
                        xytext=(3, 3), textcoords="offset points")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("render time (s)")
    ax.set_ylabel("visibility RMSE against Cycles")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.savefig(os.path.join(png, "error_vs_time.png"), bbox_inches="tight", dpi=110)
    plt.close(fig)

    head = "<tr><th>method</th><th>samples</th><th>seconds</th><th>RMSE</th><th>PSNR</th><th>SSIM</th>" \
           "<th>visibility RMSE</th><th>visibility bias</th></tr>"
    body = "".join(
        f"<tr><td>{html.escape(r['method'])}</td><td>{r['samples'] or ''}</td><td>{r['seconds']:.2f}</td>"
        f"<td>{r['rmse']:.4f}</td><td>{r['psnr']:.2f}</td><td>{r['ssim']:.4f}</td>"
        f"<td>{r['vis_rmse']:.4f}</td><td>{r['vis_bias']:+.4f}</td></tr>" for r in rows)
    page = f"""<!doctype html><html><head><meta charset="utf-8"><title>Comparison: {html.escape(os.path.basename(scene))}</title>
<style>body{{font-family:sans-serif;margin:1.5em}} figure{{display:inline-block;margin:.4em;text-align:center}}
figure img{{display:block;max-width:320px}} table{{border-collapse:collapse}} td,th{{border:1px solid #ccc;padding:.2em .6em;text-align:right}}</style></head>
<body><h1>{html.escape(os.path.basename(scene))}</h1>
<p>Reference: Cycles, direct light only, {ref_samples} samples ({ref_record['seconds']:.1f} s). Errors are against it;
the visibility error is against Cycles with shadows over Cycles without, over lit pixels away from edges.</p>
<h2>Error against time</h2><img src="png/error_vs_time.png">
<h2>Table</h2><table>{head}{body}</table>
<h2>Images and error maps</h2><p><img src="png/grid.png" style="max-width:100%"></p><figure><img src="png/reference.png"><figcaption>reference</figcaption></figure>{''.join(cells)}
</body></html>"""
    with open(os.path.join(out, "report.html"), "w") as f:
        f.write(page)
