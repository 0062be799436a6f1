"""What lives for a whole Blender session: the native module, the one native
Context that F12 and animation renders share, and the exporters that keep
each file's scene uploaded between frames. The engine's callbacks
(engine.py) are otherwise stateless; the viewport keeps its own
(viewport.py)."""
import bpy

from . import export, native_builds

_context = None  # one native Context per Blender session, reused by every render
_final = {}  # (file, scene) -> export.Exporter of F12 and animation renders


def native_module():
    """The native module, in the build for this CPU (native_builds.py)."""
    try:
        return native_builds.load()
    except ImportError as e:
        raise RuntimeError(
            "the native module adaptive_ssm._native is missing or does not match this "
            f"Blender's Python ({e}); build it with tools/setup.sh") from e


def shared_context(threads=0):
    """The session's native Context, created on first use. Reused across frames
    so an animation keeps its GL context (see README, render farms).
    `threads`: Blender's render threads (0 every core), which a software GL's
    rasterizer takes from the process's first Context (native Context docs)."""
    global _context
    if _context is None:
        _context = native_module().Context(threads=threads)
    return _context


def final_exporter(native, scene):
    """The Exporter that F12 and animation renders of this file's scene share,
    so that frame after frame only changed meshes upload (the native scene and
    its GPU copy live on with the shared context)."""
    key = (bpy.data.filepath, scene.name)
    if key not in _final:
        _final.clear()  # another file or scene: let the old one go
        _final[key] = export.Exporter(native)
    return _final[key]


def release_context():
    _final.clear()
    global _context
    if _context is not None:
        _context.close()
        _context = None
