"""Owning wrappers of opaque handles: freed exactly once, by `close()`, a `with` block or GC."""

from __future__ import annotations

import ctypes
import weakref

from . import _lib
from .errors import ClosedError


class Handle:
    """Owns one native handle. `close()` frees it now; otherwise the garbage collector does.

    `weakref.finalize` runs at most once, so `close()` twice, `close()` then GC, or a
    `with` block then `close()` never free twice. Using a closed handle raises ClosedError.
    """

    _free_name = ""  # the sg_*_free function
    _what = "handle"

    def __init__(self, ptr):
        if not ptr:
            raise ValueError("a NULL handle")
        self._ptr = ctypes.c_void_p(ptr)
        self._finalizer = weakref.finalize(self, getattr(_lib.lib(), self._free_name), ptr)

    @property
    def _p(self):
        """The native pointer; ClosedError once closed."""
        if self._ptr is None:
            raise ClosedError(self._what)
        return self._ptr

    @property
    def closed(self):
        return self._ptr is None

    def close(self):
        """Frees the native handle now; calling it again does nothing."""
        self._ptr = None
        self._finalizer()

    def __enter__(self):
        if self._ptr is None:
            raise ClosedError(self._what)
        return self

    def __exit__(self, *exc):
        self.close()


def out_handle():
    """A `sg_thing *` out-parameter."""
    return ctypes.c_void_p()
