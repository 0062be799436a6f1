"""The render engine ADAPTIVE_SSM. As Cycles' add-on does, the engine class
only forwards Blender's callbacks: F12 and animation frames to final.py,
the Rendered viewport to viewport.py; what lives across frames is in
session.py."""
import bpy

from . import final, session, viewport


class AdaptiveSSMEngine(bpy.types.RenderEngine):
    bl_idname = "ADAPTIVE_SSM"
    bl_label = "Adaptive Soft Shadows"
    bl_use_preview = False
    bl_use_postprocess = True

    def render(self, depsgraph):
        final.render(self, depsgraph)

    def update_render_passes(self, scene=None, renderlayer=None):
        final.register_passes(self, scene, renderlayer)

    def view_update(self, context, depsgraph):
        viewport.view_update(self, context, depsgraph)

    def view_draw(self, context, depsgraph):
        viewport.view_draw(self, context, depsgraph)

    def __del__(self):
        viewport.close(self)


def register():
    bpy.utils.register_class(AdaptiveSSMEngine)


def unregister():
    bpy.utils.unregister_class(AdaptiveSSMEngine)
    session.release_context()
