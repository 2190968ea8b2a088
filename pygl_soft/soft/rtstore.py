"""Texel decode and render-target store of llvmpipe's mipmap blit, per format.

The blit reads level L-1 through a sampler view and writes level L as a
colour (or depth) render target of the same gallium format.  A
:class:`Codec` turns stored texels (``InternalFormat`` columns) into what
the filter works on and the filter's result back into stored texels:

``aos``  (formats that fit 8-bit unorm, :mod:`.linear8`): each channel is
    widened to 8 bits by bit replication (the AoS fetch), and the 8-bit
    result goes to the format's width by ``scale_bits`` from 8 bits
    (``lp_state_fs.c``: formats whose blend type is wider than memory):
    4-bit channels round through float, 5/6-bit channels shift
    (truncate), 1/2/3-bit channels use ``((v >> d) * max + 2**(8-d-1)) >> (8-d)``.
``soa``  (everything else, :mod:`.linearf`): channels are decoded to float32
    and stored back by the blend-type conversion:

    =============  ======================================================
    unorm <= 16    v * fl(1/max); store unorm16 then ``scale_bits(16 -> n)``
                   (unorm16 as ``round_half_even(fl(x * 65535/65536) * 65536)``)
    snorm          max(v * fl(1/max), -1); store round_half_even(clamp * max)
    half           exact; store round toward zero (``vcvtps2ph`` imm 3)
    float          DAZ/FTZ; stored as is
    R11G11B10F     exact; store truncating, denormal codes kept (:func:`float_to_small`)
    sRGB (3-4 ch)  :mod:`.srgb` decode / encode, alpha as unorm8
    depth          Z16 as unorm16; Z24 ``v * fl(1/(2**24-1))``, store
                   ``round_half_even(fl(x * (2**24-1)))``; Z32 unorm: fetch
                   ``fl((v >> 9) * 2**-23 * fl(2**23/(2**23-1)))``, store
                   ``t = trunc(fl(x * 2**31)); (t << 1) - (t >> 31)``
                   (``lp_build_clamped_float_to_unsigned_norm``); Z32F as is
    =============  ======================================================

Each row is measured exact (level by level, full chains, sizes 1x9 to
100x60); see ``tests/test_mipgen_mesa.py``.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..formats import numeric as N
from . import srgb
from .linearf import flush_denormals

F32 = np.float32

__all__ = ["Codec", "codec_for", "replicate_to_8", "scale_bits_down", "float_to_small",
           "float3_to_r11g11b10"]


@dataclass(frozen=True)
class Codec:
    """How one format goes through the blit.

    Attributes
    ----------
    path : str
        'aos' (8-bit integer filter) or 'soa' (float32 filter).
    decode : callable
        Stored texels (..., channels) -> filter input (int64 or float32).
    encode : callable
        Filter output -> stored texels in the format's dtype.
    """

    path: str
    decode: Callable
    encode: Callable


def replicate_to_8(v: np.ndarray, bits: int) -> np.ndarray:
    """Widen ``bits``-bit unorm codes to 8 bits by repeating their bits.

    ``scale_bits`` widening in lp_state_fs.c, which the AoS fetch of packed
    formats matches (measured on 5/6/5, 5/5/5/1, 4/4/4/4, 3/3/2).
    """
    v = np.asarray(v).astype(np.int64)
    if bits >= 8:
        return v
    out = v << (8 - bits)
    n = bits
    while n < 8:
        out = out | (out >> n)
        n *= 2
    return out


def _unorm_float_store(x: np.ndarray, bits: int) -> np.ndarray:
    """``lp_build_clamped_float_to_unsigned_norm`` for widths that fit the mantissa."""
    x = np.where(np.isnan(x), F32(0), np.clip(x, F32(0), F32(1))).astype(F32)
    scaled = (x * F32(((1 << bits) - 1) / (1 << bits))).astype(F32)
    # Adding 2**(23 - bits) rounds at 2**-bits, half to even.
    return np.rint(scaled.astype(np.float64) * (1 << bits)).astype(np.int64)


def scale_bits_down(v: np.ndarray, src_bits: int, dst_bits: int) -> np.ndarray:
    """``scale_bits`` (lp_state_fs.c) narrowing a blend-type channel to memory."""
    v = np.asarray(v).astype(np.int64)
    delta = src_bits - dst_bits
    if delta <= 0:
        return v
    if delta <= dst_bits:
        if dst_bits == 4:
            as_float = (v.astype(F32) * F32(1.0 / ((1 << src_bits) - 1))).astype(F32)
            return _unorm_float_store(as_float, 4)
        return v >> delta  # "This gives the wrong rounding."
    return ((v >> dst_bits) * ((1 << dst_bits) - 1) + (1 << (delta - 1))) >> delta


def float_to_small(x: np.ndarray, mantissa_bits: int) -> np.ndarray:
    """llvmpipe's float -> unsigned 5-bit-exponent float (``lp_build_float_to_smallfloat``).

    Round toward zero onto the small float's grid, *including* its denormal
    codes (unlike Mesa's CPU ``f32_to_uf11``, which flushes them: measured on
    all 984,064 pair averages of 10-bit codes and 10**6 of 11-bit codes);
    values above the largest finite code clamp to it, negatives give 0,
    +inf gives the infinity code and NaN a NaN code.
    """
    x = np.asarray(x, F32)
    bits = x.view(np.uint32).astype(np.int64)
    mag = bits & 0x7FFFFFFF
    e = (mag >> 23) - 127
    man = mag & 0x7FFFFF
    norm = ((e + 15) << mantissa_bits) | (man >> (23 - mantissa_bits))
    # Below 2**-14: the code is the value in units of 2**(-14 - mantissa_bits), truncated.
    shift = np.clip(-14 - e, 0, 40)
    den = ((man | (1 << 23)) >> np.minimum(shift + 23 - mantissa_bits, 62))
    code = np.where(e >= -14, norm, np.where(mag == 0, 0, den))
    code = np.minimum(code, (30 << mantissa_bits) | ((1 << mantissa_bits) - 1))
    code = np.where(mag >= 0x7F800000, (31 << mantissa_bits) | (mag > 0x7F800000), code)
    negative = ((bits >> 31) == 1) & (mag <= 0x7F800000)  # -NaN stays NaN
    return np.where(negative, 0, code)


def float3_to_r11g11b10(rgb: np.ndarray) -> np.ndarray:
    """Pack (..., 3) floats into R11G11B10F words as llvmpipe's store does."""
    return (float_to_small(rgb[..., 0], 6) | (float_to_small(rgb[..., 1], 6) << 11)
            | (float_to_small(rgb[..., 2], 5) << 22)).astype(np.uint32)


def _per_channel(fns):
    def apply(x):
        return np.stack([fn(x[..., c]) for c, fn in enumerate(fns)], axis=-1)
    return apply


def _unorm_decode(bits: int):
    scale = F32(1.0 / ((1 << bits) - 1))
    return lambda v: (np.asarray(v).astype(F32) * scale).astype(F32)


def _snorm_decode(bits: int):
    scale = F32(1.0 / ((1 << (bits - 1)) - 1))
    return lambda v: np.maximum((np.asarray(v).astype(F32) * scale).astype(F32), F32(-1))


def _snorm_store(bits: int):
    top = F32((1 << (bits - 1)) - 1)

    def store(x):
        x = np.where(np.isnan(x), F32(0), np.clip(x, F32(-1), F32(1))).astype(F32)
        return np.rint((x * top).astype(F32)).astype(np.int64)
    return store


def _unorm_soa_store(bits: int):
    def store(x):
        return scale_bits_down(_unorm_float_store(x, 16), 16, bits)
    return store


def _aos_codec(fmt) -> Codec:
    bits = fmt.bits
    dtype = fmt.dtype

    def decode(v):
        return np.stack([replicate_to_8(v[..., c], b) for c, b in enumerate(bits)], axis=-1)

    def encode(v8):
        out = [scale_bits_down(v8[..., c], 8, b) for c, b in enumerate(bits)]
        return np.stack(out, axis=-1).astype(dtype)
    return Codec("aos", decode, encode)


def _srgb_codec(fmt) -> Codec:
    alpha = [name == "A" for name in fmt.channel_names]
    dec = _per_channel([_unorm_decode(8) if a else srgb.srgb_to_linear for a in alpha])
    enc = _per_channel([(lambda x: _unorm_rint(x, 8)) if a else srgb.linear_to_srgb for a in alpha])
    return Codec("soa", dec, lambda x: enc(x).astype(fmt.dtype))


def _unorm_rint(x, bits):
    """``lp_build_clamp_zero_one_nanzero`` then ``iround(x * max)``."""
    x = np.where(np.isnan(x), F32(0), np.clip(x, F32(0), F32(1))).astype(F32)
    return np.rint((x * F32((1 << bits) - 1)).astype(F32)).astype(np.int64)


def _depth_codec(fmt) -> Codec:
    bits = fmt.bits[0]
    if fmt.kind == "depth_float":
        ident = lambda x: np.asarray(x, F32)  # noqa: E731
        return Codec("soa", ident, lambda x: flush_denormals(x).astype(fmt.dtype))
    if bits == 16:
        return Codec("soa", _unorm_decode(16), lambda x: _unorm_float_store(x, 16).astype(fmt.dtype))
    if bits == 24:
        def store24(x):
            x = np.where(np.isnan(x), F32(0), np.clip(x, F32(0), F32(1))).astype(F32)
            return np.rint((x * F32(16777215)).astype(F32)).astype(np.int64).astype(fmt.dtype)
        return Codec("soa", _unorm_decode(24), store24)

    def fetch32(v):
        # lp_build_unsigned_norm_to_float for widths above the mantissa.
        top = np.asarray(v).astype(np.int64) >> 9
        unit = (top.astype(F32) * F32(2.0 ** -23)).astype(F32)
        return (unit * F32(2.0 ** 23 / (2.0 ** 23 - 1))).astype(F32)

    def store32(x):
        x = np.where(np.isnan(x), F32(0), np.clip(x, F32(0), F32(1))).astype(F32)
        t = np.floor((x * F32(2.0 ** 31)).astype(F32).astype(np.float64)).astype(np.int64)
        return (((t << 1) - (t >> 31)) & 0xFFFFFFFF).astype(fmt.dtype)
    return Codec("soa", fetch32, store32)


def codec_for(fmt, srgb_decode: bool = True) -> Codec:
    """The :class:`Codec` of a blit-path ``InternalFormat``.

    Parameters
    ----------
    fmt : pygl_soft.formats.internal.InternalFormat
        The texture's format (its ``kind``, ``bits``, ``channel_names``, ``dtype``).
    srgb_decode : bool
        False when GL_TEXTURE_SRGB_DECODE_EXT is GL_SKIP_DECODE_EXT:
        st_generate_mipmap then blits the linear twin of an sRGB format.

    Raises
    ------
    ValueError
        For formats that do not go through the blit (see ``mipgen``).
    """
    kind = fmt.kind
    if kind == "srgb":
        return _srgb_codec(fmt) if srgb_decode else _aos_codec(fmt)
    if kind == "unorm":
        if max(fmt.bits) <= 8:  # util_format_fits_8unorm
            return _aos_codec(fmt)
        dec = _per_channel([_unorm_decode(b) for b in fmt.bits])
        enc = _per_channel([_unorm_soa_store(b) for b in fmt.bits])
        return Codec("soa", dec, lambda x: enc(x).astype(fmt.dtype))
    if kind == "snorm":
        dec = _per_channel([_snorm_decode(b) for b in fmt.bits])
        enc = _per_channel([_snorm_store(b) for b in fmt.bits])
        return Codec("soa", dec, lambda x: enc(x).astype(fmt.dtype))
    if kind == "half":
        def dec(v):  # vcvtph2ps: exact, NaNs quietened
            return N.half_to_float(np.ascontiguousarray(v, np.float16).view(np.uint16))
        return Codec("soa", dec, lambda x: N.float_to_half_rtz(x).view(np.float16))
    if kind == "float":
        return Codec("soa", lambda v: np.asarray(v, F32), lambda x: flush_denormals(x))
    if kind == "packed_float":
        return Codec("soa", lambda w: N.r11g11b10f_to_float3(w[..., 0]),
                     lambda x: float3_to_r11g11b10(x)[..., None])
    if kind in ("depth", "depth_float"):
        return _depth_codec(fmt)
    raise ValueError(f"format {fmt.pipe} ({kind}) does not go through llvmpipe's mipmap blit")
