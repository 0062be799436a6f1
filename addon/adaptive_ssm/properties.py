"""Scene settings of the engine: `scene.adaptive_ssm`."""
import bpy

METHODS = [
    ("NONE", "No Shadows", "Unshadowed direct light: the exact irradiance of every light"),
    ("HARD", "Hard Shadows", "One shadow map per light, tested from the light centre (paper section 3)"),
]


class AdaptiveSSMSettings(bpy.types.PropertyGroup):
    method: bpy.props.EnumProperty(
        name="Method", items=METHODS, default="HARD",
        description="How shadows are computed")
    shadow_map_size: bpy.props.IntProperty(
        name="Shadow Map Size", default=2048, min=16, soft_max=8192, max=16384,
        description="Texels per side of each light's shadow map (paper section 3)")
    shadow_bias: bpy.props.FloatProperty(
        name="Shadow Bias", default=1.0, min=0.0, soft_max=10.0, max=100.0,
        description="Slope-scaled depth bias in shadow-map texels; raise it if surfaces shadow themselves")
    stats_path: bpy.props.StringProperty(
        name="Stats File", subtype="FILE_PATH", default="",
        description="When set, every render writes a JSON file here with the stage timings, "
                    "pixel counts and settings ('#' is replaced by the frame number)")


def register():
    bpy.utils.register_class(AdaptiveSSMSettings)
    bpy.types.Scene.adaptive_ssm = bpy.props.PointerProperty(type=AdaptiveSSMSettings)


def unregister():
    del bpy.types.Scene.adaptive_ssm
    bpy.utils.unregister_class(AdaptiveSSMSettings)
