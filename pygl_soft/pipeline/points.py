"""Points as llvmpipe draws them: GL's legacy (non-sprite) rule (``lp_setup_point.c``, Mesa 22.3).

llvmpipe draws every point itself (``draw_wide_point_threshold`` 10000).
Without point sprites or multisampling (``legacy_points``):

* ``x0 = util_iround(256 * x)``, ``y0 = util_iround(256 * y)`` (window
  coordinates, no half-pixel offset; :func:`.lines.iround`);
* the size (``CLAMP(size, GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX)``, at most
  255) becomes a whole number of pixels:
  ``max(256, (util_iround(256*size) + 127) & ~255) >> 8`` (so 1.5 -> 1, 2.5 -> 2);
* width 1: the pixel ``(x0 >> 8, y0 >> 8)``; odd width w: the box from
  ``(x0 >> 8) - (w - 1)/2``; even: from ``((x0 + 128) >> 8) - w/2``, w pixels
  wide; every pixel of the box (clipped to the framebuffer) is drawn;
* every attribute is the vertex's (``constant_coef``; perspective inputs
  as ``a * (1/w)`` times ``fl(1 / (1/w))`` at the fragment); z is the vertex's.

A point whose vertex lies outside the view volume is dropped (the draw
module's ``clip_point``; no guard band on this path).
"""
from __future__ import annotations

import numpy as np

from .lines import iround
from .primshade import Prim, pixel_groups, shade

F32 = np.float32

__all__ = ["point_box", "draw_points"]


def point_box(x: float, y: float, size: float):
    """The inclusive pixel box (x0, y0, x1, y1) of a legacy point, before the framebuffer clip."""
    x0, y0 = iround(F32(256) * F32(x)), iround(F32(256) * F32(y))
    w = max(256, (iround(F32(256) * F32(size)) + 127) & ~255) >> 8
    if w == 1:
        bx, by = x0 >> 8, y0 >> 8
    elif w & 1:
        bx, by = (x0 >> 8) - (w - 1) // 2, (y0 >> 8) - (w - 1) // 2
    else:
        bx, by = ((x0 + 128) >> 8) - w // 2, ((y0 + 128) >> 8) - w // 2
    return bx, by, bx + w - 1, by + w - 1


def _constant(vals):
    vals = np.asarray(vals, F32)
    z = np.zeros(vals.shape[1], F32)
    return vals[0], z, z


def draw_points(ctx, win, colors, tc, units, flat, extras, masks, size: float, const=(None, {})):
    """Draw every vertex of ``win`` whose clip mask is 0 as a point of ``size``."""
    for i in np.flatnonzero(np.asarray(masks) == 0):
        p = win[i]
        if not np.isfinite(p[:2]).all():
            continue
        bx0, by0, bx1, by1 = point_box(p[0], p[1], size)
        bx0, by0 = max(bx0, 0), max(by0, 0)
        bx1, by1 = min(bx1, ctx.width - 1), min(by1, ctx.height - 1)
        if bx1 < bx0 or by1 < by0:
            continue
        xs, ys, cov = pixel_groups((bx0, by0, bx1, by1), lambda x, y: np.ones(np.shape(x), bool))
        shade(ctx, Prim((int(i),), int(i), _constant), xs, ys, cov, win, colors, tc, units, flat, extras, const)
