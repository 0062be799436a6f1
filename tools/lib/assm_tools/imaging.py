"""Image I/O and comparison against Cycles, shared by the demo, the tools and
the Blender tests. OpenImageIO reads and writes every image; numpy does the
masked statistics that OpenImageIO's compare has no mask for.
"""
import numpy as np
import OpenImageIO as oiio

LUMA = np.array([0.2126, 0.7152, 0.0722], np.float32)


def read_layers(path):
    """{pass name: (H, W, C) float32} of a Blender EXR, top row first. A plain
    EXR gives {'Combined': RGBA}; a multilayer one 'ViewLayer.<Pass>.<chan>'."""
    inp = oiio.ImageInput.open(path)
    if inp is None:
        raise RuntimeError(f"cannot read {path}: {oiio.geterror()}")
    spec = inp.spec()
    pixels = inp.read_image(0, 0, 0, spec.nchannels, oiio.FLOAT)
    inp.close()
    names = list(spec.channelnames)
    if not any("." in n for n in names):
        return {"Combined": np.asarray(pixels, np.float32)}
    layers = {}
    for i, name in enumerate(names):
        parts = name.split(".")
        layers.setdefault(parts[-2], []).append(i)
    return {k: np.asarray(pixels[..., idx], np.float32) for k, idx in layers.items()}


def luminance(rgb):
    return rgb[..., :3] @ LUMA


def geometric_edges(unshadowed, threshold=0.25):
    """Pixels next to a geometric edge, found where the smooth unshadowed
    shading jumps (Cycles filters pixels across edges: compare away from them)."""
    y = luminance(unshadowed)
    scale = max(float(np.percentile(y, 99)), 1e-6)
    gy, gx = np.gradient(y)
    jump = np.hypot(gx, gy) > threshold * np.maximum(y, 0.05 * scale)
    grown = jump.copy()
    for axis in (0, 1):
        for shift in (-1, 1):
            grown |= np.roll(jump, shift, axis=axis)
    return grown


def lit_mask(unshadowed, edges=True, floor=0.01):
    """Pixels that the lights reach (above `floor` of the bright end) and, by
    default, away from geometric edges."""
    y = luminance(unshadowed)
    mask = y > floor * max(float(np.percentile(y, 99)), 1e-6)
    if edges:
        mask &= ~geometric_edges(unshadowed)
    return mask


def relative_rmse(image, reference, mask):
    """RMSE of the RGB channels over `mask`, relative to the reference's mean."""
    a, b = image[..., :3][mask], reference[..., :3][mask]
    return float(np.sqrt(np.mean((a - b) ** 2)) / max(float(np.mean(b)), 1e-12))


def visibility_ratio(shadowed, unshadowed, mask):
    """Cycles' visibility: shadowed over unshadowed luminance (1 outside mask)."""
    ys, yu = luminance(shadowed), luminance(unshadowed)
    v = np.ones_like(yu)
    v[mask] = np.clip(ys[mask] / np.maximum(yu[mask], 1e-12), 0.0, 1.0)
    return v


def write_png(path, rgb):
    """Linear RGB to an sRGB 8-bit PNG."""
    rgb = np.ascontiguousarray(np.clip(rgb[..., :3], 0.0, None), np.float32)
    buf = oiio.ImageBuf(oiio.ImageSpec(rgb.shape[1], rgb.shape[0], 3, oiio.FLOAT))
    buf.set_pixels(oiio.ROI(), rgb)
    buf = oiio.ImageBufAlgo.colorconvert(buf, "linear", "sRGB")
    if not buf.write(path, oiio.UINT8):
        raise RuntimeError(f"cannot write {path}: {buf.geterror()}")


def write_heatmap(path, error, vmax, title):
    """A heat map of `error` with its colour scale (matplotlib, no display)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    h, w = error.shape
    fig, ax = plt.subplots(figsize=(w / 100 + 1.4, h / 100 + 0.5), dpi=100)
    im = ax.imshow(error, cmap="inferno", vmin=0.0, vmax=vmax, interpolation="nearest")
    ax.set_axis_off()
    ax.set_title(title, fontsize=9)
    fig.colorbar(im, ax=ax, fraction=0.04, pad=0.02)
    fig.savefig(path, bbox_inches="tight")
    plt.close(fig)
