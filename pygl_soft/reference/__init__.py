"""The Mesa reference device: the same GL calls, on real Mesa llvmpipe.

:func:`open_mesa` creates (once per process) a headless compatibility
context on llvmpipe and returns the PyOpenGL ``OpenGL.GL`` module bound to it,
with PyOpenGL's own error checking off so that ``glGetError`` sees every
error just as the application would in C.
"""
from __future__ import annotations

from .egl import EGLContext, MesaUnavailable

__all__ = ["open_mesa", "fresh_mesa", "MesaUnavailable"]

_state = {}


def open_mesa():
    """Return ``OpenGL.GL`` acting on a current llvmpipe context.

    Raises
    ------
    MesaUnavailable
        If Mesa's EGL, llvmpipe, or PyOpenGL cannot be loaded; the message
        says which Debian packages to install.
    """
    if "gl" in _state:
        _state["egl"].make_current()
        return _state["gl"]
    egl = EGLContext()
    try:
        import OpenGL

        OpenGL.ERROR_CHECKING = False
        import OpenGL.GL as gl
    except ImportError as exc:  # pragma: no cover - depends on the install
        raise MesaUnavailable(f"PyOpenGL is not installed ({exc}); install pygl-soft[reference]") from exc
    renderer = gl.glGetString(gl.GL_RENDERER) or b""
    if b"llvmpipe" not in renderer:
        raise MesaUnavailable(f"the EGL context is not llvmpipe but {renderer!r}")
    _state.update(egl=egl, gl=gl)
    return gl


def fresh_mesa():
    """Replace the process's Mesa context by a new one (all GL state at defaults).

    Returns
    -------
    module
        ``OpenGL.GL``, now acting on the new context.
    """
    gl = open_mesa()
    _state["egl"].release()
    _state["egl"] = EGLContext()
    return gl
