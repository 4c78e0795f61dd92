"""Exceptions: one class per failing ``evd_status``, all derived from `EvdError`.

::

    EvdError                      any failure reported by the library (.status, .message)
    ├── InvalidInputError         also a ValueError
    │   ├── NonFiniteError        EVD_ERR_NON_FINITE: a NaN or infinite coordinate or radius
    │   ├── NegativeRadiusError   EVD_ERR_NEGATIVE_RADIUS
    │   └── InvalidOptionsError   EVD_ERR_INVALID_OPTIONS (e.g. grid_cell < 0)
    ├── TooLargeError             EVD_ERR_TOO_LARGE: too many balls, or out of memory
    ├── DegenerateError           EVD_ERR_DEGENERATE: the predicates cannot decide the input
    ├── InternalError             EVD_ERR_INTERNAL: a bug in evd (or a caught panic)
    └── NullPointerError          EVD_ERR_NULL_POINTER: a bug in these bindings

The message is the library's ``evd_last_error()`` of the calling thread, read right after the
failing call. Argument checks done in Python (the shape of ``balls``, an index out of range, a
closed diagram) raise the ordinary ValueError, TypeError or IndexError instead.
"""

from . import _ffi


class EvdError(Exception):
    """A failure reported by the evd library.

    Attributes: ``status`` (the ``evd_status`` value, an int) and ``message`` (the library's
    ``evd_last_error()`` text).
    """

    status = None

    def __init__(self, message, status=None):
        super().__init__(message)
        self.message = message
        if status is not None:
            self.status = status


class InvalidInputError(EvdError, ValueError):
    """The input balls or options were rejected."""


class NonFiniteError(InvalidInputError):
    status = _ffi.ERR_NON_FINITE


class NegativeRadiusError(InvalidInputError):
    status = _ffi.ERR_NEGATIVE_RADIUS


class InvalidOptionsError(InvalidInputError):
    status = _ffi.ERR_INVALID_OPTIONS


class TooLargeError(EvdError):
    status = _ffi.ERR_TOO_LARGE


class DegenerateError(EvdError):
    status = _ffi.ERR_DEGENERATE


class InternalError(EvdError):
    status = _ffi.ERR_INTERNAL


class NullPointerError(EvdError):
    status = _ffi.ERR_NULL_POINTER


_BY_STATUS = {
    cls.status: cls
    for cls in (
        NonFiniteError,
        NegativeRadiusError,
        InvalidOptionsError,
        TooLargeError,
        DegenerateError,
        InternalError,
        NullPointerError,
    )
}


def check(status):
    """Raises the exception for a failing ``evd_status``; returns None for EVD_OK.

    Must be called on the thread that made the failing call, before any other evd call.
    """
    if status == _ffi.OK:
        return
    lib = _ffi.lib()
    message = lib.evd_last_error().decode("utf-8", "replace")
    if not message:
        message = lib.evd_status_message(status).decode("utf-8", "replace")
    cls = _BY_STATUS.get(status)
    if cls is None:
        raise EvdError(f"unknown evd_status {status}: {message}", status)
    raise cls(message)
