"""Primitive assembly: which vertices form each triangle, in llvmpipe's order.

The vertex order matters for the pixels: it decides which vertex is ``v0``
of the attribute planes (rounding) and which one is the provoking vertex.
Follows ``lp_setup_draw_arrays`` (``llvmpipe/lp_setup_vbuf.c``, Mesa 22.3)
for the last-vertex convention (GL's default), the path taken when the
draw module does not need its pipeline (no clipping, no unfilled or
stippled polygons):

* TRIANGLES: (0, 1, 2), (3, 4, 5), ...
* TRIANGLE_STRIP: triangle i is (i + (i&1) - 2, i - (i&1) - 1, i), i >= 2
* TRIANGLE_FAN: (0, i - 1, i)
* QUADS, smooth: (0, 1, 2) and (0, 2, 3) (the ``rect`` path); with a flat
  (constant) input: (0, 1, 3) and (1, 2, 3)
* QUAD_STRIP: (i - 3, i - 2, i) and (i - 1, i - 3, i) for odd i >= 3
* POLYGON: (i - 1, i, 0)
"""
from __future__ import annotations

import numpy as np

__all__ = ["triangle_indices", "TRIANGLE_MODES"]

GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN = 0x4, 0x5, 0x6
GL_QUADS, GL_QUAD_STRIP, GL_POLYGON = 0x7, 0x8, 0x9
TRIANGLE_MODES = (GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON)


def triangle_indices(mode: int, n: int, flat: bool = False) -> np.ndarray:
    """(T, 3) int64 vertex indices of the triangles ``mode`` makes of ``n`` vertices."""
    if mode == GL_TRIANGLES:
        t = np.arange(n - n % 3).reshape(-1, 3)
    elif mode == GL_TRIANGLE_STRIP:
        i = np.arange(2, n)
        t = np.stack([i + (i & 1) - 2, i - (i & 1) - 1, i], axis=1)
    elif mode in (GL_TRIANGLE_FAN,):
        i = np.arange(2, n)
        t = np.stack([np.zeros_like(i), i - 1, i], axis=1)
    elif mode == GL_POLYGON:
        i = np.arange(2, n)
        t = np.stack([i - 1, i, np.zeros_like(i)], axis=1)
    elif mode == GL_QUADS:
        b = np.arange(0, n - 3, 4)
        if flat:
            pairs = [np.stack([b, b + 1, b + 3], 1), np.stack([b + 1, b + 2, b + 3], 1)]
        else:
            pairs = [np.stack([b, b + 1, b + 2], 1), np.stack([b, b + 2, b + 3], 1)]
        t = np.stack(pairs, axis=1).reshape(-1, 3)
    elif mode == GL_QUAD_STRIP:
        i = np.arange(3, n, 2)
        t = np.stack([np.stack([i - 3, i - 2, i], 1), np.stack([i - 1, i - 3, i], 1)], axis=1).reshape(-1, 3)
    else:
        raise ValueError(f"not a triangle mode: 0x{mode:X} (points and lines: pipeline/points.py, lines.py)")
    return np.asarray(t, np.int64).reshape(-1, 3)
