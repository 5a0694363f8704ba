"""Arrays in and out: the two-call pattern, and conversion from/to Python sequences or numpy.

numpy is optional: `np` is None when it is not installed (tests set it to None to force the
plain-Python path). Outputs are numpy arrays when `np` is set, lists of tuples otherwise.
"""

from __future__ import annotations

import ctypes
import math
import numbers
from ctypes import byref, c_double, c_size_t, c_uint32

from . import _lib
from .errors import check, invalid

try:  # optional dependency
    import numpy as np
except ImportError:  # pragma: no cover - depends on the environment
    np = None


def two_call(fn, handle, ctype, *extra):
    """Copies an array out of `handle` with `fn(handle, *extra, buf, len, &needed)`.

    Asks the size with a NULL buffer, then fills a buffer of exactly that size.
    """
    needed = c_size_t()
    check(fn(handle, *extra, None, 0, byref(needed)))
    buf = (ctype * needed.value)()
    check(fn(handle, *extra, buf, needed.value, byref(needed)))
    return buf


def _is_ndarray(x):
    return np is not None and isinstance(x, np.ndarray)


def flat_doubles(values, width, what):
    """`values` (rows of `width` numbers, a flat list, or an array) as a ctypes double array.

    Returns (buffer, row_count). Raises InvalidArgument on a ragged or wrong-width input.
    """
    if _is_ndarray(values):
        a = np.ascontiguousarray(values, dtype=np.float64)
        if a.ndim == 2 and a.shape[1] != width or a.ndim not in (1, 2) or a.size % width:
            raise invalid(f"{what} must have shape (N, {width}) or ({width}*N,), got {a.shape}")
        flat = a.ravel()
        buf = (c_double * flat.size).from_buffer_copy(flat.tobytes())
        return buf, flat.size // width
    flat = []
    values = list(values)
    if values and isinstance(values[0], numbers.Real):
        for v in values:
            if not isinstance(v, numbers.Real):
                raise invalid(f"{what}: mixed numbers and rows")
            flat.append(float(v))
        if len(flat) % width:
            raise invalid(f"{what}: a flat list needs a multiple of {width} numbers, got {len(flat)}")
    else:
        for i, row in enumerate(values):
            row = list(row)
            if len(row) != width:
                raise invalid(f"{what}[{i}] has {len(row)} numbers, expected {width}")
            flat.extend(float(v) for v in row)
    return (c_double * len(flat))(*flat), len(flat) // width


def _index(v, what):
    if isinstance(v, bool) or not isinstance(v, numbers.Integral):
        raise invalid(f"{what}: index {v!r} is not an integer")
    v = int(v)
    if not 0 <= v <= _lib.NO_NODE:
        raise invalid(f"{what}: index {v} is out of range (0 to 2**32 - 1)")
    return v


def flat_indices(values, width, what, pad_from=None):
    """Rows of `width` indices (or a flat list) as a ctypes uint32 array; returns (buffer, rows).

    With `pad_from`, rows of `pad_from` .. `width` entries are accepted and padded with
    SG_NO_NODE (triangles in a 4-wide cell array).
    """
    lo = width if pad_from is None else pad_from
    if _is_ndarray(values):
        values = values.tolist()
    values = list(values)
    flat = []
    if values and isinstance(values[0], numbers.Integral) and not isinstance(values[0], bool):
        if len(values) % width:
            raise invalid(f"{what}: a flat list needs a multiple of {width} indices, got {len(values)}")
        flat = [_index(v, what) for v in values]
    else:
        for i, row in enumerate(values):
            row = list(row)
            if not lo <= len(row) <= width:
                want = f"{width}" if lo == width else f"{lo} to {width}"
                raise invalid(f"{what}[{i}] has {len(row)} indices, expected {want}")
            flat.extend(_index(v, what) for v in row)
            flat.extend([_lib.NO_NODE] * (width - len(row)))
    return (c_uint32 * len(flat))(*flat), len(flat) // width


def points(buf, width):
    """A double buffer as rows of `width`: numpy (N, width) or a list of tuples."""
    if np is not None:
        return np.frombuffer(buf, dtype=np.float64).reshape(-1, width).copy()
    vals = list(buf)
    return [tuple(vals[i : i + width]) for i in range(0, len(vals), width)]


def index_rows(buf, width, strip_pad=False):
    """A uint32 buffer as lists of `width` ints; `strip_pad` drops SG_NO_NODE padding."""
    vals = list(buf)
    rows = [vals[i : i + width] for i in range(0, len(vals), width)]
    if strip_pad:
        rows = [[v for v in r if v != _lib.NO_NODE] for r in rows]
    return rows


def scalars(buf, nan_as_none=False):
    """A double buffer as a numpy array (NaN kept) or a list (NaN -> None with `nan_as_none`)."""
    if np is not None and not nan_as_none:
        return np.frombuffer(buf, dtype=np.float64).copy()
    vals = list(buf)
    if nan_as_none:
        vals = [None if math.isnan(v) else v for v in vals]
    return vals


def ptr(buf, ctype):
    """A ctypes pointer to `buf` (None for None)."""
    return None if buf is None else ctypes.cast(buf, ctypes.POINTER(ctype))
