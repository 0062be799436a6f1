"""Esc in a real Blender window (under Xvfb, the key sent through the X
server's XTEST extension) stops a running F12 render, on the GL path
(REFERENCE) and on the CPU backend (SSM): from test_break() reporting the
key to render() returning takes at most 0.2 s, and the cancelled frame
writes nothing (the engine's stats file exists only for a finished frame).
The bound is on the wait after the key, not a speed test: the renders would
run for minutes.

Blender reads the key between redraws of its interface, which llvmpipe
draws here: at 1024x768 a redraw takes 0.2 to 0.4 s, so the window is
480x360. Even so Blender's own part, from the key to test_break() reporting
it, varies from a few to 300 milliseconds on this machine, whatever the
render's load (one thread or all); it is printed and bounded loosely."""
import json
import os
import shutil
import subprocess

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


@pytest.mark.skipif(shutil.which("xvfb-run") is None or shutil.which("xdotool") is None,
                    reason="needs xvfb-run and xdotool (tools/setup.sh installs them)")
@pytest.mark.parametrize("method,device", [("REFERENCE", "GPU"), ("SSM", "CPU")])
def test_escape_in_the_window_stops_an_f12_render(tmp_path, method, device):
    out = tmp_path / "esc"
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 1024x768x24", os.path.join(ROOT, "tools", "blender"), "-p", "0", "0", "480", "360",
           os.path.join(ROOT, "blend_scenes", "large_penumbra.blend"),
           "--python", os.path.join(ROOT, "tests", "viewport", "esc_check.py"), "--", str(out), method, device]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    report = out / "esc.json"
    assert report.exists(), p.stdout[-4000:] + p.stderr[-4000:]
    r = json.loads(report.read_text())
    assert r["ok"], r.get("error")
    ev = r["events"]
    engine_wait = ev["render_returned"] - ev["cancel_called"]
    print(f"{method} on {device}: rendering {ev['esc'] - ev['render_pre']:.2f} s before Esc; test_break() reported "
          f"it {ev['cancel_called'] - ev['esc']:.3f} s after the key, render() returned {engine_wait:.3f} s after "
          f"that; Blender's render job ended {ev['job_ended'] - ev['esc']:.3f} s after the key")
    assert "render_cancel" in ev and "render_complete" not in ev
    assert engine_wait <= 0.2
    # Blender's own part, from the key to test_break(), is its interface's
    # redraw in software: 2 to 400 ms here, more on a loaded machine. Loosely
    # bounded: the frame itself would run for minutes (REFERENCE) or many
    # seconds (SSM) without the cancel.
    assert ev["render_returned"] - ev["esc"] <= 3.0
    assert not r["stats_written"]
    # Blender quits normally (its exit status is 1 after any Esc: it exits
    # with G.is_break, which the key set; xvfb-run may add its own).
    assert p.returncode >= 0 and "Blender quit" in p.stdout, p.stdout[-2000:] + p.stderr[-2000:]
