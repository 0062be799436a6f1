"""Adaptive Soft Shadows: a Blender render engine for the soft shadow mapping of
Guennebaud, Barthe and Paulin, "High-Quality Adaptive Soft Shadow Mapping" (EG 2007).

The native core (`_native`, built by tools/setup.sh, and its builds for newer
CPUs: native_builds.py) renders; this package only translates Blender data for
it. Blender-only modules are imported in register() so that the native module
can be used from plain Python too (`adaptive_ssm.native_builds.load()`).
"""

bl_info = {
    "name": "Adaptive Soft Shadows",
    "author": "Adaptive SSM team",
    "version": (0, 5, 0),
    "blender": (3, 4, 0),
    "location": "Render Properties > Render Engine > Adaptive Soft Shadows",
    "description": "Soft shadows from one shadow map per light (Guennebaud et al. 2007)",
    "category": "Render",
}


def register():
    from . import engine, properties, ui
    properties.register()
    engine.register()
    ui.register()


def unregister():
    from . import engine, properties, ui
    ui.unregister()
    engine.unregister()
    properties.unregister()
