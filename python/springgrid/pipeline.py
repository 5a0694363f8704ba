"""The whole method (`sg_generate_with` -> `sg_grid_result`) and relaxation (`sg_relax`)."""

from __future__ import annotations

import ctypes
import inspect
from ctypes import byref, c_double, c_size_t, c_uint32, create_string_buffer

from . import _arrays, _lib
from ._handle import Handle, out_handle
from ._progress import Progress
from .errors import check, invalid
from .examples import keywords_for
from .grid import Grid
from .inputs import GridInputs
from .options import generate_kwargs, relax_kwargs, relax_struct
from .options import generate_struct as _generate_struct
from .quality import GridWarning, Quality, RelaxReport, Report


class GridResult(Handle):
    """Everything `generate` produced. The arrays are copied out at once; the handle stays
    open for `grid()` until `close()` (or the end of a `with` block, or GC).

    - `nodes`: (x, y, z) per node ((N, 3) numpy array when numpy is installed);
    - `cells`: lists of 3 or 4 node indices, counter-clockwise;
    - `lines`: triples `a v b` of grid lines;
    - `cell_q`: q per cell; `vertex_delta`: delta per node, degrees, None where undefined;
    - `quality`: the summary (Quality); `report`: the counts and relaxations (Report);
    - `warnings`: what is worth a look (folded or poor cells, nodes off the surface, a missed
      edge length, a step limit), a list of GridWarning (`kind`, `code`, `message`); empty for a
      clean grid. A grid with warnings is still a result, not an error.
    """

    _free_name = "sg_grid_result_free"
    _what = "grid result"

    def __init__(self, ptr):
        super().__init__(ptr)
        lib, p = _lib.lib(), self._p
        self.nodes = _arrays.points(_arrays.two_call(lib.sg_grid_result_nodes, p, c_double), 3)
        self.cells = _arrays.index_rows(
            _arrays.two_call(lib.sg_grid_result_cells, p, c_uint32), 4, strip_pad=True)
        self.lines = _arrays.index_rows(_arrays.two_call(lib.sg_grid_result_lines, p, c_uint32), 3)
        self.cell_q = _arrays.scalars(_arrays.two_call(lib.sg_grid_result_cell_q, p, c_double))
        self.vertex_delta = _arrays.scalars(
            _arrays.two_call(lib.sg_grid_result_vertex_delta, p, c_double), nan_as_none=True)
        s = _lib.sg_quality_summary()
        check(lib.sg_grid_result_get_summary(p, byref(s)))
        self.quality = Quality._from_summary(s, self.cell_q, self.vertex_delta)
        r = _lib.sg_generate_report()
        check(lib.sg_grid_result_get_report(p, byref(r)))
        self.report = Report._from(r)
        self.warnings = _warnings(lib, p)
        assert lib.sg_grid_result_node_count(p) == len(self.nodes)
        assert lib.sg_grid_result_cell_count(p) == len(self.cells)

    @property
    def node_count(self):
        return len(self.nodes)

    @property
    def cell_count(self):
        return len(self.cells)

    def grid(self):
        """The final grid as a Grid handle (for `relax` or `evaluate`)."""
        out = out_handle()
        check(_lib.lib().sg_grid_result_grid(self._p, byref(out)))
        return Grid(out.value)

    def __repr__(self):
        q = self.quality
        return (f"<springgrid.GridResult {q.node_count} nodes, {q.cell_count} cells, "
                f"q_mean {q.q_mean}, delta_mean {q.delta_mean}>")


def _warnings(lib, p):
    """The result's warnings, each message read with the two-call pattern."""
    out = []
    for i in range(lib.sg_grid_result_warning_count(p)):
        code, needed = c_uint32(), c_size_t()
        check(lib.sg_grid_result_warning(p, i, byref(code), None, 0, byref(needed)))
        buf = create_string_buffer(needed.value)
        check(lib.sg_grid_result_warning(p, i, byref(code), buf, needed.value, byref(needed)))
        kind = lib.sg_warning_name(code.value).decode()
        out.append(GridWarning(kind, code.value, buf.value.decode("utf-8", "replace")))
    return out


def _generate(surface, *, pattern, n, m, edge_length, corners, size_control, lines, line_pair,
             phase, rho, lscm_pins, node_adjustment_iterations, topology, ring_grid_edge, sides, k_g,
             k_f, k_v, k_s, k_c, k_p, drag, f_g, k_fair, strict_surface, strict_curves,
             strict_points, max_iterations, tolerance, mass, time_step, solver, remove_at_most,
             keep_above, triangle_keep_above, remove_ears, ear_keep_above, cut_corners, trims,
             anchors, input_tolerance, planar, uniform, progress=None):
    """Runs the whole method on a four-sided patch or a ring (`sg_generate_with`); returns a
    GridResult.

    Every keyword's default is the library's (`springgrid.defaults()`, read from
    `sg_generate_options_default()` and `sg_grid_inputs_default()` at import). Size: `n`
    lines x `m` polylines, or a target mean `edge_length` (model units) when given.
    `pattern` "m1".."m4"; `line_pair` "auto"/"first"/"second"; `phase`
    "auto"/"rising"/"falling"; `lines` "blended"/"straight"; `corners` four boundary vertex
    indices or None (detected); `lscm_pins` two vertex indices or None. `topology` "auto"
    (one boundary loop is a patch, two a ring), "patch", "ring" or "three-sided"; `ring_grid_edge` the factor
    on `k_g` of a ring's uniform-length pull. `sides` groups the boundary curves into four
    sides (paper 7.2): four counts, or `(counts, first)`; it replaces `corners`. `planar`: a
    planarity tolerance for M1/M2 quads, None for off. `uniform` (issue 15): uniform member
    lengths, one lattice of equal cells over a conformal map of the surface cut by its
    boundary (every interior node regular); the cone it was laid on is
    `GridResult.report.uniform_turn` and `uniform_beta`; with it on, `line_pair`, `phase`,
    `lines`, `rho`, `size_control` and `planar` must keep their defaults (InvalidArgument
    otherwise, naming them). The spring
    coefficients, strictness,
    `tolerance`, `mass` and `time_step` apply to both relaxations, and so does `solver`
    when given ("multilevel", "verlet", the paper's, or "projective", experimental; None,
    the default, keeps the library's: Verlet for node adjustment's steps, multilevel for
    the final relaxation); `max_iterations` is the final relaxation's step limit and
    `node_adjustment_iterations` the first's.

    `trims`: Trim loops on the untrimmed surface (a bare list of points is a hole). The grid
    is generated untrimmed, filtered (stage "filtering", Eqs. 18-19, thresholds
    `remove_at_most`, `keep_above`, `triangle_keep_above`, `remove_ears`, `ear_keep_above`,
    `cut_corners`) and relaxed with its new boundary held on the loops. `anchors`: points (or
    Anchor with a `node=(row, col)`), each holding a node. `input_tolerance`: how far a trim
    point or an anchor may be from the surface, model units; 0 means twice the mesh's mean
    edge length.

    `progress(stage_name, iteration, residual)` is called at each stage start and after
    each relaxation step; returning False cancels (Cancelled). An exception raised in it (also
    KeyboardInterrupt) cancels the run and is re-raised here.

    Raises InvalidArgument (options, NaN or miscounted inputs), InvalidGeometry (the surface,
    a trim off the surface or crossing, an anchor too far, trims that leave no cell), Failed
    (diverged), Cancelled.
    """
    kw = dict(locals())
    for k in ("surface", "progress", "trims", "anchors", "input_tolerance"):
        del kw[k]
    o = _generate_struct(kw)
    inputs = GridInputs(trims, anchors, input_tolerance)
    return _run(surface, o, inputs, progress)


def _run(surface, options, inputs, progress):
    """`sg_generate_with` with a filled options struct and GridInputs."""
    cb = Progress(progress)
    out = out_handle()
    with cb:
        status = _lib.lib().sg_generate_with(surface._p, byref(options), byref(inputs.struct),
                                             cb.c_fn, None, byref(out))
    if status == _lib.OK and (cb.interrupted or cb.exception is not None):  # drop it, no leak
        _lib.lib().sg_grid_result_free(out)
    cb.finish(status)
    return GridResult(out.value)


_generate.__kwdefaults__ = {**generate_kwargs(), "progress": None}


def generate(surface, **keywords):
    example = getattr(surface, "_example", None)
    if example is not None:
        keywords = {**keywords_for(example, set(keywords)), **keywords}
    return _generate(surface, **keywords)


generate.__signature__ = inspect.signature(_generate)
generate.__doc__ = _generate.__doc__.replace(
    "\n    Every keyword's default is the library's", """
    On a built-in example's surface (`Surface.example(name)`) the size, `pattern`, `topology`,
    `corners` and `trims` not given are the example's own (`example_defaults(name)`, from the
    library), so `generate(Surface.example(name))` is the command line's `springgrid generate
    --example name`, bit for bit.

    Every other keyword's default is the library's""", 1)


def _curves(curves):
    if not curves:
        return None, None, 0
    pts, counts = [], []
    for i, c in enumerate(curves):
        buf, k = _arrays.flat_doubles(c, 3, f"curves[{i}]")
        pts.extend(buf)
        counts.append(k)
    return (c_double * len(pts))(*pts), (c_size_t * len(counts))(*counts), len(counts)


def relax(surface, grid, *, curves=None, node_curve=None, points=None, progress=None, k_g,
          k_f, k_v, k_s, k_c, k_p, drag, f_g, k_fair, strict_surface, strict_curves,
          strict_points, max_iterations, tolerance, mass, time_step, solver):
    """Relaxes a copy of `grid` as a spring net on `surface` (`sg_relax`).

    `curves`: polylines (lists of (x, y, z)); `node_curve`: per node the index of its curve
    or None (all nodes, or None for no curve constraints); `points`: {node: (x, y, z)}.
    `solver`: "multilevel" (the default), "verlet" (the paper's) or "projective" (experimental).
    Keyword defaults are `sg_relax_options_default()`'s. Returns (Grid, RelaxReport).
    """
    kw = {k: v for k, v in locals().items()
          if k not in ("surface", "grid", "curves", "node_curve", "points", "progress")}
    o = relax_struct(kw)
    cpts, ccounts, ncurves = _curves(curves)
    nc_buf, nc_len = None, 0
    if node_curve is not None:
        nc = [_lib.NO_NODE if v is None else v for v in node_curve]
        nc_buf, nc_len = _arrays.flat_indices(nc, 1, "node_curve")
    pn, pt, npts = None, None, 0
    if points:
        items = sorted(points.items())
        pn, npts = _arrays.flat_indices([k for k, _ in items], 1, "points")
        pt, k = _arrays.flat_doubles([v for _, v in items], 3, "points")
        if k != npts:
            raise invalid("points: one (x, y, z) per node")
    cons = _lib.sg_constraints(
        _arrays.ptr(cpts, c_double), _arrays.ptr(ccounts, c_size_t), ncurves,
        _arrays.ptr(nc_buf, c_uint32), nc_len, _arrays.ptr(pn, c_uint32),
        _arrays.ptr(pt, c_double), npts)
    cb = Progress(progress)
    out = out_handle()
    report = _lib.sg_relax_report()
    with cb:
        status = _lib.lib().sg_relax(surface._p, grid._p, byref(cons), byref(o), cb.c_fn, None,
                                     byref(out), byref(report))
    if status == _lib.OK and (cb.interrupted or cb.exception is not None):  # drop it, no leak
        _lib.lib().sg_grid_free(out)
    cb.finish(status)
    return Grid(out.value), RelaxReport._from(report)


relax.__kwdefaults__ = {
    **relax_kwargs(_lib.lib().sg_relax_options_default()),
    "curves": None, "node_curve": None, "points": None, "progress": None,
}

del ctypes
