"""llvmpipe's triangle setup and coverage (``lp_setup_tri.c``, ``lp_rast_tri.c``, Mesa 22.3).

For one triangle with float window positions (x, y):

* snap: ``X = round_half_even(fl(x - 0.5) * 256)`` (``calc_fixed_position``,
  ``_mm_cvtps_epi32``; 8 subpixel bits, pixel centres at integers);
* orientation from ``area = dx01*dy20 - dx20*dy01`` in 64-bit integers; a
  zero area is culled; a negative one swaps v0 and v1 (last-vertex
  convention, ``rotate_fixed_position_01``) for the edges *and* the
  attributes;
* edges i -> i+1: ``dcdx = Y_i - Y_{i+1}``, ``dcdy = X_i - X_{i+1}``,
  ``c = dcdx*X_i - dcdy*Y_i``, plus 1 when ``dcdx < 0`` or (``dcdx == 0``
  and ``dcdy > 0``): ``bottom_edge_rule`` is 0 for a framebuffer object
  (Y_0_BOTTOM, ``st_atom_rasterizer.c``);
* pixel (px, py) (framebuffer column and row, row 0 at the bottom for an
  FBO) is covered iff ``c - 256*dcdx*px + 256*dcdy*py > 0`` on all three
  edges (the shared notes: bit-exact on hundreds of thousands of
  triangles);
* bounding box ``[min X >> 8, (max X - 1) >> 8]``, the same for Y.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

F32 = np.float32

__all__ = ["Setup", "setup_triangle", "coverage"]


@dataclass
class Setup:
    """A triangle ready to rasterise: its vertex order after the swap, edges and box."""

    order: tuple          #: the three vertex indices in setup order (after a swap)
    c: np.ndarray         #: (3,) int64 edge constants
    dcdx: np.ndarray      #: (3,) int64
    dcdy: np.ndarray      #: (3,) int64
    bbox: tuple           #: (x0, y0, x1, y1) inclusive pixel box, clipped to the framebuffer


def _snap(v: np.ndarray) -> np.ndarray:
    with np.errstate(invalid="ignore", over="ignore"):
        s = ((np.asarray(v, F32) - F32(0.5)).astype(F32) * F32(256)).astype(F32)
        r = np.rint(s)
        ok = np.abs(r) < F32(2.0 ** 31)
        return np.where(ok, np.where(ok, r, 0).astype(np.int64), -(2 ** 31))


def setup_triangle(win: np.ndarray, idx, width: int, height: int):
    """Set up the triangle ``idx`` (three vertex indices) of window positions ``win`` (N, >=2).

    Returns a :class:`Setup`, or None when the triangle is culled (zero
    area, NaN positions, or no pixel box inside the framebuffer).
    """
    i0, i1, i2 = (int(i) for i in idx)
    X = _snap(win[[i0, i1, i2], 0])
    Y = _snap(win[[i0, i1, i2], 1])
    if not (np.isfinite(win[[i0, i1, i2], :2]).all()):
        return None
    dx01, dy01 = X[0] - X[1], Y[0] - Y[1]
    dx20, dy20 = X[2] - X[0], Y[2] - Y[0]
    area = dx01 * dy20 - dx20 * dy01
    if area == 0:
        return None
    order = (i0, i1, i2)
    if area < 0:
        order = (i1, i0, i2)
        X = X[[1, 0, 2]]
        Y = Y[[1, 0, 2]]
    nxt = [1, 2, 0]
    dcdx = Y - Y[nxt]
    dcdy = X - X[nxt]
    c = dcdx * X - dcdy * Y
    c = c + ((dcdx < 0) | ((dcdx == 0) & (dcdy > 0))).astype(np.int64)
    x0, x1 = int(X.min()) >> 8, (int(X.max()) - 1) >> 8
    y0, y1 = int(Y.min()) >> 8, (int(Y.max()) - 1) >> 8
    x0, y0 = max(x0, 0), max(y0, 0)
    x1, y1 = min(x1, width - 1), min(y1, height - 1)
    if x1 < x0 or y1 < y0:
        return None
    return Setup(order, c, dcdx, dcdy, (x0, y0, x1, y1))


def coverage(s: Setup, xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
    """Boolean mask of the pixels (xs, ys) (broadcastable int arrays) the triangle covers."""
    xs = np.asarray(xs, np.int64)
    ys = np.asarray(ys, np.int64)
    inside = None
    for i in range(3):
        e = s.c[i] - (s.dcdx[i] * 256) * xs + (s.dcdy[i] * 256) * ys
        inside = (e > 0) if inside is None else inside & (e > 0)
    return inside
