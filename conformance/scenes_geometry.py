"""Stiff and extreme geometry through the GL API: pygl_soft against Mesa llvmpipe, every pixel (issue 4).

Each case is a named GL call stream (:class:`Case`: a function of the GL
module): a seeded RGBA8 texture with a mip chain on unit 0 (MODULATE,
LINEAR_MIPMAP_LINEAR, REPEAT), the case's projection and primitives, then
glReadPixels. The stream is drawn by pygl_soft, its call log replayed on a
fresh Mesa context and the read-backs compared pixel by pixel
(:func:`run_case`, figures as :class:`conformance.scenes_quads.Figures`).

Families: the vbo exec quirks (consecutive glBegin/glEnd primitives drawn
as one draw, attributes given only outside glBegin/glEnd read as
constants), triangles crossing the near plane, vertices with w near 0 and
below 0, sub-pixel triangles, long thin slivers, window coordinates near
+-1e6, degenerate triangles, NaN and Inf in positions and attributes, huge
and tiny depth ranges.

Run as a script for the table: ``python -m conformance.scenes_geometry``.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from pygl_soft.core import enums as E
from conformance.scenes_quads import run_stream, run_table

#: known inexact cases: id -> (figures, reason)
EXPECTED_FAILURES: dict = {}

SIZE = 48


@dataclass(frozen=True)
class Case:
    """One scene: ``body(g)`` issues the primitives after the common set-up."""

    id: str
    body: Callable
    perspective: bool = True
    size: int = SIZE
    depth: bool = False
    texture: bool = True


def _setup(g, case: Case):
    rng = np.random.default_rng(7)
    if case.texture:
        tex = g.glGenTextures(1)
        g.glBindTexture(E.GL_TEXTURE_2D, tex)
        w = 16
        level = 0
        while True:
            img = rng.integers(0, 256, (w, w, 4), dtype=np.uint8)
            g.glTexImage2D(E.GL_TEXTURE_2D, level, E.GL_RGBA8, w, w, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, img)
            if w == 1:
                break
            w //= 2
            level += 1
        g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_LINEAR_MIPMAP_LINEAR)
        g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, E.GL_LINEAR)
        g.glEnable(E.GL_TEXTURE_2D)
    g.glViewport(0, 0, case.size, case.size)
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    if case.perspective:
        g.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0)
    else:
        g.glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glClearColor(0.1, 0.2, 0.3, 0.4)
    g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)
    if case.depth:
        g.glEnable(E.GL_DEPTH_TEST)


def draw(g, case: Case) -> bytes:
    """Issue the case through ``g``; return the read-back."""
    _setup(g, case)
    case.body(g)
    return g.glReadPixels(0, 0, case.size, case.size, E.GL_RGBA, E.GL_UNSIGNED_BYTE)


def run_case(case: Case, keep_images: bool = False):
    """Draw ``case`` on pygl_soft, replay it on Mesa, compare; returns :class:`Figures` (and images)."""
    return run_stream(lambda g: draw(g, case), (case.size, case.size), keep_images)


# ----------------------------------------------------------------------------------------------
# helpers: each vertex is (x, y, z[, w]) with an optional colour and texture coordinate

def _prim(g, mode, verts, colors=None, tcs=None):
    g.glBegin(mode)
    for k, v in enumerate(verts):
        if colors is not None:
            g.glColor4f(*colors[k % len(colors)])
        if tcs is not None:
            g.glTexCoord4f(*tcs[k % len(tcs)]) if len(tcs[0]) == 4 else g.glTexCoord2f(*tcs[k % len(tcs)])
        if len(v) == 4:
            g.glVertex4f(*v)
        else:
            g.glVertex3f(*v)
    g.glEnd()


_COLS = ((0.9, 0.3, 0.2, 1.0), (0.2, 0.8, 0.4, 0.9), (0.3, 0.4, 0.95, 0.8), (1.0, 1.0, 0.3, 0.7))
_TCS = ((0.0, 0.0), (3.0, 0.0), (3.0, 3.0), (0.0, 3.0))


def _floor_quad(y0, y1, x0=-2.0, x1=2.0, level=-1.0, z0=-1.0, z1=-12.0):
    """A floor quad from depth z0 to z1 (eye space), spanning [y0, y1] of its length."""
    za, zb = z0 + (z1 - z0) * y0, z0 + (z1 - z0) * y1
    return [(x0, level, za), (x1, level, za), (x1, level, zb), (x0, level, zb)]


def _two_quads_near(g):
    # the first quad reaches z = -0.5 (in front of the near plane): with the second, one draw
    _prim(g, E.GL_QUADS, _floor_quad(0.0, 0.5, z0=-0.5), _COLS, _TCS)
    _prim(g, E.GL_QUADS, _INSIDE, _COLS, _TCS)


#: a floor quad wholly inside the view volume
_INSIDE = _floor_quad(0.0, 1.0, x0=-0.6, x1=0.7, level=-0.55, z0=-1.6, z1=-12.0)


def _two_quads_redundant(g):
    _prim(g, E.GL_QUADS, _floor_quad(0.0, 0.5, z0=-0.5), _COLS, _TCS)
    g.glMatrixMode(E.GL_MODELVIEW)  # the current mode: no flush, still one draw
    g.glEnable(E.GL_TEXTURE_2D)     # already enabled: no flush
    g.glDisable(E.GL_BLEND)         # already disabled: no flush
    _prim(g, E.GL_QUADS, _INSIDE, _COLS, _TCS)


def _two_quads_near_split(g):
    _prim(g, E.GL_QUADS, _floor_quad(0.0, 0.5, z0=-0.5), _COLS, _TCS)
    g.glLoadIdentity()  # a state command (flushes even when it changes nothing): two draws
    _prim(g, E.GL_QUADS, _INSIDE, _COLS, _TCS)


def _two_quads_color_upgrade(g):
    # the second quad's texture coordinate has a larger size (4 > 2): it grows the vertex format (vbo_exec_wrap_upgrade_vertex), which draws the first quad alone
    _prim(g, E.GL_QUADS, _floor_quad(0.0, 0.5, z0=-0.5), _COLS, _TCS)
    _prim(g, E.GL_QUADS, _INSIDE, _COLS, tuple((u, v, 0.0, 1.0) for u, v in _TCS))


def _two_quads_geterror(g):
    _prim(g, E.GL_QUADS, _floor_quad(0.0, 0.5, z0=-0.5), _COLS, _TCS)
    g.glGetError()
    _prim(g, E.GL_QUADS, _INSIDE, _COLS, _TCS)


def _tris_then_quad(g):
    # a triangle, then a quad touching the near plane: different modes, two draws
    _prim(g, E.GL_TRIANGLES, [(-2, -1, -1.5), (2, -1, -1.5), (0, -1, -10)], _COLS, _TCS)
    _prim(g, E.GL_QUADS, _floor_quad(0.0, 0.5, z0=-0.5), _COLS, _TCS)
    _prim(g, E.GL_QUADS, _INSIDE, _COLS, _TCS)
    _prim(g, E.GL_TRIANGLES, [(-2, -1, -1.6), (2, -1, -1.6), (0, -1, -12)], _COLS, _TCS)


def _fan3_near(g):
    # 3-vertex fans become TRIANGLES (vbo_try_prim_conversion) and join the next triangles
    _prim(g, E.GL_TRIANGLE_FAN, [(-2, -1, -1.5), (2, -1, -1.5), (0, -1, -10)], _COLS, _TCS)
    _prim(g, E.GL_TRIANGLES, [(-2, -1, -0.5), (2, -1, -0.5), (0.5, -1, -4)], _COLS, _TCS)


def _const_color_floor(g):
    g.glColor4f(0.8, 0.6, 0.4, 0.9)
    _prim(g, E.GL_QUADS, _floor_quad(0.0, 1.0), None, _TCS)


def _const_color_second(g):
    # the second primitive's colour is still carried (the format keeps it until a flush)
    _prim(g, E.GL_QUADS, _floor_quad(0.0, 0.5), _COLS, _TCS)
    g.glColor4f(0.8, 0.6, 0.4, 0.9)
    _prim(g, E.GL_QUADS, _floor_quad(0.5, 1.0), None, _TCS)


def _const_color_nan(g):
    # a NaN current colour read as the constant is 0, a NaN carried by a vertex is 1
    g.glColor4f(float("nan"), 0.5, 2.0, -1.0)
    _prim(g, E.GL_TRIANGLES, [(0.1, 0.1, 0), (0.9, 0.2, 0), (0.4, 0.9, 0)], None, _TCS)
    _prim(g, E.GL_QUADS, [(0.5, 0.5, 0), (0.95, 0.5, 0), (0.95, 0.95, 0), (0.5, 0.95, 0)],
          ((float("nan"), 0.3, float("nan"), 0.9),), _TCS)


def _midprim_attributes(g):
    # colour first given after the first vertex, texture coordinate after the second: the vertex
    # format grows inside the primitive (vbo_exec_wrap_upgrade_vertex); the earlier vertices hold
    # the current values
    g.glBegin(E.GL_QUADS)
    for k, v in enumerate(_INSIDE):
        if k >= 1:
            g.glColor4f(*_COLS[k])
        if k >= 2:
            g.glTexCoord2f(*_TCS[k])
        g.glVertex3f(*v)
    g.glEnd()


def _const_secondary(g):
    g.glEnable(E.GL_COLOR_SUM)
    g.glSecondaryColor3f(0.3, 0.2, 0.1)
    _prim(g, E.GL_QUADS, _floor_quad(0.0, 1.0), _COLS, _TCS)


def _const_fog_coord(g):
    g.glEnable(E.GL_FOG)
    g.glFogi(E.GL_FOG_MODE, E.GL_LINEAR)
    g.glFogf(E.GL_FOG_START, 0.0)
    g.glFogf(E.GL_FOG_END, 1.0)
    g.glFogi(E.GL_FOG_COORD_SRC, E.GL_FOG_COORD)
    g.glFogCoordf(0.37)
    _prim(g, E.GL_QUADS, _floor_quad(0.0, 1.0), _COLS, _TCS)


def _const_texcoord_floor(g):
    g.glTexCoord2f(0.3, 0.7)
    _prim(g, E.GL_QUADS, _floor_quad(0.0, 1.0), _COLS, None)


def _const_texcoord_q(g):
    g.glTexCoord4f(0.6, 0.2, 0.0, 2.0)
    g.glColor4f(0.7, 0.9, 0.5, 1.0)
    _prim(g, E.GL_TRIANGLES, [(-2, -1, -1.5), (2, -1, -1.5), (0, 1, -10)], None, None)


def _near_crossing(g):
    # triangles whose vertices lie on both sides of the near plane (z = -1 in eye space)
    _prim(g, E.GL_TRIANGLES, [(-1, -1, -0.2), (1.5, -1, -0.6), (0.2, -0.5, -6),
                              (-0.5, 0.3, -3), (0.8, 0.6, -0.1), (-1.2, 0.8, -0.3)], _COLS, _TCS)


def _w_near_zero(g):
    # clip w = -z_eye: vertices at z_eye = -1e-6 (w tiny, positive), 0 and +0.5 (w < 0)
    _prim(g, E.GL_TRIANGLES, [(-1, -1, -1e-6), (1, -1, -3), (0, 1, -3)], _COLS, _TCS)
    _prim(g, E.GL_TRIANGLES, [(-1, 0.2, 0.0), (1, 0.5, -2), (-0.5, 1, -4)], _COLS, _TCS)
    _prim(g, E.GL_TRIANGLES, [(0.2, -1, 0.5), (1, 1, -3), (-1, 0.5, -2.5)], _COLS, _TCS)


def _w_homogeneous(g):
    # glVertex4f with w near 0 and below 0 under an orthographic projection
    _prim(g, E.GL_TRIANGLES, [(0.1, 0.1, 0, 1), (0.9, 0.1, 0, 1), (0.5, 0.9, 0, 1e-7)], _COLS, _TCS)
    _prim(g, E.GL_TRIANGLES, [(-0.1, -0.1, 0, -1), (-0.9, -0.2, 0, -1), (-0.5, -0.9, 0, -1)], _COLS, _TCS)
    _prim(g, E.GL_TRIANGLES, [(0.2, 0.5, 0, 1), (0.9, 0.6, 0, 1), (-0.4, -0.8, 0, -0.5)], _COLS, _TCS)


def _subpixel(g):
    rng = np.random.default_rng(3)
    verts = []
    for _ in range(200):
        c = rng.uniform(0.05, 0.95, 2)
        for _k in range(3):
            d = rng.uniform(-0.6, 0.6, 2) / SIZE
            verts.append((float(c[0] + d[0]), float(c[1] + d[1]), 0.0))
    _prim(g, E.GL_TRIANGLES, verts, _COLS, _TCS)


def _slivers(g):
    verts = []
    for k in range(12):
        y = 0.04 + 0.08 * k
        verts += [(0.01, y, 0.0), (0.99, y + 0.003 * (k + 1), 0.0), (0.99, y + 0.0005, 0.0)]
        verts += [(0.02 + 0.08 * k, 0.01, 0.0), (0.021 + 0.08 * k, 0.99, 0.0), (0.0215 + 0.08 * k, 0.98, 0.0)]
    _prim(g, E.GL_TRIANGLES, verts, _COLS, _TCS)


def _huge_window(g):
    # window coordinates near +-1e6: vertices far outside the viewport (clipped, no guard band)
    _prim(g, E.GL_TRIANGLES, [(-2.0e4, -1.0e4, 0.0), (2.0e4, 0.3, 0.0), (0.5, 2.1e4, 0.0)], _COLS, _TCS)
    _prim(g, E.GL_TRIANGLES, [(0.2, 0.2, 0.0), (1.0e6 / SIZE, 0.25, 0.0), (0.3, 0.9, 0.0)], _COLS, _TCS)


def _far_viewport(x, y, w, h):
    def body(g):
        # a viewport far off the framebuffer: window coordinates of tens of thousands (x, y are
        # clamped to [-32768, 32767]), triangles inside the view volume reach the rasteriser
        g.glViewport(x, y, w, h)
        verts = []
        rng = np.random.default_rng(11)
        for _ in range(40):
            c = rng.uniform(-0.999, -0.99, 2) if x > 0 else rng.uniform(0.99, 0.9995, 2)
            for _k in range(3):
                d = rng.uniform(-2e-3, 2e-3, 2)
                verts.append((float(c[0] + d[0]), float(c[1] + d[1]), 0.0))
        _prim(g, E.GL_TRIANGLES, verts, _COLS, _TCS)
        _prim(g, E.GL_QUADS, [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)], _COLS, _TCS)
    return body


def _ortho11(g):
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    g.glMatrixMode(E.GL_MODELVIEW)


def _degenerate(g):
    _prim(g, E.GL_TRIANGLES, [(0.1, 0.1, 0), (0.1, 0.1, 0), (0.9, 0.9, 0),   # two equal vertices
                              (0.1, 0.9, 0), (0.5, 0.5, 0), (0.9, 0.1, 0),    # collinear
                              (0.3, 0.3, 0), (0.3, 0.3, 0), (0.3, 0.3, 0),    # a point
                              (0.2, 0.6, 0), (0.8, 0.6, 0), (0.5, 0.95, 0)], _COLS, _TCS)
    _prim(g, E.GL_QUADS, [(0.1, 0.1, 0), (0.5, 0.1, 0), (0.5, 0.1, 0), (0.1, 0.4, 0)], _COLS, _TCS)


def _nan_inf_positions(g):
    nan, inf = float("nan"), float("inf")
    _prim(g, E.GL_TRIANGLES, [(0.1, 0.1, 0), (0.9, 0.1, 0), (nan, 0.9, 0),
                              (0.1, 0.5, 0), (inf, 0.5, 0), (0.5, 0.9, 0),
                              (0.2, 0.2, 0), (0.8, 0.3, 0), (0.5, 0.8, 0)], _COLS, _TCS)


def _nan_inf_positions_clipped(g):
    nan, inf = float("nan"), float("inf")
    _prim(g, E.GL_TRIANGLES, [(0.1, 0.1, 0), (0.9, 0.1, 0), (0.5, 0.9, nan),
                              (0.1, 0.5, 0), (-inf, 0.5, 0), (0.5, 0.9, 0),
                              (0.2, 0.2, 0), (1.8, 0.3, 0), (0.5, 0.8, 0)], _COLS, _TCS)


def _nan_inf_attributes(g):
    nan, inf = float("nan"), float("inf")
    cols = ((nan, 0.5, 0.2, 1.0), (inf, -inf, 0.5, 1.0), (0.2, 0.3, 0.4, nan))
    tcs = ((0.0, 0.0), (nan, 1.0), (1.0, inf))
    _prim(g, E.GL_TRIANGLES, [(0.1, 0.1, 0), (0.9, 0.2, 0), (0.4, 0.9, 0)], cols, ((0, 0), (1, 0), (1, 1)))
    _prim(g, E.GL_TRIANGLES, [(0.6, 0.1, 0), (0.95, 0.5, 0), (0.7, 0.95, 0)], _COLS, tcs)


def _depth_range(near, far):
    def body(g):
        g.glDepthRange(near, far)
        _prim(g, E.GL_TRIANGLES, [(-1, -1, -1.5), (1, -1, -8), (0, 1, -3)], _COLS, _TCS)
        _prim(g, E.GL_TRIANGLES, [(-1, 1, -2), (1, 0.8, -2.5), (0, -1, -9)], _COLS[::-1], _TCS)
    return body


def _mixed_winding(g):
    # counter-clockwise and clockwise triangles, a strip, a quad, and a clipped pair
    _prim(g, E.GL_TRIANGLES, [(-1, -1, -2), (0, -1, -2), (-0.5, 0, -2),      # ccw
                              (0.1, -1, -2), (0.6, 0, -2), (1.1, -1, -2)], _COLS, _TCS)  # cw
    _prim(g, E.GL_TRIANGLE_STRIP, [(-1, 0.1, -2), (-1, 0.8, -2), (-0.4, 0.1, -2), (-0.4, 0.8, -2),
                                   (0.0, 0.1, -2)], _COLS, _TCS)
    _prim(g, E.GL_QUADS, [(0.1, 0.1, -2), (0.1, 0.9, -2), (0.9, 0.9, -2), (0.9, 0.1, -2)], _COLS, _TCS)  # cw
    _prim(g, E.GL_TRIANGLES, [(-1, -1, -0.5), (1, -0.8, -3), (0, 1, -6),          # ccw, crosses near
                              (1, 1, -0.4), (-1, 0.9, -5), (0.5, -1, -3)], _COLS, _TCS)


def _cull(mode, front):
    def body(g):
        g.glCullFace(mode)
        g.glFrontFace(front)
        g.glEnable(E.GL_CULL_FACE)
        _mixed_winding(g)
    return body


def _scissor(box, clipped=False):
    def body(g):
        g.glScissor(*box)
        g.glEnable(E.GL_SCISSOR_TEST)
        if clipped:
            _near_crossing(g)
        else:
            _mixed_winding(g)
    return body


def _offset(factor, units, cap=E.GL_POLYGON_OFFSET_FILL, func=E.GL_LESS):
    def body(g):
        tris = [(-1, -1, -1.5), (1, -0.8, -8), (0, 1, -3), (-1, 1, -2), (1, 0.9, -2.5), (0.2, -1, -9)]
        _prim(g, E.GL_TRIANGLES, tris, _COLS, _TCS)
        g.glDepthFunc(func)
        g.glPolygonOffset(factor, units)
        g.glEnable(cap)
        # the same triangles again in other colours: the offset decides which survive
        _prim(g, E.GL_TRIANGLES, tris, _COLS[::-1], _TCS[::-1])
    return body


def _clip_planes(planes, rotate=0.0, proj_after=False):
    def body(g):
        g.glPushMatrix()
        g.glTranslatef(0.1, -0.2, -0.5)
        g.glRotatef(rotate, 0.3, 0.5, 0.8)
        for i, eq in planes:
            g.glClipPlane(E.GL_CLIP_PLANE0 + i, np.array(eq, np.float64))
            g.glEnable(E.GL_CLIP_PLANE0 + i)
        g.glPopMatrix()
        if proj_after:  # the clip-space planes follow the projection in use at the draw
            g.glMatrixMode(E.GL_PROJECTION)
            g.glLoadIdentity()
            g.glFrustum(-0.6, 0.4, -0.5, 0.55, 1.0, 30.0)
            g.glMatrixMode(E.GL_MODELVIEW)
        _mixed_winding(g)
        _prim(g, E.GL_QUADS, _INSIDE, _COLS, _TCS)
    return body


def cases() -> list:
    """Every geometry case."""
    out = [
        Case("batch-two-quads-near", _two_quads_near),
        Case("batch-two-quads-near-split", _two_quads_near_split),
        Case("batch-two-quads-redundant", _two_quads_redundant),
        Case("batch-two-quads-upgrade", _two_quads_color_upgrade),
        Case("batch-two-quads-geterror", _two_quads_geterror),
        Case("batch-tris-then-quad", _tris_then_quad),
        Case("batch-fan3-near", _fan3_near),
        Case("const-color-floor", _const_color_floor),
        Case("const-color-second-prim", _const_color_second),
        Case("const-color-nan", _const_color_nan, perspective=False),
        Case("const-texcoord-floor", _const_texcoord_floor),
        Case("midprim-attributes", _midprim_attributes),
        Case("const-secondary", _const_secondary),
        Case("const-fog-coord", _const_fog_coord),
        Case("const-texcoord-q", _const_texcoord_q),
        Case("near-crossing", _near_crossing),
        Case("w-near-zero", _w_near_zero),
        Case("w-homogeneous", _w_homogeneous, perspective=False),
        Case("subpixel", _subpixel, perspective=False),
        Case("slivers", _slivers, perspective=False),
        Case("huge-window", _huge_window, perspective=False),
        Case("degenerate", _degenerate, perspective=False),
        Case("far-viewport-negative", lambda g: (_ortho11(g), _far_viewport(-16300, -16320, 16384, 16384)(g))),
        Case("far-viewport-clamped", lambda g: (_ortho11(g), _far_viewport(-1000000, -32768, 16384, 16384)(g))),
        Case("far-viewport-positive", lambda g: (_ortho11(g), _far_viewport(40, 30, 16384, 16384)(g))),
        Case("nan-inf-positions", _nan_inf_positions, perspective=False),
        Case("nan-inf-positions-clipped", _nan_inf_positions_clipped, perspective=False),
        Case("nan-inf-attributes", _nan_inf_attributes, perspective=False),
    ]
    for near, far, name in ((0.0, 1.0, "full"), (0.5, 0.5000001, "tiny"), (1.0, 0.0, "reversed"),
                            (0.0, 0.0, "zero"), (-5.0, 7.0, "clamped")):
        out.append(Case(f"depth-range-{name}", _depth_range(near, far), depth=True))
    for mode, mname in ((E.GL_BACK, "back"), (E.GL_FRONT, "front"), (E.GL_FRONT_AND_BACK, "both")):
        for front, fname in ((E.GL_CCW, "ccw"), (E.GL_CW, "cw")):
            out.append(Case(f"cull-{mname}-{fname}", _cull(mode, front)))
    out.append(Case("cull-enabled-only", _cull(E.GL_BACK, E.GL_CCW)))
    for box, name in (((5, 7, 30, 20), "inner"), ((-10, 20, 100, 3), "strip"), ((13, 13, 0, 10), "empty"),
                      ((0, 0, 48, 48), "full")):
        out.append(Case(f"scissor-{name}", _scissor(box)))
    out.append(Case("scissor-clipped", _scissor((9, 4, 27, 33), clipped=True)))
    for factor, units, name in ((-1.0, -1.0, "pull"), (1.0, 1.0, "push"), (0.0, -1.0, "units"),
                                (-1.0, 0.0, "factor"), (-0.25, -3.0, "mixed"), (0.0, -1e6, "huge"),
                                (0.0, -0.5, "half-unit"), (0.0, -0.25, "quarter-unit"), (0.0, -0.3, "0.3-unit")):
        out.append(Case(f"offset-{name}", _offset(factor, units), depth=True))
    out.append(Case("clipplane-one", _clip_planes([(0, (1.0, 0.3, 0.0, 0.2))])))
    out.append(Case("clipplane-two-rotated", _clip_planes([(2, (0.2, -1.0, 0.1, 0.3)), (7, (-1, -0.5, 0.2, 0.6))],
                                                          rotate=33.0)))
    out.append(Case("clipplane-proj-after", _clip_planes([(5, (0.7, 0.7, 0.1, 0.05))], rotate=-20.0,
                                                         proj_after=True)))
    out.append(Case("clipplane-all-out", _clip_planes([(1, (0.0, 0.0, 0.0, -1.0))])))
    out.append(Case("offset-push-lequal", _offset(1.0, 1.0, func=E.GL_LEQUAL), depth=True))
    out.append(Case("offset-line-cap-on-fill", _offset(-1.0, -1.0, cap=E.GL_POLYGON_OFFSET_LINE), depth=True))
    out.append(Case("offset-point-cap-on-fill", _offset(-2.0, -2.0, cap=E.GL_POLYGON_OFFSET_POINT),
                    depth=True))
    return out


def main() -> int:
    """Print one line per case and the totals."""
    _, _, bad = run_table(cases(), run_case, lambda fig: fig.exact != fig.pixels or fig.errors[0] != fig.errors[1],
                          EXPECTED_FAILURES, show_errors=True)
    print(f"{len(bad)} unexpected inexact cases: {bad}")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
