"""Points as llvmpipe draws them: GL's legacy (non-sprite) rule (``lp_setup_point.c``, Mesa 22.3).

llvmpipe draws every point itself (``draw_wide_point_threshold`` 10000).
Without point sprites or multisampling (``legacy_points``):

* ``x0 = util_iround(256 * x)``, ``y0 = util_iround(256 * y)`` (window
  coordinates, no half-pixel offset; :func:`.lines.iround`);
* the size (``CLAMP(size, GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX)``, at most
  255) becomes a whole number of pixels:
  ``max(256, (util_iround(256*size) + 127) & ~255) >> 8`` (so 1.5 -> 1, 2.5 -> 2);
* width 1: the pixel ``(x0 >> 8, y0 >> 8)``; odd width w: the box from
  ``(x0 >> 8) - (w - 1)/2``; even: from ``((x0 + 128) >> 8) - w/2``, w pixels
  wide; every pixel of the box (clipped to the framebuffer) is drawn;
* every attribute is the vertex's (``constant_coef``; perspective inputs
  as ``a * (1/w)`` times ``fl(1 / (1/w))`` at the fragment); z is the vertex's.

A point whose vertex lies outside the view volume is dropped (the draw
module's ``clip_point``; no guard band on this path).

With GL_POINT_DISTANCE_ATTENUATION other than (1, 0, 0) the fixed-function
vertex program writes a per-vertex size (:func:`attenuated_sizes`,
``ffvertex_prog.c`` ``build_atten_pointsize``) that llvmpipe's point setup
uses instead of glPointSize (``point_size_per_vertex``).
"""
from __future__ import annotations

import numpy as np

from .lines import iround
from .primshade import Prim, pixel_groups, shade

F32 = np.float32

__all__ = ["point_box", "draw_points", "attenuated_sizes", "size_extra", "sprite_rect", "sprite_planes"]


def point_box(x: float, y: float, size: float, bottom_edge: bool = False):
    """The inclusive pixel box (x0, y0, x1, y1) of a legacy point, before the framebuffer clip.

    ``bottom_edge``: a y-inverted window's ``bottom_edge_rule`` (lp_setup_point.c: ``y0 - adj``).
    """
    x0, y0 = iround(F32(256) * F32(x)), iround(F32(256) * F32(y)) - (1 if bottom_edge else 0)
    w = max(256, (iround(F32(256) * F32(size)) + 127) & ~255) >> 8
    if w == 1:
        bx, by = x0 >> 8, y0 >> 8
    elif w & 1:
        bx, by = (x0 >> 8) - (w - 1) // 2, (y0 >> 8) - (w - 1) // 2
    else:
        bx, by = ((x0 + 128) >> 8) - w // 2, ((y0 + 128) >> 8) - w // 2
    return bx, by, bx + w - 1, by + w - 1


def attenuated_sizes(ctx, positions: np.ndarray) -> np.ndarray:
    """(N,) float32 point sizes of ``build_atten_pointsize`` for object positions (N, 4).

    ``d = |ez|`` with the eye z a DP4 of the position and the modelview's
    third row (``get_eye_position_z``; gallivm: ``((x*m2 + y*m6) + z*m10) +
    w*m14``, unfused); ``f = d*(d*c + b) + a`` (two MADs, lowered to MUL +
    ADD: llvmpipe sets ``lower_ffma32``); ``size * (1 / sqrt(|f|))`` (RSQ of
    the absolute value, ``lp_build_rsqrt``: a division by a true sqrt); then
    MAX with ``max(GL_POINT_SIZE_MIN, 1)`` and MIN with ``min(GL_POINT_SIZE_MAX,
    255)`` (``STATE_POINT_SIZE_CLAMPED``). GL_POINT_FADE_THRESHOLD_SIZE does
    nothing here (no fade in the fixed-function program).
    """
    from ..core.raster_calls import raster_state

    st = raster_state(ctx)
    m = np.asarray(ctx.ff.matrices.modelview.top.m, F32).reshape(-1)
    p = np.asarray(positions, F32)
    a, b, c = (F32(v) for v in st.point_attenuation)
    with np.errstate(all="ignore"):
        ez = (p[:, 0] * m[2]).astype(F32)
        for k, j in ((1, 6), (2, 10), (3, 14)):
            ez = (ez + (p[:, k] * m[j]).astype(F32)).astype(F32)
        d = np.abs(ez)
        f = (d * c).astype(F32)
        f = (f + b).astype(F32)
        f = (d * f).astype(F32)
        f = (f + a).astype(F32)
        r = (F32(1) / np.sqrt(np.abs(f)).astype(F32)).astype(F32)
        size = (r * F32(st.point_size)).astype(F32)
    lo = st.point_size_min if st.point_size_min >= 1.0 else 1.0
    hi = st.point_size_max if st.point_size_max <= 255.0 else 255.0
    # fmax / fmin return the other operand for a NaN (LLVM maxnum / minnum)
    size = np.fmin(np.fmax(size, F32(lo)), F32(hi)).astype(F32)
    return size


def size_extra(ctx, mode: int, positions: np.ndarray) -> dict:
    """``{"psize": (N, 4)}`` (the size in x) when the draw needs attenuated point sizes, else ``{}``.

    Only points and triangles drawn as GL_POINT (:mod:`.polymode`) read it; the
    clipper interpolates it like any other output.
    """
    from ..core import enums as E
    from ..core.raster_calls import raster_state

    if not raster_state(ctx).attenuated:
        return {}
    if mode != 0x0:
        if mode < 0x4:
            return {}
        from .polymode import effective_modes

        if E.GL_POINT not in effective_modes(ctx):
            return {}
    v = np.zeros((positions.shape[0], 4), F32)
    v[:, 0] = attenuated_sizes(ctx, positions)
    return {"psize": v}


def _constant(vals):
    vals = np.asarray(vals, F32)
    z = np.zeros(vals.shape[1], F32)
    return vals[0], z, z


def sprite_rect(x: float, y: float, size: float):
    """A point sprite's fixed-point rectangle (X0, Y0, X1, Y1) and its fixed width (``try_setup_point``, non-legacy).

    ``fixed_width = max(256, iround(256*size))``, ``X0 = iround(256*(x - 0.5)) -
    fixed_width/2``, ``X1 = X0 + fixed_width`` (likewise y); with the fill rule
    (``plane[0].c++``, ``plane[2].c++``) the pixels with ``X0 <= 256*px < X1``
    and ``Y0 <= 256*py < Y1`` are drawn.
    """
    fw = max(256, iround(F32(256) * F32(size)))
    x0 = iround(F32(256) * F32(F32(x) - F32(0.5))) - fw // 2
    y0 = iround(F32(256) * F32(F32(y) - F32(0.5))) - fw // 2
    return x0, y0, x0 + fw, y0 + fw, fw


def sprite_planes(p, fw: int, upper_left: bool):
    """``texcoord_coef``: the perspective (times 1/w) (a0, dadx, dady) of a replaced texture coordinate.

    ``s = 0.5 + (x - x0) * 256/fw``, ``t`` likewise in y, downwards when the
    pipe's origin is upper left (GL_LOWER_LEFT on the bottom-up target:
    ``SpriteOrigin == GL_UPPER_LEFT ^ Y_0_BOTTOM``), r = 0, q = 1; the ``0.5 -
    (...)`` is a double subtraction rounded to float once.
    """
    w0 = F32(p[3])
    x0, y0 = F32(F32(p[0]) - F32(0.5)), F32(F32(p[1]) - F32(0.5))
    step = F32(F32(256) / F32(fw))
    dady_t = step if upper_left else F32(-step)
    with np.errstate(all="ignore"):
        a_s = F32(0.5 - float(F32(F32(step * x0) + F32(F32(0) * y0))))
        a_t = F32(0.5 - float(F32(F32(F32(0) * x0) + F32(dady_t * y0))))
        a0 = np.array([a_s, a_t, 0, 0], F32)
        dadx = np.array([step, 0, 0, 0], F32)
        dady = np.array([0, dady_t, 0, 0], F32)
        a0, dadx, dady = (a0 * w0).astype(F32), (dadx * w0).astype(F32), (dady * w0).astype(F32)
    a0[2], dadx[2], dady[2] = 0, 0, 0
    a0[3] = w0  # q: w0 (perspective), so q/w is 1
    return a0, dadx, dady


def draw_points(ctx, win, colors, tc, units, flat, extras, masks, size, const=(None, {}), per_vertex=False):
    """Draw every vertex of ``win`` whose clip mask is 0 as a point of ``size``.

    ``size``: one size for all, or an (N,) array of per-vertex sizes (the
    vertex program's point size output, :func:`attenuated_sizes`), each
    limited to LP_MAX_POINT_WIDTH 255 (``lp_setup_point.c``). With
    GL_POINT_SPRITE the point is a quad of the exact size
    (:func:`sprite_rect`) and the units whose GL_COORD_REPLACE is set get
    :func:`sprite_planes` for their coordinates. With GL_POINT_SMOOTH (and no
    sprites) the draw module's aapoint stage draws them (:mod:`.smooth`);
    ``per_vertex`` tells it the sizes are the vertex program's.
    """
    from ..core import enums as E

    sizes = np.broadcast_to(np.asarray(size, F32), (win.shape[0],))
    sprite = E.GL_POINT_SPRITE in ctx.ff.enables
    if E.GL_POINT_SMOOTH in ctx.ff.enables and not sprite:  # st_atom_rasterizer.c: sprites win
        from .smooth import draw_aa_points

        from ..core.raster_calls import raster_state

        keep = [int(i) for i in np.flatnonzero(np.asarray(masks) == 0)]
        if not per_vertex:
            sizes = np.full(win.shape[0], raster_state(ctx).smooth_point_size(), F32)
        draw_aa_points(ctx, keep, win, colors, tc, units, flat, extras, sizes, per_vertex, const)
        return
    if sprite:
        from ..core.raster_calls import raster_state
        from .fragstate import fragment_state

        replace = fragment_state(ctx).coord_replace
        # st_atom_rasterizer.c: UPPER_LEFT ^ Y_0_BOTTOM (a framebuffer object; a y-inverted window is Y_0_TOP)
        upper_left = (raster_state(ctx).sprite_origin == E.GL_UPPER_LEFT) ^ (not ctx.draw_surfaces.flip_y)
        replaced = [u for u, _ in units if replace >> u & 1]
    for i in np.flatnonzero(np.asarray(masks) == 0):
        p = win[i]
        if not np.isfinite(p[:2]).all():
            continue
        s = sizes[i]
        s = F32(255) if s > 255 else s
        if sprite:
            X0, Y0, X1, Y1, fw = sprite_rect(p[0], p[1], s)
            # a y-inverted window's bottom_edge_rule: the box rounded with adj = 1, and the fill rule's
            # +1 on the bottom edge (plane[3]) instead of the top (plane[2]): Y0 < 256*py <= Y1
            bottom = ctx.draw_surfaces.flip_y
            adj = 1 if bottom else 0
            bx0, by0 = max(X0 >> 8, 0), max((Y0 + adj) >> 8, 0)
            bx1, by1 = min(((X1 + 255) >> 8) - 1, ctx.width - 1), min(((Y1 + 255 + adj) >> 8) - 1, ctx.height - 1)
            if bx1 < bx0 or by1 < by0:
                continue

            def inside(x, y, r=(X0, Y0, X1, Y1), bottom=bottom):
                x, y = np.asarray(x, np.int64) * 256, np.asarray(y, np.int64) * 256
                rows = ((y > r[1]) & (y <= r[3])) if bottom else ((y >= r[1]) & (y < r[3]))
                return (x >= r[0]) & (x < r[2]) & rows

            xs, ys, cov = pixel_groups((bx0, by0, bx1, by1), inside)
            planes = {u: sprite_planes(p, fw, upper_left) for u in replaced}
            shade(ctx, Prim((int(i),), int(i), _constant), xs, ys, cov, win, colors, tc, units, flat, extras,
                  const, planes, scissor_extra_row=bottom)
            continue
        bx0, by0, bx1, by1 = point_box(p[0], p[1], s, ctx.draw_surfaces.flip_y)
        bx0, by0 = max(bx0, 0), max(by0, 0)
        bx1, by1 = min(bx1, ctx.width - 1), min(by1, ctx.height - 1)
        if bx1 < bx0 or by1 < by0:
            continue
        xs, ys, cov = pixel_groups((bx0, by0, bx1, by1), lambda x, y: np.ones(np.shape(x), bool))
        shade(ctx, Prim((int(i),), int(i), _constant), xs, ys, cov, win, colors, tc, units, flat, extras, const)
