"""llvmpipe's ``texelFetch`` / ``texelFetchOffset`` and ``textureSize`` (issue 3).

``texelFetch`` (``lp_build_fetch_texel`` in ``gallivm/lp_bld_sample_soa.c``):

* the level is ``lod + BASE_LEVEL`` per sample (an explicit integer LOD is
  per element for a fetch); it is *out of bounds* when below BASE_LEVEL or
  above the view's last level ``min(MAX_LEVEL, last level of the chain)``
  (``st_sampler_view.c`` ``last_level``). The min filter does not matter:
  a NEAREST-filtered texture fetches every level of its chain (measured);
* texel coordinates (plus the constant offsets of ``texelFetchOffset``,
  added in integers) and the array layer are *not* wrapped or clamped: any
  of them outside ``[0, size)`` is out of bounds too (no border colour);
* an out-of-bounds fetch returns zeros passed through the format's rebase,
  i.e. the texel a stored all-zero texel would give: (0, 0, 0, 1) for R, RG,
  RGB and L formats, (0, 0, 0, 0) for RGBA, A, LA and I (measured on every
  modelled family and all 49 integer formats); TEXTURE_SWIZZLE is applied
  afterwards (``apply_sampler_swizzle``), to those zeros as well;
* texels are the float path's values (:func:`.texels.texels_float`: 8-bit
  unorm codes as ``v * fl(1/255)``, 256/256 codes measured) or, for pure
  integer formats, the stored integers (:func:`.texels.texels_int`), returned
  as int32 / uint32;
* an incomplete texture (no image, incomplete mip chain, an integer texture
  with a LINEAR filter, ...) is Mesa's fallback texture, a 1x1(x1) RGBA8
  texel (0, 0, 0, 1) with no swizzle: level 0, texel (0, 0, 0) gives
  (0, 0, 0, 1) -- as float32 bits, i.e. (0, 0, 0, 0x3F800000) through an
  ``isampler`` / ``usampler`` -- and every other level / texel gives zeros.
  The caller decides completeness (passes no levels); with a non-mipmap
  filter Mesa keeps a texture whose BASE_LEVEL > MAX_LEVEL (all fetches
  out of bounds) or whose BASE_LEVEL has no image (no view: all zeros).

``textureSize`` (``lp_build_size_query_soa``, ``is_sviewinfo``): the level is
``lod + BASE_LEVEL``; each size is ``max(base_size >> (level - BASE_LEVEL), 1)``
and the layer count is not minified; a level outside
``[BASE_LEVEL, last level]`` gives 0 for every component, the layer count
included. The LOD is read from the first lane of the SIMD vector only
("FIXME: this needs to honor per-element lod"), see ``groups``.
Rectangle textures take no LOD: the base image's size.

Pure-integer textures under ``texture`` / ``textureLod``
(:func:`sample_integer`): complete only with NEAREST mag and NEAREST /
NEAREST_MIPMAP_NEAREST min filters, and always sampled as
NEAREST_MIPMAP_NEAREST (``st_convert_sampler``); the border colour is the
raw 32-bit border words clamped to the channel range
(:func:`integer_border`).
"""
from __future__ import annotations

import numpy as np

from .texels import apply_swizzle, texels_float, texels_int

F32 = np.float32

__all__ = ["texel_fetch", "texture_size", "sample_integer", "integer_border", "integer_filters_ok",
           "fetch_dtype", "last_level", "fallback_fetch",
           "FETCH_DIMS"]

#: per target: (texel dimensions, has a layer coordinate)
FETCH_DIMS = {"1D": (1, False), "2D": (2, False), "3D": (3, False), "1D_ARRAY": (1, True),
              "2D_ARRAY": (2, True), "RECT": (2, False)}


def fetch_dtype(fmt) -> np.dtype:
    """The GLSL result type of a fetch: int32 (``isampler``), uint32 (``usampler``) or float32."""
    if fmt is not None and fmt.kind == "int":
        return np.dtype(np.int32)
    if fmt is not None and fmt.kind in ("uint", "stencil"):
        return np.dtype(np.uint32)
    return np.dtype(F32)


def last_level(levels, base_level: int = 0, max_level: int = 1000) -> int:
    """The view's last level: ``min(MAX_LEVEL, last level given)``.

    ``levels`` is the list of stored level arrays (level 0 first); the
    caller passes the chain Mesa allocated (consistent sizes from the base
    level on, as its completeness check requires).
    """
    return min(int(max_level), len(levels) - 1)


def _shape_xyz(arr, dims: int, layered: bool):
    """(sizes x first, layers) of one stored level array (channels last)."""
    shp = arr.shape[:-1]
    if layered:
        return list(reversed(shp[1:])), shp[0]
    return list(reversed(shp)), 1


def fallback_fetch(coords, lod, dims: int, layered: bool, dtype) -> np.ndarray:
    """Fetch from Mesa's 1x1(x1) (0, 0, 0, 1) RGBA8 fallback texture (an incomplete texture)."""
    coords = np.asarray(coords, np.int64).reshape(len(coords), -1)
    n = coords.shape[0]
    hit = (np.asarray(lod, np.int64).reshape(-1) == 0) if np.ndim(lod) else np.full(n, int(lod) == 0)
    hit = np.broadcast_to(hit, (n,)) & (coords == 0).all(axis=1)
    out = np.zeros((n, 4), F32)
    out[:, 3] = np.where(hit, F32(1), F32(0))
    return out.view(np.dtype(dtype)) if np.dtype(dtype).itemsize == 4 else out


def texel_fetch(levels, fmt, coords, lod=0, *, target: str = "2D", base_level: int = 0,
                max_level: int = 1000, offsets=None, swizzle=None) -> np.ndarray:
    """llvmpipe's ``texelFetch`` / ``texelFetchOffset`` on stored texels.

    Parameters
    ----------
    levels : list of numpy.ndarray
        Stored texels per level, level 0 first (as :func:`.sample_nd.sample_nd`
        takes them): ``(W, C)`` 1D, ``(H, W, C)`` 2D / RECT / 1D_ARRAY (H =
        layers), ``(D, H, W, C)`` 3D / 2D_ARRAY (D = layers). An empty list
        is an incomplete texture (Mesa's completeness test failed, e.g. a
        mipmapped filter on a short chain or with BASE_LEVEL > MAX_LEVEL):
        the fallback texture is fetched. Under a non-mipmap filter Mesa
        keeps such textures: BASE_LEVEL > MAX_LEVEL then makes every fetch
        out of bounds, and a BASE_LEVEL past the last image gives
        (0, 0, 0, 0) (no sampler view); both measured.
    fmt : pygl_soft.formats.internal.InternalFormat
    coords : array_like
        (N, k) integer texel coordinates, x first, the array layer last.
    lod : int or array_like
        (N,) integer LODs (relative to BASE_LEVEL); ignored for RECT.
    target : {'1D', '2D', '3D', '1D_ARRAY', '2D_ARRAY', 'RECT'}
    base_level, max_level : int
        GL_TEXTURE_BASE_LEVEL / GL_TEXTURE_MAX_LEVEL.
    offsets : sequence of int, optional
        ``texelFetchOffset``'s constant offset, one int per texel dimension
        (not the layer); added before the bounds test.
    swizzle : sequence of 4 GL enums, optional
        TEXTURE_SWIZZLE_RGBA.

    Returns
    -------
    numpy.ndarray
        (N, 4) float32, or int32 / uint32 for pure integer formats.
    """
    dims, layered = FETCH_DIMS[target]
    coords = np.asarray(coords, np.int64).reshape(len(coords), -1)
    n = coords.shape[0]
    dtype = fetch_dtype(fmt)
    if target == "RECT":
        lod = 0
    lod = np.broadcast_to(np.asarray(lod, np.int64), (n,))
    base = int(base_level)
    xyz = coords[:, :dims].copy()
    if offsets is not None:
        xyz += np.asarray(offsets, np.int64).reshape(1, dims)
    if not levels:
        return fallback_fetch(np.concatenate([xyz, coords[:, dims:dims + layered]], 1), lod, dims, layered, dtype)
    if base >= len(levels) or base < 0:
        # no image at BASE_LEVEL under a non-mipmap filter (Mesa's completeness
        # test passes on a stale state): llvmpipe sees no sampler view and
        # returns (0, 0, 0, 0), no rebase, no swizzle (measured, RGB8 / RGB8UI)
        return np.zeros((n, 4), dtype)
    # BASE_LEVEL > MAX_LEVEL under a non-mipmap filter: the view is empty,
    # every fetch is out of bounds (rebased zeros, swizzled; measured)
    last = last_level(levels, base, max_level)
    level = lod + base
    oob = (level < base) | (level > last)
    integer = dtype != np.dtype(F32)
    conv = texels_int if integer else texels_float
    out = np.zeros((n, 4), np.int64 if integer else F32)
    # the value of an out-of-bounds fetch: zeros through the format's rebase
    zero = conv(fmt, np.zeros((1, len(fmt.channel_names)), levels[base].dtype))[0]
    out[:] = zero
    for L in np.unique(level[~oob]):
        tex = levels[int(L)]
        sizes, nl = _shape_xyz(tex, dims, layered)
        sel = (level == L) & ~oob
        inside = sel.copy()
        for k in range(dims):
            inside &= (xyz[:, k] >= 0) & (xyz[:, k] < sizes[k])
        if layered:
            ly = coords[:, dims]
            inside &= (ly >= 0) & (ly < nl)
        idx = np.nonzero(inside)[0]
        if not idx.size:
            continue
        sub = [xyz[idx, k] for k in range(dims)]
        if layered:
            sub.append(coords[idx, dims])
        # stored arrays are indexed slowest axis first: layer / z, y, x
        texels = np.asarray(tex)[tuple(reversed(sub))]
        out[idx] = conv(fmt, texels)
    if integer:  # the stored values fit the 32-bit result type
        out = out.astype(dtype)
    return apply_swizzle(out, swizzle)


def _first_lane(values, groups):
    """Each sample's value replaced by that of the first lane (smallest index) of its SIMD vector."""
    if groups is None:
        return values
    g = np.asarray(groups, np.int64)
    _, first_idx, inv = np.unique(g, return_index=True, return_inverse=True)
    return values[first_idx][inv]


def texture_size(levels, lod=0, *, target: str = "2D", base_level: int = 0, max_level: int = 1000,
                 groups=None) -> np.ndarray:
    """llvmpipe's ``textureSize(tex, lod)`` as (N, k) int32 (k = texel dimensions + layer).

    Parameters
    ----------
    levels : list of numpy.ndarray
        Stored level arrays, level 0 first (shapes as :func:`texel_fetch`).
        An empty list (incomplete texture: Mesa's fallback 1x1 texture) gives
        sizes of 1 (layers 1) at LOD 0 and 0 elsewhere.
    lod : int or array_like
        (N,) integer LODs relative to BASE_LEVEL (ignored for RECT).
    target : {'1D', '2D', '3D', '1D_ARRAY', '2D_ARRAY', 'RECT', 'CUBE'}
    base_level, max_level : int
    groups : numpy.ndarray, optional
        SIMD-vector ids (:func:`.sample2d.fragment_groups`): llvmpipe takes
        the LOD of each vector's first lane for the whole vector. Without
        ``groups`` every sample uses its own LOD (what a uniform LOD gives).

    Returns
    -------
    numpy.ndarray
        (N, k) int32.
    """
    if target == "CUBE":
        dims, layered = 2, False
    else:
        dims, layered = FETCH_DIMS[target]
    lod = np.asarray(lod, np.int64)
    n = lod.size if lod.ndim else 1
    if groups is not None:
        n = len(groups)
    lod = np.broadcast_to(lod.reshape(-1) if lod.ndim else lod, (n,))
    lod = _first_lane(lod, groups)
    if target == "RECT":
        lod = np.zeros(n, np.int64)
    base = int(base_level)
    if not levels:  # the fallback 1x1(x1) texture, one layer
        ok = lod == 0
        return np.where(ok[:, None], 1, 0).astype(np.int32).repeat(dims + layered, 1)
    if base >= len(levels) or base < 0:  # no sampler view (see texel_fetch): zeros
        return np.zeros((n, dims + layered), np.int32)
    last = last_level(levels, base, max_level)
    arr = levels[base]
    if target == "CUBE":  # (6, S, S, C)
        sizes, nl = list(reversed(arr.shape[1:-1])), 1
    else:
        sizes, nl = _shape_xyz(arr, dims, layered)
    level = lod + base
    ok = (level >= base) & (level <= last)
    # shift counts are clipped only to keep numpy defined; those lanes are zeroed
    sh = np.clip(lod, 0, 31)
    cols = [np.maximum(np.int64(s) >> sh, 1) for s in sizes]
    if layered:
        cols.append(np.full(n, nl, np.int64))
    res = np.stack(cols, 1)
    return np.where(ok[:, None], res, 0).astype(np.int32)


# ------------------------------------------------------------- texture() on integer textures

def integer_border(fmt, border_color=None, border_color_i=None) -> np.ndarray:
    """(4,) int64 border colour of a pure-integer texture, as llvmpipe samples it.

    The border is the sampler's raw 32-bit words: the integers given with
    glTexParameterIiv / Iuiv, or the *bits* of the floats given with
    glTexParameterfv (measured: fv 0.5 on RGBA32UI samples 0x3F000000).
    Channels narrower than 32 bits are clamped to their range
    (``lp_build_clamp_border_color``): unsigned ones with an unsigned min
    against ``2^b - 1`` (so -5 gives 255 on RGBA8UI), signed ones to
    ``[-2^(b-1), 2^(b-1) - 1]``; then rebased by the base format (RGB alpha
    1, L / I from red, A from alpha). Measured on RGBA8UI, RGBA8I, RGB8UI,
    RGBA16I, RGBA32UI, RGB10_A2UI, LUMINANCE16UI, ALPHA8I, R32I.
    """
    if border_color_i is not None:
        words = np.asarray(border_color_i, np.int64).reshape(4) & 0xFFFFFFFF
    else:
        b = np.asarray(border_color if border_color is not None else (0, 0, 0, 0), F32).reshape(4)
        words = b.view(np.uint32).astype(np.int64)
    comp = {"R": 0, "G": 1, "B": 2, "A": 3, "L": 0, "I": 0, "S": 0}
    stored = []
    for name, bits in zip(fmt.channel_names, fmt.bits):
        u = int(words[comp[name]])
        if fmt.kind in ("uint", "stencil"):
            v = u if bits >= 32 else min(u, (1 << bits) - 1)
        else:
            s = u - (1 << 32) if u >= 1 << 31 else u
            v = s if bits >= 32 else min(max(s, -(1 << (bits - 1))), (1 << (bits - 1)) - 1)
        stored.append(v)
    return texels_int(fmt, np.array([stored], np.int64))[0]


def integer_filters_ok(params) -> bool:
    """GL 4.6 section 8.17 as Mesa's ``_mesa_is_texture_complete``: NEAREST mag and
    NEAREST / NEAREST_MIPMAP_NEAREST min filter, else an integer texture is incomplete."""
    from .state import NEAREST, NEAREST_MIPMAP_NEAREST
    return params.mag_filter == NEAREST and params.min_filter in (NEAREST, NEAREST_MIPMAP_NEAREST)


def sample_integer(levels, fmt, params, coords, lod, *, target: str = "2D", groups=None,
                   offsets=None, sel=None) -> np.ndarray:
    """``textureLod`` / ``texture`` (explicit LOD given) on a pure-integer texture.

    Integer textures are complete only with NEAREST filtering, and
    ``st_convert_sampler`` then forces the gallium filters to NEAREST /
    NEAREST mip / NEAREST for them: a GL min filter of NEAREST samples as
    NEAREST_MIPMAP_NEAREST, i.e. the level is ``base + rne(lod)`` (measured:
    RGBA8UI, textureLod at LODs 0.75 / 2 read levels 1 / 2 with
    GL_NEAREST). ``texture()`` therefore needs the implicit LOD as well
    (``sel`` computed for NEAREST_MIPMAP_NEAREST). llvmpipe then
    runs its float path's NEAREST wrap per axis (``lp_build_sample_wrap_nearest``,
    :func:`.filterf.nearest_taps`; :mod:`.unnorm` for rectangles; cube faces as
    :func:`.sample_nd.cube_faces`) on the stored integers, level selection
    as :func:`.lod.select_levels`. CLAMP_TO_BORDER takes
    :func:`integer_border`. A LINEAR min or mag filter (or a mipmap filter other
    than NEAREST_MIPMAP_NEAREST) makes the texture incomplete: every sample is
    the fallback's (0, 0, 0, 1.0f) as integer bits (0, 0, 0, 0x3F800000)
    (measured with texture, textureLod and texelFetch).

    Parameters
    ----------
    levels, fmt, coords, lod, target, groups, offsets, sel
        As :func:`.sample_nd.sample_nd` (denormal coordinates flushed to
        zero as there).
    params : SamplerParams or dict
        A dict may add ``wrap_r``, ``swizzle`` and ``border_color_i`` (4 ints,
        the glTexParameterIiv / Iuiv border).

    Returns
    -------
    numpy.ndarray
        (N, 4) int32 (``isampler``) or uint32 (``usampler``).
    """
    from dataclasses import replace

    from ..linearf import flush_denormals
    from . import filterf, unnorm
    from .lod import select_levels
    from .sample_nd import TARGET_DIMS, _split_params, cube_faces
    from .state import CLAMP_TO_BORDER, CLAMP_TO_EDGE, NEAREST_MIPMAP_NEAREST

    border_i = None
    if isinstance(params, dict) and "border_color_i" in params:
        params = dict(params)
        border_i = params.pop("border_color_i")
    params, wrap_r, swizzle = _split_params(params)
    dtype = fetch_dtype(fmt)
    coords = flush_denormals(np.asarray(coords, F32).reshape(len(coords), -1))
    n = coords.shape[0]
    if not levels or not integer_filters_ok(params):
        return fallback_fetch(np.zeros((n, 1), np.int64), 0, 1, False, dtype)
    params = replace(params, min_filter=NEAREST_MIPMAP_NEAREST)
    d, layered = TARGET_DIMS[target]
    rect = target == "RECT"
    if rect:
        levels = levels[:1]
    lod = flush_denormals(np.broadcast_to(np.asarray(lod, F32), (n,)))
    wraps = [params.wrap_s, params.wrap_t, wrap_r][:d]
    cs = [coords[:, k] for k in range(d)]
    base_shape = levels[0].shape[:-1]
    layer = None
    if target == "CUBE":
        face, fs, ft = cube_faces(coords[:, :3])
        cs, wraps, layer = [fs, ft], [CLAMP_TO_EDGE, CLAMP_TO_EDGE], face
        base_shape = base_shape[1:]
    elif layered:
        from .filter8 import cvt_i32
        layer = np.clip(cvt_i32(np.rint(coords[:, d])), 0, base_shape[0] - 1)
        base_shape = base_shape[1:]
    pots = [s & (s - 1) == 0 for s in reversed(base_shape)]
    offs = [None] * d if offsets is None else [np.broadcast_to(np.asarray(o, np.int64), (n,)) for o in offsets]
    l0 = (select_levels(lod, params, len(levels)) if sel is None else sel)[1]
    border = integer_border(fmt, params.border_color, border_i)
    out = np.zeros((n, 4), np.int64)
    for L in np.unique(l0):
        sel = np.nonzero(l0 == L)[0]
        tex = np.asarray(levels[int(L)])
        if layer is not None:
            shape = tex.shape[1:-1]
        else:
            shape = tex.shape[:-1]
        sizes = list(reversed(shape))
        idx, inside = [], np.ones(sel.size, bool)
        for k in range(d):
            kw = {} if offs[k] is None else {"offset": offs[k][sel]}
            if rect:
                i, ins = unnorm.nearestf(cs[k][sel], sizes[k], wraps[k], **kw)
            else:
                i, ins = filterf.nearest_taps(cs[k][sel], sizes[k], wraps[k], pots[k], **kw)
            idx.append(i)
            inside &= ins
        gather = tuple(reversed(idx))
        if layer is not None:
            gather = (layer[sel],) + gather
        v = texels_int(fmt, tex[gather])
        if CLAMP_TO_BORDER in wraps:
            v = np.where(inside[:, None], v, border[None, :])
        out[sel] = v
    return apply_swizzle(out.astype(dtype), swizzle)
