"""Runs inside a real Blender window (under Xvfb; see tests/python/test_cancel_window.py):

    xvfb-run -a -s "-screen 0 1024x768x24" blender SCENE.blend --python-exit-code 1 \\
        --python tests/viewport/esc_check.py -- OUT_DIR METHOD DEVICE

Starts an F12 render of METHOD on DEVICE that takes far longer than the
test waits (REFERENCE at many samples, or SSM at 1280x960), presses a real Esc key in Blender's window through the X
server (XTEST, after xdotool gave Blender the focus) once the render runs, and records when the render job
ends and when the engine's render() returned. Writes OUT_DIR/esc.json (times, the stats file the engine writes only
for a finished frame, progress seen) and quits Blender. A step that waits
too long fails.
"""
import ctypes
import json
import os
import subprocess
import sys
import time
import traceback

import bpy

ARGS = sys.argv[sys.argv.index("--") + 1:]
OUT = os.path.abspath(ARGS[0])
METHOD, DEVICE = ARGS[1], ARGS[2]
os.makedirs(OUT, exist_ok=True)
TIMEOUT_S = 120.0
RUN_BEFORE_ESC_S = 1.5
result = {"ok": False, "events": {}}
state = {"phase": "start", "t0": time.time()}


def mark(name):
    result["events"].setdefault(name, time.time())


def on_pre(*_):
    mark("render_pre")


def on_cancel(*_):
    mark("render_cancel")


def on_complete(*_):
    mark("render_complete")


def finish(error=None):
    result["error"] = error
    result["ok"] = error is None
    with open(os.path.join(OUT, "esc.json"), "w") as f:
        json.dump(result, f, indent=2)
    bpy.ops.wm.quit_blender()


def focus_blender():
    """Gives Blender's windows the X input focus (there is no window manager)."""
    ids = subprocess.run(["xdotool", "search", "--name", "Blender"], capture_output=True, text=True).stdout.split()
    result["windows"] = ids
    for wid in ids:
        subprocess.run(["xdotool", "windowfocus", wid], capture_output=True)


def press_escape():
    """A real Esc press and release through the X server (the XTEST extension
    xdotool uses, called in-process so that the time of the press is exact)."""
    x11, xtst = ctypes.CDLL("libX11.so.6"), ctypes.CDLL("libXtst.so.6")
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
    x11.XKeysymToKeycode.argtypes = [ctypes.c_void_p, ctypes.c_ulong]
    x11.XFlush.argtypes = x11.XCloseDisplay.argtypes = [ctypes.c_void_p]
    xtst.XTestFakeKeyEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]
    display = x11.XOpenDisplay(None)
    if not display:
        raise RuntimeError("cannot open the X display")
    code = x11.XKeysymToKeycode(display, 0xFF1B)  # XK_Escape
    xtst.XTestFakeKeyEvent(display, code, 1, 0)
    xtst.XTestFakeKeyEvent(display, code, 0, 0)
    mark("esc")
    x11.XFlush(display)
    x11.XCloseDisplay(display)


def step():
    try:
        now = time.time()
        if now - state["t0"] > TIMEOUT_S:
            finish(f"timed out in phase {state['phase']}")
            return None
        if state["phase"] == "start":
            focus_blender()
            window = bpy.context.window_manager.windows[0]
            with bpy.context.temp_override(window=window):
                bpy.ops.render.render("INVOKE_DEFAULT")
            state["phase"] = "rendering"
            return 0.05
        if state["phase"] == "rendering":
            if "render_pre" in result["events"] and now - result["events"]["render_pre"] > RUN_BEFORE_ESC_S:
                if not bpy.app.is_job_running("RENDER"):
                    finish("the render ended before Esc was pressed: make it slower")
                    return None
                press_escape()
                state["phase"] = "cancelling"
            return 0.01
        if state["phase"] == "cancelling":
            if bpy.app.is_job_running("RENDER"):
                return 0.005
            mark("job_ended")
            result["stats_written"] = os.path.exists(bpy.context.scene.adaptive_ssm.stats_path)
            finish()
            return None
    except Exception:
        finish(traceback.format_exc())
    return None


scene = bpy.context.scene
scene.render.engine = "ADAPTIVE_SSM"
scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = 320, 240, 100
s = scene.adaptive_ssm
s.method, s.device = METHOD, DEVICE
s.light_samples = 65536  # REFERENCE: minutes
if METHOD == "SSM":  # the CPU backend's slowest method: SSM at full resolution for seconds
    scene.render.resolution_x, scene.render.resolution_y = 1280, 960
s.stats_path = os.path.join(OUT, "stats.json")
# When test_break() first reports the key (the engine then calls the
# context's cancel()) and when render() returns: the engine's part, which
# must stay within 0.2 s. Blender's job timer notices the job ended on its
# next tick.
from adaptive_ssm import engine as assm_engine  # noqa: E402
from adaptive_ssm import session as assm_session  # noqa: E402

_render = assm_engine.AdaptiveSSMEngine.render


def timed_render(self, depsgraph):
    try:
        return _render(self, depsgraph)
    finally:
        mark("render_returned")


assm_engine.AdaptiveSSMEngine.render = timed_render
bpy.app.handlers.render_pre.append(on_pre)
bpy.app.handlers.render_cancel.append(on_cancel)
bpy.app.handlers.render_complete.append(on_complete)
bpy.app.timers.register(step, first_interval=1.0)

_shared = assm_session.shared_context


class CancelSpy:
    """The shared context, with the time of its cancel() recorded."""

    def __init__(self, ctx):
        self._ctx = ctx

    def cancel(self):
        mark("cancel_called")
        return self._ctx.cancel()

    def __getattr__(self, name):
        return getattr(self._ctx, name)


assm_session.shared_context = lambda *args, **kwargs: CancelSpy(_shared(*args, **kwargs))
