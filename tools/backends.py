"""Both backends on random scenes never seen before (a check, not a test):
a floor, boxes and spheres at random, one light of a random type and size
and a random perspective camera; each scene rendered with a random method
on the CPU backend with all threads and with 1, and on the GPU backend.
Reports, per scene, what differs: the visibility outside [0, 1] or not
finite, a thread count that changes a bit, the GPU's visibility more than
--tolerance from the CPU's (the largest difference, where, and how many
pixels), and GL debug messages. Scenes are numbered by their seed, so any
one renders again with --first N --count 1. Run through tools/backends.sh."""
import argparse
import math
import time
import warnings

import numpy as np

from adaptive_ssm import native_builds

native = native_builds.load()


def look_at(eye, target, up=(0, 0, 1)):
    """The view matrix (row-major) of an eye looking at target."""
    eye, target, up = (np.array(v, np.float64) for v in (eye, target, up))
    f = (target - eye) / np.linalg.norm(target - eye)
    if abs(np.dot(f, up)) > 0.99:
        up = np.array([0.0, 1.0, 0.0])
    s = np.cross(f, up)
    s /= np.linalg.norm(s)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, np.cross(s, f), -f
    m[:3, 3] = -m[:3, :3] @ eye
    return m.astype(np.float32)


def perspective(fov, aspect, n=0.1, f=100.0):
    t = 1 / math.tan(fov / 2)
    return np.array([[t / aspect, 0, 0, 0], [0, t, 0, 0], [0, 0, (f + n) / (n - f), 2 * f * n / (n - f)],
                     [0, 0, -1, 0]], np.float32)


def box():
    """The cube [-1, 1]^3."""
    p = np.array([[x, y, z] for z in (-1, 1) for y in (-1, 1) for x in (-1, 1)], np.float32)
    t = np.array([[0, 2, 1], [1, 2, 3], [4, 5, 6], [5, 7, 6], [0, 1, 4], [1, 5, 4],
                  [2, 6, 3], [3, 6, 7], [0, 4, 2], [2, 4, 6], [1, 3, 5], [3, 7, 5]], np.uint32)
    return p, t


def sphere(n=8):
    """A unit UV sphere of n rings (its poles' triangles are degenerate)."""
    ps, ts = [], []
    for i in range(n + 1):
        th = math.pi * i / n
        for j in range(2 * n):
            ph = 2 * math.pi * j / (2 * n)
            ps.append([math.sin(th) * math.cos(ph), math.sin(th) * math.sin(ph), math.cos(th)])
    for i in range(n):
        for j in range(2 * n):
            a, b = i * 2 * n + j, i * 2 * n + (j + 1) % (2 * n)
            c, d = a + 2 * n, b + 2 * n
            ts += [[a, c, b], [b, c, d]]
    return np.array(ps, np.float32), np.array(ts, np.uint32)


def rot(rng):
    """A uniformly random rotation (from a random unit quaternion)."""
    q = rng.normal(size=4)
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def make(rng):
    """A random scene, camera and light description from the generator."""
    s = native.Scene()
    h = 10.0
    fp = np.array([[-h, -h, 0], [h, -h, 0], [h, h, 0], [-h, h, 0]], np.float32)
    s.add_instance(s.add_mesh(fp, np.array([[0, 1, 2], [0, 2, 3]], np.uint32)), np.eye(4, dtype=np.float32))
    bp, bt = box(); sp, st = sphere(int(rng.integers(4, 12)))
    mb, ms = s.add_mesh(bp, bt), s.add_mesh(sp, st)
    for _ in range(int(rng.integers(1, 6))):
        m = np.eye(4, dtype=np.float32)
        sc = rng.uniform(0.05, 1.2, size=3)
        m[:3, :3] = (rot(rng) * sc).astype(np.float32)
        m[:3, 3] = [rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0.0, 2.5)]
        s.add_instance(mb if rng.random() < 0.5 else ms, m)
    s.set_materials(np.array([[0.8, 0.8, 0.8]], np.float32))
    kind = rng.choice(["AREA", "AREA", "POINT", "SPOT", "SUN"])
    pos = np.array([rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(2.5, 7)])
    target = np.array([rng.uniform(-1, 1), rng.uniform(-1, 1), 0.0])
    lm = np.linalg.inv(look_at(pos, target)).astype(np.float32)  # the light shines along its -Z
    desc = dict(type=kind)
    if kind == "AREA":
        shape = str(rng.choice(["SQUARE", "RECTANGLE", "DISK", "ELLIPSE"]))
        desc.update(shape=shape, size=float(rng.uniform(0.05, 4)), size_y=float(rng.uniform(0.05, 4)))
        s.add_light("AREA", lm, power=300.0, name="light", **{k: v for k, v in desc.items() if k != "type"})
    elif kind == "POINT":
        desc.update(radius=float(rng.uniform(0.0, 1.0)))
        s.add_light("POINT", lm, power=300.0, name="light", radius=desc["radius"])
    elif kind == "SPOT":
        desc.update(radius=float(rng.uniform(0.0, 0.8)), spot_size=float(rng.uniform(0.3, 2.5)), spot_blend=float(rng.uniform(0, 1)))
        s.add_light("SPOT", lm, power=300.0, name="light", radius=desc["radius"], spot_size=desc["spot_size"], spot_blend=desc["spot_blend"])
    else:
        desc.update(angle=float(rng.uniform(0.0, 0.5)))
        s.add_light("SUN", lm, power=3.0, name="light", angle=desc["angle"])
    eye = np.array([rng.uniform(-8, 8), rng.uniform(-8, 8), rng.uniform(1, 8)])
    W, H = int(rng.integers(48, 97)), int(rng.integers(48, 97))
    cam = native.Camera(look_at(eye, [0, 0, 0.5]), perspective(rng.uniform(0.5, 1.3), W / H), W, H)
    return s, cam, desc


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--first", type=int, default=0, help="the first scene's seed")
    ap.add_argument("--count", type=int, default=30, help="how many scenes")
    ap.add_argument("--seeds", help="these scenes instead, comma-separated (for example 153,363)")
    ap.add_argument("--tolerance", type=float, default=1e-4, help="largest CPU-GPU visibility difference accepted")
    ap.add_argument("--no-gpu", action="store_true", help="the CPU backend only (the GPU backend is slow on llvmpipe)")
    a = ap.parse_args()
    try:
        seeds = [int(s) for s in a.seeds.split(",")] if a.seeds else list(range(a.first, a.first + a.count))
    except ValueError:
        ap.error(f"--seeds takes whole numbers separated by commas, not {a.seeds!r}")
    ctx = native.Context(debug=True)
    named = ", ".join(map(str, seeds)) if a.seeds else f"{a.first} to {a.first + a.count - 1}"
    print(f"device: {ctx.gl_renderer}; seeds {named}", flush=True)
    flagged = 0
    for seed in seeds:
        rng = np.random.default_rng(seed)
        scene, camera, light = make(rng)
        method = str(rng.choice(["ADAPTIVE", "ADAPTIVE", "SSM", "GBP06", "PCSS", "HARD"]))
        kw = dict(method=method, shadow_map_size=int(rng.choice([256, 512])))
        start = time.perf_counter()
        problems = []
        with warnings.catch_warnings(record=True) as seen:
            warnings.simplefilter("always")
            # The spheres' poles are degenerate triangles, which the scene skips with a warning.
            warnings.filterwarnings("ignore", message=".*degenerate triangles skipped")
            cpu = ctx.render(scene, camera, device="CPU", **kw)
            one = ctx.render(scene, camera, device="CPU", threads=1, **kw)
            gpu = None if a.no_gpu else ctx.render(scene, camera, device="GPU", **kw)
        v = cpu["visibility"]
        if not np.isfinite(v).all() or v.min() < 0.0 or v.max() > 1.0:
            problems.append("visibility outside [0, 1]")
        if not np.array_equal(v, one["visibility"]):
            problems.append(f"1 thread differs by {np.abs(v - one['visibility']).max():.2e}")
        if gpu is not None:
            d = np.abs(gpu["visibility"] - v)
            if d.max() > a.tolerance:
                y, x = np.unravel_index(int(np.argmax(d)), d.shape)
                problems.append(f"GPU differs by {d.max():.2e} at row {y} column {x} "
                                f"({int((d > a.tolerance).sum())} pixels past {a.tolerance:g})")
        notes = sorted({str(w.message)[:100] for w in seen})
        messages = ctx.debug_messages()
        if messages:
            problems.append(f"GL: {messages[:2]}")
        flagged += bool(problems)
        print(f"{seed:5d} {method:8s} {kw['shadow_map_size']:4d}^2 {light} {time.perf_counter() - start:6.1f} s "
              + ("; ".join(problems) if problems else "ok") + (f" (warned: {'; '.join(notes)})" if notes else ""),
              flush=True)
    print(f"{flagged} of {len(seeds)} scenes flagged")


if __name__ == "__main__":
    main()
