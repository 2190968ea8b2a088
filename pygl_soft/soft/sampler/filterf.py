"""llvmpipe's float ("SoA") sampling of one RGBA8 level (``lp_bld_sample_soa.c``).

Texels become ``v * fl(1/255)`` first; the border colour is clamped to
[0, 1] (unorm) and not quantised. Per axis of size ``S``
(``lp_build_sample_wrap_nearest`` / ``lp_build_sample_wrap_linear``), all
float32, each operation rounded:

==================  =================================================  ==========================
wrap (POT: level 0) LINEAR: ``x`` (``i0 = floor(x)``, ``w = x - i0``)   NEAREST: index
==================  =================================================  ==========================
REPEAT (POT)        ``fl(u*S) - 0.5``; taps masked ``& (S-1)``          ``floor(u*S) & (S-1)``
REPEAT (NPOT)       ``fl(fract(u)*S) - 0.5``; ``i0<0 -> S-1``, ``i1=S->0``  ``trunc(fract_safe(u)*S)``
CLAMP_TO_EDGE       ``max(min(u*S, S) - 0.5, 0)``, ``i1 = min(i0+1, S-1)``  ``clamp(floor(u*S))``
CLAMP (GL_CLAMP)    ``clamp(u*S, 0, S) - 0.5``; outside -> border        as CLAMP_TO_EDGE
CLAMP_TO_BORDER     ``u*S - 0.5``; outside -> border                    ``floor(u*S)``, outside -> border
MIRRORED_REPEAT     ``m*S - 0.5``, ``m = |u - 2*rne(u/2)|``; taps clamped  ``min(trunc(m*S), S-1)``
==================  =================================================  ==========================

Each lerp is ``fma(w, b - a, a)`` (correctly rounded fused multiply-add),
x, then y, then the mip blend.
"""
from __future__ import annotations

import numpy as np

from ..linearf import fma_f32
from .filter8 import cvt_i32
from .state import CLAMP, CLAMP_TO_BORDER, CLAMP_TO_EDGE, LINEAR, MIRRORED_REPEAT, REPEAT

F32 = np.float32
_HALF = F32(0.5)
_ONE_MINUS = F32(1.0) - F32(2.0 ** -24)
INV255 = F32(1.0 / 255.0)

__all__ = ["nearest_taps", "linear_taps", "lerpf", "sample_level", "to_float", "INV255"]


def _mirror(u):
    # lp_build_coord_mirror: distance to the nearest even integer, exact
    h = (u * _HALF).astype(F32)
    return np.abs((F32(2) * (h - np.rint(h)).astype(F32)).astype(F32))


def to_float(v, out=None) -> np.ndarray:
    """unorm8 texel to float32: ``fl(v * fl(1/255))`` (into ``out`` if given).

    The float32 multiply converts the integer code exactly first, so the
    one-step ufunc gives the bits of ``v.astype(float32) * fl(1/255)``.
    """
    return np.multiply(np.asarray(v), INV255, out=out, dtype=F32)


def nearest_taps(u: np.ndarray, size: int, wrap: int, pot: bool):
    """(index, inside) of a NEAREST axis; ``inside`` is False where the border is used."""
    u = u.astype(F32)
    S = F32(size)
    inside = np.ones(u.shape, bool)
    if wrap == REPEAT:
        if pot:
            i = cvt_i32(np.floor((u * S).astype(F32))) & (size - 1)
        else:
            fr = np.minimum((u - np.floor(u)).astype(F32), _ONE_MINUS)
            i = cvt_i32(np.trunc((fr * S).astype(F32)))
    elif wrap in (CLAMP_TO_EDGE, CLAMP):
        i = np.clip(cvt_i32(np.floor((u * S).astype(F32))), 0, size - 1)
    elif wrap == CLAMP_TO_BORDER:
        i = cvt_i32(np.floor((u * S).astype(F32)))
        inside = (i >= 0) & (i < size)
        i = np.clip(i, 0, size - 1)
    elif wrap == MIRRORED_REPEAT:
        i = np.minimum(cvt_i32(np.trunc((_mirror(u) * S).astype(F32))), size - 1)
    else:
        raise ValueError(f"unsupported wrap mode 0x{wrap:04X}")
    return i, inside


def linear_taps(u: np.ndarray, size: int, wrap: int, pot: bool):
    """(i0, i1, w, in0, in1) of a LINEAR axis; ``in*`` False where the border is used."""
    u = u.astype(F32)
    S = F32(size)
    if wrap == REPEAT and not pot:
        x = ((((u - np.floor(u)).astype(F32)) * S).astype(F32) - _HALF).astype(F32)
    elif wrap == CLAMP_TO_EDGE:
        x = np.maximum((np.minimum((u * S).astype(F32), S) - _HALF).astype(F32), F32(0))
    elif wrap == CLAMP:
        x = (np.clip((u * S).astype(F32), F32(0), S) - _HALF).astype(F32)
    elif wrap == MIRRORED_REPEAT:
        x = ((_mirror(u) * S).astype(F32) - _HALF).astype(F32)
    elif wrap in (REPEAT, CLAMP_TO_BORDER):
        x = ((u * S).astype(F32) - _HALF).astype(F32)
    else:
        raise ValueError(f"unsupported wrap mode 0x{wrap:04X}")
    fl = np.floor(x)
    w = (x - fl).astype(F32)
    i0 = cvt_i32(fl)
    i1 = i0 + 1
    in0 = np.ones(u.shape, bool)
    in1 = np.ones(u.shape, bool)
    if wrap == REPEAT:
        if pot:
            i0, i1 = i0 & (size - 1), i1 & (size - 1)
        else:
            i0 = np.where(i0 < 0, size - 1, i0)
            i1 = np.where(i1 >= size, 0, i1)
            i0, i1 = np.mod(i0, size), np.mod(i1, size)
    elif wrap in (CLAMP_TO_EDGE, MIRRORED_REPEAT):
        i0, i1 = np.clip(i0, 0, size - 1), np.clip(i1, 0, size - 1)
    else:  # CLAMP, CLAMP_TO_BORDER: texels outside take the border colour
        in0, in1 = (i0 >= 0) & (i0 < size), (i1 >= 0) & (i1 < size)
        i0, i1 = np.clip(i0, 0, size - 1), np.clip(i1, 0, size - 1)
    return i0, i1, w, in0, in1


def lerpf(w, a, b):
    """``fma(w, b - a, a)`` in float32 (one rounding for the fma)."""
    return fma_f32(w, (b - a).astype(F32), a)


def _fetch(texf, border, yi, xi, inside):
    v = texf[yi, xi]
    return np.where(inside[:, None], v, border[None, :]).astype(F32)


def sample_level(tex: np.ndarray, s, t, img_filter: int, wrap_s: int, wrap_t: int,
                 border: np.ndarray, nearest_mask=None, pot=(True, True)) -> np.ndarray:
    """Filter one level in float: (H, W, 4) uint8 at (N,) coords -> (N, 4) float32.

    ``nearest_mask`` (LINEAR only): samples that wanted NEAREST in a vector
    that takes the linear path; their weights become ``w > 0.5`` (0 or 1),
    as ``lp_build_sample_image_linear`` does with its ``linear_mask``.
    ``pot``: whether the level-0 width / height are powers of two (the
    REPEAT formula follows that, for every level).
    """
    H, W = tex.shape[:2]
    texf = to_float(tex)
    if img_filter == LINEAR:
        x0, x1, wx, ix0, ix1 = linear_taps(s, W, wrap_s, pot[0])
        y0, y1, wy, iy0, iy1 = linear_taps(t, H, wrap_t, pot[1])
        if nearest_mask is not None:
            wx = np.where(nearest_mask, (wx > _HALF).astype(F32), wx).astype(F32)
            wy = np.where(nearest_mask, (wy > _HALF).astype(F32), wy).astype(F32)
        wx, wy = wx[:, None], wy[:, None]
        top = lerpf(wx, _fetch(texf, border, y0, x0, iy0 & ix0), _fetch(texf, border, y0, x1, iy0 & ix1))
        bot = lerpf(wx, _fetch(texf, border, y1, x0, iy1 & ix0), _fetch(texf, border, y1, x1, iy1 & ix1))
        return lerpf(wy, top, bot)
    xi, inx = nearest_taps(s, W, wrap_s, pot[0])
    yi, iny = nearest_taps(t, H, wrap_t, pot[1])
    return _fetch(texf, border, yi, xi, inx & iny)
