"""The schedule (`springgrid.schedule`): hand-made grids worked out by hand, the errors, and
every built-in example at its default settings."""

import math

import pytest

import springgrid as sg


def lattice(rows, cols, dx=1.0, dy=1.0):
    nodes = [((i % cols) * dx, (i // cols) * dy, 0.0) for i in range(rows * cols)]
    cells = []
    for r in range(rows - 1):
        for c in range(cols - 1):
            a = r * cols + c
            cells.append([a, a + 1, a + cols + 1, a + cols])
    return nodes, cells


def test_unit_square_grid():
    # 3 x 3 nodes: 12 unit members; valence 2 at the corners, 3 on the sides, 4 in the middle.
    s = sg.schedule(*lattice(3, 3))
    assert s.member_count == 12 and s.length_min == s.length_max == 1.0
    assert s.length_cv == 0.0
    assert s.distinct_lengths == {0.001: 1, 0.005: 1}
    assert s.node_valence == [2, 3, 2, 3, 4, 3, 2, 3, 2]
    assert s.node_min_angle == [90.0] * 9
    assert s.angle_count == 16 and s.angle_histogram[18] == 16
    assert s.cell_area == [1.0] * 4 and s.area_total == 4.0
    assert s.cell_planarity == [0.0] * 4
    assert sum(s.length_histogram) == 12 and len(s.length_histogram) == 20
    assert s.members[0] == (0, 1) and s.members[1] == (0, 3)


def test_rectangles_at_three_tolerances():
    # 1.0 x 1.003 rectangles: members along x of 1.0, along y of 1.003.
    s = sg.schedule(*lattice(2, 3, 1.0, 1.003), tolerances=[0.0, 0.001, 0.005], length_bins=3)
    assert s.distinct_lengths == {0.0: 2, 0.001: 2, 0.005: 1}
    assert s.length_histogram == [4, 0, 3]
    assert s.member_groups[0.001][:2] == [0, 1]  # (0,1) along x, (0,3) along y
    assert s.member_groups[0.005] == [0] * 7
    csv = s.members_csv().splitlines()
    assert csv[0] == "member,node_a,node_b,length,group_0.0,group_0.001,group_0.005"
    assert csv[2] == "1,0,3,1.003,1,1,0"
    assert len(csv) == 8


def test_regular_triangle():
    h = math.sqrt(3.0)
    s = sg.schedule([(0, 0, 0), (2, 0, 0), (1, h, 0)], [[0, 1, 2]])
    assert s.member_count == 3 and s.length_mean == pytest.approx(2.0, abs=1e-15)
    assert s.angle_min == pytest.approx(60.0, abs=1e-12)
    assert s.angle_max == pytest.approx(60.0, abs=1e-12)
    assert s.area_total == pytest.approx(h, abs=1e-15)
    assert s.cell_planarity == [None] and s.planarity_max is None


def test_skew_quad():
    # C of the unit square lifted by 1: the diagonals (1,1,1) and (-1,1,0) pass 1/sqrt(6)
    # apart; their mean length is (sqrt 3 + sqrt 2) / 2; the corner at C is 60 degrees.
    s = sg.schedule([(0, 0, 0), (1, 0, 0), (1, 1, 1), (0, 1, 0)], [[0, 1, 2, 3]])
    want = (1 / math.sqrt(6)) / ((math.sqrt(3) + math.sqrt(2)) / 2)
    assert s.cell_planarity[0] == pytest.approx(want, abs=1e-15)
    assert s.cell_area[0] == pytest.approx(math.sqrt(6) / 2, abs=1e-15)
    assert s.node_min_angle[2] == pytest.approx(60.0, abs=1e-12)
    assert s.node_min_angle[0] == pytest.approx(90.0, abs=1e-12)


def test_bad_options_are_refused():
    nodes, cells = lattice(2, 2)
    with pytest.raises(sg.InvalidArgument):
        sg.schedule(nodes, cells, tolerances=[-1.0])
    with pytest.raises(sg.InvalidArgument):
        sg.schedule(nodes, cells, tolerances=[float("nan")])
    with pytest.raises(sg.InvalidArgument):
        sg.schedule(nodes, cells, length_bins=0)
    with pytest.raises(sg.InvalidArgument):
        sg.schedule(nodes, cells, angle_bins=-1)
    with pytest.raises(sg.InvalidArgument):
        sg.schedule(nodes)
    assert sg.schedule(nodes, cells, tolerances=[]).distinct_lengths == {}


def test_a_generated_grid_matches_its_quality(result):
    s = sg.schedule(result)
    q = result.quality
    assert s.member_count == q.edge_count and s.node_count == q.node_count
    assert s.length_mean == pytest.approx(q.edge_length_mean, rel=1e-12)
    assert s.length_min == q.edge_length_min and s.length_max == q.edge_length_max
    assert s.distinct_lengths[0.005] <= s.distinct_lengths[0.001] <= s.member_count
    assert sum(s.length_histogram) == s.member_count
    assert sum(s.angle_histogram) == s.angle_count
    assert sum(s.node_valence) == 2 * s.member_count


@pytest.mark.parametrize("name", sg.example_names())
def test_every_example(name):
    # every built-in example at its own defaults (edge length, pattern, topology, trims)
    with sg.Surface.example(name) as surface:
        r = sg.generate(surface)
    s = sg.schedule(r)
    assert s.member_count == r.quality.edge_count
    assert s.distinct_lengths[0.005] <= s.distinct_lengths[0.001]
    assert all(a is not None for a in s.node_min_angle)
    assert s.angle_min > 10.0 and s.angle_max < 170.0
    assert all(a > 0 for a in s.cell_area)
