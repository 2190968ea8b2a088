"""The Mesa reference device: the same GL calls, on real Mesa llvmpipe.

:func:`open_mesa` creates (once per process) a headless compatibility
context on llvmpipe and returns the PyOpenGL ``OpenGL.GL`` module bound to it,
with PyOpenGL's own error checking off so that ``glGetError`` sees every
error just as the application would in C.
"""
from __future__ import annotations

from .egl import EGLContext, MesaUnavailable

__all__ = ["open_mesa", "fresh_mesa", "replay", "MesaUnavailable"]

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


def fresh_mesa(width: int = 64, height: int = 64):
    """Replace the process's Mesa context by a new one (all GL state at defaults).

    The surfaceless platform has no window, so the new context draws into a
    framebuffer object standing in for the default framebuffer: RGBA8 colour
    and 24-bit depth (with 8-bit stencil), ``width`` x ``height``, bound for
    drawing and reading, viewport set to it. Texture and sampler names are
    not affected (framebuffers and renderbuffers are other namespaces).

    Returns
    -------
    module
        ``OpenGL.GL``, now acting on the new context.
    """
    gl = open_mesa()
    gl.glFinish()
    # Old contexts are kept, not destroyed, so that nothing a retired context
    # still references is freed under llvmpipe (about 2.4 MB each, measured).
    # This was a first suspect for rare fuzzer crashes, whose cause turned out
    # to be a Mesa bug (GL_TEXTURE_BASE_LEVEL >= 15, docs/mesa-behaviour.md).
    _state.setdefault("retired", []).append(_state["egl"])
    _state["egl"] = EGLContext()
    attach_window(gl, width, height)
    return gl


def attach_window(gl, width: int, height: int) -> None:
    """Bind an RGBA8 + D24S8 framebuffer object as the context's "window"."""
    fbo = gl.glGenFramebuffers(1)
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbo)
    color, depth = gl.glGenRenderbuffers(2)
    gl.glBindRenderbuffer(gl.GL_RENDERBUFFER, color)
    gl.glRenderbufferStorage(gl.GL_RENDERBUFFER, gl.GL_RGBA8, width, height)
    gl.glFramebufferRenderbuffer(gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0, gl.GL_RENDERBUFFER, color)
    gl.glBindRenderbuffer(gl.GL_RENDERBUFFER, depth)
    gl.glRenderbufferStorage(gl.GL_RENDERBUFFER, gl.GL_DEPTH24_STENCIL8, width, height)
    gl.glFramebufferRenderbuffer(gl.GL_FRAMEBUFFER, gl.GL_DEPTH_STENCIL_ATTACHMENT, gl.GL_RENDERBUFFER, depth)
    gl.glBindRenderbuffer(gl.GL_RENDERBUFFER, 0)
    status = gl.glCheckFramebufferStatus(gl.GL_FRAMEBUFFER)
    if status != gl.GL_FRAMEBUFFER_COMPLETE:
        raise MesaUnavailable(f"the stand-in window framebuffer is incomplete (0x{int(status):04X})")
    gl.glViewport(0, 0, width, height)
    # glClear writes every pixel; a fresh renderbuffer's content is undefined.
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glClearDepth(1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    while gl.glGetError():
        pass


def replay(ctx, width=None, height=None, results=None):
    """Replay ``ctx``'s call log on a fresh Mesa context (see :mod:`.replay`)."""
    from .replay import replay as _replay

    return _replay(ctx, width, height, results)
