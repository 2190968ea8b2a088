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

* ``textureGrad`` (8.14.1): eq. 8.7 with the given ``dP/dx``, ``dP/dy`` in
  place of the window derivatives; a shader ``bias`` (``texture(.., bias)``)
  is added to ``bias_texobj`` (and the unit's ``TEXTURE_LOD_BIAS``, compatibility
  profile) inside the clamp of eq. 8.5;
* cube maps (8.13, 8.14.1): the derivatives are those of the face
  coordinates ``s = (sc / |ma| + 1) / 2``, ``t = (tc / |ma| + 1) / 2`` of the
  sample's own face, by the chain rule from the direction's derivatives
  (:func:`cube_face_derivatives`), times the face size;
* anisotropy (implementation-defined in GL 4.6, 8.14.1): the
  EXT_texture_filter_anisotropic reference, :func:`aniso_ext`.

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
           "cube_face_derivatives", "aniso_ext", "MAX_TEXTURE_LOD_BIAS"]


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


def adjust_lambda(lam: np.ndarray, params, shader_bias=0.0, unit_bias=0.0) -> np.ndarray:
    """Bias (clamped to +-MAX_TEXTURE_LOD_BIAS) then MIN_LOD / MAX_LOD (eq. 8.5, 8.6).

    ``bias_texobj`` is the texture's LOD_BIAS plus the unit's ``unit_bias``
    (compatibility profile: both add), ``shader_bias`` the GLSL ``bias``
    argument (scalar or (N,)); their sum is clamped once.
    """
    lam = np.asarray(lam, F64)
    with np.errstate(invalid="ignore"):
        bias = np.clip(float(params.lod_bias) + float(unit_bias) + np.asarray(shader_bias, np.float32).astype(F64),
                       -MAX_TEXTURE_LOD_BIAS, MAX_TEXTURE_LOD_BIAS)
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


def cube_face_derivatives(v: np.ndarray, dvdx: np.ndarray, dvdy: np.ndarray):
    """``(ds/dx, dt/dx), (ds/dy, dt/dy)`` of the face coordinates, (N, 2) each, float64.

    ``s = (sc / |ma| + 1) / 2`` on the sample's own face (Table 8.19, major-axis
    ties as :func:`.wrap.cube_faces`), so ``ds = (dsc |ma| - sc d|ma|) / (2 ma^2)``
    with ``sc``, ``tc``, ``|ma|`` linear in the direction.
    """
    from .wrap import cube_faces

    v = np.asarray(v, F64)
    face, _, _ = cube_faces(v)
    # per face: sc, tc, |ma| as rows of coefficients on (x, y, z)
    coef_s = np.array([[0, 0, -1], [0, 0, 1], [1, 0, 0], [1, 0, 0], [1, 0, 0], [-1, 0, 0]], F64)
    coef_t = np.array([[0, -1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1], [0, -1, 0], [0, -1, 0]], F64)
    coef_m = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], F64)
    cs, ct, cm = coef_s[face], coef_t[face], coef_m[face]
    sc, tc, ma = (cs * v).sum(1), (ct * v).sum(1), (cm * v).sum(1)
    out = []
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        for dv in (np.asarray(dvdx, F64), np.asarray(dvdy, F64)):
            dsc, dtc, dma = (cs * dv).sum(1), (ct * dv).sum(1), (cm * dv).sum(1)
            m2 = 2.0 * ma * ma
            out.append(np.stack([(dsc * ma - sc * dma) / m2, (dtc * ma - tc * dma) / m2], 1))
    return out[0], out[1]


def aniso_ext(ddx: np.ndarray, ddy: np.ndarray, max_aniso: float):
    """EXT_texture_filter_anisotropic's reference footprint from texel-space derivatives.

    ``Px = |d(u, v, w)/dx|``, ``Py = |d(u, v, w)/dy|``, ``Pmax = max``, ``Pmin = min``,
    ``N = min(ceil(Pmax / Pmin), maxAniso)`` (``maxAniso`` taken as its floor:
    N counts probes; ``Pmin = 0`` gives ``maxAniso``, ``Pmax = 0`` gives 1) and
    ``lambda' = log2(Pmax / N)``.

    Returns
    -------
    n : numpy.ndarray
        (N,) int64 probe counts.
    lam : numpy.ndarray
        (N,) float64 ``lambda'`` (before bias and clamps).
    along_x : numpy.ndarray
        (N,) bool: the probes step along x (``Px > Py``), else along y.
    """
    ddx, ddy = np.asarray(ddx, F64), np.asarray(ddy, F64)
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        px, py = np.sqrt((ddx * ddx).sum(-1)), np.sqrt((ddy * ddy).sum(-1))
        pmax, pmin = np.maximum(px, py), np.minimum(px, py)
        cap = max(1, int(np.floor(max_aniso)))
        ratio = np.where(pmax == 0, 1.0, np.ceil(pmax / pmin))
        n = np.clip(np.nan_to_num(ratio, nan=1.0, posinf=cap), 1, cap).astype(np.int64)
        lam = np.log2(pmax / n)
    return n, lam, px > py
