"""Bad input to a render, as a table: each case gets a clear error that names
the setting or object (and the context renders correctly afterwards), or a
correct render with a warning. The scene API's own refusals (arrays, lights,
matrices, materials) are in test_scene_api.py; scene-level cases from
Blender are in tests/blender/test_bad_input.py."""
import warnings

import numpy as np
import pytest

from conftest import occluder_scene, plane, look_down, translation


def scene_with_light(native, light_type="AREA", **light):
    return occluder_scene(native, 0.5, 0.5, light_type, (0.0, 0.0, 3.0), **dict(dict(power=100.0, size=1.0), **light))


def camera(native, w=16, h=12):
    view, proj = look_down(pixels=w)
    return native.Camera(view, proj, w, h)


# (settings, error, words the message must contain)
SETTINGS = [
    (dict(method="FANCY"), ValueError, "method"),
    (dict(method=3), TypeError, "method"),
    (dict(integral="VOLUME"), ValueError, "integral"),
    (dict(device="TPU"), ValueError, "device"),
    (dict(shadow_map_size=8), ValueError, "shadow_map_size"),
    (dict(shadow_map_size=-1), ValueError, "shadow_map_size"),
    (dict(shadow_map_size=2 ** 31), ValueError, "shadow_map_size"),
    (dict(shadow_map_size=2 ** 80), ValueError, "shadow_map_size"),
    (dict(shadow_map_size=1e3), TypeError, "shadow_map_size"),
    (dict(shadow_map_size="2048"), TypeError, "shadow_map_size"),
    (dict(light_samples=0), ValueError, "light_samples"),
    (dict(light_samples=2 ** 40), ValueError, "light_samples"),
    (dict(contour_t=2.0), ValueError, "contour_t"),
    (dict(contour_t=float("nan")), ValueError, "contour_t"),
    (dict(bias=-1.0), ValueError, "bias"),
    (dict(bias=float("inf")), ValueError, "bias"),
    (dict(kernel_threshold=0.0), ValueError, "kernel_threshold"),
    (dict(blend_width=0.9), ValueError, "blend_width"),
    (dict(s_min=-3.0), ValueError, "s_min"),
    (dict(pattern_size=3), ValueError, "pattern_size"),
    (dict(pattern_size=32), ValueError, "pattern_size"),
    (dict(light_split=-1), ValueError, "light_split"),
    (dict(light_split=100), ValueError, "light_split"),
    (dict(threads=-2), ValueError, "threads"),
    (dict(threads=2 ** 40), ValueError, "threads"),
    (dict(fit_to_view="yes"), TypeError, "fit_to_view"),
    (dict(shadow_maps=4), TypeError, "shadow_maps"),
    (dict(debug=[1]), TypeError, "debug"),
    (dict(light_adaptive="no"), TypeError, "light_adaptive"),
    (dict(s_min=float("nan")), ValueError, "s_min"),
    (dict(kernel_threshold=1e9), ValueError, "kernel_threshold"),
    (dict(integral=None), TypeError, "integral"),
]


@pytest.mark.parametrize("settings, error, words", SETTINGS, ids=[next(iter(c[0])) + "=" + repr(next(iter(c[0].values())))[:12]
                                                                  for c in SETTINGS])
def test_bad_settings_are_refused_by_name(native, context, settings, error, words):
    s, cam = scene_with_light(native), camera(native)
    with pytest.raises(error, match=words):
        context.render(s, cam, **settings)
    # The context is unharmed: the next frame renders.
    assert context.render(s, cam)["visibility"].shape == (12, 16)


def test_huge_images_are_refused_or_render_without_running_out_of_memory(native, context):
    view, proj = look_down(pixels=64)
    s = scene_with_light(native)
    with pytest.raises(ValueError, match="resolution|too large|maximum"):
        context.render(s, native.Camera(view, proj, 100000, 100000))
    # 10000^2 is either refused by name or renders; never an OOM kill.
    try:
        out = context.render(s, native.Camera(view, proj, 10000, 10000), method="HARD", shadow_map_size=64)
        assert out["visibility"].shape == (10000, 10000)
    except (ValueError, MemoryError, RuntimeError) as e:
        assert "resolution" in str(e) or "memory" in str(e).lower() or "maximum" in str(e)
    assert context.render(s, camera(native))["visibility"].shape == (12, 16)


def test_a_soft_map_too_large_for_memory_fails_cleanly(native, context):
    s, cam = scene_with_light(native), camera(native)
    try:
        context.render(s, cam, method="SSM", shadow_map_size=16384, device="GPU")
    except (RuntimeError, MemoryError, ValueError) as e:
        assert "memory" in str(e).lower() or "shadow_map_size" in str(e)
    # The driver's own report of it is the only GL message (taken here, so
    # that the suite's check for GL errors sees none after it).
    assert all("OUT_OF_MEMORY" in m for m in context.debug_messages())
    assert context.render(s, cam)["visibility"].shape == (12, 16)


# Scenes that render, with a warning that says what was left out.
WARNED = [
    ("an empty scene", lambda native: native.Scene(), "empty|no geometry|nothing"),
    ("no lights", lambda native: scene_without_light(native), "light"),
    ("a light below every receiver", lambda native: scene_light_below(native), None),
]


def scene_without_light(native):
    s = native.Scene()
    p, t = plane()
    s.add_instance(s.add_mesh(p, t), np.eye(4))
    return s


def scene_light_below(native):
    s = native.Scene()
    p, t = plane()
    s.add_instance(s.add_mesh(p, t), np.eye(4))
    s.add_light("AREA", translation(0, 0, -3), power=100.0, size=1.0)
    return s


@pytest.mark.parametrize("name, make, words", WARNED, ids=[w[0] for w in WARNED])
def test_degenerate_scenes_render_with_a_warning(native, context, name, make, words):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        out = context.render(make(native), camera(native))
    assert np.isfinite(out["combined"]).all()
    if words:
        assert any(__import__("re").search(words, str(w.message), __import__("re").I) for w in caught), \
            [str(w.message) for w in caught]
    else:
        assert float(out["combined"][..., :3].max()) == 0.0  # the light faces away: black


@pytest.mark.parametrize("light_type, light", [
    ("AREA", dict(size=1e-7)),
    ("POINT", dict(radius=0.0)),
    ("SPOT", dict(spot_size=3.14, radius=0.1)),
    ("SUN", dict(angle=0.0)),
    ("SUN", dict(angle=3.14159)),
])
def test_extreme_lights_render_finite_images(native, context, light_type, light):
    s = scene_with_light(native, light_type, **light)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        out = context.render(s, camera(native))
    if light_type == "SUN" and light["angle"] > 3.0:  # wider than a map can represent: said so
        assert any("wider than a shadow map can represent" in str(w.message) for w in caught)
    assert np.isfinite(out["combined"]).all() and np.isfinite(out["visibility"]).all()
    assert (out["visibility"] >= 0.0).all() and (out["visibility"] <= 1.0).all()


def test_a_camera_with_a_tiny_near_plane_keeps_its_geometry(native, context):
    """Clip start 1e-6: the plane must not vanish (or the render refuses it by name)."""
    view = np.eye(4, dtype=np.float32)
    view[2, 3] = -1.0
    n, f = 1e-6, 100.0
    t = n * 0.5
    proj = np.array([[n / t, 0, 0, 0], [0, n / t, 0, 0],
                     [0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)], [0, 0, -1, 0]], np.float32)
    s = scene_with_light(native)
    try:
        out = context.render(s, native.Camera(view, proj, 16, 12), depth=True)
    except ValueError as e:
        assert "near" in str(e) or "clip" in str(e)
        return
    assert out["stats"]["counters"]["covered_pixels"] == 16 * 12
