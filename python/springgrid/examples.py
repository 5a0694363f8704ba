"""The built-in examples' own defaults, read from the library (`sg_example_*`), so that
`generate(Surface.example(name))` gives the command line's `springgrid generate --example
name` grid, bit for bit: the example's edge length, pattern, topology, corners and trims."""

from __future__ import annotations

from ctypes import POINTER, byref, c_char_p, c_double, c_size_t, c_uint32

from . import _arrays, _lib
from .errors import check
from .inputs import Trim
from .options import _name

# The sg_example_* functions of the header's example.rs block. They belong in
# _lib.PROTOTYPES; declared here (and added to it, so `_lib.load()` declares them too) while
# _lib.py is being reworked for the wheel.
PROTOTYPES = {
    "sg_example_count": (c_uint32, []),
    "sg_example_name": (c_char_p, [c_uint32]),
    "sg_example_from_name": (_lib._S, [c_char_p, POINTER(c_uint32)]),
    "sg_example_generate_options": (
        _lib._S, [c_uint32, c_size_t, c_size_t, POINTER(_lib.sg_generate_options)]),
    "sg_example_trim_points": (_lib._S, [c_uint32, _lib._PD, c_size_t, _lib._PZ]),
    "sg_example_trim_loop_sizes": (_lib._S, [c_uint32, _lib._PU, c_size_t, _lib._PZ]),
    "sg_example_trim_kinds": (_lib._S, [c_uint32, _lib._PU, c_size_t, _lib._PZ]),
}
for _k, _v in PROTOTYPES.items():
    _lib.PROTOTYPES.setdefault(_k, _v)
if _lib._lib is not None:  # loaded before this module: declare on it too
    _lib._declare(_lib._lib)

#: Keywords of `generate` an example gives its own value.
EXAMPLE_KEYWORDS = ("n", "m", "edge_length", "pattern", "topology", "corners", "trims")


def example_names():
    """Every built-in example's name, by number (`sg_example_count`, `sg_example_name`)."""
    lib = _lib.lib()
    return [lib.sg_example_name(i).decode() for i in range(lib.sg_example_count())]


def example_number(name):
    """The library's number of the example `name` (`sg_example_from_name`); InvalidArgument,
    listing them all, for an unknown name."""
    n = c_uint32()
    check(_lib.lib().sg_example_from_name(str(name).encode(), byref(n)))
    return n.value


def example_defaults(name, nu=None, nv=None):
    """The `generate` keywords the example `name` takes by default, from the library
    (`sg_example_generate_options`, `sg_example_trim_*`): `edge_length` (or `n`, `m`),
    `pattern`, `topology`, `corners` (on the mesh `Surface.example(name, nu, nv)` gives; None
    for a ring or the three-sided dome) and `trims` (a list of Trim, None for none). The rest
    of `generate`'s keywords keep the library's defaults."""
    lib = _lib.lib()
    number = example_number(name)
    g = _lib.sg_generate_options()
    check(lib.sg_example_generate_options(number, nu or 0, nv or 0, byref(g)))
    d = {}
    if g.size == _lib.SIZES["edge_length"]:
        d["edge_length"] = g.edge_length
    else:
        d["n"], d["m"] = g.n, g.m
    d["pattern"] = _name(_lib.PATTERNS, g.pattern)
    d["topology"] = _name(_lib.TOPOLOGIES, g.topology)
    d["corners"] = tuple(g.corners.vertices) if g.corners.given else None
    points = list(_arrays.two_call(lib.sg_example_trim_points, number, c_double))
    sizes = list(_arrays.two_call(lib.sg_example_trim_loop_sizes, number, c_uint32))
    kinds = list(_arrays.two_call(lib.sg_example_trim_kinds, number, c_uint32))
    trims, at = [], 0
    for size, kind in zip(sizes, kinds):
        loop = [tuple(points[3 * i:3 * i + 3]) for i in range(at, at + size)]
        trims.append(Trim(loop, _name(_lib.TRIM_KINDS, kind)))
        at += size
    d["trims"] = trims or None
    return d


def keywords_for(example, given):
    """The example's defaults (`example` = (name, nu, nv)) for the keywords not in `given`:
    a size, corners or sides given by the caller replaces the example's."""
    d = example_defaults(*example)
    if given & {"n", "m", "edge_length"}:
        for k in ("n", "m", "edge_length"):
            d.pop(k, None)
    if "sides" in given:
        d.pop("corners", None)
    return {k: v for k, v in d.items() if k not in given}
