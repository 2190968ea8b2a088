"""Level selection for an explicit LOD (``textureLod``), as llvmpipe does it.

Order followed (``lp_build_lod_selector`` / ``lp_build_nearest_mip_level`` /
``lp_build_linear_mip_levels`` in ``gallivm/lp_bld_sample.c``, with the
gallium sampler state from ``st_convert_sampler``):

1. ``lambda = lod + sampler bias``; the bias is quantised to 1/256
   (``util_quantize_lod_bias``) and clamped to +-16 (MAX_TEXTURE_LOD_BIAS).
2. ``min_lod = max(MinLod, 0)``. If ``min_lod == max_lod`` lambda is that
   value; otherwise ``minps(lambda, max_lod)`` only when ``max_lod < 15``
   (gallium's ``apply_max_lod``), then ``maxps(lambda, min_lod)`` only when
   ``min_lod > 0`` (so MIN_LOD 2.5 / MAX_LOD -1 samples at 2.5 for every
   lod: measured; a NaN lambda becomes the bound).
3. Minification iff ``lambda > 0``, an unordered compare (NaN minifies:
   measured); switch-over point 0 for every filter pair.
4. NEAREST mip: ``level = base + round_half_even(lambda)``; LINEAR mip:
   ``level0 = base + floor(lambda)``, ``frac = lambda - floor(lambda)``; below
   the base level both levels are the base with frac 0, at or past the last
   level both are the last with frac 0. No mip filter: the base level.
"""
from __future__ import annotations

import numpy as np

from ..linearf import flush_denormals
from .state import SamplerParams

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

    The bias is quantised to 1/256; MIN_LOD == MAX_LOD (MIN_LOD taken as
    ``max(MIN_LOD, 0)``) forces lambda to that value; otherwise the max
    clamp applies only below 15 and the min clamp only above 0, in that
    order, with x86 ``minps`` / ``maxps`` semantics (a NaN lambda becomes
    the bound; measured). MIN_LOD > MAX_LOD thus gives MIN_LOD when
    MIN_LOD > 0 (measured: no swap).
    """
    lam = np.asarray(lam, F32)
    bias = _quantised_bias(float(params.lod_bias))
    if bias != 0:
        lam = (lam + bias).astype(F32)
    min_lod = F32(max(float(params.min_lod), 0.0))
    max_lod = F32(params.max_lod)
    if max_lod == min_lod:
        return np.full_like(lam, min_lod)
    if max_lod < 15.0:
        lam = np.where(lam < max_lod, lam, max_lod).astype(F32)
    if min_lod > 0.0:
        lam = np.where(lam > min_lod, lam, min_lod).astype(F32)
    return lam


def select_levels(lod: np.ndarray, params: SamplerParams, n_levels: int):
    """Per-sample minification flag, mip levels and blend weight.

    The rules of :func:`.derivs.select_lod` for an explicit LOD (one
    implementation): bias, clamps, an unordered ``lambda > 0`` (NaN
    minifies), level choice with x86 float-to-int conversion.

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
    from .derivs import select_lod  # derivs imports sample_nd, which imports this module

    lod = flush_denormals(np.asarray(lod, F32).reshape(-1))
    return select_lod(None, False, params, n_levels, explicit_lod=lod)
