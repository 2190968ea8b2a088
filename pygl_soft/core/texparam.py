"""glTexParameter* and glGetTexParameter*, as Mesa 22.3 implements them.

Follows ``src/mesa/main/texparam.c``: each setter converts its argument the
way that variant does (``_mesa_texture_parameter[f|fv|i|iv|Iiv|Iuiv]``),
then ``set_tex_parameteri`` or ``set_tex_parameterf`` validates it against
the texture's target and stores it. The getters follow
``get_tex_parameter[fv|iv|Iiv]``. Every conversion between floats and
integers is the one measured on Mesa 22.3 llvmpipe (x86-64), including the
undefined ones of C (``(GLint)NaN`` is INT_MIN there, as ``cvttss2si``
gives); see :func:`c_int` and friends.

One Mesa quirk breaks "an invalid call changes nothing":
``glTexParameteriv(GL_TEXTURE_SWIZZLE_RGBA)`` stores the components one by
one and stops at the first invalid one, so the ones before it stay changed
(measured).

The border colour is one 4 x 32-bit union in Mesa
(``pipe_color_union``): floats, ints and uints set through the different
variants share its bits, and each getter reads the bits its own way
(glGetTexParameterIiv of a float colour returns the float's bit pattern).
:func:`border_color_bits` gives those bits.
"""
from __future__ import annotations

import ctypes
import math

import numpy as np

from . import enums as E
from .entry import entry
from .errors import invalid_enum, invalid_operation, invalid_value
from .texobj import TEXTURE_TARGETS, SamplerState, TextureObject

__all__ = [
    "glTexParameteri",
    "glTexParameterf",
    "glTexParameteriv",
    "glTexParameterfv",
    "glTexParameterIiv",
    "glTexParameterIuiv",
    "glGetTexParameteriv",
    "glGetTexParameterfv",
    "glGetTexParameterIiv",
    "glGetTexParameterIuiv",
    "glTextureParameteri",
    "glTextureParameterf",
    "glTextureParameteriv",
    "glTextureParameterfv",
    "glTextureParameterIiv",
    "glTextureParameterIuiv",
    "glGetTextureParameteriv",
    "glGetTextureParameterfv",
    "glGetTextureParameterIiv",
    "glGetTextureParameterIuiv",
]

# Enums that pygl_soft.core.enums (PyOpenGL's registry) does not carry.
GL_MIRROR_CLAMP_EXT = 0x8742
GL_MIRROR_CLAMP_TO_BORDER_EXT = 0x8912
GL_TEXTURE_REDUCTION_MODE = 0x9366
GL_WEIGHTED_AVERAGE = 0x9367
GL_TEXTURE_TILING_EXT = 0x9580

INT32_MIN, INT32_MAX = -(2**31), 2**31 - 1

#: Targets glTexParameter accepts (``is_texparameteri_target_valid``);
#: GL_TEXTURE_BUFFER is refused with INVALID_ENUM (measured).
PARAM_TARGETS = frozenset(TEXTURE_TARGETS) - {E.GL_TEXTURE_BUFFER}

#: Targets whose sampler state cannot be set
#: (``_mesa_target_allows_setting_sampler_parameters``).
MULTISAMPLE_TARGETS = frozenset((E.GL_TEXTURE_2D_MULTISAMPLE, E.GL_TEXTURE_2D_MULTISAMPLE_ARRAY))

#: Wrap modes a sampler (and any non-rectangle texture) accepts on Mesa
#: 22.3 llvmpipe's compatibility profile.
WRAP_MODES = frozenset(
    (
        E.GL_REPEAT,
        E.GL_CLAMP,
        E.GL_CLAMP_TO_EDGE,
        E.GL_CLAMP_TO_BORDER,
        E.GL_MIRRORED_REPEAT,
        GL_MIRROR_CLAMP_EXT,
        E.GL_MIRROR_CLAMP_TO_EDGE,
        GL_MIRROR_CLAMP_TO_BORDER_EXT,
    )
)
#: What a rectangle texture accepts (``validate_texture_wrap_mode``).
RECT_WRAP_MODES = frozenset((E.GL_CLAMP, E.GL_CLAMP_TO_EDGE, E.GL_CLAMP_TO_BORDER))

MIN_FILTERS = frozenset(
    (
        E.GL_NEAREST,
        E.GL_LINEAR,
        E.GL_NEAREST_MIPMAP_NEAREST,
        E.GL_LINEAR_MIPMAP_NEAREST,
        E.GL_NEAREST_MIPMAP_LINEAR,
        E.GL_LINEAR_MIPMAP_LINEAR,
    )
)
MAG_FILTERS = frozenset((E.GL_NEAREST, E.GL_LINEAR))
COMPARE_MODES = frozenset((E.GL_NONE, E.GL_COMPARE_REF_TO_TEXTURE))
COMPARE_FUNCS = frozenset(
    (E.GL_LEQUAL, E.GL_GEQUAL, E.GL_EQUAL, E.GL_NOTEQUAL, E.GL_LESS, E.GL_GREATER, E.GL_ALWAYS, E.GL_NEVER)
)
SRGB_DECODE_MODES = frozenset((E.GL_DECODE_EXT, E.GL_SKIP_DECODE_EXT))
REDUCTION_MODES = frozenset((GL_WEIGHTED_AVERAGE, E.GL_MIN, E.GL_MAX))
DEPTH_TEXTURE_MODES = frozenset((E.GL_LUMINANCE, E.GL_INTENSITY, E.GL_ALPHA, E.GL_RED))
SWIZZLES = frozenset((E.GL_RED, E.GL_GREEN, E.GL_BLUE, E.GL_ALPHA, E.GL_ZERO, E.GL_ONE))
SWIZZLE_PNAMES = (E.GL_TEXTURE_SWIZZLE_R, E.GL_TEXTURE_SWIZZLE_G, E.GL_TEXTURE_SWIZZLE_B, E.GL_TEXTURE_SWIZZLE_A)

#: pnames that glTexParameterf rounds to an int (``_mesa_texture_parameterf``).
#: GL_TEXTURE_TILING_EXT is not among them in 22.3 (measured: 38274.6 -> 38274).
_F_AS_INT = frozenset(
    (
        E.GL_TEXTURE_MIN_FILTER,
        E.GL_TEXTURE_MAG_FILTER,
        E.GL_TEXTURE_WRAP_S,
        E.GL_TEXTURE_WRAP_T,
        E.GL_TEXTURE_WRAP_R,
        E.GL_TEXTURE_BASE_LEVEL,
        E.GL_TEXTURE_MAX_LEVEL,
        E.GL_GENERATE_MIPMAP,
        E.GL_TEXTURE_COMPARE_MODE,
        E.GL_TEXTURE_COMPARE_FUNC,
        E.GL_DEPTH_TEXTURE_MODE,
        E.GL_DEPTH_STENCIL_TEXTURE_MODE,
        E.GL_TEXTURE_SRGB_DECODE_EXT,
        GL_TEXTURE_REDUCTION_MODE,
        E.GL_TEXTURE_CUBE_MAP_SEAMLESS,
    )
    + SWIZZLE_PNAMES
)
#: pnames that glTexParameterfv truncates to an int (``_mesa_texture_parameterfv``).
_FV_AS_INT = _F_AS_INT - frozenset(SWIZZLE_PNAMES)
#: Float-valued pnames that the integer variants convert with ``(GLfloat)``.
_FLOAT_PNAMES = frozenset(
    (
        E.GL_TEXTURE_MIN_LOD,
        E.GL_TEXTURE_MAX_LOD,
        E.GL_TEXTURE_PRIORITY,
        E.GL_TEXTURE_MAX_ANISOTROPY,
        E.GL_TEXTURE_LOD_BIAS,
    )
)
#: pnames the scalar variants refuse ("non-scalar pname").
_VECTOR_PNAMES = frozenset((E.GL_TEXTURE_BORDER_COLOR, E.GL_TEXTURE_SWIZZLE_RGBA))

#: How many values PyOpenGL's glGet* returns for a pname (its
#: ``_glget_size_mapping``); every other texture pname has one.
PYOPENGL_SIZES = {E.GL_TEXTURE_BORDER_COLOR: 4, E.GL_TEXTURE_SWIZZLE_RGBA: 4, 0x8B9D: 4}  # 0x8B9D CROP_RECT_OES


# ---------------------------------------------------------------------------
# C conversions as Mesa 22.3 compiles them on x86-64 (all measured).
# ---------------------------------------------------------------------------


def wrap_int32(value: int) -> int:
    """Reduce an integer to int32 the way a C cast (or ctypes) does."""
    return ((int(value) + 2**31) & 0xFFFFFFFF) - 2**31


def f32(value) -> float:
    """Round to float32 as a ``GLfloat`` argument is (ctypes ``c_float``)."""
    return ctypes.c_float(value).value


def c_int(value: float) -> int:
    """``(GLint)value`` for a float or double: truncation; NaN and values
    out of range give INT_MIN (what ``cvttss2si``/``cvttsd2si`` return)."""
    if value != value or not -2147483649.0 < value < 2147483648.0:
        return INT32_MIN
    return int(value)


def c_uint(value: float) -> int:
    """``(GLuint)value`` for a float: gcc converts through a 64-bit
    ``cvttss2si`` and keeps the low 32 bits (measured: -2.5 -> 0xFFFFFFFE,
    5e9 -> 705032704, NaN and |x| >= 2**63 -> 0)."""
    if value != value or not -(2.0**63) <= value < 2.0**63:
        return 0
    return int(value) & 0xFFFFFFFF


def c_bool8(value: int) -> int:
    """``(GLboolean)value``: the low 8 bits (glSamplerParameter's seamless)."""
    return int(value) & 0xFF


def lround(value: float) -> int:
    """C ``lroundf`` (half away from zero) as a 64-bit long; NaN, infinities
    and values beyond the long range give LONG_MIN, as glibc does."""
    if value != value or math.isinf(value) or not -(2.0**63) <= value < 2.0**63:
        return -(2**63)
    magnitude = math.floor(abs(value) + 0.5) if abs(value) < 2.0**52 else abs(value)
    return int(math.copysign(magnitude, value))


def lclampf(value: float) -> int:
    """Mesa's ``LCLAMPF(value, INT32_MIN, INT32_MAX)``: a float state read
    as an integer, rounded half away from zero and clamped (texparam.c)."""
    if not value > -2147483648.0:  # NaN lands here too
        return INT32_MIN
    if value >= 2147483648.0:
        return INT32_MAX
    return lround(value)


def float_to_int(value: float) -> int:
    """Mesa's ``FLOAT_TO_INT``: ``(GLint)(2147483647.0 * x)`` in double."""
    return c_int(2147483647.0 * float(value))


def int_to_float(value: int) -> np.float32:
    """Mesa's ``INT_TO_FLOAT``: ``(2.0F * i + 1.0F) * (1.0F / 4294967294.0F)``
    in float32 arithmetic (fitted exactly to 6532 values measured on Mesa)."""
    scaled = np.float32(2.0) * np.float32(wrap_int32(value)) + np.float32(1.0)
    return np.float32(scaled * np.float32(1.0 / 4294967294.0))


def clamp01(value) -> float:
    """Mesa's ``CLAMP(x, 0.0F, 1.0F)`` (``x > 0 ? (x > 1 ? 1 : x) : 0``):
    NaN and -0.0 become +0.0 (measured through GL_TEXTURE_PRIORITY)."""
    if value > 0.0:
        return 1.0 if value > 1.0 else value
    return 0.0


def round_param(value: float) -> int:
    """glTexParameterf's conversion of a float for an enum/int pname
    (``_mesa_texture_parameterf``): ``(GLint)(x + 0.5)`` above zero,
    ``(GLint)(x - 0.5)`` otherwise, in double, clamped at
    ``(float)INT32_MAX == 2**31`` only beyond it (so 2**31 itself gives
    INT_MIN)."""
    if value > 0:
        return INT32_MAX if value > 2147483648.0 else c_int(value + 0.5)
    return INT32_MIN if value < -2147483648.0 else c_int(value - 0.5)


# ---------------------------------------------------------------------------
# Border colour union.
# ---------------------------------------------------------------------------


def border_color_bits(state: SamplerState) -> np.ndarray:
    """Return the border colour's four 32-bit patterns (Mesa's union).

    Parameters
    ----------
    state : SamplerState
        A texture's or a sampler object's state.

    Returns
    -------
    numpy.ndarray
        Shape ``(4,)``, dtype uint32.
    """
    if state.border_kind == "f":
        return np.array(state.border_color, dtype=np.float32).view(np.uint32)
    return np.array([int(v) & 0xFFFFFFFF for v in state.border_color], dtype=np.uint32)


def border_color_as(state: SamplerState, kind: str) -> np.ndarray:
    """Read the border union as ``'f'`` (float32), ``'i'`` (int32) or ``'ui'`` (uint32)."""
    dtype = {"f": np.float32, "i": np.int32, "ui": np.uint32}[kind]
    return border_color_bits(state).view(dtype)


def set_border_color(state: SamplerState, values, kind: str) -> None:
    """Store four floats (float32 array, bits kept), ints or uints."""
    if kind == "f":
        state.border_color = tuple(np.asarray(values, dtype=np.float32)[:4])
    elif kind == "i":
        state.border_color = tuple(wrap_int32(v) for v in values[:4])
    else:
        state.border_color = tuple(int(v) & 0xFFFFFFFF for v in values[:4])
    state.border_kind = kind


def clamp_fragment_color(ctx) -> bool:
    """Whether glGetTexParameterfv clamps the border colour to [0, 1].

    Mesa asks ``_mesa_get_clamp_fragment_color``: GL_CLAMP_FRAGMENT_COLOR,
    whose default GL_FIXED_ONLY means "when every colour buffer of the draw
    framebuffer is fixed point". pygl_soft's framebuffer is RGBA8, so by
    default it clamps. (On Mesa the answer depends on a *validated* draw
    framebuffer: the surfaceless context with framebuffer 0 does not clamp;
    an RGBA8 FBO does once glCheckFramebufferStatus or a draw validated it.)
    """
    mode = getattr(ctx, "clamp_fragment_color", E.GL_FIXED_ONLY)
    if mode == E.GL_FIXED_ONLY:
        return bool(getattr(ctx, "draw_buffer_fixed_point", True))
    return bool(mode)


# ---------------------------------------------------------------------------
# Argument handling (PyOpenGL's conventions).
# ---------------------------------------------------------------------------


def scalar_int(value, what: str) -> int:
    """A ``GLint`` argument: ints wrap to 32 bits (as ctypes does); floats are
    a TypeError, as PyOpenGL raises."""
    if isinstance(value, (bool, int, np.integer)):
        return wrap_int32(int(value))
    raise TypeError(f"{what}: expected an integer, got {type(value).__name__}")


def int_values(values, what: str) -> list[int]:
    """An integer array argument as a list of int32 values (bits kept)."""
    array = np.asarray(values)
    if array.size and array.dtype.kind not in "iub" and not (
        array.dtype == object and all(isinstance(v, (int, np.integer)) for v in array.ravel())
    ):
        raise TypeError(f"{what}: expected integers, got {array.dtype}")
    return [wrap_int32(int(v)) for v in array.ravel()]


def float_values(values) -> np.ndarray:
    """A float array argument as float32 (a float32 array keeps its bits)."""
    with np.errstate(over="ignore", invalid="ignore"):
        return np.asarray(values, dtype=np.float32).ravel()


def need(values, count: int, what: str) -> None:
    """Refuse a buffer shorter than what Mesa reads (undefined in GL)."""
    if len(values) < count:
        raise ValueError(f"{what}: this pname reads {count} values, got {len(values)}")


def pname_size(pname: int) -> int:
    """How many values glGet*Parameter* returns for ``pname``, as PyOpenGL sizes it."""
    return PYOPENGL_SIZES.get(int(pname), 1)


def as_result(values, dtype, pname: int, out=None):
    """Shape a query's values as PyOpenGL returns them.

    One value gives a numpy scalar; BORDER_COLOR and SWIZZLE_RGBA give a
    4-array. On a GL error (``values is None``) PyOpenGL's zero-filled
    buffer comes back. ``out`` (PyOpenGL's pass-in array) is filled too.
    ``values`` must already fit ``dtype`` (a float32 array keeps its bits).
    """
    size = pname_size(pname)
    array = np.zeros(size, dtype=dtype)
    if values is not None:
        count = min(size, len(values))
        array[:count] = values[:count]
    if out is not None:
        flat = np.asarray(out).reshape(-1)
        count = min(size, flat.size)
        flat[:count] = array[:count]
    return array[0] if size == 1 else array


# ---------------------------------------------------------------------------
# Which object: by target on the active unit, or by name (DSA).
# ---------------------------------------------------------------------------


def texture_for_target(ctx, target, what: str) -> TextureObject:
    """The texture bound to ``target`` on the active unit
    (``_mesa_get_texobj_by_target_and_texunit``); INVALID_ENUM otherwise."""
    target = int(target)
    if target not in PARAM_TARGETS:
        raise invalid_enum(f"{what}(target=0x{target:04X})")
    return ctx.bound_texture(target)


def texture_by_name(ctx, texture, what: str) -> TextureObject:
    """The texture called ``texture`` for the DSA entry points
    (``get_texobj_by_name``): INVALID_OPERATION for an unknown name, and for
    an object whose target is not one glTexParameter accepts."""
    name = int(texture)
    tex = ctx.textures.get(name) if name else None
    if tex is None:
        raise invalid_operation(f"{what}(texture={name})")
    if tex.target not in PARAM_TARGETS:
        raise invalid_operation(f"{what}(target)")
    return tex


# ---------------------------------------------------------------------------
# set_tex_parameteri / set_tex_parameterf.
# ---------------------------------------------------------------------------


def _allow_sampler_state(tex: TextureObject, pname: int, dsa: bool) -> None:
    """Multisample textures have no sampler state: INVALID_ENUM, or
    INVALID_OPERATION from the DSA entry points (``invalid_dsa``)."""
    if tex.target in MULTISAMPLE_TARGETS:
        make = invalid_operation if dsa else invalid_enum
        raise make(f"glTexParameter(pname=0x{pname:04X}) on a multisample texture")


def _bad_param(value: int) -> Exception:
    return invalid_enum(f"glTexParameter(param=0x{value & 0xFFFFFFFF:X})")


def set_tex_parameteri(ctx, tex: TextureObject, pname: int, params: list[int], dsa: bool) -> None:
    """Validate and store an integer-valued parameter (``set_tex_parameteri``).

    ``params`` holds int32 values; only SWIZZLE_RGBA reads four.
    """
    s = tex.sampler
    p = params[0]
    if pname in (E.GL_TEXTURE_WRAP_S, E.GL_TEXTURE_WRAP_T, E.GL_TEXTURE_WRAP_R):
        _allow_sampler_state(tex, pname, dsa)
        field = {E.GL_TEXTURE_WRAP_S: "wrap_s", E.GL_TEXTURE_WRAP_T: "wrap_t", E.GL_TEXTURE_WRAP_R: "wrap_r"}[pname]
        if getattr(s, field) == p:
            return
        allowed = RECT_WRAP_MODES if tex.target == E.GL_TEXTURE_RECTANGLE else WRAP_MODES
        if p not in allowed:
            raise _bad_param(p)
        setattr(s, field, p)
    elif pname == E.GL_TEXTURE_MIN_FILTER:
        _allow_sampler_state(tex, pname, dsa)
        if s.min_filter == p:
            return
        allowed = MAG_FILTERS if tex.target == E.GL_TEXTURE_RECTANGLE else MIN_FILTERS
        if p not in allowed:
            raise _bad_param(p)
        s.min_filter = p
    elif pname == E.GL_TEXTURE_MAG_FILTER:
        _allow_sampler_state(tex, pname, dsa)
        if s.mag_filter == p:
            return
        if p not in MAG_FILTERS:
            raise _bad_param(p)
        s.mag_filter = p
    elif pname == E.GL_TEXTURE_BASE_LEVEL:
        if tex.base_level == p:
            return
        # GL 4.5 section 8.10: non-zero base level of a rectangle or
        # multisample texture is INVALID_OPERATION, checked before the sign.
        if (tex.target in MULTISAMPLE_TARGETS or tex.target == E.GL_TEXTURE_RECTANGLE) and p != 0:
            raise invalid_operation(f"glTexParameter(base level {p} on this target)")
        if p < 0:
            raise invalid_value(f"glTexParameter(param={p})")
        # ARB_texture_storage: an immutable texture clamps it to levels - 1.
        tex.base_level = min(tex.immutable_levels - 1, p) if tex.immutable_format else p
    elif pname == E.GL_TEXTURE_MAX_LEVEL:
        if tex.max_level == p:
            return
        if p < 0 or (tex.target == E.GL_TEXTURE_RECTANGLE and p > 0):
            raise invalid_value(f"glTexParameter(param={p})")
        if tex.immutable_format:
            p = max(tex.base_level, min(p, tex.immutable_levels - 1))
        tex.max_level = p
    elif pname == E.GL_GENERATE_MIPMAP:
        tex.generate_mipmap = p != 0
    elif pname == E.GL_TEXTURE_COMPARE_MODE:
        _allow_sampler_state(tex, pname, dsa)
        if s.compare_mode == p:
            return
        if p not in COMPARE_MODES:
            raise _bad_param(p)
        s.compare_mode = p
    elif pname == E.GL_TEXTURE_COMPARE_FUNC:
        _allow_sampler_state(tex, pname, dsa)
        if s.compare_func == p:
            return
        if p not in COMPARE_FUNCS:
            raise _bad_param(p)
        s.compare_func = p
    elif pname == E.GL_DEPTH_TEXTURE_MODE:
        if tex.depth_texture_mode == p:
            return
        if p not in DEPTH_TEXTURE_MODES:
            raise _bad_param(p)
        tex.depth_texture_mode = p
    elif pname == E.GL_DEPTH_STENCIL_TEXTURE_MODE:
        if p not in (E.GL_STENCIL_INDEX, E.GL_DEPTH_COMPONENT):
            raise _bad_param(p)
        tex.depth_stencil_mode = p
    elif pname in SWIZZLE_PNAMES:
        if p not in SWIZZLES:
            raise invalid_enum(f"glTexParameter(swizzle 0x{p & 0xFFFFFFFF:X})")
        tex.swizzle[SWIZZLE_PNAMES.index(pname)] = p
    elif pname == E.GL_TEXTURE_SWIZZLE_RGBA:
        # Mesa stores component by component and returns at the first bad
        # one, leaving the earlier components changed (measured).
        for comp in range(4):
            if params[comp] not in SWIZZLES:
                raise invalid_enum(f"glTexParameter(swizzle 0x{params[comp] & 0xFFFFFFFF:X})")
            tex.swizzle[comp] = params[comp]
    elif pname == E.GL_TEXTURE_SRGB_DECODE_EXT:
        _allow_sampler_state(tex, pname, dsa)
        if p not in SRGB_DECODE_MODES:
            raise invalid_enum(f"glTexParameter(pname=0x{pname:04X})")
        s.srgb_decode = p
    elif pname == GL_TEXTURE_REDUCTION_MODE:
        _allow_sampler_state(tex, pname, dsa)
        if p not in REDUCTION_MODES:
            raise invalid_enum(f"glTexParameter(pname=0x{pname:04X})")
        s.reduction_mode = p
    elif pname == E.GL_TEXTURE_CUBE_MAP_SEAMLESS:
        _allow_sampler_state(tex, pname, dsa)
        if p not in (E.GL_TRUE, E.GL_FALSE):
            raise _bad_param(p)
        s.cube_map_seamless = bool(p)
    elif pname == GL_TEXTURE_TILING_EXT:
        _set_tiling(tex, pname, p)
    else:
        raise invalid_enum(f"glTexParameter(pname=0x{pname:04X})")


def _set_tiling(tex: TextureObject, pname: int, value: int) -> None:
    # EXT_memory_object: no validation of the value in 22.3; the field is a
    # 16-bit GLenum16 (measured: -3 reads back as 65533).
    if tex.immutable_format:
        raise invalid_enum(f"glTexParameter(pname=0x{pname:04X}) on an immutable texture")
    tex.tiling = value & 0xFFFF


def set_tex_parameterf(ctx, tex: TextureObject, pname: int, params, dsa: bool) -> None:
    """Validate and store a float-valued parameter (``set_tex_parameterf``).

    ``params`` is a float32 array; BORDER_COLOR reads four values.
    """
    s = tex.sampler
    p = float(params[0])
    if pname in (E.GL_TEXTURE_MIN_LOD, E.GL_TEXTURE_MAX_LOD, E.GL_TEXTURE_LOD_BIAS):
        _allow_sampler_state(tex, pname, dsa)
        field = {E.GL_TEXTURE_MIN_LOD: "min_lod", E.GL_TEXTURE_MAX_LOD: "max_lod", E.GL_TEXTURE_LOD_BIAS: "lod_bias"}
        # "if (old == new) return": -0.0 over 0.0 leaves +0.0 (measured).
        if getattr(s, field[pname]) != p:
            setattr(s, field[pname], p)
    elif pname == E.GL_TEXTURE_PRIORITY:
        tex.priority = clamp01(p)
    elif pname == E.GL_TEXTURE_MAX_ANISOTROPY:
        _allow_sampler_state(tex, pname, dsa)
        if s.max_anisotropy == p:
            return
        if p < 1.0:
            raise invalid_value("glTexParameter(param)")
        # MIN2(p, max): NaN compares false and becomes the maximum (measured).
        limit = float(ctx.limits.max_texture_max_anisotropy)
        s.max_anisotropy = p if p < limit else limit
    elif pname == E.GL_TEXTURE_BORDER_COLOR:
        if tex.target in MULTISAMPLE_TARGETS:
            # BORDER_COLOR goes to invalid_enum even from DSA (measured).
            raise invalid_enum("glTexParameter(pname=GL_TEXTURE_BORDER_COLOR) on a multisample texture")
        need(params, 4, "glTexParameter(GL_TEXTURE_BORDER_COLOR)")
        # llvmpipe has float textures, so Mesa stores the floats unclamped.
        set_border_color(s, params, "f")
    elif pname == GL_TEXTURE_TILING_EXT:
        _set_tiling(tex, pname, c_int(p))
    else:
        raise invalid_enum(f"glTexParameter(pname=0x{pname:04X})")


# ---------------------------------------------------------------------------
# The variants (``_mesa_texture_parameter*``).
# ---------------------------------------------------------------------------


def texture_parameterf(ctx, tex, pname, param, dsa=False) -> None:
    """``_mesa_texture_parameterf``: enum pnames take the rounded float."""
    pname, value = int(pname), f32(param)
    if pname in _F_AS_INT:
        set_tex_parameteri(ctx, tex, pname, [round_param(value), 0, 0, 0], dsa)
    elif pname in _VECTOR_PNAMES:
        raise invalid_enum("glTexParameterf(non-scalar pname)")
    else:
        set_tex_parameterf(ctx, tex, pname, np.array([value, 0, 0, 0], dtype=np.float32), dsa)


def texture_parameterfv(ctx, tex, pname, params, dsa=False) -> None:
    """``_mesa_texture_parameterfv``: enum pnames take ``(GLint)`` truncation."""
    pname, values = int(pname), float_values(params)
    if pname in _FV_AS_INT:
        need(values, 1, "glTexParameterfv")
        set_tex_parameteri(ctx, tex, pname, [c_int(float(values[0])), 0, 0, 0], dsa)
    elif pname in SWIZZLE_PNAMES or pname == E.GL_TEXTURE_SWIZZLE_RGBA:
        count = 4 if pname == E.GL_TEXTURE_SWIZZLE_RGBA else 1
        need(values, count, "glTexParameterfv")
        ints = [c_int(float(v)) for v in values[:count]] + [0] * (4 - count)
        set_tex_parameteri(ctx, tex, pname, ints, dsa)
    else:
        if pname != E.GL_TEXTURE_BORDER_COLOR:
            need(values, 1, "glTexParameterfv")
        set_tex_parameterf(ctx, tex, pname, values, dsa)


def texture_parameteri(ctx, tex, pname, param, dsa=False) -> None:
    """``_mesa_texture_parameteri``: float pnames take ``(GLfloat)param``."""
    pname, value = int(pname), scalar_int(param, "glTexParameteri")
    if pname in _FLOAT_PNAMES:
        set_tex_parameterf(ctx, tex, pname, np.array([value, 0, 0, 0], dtype=np.float32), dsa)
    elif pname in _VECTOR_PNAMES:
        raise invalid_enum("glTexParameteri(non-scalar pname)")
    else:
        set_tex_parameteri(ctx, tex, pname, [value, 0, 0, 0], dsa)


def texture_parameteriv(ctx, tex, pname, ints: list[int], dsa=False) -> None:
    """``_mesa_texture_parameteriv`` on int32 values: BORDER_COLOR goes
    through INT_TO_FLOAT, float pnames through ``(GLfloat)``."""
    pname = int(pname)
    if pname == E.GL_TEXTURE_BORDER_COLOR:
        need(ints, 4, "glTexParameteriv(GL_TEXTURE_BORDER_COLOR)")
        floats = np.array([int_to_float(v) for v in ints[:4]], dtype=np.float32)
        set_tex_parameterf(ctx, tex, pname, floats, dsa)
    elif pname in _FLOAT_PNAMES:
        need(ints, 1, "glTexParameteriv")
        set_tex_parameterf(ctx, tex, pname, np.array([ints[0], 0, 0, 0], dtype=np.float32), dsa)
    else:
        need(ints, 4 if pname == E.GL_TEXTURE_SWIZZLE_RGBA else 1, "glTexParameteriv")
        set_tex_parameteri(ctx, tex, pname, list(ints) + [0] * 3, dsa)


def texture_parameter_integer(ctx, tex, pname, params, kind: str, dsa=False) -> None:
    """``_mesa_texture_parameterIiv`` (``kind='i'``) and ``...Iuiv`` (``'ui'``):
    BORDER_COLOR stores the integers; anything else is glTexParameteriv of
    the same bits."""
    pname = int(pname)
    ints = int_values(params, "glTexParameterI" + ("iv" if kind == "i" else "uiv"))
    if pname == E.GL_TEXTURE_BORDER_COLOR:
        if tex.target in MULTISAMPLE_TARGETS:
            make = invalid_operation if dsa else invalid_enum
            raise make("glTextureParameterIiv(texture)")
        need(ints, 4, "glTexParameterIiv(GL_TEXTURE_BORDER_COLOR)")
        set_border_color(tex.sampler, ints, kind)
    else:
        texture_parameteriv(ctx, tex, pname, ints, dsa)


# ---------------------------------------------------------------------------
# get_tex_parameter*.
# ---------------------------------------------------------------------------


def _state(tex: TextureObject, pname: int):
    """``(kind, value)`` of a non-border pname: kind 'i' (stored as an
    integer/enum), 'f' (a float that integer queries round with LCLAMPF) or
    'p' (the priority, which integer queries scale with FLOAT_TO_INT)."""
    s = tex.sampler
    table = {
        E.GL_TEXTURE_MAG_FILTER: ("i", s.mag_filter),
        E.GL_TEXTURE_MIN_FILTER: ("i", s.min_filter),
        E.GL_TEXTURE_WRAP_S: ("i", s.wrap_s),
        E.GL_TEXTURE_WRAP_T: ("i", s.wrap_t),
        E.GL_TEXTURE_WRAP_R: ("i", s.wrap_r),
        E.GL_TEXTURE_RESIDENT: ("i", 1),
        E.GL_TEXTURE_PRIORITY: ("p", tex.priority),
        E.GL_TEXTURE_MIN_LOD: ("f", s.min_lod),
        E.GL_TEXTURE_MAX_LOD: ("f", s.max_lod),
        E.GL_TEXTURE_BASE_LEVEL: ("i", tex.base_level),
        E.GL_TEXTURE_MAX_LEVEL: ("i", tex.max_level),
        E.GL_TEXTURE_MAX_ANISOTROPY: ("f", s.max_anisotropy),
        E.GL_GENERATE_MIPMAP: ("i", int(tex.generate_mipmap)),
        E.GL_TEXTURE_COMPARE_MODE: ("i", s.compare_mode),
        E.GL_TEXTURE_COMPARE_FUNC: ("i", s.compare_func),
        E.GL_DEPTH_TEXTURE_MODE: ("i", tex.depth_texture_mode),
        E.GL_DEPTH_STENCIL_TEXTURE_MODE: ("i", tex.depth_stencil_mode),
        E.GL_TEXTURE_LOD_BIAS: ("f", s.lod_bias),
        E.GL_TEXTURE_SWIZZLE_R: ("i", tex.swizzle[0]),
        E.GL_TEXTURE_SWIZZLE_G: ("i", tex.swizzle[1]),
        E.GL_TEXTURE_SWIZZLE_B: ("i", tex.swizzle[2]),
        E.GL_TEXTURE_SWIZZLE_A: ("i", tex.swizzle[3]),
        E.GL_TEXTURE_SWIZZLE_RGBA: ("i", list(tex.swizzle)),
        E.GL_TEXTURE_CUBE_MAP_SEAMLESS: ("i", int(s.cube_map_seamless)),
        E.GL_TEXTURE_IMMUTABLE_FORMAT: ("i", int(tex.immutable_format)),
        E.GL_TEXTURE_IMMUTABLE_LEVELS: ("i", tex.immutable_levels),
        E.GL_TEXTURE_VIEW_MIN_LEVEL: ("i", tex.view_min_level),
        E.GL_TEXTURE_VIEW_NUM_LEVELS: ("i", tex.view_num_levels),
        E.GL_TEXTURE_VIEW_MIN_LAYER: ("i", tex.view_min_layer),
        E.GL_TEXTURE_VIEW_NUM_LAYERS: ("i", tex.view_num_layers),
        E.GL_TEXTURE_SRGB_DECODE_EXT: ("i", s.srgb_decode),
        GL_TEXTURE_REDUCTION_MODE: ("i", s.reduction_mode),
        E.GL_IMAGE_FORMAT_COMPATIBILITY_TYPE: ("i", tex.image_format_compatibility_type),
        GL_TEXTURE_TILING_EXT: ("i", tex.tiling),
    }
    # GL_TEXTURE_TARGET is core-profile only: INVALID_ENUM here (measured).
    if pname not in table:
        return None
    return table[pname]


def get_tex_parameter(ctx, tex: TextureObject, pname: int, variant: str, what: str) -> list:
    """The values glGetTexParameter{fv,iv,Iiv,Iuiv} (``variant`` 'f', 'i',
    'I', 'UI') reads for ``pname``: floats for 'f', int32 values otherwise."""
    pname = int(pname)
    if pname == E.GL_TEXTURE_BORDER_COLOR:
        if variant in ("I", "UI"):
            return [int(v) for v in border_color_as(tex.sampler, "i")]
        floats = border_color_as(tex.sampler, "f")
        if variant == "f":
            # The unclamped floats come back bit for bit (NaN payloads too).
            return np.array([clamp01(v) for v in floats], np.float32) if clamp_fragment_color(ctx) else floats
        return [float_to_int(clamp01(float(v))) for v in floats]
    entry_ = _state(tex, pname)
    if entry_ is None:
        raise invalid_enum(f"{what}(pname=0x{pname:X})")
    kind, value = entry_
    values = value if isinstance(value, list) else [value]
    if variant == "f":
        return [float(v) for v in values]
    if kind == "f":
        return [lclampf(float(v)) for v in values]
    if kind == "p":
        return [float_to_int(v) for v in values]
    return [wrap_int32(v) for v in values]


def typed_result(values, variant: str, pname: int, out=None):
    """Wrap query values in the variant's dtype ('f' float32, 'UI' uint32,
    else int32); ``values is None`` (a GL error) gives PyOpenGL's zeros."""
    if variant == "f":
        return as_result(values, np.float32, pname, out)
    if variant == "UI":
        values = None if values is None else [int(v) & 0xFFFFFFFF for v in values]
        return as_result(values, np.uint32, pname, out)
    return as_result(values, np.int32, pname, out)


#: What a getter's entry returns on a GL error; replaced by the zero buffer.
GL_ERROR = object()


def make_getter(name: str, variant: str, query, fill_only: bool = False):
    """Build a glGet*Parameter* entry point.

    ``query(ctx, handle, pname, variant, name)`` returns the values or raises
    a GL error; the entry point returns them shaped as PyOpenGL does, and
    PyOpenGL's zero-filled buffer (shaped by ``pname``) after a GL error.
    With ``fill_only`` (the GL 4.5 DSA getters, which PyOpenGL leaves raw)
    the ``params`` array is required, filled, and None is returned.
    """

    def impl(ctx, handle, pname, params=None):
        return typed_result(query(ctx, handle, pname, variant, name), variant, int(pname), params)

    impl.__name__ = impl.__qualname__ = name
    gl_call = entry(default=GL_ERROR)(impl)
    kind = {"f": "float32", "UI": "uint32"}.get(variant, "int32")

    if fill_only:

        def call(handle, pname, params):
            if gl_call(handle, pname, params) is GL_ERROR:
                typed_result(None, variant, int(pname), params)

        call.__doc__ = f"``{name}(texture, pname, params)``: fill ``params`` ({kind}); returns None, as PyOpenGL."
    else:

        def call(handle, pname, params=None):
            result = gl_call(handle, pname, params)
            if result is GL_ERROR:
                return typed_result(None, variant, int(pname), params)
            return result

        call.__doc__ = (
            f"``{name}(target_or_object, pname, params=None)``: the parameter as {kind} "
            "(a scalar, or a 4-array for BORDER_COLOR and SWIZZLE_RGBA), as PyOpenGL returns it."
        )
    call.__name__ = call.__qualname__ = name
    call.gl_name = name
    return call


def _query_bound(ctx, target, pname, variant, name):
    return get_tex_parameter(ctx, texture_for_target(ctx, target, name), pname, variant, name)


def _query_named(ctx, texture, pname, variant, name):
    return get_tex_parameter(ctx, texture_by_name(ctx, texture, name), pname, variant, name)


glGetTexParameterfv = make_getter("glGetTexParameterfv", "f", _query_bound)
glGetTexParameteriv = make_getter("glGetTexParameteriv", "i", _query_bound)
glGetTexParameterIiv = make_getter("glGetTexParameterIiv", "I", _query_bound)
glGetTexParameterIuiv = make_getter("glGetTexParameterIuiv", "UI", _query_bound)
glGetTextureParameterfv = make_getter("glGetTextureParameterfv", "f", _query_named, fill_only=True)
glGetTextureParameteriv = make_getter("glGetTextureParameteriv", "i", _query_named, fill_only=True)
glGetTextureParameterIiv = make_getter("glGetTextureParameterIiv", "I", _query_named, fill_only=True)
glGetTextureParameterIuiv = make_getter("glGetTextureParameterIuiv", "UI", _query_named, fill_only=True)


# ---------------------------------------------------------------------------
# Entry points.
# ---------------------------------------------------------------------------


@entry()
def glTexParameterf(ctx, target, pname, param):
    """Set a texture parameter from a float (enum pnames round it)."""
    tex = texture_for_target(ctx, target, "glTexParameterf")
    texture_parameterf(ctx, tex, pname, param)


@entry()
def glTexParameteri(ctx, target, pname, param):
    """Set a texture parameter from an int (float pnames convert it)."""
    tex = texture_for_target(ctx, target, "glTexParameteri")
    texture_parameteri(ctx, tex, pname, param)


@entry()
def glTexParameterfv(ctx, target, pname, params):
    """Set a texture parameter from floats (enum pnames truncate them)."""
    tex = texture_for_target(ctx, target, "glTexParameterfv")
    texture_parameterfv(ctx, tex, pname, params)


@entry()
def glTexParameteriv(ctx, target, pname, params):
    """Set a texture parameter from ints (BORDER_COLOR: normalized)."""
    tex = texture_for_target(ctx, target, "glTexParameteriv")
    texture_parameteriv(ctx, tex, pname, int_values(params, "glTexParameteriv"))


@entry()
def glTexParameterIiv(ctx, target, pname, params):
    """Set a texture parameter from ints (BORDER_COLOR: stored as ints)."""
    tex = texture_for_target(ctx, target, "glTexParameterIiv")
    texture_parameter_integer(ctx, tex, pname, params, "i")


@entry()
def glTexParameterIuiv(ctx, target, pname, params):
    """Set a texture parameter from uints (BORDER_COLOR: stored as uints)."""
    tex = texture_for_target(ctx, target, "glTexParameterIuiv")
    texture_parameter_integer(ctx, tex, pname, params, "ui")


@entry()
def glTextureParameterf(ctx, texture, pname, param):
    """DSA glTexParameterf on the texture called ``texture``."""
    texture_parameterf(ctx, texture_by_name(ctx, texture, "glTextureParameterf"), pname, param, dsa=True)


@entry()
def glTextureParameteri(ctx, texture, pname, param):
    """DSA glTexParameteri on the texture called ``texture``."""
    texture_parameteri(ctx, texture_by_name(ctx, texture, "glTextureParameteri"), pname, param, dsa=True)


@entry()
def glTextureParameterfv(ctx, texture, pname, params):
    """DSA glTexParameterfv on the texture called ``texture``."""
    texture_parameterfv(ctx, texture_by_name(ctx, texture, "glTextureParameterfv"), pname, params, dsa=True)


@entry()
def glTextureParameteriv(ctx, texture, pname, params):
    """DSA glTexParameteriv on the texture called ``texture``."""
    tex = texture_by_name(ctx, texture, "glTextureParameteriv")
    texture_parameteriv(ctx, tex, pname, int_values(params, "glTextureParameteriv"), dsa=True)


@entry()
def glTextureParameterIiv(ctx, texture, pname, params):
    """DSA glTexParameterIiv on the texture called ``texture``."""
    tex = texture_by_name(ctx, texture, "glTextureParameterIiv")
    texture_parameter_integer(ctx, tex, pname, params, "i", dsa=True)


@entry()
def glTextureParameterIuiv(ctx, texture, pname, params):
    """DSA glTexParameterIuiv on the texture called ``texture``."""
    tex = texture_by_name(ctx, texture, "glTextureParameterIuiv")
    texture_parameter_integer(ctx, tex, pname, params, "ui", dsa=True)
