"""Area lights of every reach and size (needs a GL context): a light shines
over its whole hemisphere, wider than one shadow map (76 degrees off its
axis), so receivers beyond it get a rim map and a receiver that no map holds
is never counted lit; and a light shrunk to a point converges to the point
limit instead of losing its irradiance to float rounding."""
import numpy as np
import pytest

from conftest import look_down, plane, translation

METHODS = ["HARD", "SSM", "ADAPTIVE", "PCSS", "GBP06", "REFERENCE"]
DEVICES = ["CPU", "GPU"]


def box(lo, hi):
    """A closed axis-aligned box: 8 corners, 12 triangles."""
    c = np.array([[(hi if k & 1 else lo)[0], (hi if k & 2 else lo)[1], (hi if k & 4 else lo)[2]] for k in range(8)],
                 np.float32)
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    t = np.array([tri for a, b, c_, d in quads for tri in ((a, b, c_), (a, c_, d))], np.uint32)
    return c, t


def scene_with(native, meshes, light_z, size=0.3):
    s = native.Scene()
    for p, t in meshes:
        s.add_instance(s.add_mesh(p, t), np.eye(4))
    s.set_materials(np.array([[0.8, 0.8, 0.8]], np.float32))
    s.add_light("AREA", translation(0.0, 0.0, light_z), power=200.0, size=size, name="Inside")
    return s


def floor_x(pixels, extent):
    """World x of each image column of look_down(extent, pixels)."""
    return -extent / 2 + (np.arange(pixels) + 0.5) * extent / pixels


@pytest.mark.parametrize("light_z", [0.9, 0.5])
@pytest.mark.parametrize("device", DEVICES)
@pytest.mark.parametrize("method", METHODS)
def test_a_light_inside_a_closed_box_leaves_the_outside_dark(native, context, method, device, light_z):
    """A light inside a closed 2 m x 2 m x 1 m room on a 20 m floor: the
    floor outside reaches 76 degrees off the light's axis 4 light heights
    out, and the rim map's 86 degrees 16 out (light_z 0.5: the image's
    corners). Away from the walls' feet, where a shadow map's depth bias
    lets some light under a thin wall."""
    s = scene_with(native, [plane(), box((-1.0, -1.0, 0.0), (1.0, 1.0, 1.0))], light_z)
    extent, pixels = 12.0, 48
    view, proj = look_down(extent=extent, pixels=pixels, height=5.0)
    r = context.render(s, native.Camera(view, proj, pixels, pixels), method=method, device=device,
                       shadow_map_size=1024, light_samples=16, light_split=1)
    x = floor_x(pixels, extent)
    outside = (np.abs(x)[None, :] > 1.5) | (np.abs(x)[:, None] > 1.5)
    assert r["combined"][..., :3][outside].max() == 0.0, r["stats"]["warnings"]
    lit = r["visibility"][outside] > 0.0
    assert not lit.any(), f"{lit.sum()} outside pixels counted lit"


@pytest.mark.parametrize("device", DEVICES)
@pytest.mark.parametrize("method", ["HARD", "ADAPTIVE", "REFERENCE"])
def test_a_rim_map_shadows_receivers_beyond_76_degrees(native, context, method, device):
    """A light 0.5 m above the floor and a 0.45 m wall 2.5 m from its axis
    (76 degrees is 2 m away): the wall's shadow, from 2.6 m out to the
    floor's edge, is in the rim map; the other side of the light is lit as
    far out."""
    wall = box((2.5, -2.0, 0.0), (2.6, 2.0, 0.45))
    s = scene_with(native, [plane(), wall], 0.5, size=0.02)
    extent, pixels = 12.0, 96
    view, proj = look_down(extent=extent, pixels=pixels, height=5.0)
    r = context.render(s, native.Camera(view, proj, pixels, pixels), method=method, device=device,
                       shadow_map_size=2048, light_samples=16, light_split=1)
    x = floor_x(pixels, extent)
    row = r["visibility"][pixels // 2]
    shadow = (x > 3.0) & (x < 5.8)
    across = (x < -3.0) & (x > -5.8)
    assert row[shadow].max() < 0.1, row[shadow]
    assert row[across].min() > 0.9, row[across]
    if method != "REFERENCE":
        assert r["stats"]["counters"]["shadow_maps"] == 2  # the centre and its rim


@pytest.mark.parametrize("device", DEVICES)
def test_a_shrinking_area_light_converges_to_its_point_limit(native, context, device):
    """The same power from 1 cm down to 1e-6 m, 4 m over a floor with an
    occluder: the image stops changing (the point limit), and the shadow
    is the hard one."""
    images = {}
    for size in [1e-2, 1e-4, 1e-6]:
        s = native.Scene()
        p, t = plane()
        s.add_instance(s.add_mesh(p, t), np.eye(4))
        q, u = plane(size=0.3, z=3.0)  # above the camera: its shadow is in view
        s.add_instance(s.add_mesh(q, u), np.eye(4))
        s.set_materials(np.array([[0.8, 0.8, 0.8]], np.float32))
        s.add_light("AREA", translation(0.3, 0.2, 4.0), power=100.0, size=size)
        view, proj = look_down(extent=3.0, pixels=32, height=2.0)
        cam = native.Camera(view, proj, 32, 32)
        images[size] = context.render(s, cam, method="ADAPTIVE", device=device, shadow_map_size=1024)
    hard = context.render(s, cam, method="HARD", device=device, shadow_map_size=1024)
    lit = images[1e-2]["visibility"] == 1.0
    assert 100 < lit.sum() < lit.size - 100, "the occluder's shadow must be in view"
    for size in [1e-4, 1e-6]:
        np.testing.assert_allclose(images[size]["combined"][lit], images[1e-2]["combined"][lit], rtol=1e-4)
        v = images[size]["visibility"]
        assert np.isfinite(v).all() and v.min() >= 0.0 and v.max() <= 1.0
        assert (np.abs(v - hard["visibility"]) > 0.5).mean() < 0.01, size


def test_receivers_beyond_every_map_are_named_in_a_warning(native, context):
    """A 1000 m light 3 m over the floor, split 4x4: its parts' maps see the
    receivers from at least 89 degrees off, beyond the rim; they are left
    unlit, and the render says so. Split 3x3 (the automatic split's most),
    the centre part is right over them and brings nearly all the light."""
    s = native.Scene()
    p, t = plane()
    s.add_instance(s.add_mesh(p, t), np.eye(4))
    s.set_materials(np.array([[0.8, 0.8, 0.8]], np.float32))
    s.add_light("AREA", translation(0.0, 0.0, 3.0), power=1e8, size=1000.0, name="Sky")
    view, proj = look_down(extent=4.0, pixels=16, height=1.0)
    with pytest.warns(UserWarning, match="'Sky': receivers more than 86 degrees"):
        out = context.render(s, native.Camera(view, proj, 16, 16), method="ADAPTIVE", light_split=4)
    assert out["visibility"].max() < 1e-5  # the parts' sum, to rounding
    with pytest.warns(UserWarning, match="'Sky': receivers more than 86 degrees"):
        auto = context.render(s, native.Camera(view, proj, 16, 16), method="ADAPTIVE")
    assert auto["stats"]["counters"]["light_parts"] == 9
    assert auto["visibility"].min() > 0.999
