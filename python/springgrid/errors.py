"""Exceptions: one class per `sg_status`, carrying the native last-error text."""

from __future__ import annotations

import ctypes

from . import _lib


class SpringGridError(Exception):
    """A springgrid call failed. `status` is the `sg_status` number, `message` the native text."""

    status = _lib.FAILED

    def __init__(self, status, message):
        super().__init__(f"{status_name(status)}: {message}")
        self.status = status
        self.message = message


class NullPointer(SpringGridError):
    """SG_NULL_POINTER: a required argument was missing (or a handle was already closed)."""


class InvalidArgument(SpringGridError, ValueError):
    """SG_INVALID_ARGUMENT: an option, count, index or array shape is out of range."""


class InvalidGeometry(SpringGridError, ValueError):
    """SG_INVALID_GEOMETRY: the surface (or a stage on it) is unusable; the message says how to fix it."""


class BufferTooSmall(SpringGridError):
    """SG_BUFFER_TOO_SMALL: a bug in this package (the two-call pattern was not followed)."""


class Cancelled(SpringGridError):
    """SG_CANCELLED: the progress callback returned False; nothing was produced."""


class Failed(SpringGridError, RuntimeError):
    """SG_FAILED: the relaxation diverged or the solver failed."""


class Panic(SpringGridError, RuntimeError):
    """SG_PANIC: a springgrid bug; please report it with the message. The library stays usable."""


class ClosedError(NullPointer, ValueError):
    """The handle was closed (`close()` or the end of a `with` block) and cannot be used."""

    def __init__(self, what):
        super().__init__(_lib.NULL_POINTER, f"this {what} is closed")


_BY_STATUS = {
    _lib.NULL_POINTER: NullPointer,
    _lib.INVALID_ARGUMENT: InvalidArgument,
    _lib.INVALID_GEOMETRY: InvalidGeometry,
    _lib.BUFFER_TOO_SMALL: BufferTooSmall,
    _lib.CANCELLED: Cancelled,
    _lib.FAILED: Failed,
    _lib.PANIC: Panic,
}


def status_name(status):
    """`sg_status_name`: "SG_OK", ..., "SG_UNKNOWN_STATUS"."""
    return _lib.lib().sg_status_name(status).decode()


def last_error_message():
    """`sg_last_error_message`: the calling thread's last native error text ("" before any)."""
    lib = _lib.lib()
    needed = ctypes.c_size_t()
    lib.sg_last_error_message(None, 0, ctypes.byref(needed))
    buf = ctypes.create_string_buffer(needed.value)
    lib.sg_last_error_message(buf, needed.value, ctypes.byref(needed))
    return buf.value.decode("utf-8", "replace")


def error(status, message=None):
    """The exception for `status`, with the native last error unless `message` is given."""
    cls = _BY_STATUS.get(status, SpringGridError)
    return cls(status, last_error_message() if message is None else message)


def check(status):
    """Raises the matching exception unless `status` is SG_OK."""
    if status != _lib.OK:
        raise error(status)


def invalid(message):
    """A Python-side argument error, raised before anything reaches the library."""
    return InvalidArgument(_lib.INVALID_ARGUMENT, message)
