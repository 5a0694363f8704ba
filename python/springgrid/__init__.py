"""springgrid: regular, fluent triangular and quadrilateral grids on free-form surfaces for
grid-shell roofs, over libspringgrid's C ABI (ctypes; numpy and rhino3dm optional).

    with springgrid.Surface.example("patch") as s:
        r = springgrid.generate(s, edge_length=2.4)
    print(r.quality.q_mean, r.quality.delta_mean)

Rings (two boundary loops) are gridded as rings; `generate(..., trims=[Trim(points, "hole")],
anchors=[point])` trims the grid and holds nodes at points.
"""

from ._lib import ABI_VERSION, NO_NODE, LibraryNotFound
from ._lib import lib as _load
from .errors import (
    BufferTooSmall,
    Cancelled,
    ClosedError,
    Failed,
    InvalidArgument,
    InvalidGeometry,
    NullPointer,
    Panic,
    SpringGridError,
    last_error_message,
    status_name,
)
from .grid import Grid, InitialGrid, connect, evaluate, initial_grid
from .examples import example_defaults, example_names, example_number
from .filtering import FilterResult, filter_grid
from .inputs import Anchor, Trim
from .options import defaults, options_defaults
from .pipeline import GridResult, generate, relax
from .quality import GridWarning, Quality, RelaxReport, Report
from .schedule import Schedule, schedule
from .surface import ExampleInfo, Parameterization, Surface, angle_distortion, example_info, flatten

__version__ = "0.1.0"


def library_version():
    """`sg_version()`: the loaded library's version, "x.y.z"."""
    return _load().sg_version().decode()


def abi_version():
    """`sg_abi_version()` of the loaded library (equal to ABI_VERSION, checked at load)."""
    return _load().sg_abi_version()


def library_path():
    """The file the library was loaded from."""
    return _load()._name


__all__ = [
    "ABI_VERSION", "NO_NODE", "LibraryNotFound", "SpringGridError", "NullPointer",
    "InvalidArgument", "InvalidGeometry", "BufferTooSmall", "Cancelled", "Failed", "Panic",
    "ClosedError", "last_error_message", "status_name", "Surface", "Parameterization",
    "ExampleInfo", "example_info", "example_names", "example_number", "example_defaults", "flatten", "angle_distortion", "InitialGrid", "initial_grid",
    "Grid", "connect", "evaluate", "GridResult", "generate", "relax", "Trim", "Anchor",
    "FilterResult", "filter_grid", "Quality", "Report", "GridWarning", "Schedule", "schedule",
    "RelaxReport", "defaults", "options_defaults", "library_version", "abi_version", "library_path",
]
