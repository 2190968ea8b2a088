"""The stencil test and its operations on the 8-bit stencil buffer (GL 4.6 section 17.3.3).

State (:class:`StencilState`, ``ctx.stencil_state``): per face (0 front,
1 back, as Mesa's ``gl_stencil_attrib`` with ``_BackFace == 1``) the
function, reference, value mask, the three operations and the write mask.
The reference is stored as given and clamped to [0, 255] where it is used
and read back (``_mesa_get_stencil_ref``, ``main/stencil.h``; measured:
ref 0x1C3 with REPLACE writes 255, not 0xC3). Masks are 32-bit unsigned,
initially 0xFF (``_mesa_init_stencil``; measured), only their low 8 bits act.

:func:`stencil_depth` runs the stencil test, then the depth test on the
stencil-passing fragments, updating the stencil buffer with the fail /
depth-fail / pass operation and the write mask as llvmpipe's
``lp_build_depth_stencil_test`` does (``gallivm/lp_bld_depth.c``):
``new = (old & ~writemask) | (op(old) & writemask)``.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..core import enums as E

__all__ = ["StencilState", "FUNCS", "OPS", "stencil_state", "clamped_ref", "stencil_depth"]

#: the comparison functions, ``(ref & mask) FUNC (stencil & mask)``
FUNCS = {
    E.GL_NEVER: lambda a, b: np.zeros(np.shape(b), bool), E.GL_LESS: np.less, E.GL_EQUAL: np.equal,
    E.GL_LEQUAL: np.less_equal, E.GL_GREATER: np.greater, E.GL_NOTEQUAL: np.not_equal,
    E.GL_GEQUAL: np.greater_equal, E.GL_ALWAYS: lambda a, b: np.ones(np.shape(b), bool)}

#: the operations on an int32 stencil value ``s`` with reference ``ref``
OPS = {
    E.GL_KEEP: lambda s, ref: s,
    E.GL_ZERO: lambda s, ref: np.zeros_like(s),
    E.GL_REPLACE: lambda s, ref: np.full_like(s, ref),
    E.GL_INCR: lambda s, ref: np.minimum(s + 1, 255),  # clamped
    E.GL_INCR_WRAP: lambda s, ref: (s + 1) & 0xFF,
    E.GL_DECR: lambda s, ref: np.maximum(s - 1, 0),
    E.GL_DECR_WRAP: lambda s, ref: (s - 1) & 0xFF,
    E.GL_INVERT: lambda s, ref: ~s & 0xFF,
}


@dataclass
class StencilState:
    """glStencilFunc / Op / Mask state, front (index 0) and back (index 1), and glClearStencil's value."""

    func: list = field(default_factory=lambda: [E.GL_ALWAYS, E.GL_ALWAYS])
    ref: list = field(default_factory=lambda: [0, 0])
    value_mask: list = field(default_factory=lambda: [0xFF, 0xFF])  # _mesa_init_stencil: 2^8 - 1
    fail: list = field(default_factory=lambda: [E.GL_KEEP, E.GL_KEEP])
    zfail: list = field(default_factory=lambda: [E.GL_KEEP, E.GL_KEEP])
    zpass: list = field(default_factory=lambda: [E.GL_KEEP, E.GL_KEEP])
    write_mask: list = field(default_factory=lambda: [0xFF, 0xFF])
    clear: int = 0


def stencil_state(ctx) -> StencilState:
    """The context's stencil state (created on first use)."""
    st = getattr(ctx, "stencil_state", None)
    if st is None:
        st = ctx.stencil_state = StencilState()
    return st


def clamped_ref(ref: int) -> int:
    """The reference clamped to the 8-bit buffer's range [0, 255] (``_mesa_get_stencil_ref``)."""
    return min(max(int(ref), 0), 255)


def stencil_depth(ctx, face: int, px: np.ndarray, py: np.ndarray, depth_test):
    """Run the stencil test and ``depth_test`` on fragments at (px, py); update the stencil buffer.

    Parameters
    ----------
    ctx : Context
    face : int
        0 for front-facing fragments (points, lines, front triangles), 1 for back.
    px, py : ndarray
        Pixel coordinates of the fragments (after the alpha test), each pixel once.
    depth_test : callable or None
        ``depth_test(mask) -> bool array`` over the fragments selected by
        ``mask`` (the stencil-passing ones); None when GL_DEPTH_TEST is off
        (every fragment passes the depth test).

    Returns
    -------
    (ndarray of bool, ndarray of bool)
        ``(stencil_pass, depth_pass)`` over all fragments; ``depth_pass`` is
        only meaningful where ``stencil_pass`` holds. The caller writes
        depth and colour where both hold.
    """
    st = stencil_state(ctx)
    ref = clamped_ref(st.ref[face])
    vm = st.value_mask[face] & 0xFF
    old = ctx.stencil[py, px].astype(np.int32)
    s_pass = FUNCS[st.func[face]](np.int32(ref & vm), old & vm)
    if depth_test is None:
        z_pass = np.ones(old.shape, bool)
    else:
        z_pass = np.zeros(old.shape, bool)
        if s_pass.any():
            z_pass[s_pass] = depth_test(s_pass)
    new = old.copy()
    for sel, op in ((~s_pass, st.fail[face]), (s_pass & ~z_pass, st.zfail[face]), (s_pass & z_pass, st.zpass[face])):
        if sel.any() and op != E.GL_KEEP:
            new[sel] = OPS[op](old[sel], ref)
    wm = st.write_mask[face] & 0xFF
    new = (old & ~wm) | (new & wm)
    ctx.stencil[py, px] = new.astype(np.uint8)
    return s_pass, z_pass
