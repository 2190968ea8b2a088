"""llvmpipe 22.3's anisotropic filter (GL_TEXTURE_MAX_ANISOTROPY > 1): an elliptical weighted average.

Followed: ``gallivm/lp_bld_sample_soa.c`` ``lp_build_sample_aniso`` (a
Heckbert EWA over NEAREST texels with a Gaussian look-up table) and
``lp_bld_sample.c`` ``lp_build_pmin``; measured against llvmpipe.

* gallium keeps ``max_anisotropy`` in a 5-bit unsigned field: Mesa clamps
  the GL value to 16 and the field truncates it, so 1 <= value < 2 is
  isotropic (measured: 1.5 samples exactly as 1) and 2.7 acts as 2.
* Derivatives are always the 2x2 quad's (``TR - TL``, ``BL - TL`` of s, t),
  also for ``textureGrad`` (the gradients are ignored) and ``textureLod``
  (the explicit LOD picks the level, the quad still shapes the ellipse).
* Level: ``pmin^2 = minps(px^2, py^2)`` of the base-level-scaled
  derivatives (``px^2 = (W dsdx)^2 + (H dtdx)^2``); Mesa's test that would
  clamp pmin by ``max_anisotropy`` compares ``pmin2 > pmin2 * aniso^2`` and
  never fires, so the anisotropy value itself has no further effect.
  ``lambda = 0.5 * fast_log2(pmin^2)`` plus biases and clamps as usual
  (:func:`.derivs.select_lod`), level ``first + trunc(lambda)`` clamped; no
  mip blend, no min / mag distinction (magnified pixels are filtered too).
  A min filter without mipmaps still selects a level this way when it
  differs from the mag filter, one per SIMD vector (its first lane's:
  ``num_mips = 1``); with equal filters the level is the base level.
* Ellipse at that level, all float32, unfused: ``u = (W0 dsdx, W0 dsdy) *
  2^-L``, ``v = (H0 dtdx, H0 dtdy) * 2^-L`` (W0, H0 of level 0; the four
  terms take the levels of the quad's TL, TR, BL, BR lanes in turn, which
  differ only with a per-pixel bias / LOD),
  ``A = v.v + 1``, ``B = -2 u.v``, ``C = u.u + 1``, ``F = A C - B^2 / 4``,
  ``d = 4 A C - B^2``, half box ``2 / d * sqrt(d C F)`` and ``2 / d * sqrt(A d F)``,
  ``A, B, C *= 1023 / F``; centre ``s W0 2^-L - 0.5``; the box from
  ``floor`` / ``ceil``; ``q`` updated incrementally along each row; weight
  ``table[max(trunc(q), 0) & 1023]`` while ``trunc(q) <= 1023``; texel
  ``NEAREST`` at ``(u / W_L, v / H_L)`` with the sampler's wraps;
  ``colour += texel * w``, ``den += w``; result ``colour / den``, or the
  bilinear sample at the level where ``den == 0``. Swizzle last.
* The table is ``float32(%.6f % expf(-2 * i / 1023))`` (reproduces Mesa's
  1024 literals exactly).

Not modelled: lanes of one SIMD vector whose boxes differ add ``texel * 0``
for the extra iterations, which only matters for Inf / NaN texels (a lane
then gets NaN from a neighbour's box). llvmpipe 22.3 crashes (SIGSEGV,
measured) on 1D textures and on ``textureLod`` with a min filter without
mipmaps that differs from the mag filter; 1D is refused here, the second
case returns the filter as modelled (no reference to compare with).
"""
from __future__ import annotations

import numpy as np

from ..linearf import flush_denormals
from .filter8 import cvt_i32
from .sample_nd import TARGET_DIMS, _levelf
from .state import LINEAR, NEAREST, image_filter, mip_filter
from .texels import apply_swizzle, border_value, texels_float

F32 = np.float32

__all__ = ["sample_aniso", "weight_table", "effective_anisotropy"]

#: taps per axis the model runs at most (llvmpipe runs the whole box, however long)
MAX_BOX = 4096
#: lanes x taps handled per block of one row
_BLOCK = 1 << 16


def effective_anisotropy(value: float) -> int:
    """GL_TEXTURE_MAX_ANISOTROPY as llvmpipe uses it: ``trunc(min(value, 16))`` (a 5-bit field)."""
    return int(min(float(value), 16.0))


def weight_table() -> np.ndarray:
    """The 1024 EWA weights: ``float32`` of ``expf(-2 * i / 1023)`` printed with 6 decimals."""
    k = np.arange(1024)
    arg = (F32(-2) * (k.astype(F32) / F32(1023)).astype(F32)).astype(F32)
    e = np.exp(arg.astype(np.float64)).astype(F32)          # correctly rounded expf
    return np.array([float(f"{float(x):.6f}") for x in e], F32)


_TABLE = None


def _f(x):
    return flush_denormals(np.asarray(x, F32))


def _nearest(levels, fmt, params, target, s, t, rest, level, filt=NEAREST):
    """Unswizzled float-path texels at (s, t[, r / layer]) on ``level`` (one per sample).

    The anisotropic filter never runs on the 8-bit AoS path, so texels are
    converted as the float path does (``texels_float``: RGB565 as 5/6-bit
    unorm, not expanded to 8 bits) and fetched with the sampler's wraps and
    border (``sample_nd._levelf``); ``filt`` LINEAR is the ``den == 0``
    fallback (``lp_build_sample_image_linear``).
    """
    d, layered = TARGET_DIMS[target]
    p = params
    wraps = [p["wrap_s"], p["wrap_t"], p["wrap_r"]][:d]
    shape = levels[0].shape[:-1]
    if layered:
        nl = shape[0]
        shape = shape[1:]
    pots = [int(sz) & (int(sz) - 1) == 0 for sz in reversed(shape)]
    border = border_value(fmt, p["border_color"])
    cs = [s, t] + ([rest] if d == 3 else [])
    lv = np.broadcast_to(np.asarray(level, np.int64), s.shape)
    if layered:
        layer = np.clip(cvt_i32(np.rint(rest)), 0, nl - 1)   # lp_build_layer_coord
    out = np.empty((s.shape[0], 4), F32)
    for L in np.unique(lv):
        idx = np.nonzero(lv == L)[0]
        tex = texels_float(fmt, levels[int(L)])
        groups = [(tex, idx)]
        if layered:
            groups = [(tex[int(ly)], idx[layer[idx] == ly]) for ly in np.unique(layer[idx])]
        for tx, sub in groups:
            out[sub] = _levelf(tx, [c[sub] for c in cs], wraps, pots, filt, border)
    return out


def _row(j, rows, v0, u0, nu, tex_v, U, B, C, dq_base, q_base, ddq, wl, hl, lv, rest, levels, fmt, params,
         target, colour, den):
    """One box row ``v = v0 + j`` of the lanes ``rows``: accumulate into ``colour`` and ``den`` in place.

    Along the row ``q += dq; dq += ddq`` and ``colour += texel * w`` are
    sequential float32 additions: ``numpy.add.accumulate`` runs them in
    order (no FTZ inside the runs; their values are far from denormal).
    """
    vv = v0[rows] + j
    V = _f(vv.astype(F32) - tex_v[rows])
    dq0 = _f(_f(V * B[rows]) + dq_base[rows])
    q0 = _f(_f(_f(_f(C[rows] * V) + _f(B[rows] * U[rows])) * V) + q_base[rows])
    K = int(nu[rows].max())
    R = rows.size
    inc = np.empty((R, K), F32)
    inc[:, 0] = dq0
    inc[:, 1:] = ddq[rows, None]
    dqs = np.add.accumulate(inc, axis=1, dtype=F32)
    inc[:, 0] = q0
    inc[:, 1:] = dqs[:, :-1]
    qs = np.add.accumulate(inc, axis=1, dtype=F32)
    qi = cvt_i32(np.trunc(qs))
    ok = (np.arange(K)[None, :] < nu[rows, None]) & (qi <= 1023)
    w = np.where(ok, _TABLE[np.maximum(qi, 0) & 1023], F32(0)).astype(F32)
    r_idx, k_idx = np.nonzero(ok)
    if not r_idx.size:
        return
    lanes = rows[r_idx]
    ns = _f((u0[lanes] + k_idx).astype(F32) / wl[lanes])
    nt = _f(vv[r_idx].astype(F32) / hl[lanes])
    tex = _nearest(levels, fmt, params, target, ns, nt, None if rest is None else rest[lanes], lv[lanes])
    seq = np.zeros((R, K + 1, 4), F32)
    seq[:, 0] = colour[rows]
    seq[r_idx, k_idx + 1] = _f(tex * w[r_idx, k_idx, None])
    colour[rows] = np.add.accumulate(seq, axis=1, dtype=F32)[:, -1]
    dseq = np.zeros((R, K + 1), F32)
    dseq[:, 0] = den[rows]
    dseq[:, 1:] = w
    den[rows] = np.add.accumulate(dseq, axis=1, dtype=F32)[:, -1]


def sample_aniso(levels, fmt, p, wrap_r, swizzle, max_aniso, coords, *, target="2D", bias=None, grads=None,
                 lod=None, unit_bias=0.0, groups=None, width=256):
    """The EWA filter for every sample (see the module docstring).

    Parameters
    ----------
    levels, fmt
        As :func:`.sample_nd.sample_nd`.
    p : SamplerParams
    wrap_r : int
    swizzle : sequence of 4 GL enums or None
    max_aniso : float
        GL_TEXTURE_MAX_ANISOTROPY (> 1 after truncation, or this is not called).
    coords : numpy.ndarray
        (N, 2) or (N, 3) float32 (s, t[, layer]) in fragment order (N a
        multiple of ``2 * width``).
    target : {'2D', '2D_ARRAY', '3D'}
        3D: the ellipse is in (s, t) only; r goes to the NEAREST fetch.
    bias, lod : numpy.ndarray, optional
        Shader bias / explicit LOD (level choice only).
    grads
        Ignored (llvmpipe uses the quad's differences).
    unit_bias : float
    groups, width
        Fragment layout: SIMD-vector ids (the level is per vector when the
        min filter has no mipmaps but differs from the mag filter).

    Returns
    -------
    numpy.ndarray
        (N, 4) float32.
    """
    from .derivs import _as_dict, level_range, quad_derivatives, select_lod

    global _TABLE
    if _TABLE is None:
        _TABLE = weight_table()
    if target not in ("2D", "2D_ARRAY", "3D"):
        raise NotImplementedError(f"anisotropic filtering of {target} textures is not modelled")
    d, layered = TARGET_DIMS[target]
    coords = flush_denormals(np.asarray(coords, F32))
    n = coords.shape[0]
    s, t = coords[:, 0], coords[:, 1]
    # a layer, or a 3D texture's r: passed through to the NEAREST fetch
    rest = coords[:, 2] if (layered or d == 3) else None
    shape0 = levels[0].shape[:-1][1:] if layered else levels[0].shape[:-1]
    H0, W0 = int(shape0[-2]), int(shape0[-1])
    first, last = level_range(p, len(levels))
    ddx, ddy = quad_derivatives(coords[:, :2], width)
    # lp_build_pmin: scaled by the base level's size
    wb, hb = F32(max(1, W0 >> first)), F32(max(1, H0 >> first))
    sx, sy = _f(ddx[:, 0] * wb), _f(ddy[:, 0] * wb)
    tx, ty = _f(ddx[:, 1] * hb), _f(ddy[:, 1] * hb)
    px2 = _f(_f(sx * sx) + _f(tx * tx))
    py2 = _f(_f(sy * sy) + _f(ty * ty))
    pmin2 = np.where(px2 < py2, px2, py2).astype(F32)       # minps
    if lod is not None:
        _, lv, _, _ = select_lod(None, True, p, len(levels), explicit_lod=np.broadcast_to(np.asarray(lod, F32), (n,)),
                                 unit_bias=unit_bias, aniso=True)
    else:
        sb = None if bias is None else np.broadcast_to(np.asarray(bias, F32), (n,))
        _, lv, _, _ = select_lod(pmin2, True, p, len(levels), shader_bias=sb, unit_bias=unit_bias, aniso=True)
    minf, magf = image_filter(p.min_filter), image_filter(p.mag_filter)
    no_mip = mip_filter(p.min_filter) is None or (last == 0 and float(p.max_lod) > 0)
    per_element = not no_mip and (bias is not None or grads is not None or lod is not None)
    if minf != magf and no_mip:
        # no mip filter but a LOD (min != mag): llvmpipe keeps one mip level
        # per SIMD vector (num_mips = 1), its first lane's (measured)
        gid = np.arange(n) if groups is None else np.asarray(groups, np.int64)
        _, inv = np.unique(gid, return_inverse=True)
        first_lane = np.full(inv.max() + 1 if n else 0, n, np.int64)
        np.minimum.at(first_lane, inv, np.arange(n))
        lv = lv[first_lane[inv]]
    params = _as_dict(p, wrap_r, None)

    # ellipse at the level, from level 0's size scaled by 2^-level
    scaling = (F32(1) / (F32(2) ** lv.astype(F32))).astype(F32)
    # the packed (dsdx, dsdy, dtdx, dtdy) sit in lanes TL, TR, BL, BR of the
    # quad and each is scaled by its own lane's level before the ellipse is
    # formed (with a per-pixel level the quad mixes its lanes' levels: measured)
    i = np.arange(n)
    tl = (i // width // 2 * 2) * width + (i % width) // 2 * 2
    ux = _f(_f(ddx[:, 0] * F32(W0)) * scaling[tl])
    uy = _f(_f(ddy[:, 0] * F32(W0)) * scaling[tl + 1])
    vx = _f(_f(ddx[:, 1] * F32(H0)) * scaling[tl + width])
    vy = _f(_f(ddy[:, 1] * F32(H0)) * scaling[tl + width + 1])
    with np.errstate(all="ignore"):
        A = _f(_f(_f(vx * vx) + _f(vy * vy)) + F32(1))
        B = _f(_f(_f(ux * vx) + _f(uy * vy)) * F32(-2))
        C = _f(_f(_f(ux * ux) + _f(uy * uy)) + F32(1))
        BB = _f(B * B)
        AC = _f(A * C)
        Fv = _f(AC - _f(BB / F32(4)))
        dd = _f(_f(F32(0) - BB) + _f(AC * F32(4)))
        box_u = _f(_f(F32(2) / dd) * np.sqrt(_f(_f(dd * C) * Fv)))
        box_v = _f(_f(F32(2) / dd) * np.sqrt(_f(_f(A * dd) * Fv)))
        scale = _f(F32(1023) / Fv)
        A, B, C = _f(A * scale), _f(B * scale), _f(C * scale)
        ddq = _f(A * F32(2))
        width0 = _f(F32(W0) * scaling)
        height0 = _f(F32(H0) * scaling)
        tex_u = _f(_f(s * width0) + F32(-0.5))
        tex_v = _f(_f(t * height0) + F32(-0.5))
        u0 = cvt_i32(np.floor(_f(tex_u - box_u)))
        u1 = cvt_i32(np.ceil(_f(tex_u + box_u)))
        v0 = cvt_i32(np.floor(_f(tex_v - box_v)))
        v1 = cvt_i32(np.ceil(_f(tex_v + box_v)))
        U = _f(u0.astype(F32) - tex_u)
        dq_base = _f(_f(_f(U * F32(2)) + F32(1)) * A)
        q_base = _f(_f(U * U) * A)
        # llvmpipe loops over the whole box (for a huge finite box: a very long
        # time); the model stops after MAX_BOX taps per axis
        nu = np.clip(u1 - u0 + 1, 0, MAX_BOX)
        nv = np.clip(v1 - v0 + 1, 0, MAX_BOX)
        # the divisors of the texel coordinates: the level's size, taken with
        # swizzles (0,0,0,0,4,4,4,4) / (1,...,5) from the size vector; with one
        # level per lane (bias / gradients / LOD with mipmaps) that reads lane
        # 0's level for the left quad of the vector and lane 1's for the
        # right quad (measured); the fetch itself uses the lane's own level
        lvdim = lv
        if per_element:
            x, y = i % width, i // width
            lane0 = (y // 2 * 2) * width + x // 4 * 4
            lvdim = np.where((x % 4) // 2 == 0, lv[lane0], lv[np.minimum(lane0 + 1, n - 1)])
        wl = np.array([lvl.shape[-2] for lvl in levels], np.int64)[lvdim].astype(F32)
        hl = np.array([lvl.shape[-3] for lvl in levels], np.int64)[lvdim].astype(F32)

        colour = np.zeros((n, 4), F32)
        den = np.zeros(n, F32)
        for j in range(int(nv.max()) if n else 0):
            rows_all = np.nonzero(j < nv)[0]
            # rows of lanes in chunks, so that a chunk's (lanes x taps) block stays small
            k_all = nu[rows_all]
            order = rows_all[np.argsort(k_all, kind="stable")]
            start = 0
            while start < order.size:
                kmax = int(nu[order[min(order.size - 1, start + 255)]])
                stop = min(order.size, start + max(1, _BLOCK // max(kmax, 1)))
                rows = order[start:stop]
                start = stop
                _row(j, rows, v0, u0, nu, tex_v, U, B, C, dq_base, q_base, ddq, wl, hl, lv, rest,
                     levels, fmt, params, target, colour, den)
        out = _f(colour / den[:, None])
        zero = den == 0
        if zero.any():
            z = np.nonzero(zero)[0]
            out[z] = _nearest(levels, fmt, params, target, s[z], t[z], None if rest is None else rest[z], lv[z],
                              filt=LINEAR)
    return apply_swizzle(out.astype(F32), swizzle)
