"""llvmpipe's 8-bit "AoS" linear filter, as the mipmap blit uses it.

The blit samples with LINEAR min/mag filters, CLAMP_TO_EDGE and one level, so
for formats that fit 8-bit unorm (``util_format_fits_8unorm``: unorm, every
channel <= 8 bits, not sRGB) ``lp_build_sample_soa_code`` takes the AoS path
(``lp_bld_sample_aos.c``): texels are expanded to 8 bits, coordinates become
8.8 fixed point and each lerp is an integer operation re-quantised to 8 bits.

Per axis (``lp_build_sample_wrap_linear_int``, CLAMP_TO_EDGE)::

    c  = round_half_even(fl(u * fl(S * 256))) - 128
    i0 = c >> 8;  w = c & 255;  i1 = clamp(i0 + 1);  i0 = clamp(i0)

and each lerp is ``a + ((w * (b - a) + 128) >> 8)`` (``lp_build_lerp`` with
pre-scaled weights), x first, then y, then z.  Measured exact on RGBA8 for
2D sizes 1x9 .. 255x129, 1D, 1D/2D arrays, cube faces and 3D sizes up to
16x16x5, and on every other fits-8unorm format listed in
``pygl_soft.soft.rtstore``.
"""
from __future__ import annotations

import numpy as np

__all__ = ["axis_taps", "filter_level"]


def axis_taps(u: np.ndarray, size: int):
    """Texel indices and 8-bit weight of a LINEAR, CLAMP_TO_EDGE axis.

    Parameters
    ----------
    u : numpy.ndarray
        Normalised float32 coordinates.
    size : int
        Source size along the axis.

    Returns
    -------
    i0, i1, w : numpy.ndarray
        int64 texel indices and weights in 0..255 (weight of ``i1``).
    """
    scaled = (u.astype(np.float32) * np.float32(size * 256)).astype(np.float32)
    c = np.rint(scaled).astype(np.int64) - 128
    i0 = c >> 8
    w = c & 255
    return np.clip(i0, 0, size - 1), np.clip(i0 + 1, 0, size - 1), w


def _lerp(a, b, w):
    return a + ((w * (b - a) + 128) >> 8)


def filter_level(src: np.ndarray, s, t, r=None) -> np.ndarray:
    """Bilinear (per layer) or trilinear samples of 8-bit texels.

    Parameters
    ----------
    src : numpy.ndarray
        (depth, height, width, channels) integer texels in 0..255.
    s, t : numpy.ndarray
        float32 (m, n) coordinates of the destination pixels.
    r : numpy.ndarray, optional
        float32 (p,) slice coordinates for a 3D blit; without it every
        layer of ``src`` is filtered on its own.

    Returns
    -------
    numpy.ndarray
        int64 (layers or p, m, n, channels) results in 0..255.
    """
    D, H, W = src.shape[:3]
    src = src.astype(np.int64)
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
