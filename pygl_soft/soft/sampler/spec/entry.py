"""The ``spec`` profile's sampler entries: ``textureLod`` and ``texture`` as GL 4.6 writes them.

Stage order (the llvmpipe profile's module boundaries): :mod:`.lod` (LOD and
level choice) -> :mod:`.wrap` (coordinate wrap, taps) -> :mod:`.texels`
(texel decode) -> :mod:`.filter` (filter, mip blend) -> the swizzle
(TEXTURE_SWIZZLE, shared). Everything in float64; the result is rounded to
float32 once, at the end.

Completeness (8.17): no levels, or a min filter that needs mipmaps with
BASE_LEVEL > MAX_LEVEL (not mipmap complete), or no image at BASE_LEVEL,
samples as (0, 0, 0, 1).

Entries: :func:`sample` (``textureLod``, with texel offsets, depth compare,
DEPTH_TEXTURE_MODE, seamless cube maps, unit bias), :func:`sample_implicit`
(``texture()``, shader bias; cube maps by the face-coordinate chain rule),
:func:`sample_grad` (``textureGrad``), :func:`sample_aniso` (anisotropy by
EXT_texture_filter_anisotropic's reference), :func:`sample_integer`
(integer textures), :func:`texel_fetch` and :func:`texture_size`.
Implicit derivatives are the probe layout's per-quad differences
(:func:`quad_derivatives`: ``TR - TL`` and ``BL - TL`` for all four pixels).
"""
from __future__ import annotations

import numpy as np

from ..state import ENUMS, LINEAR, NEAREST, REPEAT, SamplerParams, image_filter, mip_filter
from ..texels import apply_swizzle
from . import filter as F
from . import lod as L
from . import texels as T
from . import wrap as W

F32, F64 = np.float32, np.float64

__all__ = ["sample", "sample_implicit", "sample_grad", "sample_aniso", "texel_fetch", "texture_size",
           "sample_integer", "quad_derivatives", "quad_lambda_base", "grad_lambda_base", "TARGET_DIMS"]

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


def _sample(levels, fmt, params, coords, lam_base, target, *, shader_bias=0.0, unit_bias=0.0, offsets=None,
            compare=None, depth_mode=None, seamless=False, integer=False, border_color_i=None):
    """The shared stages: lambda -> levels -> wrap / taps -> texels -> filter -> blend -> swizzle.

    ``lam_base`` is (N,) float64 ``lambda_base``; the keywords are those of
    :func:`sample` and :func:`sample_implicit`. Returns (N, 4) float64 before
    the final rounding (``integer``: exact integers as float64).
    """
    params, wrap_r, swizzle = _params(params)
    d, layered = TARGET_DIMS[target]
    coords = np.asarray(coords, F32).reshape(len(coords), -1).astype(F64)
    n = coords.shape[0]
    if target == "RECT":
        levels = levels[:1]
    if not _complete(levels, params):
        return None
    wraps = [params.wrap_s, params.wrap_t, wrap_r][:d]
    layer = None
    if target == "CUBE":
        layer, fs, ft = W.cube_faces(coords[:, :3])
        cs = [fs, ft]
        offsets = None  # GLSL has no offsets for cube maps
    else:
        cs = [coords[:, k] for k in range(d)]
        if layered:
            layer = W.layer_index(coords[:, d], levels[0].shape[0])
    offs = None if offsets is None else [np.broadcast_to(np.asarray(o, np.int64), (n,)) for o in list(offsets)[:d]]
    base_size = _image_size(levels[int(params.base_level)], target)
    lam = L.adjust_lambda(lam_base, params, shader_bias, unit_bias)
    is_min, d1, d2, frac = L.select_levels(lam, params, len(levels), base_size)
    minf, magf = image_filter(params.min_filter), image_filter(params.mag_filter)
    depth = T.is_depth(fmt)
    if integer:
        border = T.integer_border(fmt, params.border_color, border_color_i).astype(F64)
    elif depth:
        border = T.depth_border(fmt, params.border_color)
    else:
        border = T.border_value(fmt, params.border_color)
    cmp = None
    if compare is not None:
        func, ref = compare
        cmp = (int(func), T.clamp_ref(fmt, np.broadcast_to(np.asarray(ref, F32), (n,))))
    decoded = {}

    def on_levels(lv):
        out = np.zeros((n, 4), F64)
        for lev in np.unique(lv):
            idx = np.nonzero(lv == lev)[0]
            if int(lev) not in decoded:
                decoded[int(lev)] = (T.decode_int(fmt, levels[int(lev)]).astype(F64) if integer
                                     else T.decode(fmt, levels[int(lev)]))
            tex = decoded[int(lev)]
            sizes = _image_size(levels[int(lev)], target)
            us = [W.texel_space(c[idx], S, w, target != "RECT") for c, S, w in zip(cs, sizes, wraps)]
            lay = None if layer is None else layer[idx]
            mn = is_min[idx]
            res = np.empty((idx.size, 4), F64)
            for flt, m in ((minf, mn), (magf, ~mn)):
                if not m.any():
                    continue
                sub_cmp = None if cmp is None else (cmp[0], cmp[1][idx][m])
                if target == "CUBE" and seamless:
                    res[m] = F.filter_cube_seamless(tex, lay[m], [u[m] for u in us], flt, sub_cmp)
                else:
                    res[m] = F.filter_level(tex, [u[m] for u in us], wraps, flt, border,
                                            None if lay is None else lay[m],
                                            None if offs is None else [o[idx][m] for o in offs], sub_cmp)
            out[idx] = res
        return out

    out = on_levels(d1)
    if mip_filter(params.min_filter) is not None and np.any(d2 != d1):
        out = F.blend(out, on_levels(d2), frac)
    # DEPTH_TEXTURE_MODE expands a depth sampled as a colour (compatibility profile
    # Table 15.1); a GLSL 1.30+ shadow lookup returns the comparison result itself
    # (GLSL 4.60 8.9), so a compared result is left as (r, r, r, r) here
    if depth and compare is None:
        out = apply_swizzle(out, T.depth_mode_swizzle(depth_mode))
    return apply_swizzle(out, swizzle)


def _finish(out, n, integer=False, fmt=None):
    """Round the float64 result once to float32 (integers: int32 / uint32); incomplete: (0, 0, 0, 1)."""
    if out is None:
        return _incomplete(n).astype(np.int32 if fmt.kind == "int" else np.uint32) if integer else _incomplete(n)
    if integer:
        return out.astype(np.int64).astype(np.int32 if fmt.kind == "int" else np.uint32)
    with np.errstate(over="ignore", invalid="ignore"):
        return out.astype(F32)


def sample(levels, fmt, params, coords: np.ndarray, lod, target: str = "2D", *, offsets=None, compare=None,
           depth_mode=None, seamless: bool = False, unit_bias: float = 0.0) -> np.ndarray:
    """``textureLod`` (and ``textureLodOffset``) by the GL 4.6 formulas, in float64 (the ``spec`` profile).

    Same arguments and meaning as :func:`pygl_soft.soft.sampler.sample_nd.sample_nd`
    (without ``groups``: the spec decides per sample). ``lod`` is ``lambda_base``.

    Parameters
    ----------
    offsets : sequence, optional
        Texel offsets per filtered axis (8.14.2; ignored for cube maps).
    compare : tuple, optional
        ``(func, ref)``: COMPARE_REF_TO_TEXTURE with a GL compare function
        (enum or name) and (N,) references (8.23.1); the result (all four
        channels) is the filtered 0 / 1 comparisons.
    depth_mode : optional
        DEPTH_TEXTURE_MODE for a depth texture sampled as a colour (LUMINANCE default).
    seamless : bool
        TEXTURE_CUBE_MAP_SEAMLESS (8.13.1).
    unit_bias : float
        The unit's TEXTURE_LOD_BIAS (added to the texture's, compatibility profile).

    Returns
    -------
    numpy.ndarray
        (N, 4) float32, the float64 result rounded once.
    """
    n = len(coords)
    lam = np.broadcast_to(np.asarray(lod, F32).astype(F64), (n,))
    out = _sample(levels, fmt, params, coords, lam, target, unit_bias=unit_bias, offsets=offsets,
                  compare=_cmp(compare), depth_mode=depth_mode, seamless=seamless)
    return _finish(out, n)


def _cmp(compare):
    if compare is None:
        return None
    func, ref = compare
    return (_COMPARE_NAMES.get(func, func) if isinstance(func, str) else int(func), ref)


_COMPARE_NAMES = {"NEVER": 0x0200, "LESS": 0x0201, "EQUAL": 0x0202, "LEQUAL": 0x0203, "GREATER": 0x0204,
                  "NOTEQUAL": 0x0205, "GEQUAL": 0x0206, "ALWAYS": 0x0207}


def quad_derivatives(coords: np.ndarray, width: int) -> tuple:
    """(N, k) float64 ``dP/dx``, ``dP/dy`` per 2x2 quad of the probe's fragment layout.

    Sample ``i`` is pixel ``(i % width, i // width)``; every pixel of a quad
    takes ``d/dx = TR - TL`` and ``d/dy = BL - TL`` (float64 differences of the
    float32 inputs), the spec's approximation of the partial derivatives.
    """
    k = coords.shape[1]
    c = np.asarray(coords, F32).astype(F64).reshape(-1, width, k)
    tl = c[0::2, 0::2]
    with np.errstate(invalid="ignore", over="ignore"):
        ddx = c[0::2, 1::2] - tl
        ddy = c[1::2, 0::2] - tl
    h2, w2 = ddx.shape[:2]

    def spread(a):
        return np.broadcast_to(a[:, None, :, None], (h2, 2, w2, 2, k)).reshape(-1, k)
    return spread(ddx), spread(ddy)


def quad_lambda_base(coords: np.ndarray, width: int, sizes) -> np.ndarray:
    """(N,) float64 ``log2(rho)`` per 2x2 quad of the probe's fragment layout.

    Sample ``i`` is pixel ``(i % width, i // width)``; each quad's derivatives
    are ``d/dx = TR - TL`` and ``d/dy = BL - TL`` in float64, scaled by the
    level-base sizes, ``rho`` by eq. 8.7.
    """
    k = len(sizes)
    ddx, ddy = quad_derivatives(np.asarray(coords, F32)[:, :k], width)
    return grad_lambda_base(ddx, ddy, sizes)


def grad_lambda_base(ddx, ddy, sizes) -> np.ndarray:
    """(N,) float64 ``log2(rho)`` of eq. 8.7 from coordinate derivatives times the level-base sizes."""
    dim = np.asarray(sizes, F64)
    k = len(sizes)
    with np.errstate(invalid="ignore", over="ignore"):
        ux = np.asarray(ddx, F32).astype(F64).reshape(len(ddx), -1)[:, :k] * dim
        uy = np.asarray(ddy, F32).astype(F64).reshape(len(ddy), -1)[:, :k] * dim
    return L.lambda_base(L.scale_factor(ux, uy))


def _lod_sizes(levels, params, target):
    p, _, _ = _params(params)
    d, _ = TARGET_DIMS[target]
    if not _complete(levels, p) or target == "RECT":
        return [1] * d
    return _image_size(levels[int(p.base_level)], target)


def _cube_lambda(coords, ddx, ddy, size):
    fdx, fdy = L.cube_face_derivatives(np.asarray(coords, F32)[:, :3].astype(F64), ddx, ddy)
    return L.lambda_base(L.scale_factor(fdx * size, fdy * size))


def sample_implicit(levels, fmt, params, coords: np.ndarray, width: int = 256, target: str = "2D", *, bias=None,
                    offsets=None, compare=None, depth_mode=None, seamless: bool = False,
                    unit_bias: float = 0.0) -> np.ndarray:
    """``texture()`` (and ``texture(.., bias)``, ``textureOffset``) by the GL 4.6 formulas.

    Per-2x2-quad derivatives (:func:`quad_derivatives`), exact ``log2(rho)``.
    ``coords`` hold whole rows of quads laid out as the probe lays them (N a
    multiple of ``2 * width``; sample ``i`` at pixel ``(i % width, i // width)``).
    Targets 1D, 2D, 3D, 1D_ARRAY, 2D_ARRAY, RECT (rho in unnormalised texels)
    and CUBE (the face coordinates' derivatives on each sample's own face,
    :func:`.lod.cube_face_derivatives`). ``bias`` is the shader's (N,) bias;
    the other keywords as :func:`sample`.
    """
    coords = np.asarray(coords, F32).reshape(len(coords), -1)
    n = coords.shape[0]
    if n % (2 * width):
        raise ValueError("spec.sample_implicit: coords must fill whole rows of quads")
    sizes = _lod_sizes(levels, params, target)
    if target == "CUBE":
        ddx, ddy = quad_derivatives(coords[:, :3], width)
        lam = _cube_lambda(coords, ddx, ddy, sizes[0])
    else:
        lam = quad_lambda_base(coords, width, sizes)
    out = _sample(levels, fmt, params, coords, lam, target, shader_bias=0.0 if bias is None else bias,
                  unit_bias=unit_bias, offsets=offsets, compare=_cmp(compare), depth_mode=depth_mode,
                  seamless=seamless)
    return _finish(out, n)


def sample_grad(levels, fmt, params, coords: np.ndarray, ddx, ddy, target: str = "2D", *, offsets=None,
                compare=None, seamless: bool = False, unit_bias: float = 0.0) -> np.ndarray:
    """``textureGrad``: eq. 8.7 with the given (N, dims) ``dP/dx``, ``dP/dy`` (cube: (N, 3) direction derivatives)."""
    coords = np.asarray(coords, F32).reshape(len(coords), -1)
    n = coords.shape[0]
    sizes = _lod_sizes(levels, params, target)
    if target == "CUBE":
        lam = _cube_lambda(coords, np.asarray(ddx, F32).astype(F64), np.asarray(ddy, F32).astype(F64), sizes[0])
    else:
        lam = grad_lambda_base(ddx, ddy, sizes)
    out = _sample(levels, fmt, params, coords, lam, target, unit_bias=unit_bias, offsets=offsets,
                  compare=_cmp(compare), seamless=seamless)
    return _finish(out, n)


def sample_aniso(levels, fmt, params, coords: np.ndarray, max_aniso: float, *, width: int = 256, target="2D",
                 grads=None, bias=None) -> np.ndarray:
    """Anisotropic ``texture()`` / ``textureGrad`` by EXT_texture_filter_anisotropic's reference.

    GL 4.6 (8.14.1) leaves the anisotropic filter implementation-defined;
    the extension's reference: ``N`` probes (:func:`.lod.aniso_ext`) at
    ``P + (-1/2 + i / (N + 1)) dP/dx`` (``Px > Py``; else along ``dP/dy``),
    ``i = 1..N``, each sampled with the texture's filters at
    ``lambda' = log2(Pmax / N)`` (plus bias, clamps), averaged. Derivatives
    from the quads (:func:`quad_derivatives`) or ``grads``; the array layer
    is not stepped.
    """
    coords = np.asarray(coords, F32).reshape(len(coords), -1)
    n = coords.shape[0]
    d, _ = TARGET_DIMS[target]
    sizes = _lod_sizes(levels, params, target)
    if grads is None:
        ddx, ddy = quad_derivatives(coords, width)
    else:
        ddx = np.zeros(coords.shape, F64)
        ddy = np.zeros(coords.shape, F64)
        g0 = np.asarray(grads[0], F32).astype(F64).reshape(n, -1)
        g1 = np.asarray(grads[1], F32).astype(F64).reshape(n, -1)
        ddx[:, :g0.shape[1]], ddy[:, :g1.shape[1]] = g0, g1
    ddx[:, d:] = 0.0
    ddy[:, d:] = 0.0
    dim = np.asarray(sizes, F64)
    with np.errstate(invalid="ignore", over="ignore"):
        count, lam, along_x = L.aniso_ext(ddx[:, :d] * dim, ddy[:, :d] * dim, max_aniso)
    step = np.where(along_x[:, None], ddx, ddy)
    acc = np.zeros((n, 4), F64)
    c64 = coords.astype(F64)
    for i in range(1, int(count.max()) + 1):
        with np.errstate(invalid="ignore", over="ignore"):
            pos = c64 + (-0.5 + i / (count + 1.0))[:, None] * step
        out = _sample(levels, fmt, params, pos.astype(F32), lam, target,
                      shader_bias=0.0 if bias is None else bias)
        if out is None:
            return _finish(None, n)
        acc += np.where((i <= count)[:, None], out, 0.0)
    return _finish(acc / count[:, None], n)


def texel_fetch(levels, fmt, coords, lod=0, *, target: str = "2D", base_level: int = 0, max_level: int = 1000,
                offsets=None, swizzle=None) -> np.ndarray:
    """``texelFetch`` / ``texelFetchOffset`` (8.14.2 / 11.1.3.2 "texel fetches"): the texel itself.

    The level is ``level_base + lod``; the integer coordinates plus the
    offsets are used unwrapped. The GL leaves an out-of-range fetch (a level
    outside ``[level_base, q]``, a coordinate or layer outside the image)
    undefined; this profile returns zero there (robust-access behaviour,
    before the swizzle). Float formats give the exact decoded value rounded
    once to float32; integer formats their integers.

    Returns
    -------
    numpy.ndarray
        (N, 4) float32, or int32 / uint32 for pure integer formats.
    """
    coords = np.asarray(coords, np.int64).reshape(len(coords), -1)
    n = coords.shape[0]
    d, layered = TARGET_DIMS[target]
    integer = fmt.kind in ("int", "uint")
    out = np.zeros((n, 4), np.int64 if integer else F64)
    if levels:
        lv = np.broadcast_to(np.asarray(lod, np.int64), (n,)) + int(base_level)
        if target == "RECT":
            lv = np.zeros(n, np.int64)
        top = min(int(max_level), len(levels) - 1)
        ok = (lv >= int(base_level)) & (lv <= top) & (int(base_level) < len(levels))
        offs = np.zeros(d, np.int64) if offsets is None else np.asarray(list(offsets)[:d], np.int64)
        for lev in np.unique(lv[ok]):
            idx = np.nonzero(ok & (lv == lev))[0]
            arr = levels[int(lev)]
            shape = arr.shape[:-1]          # memory order: (layers,) + reversed sizes
            xyz = coords[idx, :d] + offs
            key, inside = [], np.ones(idx.size, bool)
            if layered:
                lay = coords[idx, d]
                inside &= (lay >= 0) & (lay < shape[0])
                key.append(np.clip(lay, 0, shape[0] - 1))
            img = shape[1:] if layered else shape
            for k in range(d - 1, -1, -1):
                S = img[d - 1 - k]
                inside &= (xyz[:, k] >= 0) & (xyz[:, k] < S)
                key.append(np.clip(xyz[:, k], 0, S - 1))
            tex = (T.decode_int(fmt, arr[tuple(key)]) if integer else T.decode(fmt, arr[tuple(key)]))
            out[idx] = np.where(inside[:, None], tex, 0)
    out = apply_swizzle(out, swizzle)
    if integer:
        return out.astype(np.int32 if fmt.kind == "int" else np.uint32)
    return out.astype(F32)


def texture_size(levels, lod=0, *, target: str = "2D", base_level: int = 0, max_level: int = 1000) -> np.ndarray:
    """``textureSize`` (GLSL 4.60 8.9.1, GL 4.6 8.14.3): the sizes of level ``level_base + lod``.

    Each size is ``max(1, floor(size_base / 2^lod))`` (the mipmap array's
    sizes, 8.14.3), the layer count unchanged; cube maps give the face size.
    A level outside ``[level_base, q]`` is undefined in the GL; this profile
    returns 0 (every component, the layer count included). Rectangles have
    one level and no LOD.

    Returns
    -------
    numpy.ndarray
        (N, k) int32, k the texel dimensions plus the layer.
    """
    d, layered = TARGET_DIMS[target]
    if target == "CUBE":
        layered = False
    k = d + layered
    lod = np.atleast_1d(np.asarray(lod, np.int64))
    n = lod.shape[0]
    out = np.zeros((n, k), np.int64)
    if not levels or int(base_level) >= len(levels):
        return out.astype(np.int32)
    base = levels[int(base_level)]
    shape = base.shape[:-1]
    if target == "CUBE":
        shape = shape[1:]
    img = shape[1:] if layered else shape
    sizes = [int(s) for s in reversed(img[-d:])]
    if target == "RECT":
        lod = np.zeros(n, np.int64)
    top = min(int(max_level), len(levels) - 1) - int(base_level)
    ok = (lod >= 0) & (lod <= top)
    sh = np.clip(lod, 0, 62)
    for j, S in enumerate(sizes):
        out[:, j] = np.where(ok, np.maximum(S >> sh, 1), 0)
    if layered:
        out[:, d] = np.where(ok, shape[0], 0)
    return out.astype(np.int32)


def sample_integer(levels, fmt, params, coords: np.ndarray, lod, target: str = "2D", *, offsets=None,
                   border_color_i=None) -> np.ndarray:
    """``textureLod`` on a pure-integer texture (8.17: complete only with NEAREST filters).

    A LINEAR min / mag filter or a LINEAR mip filter makes the texture
    incomplete (the result is then undefined in the GL; this profile
    returns (0, 0, 0, 1) as integers). Otherwise the GL formulas as for float
    textures, with the integer border (:func:`.texels.integer_border`);
    integers pass unchanged (no filtering arithmetic: NEAREST only).
    """
    n = len(coords)
    p, _, _ = _params(params)
    if image_filter(p.min_filter) != NEAREST or p.mag_filter != NEAREST or mip_filter(p.min_filter) == LINEAR:
        out = np.zeros((n, 4), np.int64)
        out[:, 3] = 1
        return out.astype(np.int32 if fmt.kind == "int" else np.uint32)
    lam = np.broadcast_to(np.asarray(lod, F32).astype(F64), (n,))
    out = _sample(levels, fmt, params, coords, lam, target, offsets=offsets, integer=True,
                  border_color_i=border_color_i)
    if out is None:
        out = np.zeros((n, 4), F64)
        out[:, 3] = 1
    return out.astype(np.int64).astype(np.int32 if fmt.kind == "int" else np.uint32)
