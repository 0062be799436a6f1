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
    ("ADAPTIVE", "Adaptive", "The paper's full method: SSM with the light-space multi-resolution of "
                 "section 5.1 (coarser HSM levels keep the kernel near Kernel Threshold texels, blended "
                 "across level changes) and the screen-space selection of section 5.2 (fewer pixels "
                 "computed in wide penumbrae, the rest reconstructed by pull-push)"),
    ("REFERENCE", "Reference", "Ground truth: one hard shadow map per stratified point on the light "
                  "(Light Samples), as in the paper's figure 1; slow"),
]

INTEGRALS = [
    ("WEIGHTED", "Irradiance", "Each back-projected edge adds its term of Lambert's form factor: "
                 "visibility times unshadowed light is exact, as Cycles computes it (section 4.2)"),
    ("AREA", "Light Area", "The paper's plain area: visibility is the unoccluded fraction of the light's area"),
]


DEVICES = [
    ("AUTO", "Automatic", "The CPU where OpenGL is a software rasteriser (Mesa llvmpipe: render farms, "
             "containers, machines without a GPU driver), else the GPU"),
    ("GPU", "GPU", "Every per-pixel stage as OpenGL compute shaders"),
    ("CPU", "CPU", "OpenGL rasterises the G-buffer and shadow maps; every other stage runs on all "
            "render threads of the CPU"),
]


class AdaptiveSSMSettings(bpy.types.PropertyGroup):
    method: bpy.props.EnumProperty(
        name="Method", items=METHODS, default="ADAPTIVE",
        description="How shadows are computed")
    device: bpy.props.EnumProperty(
        name="Device", items=DEVICES, default="AUTO",
        description="Where the per-pixel stages run (classification, visibility, pull-push, shading); "
                    "the CPU follows Performance > Threads")
    shadow_map_size: bpy.props.IntProperty(
        name="Shadow Map Size", default=2048, min=16, soft_max=8192, max=16384,
        description="Texels per side of each light's shadow map (paper section 3)")
    shadow_bias: bpy.props.FloatProperty(
        name="Shadow Bias", default=1.0, min=0.0, soft_max=10.0, max=100.0,
        description="Slope-scaled depth bias in shadow-map texels; raise it if surfaces shadow themselves "
                    "(the shadow-map test of section 3)")
    fit_to_view: bpy.props.BoolProperty(
        name="Fit to View", default=True,
        description="Fit each area, spot and sun shadow map to the surfaces the camera sees and the "
                    "occluders that can shadow them, for sharper shadows from the same map size; the maps "
                    "change as the camera moves. Off: each map covers the whole scene")
    light_split: bpy.props.EnumProperty(
        name="Light Split", default="0",
        items=[("0", "Automatic", "Split where a light is large against its distance to the nearest occluder "
                "(each part at most 1 radian seen from it, up to 3x3)"),
               ("1", "Off", "One shadow map per light"),
               ("2", "2x2", "Four parts per light"), ("3", "3x3", "Nine parts per light"),
               ("4", "4x4", "Sixteen parts per light")],
        description="Soft Shadow Mapping and Adaptive: split square and rectangular area lights into parts "
                    "with a shadow map each, which reduces the single-shadow-map approximation where large "
                    "occluders are close to a large light (paper section 8); each part costs a shadow map. "
                    "With the Irradiance integral only (the Light Area one measures the whole light)")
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
    light_adaptive: bpy.props.BoolProperty(
        name="Light-Space Multi-Resolution", default=True,
        description="Adaptive: read coarser HSM levels where the kernel exceeds Kernel Threshold, so the "
                    "cost stays nearly independent of the light size (section 5.1)")
    screen_adaptive: bpy.props.BoolProperty(
        name="Screen-Space Multi-Resolution", default=True,
        description="Adaptive: compute fewer pixels where the penumbra is wide on screen (equations 4-6) "
                    "and fill the others by pull-push; full sampling near depth and normal edges "
                    "(section 5.2)")
    s_min: bpy.props.FloatProperty(
        name="Minimum Penumbra", default=16.0, min=0.5, soft_max=64.0, max=10000.0, subtype="PIXEL",
        description="Adaptive: s_min of equation 6, the screen-space penumbra width in pixels below which "
                    "every pixel is computed (the paper suggests 16; section 5.2)")
    pattern_size: bpy.props.EnumProperty(
        name="Pattern", default="4",
        items=[("2", "2x2", "At most 1 pixel in 4 skipped"), ("4", "4x4", "Down to 1 pixel in 16 (the paper's)"),
               ("8", "8x8", "Down to 1 pixel in 64"), ("16", "16x16", "Down to 1 pixel in 256")],
        description="Adaptive: width of the dithering pattern that thins out pixels in wide penumbrae; "
                    "larger ones skip more (figure 9, section 5.2)")
    debug_passes: bpy.props.BoolProperty(
        name="Debug Passes", default=False,
        description="Adds render passes for the first soft-shadowed light: Shadow Class (0 lit, "
                    "1 umbra, 2 penumbra, section 3), Shadow Level (the continuous HSM level of "
                    "section 5.1), Shadow Kernel (the kernel width of equation 1, in texels) and "
                    "Shadow Computed (1 where the visibility was computed); of the first part of a split light")
    stats_path: bpy.props.StringProperty(
        name="Stats File", subtype="FILE_PATH", default="",
        description="When set, every render writes a JSON file here with the stage timings, "
                    "pixel counts and settings ('#' is replaced by the frame number)")


def render_threads(scene):
    """Blender's render threads (Performance > Threads) as the native
    `threads` keyword: 0 (every core) in Auto-detect mode."""
    return scene.render.threads if scene.render.threads_mode == "FIXED" else 0


def render_kwargs(s):
    """The native Context.render() keywords for these settings."""
    return dict(method=s.method, device=s.device, shadow_map_size=s.shadow_map_size, bias=s.shadow_bias,
                contour_t=s.contour_t, integral=s.integral, light_samples=s.light_samples,
                kernel_threshold=s.kernel_threshold, blend_width=s.blend_width,
                light_adaptive=s.light_adaptive, screen_adaptive=s.screen_adaptive,
                s_min=s.s_min, pattern_size=int(s.pattern_size), fit_to_view=s.fit_to_view,
                light_split=int(s.light_split), debug=s.debug_passes)


def register():
    bpy.utils.register_class(AdaptiveSSMSettings)
    bpy.types.Scene.adaptive_ssm = bpy.props.PointerProperty(type=AdaptiveSSMSettings)


def unregister():
    del bpy.types.Scene.adaptive_ssm
    bpy.utils.unregister_class(AdaptiveSSMSettings)
