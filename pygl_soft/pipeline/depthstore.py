"""The per-fragment tests and writes after shading: stencil, depth, colour (one place for every primitive).

Order as llvmpipe's fragment shader runs them (the alpha test came
before): the stencil test (:mod:`.stencil`) with the depth test on the
fragments that pass it, the depth write through glDepthMask, then
blending and the colour mask (:func:`.fragment.write_colors`). Without a
depth (or stencil) buffer the test is not done, as GL says.
"""
from __future__ import annotations

import numpy as np

from ..core import enums as E

F32 = np.float32

__all__ = ["DEPTH_TESTS", "depth_values", "store"]

#: glDepthFunc's comparisons of a fragment's Z24 value against the buffer's
DEPTH_TESTS = {
    E.GL_NEVER: lambda a, b: np.zeros(a.shape, bool), E.GL_LESS: np.less, E.GL_EQUAL: np.equal,
    E.GL_LEQUAL: np.less_equal, E.GL_GREATER: np.greater, E.GL_NOTEQUAL: np.not_equal,
    E.GL_GEQUAL: np.greater_equal, E.GL_ALWAYS: lambda a, b: np.ones(a.shape, bool)}


def depth_values(z: np.ndarray) -> np.ndarray:
    """lp_bld_depth: the fragment z, NaN as 0, clamped to [0, 1], as ``round_half_even(fl(z * 16777215))``."""
    with np.errstate(invalid="ignore"):
        z = np.clip(np.nan_to_num(z, nan=0.0), F32(0), F32(1)).astype(F32)
        return np.rint((z * F32(16777215)).astype(F32)).astype(np.uint32)


def store(ctx, face: int, px: np.ndarray, py: np.ndarray, zi, out: np.ndarray) -> None:
    """Test and write the fragments at (px, py) with depth values ``zi`` (None: no depth test) and colours ``out``.

    ``face`` selects the stencil state (0 front, 1 back).
    """
    from .fragment import write_colors
    from .stencil import stencil_depth

    if E.GL_STENCIL_TEST in ctx.ff.enables and ctx.stencil is not None:  # no stencil buffer: no test
        test = None if zi is None else (
            lambda sel: DEPTH_TESTS[ctx.ff.depth_func](zi[sel], ctx.depth[py[sel], px[sel]]))
        s_pass, z_pass = stencil_depth(ctx, face, px, py, test)
        passed = s_pass & z_pass
        px, py, out = px[passed], py[passed], out[passed]
        if zi is not None:
            zi = zi[passed]
            if ctx.ff.depth_mask:
                ctx.depth[py, px] = zi
    elif zi is not None:
        passed = DEPTH_TESTS[ctx.ff.depth_func](zi, ctx.depth[py, px])
        px, py, out, zi = px[passed], py[passed], out[passed], zi[passed]
        if ctx.ff.depth_mask:
            ctx.depth[py, px] = zi
    ctx.color[py, px] = write_colors(ctx, out, ctx.color[py, px])
