"""The member and node schedule of a grid (`sg_schedule_*`): what a fabricator prices.

    with springgrid.Surface.example("patch") as s:
        r = springgrid.generate(s, edge_length=2.4)
    sch = springgrid.schedule(r)
    print(sch.member_count, sch.distinct_lengths)   # e.g. {0.001: 361, 0.005: 127}

- members are the grid's unique cell edges `(a, b)`, `a < b`, sorted (the order of every
  per-member list); lengths in model units;
- "distinct lengths at tolerance t": the sorted lengths grouped greedily, the shortest
  ungrouped member opening a group that takes every length up to its own plus t. No grouping
  into groups of width <= t has fewer groups, so the count never grows with t. Default
  tolerances 0.001 and 0.005 (1 mm and 5 mm in metres);
- the angles at a node are its cells' corner angles (between consecutive members), degrees;
- a quad's planarity is the distance between its diagonals over their mean length (0 planar).
"""

from __future__ import annotations

from ctypes import byref, c_double, c_size_t, c_uint32
from dataclasses import dataclass, field, fields

from . import _arrays, _lib
from ._handle import Handle, out_handle
from .errors import check, invalid
from .options import nan_none

DEFAULT_TOLERANCES = (0.001, 0.005)


@dataclass(frozen=True)
class Schedule:
    """A grid's schedule. Statistics with no samples are None; lengths and areas in model
    units, angles in degrees.

    Lists: `members` (pairs of node indices), `member_lengths`, `length_histogram` (counts in
    `length_bins` equal bins over [length_min, length_max]), `tolerances`,
    `distinct_lengths` ({tolerance: count}), `member_groups` ({tolerance: group per member,
    0 the shortest}), `node_valence`, `node_min_angle` (None for a node no cell uses),
    `angle_histogram` (counts over [0, 180] degrees), `cell_area`, `cell_planarity` (None for
    a triangle).
    """

    member_count: int
    length_min: float | None
    length_mean: float | None
    length_max: float | None
    length_std: float | None
    length_cv: float | None
    length_bins: int
    tolerance_count: int
    node_count: int
    valence_min: int
    valence_max: int
    angle_count: int
    angle_min: float | None
    angle_mean: float | None
    angle_max: float | None
    angle_bins: int
    cell_count: int
    area_total: float
    area_min: float | None
    area_mean: float | None
    area_max: float | None
    planarity_count: int
    planarity_mean: float | None
    planarity_max: float | None
    members: list = field(default_factory=list, repr=False, compare=False)
    member_lengths: list = field(default_factory=list, repr=False, compare=False)
    length_histogram: list = field(default_factory=list, repr=False, compare=False)
    tolerances: list = field(default_factory=list, repr=False, compare=False)
    distinct_lengths: dict = field(default_factory=dict, repr=False, compare=False)
    member_groups: dict = field(default_factory=dict, repr=False, compare=False)
    node_valence: list = field(default_factory=list, repr=False, compare=False)
    node_min_angle: list = field(default_factory=list, repr=False, compare=False)
    angle_histogram: list = field(default_factory=list, repr=False, compare=False)
    cell_area: list = field(default_factory=list, repr=False, compare=False)
    cell_planarity: list = field(default_factory=list, repr=False, compare=False)

    def members_csv(self):
        """The CLI's `schedule.csv`: `member,node_a,node_b,length,group_<tol>...`."""
        head = ["member,node_a,node_b,length"] + [f"group_{t!r}" for t in self.tolerances]
        rows = [",".join(head)]
        for m, ((a, b), length) in enumerate(zip(self.members, self.member_lengths)):
            groups = [str(self.member_groups[t][m]) for t in self.tolerances]
            rows.append(",".join([str(m), str(a), str(b), repr(float(length))] + groups))
        return "\n".join(rows) + "\n"


class _ScheduleHandle(Handle):
    _free_name = "sg_schedule_free"
    _what = "schedule"


_LISTS = {f.name for f in fields(Schedule) if f.repr is False}


def _list(fn, p, ctype, nan_as_none=False):
    return [None if nan_as_none and v != v else v for v in _arrays.two_call(fn, p, ctype)]


def schedule(grid, cells=None, *, tolerances=DEFAULT_TOLERANCES, length_bins=20, angle_bins=36):
    """The schedule of `grid`: a Grid, a GridResult, or `nodes` with `cells` (as
    Grid.from_arrays). `tolerances` in model units, each finite and >= 0 (empty for none);
    `length_bins` and `angle_bins` at least 1. Raises InvalidArgument for bad values."""
    from .grid import Grid
    from .pipeline import GridResult

    if isinstance(grid, GridResult):
        with grid.grid() as g:
            return schedule(g, tolerances=tolerances, length_bins=length_bins,
                            angle_bins=angle_bins)
    if not isinstance(grid, Grid):
        if cells is None:
            raise invalid("schedule needs cells with nodes")
        with Grid.from_arrays(grid, cells) as g:
            return schedule(g, tolerances=tolerances, length_bins=length_bins,
                            angle_bins=angle_bins)
    lib = _lib.lib()
    options = lib.sg_schedule_options_default()
    try:
        options.length_bins, options.angle_bins = int(length_bins), int(angle_bins)
    except (TypeError, ValueError, OverflowError) as e:
        raise invalid(f"bins must be counts >= 1: {e}") from None
    tols = [float(t) for t in tolerances]
    buf = (c_double * len(tols))(*tols)
    out = out_handle()
    check(lib.sg_schedule_new(grid._p, byref(options), buf, len(tols), byref(out)))
    with _ScheduleHandle(out.value) as h:
        p = h._p
        s = _lib.sg_schedule_summary()
        check(lib.sg_schedule_get_summary(p, byref(s)))
        names = [f.name for f in fields(Schedule) if f.name not in _LISTS]
        tol_list = _list(lib.sg_schedule_tolerances, p, c_double)
        distinct = _list(lib.sg_schedule_distinct_lengths, p, c_size_t)
        flat = _list(lib.sg_schedule_members, p, c_uint32)
        return Schedule(
            **{n: nan_none(getattr(s, n)) for n in names},
            members=[(flat[i], flat[i + 1]) for i in range(0, len(flat), 2)],
            member_lengths=_list(lib.sg_schedule_member_lengths, p, c_double),
            length_histogram=_list(lib.sg_schedule_length_histogram, p, c_size_t),
            tolerances=tol_list,
            distinct_lengths=dict(zip(tol_list, distinct)),
            member_groups={
                t: list(_arrays.two_call(lib.sg_schedule_member_groups, p, c_uint32, k))
                for k, t in enumerate(tol_list)
            },
            node_valence=_list(lib.sg_schedule_node_valence, p, c_uint32),
            node_min_angle=_list(lib.sg_schedule_node_min_angle, p, c_double, nan_as_none=True),
            angle_histogram=_list(lib.sg_schedule_angle_histogram, p, c_size_t),
            cell_area=_list(lib.sg_schedule_cell_area, p, c_double),
            cell_planarity=_list(lib.sg_schedule_cell_planarity, p, c_double, nan_as_none=True),
        )
