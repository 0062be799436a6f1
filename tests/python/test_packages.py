"""The add-on zip installs into a clean Blender user directory and renders a
bundled scene. Runs Debian's Blender; needs the built module."""
import json
import os
import subprocess
import zipfile

from adaptive_ssm import native_builds  # conftest makes the staged add-on importable

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
STAGED = os.path.join(ROOT, "build", "addon", "adaptive_ssm")

INSTALL_AND_RENDER = r"""
import bpy, addon_utils, json, sys
out = sys.argv[sys.argv.index("--") + 1:]
zip_path, image, report = out
bpy.ops.preferences.addon_install(filepath=zip_path)
addon_utils.enable("adaptive_ssm", default_set=True)
import adaptive_ssm
bpy.ops.wm.open_mainfile(filepath=r"%s")
sc = bpy.context.scene
sc.render.engine = "ADAPTIVE_SSM"
sc.render.resolution_x, sc.render.resolution_y, sc.render.resolution_percentage = 64, 48, 100
sc.adaptive_ssm.shadow_map_size = 256
sc.render.image_settings.file_format = "OPEN_EXR_MULTILAYER"
sc.render.filepath = image
bpy.ops.render.render(write_still=True)
native = adaptive_ssm.native_builds.load()
json.dump({"module": adaptive_ssm.__file__, "method": sc.adaptive_ssm.method, "native": native.__file__,
           "cpu_level": native.cpu_level}, open(report, "w"))
""" % os.path.join(ROOT, "blend_scenes", "contact.blend")


def test_zip_installs_into_a_clean_user_directory_and_renders(tmp_path):
    p = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "tools", "package.py"), str(tmp_path / "dist")],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stdout + p.stderr
    legacy, extension = p.stdout.split()
    names = zipfile.ZipFile(legacy).namelist()
    staged = sorted(f for f in os.listdir(STAGED) if f.endswith(".so"))  # _native, its CPU levels' builds, _cpu
    assert "adaptive_ssm/__init__.py" in names and all(f"adaptive_ssm/{f}" in names for f in staged)
    ext = zipfile.ZipFile(extension).namelist()
    assert "blender_manifest.toml" in ext and "__init__.py" in ext
    manifest = zipfile.ZipFile(extension).read("blender_manifest.toml").decode()
    assert 'id = "adaptive_ssm"' in manifest and 'type = "add-on"' in manifest

    user = tmp_path / "user_scripts"
    user.mkdir()
    script = tmp_path / "install.py"
    script.write_text(INSTALL_AND_RENDER)
    image, report = tmp_path / "render.exr", tmp_path / "report.json"
    env = dict(os.environ, BLENDER_USER_SCRIPTS=str(user), BLENDER_USER_CONFIG=str(tmp_path / "config"))
    p = subprocess.run(["blender", "-b", "--factory-startup", "--python-exit-code", "1", "--python", str(script),
                        "--", legacy, str(image), str(report)], capture_output=True, text=True, env=env, timeout=300)
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    info = json.loads(report.read_text())
    assert info["module"].startswith(str(user))  # the installed copy, not the repository's
    assert info["native"].startswith(str(user))
    # The installed add-on runs the build for the newest level this CPU has (native_builds.py).
    expected = next(level for level, module in native_builds.LEVELS
                    if module == "_native" or (native_builds.cpu_supports(level)
                                               and any(f.startswith(module + ".") for f in staged)))
    assert info["cpu_level"] == expected
    assert info["method"] == "ADAPTIVE"
    assert image.stat().st_size > 1000
