"""The progress callback: a Python function behind `sg_progress_fn`, safe to raise from."""

from __future__ import annotations

import signal
import threading

from . import _lib
from .errors import error


class Progress:
    """Wraps `progress(stage_name, iteration, residual) -> bool | None` as a C callback.

    Every exception of `progress` is caught in the callback (none may cross into the
    library), cancels the run, and is re-raised by `finish` after the call returned.

    Ctrl-C: Python would raise KeyboardInterrupt at the callback's first bytecode, before any
    `try`, where ctypes can only print and drop it. So while the native call runs (`with`
    block, main thread, default SIGINT handler only) SIGINT just sets a flag; the callback,
    always installed, sees it at the next step and cancels, and `finish` raises
    KeyboardInterrupt.
    """

    def __init__(self, progress):
        if progress is not None and not callable(progress):
            raise TypeError("progress must be callable or None")
        self.progress = progress
        self.exception = None
        self.interrupted = False
        self._old_handler = None
        self.c_fn = _lib.sg_progress_fn(self._call)

    def _on_sigint(self, signum, frame):
        self.interrupted = True

    def __enter__(self):
        if (threading.current_thread() is threading.main_thread()
                and signal.getsignal(signal.SIGINT) is signal.default_int_handler):
            self._old_handler = signal.signal(signal.SIGINT, self._on_sigint)
        return self

    def __exit__(self, *exc):
        if self._old_handler is not None:
            signal.signal(signal.SIGINT, self._old_handler)
            self._old_handler = None

    def _call(self, _user_data, stage, iteration, residual):
        try:
            if self.interrupted:
                raise KeyboardInterrupt
            if self.progress is None:
                return True
            go_on = self.progress(_lib.STAGES.get(stage, str(stage)), iteration, residual)
            return go_on is None or bool(go_on)
        except BaseException as e:  # noqa: BLE001 - re-raised by finish()
            self.exception = e
            return False

    def finish(self, status):
        """Raises the callback's exception (or KeyboardInterrupt), else the status's error."""
        if self.exception is not None:
            e, self.exception = self.exception, None
            raise e
        if self.interrupted:  # Ctrl-C after the last callback: the result is dropped
            raise KeyboardInterrupt
        if status != _lib.OK:
            raise error(status)
