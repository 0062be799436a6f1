"""Render settings shared by the tools that run inside Blender (the Cycles
references, tools/render_one.py): one place that says how each engine is set
up for a comparison with this engine."""
import bpy


def common(scene, resolution=None, scale=None):
    scene.render.film_transparent = False
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    if resolution:
        scene.render.resolution_x, scene.render.resolution_y = resolution
        scene.render.resolution_percentage = 100
    if scale:
        scene.render.resolution_percentage = int(scale)


def cycles(scene, samples, no_shadows=False, seed=0):
    """Direct light only (max_bounces 0), no denoising, no light threshold, a
    0.01 px filter (pixels sampled at their centres like this engine's), and
    no shadow-terminator geometry offset: it lifts shadow rays off smooth
    low-poly surfaces and so lights points their geometry shadows, which a
    shadow-map method cannot know. no_shadows turns visible_shadow off on
    every object: the unshadowed reference."""
    scene.render.engine = "CYCLES"
    cy = scene.cycles
    cy.device = "CPU"
    cy.samples = samples
    cy.use_adaptive_sampling = False
    cy.use_denoising = False
    cy.max_bounces = 0
    cy.diffuse_bounces = cy.glossy_bounces = cy.transmission_bounces = 0
    cy.light_sampling_threshold = 0.0
    cy.filter_width = 0.01
    cy.seed = seed
    for obj in scene.objects:
        ocy = getattr(obj, "cycles", None)
        for name in ("shadow_terminator_geometry_offset", "shadow_terminator_offset"):
            if ocy is not None and hasattr(ocy, name):
                setattr(ocy, name, 0.0)
        if no_shadows and obj.type != "LIGHT":
            obj.visible_shadow = False


def eevee(scene, samples):
    """EEVEE with soft shadows and nothing but direct light."""
    scene.render.engine = "BLENDER_EEVEE"
    ev = scene.eevee
    ev.taa_render_samples = samples
    ev.use_soft_shadows = True
    ev.shadow_cube_size = "2048"
    ev.shadow_cascade_size = "2048"
    ev.use_shadow_high_bitdepth = True
    for name in ("use_gtao", "use_bloom", "use_ssr", "use_volumetric_lights", "use_motion_blur"):
        if hasattr(ev, name):
            setattr(ev, name, False)
    scene.render.filter_size = 0.01 if hasattr(scene.render, "filter_size") else 1.5


def exr_output(scene, path, multilayer=False):
    s = scene.render.image_settings
    s.file_format = "OPEN_EXR_MULTILAYER" if multilayer else "OPEN_EXR"
    s.color_depth = "32"
    s.color_mode = "RGBA"
    scene.render.filepath = path
