"""Grids: the initial node matrix (`sg_initial_grid`), connection into a pattern
(`sg_connect`), grids from arrays (`sg_grid`) and their quality (`sg_evaluate`)."""

from __future__ import annotations

from ctypes import byref, c_double, c_uint32

from . import _arrays, _lib
from ._handle import Handle, out_handle
from .errors import check, invalid
from .options import corners_struct, enum
from .quality import Quality


class InitialGrid(Handle):
    """The structured node matrix of paper section 5.1 (`sg_initial_grid`), `rows x cols`."""

    _free_name = "sg_initial_grid_free"
    _what = "initial grid"

    @property
    def rows(self):
        return _lib.lib().sg_initial_grid_rows(self._p)

    @property
    def cols(self):
        return _lib.lib().sg_initial_grid_cols(self._p)

    @property
    def positions(self):
        """The node matrix row-major: node (r, c) is item `r * cols + c`."""
        return _arrays.points(
            _arrays.two_call(_lib.lib().sg_initial_grid_positions, self._p, c_double), 3)

    def side(self, side):
        """Boundary side 0..3 as a 3D polyline (the curves for `relax`)."""
        if isinstance(side, bool) or not isinstance(side, int) or not 0 <= side < 2**32:
            raise invalid(f"side must be 0 to 3, got {side!r}")
        return _arrays.points(
            _arrays.two_call(_lib.lib().sg_initial_grid_side, self._p, c_double, side), 3)

    def connect(self, pattern="m4", phase="rising", periodic=False):
        """This matrix connected into `pattern` (see `connect`)."""
        return connect(self.positions, self.rows, self.cols, pattern=pattern, phase=phase,
                       periodic=periodic)


def initial_grid(surface, uv, *, n=None, m=None, rho=None, line_pair="first", corners=None,
                 lines="blended"):
    """`sg_initial_grid_new`: the initial grid on `surface` with the parameterization `uv`.

    None takes the library default (`sg_initial_grid_options_default()`). `line_pair` is
    "first" or "second" ("auto" is only for `generate`).
    """
    o = _lib.lib().sg_initial_grid_options_default()
    if n is not None:
        o.n = n
    if m is not None:
        o.m = m
    if rho is not None:
        o.rho = float(rho)
    o.line_pair = enum(_lib.LINE_PAIRS, line_pair, "line_pair")
    o.corners = corners_struct(corners)
    o.lines = enum(_lib.LINES, lines, "lines")
    buf, count = _arrays.flat_doubles(uv, 2, "uv")
    out = out_handle()
    check(_lib.lib().sg_initial_grid_new(
        surface._p, _arrays.ptr(buf, c_double), count, byref(o), byref(out)))
    return InitialGrid(out.value)


class Grid(Handle):
    """Nodes joined into triangles and quads, with grid lines for fairness (`sg_grid`)."""

    _free_name = "sg_grid_free"
    _what = "grid"

    @classmethod
    def from_arrays(cls, nodes, cells, lines=None):
        """A grid from (x, y, z) `nodes`, `cells` (lists of 3 or 4 node indices,
        counter-clockwise) and optional `lines` (triples `a v b` of one grid line)."""
        nb, nn = _arrays.flat_doubles(nodes, 3, "nodes")
        cb, nc = _arrays.flat_indices(cells, 4, "cells", pad_from=3)
        lb, nl = (None, 0) if lines is None else _arrays.flat_indices(lines, 3, "lines")
        if nl == 0:
            lb = None
        out = out_handle()
        check(_lib.lib().sg_grid_new(
            _arrays.ptr(nb, c_double), nn, _arrays.ptr(cb, c_uint32), nc,
            _arrays.ptr(lb, c_uint32), nl, byref(out)))
        return cls(out.value)

    @property
    def node_count(self):
        return _lib.lib().sg_grid_node_count(self._p)

    @property
    def cell_count(self):
        return _lib.lib().sg_grid_cell_count(self._p)

    @property
    def line_count(self):
        return _lib.lib().sg_grid_line_count(self._p)

    @property
    def nodes(self):
        return _arrays.points(_arrays.two_call(_lib.lib().sg_grid_nodes, self._p, c_double), 3)

    @property
    def cells(self):
        """Cells as lists of 3 (triangle) or 4 (quad) node indices."""
        return _arrays.index_rows(
            _arrays.two_call(_lib.lib().sg_grid_cells, self._p, c_uint32), 4, strip_pad=True)

    @property
    def lines(self):
        return _arrays.index_rows(
            _arrays.two_call(_lib.lib().sg_grid_lines, self._p, c_uint32), 3)

    @property
    def matrix_nodes(self):
        """Each node's (row, column) in the node matrix; [] for a grid from arrays."""
        rows = _arrays.index_rows(
            _arrays.two_call(_lib.lib().sg_grid_matrix_nodes, self._p, c_uint32), 2)
        return [tuple(r) for r in rows]

    def evaluate(self):
        """Every quality index of this grid (`sg_evaluate`)."""
        out = out_handle()
        check(_lib.lib().sg_evaluate(self._p, byref(out)))
        with _QualityHandle(out.value) as q:
            s = _lib.sg_quality_summary()
            check(_lib.lib().sg_quality_get_summary(q._p, byref(s)))
            cell_q = _arrays.scalars(_arrays.two_call(_lib.lib().sg_quality_cell_q, q._p, c_double))
            delta = _arrays.scalars(
                _arrays.two_call(_lib.lib().sg_quality_vertex_delta, q._p, c_double),
                nan_as_none=True)
        return Quality._from_summary(s, cell_q, delta)

    def __repr__(self):
        if self.closed:
            return "<springgrid.Grid closed>"
        return f"<springgrid.Grid {self.node_count} nodes, {self.cell_count} cells>"


class _QualityHandle(Handle):
    _free_name = "sg_quality_free"
    _what = "quality report"


def connect(positions, rows, cols, *, pattern="m4", phase="rising", periodic=False):
    """`sg_connect`: the `rows x cols` node matrix (row-major (x, y, z)) connected into
    `pattern` ("m1".."m4"), with `phase` "rising" or "falling"; `periodic` closes the columns
    into a ring."""
    buf, count = _arrays.flat_doubles(positions, 3, "positions")
    for v, what in ((rows, "rows"), (cols, "cols")):
        if isinstance(v, bool) or not isinstance(v, int) or v < 0:
            raise invalid(f"{what} must be a non-negative integer, got {v!r}")
    if count != rows * cols:
        raise invalid(f"positions has {count} nodes, rows x cols is {rows * cols}")
    o = _lib.sg_connect_options(enum(_lib.PATTERNS, pattern, "pattern"),
                                enum(_lib.PHASES, phase, "phase"))
    out = out_handle()
    check(_lib.lib().sg_connect(_arrays.ptr(buf, c_double), rows, cols, bool(periodic),
                                byref(o), byref(out)))
    return Grid(out.value)


def evaluate(nodes, cells=None):
    """The quality of a grid: a Grid, or `nodes` and `cells` arrays (see Grid.from_arrays)."""
    if isinstance(nodes, Grid):
        return nodes.evaluate()
    if cells is None:
        raise invalid("evaluate needs cells with nodes")
    with Grid.from_arrays(nodes, cells) as g:
        return g.evaluate()
