"""Full-screen textured quads through the GL API: pygl_soft against Mesa llvmpipe, every pixel.

Each case is one GL call stream (:func:`draw`): an RGBA8 texture with a full
mip chain of seeded random texels, filters and wraps, glOrtho(0, 1, 0, 1),
GL_TEXTURE_2D enabled with GL_REPLACE or GL_MODULATE (glColor4f), one
GL_QUADS covering the viewport, glReadPixels. The texture coordinates span
a power of two over a power-of-two viewport, so every interpolated
coordinate and every quad derivative is exact: the case tests the GL
path (matrices, viewport, setup, fill rule, planes, quads, sampler, texture
environment, colour store) with no rounding left to chance.

The stream is drawn by pygl_soft, then its call log is replayed on a fresh
Mesa context (:func:`pygl_soft.reference.replay`) and the read-backs are
compared pixel by pixel.

:func:`lecture_cases` adds the lecture's example (issue 4): a 256x256 texture
on a rectangle seen in perspective (glFrustum), under each min filter, both
mag filters, REPEAT and CLAMP.

Run as a script for the table: ``python -m conformance.scenes_quads``
(``PYGL_LONG=1`` for the long sweep).
"""
from __future__ import annotations

import itertools
import os
import time
from dataclasses import dataclass

import numpy as np

import pygl_soft
from pygl_soft import GL
from pygl_soft.core import enums as E

LONG = os.environ.get("PYGL_LONG") == "1"

MIN_FILTERS = ("NEAREST", "LINEAR", "NEAREST_MIPMAP_NEAREST", "LINEAR_MIPMAP_NEAREST", "NEAREST_MIPMAP_LINEAR",
               "LINEAR_MIPMAP_LINEAR")
MAG_FILTERS = ("NEAREST", "LINEAR")
WRAPS = ("REPEAT", "CLAMP", "CLAMP_TO_EDGE")

#: known inexact cases: id -> (figures, reason); must stay empty to resolve issue 4
EXPECTED_FAILURES: dict = {}


@dataclass(frozen=True)
class Case:
    """One scene. ``span`` and ``offset`` give the texture coordinates at the quad's corners."""

    min_filter: str
    mag_filter: str
    wrap: str
    env: str = "REPLACE"
    tex_size: tuple = (32, 32)
    viewport: tuple = (64, 64)
    span: tuple = (2.0, 2.0)
    offset: tuple = (-0.5, -0.5)
    color: tuple = (0.75, 0.5, 1.0, 0.25)
    perspective: bool = False
    seed: int = 1
    env_color: tuple | None = None

    @property
    def id(self) -> str:
        kind = "persp" if self.perspective else "quad"
        kind += "" if self.env_color is None else "-envcolor"
        return (f"{kind}-{self.min_filter}-{self.mag_filter}-{self.wrap}-{self.env}-tex{self.tex_size[0]}x"
                f"{self.tex_size[1]}-vp{self.viewport[0]}x{self.viewport[1]}-span{self.span[0]:g}x{self.span[1]:g}"
                f"-off{self.offset[0]:g},{self.offset[1]:g}")


def mip_chain(size, seed: int) -> list:
    """Seeded random RGBA8 levels from ``size`` (w, h) down to 1x1."""
    rng = np.random.default_rng(seed)
    w, h = size
    out = []
    while True:
        out.append(rng.integers(0, 256, (h, w, 4), dtype=np.uint8))
        if w == 1 and h == 1:
            return out
        w, h = max(w // 2, 1), max(h // 2, 1)


def draw(g, case: Case) -> bytes:
    """Issue the case's calls through ``g`` (``pygl_soft.GL`` or PyOpenGL on Mesa); return the read-back."""
    en = lambda name: getattr(E, "GL_" + name)  # noqa: E731
    vw, vh = case.viewport
    tex = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, tex)
    for level, img in enumerate(mip_chain(case.tex_size, case.seed)):
        g.glTexImage2D(E.GL_TEXTURE_2D, level, E.GL_RGBA8, img.shape[1], img.shape[0], 0, E.GL_RGBA,
                       E.GL_UNSIGNED_BYTE, img)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, en(case.min_filter))
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, en(case.mag_filter))
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_WRAP_S, en(case.wrap))
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_WRAP_T, en(case.wrap))
    g.glViewport(0, 0, vw, vh)
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glLoadIdentity()
    if case.perspective:
        # the lecture's rectangle: a floor-like plane receding from the eye
        g.glMatrixMode(E.GL_PROJECTION)
        g.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0)
        g.glMatrixMode(E.GL_MODELVIEW)
        g.glTranslatef(0.0, -0.1, -1.5)
        g.glRotatef(-60.0, 1.0, 0.0, 0.0)
        corners = ((-0.5, -0.45), (0.5, -0.45), (0.5, 1.0), (-0.5, 1.0))
    else:
        g.glMatrixMode(E.GL_PROJECTION)
        g.glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0)
        g.glMatrixMode(E.GL_MODELVIEW)
        corners = ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0))
    g.glEnable(E.GL_TEXTURE_2D)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, en(case.env))
    if case.env_color is not None:
        g.glTexEnvfv(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_COLOR, np.array(case.env_color, np.float32))
    g.glColor4f(*case.color)
    (s0, t0), (ds, dt) = case.offset, case.span
    g.glBegin(E.GL_QUADS)
    for (x, y), (u, v) in zip(corners, ((0, 0), (1, 0), (1, 1), (0, 1))):
        g.glTexCoord2f(s0 + u * ds, t0 + v * dt)
        g.glVertex2f(x, y)
    g.glEnd()
    return g.glReadPixels(0, 0, vw, vh, E.GL_RGBA, E.GL_UNSIGNED_BYTE)


@dataclass
class Figures:
    """One case's comparison: exact pixels, the largest channel difference and where."""

    pixels: int
    exact: int
    max_diff: int
    worst: tuple | None
    soft_seconds: float
    mesa_seconds: float
    errors: tuple = (0, 0)

    @property
    def share(self) -> float:
        return self.exact / self.pixels if self.pixels else 1.0

    def __str__(self):
        where = f" at (x, y) = {self.worst}" if self.worst else ""
        return (f"{self.exact}/{self.pixels} exact ({100 * self.share:.3f}%), max diff {self.max_diff}{where}; "
                f"soft {self.soft_seconds * 1e3:.0f} ms, mesa {self.mesa_seconds * 1e3:.0f} ms")


def compare(ours: bytes, theirs: bytes, width: int, height: int):
    """(exact pixels, max diff, worst (x, y), diff image (h, w) uint8) of two RGBA8 read-backs."""
    a = np.frombuffer(ours, np.uint8).reshape(height, width, 4).astype(np.int16)
    b = np.frombuffer(theirs, np.uint8).reshape(height, width, 4).astype(np.int16)
    d = np.abs(a - b).max(axis=-1)
    worst = None
    if d.max() > 0:
        y, x = np.unravel_index(int(np.argmax(d)), d.shape)
        worst = (int(x), int(y))
    return int((d == 0).sum()), int(d.max()), worst, d.astype(np.uint8)


def run_case(case: Case, keep_images: bool = False):
    """Draw ``case`` on pygl_soft, replay it on Mesa, compare; returns :class:`Figures` (and images)."""
    return run_stream(lambda g: draw(g, case), case.viewport, keep_images)


def _getattr_call(gl, name, args):
    return getattr(gl, name)(*args)


def run_stream(fn, viewport, keep_images: bool = False, replay=None, buffers=None):
    """Run ``fn(g) -> read-back`` on pygl_soft, replay its call log on a fresh Mesa context, compare.

    The one scene runner of every ``conformance/scenes_*.py`` module: the
    same calls, in the same order (``ctx.call_log``), on Mesa; the last
    glReadPixels of each side is compared. ``replay(gl, name, args)`` issues
    one call on Mesa (default: PyOpenGL's function through
    :class:`pygl_soft.reference.window.WindowReplay`, which keeps framebuffer
    0 meaning the window on Mesa's stand-in; pass
    :func:`pygl_soft.reference.calls.call` for the raw fallbacks).
    ``buffers(ctx, gl) -> (values, exact, max_diff)``, when given, compares
    more of the final state (e.g. the stencil and depth buffers) after the
    replay; its counts join the figures' pixels and exact values.

    Returns
    -------
    Figures, or (Figures, (ours, theirs, diff image)) with ``keep_images``.
    """
    from pygl_soft.reference import fresh_mesa

    if replay is None:
        from pygl_soft.reference.window import WindowReplay

        replay = WindowReplay(issue=_getattr_call)
    vw, vh = viewport
    ctx = pygl_soft.create_context(vw, vh)
    start = time.perf_counter()
    ours = fn(GL)
    soft_s = time.perf_counter() - start
    soft_err = int(GL.glGetError())
    gl = fresh_mesa(vw, vh)
    start = time.perf_counter()
    theirs = None
    for name, args in ctx.call_log:
        result = replay(gl, name, args)
        if name == "glReadPixels":
            theirs = result
    mesa_s = time.perf_counter() - start
    mesa_err = int(gl.glGetError())
    more = buffers(ctx, gl) if buffers is not None else (0, 0, 0)
    pygl_soft.make_current(None)
    exact, worst_d, worst, diff = compare(ours, theirs, vw, vh)
    fig = Figures(vw * vh + more[0], exact + more[1], max(worst_d, more[2]), worst, soft_s, mesa_s,
                  (soft_err, mesa_err))
    if keep_images:
        return fig, (ours, theirs, diff)
    return fig


def quad_cases(long: bool = LONG) -> list:
    """Every min filter x mag filter x wrap, over geometries that minify, magnify and sit on the switch.

    The default slice has four geometries (one REPLACE or MODULATE each, alternating); the long sweep
    ten, each with both environments.
    """
    geoms = [
        # (tex size, viewport, span, offset): rho 1 (the min/mag switch), minification by 2 and 4,
        # magnification by 2, a non-square viewport and texture
        ((32, 32), (64, 64), (2.0, 2.0), (-0.5, -0.5)),
        ((64, 64), (64, 64), (4.0, 2.0), (-1.25, 0.375)),
        ((16, 16), (64, 64), (1.0, 1.0), (0.125, -0.25)),
        # a non-power-of-two texture (its REPEAT is not a mask) on a non-square viewport
        ((24, 40), (32, 64), (0.5, 4.0), (0.125, -1.0)),
    ]
    if long:
        geoms += [
            ((5, 7), (64, 64), (2.0, 1.0), (-0.5, 0.25)),
            ((1, 16), (64, 64), (2.0, 1.0), (-0.5, 0.25)),
            ((16, 1), (32, 64), (0.5, 4.0), (0.125, -1.0)),
            ((64, 32), (64, 32), (8.0, 4.0), (-3.0, -1.5)),
            ((128, 128), (32, 32), (1.0, 1.0), (0.0, 0.0)),
            ((8, 64), (64, 64), (0.5, 2.0), (0.25, -0.75)),
        ]
    envs = ("REPLACE", "MODULATE")
    out = []
    for (tex, vp, span, off), minf, magf, wrap in itertools.product(geoms, MIN_FILTERS, MAG_FILTERS, WRAPS):
        for env in (envs if long else (envs[(len(out)) % 2],)):
            out.append(Case(minf, magf, wrap, env, tex, vp, span, off))
    return out


def env_cases() -> list:
    """DECAL, BLEND (with a texture environment colour) and ADD, over a magnified and a minified quad."""
    out = []
    for env, (tex, vp, span, off) in itertools.product(
            ("DECAL", "BLEND", "ADD"), (((16, 16), (64, 64), (1.0, 1.0), (0.125, -0.25)),
                                        ((64, 64), (64, 64), (4.0, 2.0), (-1.25, 0.375)))):
        out.append(Case("LINEAR_MIPMAP_LINEAR", "LINEAR", "REPEAT", env, tex, vp, span, off,
                        color=(0.3, 0.6, 0.9, 0.7), env_color=(0.2, 0.9, 0.4, 0.6)))
    return out


def lecture_cases(long: bool = LONG) -> list:
    """The lecture's perspective rectangle: 256x256 texture, six min x two mag filters, REPEAT and CLAMP."""
    vp = (128, 128) if not long else (256, 256)
    return [Case(minf, magf, wrap, "REPLACE", (256, 256), vp, (4.0, 4.0), (0.0, 0.0), perspective=True)
            for minf, magf, wrap in itertools.product(MIN_FILTERS, MAG_FILTERS, ("REPEAT", "CLAMP"))]


def run_table(cases, run_case, inexact, expected=(), name=lambda c: c.id, show_errors=False):
    """Run and print every case, one line each (the console view of a scene module).

    ``inexact(fig)`` decides which figures count as a failure; a case in
    ``expected`` does not count; a case whose state is not drawn yet
    (NotImplementedError) does. Returns ``(pixels, exact pixels, failed case names)``.
    """
    total = exact = 0
    bad = []
    for case in cases:
        cid = name(case)
        try:
            fig = run_case(case)
        except NotImplementedError as exc:
            print(f"{cid}: not drawn ({exc})")
            bad.append(cid)
            continue
        total += fig.pixels
        exact += fig.exact
        print(f"{cid}: {fig}" + (f" errors {fig.errors}" if show_errors else ""))
        if inexact(fig) and cid not in expected:
            bad.append(cid)
    return total, exact, bad


def main() -> int:
    """Print one line per case and the totals."""
    total, exact, bad = run_table(quad_cases() + env_cases() + lecture_cases(), run_case,
                                  lambda fig: fig.exact != fig.pixels)
    print(f"{exact}/{total} pixels exact; {len(bad)} inexact cases")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
