"""llvmpipe's AoS 8-bit fixed-point sampling of one RGBA8 level (``lp_bld_sample_aos.c``).

Used only when both wraps are REPEAT or CLAMP_TO_EDGE (see
:func:`pygl_soft.soft.sampler.sample2d.uses_aos`). Per axis of size ``S``:

- NEAREST (``lp_build_sample_image_nearest``): ``i = floor(fl(u * S))``;
  REPEAT with a power-of-two level-0 size masks ``i & (S-1)``, otherwise
  ``i = trunc(fl(fract_safe(u) * S))`` with ``fract_safe(u) =
  min(u - floor(u), 1 - 2^-24)``; CLAMP_TO_EDGE clamps to ``[0, S-1]``.
- LINEAR (``lp_build_sample_image_linear`` + ``_wrap_linear_int``):
  ``c = round_half_even(fl(u * (S*256))) - 128``, ``i0 = c >> 8``,
  ``w = c & 255``; POT REPEAT masks ``i0, i0+1``; NPOT REPEAT
  (``lp_build_coord_repeat_npot_linear_int``) rounds ``fl(fl(fract(u) * S) * 256)``
  instead, maps ``i0 < 0`` to ``S-1``, and ``i1 = 0`` when ``i0 == S-1``;
  CLAMP_TO_EDGE clamps both taps.
- Lerp ``a + ((w * (b - a) + 128) >> 8)`` in integers, x, y, then the mip
  lerp with weight ``trunc(frac * 256)`` (``lp_build_sample_mipmap``).

Results are integer texels 0..255 (converted to float by the caller).

:func:`sample_packed` is the fast form of :func:`sample_level` (samples on
any mix of levels in one pass, channels packed four to a uint64), used by
:mod:`.sample2d`, and :func:`filter_quads` a faster one still for LINEAR
REPEAT on power-of-two levels with one LOD per 2x2 quad (``texture()``);
:func:`sample_level` and the tap functions stay the reference (and serve
:mod:`.sample_nd`).
"""
from __future__ import annotations

import contextlib

import numpy as np

from .state import LINEAR, REPEAT

F32 = np.float32
_ONE_MINUS = F32(1.0) - F32(2.0 ** -24)

__all__ = ["nearest_taps", "linear_taps", "offset_normalised", "lerp8", "sample_level", "cvt_i32",
           "PackedLevels", "lerp8_packed", "lerp_into", "sample_packed", "unpack", "PaddedLevels",
           "filter_quads", "lerp16_into"]

_I32_MIN = -(2 ** 31)


def cvt_i32(x: np.ndarray) -> np.ndarray:
    """x86 float-to-int32 (``cvtps2dq`` / ``cvttps2dq`` after rounding): values
    outside the int32 range (and NaN) give the "integer indefinite" INT32_MIN.
    ``x`` must already be integral; returns int64."""
    with np.errstate(invalid="ignore"):
        x = np.asarray(x)
        if x.size and np.abs(x).max() < 2.0 ** 31:  # (False with a NaN) every value converts as it is
            return x.astype(np.int64)
        bad = ~(np.abs(x) < F32(2.0 ** 31))
        # (np.copyto with a mask: np.where with a scalar costs ~4 ns a sample)
        y = np.array(x)
        np.copyto(y, 0, where=bad)
        out = y.astype(np.int64)
        np.copyto(out, _I32_MIN, where=bad)
        return out


def _wrap_i32(v: np.ndarray) -> np.ndarray:
    """int64 -> the same value wrapped to int32 (two's complement), as int64."""
    return ((v + 2 ** 31) & 0xFFFFFFFF) - 2 ** 31


def offset_normalised(u: np.ndarray, offset, size: int) -> np.ndarray:
    """``fl(u + fl(offset / S))``: a texel offset moved into normalised coordinates.

    What llvmpipe does on the axes whose wrap works on the normalised
    coordinate (NPOT REPEAT, MIRRORED_REPEAT; ``lp_build_div`` is a true
    divide), on both paths.
    """
    o = (np.asarray(offset).astype(F32) / F32(size)).astype(F32)
    return (u.astype(F32) + o).astype(F32)


def nearest_taps(u: np.ndarray, size: int, wrap: int, pot: bool, offset=None) -> np.ndarray:
    """Texel index of a NEAREST axis (int64).

    ``offset`` (int, or (N,) ints): ``textureOffset``'s texel offset, added
    to the integer texel index before the wrap (``lp_build_sample_image_nearest``),
    or to the normalised coordinate for NPOT REPEAT (:func:`offset_normalised`).
    """
    u = u.astype(F32)
    if wrap == REPEAT and not pot:
        if offset is not None:
            u = offset_normalised(u, offset, size)
        # x86 minps(fr, 1 - 2^-24): a NaN fraction (NaN / +-Inf u) takes the
        # second operand, so the last texel (measured: texel S-1)
        fr = (u - np.floor(u)).astype(F32)
        fr = np.where(fr < _ONE_MINUS, fr, _ONE_MINUS)
        return cvt_i32(np.trunc((fr * F32(size)).astype(F32)))
    i = cvt_i32(np.floor((u * F32(size)).astype(F32)))
    if offset is not None:
        i = _wrap_i32(i + np.asarray(offset, np.int64))
    if wrap == REPEAT:
        return i & (size - 1)
    return np.clip(i, 0, size - 1)


def linear_taps(u: np.ndarray, size: int, wrap: int, pot: bool, offset=None):
    """(i0, i1, w) of a LINEAR axis: int64 indices and 8-bit weight of ``i1``.

    ``offset``: added to ``i0 = c >> 8`` before the wrap
    (``lp_build_sample_image_linear``), or to the normalised coordinate for
    NPOT REPEAT (:func:`offset_normalised`).
    """
    u = u.astype(F32)
    if wrap == REPEAT and not pot:
        if offset is not None:
            u = offset_normalised(u, offset, size)
        fr = (u - np.floor(u)).astype(F32)
        c = cvt_i32(np.rint(((fr * F32(size)).astype(F32) * F32(256)).astype(F32))) - 128
        w = c & 255
        i0 = c >> 8
        i0 = np.minimum(np.where(i0 < 0, size - 1, i0), size - 1)
        i1 = np.where(i0 == size - 1, 0, i0 + 1)
        return i0, i1, w
    # |u * S * 256| >= 2^31 converts to INT32_MIN, and "- 128" then wraps
    # around to 2^31 - 128 (measured: huge coordinates on CLAMP_TO_EDGE)
    c = _wrap_i32(cvt_i32(np.rint((u * F32(size * 256)).astype(F32))) - 128)
    w = c & 255
    i0 = c >> 8
    if offset is not None:
        i0 = _wrap_i32(i0 + np.asarray(offset, np.int64))
    if wrap == REPEAT:
        return i0 & (size - 1), (i0 + 1) & (size - 1), w
    return np.clip(i0, 0, size - 1), np.clip(i0 + 1, 0, size - 1), w


def lerp8(a, b, w):
    """llvmpipe's 8-bit lerp with pre-scaled weights ``w`` in 0..255."""
    return a + ((w * (b - a) + 128) >> 8)


def sample_level(tex: np.ndarray, s, t, img_filter: int, wrap_s: int, wrap_t: int, pot=(True, True)) -> np.ndarray:
    """Filter one level: (H, W, 4) texels at (N,) coordinates -> (N, 4) int64.

    ``pot`` says whether the texture's level-0 width and height are powers of
    two: llvmpipe picks the REPEAT formula from that static texture state,
    for every level (a 5x3 base makes its 2x1 level use the NPOT formula).
    """
    H, W = tex.shape[:2]
    tex = tex.astype(np.int64)
    if img_filter == LINEAR:
        x0, x1, wx = linear_taps(s, W, wrap_s, pot[0])
        y0, y1, wy = linear_taps(t, H, wrap_t, pot[1])
        wx, wy = wx[:, None], wy[:, None]
        top = lerp8(tex[y0, x0], tex[y0, x1], wx)
        bot = lerp8(tex[y1, x0], tex[y1, x1], wx)
        return lerp8(top, bot, wy)
    return tex[nearest_taps(t, H, wrap_t, pot[1]), nearest_taps(s, W, wrap_s, pot[0])]


# ---------------------------------------------------------------------------
# Fast path: all levels at once, texels packed as four 16-bit lanes
# ---------------------------------------------------------------------------
#
# The functions above filter one level at a time in int64 (N, 4) blocks;
# :func:`sample_packed` computes the very same integers for samples that may
# each read a different level, with no loop over levels:
#
# * the levels are concatenated into one flat array, one element per texel,
#   and a sample's tap ``(x, y)`` on level ``L`` is element
#   ``offset[L] + y * W[L] + x`` (one fancy-indexing gather per tap);
# * a texel is a uint64 holding its channels in 16-bit lanes (channel k in
#   bits 16k..16k+15), so a lerp works on all four channels with one
#   operation per step (SIMD within a register), see :func:`lerp8_packed`;
# * the tap arithmetic runs in int32, as llvmpipe's does: int32 wrap-around
#   then reproduces ``_wrap_i32`` of the int64 formulas for free.

_LANE_ROUND = np.uint64(0x0080_0080_0080_0080)  # +128 in each 16-bit lane
_LANE_LOW8 = np.uint64(0x00FF_00FF_00FF_00FF)   # low byte of each lane
_I32_MIN_F = F32(-(2.0 ** 31))                  # converts exactly to INT32_MIN


class PackedLevels:
    """Mip levels ``lo..hi`` flattened for :func:`sample_packed`.

    Attributes
    ----------
    texels : numpy.ndarray
        (T,) uint64: every texel of levels ``lo..hi``, row-major, level after
        level, channels in 16-bit lanes.
    offset : numpy.ndarray
        (n_levels,) int64, indexed by *absolute* level number: where the
        level starts in ``texels`` (int64 because numpy gathers with intp
        indices about twice as fast as with int32 ones).
    width, height : numpy.ndarray
        (n_levels,) int32 level sizes (0 outside ``lo..hi``); ``widthf``,
        ``heightf`` the same as float32 and ``width256f``, ``height256f``
        ``fl(S * 256)``, looked up per sample rather than recomputed.
    """

    def __init__(self, levels, lo: int, hi: int):
        n = len(levels)
        self.offset = np.zeros(n, np.int64)
        self.width = np.zeros(n, np.int32)
        self.height = np.zeros(n, np.int32)
        parts, pos = [], 0
        for L in range(lo, hi + 1):
            tex = np.asarray(levels[L])
            h, w = tex.shape[:2]
            self.offset[L], self.width[L], self.height[L] = pos, w, h
            # 0..255 codes widened to uint16; the four uint16 of a texel read
            # as one uint64 (on little-endian hosts channel k lands in bits
            # 16k..16k+15; lanes are independent, so the order is immaterial
            # as long as :func:`unpack` views the result back the same way)
            parts.append(np.ascontiguousarray(tex.reshape(h * w, 4), np.uint16))
            pos += h * w
        self.texels = np.concatenate(parts).view(np.uint64).reshape(-1)
        self.widthf, self.heightf = self.width.astype(F32), self.height.astype(F32)
        self.width256f, self.height256f = (self.width * 256).astype(F32), (self.height * 256).astype(F32)


def lerp_into(a, b, w, iw):
    """In-place :func:`lerp8_packed`: ``a <- (a*iw + b*w + 128) >> 8`` lane-wise.

    Parameters
    ----------
    a, b : numpy.ndarray
        (N,) uint64 packed texels; both are overwritten (``a`` holds the result).
    w, iw : numpy.ndarray
        (N,) uint64 weights 0..256 of ``b`` and ``iw = 256 - w``.

    Returns
    -------
    numpy.ndarray
        ``a``.
    """
    a *= iw
    b *= w
    a += b
    a += _LANE_ROUND
    a >>= np.uint64(8)
    a &= _LANE_LOW8
    return a


def lerp8_packed(a, b, w):
    """:func:`lerp8` on packed texels: (N,) uint64 ``a``, ``b``, (N,) weights 0..256.

    ``a + ((w*(b-a) + 128) >> 8) == (a*(256-w) + b*w + 128) >> 8`` exactly
    (``256a`` is a multiple of 256, so it passes through the floor), and the
    right-hand side is non-negative and at most ``255*256 + 128 < 2^16`` per
    lane: the four lanes never carry into one another, and the shift's
    spill from the lane above is masked off.
    """
    w = np.asarray(w).astype(np.uint64)
    return lerp_into(np.array(a, np.uint64), np.array(b, np.uint64), w, np.uint64(256) - w)


def _cvt_i32_fast(x: np.ndarray) -> np.ndarray:
    """:func:`cvt_i32` returning int32: out of range / NaN -> INT32_MIN.

    ``x`` (a float32 temporary of the caller's) is overwritten.
    """
    # (np.copyto with a mask is ~15x faster than np.where with a scalar)
    np.copyto(x, _I32_MIN_F, where=~(np.abs(x) < F32(2.0 ** 31)))
    return x.astype(np.int32)


def _nearest_axis(u, size, sizef, wrap, pot):
    """:func:`nearest_taps` with per-sample (N,) int32 ``size`` (``sizef`` as float32); int32."""
    if wrap == REPEAT and not pot:
        # minps as in nearest_taps: a NaN fraction gives the last texel
        fr = (u - np.floor(u)).astype(F32)
        fr = np.where(fr < _ONE_MINUS, fr, _ONE_MINUS)
        return _cvt_i32_fast(np.trunc((fr * sizef).astype(F32)))
    i = _cvt_i32_fast(np.floor((u * sizef).astype(F32)))
    if wrap == REPEAT:
        return i & (size - 1)
    return np.clip(i, 0, size - 1)


def _linear_axis(u, size, sizef, size256f, wrap, pot):
    """:func:`linear_taps` with per-sample (N,) int32 ``size``; int32 (i0, i1), uint64 w.

    ``sizef``, ``size256f``: ``fl(S)`` and ``fl(S * 256)`` per sample.
    """
    last = size - 1
    if wrap == REPEAT and not pot:
        fr = (u - np.floor(u)).astype(F32)
        # c - 128 cannot wrap here except for NaN u (INT32_MIN): int64 gave
        # i0 = -2^23 - 1 -> S-1, int32 gives 2^23 - 1 -> min(., S-1) = S-1
        c = _cvt_i32_fast(np.rint(((fr * sizef).astype(F32) * F32(256)).astype(F32))) - 128
        i0 = c >> 8
        i0 = np.minimum(np.where(i0 < 0, last, i0), last)
        return i0, np.where(i0 == last, 0, i0 + 1), (c & 255).astype(np.uint64)
    # int32 arithmetic: INT32_MIN - 128 wraps to 2^31 - 128, as measured
    c = _cvt_i32_fast(np.rint((u * size256f).astype(F32)))
    c -= 128
    w = (c & 255).astype(np.uint64)
    c >>= 8                      # i0
    i1 = c + 1
    if wrap == REPEAT:
        c &= last
        i1 &= last
        return c, i1, w
    return np.clip(c, 0, last, out=c), np.clip(i1, 0, last, out=i1), w


def sample_packed(packed: PackedLevels, s, t, level, img_filter: int, wrap_s: int, wrap_t: int,
                  pot=(True, True)) -> np.ndarray:
    """:func:`sample_level` for samples on any levels at once, on packed texels.

    Parameters
    ----------
    packed : PackedLevels
        Holds every level in ``level``.
    s, t : numpy.ndarray
        (N,) float32 coordinates.
    level : numpy.ndarray
        (N,) int absolute level of each sample.
    img_filter, wrap_s, wrap_t, pot
        As :func:`sample_level` (wraps REPEAT or CLAMP_TO_EDGE).

    Returns
    -------
    numpy.ndarray
        (N,) uint64 filtered texels, channels in 16-bit lanes (values 0..255),
        equal to :func:`sample_level`'s on each sample's level.
    """
    level = np.asarray(level, np.intp)
    W, H = packed.width[level], packed.height[level]
    base = packed.offset[level]
    tx = packed.texels
    if img_filter == LINEAR:
        x0, x1, wx = _linear_axis(s, W, packed.widthf[level], packed.width256f[level], wrap_s, pot[0])
        y0, y1, wy = _linear_axis(t, H, packed.heightf[level], packed.height256f[level], wrap_t, pot[1])
        y0 *= W                  # row starts, then int64 flat indices
        y1 *= W
        r0, r1 = base + y0, base + y1
        iwx = np.uint64(256) - wx
        top = lerp_into(tx[r0 + x0], tx[r0 + x1], wx, iwx)
        bot = lerp_into(tx[r1 + x0], tx[r1 + x1], wx, iwx)
        return lerp_into(top, bot, wy, np.uint64(256) - wy)
    xi = _nearest_axis(s, W, packed.widthf[level], wrap_s, pot[0])
    yi = _nearest_axis(t, H, packed.heightf[level], wrap_t, pot[1])
    yi *= W
    return tx[base + yi + xi]


def unpack(v: np.ndarray) -> np.ndarray:
    """(N,) packed texels -> (N, 4) uint16 channel values."""
    return np.ascontiguousarray(v).view(np.uint16).reshape(-1, 4)


# ---------------------------------------------------------------------------
# Quad-plane path: LINEAR, REPEAT on power-of-two levels, LOD per 2x2 quad
# ---------------------------------------------------------------------------
#
# :func:`filter_quads` computes :func:`sample_packed`'s LINEAR integers for
# samples laid out as 2x2 quads that share their levels (``texture()``'s
# per-quad LOD), with less work per sample:
#
# * the samples are seen as four *planes* (the quads' top-left, top-right,
#   bottom-left and bottom-right samples), so a per-quad value (the level's
#   scale, mask, row start) is an operand broadcast over the planes instead
#   of a per-sample gather or an expanded copy; both levels of a mip blend
#   go through each operation together (a leading axis of two);
# * every level is stored with one extra column and one extra row that repeat
#   its first column and row (REPEAT's wrap, :class:`PaddedLevels`), all
#   levels with one common row pitch: the taps ``(x0+1) & (W-1)`` and
#   ``(y0+1) & (H-1)`` are then element ``+1`` and ``+pitch`` of the first
#   tap, read through offset views of the texel array (no second wrap, no
#   second index);
# * ``rint(u * S*256) - 128`` comes from the bits of ``fl(x + 1.5*2^23 - 128)``
#   when every ``|x| < 2^21`` in a block (checked per block), see
#   :func:`_repeat_axis`; otherwise (huge, NaN or infinite coordinates) the
#   block takes :func:`_cvt_i32_fast`'s x86 conversion, the formula of
#   :func:`_linear_axis`;
# * the lerps run on uint16 views of the packed texels, one lane per
#   element, with the weights copied into the four lanes
#   (:func:`lerp16_into`): no mask, and SIMD-friendly 16-bit arithmetic.
#
# Measured on the benchmark (conformance/bench_sampler.py, 2 cores, numpy
# 2.4): blocks of 8192 samples (sample2d.QUAD_BLOCK) beat 4096, 16384 and
# 24576 (by a few per cent; larger blocks leave the L2 cache); a second table
# of ``256a + 128`` / ``b - a`` for a 3-operation horizontal lerp was slower
# (twice the table for the gathers to miss in cache); a tighter layout of
# the levels (the smaller ones side by side: 0.81 MB instead of 1.07 MB for
# 256x256) made no measurable difference.

_MAGIC_RNE_128 = F32(1.5 * 2.0 ** 23 - 128)
_FAST_LIMIT = F32(2.0 ** 21)


class PaddedLevels:
    """Power-of-two mip levels ``lo..hi`` laid out for :func:`filter_quads`.

    Level ``L`` occupies rows ``row0[L] .. row0[L] + H`` of a (rows, pitch)
    uint64 array (channels in 16-bit lanes, as :class:`PackedLevels`):
    its texels, then its first column again at column ``W`` and its first
    row again at row ``H``. ``pitch`` is the widest level's width plus one.

    Attributes
    ----------
    texels : numpy.ndarray
        (rows * pitch,) uint64.
    taps : tuple of 4 numpy.ndarray
        Views of ``texels`` starting at 0, 1, ``pitch``, ``pitch + 1``: the
        four taps of a bilinear footprint at one flat index.
    row0 : numpy.ndarray
        (n_levels,) int32 first row of each level, by absolute level number.
    masks : numpy.ndarray
        (2, n_levels) int32 ``H - 1`` and ``W - 1``.
    scales : numpy.ndarray
        (2, n_levels) float32 ``fl(H * 256)`` and ``fl(W * 256)``.
    small : bool
        Every side at most 2^14 (what :func:`_repeat_axis`'s fast form needs).
    """

    def __init__(self, levels, lo: int, hi: int):
        n = len(levels)
        sizes = [np.asarray(levels[L]).shape[:2] for L in range(lo, hi + 1)]
        self.pitch = pitch = max(w for _, w in sizes) + 1
        rows = sum(h + 1 for h, _ in sizes)
        grid = np.zeros((rows, pitch), np.uint64)
        self.row0 = np.zeros(n, np.int32)
        self.masks = np.zeros((2, n), np.int32)
        self.scales = np.zeros((2, n), F32)
        r = 0
        for L, (h, w) in zip(range(lo, hi + 1), sizes):
            tex = np.ascontiguousarray(np.asarray(levels[L]).reshape(h, w, 4), np.uint16)
            grid[r:r + h, :w] = tex.view(np.uint64).reshape(h, w)
            grid[r:r + h, w] = grid[r:r + h, 0]
            grid[r + h, :w + 1] = grid[r, :w + 1]
            self.row0[L] = r
            self.masks[:, L] = h - 1, w - 1
            self.scales[:, L] = h * 256, w * 256
            r += h + 1
        self.texels = grid.reshape(-1)
        self.taps = (self.texels, self.texels[1:], self.texels[pitch:], self.texels[pitch + 1:])
        # masks below 2^14: filter_quads's magic-number rounding applies
        self.small = max(max(h, w) for h, w in sizes) <= 2 ** 14

    @staticmethod
    def supports(levels, lo: int, hi: int) -> bool:
        """True when every level ``lo..hi`` has power-of-two sides (the masks wrap exactly), at most 2^14."""
        for L in range(lo, hi + 1):
            h, w = np.asarray(levels[L]).shape[:2]
            if w & (w - 1) or h & (h - 1) or max(w, h) > 2 ** 14:
                return False
        return True


#: the draw-scoped memo of :func:`padded_levels` (None outside :func:`levels_scope`)
_SCOPE: dict | None = None


@contextlib.contextmanager
def levels_scope():
    """A scope (one draw) in which :func:`padded_levels` builds each texture's layout once.

    The texels a draw samples do not change during it, so the layout built
    for its first batch of fragments serves the others; leaving the scope
    forgets it (a later draw may see other texels at the same addresses).
    """
    global _SCOPE
    outer = _SCOPE
    _SCOPE = {} if outer is None else outer
    try:
        yield
    finally:
        _SCOPE = outer


def padded_levels(levels, lo: int, hi: int) -> "PaddedLevels":
    """``PaddedLevels(levels, lo, hi)``, or inside :func:`levels_scope` one already built holding ``lo..hi``.

    A layout built for more levels serves any of them (the tables are by
    absolute level), so the first holds every level from ``lo`` down to the
    smallest; one that misses ``lo..hi`` is rebuilt over both ranges.
    """
    if _SCOPE is None:
        return PaddedLevels(levels, lo, hi)
    key = tuple((a.__array_interface__["data"][0], a.shape, a.strides, a.dtype.str)
                for a in (np.asarray(v) for v in levels))
    got = _SCOPE.get(key)
    if got is not None and got[0] <= lo and hi <= got[1]:
        return got[2]
    if got is not None:
        lo, hi = min(lo, got[0]), max(hi, got[1])
    if PaddedLevels.supports(levels, lo, len(levels) - 1):
        hi = len(levels) - 1  # the draw's other batches may sample smaller levels: lay them out now
    padded = PaddedLevels(levels, lo, hi)
    # the arrays are kept alive with it: no other array can take their addresses within the scope
    _SCOPE[key] = (lo, hi, padded, list(levels))
    return padded


_REP4 = np.uint64(0x0001_0001_0001_0001)     # a weight copied into the four 16-bit lanes
_REP4_256 = np.uint64(256 * 0x0001_0001_0001_0001)
_U16_128, _U16_8 = np.uint16(128), np.uint16(8)


def lerp16_into(a, b, w, iw):
    """:func:`lerp_into` on uint16 lane views: ``a <- (a*iw + b*w + 128) >> 8`` per lane.

    ``a``, ``b``: uint16 views of packed texels (overwritten, ``a`` holds the
    result); ``w``, ``iw``: uint16 views of weights copied into every lane
    (``w * 0x0001000100010001``). Each lane is its own uint16 element, and
    ``a*iw + b*w + 128 <= 255*256 + 128 < 2^16``: nothing wraps, and with no
    neighbouring lane to spill into no mask is needed.
    """
    a *= iw
    b *= w
    a += b
    a += _U16_128
    a >>= _U16_8
    return a


def _repeat_axis(f, mask, fast, w32, w, iw):
    """``(c >> 8) & mask`` (int32) of a POT REPEAT LINEAR axis; its weight ``c & 255`` into ``w``, ``iw``.

    ``f`` holds the products ``fl(u * S*256)`` (overwritten), ``c = rint(f) -
    128`` as in :func:`_linear_axis`, int32 wrap-around included. ``fast``
    (every ``|f| < 2^21``, every mask below ``2^14``): ``fl(f + 1.5*2^23 - 128)``
    rounds half-to-even to the integer ``2^23 + 2^22 + c`` (the float spacing
    is 1 there), whose bits are ``0x4B400000 + c``: the same low byte, and
    above it ``0x4B4000 + (c >> 8)``, whose ``0x4B4000`` (lowest bit 2^14)
    the mask removes. ``w``, ``iw`` (uint64) get the weight and ``256 -``
    weight in all four 16-bit lanes, for :func:`lerp16_into`.
    """
    if fast:
        f += _MAGIC_RNE_128
        c = f.view(np.int32)
    else:
        c = _cvt_i32_fast(np.rint(f, out=f))
        c -= 128
    np.bitwise_and(c, 255, out=w32)
    np.multiply(w32, _REP4, out=w, dtype=np.uint64, casting="unsafe")
    np.subtract(_REP4_256, w, out=iw)
    c >>= 8
    c &= mask
    return c


def filter_quads(padded: PaddedLevels, s, t, levels, bound=None, scratch=None) -> np.ndarray:
    """:func:`sample_packed` (LINEAR, REPEAT, power-of-two levels) for samples grouped in quads.

    Parameters
    ----------
    padded : PaddedLevels
        Holds every level in ``levels``.
    s, t : numpy.ndarray
        float32 coordinates of the samples, e.g. (2, 2, rows, cols) planes of
        quad corners (contiguous planes are fastest); the per-quad shape
        (``levels.shape[1:]``) must match their trailing axes.
    levels : numpy.ndarray
        (K, ...) int: ``K`` absolute levels per quad (two for a mip blend),
        each filtered at every sample of its quad.
    bound : float, optional
        An upper bound of ``|s|`` and ``|t|`` (NaN when a coordinate is NaN);
        computed when not given.
    scratch : dict, optional
        Reused buffers (keyed by shape and role), so that repeated calls on
        blocks of one size allocate nothing.

    Returns
    -------
    numpy.ndarray
        ``(K,) + s.shape`` uint64 filtered texels in 16-bit lanes, equal to
        :func:`sample_packed`'s (and :func:`sample_level`'s) for each sample
        on each of its levels. A view of a ``scratch`` buffer when
        ``scratch`` is given.
    """
    levels = np.asarray(levels, np.intp)
    k = levels.shape[0]
    # per-quad operands broadcast over the sample axes that precede the quad axes
    lq = levels.reshape((k,) + (1,) * (s.ndim - levels.ndim + 1) + levels.shape[1:])
    shape = (k,) + s.shape
    scratch = {} if scratch is None else scratch

    def buf(role, dtype, lead=()):
        key = (role, shape)
        b = scratch.get(key)
        if b is None:
            b = scratch[key] = np.empty(lead + shape, dtype)
        return b

    # per-quad table entries (np.take of 1-D tables: contiguous results)
    hs, ws = padded.scales[0].take(lq), padded.scales[1].take(lq)
    if bound is None:
        bound = max(float(np.max(np.abs(s))), float(np.max(np.abs(t))))
    # every |fl(u * S*256)| < 2^21 (False for NaN): the magic-number rounding is exact
    fast = padded.small and bound * max(float(hs.max()), float(ws.max())) < _FAST_LIMIT
    w32 = buf("w32", np.int32)
    wy, iwy = buf("wy", np.uint64), buf("iwy", np.uint64)
    wx, iwx = buf("wx", np.uint64), buf("iwx", np.uint64)
    y = _repeat_axis(np.multiply(t, hs, out=buf("fy", F32)), padded.masks[0].take(lq), fast, w32, wy, iwy)
    x = _repeat_axis(np.multiply(s, ws, out=buf("fx", F32)), padded.masks[1].take(lq), fast, w32, wx, iwx)
    # flat index of the first tap: (row0 + y) * pitch + x (int32, far below
    # 2^31), widened once for the gathers
    y += padded.row0.take(lq)
    y *= np.int32(padded.pitch)
    y += x
    idx = buf("idx", np.int64)
    np.copyto(idx, y)
    t00, t01, t10, t11 = padded.taps
    left, right = buf("left", np.uint64, (2,)), buf("right", np.uint64, (2,))
    # (the indices are in range: mode="wrap" changes nothing, and is the fastest)
    t00.take(idx, out=left[0], mode="wrap")
    t10.take(idx, out=left[1], mode="wrap")
    t01.take(idx, out=right[0], mode="wrap")
    t11.take(idx, out=right[1], mode="wrap")
    u16 = np.uint16
    # top and bottom rows with weight wx, then the two with weight wy
    rows = lerp16_into(left.view(u16), right.view(u16), wx.view(u16), iwx.view(u16))
    lerp16_into(rows[0], rows[1], wy.view(u16), iwy.view(u16))
    return left[0]
