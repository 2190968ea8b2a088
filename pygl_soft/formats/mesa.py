"""A model of Mesa's formats and of the u_format pack/unpack kernels.

Two kinds of format take part in a Mesa pixel conversion
(``src/mesa/main/format_utils.c``):

* an *array format* (:class:`ArrayFmt`): n channels of one C type in
  memory, a swizzle to RGBA, a normalised flag.  Client (format, type)
  pairs with an array type are array formats
  (``_mesa_format_from_format_and_type``), and so is every Mesa format whose
  channels are all one byte-multiple type (``format_parser.py``
  ``array_element``);
* a Mesa format proper (:class:`MFormat`, a gallium ``pipe_format``):
  unpacked and packed by the generated u_format kernels, whose per-channel
  arithmetic is ``conversion_expr`` in ``src/util/format/u_format_pack.py``,
  reproduced here by :func:`uconv`.

Pixel data flows as numpy arrays: an array format as ``(N, nch)`` of its C
type (half floats as their uint16 bit patterns); a Mesa format that is not an
array format as ``(N,)`` uint32 words (every such colour format is at most
32 bits wide).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from . import numeric as N
from ._table import TABLE

__all__ = ["UChan", "ArrayFmt", "MFormat", "mformat", "FLOAT32", "UNORM8", "UINT32", "SINT32",
           "uconv", "unpack_rgba", "pack_rgba", "dtype_of", "SW_ZERO", "SW_ONE", "SW_NONE"]

SW_ZERO, SW_ONE, SW_NONE = 4, 5, 6
_SW = {"x": 0, "y": 1, "z": 2, "w": 3, "0": SW_ZERO, "1": SW_ONE, "_": SW_NONE}
_VERY_LARGE = 99999999999999999999999


@dataclass(frozen=True)
class UChan:
    """One u_format channel: type ``U``/``S``/``F``/``X``, normalised, pure, bits."""

    type: str
    norm: bool
    pure: bool
    size: int
    shift: int = 0

    def key(self):
        """What u_format's ``Channel.__eq__`` compares (not the shift)."""
        return (self.type, self.norm, self.pure, self.size)

    def max(self):
        if self.type == "F":
            return _VERY_LARGE
        if self.norm:
            return 1
        return (1 << self.size) - 1 if self.type == "U" else (1 << (self.size - 1)) - 1

    def min(self):
        if self.type == "F":
            return -_VERY_LARGE
        if self.type == "U":
            return 0
        if self.norm:
            return -1
        return -(1 << (self.size - 1))


FLOAT32 = UChan("F", False, False, 32)
UNORM8 = UChan("U", True, False, 8)
UINT32 = UChan("U", False, True, 32)
SINT32 = UChan("S", False, True, 32)


def _parse_chan(code: str, shift: int) -> UChan:
    t = code[0].upper()
    rest = code[1:]
    norm = rest.startswith("n")
    pure = rest.startswith("p")
    size = int(rest.lstrip("np"))
    return UChan(t, norm, pure, size, shift)


def dtype_of(kind: str, bits: int):
    """numpy dtype that carries an array element of ``kind`` (``u``/``s``/``f``)."""
    if kind == "f":
        return np.dtype(np.uint16) if bits == 16 else np.dtype(np.float32)
    return np.dtype(f"{'u' if kind == 'u' else 'i'}{bits // 8}")


@dataclass(frozen=True)
class ArrayFmt:
    """A ``mesa_array_format``: ``nch`` channels of one type, swizzle to RGBA."""

    kind: str          # 'u', 's' or 'f'
    bits: int          # 8, 16 or 32
    nch: int
    swizzle: tuple
    normalized: bool
    base: str = "rgba"  # 'rgba', 'depth' or 'stencil' (MESA_ARRAY_FORMAT_BASE_FORMAT_*)

    @property
    def dtype(self):
        return dtype_of(self.kind, self.bits)

    @property
    def is_float(self):
        return self.kind == "f"

    @property
    def is_signed(self):
        return self.kind in "sf"


RGBA32_FLOAT = ArrayFmt("f", 32, 4, (0, 1, 2, 3), True)
RGBA8_UBYTE = ArrayFmt("u", 8, 4, (0, 1, 2, 3), True)
BGRA8_UBYTE = ArrayFmt("u", 8, 4, (2, 1, 0, 3), True)
RGBA32_UINT = ArrayFmt("u", 32, 4, (0, 1, 2, 3), False)
RGBA32_INT = ArrayFmt("s", 32, 4, (0, 1, 2, 3), False)


@dataclass(frozen=True)
class MFormat:
    """A Mesa / gallium format: channels LSB first, swizzle, layout."""

    name: str
    layout: str          # Mesa's: 'array', 'packed' or 'other'
    chans: tuple         # UChan, LSB first (voids included)
    swizzle: tuple       # RGBA <- channel index or SW_ZERO/SW_ONE/SW_NONE
    colorspace: str      # 'rgb', 'srgb' or 'zs'

    # ------------------------------------------------------------- derived
    @property
    def block_bits(self):
        return sum(c.size for c in self.chans)

    @property
    def array_element(self):
        """``format_parser.py`` ``array_element``: the channel, or None."""
        if self.layout == "other" or self.name == "NONE":
            return None
        ref = self.chans[0]
        if ref.type == "X" and len(self.chans) > 1:
            ref = self.chans[1]
        if self.layout == "array":
            return ref
        for c in self.chans:
            if c.type == "X":
                continue
            if c.size != ref.size or c.size % 8 or c.type != ref.type or c.norm != ref.norm:
                return None
        return ref

    @property
    def array_format(self):
        """``_mesa_format_to_array_format``, or None for a non-array format."""
        e = self.array_element
        if e is None:
            return None
        base = "rgba"
        if self.colorspace == "zs":
            base = {"DEPTH_COMPONENT": "depth", "STENCIL_INDEX": "stencil"}.get(self.base, "rgba")
        return ArrayFmt(e.type.lower(), e.size, len(self.chans), self.swizzle,
                        e.norm or e.type == "F", base)

    @property
    def base(self):
        """``_mesa_get_format_base_format`` as a name (``RGBA``, ``LUMINANCE``...)."""
        sw = self.swizzle
        if self.colorspace == "zs":
            names = {sw[0]: "Z", sw[1]: "S"}
            has = {names.get(i) for i in range(len(self.chans))}
            if "Z" in has and "S" in has:
                return "DEPTH_STENCIL"
            return "DEPTH_COMPONENT" if "Z" in has else "STENCIL_INDEX"
        s = "".join("xyzw01_"[v] for v in sw)
        special = {"xxx1": "LUMINANCE", "xxxy": "LUMINANCE_ALPHA", "xxxx": "INTENSITY", "000x": "ALPHA"}
        if s in special:
            return special[s]
        have = [v < 4 for v in sw]
        if have[0] and have[1] and have[2]:
            return "RGBA" if have[3] else "RGB"
        if have[0] and have[1]:
            return "RG"
        if have[0]:
            return "RED"
        return "ALPHA"

    @property
    def datatype(self):
        """``_mesa_get_format_datatype``: 'unorm', 'snorm', 'uint', 'int' or 'float'."""
        if self.name == "NONE":
            return "none"
        for i, c in enumerate(self.chans):
            if c.type == "X" and len(self.chans) > 1:
                continue
            if self.colorspace == "zs" and self.base == "DEPTH_STENCIL" and i == self.swizzle[1]:
                continue
            if c.type == "U":
                return "unorm" if c.norm else "uint"
            if c.type == "S":
                return "snorm" if c.norm else "int"
            return "float"
        return "none"

    @property
    def is_integer(self):
        return self.datatype in ("uint", "int")

    @property
    def max_bits(self):
        """``_mesa_get_format_max_bits``."""
        return max(c.size for c in self.chans if c.type != "X")

    def bits_of(self, comp: str) -> int:
        """Bits of the named component (R, G, B, A, L, I, Z, S) as formats.csv counts."""
        base = self.base
        sw = self.swizzle
        if comp in "RGBA" and base in ("RGBA", "RGB", "RG", "RED", "ALPHA"):
            i = "RGBA".index(comp)
            if base == "ALPHA" and comp != "A":
                return 0
            return self.chans[sw[i]].size if sw[i] < 4 else 0
        if comp == "A" and base == "LUMINANCE_ALPHA":
            return self.chans[sw[3]].size
        if comp == "L" and base in ("LUMINANCE", "LUMINANCE_ALPHA"):
            return self.chans[sw[0]].size
        if comp == "I" and base == "INTENSITY":
            return self.chans[sw[0]].size
        if comp == "Z" and base in ("DEPTH_COMPONENT", "DEPTH_STENCIL"):
            return self.chans[sw[0]].size
        if comp == "S" and base in ("STENCIL_INDEX", "DEPTH_STENCIL"):
            return self.chans[sw[1]].size
        return 0

    def linear(self) -> "MFormat":
        """``_mesa_get_srgb_format_linear``: the UNORM twin of an sRGB format."""
        if self.colorspace != "srgb":
            return self
        return mformat(self.name.replace("_SRGB", "_UNORM"))

    # ------------------------------------------------------------ words
    def words_to_codes(self, words) -> list:
        """Split (N,) words into per-channel codes (signed channels sign-extended)."""
        words = np.asarray(words).astype(np.int64)
        out = []
        for c in self.chans:
            v = (words >> c.shift) & ((1 << c.size) - 1)
            if c.type == "S":
                v = np.where(v >= (1 << (c.size - 1)), v - (1 << c.size), v)
            out.append(v)
        return out

    def codes_to_words(self, codes) -> np.ndarray:
        """Join per-channel codes into (N,) uint32 words (void channels are 0)."""
        w = None
        for c, v in zip(self.chans, codes):
            if c.type == "X" or v is None:
                continue
            part = (np.asarray(v).astype(np.int64) & ((1 << c.size) - 1)) << c.shift
            w = part if w is None else (w | part)
        return (w if w is not None else np.zeros(0, np.int64)).astype(np.uint32)


@lru_cache(maxsize=None)
def mformat(name: str) -> MFormat:
    """The :class:`MFormat` called ``name`` (gallium spelling, no prefix)."""
    layout, codes, sw, cs = TABLE[name]
    chans = []
    shift = 0
    for code in codes:
        if not code:
            continue
        c = _parse_chan(code, shift)
        chans.append(c)
        shift += c.size
    return MFormat(name, layout, tuple(chans), tuple(_SW[ch] for ch in sw), cs)


# ------------------------------------------------------------ u_format maths
def _get_one(c: UChan):
    """``get_one`` of u_format_pack.py."""
    if c.type == "F":
        return 1.0
    if not c.norm:
        return 1
    return (1 << c.size) - 1 if c.type == "U" else (1 << (c.size - 1)) - 1


def _value_to_native(c: UChan, value):
    if c.type == "F":
        if c.size <= 32 and isinstance(value, int):
            return float(_truncate_mantissa(value, 23))
        return float(value)
    if not c.norm:
        return int(value)
    if c.type == "U":
        return int(value * ((1 << c.size) - 1))
    return int(value * ((1 << (c.size - 1)) - 1))


def _truncate_mantissa(x: int, bits: int) -> int:
    s = -1 if x < 0 else 1
    x = abs(x)
    mask = (1 << (bits + 1)) - 1
    shift = 0
    while (x >> shift) & ~mask:
        shift += 1
    return s * (x & (mask << shift))


def _c_clamp(v, lo, hi):
    """C ``CLAMP(X, MIN, MAX)``: NaN gives MIN."""
    with np.errstate(invalid="ignore"):
        return np.where(v > lo, np.where(v > hi, hi, v), lo)


def _c_min(v, hi):
    """C ``MIN2(A, B)``: NaN gives B."""
    with np.errstate(invalid="ignore"):
        return np.where(v < hi, v, hi)


def _c_max(v, lo):
    """C ``MAX2(A, B)``: NaN gives B."""
    with np.errstate(invalid="ignore"):
        return np.where(v > lo, v, lo)


def _clamp_expr(v, src: UChan, dst: UChan):
    """``clamp_expr`` of u_format_pack.py."""
    if src.key() == dst.key():
        return v
    lo = _value_to_native(src, dst.min())
    hi = _value_to_native(src, dst.max())
    if src.type == "F":
        lo, hi = np.float32(lo), np.float32(hi)
    smin, smax = src.min(), src.max()
    if smin < dst.min() and smax > dst.max():
        return _c_clamp(v, lo, hi).astype(v.dtype)
    if smax > dst.max():
        return _c_min(v, hi).astype(v.dtype)
    if smin < dst.min():
        return _c_max(v, lo).astype(v.dtype)
    return v


def _wrap(v, c: UChan):
    """A C cast to the channel's integer type (two's complement wrap)."""
    v = np.asarray(v).astype(np.int64)
    m = (1 << c.size) - 1
    v = v & m
    if c.type == "S":
        v = np.where(v >= (1 << (c.size - 1)), v - (1 << c.size), v)
    return v


def _cast_float_to_int(v, c: UChan):
    """C cast of a float value to the channel's native integer type."""
    if c.size == 32 and c.type == "U":
        # (uint32_t)f: cvttss2si with a 64-bit destination, low 32 bits.
        return N.trunc_f(v) & 0xFFFFFFFF
    r = N.trunc_f(v)
    # (intN_t)(int)f: 32-bit conversion, out of range -> 0x80000000.
    r = np.where((r > 2**31 - 1) | (r < -(2**31)), -(2**31), r)
    return _wrap(r, c)


def uconv(v, src: UChan, dst: UChan, clamp: bool = True):
    """``conversion_expr`` of u_format_pack.py, vectorised.

    ``v`` holds ``src`` values: int64 codes for integer channels, float32
    for 32-bit floats, uint16 bit patterns for half floats.  The result is
    in the same convention for ``dst``.
    """
    if src.key() == dst.key():
        return v
    st, ssize, snorm = src.type, src.size, src.norm
    v = np.asarray(v)
    if st == "F" and ssize == 16:
        v = N.half_to_float(v)
        ssize = 32
    if st == "U" and snorm and ssize == 8 and dst.type == "F" and dst.size == 32:
        return N.ubyte_to_float(v)
    if st == "F" and ssize == 32 and dst.type == "U" and dst.norm and dst.size == 8:
        return N.float_to_ubyte(v)
    if clamp and (dst.type != "F" or st != "F"):
        if st in "US":
            v = v.astype(np.int64)
        v = _clamp_expr(v, src, dst)
    if st in "US" and dst.type in "US":
        v = v.astype(np.int64)
        if not snorm and not dst.norm:
            return _wrap(v, dst)
        if snorm and dst.norm:
            f = {("U", "U"): N.unorm_to_unorm, ("U", "S"): N.unorm_to_snorm,
                 ("S", "U"): N.snorm_to_unorm, ("S", "S"): N.snorm_to_snorm}[(st, dst.type)]
            return _wrap(f(v, src.size, dst.size), dst)
        return _wrap(v * _get_one(dst) // _get_one(src), dst)
    is_double = False
    if st != "F":
        if snorm:
            one = _get_one(src)
            if src.size <= 23:
                v = v.astype(np.float32) * (np.float32(1.0) / np.float32(one))
            else:
                v = v.astype(np.float64) * (1.0 / one)
                is_double = True
        else:
            if src.size <= 23 or dst.size <= 32:
                v = v.astype(np.float32)
            else:
                v = v.astype(np.float64)
                is_double = True
    if dst.type != "F":
        if dst.norm:
            one = _get_one(dst)
            if dst.size <= 23:
                with np.errstate(invalid="ignore", over="ignore"):
                    prod = (v * one).astype(np.float32) if is_double else v * np.float32(one)
                return _wrap(N.util_iround(prod), dst)
            with np.errstate(invalid="ignore", over="ignore"):
                v = v.astype(np.float64) * float(one)
        return _cast_float_to_int(v, dst)
    if dst.size <= 32 and is_double:
        v = v.astype(np.float32)
    if dst.size == 16:
        return N.float_to_half_rtz(v)
    return v.astype(np.float32)


def _chan_values(mf: MFormat, data):
    """Per-channel source values for a kernel: from words or an array."""
    if isinstance(data, list):
        return data
    data = np.asarray(data)
    if data.ndim == 1:
        return mf.words_to_codes(data)
    return [data[:, i] for i in range(data.shape[1])]


def _other_unpack(mf: MFormat, words, dst: UChan):
    if mf.name == "R11G11B10_FLOAT":
        rgb = N.r11g11b10f_to_float3(words)
    else:
        rgb = N.rgb9e5_to_float3(words)
    n = rgb.shape[0]
    if dst.key() == UNORM8.key():
        out = np.empty((n, 4), np.int64)
        for i in range(3):
            out[:, i] = N.float_to_ubyte(rgb[:, i])
        out[:, 3] = 255
        return out
    out = np.empty((n, 4), np.float32)
    out[:, :3] = rgb
    out[:, 3] = 1.0
    return out


def unpack_rgba(mf: MFormat, data, dst: UChan) -> np.ndarray:
    """The u_format ``unpack_rgba`` kernel of ``mf`` into (N, 4) ``dst`` values.

    ``dst`` is :data:`FLOAT32` (``unpack_rgba`` of a float/normalised format),
    :data:`UNORM8` (``unpack_rgba_8unorm``), or :data:`UINT32` /
    :data:`SINT32` (the integer formats' ``unpack_rgba``).
    """
    if mf.name in ("R9G9B9E5_FLOAT", "R11G11B10_FLOAT"):
        return _other_unpack(mf, np.asarray(data), dst)
    vals = _chan_values(mf, data)
    n = len(vals[0])
    cols = []
    for i in range(4):
        s = mf.swizzle[i]
        if s < 4:
            cols.append(uconv(vals[s], mf.chans[s], dst))
        elif s == SW_ONE:
            cols.append(np.full(n, _get_one(dst) if dst.type != "F" else 1.0))
        else:
            cols.append(np.zeros(n))
    dt = np.float32 if dst.type == "F" else np.int64
    return np.stack([np.asarray(c).astype(dt) for c in cols], axis=-1) if n else np.zeros((0, 4), dt)


def pack_rgba(mf: MFormat, rgba, src: UChan):
    """The u_format ``pack_rgba`` kernel: (N, 4) ``src`` values into ``mf``.

    Returns (N,) uint32 words for a non-array format, or (N, nch) codes in
    the format's array dtype for an array format.
    """
    rgba = np.asarray(rgba)
    if mf.name in ("R9G9B9E5_FLOAT", "R11G11B10_FLOAT"):
        rgb = rgba[:, :3]
        if src.key() == UNORM8.key():
            rgb = N.ubyte_to_float(rgb)
        rgb = np.asarray(rgb, np.float32)
        if mf.name == "R11G11B10_FLOAT":
            return N.float3_to_r11g11b10f(rgb)
        return N.float3_to_rgb9e5(rgb)
    inv = [None] * 4
    for i in range(4):
        s = mf.swizzle[i]
        if s < 4 and inv[s] is None:
            inv[s] = i
    codes = []
    for ci, c in enumerate(mf.chans):
        if c.type == "X" or ci >= 4 or inv[ci] is None:
            codes.append(None)
            continue
        codes.append(uconv(rgba[:, inv[ci]], src, c))
    af = mf.array_format
    if af is None:
        return mf.codes_to_words(codes)
    out = np.zeros((rgba.shape[0], af.nch), af.dtype)
    for i, v in enumerate(codes):
        if v is not None:
            out[:, i] = np.asarray(v).astype(af.dtype) if af.kind != "f" or af.bits == 16 \
                else np.asarray(v, np.float32)
    return out
