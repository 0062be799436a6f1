"""F12 and animation frames (`blender -b -f`, `-a`): the scene exported
through the session's exporter, rendered on the native render thread with
progress and Esc, and written as render passes. Functions of the engine
instance Blender passes in (engine.py forwards its callbacks here)."""
import json
import os
import time
import warnings

import bpy
import numpy as np

from . import export, session
from .properties import render_kwargs, render_threads

PASS_VISIBILITY = "Visibility"  # all lights; "Visibility <light>" per light
PROGRESS_INTERVAL_S = 0.25  # the progress bar moves at most this often (see wait_for_frame)
# Debug passes (scene.adaptive_ssm.debug_passes): channel of the native
# debug image each one shows, for the first soft-shadowed light.
DEBUG_PASSES = (("Shadow Class", 0), ("Shadow Level", 1), ("Shadow Kernel", 2), ("Shadow Computed", 3))


def stats_file(path, frame):
    path = bpy.path.abspath(path)
    if "#" in path:
        run = len(path) - len(path.rstrip("#")) if path.endswith("#") else path.count("#")
        path = path.replace("#" * run, str(frame).zfill(run), 1)
    return path


def write_pass(render_pass, image):
    """Writes an (H, W[, C]) bottom-row-first array (the native frame's with
    bottom_up=True, Blender's order) into a render pass: a contiguous float32
    array goes in as it is, without a copy (a copy's fresh pages took over
    half as long as the write itself)."""
    pixels = np.ascontiguousarray(image, dtype=np.float32)
    render_pass.rect.foreach_set(pixels.reshape(-1, render_pass.channels))


def register_passes(engine, scene=None, renderlayer=None):
    """The passes a frame writes: Combined, Visibility (and one per light),
    Depth where the view layer asks for Blender's Z pass, the debug passes."""
    engine.register_pass(scene, renderlayer, "Combined", 4, "RGBA", "COLOR")
    engine.register_pass(scene, renderlayer, PASS_VISIBILITY, 1, "X", "VALUE")
    if renderlayer is not None and renderlayer.use_pass_z:
        engine.register_pass(scene, renderlayer, "Depth", 1, "Z", "VALUE")
    if scene is None:
        return
    # One Visibility pass per light, named after it (for the compositor).
    for obj in scene.objects:
        if obj.type == "LIGHT":
            engine.register_pass(scene, renderlayer, f"{PASS_VISIBILITY} {obj.name}", 1, "X", "VALUE")
    if scene.adaptive_ssm.debug_passes:
        for name, _ in DEBUG_PASSES:
            engine.register_pass(scene, renderlayer, name, 1, "X", "VALUE")



def render(engine, depsgraph):
    """An F12 or animation frame: export, render on the native thread, write
    the passes (and the stats file where asked)."""
    scene = depsgraph.scene
    settings = scene.adaptive_ssm
    width, height = export.render_size(scene)
    started = time.perf_counter()
    try:
        native = session.native_module()
        engine.update_stats("", "Exporting scene")
        native_scene, light_names, notes = session.final_exporter(native, scene).sync(depsgraph)
        notes = list(notes)
        camera = export.export_camera(native, depsgraph, width, height)
        notes += export.camera_warnings(depsgraph)
        exported = time.perf_counter()
        if engine.test_break():
            return
        engine.update_progress(0.2)
        engine.update_stats("", f"Rendering {native_scene.triangle_count} triangles, "
                              f"{len(light_names)} lights")
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            want_depth = depsgraph.view_layer.use_pass_z  # Blender's Z pass
            out = wait_for_frame(engine, native, native_scene, camera,
                                      dict(render_kwargs(settings), threads=render_threads(scene),
                                           stage_times=bool(settings.stats_path), depth=want_depth,
                                           bottom_up=True))
        notes += [str(w.message) for w in caught]
        if out is None:  # cancelled: nothing is written
            return
    except Exception as e:  # shown to the user, never a crash
        engine.report({"ERROR"}, f"Adaptive Soft Shadows: {e}")
        return
    for note in notes:
        engine.report({"WARNING"}, note)

    if not scene.render.film_transparent:
        out["combined"][..., 3] = 1.0  # the (black) world is opaque, as in Cycles
    engine.add_pass(PASS_VISIBILITY, 1, "X")
    light_passes = [(f"{PASS_VISIBILITY} {name}", v) for name, v in zip(out["light_names"], out["light_visibility"])]
    for name, _ in light_passes:
        engine.add_pass(name, 1, "X")
    debug = out.get("debug")
    if debug is not None:
        for name, _ in DEBUG_PASSES:
            engine.add_pass(name, 1, "X")
    depth = out.get("depth")
    if depth is not None:
        engine.add_pass("Depth", 1, "Z")
    result = engine.begin_result(0, 0, width, height)
    try:
        layer = result.layers[0]
        # Blender's rows start at the bottom, as the frame's (bottom_up).
        write_pass(layer.passes["Combined"], out["combined"])
        visibility = layer.passes.find_by_name(PASS_VISIBILITY, "")
        if visibility is not None:
            write_pass(visibility, out["visibility"])
        for name, v in light_passes:
            p = layer.passes.find_by_name(name, "")
            if p is not None:
                write_pass(p, v)
        if depth is not None:  # camera-space depth, 1e10 where nothing is seen (as Cycles)
            p = layer.passes.find_by_name("Depth", "")
            if p is not None:
                write_pass(p, depth)
        if debug is not None:
            for name, channel in DEBUG_PASSES:
                p = layer.passes.find_by_name(name, "")
                if p is not None:
                    write_pass(p, debug[..., channel])
    finally:
        engine.end_result(result)
    engine.update_progress(1.0)
    finished = time.perf_counter()
    stats = out["stats"]
    engine.update_stats("", f"Adaptive Soft Shadows: {settings.method} on the {stats['backend']}, "
                          f"{finished - exported:.2f} s")

    if settings.stats_path:
        stats = out["stats"]
        record = {
            "engine": engine.bl_idname,
            "scene": scene.name,
            "frame": scene.frame_current,
            "method": settings.method,
            "backend": stats["backend"],
            "raster_backend": stats["raster_backend"],
            "cpu_level": stats["cpu_level"],
            "software_gl_threads": stats["software_gl_threads"],
            "settings": dict(render_kwargs(settings), threads=render_threads(scene), width=width, height=height),
            "lights": light_names,
            "gpu_ms": stats["gpu_ms"],
            "stage_ms": stats["stage_ms"],
            "counters": stats["counters"],
            "warnings": notes,
            "export_seconds": exported - started,
            "frame_seconds": out["frame_seconds"],
            "render_seconds": finished - exported,
            "wall_seconds": finished - started,
        }
        path = stats_file(settings.stats_path, scene.frame_current)
        try:
            os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
            with open(path, "w") as f:
                json.dump(record, f, indent=2)
        except OSError as e:
            engine.report({"WARNING"}, f"could not write stats to {path}: {e}")


def wait_for_frame(engine, native, native_scene, camera, kwargs):
    """Renders on the native thread while Blender's stays responsive: the
    progress bar follows the frame, and Esc (test_break) cancels it
    within a tile. Returns the frame, or None when cancelled.

    Each progress update redraws Blender's status bar, and Blender reads
    keys only between redraws, which are slow where its interface is
    drawn in software: so the bar moves at most every PROGRESS_INTERVAL_S
    and only by whole percents."""
    ctx = session.shared_context(kwargs.get("threads", 0))
    submitted = time.perf_counter()
    ctx.submit(native_scene, camera, **kwargs)
    shown, shown_at = -1.0, 0.0
    while True:
        try:
            out = ctx.poll(timeout=0.02)
        except native.Cancelled:
            return None
        if out is not None:
            out["frame_seconds"] = time.perf_counter() - submitted  # the native frame alone
            return out
        if engine.test_break():
            ctx.cancel()
        progress, now = round(0.2 + 0.75 * ctx.progress, 2), time.perf_counter()
        if progress != shown and now - shown_at >= PROGRESS_INTERVAL_S:
            engine.update_progress(progress)
            shown, shown_at = progress, now
