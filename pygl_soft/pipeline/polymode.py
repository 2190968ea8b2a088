"""glPolygonMode GL_LINE / GL_POINT: the draw module's pipeline for triangles (Mesa 22.3 llvmpipe).

llvmpipe leaves unfilled polygons to the draw module
(``llvmpipe_create_rasterizer_state``: with an unfilled face, point/line
smoothing or stipple, the polygon offset moves from llvmpipe's setup to the
draw module's offset stage). Every triangle of such a draw then runs the
draw module's pipeline (``draw_pipe_validate.c``, ``validate_pipeline``):

1. decomposition in ``draw_decompose_tmp.h`` order with per-triangle edge
   flags (:func:`decompose`; last-vertex convention, so quads are
   (0, 1, 3) with edges 3-0, 0-1 and (1, 2, 3) with 1-2, 2-3);
2. the clipper (``do_clip_tri``) when a vertex is outside, carrying the
   edge flags (:func:`clip_with_edges`): a vertex made where an edge leaves
   a view-volume plane gets edge flag 0 (no edge drawn along the clip
   plane, nor a point there), one where it comes back in copies the
   previous vertex's; user clip planes set 1;
3. ``draw_pipe_cull.c``: ``det = ex*fy - ey*fx`` (float32), culling as
   :func:`.draw._pipe_culled`;
4. ``draw_pipe_offset.c`` (when GL_POLYGON_OFFSET_* is on): per vertex
   ``z = SATURATE(z + units' + max(|a/det|, |b/det|) * factor)``; whether
   it applies is decided ONCE per draw, from the fill mode of the first
   triangle that reaches the stage (``offset_first_tri``);
5. ``draw_pipe_flatshade.c`` (GL_FLAT): the provoking (third) vertex's
   colours copied onto the other two;
6. ``draw_pipe_unfilled.c``: the mode of the face (``det >= 0`` selects
   ``mode[1]``; with the framebuffer-object flip of ``front_ccw`` that is
   the front face under GL_CCW): FILL passes the triangle to llvmpipe's
   triangle setup (:func:`.draw._draw_triangle`, without llvmpipe's own
   offset), LINE emits the edges v2-v0, v0-v1, v1-v2 whose flag is set
   (after a stipple reset when the triangle carries one), POINT the
   vertices v0, v1, v2 whose flag is set;
7. lines go through the stipple stage (:func:`.lines.stipple_lines`; a
   filled triangle or a point passing that stage zeroes its counter,
   ``stipple_reset_tri`` / ``stipple_reset_point``) and
   llvmpipe's line setup (:func:`.lines.setup_line`), points llvmpipe's point
   setup (:func:`.points.draw_points`), both always front-facing for the
   stencil test (``lp_setup_line.c``: ``frontfacing = TRUE`` without a face
   slot); with GL_LINE_SMOOTH / GL_POINT_SMOOTH the aaline / aapoint stages
   (:mod:`.smooth`) draw them instead.

The offset stage's decision also carries over between the draws of one
``draw_vbo`` (:func:`_inherited_offset`). Edge flags (glEdgeFlag) are not
modelled: every vertex's flag is 1.

st_atom_rasterizer.c first folds culling into the modes: culling front
faces gives them the back mode, culling back faces gives those the front
mode (so front GL_LINE + glCullFace(GL_BACK) is all lines, and front LINE
with the front faces culled is an ordinary filled draw).
"""
from __future__ import annotations

import contextlib

import numpy as np

from ..core import enums as E
from .clip import PLANES, _dot4, _duplicate, _new_vertex, clip_masks
from .geomstate import culled, geom_state, user_clip_planes

F32 = np.float32

__all__ = ["effective_modes", "needs_pipeline", "decompose", "clip_with_edges", "render_unfilled",
           "EDGE0", "EDGE1", "EDGE2", "RESET"]

#: DRAW_PIPE_EDGE_FLAG_0..2 and DRAW_PIPE_RESET_STIPPLE (draw_pipe.h)
EDGE0, EDGE1, EDGE2, RESET = 0x1, 0x2, 0x4, 0x8
ALL = EDGE0 | EDGE1 | EDGE2

GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN = 0x4, 0x5, 0x6
GL_QUADS, GL_QUAD_STRIP, GL_POLYGON = 0x7, 0x8, 0x9

_OFFSET_CAPS = (E.GL_POLYGON_OFFSET_FILL, E.GL_POLYGON_OFFSET_LINE, E.GL_POLYGON_OFFSET_POINT)
#: 1 / (2^24 - 1): util_get_depth_format_mrd of the 24-bit depth buffer (double)
_MRD = 1.0 / ((1 << 24) - 1)


def effective_modes(ctx) -> tuple:
    """(front, back) fill modes as st_atom_rasterizer.c hands them over (culling folded in)."""
    g = geom_state(ctx)
    front, back = g.polygon_mode
    if E.GL_CULL_FACE in ctx.ff.enables:
        if g.cull_face in (E.GL_FRONT, E.GL_FRONT_AND_BACK):
            front = back
        if g.cull_face in (E.GL_BACK, E.GL_FRONT_AND_BACK):
            back = front
    return front, back


def needs_pipeline(ctx, d=None) -> bool:
    """Whether a triangle draw (:class:`.draw.Prepared` ``d``) takes this module's path.

    An unfilled face; polygon offset while llvmpipe hands the rasteriser
    state to the draw module anyway (line stipple with a pattern other than
    0xFFFF, point or line smoothing: then the draw module's offset stage
    offsets filled triangles, not llvmpipe's setup); or line stipple on a
    draw that the clipper sends down the pipeline (a vertex outside), where
    each triangle passing the stipple stage zeroes its counter
    (``stipple_reset_tri``); or GL_POLYGON_STIPPLE (llvmpipe leaves it to the
    draw module's pstipple stage: the triangles take its decomposition,
    culling and offset stages; measured with smooth GL_QUADS).
    """
    if any(m != E.GL_FILL for m in effective_modes(ctx)):
        return True
    if E.GL_POLYGON_STIPPLE in ctx.ff.enables:  # pipeline/stipple.py
        return True
    en = ctx.ff.enables
    stipple = False
    if E.GL_LINE_STIPPLE in en:
        from ..core.raster_calls import raster_state

        stipple = raster_state(ctx).stipple_pattern != 0xFFFF
    if stipple and d is not None and clip_masks(d.clip, user_clip_planes(ctx)).any():
        return True
    if not any(c in en for c in _OFFSET_CAPS):
        return False
    return stipple or E.GL_POINT_SMOOTH in en or E.GL_LINE_SMOOTH in en


def decompose(mode: int, n: int):
    """``draw_decompose_tmp.h`` (last vertex last): ((T, 3) vertex indices, (T,) edge / reset flags)."""
    tris, flags = [], []
    if mode == GL_TRIANGLES:
        for i in range(0, n - 2, 3):
            tris.append((i, i + 1, i + 2))
            flags.append(RESET | ALL)
    elif mode == GL_TRIANGLE_STRIP:
        for i in range(max(n - 2, 0)):
            tris.append((i + 1, i, i + 2) if i & 1 else (i, i + 1, i + 2))
            flags.append(RESET | ALL)
    elif mode == GL_TRIANGLE_FAN:
        for i in range(max(n - 2, 0)):
            tris.append((0, i + 1, i + 2))
            flags.append(RESET | ALL)
    elif mode == GL_QUADS:
        for i in range(0, n - 3, 4):
            tris += [(i, i + 1, i + 3), (i + 1, i + 2, i + 3)]
            flags += [RESET | EDGE0 | EDGE2, EDGE0 | EDGE1]
    elif mode == GL_QUAD_STRIP:
        for i in range(0, n - 3, 2):
            tris += [(i + 2, i, i + 3), (i, i + 1, i + 3)]
            flags += [RESET | EDGE0 | EDGE2, EDGE0 | EDGE1]
    elif mode == GL_POLYGON:
        f = RESET | EDGE0 | EDGE2
        for i in range(max(n - 2, 0)):
            if i + 3 == n:
                f |= EDGE1
            tris.append((i + 1, i + 2, 0))
            flags.append(f)
            f = EDGE0
    else:
        raise NotImplementedError(f"primitive mode 0x{mode:X} is not drawn yet")
    return np.asarray(tris, np.int64).reshape(-1, 3), flags


def clip_with_edges(tri, flags: int, masks, verts: dict, edge: list, scale, translate, flat_keys=(),
                    user_planes=()):
    """``do_clip_tri`` + ``emit_poly`` with edge flags: a list of ((i, j, k), flags).

    ``edge`` is the per-vertex edge flag list (grows with ``verts``).
    """
    i0, i1, i2 = (int(v) for v in tri)
    m = int(masks[i0]) | int(masks[i1]) | int(masks[i2])
    if m == 0:
        return [((i0, i1, i2), flags)]
    if int(masks[i0]) & int(masks[i1]) & int(masks[i2]):
        return []
    attrs = [k for k in verts if k not in ("clip", "win")]
    inlist = [i0, i1, i2]
    inedges = [bool(flags & EDGE0), bool(flags & EDGE1), bool(flags & EDGE2)]
    planes = [(k, PLANES[k]) for k in range(6)] + [(6 + i, np.asarray(p, F32)) for i, p in user_planes]

    def new_vertex(t, o, i):
        v = _new_vertex(verts, attrs, t, o, i, scale, translate)
        edge.append(False)
        return v

    with np.errstate(all="ignore"):
        for plane, p in planes:
            if not m & (1 << plane) or len(inlist) < 3:
                continue
            user = plane >= 6
            out, out_e = [], []
            prev, e_prev = inlist[0], inedges[0]
            dp_prev = _dot4(verts["clip"][prev], p)
            if not np.isfinite(dp_prev):
                return []
            ring, ring_e = inlist + [inlist[0]], inedges + [inedges[0]]
            for vert, e in zip(ring[1:], ring_e[1:]):
                dp = _dot4(verts["clip"][vert], p)
                if not np.isfinite(dp):
                    return []
                if dp_prev >= 0:
                    out.append(prev)
                    out_e.append(e_prev)
                    different = dp < 0
                else:
                    different = not (dp < 0)
                if different:
                    denom = F32(dp - dp_prev)
                    if dp < 0:  # going out
                        if -dp < dp_prev:
                            nv = new_vertex(F32(dp / denom), vert, prev)
                        else:
                            nv = new_vertex(F32(-dp_prev / denom), prev, vert)
                        # NVIDIA's rule (draw_pipe_clip.c): an edge along a user plane, none along the frustum
                        edge[nv] = bool(user)
                        out_e.append(True if user else e_prev)
                    else:  # coming back in
                        if -dp_prev < dp:
                            nv = new_vertex(F32(-dp_prev / denom), prev, vert)
                        else:
                            nv = new_vertex(F32(dp / denom), vert, prev)
                        edge[nv] = edge[prev]
                        out_e.append(e_prev)
                    out.append(nv)
                prev, e_prev, dp_prev = vert, e, dp
            inlist, inedges = out, out_e
    n = len(inlist)
    if n < 3:
        return []
    if flat_keys and inlist[0] != i2:
        dup = _duplicate(verts, inlist[0])  # dup_vert copies the header, edge flag included
        edge.append(edge[inlist[0]])
        for k in flat_keys:
            verts[k][dup] = verts[k][i2].copy()
        inlist[0] = dup
    # emit_poly, flatshade_first off: edge_first E2, edge_middle E0, edge_last E1
    first = EDGE2 if inedges[0] else 0
    f = RESET | first | EDGE0
    res = []
    for i in range(2, n):
        if not inedges[i - 1]:
            f &= ~EDGE0
        if i == n - 1 and inedges[i]:
            f |= EDGE1
        res.append(((inlist[i - 1], inlist[i], inlist[0]), f))
        f = EDGE0
    return res


def _det(win, tri) -> np.float32:
    """``cull_tri``'s determinant ``ex*fy - ey*fx`` (e = v0 - v2, f = v1 - v2), float32."""
    v0, v1, v2 = (win[i] for i in tri)
    with np.errstate(all="ignore"):
        ex, ey = F32(v0[0] - v2[0]), F32(v0[1] - v2[1])
        fx, fy = F32(v1[0] - v2[0]), F32(v1[1] - v2[1])
        return F32(F32(ex * fy) - F32(ey * fx))


def _cull_drops(ctx, g, det) -> bool:
    """``cull_tri``: whether the cull stage removes a triangle of determinant ``det``."""
    if E.GL_CULL_FACE not in ctx.ff.enables:
        return False
    if det == 0:  # zero area counts as a back face
        return culled(g, False)
    return culled(g, _front(g, det))


def _front_ccw(g) -> bool:
    """The rasteriser's ``front_ccw``: GL_CCW, flipped for the bottom-up (framebuffer-object) target."""
    return g.front_face != E.GL_CCW


def _front(g, det) -> bool:
    """Front-facing as ``cull_tri`` / ``offset_first_tri`` tell it: ``(det < 0) == front_ccw``."""
    return bool(det < 0) == _front_ccw(g)


def _twoside_keys(d) -> list:
    """The (attribute, back values) pairs two-sided lighting swaps in: ``color`` (BFC0), ``secondary`` (BFC1)."""
    if getattr(d, "back_colors", None) is None:
        return []
    out = [("color", d.back_colors)]
    if d.back_secondary is not None and "secondary" in d.extras:
        out.append(("secondary", d.back_secondary))
    return out


def _twoside_tri(verts, edge, tri, twoside):
    """``draw_pipe_twoside.c``: a back-facing triangle (``det * sign < 0``, sign -1 when
    ``front_ccw``) continues as duplicates of its vertices with the back colours copied
    onto the front ones (``copy_bfc``)."""
    out = []
    for i in tri:
        dup = _duplicate(verts, i)
        edge.append(edge[i])
        for k, _ in twoside:
            verts[k][dup] = np.array(verts["b" + k][i], F32).copy()
        out.append(dup)
    return tuple(out)


def _offset_params(ctx, g, det, modes):
    """``offset_first_tri``: (units, scale) for the draw, from its first triangle's fill mode; None for no offset."""
    if not any(c in ctx.ff.enables for c in _OFFSET_CAPS):
        return None  # no offset stage
    front, back = modes
    fill = front
    if back != front and bool(det < 0) != _front_ccw(g):
        fill = back
    cap = {E.GL_FILL: E.GL_POLYGON_OFFSET_FILL, E.GL_LINE: E.GL_POLYGON_OFFSET_LINE,
           E.GL_POINT: E.GL_POLYGON_OFFSET_POINT}[fill]
    if cap not in ctx.ff.enables:
        return F32(0), F32(0)
    # (float)(rast->offset_units * draw->mrd * 2): a float times a double; mrd of the depth format
    from .depthstore import depth_mrd

    mrd = depth_mrd(ctx)
    if mrd is None:
        raise NotImplementedError("the draw module's polygon offset with a float depth buffer "
                                  "(draw_pipe_offset.c: units scaled by max |z|'s exponent) is not modelled")
    return F32(float(F32(g.offset_units)) * mrd * 2), F32(g.offset_factor)


def _saturate(x):
    """SATURATE(x): ``x < 0 ? 0 : (x > 1 ? 1 : x)`` (NaN stays NaN)."""
    return F32(0) if x < 0 else (F32(1) if x > 1 else x)


def _offset_tri(verts, edge, tri, det, units, scale):
    """``do_offset_tri`` on duplicates of the three vertices; returns the new triangle."""
    win = verts["win"]
    v0, v1, v2 = (win[i] for i in tri)
    with np.errstate(all="ignore"):
        inv_det = F32(F32(1) / det)
        ex, ey, ez = F32(v0[0] - v2[0]), F32(v0[1] - v2[1]), F32(v0[2] - v2[2])
        fx, fy, fz = F32(v1[0] - v2[0]), F32(v1[1] - v2[1]), F32(v1[2] - v2[2])
        a = F32(F32(ey * fz) - F32(ez * fy))
        b = F32(F32(ez * fx) - F32(ex * fz))
        dzdx, dzdy = abs(F32(a * inv_det)), abs(F32(b * inv_det))
        big = dzdx if dzdx > dzdy else dzdy  # MAX2(a, b) = a > b ? a : b
        zoffset = F32(units + F32(big * scale))
        out = []
        for i in tri:
            d = _duplicate(verts, i)
            edge.append(edge[i])
            verts["win"][d][2] = _saturate(F32(verts["win"][d][2] + zoffset))
            out.append(d)
    return tuple(out)


@contextlib.contextmanager
def _without_llvmpipe_offset(ctx):
    """Hide GL_POLYGON_OFFSET_* from llvmpipe's triangle setup (the draw module did the offset)."""
    en = ctx.ff.enables
    hidden = [c for c in _OFFSET_CAPS if c in en]
    for c in hidden:
        en.discard(c)
    try:
        yield
    finally:
        en.update(hidden)


def render_unfilled(ctx, d) -> None:
    """Draw the triangles of prepared draw ``d`` (:class:`.draw.Prepared`) through the pipeline above."""
    from ..core.raster_calls import raster_state
    from .fragment import FLAT_EXTRAS

    g = geom_state(ctx)
    st = raster_state(ctx)
    modes = effective_modes(ctx)
    ucp = user_clip_planes(ctx)
    masks = clip_masks(d.clip, ucp)
    extras = dict(d.extras)
    verts = {"clip": list(d.clip), "win": [w.copy() for w in d.win], "color": list(d.colors), "tc": list(d.tc)}
    verts.update({k: list(v) for k, v in extras.items()})
    twoside = _twoside_keys(d)
    for k, v in twoside:
        verts["b" + k] = list(v)
    edge = [True] * d.count  # no edge flag array: every vertex's flag is 1 (draw_pt_post_vs.c)
    flat_keys = ("color",) + tuple(k for k in extras if k in FLAT_EXTRAS) if d.flat else ()
    if flat_keys:
        flat_keys += tuple("b" + k for k, _ in twoside)
    tris, flags = decompose(d.mode, d.count)
    ops = []  # ("tri", (i, j, k)) / ("line", i, j) / ("point", i) / ("reset",), in pipeline order
    first, offset = _inherited_offset(ctx, d.mode)
    for t, f in zip(tris, flags):
        for tri, fl in clip_with_edges(t, f, masks, verts, edge, d.scale, d.translate, flat_keys, ucp):
            det = _det(verts["win"], tri)
            if _cull_drops(ctx, g, det):
                continue
            if twoside and F32(det * (F32(-1) if _front_ccw(g) else F32(1))) < 0:
                tri = _twoside_tri(verts, edge, tri, twoside)
            if first:
                offset = _offset_params(ctx, g, det, modes)
                first = False
            if offset is not None:  # the stage runs on every triangle, a zero offset included
                tri = _offset_tri(verts, edge, tri, det, *offset)
            v0, v1, v2 = tri
            if flat_keys:  # flatshade_tri_2: the provoking vertex's colours onto duplicates of v0, v1
                v0, v1 = _duplicate(verts, v0), _duplicate(verts, v1)
                edge += [edge[tri[0]], edge[tri[1]]]
                for k in flat_keys:
                    verts[k][v0] = verts[k][v2].copy()
                    verts[k][v1] = verts[k][v2].copy()
            # unfilled_tri: cw = det >= 0 picks mode[1] (front under GL_CCW on the flipped target)
            cw = bool(det >= 0)
            front_ccw = _front_ccw(g)
            mode = (modes[1] if front_ccw else modes[0]) if cw else (modes[0] if front_ccw else modes[1])
            if mode == E.GL_FILL:
                ops.append(("tri", (v0, v1, v2)))
            elif mode == E.GL_LINE:
                if fl & RESET:
                    ops.append(("reset",))
                for bit, a, b in ((EDGE2, v2, v0), (EDGE0, v0, v1), (EDGE1, v1, v2)):
                    if fl & bit and edge[a]:
                        ops.append(("line", a, b))
            else:
                for bit, a in ((EDGE0, v0), (EDGE1, v1), (EDGE2, v2)):
                    if fl & bit and edge[a]:
                        ops.append(("point", a))
    _chain_offset(ctx, d.mode, first, offset)
    if not ops:
        return
    n = len(verts["win"])
    win = np.array(verts["win"], F32).reshape(n, 4)
    colors = np.array(verts["color"], F32).reshape(n, 4)
    tc = np.array(verts["tc"], F32).reshape(n, -1, 4)
    ex = {k: np.array(verts[k], F32).reshape(n, 4) for k in extras}
    psize = ex.pop("psize", None)
    const = (d.colors[0] if d.const_color and d.count else None, {u: d.tc[0, u] for u in d.const_units})
    _run_ops(ctx, st, ops, win, colors, tc, ex, psize, d, flat_keys, const)


def _inherited_offset(ctx, mode):
    """(first, offset) to start a draw with: the offset stage's state when the draw shares a ``draw_vbo``.

    Mesa's vbo draws the glBegin/glEnd primitives of one flush with one
    ``draw_vbo`` per run of the same mode (``st_draw_gallium_multimode``:
    two GL_POLYGONs, or GL_TRIANGLES of 13 then 8 vertices, which
    ``vbo_merge_draws`` does not join); the draw module flushes its
    pipeline once per ``draw_vbo`` (``llvmpipe_draw_vbo``), so
    ``offset_first_tri``'s decision carries over to the later primitives.
    pygl_soft draws a held primitive when the next glEnd cannot join it
    (``core/immediate_calls.py``), and that next one is the next draw.
    """
    chain = getattr(ctx.ff, "polymode_chain", None)
    ctx.ff.polymode_chain = None
    if chain is not None and chain[0] == mode:
        return chain[1], chain[2]
    return True, None


def _chain_offset(ctx, mode, first, offset):
    """Keep the offset stage's state for the next draw when glEnd displaced this one (see :func:`_inherited_offset`)."""
    log = getattr(ctx, "call_log", None)
    lists = getattr(ctx, "lists", None)
    in_list = lists is not None and (lists.replaying or lists.current is not None)
    if log and log[-1][0] == "glEnd" and not in_list:
        ctx.ff.polymode_chain = (mode, first, offset)


def _run_ops(ctx, st, ops, win, colors, tc, extras, psize, d, flat_keys, const):
    """Draw the emitted triangles, lines and points in order (runs of lines share the stipple stage).

    With GL_POLYGON_STIPPLE and a filled triangle in the draw, its points and
    lines are stippled too (pipeline/stipple.py).
    """
    from .stipple import points_lines_stippled

    with points_lines_stippled(ctx, any(op[0] == "tri" for op in ops)):
        _run_ops_inner(ctx, st, ops, win, colors, tc, extras, psize, d, flat_keys, const)


def _run_ops_inner(ctx, st, ops, win, colors, tc, extras, psize, d, flat_keys, const):
    from .draw import _draw_triangle
    from .lines import coverage, setup_line, stipple_lines
    from .points import draw_points
    from .primshade import pixel_groups, shade

    width = st.draw_line_width()
    stipple = E.GL_LINE_STIPPLE in ctx.ff.enables and st.stipple_pattern != 0xFFFF
    pending_reset = False
    k = 0
    while k < len(ops):
        op = ops[k]
        if op[0] == "tri":
            with _without_llvmpipe_offset(ctx):
                _draw_triangle(ctx, op[1], win, colors, tc, d.units, d.flat, extras, const)
            pending_reset = True  # draw_pipe_stipple.c: stipple_reset_tri zeroes the counter
            k += 1
        elif op[0] == "point":
            j = k
            while j < len(ops) and ops[j][0] == "point":
                j += 1
            pending_reset = True  # stipple_reset_point
            idx = np.array([o[1] for o in ops[k:j]], np.int64)
            sizes = psize[idx, 0] if psize is not None else st.draw_point_size()
            draw_points(ctx, win[idx], colors[idx], tc[idx], d.units, d.flat, {kk: v[idx] for kk, v in extras.items()},
                        np.zeros(idx.size, np.int64), sizes, const, per_vertex=psize is not None)
            k = j
        else:  # a run of lines and stipple resets
            j = k
            pairs, resets = [], []
            while j < len(ops) and ops[j][0] in ("line", "reset"):
                if ops[j][0] == "reset":
                    pending_reset = True
                else:
                    pairs.append((ops[j][1], ops[j][2]))
                    resets.append(pending_reset)
                    pending_reset = False
                j += 1
            lw, lc, lt, le = win, colors, tc, extras
            smooth = E.GL_LINE_SMOOTH in ctx.ff.enables
            if stipple and pairs:
                pairs, lw, lc, lt, le = stipple_lines(st, pairs, resets, win, colors, tc, extras, flat_keys,
                                                      rectangular=smooth)
            if smooth:  # the aaline stage (pipeline/smooth.py)
                from .smooth import draw_aa_lines

                draw_aa_lines(ctx, pairs, lw, lc, lt, d.units, d.flat, le, width, const)
                pairs = []
            for i1, i2 in pairs:
                found = setup_line(lw, i1, i2, width, ctx.width, ctx.height, ctx.draw_surfaces.flip_y)
                if found is None:
                    continue
                prim, bbox, planes = found
                xs, ys, cov = pixel_groups(bbox, lambda x, y, pl=planes: coverage(pl, x, y))
                shade(ctx, prim, xs, ys, cov, lw, lc, lt, d.units, d.flat, le, const)
            k = j
    if stipple and pending_reset:
        st.stipple_counter = 0  # reset_stipple_counter with no line after it
