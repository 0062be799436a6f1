"""Renders of a scene in their own Blender processes (tools/render_one.py),
timed inside Blender, and a cache of them keyed by content."""
import hashlib
import json
import os
import shutil
import subprocess

from . import TOOLS

ENGINE_METHODS = ["HARD", "PCSS", "GBP06", "SSM", "ADAPTIVE", "REFERENCE"]


def engine_methods():
    """The methods the built engine offers (its settings schema), in
    ENGINE_METHODS' order."""
    from adaptive_ssm import native_builds
    method = next(s for s in native_builds.load().settings_schema() if s["name"] == "method")
    offered = {item[0] for item in method["items"]}
    return [m for m in ENGINE_METHODS if m in offered]


def digest(*paths, extra=""):
    h = hashlib.sha256(extra.encode())
    for p in paths:
        with open(p, "rb") as f:
            h.update(f.read())
    return h.hexdigest()[:16]


def blender_command(engine):
    # tools/blender: the tools package importable, and this engine's add-on
    # only where it renders (Cycles and EEVEE run without it).
    cmd = [os.path.join(TOOLS, "blender")]
    if engine != "ADAPTIVE_SSM":
        cmd = ["env", "ASSM_ADDON=0"] + cmd
    if engine == "EEVEE" and not os.environ.get("DISPLAY") and shutil.which("xvfb-run"):
        cmd = ["xvfb-run", "-a", "-s", "-screen 0 1280x800x24"] + cmd
    return cmd


def render(scene, out, engine, timeout=None, env=None, **kw):
    """Runs tools/render_one.py (with `env`: variables added to the
    environment); returns its JSON record, None when it ran past `timeout`
    seconds, or raises RuntimeError."""
    args = ["--engine", engine, "--out", out]
    for k, v in kw.items():
        if v is True:
            args.append("--" + k.replace("_", "-"))
        elif isinstance(v, (list, tuple)):
            args += ["--" + k.replace("_", "-")] + [str(x) for x in v]
        elif v not in (None, False):
            args += ["--" + k.replace("_", "-"), str(v)]
    cmd = blender_command(engine) + ["-b", scene, "--python", os.path.join(TOOLS, "render_one.py"), "--"] + args
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout,
                           env=dict(os.environ, **env) if env else None)
    except subprocess.TimeoutExpired:
        return None
    if p.returncode != 0 or not os.path.exists(out + ".json"):
        tail = "\n".join((p.stdout + p.stderr).strip().splitlines()[-6:])
        raise RuntimeError(f"{engine} could not render ({' '.join(cmd[:3])}...):\n{tail}")
    return json.load(open(out + ".json"))


def cached(cache, key, out, make):
    """Reuses a render of the same scene content and settings."""
    path = os.path.join(cache, key + ".exr")
    if not (os.path.exists(path) and os.path.exists(path + ".json")):
        make(path)
    shutil.copyfile(path, out)
    shutil.copyfile(path + ".json", out + ".json")
    return json.load(open(out + ".json"))
