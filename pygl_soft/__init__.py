"""pygl_soft: OpenGL's texture pipeline in software, pixel-exact with Mesa.

>>> import pygl_soft
>>> from pygl_soft.GL import *
>>> ctx = pygl_soft.create_context(64, 64)
>>> tex = glGenTextures(1)
"""
from __future__ import annotations

from .core.context import Context
from .core.entry import current_context, make_current

__all__ = ["create_context", "current_context", "Context", "explain_texture", "GL"]
__version__ = "0.1.0"


def create_context(width: int, height: int, flip_y: bool = False) -> Context:
    """Create a headless GL context and make it current.

    Parameters
    ----------
    width, height : int
        Size of the default framebuffer (RGBA8 colour, 24-bit depth).
    flip_y : bool
        Draw the window y-inverted as Mesa draws a real window (Y_0_TOP):
        what ``pygl-soft run`` uses, so that frames equal a Mesa window's.

    Returns
    -------
    Context
        The new context, now current.

    Notes
    -----
    The first context tunes glibc's malloc to keep the frames' large
    temporaries in the heap (:mod:`pygl_soft.core.allocator`: about a fifth
    of a full-screen frame's time); ``PYGL_SOFT_TUNE_MALLOC=0`` in the
    environment leaves malloc as it is.
    """
    from . import soft
    from .core import allocator

    if allocator.wanted():
        allocator.tune()
    ctx = Context(width, height, device=soft.DEVICE, flip_y=flip_y)
    make_current(ctx)
    return ctx


def explain_texture(target_or_name: int) -> str:
    """Say in words what a texture will sample, or why it is incomplete.

    Parameters
    ----------
    target_or_name : int
        A texture target (the object bound to it on the active unit) or a
        texture name.
    """
    from .core.completeness import explain

    return explain(current_context(), target_or_name)


def __getattr__(name):
    if name == "GL":
        import importlib

        return importlib.import_module(".GL", __name__)
    raise AttributeError(name)
