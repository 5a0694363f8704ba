"""Surfaces: construction from every input form, getters, and every error path."""

import math

import pytest

import springgrid as sg
from conftest import square


def test_from_rows_flat_and_back():
    pos, tri = square(3)
    with sg.Surface.from_mesh(pos, tri) as s:
        assert (s.vertex_count, s.triangle_count, s.boundary_loop_count) == (16, 18, 1)
        assert [tuple(map(float, p)) for p in s.positions] == pos
        assert s.triangles == [list(t) for t in tri]
    flat_p = [x for p in pos for x in p]
    flat_t = [i for t in tri for i in t]
    with sg.Surface.from_mesh(flat_p, flat_t) as s:
        assert s.vertex_count == 16 and s.triangle_count == 18


def test_from_numpy():
    np = pytest.importorskip("numpy")
    pos, tri = square(2)
    with sg.Surface.from_mesh(np.array(pos), np.array(tri, dtype=np.int64)) as s:
        assert s.vertex_count == 9
        assert isinstance(s.positions, np.ndarray) and s.positions.shape == (9, 3)


def test_examples_and_info():
    info = sg.example_info("patch")
    assert info.default_nu > 0 and info.default_edge_length > 0
    with sg.Surface.example("patch") as s:
        assert s.vertex_count == (info.default_nu + 1) * (info.default_nv + 1)
        assert s.triangle_count == 2 * info.default_nu * info.default_nv
    with sg.Surface.example("waist", 10, 8) as s:
        assert s.triangle_count == 160
        assert sorted(s.patch_corners()) == sorted(sg.example_info("waist", 10, 8).corners)
    with sg.Surface.example("patch", 10, 8) as s:
        c = sg.example_info("patch", 10, 8).corners
        assert s.patch_corners(c)[0] == c[0]


def test_nan_coordinate_is_invalid_geometry_mentioning_nan():
    pos, tri = square(2)
    pos[4] = (1.0, math.nan, 0.0)
    with pytest.raises(sg.InvalidGeometry, match="(?i)nan") as e:
        sg.Surface.from_mesh(pos, tri)
    assert e.value.status == 3


def test_bad_index():
    pos, tri = square(2)
    tri[0] = (0, 1, 99)
    with pytest.raises(sg.InvalidGeometry, match="99|range"):
        sg.Surface.from_mesh(pos, tri)
    tri[0] = (0, 1, -1)
    with pytest.raises(sg.InvalidArgument, match="out of range"):
        sg.Surface.from_mesh(pos, tri)


def test_wrong_shapes():
    pos, tri = square(2)
    with pytest.raises(sg.InvalidArgument, match="expected 3"):
        sg.Surface.from_mesh([p[:2] for p in pos], tri)
    with pytest.raises(sg.InvalidArgument, match="multiple of 3"):
        sg.Surface.from_mesh([1.0, 2.0, 3.0, 4.0], tri)
    with pytest.raises(sg.InvalidArgument, match="expected 3"):
        sg.Surface.from_mesh(pos, [(0, 1)])
    with pytest.raises(sg.InvalidArgument, match="not an integer"):
        sg.Surface.from_mesh(pos, [(0, 1, 2.5)])


def test_wrong_numpy_shape():
    np = pytest.importorskip("numpy")
    pos, tri = square(2)
    with pytest.raises(sg.InvalidArgument, match="shape"):
        sg.Surface.from_mesh(np.zeros((9, 2)), tri)


def test_empty_and_closed_meshes():
    with pytest.raises(sg.InvalidGeometry):
        sg.Surface.from_mesh([], [])
    # a tetrahedron is closed: no boundary
    pos = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
    tri = [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)]
    with pytest.raises(sg.InvalidGeometry):
        sg.Surface.from_mesh(pos, tri)


def test_example_errors():
    with pytest.raises(sg.InvalidArgument, match="unknown example"):
        sg.Surface.example("torus")
    with pytest.raises(sg.InvalidArgument):
        sg.Surface.example("patch", 2001, 4)
    with pytest.raises(sg.InvalidArgument):
        sg.example_info("patch", 2001, 4)
    with pytest.raises(sg.InvalidArgument):
        sg.Surface.example("patch", -1, 4)


def test_patch_corner_errors(patch):
    with pytest.raises(sg.InvalidArgument):
        patch.patch_corners([0, 0, 1, 2])  # given twice
    with pytest.raises(sg.InvalidArgument):
        patch.patch_corners([0, 1])
    interior = 31 * 5 + 5
    with pytest.raises(sg.InvalidArgument):
        patch.patch_corners([interior, 1, 2, 3])  # off the boundary
