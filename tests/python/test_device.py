"""The device and raster_device settings through the Python API: AUTO picks
the CPU backend and the cores' G-buffer and shadow maps on a software
rasteriser, both backends render the same image from either device's
rasterisation, the CPU's does not depend on its thread count, and cancel()
stops a running frame."""
import json
import os
import subprocess
import threading
import time

import numpy as np
import pytest

from conftest import ADDON_ROOT, look_down, occluder_scene, plane, translation


def wide_light_scene(native, size=1.5):
    return occluder_scene(native, 1.0, 0.8, "AREA", (0.2, 0.1, 2.6), power=250.0, size=size, name="Key")


def camera(native, pixels=48):
    view, proj = look_down(extent=5.0, pixels=pixels, height=3.0)
    return native.Camera(view, proj, pixels, pixels)


def test_auto_picks_the_cpu_on_a_software_rasteriser(native, context):
    software = any(name in context.gl_renderer.lower() for name in ("llvmpipe", "softpipe", "swrast"))
    assert context.software_gl == software
    out = context.render(wide_light_scene(native), camera(native), method="HARD")
    assert out["stats"]["backend"] == ("CPU" if software else "GPU")
    assert out["stats"]["settings"]["device"] == "AUTO"
    # The GL path keeps working where AUTO would not pick it.
    assert context.render(wide_light_scene(native), camera(native), method="HARD",
                          device="GPU")["stats"]["backend"] == "GPU"


def test_auto_rasterises_on_the_cores_on_a_software_rasteriser(native, context):
    out = context.render(wide_light_scene(native), camera(native), method="ADAPTIVE")
    assert out["stats"]["raster_backend"] == ("CPU" if context.software_gl else "GPU")
    assert out["stats"]["settings"]["raster_device"] == "AUTO"
    for device in ("GPU", "CPU"):
        for raster in ("GPU", "CPU"):
            stats = context.render(wide_light_scene(native), camera(native), method="HARD", device=device,
                                   raster_device=raster)["stats"]
            assert (stats["backend"], stats["raster_backend"]) == (device, raster)
    with pytest.raises(ValueError, match="raster_device"):
        context.render(wide_light_scene(native), camera(native), raster_device="TPU")


@pytest.mark.parametrize("raster", ["GPU", "CPU"])
@pytest.mark.parametrize("method", ["HARD", "SSM", "ADAPTIVE", "PCSS", "REFERENCE"])
def test_both_backends_render_the_same_image(native, context, method, raster):
    kw = dict(method=method, shadow_map_size=256, raster_device=raster)
    if method == "REFERENCE":
        kw["light_samples"] = 64  # each sample's maps where the frame rasterises, read by both backends
    gpu = context.render(wide_light_scene(native), camera(native), device="GPU", **kw)
    cpu = context.render(wide_light_scene(native), camera(native), device="CPU", **kw)
    assert cpu["stats"]["backend"] == "CPU" and gpu["stats"]["backend"] == "GPU"
    d = np.abs(gpu["visibility"] - cpu["visibility"])
    assert (gpu["visibility"] < 0.99).mean() > 0.02  # there are shadows to compare
    # Float on the GPU, double on the CPU: 1e-4 on all but 0.5% of the pixels.
    assert (d > 1e-4).mean() <= 0.005, d.max()
    np.testing.assert_allclose(cpu["combined"], gpu["combined"], atol=1e-3 * gpu["combined"].max())


def test_device_and_threads_are_validated(native, context):
    with pytest.raises(ValueError, match="device"):
        context.render(wide_light_scene(native), camera(native), device="TPU")
    with pytest.raises(ValueError, match="threads"):
        context.render(wide_light_scene(native), camera(native), device="CPU", threads=-1)
    with pytest.raises(TypeError, match="device"):
        context.render(wide_light_scene(native), camera(native), device=3)


def test_the_thread_count_does_not_change_the_image(native, context):
    runs = [context.render(wide_light_scene(native), camera(native, 64), method="ADAPTIVE", shadow_map_size=512,
                           device="CPU", threads=n) for n in (1, 2, 0)]
    assert runs[0]["stats"]["counters"]["threads"] == 1
    for r in runs[1:]:
        assert np.array_equal(r["visibility"], runs[0]["visibility"])  # bit-identical
        assert np.array_equal(r["combined"], runs[0]["combined"])


def test_cancel_stops_a_running_cpu_frame(native, context):
    """A bound on the wait after cancel() (not a speed test): the frame raises
    Cancelled within 0.2 s, and the context renders the next frame."""
    scene = wide_light_scene(native, size=6.0)
    cam = camera(native, 256)
    context.submit(scene, cam, method="SSM", shadow_map_size=2048, light_split=1, device="CPU", threads=1)
    start = time.perf_counter()
    while context.progress < 0.02 and time.perf_counter() - start < 20:
        time.sleep(0.005)
    assert context.progress >= 0.02  # progress moves during the visibility stage
    assert context.poll() is None, "the frame must still be running"
    cancelled = time.perf_counter()
    context.cancel()
    with pytest.raises(native.Cancelled):
        context.poll(timeout=5.0)
    assert time.perf_counter() - cancelled < 0.2
    assert not context.busy
    out = context.render(wide_light_scene(native), camera(native, 16), method="HARD")
    assert out["visibility"].shape == (16, 16)


def test_cancel_from_another_thread_stops_render(native, context):
    scene = wide_light_scene(native, size=6.0)
    timer = threading.Timer(0.5, context.cancel)
    timer.start()
    start = time.perf_counter()
    with pytest.raises(native.Cancelled):
        context.render(scene, camera(native, 256), method="SSM", shadow_map_size=2048, light_split=1,
                       device="CPU", threads=1)
    assert time.perf_counter() - start < 0.5 + 0.2 + 0.5  # the timer, the bound, scheduling slack
    timer.join()


def test_editing_the_scene_from_another_thread_during_renders(native, context):
    """render() renders a snapshot taken under the GIL: a second thread that
    adds, updates and moves meshes in a loop never crashes it or mixes two
    states into one frame (every frame equals one of the two states)."""
    scene = wide_light_scene(native)
    p, t = plane(size=1.0, z=0.8)
    moving = scene.add_mesh(p, t)
    inst = scene.add_instance(moving, translation(1.0, 0, 0))
    cam = camera(native, 32)
    kw = dict(method="HARD", shadow_map_size=256, device="CPU")
    states = []
    for x in (1.0, -1.0):
        scene.set_instance_matrix(inst, translation(x, 0, 0))
        states.append(context.render(scene, cam, **kw)["visibility"])
    assert not np.array_equal(states[0], states[1])
    stop = threading.Event()

    def edit():
        k = 0
        while not stop.is_set():
            k += 1
            scene.set_instance_matrix(inst, translation(1.0 if k % 2 else -1.0, 0, 0))
            scene.update_mesh(moving, p, t)
            extra = scene.add_mesh(p, t)
            scene.remove_mesh(extra)

    editor = threading.Thread(target=edit)
    editor.start()
    try:
        for _ in range(20):
            v = context.render(scene, cam, **kw)["visibility"]
            assert any(np.array_equal(v, s) for s in states)
    finally:
        stop.set()
        editor.join()


# A fresh process for each case: Mesa sizes llvmpipe's rasterizer threads
# once per process, when EGL starts its display.
RASTERIZER_THREADS = r"""
import glob, json, re, sys
sys.path[:0] = json.loads(sys.argv[1])
import numpy as np
from adaptive_ssm import native_builds
native = native_builds.load()
before = native.Context.software_gl_threads
first = native.Context(threads=int(sys.argv[2]))
second = native.Context(threads=int(sys.argv[3]))  # shares the first one's display
out = first.render(native.Scene(), native.Camera(np.eye(4, dtype=np.float32), np.eye(4, dtype=np.float32), 8, 8))
names = []
for f in glob.glob("/proc/self/task/*/comm"):
    try:
        names.append(open(f).read().strip())
    except OSError:
        pass
print(json.dumps({"before": before, "after": native.Context.software_gl_threads,
                  "stats": out["stats"]["software_gl_threads"], "renderer": first.gl_renderer,
                  "threads": sum(bool(re.fullmatch(r"llvmpipe-[0-9]+", n)) for n in names)}))
"""


def rasterizer_threads(first, second, env):
    environment = {k: v for k, v in os.environ.items() if k != "LP_NUM_THREADS"}
    environment.update(env)
    path = [os.path.abspath(ADDON_ROOT)]
    p = subprocess.run(["/usr/bin/python3", "-c", RASTERIZER_THREADS, json.dumps(path), str(first), str(second)],
                       capture_output=True, text=True, timeout=120, env=environment)
    assert p.returncode == 0, p.stderr[-2000:]
    return json.loads(p.stdout.strip().splitlines()[-1])


@pytest.mark.parametrize("first,second,env,expected", [
    (1, 2, {}, 1),                       # the first Context's count, for both
    (0, 1, {}, 0),                       # the driver's default: every core
    (2, 1, {"LP_NUM_THREADS": "1"}, 1),  # the user's environment wins
])
def test_a_software_rasterizer_takes_the_first_contexts_threads(first, second, env, expected):
    out = rasterizer_threads(first, second, env)
    assert out["before"] == -1
    assert out["after"] == expected and out["stats"] == expected
    if "llvmpipe" in out["renderer"]:
        # llvmpipe's rasterizer threads (llvmpipe-0, -1, ...), one pool for
        # the display's contexts; by default one per core (capped by Mesa at
        # 16 or 32).
        cores = {len(os.sched_getaffinity(0)), os.cpu_count()}
        allowed = {expected} if expected > 0 else {min(c, cap) for c in cores for cap in (16, 32)}
        assert out["threads"] in allowed, out


def test_context_threads_are_validated(native):
    with pytest.raises(ValueError, match="threads"):
        native.Context(threads=-1)


def test_blender_minus_t_sets_the_renders_threads_and_the_software_rasterizers(tmp_path):
    """`blender -b -t 1` (a render-farm job per core): the CPU backend's tiles
    and, on a software GL, its rasterizer run on one thread."""
    root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
    stats = tmp_path / "stats.json"
    setup = ("import bpy; sc = bpy.context.scene; sc.render.engine = 'ADAPTIVE_SSM'; "
             "sc.render.resolution_x, sc.render.resolution_y, sc.render.resolution_percentage = 64, 48, 100; "
             f"sc.adaptive_ssm.shadow_map_size = 256; sc.adaptive_ssm.stats_path = r'{stats}'")
    p = subprocess.run([os.path.join(root, "tools", "blender"), "-b", "--factory-startup", "-t", "1",
                        os.path.join(root, "blend_scenes", "contact.blend"), "--python-expr", setup,
                        "-o", str(tmp_path / "frame_"), "-F", "OPEN_EXR", "-f", "1"],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, (p.stdout + p.stderr)[-2000:]
    out = json.load(open(stats))
    assert out["settings"]["threads"] == 1
    if out["backend"] == "CPU":
        assert out["counters"]["threads"] == 1
    assert out["software_gl_threads"] == 1


def test_meshes_are_uploaded_to_gl_only_when_gl_rasterises(native, context):
    scene = wide_light_scene(native)

    def synced(raster):
        out = context.render(scene, camera(native), method="HARD", raster_device=raster)
        assert out["combined"][..., 3].mean() > 0.5  # the floor drawn, by either rasteriser
        return out["stats"]["counters"]["meshes_uploaded"]

    first = synced("CPU")  # counted, not uploaded
    assert first >= 1
    assert synced("CPU") == 0
    assert synced("GPU") == first  # GL needs them now: every counted mesh uploaded
    assert synced("GPU") == 0
    assert synced("CPU") == 0
