"""glGetError and the simple state queries (glGetIntegerv and friends).

Mesa answers glGet from a table of typed values (``src/mesa/main/get.c``)
and converts between the query's type and the value's: a float read with
glGetIntegerv is rounded (``IROUND``), anything read with glGetBooleanv is
``value != 0``. Modules add their queryable state with :func:`register`.
"""
from __future__ import annotations

import math
from typing import Callable

import numpy as np

from . import enums as E
from .entry import entry
from .errors import invalid_enum
from .texobj import TARGET_BINDINGS

__all__ = ["glGetError", "glGetIntegerv", "glGetFloatv", "glGetDoublev", "glGetBooleanv", "glGetString"]

#: pname -> function(ctx) returning a list of ints or floats.
_GETTERS: dict[int, Callable] = {}


#: pname -> the array shape PyOpenGL returns (its glget size table), where not flat
_SHAPES: dict[int, tuple] = {}

#: pnames whose values are normalized (get_hash_params.py TYPE_FLOATN / TYPE_DOUBLEN)
_NORMALIZED: set[int] = set()

#: pnames whose values are unsigned (TYPE_UINT): glGetIntegerv clamps them to INT_MAX
_UNSIGNED: set[int] = set()


def register(pname: int, getter: Callable, shape: tuple | None = None, normalized: bool = False,
             unsigned: bool = False) -> None:
    """Make ``getter(ctx) -> list`` the answer to glGet*(``pname``).

    ``shape``: the result's array shape as PyOpenGL gives it (matrices are
    (4, 4)); by default a scalar for one value, else a flat array.
    ``normalized``: the state is a colour-like value (Mesa's TYPE_FLOATN /
    TYPE_DOUBLEN): glGetIntegerv scales it by 2^31 - 1 (``FLOAT_TO_INT``)
    instead of rounding it. ``unsigned``: the state is a GLuint (TYPE_UINT):
    glGetIntegerv gives ``MIN2(value, INT_MAX)`` (get.c).
    """
    _GETTERS[pname] = getter
    if shape is not None:
        _SHAPES[pname] = tuple(shape)
    if normalized:
        _NORMALIZED.add(pname)
    if unsigned:
        _UNSIGNED.add(pname)


def _limit(field: str):
    return lambda ctx: [getattr(ctx.limits, field)]


for _pname, _field in (
    (E.GL_MAX_TEXTURE_SIZE, "max_texture_size"),
    (E.GL_MAX_3D_TEXTURE_SIZE, "max_3d_texture_size"),
    (E.GL_MAX_CUBE_MAP_TEXTURE_SIZE, "max_cube_map_texture_size"),
    (E.GL_MAX_ARRAY_TEXTURE_LAYERS, "max_array_texture_layers"),
    (E.GL_MAX_RECTANGLE_TEXTURE_SIZE, "max_rectangle_texture_size"),
    (E.GL_MAX_TEXTURE_UNITS, "max_texture_units"),
    (E.GL_MAX_TEXTURE_COORDS, "max_texture_coords"),
    (E.GL_MAX_TEXTURE_IMAGE_UNITS, "max_texture_image_units"),
    (E.GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, "max_combined_texture_image_units"),
    (E.GL_MAX_TEXTURE_LOD_BIAS, "max_texture_lod_bias"),
    (E.GL_MAX_TEXTURE_MAX_ANISOTROPY, "max_texture_max_anisotropy"),
):
    register(_pname, _limit(_field))

register(E.GL_ACTIVE_TEXTURE, lambda ctx: [E.GL_TEXTURE0 + ctx.active_unit])


def _binding(target: int):
    def get(ctx):
        tex = ctx.units[ctx.active_unit].bound.get(target)
        return [tex.name if tex is not None else 0]

    return get


for _target, _pname in TARGET_BINDINGS.items():
    register(_pname, _binding(_target))


def _register_modules() -> None:
    """Queries answered by other modules (imported here to keep them independent)."""
    from . import pixelstore, samplers

    register(E.GL_SAMPLER_BINDING, samplers.get_sampler_binding)
    for pname in pixelstore.PIXEL_STORE_PNAMES:
        register(pname, lambda ctx, pname=pname: [pixelstore.get_pixel_store(ctx, pname)])


_register_modules()


def _lookup(ctx, pname: int, what: str) -> list:
    getter = _GETTERS.get(int(pname))
    if getter is None:
        raise invalid_enum(f"{what}(pname=0x{int(pname):04X})")
    return getter(ctx)


def _as_result(values: list, dtype, pname: int):
    array = np.array(values, dtype=dtype)
    shape = _SHAPES.get(int(pname))
    if shape is not None:
        return array.reshape(shape)
    return array[0] if array.size == 1 else array


def _wrap32(value: int) -> int:
    """The low 32 bits of ``value`` as a signed int (a C cast of a 64-bit integer to GLint)."""
    return (value + 2**31) % 2**32 - 2**31


def _to_int(value) -> int:
    """Mesa's ``IROUND`` for float state read as integers (get.c).

    ``(int) lroundf(f)``: the float32 value rounded half away from zero to a
    64-bit integer whose low 32 bits are kept; NaN, infinities and values
    beyond 2^63 give lroundf's 0x8000000000000000, so 0 (measured on Mesa:
    2.5 -> 3, -2.5 -> -3, 0.49999997 -> 0, 1e10 -> 1410065408, 2^31 -> -2^31).
    """
    if isinstance(value, float):
        f = float(np.float32(value))
        if not math.isfinite(f) or abs(f) >= 2.0**63:
            return 0
        r = math.floor(abs(f) + 0.5)  # exact: |f| + 0.5 is exact in double for a float32 f
        return _wrap32(int(r) if f >= 0 else -int(r))
    return int(value)


def _float_to_int(value) -> int:
    """Mesa's ``FLOAT_TO_INT(X)``, ``(GLint) (2147483647.0 * X)`` in double (macros.h).

    The conversion truncates; out of range or NaN it is x86's cvttsd2si
    "integer indefinite" value, -2^31 (measured: glColor4f(0.5, 2, -3, NaN)
    reads back as (1073741823, -2^31, -2^31, -2^31)).
    """
    t = 2147483647.0 * float(value)
    if not -2.0**31 <= t < 2.0**31:  # NaN compares false
        return -(2**31)
    return int(t)


@entry(default=E.GL_NO_ERROR, record=True)
def glGetError(ctx):
    """Return the recorded error and clear it."""
    code, ctx.error = ctx.error, E.GL_NO_ERROR
    return code


@entry(default=np.int32(0))
def glGetIntegerv(ctx, pname):
    """Return integer state (an int32 scalar, or an array for vectors)."""
    convert = _float_to_int if int(pname) in _NORMALIZED else _to_int
    if int(pname) in _UNSIGNED:
        convert = lambda v: min(int(v), 2**31 - 1)  # noqa: E731
    return _as_result([convert(v) for v in _lookup(ctx, pname, "glGetIntegerv")], np.int32, pname)


@entry(default=np.float32(0))
def glGetFloatv(ctx, pname):
    """Return state as float32."""
    return _as_result([float(v) for v in _lookup(ctx, pname, "glGetFloatv")], np.float32, pname)


@entry(default=np.float64(0))
def glGetDoublev(ctx, pname):
    """Return state as float64."""
    return _as_result([float(v) for v in _lookup(ctx, pname, "glGetDoublev")], np.float64, pname)


@entry(default=np.uint8(0))
def glGetBooleanv(ctx, pname):
    """Return state as GL booleans (uint8 0 or 1)."""
    return _as_result([1 if v else 0 for v in _lookup(ctx, pname, "glGetBooleanv")], np.uint8, pname)


_STRINGS = {
    E.GL_VENDOR: b"pygl_soft",
    E.GL_RENDERER: b"pygl_soft (numpy; llvmpipe profile)",
    E.GL_VERSION: b"4.5 (Compatibility Profile) pygl_soft 0.1.0",
    E.GL_SHADING_LANGUAGE_VERSION: b"4.50",
}


@entry(default=None)
def glGetString(ctx, name):
    """Return a GL string as bytes, as PyOpenGL does."""
    if int(name) not in _STRINGS:
        raise invalid_enum(f"glGetString(name=0x{int(name):04X})")
    return _STRINGS[int(name)]
