"""Implicit LOD (GLSL ``texture``) for 2D, as llvmpipe computes it per 2x2 quad.

Derivatives per quad anchored at its top-left pixel (even x, even y of the
framebuffer, y = memory row): ``ddx = TR - TL``, ``ddy = BL - TL``
(``lp_build_rho``). ``rho2 = max(fl(W*dsdx)^2 + fl(H*dtdx)^2, ...)``, each
operation rounded, W, H of the base level (GL_TEXTURE_BASE_LEVEL's image).

Level of detail (``lp_build_lod_selector``): with no LINEAR mip filter, no
bias and no MIN/MAX_LOD clamp, the integer level is
``(floor(log2(rho2)) + 1) >> 1`` from the exponent bits
(``lp_build_ilog2_sqrt``) and minification is ``rho2 > 1``; otherwise
``lambda = 0.5 * fast_log2(rho2)`` (piecewise linear between powers of two)
followed by the same bias / clamp / level rules as an explicit LOD
(:mod:`.lod`). Measured with the probe's fragment layout (quads of
arbitrary derivatives, random and power-of-two). Maxima use x86 ``maxps``
(a NaN first operand gives the second), comparisons are unordered (a NaN
rho^2 minifies and, from its exponent bits, picks the last level), and
denormal results are flushed (FTZ); all measured. Every non-cube target,
the shader bias and gradients: :mod:`.derivs`.
"""
from __future__ import annotations

import numpy as np

from ..linearf import flush_denormals
from .filter8 import cvt_i32
from .lod import _quantised_bias, adjust_lambda, level_range
from .state import LINEAR, NEAREST, SamplerParams, mip_filter

F32 = np.float32

__all__ = ["quad_rho2", "quad_rho2_grid", "expand_quads", "implicit_levels", "fast_log2", "ftz"]


_TINY = F32(2.0 ** -126)  # the smallest normal float32


def _has_denormal(x: np.ndarray) -> bool:
    """True when the float32 array ``x`` holds a (nonzero) denormal."""
    if x.size == 0:
        return False
    bits = np.abs(x).view(np.uint32)
    # |x| bits minus one: zeros wrap to 0xFFFFFFFF, denormals become
    # 0 .. 0x7FFFFE, normals, infinities and NaN stay at 0x7FFFFF and above
    bits -= np.uint32(1)
    return bool(bits.min() < np.uint32(0x7FFFFF))


def ftz(x: np.ndarray, inplace: bool = False) -> np.ndarray:
    """:func:`flush_denormals`'s values: denormal float32 become zeros of their sign.

    Returns ``x`` itself when it holds no denormal (three passes, one of
    them a reduction, instead of a copy and three passes); otherwise a
    flushed copy, or ``x`` flushed in place with ``inplace``.
    """
    x = np.asarray(x, F32)
    if not _has_denormal(x):
        return x
    if not inplace:
        x = x.copy(order="K")  # (keeps the layout: columns of an (N, 2) array stay contiguous)
    # a denormal times zero is the zero of its sign (and a zero stays itself)
    np.multiply(x, F32(0), out=x, where=np.abs(x) < _TINY)
    return x


def quad_rho2_grid(coords: np.ndarray, width: int, size, flushed: bool = False) -> np.ndarray:
    """(rows / 2, width / 2) float32 rho^2, one per 2x2 quad; N a multiple of 2 * width.

    ``flushed``: the caller has already flushed denormal coordinates (DAZ).
    ``coords`` (N, 2) may be in either memory order.
    """
    W, H = size
    c = np.asarray(coords, F32).reshape(-1, width, 2)
    if not flushed:
        c = ftz(c)
    # s and t apart: (rows / 2, width / 2) views with long inner loops
    s, t = c[..., 0], c[..., 1]
    s_tl, t_tl = s[0::2, 0::2], t[0::2, 0::2]
    # ddx = TR - TL, ddy = BL - TL, scaled: fl(W*ds), fl(H*dt), then squared
    v = np.empty((4,) + s_tl.shape, F32)
    for k, (u, tl, size_k) in enumerate(((s[0::2, 1::2], s_tl, W), (t[0::2, 1::2], t_tl, H),
                                         (s[1::2, 0::2], s_tl, W), (t[1::2, 0::2], t_tl, H))):
        np.subtract(u, tl, out=v[k])
        np.multiply(v[k], F32(size_k), out=v[k])
    np.multiply(v, v, out=v)
    # the JIT flushes denormals after each operation (FTZ / DAZ). Only a square can be one: a
    # denormal difference times an integer size <= 2^14 is below 2^-112, whose square is 0 either
    # way, and a sum of two non-negative normal or zero values is not one. So the flushes change
    # nothing unless a square is a denormal, and then they are redone exactly.
    if _has_denormal(v):
        return _quad_rho2_ftz(s, t, W, H)
    a = np.add(v[0], v[1], out=v[0])
    b = np.add(v[2], v[3], out=v[2])
    # x86 maxps: a NaN rho_x gives rho_y (measured)
    return np.where(a > b, a, b).astype(F32)


def _quad_rho2_ftz(s, t, W, H) -> np.ndarray:
    """:func:`quad_rho2_grid` with every intermediate flushed (its exact form where squares are denormal)."""
    def sq(d0, d1):
        # fl(W*ds)^2 + fl(H*dt)^2 with the JIT's FTZ after each operation
        v0 = np.multiply(ftz(d0, True), F32(W), out=d0)
        v1 = np.multiply(ftz(d1, True), F32(H), out=d1)
        v0 = ftz(np.multiply(v0, v0, out=v0), True)
        v1 = ftz(np.multiply(v1, v1, out=v1), True)
        return np.add(v0, v1, out=v0)

    s_tl, t_tl = s[0::2, 0::2], t[0::2, 0::2]
    a = sq(s[0::2, 1::2] - s_tl, t[0::2, 1::2] - t_tl)
    b = sq(s[1::2, 0::2] - s_tl, t[1::2, 0::2] - t_tl)
    return np.where(a > b, a, b).astype(F32)


def expand_quads(q: np.ndarray) -> np.ndarray:
    """(rows / 2, width / 2) per-quad values -> (N,) per sample, row-major."""
    h2, w2 = q.shape
    return np.broadcast_to(q[:, None, :, None], (h2, 2, w2, 2)).reshape(-1)


def quad_rho2(coords: np.ndarray, width: int, size) -> np.ndarray:
    """(N,) float32 rho^2 of each sample's quad; N a multiple of 2 * width."""
    return expand_quads(quad_rho2_grid(coords, width, size))


def fast_log2(x: np.ndarray) -> np.ndarray:
    """``lp_build_fast_log2``: exponent + (mantissa - 1), exact at powers of two."""
    x = np.asarray(x, F32)
    bits = x.view(np.uint32)
    e = ((bits >> 23) & 0xFF).astype(np.int32) - 127
    m = ((bits & 0x7FFFFF) | 0x3F800000).view(F32)
    return ((m - F32(1)).astype(F32) + e.astype(F32)).astype(F32)


def implicit_levels(rho2: np.ndarray, params: SamplerParams, n_levels: int):
    """(is_min, level0, level1, frac) from rho^2, as :func:`.lod.select_levels`."""
    first, last = level_range(params, n_levels)
    mf = mip_filter(params.min_filter)
    n = rho2.shape[0]
    zero = np.zeros(n, F32)
    bias = _quantised_bias(float(params.lod_bias))
    min_lod = max(float(params.min_lod), 0.0)
    max_lod = float(params.max_lod)
    simple = bias == 0 and min_lod <= 0 and max_lod >= 15 and mf != LINEAR
    if simple:
        # lp_build_ilog2_sqrt: (floor(log2(rho2)) + 1) >> 1 from the exponent bits
        is_min = ~(rho2 <= 1)  # unordered compare: a NaN rho^2 minifies (measured)
        e = ((rho2.view(np.uint32).astype(np.int64) >> 23) & 0xFF) - 127
        ip = np.maximum((e + 1) >> 1, 0)
        if mf is None:
            lv = np.full(n, first, np.int64)
        else:
            lv = np.clip(first + np.where(is_min, ip, 0), first, last)
        return is_min, lv, lv, zero
    lam = adjust_lambda((F32(0.5) * fast_log2(rho2)).astype(F32), params)
    is_min = ~(lam <= 0)
    if mf is None:
        lv = np.full(n, first, np.int64)
        return is_min, lv, lv, zero
    if mf == NEAREST:
        lv = np.clip(first + cvt_i32(np.rint(lam)), first, last)
        return is_min, lv, lv, zero
    ip = np.floor(lam)
    frac = (lam - ip).astype(F32)
    l0 = first + cvt_i32(ip)
    # below the first level: first, frac 0; at or past the last: last, frac 0
    # (np.clip and masked np.copyto rather than np.where with scalars)
    edge = (l0 < first) | (l0 >= last)
    np.minimum(np.maximum(l0, first, out=l0), last, out=l0)   # (np.clip costs more on small arrays)
    l1 = l0 + 1
    np.copyto(l1, l0, where=edge)
    np.copyto(frac, F32(0), where=edge)
    return is_min, l0, l1, frac
