"""The device setting through the Python API: AUTO picks the CPU backend on
a software rasteriser, both backends render the same image, the CPU's does
not depend on its thread count, and cancel() stops a running frame."""
import threading
import time

import numpy as np
import pytest

from conftest import look_down, occluder_scene, plane, translation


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


@pytest.mark.parametrize("method", ["HARD", "SSM", "ADAPTIVE", "PCSS"])
def test_both_backends_render_the_same_image(native, context, method):
    kw = dict(method=method, shadow_map_size=256)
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
