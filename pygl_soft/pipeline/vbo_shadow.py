"""Mesa's vbo copy of the current attributes, as the pixel rectangles see it.

glBitmap, glDrawPixels and glCopyPixels run the current fixed-function
fragment shader behind a vertex shader that writes only the position, the
colour and texture coordinate 0 (:mod:`.pixelrect`). Whether that shader
reads a unit's coordinate (and the secondary colour) as a varying or as the
constant current value depends on the last draw's vertex format
(``VertexProgram._VaryingInputs``, ``filter_fp_input_mask``), and the
constant is ``ctx->Current`` as Mesa's vbo module has copied it so far,
lazily (``vbo_exec_api.c``, ``FLUSH_UPDATE_CURRENT``).

Both come from the context's one replay of Mesa's vbo exec module over the
call log, :class:`pygl_soft.core.vbo_exec.VboExec` (which state calls flush,
display lists call by call, the last draw's vertex format), which
core/attrib_calls.py's glPushAttrib / glPopAttrib read too; this module only
answers the pixel rectangles' questions from it. Measured:
tests/test_pixelrect_textured.py.
"""
from __future__ import annotations

import numpy as np

from ..core import enums as E
from ..core.vbo_exec import _DEFAULT_TC, UNKNOWN, _in_list, engine_view

F32 = np.float32

__all__ = ["UNKNOWN", "track_current", "note_draw", "current_texcoord", "current_secondary", "secondary_mode",
           "reads_varying"]


def track_current(ctx) -> None:
    """Advance the context's replay over the calls logged so far (from glRasterPos / glWindowPos: outside a
    display list the call log is the context's own, which the replay keeps hold of)."""
    if not _in_list(ctx) or getattr(ctx.ff, "vbo_exec", None) is not None:
        engine_view(ctx)


def note_draw(ctx, varying) -> None:
    """pipeline/draw.py ``prepare``: a draw with this vertex format (None: every attribute) happens now.

    Immediate-mode draws are the shadow's to time (it supersedes these notes); for array draws the
    secondary colour array's state is noted with it.
    """
    m = engine_view(ctx)
    arrays = getattr(ctx, "arrays", None)
    sec = varying is None or bool(arrays is not None and arrays.secondary_color.enabled)
    ctx.ff.vp_note = (varying, m.pos if m is not UNKNOWN else None, sec)


def current_texcoord(ctx, unit: int):
    """``ctx->Current.Attrib[VERT_ATTRIB_TEX0 + unit]`` as Mesa holds it now, or :data:`UNKNOWN`.

    Cross-checked with pygl_soft's current value: where the shadow's exec value
    differs from it, something the log does not show set it (UNKNOWN).
    """
    m = engine_view(ctx)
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
    m = engine_view(ctx)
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

    m = engine_view(ctx)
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


