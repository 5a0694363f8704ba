"""The frame a grid makes: tubes, steel, nodes, members, supports and the reference load.

Units throughout: metres, kN, kN/m2 (kPa) for loads; tube sizes in mm and material in MPa at
the boundary (`Tube`, `Steel`), converted here. No OpenSees in this file: it is plain geometry
and statics, so the model can be checked without the solver.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

HINGED = (1, 1, 1, 0, 0, 0)  # translations held, rotations free
FIXED = (1, 1, 1, 1, 1, 1)


@dataclass(frozen=True)
class Tube:
    """A circular hollow section, `diameter` x `thickness` in mm (paper Table 4: 180x12,
    219x12, 245x12). The section properties are in metres."""

    diameter: float
    thickness: float

    def __post_init__(self):
        if not (self.diameter > 0 and 0 < self.thickness <= self.diameter / 2):
            raise ValueError(f"a tube needs 0 < thickness <= diameter / 2, got "
                             f"{self.diameter} x {self.thickness} mm")

    @classmethod
    def parse(cls, text):
        """"180x12" (or "180X12", "180*12") -> Tube(180, 12)."""
        if isinstance(text, Tube):
            return text
        if isinstance(text, (tuple, list)) and len(text) == 2:
            return cls(float(text[0]), float(text[1]))
        parts = str(text).lower().replace("*", "x").replace("phi", "").split("x")
        if len(parts) != 2:
            raise ValueError(f"a tube is DIAMETERxTHICKNESS in mm, like 180x12; got {text!r}")
        return cls(float(parts[0]), float(parts[1]))

    @property
    def label(self):
        return f"{self.diameter:g}x{self.thickness:g}"

    @property
    def outer_radius(self):
        return self.diameter / 2000.0

    @property
    def inner_radius(self):
        return self.outer_radius - self.thickness / 1000.0

    @property
    def area(self):
        """m2."""
        return math.pi * (self.outer_radius ** 2 - self.inner_radius ** 2)

    @property
    def inertia(self):
        """Second moment of area about any diameter, m4."""
        return math.pi / 4 * (self.outer_radius ** 4 - self.inner_radius ** 4)

    @property
    def polar_inertia(self):
        """Torsion constant of a closed circular tube, m4 (= 2 I)."""
        return 2 * self.inertia

    @property
    def section_modulus(self):
        """Elastic section modulus W = I / r_outer, m3."""
        return self.inertia / self.outer_radius

    @property
    def radius_of_gyration(self):
        return math.sqrt(self.inertia / self.area)


@dataclass(frozen=True)
class Steel:
    """The paper's steel by default (section 9.2): E = 2.1e5 MPa, yield 235 MPa, elastic-
    plastic with `hardening` the post-yield stiffness ratio of OpenSees' Steel01 (default
    1e-4, practically perfectly plastic: with 0 a fully plastic fiber section has no
    stiffness, forceBeamColumn cannot invert its flexibility and the analysis stops at the
    first plastic hinge; 1e-4 moves a cantilever's plastic collapse load by +0.07 %).
    `model`: "Steel02" (default: Giuffre-Menegotto-Pinto with R0 = 20, the same bilinear
    steel with a rounded knee; with Steel01's sharp knee Newton stalls on the Sun Valley,
    219 x 12 at 5.4 kN/m2, its displacement norm stuck at 5.8e-4 from 10 to 30 iterations)
    or "Steel01" (OpenSees' bilinear steel). 78.5 kN/m3 for self-weight. `elastic=True` never yields (for checks against elastic
    closed forms)."""

    E: float = 2.1e5  # MPa
    fy: float = 235.0  # MPa
    poisson: float = 0.3
    unit_weight: float = 78.5  # kN/m3
    hardening: float = 1e-4
    model: str = "Steel02"
    elastic: bool = False

    @property
    def E_kpa(self):
        return self.E * 1e3

    @property
    def fy_kpa(self):
        return self.fy * 1e3

    @property
    def G_kpa(self):
        return self.E_kpa / (2 * (1 + self.poisson))


@dataclass
class Frame:
    """A space frame: `nodes` (N, 3) in m, `members` (M, 2) node index pairs, `supports`
    {node: 6 fixity flags (ux, uy, uz, rx, ry, rz), 1 = held}, the reference load `loads`
    (N, 3) in kN (what load factor 1 means), `pinned` joints (nodes whose members are joined
    by translations only: every member but the first gets its own end node there).

    `load_unit` names the load factor's unit: "kN/m2" for a frame from a grid (its reference
    is 1 kN/m2 over the tributary areas), "kN" for hand-made frames with point loads.
    `cells` (lists of node indices) and `span` (the plan extent, m) come with a grid."""

    nodes: np.ndarray
    members: np.ndarray
    supports: dict
    loads: np.ndarray
    pinned: set = field(default_factory=set)
    cells: list = None
    span: float = None
    load_unit: str = "kN"
    name: str = "frame"

    def __post_init__(self):
        self.nodes = np.asarray(self.nodes, dtype=float).reshape(-1, 3)
        self.members = np.asarray(self.members, dtype=np.int64).reshape(-1, 2)
        self.loads = np.asarray(self.loads, dtype=float).reshape(-1, 3)
        n = len(self.nodes)
        if len(self.loads) != n:
            raise ValueError(f"loads has {len(self.loads)} rows for {n} nodes")
        if len(self.members) and (self.members.min() < 0 or self.members.max() >= n):
            raise ValueError("a member names a node that does not exist")
        if np.any(self.members[:, 0] == self.members[:, 1]):
            raise ValueError("a member joins a node to itself")
        lengths = self.member_lengths()
        if np.any(lengths <= 0):
            raise ValueError("a member has zero length")
        self.supports = {int(k): tuple(int(bool(f)) for f in v) for k, v in self.supports.items()}
        for k, v in self.supports.items():
            if not 0 <= k < n or len(v) != 6:
                raise ValueError(f"support {k}: needs an existing node and 6 fixity flags")
        if not self.supports:
            raise ValueError("the frame has no supports")
        if self.span is None:
            ext = self.nodes.max(0) - self.nodes.min(0)
            self.span = float(max(ext[0], ext[1], ext[2]))

    def member_lengths(self):
        d = self.nodes[self.members[:, 1]] - self.nodes[self.members[:, 0]]
        return np.linalg.norm(d, axis=1)

    @property
    def total_load(self):
        """Sum of the reference loads, kN (x, y, z)."""
        return self.loads.sum(0)


def _cell_areas(nodes, cells):
    """Area of each cell (triangles; quads as two triangles over their first diagonal)."""
    areas = np.empty(len(cells))
    for i, c in enumerate(cells):
        p = nodes[list(c)]
        a = 0.0
        for k in range(1, len(c) - 1):
            a += 0.5 * np.linalg.norm(np.cross(p[k] - p[0], p[k + 1] - p[0]))
        areas[i] = a
    return areas


def cell_edges(cells):
    """Unique undirected edges of `cells`, sorted, and how many cells use each."""
    count = {}
    for c in cells:
        for k in range(len(c)):
            a, b = int(c[k]), int(c[(k + 1) % len(c)])
            e = (a, b) if a < b else (b, a)
            count[e] = count.get(e, 0) + 1
    edges = sorted(count)
    return np.array(edges, dtype=np.int64).reshape(-1, 2), np.array([count[e] for e in edges])


def tributary_areas(nodes, cells, plan=False):
    """Each node's share of the cell areas, m2: every cell's area split equally among its
    nodes (a third of a triangle, a quarter of a quad). `plan=True` takes the areas projected
    on the horizontal plane (a load given per plan area)."""
    nodes = np.asarray(nodes, dtype=float)
    pts = nodes.copy()
    if plan:
        pts[:, 2] = 0.0
    areas = _cell_areas(pts, cells)
    share = np.zeros(len(nodes))
    for c, a in zip(cells, areas):
        for v in c:
            share[v] += a / len(c)
    return share


def _grid_arrays(grid):
    """(nodes, cells) of a springgrid Grid or GridResult, a (nodes, cells) pair, or a dict."""
    if isinstance(grid, dict):
        return np.asarray(grid["nodes"], dtype=float), [list(c) for c in grid["cells"]]
    if isinstance(grid, (tuple, list)) and len(grid) == 2:
        return np.asarray(grid[0], dtype=float), [list(c) for c in grid[1]]
    return np.asarray(grid.nodes, dtype=float), [list(c) for c in grid.cells]


def frame_from_grid(grid, *, supports="hinged", support_nodes=None, plan_load=False,
                    name="grid"):
    """The frame of a grid shell: every cell edge a member, supports on the boundary nodes
    (nodes on an edge used by one cell only), a reference load of 1 kN/m2 acting downwards
    (-z) lumped to the nodes by tributary area (`tributary_areas`).

    `supports`: "hinged" (default, the paper's) or "fixed", or a 6-tuple of fixity flags;
    `support_nodes`: an iterable of node indices instead of the whole boundary;
    `plan_load`: the load per plan area instead of per surface area.
    `grid`: a springgrid Grid or GridResult, a (nodes, cells) pair or {"nodes", "cells"}."""
    nodes, cells = _grid_arrays(grid)
    if not cells:
        raise ValueError("the grid has no cells")
    members, use = cell_edges(cells)
    if support_nodes is None:
        support_nodes = sorted(set(members[use == 1].ravel().tolist()))
    flags = {"hinged": HINGED, "fixed": FIXED}.get(supports, supports)
    if isinstance(flags, str) or len(flags) != 6:
        raise ValueError(f"supports must be 'hinged', 'fixed' or 6 flags, got {supports!r}")
    area = tributary_areas(nodes, cells, plan=plan_load)
    loads = np.zeros((len(nodes), 3))
    loads[:, 2] = -area
    ext = nodes.max(0) - nodes.min(0)
    return Frame(nodes=nodes, members=members, supports={int(v): flags for v in support_nodes},
                 loads=loads, cells=cells, span=float(max(ext[0], ext[1])), load_unit="kN/m2",
                 name=name)


def as_frame(grid_or_frame, **kw):
    return grid_or_frame if isinstance(grid_or_frame, Frame) else frame_from_grid(grid_or_frame, **kw)


def read_obj_grid(path):
    """(nodes, cells) from an OBJ file's `v` and `f` lines (indices 1-based, `v/vt/vn` allowed)."""
    nodes, cells = [], []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                nodes.append([float(x) for x in parts[1:4]])
            elif parts[0] == "f":
                idx = [int(p.split("/")[0]) for p in parts[1:]]
                cells.append([i - 1 if i > 0 else len(nodes) + i for i in idx])
    if not nodes or not cells:
        raise ValueError(f"{path}: no vertices or faces")
    return np.array(nodes), cells
