"""The ``spec`` profile's scale factor, level of detail and level choice (GL 4.6, 8.14.1, 8.14.3).

Everything in float64, as the specification writes it:

* scale factor (eq. 8.7): ``rho = max(sqrt(ux^2 + vx^2 + wx^2), sqrt(uy^2 + vy^2 + wy^2))``
  with ``ux = w_t * ds/dx`` etc. (level-base sizes), one correctly rounded
  ``sqrt``; ``lambda_base = log2(rho)`` (``log2(0) = -inf``);
* ``lambda' = lambda_base + clamp(bias_texobj + bias_shader, -MAX_TEXTURE_LOD_BIAS,
  MAX_TEXTURE_LOD_BIAS)`` (eq. 8.5; MAX_TEXTURE_LOD_BIAS is 16 on Mesa,
  measured with glGetFloatv); for ``textureLod`` ``lambda_base`` is the LOD given;
* ``lambda = clamp(lambda', TEXTURE_MIN_LOD, TEXTURE_MAX_LOD)`` as eq. 8.6 writes
  it piecewise (``> max -> max``, ``< min -> min``); MIN_LOD > MAX_LOD is
  undefined there: that piecewise reading then gives MAX_LOD above it and
  MIN_LOD otherwise;
* magnification iff ``lambda <= c`` with ``c = 0`` (8.14, 8.15);
* levels (8.14.3): ``level_base = BASE_LEVEL``, ``p = floor(log2(maxsize)) + level_base``,
  ``q = min(p, MAX_LEVEL)`` (and the last level given). NEAREST mip filter:
  ``d = level_base`` for ``lambda <= 1/2``, ``ceil(level_base + lambda + 1/2) - 1``
  while ``level_base + lambda <= q + 1/2``, else ``q`` (ties round *down*,
  unlike llvmpipe's round-half-even). LINEAR mip filter: ``d1 = floor(level_base
  + lambda)``, ``d2 = d1 + 1``, weight ``frac(lambda)``; both ``q`` once
  ``level_base + lambda >= q``.

Undefined inputs (the spec gives no answer): a NaN ``lambda`` is taken as
magnification (no comparison with NaN is true, so ``lambda > c`` fails).
"""
from __future__ import annotations

import numpy as np

from ..state import LINEAR, NEAREST, mip_filter

F64 = np.float64

#: glGetFloatv(GL_MAX_TEXTURE_LOD_BIAS) on Mesa 22.3 llvmpipe (measured)
MAX_TEXTURE_LOD_BIAS = 16.0

__all__ = ["scale_factor", "lambda_base", "adjust_lambda", "level_range", "select_levels",
           "MAX_TEXTURE_LOD_BIAS"]


def scale_factor(ddx: np.ndarray, ddy: np.ndarray) -> np.ndarray:
    """``rho`` of eq. 8.7 from (N, k) texel-space derivatives (``du/dx, dv/dx, dw/dx``)."""
    ddx = np.asarray(ddx, F64)
    ddy = np.asarray(ddy, F64)
    with np.errstate(invalid="ignore", over="ignore"):
        return np.maximum(np.sqrt((ddx * ddx).sum(-1)), np.sqrt((ddy * ddy).sum(-1)))


def lambda_base(rho: np.ndarray) -> np.ndarray:
    """``log2(rho)`` in float64 (``-inf`` for ``rho = 0``, NaN stays NaN)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.log2(np.asarray(rho, F64))


def adjust_lambda(lam: np.ndarray, params, shader_bias=0.0) -> np.ndarray:
    """Bias (clamped to +-MAX_TEXTURE_LOD_BIAS) then MIN_LOD / MAX_LOD (eq. 8.5, 8.6)."""
    lam = np.asarray(lam, F64)
    bias = np.clip(float(params.lod_bias) + np.asarray(shader_bias, F64), -MAX_TEXTURE_LOD_BIAS,
                   MAX_TEXTURE_LOD_BIAS)
    with np.errstate(invalid="ignore"):
        lam = lam + bias
        lo, hi = float(params.min_lod), float(params.max_lod)
        return np.where(lam > hi, hi, np.where(lam < lo, lo, lam))


def level_range(params, n_levels: int, base_size) -> tuple:
    """``(level_base, q)`` of 8.14.3; ``base_size`` the level-base image's filtered sizes."""
    base = int(params.base_level)
    maxsize = max(int(s) for s in base_size)
    p = int(np.floor(np.log2(maxsize))) + base
    q = min(p, int(params.max_level), n_levels - 1)
    return base, max(q, base)


def select_levels(lam: np.ndarray, params, n_levels: int, base_size):
    """Per-sample ``(is_min, d1, d2, weight_of_d2)``; weights float64.

    Parameters
    ----------
    lam : numpy.ndarray
        (N,) float64 ``lambda`` after :func:`adjust_lambda`.
    params : SamplerParams
    n_levels : int
        Levels given, level 0 first.
    base_size : sequence of int
        The level-base image's sizes (x first, layers excluded).
    """
    lam = np.asarray(lam, F64)
    n = lam.shape[0]
    with np.errstate(invalid="ignore"):
        is_min = lam > 0.0  # c = 0; NaN -> magnified
    base, q = level_range(params, n_levels, base_size)
    zero = np.zeros(n, F64)
    mf = mip_filter(params.min_filter)
    lv_base = np.full(n, base, np.int64)
    if mf is None:
        return is_min, lv_base, lv_base, zero
    # only minified samples use the mip levels; lam > 0 there (finite or +inf).
    # The formulas are evaluated relative to level_base (an integer), so that
    # nothing rounds: ceil(base + lam + 1/2) - 1 = base + ceil(lam - 1/2) and
    # floor(base + lam) = base + floor(lam), with lam - 1/2 exact (Sterbenz /
    # ulp(lam) <= 1/2 for every lam below 2^52; larger ones are past q anyway).
    top = q - base
    lam = np.where(is_min, lam, 0.0)
    big = lam >= top  # also +inf
    lam_s = np.where(big, 0.0, lam)
    if mf == NEAREST:
        d = np.where(lam <= 0.5, base, np.where(lam <= top + 0.5, base + np.ceil(np.where(big, top, lam_s) - 0.5), q))
        d = np.where(is_min, d, base).astype(np.int64)
        return is_min, d, d, zero
    assert mf == LINEAR
    d1 = np.where(big, q, base + np.floor(lam_s)).astype(np.int64)
    d2 = np.where(big, q, d1 + 1)
    fl = np.where(is_min & ~big, lam_s - np.floor(lam_s), 0.0)
    d1 = np.where(is_min, d1, base)
    d2 = np.where(is_min, d2, base)
    return is_min, d1, d2, fl
