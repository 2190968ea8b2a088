"""Texture coordinates of util_blitter's full-level quad, as llvmpipe interpolates them.

util_gen_mipmap blits level L-1 onto level L through ``util_blitter_blit``
(``src/gallium/auxiliary/util/u_blitter.c``).  For a whole level the quad
covers the destination, n x m pixels, with texture coordinates 0 at its left
/ top edge and 1 at its right / bottom edge (``get_texcoords``: x1/width,
x2/width), drawn as a fan of four vertices v0 (0,0), v1 (n,0), v2 (n,m),
v3 (0,m) in gallium's y-down window space.  The draw module splits the fan
into (v0, v1, v2) and (v0, v2, v3); both are clockwise there, so llvmpipe's
setup swaps their first two vertices and builds its attribute planes from
(v1, v0, v2) and (v2, v0, v3).  Each pixel centre takes the plane of the
triangle that covers it; centres exactly on the diagonal belong to the first.

The plane arithmetic is llvmpipe's float32 setup (``lp_setup_tri.c`` /
``lp_bld_interp.c``, see docs "Rasterization"): every product rounded, no
fused setup, and per pixel ``fma(dady, y, fma(dadx, x, a0'))``.  So a
coordinate is *not* exactly ``(i + 0.5) / n`` for sizes that are not powers
of two; the difference is what made the float formats miss by one ulp.

Measured: a linear-ramp RGBA32F texture (texel = its index), whose level 1
returns ``s * W - 0.5`` exactly, matched this model on 9 sizes from 7x1 to
255x13 (every texel), and the full mipmap chains below depend on it.
"""
from __future__ import annotations

import numpy as np

from .linearf import fma_f32

F32 = np.float32

__all__ = ["quad_coords", "layer_coords_3d"]


def _f(x):
    return np.float32(x)


def _plane(p0, p1, p2):
    """llvmpipe's float32 plane of one attribute: (dadx, dady, a0').

    ``p*`` are (x, y, a) in setup order (already swapped for orientation).
    """
    (x0, y0, a0), (x1, y1, a1), (x2, y2, a2) = [tuple(_f(c) for c in p) for p in (p0, p1, p2)]
    x0c = _f(x0 - _f(0.5))
    y0c = _f(y0 - _f(0.5))
    dx01, dy01 = _f(x0 - x1), _f(y0 - y1)
    dx20, dy20 = _f(x2 - x0), _f(y2 - y0)
    ooa = _f(_f(1.0) / _f(_f(dx01 * dy20) - _f(dy01 * dx20)))
    da01, da20 = _f(a0 - a1), _f(a2 - a0)
    dadx = _f(_f(da01 * _f(dy20 * ooa)) - _f(da20 * _f(dy01 * ooa)))
    dady = _f(_f(da20 * _f(dx01 * ooa)) - _f(da01 * _f(dx20 * ooa)))
    a0p = _f(a0 - _f(_f(dadx * x0c) + _f(dady * y0c)))
    return dadx, dady, a0p


def _evaluate(plane, x, y):
    """``fma(dady, y, fma(dadx, x, a0'))`` at integer pixel coordinates."""
    dadx, dady, a0p = plane
    return fma_f32(dady, y.astype(F32), fma_f32(dadx, x.astype(F32), a0p))


def quad_coords(n: int, m: int):
    """The (s, t) llvmpipe samples at each pixel of an n x m destination level.

    Parameters
    ----------
    n, m : int
        Destination width and height (m = 1 for 1D images).

    Returns
    -------
    s, t : numpy.ndarray
        float32 arrays of shape (m, n); row 0 is the first row in memory.
    """
    X, Y = np.meshgrid(np.arange(n, dtype=np.float64), np.arange(m, dtype=np.float64))
    verts = ((0, 0, 0.0, 0.0), (n, 0, 1.0, 0.0), (n, m, 1.0, 1.0), (0, m, 0.0, 1.0))
    # Pixel centres on or above-right of the diagonal v0-v2 (y-down) are in
    # the first triangle; the centre (x+.5, y+.5) is compared exactly.
    first = (2 * Y + 1) * n <= (2 * X + 1) * m
    out = []
    for a in (2, 3):
        v = [(p[0], p[1], p[a]) for p in verts]
        t1 = _plane(v[1], v[0], v[2])
        t2 = _plane(v[2], v[0], v[3])
        out.append(np.where(first, _evaluate(t1, X, Y), _evaluate(t2, X, Y)).astype(F32))
    return out[0], out[1]


def layer_coords_3d(dst_depth: int, src_depth: int) -> np.ndarray:
    """The r coordinate of each destination slice of a 3D level blit.

    ``do_blits`` (u_blitter.c) draws slice k with the source slice
    ``src_z = k * (sd / (float)dd) + 0.5 / dd * sd`` (the centre offset is
    computed in double, then stored in a float), and ``get_texcoords``
    divides by the source depth; the quad's r is constant, so the
    interpolated value is exact.  C float arithmetic, no fused operations.
    Measured 100% on RGBA8 and RGBA32F for 7 sizes up to 16x16x5.
    """
    k = np.arange(dst_depth).astype(F32)
    step = F32(src_depth) / F32(dst_depth)
    offset = F32(0.5 / dst_depth * src_depth)
    z = ((k * step).astype(F32) + offset).astype(F32)
    return (z / F32(src_depth)).astype(F32)
