"""glSecondaryColor3* and its query; the colour sum (GL_COLOR_SUM) is applied in the draw.

* glSecondaryColor3{b,s,i,f,d,ub,us,ui}[v] set the current secondary
  colour's rgb with glColor's conversions (``main/macros.h``, as
  :mod:`.immediate_calls` does them); its alpha stays 1 (``ATTR3F``).
  Between glBegin and glEnd each vertex takes the value current at its
  glVertex.
* With GL_COLOR_SUM enabled (and no lighting) Mesa's fragment program adds
  the interpolated secondary rgb to the textured colour, unclamped, before
  fog (``emit_instructions``, ``main/ff_fragment_shader.cpp``); at the
  vertex both colours are clamped to [0, 1] (GL_CLAMP_VERTEX_COLOR).
"""
from __future__ import annotations

import numpy as np

from . import enums as E
from .entry import entry
from .immediate_calls import _color_float, _scalar
from ..pipeline.fragstate import fragment_state

F32 = np.float32

__all__: list = []


def _set_secondary(ctx, values, t):
    rgb = tuple(float(_color_float(v, t)) for v in values[:3])
    fs = fragment_state(ctx)
    imm = ctx.ff.immediate
    value = rgb + (1.0,)
    if imm.mode is not None:
        events = fs.vertex_events["secondary"]
        if not events or events[0][2] is not imm.positions:  # glBegin makes a new list
            events.clear()
            fs.begin_values["secondary"] = fs.secondary
        events.append((len(imm.positions), value, imm.positions))
    else:
        fs.vertex_events["secondary"].clear()  # values of a primitive that drew nothing
    fs.secondary = value


def _make(name, t, vector):
    if vector:
        def impl(ctx, v):
            vals = list(np.asarray(v).reshape(-1)[:3])
            if len(vals) < 3:
                raise ValueError(f"{name}: needs 3 values, got {len(vals)}")
            _set_secondary(ctx, [_scalar(x, t) for x in vals], t)
    else:
        def impl(ctx, red, green, blue):
            _set_secondary(ctx, [_scalar(x, t) for x in (red, green, blue)], t)
    impl.__name__ = impl.__qualname__ = name
    impl.__doc__ = f"``{name}``: the current secondary colour (glColor's conversion)."
    return entry()(impl)


for _t in ("b", "d", "f", "i", "s", "ub", "ui", "us"):
    for _vec in (False, True):
        _name = f"glSecondaryColor3{_t}{'v' if _vec else ''}"
        globals()[_name] = _make(_name, _t, _vec)
        __all__.append(_name)
del _t, _vec, _name


def _register_queries():
    from . import queries

    # PyOpenGL's glget size table has no entry for it (its glGet* gives the first value only);
    # pygl_soft returns all four
    queries.register(E.GL_CURRENT_SECONDARY_COLOR, lambda ctx: [float(v) for v in fragment_state(ctx).secondary],
                     normalized=True)


_register_queries()
