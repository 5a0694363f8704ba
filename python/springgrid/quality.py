"""Quality indexes (`sg_quality`, `sg_quality_summary`) as plain Python values."""

from __future__ import annotations

from dataclasses import dataclass, field, fields

from . import _lib
from .options import nan_none


@dataclass(frozen=True)
class Quality:
    """The quality report of a grid (paper section 7). A statistic with no samples is None.

    q (Eqs. 23-24) is in [0, 1], larger more regular; delta (Eqs. 25-27) in degrees, smaller
    more fluent; edge lengths in model units. `cell_q` has one q per cell; `vertex_delta` one
    delta per node, None where the node has no fluency index.
    """

    node_count: int
    cell_count: int
    triangle_count: int
    quad_count: int
    invalid_cells: int
    folded_quads: int
    q_mean: float | None
    q_std: float | None
    q_min: float | None
    q_max: float | None
    interior_vertices: int
    regular_vertices: int
    singular_vertices: int
    boundary_vertices: int
    non_evaluable_vertices: int
    isolated_nodes: int
    delta_mean: float | None
    delta_max: float | None
    edge_count: int
    edge_length_mean: float | None
    edge_length_std: float | None
    edge_length_min: float | None
    edge_length_max: float | None
    cell_q: list = field(default_factory=list, repr=False, compare=False)
    vertex_delta: list = field(default_factory=list, repr=False, compare=False)

    @classmethod
    def _from_summary(cls, s: _lib.sg_quality_summary, cell_q=(), vertex_delta=()):
        names = [f.name for f in fields(cls) if f.name not in ("cell_q", "vertex_delta")]
        return cls(**{n: nan_none(getattr(s, n)) for n in names}, cell_q=cell_q,
                   vertex_delta=vertex_delta)


@dataclass(frozen=True)
class RelaxReport:
    """How a relaxation run ended (`sg_relax_report`)."""

    iterations: int
    residual: float
    converged: bool
    mass: float
    time_step: float
    hit_step_limit: bool

    @classmethod
    def _from(cls, r):
        return cls(r.iterations, r.residual, r.converged, r.mass, r.time_step, r.hit_step_limit)


@dataclass(frozen=True)
class Report:
    """What `generate` settled on and how both relaxations ended (`sg_generate_report`).

    `iterations` and `residual` are those of the final relaxation. `topology` is what the
    surface was gridded as, "patch", "ring" or "three-sided"; `lscm_angle_distortion` (radians) is NaN for a
    ring, which uses its cylinder map rather than LSCM. `warnings` is how many warnings the
    result has (ABI 3); they are `GridResult.warnings`. With `generate(uniform=True)`,
    `uniform_turn` and `uniform_beta` are the cone the lattice was laid on (ABI 5): the
    lattice symmetry units added to the full turn (0 for a patch's flat lattice) and the
    cone's angle over a full turn, `1 + turn / units`; both 0 when uniform is off.
    """

    n: int
    m: int
    line_pair: str
    phase: str
    pattern: str
    node_adjustment: RelaxReport
    relaxation: RelaxReport
    lscm_angle_distortion: float
    topology: str
    warnings: int = 0
    uniform_turn: int = 0
    uniform_beta: float = 0.0

    @property
    def iterations(self):
        return self.relaxation.iterations

    @property
    def residual(self):
        return self.relaxation.residual

    @property
    def converged(self):
        return self.relaxation.converged

    @classmethod
    def _from(cls, r):
        name = lambda t, v: next((k for k, x in t.items() if x == v), str(v))  # noqa: E731
        return cls(r.n, r.m, name(_lib.LINE_PAIRS, r.line_pair), name(_lib.PHASES, r.phase),
                   name(_lib.PATTERNS, r.pattern), RelaxReport._from(r.node_adjustment),
                   RelaxReport._from(r.relaxation), r.lscm_angle_distortion,
                   name(_lib.TOPOLOGIES, r.topology), r.warnings, r.uniform_turn,
                   r.uniform_beta)


@dataclass(frozen=True)
class GridWarning:
    """One warning of a grid result (`sg_grid_result_warning`, ABI 3): the grid is there, but
    worth a look.

    `kind` is the library's short name (`sg_warning_name`: "folded-cells", "poor-cells",
    "off-surface", "edge-length", "step-limit", "corner-cap", "planarity", as in grid.json; "unknown" for a number this
    library does not name), `code` the `SG_WARNING_*` number, `message` the library's sentence.
    """

    kind: str
    code: int
    message: str

    def __str__(self):
        return f"{self.kind}: {self.message}"
