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

Many triangles at once (:func:`triangle_groups`, pipeline/tribatch.py): the
covered columns of each pixel row are an interval whose ends are the edges'
``ceil(R / |256*dcdx|)``, exact in float64 (:func:`_span_params`); a 4x2
group's coverage comes from its two rows' intervals through byte tables.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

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
    limited to (its bounding box, cut by the scissor; never empty). Returns
    ``(tri, gx, gy, cov)`` (int64, int64, int64, (G, 8) bool): the triangle
    (index into ``s``) and group position of each group holding a covered
    pixel, and its coverage, pixels row by row; :func:`coverage`'s pixels,
    exactly. The groups come triangle by triangle; within a triangle, row
    by row (``gy`` then ``gx`` ascending), or where the triangles average at
    least :data:`TILE_FROM` groups of their boxes, tile by tile (tiles of
    :data:`TILE` x :data:`TILE` groups, aligned, in rows; a tile's groups in
    rows). pipeline/tribatch.py relies on the triangle order only (measured:
    every benchmark frame, and the tribatch and quads tests against Mesa,
    unchanged with each triangle's groups reversed).

    Each pixel row's covered columns are an interval (:func:`_row_spans`,
    exact); a group's coverage is its two rows' intervals seen through
    byte tables (:func:`_span_masks`), and a tile whose groups are all
    inside both rows' intervals is full without a test. Setups outside the
    domain where that arithmetic is exact (:func:`_span_params`) take the
    block edge tests of :func:`_groups_by_edges` (the same results).
    """
    t = box.shape[0]
    if t == 0:
        e = np.zeros(0, np.int64)
        return e, e.copy(), e.copy(), np.zeros((0, 8), bool)
    k = _span_params(s, box)
    if k is None:
        return _groups_by_edges(s, box)
    tiled = group_counts(box).mean() >= TILE_FROM
    rows = _group_rows(k, box, tiled)
    return _tile_groups(*rows) if tiled else _row_groups(*rows)


def _group_rows(k: np.ndarray, box: np.ndarray, tiled: bool):
    """The group rows of every triangle's box and both their pixel rows' covered columns.

    Returns ``(row_tri, row_gy, spans, gl, gr, off)``: each group row's
    triangle (int32) and gy (int64), in triangle order, gy ascending (with
    ``tiled``, whole tile rows: the group rows past the box have no pixel);
    ``spans`` ``(lo0, hi0, lo1, hi1)`` (int32, plus ``off``): the columns
    ``lo .. hi`` of rows 0 and 1 that are covered (none where ``lo > hi``);
    ``gl .. gr`` the groups holding any of them (a row without pixels may
    add a few candidates whose coverage is 0).
    """
    t = box.shape[0]
    gy0, gy1 = box[:, 1] >> 1, box[:, 3] >> 1
    if tiled:
        gy0, gy1 = gy0 & ~(TILE - 1), gy1 | (TILE - 1)
    nr = gy1 - gy0 + 1
    ngr = int(nr.sum())
    row_tri = np.repeat(np.arange(t, dtype=np.int32), nr)
    first = np.cumsum(nr) - nr
    row_gy = np.repeat(gy0 - first, nr) + np.arange(ngr)
    w = int(box[:, 2].max()) + 1
    spans = _row_spans(k, row_tri, row_gy * 2.0, float(w))
    # the pixel rows past the box's rows: no pixel (columns w + 1 .. -2)
    if tiled:
        py = row_gy * 2
        for j, (lm, he) in enumerate(spans):
            out = np.flatnonzero((py + j < np.take(box[:, 1], row_tri)) | (py + j > np.take(box[:, 3], row_tri)))
            lm[out], he[out] = -w, -1.0
    else:  # only a box's first row (odd y0) or last row (even y1)
        odd = first[(box[:, 1] & 1) == 1]
        spans[0][0][odd], spans[0][1][odd] = -w, -1.0
        even = (first + nr - 1)[(box[:, 3] & 1) == 0]
        spans[1][0][even], spans[1][1][even] = -w, -1.0
    # int32 columns plus `off`, the byte tables' index (a tile's slots reach 12 columns past its last group)
    off = w + 16
    (lm0, he0), (lm1, he1) = spans
    lo0, lo1 = (np.subtract(off + 1, lm, out=lm).astype(np.int32) for lm in (lm0, lm1))
    hi0, hi1 = (np.add(he, off - 1, out=he).astype(np.int32) for he in (he0, he1))
    gl = (np.minimum(lo0, lo1) - off) >> 2
    gr = (np.maximum(hi0, hi1) - off) >> 2
    return row_tri, row_gy, (lo0, hi0, lo1, hi1), gl, gr, off


def _row_groups(row_tri, row_gy, spans, gl, gr, off):
    """:func:`triangle_groups`' arrays, row by row: each group row's candidates ``gl .. gr``, the empty ones dropped."""
    cnt = np.maximum(gr - gl + 1, 0)
    grp = np.repeat(np.arange(row_tri.size, dtype=np.int32), cnt)
    gx = np.arange(grp.size, dtype=np.int32) - np.repeat((np.cumsum(cnt) - cnt).astype(np.int32) - gl, cnt)
    cov = _group_cover(_span_masks(off), spans, grp, gx << 2)
    keep = np.flatnonzero(cov)
    rk = np.take(grp, keep)
    return (np.take(row_tri.astype(np.int64), rk), np.take(gx, keep).astype(np.int64), np.take(row_gy, rk),
            np.take(cov, keep).view(bool).reshape(-1, 8))


def _tile_groups(row_tri, row_gy, spans, gl, gr, off):
    """:func:`triangle_groups`' arrays, tile by tile (the shifts by 2 and 4 are TILE = 4's).

    Per tile row (TILE group rows), the tiles of its candidates' columns;
    a tile is full where every group of it is inside both its rows' spans
    (the groups ``(lo + 3) >> 2 .. ((hi + 1) >> 2) - 1`` of each row), and
    only the others' groups are looked up.
    """
    ntr = row_tri.size // TILE
    q4 = lambda a: a.reshape(ntr, TILE)  # noqa: E731
    lo0, hi0, lo1, hi1 = spans
    tl = q4(gl).min(axis=1) >> 2
    tr = q4(gr).max(axis=1) >> 2
    fl = (q4(np.maximum(lo0, lo1)).max(axis=1) - off + 3) >> 2
    fr = ((q4(np.minimum(hi0, hi1)).min(axis=1) - off + 1) >> 2) - 1
    ftl, ftr = (fl + TILE - 1) >> 2, (fr - TILE + 1) >> 2
    cnt = np.maximum(tr - tl + 1, 0)
    tile_tr = np.repeat(np.arange(ntr, dtype=np.int32), cnt)
    tx = np.arange(tile_tr.size, dtype=np.int32) - np.repeat((np.cumsum(cnt) - cnt).astype(np.int32) - tl, cnt)
    part = np.flatnonzero((tx < np.take(ftl, tile_tr)) | (tx > np.take(ftr, tile_tr)))
    slots = np.full((tx.size, TILE * TILE), _ALL, np.uint64)   # each tile's groups, in rows
    if part.size:
        grp = (np.take(tile_tr, part) * TILE)[:, None] + _SLOT_ROW
        g4 = (np.take(tx, part) * (4 * TILE))[:, None] + _SLOT_X4
        slots[part] = _group_cover(_span_masks(off), spans, grp, g4)
    keep = np.flatnonzero(slots)
    gx = np.take(tx.astype(np.int64) * TILE, keep >> 4) + (keep & 3)
    # the groups of each tile row, and of each triangle, are runs: their gy and tri by runs
    start = (np.cumsum(cnt) - cnt) * (TILE * TILE)           # each tile row's first slot
    runs = np.diff(np.searchsorted(keep, start), append=keep.size)
    gy = np.repeat(row_gy[::TILE], runs) + ((keep >> 2) & 3)
    tri = _runs_of(row_tri[::TILE], runs)
    return tri, gx, gy, np.take(slots.reshape(-1), keep).view(bool).reshape(-1, 8)


def _runs_of(owner: np.ndarray, runs: np.ndarray) -> np.ndarray:
    """(int64) ``owner`` (ascending triangle indices from 0, each present) repeated ``runs`` times."""
    t = int(owner[-1]) + 1
    per = np.add.reduceat(runs, np.searchsorted(owner, np.arange(t)))
    return np.repeat(np.arange(t, dtype=np.int64), per)


#: the slots of a tile's groups: their group row in the tile, and 4 x their column
_SLOT_ROW = np.repeat(np.arange(TILE, dtype=np.int32), TILE)
_SLOT_X4 = np.tile(np.arange(TILE, dtype=np.int32) * 4, TILE)

#: below this bound every value of the span arithmetic is an integer exactly held by a float64
_EXACT = 2 ** 51


def _span_params(s: Setups, box: np.ndarray):
    """(13, T) float64 per-triangle parameters of :func:`_row_spans`, or None outside its exact domain.

    Pixel (px, py) is inside edge i iff ``sx*px < R`` with ``sx = 256*dcdx``,
    ``R = c + 256*dcdy*py`` (:func:`coverage`'s test rearranged; integers).
    With ``a = |sx|``, that is ``px <= ceil(R/a) - 1`` where ``sx > 0`` and
    ``px >= 1 - ceil(R/a)`` where ``sx < 0``. The edges are taken in roles:
    P with the greatest ``dcdx`` (> 0), N with the least (< 0): every
    triangle with a nonzero area has both; X, the third, bounds either side
    (a horizontal X, ``sx = 0``: ``a = 2^-30``, so that ``ceil(R/a) - 1``
    is at least 2^30 - 1 where ``R >= 1`` and -1 where ``R <= 0``).
    Rows: per role ``c``, ``256*dcdy``, ``a``; then X's additions to the
    upper (0 or inf) and lower (inf or 0) bound, ``x1 + 1``, ``1 - x0``.

    Exactness: ``R`` is computed in float64 from exactly held integers, and
    is exact while ``|c|``, ``|256*dcdy*py|`` and their sum stay below 2^53;
    ``ceil(fl(R/a)) == ceil(R/a)`` whenever ``|R| < 2^53``: the rounding
    error of the quotient is at most ``|R/a| * 2^-53 < 1/a``, below its
    distance to any integer it is not (a multiple of 1/a). The bounds
    checked (2^51, and ``256*dcdx*px`` too, so that :func:`coverage`'s
    int64 sums cannot wrap either) leave a margin.
    """
    dcdx, dcdy, c = s.dcdx, s.dcdy, s.c
    t = c.shape[0]
    ymax, xmax = int(box[:, 3].max()) + 8, int(box[:, 2].max()) + 4
    if (int(np.abs(c).max()) >= _EXACT or int(np.abs(dcdy).max()) * 256 * ymax >= _EXACT
            or int(np.abs(dcdx).max()) * 256 * xmax >= _EXACT):
        return None
    d0, d1, d2 = dcdx[:, 0], dcdx[:, 1], dcdx[:, 2]
    p = np.where(d0 >= d1, np.where(d0 >= d2, 0, 2), np.where(d1 >= d2, 1, 2))
    n = np.where(d0 < d1, np.where(d0 < d2, 0, 2), np.where(d1 < d2, 1, 2))
    base = np.arange(0, 3 * t, 3)
    idx = np.concatenate([base + p, base + n, base + (3 - p - n)])
    dx = np.take(dcdx, idx)
    if not ((dx[:t] > 0).all() and (dx[t:2 * t] < 0).all()):
        return None
    k = np.empty((13, t), np.float64)
    k3 = k[:9].reshape(3, 3, t)
    k3[:, 0] = np.take(c, idx).reshape(3, t)
    k3[:, 1] = (np.take(dcdy, idx) * 256).reshape(3, t)
    a = np.abs(dx).astype(np.float64) * 256
    a[a == 0] = 2.0 ** -30
    k3[:, 2] = a.reshape(3, t)
    xneg = dx[2 * t:] < 0
    k[9] = np.where(xneg, np.inf, 0.0)
    k[10] = np.where(xneg, 0.0, np.inf)
    k[11] = box[:, 2] + 1
    k[12] = 1 - box[:, 0]
    return k


def _row_spans(k: np.ndarray, row_tri: np.ndarray, pyf: np.ndarray, w: float):
    """[(lm, he), (lm, he)] (float64) of pixel rows ``pyf`` and ``pyf + 1`` of triangles ``row_tri``.

    The row's covered columns are ``1 - lm .. he - 1`` (none where that is
    empty), within the box; clamped to ``-w <= lm``, ``-1 <= he`` (``w``:
    past every box's last column) so that they convert to int32.
    """
    q = np.take(k, row_tri, axis=1)   # (its rows are then reused in place)
    tmp = np.empty_like(pyf)
    for j in range(0, 9, 3):  # ceil(R/a) of both rows, per role: rows j (row 0), j + 1 (row 1)
        c, sy, a = q[j], q[j + 1], q[j + 2]
        np.add(c, np.multiply(sy, pyf, out=tmp), out=c)
        np.add(c, sy, out=sy)
        for r in (c, sy):
            np.divide(r, a, out=r)
            np.ceil(r, out=r)
    out = []
    for row in (0, 1):
        # hi + 1 = min(P's, X's where X bounds from above, x1 + 1); 1 - lo = min(N's, X's where from below, 1 - x0)
        he, lm, bx = q[row], q[3 + row], q[6 + row]
        np.minimum(he, np.add(bx, q[9], out=tmp), out=he)
        np.minimum(he, q[11], out=he)
        np.maximum(he, -1.0, out=he)
        np.minimum(lm, np.add(bx, q[10], out=bx), out=lm)
        np.minimum(lm, q[12], out=lm)
        np.maximum(lm, -w, out=lm)
        out.append((lm, he))
    return out


@lru_cache(maxsize=8)
def _span_masks(off: int):
    """(lo0, hi0, lo1, hi1) (uint64 tables, index ``u + off``): a group's row 0 (1) pixels at columns >= u (<= u).

    A group's pixels in the row span ``lo .. hi`` are ``lo?[lo - 4*gx + off]
    & hi?[hi - 4*gx + off]`` (8 coverage bytes as one uint64, as
    :func:`coverage`'s bools are laid out).
    """
    u = np.arange(-off, off + 8)[:, None]
    z = np.zeros((u.size, 4), bool)
    ge, le = _DX[:4] >= u, _DX[:4] <= u
    tables = [np.concatenate(m, axis=1).view(np.uint64)[:, 0].copy() for m in ((ge, z), (le, z), (z, ge), (z, le))]
    for m in tables:
        m.flags.writeable = False
    return tuple(tables)


def _group_cover(masks, rows, grp, g4) -> np.ndarray:
    """(uint64) coverage of the groups at column ``g4 / 4`` of group rows ``grp``.

    ``rows``: :func:`_group_rows`' spans (lo0, hi0, lo1, hi1), int32 plus the tables' offset.
    """
    lo0, hi0, lo1, hi1 = rows
    cov = np.take(masks[0], np.take(lo0, grp) - g4)
    cov &= np.take(masks[1], np.take(hi0, grp) - g4)
    c1 = np.take(masks[2], np.take(lo1, grp) - g4)
    c1 &= np.take(masks[3], np.take(hi1, grp) - g4)
    cov |= c1
    return cov


def _groups_by_edges(s: Setups, box: np.ndarray):
    """:func:`triangle_groups` by block edge tests, for setups outside :func:`_span_params`' exact domain.

    The edge test is :func:`coverage`'s, ``e = e0 - sx*dx + sy*dy > 0``
    with ``e0`` the edge at a block's first pixel, written ``e0 > sx*dx -
    sy*dy``: the same test while nothing wraps (window positions within the
    viewport bounds, |X|, |Y| < 2^23 fixed-point: edge values far below
    2^63). Blocks are judged from their corners (the edges are linear):
    large triangles' tiles of :data:`TILE` x :data:`TILE` groups first, then
    the groups of the tiles an edge crosses, then pixel by pixel the groups
    an edge crosses; coverage is handled as 8 bytes in one uint64.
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
