"""Polygon stipple and push/pop attribute scenes: pygl_soft against Mesa llvmpipe, every pixel (issue 5).

Each case is a named GL call stream (:class:`Case`): an orthographic
48x48 (or 50x38) window, a grey clear, the case's stipple pattern and
primitives, then glReadPixels. The stream is drawn by pygl_soft, its call
log replayed on Mesa (a framebuffer-object window, or with ``window=True``
pygl_soft's y-inverted window against a Mesa EGL pbuffer,
:func:`conformance.scenes_window.run_stream_window`) and the read-backs are
compared pixel by pixel.

Families: patterns (random, checker, stripes, diagonal, set through the
unpack state), the window origin (odd sizes, a viewport offset, both
windows), culling and facing, the depth and stencil tests under the
stipple, textures (the killed pixels are the shader's helper pixels),
the primitives it does not apply to (points, lines, GL_LINE / GL_POINT
polygons), polygon offset, clipping, display lists; then push/pop scenes:
state changed inside a glPushAttrib / glPopAttrib pair and drawn after
the pop.

Run as a script for the table: ``python -m conformance.scenes_stipple``.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from pygl_soft.core import enums as E
from conformance.scenes_quads import run_stream, run_table

#: known inexact cases: id -> reason
EXPECTED_FAILURES: dict = {}

SIZE = 48


@dataclass(frozen=True)
class Case:
    """One scene: ``body(g)`` issues the state and primitives after the common set-up."""

    id: str
    body: Callable
    window: bool = False
    size: tuple = (SIZE, SIZE)
    depth: bool = False


def _setup(g, case: Case):
    w, h = case.size
    g.glViewport(0, 0, w, h)
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glClearColor(0.25, 0.25, 0.25, 1.0)
    g.glClearDepth(1.0)
    g.glClearStencil(0)
    g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT | E.GL_STENCIL_BUFFER_BIT)
    if case.depth:
        g.glEnable(E.GL_DEPTH_TEST)


def draw(g, case: Case) -> bytes:
    """Issue the case through ``g``; return the read-back."""
    _setup(g, case)
    case.body(g)
    w, h = case.size
    return g.glReadPixels(0, 0, w, h, E.GL_RGBA, E.GL_UNSIGNED_BYTE)


def run_case(case: Case, keep_images: bool = False):
    """Draw ``case`` on pygl_soft, replay it on Mesa, compare; returns :class:`Figures` (and images)."""
    if case.window:
        from conformance.scenes_window import run_stream_window

        return run_stream_window(lambda g: draw(g, case), case.size, keep_images)
    return run_stream(lambda g: draw(g, case), case.size, keep_images)


# ----------------------------------------------------------------------------------------------
# patterns (128 bytes: 32 rows of 4, the first byte's most significant bit is column 0)

def _random(seed=1):
    return np.random.default_rng(seed).integers(0, 256, 128, dtype=np.uint8)


def _checker():
    rows = [0xAA if (r // 1) % 2 == 0 else 0x55 for r in range(32)]
    return np.repeat(np.array(rows, np.uint8), 4)


def _stripes():
    return np.repeat(np.array([0xFF if r % 4 < 2 else 0x00 for r in range(32)], np.uint8), 4)


def _diagonal():
    rows = np.array([(0x80000000 >> r) | (0x80000000 >> ((r + 7) % 32)) for r in range(32)], ">u4")
    return np.frombuffer(rows.tobytes(), np.uint8).copy()


def _corner():
    """Only rows 0-3, columns 0-5 set: shows where the pattern's origin is."""
    rows = np.zeros(32, ">u4")
    rows[:4] = 0xFC000000
    rows[17] = 0x0000FFFF
    return np.frombuffer(rows.tobytes(), np.uint8).copy()


def _stipple(g, pattern):
    g.glPolygonStipple(pattern)
    g.glEnable(E.GL_POLYGON_STIPPLE)


_COLS = ((0.9, 0.3, 0.2, 1.0), (0.2, 0.8, 0.4, 1.0), (0.3, 0.4, 0.95, 1.0), (1.0, 1.0, 0.3, 1.0))


def _prim(g, mode, verts, colors=_COLS, tcs=None):
    g.glBegin(mode)
    for k, v in enumerate(verts):
        if colors is not None:
            g.glColor4f(*colors[k % len(colors)])
        if tcs is not None:
            g.glTexCoord2f(*tcs[k % len(tcs)])
        g.glVertex3f(*v)
    g.glEnd()


_QUAD = [(0.05, 0.05, 0.0), (0.95, 0.1, 0.0), (0.9, 0.95, 0.0), (0.1, 0.9, 0.0)]


def _texture(g):
    rng = np.random.default_rng(7)
    tex = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, tex)
    w, level = 16, 0
    while True:
        g.glTexImage2D(E.GL_TEXTURE_2D, level, E.GL_RGBA8, w, w, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE,
                       rng.integers(0, 256, (w, w, 4), dtype=np.uint8))
        if w == 1:
            break
        w //= 2
        level += 1
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_LINEAR_MIPMAP_LINEAR)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, E.GL_LINEAR)
    g.glEnable(E.GL_TEXTURE_2D)
    return tex


# ----------------------------------------------------------------------------------------------
# stipple scenes

def _tri_random(g):
    _stipple(g, _random())
    _prim(g, E.GL_TRIANGLES, [(0.02, 0.03, 0), (0.97, 0.2, 0), (0.4, 0.98, 0)])


def _quads_checker(g):
    _stipple(g, _checker())
    _prim(g, E.GL_QUADS, _QUAD)


def _quad_strip_diagonal(g):
    _stipple(g, _diagonal())
    _prim(g, E.GL_QUAD_STRIP, [(0.05, 0.1, 0), (0.1, 0.9, 0), (0.5, 0.05, 0), (0.45, 0.95, 0), (0.95, 0.2, 0),
                               (0.9, 0.8, 0)])


def _polygon_stripes(g):
    _stipple(g, _stripes())
    _prim(g, E.GL_POLYGON, [(0.5 + 0.45 * np.cos(a), 0.5 + 0.45 * np.sin(a), 0)
                            for a in np.linspace(0, 2 * np.pi, 7)[:-1]])


def _origin_corner(g):
    _stipple(g, _corner())
    _prim(g, E.GL_QUADS, [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)], ((1, 1, 1, 1),))


def _viewport_offset(g):
    # the pattern is indexed by window coordinates, not the viewport's
    g.glViewport(5, 7, 35, 29)
    _stipple(g, _random(4))
    _prim(g, E.GL_QUADS, [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)])


def _cull_back(g):
    _stipple(g, _random(5))
    g.glEnable(E.GL_CULL_FACE)
    _prim(g, E.GL_TRIANGLES, [(0.05, 0.05, 0), (0.6, 0.1, 0), (0.3, 0.9, 0),     # front (CCW)
                              (0.5, 0.1, 0), (0.7, 0.95, 0), (0.95, 0.2, 0)])    # back (CW)


def _cull_front_cw(g):
    _stipple(g, _random(6))
    g.glEnable(E.GL_CULL_FACE)
    g.glCullFace(E.GL_FRONT)
    g.glFrontFace(E.GL_CW)
    _prim(g, E.GL_TRIANGLES, [(0.05, 0.05, 0), (0.6, 0.1, 0), (0.3, 0.9, 0),
                              (0.5, 0.1, 0), (0.7, 0.95, 0), (0.95, 0.2, 0)])


def _depth(g):
    # the far triangle shows through the holes of the near stippled one; killed pixels write no depth
    _prim(g, E.GL_TRIANGLES, [(0.0, 0.0, 0.5), (1.0, 0.1, 0.5), (0.5, 1.0, 0.5)], ((0.2, 0.9, 0.3, 1),))
    _stipple(g, _checker())
    _prim(g, E.GL_QUADS, [(0.1, 0.1, -0.5), (0.9, 0.1, -0.5), (0.9, 0.9, 0.2), (0.1, 0.9, 0.2)],
          ((0.9, 0.2, 0.2, 1),))
    g.glDisable(E.GL_POLYGON_STIPPLE)
    g.glDepthFunc(E.GL_LEQUAL)
    _prim(g, E.GL_QUADS, [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (1.0, 1.0, 0.0), (0.0, 1.0, 0.0)],
          ((0.2, 0.3, 0.95, 1),))


def _stencil(g):
    # killed fragments write no stencil: a second, unstippled pass shows the first pass's pattern
    g.glEnable(E.GL_STENCIL_TEST)
    g.glStencilFunc(E.GL_ALWAYS, 1, 0xFF)
    g.glStencilOp(E.GL_KEEP, E.GL_KEEP, E.GL_REPLACE)
    _stipple(g, _random(8))
    _prim(g, E.GL_TRIANGLES, [(0.0, 0.0, 0), (1.0, 0.2, 0), (0.3, 1.0, 0)], ((0.1, 0.1, 0.1, 1),))
    g.glDisable(E.GL_POLYGON_STIPPLE)
    g.glStencilFunc(E.GL_EQUAL, 1, 0xFF)
    _prim(g, E.GL_QUADS, [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)], ((1, 0.8, 0.2, 1),))


def _textured(g):
    _texture(g)
    _stipple(g, _random(9))
    _prim(g, E.GL_QUADS, _QUAD, _COLS, ((0, 0), (3, 0), (3, 3), (0, 3)))


def _flat(g):
    g.glShadeModel(E.GL_FLAT)
    _stipple(g, _diagonal())
    _prim(g, E.GL_TRIANGLE_FAN, [(0.5, 0.5, 0), (0.95, 0.5, 0), (0.8, 0.9, 0), (0.3, 0.95, 0), (0.05, 0.4, 0),
                                 (0.4, 0.02, 0)])


def _points(g):
    _stipple(g, _checker())
    g.glPointSize(5.0)
    _prim(g, E.GL_POINTS, [(0.1 + 0.2 * i, 0.1 + 0.17 * j, 0) for i in range(5) for j in range(5)])


def _lines(g):
    _stipple(g, _checker())
    g.glLineWidth(3.0)
    _prim(g, E.GL_LINES, [(0.05, 0.1, 0), (0.95, 0.3, 0), (0.1, 0.9, 0), (0.8, 0.05, 0), (0.5, 0.02, 0),
                          (0.55, 0.97, 0)])


def _polymode_line(g):
    _stipple(g, _checker())
    g.glPolygonMode(E.GL_FRONT_AND_BACK, E.GL_LINE)
    g.glLineWidth(2.0)
    _prim(g, E.GL_QUADS, _QUAD)


def _polymode_point(g):
    _stipple(g, _checker())
    g.glPolygonMode(E.GL_FRONT_AND_BACK, E.GL_POINT)
    g.glPointSize(4.0)
    _prim(g, E.GL_TRIANGLES, [(0.1, 0.1, 0), (0.9, 0.15, 0), (0.5, 0.9, 0)])


def _polymode_fill_then_line(g):
    # front faces filled (stippled), back faces as lines, in one draw: filled first
    _stipple(g, _random(10))
    g.glPolygonMode(E.GL_BACK, E.GL_LINE)
    g.glLineWidth(2.0)
    _prim(g, E.GL_TRIANGLES, [(0.05, 0.05, 0), (0.6, 0.1, 0), (0.3, 0.9, 0),
                              (0.5, 0.1, 0), (0.7, 0.95, 0), (0.95, 0.2, 0)])


def _polymode_line_then_fill(g):
    # a back face (lines) first, then a front face (filled and stippled)
    _stipple(g, _random(11))
    g.glPolygonMode(E.GL_BACK, E.GL_LINE)
    g.glLineWidth(2.0)
    _prim(g, E.GL_TRIANGLES, [(0.5, 0.1, 0), (0.7, 0.95, 0), (0.95, 0.2, 0),
                              (0.05, 0.05, 0), (0.6, 0.1, 0), (0.3, 0.9, 0)])


def _polymode_fill_and_points(g):
    _stipple(g, _checker())
    g.glPolygonMode(E.GL_BACK, E.GL_POINT)
    g.glPointSize(3.0)
    _prim(g, E.GL_TRIANGLES, [(0.5, 0.1, 0), (0.7, 0.95, 0), (0.95, 0.2, 0),
                              (0.05, 0.05, 0), (0.6, 0.1, 0), (0.3, 0.9, 0)])


def _polymode_lines_only_culled(g):
    # the filled faces are culled: no filled triangle in the draw, the lines stay whole
    _stipple(g, _checker())
    g.glPolygonMode(E.GL_BACK, E.GL_LINE)
    g.glEnable(E.GL_CULL_FACE)
    g.glCullFace(E.GL_FRONT)
    g.glLineWidth(2.0)
    _prim(g, E.GL_TRIANGLES, [(0.5, 0.1, 0), (0.7, 0.95, 0), (0.95, 0.2, 0),
                              (0.05, 0.05, 0), (0.6, 0.1, 0), (0.3, 0.9, 0)])


def _fill_then_lines_draw(g):
    # a separate line draw after a stippled filled one is not stippled
    _stipple(g, _checker())
    g.glLineWidth(3.0)
    _prim(g, E.GL_TRIANGLES, [(0.05, 0.05, 0), (0.6, 0.1, 0), (0.3, 0.9, 0)])
    _prim(g, E.GL_LINES, [(0.05, 0.5, 0), (0.95, 0.6, 0), (0.5, 0.02, 0), (0.55, 0.97, 0)])


def _list_unpack(g):
    # the list's glPolygonStipple unpacks with the pixel-store state of compile time (dlist.c)
    n = g.glGenLists(1)
    g.glPixelStorei(E.GL_UNPACK_LSB_FIRST, 1)
    g.glNewList(n, E.GL_COMPILE)
    g.glPolygonStipple(_random(17))
    g.glEndList()
    g.glPixelStorei(E.GL_UNPACK_LSB_FIRST, 0)
    g.glCallList(n)
    g.glEnable(E.GL_POLYGON_STIPPLE)
    _prim(g, E.GL_QUADS, _QUAD)


def _stale_after_fbo(g):
    # the pattern goes to gallium at the first draw after glPolygonStipple, inverted for the framebuffer
    # bound then (st_atom_stipple.c compares only the pattern): set and drawn on an FBO, then the window
    fb, rb = g.glGenFramebuffers(1), g.glGenRenderbuffers(1)
    g.glBindRenderbuffer(E.GL_RENDERBUFFER, rb)
    g.glRenderbufferStorage(E.GL_RENDERBUFFER, E.GL_RGBA8, 16, 16)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fb)
    g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_RENDERBUFFER, rb)
    g.glPolygonStipple(_random(30))
    _prim(g, E.GL_TRIANGLES, [(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, 0)
    g.glEnable(E.GL_POLYGON_STIPPLE)
    _prim(g, E.GL_QUADS, [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)])


def _offset(g):
    # with GL_POLYGON_STIPPLE the draw module's offset stage offsets the triangles
    _prim(g, E.GL_QUADS, [(0.1, 0.1, 0.0), (0.9, 0.1, 0.0), (0.9, 0.9, 0.0), (0.1, 0.9, 0.0)], ((0.2, 0.9, 0.3, 1),))
    g.glEnable(E.GL_POLYGON_OFFSET_FILL)
    g.glPolygonOffset(-1.0, -2.0)
    g.glDepthFunc(E.GL_LESS)
    _stipple(g, _stripes())
    _prim(g, E.GL_TRIANGLES, [(0.0, 0.0, 0.0), (1.0, 0.3, 0.3), (0.4, 1.0, -0.3)], ((0.9, 0.2, 0.9, 1),))


def _clipped(g):
    _stipple(g, _random(12))
    _prim(g, E.GL_TRIANGLES, [(-0.5, -0.3, 0), (1.6, 0.4, 0), (0.3, 1.8, 0), (0.2, 0.2, -2.0), (0.9, 0.5, 2.0),
                              (0.4, 0.8, 0.0)])


def _unpack_state(g):
    data = np.random.default_rng(13).integers(0, 256, 512, dtype=np.uint8)
    g.glPixelStorei(E.GL_UNPACK_LSB_FIRST, 1)
    g.glPixelStorei(E.GL_UNPACK_ROW_LENGTH, 45)
    g.glPixelStorei(E.GL_UNPACK_SKIP_PIXELS, 3)
    g.glPixelStorei(E.GL_UNPACK_SKIP_ROWS, 2)
    g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 2)
    _stipple(g, data)
    for p in (E.GL_UNPACK_LSB_FIRST, E.GL_UNPACK_ROW_LENGTH, E.GL_UNPACK_SKIP_PIXELS, E.GL_UNPACK_SKIP_ROWS):
        g.glPixelStorei(p, 0)
    g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 4)
    _prim(g, E.GL_QUADS, _QUAD)


def _blend(g):
    g.glEnable(E.GL_BLEND)
    g.glBlendFunc(E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)
    _stipple(g, _random(14))
    _prim(g, E.GL_QUADS, _QUAD, ((0.9, 0.3, 0.2, 0.5), (0.2, 0.8, 0.4, 0.7)))
    g.glPolygonStipple(_random(15))
    _prim(g, E.GL_TRIANGLES, [(0.0, 0.0, 0), (1.0, 0.5, 0), (0.2, 1.0, 0)], ((0.2, 0.3, 0.9, 0.6),))


def _list(g):
    n = g.glGenLists(1)
    g.glNewList(n, E.GL_COMPILE)
    g.glPolygonStipple(_random(16))
    g.glEnable(E.GL_POLYGON_STIPPLE)
    _prim(g, E.GL_TRIANGLES, [(0.02, 0.03, 0), (0.97, 0.2, 0), (0.4, 0.98, 0)])
    g.glEndList()
    g.glCallList(n)


# ----------------------------------------------------------------------------------------------
# push / pop scenes

def _push_stipple_pattern(g):
    _stipple(g, _random(20))
    g.glPushAttrib(E.GL_POLYGON_STIPPLE_BIT)
    g.glPolygonStipple(_checker())
    _prim(g, E.GL_TRIANGLES, [(0.0, 0.0, 0), (0.6, 0.0, 0), (0.0, 0.9, 0)])
    g.glPopAttrib()
    _prim(g, E.GL_TRIANGLES, [(1.0, 1.0, 0), (0.3, 1.0, 0), (1.0, 0.1, 0)])


def _push_enable(g):
    g.glPolygonStipple(_random(21))
    g.glPushAttrib(E.GL_ENABLE_BIT)
    g.glEnable(E.GL_POLYGON_STIPPLE)
    g.glEnable(E.GL_BLEND)
    g.glBlendFunc(E.GL_ONE, E.GL_ONE)
    _prim(g, E.GL_QUADS, _QUAD)
    g.glPopAttrib()   # stipple and blend off again; the blend function stays
    _prim(g, E.GL_TRIANGLES, [(0.3, 0.3, 0), (0.7, 0.3, 0), (0.5, 0.7, 0)], ((0.1, 0.1, 0.6, 1),))


def _push_all_textured(g):
    _texture(g)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE)
    g.glPushAttrib(E.GL_ALL_ATTRIB_BITS)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_REPLACE)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST)
    g.glDisable(E.GL_TEXTURE_2D)
    g.glShadeModel(E.GL_FLAT)
    g.glViewport(0, 0, 20, 20)
    g.glEnable(E.GL_SCISSOR_TEST)
    g.glScissor(0, 0, 10, 10)
    g.glColor4f(0.1, 0.2, 0.3, 1.0)
    g.glPopAttrib()   # everything back: the quad below is textured, smooth, full size
    _prim(g, E.GL_QUADS, _QUAD, _COLS, ((0, 0), (2, 0), (2, 2), (0, 2)))


def _push_nested(g):
    # an inner pop puts back the outer push's change bits: BLEND, enabled inside, stays enabled
    g.glBlendFunc(E.GL_ONE, E.GL_ONE)
    g.glPushAttrib(E.GL_ALL_ATTRIB_BITS)
    g.glPushAttrib(E.GL_CURRENT_BIT)
    g.glEnable(E.GL_BLEND)
    g.glPopAttrib()
    g.glPopAttrib()
    _prim(g, E.GL_QUADS, _QUAD)
    _prim(g, E.GL_TRIANGLES, [(0.3, 0.3, 0), (0.7, 0.3, 0), (0.5, 0.7, 0)], ((0.1, 0.1, 0.6, 1),))


def _push_client_arrays(g):
    verts = np.array([[0.05, 0.05, 0], [0.95, 0.1, 0], [0.5, 0.95, 0]], np.float32)
    cols = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]], np.float32)
    g.glEnableClientState(E.GL_VERTEX_ARRAY)
    g.glVertexPointer(3, E.GL_FLOAT, 0, verts)
    g.glPushClientAttrib(E.GL_CLIENT_VERTEX_ARRAY_BIT)
    g.glEnableClientState(E.GL_COLOR_ARRAY)
    g.glColorPointer(4, E.GL_FLOAT, 0, cols)
    g.glDrawArrays(E.GL_TRIANGLES, 0, 3)
    g.glPopClientAttrib()   # the colour array is off again
    g.glColor4f(0.9, 0.9, 0.2, 1.0)
    g.glTranslatef(0.2, 0.0, 0.0)
    g.glDrawArrays(E.GL_TRIANGLES, 0, 3)


def _push_current_window(g):
    g.glColor4f(0.3, 0.9, 0.4, 1.0)
    g.glPushAttrib(E.GL_CURRENT_BIT | E.GL_POLYGON_BIT)
    g.glColor4f(0.9, 0.1, 0.1, 1.0)
    g.glPolygonMode(E.GL_FRONT_AND_BACK, E.GL_LINE)
    g.glPopAttrib()
    _stipple(g, _corner())
    _prim(g, E.GL_QUADS, [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)], None)


def _push_lighting(g):
    # a material and a light changed for one object inside glPushAttrib(GL_LIGHTING_BIT), drawn, popped
    g.glEnable(E.GL_LIGHTING)
    g.glEnable(E.GL_LIGHT0)
    g.glLightfv(E.GL_LIGHT0, E.GL_POSITION, np.array([0.3, 0.5, 1.0, 0.0], np.float32))
    g.glMaterialfv(E.GL_FRONT, E.GL_DIFFUSE, np.array([0.8, 0.3, 0.2, 1.0], np.float32))
    g.glNormal3f(0.0, 0.0, 1.0)
    g.glPushAttrib(E.GL_LIGHTING_BIT)
    g.glMaterialfv(E.GL_FRONT, E.GL_DIFFUSE, np.array([0.2, 0.4, 0.9, 1.0], np.float32))
    g.glLightfv(E.GL_LIGHT0, E.GL_DIFFUSE, np.array([1.0, 0.9, 0.5, 1.0], np.float32))
    g.glShadeModel(E.GL_FLAT)
    _prim(g, E.GL_TRIANGLES, [(0.05, 0.05, 0), (0.6, 0.1, 0), (0.3, 0.9, 0)], None)
    g.glPopAttrib()
    _prim(g, E.GL_TRIANGLES, [(0.5, 0.1, 0), (0.95, 0.2, 0), (0.7, 0.95, 0)], None)


def _push_nested_set_and_back(g):
    # after an inner pop, the stipple turned off and on again: both calls mark GL_ENABLE_BIT (Mesa keeps
    # flags, not values), so the outer pop turns it off
    g.glPolygonStipple(_random(22))
    g.glPushAttrib(E.GL_ALL_ATTRIB_BITS)
    g.glPushAttrib(E.GL_CURRENT_BIT)
    g.glEnable(E.GL_POLYGON_STIPPLE)
    g.glPopAttrib()
    g.glDisable(E.GL_POLYGON_STIPPLE)
    g.glEnable(E.GL_POLYGON_STIPPLE)
    g.glPopAttrib()
    _prim(g, E.GL_QUADS, _QUAD)


def _push_clear_color_marks(g):
    # glClearColor marks GL_COLOR_BUFFER_BIT without comparing: the same value set again after an inner
    # pop still makes the outer pop restore the pushed clear colour
    _stipple(g, _random(23))
    g.glPushAttrib(E.GL_ALL_ATTRIB_BITS)
    g.glPushAttrib(E.GL_CURRENT_BIT)
    g.glClearColor(0.7, 0.2, 0.2, 1.0)
    g.glPopAttrib()
    g.glClearColor(0.7, 0.2, 0.2, 1.0)
    g.glPopAttrib()
    g.glClear(E.GL_COLOR_BUFFER_BIT)
    _prim(g, E.GL_QUADS, _QUAD)


_BODIES = {
    "tri_random": _tri_random, "quads_checker": _quads_checker, "quad_strip_diagonal": _quad_strip_diagonal,
    "polygon_stripes": _polygon_stripes, "origin_corner": _origin_corner, "viewport_offset": _viewport_offset,
    "cull_back": _cull_back, "cull_front_cw": _cull_front_cw, "textured": _textured, "flat": _flat,
    "points": _points, "lines": _lines, "polymode_line": _polymode_line, "polymode_point": _polymode_point,
    "polymode_fill_then_line": _polymode_fill_then_line, "polymode_line_then_fill": _polymode_line_then_fill,
    "clipped": _clipped, "unpack_state": _unpack_state, "blend": _blend, "list": _list,
    "polymode_fill_and_points": _polymode_fill_and_points, "polymode_lines_only_culled": _polymode_lines_only_culled,
    "fill_then_lines_draw": _fill_then_lines_draw, "list_unpack": _list_unpack,
    "stale_after_fbo": _stale_after_fbo,
}
_DEPTH_BODIES = {"depth": _depth, "offset": _offset, "stencil": _stencil}
_PUSH_BODIES = {"push_stipple_pattern": _push_stipple_pattern, "push_enable": _push_enable,
                "push_all_textured": _push_all_textured, "push_nested": _push_nested,
                "push_client_arrays": _push_client_arrays, "push_current_window": _push_current_window,
                "push_lighting": _push_lighting, "push_nested_set_and_back": _push_nested_set_and_back,
                "push_clear_color_marks": _push_clear_color_marks}


def cases() -> list:
    """Every case: each stipple scene on the framebuffer-object window, most also on a y-inverted window."""
    out = []
    for name, body in {**_BODIES, **_PUSH_BODIES}.items():
        out.append(Case(name, body))
    for name, body in _DEPTH_BODIES.items():
        out.append(Case(name, body, depth=True))
    # odd sizes: the window height decides the flipped window's pattern rows
    for name in ("tri_random", "origin_corner", "viewport_offset", "cull_back", "textured", "polymode_fill_then_line",
                 "push_current_window", "stale_after_fbo", "push_nested_set_and_back"):
        body = {**_BODIES, **_PUSH_BODIES}[name]
        out.append(Case(f"{name}@window", body, window=True))
        out.append(Case(f"{name}@50x38", body, size=(50, 38)))
        out.append(Case(f"{name}@window50x38", body, window=True, size=(50, 38)))
    for name, body in _DEPTH_BODIES.items():
        out.append(Case(f"{name}@window", body, window=True, depth=True))
    return out


def main() -> int:
    """Print one line per case and the totals."""
    total, exact, bad = run_table(cases(), run_case, lambda fig: fig.exact != fig.pixels or fig.errors[0] != fig.errors[1],
                                  EXPECTED_FAILURES, show_errors=True)
    print(f"{exact}/{total} pixels exact; {len(bad)} unexpected inexact cases: {bad}")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
