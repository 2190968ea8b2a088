"""Pixel rectangles through the GL API: glRasterPos / glWindowPos, glBitmap, glDrawPixels, glCopyPixels (issue 5).

Each case is a named GL call stream (:class:`Case`): an orthographic
projection over a 40 x 40 window, a grey ramp drawn as a quad for a
background, the case's calls, then glReadPixels. It runs on pygl_soft, its
call log is replayed on Mesa and the read-backs are compared pixel by pixel
(:func:`run_case`). Every scene runs twice: on the default framebuffer
(``fbo``: Mesa's stand-in framebuffer object, Y_0_BOTTOM) and on a
y-inverted window (``win``: ``create_context(..., flip_y=True)`` against an
EGL pbuffer, Y_0_TOP), where raster positions, the bitmap's rows and the
pixel zoom meet the flipped viewport.

Families: raster positions (valid, outside the view volume, perspective,
window positions, fractional), bitmaps (unpack state, LSB first, move-only,
clipped by the window edge and the scissor, alpha, depth and stencil tests,
the bitmap cache: batching, overlap, a state change after the last bitmap,
display lists, lit raster colours), glDrawPixels (formats, float data,
zooms fractional, negative and huge, the depth test, scale and bias, fog,
depth and stencil images), glCopyPixels (the blit path and the draw path),
two-sided stencil; all three with texturing left enabled (``textured-*``:
glutBitmapCharacter-style text over a textured scene in MODULATE and
REPLACE, the bitmap cache, display-listed bitmaps, glDrawPixels, glCopyPixels,
two units, texgen and a texture matrix, the colour sum, 1D and cube-map
targets).

Run as a script for the table: ``python -m conformance.scenes_pixels``.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from pygl_soft.core import enums as E
from conformance.scenes_quads import run_stream, run_table

#: known inexact cases: id -> (figures, reason)
EXPECTED_FAILURES: dict = {}

SIZE = 40


@dataclass(frozen=True)
class Case:
    """One scene: ``body(g)`` after the common set-up; ``window``: on a y-inverted window."""

    name: str
    body: Callable
    window: bool = False
    depth: bool = False

    @property
    def id(self) -> str:
        return f"{self.name}[{'win' if self.window else 'fbo'}]"


def _setup(g, case: Case):
    g.glViewport(0, 0, SIZE, SIZE)
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(0.0, SIZE, 0.0, SIZE, -1.0, 1.0)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glClearColor(0.1, 0.2, 0.3, 0.4)
    g.glClearDepth(1.0)
    g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT | E.GL_STENCIL_BUFFER_BIT)
    # a background ramp, so blending and colour masks show
    g.glBegin(E.GL_QUADS)
    g.glColor4f(0.0, 0.1, 0.2, 0.0)
    g.glVertex2f(0, 0)
    g.glColor4f(0.9, 0.1, 0.2, 0.5)
    g.glVertex2f(SIZE, 0)
    g.glColor4f(0.9, 0.8, 0.2, 1.0)
    g.glVertex2f(SIZE, SIZE)
    g.glColor4f(0.0, 0.8, 0.6, 0.5)
    g.glVertex2f(0, SIZE)
    g.glEnd()
    g.glColor4f(1.0, 1.0, 1.0, 1.0)
    g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 1)
    if case.depth:
        g.glEnable(E.GL_DEPTH_TEST)


def draw(g, case: Case) -> bytes:
    """Issue the case through ``g``; return the read-back."""
    _setup(g, case)
    case.body(g)
    return g.glReadPixels(0, 0, SIZE, SIZE, E.GL_RGBA, E.GL_UNSIGNED_BYTE)


def run_case(case: Case, keep_images: bool = False):
    """Draw ``case`` on pygl_soft, replay it on Mesa, compare; returns :class:`Figures` (and images)."""
    if case.window:
        from conformance.scenes_window import run_stream_window

        return run_stream_window(lambda g: draw(g, case), (SIZE, SIZE), keep_images)
    return run_stream(lambda g: draw(g, case), (SIZE, SIZE), keep_images)


# ----------------------------------------------------------------------------------------------
# data

#: an 8 x 12 glyph ("F" with a serif), rows bottom-up, MSB first
_GLYPH_F = bytes([0xC0, 0xC0, 0xC0, 0xC0, 0xC0, 0xFC, 0xFC, 0xC0, 0xC0, 0xC1, 0xFF, 0xFF])
_GLYPH_A = bytes([0xC3, 0xC3, 0xC3, 0xFF, 0xFF, 0xC3, 0xC3, 0x66, 0x66, 0x3C, 0x3C, 0x18])


def _image(w, h, seed=3, dtype=np.uint8, comps=4):
    rng = np.random.default_rng(seed)
    if dtype == np.float32:
        return rng.uniform(-0.2, 1.2, (h, w, comps)).astype(np.float32)
    return rng.integers(0, 256, (h, w, comps), dtype=np.uint8)


# ----------------------------------------------------------------------------------------------
# bodies: raster positions and bitmaps

def _bitmap_basic(g):
    g.glColor4f(1.0, 0.5, 0.25, 1.0)
    g.glRasterPos2i(3, 4)
    g.glBitmap(8, 12, 0.0, 0.0, 10.0, 0.0, _GLYPH_F)
    g.glBitmap(8, 12, 0.0, 0.0, 10.0, 1.0, _GLYPH_A)
    g.glBitmap(8, 12, 0.0, 0.0, 10.0, 0.0, _GLYPH_F)


def _bitmap_fractional(g):
    g.glColor3f(0.9, 0.9, 0.1)
    for i, (x, y, xo, yo) in enumerate([(2.4999, 3.5001, 0.0, 0.0), (14.5, 3.9999, 0.5, 0.0),
                                        (25.0001, 3.0, 1.2, -0.7), (2.0, 20.99995, -0.00005, 0.0),
                                        (14.9, 20.1, 0.9, 0.1)]):
        g.glRasterPos2f(x, y)
        g.glBitmap(8, 12, xo, yo, 0.0, 0.0, _GLYPH_A)


def _bitmap_move_only(g):
    g.glColor3f(0.2, 1.0, 0.3)
    g.glRasterPos2i(1, 1)
    g.glBitmap(0, 0, 0.0, 0.0, 7.5, 3.25, None)
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_F)
    g.glBitmap(0, 0, 0.0, 0.0, 11.0, 14.5, None)
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_A)
    g.glBitmap(0, 5, 0.0, 0.0, 10.0, -20.0, _GLYPH_A)  # width 0: moves only
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_F)


def _bitmap_unpack(g):
    data = np.random.default_rng(11).integers(0, 256, 200, dtype=np.uint8)
    g.glColor3f(1.0, 0.3, 0.7)
    g.glPixelStorei(E.GL_UNPACK_LSB_FIRST, 1)
    g.glRasterPos2i(2, 2)
    g.glBitmap(13, 9, 0.0, 0.0, 0.0, 0.0, data)
    g.glPixelStorei(E.GL_UNPACK_LSB_FIRST, 0)
    g.glPixelStorei(E.GL_UNPACK_ROW_LENGTH, 21)
    g.glPixelStorei(E.GL_UNPACK_SKIP_PIXELS, 5)
    g.glPixelStorei(E.GL_UNPACK_SKIP_ROWS, 2)
    g.glColor3f(0.3, 0.8, 1.0)
    g.glRasterPos2i(18, 2)
    g.glBitmap(15, 10, 0.0, 0.0, 0.0, 0.0, data)
    g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 4)
    g.glPixelStorei(E.GL_UNPACK_LSB_FIRST, 1)
    g.glColor3f(1.0, 1.0, 0.0)
    g.glRasterPos2i(4, 22)
    g.glBitmap(17, 12, 0.0, 0.0, 0.0, 0.0, data)
    for p in (E.GL_UNPACK_ROW_LENGTH, E.GL_UNPACK_SKIP_PIXELS, E.GL_UNPACK_SKIP_ROWS, E.GL_UNPACK_LSB_FIRST):
        g.glPixelStorei(p, 0)
    g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 1)


def _bitmap_clipped_edges(g):
    g.glColor3f(1.0, 1.0, 1.0)
    g.glRasterPos2i(0, 0)
    g.glBitmap(0, 0, 0.0, 0.0, -4.0, -5.0, None)  # a valid position moved off the window
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_A)
    g.glWindowPos2i(35, 33)
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_F)
    g.glWindowPos2i(-3, 30)
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_F)
    g.glWindowPos2i(36, -4)
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_A)


def _bitmap_scissor(g):
    g.glEnable(E.GL_SCISSOR_TEST)
    g.glScissor(5, 7, 20, 9)
    g.glColor3f(0.0, 1.0, 1.0)
    g.glRasterPos2i(2, 3)
    for _ in range(3):
        g.glBitmap(8, 12, 0.0, 0.0, 9.0, 1.0, _GLYPH_A)
    g.glFlush()
    g.glDisable(E.GL_SCISSOR_TEST)
    g.glRasterPos2i(2, 25)
    g.glBitmap(8, 12, 0.0, 0.0, 9.0, 1.0, _GLYPH_F)


def _bitmap_alpha_test(g):
    g.glEnable(E.GL_ALPHA_TEST)
    g.glAlphaFunc(E.GL_GREATER, 0.5)
    g.glColor4f(1.0, 0.0, 0.0, 0.4)
    g.glRasterPos2i(2, 2)
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_A)  # fails
    g.glColor4f(0.0, 1.0, 0.0, 0.6)
    g.glRasterPos2i(12, 2)
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_A)  # passes
    g.glAlphaFunc(E.GL_EQUAL, 0.6)
    g.glColor4f(0.0, 0.0, 1.0, 0.6)
    g.glRasterPos2i(22, 2)
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_F)
    g.glFinish()
    g.glDisable(E.GL_ALPHA_TEST)


def _bitmap_cache_state(g):
    # the batch is drawn with the state of the last glBitmap: the alpha test enabled after it
    # never applies, the one enabled between bitmaps neither
    g.glColor4f(1.0, 0.5, 0.25, 0.5)
    g.glRasterPos2i(1, 1)
    g.glBitmap(8, 12, 0.0, 0.0, 9.0, 0.0, _GLYPH_F)
    g.glEnable(E.GL_ALPHA_TEST)
    g.glAlphaFunc(E.GL_GREATER, 0.6)
    g.glBitmap(8, 12, 0.0, 0.0, 9.0, 0.0, _GLYPH_A)
    g.glDisable(E.GL_ALPHA_TEST)
    g.glRasterPos2i(1, 14)
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_F)
    g.glEnable(E.GL_ALPHA_TEST)
    g.glFlush()
    g.glDisable(E.GL_ALPHA_TEST)
    # a batch flushed by a colour change: drawn with the state of the bitmap that flushes it
    g.glColor4f(0.2, 0.9, 0.9, 0.5)
    g.glRasterPos2i(20, 1)
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_A)
    g.glEnable(E.GL_ALPHA_TEST)
    g.glColor4f(0.9, 0.9, 0.2, 0.7)
    g.glRasterPos2i(20, 20)
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_A)
    g.glDisable(E.GL_ALPHA_TEST)
    g.glFlush()


def _bitmap_cache_overlap(g):
    # overlapping bitmaps of one batch are or-ed into one mask and blended once
    g.glEnable(E.GL_BLEND)
    g.glBlendFunc(E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)
    g.glColor4f(1.0, 1.0, 1.0, 0.5)
    g.glRasterPos2i(3, 3)
    g.glBitmap(8, 12, 0.0, 0.0, 3.0, 2.0, _GLYPH_A)
    g.glBitmap(8, 12, 0.0, 0.0, 3.0, 2.0, _GLYPH_A)
    g.glBitmap(8, 12, 0.0, 0.0, 3.0, 2.0, _GLYPH_F)
    # beyond the 512 x 32 box: a new batch
    g.glRasterPos2i(20, 10)
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 14.0, _GLYPH_A)
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_A)
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_F)
    g.glDisable(E.GL_BLEND)


def _bitmap_lists(g):
    # display lists: compiled bitmaps draw one by one (overlaps blend twice); glListBase + glCallLists
    base = g.glGenLists(2)
    g.glNewList(base, E.GL_COMPILE)
    g.glBitmap(8, 12, 0.0, 0.0, 4.0, 1.0, _GLYPH_A)
    g.glEndList()
    g.glPixelStorei(E.GL_UNPACK_LSB_FIRST, 1)  # compiled with the unpack state of compile time
    g.glNewList(base + 1, E.GL_COMPILE)
    g.glBitmap(8, 12, 0.0, 0.0, 9.0, 0.0, _GLYPH_F)
    g.glEndList()
    g.glPixelStorei(E.GL_UNPACK_LSB_FIRST, 0)
    g.glEnable(E.GL_BLEND)
    g.glBlendFunc(E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)
    g.glColor4f(1.0, 0.9, 0.2, 0.5)
    g.glRasterPos2i(2, 5)
    g.glListBase(base)
    g.glCallLists(np.array([0, 0, 1, 0, 1], np.uint8))
    g.glDisable(E.GL_BLEND)
    g.glRasterPos2i(2, 25)
    g.glCallList(base + 1)
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_A)
    g.glCallList(base)


def _bitmap_depth(g):
    # the raster z against a depth quad; depth writes by bitmaps
    g.glColor3f(0.5, 0.5, 0.5)
    g.glBegin(E.GL_QUADS)
    for x, y in ((0, 0), (SIZE, 0), (SIZE, SIZE), (0, SIZE)):
        g.glVertex3f(x, y, x / SIZE - 0.5)
    g.glEnd()
    g.glColor3f(1.0, 0.2, 0.2)
    for i in range(4):
        g.glRasterPos3f(2 + 9 * i, 4, 0.6 - 0.4 * i)
        g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_A)
    g.glColor3f(0.2, 1.0, 0.2)
    g.glRasterPos3f(2, 20, 0.1)
    g.glBitmap(8, 12, 0.0, 0.0, 4.0, 2.0, _GLYPH_A)
    g.glColor3f(0.2, 0.2, 1.0)
    g.glRasterPos3f(4, 22, 0.1)
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_F)  # same z: GL_LESS fails where the green one wrote


def _bitmap_stencil(g):
    g.glEnable(E.GL_STENCIL_TEST)
    g.glStencilFunc(E.GL_ALWAYS, 1, 0xFF)
    g.glStencilOp(E.GL_KEEP, E.GL_KEEP, E.GL_INCR)
    g.glColor3f(1.0, 0.0, 1.0)
    g.glRasterPos2i(4, 4)
    g.glBitmap(8, 12, 0.0, 0.0, 3.0, 0.0, _GLYPH_A)
    g.glFlush()
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_F)
    g.glFlush()
    g.glStencilFunc(E.GL_EQUAL, 2, 0xFF)
    g.glStencilOp(E.GL_KEEP, E.GL_KEEP, E.GL_KEEP)
    g.glColor3f(1.0, 1.0, 1.0)
    g.glBegin(E.GL_QUADS)
    for x, y in ((0, 0), (SIZE, 0), (SIZE, SIZE), (0, SIZE)):
        g.glVertex2f(x, y)
    g.glEnd()
    g.glDisable(E.GL_STENCIL_TEST)


def _rasterpos_invalid(g):
    g.glColor3f(1.0, 1.0, 0.0)
    g.glRasterPos2i(5, 5)
    g.glRasterPos2f(-0.5, 10.0)  # outside the view volume: invalid, nothing drawn, no move
    g.glBitmap(8, 12, 0.0, 0.0, 20.0, 0.0, _GLYPH_A)
    g.glDrawPixels(4, 4, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _image(4, 4))
    g.glRasterPos3f(10.0, 10.0, 1.5)  # beyond the far plane
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_A)
    g.glRasterPos2i(40, 40)  # on the edge: valid
    g.glBitmap(8, 12, 10.0, 13.0, 0.0, 0.0, _GLYPH_F)
    g.glRasterPos4f(10.0, 10.0, 0.0, -1.0)  # w < 0
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_A)
    g.glRasterPos4f(30.0, 20.0, 0.0, 2.0)  # x/w = 15, y/w = 10 after the ortho's w
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_A)


def _rasterpos_perspective(g):
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    g.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glTranslatef(0.1, -0.2, -3.0)
    g.glRotatef(30.0, 0.3, 1.0, 0.2)
    g.glColor3f(0.9, 0.4, 0.1)
    for i in range(6):
        g.glRasterPos3f(-1.0 + 0.4 * i, -0.8 + 0.3 * i, 0.5 * i - 1.0)
        g.glBitmap(8, 12, 4.0, 6.0, 0.0, 0.0, _GLYPH_A)
    g.glEnable(E.GL_CLIP_PLANE0)
    g.glClipPlane(E.GL_CLIP_PLANE0, (1.0, 0.0, 0.0, 0.0))
    g.glRasterPos3f(-0.5, 1.0, 0.0)  # clipped by the user plane
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_F)
    g.glRasterPos3f(0.5, 1.0, 0.0)
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_F)
    g.glDisable(E.GL_CLIP_PLANE0)


def _windowpos(g):
    g.glColor3f(0.3, 0.9, 0.5)
    g.glWindowPos2i(3, 3)
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_A)
    g.glWindowPos2f(13.5, 2.7)
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_A)
    g.glWindowPos3f(24.0, 4.0, 0.25)
    g.glDrawPixels(5, 6, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _image(5, 6))
    g.glWindowPos2d(3.0, 20.0)
    g.glColor4f(2.0, -1.0, 0.5, 1.0)  # window positions clamp the raster colour
    g.glWindowPos2sv(np.array([3, 20], np.int16))
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_F)
    g.glRasterPos2iv(np.array([20, 20], np.int32))  # raster positions keep it unclamped
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_F)


# ----------------------------------------------------------------------------------------------
# bodies: glDrawPixels

def _drawpixels_formats(g):
    g.glRasterPos2i(1, 1)
    g.glDrawPixels(7, 5, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _image(7, 5))
    g.glRasterPos2i(10, 1)
    g.glDrawPixels(7, 5, E.GL_RGB, E.GL_UNSIGNED_BYTE, _image(7, 5, comps=3))
    g.glRasterPos2i(19, 1)
    g.glDrawPixels(7, 5, E.GL_LUMINANCE, E.GL_UNSIGNED_BYTE, _image(7, 5, comps=1))
    g.glEnable(E.GL_BLEND)
    g.glBlendFunc(E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)
    g.glRasterPos2i(28, 1)
    g.glDrawPixels(7, 5, E.GL_LUMINANCE_ALPHA, E.GL_UNSIGNED_BYTE, _image(7, 5, comps=2))
    g.glRasterPos2i(1, 10)
    g.glDrawPixels(7, 5, E.GL_ALPHA, E.GL_UNSIGNED_BYTE, _image(7, 5, comps=1))
    g.glDisable(E.GL_BLEND)
    g.glRasterPos2i(10, 10)
    g.glDrawPixels(7, 5, E.GL_RGBA, E.GL_FLOAT, _image(7, 5, dtype=np.float32))
    g.glRasterPos2i(19, 10)
    g.glDrawPixels(7, 5, E.GL_RGB, E.GL_FLOAT, _image(7, 5, dtype=np.float32, comps=3))
    g.glRasterPos2i(28, 10)
    g.glDrawPixels(7, 5, E.GL_LUMINANCE, E.GL_FLOAT, _image(7, 5, dtype=np.float32, comps=1))
    g.glRasterPos2i(1, 20)
    g.glDrawPixels(7, 5, E.GL_BGRA, E.GL_UNSIGNED_BYTE, _image(7, 5, seed=9))
    g.glRasterPos2i(10, 20)
    g.glDrawPixels(7, 5, E.GL_RED, E.GL_UNSIGNED_BYTE, _image(7, 5, comps=1, seed=5))
    g.glRasterPos2i(19, 20)
    g.glDrawPixels(7, 5, E.GL_LUMINANCE_ALPHA, E.GL_FLOAT, _image(7, 5, dtype=np.float32, comps=2))


def _drawpixels_unpack(g):
    img = _image(11, 9, seed=4, comps=3)
    g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 4)
    g.glPixelStorei(E.GL_UNPACK_ROW_LENGTH, 11)
    g.glPixelStorei(E.GL_UNPACK_SKIP_PIXELS, 2)
    g.glPixelStorei(E.GL_UNPACK_SKIP_ROWS, 1)
    g.glRasterPos2i(5, 5)
    g.glDrawPixels(7, 6, E.GL_RGB, E.GL_UNSIGNED_BYTE, np.concatenate([img.reshape(-1), np.zeros(40, np.uint8)]))
    for p in (E.GL_UNPACK_ROW_LENGTH, E.GL_UNPACK_SKIP_PIXELS, E.GL_UNPACK_SKIP_ROWS):
        g.glPixelStorei(p, 0)
    g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 1)


def _zoom(zx, zy, positions):
    def body(g):
        g.glPixelZoom(zx, zy)
        for i, (x, y) in enumerate(positions):
            g.glRasterPos2f(x, y)
            g.glDrawPixels(5, 4, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _image(5, 4, seed=20 + i))
        g.glPixelZoom(1.0, 1.0)
    return body


def _drawpixels_depth_test(g):
    g.glColor3f(0.5, 0.5, 0.5)
    g.glBegin(E.GL_QUADS)
    for x, y in ((0, 0), (SIZE, 0), (SIZE, SIZE), (0, SIZE)):
        g.glVertex3f(x, y, y / SIZE - 0.5)
    g.glEnd()
    for i in range(5):
        g.glRasterPos3f(2 + 7 * i, 2, -0.8 + 0.4 * i)
        g.glDrawPixels(6, 36, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _image(6, 36, seed=i))


def _drawpixels_scale_bias(g):
    g.glPixelTransferf(E.GL_RED_SCALE, 0.5)
    g.glPixelTransferf(E.GL_GREEN_BIAS, 0.25)
    g.glPixelTransferf(E.GL_BLUE_SCALE, -1.0)
    g.glPixelTransferf(E.GL_BLUE_BIAS, 1.0)
    g.glPixelTransferf(E.GL_ALPHA_SCALE, 3.0)
    g.glRasterPos2i(2, 2)
    g.glDrawPixels(15, 15, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _image(15, 15))
    g.glRasterPos2i(20, 2)
    g.glDrawPixels(15, 15, E.GL_RGB, E.GL_FLOAT, _image(15, 15, dtype=np.float32, comps=3))
    g.glRasterPos2i(2, 20)
    g.glPixelZoom(1.5, 1.0)
    g.glDrawPixels(10, 10, E.GL_LUMINANCE, E.GL_UNSIGNED_BYTE, _image(10, 10, comps=1))
    g.glPixelZoom(1.0, 1.0)
    for p, v in ((E.GL_RED_SCALE, 1.0), (E.GL_GREEN_BIAS, 0.0), (E.GL_BLUE_SCALE, 1.0), (E.GL_BLUE_BIAS, 0.0),
                 (E.GL_ALPHA_SCALE, 1.0)):
        g.glPixelTransferf(p, v)


def _drawpixels_edges(g):
    g.glRasterPos2i(0, 0)
    g.glBitmap(0, 0, 0.0, 0.0, -5.0, -3.0, None)
    g.glDrawPixels(12, 9, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _image(12, 9))
    g.glWindowPos2i(33, 35)
    g.glDrawPixels(12, 9, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _image(12, 9, seed=6))
    g.glEnable(E.GL_SCISSOR_TEST)
    g.glScissor(12, 10, 15, 11)
    g.glWindowPos2i(10, 12)
    g.glPixelZoom(2.0, 1.5)
    g.glDrawPixels(12, 9, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _image(12, 9, seed=7))
    g.glPixelZoom(1.0, 1.0)
    g.glDisable(E.GL_SCISSOR_TEST)


def _drawpixels_fog_alpha(g):
    g.glEnable(E.GL_FOG)
    g.glFogi(E.GL_FOG_MODE, E.GL_LINEAR)
    g.glFogf(E.GL_FOG_START, 0.0)
    g.glFogf(E.GL_FOG_END, 4.0)
    g.glFogfv(E.GL_FOG_COLOR, (0.0, 0.0, 1.0, 1.0))
    g.glRasterPos2i(3, 3)
    g.glDrawPixels(10, 10, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _image(10, 10))
    g.glDisable(E.GL_FOG)
    g.glEnable(E.GL_ALPHA_TEST)
    g.glAlphaFunc(E.GL_GEQUAL, 0.5)
    g.glRasterPos2i(20, 3)
    g.glDrawPixels(10, 10, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _image(10, 10, seed=12))
    g.glDisable(E.GL_ALPHA_TEST)
    g.glColorMask(True, False, True, False)
    g.glRasterPos2i(3, 20)
    g.glDrawPixels(10, 10, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _image(10, 10, seed=13))
    g.glColorMask(True, True, True, True)


def _drawpixels_depth_image(g):
    g.glColor3f(0.9, 0.3, 0.2)
    g.glRasterPos3f(4, 4, 0.0)
    d = np.linspace(0.0, 1.0, 30 * 30, dtype=np.float32).reshape(30, 30)
    g.glDrawPixels(30, 30, E.GL_DEPTH_COMPONENT, E.GL_FLOAT, d)
    g.glColor3f(0.2, 0.9, 0.2)
    g.glBegin(E.GL_QUADS)
    for x, y in ((0, 0), (SIZE, 0), (SIZE, SIZE), (0, SIZE)):
        g.glVertex3f(x, y, 0.0)  # z 0.5: covers where the image is farther
    g.glEnd()
    g.glRasterPos2i(20, 2)
    g.glDrawPixels(16, 10, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_BYTE, _image(16, 10, comps=1))


def _drawpixels_stencil_image(g):
    s = (np.arange(30 * 30, dtype=np.uint32) % 7).astype(np.uint8).reshape(30, 30)
    g.glStencilMask(0x0F)
    g.glWindowPos2i(3, 5)
    g.glDrawPixels(30, 30, E.GL_STENCIL_INDEX, E.GL_UNSIGNED_BYTE, s | 0xF0)
    g.glStencilMask(0xFF)
    g.glEnable(E.GL_STENCIL_TEST)
    g.glStencilFunc(E.GL_LESS, 3, 0xFF)
    g.glColor3f(1.0, 1.0, 0.0)
    g.glBegin(E.GL_QUADS)
    for x, y in ((0, 0), (SIZE, 0), (SIZE, SIZE), (0, SIZE)):
        g.glVertex2f(x, y)
    g.glEnd()
    g.glDisable(E.GL_STENCIL_TEST)


def _typed(w, h, comps, dtype, seed=0):
    """Random client values of ``dtype`` (every bit pattern for the integer types; floats in [-0.2, 1.2])."""
    rng = np.random.default_rng(seed)
    if dtype == np.float32:
        return rng.uniform(-0.2, 1.2, (h, w, comps)).astype(np.float32)
    info = np.iinfo(dtype)
    return rng.integers(info.min, info.max, (h, w, comps), dtype=dtype, endpoint=True)


def _halfs(w, h, comps, seed=0):
    """Half floats in [-0.5, 2] (a float16 array: PyOpenGL converts other dtypes to GL_HALF_FLOAT by value)."""
    return np.random.default_rng(seed).uniform(-0.5, 2.0, (h, w, comps)).astype(np.float16)


def _drawpixels_array_types(g):
    """Every array type (Mesa's temporary texture: RGBA16, RGBA16_SNORM, RGBA8_SNORM, RGBA16F, RGBA32F...)."""
    g.glEnable(E.GL_BLEND)
    g.glBlendFunc(E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)
    draws = [(E.GL_RGBA, E.GL_UNSIGNED_SHORT, _typed(7, 5, 4, np.uint16)),
             (E.GL_RGB, E.GL_SHORT, _typed(7, 5, 3, np.int16, 1)),
             (E.GL_LUMINANCE_ALPHA, E.GL_UNSIGNED_INT, _typed(7, 5, 2, np.uint32, 2)),
             (E.GL_BGRA, E.GL_INT, _typed(7, 5, 4, np.int32, 3)),
             (E.GL_RG, E.GL_HALF_FLOAT, _halfs(7, 5, 2, 4)),
             (E.GL_ALPHA, E.GL_BYTE, _typed(7, 5, 1, np.int8, 5)),
             (E.GL_GREEN, E.GL_UNSIGNED_SHORT, _typed(7, 5, 1, np.uint16, 6)),
             (E.GL_BGR, E.GL_INT, _typed(7, 5, 3, np.int32, 7)),
             (E.GL_LUMINANCE, E.GL_SHORT, _typed(7, 5, 1, np.int16, 8)),
             (E.GL_RGBA, E.GL_HALF_FLOAT, _halfs(7, 5, 4, 9)),
             (E.GL_BLUE, E.GL_UNSIGNED_INT, _typed(7, 5, 1, np.uint32, 10)),
             (E.GL_RGB, E.GL_BYTE, _typed(7, 5, 3, np.int8, 11))]
    for i, (fmt, typ, data) in enumerate(draws):
        g.glRasterPos2i(1 + 9 * (i % 4), 1 + 9 * (i // 4))
        g.glDrawPixels(7, 5, fmt, typ, data)
    g.glDisable(E.GL_BLEND)


def _drawpixels_packed_types(g):
    """The packed types (8-bit-fitting textures sampled with their bits replicated to 8)."""
    u8, u16, u32 = np.uint8, np.uint16, np.uint32
    draws = [(E.GL_RGB, E.GL_UNSIGNED_BYTE_3_3_2, u8), (E.GL_RGB, E.GL_UNSIGNED_BYTE_2_3_3_REV, u8),
             (E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5, u16), (E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5_REV, u16),
             (E.GL_RGBA, E.GL_UNSIGNED_SHORT_4_4_4_4, u16), (E.GL_BGRA, E.GL_UNSIGNED_SHORT_4_4_4_4_REV, u16),
             (E.GL_RGBA, E.GL_UNSIGNED_SHORT_5_5_5_1, u16), (E.GL_BGRA, E.GL_UNSIGNED_SHORT_1_5_5_5_REV, u16),
             (E.GL_RGBA, E.GL_UNSIGNED_INT_8_8_8_8, u32), (E.GL_BGRA, E.GL_UNSIGNED_INT_8_8_8_8_REV, u32),
             (E.GL_BGRA, E.GL_UNSIGNED_INT_10_10_10_2, u32), (E.GL_RGBA, E.GL_UNSIGNED_INT_2_10_10_10_REV, u32)]
    for i, (fmt, typ, dtype) in enumerate(draws):
        g.glRasterPos2i(1 + 9 * (i % 4), 1 + 9 * (i // 4))
        g.glDrawPixels(7, 5, fmt, typ, _typed(7, 5, 1, dtype, seed=20 + i))


def _drawpixels_types_transfer(g):
    """Swapped bytes, a row length, a pixel zoom and a scale / bias over 16-bit, 32-bit and packed types."""
    g.glPixelStorei(E.GL_UNPACK_SWAP_BYTES, 1)
    g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 8)
    g.glPixelStorei(E.GL_UNPACK_ROW_LENGTH, 9)
    g.glPixelTransferf(E.GL_RED_SCALE, 1.5)
    g.glPixelTransferf(E.GL_GREEN_BIAS, -0.25)
    g.glPixelTransferf(E.GL_ALPHA_SCALE, 0.5)
    g.glPixelZoom(1.5, -1.25)
    g.glRasterPos2i(2, 18)
    g.glDrawPixels(8, 12, E.GL_RGBA, E.GL_UNSIGNED_SHORT, _typed(16, 12, 4, np.uint16, 30))
    g.glPixelZoom(2.0, 1.0)
    g.glRasterPos2i(18, 2)
    g.glDrawPixels(8, 12, E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5, _typed(16, 12, 1, np.uint16, 31))
    g.glPixelZoom(1.0, 1.0)
    g.glRasterPos2i(4, 24)
    g.glDrawPixels(8, 12, E.GL_LUMINANCE_ALPHA, E.GL_INT, _typed(16, 12, 2, np.int32, 32))
    g.glRasterPos2i(20, 24)
    g.glDrawPixels(8, 12, E.GL_BGRA, E.GL_UNSIGNED_INT_8_8_8_8, _typed(16, 12, 1, np.uint32, 33))
    for p, v in ((E.GL_RED_SCALE, 1.0), (E.GL_GREEN_BIAS, 0.0), (E.GL_ALPHA_SCALE, 1.0)):
        g.glPixelTransferf(p, v)
    g.glPixelStorei(E.GL_UNPACK_SWAP_BYTES, 0)
    g.glPixelStorei(E.GL_UNPACK_ROW_LENGTH, 0)
    g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 1)


def _drawpixels_depth_stencil_types(g):
    """DEPTH_COMPONENT of 16-bit, 32-bit and half types (depth scale / bias too), STENCIL_INDEX of SHORT and
    FLOAT; quads through the depth and stencil tests show what was stored."""
    g.glColor3f(0.9, 0.3, 0.2)
    g.glRasterPos3f(2, 2, 0.0)
    g.glDrawPixels(17, 17, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_SHORT, _typed(17, 17, 1, np.uint16, 40))
    g.glRasterPos3f(21, 2, 0.0)
    g.glDrawPixels(17, 17, E.GL_DEPTH_COMPONENT, E.GL_INT, _typed(17, 17, 1, np.int32, 41))
    g.glPixelTransferf(E.GL_DEPTH_SCALE, 0.5)
    g.glPixelTransferf(E.GL_DEPTH_BIAS, 0.3)
    g.glRasterPos3f(2, 21, 0.0)
    g.glDrawPixels(17, 17, E.GL_DEPTH_COMPONENT, E.GL_HALF_FLOAT, _halfs(17, 17, 1, 42))
    g.glPixelTransferf(E.GL_DEPTH_SCALE, 1.0)
    g.glPixelTransferf(E.GL_DEPTH_BIAS, 0.0)
    g.glWindowPos2i(21, 21)
    g.glDrawPixels(17, 17, E.GL_STENCIL_INDEX, E.GL_SHORT, _typed(17, 17, 1, np.int16, 43))
    g.glWindowPos2i(0, 36)
    g.glDrawPixels(40, 4, E.GL_STENCIL_INDEX, E.GL_FLOAT, np.linspace(-3, 300, 160, dtype=np.float32))
    g.glColor3f(0.2, 0.9, 0.2)
    g.glBegin(E.GL_QUADS)
    for x, y in ((0, 0), (SIZE, 0), (SIZE, 20), (0, 20)):
        g.glVertex3f(x, y, 0.0)  # z 0.5: covers where the depth images are farther
    g.glEnd()
    g.glDisable(E.GL_DEPTH_TEST)
    g.glEnable(E.GL_STENCIL_TEST)
    g.glStencilFunc(E.GL_LESS, 100, 0xFF)  # passes where the stencil images stored more than 100
    g.glColor3f(0.2, 0.3, 0.9)
    g.glBegin(E.GL_QUADS)
    for x, y in ((0, 20), (SIZE, 20), (SIZE, SIZE), (0, SIZE)):
        g.glVertex2f(x, y)
    g.glEnd()
    g.glDisable(E.GL_STENCIL_TEST)


# ----------------------------------------------------------------------------------------------
# bodies: glCopyPixels

def _copypixels_blit(g):
    g.glRasterPos2i(2, 2)
    g.glDrawPixels(12, 10, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _image(12, 10))
    g.glRasterPos2i(20, 20)
    g.glCopyPixels(0, 0, 16, 14, E.GL_COLOR)
    g.glColorMask(False, True, True, True)  # the blit ignores the colour mask
    g.glRasterPos2i(20, 2)
    g.glCopyPixels(2, 2, 12, 10, E.GL_COLOR)
    g.glColorMask(True, True, True, True)
    g.glEnable(E.GL_SCISSOR_TEST)  # but not the scissor box
    g.glScissor(0, 22, 12, 8)
    g.glRasterPos2i(2, 20)
    g.glCopyPixels(30, 30, 15, 15, E.GL_COLOR)  # partly outside the read buffer: clipped
    g.glDisable(E.GL_SCISSOR_TEST)


def _copypixels_draw_path(g):
    g.glRasterPos2i(2, 2)
    g.glDrawPixels(12, 10, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _image(12, 10))
    g.glRasterPos2i(6, 5)
    g.glCopyPixels(2, 2, 12, 10, E.GL_COLOR)  # overlapping: the draw path
    g.glEnable(E.GL_BLEND)  # blending: the draw path
    g.glBlendFunc(E.GL_ONE, E.GL_ONE)
    g.glColorMask(True, False, True, True)
    g.glRasterPos2i(22, 2)
    g.glCopyPixels(2, 2, 14, 12, E.GL_COLOR)
    g.glColorMask(True, True, True, True)
    g.glDisable(E.GL_BLEND)
    g.glPixelZoom(1.5, -1.25)  # zoom: the draw path
    g.glRasterPos2i(4, 38)
    g.glCopyPixels(20, 0, 12, 12, E.GL_COLOR)
    g.glPixelZoom(1.0, 1.0)


def _copypixels_depth_stencil(g):
    g.glColor3f(0.7, 0.2, 0.9)
    g.glBegin(E.GL_QUADS)
    for x, y in ((0, 0), (20, 0), (20, 20), (0, 20)):
        g.glVertex3f(x, y, x / 20 - 0.5)
    g.glEnd()
    g.glRasterPos2i(20, 20)
    g.glCopyPixels(0, 0, 20, 20, E.GL_DEPTH)
    g.glEnable(E.GL_STENCIL_TEST)
    g.glStencilFunc(E.GL_ALWAYS, 5, 0xFF)
    g.glStencilOp(E.GL_KEEP, E.GL_KEEP, E.GL_REPLACE)
    g.glBegin(E.GL_TRIANGLES)
    g.glVertex2f(0, 20)
    g.glVertex2f(20, 20)
    g.glVertex2f(0, 40)
    g.glEnd()
    g.glDisable(E.GL_STENCIL_TEST)
    g.glRasterPos2i(20, 0)
    g.glCopyPixels(0, 20, 20, 20, E.GL_STENCIL)
    g.glEnable(E.GL_STENCIL_TEST)
    g.glStencilFunc(E.GL_EQUAL, 5, 0xFF)
    g.glDepthFunc(E.GL_LESS)
    g.glColor3f(1.0, 1.0, 1.0)
    g.glBegin(E.GL_QUADS)
    for x, y in ((0, 0), (SIZE, 0), (SIZE, SIZE), (0, SIZE)):
        g.glVertex3f(x, y, 0.1)
    g.glEnd()
    g.glDisable(E.GL_STENCIL_TEST)


def _two_sided_stencil(g):
    # the bitmap quad faces back on a framebuffer object, front on a window; pixel rectangles face front
    g.glEnable(E.GL_STENCIL_TEST)
    g.glStencilFuncSeparate(E.GL_FRONT, E.GL_ALWAYS, 1, 0xFF)
    g.glStencilFuncSeparate(E.GL_BACK, E.GL_ALWAYS, 2, 0xFF)
    g.glStencilOp(E.GL_KEEP, E.GL_KEEP, E.GL_REPLACE)
    g.glRasterPos2i(2, 2)
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_A)
    g.glRasterPos2i(12, 2)
    g.glDrawPixels(8, 12, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _image(8, 12))
    g.glRasterPos2i(22, 2)
    g.glCopyPixels(2, 2, 8, 12, E.GL_COLOR)  # stencil writes: the draw path
    g.glStencilFunc(E.GL_EQUAL, 2, 0xFF)
    g.glStencilOp(E.GL_KEEP, E.GL_KEEP, E.GL_KEEP)
    g.glColor3f(1.0, 0.0, 0.0)
    g.glBegin(E.GL_QUADS)
    for x, y in ((0, 0), (SIZE, 0), (SIZE, SIZE), (0, SIZE)):
        g.glVertex2f(x, y)
    g.glEnd()
    g.glStencilFunc(E.GL_EQUAL, 1, 0xFF)
    g.glColor3f(0.0, 0.0, 1.0)
    g.glBegin(E.GL_QUADS)
    for x, y in ((0, 0), (SIZE, 0), (SIZE, SIZE), (0, SIZE)):
        g.glVertex2f(x, y)
    g.glEnd()
    g.glDisable(E.GL_STENCIL_TEST)


def _fog(g):
    # bitmaps and pixel rectangles read a fog coordinate of 0 (neither the raster distance nor glFogCoord)
    g.glEnable(E.GL_FOG)
    g.glFogi(E.GL_FOG_MODE, E.GL_LINEAR)
    g.glFogf(E.GL_FOG_START, -2.0)
    g.glFogf(E.GL_FOG_END, 4.0)
    g.glFogfv(E.GL_FOG_COLOR, (0.0, 0.2, 1.0, 0.5))
    g.glTranslatef(0.0, 0.0, -0.5)
    g.glColor4f(1.0, 0.3, 0.0, 1.0)
    g.glRasterPos2i(2, 2)
    g.glBitmap(8, 12, 0.0, 0.0, 10.0, 0.0, _GLYPH_A)
    g.glDrawPixels(8, 12, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _image(8, 12))
    g.glFogi(E.GL_FOG_MODE, E.GL_EXP)
    g.glFogf(E.GL_FOG_DENSITY, 0.7)
    g.glRasterPos2i(2, 20)
    g.glBitmap(8, 12, 0.0, 0.0, 10.0, 0.0, _GLYPH_F)
    g.glFogi(E.GL_FOG_COORD_SRC, E.GL_FOG_COORD)
    g.glFogCoordf(3.0)
    g.glFogi(E.GL_FOG_MODE, E.GL_LINEAR)
    g.glFogf(E.GL_FOG_START, -1.0)
    g.glRasterPos2i(14, 20)
    g.glBitmap(8, 12, 0.0, 0.0, 10.0, 0.0, _GLYPH_F)
    g.glFlush()
    g.glDisable(E.GL_FOG)


def _bitmap_big(g):
    # a bitmap taller than the 32-row cache draws at once; the pending batch is drawn later, over it
    g.glEnable(E.GL_BLEND)
    g.glBlendFunc(E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)
    g.glColor4f(1.0, 0.0, 0.0, 0.5)
    g.glRasterPos2i(3, 3)
    g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_A)
    big = np.random.default_rng(5).integers(0, 256, 3 * 36, dtype=np.uint8)
    g.glBitmap(24, 36, 0.0, 0.0, 0.0, 0.0, big)
    g.glFlush()
    g.glDisable(E.GL_BLEND)


def _lit_bitmaps(g):
    # the raster colour lit by shade_rastpos (rastpos.c), drawn by bitmaps
    g.glEnable(E.GL_LIGHTING)
    g.glEnable(E.GL_LIGHT0)
    g.glLightfv(E.GL_LIGHT0, E.GL_POSITION, (10.0, 30.0, 5.0, 1.0))
    g.glLightfv(E.GL_LIGHT0, E.GL_DIFFUSE, (0.9, 0.8, 0.4, 1.0))
    g.glLightf(E.GL_LIGHT0, E.GL_QUADRATIC_ATTENUATION, 0.0005)
    g.glMaterialfv(E.GL_FRONT, E.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    g.glMaterialf(E.GL_FRONT, E.GL_SHININESS, 8.0)
    for i in range(12):
        g.glNormal3f(np.cos(i * 0.5), np.sin(i * 0.5), 0.7)
        g.glRasterPos2i(2 + 9 * (i % 4), 2 + 13 * (i // 4))
        g.glBitmap(8, 12, 0.0, 0.0, 0.0, 0.0, _GLYPH_A)
    g.glDisable(E.GL_LIGHTING)


# ----------------------------------------------------------------------------------------------
# bodies: texturing left enabled (pipeline/pixelrect.py: the quad's own coordinates, or the
# current ones, per unit)

def _texture(g, unit=0, size=16, env=E.GL_MODULATE, min_filter=E.GL_LINEAR, mipmaps=False, seed=0):
    """A position-dependent RGBA texture on ``unit`` (enabled), with mipmap levels of their own if asked."""
    g.glActiveTexture(E.GL_TEXTURE0 + unit)
    name = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, name)
    j, i = np.mgrid[0:size, 0:size]
    img = np.zeros((size, size, 4), np.uint8)
    img[..., 0] = (i * 255) // (size - 1)
    img[..., 1] = (j * 255) // (size - 1)
    img[..., 2] = (97 * (i + j) + 40 * seed) % 256
    img[..., 3] = 128 + ((i * 7 + j * 3) % 128)
    g.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA8, size, size, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, img)
    if mipmaps:
        level, s = 1, size // 2
        while s >= 1:
            lv = np.zeros((s, s, 4), np.uint8)
            jj, ii = np.mgrid[0:s, 0:s]
            lv[..., 0] = 40 * level
            lv[..., 1] = (ii * 255) // max(s - 1, 1)
            lv[..., 2] = (jj * 255) // max(s - 1, 1)
            lv[..., 3] = 255 - 20 * level
            g.glTexImage2D(E.GL_TEXTURE_2D, level, E.GL_RGBA8, s, s, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, lv)
            level, s = level + 1, s // 2
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, min_filter)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, E.GL_LINEAR)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, env)
    g.glEnable(E.GL_TEXTURE_2D)
    g.glActiveTexture(E.GL_TEXTURE0)
    return name


def _textured_quad(g, x0, y0, x1, y1, units=(0,), tc_scale=1.0):
    """A quad with texture coordinates on ``units`` (the draw leaves them varying: ``_VaryingInputs``)."""
    g.glBegin(E.GL_QUADS)
    for vx, vy in ((0, 0), (1, 0), (1, 1), (0, 1)):
        for u in units:
            g.glMultiTexCoord2f(E.GL_TEXTURE0 + u, vx * tc_scale, vy * tc_scale)
        g.glVertex2f(x0 + (x1 - x0) * vx, y0 + (y1 - y0) * vy)
    g.glEnd()


def _plain_quad(g, x0, y0, x1, y1):
    """A quad without texture coordinates: the fragment program reads the current ones as constants."""
    g.glBegin(E.GL_QUADS)
    for vx, vy in ((0, 0), (1, 0), (1, 1), (0, 1)):
        g.glVertex2f(x0 + (x1 - x0) * vx, y0 + (y1 - y0) * vy)
    g.glEnd()


def _glut_char(g, glyph, advance=9.0):
    """What glutBitmapCharacter does around its glBitmap (freeglut 3.4.0)."""
    g.glPushClientAttrib(E.GL_CLIENT_PIXEL_STORE_BIT)
    g.glPixelStorei(E.GL_UNPACK_SWAP_BYTES, 0)
    g.glPixelStorei(E.GL_UNPACK_LSB_FIRST, 0)
    g.glPixelStorei(E.GL_UNPACK_ROW_LENGTH, 0)
    g.glPixelStorei(E.GL_UNPACK_SKIP_ROWS, 0)
    g.glPixelStorei(E.GL_UNPACK_SKIP_PIXELS, 0)
    g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 1)
    g.glBitmap(8, 12, 0.0, 2.0, advance, 0.0, glyph)
    g.glPopClientAttrib()


def _textured_text(env, mipmaps):
    def body(g):
        _texture(g, env=env, min_filter=E.GL_LINEAR_MIPMAP_LINEAR if mipmaps else E.GL_LINEAR, mipmaps=mipmaps)
        g.glColor4f(0.9, 0.9, 0.9, 1.0)
        _textured_quad(g, 2, 20, 38, 38, tc_scale=1.5)
        # text over the scene, GL_TEXTURE_2D still on: unit 0 samples the bitmap quad's coordinates
        g.glColor3f(1.0, 0.8, 0.2)
        g.glRasterPos2f(2.0, 24.0)
        for glyph in (_GLYPH_F, _GLYPH_A, _GLYPH_F, _GLYPH_A):
            _glut_char(g, glyph)
        g.glFlush()
        # after a draw without texture coordinates: the current one, a constant
        g.glColor3f(0.2, 0.4, 1.0)
        _plain_quad(g, 30, 2, 38, 10)
        g.glTexCoord2f(0.35, 0.8)
        g.glColor3f(0.3, 1.0, 0.5)
        g.glRasterPos2f(1.5, 6.0)
        for glyph in (_GLYPH_A, _GLYPH_A, _GLYPH_F):
            _glut_char(g, glyph, advance=8.5)
        g.glFlush()  # the end of a frame (a unit disabled before the batch is drawn: Mesa may crash)
        g.glDisable(E.GL_TEXTURE_2D)
    return body


def _textured_bitmap_cache(g):
    # the batch (512 x 32 coordinates) is drawn at the flush, with the constants current then: a
    # glTexCoord after the last glBitmap is not copied into the context before it (no FLUSH_CURRENT)
    _texture(g, env=E.GL_REPLACE, min_filter=E.GL_NEAREST)
    _textured_quad(g, 30, 30, 38, 38)
    g.glColor4f(1.0, 0.5, 0.25, 0.6)
    g.glRasterPos2i(3, 3)
    g.glBitmap(8, 12, 0.0, 0.0, 5.0, 3.0, _GLYPH_A)  # overlapping: the or-ed mask blends once
    g.glBitmap(8, 12, 0.0, 0.0, 5.0, 0.0, _GLYPH_F)
    g.glEnable(E.GL_ALPHA_TEST)  # after the last bitmap: the batch does not see it
    g.glAlphaFunc(E.GL_GREATER, 0.9)
    g.glTexCoord2f(0.9, 0.1)
    g.glClear(E.GL_DEPTH_BUFFER_BIT)
    g.glDisable(E.GL_ALPHA_TEST)
    _plain_quad(g, 34, 2, 38, 6)
    g.glTexCoord2f(0.6, 0.3)
    g.glRasterPos2i(3, 20)
    g.glBitmap(8, 12, 0.0, 0.0, 10.0, 0.0, _GLYPH_A)
    g.glTexCoord2f(0.1, 0.9)  # not yet in the context when the batch is read back
    g.glBitmap(8, 12, 0.0, 0.0, 10.0, 0.0, _GLYPH_F)
    g.glTexCoord2f(0.2, 0.2)
    g.glGetFloatv(E.GL_CURRENT_TEXTURE_COORDS)  # FLUSH_CURRENT: the next bitmap's batch sees it
    g.glRasterPos2i(24, 20)
    g.glBitmap(8, 12, 0.0, 0.0, 10.0, 0.0, _GLYPH_A)
    g.glFlush()
    g.glDisable(E.GL_TEXTURE_2D)


def _textured_bitmap_lists(g):
    # bitmaps in display lists: unpacked at compile time, drawn one by one, textured
    _texture(g, env=E.GL_MODULATE, min_filter=E.GL_LINEAR_MIPMAP_NEAREST, mipmaps=True)
    base = g.glGenLists(2)
    g.glNewList(base, E.GL_COMPILE)
    g.glBitmap(8, 12, 0.0, 0.0, 9.0, 0.0, _GLYPH_F)
    g.glEndList()
    g.glNewList(base + 1, E.GL_COMPILE)
    g.glBitmap(8, 12, 0.0, 0.0, 9.0, 0.0, _GLYPH_A)
    g.glEndList()
    g.glListBase(base)
    _textured_quad(g, 20, 30, 38, 38)
    g.glColor3f(1.0, 1.0, 0.5)
    g.glRasterPos2i(2, 3)
    g.glCallLists(4, E.GL_UNSIGNED_BYTE, bytes([0, 1, 1, 0]))
    _plain_quad(g, 2, 34, 6, 38)
    g.glTexCoord2f(0.7, 0.45)
    g.glRasterPos2i(2, 17)
    g.glCallLists(3, E.GL_UNSIGNED_BYTE, bytes([1, 0, 1]))
    g.glDisable(E.GL_TEXTURE_2D)


def _textured_drawpixels(g):
    # the image's colour through the environment with the current coordinate (not the raster one),
    # whatever the last draw carried
    _texture(g, env=E.GL_MODULATE, min_filter=E.GL_LINEAR)
    img = _image(7, 9, seed=11)
    _textured_quad(g, 30, 30, 38, 38)
    g.glTexCoord2f(0.3, 0.6)
    g.glRasterPos2i(2, 2)
    g.glTexCoord2f(0.8, 0.2)  # after the raster position: copied at glDrawPixels' flush (FLUSH_STORED set)
    g.glDrawPixels(7, 9, E.GL_RGBA, E.GL_UNSIGNED_BYTE, img)
    g.glPixelZoom(1.5, 1.25)
    g.glRasterPos2f(12.4, 2.6)
    g.glDrawPixels(7, 9, E.GL_RGBA, E.GL_UNSIGNED_BYTE, img)
    g.glPixelZoom(1.0, 1.0)
    _plain_quad(g, 34, 2, 38, 6)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_DECAL)
    g.glRasterPos2i(26, 14)
    g.glClear(E.GL_DEPTH_BUFFER_BIT)
    g.glTexCoord2f(0.1, 0.1)  # after a flush that left FLUSH_STORED clear: not in the context yet
    g.glDrawPixels(7, 9, E.GL_RGBA, E.GL_UNSIGNED_BYTE, img)
    g.glDisable(E.GL_TEXTURE_2D)


def _textured_copypixels(g):
    # the draw path (zoom, blending) with texturing: as glDrawPixels; the blit path ignores it
    _texture(g, env=E.GL_MODULATE, min_filter=E.GL_LINEAR)
    _textured_quad(g, 24, 24, 38, 38)
    g.glTexCoord2f(0.55, 0.25)
    g.glRasterPos2i(2, 2)
    g.glCopyPixels(24, 24, 10, 10, E.GL_COLOR)  # blit: not textured
    g.glPixelZoom(1.5, 1.0)
    g.glRasterPos2i(14, 2)
    g.glCopyPixels(24, 24, 8, 8, E.GL_COLOR)
    g.glPixelZoom(1.0, 1.0)
    g.glEnable(E.GL_BLEND)
    g.glBlendFunc(E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)
    g.glRasterPos2i(2, 14)
    g.glCopyPixels(24, 24, 9, 9, E.GL_COLOR)
    g.glDisable(E.GL_BLEND)
    g.glDisable(E.GL_TEXTURE_2D)


def _textured_multitexture(g):
    # unit 1: a bitmap's varying coordinate (no output of the pass-through shader) and glDrawPixels'
    # reads (0, 0, 0, 0): NaN after the projection, GL_LINEAR gives NaN texels; a constant one is current
    _texture(g, 0, env=E.GL_MODULATE, min_filter=E.GL_LINEAR)
    _texture(g, 1, env=E.GL_ADD, min_filter=E.GL_NEAREST, seed=3)
    g.glActiveTexture(E.GL_TEXTURE1)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, E.GL_NEAREST)
    g.glActiveTexture(E.GL_TEXTURE0)
    _textured_quad(g, 28, 28, 38, 38, units=(0, 1))
    g.glMultiTexCoord2f(E.GL_TEXTURE1, 0.2, 0.7)
    g.glColor3f(0.5, 0.5, 1.0)
    g.glRasterPos2i(2, 2)
    g.glBitmap(8, 12, 0.0, 0.0, 10.0, 0.0, _GLYPH_A)
    g.glDrawPixels(7, 9, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _image(7, 9, seed=4))
    _textured_quad(g, 28, 16, 38, 26, units=(0,))  # unit 1 constant now
    g.glRasterPos2i(2, 16)
    g.glBitmap(8, 12, 0.0, 0.0, 10.0, 0.0, _GLYPH_F)
    g.glBitmap(8, 12, 0.0, 0.0, 10.0, 0.0, _GLYPH_A)
    g.glFlush()
    g.glActiveTexture(E.GL_TEXTURE1)
    g.glDisable(E.GL_TEXTURE_2D)
    g.glActiveTexture(E.GL_TEXTURE0)
    g.glDisable(E.GL_TEXTURE_2D)


def _textured_texgen_texmat(g):
    # texgen or a texture matrix on the unit makes its coordinate varying: the bitmap quad's own,
    # neither generated nor transformed; glDrawPixels reads the current one regardless
    _texture(g, env=E.GL_MODULATE, min_filter=E.GL_LINEAR_MIPMAP_LINEAR, mipmaps=True)
    _plain_quad(g, 34, 34, 38, 38)
    g.glTexCoord2f(0.3, 0.6)
    g.glTexGeni(E.GL_S, E.GL_TEXTURE_GEN_MODE, E.GL_OBJECT_LINEAR)
    g.glEnable(E.GL_TEXTURE_GEN_S)
    g.glRasterPos2i(2, 2)
    g.glBitmap(8, 12, 0.0, 0.0, 10.0, 0.0, _GLYPH_A)
    g.glDrawPixels(7, 9, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _image(7, 9, seed=5))
    g.glDisable(E.GL_TEXTURE_GEN_S)
    g.glMatrixMode(E.GL_TEXTURE)
    g.glTranslatef(0.25, 0.0, 0.0)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glRasterPos2i(2, 20)
    g.glBitmap(8, 12, 0.0, 0.0, 10.0, 0.0, _GLYPH_F)
    g.glBitmap(8, 12, 0.0, 0.0, 10.0, 0.0, _GLYPH_F)
    g.glFlush()
    g.glMatrixMode(E.GL_TEXTURE)
    g.glLoadIdentity()
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glDisable(E.GL_TEXTURE_2D)


def _color_sum(g):
    # GL_COLOR_SUM: a bitmap adds the current secondary colour (clamped) when the last draw's vertices
    # carried none, zero when they did; glDrawPixels and glCopyPixels add zero (every input varies)
    _texture(g, env=E.GL_MODULATE, min_filter=E.GL_LINEAR)
    g.glEnable(E.GL_COLOR_SUM)
    g.glSecondaryColor3f(0.3, -0.2, 0.6)
    g.glColor3f(0.4, 0.9, 0.2)
    g.glRasterPos2i(2, 2)
    g.glBitmap(8, 12, 0.0, 0.0, 10.0, 0.0, _GLYPH_A)
    g.glDrawPixels(7, 9, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _image(7, 9, seed=8))
    g.glBegin(E.GL_QUADS)
    for vx, vy in ((30, 30), (38, 30), (38, 38), (30, 38)):
        g.glSecondaryColor3f(0.0, 0.5, 0.0)
        g.glTexCoord2f(vx / 40.0, vy / 40.0)
        g.glVertex2f(vx, vy)
    g.glEnd()
    g.glRasterPos2i(2, 20)
    g.glBitmap(8, 12, 0.0, 0.0, 10.0, 0.0, _GLYPH_F)
    g.glPixelZoom(1.25, 1.0)
    g.glCopyPixels(30, 30, 8, 8, E.GL_COLOR)
    g.glPixelZoom(1.0, 1.0)
    g.glFlush()
    g.glDisable(E.GL_COLOR_SUM)
    g.glDisable(E.GL_TEXTURE_2D)


def _textured_targets(g):
    # a 1D texture on unit 0 (the quad's s / the current s) and a cube map on unit 1 ((0, 0, 0, 0): a NaN
    # direction for the bitmap and glDrawPixels alike)
    name = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_1D, name)
    g.glTexImage1D(E.GL_TEXTURE_1D, 0, E.GL_RGBA8, 16, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _image(16, 1, seed=9))
    g.glTexParameteri(E.GL_TEXTURE_1D, E.GL_TEXTURE_MIN_FILTER, E.GL_LINEAR)
    g.glEnable(E.GL_TEXTURE_1D)
    g.glActiveTexture(E.GL_TEXTURE1)
    cube = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_CUBE_MAP, cube)
    for face in range(6):
        img = np.full((4, 4, 4), 40 * face, np.uint8)
        img[..., 3] = 255
        g.glTexImage2D(E.GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, E.GL_RGBA8, 4, 4, 0, E.GL_RGBA,
                       E.GL_UNSIGNED_BYTE, img)
    g.glTexParameteri(E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_ADD)
    g.glEnable(E.GL_TEXTURE_CUBE_MAP)
    g.glActiveTexture(E.GL_TEXTURE0)
    _textured_quad(g, 30, 30, 38, 38)
    g.glMultiTexCoord3f(E.GL_TEXTURE1, 0.2, -0.7, 0.3)
    g.glColor3f(0.8, 0.6, 0.3)
    g.glRasterPos2i(3, 4)
    g.glBitmap(8, 12, 0.0, 0.0, 10.0, 0.0, _GLYPH_F)
    g.glBitmap(8, 12, 0.0, 0.0, 10.0, 0.0, _GLYPH_A)
    g.glFlush()
    _plain_quad(g, 30, 18, 38, 26)
    g.glTexCoord1f(0.4)
    g.glRasterPos2i(3, 20)
    g.glBitmap(8, 12, 0.0, 0.0, 10.0, 0.0, _GLYPH_A)
    g.glDrawPixels(7, 9, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _image(7, 9, seed=10))
    g.glFlush()
    g.glActiveTexture(E.GL_TEXTURE1)
    g.glDisable(E.GL_TEXTURE_CUBE_MAP)
    g.glActiveTexture(E.GL_TEXTURE0)
    g.glDisable(E.GL_TEXTURE_1D)


def cases() -> list:
    """Every scene, on a framebuffer object and on a y-inverted window."""
    bodies = [
        ("bitmap-basic", _bitmap_basic, False),
        ("bitmap-fractional-position", _bitmap_fractional, False),
        ("bitmap-move-only", _bitmap_move_only, False),
        ("bitmap-unpack-lsb-first", _bitmap_unpack, False),
        ("bitmap-clipped-window-edge", _bitmap_clipped_edges, False),
        ("bitmap-scissor", _bitmap_scissor, False),
        ("bitmap-alpha-test", _bitmap_alpha_test, False),
        ("bitmap-cache-state", _bitmap_cache_state, False),
        ("bitmap-cache-overlap-blend", _bitmap_cache_overlap, False),
        ("bitmap-display-lists", _bitmap_lists, False),
        ("bitmap-depth-test", _bitmap_depth, True),
        ("bitmap-stencil", _bitmap_stencil, False),
        ("rasterpos-outside-view-volume", _rasterpos_invalid, False),
        ("rasterpos-perspective-clipplane", _rasterpos_perspective, False),
        ("windowpos", _windowpos, False),
        ("drawpixels-formats", _drawpixels_formats, False),
        ("drawpixels-unpack", _drawpixels_unpack, False),
        ("drawpixels-zoom-fractional", _zoom(1.25, 1.5, [(1, 1), (12.4, 2.6), (25, 20.5)]), False),
        ("drawpixels-zoom-shrink", _zoom(0.7, 0.45, [(1, 1), (12.5, 2.5), (25, 20)]), False),
        ("drawpixels-zoom-negative", _zoom(-1.25, -1.75, [(12, 12), (39.6, 20.4), (30, 39)]), False),
        ("drawpixels-zoom-negative-x", _zoom(-2.0, 1.0, [(12, 2), (39, 20)]), False),
        ("drawpixels-zoom-huge", _zoom(37.3, 41.9, [(2, 3)]), False),
        ("drawpixels-depth-test", _drawpixels_depth_test, True),
        ("drawpixels-scale-bias", _drawpixels_scale_bias, False),
        ("drawpixels-clipped-edges-scissor", _drawpixels_edges, False),
        ("drawpixels-fog-alpha-mask", _drawpixels_fog_alpha, False),
        ("drawpixels-depth-component", _drawpixels_depth_image, True),
        ("drawpixels-stencil-index", _drawpixels_stencil_image, False),
        ("drawpixels-array-types", _drawpixels_array_types, False),
        ("drawpixels-packed-types", _drawpixels_packed_types, False),
        ("drawpixels-types-swap-zoom-transfer", _drawpixels_types_transfer, False),
        ("drawpixels-depth-stencil-types", _drawpixels_depth_stencil_types, True),
        ("copypixels-blit", _copypixels_blit, False),
        ("copypixels-draw-path", _copypixels_draw_path, False),
        ("copypixels-depth-stencil", _copypixels_depth_stencil, True),
        ("pixelrect-two-sided-stencil", _two_sided_stencil, False),
        ("pixelrect-fog", _fog, False),
        ("bitmap-big-uncached", _bitmap_big, False),
        ("bitmap-lit-raster-color", _lit_bitmaps, False),
        ("textured-bitmap-text-modulate", _textured_text(E.GL_MODULATE, False), False),
        ("textured-bitmap-text-replace-mipmaps", _textured_text(E.GL_REPLACE, True), False),
        ("textured-bitmap-cache", _textured_bitmap_cache, False),
        ("textured-bitmap-display-lists", _textured_bitmap_lists, False),
        ("textured-drawpixels", _textured_drawpixels, False),
        ("textured-copypixels", _textured_copypixels, False),
        ("textured-multitexture", _textured_multitexture, False),
        ("textured-texgen-texmat", _textured_texgen_texmat, False),
        ("textured-color-sum", _color_sum, False),
        ("textured-targets-1d-cube", _textured_targets, False),
    ]
    return [Case(name, body, window=w, depth=d) for w in (False, True) for name, body, d in bodies]


def main() -> int:
    """Print one line per case and the totals."""
    _, _, bad = run_table(cases(), run_case, lambda fig: fig.exact != fig.pixels or fig.errors[0] != fig.errors[1],
                          EXPECTED_FAILURES, show_errors=True)
    print(f"{len(bad)} unexpected inexact cases: {bad}")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
