"""Depsgraph export: instancing, materials, camera, against Blender's own data."""
import math

import bpy
import numpy as np
import pytest

from conftest import imaging, open_scene, render_engine
from adaptive_ssm import export, session


def test_linked_duplicates_share_one_mesh():
    open_scene("default")
    cube = bpy.data.objects["Cube"]
    for i in range(3):
        dup = cube.copy()  # linked duplicate: same mesh data
        dup.location.x += 1.5 * (i + 1)
        bpy.context.scene.collection.objects.link(dup)
    depsgraph = bpy.context.evaluated_depsgraph_get()
    scene, lights, warnings = export.export_scene(session.native_module(), depsgraph)
    meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
    assert scene.instance_count == len(meshes)
    assert scene.mesh_count == len(meshes) - 3
    assert lights == ["Area"] and warnings == []


def test_collection_instances_are_exported():
    open_scene("default")
    coll = bpy.data.collections.new("Props")
    coll.objects.link(bpy.data.objects["Sphere"])
    for i in range(4):
        inst = bpy.data.objects.new(f"Inst{i}", None)
        inst.instance_type = "COLLECTION"
        inst.instance_collection = coll
        inst.location = (-3.0 + 1.5 * i, 3.0, 0.0)
        bpy.context.scene.collection.objects.link(inst)
    depsgraph = bpy.context.evaluated_depsgraph_get()
    scene, _, _ = export.export_scene(session.native_module(), depsgraph)
    meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
    assert scene.instance_count == len(meshes) + 4
    assert scene.mesh_count == len(meshes)


def test_material_albedo_sources():
    m = bpy.data.materials.new("P")
    m.use_nodes = True
    m.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (0.1, 0.2, 0.3, 1)
    assert export.material_albedo(m) == pytest.approx((0.1, 0.2, 0.3))
    m.use_nodes = False
    m.diffuse_color = (0.4, 0.5, 0.6, 1)
    assert export.material_albedo(m) == pytest.approx((0.4, 0.5, 0.6))
    open_scene("default")
    assert export.material_albedo(bpy.data.materials["Monkey"]) == pytest.approx((0.8, 0.3, 0.2))
    assert export.material_albedo(None) == pytest.approx(export.DEFAULT_ALBEDO)


def test_startup_scene_with_a_point_light_renders(tmp_path):
    """Blender's default cube and point light (exact soft shadows)."""
    bpy.ops.wm.read_homefile()
    layers = render_engine(tmp_path, "HARD", resolution=(96, 54))
    c = layers["Combined"]
    assert np.isfinite(c).all() and c[..., :3].max() > 0.0


@pytest.mark.parametrize("sensor_fit, shift, size", [("AUTO", (0.0, 0.0), (80, 60)),
                                                      ("VERTICAL", (0.15, -0.1), (60, 90))])
def test_camera_matches_cycles_pixel_for_pixel(tmp_path, sensor_fit, shift, size):
    """Sensor fit, shift and portrait resolutions: our unshadowed image lines up
    with Cycles' (a misplaced camera would show at every edge)."""
    open_scene("default")
    cam = bpy.context.scene.camera.data
    cam.sensor_fit = sensor_fit
    cam.shift_x, cam.shift_y = shift
    for obj in bpy.context.scene.objects:
        if obj.type != "LIGHT":
            obj.visible_shadow = False
    bpy.context.scene.render.film_transparent = True  # alpha is coverage in both
    ours = render_engine(tmp_path, "NONE", resolution=size)["Combined"]
    sc = bpy.context.scene
    sc.cycles.samples, sc.cycles.max_bounces, sc.cycles.use_denoising = 64, 0, False
    sc.cycles.light_sampling_threshold, sc.cycles.filter_width = 0.0, 0.01
    cycles = render_engine(tmp_path, resolution=size, engine="CYCLES")["Combined"]
    # Coverage must agree everywhere but on a thin edge band.
    differ = (ours[..., 3] > 0.5) != (cycles[..., 3] > 0.5)
    assert differ.mean() < 0.01
    mask = imaging.lit_mask(cycles)
    assert imaging.relative_rmse(ours, cycles, mask) < 0.03
