"""Builds the installable packages from the built add-on (tools/package.sh):

    dist/adaptive_ssm-VERSION-blender3.4.zip    Preferences > Add-ons > Install (Blender 3.4 to 4.1):
                                                the folder adaptive_ssm/ with the native module
    dist/adaptive_ssm-VERSION-extension.zip     Blender 4.2+: Get Extensions > Install from Disk:
                                                blender_manifest.toml beside the add-on's files

Both hold the native module built by tools/setup.sh for Debian's Python 3.11,
which is the Python of Blender 3.4 to 4.2; another Python needs a rebuild
(README, "Installing").
"""
import ast
import glob
import os
import sys
import zipfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ADDON = os.path.join(ROOT, "addon", "adaptive_ssm")
STAGED = os.path.join(ROOT, "build", "addon", "adaptive_ssm")  # the build's module beside links to ADDON's files


def version():
    tree = ast.parse(open(os.path.join(ADDON, "__init__.py")).read())
    for node in tree.body:
        if isinstance(node, ast.Assign) and node.targets[0].id == "bl_info":
            return ".".join(map(str, ast.literal_eval(node.value)["version"]))
    raise RuntimeError("no bl_info version")


def files():
    for path in sorted(glob.glob(os.path.join(ADDON, "*.py"))):
        yield path, os.path.basename(path)
    for path in sorted(glob.glob(os.path.join(STAGED, "*.so"))):  # _native, its CPU levels' builds, _cpu
        yield path, os.path.basename(path)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "dist")
    os.makedirs(out, exist_ok=True)
    v = version()
    contents = list(files())
    if not any(n.endswith(".so") for _, n in contents):
        sys.exit("the native module is not built: run tools/setup.sh first")
    legacy = os.path.join(out, f"adaptive_ssm-{v}-blender3.4.zip")
    with zipfile.ZipFile(legacy, "w", zipfile.ZIP_DEFLATED) as z:
        for path, name in contents:
            z.write(path, f"adaptive_ssm/{name}")
    extension = os.path.join(out, f"adaptive_ssm-{v}-extension.zip")
    with zipfile.ZipFile(extension, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(os.path.join(ROOT, "addon", "blender_manifest.toml"), "blender_manifest.toml")
        for path, name in contents:
            z.write(path, name)
    print(legacy)
    print(extension)


main()
