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

__all__ = ["Setup", "setup_triangle", "coverage", "Setups", "setup_triangles", "triangle_groups"]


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


def _edge_bias(dcdx, dcdy, bottom_edge: bool):
    """The fill convention's +1 on edge constants: left edges, and horizontal top (or bottom) edges.

    ``bottom_edge``: llvmpipe's ``bottom_edge_rule``, set for a window-system
    framebuffer (Y_0_TOP, ``st_atom_rasterizer.c``); ``lp_setup_tri.c``.
    """
    horizontal = (dcdy < 0) if bottom_edge else (dcdy > 0)
    return ((dcdx < 0) | ((dcdx == 0) & horizontal)).astype(np.int64)


def setup_triangle(win: np.ndarray, idx, width: int, height: int, bottom_edge: bool = False):
    """Set up the triangle ``idx`` (three vertex indices) of window positions ``win`` (N, >=2).

    Returns a :class:`Setup`, or None when the triangle is culled (zero
    area, NaN positions, or no pixel box inside the framebuffer).
    ``bottom_edge``: the bottom-left fill convention of a y-inverted
    window (horizontal bottom edges own their pixels; the box's rows
    rounded with ``adj = 1``).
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
    c = c + _edge_bias(dcdx, dcdy, bottom_edge)
    adj = 1 if bottom_edge else 0
    x0, x1 = int(X.min()) >> 8, (int(X.max()) - 1) >> 8
    y0, y1 = (int(Y.min()) + adj) >> 8, (int(Y.max()) - 1 + adj) >> 8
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


# ----------------------------------------------------------------------------------------------
# The same setup and coverage for many triangles at once (pipeline/tribatch.py)

@dataclass
class Setups:
    """T triangles set up at once: :class:`Setup`'s fields as arrays, the culled ones removed."""

    index: np.ndarray     #: (T,) which of the triangles given each one is
    order: np.ndarray     #: (T, 3) vertex indices in setup order
    swapped: np.ndarray   #: (T,) bool: v0 and v1 swapped (the fixed-point area was negative)
    c: np.ndarray         #: (T, 3) int64
    dcdx: np.ndarray      #: (T, 3) int64
    dcdy: np.ndarray      #: (T, 3) int64
    bbox: np.ndarray      #: (T, 4) int64 (x0, y0, x1, y1), clipped to the framebuffer

    def take(self, sel) -> "Setups":
        """The triangles ``sel`` (an index array or a mask)."""
        return Setups(*(getattr(self, f)[sel] for f in self.__dataclass_fields__))


def setup_triangles(win: np.ndarray, tris: np.ndarray, width: int, height: int, bottom_edge: bool = False) -> Setups:
    """:func:`setup_triangle` for every row of ``tris`` ((T, 3) vertex indices); the culled ones are left out."""
    tris = np.asarray(tris, np.int64).reshape(-1, 3)
    xy = np.take(win[:, :2], tris, axis=0)                  # (T, 3, 2)
    X, Y = _snap(xy[..., 0]), _snap(xy[..., 1])
    ok = np.isfinite(xy).all(axis=(1, 2))
    area = (X[:, 0] - X[:, 1]) * (Y[:, 2] - Y[:, 0]) - (X[:, 2] - X[:, 0]) * (Y[:, 0] - Y[:, 1])
    ok &= area != 0
    swapped = area < 0
    order = tris.copy()
    order[swapped, 0], order[swapped, 1] = tris[swapped, 1], tris[swapped, 0]
    for A in (X, Y):
        A[swapped, 0], A[swapped, 1] = A[swapped, 1].copy(), A[swapped, 0].copy()
    nxt = [1, 2, 0]
    dcdx = Y - Y[:, nxt]
    dcdy = X - X[:, nxt]
    c = dcdx * X - dcdy * Y + _edge_bias(dcdx, dcdy, bottom_edge)
    lo = lambda A: np.minimum(np.minimum(A[:, 0], A[:, 1]), A[:, 2])  # noqa: E731
    hi = lambda A: np.maximum(np.maximum(A[:, 0], A[:, 1]), A[:, 2])  # noqa: E731
    x0 = np.maximum(lo(X) >> 8, 0)
    x1 = np.minimum((hi(X) - 1) >> 8, width - 1)
    adj = 1 if bottom_edge else 0
    y0 = np.maximum((lo(Y) + adj) >> 8, 0)
    y1 = np.minimum((hi(Y) - 1 + adj) >> 8, height - 1)
    ok &= (x1 >= x0) & (y1 >= y0)
    keep = np.nonzero(ok)[0]
    return Setups(keep, order[keep], swapped[keep], c[keep], dcdx[keep], dcdy[keep],
                  np.stack([x0, y0, x1, y1], axis=1)[keep])


#: pixel offsets of a 4x2 group's pixels, row by row
GROUP_DX = _DX = np.tile(np.arange(4, dtype=np.int64), 2)
GROUP_DY = _DY = np.repeat(np.arange(2, dtype=np.int64), 4)


def _box_patterns() -> np.ndarray:
    """(64,) uint64: the 8 coverage bytes of a group whose pixels are limited to columns xlo..xhi, rows ylo..yhi.

    Index ``((xlo * 4 + xhi) * 2 + ylo) * 2 + yhi``; a group's coverage is
    its (8,) bool array seen as one uint64, so masks combine with ``&``.
    """
    out = np.zeros((4, 4, 2, 2, 8), bool)
    for xlo in range(4):
        for xhi in range(4):
            for ylo in range(2):
                for yhi in range(2):
                    out[xlo, xhi, ylo, yhi] = (_DX >= xlo) & (_DX <= xhi) & (_DY >= ylo) & (_DY <= yhi)
    return out.reshape(64, 8).view(np.uint64)[:, 0].copy()


_BOX = _box_patterns()
_ALL = np.ones(8, bool).view(np.uint64)[0]  # every pixel of a group


def group_counts(box: np.ndarray) -> np.ndarray:
    """(T,) number of 4x2 groups (x a multiple of 4, even rows) of each inclusive pixel box (T, 4)."""
    return ((box[:, 2] >> 2) - (box[:, 0] >> 2) + 1) * ((box[:, 3] >> 1) - (box[:, 1] >> 1) + 1)


#: the boxes of triangles averaging at least TILE_FROM groups are first cut into tiles of TILE x TILE groups
TILE, TILE_FROM = 4, 64


def _cells(box: np.ndarray, w: int, h: int):
    """(tri, cx, cy): every cell of w x h groups (cell-aligned) meeting each triangle's box, triangle by triangle."""
    cx0, cy0 = (box[:, 0] >> 2) // w, (box[:, 1] >> 1) // h
    cw = (box[:, 2] >> 2) // w - cx0 + 1
    ch = (box[:, 3] >> 1) // h - cy0 + 1
    # the rows of cells of every triangle, then the cells of every row (no integer division)
    row_tri = np.repeat(np.arange(box.shape[0]), ch)
    row_y = cy0[row_tri] + np.arange(row_tri.size) - np.repeat(np.cumsum(ch) - ch, ch)
    per_row = cw[row_tri]
    tri = np.repeat(row_tri, per_row)
    cy = np.repeat(row_y, per_row)
    cx = np.arange(tri.size) - np.repeat(np.cumsum(per_row) - per_row - cx0[row_tri], per_row)
    return tri, cx, cy


def _judge(s: Setups, tri, px, py, dx, dy):
    """(full, empty, e0s, thresholds) of pixel blocks at (px, py) spanning offsets ``dx``, ``dy`` of each triangle.

    ``e0s[i]`` is edge i at each block's first pixel; ``thresholds[i]`` its (T,) steps ``(sx, sy)``: a pixel
    at offset (dx, dy) is inside edge i iff ``e0 > sx*dx - sy*dy``. The offsets must be every pair of a
    range of dx and one of dy. Full: inside every edge at every corner; empty: outside one edge at every
    corner (exact: the edges are linear, nothing wraps).
    """
    full = np.ones(tri.size, bool)
    empty = np.zeros(tri.size, bool)
    e0s, thresholds = [], []
    # the offsets span a box (every dx with every dy): the threshold's extremes are those of its two
    # linear terms, taken apart
    x0, x1, y0, y1 = int(dx.min()), int(dx.max()), int(dy.min()), int(dy.max())
    for i in range(3):
        sx, sy = s.dcdx[:, i] * 256, s.dcdy[:, i] * 256
        e0 = s.c[:, i][tri] - sx[tri] * px + sy[tri] * py
        ax0, ax1, ay0, ay1 = sx * x0, sx * x1, sy * y0, sy * y1
        kmax = np.maximum(ax0, ax1) - np.minimum(ay0, ay1)
        kmin = np.minimum(ax0, ax1) - np.maximum(ay0, ay1)
        full &= e0 > kmax[tri]
        empty |= e0 <= kmin[tri]
        e0s.append(e0)
        thresholds.append((sx, sy))
    return full, empty, e0s, thresholds


def triangle_groups(s: Setups, box: np.ndarray):
    """The 4x2 groups with coverage of every triangle of ``s``, in triangle order.

    ``box`` (T, 4) is the inclusive pixel box each triangle's coverage is
    limited to (its bounding box, cut by the scissor). Returns ``(tri, gx,
    gy, cov)``: the triangle (index into ``s``) and group position of each
    group holding a covered pixel, and its (G, 8) coverage, pixels row by
    row. The edge test is :func:`coverage`'s, ``e = e0 - sx*dx + sy*dy > 0``
    with ``e0`` the edge at a block's first pixel, written ``e0 > sx*dx -
    sy*dy``: the same test while nothing wraps, and nothing does, window
    positions being within the viewport bounds (|X|, |Y| < 2^23 fixed-point:
    edge values far below 2^63). Blocks are judged from their corners (the
    edges are linear): large triangles' tiles of :data:`TILE` x :data:`TILE`
    groups first, then the groups of the tiles an edge crosses, then pixel
    by pixel the groups an edge crosses; coverage is handled as 8 bytes in
    one uint64.
    """
    known = None
    if group_counts(box).mean() >= TILE_FROM:
        tri, tx, ty = _cells(box, TILE, TILE)
        px, py = tx * (4 * TILE), ty * (2 * TILE)
        b = box[tri]
        inside = (px >= b[:, 0]) & (px + 4 * TILE - 1 <= b[:, 2]) & (py >= b[:, 1]) & (py + 2 * TILE - 1 <= b[:, 3])
        corner_x = np.array([0, 4 * TILE - 1, 0, 4 * TILE - 1], np.int64)
        corner_y = np.array([0, 0, 2 * TILE - 1, 2 * TILE - 1], np.int64)
        full, empty, _, _ = _judge(s, tri, px, py, corner_x, corner_y)
        live = np.nonzero(~empty)[0]
        # each live tile's groups, those in the triangle's group range only
        tri = np.repeat(tri[live], TILE * TILE)
        j = np.tile(np.arange(TILE * TILE), live.size)
        gx = np.repeat(tx[live], TILE * TILE) * TILE + (j % TILE)
        gy = np.repeat(ty[live], TILE * TILE) * TILE + (j // TILE)
        known = np.repeat((full & inside)[live], TILE * TILE)
        b = box[tri]
        ok = (gx >= b[:, 0] >> 2) & (gx <= b[:, 2] >> 2) & (gy >= b[:, 1] >> 1) & (gy <= b[:, 3] >> 1)
        tri, gx, gy, known = tri[ok], gx[ok], gy[ok], known[ok]
    else:
        tri, gx, gy = _cells(box, 1, 1)
    bx, by = gx * 4, gy * 2
    if known is None:
        cov, todo, t = None, None, tri
    else:
        cov = np.zeros(tri.size, np.uint64)
        cov[known] = _ALL
        todo = np.nonzero(~known)[0]
        t, bx, by = tri[todo], bx[todo], by[todo]
    if t.size:
        # the box's columns and rows within the group (every group meets the box)
        xlo = np.maximum(box[:, 0][t] - bx, 0)
        xhi = np.minimum(box[:, 2][t] - bx, 3)
        ylo = np.maximum(box[:, 1][t] - by, 0)
        yhi = np.minimum(box[:, 3][t] - by, 1)
        boxm = _BOX[((xlo * 4 + xhi) * 2 + ylo) * 2 + yhi]
        full, empty, e0s, thresholds = _judge(s, t, bx, by, _DX, _DY)
        full &= boxm == _ALL
        c = np.zeros(t.size, np.uint64)
        c[full] = _ALL
        part = np.nonzero(~full & ~empty)[0]
        if part.size:
            tp = t[part]
            cp = boxm[part]
            for e0, (sx, sy) in zip(e0s, thresholds):
                k = sx[tp, None] * _DX - sy[tp, None] * _DY
                cp &= (e0[part][:, None] > k).view(np.uint64)[:, 0]
            c[part] = cp
        if cov is None:
            cov = c
        else:
            cov[todo] = c
    keep = np.nonzero(cov)[0]
    return tri[keep], gx[keep], gy[keep], cov[keep].view(bool).reshape(-1, 8)
