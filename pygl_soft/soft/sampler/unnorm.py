"""Per-axis taps for unnormalised coordinates (GL_TEXTURE_RECTANGLE).

llvmpipe's wrap code multiplies a normalised coordinate by the level size
first (``lp_build_sample_wrap_*``: ``if (normalized_coords) coord *= length``);
rectangle textures skip that multiply and otherwise run the same formulas as
:mod:`.filter8` / :mod:`.filterf` with ``u * S`` replaced by ``u``. Only the
clamping wraps are legal on rectangles (CLAMP_TO_EDGE, CLAMP, CLAMP_TO_BORDER).
"""
from __future__ import annotations

import numpy as np

from .filter8 import _wrap_i32, cvt_i32
from .filterf import maxps, minps
from .state import CLAMP, CLAMP_TO_BORDER, CLAMP_TO_EDGE

F32 = np.float32
_HALF = F32(0.5)

__all__ = ["nearest8", "linear8", "nearestf", "linearf"]


def _off_i(i, offset):
    return i if offset is None else _wrap_i32(i + np.asarray(offset, np.int64))


def _off_f(u, offset):
    u = u.astype(F32)
    return u if offset is None else (u + np.asarray(offset).astype(F32)).astype(F32)


def nearest8(u, size, wrap, offset=None):
    """AoS NEAREST index: ``clamp(floor(u) + offset, 0, S-1)``."""
    return np.clip(_off_i(cvt_i32(np.floor(u.astype(F32))), offset), 0, size - 1)


def linear8(u, size, wrap, offset=None):
    """AoS LINEAR (i0, i1, w): ``c = rne(u * 256) - 128``, ``i0 = (c >> 8) + offset``,
    CLAMP_TO_EDGE clamps both taps."""
    c = _wrap_i32(cvt_i32(np.rint((u.astype(F32) * F32(256)).astype(F32))) - 128)
    i0 = _off_i(c >> 8, offset)
    return np.clip(i0, 0, size - 1), np.clip(i0 + 1, 0, size - 1), c & 255


def nearestf(u, size, wrap, offset=None):
    """Float-path NEAREST (index, inside); the offset is added to the float
    coordinate for CLAMP / CLAMP_TO_EDGE and to the integer index for
    CLAMP_TO_BORDER (``lp_build_sample_wrap_nearest``)."""
    if wrap == CLAMP_TO_BORDER:
        i = _off_i(cvt_i32(np.floor(u.astype(F32))), offset)
    else:
        i = cvt_i32(np.floor(_off_f(u, offset)))
    inside = np.ones(u.shape, bool)
    if wrap == CLAMP_TO_BORDER:
        inside = (i >= 0) & (i < size)
    elif wrap not in (CLAMP_TO_EDGE, CLAMP):
        raise ValueError(f"rectangle textures take no wrap mode 0x{wrap:04X}")
    return np.clip(i, 0, size - 1), inside


def linearf(u, size, wrap, offset=None):
    """Float-path LINEAR (i0, i1, w, in0, in1); the offset is added to the coordinate first."""
    u = _off_f(u, offset)
    S = F32(size)
    if wrap == CLAMP_TO_EDGE:
        # x86 minps / maxps (second operand on NaN): a NaN coordinate
        # becomes S, as in filterf.linear_taps (measured)
        x = maxps((minps(u, S) - _HALF).astype(F32), F32(0))
    elif wrap == CLAMP:
        x = (maxps(minps(u, S), F32(0)) - _HALF).astype(F32)
    elif wrap == CLAMP_TO_BORDER:
        x = (u - _HALF).astype(F32)
    else:
        raise ValueError(f"rectangle textures take no wrap mode 0x{wrap:04X}")
    fl = np.floor(x)
    w = (x - fl).astype(F32)
    i0 = cvt_i32(fl)
    i1 = i0 + 1
    if wrap == CLAMP_TO_EDGE:
        ones = np.ones(u.shape, bool)
        return np.clip(i0, 0, size - 1), np.clip(i1, 0, size - 1), w, ones, ones
    in0, in1 = (i0 >= 0) & (i0 < size), (i1 >= 0) & (i1 < size)
    return np.clip(i0, 0, size - 1), np.clip(i1, 0, size - 1), w, in0, in1
