"""Which state calls change nothing, so that Mesa keeps the primitives glEnd held back.

Mesa's state setters compare the new value with the current one and
return before ``FLUSH_VERTICES`` when they are equal (``bind_texture_object``
when the object is already bound, ``_mesa_DepthFunc`` for the same
function, ...). The vbo exec buffer then still holds the previous
glBegin/glEnd primitive, and the next one of the same mode joins it into
one draw (which matters: one vertex outside the view volume sends the
whole draw down the clipping path).

:func:`is_redundant` answers for the setters measured on Mesa 22.3 (each
called with its current value between two glBegin/glEnd primitives keeps
them one draw: tests/test_scenes_named.py): glBindTexture, glTexEnv*,
glTexParameter*, glFog[if], glBlendFunc, glDepthFunc, glActiveTexture,
glHint, glShadeModel, glDepthMask, glPolygonOffset, glColorMask,
glClearColor, glAlphaFunc, glCullFace, glFrontFace, glPixelStorei. Any
other call, or one whose arguments are not valid, counts as a change.
"""
from __future__ import annotations

import numpy as np

from . import enums as E

F32 = np.float32


def _f32(values) -> list:
    return [float(F32(v)) for v in np.asarray(values, dtype=np.float64).reshape(-1)]


def _bind_texture(ctx, target, texture):
    tex = ctx.units[ctx.active_unit].bound.get(int(target))
    return (tex.name if tex is not None else 0) == int(texture)


def _texenv(ctx, target, pname, param):
    from .state_calls import _get_texenv

    return _f32(_get_texenv(ctx, target, pname)) == _f32(param)


def _texparameter(ctx, target, pname, param):
    from .texparam import get_tex_parameter, texture_for_target

    tex = texture_for_target(ctx, target, "redundancy check")
    return _f32(get_tex_parameter(ctx, tex, int(pname), "f", "redundancy check")) == _f32(param)


def _query(pname_of, value_of):
    """A setter whose state a glGet pname reads back: redundant when the values are equal (as float32)."""
    def check(ctx, *args):
        from .queries import _GETTERS

        getter = _GETTERS.get(int(pname_of(args)))
        return getter is not None and _f32(getter(ctx)) == _f32(value_of(args))

    return check


def _fog(ctx, pname, param):
    return _query(lambda a: a[0], lambda a: a[1])(ctx, pname, param)


def _blend_func(ctx, sfactor, dfactor):
    from ..pipeline.fragstate import fragment_state

    b = fragment_state(ctx).blend
    return (b.src_rgb, b.dst_rgb, b.src_a, b.dst_a) == (int(sfactor), int(dfactor), int(sfactor), int(dfactor))


def _alpha_func(ctx, func, ref):
    from ..pipeline.fragstate import fragment_state

    b = fragment_state(ctx).blend
    return b.alpha_func == int(func) and _f32([b.alpha_ref]) == _f32([min(max(float(ref), 0.0), 1.0)])


def _color_mask(ctx, *mask):
    from ..pipeline.fragstate import fragment_state

    return fragment_state(ctx).blend.color_mask == tuple(bool(v) for v in mask)


def _clear_color(ctx, *rgba):
    return tuple(getattr(ctx, "clear_color", (0.0,) * 4)) == tuple(_f32(rgba))


def _hint(ctx, target, mode):
    from ..pipeline.fragstate import fragment_state

    return fragment_state(ctx).hints.get(int(target), E.GL_DONT_CARE) == int(mode)


def _geom(field: str):
    def check(ctx, mode):
        from ..pipeline.geomstate import stored_geom_state as geom_state

        return getattr(geom_state(ctx), field) == int(mode)

    return check


def _polygon_offset(ctx, factor, units):
    from ..pipeline.geomstate import stored_geom_state as geom_state

    g = geom_state(ctx)
    return (g.offset_factor, g.offset_units) == tuple(_f32([factor, units]))


_CHECKS = {
    "glBindTexture": _bind_texture,
    "glTexEnvi": _texenv, "glTexEnvf": _texenv, "glTexEnviv": _texenv, "glTexEnvfv": _texenv,
    "glTexParameteri": _texparameter, "glTexParameterf": _texparameter,
    "glTexParameteriv": _texparameter, "glTexParameterfv": _texparameter,
    "glFogi": _fog, "glFogf": _fog,
    "glBlendFunc": _blend_func,
    "glAlphaFunc": _alpha_func,
    "glColorMask": _color_mask,
    "glClearColor": _clear_color,
    "glHint": _hint,
    "glCullFace": _geom("cull_face"),
    "glFrontFace": _geom("front_face"),
    "glPolygonOffset": _polygon_offset,
    "glDepthFunc": lambda ctx, func: ctx.ff.depth_func == int(func),
    "glShadeModel": lambda ctx, mode: ctx.ff.shade_model == int(mode),
    "glDepthMask": lambda ctx, flag: ctx.ff.depth_mask == bool(flag),
    "glActiveTexture": lambda ctx, texture: ctx.active_unit == int(texture) - E.GL_TEXTURE0,
    "glPixelStorei": _query(lambda a: a[0], lambda a: [a[1]]),
}


def is_redundant(ctx, name: str, args) -> bool:
    """Whether the call ``name(*args)`` would leave the state as it is (see the module docstring)."""
    check = _CHECKS.get(name)
    if check is None:
        return False
    try:
        return bool(check(ctx, *args))
    except Exception:  # invalid arguments: the call will record its error; count it as a change
        return False
