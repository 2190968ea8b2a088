"""glTexEnv / glGetTexEnv of the GL_COMBINE parameters (ARB_texture_env_combine and relatives).

Validation as ``src/mesa/main/texenv.c`` (Mesa 22.3), with the extensions
llvmpipe exposes (EXT_texture_env_dot3, ATI_texture_env_combine3,
NV_texture_env_combine4; measured in GL_EXTENSIONS):

* GL_COMBINE_RGB accepts REPLACE, MODULATE, ADD, ADD_SIGNED, INTERPOLATE,
  SUBTRACT, DOT3_RGB(A), DOT3_RGB(A)_EXT and the three ATI modes;
  GL_COMBINE_ALPHA the same without the DOT3 modes (GL_INVALID_ENUM).
* GL_SOURCEn_RGB/ALPHA (n = 0..3): TEXTURE, CONSTANT, PRIMARY_COLOR,
  PREVIOUS, TEXTURE0..7 (below GL_MAX_TEXTURE_UNITS, 8), ZERO, ONE.
* GL_OPERANDn_RGB: SRC_COLOR, ONE_MINUS_SRC_COLOR, SRC_ALPHA,
  ONE_MINUS_SRC_ALPHA; GL_OPERANDn_ALPHA only the two alpha ones.
* GL_RGB_SCALE / GL_ALPHA_SCALE: exactly 1.0, 2.0 or 4.0 (compared as
  floats), otherwise GL_INVALID_VALUE; read back as 1, 2, 4.

The module is imported by ``state_calls``; it has no entry points of its own.
"""
from __future__ import annotations

from . import enums as E
from .errors import invalid_enum, invalid_value

__all__: list = []

GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT = 0x8740, 0x8741
GL_MODULATE_ADD_ATI, GL_MODULATE_SIGNED_ADD_ATI, GL_MODULATE_SUBTRACT_ATI = 0x8744, 0x8745, 0x8746
GL_COMBINE4_NV = 0x8503
GL_SOURCE3_RGB_NV, GL_SOURCE3_ALPHA_NV = 0x8583, 0x858B
GL_OPERAND3_RGB_NV, GL_OPERAND3_ALPHA_NV = 0x8593, 0x859B

SOURCE_RGB = (E.GL_SOURCE0_RGB, E.GL_SOURCE1_RGB, E.GL_SOURCE2_RGB, GL_SOURCE3_RGB_NV)
SOURCE_A = (E.GL_SOURCE0_ALPHA, E.GL_SOURCE1_ALPHA, E.GL_SOURCE2_ALPHA, GL_SOURCE3_ALPHA_NV)
OPERAND_RGB = (E.GL_OPERAND0_RGB, E.GL_OPERAND1_RGB, E.GL_OPERAND2_RGB, GL_OPERAND3_RGB_NV)
OPERAND_A = (E.GL_OPERAND0_ALPHA, E.GL_OPERAND1_ALPHA, E.GL_OPERAND2_ALPHA, GL_OPERAND3_ALPHA_NV)

#: every glTexEnv(GL_TEXTURE_ENV) pname this module handles
COMBINE_PNAMES = frozenset((E.GL_COMBINE_RGB, E.GL_COMBINE_ALPHA, E.GL_RGB_SCALE, E.GL_ALPHA_SCALE)
                           + SOURCE_RGB + SOURCE_A + OPERAND_RGB + OPERAND_A)

_MODES_BOTH = {E.GL_REPLACE, E.GL_MODULATE, E.GL_ADD, E.GL_ADD_SIGNED, E.GL_INTERPOLATE, E.GL_SUBTRACT,
               GL_MODULATE_ADD_ATI, GL_MODULATE_SIGNED_ADD_ATI, GL_MODULATE_SUBTRACT_ATI}
_MODES_RGB_ONLY = {E.GL_DOT3_RGB, E.GL_DOT3_RGBA, GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT}
_SOURCES = ({E.GL_TEXTURE, E.GL_CONSTANT, E.GL_PRIMARY_COLOR, E.GL_PREVIOUS, E.GL_ZERO, E.GL_ONE}
            | {E.GL_TEXTURE0 + i for i in range(8)})
_OPERANDS_A = {E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA}
_OPERANDS_RGB = _OPERANDS_A | {E.GL_SRC_COLOR, E.GL_ONE_MINUS_SRC_COLOR}


def _enum(v) -> int:
    f = float(v)
    if f != f or abs(f) >= 2.0 ** 31:
        return -2 ** 31
    return int(f)


def set_combine(comb, pname: int, param) -> None:
    """Validate and store one combiner parameter (``param`` as glTexEnvfv's float)."""
    if pname in (E.GL_COMBINE_RGB, E.GL_COMBINE_ALPHA):
        mode = _enum(param)
        if not (mode in _MODES_BOTH or (mode in _MODES_RGB_ONLY and pname == E.GL_COMBINE_RGB)):
            raise invalid_enum(f"glTexEnv(param=0x{mode & 0xFFFFFFFF:04X})")
        if pname == E.GL_COMBINE_RGB:
            comb.mode_rgb = mode
        else:
            comb.mode_a = mode
    elif pname in SOURCE_RGB or pname in SOURCE_A:
        src = _enum(param)
        if src not in _SOURCES:
            raise invalid_enum(f"glTexEnv(param=0x{src & 0xFFFFFFFF:04X})")
        if pname in SOURCE_RGB:
            comb.source_rgb[SOURCE_RGB.index(pname)] = src
        else:
            comb.source_a[SOURCE_A.index(pname)] = src
    elif pname in OPERAND_RGB or pname in OPERAND_A:
        op = _enum(param)
        alpha = pname in OPERAND_A
        if op not in (_OPERANDS_A if alpha else _OPERANDS_RGB):
            raise invalid_enum(f"glTexEnv(param=0x{op & 0xFFFFFFFF:04X})")
        if alpha:
            comb.operand_a[OPERAND_A.index(pname)] = op
        else:
            comb.operand_rgb[OPERAND_RGB.index(pname)] = op
    else:  # GL_RGB_SCALE, GL_ALPHA_SCALE: set_combiner_scale compares the float
        scale = float(param)
        shift = {1.0: 0, 2.0: 1, 4.0: 2}.get(scale)
        if shift is None:
            raise invalid_value("glTexEnv(GL_RGB_SCALE not 1, 2 or 4)")
        if pname == E.GL_RGB_SCALE:
            comb.shift_rgb = shift
        else:
            comb.shift_a = shift


def get_combine(comb, pname: int) -> int:
    """The value glGetTexEnv returns for a combiner ``pname`` (from :data:`COMBINE_PNAMES`)."""
    if pname == E.GL_COMBINE_RGB:
        return comb.mode_rgb
    if pname == E.GL_COMBINE_ALPHA:
        return comb.mode_a
    if pname == E.GL_RGB_SCALE:
        return 1 << comb.shift_rgb
    if pname == E.GL_ALPHA_SCALE:
        return 1 << comb.shift_a
    for names, values in ((SOURCE_RGB, comb.source_rgb), (SOURCE_A, comb.source_a),
                          (OPERAND_RGB, comb.operand_rgb), (OPERAND_A, comb.operand_a)):
        if pname in names:
            return values[names.index(pname)]
    raise KeyError(pname)
