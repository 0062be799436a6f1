"""Helpers for tests that run inside Blender (see run_tests.py)."""
import os

import bpy
import numpy as np
import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SCENES = os.path.join(ROOT, "blend_scenes")
REFERENCES = os.path.join(ROOT, "tests", "references")
from assm_tools import imaging  # tools/lib, linked into Blender's addons/modules by tools/blender

BUNDLED = sorted(f[:-6] for f in os.listdir(SCENES) if f.endswith(".blend"))
# Scenes of the paper's case (one area light) and scenes of one light type each.
PAPER_SCENES = [n for n in BUNDLED if not n.startswith("light")]
LIGHT_SCENES = [n for n in BUNDLED if n.startswith("light")]


def open_scene(name):
    bpy.ops.wm.open_mainfile(filepath=os.path.join(SCENES, name + ".blend"))
    return bpy.context.scene


def render_engine(tmp_path, method="HARD", resolution=(160, 120), engine="ADAPTIVE_SSM", stats=None):
    """F12-equivalent render of the open scene to a multilayer EXR; returns its layers."""
    sc = bpy.context.scene
    sc.render.engine = engine
    sc.render.resolution_x, sc.render.resolution_y = resolution
    sc.render.resolution_percentage = 100
    if engine == "ADAPTIVE_SSM":
        sc.adaptive_ssm.method = method
        sc.adaptive_ssm.stats_path = stats or ""
    sc.render.image_settings.file_format = "OPEN_EXR_MULTILAYER"
    sc.render.image_settings.color_depth = "32"
    path = str(tmp_path / f"{engine}_{method}.exr")
    sc.render.filepath = path
    bpy.ops.render.render(write_still=True)
    assert os.path.exists(path), "the render wrote no image"
    return imaging.read_layers(path)


def reference(name, shadows):
    return imaging.read_layers(os.path.join(
        REFERENCES, f"{name}_{'shadows' if shadows else 'no_shadows'}.exr"))["Combined"]
