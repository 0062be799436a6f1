"""Export + upload cost of a one-million-triangle scene (a benchmark, not a test):

    tools/blender -b --factory-startup --python tools/bench_export.py [-- --triangles 1000000]

Prints the seconds of the depsgraph export (Python, foreach_get), of the first
render's upload (native), and of a second render that uploads nothing, in one run.
"""
import argparse
import math
import sys
import time

import bpy

from adaptive_ssm import export, session

args = argparse.ArgumentParser()
args.add_argument("--triangles", type=int, default=1_000_000)
a = args.parse_args(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [])

bpy.ops.wm.read_homefile(use_empty=True)
n = int(math.sqrt(a.triangles / 2)) + 1  # an n x n grid has 2 (n-1)^2 triangles
bpy.ops.mesh.primitive_grid_add(x_subdivisions=n, y_subdivisions=n, size=4.0)
light = bpy.data.objects.new("Area", bpy.data.lights.new("Area", "AREA"))
light.location = (0, 0, 3)
bpy.context.scene.collection.objects.link(light)
cam = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
cam.location = (0, 0, 8)
bpy.context.scene.collection.objects.link(cam)
bpy.context.scene.camera = cam
depsgraph = bpy.context.evaluated_depsgraph_get()

native = session.native_module()
t0 = time.perf_counter()
scene, lights, _ = export.export_scene(native, depsgraph)
t1 = time.perf_counter()
camera = export.export_camera(native, depsgraph, 256, 256)
ctx = native.Context()
t2 = time.perf_counter()
first = ctx.render(scene, camera)
t3 = time.perf_counter()
second = ctx.render(scene, camera)
t4 = time.perf_counter()
up = first["stats"]["counters"]["upload_ms"] / 1000
print(f"triangles: {scene.triangle_count}")
print(f"export (depsgraph -> numpy -> native scene): {t1 - t0:.3f} s")
print(f"upload (first render, native):               {up:.3f} s")
print(f"export + upload:                             {t1 - t0 + up:.3f} s")
print(f"first render (upload included):              {t3 - t2:.3f} s")
print(f"second render (nothing to upload):           {t4 - t3:.3f} s "
      f"(first / second = {(t3 - t2) / (t4 - t3):.2f})")
ctx.close()
