"""Eye-space normals as Mesa's fixed-function vertex program computes them.

``ffvertex_prog.c`` ``get_transformed_normal`` (Mesa 22.3), for a program
that needs eye coordinates (every texgen mode but OBJECT_LINEAR does):

* ``n'_i = DP3(n, row i of STATE_MODELVIEW_MATRIX_INVTRANS)``: row ``i`` of
  the inverse transpose is column ``i`` of Mesa's inverse ``inv[4i:4i+3]``
  (the inverse the matrix flags chose, :mod:`.inverse`).
* GL_NORMALIZE: ``n' * RSQ(DP3(n', n'))``; otherwise GL_RESCALE_NORMAL:
  ``n' * STATE_NORMAL_SCALE`` with ``_ModelViewInvScale = 1/sqrtf(f)``,
  ``f = inv[2]^2 + inv[6]^2 + inv[10]^2`` (C float, left to right; 1.0 when
  the modelview is length preserving or ``f < 1e-12``; ``light.c``
  ``update_modelview_scale``). NORMALIZE wins when both are enabled.

llvmpipe's DP3 sums the products in reverse order, ``(z + y) + x``, each
product and sum rounded (the shared notes: 100% on texgen scenes); RSQ is
``1 / sqrt(x)``, both correctly rounded.
"""
from __future__ import annotations

import numpy as np

from ..core import enums as E

F32 = np.float32

__all__ = ["dp3", "dp4", "rsq", "eye_normals", "normal_scale", "current_normal"]

#: MAT_FLAG_TRANSLATION | MAT_FLAG_ROTATION (MAT_FLAGS_LENGTH_PRESERVING)
_LENGTH_PRESERVING = 0x4 | 0x2
_GEOMETRY = 0xFF


def dp3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """llvmpipe's DP3 on (N, >=3) arrays: ``(a.z*b.z + a.y*b.y) + a.x*b.x`` in float32."""
    a = np.asarray(a, F32)
    b = np.asarray(b, F32)
    with np.errstate(all="ignore"):
        s = (a[..., 2] * b[..., 2]).astype(F32) + (a[..., 1] * b[..., 1]).astype(F32)
        return (s.astype(F32) + (a[..., 0] * b[..., 0]).astype(F32)).astype(F32)


def dp4(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """llvmpipe's DP4: ``((a.w*b.w + a.z*b.z) + a.y*b.y) + a.x*b.x`` in float32."""
    a = np.asarray(a, F32)
    b = np.asarray(b, F32)
    with np.errstate(all="ignore"):
        s = (a[..., 3] * b[..., 3]).astype(F32)
        for k in (2, 1, 0):
            s = (s + (a[..., k] * b[..., k]).astype(F32)).astype(F32)
    return s


def rsq(x: np.ndarray) -> np.ndarray:
    """RSQ: ``1 / sqrt(x)`` in float32 (each step correctly rounded)."""
    with np.errstate(all="ignore"):
        return (F32(1) / np.sqrt(np.asarray(x, F32))).astype(F32)


def normal_scale(mv) -> np.float32:
    """``_ModelViewInvScale`` for a program needing eye coordinates (``update_modelview_scale``)."""
    if (_GEOMETRY & ~_LENGTH_PRESERVING & mv.flags) == 0:
        return F32(1)
    m = mv.inv
    with np.errstate(all="ignore"):
        f = F32(F32(F32(m[2] * m[2]) + F32(m[6] * m[6])) + F32(m[10] * m[10]))
        if f < F32(1e-12):
            f = F32(1)
        return F32(F32(1) / np.sqrt(f))


def eye_normals(ctx, normals: np.ndarray) -> np.ndarray:
    """(N, 3) float32 eye-space normals of the (N, 3) object normals (after :func:`.validate.update_state`)."""
    mv = ctx.ff.matrices.modelview.top
    inv = np.asarray(mv.inv, F32)
    n = np.asarray(normals, F32)[:, :3]
    out = np.stack([dp3(n, inv[4 * i:4 * i + 3]) for i in range(3)], axis=1).astype(F32)
    enables = ctx.ff.enables
    with np.errstate(all="ignore"):
        if E.GL_NORMALIZE in enables:
            out = (out * rsq(dp3(out, out))[:, None]).astype(F32)
        elif E.GL_RESCALE_NORMAL in enables:
            out = (out * normal_scale(mv)).astype(F32)
    return out


def current_normal(ctx) -> np.ndarray:
    """The current normal (glNormal), (3,) float32, initially (0, 0, 1)."""
    n = getattr(ctx.ff, "normal", None)
    if n is None:
        n = ctx.ff.normal = np.array([0, 0, 1], F32)
    return n
