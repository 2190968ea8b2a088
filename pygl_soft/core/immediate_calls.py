"""Immediate mode: glBegin/glEnd, glVertex, glTexCoord, glMultiTexCoord, glColor, glNormal in all variants.

Conversions follow Mesa's vbo module (``src/mesa/vbo/vbo_attrib_tmp.h``)
and ``main/macros.h``, in float32 as the C code computes them:

* glColor*ub: ``u / 255.0f`` (a table of correctly rounded quotients);
  *b: ``(2.0f*b + 1.0f) * (1.0f/255.0f)``; *s: the same with 65535;
  *us: ``(float)u * (1.0f/65535.0f)``; *ui: ``(float)(u * (1.0 / 4294967295.0))``
  in double; *i: ``(float)((2.0f*i + 1.0f) * (1.0 / 4294967294.0))``
  (``2.0f*i`` in float, the rest in double); *d: cast to float. Three-
  component colours get alpha 1.
* glTexCoord / glVertex of integer types are plain casts; missing
  components are (0, 0, 1) for (t, r, q) and (0, 1) for (z, w).

Between glBegin and glEnd only the calls in Mesa's ``BeginEnd`` dispatch
table run; every other entry point records GL_INVALID_OPERATION and does
nothing (``generic_nop``; measured: glGetError there returns 0 and sets the
error, glLoadIdentity and a nested glBegin set it). :func:`guard` wraps the
other modules' entry points for that (pygl_soft/GL.py applies it).
"""
from __future__ import annotations

import ctypes
import functools

import numpy as np

from . import enums as E
from .entry import current_context, entry, _snapshot
from .errors import invalid_enum, invalid_operation
from ..pipeline.normals import current_normal

F32 = np.float32

__all__ = ["glBegin", "glEnd"]

# --------------------------------------------------------------------------
# The vbo exec buffer (src/mesa/vbo/vbo_exec_api.c, vbo_exec.c, Mesa 22.3)
#
# * The vertex format is the set of attributes given (glColor, glTexCoord, ...,
#   glVertex) since the last reset, inside glBegin/glEnd or outside; an
#   attribute that is new or grows (``vbo_exec_wrap_upgrade_vertex``) first
#   draws what the buffer holds.
# * glBegin resets the format when it holds attributes but no position (the
#   "isolate attributes outside begin/end" heuristic of ``vbo_exec_Begin``):
#   a colour given only before glBegin is then not carried by the vertices,
#   and the fragment shader reads it as a constant (pipeline/draw.py).
# * glEnd keeps the primitive in the buffer; ``try_vbo_merge`` joins it to the
#   previous one when both have the same mode among POINTS, LINES, TRIANGLES,
#   QUADS and the previous one is whole (3-vertex strips and fans count as
#   TRIANGLES, 2-vertex line strips as LINES: ``vbo_try_prim_conversion``).
# * Every state-changing command flushes first (FLUSH_VERTICES): the buffer is
#   drawn and the format reset. Here :func:`guard` flushes before every entry
#   point outside glBegin/glEnd except those in ``_NO_FLUSH``.


def _upgrade(ctx, key, size):
    """An attribute given: a new or larger one draws the buffer first (``vbo_exec_wrap_upgrade_vertex``)."""
    imm = ctx.ff.immediate
    fmt = _fmt(imm)
    if fmt.get(key, 0) < size:
        if getattr(imm, "pending", None) is not None:
            _render_pending(ctx)
        fmt[key] = size


def _fmt(imm) -> dict:
    fmt = getattr(imm, "fmt", None)
    if fmt is None:
        fmt = imm.fmt = {}
    return fmt


def _render_pending(ctx):
    from ..pipeline.draw import render

    imm = ctx.ff.immediate
    d, imm.pending = imm.pending, None
    render(ctx, d)


def note_attribute(ctx, key, size: int) -> None:
    """Record that an attribute was given (``"color"``, ``("tc", unit)``, ``"normal"``), as glColor etc. do.

    For entry points elsewhere that set the current values themselves
    (glArrayElement): the vertex format then carries the attribute.
    """
    _upgrade(ctx, key, int(size))


def note_material(ctx, attribs) -> None:
    """glMaterial of the MAT_ATTRIB indices ``attribs``: vertex attributes of Mesa's vbo (``MAT_ATTR``).

    A new attribute draws what the buffer holds first (as for glColor); a
    glMaterial between glBegin and glEnd makes the primitive's materials
    per-vertex values (``materials`` of :func:`pygl_soft.pipeline.draw.prepare`).
    """
    for a in attribs:
        _upgrade(ctx, f"mat{int(a)}", 4)


def flush_vertices(ctx) -> None:
    """``FLUSH_VERTICES``: draw the primitives glEnd held back and reset the vertex format.

    Does nothing when nothing is held (Mesa's ``NeedFlush`` has no
    FLUSH_STORED_VERTICES then, and the format stays).
    """
    imm = ctx.ff.immediate
    if getattr(imm, "pending", None) is None or imm.mode is not None:
        return
    _render_pending(ctx)
    imm.fmt = {}


#: entry points that do not flush the vertex buffer (measured: glGetError between two
#: glBegin/glEnd quads keeps them one draw)
_NO_FLUSH = {"glGetError"}


def _keeps_batch(ctx, name, args) -> bool:
    """Whether the call leaves the held primitives alone: no flush, or a redundant state change.

    Mesa returns before FLUSH_VERTICES when a call changes nothing:
    ``_mesa_MatrixMode`` for the current mode (not GL_TEXTURE; measured: a
    redundant glMatrixMode between two quads keeps them one draw),
    ``_mesa_set_enable`` for a capability already in that state.
    """
    if name in _NO_FLUSH:
        return True
    from .redundant import is_redundant

    if is_redundant(ctx, name, args):  # the other setters' early returns (core/redundant.py)
        return True
    try:
        if name == "glMatrixMode":
            mode = int(args[0])
            return mode != E.GL_TEXTURE and mode == ctx.ff.matrices.mode
        if name in ("glEnable", "glDisable") and len(args) == 1:
            from . import state_calls as S

            cap, on = int(args[0]), name == "glEnable"
            if cap in S.TEXTURE_TARGET_CAPS:
                return (cap in ctx.ff.texture_enables.get(ctx.active_unit, ())) == on
            if cap in S.DEFAULT_ON:
                return (cap not in ctx.ff.disabled_defaults) == on
            if cap in S.OTHER_CAPS and not (0x0C60 <= cap <= 0x0C63):  # texgen: pipeline/texgen.py
                return (cap in ctx.ff.enables) == on
    except (TypeError, ValueError):
        return False
    return False

#: the primitive modes glBegin accepts (GL_POINTS .. GL_POLYGON); others are INVALID_ENUM
_PRIM_MODES = set(range(0, 10))

_CTYPES = {"b": ctypes.c_byte, "ub": ctypes.c_ubyte, "s": ctypes.c_short, "us": ctypes.c_ushort,
           "i": ctypes.c_int, "ui": ctypes.c_uint}


def _scalar(v, t):
    """One argument as the C prototype receives it (ctypes wrap-around for integers)."""
    if t == "f":
        return F32(ctypes.c_float(float(v)).value)
    if t == "d":
        return float(v)
    return _CTYPES[t](int(v)).value


def _to_float(v, t) -> np.float32:
    """A non-normalised conversion (vertices, texture coordinates): ``(GLfloat) v``."""
    return F32(v)


_F255 = F32(1.0) / F32(255.0)
_F65535 = F32(1.0) / F32(65535.0)


def _color_float(v, t) -> np.float32:
    """The normalised colour conversions of ``main/macros.h``."""
    if t in ("f", "d"):
        return F32(v)
    if t == "ub":
        return F32(F32(v) / F32(255.0))
    if t == "b":
        return F32(F32(F32(F32(2.0) * F32(v)) + F32(1.0)) * _F255)
    if t == "s":
        return F32(F32(F32(F32(2.0) * F32(v)) + F32(1.0)) * _F65535)
    if t == "us":
        return F32(F32(v) * _F65535)
    if t == "ui":
        return F32(float(v) * (1.0 / 4294967295.0))
    if t == "i":
        return F32(float(F32(F32(F32(2.0) * F32(v)) + F32(1.0))) * (1.0 / 4294967294.0))
    raise AssertionError(t)


def _pad(values, defaults):
    out = list(defaults)
    out[:len(values)] = values
    return np.array(out, F32)


def _set_texcoord(ctx, unit, values):
    from .attrib_calls import vbo_attr

    _upgrade(ctx, ("tc", unit), len(values))
    vbo_attr(ctx)  # the vbo's value (copied into the context at a flush: core/vbo_exec.py)
    ctx.ff.texcoord[unit] = _pad(values, (0, 0, 0, 1))


def _vertex(ctx, values):
    imm = ctx.ff.immediate
    if imm.mode is None:
        return  # a vertex outside glBegin/glEnd is ignored
    _upgrade(ctx, "pos", len(values))
    imm.positions.append(_pad(values, (0, 0, 0, 1)))
    imm.colors.append(ctx.ff.color.copy())
    imm.texcoords.append(ctx.ff.texcoord.copy())
    imm.normals = getattr(imm, "normals", [])
    imm.normals.append(current_normal(ctx).copy())
    light = getattr(ctx.ff, "light", None)
    if light is not None:  # glMaterial between glBegin and glEnd: per-vertex materials (pipeline/lighting.py)
        imm.materials = getattr(imm, "materials", [])
        imm.materials.append(light.material.copy())


def _make(name, n_args, t, vector, action, leading=0):
    """Build the entry point ``name`` taking ``n_args`` values of C type ``t``."""
    if vector:
        def impl(ctx, *args):
            head = args[:leading]
            v = list(np.asarray(args[leading]).reshape(-1)[:n_args])
            if len(v) < n_args:
                raise ValueError(f"{name}: needs {n_args} values, got {len(v)}")
            action(ctx, *head, [_scalar(x, t) for x in v])
    else:
        def impl(ctx, *args):
            if len(args) != leading + n_args:
                raise TypeError(f"{name} takes {leading + n_args} arguments ({len(args)} given)")
            action(ctx, *args[:leading], [_scalar(x, t) for x in args[leading:]])
    impl.__name__ = impl.__qualname__ = name
    impl.__doc__ = f"``{name}`` (see the module docstring for the conversion)."
    return entry()(impl)


def _define(name, fn):
    globals()[name] = fn
    __all__.append(name)


def _build():
    for n in (2, 3, 4):
        for t in ("d", "f", "i", "s"):
            for vec in (False, True):
                name = f"glVertex{n}{t}{'v' if vec else ''}"
                _define(name, _make(name, n, t, vec,
                                    lambda ctx, vals, t=t: _vertex(ctx, [_to_float(v, t) for v in vals])))
    for n in (1, 2, 3, 4):
        for t in ("d", "f", "i", "s"):
            for vec in (False, True):
                name = f"glTexCoord{n}{t}{'v' if vec else ''}"
                _define(name, _make(name, n, t, vec, lambda ctx, vals, t=t: _set_texcoord(
                    ctx, 0, [_to_float(v, t) for v in vals])))
                name = f"glMultiTexCoord{n}{t}{'v' if vec else ''}"
                _define(name, _make(name, n, t, vec, lambda ctx, target, vals, t=t: _multi_texcoord(
                    ctx, target, [_to_float(v, t) for v in vals]), leading=1))
    for n in (3, 4):
        for t in ("b", "d", "f", "i", "s", "ub", "ui", "us"):
            for vec in (False, True):
                name = f"glColor{n}{t}{'v' if vec else ''}"
                _define(name, _make(name, n, t, vec, lambda ctx, vals, t=t: _set_color(ctx, vals, t)))
    for t in ("b", "d", "f", "i", "s"):
        for vec in (False, True):
            name = f"glNormal3{t}{'v' if vec else ''}"
            _define(name, _make(name, 3, t, vec, lambda ctx, vals, t=t: _set_normal(ctx, vals, t)))


def _multi_texcoord(ctx, target, values):
    # vbo_attrib_tmp.h: attr = VBO_ATTRIB_TEX0 + (target & 0x7); no error for a bad target
    unit = (int(target) - E.GL_TEXTURE0) & 0x7
    _set_texcoord(ctx, unit, values)


def _set_color(ctx, values, t):
    vals = [_color_float(v, t) for v in values]
    _upgrade(ctx, "color", len(vals))
    # the vbo's colour: with GL_COLOR_MATERIAL on, the material takes it when the vbo copies it into the
    # context (core/vbo_exec.py: at the next flush, with the glColorMaterial mode of then)
    from .attrib_calls import vbo_attr

    vbo_attr(ctx)
    ctx.ff.color = _pad(vals, (0, 0, 0, 1))


def _set_normal(ctx, values, t):
    # vbo_attrib_tmp.h: glNormal3b/s/i use the signed normalised conversions of the colours
    # (BYTE_TO_FLOAT etc.; measured bit for bit: 5 -> 11/255, 32767 -> 1, -2147483648 -> -1)
    _upgrade(ctx, "normal", 3)
    from .attrib_calls import vbo_attr

    vbo_attr(ctx)
    with np.errstate(all="ignore"):  # glNormal3d: a double past the float range becomes +-Inf
        ctx.ff.normal = np.array([_color_float(v, t) for v in values], F32)


_build()


@entry()
def glBegin(ctx, mode):
    """Start a primitive (GL_TRIANGLES .. GL_POLYGON; points and lines are not drawn yet)."""
    mode = int(mode)
    if ctx.ff.inside_begin_end:
        raise invalid_operation("glBegin")
    # vbo_exec_Begin: the state update runs here, before the mode is checked
    from ..pipeline.validate import update_state

    update_state(ctx)
    if mode not in _PRIM_MODES:
        raise invalid_enum("glBegin(mode)")
    from .fbo_objects import check_draw_complete

    check_draw_complete(ctx, "glBegin")  # _mesa_valid_prim_mode: ctx->DrawGLError
    imm = ctx.ff.immediate
    fmt = _fmt(imm)
    if fmt and "pos" not in fmt:
        # vbo_exec_Begin: attributes given outside glBegin/glEnd become current values
        imm.fmt = {}
    imm.mode = mode
    imm.positions, imm.colors, imm.texcoords = [], [], []
    imm.normals = []
    imm.materials = []


@entry()
def glEnd(ctx):
    """End the primitive and draw it."""
    imm = ctx.ff.immediate
    if imm.mode is None:
        raise invalid_operation("glEnd")
    mode, pos, col, tc = imm.mode, imm.positions, imm.colors, imm.texcoords
    normals = getattr(imm, "normals", [])
    materials = getattr(imm, "materials", [])
    imm.mode = None
    imm.positions, imm.colors, imm.texcoords = [], [], []
    imm.normals = []
    imm.materials = []
    if not pos:
        return
    from ..pipeline.draw import merge, prepare

    fmt = _fmt(imm)
    colors, tcs = np.array(col, F32), np.array(tc, F32)
    # an attribute whose values differ between vertices was given per vertex even when it
    # did not pass through this module (glArrayElement sets the current values itself)
    differ = lambda a: bool((a.view(np.uint32) != a[:1].view(np.uint32)).any())  # noqa: E731  (NaN-safe)
    units = {k[1] for k in fmt if isinstance(k, tuple)}
    units |= {u for u in range(tcs.shape[1]) if differ(tcs[:, u])}
    varying = ("color" in fmt or differ(colors), units)
    n = len(pos)
    if (mode in (E.GL_TRIANGLE_STRIP, E.GL_TRIANGLE_FAN) and n == 3):
        mode = E.GL_TRIANGLES  # vbo_try_prim_conversion
    elif mode == E.GL_LINE_STRIP and n == 2:
        mode = E.GL_LINES
    mats = None
    mat_keys = {int(k[3:]) for k in fmt if isinstance(k, str) and k.startswith("mat")}
    if mat_keys and len(materials) == n:  # glMaterial given with the vertices: per-vertex materials
        mats = (np.array(materials, F32), frozenset(mat_keys))
    d = prepare(ctx, mode, np.array(pos, F32), colors, tcs,
                normals=np.array(normals, F32).reshape(-1, 3), varying=varying, materials=mats)
    lists = getattr(ctx, "lists", None)
    if lists is not None and (lists.replaying or lists.current is not None):
        # a display list's loopback draws at once (its state calls do not pass through guard)
        if getattr(imm, "pending", None) is not None:
            _render_pending(ctx)
        from ..pipeline.draw import render

        render(ctx, d)
        return
    held = getattr(imm, "pending", None)
    joined = merge(held, d) if held is not None else None
    if joined is not None:
        imm.pending = joined
        return
    if held is not None:
        _render_pending(ctx)
    imm.pending = d


# --------------------------------------------------------------------------
# The BeginEnd dispatch table

#: entry points that run between glBegin and glEnd (Mesa's ``exec="beginend"``
#: functions that pygl_soft has); every other one is GL_INVALID_OPERATION there
_BEGIN_END_PREFIXES = ("glVertex", "glTexCoord", "glMultiTexCoord", "glColor", "glSecondaryColor", "glNormal",
                       "glFogCoord", "glEdgeFlag", "glIndex", "glMaterial", "glEvalCoord", "glEvalPoint",
                       "glArrayElement", "glCallList", "glVertexAttrib", "glBegin", "glEnd")


def allowed_in_begin_end(name: str) -> bool:
    """Whether Mesa's ``BeginEnd`` dispatch table has ``name``."""
    return name.startswith(_BEGIN_END_PREFIXES) and not name.startswith(("glVertexAttribPointer",
                                                                          "glVertexAttribIPointer",
                                                                          "glVertexAttribLPointer",
                                                                          "glColorPointer", "glColorMask",
                                                                          "glColorMaterial",
                                                                          "glTexCoordPointer", "glNormalPointer",
                                                                          "glIndexPointer", "glEdgeFlagPointer",
                                                                          "glFogCoordPointer",
                                                                          "glSecondaryColorPointer",
                                                                          "glVertexPointer"))


def guard(fn):
    """Wrap a public entry point so that between glBegin/glEnd it is Mesa's ``generic_nop``.

    The call is logged (the replay makes the same call) and records
    GL_INVALID_OPERATION; it returns 0, as ``generic_nop`` does. Outside
    glBegin/glEnd the wrapper also counts changes of the active texture
    unit (a texture-state event for :mod:`pygl_soft.pipeline.validate`).
    """
    name = getattr(fn, "gl_name", None)
    if name in ("glCallList", "glCallLists"):
        # the list's commands change state without passing here: draw what glEnd held first
        @functools.wraps(fn)
        def flushing(*args):
            flush_vertices(current_context())
            return fn(*args)

        flushing.gl_name = name
        return flushing
    if name is None or allowed_in_begin_end(name):
        return fn

    @functools.wraps(fn)
    def guarded(*args):
        ctx = current_context()
        if ctx.ff.inside_begin_end:
            ctx.call_log.append((name, tuple(_snapshot(a) for a in args)))
            ctx.record_error(E.GL_INVALID_OPERATION, f"{name}: not allowed between glBegin and glEnd")
            return 0
        # only a held primitive needs the check (flush_vertices does nothing otherwise)
        if getattr(ctx.ff.immediate, "pending", None) is not None and not _keeps_batch(ctx, name, args):
            flush_vertices(ctx)
        unit = ctx.active_unit
        result = fn(*args)
        if ctx.active_unit != unit:
            # glActiveTexture flags _NEW_TEXTURE_STATE when the unit changes (texstate.c)
            ctx.ff.texture_state_events += 1
        return result

    guarded.gl_name = name
    return guarded


def _register_queries():
    from . import queries

    # get.c: CURRENT_NORMAL is TYPE_FLOATN_3: glGetIntegerv scales it (queries.py _float_to_int)
    queries.register(E.GL_CURRENT_NORMAL, lambda ctx: [float(v) for v in current_normal(ctx)], normalized=True)


_register_queries()
