"""Replaying framebuffer calls on Mesa, whose "window" is a framebuffer object.

:func:`pygl_soft.reference.fresh_mesa` gives Mesa an RGBA8 + D24S8
framebuffer object named :data:`~pygl_soft.reference.WINDOW_FBO` in place of
a default framebuffer (an EGL pbuffer renders differently: see fresh_mesa).
A pygl_soft call log speaks of the real window, framebuffer 0, so
:class:`WindowReplay` translates each call that would mean something else
on the stand-in:

* glBindFramebuffer(target, 0) binds the stand-in; deleting a bound object
  rebinds it (GL falls back to the window);
* the binding queries (GL_FRAMEBUFFER_BINDING, GL_READ_FRAMEBUFFER_BINDING)
  answer 0 for the stand-in;
* with the window bound, glDrawBuffer / glReadBuffer take the window's
  names: GL_FRONT, GL_BACK, GL_LEFT, GL_FRONT_LEFT, GL_BACK_LEFT and
  GL_FRONT_AND_BACK become GL_COLOR_ATTACHMENT0; the names the window lacks
  (GL_RIGHT, GL_AUXi, GL_COLOR_ATTACHMENTi, ...) become GL_BACK, which the
  object refuses with the same GL_INVALID_OPERATION; GL_DRAW_BUFFER /
  GL_READ_BUFFER then answer the window's name back;
* glFramebufferTexture* / glFramebufferRenderbuffer with the window bound
  name GL_COLOR_ATTACHMENT15 instead, so that Mesa checks everything it
  checks before the attachment and then fails with GL_INVALID_OPERATION, as
  for the window-system framebuffer.

Not translated (a known limit): glGetFramebufferAttachmentParameteriv on the
window, and name reuse -- Mesa hands out the lowest free names once its
largest key is the stand-in's, so after deleting framebuffer 2 (or binding
an unused name such as 100) Mesa's next glGenFramebuffers can differ from
pygl_soft's, which never reuses names.
"""
from __future__ import annotations

import numpy as np

from ..core import enums as E
from . import WINDOW_FBO
from .calls import call

__all__ = ["WindowReplay"]

_WINDOW_BUFFERS = {E.GL_FRONT, E.GL_BACK, E.GL_LEFT, E.GL_FRONT_LEFT, E.GL_BACK_LEFT, E.GL_FRONT_AND_BACK}
_MISSING = {E.GL_RIGHT, E.GL_FRONT_RIGHT, E.GL_BACK_RIGHT, *range(E.GL_AUX0, E.GL_AUX0 + 4),
            *range(E.GL_COLOR_ATTACHMENT0, E.GL_COLOR_ATTACHMENT0 + 32)}
_TARGETS = (E.GL_FRAMEBUFFER, E.GL_DRAW_FRAMEBUFFER, E.GL_READ_FRAMEBUFFER)
_ATTACH_CALLS = {"glFramebufferTexture1D", "glFramebufferTexture2D", "glFramebufferTexture3D",
                 "glFramebufferTextureLayer", "glFramebufferRenderbuffer"}
_GETS = {"glGetIntegerv", "glGetFloatv", "glGetDoublev", "glGetBooleanv"}


class WindowReplay:
    """A ``replay(gl, name, args)`` for :func:`conformance.scenes_quads.run_stream` that keeps
    framebuffer 0 meaning the window (one instance per replayed log)."""

    def __init__(self, issue=call):
        self.issue = issue
        self.draw = 0  # pygl_soft's names of the bound framebuffers
        self.read = 0
        # the window's glDrawBuffer / glReadBuffer (core/fbo_objects.py: a single-buffered pbuffer's)
        self.window_draw = E.GL_BACK
        self.window_read = E.GL_FRONT

    def __call__(self, gl, name, args):
        args = tuple(args)
        if name == "glBindFramebuffer" and len(args) == 2 and int(args[0]) in _TARGETS:
            target, fb = int(args[0]), int(args[1])
            if target != E.GL_READ_FRAMEBUFFER:
                self.draw = fb
            if target != E.GL_DRAW_FRAMEBUFFER:
                self.read = fb
            return self.issue(gl, name, (target, fb or WINDOW_FBO))
        if name == "glDeleteFramebuffers":
            names = args[1] if len(args) == 2 else args[0]
            names = [int(v) for v in np.asarray(names).ravel()][:int(args[0]) if len(args) == 2 else None]
            result = self.issue(gl, name, (len(names), names) if len(args) == 1 else args)
            if self.draw and self.draw in names:
                self.draw = 0
                gl.glBindFramebuffer(E.GL_DRAW_FRAMEBUFFER, WINDOW_FBO)
            if self.read and self.read in names:
                self.read = 0
                gl.glBindFramebuffer(E.GL_READ_FRAMEBUFFER, WINDOW_FBO)
            return result
        if name == "glDeleteRenderbuffers" and len(args) == 1:
            names = [int(v) for v in np.asarray(args[0]).ravel()]
            return self.issue(gl, name, (len(names), names))
        if name in ("glDrawBuffer", "glReadBuffer") and len(args) == 1:
            window = (self.draw if name == "glDrawBuffer" else self.read) == 0
            buf = int(args[0])
            if window:
                if buf in _WINDOW_BUFFERS:
                    if name == "glDrawBuffer":
                        self.window_draw = buf
                    else:
                        self.window_read = buf
                    buf = E.GL_COLOR_ATTACHMENT0
                elif buf in _MISSING:
                    buf = E.GL_BACK
                elif buf == E.GL_NONE:
                    if name == "glDrawBuffer":
                        self.window_draw = buf
                    else:
                        self.window_read = buf
            return self.issue(gl, name, (buf,))
        if name in _ATTACH_CALLS and args and int(args[0]) in _TARGETS:
            fb = self.read if int(args[0]) == E.GL_READ_FRAMEBUFFER else self.draw
            if fb == 0:
                args = (args[0], E.GL_COLOR_ATTACHMENT15) + args[2:]
            return self.issue(gl, name, args)
        result = self.issue(gl, name, args)
        if name in _GETS and args:
            pname = int(args[0])
            if pname in (E.GL_FRAMEBUFFER_BINDING, E.GL_READ_FRAMEBUFFER_BINDING):
                mine = self.draw if pname == E.GL_FRAMEBUFFER_BINDING else self.read
                if mine == 0:
                    result = type(result)(0) if np.isscalar(result) else np.zeros_like(result)
            elif pname in (E.GL_DRAW_BUFFER, E.GL_DRAW_BUFFER0) and self.draw == 0:
                result = _like(result, self.window_draw)
            elif pname == E.GL_READ_BUFFER and self.read == 0:
                result = _like(result, self.window_read)
        return result


def _like(result, value):
    """``value`` in the type the query returned (a 0/1 for glGetBooleanv)."""
    if isinstance(result, np.ndarray):
        out = np.zeros_like(result)
        out[...] = bool(value) if out.dtype == np.bool_ else value
        return out
    try:
        return type(result)(value if not isinstance(result, (bool, np.bool_)) else bool(value))
    except (TypeError, ValueError):
        return value
