"""The add-on's panels in Render Properties, and Blender's own Light,
Material, World and Camera panels opened to this engine. Panels only draw
the settings of properties.py; nothing here renders."""
import bpy

from .engine import AdaptiveSSMEngine


class AdaptiveSSMPanel:
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "render"
    COMPAT_ENGINES = {AdaptiveSSMEngine.bl_idname}

    @classmethod
    def poll(cls, context):
        return context.engine in cls.COMPAT_ENGINES


class RENDER_PT_adaptive_ssm(AdaptiveSSMPanel, bpy.types.Panel):
    bl_label = "Adaptive Soft Shadows"

    def draw(self, context):
        s = context.scene.adaptive_ssm
        layout = self.layout
        layout.use_property_split = True
        layout.prop(s, "method")
        layout.prop(s, "device")
        layout.prop(s, "integral")
        layout.prop(s, "contour_t")
        col = layout.column()
        col.active = s.method == "REFERENCE"
        col.prop(s, "light_samples")


class AdaptiveSSMSubPanel(AdaptiveSSMPanel):
    """A group of settings: `props` drawn under the header; `toggle`, when
    set, is the switch in the header, and the group is live only with it on
    and the method ADAPTIVE."""
    bl_parent_id = "RENDER_PT_adaptive_ssm"
    props = ()
    toggle = None

    def draw_header(self, context):
        if self.toggle:
            self.layout.prop(context.scene.adaptive_ssm, self.toggle, text="")

    def draw(self, context):
        s = context.scene.adaptive_ssm
        layout = self.layout
        layout.use_property_split = True
        if self.toggle:
            layout.active = s.method == "ADAPTIVE" and getattr(s, self.toggle)
        for name in self.props:
            layout.prop(s, name)


class RENDER_PT_adaptive_ssm_shadow_map(AdaptiveSSMSubPanel, bpy.types.Panel):
    bl_label = "Shadow Map"
    props = ("shadow_map_size", "shadow_bias", "fit_to_view", "light_split")


class RENDER_PT_adaptive_ssm_light_space(AdaptiveSSMSubPanel, bpy.types.Panel):
    bl_label = "Light-Space Adaptivity"
    toggle = "light_adaptive"
    props = ("kernel_threshold", "blend_width")


class RENDER_PT_adaptive_ssm_screen_space(AdaptiveSSMSubPanel, bpy.types.Panel):
    bl_label = "Screen-Space Adaptivity"
    toggle = "screen_adaptive"
    props = ("s_min", "pattern_size")


class RENDER_PT_adaptive_ssm_debug(AdaptiveSSMSubPanel, bpy.types.Panel):
    bl_label = "Debug"
    bl_options = {"DEFAULT_CLOSED"}
    props = ("debug_passes", "stats_path")


PANELS = (RENDER_PT_adaptive_ssm, RENDER_PT_adaptive_ssm_shadow_map, RENDER_PT_adaptive_ssm_light_space,
          RENDER_PT_adaptive_ssm_screen_space, RENDER_PT_adaptive_ssm_debug)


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
    for panel in PANELS:
        bpy.utils.register_class(panel)
    for panel in _blender_panels():
        panel.COMPAT_ENGINES.add(AdaptiveSSMEngine.bl_idname)


def unregister():
    for panel in _blender_panels():
        panel.COMPAT_ENGINES.discard(AdaptiveSSMEngine.bl_idname)
    for panel in reversed(PANELS):
        bpy.utils.unregister_class(panel)
