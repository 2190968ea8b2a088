"""The buffers a draw writes and a read reads: the window's, or a framebuffer object's.

A :class:`Surfaces` holds what the pipeline touches: an RGBA8 colour
array (rows bottom to top, as GL addresses windows), the Z24 depth array
and the 8-bit stencil array, any of which may be absent (a framebuffer
object without that attachment). The context draws into
``ctx.draw_surfaces`` and reads from ``ctx.read_surfaces``; both are the
window's until glBindFramebuffer selects an object's
(``core/fbo_calls.py``): a :class:`~pygl_soft.core.fbo_objects.FramebufferSurfaces`,
whose arrays are working copies of the attached images, stored back by
:meth:`Surfaces.written`. A draw framebuffer without a colour buffer (draw
buffer GL_NONE) gets a scratch colour array whose content is discarded; a
missing depth or stencil buffer is None, and the pipeline's tests then pass
everything, as GL says.
"""
from __future__ import annotations

import numpy as np

__all__ = ["Surfaces", "window_surfaces"]


class Surfaces:
    """The colour, depth and stencil arrays of one framebuffer.

    Parameters
    ----------
    width, height : int
        The size every present array has.
    color : numpy.ndarray or None
        ``(height, width, 4)`` uint8, or None without a colour buffer.
    depth : numpy.ndarray or None
        ``(height, width)`` uint32 holding 24-bit depth values, or None. (A framebuffer
        object's depth attachment may hold another encoding: its ``depth_kind``,
        :data:`pygl_soft.pipeline.depthstore.DEPTH_KINDS`; the window's is always 'z24'.)
    stencil : numpy.ndarray or None
        ``(height, width)`` uint8, or None.
    flip_y : bool
        Mesa's ``FlipY``: a window-system framebuffer, drawn y-inverted
        (``Y_0_TOP``): the arrays' row 0 is the window's top row, the
        viewport and scissor are flipped, the front face and the fill
        convention's horizontal-edge rule inverted (st_atom_viewport.c,
        st_atom_scissor.c, st_atom_rasterizer.c). A framebuffer object is
        never flipped: row 0 is its bottom row.
    """

    flip_y = False

    def __init__(self, width: int, height: int, color=None, depth=None, stencil=None, flip_y: bool = False):
        self.width, self.height = int(width), int(height)
        self.color, self.depth, self.stencil = color, depth, stencil
        self.flip_y = bool(flip_y)

    def gl_rows(self, array):
        """``array`` (rows first) with its rows in GL's order, bottom to top (a view)."""
        return array[::-1] if self.flip_y else array

    def written(self) -> None:
        """Called after a draw or clear changed the arrays (an object's hook: store into attachments)."""


def window_surfaces(width: int, height: int, flip_y: bool = False) -> Surfaces:
    """The window's buffers: RGBA8 cleared to 0, depth to 1.0 (0xFFFFFF), stencil to 0."""
    return Surfaces(width, height,
                    color=np.zeros((height, width, 4), dtype=np.uint8),
                    depth=np.full((height, width), 0xFFFFFF, dtype=np.uint32),
                    stencil=np.zeros((height, width), dtype=np.uint8), flip_y=flip_y)
