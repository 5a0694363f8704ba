"""The stages one by one: LSCM, initial grid, connection, grids, quality, relaxation."""

import math

import pytest

import springgrid as sg
from conftest import square


def test_developable_flattens_without_distortion():
    pos, tri = square(4)
    bent = [(x, y, 0.3 * x * x) for x, y, _ in pos]  # a cylinder-like developable strip
    with sg.Surface.from_mesh(pos, tri) as s:
        uv = sg.flatten(s)
        mx, mean = sg.angle_distortion(s, uv)
        assert mx < 1e-9 and mean < 1e-9
    with sg.Surface.from_mesh(bent, tri) as s:
        with s.lscm() as p:
            assert len(p.uv) == 25
            a, b = p.pins
            assert tuple(p.uv[a]) == (0.0, 0.0) and p.uv[b][1] == 0.0


def test_lscm_pins_and_errors(patch):
    with patch.lscm(pins=(0, 30)) as p:
        assert p.pins == (0, 30)
    with pytest.raises(sg.InvalidArgument):
        patch.lscm(pins=(3, 3))
    with pytest.raises(sg.InvalidArgument):
        patch.lscm(pins=(0, 10**6))
    uv = sg.flatten(patch)
    with pytest.raises(sg.InvalidArgument):
        sg.angle_distortion(patch, list(uv)[:-1])
    bad = [list(map(float, p)) for p in uv]
    bad[0][0] = math.nan
    with pytest.raises(sg.InvalidArgument):
        sg.angle_distortion(patch, bad)


def test_initial_grid_connect_evaluate(patch):
    uv = sg.flatten(patch)
    with sg.initial_grid(patch, uv, n=6, m=4) as ig:
        assert (ig.rows, ig.cols) == (6, 8)
        assert len(ig.positions) == 48
        side0 = ig.side(0)
        assert len(side0) >= 2
        with pytest.raises(sg.InvalidArgument):
            ig.side(4)
        for pattern, sizes in (("m1", {4}), ("m2", {3, 4}), ("m3", {3}), ("m4", {3})):
            with ig.connect(pattern=pattern) as g:
                assert g.node_count > 0 and g.line_count > 0
                assert {len(c) for c in g.cells} == sizes  # M2: triangles along the boundary
                assert len(g.matrix_nodes) == g.node_count
                q = g.evaluate()
                assert q.cell_count == g.cell_count and len(q.cell_q) == g.cell_count
                assert 0 < q.q_mean <= 1
    with pytest.raises(sg.InvalidArgument):
        sg.initial_grid(patch, uv, n=0)
    with pytest.raises(sg.InvalidArgument):
        sg.initial_grid(patch, uv, rho=0.5)
    with pytest.raises(sg.InvalidArgument):
        sg.initial_grid(patch, uv, line_pair="auto")
    with pytest.raises(sg.InvalidArgument):
        sg.initial_grid(patch, list(uv)[:-1])


def test_connect_errors():
    with pytest.raises(sg.InvalidArgument):
        sg.connect([(0, 0, 0)], 1, 1)  # smaller than 2 x 2
    with pytest.raises(sg.InvalidArgument, match="rows x cols"):
        sg.connect([(0, 0, 0)] * 4, 2, 3)
    with pytest.raises(sg.InvalidArgument):
        sg.connect([(0, 0, 0)] * 4, 2, 2, pattern="m7")
    m = [(c, r, 0.0) for r in range(2) for c in range(3)]
    with pytest.raises(sg.InvalidArgument):
        sg.connect(m, 2, 3, pattern="m2", periodic=True)  # M2 ring, odd column count


def test_quality_by_hand():
    # one unit square and one right triangle: hand arithmetic
    nodes = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (2, 0, 0)]
    cells = [[0, 1, 2, 3], [1, 4, 2]]
    q = sg.evaluate(nodes, cells)
    assert (q.node_count, q.cell_count, q.triangle_count, q.quad_count) == (5, 2, 1, 1)
    assert q.edge_count == 6
    want = (5 + math.sqrt(2)) / 6  # four square sides, 1-4, and 4-2
    assert q.edge_length_mean == pytest.approx(want, abs=1e-12)
    assert q.edge_length_min == 1 and q.edge_length_max == pytest.approx(math.sqrt(2))
    assert q.cell_q[0] == pytest.approx(1.0)  # a square is perfectly regular
    assert q.delta_mean is None and q.interior_vertices == 0  # no samples: None
    assert q.vertex_delta == [None] * 5


def test_grid_from_arrays_and_errors():
    nodes = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
    with sg.Grid.from_arrays(nodes, [[0, 1, 2], [0, 2, 3]], lines=[(0, 1, 2)]) as g:
        assert (g.node_count, g.cell_count, g.line_count) == (4, 2, 1)
        assert g.cells == [[0, 1, 2], [0, 2, 3]] and g.lines == [[0, 1, 2]]
        assert g.matrix_nodes == []
        assert sg.evaluate(g).cell_count == 2
    with pytest.raises(sg.InvalidArgument):
        sg.Grid.from_arrays(nodes, [[0, 1, 7]])  # index out of range
    with pytest.raises(sg.InvalidArgument):
        sg.Grid.from_arrays([(0, 0, math.inf)] + nodes[1:], [[0, 1, 2]])
    with pytest.raises(sg.InvalidArgument, match="3 to 4"):
        sg.Grid.from_arrays(nodes, [[0, 1]])
    with pytest.raises(sg.InvalidArgument):
        sg.evaluate(nodes)


def test_relax_with_constraints(patch, result):
    with result.grid() as g:
        before = g.nodes
        n = g.node_count
        corners = [i for i, (r, c) in enumerate(g.matrix_nodes)
                   if r in (0, result.report.m + 1) and c in (0, result.report.n + 1)]
        assert len(corners) == 4
        pts = {i: tuple(map(float, before[i])) for i in corners}
        relaxed, report = sg.relax(patch, g, points=pts, max_iterations=20)
        with relaxed:
            assert relaxed.node_count == n and relaxed.cells == g.cells
            assert 1 <= report.iterations <= 20
            for i, p in pts.items():
                assert tuple(map(float, relaxed.nodes[i])) == pytest.approx(p, abs=1e-9)
        # a curve holding node 0
        node_curve = [None] * n
        node_curve[corners[0]] = 0
        curve = [tuple(map(float, before[corners[0]])), (0.0, 0.0, 0.0)]
        relaxed, _ = sg.relax(patch, g, curves=[curve], node_curve=node_curve,
                              max_iterations=5)
        relaxed.close()
        with pytest.raises(sg.InvalidArgument):
            sg.relax(patch, g, curves=[curve], node_curve=[0])  # wrong node_curve_count
        with pytest.raises(sg.InvalidArgument):
            sg.relax(patch, g, points={10**6: (0, 0, 0)})
        with pytest.raises(sg.InvalidArgument):
            sg.relax(patch, g, k_g=-1.0)
