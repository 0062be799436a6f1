"""GL visibility-pass time of SSM against GBP06 and HARD on each bundled scene,
measured in one run (a benchmark, not a test). Run through tools/bench_visibility.sh."""
import os
import sys

import bpy

from adaptive_ssm import export, session

args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
size = int(args[0]) if args else 512
width, height = (int(args[1]), int(args[2])) if len(args) > 2 else (160, 120)
scenes = os.path.join(os.path.dirname(__file__), "..", "blend_scenes")
ctx = session.shared_context()
print(f"device: {ctx.gl_renderer}; {width}x{height}, {size}^2 shadow maps; stage wall times (ms)")
print(f"{'scene':16s} {'HARD':>9s} {'GBP06':>10s} {'SSM':>10s} {'GBP06/SSM':>10s} {'SSM/HARD':>10s}")
for name in sorted(f[:-6] for f in os.listdir(scenes) if f.endswith(".blend")):
    bpy.ops.wm.open_mainfile(filepath=os.path.join(scenes, name + ".blend"))
    bpy.context.scene.render.resolution_x, bpy.context.scene.render.resolution_y = width, height
    bpy.context.scene.render.resolution_percentage = 100
    depsgraph = bpy.context.evaluated_depsgraph_get()
    native = session.native_module()
    scene, _, _ = export.export_scene(native, depsgraph)
    camera = export.export_camera(native, depsgraph, width, height)
    ms = {}
    for method in ("HARD", "GBP06", "SSM"):
        ctx.render(scene, camera, method=method, shadow_map_size=size)  # warm-up
        st = ctx.render(scene, camera, method=method, shadow_map_size=size, stage_times=True)["stats"]["stage_ms"]
        ms[method] = st.get("visibility", 0.0) + st.get("hsm", 0.0)
    print(f"{name:16s} {ms['HARD']:9.2f} {ms['GBP06']:10.2f} {ms['SSM']:10.2f} "
          f"{ms['GBP06'] / ms['SSM']:9.2f}x {ms['SSM'] / ms['HARD']:9.1f}x")
