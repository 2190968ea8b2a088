"""llvmpipe's ``textureLod`` for any modelled colour format: 1D, 2D, 3D, 2D array, rectangle, cube.

Generalises :func:`.sample2d.sample_2d` (which stays the RGBA8 2D entry):

* texels come from :mod:`.texels` -- 8-bit codes on the AoS path, float32
  on the float path;
* path choice (``lp_build_sample_soa_code``): AoS iff the format fits
  8-bit unorm (:func:`.texels.fits_8unorm`: RGBA8, RGB8, R8, RG8, L8, A8,
  LA8, I8, RGBA4, RGB565, RGB5_A1 -- not sRGB, 16-bit, snorm or float), every
  wrap in use is REPEAT or CLAMP_TO_EDGE, and the min and mag image filters
  agree (explicit LOD is per pixel);
* axes are filtered x, then y, then z, with the per-axis formulas of
  :mod:`.filter8` / :mod:`.filterf` (the 8-bit path re-quantises after each
  lerp; the float path uses ``fma`` lerps);
* cube maps: face and face coordinates from :func:`.cube.cube_faces`, wrap
  forced to CLAMP_TO_EDGE, AoS when the format fits; with ``seamless=True``
  (GL_TEXTURE_CUBE_MAP_SEAMLESS) LINEAR filtering goes through
  :func:`.cube.seamless_linear` on the float path (never AoS once either
  image filter is LINEAR);
  rectangles: unnormalised coordinates (:mod:`.unnorm`), one level;
* 2D arrays: ``layer = clamp(round_half_even(r), 0, layers - 1)``
  (``lp_build_layer_coord``), no filtering across layers; the level sizes
  keep the layer count;
* the border colour is clamped and rebased per format
  (:func:`.texels.border_value`); TEXTURE_SWIZZLE is applied last
  (border included); an incomplete texture samples as (0, 0, 0, 1), unswizzled
  (:func:`incomplete_result`).
"""
from __future__ import annotations

import itertools

import numpy as np

from ..linearf import flush_denormals
from . import filter8, filterf, shadow, unnorm
from .cube import cube_faces, cube_lookup, seamless_linear
from .lod import select_levels
from .sample2d import linear_groups
from .state import CLAMP_TO_EDGE, LINEAR, NEAREST, REPEAT, SamplerParams, image_filter, mip_filter
from .texels import apply_swizzle, border_value, fits_8unorm, texels_8bit, texels_float

F32 = np.float32

__all__ = ["sample_nd", "incomplete_result", "uses_aos_nd", "cube_faces", "TARGET_DIMS"]

#: filtered dimensions and whether the last coordinate is an array layer
TARGET_DIMS = {"1D": (1, False), "2D": (2, False), "3D": (3, False), "2D_ARRAY": (2, True), "RECT": (2, False),
               "CUBE": (2, True),
               "1D_ARRAY": (1, True)}


def _split_params(params):
    """(SamplerParams, wrap_r, swizzle) from a SamplerParams or a dict with extra keys."""
    if isinstance(params, SamplerParams):
        return params, REPEAT, None
    d = dict(params)
    wrap_r = d.pop("wrap_r", REPEAT)
    swizzle = d.pop("swizzle", None)
    p = SamplerParams.from_dict(d)
    if isinstance(wrap_r, str):
        from .state import ENUMS
        wrap_r = ENUMS[wrap_r]
    return p, wrap_r, swizzle


def uses_aos_nd(fmt, params: SamplerParams, wraps) -> bool:
    """True when llvmpipe takes its 8-bit AoS path for this format / state (explicit LOD)."""
    simple = (REPEAT, CLAMP_TO_EDGE)
    return (fits_8unorm(fmt) and all(w in simple for w in wraps)
            and image_filter(params.min_filter) == image_filter(params.mag_filter))


def incomplete_result(n: int) -> np.ndarray:
    """(n, 4) float32 (0, 0, 0, 1): what an incomplete texture samples as (measured)."""
    out = np.zeros((n, 4), F32)
    out[:, 3] = 1
    return out


def _lerp_daz(w, a, b):
    """``fma(w, b - a, a)`` under DAZ/FTZ: denormal operands and results are signed zeros.

    Measured with denormal float32 texels: NEAREST returns them unchanged
    (no arithmetic), LINEAR gives +0 where the exact lerp is denormal.
    """
    return flush_denormals(filterf.lerpf(w, flush_denormals(a), flush_denormals(b)))


def _gather(tex, idx):
    """tex (..., 4) indexed by per-axis index arrays given x first."""
    return tex[tuple(reversed(idx))]


def _level8(tex, cs, wraps, pots, img_filter, rect=False, offs=None):
    """AoS: one level, (N,) coordinate per axis (x first) -> (N, 4) int64.

    ``offs``: per-axis (N,) texel offsets (``textureOffset``) or None.
    """
    tex = tex.astype(np.int64)
    d = len(cs)
    offs = offs or [None] * d
    if img_filter == NEAREST:
        if rect:
            return _gather(tex, [unnorm.nearest8(c, tex.shape[d - 1 - k], w, offs[k])
                                 for k, (c, w) in enumerate(zip(cs, wraps))])
        return _gather(tex, [filter8.nearest_taps(c, tex.shape[d - 1 - k], w, p, offs[k])
                             for k, (c, w, p) in enumerate(zip(cs, wraps, pots))])
    if rect:
        taps = [unnorm.linear8(c, tex.shape[d - 1 - k], w, offs[k]) for k, (c, w) in enumerate(zip(cs, wraps))]
    else:
        taps = [filter8.linear_taps(c, tex.shape[d - 1 - k], w, p, offs[k])
                for k, (c, w, p) in enumerate(zip(cs, wraps, pots))]
    # corners, x fastest; reduce x, then y, then z
    vals = {}
    for bits in itertools.product((0, 1), repeat=d):
        vals[bits] = _gather(tex, [taps[k][bits[k]] for k in range(d)])
    for k in range(d):
        w = taps[k][2][:, None]
        nv = {}
        for bits in itertools.product((0, 1), repeat=d - k - 1):
            nv[bits] = filter8.lerp8(vals[(0,) + bits], vals[(1,) + bits], w)
        vals = nv
    return vals[()]


def _levelf(texf, cs, wraps, pots, img_filter, border, nearest_mask=None, rect=False, compare=None, offs=None):
    """Float path: one level of float32 texels -> (N, 4) float32.

    ``compare`` = (func, refs): depth compare of each texel before filtering
    (:mod:`.shadow`). ``offs``: per-axis (N,) texel offsets or None.
    """
    d = len(cs)
    sizes = [texf.shape[d - 1 - k] for k in range(d)]
    offs = offs or [None] * d
    if img_filter == NEAREST:
        idx, inside = [], np.ones(cs[0].shape, bool)
        for c, S, w, p, o in zip(cs, sizes, wraps, pots, offs):
            i, ins = unnorm.nearestf(c, S, w, o) if rect else filterf.nearest_taps(c, S, w, p, o)
            idx.append(i)
            inside &= ins
        v = _gather(texf, idx)
        v = np.where(inside[:, None], v, border[None, :]).astype(F32)
        return v if compare is None else shadow.compare_nearest(v, compare)
    taps = [unnorm.linearf(c, S, w, o) if rect else filterf.linear_taps(c, S, w, p, o)
            for c, S, w, p, o in zip(cs, sizes, wraps, pots, offs)]
    weights = []
    for t in taps:
        w = t[2]
        if nearest_mask is not None:
            # w > 0.5, unordered (lp_build_cmp): a NaN weight becomes 1
            w = np.where(nearest_mask, filterf.nearest_weight(w), w).astype(F32)
        weights.append(w[:, None])
    vals = {}
    for bits in itertools.product((0, 1), repeat=d):
        idx = [taps[k][bits[k]] for k in range(d)]
        ins = np.ones(cs[0].shape, bool)
        for k in range(d):
            ins &= taps[k][3 + bits[k]]
        vals[bits] = np.where(ins[:, None], _gather(texf, idx), border[None, :]).astype(F32)
    if compare is not None:
        return shadow.filter_compared(vals, weights, compare, _lerp_daz)
    for k in range(d):
        nv = {}
        for bits in itertools.product((0, 1), repeat=d - k - 1):
            nv[bits] = _lerp_daz(weights[k], vals[(0,) + bits], vals[(1,) + bits])
        vals = nv
    return vals[()]


def sample_nd(levels, fmt, params, coords: np.ndarray, lod, *, target: str = "2D",
              groups=None, seamless: bool = False, compare=None, depth_mode=None, sel=None,
              offsets=None, cube_derivs: bool = False) -> np.ndarray:
    """Sample stored texels of ``fmt`` as llvmpipe's ``textureLod`` does.

    Parameters
    ----------
    levels : list of numpy.ndarray
        Stored texels per level (level 0 first), as ``TextureImage.data`` /
        :func:`pygl_soft.formats.convert.to_storage` give them, shaped
        ``(W, C)`` (1D), ``(H, W, C)`` (2D, 1D_ARRAY: H = layers),
        ``(D, H, W, C)`` (3D, 2D_ARRAY: D = layers). An empty list means an
        incomplete texture.
    fmt : pygl_soft.formats.internal.InternalFormat
    params : SamplerParams or dict
        A dict may add ``wrap_r`` and ``swizzle`` (4 GL enums).
    coords : numpy.ndarray
        (N, k) float32; k = filtered dimensions (+1 for the layer).
    lod : numpy.ndarray
        (N,) float32 explicit LODs.
    target : {'1D', '2D', '3D', '2D_ARRAY', '1D_ARRAY'}
    groups : numpy.ndarray, optional
        SIMD-vector ids (:func:`.sample2d.fragment_groups`).
    seamless : bool
        GL_TEXTURE_CUBE_MAP_SEAMLESS (``target='CUBE'`` only).
    cube_derivs : bool
        Cube faces by the derivative form of ``lp_build_cube_lookup``
        (``ima = 1 / ma``), as ``texture()`` with a LOD to compute uses it
        (:func:`.cube.sample_cube_implicit` sets it, with ``sel``).
    compare : tuple, optional
        ``(func, refs)``: COMPARE_REF_TO_TEXTURE with COMPARE_FUNC ``func``
        (GL enum) and (N,) float32 references (a depth format only; see
        :mod:`.shadow`).
    depth_mode : int, str or tuple, optional
        DEPTH_TEXTURE_MODE of a depth format (default LUMINANCE; GLSL 1.30
        rules), or a resolved format swizzle (:func:`.shadow.depth_swizzle`).
    sel : tuple, optional
        ``(is_min, level0, level1, frac)`` per sample, replacing the level
        selection from ``lod`` (used by :mod:`.derivs` for ``texture()`` /
        ``textureGrad``; ``lod`` is then ignored).
    offsets : sequence of int or of (N,) int arrays, optional
        ``textureOffset`` / ``textureLodOffset``: one texel offset per
        filtered axis (not the layer; not for cube maps), applied per axis
        as llvmpipe's wrap code does (see :func:`.filterf.linear_taps`,
        :func:`.filter8.linear_taps`). Pure-integer formats go to
        :func:`.fetch.sample_integer` (int32 / uint32 results).

    Returns
    -------
    numpy.ndarray
        (N, 4) float32.
    """
    if fmt is not None and fmt.is_integer:
        from .fetch import sample_integer
        return sample_integer(levels, fmt, params, coords, lod, target=target, groups=groups, offsets=offsets,
                              sel=sel)
    with np.errstate(invalid="ignore", over="ignore"):
        return _sample_nd(levels, fmt, params, coords, lod, target, groups, seamless, compare, depth_mode, sel,
                          offsets, cube_derivs)


def _sample_nd(levels, fmt, params, coords, lod, target, groups, seamless=False, compare=None, depth_mode=None,
               sel=None, offsets=None, cube_derivs=False):
    params, wrap_r, swizzle = _split_params(params)
    swizzle = shadow.effective_swizzle(fmt, swizzle, depth_mode)
    if compare is not None:
        refs = np.broadcast_to(np.asarray(compare[1], F32), (len(coords),))
        compare = (int(compare[0]), shadow.clamp_ref(fmt, refs))
    d, layered = TARGET_DIMS[target]
    rect = target == "RECT"
    if rect:  # one level, no LOD (texture() on a sampler2DRect)
        levels = levels[:1]
    coords = flush_denormals(np.asarray(coords, F32).reshape(len(coords), -1))
    n = coords.shape[0]
    if not levels:
        return incomplete_result(n)  # measured: TEXTURE_SWIZZLE does not apply
    lod = flush_denormals(np.broadcast_to(np.asarray(lod, F32), (n,)))
    wraps = [params.wrap_s, params.wrap_t, wrap_r][:d]
    aos = uses_aos_nd(fmt, params, wraps)
    cs = [coords[:, k] for k in range(d)]
    base_shape = levels[0].shape[:-1]
    seamless_cube = False
    cs_lin = None
    if target == "CUBE":
        # llvmpipe forces CLAMP_TO_EDGE on a cube's face, seamless or not
        # cube_derivs: the derivative form of the face projection (texture() /
        # textureGrad with a LOD to compute, see cube.sample_cube_implicit)
        face, fs, ft = cube_lookup(coords[:, :3], need_derivs=cube_derivs)
        coords = np.stack([fs, ft, face.astype(F32)], 1)
        cs = [fs, ft]
        wraps = [CLAMP_TO_EDGE, CLAMP_TO_EDGE]
        # a NaN face coordinate (NaN / infinite directions) on the float
        # LINEAR path: lp_build_sample_wrap_linear's CLAMP_TO_EDGE takes
        # minps(u * S, S) = S, i.e. samples as u = 1 (measured)
        cs_lin = [np.where(np.isnan(c), F32(1), c).astype(F32) for c in cs]
        # seamless + a LINEAR image filter: never AoS (lp_build_sample_soa_code)
        seamless_cube = bool(seamless) and LINEAR in (image_filter(params.min_filter),
                                                      image_filter(params.mag_filter))
        aos = uses_aos_nd(fmt, params, wraps) and not seamless_cube
    if layered:
        nl = base_shape[0]
        # lp_build_layer_coord: round half to even, clamped to the layers
        layer = np.clip(filter8.cvt_i32(np.rint(coords[:, d])), 0, nl - 1)
        base_shape = base_shape[1:]
    sizes0 = list(reversed(base_shape))  # x first
    pots = [s & (s - 1) == 0 for s in sizes0]
    offs = None if offsets is None else [np.broadcast_to(np.asarray(o, np.int64), (n,)) for o in offsets][:d]

    def sub_offs(i):
        return None if offs is None else [o[i] for o in offs]

    if sel is None:
        sel = select_levels(lod, params, len(levels))
    # else: (is_min, level0, level1, frac) chosen by the caller (derivs.py:
    # implicit LOD, shader bias, gradients); lod is then unused
    is_min, l0, l1, frac = sel
    minf, magf = image_filter(params.min_filter), image_filter(params.mag_filter)
    blend = mip_filter(params.min_filter) == LINEAR

    def level_tex(L, conv):
        t = conv(fmt, levels[int(L)])
        return t

    def per_level(lv, fn, dtype):
        out = np.zeros((n, 4), dtype)
        for L in np.unique(lv):
            idx = np.nonzero(lv == L)[0]
            tex = level_tex(L, texels_8bit if aos else texels_float)
            if layered:
                for ly in np.unique(layer[idx]):
                    sub = idx[layer[idx] == ly]
                    out[sub] = fn(tex[int(ly)], sub)
            else:
                out[idx] = fn(tex, idx)
        return out

    if aos:
        def f8(lv):
            return per_level(lv, lambda tex, i: _level8(tex, [c[i] for c in cs], wraps, pots, minf, rect, sub_offs(i)),
                             np.int64)
        c = f8(l0)
        if blend:
            w8 = np.maximum(np.trunc((frac * F32(256)).astype(F32)).astype(np.int64), 0)[:, None]
            c = filter8.lerp8(c, f8(l1), w8)
        out = filterf.to_float(c)
    else:
        border = border_value(fmt, params.border_color)
        linear, nearest_mask = linear_groups(minf, magf, is_min, groups)

        def one(tex, i):
            res = np.empty((i.size, 4), F32)
            lin = linear[i]
            a, b = i[lin], i[~lin]
            cmp_a = cmp_b = None
            if compare is not None:
                cmp_a, cmp_b = (compare[0], compare[1][a]), (compare[0], compare[1][b])
            if a.size and not seamless_cube:  # seamless lanes: see level_pass
                res[lin] = _levelf(tex, [c[a] for c in (cs_lin or cs)], wraps, pots, LINEAR, border,
                                   nearest_mask[a], rect, cmp_a, sub_offs(a))
            if b.size:
                res[~lin] = _levelf(tex, [c[b] for c in cs], wraps, pots, NEAREST, border, rect=rect,
                                    compare=cmp_b, offs=sub_offs(b))
            return res

        def level_pass(lv):
            res = per_level(lv, one, F32)
            if seamless_cube and linear.any():
                li = np.nonzero(linear)[0]
                res[li] = seamless_linear(lambda L: level_tex(L, texels_float), lv[li], face[li], fs[li], ft[li],
                                          nearest_mask[li], None if groups is None else np.asarray(groups)[li],
                                          fmt=fmt, compare=None if compare is None else (compare[0], compare[1][li]))
            return res

        out = level_pass(l0)
        if blend:
            # lp_build_sample_mipmap: the second level is fetched and blended
            # only when some lane of the SIMD vector has frac > 0; otherwise
            # the vector keeps level 0 as is (measured: an Inf / NaN texel on
            # level 1 does not leak into samples at integer LODs)
            gid = np.arange(n) if groups is None else np.asarray(groups, np.int64)
            _, inv = np.unique(gid, return_inverse=True)
            need = np.zeros(inv.max() + 1 if n else 0, bool)
            np.logical_or.at(need, inv, frac > 0)
            need = need[inv]
            if minf != magf:
                # lp_build_sample_mipmap_both (vectors with mixed filters
                # that run linear) blends without that test (measured: Inf
                # texels on level 1 give NaN at LOD 0 in such vectors)
                need |= linear
            blended = _lerp_daz(frac[:, None], out, level_pass(l1))
            out = np.where(need[:, None], blended, out)
    return apply_swizzle(out.astype(F32), swizzle)
