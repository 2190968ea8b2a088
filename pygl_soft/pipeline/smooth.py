"""GL_LINE_SMOOTH and GL_POINT_SMOOTH: the draw module's aaline / aapoint stages (Mesa 22.3 llvmpipe).

llvmpipe installs ``draw_pipe_aaline.c`` and ``draw_pipe_aapoint.c``
(``lp_context.c``); with smoothing on, every line or point becomes two
triangles drawn by llvmpipe's triangle setup under the draw module's
"no cull" rasteriser state (``draw_get_rasterizer_no_cull``: no culling,
offset or stipple; ``front_ccw = 1`` unflipped, so the stencil's facing is
the triangles' winding as GL_CW reads it), with a fragment shader that
multiplies the output alpha by a coverage computed from an extra
perspective-interpolated varying (``nir_draw_helpers.c``):

* lines (``aaline_line``): ``a = atan2f(dy, dx)``, ``c = cosf(a)``, ``s =
  sinf(a)`` (glibc's, called here through ctypes), ``half_length =
  0.5*sqrtf(dx*dx + dy*dy)`` then doubled below 0.5 or else + 0.5;
  ``half_width`` 1 for widths <= 1, else ``0.5*w + 0.5``; the corners move
  by ``(-+0.5*c -+ hw*s, -+0.5*s +- hw*c)``; the varying is ``(-+hw, hw,
  -+hl, hl)``; coverage ``sat(v.y - |v.x|) * sat(v.w - |v.z|)``; triangles
  (v2, v1, v0), (v3, v1, v2);
* points (``aapoint_point``): radius 1 for sizes <= 2, else ``size/2``
  (a per-vertex size: half of it); ``k = 1 - 2/r + 1/r^2`` (``k = 1/r``
  first, float32); corners ``-+r``; the varying ``(-+1, -+1, k, 1)``;
  ``d = x*x + y*y``, discard where ``1 < d``; the select is written
  ``k >= d ? (1 - d) * (1 / (1 - k)) : 1`` (so the inside of the inner
  circle gets a factor >= 1 and the ring gets 1: measured, smooth points
  come out as hard discs); triangles (v0, v1, v2), (v0, v2, v3).
"""
from __future__ import annotations

import ctypes
import ctypes.util

import numpy as np

from ..core import enums as E
from . import interp, raster
from .depthstore import depth_values, store
from .fragment import alpha_passes, apply_units, color_ops, interpolate_extras, sample_unit
from .geomstate import is_front, scissored

F32 = np.float32

__all__ = ["aaline_quad", "aapoint_quad", "draw_aa_lines", "draw_aa_points"]

_libm = ctypes.CDLL(ctypes.util.find_library("m") or "libm.so.6")
for _name in ("atan2f", "cosf", "sinf", "sqrtf"):
    getattr(_libm, _name).restype = ctypes.c_float
_libm.atan2f.argtypes = [ctypes.c_float, ctypes.c_float]
_libm.cosf.argtypes = _libm.sinf.argtypes = _libm.sqrtf.argtypes = [ctypes.c_float]


def _f(x) -> np.float32:
    return F32(x)


def aaline_quad(p0, p1, width: float):
    """``aaline_line``: four corner positions (4, 2) and varyings (4, 4), float32, for the line p0 -> p1."""
    hw = F32(1.0) if width <= 1.0 else F32(F32(F32(0.5) * F32(width)) + F32(0.5))
    with np.errstate(all="ignore"):
        dx, dy = F32(F32(p1[0]) - F32(p0[0])), F32(F32(p1[1]) - F32(p0[1]))
        a = F32(_libm.atan2f(float(dy), float(dx)))
        c, s = F32(_libm.cosf(float(a))), F32(_libm.sinf(float(a)))
        hl = F32(F32(0.5) * F32(_libm.sqrtf(float(F32(F32(dx * dx) + F32(dy * dy))))))
        hl = F32(F32(2) * hl) if hl < 0.5 else F32(hl + F32(0.5))
        tl = F32(0.5)
        offs = []
        for sl, sw in ((-1, 1), (-1, -1), (1, 1), (1, -1)):
            l, w = F32(sl * tl), F32(sw * hw)
            offs.append((F32(F32(l * c) - F32(w * s)), F32(F32(l * s) + F32(w * c))))
        base = [p0, p0, p1, p1]
        pos = np.array([[F32(F32(b[0]) + o[0]), F32(F32(b[1]) + o[1])] for b, o in zip(base, offs)], F32)
    var = np.array([[-hw, hw, -hl, hl], [hw, hw, -hl, hl], [-hw, hw, hl, hl], [hw, hw, hl, hl]], F32)
    return pos, var


def aapoint_quad(p, radius):
    """``aapoint_point``: corner positions (4, 2) and varyings (4, 4) of a point of ``radius``."""
    r = F32(radius)
    with np.errstate(all="ignore"):
        k = F32(F32(1) / r)
        k = F32(F32(F32(1) - F32(F32(2) * k)) + F32(k * k))
        x, y = F32(p[0]), F32(p[1])
        pos = np.array([[x - r, y - r], [x + r, y - r], [x + r, y + r], [x - r, y + r]], F32)
    var = np.array([[-1, -1, k, 1], [1, -1, k, 1], [1, 1, k, 1], [-1, 1, k, 1]], F32)
    return pos, var


def _coverage_line(v):
    with np.errstate(all="ignore"):
        t0 = np.clip((v[:, 1] - np.abs(v[:, 0])).astype(F32), F32(0), F32(1))
        t1 = np.clip((v[:, 3] - np.abs(v[:, 2])).astype(F32), F32(0), F32(1))
        return (t0 * t1).astype(F32), None


def _coverage_point(v):
    with np.errstate(all="ignore"):
        d = ((v[:, 0] * v[:, 0]).astype(F32) + (v[:, 1] * v[:, 1]).astype(F32)).astype(F32)
        k, one = v[:, 2], v[:, 3]
        kill = one < d
        cov = ((F32(1) / (one - k).astype(F32)).astype(F32) * (one - d).astype(F32)).astype(F32)
        sel = np.where(k >= d, cov, one).astype(F32)
    return sel, kill


def _shaded_groups(s):
    from .draw import _shaded_groups as groups

    return groups(s)


def _draw_aa_triangle(ctx, t, win, colors, tc, aa, units, flat, extras, const, coverage):
    """One aaline / aapoint triangle through llvmpipe's triangle setup and the lowered fragment shader."""
    s = raster.setup_triangle(win, t, ctx.width, ctx.height, bottom_edge=ctx.draw_surfaces.flip_y)
    if s is None:
        return
    xs, ys, cov = _shaded_groups(s)
    cov = scissored(ctx, xs, ys, cov)
    if not cov.any():
        return
    order = list(s.order)
    p = win[order]
    terms = interp.plane_setup(p)
    oow = p[:, 3:4]
    with np.errstate(all="ignore"):
        r = (F32(1) / interp.evaluate(interp.planes(terms, oow), xs, ys)[:, 0]).astype(F32)[:, None]

        def persp(a):
            return (interp.evaluate(interp.planes(terms, (a[order] * oow).astype(F32)), xs, ys) * r).astype(F32)

        const_color, const_tc = const
        if const_color is not None:
            color = np.broadcast_to(const_color, (xs.size, 4))
        elif flat:
            color = np.broadcast_to(colors[order[2]], (xs.size, 4))
        else:
            color = persp(colors)
        texels = {}
        for unit, (target, tex, state, verdict) in units:
            st = np.broadcast_to(const_tc[unit], (xs.size, 4)).astype(F32) if unit in const_tc else persp(tc[:, unit])
            rq = (F32(1) / st[:, 3]).astype(F32)
            coords = (st * rq[:, None]).astype(F32)
            texels[unit] = sample_unit(target, tex, state, verdict, coords, 4, ctx.ff.unit_lod_bias.get(unit, 0.0),
                                       seamless=E.GL_TEXTURE_CUBE_MAP_SEAMLESS in ctx.ff.enables)
        out = apply_units(ctx, units, texels, np.asarray(color, F32))
        ex = interpolate_extras(extras or {}, order, terms, oow, r, xs, ys, flat)
        out = np.array(color_ops(ctx, out, ex), F32)
        factor, kill = coverage(persp(aa))
        out[:, 3] = (out[:, 3] * factor).astype(F32)  # the lowered store to FRAG_RESULT_COLOR
    if kill is not None:
        cov = cov & ~kill
    passed = alpha_passes(ctx, out)
    if passed is not None:
        cov = cov & passed
    px, py, out = xs[cov], ys[cov], out[cov]
    zi = None
    if E.GL_DEPTH_TEST in ctx.ff.enables and ctx.depth is not None:
        z = interp.evaluate(interp.planes(terms, p[:, 2:3]), px, py)[:, 0]
        zi = depth_values(z, ctx)
    # the no-cull rasteriser's front_ccw = 1 (no framebuffer flip): GL_CW's reading of the area
    store(ctx, 0 if is_front(s.order[0] != int(t[0]), E.GL_CW) else 1, px, py, zi, out)


def _emit(ctx, src, pos, var, tris, win, colors, tc, units, flat, extras, const, coverage):
    """Draw the quad: copies of the vertices ``src`` with new x, y and the varying ``var``, two triangles."""
    idx = list(src)
    w = win[idx].copy()
    w[:, :2] = pos
    ex = {k: v[idx] for k, v in extras.items()}
    for t in tris:
        _draw_aa_triangle(ctx, t, w, colors[idx], tc[idx], var, units, flat, ex, const, coverage)


def draw_aa_lines(ctx, pairs, win, colors, tc, units, flat, extras, width, const=(None, {})):
    """Draw the lines (i, j) of ``pairs`` as aaline quads (after clipping and stipple)."""
    from .fragment import FLAT_EXTRAS

    for i, j in pairs:
        p0, p1 = win[i], win[j]
        if not (np.isfinite(p0[:2]).all() and np.isfinite(p1[:2]).all()):
            continue
        src = [i, i, j, j]
        colors4 = colors[src]
        extras4 = {k: v[src] for k, v in extras.items()}
        if flat:  # flatshade_line_1: the provoking (second) vertex's colours on a copy of the first
            colors4 = colors[[j] * 4]
            extras4 = {k: (extras[k][[j] * 4] if k in FLAT_EXTRAS else v) for k, v in extras4.items()}
        pos, var = aaline_quad(p0, p1, width)
        _emit(ctx, (0, 1, 2, 3), pos, var, ((2, 1, 0), (3, 1, 2)), win[src], colors4, tc[src], units, flat,
              extras4, const, _coverage_line)


def draw_aa_points(ctx, idx, win, colors, tc, units, flat, extras, sizes, per_vertex: bool, const=(None, {})):
    """Draw the points ``idx`` as aapoint quads; ``sizes`` (N,) the draw's (or per-vertex) sizes."""
    for i in idx:
        p = win[i]
        if not np.isfinite(p[:2]).all():
            continue
        size = F32(sizes[i])
        if per_vertex:
            radius = F32(F32(0.5) * size)
        else:
            radius = F32(1) if size <= 2.0 else F32(F32(0.5) * size)
        pos, var = aapoint_quad(p, radius)
        _emit(ctx, (i, i, i, i), pos, var, ((0, 1, 2), (0, 2, 3)), win, colors, tc, units, flat, extras, const,
              _coverage_point)
