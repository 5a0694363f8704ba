"""ABI 2: rings, trims, anchors and the filtering kernel (the cases and numbers of
tests/c/test_api.c's test_rings_trims_anchors). Every test runs with and without numpy."""

import math

import pytest

import springgrid as sg
from springgrid import Anchor, Trim, _lib
from springgrid.inputs import GridInputs
from springgrid.options import generate_struct
from springgrid.pipeline import _run


def bump(x, y):
    """The plate's height: tests/c/test_api.c's square_mesh at half the spacing."""
    return 0.05 * math.sin(0.7 * 2 * x) * math.cos(0.5 * 2 * y)


CENTRE, RADIUS, K = (6.0, 4.0), 2.0, 48
CIRCLE = [(CENTRE[0] + RADIUS * math.cos(2 * math.pi * k / K),
           CENTRE[1] + RADIUS * math.sin(2 * math.pi * k / K)) for k in range(K)]
CIRCLE = [(x, y, bump(x, y)) for x, y in CIRCLE]
ANCHOR = (2.02, 2.03, bump(2.02, 2.03))
EDGE = 0.5


@pytest.fixture(scope="module")
def plate():
    """A 12 x 8 plate, 24 x 16 squares, with a slight bump."""
    w, h = 24, 16
    pos = [(0.5 * i, 0.5 * j, bump(0.5 * i, 0.5 * j)) for j in range(h + 1) for i in range(w + 1)]
    tri = []
    for j in range(h):
        for i in range(w):
            a = j * (w + 1) + i
            tri += [(a, a + 1, a + w + 2), (a, a + w + 2, a + w + 1)]
    with sg.Surface.from_mesh(pos, tri) as s:
        yield s


@pytest.fixture(scope="module")
def holed(plate):
    return sg.generate(plate, edge_length=EDGE, trims=[Trim(CIRCLE, kind="hole")],
                       anchors=[ANCHOR])


# --- rings ---------------------------------------------------------------------------------


def test_sunvalley_is_a_ring():
    info = sg.example_info("sunvalley")
    assert info.corners == (sg.NO_NODE,) * 4  # a ring has no corners
    with sg.Surface.example("sunvalley", 80, 20) as s:
        assert s.boundary_loop_count == 2
        r = sg.generate(s, edge_length=5.0)
        with pytest.raises(sg.InvalidArgument, match="ring_grid_edge") as e:
            sg.generate(s, edge_length=5.0, ring_grid_edge=-1.0)
        assert e.value.message == sg.last_error_message()
    assert r.report.topology == "ring"
    assert math.isnan(r.report.lscm_angle_distortion)
    assert r.quality.q_mean > 0.98 and r.quality.singular_vertices == 0


def test_side_grouping_and_three_sided():
    with sg.Surface.example("seven-sided") as s:
        r = sg.generate(s, edge_length=3.0, sides=(2, 1, 2, 2))
        assert r.quality.q_mean > 0.97
        assert sg.generate(s, edge_length=3.0, sides=((2, 1, 2, 2), 0)).quality.q_mean == r.quality.q_mean
        with pytest.raises(sg.InvalidArgument, match="adding up to 7"):
            sg.generate(s, edge_length=3.0, sides=(2, 1, 2, 3))
        with pytest.raises(sg.InvalidArgument, match="four curve counts"):
            sg.generate(s, edge_length=3.0, sides=((2, 1, 2), 0))
    with sg.Surface.example("three-sided", 40) as s:
        r = sg.generate(s, edge_length=3.0)
    assert r.report.topology == "three-sided"
    assert r.quality.q_mean > 0.98 and r.quality.singular_vertices == 0


def test_a_patch_reports_patch(result):
    assert result.report.topology == "patch"
    assert 0 <= result.report.lscm_angle_distortion < 1


def test_two_loop_mesh_is_a_ring_unless_asked_for_a_patch():
    # a 3 x 3 square without its middle square: two boundary loops
    pos = [(x, y, 0.05 * math.sin(0.7 * x) * math.cos(0.5 * y)) for y in range(4) for x in range(4)]
    tri = []
    for y in range(3):
        for x in range(3):
            if (x, y) != (1, 1):
                a = 4 * y + x
                tri += [(a, a + 1, a + 5), (a, a + 5, a + 4)]
    with sg.Surface.from_mesh(pos, tri) as s:
        assert s.boundary_loop_count == 2
        with pytest.raises(sg.InvalidGeometry, match="boundary loop"):
            sg.generate(s, topology="patch")
        with pytest.raises(sg.InvalidArgument, match="topology"):
            sg.generate(s, topology="torus")
        r = sg.generate(s, n=8, m=1)
        assert sg.generate(s, n=8, m=1, topology="ring").quality == r.quality
    assert r.report.topology == "ring" and r.report.n == 8
    assert math.isnan(r.report.lscm_angle_distortion)
    assert r.node_count == 3 * 8 and r.cell_count == 2 * 2 * 8


# --- trims and anchors ---------------------------------------------------------------------


def test_hole_and_anchor(holed):
    nodes = list(holed.nodes)
    inside = [p for p in nodes if math.hypot(p[0] - CENTRE[0], p[1] - CENTRE[1]) < RADIUS - 0.01]
    assert inside == []
    anchored = [p for p in nodes if math.hypot(p[0] - ANCHOR[0], p[1] - ANCHOR[1]) < 1e-3]
    assert len(anchored) == 1
    q = holed.quality
    assert q.q_min > 0.3 and q.q_mean > 0.95
    assert holed.report.topology == "patch"
    # the hole made a boundary: more boundary nodes than the untrimmed grid's rim
    assert q.boundary_vertices > 2 * (holed.report.n + holed.report.m) + 4


def test_bare_point_lists_are_holes(plate, holed):
    again = sg.generate(plate, edge_length=EDGE, trims=[CIRCLE], anchors=[Anchor(ANCHOR)])
    assert again.quality == holed.quality


def test_outline_keeps_the_inside(plate):
    box = [(1, 1, 0), (11, 1, 0), (11, 7, 0), (1, 7, 0)]
    r = sg.generate(plate, edge_length=EDGE, trims=[Trim(box, kind="outline")],
                    input_tolerance=1.0)
    xs, ys = [p[0] for p in r.nodes], [p[1] for p in r.nodes]
    slack = 0.01  # the boundary nodes are held on the loop by springs, not exactly
    assert 1 - slack <= min(xs) and max(xs) <= 11 + slack
    assert 1 - slack <= min(ys) and max(ys) <= 7 + slack
    assert max(xs) - min(xs) > 10 - 2 * slack and max(ys) - min(ys) > 6 - 2 * slack  # all of it


def test_anchor_on_a_named_node(plate):
    target = (3.0, 3.0, bump(3.0, 3.0))
    r = sg.generate(plate, edge_length=EDGE, anchors=[Anchor(target, node=(5, 6))])
    with r.grid() as g:
        i = g.matrix_nodes.index((5, 6))
    assert tuple(map(float, r.nodes[i])) == pytest.approx(target, abs=1e-3)


def test_filtering_stage_comes_between_connection_and_relaxation(plate):
    calls = []
    sg.generate(plate, edge_length=EDGE, trims=[CIRCLE], max_iterations=3,
                node_adjustment_iterations=2, progress=lambda *a: calls.append(a))
    assert [s for s, i, _ in calls if i == 0] == [
        "parameterization", "initial_grid", "node_adjustment", "connection", "filtering",
        "relaxation", "quality"]


def test_cancel_at_the_filtering_stage(plate):
    seen = []

    def progress(stage, it, res):
        if stage == "filtering":
            seen.append(it)
            return False
        return True

    with pytest.raises(sg.Cancelled) as e:
        sg.generate(plate, edge_length=EDGE, trims=[CIRCLE], progress=progress)
    assert seen == [0] and e.value.message == sg.last_error_message()


def _with_point(i, dz=0.0, value=None):
    pts = [list(p) for p in CIRCLE]
    if value is not None:
        pts[i][1] = value
    pts[i][2] += dz
    return pts


FOUR_BY_SIX = [(4, 2, 0), (8, 6, 0), (8, 2, 0), (4, 6, 0)]  # a figure eight
EVERYTHING = [(-1, -1, 0), (13, -1, 0), (13, 9, 0), (-1, 9, 0)]


@pytest.mark.parametrize("kw, error, text", [
    (dict(trims=[_with_point(1, value=math.nan)]), sg.InvalidArgument, "NaN"),
    (dict(trims=[_with_point(1, value=math.inf)]), sg.InvalidArgument, "infinite"),
    (dict(anchors=[(2.0, math.nan, 0.0)]), sg.InvalidArgument, "anchor_points"),
    (dict(trims=[CIRCLE[:2], CIRCLE[2:]]), sg.InvalidArgument, "at least 3"),
    (dict(trims=[Trim(CIRCLE, kind=7)]), sg.InvalidArgument, "kind 7"),
    (dict(trims=[_with_point(1, dz=5.0)]), sg.InvalidGeometry, "leaves the surface"),
    (dict(trims=[FOUR_BY_SIX], input_tolerance=1.0), sg.InvalidGeometry, "cross"),
    (dict(anchors=[(2, 2, 40)]), sg.InvalidGeometry, "from the surface"),
    (dict(trims=[CIRCLE], input_tolerance=-1.0), sg.InvalidArgument, "tolerance"),
    (dict(trims=[EVERYTHING], input_tolerance=10.0), sg.InvalidGeometry, "cells were removed"),
], ids=["nan", "inf", "nan-anchor", "two-points", "kind", "off-surface", "figure-eight",
        "anchor-far", "negative-tolerance", "no-cell-left"])
def test_input_errors_carry_the_native_message(plate, kw, error, text):
    with pytest.raises(error) as e:
        sg.generate(plate, edge_length=EDGE, **kw)
    assert text in e.value.message
    assert e.value.message == sg.last_error_message()  # the library's own words


def test_loop_sizes_that_do_not_add_up(plate):
    # Python derives the sizes from the points; the library still checks them
    inputs = GridInputs([CIRCLE])
    inputs.struct.trim_point_count -= 1
    o = generate_struct({**sg.defaults(), "edge_length": EDGE})
    with pytest.raises(sg.InvalidArgument, match="add up") as e:
        _run(plate, o, inputs, None)
    assert e.value.message == sg.last_error_message()


@pytest.mark.parametrize("kw, match", [
    (dict(trims=[Trim(CIRCLE, kind="donut")]), "unknown trims\\[0\\] kind"),
    (dict(trims=[[(0, 0), (1, 0), (1, 1)]]), "expected 3"),
    (dict(anchors=[(1.0, 2.0)]), "anchors\\[0\\]"),
    (dict(anchors=[Anchor(ANCHOR, node=(1, 2, 3))]), "row, col"),
    (dict(anchors=[Anchor(ANCHOR, node=(1, -2))]), "out of range"),
    (dict(input_tolerance="big"), "input_tolerance"),
])
def test_malformed_inputs_are_refused_before_the_call(plate, kw, match):
    with pytest.raises(sg.InvalidArgument, match=match):
        sg.generate(plate, edge_length=EDGE, **kw)


# --- filter_grid ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def quads():
    """4 x 4 unit quads on z = 0, their (u, v) the plan coordinates."""
    nodes = [(i, j, 0.0) for j in range(5) for i in range(5)]
    cells = [[5 * j + i, 5 * j + i + 1, 5 * j + i + 6, 5 * j + i + 5]
             for j in range(4) for i in range(4)]
    uv = [(x, y) for x, y, _ in nodes]
    with sg.Grid.from_arrays(nodes, cells) as g:
        yield g, uv


HOLE = [(0.9, 0.9), (3.1, 0.9), (3.1, 3.1), (0.9, 3.1)]  # over the middle four cells


def test_filter_grid_square_hole(quads):
    g, uv = quads
    with sg.filter_grid(g, uv, [Trim(HOLE)]) as fr:
        with fr.grid() as kept:
            assert kept.cell_count == 12 and kept.node_count == 24
        assert fr.node_count == 24
        assert fr.node_origin[0] == 0 and fr.node_origin[12] == 13  # the centre is gone
        assert 12 not in fr.node_origin
        assert sum(t == 0 for t in fr.trim_loops) == 8 and fr.trim_loops[0] is None
        ratios = list(map(float, fr.ratios))
        assert len(ratios) == 16
        assert ratios[0] == pytest.approx(99.0, abs=1e-9) and ratios[5] == 0.0
    assert fr.closed
    with pytest.raises(sg.ClosedError):
        fr.grid()


def test_filter_grid_defaults_are_the_librarys():
    import inspect

    f = _lib.lib().sg_filter_options_default()
    sig = inspect.signature(sg.filter_grid).parameters
    assert sg.defaults("filter") == {k: sig[k].default for k in sg.defaults("filter")}
    assert sig["remove_at_most"].default == pytest.approx(1 / 3, abs=1e-15)
    assert sig["keep_above"].default == f.keep_above == 3.0
    assert sig["triangle_keep_above"].default == 1.0
    assert sig["remove_ears"].default is True and sig["cut_corners"].default is True
    assert math.isinf(sig["ear_keep_above"].default)
    assert sg.defaults("filter") == {k: v for k, v in sg.defaults().items()
                                     if k in sg.defaults("filter")}


def test_filter_grid_errors(quads):
    g, uv = quads
    nan_uv = [list(p) for p in uv]
    nan_uv[3][1] = math.nan
    cases = [
        (dict(node_uv=uv[:-1]), sg.InvalidArgument, "node_count"),
        (dict(period=-2.0), sg.InvalidArgument, "period"),
        (dict(trims=[Trim(HOLE, kind=7)]), sg.InvalidArgument, "kind 7"),
        (dict(node_uv=nan_uv), sg.InvalidArgument, None),
        (dict(trims=[[(0.9, 0.9), (3.1, 3.1), (3.1, 0.9), (0.9, 3.1)]]), sg.InvalidGeometry,
         None),
        (dict(keep_above=0.1), sg.InvalidArgument, None),
        (dict(trims=[HOLE[:2]]), sg.InvalidArgument, "at least 3"),
    ]
    for kw, error, text in cases:
        args = dict(node_uv=uv, trims=[HOLE])
        args.update(kw)
        with pytest.raises(error) as e:
            sg.filter_grid(g, args.pop("node_uv"), args.pop("trims"), **args)
        assert e.value.message == sg.last_error_message(), kw
        assert text is None or text in e.value.message, (kw, e.value.message)
    with pytest.raises(sg.InvalidArgument, match="expected 2"):
        sg.filter_grid(g, uv, [[(0, 0, 0), (1, 0, 0), (1, 1, 0)]])
