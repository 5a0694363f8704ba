"""The plain-Python path: with numpy hidden, every output is lists and tuples, equal to the
numpy path's numbers."""

import pytest

import springgrid as sg
from springgrid import _arrays
from conftest import DUMP_EDGE, DUMP_NU, DUMP_NV, square


@pytest.fixture
def no_numpy(monkeypatch):
    monkeypatch.setattr(_arrays, "np", None)


def test_outputs_are_plain(no_numpy):
    with sg.Surface.example("patch", DUMP_NU, DUMP_NV) as s:
        r = sg.generate(s, edge_length=DUMP_EDGE)
        assert isinstance(s.positions, list) and isinstance(s.positions[0], tuple)
        uv = sg.flatten(s)
        assert isinstance(uv, list) and len(uv[0]) == 2
    assert isinstance(r.nodes, list) and all(isinstance(p, tuple) and len(p) == 3 for p in r.nodes)
    assert isinstance(r.cell_q, list) and isinstance(r.cell_q[0], float)
    assert isinstance(r.vertex_delta, list)


def test_plain_equals_numpy(monkeypatch, result):
    pytest.importorskip("numpy")
    monkeypatch.setattr(_arrays, "np", None)
    with sg.Surface.example("patch", DUMP_NU, DUMP_NV) as s:
        plain = sg.generate(s, edge_length=DUMP_EDGE)
    assert plain.nodes == [tuple(map(float, p)) for p in result.nodes]
    assert plain.cells == result.cells
    assert plain.cell_q == list(map(float, result.cell_q))
    assert plain.vertex_delta == result.vertex_delta
    assert plain.quality == result.quality


def test_plain_inputs(no_numpy):
    pos, tri = square(3)
    with sg.Surface.from_mesh(pos, tri) as s:
        assert s.vertex_count == 16
    q = sg.evaluate([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)], [[0, 1, 2, 3]])
    assert q.quad_count == 1
