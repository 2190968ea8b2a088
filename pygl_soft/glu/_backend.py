"""The GL namespace that the GLU functions issue their calls to.

libGLU is a client of the GL: every GLU entry point ends in ordinary GL calls
(glMultMatrixd, glTexImage2D, glBegin/glVertex3f ...). Here those calls go to
:mod:`pygl_soft.GL` by default, so they are recorded in the context's call
log and replayable on Mesa like any application call. :func:`use` points them
at another namespace with the same API -- PyOpenGL's ``OpenGL.GL`` acting on
Mesa -- which lets the tests run this GLU and the real libGLU on the very
same Mesa context and compare what each one produced.
"""
from __future__ import annotations

import contextlib

_state = {"gl": None}


def gl():
    """Return the GL namespace the GLU functions call (``pygl_soft.GL`` by default)."""
    if _state["gl"] is None:
        from .. import GL

        _state["gl"] = GL
    return _state["gl"]


@contextlib.contextmanager
def use(namespace):
    """Within the ``with`` block, issue the GLU functions' GL calls to ``namespace``.

    Parameters
    ----------
    namespace : module
        A module with PyOpenGL's GL API, e.g. ``OpenGL.GL`` on the Mesa reference.
    """
    saved = _state["gl"]
    _state["gl"] = namespace
    try:
        yield namespace
    finally:
        _state["gl"] = saved
