"""The Mesa reference device: the same GL calls, on real Mesa llvmpipe.

:func:`open_mesa` creates (once per process) a headless compatibility
context on llvmpipe and returns the PyOpenGL ``OpenGL.GL`` module bound to it,
with PyOpenGL's own error checking off so that ``glGetError`` sees every
error just as the application would in C.
"""
from __future__ import annotations

from .egl import EGLContext, MesaUnavailable

__all__ = ["open_mesa", "fresh_mesa", "replace_context", "clear_window", "replay", "on_both", "MesaUnavailable",
           "WINDOW_FBO", "WINDOW_RENDERBUFFERS"]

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


#: The framebuffer and renderbuffer names of the stand-in window on Mesa. Mesa hands out
#: names from 1 upwards while its largest key is at the top of the range
#: (``_mesa_HashFindFreeKeyBlock``'s slow path), so the application's glGenFramebuffers /
#: glGenRenderbuffers answer 1, 2, ... as on pygl_soft. :mod:`.replay` maps name 0 to it.
WINDOW_FBO = 0xFFFFFFFE
WINDOW_RENDERBUFFERS = (0xFFFFFFFD, 0xFFFFFFFE)


def fresh_mesa(width: int = 64, height: int = 64):
    """Replace the process's Mesa context by a new one (all GL state at defaults).

    The surfaceless platform has no window, so the new context draws into a
    framebuffer object standing in for the default framebuffer: RGBA8 colour
    and 24-bit depth (with 8-bit stencil), ``width`` x ``height``, bound for
    drawing and reading, viewport set to it. Texture and sampler names are
    not affected; the stand-in's framebuffer and renderbuffer names are
    :data:`WINDOW_FBO` and :data:`WINDOW_RENDERBUFFERS`, out of the way of the
    application's (see :mod:`.replay` for how a call log's framebuffer 0 is
    replayed).

    An EGL pbuffer surface (:class:`.egl.EGLContext` with a size) would be a
    real default framebuffer, but Mesa rasterizes window-system framebuffers
    upside down (``fb->FlipY``: st_atom_viewport.c negates the viewport's y
    scale, st_atom_rasterizer.c sets ``bottom_edge_rule``), so the same stream
    differs from what an FBO -- and pygl_soft -- draws (measured: the
    arrays-TRIANGLES-g6-vFLOAT-cUBYTE-tFLOAT-vp64x64 scene 78.2% exact on the
    pbuffer, max diff 5, 100% on the framebuffer object; a glCopyTexImage2D
    of its depth gives other values too). The framebuffer object stays the
    reference window.

    Returns
    -------
    module
        ``OpenGL.GL``, now acting on the new context.
    """
    gl = open_mesa()
    gl.glFinish()
    # The old context is destroyed with everything it holds. (Keeping retired
    # contexts -- a first suspect for rare fuzzer crashes, whose cause turned
    # out to be a Mesa bug, GL_TEXTURE_BASE_LEVEL >= 15, docs/mesa-behaviour.md
    # -- grew a test run by 2.4 MB a context, to 12 GB and the OOM killer.)
    replace_context()
    attach_window(gl, width, height)
    return gl


def replace_context(width: int | None = None, height: int | None = None) -> EGLContext:
    """Make a new llvmpipe context the process's (``open_mesa()``'s), current; destroy the old one.

    ``width`` and ``height``: give it a pbuffer of that size as its window
    (a window-system framebuffer, y-inverted by Mesa); None: surfaceless.
    """
    open_mesa()
    old = _state["egl"]
    new = EGLContext(width, height)
    old.release()
    new.make_current()
    _state["egl"] = new
    return new


def attach_window(gl, width: int, height: int) -> None:
    """Bind an RGBA8 + D24S8 framebuffer object as the context's "window"."""
    fbo = WINDOW_FBO
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbo)
    color, depth = WINDOW_RENDERBUFFERS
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
    clear_window(gl)


def clear_window(gl) -> None:
    """Clear the bound framebuffer to 0 colour, depth 1 and stencil 0 (a fresh buffer's content is
    undefined: glClear writes every pixel), and drain the error flag."""
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glClearDepth(1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    while gl.glGetError():
        pass


def replay(ctx, width=None, height=None, results=None):
    """Replay ``ctx``'s call log on a fresh Mesa context (see :mod:`.replay`)."""
    from .replay import replay as _replay

    return _replay(ctx, width, height, results)


def on_both(fn, width: int, height: int | None = None) -> tuple:
    """``fn(gl)`` on a new pygl_soft context, then on a fresh Mesa context of the same size: (ours, theirs).

    ``fn`` issues its calls through the ``gl`` module it is given
    (``pygl_soft.GL``, then PyOpenGL's on Mesa) and returns what it read
    back; the pygl_soft context is released afterwards.
    """
    import pygl_soft
    from pygl_soft import GL

    height = width if height is None else height
    pygl_soft.create_context(width, height)
    try:
        ours = fn(GL)
    finally:
        pygl_soft.make_current(None)
    return ours, fn(fresh_mesa(width, height))
