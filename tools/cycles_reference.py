"""Renders the open scene with Cycles as this engine's reference. Run inside Blender:

    blender -b SCENE.blend --python tools/cycles_reference.py -- \
        --out OUT.exr [--samples 256] [--no-shadows] [--resolution W H] [--seed 0]

Direct light only (max_bounces 0), no denoising, no light threshold, black
world, Standard view transform, a 0.01 px pixel filter so that pixels are
sampled at their centres like the engine's. --no-shadows turns
`visible_shadow` off on every object: the unshadowed reference.
"""
import argparse
import sys

import bpy


def main(argv):
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--samples", type=int, default=256)
    ap.add_argument("--no-shadows", action="store_true")
    ap.add_argument("--resolution", type=int, nargs=2)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)

    sc = bpy.context.scene
    sc.render.engine = "CYCLES"
    cy = sc.cycles
    cy.device = "CPU"
    cy.samples = args.samples
    cy.use_adaptive_sampling = False
    cy.use_denoising = False
    cy.max_bounces = 0
    cy.diffuse_bounces = cy.glossy_bounces = cy.transmission_bounces = 0
    cy.light_sampling_threshold = 0.0
    cy.filter_width = 0.01
    cy.seed = args.seed
    sc.render.film_transparent = False
    sc.view_settings.view_transform = "Standard"
    sc.view_settings.look = "None"
    sc.view_settings.exposure = 0.0
    sc.view_settings.gamma = 1.0
    if args.resolution:
        sc.render.resolution_x, sc.render.resolution_y = args.resolution
        sc.render.resolution_percentage = 100
    # Cycles lifts shadow rays off smooth low-poly surfaces ("shadow terminator
    # geometry offset", 0.1 by default), which lights points that the geometry
    # itself shadows. A shadow-map method sees the geometry as it is, so the
    # references do too.
    for obj in sc.objects:
        if hasattr(obj, "cycles") and hasattr(obj.cycles, "shadow_terminator_geometry_offset"):
            obj.cycles.shadow_terminator_geometry_offset = 0.0
        if hasattr(obj.cycles if hasattr(obj, "cycles") else None, "shadow_terminator_offset"):
            obj.cycles.shadow_terminator_offset = 0.0
    if args.no_shadows:
        for obj in sc.objects:
            if obj.type != "LIGHT":
                obj.visible_shadow = False
    sc.render.image_settings.file_format = "OPEN_EXR"
    sc.render.image_settings.color_depth = "32"
    sc.render.image_settings.color_mode = "RGBA"
    sc.render.filepath = args.out
    bpy.ops.render.render(write_still=True)
    print(f"cycles reference: {args.out} ({args.samples} spp, shadows {'off' if args.no_shadows else 'on'})")


main(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [])
