"""The two backends on every bundled scene, through F12 in Blender: the GPU
backend (compute shaders) and the CPU backend (native/cpu) render the same
Visibility pass, and the stats file names the backend that ran. At the
suite's 160x120 with 512^2 maps so that the GPU backend runs in seconds on
llvmpipe."""
import json

import bpy
import numpy as np
import pytest

from conftest import BUNDLED, open_scene, render_engine


def render_on(tmp_path, device, method):
    sc = bpy.context.scene
    sc.adaptive_ssm.device = device
    sc.adaptive_ssm.shadow_map_size = 512
    stats = str(tmp_path / f"stats_{device}.json")
    layers = render_engine(tmp_path, method, stats=stats)
    return layers, json.load(open(stats))


@pytest.mark.parametrize("name", BUNDLED)
def test_cpu_and_gpu_backends_render_the_same_visibility(tmp_path, name):
    open_scene(name)
    method = "ADAPTIVE"
    gpu, gpu_stats = render_on(tmp_path, "GPU", method)
    gpu_v = gpu["Visibility"][..., 0].copy()
    cpu, cpu_stats = render_on(tmp_path, "CPU", method)
    cpu_v = cpu["Visibility"][..., 0]
    assert gpu_stats["backend"] == "GPU" and cpu_stats["backend"] == "CPU"
    assert cpu_stats["settings"]["device"] == "CPU"
    assert gpu_stats["raster_backend"] == cpu_stats["raster_backend"]  # one G-buffer and map for both (raster_device AUTO)
    d = np.abs(gpu_v - cpu_v)
    print(f"{name}: {int((d > 1e-4).sum())} of {d.size} pixels differ by over 1e-4, largest {d.max():.2e}")
    # Stated bound: 1e-4 on all but 0.5% of the pixels (float on the GPU,
    # double on the CPU: a receiver on a kernel or pattern threshold can
    # fall either way), and the mean within 1e-3.
    assert (d > 1e-4).mean() <= 0.005
    assert abs(float(np.mean(gpu_v - cpu_v))) < 1e-3


def test_threads_follow_blenders_render_threads(tmp_path):
    """Performance > Threads: a fixed count is the CPU backend's, Auto-detect
    every core; AUTO (the default device) picks the CPU backend on a software
    rasteriser."""
    import os
    from adaptive_ssm import session
    open_scene("contact")
    sc = bpy.context.scene
    assert sc.adaptive_ssm.device == "AUTO"
    stats = str(tmp_path / "stats.json")
    render_engine(tmp_path, "ADAPTIVE", stats=stats)
    assert json.load(open(stats))["backend"] == ("CPU" if session.shared_context().software_gl else "GPU")
    sc.adaptive_ssm.device = "CPU"
    sc.render.threads_mode = "FIXED"
    sc.render.threads = 1
    render_engine(tmp_path, "ADAPTIVE", stats=stats)
    fixed = json.load(open(stats))
    assert fixed["counters"]["threads"] == 1 and fixed["settings"]["threads"] == 1
    sc.render.threads_mode = "AUTO"
    render_engine(tmp_path, "ADAPTIVE", stats=stats)
    auto = json.load(open(stats))
    assert auto["settings"]["threads"] == 0 and auto["counters"]["threads"] == len(os.sched_getaffinity(0))
