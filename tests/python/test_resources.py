"""Nothing grows with use (needs a GL context): memory, threads and file
descriptors stay flat over many renders in one Context and over 100
Contexts created and closed, each with its EGL context and render thread."""
import os

import numpy as np

from conftest import look_down, occluder_scene


def rss_mb():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    raise RuntimeError("no VmRSS")


def threads():
    return len(os.listdir("/proc/self/task"))


def fds():
    return len(os.listdir("/proc/self/fd"))


def small_frame(native):
    view, proj = look_down(extent=4.0, pixels=32)
    return occluder_scene(native, size=1.0, power=100.0), native.Camera(view, proj, 32, 32)


def test_many_renders_in_one_context_grow_nothing(native, context):
    scene, cam = small_frame(native)
    for method in ("ADAPTIVE", "HARD", "SSM"):  # warm: programs compiled, buffers sized
        context.render(scene, cam, method=method, shadow_map_size=256)
    before = rss_mb(), threads(), fds()
    for i in range(200):
        out = context.render(scene, cam, method=("ADAPTIVE", "HARD", "SSM")[i % 3], shadow_map_size=256)
    assert np.isfinite(out["combined"]).all()
    after = rss_mb(), threads(), fds()
    assert after[0] - before[0] < 20.0, f"memory {before[0]:.0f} -> {after[0]:.0f} MB over 200 renders"
    assert after[1] == before[1] and after[2] == before[2], f"threads, fds {before[1:]} -> {after[1:]}"


def test_contexts_created_and_closed_leak_nothing(native):
    scene, cam = small_frame(native)

    def one():
        ctx = native.Context()
        ctx.render(scene, cam, method="HARD", shadow_map_size=256)
        ctx.close()

    for _ in range(3):  # the driver's own one-time allocations
        one()
    before = rss_mb(), threads(), fds()
    for _ in range(100):
        one()
    after = rss_mb(), threads(), fds()
    # 100 EGL contexts with their render threads, programs and buffers: a
    # leak of any of them per Context would show as megabytes.
    assert after[0] - before[0] < 30.0, f"memory {before[0]:.0f} -> {after[0]:.0f} MB over 100 Contexts"
    assert after[1] == before[1], f"threads {before[1]} -> {after[1]}"
    assert after[2] == before[2], f"file descriptors {before[2]} -> {after[2]}"
