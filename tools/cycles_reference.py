"""Renders the open scene with Cycles as this engine's reference. Run inside Blender:

    blender -b SCENE.blend --python tools/cycles_reference.py -- \\
        --out OUT.exr [--samples 256] [--no-shadows] [--resolution W H] [--seed 0] [--black-world]

Settings: tools/lib/assm_tools/render_setup.py cycles() (direct light only, 0.01 px filter,
no shadow-terminator offset); --no-shadows gives the unshadowed reference.
"""
import argparse
import sys

import bpy

from assm_tools import render_setup


def main(argv):
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--samples", type=int, default=256)
    ap.add_argument("--no-shadows", action="store_true")
    ap.add_argument("--resolution", type=int, nargs=2)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--black-world", action="store_true",
                    help="no world light (this engine renders lights only; Blender's startup world is grey)")
    args = ap.parse_args(argv)
    sc = bpy.context.scene
    render_setup.common(sc, resolution=args.resolution)
    render_setup.cycles(sc, args.samples, no_shadows=args.no_shadows, seed=args.seed)
    if args.black_world and sc.world is not None:
        sc.world.use_nodes = False
        sc.world.color = (0.0, 0.0, 0.0)
    render_setup.exr_output(sc, args.out)
    bpy.ops.render.render(write_still=True)
    print(f"cycles reference: {args.out} ({args.samples} spp, shadows {'off' if args.no_shadows else 'on'})")


main(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [])
