"""glTexGen{i,f,d}[v] and glGetTexGen{iv,fv,dv} (``main/texgen.c``, Mesa 22.3).

Validation order (``texgenfv`` / ``get_texgen``), measured on llvmpipe:

* active unit >= GL_MAX_TEXTURE_COORDS (8): GL_INVALID_OPERATION (set and get);
* coord not GL_S/T/R/Q: GL_INVALID_ENUM;
* GL_TEXTURE_GEN_MODE: the value is ``(GLenum)(GLint) param[0]`` (a float is
  truncated: 9218.7 sets GL_SPHERE_MAP); setting the current mode is a no-op;
  SPHERE_MAP on R or Q, REFLECTION_MAP / NORMAL_MAP on Q and unknown modes
  are GL_INVALID_ENUM;
* GL_OBJECT_PLANE / GL_EYE_PLANE: four floats; the scalar forms pass
  ``(param, 0, 0, 0)`` and Mesa does not reject a plane there (measured:
  ``glTexGenf(GL_S, GL_OBJECT_PLANE, 5)`` sets (5, 0, 0, 0), no error);
  the eye plane is stored transformed by the modelview's inverse
  (:func:`pygl_soft.pipeline.texgen.eye_plane`);
* any other pname: GL_INVALID_ENUM.

glGetTexGeniv returns plane components truncated toward zero (``(GLint)``;
measured (1.7, -2.5, 3.5, -0.4) -> (1, -2, 3, 0)), the mode as the enum.
"""
from __future__ import annotations

import numpy as np

from . import enums as E
from .entry import entry
from .errors import invalid_enum, invalid_operation

F32 = np.float32

__all__ = ["glTexGeni", "glTexGenf", "glTexGend", "glTexGeniv", "glTexGenfv", "glTexGendv",
           "glGetTexGeniv", "glGetTexGenfv", "glGetTexGendv"]

_COORD_INDEX = {E.GL_S: 0, E.GL_T: 1, E.GL_R: 2, E.GL_Q: 3}


def _unit_and_index(ctx, coord, caller):
    from ..pipeline.state import MAX_TEXTURE_COORDS
    from ..pipeline.texgen import texgen_units

    if ctx.active_unit >= MAX_TEXTURE_COORDS:
        raise invalid_operation(f"{caller}(unit={ctx.active_unit})")
    index = _COORD_INDEX.get(int(coord))
    if index is None:
        raise invalid_enum(f"{caller}(coord)")
    return texgen_units(ctx)[ctx.active_unit], index


def _texgen(ctx, coord, pname, p, caller):
    """``texgenfv``: ``p`` holds four float32 values."""
    from ..pipeline.texgen import MODES, eye_plane

    unit, index = _unit_and_index(ctx, coord, caller)
    pname = int(pname)
    if pname == E.GL_TEXTURE_GEN_MODE:
        with np.errstate(all="ignore"):
            v = float(p[0])
        mode = int(v) & 0xFFFFFFFF if np.isfinite(v) else 0
        if unit.modes[index] == mode:
            return
        if index not in MODES.get(mode, ()):
            raise invalid_enum(f"{caller}(param)")
        unit.modes[index] = mode
    elif pname == E.GL_OBJECT_PLANE:
        unit.object_planes[index] = p
    elif pname == E.GL_EYE_PLANE:
        unit.eye_planes[index] = eye_plane(ctx, p)
    else:
        raise invalid_enum(f"{caller}(pname)")


def _four(params, n=4):
    v = np.asarray(params).reshape(-1)
    if v.size < n:
        raise ValueError(f"glTexGen*v: needs {n} values, got {v.size}")
    return v


@entry()
def glTexGenf(ctx, coord, pname, param):
    """``glTexGenf``: ``(param, 0, 0, 0)``."""
    _texgen(ctx, coord, pname, np.array([param, 0, 0, 0], F32), "glTexGenf")


@entry()
def glTexGend(ctx, coord, pname, param):
    """``glTexGend``: ``((float) param, 0, 0, 0)``."""
    with np.errstate(all="ignore"):
        p = np.array([F32(float(param)), 0, 0, 0], F32)
    _texgen(ctx, coord, pname, p, "glTexGend")


@entry()
def glTexGeni(ctx, coord, pname, param):
    """``glTexGeni``: ``((float) param, 0, 0, 0)`` (through glTexGeniv)."""
    _texgen(ctx, coord, pname, np.array([F32(int(param)), 0, 0, 0], F32), "glTexGeniv")


def _vector(ctx, coord, pname, params, caller, cast):
    n = 1 if int(pname) == E.GL_TEXTURE_GEN_MODE else 4
    v = _four(params, n)
    p = np.zeros(4, F32)
    with np.errstate(all="ignore"):  # C casts: a double past the float range becomes +-Inf
        for i in range(n):
            p[i] = cast(v[i])
    _texgen(ctx, coord, pname, p, caller)


@entry()
def glTexGenfv(ctx, coord, pname, params):
    """``glTexGenfv``: one value for the mode, four for a plane."""
    _vector(ctx, coord, pname, params, "glTexGenfv", lambda x: F32(x))


@entry()
def glTexGendv(ctx, coord, pname, params):
    """``glTexGendv``: the doubles cast to float."""
    _vector(ctx, coord, pname, params, "glTexGendv", lambda x: F32(float(x)))


@entry()
def glTexGeniv(ctx, coord, pname, params):
    """``glTexGeniv``: the integers cast to float."""
    _vector(ctx, coord, pname, params, "glTexGeniv", lambda x: F32(int(x)))


def _get(ctx, coord, pname, caller):
    unit, index = _unit_and_index(ctx, coord, caller)
    pname = int(pname)
    if pname == E.GL_TEXTURE_GEN_MODE:
        return unit.modes[index], None
    if pname == E.GL_OBJECT_PLANE:
        return None, unit.object_planes[index].copy()
    if pname == E.GL_EYE_PLANE:
        return None, unit.eye_planes[index].copy()
    raise invalid_enum(f"{caller}(pname)")


@entry(default=None)
def glGetTexGeniv(ctx, coord, pname):
    """The mode (int32 scalar) or a plane truncated to int32 (4,)."""
    mode, plane = _get(ctx, coord, pname, "glGetTexGeniv")
    if plane is None:
        return np.int32(mode)
    with np.errstate(invalid="ignore"):
        return np.trunc(plane.astype(np.float64)).astype(np.int32)


@entry(default=None)
def glGetTexGenfv(ctx, coord, pname):
    """The mode as a float32 scalar, or a plane (4,) float32."""
    mode, plane = _get(ctx, coord, pname, "glGetTexGenfv")
    return F32(mode) if plane is None else plane


@entry(default=None)
def glGetTexGendv(ctx, coord, pname):
    """The mode as a float64 scalar, or a plane (4,) float64."""
    mode, plane = _get(ctx, coord, pname, "glGetTexGendv")
    return np.float64(mode) if plane is None else plane.astype(np.float64)
