"""Scenes on a real window: pygl_soft's window y-inverted (``flip_y``) against a Mesa EGL pbuffer.

Mesa draws a window-system framebuffer y-inverted (``Y_0_TOP``: flipped
viewport and scissor, inverted front face, llvmpipe's ``bottom_edge_rule``,
inverted sprite origin); a framebuffer object is not. The other scene
families compare pygl_soft's window with Mesa's framebuffer-object stand-in;
this one replays the same scene modules' cases with
``pygl_soft.create_context(..., flip_y=True)`` against a fresh Mesa context
whose default framebuffer is an RGBA8 + D24S8 pbuffer, as ``pygl-soft run``
and ``compare`` draw (examples/tutorials/).

Run as a script for the table: ``python -m conformance.scenes_window``.
"""
from __future__ import annotations

from dataclasses import dataclass

import pygl_soft
from pygl_soft import GL
from conformance import scenes_quads as Q

#: known inexact cases: id -> (figures, reason)
EXPECTED_FAILURES: dict = {}


def run_stream_window(fn, viewport, keep_images: bool = False, replay=None, buffers=None):
    """:func:`conformance.scenes_quads.run_stream` with a y-inverted pygl_soft window and a Mesa pbuffer window.

    The call log is replayed as it is (framebuffer 0 is Mesa's real default
    framebuffer here; ``replay`` and ``buffers`` are not used).
    """
    import time

    from pygl_soft.reference import clear_window, open_mesa, replace_context
    from pygl_soft.reference.calls import call

    vw, vh = viewport
    ctx = pygl_soft.create_context(vw, vh, flip_y=True)
    start = time.perf_counter()
    ours = fn(GL)
    soft_s = time.perf_counter() - start
    soft_err = int(GL.glGetError())
    gl = open_mesa()
    gl.glFinish()
    replace_context(vw, vh)
    gl.glViewport(0, 0, vw, vh)
    gl.glScissor(0, 0, vw, vh)
    clear_window(gl)
    theirs = None
    start = time.perf_counter()
    for name, args in ctx.call_log:
        result = call(gl, name, args)
        if name == "glReadPixels":
            theirs = result
    mesa_s = time.perf_counter() - start
    mesa_err = int(gl.glGetError())
    pygl_soft.make_current(None)
    exact, worst_d, worst, diff = Q.compare(ours, theirs, vw, vh)
    fig = Q.Figures(vw * vh, exact, worst_d, worst, soft_s, mesa_s, (soft_err, mesa_err))
    return (fig, (ours, theirs, diff)) if keep_images else fig


@dataclass(frozen=True)
class Case:
    """One case of another scene module, drawn on a real window."""

    module: str
    case: object

    @property
    def id(self) -> str:
        inner = self.case if isinstance(self.case, str) else self.case.id
        return f"{self.module}:{inner}"


def _module(name: str):
    import importlib

    return importlib.import_module(f"conformance.{name}")


def cases(long: bool = False) -> list:
    """Cases of every scene module (a slice of the large ones unless ``long``)."""
    def pick(items, n):
        return items if long or len(items) <= n else items[::max(1, len(items) // n)][:n]

    G, N, L, T, F, A, S, B = (_module(m) for m in ("scenes_geometry", "scenes_named", "scenes_lines",
                                                     "scenes_texgen", "scenes_fragment", "scenes_arrays",
                                                     "scenes_stencil", "scenes_fbo"))
    out = [Case("scenes_geometry", c) for c in G.cases()]
    out += [Case("scenes_named", c) for c in pick(N.cases(), 30)]
    lines = sorted(L.cases())
    out += [Case("scenes_lines", c) for c in sorted(set(pick(lines, 60)) | {c for c in lines if "sprite" in c})]
    out += [Case("scenes_texgen", c) for c in T.all_cases()]
    out += [Case("scenes_fragment", c) for c in pick(F.all_cases(False), 40)]
    out += [Case("scenes_arrays", c) for c in pick(A.path_cases() + A.type_cases(), 20)]
    out += [Case("scenes_stencil", c) for c in S.cases(False)]
    out += [Case("scenes_fbo", c) for c in B.cases()]
    out += [Case("scenes_quads", c) for c in Q.lecture_cases(False)]
    return out


def run_case(case: Case, keep_images: bool = False):
    """Draw one case on the two windows and compare."""
    mod = _module(case.module)
    saved = mod.run_stream
    mod.run_stream = run_stream_window
    try:
        return mod.run_case(case.case, keep_images=keep_images)
    finally:
        mod.run_stream = saved


def main() -> int:
    """Print one line per case and the totals."""
    total, exact, bad = Q.run_table(cases(), run_case,
                                    lambda fig: fig.exact != fig.pixels or fig.errors[0] != fig.errors[1],
                                    EXPECTED_FAILURES, show_errors=True)
    print(f"{exact}/{total} pixels exact; {len(bad)} unexpected inexact cases: {bad}")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
