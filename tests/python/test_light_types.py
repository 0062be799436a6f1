"""Soft shadows of point, spot and sun lights through the module."""
import numpy as np
import pytest

from conftest import plane, look_down, translation


def box_mesh(cx, cy, z0, z1, h):
    p = np.array([[cx + sx * h, cy + sy * h, z] for z in (z0, z1) for sx, sy in
                  ((-1, -1), (1, -1), (1, 1), (-1, 1))], np.float32)
    faces = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4),
             (1, 2, 6), (1, 6, 5), (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7)]
    return p, np.array(faces, np.uint32)


def point_scene(native, radius=0.2):
    """A point light 1.5 m above a floor; the -Z cube face sees the floor
    where |x|, |y| < 1.5: boxes cast shadows across that border."""
    s = native.Scene()
    p, t = plane(size=12.0)
    s.add_instance(s.add_mesh(p, t), np.eye(4))
    for cx, cy in ((1.2, 0.1), (-0.2, -1.25), (-1.1, 1.1)):
        s.add_instance(s.add_mesh(*box_mesh(cx, cy, 0.55, 0.75, 0.15)), np.eye(4), camera_visible=False)
    s.add_light("POINT", translation(0, 0, 1.5), power=200.0, radius=radius, name="Bulb")
    return s


def cube_face(d):
    a = np.abs(d)
    face = np.where((a[..., 0] >= a[..., 1]) & (a[..., 0] >= a[..., 2]), np.where(d[..., 0] >= 0, 0, 1),
                    np.where(a[..., 1] >= a[..., 2], np.where(d[..., 1] >= 0, 2, 3), np.where(d[..., 2] >= 0, 4, 5)))
    return face


def test_point_light_has_no_seam_at_cube_face_borders(native, context):
    n = 200
    view, proj = look_down(extent=6.0, pixels=n, height=4.0)
    out = context.render(point_scene(native), native.Camera(view, proj, n, n), shadow_map_size=512,
                         position=True)
    v = out["visibility"]
    face = cube_face(out["position"] - np.array([0, 0, 1.5], np.float32))
    jumps, local = [], []
    for axis in (0, 1):
        f, vv = np.moveaxis(face, axis, 0), np.moveaxis(v, axis, 0)
        # Pairs (i, i+1) across a face border, and the same-face pairs just before and after.
        border = f[1:-2] != f[2:-1]
        same = (f[:-3] == f[1:-2]) & (f[2:-1] == f[3:])
        k = border & same
        jumps.append(np.abs(vv[2:-1] - vv[1:-2])[k])
        local.append(np.maximum(np.abs(vv[1:-2] - vv[:-3]), np.abs(vv[3:] - vv[2:-1]))[k])
    jump, near = np.concatenate(jumps), np.concatenate(local)
    penumbra = near > 0.005
    print(f"{jump.size} border pairs, {penumbra.sum()} in penumbrae: largest jump {jump.max():.4f}, "
          f"largest jump over the neighbours' variation {np.max(jump - near):+.4f}")
    assert penumbra.sum() > 30, "the shadows should cross the face borders"
    # No discontinuity larger than the neighbouring pixels' variation (plus
    # float noise).
    assert np.all(jump <= 1.5 * near + 0.01)


def test_point_light_shadows_surround_it(native, context):
    """Every cube face shades its receivers: boxes on all sides cast shadows,
    and the soft ones are soft."""
    n = 96
    view, proj = look_down(extent=6.0, pixels=n, height=4.0)
    soft = context.render(point_scene(native), native.Camera(view, proj, n, n), shadow_map_size=256)
    hard = context.render(point_scene(native, radius=0.0), native.Camera(view, proj, n, n), shadow_map_size=256)
    for out in (soft, hard):
        v = out["visibility"]
        assert (v[:, : n // 2] < 0.5).any() and (v[:, n // 2:] < 0.5).any()
        assert (v[: n // 2] < 0.5).any() and (v[n // 2:] < 0.5).any()
    # The sized light's penumbrae hold values between 0 and 1; the radius-0 one is hard.
    assert ((soft["visibility"] > 0.1) & (soft["visibility"] < 0.9)).sum() > 50
    assert ((hard["visibility"] > 0.01) & (hard["visibility"] < 0.99)).sum() == 0
    assert out["light_names"] == ["Bulb"] and len(out["light_visibility"]) == 1


@pytest.mark.parametrize("kind", ["SPOT", "SUN"])
def test_spot_and_sun_penumbrae_grow_with_the_light_size(native, context, kind):
    def partly(size):
        s = native.Scene()
        p, t = plane(size=12.0)
        s.add_instance(s.add_mesh(p, t), np.eye(4))
        s.add_instance(s.add_mesh(*box_mesh(0.0, 0.0, 0.8, 1.0, 0.3)), np.eye(4), camera_visible=False)
        if kind == "SPOT":
            s.add_light("SPOT", translation(0, 0, 2.5), power=500.0, radius=size, spot_size=2.0)
        else:
            s.add_light("SUN", np.eye(4, dtype=np.float32), power=3.0, angle=size)
        view, proj = look_down(extent=3.0, pixels=64, height=3.0)
        v = context.render(s, native.Camera(view, proj, 64, 64), shadow_map_size=512)["visibility"]
        return int(((v > 0.05) & (v < 0.95)).sum()), v
    small, v_small = partly(0.05 if kind == "SPOT" else 0.03)
    large, v_large = partly(0.4 if kind == "SPOT" else 0.3)
    assert v_small[32, 32] < 0.05 and v_large[32, 32] < 0.5  # under the box
    assert large > 2 * small > 0
