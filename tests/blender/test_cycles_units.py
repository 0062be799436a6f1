"""Blender's light units: this engine against live Cycles renders of a white
Lambert plane lit by each light type, unshadowed (no occluders)."""
import math

import bpy
import numpy as np
import pytest

from conftest import imaging, render_engine


def plane_scene(light_type):
    bpy.ops.wm.read_homefile(use_empty=True)
    sc = bpy.context.scene
    w = bpy.data.worlds.new("Black")
    w.color = (0, 0, 0)
    sc.world = w
    sc.view_settings.view_transform = "Standard"
    bpy.ops.mesh.primitive_plane_add(size=20)
    m = bpy.data.materials.new("White")
    m.use_nodes = True
    m.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (0.7, 0.7, 0.7, 1)
    # A Principled BSDF is exported by its Base Color; Cycles needs a Diffuse
    # BSDF for a Lambert reference, so render Cycles with one.
    bpy.context.object.data.materials.append(m)
    data = bpy.data.lights.new("L", light_type)
    data.energy = {"SUN": 2.0}.get(light_type, 80.0)
    data.color = (1.0, 0.8, 0.6)
    if light_type == "AREA":
        data.shape, data.size, data.size_y = "RECTANGLE", 1.5, 0.6
    if light_type in {"POINT", "SPOT"}:
        data.shadow_soft_size = 0.0
    if light_type == "SPOT":
        data.spot_size = math.radians(120)
        data.spot_blend = 0.0
    if light_type == "SUN":
        data.angle = 0.0
    obj = bpy.data.objects.new("L", data)
    obj.location = (0.3, -0.2, 2.0)
    obj.rotation_euler = (0.35, 0.2, 0.0)
    sc.collection.objects.link(obj)
    cam = bpy.data.cameras.new("C")
    cam.type, cam.ortho_scale = "ORTHO", 3.0
    co = bpy.data.objects.new("C", cam)
    co.location = (0, 0, 1.0)
    sc.collection.objects.link(co)
    sc.camera = co


def diffuse_for_cycles():
    m = bpy.data.materials["White"]
    nt = m.node_tree
    d = nt.nodes.new("ShaderNodeBsdfDiffuse")
    d.inputs["Color"].default_value = (0.7, 0.7, 0.7, 1)
    nt.links.new(d.outputs[0], nt.nodes["Material Output"].inputs["Surface"])


def cycles_plane(tmp_path):
    diffuse_for_cycles()
    sc = bpy.context.scene
    sc.cycles.samples = 128
    sc.cycles.max_bounces = 0
    sc.cycles.use_denoising = False
    sc.cycles.light_sampling_threshold = 0.0
    sc.cycles.filter_width = 0.01
    return render_engine(tmp_path, resolution=(48, 48), engine="CYCLES")["Combined"]


def compare(ours, cycles, label, mean_ratio=0.01):
    """Relative RMSE under 2% where Cycles' plane is lit, and the mean within
    `mean_ratio` of Cycles' (None: unchecked)."""
    mask = imaging.lit_mask(cycles, edges=False, floor=0.05)
    err = imaging.relative_rmse(ours, cycles, mask)
    ratio = float(ours[..., :3][mask].mean() / cycles[..., :3][mask].mean())
    print(f"{label}: relative RMSE {err:.4f}, mean ratio {ratio:.4f} over {mask.sum()} pixels")
    assert mask.sum() > 1000
    assert err < 0.02
    assert mean_ratio is None or abs(ratio - 1.0) < mean_ratio


@pytest.mark.parametrize("light_type", ["AREA", "POINT", "SPOT", "SUN"])
def test_light_units_match_cycles(tmp_path, light_type):
    plane_scene(light_type)
    ours = render_engine(tmp_path, "NONE", resolution=(48, 48))["Combined"]
    compare(ours, cycles_plane(tmp_path), light_type, mean_ratio=None)


def sized_light(size, scale=1.0):
    plane_scene("AREA")
    light = bpy.data.objects["L"]
    light.data.size = light.data.size_y = size
    light.scale = (scale, scale, scale)


@pytest.mark.parametrize("size", [0.1, 1.0, 10.0])
def test_area_light_sizes_match_cycles(tmp_path, size):
    """Square lights from 0.1 m to 10 m, 2 m over the plane, soft shadows
    on: the same irradiance as Cycles."""
    sized_light(size)
    ours = render_engine(tmp_path, "ADAPTIVE", resolution=(48, 48))["Combined"]
    compare(ours, cycles_plane(tmp_path), f"{size} m")


@pytest.mark.parametrize("size,scale", [(1e-6, 1.0), (1e-4, 1.0), (0.1, 1e-3)])
def test_tiny_area_lights_converge_to_the_point_limit(tmp_path, size, scale):
    """Down to 1e-6 m, and a 10 cm light in an object scaled by 0.001: the
    irradiance of the point limit, here Cycles' 0.1 m light (0.1 m over
    2 m is 0.1% from the limit). Cycles 3.4 itself is no reference below
    about 1 cm: its own float precision brightens a 0.1 mm light tenfold."""
    sized_light(size, scale)
    ours = render_engine(tmp_path, "ADAPTIVE", resolution=(48, 48))["Combined"]
    sized_light(0.1)
    compare(ours, cycles_plane(tmp_path), f"{size} m x {scale}")
