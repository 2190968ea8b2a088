"""Attribute planes and their evaluation, as llvmpipe's setup and fragment JIT compute them.

Setup (``lp_state_setup.c``: ``init_args``, ``calc_coef4``), float32, every
operation rounded, no fused multiply-add, with the vertices in setup order
(after the orientation swap):

    x0c = x0 - 0.5,  y0c = y0 - 0.5
    dx01 = x0 - x1, dy01 = y0 - y1, dx20 = x2 - x0, dy20 = y2 - y0
    ooa  = 1 / (dx01*dy20 - dy01*dx20)
    dadx = da01*fl(dy20*ooa) - da20*fl(dy01*ooa)
    dady = da20*fl(dx01*ooa) - da01*fl(dx20*ooa)
    a0   = a_0 - (dadx*x0c + dady*y0c)

with ``da01 = a_0 - a_1``, ``da20 = a_2 - a_0``. Perspective-corrected
inputs (texture coordinates, smooth colours: ``LP_INTERP_PERSPECTIVE``)
are first multiplied by each vertex's 1/w (``apply_perspective_corr``).

At framebuffer pixel (x, y) (integers; a0 is based at the origin):
``v = fma(dady, y, fma(dadx, x, a0))``; a perspective input is then
``v * fl(1 / w_plane)`` where ``w_plane`` is the 1/w plane evaluated the same
way (``lp_bld_interp.c``; a multiply by the reciprocal, not a divide).
"""
from __future__ import annotations

import numpy as np

from ..soft.linearf import fma_f32

F32 = np.float32

__all__ = ["plane_setup", "planes", "evaluate"]


def plane_setup(p: np.ndarray):
    """The per-triangle terms of the planes from the three setup-order positions ``p`` (3, >=2)."""
    p = np.asarray(p, F32)
    x0, y0 = p[0, 0], p[0, 1]
    with np.errstate(all="ignore"):
        x0c, y0c = F32(x0 - F32(0.5)), F32(y0 - F32(0.5))
        dx01, dy01 = F32(x0 - p[1, 0]), F32(y0 - p[1, 1])
        dx20, dy20 = F32(p[2, 0] - x0), F32(p[2, 1] - y0)
        ooa = F32(F32(1) / F32(F32(dx01 * dy20) - F32(dy01 * dx20)))
        return dict(x0c=x0c, y0c=y0c, dy20_ooa=F32(dy20 * ooa), dy01_ooa=F32(dy01 * ooa),
                    dx20_ooa=F32(dx20 * ooa), dx01_ooa=F32(dx01 * ooa))


def planes(terms: dict, a: np.ndarray):
    """(a0, dadx, dady), each (K,) float32, for attribute values ``a`` (3, K) at the vertices."""
    a = np.asarray(a, F32)
    with np.errstate(all="ignore"):
        da01 = (a[0] - a[1]).astype(F32)
        da20 = (a[2] - a[0]).astype(F32)
        dadx = ((da01 * terms["dy20_ooa"]).astype(F32) - (da20 * terms["dy01_ooa"]).astype(F32)).astype(F32)
        dady = ((da20 * terms["dx01_ooa"]).astype(F32) - (da01 * terms["dx20_ooa"]).astype(F32)).astype(F32)
        at0 = ((dadx * terms["x0c"]).astype(F32) + (dady * terms["y0c"]).astype(F32)).astype(F32)
        a0 = (a[0] - at0).astype(F32)
    return a0, dadx, dady


def evaluate(plane, xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
    """(N, K) float32 plane values at integer pixels ``xs``, ``ys`` ((N,) int arrays).

    ``fma(dady, y, fma(dadx, x, a0))`` per column, computed cheaply where the
    result cannot differ: the inner fma once per distinct x, and a column
    whose derivative is zero keeps its (nonzero) value, since
    ``fma(0, v, a) == a`` for ``a != 0`` (a zero ``a`` can change sign, so
    it takes the full path).
    """
    a0, dadx, dady = (np.asarray(v, F32) for v in plane)
    xs = np.asarray(xs, np.int64)
    ys = np.asarray(ys, np.int64)
    n, k = xs.shape[0], a0.shape[0]
    out = np.empty((n, k), F32)
    if n == 0:
        return out
    xmin = int(xs.min())
    xr = np.arange(xmin, int(xs.max()) + 1, dtype=F32)[:, None]
    xi = xs - xmin
    yf = ys.astype(F32)[:, None]
    for j in range(k):
        if dadx[j] == 0 and dady[j] == 0 and a0[j] != 0:
            out[:, j] = a0[j]
            continue
        inner_x = fma_f32(dadx[j], xr, a0[j])[:, 0]
        inner = inner_x[xi]
        if dady[j] == 0 and np.all(inner_x != 0):
            out[:, j] = inner
        else:
            out[:, j] = fma_f32(dady[j], yf[:, 0], inner)
    return out
