"""The settings schema (native/render/settings.def) drives render()'s
keywords, their validation, the stats and the docstring: checked for every
setting it declares, so a new one is covered with no change here. The
Blender side (properties and panels built from it) is in
tests/blender/test_addon.py."""
import math

import pytest

from conftest import look_down, occluder_scene

KINDS = {"bool": bool, "int": int, "float": float, "enum": str}


def schema(native):
    return native.settings_schema()


def small_frame(native):
    view, proj = look_down(pixels=16)
    scene = occluder_scene(native, 0.5, 0.5, "AREA", (0.0, 0.0, 3.0), power=100.0, size=1.0)
    return scene, native.Camera(view, proj, 16, 12)


def test_schema_entries_are_complete_and_consistent(native):
    names = [s["name"] for s in schema(native)]
    assert len(names) == len(set(names)), "one declaration per setting"
    for s in schema(native):
        assert isinstance(s["default"], KINDS[s["kind"]]), s["name"]
        assert s["label"] and s["description"], s["name"]
        if s["kind"] == "enum":
            assert s["default"] in [i[0] for i in s["items"]], s["name"]
        elif s["kind"] in ("int", "float") and s["items"]:
            assert s["default"] in [i[3] for i in s["items"]], s["name"]
        elif s["kind"] in ("int", "float"):
            assert s["min"] <= s["soft_min"] <= s["default"] <= s["soft_max"] <= s["max"], s["name"]
        assert (s["panel"] is None) == (s["blender"] is None), s["name"]
        method = next(x for x in schema(native) if x["name"] == "method")
        assert set(s["methods"]) <= {i[0] for i in method["items"]}, s["name"]


def test_every_setting_is_a_keyword_echoed_in_the_stats_with_its_default(native, context):
    scene, cam = small_frame(native)
    defaults = {s["name"]: s["default"] for s in schema(native)}
    out = context.render(scene, cam, method="HARD", **{k: v for k, v in defaults.items() if k != "method"})
    echoed = out["stats"]["settings"]
    for name, value in defaults.items():
        if name == "method":
            assert echoed[name] == "HARD"
        elif isinstance(value, float):
            assert echoed[name] == pytest.approx(value), name
        else:
            assert echoed[name] == value, name
    assert context.render(scene, cam, method="HARD")["stats"]["settings"] == dict(echoed, method="HARD")


def out_of_range(s):
    """Values just outside each numeric setting's declared range, or not
    among its allowed values."""
    if s["kind"] == "enum":
        return ["NO_SUCH_" + s["name"].upper()]
    if s["items"]:
        allowed = [i[3] for i in s["items"]]
        return [min(allowed) - 1, max(allowed) + 1]
    step = 1 if s["kind"] == "int" else max(1e-3, 1e-3 * abs(s["max"] - s["min"]))
    bad = [s["min"] - step, s["max"] + step]
    return [int(v) for v in bad] if s["kind"] == "int" else bad + [math.nan]


def non_boolean_settings():
    from adaptive_ssm import native_builds  # conftest makes it importable
    return [s for s in native_builds.load().settings_schema() if s["kind"] != "bool"]


@pytest.mark.parametrize("s", non_boolean_settings(), ids=lambda s: s["name"])
def test_values_outside_each_declared_range_are_refused_by_name(native, context, s):
    scene, cam = small_frame(native)
    cheap = {} if s["name"] == "method" else {"method": "HARD"}
    for value in out_of_range(s):
        with pytest.raises(ValueError, match=s["name"]):
            context.render(scene, cam, **cheap, **{s["name"]: value})
    # Its range's lower end is accepted.
    if s["kind"] in ("int", "float") and not s["items"]:
        context.render(scene, cam, **cheap, **{s["name"]: type(s["default"])(s["min"])})


def test_the_docstring_names_every_setting_with_its_default(native):
    doc = native.Context.render.__doc__
    for s in schema(native):
        assert f"  {s['name']} ({s['default']}" in doc, s["name"]
