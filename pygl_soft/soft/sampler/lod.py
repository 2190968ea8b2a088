"""Level selection for an explicit LOD (``textureLod``), as llvmpipe does it.

Order followed (``lp_build_lod_selector`` / ``lp_build_nearest_mip_level`` /
``lp_build_linear_mip_levels`` in ``gallivm/lp_bld_sample.c``, with the
gallium sampler state from ``st_convert_sampler``):

1. ``lambda = lod + sampler bias``; the bias is quantised to 1/256
   (``util_quantize_lod_bias``) and clamped to +-16 (MAX_TEXTURE_LOD_BIAS).
2. ``min_lod = max(MinLod, 0)``. If ``max_lod < min_lod`` lambda is
   ``min_lod`` (measured: MIN_LOD 2.5 / MAX_LOD -1 samples at 2.5 for every
   lod). If ``min_lod == max_lod`` lambda is that value; otherwise
   ``min(lambda, max_lod)`` only when ``max_lod < 15`` (gallium's
   ``apply_max_lod``) and ``max(lambda, min_lod)`` only when ``min_lod > 0``.
3. Minification iff ``lambda > 0`` (switch-over point 0 for every filter pair).
4. NEAREST mip: ``level = base + round_half_even(lambda)``; LINEAR mip:
   ``level0 = base + floor(lambda)``, ``frac = lambda - floor(lambda)``; below
   the base level both levels are the base with frac 0, at or past the last
   level both are the last with frac 0. No mip filter: the base level.
"""
from __future__ import annotations

import numpy as np

from .filter8 import cvt_i32
from .state import LINEAR, NEAREST, SamplerParams, mip_filter

F32 = np.float32

__all__ = ["select_levels", "level_range"]


def level_range(params: SamplerParams, n_levels: int):
    """(first, last) level indices llvmpipe samples between."""
    first = min(max(int(params.base_level), 0), n_levels - 1)
    last = max(first, min(int(params.max_level), n_levels - 1))
    return first, last


def _quantised_bias(b: float) -> F32:
    # roundf(b * 256) / 256: half away from zero
    q = np.floor(abs(b) * 256.0 + 0.5) / 256.0
    return F32(min(max(np.copysign(q, b), -16.0), 16.0))


def adjust_lambda(lam: np.ndarray, params: SamplerParams) -> np.ndarray:
    """Sampler bias then MIN_LOD/MAX_LOD, as llvmpipe applies them to lambda.

    The bias is quantised to 1/256; the max clamp applies only below 15 and
    the min clamp only above 0; MIN_LOD > MAX_LOD gives MIN_LOD (measured:
    no swap), as does MIN_LOD == MAX_LOD.
    """
    lam = np.asarray(lam, F32)
    bias = _quantised_bias(float(params.lod_bias))
    if bias != 0:
        lam = (lam + bias).astype(F32)
    min_lod = max(float(params.min_lod), 0.0)
    max_lod = float(params.max_lod)
    if max_lod <= min_lod:
        return np.full_like(lam, F32(min_lod))
    if max_lod < 15.0:
        lam = np.minimum(lam, F32(max_lod))
    if min_lod > 0.0:
        lam = np.maximum(lam, F32(min_lod))
    return lam


def select_levels(lod: np.ndarray, params: SamplerParams, n_levels: int):
    """Per-sample minification flag, mip levels and blend weight.

    Parameters
    ----------
    lod : numpy.ndarray
        (N,) float32 explicit LODs.
    params : SamplerParams
    n_levels : int
        Number of levels given (level 0 first).

    Returns
    -------
    is_min : numpy.ndarray of bool
    level0, level1 : numpy.ndarray of int64
        Absolute level indices (equal where no blend is needed).
    frac : numpy.ndarray of float32
        Weight of ``level1`` (0 where there is no blend).
    """
    lam = adjust_lambda(np.asarray(lod, F32), params)
    is_min = lam > 0
    first, last = level_range(params, n_levels)
    mf = mip_filter(params.min_filter)
    n = lam.shape[0]
    zero = np.zeros(n, F32)
    if mf is None:
        lv = np.full(n, first, np.int64)
        return is_min, lv, lv, zero
    with np.errstate(invalid="ignore"):
        if mf == NEAREST:
            lv = np.clip(first + cvt_i32(np.rint(lam)), first, last)
            return is_min, lv, lv, zero
        assert mf == LINEAR
        ip = np.floor(lam)
        frac = (lam - ip).astype(F32)
        l0 = first + cvt_i32(ip)
    low = l0 < first
    high = l0 >= last
    l0 = np.where(low, first, np.where(high, last, l0))
    l1 = np.where(low | high, l0, l0 + 1)
    frac = np.where(low | high, F32(0), frac).astype(F32)
    return is_min, l0, l1, frac
