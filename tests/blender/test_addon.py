"""The addon inside Blender: registration, passes, stats, bad scenes."""
import json

import addon_utils
import bpy
import numpy as np
import pytest

from conftest import BUNDLED, imaging, open_scene, render_engine


def test_addon_is_enabled_and_registers_the_engine():
    loaded_default, loaded_state = addon_utils.check("adaptive_ssm")
    assert loaded_state
    assert "ADAPTIVE_SSM" in {e.bl_idname for e in bpy.types.RenderEngine.__subclasses__()}
    s = bpy.context.scene.adaptive_ssm
    assert s.method == "ADAPTIVE" and s.shadow_map_size == 2048 and s.stats_path == ""
    assert s.light_adaptive and s.screen_adaptive and s.s_min == 16.0 and s.pattern_size == "4"
    methods = {i.identifier for i in s.bl_rna.properties["method"].enum_items}
    assert {"NONE", "HARD"} <= methods


def test_settings_panels_are_registered_in_groups():
    for child in ("shadow_map", "light_space_adaptivity", "screen_space_adaptivity", "debug"):
        panel = getattr(bpy.types, f"RENDER_PT_adaptive_ssm_{child}")
        assert panel.bl_parent_id == "RENDER_PT_adaptive_ssm"
        assert "ADAPTIVE_SSM" in panel.COMPAT_ENGINES


def test_blender_properties_match_the_native_schema():
    """Each native setting with a Blender property (settings_schema()) has
    one of its type, default, range and items, in a registered panel; the
    render keywords are the schema's names."""
    from adaptive_ssm import properties, session, ui
    schema = [s for s in session.native_module().settings_schema() if s["blender"]]
    assert {s["name"] for s in schema} >= {"method", "device", "shadow_map_size", "bias", "s_min", "debug"}
    rna = bpy.types.Scene.bl_rna.properties["adaptive_ssm"].fixed_type.properties
    st = bpy.context.scene.adaptive_ssm
    for s in schema:
        p = rna[s["blender"]]
        assert p.name == s["label"] and s["description"] in p.description, s["name"]
        if s["items"]:
            assert p.type == "ENUM", s["name"]
            assert [i.identifier for i in p.enum_items] == [i[0] for i in s["items"]], s["name"]
            assert p.default == str(s["default"]), s["name"]
        else:
            assert p.type == {"bool": "BOOLEAN", "int": "INT", "float": "FLOAT"}[s["kind"]], s["name"]
            assert p.default == pytest.approx(s["default"]), s["name"]
        if s["kind"] in ("int", "float") and not s["items"]:
            assert (p.hard_min, p.hard_max) == pytest.approx((s["min"], s["max"])), s["name"]
            assert (p.soft_min, p.soft_max) == pytest.approx((s["soft_min"], s["soft_max"])), s["name"]
        assert hasattr(bpy.types, ui.panel_idname(s["panel"])) if s["panel"] else True, s["name"]
    kwargs = properties.render_kwargs(st)
    assert list(kwargs) == [s["name"] for s in schema]
    assert kwargs["pattern_size"] == 4 and kwargs["light_split"] == 0 and kwargs["bias"] == 1.0


def test_screen_space_selection_skips_pixels_in_wide_penumbrae(tmp_path):
    """Section 5.2 through Blender: with the selection on, the Shadow Computed
    pass covers only part of the penumbra; off, all of it."""
    counts = {}
    for screen in (True, False):
        open_scene("large_penumbra")
        s = bpy.context.scene.adaptive_ssm
        s.shadow_map_size, s.debug_passes, s.screen_adaptive = 512, True, screen
        s.light_split = "1"  # one map: the debug passes show a split light's first part
        layers = render_engine(tmp_path, "ADAPTIVE")
        penumbra = layers["Shadow Class"][..., 0] == 2.0
        computed = layers["Shadow Computed"][..., 0] > 0.5
        assert not (computed & ~penumbra).any()
        counts[screen] = (int(computed.sum()), int(penumbra.sum()))
    # (penumbra pixels facing away from part of the light skip its computation)
    assert counts[False][0] > 0.99 * counts[False][1] > 1000
    assert counts[True][0] < 0.8 * counts[True][1]


@pytest.mark.parametrize("name", BUNDLED)
def test_each_bundled_scene_renders_combined_and_visibility(tmp_path, name):
    open_scene(name)
    layers = render_engine(tmp_path, "HARD")
    assert layers["Combined"].shape == (120, 160, 4)
    assert layers["Visibility"].shape == (120, 160, 1)
    v = layers["Visibility"]
    assert np.isfinite(layers["Combined"]).all()
    assert 0.0 <= v.min() and v.max() <= 1.0
    assert (v < 0.5).any() and (v > 0.5).any()  # every bundled scene has shadows and light


def test_animation_frames_reuse_the_context_and_uploaded_geometry(tmp_path):
    """`-a`-style animation renders: each frame renders, and frames after the
    first upload no mesh when only transforms change (README, render farms)."""
    open_scene("contact")
    sc = bpy.context.scene
    obj = next(o for o in sc.objects if o.type == "MESH" and o.name != "Plane")
    obj.location.x -= 0.3
    obj.keyframe_insert("location", frame=1)
    obj.location.x += 0.6
    obj.keyframe_insert("location", frame=3)
    sc.frame_start, sc.frame_end = 1, 3
    sc.render.engine = "ADAPTIVE_SSM"
    sc.render.resolution_x, sc.render.resolution_y, sc.render.resolution_percentage = 64, 48, 100
    sc.adaptive_ssm.method, sc.adaptive_ssm.shadow_map_size = "HARD", 512
    sc.adaptive_ssm.stats_path = str(tmp_path / "stats_#.json")
    sc.render.image_settings.file_format = "OPEN_EXR"
    sc.render.filepath = str(tmp_path / "frame_#")
    bpy.ops.render.render(animation=True)
    records = [json.loads((tmp_path / f"stats_{f}.json").read_text()) for f in (1, 2, 3)]
    assert [r["frame"] for r in records] == [1, 2, 3]
    for r in records[1:]:
        assert r["counters"]["meshes_uploaded"] == 0
        assert r["counters"]["triangles"] == records[0]["counters"]["triangles"]
    frames = [imaging.read_layers(str(tmp_path / f"frame_{f}.exr"))["Combined"] for f in (1, 3)]
    assert float(np.abs(frames[0] - frames[1]).mean()) > 1e-3  # the object moved


def test_stats_file_holds_timings_counts_and_settings(tmp_path):
    open_scene("default")
    path = tmp_path / "stats_#.json"
    render_engine(tmp_path, "HARD", stats=str(path))
    record = json.loads((tmp_path / "stats_1.json").read_text())
    assert record["method"] == "HARD"
    assert record["settings"]["shadow_map_size"] == 2048
    assert record["counters"]["pixels"] == 160 * 120
    assert record["counters"]["triangles"] > 1000
    from adaptive_ssm import session
    no_queries = "llvmpipe-timer-query" in session.shared_context().workarounds  # none issued there
    assert (record["gpu_ms"] == {}) == no_queries
    for stage in ("gbuffer", "shadow_map", "visibility", "shade"):
        assert no_queries or record["gpu_ms"][stage] >= 0.0
        assert record["stage_ms"][stage] > 0.0
    assert record["lights"] == ["Area"]
    # The native frame is part of the render, which is part of the whole.
    assert 0.0 < record["frame_seconds"] <= record["render_seconds"] <= record["wall_seconds"]


def test_visible_shadow_off_casts_no_shadow(tmp_path):
    open_scene("default")
    for obj in bpy.context.scene.objects:
        if obj.type == "MESH" and obj.name != "Plane":
            obj.visible_shadow = False
    v = render_engine(tmp_path, "HARD")["Visibility"]
    assert v.min() > 0.99


def test_scene_without_lights_renders_black(tmp_path):
    open_scene("default")
    for obj in [o for o in bpy.context.scene.objects if o.type == "LIGHT"]:
        bpy.data.objects.remove(obj)
    c = render_engine(tmp_path, "HARD")["Combined"]
    assert c[..., :3].max() == 0.0
    assert c[..., 3].min() == 1.0  # an opaque black world, as in Cycles


def test_scene_without_camera_fails_cleanly(tmp_path):
    open_scene("default")
    bpy.context.scene.camera = None
    with pytest.raises(RuntimeError):
        bpy.ops.render.render(write_still=True)


def test_zero_size_area_light_is_skipped_not_fatal(tmp_path):
    open_scene("default")
    bpy.data.lights["Area"].size = 0.0
    c = render_engine(tmp_path, "HARD")["Combined"]
    assert c[..., :3].max() == 0.0


def test_debug_passes_show_classification_level_and_kernel(tmp_path):
    open_scene("large_penumbra")
    s = bpy.context.scene.adaptive_ssm
    s.debug_passes = True
    s.shadow_map_size = 256
    s.light_split = "1"  # one map: the debug passes show a split light's first part
    layers = render_engine(tmp_path, "ADAPTIVE", resolution=(64, 48))
    cls, level = layers["Shadow Class"][..., 0], layers["Shadow Level"][..., 0]
    kernel, computed = layers["Shadow Kernel"][..., 0], layers["Shadow Computed"][..., 0]
    assert set(np.unique(cls)) <= {0.0, 1.0, 2.0} and (cls == 2).any()
    # Computed pixels are penumbra pixels (section 5.2 leaves some of them to the pull-push).
    assert np.all(computed[cls != 2.0] == 0.0) and (computed == 1.0).any()
    assert kernel[cls == 2].min() > 0.0 and level.min() >= 0.0
    v = layers["Visibility"][..., 0]
    assert np.all(v[cls == 0] == 1.0)


def test_the_z_pass_holds_camera_depth(tmp_path):
    """View Layer > Passes > Z: Blender's Depth pass, the distance along the
    camera's axis, 1e10 where nothing is seen (as Cycles writes it)."""
    open_scene("default")
    sc = bpy.context.scene
    bpy.context.view_layer.use_pass_z = True
    layers = render_engine(tmp_path, "HARD", resolution=(64, 48))
    depth = layers["Depth"][..., 0]
    seen = depth < 1e9
    assert depth.shape == (48, 64) and seen.mean() > 0.5
    assert ((depth == 1e10) | seen).all()
    cam = sc.camera.matrix_world.translation
    nearest = min((o.matrix_world.translation - cam).length for o in sc.objects if o.type == "MESH")
    assert 0.1 * nearest < depth[seen].min() < nearest


def warnings_of(tmp_path, method="HARD"):
    path = tmp_path / "stats_#.json"
    layers = render_engine(tmp_path, method, stats=str(path))
    return layers, json.loads((tmp_path / "stats_1.json").read_text())["warnings"]


def test_a_panoramic_camera_renders_with_its_lens_and_a_warning(tmp_path):
    open_scene("default")
    bpy.context.scene.camera.data.type = "PANO"
    layers, notes = warnings_of(tmp_path)
    assert any("panoramic" in n for n in notes), notes
    assert np.isfinite(layers["Combined"]).all() and layers["Combined"][..., :3].max() > 0.0


def test_a_volume_only_material_is_left_out_with_a_warning(tmp_path):
    """Cycles renders a Volume-only material as a volume; this engine has
    none, and an opaque stand-in would cast a solid shadow."""
    open_scene("default")
    volume = bpy.data.materials.new("Smoke")
    volume.use_nodes = True
    nt = volume.node_tree
    nt.nodes.remove(nt.nodes["Principled BSDF"])
    nt.links.new(nt.nodes.new("ShaderNodeVolumePrincipled").outputs[0], nt.nodes["Material Output"].inputs["Volume"])
    casters = [o for o in bpy.context.scene.objects if o.type == "MESH" and o.name != "Plane"]
    for obj in casters:
        obj.data.materials.clear()
        obj.data.materials.append(volume)
    layers, notes = warnings_of(tmp_path)
    assert sum("volume" in n for n in notes) == len(casters), notes
    assert layers["Visibility"].min() > 0.99  # nothing left to cast a shadow


def test_an_object_with_a_non_finite_transform_is_skipped_with_a_warning(tmp_path):
    open_scene("default")
    obj = next(o for o in bpy.context.scene.objects if o.type == "MESH" and o.name != "Plane")
    obj.location.x = float("nan")
    layers, notes = warnings_of(tmp_path)
    assert any(obj.name in n and "not finite" in n for n in notes), notes
    assert np.isfinite(layers["Combined"]).all()
