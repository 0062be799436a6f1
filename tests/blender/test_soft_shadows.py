"""Soft-shadow quality on the bundled scenes: every method against
the Cycles visibility ratio (Cycles with shadows over Cycles without, over lit
pixels away from edges) and against this engine's REFERENCE.

Sizes: 160x120, 512^2 shadow maps, 256 light samples, so the suite stays
fast on llvmpipe; docs/results.md has the numbers this prints.
"""
import numpy as np
import pytest

import bpy
from conftest import PAPER_SCENES, imaging, open_scene, reference, render_engine

METHODS = ("REFERENCE", "HARD", "PCSS", "GBP06", "SSM", "ADAPTIVE")


def render_methods(tmp_path, name):
    out = {}
    for method in METHODS:
        open_scene(name)
        s = bpy.context.scene.adaptive_ssm
        s.shadow_map_size, s.light_samples = 512, 256
        out[method] = render_engine(tmp_path, method)["Visibility"][..., 0]
    return out


@pytest.mark.parametrize("name", PAPER_SCENES)
def test_soft_shadow_quality(tmp_path, name):
    unshadowed, shadowed = reference(name, False), reference(name, True)
    mask = imaging.lit_mask(unshadowed)
    cycles = imaging.visibility_ratio(shadowed, unshadowed, mask)
    v = render_methods(tmp_path, name)

    def stats(a, b):
        d = a[mask] - b[mask]
        return float(np.sqrt(np.mean(d ** 2))), float(np.mean(d))

    vs_cycles = {m: stats(v[m], cycles) for m in METHODS}
    vs_ref = {m: stats(v[m], v["REFERENCE"]) for m in METHODS}
    for m in METHODS:
        print(f"{name:15s} {m:9s} vs Cycles RMSE {vs_cycles[m][0]:.4f} mean {vs_cycles[m][1]:+.4f} | "
              f"vs REFERENCE RMSE {vs_ref[m][0]:.4f} mean {vs_ref[m][1]:+.4f}")

    # The in-engine ground truth agrees with Cycles.
    assert vs_cycles["REFERENCE"][0] < 0.02 and abs(vs_cycles["REFERENCE"][1]) < 0.005
    # The paper's visibility beats hard shadows by far and is at least about
    # as close as the better baseline (strictly better on most scenes: docs/results.md).
    for against in (vs_cycles, vs_ref):
        assert against["SSM"][0] < 0.5 * against["HARD"][0]
        assert against["SSM"][0] < 1.1 * min(against["GBP06"][0], against["PCSS"][0])
    # GBP06 overestimates shadows; SSM does not (the single shadow map can
    # make it slightly light where large occluders are close to the light).
    assert vs_ref["GBP06"][1] <= vs_ref["SSM"][1]
    # Against Cycles: no systematic error (the automatic light
    # split of section 8 takes the single-sample approximation off
    # large_penumbra) and an RMSE of at most 0.03.
    assert abs(vs_cycles["SSM"][1]) < 0.01 and vs_cycles["SSM"][0] < 0.03
    # Section 5.1: the light-space multi-resolution stays within
    # +0.01 visibility RMSE of SSM against the same references.
    for against in (vs_cycles, vs_ref):
        assert against["ADAPTIVE"][0] < against["SSM"][0] + 0.01


def test_ssm_beats_the_baselines_on_thin_occluders_at_1024(tmp_path):
    """On `thin` at 512^2 the wireframe's 0.02 m wires are about a texel wide
    and SSM and GBP06 alias alike (a tie, docs/results.md); with 1024^2 maps SSM is
    strictly closer to Cycles than both baselines."""
    unshadowed, shadowed = reference("thin", False), reference("thin", True)
    mask = imaging.lit_mask(unshadowed)
    cycles = imaging.visibility_ratio(shadowed, unshadowed, mask)
    rmse = {}
    for method in ("SSM", "GBP06", "PCSS"):
        open_scene("thin")
        bpy.context.scene.adaptive_ssm.shadow_map_size = 1024
        v = render_engine(tmp_path, method)["Visibility"][..., 0]
        rmse[method] = float(np.sqrt(np.mean((v[mask] - cycles[mask]) ** 2)))
    print(f"thin at 1024^2: {rmse}")
    assert rmse["SSM"] < min(rmse["GBP06"], rmse["PCSS"]) and rmse["SSM"] < 0.015
