"""Mesa 22.3's vbo exec module, replayed once over the context's call log: the one model of ``ctx->Current``.

Mesa keeps every current vertex attribute (colour, secondary colour, normal,
texture coordinates per unit, fog coordinate, edge flag, index, the material
rows) in the vbo's exec vertex and copies them into ``ctx->Current`` /
``ctx->Light.Material`` lazily (``src/mesa/vbo/vbo_exec_api.c``):

* an attribute call writes the exec vertex, joins the vertex format and sets
  FLUSH_UPDATE_CURRENT in ``NeedFlush``; glEnd holds the primitive and sets
  FLUSH_STORED_VERTICES;
* ``FLUSH_VERTICES`` (a state setter that changes its state, glBitmap,
  glDrawPixels, glCopyPixels, glPopAttrib ...) acts only with
  FLUSH_STORED_VERTICES set: it draws what is held, copies the exec values
  into the context (``vbo_exec_copy_to_current``) and resets the format;
* ``FLUSH_CURRENT`` (glRasterPos after its FLUSH_VERTICES, glCallList(s),
  glNewList, glGet of a current value, glGetMaterial, glPushAttrib of
  CURRENT / LIGHTING, glPopAttrib of CURRENT, glEnable(GL_COLOR_MATERIAL))
  copies with FLUSH_UPDATE_CURRENT set and leaves ``NeedFlush =
  ~FLUSH_UPDATE_CURRENT``, so the next FLUSH_VERTICES copies and resets;
* a draw's FLUSH_FOR_DRAW flushes with whichever flags are set; glBegin
  copies and resets when the format has attributes but no position.

A copy marks GL_CURRENT_BIT (GL_LIGHTING_BIT for a material row) in
``PopAttribState`` for each value that differs from the context's, and when
the colour changed with GL_COLOR_MATERIAL on it runs
``_mesa_update_color_material`` (the tracked material rows take the copied
colour). Which state calls flush is one table of per-entry-point rules
(:data:`_RULES`: Mesa's setters compare first and return before FLUSH_VERTICES
on the value they hold; some never flush); a real change also marks its
attribute group (the ``PopAttribState`` glPopAttrib reads).

:class:`VboExec` is that replay; each context has one (:func:`context_engine`),
advanced over the call log as it grows (from its start): core/attrib_calls.py reads the
context's copies and the change marks from it (glPushAttrib / glPopAttrib,
the colour material), pipeline/vbo_shadow.py the texture coordinates and
secondary colour in the context and the last draw's vertex format (glBitmap,
glDrawPixels, glCopyPixels). The values of the attributes the context copies
are pygl_soft's current ones at the copy (the attribute hooks of
core/immediate_calls.py and core/light_calls.py advance the replay before
they store a new value); texture coordinates are also followed from the
calls' arguments, so that a value the log does not show is known to be
unknown. glCallList runs the list's operations through the replay, a run of
glBegin ... glEnd as one vertex list (``vbo_save_draw.c``
``playback_copy_to_current``).

Measured on llvmpipe: tests/test_pixelrect_textured.py ``test_state_call_flush``
(the sampled coordinate of a glBitmap tells whether a call flushed) and
tests/test_attrib.py ``test_vbo_flush_*`` (the current colour a glPopAttrib
leaves, copied back or not by the call after it).

Approximations left (each a flush where Mesa might skip it, or a skip where it
might flush): glLoadMatrix flushes even when the matrix is the current one;
glPopMatrix flushes when a matrix call came since its glPushMatrix (Mesa: when
the matrix differs); glLight GL_POSITION / GL_SPOT_DIRECTION, the texgen
planes and glClipPlane (compared in eye space), GL_TEXTURE_BORDER_COLOR,
integer colours (glFogiv, glLightiv, glLightModeliv), glPointParameter's
GL_POINT_SIZE_MAX / GL_POINT_SPRITE_COORD_ORIGIN, glPixelTransfer's map and
index parameters and every entry point ``_RULES`` does not name always flush
(measured right for glStencilFunc, glStencilMask and glScissor, which flush
even when redundant); a call with an invalid value is a flush unless its rule
validates it; glPopAttrib(GL_TEXTURE_BIT) restores the tracked parameters of
every texture (Mesa: of the bound ones); in a display list glPushAttrib /
glPopAttrib act on the replay when the list is read (once it has run), and a
vertex list copies every current value pygl_soft holds after the list.
"""
from __future__ import annotations

import copy
import re
import struct
import weakref

import numpy as np

from . import enums as E

F32 = np.float32

__all__ = ["UNKNOWN", "VboExec", "context_engine", "engine_view"]

#: ``ctx->Driver.NeedFlush`` bits (dd.h)
FLUSH_STORED_VERTICES, FLUSH_UPDATE_CURRENT = 0x1, 0x2


class _Unknown:
    """A value the call log does not tell (a display list or glArrayElement set it)."""

    def __repr__(self):
        return "unknown"


UNKNOWN = _Unknown()
_DEFAULT_TC = (0.0, 0.0, 0.0, 1.0)
_TC_CALL = re.compile(r"gl(Multi)?TexCoord([1-4])[sifd](v)?(ARB)?$")
_ATTR_CALL = re.compile(r"gl(Color[34]|SecondaryColor3|Normal3|FogCoord|Material|EdgeFlag|VertexAttrib|Index"
                        r"|Vertex[234]|EvalCoord|EvalPoint)")
_DRAW_CALL = re.compile(r"gl(Multi)?Draw(Arrays|Elements|RangeElements)")
#: glGet pnames with ``extra_flush_current`` (get_hash_params.py)
_FLUSH_PNAMES = {E.GL_CURRENT_COLOR, E.GL_CURRENT_INDEX, E.GL_CURRENT_NORMAL, E.GL_CURRENT_TEXTURE_COORDS,
                 E.GL_EDGE_FLAG, E.GL_CURRENT_SECONDARY_COLOR, E.GL_CURRENT_FOG_COORD}
_NO_FLUSH = ("glGet", "glIs", "glFlush", "glFinish")
#: calls that neither flush nor change what the replay follows (names, client state, arrays; measured:
#: glGenFramebuffers / glGenRenderbuffers / glPushClientAttrib / glPopClientAttrib do not flush, glGenLists does)
_INERT = re.compile(r"gl(Gen(?!Lists)[A-Z]|Create(Shader|Program)|PushClientAttrib|PopClientAttrib"
                    r"|ClientActiveTexture|(Enable|Disable)ClientState|\w+Pointer$|InterleavedArrays)")
#: the (attribute group, field) keys of core/attrib_calls.py each attribute kind copies
_KIND_KEYS = {"color": ((E.GL_CURRENT_BIT, "color"),), "Normal": ((E.GL_CURRENT_BIT, "normal"),),
              "Second": ((E.GL_CURRENT_BIT, "secondary color"),), "FogCoo": ((E.GL_CURRENT_BIT, "fog coord"),)}
_TC_KEYS = {u: ((E.GL_CURRENT_BIT, f"texcoord {u}"),) for u in range(8)}
_MAT_KEYS = {r: (E.GL_LIGHTING_BIT, f"material {r}") for r in range(12)}
_CM_COLOR = (E.GL_CURRENT_BIT, "color")
#: calls that run ``_mesa_update_state`` (where a stale framebuffer object is tested): draws, glBegin,
#: glRasterPos, glClear, the pixel rectangles, glReadPixels, glCopyTex*, glCheckFramebufferStatus
_VALIDATES = ("glBegin", "glDraw", "glMultiDraw", "glRasterPos", "glClear", "glBitmap", "glCopyPixels",
              "glReadPixels", "glCopyTex", "glCheckFramebufferStatus", "glBlitFramebuffer")
_NOT_VALIDATES = ("glClearColor", "glClearDepth", "glClearStencil", "glClearIndex", "glClearAccum", "glDrawBuffer")


class VboExec:
    """Mesa's vbo exec state replayed over the call log (see the module docstring).

    The vbo side: ``stored`` / ``upd`` (``NeedFlush``), ``fmt`` (the attribute
    kinds of the exec vertex: "pos", "color", ("tc", u) ...), ``verts`` (held
    vertices), ``exec_tc`` / ``current`` (texture coordinates in the exec
    vertex and in the context, from the calls' arguments), the glSecondaryColor
    log indices, ``last_draw`` (the last immediate-mode draw's format), ``vals``
    (the state values Mesa's setters compare, as the calls set them; absent:
    the GL default) and the stacks glPushAttrib / glPushMatrix keep of them.

    The context side (``live``: the context's own replay, not a display list's
    summary or a view): ``active`` (the exec vertex's attributes as
    core/attrib_calls.py's field keys), ``mvals`` (the exec values of the
    material rows), ``cref`` (the context's copies: what glPushAttrib saves),
    ``marks`` (the PopAttribState bits set since the last push or pop), the
    colour-material bitmask and the framebuffer objects whose completeness is
    tested again at the next validation.
    """

    def __init__(self, log=None, live: bool = False, ctx=None):
        self.log, self.pos = log, 0
        self.stored = self.upd = False
        self.fmt: set = set()
        self.verts = 0
        self.inside = False
        self.exec_tc: dict = {}
        self.current: dict = {}
        self.stack: list = []
        self.client_stack: list = []
        self.last_draw = None
        self.compiling = False
        self.sec_set, self.sec_exec, self.sec_copied = -1, None, -1
        self.last_entry = None
        self.list_base = 0
        self.vals: dict = {}
        self.mstack: dict = {}
        self.vstack: list = []
        self.last_name = ""
        self.live = live
        self.cx = ctx
        self.active: set = set()
        self.mvals: dict = {}
        self.marks = 0
        self.cm_mask = 0xF  # _mesa_material_bitmask(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE)
        self.fbs = {"draw": 0, "read": 0, "seen": {0}, "stale": set()}
        self.cref = None
        if live:
            from .attrib_calls import _default_current

            self.cref = _default_current()
            if ctx is not None and not ctx.call_log:
                self._seed(ctx)

    def _seed(self, ctx) -> None:
        """No call logged yet: the compared values start from the context as it is."""
        from .attrib_calls import _blend, _cap_get, _sim_caps
        from .fbo_objects import fbo_state
        from .light_calls import light_state
        from .state_calls import DEFAULT_ON

        for cap in list(_sim_caps()) + [E.GL_COLOR_MATERIAL]:
            on = _cap_get(ctx, cap)
            if on != (cap in DEFAULT_ON):
                self.vals[("en", cap)] = on
        lst = light_state(ctx)
        if (lst.cm_face, lst.cm_mode) != (E.GL_FRONT_AND_BACK, E.GL_AMBIENT_AND_DIFFUSE):
            self.vals[("colormat",)] = (lst.cm_face, lst.cm_mode)
        self.cm_mask = lst.cm_bitmask
        self.vals[("mmode",)] = ctx.ff.matrices.mode
        self.vals[("shade",)] = (float(ctx.ff.shade_model),)
        self.vals[("active",)] = ctx.active_unit
        for u, unit in enumerate(ctx.units):
            for t, tex in unit.bound.items():
                if tex.name:
                    self.vals[("tex", u, t)] = tex.name
        b = _blend(ctx)
        self.vals[("blend",)] = tuple(int(getattr(b, a)) for a in ("src_rgb", "dst_rgb", "src_a", "dst_a"))
        fs = fbo_state(ctx)
        self.fbs["draw"] = fs.draw.name if fs.draw is not None else 0
        self.fbs["read"] = fs.read.name if fs.read is not None else 0
        self.fbs["seen"] |= {self.fbs["draw"], self.fbs["read"]}

    def clone(self) -> "VboExec":
        """A copy to run a display list's calls on (it copies nothing into the context)."""
        c = copy.copy(self)
        c.log, c.pos, c.last_entry, c.live, c.cx = None, 0, None, False, None
        c.fmt, c.exec_tc, c.current = set(self.fmt), dict(self.exec_tc), dict(self.current)
        c.stack, c.client_stack, c.vals = list(self.stack), list(self.client_stack), dict(self.vals)
        c.mstack = {k: list(v) for k, v in self.mstack.items()}
        c.vstack = list(self.vstack)
        c.active, c.mvals, c.fbs = set(), {}, {"draw": 0, "read": 0, "seen": {0}, "stale": set()}
        return c

    # --- the vbo ---------------------------------------------------------------------------------------------

    def _copy(self):
        """``vbo_exec_copy_to_current``."""
        self.current.update(self.exec_tc)
        if self.sec_exec is not None:
            self.sec_copied = self.sec_exec
        if self.live and self.active:
            self.copy_keys(self.active)

    def _reset(self):
        self.fmt = set()
        self.exec_tc = {}
        self.sec_exec = None
        self.active = set()
        self.mvals = {}

    def _draw(self, index):
        if self.verts:
            self.last_draw = (("color" in self.fmt, frozenset(k[1] for k in self.fmt if isinstance(k, tuple))),
                              index, "Second" in self.fmt)
            self.verts = 0

    def flush_vertices(self, index=None):
        """``FLUSH_VERTICES``: with FLUSH_STORED_VERTICES set, draw, copy and reset."""
        if self.stored:
            self._draw(self.pos if index is None else index)
            if self.fmt or self.active:
                self._copy()
                self._reset()
            self.stored = self.upd = False

    def flush_current(self):
        """``FLUSH_CURRENT``: with FLUSH_UPDATE_CURRENT set, copy; ``NeedFlush = ~FLUSH_UPDATE_CURRENT``."""
        if self.upd:
            self._copy()
            self.upd = False
            self.stored = True

    def _flush_for_draw(self, index):
        if self.stored:
            self.flush_vertices(index)
        elif self.upd:
            self.flush_current()

    def _attribute(self, kind, index, keys=()):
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
        if self.live and keys:
            self.active.update(keys)

    # --- the context's copies (core/attrib_calls.py's fields) -----------------------------------------------

    def copy_keys(self, keys) -> None:
        """Copy ``keys`` into the context's copies: mark what changed, update the colour material."""
        from .attrib_calls import _MISSING, _deferred_fields, _dup, _same

        ctx = self.cx
        fields = _deferred_fields()
        color_changed = False
        for key in list(keys):
            f = fields.get(key)
            if f is None:
                continue
            now = self.mvals[key] if key in self.mvals else f.save(ctx)
            if not _same(now, self.cref.get(key, _MISSING)):
                self.cref[key] = _dup(now)
                self.marks |= key[0]
                color_changed |= key == _CM_COLOR
                if key in self.mvals:
                    f.restore(ctx, _dup(now))
        if color_changed and self.cm_on:
            self.update_color_material()

    def update_color_material(self) -> None:
        """``_mesa_update_color_material``: the tracked rows of the context's material take its colour."""
        if not self.live:
            return
        from .light_calls import light_state

        mat = light_state(self.cx).material
        color = np.asarray(self.cref[_CM_COLOR], np.float32)
        for i in range(8):
            if self.cm_mask >> i & 1:
                self.cref[_MAT_KEYS[i]] = color.copy()
                # (a glMaterial of that row still in the vbo comes back at the next full flush: measured)
                mat[i] = color

    @property
    def cm_on(self) -> bool:
        return bool(self.vals.get(("en", E.GL_COLOR_MATERIAL), False))

    def _material_keys(self, args) -> tuple:
        """The rows a glMaterial stores (``_mesa_Materialfv``: none of those GL_COLOR_MATERIAL tracks)."""
        from .light_calls import _FACES, _PROPERTY

        face, pname = _int(args[0]), _int(args[1])
        if face not in _FACES or pname not in _PROPERTY:
            return ()
        if pname == E.GL_SHININESS:
            shininess = _flat(list(args[2:3]))
            if not shininess or not 0 <= float(shininess[0]) <= 128:
                return ()  # GL_INVALID_VALUE: nothing stored
        update = ~self.cm_mask if self.cm_on else 0xFFF
        return tuple(_MAT_KEYS[2 * p + s] for p in _PROPERTY[pname] for s in _FACES[face] if update >> (2 * p + s) & 1)

    # --- framebuffer completeness (``_mesa_test_framebuffer_completeness`` starts with FLUSH_VERTICES) --------

    def _fb_events(self, name, args) -> None:
        """Framebuffer objects whose completeness Mesa will test again (a new object, changed attachments)."""
        fb = self.fbs
        if name in ("glBindFramebuffer", "glBindFramebufferEXT") and len(args) == 2:
            n = _int(args[1])
            if n is not None and n not in fb["seen"]:
                fb["seen"].add(n)
                fb["stale"].add(n)
        elif name.startswith(("glFramebufferTexture", "glFramebufferRenderbuffer")) and args:
            target = _int(args[0])
            for key, targets in (("draw", (E.GL_FRAMEBUFFER, E.GL_DRAW_FRAMEBUFFER)),
                                 ("read", (E.GL_READ_FRAMEBUFFER,))):
                if target in targets and fb[key]:
                    fb["stale"].add(fb[key])
        elif name.startswith("glRenderbufferStorage"):
            fb["stale"] |= fb["seen"] - {0}

    def _validate(self, name, index) -> None:
        """``_mesa_update_state`` at a draw or a pixel operation: a stale bound object is tested (a flush;
        measured: glRasterPos right after a new object's set-up flushes the vbo fully)."""
        if not name.startswith(_VALIDATES) or name.startswith(_NOT_VALIDATES):
            return
        fb = self.fbs
        if fb["draw"] in fb["stale"] or fb["read"] in fb["stale"]:
            self.flush_vertices(index)
            fb["stale"].discard(fb["draw"])
            fb["stale"].discard(fb["read"])

    # --- glPushAttrib / glPopAttrib ---------------------------------------------------------------------------

    def push_attrib(self, mask) -> None:
        """glPushAttrib's FLUSH_CURRENT (CURRENT or LIGHTING) and the saved values."""
        if mask is None or mask & (E.GL_CURRENT_BIT | E.GL_LIGHTING_BIT):
            self.flush_current()
        self.stack.append(dict(self.current) if mask is None or mask & E.GL_CURRENT_BIT else None)
        self.vstack.append((E.GL_ALL_ATTRIB_BITS if mask is None else mask, dict(self.vals)))

    def pop_attrib(self) -> None:
        """A glPopAttrib the replay reads (in a display list): FLUSH_VERTICES, FLUSH_CURRENT (CURRENT), the pushed
        values of every pushed group back."""
        self.flush_vertices()
        if self.stack and self.stack[-1] is not None:
            self.flush_current()
        saved = self.pop_current_stack()
        if saved is not None:
            self.current = saved
            self.sec_copied = -2
        self.pop_attrib_values(None)

    def pop_current_stack(self):
        """The texture coordinates the matching glPushAttrib saved (None: it did not push GL_CURRENT_BIT)."""
        return self.stack.pop() if self.stack else None

    def pop_attrib_values(self, restored) -> None:
        """The compared values of the ``restored`` groups (None: every pushed group) back to the push's."""
        if self.vstack:
            mask, saved = self.vstack.pop()
            _pop_values(self, mask if restored is None else mask & restored, saved)
        cm = self.vals.get(("colormat",))
        if cm is not None:
            from .light_calls import _bitmask

            self.cm_mask = _bitmask(cm[0], cm[1], 0xFF)
        else:
            self.cm_mask = 0xF

    # --- display lists ----------------------------------------------------------------------------------------

    def call_lists(self, ctx, name, args, index, depth) -> None:
        """Run the called lists' operations through the replay (pygl_soft's compiled lists, core/list_calls.py).

        A vertex list (a run of glBegin ... glEnd) draws and copies its last attribute values straight into
        ``ctx->Current`` (``playback_copy_to_current``); the other commands run as they would outside a list
        (measured: a glTexCoord alone in a list is not in the context at the next glBitmap, a quad's last one
        is).
        """
        from . import list_calls as L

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
        from . import list_calls as L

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
        self._flush_for_draw(index)
        self.last_draw = (varying, index, sec)
        self.current.update(tcs)
        if sets_sec:
            self.sec_set = self.sec_copied = index
        if self.live:
            from .attrib_calls import _deferred_fields

            self.copy_keys(_deferred_fields())

    # --- one logged call ------------------------------------------------------------------------------------

    def step(self, ctx, name: str, args, index: int) -> None:
        """What call ``name(*args)`` (log entry ``index``) does to the vbo and to the values followed."""
        if self.compiling:  # GL_COMPILE: the calls are logged, not executed
            if name == "glEndList":
                self.compiling = False
                self.flush_vertices(index)  # _mesa_EndList: FLUSH_VERTICES
            return
        if name == "glNewList":
            self.flush_current()  # _mesa_NewList: FLUSH_CURRENT (measured)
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
            if name.startswith("glMaterial"):
                keys = self._material_keys(args) if len(args) >= 2 else ()
                if keys:  # a glMaterial of tracked rows only stores nothing (no MAT_ATTR): nothing to flush
                    self._attribute("Materi", index, keys)
                return
            k = "color" if name.startswith("glColor") else name[2:8]
            self._attribute(k, index, _KIND_KEYS.get(k, ()))
            if k == "Second":
                self.sec_set = self.sec_exec = index
            return
        if kind == "tc":
            self._texcoord(name, args, index)
            return
        if name == "glArrayElement":
            self.exec_tc = {u: UNKNOWN for u in range(8)}
            self.sec_set = self.sec_exec = index  # its value: pygl_soft's current one (not checked)
            self.fmt |= {"pos", "unknown"}
            self.upd = True
            if self.live:
                from .attrib_calls import _deferred_fields

                self.active.update(k for k in _deferred_fields() if k[0] == E.GL_CURRENT_BIT)
            if self.inside:
                self.verts += 1
            return
        if name == "glBegin":
            self._validate(name, index)  # vbo_exec_Begin: _mesa_update_state before the attribute flush
            if (self.fmt or self.active) and "pos" not in self.fmt:
                self._copy()
                self._reset()
                self.stored = self.upd = False
            self.inside = True
            return
        if name == "glEnd":
            self.inside = False
            self.stored = True
            return
        self._state_call(ctx, name, args, index)
        self._validate(name, index)
        self._fb_events(name, args)

    def _texcoord(self, name, args, index) -> None:
        form = _TC_FORMS.get(name)
        if form is None:
            m = _TC_CALL.match(name)
            form = _TC_FORMS[name] = (bool(m.group(1)), int(m.group(2)))
        vals = _flat(args)
        unit = 0
        if form[0]:
            unit, vals = int(vals[0]) - E.GL_TEXTURE0, vals[1:]
        n = form[1]
        given = [float(x) for x in vals[:n]] + list(_DEFAULT_TC[n:])
        try:
            value = struct.unpack("4f", struct.pack("4f", *given))  # rounded to float
        except OverflowError:  # glTexCoord*d past the float range: +-inf, as the C cast
            with np.errstate(all="ignore"):
                value = tuple(float(x) for x in np.array(given, np.float64).astype(F32))
        self._attribute(("tc", unit), index, _TC_KEYS[unit & 7])
        self.exec_tc[unit] = value

    def _state_call(self, ctx, name, args, index) -> None:
        if name.startswith(("glRasterPos", "glWindowPos")):
            self.marks |= E.GL_CURRENT_BIT  # rastpos.c: the raster position is set without comparing
            self.flush_vertices(index)
            self.flush_current()
            return
        if name in ("glCallList", "glCallLists"):
            self.flush_current()  # _mesa_CallList(s): FLUSH_CURRENT (measured), then the list's commands
            self.call_lists(ctx, name, args, index, 0)
            return
        if name == "glListBase":
            self.list_base = _int(args[0]) or 0 if args else 0
            return
        if _DRAW_CALL.match(name):
            self._flush_for_draw(index)  # FLUSH_FOR_DRAW: vbo_exec_FlushVertices(ctx, NeedFlush)
            return
        if name == "glPushAttrib":
            self.push_attrib(_int(args[0]) if args else 0)
            return
        if name == "glPopAttrib":
            self.pop_attrib()
            return
        if name == "glPushClientAttrib":
            self.client_stack.append(_int(args[0]) if args else 0)
            return
        if name == "glPopClientAttrib":
            # no FLUSH_VERTICES (measured); _mesa_set_draw_vao(ctx->Array._EmptyVAO): no input varies until
            # the next draw
            mask = self.client_stack.pop() if self.client_stack else 0
            if mask & E.GL_CLIENT_VERTEX_ARRAY_BIT:
                self.last_draw = ((False, frozenset()), index, False)
            return
        if name == "glBindVertexArray":
            self.flush_vertices(index)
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
                post = _AFTER.get(name)
                if post is not None:
                    post(self, args)
            return
        if name.startswith("glGet") and args and _int(args[0]) in _FLUSH_PNAMES:
            self.flush_current()
            return
        if name.startswith(_NO_FLUSH) or name == "glGetError":
            if name in ("glFlush", "glFinish"):
                self.flush_vertices(index)
            return
        if _INERT.match(name):
            return
        self.flush_vertices(index)

    # --- following the call log -----------------------------------------------------------------------------

    def _run(self, ctx, main, end) -> None:
        pos = min(self.pos, len(main))
        if pos and main[pos - 1] is not self.last_entry:
            # a call that raised was dropped from the log after the replay saw it (the entry wrapper pops it):
            # go on from where it stood, or from the first call after what the replay saw last
            back = range(pos - 1, max(pos - 65, -1), -1)
            found = next((i + 1 for i in back if main[i] is self.last_entry), None)
            pos = found if found is not None else max(0, min(self.pos - 1, len(main)))
        self.cx = ctx if self.live else None
        for i in range(pos, max(end, pos)):
            name, args = main[i]
            self.step(ctx, name, args, i)
        self.pos = max(end, pos)
        self.last_entry = main[self.pos - 1] if self.pos else None

    def advance(self, ctx, skip_last: bool = False) -> None:
        """Read the calls logged since the last look (all but the call running now with ``skip_last``);
        nothing while a display list runs or compiles (the list is read at its glCallList)."""
        if _in_list(ctx):
            return
        log = ctx.call_log
        if log is not self.log:
            self.log, self.pos, self.last_entry = log, 0, None  # a new log: go on from here
        self._run(ctx, log, len(log) - (1 if skip_last else 0))

    def consume(self, ctx) -> None:
        """The call running now (the log's last entry) has been applied by its entry point."""
        log = ctx.call_log
        if log is self.log and log:
            self.pos = len(log)
            self.last_entry = log[-1]

    def attribute_call(self, ctx, rows=None) -> None:
        """An attribute entry point (glColor, glNormal, glTexCoord, glMaterial ...), before it stores its value:
        the calls before it, then the call itself; ``rows``: glMaterial's new material rows (the vbo's values)."""
        lists = ctx.lists
        if lists is not None and (lists.replaying or lists.current is not None):
            return  # a list's calls are read at its glCallList (they are not in the context's log)
        log = ctx.call_log
        n = len(log)
        pos = self.pos
        if log is self.log and pos < n and (pos == 0 or log[pos - 1] is self.last_entry):
            # the common case: the calls since the last attribute call, and this one
            self.cx = ctx
            step = self.step
            for i in range(pos, n):
                entry = log[i]
                step(ctx, entry[0], entry[1], i)
            self.pos, self.last_entry = n, log[n - 1]
        elif not (log is self.log and n and self.pos == n and self.last_entry is log[-1]):
            # (not already read: glArrayElement's attributes come through here once per array)
            self.advance(ctx, skip_last=True)
            if log:
                i = len(log) - 1
                self.step(ctx, log[i][0], log[i][1], i)
                self.pos, self.last_entry = len(log), log[-1]
        for row, value in (rows or {}).items():
            key = _MAT_KEYS[int(row)]
            if key in self.active:
                self.mvals[key] = np.array(value, np.float32)


_KINDS: dict = {}
_TC_FORMS: dict = {}  # glTexCoord name -> (multi, size)


def _kind(name: str) -> str:
    """How the replay treats an entry point: "tc", "vertex", "attr" or "other" (cached per name)."""
    if _TC_CALL.match(name):
        return "tc"
    if name.endswith("Pointer"):
        return "other"  # glEdgeFlagPointer, glFogCoordPointer ...: array state, not vbo attributes
    if _ATTR_CALL.match(name):
        return "vertex" if name.startswith(("glVertex", "glEvalCoord", "glEvalPoint")) else "attr"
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
    """A display list as the replay runs it: ("node", summary) per vertex list, ("op", op) for the rest.

    Cached per list (while its operations stay the same): a vertex list's summary is its vertex format
    ((colour, units), secondary), its last texture coordinates and whether it sets a secondary colour.
    """
    from . import list_calls as L

    key = (len(dl.ops), id(dl.ops[-1]) if dl.ops else None)
    hit = _PROGRAMS.get(dl)
    if hit is not None and hit[0] == key:
        return hit[1]
    program = []
    for run in L._vertex_runs(dl.ops):
        if any(L._op_name(op) == "glBegin" for op in run):
            node = VboExec()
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


def context_engine(ctx) -> VboExec:
    """The context's :class:`VboExec` (created on first use; it reads the call log from its start, and a log
    with no call yet starts from the context's state)."""
    eng = getattr(ctx.ff, "vbo_exec", None)
    if eng is None:
        from .attrib_calls import _wrap_current_queries

        _wrap_current_queries()  # (the modules registering them are imported by now)
        log = None if _in_list(ctx) else ctx.call_log
        eng = ctx.ff.vbo_exec = VboExec(log=log, live=True, ctx=ctx)
        if log is None:
            eng.log = _MAIN_UNKNOWN
    return eng


_MAIN_UNKNOWN: list = []  # created inside a display list: the next log seen outside is the context's


def engine_view(ctx):
    """The replay advanced over the calls logged so far, as the pixel rectangles see it (or UNKNOWN).

    Outside a display list: the context's :class:`VboExec`. While one runs: a copy that has also read the
    calls the list ran so far (the running glCallList itself is read by the context's replay only once the
    list has run, with the values the list left).
    """
    m = getattr(ctx.ff, "vbo_exec", None)
    in_list = _in_list(ctx)
    if m is None:
        if in_list:
            return UNKNOWN  # the log glCallList swapped out is out of reach
        m = context_engine(ctx)
    log = ctx.call_log
    if log is not m.log and not in_list:
        m.log, m.pos, m.last_entry = log, 0, None  # a new log (the old one was replaced): go on from here
    main = m.log
    lists = getattr(ctx, "lists", None)
    running = (log is not main and lists is not None and lists.replaying and main
               and main[-1][0] in ("glCallList", "glCallLists"))
    m._run(ctx, main, len(main) - (1 if running else 0))
    if log is main:
        return m
    # inside a display list's replay: its calls so far run through the log that glCallList swapped in
    view = m.clone()
    if running and m.pos < len(main):
        view.step(ctx, main[-1][0], main[-1][1], len(main) - 1)
    for name, args in log:
        view.step(ctx, name, args, len(main))
    return view

# ---------------------------------------------------------------------------------------------------------------
# Which calls FLUSH_VERTICES (measured: tests/test_pixelrect_textured.py test_state_call_flush)
#
# Mesa 22.3's setters compare the new value with the current one and return before FLUSH_VERTICES when they are
# equal, and validate before flushing; some never flush at all. The shadow keeps, per piece of state these
# setters compare, the value the call log last gave it (``VboExec.vals``; absent: the GL default), so the
# decision is the one Mesa took at the call, whenever the replay reads it. A real change also marks the value's
# attribute group in PopAttribState (``FLUSH_VERTICES(ctx, newstate, GL_xxx_BIT)``).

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
    sh.marks |= _mark_group(key)
    return _FLUSH


def _mark_group(key) -> int:
    """The PopAttribState bits a change of tracked value ``key`` sets."""
    if key[0] == "en" and len(key) == 2:
        from .attrib_calls import _sim_caps

        bits = _sim_caps().get(key[1])
        if bits is not None:
            return bits | E.GL_ENABLE_BIT
    return _key_group(key)


def _unit(sh) -> int:
    return sh.vals.get(("active",), 0)


def _enable(on):
    def rule(sh, ctx, args):
        from . import state_calls as S

        cap = _int(args[0]) if args else None
        if cap is None:
            return _FLUSH
        per_unit = cap in S.TEXTURE_TARGET_CAPS or cap in _GEN_CAPS
        known = per_unit or cap in S.OTHER_CAPS or cap in S.DEFAULT_ON
        key = ("en", cap, _unit(sh)) if per_unit else ("en", cap)
        d = _change(sh, key, on, cap in S.DEFAULT_ON, known)  # an unknown cap: INVALID_ENUM, no flush (measured)
        if d and cap == E.GL_COLOR_MATERIAL:
            # enable.c: FLUSH_VERTICES, FLUSH_CURRENT with the old state, then the new one and (on)
            # _mesa_update_color_material (_after_enable)
            sh.vals[key] = not on
            return _FLUSH_CUR
        return d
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
    from .errors import GLErrorSignal
    from .light_calls import _bitmask

    face, mode = _int(args[0]), _int(args[1])
    try:
        _bitmask(face, mode, 0xFF)  # _mesa_material_bitmask: an invalid call records its error, no flush
    except (GLErrorSignal, TypeError, ValueError):
        return _KEEP
    # light.c: the bitmask, face and mode compared; then FLUSH_VERTICES, the new mode, and with
    # GL_COLOR_MATERIAL on FLUSH_CURRENT and _mesa_update_color_material (_after_color_material)
    return _change(sh, ("colormat",), (face, mode), (E.GL_FRONT_AND_BACK, E.GL_AMBIENT_AND_DIFFUSE))


def _after_color_material(sh, args) -> None:
    from .light_calls import _bitmask

    sh.cm_mask = _bitmask(int(args[0]), int(args[1]), 0xFF)
    if sh.cm_on:
        sh.flush_current()
        sh.update_color_material()


def _after_enable(sh, args) -> None:
    if _int(args[0]) == E.GL_COLOR_MATERIAL:
        on = not sh.vals[("en", E.GL_COLOR_MATERIAL)]
        sh.vals[("en", E.GL_COLOR_MATERIAL)] = on
        if on:
            sh.update_color_material()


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


_MATRIX_MODES = (E.GL_MODELVIEW, E.GL_PROJECTION, E.GL_TEXTURE, E.GL_COLOR)


def _matrix_mode(sh, ctx, args):
    mode = _int(args[0])
    # matrix.c: never flushes, changed or not (measured); a change (or GL_TEXTURE, never redundant) marks
    # GL_TRANSFORM_BIT directly
    if mode in _MATRIX_MODES and (mode != sh.vals.get(("mmode",), E.GL_MODELVIEW) or mode == E.GL_TEXTURE):
        sh.marks |= E.GL_TRANSFORM_BIT
    if mode in _MATRIX_MODES:
        sh.vals[("mmode",)] = mode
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


def _mark_only(bit):
    """The clear values: set without FLUSH_VERTICES and without comparing, marking their group (clear.c,
    depth.c, stencil.c)."""
    def rule(sh, ctx, args):
        sh.marks |= bit
        return _KEEP
    return rule


def _mark_flush(bit):
    """glDrawBuffer(s), glReadBuffer (buffers.c), glBitmap (drawpix.c: the raster position moves): FLUSH_VERTICES
    and the group's bit before any check."""
    def rule(sh, ctx, args):
        sh.marks |= bit
        return _FLUSH
    return rule


def _bind_framebuffer(sh, ctx, args):
    # fbobject.c bind_framebuffer: nothing (no flush) when both bindings stay
    target, fb = _int(args[0]), _int(args[1])
    keys = {E.GL_FRAMEBUFFER: ("draw", "read"), E.GL_DRAW_FRAMEBUFFER: ("draw",),
            E.GL_READ_FRAMEBUFFER: ("read",)}.get(target)
    if keys is None or fb is None:
        return _FLUSH
    same = all(sh.fbs[k] == fb for k in keys)
    for k in keys:
        sh.fbs[k] = fb
    return _KEEP if same else _FLUSH


def _line_stipple(sh, ctx, args):
    # lines.c: factor clamped to [1, 256], compared with the pattern
    factor = min(max(_int(args[0]), 1), 256)
    return _change(sh, ("stipple",), (factor, _int(args[1]) & 0xFFFF), (1, 0xFFFF))


_BLEND_EQS = (0x8006, 0x8007, 0x8008, 0x800A, 0x800B)  # ADD MIN MAX SUBTRACT REVERSE_SUBTRACT


def _blend_equation(sh, ctx, args):
    modes = tuple(_int(a) for a in args)
    modes = modes * 2 if len(modes) == 1 else modes
    # blend.c: compared first, then validated
    return _change(sh, ("blendeq",), modes, (0x8006, 0x8006), all(m in _BLEND_EQS for m in modes))


def _depth_range(sh, ctx, args):
    # viewport.c set_depth_range_no_notify: the given values compared with the stored ones, then stored
    # SATURATEd (measured: glDepthRange(-1, 2) flushes after glDepthRange(0, 1))
    given = (float(args[0]), float(args[1]))
    d = _change(sh, ("depthrange",), given, (0.0, 1.0))
    if d:
        sh.vals[("depthrange",)] = tuple(min(max(v, 0.0), 1.0) for v in given)
    return d


_POINT_PARAM_DEFAULTS = {0x8126: (0.0,), 0x8128: (1.0,), 0x8129: (1.0, 0.0, 0.0)}  # SIZE_MIN FADE ATTENUATION


def _point_parameter(sh, ctx, args):
    pname = _int(args[0])
    default = _POINT_PARAM_DEFAULTS.get(pname)
    if default is None:
        return _FLUSH
    return _change(sh, ("pointparam", pname), _f(list(args[1:]))[:len(default)], default)


_TRANSFER_DEFAULTS = {0x0D14: 1.0, 0x0D15: 0.0, 0x0D18: 1.0, 0x0D19: 0.0, 0x0D1A: 1.0, 0x0D1B: 0.0,  # RGB
                      0x0D1C: 1.0, 0x0D1D: 0.0, 0x0D1E: 1.0, 0x0D1F: 0.0}  # ALPHA, DEPTH scale / bias


def _pixel_transfer(sh, ctx, args):
    pname = _int(args[0])
    if pname not in _TRANSFER_DEFAULTS:
        return _FLUSH
    return _change(sh, ("ptransfer", pname), _f([args[1]])[:1], (_TRANSFER_DEFAULTS[pname],))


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
    "glClearColor": _mark_only(E.GL_COLOR_BUFFER_BIT), "glClearDepth": _mark_only(E.GL_DEPTH_BUFFER_BIT),
    "glClearDepthf": _mark_only(E.GL_DEPTH_BUFFER_BIT), "glClearStencil": _mark_only(E.GL_STENCIL_BUFFER_BIT),
    "glClearIndex": _mark_only(E.GL_COLOR_BUFFER_BIT), "glClearAccum": _never,
    "glPixelStorei": _never, "glPixelStoref": _never, "glClientActiveTexture": _never,
    "glEnableClientState": _never, "glDisableClientState": _never, "glGenTextures": _never,
    "glGenBuffers": _never, "glBindBuffer": _never,
    "glBindFramebuffer": _bind_framebuffer, "glBindFramebufferEXT": _bind_framebuffer,
    "glDrawBuffer": _mark_flush(E.GL_COLOR_BUFFER_BIT), "glDrawBuffers": _mark_flush(E.GL_COLOR_BUFFER_BIT),
    "glReadBuffer": _mark_flush(E.GL_PIXEL_MODE_BIT), "glBitmap": _mark_flush(E.GL_CURRENT_BIT),
    "glLineStipple": _line_stipple, "glBlendEquation": _blend_equation, "glBlendEquationSeparate": _blend_equation,
    "glBlendColor": lambda sh, ctx, a: _change(sh, ("blendcolor",), _f(list(a))[:4], (0.0,) * 4),
    "glDepthRange": _depth_range, "glDepthRangef": _depth_range,
    "glPointParameterf": _point_parameter, "glPointParameterfv": _point_parameter,
    "glPixelTransferf": _pixel_transfer, "glPixelTransferi": _pixel_transfer,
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
           "hint": E.GL_HINT_BIT, "viewport": E.GL_VIEWPORT_BIT, "fog": E.GL_FOG_BIT, "mmode": E.GL_TRANSFORM_BIT,
           "stipple": E.GL_LINE_BIT, "blendeq": E.GL_COLOR_BUFFER_BIT, "blendcolor": E.GL_COLOR_BUFFER_BIT,
           "depthrange": E.GL_VIEWPORT_BIT, "pointparam": E.GL_POINT_BIT, "ptransfer": E.GL_PIXEL_MODE_BIT}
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


#: what a rule's call does after its flushes (when it changed something)
_AFTER = {"glColorMaterial": _after_color_material, "glEnable": _after_enable, "glDisable": _after_enable}
