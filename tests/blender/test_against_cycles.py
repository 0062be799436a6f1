"""Each bundled scene against the Cycles references in tests/references
(160x120, 512 spp, direct light only, 0.01 px filter; tools/make_references.sh).
Metrics are over lit pixels away from geometric edges (tools/lib/assm_tools/imaging.py)."""
import numpy as np
import pytest

from conftest import BUNDLED, imaging, open_scene, reference, render_engine


@pytest.mark.parametrize("name", BUNDLED)
def test_unshadowed_matches_cycles_within_two_percent(tmp_path, name):
    open_scene(name)
    ours = render_engine(tmp_path, "NONE")["Combined"]
    cycles = reference(name, shadows=False)
    mask = imaging.lit_mask(cycles)
    assert mask.mean() > 0.2, "too few comparable pixels for the test to mean anything"
    err = imaging.relative_rmse(ours, cycles, mask)
    print(f"{name}: unshadowed relative RMSE {err:.4f}")
    assert err < 0.02


@pytest.mark.parametrize("name", BUNDLED)
def test_hard_shadows_are_plausible_against_cycles(tmp_path, name):
    """Hard shadows from the light centre cannot match a soft shadow, but they
    must lose about as much light as Cycles does, fall where Cycles is dark,
    and cover Cycles' umbra. The penumbra is the soft-shadow issues' job."""
    open_scene(name)
    v = render_engine(tmp_path, "HARD")["Visibility"][..., 0]
    shadowed, unshadowed = reference(name, True), reference(name, False)
    mask = imaging.lit_mask(unshadowed)
    cv = imaging.visibility_ratio(shadowed, unshadowed, mask)
    ours_loss, cycles_loss = 1.0 - float(v[mask].mean()), 1.0 - float(cv[mask].mean())
    ours_dark = mask & (v < 0.5)
    umbra = mask & (cv < 0.1)
    in_dark = float((cv[ours_dark] < 0.9).mean())
    print(f"{name}: light lost ours {ours_loss:.3f} cycles {cycles_loss:.3f}; our shadow where "
          f"Cycles is dark {in_dark:.3f}; umbra pixels {umbra.sum()}")
    assert cycles_loss > 0.01, "the reference should contain shadows"
    assert 0.5 * cycles_loss < ours_loss < 2.0 * cycles_loss
    assert in_dark > 0.8
    if umbra.sum() >= 50:
        assert float((v[umbra] < 0.5).mean()) > 0.9
