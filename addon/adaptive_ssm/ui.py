"""The add-on's panels in Render Properties, and Blender's own Light,
Material, World and Camera panels opened to this engine. The panels and
their order come from the native settings schema (properties.schema());
nothing here renders."""
import re

import bpy

from . import properties
from .engine import AdaptiveSSMEngine


# The add-on's own properties (not native settings), by panel.
ADDON_PROPERTIES = {"Debug": ("stats_path",)}
CLOSED_PANELS = {"Debug"}


class AdaptiveSSMPanel:
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "render"
    COMPAT_ENGINES = {AdaptiveSSMEngine.bl_idname}
    panel = ""  # the settings' `panel` in the native schema

    @classmethod
    def poll(cls, context):
        return context.engine in cls.COMPAT_ENGINES

    def settings(self):
        return [s for s in properties.schema() if s["panel"] == self.panel]

    def draw(self, context):
        st = context.scene.adaptive_ssm
        layout = self.layout
        layout.use_property_split = True
        header = next((s for s in self.settings() if s["header"]), None)
        if header:
            layout.active = getattr(st, header["blender"]) and applies(header, st)
        for s in self.settings():
            if s is not header:
                row = layout.row()
                row.active = applies(s, st)
                row.prop(st, s["blender"])
        for name in ADDON_PROPERTIES.get(self.panel, ()):
            layout.prop(st, name)


def applies(setting, st):
    """Whether the setting does anything with the chosen method (greyed out
    otherwise)."""
    return not setting["methods"] or st.method in setting["methods"]


class RENDER_PT_adaptive_ssm(AdaptiveSSMPanel, bpy.types.Panel):
    bl_label = "Adaptive Soft Shadows"


class AdaptiveSSMSubPanel(AdaptiveSSMPanel):
    """One `panel` of the schema under the main one; a setting marked
    `header` is the switch in its header."""
    bl_parent_id = "RENDER_PT_adaptive_ssm"

    def draw_header(self, context):
        header = next((s for s in self.settings() if s["header"]), None)
        if header:
            self.layout.prop(context.scene.adaptive_ssm, header["blender"], text="")


def panel_idname(label):
    return "RENDER_PT_adaptive_ssm_" + re.sub(r"[^a-z0-9]+", "_", label.lower()).strip("_")


def sub_panels():
    """A panel class per schema panel, in the order of their first setting."""
    labels = list(dict.fromkeys(s["panel"] for s in properties.schema() if s["panel"]))
    return [type(panel_idname(label), (AdaptiveSSMSubPanel, bpy.types.Panel),
                 {"bl_label": label, "panel": label,
                  "bl_options": {"DEFAULT_CLOSED"} if label in CLOSED_PANELS else set()})
            for label in labels]


_panels = []


def _blender_panels():
    """Blender's own Light, Material, World and Camera panels that EEVEE uses,
    so users edit lights as they are used to."""
    from bl_ui import properties_data_camera, properties_data_light, properties_material, properties_world
    for module in (properties_data_camera, properties_data_light, properties_material, properties_world):
        for name in dir(module):
            panel = getattr(module, name)
            engines = getattr(panel, "COMPAT_ENGINES", None)
            if isinstance(engines, set) and "BLENDER_EEVEE" in engines:
                yield panel


def register():
    _panels[:] = [RENDER_PT_adaptive_ssm] + sub_panels()
    for panel in _panels:
        bpy.utils.register_class(panel)
    for panel in _blender_panels():
        panel.COMPAT_ENGINES.add(AdaptiveSSMEngine.bl_idname)


def unregister():
    for panel in _blender_panels():
        panel.COMPAT_ENGINES.discard(AdaptiveSSMEngine.bl_idname)
    for panel in reversed(_panels):
        bpy.utils.unregister_class(panel)
    _panels.clear()
