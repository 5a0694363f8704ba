"""Surfaces (`sg_surface`) and their LSCM parameterization (`sg_parameterization`)."""

from __future__ import annotations

from ctypes import byref, c_double, c_uint32
from dataclasses import dataclass

from . import _arrays, _lib
from ._handle import Handle, out_handle
from .errors import check, invalid
from .examples import example_number
from .options import corners_struct, enum, lscm_struct


@dataclass(frozen=True)
class ExampleInfo:
    """`sg_example_info`: default resolution and edge length, corners at the asked resolution."""

    default_nu: int
    default_nv: int
    default_edge_length: float
    corners: tuple


def _resolution(v, what):
    if v is None:
        return 0
    if isinstance(v, bool) or not isinstance(v, int) or v < 0:
        raise invalid(f"{what} must be a non-negative integer or None, got {v!r}")
    return v


def example_info(name="patch", nu=None, nv=None):
    """`sg_example_get_info` of the built-in example `name` (any of `example_names()`; a ring's
    and the three-sided dome's corners are all NO_NODE)."""
    info = _lib.sg_example_info()
    check(_lib.lib().sg_example_get_info(
        example_number(name), _resolution(nu, "nu"), _resolution(nv, "nv"),
        byref(info)))
    return ExampleInfo(info.default_nu, info.default_nv, info.default_edge_length,
                       tuple(info.corners))


class Surface(Handle):
    """A validated triangle mesh (`sg_surface`): a four-sided patch (one boundary loop) or a
    ring (two).

    Use as a context manager or call `close()` to free it now; results made from it stay
    valid after it is closed.
    """

    _free_name = "sg_surface_free"
    _what = "surface"
    #: (name, nu, nv) of a built-in example's surface, else None.
    _example = None

    @classmethod
    def from_mesh(cls, positions, triangles):
        """A surface from `positions` ((x, y, z) rows, a flat list or an (N, 3) array, model
        units) and `triangles` (rows of 3 vertex indices, counter-clockwise, 0-based).

        Raises InvalidGeometry (with the mesh check's message) for NaN coordinates, indices
        out of range, non-manifold or closed meshes; InvalidArgument for wrong shapes.
        """
        pos, nv = _arrays.flat_doubles(positions, 3, "positions")
        tri, nt = _arrays.flat_indices(triangles, 3, "triangles")
        out = out_handle()
        check(_lib.lib().sg_surface_new(
            _arrays.ptr(pos, c_double), nv, _arrays.ptr(tri, c_uint32), nt, byref(out)))
        return cls(out.value)

    @classmethod
    def example(cls, name="patch", nu=None, nv=None):
        """A built-in example (any of `example_names()`: "patch", "waist", the Sun Valley ring
        "sunvalley", "seven-sided", "three-sided", ...; a trimmed one such as "patch-hole" is
        its untrimmed surface) meshed into `2 nu nv` triangles (None: the example's default
        resolution).

        The surface remembers its example: `generate(surface)` then takes the example's own
        edge length, pattern, topology, corners and trims (`example_defaults(name, nu, nv)`),
        as the command line does, for every keyword not given."""
        number = example_number(name)
        out = out_handle()
        check(_lib.lib().sg_example_surface(
            number, _resolution(nu, "nu"), _resolution(nv, "nv"), byref(out)))
        surface = cls(out.value)
        surface._example = (str(name), nu, nv)
        return surface

    @property
    def vertex_count(self):
        return _lib.lib().sg_surface_vertex_count(self._p)

    @property
    def triangle_count(self):
        return _lib.lib().sg_surface_triangle_count(self._p)

    @property
    def boundary_loop_count(self):
        return _lib.lib().sg_surface_boundary_loop_count(self._p)

    @property
    def positions(self):
        """Vertex positions: (N, 3) numpy array or a list of (x, y, z)."""
        return _arrays.points(
            _arrays.two_call(_lib.lib().sg_surface_positions, self._p, c_double), 3)

    @property
    def triangles(self):
        """Triangles as lists of 3 vertex indices."""
        return _arrays.index_rows(
            _arrays.two_call(_lib.lib().sg_surface_triangles, self._p, c_uint32), 3)

    def patch_corners(self, corners=None):
        """The four corner vertices in loop order (`sg_surface_patch_corners`)."""
        c = corners_struct(corners)
        out = (c_uint32 * 4)()
        check(_lib.lib().sg_surface_patch_corners(self._p, byref(c), out))
        return tuple(out)

    def lscm(self, pins=None):
        """The LSCM parameterization (`sg_lscm`); `pins` two vertex indices or None."""
        o = lscm_struct(pins)
        out = out_handle()
        check(_lib.lib().sg_lscm(self._p, byref(o), byref(out)))
        return Parameterization(out.value)

    def __repr__(self):
        if self.closed:
            return "<springgrid.Surface closed>"
        return f"<springgrid.Surface {self.vertex_count} vertices, {self.triangle_count} triangles>"


class Parameterization(Handle):
    """An LSCM map (`sg_parameterization`): one (u, v) per surface vertex."""

    _free_name = "sg_parameterization_free"
    _what = "parameterization"

    @property
    def uv(self):
        return _arrays.points(
            _arrays.two_call(_lib.lib().sg_parameterization_uv, self._p, c_double), 2)

    @property
    def pins(self):
        out = (c_uint32 * 2)()
        check(_lib.lib().sg_parameterization_pins(self._p, out))
        return tuple(out)


def flatten(surface, pins=None):
    """The surface's LSCM parameter-plane points, one (u, v) per vertex, model units."""
    with surface.lscm(pins) as p:
        return p.uv


def angle_distortion(surface, uv):
    """(largest, mean) |3D angle - uv angle| over all triangle corners, radians."""
    buf, n = _arrays.flat_doubles(uv, 2, "uv")
    mx, mean = c_double(), c_double()
    check(_lib.lib().sg_angle_distortion(
        surface._p, _arrays.ptr(buf, c_double), n, byref(mx), byref(mean)))
    return mx.value, mean.value
