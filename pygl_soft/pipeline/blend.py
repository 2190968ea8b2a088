"""Alpha test, blending and colour mask on the RGBA8 colour buffer, in llvmpipe's 8-bit arithmetic.

Alpha test (``lp_build_alpha_test``, ``drivers/llvmpipe/lp_bld_alpha.c``):
on an RGBA8 target both the fragment alpha and the reference, clamped to
[0, 1], are converted to 8 bits by ``lp_build_clamped_float_to_unsigned_norm``
(``t = fl(fl(x * 255/256) + 32768)``, the low byte of its bits) and compared
as integers.

Blending (``lp_build_blend_aos``, ``lp_bld_blend_aos.c`` / ``lp_bld_blend.c``)
runs on unorm8 values: the source colour as stored
(:func:`.fragment.to_unorm8`), the destination, the blend colour by
``float_to_ubyte`` (``util/u_math.h``: the same magic-number rounding);
each term is ``mul_norm(v, factor)`` with ``ab = v*f; ab += ab >> 8;
(ab + 128) >> 8`` (a factor 0 or 255 is a no-op), ``ONE_MINUS_x`` is
``255 - x``, ``SRC_ALPHA_SATURATE`` is ``min(As, 255 - Ad)`` for rgb and
255 for alpha; ADD, SUBTRACT and REVERSE_SUBTRACT saturate (``paddusb`` /
``psubusb``); MIN and MAX ignore the factors (``st_atom_blend.c`` sets
them to ONE). The colour mask keeps the destination's masked channels.
"""
from __future__ import annotations

import numpy as np

F32 = np.float32

__all__ = ["unorm8_magic", "alpha_test", "blend_colors", "FACTORS", "EQUATIONS"]

GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS = range(0x0200, 0x0208)
GL_ZERO, GL_ONE = 0, 1
GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA = 0x0300, 0x0301, 0x0302, 0x0303
GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR = 0x0304, 0x0305, 0x0306, 0x0307
GL_SRC_ALPHA_SATURATE = 0x0308
GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR = 0x8001, 0x8002
GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA = 0x8003, 0x8004
GL_SRC1_ALPHA, GL_SRC1_COLOR, GL_ONE_MINUS_SRC1_COLOR, GL_ONE_MINUS_SRC1_ALPHA = 0x8589, 0x88F9, 0x88FA, 0x88FB
GL_FUNC_ADD, GL_MIN, GL_MAX, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT = 0x8006, 0x8007, 0x8008, 0x800A, 0x800B

#: the factors glBlendFunc accepts (SRC1 ones need a dual-source fragment shader: not drawn here)
FACTORS = (GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA,
           GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA_SATURATE,
           GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA)
EQUATIONS = (GL_FUNC_ADD, GL_MIN, GL_MAX, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT)

_CMP = {GL_NEVER: lambda a, b: np.zeros(a.shape, bool), GL_LESS: np.less, GL_EQUAL: np.equal,
        GL_LEQUAL: np.less_equal, GL_GREATER: np.greater, GL_NOTEQUAL: np.not_equal,
        GL_GEQUAL: np.greater_equal, GL_ALWAYS: lambda a, b: np.ones(a.shape, bool)}


def unorm8_magic(x) -> np.ndarray:
    """float -> unorm8 by the magic-number rounding (``lp_build_clamped_float_to_unsigned_norm``, ``float_to_ubyte``).

    NaN becomes 0 (``float_to_ubyte``; the alpha test clamps with NaN going to 0 too).
    """
    x = np.nan_to_num(np.asarray(x, F32), nan=0.0)
    x = np.clip(x, F32(0), F32(1)).astype(F32)
    t = ((x * F32(255.0 / 256.0)).astype(F32) + F32(32768.0)).astype(F32)
    return (t.view(np.uint32) & 0xFF).astype(np.uint8)


def alpha_test(func: int, ref: float, alpha: np.ndarray) -> np.ndarray:
    """(N,) bool: fragments passing glAlphaFunc(``func``, ``ref``) (``ref`` as stored, clamped)."""
    a8 = unorm8_magic(alpha).astype(np.int32)
    r8 = int(unorm8_magic(np.array([ref], F32))[0])
    return _CMP[func](a8, np.int32(r8))


def _mul_norm(a, b):
    """``lp_build_mul_norm`` for 8 bits: ``ab = a*b; ab += ab >> 8; (ab + 128) >> 8``."""
    ab = a.astype(np.int32) * b.astype(np.int32)
    ab = ab + (ab >> 8)
    return (ab + 128) >> 8


def _factor(f, alpha_channel, src, dst, const):
    """(N, 4) int32 factor for channels of ``rgb`` (alpha_channel False) or the alpha channel."""
    n = src.shape[0]
    if f == GL_ZERO:
        return np.zeros((n, 4), np.int32)
    if f == GL_ONE:
        return np.full((n, 4), 255, np.int32)
    if f == GL_SRC_ALPHA_SATURATE:
        if alpha_channel:
            return np.full((n, 4), 255, np.int32)
        return np.repeat(np.minimum(src[:, 3:4], 255 - dst[:, 3:4]), 4, axis=1)
    base = {GL_SRC_COLOR: src, GL_ONE_MINUS_SRC_COLOR: src, GL_SRC_ALPHA: src, GL_ONE_MINUS_SRC_ALPHA: src,
            GL_DST_COLOR: dst, GL_ONE_MINUS_DST_COLOR: dst, GL_DST_ALPHA: dst, GL_ONE_MINUS_DST_ALPHA: dst,
            GL_CONSTANT_COLOR: const, GL_ONE_MINUS_CONSTANT_COLOR: const, GL_CONSTANT_ALPHA: const,
            GL_ONE_MINUS_CONSTANT_ALPHA: const}.get(f)
    if base is None:
        raise NotImplementedError(f"blend factor 0x{f:04X} (dual-source) is not drawn")
    v = np.broadcast_to(base, (n, 4)).astype(np.int32)
    if f in (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_ALPHA,
             GL_ONE_MINUS_CONSTANT_ALPHA):
        v = np.repeat(v[:, 3:4], 4, axis=1)
    if f in (GL_ONE_MINUS_SRC_COLOR, GL_ONE_MINUS_SRC_ALPHA, GL_ONE_MINUS_DST_COLOR, GL_ONE_MINUS_DST_ALPHA,
             GL_ONE_MINUS_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA):
        v = 255 - v
    return v


def _func(eq, s, d):
    if eq == GL_FUNC_ADD:
        return np.minimum(s + d, 255)
    if eq == GL_FUNC_SUBTRACT:
        return np.maximum(s - d, 0)
    if eq == GL_FUNC_REVERSE_SUBTRACT:
        return np.maximum(d - s, 0)
    if eq == GL_MIN:
        return np.minimum(s, d)
    if eq == GL_MAX:
        return np.maximum(s, d)
    raise NotImplementedError(f"blend equation 0x{eq:04X} (KHR_blend_equation_advanced) is not drawn")


def blend_colors(state, src8: np.ndarray, dst8: np.ndarray, enabled: bool) -> np.ndarray:
    """(N, 4) uint8 written for source ``src8`` over destination ``dst8`` (both uint8).

    ``state`` is a :class:`.fragstate.BlendState`; ``enabled`` is GL_BLEND.
    """
    src = np.asarray(src8).astype(np.int32)
    dst = np.asarray(dst8).astype(np.int32)
    if enabled:
        const = unorm8_magic(np.array(state.color, F32)).astype(np.int32)[None, :]
        out = np.empty_like(src)
        for chans, alpha_ch, sf, df, eq in ((slice(0, 3), False, state.src_rgb, state.dst_rgb, state.eq_rgb),
                                            (slice(3, 4), True, state.src_a, state.dst_a, state.eq_a)):
            if eq in (GL_MIN, GL_MAX):
                sf = df = GL_ONE
            fs = _factor(sf, alpha_ch, src, dst, const)[:, chans]
            fd = _factor(df, alpha_ch, src, dst, const)[:, chans]
            out[:, chans] = _func(eq, _mul_norm(src[:, chans], fs), _mul_norm(dst[:, chans], fd))
    else:
        out = src
    mask = np.array(state.color_mask, bool)
    out = np.where(mask[None, :], out, dst)
    return out.astype(np.uint8)
