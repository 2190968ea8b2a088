"""The ``spec`` profile's filters: NEAREST, LINEAR (eq. 8.11 and its 1D / 3D forms), mip blend.

Float64 weights: LINEAR is the weighted sum of the 2^k taps with weights the
products of ``(1 - alpha)`` / ``alpha`` per axis; the mip blend (8.14.3) is
``(1 - frac) tau1 + frac tau2``. A tap of weight zero contributes nothing
(the sum is read mathematically: ``0 * Inf`` does not make a NaN), so an
infinite texel spreads only where it has weight.
"""
from __future__ import annotations

import itertools

import numpy as np

from ..state import LINEAR
from . import wrap as W

F64 = np.float64

__all__ = ["filter_level", "blend"]


def _wsum(w, v):
    """sum of w * v over taps, zero weights dropped; w (N,), v (N, 4)."""
    with np.errstate(invalid="ignore", over="ignore"):
        return np.where((w == 0)[:, None], 0.0, w[:, None] * v)


def blend(a: np.ndarray, b: np.ndarray, frac: np.ndarray) -> np.ndarray:
    """``(1 - frac) a + frac b`` per sample, zero-weight terms dropped."""
    frac = np.asarray(frac, F64)
    with np.errstate(invalid="ignore", over="ignore"):
        return _wsum(1.0 - frac, a) + _wsum(frac, b)


def filter_level(tex: np.ndarray, us, wraps, img_filter: int, border: np.ndarray, layer=None) -> np.ndarray:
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
    """
    d = len(us)
    img = tex.shape[1:] if layer is not None else tex.shape
    sizes = [img[d - 1 - k] for k in range(d)]  # x first

    def fetch(idx, inside):
        key = tuple(reversed(idx))
        if layer is not None:
            key = (layer,) + key
        return np.where(inside[:, None], tex[key], border[None, :])

    if img_filter != LINEAR:
        idx, inside = [], np.ones(us[0].shape, bool)
        for u, S, w in zip(us, sizes, wraps):
            i, ins = W.nearest_taps(u, S, w)
            idx.append(i)
            inside &= ins
        return fetch(idx, inside).astype(F64)
    taps = [W.linear_taps(u, S, w) for u, S, w in zip(us, sizes, wraps)]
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
