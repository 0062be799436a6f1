"""The scene API over numpy arrays, and every bad input it must refuse."""
import numpy as np
import pytest

from conftest import plane, look_down, translation


def test_meshes_instances_lights_are_counted(native):
    s = native.Scene()
    p, t = plane()
    m = s.add_mesh(p, t)
    s.add_instance(m, np.eye(4))
    s.add_light("AREA", translation(0, 0, 3), power=100.0, size=1.0)
    s.set_materials(np.array([[0.8, 0.8, 0.8]], np.float32))
    assert (s.mesh_count, s.instance_count, s.light_count, s.material_count) == (1, 1, 1, 1)
    assert s.triangle_count == 2


@pytest.mark.parametrize("positions, triangles, error", [
    (np.zeros((3, 3), np.float64), np.array([[0, 1, 2]], np.uint32), TypeError),
    (np.zeros((3, 2), np.float32), np.array([[0, 1, 2]], np.uint32), ValueError),
    (np.zeros((3, 3), np.float32), np.array([[0, 1, 2]], np.int64), TypeError),
    (np.zeros((3, 3), np.float32), np.array([[0, 1, 3]], np.uint32), ValueError),
    ([[0, 0, 0]], np.array([[0, 1, 2]], np.uint32), TypeError),
])
def test_bad_mesh_arrays_raise_and_change_nothing(native, positions, triangles, error):
    s = native.Scene()
    with pytest.raises(error):
        s.add_mesh(positions, triangles)
    assert s.mesh_count == 0


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_vertices_are_refused(native, bad):
    s = native.Scene()
    p, t = plane()
    p[2, 1] = bad
    with pytest.raises(ValueError, match="not finite"):
        s.add_mesh(p, t)
    assert s.mesh_count == 0


def test_normals_and_material_indices_are_checked(native):
    s = native.Scene()
    p, t = plane()
    with pytest.raises(ValueError, match="normals"):
        s.add_mesh(p, t, normals=np.zeros((2, 3), np.float32))
    with pytest.raises(ValueError, match="material_indices"):
        s.add_mesh(p, t, material_indices=np.zeros(3, np.uint32))
    m = s.add_mesh(p, t, normals=np.tile(np.float32([0, 0, 1]), (2, 3, 1)),
                   material_indices=np.zeros(2, np.uint32))
    assert m == 0


def test_update_mesh_keeps_the_old_one_on_error(native):
    s = native.Scene()
    p, t = plane()
    m = s.add_mesh(p, t)
    with pytest.raises(ValueError):
        s.update_mesh(m, p, np.array([[0, 1, 9]], np.uint32))
    assert s.triangle_count == 2
    with pytest.raises(ValueError, match="no mesh"):
        s.update_mesh(42, p, t)


@pytest.mark.parametrize("kwargs, match", [
    (dict(type="AREA", size=0.0), "zero-size"),
    (dict(type="AREA", size=1.0, shape="RECTANGLE", size_y=0.0), "zero-size"),
    (dict(type="LASER"), "unknown light type"),
    (dict(type="AREA", shape="STAR"), "unknown area shape"),
    (dict(type="POINT", power=float("nan")), "power"),
    (dict(type="POINT", color=(1.0, -1.0, 0.0)), "colour"),
    (dict(type="SPOT", spot_size=0.0), "spot_size"),
])
def test_bad_lights_are_refused(native, kwargs, match):
    s = native.Scene()
    kwargs.setdefault("matrix", translation(0, 0, 3))
    with pytest.raises(ValueError, match=match):
        s.add_light(**kwargs)
    assert s.light_count == 0


def test_bad_matrices_are_refused(native):
    s = native.Scene()
    p, t = plane()
    m = s.add_mesh(p, t)
    with pytest.raises(ValueError, match="shape"):
        s.add_instance(m, np.eye(3, dtype=np.float32))
    bad = np.eye(4)
    bad[0, 3] = np.nan
    with pytest.raises(ValueError, match="non-finite"):
        s.add_instance(m, bad)
    with pytest.raises(ValueError, match="no mesh"):
        s.add_instance(m + 1, np.eye(4))
    assert s.instance_count == 0


def test_camera_is_validated(native):
    view, proj = look_down()
    with pytest.raises(ValueError, match="resolution"):
        native.Camera(view, proj, 0, 10)
    with pytest.raises(ValueError, match="singular"):
        native.Camera(np.zeros((4, 4), np.float32), proj, 10, 10)
    cam = native.Camera(view, proj, 16, 8)
    assert (cam.width, cam.height) == (16, 8)


def test_materials_are_validated(native):
    s = native.Scene()
    with pytest.raises(ValueError, match="albedo"):
        s.set_materials(np.array([[0.5, np.nan, 0.5]], np.float32))
    with pytest.raises(TypeError):
        s.set_materials(np.array([[0.5, 0.5, 0.5]], np.float64))
    assert s.material_count == 0
