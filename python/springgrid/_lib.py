"""Loading libspringgrid and its ctypes prototypes: a mirror of include/springgrid.h.

Every struct below copies the header's field order and types exactly (size_t -> c_size_t,
bool -> c_bool, uint32_t -> c_uint32); `SG_ABI_VERSION` is checked at load, so a library
whose layouts differ is refused rather than misread.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import sys
from ctypes import (
    CFUNCTYPE,
    POINTER,
    Structure,
    c_bool,
    c_char,
    c_char_p,
    c_double,
    c_int,
    c_int32,
    c_size_t,
    c_uint32,
    c_void_p,
)

#: The header's `SG_ABI_VERSION`: the layouts below are those of this version.
ABI_VERSION = 5
#: `SG_NO_NODE` (`UINT32_MAX`): a triangle's fourth cell entry, "no curve".
NO_NODE = 0xFFFFFFFF
#: `SG_EXAMPLE_MAX_RESOLUTION`.
EXAMPLE_MAX_RESOLUTION = 2000

# Statuses (`sg_status`), fixed numbers.
OK = 0
NULL_POINTER = 1
INVALID_ARGUMENT = 2
INVALID_GEOMETRY = 3
BUFFER_TOO_SMALL = 4
CANCELLED = 5
FAILED = 6
PANIC = 7

PATTERNS = {"m1": 1, "m2": 2, "m3": 3, "m4": 4}
PHASES = {"auto": 0, "rising": 1, "falling": 2}
LINE_PAIRS = {"auto": 0, "first": 1, "second": 2}
SIZES = {"counts": 0, "edge_length": 1}
LINES = {"straight": 0, "blended": 1}
SOLVERS = {"verlet": 0, "projective": 1, "multilevel": 2}  # ABI 3
STAGES = {
    0: "parameterization",
    1: "initial_grid",
    2: "node_adjustment",
    3: "connection",
    4: "relaxation",
    5: "quality",
    6: "filtering",  # ABI 2: after connection, before relaxation
    7: "planarity",  # ABI 4: after relaxation, only with planar
}
EXAMPLES = {"patch": 0, "waist": 1, "sunvalley": 2, "seven-sided": 3, "three-sided": 4}
TOPOLOGIES = {"auto": 0, "patch": 1, "ring": 2, "three-sided": 3}
TRIM_KINDS = {"hole": 0, "outline": 1}
# SG_WARNING_* (ABI 4), by the names sg_warning_name gives them
WARNINGS = {"folded-cells": 1, "poor-cells": 2, "off-surface": 3, "edge-length": 4, "step-limit": 5,
            "corner-cap": 6, "planarity": 7}


class LibraryNotFound(OSError):
    """libspringgrid could not be loaded; the message lists every place that was tried."""


# --- structs (header order) -------------------------------------------------------------


class sg_connect_options(Structure):
    _fields_ = [("pattern", c_uint32), ("phase", c_uint32)]


class sg_filter_options(Structure):
    _fields_ = [
        ("remove_at_most", c_double),
        ("keep_above", c_double),
        ("triangle_keep_above", c_double),
        ("remove_ears", c_bool),
        ("ear_keep_above", c_double),
        ("cut_corners", c_bool),
    ]


class sg_side_grouping(Structure):
    _fields_ = [
        ("counts", c_uint32 * 4),
        ("first", c_uint32),
    ]


class sg_grid_inputs(Structure):
    _fields_ = [
        ("trim_points", POINTER(c_double)),
        ("trim_point_count", c_size_t),
        ("trim_loop_sizes", POINTER(c_uint32)),
        ("trim_kinds", POINTER(c_uint32)),
        ("trim_loop_count", c_size_t),
        ("anchor_points", POINTER(c_double)),
        ("anchor_nodes", POINTER(c_uint32)),
        ("anchor_count", c_size_t),
        ("tolerance", c_double),
    ]


class sg_corners(Structure):
    _fields_ = [("given", c_bool), ("vertices", c_uint32 * 4)]


class sg_lscm_options(Structure):
    _fields_ = [("pins_given", c_bool), ("pins", c_uint32 * 2)]


class sg_spring_coefficients(Structure):
    _fields_ = [
        ("k_g", c_double),
        ("k_f", c_double),
        ("k_v", c_double),
        ("k_s", c_double),
        ("k_c", c_double),
        ("k_p", c_double),
        ("drag", c_double),
        ("f_g", c_double),
        ("k_fair", c_double),
    ]


class sg_strictness(Structure):
    _fields_ = [("surface", c_bool), ("curves", c_bool), ("points", c_bool)]


class sg_relax_options(Structure):
    _fields_ = [
        ("coefficients", sg_spring_coefficients),
        ("strict", sg_strictness),
        ("max_iterations", c_size_t),
        ("tolerance", c_double),
        ("mass", c_double),
        ("time_step", c_double),
        ("solver", c_uint32),  # ABI 3
    ]


class sg_generate_options(Structure):
    _fields_ = [
        ("size", c_uint32),
        ("n", c_size_t),
        ("m", c_size_t),
        ("edge_length", c_double),
        ("corners", sg_corners),
        ("line_pair", c_uint32),
        ("pattern", c_uint32),
        ("phase", c_uint32),
        ("rho", c_double),
        ("lines", c_uint32),
        ("size_control", c_bool),
        ("lscm", sg_lscm_options),
        ("node_adjustment", sg_relax_options),
        ("relaxation", sg_relax_options),
        ("topology", c_uint32),  # ABI 2
        ("ring_grid_edge", c_double),
        ("filter", sg_filter_options),
        ("sides", sg_side_grouping),
        ("max_nodes", c_size_t),  # ABI 3
        ("planar", c_double),  # planar quads (issue 15)
        ("uniform", c_bool),  # ABI 5: uniform member lengths (issue 15)
    ]


class sg_quality_summary(Structure):
    _fields_ = [
        ("node_count", c_size_t),
        ("cell_count", c_size_t),
        ("triangle_count", c_size_t),
        ("quad_count", c_size_t),
        ("invalid_cells", c_size_t),
        ("folded_quads", c_size_t),
        ("q_mean", c_double),
        ("q_std", c_double),
        ("q_min", c_double),
        ("q_max", c_double),
        ("interior_vertices", c_size_t),
        ("regular_vertices", c_size_t),
        ("singular_vertices", c_size_t),
        ("boundary_vertices", c_size_t),
        ("non_evaluable_vertices", c_size_t),
        ("isolated_nodes", c_size_t),
        ("delta_mean", c_double),
        ("delta_max", c_double),
        ("edge_count", c_size_t),
        ("edge_length_mean", c_double),
        ("edge_length_std", c_double),
        ("edge_length_min", c_double),
        ("edge_length_max", c_double),
    ]


class sg_relax_report(Structure):
    _fields_ = [
        ("iterations", c_size_t),
        ("residual", c_double),
        ("converged", c_bool),
        ("mass", c_double),
        ("time_step", c_double),
        ("hit_step_limit", c_bool),  # ABI 3
    ]


class sg_generate_report(Structure):
    _fields_ = [
        ("n", c_size_t),
        ("m", c_size_t),
        ("line_pair", c_uint32),
        ("phase", c_uint32),
        ("pattern", c_uint32),
        ("node_adjustment", sg_relax_report),
        ("relaxation", sg_relax_report),
        ("lscm_angle_distortion", c_double),
        ("topology", c_uint32),  # ABI 2
        ("warnings", c_size_t),  # ABI 3
        ("uniform_turn", c_int32),  # ABI 5: the uniform lattice's cone, 0 when off
        ("uniform_beta", c_double),  # ABI 5: 0 when uniform is off
    ]


class sg_initial_grid_options(Structure):
    _fields_ = [
        ("n", c_size_t),
        ("m", c_size_t),
        ("rho", c_double),
        ("line_pair", c_uint32),
        ("corners", sg_corners),
        ("lines", c_uint32),
    ]


class sg_constraints(Structure):
    _fields_ = [
        ("curve_points", POINTER(c_double)),
        ("curve_point_counts", POINTER(c_size_t)),
        ("curve_count", c_size_t),
        ("node_curve", POINTER(c_uint32)),
        ("node_curve_count", c_size_t),
        ("point_nodes", POINTER(c_uint32)),
        ("point_targets", POINTER(c_double)),
        ("point_count", c_size_t),
    ]


class sg_example_info(Structure):
    _fields_ = [
        ("default_nu", c_size_t),
        ("default_nv", c_size_t),
        ("default_edge_length", c_double),
        ("corners", c_uint32 * 4),
    ]


#: `sg_progress_fn`
sg_progress_fn = CFUNCTYPE(c_bool, c_void_p, c_uint32, c_size_t, c_double)

_H = c_void_p  # every opaque handle
_S = c_int  # sg_status (a C enum)
_PD, _PU, _PZ = POINTER(c_double), POINTER(c_uint32), POINTER(c_size_t)

# name: (restype, argtypes); every function of the header.
PROTOTYPES = {
    # library
    "sg_version": (c_char_p, []),
    "sg_abi_version": (c_uint32, []),
    "sg_status_name": (c_char_p, [c_uint32]),
    "sg_last_error_message": (_S, [POINTER(c_char), c_size_t, _PZ]),
    # options
    "sg_spring_coefficients_default": (sg_spring_coefficients, []),
    "sg_relax_options_default": (sg_relax_options, []),
    "sg_lscm_options_default": (sg_lscm_options, []),
    "sg_initial_grid_options_default": (sg_initial_grid_options, []),
    "sg_connect_options_default": (sg_connect_options, []),
    "sg_generate_options_default": (sg_generate_options, []),
    "sg_filter_options_default": (sg_filter_options, []),
    "sg_grid_inputs_default": (sg_grid_inputs, []),
    # surface
    "sg_surface_new": (_S, [_PD, c_size_t, _PU, c_size_t, POINTER(_H)]),
    "sg_example_surface": (_S, [c_uint32, c_size_t, c_size_t, POINTER(_H)]),
    "sg_example_get_info": (_S, [c_uint32, c_size_t, c_size_t, POINTER(sg_example_info)]),
    "sg_surface_vertex_count": (c_size_t, [_H]),
    "sg_surface_triangle_count": (c_size_t, [_H]),
    "sg_surface_boundary_loop_count": (c_size_t, [_H]),
    "sg_surface_positions": (_S, [_H, _PD, c_size_t, _PZ]),
    "sg_surface_triangles": (_S, [_H, _PU, c_size_t, _PZ]),
    "sg_surface_patch_corners": (_S, [_H, POINTER(sg_corners), _PU]),
    "sg_surface_free": (None, [_H]),
    # LSCM
    "sg_lscm": (_S, [_H, POINTER(sg_lscm_options), POINTER(_H)]),
    "sg_parameterization_uv": (_S, [_H, _PD, c_size_t, _PZ]),
    "sg_parameterization_pins": (_S, [_H, _PU]),
    "sg_parameterization_free": (None, [_H]),
    "sg_angle_distortion": (_S, [_H, _PD, c_size_t, _PD, _PD]),
    # initial grid
    "sg_initial_grid_new": (
        _S,
        [_H, _PD, c_size_t, POINTER(sg_initial_grid_options), POINTER(_H)],
    ),
    "sg_initial_grid_rows": (c_size_t, [_H]),
    "sg_initial_grid_cols": (c_size_t, [_H]),
    "sg_initial_grid_positions": (_S, [_H, _PD, c_size_t, _PZ]),
    "sg_initial_grid_side": (_S, [_H, c_uint32, _PD, c_size_t, _PZ]),
    "sg_initial_grid_free": (None, [_H]),
    # connection
    "sg_connect": (
        _S,
        [_PD, c_size_t, c_size_t, c_bool, POINTER(sg_connect_options), POINTER(_H)],
    ),
    # grid
    "sg_grid_new": (_S, [_PD, c_size_t, _PU, c_size_t, _PU, c_size_t, POINTER(_H)]),
    "sg_grid_node_count": (c_size_t, [_H]),
    "sg_grid_cell_count": (c_size_t, [_H]),
    "sg_grid_line_count": (c_size_t, [_H]),
    "sg_grid_nodes": (_S, [_H, _PD, c_size_t, _PZ]),
    "sg_grid_cells": (_S, [_H, _PU, c_size_t, _PZ]),
    "sg_grid_lines": (_S, [_H, _PU, c_size_t, _PZ]),
    "sg_grid_matrix_nodes": (_S, [_H, _PU, c_size_t, _PZ]),
    "sg_grid_free": (None, [_H]),
    # relaxation
    "sg_relax": (
        _S,
        [
            _H,
            _H,
            POINTER(sg_constraints),
            POINTER(sg_relax_options),
            sg_progress_fn,
            c_void_p,
            POINTER(_H),
            POINTER(sg_relax_report),
        ],
    ),
    # quality
    "sg_evaluate": (_S, [_H, POINTER(_H)]),
    "sg_quality_get_summary": (_S, [_H, POINTER(sg_quality_summary)]),
    "sg_quality_cell_q": (_S, [_H, _PD, c_size_t, _PZ]),
    "sg_quality_vertex_delta": (_S, [_H, _PD, c_size_t, _PZ]),
    "sg_quality_free": (None, [_H]),
    # pipeline
    "sg_generate": (
        _S,
        [_H, POINTER(sg_generate_options), sg_progress_fn, c_void_p, POINTER(_H)],
    ),
    "sg_generate_with": (
        _S,
        [
            _H,
            POINTER(sg_generate_options),
            POINTER(sg_grid_inputs),
            sg_progress_fn,
            c_void_p,
            POINTER(_H),
        ],
    ),
    "sg_grid_result_node_count": (c_size_t, [_H]),
    "sg_grid_result_cell_count": (c_size_t, [_H]),
    "sg_grid_result_nodes": (_S, [_H, _PD, c_size_t, _PZ]),
    "sg_grid_result_cells": (_S, [_H, _PU, c_size_t, _PZ]),
    "sg_grid_result_lines": (_S, [_H, _PU, c_size_t, _PZ]),
    "sg_grid_result_cell_q": (_S, [_H, _PD, c_size_t, _PZ]),
    "sg_grid_result_vertex_delta": (_S, [_H, _PD, c_size_t, _PZ]),
    "sg_grid_result_get_summary": (_S, [_H, POINTER(sg_quality_summary)]),
    "sg_grid_result_get_report": (_S, [_H, POINTER(sg_generate_report)]),
    "sg_grid_result_grid": (_S, [_H, POINTER(_H)]),
    "sg_grid_result_warning_count": (c_size_t, [_H]),  # ABI 3
    "sg_grid_result_warning": (
        _S,
        [_H, c_size_t, POINTER(c_uint32), POINTER(c_char), c_size_t, _PZ],
    ),
    "sg_warning_name": (c_char_p, [c_uint32]),
    "sg_grid_result_free": (None, [_H]),
    # filtering (ABI 2)
    "sg_filter": (
        _S,
        [
            _H,
            _PD,
            c_size_t,
            _PD,
            c_size_t,
            _PU,
            _PU,
            c_size_t,
            c_double,
            POINTER(sg_filter_options),
            POINTER(_H),
        ],
    ),
    "sg_filter_result_grid": (_S, [_H, POINTER(_H)]),
    "sg_filter_result_node_origin": (_S, [_H, _PU, c_size_t, _PZ]),
    "sg_filter_result_trim_loops": (_S, [_H, _PU, c_size_t, _PZ]),
    "sg_filter_result_ratios": (_S, [_H, _PD, c_size_t, _PZ]),
    "sg_filter_result_free": (None, [_H]),
}

# The schedule (`sg_schedule_*`): its structs and prototypes live in `_schedule_lib.py`.
from ._schedule_lib import SCHEDULE_PROTOTYPES, sg_schedule_options, sg_schedule_summary  # noqa: E402,F401

PROTOTYPES.update(SCHEDULE_PROTOTYPES)


def _names():
    if sys.platform == "darwin":
        return ["libspringgrid.dylib"]
    if sys.platform == "win32":
        return ["springgrid.dll"]
    return ["libspringgrid.so"]


def candidates(env=None, package_dir=None, find_library=None, system_names=None):
    """The places searched, in order, as (description, path-or-name) pairs.

    The arguments replace the environment, the package folder, `ctypes.util.find_library`
    and the plain loader names (for tests).
    """
    env = os.environ if env is None else env
    find_library = find_library or ctypes.util.find_library
    package_dir = package_dir or os.path.dirname(os.path.abspath(__file__))
    out = [(f"next to the package: {os.path.join(package_dir, n)}", os.path.join(package_dir, n))
           for n in _names()]
    lib = env.get("SPRINGGRID_LIB")
    if lib:
        out.append((f"SPRINGGRID_LIB={lib}", lib))
    else:
        out.append(("SPRINGGRID_LIB (not set)", None))
    found = find_library("springgrid")
    if found:
        out.append((f"ctypes.util.find_library('springgrid') -> {found}", found))
    else:
        out.append(("ctypes.util.find_library('springgrid') (found nothing)", None))
    for n in _names() if system_names is None else system_names:
        out.append((f"system loader path: {n}", n))
    return out


def load(env=None, package_dir=None, find_library=None, system_names=None):
    """Finds, loads and checks libspringgrid; raises LibraryNotFound listing every place tried."""
    tried = []
    for what, where in candidates(env, package_dir, find_library, system_names):
        if where is None:
            tried.append(what)
            continue
        if os.sep in where and not os.path.exists(where):
            tried.append(f"{what} (no such file)")
            continue
        try:
            lib = ctypes.CDLL(where)
        except OSError as e:
            tried.append(f"{what} ({e})")
            continue
        _declare(lib)
        abi = lib.sg_abi_version()
        if abi != ABI_VERSION:
            raise LibraryNotFound(
                f"{where} has ABI version {abi}, this package needs {ABI_VERSION}: "
                "install a matching libspringgrid or a matching package"
            )
        return lib
    raise LibraryNotFound(
        "libspringgrid not found; build it with `cargo build --release -p springgrid-ffi` and "
        "set SPRINGGRID_LIB to target/release/" + _names()[0] + ", or install a springgrid "
        "wheel, which carries the library (python/packaging/build_wheel.sh). Looked in:\n  "
        + "\n  ".join(tried)
    )


def _declare(lib):
    for name, (restype, argtypes) in PROTOTYPES.items():
        f = getattr(lib, name)
        f.restype = restype
        f.argtypes = argtypes


_lib = None


def lib():
    """The loaded library (loaded on first use)."""
    global _lib
    if _lib is None:
        _lib = load()
    return _lib
