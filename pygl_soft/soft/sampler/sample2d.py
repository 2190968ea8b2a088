"""2D RGBA8 sampling with an explicit LOD (``textureLod``), bit-exact with llvmpipe.

Path choice (``lp_build_sample_soa_code``): the AoS 8-bit path
(:mod:`.filter8`) when both wraps are REPEAT or CLAMP_TO_EDGE and, since an
explicit LOD is per pixel, the min and mag *image* filters are the same;
otherwise the float path (:mod:`.filterf`).

On the float path with different min and mag image filters llvmpipe decides
per SIMD vector (8 fragments, see :func:`fragment_groups`): if any sample of
the vector needs the LINEAR image filter the whole vector is filtered
linearly, the samples that wanted NEAREST getting weights ``w > 0.5``
(``lp_build_sample_mipmap_both``); only all-NEAREST vectors take the true
nearest filter. So a sample's bits can depend on its neighbours: pass
``groups`` to say which samples share a vector.

:func:`sample_2d_implicit` is the ``texture()`` variant (LOD per 2x2 quad,
:mod:`.implicit`); a per-quad LOD lets the 8-bit path serve different min
and mag filters too, deciding per quad. With LINEAR min and mag filters,
REPEAT and power-of-two levels it filters whole quads at a time
(:func:`_filter_aos_quads`, :func:`.filter8.filter_quads`; the same bits).
"""
from __future__ import annotations

import numpy as np

from ..linearf import flush_denormals
from . import filter8, filterf
from .lod import level_range, select_levels
from .state import CLAMP_TO_EDGE, LINEAR, NEAREST, REPEAT, SamplerParams, image_filter, mip_filter

F32 = np.float32

__all__ = ["sample_2d", "sample_2d_implicit", "uses_aos", "fragment_groups"]


def uses_aos(params: SamplerParams) -> bool:
    """True when llvmpipe samples an RGBA8 2D texture with ``textureLod`` on its 8-bit path."""
    simple = (REPEAT, CLAMP_TO_EDGE)
    return (params.wrap_s in simple and params.wrap_t in simple
            and image_filter(params.min_filter) == image_filter(params.mag_filter))


def linear_groups(minf: int, magf: int, is_min: np.ndarray, groups=None):
    """Which samples the float path filters linearly, and which of those wanted NEAREST.

    With different min and mag filters llvmpipe decides per vector of 8
    fragments (``groups``, see :func:`fragment_groups`): one sample needing
    LINEAR makes the whole group linear, and its NEAREST samples then get
    weights forced to 0 or 1 (``nearest_mask``).
    """
    n = is_min.shape[0]
    if minf == magf:
        return np.full(n, minf == LINEAR), np.zeros(n, bool)
    needs_linear = is_min if minf == LINEAR else ~is_min
    gid = np.arange(n) if groups is None else np.asarray(groups, np.int64)
    _, inv = np.unique(gid, return_inverse=True)
    any_lin = np.zeros(inv.max() + 1 if n else 0, bool)
    np.logical_or.at(any_lin, inv, needs_linear)
    return any_lin[inv], ~needs_linear


_GROUP_CHUNK = 65536


def fragment_groups(index: np.ndarray, width: int = 256) -> np.ndarray:
    """SIMD-vector id of each fragment of a ``width``-wide framebuffer, in row-major order.

    llvmpipe shades 4x4 blocks as two 8-wide vectors, each two rows of four
    pixels (two 2x2 quads side by side): the vector of pixel (x, y) is
    (x // 4, y // 2).
    """
    index = np.asarray(index, np.int64)
    per_row = (width + 3) // 4
    if width > 0 and width & (width - 1) == 0:
        # a power-of-two width: floor division and modulo are exactly an
        # arithmetic shift and a mask (negative indices included); in chunks,
        # so that the one temporary stays in cache (measured 3x faster on
        # 512x512 than whole-array temporaries)
        k = int(width).bit_length() - 1
        flat = index.reshape(-1)
        g = np.empty(index.shape, np.int64)
        out = g.reshape(-1)
        tmp = np.empty(min(flat.size, _GROUP_CHUNK), np.int64)
        for a in range(0, flat.size, _GROUP_CHUNK):
            b = min(a + _GROUP_CHUNK, flat.size)
            ga, ta = out[a:b], tmp[:b - a]
            np.right_shift(flat[a:b], k + 1, out=ga)
            ga *= per_row
            np.bitwise_and(flat[a:b], width - 1, out=ta)
            ta >>= 2
            ga += ta
        return g
    x, y = index % width, index // width
    return (y // 2) * per_row + x // 4


def _per_level(levels, lv, fn, n, dtype):
    out = np.zeros((n, 4), dtype)
    for L in np.unique(lv):
        sel = np.nonzero(lv == L)[0]
        out[sel] = fn(levels[int(L)], sel)
    return out


def sample_2d(levels, params, coords: np.ndarray, lod: np.ndarray, groups=None) -> np.ndarray:
    """Sample a 2D RGBA8 texture at explicit LODs, as llvmpipe's ``textureLod``.

    Parameters
    ----------
    levels : list of numpy.ndarray
        (H, W, 4) uint8 mip levels, level 0 first (a complete chain from 0 to
        at least the last level sampled).
    params : SamplerParams or dict
        Sampler state (a dict is passed to :meth:`SamplerParams.from_dict`).
    coords : numpy.ndarray
        (N, 2) float32 (s, t).
    lod : numpy.ndarray
        (N,) float32 explicit LODs.
    groups : numpy.ndarray, optional
        (N,) int SIMD-vector ids (:func:`fragment_groups`); by default each
        sample is its own vector.

    Returns
    -------
    numpy.ndarray
        (N, 4) float32.
    """
    # Huge or infinite inputs are defined by x86 conversion rules (see
    # filter8.cvt_i32), so numpy's overflow / invalid warnings are noise here.
    with np.errstate(invalid="ignore", over="ignore"):
        return _sample_2d(levels, params, coords, lod, groups)


def _prepare(levels, params, coords):
    if isinstance(params, dict):
        params = SamplerParams.from_dict(params)
    if isinstance(levels, np.ndarray):
        levels = [levels]
    # the JIT runs with DAZ: denormal coordinates and LODs read as zero
    coords = flush_denormals(np.asarray(coords, F32).reshape(-1, 2))
    return levels, params, coords


def _sample_2d(levels, params, coords, lod, groups):
    levels, params, coords = _prepare(levels, params, coords)
    n = coords.shape[0]
    lod = np.asarray(lod, F32)
    # a single LOD (a plan without a LOD stage passes 0) is flushed once
    lod = np.broadcast_to(flush_denormals(lod), (n,)) if lod.ndim == 0 else flush_denormals(np.broadcast_to(lod, (n,)))
    sel = select_levels(lod, params, len(levels))
    return _filter(levels, params, coords, sel, groups, uses_aos(params), None)


def sample_2d_implicit(levels, params, coords: np.ndarray, width: int = 256, packed: bool = False) -> np.ndarray:
    """llvmpipe's ``texture(tex, st)`` for samples laid out as fragments, row-major.

    The LOD comes from each 2x2 quad's coordinate differences
    (:mod:`.implicit`); ``coords`` must hold whole rows of quads (N a
    multiple of ``2 * width``), sample ``i`` at framebuffer pixel
    ``(i % width, i // width)``. Per-quad LOD lets the 8-bit path take
    different min and mag filters, chosen per quad (it samples one quad at
    a time).

    ``packed``: where the quad-plane 8-bit path serves the lookup, return
    its (N,) uint64 texels (unorm8 codes in 16-bit lanes, before the
    conversion to float); otherwise (N, 4) float32 as always. ``coords``
    may be in either memory order (N, 2): columns (s and t each contiguous)
    are what the quad paths read.
    """
    from .implicit import expand_quads, ftz, implicit_levels, quad_rho2_grid

    with np.errstate(invalid="ignore", over="ignore"):
        if isinstance(params, dict):
            params = SamplerParams.from_dict(params)
        if isinstance(levels, np.ndarray):
            levels = [levels]
        # DAZ as _prepare, without a copy when there is no denormal (nothing
        # below writes to the coordinates)
        coords = ftz(np.asarray(coords, F32).reshape(-1, 2))
        n = coords.shape[0]
        if n % (2 * width):
            raise ValueError("sample_2d_implicit: coords must fill whole rows of quads")
        # rho scales by the *base* level's size (measured: base_level > 0);
        # the power-of-two test of REPEAT stays on level 0
        hb, wb = levels[level_range(params, len(levels))[0]].shape[:2]
        # the level selection is elementwise: run it once per quad, then
        # give each quad's four samples its result
        # (an array returned twice, such as level0 == level1, is expanded once)
        rho2 = quad_rho2_grid(coords, width, (wb, hb), flushed=True)
        per_quad = implicit_levels(rho2.reshape(-1), params, len(levels))
        if _quads_path(levels, params, per_quad):
            return _filter_aos_quads(levels, params, coords, width, per_quad, packed)
        coords = np.ascontiguousarray(coords)
        expanded = {}
        sel = []
        for v in per_quad:
            if id(v) not in expanded:
                expanded[id(v)] = expand_quads(np.asarray(v).reshape(rho2.shape))
            sel.append(expanded[id(v)])
        simple = (REPEAT, CLAMP_TO_EDGE)
        aos = params.wrap_s in simple and params.wrap_t in simple
        if aos:
            # the 8-bit path needs each sample's quad top-left (and only
            # when min and mag filters differ); the float path its vector
            quad_tl = None
            if image_filter(params.min_filter) != image_filter(params.mag_filter):
                i = np.arange(n)
                quad_tl = (i // width // 2 * 2) * width + (i % width) // 2 * 2
            return _filter(levels, params, coords, sel, None, True, quad_tl)
        return _filter(levels, params, coords, sel, fragment_groups(np.arange(n), width), False, None)


#: samples per block on the 8-bit path: its temporaries (a few dozen
#: arrays of 2 * block uint64) then stay in cache and are recycled by the
#: allocator instead of being freshly mapped (page faults cost more than
#: the arithmetic on arrays of the full image)
AOS_BLOCK = 8192


def _filter_aos(levels, params, s, t, sel, quad_tl, pot):
    """The AoS 8-bit path (``lp_build_sample_aos``), every level in one pass.

    Each sample's taps on its level(s) are gathered from one flat packed
    array (:class:`.filter8.PackedLevels`) and filtered four channels at a
    time (:func:`.filter8.lerp8_packed`); with a mip blend, the ``l0`` and
    ``l1`` lookups of a block run as one batch. The integers are those of
    :func:`.filter8.sample_level` per level and :func:`.filter8.lerp8`.
    """
    n = s.shape[0]
    is_min, l0, l1, frac = sel
    minf, magf = image_filter(params.min_filter), image_filter(params.mag_filter)
    blend = mip_filter(params.min_filter) == LINEAR
    out = np.empty((n, 4), F32)
    if n == 0:
        return out
    # with different min / mag filters the sampled unit follows
    # lod_positive of the quad's first element: llvmpipe runs the AoS
    # sampler one quad (4 lanes) at a time, and the LOD is per quad
    use_min = None if minf == magf else is_min[quad_tl]
    lo, hi = int(l0.min()), int((l1 if blend else l0).max())
    packed = filter8.PackedLevels(levels, lo, hi)
    if blend:
        # lp_build_sample_mipmap (AoS): weight trunc(frac * 256), clamped at 0
        w8 = np.maximum(np.trunc((frac * F32(256)).astype(F32)).astype(np.int64), 0)
        if use_min is not None:
            w8 = np.where(use_min, w8, 0)
        w8 = w8.astype(np.uint64)           # the packed lerp's weight and 256 - weight
        iw8 = np.uint64(256) - w8
    for a in range(0, n, AOS_BLOCK):
        b = min(a + AOS_BLOCK, n)
        if blend:
            lv = np.concatenate([l0[a:b], l1[a:b]])
            ss, tt = np.concatenate([s[a:b], s[a:b]]), np.concatenate([t[a:b], t[a:b]])
        else:
            lv, ss, tt = l0[a:b], s[a:b], t[a:b]
        if use_min is None:
            c = filter8.sample_packed(packed, ss, tt, lv, minf, params.wrap_s, params.wrap_t, pot)
        else:
            lin = np.where(use_min[a:b], minf == LINEAR, magf == LINEAR)
            if blend:
                lin = np.concatenate([lin, lin])
            c = np.empty(lv.shape[0], np.uint64)
            for f, m in ((LINEAR, lin), (NEAREST, ~lin)):
                idx = np.nonzero(m)[0]
                if idx.size:
                    c[idx] = filter8.sample_packed(packed, ss[idx], tt[idx], lv[idx], f,
                                                   params.wrap_s, params.wrap_t, pot)
        if blend:
            # c is this block's scratch: lerp its l0 half in place with its l1 half
            c = filter8.lerp_into(c[:b - a], c[b - a:], w8[a:b], iw8[a:b])
        filterf.to_float(filter8.unpack(c), out=out[a:b])
    return out


#: samples per block on the quad-plane path (:func:`.filter8.filter_quads`)
QUAD_BLOCK = 8192


def _quads_path(levels, params, per_quad) -> bool:
    """True when :func:`_filter_aos_quads` serves ``texture()`` with this state.

    LINEAR min and mag image filters (any mip filter), REPEAT on both axes and
    power-of-two levels (level 0 decides llvmpipe's REPEAT formula, every
    sampled level must also be one for the padded layout's wrap).
    """
    if not (params.wrap_s == REPEAT and params.wrap_t == REPEAT
            and image_filter(params.min_filter) == LINEAR and image_filter(params.mag_filter) == LINEAR):
        return False
    _, l0, l1, _ = per_quad
    if l0.size == 0:
        return False
    blend = mip_filter(params.min_filter) == LINEAR
    lo, hi = int(l0.min()), int((l1 if blend else l0).max())
    return filter8.PaddedLevels.supports(levels, 0, 0) and filter8.PaddedLevels.supports(levels, lo, hi)


def _filter_aos_quads(levels, params, coords, width, per_quad, packed: bool = False):
    """The AoS 8-bit path for ``texture()`` with LINEAR filters and POT REPEAT, a quad at a time.

    The integers of :func:`_filter_aos` (per-sample levels expanded from the
    quads): each block of quad rows is filtered as four planes of quad
    corners sharing per-quad level data (:func:`.filter8.filter_quads`),
    the mip blend ``lerp(c0, c1, trunc(frac * 256))`` (``lp_build_sample_mipmap``)
    weighted per quad, and the result put back in row-major order: (N, 4)
    float32, or with ``packed`` the (N,) uint64 codes in 16-bit lanes.
    """
    _, l0, l1, frac = per_quad
    n = coords.shape[0]
    h2, w2 = n // width // 2, width // 2
    blend = mip_filter(params.min_filter) == LINEAR
    l0 = l0.reshape(h2, w2)
    lo, hi = int(l0.min()), int((l1 if blend else l0).max())
    padded = filter8.padded_levels(levels, lo, hi)
    if blend:
        l1 = l1.reshape(h2, w2)
        # lp_build_sample_mipmap (AoS): weight trunc(frac * 256), clamped at 0
        w8 = np.maximum(np.trunc((frac * F32(256)).astype(F32)).astype(np.int64), 0)
        # in all four 16-bit lanes, for filter8.lerp16_into (on uint16 views)
        w8 = (w8.astype(np.uint64) * np.uint64(0x0001_0001_0001_0001)).reshape(h2, w2)
        iw8 = (np.uint64(256 * 0x0001_0001_0001_0001) - w8).view(np.uint16)
        w8 = w8.view(np.uint16)
    # planes: s[a, b, i, j] is the sample at pixel (2j + b, 2i + a)
    s = np.ascontiguousarray(coords[:, 0].reshape(h2, 2, w2, 2).transpose(1, 3, 0, 2))
    t = np.ascontiguousarray(coords[:, 1].reshape(h2, 2, w2, 2).transpose(1, 3, 0, 2))
    out = np.empty(n, np.uint64) if packed else np.empty((n, 4), F32)
    rb = max(1, QUAD_BLOCK // (4 * w2))
    # each block's largest |coordinate| (NaN if one is NaN), for the
    # magic-number rounding's range check (filter8.filter_quads)
    starts = np.arange(0, n, 2 * width * rb)
    bounds = np.maximum.reduce([np.maximum(np.maximum.reduceat(c, starts), -np.minimum.reduceat(c, starts))
                                for c in (coords[:, 0], coords[:, 1])]).tolist()
    rows = np.empty((rb, 2, w2, 2), np.uint64)
    scratch = {}
    lv = np.stack([l0, l1]) if blend else l0[None]
    # a blend of weight 0 is its first level exactly ((a*256 + b*0 + 128) >> 8 == a): blocks where
    # every quad has weight 0 (magnified ones, l0 == l1) filter one level
    mixed = w8.view(np.uint64).any(axis=1) if blend else None
    for r0 in range(0, h2, rb):
        r1 = min(r0 + rb, h2)
        sb, tb = s[:, :, r0:r1], t[:, :, r0:r1]
        mix = blend and bool(mixed[r0:r1].any())
        c = filter8.filter_quads(padded, sb, tb, lv[:2 if mix else 1, r0:r1], bounds[r0 // rb], scratch)
        if mix:
            filter8.lerp16_into(c[0].view(np.uint16), c[1].view(np.uint16), w8[r0:r1], iw8[r0:r1])
        c = c[0]
        blk = out[2 * width * r0:2 * width * r1].reshape(r1 - r0, 2, w2, 2) if packed else rows[:r1 - r0]
        for a in (0, 1):            # back to row-major order (four copies with
            for b in (0, 1):        # long inner loops beat one transposed copy)
                blk[:, a, :, b] = c[a, b]
        if not packed:
            filterf.to_float(filter8.unpack(blk.reshape(-1)), out=out[2 * width * r0:2 * width * r1])
    return out


def _filter(levels, params, coords, sel, groups, aos, quad_tl):
    n = coords.shape[0]
    s, t = coords[:, 0], coords[:, 1]
    is_min, l0, l1, frac = sel
    minf, magf = image_filter(params.min_filter), image_filter(params.mag_filter)
    blend = mip_filter(params.min_filter) == LINEAR
    ws, wt = params.wrap_s, params.wrap_t
    h0, w0 = levels[0].shape[:2]
    pot = (w0 & (w0 - 1) == 0, h0 & (h0 - 1) == 0)

    if aos:
        return _filter_aos(levels, params, s, t, sel, quad_tl, pot)

    border = np.clip(np.asarray(params.border_color, F32), F32(0), F32(1)).astype(F32)
    linear, nearest_mask = linear_groups(minf, magf, is_min, groups)

    def ff(lv):
        def one(tex, sel):
            out = np.empty((sel.size, 4), F32)
            lin = linear[sel]
            a, b = sel[lin], sel[~lin]
            if a.size:
                out[lin] = filterf.sample_level(tex, s[a], t[a], LINEAR, ws, wt, border, nearest_mask[a], pot)
            if b.size:
                out[~lin] = filterf.sample_level(tex, s[b], t[b], NEAREST, ws, wt, border, pot=pot)
            return out
        return _per_level(levels, lv, one, n, F32)

    c = ff(l0)
    if blend:
        c = filterf.lerpf(frac[:, None], c, ff(l1))
    return c.astype(F32)
