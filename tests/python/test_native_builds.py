"""The native module's builds for newer x86-64 levels (native_builds.py,
CMakeLists.txt): which one loads, and that they all give the same bits."""
import json
import os
import subprocess
import sys

import pytest

from adaptive_ssm import native_builds
from conftest import look_down, occluder_scene

HERE = os.path.dirname(os.path.abspath(__file__))
STAGED = os.path.dirname(native_builds.__file__)


def built(module):
    return any(f.startswith(module + ".") and f.endswith(".so") for f in os.listdir(STAGED))


def test_the_newest_level_the_cpu_runs_is_tried_first():
    every = lambda level: True  # noqa: E731
    assert native_builds.pick(every) == ["_native_v4", "_native_v3", "_native"]
    assert native_builds.pick(lambda level: level != "x86-64-v4") == ["_native_v3", "_native"]
    assert native_builds.pick(lambda level: False) == ["_native"]
    # A cap rules the newer levels out, whatever the CPU runs.
    assert native_builds.pick(every, "x86-64-v3") == ["_native_v3", "_native"]
    assert native_builds.pick(every, "x86-64") == ["_native"]
    with pytest.raises(ValueError, match="ASSM_CPU_LEVEL must be one of"):
        native_builds.pick(every, "x86-64-v9")


def test_the_loaded_build_is_the_newest_there_that_the_cpu_runs(native):
    expected = next(level for level, module in native_builds.LEVELS
                    if module == "_native" or (native_builds.cpu_supports(level) and built(module)))
    assert native.cpu_level == expected
    out = native.Context().render(occluder_scene(native), native.Camera(*look_down(), 16, 16), method="HARD")
    assert out["stats"]["cpu_level"] == expected


# Renders in a process capped at a level: every CPU-backend method on scenes
# with soft shadows from each kind of light, the visibility's digest each.
DIGESTS = r"""
import hashlib, json, sys
import numpy as np
sys.path.insert(0, %r)
from conftest import look_down, occluder_scene
from adaptive_ssm import native_builds
n = native_builds.load()
ctx = n.Context()
cam = n.Camera(*look_down(extent=3.0), 48, 48)
lights = [dict(light_type="AREA", size=1.2, size_y=0.7), dict(light_type="AREA", shape="DISK", size=1.0),
          dict(light_type="POINT", radius=0.3), dict(light_type="SPOT", radius=0.2, spot_size=1.5)]
digests = {}
for k, light in enumerate(lights):
    for method in ["ADAPTIVE", "SSM", "GBP06", "PCSS", "HARD"]:
        out = ctx.render(occluder_scene(n, **light), cam, method=method, device="CPU", shadow_map_size=512)
        v = np.ascontiguousarray(out["visibility"], dtype=np.float32)
        digests[f"{k}_{method}"] = hashlib.sha1(v.tobytes()).hexdigest()
print(json.dumps({"level": n.cpu_level, "digests": digests}))
""" % HERE


def digests(level):
    env = dict(os.environ, ASSM_CPU_LEVEL=level)
    out = subprocess.run([sys.executable, "-c", DIGESTS], capture_output=True, text=True, timeout=600, cwd=HERE,
                         env=env)
    assert out.returncode == 0, out.stderr[-2000:]
    return json.loads(out.stdout.strip().splitlines()[-1])


LEVELS = [(level, module) for level, module in native_builds.LEVELS if module != "_native"]


@pytest.mark.parametrize("level, module", LEVELS, ids=[level for level, _ in LEVELS])
def test_every_build_gives_the_baseline_s_bits(level, module):
    if not built(module) or not native_builds.cpu_supports(level):
        pytest.skip(f"{module} is not built, or this CPU does not run {level}")
    base, newer = digests("x86-64"), digests(level)
    assert base["level"] == "x86-64" and newer["level"] == level
    assert newer["digests"] == base["digests"]
    # The scenes have penumbrae: the soft methods' images are not all alike.
    assert len(set(base["digests"].values())) > 4
