"""Rendering through the module on the machine's EGL (llvmpipe without a GPU)."""
import math
import warnings

import numpy as np
import pytest

from conftest import plane, look_down, translation


def simple_scene(native, occluder=True):
    s = native.Scene()
    p, t = plane()
    s.add_instance(s.add_mesh(p, t), np.eye(4))
    if occluder:
        p2, t2 = plane(size=1.0, z=0.5)
        s.add_instance(s.add_mesh(p2, t2), np.eye(4), camera_visible=False)
    s.set_materials(np.array([[0.8, 0.8, 0.8]], np.float32))
    s.add_light("AREA", translation(0, 0, 3), power=100.0, size=0.1, name="Key")
    return s


def test_context_reports_its_platform(context):
    assert "4.5" in context.gl_version
    assert context.platform
    assert context.debug


def test_render_returns_arrays_and_stage_times(native, context):
    view, proj = look_down(pixels=32)
    out = context.render(simple_scene(native), native.Camera(view, proj, 32, 24),
                         depth=True, normal=True, stage_times=True)
    assert out["combined"].shape == (24, 32, 4) and out["combined"].dtype == np.float32
    assert out["visibility"].shape == (24, 32)
    assert out["depth"].shape == (24, 32)
    assert out["normal"].shape == (24, 32, 3)
    np.testing.assert_allclose(out["depth"], 1.0, atol=1e-5)  # the plane is 1 m below
    np.testing.assert_allclose(out["normal"][..., 2], 1.0, atol=1e-3)
    stats = out["stats"]
    # Timer queries mean nothing on llvmpipe: none are issued there.
    no_queries = "llvmpipe-timer-query" in context.workarounds
    for stage in ("gbuffer", "shadow_map", "visibility", "shade"):
        assert no_queries or stats["gpu_ms"][stage] >= 0.0
        assert stats["stage_ms"][stage] > 0.0
    assert (stats["gpu_ms"] == {}) == no_queries
    assert stats["counters"]["covered_pixels"] == 24 * 32
    # Wall times close each stage with glFinish, which serialises GL: only on request.
    plain = context.render(simple_scene(native), native.Camera(view, proj, 32, 24))["stats"]
    assert plain["stage_ms"] == {} and (no_queries or plain["gpu_ms"]["shade"] >= 0.0)
    # The occluder's hard shadow is in the middle, the corners are lit.
    assert out["visibility"][12, 16] == 0.0 and out["visibility"][0, 0] == 1.0


@pytest.mark.parametrize("device", ["CPU", "GPU"])
def test_bottom_up_returns_the_same_images_rows_reversed(native, context, device):
    # An occluder off the centre towards +y, so that the image is not its own mirror.
    s = native.Scene()
    p, t = plane()
    s.add_instance(s.add_mesh(p, t), np.eye(4))
    p2, t2 = plane(size=0.6, z=0.5)
    s.add_instance(s.add_mesh(p2, t2), translation(0.3, 0.7, 0.0), camera_visible=False)
    s.set_materials(np.array([[0.8, 0.8, 0.8]], np.float32))
    s.add_light("AREA", translation(0, 0, 3), power=100.0, size=0.5, name="Key")
    view, proj = look_down(pixels=32)
    kw = dict(method="ADAPTIVE", device=device, shadow_map_size=256, depth=True, normal=True, position=True,
              debug=True)
    top = context.render(s, native.Camera(view, proj, 32, 24), **kw)
    bottom = context.render(s, native.Camera(view, proj, 32, 24), bottom_up=True, **kw)
    assert not np.array_equal(top["visibility"], np.flipud(top["visibility"]))
    assert top["visibility"].min() < 0.5
    for key in ("combined", "visibility", "depth", "normal", "position", "debug"):
        np.testing.assert_array_equal(bottom[key], np.flipud(top[key]), err_msg=key)
    np.testing.assert_array_equal(bottom["light_visibility"][0], np.flipud(top["light_visibility"][0]))


def test_method_none_ignores_occluders(native, context):
    view, proj = look_down()
    out = context.render(simple_scene(native), native.Camera(view, proj, 32, 32), method="NONE")
    assert out["visibility"].min() == 1.0
    with pytest.raises(ValueError, match="unknown method"):
        context.render(simple_scene(native), native.Camera(view, proj, 32, 32), method="FANCY")


def test_rows_start_at_the_top(native, context):
    """A plane covering only y > 0 must show in the upper half of the arrays."""
    s = native.Scene()
    p = np.array([[-2, 0, 0], [2, 0, 0], [2, 2, 0], [-2, 2, 0]], np.float32)
    s.add_instance(s.add_mesh(p, np.array([[0, 1, 2], [0, 2, 3]], np.uint32)), np.eye(4))
    s.add_light("SUN", np.eye(4), power=1.0)
    view, proj = look_down()
    a = context.render(s, native.Camera(view, proj, 16, 16))["combined"][..., 3]
    assert a[:8].min() == 1.0 and a[8:].max() == 0.0


def test_sun_shading_is_exact(native, context):
    s = native.Scene()
    p, t = plane()
    s.add_instance(s.add_mesh(p, t), np.eye(4))
    s.set_materials(np.array([[0.5, 0.5, 0.5]], np.float32))
    s.add_light("SUN", np.eye(4), power=3.0, color=(1.0, 0.5, 0.25))
    view, proj = look_down()
    c = context.render(s, native.Camera(view, proj, 8, 8))["combined"]
    np.testing.assert_allclose(c[4, 4, :3], 0.5 / math.pi * 3.0 * np.array([1, 0.5, 0.25]), rtol=1e-5)


def test_every_light_type_renders_something_finite(native, context):
    view, proj = look_down(extent=8.0)
    for kwargs in (dict(type="POINT", radius=0.1), dict(type="SPOT", spot_size=1.0),
                   dict(type="SUN", angle=0.1), dict(type="AREA", shape="DISK", size=1.0),
                   dict(type="AREA", shape="ELLIPSE", size=1.0, size_y=0.5),
                   dict(type="AREA", shape="RECTANGLE", size=1.0, size_y=0.3)):
        s = simple_scene(native)
        s.clear_lights()
        s.add_light(matrix=translation(0.2, 0.1, 3), power=50.0, **kwargs)
        c = context.render(s, native.Camera(view, proj, 24, 24))["combined"]
        assert np.isfinite(c).all(), kwargs
        assert c[..., :3].max() > 0.0, kwargs


def test_empty_scene_and_no_lights_render_black_with_a_warning(native, context):
    view, proj = look_down()
    with pytest.warns(UserWarning, match="empty"):
        out = context.render(native.Scene(), native.Camera(view, proj, 8, 8))
    assert out["combined"].max() == 0.0
    s = simple_scene(native)
    s.clear_lights()
    with pytest.warns(UserWarning, match="no lights"):
        out = context.render(s, native.Camera(view, proj, 8, 8))
    assert out["combined"][..., :3].max() == 0.0


def test_degenerate_triangles_are_skipped(native, context):
    s = simple_scene(native)
    p = np.array([[0, 0, 1], [1, 1, 1], [2, 2, 1], [0, 0, 1]], np.float32)  # collinear
    s.add_instance(s.add_mesh(p, np.array([[0, 1, 2], [0, 3, 3]], np.uint32)), np.eye(4))
    view, proj = look_down()
    with pytest.warns(UserWarning, match="degenerate"):
        out = context.render(s, native.Camera(view, proj, 16, 16))
    assert out["stats"]["counters"]["degenerate_triangles_skipped"] == 2
    assert np.isfinite(out["combined"]).all()


def test_absurd_sizes_are_refused(native, context):
    view, proj = look_down()
    s = simple_scene(native)
    with pytest.raises(ValueError, match="exceeds"):
        context.render(s, native.Camera(view, proj, 1 << 20, 4))
    with pytest.raises(ValueError, match="GiB"):
        context.render(s, native.Camera(view, proj, 16000, 16000))
    with pytest.raises(ValueError, match="shadow_map_size"):
        context.render(s, native.Camera(view, proj, 8, 8), shadow_map_size=0)
    with pytest.raises(ValueError, match="shadow_map_size"):
        context.render(s, native.Camera(view, proj, 8, 8), shadow_map_size=1 << 20)
    # The context still works afterwards.
    assert context.render(s, native.Camera(view, proj, 8, 8))["combined"].shape == (8, 8, 4)


def test_missing_material_is_an_error(native, context):
    s = simple_scene(native)
    p, t = plane(z=0.1)
    s.add_instance(s.add_mesh(p, t, material_indices=np.array([0, 5], np.uint32)), np.eye(4))
    view, proj = look_down()
    with pytest.raises(ValueError, match="material 5"):
        context.render(s, native.Camera(view, proj, 8, 8))


def test_moving_an_instance_uploads_no_geometry(native, context):
    s = simple_scene(native)
    view, proj = look_down()
    cam = native.Camera(view, proj, 16, 16)
    context.render(s, cam)
    s.set_instance_matrix(1, translation(0.5, 0, 0))
    out = context.render(s, cam)
    assert out["stats"]["counters"]["meshes_uploaded"] == 0
    p, t = plane(size=2.0, z=0.5)
    s.update_mesh(1, p, t)
    assert context.render(s, cam)["stats"]["counters"]["meshes_uploaded"] == 1


def test_unknown_platform_and_missing_device_say_what_was_tried(native):
    with pytest.raises(ValueError, match="unknown EGL platform"):
        native.Context(platform="x11")
    try:
        ctx = native.Context(platform="device")
    except RuntimeError as e:  # no hardware EGL device on this machine
        assert "tried" in str(e) and "EGL" in str(e)
    else:
        assert "4.5" in ctx.gl_version
        ctx.close()


def test_closed_context_refuses_work(native):
    ctx = native.Context()
    ctx.close()
    with pytest.raises(RuntimeError, match="closed"):
        ctx.platform


def soft_scene(native, light_size=2.5, second_occluder=True):
    s = native.Scene()
    p, t = plane(size=12.0)
    s.add_instance(s.add_mesh(p, t), np.eye(4))
    p2, t2 = plane(size=0.8, z=1.4)
    s.add_instance(s.add_mesh(p2, t2), np.eye(4))
    # A second occluder lower down, overlapping the first as seen from the
    # light: where their back-projections overlap GBP06 counts twice.
    if second_occluder:
        s.add_instance(s.add_mesh(p2, t2), translation(0.5, 0.2, -0.6))
    s.add_light("AREA", translation(0, 0, 2.8), power=100.0, size=light_size)
    return s


def test_soft_methods_agree_with_the_reference(native, context):
    """Two overlapping occluders under a large light: SSM stays within a few hundredths
    of the 256-sample reference, closer than GBP06 and PCSS, without bias."""
    view, proj = look_down(extent=6.0, height=3.0)
    cam = native.Camera(view, proj, 32, 32)
    v = {m: context.render(soft_scene(native), cam, method=m, shadow_map_size=256,
                           light_samples=256)["visibility"]
         for m in ("REFERENCE", "SSM", "GBP06", "PCSS", "HARD")}
    pen = (v["REFERENCE"] > 0.02) & (v["REFERENCE"] < 0.98)
    assert pen.sum() > 100
    rmse = {m: float(np.sqrt(np.mean((v[m][pen] - v["REFERENCE"][pen]) ** 2))) for m in v}
    assert rmse["SSM"] < 0.03
    assert rmse["SSM"] < rmse["GBP06"] and rmse["SSM"] < rmse["PCSS"] < rmse["HARD"]
    assert abs(float(np.mean(v["SSM"][pen] - v["REFERENCE"][pen]))) < 0.01


def test_area_and_weighted_integrals_differ_where_the_light_is_large(native, context):
    view, proj = look_down(extent=6.0, height=3.0)
    cam = native.Camera(view, proj, 24, 24)
    scene = soft_scene(native, 4.0, second_occluder=False)
    area = context.render(scene, cam, method="SSM", shadow_map_size=256, integral="AREA")
    weighted = context.render(scene, cam, method="SSM", shadow_map_size=256)
    ref_area = context.render(scene, cam, method="REFERENCE", shadow_map_size=256,
                              light_samples=256, integral="AREA")
    d = np.abs(area["visibility"] - weighted["visibility"])
    assert d.max() > 0.03  # the two integrals measure different things here
    # The plain area is of the light as a whole: it is never split.
    assert area["stats"]["counters"]["light_parts"] == 1 < weighted["stats"]["counters"]["light_parts"]
    pen = (ref_area["visibility"] > 0.02) & (ref_area["visibility"] < 0.98)
    assert np.sqrt(np.mean((area["visibility"][pen] - ref_area["visibility"][pen]) ** 2)) < 0.03


def test_soft_settings_are_validated(native, context):
    view, proj = look_down()
    cam = native.Camera(view, proj, 8, 8)
    s = soft_scene(native)
    with pytest.raises(ValueError, match="integral"):
        context.render(s, cam, method="SSM", integral="VOLUME")
    with pytest.raises(ValueError, match="contour_t"):
        context.render(s, cam, method="SSM", contour_t=1.5)
    with pytest.raises(ValueError, match="light_samples"):
        context.render(s, cam, method="REFERENCE", light_samples=0)
    with pytest.warns(UserWarning, match="rounded up"):
        context.render(s, cam, method="SSM", shadow_map_size=300)


def test_lights_without_a_size_cast_hard_shadows_with_soft_methods(native, context):
    view, proj = look_down()
    s = simple_scene(native)
    s.clear_lights()
    s.add_light("POINT", translation(0, 0, 3), power=100.0, name="Bulb")  # radius 0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        out = context.render(s, native.Camera(view, proj, 16, 16), method="SSM")
    v = out["visibility"]
    assert v.min() == 0.0 and set(np.unique(v)) <= {0.0, 1.0}


def test_reference_falls_back_to_adaptive_for_round_lights(native, context):
    view, proj = look_down()
    s = simple_scene(native)
    s.clear_lights()
    s.add_light("POINT", translation(0, 0, 3), power=100.0, radius=0.2, name="Bulb")
    with pytest.warns(UserWarning, match="Bulb.*REFERENCE renders area lights only"):
        out = context.render(s, native.Camera(view, proj, 16, 16), method="REFERENCE")
    assert out["visibility"].min() < 0.5


def test_debug_output_shows_the_classification_and_kernel(native, context):
    view, proj = look_down(extent=6.0, height=3.0)
    # One map per light: with a split light the debug image shows its first part.
    out = context.render(soft_scene(native), native.Camera(view, proj, 32, 32), method="SSM",
                         shadow_map_size=256, debug=True, light_split=1)
    d = out["debug"]
    assert d.shape == (32, 32, 4)
    cls, kernel, computed = d[..., 0], d[..., 2], d[..., 3]
    assert set(np.unique(cls)) <= {0.0, 1.0, 2.0} and (cls == 2).any() and (cls == 0).any()
    assert np.all(computed == (cls == 2))
    assert kernel[cls == 2].min() > 0.0
    v = out["visibility"]
    assert np.all(v[cls == 0] == 1.0) and np.all(v[cls == 1] == 0.0)


def test_adaptive_matches_ssm_closely_and_validates_its_settings(native, context):
    view, proj = look_down(extent=6.0, height=3.0)
    cam = native.Camera(view, proj, 32, 32)
    ssm = context.render(soft_scene(native), cam, method="SSM", shadow_map_size=512)["visibility"]
    # tk = 16: kernels here reach about 150 texels of the fitted map.
    out = context.render(soft_scene(native), cam, method="ADAPTIVE", shadow_map_size=512,
                         kernel_threshold=16.0, debug=True)
    assert out["debug"][..., 1].max() >= 1.0  # coarser HSM levels were used
    pen = (ssm > 0.02) & (ssm < 0.98)
    assert np.sqrt(np.mean((out["visibility"][pen] - ssm[pen]) ** 2)) < 0.05
    with pytest.raises(ValueError, match="kernel_threshold"):
        context.render(soft_scene(native), cam, method="ADAPTIVE", kernel_threshold=0.0)
    with pytest.raises(ValueError, match="blend_width"):
        context.render(soft_scene(native), cam, method="ADAPTIVE", blend_width=0.9)


def uv_sphere(centre, radius, segments=32, rings=16):
    """Positions and triangles of a UV sphere (poles included)."""
    pts = [(0.0, 0.0, radius)]
    for i in range(1, rings):
        th = np.pi * i / rings
        for j in range(segments):
            ph = 2 * np.pi * j / segments
            pts.append((radius * np.sin(th) * np.cos(ph), radius * np.sin(th) * np.sin(ph), radius * np.cos(th)))
    pts.append((0.0, 0.0, -radius))
    tris = [(0, 1 + j, 1 + (j + 1) % segments) for j in range(segments)]
    for i in range(rings - 2):
        a, b = 1 + i * segments, 1 + (i + 1) * segments
        for j in range(segments):
            k = (j + 1) % segments
            tris += [(a + j, b + j, b + k), (a + j, b + k, a + k)]
    last = len(pts) - 1
    c = 1 + (rings - 2) * segments
    tris += [(c + j, last, c + (j + 1) % segments) for j in range(segments)]
    return np.array(pts, np.float32) + np.array(centre, np.float32), np.array(tris, np.uint32)


def sphere_under_a_large_light(native, sphere_z, light_z, pixels):
    """A floor, a sphere of radius 0.5 m (hidden from the camera) and a 3 m
    area light over it, seen from above."""
    s = native.Scene()
    p, t = plane(size=12.0)
    s.add_instance(s.add_mesh(p, t), np.eye(4))
    p2, t2 = uv_sphere((0.3, 0.0, sphere_z), 0.5)
    s.add_instance(s.add_mesh(p2, t2), np.eye(4), camera_visible=False)
    s.add_light("AREA", translation(0, 0, light_z), power=100.0, size=3.0, name="Big")
    view, proj = look_down(extent=6.0, height=3.0)
    return s, native.Camera(view, proj, pixels, pixels)


def test_split_light_parts_are_sampled_at_the_whole_lights_spacing(native, context):
    """Sections 5.2 and 8: a split light's parts add up to the light's
    visibility, whose penumbra is the whole light's. Each part is sampled at
    the whole light's screen spacing, so a 2x2 or 3x3 split computes about
    the same share of its penumbra pixels as the unsplit light (a part's own,
    n times smaller, penumbra would sample n^2 times more densely), and the
    reconstruction stays close to computing every pixel."""
    s, cam = sphere_under_a_large_light(native, sphere_z=1.0, light_z=3.0, pixels=160)
    share = {}
    for split in (1, 2, 3):
        kw = dict(method="ADAPTIVE", shadow_map_size=512, light_split=split)
        on, off = context.render(s, cam, **kw), context.render(s, cam, screen_adaptive=False, **kw)
        assert on["stats"]["counters"]["light_parts"] == split * split
        share[split] = on["stats"]["counters"]["computed_pixels"] / off["stats"]["counters"]["computed_pixels"]
        d = on["visibility"] - off["visibility"]
        assert float(np.sqrt(np.mean(d ** 2))) < 0.01, split
    assert share[1] < 0.2, "the selection should thin this wide penumbra out"
    for split in (2, 3):
        assert share[split] < 1.5 * share[1], share


def test_light_split_removes_the_single_sample_bias(native, context):
    """Paper section 8: a sphere close under a large light. One shadow map sees
    the silhouette from the light's centre only, so SSM is too light around
    the shadow; split into parts, each with its own map, it stays at the
    reference. The light itself is unchanged by the split."""
    s, cam = sphere_under_a_large_light(native, sphere_z=1.3, light_z=2.8, pixels=32)
    kw = dict(shadow_map_size=512)
    ref = context.render(s, cam, method="REFERENCE", light_samples=256, **kw)["visibility"]
    one = context.render(s, cam, method="SSM", light_split=1, **kw)
    four = context.render(s, cam, method="SSM", light_split=4, **kw)
    auto = context.render(s, cam, method="ADAPTIVE", **kw)
    assert one["stats"]["counters"]["light_parts"] == 1
    assert four["stats"]["counters"]["light_parts"] == 16
    assert auto["stats"]["counters"]["light_parts"] == 9  # 3 m seen from 1 m away: 3x3
    pen = (ref > 0.02) & (ref < 0.98)
    assert pen.sum() > 100

    def err(v):
        d = v[pen] - ref[pen]
        return float(np.sqrt(np.mean(d ** 2))), float(np.mean(d))

    (rmse_one, bias_one), (rmse_four, bias_four) = err(one["visibility"]), err(four["visibility"])
    assert bias_one > 0.01, "one map should show the single-sample approximation here"
    assert abs(bias_four) < 0.3 * bias_one and rmse_four < 0.5 * rmse_one
    assert err(auto["visibility"])[0] < 0.5 * rmse_one
    # Where every part is unshadowed, the parts shade exactly as the light.
    lit = (one["visibility"] == 1.0) & (four["visibility"] == 1.0)
    assert lit.sum() > 50
    np.testing.assert_allclose(four["combined"][lit][:, :3], one["combined"][lit][:, :3], rtol=1e-4)
    # The light's own Visibility pass combines its parts.
    np.testing.assert_allclose(four["light_visibility"][0], four["visibility"], atol=1e-5)
    with pytest.raises(ValueError, match="light_split"):
        context.render(s, cam, method="SSM", light_split=5)
