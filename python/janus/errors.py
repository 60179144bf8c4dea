"""Failures as exceptions: one ``JanusError`` subclass per ``janus_status``.

A failed library call raises the subclass of its status, whose message is
the status's (``janus_status_message``) and the library's detail of the
failure (``janus_last_error_message``, e.g. which particles overlap).
Arguments the C ABI cannot see wrong (an array of the wrong length, shape or
type, an unknown option) are refused by this package before any call, with
the status the library gives that kind of failure and a detail naming the
argument. ``JanusError.detail`` holds the detail alone.
"""

from __future__ import annotations

import ctypes
from typing import Dict, Optional, Type

from . import _abi
from ._library import lib


class JanusError(Exception):
    """A failure: ``status`` (a ``JANUS_STATUS_*`` value, ``None`` for a scene
    run), ``message`` (the status's meaning) and ``detail`` (what failed)."""

    status: Optional[int] = None

    def __init__(self, detail: str, message: Optional[str] = None) -> None:
        if message is None and self.status is not None:
            message = lib().janus_status_message(self.status).decode()
        self.message = message or ""
        self.detail = detail
        super().__init__(f"{self.message}: {detail}" if self.message else detail)


class NullPointerError(JanusError):
    status = _abi.JANUS_STATUS_NULL_POINTER


class BadStructSizeError(JanusError):
    status = _abi.JANUS_STATUS_BAD_STRUCT_SIZE


class PanicError(JanusError):
    """A bug inside the library, caught at its boundary; the handle is poisoned."""

    status = _abi.JANUS_STATUS_PANIC


class BufferTooSmallError(JanusError):
    status = _abi.JANUS_STATUS_BUFFER_TOO_SMALL


class BadPointCountError(JanusError, ValueError):
    status = _abi.JANUS_STATUS_BAD_POINT_COUNT


class NoParticlesError(JanusError, ValueError):
    status = _abi.JANUS_STATUS_NO_PARTICLES


class LengthMismatchError(JanusError, ValueError):
    status = _abi.JANUS_STATUS_LENGTH_MISMATCH


class NonFiniteError(JanusError, ValueError):
    status = _abi.JANUS_STATUS_NON_FINITE


class NonPositiveError(JanusError, ValueError):
    status = _abi.JANUS_STATUS_NON_POSITIVE


class InvalidParameterError(JanusError, ValueError):
    status = _abi.JANUS_STATUS_INVALID_PARAMETER


class OverlapError(JanusError):
    """Particles overlap or touch (a step: retry with a smaller ``dt``)."""

    status = _abi.JANUS_STATUS_OVERLAP


class NoConvergenceError(JanusError):
    status = _abi.JANUS_STATUS_NO_CONVERGENCE


class ThreadPoolError(JanusError):
    status = _abi.JANUS_STATUS_THREAD_POOL


class OutOfMemoryError(JanusError, MemoryError):
    status = _abi.JANUS_STATUS_OUT_OF_MEMORY


class ReentrantError(JanusError):
    """A call into a handle that is inside another call (e.g. from its own flow)."""

    status = _abi.JANUS_STATUS_REENTRANT


class CallbackFailedError(JanusError):
    """A caller's callback reported a failure (``janus_gmres_checked``'s
    matrix-vector product returned non-zero)."""

    status = _abi.JANUS_STATUS_CALLBACK_FAILED


class SceneError(JanusError):
    """A scene run failed: ``exit_code`` 2 (nothing ran: a bad scene, arguments
    or checkpoint) or 1 (the run failed after it began); ``detail`` is the
    runner's message."""

    def __init__(self, detail: str, exit_code: int) -> None:
        self.exit_code = exit_code
        super().__init__(detail, message=f"the scene runner exited with {exit_code}")


ERRORS: Dict[int, Type[JanusError]] = {
    cls.status: cls
    for cls in JanusError.__subclasses__()
    if cls.status is not None
}
"""The exception class of every failure status."""


def last_error_message() -> str:
    """The library's detail of the last failure on this thread, however long."""
    n = lib().janus_last_error_message(None, 0)
    buf = ctypes.create_string_buffer(n + 1)
    lib().janus_last_error_message(buf, n + 1)
    return buf.value.decode(errors="replace")


def check(status: int) -> None:
    """Raises the exception of ``status`` with the library's detail, unless
    it is ``JANUS_STATUS_OK``."""
    if status == _abi.JANUS_STATUS_OK:
        return
    cls = ERRORS.get(status)
    detail = last_error_message()
    if cls is None:
        raise JanusError(detail, lib().janus_status_message(status).decode())
    raise cls(detail)
