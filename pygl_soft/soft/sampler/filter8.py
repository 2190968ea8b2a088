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
"""
from __future__ import annotations

import numpy as np

from .state import LINEAR, REPEAT

F32 = np.float32
_ONE_MINUS = F32(1.0) - F32(2.0 ** -24)

__all__ = ["nearest_taps", "linear_taps", "lerp8", "sample_level", "cvt_i32"]

_I32_MIN = -(2 ** 31)


def cvt_i32(x: np.ndarray) -> np.ndarray:
    """x86 float-to-int32 (``cvtps2dq`` / ``cvttps2dq`` after rounding): values
    outside the int32 range (and NaN) give the "integer indefinite" INT32_MIN.
    ``x`` must already be integral; returns int64."""
    with np.errstate(invalid="ignore"):
        ok = np.abs(x) < F32(2.0 ** 31)
        return np.where(ok, np.where(ok, x, 0).astype(np.int64), _I32_MIN)


def _wrap_i32(v: np.ndarray) -> np.ndarray:
    """int64 -> the same value wrapped to int32 (two's complement), as int64."""
    return ((v + 2 ** 31) & 0xFFFFFFFF) - 2 ** 31


def nearest_taps(u: np.ndarray, size: int, wrap: int, pot: bool) -> np.ndarray:
    """Texel index of a NEAREST axis (int64)."""
    u = u.astype(F32)
    if wrap == REPEAT and not pot:
        fr = np.minimum((u - np.floor(u)).astype(F32), _ONE_MINUS)
        return cvt_i32(np.trunc((fr * F32(size)).astype(F32)))
    i = cvt_i32(np.floor((u * F32(size)).astype(F32)))
    if wrap == REPEAT:
        return i & (size - 1)
    return np.clip(i, 0, size - 1)


def linear_taps(u: np.ndarray, size: int, wrap: int, pot: bool):
    """(i0, i1, w) of a LINEAR axis: int64 indices and 8-bit weight of ``i1``."""
    u = u.astype(F32)
    if wrap == REPEAT and not pot:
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
