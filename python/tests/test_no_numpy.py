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


def test_plain_trims_and_filter(no_numpy):
    nodes = [(i, j, 0.0) for j in range(5) for i in range(5)]
    cells = [[5 * j + i, 5 * j + i + 1, 5 * j + i + 6, 5 * j + i + 5]
             for j in range(4) for i in range(4)]
    hole = sg.Trim([(0.9, 0.9), (3.1, 0.9), (3.1, 3.1), (0.9, 3.1)])
    with sg.Grid.from_arrays(nodes, cells) as g:
        with sg.filter_grid(g, [p[:2] for p in nodes], [hole]) as fr:
            assert isinstance(fr.ratios, list) and isinstance(fr.ratios[0], float)
            assert isinstance(fr.node_origin, list) and len(fr.node_origin) == 24
    with sg.Surface.example("sunvalley", 40, 10) as s:
        r = sg.generate(s, n=12, m=3)
    assert r.report.topology == "ring" and isinstance(r.nodes, list)
