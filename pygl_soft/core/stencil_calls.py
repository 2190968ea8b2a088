"""glStencilFunc / glStencilOp / glStencilMask (and their Separate forms), glClearStencil.

Follows Mesa's ``main/stencil.c``: the non-separate calls set the front
(0) and back (1) state alike; the Separate forms take GL_FRONT, GL_BACK or
GL_FRONT_AND_BACK (anything else: GL_INVALID_ENUM, checked before the
function or operations). The state lives in :mod:`pygl_soft.pipeline.stencil`.

Queries (``main/get.c``): STENCIL_REF reads the reference clamped to
[0, 255]; the value and write masks are unsigned 32-bit, so glGetIntegerv
of 0xFFFFFFFF gives 2147483647 and glGetFloatv 4294967296.0 (measured);
STENCIL_CLEAR_VALUE is the value as given (glClearStencil(-3) reads -3,
measured); STENCIL_BITS is 8.
"""
from __future__ import annotations

from . import enums as E
from .entry import entry
from .errors import invalid_enum
from ..pipeline.stencil import FUNCS, OPS, clamped_ref, stencil_state

__all__ = ["glStencilFunc", "glStencilFuncSeparate", "glStencilOp", "glStencilOpSeparate", "glStencilMask",
           "glStencilMaskSeparate", "glClearStencil"]

_FACES = {E.GL_FRONT: (0,), E.GL_BACK: (1,), E.GL_FRONT_AND_BACK: (0, 1)}


def _faces(face, name: str):
    face = int(face)
    if face not in _FACES:
        raise invalid_enum(f"{name}(face=0x{face:04X})")
    return _FACES[face]


def _func(func, name: str) -> int:
    func = int(func)
    if func not in FUNCS:
        raise invalid_enum(f"{name}(func=0x{func:04X})")
    return func


def _ops(name: str, *ops) -> list:
    ops = [int(o) for o in ops]
    for o in ops:
        if o not in OPS:
            raise invalid_enum(f"{name}(0x{o:04X})")
    return ops


def _set_func(ctx, faces, func, ref, mask):
    st = stencil_state(ctx)
    for f in faces:
        st.func[f], st.ref[f], st.value_mask[f] = func, int(ref), int(mask) & 0xFFFFFFFF


def _set_ops(ctx, faces, ops):
    st = stencil_state(ctx)
    for f in faces:
        st.fail[f], st.zfail[f], st.zpass[f] = ops


@entry()
def glStencilFunc(ctx, func, ref, mask):
    """The stencil test of both faces: ``(ref & mask) func (stencil & mask)``."""
    _set_func(ctx, (0, 1), _func(func, "glStencilFunc"), ref, mask)


@entry()
def glStencilFuncSeparate(ctx, face, func, ref, mask):
    """The stencil test of ``face`` (GL_FRONT, GL_BACK, GL_FRONT_AND_BACK)."""
    faces = _faces(face, "glStencilFuncSeparate")
    _set_func(ctx, faces, _func(func, "glStencilFuncSeparate"), ref, mask)


@entry()
def glStencilOp(ctx, sfail, dpfail, dppass):
    """The operations of both faces on stencil fail, depth fail and depth pass."""
    _set_ops(ctx, (0, 1), _ops("glStencilOp", sfail, dpfail, dppass))


@entry()
def glStencilOpSeparate(ctx, face, sfail, dpfail, dppass):
    """The operations of ``face`` on stencil fail, depth fail and depth pass."""
    faces = _faces(face, "glStencilOpSeparate")
    _set_ops(ctx, faces, _ops("glStencilOpSeparate", sfail, dpfail, dppass))


@entry()
def glStencilMask(ctx, mask):
    """The stencil write mask of both faces (the front one also masks glClear)."""
    st = stencil_state(ctx)
    st.write_mask[0] = st.write_mask[1] = int(mask) & 0xFFFFFFFF


@entry()
def glStencilMaskSeparate(ctx, face, mask):
    """The stencil write mask of ``face``."""
    st = stencil_state(ctx)
    for f in _faces(face, "glStencilMaskSeparate"):
        st.write_mask[f] = int(mask) & 0xFFFFFFFF


@entry()
def glClearStencil(ctx, s):
    """The value glClear(GL_STENCIL_BUFFER_BIT) writes (its low 8 bits)."""
    stencil_state(ctx).clear = int(s)


def _register_queries():
    from . import queries

    reg = queries.register
    st = stencil_state
    # the masks are GLuint state (TYPE_UINT): glGetIntegerv clamps them to INT_MAX (measured),
    # glGetFloatv gives the unsigned value as a float
    for f, (func, ref, vmask, fail, zfail, zpass, wmask) in enumerate((
            (E.GL_STENCIL_FUNC, E.GL_STENCIL_REF, E.GL_STENCIL_VALUE_MASK, E.GL_STENCIL_FAIL,
             E.GL_STENCIL_PASS_DEPTH_FAIL, E.GL_STENCIL_PASS_DEPTH_PASS, E.GL_STENCIL_WRITEMASK),
            (E.GL_STENCIL_BACK_FUNC, E.GL_STENCIL_BACK_REF, E.GL_STENCIL_BACK_VALUE_MASK, E.GL_STENCIL_BACK_FAIL,
             E.GL_STENCIL_BACK_PASS_DEPTH_FAIL, E.GL_STENCIL_BACK_PASS_DEPTH_PASS, E.GL_STENCIL_BACK_WRITEMASK))):
        reg(func, lambda ctx, f=f: [st(ctx).func[f]])
        reg(ref, lambda ctx, f=f: [clamped_ref(st(ctx).ref[f])])
        reg(vmask, lambda ctx, f=f: [int(st(ctx).value_mask[f])], unsigned=True)
        reg(fail, lambda ctx, f=f: [st(ctx).fail[f]])
        reg(zfail, lambda ctx, f=f: [st(ctx).zfail[f]])
        reg(zpass, lambda ctx, f=f: [st(ctx).zpass[f]])
        reg(wmask, lambda ctx, f=f: [int(st(ctx).write_mask[f])], unsigned=True)
    reg(E.GL_STENCIL_CLEAR_VALUE, lambda ctx: [st(ctx).clear])
    reg(E.GL_STENCIL_BITS, lambda ctx: [8])


_register_queries()
