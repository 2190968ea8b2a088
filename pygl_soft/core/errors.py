"""The GL error flag and the internal signal that sets it.

Mesa's entry points validate every argument before they change any state and
record the first error with ``_mesa_error`` (``src/mesa/main/errors.c``).
Here an implementation raises :class:`GLErrorSignal` during validation; the
entry wrapper (:mod:`pygl_soft.core.entry`) catches it and records the code,
so an invalid call can never half-apply.
"""
from __future__ import annotations

from . import enums as E

ERROR_NAMES = {
    E.GL_NO_ERROR: "GL_NO_ERROR",
    E.GL_INVALID_ENUM: "GL_INVALID_ENUM",
    E.GL_INVALID_VALUE: "GL_INVALID_VALUE",
    E.GL_INVALID_OPERATION: "GL_INVALID_OPERATION",
    E.GL_STACK_OVERFLOW: "GL_STACK_OVERFLOW",
    E.GL_STACK_UNDERFLOW: "GL_STACK_UNDERFLOW",
    E.GL_OUT_OF_MEMORY: "GL_OUT_OF_MEMORY",
    E.GL_INVALID_FRAMEBUFFER_OPERATION: "GL_INVALID_FRAMEBUFFER_OPERATION",
}


class GLErrorSignal(Exception):
    """Raised inside an entry point to record a GL error and return.

    Parameters
    ----------
    code : int
        The GL error code (``GL_INVALID_ENUM`` and so on).
    message : str
        What was wrong, in Mesa's style (``"glTexParameter(param)"``).
    """

    def __init__(self, code: int, message: str = ""):
        super().__init__(f"{ERROR_NAMES.get(code, hex(code))}: {message}")
        self.code = code
        self.message = message


def invalid_enum(message: str = "") -> GLErrorSignal:
    """Return a ``GL_INVALID_ENUM`` signal."""
    return GLErrorSignal(E.GL_INVALID_ENUM, message)


def invalid_value(message: str = "") -> GLErrorSignal:
    """Return a ``GL_INVALID_VALUE`` signal."""
    return GLErrorSignal(E.GL_INVALID_VALUE, message)


def invalid_operation(message: str = "") -> GLErrorSignal:
    """Return a ``GL_INVALID_OPERATION`` signal."""
    return GLErrorSignal(E.GL_INVALID_OPERATION, message)
