"""The render engine ADAPTIVE_SSM: F12 and `blender -b` renders."""
import json
import os
import time
import warnings

import bpy
import numpy as np

from . import export, viewport
from .properties import render_kwargs, render_threads

PASS_VISIBILITY = "Visibility"  # all lights; "Visibility <light>" per light
PROGRESS_INTERVAL_S = 0.25  # the progress bar moves at most this often (see wait_for_frame)
# Debug passes (scene.adaptive_ssm.debug_passes): channel of the native
# debug image each one shows, for the first soft-shadowed light.
DEBUG_PASSES = (("Shadow Class", 0), ("Shadow Level", 1), ("Shadow Kernel", 2), ("Shadow Computed", 3))

_context = None  # one native Context per Blender session, reused by every render


def native_module():
    try:
        from . import _native
    except ImportError as e:
        raise RuntimeError(
            "the native module adaptive_ssm._native is missing or does not match this "
            f"Blender's Python ({e}); build it with tools/setup.sh") from e
    return _native


def shared_context():
    """The session's native Context, created on first use. Reused across frames
    so an animation keeps its GL context (see README, render farms)."""
    global _context
    if _context is None:
        _context = native_module().Context()
    return _context


_final = {}  # (file, scene) -> export.Exporter of F12 and animation renders


def final_exporter(native, scene):
    """The Exporter that F12 and animation renders of this file's scene share,
    so that frame after frame only changed meshes upload (the native scene and
    its GPU copy live on with the shared context)."""
    key = (bpy.data.filepath, scene.name)
    if key not in _final:
        _final.clear()  # another file or scene: let the old one go
        _final[key] = export.Exporter(native)
    return _final[key]


def release_context():
    _final.clear()
    global _context
    if _context is not None:
        _context.close()
        _context = None


def stats_file(path, frame):
    path = bpy.path.abspath(path)
    if "#" in path:
        run = len(path) - len(path.rstrip("#")) if path.endswith("#") else path.count("#")
        path = path.replace("#" * run, str(frame).zfill(run), 1)
    return path


def write_pass(render_pass, image):
    """Writes an (H, W[, C]) top-row-first array into a render pass."""
    pixels = np.ascontiguousarray(np.flipud(image), dtype=np.float32)
    render_pass.rect.foreach_set(pixels.reshape(-1, render_pass.channels))


class AdaptiveSSMEngine(bpy.types.RenderEngine):
    bl_idname = "ADAPTIVE_SSM"
    bl_label = "Adaptive Soft Shadows"
    bl_use_preview = False
    bl_use_postprocess = True

    # --- viewport (Rendered shading): see viewport.py --------------------------
    def view_update(self, context, depsgraph):
        session = getattr(self, "_viewport", None)
        try:
            if session is None:
                session = self._viewport = viewport.ViewportSession(self, native_module())
            session.update(depsgraph)
        except Exception as e:  # shown in the viewport's status, never a crash
            self.update_stats("", f"Adaptive Soft Shadows: {e}")
            if session is not None:
                session.error = str(e)

    def view_draw(self, context, depsgraph):
        session = getattr(self, "_viewport", None)
        if session is not None:
            session.draw(context, depsgraph)

    def __del__(self):
        session = getattr(self, "_viewport", None)
        if session is not None:
            session.close()

    def update_render_passes(self, scene=None, renderlayer=None):
        self.register_pass(scene, renderlayer, "Combined", 4, "RGBA", "COLOR")
        self.register_pass(scene, renderlayer, PASS_VISIBILITY, 1, "X", "VALUE")
        if renderlayer is not None and renderlayer.use_pass_z:
            self.register_pass(scene, renderlayer, "Depth", 1, "Z", "VALUE")
        if scene is None:
            return
        # One Visibility pass per light, named after it (for the compositor).
        for obj in scene.objects:
            if obj.type == "LIGHT":
                self.register_pass(scene, renderlayer, f"{PASS_VISIBILITY} {obj.name}", 1, "X", "VALUE")
        if scene.adaptive_ssm.debug_passes:
            for name, _ in DEBUG_PASSES:
                self.register_pass(scene, renderlayer, name, 1, "X", "VALUE")

    def render(self, depsgraph):
        scene = depsgraph.scene
        settings = scene.adaptive_ssm
        width, height = export.render_size(scene)
        started = time.perf_counter()
        try:
            native = native_module()
            self.update_stats("", "Exporting scene")
            native_scene, light_names, notes = final_exporter(native, scene).sync(depsgraph)
            notes = list(notes)
            camera = export.export_camera(native, depsgraph, width, height)
            notes += export.camera_warnings(depsgraph)
            exported = time.perf_counter()
            if self.test_break():
                return
            self.update_progress(0.2)
            self.update_stats("", f"Rendering {native_scene.triangle_count} triangles, "
                                  f"{len(light_names)} lights")
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                want_depth = depsgraph.view_layer.use_pass_z  # Blender's Z pass
                out = self.wait_for_frame(native, native_scene, camera,
                                          dict(render_kwargs(settings), threads=render_threads(scene),
                                               stage_times=bool(settings.stats_path), depth=want_depth))
            notes += [str(w.message) for w in caught]
            if out is None:  # cancelled: nothing is written
                return
        except Exception as e:  # shown to the user, never a crash
            self.report({"ERROR"}, f"Adaptive Soft Shadows: {e}")
            return
        for note in notes:
            self.report({"WARNING"}, note)

        if not scene.render.film_transparent:
            out["combined"][..., 3] = 1.0  # the (black) world is opaque, as in Cycles
        self.add_pass(PASS_VISIBILITY, 1, "X")
        light_passes = [(f"{PASS_VISIBILITY} {name}", v) for name, v in zip(out["light_names"], out["light_visibility"])]
        for name, _ in light_passes:
            self.add_pass(name, 1, "X")
        debug = out.get("debug")
        if debug is not None:
            for name, _ in DEBUG_PASSES:
                self.add_pass(name, 1, "X")
        depth = out.get("depth")
        if depth is not None:
            self.add_pass("Depth", 1, "Z")
        result = self.begin_result(0, 0, width, height)
        try:
            layer = result.layers[0]
            # Blender's rows start at the bottom, the native arrays' at the top.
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
            self.end_result(result)
        self.update_progress(1.0)
        finished = time.perf_counter()
        stats = out["stats"]
        self.update_stats("", f"Adaptive Soft Shadows: {settings.method} on the {stats['backend']}, "
                              f"{finished - exported:.2f} s")

        if settings.stats_path:
            stats = out["stats"]
            record = {
                "engine": self.bl_idname,
                "scene": scene.name,
                "frame": scene.frame_current,
                "method": settings.method,
                "backend": stats["backend"],
                "settings": dict(render_kwargs(settings), threads=render_threads(scene), width=width, height=height),
                "lights": light_names,
                "gpu_ms": stats["gpu_ms"],
                "stage_ms": stats["stage_ms"],
                "counters": stats["counters"],
                "warnings": notes,
                "export_seconds": exported - started,
                "render_seconds": finished - exported,
                "wall_seconds": finished - started,
            }
            path = stats_file(settings.stats_path, scene.frame_current)
            try:
                os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
                with open(path, "w") as f:
                    json.dump(record, f, indent=2)
            except OSError as e:
                self.report({"WARNING"}, f"could not write stats to {path}: {e}")


    def wait_for_frame(self, native, native_scene, camera, kwargs):
        """Renders on the native thread while Blender's stays responsive: the
        progress bar follows the frame, and Esc (test_break) cancels it
        within a tile. Returns the frame, or None when cancelled.

        Each progress update redraws Blender's status bar, and Blender reads
        keys only between redraws, which are slow where its interface is
        drawn in software: so the bar moves at most every PROGRESS_INTERVAL_S
        and only by whole percents."""
        ctx = shared_context()
        ctx.submit(native_scene, camera, **kwargs)
        shown, shown_at = -1.0, 0.0
        while True:
            try:
                out = ctx.poll(timeout=0.02)
            except native.Cancelled:
                return None
            if out is not None:
                return out
            if self.test_break():
                ctx.cancel()
            progress, now = round(0.2 + 0.75 * ctx.progress, 2), time.perf_counter()
            if progress != shown and now - shown_at >= PROGRESS_INTERVAL_S:
                self.update_progress(progress)
                shown, shown_at = progress, now


def register():
    bpy.utils.register_class(AdaptiveSSMEngine)


def unregister():
    bpy.utils.unregister_class(AdaptiveSSMEngine)
    release_context()
