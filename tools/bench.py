"""Scaling sweeps of this engine's shadow methods (a benchmark, not a test):
frame time against light size (16-fold), triangle count (10k to 1M, a
generated subdivided mesh), output resolution and shadow-map size, for each
method, measured in one run and printed as ratios to a baseline from the same
run (HARD at each sweep's first value). Absolute times are printed only on a
GPU, with the device named. Run through tools/bench.sh (see --help)."""
import argparse
import math
import os
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
from adaptive_ssm import native_builds  # the build's staged add-on, on PYTHONPATH from tools/bench.sh

_native = native_builds.load()

METHODS = ["HARD", "PCSS", "GBP06", "SSM", "ADAPTIVE"]


def translation(x, y, z):
    m = np.eye(4, dtype=np.float32)
    m[:3, 3] = (x, y, z)
    return m


def grid(n, size, z, bump=0.0):
    """An n x n quad grid (2 n^2 triangles), optionally bumped."""
    u = np.linspace(-size / 2, size / 2, n + 1, dtype=np.float32)
    x, y = np.meshgrid(u, u)
    zz = z + bump * np.sin(6 * x) * np.cos(6 * y)
    p = np.stack([x, y, zz], -1).reshape(-1, 3).astype(np.float32)
    i = np.arange(n)
    a = (i[None, :] + (n + 1) * i[:, None]).reshape(-1).astype(np.uint32)
    t = np.stack([a, a + 1, a + n + 2, a, a + n + 2, a + n + 1], -1).reshape(-1, 3).astype(np.uint32)
    return p, t


def scene(light_size=1.0, triangles=10_000):
    s = _native.Scene()
    s.add_instance(s.add_mesh(*grid(1, 12.0, 0.0)), np.eye(4))
    n = max(1, int(math.sqrt(triangles / 2)))
    s.add_instance(s.add_mesh(*grid(n, 1.6, 1.0, bump=0.15)), np.eye(4))
    s.set_materials(np.array([[0.8, 0.8, 0.8]], np.float32))
    s.add_light("AREA", translation(0.3, 0.2, 3.0), power=300.0, size=light_size)
    return s


def camera(pixels):
    view = np.eye(4, dtype=np.float32)
    view[2, 3] = -6.0
    f = 1.0 / math.tan(0.5)
    n_, f_ = 0.1, 50.0
    proj = np.array([[f, 0, 0, 0], [0, f, 0, 0], [0, 0, (f_ + n_) / (n_ - f_), 2 * f_ * n_ / (n_ - f_)],
                     [0, 0, -1, 0]], np.float32)
    return _native.Camera(view, proj, pixels, pixels)


def frame_seconds(ctx, s, cam, method, size, repeats):
    ctx.render(s, cam, method=method, shadow_map_size=size)  # warm-up: shaders, uploads
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        ctx.render(s, cam, method=method, shadow_map_size=size)
        times.append(time.perf_counter() - t0)
    return float(np.median(times))


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--methods", default=",".join(METHODS))
    ap.add_argument("--budget", type=float, default=20.0,
                    help="seconds per frame after which a method skips the larger values of a sweep")
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--quick", action="store_true", help="tiny sizes (the smoke test)")
    ap.add_argument("--plot", default=os.path.join(os.path.dirname(HERE), "out", "bench", "bench.png"))
    a = ap.parse_args()

    ctx = _native.Context()
    gpu = "llvmpipe" not in ctx.gl_renderer.lower()
    known = {"HARD", "PCSS", "GBP06", "SSM", "REFERENCE", "NONE"}
    methods = []
    for m in a.methods.split(","):
        try:
            ctx.render(_native.Scene(), camera(4), method=m) if m not in known else None
            methods.append(m)
        except ValueError:
            print(f"(method {m} is not in this build of the engine: skipped)")
        except Exception:
            methods.append(m)
    base_res, base_map = (64, 256) if a.quick else (256, 512)
    sweeps = {
        "light size (m)": [(v, dict(light_size=v)) for v in ((0.25, 1.0) if a.quick else (0.25, 0.5, 1.0, 2.0, 4.0))],
        "triangles": [(v, dict(triangles=v)) for v in ((1_000, 10_000) if a.quick else (10_000, 100_000, 1_000_000))],
        "resolution (px)": [(v, dict(resolution=v)) for v in ((32, 64) if a.quick else (256, 512, 1024, 2048))],
        "shadow map (texels)": [(v, dict(shadow_map=v)) for v in ((128, 256) if a.quick else (512, 1024, 2048, 4096))],
    }
    print(f"device: {ctx.gl_renderer} ({'GPU' if gpu else 'CPU rasteriser: ratios only'})")
    results = {}
    for title, points in sweeps.items():
        table = {m: [] for m in methods}
        for m in methods:
            over = False
            for value, kw in points:
                if over:
                    table[m].append(None)
                    continue
                s = scene(kw.get("light_size", 1.0), kw.get("triangles", 1_000 if a.quick else 10_000))
                t = frame_seconds(ctx, s, camera(kw.get("resolution", base_res)), m,
                                  kw.get("shadow_map", base_map), a.repeats)
                table[m].append(t)
                over = t > a.budget
        base = table[methods[0]][0]
        results[title] = (points, table)
        print(f"\n{title}: frame time / {methods[0]} at {points[0][0]}")
        print(f"{'method':10s}" + "".join(f"{str(v):>12s}" for v, _ in points))
        for m in methods:
            cells = "".join(f"{'skipped':>12s}" if t is None else f"{t / base:11.2f}x" for t in table[m])
            print(f"{m:10s}{cells}")
        if gpu:
            for m in methods:
                print(f"{m:10s}" + "".join(f"{'':>12s}" if t is None else f"{1e3 * t:10.2f}ms" for t in table[m]))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        os.makedirs(os.path.dirname(os.path.abspath(a.plot)), exist_ok=True)
        fig, axes = plt.subplots(1, 4, figsize=(16, 3.8))
        for ax, (title, (points, table)) in zip(axes, results.items()):
            base = table[methods[0]][0]
            for m in methods:
                xs = [v for (v, _), t in zip(points, table[m]) if t is not None]
                ys = [t / base for t in table[m] if t is not None]
                ax.plot(xs, ys, marker="o", label=m)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel(title)
            ax.set_ylabel(f"frame time / {methods[0]}")
            ax.grid(True, which="both", alpha=0.3)
        axes[0].legend()
        fig.suptitle(f"{ctx.gl_renderer}")
        fig.savefig(a.plot, bbox_inches="tight", dpi=100)
        print(f"\nplot: {a.plot}")
    except ImportError:
        print("matplotlib missing: no plot")
    ctx.close()


if __name__ == "__main__":
    main()
