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

Which calls flush is Mesa 22.3's rule per entry point (``_RULES``, one dict
lookup per logged call; measured: tests/test_pixelrect_textured.py
``test_state_call_flush``): a setter that compares returns before
FLUSH_VERTICES for the value it holds already, and validates before
flushing (glEnable / glDisable, glBindTexture, glActiveTexture, glTexEnv
MODE / COLOR / COMBINE_* / *_SCALE, glTexParameter, glDepthFunc, glDepthMask,
glColorMask, glShadeModel, glLineWidth, glPointSize, glCullFace, glFrontFace,
glPolygonMode, glPolygonOffset, glLogicOp, glAlphaFunc, glBlendFunc(Separate),
glHint, glFog, glLight (colours, spot exponent / cutoff, attenuation),
glLightModel, glColorMaterial, glTexGen mode, glViewport, glPixelZoom,
glMultMatrix of the identity, glPopMatrix of an unchanged matrix); some
never flush (glMatrixMode, glPushMatrix, glPixelStore, glClearColor /
Depth / Stencil, glClientActiveTexture, glEnable/DisableClientState, the
array pointers, glGenTextures, glBindBuffer; glColor / glMaterial outside
glBegin are vbo attributes); glGenLists, glLoadIdentity, glTranslate /
glRotate / glScale (by zero too), glTexEnv GL_SRCn / GL_OPERANDn (no
comparison) always flush, glGetMaterial flushes and copies the current
values. The values compared are the ones the call log set (``vals``; absent:
the GL default), restored by glPopAttrib for its groups. glNewList copies
the current values (``FLUSH_CURRENT``), glEndList flushes (dlist.c).

Approximations left (each a flush where Mesa might skip it, or a skip where it
might flush): glLoadMatrix flushes even when the matrix is the current one;
glPopMatrix flushes when a matrix call came since its glPushMatrix (Mesa: when
the matrix differs, so not after glTranslate(0, 0, 0) alone); glLight
GL_POSITION / GL_SPOT_DIRECTION, the texgen planes and glClipPlane (compared in
eye space), glScissor (its initial box is the drawable's), GL_TEXTURE_BORDER_COLOR,
integer colours (glFogiv, glLightiv, glLightModeliv) and every entry point
``_RULES`` does not name (among them setters Mesa compares that the shadow
does not track: glStencilFunc / Op / Mask, glBlendColor, glBlendEquation,
glLineStipple, glPointParameter, glPixelTransfer, glDepthRange) always
flush; a call with an invalid value is a flush unless its rule validates it (glEnable's capability, glDepthFunc, glShadeModel,
glCullFace, glFrontFace, glLogicOp, glAlphaFunc's function, glHint's mode,
glPolygonMode, glActiveTexture, glLineWidth / glPointSize, glViewport's size);
glPopAttrib(GL_TEXTURE_BIT) restores the tracked parameters of every texture
(Mesa: of the bound ones); a call log replaced under the shadow leaves its
values as they were.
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
    ``FLUSH_VERTICES`` (glBitmap, glDrawPixels, a state call that changes the
    state: :data:`_RULES`) acts only with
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
    #: the state values Mesa's setters compare, as the call log set them (absent: the default; see _RULES)
    vals: dict = field(default_factory=dict)
    mstack: dict = field(default_factory=dict)  # matrix stack -> per glPushMatrix level: changed since
    vstack: list = field(default_factory=list)  # glPushAttrib: (mask, vals)
    last_name: str = ""

    def clone(self) -> "_VboShadow":
        return _VboShadow(None, 0, self.stored, self.upd, set(self.fmt), self.verts, self.inside, dict(self.exec_tc),
                          dict(self.current), list(self.stack), list(self.client_stack), self.last_draw,
                          self.compiling, self.sec_set, self.sec_exec, self.sec_copied, None, self.list_base,
                          dict(self.vals), {k: list(v) for k, v in self.mstack.items()}, list(self.vstack),
                          self.last_name)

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
                self.flush_vertices(index)  # _mesa_EndList: FLUSH_VERTICES
            return
        if name == "glNewList":
            self.flush_current()  # _mesa_NewList: FLUSH_CURRENT
            self.compiling = bool(args) and _int(args[-1]) == E.GL_COMPILE
            return
        self.last_name = name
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
            self.vstack.append((E.GL_ALL_ATTRIB_BITS if mask is None else mask, dict(self.vals)))
            return
        if name == "glPopAttrib":
            self.flush_vertices(index)
            if self.vstack:
                _pop_values(self, *self.vstack.pop())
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
        rule = _RULES.get(name)
        if rule is not None:
            try:
                decision = rule(self, ctx, args)
            except (TypeError, ValueError, IndexError):
                decision = _FLUSH  # arguments the rule cannot read: flush, as before
            if decision:
                self.flush_vertices(index)
                if decision == _FLUSH_CUR:
                    self.flush_current()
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
    if name.endswith("Pointer"):
        return "other"  # glEdgeFlagPointer, glFogCoordPointer ...: array state, not vbo attributes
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


# ---------------------------------------------------------------------------------------------------------------
# Which calls FLUSH_VERTICES (measured: tests/test_pixelrect_textured.py test_state_call_flush)
#
# Mesa 22.3's setters compare the new value with the current one and return before FLUSH_VERTICES when they are
# equal, and validate before flushing; some never flush at all. The shadow keeps, per piece of state these
# setters compare, the value the call log last gave it (``_VboShadow.vals``; absent: the GL default), so the
# decision is the one Mesa took at the call, whenever the shadow replays it.

_KEEP, _FLUSH, _FLUSH_CUR = 0, 1, 2
_MISSING = object()
_GEN_CAPS = range(0x0C60, 0x0C64)  # GL_TEXTURE_GEN_S .. Q: per texture unit, as the target enables


def _f(values) -> tuple:
    """Arguments as the float32 values Mesa compares (a scalar or a sequence)."""
    return tuple(float(F32(v)) for v in _flat(values if isinstance(values, (list, tuple)) else [values]))


def _bits(values) -> bytes:
    return np.asarray(_flat(values), F32).tobytes()


def _change(sh, key, value, default, valid=True) -> int:
    """``if (current == value) return; validate; FLUSH_VERTICES; current = value`` on the tracked value."""
    old = sh.vals.get(key, _MISSING)
    if old is _MISSING:
        old = default
    if old == value:
        return _KEEP
    if not valid:
        return _KEEP  # the error is recorded before the flush
    sh.vals[key] = value
    return _FLUSH


def _unit(sh) -> int:
    return sh.vals.get(("active",), 0)


def _enable(on):
    def rule(sh, ctx, args):
        from ..core import state_calls as S

        cap = _int(args[0]) if args else None
        if cap is None:
            return _FLUSH
        per_unit = cap in S.TEXTURE_TARGET_CAPS or cap in _GEN_CAPS
        known = per_unit or cap in S.OTHER_CAPS or cap in S.DEFAULT_ON
        key = ("en", cap, _unit(sh)) if per_unit else ("en", cap)
        d = _change(sh, key, on, cap in S.DEFAULT_ON, known)  # an unknown cap: INVALID_ENUM, no flush (measured)
        # enable.c GL_COLOR_MATERIAL: FLUSH_VERTICES, then FLUSH_CURRENT
        return _FLUSH_CUR if d and cap == E.GL_COLOR_MATERIAL else d
    return rule


def _bind_texture(sh, ctx, args):
    target, name = _int(args[0]), _int(args[1])
    return _change(sh, ("tex", _unit(sh), target), name, 0)


def _active_texture(sh, ctx, args):
    unit = (_int(args[0]) or 0) - E.GL_TEXTURE0
    return _change(sh, ("active",), unit, 0, 0 <= unit < 32)  # texstate.c: compared, then validated


#: texenv.c's initial values (GL_TEXTURE_ENV), per pname
_ENV_DEFAULTS = {
    E.GL_TEXTURE_ENV_MODE: (float(E.GL_MODULATE),), 0x2201: (0.0,) * 4,  # GL_TEXTURE_ENV_COLOR
    E.GL_COMBINE_RGB: (float(E.GL_MODULATE),), 0x8572: (float(E.GL_MODULATE),),  # GL_COMBINE_ALPHA
    # GL_SRCn_* / GL_OPERANDn_*: set_combiner_source / _operand flush without comparing (measured)
    E.GL_RGB_SCALE: (1.0,), 0x0D1C: (1.0,),  # GL_ALPHA_SCALE
}


def _tex_env(sh, ctx, args):
    target, pname = _int(args[0]), _int(args[1])
    value = _f(list(args[2:]))
    if target == E.GL_TEXTURE_ENV and pname in _ENV_DEFAULTS:
        if pname == E.GL_TEXTURE_ENV_MODE and value == (float(0x8062),):
            value = (float(E.GL_REPLACE),)  # set_env_mode: GL_REPLACE_EXT is GL_REPLACE
        return _change(sh, ("env", _unit(sh), pname), value[:len(_ENV_DEFAULTS[pname])], _ENV_DEFAULTS[pname])
    if target == E.GL_TEXTURE_FILTER_CONTROL and pname == E.GL_TEXTURE_LOD_BIAS:
        return _change(sh, ("env", _unit(sh), pname), value[:1], (0.0,))
    if target == 0x8861 and pname == E.GL_COORD_REPLACE:  # GL_POINT_SPRITE: a bit per unit
        return _change(sh, ("env", _unit(sh), pname), bool(value and value[0]), False)
    return _FLUSH


def _tex_param_table(rect: bool) -> dict:
    """texobj.c ``_mesa_initialize_texture_object``'s sampler defaults (GL_TEXTURE_RECTANGLE's differ)."""
    return {
        E.GL_TEXTURE_MIN_FILTER: float(E.GL_LINEAR if rect else E.GL_NEAREST_MIPMAP_LINEAR),
        E.GL_TEXTURE_MAG_FILTER: float(E.GL_LINEAR),
        E.GL_TEXTURE_WRAP_S: float(E.GL_CLAMP_TO_EDGE if rect else E.GL_REPEAT),
        E.GL_TEXTURE_WRAP_T: float(E.GL_CLAMP_TO_EDGE if rect else E.GL_REPEAT),
        0x8072: float(E.GL_CLAMP_TO_EDGE if rect else E.GL_REPEAT),  # GL_TEXTURE_WRAP_R
        0x813C: 0.0, 0x813D: 1000.0, E.GL_TEXTURE_MIN_LOD: -1000.0, 0x813B: 1000.0,  # BASE/MAX_LEVEL, MIN/MAX_LOD
        E.GL_TEXTURE_LOD_BIAS: 0.0, 0x884C: float(E.GL_NONE), E.GL_TEXTURE_COMPARE_FUNC: float(E.GL_LEQUAL),
        E.GL_TEXTURE_MAX_ANISOTROPY: 1.0, E.GL_DEPTH_TEXTURE_MODE: float(E.GL_LUMINANCE),
        0x8E42: float(E.GL_RED), 0x8E43: float(E.GL_GREEN), 0x8E44: float(E.GL_BLUE), 0x8E45: float(E.GL_ALPHA),
    }


_TEX_PARAM_DEFAULTS = (_tex_param_table(False), _tex_param_table(True))


def _tex_param_default(target, pname):
    return _TEX_PARAM_DEFAULTS[target == E.GL_TEXTURE_RECTANGLE].get(pname)


def _tex_parameter(sh, ctx, args):
    target, pname = _int(args[0]), _int(args[1])
    default = _tex_param_default(target, pname)
    if default is None:
        # GL_TEXTURE_BORDER_COLOR (normalised from integers by the iv variants) and the rest: a flush
        return _FLUSH
    name = sh.vals.get(("tex", _unit(sh), target), 0)
    return _change(sh, ("tp", name, target, pname), _f(list(args[2:]))[:1], (default,))


def _scalar(key, default, valid=None, n=None):
    """A setter of one tracked value: ``args`` as float32 (``n``: how many), checked with ``valid``."""
    def rule(sh, ctx, args):
        value = _f(list(args))[:n]
        return _change(sh, (key,), value, default, valid is None or valid(value))
    return rule


def _flags(key, n):
    """glDepthMask / glColorMask: GLboolean flags, compared as booleans."""
    def rule(sh, ctx, args):
        return _change(sh, (key,), tuple(bool(v) for v in _flat(list(args))[:n]), (True,) * n)
    return rule


def _enum_in(*allowed):
    return lambda v: v[0] in {float(a) for a in allowed}


_FUNCS = range(0x0200, 0x0208)  # GL_NEVER .. GL_ALWAYS


def _alpha_func(sh, ctx, args):
    func, ref = _int(args[0]), float(F32(args[1]))
    return _change(sh, ("alpha",), (func, ref), (E.GL_ALWAYS, 0.0), func in _FUNCS)  # the unclamped ref


def _blend_func(sh, ctx, args):
    f = tuple(_int(a) for a in args)
    return _change(sh, ("blend",), f * 2 if len(f) == 2 else f, (E.GL_ONE, E.GL_ZERO) * 2)


def _hint(sh, ctx, args):
    target, mode = _int(args[0]), _int(args[1])
    if mode not in (E.GL_NICEST, E.GL_FASTEST, E.GL_DONT_CARE):
        return _KEEP  # hint.c validates the mode first: INVALID_ENUM, no flush
    return _change(sh, ("hint", target), mode, E.GL_DONT_CARE)


_FOG_DEFAULTS = {0x0B65: (float(0x0800),), 0x0B62: (1.0,), 0x0B63: (0.0,), 0x0B64: (1.0,),  # MODE DENSITY START END
                 E.GL_FOG_INDEX: (0.0,), 0x0B66: (0.0,) * 4, E.GL_FOG_COORD_SRC: (float(E.GL_FRAGMENT_DEPTH),)}


def _fog(sh, ctx, args):
    pname = _int(args[0])
    default = _FOG_DEFAULTS.get(pname)
    if default is None or (pname == 0x0B66 and sh.last_name.startswith("glFogi")):
        return _FLUSH  # an integer GL_FOG_COLOR is normalised: not tracked
    return _change(sh, ("fog", pname), _f(list(args[1:]))[:len(default)], default)


_LIGHT_DEFAULTS = {E.GL_AMBIENT: (0.0, 0.0, 0.0, 1.0), 0x1203: (0.0,), E.GL_SPOT_CUTOFF: (180.0,),
                   E.GL_CONSTANT_ATTENUATION: (1.0,), 0x1208: (0.0,), 0x1209: (0.0,)}


def _light(sh, ctx, args):
    light, pname = _int(args[0]), _int(args[1])
    if pname in (E.GL_DIFFUSE, E.GL_SPECULAR):
        default = (1.0,) * 4 if light == E.GL_LIGHT0 else (0.0, 0.0, 0.0, 1.0)
    else:
        default = _LIGHT_DEFAULTS.get(pname)
    if default is None or (len(default) == 4 and sh.last_name.startswith("glLighti")):
        return _FLUSH  # GL_POSITION / GL_SPOT_DIRECTION are compared in eye space: not tracked
    return _change(sh, ("light", light, pname), _f(list(args[2:]))[:len(default)], default)


_MODEL_DEFAULTS = {0x0B53: _f((0.2, 0.2, 0.2, 1.0)), 0x0B51: (False,), 0x0B52: (False,),  # AMBIENT LOCAL_VIEWER TWO_SIDE
                   E.GL_LIGHT_MODEL_COLOR_CONTROL: (float(E.GL_SINGLE_COLOR),)}


def _light_model(sh, ctx, args):
    pname = _int(args[0])
    default = _MODEL_DEFAULTS.get(pname)
    if default is None or (pname == 0x0B53 and sh.last_name.startswith("glLightModeli")):
        return _FLUSH
    value = _f(list(args[1:]))[:len(default)]
    if pname in (0x0B51, 0x0B52):
        value = (bool(value[0]),)  # light.c: compared as a boolean
    return _change(sh, ("lmodel", pname), value, default)


def _color_material(sh, ctx, args):
    d = _change(sh, ("colormat",), (_int(args[0]), _int(args[1])), (E.GL_FRONT_AND_BACK, E.GL_AMBIENT_AND_DIFFUSE))
    # light.c: with GL_COLOR_MATERIAL on, FLUSH_CURRENT after the flush
    return _FLUSH_CUR if d and sh.vals.get(("en", E.GL_COLOR_MATERIAL), False) else d


def _viewport(sh, ctx, args):
    x, y, w, h = (_int(a) for a in args[:4])
    win = getattr(ctx, "window", None) if ctx is not None else None
    default = (0.0, 0.0, float(getattr(win, "width", 0)), float(getattr(win, "height", 0)))
    # viewport.c: validated (negative sizes) before the comparison of the clamped values
    if w is None or h is None or w < 0 or h < 0:
        return _KEEP
    w, h = min(w, 16384), min(h, 16384)
    x, y = min(max(x, -32768), 32767), min(max(y, -32768), 32767)
    return _change(sh, ("viewport",), (float(x), float(y), float(w), float(h)), default)


def _polygon_mode(sh, ctx, args):
    face, mode = _int(args[0]), _int(args[1])
    front, back = sh.vals.get(("pmode",), (E.GL_FILL, E.GL_FILL))
    if face == E.GL_FRONT:
        new = (mode, back)
    elif face == E.GL_BACK:
        new = (front, mode)
    elif face == E.GL_FRONT_AND_BACK:
        new = (mode, mode)
    else:
        return _KEEP
    return _change(sh, ("pmode",), new, (E.GL_FILL, E.GL_FILL), mode in (E.GL_POINT, E.GL_LINE, E.GL_FILL))


def _tex_gen_mode(sh, ctx, args):
    coord, pname = _int(args[0]), _int(args[1])
    if pname != E.GL_TEXTURE_GEN_MODE:
        return _FLUSH  # the planes: compared in eye space (GL_EYE_PLANE), not tracked
    return _change(sh, ("tgen", _unit(sh), coord), _int(_flat(list(args[2:]))[0]), E.GL_EYE_LINEAR)


def _stack_id(sh):
    mode = sh.vals.get(("mmode",), E.GL_MODELVIEW)
    return (mode, _unit(sh)) if mode == E.GL_TEXTURE else mode


def _matrix_mode(sh, ctx, args):
    sh.vals[("mmode",)] = _int(args[0])  # matrix.c: never flushes, changed or not (measured)
    return _KEEP


def _push_matrix(sh, ctx, args):
    sh.mstack.setdefault(_stack_id(sh), []).append(False)  # push_matrix: no flush (measured)
    return _KEEP


def _pop_matrix(sh, ctx, args):
    levels = sh.mstack.get(_stack_id(sh))
    if not levels:
        return _KEEP  # stack underflow: an error, no flush
    changed = levels.pop()
    if changed and levels:
        levels[-1] = True
    # pop_matrix: FLUSH_VERTICES only when the popped matrix differs from the one below
    return _FLUSH if changed else _KEEP


def _matrix_op(sh, ctx, args):
    levels = sh.mstack.get(_stack_id(sh))
    if levels:
        levels[-1] = True
    return _FLUSH


_IDENTITY = np.eye(4, dtype=F32).tobytes()


def _mult_matrix(sh, ctx, args):
    # matrix_mult: ``memcmp(m, identity)``: an identity (bit for bit, +0.0) changes nothing and does not flush
    try:
        if _bits(list(args)) == _IDENTITY:
            return _KEEP
    except (TypeError, ValueError):
        pass
    return _matrix_op(sh, ctx, args)


def _delete_textures(sh, ctx, args):
    names = {int(v) for v in _flat(list(args[-1:])) if _int(v)}
    for key in [k for k in sh.vals if k[0] == "tex" and sh.vals[k] in names]:
        sh.vals[key] = 0
    for key in [k for k in sh.vals if k[0] == "tp" and k[1] in names]:
        del sh.vals[key]
    return _FLUSH


def _never(sh, ctx, args):
    return _KEEP


_RULES = {
    "glEnable": _enable(True), "glDisable": _enable(False),
    "glBindTexture": _bind_texture, "glActiveTexture": _active_texture,
    "glDeleteTextures": _delete_textures,
    "glDepthFunc": _scalar("depthfunc", (float(E.GL_LESS),), lambda v: v[0] in {float(f) for f in _FUNCS}),
    "glDepthMask": _flags("depthmask", 1), "glColorMask": _flags("colormask", 4),
    "glShadeModel": _scalar("shade", (float(E.GL_SMOOTH),), _enum_in(E.GL_FLAT, E.GL_SMOOTH)),
    "glLineWidth": _scalar("linewidth", (1.0,), lambda v: v[0] > 0),
    "glPointSize": _scalar("pointsize", (1.0,), lambda v: v[0] > 0),
    "glCullFace": _scalar("cull", (float(E.GL_BACK),), _enum_in(E.GL_FRONT, E.GL_BACK, E.GL_FRONT_AND_BACK)),
    "glFrontFace": _scalar("front", (float(E.GL_CCW),), _enum_in(E.GL_CW, E.GL_CCW)),
    "glLogicOp": _scalar("logicop", (float(0x1503),), lambda v: 0x1500 <= v[0] <= 0x150F),
    "glPolygonOffset": _scalar("offset", (0.0, 0.0), None, 2),
    "glPixelZoom": _scalar("zoom", (1.0, 1.0), None, 2),
    "glPolygonMode": _polygon_mode,
    "glAlphaFunc": _alpha_func, "glBlendFunc": _blend_func, "glBlendFuncSeparate": _blend_func,
    "glHint": _hint, "glViewport": _viewport, "glColorMaterial": _color_material,
    "glMatrixMode": _matrix_mode, "glPushMatrix": _push_matrix, "glPopMatrix": _pop_matrix,
    "glMultMatrixf": _mult_matrix, "glMultMatrixd": _mult_matrix,
    "glMultTransposeMatrixf": _mult_matrix, "glMultTransposeMatrixd": _mult_matrix,
    # never flush (clear.c, depth.c, stencil.c, pixelstore.c, texstate.c, varray.c, bufferobj.c: measured)
    "glClearColor": _never, "glClearDepth": _never, "glClearDepthf": _never, "glClearStencil": _never,
    "glClearIndex": _never, "glClearAccum": _never,
    "glPixelStorei": _never, "glPixelStoref": _never, "glClientActiveTexture": _never,
    "glEnableClientState": _never, "glDisableClientState": _never, "glGenTextures": _never,
    "glGenBuffers": _never, "glBindBuffer": _never,
    # glGetMaterial: FLUSH_VERTICES and FLUSH_CURRENT (light.c, measured); glGetTexImage flushes (texgetimage.c)
    "glGetMaterialfv": lambda sh, ctx, a: _FLUSH_CUR, "glGetMaterialiv": lambda sh, ctx, a: _FLUSH_CUR,
    "glGetTexImage": lambda sh, ctx, a: _FLUSH, "glGetCompressedTexImage": lambda sh, ctx, a: _FLUSH,
}
for _n in ("glTexEnvi", "glTexEnvf", "glTexEnviv", "glTexEnvfv"):
    _RULES[_n] = _tex_env
for _n in ("glTexParameteri", "glTexParameterf", "glTexParameteriv", "glTexParameterfv"):
    _RULES[_n] = _tex_parameter
for _n in ("glFogi", "glFogf", "glFogiv", "glFogfv"):
    _RULES[_n] = _fog
for _n in ("glLighti", "glLightf", "glLightiv", "glLightfv"):
    _RULES[_n] = _light
for _n in ("glLightModeli", "glLightModelf", "glLightModeliv", "glLightModelfv"):
    _RULES[_n] = _light_model
for _n in ("glTexGeni", "glTexGenf", "glTexGend", "glTexGeniv", "glTexGenfv", "glTexGendv"):
    _RULES[_n] = _tex_gen_mode
for _n in ("glLoadIdentity", "glLoadMatrixf", "glLoadMatrixd", "glLoadTransposeMatrixf", "glLoadTransposeMatrixd",
           "glRotatef", "glRotated", "glTranslatef", "glTranslated", "glScalef", "glScaled", "glOrtho", "glFrustum"):
    _RULES[_n] = _matrix_op
for _n in ("glVertexPointer", "glColorPointer", "glTexCoordPointer", "glNormalPointer", "glSecondaryColorPointer",
           "glFogCoordPointer", "glEdgeFlagPointer", "glIndexPointer", "glVertexAttribPointer"):
    _RULES[_n] = _never

#: which glPushAttrib group restores each tracked value (attrib.c); enables also come back with GL_ENABLE_BIT
_GROUPS = {"tex": E.GL_TEXTURE_BIT, "active": E.GL_TEXTURE_BIT, "env": E.GL_TEXTURE_BIT, "tp": E.GL_TEXTURE_BIT,
           "tgen": E.GL_TEXTURE_BIT, "depthfunc": E.GL_DEPTH_BUFFER_BIT, "depthmask": E.GL_DEPTH_BUFFER_BIT,
           "colormask": E.GL_COLOR_BUFFER_BIT, "alpha": E.GL_COLOR_BUFFER_BIT, "blend": E.GL_COLOR_BUFFER_BIT,
           "logicop": E.GL_COLOR_BUFFER_BIT, "shade": E.GL_LIGHTING_BIT, "light": E.GL_LIGHTING_BIT,
           "lmodel": E.GL_LIGHTING_BIT, "colormat": E.GL_LIGHTING_BIT, "linewidth": E.GL_LINE_BIT,
           "pointsize": E.GL_POINT_BIT, "cull": E.GL_POLYGON_BIT, "front": E.GL_POLYGON_BIT,
           "offset": E.GL_POLYGON_BIT, "pmode": E.GL_POLYGON_BIT, "zoom": E.GL_PIXEL_MODE_BIT,
           "hint": E.GL_HINT_BIT, "viewport": E.GL_VIEWPORT_BIT, "fog": E.GL_FOG_BIT, "mmode": E.GL_TRANSFORM_BIT}
#: the attribute group an enable belongs to besides GL_ENABLE_BIT
_CAP_GROUPS = {E.GL_BLEND: E.GL_COLOR_BUFFER_BIT, E.GL_ALPHA_TEST: E.GL_COLOR_BUFFER_BIT,
               E.GL_DITHER: E.GL_COLOR_BUFFER_BIT, E.GL_COLOR_LOGIC_OP: E.GL_COLOR_BUFFER_BIT,
               E.GL_DEPTH_TEST: E.GL_DEPTH_BUFFER_BIT, E.GL_FOG: E.GL_FOG_BIT, E.GL_LIGHTING: E.GL_LIGHTING_BIT,
               E.GL_COLOR_MATERIAL: E.GL_LIGHTING_BIT, E.GL_CULL_FACE: E.GL_POLYGON_BIT,
               E.GL_POLYGON_SMOOTH: E.GL_POLYGON_BIT, E.GL_POLYGON_STIPPLE: E.GL_POLYGON_BIT,
               E.GL_POLYGON_OFFSET_FILL: E.GL_POLYGON_BIT, E.GL_POLYGON_OFFSET_LINE: E.GL_POLYGON_BIT,
               E.GL_POLYGON_OFFSET_POINT: E.GL_POLYGON_BIT, E.GL_LINE_SMOOTH: E.GL_LINE_BIT,
               E.GL_LINE_STIPPLE: E.GL_LINE_BIT, E.GL_POINT_SMOOTH: E.GL_POINT_BIT,
               E.GL_SCISSOR_TEST: 0x80000, E.GL_STENCIL_TEST: 0x0400, E.GL_NORMALIZE: E.GL_TRANSFORM_BIT,
               E.GL_RESCALE_NORMAL: E.GL_TRANSFORM_BIT}


def _key_group(key) -> int:
    if key[0] == "en":
        cap = key[1]
        if len(key) == 3:
            return E.GL_ENABLE_BIT | E.GL_TEXTURE_BIT
        lights = range(E.GL_LIGHT0, E.GL_LIGHT0 + 8)
        clip = range(0x3000, 0x3008)
        extra = E.GL_LIGHTING_BIT if cap in lights else E.GL_TRANSFORM_BIT if cap in clip else _CAP_GROUPS.get(cap, 0)
        return E.GL_ENABLE_BIT | extra
    return _GROUPS.get(key[0], 0)


def _pop_values(sh, mask, saved) -> None:
    """glPopAttrib(mask): the tracked values of its groups go back to what glPushAttrib saw."""
    for key in set(sh.vals) | set(saved):
        if _key_group(key) & mask:
            if key in saved:
                sh.vals[key] = saved[key]
            else:
                sh.vals.pop(key, None)
