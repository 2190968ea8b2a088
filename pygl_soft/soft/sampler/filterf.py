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

NaN and +-Inf coordinates (measured; tests/test_sampler_nan.py): ``min`` /
``max`` are x86 ``minps`` / ``maxps`` (:func:`minps`, :func:`maxps`: the
second operand when either is NaN), float-to-int gives INT32_MIN
(``cvttps2dq``), float compares in ``lp_build_cmp`` are unordered. So NaN
mirrors to 0, clamps to ``S`` under LINEAR CLAMP / CLAMP_TO_EDGE, takes
texel 0 under NEAREST CLAMP / CLAMP_TO_EDGE (+Inf too) and texel S-1 under
NPOT REPEAT NEAREST; a NaN weight of a NEAREST sample in a linear vector
becomes 1 (:func:`nearest_weight`); NaN results follow x86's operand order
(:func:`lerpf`).
"""
from __future__ import annotations

import numpy as np

from ..linearf import fma_f32
from .filter8 import _wrap_i32, cvt_i32, offset_normalised
from .state import CLAMP, CLAMP_TO_BORDER, CLAMP_TO_EDGE, LINEAR, MIRROR_CLAMP_TO_EDGE, MIRRORED_REPEAT, REPEAT

F32 = np.float32
_HALF = F32(0.5)
_ONE_MINUS = F32(1.0) - F32(2.0 ** -24)
INV255 = F32(1.0 / 255.0)

__all__ = ["nearest_taps", "linear_taps", "nearest_weight", "minps", "maxps", "lerpf", "sample_level", "to_float",
           "INV255"]


def minps(a, b):
    """x86 ``minps(a, b)``: ``a < b ? a : b``, so the *second* operand where either is NaN.

    What llvmpipe's ``lp_build_min`` / ``lp_build_min_ext(...,
    GALLIVM_NAN_RETURN_OTHER_SECOND_NONNAN)`` compile to on SSE / AVX
    (``lp_build_min_simple``); ``np.minimum`` would propagate the NaN instead.
    """
    return np.where(a < b, a, b).astype(F32)


def maxps(a, b):
    """x86 ``maxps(a, b)``: ``a > b ? a : b`` (the second operand where either is NaN)."""
    return np.where(a > b, a, b).astype(F32)


def _mirror(u):
    # lp_build_coord_mirror: distance to the nearest even integer, exact;
    # posOnly ends with max_ext(|m|, 0, RETURN_OTHER_SECOND_NONNAN) = maxps:
    # a NaN / +-Inf coordinate (Inf - rint(Inf) = NaN) mirrors to 0 (measured)
    h = (u * _HALF).astype(F32)
    return maxps(np.abs((F32(2) * (h - np.rint(h)).astype(F32)).astype(F32)), F32(0))


def to_float(v, out=None) -> np.ndarray:
    """unorm8 texel to float32: ``fl(v * fl(1/255))`` (into ``out`` if given).

    The float32 multiply converts the integer code exactly first, so the
    one-step ufunc gives the bits of ``v.astype(float32) * fl(1/255)``.
    """
    return np.multiply(np.asarray(v), INV255, out=out, dtype=F32)


def _add_offset_f(x, offset):
    """``fl(x + float(offset))``, or ``x`` without an offset."""
    if offset is None:
        return x
    return (x + np.asarray(offset).astype(F32)).astype(F32)


def _add_offset_i(i, offset):
    """Integer texel index plus the offset, in int32 (``lp_build_add`` on the int vector)."""
    if offset is None:
        return i
    return _wrap_i32(i + np.asarray(offset, np.int64))


def nearest_taps(u: np.ndarray, size: int, wrap: int, pot: bool, offset=None):
    """(index, inside) of a NEAREST axis; ``inside`` is False where the border is used.

    ``offset`` (int or (N,) ints, ``textureOffset``), as
    ``lp_build_sample_wrap_nearest``: added to the integer index for POT
    REPEAT and CLAMP_TO_BORDER, to the scaled float coordinate ``fl(u*S)``
    for CLAMP / CLAMP_TO_EDGE, and to the normalised coordinate as
    ``fl(offset / S)`` for NPOT REPEAT and MIRRORED_REPEAT.
    """
    u = u.astype(F32)
    S = F32(size)
    inside = np.ones(u.shape, bool)
    if offset is not None and (wrap == MIRRORED_REPEAT or (wrap == REPEAT and not pot)):
        u = offset_normalised(u, offset, size)
        offset = None
    if wrap == REPEAT:
        if pot:
            i = _add_offset_i(cvt_i32(np.floor((u * S).astype(F32))), offset) & (size - 1)
        else:
            # lp_build_fract_safe: minps(fract, 1 - 2^-24); NaN / +-Inf
            # (Inf - floor(Inf) = NaN) give 1 - 2^-24, the last texel
            fr = minps((u - np.floor(u)).astype(F32), _ONE_MINUS)
            i = cvt_i32(np.trunc((fr * S).astype(F32)))
    elif wrap in (CLAMP_TO_EDGE, CLAMP):
        i = np.clip(cvt_i32(np.floor(_add_offset_f((u * S).astype(F32), offset))), 0, size - 1)
    elif wrap == CLAMP_TO_BORDER:
        i = _add_offset_i(cvt_i32(np.floor((u * S).astype(F32))), offset)
        inside = (i >= 0) & (i < size)
        i = np.clip(i, 0, size - 1)
    elif wrap == MIRRORED_REPEAT:
        i = np.minimum(cvt_i32(np.trunc((_mirror(u) * S).astype(F32))), size - 1)
    elif wrap == MIRROR_CLAMP_TO_EDGE:
        i = mirror_clamp_nearest(_add_offset_f((u * S).astype(F32), offset), size)
    else:
        raise ValueError(f"unsupported wrap mode 0x{wrap:04X}")
    return i, inside


def mirror_clamp_nearest(us: np.ndarray, size: int) -> np.ndarray:
    """MIRROR_CLAMP_TO_EDGE, NEAREST, from the texel-space coordinate ``us`` (``lp_build_sample_wrap_nearest``).

    ``itrunc(|us|)`` then an *unsigned* min with ``S - 1``: NaN / +-Inf /
    huge coordinates convert to INT32_MIN, which as unsigned exceeds
    ``S - 1``, so they take the last texel.
    """
    i = cvt_i32(np.trunc(np.abs(us)))
    return np.where((i < 0) | (i > size - 1), size - 1, i)


def mirror_clamp_linear(us: np.ndarray, size: int):
    """MIRROR_CLAMP_TO_EDGE, LINEAR: ``x = max(minps(|us|, S) - 0.5, 0)`` (``lp_build_sample_wrap_linear``).

    A NaN coordinate takes ``S`` (minps returns its second operand); the
    taps are ``floor(x)`` and ``min(floor(x) + 1, S - 1)``, weight ``x - floor(x)``.
    """
    return maxps((minps(np.abs(us), F32(size)) - _HALF).astype(F32), F32(0))


def linear_taps(u: np.ndarray, size: int, wrap: int, pot: bool, offset=None):
    """(i0, i1, w, in0, in1) of a LINEAR axis; ``in*`` False where the border is used.

    ``offset`` as ``lp_build_sample_wrap_linear``: added (as a float) to
    ``fl(u*S)`` before the clamps for CLAMP, CLAMP_TO_EDGE and
    CLAMP_TO_BORDER, *after* the ``- 0.5`` for POT REPEAT, and to the
    normalised coordinate as ``fl(offset / S)`` for NPOT REPEAT and
    MIRRORED_REPEAT.
    """
    u = u.astype(F32)
    S = F32(size)
    if offset is not None and (wrap == MIRRORED_REPEAT or (wrap == REPEAT and not pot)):
        u = offset_normalised(u, offset, size)
        offset = None
    if wrap == REPEAT and not pot:
        x = ((((u - np.floor(u)).astype(F32)) * S).astype(F32) - _HALF).astype(F32)
    elif wrap == CLAMP_TO_EDGE:
        us = _add_offset_f((u * S).astype(F32), offset)
        # minps(u*S, S): a NaN coordinate becomes S (then S - 0.5: the last texel)
        x = maxps((minps(us, S) - _HALF).astype(F32), F32(0))
    elif wrap == CLAMP:
        us = _add_offset_f((u * S).astype(F32), offset)
        # lp_build_clamp = maxps(minps(u*S, S), 0): NaN becomes S, so the
        # taps are S-1 and S (border) at weight 0.5
        x = (maxps(minps(us, S), F32(0)) - _HALF).astype(F32)
    elif wrap == MIRRORED_REPEAT:
        x = ((_mirror(u) * S).astype(F32) - _HALF).astype(F32)
    elif wrap == REPEAT:
        x = _add_offset_f(((u * S).astype(F32) - _HALF).astype(F32), offset)
    elif wrap == CLAMP_TO_BORDER:
        x = (_add_offset_f((u * S).astype(F32), offset) - _HALF).astype(F32)
    elif wrap == MIRROR_CLAMP_TO_EDGE:
        x = mirror_clamp_linear(_add_offset_f((u * S).astype(F32), offset), size)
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
            # lp_build_coord_repeat_npot_linear: i0 = S-1 where x < 0, an
            # *unordered* compare (lp_build_compare), so also where x is NaN
            # (NaN / +-Inf coordinates); i1 = i0 + 1, or 0 where i0 = S-1
            i0 = np.where(~(x >= 0), size - 1, i0)
            i1 = np.where(i0 == size - 1, 0, i0 + 1)
    elif wrap in (CLAMP_TO_EDGE, MIRRORED_REPEAT, MIRROR_CLAMP_TO_EDGE):
        i0, i1 = np.clip(i0, 0, size - 1), np.clip(i1, 0, size - 1)
    else:  # CLAMP, CLAMP_TO_BORDER: texels outside take the border colour
        in0, in1 = (i0 >= 0) & (i0 < size), (i1 >= 0) & (i1 < size)
        i0, i1 = np.clip(i0, 0, size - 1), np.clip(i1, 0, size - 1)
    return i0, i1, w, in0, in1


def nearest_weight(w):
    """The 0 / 1 weight of a NEAREST sample in a linearly filtered vector.

    ``lp_build_sample_image_linear`` with a ``linear_mask``: ``w > 0.5``, an
    *unordered* compare (``lp_build_cmp``), so a NaN weight (NaN / +-Inf
    coordinates on REPEAT / CLAMP_TO_BORDER) becomes 1: the second tap
    (measured: texel 1 of an 8-wide REPEAT axis).
    """
    return np.where(w <= _HALF, F32(0), F32(1)).astype(F32)


_QUIET = np.uint32(0x00400000)
_DEFAULT_NAN = np.uint32(0xFFC00000)  # x86 "real indefinite": a NaN made from no NaN


def _first_nan(res, *ops):
    """``res`` with each NaN replaced by x86's choice: the first NaN operand
    (quietened), else the default NaN. numpy's loops may swap operands, so
    the choice is made here, not left to the arithmetic."""
    bad = np.isnan(res)
    if not bad.any():
        return res
    out = np.where(bad, _DEFAULT_NAN, res.view(np.uint32))
    for op in reversed(ops):
        op = np.broadcast_to(np.asarray(op, F32), res.shape)
        out = np.where(bad & np.isnan(op), op.view(np.uint32) | _QUIET, out)
    return out.astype(np.uint32).view(F32)


def lerpf(w, a, b):
    """``fma(w, b - a, a)`` in float32 (one rounding for the fma).

    NaN results follow x86 (measured, RGBA32F / RGBA8 textures with NaN
    payloads and NaN / +-Inf coordinates): ``b - a`` keeps ``b``'s NaN over
    ``a``'s; the fma keeps the weight's NaN, then the difference's, then
    ``a``'s; a NaN made from none (``Inf - Inf``, ``0 * Inf``) is 0xFFC00000.
    """
    with np.errstate(invalid="ignore", over="ignore"):
        d = _first_nan((b - a).astype(F32), b, a)
        return _first_nan(fma_f32(w, d, a), w, d, a)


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
            wx = np.where(nearest_mask, nearest_weight(wx), wx).astype(F32)
            wy = np.where(nearest_mask, nearest_weight(wy), wy).astype(F32)
        wx, wy = wx[:, None], wy[:, None]
        top = lerpf(wx, _fetch(texf, border, y0, x0, iy0 & ix0), _fetch(texf, border, y0, x1, iy0 & ix1))
        bot = lerpf(wx, _fetch(texf, border, y1, x0, iy1 & ix0), _fetch(texf, border, y1, x1, iy1 & ix1))
        return lerpf(wy, top, bot)
    xi, inx = nearest_taps(s, W, wrap_s, pot[0])
    yi, iny = nearest_taps(t, H, wrap_t, pot[1])
    return _fetch(texf, border, yi, xi, inx & iny)
