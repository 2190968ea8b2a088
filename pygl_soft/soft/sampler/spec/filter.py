"""The ``spec`` profile's filters: NEAREST, LINEAR (eq. 8.11 and its 1D / 3D forms), mip blend.

Float64 weights: LINEAR is the weighted sum of the 2^k taps with weights the
products of ``(1 - alpha)`` / ``alpha`` per axis; the mip blend (8.14.3) is
``(1 - frac) tau1 + frac tau2``. A tap of weight zero contributes nothing
(the sum is read mathematically: ``0 * Inf`` does not make a NaN), so an
infinite texel spreads only where it has weight.

Depth compare (8.23.1): with COMPARE_REF_TO_TEXTURE each texel the filter
reads (border texels included) is first replaced by the 0 / 1 result of
``D_ref FUNC D_t`` (:func:`compare_texels`), and those results are
filtered with the same weights ("compare per texel, then filter"). Texel
offsets (8.14.2) are added to the integer locations (:mod:`.wrap`).
Seamless cube maps (8.13.1): :func:`filter_cube_seamless`.
"""
from __future__ import annotations

import itertools

import numpy as np

from ..state import LINEAR
from . import wrap as W

F64 = np.float64

__all__ = ["filter_level", "blend", "compare_texels", "filter_cube_seamless", "COMPARE_OPS"]

#: GL compare functions (NEVER .. ALWAYS) as comparisons ``ref OP texel`` (8.23.1, Table 8.23)
COMPARE_OPS = {0x0200: lambda r, d: np.zeros(np.broadcast(r, d).shape, bool), 0x0201: np.less,
               0x0202: np.equal, 0x0203: np.less_equal, 0x0204: np.greater, 0x0205: np.not_equal,
               0x0206: np.greater_equal, 0x0207: lambda r, d: np.ones(np.broadcast(r, d).shape, bool)}


def compare_texels(texel: np.ndarray, compare) -> np.ndarray:
    """(N, C) texels -> (N, 4) 0.0 / 1.0 results of ``D_ref FUNC D_t`` (8.23.1).

    ``compare`` is ``(func, ref)``: a GL compare function and the (N,) float64
    references, already clamped to [0, 1] for fixed-point depth (the texels
    are, being unorm). ``D_t`` is channel 0. NaN compares false under every
    function but NOTEQUAL (IEEE comparisons).
    """
    func, ref = compare
    with np.errstate(invalid="ignore"):
        r = COMPARE_OPS[int(func)](np.asarray(ref, F64), texel[:, 0])
    return np.repeat(r.astype(F64)[:, None], 4, axis=1)


def _wsum(w, v):
    """sum of w * v over taps, zero weights dropped; w (N,), v (N, 4)."""
    with np.errstate(invalid="ignore", over="ignore"):
        return np.where((w == 0)[:, None], 0.0, w[:, None] * v)


def blend(a: np.ndarray, b: np.ndarray, frac: np.ndarray) -> np.ndarray:
    """``(1 - frac) a + frac b`` per sample, zero-weight terms dropped."""
    frac = np.asarray(frac, F64)
    with np.errstate(invalid="ignore", over="ignore"):
        return _wsum(1.0 - frac, a) + _wsum(frac, b)


def filter_level(tex: np.ndarray, us, wraps, img_filter: int, border: np.ndarray, layer=None, offsets=None,
                 compare=None) -> np.ndarray:
    """One level: (N, 4) float64 samples.

    Parameters
    ----------
    tex : numpy.ndarray
        Decoded float64 texels, (W, 4), (H, W, 4) or (D, H, W, 4); with
        ``layer`` one more leading axis of layers.
    us : list of numpy.ndarray
        Texel-space coordinates per filtered axis, x first (:func:`.wrap.texel_space`).
    wraps : list of int
    img_filter : NEAREST or LINEAR
    border : numpy.ndarray
        (4,) float64 border colour.
    layer : numpy.ndarray, optional
        (N,) int64 layer (or cube face) index.
    offsets : sequence, optional
        Texel offsets per filtered axis (ints or (N,) int arrays).
    compare : tuple, optional
        ``(func, ref)`` for depth compare: each texel is compared before it
        is weighted (:func:`compare_texels`).
    """
    offsets = [0] * len(us) if offsets is None else list(offsets)
    d = len(us)
    img = tex.shape[1:] if layer is not None else tex.shape
    sizes = [img[d - 1 - k] for k in range(d)]  # x first

    def fetch(idx, inside):
        key = tuple(reversed(idx))
        if layer is not None:
            key = (layer,) + key
        v = np.where(inside[:, None], tex[key], border[None, :])
        return v if compare is None else compare_texels(v, compare)

    if img_filter != LINEAR:
        idx, inside = [], np.ones(us[0].shape, bool)
        for u, S, w, o in zip(us, sizes, wraps, offsets):
            i, ins = W.nearest_taps(u, S, w, o)
            idx.append(i)
            inside &= ins
        return fetch(idx, inside).astype(F64)
    taps = [W.linear_taps(u, S, w, o) for u, S, w, o in zip(us, sizes, wraps, offsets)]
    out = np.zeros((us[0].shape[0], 4), F64)
    for bits in itertools.product((0, 1), repeat=d):
        wgt = np.ones(us[0].shape, F64)
        inside = np.ones(us[0].shape, bool)
        idx = []
        for k, b in enumerate(bits):
            i0, i1, a, in0, in1 = taps[k]
            idx.append(i1 if b else i0)
            inside &= in1 if b else in0
            wgt = wgt * (a if b else 1.0 - a)
        out += _wsum(wgt, fetch(idx, inside))
    return out


def filter_cube_seamless(tex: np.ndarray, face: np.ndarray, us, img_filter: int, compare=None) -> np.ndarray:
    """One level of a seamless cube map (8.13.1): (N, 4) float64.

    ``tex`` is the level's decoded (6, S, S, 4) texels, ``us`` the face's
    texel-space ``(u, v)``. NEAREST: CLAMP_TO_EDGE on the face. LINEAR:
    CLAMP_TO_BORDER locations whose border texels come from the adjacent
    faces (:func:`.wrap.seamless_texel`), bilinear weights of eq. 8.11;
    with ``compare`` each texel (a corner's average of the three included:
    it averages the three compared texels) is compared first.
    """
    size = tex.shape[1]
    if img_filter != LINEAR:
        idx = [np.clip(np.floor(u).astype(np.int64), 0, size - 1) for u in us]
        v = tex[face, idx[1], idx[0]].astype(F64)
        return v if compare is None else compare_texels(v, compare)
    taps = [W.linear_taps(u, size, 0x812D) for u in us]  # CLAMP_TO_BORDER locations
    out = np.zeros((us[0].shape[0], 4), F64)
    for bi, bj in itertools.product((0, 1), repeat=2):
        a, b = taps[0][2], taps[1][2]
        # the unclamped locations (linear_taps clamps into the image)
        x = np.floor(us[0] - 0.5).astype(np.int64) + bi
        y = np.floor(us[1] - 0.5).astype(np.int64) + bj
        w = (a if bi else 1.0 - a) * (b if bj else 1.0 - b)
        out += _wsum(w, _seamless_fetch(tex, face, x, y, compare))
    return out


def _seamless_fetch(tex, face, x, y, compare):
    """Texels at locations in [-1, S] of a seamless cube level, compared first when asked."""
    if compare is None:
        return W.seamless_texel(tex, face, x, y)
    # compare before the corner average: the three texels meeting at a corner
    # are compared one by one and their 0 / 1 results averaged
    func, ref = compare
    size = tex.shape[1]
    out = np.empty((face.shape[0], 4), F64)
    corner = ((x < 0) | (x >= size)) & ((y < 0) | (y >= size))
    if (~corner).any():
        k = ~corner
        out[k] = compare_texels(W.seamless_texel(tex, face[k], x[k], y[k]), (func, np.asarray(ref)[k]))
    if corner.any():
        k = corner
        acc = np.zeros((int(k.sum()), 4), F64)
        fk, xk, yk = face[k], x[k], y[k]
        cx, cy = np.clip(xk, 0, size - 1), np.clip(yk, 0, size - 1)
        rk = np.asarray(ref)[k]
        for xx, yy in ((cx, cy), (xk, cy), (cx, yk)):  # own corner texel, across u, across v
            acc += compare_texels(W.seamless_texel(tex, fk, xx, yy), (func, rk))
        out[k] = acc / 3.0
    return out
