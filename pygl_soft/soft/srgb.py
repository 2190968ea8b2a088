"""llvmpipe's sRGB conversions (``gallivm/lp_bld_format_srgb.c``), bit for bit.

Decode (texel fetch, ``lp_build_srgb_to_linear``, 8-bit codes ``c``)::

    c <= 15 :  c * fl(1 / (12.6 * 255))
    else    :  fma(fma(c*c, k3, k1), c, fma(c*c, k2, k0))     (lp_build_polynomial)

with k0 = 0.0023, k1 = 0.0030/255, k2 = 0.6935/255**2, k3 = 0.3012/255**3
(each a float expression rounded to float32).

Encode (render-target store, ``lp_build_linear_to_srgb``, 8-bit)::

    x = clamp(v, 0, 1);  x05 = x * rsqrtps(x);  x0375 = rsqrtps(rsqrtps(x05 * x))
    y = a * x0375 + fma(b, x05, c)        (x > 0.0031308)
    y = x * fl(12.92 * 255)               (x <= 0.0031308)
    code = round_half_even(y)

``rsqrtps`` is the bare approximate instruction (``lp_build_fast_rsqrt``); its
table is in :mod:`pygl_soft.soft._rsqrtps`.  Alpha is not converted: it is
stored as ``round_half_even(fl(clamp(a) * 255))`` (``lp_build_float_to_srgb_packed``).

Measured: every pair (a, b) of codes averaged at weight 1/2 (65,536 pairs)
and full SRGB8 / SRGB8_ALPHA8 mipmap chains on 7 sizes: 100%; with an exact
reciprocal square root instead of the table, 98.7% of the pairs.
"""
from __future__ import annotations

import numpy as np

from ._rsqrtps import TABLE
from .linearf import fma_f32 as _fma

F32 = np.float32

__all__ = ["rsqrtps", "srgb_to_linear", "linear_to_srgb"]

_K0 = F32(0.0023)
_K1 = F32(F32(0.0030) / F32(255.0))
_K2 = F32(F32(0.6935) / F32(F32(255.0) * F32(255.0)))
_K3 = F32(F32(0.3012) / F32(F32(F32(255.0) * F32(255.0)) * F32(255.0)))
_LIN_DEC = F32(F32(1.0) / F32(F32(12.6) * F32(255.0)))
# The C source multiplies float constants by the double 1.0622, then rounds.
_A = F32(np.float64(F32(0.675)) * 1.0622 * 255.0)
_B = F32(np.float64(F32(0.325)) * 1.0622 * 255.0)
_C = F32(F32(-0.0620) * F32(255.0))
_LIN_ENC = F32(F32(12.92) * F32(255.0))
_THRESH = F32(0.0031308)


def rsqrtps(x) -> np.ndarray:
    """x86 ``rsqrtps`` of non-negative float32 values (zero and denormals give inf).

    Parameters
    ----------
    x : array_like
        float32 values >= 0.
    """
    bits = np.asarray(x, F32).view(np.uint32).astype(np.int64)
    e = ((bits >> 23) & 0xFF) - 127
    parity = e & 1
    entry = TABLE[(parity << 10) | ((bits & 0x7FFFFF) >> 13)]
    # rsqrt(m * 4**k) = rsqrt(m) / 2**k, m in [1, 4): table values are in [0.5, 1).
    k = (e - parity) // 2
    out = (((126 - k) << 23) | (entry << 11)).astype(np.uint32).view(F32)
    return np.where(bits < 0x00800000, F32(np.inf), out).astype(F32)


def srgb_to_linear(codes) -> np.ndarray:
    """Decode 8-bit sRGB codes to linear float32 as llvmpipe's sampler does."""
    c = np.asarray(codes).astype(F32)
    c2 = (c * c).astype(F32)
    poly = _fma(_fma(c2, _K3, _K1), c, _fma(c2, _K2, _K0))
    return np.where(c <= F32(15), (c * _LIN_DEC).astype(F32), poly).astype(F32)


def linear_to_srgb(v) -> np.ndarray:
    """Encode linear float32 values to 8-bit sRGB codes as llvmpipe's store does."""
    v = np.asarray(v, F32)
    x = np.where(np.isnan(v), F32(0), np.clip(v, F32(0), F32(1))).astype(F32)
    with np.errstate(invalid="ignore", over="ignore"):
        x05 = (x * rsqrtps(x)).astype(F32)  # NaN at 0: the linear branch is taken there
        x0375 = rsqrtps(rsqrtps((x05 * x).astype(F32)))
        power = ((_A * x0375).astype(F32) + _fma(_B, x05, _C)).astype(F32)
        y = np.where(x <= _THRESH, (x * _LIN_ENC).astype(F32), power)
    return np.rint(y).astype(np.int64)
