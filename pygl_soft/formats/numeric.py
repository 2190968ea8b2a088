"""Scalar conversions of Mesa 22.3, vectorised and bit-exact.

Each function here mirrors one C helper Mesa uses when it converts pixels,
including the C semantics that decide the last bit: float32 arithmetic,
truncating casts, ``lrintf`` (round half to even), x86 "integer indefinite"
results for NaN and out-of-range casts, and the F16C half-float
instructions (``vcvtps2ph``/``vcvtph2ps``) Mesa uses on x86-64.

Sources: ``src/util/format/format_utils.h`` (``_mesa_unorm_to_float`` and
friends), ``src/util/u_math.h`` (``util_iround``, ``float_to_ubyte``),
``src/util/half_float.h``, ``src/util/format_r11g11b10f.h``,
``src/util/format_rgb9e5.h`` and ``src/mesa/main/macros.h``.

All functions take and return numpy arrays; integers are carried as int64
unless a C type's wrap-around matters, in which case the function says so.
"""
from __future__ import annotations

import numpy as np

F32 = np.float32
_INT64_MIN = np.int64(-(2**63))

__all__ = [
    "umax", "smax", "f32", "cvt_f_to_i64", "lrint_f", "trunc_f",
    "unorm_to_float", "snorm_to_float", "float_to_unorm", "float_to_snorm",
    "unorm_to_unorm", "snorm_to_unorm", "unorm_to_snorm", "snorm_to_snorm",
    "util_iround", "float_to_ubyte", "ubyte_to_float",
    "half_to_float", "float_to_half", "float_to_half_rtz",
    "uf11_to_f32", "uf10_to_f32", "f32_to_uf11", "f32_to_uf10",
    "r11g11b10f_to_float3", "float3_to_r11g11b10f",
    "rgb9e5_to_float3", "float3_to_rgb9e5",
]


def umax(bits: int) -> int:
    """``u_uintN_max``: the largest unsigned value of ``bits`` bits."""
    return (1 << bits) - 1


def smax(bits: int) -> int:
    """``u_intN_max``: the largest signed value of ``bits`` bits."""
    return (1 << (bits - 1)) - 1


def f32(x) -> np.ndarray:
    """``x`` as a float32 array (no copy when it already is one)."""
    return np.asarray(x, dtype=np.float32)


def cvt_f_to_i64(x, mode: str) -> np.ndarray:
    """Convert floats to int64 as x86-64 ``cvt(t)s{s,d}2si`` with a 64-bit result.

    ``mode`` is ``"trunc"`` (a C cast) or ``"rint"`` (``lrintf``, round half
    to even).  NaN and values outside the int64 range give INT64_MIN, the
    "integer indefinite" value, as the hardware does.
    """
    x = np.asarray(x)
    with np.errstate(invalid="ignore", over="ignore"):
        r = np.trunc(x) if mode == "trunc" else np.rint(x)
        bad = ~np.isfinite(r) | (r >= 2.0**63) | (r < -(2.0**63))
        out = np.where(bad, 0, r).astype(np.int64)
    return np.where(bad, _INT64_MIN, out)


def lrint_f(x) -> np.ndarray:
    """``lrintf`` / ``_mesa_lroundevenf`` / ``_mesa_i64roundevenf``."""
    return cvt_f_to_i64(x, "rint")


def trunc_f(x) -> np.ndarray:
    """A C cast of a float to a 64-bit integer (truncation toward zero)."""
    return cvt_f_to_i64(x, "trunc")


def unorm_to_float(x, bits: int) -> np.ndarray:
    """``_mesa_unorm_to_float``: ``x * (1.0f / (float)max)`` in float32."""
    scale = F32(1.0) / F32(float(umax(bits)))
    return np.asarray(x).astype(np.float32) * scale


def snorm_to_float(x, bits: int) -> np.ndarray:
    """``_mesa_snorm_to_float``: -1 for the most negative codes, else ``x / max``."""
    x = np.asarray(x)
    scale = F32(1.0) / F32(float(smax(bits)))
    return np.where(x <= -smax(bits), F32(-1.0), x.astype(np.float32) * scale).astype(np.float32)


def float_to_unorm(x, bits: int) -> np.ndarray:
    """``_mesa_float_to_unorm``: clamp, then round half to even of ``x * max``.

    Returns the C ``unsigned`` result (mod 2**32) as int64.  Note the quirk
    for 32 bits: ``(float)0xffffffff`` is 2**32, so exactly 1.0 gives 2**32,
    which wraps to 0; NaN passes both comparisons and gives 0.
    """
    x = f32(x)
    with np.errstate(invalid="ignore", over="ignore"):
        prod = x * F32(float(umax(bits)))
    r = lrint_f(prod) & 0xFFFFFFFF
    r = np.where(x > F32(1.0), umax(bits), r)
    return np.where(x < F32(0.0), 0, r).astype(np.int64)


def float_to_snorm(x, bits: int) -> np.ndarray:
    """``_mesa_float_to_snorm``: clamp to [-1, 1], round half to even of ``x * max``.

    The C result is an ``int`` (the ``long`` from ``lrintf`` truncated to
    32 bits), returned here as int64.
    """
    x = f32(x)
    with np.errstate(invalid="ignore", over="ignore"):
        prod = x * F32(float(smax(bits)))
    r = lrint_f(prod).astype(np.int32).astype(np.int64)
    r = np.where(x > F32(1.0), smax(bits), r)
    return np.where(x < F32(-1.0), -smax(bits), r).astype(np.int64)


def _extend(x, src_bits: int, dst_bits: int):
    """``EXTEND_NORMALIZED_INT`` (format_utils.h): replicate the top bits."""
    mul = umax(dst_bits) // umax(src_bits)
    rem = dst_bits % src_bits
    add = (x >> (src_bits - rem)) if rem else 0
    return x * mul + add


def unorm_to_unorm(x, src_bits: int, dst_bits: int) -> np.ndarray:
    """``_mesa_unorm_to_unorm``: widen by bit replication, narrow with rounding.

    Narrowing computes ``(x * dst_max + src_half) / src_max`` with
    ``src_half = 2**(src_bits-1) - 1`` (ties round down).
    """
    x = np.asarray(x).astype(np.int64)
    if src_bits < dst_bits:
        return _extend(x, src_bits, dst_bits) & 0xFFFFFFFF
    if src_bits > dst_bits:
        half = (1 << (src_bits - 1)) - 1
        return (x * umax(dst_bits) + half) // umax(src_bits)
    return x


def snorm_to_unorm(x, src_bits: int, dst_bits: int) -> np.ndarray:
    """``_mesa_snorm_to_unorm``: negatives to 0, then unorm of ``src_bits - 1``."""
    x = np.asarray(x).astype(np.int64)
    return np.where(x < 0, 0, unorm_to_unorm(np.maximum(x, 0), src_bits - 1, dst_bits))


def unorm_to_snorm(x, src_bits: int, dst_bits: int) -> np.ndarray:
    """``_mesa_unorm_to_snorm``: unorm to unorm of ``dst_bits - 1``."""
    return unorm_to_unorm(x, src_bits, dst_bits - 1)


def snorm_to_snorm(x, src_bits: int, dst_bits: int) -> np.ndarray:
    """``_mesa_snorm_to_snorm``: widening replicates, narrowing shifts (truncates)."""
    x = np.asarray(x).astype(np.int64)
    if x.size == 0:
        return x
    if src_bits < dst_bits:
        r = _extend(x, src_bits - 1, dst_bits - 1)
    else:
        r = x >> (src_bits - dst_bits)
    return np.where(x < -smax(src_bits), -smax(dst_bits), r)


def util_iround(x) -> np.ndarray:
    """``util_iround`` on x86-64: ``(int)(f + 0.5f)``, or ``(int)(f - 0.5f)`` below 0.

    The addition happens in float32 (so 0.49999997f + 0.5f rounds to 1.0f)
    and the cast truncates; the result is a C ``int``.
    """
    x = f32(x)
    with np.errstate(invalid="ignore"):
        y = np.where(x >= F32(0.0), x + F32(0.5), x - F32(0.5)).astype(np.float32)
    r = trunc_f(y)
    bad = (r > 2**31 - 1) | (r < -(2**31))
    return np.where(bad, -(2**31), r).astype(np.int64)


def float_to_ubyte(x) -> np.ndarray:
    """``float_to_ubyte`` (u_math.h): the ``f * (255/256) + 32768`` trick.

    Both float32 operations round; the low 8 bits of the sum's bit pattern
    are the result.  NaN and values <= 0 give 0, values >= 1 give 255.
    """
    x = f32(x)
    with np.errstate(invalid="ignore"):
        t = (x * F32(255.0 / 256.0)).astype(np.float32) + F32(32768.0)
        t = np.asarray(t, dtype=np.float32)
        low = t.view(np.uint32) & 0xFF
        out = np.where(x >= F32(1.0), 255, low)
        out = np.where(x > F32(0.0), out, 0)
    return out.astype(np.int64)


def ubyte_to_float(x) -> np.ndarray:
    """``ubyte_to_float`` (u_math.h): ``x * (1.0f / 255.0f)``."""
    return np.asarray(x).astype(np.float32) * (F32(1.0) / F32(255.0))


# ---------------------------------------------------------------- half floats
def half_to_float(h) -> np.ndarray:
    """``vcvtph2ps``: exact, NaNs quietened (the F16C path of ``_mesa_half_to_float``)."""
    h = np.asarray(h).astype(np.uint16)
    f = h.view(np.float16).astype(np.float32)
    bits = f.view(np.uint32)
    nan = ((h & 0x7C00) == 0x7C00) & ((h & 0x3FF) != 0)
    bits = np.where(nan, bits | np.uint32(0x00400000), bits).astype(np.uint32)
    return bits.view(np.float32)


def _half_nan(bits):
    """The F16C NaN result: sign, quiet bit, top 9 payload bits."""
    sign = (bits >> 16) & 0x8000
    return (sign | 0x7E00 | ((bits & 0x7FFFFF) >> 13)).astype(np.uint16)


def float_to_half(x) -> np.ndarray:
    """``vcvtps2ph $0`` (round to nearest even): ``_mesa_float_to_half``."""
    x = f32(x)
    with np.errstate(over="ignore", invalid="ignore"):
        h = x.astype(np.float16).view(np.uint16)
    bits = x.view(np.uint32)
    return np.where(np.isnan(x), _half_nan(bits), h).astype(np.uint16)


def float_to_half_rtz(x) -> np.ndarray:
    """``vcvtps2ph $3`` (round toward zero): ``_mesa_float_to_float16_rtz``.

    Computed from the round-to-nearest result: where that rounded away from
    zero, step its magnitude down one code (finite overflow gives 0x7bff).
    """
    x = f32(x)
    h = float_to_half(x)
    back = half_to_float(h)
    fin = np.isfinite(x)
    with np.errstate(invalid="ignore"):
        away = fin & (np.abs(back) > np.abs(x))
    return np.where(away, h - 1, h).astype(np.uint16)


# ------------------------------------------------------- packed float formats
def uf11_to_f32(v) -> np.ndarray:
    """``uf11_to_f32`` (format_r11g11b10f.h)."""
    return _ufn_to_f32(np.asarray(v).astype(np.int64), 6, 20)


def uf10_to_f32(v) -> np.ndarray:
    """``uf10_to_f32`` (format_r11g11b10f.h)."""
    return _ufn_to_f32(np.asarray(v).astype(np.int64), 5, 19)


def _ufn_to_f32(v, mbits: int, denorm_shift: int):
    exp = (v >> mbits) & 0x1F
    man = v & ((1 << mbits) - 1)
    den = F32(float(1.0 / (1 << denorm_shift))) * man.astype(np.float32)
    e = exp - 15
    scale = np.where(e < 0, F32(1.0) / np.exp2(np.maximum(-e, 0)).astype(np.float32),
                     np.exp2(np.maximum(e, 0)).astype(np.float32)).astype(np.float32)
    dec = F32(1.0) + man.astype(np.float32) / F32(float(1 << mbits))
    norm = (scale * dec).astype(np.float32)
    special = (np.uint32(0x7F800000) | man.astype(np.uint32)).view(np.float32)
    out = np.where(exp == 0, np.where(man != 0, den, F32(0.0)), np.where(exp == 31, special, norm))
    return out.astype(np.float32)


def _f32_to_ufn(x, mbits: int, maxval: float, maxcode: int):
    x = f32(x)
    u = x.view(np.uint32).astype(np.int64)
    sign = (u >> 16) & 0x8000
    exponent = ((u >> 23) & 0xFF) - 127
    mantissa = u & 0x7FFFFF
    inf_nan = np.where(mantissa != 0, (0x1F << mbits) | 1, np.where(sign != 0, 0, 0x1F << mbits))
    with np.errstate(invalid="ignore"):
        big = x > F32(maxval)
    rep = ((exponent + 15) << mbits) | (mantissa >> (23 - mbits))
    out = np.where(exponent > -15, rep, 0)
    out = np.where(big, maxcode, out)
    out = np.where(sign != 0, 0, out)
    return np.where(exponent == 128, inf_nan, out).astype(np.int64)


def f32_to_uf11(x) -> np.ndarray:
    """``f32_to_uf11``: truncating, negatives to 0, no denormal results."""
    return _f32_to_ufn(x, 6, 65024.0, (30 << 6) | 63)


def f32_to_uf10(x) -> np.ndarray:
    """``f32_to_uf10``: truncating, negatives to 0, no denormal results."""
    return _f32_to_ufn(x, 5, 64512.0, (30 << 5) | 31)


def r11g11b10f_to_float3(w) -> np.ndarray:
    """Unpack GL_UNSIGNED_INT_10F_11F_11F_REV words to (N, 3) float32."""
    w = np.asarray(w).astype(np.int64)
    return np.stack([uf11_to_f32(w & 0x7FF), uf11_to_f32((w >> 11) & 0x7FF),
                     uf10_to_f32((w >> 22) & 0x3FF)], axis=-1)


def float3_to_r11g11b10f(rgb) -> np.ndarray:
    """Pack (N, 3) floats to R11G11B10F words (``float3_to_r11g11b10f``)."""
    rgb = f32(rgb)
    return ((f32_to_uf11(rgb[..., 0]) & 0x7FF) | ((f32_to_uf11(rgb[..., 1]) & 0x7FF) << 11)
            | ((f32_to_uf10(rgb[..., 2]) & 0x3FF) << 22)).astype(np.uint32)


def rgb9e5_to_float3(w) -> np.ndarray:
    """``rgb9e5_to_float3``: mantissas times 2**(e - 24), in float32."""
    w = np.asarray(w).astype(np.int64)
    exponent = (w >> 27) - 15 - 9
    scale = ((exponent + 127) << 23).astype(np.uint32).view(np.float32)
    return np.stack([(w & 0x1FF).astype(np.float32) * scale,
                     ((w >> 9) & 0x1FF).astype(np.float32) * scale,
                     ((w >> 18) & 0x1FF).astype(np.float32) * scale], axis=-1).astype(np.float32)


def float3_to_rgb9e5(rgb) -> np.ndarray:
    """``float3_to_rgb9e5`` (format_rgb9e5.h), including its rounding trick."""
    rgb = f32(rgb)
    maxv = F32(511.0 / 512.0 * (1 << 16)).view(np.uint32).astype(np.int64)
    u = rgb.view(np.uint32).astype(np.int64)
    c = np.where(u > 0x7F800000, 0, np.where(u >= maxv, maxv, u))
    m = c.max(axis=-1)
    m = m + (m & (1 << (23 - 9)))
    exp_shared = np.maximum(m >> 23, -15 - 1 + 127) + 1 + 15 - 127
    revdenom = ((127 - (exp_shared - 15 - 9) + 1) << 23).astype(np.uint32).view(np.float32)
    cf = c.astype(np.uint32).view(np.float32)
    q = trunc_f((cf * revdenom[..., None]).astype(np.float32))
    q = (q & 1) + (q >> 1)
    return ((exp_shared << 27) | (q[..., 2] << 18) | (q[..., 1] << 9) | q[..., 0]).astype(np.uint32)
