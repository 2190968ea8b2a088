"""Vertex transform: object -> clip -> window coordinates, as Mesa + llvmpipe compute them.

* MVP = P * MV, computed at draw time by Mesa's matrix product
  (``_mesa_update_modelview_project``; the modelview is analysed first when
  it changed). The fixed-function vertex program applies it as MUL + 3 MAD
  over the matrix columns: ``((c0*x + c1*y) + c2*z) + c3*w``, every product
  and sum rounded separately (measured in the shared notes: 100% on 3,000
  points; nested P*(MV*v) 13.9%, fused 50.6%).
* Window (llvmpipe's draw module, ``draw_llvm`` viewport): ``oow = fl(1/w)``,
  ``c_win = fma(fl(c*oow), scale, translate)`` for x, y, z; ``oow`` is kept
  as the fourth component. Scale/translate are ``W/2``, ``W/2 + X`` (float)
  and ``fl(0.5*(f - n))``, ``fl(0.5*(n + f))`` in double then float
  (``_mesa_get_viewport_xform``).
* A vertex is inside the view volume iff ``-w <= x <= w``, ``-w <= y <= w``,
  ``-w <= z <= w`` (no guard band for an RGBA8 target with depth; see
  :mod:`.clip`).
"""
from __future__ import annotations

import numpy as np

from ..soft.linearf import fma_f32
from .matrices import Matrix

F32 = np.float32

__all__ = ["mvp_matrix", "transform_points", "to_window", "viewport_xform"]


def mvp_matrix(stacks) -> Matrix:
    """The combined matrix the draw uses: ``P * MV`` by Mesa's product (after :func:`.validate.update_state`)."""
    return Matrix.product(stacks.projection.top, stacks.modelview.top)


def transform_points(m: np.ndarray, p: np.ndarray) -> np.ndarray:
    """(N, 4) float32: ``((c0*x + c1*y) + c2*z) + c3*w`` with columns ``c_k = m[4k:4k+4]``."""
    m = np.asarray(m, F32).reshape(4, 4)  # row k = column k of the GL matrix
    p = np.asarray(p, F32)
    with np.errstate(all="ignore"):
        out = p[:, 0:1] * m[0]
        for k in range(1, 4):
            out = out + p[:, k:k + 1] * m[k]
    return out.astype(F32)


def viewport_xform(viewport, depth_range, flip_height: int | None = None):
    """(scale, translate), each (3,) float32, from glViewport / glDepthRange.

    ``flip_height``: the height of a y-inverted (window-system) framebuffer;
    st_atom_viewport.c then negates the y scale and takes ``translate_y =
    fb_height - translate_y`` (float32), so window y runs top to bottom.
    """
    x, y, w, h = (F32(v) for v in viewport)
    hw, hh = F32(F32(0.5) * w), F32(F32(0.5) * h)
    n, f = float(depth_range[0]), float(depth_range[1])
    scale = np.array([hw, hh, F32(0.5 * (f - n))], F32)
    translate = np.array([F32(hw + x), F32(hh + y), F32(0.5 * (n + f))], F32)
    if flip_height is not None:
        scale[1] = -scale[1]
        translate[1] = F32(F32(flip_height) - translate[1])
    return scale, translate


def to_window(clip: np.ndarray, scale: np.ndarray, translate: np.ndarray) -> np.ndarray:
    """(N, 4) float32 window coordinates (x, y, z, 1/w)."""
    with np.errstate(all="ignore"):
        oow = (F32(1) / clip[:, 3]).astype(F32)
        out = np.empty_like(clip)
        for k in range(3):
            out[:, k] = fma_f32((clip[:, k] * oow).astype(F32), scale[k], translate[k])
        out[:, 3] = oow
    return out
