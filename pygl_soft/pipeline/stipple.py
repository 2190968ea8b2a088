"""Polygon stipple (GL_POLYGON_STIPPLE): the 32x32 pattern and the fragment mask it gives filled triangles.

State: ``ctx.ff.polygon_stipple``, 32 rows of a ``uint32`` each, as Mesa's
``ctx->PolygonStipple`` (``_mesa_unpack_polygon_stipple``, ``main/pack.c``:
row ``i`` is the unpacked bitmap's 4 bytes ``(b0 << 24) | (b1 << 16) |
(b2 << 8) | b3``, so bit 31 is column 0). Initially every bit is set.

llvmpipe applies the pattern in the fragment shader (the draw module's
``draw_pipe_pstipple.c`` stage binds a shader that samples a 32x32 texture
of the pattern at ``gl_FragCoord / 32`` with REPEAT / NEAREST and kills the
fragment where the bit is 0): a killed fragment writes no colour, depth or
stencil. The stage sits in the draw module's pipeline and only its
triangle function binds that shader, so points, lines and the edges and
vertices of GL_LINE / GL_POINT polygons are not stippled (measured) --
except in a draw that also fills a triangle: ``pstip_first_tri`` binds the
shader with the draw module's flushing suspended and it stays bound until
the draw ends, so every line and point of that draw, the ones emitted
before the first filled triangle included, is stippled too (measured:
glPolygonMode(GL_BACK, GL_LINE) with front and back triangles in either
order; :func:`points_lines_stippled`).

Window origin: gallium's y runs top-down and its stipple is indexed by
gallium rows (``row = y_gallium & 31``, column ``x & 31``). For a framebuffer
object (the default pygl_soft context, ``fresh_mesa``) st/mesa draws
unflipped and hands the pattern as it is; for a y-inverted window-system
framebuffer ``st_atom_stipple.c`` hands it inverted with the framebuffer
height (``dest[i] = src[(H - 1 - i) & 31]``): both read row ``y & 31`` of the
GL window y. But the hand-over (:func:`hand_over`, at the first draw after
the pattern changed) compares only the pattern, not the framebuffer: a
pattern handed over while one framebuffer was bound stays as it was handed
when another (flipped or not, of another height) is bound (measured:
conformance/scenes_stipple.py ``stale_after_fbo@window``, 49% of the pixels
differ from the GL-correct rows).
"""
from __future__ import annotations

import numpy as np

__all__ = ["GL_POLYGON_STIPPLE", "pattern", "set_pattern", "enabled", "hand_over", "bit_table", "mask",
           "mask_groups", "points_lines_stippled"]

GL_POLYGON_STIPPLE = 0x0B42

_FULL = np.full(32, 0xFFFFFFFF, np.uint32)


def pattern(ctx) -> np.ndarray:
    """The stipple pattern: (32,) uint32, row 0 first, bit 31 = column 0 (a view; do not modify)."""
    p = getattr(ctx.ff, "polygon_stipple", None)
    return _FULL if p is None else p


def set_pattern(ctx, rows) -> None:
    """Store ``rows`` ((32,) uint32) as the pattern (gallium gets it at the next draw: :func:`hand_over`)."""
    ctx.ff.polygon_stipple = np.array(rows, np.uint32).reshape(32)
    ctx.ff.polygon_stipple_version = getattr(ctx.ff, "polygon_stipple_version", 0) + 1


def enabled(ctx) -> bool:
    """Whether GL_POLYGON_STIPPLE is on (a filled triangle is then masked)."""
    return GL_POLYGON_STIPPLE in ctx.ff.enables


def hand_over(ctx) -> None:
    """``st_update_polygon_stipple`` at a draw's state validation (pipeline/draw.py ``render``).

    When the pattern differs from the one handed over last, gallium gets it
    for the framebuffer drawn now: as it is, or inverted with the height of a
    y-inverted one. Otherwise nothing changes, whatever framebuffer is bound.
    """
    ff = ctx.ff
    ff.polygon_stipple_handed = getattr(ff, "polygon_stipple_version", 0)
    src = pattern(ctx)
    last = getattr(ff, "polygon_stipple_src", None)
    if last is not None and np.array_equal(last, src):
        return
    surfaces = ctx.draw_surfaces
    if surfaces.flip_y:
        rows = src[(int(surfaces.height) - 1 - np.arange(32)) & 31]  # invert_stipple
    else:
        rows = src
    ff.polygon_stipple_src = src.copy()
    ff.polygon_stipple_table = _table(rows)


def _table(rows: np.ndarray) -> np.ndarray:
    rows = np.asarray(rows, np.uint32)
    shifts = np.arange(31, -1, -1, dtype=np.uint32)
    return ((rows[:, None] >> shifts[None, :]) & np.uint32(1)).astype(bool)


def bit_table(ctx) -> np.ndarray:
    """(32, 32) bool of the GL pattern: ``[row, column]`` set where it keeps the fragment."""
    return _table(pattern(ctx))


def gallium_table(ctx) -> np.ndarray:
    """(32, 32) bool: the pattern as gallium has it, indexed by gallium row and column."""
    table = getattr(ctx.ff, "polygon_stipple_table", None)
    if table is None:  # nothing handed over yet: the initial all-ones pattern (the same either way)
        hand_over(ctx)
        table = ctx.ff.polygon_stipple_table
    return table


def mask(ctx, xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
    """Whether the pattern keeps the fragments at framebuffer pixels ``(xs, ys)`` (gallium rows; bool)."""
    table = gallium_table(ctx)
    return table[np.asarray(ys, np.int64) & 31, np.asarray(xs, np.int64) & 31]


def mask_groups(ctx, gx: np.ndarray, gy: np.ndarray, cov: np.ndarray) -> np.ndarray:
    """``cov`` ((G, 8): the 4x2 groups ``(gx, gy)``, rows of 4) with the stipple-killed pixels cleared."""
    dx = np.tile(np.arange(4), 2)
    dy = np.repeat(np.arange(2), 4)
    xs = np.asarray(gx, np.int64)[:, None] * 4 + dx[None, :]
    ys = np.asarray(gy, np.int64)[:, None] * 2 + dy[None, :]
    return cov & mask(ctx, xs, ys)


class points_lines_stippled:
    """Context manager: while active (``on`` and GL_POLYGON_STIPPLE), points and lines are stippled.

    :mod:`.polymode` wraps a draw's primitives in it when the draw fills a
    triangle; :func:`.primshade.shade` reads ``ctx.ff.stipple_points_lines``.
    """

    def __init__(self, ctx, on: bool):
        self.ctx = ctx
        self.on = bool(on) and enabled(ctx)

    def __enter__(self):
        self.saved = getattr(self.ctx.ff, "stipple_points_lines", False)
        self.ctx.ff.stipple_points_lines = self.on
        return self

    def __exit__(self, *exc):
        self.ctx.ff.stipple_points_lines = self.saved
        return False
