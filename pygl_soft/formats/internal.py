"""Internal texture formats: validity, base format, the storage llvmpipe picks.

Validity and base formats follow Mesa 22.3's ``_mesa_base_tex_format``
(``src/mesa/main/glformats.c``) for a compatibility 4.5 context; the storage
follows ``st_ChooseTextureFormat`` / ``st_choose_format``
(``src/mesa/state_tracker/st_format.c``): the first gallium format of the
internal format's ``format_map`` row that llvmpipe supports, except that an
*unsized* internal format uploaded with an unsigned type takes the format
that matches the client (format, type) exactly, when one exists with the
same base format (so ``GL_RGBA`` + ``GL_UNSIGNED_SHORT`` stores 16 bits and
``GL_RGB`` + ``GL_UNSIGNED_SHORT_5_6_5`` stores 5/6/5).

Stored texels (``TextureImage.data``) are kept per :class:`InternalFormat`:
one column per channel in ``channel_names`` order ('R','G','B','A' / 'L' /
'L','A' / 'I' / 'D' / 'D','S' / 'S'), holding the integer code for
normalised and integer channels, float32 values for 32-bit floats and
float16 values for half floats.  The two packed-float formats
(R11F_G11F_B10F, RGB9_E5) keep their 32-bit word in one column named
'RGB'.  Compressed internal formats are not modelled (:func:`lookup` returns
None for them).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from ..core import enums as E
from . import client as C
from .mesa import MFormat, mformat, ArrayFmt

__all__ = ["InternalFormat", "lookup", "base_format", "formats_agree", "legal_for_target",
           "integer_mismatch", "level_parameter", "INTERNAL_FORMATS", "is_color_format",
           "is_depth_format", "is_depthstencil_format", "is_stencil_format",
           "is_integer_internal", "GL_SR8_EXT", "GL_SRG8_EXT", "pipe_for", "client_mformat"]

GL_SR8_EXT = 0x8FBD
GL_SRG8_EXT = 0x8FBE


def _e(name: str) -> int:
    for n in (name, name + "_EXT", name + "_ARB"):
        if hasattr(E, "GL_" + n):
            return getattr(E, "GL_" + n)
    return {"SR8": GL_SR8_EXT, "SRG8": GL_SRG8_EXT}[name]


_DEFAULT_RGBA = "R8G8B8A8_UNORM B8G8R8A8_UNORM A8R8G8B8_UNORM A8B8G8R8_UNORM"
_DEFAULT_RGB = "R8G8B8X8_UNORM B8G8R8X8_UNORM X8R8G8B8_UNORM X8B8G8R8_UNORM B5G6R5_UNORM " + _DEFAULT_RGBA
_DEFAULT_DEPTH = "Z24X8_UNORM X8Z24_UNORM Z16_UNORM Z24_UNORM_S8_UINT S8_UINT_Z24_UNORM"

# st_format.c format_map: internal formats | pipe formats in order of preference.
# (base format, names...) | candidates.  Only the first supported candidate
# matters on llvmpipe; the list is kept whole to show where it comes from.
_MAP = f"""
RGB: RGB10 | R10G10B10X2_UNORM B10G10R10X2_UNORM R10G10B10A2_UNORM
RGBA: RGB10_A2 | R10G10B10A2_UNORM B10G10R10A2_UNORM
RGBA: 4 RGBA RGBA8 | R8G8B8A8_UNORM {_DEFAULT_RGBA}
RGB: 3 RGB RGB8 | R8G8B8X8_UNORM {_DEFAULT_RGB}
RGB: RGB12 RGB16 | R16G16B16X16_UNORM R16G16B16A16_UNORM
RGBA: RGBA12 RGBA16 | R16G16B16A16_UNORM
RGBA: RGBA4 RGBA2 | B4G4R4A4_UNORM A4B4G4R4_UNORM
RGBA: RGB5_A1 | B5G5R5A1_UNORM A1B5G5R5_UNORM
RGB: R3_G3_B2 | B2G3R3_UNORM R3G3B2_UNORM
RGB: RGB4 | B4G4R4X4_UNORM B4G4R4A4_UNORM
RGB: RGB5 | B5G5R5X1_UNORM X1B5G5R5_UNORM
RGB: RGB565 | B5G6R5_UNORM
ALPHA: ALPHA12 ALPHA16 | A16_UNORM
ALPHA: ALPHA ALPHA4 ALPHA8 | A8_UNORM
LUMINANCE: LUMINANCE12 LUMINANCE16 | L16_UNORM
LUMINANCE: 1 LUMINANCE LUMINANCE4 LUMINANCE8 | L8_UNORM
LUMINANCE_ALPHA: LUMINANCE12_ALPHA4 LUMINANCE12_ALPHA12 LUMINANCE16_ALPHA16 | L16A16_UNORM
LUMINANCE_ALPHA: 2 LUMINANCE_ALPHA LUMINANCE6_ALPHA2 LUMINANCE8_ALPHA8 | L8A8_UNORM
LUMINANCE_ALPHA: LUMINANCE4_ALPHA4 | L4A4_UNORM
INTENSITY: INTENSITY12 INTENSITY16 | I16_UNORM
INTENSITY: INTENSITY INTENSITY4 INTENSITY8 | I8_UNORM
DEPTH_COMPONENT: DEPTH_COMPONENT16 | Z16_UNORM
DEPTH_COMPONENT: DEPTH_COMPONENT24 | Z24X8_UNORM
DEPTH_COMPONENT: DEPTH_COMPONENT32 | Z32_UNORM
DEPTH_COMPONENT: DEPTH_COMPONENT | {_DEFAULT_DEPTH}
DEPTH_COMPONENT: DEPTH_COMPONENT32F | Z32_FLOAT
STENCIL_INDEX: STENCIL_INDEX STENCIL_INDEX1 STENCIL_INDEX4 STENCIL_INDEX8 STENCIL_INDEX16 | S8_UINT
DEPTH_STENCIL: DEPTH_STENCIL DEPTH24_STENCIL8 | Z24_UNORM_S8_UINT
DEPTH_STENCIL: DEPTH32F_STENCIL8 | Z32_FLOAT_S8X24_UINT
RGB: SRGB SRGB8 | R8G8B8X8_SRGB
RGBA: SRGB_ALPHA SRGB8_ALPHA8 | R8G8B8A8_SRGB
LUMINANCE_ALPHA: SLUMINANCE_ALPHA SLUMINANCE8_ALPHA8 | L8A8_SRGB
LUMINANCE: SLUMINANCE SLUMINANCE8 | L8_SRGB
RED: SR8 | R8_SRGB
RG: SRG8 | R8G8_SRGB
RGBA: RGBA16F | R16G16B16A16_FLOAT
RGB: RGB16F | R16G16B16_FLOAT R16G16B16X16_FLOAT
LUMINANCE_ALPHA: LUMINANCE_ALPHA16F | L16A16_FLOAT
ALPHA: ALPHA16F | A16_FLOAT
INTENSITY: INTENSITY16F | I16_FLOAT
LUMINANCE: LUMINANCE16F | L16_FLOAT
RED: R16F | R16_FLOAT
RG: RG16F | R16G16_FLOAT
RGBA: RGBA32F | R32G32B32A32_FLOAT
RGB: RGB32F | R32G32B32_FLOAT
LUMINANCE_ALPHA: LUMINANCE_ALPHA32F | L32A32_FLOAT
ALPHA: ALPHA32F | A32_FLOAT
INTENSITY: INTENSITY32F | I32_FLOAT
LUMINANCE: LUMINANCE32F | L32_FLOAT
RED: R32F | R32_FLOAT
RG: RG32F | R32G32_FLOAT
RED: RED R8 | R8_UNORM
RG: RG RG8 | R8G8_UNORM
RED: R16 | R16_UNORM
RG: RG16 | R16G16_UNORM
RGBA: RGBA8I | R8G8B8A8_SINT
RGB: RGB8I | R8G8B8_SINT R8G8B8X8_SINT
ALPHA: ALPHA8I | A8_SINT
ALPHA: ALPHA16I | A16_SINT
ALPHA: ALPHA32I | A32_SINT
ALPHA: ALPHA8UI | A8_UINT
ALPHA: ALPHA16UI | A16_UINT
ALPHA: ALPHA32UI | A32_UINT
INTENSITY: INTENSITY8I | I8_SINT
INTENSITY: INTENSITY16I | I16_SINT
INTENSITY: INTENSITY32I | I32_SINT
INTENSITY: INTENSITY8UI | I8_UINT
INTENSITY: INTENSITY16UI | I16_UINT
INTENSITY: INTENSITY32UI | I32_UINT
LUMINANCE: LUMINANCE8I | L8_SINT
LUMINANCE: LUMINANCE16I | L16_SINT
LUMINANCE: LUMINANCE32I | L32_SINT
LUMINANCE: LUMINANCE8UI | L8_UINT
LUMINANCE: LUMINANCE16UI | L16_UINT
LUMINANCE: LUMINANCE32UI | L32_UINT
LUMINANCE_ALPHA: LUMINANCE_ALPHA8I | L8A8_SINT
LUMINANCE_ALPHA: LUMINANCE_ALPHA16I | L16A16_SINT
LUMINANCE_ALPHA: LUMINANCE_ALPHA32I | L32A32_SINT
LUMINANCE_ALPHA: LUMINANCE_ALPHA8UI | L8A8_UINT
LUMINANCE_ALPHA: LUMINANCE_ALPHA16UI | L16A16_UINT
LUMINANCE_ALPHA: LUMINANCE_ALPHA32UI | L32A32_UINT
RGB: RGB16I | R16G16B16_SINT R16G16B16X16_SINT
RGBA: RGBA16I | R16G16B16A16_SINT
RGB: RGB32I | R32G32B32_SINT
RGBA: RGBA32I | R32G32B32A32_SINT
RGBA: RGBA8UI | R8G8B8A8_UINT
RGB: RGB8UI | R8G8B8_UINT R8G8B8X8_UINT
RGB: RGB16UI | R16G16B16_UINT R16G16B16X16_UINT
RGBA: RGBA16UI | R16G16B16A16_UINT
RGB: RGB32UI | R32G32B32_UINT
RGBA: RGBA32UI | R32G32B32A32_UINT
RED: R8I | R8_SINT
RED: R16I | R16_SINT
RED: R32I | R32_SINT
RED: R8UI | R8_UINT
RED: R16UI | R16_UINT
RED: R32UI | R32_UINT
RG: RG8I | R8G8_SINT
RG: RG16I | R16G16_SINT
RG: RG32I | R32G32_SINT
RG: RG8UI | R8G8_UINT
RG: RG16UI | R16G16_UINT
RG: RG32UI | R32G32_UINT
RED: RED_SNORM R8_SNORM | R8_SNORM
RED: R16_SNORM | R16_SNORM
RG: RG_SNORM RG8_SNORM | R8G8_SNORM
RG: RG16_SNORM | R16G16_SNORM
RGB: RGB_SNORM RGB8_SNORM | R8G8B8X8_SNORM
RGBA: RGBA_SNORM RGBA8_SNORM | R8G8B8A8_SNORM
RGB: RGB16_SNORM | R16G16B16X16_SNORM
RGBA: RGBA16_SNORM | R16G16B16A16_SNORM
ALPHA: ALPHA_SNORM ALPHA8_SNORM | A8_SNORM
ALPHA: ALPHA16_SNORM | A16_SNORM
LUMINANCE: LUMINANCE_SNORM LUMINANCE8_SNORM | L8_SNORM
LUMINANCE: LUMINANCE16_SNORM | L16_SNORM
LUMINANCE_ALPHA: LUMINANCE_ALPHA_SNORM LUMINANCE8_ALPHA8_SNORM | L8A8_SNORM
LUMINANCE_ALPHA: LUMINANCE16_ALPHA16_SNORM | L16A16_SNORM
INTENSITY: INTENSITY_SNORM INTENSITY8_SNORM | I8_SNORM
INTENSITY: INTENSITY16_SNORM | I16_SNORM
RGB: RGB9_E5 | R9G9B9E5_FLOAT
RGB: R11F_G11F_B10F | R11G11B10_FLOAT
RGBA: RGB10_A2UI | R10G10B10A2_UINT
"""


def _parse_map():
    table = {}
    for line in _MAP.strip().splitlines():
        head, cands = line.split("|")
        base, names = head.split(":")
        for name in names.split():
            enum = int(name) if name.isdigit() else _e(name)
            table[enum] = (getattr(E, "GL_" + base), name, tuple(cands.split()))
    return table


_FORMAT_MAP = _parse_map()
#: Every uncompressed internal format Mesa accepts here, mapped to its base format.
INTERNAL_FORMATS = {k: v[0] for k, v in _FORMAT_MAP.items()}

_UNSIZED = {E.GL_RGBA, E.GL_RGB, E.GL_RG, E.GL_RED, E.GL_ALPHA, E.GL_INTENSITY, E.GL_LUMINANCE,
            E.GL_LUMINANCE_ALPHA, E.GL_SRGB, E.GL_SRGB_ALPHA, E.GL_SLUMINANCE,
            E.GL_SLUMINANCE_ALPHA, E.GL_RGBA_SNORM, E.GL_RGB_SNORM, E.GL_RG_SNORM,
            E.GL_RED_SNORM, E.GL_ALPHA_SNORM, E.GL_INTENSITY_SNORM, E.GL_LUMINANCE_SNORM,
            E.GL_LUMINANCE_ALPHA_SNORM, E.GL_DEPTH_COMPONENT, E.GL_DEPTH_STENCIL,
            E.GL_STENCIL_INDEX}
_UNSIGNED_TYPES = {E.GL_UNSIGNED_BYTE, E.GL_UNSIGNED_SHORT, E.GL_UNSIGNED_INT,
                   E.GL_UNSIGNED_BYTE_3_3_2, E.GL_UNSIGNED_BYTE_2_3_3_REV,
                   E.GL_UNSIGNED_SHORT_5_6_5, E.GL_UNSIGNED_SHORT_5_6_5_REV,
                   E.GL_UNSIGNED_SHORT_4_4_4_4, E.GL_UNSIGNED_SHORT_4_4_4_4_REV,
                   E.GL_UNSIGNED_SHORT_5_5_5_1, E.GL_UNSIGNED_SHORT_1_5_5_5_REV,
                   E.GL_UNSIGNED_INT_8_8_8_8, E.GL_UNSIGNED_INT_8_8_8_8_REV,
                   E.GL_UNSIGNED_INT_10_10_10_2, E.GL_UNSIGNED_INT_2_10_10_10_REV,
                   C.GL_UNSIGNED_SHORT_8_8_MESA, C.GL_UNSIGNED_SHORT_8_8_REV_MESA}

_BASE_NAMES = {getattr(E, "GL_" + n): n for n in
               ("RGBA", "RGB", "RG", "RED", "ALPHA", "LUMINANCE", "LUMINANCE_ALPHA", "INTENSITY",
                "DEPTH_COMPONENT", "DEPTH_STENCIL", "STENCIL_INDEX")}
_NAME_BASES = {v: k for k, v in _BASE_NAMES.items()}


def _llvmpipe_supported(mf: MFormat) -> bool:
    """``llvmpipe_is_format_supported`` for a 2D sampler view (lp_screen.c).

    llvmpipe refuses 3-channel array formats whose pixel is not 96 bits
    (RGB8, RGB16, RGB16F...); everything else in the tables is supported.
    """
    non_void = [c for c in mf.chans if c.type != "X"]
    same = all((c.type, c.size, c.norm, c.pure) == (non_void[0].type, non_void[0].size,
                                                    non_void[0].norm, non_void[0].pure)
               for c in non_void)
    if len(mf.chans) == 3 and same and mf.block_bits != 96 and mf.layout != "other":
        return False
    return True


# ---------------------------------------------------------------- client side
_ARRAY_KIND = {E.GL_UNSIGNED_BYTE: ("u", 8), E.GL_BYTE: ("s", 8), E.GL_UNSIGNED_SHORT: ("u", 16),
               E.GL_SHORT: ("s", 16), E.GL_UNSIGNED_INT: ("u", 32), E.GL_INT: ("s", 32),
               E.GL_HALF_FLOAT: ("f", 16), C.GL_HALF_FLOAT_OES: ("f", 16), E.GL_FLOAT: ("f", 32)}
_SWIZ = {  # get_swizzle_from_gl_format
    E.GL_RGBA: (0, 1, 2, 3), E.GL_RGBA_INTEGER: (0, 1, 2, 3), E.GL_BGRA: (2, 1, 0, 3),
    E.GL_BGRA_INTEGER: (2, 1, 0, 3), C.GL_ABGR_EXT: (3, 2, 1, 0), E.GL_RGB: (0, 1, 2, 5),
    E.GL_RGB_INTEGER: (0, 1, 2, 5), E.GL_BGR: (2, 1, 0, 5), E.GL_BGR_INTEGER: (2, 1, 0, 5),
    E.GL_LUMINANCE_ALPHA: (0, 0, 0, 1), E.GL_LUMINANCE_ALPHA_INTEGER_EXT: (0, 0, 0, 1),
    E.GL_RG: (0, 1, 4, 5), E.GL_RG_INTEGER: (0, 1, 4, 5), E.GL_RED: (0, 4, 4, 5),
    E.GL_RED_INTEGER: (0, 4, 4, 5), E.GL_GREEN: (4, 0, 4, 5), E.GL_GREEN_INTEGER: (4, 0, 4, 5),
    E.GL_BLUE: (4, 4, 0, 5), E.GL_BLUE_INTEGER: (4, 4, 0, 5), E.GL_ALPHA: (4, 4, 4, 0),
    E.GL_ALPHA_INTEGER: (4, 4, 4, 0), E.GL_LUMINANCE: (0, 0, 0, 5),
    E.GL_LUMINANCE_INTEGER_EXT: (0, 0, 0, 5), E.GL_INTENSITY: (0, 0, 0, 0),
    E.GL_DEPTH_COMPONENT: (0, 6, 6, 6), E.GL_STENCIL_INDEX: (6, 0, 6, 6),
}
_PACKED_MF = {  # _mesa_format_from_format_and_type, packed types
    E.GL_UNSIGNED_SHORT_5_6_5: {E.GL_RGB: "B5G6R5_UNORM", E.GL_BGR: "R5G6B5_UNORM",
                                E.GL_RGB_INTEGER: "B5G6R5_UINT"},
    E.GL_UNSIGNED_SHORT_5_6_5_REV: {E.GL_RGB: "R5G6B5_UNORM", E.GL_BGR: "B5G6R5_UNORM",
                                    E.GL_RGB_INTEGER: "R5G6B5_UINT"},
    E.GL_UNSIGNED_SHORT_4_4_4_4: {E.GL_RGBA: "A4B4G4R4_UNORM", E.GL_BGRA: "A4R4G4B4_UNORM",
                                  C.GL_ABGR_EXT: "R4G4B4A4_UNORM", E.GL_RGBA_INTEGER: "A4B4G4R4_UINT",
                                  E.GL_BGRA_INTEGER: "A4R4G4B4_UINT"},
    E.GL_UNSIGNED_SHORT_4_4_4_4_REV: {E.GL_RGBA: "R4G4B4A4_UNORM", E.GL_BGRA: "B4G4R4A4_UNORM",
                                      C.GL_ABGR_EXT: "A4B4G4R4_UNORM",
                                      E.GL_RGBA_INTEGER: "R4G4B4A4_UINT",
                                      E.GL_BGRA_INTEGER: "B4G4R4A4_UINT"},
    E.GL_UNSIGNED_SHORT_5_5_5_1: {E.GL_RGBA: "A1B5G5R5_UNORM", E.GL_BGRA: "A1R5G5B5_UNORM",
                                  E.GL_RGBA_INTEGER: "A1B5G5R5_UINT", E.GL_BGRA_INTEGER: "A1R5G5B5_UINT"},
    E.GL_UNSIGNED_SHORT_1_5_5_5_REV: {E.GL_RGBA: "R5G5B5A1_UNORM", E.GL_BGRA: "B5G5R5A1_UNORM",
                                      E.GL_RGBA_INTEGER: "R5G5B5A1_UINT",
                                      E.GL_BGRA_INTEGER: "B5G5R5A1_UINT"},
    E.GL_UNSIGNED_BYTE_3_3_2: {E.GL_RGB: "B2G3R3_UNORM", E.GL_RGB_INTEGER: "B2G3R3_UINT"},
    E.GL_UNSIGNED_BYTE_2_3_3_REV: {E.GL_RGB: "R3G3B2_UNORM", E.GL_RGB_INTEGER: "R3G3B2_UINT"},
    E.GL_UNSIGNED_INT_5_9_9_9_REV: {E.GL_RGB: "R9G9B9E5_FLOAT"},
    E.GL_UNSIGNED_INT_10_10_10_2: {E.GL_RGBA: "A2B10G10R10_UNORM", E.GL_RGBA_INTEGER: "A2B10G10R10_UINT",
                                   E.GL_BGRA: "A2R10G10B10_UNORM", E.GL_BGRA_INTEGER: "A2R10G10B10_UINT"},
    E.GL_UNSIGNED_INT_2_10_10_10_REV: {E.GL_RGB: "R10G10B10X2_UNORM", E.GL_RGBA: "R10G10B10A2_UNORM",
                                       E.GL_RGBA_INTEGER: "R10G10B10A2_UINT",
                                       E.GL_BGRA: "B10G10R10A2_UNORM",
                                       E.GL_BGRA_INTEGER: "B10G10R10A2_UINT"},
    E.GL_UNSIGNED_INT_8_8_8_8: {E.GL_RGBA: "A8B8G8R8_UNORM", E.GL_BGRA: "A8R8G8B8_UNORM",
                                C.GL_ABGR_EXT: "R8G8B8A8_UNORM", E.GL_RGBA_INTEGER: "A8B8G8R8_UINT",
                                E.GL_BGRA_INTEGER: "A8R8G8B8_UINT"},
    E.GL_UNSIGNED_INT_8_8_8_8_REV: {E.GL_RGBA: "R8G8B8A8_UNORM", E.GL_BGRA: "B8G8R8A8_UNORM",
                                    C.GL_ABGR_EXT: "A8B8G8R8_UNORM", E.GL_RGBA_INTEGER: "R8G8B8A8_UINT",
                                    E.GL_BGRA_INTEGER: "B8G8R8A8_UINT"},
    E.GL_UNSIGNED_INT_10F_11F_11F_REV: {E.GL_RGB: "R11G11B10_FLOAT"},
    E.GL_FLOAT: {E.GL_DEPTH_COMPONENT: "Z32_FLOAT"},
    E.GL_UNSIGNED_INT: {E.GL_DEPTH_COMPONENT: "Z32_UNORM"},
    E.GL_UNSIGNED_SHORT: {E.GL_DEPTH_COMPONENT: "Z16_UNORM"},
    E.GL_UNSIGNED_INT_24_8: {E.GL_DEPTH_STENCIL: "S8_UINT_Z24_UNORM",
                             E.GL_DEPTH_COMPONENT: "X8Z24_UNORM"},
    E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV: {E.GL_DEPTH_STENCIL: "Z32_FLOAT_S8X24_UINT"},
}


def client_mformat(format: int, type: int):
    """``_mesa_format_from_format_and_type``: an :class:`ArrayFmt` or :class:`MFormat`.

    None for GL_COLOR_INDEX (and pairs Mesa has no format for).
    """
    if format == E.GL_COLOR_INDEX:
        return None
    if type in _ARRAY_KIND and format in _SWIZ:
        kind, bits = _ARRAY_KIND[type]
        base = {E.GL_DEPTH_COMPONENT: "depth", E.GL_STENCIL_INDEX: "stencil"}.get(format, "rgba")
        normalized = not (C.is_integer_format(format) or format == E.GL_STENCIL_INDEX)
        nch = 1 if format == E.GL_INTENSITY else len(C.FORMATS[format])
        return ArrayFmt(kind, bits, nch, _SWIZ[format], normalized, base)
    name = _PACKED_MF.get(type, {}).get(format)
    return mformat(name) if name else None


@lru_cache(maxsize=None)
def _array_to_mformat():
    """``_mesa_format_from_array_format``: later formats win, sRGB skipped."""
    from ._table import TABLE
    out = {}
    for name in TABLE:
        mf = mformat(name)
        if mf.colorspace == "srgb":
            continue
        af = mf.array_format
        if af is not None:
            out[af] = mf
    return out


def matching_mformat(format: int, type: int):
    """The Mesa format that matches (format, type) for a memcpy, or None."""
    f = client_mformat(format, type)
    if isinstance(f, ArrayFmt):
        return _array_to_mformat().get(f)
    return f


def pipe_for(internalformat: int, format: int = 0, type: int = 0):
    """The gallium format llvmpipe stores ``internalformat`` in (st_choose_format)."""
    if internalformat not in _FORMAT_MAP:
        return None
    if internalformat in _UNSIZED and format and type in _UNSIGNED_TYPES:
        try:
            mf = matching_mformat(format, type)
        except KeyError:
            mf = None
        if mf is not None and _llvmpipe_supported(mf) and mf.base == _BASE_NAMES.get(internalformat):
            return mf
    if type == E.GL_UNSIGNED_INT_2_10_10_10_REV:
        internalformat = {E.GL_RGB: E.GL_RGB10, E.GL_RGBA: E.GL_RGB10_A2}.get(internalformat, internalformat)
    if type == E.GL_UNSIGNED_SHORT_5_5_5_1:
        internalformat = {E.GL_RGB: E.GL_RGB5, E.GL_RGBA: E.GL_RGB5_A1}.get(internalformat, internalformat)
    for name in _FORMAT_MAP[internalformat][2]:
        mf = mformat(name)
        if _llvmpipe_supported(mf):
            return mf
    return None


# ------------------------------------------------------------ InternalFormat

@dataclass(frozen=True)
class InternalFormat:
    """An internal format and the storage Mesa picks for it on llvmpipe.

    Attributes
    ----------
    enum : int
        The internal format as given (what GL_TEXTURE_INTERNAL_FORMAT reports).
    base_format : int
        GL base internal format (GL_RGBA, GL_LUMINANCE, GL_DEPTH_STENCIL...).
    pipe : str
        The gallium format of the storage (e.g. ``'R8G8B8X8_UNORM'``).
    kind : str
        'unorm', 'snorm', 'float', 'half', 'uint', 'int', 'srgb', 'depth',
        'depth_float', 'depth_stencil', 'stencil', 'packed_float' or 'shared_exp'.
    channel_names : tuple of str
        Stored channels, in the order of the storage array's last axis.
    bits : tuple of int
        Bits of each stored channel (32 for the packed-float word).
    dtype : numpy.dtype
        dtype of the storage array.
    """

    enum: int
    base_format: int
    pipe: str
    kind: str
    channel_names: tuple
    bits: tuple
    dtype: np.dtype = field(compare=False)

    @property
    def channels(self) -> int:
        """Number of stored channels."""
        return len(self.channel_names)

    @property
    def mformat(self) -> MFormat:
        return mformat(self.pipe)

    @property
    def is_integer(self) -> bool:
        return self.kind in ("uint", "int")

    @property
    def is_depth(self) -> bool:
        return self.base_format in (E.GL_DEPTH_COMPONENT, E.GL_DEPTH_STENCIL)

    @property
    def is_stencil(self) -> bool:
        return self.base_format in (E.GL_STENCIL_INDEX, E.GL_DEPTH_STENCIL)

    @property
    def is_srgb(self) -> bool:
        return self.kind == "srgb"

    @property
    def compressed(self) -> bool:
        return False

    def stored_channel_index(self):
        """For each stored channel, the index of the gallium channel holding it."""
        mf = self.mformat
        sw = mf.swizzle
        pos = {"R": sw[0], "G": sw[1], "B": sw[2], "A": sw[3], "L": sw[0], "I": sw[0],
               "D": sw[0], "S": sw[1]}
        return [pos[c] for c in self.channel_names] if self.channel_names != ("RGB",) else [0]


def _describe(mf: MFormat):
    base = mf.base
    if mf.name in ("R11G11B10_FLOAT", "R9G9B9E5_FLOAT"):
        kind = "packed_float" if mf.name.startswith("R11") else "shared_exp"
        return kind, ("RGB",), (32,), np.dtype(np.uint32)
    names = {"RGBA": ("R", "G", "B", "A"), "RGB": ("R", "G", "B"), "RG": ("R", "G"),
             "RED": ("R",), "ALPHA": ("A",), "LUMINANCE": ("L",), "LUMINANCE_ALPHA": ("L", "A"),
             "INTENSITY": ("I",), "DEPTH_COMPONENT": ("D",), "DEPTH_STENCIL": ("D", "S"),
             "STENCIL_INDEX": ("S",)}[base]
    sw = mf.swizzle
    pos = {"R": sw[0], "G": sw[1], "B": sw[2], "A": sw[3], "L": sw[0], "I": sw[0], "D": sw[0], "S": sw[1]}
    chans = [mf.chans[pos[n]] for n in names]
    bits = tuple(c.size for c in chans)
    c0 = chans[0]
    if mf.colorspace == "zs":
        if base == "STENCIL_INDEX":
            return "stencil", names, bits, np.dtype(np.uint8)
        if base == "DEPTH_STENCIL":
            if c0.type == "F":
                return "depth_stencil", names, bits, np.dtype(np.float64)
            return "depth_stencil", names, bits, np.dtype(np.uint32)
        if c0.type == "F":
            return "depth_float", names, bits, np.dtype(np.float32)
        return "depth", names, bits, np.dtype(np.uint16 if c0.size <= 16 else np.uint32)
    if c0.type == "F":
        if c0.size == 16:
            return "half", names, bits, np.dtype(np.float16)
        return "float", names, bits, np.dtype(np.float32)
    if mf.colorspace == "srgb":
        kind = "srgb"
    else:
        kind = mf.datatype
    size = max(bits)
    width = 8 if size <= 8 else 16 if size <= 16 else 32
    signed = c0.type == "S"
    return kind, names, bits, np.dtype(f"{'i' if signed else 'u'}{width // 8}")


def base_format(internalformat: int):
    """``_mesa_base_tex_format``: the base format, or None when invalid."""
    return INTERNAL_FORMATS.get(internalformat)


def lookup(internalformat: int, format: int = 0, type: int = 0):
    """The :class:`InternalFormat` for ``internalformat``, or None if Mesa rejects it.

    ``format`` and ``type`` are the upload's client pair: for an unsized
    internal format they can change the storage (see the module docstring).
    Compressed internal formats give None (not modelled).
    """
    mf = pipe_for(internalformat, format, type)
    if mf is None:
        return None
    return _make(internalformat, mf.name)


@lru_cache(maxsize=None)
def _make(internalformat: int, pipe: str) -> InternalFormat:
    mf = mformat(pipe)
    kind, names, bits, dtype = _describe(mf)
    return InternalFormat(internalformat, INTERNAL_FORMATS[internalformat], pipe, kind, names,
                          bits, dtype)


# ------------------------------------------------------ glformats predicates

def is_color_format(f: int) -> bool:
    """``_mesa_is_color_format`` for the enums modelled here."""
    if f in (E.GL_DEPTH_COMPONENT, E.GL_DEPTH_STENCIL, E.GL_STENCIL_INDEX, C.GL_YCBCR_MESA,
             E.GL_COLOR_INDEX):
        return False
    if f in _FORMAT_MAP:
        return _FORMAT_MAP[f][0] not in (E.GL_DEPTH_COMPONENT, E.GL_DEPTH_STENCIL, E.GL_STENCIL_INDEX)
    return f in C.FORMATS or f in (E.GL_INTENSITY, E.GL_BGRA)


def is_depth_format(f: int) -> bool:
    """``_mesa_is_depth_format``."""
    return f in (E.GL_DEPTH_COMPONENT, E.GL_DEPTH_COMPONENT16, E.GL_DEPTH_COMPONENT24,
                 E.GL_DEPTH_COMPONENT32, E.GL_DEPTH_COMPONENT32F)


def is_depthstencil_format(f: int) -> bool:
    """``_mesa_is_depthstencil_format``."""
    return f in (E.GL_DEPTH24_STENCIL8, E.GL_DEPTH_STENCIL, E.GL_DEPTH32F_STENCIL8)


def is_stencil_format(f: int) -> bool:
    """``_mesa_is_stencil_format`` (only GL_STENCIL_INDEX itself)."""
    return f == E.GL_STENCIL_INDEX


def is_integer_internal(f: int) -> bool:
    """``_mesa_is_enum_format_integer`` of an internal format."""
    if f in _FORMAT_MAP:
        name = _FORMAT_MAP[f][1]
        return name.endswith("I") or name.endswith("UI") or name == "RGB10_A2UI"
    return C.is_integer_format(f)


def formats_agree(internalformat: int, format: int) -> bool:
    """``texture_formats_agree`` (teximage.c)."""
    if is_color_format(internalformat) and not is_color_format(format) and format != E.GL_COLOR_INDEX:
        return False
    if (is_depth_format(internalformat) or is_depthstencil_format(internalformat)) != \
            (is_depth_format(format) or is_depthstencil_format(format)):
        return False
    if (internalformat == C.GL_YCBCR_MESA) != (format == C.GL_YCBCR_MESA):
        return False
    return True


def integer_mismatch(internalformat: int, format: int) -> bool:
    """glTexImage's integer/non-integer check: the two disagree on integer-ness."""
    return C.is_integer_format(format) != is_integer_internal(internalformat)


_DS_TARGETS = {E.GL_TEXTURE_1D, E.GL_PROXY_TEXTURE_1D, E.GL_TEXTURE_2D, E.GL_PROXY_TEXTURE_2D,
               E.GL_TEXTURE_1D_ARRAY, E.GL_PROXY_TEXTURE_1D_ARRAY, E.GL_TEXTURE_2D_ARRAY,
               E.GL_PROXY_TEXTURE_2D_ARRAY, E.GL_TEXTURE_RECTANGLE, E.GL_PROXY_TEXTURE_RECTANGLE,
               E.GL_TEXTURE_CUBE_MAP, E.GL_PROXY_TEXTURE_CUBE_MAP, E.GL_TEXTURE_CUBE_MAP_ARRAY,
               E.GL_PROXY_TEXTURE_CUBE_MAP_ARRAY, E.GL_TEXTURE_CUBE_MAP_POSITIVE_X,
               E.GL_TEXTURE_CUBE_MAP_NEGATIVE_X, E.GL_TEXTURE_CUBE_MAP_POSITIVE_Y,
               E.GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, E.GL_TEXTURE_CUBE_MAP_POSITIVE_Z,
               E.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z}


def legal_for_target(target: int, internalformat: int) -> bool:
    """``_mesa_legal_texture_base_format_for_target``: depth/stencil bases only on
    1D, 2D, rectangle, cube map and their array (and proxy) targets."""
    base = INTERNAL_FORMATS.get(internalformat)
    if base in (E.GL_DEPTH_COMPONENT, E.GL_DEPTH_STENCIL, E.GL_STENCIL_INDEX):
        return target in _DS_TARGETS
    return True


# -------------------------------------------------------- level parameters
_DATATYPE_ENUM = {"unorm": E.GL_UNSIGNED_NORMALIZED, "snorm": E.GL_SIGNED_NORMALIZED,
                  "float": E.GL_FLOAT, "uint": E.GL_UNSIGNED_INT, "int": E.GL_INT}
_HAS = {  # _mesa_base_format_has_channel
    "R": {"RED", "RG", "RGB", "RGBA"}, "G": {"RG", "RGB", "RGBA"}, "B": {"RGB", "RGBA"},
    "A": {"RGBA", "ALPHA", "LUMINANCE_ALPHA"}, "L": {"LUMINANCE", "LUMINANCE_ALPHA"},
    "I": {"INTENSITY"}, "Z": {"DEPTH_STENCIL", "DEPTH_COMPONENT"},
}
_SIZE_PNAMES = {E.GL_TEXTURE_RED_SIZE: "R", E.GL_TEXTURE_GREEN_SIZE: "G",
                E.GL_TEXTURE_BLUE_SIZE: "B", E.GL_TEXTURE_ALPHA_SIZE: "A",
                E.GL_TEXTURE_LUMINANCE_SIZE: "L", E.GL_TEXTURE_INTENSITY_SIZE: "I",
                E.GL_TEXTURE_DEPTH_SIZE: "Z"}
_TYPE_PNAMES = {E.GL_TEXTURE_RED_TYPE: "R", E.GL_TEXTURE_GREEN_TYPE: "G",
                E.GL_TEXTURE_BLUE_TYPE: "B", E.GL_TEXTURE_ALPHA_TYPE: "A",
                E.GL_TEXTURE_LUMINANCE_TYPE: "L", E.GL_TEXTURE_INTENSITY_TYPE: "I",
                E.GL_TEXTURE_DEPTH_TYPE: "Z"}
#: The format-dependent pnames :func:`level_parameter` answers.
LEVEL_PNAMES = (E.GL_TEXTURE_INTERNAL_FORMAT, *_SIZE_PNAMES, E.GL_TEXTURE_STENCIL_SIZE,
                E.GL_TEXTURE_SHARED_SIZE, *_TYPE_PNAMES, E.GL_TEXTURE_COMPRESSED)


def level_parameter(fmt: InternalFormat, pname: int):
    """The glGetTexLevelParameter value of a format-dependent ``pname``.

    Follows ``get_tex_level_parameter_image`` (texparam.c): sizes are the
    storage format's bits where the *base* format has the channel (so an RGB
    texture stored as RGBX reports ALPHA_SIZE 0); luminance and intensity
    fall back to min(red, green) bits; DEPTH and STENCIL sizes are the
    storage's bits whatever the base.  Raises KeyError for other pnames.
    """
    mf = fmt.mformat
    base = _BASE_NAMES[fmt.base_format]
    if pname == E.GL_TEXTURE_INTERNAL_FORMAT:
        return fmt.enum
    if pname == E.GL_TEXTURE_COMPRESSED:
        return 0
    if pname == E.GL_TEXTURE_SHARED_SIZE:
        return 5 if fmt.pipe == "R9G9B9E5_FLOAT" else 0
    if pname == E.GL_TEXTURE_STENCIL_SIZE:
        return mf.bits_of("S")
    if pname in _SIZE_PNAMES:
        comp = _SIZE_PNAMES[pname]
        if comp == "Z":
            return mf.bits_of("Z")
        if base not in _HAS[comp]:
            return 0
        bits = mf.bits_of(comp)
        if comp in "LI" and bits == 0:
            bits = min(mf.bits_of("R"), mf.bits_of("G"))
            if bits == 0 and comp == "I":
                bits = mf.bits_of("A")
        return bits
    if pname in _TYPE_PNAMES:
        comp = _TYPE_PNAMES[pname]
        if base not in _HAS[comp]:
            return E.GL_NONE
        return _DATATYPE_ENUM[mf.datatype]
    raise KeyError(pname)
