"""glPushAttrib / glPopAttrib, glPushClientAttrib / glPopClientAttrib; glPolygonStipple / glGetPolygonStipple.

As Mesa 22.3's ``src/mesa/main/attrib.c`` (facts measured on llvmpipe):

* Both stacks are 16 deep (GL_MAX_ATTRIB_STACK_DEPTH,
  GL_MAX_CLIENT_ATTRIB_STACK_DEPTH); a push on a full stack is
  GL_STACK_OVERFLOW, a pop on an empty one GL_STACK_UNDERFLOW, and nothing
  changes. GL_ATTRIB_STACK_DEPTH / GL_CLIENT_ATTRIB_STACK_DEPTH read the
  depths. Any mask is accepted (0 and 0xFFFFFFFF push a level).
* Between glBegin and glEnd all four are GL_INVALID_OPERATION (the
  ``BeginEnd`` dispatch, :func:`pygl_soft.core.immediate_calls.guard`).
* In a display list glPushAttrib / glPopAttrib are compiled;
  glPushClientAttrib / glPopClientAttrib execute at once
  (:mod:`pygl_soft.core.list_calls`).
* **glPopAttrib restores only the groups changed since the push**
  (``mask &= ctx->PopAttribState``; each state setter ORs its group's bit
  in). A push clears that set and saves the old one, a pop puts the old one
  back, so a change inside an inner push/pop pair whose mask does not hold
  the group is forgotten by the outer pop: glPushAttrib(ALL),
  glPushAttrib(CURRENT), glEnable(BLEND), glPopAttrib x2 leaves BLEND
  enabled (measured). Here ``PopAttribState`` is kept as Mesa keeps it,
  from the calls made (:func:`_changed`): the setters whose values the vbo
  replay compares (:mod:`pygl_soft.core.vbo_exec` ``_RULES``: enables,
  glMatrixMode, glShadeModel, glColorMaterial, glBlendFunc, the texture
  bindings and environment, glDepthFunc, glLineStipple ...) mark their groups
  on every real change, so a value set and set back still marks it and a
  redundant call does not; the clear
  values, raster positions, glBitmap, glDrawBuffer(s), glReadBuffer and
  glMatrixMode(GL_TEXTURE) mark without comparing (clear.c, depth.c,
  stencil.c, rastpos.c, drawpix.c, buffers.c, matrix.c); the vbo's copies
  mark CURRENT / LIGHTING; any other state counts as changed when its value
  differs from the last push or pop (:func:`_dirty`; glBindFramebuffer marks
  nothing, so the draw and read buffers only count through their setters).
* What each group restores is the pop code's list, not the push's
  memcpy: GL_ENABLE_BIT does not restore GL_LIGHTi (only GL_LIGHTING_BIT
  does), no group restores GL_COLOR_SUM, GL_TEXTURE_CUBE_MAP_SEAMLESS or
  GL_PRIMITIVE_RESTART (GL_CLIENT_VERTEX_ARRAY_BIT does, with the restart
  index), GL_FOG_BIT not GL_FOG_COORD_SRC, GL_HINT_BIT not
  GL_GENERATE_MIPMAP_HINT / GL_FRAGMENT_SHADER_DERIVATIVE_HINT, the client
  pixel-store group not the compressed-block parameters (all measured).
  Such state is registered "flag-only": its change marks the group changed
  (its setter sets the bit) but the pop does not write it back.
* GL_TEXTURE_BIT (``pop_texture_group``): per fixed-function unit (0-7)
  the enables, environment, combiner, texgen state and LOD bias; the
  bindings of every unit; the parameters of the bound (non-default) objects
  of every unit, rebound first, and of the default objects of every target;
  then the active unit; the objects' parameters include the border colour
  but not GL_DEPTH_STENCIL_TEXTURE_MODE (measured). Texture matrices are
  not in any group.
* Vertex attributes (the current colour, normal, texture coordinates,
  secondary colour, fog coordinate) and the material are the vbo module's:
  glColor / glMaterial write its buffer, and the context's copy (what a push
  saves and a pop restores, what marks the group changed, where
  GL_COLOR_MATERIAL takes its colour from) is updated when the vbo is
  flushed. The context's one replay of Mesa's vbo exec module
  (:class:`pygl_soft.core.vbo_exec.VboExec`, which the pixel rectangles read
  too) follows ``NeedFlush`` over the calls (``FLUSH_CURRENT`` copies and
  keeps the attributes, ``FLUSH_VERTICES`` copies and resets them, after a
  current-only flush any state call that changes its state does),
  so that e.g. glPushAttrib(CURRENT | LIGHTING), glMaterial, glPopAttrib
  keeps the new material (the pop's FLUSH_CURRENT marks the group, the
  memcpy restores the old one, the next flush copies the new one back), and
  glPushAttrib(LIGHTING), glMaterial, glPopAttrib keeps it too (nothing
  marked the group); the pop's own setters flush in Mesa's order
  (:func:`_pop_setter_flushes`: on the framebuffer-object window a marked
  GL_COLOR_BUFFER_BIT always calls glDrawBuffer, whose flush resets the vbo
  before GL_CURRENT_BIT's memcpy).
* GL_COLOR_BUFFER_BIT saves all eight draw buffers of the bound draw
  framebuffer and restores them with glDrawBuffers (glDrawBuffer for one) on
  the framebuffer bound at the pop (:func:`_draw_buffer_set`).

* glPolygonStipple unpacks a 32x32 GL_BITMAP image with the unpack state
  (LSB_FIRST, ROW_LENGTH, SKIP_PIXELS / ROWS, ALIGNMENT), glGetPolygonStipple
  packs it with the pack state (measured, :mod:`pygl_soft.pipeline.stipple`
  has the pattern and the fragment mask). PyOpenGL 3.1.10's own
  glGetPolygonStipple wrapper fails before calling GL ("No argument '128.0'");
  here it returns the packed bytes (or fills ``mask``). In a display list Mesa
  unpacks at compile time; core/list_calls.py replays with the unpack state
  of glCallList time (not modelled yet).

Each group's fields are a table (:func:`register_field`,
:func:`register_attr`): a state module registers its own fields, e.g. the
lighting state into GL_LIGHTING_BIT and the raster position into
GL_CURRENT_BIT.
"""
from __future__ import annotations

import copy
import dataclasses
from dataclasses import dataclass
from typing import Callable

import numpy as np

from . import enums as E
from .entry import entry
from .errors import GLErrorSignal, invalid_value
from .vbo_exec import _in_list

__all__ = ["glPushAttrib", "glPopAttrib", "glPushClientAttrib", "glPopClientAttrib", "glPolygonStipple",
           "glGetPolygonStipple"]

#: GL_MAX_ATTRIB_STACK_DEPTH and GL_MAX_CLIENT_ATTRIB_STACK_DEPTH (measured: 16 and 16)
MAX_ATTRIB_STACK_DEPTH = 16
MAX_CLIENT_ATTRIB_STACK_DEPTH = 16

#: the server groups in the order ``_mesa_PopAttrib`` restores them
GROUP_BITS = (E.GL_ACCUM_BUFFER_BIT, E.GL_COLOR_BUFFER_BIT, E.GL_CURRENT_BIT, E.GL_DEPTH_BUFFER_BIT,
              E.GL_ENABLE_BIT, E.GL_EVAL_BIT, E.GL_FOG_BIT, E.GL_HINT_BIT, E.GL_LIGHTING_BIT, E.GL_LINE_BIT,
              E.GL_LIST_BIT, E.GL_PIXEL_MODE_BIT, E.GL_POINT_BIT, E.GL_POLYGON_BIT, E.GL_POLYGON_STIPPLE_BIT,
              E.GL_SCISSOR_BIT, E.GL_STENCIL_BUFFER_BIT, E.GL_TRANSFORM_BIT, E.GL_TEXTURE_BIT,
              E.GL_VIEWPORT_BIT, E.GL_MULTISAMPLE_BIT)
CLIENT_GROUP_BITS = (E.GL_CLIENT_PIXEL_STORE_BIT, E.GL_CLIENT_VERTEX_ARRAY_BIT)


@dataclass(frozen=True)
class Field:
    """One piece of a group's state.

    ``save(ctx)`` returns an independent copy of the value; ``restore(ctx,
    value)`` writes it back (None: flag-only, the pop leaves it).
    """

    name: str
    save: Callable
    restore: Callable | None
    deferred: bool = False


_GROUPS: dict = {bit: [] for bit in GROUP_BITS}
_CLIENT_GROUPS: dict = {bit: [] for bit in CLIENT_GROUP_BITS}


def register_field(bit: int, name: str, save: Callable, restore: Callable | None, client: bool = False,
                   deferred: bool = False) -> None:
    """Add a field to group ``bit``'s table (replacing one of the same name).

    Parameters
    ----------
    bit : int
        The GL_*_BIT of the group (GL_CLIENT_*_BIT with ``client``).
    name : str
        Unique within the group.
    save : callable
        ``save(ctx) -> value``, a copy that later changes do not alter.
    restore : callable or None
        ``restore(ctx, value)``; None for state whose change marks the group
        changed but that glPopAttrib does not write back.
    deferred : bool
        A vertex attribute the vbo module keeps in its own buffer (the
        current colour, normal, ..., the material): a change marks the group
        only when the vbo copies it into the context (core/vbo_exec.py), and one
        still in the vbo at a pop wins over the value the pop restores (the
        next flush copies it back; measured with glMaterial and glColor).
    """
    table = (_CLIENT_GROUPS if client else _GROUPS)[bit]
    table[:] = [f for f in table if f.name != name]
    table.append(Field(name, save, restore, deferred))
    if deferred:
        _DEFERRED.add((bit, name))
    else:
        _DEFERRED.discard((bit, name))
    _FIELDS_CACHE.clear()
    _DEFAULTS.clear()


_MISSING = object()

#: (bit, name) of the deferred fields
_DEFERRED: set = set()


def register_attr(bit: int, name: str, owner: Callable, attr: str, client: bool = False,
                  restore: bool = True, deferred: bool = False) -> None:
    """Register attribute ``attr`` of the object ``owner(ctx)`` (deep-copied) in group ``bit``.

    An attribute that is absent when saved (state created on first use) is
    removed again when restored.
    """
    def save(ctx):
        value = getattr(owner(ctx), attr, _MISSING)
        return value if value is _MISSING else copy.deepcopy(value)

    def put(ctx, value):
        obj = owner(ctx)
        if value is _MISSING:
            if hasattr(obj, attr):
                delattr(obj, attr)
        else:
            setattr(obj, attr, copy.deepcopy(value))

    register_field(bit, name, save, put if restore else None, client, deferred)


def fields(bit: int, client: bool = False) -> list:
    """The registered fields of a group (a copy of its table)."""
    return list((_CLIENT_GROUPS if client else _GROUPS)[bit])


# ----------------------------------------------------------------------------------------------
# value comparison (what makes a group "changed")

def _same(a, b) -> bool:
    if a is b:
        return True
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()
    if dataclasses.is_dataclass(a) and not isinstance(a, type):
        if type(a) is not type(b):
            return False
        return all(_same(getattr(a, f.name), getattr(b, f.name)) for f in dataclasses.fields(a))
    if isinstance(a, dict):
        return isinstance(b, dict) and a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)):
        return (isinstance(b, (list, tuple)) and len(a) == len(b)
                and all(_same(x, y) for x, y in zip(a, b)))
    if isinstance(a, float) and isinstance(b, float) and a != a and b != b:
        return True
    if type(a) is type(b) and hasattr(a, "__dict__") and not isinstance(a, type):
        return _same(vars(a), vars(b))
    try:
        return bool(a == b)
    except Exception:  # objects without a value comparison: identity
        return False


def _snapshot(ctx, groups: dict, bits) -> dict:
    return {(bit, f.name): f.save(ctx) for bit in bits for f in groups[bit]}


#: fields whose value follows the framebuffer bound (glBindFramebuffer marks no group): only their setters
#: mark the group (glDrawBuffer(s), glReadBuffer: always, buffers.c)
_CALL_MARKED = {(E.GL_COLOR_BUFFER_BIT, "draw buffer"), (E.GL_PIXEL_MODE_BIT, "read buffer")}


def _dirty(ctx, ref: dict, now: dict, deferred: bool = False) -> int:
    """The group bits whose (deferred or other) values differ between two snapshots."""
    mask = 0
    for key, value in now.items():
        bit = key[0]
        if mask & bit or (key in _DEFERRED) != deferred or key in _CALL_MARKED:
            continue
        if not _same(value, ref.get(key, _MISSING)):
            mask |= bit
    return mask


# ----------------------------------------------------------------------------------------------
# Mesa's vbo: the current values and the material as the context holds them (``ctx->Current``,
# ``ctx->Light.Material``), and when they are copied from the vbo's own buffer: the context's one replay
# of Mesa's vbo exec module, :class:`pygl_soft.core.vbo_exec.VboExec` (its copies, its change marks)


def _dup(value):
    """A deep copy (the "absent" marker stays itself)."""
    return value if value is _MISSING else copy.deepcopy(value)


_FIELDS_CACHE: dict = {}


def _deferred_fields() -> dict:
    """``{key: Field}`` of the deferred fields (cached; :func:`register_field` clears it)."""
    if not _FIELDS_CACHE:
        _FIELDS_CACHE.update({(bit, f.name): f for bit in (E.GL_CURRENT_BIT, E.GL_LIGHTING_BIT)
                              for f in _GROUPS[bit] if (bit, f.name) in _DEFERRED})
    return _FIELDS_CACHE


_DEFAULTS: dict = {}


def _default_current() -> dict:
    """The deferred fields' values in a new context (what ``ctx->Current`` starts with)."""
    if "values" not in _DEFAULTS:
        from .context import Context

        fresh = Context(1, 1)
        _DEFAULTS["values"] = {k: f.save(fresh) for k, f in _deferred_fields().items()}
    return {k: _dup(v) for k, v in _DEFAULTS["values"].items()}


def _sim_caps() -> dict:
    """``{cap: group bits}`` of the capabilities whose enable fields the groups hold (not the per-unit texture
    ones): the PopAttribState bits their change sets (core/vbo_exec.py)."""
    if "caps" not in _DEFAULTS:
        caps = {}
        for bit in GROUP_BITS:
            for f in _GROUPS[bit]:
                if f.name.startswith("enable 0x"):
                    cap = int(f.name[9:], 16)
                    caps[cap] = caps.get(cap, 0) | bit
        caps.pop(E.GL_COLOR_MATERIAL, None)  # GL_LIGHTING_BIT | GL_ENABLE_BIT (enable.c)
        _DEFAULTS["caps"] = caps
    return _DEFAULTS["caps"]


def _vbo(ctx):
    """The context's :class:`pygl_soft.core.vbo_exec.VboExec`."""
    from .vbo_exec import context_engine

    return context_engine(ctx)


def vbo_attr(ctx, rows=None) -> None:
    """glColor / glNormal / glTexCoord / glMaterial hook, before the value is stored: the replay reads the calls
    before and the call itself (which attributes it sets it reads from the call's name and arguments);
    ``rows``: glMaterial's new rows, ``{row: (4,) values}`` (the vbo's values; pygl_soft's material array
    holds the context's copy once a flush has run)."""
    eng = getattr(ctx.ff, "vbo_exec", None)
    (eng if eng is not None else _vbo(ctx)).attribute_call(ctx, rows)


def _current_keys(ctx, pname: int) -> tuple:
    if pname == E.GL_CURRENT_TEXTURE_COORDS:
        return ((E.GL_CURRENT_BIT, f"texcoord {ctx.active_unit & 7}"),)
    name = {E.GL_CURRENT_COLOR: "color", E.GL_CURRENT_NORMAL: "normal",
            E.GL_CURRENT_SECONDARY_COLOR: "secondary color", E.GL_CURRENT_FOG_COORD: "fog coord"}.get(pname)
    return ((E.GL_CURRENT_BIT, name),) if name else ()


def _context_copy_getter(pname: int, getter):
    """glGet of a current value answers ``ctx->Current`` after its FLUSH_CURRENT (get.c ``extra_flush_current``).

    pygl_soft keeps the vbo's value where it draws from; the two differ after a pop restored the context's
    copy while the vbo still holds a newer value that no flush has copied back yet (the next one will).
    """
    def answer(ctx):
        v = _vbo(ctx)
        v.advance(ctx)
        fields = _deferred_fields()
        swapped = []
        for key in _current_keys(ctx, pname):
            f = fields.get(key)
            if f is None or key not in v.active or key not in v.cref:
                continue
            live = f.save(ctx)
            if not _same(live, v.cref[key]):
                swapped.append((f, live))
                f.restore(ctx, _dup(v.cref[key]))
        try:
            return getter(ctx)
        finally:
            for f, live in swapped:
                f.restore(ctx, live)

    answer.context_copy = True
    return answer


def _wrap_current_queries() -> None:
    from . import queries

    for pname in (E.GL_CURRENT_COLOR, E.GL_CURRENT_NORMAL, E.GL_CURRENT_TEXTURE_COORDS,
                  E.GL_CURRENT_SECONDARY_COLOR, E.GL_CURRENT_FOG_COORD):
        getter = queries._GETTERS.get(pname)
        if getter is not None and not getattr(getter, "context_copy", False):
            queries._GETTERS[pname] = _context_copy_getter(pname, getter)


def vbo_sync(ctx) -> None:
    """Bring the context's copy of the current values (and the colour material) up to the calls made so far.

    Called where pygl_soft reads the material: at a draw's lighting, a raster
    position, glGetMaterial (their own log entries flush as Mesa's do).
    """
    _vbo(ctx).advance(ctx)


# ----------------------------------------------------------------------------------------------
# the stacks

@dataclass
class _Node:
    mask: int
    saved: dict
    old_flags: int


def _stacks(ctx):
    st = getattr(ctx, "attrib", None)
    if st is None:
        st = ctx.attrib = _AttribState()
    return st


class _AttribState:
    """The context's two stacks and the pop-state bookkeeping (``ctx.attrib``)."""

    def __init__(self):
        self.server: list = []
        self.client: list = []
        #: Mesa's ``PopAttribState`` bits found so far, and the values changes are detected against
        self.flags = 0
        self.ref: dict | None = None
        #: the vbo model (:class:`pygl_soft.core.vbo_exec.VboExec`, once a push or pop used it)
        self.vbo = None


def _changed(ctx, st, now: dict) -> int:
    """PopAttribState now: the bits kept, the value changes, the log's marks, the vbo's copies."""
    v = st.vbo
    bits = st.flags | v.marks
    if st.ref is not None:
        bits |= _dirty(ctx, st.ref, now)
    return bits


def _mark_point(ctx, st) -> None:
    st.ref = _snapshot(ctx, _GROUPS, GROUP_BITS)
    st.vbo.marks = 0


@entry()
def glPushAttrib(ctx, mask):
    """Push the server attribute groups of ``mask`` (GL_STACK_OVERFLOW at depth 16)."""
    mask = int(mask) & 0xFFFFFFFF
    st = _stacks(ctx)
    v = st.vbo = _vbo(ctx)
    v.advance(ctx, skip_last=True)
    if len(st.server) >= MAX_ATTRIB_STACK_DEPTH:
        if not _in_list(ctx):
            v.consume(ctx)  # attrib.c: the error before anything else
        raise GLErrorSignal(E.GL_STACK_OVERFLOW, "glPushAttrib")
    now = _snapshot(ctx, _GROUPS, GROUP_BITS)
    old = _changed(ctx, st, now) if st.server else 0  # OldPopAttribStateMask (before the flushes below)
    in_list = _in_list(ctx)
    if in_list:  # the replay reads the list's glPushAttrib at its glCallList: only the flush here
        if mask & (E.GL_CURRENT_BIT | E.GL_LIGHTING_BIT):
            v.flush_current()
    else:
        v.push_attrib(mask)  # attrib.c FLUSH_CURRENT (its bits are dropped with the rest below)
        v.consume(ctx)
    # the context's copy of the vbo's values is what Mesa's push memcpys
    saved = {k: (_dup(v.cref[k]) if k in _DEFERRED and k in v.cref else val)
             for k, val in now.items() if k[0] & mask}
    st.server.append(_Node(mask, saved, old))
    st.flags = 0
    _mark_point(ctx, st)


@entry()
def glPopAttrib(ctx):
    """Restore the groups of the last push that changed since (GL_STACK_UNDERFLOW on an empty stack)."""
    st = _stacks(ctx)
    v = st.vbo = _vbo(ctx)
    v.advance(ctx, skip_last=True)
    in_list = _in_list(ctx)
    v.flush_vertices()  # attrib.c: FLUSH_VERTICES(ctx, 0, 0) first, even on an empty stack
    if not in_list:
        v.consume(ctx)
    if not st.server:
        raise GLErrorSignal(E.GL_STACK_UNDERFLOW, "glPopAttrib")
    node = st.server.pop()
    if node.mask & E.GL_CURRENT_BIT:  # attrib.c: FLUSH_CURRENT before the change bits are read
        v.flush_current()
    now = _snapshot(ctx, _GROUPS, GROUP_BITS)
    mask = node.mask & _changed(ctx, st, now)
    # (the replay reads a list's glPopAttrib at its glCallList)
    tc_saved = None if in_list else v.pop_current_stack()
    for bit in GROUP_BITS:
        if not mask & bit:
            continue
        if bit == E.GL_CURRENT_BIT and tc_saved is not None:
            v.current, v.sec_copied = tc_saved, -2  # the memcpy of ctx->Current (the replay's coordinates)
        for f in _pop_order(bit):
            key = (bit, f.name)
            if f.restore is None or key not in node.saved:
                continue
            if key in _DEFERRED:
                v.cref[key] = _dup(node.saved[key])  # the context's copy takes the pushed value
                if key in v.active and key not in v.mvals:
                    # the vbo's value stays where pygl_soft draws from (the current colour, normal...):
                    # its next copy puts it back over the restored one (glGet answers the copy)
                    continue
            else:
                _pop_setter_flushes(ctx, v, key, f, node.saved)
            try:
                f.restore(ctx, node.saved[key])
            except GLErrorSignal as signal:  # e.g. a pushed draw buffer illegal now (attrib.c)
                ctx.record_error(signal.code, f"glPopAttrib: {signal.message}")
    if not in_list:
        v.pop_attrib_values(mask)  # the values the replay compares, as the restored groups left them
    st.flags = node.old_flags
    _mark_point(ctx, st)


_CM_KEY = f"enable 0x{E.GL_COLOR_MATERIAL:04X}"
#: fields the pop copies with memcpy (no setter, no FLUSH_VERTICES): the lights and light model, ctx->Pixel,
#: the list base, the raster position (ctx->Current), the stipple pattern
_MEMCPY_FIELDS = {"light state", "pixel state", "base", "raster position", "pattern"}
#: fields whose setters do not flush (matrix.c glMatrixMode; clear.c, depth.c, stencil.c the clear values)
_NO_FLUSH_SETTERS = {(E.GL_TRANSFORM_BIT, "matrix mode"), (E.GL_COLOR_BUFFER_BIT, "clear color"),
                     (E.GL_DEPTH_BUFFER_BIT, "clear"), (E.GL_STENCIL_BUFFER_BIT, "clear")}


def _pop_order(bit: int) -> list:
    """The group's fields in the order the pop restores them (attrib.c).

    The lighting group sets glColorMaterial's face and mode (part of "light state") before
    GL_COLOR_MATERIAL, and copies the material last.
    """
    fields = list(_GROUPS[bit])
    if bit == E.GL_LIGHTING_BIT:
        cm = [f for f in fields if f.name == _CM_KEY]
        fields = [f for f in fields if f.name != _CM_KEY]
        at = next((i + 1 for i, f in enumerate(fields) if f.name == "light state"), len(fields))
        fields[at:at] = cm
    return fields


def _pop_setter_flushes(ctx, v, key, f, saved: dict) -> None:
    """The vbo side of the setter the pop calls for field ``key`` (before it is restored).

    A setter that changes something runs FLUSH_VERTICES; glReadBuffer and glDrawBuffer(s) (when
    :func:`_draw_buffer_set` calls them) always do (buffers.c); memcpy'd state runs none.
    glColorMaterial's mode and GL_COLOR_MATERIAL go through ``_mesa_ColorMaterial`` /
    ``_mesa_set_enable``: their flushes and the colour material they update (overwritten by the
    material a lighting pop copies back afterwards; kept by an enable-group pop).
    """
    bit, name = key
    if name == "light state":
        light = saved[key]
        v.step(ctx, "glColorMaterial", (light["cm_face"], light["cm_mode"]), v.pos)
        return
    if name == _CM_KEY:
        v.step(ctx, "glEnable" if saved[key] else "glDisable", (E.GL_COLOR_MATERIAL,), v.pos)
        return
    if name in _MEMCPY_FIELDS or key in _NO_FLUSH_SETTERS:
        return
    if name == "read buffer":
        v.flush_vertices()
    elif name == "draw buffer":
        if not getattr(ctx.window, "flip_y", False) or _padded(saved[key]) != _window_draw_buffers(ctx):
            v.flush_vertices()
    elif not _same(saved[key], f.save(ctx)):  # the value now (an earlier restore may have set it)
        v.flush_vertices()


def _padded(bufs) -> tuple:
    return tuple(bufs) if isinstance(bufs, tuple) else (int(bufs),) + (E.GL_NONE,) * (_MAX_DRAW_BUFFERS - 1)


@entry()
def glPushClientAttrib(ctx, mask):
    """Push the client groups of ``mask`` (GL_STACK_OVERFLOW at depth 16)."""
    mask = int(mask) & 0xFFFFFFFF
    st = _stacks(ctx)
    if len(st.client) >= MAX_CLIENT_ATTRIB_STACK_DEPTH:
        raise GLErrorSignal(E.GL_STACK_OVERFLOW, "glPushClientAttrib")
    bits = [b for b in CLIENT_GROUP_BITS if b & mask]
    st.client.append(_Node(mask, _snapshot(ctx, _CLIENT_GROUPS, bits), 0))


@entry()
def glPopClientAttrib(ctx):
    """Restore the client groups of the last push (all of them: the client stack keeps no change bits)."""
    st = _stacks(ctx)
    if not st.client:
        raise GLErrorSignal(E.GL_STACK_UNDERFLOW, "glPopClientAttrib")
    node = st.client.pop()
    for bit in CLIENT_GROUP_BITS:
        if node.mask & bit:
            for f in _CLIENT_GROUPS[bit]:
                if f.restore is not None:
                    f.restore(ctx, node.saved[(bit, f.name)])


# ----------------------------------------------------------------------------------------------
# glPolygonStipple / glGetPolygonStipple

@entry()
def glPolygonStipple(ctx, mask):
    """Set the 32x32 polygon stipple from a GL_BITMAP image read with the unpack state (``polygon.c``).

    ``mask``: 128 bytes (at least what the unpack state addresses) as
    bytes, a numpy array or a sequence of ints.
    """
    from . import pixelstore
    from ..pipeline import stipple

    if mask is None:
        return  # _mesa_unpack_polygon_stipple: no pointer, nothing unpacked
    bits = pixelstore.unpack_image(ctx.unpack, _stipple_bytes(mask), 32, 32, 1, 1, 1, 2, E.GL_BITMAP,
                                   what="glPolygonStipple")
    rows = np.packbits(bits.reshape(32, 32).astype(np.uint8), axis=1, bitorder="big")  # (32, 4) MSB first
    stipple.set_pattern(ctx, rows.view(">u4").reshape(32).astype(np.uint32))


def _stipple_bytes(mask):
    if isinstance(mask, (list, tuple)):
        return np.asarray(mask, np.int64).astype(np.uint8)
    return mask


@entry(default=None)
def glGetPolygonStipple(ctx, mask=None):
    """The pattern packed as a GL_BITMAP image with the pack state (``_mesa_pack_polygon_stipple``).

    Returns the bytes as a uint8 array (the pack state's size; 128 bytes
    with the defaults), or writes them into ``mask`` when given. (PyOpenGL
    3.1.10's own wrapper of this function fails before calling GL.)
    """
    from . import pixelstore
    from ..pipeline import stipple

    if mask is not None and not isinstance(mask, (np.ndarray, bytearray, memoryview)):
        raise invalid_value("glGetPolygonStipple(mask): not a writable buffer")
    table = stipple.bit_table(ctx).astype(np.uint8)
    if mask is not None:
        pixelstore.pack_image(ctx.pack, table, 32, 32, 1, 1, 1, 2, E.GL_BITMAP, out=mask,
                              what="glGetPolygonStipple")
        return mask
    out = pixelstore.pack_image(ctx.pack, table, 32, 32, 1, 1, 1, 2, E.GL_BITMAP, what="glGetPolygonStipple")
    return np.frombuffer(out, np.uint8).copy()


# ----------------------------------------------------------------------------------------------
# the groups' tables for the state pygl_soft has

def _cap_get(ctx, cap: int, unit: int | None = None) -> bool:
    from .state_calls import glIsEnabled

    if unit is None:
        return bool(glIsEnabled.__wrapped__(ctx, cap))
    saved = ctx.active_unit
    ctx.active_unit = unit
    try:
        return bool(glIsEnabled.__wrapped__(ctx, cap))
    finally:
        ctx.active_unit = saved


def _cap_set(ctx, cap: int, on: bool, unit: int | None = None) -> None:
    from .state_calls import _set_cap

    if unit is None:
        _set_cap(ctx, cap, bool(on))
        return
    saved = ctx.active_unit
    ctx.active_unit = unit
    try:
        _set_cap(ctx, cap, bool(on))
    finally:
        ctx.active_unit = saved


def _caps(bit: int, caps, restore: bool = True) -> None:
    from .state_calls import DEFAULT_ON, OTHER_CAPS

    for cap in caps:
        if cap in OTHER_CAPS or cap in DEFAULT_ON:
            register_field(bit, f"enable 0x{cap:04X}", lambda ctx, c=cap: _cap_get(ctx, c),
                           (lambda ctx, v, c=cap: _cap_set(ctx, c, v)) if restore else None)


def _unit_caps(bit: int) -> None:
    """The fixed-function texture target and texgen enables of units 0-7."""
    from ..pipeline.state import MAX_TEXTURE_COORDS
    from ..pipeline.texgen import GEN_CAPS
    from .state_calls import TEXTURE_TARGET_CAPS

    for unit in range(MAX_TEXTURE_COORDS):
        for cap in TEXTURE_TARGET_CAPS + GEN_CAPS:
            register_field(bit, f"unit {unit} enable 0x{cap:04X}", lambda ctx, c=cap, u=unit: _cap_get(ctx, c, u),
                           lambda ctx, v, c=cap, u=unit: _cap_set(ctx, c, v, u))


def _frag(ctx):
    from ..pipeline.fragstate import fragment_state

    return fragment_state(ctx)


def _fog(ctx):
    return _frag(ctx).fog


def _blend(ctx):
    return _frag(ctx).blend


def _geom(ctx):
    from ..pipeline.geomstate import stored_geom_state

    return stored_geom_state(ctx)


def _raster(ctx):
    from .raster_calls import raster_state

    return raster_state(ctx)


def _stencil(ctx):
    from ..pipeline.stencil import stencil_state

    return stencil_state(ctx)


def _ff(ctx):
    return ctx.ff


def _light(ctx):
    from .light_calls import light_state

    return light_state(ctx)


def _light_save(ctx):
    return {k: copy.deepcopy(v) for k, v in vars(_light(ctx)).items() if k != "material"}


def _light_restore(ctx, values):
    st = _light(ctx)
    for k, v in values.items():
        setattr(st, k, copy.deepcopy(v))


def _ctx(ctx):
    return ctx


_LIGHTS = tuple(E.GL_LIGHT0 + i for i in range(8))
_CLIP_PLANES = tuple(range(E.GL_CLIP_PLANE0, E.GL_CLIP_PLANE0 + 8))
_HINTS_RESTORED = (E.GL_PERSPECTIVE_CORRECTION_HINT, E.GL_POINT_SMOOTH_HINT, E.GL_LINE_SMOOTH_HINT,
                   E.GL_POLYGON_SMOOTH_HINT, E.GL_FOG_HINT, E.GL_TEXTURE_COMPRESSION_HINT)
_HINTS_FLAGGED = (E.GL_GENERATE_MIPMAP_HINT, E.GL_FRAGMENT_SHADER_DERIVATIVE_HINT)


def _hint_get(ctx, target):
    return _frag(ctx).hints.get(target, E.GL_DONT_CARE)


def _hint_set(ctx, target, mode):
    _frag(ctx).hints[target] = mode
    if target == E.GL_FOG_HINT:
        _fog(ctx).hint = mode


#: MAX_DRAW_BUFFERS (GL_MAX_DRAW_BUFFERS on llvmpipe)
_MAX_DRAW_BUFFERS = 8


def _draw_buffer_get(ctx):
    """The bound draw framebuffer's ``ColorDrawBuffer[0..7]`` (what glPushAttrib saves, attrib.c)."""
    from .fbo_calls import _draw_buffer, _draw_buffer_i
    from .fbo_objects import fbo_state

    if fbo_state(ctx).draw is None:
        return (int(_draw_buffer(ctx)),) + (E.GL_NONE,) * (_MAX_DRAW_BUFFERS - 1)
    return tuple(int(_draw_buffer_i(ctx, i)) for i in range(_MAX_DRAW_BUFFERS))


def _draw_buffer_set(ctx, saved):
    """attrib.c's pop of the draw buffers: glDrawBuffers / glDrawBuffer when they differ from ``ctx->Color.DrawBuffer``.

    Mesa compares the pushed buffers with the context's copy, which follows
    only a window-system framebuffer's (buffers.c ``_mesa_drawbuffers``).
    The unflipped window is a framebuffer object on Mesa, so there they never
    match and every pop of a marked group calls the API again, on the
    framebuffer bound now, with its errors (measured: pushed on one object,
    popped with another bound, the second takes the first's buffers). On a
    y-inverted (window-system) window the copy is the window's buffers. More
    than one non-NONE buffer: glDrawBuffers(8, saved), else glDrawBuffer(saved[0]).
    """
    from .fbo_calls import glDrawBuffer, glDrawBuffers
    from .fbo_objects import fbo_state

    saved = tuple(saved) if isinstance(saved, tuple) else (int(saved),) + (E.GL_NONE,) * 7
    on_window = fbo_state(ctx).draw is None
    flip = bool(getattr(ctx.window, "flip_y", False))
    if flip:
        ctx_copy = _window_draw_buffers(ctx)
    else:
        ctx_copy = None  # the stand-in window's buffers never reach ctx->Color.DrawBuffer
        if on_window:
            # buffers pushed on an object, popped onto the window (Mesa's stand-in object): its
            # COLOR_ATTACHMENT0 is the window's buffer
            if any(b not in (E.GL_NONE, E.GL_COLOR_ATTACHMENT0) and b not in _WINDOW_NAMES for b in saved):
                raise NotImplementedError("glPopAttrib: a framebuffer object's draw buffers other than "
                                          "GL_COLOR_ATTACHMENT0 restored onto the window are not modelled")
            saved = tuple(E.GL_BACK if b == E.GL_COLOR_ATTACHMENT0 else b for b in saved)
        else:
            saved = tuple(E.GL_COLOR_ATTACHMENT0 if b in _WINDOW_NAMES else b for b in saved)
    if saved == ctx_copy:
        return
    if any(b != E.GL_NONE for b in saved[1:]):
        glDrawBuffers.__wrapped__(ctx, _MAX_DRAW_BUFFERS, list(saved))
    else:
        glDrawBuffer.__wrapped__(ctx, saved[0])


_WINDOW_NAMES = (E.GL_FRONT, E.GL_BACK, E.GL_LEFT, E.GL_FRONT_LEFT, E.GL_BACK_LEFT, E.GL_FRONT_AND_BACK)


def _window_draw_buffers(ctx) -> tuple:
    from .fbo_objects import fbo_state

    return (int(fbo_state(ctx).window_draw_buffer),) + (E.GL_NONE,) * (_MAX_DRAW_BUFFERS - 1)


def _read_buffer_get(ctx):
    from .fbo_calls import _read_buffer

    return _read_buffer(ctx)


def _read_buffer_set(ctx, mode):
    from .fbo_calls import glReadBuffer

    glReadBuffer.__wrapped__(ctx, mode)  # attrib.c: _mesa_ReadBuffer, unconditionally


# -- GL_TEXTURE_BIT ------------------------------------------------------------------------------

#: gl_texture_object_attrib fields (TextureObject attributes) and gl_sampler_attrib's (all of SamplerState's:
#: the border colour is restored too, measured); GL_DEPTH_STENCIL_TEXTURE_MODE is not (measured)
_TEX_OBJECT_FIELDS = ("priority", "base_level", "max_level", "swizzle", "depth_texture_mode",
                      "image_format_compatibility_type", "view_min_layer", "view_num_layers", "generate_mipmap",
                      "immutable_levels", "view_min_level", "view_num_levels")
_SAMPLER_SKIP = ()
_MSAA = (E.GL_TEXTURE_2D_MULTISAMPLE, E.GL_TEXTURE_2D_MULTISAMPLE_ARRAY)


def _tex_attribs(tex) -> dict:
    out = {k: copy.deepcopy(getattr(tex, k)) for k in _TEX_OBJECT_FIELDS}
    out["sampler"] = {f.name: getattr(tex.sampler, f.name) for f in dataclasses.fields(tex.sampler)
                      if f.name not in _SAMPLER_SKIP}
    return out


def _put_tex_attribs(tex, target, attribs) -> None:
    if target == E.GL_TEXTURE_BUFFER:
        return  # copy_texture_attribs: nothing pushed has an effect on buffer textures
    for k in _TEX_OBJECT_FIELDS:
        setattr(tex, k, copy.deepcopy(attribs[k]))
    if target not in _MSAA:
        for k, v in attribs["sampler"].items():
            setattr(tex.sampler, k, v)


def _texture_save(ctx):
    from ..pipeline.fragstate import fragment_state
    from ..pipeline.state import MAX_TEXTURE_UNITS
    from ..pipeline.texgen import texgen_units

    fs = fragment_state(ctx)
    gens = texgen_units(ctx)
    units = [(copy.deepcopy(ctx.ff.texenv[u]), copy.deepcopy(fs.combine[u]), copy.deepcopy(gens[u]),
              ctx.ff.unit_lod_bias.get(u, _MISSING)) for u in range(MAX_TEXTURE_UNITS)]
    bindings = [{t: tex.name for t, tex in unit.bound.items()} for unit in ctx.units]
    bound = {}
    for u, unit in enumerate(ctx.units):
        for t, tex in unit.bound.items():
            if tex.name:
                bound[(u, t)] = _tex_attribs(tex)
    defaults = {t: _tex_attribs(tex) for t, tex in ctx.default_textures.items()}
    return {"active": ctx.active_unit, "units": units, "bindings": bindings, "bound": bound,
            "defaults": defaults}


def _texture_restore(ctx, saved) -> None:
    from ..pipeline.fragstate import fragment_state
    from ..pipeline.state import MAX_TEXTURE_UNITS
    from ..pipeline.texgen import texgen_units
    from .textures import glBindTexture

    fs = fragment_state(ctx)
    gens = texgen_units(ctx)
    for u in range(MAX_TEXTURE_UNITS):  # the fixed-function units (memcpy of FixedFuncUnit)
        env, comb, gen, bias = saved["units"][u]
        ctx.ff.texenv[u] = copy.deepcopy(env)
        fs.combine[u] = copy.deepcopy(comb)
        gens[u] = copy.deepcopy(gen)
        if bias is _MISSING:
            ctx.ff.unit_lod_bias.pop(u, None)
        else:
            ctx.ff.unit_lod_bias[u] = bias
    for u, unit in enumerate(ctx.units):
        names = saved["bindings"][u] if u < len(saved["bindings"]) else {}
        for t in set(unit.bound) | set(names):
            if t in _MSAA:
                continue  # table 23.17: the multisample bindings are not in the group
            want = names.get(t, 0)
            cur = unit.bound.get(t)
            if (cur.name if cur is not None else 0) != want:
                ctx.active_unit = u
                glBindTexture.__wrapped__(ctx, t, want)
            tex = unit.bound.get(t)
            if tex is None or not tex.name:
                continue
            attribs = saved["bound"].get((u, t)) if want else None
            if attribs is None:
                attribs = saved["defaults"].get(t)
            if attribs is not None:
                _put_tex_attribs(tex, t, attribs)
    for t, tex in ctx.default_textures.items():
        if t in saved["defaults"]:
            _put_tex_attribs(tex, t, saved["defaults"][t])
    ctx.active_unit = saved["active"]
    ctx.ff.texture_state_events += 1  # _NEW_TEXTURE_STATE (pipeline/validate.py)
    for tex in {id(x): x for unit in ctx.units for x in unit.bound.values()}.values():
        ctx.on_texture_changed(tex, 0, None)


# -- the vertex-array client group ------------------------------------------------------------------

def _copy_arrays(a):
    """A copy of a ClientArrays whose arrays keep referring to their buffer objects and client memory."""
    return dataclasses.replace(a, vertex=dataclasses.replace(a.vertex), normal=dataclasses.replace(a.normal),
                               color=dataclasses.replace(a.color),
                               secondary_color=dataclasses.replace(a.secondary_color),
                               fog_coord=dataclasses.replace(a.fog_coord), index=dataclasses.replace(a.index),
                               edge_flag=dataclasses.replace(a.edge_flag),
                               texcoord=[dataclasses.replace(t) for t in a.texcoord])


def _arrays_save(ctx):
    return _copy_arrays(ctx.arrays)


def _arrays_restore(ctx, saved):
    ctx.arrays = _copy_arrays(saved)


def _binding_field(target):
    def save(ctx):
        return ctx.buffer_bindings.get(target)

    def restore(ctx, buf):
        # restore_array_attrib: a buffer deleted since the push is not brought back
        if buf is not None and ctx.buffers.get(buf.name) is not buf:
            buf = None
        ctx.buffer_bindings[target] = buf

    return save, restore


def _register_builtin() -> None:
    B = E
    # GL_CURRENT_BIT (gl_current_attrib; the raster position registers itself from core/rasterpos_calls.py)
    register_attr(B.GL_CURRENT_BIT, "color", _ff, "color", deferred=True)
    for u in range(8):
        register_field(B.GL_CURRENT_BIT, f"texcoord {u}", lambda ctx, u=u: ctx.ff.texcoord[u].copy(),
                       lambda ctx, v, u=u: ctx.ff.texcoord.__setitem__(u, v), deferred=True)
    register_attr(B.GL_CURRENT_BIT, "normal", _ff, "normal", deferred=True)
    register_attr(B.GL_CURRENT_BIT, "secondary color", _frag, "secondary", deferred=True)
    register_attr(B.GL_CURRENT_BIT, "fog coord", _fog, "coord", deferred=True)
    # the raster position (core/rasterpos_calls.py: ctx.ff.rasterpos, created on first use)
    register_attr(B.GL_CURRENT_BIT, "raster position", _ff, "rasterpos")

    # GL_POINT_BIT
    for a in ("point_size", "point_size_min", "point_size_max", "point_attenuation", "point_fade_threshold",
              "sprite_origin"):
        register_attr(B.GL_POINT_BIT, a, _raster, a)
    register_attr(B.GL_POINT_BIT, "coord replace", _frag, "coord_replace")
    _caps(B.GL_POINT_BIT, (B.GL_POINT_SMOOTH, B.GL_POINT_SPRITE))

    # GL_LINE_BIT (the stipple counter is the draw module's, not GL state)
    for a in ("line_width", "stipple_pattern", "stipple_factor"):
        register_attr(B.GL_LINE_BIT, a, _raster, a)
    _caps(B.GL_LINE_BIT, (B.GL_LINE_SMOOTH, B.GL_LINE_STIPPLE))

    # GL_POLYGON_BIT
    for a in ("cull_face", "front_face", "polygon_mode", "offset_factor", "offset_units"):
        register_attr(B.GL_POLYGON_BIT, a, _geom, a)
    _caps(B.GL_POLYGON_BIT, (B.GL_POLYGON_SMOOTH, B.GL_POLYGON_STIPPLE, B.GL_CULL_FACE, B.GL_POLYGON_OFFSET_POINT,
                             B.GL_POLYGON_OFFSET_LINE, B.GL_POLYGON_OFFSET_FILL))

    # GL_POLYGON_STIPPLE_BIT
    def stipple_save(ctx):
        from ..pipeline.stipple import pattern

        return pattern(ctx).copy()

    def stipple_restore(ctx, rows):
        from ..pipeline.stipple import set_pattern

        set_pattern(ctx, rows)

    register_field(B.GL_POLYGON_STIPPLE_BIT, "pattern", stipple_save, stipple_restore)

    # GL_PIXEL_MODE_BIT: ctx->Pixel (transfer scale / bias, zoom: core/pixeltransfer.py's ctx.ff.pixel),
    # then glReadBuffer of the pushed read buffer
    register_attr(B.GL_PIXEL_MODE_BIT, "pixel state", _ff, "pixel")
    register_field(B.GL_PIXEL_MODE_BIT, "read buffer", _read_buffer_get, _read_buffer_set)

    # GL_LIGHTING_BIT
    _caps(B.GL_LIGHTING_BIT, (B.GL_LIGHTING,) + _LIGHTS + (B.GL_COLOR_MATERIAL,))
    register_attr(B.GL_LIGHTING_BIT, "shade model", _ff, "shade_model")
    # lights, light model, colour-material face and mode (core/light_calls.py: ctx.ff.light); the
    # material rows are vbo attributes (deferred)
    register_field(B.GL_LIGHTING_BIT, "light state", _light_save, _light_restore)
    for row in range(12):
        register_field(B.GL_LIGHTING_BIT, f"material {row}", lambda ctx, r=row: _light(ctx).material[r].copy(),
                       lambda ctx, v, r=row: _light(ctx).material.__setitem__(r, v), deferred=True)

    # GL_FOG_BIT: enable, colour, density, start, end, index, mode (pop order); the coordinate source
    # and distance mode are pushed but not popped
    _caps(B.GL_FOG_BIT, (B.GL_FOG,))
    for a in ("color", "color_unclamped", "density", "start", "end", "index", "mode"):
        register_attr(B.GL_FOG_BIT, a, _fog, a)
    for a in ("coord_src", "distance_mode"):
        register_attr(B.GL_FOG_BIT, a, _fog, a, restore=False)
    _caps(B.GL_FOG_BIT, (B.GL_COLOR_SUM,), restore=False)  # ctx->Fog.ColorSumEnabled: never popped

    # GL_DEPTH_BUFFER_BIT
    register_attr(B.GL_DEPTH_BUFFER_BIT, "func", _ff, "depth_func")
    register_attr(B.GL_DEPTH_BUFFER_BIT, "clear", _ctx, "clear_depth")
    _caps(B.GL_DEPTH_BUFFER_BIT, (B.GL_DEPTH_TEST,))
    register_attr(B.GL_DEPTH_BUFFER_BIT, "mask", _ff, "depth_mask")

    # GL_STENCIL_BUFFER_BIT: the enable, clear value, and both faces' functions, masks and operations
    _caps(B.GL_STENCIL_BUFFER_BIT, (B.GL_STENCIL_TEST,))
    for f in ("func", "ref", "value_mask", "fail", "zfail", "zpass", "write_mask", "clear"):
        register_attr(B.GL_STENCIL_BUFFER_BIT, f, _stencil, f)

    # GL_VIEWPORT_BIT
    register_attr(B.GL_VIEWPORT_BIT, "viewport", _ff, "viewport")
    register_attr(B.GL_VIEWPORT_BIT, "depth range", _ff, "depth_range")

    # GL_TRANSFORM_BIT: matrix mode (not the matrices), clip planes, normalize / rescale, depth clamp
    register_field(B.GL_TRANSFORM_BIT, "matrix mode", lambda ctx: ctx.ff.matrices.mode,
                   lambda ctx, m: setattr(ctx.ff.matrices, "mode", m))
    register_attr(B.GL_TRANSFORM_BIT, "eye planes", _geom, "eye_planes")
    _caps(B.GL_TRANSFORM_BIT, _CLIP_PLANES + (B.GL_NORMALIZE, B.GL_RESCALE_NORMAL, B.GL_DEPTH_CLAMP))

    # GL_ENABLE_BIT: pop_enable_group's list; GL_LIGHTi, GL_COLOR_SUM and GL_PRIMITIVE_RESTART only mark it
    _caps(B.GL_ENABLE_BIT, (B.GL_ALPHA_TEST, B.GL_BLEND) + _CLIP_PLANES + (
        B.GL_COLOR_MATERIAL, B.GL_CULL_FACE, B.GL_DEPTH_CLAMP, B.GL_DEPTH_TEST, B.GL_DITHER, B.GL_FOG, B.GL_LIGHTING,
        B.GL_LINE_SMOOTH, B.GL_LINE_STIPPLE, B.GL_COLOR_LOGIC_OP, B.GL_AUTO_NORMAL, B.GL_NORMALIZE,
        B.GL_RESCALE_NORMAL, B.GL_POINT_SMOOTH, B.GL_POINT_SPRITE, B.GL_POLYGON_OFFSET_POINT,
        B.GL_POLYGON_OFFSET_LINE, B.GL_POLYGON_OFFSET_FILL, B.GL_POLYGON_SMOOTH, B.GL_POLYGON_STIPPLE,
        B.GL_SCISSOR_TEST, B.GL_STENCIL_TEST, B.GL_MULTISAMPLE, B.GL_SAMPLE_ALPHA_TO_COVERAGE,
        B.GL_SAMPLE_COVERAGE, B.GL_PROGRAM_POINT_SIZE, B.GL_FRAMEBUFFER_SRGB))
    _unit_caps(B.GL_ENABLE_BIT)
    _caps(B.GL_ENABLE_BIT, _LIGHTS + (B.GL_COLOR_SUM, B.GL_PRIMITIVE_RESTART), restore=False)

    # GL_COLOR_BUFFER_BIT
    register_attr(B.GL_COLOR_BUFFER_BIT, "clear color", _ctx, "clear_color")
    for a in ("color_mask", "alpha_func", "alpha_ref", "src_rgb", "dst_rgb", "src_a", "dst_a", "eq_rgb", "eq_a",
              "color", "color_unclamped"):
        register_attr(B.GL_COLOR_BUFFER_BIT, a, _blend, a)
    register_field(B.GL_COLOR_BUFFER_BIT, "draw buffer", _draw_buffer_get, _draw_buffer_set)
    _caps(B.GL_COLOR_BUFFER_BIT, (B.GL_ALPHA_TEST, B.GL_BLEND, B.GL_COLOR_LOGIC_OP, B.GL_DITHER,
                                  B.GL_FRAMEBUFFER_SRGB))

    # GL_HINT_BIT
    for t in _HINTS_RESTORED:
        register_field(B.GL_HINT_BIT, f"hint 0x{t:04X}", lambda ctx, t=t: _hint_get(ctx, t),
                       lambda ctx, m, t=t: _hint_set(ctx, t, m))
    for t in _HINTS_FLAGGED:
        register_field(B.GL_HINT_BIT, f"hint 0x{t:04X}", lambda ctx, t=t: _hint_get(ctx, t), None)

    # GL_EVAL_BIT (evaluators are not modelled: only their GL_AUTO_NORMAL enable)
    _caps(B.GL_EVAL_BIT, (B.GL_AUTO_NORMAL,))

    # GL_LIST_BIT
    register_field(B.GL_LIST_BIT, "base", lambda ctx: ctx.lists.base, lambda ctx, b: setattr(ctx.lists, "base", b))

    # GL_SCISSOR_BIT
    register_attr(B.GL_SCISSOR_BIT, "box", _geom, "scissor")
    _caps(B.GL_SCISSOR_BIT, (B.GL_SCISSOR_TEST,))

    # GL_MULTISAMPLE_BIT (single-sample targets: the enables only)
    _caps(B.GL_MULTISAMPLE_BIT, (B.GL_MULTISAMPLE, B.GL_SAMPLE_COVERAGE, B.GL_SAMPLE_ALPHA_TO_COVERAGE))

    # GL_TEXTURE_BIT
    _unit_caps(B.GL_TEXTURE_BIT)  # FixedFuncUnit[].Enabled / TexGenEnabled
    register_field(B.GL_TEXTURE_BIT, "texture state", _texture_save, _texture_restore)

    # client: GL_CLIENT_PIXEL_STORE_BIT (copy_pixelstore: not the compressed-block parameters)
    _store_fields = ("swap_bytes", "lsb_first", "row_length", "skip_rows", "skip_pixels", "alignment",
                     "image_height", "skip_images", "invert")
    for which in ("pack", "unpack"):
        for a in _store_fields:
            register_field(B.GL_CLIENT_PIXEL_STORE_BIT, f"{which} {a}",
                           lambda ctx, w=which, a=a: getattr(getattr(ctx, w), a),
                           lambda ctx, v, w=which, a=a: setattr(getattr(ctx, w), a, v), client=True)

    # client: GL_CLIENT_VERTEX_ARRAY_BIT (the arrays, client active texture, buffer bindings, restart)
    register_field(B.GL_CLIENT_VERTEX_ARRAY_BIT, "arrays", _arrays_save, _arrays_restore, client=True)
    for target in (B.GL_ARRAY_BUFFER, B.GL_ELEMENT_ARRAY_BUFFER):
        save, restore = _binding_field(target)
        register_field(B.GL_CLIENT_VERTEX_ARRAY_BIT, f"binding 0x{target:04X}", save, restore, client=True)
    _caps_client_restart()


def _caps_client_restart() -> None:
    from .state_calls import OTHER_CAPS

    if E.GL_PRIMITIVE_RESTART in OTHER_CAPS:
        register_field(E.GL_CLIENT_VERTEX_ARRAY_BIT, "primitive restart",
                       lambda ctx: _cap_get(ctx, E.GL_PRIMITIVE_RESTART),
                       lambda ctx, v: _cap_set(ctx, E.GL_PRIMITIVE_RESTART, v), client=True)


def _register_queries() -> None:
    from . import queries

    queries.register(E.GL_MAX_ATTRIB_STACK_DEPTH, lambda ctx: [MAX_ATTRIB_STACK_DEPTH])
    queries.register(E.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, lambda ctx: [MAX_CLIENT_ATTRIB_STACK_DEPTH])
    queries.register(E.GL_ATTRIB_STACK_DEPTH, lambda ctx: [len(_stacks(ctx).server)])
    queries.register(E.GL_CLIENT_ATTRIB_STACK_DEPTH, lambda ctx: [len(_stacks(ctx).client)])


_register_builtin()
_register_queries()
