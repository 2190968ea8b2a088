"""The ``spec`` profile's texel decode: stored texels -> exact float64 values.

* unorm: ``v / (2^b - 1)`` (GL 4.6 eq. 2.1), a true division;
* sRGB (8.24): ``c = v / 255``; ``c / 12.92`` for ``c <= 0.04045``, else
  ``((c + 0.055) / 1.055) ^ 2.4`` (IEC 61966-2-1); alpha stays linear;
* snorm: ``max(v / (2^(b-1) - 1), -1)`` (eq. 2.2);
* half and float: the stored value;
* the base-format rebase (R -> (R, 0, 0, 1), L -> (L, L, L, 1), ...) and the
  border colour (clamped to [0, 1] for unorm / sRGB, [-1, 1] for snorm) are
  GL's, shared with the llvmpipe profile (:func:`..texels.rebase_index`).
"""
from __future__ import annotations

import numpy as np

from ..texels import rebase_index

F64 = np.float64

__all__ = ["decode", "srgb_to_linear", "border_value"]


def srgb_to_linear(v) -> np.ndarray:
    """8-bit sRGB codes -> linear float64 by the exact IEC 61966-2-1 formula."""
    c = np.asarray(v).astype(F64) / 255.0
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def _rebase(chans, fmt):
    out = np.empty(chans.shape[:-1] + (4,), F64)
    for k, src in enumerate(rebase_index(fmt)):
        out[..., k] = 0.0 if src == "Z" else 1.0 if src == "O" else chans[..., src]
    return out


def decode(fmt, stored: np.ndarray) -> np.ndarray:
    """(..., channels) stored texels -> (..., 4) float64, rebased."""
    v = np.asarray(stored)
    out = np.empty(v.shape, F64)
    for k, b in enumerate(fmt.bits):
        c = v[..., k]
        if fmt.kind in ("float", "half"):
            out[..., k] = c.astype(F64)
        elif fmt.kind == "srgb" and fmt.channel_names[k] != "A":
            out[..., k] = srgb_to_linear(c)
        elif fmt.kind in ("unorm", "srgb"):
            out[..., k] = c.astype(F64) / float((1 << b) - 1)
        elif fmt.kind == "snorm":
            out[..., k] = np.maximum(c.astype(F64) / float((1 << (b - 1)) - 1), -1.0)
        else:
            raise NotImplementedError(f"spec texels: {fmt.kind} format {fmt.pipe} not modelled")
    return _rebase(out, fmt)


def border_value(fmt, border) -> np.ndarray:
    """(4,) float64 border colour: clamped by kind, then rebased as a texel."""
    b = np.asarray(border, F64).reshape(4)
    if fmt.kind in ("unorm", "srgb"):
        b = np.clip(b, 0.0, 1.0)
    elif fmt.kind == "snorm":
        b = np.clip(b, -1.0, 1.0)
    comp = {"R": 0, "G": 1, "B": 2, "A": 3, "L": 0, "I": 0}
    return _rebase(np.array([b[comp[n]] for n in fmt.channel_names], F64), fmt)
