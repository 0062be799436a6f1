"""Makes the add-on staged by the build (build/addon: the module beside links
to the add-on's files) importable, so `adaptive_ssm._native` loads without
Blender, and the tools' package (tools/lib/assm_tools)."""
import os
import sys

# ASSM_ADDON_ROOT: another build's staged add-on (tools/sanitize.sh: build-sanitize/addon).
ADDON_ROOT = os.environ.get("ASSM_ADDON_ROOT") or os.path.join(os.path.dirname(__file__), "..", "..", "build", "addon")
sys.path.insert(0, os.path.abspath(ADDON_ROOT))
sys.path.insert(0, os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", "tools", "lib")))

import numpy as np
import pytest


@pytest.fixture(scope="session")
def native():
    """The native module in the build this CPU runs, as the add-on loads it."""
    from adaptive_ssm import native_builds
    return native_builds.load()


@pytest.fixture(scope="session")
def context(native):
    """One debug context for the session; each test checks it logged nothing."""
    return native.Context(debug=True)


@pytest.fixture(autouse=True)
def no_gl_messages(request):
    yield
    if "context" in request.fixturenames:
        ctx = request.getfixturevalue("context")
        assert ctx.debug_messages() == []


def plane(size=20.0, z=0.0):
    h = size / 2
    p = np.array([[-h, -h, z], [h, -h, z], [h, h, z], [-h, h, z]], np.float32)
    t = np.array([[0, 1, 2], [0, 2, 3]], np.uint32)
    return p, t


def look_down(extent=4.0, pixels=32, height=1.0):
    """Orthographic camera above the origin looking down -Z (row-major)."""
    view = np.eye(4, dtype=np.float32)
    view[2, 3] = -height
    e = extent / 2
    n, f = 0.01, 10.0
    proj = np.array([[1 / e, 0, 0, 0], [0, 1 / e, 0, 0],
                     [0, 0, -2 / (f - n), -(f + n) / (f - n)], [0, 0, 0, 1]], np.float32)
    return view, proj


def occluder_scene(native, occluder_size=1.0, occluder_z=0.8, light_type="AREA", light_at=(0.0, 0.0, 3.0), **light):
    """A 20 m floor, a square occluder above it and one light (keywords of add_light)."""
    s = native.Scene()
    p, t = plane()
    s.add_instance(s.add_mesh(p, t), np.eye(4))
    q, u = plane(size=occluder_size, z=occluder_z)
    s.add_instance(s.add_mesh(q, u), np.eye(4))
    s.set_materials(np.array([[0.8, 0.8, 0.8]], np.float32))
    s.add_light(light_type, translation(*light_at), **light)
    return s


def translation(x, y, z):
    m = np.eye(4, dtype=np.float32)
    m[:3, 3] = (x, y, z)
    return m
