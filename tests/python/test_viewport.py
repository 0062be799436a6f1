"""The viewport in a real Blender window under Xvfb: Rendered
shading shows this engine's frame, which matches an F12 render of the same
view; moving an object and changing the view each bring a new frame, the
first exporting no geometry, the second not exporting at all. Prints the
times from each change to its new frame."""
import json
import os
import shutil
import subprocess

import numpy as np
import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def read_png(path):
    import OpenImageIO as oiio
    buf = oiio.ImageBuf(str(path))
    return buf.get_pixels(oiio.FLOAT)[..., :3]


def block_mean(img, out_w, out_h):
    h, w = img.shape[:2]
    ys = (np.arange(out_h + 1) * h) // out_h
    xs = (np.arange(out_w + 1) * w) // out_w
    return np.array([[img[ys[j]:ys[j + 1], xs[i]:xs[i + 1]].mean((0, 1)) for i in range(out_w)]
                     for j in range(out_h)])


@pytest.mark.skipif(shutil.which("xvfb-run") is None, reason="needs xvfb-run (tools/setup.sh installs it)")
def test_viewport_matches_f12_and_follows_edits(tmp_path):
    out = tmp_path / "viewport"
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 1024x768x24", os.path.join(ROOT, "tools", "blender"),
           os.path.join(ROOT, "blend_scenes", "contact.blend"),
           "--python", os.path.join(ROOT, "tests", "viewport", "viewport_check.py"), "--", str(out)]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    report = out / "viewport.json"
    assert report.exists(), p.stdout[-4000:] + p.stderr[-4000:]
    r = json.loads(report.read_text())
    assert r["ok"], r.get("error")
    print(f"first full frame {r['first_full_frame_s']:.2f} s; after moving {r['move']['object']}: first frame "
          f"{r['move']['first_frame_s']:.2f} s, full {r['move']['full_frame_s']:.2f} s; after a view change: "
          f"full {r['view']['full_frame_s']:.2f} s")
    print(f"after the move, frames (s after it, divisor, ms from submit): {r['move']['frames']}, "
          f"submitted at {r['move']['submits']}")

    # The viewport's camera frame against F12 at the same size (display-referred PNGs).
    shot, f12 = read_png(r["viewport_shot"]), read_png(r["f12"])
    x0, y0, x1, y1 = r["camera_frame"]
    h = shot.shape[0]
    crop = shot[int(round(h - y1)):int(round(h - y0)), int(round(x0)):int(round(x1))]
    assert crop.shape[0] > 50 and crop.shape[1] > 50
    a, b = block_mean(crop, 64, 48), block_mean(f12, 64, 48)
    diff = float(np.abs(a - b).mean())
    print(f"viewport against F12: mean absolute difference {diff:.4f} (64x48 blocks, 8-bit sRGB)")
    assert diff < 0.03
    assert b.max() > 0.2  # the render is not black

    # A moved object: a new frame and no geometry exported; a view change: no export at all.
    assert r["move"]["syncs"] and all(s["meshes_exported"] == 0 for s in r["move"]["syncs"])
    assert r["view"]["syncs"] == []
    # Leaving Rendered mode stopped the viewport's render thread; Blender quit cleanly.
    assert r["closed_after_leaving_rendered_s"] is not None
    assert p.returncode == 0, p.stderr[-2000:]
    # Rendered shading left and entered again 20 times: a frame each time,
    # then the render thread stopped; no thread and little memory stays.
    reopen = r["reopen"]
    print(f"20 times out of Rendered and back: threads {reopen['before'][0]} -> {reopen['after'][0]}, "
          f"memory {reopen['before'][1]:.0f} -> {reopen['after'][1]:.0f} MB")
    assert reopen["cycles"] == 20
    assert reopen["after"][0] <= reopen["before"][0]
    assert reopen["after"][1] - reopen["before"][1] < 60.0
    moved, view = read_png(r["moved_shot"]), read_png(r["view_shot"])
    assert float(np.abs(moved - shot).mean()) > 1e-3
    assert float(np.abs(view - moved).mean()) > 1e-3
