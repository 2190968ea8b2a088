"""llvmpipe's float ("SoA") linear filter, as the mipmap blit uses it.

Every format that does not fit 8-bit unorm (and every sRGB format) is
filtered in float32 by ``lp_build_sample_image_linear``
(``lp_bld_sample_soa.c``).  Per axis, CLAMP_TO_EDGE::

    x  = max(min(fl(u * S), S) - 0.5, 0);  i0 = floor(x);  w = x - i0
    i1 = min(i0 + 1, S - 1)

and each lerp is one fused multiply-add ``fma(w, b - a, a)`` (the JIT targets
the host CPU, which has FMA), x, then y, then z.  The JIT runs with
denormals-are-zero and flush-to-zero: denormal texels read as (signed) zero
and denormal results are flushed (measured: (1e-39 + 1e-45) / 2 gives 0,
(1.5e-38 + 1e-38) / 2 gives 0).  NaNs follow x86 rules with a measured
operand priority (``b`` before ``a`` in ``b - a``, the difference before
``a`` in the fma; inf - inf gives the default NaN 0xFFC00000).  Measured
exact on RGBA32F / R32F / RG32F / RGB32F (also on random bit patterns:
NaNs, infinities, denormals), the half, unorm16, snorm, RGB10_A2,
R11F_G11F_B10F, depth and sRGB formats, 2D sizes 1x9 .. 256x256, 1D,
arrays, cube faces and 3D.
"""
from __future__ import annotations

import numpy as np

F32 = np.float32

__all__ = ["fma_f32", "flush_denormals", "axis_taps", "filter_level"]


def fma_f32(a, b, c) -> np.ndarray:
    """Correctly rounded float32 ``a * b + c`` (one rounding, as ``vfmadd``).

    The float64 product of two float32 values is exact; the float64 sum is
    made round-to-odd (TwoSum error term), so the final float32 rounding
    cannot double-round.
    """
    with np.errstate(invalid="ignore", over="ignore"):
        p = np.asarray(a, F32).astype(np.float64) * np.asarray(b, F32).astype(np.float64)
        c = np.asarray(c, F32).astype(np.float64)
        s = p + c
        bb = s - p
        err = (p - (s - bb)) + (c - bb)
        even = (s.view(np.int64) & 1) == 0
        fix = np.isfinite(s) & (err != 0) & even
        s = np.where(fix, np.nextafter(s, np.where(err > 0, np.inf, -np.inf)), s)
        return s.astype(F32)


def flush_denormals(x: np.ndarray) -> np.ndarray:
    """DAZ/FTZ: denormal float32 values become zero of the same sign."""
    out = np.array(x, F32)
    bits = out.view(np.uint32)
    # a zero exponent field is a zero or a denormal: keep only the sign bit
    tiny = (bits & np.uint32(0x7F800000)) == 0
    if tiny.any():
        bits[tiny] &= np.uint32(0x80000000)
    return out


def axis_taps(u: np.ndarray, size: int):
    """Texel indices and float weight of a LINEAR, CLAMP_TO_EDGE axis."""
    x = np.minimum((u.astype(F32) * F32(size)).astype(F32), F32(size))
    x = np.maximum((x - F32(0.5)).astype(F32), F32(0))
    fl = np.floor(x)
    i0 = fl.astype(np.int64)
    return np.minimum(i0, size - 1), np.minimum(i0 + 1, size - 1), (x - fl).astype(F32)


_DEFAULT_NAN = np.array([0xFFC00000], np.uint32).view(F32)[0]  # x86 "real indefinite"


def _nan_pick(first, second, result):
    """x86 NaN propagation: the first NaN operand, quietened; a new NaN is
    the default NaN.  (numpy may swap commutative operands, so the choice is
    made here rather than left to the arithmetic.)"""
    quiet = lambda v: (v.view(np.uint32) | np.uint32(0x00400000)).view(F32)  # noqa: E731
    out = np.where(np.isnan(result), _DEFAULT_NAN, result)
    out = np.where(np.isnan(second), quiet(second), out)
    return np.where(np.isnan(first), quiet(first), out).astype(F32)


def _lerp(a, b, w):
    """``fma(w, b - a, a)``; measured NaN priority: b over a in the
    subtraction, the difference over ``a`` in the fma."""
    a, b = np.broadcast_arrays(a, b)
    with np.errstate(invalid="ignore", over="ignore"):
        d = flush_denormals(_nan_pick(b, a, (b - a).astype(F32)))
        return flush_denormals(_nan_pick(d, a, fma_f32(w, d, a)))


def filter_level(src: np.ndarray, s, t, r=None) -> np.ndarray:
    """Bilinear (per layer) or trilinear float32 samples.

    Parameters
    ----------
    src : numpy.ndarray
        (depth, height, width, channels) float32 texels.
    s, t : numpy.ndarray
        float32 (m, n) coordinates of the destination pixels.
    r : numpy.ndarray, optional
        float32 (p,) slice coordinates for a 3D blit; without it every
        layer is filtered on its own.

    Returns
    -------
    numpy.ndarray
        float32 (layers or p, m, n, channels).
    """
    D, H, W = src.shape[:3]
    src = flush_denormals(src)
    x0, x1, wx = axis_taps(s, W)
    y0, y1, wy = axis_taps(t, H)
    wx, wy = wx[None, ..., None], wy[None, ..., None]

    def bilinear(sl):
        top = _lerp(sl[:, y0, x0], sl[:, y0, x1], wx)
        bottom = _lerp(sl[:, y1, x0], sl[:, y1, x1], wx)
        return _lerp(top, bottom, wy)

    if r is None:
        return bilinear(src)
    z0, z1, wz = axis_taps(r, D)
    return _lerp(bilinear(src[z0]), bilinear(src[z1]), wz[:, None, None, None])
