"""libGLU's CPU image filters (``src/libutil/mipmap.c``), vectorised, in its precision.

- :func:`halve`: halveImage_<type> / halve1Dimage_<type>, the 2x2 (or 2x1)
  box of gluBuild2DMipmaps for one element type;
- :func:`scale`: scale_internal_<type>, the area-weighted box filter that
  resizes a non-power-of-two image; float32 accumulation in libGLU's term
  order (first row, last row, first/last column, body), per pixel;
- :func:`scale_ushort`: scale_internal on the GLushort working image of
  gluScaleImage / gluBuild1DMipmaps (the older filter with wrap-around
  indices and ``(total + 0.5) / area`` rounding).

Every accumulation is a sequence of float32 additions in the C order; terms a
pixel does not have are added as exact zeros, which leaves the sum unchanged.
"""
from __future__ import annotations

import math

import numpy as np

from ._pixels import DTYPES, GL_BYTE, GL_FLOAT, GL_INT, GL_SHORT, GL_UNSIGNED_BYTE, GL_UNSIGNED_INT, \
    GL_UNSIGNED_SHORT, c_div, f_to_int, gather, grid_offsets

F = np.float32


class Image:
    """An image in client memory: flat bytes, first group at ``base``, rows ``ysize`` bytes apart.

    ``swap`` is libGLU's ``myswap_bytes`` flag. Its ``__GLU_SWAP_2_BYTES`` /
    ``__GLU_SWAP_4_BYTES`` macros assemble ``b[1] << 8 | b[0]`` (etc.): a
    little-endian read, i.e. *no* swap on x86-64 (measured: with
    GL_UNPACK_SWAP_BYTES set, the filtered levels equal those of the unswapped
    values). The flag only changes halve1Dimage_float, which converts that
    integer to float by value.
    """

    def __init__(self, buf, base, width, height, comps, type_, ysize, swap=False):
        self.buf, self.base, self.width, self.height = buf, int(base), int(width), int(height)
        self.comps, self.type, self.ysize = int(comps), int(type_), int(ysize)
        self.dtype = DTYPES[self.type]
        self.esize = np.dtype(self.dtype).itemsize
        self.group = self.esize * self.comps
        self.swap = bool(swap) and self.esize > 1

    def at(self, group_offsets) -> np.ndarray:
        """Elements of the groups starting at the given byte offsets, shape offsets.shape + (comps,)."""
        off = np.asarray(group_offsets, dtype=np.int64)[..., None] + np.arange(self.comps) * self.esize
        return gather(self.buf, off, self.esize, self.dtype, False)

    def read(self, rows, cols) -> np.ndarray:
        """Elements of the given rows x cols groups, shape (R, C, comps) (native byte order)."""
        off = grid_offsets(self.base, rows, cols, self.comps, self.ysize, self.group, self.esize)
        return gather(self.buf, off, self.esize, self.dtype, False)


def packed(values: np.ndarray) -> Image:
    """A tightly packed image (libGLU's scratch buffers) from an (h, w, comps) array."""
    h, w, c = values.shape
    type_ = {v: k for k, v in DTYPES.items()}[values.dtype.type]
    data = np.ascontiguousarray(values).reshape(-1).view(np.uint8)
    return Image(data, 0, w, h, c, type_, w * c * values.dtype.itemsize)


def halve(img: Image) -> np.ndarray:
    """One 2x2 box-filter level (halveImage_<type>); a 1-wide or 1-high image averages pairs."""
    w, h = img.width, img.height
    if w == 1 or h == 1:
        n = max(w, h) // 2
        idx = np.arange(n) * 2
        if h == 1:
            a, b = img.read([0], idx), img.read([0], idx + 1)
        else:
            a, b = img.read(idx, [0]), img.read(idx + 1, [0])
        if img.type == GL_FLOAT:
            if img.swap:
                # halve1Dimage_float converts the "swapped" (native) *integer* to float by value
                raw = Image(img.buf, img.base, img.width, img.height, img.comps, 0x1405, img.ysize)
                ra, rb = (raw.read([0], idx), raw.read([0], idx + 1)) if h == 1 else \
                    (raw.read(idx, [0]), raw.read(idx + 1, [0]))
                a, b = ra.astype(np.float32), rb.astype(np.float32)
            return ((a + b) / F(2)).astype(np.float32)  # (double)(a+b)/2.0 rounds as a float halving
        if img.type == GL_UNSIGNED_INT:
            # ((double)a + (double)b) / 2.0 stored into a GLuint
            return _d_to_uint((a.astype(np.float64) + b) / 2.0)
        if img.type == GL_INT:
            # halve1Dimage_int reads the elements as GLuint: ((float)a + (float)b) / 2.0 into a GLint
            ua, ub = a.view(np.uint32).astype(np.float32), b.view(np.uint32).astype(np.float32)
            return f_to_int((ua + ub).astype(np.float64) / 2.0, np.int32)
        # integer (a + b) / 2 in C int arithmetic: truncation toward zero, no rounding term
        return c_div(a.astype(np.int64) + b.astype(np.int64), 2).astype(img.dtype)
    # halveImage_<type> walks a pointer: after each output row it skips the row's pad bytes and
    # one more input row, so an odd width drifts back by a group per row (gluBuild2DMipmapLevels
    # of a non-power-of-two image); for even widths this is rows 2i and 2i+1
    nw, nh = w // 2, h // 2
    row0 = img.base + np.arange(nh, dtype=np.int64) * (2 * img.ysize - (w - 2 * nw) * img.group)
    first = row0[:, None] + np.arange(nw, dtype=np.int64)[None, :] * (2 * img.group)
    a, b = img.at(first), img.at(first + img.group)
    c, d = img.at(first + img.ysize), img.at(first + img.ysize + img.group)
    if img.type == GL_FLOAT:
        return (((a + b) + c) + d) / F(4)
    if img.type == GL_UNSIGNED_INT:
        # in double "to hold large unsigned ints": (a + b + c + d) / 4 + 0.5
        total = ((a.astype(np.float64) + b) + c) + d
        return _d_to_uint(total / 4 + 0.5)
    if img.type == GL_INT:
        # in float: ((float)a + (float)b + (float)c + (float)d) / 4, plus a double 0.5
        total = ((a.astype(np.float32) + b.astype(np.float32)) + c.astype(np.float32)) + d.astype(np.float32)
        return f_to_int((total / F(4)).astype(np.float64) + 0.5, np.int32)
    s = a.astype(np.int64) + b + c + d + 2
    return c_div(s, 4).astype(img.dtype)


def _d_to_uint(values: np.ndarray) -> np.ndarray:
    """C's double/float to GLuint on x86-64 (64-bit truncation, the low 32 bits kept)."""
    with np.errstate(invalid="ignore"):
        v = np.where(np.isfinite(values) & (np.abs(values) < 2.0 ** 63), values, -(2.0 ** 63))
        return (np.trunc(v).astype(np.int64) & 0xFFFFFFFF).astype(np.uint32)


def _steps(n_in: int, n_out: int, clamp: bool):
    """scale_internal_<type>'s running box edges: (low_int, low_float, high_int, high_float) per output."""
    conv = F(n_in) / F(n_out)
    conv_int = int(math.floor(float(conv)))
    conv_float = conv - F(conv_int)
    low_i, low_f, high_i, high_f = 0, F(0), conv_int, conv_float
    out = []
    for _ in range(n_out):
        if clamp and high_i >= n_in:
            high_i = n_in - 1  # only the rows are clamped ("don't read beyond input buffer")
        out.append((low_i, low_f, high_i, high_f))
        low_i, low_f = high_i, high_f
        high_i += conv_int
        high_f = high_f + conv_float
        if high_f > 1:
            high_f = F(float(high_f) - 1.0)
            high_i += 1
    li, lf, hi, hf = (np.array(v) for v in zip(*out))
    return conv, li.astype(np.int64), lf.astype(np.float32), hi.astype(np.int64), hf.astype(np.float32)


def scale(img: Image, w_out: int, h_out: int) -> np.ndarray:
    """scale_internal_<type>: resize to (h_out, w_out, comps) of the image's type."""
    if img.width == w_out * 2 and img.height == h_out * 2:
        return halve(img)
    convx, lxi, lxf, hxi, hxf = _steps(img.width, w_out, clamp=False)
    convy, lyi, lyf, hyi, hyf = _steps(img.height, h_out, clamp=True)
    area = convx * convy
    totals = np.zeros((h_out, w_out, img.comps), dtype=np.float32)
    ys, xs = hyi > lyi, hxi > lxi
    for ysel in (ys, ~ys):
        for xsel in (xs, ~xs):
            r, c = np.nonzero(ysel)[0], np.nonzero(xsel)[0]
            if r.size and c.size:
                block = _Block(img, r, c, lyi, lyf, hyi, hyf, lxi, lxf, hxi, hxf)
                totals[np.ix_(r, c)] = block.totals(bool(ys[r[0]]), bool(xs[c[0]]))
    out = totals / area
    if img.type == GL_FLOAT:
        return out
    if img.type == GL_UNSIGNED_INT:
        # scale_internal_uint clamps at UINT_MAX ("need '='": (float) UINT_MAX is 2^32)
        return np.where(out >= F(4294967296.0), np.uint32(0xFFFFFFFF), _d_to_uint(out.astype(np.float64)))
    return f_to_int(out, img.dtype)


class _Block:
    """The output pixels of one case of scale_internal_<type> (y spans / x spans or not)."""

    def __init__(self, img, r, c, lyi, lyf, hyi, hyf, lxi, lxf, hxi, hxf):
        self.img = img
        self.ly, self.hy = lyi[r][:, None], hyi[r][:, None]
        self.ly_f, self.hy_f = lyf[r][:, None, None], hyf[r][:, None, None]
        self.lx, self.hx = lxi[c][None, :], hxi[c][None, :]
        self.lx_f, self.hx_f = lxf[c][None, :, None], hxf[c][None, :, None]
        self.t = np.zeros((r.size, c.size, img.comps), dtype=np.float32)

    def v(self, rows, cols) -> np.ndarray:
        """Elements at per-pixel (rows, cols) index arrays (broadcast to the block), as float32."""
        rows, cols = np.broadcast_arrays(rows, cols)
        img = self.img
        off = img.base + rows[..., None] * img.ysize + cols[..., None] * img.group \
            + np.arange(img.comps)[None, None, :] * img.esize
        return gather(img.buf, off, img.esize, img.dtype, False).astype(np.float32)

    def add(self, value, weight=None, mask=None) -> None:
        term = value if weight is None else value * weight
        if mask is not None:
            term = np.where(mask[..., None], term, F(0))
        self.t = self.t + term

    def row_run(self, row, yp, lead, trail) -> None:
        """A row of the box: left edge, the full interior groups, right edge."""
        self.add(self.v(row, self.lx), yp * lead)
        for d in range(1, int((self.hx - self.lx).max(initial=0))):
            self.add(self.v(row, self.lx + d), yp, (self.lx + d) < self.hx)
        self.add(self.v(row, self.hx), yp * trail)

    def totals(self, y_spans: bool, x_spans: bool) -> np.ndarray:
        one = F(1)
        ly, hy, lx, hx = self.ly, self.hy, self.lx, self.hx
        max_dy = int((hy - ly).max(initial=0))
        if y_spans and x_spans:
            self.row_run(ly, one - self.ly_f, one - self.lx_f, self.hx_f)     # first row
            self.row_run(hy, self.hy_f, one - self.lx_f, self.hx_f)           # last row
            # first and last column: one addition of the two products, except for the swapping
            # branches of scale_internal_short / _int / _float, which add them one at a time
            split = self.img.swap and self.img.type in (GL_SHORT, GL_INT, GL_FLOAT)
            for e in range(1, max_dy):
                inside = np.broadcast_to((ly + e) < hy, self.t.shape[:2])
                left = self.v(ly + e, lx) * (one - self.lx_f)
                right = self.v(ly + e, hx) * self.hx_f
                if split:
                    self.add(left, mask=inside)
                    self.add(right, mask=inside)
                else:
                    self.add(left + right, mask=inside)
            max_dx = int((hx - lx).max(initial=0))
            for e in range(1, max_dy):                                          # the body
                for d in range(1, max_dx):
                    inside = ((ly + e) < hy) & ((lx + d) < hx)
                    self.add(self.v(ly + e, lx + d), mask=inside)
        elif y_spans:
            xp = self.hx_f - self.lx_f
            self.add(self.v(ly, lx), (one - self.ly_f) * xp)
            for e in range(1, max_dy):
                self.add(self.v(ly + e, lx), xp, np.broadcast_to((ly + e) < hy, self.t.shape[:2]))
            self.add(self.v(hy, lx), xp * self.hy_f)
        elif x_spans:
            yp = self.hy_f - self.ly_f
            self.row_run(ly, yp, one - self.lx_f, self.hx_f)
        else:
            self.add(self.v(ly, lx), (self.hy_f - self.ly_f) * (self.hx_f - self.lx_f))
        return self.t


# --------------------------------------------------------------------------
# the GLushort working image (gluScaleImage, gluBuild1DMipmaps)


def _ushort_steps(n_in: int, n_out: int):
    """scale_internal's box steps per output: lists of (index, percent), padded with percent 0."""
    conv = F(n_in) / F(n_out)
    half = conv / F(2)
    steps = []
    for i in range(n_out):
        centre = F(float(conv) * (i + 0.5))
        if n_in > n_out:
            high, low = centre + half, centre - half
        else:
            high, low = F(float(centre) + 0.5), F(float(centre) - 0.5)
        y = low
        yint = int(math.floor(float(y)))
        row = []
        while y < high:
            index = (yint + n_in) % n_in
            percent = high - y if high < F(yint + 1) else F(yint + 1) - y
            row.append((index, percent))
            yint += 1
            y = F(yint)
        steps.append(row)
    width = max(len(s) for s in steps)
    idx = np.zeros((n_out, width), dtype=np.int64)
    pct = np.zeros((n_out, width), dtype=np.float32)
    for i, row in enumerate(steps):
        for k, (index, percent) in enumerate(row):
            idx[i, k], pct[i, k] = index, percent
    return idx, pct


def scale_ushort(data: np.ndarray, w_out: int, h_out: int) -> np.ndarray:
    """scale_internal on an (h, w, comps) ``uint16`` image; returns (h_out, w_out, comps) ``uint16``."""
    h_in, w_in, comps = data.shape
    if w_in == w_out * 2 and h_in == h_out * 2:
        s = (data[0::2, 0::2].astype(np.int64) + data[0::2, 1::2] + data[1::2, 0::2] + data[1::2, 1::2] + 2)
        return (s // 4).astype(np.uint16)
    yi, yp = _ushort_steps(h_in, h_out)
    xi, xp = _ushort_steps(w_in, w_out)
    totals = np.zeros((h_out, w_out, comps), dtype=np.float32)
    area = np.zeros((h_out, w_out, 1), dtype=np.float32)
    src = data.astype(np.float32)
    for ky in range(yi.shape[1]):
        for kx in range(xi.shape[1]):
            percent = xp[None, :, kx] * yp[:, ky, None]
            area = area + percent[..., None]
            totals = totals + src[yi[:, ky][:, None], xi[:, kx][None, :]] * percent[..., None]
    # (totals + 0.5) / area in double, converted to GLushort
    out = (totals.astype(np.float64) + 0.5) / area.astype(np.float64)
    return f_to_int(out, np.uint16)
