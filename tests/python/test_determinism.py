"""The same frame is bit-identical, for every method on both backends:
twice in one process, and in a second process (REFERENCE's light samples
come from a fixed seed)."""
import hashlib
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import look_down, occluder_scene

HERE = os.path.dirname(os.path.abspath(__file__))
METHODS = ["HARD", "PCSS", "GBP06", "SSM", "ADAPTIVE", "REFERENCE"]
CASES = [(m, d) for m in METHODS for d in ("CPU", "GPU")]


def scene(native):
    return occluder_scene(native, 0.6, 0.4, "AREA", (0.2, 0.1, 2.0), power=150.0, size=1.2)


def frame_digest(native, context, method, device):
    view, proj = look_down(pixels=48)
    out = context.render(scene(native), native.Camera(view, proj, 48, 36), method=method, device=device,
                         shadow_map_size=256, light_samples=64)
    h = hashlib.sha256()
    for key in ("combined", "visibility"):
        h.update(np.ascontiguousarray(out[key]).tobytes())
    return h.hexdigest()


@pytest.mark.parametrize("method, device", CASES, ids=[f"{m}_{d}" for m, d in CASES])
def test_a_frame_is_bit_identical_in_one_process(native, context, method, device):
    assert frame_digest(native, context, method, device) == frame_digest(native, context, method, device)


def test_frames_are_bit_identical_across_processes(native, context):
    here = {f"{m}_{d}": frame_digest(native, context, m, d) for m, d in CASES}
    code = ("import sys; sys.path.insert(0, %r); import conftest, test_determinism as t; "
            "from adaptive_ssm import native_builds; n = native_builds.load(); c = n.Context(); "
            "print({f'{m}_{d}': t.frame_digest(n, c, m, d) for m, d in t.CASES})" % HERE)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600, cwd=HERE)
    assert out.returncode == 0, out.stderr[-2000:]
    there = eval(out.stdout.strip().splitlines()[-1])  # a dict literal of hex strings
    assert there == here
