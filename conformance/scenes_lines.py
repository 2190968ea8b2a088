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
NaN / Inf / huge positions and NaN widths; glPolygonMode GL_LINE / GL_POINT on
every polygon type (front and back, culling, glFrontFace, flat shading,
blending to show double-drawn edges, clipping with edge flags, user clip
planes, perspective textures and fog, polygon offset LINE / POINT with its
once-per-draw decision, stipple), the stencil test on points, lines and
polygon edges (``stencil-*``, ``polymode-offset-*``: stencil and depth buffers
compared too), GL_POINT_DISTANCE_ATTENUATION with GL_POINT_SIZE_MIN / MAX.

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


# --------------------------------------------------------------------------- glPolygonMode (pipeline/polymode.py)

_MODE_NAMES = {E.GL_TRIANGLES: "tris", E.GL_TRIANGLE_STRIP: "strip", E.GL_TRIANGLE_FAN: "fan", E.GL_QUADS: "quads",
               E.GL_QUAD_STRIP: "quadstrip", E.GL_POLYGON: "polygon"}
_FILL_NAMES = {E.GL_LINE: "line", E.GL_POINT: "point", E.GL_FILL: "fill"}


def _poly_vertices(mode, rng, n):
    """Vertex positions for ``mode``: random for triangles, strips and fans; a convex ring for polygons."""
    if mode == E.GL_POLYGON:
        a = np.sort(rng.random(n)) * 2 * np.pi
        return np.stack([32 + 26 * np.cos(a), 32 + 26 * np.sin(a)], 1)
    if mode == E.GL_QUAD_STRIP:
        x = np.repeat(np.linspace(4, 60, n // 2), 2) + rng.random(n) * 3
        y = np.tile([8.0, 56.0], n // 2) + rng.random(n) * 6 - 3
        return np.stack([x, y], 1)
    return rng.random((n, 2)) * 64


def case_polymode(g, mode=E.GL_TRIANGLES, front=E.GL_LINE, back=E.GL_LINE, flat=False, cull=None,
                  front_face=E.GL_CCW, width=1.0, size=1.0, blend=False, n=12, seed=31, spread=1.0):
    """glPolygonMode on every primitive type: front and back modes, culling, glFrontFace, wide lines, big points.

    ``blend``: additive blending, so edges and vertices drawn twice (shared by two
    triangles of a strip or quad strip) show; ``spread`` > 1 puts vertices outside
    the view volume (the clipper's edge flags).
    """
    _ortho(g)
    g.glPolygonMode(E.GL_FRONT, front)
    g.glPolygonMode(E.GL_BACK, back)
    g.glFrontFace(front_face)
    if cull is not None:
        g.glEnable(E.GL_CULL_FACE)
        g.glCullFace(cull)
    if flat:
        g.glShadeModel(E.GL_FLAT)
    if blend:
        g.glEnable(E.GL_BLEND)
        g.glBlendFunc(E.GL_ONE, E.GL_ONE)
    g.glLineWidth(width)
    g.glPointSize(size)
    rng = np.random.default_rng(seed)
    pts = (_poly_vertices(mode, rng, n) - 32) * spread + 32
    g.glBegin(mode)
    for p in pts:
        c = rng.random(4) * (0.4 if blend else 1.0)
        g.glColor4f(*(float(v) for v in c))
        g.glVertex2f(float(p[0]), float(p[1]))
    g.glEnd()
    return _read(g)


def case_polymode_perspective(g, front=E.GL_LINE, back=E.GL_POINT, textured=True, fog=False, mode=E.GL_QUADS):
    """A perspective grid of quads crossing the near plane and the sides: clipping, textures, fog, depth."""
    case_perspective_setup(g)
    g.glEnable(E.GL_DEPTH_TEST)
    g.glPolygonMode(E.GL_FRONT, front)
    g.glPolygonMode(E.GL_BACK, back)
    g.glPointSize(2.0)
    if textured:
        _texture(g)
    if fog:
        g.glEnable(E.GL_FOG)
        g.glFogi(E.GL_FOG_MODE, E.GL_EXP)
        g.glFogf(E.GL_FOG_DENSITY, 0.3)
        g.glFogfv(E.GL_FOG_COLOR, (0.3, 0.6, 0.9, 1.0))
    rng = np.random.default_rng(37)
    g.glBegin(mode)
    for i in range(-4, 4):
        for j in range(-4, 4):
            quad = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)]
            if (i + j) & 1:
                quad = quad[::-1]  # back faces
            for x, y in quad:
                g.glColor4f(*(float(v) for v in rng.random(4)))
                g.glTexCoord2f(x * 0.3, y * 0.3)
                g.glVertex3f(float(x) * 0.7, float(y) * 0.7, float(rng.random() * 0.2))
    g.glEnd()
    return _read(g)


def case_polymode_userclip(g, front=E.GL_LINE, back=E.GL_LINE):
    """User clip planes cut the polygons: edges along them are drawn (NVIDIA's rule in draw_pipe_clip.c)."""
    _ortho(g)
    g.glPolygonMode(E.GL_FRONT, front)
    g.glPolygonMode(E.GL_BACK, back)
    g.glClipPlane(E.GL_CLIP_PLANE0, np.array([1.0, 0.3, 0.0, -20.0], np.float64))
    g.glClipPlane(E.GL_CLIP_PLANE1, np.array([-0.2, -1.0, 0.0, 50.0], np.float64))
    g.glEnable(E.GL_CLIP_PLANE0)
    g.glEnable(E.GL_CLIP_PLANE1)
    rng = np.random.default_rng(41)
    g.glBegin(E.GL_TRIANGLES)
    for p in rng.random((18, 2)) * 80 - 8:  # some vertices outside the view volume too
        g.glColor4f(*(float(v) for v in rng.random(4)))
        g.glVertex2f(float(p[0]), float(p[1]))
    g.glEnd()
    return _read(g)


def case_polymode_offset(g, front=E.GL_LINE, back=E.GL_LINE, caps=(E.GL_POLYGON_OFFSET_LINE,), factor=-1.0,
                         units=-4.0, first_back=False):
    """Polygon offset on unfilled polygons over a filled, depth-tested copy (draw_pipe_offset.c).

    The offset stage decides once per draw, from the first triangle's face
    (``first_back`` starts the draw with a back-facing one).
    """
    _ortho(g)
    g.glEnable(E.GL_DEPTH_TEST)
    g.glDepthFunc(E.GL_LESS)
    rng = np.random.default_rng(43)
    tris = []
    for k in range(8):
        c = rng.random(2) * 44 + 10
        p = [(c[0] + 12 * math.cos(a), c[1] + 12 * math.sin(a), float(rng.random() * 1.6 - 0.8))
             for a in (rng.random() * 6.3 + np.array([0, 2.1, 4.2]))]
        if (k == 0 and first_back) or (k > 0 and rng.random() < 0.4):
            p = p[::-1]
        tris.append(p)
    g.glColor4f(0.2, 0.3, 0.4, 1.0)
    g.glBegin(E.GL_TRIANGLES)
    for p in tris:
        for v in p:
            g.glVertex3f(*v)
    g.glEnd()
    g.glPolygonMode(E.GL_FRONT, front)
    g.glPolygonMode(E.GL_BACK, back)
    g.glPolygonOffset(factor, units)
    for c in caps:
        g.glEnable(c)
    g.glPointSize(3.0)
    g.glBegin(E.GL_TRIANGLES)
    for k, p in enumerate(tris):
        g.glColor4f(1.0, 0.1 * k, 0.5, 1.0)
        for v in p:
            g.glVertex3f(*v)
    g.glEnd()
    return _read(g)


def case_polymode_stipple(g, front=E.GL_LINE, mode=E.GL_TRIANGLES, offset_fill=False):
    """GL_LINE_STIPPLE on polygon edges (resets per triangle / quad / polygon); with offset, filled triangles too."""
    _ortho(g)
    g.glEnable(E.GL_LINE_STIPPLE)
    g.glLineStipple(2, 0x33FF)
    g.glPolygonMode(E.GL_FRONT_AND_BACK, front)
    if offset_fill:
        g.glEnable(E.GL_DEPTH_TEST)
        g.glEnable(E.GL_POLYGON_OFFSET_FILL)
        g.glPolygonOffset(2.0, 3.0)
    rng = np.random.default_rng(47)
    g.glBegin(mode)
    for p in _poly_vertices(mode, rng, 12):
        g.glColor4f(*(float(v) for v in rng.random(4)))
        g.glVertex3f(float(p[0]), float(p[1]), float(rng.random() * 1.6 - 0.8))
    g.glEnd()
    if offset_fill:  # a second, unoffset layer decides by depth what shows
        g.glDisable(E.GL_POLYGON_OFFSET_FILL)
        g.glDisable(E.GL_LINE_STIPPLE)
        g.glPolygonMode(E.GL_FRONT_AND_BACK, E.GL_FILL)
        g.glColor4f(1.0, 1.0, 1.0, 1.0)
        g.glDepthFunc(E.GL_LEQUAL)
        g.glBegin(E.GL_QUADS)
        for x, y, z in ((0, 0, -0.3), (64, 0, 0.2), (64, 64, 0.4), (0, 64, -0.1)):
            g.glVertex3f(float(x), float(y), float(z))
        g.glEnd()
    return _read(g)


def case_stencil_points_lines(g, kind="lines", two_sided=True):
    """The stencil test on lines, points and polygon edges: always the front state (even on a back face)."""
    _ortho(g)
    g.glClearStencil(0x5A)
    g.glClear(E.GL_STENCIL_BUFFER_BIT)
    g.glEnable(E.GL_STENCIL_TEST)
    g.glEnable(E.GL_DEPTH_TEST)
    g.glDepthFunc(E.GL_LESS)
    # a stencil pattern: a filled quad with INCR where it passes
    g.glStencilFunc(E.GL_ALWAYS, 0, 0xFF)
    g.glStencilOp(E.GL_KEEP, E.GL_KEEP, E.GL_INCR)
    g.glColor4f(0.1, 0.2, 0.3, 1.0)
    g.glBegin(E.GL_QUADS)
    for x, y, z in ((10, 6, 0.2), (50, 10, 0.2), (56, 52, -0.3), (6, 48, -0.3)):
        g.glVertex3f(float(x), float(y), float(z))
    g.glEnd()
    if two_sided:
        g.glStencilFuncSeparate(E.GL_FRONT, E.GL_EQUAL, 0x5B, 0xFF)
        g.glStencilOpSeparate(E.GL_FRONT, E.GL_INCR_WRAP, E.GL_DECR, E.GL_INVERT)
        g.glStencilFuncSeparate(E.GL_BACK, E.GL_NOTEQUAL, 0x5B, 0x0F)
        g.glStencilOpSeparate(E.GL_BACK, E.GL_ZERO, E.GL_REPLACE, E.GL_INCR)
        g.glStencilMaskSeparate(E.GL_BACK, 0xF0)
    else:
        g.glStencilFunc(E.GL_LEQUAL, 0x5A, 0xFE)
        g.glStencilOp(E.GL_DECR_WRAP, E.GL_REPLACE, E.GL_INCR)
    rng = np.random.default_rng(53)
    g.glPointSize(3.0)
    g.glLineWidth(2.0)
    if kind == "points":
        g.glBegin(E.GL_POINTS)
        for p in rng.random((60, 3)):
            g.glColor4f(*(float(v) for v in rng.random(4)))
            g.glVertex3f(float(p[0] * 64), float(p[1] * 64), float(p[2] * 1.6 - 0.8))
        g.glEnd()
    elif kind == "lines":
        g.glBegin(E.GL_LINES)
        for p in rng.random((40, 3)):
            g.glColor4f(*(float(v) for v in rng.random(4)))
            g.glVertex3f(float(p[0] * 64), float(p[1] * 64), float(p[2] * 1.6 - 0.8))
        g.glEnd()
    else:  # "polygon-lines" / "polygon-points": front and back faces drawn unfilled
        g.glPolygonMode(E.GL_FRONT_AND_BACK, E.GL_LINE if kind == "polygon-lines" else E.GL_POINT)
        g.glBegin(E.GL_TRIANGLES)
        for p in rng.random((30, 3)):
            g.glColor4f(*(float(v) for v in rng.random(4)))
            g.glVertex3f(float(p[0] * 64), float(p[1] * 64), float(p[2] * 1.6 - 0.8))
        g.glEnd()
    return _read(g)


def case_point_attenuation(g, att=(0.0, 0.0, 1.0), size=24.0, smin=None, smax=None, fade=None, polygon=False,
                           blend=False):
    """GL_POINT_DISTANCE_ATTENUATION in a perspective view (per-vertex sizes), with the min / max clamps and fade."""
    case_perspective_setup(g)
    g.glPointParameterfv(E.GL_POINT_DISTANCE_ATTENUATION, np.array(att, np.float32))
    if smin is not None:
        g.glPointParameterf(E.GL_POINT_SIZE_MIN, smin)
    if smax is not None:
        g.glPointParameterf(E.GL_POINT_SIZE_MAX, smax)
    if fade is not None:
        g.glPointParameterf(E.GL_POINT_FADE_THRESHOLD_SIZE, fade)
    if blend:
        g.glEnable(E.GL_BLEND)
        g.glBlendFunc(E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)
    g.glPointSize(size)
    rng = np.random.default_rng(59)
    if polygon:
        g.glPolygonMode(E.GL_FRONT_AND_BACK, E.GL_POINT)
        g.glBegin(E.GL_TRIANGLES)
    else:
        g.glBegin(E.GL_POINTS)
    for p in rng.random((45, 3)):
        g.glColor4f(*(float(v) for v in rng.random(4)))
        g.glVertex3f(float(p[0] * 4 - 2), float(p[1] * 4 - 2), float(p[2] * 2 - 1))
    g.glEnd()
    return _read(g)


def _attenuation_cases() -> dict:
    c = {}
    for name, kw in {
        "quadratic": dict(att=(0.0, 0.0, 1.0)),
        "linear": dict(att=(0.0, 1.0, 0.0), size=9.0),
        "constant": dict(att=(0.25, 0.0, 0.0), size=3.0),
        "mixed": dict(att=(0.5, 0.3, 0.2), size=17.0),
        "negative": dict(att=(-2.0, 0.1, 0.05), size=6.0),
        "min-max": dict(att=(0.0, 0.0, 1.0), size=30.0, smin=3.5, smax=7.5),
        "max-below-min": dict(att=(0.0, 0.0, 1.0), smin=6.0, smax=2.0),
        "min-below-1": dict(att=(0.0, 0.0, 4.0), size=3.0, smin=0.25),
        "huge": dict(att=(0.0, 0.0, 1e-4), size=200.0),
        "fade": dict(att=(0.0, 0.0, 1.0), size=6.0, fade=5.0, blend=True),
        "polygon-points": dict(att=(0.0, 0.0, 1.0), size=20.0, polygon=True),
    }.items():
        c[f"points-attenuation-{name}"] = (lambda k: lambda g: case_point_attenuation(g, **k))(kw)
    c["points-size-min-max-plain"] = lambda g: case_points_clamped(g)
    return c


def case_points_clamped(g):
    """GL_POINT_SIZE_MIN / MAX without attenuation: glPointSize is clamped to them (st_atom_rasterizer.c)."""
    _ortho(g)
    rng = np.random.default_rng(61)
    for size, lo, hi in ((1.0, 4.0, 9.0), (12.0, 1.0, 5.0), (3.0, 0.0, 255.0), (2.0, 6.0, 3.0)):
        g.glPointSize(size)
        g.glPointParameterf(E.GL_POINT_SIZE_MIN, lo)
        g.glPointParameterf(E.GL_POINT_SIZE_MAX, hi)
        g.glBegin(E.GL_POINTS)
        for p in rng.random((6, 2)) * 64:
            g.glColor4f(*(float(v) for v in rng.random(4)))
            g.glVertex2f(float(p[0]), float(p[1]))
        g.glEnd()
    return _read(g)


def case_polymode_offset_polygons(g, flush=False, mode=E.GL_POLYGON):
    """Consecutive GL_POLYGONs (never joined) share one draw_vbo: the first one's face decides the offset for all.

    ``flush``: a state change between them (a new draw_vbo, a new decision).
    """
    _ortho(g)
    g.glEnable(E.GL_DEPTH_TEST)
    g.glDepthFunc(E.GL_LESS)
    rng = np.random.default_rng(67)
    polys = []
    for k in range(6):
        c = rng.random(2) * 40 + 12
        a = np.sort(rng.random(5)) * 2 * np.pi
        p = [(float(c[0] + 11 * math.cos(t)), float(c[1] + 11 * math.sin(t)), float(rng.random() * 1.2 - 0.6))
             for t in a]
        polys.append(p[::-1] if k in (0, 3) else p)  # the first one back-facing
    g.glColor4f(0.2, 0.3, 0.4, 1.0)
    for p in polys:
        g.glBegin(mode)
        for v in p:
            g.glVertex3f(*v)
        g.glEnd()
    g.glPolygonMode(E.GL_FRONT, E.GL_LINE)
    g.glPolygonMode(E.GL_BACK, E.GL_FILL)
    g.glEnable(E.GL_POLYGON_OFFSET_LINE)
    g.glPolygonOffset(-1.0, -6.0)
    for k, p in enumerate(polys):
        if flush and k == 2:
            g.glLineWidth(2.0)
            g.glLineWidth(1.0)
        g.glColor4f(1.0, 0.15 * k, 0.5, 1.0)
        g.glBegin(mode)
        for v in p:
            g.glVertex3f(*v)
        g.glEnd()
    return _read(g)


def case_stipple_triangles_between(g, outside=True):
    """A filled triangle between two stippled strips: through the draw module's pipeline (a vertex
    outside the view volume) ``stipple_reset_tri`` zeroes the counter; on the direct path nothing does."""
    _ortho(g)
    g.glEnable(E.GL_LINE_STIPPLE)
    g.glLineStipple(1, 0x0F0F)
    g.glColor4f(1.0, 1.0, 1.0, 1.0)
    g.glBegin(E.GL_LINE_STRIP)
    for p in ((2.5, 5.5), (13.5, 5.5), (-20.5, 90.5)):
        g.glVertex2f(*p)
    g.glEnd()
    g.glColor4f(0.3, 0.5, 0.7, 1.0)
    g.glBegin(E.GL_TRIANGLES)
    for p in ((30.5, 30.5), (90.0 if outside else 50.0, 30.0), (40.5, 45.5)):
        g.glVertex2f(*p)
    g.glEnd()
    g.glColor4f(1.0, 1.0, 1.0, 1.0)
    g.glBegin(E.GL_LINE_STRIP)
    for p in ((-20.5, 90.5), (-10.5, 95.5), (2.5, 50.5), (60.5, 50.5)):
        g.glVertex2f(*p)
    g.glEnd()
    return _read(g)


def case_stipple_points_between(g, outside=True):
    """A point draw between two stippled strips: through the draw module's pipeline (a vertex outside)
    the stipple stage's ``stipple_reset_point`` zeroes the counter; on the direct path nothing does."""
    _ortho(g)
    g.glEnable(E.GL_LINE_STIPPLE)
    g.glLineStipple(1, 0x0F0F)
    g.glColor4f(1.0, 1.0, 1.0, 1.0)
    g.glBegin(E.GL_LINE_STRIP)
    for p in ((2.5, 5.5), (13.5, 5.5), (-20.5, 90.5)):
        g.glVertex2f(*p)
    g.glEnd()
    g.glBegin(E.GL_POINTS)
    for p in ((30.5, 30.5), (90.0, 30.0) if outside else (40.5, 30.5)):
        g.glVertex2f(*p)
    g.glEnd()
    g.glBegin(E.GL_LINE_STRIP)
    for p in ((-20.5, 90.5), (-10.5, 95.5), (2.5, 40.5), (60.5, 40.5)):
        g.glVertex2f(*p)
    g.glEnd()
    return _read(g)


def case_sprites(g, size=8.0, replace=True, origin=None, perspective=False, polygon=False, attenuate=False,
                 unit1=False, frac=None):
    """GL_POINT_SPRITE: quads of the exact size, GL_COORD_REPLACE texture coordinates, GL_POINT_SPRITE_COORD_ORIGIN."""
    if perspective:
        case_perspective_setup(g)
    else:
        _ortho(g)
    _texture(g, 8)
    if unit1:  # a second unit: only its coordinates replaced
        g.glActiveTexture(E.GL_TEXTURE1)
        _texture(g, 4, 9)
        g.glTexEnvi(E.GL_POINT_SPRITE, E.GL_COORD_REPLACE, E.GL_TRUE)
        g.glActiveTexture(E.GL_TEXTURE0)
    g.glEnable(E.GL_POINT_SPRITE)
    if replace:
        g.glTexEnvi(E.GL_POINT_SPRITE, E.GL_COORD_REPLACE, E.GL_TRUE)
    if origin is not None:
        g.glPointParameteri(E.GL_POINT_SPRITE_COORD_ORIGIN, origin)
    if attenuate:
        g.glPointParameterfv(E.GL_POINT_DISTANCE_ATTENUATION, np.array([0.0, 0.0, 1.0], np.float32))
    g.glPointSize(size)
    rng = np.random.default_rng(71)
    if polygon:
        g.glPolygonMode(E.GL_FRONT_AND_BACK, E.GL_POINT)
        g.glBegin(E.GL_TRIANGLES)
    else:
        g.glBegin(E.GL_POINTS)
    for _ in range(24):
        g.glColor4f(*(float(v) for v in rng.random(4) * 0.5 + 0.5))
        g.glTexCoord2f(*(float(v) for v in rng.random(2)))
        if unit1:
            g.glMultiTexCoord2f(E.GL_TEXTURE1, *(float(v) for v in rng.random(2)))
        if perspective:
            g.glVertex3f(*(float(v) for v in rng.random(3) * 4 - 2))
        else:
            p = rng.random(2) * 70 - 3
            if frac is not None:
                p = np.floor(p) + np.array(frac)
            g.glVertex3f(float(p[0]), float(p[1]), float(rng.random() - 0.5))
    g.glEnd()
    return _read(g)


def case_sprite_const_texcoord(g):
    """GL_POINT_SPRITE on: filter_fp_input_mask keeps every texture coordinate an input, even a constant one."""
    case_perspective_setup(g)
    _texture(g, 8)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, E.GL_LINEAR)
    g.glEnable(E.GL_POINT_SPRITE)
    g.glTexCoord2f(0.37, 0.61)
    g.glColor4f(1.0, 1.0, 1.0, 1.0)
    g.glBegin(E.GL_QUADS)
    for x, y in ((-2, -2), (2, -2), (2, 2), (-2, 2)):
        g.glVertex3f(float(x), float(y), 0.0)
    g.glEnd()
    return _read(g)


def _sprite_cases() -> dict:
    c = {}
    for size in (1.0, 2.0, 2.5, 4.0, 7.3, 16.0):
        c[f"sprites-{size:g}"] = (lambda z: lambda g: case_sprites(g, z))(size)
    for frac in ((0.0, 0.0), (0.5, 0.5), (0.25, 0.75)):
        for size in (3.0, 4.0):
            c[f"sprites-frac-{frac[0]}-{frac[1]}-{size:g}"] = (lambda f, z: lambda g: case_sprites(g, z, frac=f))(
                frac, size)
    c["sprites-no-replace"] = lambda g: case_sprites(g, 6.0, replace=False)
    c["sprites-lower-left"] = lambda g: case_sprites(g, 9.0, origin=E.GL_LOWER_LEFT)
    c["sprites-upper-left"] = lambda g: case_sprites(g, 9.0, origin=E.GL_UPPER_LEFT)
    c["sprites-perspective"] = lambda g: case_sprites(g, 10.0, perspective=True)
    c["sprites-attenuated"] = lambda g: case_sprites(g, 30.0, perspective=True, attenuate=True)
    c["sprites-polygon-points"] = lambda g: case_sprites(g, 5.0, polygon=True)
    c["sprites-unit1"] = lambda g: case_sprites(g, 7.0, replace=False, unit1=True)
    c["sprites-enabled-const-texcoord-quad"] = case_sprite_const_texcoord
    return c


def case_smooth(g, kind="lines", width=1.0, size=1.0, blend=True, flat=False, perspective=False, textured=False,
                stipple=False, depth=False, stencil=False, polygon=None, attenuate=False, loop=False):
    """GL_LINE_SMOOTH / GL_POINT_SMOOTH (the aaline / aapoint stages): coverage in alpha, optionally blended."""
    if perspective:
        case_perspective_setup(g)
    else:
        _ortho(g)
    g.glEnable(E.GL_LINE_SMOOTH if kind in ("lines", "strip") or polygon == E.GL_LINE else E.GL_POINT_SMOOTH)
    if blend:
        g.glEnable(E.GL_BLEND)
        g.glBlendFunc(E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)
    if flat:
        g.glShadeModel(E.GL_FLAT)
    if textured:
        _texture(g)
    if stipple:
        g.glEnable(E.GL_LINE_STIPPLE)
        g.glLineStipple(2, 0x3F3F)
    if depth:
        g.glEnable(E.GL_DEPTH_TEST)
    if stencil:
        g.glClearStencil(0x40)
        g.glClear(E.GL_STENCIL_BUFFER_BIT)
        g.glEnable(E.GL_STENCIL_TEST)
        g.glStencilFuncSeparate(E.GL_FRONT, E.GL_ALWAYS, 0x11, 0xFF)
        g.glStencilOpSeparate(E.GL_FRONT, E.GL_KEEP, E.GL_KEEP, E.GL_INCR)
        g.glStencilFuncSeparate(E.GL_BACK, E.GL_ALWAYS, 0x22, 0xFF)
        g.glStencilOpSeparate(E.GL_BACK, E.GL_KEEP, E.GL_KEEP, E.GL_REPLACE)
    if attenuate:
        g.glPointParameterfv(E.GL_POINT_DISTANCE_ATTENUATION, np.array([0.0, 0.0, 1.0], np.float32))
    g.glLineWidth(width)
    g.glPointSize(size)
    rng = np.random.default_rng(73)
    if polygon is not None:
        g.glPolygonMode(E.GL_FRONT_AND_BACK, polygon)
        mode = E.GL_TRIANGLES
    else:
        mode = {"lines": E.GL_LINES, "strip": E.GL_LINE_LOOP if loop else E.GL_LINE_STRIP, "points": E.GL_POINTS}[kind]
    g.glBegin(mode)
    for k in range(30):
        g.glColor4f(*(float(v) for v in rng.random(4) * 0.7 + 0.3))
        g.glTexCoord2f(*(float(v) for v in rng.random(2)))
        if perspective:
            g.glVertex3f(*(float(v) for v in rng.random(3) * 4 - 2))
        else:
            p = rng.random(2) * 76 - 6
            if k % 5 == 0:
                p = np.floor(p) + 0.5
            g.glVertex3f(float(p[0]), float(p[1]), float(rng.random() * 1.6 - 0.8))
    g.glEnd()
    return _read(g)


def _smooth_cases() -> dict:
    c = {}
    for width in (1.0, 1.5, 2.0, 3.0, 5.5):
        c[f"smooth-lines-{width:g}"] = (lambda w: lambda g: case_smooth(g, "lines", width=w))(width)
    for size in (1.0, 2.0, 2.5, 3.0, 5.0, 8.5):
        c[f"smooth-points-{size:g}"] = (lambda z: lambda g: case_smooth(g, "points", size=z))(size)
    c["smooth-lines-unblended"] = lambda g: case_smooth(g, "lines", 2.0, blend=False)
    c["smooth-points-unblended"] = lambda g: case_smooth(g, "points", size=6.0, blend=False)
    c["smooth-strip-flat"] = lambda g: case_smooth(g, "strip", 1.5, flat=True)
    c["smooth-loop-flat-perspective"] = lambda g: case_smooth(g, "strip", 2.0, flat=True, perspective=True, loop=True)
    c["smooth-lines-perspective-textured"] = lambda g: case_smooth(g, "lines", 2.0, perspective=True, textured=True)
    c["smooth-points-perspective-textured"] = lambda g: case_smooth(g, "points", size=7.0, perspective=True,
                                                                    textured=True)
    c["smooth-points-attenuated"] = lambda g: case_smooth(g, "points", size=25.0, perspective=True, attenuate=True)
    c["smooth-lines-stipple"] = lambda g: case_smooth(g, "strip", 1.0, stipple=True)
    c["smooth-lines-depth"] = lambda g: case_smooth(g, "lines", 3.0, depth=True)
    c["smooth-lines-stencil"] = lambda g: case_smooth(g, "lines", 2.0, stencil=True)
    c["smooth-points-stencil"] = lambda g: case_smooth(g, "points", size=4.0, stencil=True)
    c["smooth-polygon-lines"] = lambda g: case_smooth(g, polygon=E.GL_LINE, width=1.5)
    c["smooth-polygon-points"] = lambda g: case_smooth(g, polygon=E.GL_POINT, size=4.0)
    return c


def _polymode_cases() -> dict:
    c = {}
    for mode, mname in _MODE_NAMES.items():
        n = 12 if mode != E.GL_POLYGON else 9
        for front, back in ((E.GL_LINE, E.GL_LINE), (E.GL_POINT, E.GL_POINT), (E.GL_LINE, E.GL_FILL),
                            (E.GL_FILL, E.GL_POINT), (E.GL_POINT, E.GL_LINE)):
            c[f"polymode-{mname}-{_FILL_NAMES[front]}-{_FILL_NAMES[back]}"] = (
                lambda m, f, b, k: lambda g: case_polymode(g, m, f, b, n=k))(mode, front, back, n)
        c[f"polymode-{mname}-line-flat"] = (lambda m, k: lambda g: case_polymode(g, m, flat=True, n=k))(mode, n)
        c[f"polymode-{mname}-line-blend"] = (lambda m, k: lambda g: case_polymode(g, m, blend=True, n=k))(mode, n)
        c[f"polymode-{mname}-point-blend"] = (lambda m, k: lambda g: case_polymode(
            g, m, E.GL_POINT, E.GL_POINT, blend=True, size=3.0, n=k))(mode, n)
        c[f"polymode-{mname}-clipped"] = (lambda m, k: lambda g: case_polymode(
            g, m, E.GL_LINE, E.GL_POINT, blend=True, spread=1.8, size=2.0, n=k))(mode, n)
    for cull in (E.GL_FRONT, E.GL_BACK, E.GL_FRONT_AND_BACK):
        c[f"polymode-cull-{cull:x}"] = (lambda cu: lambda g: case_polymode(
            g, E.GL_TRIANGLE_STRIP, E.GL_LINE, E.GL_POINT, cull=cu, size=2.0))(cull)
    c["polymode-frontface-cw"] = lambda g: case_polymode(g, E.GL_TRIANGLES, E.GL_LINE, E.GL_FILL, front_face=E.GL_CW)
    c["polymode-wide"] = lambda g: case_polymode(g, E.GL_TRIANGLE_FAN, E.GL_LINE, E.GL_POINT, width=3.0, size=5.0)
    c["polymode-wide-flat-blend"] = lambda g: case_polymode(g, E.GL_QUADS, E.GL_LINE, E.GL_POINT, flat=True,
                                                             width=2.5, size=4.0, blend=True)
    c["polymode-degenerate"] = lambda g: case_polymode(g, E.GL_TRIANGLES, E.GL_LINE, E.GL_POINT, spread=0.0,
                                                       size=3.0)
    c["polymode-perspective-textured"] = lambda g: case_polymode_perspective(g)
    c["polymode-perspective-fog-points"] = lambda g: case_polymode_perspective(g, E.GL_POINT, E.GL_LINE, False, True)
    c["polymode-perspective-tris-line-fill"] = lambda g: case_polymode_perspective(
        g, E.GL_LINE, E.GL_FILL, True, False, E.GL_TRIANGLE_STRIP)
    c["polymode-userclip"] = lambda g: case_polymode_userclip(g)
    c["polymode-userclip-points"] = lambda g: case_polymode_userclip(g, E.GL_POINT, E.GL_LINE)
    c["polymode-offset-line"] = lambda g: case_polymode_offset(g)
    c["polymode-offset-point"] = lambda g: case_polymode_offset(g, E.GL_POINT, E.GL_POINT,
                                                                (E.GL_POLYGON_OFFSET_POINT,))
    c["polymode-offset-fill-only"] = lambda g: case_polymode_offset(g, caps=(E.GL_POLYGON_OFFSET_FILL,))
    c["polymode-offset-mixed"] = lambda g: case_polymode_offset(g, E.GL_LINE, E.GL_FILL,
                                                                (E.GL_POLYGON_OFFSET_LINE,), -2.0, -8.0)
    c["polymode-offset-mixed-first-back"] = lambda g: case_polymode_offset(
        g, E.GL_LINE, E.GL_FILL, (E.GL_POLYGON_OFFSET_LINE,), -2.0, -8.0, first_back=True)
    c["polymode-offset-positive"] = lambda g: case_polymode_offset(g, E.GL_LINE, E.GL_POINT,
                                                                   tuple(_OFFSET), 3.0, 40.0)
    c["polymode-offset-polygons-one-draw"] = lambda g: case_polymode_offset_polygons(g)
    c["polymode-offset-polygons-flushed"] = lambda g: case_polymode_offset_polygons(g, flush=True)
    c["polymode-offset-strips-one-draw"] = lambda g: case_polymode_offset_polygons(g, mode=E.GL_TRIANGLE_FAN)
    c["stipple-points-between-clipped"] = lambda g: case_stipple_points_between(g)
    c["stipple-points-between-direct"] = lambda g: case_stipple_points_between(g, False)
    c["stipple-triangles-between-clipped"] = lambda g: case_stipple_triangles_between(g)
    c["stipple-triangles-between-direct"] = lambda g: case_stipple_triangles_between(g, False)
    c["polymode-stipple-tris"] = lambda g: case_polymode_stipple(g)
    c["polymode-stipple-quads"] = lambda g: case_polymode_stipple(g, mode=E.GL_QUADS)
    c["polymode-stipple-polygon"] = lambda g: case_polymode_stipple(g, mode=E.GL_POLYGON)
    c["stipple-offset-fill-tris"] = lambda g: case_polymode_stipple(g, E.GL_FILL, offset_fill=True)
    for kind in ("lines", "points", "polygon-lines", "polygon-points"):
        for two in (True, False):
            c[f"stencil-{kind}{'-two-sided' if two else ''}"] = (lambda k, t: lambda g: case_stencil_points_lines(
                g, k, t))(kind, two)
    return c


_OFFSET = (E.GL_POLYGON_OFFSET_FILL, E.GL_POLYGON_OFFSET_LINE, E.GL_POLYGON_OFFSET_POINT)

#: cases whose stencil and depth buffers are compared as well (:func:`compare_buffers`)
BUFFER_CASES = ("stencil-", "polymode-offset-", "smooth-lines-stencil", "smooth-points-stencil",
                "smooth-lines-depth")


def compare_buffers(ctx, gl):
    """(values, exact values, max difference) of the stencil and depth buffers, pygl_soft's against Mesa's."""
    st = np.frombuffer(gl.glReadPixels(0, 0, W, H, E.GL_STENCIL_INDEX, E.GL_UNSIGNED_BYTE), np.uint8).reshape(H, W)
    depth = np.frombuffer(gl.glReadPixels(0, 0, W, H, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT),
                          np.uint32).reshape(H, W) >> 8
    d_st = np.abs(st.astype(np.int64) - ctx.window.stencil)
    d_z = np.abs(depth.astype(np.int64) - ctx.window.depth)
    return st.size + depth.size, int((d_st == 0).sum() + (d_z == 0).sum()), int(max(d_st.max(), d_z.max()))


def case_scissor(g, prim: str):
    """The scissor box on points, wide points, sprites, lines, stippled lines and GL_LINE polygons."""
    g.glEnable(E.GL_SCISSOR_TEST)
    g.glScissor(9, 13, 37, 29)
    if prim == "points":
        g.glPointSize(5.0)
    elif prim == "sprites":
        g.glEnable(E.GL_POINT_SPRITE)
        g.glPointSize(6.5)
    elif prim == "stipple":
        g.glEnable(E.GL_LINE_STIPPLE)
        g.glLineStipple(2, 0x3C5A)
    elif prim == "polygon-line":
        g.glPolygonMode(E.GL_FRONT_AND_BACK, E.GL_LINE)
    if prim == "polygon-line":
        g.glBegin(E.GL_TRIANGLES)
        for k in range(4):
            for a in (0.0, 2.1, 4.2):
                g.glColor3f(0.2 + 0.2 * k, 1.0 - 0.2 * k, a / 4.2)
                g.glVertex2f(0.9 * np.cos(a + k) * (1 - 0.2 * k), 0.9 * np.sin(a + k) * (1 - 0.2 * k))
        g.glEnd()
        return _read(g)
    mode = E.GL_POINTS if prim in ("points", "sprites") else E.GL_LINES
    g.glBegin(mode)
    for k in range(24):
        g.glColor3f(k / 23.0, 1.0 - k / 23.0, 0.5)
        g.glVertex2f(-0.95 + 0.08 * k, 0.9 * np.sin(0.7 * k))
    g.glEnd()
    return _read(g)


def case_scissor_sprite_edges(g):
    """Point sprites of three sizes straddling the scissor box's lower and upper edges at fractional rows
    (on a y-inverted window llvmpipe keeps one more stored row of sprites at the lower GL edge: measured)."""
    g.glEnable(E.GL_SCISSOR_TEST)
    g.glScissor(5, 13, 50, 30)
    g.glEnable(E.GL_POINT_SPRITE)
    for size, base in ((1.0, 0.0), (4.0, 0.5), (6.5, 1.25)):
        g.glPointSize(size)
        g.glBegin(E.GL_POINTS)
        for k in range(12):
            for edge in (13.0, 43.0):
                wy = edge + base + 0.13 * k - 0.8
                g.glColor3f(1.0, k / 11.0, size / 6.5)
                g.glVertex2f(-0.8 + 0.14 * k, wy / 32.0 - 1.0)
        g.glEnd()
    return _read(g)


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
    for prim in ("points", "sprites", "lines", "stipple", "polygon-line"):
        c[f"scissor-{prim}"] = (lambda p: lambda g: case_scissor(g, p))(prim)
    c["scissor-sprite-edges"] = case_scissor_sprite_edges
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
    # a strip / loop shares its vertices: the flatshade stage colours a copy, not the shared vertex
    c["stipple-strip-flat"] = lambda g: case_stipple(g, 1, 0x3F3F, E.GL_LINE_STRIP, flat=True)
    c["stipple-loop-flat-perspective"] = lambda g: case_stipple(g, 1, 0x7777, E.GL_LINE_LOOP, flat=True,
                                                               perspective=True)
    c["stipple-wide-3"] = lambda g: case_stipple(g, 2, 0x0F0F, width=3.0)
    c["stipple-perspective"] = lambda g: case_stipple(g, 1, 0x3333, perspective=True)
    c.update(_polymode_cases())
    c.update(_attenuation_cases())
    c.update(_sprite_cases())
    c.update(_smooth_cases())
    return c


def run_case(name: str, fn=None, keep_images: bool = False):
    """Draw case ``name`` on pygl_soft, replay its call log on Mesa, compare; returns :class:`Figures`."""
    buffers = compare_buffers if name.startswith(BUFFER_CASES) else None
    return run_stream(fn or cases()[name], (W, H), keep_images, buffers=buffers)


def main():  # pragma: no cover - a table for the console
    for name in cases():
        fig = run_case(name)
        mark = "" if fig.exact == fig.pixels else ("  (expected)" if name in EXPECTED_FAILURES else "  FAIL")
        print(f"{name:32s} {fig}{mark}")


if __name__ == "__main__":  # pragma: no cover
    main()
