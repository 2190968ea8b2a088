"""Points and lines through the GL API: pygl_soft against Mesa llvmpipe, every pixel.

Each case is a function issuing one GL call stream on ``g`` (pygl_soft's GL
or, replayed from the call log, Mesa's): a 64x64 viewport, glOrtho in
window units (so vertex positions are window coordinates) or a
perspective view, then points or lines, then glReadPixels. Cases cover
lines at every angle (a star of segments from a centre, axis-aligned and
45-degree lines, endpoints on pixel centres, edges and corners), strips and
loops, flat and smooth colour, textured lines, depth-tested lines, lines
clipped by the view volume (and a viewport inside the framebuffer), wide
lines (widths 1.5..7.5, 300) and points of size 1..9.5 (1000), fog and the
colour sum, GL_LINE_STIPPLE (factors, patterns, strips, loops, the counter
across draws, perspective), display lists, glDrawArrays / glDrawElements,
NaN / Inf / huge positions and NaN widths.

Run as a script for the table: ``python -m conformance.scenes_lines``.
"""
from __future__ import annotations

import math

import numpy as np

from pygl_soft.core import enums as E

from .scenes_quads import run_stream

#: known inexact cases: id -> (figures, reason); must stay empty to resolve issue 4
EXPECTED_FAILURES: dict = {}

W = H = 64


def _ortho(g, w=W, h=H):
    g.glViewport(0, 0, w, h)
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(0.0, float(w), 0.0, float(h), -1.0, 1.0)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glClearColor(0.0, 0.0, 0.0, 0.0)
    g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)


def _read(g, w=W, h=H):
    return g.glReadPixels(0, 0, w, h, E.GL_RGBA, E.GL_UNSIGNED_BYTE)


def _texture(g, size=16, seed=5):
    rng = np.random.default_rng(seed)
    img = rng.integers(0, 256, (size, size, 4), dtype=np.uint8)
    t = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, t)
    g.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA8, size, size, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, img)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, E.GL_LINEAR)
    g.glEnable(E.GL_TEXTURE_2D)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE)


def star_segments(n=48, cx=32.3, cy=31.7, r0=3.0, r1=29.0):
    """Segments (x1, y1, x2, y2) radiating from a centre at ``n`` angles (axis and 45 degrees among them)."""
    out = []
    for k in range(n):
        a = 2 * math.pi * k / n
        c, s = math.cos(a), math.sin(a)
        out.append((cx + r0 * c, cy + r0 * s, cx + r1 * c, cy + r1 * s))
    return out


def _lines(g, segs, mode=E.GL_LINES, colors=None):
    g.glBegin(mode)
    for k, (x1, y1, x2, y2) in enumerate(segs):
        if colors is not None:
            g.glColor4f(*colors[2 * k])
        g.glVertex2f(x1, y1)
        if colors is not None:
            g.glColor4f(*colors[2 * k + 1])
        g.glVertex2f(x2, y2)
    g.glEnd()


def _colors(n, seed=1):
    rng = np.random.default_rng(seed)
    return [tuple(float(v) for v in c) for c in rng.random((n, 4))]


# --------------------------------------------------------------------------- cases


def case_star(g, width=1.0, flat=False, offset=(0.0, 0.0)):
    _ortho(g)
    if width != 1.0:
        g.glLineWidth(width)
    if flat:
        g.glShadeModel(E.GL_FLAT)
    segs = [(a + offset[0], b + offset[1], c + offset[0], d + offset[1]) for a, b, c, d in star_segments()]
    _lines(g, segs, colors=_colors(2 * len(segs)))
    return _read(g)


def case_star_reversed(g):
    _ortho(g)
    segs = [(c, d, a, b) for a, b, c, d in star_segments(40, 31.5, 32.5)]
    _lines(g, segs, colors=_colors(2 * len(segs), 2))
    return _read(g)


def case_grid_endpoints(g, frac=(0.5, 0.5), width=1.0):
    """Short axis-aligned and diagonal lines whose endpoints sit at a given pixel fraction."""
    _ortho(g)
    g.glLineWidth(width)
    fx, fy = frac
    segs = []
    for k, (dx, dy) in enumerate([(1, 0), (0, 1), (-1, 0), (0, -1), (1, 1), (-1, 1), (1, -1), (-1, -1),
                                  (2, 1), (1, 2), (-2, 1), (-1, -2)]):
        bx, by = 6 + (k % 4) * 15, 6 + (k // 4) * 20
        L = 5
        segs.append((bx + fx, by + fy, bx + fx + dx * L, by + fy + dy * L))
    g.glColor4f(1.0, 1.0, 1.0, 1.0)
    _lines(g, segs)
    return _read(g)


def case_strip_loop(g, mode=E.GL_LINE_STRIP):
    _ortho(g)
    rng = np.random.default_rng(7)
    pts = rng.random((12, 2)) * 60 + 2
    cols = _colors(12, 3)
    g.glBegin(mode)
    for p, c in zip(pts, cols):
        g.glColor4f(*c)
        g.glVertex2f(float(p[0]), float(p[1]))
    g.glEnd()
    return _read(g)


def case_textured(g, width=1.0):
    _ortho(g)
    _texture(g)
    g.glLineWidth(width)
    g.glColor4f(1.0, 1.0, 1.0, 1.0)
    g.glBegin(E.GL_LINES)
    for k, (x1, y1, x2, y2) in enumerate(star_segments(24)):
        g.glTexCoord2f(0.1 * k, 0.0)
        g.glVertex2f(x1, y1)
        g.glTexCoord2f(0.3, 1.0 + 0.05 * k)
        g.glVertex2f(x2, y2)
    g.glEnd()
    return _read(g)


def case_perspective(g, textured=True):
    """Lines in a perspective view (perspective-correct interpolation), some crossing the view volume."""
    g.glViewport(0, 0, W, H)
    g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    g.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glTranslatef(0.0, 0.0, -3.0)
    g.glRotatef(-60.0, 1.0, 0.0, 0.0)
    if textured:
        _texture(g)
    g.glBegin(E.GL_LINES)
    rng = np.random.default_rng(11)
    for k in range(40):
        a, b = rng.random(3) * 4 - 2, rng.random(3) * 4 - 2
        g.glColor4f(*(float(v) for v in rng.random(4)))
        g.glTexCoord2f(float(a[0]), float(a[1]))
        g.glVertex3f(*(float(v) for v in a))
        g.glColor4f(*(float(v) for v in rng.random(4)))
        g.glTexCoord2f(float(b[0]), float(b[1]))
        g.glVertex3f(*(float(v) for v in b))
    g.glEnd()
    return _read(g)


def case_clipped(g, flat=False, width=1.0):
    """Lines from inside to far outside the view volume (the draw module's line clipper)."""
    _ortho(g)
    if flat:
        g.glShadeModel(E.GL_FLAT)
    g.glLineWidth(width)
    segs = [(32.2, 31.6, 32.2 + 90 * math.cos(a), 31.6 + 70 * math.sin(a)) for a in np.linspace(0, 6.2, 31)]
    segs += [(-20.0, 10.3, 90.0, 50.7), (10.5, -30.0, 40.5, 100.0), (-5.0, -5.0, 70.0, 70.0)]
    _lines(g, segs, colors=_colors(2 * len(segs), 4))
    return _read(g)


def case_depth(g):
    _ortho(g)
    g.glEnable(E.GL_DEPTH_TEST)
    g.glDepthFunc(E.GL_LESS)
    g.glBegin(E.GL_QUADS)
    g.glColor4f(0.2, 0.3, 0.4, 1.0)
    for x, y, z in ((0, 0, -0.5), (64, 0, 0.5), (64, 64, 0.5), (0, 64, -0.5)):
        g.glVertex3f(float(x), float(y), float(z))
    g.glEnd()
    g.glBegin(E.GL_LINES)
    for k, (x1, y1, x2, y2) in enumerate(star_segments(32)):
        g.glColor4f(1.0, 0.5, 0.25, 1.0)
        g.glVertex3f(x1, y1, 0.9 - 0.05 * k)
        g.glVertex3f(x2, y2, -0.9 + 0.05 * k)
    g.glEnd()
    return _read(g)


def case_points(g, size=1.0, flat=False, textured=False, frac=None):
    _ortho(g)
    if size != 1.0:
        g.glPointSize(size)
    if flat:
        g.glShadeModel(E.GL_FLAT)
    if textured:
        _texture(g)
    rng = np.random.default_rng(13)
    n = 40
    pts = rng.random((n, 2)) * 70 - 3
    if frac is not None:
        pts = np.floor(pts) + np.array(frac)
    g.glBegin(E.GL_POINTS)
    for k, p in enumerate(pts):
        g.glColor4f(*(float(v) for v in rng.random(4)))
        g.glTexCoord2f(float(rng.random()), float(rng.random()))
        g.glVertex3f(float(p[0]), float(p[1]), float(rng.random() * 1.8 - 0.9))
    g.glEnd()
    return _read(g)


def case_draw_arrays(g, mode=E.GL_LINE_LOOP):
    _ortho(g)
    rng = np.random.default_rng(17)
    pos = (rng.random((10, 2)) * 60 + 2).astype(np.float32)
    col = rng.random((10, 4)).astype(np.float32)
    g.glEnableClientState(E.GL_VERTEX_ARRAY)
    g.glEnableClientState(E.GL_COLOR_ARRAY)
    g.glVertexPointer(2, E.GL_FLOAT, 0, pos)
    g.glColorPointer(4, E.GL_FLOAT, 0, col)
    g.glDrawArrays(mode, 0, 10)
    g.glDisableClientState(E.GL_VERTEX_ARRAY)
    g.glDisableClientState(E.GL_COLOR_ARRAY)
    return _read(g)


def case_stipple(g, factor=1, pattern=0x0F0F, mode=E.GL_LINES, flat=False, width=1.0, perspective=False):
    """GL_LINE_STIPPLE (the draw module's stipple stage): a star, a strip or a perspective set."""
    if perspective:
        case_perspective_setup(g)
    else:
        _ortho(g)
    g.glEnable(E.GL_LINE_STIPPLE)
    g.glLineStipple(factor, pattern)
    g.glLineWidth(width)
    if flat:
        g.glShadeModel(E.GL_FLAT)
    if mode == E.GL_LINES:
        segs = star_segments(36, 32.2, 31.9, 2.0, 30.0)
        if perspective:
            segs = [(x / 16 - 2, y / 16 - 2, u / 16 - 2, v / 16 - 2) for x, y, u, v in segs]
        _lines(g, segs, colors=_colors(2 * len(segs), 9))
    else:
        rng = np.random.default_rng(19)
        g.glBegin(mode)
        for p in rng.random((14, 2)) * 70 - 3:
            g.glColor4f(*(float(v) for v in rng.random(4)))
            g.glVertex2f(float(p[0]), float(p[1]))
        g.glEnd()
    return _read(g)


def case_inset_viewport(g):
    """A viewport inside the framebuffer: wide points and lines near its edges (clipped by the view volume)."""
    _ortho(g)
    g.glViewport(8, 8, 48, 48)
    g.glPointSize(7.0)
    g.glBegin(E.GL_POINTS)
    for k, (x, y) in enumerate([(0.5, 30), (-0.5, 30), (63.5, 20), (64.5, 20), (30, -0.2), (30, 64.2), (40, 63.9)]):
        g.glColor4f(1.0, 0.1 * k, 0.5, 1.0)
        g.glVertex2f(float(x), float(y))
    g.glEnd()
    g.glLineWidth(5.0)
    g.glColor4f(0.2, 1.0, 0.4, 1.0)
    _lines(g, [(-10.0, 3.3, 80.0, 7.1), (60.2, -8.0, 62.9, 90.0), (5.0, 5.0, 5.0, 60.0)])
    return _read(g)


def case_fog_secondary(g, mode=E.GL_LINES, flat=False):
    """Fog (GL_LINEAR over eye distance) and the colour sum (GL_COLOR_SUM, secondary colours) on lines/points."""
    case_perspective_setup(g)
    g.glEnable(E.GL_FOG)
    g.glFogi(E.GL_FOG_MODE, E.GL_LINEAR)
    g.glFogf(E.GL_FOG_START, 1.5)
    g.glFogf(E.GL_FOG_END, 5.0)
    g.glFogfv(E.GL_FOG_COLOR, (0.3, 0.6, 0.9, 1.0))
    g.glEnable(E.GL_COLOR_SUM)
    if flat:
        g.glShadeModel(E.GL_FLAT)
    g.glPointSize(3.0)
    g.glLineWidth(2.0)
    rng = np.random.default_rng(23)
    g.glBegin(mode)
    for _ in range(40):
        g.glColor4f(*(float(v) for v in rng.random(4)))
        g.glSecondaryColor3f(*(float(v) for v in rng.random(3) * 0.5))
        g.glVertex3f(*(float(v) for v in rng.random(3) * 4 - 2))
    g.glEnd()
    return _read(g)


def case_list_and_elements(g):
    """GL_LINES compiled into a display list and called twice, then glDrawElements(GL_LINE_STRIP)."""
    _ortho(g)
    lst = g.glGenLists(1)
    g.glNewList(lst, E.GL_COMPILE)
    _lines(g, star_segments(20, 20.3, 20.6, 1.0, 15.0), colors=_colors(40, 5))
    g.glEndList()
    g.glCallList(lst)
    g.glTranslatef(24.0, 22.0, 0.0)
    g.glCallList(lst)
    g.glLoadIdentity()
    rng = np.random.default_rng(29)
    pos = (rng.random((8, 2)) * 60 + 2).astype(np.float32)
    col = rng.random((8, 4)).astype(np.float32)
    g.glEnableClientState(E.GL_VERTEX_ARRAY)
    g.glEnableClientState(E.GL_COLOR_ARRAY)
    g.glVertexPointer(2, E.GL_FLOAT, 0, pos)
    g.glColorPointer(4, E.GL_FLOAT, 0, col)
    g.glDrawElements(E.GL_LINE_STRIP, 6, E.GL_UNSIGNED_INT, np.array([0, 3, 5, 1, 7, 2], np.uint32))
    g.glDrawElements(E.GL_POINTS, 4, E.GL_UNSIGNED_INT, np.array([4, 6, 2, 0], np.uint32))
    g.glDisableClientState(E.GL_VERTEX_ARRAY)
    g.glDisableClientState(E.GL_COLOR_ARRAY)
    return _read(g)


def case_special(g, mode, pts, size=1.0):
    """NaN / Inf / huge positions (then one ordinary line): such lines and points draw nothing, like Mesa's."""
    _ortho(g)
    g.glPointSize(size)
    g.glLineWidth(size)
    g.glBegin(mode)
    for k, p in enumerate(pts):
        g.glColor4f(1.0, 0.3 * (k % 3), 0.5, 1.0)
        g.glVertex2f(*p)
    g.glEnd()
    g.glColor4f(0.0, 1.0, 0.0, 1.0)
    _lines(g, [(3.5, 60.5, 50.5, 60.5)])
    return _read(g)


_NAN, _INF = float("nan"), float("inf")
SPECIAL = {
    "special-lines-nan": (E.GL_LINES, [(10.5, 10.5), (_NAN, 20.0), (5.0, 30.0), (40.0, 35.0)], 1.0),
    "special-lines-inf": (E.GL_LINES, [(10.5, 10.5), (_INF, 20.0), (5.0, 30.0), (40.0, 35.0)], 1.0),
    "special-strip-nan": (E.GL_LINE_STRIP, [(10.5, 10.5), (30.0, _NAN), (5.0, 30.0), (40.0, 35.0)], 3.0),
    "special-points-nan": (E.GL_POINTS, [(10.5, 10.5), (_NAN, 20.0), (20.0, _NAN), (40.0, 35.0)], 3.0),
    "special-points-inf": (E.GL_POINTS, [(10.5, 10.5), (_INF, 20.0), (-_INF, 20.0), (40.0, 35.0)], 3.0),
    "special-lines-huge": (E.GL_LINES, [(-1e6, 10.3), (1e6, 50.6), (20.2, -3e5), (30.7, 4e5)], 2.0),
    # a NaN width or size is stored; the draw's CLAMP(NaN, min, max) gives the minimum
    "special-lines-nan-width": (E.GL_LINES, [(10.5, 10.5), (50.2, 20.7), (5.0, 30.0), (40.0, 55.0)], _NAN),
    "special-points-nan-size": (E.GL_POINTS, [(10.5, 10.5), (50.2, 20.7), (5.0, 30.0), (40.0, 55.0)], _NAN),
    "special-lines-width-300": (E.GL_LINE_STRIP, [(10.5, 10.5), (50.2, 20.7)], 300.0),
    "special-points-size-1000": (E.GL_POINTS, [(10.5, 10.5)], 1000.0),
}


def case_stipple_counter(g):
    """The stipple counter runs on across draws when a strip's first (resetting) segment is clipped away."""
    _ortho(g)
    g.glEnable(E.GL_LINE_STIPPLE)
    g.glLineStipple(1, 0x0F0F)
    g.glColor4f(1.0, 1.0, 1.0, 1.0)
    for strip in ([(2.5, 5.5), (13.5, 5.5)], [(-20.5, 90.5), (-10.5, 95.5), (2.5, 20.5), (60.5, 20.5)],
                  [(-20.5, 90.5), (-10.5, 95.5), (2.5, 30.5), (60.5, 30.5)], [(3.5, 40.5), (50.5, 44.5)]):
        g.glBegin(E.GL_LINE_STRIP)
        for p in strip:
            g.glVertex2f(*p)
        g.glEnd()
    return _read(g)


def case_perspective_setup(g):
    g.glViewport(0, 0, W, H)
    g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    g.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glTranslatef(0.0, 0.0, -3.0)
    g.glRotatef(-60.0, 1.0, 0.0, 0.0)


def cases() -> dict:
    """id -> a function of ``g`` drawing the scene and returning the read-back."""
    c = {
        "star-smooth": lambda g: case_star(g),
        "star-flat": lambda g: case_star(g, flat=True),
        "star-centres": lambda g: case_star(g, offset=(-0.3, -0.2)),
        "star-reversed": case_star_reversed,
        "strip": lambda g: case_strip_loop(g, E.GL_LINE_STRIP),
        "loop": lambda g: case_strip_loop(g, E.GL_LINE_LOOP),
        "textured": lambda g: case_textured(g),
        "perspective-textured": lambda g: case_perspective(g),
        "perspective-colour": lambda g: case_perspective(g, False),
        "clipped": lambda g: case_clipped(g),
        "clipped-flat": lambda g: case_clipped(g, flat=True),
        "depth": case_depth,
        "arrays-loop": lambda g: case_draw_arrays(g),
        "arrays-lines": lambda g: case_draw_arrays(g, E.GL_LINES),
        "arrays-points": lambda g: case_draw_arrays(g, E.GL_POINTS),
    }
    for frac in ((0.5, 0.5), (0.0, 0.0), (0.0, 0.5), (0.5, 0.0), (0.25, 0.75), (0.75, 0.25)):
        for width in (1.0, 2.0, 3.0):
            c[f"endpoints-{frac[0]}-{frac[1]}-w{width:g}"] = (lambda f, w: lambda g: case_grid_endpoints(g, f, w))(
                frac, width)
    for width in (1.5, 2.0, 2.5, 3.0, 4.0, 7.5):
        c[f"star-wide-{width:g}"] = (lambda w: lambda g: case_star(g, width=w))(width)
    c["textured-wide-3"] = lambda g: case_textured(g, 3.0)
    c["clipped-wide-4"] = lambda g: case_clipped(g, width=4.0)
    for size in (1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 9.5):
        c[f"points-{size:g}"] = (lambda s: lambda g: case_points(g, s))(size)
    c["points-flat-3"] = lambda g: case_points(g, 3.0, flat=True)
    c["points-textured-5"] = lambda g: case_points(g, 5.0, textured=True)
    for frac in ((0.0, 0.0), (0.5, 0.5), (0.5, 0.0)):
        for size in (1.0, 2.0, 3.0):
            c[f"points-frac-{frac[0]}-{frac[1]}-{size:g}"] = (lambda f, s: lambda g: case_points(g, s, frac=f))(
                frac, size)
    for factor, pattern in ((1, 0x0F0F), (1, 0xAAAA), (3, 0x1C47), (2, 0x00FF), (1, 0x0001), (256, 0x8001)):
        c[f"stipple-{factor}-{pattern:04x}"] = (lambda f, p: lambda g: case_stipple(g, f, p))(factor, pattern)
    c["inset-viewport"] = case_inset_viewport
    for name, (mode, pts, size) in SPECIAL.items():
        c[name] = (lambda m, p, z: lambda g: case_special(g, m, p, z))(mode, pts, size)
    c["list-and-elements"] = case_list_and_elements
    c["fog-secondary-lines"] = lambda g: case_fog_secondary(g)
    c["fog-secondary-strip-flat"] = lambda g: case_fog_secondary(g, E.GL_LINE_STRIP, True)
    c["points-fog-secondary"] = lambda g: case_fog_secondary(g, E.GL_POINTS)
    c["points-fog-secondary-flat"] = lambda g: case_fog_secondary(g, E.GL_POINTS, True)
    c["stipple-counter"] = case_stipple_counter
    c["stipple-strip"] = lambda g: case_stipple(g, 2, 0x3F3F, E.GL_LINE_STRIP)
    c["stipple-loop"] = lambda g: case_stipple(g, 1, 0x5F5F, E.GL_LINE_LOOP)
    c["stipple-flat"] = lambda g: case_stipple(g, 2, 0x0F0F, flat=True)
    c["stipple-wide-3"] = lambda g: case_stipple(g, 2, 0x0F0F, width=3.0)
    c["stipple-perspective"] = lambda g: case_stipple(g, 1, 0x3333, perspective=True)
    return c


def run_case(name: str, fn=None, keep_images: bool = False):
    """Draw case ``name`` on pygl_soft, replay its call log on Mesa, compare; returns :class:`Figures`."""
    return run_stream(fn or cases()[name], (W, H), keep_images)


def main():  # pragma: no cover - a table for the console
    for name in cases():
        fig = run_case(name)
        mark = "" if fig.exact == fig.pixels else ("  (expected)" if name in EXPECTED_FAILURES else "  FAIL")
        print(f"{name:32s} {fig}{mark}")


if __name__ == "__main__":  # pragma: no cover
    main()
