"""Scene settings of the engine: `scene.adaptive_ssm`.

Every property but Stats File is built from the native module's
settings_schema(), the one declaration of each setting
(native/render/settings.def): its type, default, range, items and tooltip.
A setting added there appears here, in its panel (ui.py) and in
render_kwargs() with no Python change."""
import functools

import bpy

from . import session


@functools.cache
def native_schema():
    return tuple(session.native_module().settings_schema())


def schema():
    """The native settings that are Blender properties, in their order."""
    return [s for s in native_schema() if s["blender"]]


def _description(s):
    section = f" (section {s['section']})" if s["section"] else ""
    methods = s["methods"]
    applies = ""
    if methods:
        labels = {m[0]: m[1] for m in next(x for x in native_schema() if x["name"] == "method")["items"]}
        applies = " and ".join(labels[m] for m in methods) + ": "
    return applies + s["description"] + section


def blender_property(s):
    """The bpy.props property of one schema entry. An int with allowed
    values (pattern, light split) is an enum of their decimal strings."""
    common = dict(name=s["label"], description=_description(s))
    if s["kind"] == "bool":
        return bpy.props.BoolProperty(default=s["default"], **common)
    if s["items"]:
        items = [(name, label, tip) for name, label, tip, _ in s["items"]]
        default = s["default"] if s["kind"] == "enum" else str(s["default"])
        return bpy.props.EnumProperty(items=items, default=default, **common)
    if s["kind"] == "int":
        return bpy.props.IntProperty(default=s["default"], min=int(s["min"]), max=int(s["max"]),
                                     soft_min=int(s["soft_min"]), soft_max=int(s["soft_max"]), **common)
    return bpy.props.FloatProperty(default=s["default"], min=s["min"], max=s["max"], soft_min=s["soft_min"],
                                   soft_max=s["soft_max"], subtype="PIXEL" if s["unit"] == "pixels" else "NONE",
                                   **common)


def blender_value(s, value):
    """A property's value as the native keyword takes it."""
    return int(value) if s["kind"] == "int" and s["items"] else value


def render_kwargs(settings):
    """The native Context.render() keywords for these scene settings."""
    return {s["name"]: blender_value(s, getattr(settings, s["blender"])) for s in schema()}


def render_threads(scene):
    """Blender's render threads (Performance > Threads) as the native
    `threads` keyword: 0 (every core) in Auto-detect mode."""
    return scene.render.threads if scene.render.threads_mode == "FIXED" else 0


def settings_class():
    annotations = {s["blender"]: blender_property(s) for s in schema()}
    # The add-on's own: where final renders write their stats.
    annotations["stats_path"] = bpy.props.StringProperty(
        name="Stats File", subtype="FILE_PATH", default="",
        description="When set, every render writes a JSON file here with the stage timings, "
                    "pixel counts and settings ('#' is replaced by the frame number)")
    return type("AdaptiveSSMSettings", (bpy.types.PropertyGroup,), {"__annotations__": annotations})


_classes = []


def register():
    cls = settings_class()
    bpy.utils.register_class(cls)
    _classes.append(cls)
    bpy.types.Scene.adaptive_ssm = bpy.props.PointerProperty(type=cls)


def unregister():
    del bpy.types.Scene.adaptive_ssm
    while _classes:
        bpy.utils.unregister_class(_classes.pop())
