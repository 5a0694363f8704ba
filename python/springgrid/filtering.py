"""Filtering a grid against trim loops in the parameter plane (`sg_filter`, paper Eqs. 18-19)."""

from __future__ import annotations

import numbers
from ctypes import byref, c_double, c_uint32

from . import _arrays, _lib
from ._handle import Handle, out_handle
from .errors import check, invalid
from .grid import Grid
from .inputs import loops
from .options import filter_kwargs, filter_struct


class FilterResult(Handle):
    """What `filter_grid` produced. The arrays are copied out at once; the handle stays open
    for `grid()` until `close()` (or the end of a `with` block, or GC).

    - `node_origin`: per node of the filtered grid, its index in the input grid;
    - `trim_loops`: per node of the filtered grid, the trim loop it lies on (a boundary edge
      the filtering created) or None: the nodes to hold on their loops when relaxing;
    - `ratios`: per cell of the input grid, `S_in / S_out` (Eq. 18), inf for a cell wholly
      kept (a numpy array, or a list without numpy).
    """

    _free_name = "sg_filter_result_free"
    _what = "filter result"

    def __init__(self, ptr):
        super().__init__(ptr)
        lib, p = _lib.lib(), self._p
        self.node_origin = list(_arrays.two_call(lib.sg_filter_result_node_origin, p, c_uint32))
        self.trim_loops = [None if v == _lib.NO_NODE else v
                           for v in _arrays.two_call(lib.sg_filter_result_trim_loops, p, c_uint32)]
        self.ratios = _arrays.scalars(_arrays.two_call(lib.sg_filter_result_ratios, p, c_double))

    @property
    def node_count(self):
        return len(self.node_origin)

    def grid(self):
        """The filtered grid (lines and matrix nodes carried over) as a new Grid handle."""
        out = out_handle()
        check(_lib.lib().sg_filter_result_grid(self._p, byref(out)))
        return Grid(out.value)

    def __repr__(self):
        if self.closed:
            return "<springgrid.FilterResult closed>"
        return (f"<springgrid.FilterResult {self.node_count} nodes kept, "
                f"{sum(t is not None for t in self.trim_loops)} on trim loops>")


def filter_grid(grid, node_uv, trims, *, period=0.0, remove_at_most, keep_above,
                triangle_keep_above, remove_ears, ear_keep_above, cut_corners):
    """Filters `grid` against trim loops in its parameter plane (`sg_filter`).

    `node_uv`: one (u, v) per grid node. `trims`: Trim loops of (u, v) points (a bare list of
    points is a hole). `period`: the period of u for a ring's cylinder plane, 0 for none. A
    quad with `S_in / S_out` at most `remove_at_most` goes, above `keep_above` stays whole, in
    between keeps its best corner triangle (Eq. 18); a triangle stays above
    `triangle_keep_above` (Eq. 19); `remove_ears` (unless an ear's ratio is at least
    `ear_keep_above`) and `cut_corners` clean up the new boundary. Defaults are
    `sg_filter_options_default()`'s. Returns a FilterResult.

    Raises InvalidArgument (counts, NaN, a loop of fewer than 3 points, an unknown kind, a bad
    period or thresholds), InvalidGeometry (loops that cross, or leave no cell).
    """
    o = filter_struct(dict(remove_at_most=remove_at_most, keep_above=keep_above,
                           triangle_keep_above=triangle_keep_above, remove_ears=remove_ears,
                           ear_keep_above=ear_keep_above, cut_corners=cut_corners))
    uv, nuv = _arrays.flat_doubles(node_uv, 2, "node_uv")
    pts, npts, sizes, kinds, nloops = loops(trims, 2)
    if pts is None:  # no loops: the library still wants a (non-NULL) point array
        pts = (c_double * 0)()
    if isinstance(period, bool) or not isinstance(period, numbers.Real):
        raise invalid(f"period must be a number, got {period!r}")
    out = out_handle()
    check(_lib.lib().sg_filter(
        grid._p, _arrays.ptr(uv, c_double), nuv, _arrays.ptr(pts, c_double), npts,
        _arrays.ptr(sizes, c_uint32), _arrays.ptr(kinds, c_uint32), nloops, float(period),
        byref(o), byref(out)))
    return FilterResult(out.value)


filter_grid.__kwdefaults__ = {
    **filter_kwargs(_lib.lib().sg_filter_options_default()), "period": 0.0}
