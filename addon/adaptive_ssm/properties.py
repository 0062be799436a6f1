"""Scene settings of the engine: `scene.adaptive_ssm`."""
import bpy

METHODS = [
    ("NONE", "No Shadows", "Unshadowed direct light: the exact irradiance of every light"),
    ("HARD", "Hard Shadows", "One shadow map per light, tested from the light centre (paper section 3)"),
    ("SSM", "Soft Shadow Mapping", "The paper's visibility (sections 3-4): contour edges of the "
            "occluders back-projected and radially integrated, at the finest shadow-map level"),
    ("GBP06", "Back-Projection (GBP06)", "Guennebaud et al. 2006: every occluding sample back-projected "
              "with gap filling; the baseline that overestimates shadows"),
    ("PCSS", "PCSS", "Percentage-closer soft shadows (Fernando 2005): blocker search, penumbra estimate, PCF"),
    ("ADAPTIVE", "Adaptive", "SSM with the light-space multi-resolution of section 5.1: the kernel is "
                 "kept near Kernel Threshold texels by reading coarser HSM levels, blended across level "
                 "changes (the screen-space part of section 5.2 comes later)"),
    ("REFERENCE", "Reference", "Ground truth: one hard shadow map per stratified point on the light "
                  "(Light Samples), as in the paper's figure 1; slow"),
]

INTEGRALS = [
    ("WEIGHTED", "Irradiance", "Each back-projected edge adds its term of Lambert's form factor: "
                 "visibility times unshadowed light is exact, as Cycles computes it (section 4.2)"),
    ("AREA", "Light Area", "The paper's plain area: visibility is the unoccluded fraction of the light's area"),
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
    integral: bpy.props.EnumProperty(
        name="Integral", items=INTEGRALS, default="WEIGHTED",
        description="What the radial integration of section 4.2 measures on the light")
    contour_t: bpy.props.FloatProperty(
        name="Contour t", default=0.0, min=-1.0, max=1.0,
        description="Grows (-1) or shrinks (+1) the occluder contour; 0 joins sample borders "
                    "(section 4.1)")
    light_samples: bpy.props.IntProperty(
        name="Light Samples", default=1024, min=1, max=65536,
        description="Hard shadow maps per light for the Reference method (the paper's figure 1 uses 1024)")
    kernel_threshold: bpy.props.FloatProperty(
        name="Kernel Threshold", default=32.0, min=1.0, soft_max=64.0, max=4096.0,
        description="Adaptive: the largest kernel in texels before a coarser HSM level is used "
                    "(t_k of equation 2, section 5.1)")
    blend_width: bpy.props.FloatProperty(
        name="Level Blending", default=0.05, min=0.0, max=0.5,
        description="Adaptive: width beta of the blending between two HSM levels, so no step shows "
                    "where the level changes (section 5.1)")
    debug_passes: bpy.props.BoolProperty(
        name="Debug Passes", default=False,
        description="Adds render passes for the first soft-shadowed light: Shadow Class (0 lit, "
                    "1 umbra, 2 penumbra, section 3), Shadow Level (the continuous HSM level of "
                    "section 5.1), Shadow Kernel (the kernel width of equation 1, in texels) and "
                    "Shadow Computed (1 where the visibility was computed)")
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
