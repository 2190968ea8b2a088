"""glFog, glFogCoord, glHint; their glGet queries.

Validation as ``src/mesa/main/fog.c`` and ``hint.c`` (Mesa 22.3):

* glFogfv: GL_FOG_MODE LINEAR / EXP / EXP2 (else GL_INVALID_ENUM);
  GL_FOG_DENSITY < 0 is GL_INVALID_VALUE; START, END, INDEX any value;
  GL_FOG_COLOR stored as given and clamped to [0, 1] (the clamped one is
  used and read back); GL_FOG_COORD_SRC FOG_COORD or FRAGMENT_DEPTH;
  GL_FOG_DISTANCE_MODE_NV EYE_RADIAL_NV, EYE_PLANE, EYE_PLANE_ABSOLUTE_NV;
  any other pname GL_INVALID_ENUM. glFogf/glFogi pass ``[param, 0, 0, 0]``;
  glFogiv converts the colour with INT_TO_FLOAT, the rest with a cast.
  Enumerated values are read as ``(GLenum)(GLint) param``.
* glHint: the mode is checked first (FASTEST, NICEST, DONT_CARE, else
  GL_INVALID_ENUM), then the target (PERSPECTIVE_CORRECTION, POINT_SMOOTH,
  LINE_SMOOTH, POLYGON_SMOOTH, FOG, GENERATE_MIPMAP, TEXTURE_COMPRESSION,
  FRAGMENT_SHADER_DERIVATIVE). Hints are stored only.
* glFogCoord{f,d}{,v} set the current fog coordinate; between glBegin and
  glEnd each vertex takes the value current at its glVertex.
"""
from __future__ import annotations

import numpy as np

from . import enums as E
from .entry import entry
from .errors import invalid_enum, invalid_value
from ..pipeline.fragstate import fragment_state

F32 = np.float32

__all__ = ["glFogf", "glFogi", "glFogfv", "glFogiv", "glFogCoordf", "glFogCoordd", "glFogCoordfv",
           "glFogCoorddv", "glHint"]

GL_FOG_DISTANCE_MODE_NV, GL_EYE_RADIAL_NV, GL_EYE_PLANE_ABSOLUTE_NV = 0x855A, 0x855B, 0x855C
GL_FRAGMENT_SHADER_DERIVATIVE_HINT = 0x8B8B
GL_CURRENT_FOG_COORD = 0x8453

_HINT_TARGETS = (E.GL_PERSPECTIVE_CORRECTION_HINT, E.GL_POINT_SMOOTH_HINT, E.GL_LINE_SMOOTH_HINT,
                 E.GL_POLYGON_SMOOTH_HINT, E.GL_FOG_HINT, E.GL_GENERATE_MIPMAP_HINT, E.GL_TEXTURE_COMPRESSION_HINT,
                 GL_FRAGMENT_SHADER_DERIVATIVE_HINT)
_HINT_MODES = (E.GL_FASTEST, E.GL_NICEST, E.GL_DONT_CARE)


def _enum(v) -> int:
    f = float(F32(v))
    if f != f or abs(f) >= 2.0 ** 31:
        return -2 ** 31
    return int(f)


def _fog(ctx, pname, p):
    fog = fragment_state(ctx).fog
    pname = int(pname)
    if pname == E.GL_FOG_MODE:
        m = _enum(p[0])
        if m not in (E.GL_LINEAR, E.GL_EXP, E.GL_EXP2):
            raise invalid_enum("glFog")
        fog.mode = m
    elif pname == E.GL_FOG_DENSITY:
        if F32(p[0]) < 0:
            raise invalid_value("glFog")
        fog.density = float(F32(p[0]))
    elif pname == E.GL_FOG_START:
        fog.start = float(F32(p[0]))
    elif pname == E.GL_FOG_END:
        fog.end = float(F32(p[0]))
    elif pname == E.GL_FOG_INDEX:
        fog.index = float(F32(p[0]))
    elif pname == E.GL_FOG_COLOR:
        c = [F32(v) for v in p[:4]]
        fog.color_unclamped = tuple(float(v) for v in c)
        fog.color = tuple(float(min(max(v, F32(0)), F32(1))) for v in c)
    elif pname == E.GL_FOG_COORD_SRC:
        s = _enum(p[0])
        if s not in (E.GL_FOG_COORD, E.GL_FRAGMENT_DEPTH):
            raise invalid_enum("glFog")
        fog.coord_src = s
    elif pname == GL_FOG_DISTANCE_MODE_NV:
        s = _enum(p[0])
        if s not in (GL_EYE_RADIAL_NV, E.GL_EYE_PLANE, GL_EYE_PLANE_ABSOLUTE_NV):
            raise invalid_enum("glFog")
        fog.distance_mode = s
    else:
        raise invalid_enum("glFog")


def _values(params, n=4):
    v = [float(x) for x in np.asarray(params, dtype=np.float64).reshape(-1)]
    if not v:
        raise ValueError("glFog: needs at least one value")
    return (v + [0.0] * n)[:n]


@entry()
def glFogf(ctx, pname, param):
    """Set a fog parameter (``[param, 0, 0, 0]``)."""
    _fog(ctx, pname, [float(param), 0.0, 0.0, 0.0])


@entry()
def glFogi(ctx, pname, param):
    """Set a fog parameter from an integer (cast to float)."""
    _fog(ctx, pname, [float(F32(int(param))), 0.0, 0.0, 0.0])


@entry()
def glFogfv(ctx, pname, params):
    """Set a fog parameter from floats (four for GL_FOG_COLOR)."""
    if int(pname) == E.GL_FOG_COLOR and np.asarray(params).size < 4:
        raise ValueError("glFogfv(GL_FOG_COLOR) needs 4 values")
    _fog(ctx, pname, _values(params))


@entry()
def glFogiv(ctx, pname, params):
    """Set a fog parameter from integers (the colour through INT_TO_FLOAT)."""
    vals = [int(v) for v in np.asarray(params).reshape(-1)]
    if int(pname) == E.GL_FOG_COLOR:
        if len(vals) < 4:
            raise ValueError("glFogiv(GL_FOG_COLOR) needs 4 values")
        # INT_TO_FLOAT: (2i + 1) / (2^32 - 1), in float as macros.h computes it
        p = [float(F32(float(F32(F32(2.0) * F32(v)) + F32(1.0))) * (1.0 / 4294967294.0)) for v in vals[:4]]
    else:
        p = [float(F32(vals[0])), 0.0, 0.0, 0.0]
    _fog(ctx, pname, p)


def _fog_coord(ctx, value):
    fs = fragment_state(ctx)
    value = float(F32(value))
    imm = ctx.ff.immediate
    if imm.mode is not None:
        # remembered per vertex: the draw gives each vertex the value current at its glVertex
        events = fs.vertex_events["fog"]
        if not events or events[0][2] is not imm.positions:  # glBegin makes a new list
            events.clear()
            fs.begin_values["fog"] = fs.fog.coord
        events.append((len(imm.positions), value, imm.positions))
    else:
        fs.vertex_events["fog"].clear()  # values of a primitive that drew nothing
    fs.fog.coord = value


@entry()
def glFogCoordf(ctx, coord):
    """Set the current fog coordinate."""
    _fog_coord(ctx, coord)


@entry()
def glFogCoordd(ctx, coord):
    """Set the current fog coordinate (converted to float)."""
    _fog_coord(ctx, coord)


@entry()
def glFogCoordfv(ctx, coord):
    """Set the current fog coordinate from an array's first value."""
    _fog_coord(ctx, np.asarray(coord, np.float64).reshape(-1)[0])


@entry()
def glFogCoorddv(ctx, coord):
    """Set the current fog coordinate from an array's first value."""
    _fog_coord(ctx, np.asarray(coord, np.float64).reshape(-1)[0])


@entry()
def glHint(ctx, target, mode):
    """Record a hint (the mode is validated before the target, as hint.c does)."""
    target, mode = int(target), int(mode)
    if mode not in _HINT_MODES:
        raise invalid_enum("glHint(mode)")
    if target not in _HINT_TARGETS:
        raise invalid_enum("glHint(target)")
    hints = fragment_state(ctx).hints
    hints[target] = mode
    if target == E.GL_FOG_HINT:
        fragment_state(ctx).fog.hint = mode


def vertex_values(ctx, kind: str, n: int, current) -> np.ndarray:
    """Per-vertex values of ``kind`` ("fog") for the ``n`` vertices of the primitive just ended."""
    fs = fragment_state(ctx)
    events = fs.vertex_events[kind]
    if not events:
        return np.array([current] * n, F32)
    out = np.empty((n,) + np.shape(current), F32)
    out[:] = fs.begin_values.get(kind, current)
    for index, value, _ in events:
        out[index:] = value
    events.clear()
    return out


def _register_queries():
    from . import queries

    reg = queries.register
    fog = lambda ctx: fragment_state(ctx).fog  # noqa: E731
    reg(E.GL_FOG_MODE, lambda ctx: [fog(ctx).mode])
    reg(E.GL_FOG_DENSITY, lambda ctx: [fog(ctx).density])
    reg(E.GL_FOG_START, lambda ctx: [fog(ctx).start])
    reg(E.GL_FOG_END, lambda ctx: [fog(ctx).end])
    reg(E.GL_FOG_INDEX, lambda ctx: [fog(ctx).index])
    reg(E.GL_FOG_COLOR, lambda ctx: list(fog(ctx).color), normalized=True)
    reg(E.GL_FOG_COORD_SRC, lambda ctx: [fog(ctx).coord_src])
    reg(GL_FOG_DISTANCE_MODE_NV, lambda ctx: [fog(ctx).distance_mode])
    reg(GL_CURRENT_FOG_COORD, lambda ctx: [fog(ctx).coord])
    for t in _HINT_TARGETS:
        reg(t, lambda ctx, t=t: [fragment_state(ctx).hints.get(t, E.GL_DONT_CARE)])


_register_queries()
