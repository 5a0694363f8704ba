"""What `generate` takes besides the surface and the options (`sg_grid_inputs`, ABI 2): trim
loops (paper 7.3 holes, 7.4 outlines) and anchors (4.1.3 point constraints)."""

from __future__ import annotations

import numbers
from ctypes import c_double, c_uint32
from dataclasses import dataclass
from typing import Any

from . import _arrays, _lib
from .errors import invalid
from .options import enum


@dataclass(frozen=True)
class Trim:
    """A closed trim loop: `points` ((x, y, z) rows on the untrimmed surface for `generate`,
    (u, v) rows in the parameter plane for `filter_grid`; a flat list or an array works too),
    at least 3, the closing edge implied.

    `kind` "hole" removes the grid inside the loop, "outline" keeps only the grid inside it.
    The numbers `SG_TRIM_HOLE` (0) and `SG_TRIM_OUTLINE` (1) are accepted as well; any other
    number is passed on for the library to refuse.
    """

    points: Any
    kind: Any = "hole"


@dataclass(frozen=True)
class Anchor:
    """A point (x, y, z) that holds one grid node by a point constraint: the node nearest to
    it, or with `node=(row, col)` that node of the node matrix."""

    point: Any
    node: Any = None


def _kind(kind, what):
    if isinstance(kind, str):
        return enum(_lib.TRIM_KINDS, kind, f"{what} kind")
    if isinstance(kind, bool) or not isinstance(kind, numbers.Integral):
        raise invalid(f"{what}: kind must be 'hole' or 'outline', got {kind!r}")
    return _arrays._index(kind, f"{what} kind")


def loops(trims, width, what="trims"):
    """Trims (Trim, or a bare sequence of points: a hole) as flat ctypes arrays:
    (points, point_count, sizes, kinds, loop_count); Nones and zeros for no trims."""
    if not trims:
        return None, 0, None, None, 0
    pts, sizes, kinds = [], [], []
    for i, t in enumerate(trims):
        if not isinstance(t, Trim):
            t = Trim(t)
        buf, n = _arrays.flat_doubles(t.points, width, f"{what}[{i}]")
        pts.extend(buf)
        sizes.append(n)  # fewer than 3 is refused by the library, with its message
        kinds.append(_kind(t.kind, f"{what}[{i}]"))
    return ((c_double * len(pts))(*pts), len(pts) // width, (c_uint32 * len(sizes))(*sizes),
            (c_uint32 * len(kinds))(*kinds), len(sizes))


def _anchor(a, i):
    if not isinstance(a, Anchor):
        a = Anchor(a)
    buf, n = _arrays.flat_doubles(a.point, 3, f"anchors[{i}]")
    if n != 1:
        raise invalid(f"anchors[{i}]: one point (x, y, z), got {n * 3} numbers")
    if a.node is None:
        node = (_lib.NO_NODE, _lib.NO_NODE)
    else:
        node = tuple(a.node)
        if len(node) != 2:
            raise invalid(f"anchors[{i}]: node must be (row, col), got {a.node!r}")
        node = tuple(_arrays._index(v, f"anchors[{i}] node") for v in node)
    return list(buf), node


class GridInputs:
    """A filled `sg_grid_inputs` (`.struct`) and the arrays it points into (kept alive here)."""

    def __init__(self, trims=None, anchors=None, tolerance=None):
        s = _lib.lib().sg_grid_inputs_default()
        self._trim = loops(trims, 3)
        pts, npts, sizes, kinds, nloops = self._trim
        s.trim_points = _arrays.ptr(pts, c_double)
        s.trim_point_count = npts
        s.trim_loop_sizes = _arrays.ptr(sizes, c_uint32)
        s.trim_kinds = _arrays.ptr(kinds, c_uint32)
        s.trim_loop_count = nloops
        self._anchor = None, None
        if anchors:
            items = [_anchor(a, i) for i, a in enumerate(anchors)]
            apts = [x for p, _ in items for x in p]
            nodes = [v for _, rc in items for v in rc]
            named = any(v != _lib.NO_NODE for v in nodes)
            self._anchor = ((c_double * len(apts))(*apts),
                            (c_uint32 * len(nodes))(*nodes) if named else None)
            s.anchor_points = _arrays.ptr(self._anchor[0], c_double)
            s.anchor_nodes = _arrays.ptr(self._anchor[1], c_uint32)  # NULL: all nearest
            s.anchor_count = len(items)
        if tolerance is not None:
            if not isinstance(tolerance, numbers.Real):
                raise invalid(f"input_tolerance must be a number, got {tolerance!r}")
            s.tolerance = float(tolerance)  # a bad value is refused by the library
        self.struct = s

    @property
    def empty(self):
        return self.struct.trim_loop_count == 0 and self.struct.anchor_count == 0
