"""Where a headless GLUT window's pixels live: pygl_soft, or Mesa through an EGL pbuffer.

A backend creates the window's GL context and reads a frame back. Both
give the frame as RGBA8 rows bottom to top, read from the window itself
(not from whatever framebuffer object or read buffer the program left
bound) and without touching the program's GL state.
"""
from __future__ import annotations

import ctypes

import numpy as np


class SoftBackend:
    """The window is a pygl_soft context (:func:`pygl_soft.create_context`)."""

    name = "pygl_soft"

    def __init__(self):
        self.ctx = None
        from .. import GL

        #: the GL module GLUT's own drawing calls go through (shapes, fonts, default reshape)
        self.gl = GL

    def create_window(self, width: int, height: int, double_buffered: bool) -> None:
        import pygl_soft

        # a real window: Mesa draws window-system framebuffers y-inverted (Y_0_TOP)
        self.ctx = pygl_soft.create_context(width, height, flip_y=True)

    def make_current(self) -> None:
        import pygl_soft

        pygl_soft.make_current(self.ctx)

    def _flush(self) -> None:
        from ..core.immediate_calls import flush_vertices

        flush_vertices(self.ctx)  # primitives glEnd held back are part of the frame
        from ..pipeline.pixelrect import flush_bitmap_cache

        flush_bitmap_cache(self.ctx)  # and batched glBitmap calls (st_manager.c: the swap flushes them)

    def resize_window(self, width: int, height: int) -> None:
        """The window system resized the window: new buffers, zeroed, the same context (Context.resize_window)."""
        self._flush()  # what is batched belongs to the old buffers (eglMakeCurrent flushes)
        self.ctx.resize_window(width, height)

    def read_frame(self) -> np.ndarray:
        """The window's colour buffer, (height, width, 4) uint8, rows bottom to top."""
        self._flush()
        window = self.ctx.window
        return window.gl_rows(window.color).copy()  # the window is y-inverted as Mesa's is


class MesaBackend:
    """The window is an EGL pbuffer on Mesa's llvmpipe; GL calls go through real PyOpenGL."""

    name = "mesa"

    def __init__(self):
        self.egl = None
        self.size = (0, 0)
        import OpenGL.GL as gl

        self.gl = gl

    def create_window(self, width: int, height: int, double_buffered: bool) -> None:
        from ..reference.egl import EGLContext

        self.egl = EGLContext(width, height)
        self.size = (width, height)

    def make_current(self) -> None:
        self.egl.make_current()

    def resize_window(self, width: int, height: int) -> None:
        """The window system resized the window: a new pbuffer of that size, current with the same context.

        A resized X window keeps its framebuffer's draw and read buffers; a new
        pbuffer does not always (:meth:`pygl_soft.reference.egl.EGLContext.resize`),
        so the window's are read before and set again after, with the
        program's framebuffer bindings left as they were. The new pbuffer's
        contents are undefined (measured: zero in a fresh process, leftovers of
        freed memory later), so it is cleared to zero -- colour, depth and
        stencil -- as pygl_soft's new window buffers are
        (:meth:`pygl_soft.core.context.Context.resize_window`).
        """
        gl = self.gl
        saved_draw = int(gl.glGetIntegerv(gl.GL_DRAW_FRAMEBUFFER_BINDING))
        saved_read = int(gl.glGetIntegerv(gl.GL_READ_FRAMEBUFFER_BINDING))
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
        draw_buffer = int(gl.glGetIntegerv(gl.GL_DRAW_BUFFER))
        read_buffer = int(gl.glGetIntegerv(gl.GL_READ_BUFFER))
        self.egl.resize(width, height)
        self.size = (width, height)
        _clear_to_zero(gl)
        gl.glDrawBuffer(draw_buffer)
        gl.glReadBuffer(read_buffer)
        gl.glBindFramebuffer(gl.GL_DRAW_FRAMEBUFFER, saved_draw)
        gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, saved_read)

    def read_frame(self) -> np.ndarray:
        """glReadPixels of the window's back buffer, with the program's state saved and restored."""
        gl = self.gl
        w, h = self.size
        gl.glFinish()
        saved_fb = int(gl.glGetIntegerv(gl.GL_READ_FRAMEBUFFER_BINDING))
        saved_pbo = int(gl.glGetIntegerv(gl.GL_PIXEL_PACK_BUFFER_BINDING))
        pnames = (gl.GL_PACK_ALIGNMENT, gl.GL_PACK_ROW_LENGTH, gl.GL_PACK_SKIP_PIXELS, gl.GL_PACK_SKIP_ROWS,
                  gl.GL_PACK_SWAP_BYTES, gl.GL_PACK_LSB_FIRST)
        saved_pack = [int(gl.glGetIntegerv(p)) for p in pnames]
        gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, 0)
        saved_rb = int(gl.glGetIntegerv(gl.GL_READ_BUFFER))
        gl.glReadBuffer(gl.GL_BACK)
        gl.glBindBuffer(gl.GL_PIXEL_PACK_BUFFER, 0)
        for p, v in zip(pnames, (1, 0, 0, 0, 0, 0)):
            gl.glPixelStorei(p, v)
        out = np.zeros((h, w, 4), np.uint8)
        from OpenGL.raw.GL.VERSION.GL_1_0 import glReadPixels as raw_read

        raw_read(0, 0, w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, out.ctypes.data_as(ctypes.c_void_p))
        for p, v in zip(pnames, saved_pack):
            gl.glPixelStorei(p, v)
        gl.glReadBuffer(saved_rb)
        gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, saved_fb)
        gl.glBindBuffer(gl.GL_PIXEL_PACK_BUFFER, saved_pbo)
        return out


def _clear_to_zero(gl) -> None:
    """Clear the bound window's colour, depth and stencil to 0, every state the clear reads restored after.

    The window (framebuffer 0) must be bound; its draw buffer is left GL_BACK
    (the caller sets the program's again).
    """
    color = [float(v) for v in gl.glGetFloatv(gl.GL_COLOR_CLEAR_VALUE)]
    depth = float(gl.glGetDoublev(gl.GL_DEPTH_CLEAR_VALUE))
    stencil = int(gl.glGetIntegerv(gl.GL_STENCIL_CLEAR_VALUE))
    color_mask = [bool(v) for v in gl.glGetBooleani_v(gl.GL_COLOR_WRITEMASK, 0)]
    depth_mask = bool(gl.glGetBooleanv(gl.GL_DEPTH_WRITEMASK))
    front_mask = int(gl.glGetIntegerv(gl.GL_STENCIL_WRITEMASK))
    back_mask = int(gl.glGetIntegerv(gl.GL_STENCIL_BACK_WRITEMASK))
    enables = {cap: bool(gl.glIsEnabled(cap)) for cap in (gl.GL_SCISSOR_TEST, gl.GL_RASTERIZER_DISCARD)}
    for cap in enables:
        gl.glDisable(cap)
    gl.glDrawBuffer(gl.GL_BACK)
    gl.glColorMaski(0, True, True, True, True)
    gl.glDepthMask(True)
    gl.glStencilMask(0xFF)
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glClearDepth(0.0)
    gl.glClearStencil(0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glClearColor(*color)
    gl.glClearDepth(depth)
    gl.glClearStencil(stencil)
    gl.glColorMaski(0, *color_mask)
    gl.glDepthMask(depth_mask)
    gl.glStencilMaskSeparate(gl.GL_FRONT, front_mask)
    gl.glStencilMaskSeparate(gl.GL_BACK, back_mask)
    for cap, on in enables.items():
        if on:
            gl.glEnable(cap)
