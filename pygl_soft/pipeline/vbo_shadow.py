"""Mesa's vbo copy of the current attributes, replayed over the call log, as the pixel rectangles see it.

glBitmap, glDrawPixels and glCopyPixels run the current fixed-function
fragment shader behind a vertex shader that writes only the position, the
colour and texture coordinate 0 (:mod:`.pixelrect`). Whether that shader
reads a unit's coordinate (and the secondary colour) as a varying or as the
constant current value depends on the last draw's vertex format
(``VertexProgram._VaryingInputs``, ``filter_fp_input_mask``), and the
constant is ``ctx->Current`` as Mesa's vbo module has copied it so far,
lazily (``vbo_exec_api.c``, ``FLUSH_UPDATE_CURRENT``). :class:`_VboShadow`
replays those flush rules over the context's call log.
"""
from __future__ import annotations

from dataclasses import dataclass, field
import re
import struct
import weakref

import numpy as np

from ..core import enums as E

F32 = np.float32

__all__ = ["UNKNOWN", "track_current", "note_draw", "current_texcoord", "current_secondary", "secondary_mode",
           "reads_varying"]



class _Unknown:
    """A value the call log does not tell (a display list or glArrayElement set it)."""

    def __repr__(self):
        return "unknown"


UNKNOWN = _Unknown()
_DEFAULT_TC = (0.0, 0.0, 0.0, 1.0)
_TC_CALL = re.compile(r"gl(Multi)?TexCoord([1-4])[sifd](v)?(ARB)?$")
_ATTR_CALL = re.compile(r"gl(Color[34]|SecondaryColor3|Normal3|FogCoord|Material|EdgeFlag|VertexAttrib|Index"
                        r"|Vertex[234])")
_DRAW_CALL = re.compile(r"gl(Multi)?Draw(Arrays|Elements|RangeElements)")
#: glGet pnames with ``extra_flush_current`` (get_hash_params.py)
_FLUSH_PNAMES = {E.GL_CURRENT_COLOR, E.GL_CURRENT_INDEX, E.GL_CURRENT_NORMAL, E.GL_CURRENT_TEXTURE_COORDS,
                 E.GL_EDGE_FLAG, E.GL_CURRENT_SECONDARY_COLOR, E.GL_CURRENT_FOG_COORD}
_NO_FLUSH = ("glGet", "glIs", "glFlush", "glFinish")


@dataclass
class _VboShadow:
    """Mesa's vbo exec buffer replayed over the call log: when glTexCoord reaches ``ctx->Current``, and
    which attributes the last immediate-mode draw carried (``_VaryingInputs``).

    ``vbo_exec_api.c``: an attribute call (glTexCoord, glColor, ... inside
    glBegin/glEnd or not) writes the exec vertex and sets
    FLUSH_UPDATE_CURRENT (``upd``); a new attribute joins the vertex format
    (``fmt``), drawing the vertices held first (``vbo_exec_wrap_upgrade_vertex``);
    glEnd holds the primitive and sets FLUSH_STORED_VERTICES (``stored``).
    ``FLUSH_VERTICES`` (state calls, glBitmap, glDrawPixels ...) acts only with
    FLUSH_STORED_VERTICES set: it draws what is held, copies the exec values
    into ``ctx->Current`` and resets the format; ``FLUSH_CURRENT`` (glRasterPos
    after its FLUSH_VERTICES, glCallList, glGet of a current value, glPushAttrib
    / glPopAttrib of GL_CURRENT_BIT) copies them with FLUSH_UPDATE_CURRENT set
    and leaves NeedFlush = ~FLUSH_UPDATE_CURRENT, so the next FLUSH_VERTICES
    copies and resets again; a draw's FLUSH_FOR_DRAW flushes with whichever
    flags are set; glBegin copies and resets when the format has attributes
    but no position. Measured (tests/test_pixelrect_textured.py): glRasterPos,
    glTexCoord(B), glBitmap samples B; glRasterPos, glClear, glTexCoord(B),
    glBitmap samples the old value; a glColor after a glEnd, then glRasterPos:
    the next quad's vertices carry neither (its texture coordinate is a
    constant for the bitmaps after it). glCallList runs the list's commands
    through the shadow (:meth:`call_lists`); calls compiled with GL_COMPILE
    are logged but not run.
    """

    log: list | None = None
    pos: int = 0
    stored: bool = False
    upd: bool = False
    fmt: set = field(default_factory=set)  # attribute kinds of the exec vertex ("pos", "color", ("tc", u) ...)
    verts: int = 0  # vertices held (glEnd keeps them until a flush)
    inside: bool = False
    exec_tc: dict = field(default_factory=dict)  # unit -> value (or UNKNOWN) in the exec vertex
    current: dict = field(default_factory=dict)  # unit -> ctx->Current.Attrib[TEXu] (default: (0, 0, 0, 1))
    stack: list = field(default_factory=list)  # glPushAttrib: saved current (or None)
    client_stack: list = field(default_factory=list)  # glPushClientAttrib masks
    #: the last immediate-mode draw (or VAO reset): ((colour, units), log index)
    last_draw: tuple | None = None
    compiling: bool = False
    #: glSecondaryColor: the log index of the last call, of the one in the exec vertex, of the one copied
    #: into the context (-2: not known)
    sec_set: int = -1
    sec_exec: int | None = None
    sec_copied: int = -1
    last_entry: object = None  # the log entry it saw last
    list_base: int = 0  # glListBase

    def clone(self) -> "_VboShadow":
        return _VboShadow(None, 0, self.stored, self.upd, set(self.fmt), self.verts, self.inside, dict(self.exec_tc),
                          dict(self.current), list(self.stack), list(self.client_stack), self.last_draw,
                          self.compiling, self.sec_set, self.sec_exec, self.sec_copied, None, self.list_base)

    def _copy(self):
        self.current.update(self.exec_tc)
        if self.sec_exec is not None:
            self.sec_copied = self.sec_exec

    def _reset(self):
        self.fmt = set()
        self.exec_tc = {}
        self.sec_exec = None

    def _draw(self, index):
        if self.verts:
            self.last_draw = (("color" in self.fmt, frozenset(k[1] for k in self.fmt if isinstance(k, tuple))),
                              index, "Second" in self.fmt)
            self.verts = 0

    def flush_vertices(self, index):
        if self.stored:
            self._draw(index)
            if self.fmt:
                self._copy()
                self._reset()
            self.stored = self.upd = False

    def flush_current(self):
        if self.upd:
            self._copy()
            self.upd = False
            self.stored = True

    def call_lists(self, ctx, name, args, index, depth) -> None:
        """Run the called lists' operations through the shadow (pygl_soft's compiled lists, core/list_calls.py).

        A vertex list (a run of glBegin ... glEnd) draws and copies its last attribute values straight into
        ``ctx->Current`` (``playback_copy_to_current``); the other commands run as they would outside a list
        (measured: a glTexCoord alone in a list is not in the context at the next glBitmap, a quad's last one
        is).
        """
        from ..core import list_calls as L

        lists = getattr(ctx, "lists", None)
        if lists is None or depth >= L.MAX_LIST_NESTING:
            return
        try:
            if name == "glCallList":
                names = [_int(args[0]) or 0]
            else:
                n, type_, data = L._call_lists_args(args)
                names = L._list_names(n, type_, data, self.list_base) if n > 0 and data is not None else []
        except (TypeError, ValueError, KeyError):
            return
        for list_name in names:
            dl = lists.table.get(list_name) if list_name else None
            if dl is None:
                continue
            for kind, item in _list_program(dl):
                if kind == "node":
                    self._vertex_list(item, index)
                else:
                    self._list_op(ctx, item, index, depth)

    def _list_op(self, ctx, op, index, depth) -> None:
        from ..core import list_calls as L

        if isinstance(op, L._CallList):
            self.flush_current()
            self.call_lists(ctx, "glCallList", (op.name,), index, depth + 1)
        elif isinstance(op, L._CallLists):
            self.flush_current()
            self.call_lists(ctx, "glCallLists", (op.n, op.type, op.data), index, depth + 1)
        elif isinstance(op, L._ArrayElement):
            self.step(ctx, "glArrayElement", (), index)
        elif isinstance(op, L._Vertices):
            self.flush_vertices(index)
            self.last_draw = ((op.col is not None, frozenset(op.units)), index, "secondary" in op.extras)
        elif isinstance(op, L._Call):
            self.step(ctx, L._op_name(op), op.args, index)
        elif not isinstance(op, L._Error):
            self.flush_vertices(index)  # glBitmap and the other compiled commands

    def _vertex_list(self, node, index) -> None:
        """A compiled vertex list (:func:`_list_program`'s summary): FLUSH_FOR_DRAW, its draw, its current
        values copied to the context."""
        varying, sec, tcs, sets_sec = node
        if self.stored:
            self.flush_vertices(index)
        elif self.upd:
            self.flush_current()
        self.last_draw = (varying, index, sec)
        self.current.update(tcs)
        if sets_sec:
            self.sec_set = self.sec_copied = index

    def _attribute(self, kind, index):
        if kind not in self.fmt and not self.inside:
            # vbo_exec_wrap_upgrade_vertex: the held vertices are drawn in the old format; with more
            # than 8 of them the attributes given outside glBegin/glEnd are isolated (copied, reset)
            held = self.verts
            self._draw(index)
            if held > 8 and self.fmt:
                self._copy()
                self._reset()
        self.fmt.add(kind)
        self.upd = True

    def step(self, ctx, name: str, args, index: int) -> None:
        if self.compiling:  # GL_COMPILE: the calls are logged, not executed
            if name == "glEndList":
                self.compiling = False
            return
        if name == "glNewList":
            self.compiling = bool(args) and _int(args[-1]) == E.GL_COMPILE
            return
        kind = _KINDS.get(name)
        if kind is None:
            kind = _KINDS[name] = _kind(name)
        if kind == "vertex":
            if self.inside:
                self.fmt.add("pos")
                self.verts += 1
            return
        if kind == "attr":
            self._attribute("color" if name.startswith("glColor") else name[2:8], index)
            if name.startswith("glSecondaryColor"):
                self.sec_set = self.sec_exec = index
            return
        if kind == "tc":
            m = _TC_CALL.match(name)
            vals = _flat(args)
            unit = 0
            if m.group(1):
                unit, vals = int(vals[0]) - E.GL_TEXTURE0, vals[1:]
            n = int(m.group(2))
            given = [float(x) for x in vals[:n]] + list(_DEFAULT_TC[n:])
            try:
                value = struct.unpack("4f", struct.pack("4f", *given))  # rounded to float
            except OverflowError:  # glTexCoord*d past the float range: +-inf, as the C cast
                with np.errstate(all="ignore"):
                    value = tuple(float(x) for x in np.array(given, np.float64).astype(F32))
            self._attribute(("tc", unit), index)
            self.exec_tc[unit] = value
            return
        if name == "glArrayElement":
            self.exec_tc = {u: UNKNOWN for u in range(8)}
            self.sec_set = self.sec_exec = index  # its value: pygl_soft's current one (not checked)
            self.fmt |= {"pos", "unknown"}
            self.upd = True
            if self.inside:
                self.verts += 1
            return
        if name == "glBegin":
            if self.fmt and "pos" not in self.fmt:
                self._copy()
                self._reset()
                self.stored = self.upd = False
            self.inside = True
            return
        if name == "glEnd":
            self.inside = False
            self.stored = True
            return
        if name.startswith(("glRasterPos", "glWindowPos")):
            self.flush_vertices(index)
            self.flush_current()
            return
        if name in ("glCallList", "glCallLists"):
            self.flush_current()  # _mesa_CallList(s): FLUSH_CURRENT, then the list's commands
            self.call_lists(ctx, name, args, index, 0)
            return
        if name == "glListBase":
            self.list_base = _int(args[0]) or 0 if args else 0
            return
        if _DRAW_CALL.match(name):
            if self.stored:
                self.flush_vertices(index)
            elif self.upd:
                self.flush_current()
            return
        if name == "glPushAttrib":
            mask = _int(args[0]) if args else 0
            if mask is None or mask & (E.GL_CURRENT_BIT | 0x40):  # CURRENT or LIGHTING: FLUSH_CURRENT
                self.flush_current()
            self.stack.append(dict(self.current) if mask is None or mask & E.GL_CURRENT_BIT else None)
            return
        if name == "glPopAttrib":
            self.flush_vertices(index)
            saved = self.stack.pop() if self.stack else None
            if saved is not None:
                self.flush_current()
                self.current = saved
                self.sec_copied = -2
            return
        if name == "glPushClientAttrib":
            self.client_stack.append(_int(args[0]) if args else 0)
            return
        if name in ("glPopClientAttrib", "glBindVertexArray"):
            self.flush_vertices(index)
            mask = (self.client_stack.pop() if self.client_stack else 0) if name == "glPopClientAttrib" else None
            if mask is None or mask & E.GL_CLIENT_VERTEX_ARRAY_BIT:
                # _mesa_set_draw_vao(ctx, ctx->Array._EmptyVAO, 0): no input varies until the next draw
                self.last_draw = ((False, frozenset()), index, False)
            return
        if name.startswith("glGet") and args and _int(args[0]) in _FLUSH_PNAMES:
            self.flush_current()
            return
        if name.startswith(_NO_FLUSH) or name == "glGetError":
            if name in ("glFlush", "glFinish"):
                self.flush_vertices(index)
            return
        self.flush_vertices(index)


_KINDS: dict = {}


def _kind(name: str) -> str:
    """How the shadow treats an entry point: "tc", "vertex", "attr" or "other" (cached per name)."""
    if _TC_CALL.match(name):
        return "tc"
    if _ATTR_CALL.match(name):
        return "vertex" if name.startswith("glVertex") else "attr"
    return "other"


def _flat(args) -> list:
    out = []
    for a in args:
        if isinstance(a, (list, tuple, np.ndarray)):
            out.extend(np.asarray(a, dtype=np.float64).ravel().tolist())
        else:
            out.append(a)
    return out


def _int(v):
    try:
        return int(v)
    except (TypeError, ValueError):
        return None


_PROGRAMS = weakref.WeakKeyDictionary()


def _list_program(dl) -> list:
    """A display list as the shadow runs it: ("node", summary) per vertex list, ("op", op) for the rest.

    Cached per list (while its operations stay the same): a vertex list's summary is its vertex format
    ((colour, units), secondary), its last texture coordinates and whether it sets a secondary colour.
    """
    from ..core import list_calls as L

    key = (len(dl.ops), id(dl.ops[-1]) if dl.ops else None)
    hit = _PROGRAMS.get(dl)
    if hit is not None and hit[0] == key:
        return hit[1]
    program = []
    for run in L._vertex_runs(dl.ops):
        if any(L._op_name(op) == "glBegin" for op in run):
            node = _VboShadow()
            for op in run:
                node.step(None, L._op_name(op), op.args, 0)
            units = frozenset(k[1] for k in node.fmt if isinstance(k, tuple))
            program.append(("node", (("color" in node.fmt, units), "Second" in node.fmt, dict(node.exec_tc),
                                     node.sec_exec is not None)))
        else:
            program.extend(("op", op) for op in run)
    _PROGRAMS[dl] = (key, program)
    return program


def _in_list(ctx) -> bool:
    lists = getattr(ctx, "lists", None)
    return lists is not None and bool(lists.replaying or lists.current is not None)


def track_current(ctx) -> None:
    """Advance the context's :class:`_VboShadow` over the calls logged so far (from glRasterPos / glWindowPos:
    outside a display list the call log is the context's own, which the shadow keeps hold of)."""
    if not _in_list(ctx) or getattr(ctx.ff, "vbo_shadow", None) is not None:
        _shadow(ctx)


def _shadow(ctx):
    """The context's :class:`_VboShadow`, advanced over the calls logged since it last looked (or UNKNOWN)."""
    m = getattr(ctx.ff, "vbo_shadow", None)
    in_list = _in_list(ctx)
    if m is None:
        if in_list:
            return UNKNOWN  # the log glCallList swapped out is out of reach
        m = ctx.ff.vbo_shadow = _VboShadow(log=ctx.call_log)
    log = ctx.call_log
    if log is not m.log and not in_list:
        m.log, m.pos = log, 0  # a new log (the old one was replaced): go on from here
    main = m.log
    pos = min(m.pos, len(main))
    if pos and main[pos - 1] is not m.last_entry:
        # a call that raised was dropped from the log after the shadow saw it (the entry wrapper pops it):
        # go on from where it stood, or from the first call after what the shadow saw last
        back = range(pos - 1, max(pos - 65, -1), -1)
        found = next((i + 1 for i in back if main[i] is m.last_entry), None)
        pos = found if found is not None else max(0, min(m.pos - 1, len(main)))
    for i in range(pos, len(main)):
        name, args = main[i]
        m.step(ctx, name, args, i)
    m.pos = len(main)
    m.last_entry = main[-1] if main else None
    if log is main:
        return m
    # inside a display list's replay: its calls so far run through the log that glCallList swapped in
    view = m.clone()
    for name, args in log:
        view.step(ctx, name, args, m.pos)
    return view


def note_draw(ctx, varying) -> None:
    """pipeline/draw.py ``prepare``: a draw with this vertex format (None: every attribute) happens now.

    Immediate-mode draws are the shadow's to time (it supersedes these notes); for array draws the
    secondary colour array's state is noted with it.
    """
    m = _shadow(ctx)
    arrays = getattr(ctx, "arrays", None)
    sec = varying is None or bool(arrays is not None and arrays.secondary_color.enabled)
    ctx.ff.vp_note = (varying, m.pos if m is not UNKNOWN else None, sec)


def current_texcoord(ctx, unit: int):
    """``ctx->Current.Attrib[VERT_ATTRIB_TEX0 + unit]`` as Mesa holds it now, or :data:`UNKNOWN`.

    Cross-checked with pygl_soft's current value: where the shadow's exec value
    differs from it, something the log does not show set it (UNKNOWN).
    """
    m = _shadow(ctx)
    if m is UNKNOWN:
        return UNKNOWN
    latest = np.asarray(ctx.ff.texcoord[unit], F32)
    ex = m.exec_tc.get(unit)
    cur = m.current.get(unit, _DEFAULT_TC)
    same = lambda v: v is not UNKNOWN and np.array_equal(np.asarray(v, F32).view(np.uint32),  # noqa: E731
                                                          latest.view(np.uint32))
    if ex is not None:
        if not same(ex):
            return UNKNOWN
    elif not same(cur):
        return UNKNOWN
    return cur if cur is UNKNOWN else np.asarray(cur, F32)


def _texmat_on(ctx, unit: int) -> bool:
    """``Texture._TexMatEnabled`` for ``unit``: its texture matrix is not the identity."""
    from .matrices import DIRTY
    from .validate import IDENTITY_TYPE

    stack = ctx.ff.matrices.texture_if_any(unit)
    if stack is None:
        return False
    if stack.top.flags & DIRTY:
        stack.top.analyse()
    return stack.top.type != IDENTITY_TYPE


def _last_draw(ctx):
    """(varying, secondary): ``VertexProgram._VaryingInputs`` as (colour, units) (None: every input) and
    whether it holds the secondary colour, from the later of the last immediate-mode draw the shadow saw
    and the last draw pipeline/draw.py noted (arrays, display lists)."""
    m = _shadow(ctx)
    note = getattr(ctx.ff, "vp_note", None)
    imm = m.last_draw if m is not UNKNOWN else None
    # a draw noted before the shadow existed (in a display list run first) precedes all it saw
    if imm is None or (note is not None and (-1 if note[1] is None else note[1]) > imm[1]):
        return (note[0], note[2]) if note is not None else ((False, frozenset()), False)
    return imm[0], imm[2]


def _vp_inputs(ctx):
    return _last_draw(ctx)[0]


def secondary_mode(ctx, what: str):
    """The colour sum a bitmap's fragment program does: None, ``"zero"`` or ``"const"``.

    ``emit_instructions`` adds the secondary colour with GL_COLOR_SUM (or separate specular lighting):
    a varying one (lighting with separate specular, or a last draw that carried it) is the draw module's
    zero here, a constant one ``ctx->Current``'s, clamped (``STATE_CURRENT_ATTRIB_MAYBE_VP_CLAMPED``).
    glDrawPixels and glCopyPixels set ``_mesa_set_vp_override``: every input varies, it adds zero
    (measured, with the units 1..7 reading zeros for the same reason).
    """
    en = ctx.ff.enables
    lit = E.GL_LIGHTING in en
    if E.GL_COLOR_SUM not in en or lit or what != "glBitmap":
        return None
    return "zero" if _last_draw(ctx)[1] else "const"


def current_secondary(ctx):
    """``ctx->Current.Attrib[COLOR1]`` clamped, or raises when the vbo has not copied the last glSecondaryColor."""
    from .fragstate import fragment_state

    m = _shadow(ctx)
    if m is UNKNOWN or m.sec_copied != m.sec_set:
        raise NotImplementedError("glBitmap with GL_COLOR_SUM: the secondary colour in Mesa's context is an "
                                  "older one (the vbo has not copied the last glSecondaryColor yet); not modelled")
    sec = np.clip(np.asarray(fragment_state(ctx).secondary, F32), F32(0), F32(1)).astype(F32)
    if np.isnan(sec).any():
        raise NotImplementedError("glBitmap with GL_COLOR_SUM and a NaN secondary colour is not modelled")
    return sec


def reads_varying(ctx, unit: int) -> bool:
    """``filter_fp_input_mask``: whether the fragment program reads unit's coordinate as a varying.

    It does when the last draw's vertices carried it (:func:`_vp_inputs`;
    nothing drawn yet: none), with texgen or a texture matrix on the unit, or
    with GL_POINT_SPRITE on.
    """
    from .texgen import texgen_units

    vp = _vp_inputs(ctx)
    if vp is None or unit in vp[1] or E.GL_POINT_SPRITE in ctx.ff.enables:
        return True
    tg = texgen_units(ctx)
    return (unit < len(tg) and bool(tg[unit].enabled)) or _texmat_on(ctx, unit)
