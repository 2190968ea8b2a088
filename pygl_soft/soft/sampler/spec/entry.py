"""The ``spec`` profile's sampler entries: ``textureLod`` and ``texture`` as GL 4.6 writes them.

Stage order (the llvmpipe profile's module boundaries): :mod:`.lod` (LOD and
level choice) -> :mod:`.wrap` (coordinate wrap, taps) -> :mod:`.texels`
(texel decode) -> :mod:`.filter` (filter, mip blend) -> the swizzle
(TEXTURE_SWIZZLE, shared). Everything in float64; the result is rounded to
float32 once, at the end.

Completeness (8.17): no levels, or a min filter that needs mipmaps with
BASE_LEVEL > MAX_LEVEL (not mipmap complete), or no image at BASE_LEVEL,
samples as (0, 0, 0, 1).
"""
from __future__ import annotations

import numpy as np

from ..state import ENUMS, REPEAT, SamplerParams, image_filter, mip_filter
from ..texels import apply_swizzle
from . import filter as F
from . import lod as L
from . import texels as T
from . import wrap as W

F32, F64 = np.float32, np.float64

__all__ = ["sample", "sample_implicit", "TARGET_DIMS"]

#: filtered dimensions and whether one more coordinate picks a layer (cube: the face)
TARGET_DIMS = {"1D": (1, False), "2D": (2, False), "3D": (3, False), "1D_ARRAY": (1, True),
               "2D_ARRAY": (2, True), "RECT": (2, False), "CUBE": (2, True)}

_NAMES = dict(ENUMS, MIRROR_CLAMP_TO_EDGE=W.MIRROR_CLAMP_TO_EDGE)


def _params(params):
    """(SamplerParams, wrap_r, swizzle) from SamplerParams or a dict (names or enums)."""
    if isinstance(params, SamplerParams):
        return params, REPEAT, None
    d = {k: (_NAMES[v] if isinstance(v, str) else v) for k, v in dict(params).items()}
    wrap_r = d.pop("wrap_r", REPEAT)
    swizzle = d.pop("swizzle", None)
    return SamplerParams.from_dict(d), wrap_r, swizzle


def _incomplete(n):
    out = np.zeros((n, 4), F32)
    out[:, 3] = 1
    return out


def _complete(levels, params):
    if not levels or int(params.base_level) >= len(levels) or int(params.base_level) < 0:
        return False
    return mip_filter(params.min_filter) is None or int(params.base_level) <= int(params.max_level)


def _image_size(level, target):
    """Filtered sizes (x first) of one stored level, layers / faces excluded."""
    d, layered = TARGET_DIMS[target]
    shape = level.shape[:-1]
    if layered:
        shape = shape[1:]
    return [int(s) for s in reversed(shape[-d:])]


def _sample(levels, fmt, params, coords, lam_base, target):
    params, wrap_r, swizzle = _params(params)
    d, layered = TARGET_DIMS[target]
    coords = np.asarray(coords, F32).reshape(len(coords), -1).astype(F64)
    n = coords.shape[0]
    if target == "RECT":
        levels = levels[:1]
    if not _complete(levels, params):
        return _incomplete(n)  # unswizzled, as the llvmpipe profile
    wraps = [params.wrap_s, params.wrap_t, wrap_r][:d]
    layer = None
    if target == "CUBE":
        layer, fs, ft = W.cube_faces(coords[:, :3])
        cs = [fs, ft]
    else:
        cs = [coords[:, k] for k in range(d)]
        if layered:
            layer = W.layer_index(coords[:, d], levels[0].shape[0])
    base_size = _image_size(levels[int(params.base_level)], target)
    lam = L.adjust_lambda(lam_base, params)
    is_min, d1, d2, frac = L.select_levels(lam, params, len(levels), base_size)
    minf, magf = image_filter(params.min_filter), image_filter(params.mag_filter)
    border = T.border_value(fmt, params.border_color)
    decoded = {}

    def on_levels(lv):
        out = np.zeros((n, 4), F64)
        for lev in np.unique(lv):
            idx = np.nonzero(lv == lev)[0]
            if int(lev) not in decoded:
                decoded[int(lev)] = T.decode(fmt, levels[int(lev)])
            tex = decoded[int(lev)]
            sizes = _image_size(levels[int(lev)], target)
            us = [W.texel_space(c[idx], S, w, target != "RECT") for c, S, w in zip(cs, sizes, wraps)]
            lay = None if layer is None else layer[idx]
            mn = is_min[idx]
            res = np.empty((idx.size, 4), F64)
            for flt, m in ((minf, mn), (magf, ~mn)):
                if m.any():
                    res[m] = F.filter_level(tex, [u[m] for u in us], wraps, flt, border,
                                            None if lay is None else lay[m])
            out[idx] = res
        return out

    out = on_levels(d1)
    if mip_filter(params.min_filter) is not None and np.any(d2 != d1):
        out = F.blend(out, on_levels(d2), frac)
    with np.errstate(over="ignore", invalid="ignore"):
        return apply_swizzle(out.astype(F32), swizzle)


def sample(levels, fmt, params, coords: np.ndarray, lod, target: str = "2D") -> np.ndarray:
    """``textureLod`` by the GL 4.6 formulas, in float64 (the ``spec`` profile).

    Same arguments and meaning as :func:`pygl_soft.soft.sampler.sample_nd.sample_nd`
    (without ``groups``: the spec decides per sample). ``lod`` is ``lambda_base``.

    Returns
    -------
    numpy.ndarray
        (N, 4) float32, the float64 result rounded once.
    """
    n = len(coords)
    lam = np.broadcast_to(np.asarray(lod, F32).astype(F64), (n,))
    return _sample(levels, fmt, params, coords, lam, target)


def quad_lambda_base(coords: np.ndarray, width: int, sizes) -> np.ndarray:
    """(N,) float64 ``log2(rho)`` per 2x2 quad of the probe's fragment layout.

    Sample ``i`` is pixel ``(i % width, i // width)``; each quad's derivatives
    are ``d/dx = TR - TL`` and ``d/dy = BL - TL`` in float64, scaled by the
    level-base sizes, ``rho`` by eq. 8.7.
    """
    k = len(sizes)
    c = np.asarray(coords, F32).astype(F64).reshape(-1, width, coords.shape[1])[..., :k]
    tl = c[0::2, 0::2]
    dim = np.asarray(sizes, F64)
    with np.errstate(invalid="ignore", over="ignore"):
        ddx = (c[0::2, 1::2] - tl) * dim
        ddy = (c[1::2, 0::2] - tl) * dim
    lam = L.lambda_base(L.scale_factor(ddx, ddy))
    h2, w2 = lam.shape
    return np.broadcast_to(lam[:, None, :, None], (h2, 2, w2, 2)).reshape(-1)


def sample_implicit(levels, fmt, params, coords: np.ndarray, width: int = 256, target: str = "2D") -> np.ndarray:
    """``texture()`` by the GL 4.6 formulas: per-2x2-quad derivatives, exact ``log2(rho)``.

    ``coords`` hold whole rows of quads laid out as the probe lays them (N a
    multiple of ``2 * width``; sample ``i`` at pixel ``(i % width, i // width)``).
    Targets 1D, 2D, 3D, 1D_ARRAY, 2D_ARRAY, RECT (rho in unnormalised texels);
    cube maps are not modelled here.
    """
    if target == "CUBE":
        raise NotImplementedError("spec.sample_implicit: cube maps")
    coords = np.asarray(coords, F32).reshape(len(coords), -1)
    n = coords.shape[0]
    if n % (2 * width):
        raise ValueError("spec.sample_implicit: coords must fill whole rows of quads")
    p, _, _ = _params(params)
    d, _ = TARGET_DIMS[target]
    if not _complete(levels, p) or target == "RECT":
        sizes = [1] * d
    else:
        sizes = _image_size(levels[int(p.base_level)], target)
    return _sample(levels, fmt, params, coords, quad_lambda_base(coords, width, sizes), target)
