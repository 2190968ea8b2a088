"""Sampler objects (ARB_sampler_objects), as Mesa 22.3 implements them.

Follows ``src/mesa/main/samplerobj.c``. Sampler names are their own
namespace, allocated like textures (``MaxKey + 1``, never reused; measured:
generate 1..3, delete 2 and 3, generate again gives 4, 5). glGenSamplers
creates the objects at once, so glIsSampler is true before any bind
(measured). A sampler bound to a unit overrides the sampling state of
whatever texture that unit samples (:func:`effective_sampler`).

The conversions differ from glTexParameter's in small, measured ways:
glSamplerParameterf truncates floats for enum pnames (no rounding);
CUBE_MAP_SEAMLESS goes through a ``GLboolean`` (only the low 8 bits count,
256 is FALSE) and a bad value is INVALID_VALUE, not INVALID_ENUM;
glGetSamplerParameteriv rounds floats with a bare ``lroundf`` (no clamp:
3e9 reads as -1294967296 and NaN as 0) and converts the border colour
with FLOAT_TO_INT without clamping it; glGetSamplerParameterfv never clamps
the border colour; Iiv/Iuiv read floats with C casts.
"""
from __future__ import annotations

import numpy as np

from . import enums as E
from .entry import entry
from .errors import invalid_enum, invalid_operation, invalid_value
from .texobj import SamplerObject, SamplerState, TextureObject
from .texparam import (
    COMPARE_FUNCS,
    COMPARE_MODES,
    GL_TEXTURE_REDUCTION_MODE,
    MAG_FILTERS,
    MIN_FILTERS,
    REDUCTION_MODES,
    SRGB_DECODE_MODES,
    WRAP_MODES,
    border_color_as,
    c_bool8,
    c_int,
    c_uint,
    f32,
    float_to_int,
    float_values,
    int_to_float,
    int_values,
    lround,
    make_getter,
    need,
    scalar_int,
    set_border_color,
    wrap_int32,
)

__all__ = [
    "glGenSamplers",
    "glDeleteSamplers",
    "glIsSampler",
    "glBindSampler",
    "glSamplerParameteri",
    "glSamplerParameterf",
    "glSamplerParameteriv",
    "glSamplerParameterfv",
    "glSamplerParameterIiv",
    "glSamplerParameterIuiv",
    "glGetSamplerParameteriv",
    "glGetSamplerParameterfv",
    "glGetSamplerParameterIiv",
    "glGetSamplerParameterIuiv",
]

_WRAP_FIELDS = {E.GL_TEXTURE_WRAP_S: "wrap_s", E.GL_TEXTURE_WRAP_T: "wrap_t", E.GL_TEXTURE_WRAP_R: "wrap_r"}
_FLOAT_FIELDS = {
    E.GL_TEXTURE_MIN_LOD: "min_lod",
    E.GL_TEXTURE_MAX_LOD: "max_lod",
    E.GL_TEXTURE_LOD_BIAS: "lod_bias",
    E.GL_TEXTURE_MAX_ANISOTROPY: "max_anisotropy",
}
#: Enum-valued pnames and the values each accepts (``set_sampler_*``).
_ENUM_FIELDS = {
    **{pname: (field, WRAP_MODES) for pname, field in _WRAP_FIELDS.items()},
    E.GL_TEXTURE_MIN_FILTER: ("min_filter", MIN_FILTERS),
    E.GL_TEXTURE_MAG_FILTER: ("mag_filter", MAG_FILTERS),
    E.GL_TEXTURE_COMPARE_MODE: ("compare_mode", COMPARE_MODES),
    E.GL_TEXTURE_COMPARE_FUNC: ("compare_func", COMPARE_FUNCS),
    E.GL_TEXTURE_SRGB_DECODE_EXT: ("srgb_decode", SRGB_DECODE_MODES),
    GL_TEXTURE_REDUCTION_MODE: ("reduction_mode", REDUCTION_MODES),
}


# ---------------------------------------------------------------------------
# Object management.
# ---------------------------------------------------------------------------


@entry()
def glGenSamplers(ctx, n):
    """Create ``n`` sampler objects, as PyOpenGL returns them.

    One name comes back as a ``numpy.uint32`` scalar, other counts as a
    uint32 array (``n == 0`` gives an empty one); PyOpenGL raises ValueError
    for ``n < 0`` before reaching GL, and so does this.
    """
    from .textures import gen_names

    names, result = gen_names(ctx.samplers, n, "Samplers")
    for name in names:
        ctx.samplers.insert(name, SamplerObject(name, SamplerState()))
    return result


@entry()
def glDeleteSamplers(ctx, count, samplers):
    """Delete the first ``count`` names of ``samplers``.

    Bound samplers are unbound from every unit first; 0 and unknown names
    are ignored; ``count < 0`` is INVALID_VALUE. Names are not reused.
    """
    count = int(count)
    if count < 0:
        raise invalid_value("glDeleteSamplers(count)")
    names = [int(v) & 0xFFFFFFFF for v in np.asarray(samplers).reshape(-1)]
    if len(names) < count:
        raise ValueError(f"glDeleteSamplers: count={count} but only {len(names)} names given")
    for name in names[:count]:
        obj = ctx.samplers.get(name) if name else None
        if obj is None:
            continue
        for unit in ctx.units:
            if unit.sampler is obj:
                unit.sampler = None
        ctx.samplers.remove(name)


@entry(default=E.GL_FALSE)
def glIsSampler(ctx, sampler):
    """GL_TRUE for the name of an existing sampler object (from glGenSamplers on)."""
    name = int(sampler)
    return E.GL_TRUE if name and ctx.samplers.get(name) is not None else E.GL_FALSE


@entry()
def glBindSampler(ctx, unit, sampler):
    """Bind ``sampler`` (0: none) to texture image unit ``unit``.

    ``unit >= GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS`` is INVALID_VALUE, a name
    that is not a sampler object INVALID_OPERATION (``_mesa_BindSampler``).
    """
    unit, name = int(unit), int(sampler)
    if not 0 <= unit < ctx.limits.max_combined_texture_image_units:
        raise invalid_value(f"glBindSampler(unit {unit})")
    obj = None
    if name:
        obj = ctx.samplers.get(name)
        if obj is None:
            raise invalid_operation("glBindSampler(sampler)")
        obj.bound_once = True
    ctx.units[unit].sampler = obj


def get_sampler_binding(ctx) -> list[int]:
    """GL_SAMPLER_BINDING for glGet: the sampler bound to the active unit (0: none)."""
    obj = ctx.units[ctx.active_unit].sampler
    return [obj.name if obj is not None else 0]


def effective_sampler(ctx, unit: int, tex: TextureObject) -> SamplerState:
    """The sampling state a draw uses for ``tex`` on ``unit``.

    A sampler object bound to the unit overrides the texture's own sampling
    parameters (GL 4.6 section 8.2); otherwise the texture's apply. Only the
    sampler-state fields are affected: base/max level, swizzle and depth
    modes stay the texture's.

    Parameters
    ----------
    ctx : Context
    unit : int
        Texture image unit index (0-based).
    tex : TextureObject
        The texture the unit samples.

    Returns
    -------
    SamplerState
        The live state object (not a copy).
    """
    obj = ctx.units[unit].sampler
    return obj.state if obj is not None else tex.sampler


# ---------------------------------------------------------------------------
# glSamplerParameter*.
# ---------------------------------------------------------------------------


def _lookup(ctx, sampler, what: str) -> SamplerObject:
    """``sampler_parameter_error_check``: INVALID_OPERATION for a name that
    is not a sampler object (0 included)."""
    name = int(sampler)
    obj = ctx.samplers.get(name) if name else None
    if obj is None:
        raise invalid_operation(f"{what}(invalid sampler)")
    return obj


def set_sampler_parameter(state: SamplerState, pname: int, value, ctx) -> None:
    """Validate and store one scalar parameter (the ``set_sampler_*`` helpers).

    ``value`` has been converted by the variant already: an int for enum
    pnames and for CUBE_MAP_SEAMLESS (after its GLboolean narrowing), a
    float32 value for the float pnames.
    """
    if pname in _ENUM_FIELDS:
        field, allowed = _ENUM_FIELDS[pname]
        if getattr(state, field) == value:
            return
        if value not in allowed:
            raise invalid_enum(f"glSamplerParameter(param={value})")
        setattr(state, field, value)
    elif pname == E.GL_TEXTURE_MAX_ANISOTROPY:
        if state.max_anisotropy == value:
            return
        if value < 1.0:
            raise invalid_value(f"glSamplerParameter(param={value})")
        limit = float(ctx.limits.max_texture_max_anisotropy)
        state.max_anisotropy = value if value < limit else limit  # MIN2: NaN -> limit
    elif pname in _FLOAT_FIELDS:
        # Unchanged when equal, so -0.0 over 0.0 leaves +0.0.
        if getattr(state, _FLOAT_FIELDS[pname]) != value:
            setattr(state, _FLOAT_FIELDS[pname], value)
    elif pname == E.GL_TEXTURE_CUBE_MAP_SEAMLESS:
        if int(state.cube_map_seamless) == value:
            return
        if value not in (E.GL_TRUE, E.GL_FALSE):
            raise invalid_value(f"glSamplerParameter(param={value})")
        state.cube_map_seamless = bool(value)
    else:
        raise invalid_enum(f"glSamplerParameter(pname=0x{pname:04X})")


def _from_int(pname: int, value: int, unsigned: bool = False):
    """Convert an integer argument for ``pname`` as the int variants do."""
    if pname in _FLOAT_FIELDS:
        # (GLfloat) of a GLint, or of a GLuint for glSamplerParameterIuiv.
        return f32(value & 0xFFFFFFFF if unsigned else value)
    if pname == E.GL_TEXTURE_CUBE_MAP_SEAMLESS:
        return c_bool8(value)
    return wrap_int32(value)


def _from_float(pname: int, value: float):
    """Convert a float argument for ``pname`` as the float variants do."""
    if pname in _FLOAT_FIELDS:
        return value
    if pname == E.GL_TEXTURE_CUBE_MAP_SEAMLESS:
        return c_bool8(c_int(value))  # (GLboolean) of a float
    if pname in (E.GL_TEXTURE_SRGB_DECODE_EXT, GL_TEXTURE_REDUCTION_MODE):
        return wrap_int32(c_uint(value))  # (GLenum) of a float
    return c_int(value)  # (GLint)


def _check_scalar(pname: int, what: str) -> None:
    if pname == E.GL_TEXTURE_BORDER_COLOR:
        raise invalid_enum(f"{what}(pname=GL_TEXTURE_BORDER_COLOR)")


@entry()
def glSamplerParameteri(ctx, sampler, pname, param):
    """Set a sampler parameter from an int."""
    obj = _lookup(ctx, sampler, "glSamplerParameteri")
    pname, value = int(pname), scalar_int(param, "glSamplerParameteri")
    _check_scalar(pname, "glSamplerParameteri")
    set_sampler_parameter(obj.state, pname, _from_int(pname, value), ctx)


@entry()
def glSamplerParameterf(ctx, sampler, pname, param):
    """Set a sampler parameter from a float (enum pnames truncate it)."""
    obj = _lookup(ctx, sampler, "glSamplerParameterf")
    pname, value = int(pname), f32(param)
    _check_scalar(pname, "glSamplerParameterf")
    set_sampler_parameter(obj.state, pname, _from_float(pname, value), ctx)


def _set_ints(ctx, sampler, pname, params, what: str, border_kind: str | None) -> None:
    obj = _lookup(ctx, sampler, what)
    pname, ints = int(pname), int_values(params, what)
    if pname == E.GL_TEXTURE_BORDER_COLOR:
        need(ints, 4, what)
        if border_kind is None:  # glSamplerParameteriv: normalized
            set_border_color(obj.state, np.array([int_to_float(v) for v in ints[:4]], np.float32), "f")
        else:
            set_border_color(obj.state, ints, border_kind)
        return
    if pname in _ENUM_FIELDS or pname in _FLOAT_FIELDS or pname == E.GL_TEXTURE_CUBE_MAP_SEAMLESS:
        need(ints, 1, what)
    else:
        raise invalid_enum(f"{what}(pname=0x{pname:04X})")
    set_sampler_parameter(obj.state, pname, _from_int(pname, ints[0], border_kind == "ui"), ctx)


@entry()
def glSamplerParameteriv(ctx, sampler, pname, params):
    """Set a sampler parameter from ints (BORDER_COLOR: normalized)."""
    _set_ints(ctx, sampler, pname, params, "glSamplerParameteriv", None)


@entry()
def glSamplerParameterIiv(ctx, sampler, pname, params):
    """Set a sampler parameter from ints (BORDER_COLOR: stored as ints)."""
    _set_ints(ctx, sampler, pname, params, "glSamplerParameterIiv", "i")


@entry()
def glSamplerParameterIuiv(ctx, sampler, pname, params):
    """Set a sampler parameter from uints (BORDER_COLOR: stored as uints)."""
    _set_ints(ctx, sampler, pname, params, "glSamplerParameterIuiv", "ui")


@entry()
def glSamplerParameterfv(ctx, sampler, pname, params):
    """Set a sampler parameter from floats (BORDER_COLOR: stored as floats)."""
    obj = _lookup(ctx, sampler, "glSamplerParameterfv")
    pname, values = int(pname), float_values(params)
    if pname == E.GL_TEXTURE_BORDER_COLOR:
        need(values, 4, "glSamplerParameterfv")
        set_border_color(obj.state, values, "f")
        return
    if pname in _ENUM_FIELDS or pname in _FLOAT_FIELDS or pname == E.GL_TEXTURE_CUBE_MAP_SEAMLESS:
        need(values, 1, "glSamplerParameterfv")
    else:
        raise invalid_enum(f"glSamplerParameterfv(pname=0x{pname:04X})")
    set_sampler_parameter(obj.state, pname, _from_float(pname, float(values[0])), ctx)


# ---------------------------------------------------------------------------
# glGetSamplerParameter*.
# ---------------------------------------------------------------------------


def get_sampler_parameter(state: SamplerState, pname: int, variant: str, what: str):
    """The values glGetSamplerParameter{fv,iv,Iiv,Iuiv} (``variant`` 'f',
    'i', 'I', 'UI') reads: floats for 'f', ints (int32, or uint32 for 'UI')
    otherwise."""
    if pname == E.GL_TEXTURE_BORDER_COLOR:
        if variant == "f":
            return border_color_as(state, "f")  # never clamped for samplers
        if variant == "i":
            return [float_to_int(float(v)) for v in border_color_as(state, "f")]
        return [int(v) for v in border_color_as(state, "i")]
    if pname in _ENUM_FIELDS:
        value = getattr(state, _ENUM_FIELDS[pname][0])
        return [float(value)] if variant == "f" else [wrap_int32(value)]
    if pname == E.GL_TEXTURE_CUBE_MAP_SEAMLESS:
        value = int(state.cube_map_seamless)
        return [float(value)] if variant == "f" else [value]
    if pname in _FLOAT_FIELDS:
        value = float(getattr(state, _FLOAT_FIELDS[pname]))
        if variant == "f":
            return [value]
        if variant == "i":
            return [wrap_int32(lround(value))]  # lroundf, then (GLint) of the long
        if variant == "I":
            return [c_int(value)]  # (GLint)
        return [c_uint(value)]  # (GLuint)
    raise invalid_enum(f"{what}(pname=0x{pname:X})")


def _query(ctx, sampler, pname, variant, name):
    return get_sampler_parameter(_lookup(ctx, sampler, name).state, int(pname), variant, name)


glGetSamplerParameterfv = make_getter("glGetSamplerParameterfv", "f", _query)
glGetSamplerParameteriv = make_getter("glGetSamplerParameteriv", "i", _query)
glGetSamplerParameterIiv = make_getter("glGetSamplerParameterIiv", "I", _query)
glGetSamplerParameterIuiv = make_getter("glGetSamplerParameterIuiv", "UI", _query)
