"""Level of detail for ``texture()``, ``texture(.., bias)``, ``textureGrad`` and ``textureLod``: any non-cube target.

The all-target entry :func:`sample_nd_implicit` computes llvmpipe's level
selection and hands it to :func:`.sample_nd.sample_nd` (``sel=``), which
does the filtering. Followed (Mesa 22.3, ``gallivm/lp_bld_sample.c``
``lp_build_rho`` / ``lp_build_lod_selector`` / ``lp_build_nearest_mip_level``
/ ``lp_build_linear_mip_levels``; ``lp_bld_sample_soa.c``
``lp_build_sample_soa_code``, ``lp_build_sample_common``), and measured:

Derivatives
    Implicit (``texture()``): per 2x2 quad, ``ddx = TR - TL``, ``ddy = BL - TL``
    (:mod:`.implicit`); only the filtered coordinates (s; s, t; s, t, r), never
    an array layer. Explicit (``textureGrad``): each pixel its own ``dPdx``,
    ``dPdy`` (measured per pixel, 100% on random gradients).
rho (default flags: exact rho, no brilinear)
    dims > 1: ``rho^2 = max(fl(fl(W*dx_s)^2 + fl(H*dx_t)^2 (+ fl(D*dx_r)^2)), same for y)``;
    1D (and 1D arrays): ``rho = max(|dx_s|, |dy_s|) * W``, not squared.
    ``max`` is x86 ``maxps``: ``a > b ? a : b`` (a NaN first operand gives
    the second; measured). W, H, D: ``max(1, size0 >> BASE_LEVEL)``.
    Explicit gradients only: an infinite or NaN rho becomes 0 (so gradients
    that overflow select the base level, magnified; measured).
lambda
    No shader bias, no sampler bias, no MIN/MAX_LOD clamp and a NEAREST or no
    mip filter: the integer level comes from exponent bits
    (``lp_build_ilog2_sqrt`` for rho^2, ``lp_build_ilog2`` = exponent of
    ``rho * fl(sqrt 2)`` for 1D) and minification is ``rho > 1``. Otherwise
    ``lambda = 0.5 * fast_log2(rho^2)`` (1D squares rho first; a NaN or
    infinite rho^2 gives about 64, the last level), ``+ shader
    bias`` (per pixel, not per quad: measured), ``+ (q(TEXTURE_LOD_BIAS) +
    q(unit LOD bias))`` where ``q`` clamps to +-16 and rounds to 1/256 (so
    the two together reach +-32: measured), then ``minps(lambda, MAX_LOD)``
    if MAX_LOD < 15 and ``maxps(lambda, MIN_LOD)`` if MIN_LOD > 0 (MIN_LOD is
    stored as ``max(MIN_LOD, 0)``); MIN_LOD == MAX_LOD forces lambda =
    MIN_LOD. These clamps and the "forced" case exist only when the min
    filter has mipmaps or differs from the mag filter.
levels
    Minification iff ``lambda > 0`` (``rho > 1`` on the exponent path), an
    unordered compare: NaN minifies (measured). NEAREST mip: ``first + iround(lambda)``
    clamped; LINEAR: ``first + ifloor(lambda)``, frac ``lambda - floor``,
    both clamped with frac 0 outside (x86 conversion: lambda past the int32
    range or NaN gives INT_MIN, i.e. the base level). A view whose last level
    is 0 (one level) drops the mip filter (``level_zero_only``) when MAX_LOD > 0.
Per pixel or per quad
    ``texture()`` without bias has one LOD per quad, so llvmpipe keeps its
    8-bit AoS path even with different min and mag filters, choosing per
    quad; bias, gradients and explicit LOD are per pixel and take the AoS
    path only when the min and mag image filters agree.
Anisotropy
    GL_TEXTURE_MAX_ANISOTROPY >= 2 switches llvmpipe 22.3 to its elliptical
    (EWA) filter (``lp_build_sample_aniso``) for every call; see
    :mod:`.aniso`. llvmpipe crashes on 1D / 1D-array textures with
    anisotropy (measured); they are sampled isotropically here.
"""
from __future__ import annotations

import dataclasses

import numpy as np

from ..linearf import flush_denormals
from .filter8 import cvt_i32
from .implicit import fast_log2
from .lod import _quantised_bias, level_range
from .sample2d import fragment_groups
from .sample_nd import TARGET_DIMS, _split_params, incomplete_result, sample_nd
from .state import CLAMP_TO_EDGE, NEAREST, REPEAT, SamplerParams, image_filter, mip_filter
from .texels import fits_8unorm

F32 = np.float32

__all__ = ["sample_nd_implicit", "quad_derivatives", "compute_rho", "select_lod", "split_params_aniso",
           "unit_bias_total"]

#: PIPE_MAX_TEXTURE_LEVELS - 1: gallium applies MAX_LOD only below this
_MAX_LOD_LIMIT = 15.0


def _maxps(a, b):
    """x86 ``maxps``: ``a > b ? a : b`` (a NaN in either gives ``b``)."""
    return np.where(a > b, a, b).astype(F32)


def _minps(a, b):
    """x86 ``minps``: ``a < b ? a : b`` (a NaN in either gives ``b``)."""
    return np.where(a < b, a, b).astype(F32)


def _f(x):
    """float32 result under FTZ (denormal results are flushed to zero)."""
    return flush_denormals(np.asarray(x, F32))


def split_params_aniso(params):
    """(SamplerParams, wrap_r, swizzle, max_anisotropy) from a SamplerParams or a dict.

    ``max_anisotropy`` is GL_TEXTURE_MAX_ANISOTROPY (default 1); Mesa clamps
    it to 16 and gallium keeps it in a 5-bit unsigned field, so it is
    truncated (:func:`.aniso.effective_anisotropy`).
    """
    aniso = 1.0
    if not isinstance(params, SamplerParams):
        params = dict(params)
        aniso = float(params.pop("max_anisotropy", 1.0))
    p, wrap_r, swizzle = _split_params(params)
    return p, wrap_r, swizzle, float(int(min(aniso, 16.0)))


def unit_bias_total(sampler_bias: float, unit_bias: float) -> F32:
    """The gallium sampler's lod_bias: ``q(sampler) + q(unit)`` (st_convert_sampler).

    Each term is clamped to +-16 and rounded to 1/256 on its own
    (``util_quantize_lod_bias``, samplerobj.c / texenv.c); the sum is not
    clamped again (measured: 16 + 16 selects 32 levels up).
    """
    return F32(_quantised_bias(float(sampler_bias)) + _quantised_bias(float(unit_bias)))


def quad_derivatives(coords: np.ndarray, width: int = 256):
    """Per-quad ``(ddx, ddy)`` of fragment-ordered coordinates, expanded to every sample.

    Parameters
    ----------
    coords : numpy.ndarray
        (N, k) float32, sample ``i`` at pixel ``(i % width, i // width)``;
        N a multiple of ``2 * width``.
    width : int
        Framebuffer width (even).

    Returns
    -------
    ddx, ddy : numpy.ndarray
        (N, k) float32: ``TR - TL`` and ``BL - TL`` of the sample's quad
        (flushed to zero when denormal, as the JIT's FTZ does).
    """
    c = flush_denormals(np.asarray(coords, F32))
    n, k = c.shape
    if n % (2 * width):
        raise ValueError("implicit LOD: coords must fill whole rows of 2x2 quads")
    g = c.reshape(-1, width, k)
    tl = g[0::2, 0::2]
    ddx = _f(g[0::2, 1::2] - tl)
    ddy = _f(g[1::2, 0::2] - tl)

    def expand(q):
        h2, w2 = q.shape[:2]
        return np.broadcast_to(q[:, None, :, None], (h2, 2, w2, 2, k)).reshape(n, k)

    return expand(ddx), expand(ddy)


def compute_rho(ddx, ddy, size, dims: int, explicit: bool):
    """llvmpipe's rho per sample: ``(rho, squared)``.

    Parameters
    ----------
    ddx, ddy : numpy.ndarray
        (N, >= dims) float32 derivatives of the filtered coordinates.
    size : sequence of int
        The base level's size, x first (``dims`` entries used).
    dims : int
        Filtered dimensions (1, 2 or 3).
    explicit : bool
        Gradients from the shader (``textureGrad``): an infinite / NaN rho
        becomes 0.

    Returns
    -------
    rho : numpy.ndarray
        (N,) float32, rho^2 when ``squared`` (dims > 1) else rho.
    squared : bool
    """
    ddx = flush_denormals(np.asarray(ddx, F32))
    ddy = flush_denormals(np.asarray(ddy, F32))
    with np.errstate(over="ignore", invalid="ignore"):
        if dims == 1:
            rho = _f(_maxps(np.abs(ddx[:, 0]), np.abs(ddy[:, 0])) * F32(size[0]))
            squared = False
        else:
            dim = np.asarray(size[:dims], F32)

            def length2(d):
                v = _f(d[:, :dims] * dim)
                v = _f(v * v)
                acc = v[:, 0]
                for a in range(1, dims):
                    acc = _f(acc + v[:, a])
                return acc

            rho = _maxps(length2(ddx), length2(ddy))
            squared = True
        if explicit:
            rho = np.where(np.isfinite(rho), rho, F32(0)).astype(F32)
    return rho, squared


def _exponent(x):
    """Unbiased exponent field of float32 ``x`` (int64), as ``lp_build_extract_exponent``."""
    return ((np.asarray(x, F32).view(np.uint32) >> 23) & 0xFF).astype(np.int64) - 127


def select_lod(rho, squared: bool, params: SamplerParams, n_levels: int, *, shader_bias=None,
               explicit_lod=None, unit_bias: float = 0.0, aniso: bool = False):
    """``lp_build_lod_selector`` + the mip level choice: (is_min, level0, level1, frac).

    Parameters
    ----------
    rho : numpy.ndarray or None
        (N,) from :func:`compute_rho` (ignored with ``explicit_lod``).
    squared : bool
    params : SamplerParams
    n_levels : int
        Levels given (level 0 first).
    shader_bias : numpy.ndarray, optional
        (N,) float32 GLSL bias argument.
    explicit_lod : numpy.ndarray, optional
        (N,) float32 ``textureLod`` LOD.
    unit_bias : float
        The texture unit's GL_TEXTURE_LOD_BIAS.
    aniso : bool
        GL_TEXTURE_MAX_ANISOTROPY > 1 (``rho`` is then pmin^2; the level is
        ``trunc(lambda)``, one level, no blend).

    Returns
    -------
    is_min : numpy.ndarray of bool
    level0, level1 : numpy.ndarray of int64
    frac : numpy.ndarray of float32
    """
    first, last = level_range(params, n_levels)
    mf = mip_filter(params.min_filter)
    minf, magf = image_filter(params.min_filter), image_filter(params.mag_filter)
    n = (explicit_lod if explicit_lod is not None else rho).shape[0]
    zero = np.zeros(n, F32)
    bias = unit_bias_total(params.lod_bias, unit_bias)
    min_lod = F32(max(float(params.min_lod), 0.0))   # gallium keeps MIN_LOD >= 0
    max_lod = F32(params.max_lod)
    # lp_sampler_static_sampler_state: the clamps exist only for mipmapped or min != mag
    clamps = mf is not None or minf != magf
    lod_equal = clamps and min_lod == max_lod
    apply_min = clamps and not lod_equal and min_lod > 0
    apply_max = clamps and not lod_equal and max_lod < _MAX_LOD_LIMIT
    # level_zero_only (view's last level 0) with MAX_LOD > 0 drops the mip filter
    if last == 0 and max_lod > 0:
        mf = None
    if mf is None and minf == magf:
        # no LOD at all (lp_build_sample_common): the base level (also with anisotropy)
        lv = np.full(n, first, np.int64)
        return np.zeros(n, bool), lv, lv, zero

    with np.errstate(invalid="ignore", over="ignore"):
        if lod_equal:
            lam = np.full(n, min_lod, F32)
        else:
            if explicit_lod is not None:
                lam = flush_denormals(np.asarray(explicit_lod, F32))
            else:
                rho = np.asarray(rho, F32)
                simple = (shader_bias is None and not aniso and bias == 0 and not apply_max and not apply_min)
                if simple and mf in (None, NEAREST):
                    # integer level straight from the exponent bits
                    if squared:
                        ip = (_exponent(rho) + 1) >> 1          # lp_build_ilog2_sqrt
                    else:
                        ip = _exponent(_f(rho * F32(np.sqrt(2.0))))  # lp_build_ilog2
                    is_min = ~(rho <= 1)   # unordered compare: NaN minifies
                    if mf is None:
                        lv = np.full(n, first, np.int64)
                    else:
                        lv = np.clip(first + ip, first, last)
                    return is_min, lv, lv, zero
                r2 = rho if squared else _f(rho * rho)
                lam = _f(F32(0.5) * fast_log2(r2))
                if shader_bias is not None:
                    lam = _f(lam + flush_denormals(np.asarray(shader_bias, F32)))
            if bias != 0:
                lam = _f(lam + bias)
            if apply_max:
                lam = _minps(lam, max_lod)
            if apply_min:
                lam = _maxps(lam, min_lod)
        # lp_build_cmp(GREATER) is an unordered compare (LLVMRealUGT): a NaN
        # lambda counts as minified (measured)
        is_min = ~(lam <= 0)
        if aniso:
            lv = np.clip(first + cvt_i32(np.trunc(lam)), first, last)
            return is_min, lv, lv, zero
        if mf is None:
            lv = np.full(n, first, np.int64)
            return is_min, lv, lv, zero
        if mf == NEAREST:
            lv = np.clip(first + cvt_i32(np.rint(lam)), first, last)
            return is_min, lv, lv, zero
        ip = np.floor(lam)
        frac = _f(lam - ip)
        l0 = first + cvt_i32(ip)
    low = l0 < first
    high = l0 >= last
    l0 = np.where(low, first, np.where(high, last, l0))
    l1 = np.where(low | high, l0, l0 + 1)
    frac = np.where(low | high, F32(0), frac).astype(F32)
    return is_min, l0, l1, frac


def _base_size(levels, target, first):
    """The base level's filtered size, x first: ``max(1, size0 >> first)`` (lp_build_minify)."""
    d, layered = TARGET_DIMS[target]
    shape = levels[0].shape[:-1]
    if layered:
        shape = shape[1:]
    return [max(1, int(s) >> first) for s in reversed(shape)][:d]


def _as_dict(p: SamplerParams, wrap_r, swizzle, **changes):
    d = dataclasses.asdict(dataclasses.replace(p, **changes))
    d["wrap_r"] = wrap_r
    if swizzle is not None:
        d["swizzle"] = swizzle
    return d


def sample_nd_implicit(levels, fmt, params, coords: np.ndarray, *, target: str = "2D", bias=None, grads=None,
                       lod=None, unit_bias: float = 0.0, groups=None, width: int = 256, compare=None,
                       depth_mode=None) -> np.ndarray:
    """llvmpipe's ``texture()`` / ``texture(.., bias)`` / ``textureGrad`` / ``textureLod``, any non-cube target.

    Parameters
    ----------
    levels : list of numpy.ndarray
        Stored texels per level, as for :func:`.sample_nd.sample_nd`.
    fmt : pygl_soft.formats.internal.InternalFormat
    params : SamplerParams or dict
        A dict may add ``wrap_r``, ``swizzle`` and ``max_anisotropy``.
    coords : numpy.ndarray
        (N, k) float32 (k = filtered dimensions, +1 for an array layer).
    target : {'1D', '2D', '3D', '1D_ARRAY', '2D_ARRAY'}
    bias : numpy.ndarray, optional
        (N,) shader bias (``texture(tex, P, bias)``).
    grads : tuple of numpy.ndarray, optional
        ``(dPdx, dPdy)``, each (N, dims) (``textureGrad``).
    lod : numpy.ndarray, optional
        (N,) explicit LOD (``textureLod``; the unit bias then applies too).
    unit_bias : float
        GL_TEXTURE_LOD_BIAS of the texture unit (``glTexEnvf``).
    groups : numpy.ndarray, optional
        SIMD-vector ids; by default those of the fragment layout
        (:func:`.sample2d.fragment_groups` with ``width``).
    width : int
        Framebuffer width of the fragment layout: sample ``i`` is pixel
        ``(i % width, i // width)``; implicit derivatives need N to be a
        multiple of ``2 * width``.
    compare, depth_mode
        As :func:`.sample_nd.sample_nd` (shadow samplers, depth textures).

    Returns
    -------
    numpy.ndarray
        (N, 4) float32.
    """
    if target not in ("1D", "2D", "3D", "1D_ARRAY", "2D_ARRAY"):
        raise ValueError(f"sample_nd_implicit: target {target!r} not supported (cube and rectangle elsewhere)")
    with np.errstate(invalid="ignore", over="ignore"):
        return _sample(levels, fmt, params, coords, target, bias, grads, lod, unit_bias, groups, width,
                       compare, depth_mode)


def _sample(levels, fmt, params, coords, target, bias, grads, lod, unit_bias, groups, width, compare=None,
            depth_mode=None):
    p, wrap_r, swizzle, max_aniso = split_params_aniso(params)
    coords = np.asarray(coords, F32)
    coords = coords.reshape(len(coords), -1)
    n = coords.shape[0]
    if not levels:
        return incomplete_result(n)
    d, _ = TARGET_DIMS[target]
    first, last = level_range(p, len(levels))
    size = _base_size(levels, target, first)
    if groups is None:
        groups = fragment_groups(np.arange(n), width)
    per_quad = bias is None and grads is None and lod is None
    if max_aniso >= 2.0 and d >= 2:
        # gallium's 5-bit max_anisotropy: 1 <= value < 2 truncates to 1, isotropic
        from . import aniso as _aniso
        return _aniso.sample_aniso(levels, fmt, p, wrap_r, swizzle, max_aniso, coords, target=target,
                                   bias=bias, grads=grads, lod=lod, unit_bias=unit_bias, groups=groups,
                                   width=width)
    if lod is not None:
        sel = select_lod(None, False, p, len(levels), explicit_lod=np.broadcast_to(np.asarray(lod, F32), (n,)),
                         unit_bias=unit_bias)
    else:
        if grads is not None:
            ddx = np.asarray(grads[0], F32).reshape(n, -1)
            ddy = np.asarray(grads[1], F32).reshape(n, -1)
        else:
            ddx, ddy = quad_derivatives(coords[:, :d], width)
        rho, squared = compute_rho(ddx, ddy, size, d, explicit=grads is not None)
        sb = None if bias is None else np.broadcast_to(np.asarray(bias, F32), (n,))
        sel = select_lod(rho, squared, p, len(levels), shader_bias=sb, unit_bias=unit_bias)
    if last == 0 and float(p.max_lod) > 0:
        # level_zero_only: llvmpipe samples without a mip filter
        p = dataclasses.replace(p, min_filter=image_filter(p.min_filter))
    minf, magf = image_filter(p.min_filter), image_filter(p.mag_filter)
    wraps = [p.wrap_s, p.wrap_t, wrap_r][:d]
    aos = fits_8unorm(fmt) and all(w in (REPEAT, CLAMP_TO_EDGE) for w in wraps)
    if aos and per_quad and minf != magf:
        # the 8-bit path with a per-quad LOD: each quad runs the min or the
        # mag filter (lp_build_sample_aos's branch on lod_positive); the mag
        # branch has no mip filter and samples level0
        is_min, l0, l1, frac = sel
        out = np.empty((n, 4), F32)
        for want_min in (True, False):
            idx = np.nonzero(is_min == want_min)[0]
            if not idx.size:
                continue
            if want_min:
                q = _as_dict(p, wrap_r, swizzle, mag_filter=minf)
            else:
                q = _as_dict(p, wrap_r, swizzle, min_filter=magf)
            sub = (is_min[idx], l0[idx], l1[idx], frac[idx])
            out[idx] = sample_nd(levels, fmt, q, coords[idx], 0.0, target=target, groups=groups[idx], sel=sub)
        return out
    return sample_nd(levels, fmt, _as_dict(p, wrap_r, swizzle), coords, 0.0, target=target, groups=groups,
                     sel=sel, compare=compare, depth_mode=depth_mode)
