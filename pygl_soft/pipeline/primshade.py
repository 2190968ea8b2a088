"""Shading the fragments of a point or a line (llvmpipe's fragment shader on setup-made planes).

Lines (:mod:`.lines`) and points (:mod:`.points`) build their own attribute
planes (``lp_setup_line.c``, ``lp_setup_point.c``); from there on a
fragment goes through the same stages as a triangle's (:mod:`.draw`):
perspective-correct inputs are ``plane(x, y) * fl(1 / w_plane(x, y))``
(:func:`.interp.evaluate`), the texture units sample over the 4x2 pixel
groups of the box (helper pixels included), then the environments, colour
sum and fog, the alpha test, the stencil test (always the front state:
points and lines are front-facing), the 24-bit depth test and the colour
store.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..core import enums as E
from . import interp
from .depthstore import depth_values, store
from .geomstate import scissored
from .fragment import FLAT_EXTRAS, alpha_passes, apply_units, color_ops, sample_unit

F32 = np.float32

__all__ = ["Prim", "pixel_groups", "shade"]


@dataclass
class Prim:
    """A set-up point or line: how it turns per-vertex values into planes.

    ``verts``: the vertex indices in the order ``coef`` takes them;
    ``provoking``: the vertex whose flat attributes apply; ``coef(a)``:
    ``(a0, dadx, dady)`` of the values ``a`` ((len(verts), K) float32)
    interpolated linearly (``linear_coef`` / ``constant_coef``).
    """

    verts: tuple
    provoking: int
    coef: Callable


def pixel_groups(bbox, cover: Callable):
    """Pixels of the 4x2 groups of ``bbox`` (inclusive x0, y0, x1, y1) holding a covered pixel.

    ``cover(xs, ys)`` gives coverage; returns (xs, ys, cov) flat, rows of 4
    (2x2 quads and 8-wide vectors stay whole, as in :mod:`.draw`).
    """
    x0, y0, x1, y1 = bbox
    bx0, by0 = x0 & ~3, y0 & ~1
    bx1, by1 = x1 | 3, y1 | 1
    gw, gh = (bx1 - bx0 + 1) // 4, (by1 - by0 + 1) // 2
    ys, xs = np.mgrid[by0:by1 + 1, bx0:bx1 + 1]
    cov = cover(xs, ys) & (xs >= x0) & (xs <= x1) & (ys >= y0) & (ys <= y1)

    def groups(a):  # (gh*2, gw*4) -> (gh, gw, 2, 4)
        return a.reshape(gh, 2, gw, 4).transpose(0, 2, 1, 3)

    keep = groups(cov).any(axis=(2, 3))
    sel = lambda a: groups(a)[keep].reshape(-1)  # noqa: E731
    return sel(xs), sel(ys), sel(cov)


def shade(ctx, prim: Prim, xs, ys, cov, win, colors, tc, units, flat: bool, extras: dict,
          const=(None, {}), tc_planes=None, scissor_extra_row: bool = False) -> None:
    """Shade the pixels ``xs``, ``ys`` of ``prim`` and store the covered ones (``cov``).

    ``const``: (constant colour or None, {unit: constant coordinate}), the inputs
    ``filter_fp_input_mask`` turns into constants (:func:`.draw.prepare`).
    ``tc_planes``: {unit: (a0, dadx, dady)} perspective planes replacing those
    units' coordinates (point sprites' GL_COORD_REPLACE, :func:`.points.sprite_planes`).
    ``scissor_extra_row``: see :func:`.geomstate.scissored`.
    """
    tc_planes = tc_planes or {}
    # the scissor box masks points' and lines' pixels as triangles' (sprites: geomstate.scissored)
    cov = scissored(ctx, xs, ys, cov, scissor_extra_row)
    if getattr(ctx.ff, "stipple_points_lines", False):  # a draw with a stippled filled face: pipeline/stipple.py
        from .stipple import mask as stipple_mask

        cov = cov & stipple_mask(ctx, xs, ys)
    if not cov.any():
        return
    v = list(prim.verts)
    oow = win[v, 3:4].astype(F32)
    with np.errstate(all="ignore"):
        r = (F32(1) / interp.evaluate(prim.coef(oow), xs, ys)[:, 0]).astype(F32)[:, None]

        def persp(a):  # LP_INTERP_PERSPECTIVE: the plane of a/w, times 1/w at the fragment
            return (interp.evaluate(prim.coef((a[v] * oow).astype(F32)), xs, ys) * r).astype(F32)

        const_color, const_tc = const
        if const_color is not None:
            color = np.broadcast_to(const_color, (xs.size, 4))
        elif flat:
            color = np.broadcast_to(colors[prim.provoking], (xs.size, 4))
        else:
            color = persp(colors)
        texels = {}
        for unit, (target, tex, state, verdict) in units:
            if unit in tc_planes:
                st = (interp.evaluate(tc_planes[unit], xs, ys) * r).astype(F32)
            elif unit in const_tc:
                st = np.broadcast_to(const_tc[unit], (xs.size, 4)).astype(F32)
            else:
                st = persp(tc[:, unit])
            rq = (F32(1) / st[:, 3]).astype(F32)
            coords = (st * rq[:, None]).astype(F32)
            texels[unit] = sample_unit(target, tex, state, verdict, coords, 4, ctx.ff.unit_lod_bias.get(unit, 0.0),
                                       seamless=E.GL_TEXTURE_CUBE_MAP_SEAMLESS in ctx.ff.enables)
        out = apply_units(ctx, units, texels, np.asarray(color, F32))
        ex = {k: (np.broadcast_to(a[prim.provoking], (xs.size, 4)) if flat and k in FLAT_EXTRAS else persp(a))
              for k, a in (extras or {}).items()}
    out = color_ops(ctx, out, ex)
    passed = alpha_passes(ctx, out)
    if passed is not None:
        cov = cov & passed
    px, py, out = xs[cov], ys[cov], out[cov]
    zi = None
    if E.GL_DEPTH_TEST in ctx.ff.enables and ctx.depth is not None:  # no depth buffer: no test
        # the position's z is a linear plane; lp_bld_depth: clamp to [0, 1], rint(z * 16777215)
        z = interp.evaluate(prim.coef(win[v, 2:3].astype(F32)), px, py)[:, 0]
        zi = depth_values(z, ctx)
    # the front stencil state: llvmpipe's point and line setup pass frontfacing = TRUE (no face
    # slot in a fixed-function fragment shader), so even the edges of a back-facing
    # glPolygonMode(GL_LINE) polygon use it (measured)
    store(ctx, 0, px, py, zi, out)
