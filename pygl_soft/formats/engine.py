"""Mesa's pixel conversion engine: ``_mesa_format_convert`` in numpy.

``format_convert`` follows ``src/mesa/main/format_utils.c`` path for path,
because the paths round differently: a direct u_format pack or unpack when
one side is exactly RGBA float / RGBA ubyte / RGBA uint, a per-channel
``_mesa_swizzle_and_convert`` between two array formats, and otherwise an
RGBA intermediate of uint32 (integer formats), float (signed or wider than
8 bits destinations) or ubyte (everything else).  The per-channel
conversions are those of ``convert_float`` ... ``convert_int`` in the same
file, built on the helpers in :mod:`pygl_soft.formats.numeric`.

Data conventions are those of :mod:`pygl_soft.formats.mesa`.
"""
from __future__ import annotations

import numpy as np

from . import numeric as N
from .mesa import (FLOAT32, SINT32, SW_NONE, SW_ONE, SW_ZERO, UINT32, UNORM8, ArrayFmt,
                   MFormat, RGBA32_FLOAT, RGBA8_UBYTE, BGRA8_UBYTE, RGBA32_UINT,
                   pack_rgba, unpack_rgba, dtype_of)

__all__ = ["format_convert", "swizzle_and_convert", "convert_channel", "rgba2base2rgba"]


def _one(kind: str, bits: int, normalized: bool):
    """The value ``_mesa_swizzle_and_convert`` writes for SWIZZLE_ONE."""
    if kind == "f":
        return 0x3C00 if bits == 16 else 1.0
    if not normalized:
        return 1
    return N.umax(bits) if kind == "u" else N.smax(bits)


def _float_to_int_plain(x, kind: str, bits: int):
    """``_mesa_float_to_unsigned`` / ``_mesa_float_to_signed`` (non-normalised)."""
    x = N.f32(x)
    t = N.trunc_f(x)
    if kind == "u":
        t = np.where(x < 0, 0, t)
        return np.where(x > np.float32(N.umax(bits)), N.umax(bits), np.clip(t, 0, N.umax(bits)))
    lo, hi = -N.smax(bits), N.smax(bits)
    t = np.where(x < np.float32(lo), lo, t)
    return np.where(x > np.float32(hi), hi, np.clip(t, -N.smax(bits) - 1, hi))


def convert_channel(v, skind: str, sbits: int, dkind: str, dbits: int, normalized: bool):
    """One channel of ``_mesa_swizzle_and_convert`` (format_utils.c ``convert_*``)."""
    v = np.asarray(v)
    if dkind == "f" and dbits == 32:
        if skind == "f":
            return N.half_to_float(v) if sbits == 16 else v.astype(np.float32)
        if normalized:
            return N.unorm_to_float(v, sbits) if skind == "u" else N.snorm_to_float(v, sbits)
        return v.astype(np.float32)
    if dkind == "f":  # half
        if skind == "f":
            return v.astype(np.uint16) if sbits == 16 else N.float_to_half(v)
        if normalized:
            f = N.unorm_to_float(v, sbits) if skind == "u" else N.snorm_to_float(v, sbits)
            return N.float_to_half(f)
        return N.float_to_half(v.astype(np.float32))
    # integer destination
    if skind == "f":
        f = N.half_to_float(v) if sbits == 16 else N.f32(v)
        if normalized:
            return N.float_to_unorm(f, dbits) if dkind == "u" else N.float_to_snorm(f, dbits)
        return _float_to_int_plain(f, dkind, dbits)
    v = v.astype(np.int64)
    if skind == dkind and sbits == dbits:
        return v
    if normalized:
        if skind == "u":
            return N.unorm_to_unorm(v, sbits, dbits) if dkind == "u" else N.unorm_to_snorm(v, sbits, dbits)
        return N.snorm_to_unorm(v, sbits, dbits) if dkind == "u" else N.snorm_to_snorm(v, sbits, dbits)
    if skind == "u":
        if sbits < dbits:
            return v
        return np.minimum(v, N.umax(dbits) if dkind == "u" else N.smax(dbits))
    if dkind == "u":
        return np.clip(v, 0, N.umax(dbits))
    if sbits < dbits:
        return v
    return np.clip(v, -N.smax(dbits) - 1, N.smax(dbits))


def _store(v, kind: str, bits: int):
    """Store values into the C type of an array element (wrapping integers)."""
    dt = dtype_of(kind, bits)
    if kind == "f":
        return np.asarray(v).astype(dt)
    v = np.asarray(v).astype(np.int64) & N.umax(bits)
    if kind == "s":
        v = np.where(v > N.smax(bits), v - (1 << bits), v)
    return v.astype(dt)


def swizzle_and_convert(src, skind, sbits, dkind, dbits, dnch, swizzle, normalized):
    """``_mesa_swizzle_and_convert``: convert every source channel, then gather.

    ``src`` is (N, src_nch); ``swizzle[i]`` names the source channel (or
    SWIZZLE_ZERO / SWIZZLE_ONE) of destination channel ``i``.  SWIZZLE_NONE
    reads an uninitialised temporary in Mesa; here it gives 0 (only padding
    channels such as the X of RGBX ever receive it).
    """
    src = np.asarray(src)
    n = src.shape[0]
    tmp = [_store(convert_channel(src[:, j], skind, sbits, dkind, dbits, normalized), dkind, dbits)
           for j in range(src.shape[1])]
    out = np.zeros((n, dnch), dtype_of(dkind, dbits))
    one = _one(dkind, dbits, normalized)
    for i in range(dnch):
        s = swizzle[i]
        if s < 4:
            out[:, i] = tmp[s]
        elif s == SW_ONE:
            out[:, i] = one
        else:
            out[:, i] = 0
    return out


def _invert(sw):
    inv = [SW_NONE] * 4
    for i in range(4):
        for j in range(4):
            if sw[j] == i and inv[i] == SW_NONE:
                inv[i] = j
    return inv


def _rebased(src2rgba, rebase):
    if rebase is None:
        return list(src2rgba)
    return [rebase[i] if rebase[i] > 3 else src2rgba[rebase[i]] for i in range(4)]


def _src2dst(src2rgba, rgba2dst, rebase):
    out = []
    for i in range(4):
        r = rgba2dst[i]
        if r > 3:
            out.append(r)
        elif rebase is None:
            out.append(src2rgba[r])
        elif rebase[r] > 3:
            out.append(rebase[r])
        else:
            out.append(src2rgba[rebase[r]])
    return out


_COMPONENT_MAP = {
    # _mesa_compute_component_mapping: which RGBA component each base channel is
    "ALPHA": ("A",), "RED": ("R",), "GREEN": ("G",), "BLUE": ("B",), "RG": ("R", "G"),
    "RGB": ("R", "G", "B"), "BGR": ("B", "G", "R"), "RGBA": ("R", "G", "B", "A"),
    "BGRA": ("B", "G", "R", "A"), "ABGR": ("A", "B", "G", "R"), "LUMINANCE": ("R",),
    "INTENSITY": ("R",), "LUMINANCE_ALPHA": ("R", "A"),
}


def rgba2base2rgba(base: str):
    """``_mesa_compute_rgba2base2rgba_component_mapping``: (needs_rebase, map).

    RGBA -> base -> RGBA: components the base lacks become 0 (colour) or 1
    (alpha); luminance and intensity take red.
    """
    chans = _COMPONENT_MAP[base]
    m = []
    for i, comp in enumerate("RGBA"):
        if base in ("LUMINANCE", "INTENSITY") and comp in "RGB":
            m.append(0)
            continue
        if base == "INTENSITY" and comp == "A":
            m.append(0)
            continue
        if base == "LUMINANCE_ALPHA" and comp in "RGB":
            m.append(0)
            continue
        if comp in chans:
            m.append(i)
        else:
            m.append(SW_ONE if comp == "A" else SW_ZERO)
    return any(m[i] != i for i in range(4)), m


def _is_unsigned(mf: MFormat) -> bool:
    return mf.datatype in ("unorm", "uint")


def format_convert(dst, src, data, rebase=None):
    """``_mesa_format_convert`` from ``src`` to ``dst`` (each ArrayFmt or MFormat).

    ``data`` is in ``src``'s convention; the result in ``dst``'s.  ``rebase``
    is the optional rebase swizzle (4 entries, 0..3 or SWIZZLE_ZERO/ONE).
    """
    src_raw = isinstance(src, ArrayFmt)
    dst_raw = isinstance(dst, ArrayFmt)
    saf = src if src_raw else src.array_format
    daf = dst if dst_raw else dst.array_format
    data = np.asarray(data)

    if rebase is None:
        if (dst_raw and src_raw and saf == daf) or (not src_raw and not dst_raw and src.name == dst.name):
            return data.copy()
        if not src_raw:
            if daf == RGBA32_FLOAT:
                return unpack_rgba(src, data, FLOAT32).astype(np.float32)
            if daf == RGBA8_UBYTE:
                return unpack_rgba(src, data, UNORM8).astype(np.uint8)
            if daf == BGRA8_UBYTE and src.name == "R8G8B8A8_UNORM":
                return data[:, [2, 1, 0, 3]].copy()
            if daf == RGBA32_UINT and _is_unsigned(src):
                return unpack_rgba(src, data, UINT32).astype(np.uint32)
        if not dst_raw:
            if saf == RGBA32_FLOAT:
                return pack_rgba(dst, data.astype(np.float32), FLOAT32)
            if saf == RGBA8_UBYTE:
                if dst.name == "B8G8R8A8_UNORM":
                    return data[:, [2, 1, 0, 3]].copy()
                return pack_rgba(dst, data.astype(np.int64), UNORM8)
            if saf == RGBA32_UINT and _is_unsigned(dst):
                return pack_rgba(dst, data.astype(np.int64), UINT32)

    normalized = False
    if saf is not None:
        normalized = saf.normalized
        src2rgba = list(saf.swizzle)
    if daf is not None:
        rgba2dst = _invert(daf.swizzle)
        normalized = normalized or daf.normalized

    if saf is not None and daf is not None:
        sw = _src2dst(src2rgba, rgba2dst, rebase)
        return swizzle_and_convert(data, saf.kind, saf.bits, daf.kind, daf.bits, daf.nch, sw, normalized)

    if saf is not None:
        src_integer = not saf.is_float and not saf.normalized
    else:
        src_integer = src.is_integer
    if daf is not None:
        dst_integer = not daf.is_float and not daf.normalized
        is_signed = daf.is_signed
        bits = daf.bits
    else:
        dt = dst.datatype
        dst_integer = dt in ("uint", "int")
        is_signed = dt in ("snorm", "float", "int")
        bits = dst.max_bits
    assert src_integer == dst_integer, "integer / non-integer conversion"

    if src_integer:
        ck = "s" if is_signed else "u"
        if saf is not None:
            tmp = swizzle_and_convert(data, saf.kind, saf.bits, ck, 32, 4, _rebased(src2rgba, rebase), normalized)
        else:
            tmp = unpack_rgba(src, data, SINT32 if src.datatype == "int" else UINT32)
            tmp = _store(tmp, ck, 32)
            if rebase is not None:
                tmp = swizzle_and_convert(tmp, ck, 32, ck, 32, 4, rebase, False)
        if dst_raw:
            return swizzle_and_convert(tmp, ck, 32, daf.kind, daf.bits, daf.nch, rgba2dst, normalized)
        return pack_rgba(dst, tmp.astype(np.int64), SINT32 if dst.datatype == "int" else UINT32)

    if is_signed or bits > 8:
        if src_raw:
            tmp = swizzle_and_convert(data, saf.kind, saf.bits, "f", 32, 4, _rebased(src2rgba, rebase), normalized)
        else:
            tmp = unpack_rgba(src, data, FLOAT32).astype(np.float32)
            if rebase is not None:
                tmp = swizzle_and_convert(tmp, "f", 32, "f", 32, 4, rebase, normalized)
        if dst_raw:
            return swizzle_and_convert(tmp, "f", 32, daf.kind, daf.bits, daf.nch, rgba2dst, normalized)
        return pack_rgba(dst, tmp, FLOAT32)

    if src_raw:
        tmp = swizzle_and_convert(data, saf.kind, saf.bits, "u", 8, 4, _rebased(src2rgba, rebase), normalized)
    else:
        tmp = unpack_rgba(src, data, UNORM8).astype(np.uint8)
        if rebase is not None:
            tmp = swizzle_and_convert(tmp, "u", 8, "u", 8, 4, rebase, normalized)
    if dst_raw:
        return swizzle_and_convert(tmp, "u", 8, daf.kind, daf.bits, daf.nch, rgba2dst, normalized)
    return pack_rgba(dst, tmp.astype(np.int64), UNORM8)
