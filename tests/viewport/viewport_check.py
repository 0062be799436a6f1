"""Runs inside a real Blender window (under Xvfb; see tests/python/test_viewport.py):

    xvfb-run -a -s "-screen 0 1280x800x24" blender SCENE.blend --python-exit-code 1 \\
        --python tests/viewport/viewport_check.py -- OUT_DIR

Puts the 3D viewport into Rendered shading through the scene camera, waits
for this engine's full-quality frame, screenshots the viewport, renders F12
at the same size, then moves an object and changes the view, waiting for a
new frame each time, and leaves and re-enters Rendered shading 20 times. Writes OUT_DIR/viewport.json (events, timings, image
paths) and the PNGs; exits Blender. A step that waits too long fails.
"""
import json
import os
import sys
import time
import traceback

import bpy

OUT = os.path.abspath(sys.argv[sys.argv.index("--") + 1])
os.makedirs(OUT, exist_ok=True)
TIMEOUT_S = 120.0
result = {"steps": [], "ok": False}


def view3d():
    for window in bpy.context.window_manager.windows:
        for area in window.screen.areas:
            if area.type == "VIEW_3D":
                region = next(r for r in area.regions if r.type == "WINDOW")
                return window, area, region
    raise RuntimeError("no 3D viewport")


def viewport_log():
    from adaptive_ssm import viewport
    return viewport.LOG


def full_frames_since(t):
    return [e for e in viewport_log() if e[0] > t and e[1] == "frame" and e[2]["divisor"] == 1]


def screenshot(name):
    window, area, region = view3d()
    path = os.path.join(OUT, name)
    with bpy.context.temp_override(window=window, area=area, region=region):
        bpy.ops.screen.screenshot_area(filepath=path)
    return path


def camera_frame_in_region():
    """The camera border in region pixels (x0, y0, x1, y1), bottom-left origin."""
    from bpy_extras.view3d_utils import location_3d_to_region_2d
    window, area, region = view3d()
    scene = bpy.context.scene
    cam = scene.camera
    corners = [cam.matrix_world @ v for v in cam.data.view_frame(scene=scene)]
    pts = [location_3d_to_region_2d(region, area.spaces.active.region_3d, c) for c in corners]
    xs, ys = [p.x for p in pts], [p.y for p in pts]
    return min(xs), min(ys), max(xs), max(ys)


def steps():
    """A generator of waits: each yield returns a predicate to wait for."""
    window, area, region = view3d()
    bpy.context.scene.render.engine = "ADAPTIVE_SSM"
    space = area.spaces.active
    space.overlay.show_overlays = False
    space.show_gizmo = False
    space.show_region_header = False
    space.show_region_toolbar = False
    space.show_region_ui = False
    space.show_region_tool_header = False
    space.region_3d.view_perspective = "CAMERA"
    with bpy.context.temp_override(window=window, area=area, region=region):
        bpy.ops.view3d.view_center_camera()
    space.shading.type = "RENDERED"
    t0 = time.perf_counter()
    yield lambda: full_frames_since(t0)
    first = full_frames_since(t0)[0]
    result["first_full_frame_s"] = first[0] - t0
    result["viewport_shot"] = screenshot("viewport.png")
    result["camera_frame"] = camera_frame_in_region()
    result["region_size"] = [region.width, region.height]

    # F12 of the same view at the region's size.
    scene = bpy.context.scene
    scene.render.resolution_x, scene.render.resolution_y = region.width, region.height
    scene.render.resolution_percentage = 100
    scene.render.image_settings.file_format = "PNG"
    scene.render.filepath = os.path.join(OUT, "f12.png")
    bpy.ops.render.render(write_still=True)
    result["f12"] = scene.render.filepath

    # Move an object: the viewport re-renders, exporting no geometry.
    obj = next(o for o in scene.objects if o.type == "MESH" and o.name != "Plane")
    t_move = time.perf_counter()
    obj.location.x += 0.6
    yield lambda: full_frames_since(t_move)
    syncs = [e for e in viewport_log() if e[0] > t_move and e[1] == "sync"]
    frames = [e for e in viewport_log() if e[0] > t_move and e[1] == "frame"]
    result["move"] = {"object": obj.name, "syncs": [e[2] for e in syncs],
                      "first_frame_s": frames[0][0] - t_move, "full_frame_s": full_frames_since(t_move)[0][0] - t_move,
                      "frames": [(round(e[0] - t_move, 3), e[2]["divisor"], round(e[2]["ms"]), e[2]["backend"],
                                  {k: round(v) for k, v in e[2]["stage_ms"].items()}) for e in frames],
                      "submits": [round(e[0] - t_move, 3) for e in viewport_log() if e[0] > t_move and e[1] == "submit"]}
    result["moved_shot"] = screenshot("moved.png")

    # Change the view only (leave the camera, zoom out): a new frame, no export.
    t_view = time.perf_counter()
    space.region_3d.view_perspective = "PERSP"
    space.region_3d.view_distance *= 1.5
    yield lambda: full_frames_since(t_view)
    result["view"] = {"syncs": [e[2] for e in viewport_log() if e[0] > t_view and e[1] == "sync"],
                      "full_frame_s": full_frames_since(t_view)[0][0] - t_view}
    result["view_shot"] = screenshot("view.png")

    # Leave Rendered shading and enter it again, 20 times: each time the
    # render thread stops and a new frame comes; threads and memory stay flat.
    import gc

    def closed_since(t):
        gc.collect()  # the engine instance goes when Python lets it go
        return any(e[1] == "closed" and e[0] > t for e in viewport_log())

    def usage():
        with open("/proc/self/status") as f:
            rss = next(int(line.split()[1]) / 1024.0 for line in f if line.startswith("VmRSS:"))
        return len(os.listdir("/proc/self/task")), rss

    reopen = {"cycles": 0}
    for k in range(21):
        t_close = time.perf_counter()
        space.shading.type = "SOLID"
        yield lambda: closed_since(t_close)
        if k == 1:  # after one full cycle: the driver's one-time allocations are made
            reopen["before"] = usage()
        if k == 20:
            break
        t_open = time.perf_counter()
        space.shading.type = "RENDERED"
        yield lambda: full_frames_since(t_open)
        reopen["cycles"] += 1
    reopen["after"] = usage()
    result["reopen"] = reopen
    t_open = time.perf_counter()
    space.shading.type = "RENDERED"  # for finish(), which leaves it once more
    yield lambda: full_frames_since(t_open)
    result["ok"] = True


def drive():
    gen = steps()
    state = {"wait": None, "since": time.perf_counter()}

    def tick():
        try:
            if state["wait"] is not None and not state["wait"]():
                if time.perf_counter() - state["since"] > TIMEOUT_S:
                    raise TimeoutError(f"no new frame within {TIMEOUT_S} s")
                return 0.1
            state["wait"] = next(gen)
            state["since"] = time.perf_counter()
            return 0.1
        except StopIteration:
            finish(0)
        except Exception:
            result["error"] = traceback.format_exc()
            finish(1)
        return None

    bpy.app.timers.register(tick, first_interval=1.0)


def finish(code):
    def write():
        result["log"] = [(t, what, details) for t, what, details in viewport_log()]
        with open(os.path.join(OUT, "viewport.json"), "w") as f:
            json.dump(result, f, indent=1, default=str)

    write()
    # Leave Rendered mode: the engine must stop its render thread (a "closed"
    # event), then Blender quits.
    t_leave = time.perf_counter()
    try:
        view3d()[1].spaces.active.shading.type = "SOLID"
    except Exception:
        pass

    def wait_closed():
        closed = any(e[1] == "closed" and e[0] > t_leave for e in viewport_log())
        if closed or time.perf_counter() - t_leave > 30.0:
            result["closed_after_leaving_rendered_s"] = (time.perf_counter() - t_leave) if closed else None
            write()
            bpy.ops.wm.quit_blender()
            return None
        import gc
        gc.collect()  # the engine instance goes when Python lets it go
        return 0.2

    bpy.app.timers.register(wait_closed, first_interval=0.5)


drive()
