"""Option defaults, read from the library's `sg_*_options_default()` (never hard-coded here),
and the conversion of keyword arguments into the options structs."""

from __future__ import annotations

import ctypes
import math

from . import _lib
from .errors import invalid

COEFFICIENTS = ("k_g", "k_f", "k_v", "k_s", "k_c", "k_p", "drag", "f_g", "k_fair")
_RELAX_SCALARS = ("tolerance", "mass", "time_step")
#: The fields of `sg_filter_options` (paper Eqs. 18-19), keywords of `generate` and `filter_grid`.
FILTER = ("remove_at_most", "keep_above", "triangle_keep_above", "remove_ears", "ear_keep_above",
          "cut_corners")
_FILTER_BOOLS = ("remove_ears", "cut_corners")


def struct_dict(s):
    """A ctypes struct as nested dicts and lists."""
    out = {}
    for name, _ in s._fields_:
        v = getattr(s, name)
        if isinstance(v, ctypes.Structure):
            v = struct_dict(v)
        elif isinstance(v, ctypes.Array):
            v = list(v)
        elif isinstance(v, ctypes._Pointer):  # the defaults' arrays are all NULL
            v = None if not v else v
        out[name] = v
    return out


def _name(table, value):
    return next(k for k, v in table.items() if v == value)


def options_defaults():
    """Every `sg_*_options_default()` of the loaded library, as nested dicts."""
    lib = _lib.lib()
    return {
        "spring_coefficients": struct_dict(lib.sg_spring_coefficients_default()),
        "relax": struct_dict(lib.sg_relax_options_default()),
        "lscm": struct_dict(lib.sg_lscm_options_default()),
        "initial_grid": struct_dict(lib.sg_initial_grid_options_default()),
        "connect": struct_dict(lib.sg_connect_options_default()),
        "generate": struct_dict(lib.sg_generate_options_default()),
        "filter": struct_dict(lib.sg_filter_options_default()),
        "grid_inputs": struct_dict(lib.sg_grid_inputs_default()),
    }


def relax_kwargs(r):
    """Keyword defaults of a relaxation from a `sg_relax_options`."""
    d = {k: getattr(r.coefficients, k) for k in COEFFICIENTS}
    d.update(
        strict_surface=r.strict.surface,
        strict_curves=r.strict.curves,
        strict_points=r.strict.points,
        max_iterations=r.max_iterations,
        solver=_name(_lib.SOLVERS, r.solver),
    )
    d.update({k: getattr(r, k) for k in _RELAX_SCALARS})
    return d


def filter_kwargs(f):
    """Keyword defaults of the filter from a `sg_filter_options`."""
    return {k: getattr(f, k) for k in FILTER}


def fill_filter(f, kw):
    """Sets the fields of `sg_filter_options` `f` from the keywords (`FILTER`)."""
    for k in FILTER:
        if k in _FILTER_BOOLS:
            setattr(f, k, bool(kw[k]))
        else:
            setattr(f, k, float(kw[k]))


def filter_struct(kw):
    f = _lib.lib().sg_filter_options_default()
    fill_filter(f, kw)
    return f


def generate_kwargs():
    """The keyword defaults of `generate`, from `sg_generate_options_default()`."""
    g = _lib.lib().sg_generate_options_default()
    d = {
        "pattern": _name(_lib.PATTERNS, g.pattern),
        "n": g.n,
        "m": g.m,
        "edge_length": None,
        "corners": None,
        "size_control": g.size_control,
        "lines": _name(_lib.LINES, g.lines),
        "line_pair": _name(_lib.LINE_PAIRS, g.line_pair),
        "phase": _name(_lib.PHASES, g.phase),
        "rho": g.rho,
        "lscm_pins": None,
        "node_adjustment_iterations": g.node_adjustment.max_iterations,
        "topology": _name(_lib.TOPOLOGIES, g.topology),
        "ring_grid_edge": g.ring_grid_edge,
        "sides": None,
        "planar": None,
        "uniform": bool(g.uniform),
    }
    d.update(relax_kwargs(g.relaxation))
    # One solver for both relaxations when given; None keeps each stage's own default
    # (Verlet for node adjustment's 100 steps, multilevel for the final relaxation).
    d["solver"] = None
    d.update(filter_kwargs(g.filter))
    d.update(trims=None, anchors=None,
             input_tolerance=_lib.lib().sg_grid_inputs_default().tolerance)
    return d


def defaults(of="generate"):
    """The library's defaults as keyword arguments: of `generate` (the default), of "relax" or
    of "filter" (`filter_grid`'s thresholds).

    The raw options structs are `options_defaults()`.
    """
    if of == "generate":
        return generate_kwargs()
    if of == "relax":
        return relax_kwargs(_lib.lib().sg_relax_options_default())
    if of == "filter":
        return filter_kwargs(_lib.lib().sg_filter_options_default())
    raise invalid(f"defaults of 'generate', 'relax' or 'filter', not {of!r}")


def enum(table, value, what):
    try:
        return table[str(value).lower()]
    except KeyError:
        raise invalid(f"unknown {what} {value!r}; expected one of {', '.join(table)}") from None


def corners_struct(corners):
    c = _lib.sg_corners()
    if corners is not None:
        corners = list(corners)
        if len(corners) != 4:
            raise invalid(f"corners must be 4 vertex indices, got {len(corners)}")
        c.given = True
        for i, v in enumerate(corners):
            if not isinstance(v, int) or not 0 <= v < _lib.NO_NODE:
                raise invalid(f"corner {v!r} is not a vertex index")
            c.vertices[i] = v
    return c


def lscm_struct(pins):
    o = _lib.lib().sg_lscm_options_default()
    if pins is not None:
        pins = list(pins)
        if len(pins) != 2 or not all(isinstance(p, int) and 0 <= p < _lib.NO_NODE for p in pins):
            raise invalid(f"pins must be 2 vertex indices, got {pins!r}")
        o.pins_given = True
        o.pins[0], o.pins[1] = pins
    return o


def _count(v, what):
    if isinstance(v, bool) or not isinstance(v, int) or v < 0:
        raise invalid(f"{what} must be a non-negative integer, got {v!r}")
    return v


def fill_relax(r, base, kw):
    """Sets the fields of `sg_relax_options` `r` whose keyword differs from `base` (defaults)."""
    for k in COEFFICIENTS:
        if kw[k] != base[k]:
            setattr(r.coefficients, k, float(kw[k]))
    for k in ("surface", "curves", "points"):
        if kw["strict_" + k] != base["strict_" + k]:
            setattr(r.strict, k, bool(kw["strict_" + k]))
    if kw["max_iterations"] != base["max_iterations"]:
        r.max_iterations = _count(kw["max_iterations"], "max_iterations")
    if kw["solver"] != base["solver"]:
        r.solver = enum(_lib.SOLVERS, kw["solver"], "solver")
    for k in _RELAX_SCALARS:
        if kw[k] != base[k]:
            setattr(r, k, float(kw[k]))


def relax_struct(kw):
    r = _lib.lib().sg_relax_options_default()
    fill_relax(r, relax_kwargs(r), kw)
    return r


def generate_struct(kw):
    """A `sg_generate_options` from `generate`'s keywords: the library defaults, overridden."""
    g = _lib.lib().sg_generate_options_default()
    if kw["edge_length"] is not None:
        g.size = _lib.SIZES["edge_length"]
        g.edge_length = float(kw["edge_length"])
    else:
        g.size = _lib.SIZES["counts"]
    g.n = _count(kw["n"], "n")
    g.m = _count(kw["m"], "m")
    g.corners = corners_struct(kw["corners"])
    g.line_pair = enum(_lib.LINE_PAIRS, kw["line_pair"], "line_pair")
    g.pattern = enum(_lib.PATTERNS, kw["pattern"], "pattern")
    g.phase = enum(_lib.PHASES, kw["phase"], "phase")
    g.rho = float(kw["rho"])
    g.lines = enum(_lib.LINES, kw["lines"], "lines")
    g.size_control = bool(kw["size_control"])
    g.lscm = lscm_struct(kw["lscm_pins"])
    g.topology = enum(_lib.TOPOLOGIES, kw["topology"], "topology")
    g.ring_grid_edge = float(kw["ring_grid_edge"])
    # Planar quads (M1, M2): the tolerance, None for off.
    g.planar = 0.0 if kw["planar"] is None else float(kw["planar"])
    # Uniform member lengths (issue 15): one lattice of equal cells over a conformal map.
    g.uniform = bool(kw["uniform"])
    sides = kw["sides"]
    if sides is not None:
        counts, first = (sides, 0) if len(sides) == 4 else sides
        if len(counts) != 4:
            raise invalid(f"sides: four curve counts (or (counts, first)), not {sides!r}")
        for k, c in enumerate(counts):
            g.sides.counts[k] = _count(c, "sides")
        g.sides.first = _count(first, "sides first")
    fill_filter(g.filter, kw)
    base = relax_kwargs(g.relaxation)
    solver = kw["solver"]
    kw = dict(kw, solver=base["solver"])
    fill_relax(g.relaxation, base, kw)
    # The coefficients and strictness apply to both relaxations; node adjustment keeps its
    # own step limit (and solver, unless one is given for both).
    na = dict(kw, max_iterations=kw["node_adjustment_iterations"],
              solver=_name(_lib.SOLVERS, g.node_adjustment.solver))
    fill_relax(g.node_adjustment, dict(relax_kwargs(g.node_adjustment), **{
        k: base[k] for k in base if k not in ("max_iterations", "solver")}), na)
    if solver is not None:
        g.relaxation.solver = g.node_adjustment.solver = enum(_lib.SOLVERS, solver, "solver")
    return g


def nan_none(x):
    return None if isinstance(x, float) and math.isnan(x) else x
