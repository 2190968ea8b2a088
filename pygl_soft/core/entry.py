"""The wrapper every public GL entry point goes through.

It finds the current context, records the call in the context's call log
(so the reference device can replay it on Mesa), runs the implementation and
turns a :class:`~pygl_soft.core.errors.GLErrorSignal` into the recorded GL
error, as ``_mesa_error`` does. A Python exception (bad client data, which GL
leaves undefined) propagates and the call is dropped from the log.
"""
from __future__ import annotations

import functools

import numpy as np

from .errors import GLErrorSignal

_current = None


def current_context():
    """Return the current :class:`~pygl_soft.core.context.Context`.

    Raises
    ------
    RuntimeError
        If no context was made current with :func:`pygl_soft.create_context`.
    """
    if _current is None:
        raise RuntimeError("no current pygl_soft context: call pygl_soft.create_context() first")
    return _current


def make_current(ctx) -> None:
    """Make ``ctx`` the context that GL calls act on (``None`` releases it)."""
    global _current
    _current = ctx


def _snapshot(value):
    """Copy a call argument so later changes by the caller do not alter the log."""
    if isinstance(value, np.ndarray):
        return value.copy()
    if isinstance(value, (bytearray, memoryview)):
        return bytes(value)
    if isinstance(value, list):
        return [_snapshot(v) for v in value]
    return value


def entry(default=None, record=True):
    """Decorate ``impl(ctx, *args)`` as the public GL entry point ``impl.__name__``.

    Parameters
    ----------
    default : object
        What the entry point returns when it records a GL error.
    record : bool
        Whether the call is appended to the context's call log.
    """

    def wrap(impl):
        name = impl.__name__

        @functools.wraps(impl)
        def gl_call(*args):
            ctx = current_context()
            if record:
                ctx.call_log.append((name, tuple(_snapshot(a) for a in args)))
            try:
                return impl(ctx, *args)
            except GLErrorSignal as signal:
                ctx.record_error(signal.code, f"{name}: {signal.message}")
                return default
            except BaseException:
                if record:
                    ctx.call_log.pop()
                raise

        gl_call.gl_name = name
        return gl_call

    return wrap
