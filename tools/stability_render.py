"""Renders one engine over a short sequence of the open scene for
tools/stability.py (inside Blender):

    blender -b SCENE.blend --python tools/stability_render.py -- --engine CYCLES|EEVEE|ADAPTIVE_SSM \\
        --mode pan|orbit|light --frames N --resolution W H --out DIR [--samples N] [--method M] [--pixels-per-frame K]
        [--set NAME=VALUE ...]

pan: the scene camera made orthographic (the same view width at the scene's
centre) and moved along its X axis by exactly K pixels a frame, so the image
shifts by whole pixels over static receivers. orbit: the scene camera turned
about the vertical axis through the scene's centre by 0.25 degrees a frame
(this engine writes its Depth pass, for the reprojection). light: the scene camera holds
still and the first light moves slowly along its X axis (0.2% of the
scene's radius a frame) while its size grows by 1% a frame.

Writes DIR/frame_NNN.exr (multilayer for ADAPTIVE_SSM: Combined, Visibility)
and, for this engine, DIR/frame_NNN.json with the render's stats.
"""
import argparse
import ast
import json
import math
import os
import sys

import bpy
from mathutils import Matrix, Vector

from assm_tools import render_setup

ap = argparse.ArgumentParser()
ap.add_argument("--engine", required=True, choices=["CYCLES", "EEVEE", "ADAPTIVE_SSM"])
ap.add_argument("--mode", required=True, choices=["pan", "orbit", "light"])
ap.add_argument("--frames", type=int, default=5)
ap.add_argument("--resolution", type=int, nargs=2, default=(256, 256))
ap.add_argument("--out", required=True)
ap.add_argument("--samples", type=int, default=16)
ap.add_argument("--method", default="ADAPTIVE")
ap.add_argument("--pixels-per-frame", type=int, default=1)
ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                help="an add-on setting (scene.adaptive_ssm.NAME), a Python literal")
a = ap.parse_args(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [])
os.makedirs(a.out, exist_ok=True)

sc = bpy.context.scene
render_setup.common(sc, resolution=a.resolution)
if a.engine == "CYCLES":
    render_setup.cycles(sc, a.samples)
elif a.engine == "EEVEE":
    render_setup.eevee(sc, a.samples)
else:
    sc.render.engine = "ADAPTIVE_SSM"
    sc.adaptive_ssm.method = a.method
    bpy.context.view_layer.use_pass_z = True  # the orbit's reprojection
    for item in a.set:
        key, value = item.split("=", 1)
        setattr(sc.adaptive_ssm, key, ast.literal_eval(value))


def scene_bounds():
    lo, hi = Vector((1e30,) * 3), Vector((-1e30,) * 3)
    for obj in sc.objects:
        if obj.type != "MESH":
            continue
        for c in obj.bound_box:
            w = obj.matrix_world @ Vector(c)
            lo = Vector(map(min, lo, w))
            hi = Vector(map(max, hi, w))
    return lo, hi


cam = sc.camera
lo, hi = scene_bounds()
centre, radius = (lo + hi) / 2, (hi - lo).length / 2
base = cam.matrix_world.copy()
right = base.to_3x3() @ Vector((1, 0, 0))
if a.mode == "pan":
    forward = base.to_3x3() @ Vector((0, 0, -1))
    distance = max((centre - base.translation).dot(forward), 1e-3)
    if cam.data.type != "ORTHO":
        fov = cam.data.angle_x if a.resolution[0] >= a.resolution[1] else cam.data.angle_y
        cam.data.ortho_scale = 2.0 * distance * math.tan(fov / 2)
        cam.data.type = "ORTHO"
    cam.data.shift_x = cam.data.shift_y = 0.0
    cam.data.sensor_fit = "HORIZONTAL"
    step = cam.data.ortho_scale / a.resolution[0] * a.pixels_per_frame
lights = [o for o in sc.objects if o.type == "LIGHT"]
light = lights[0] if lights else None
light_base = light.matrix_world.copy() if light else None
sizes = {}
if light:
    d = light.data
    for name in ("size", "size_y", "shadow_soft_size", "angle"):
        if hasattr(d, name):
            sizes[name] = getattr(d, name)

cameras = []
for f in range(a.frames):
    if a.mode == "pan":
        cam.matrix_world = base.copy()
        cam.location = base.translation + right * (step * f)
    elif a.mode == "orbit":
        turn = Matrix.Translation(centre) @ Matrix.Rotation(math.radians(0.25 * f), 4, "Z") @ \
            Matrix.Translation(-centre)
        cam.matrix_world = turn @ base
    elif light:
        axis = light_base.to_3x3() @ Vector((1, 0, 0))
        light.matrix_world = light_base.copy()
        light.location = light_base.translation + axis.normalized() * (0.002 * radius * f)
        for name, value in sizes.items():
            setattr(light.data, name, value * 1.01 ** f)
    if a.engine == "CYCLES":
        sc.cycles.seed = f  # independent noise per frame, as an animation renders
    out = os.path.join(a.out, f"frame_{f:03d}.exr")
    render_setup.exr_output(sc, out, multilayer=a.engine == "ADAPTIVE_SSM")
    if a.engine == "ADAPTIVE_SSM":
        sc.adaptive_ssm.stats_path = out[:-4] + ".json"
    bpy.context.view_layer.update()
    projection = cam.calc_matrix_camera(bpy.context.evaluated_depsgraph_get(), x=a.resolution[0], y=a.resolution[1])
    cameras.append({"world": [list(r) for r in cam.matrix_world], "projection": [list(r) for r in projection]})
    bpy.ops.render.render(write_still=True)
    if not os.path.exists(out):
        sys.exit(f"{a.engine} wrote no image for frame {f}")
json.dump({"mode": a.mode, "frames": a.frames, "step_pixels": a.pixels_per_frame, "cameras": cameras},
          open(os.path.join(a.out, "sequence.json"), "w"))
