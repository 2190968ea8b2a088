"""Replay a pygl_soft context's call stream on Mesa and compare.

Every GL call made through :mod:`pygl_soft.GL` is recorded in the context's
``call_log`` as ``(name, args)``; :func:`replay` issues the same calls through
PyOpenGL on a fresh Mesa context. glGetError calls in the log are replayed
too, so the error state evolves identically; framebuffer calls go through
:class:`.window.WindowReplay` (Mesa's window is a framebuffer object).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import fresh_mesa


@dataclass
class ReplayResult:
    """What each device returned for each logged call that returns something."""

    calls: int
    differences: list


def _comparable(value):
    if value is None:
        return None
    if isinstance(value, (bytes, bytearray)):
        return bytes(value)
    array = np.asarray(value)
    return (array.dtype.kind, array.shape, array.tobytes())


def replay(ctx, width: int | None = None, height: int | None = None, results=None) -> ReplayResult:
    """Run ``ctx.call_log`` on a fresh Mesa context.

    Parameters
    ----------
    ctx : pygl_soft.Context
        The context whose calls are replayed (its log is not changed).
    width, height : int, optional
        Size of Mesa's stand-in window; the context's size by default.
    results : list, optional
        pygl_soft's return values, one per logged call, to compare with
        Mesa's (e.g. collected by the caller while it made the calls).

    Returns
    -------
    ReplayResult
        The number of calls replayed and, when ``results`` is given, the
        calls whose results differ: ``(index, name, ours, mesa)``.
    """
    from .window import WindowReplay

    gl = fresh_mesa(width or ctx.window.width, height or ctx.window.height)
    # framebuffer 0 stays the window on Mesa's stand-in (reference/window.py)
    issue = WindowReplay(issue=lambda gl, name, args: getattr(gl, name)(*args))
    differences = []
    for index, (name, args) in enumerate(ctx.call_log):
        theirs = issue(gl, name, args)
        if results is not None and index < len(results):
            if _comparable(results[index]) != _comparable(theirs):
                differences.append((index, name, results[index], theirs))
    return ReplayResult(len(ctx.call_log), differences)
