"""Animations in `blender -b -a` (needs Blender and a GL context): a frame
renders the same whatever frame the render started from, after a seek or in
a render-farm chunk that resumes mid-animation."""
import os
import subprocess

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
from assm_tools import imaging

ANIMATE = """
import bpy, sys
sc = bpy.context.scene
sc.render.engine = "ADAPTIVE_SSM"
sc.render.resolution_x, sc.render.resolution_y, sc.render.resolution_percentage = 96, 72, 100
sc.render.image_settings.file_format = "OPEN_EXR_MULTILAYER"
sc.render.image_settings.color_depth = "32"
sc.frame_start, sc.frame_end = 1, 5
cam, light = sc.camera, [o for o in sc.objects if o.type == "LIGHT"][0]
for obj, delta in ((cam, (0.6, 0.0, 0.2)), (light, (0.0, 0.8, 0.0))):
    obj.keyframe_insert("location", frame=1)
    obj.location = [a + b for a, b in zip(obj.location, delta)]
    obj.keyframe_insert("location", frame=5)
light.data.keyframe_insert("energy", frame=1)
light.data.energy *= 2.0
light.data.keyframe_insert("energy", frame=5)
bpy.ops.wm.save_as_mainfile(filepath=sys.argv[-1])
"""


def blender(*args):
    p = subprocess.run([os.path.join(ROOT, "tools", "blender"), "-b", "--factory-startup", *args],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, (p.stdout + p.stderr)[-2000:]


@pytest.mark.parametrize("method", ["ADAPTIVE", "REFERENCE"])
def test_a_frame_renders_the_same_whatever_frame_the_render_started_from(tmp_path, method):
    blend = str(tmp_path / "animated.blend")
    script = tmp_path / "animate.py"
    script.write_text(ANIMATE.replace('"ADAPTIVE_SSM"\n', f'"ADAPTIVE_SSM"\nsc.adaptive_ssm.method = "{method}"\n'
                                      'sc.adaptive_ssm.light_samples = 16\n', 1))
    blender(os.path.join(ROOT, "blend_scenes", "default.blend"), "--python", str(script), "--", blend)
    blender(blend, "-o", str(tmp_path / "all_####"), "-a")             # frames 1 to 5
    blender(blend, "-o", str(tmp_path / "chunk_####"), "-s", "4", "-e", "5", "-a")  # a resumed chunk
    blender(blend, "-o", str(tmp_path / "seek_####"), "-f", "5")       # frame 5 alone
    frames = {name: imaging.read_layers(str(tmp_path / f"{name}_0005.exr")) for name in ("all", "chunk", "seek")}
    first = imaging.read_layers(str(tmp_path / "all_0001.exr"))
    for name in ("chunk", "seek"):
        for layer in ("Combined", "Visibility"):
            assert (frames[name][layer] == frames["all"][layer]).all(), f"{name} {layer}"
    # The animation moved things: frame 5 is not frame 1.
    assert (first["Combined"] != frames["all"]["Combined"]).mean() > 0.1
