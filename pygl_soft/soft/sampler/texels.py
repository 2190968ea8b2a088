"""Stored texels -> the values llvmpipe's sampler filters, per internal format.

Two representations, one per sampling path (see :mod:`.sample_nd`):

* :func:`texels_8bit` -- the AoS path's 8-bit codes (0..255), for formats
  that "fit 8 unorm" (``util_format_fits_8unorm``: every channel unsigned
  normalised with at most 8 bits, not sRGB). Channels narrower than 8 bits
  are widened by bit replication, ``(v << (8-b)) | (v >> (2b-8))``
  (measured: 5 and 6 bits 64/64 codes, 4 bits, 1 bit -> 0/255).
* :func:`texels_float` -- the float ("SoA") path's float32 values:
  unorm ``fl(v * fl(1/(2^b-1)))`` (measured for 4, 5, 6, 8, 16 bits; a true
  divide is wrong on 13-47% of 5/6-bit codes), snorm
  ``max(fl(v * fl(1/(2^(b-1)-1))), -1)``, half and float32 as stored, sRGB
  through llvmpipe's polynomial (:func:`srgb_decode`), alpha linear.

Both rebase by the base format as GL's Table 3.15 (and gallium's format
swizzles) say: R -> (R, 0, 0, 1), RG -> (R, G, 0, 1), RGB -> (R, G, B, 1),
L -> (L, L, L, 1), A -> (0, 0, 0, A), LA -> (L, L, L, A), I -> (I, I, I, I).
The border colour goes through the same rebase after a clamp by kind
(:func:`border_value`; measured with CLAMP_TO_BORDER on each format).
"""
from __future__ import annotations

import numpy as np

from ..linearf import fma_f32

F32 = np.float32

__all__ = ["fits_8unorm", "texels_8bit", "texels_float", "texels_int", "srgb_decode", "border_value",
           "rebase_index", "apply_swizzle"]

# per base-format channel name: where (R, G, B, A) of the result come from:
# an index into the stored channels, or 'Z' (0) / 'O' (1)
_REBASE = {
    ("R",): (0, "Z", "Z", "O"),
    ("R", "G"): (0, 1, "Z", "O"),
    ("R", "G", "B"): (0, 1, 2, "O"),
    ("R", "G", "B", "A"): (0, 1, 2, 3),
    ("L",): (0, 0, 0, "O"),
    ("A",): ("Z", "Z", "Z", 0),
    ("L", "A"): (0, 0, 0, 1),
    ("I",): (0, 0, 0, 0),
}

#: InternalFormat.kind of depth textures (sampled by :mod:`.shadow`)
_DEPTH_KINDS = ("depth", "depth_float", "depth_stencil")

#: GL enums of TEXTURE_SWIZZLE_* values
_SW_RED, _SW_GREEN, _SW_BLUE, _SW_ALPHA, _SW_ZERO, _SW_ONE = 0x1903, 0x1904, 0x1905, 0x1906, 0, 1


def rebase_index(fmt):
    """(R, G, B, A) sources of ``fmt``'s samples: stored-channel index, 'Z' or 'O'."""
    try:
        return _REBASE[tuple(fmt.channel_names)]
    except KeyError:
        raise NotImplementedError(f"sampler: format {fmt.pipe} ({fmt.channel_names}) not modelled") from None


def fits_8unorm(fmt) -> bool:
    """``util_format_fits_8unorm``: unorm channels of <= 8 bits and not sRGB."""
    return fmt.kind == "unorm" and max(fmt.bits) <= 8


def _rebase(chans, fmt, zero, one, dtype):
    idx = rebase_index(fmt)
    shape = chans.shape[:-1]
    out = np.empty(shape + (4,), dtype)
    for k, src in enumerate(idx):
        out[..., k] = zero if src == "Z" else one if src == "O" else chans[..., src]
    return out


def texels_8bit(fmt, stored: np.ndarray) -> np.ndarray:
    """(..., channels) stored unorm codes -> (..., 4) int64 8-bit codes, rebased."""
    if not fits_8unorm(fmt):
        raise ValueError(f"texels_8bit: {fmt.pipe} does not fit 8-bit unorm")
    v = np.asarray(stored).astype(np.int64)
    wide = np.empty_like(v)
    for k, b in enumerate(fmt.bits):
        c = v[..., k]
        if b == 8:
            wide[..., k] = c
        elif b == 1:
            wide[..., k] = c * 255
        else:
            # bit replication; for b >= 4 one copy of the top bits fills the rest
            r = c << (8 - b)
            sh = b
            while sh < 8:
                r |= (c << (8 - b)) >> sh
                sh += b
            wide[..., k] = r
    return _rebase(wide, fmt, 0, 255, np.int64)


def srgb_decode(v) -> np.ndarray:
    """8-bit sRGB codes -> float32, ``lp_build_srgb_to_linear`` (lp_bld_format_srgb.c).

    ``x <= 15``: ``x * fl(1/(12.6*255))``; else the cubic
    ``(c3*x^2 + c1)*x + (c2*x^2 + c0)`` evaluated as ``lp_build_polynomial``
    does (even/odd split on ``x^2``), every multiply-add fused. Measured
    256/256 codes exact; unfused multiply-adds match 72%; the exact formula 0.8%.
    """
    x = np.asarray(v).astype(F32)
    c0 = F32(0.0023)
    c1 = F32(F32(0.0030) / F32(255))
    c2 = F32(F32(0.6935) / (F32(255) * F32(255)))
    c3 = F32(F32(0.3012) / (F32(255) * F32(255) * F32(255)))
    x2 = (x * x).astype(F32)
    even = fma_f32(x2, np.full_like(x, c2), np.full_like(x, c0))
    odd = fma_f32(x2, np.full_like(x, c3), np.full_like(x, c1))
    poly = fma_f32(odd, x, even)
    lin = (x * F32(F32(1) / (F32(12.6) * F32(255)))).astype(F32)
    return np.where(x <= F32(15), lin, poly).astype(F32)


def texels_float(fmt, stored: np.ndarray) -> np.ndarray:
    """(..., channels) stored texels -> (..., 4) float32 as the float path sees them.

    Depth formats give (D, D, D, D) (:func:`.shadow.depth_texels`).
    """
    if fmt.kind in _DEPTH_KINDS:
        from .shadow import depth_texels
        return depth_texels(fmt, stored)
    v = np.asarray(stored)
    if fmt.kind in ("packed_float", "shared_exp"):
        return _packed_rgb(fmt, v)
    out = np.empty(v.shape, F32)
    names = fmt.channel_names
    for k, b in enumerate(fmt.bits):
        c = v[..., k]
        if fmt.kind in ("float", "half"):
            out[..., k] = c.astype(F32)
        elif fmt.kind == "srgb" and names[k] != "A":
            out[..., k] = srgb_decode(c)
        elif fmt.kind in ("unorm", "srgb"):
            out[..., k] = (c.astype(F32) * F32(1.0 / ((1 << b) - 1))).astype(F32)
        elif fmt.kind == "snorm":
            x = (c.astype(F32) * F32(1.0 / ((1 << (b - 1)) - 1))).astype(F32)
            out[..., k] = np.maximum(x, F32(-1))
        else:
            raise NotImplementedError(f"texels_float: {fmt.kind} format {fmt.pipe} not modelled")
    return _rebase(out, fmt, F32(0), F32(1), F32)


def _packed_rgb(fmt, v) -> np.ndarray:
    """R11G11B10_FLOAT / R9G9B9E5_FLOAT words -> (..., 4) float32 (R, G, B, 1).

    Both decode exactly to float32 (small floats; mantissas times a power of
    two), so llvmpipe's ``lp_build_r11g11b10_to_float`` /
    ``lp_build_rgb9e5_to_float`` and the CPU unpackers agree (measured:
    tests/test_sampler_formats.py::test_packed_float_formats).
    """
    from ...formats.numeric import r11g11b10f_to_float3, rgb9e5_to_float3

    w = v[..., 0]
    out = np.ones(w.shape + (4,), F32)
    if fmt.kind == "shared_exp":
        out[..., :3] = rgb9e5_to_float3(w)
        return out
    out[..., :3] = r11g11b10f_to_float3(w)
    # NaN codes: llvmpipe moves the small float's mantissa into the top of
    # float32's (exponent field all ones), a NaN with another payload than
    # the CPU unpacker's (measured, every code)
    bits = out.view(np.uint32)
    w = np.asarray(w).astype(np.uint32)
    for k, (shift, mbits) in enumerate(((0, 6), (11, 6), (22, 5))):
        field = (w >> np.uint32(shift)) & np.uint32((1 << (mbits + 5)) - 1)
        mant = field & np.uint32((1 << mbits) - 1)
        nan = ((field >> np.uint32(mbits)) == 31) & (mant != 0)
        bits[..., k] = np.where(nan, np.uint32(0x7F800000) | (mant << np.uint32(23 - mbits)), bits[..., k])
    return out


def border_value(fmt, border) -> np.ndarray:
    """(4,) float32 border colour as sampled: clamped by kind, then rebased.

    unorm / sRGB: [0, 1] (not quantised, not sRGB-decoded); snorm: [-1, 1];
    float / half: as given. The rebase picks channels by the base format
    (L8 border (r, r, r, 1), A8 (0, 0, 0, a), I8 (r, r, r, r), RGB8 alpha 1).
    Depth formats: (r, r, r, r) (:func:`.shadow.depth_border`).
    """
    if fmt.kind in _DEPTH_KINDS:
        from .shadow import depth_border
        return depth_border(fmt, border)
    b = np.asarray(border, F32).reshape(4)
    if fmt.kind in ("packed_float", "shared_exp"):
        # unsigned floats: negative border channels clamp to 0; RGB9_E5 also
        # to its largest value 511/512 * 2^16 (measured: -0.5 -> 0; 70000 ->
        # 65408 for RGB9_E5, kept for R11F_G11F_B10F)
        top = F32(65408) if fmt.kind == "shared_exp" else F32(np.inf)
        return np.array([*np.clip(b[:3], F32(0), top), 1], F32)
    if fmt.kind in ("unorm", "srgb"):
        b = np.clip(b, F32(0), F32(1))
    elif fmt.kind == "snorm":
        b = np.clip(b, F32(-1), F32(1))
    idx = rebase_index(fmt)
    names = fmt.channel_names
    # the border is given as RGBA: stored channel k takes the border's
    # component of the same name (L and I read red)
    comp = {"R": 0, "G": 1, "B": 2, "A": 3, "L": 0, "I": 0}
    stored = np.array([b[comp[n]] for n in names], F32)
    return _rebase(stored, fmt, F32(0), F32(1), F32)


def apply_swizzle(rgba: np.ndarray, swizzle) -> np.ndarray:
    """TEXTURE_SWIZZLE_RGBA on (N, 4) samples (after filtering, border included)."""
    if swizzle is None:
        return rgba
    src = {_SW_RED: 0, _SW_GREEN: 1, _SW_BLUE: 2, _SW_ALPHA: 3}
    out = np.empty_like(rgba)
    for k, s in enumerate(swizzle):
        s = int(s)
        if s in src:
            out[:, k] = rgba[:, src[s]]
        else:
            out[:, k] = 1 if s == _SW_ONE else 0
    return out


def texels_int(fmt, stored: np.ndarray) -> np.ndarray:
    """(..., channels) stored pure-integer texels -> (..., 4) int64, rebased (issue 3, fetch).

    For ``fmt.kind`` 'int' / 'uint' (R8I .. RGBA32UI, RGB10_A2UI, the
    integer L / A / LA / I formats): the stored value as is (no
    normalisation), rebased as GL's Table 3.15 with an integer 1 for the
    missing alpha (measured: RGB8UI, RGB16I, RG32I, LUMINANCE16UI sample
    alpha 1). The caller views the result as int32 / uint32 (the GLSL
    ``isampler`` / ``usampler`` result).
    """
    v = np.asarray(stored).astype(np.int64)
    if fmt.kind == "stencil":
        # STENCIL_INDEX8 through a usampler: (S, S, S, 1), the depth mode's
        # default LUMINANCE rebase (measured: texelFetch and textureLod)
        out = np.repeat(v[..., :1], 4, axis=-1)
        out[..., 3] = 1
        return out
    if fmt.kind not in ("int", "uint"):
        raise ValueError(f"texels_int: {fmt.pipe} is not a pure-integer format")
    return _rebase(v, fmt, 0, 1, np.int64)
