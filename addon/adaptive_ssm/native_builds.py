"""The native module in the build for the newest x86-64 level this CPU runs.

The build compiles the same sources for x86-64's baseline (`_native`), for
x86-64-v3 (`_native_v3`: AVX2, FMA, BMI; CPUs since 2013) and for x86-64-v4
(`_native_v4`: AVX-512), with no floating-point contraction, so that all
three give the same bits and a newer level only runs faster (CMakeLists.txt,
docs/performance.md). `_cpu` tells which levels the CPU runs. Free of bpy:
tools and tests load the module this way too, and a process loads one build
only (each registers the same types with pybind11).

ASSM_CPU_LEVEL (x86-64, x86-64-v3 or x86-64-v4) caps the level, to compare
the builds or to rule a newer one out."""
import importlib
import os

# Newest first: (level, module).
LEVELS = (("x86-64-v4", "_native_v4"), ("x86-64-v3", "_native_v3"), ("x86-64", "_native"))
_loaded = None


def cpu_supports(level):
    """Whether this CPU runs code built for `level` (False where `_cpu` is
    not built)."""
    try:
        from . import _cpu
    except ImportError:
        return False
    return _cpu.supports(level)


def pick(supports, cap=None):
    """The modules to try, best first: each level at most `cap` (a level's
    name) that `supports(level)` holds for, then the baseline's."""
    names = [level for level, _ in LEVELS]
    if cap is not None and cap not in names:
        raise ValueError(f"ASSM_CPU_LEVEL must be one of {', '.join(names)}, got {cap!r}")
    first = names.index(cap) if cap is not None else 0
    return [module for level, module in LEVELS[first:-1] if supports(level)] + [LEVELS[-1][1]]


def load():
    """The native module: the best build this CPU runs that is there (a
    build for another kind of CPU has only the baseline's), loaded once per
    process."""
    global _loaded
    if _loaded is None:
        candidates = pick(cpu_supports, os.environ.get("ASSM_CPU_LEVEL") or None)
        for name in candidates[:-1]:
            try:
                _loaded = importlib.import_module(f".{name}", __package__)
                break
            except ImportError:
                continue
        else:
            _loaded = importlib.import_module(f".{candidates[-1]}", __package__)
    return _loaded
