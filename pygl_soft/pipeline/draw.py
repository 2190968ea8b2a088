"""A fixed-function draw: vertices -> triangles -> fragments -> colour buffer.

Stages: :mod:`.validate` (the state update), :mod:`.transform` (MVP and
viewport), :mod:`.primitives` (triangle order), :mod:`.clip` (the draw
module's pipeline when a vertex is outside), :mod:`.raster` (setup and
coverage), :mod:`.interp` (planes), :mod:`.fragment` (texturing and
store), :mod:`.texenv`.

Each triangle is shaded over the 4x2 pixel groups of its box (x a
multiple of 4, even rows) that hold a covered pixel: llvmpipe runs the
fragment shader on 2x2 quads (the texture LOD comes from each quad's
differences, helper pixels included, all from the triangle's own planes)
inside 8-wide vectors of 4x2 pixels; only covered pixels are written.
Units 0-7 are applied in order, each environment taking the previous
unit's result (GL_PREVIOUS) and the primary colour entering unit 0.

After the environments (:func:`.fragment.apply_units`) come the colour
sum and fog (:func:`.fragment.color_ops`, :mod:`.fog`), the alpha test
(:func:`.fragment.alpha_passes`), the depth test (GL_DEPTH_TEST,
glDepthFunc, glDepthMask, on the 24-bit depth buffer), then blending and
the colour mask (:func:`.fragment.write_colors`, :mod:`.blend`). Not
modelled yet (a draw using them raises NotImplementedError): points and
lines, the stencil test, logic ops, lighting.
"""
from __future__ import annotations

import numpy as np

from ..core import enums as E
from . import interp, raster, transform
from .clip import clip_masks, clip_triangle, pipeline_triangles
from .fragment import (FLAT_EXTRAS, FRAGMENT_CAPS, alpha_passes, apply_units, color_ops, interpolate_extras,
                       sample_unit, unit_texture, vertex_extras, write_colors)
from .primitives import triangle_indices
from .texgen import generate
from .state import MAX_TEXTURE_UNITS
from .validate import update_state

F32 = np.float32

__all__ = ["draw_arrays"]

#: capabilities a draw handles: modelled (the depth test) or without effect here (dither,
#: multisample on a single-sample target; seamless cube filtering is read by the texture stage)
_HARMLESS = {E.GL_DITHER, E.GL_MULTISAMPLE, E.GL_TEXTURE_CUBE_MAP_SEAMLESS, E.GL_DEPTH_TEST,
             E.GL_NORMALIZE, E.GL_RESCALE_NORMAL}  # normals: pipeline/normals.py (texgen)

_DEPTH_TESTS = {
    E.GL_NEVER: lambda a, b: np.zeros(a.shape, bool), E.GL_LESS: np.less, E.GL_EQUAL: np.equal,
    E.GL_LEQUAL: np.less_equal, E.GL_GREATER: np.greater, E.GL_NOTEQUAL: np.not_equal,
    E.GL_GEQUAL: np.greater_equal, E.GL_ALWAYS: lambda a, b: np.ones(a.shape, bool)}


def _check_supported(ctx):
    bad = [c for c in ctx.ff.enables if c not in _HARMLESS and c not in FRAGMENT_CAPS]
    if bad:
        raise NotImplementedError("glEnable state not modelled yet: " + ", ".join(f"0x{c:04X}" for c in sorted(bad)))


def draw_arrays(ctx, mode: int, positions: np.ndarray, colors: np.ndarray, texcoords: np.ndarray,
                normals: np.ndarray | None = None, indexed: bool = False) -> None:
    """Draw ``positions`` (N, 4 object coordinates) as primitive ``mode``.

    ``colors`` is (N, 4), ``texcoords`` (N, units, 4) float32, ``normals``
    (N, 3) (default: the current normal), as captured by glVertex. When a
    vertex lies outside the view volume the draw takes the draw module's
    pipeline (decomposition order and clipper of :mod:`.clip`).

    ``indexed``: the draw is indexed (glDrawElements, a display list's
    vertices: ``vbo_save`` draws them with an index buffer). llvmpipe's
    vbuf then splits GL_QUADS as (0, 1, 3), (1, 2, 3) even when smooth
    (``lp_setup_draw_elements``; measured). A list replayed by glCallList
    (``ctx.lists.replaying``) is indexed.
    """
    lists = getattr(ctx, "lists", None)
    indexed = indexed or bool(lists is not None and lists.replaying)
    _check_supported(ctx)
    ff = ctx.ff
    flat = ff.shade_model == E.GL_FLAT
    n = positions.shape[0]
    update_state(ctx)
    mvp = transform.mvp_matrix(ff.matrices)
    units = [(u, unit_texture(ctx, u)) for u in range(MAX_TEXTURE_UNITS)]
    units = [(u, found) for u, found in units if found is not None]
    clip = transform.transform_points(mvp.m, positions)
    scale, translate = transform.viewport_xform(ff.viewport, ff.depth_range)
    win = transform.to_window(clip, scale, translate)
    # colours are clamped to [0, 1] at the vertex (GL_CLAMP_VERTEX_COLOR is TRUE)
    colors = np.clip(np.nan_to_num(np.asarray(colors, F32), nan=0.0), F32(0), F32(1)).astype(F32)
    tc = np.array(texcoords, F32).reshape(n, -1, 4)
    if normals is None:  # the current normal for every vertex
        from .normals import current_normal

        normals = np.broadcast_to(current_normal(ctx), (n, 3))
    # glTexGen on the units that sample (pipeline/texgen.py), then the texture matrix
    tc = generate(ctx, [u for u, _ in units], positions, normals, tc)
    for u in ff.matrices.texmat_enabled:
        # ffvertex_prog.c: the texture matrix as MUL + 3 MAD over its columns, like the MVP
        tc[:, u] = transform.transform_points(ff.matrices.texture(u).top.m, tc[:, u])
    extras = vertex_extras(ctx, positions)  # fog coordinate (pipeline/fragment.py)
    masks = clip_masks(clip)
    if not masks.any():
        tris = triangle_indices(mode, n, flat=flat or indexed)
    else:
        verts = {"clip": list(clip), "win": list(win), "color": list(colors), "tc": list(tc)}
        verts.update({k: list(v) for k, v in extras.items()})
        tris = []
        for t in pipeline_triangles(mode, n):
            tris += clip_triangle(t, masks, verts, scale, translate,
                                  ("color",) + tuple(k for k in extras if k in FLAT_EXTRAS) if flat else ())
        win = np.array(verts["win"], F32).reshape(-1, 4)
        colors = np.array(verts["color"], F32).reshape(-1, 4)
        tc = np.array(verts["tc"], F32).reshape(len(verts["tc"]), -1, 4)
        extras = {k: np.array(verts[k], F32).reshape(-1, 4) for k in extras}
    for t in tris:
        _draw_triangle(ctx, t, win, colors, tc, units, flat, extras)


def _shaded_groups(s: raster.Setup):
    """Pixel coordinates of the 4x2 groups with coverage, laid out 4 wide (2 rows per group), and the mask."""
    x0, y0, x1, y1 = s.bbox
    bx0, by0 = x0 & ~3, y0 & ~1
    bx1, by1 = x1 | 3, y1 | 1
    gw, gh = (bx1 - bx0 + 1) // 4, (by1 - by0 + 1) // 2
    ys, xs = np.mgrid[by0:by1 + 1, bx0:bx1 + 1]
    cov = raster.coverage(s, xs, ys) & (xs >= x0) & (xs <= x1) & (ys >= y0) & (ys <= y1)

    def groups(a):  # (gh*2, gw*4) -> (gh, gw, 2, 4)
        return a.reshape(gh, 2, gw, 4).transpose(0, 2, 1, 3)

    cov_g = groups(cov)
    keep = cov_g.any(axis=(2, 3))
    sel = lambda a: groups(a)[keep].reshape(-1)  # noqa: E731  (G*2*4,) rows of 4
    return sel(xs), sel(ys), sel(cov)


def _draw_triangle(ctx, t, win, colors, tc, units, flat, extras=None):
    s = raster.setup_triangle(win, t, ctx.width, ctx.height)
    if s is None:
        return
    xs, ys, cov = _shaded_groups(s)
    if not cov.any():
        return
    order = list(s.order)
    p = win[order]
    terms = interp.plane_setup(p)
    oow = p[:, 3:4]
    w_plane = interp.planes(terms, oow)
    with np.errstate(all="ignore"):
        r = (F32(1) / interp.evaluate(w_plane, xs, ys)[:, 0]).astype(F32)[:, None]
    if flat:
        color = np.broadcast_to(colors[order[2]], (xs.size, 4))
    else:
        cp = (colors[order] * oow).astype(F32)
        color = (interp.evaluate(interp.planes(terms, cp), xs, ys) * r).astype(F32)
    texels = {}
    for unit, (target, tex, state, verdict) in units:
        tp = (tc[order, unit] * oow).astype(F32)
        st = (interp.evaluate(interp.planes(terms, tp), xs, ys) * r).astype(F32)
        with np.errstate(all="ignore"):
            rq = (F32(1) / st[:, 3]).astype(F32)
            # all four projected: a cube map's shadow reference is q * (1/q) (pipeline/fragment.py)
            coords = (st * rq[:, None]).astype(F32)
        # the groups are stacked as rows of 4: 2x2 quads and 8-wide vectors stay whole
        texels[unit] = sample_unit(target, tex, state, verdict, coords, 4, ctx.ff.unit_lod_bias.get(unit, 0.0),
                                   seamless=E.GL_TEXTURE_CUBE_MAP_SEAMLESS in ctx.ff.enables)
    # every unit is sampled first (texture_env_crossbar), then the environments run in order
    out = apply_units(ctx, units, texels, np.asarray(color, F32))
    # fog, then the alpha test (before the depth test: failing fragments write no depth)
    ex = interpolate_extras(extras or {}, order, terms, oow, r, xs, ys, flat)
    out = color_ops(ctx, out, ex)
    passed = alpha_passes(ctx, out)
    if passed is not None:
        cov = cov & passed
    px, py, out = xs[cov], ys[cov], out[cov]
    if E.GL_DEPTH_TEST in ctx.ff.enables:
        # position z is a linear (not perspective) plane; lp_bld_depth: the fragment z, clamped
        # to [0, 1], becomes round_half_even(fl(z * 16777215)) and is compared as an integer
        zp = interp.planes(terms, p[:, 2:3])
        z = interp.evaluate(zp, px, py)[:, 0]
        with np.errstate(invalid="ignore"):
            z = np.clip(np.nan_to_num(z, nan=0.0), F32(0), F32(1)).astype(F32)
            zi = np.rint((z * F32(16777215)).astype(F32)).astype(np.uint32)
        passed = _DEPTH_TESTS[ctx.ff.depth_func](zi, ctx.depth[py, px])
        px, py, out, zi = px[passed], py[passed], out[passed], zi[passed]
        if ctx.ff.depth_mask:
            ctx.depth[py, px] = zi
    ctx.color[py, px] = write_colors(ctx, out, ctx.color[py, px])
