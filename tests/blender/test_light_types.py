"""Every Blender light type against Cycles: one bundled scene per
type (point with a radius, spot, sun with an angle, disk area) and one with
several lights, against the Cycles references in tests/references (160x120,
512 spp, direct light only); Blender's factory startup scene (cube and point
light) too. docs/results.md has the numbers this prints."""
import bpy
import numpy as np
import pytest

from conftest import LIGHT_SCENES, imaging, open_scene, reference, render_engine

from assm_tools import render_setup


def soft_render(tmp_path, name):
    open_scene(name)
    bpy.context.scene.adaptive_ssm.shadow_map_size = 1024
    return render_engine(tmp_path, "ADAPTIVE")


@pytest.mark.parametrize("name", LIGHT_SCENES)
def test_soft_shadows_match_cycles(tmp_path, name):
    layers = soft_render(tmp_path, name)
    unshadowed, shadowed = reference(name, False), reference(name, True)
    mask = imaging.lit_mask(unshadowed)
    cycles = imaging.visibility_ratio(shadowed, unshadowed, mask)
    v = layers["Visibility"][..., 0]
    d = v[mask] - cycles[mask]
    rmse, bias = float(np.sqrt(np.mean(d ** 2))), float(np.mean(d))
    combined = imaging.relative_rmse(layers["Combined"], shadowed, mask)
    print(f"{name}: visibility RMSE {rmse:.4f} mean {bias:+.4f}; shadowed combined relative RMSE {combined:.4f}; "
          f"light lost by Cycles {1 - float(cycles[mask].mean()):.3f}")
    assert 1.0 - float(cycles[mask].mean()) > 0.01, "the reference should contain shadows"
    assert rmse < 0.03 and abs(bias) < 0.01
    assert combined < 0.03
    # The soft shadows are not the light centre's hard ones.
    hard = render_engine(tmp_path, "HARD")["Visibility"][..., 0]
    assert rmse < 0.5 * float(np.sqrt(np.mean((hard[mask] - cycles[mask]) ** 2)))


@pytest.mark.parametrize("name", LIGHT_SCENES)
def test_soft_shadows_beat_cycles_16_and_eevee_64(tmp_path, name):
    """Every light type at least as accurate as Cycles at 16 samples and EEVEE
    at 64 (soft shadows on): the visibility RMSE against the 512-sample Cycles
    reference, each engine's shadowed image over the unshadowed reference."""
    unshadowed, shadowed = reference(name, False), reference(name, True)
    mask = imaging.lit_mask(unshadowed)
    truth = imaging.visibility_ratio(shadowed, unshadowed, mask)

    def rmse(v):
        return float(np.sqrt(np.mean((v[mask] - truth[mask]) ** 2)))

    ours = rmse(soft_render(tmp_path, name)["Visibility"][..., 0])
    others = {}
    for label, setup, engine in (("Cycles 16", lambda sc: render_setup.cycles(sc, 16), "CYCLES"),
                                 ("EEVEE 64", lambda sc: render_setup.eevee(sc, 64), "BLENDER_EEVEE")):
        sc = open_scene(name)
        render_setup.common(sc)
        setup(sc)
        image = render_engine(tmp_path, label.replace(" ", "_"), engine=engine)["Combined"]
        others[label] = rmse(imaging.visibility_ratio(image, unshadowed, mask))
    print(f"{name}: visibility RMSE ADAPTIVE {ours:.4f}, " + ", ".join(f"{k} {v:.4f}" for k, v in others.items()))
    for label, theirs in others.items():
        assert ours <= theirs, label


def test_each_light_has_its_own_visibility_pass(tmp_path):
    layers = soft_render(tmp_path, "lights_mixed")
    names = sorted(o.name for o in bpy.context.scene.objects if o.type == "LIGHT")
    assert len(names) == 3
    per_light = [layers[f"Visibility {n}"][..., 0] for n in names]
    for v in per_light:
        assert 0.0 <= v.min() and v.max() <= 1.0 and (v < 0.5).any()
    # Each light's shadows fall in different places.
    assert not np.allclose(per_light[0], per_light[1], atol=0.05)
    # The combined pass lies between the lights' own (an irradiance-weighted mean).
    combined = layers["Visibility"][..., 0]
    stack = np.stack(per_light)
    assert np.all(combined >= stack.min(0) - 1e-4) and np.all(combined <= stack.max(0) + 1e-4)


def test_a_light_with_shadows_off_casts_none(tmp_path):
    open_scene("lights_mixed")
    bpy.data.lights["Point"].use_shadow = False
    bpy.data.lights["Point"].cycles.cast_shadow = False
    layers = render_engine(tmp_path, "ADAPTIVE")
    assert layers["Visibility Point"].min() == 1.0
    assert layers["Visibility Sun"].min() < 0.5


def test_blender_startup_scene_gets_soft_shadows_matching_cycles(tmp_path):
    """F12 on Blender's factory startup file (cube, point light of radius
    0.1 m): no error, soft shadows from the point light, and the Visibility
    pass agrees with the Cycles visibility ratio (world turned black there)."""
    bpy.ops.wm.read_homefile(use_factory_startup=True)
    scene = bpy.context.scene
    assert bpy.data.lights["Light"].type == "POINT"
    assert scene.adaptive_ssm.method == "ADAPTIVE"  # the engine's default
    layers = render_engine(tmp_path, "ADAPTIVE")
    unshadowed, shadowed = reference("startup", False), reference("startup", True)
    mask = imaging.lit_mask(unshadowed)
    assert mask.sum() > 200
    cycles = imaging.visibility_ratio(shadowed, unshadowed, mask)
    v = layers["Visibility"][..., 0]
    rmse = float(np.sqrt(np.mean((v[mask] - cycles[mask]) ** 2)))
    print(f"startup: visibility RMSE {rmse:.4f} over {int(mask.sum())} pixels")
    assert rmse < 0.03
    assert np.isfinite(layers["Combined"]).all() and layers["Combined"][..., :3].max() > 0.05
