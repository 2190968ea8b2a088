"""The ``spec`` profile's texel decode: stored texels -> exact float64 values.

* unorm: ``v / (2^b - 1)`` (GL 4.6 eq. 2.1), a true division;
* sRGB (8.24): ``c = v / 255``; ``c / 12.92`` for ``c <= 0.04045``, else
  ``((c + 0.055) / 1.055) ^ 2.4`` (IEC 61966-2-1); alpha stays linear;
* snorm: ``max(v / (2^(b-1) - 1), -1)`` (eq. 2.2);
* half and float: the stored value;
* the base-format rebase (R -> (R, 0, 0, 1), L -> (L, L, L, 1), ...) and the
  border colour (clamped to [0, 1] for unorm / sRGB, [-1, 1] for snorm) are
  GL's, shared with the llvmpipe profile (:func:`..texels.rebase_index`);
* depth (8.23, 2.3.5): fixed-point depth ``v / (2^b - 1)`` exactly, float depth
  as stored; sampled as a colour it is ``(D, D, D, D)`` before the
  DEPTH_TEXTURE_MODE swizzle (:func:`depth_mode_swizzle`: compatibility
  profile Table 15.1 -- LUMINANCE ``(D, D, D, 1)``, INTENSITY ``(D, D, D, D)``,
  ALPHA ``(0, 0, 0, D)``, RED ``(D, 0, 0, 1)``); the depth border is the border
  colour's red, clamped to [0, 1] for fixed-point depth; for a compare the
  reference is clamped to [0, 1] as well for fixed-point depth (8.23.1);
* pure integer formats: the stored integers, rebased with integer 0 / 1
  (:func:`decode_int`); the border colour is the integer border
  (TexParameterIiv / Iuiv words, or the words of TexParameterfv, which GL
  leaves undefined for integer textures) converted to the channel's range by
  clamping (:func:`integer_border`).
"""
from __future__ import annotations

import numpy as np

from ..texels import rebase_index

F64 = np.float64

__all__ = ["decode", "srgb_to_linear", "border_value", "is_depth", "fixed_point_depth", "depth_decode",
           "depth_border", "clamp_ref", "depth_mode_swizzle", "decode_int", "integer_border"]

DEPTH_KINDS = ("depth", "depth_float", "depth_stencil")
_RED, _GREEN, _BLUE, _ALPHA, _ZERO, _ONE = 0x1903, 0x1904, 0x1905, 0x1906, 0, 1
_DEPTH_MODES = {"LUMINANCE": 0x1909, "INTENSITY": 0x8049, "ALPHA": _ALPHA, "RED": _RED}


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
    """(..., channels) stored texels -> (..., 4) float64, rebased (depth: (D, D, D, D))."""
    v = np.asarray(stored)
    if is_depth(fmt):
        return np.repeat(depth_decode(fmt, v)[..., None], 4, axis=-1)
    if fmt.kind in ("packed_float", "shared_exp"):
        # EXT_packed_float / EXT_texture_shared_exponent: the unsigned
        # floats' exact values (every one is a float32), alpha 1
        from ....formats.numeric import r11g11b10f_to_float3, rgb9e5_to_float3
        unpack = r11g11b10f_to_float3 if fmt.kind == "packed_float" else rgb9e5_to_float3
        out = np.ones(v.shape[:-1] + (4,), F64)
        out[..., :3] = unpack(v[..., 0])
        return out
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
    if fmt.kind in ("packed_float", "shared_exp"):
        return np.array([*np.maximum(b[:3], 0.0), 1.0], F64)  # unsigned floats
    if fmt.kind in ("unorm", "srgb"):
        b = np.clip(b, 0.0, 1.0)
    elif fmt.kind == "snorm":
        b = np.clip(b, -1.0, 1.0)
    comp = {"R": 0, "G": 1, "B": 2, "A": 3, "L": 0, "I": 0}
    return _rebase(np.array([b[comp[n]] for n in fmt.channel_names], F64), fmt)


def is_depth(fmt) -> bool:
    """A depth (or depth-stencil) format: samples are its depth."""
    return fmt.kind in DEPTH_KINDS


def fixed_point_depth(fmt) -> bool:
    """True for unorm depth (DEPTH_COMPONENT16/24/32, DEPTH24_STENCIL8)."""
    return is_depth(fmt) and not fmt.pipe.startswith("Z32_FLOAT")


def depth_decode(fmt, stored: np.ndarray) -> np.ndarray:
    """(..., channels) stored depth texels -> (...,) float64 depth, exact (``v / (2^b - 1)``)."""
    d = np.asarray(stored)[..., 0]
    if not fixed_point_depth(fmt):
        return d.astype(np.float32).astype(F64)
    return d.astype(np.uint64).astype(F64) / float((1 << fmt.bits[0]) - 1)


def depth_border(fmt, border) -> np.ndarray:
    """(4,) float64 ``(D, D, D, D)`` border: the border colour's red, clamped for fixed-point depth."""
    r = float(np.asarray(border, F64).reshape(4)[0])
    if fixed_point_depth(fmt):
        r = min(max(r, 0.0), 1.0)
    return np.full(4, r, F64)


def clamp_ref(fmt, ref) -> np.ndarray:
    """``D_ref`` as compared (8.23.1): clamped to [0, 1] for fixed-point depth (NaN stays NaN)."""
    r = np.asarray(ref, np.float32).astype(F64)
    return np.clip(r, 0.0, 1.0) if fixed_point_depth(fmt) else r


def depth_mode_swizzle(depth_mode) -> tuple:
    """DEPTH_TEXTURE_MODE as a swizzle of ``(D, D, D, D)`` (compatibility profile Table 15.1).

    LUMINANCE (the default) ``(D, D, D, 1)``, INTENSITY ``(D, D, D, D)``,
    ALPHA ``(0, 0, 0, D)``, RED ``(D, 0, 0, 1)``.
    """
    m = 0x1909 if depth_mode is None else _DEPTH_MODES.get(depth_mode, depth_mode)
    table = {0x1909: (_RED, _RED, _RED, _ONE), 0x8049: (_RED, _RED, _RED, _RED),
             _ALPHA: (_ZERO, _ZERO, _ZERO, _RED), _RED: (_RED, _ZERO, _ZERO, _ONE)}
    if int(m) not in table:
        raise ValueError(f"spec texels: bad DEPTH_TEXTURE_MODE {depth_mode!r}")
    return table[int(m)]


def decode_int(fmt, stored: np.ndarray) -> np.ndarray:
    """(..., channels) stored pure-integer texels -> (..., 4) int64, rebased with 0 / 1."""
    v = np.asarray(stored).astype(np.int64)
    out = np.empty(v.shape[:-1] + (4,), np.int64)
    for k, src in enumerate(rebase_index(fmt)):
        out[..., k] = 0 if src == "Z" else 1 if src == "O" else v[..., src]
    return out


def integer_border(fmt, border_color=None, border_color_i=None) -> np.ndarray:
    """(4,) int64 border of a pure-integer texture: the border words, clamped to each channel's range.

    ``border_color_i`` are the TexParameterIiv / Iuiv integers; without them
    the words of the float border colour (GL leaves an integer texture's
    float border undefined: its words are taken as given). Channels of ``b``
    bits: unsigned ``[0, 2^b - 1]`` (the word read unsigned), signed
    ``[-2^(b-1), 2^(b-1) - 1]``; then rebased as a texel.
    """
    if border_color_i is not None:
        words = np.asarray(border_color_i, np.int64).reshape(4) & 0xFFFFFFFF
    else:
        b = np.asarray(border_color if border_color is not None else (0, 0, 0, 0), np.float32).reshape(4)
        words = b.view(np.uint32).astype(np.int64)
    comp = {"R": 0, "G": 1, "B": 2, "A": 3, "L": 0, "I": 0}
    vals = []
    for name, bits in zip(fmt.channel_names, fmt.bits):
        u = int(words[comp[name]])
        if fmt.kind == "uint":
            vals.append(min(u, (1 << bits) - 1))
        else:
            sv = u - (1 << 32) if u >= 1 << 31 else u
            vals.append(min(max(sv, -(1 << (bits - 1))), (1 << (bits - 1)) - 1))
    return decode_int(fmt, np.array([vals], np.int64))[0]
