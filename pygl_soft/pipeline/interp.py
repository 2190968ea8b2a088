"""Attribute planes and their evaluation, as llvmpipe's setup and fragment JIT compute them.

Setup (``lp_state_setup.c``: ``init_args``, ``calc_coef4``), float32, every
operation rounded, no fused multiply-add, with the vertices in setup order
(after the orientation swap):

    x0c = x0 - 0.5,  y0c = y0 - 0.5
    dx01 = x0 - x1, dy01 = y0 - y1, dx20 = x2 - x0, dy20 = y2 - y0
    ooa  = 1 / (dx01*dy20 - dy01*dx20)
    dadx = da01*fl(dy20*ooa) - da20*fl(dy01*ooa)
    dady = da20*fl(dx01*ooa) - da01*fl(dx20*ooa)
    a0   = a_0 - (dadx*x0c + dady*y0c)

with ``da01 = a_0 - a_1``, ``da20 = a_2 - a_0``. Perspective-corrected
inputs (texture coordinates, smooth colours: ``LP_INTERP_PERSPECTIVE``)
are first multiplied by each vertex's 1/w (``apply_perspective_corr``).

At framebuffer pixel (x, y) (integers; a0 is based at the origin):
``v = fma(dady, y, fma(dadx, x, a0))``; a perspective input is then
``v * fl(1 / w_plane)`` where ``w_plane`` is the 1/w plane evaluated the same
way (``lp_bld_interp.c``; a multiply by the reciprocal, not a divide).
"""
from __future__ import annotations

import numpy as np

from ..soft.linearf import fma_f32 as _fma_exact

F32 = np.float32

__all__ = ["plane_setup", "planes", "evaluate", "fma_f32", "plane_setup_batch", "planes_batch", "evaluate_rows",
           "evaluate_at", "fma_f32_flat", "exact_columns", "plane_grain"]

_MID_MASK = np.int64(0x1FFFFFFF)   # the float64 mantissa bits below float32's
_MID = np.int64(0x10000000)        # ... holding exactly half a float32 ulp
_EXP32 = np.uint32(0x7F800000)


def fma_f32(a, b, c) -> np.ndarray:
    """Correctly rounded float32 ``a * b + c`` (:func:`pygl_soft.soft.linearf.fma_f32`'s bits, faster).

    The float64 product of two float32 values is exact; the float64 sum,
    rounded to float32, is the fused result unless the sum was rounded
    onto a float32 midpoint (then the second rounding may go the wrong
    way) or lies in float32's denormal range (its midpoints sit elsewhere).
    Only those few elements take the exact round-to-odd form.
    """
    with np.errstate(invalid="ignore", over="ignore"):
        s = np.multiply(a, b, dtype=np.float64)
        s = np.add(s, c) if s.shape != np.broadcast_shapes(s.shape, np.shape(c)) else np.add(s, c, out=s)
        r = s.astype(F32)
        _fix_fma(a, b, c, s, r)
        return r


def _fix_fma(a, b, c, s, r) -> None:
    """Redo, exactly, the elements of ``r`` (float32 of the float64 sums ``s``) a double rounding may have spoilt.

    ``a``, ``b``, ``c`` broadcast to ``s``'s shape (see :func:`_fix_flat`).
    """
    _fix_flat(*(_flat_getter(np.asarray(v, F32), s.shape) for v in (a, b, c)), s.reshape(-1), r.reshape(-1))


def _flat_getter(v: np.ndarray, shape):
    """``i -> v`` broadcast to ``shape``, flattened, at the flat indices ``i``."""
    if v.shape == shape:
        flat = v.reshape(-1)
        return lambda i: flat[i]
    full = np.broadcast_to(v, shape)
    return lambda i: full[np.unravel_index(i, shape)]


def _fix_flat(get_a, get_b, get_c, s: np.ndarray, r: np.ndarray, tiny: bool = True) -> None:
    """:func:`_fix_fma` on 1-D views ``s``, ``r``; ``get_x(i)`` gives an operand's values at flat indices ``i``.

    Candidates: sums on a float32 midpoint, and sums in float32's denormal
    range (whose midpoints sit elsewhere; ``tiny=False``: the caller knows
    there are none). A candidate whose float64 sum was exact (its TwoSum
    error is zero) was rounded once, correctly: common, as ``x*dadx + a0``
    with ``x`` a power of two; only the rest take the exact round-to-odd form.
    """
    suspect = (s.view(np.int64) & _MID_MASK) == _MID
    if tiny:
        small = (r.view(np.uint32) & _EXP32) == 0
        if small.any():
            suspect |= small & (s != 0)
    if not suspect.any():
        return
    i = np.flatnonzero(suspect)
    a, b, c = get_a(i), get_b(i), get_c(i)
    p, sv = a.astype(np.float64) * b, s[i]
    bb = sv - p
    inexact = ((p - (sv - bb)) + (c.astype(np.float64) - bb)) != 0
    if inexact.any():
        r[i[inexact]] = _fma_exact(a[inexact], b[inexact], c[inexact])


#: elements per block of :func:`fma_f32_flat` (its float64 scratch stays in cache)
FMA_BLOCK = 1 << 15


def fma_f32_flat(a: np.ndarray, b: np.ndarray, c: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """:func:`fma_f32` of three equal-length 1-D float32 arrays, block by block (no large temporaries)."""
    n = a.shape[0]
    if out is None:
        out = np.empty(n, F32)
    s = np.empty(min(n, FMA_BLOCK), np.float64)
    with np.errstate(invalid="ignore", over="ignore"):
        for i in range(0, n, FMA_BLOCK):
            j = min(i + FMA_BLOCK, n)
            ss, rr = s[:j - i], out[i:j]
            np.multiply(a[i:j], b[i:j], out=ss, dtype=np.float64)
            np.add(ss, c[i:j], out=ss)
            np.copyto(rr, ss, casting="same_kind")
            ai, bi, ci = a[i:j], b[i:j], c[i:j]
            _fix_flat(ai.__getitem__, bi.__getitem__, ci.__getitem__, ss, rr)
    return out


def plane_setup(p: np.ndarray):
    """The per-triangle terms of the planes from the three setup-order positions ``p`` (3, >=2)."""
    p = np.asarray(p, F32)
    x0, y0 = p[0, 0], p[0, 1]
    with np.errstate(all="ignore"):
        x0c, y0c = F32(x0 - F32(0.5)), F32(y0 - F32(0.5))
        dx01, dy01 = F32(x0 - p[1, 0]), F32(y0 - p[1, 1])
        dx20, dy20 = F32(p[2, 0] - x0), F32(p[2, 1] - y0)
        ooa = F32(F32(1) / F32(F32(dx01 * dy20) - F32(dy01 * dx20)))
        return dict(x0c=x0c, y0c=y0c, dy20_ooa=F32(dy20 * ooa), dy01_ooa=F32(dy01 * ooa),
                    dx20_ooa=F32(dx20 * ooa), dx01_ooa=F32(dx01 * ooa))


def planes(terms: dict, a: np.ndarray):
    """(a0, dadx, dady), each (K,) float32, for attribute values ``a`` (3, K) at the vertices."""
    a = np.asarray(a, F32)
    with np.errstate(all="ignore"):
        da01 = (a[0] - a[1]).astype(F32)
        da20 = (a[2] - a[0]).astype(F32)
        dadx = ((da01 * terms["dy20_ooa"]).astype(F32) - (da20 * terms["dy01_ooa"]).astype(F32)).astype(F32)
        dady = ((da20 * terms["dx01_ooa"]).astype(F32) - (da01 * terms["dx20_ooa"]).astype(F32)).astype(F32)
        at0 = ((dadx * terms["x0c"]).astype(F32) + (dady * terms["y0c"]).astype(F32)).astype(F32)
        a0 = (a[0] - at0).astype(F32)
    return a0, dadx, dady


def evaluate(plane, xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
    """(N, K) float32 plane values at integer pixels ``xs``, ``ys`` ((N,) int arrays).

    ``fma(dady, y, fma(dadx, x, a0))`` per column, computed cheaply where the
    result cannot differ: the inner fma once per distinct x, and a column
    whose derivative is zero keeps its (nonzero) value, since
    ``fma(0, v, a) == a`` for ``a != 0`` (a zero ``a`` can change sign, so
    it takes the full path).
    """
    a0, dadx, dady = (np.asarray(v, F32) for v in plane)
    xs = np.asarray(xs, np.int64)
    ys = np.asarray(ys, np.int64)
    n, k = xs.shape[0], a0.shape[0]
    out = np.empty((n, k), F32)
    if n == 0:
        return out
    xmin = int(xs.min())
    xr = np.arange(xmin, int(xs.max()) + 1, dtype=F32)[:, None]
    xi = xs - xmin
    yf = ys.astype(F32)[:, None]
    for j in range(k):
        if dadx[j] == 0 and dady[j] == 0 and a0[j] != 0:
            out[:, j] = a0[j]
            continue
        inner_x = fma_f32(dadx[j], xr, a0[j])[:, 0]
        inner = inner_x[xi]
        if dady[j] == 0 and np.all(inner_x != 0):
            out[:, j] = inner
        else:
            out[:, j] = fma_f32(dady[j], yf[:, 0], inner)
    return out


# ----------------------------------------------------------------------------------------------
# The same planes for many triangles at once (pipeline/tribatch.py): every operation as above,
# elementwise over the triangles, so each triangle's bits are those of its own setup.

def plane_setup_batch(p: np.ndarray) -> dict:
    """:func:`plane_setup`'s terms for T triangles: ``p`` (T, 3, >=2) setup-order positions -> (T,) arrays."""
    p = np.asarray(p, F32)
    x0, y0 = p[:, 0, 0], p[:, 0, 1]
    with np.errstate(all="ignore"):
        x0c, y0c = x0 - F32(0.5), y0 - F32(0.5)
        dx01, dy01 = x0 - p[:, 1, 0], y0 - p[:, 1, 1]
        dx20, dy20 = p[:, 2, 0] - x0, p[:, 2, 1] - y0
        ooa = F32(1) / (dx01 * dy20 - dy01 * dx20)
        return dict(x0c=x0c, y0c=y0c, dy20_ooa=dy20 * ooa, dy01_ooa=dy01 * ooa, dx20_ooa=dx20 * ooa,
                    dx01_ooa=dx01 * ooa)


def planes_batch(terms: dict, a: np.ndarray):
    """:func:`planes` for T triangles: attribute values ``a`` (T, 3, K) -> (a0, dadx, dady), each (T, K)."""
    a = np.asarray(a, F32)
    t = {k: v[:, None] for k, v in terms.items()}
    with np.errstate(all="ignore"):
        da01 = a[:, 0] - a[:, 1]
        da20 = a[:, 2] - a[:, 0]
        dadx = da01 * t["dy20_ooa"] - da20 * t["dy01_ooa"]
        dady = da20 * t["dx01_ooa"] - da01 * t["dx20_ooa"]
        a0 = a[:, 0] - (dadx * t["x0c"] + dady * t["y0c"])
    return a0, dadx, dady


def exact_columns(plane, xmax: float, ymax: float) -> np.ndarray:
    """(K,) bool: column k of the (T, K) ``plane`` needs no double-rounding check at pixels up to (xmax, ymax).

    The float64 sums of ``fma(dady, y, fma(dadx, x, a0))`` are then exact for
    every triangle and every pixel ``0 <= x <= xmax``, ``0 <= y <= ymax``, so
    their one rounding to float32 is the fused result. With ``g`` the least
    ulp of the three coefficients (:func:`plane_grain`), every partial sum is
    a multiple of ``g``, and a multiple of ``g`` below ``2^53 g`` in magnitude
    is a float64. The bound ``B = |a0| + |dadx| xmax + |dady| ymax`` is
    doubled for the rounding of the inner result and of ``B`` itself. NaN or
    infinite coefficients fail the test.
    """
    return _exact_columns(plane, xmax, ymax)[0]


def plane_grain(plane) -> tuple:
    """(coefficients, g): the (3, T, K) float64 ``|a0|, |dadx|, |dady|`` and (T, K) ``g``, their least float32 ulp.

    For integer pixels every partial sum of ``fma(dady, y, fma(dadx, x, a0))``
    is a multiple of ``g`` (``dadx*x`` of ulp(dadx); the inner result, exact
    or rounded, of min(ulp(a0), ulp(dadx)); ``dady*y`` of ulp(dady)). A zero
    coefficient adds nothing (its ulp is taken as infinite); a denormal's
    ulp is 2^-149.
    """
    coeffs = np.abs(np.stack([np.asarray(v, F32) for v in plane]).astype(np.float64))
    with np.errstate(all="ignore"):
        _, e = np.frexp(coeffs)
        ulp = np.where(coeffs == 0, np.inf, np.ldexp(1.0, np.maximum(e - 24, -149)))
    return coeffs, ulp.min(axis=0)


def _exact_columns(plane, xmax: float, ymax: float) -> tuple:
    """(exact, normal), each (K,) bool: :func:`exact_columns`, and "no result is a nonzero denormal".

    ``normal``: every coefficient finite and ``g >= 2^-126``, so that a
    nonzero fused result (a multiple of ``g``) is at least the least normal
    float32: :func:`_fix_flat` need not look for denormal sums.
    """
    coeffs, g = plane_grain(plane)
    with np.errstate(all="ignore"):
        bound = coeffs[0] + coeffs[1] * float(xmax) + coeffs[2] * float(ymax)
        ok = 2 * bound < np.ldexp(g, 53)
        normal = np.isfinite(coeffs).all(axis=0) & (g >= 2.0 ** -126)
    return ok.all(axis=0), normal.all(axis=0)


def evaluate_rows(plane, tri4: np.ndarray, x4: np.ndarray, y4: np.ndarray, y2: np.ndarray | None = None,
                  extent: tuple | None = None) -> np.ndarray:
    """(K, R, 2, L) float32 plane values over rows of 4x2 pixel groups laid side by side.

    ``plane`` holds (T, K) arrays (:func:`planes_batch`); ``tri4``, ``x4``,
    ``y4`` are (R, L) arrays giving, for each pixel of a group's first row,
    its triangle and framebuffer column and row (float32); the second row
    is the next framebuffer row (``y2``, optional: the (R, 2, L) rows
    ``y4, y4 + 1``; ``extent``, optional: ``(x4.max(), y4.max() + 1)``). The values are :func:`evaluate`'s,
    ``fma(dady, y, fma(dadx, x, a0))``: the inner fma once per pixel of the
    first rows, the outer once per pixel; a plane column and a few rows at
    a time, so that the float64 scratch stays in cache.
    """
    a0, dadx, dady = (np.asarray(v, F32) for v in plane)
    k = a0.shape[1]
    rows, length = tri4.shape
    if rows and extent is None:
        extent = (float(x4.max()), float(y4.max()) + 1)
    exact, normal = _exact_columns(plane, *extent) if rows else (np.ones(k, bool), np.ones(k, bool))
    if y2 is None:
        y2 = np.stack([y4, y4 + F32(1)], axis=1)                    # (R, 2, L)
    rb = max(1, FMA_BLOCK // (2 * length))
    out = np.empty((k, rows, 2, length), F32)
    m = min(rb, rows)
    s_in, s_out = np.empty((m, length), np.float64), np.empty((m, 2, length), np.float64)
    inner, ax, ay, a = (np.empty((m, length), F32) for _ in range(4))
    with np.errstate(invalid="ignore", over="ignore"):
        for j in range(k):
            cx, cy, c0 = (np.ascontiguousarray(v[:, j]) for v in (dadx, dady, a0))
            # fma(+-0, x, a0) is a0 itself for a finite nonzero a0 (a plane constant along x)
            flat_x = bool((cx == 0).all() and (c0 != 0).all() and np.isfinite(c0).all())
            for r0 in range(0, rows, rb):
                r1 = min(r0 + rb, rows)
                t, xb, yb = tri4[r0:r1], x4[r0:r1], y2[r0:r1]
                n = r1 - r0
                si, so, o = s_in[:n], s_out[:n], out[j, r0:r1]
                # each pixel's triangle's coefficients (indices in range: "wrap" only skips the check)
                ayb = cy.take(t, out=ay[:n], mode="wrap")
                inn = c0.take(t, out=inner[:n], mode="wrap")
                if not flat_x:
                    axb, ab = (c.take(t, out=buf[:n], mode="wrap") for c, buf in ((cx, ax), (c0, a)))
                    np.multiply(axb, xb, out=si, dtype=np.float64)
                    np.add(si, ab, out=si)
                    np.copyto(inn, si, casting="same_kind")
                if not exact[j] and not flat_x:
                    fa, fx, fc = axb.reshape(-1), xb.reshape(-1), ab.reshape(-1)
                    _fix_flat(fa.__getitem__, fx.__getitem__, fc.__getitem__, si.reshape(-1), inn.reshape(-1),
                              tiny=not normal[j])
                np.multiply(ayb[:, None, :], yb, out=so, dtype=np.float64)
                np.add(so, inn[:, None, :], out=so)
                np.copyto(o, so, casting="same_kind")
                if exact[j]:
                    continue
                # (row, dy, column) -> (row, column) of the operands broadcast over dy
                fy, fi, fyb = ayb.reshape(-1), inn.reshape(-1), yb.reshape(-1)
                half = lambda i: (i // (2 * length)) * length + i % length  # noqa: E731
                _fix_flat(lambda i: fy[half(i)], fyb.__getitem__, lambda i: fi[half(i)], so.reshape(-1),
                          o.reshape(-1), tiny=not normal[j])
    return out


def evaluate_at(plane, tri: np.ndarray, xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
    """(N, K) float32 values of the (T, K) planes ``plane`` of triangle ``tri[i]`` at pixel ``(xs[i], ys[i])``."""
    a0, dadx, dady = (np.asarray(v, F32) for v in plane)
    x, y = xs.astype(F32), ys.astype(F32)
    out = np.empty((a0.shape[1], tri.shape[0]), F32)
    exact = exact_columns(plane, float(xs.max()), float(ys.max())) if tri.size else np.ones(a0.shape[1], bool)
    for j in range(a0.shape[1]):
        cx, cy, c0 = (np.ascontiguousarray(v[:, j]) for v in (dadx, dady, a0))
        if exact[j]:  # the float64 sums are exact: one rounding (exact_columns)
            with np.errstate(invalid="ignore", over="ignore"):
                inner = (cx[tri].astype(np.float64) * x + c0[tri]).astype(F32)
                np.copyto(out[j], cy[tri].astype(np.float64) * y + inner, casting="same_kind")
        else:
            fma_f32_flat(cy[tri], y, fma_f32_flat(cx[tri], x, c0[tri]), out[j])
    return out.T
