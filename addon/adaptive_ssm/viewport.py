"""The viewport in Rendered mode: Blender's thread hands changes over and
draws the newest finished frame; frames render on the native render thread
(Context.submit / poll), so Blender never waits for one.

Per viewport one ViewportSession with its own native Context. view_update
keeps the native scene in step through export.Exporter (a moved object
exports and uploads no geometry; an edited mesh exports only that mesh);
view_draw turns the viewport's view and projection into a camera and asks
for frames: a cheap one at 1/PREVIEW_DIVISOR resolution as soon as the view
or the scene changes, then the full one. A resize waits RESIZE_SETTLE_S for
the user to stop dragging.
"""
import time
import weakref

import bpy
import numpy as np

from . import export
from .properties import render_kwargs

PREVIEW_DIVISOR = 4
RESIZE_SETTLE_S = 0.2
POLL_INTERVAL_S = 0.02  # a tick only checks whether the frame is ready
HALF_MAX = 65504.0  # half floats overflow above this

# Events of every session, newest last: (time.perf_counter(), what, details).
# Tests and the status line read it.
LOG = []


def log(what, **details):
    LOG.append((time.perf_counter(), what, details))
    del LOG[:-500]


class ViewportSession:
    def __init__(self, engine, native):
        self.native = native
        self.ctx = native.Context()
        # Previews render on a context of their own: alternating sizes on one
        # would reallocate its G-buffer, shadow map and HSM every frame.
        self.preview_ctx = None
        self.exporter = export.Exporter(native)
        self.engine_ref = weakref.ref(engine)
        self.scene_version = 0
        self.synced = False
        self.request = None      # what the viewport shows now: (key, camera args, size)
        self.in_flight = None    # (key, divisor, submitted at, cancelled)
        self.shown = None        # (key, divisor) of the frame on screen
        self.texture = None
        self.frame_ms = None
        self.size_changed_at = 0.0
        self.last_size = None
        self.error = None
        self.closed = False
        self._timer = None

    # --- Blender's thread: changes ------------------------------------------
    def update(self, depsgraph):
        dirty = set()
        if self.synced:
            for u in depsgraph.updates:
                if isinstance(u.id, bpy.types.Object) and u.is_updated_geometry:
                    dirty.add(u.id.name)
                    if u.id.data is not None:
                        dirty.add(u.id.data.name)
                elif isinstance(u.id, bpy.types.Mesh):
                    dirty.add(u.id.name)
        t0 = time.perf_counter()
        self.error = None  # an edit retries after an error: the view never stays frozen
        self.exporter.sync(depsgraph, None if not self.synced else dirty)
        self.synced = True
        self.scene_version += 1
        log("sync", meshes_exported=self.exporter.exported_meshes, seconds=time.perf_counter() - t0,
            dirty=sorted(dirty))

    # --- Blender's thread: drawing ------------------------------------------
    def draw(self, context, depsgraph):
        region, rv3d = context.region, context.region_data
        width, height = region.width, region.height
        view = np.array(rv3d.view_matrix, np.float32)
        proj = np.array(rv3d.window_matrix, np.float32)
        settings = render_kwargs(depsgraph.scene.adaptive_ssm)
        settings.pop("debug", None)
        key = (view.tobytes(), proj.tobytes(), width, height, self.scene_version, tuple(sorted(settings.items())))
        now = time.perf_counter()
        if (width, height) != self.last_size:
            if self.last_size is not None:
                self.size_changed_at = now
            self.last_size = (width, height)
        self.collect()
        if self.in_flight is not None and self.in_flight[0] != key and self.in_flight[1] == 1 and not self.in_flight[3]:
            # A newer view or edit supersedes the full frame in flight: it
            # stops between tiles (CPU backend) or dispatches, and the new
            # preview follows. Previews finish (they are short), so a drag
            # keeps showing frames.
            self.context_for(self.in_flight[1]).cancel()
            self.in_flight = self.in_flight[:3] + (True,)
        if self.in_flight is None and self.error is None:
            if self.shown is None or self.shown[0] != key:
                if now - self.size_changed_at >= RESIZE_SETTLE_S:
                    self.submit(key, view, proj, width, height, PREVIEW_DIVISOR, settings)
            elif self.shown[1] != 1:
                self.submit(key, view, proj, width, height, 1, settings)
        self.blit(depsgraph.scene, width, height)
        self.status(width, height)
        if self.in_flight is not None or (self.shown is not None and self.shown[0] != key):
            self.watch()

    def submit(self, key, view, proj, width, height, divisor, settings):
        w, h = max(1, width // divisor), max(1, height // divisor)
        camera = self.native.Camera(view, proj, w, h)
        if divisor > 1:  # the cheap frame: smaller maps too
            settings = dict(settings, shadow_map_size=min(settings["shadow_map_size"], 512))
        try:
            if divisor > 1 and self.preview_ctx is None:
                self.preview_ctx = self.native.Context()
            # Rows from the bottom, as the texture takes them.
            self.context_for(divisor).submit(self.exporter.scene, camera, bottom_up=True, **settings)
        except Exception as e:  # shown in the viewport, never a crash
            self.error = str(e)
            log("error", message=self.error)
            return
        self.in_flight = (key, divisor, time.perf_counter(), False)  # False: not cancelled
        log("submit", divisor=divisor, width=w, height=h)

    def context_for(self, divisor):
        return self.ctx if divisor == 1 else self.preview_ctx

    def collect(self):
        if self.in_flight is None:
            return
        try:
            out = self.context_for(self.in_flight[1]).poll()
        except self.native.Cancelled:
            self.in_flight = None  # superseded: the next draw submits the newer frame
            log("superseded")
            return
        except Exception as e:
            self.error = str(e)
            self.in_flight = None
            log("error", message=self.error)
            return
        if out is None:
            return
        key, divisor, started, _ = self.in_flight
        self.in_flight = None
        self.frame_ms = 1e3 * (time.perf_counter() - started)
        self.upload(out["combined"])
        self.shown = (key, divisor)
        log("frame", divisor=divisor, ms=self.frame_ms, width=out["combined"].shape[1],
            height=out["combined"].shape[0], backend=out["stats"]["backend"], stage_ms=out["stats"]["stage_ms"])

    def upload(self, combined):
        import gpu
        h, w = combined.shape[:2]
        rgba = np.clip(combined, 0.0, HALF_MAX).astype(np.float32)
        rgba[..., 3] = 1.0
        buf = gpu.types.Buffer("FLOAT", w * h * 4, rgba.ravel())
        self.texture = gpu.types.GPUTexture((w, h), format="RGBA16F", data=buf)

    def blit(self, scene, width, height):
        if self.texture is None:
            return
        import gpu
        from gpu_extras.presets import draw_texture_2d  # not in background mode: imported here
        engine = self.engine_ref()
        gpu.state.blend_set("ALPHA_PREMULT")
        engine.bind_display_space_shader(scene)
        draw_texture_2d(self.texture, (0, 0), width, height)
        engine.unbind_display_space_shader()
        gpu.state.blend_set("NONE")

    def status(self, width, height):
        engine = self.engine_ref()
        if self.error:
            engine.update_stats("", f"Adaptive Soft Shadows: {self.error}")
            return
        parts = []
        if self.frame_ms is not None:
            quality = "full" if self.shown and self.shown[1] == 1 else f"1/{PREVIEW_DIVISOR} preview"
            parts.append(f"frame {self.frame_ms:.0f} ms ({quality})")
        if self.in_flight is not None:
            parts.append("rendering" if self.in_flight[1] == 1 else "rendering preview")
        engine.update_stats("", " | ".join(parts) or "starting")

    def watch(self):
        """Redraws the viewport while a frame is rendering, so the finished
        one shows without waiting for the user (a timer, not a busy loop)."""
        if self._timer is not None:
            return
        session = weakref.ref(self)

        def tick():
            s = session()
            if s is None or s.closed:
                return None
            engine = s.engine_ref()
            # Redraw only when there is something new to show: on a software
            # GL a viewport redraw costs the render threads their cores.
            if s.in_flight is None or s.context_for(s.in_flight[1]).ready:
                try:
                    engine.tag_redraw()
                except (ReferenceError, AttributeError):
                    return None
            if s.in_flight is None and s.shown is not None and s.shown[1] == 1:
                s._timer = None
                return None
            return POLL_INTERVAL_S

        self._timer = tick
        bpy.app.timers.register(tick, first_interval=POLL_INTERVAL_S)

    def close(self):
        """Stops cleanly: the frame in flight finishes, then the render thread
        and its GL objects go."""
        if self.closed:
            return
        self.closed = True
        if self._timer is not None:
            if bpy.app.timers.is_registered(self._timer):
                bpy.app.timers.unregister(self._timer)
            self._timer = None
        self.ctx.close()
        if self.preview_ctx is not None:
            self.preview_ctx.close()
        self.texture = None
        log("closed")


# --- the engine's viewport callbacks (engine.py forwards them) ---------------
def view_update(engine, context, depsgraph):
    session = getattr(engine, "_viewport", None)
    try:
        if session is None:
            from .session import native_module
            session = engine._viewport = ViewportSession(engine, native_module())
        session.update(depsgraph)
    except Exception as e:  # shown in the viewport's status, never a crash
        engine.update_stats("", f"Adaptive Soft Shadows: {e}")
        if session is not None:
            session.error = str(e)


def view_draw(engine, context, depsgraph):
    session = getattr(engine, "_viewport", None)
    if session is not None:
        session.draw(context, depsgraph)


def close(engine):
    session = getattr(engine, "_viewport", None)
    if session is not None:
        session.close()
