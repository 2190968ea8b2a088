"""Client pixel formats and types: legality, byte layout, raw decode/encode.

The legality rules are Mesa 22.3's ``_mesa_error_check_format_and_type``
(``src/mesa/main/glformats.c``) for a desktop compatibility 4.5 context on
llvmpipe (which exposes ARB_texture_rgb10_a2ui, EXT_packed_float,
EXT_texture_shared_exponent, ARB_depth_buffer_float, MESA_ycbcr_texture and
the integer and RG texture extensions).

:func:`decode` and :func:`encode` work on *tight* pixel data (no pixel store
addressing) and only reinterpret bytes: they never normalise, clamp or
reorder channels, so ``encode(decode(b)) == b`` for every legal pair.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..core import enums as E
from . import numeric as N

__all__ = ["GL_ABGR_EXT", "GL_YCBCR_MESA", "GL_UNSIGNED_SHORT_8_8_MESA",
           "GL_UNSIGNED_SHORT_8_8_REV_MESA", "GL_HALF_FLOAT_OES", "FORMATS", "TYPES",
           "Layout", "check_format_type", "layout", "channels", "decode", "encode",
           "is_integer_format", "PackedFloatArray"]

# Enums Mesa accepts that the generated enum table does not carry.
GL_ABGR_EXT = 0x8000
GL_YCBCR_MESA = 0x8757
GL_UNSIGNED_SHORT_8_8_MESA = 0x85BA
GL_UNSIGNED_SHORT_8_8_REV_MESA = 0x85BB
GL_HALF_FLOAT_OES = 0x8D61

#: Client formats Mesa knows (every other enum is GL_INVALID_ENUM).
FORMATS = {
    E.GL_COLOR_INDEX: ("CI",), E.GL_STENCIL_INDEX: ("S",), E.GL_DEPTH_COMPONENT: ("D",),
    E.GL_DEPTH_STENCIL: ("D", "S"), E.GL_RED: ("R",), E.GL_GREEN: ("G",), E.GL_BLUE: ("B",),
    E.GL_ALPHA: ("A",), E.GL_RG: ("R", "G"), E.GL_RGB: ("R", "G", "B"), E.GL_BGR: ("B", "G", "R"),
    E.GL_RGBA: ("R", "G", "B", "A"), E.GL_BGRA: ("B", "G", "R", "A"),
    GL_ABGR_EXT: ("A", "B", "G", "R"), E.GL_LUMINANCE: ("L",),
    E.GL_LUMINANCE_ALPHA: ("L", "A"), GL_YCBCR_MESA: ("YC",),
    E.GL_RED_INTEGER: ("R",), E.GL_GREEN_INTEGER: ("G",), E.GL_BLUE_INTEGER: ("B",),
    E.GL_ALPHA_INTEGER: ("A",), E.GL_RG_INTEGER: ("R", "G"), E.GL_RGB_INTEGER: ("R", "G", "B"),
    E.GL_BGR_INTEGER: ("B", "G", "R"), E.GL_RGBA_INTEGER: ("R", "G", "B", "A"),
    E.GL_BGRA_INTEGER: ("B", "G", "R", "A"), E.GL_LUMINANCE_INTEGER_EXT: ("L",),
    E.GL_LUMINANCE_ALPHA_INTEGER_EXT: ("L", "A"),
}

_INTEGER_FORMATS = {E.GL_RED_INTEGER, E.GL_GREEN_INTEGER, E.GL_BLUE_INTEGER, E.GL_ALPHA_INTEGER,
                    E.GL_RG_INTEGER, E.GL_RGB_INTEGER, E.GL_BGR_INTEGER, E.GL_RGBA_INTEGER,
                    E.GL_BGRA_INTEGER, E.GL_LUMINANCE_INTEGER_EXT, E.GL_LUMINANCE_ALPHA_INTEGER_EXT}

# Array types: numpy dtype of one element.
_ARRAY_TYPES = {
    E.GL_UNSIGNED_BYTE: "<u1", E.GL_BYTE: "<i1", E.GL_UNSIGNED_SHORT: "<u2", E.GL_SHORT: "<i2",
    E.GL_UNSIGNED_INT: "<u4", E.GL_INT: "<i4", E.GL_HALF_FLOAT: "<f2", GL_HALF_FLOAT_OES: "<f2",
    E.GL_FLOAT: "<f4",
}

# Packed types: (bytes, field widths from the most significant end for the
# non-_REV layouts; for _REV types the first component is least significant).
_PACKED_TYPES = {
    E.GL_UNSIGNED_BYTE_3_3_2: (1, (3, 3, 2), False),
    E.GL_UNSIGNED_BYTE_2_3_3_REV: (1, (3, 3, 2), True),
    E.GL_UNSIGNED_SHORT_5_6_5: (2, (5, 6, 5), False),
    E.GL_UNSIGNED_SHORT_5_6_5_REV: (2, (5, 6, 5), True),
    E.GL_UNSIGNED_SHORT_4_4_4_4: (2, (4, 4, 4, 4), False),
    E.GL_UNSIGNED_SHORT_4_4_4_4_REV: (2, (4, 4, 4, 4), True),
    E.GL_UNSIGNED_SHORT_5_5_5_1: (2, (5, 5, 5, 1), False),
    E.GL_UNSIGNED_SHORT_1_5_5_5_REV: (2, (5, 5, 5, 1), True),
    E.GL_UNSIGNED_INT_8_8_8_8: (4, (8, 8, 8, 8), False),
    E.GL_UNSIGNED_INT_8_8_8_8_REV: (4, (8, 8, 8, 8), True),
    E.GL_UNSIGNED_INT_10_10_10_2: (4, (10, 10, 10, 2), False),
    E.GL_UNSIGNED_INT_2_10_10_10_REV: (4, (10, 10, 10, 2), True),
}

#: Every type enum Mesa knows in pixel transfers.
TYPES = (list(_ARRAY_TYPES) + list(_PACKED_TYPES) +
         [E.GL_BITMAP, E.GL_UNSIGNED_INT_24_8, E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV,
          E.GL_UNSIGNED_INT_10F_11F_11F_REV, E.GL_UNSIGNED_INT_5_9_9_9_REV,
          GL_UNSIGNED_SHORT_8_8_MESA, GL_UNSIGNED_SHORT_8_8_REV_MESA])

_COMMON = {E.GL_BYTE, E.GL_UNSIGNED_BYTE, E.GL_SHORT, E.GL_UNSIGNED_SHORT, E.GL_INT,
           E.GL_UNSIGNED_INT, E.GL_FLOAT, E.GL_HALF_FLOAT}
_INT_COMMON = _COMMON - {E.GL_FLOAT, E.GL_HALF_FLOAT}
_P332 = {E.GL_UNSIGNED_BYTE_3_3_2, E.GL_UNSIGNED_BYTE_2_3_3_REV, E.GL_UNSIGNED_SHORT_5_6_5,
         E.GL_UNSIGNED_SHORT_5_6_5_REV}
_P4444 = {E.GL_UNSIGNED_SHORT_4_4_4_4, E.GL_UNSIGNED_SHORT_4_4_4_4_REV,
          E.GL_UNSIGNED_INT_8_8_8_8, E.GL_UNSIGNED_INT_8_8_8_8_REV}
_P5551 = {E.GL_UNSIGNED_SHORT_5_5_5_1, E.GL_UNSIGNED_SHORT_1_5_5_5_REV,
          E.GL_UNSIGNED_INT_10_10_10_2, E.GL_UNSIGNED_INT_2_10_10_10_REV}

_ENUM = E.GL_INVALID_ENUM
_OP = E.GL_INVALID_OPERATION


def is_integer_format(format: int) -> bool:
    """``_mesa_is_enum_format_integer`` for client formats."""
    return format in _INTEGER_FORMATS


def check_format_type(format: int, type: int):
    """Mesa's ``_mesa_error_check_format_and_type`` (desktop GL).

    Returns
    -------
    None or tuple
        None when the pair is legal, else ``(error code, message)``.
    """
    err = _check(format, type)
    if err is None:
        return None
    return err, f"incompatible format = 0x{format:04X}, type = 0x{type:04X}"


def _check(format, type):  # noqa: C901 - a transcription of one C switch
    if format == E.GL_DEPTH_STENCIL and type not in (E.GL_UNSIGNED_INT_24_8,
                                                     E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV):
        return _ENUM
    # special type-based checks
    if type == E.GL_BITMAP:
        if format not in (E.GL_COLOR_INDEX, E.GL_STENCIL_INDEX):
            return _ENUM
    elif type in _P332:
        if format not in (E.GL_RGB, E.GL_RGB_INTEGER):
            return _OP
    elif type in _P4444:
        if format not in (E.GL_RGBA, E.GL_BGRA, GL_ABGR_EXT, E.GL_RGBA_INTEGER, E.GL_BGRA_INTEGER):
            return _OP
    elif type in _P5551:
        if format not in (E.GL_RGBA, E.GL_BGRA, E.GL_RGBA_INTEGER, E.GL_BGRA_INTEGER):
            return _OP
    elif type in (E.GL_UNSIGNED_INT_24_8, E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV):
        return None if format == E.GL_DEPTH_STENCIL else _OP
    elif type == E.GL_UNSIGNED_INT_10F_11F_11F_REV:
        return None if format == E.GL_RGB else _OP
    elif type == GL_HALF_FLOAT_OES:
        # Not gated on the API in Mesa: desktop GL accepts it too.
        if format in (E.GL_RGBA, E.GL_RGB, E.GL_LUMINANCE_ALPHA, E.GL_LUMINANCE, E.GL_ALPHA,
                      E.GL_RG, E.GL_RED):
            return None
        return _OP
    # per-format type checks
    if format in (E.GL_COLOR_INDEX, E.GL_STENCIL_INDEX):
        return None if type in _COMMON | {E.GL_BITMAP} else _ENUM
    if format in (E.GL_RED, E.GL_GREEN, E.GL_BLUE, E.GL_ALPHA, E.GL_LUMINANCE,
                  E.GL_LUMINANCE_ALPHA, E.GL_DEPTH_COMPONENT, E.GL_RG, E.GL_BGR):
        return None if type in _COMMON else _ENUM
    if format == E.GL_RGB:
        ok = _COMMON | _P332 | {E.GL_UNSIGNED_INT_5_9_9_9_REV, E.GL_UNSIGNED_INT_10F_11F_11F_REV}
        return None if type in ok else _ENUM
    if format in (E.GL_RGBA, E.GL_BGRA):
        return None if type in _COMMON | _P4444 | _P5551 else _ENUM
    if format == GL_ABGR_EXT:
        return None if type in _COMMON | _P4444 else _ENUM
    if format == GL_YCBCR_MESA:
        return None if type in (GL_UNSIGNED_SHORT_8_8_MESA, GL_UNSIGNED_SHORT_8_8_REV_MESA) else _OP
    if format == E.GL_DEPTH_STENCIL:
        return None
    if format in (E.GL_RED_INTEGER, E.GL_GREEN_INTEGER, E.GL_BLUE_INTEGER, E.GL_ALPHA_INTEGER,
                  E.GL_RG_INTEGER, E.GL_BGR_INTEGER, E.GL_LUMINANCE_INTEGER_EXT,
                  E.GL_LUMINANCE_ALPHA_INTEGER_EXT):
        return None if type in _INT_COMMON else _ENUM
    if format == E.GL_RGB_INTEGER:
        return None if type in _INT_COMMON | _P332 else _ENUM
    if format in (E.GL_RGBA_INTEGER, E.GL_BGRA_INTEGER):
        return None if type in _INT_COMMON | _P4444 | _P5551 else _ENUM
    return _ENUM


@dataclass(frozen=True)
class Layout:
    """Byte layout of one client (format, type) pair.

    Attributes
    ----------
    components : int
        Values per pixel (``_mesa_components_in_format``).
    bytes_per_pixel : int
        Bytes of one pixel (0 for GL_BITMAP, which packs 8 pixels a byte).
    element_size : int
        Bytes of one element: the unit of alignment and of SWAP_BYTES
        (``_mesa_sizeof_packed_type``; a packed type is one element a pixel;
        FLOAT_32_UNSIGNED_INT_24_8_REV swaps as two 4-byte words).
    packed : bool
        Whether the type packs all components into one element.
    """

    components: int
    bytes_per_pixel: int
    element_size: int
    packed: bool


def channels(format: int) -> tuple:
    """Names of the components of a client format, in memory order.

    'R', 'G', 'B', 'A', 'L', 'D' (depth), 'S' (stencil); 'CI' for
    GL_COLOR_INDEX and 'YC' for the packed GL_YCBCR_MESA pair.
    """
    return FORMATS[format]


def layout(format: int, type: int) -> Layout:
    """The :class:`Layout` of a legal (format, type) pair."""
    # GL_YCBCR_MESA counts 2 components in Mesa but is always one packed
    # 16-bit value; it is decoded as that one value.
    comps = len(FORMATS[format])
    if type == E.GL_BITMAP:
        return Layout(comps, 0, 1, True)
    if type in _ARRAY_TYPES:
        size = np.dtype(_ARRAY_TYPES[type]).itemsize
        return Layout(comps, comps * size, size, False)
    if type == E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV:
        return Layout(comps, 8, 4, True)
    if type in _PACKED_TYPES:
        size = _PACKED_TYPES[type][0]
    else:
        size = 2 if type in (GL_UNSIGNED_SHORT_8_8_MESA, GL_UNSIGNED_SHORT_8_8_REV_MESA) else 4
    return Layout(comps, size, size, True)


def _fields(type: int):
    """(shift, width) of each component of a packed type, in component order."""
    size, widths, rev = _PACKED_TYPES[type]
    out = []
    if rev:
        shift = 0
        for w in widths:
            out.append((shift, w))
            shift += w
    else:
        shift = size * 8
        for w in widths:
            shift -= w
            out.append((shift, w))
    return out


class PackedFloatArray(np.ndarray):
    """float32 values decoded from a packed-float type, with the raw words.

    GL_UNSIGNED_INT_5_9_9_9_REV words are not unique per value and NaN
    payloads of GL_UNSIGNED_INT_10F_11F_11F_REV do not survive a re-encode,
    yet Mesa copies such words unchanged where it can (memcpy paths).
    ``words`` keeps them; arrays derived from this one do not inherit it.
    """

    words = None


def decode(tight, format: int, type: int, count: int) -> np.ndarray:
    """Raw client values of ``count`` pixels, shape ``(count, components)``.

    Channel order is the client format's (BGRA stays B, G, R, A); array
    types keep their C type (half floats become float32); packed types give
    the integer code of each field; 10F_11F_11F_REV and 5_9_9_9_REV give
    float32 values (as :class:`PackedFloatArray`, keeping the words);
    UNSIGNED_INT_24_8 gives (depth code, stencil) and
    FLOAT_32_UNSIGNED_INT_24_8_REV gives (depth, second word) as float64;
    GL_BITMAP gives 0/1, most significant bit first.
    """
    lay = layout(format, type)
    buf = np.frombuffer(bytes(tight) if not isinstance(tight, np.ndarray) else tight.tobytes(),
                        dtype=np.uint8)
    if type == E.GL_BITMAP:
        bits = np.unpackbits(buf)[:count]
        return bits.astype(np.uint8).reshape(count, 1)
    nbytes = count * lay.bytes_per_pixel
    if buf.size < nbytes:
        raise ValueError(f"decode: {buf.size} bytes given, {nbytes} needed for {count} pixels")
    buf = buf[:nbytes]
    if type in _ARRAY_TYPES:
        a = buf.view(_ARRAY_TYPES[type]).reshape(count, lay.components)
        return a.astype(np.float32) if a.dtype.kind == "f" and a.dtype.itemsize == 2 else a.copy()
    if type == E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV:
        w = buf.view("<u4").reshape(count, 2)
        out = np.empty((count, 2), np.float64)
        out[:, 0] = w[:, 0].view(np.float32)
        out[:, 1] = w[:, 1]
        return out
    if type in _PACKED_TYPES:
        word = buf.view({1: "<u1", 2: "<u2", 4: "<u4"}[lay.element_size]).astype(np.uint32)
        return np.stack([(word >> s) & ((1 << w) - 1) for s, w in _fields(type)], axis=-1)
    word = buf.view("<u2" if lay.element_size == 2 else "<u4").astype(np.uint32)
    if type == E.GL_UNSIGNED_INT_24_8:
        return np.stack([word >> 8, word & 0xFF], axis=-1)
    if type in (GL_UNSIGNED_SHORT_8_8_MESA, GL_UNSIGNED_SHORT_8_8_REV_MESA):
        return word.reshape(count, 1)
    if type == E.GL_UNSIGNED_INT_10F_11F_11F_REV:
        vals = N.r11g11b10f_to_float3(word)
    else:
        vals = N.rgb9e5_to_float3(word)
    out = vals.view(PackedFloatArray)
    out.words = word.copy()
    return out


def encode(values, format: int, type: int) -> bytes:
    """Tight bytes of raw client values (the inverse of :func:`decode`)."""
    lay = layout(format, type)
    v = np.asarray(values)
    count = v.shape[0]
    if type == E.GL_BITMAP:
        return np.packbits(v.reshape(-1).astype(np.uint8) & 1).tobytes()
    if type in _ARRAY_TYPES:
        dt = np.dtype(_ARRAY_TYPES[type])
        if dt.kind == "f":
            with np.errstate(over="ignore", invalid="ignore"):
                return v.reshape(count, lay.components).astype(dt).tobytes()
        return v.reshape(count, lay.components).astype(np.int64).astype(dt).tobytes()
    if type == E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV:
        w = np.empty((count, 2), np.uint32)
        w[:, 0] = v[:, 0].astype(np.float32).view(np.uint32)
        w[:, 1] = v[:, 1].astype(np.uint32)
        return w.astype("<u4").tobytes()
    if type in _PACKED_TYPES:
        word = np.zeros(count, np.uint32)
        for i, (s, w) in enumerate(_fields(type)):
            word |= (v[:, i].astype(np.uint32) & ((1 << w) - 1)) << s
        return word.astype({1: "<u1", 2: "<u2", 4: "<u4"}[lay.element_size]).tobytes()
    if type == E.GL_UNSIGNED_INT_24_8:
        word = ((v[:, 0].astype(np.uint32) & 0xFFFFFF) << 8) | (v[:, 1].astype(np.uint32) & 0xFF)
        return word.astype("<u4").tobytes()
    if type in (GL_UNSIGNED_SHORT_8_8_MESA, GL_UNSIGNED_SHORT_8_8_REV_MESA):
        return v.reshape(count).astype("<u2").tobytes()
    words = getattr(values, "words", None)
    if words is None or len(words) != count:
        f = np.asarray(v, np.float32)
        words = N.float3_to_r11g11b10f(f) if type == E.GL_UNSIGNED_INT_10F_11F_11F_REV \
            else N.float3_to_rgb9e5(f)
    return np.asarray(words).astype("<u4").tobytes()
