"""Lines as llvmpipe draws them (``llvmpipe/lp_setup_line.c``, ``try_setup_line``, Mesa 22.3).

llvmpipe draws every line itself (``draw_wide_line_threshold`` 10000, so
the draw module's wide-line stage never runs); a line becomes a
parallelogram rasterised with four edge planes. Non-smooth lines
(``rectangular_lines`` off) follow the GL "diamond exit" rule:

* ``dx = x1 - x2``, ``dy = y1 - y2`` (window coordinates, float32);
  ``dx*dx + dy*dy == 0`` culls the line. ``|dx| >= |dy|`` is x-major;
* ``x1diff = x1 - floor(x1) - 0.5`` etc.; the start is drawn when it lies
  inside the pixel's diamond or the line leaves it through the diamond,
  the end is not drawn when it is inside its diamond (the tests, with
  ``sign(v) = v >= 0``, follow the C exactly); where the end points of
  the parallelogram would not match, they move by half a pixel along
  the major axis (``x_offset = -x1diff +- 0.5``, ``y_offset = x_offset*dydx``);
* the endpoints are snapped as ``util_iround(256*(x + off - 0.5))``
  (``(int)(f + 0.5f)``, round half away from zero on x86-64, unlike the
  triangles' ``cvtps``), the width ``util_iround(width)*256`` spread as
  ``+- fixed_width/2`` across the minor axis;
* four edges i -> i+1 with the triangle's rules (:mod:`.raster`), pixel box
  ``[(min + 255) >> 8, ((max + 255) >> 8) - 1]``.

Attributes (``linear_coef``): ``dadx = (a1 - a2) * dx' * (1/area)`` with
``dx' = dx * (1 + dydx*dydx)`` and ``dady = 0`` for an x-major line (the
transposed for y-major), ``a0 = a1 - (dadx*(x1 - 0.5) + dady*(y1 - 0.5))``,
from the line's original first vertex; flat attributes come from the
second (last-vertex convention). Colours and texture coordinates are
perspective-corrected, z and 1/w linear.

Lines with a vertex outside the view volume go through the draw module's
``do_clip_line`` (:func:`clip_line`); GL_LINE_STIPPLE through its stipple
stage (:func:`stipple_lines`), after the clipper.
"""
from __future__ import annotations

import numpy as np

from ..core import enums as E
from .clip import PLANES, _dot4, _new_vertex
from .primshade import Prim, pixel_groups, shade

F32 = np.float32

__all__ = ["line_pairs", "setup_line", "clip_line", "draw_lines", "iround", "stipple_lines"]

GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP = 0x1, 0x2, 0x3


def iround(f) -> int:
    """``util_iround`` on x86-64: ``(int)(f + 0.5f)`` for f >= 0, else ``(int)(f - 0.5f)``, float32 adds."""
    f = F32(f)
    return int(F32(f + F32(0.5))) if f >= 0 else int(F32(f - F32(0.5)))


def line_pairs(mode: int, n: int) -> list:
    """(v1, v2) vertex index pairs of ``mode`` over ``n`` vertices (``lp_setup_vbuf.c`` order)."""
    if mode == GL_LINES:
        return [(i - 1, i) for i in range(1, n, 2)]
    if mode == GL_LINE_STRIP:
        return [(i - 1, i) for i in range(1, n)]
    if mode == GL_LINE_LOOP:
        pairs = [(i - 1, i) for i in range(1, n)]
        # the closing segment (n-1, 0); a one-vertex loop makes a zero-length (culled) line
        return pairs + [(n - 1, 0)] if n else pairs
    raise ValueError(f"not a line mode: 0x{mode:X}")


def _sign(v) -> bool:
    return bool(v >= 0)


def _fracf(f):
    return F32(f - F32(np.floor(f)))


def setup_line(win: np.ndarray, i1: int, i2: int, width: float, fb_w: int, fb_h: int, bottom_edge: bool = False):
    """Set up the line from vertex ``i1`` to ``i2``; returns (Prim, bbox, planes) or None when culled.

    ``planes`` is (c, dcdx, dcdy), each (4,) int64, for :func:`coverage`.
    """
    p1, p2 = win[i1].astype(F32), win[i2].astype(F32)
    if not (np.isfinite(p1[:2]).all() and np.isfinite(p2[:2]).all()):
        return None
    with np.errstate(all="ignore"):
        dx, dy = F32(p1[0] - p2[0]), F32(p1[1] - p2[1])
        area = F32(F32(dx * dx) + F32(dy * dy))
        if area == 0:
            return None
        ooa = F32(F32(1) / area)
        half = F32(0.5)
        fixed_width = iround(F32(max(1.0, width))) * 256
        hw = int(fixed_width / 2)  # C integer division (truncates)
        x1d = F32(F32(p1[0] - F32(np.floor(p1[0]))) - half)
        y1d = F32(F32(p1[1] - F32(np.floor(p1[1]))) - half)
        x2d = F32(F32(p2[0] - F32(np.floor(p2[0]))) - half)
        y2d = F32(F32(p2[1] - F32(np.floor(p2[1]))) - half)
        xo = yo = xoe = yoe = F32(0)
        a, b = p1, p2  # the endpoints after the swap (the coefficients keep p1, p2)
        if abs(dx) >= abs(dy):
            dydx = F32(dy / dx)
            if y2d == -0.5 and dy < 0:
                y2d = F32(0.5)
            if F32(abs(x1d) + abs(y1d)) < 0.5:
                start = True
            elif _sign(x1d) == _sign(-dx):
                start = False
            elif _sign(-y1d) != _sign(dy):
                start = True
            else:
                yi = F32(_fracf(p1[1]) + F32(x1d * dydx))
                start = bool(0.0 < yi < 1.0)
            if F32(abs(x2d) + abs(y2d)) < 0.5:
                end = False
            elif _sign(x2d) != _sign(-dx):
                end = False
            elif _sign(-y2d) == _sign(dy):
                end = True
            else:
                yi = F32(_fracf(p2[1]) + F32(x2d * dydx))
                end = bool(0.0 < yi < 1.0)
            will_start = _sign(-x1d) != _sign(dx)
            will_end = (_sign(x2d) == _sign(-dx)) or x2d == 0
            cdx, cdy = F32(dx * F32(F32(1) + F32(dydx * dydx))), F32(0)
            if dx < 0:
                a, b = p2, p1
                if will_start != start:
                    xoe = F32(F32(-x1d) - half)
                    yoe = F32(xoe * dydx)
                if will_end != end:
                    xo = F32(F32(-x2d) - half)
                    yo = F32(xo * dydx)
            else:
                if will_start != start:
                    xo = F32(F32(-x1d) + half)
                    yo = F32(xo * dydx)
                if will_end != end:
                    xoe = F32(F32(-x2d) + half)
                    yoe = F32(xoe * dydx)
            sx = lambda v, o: iround(F32(256) * F32(F32(v + o) - half))  # noqa: E731
            xa, xb = sx(a[0], xo), sx(b[0], xoe)
            ya, yb = sx(a[1], yo), sx(b[1], yoe)
            X = [xa, xb, xb, xa]
            Y = [ya - hw, yb - hw, yb + hw, ya + hw]
        else:
            dxdy = F32(dx / dy)
            if x2d == -0.5 and dx < 0:
                x2d = F32(0.5)
            if F32(abs(x1d) + abs(y1d)) < 0.5:
                start = True
            elif _sign(-y1d) == _sign(dy):
                start = False
            elif _sign(x1d) != _sign(-dx):
                start = True
            else:
                xi = F32(_fracf(p1[0]) + F32(y1d * dxdy))
                start = bool(0.0 < xi < 1.0)
            if F32(abs(x2d) + abs(y2d)) < 0.5:
                end = False
            elif _sign(-y2d) != _sign(dy):
                end = False
            elif _sign(x2d) == _sign(-dx):
                end = True
            else:
                xi = F32(_fracf(p2[0]) + F32(y2d * dxdy))
                end = bool(0.0 <= xi < 1.0)  # note ">= 0.0" here, "> 0.0" for x-major (as the C)
            will_start = _sign(y1d) == _sign(dy)
            will_end = (_sign(-y2d) == _sign(dy)) or y2d == 0
            cdx, cdy = F32(0), F32(dy * F32(F32(1) + F32(dxdy * dxdy)))
            if dy > 0:
                a, b = p2, p1
                if will_start != start:
                    yoe = F32(F32(-y1d) + half)
                    xoe = F32(yoe * dxdy)
                if will_end != end:
                    yo = F32(F32(-y2d) + half)
                    xo = F32(yo * dxdy)
            else:
                if will_start != start:
                    yo = F32(F32(-y1d) - half)
                    xo = F32(yo * dxdy)
                if will_end != end:
                    yoe = F32(F32(-y2d) - half)
                    xoe = F32(yoe * dxdy)
            sx = lambda v, o: iround(F32(256) * F32(F32(v + o) - half))  # noqa: E731
            xa, xb = sx(a[0], xo), sx(b[0], xoe)
            ya, yb = sx(a[1], yo), sx(b[1], yoe)
            X = [xa - hw, xb - hw, xb + hw, xa + hw]
            Y = [ya, yb, yb, ya]
    # bounding box (lp_setup_line.c: adj = 1 under a y-inverted window's bottom_edge_rule)
    adj = 1 if bottom_edge else 0
    x0, x1 = (min(X) + 255) >> 8, ((max(X) + 255) >> 8) - 1
    y0, y1 = (min(Y) + 255 + adj) >> 8, ((max(Y) + 255 + adj) >> 8) - 1
    x0, y0, x1, y1 = max(x0, 0), max(y0, 0), min(x1, fb_w - 1), min(y1, fb_h - 1)
    if x1 < x0 or y1 < y0:
        return None
    X, Y = np.array(X, np.int64), np.array(Y, np.int64)
    nxt = [1, 2, 3, 0]
    dcdy, dcdx = X - X[nxt], Y - Y[nxt]
    c = dcdx * X - dcdy * Y
    c = c + ((dcdx < 0) | ((dcdx == 0) & ((dcdy < 0) if bottom_edge else (dcdy > 0)))).astype(np.int64)
    x1c, y1c = F32(p1[0] - half), F32(p1[1] - half)

    def coef(vals):
        vals = np.asarray(vals, F32)
        with np.errstate(all="ignore"):
            da = (vals[0] - vals[1]).astype(F32)
            dadx = ((da * cdx).astype(F32) * ooa).astype(F32)
            dady = ((da * cdy).astype(F32) * ooa).astype(F32)
            a0 = (vals[0] - ((dadx * x1c).astype(F32) + (dady * y1c).astype(F32)).astype(F32)).astype(F32)
        return a0, dadx, dady

    return Prim((i1, i2), i2, coef), (x0, y0, x1, y1), (c, dcdx, dcdy)


def coverage(planes, xs, ys) -> np.ndarray:
    """The pixels (xs, ys) inside all four edges (``c - 256*dcdx*x + 256*dcdy*y > 0``)."""
    c, dcdx, dcdy = planes
    xs, ys = np.asarray(xs, np.int64), np.asarray(ys, np.int64)
    inside = np.ones(np.broadcast(xs, ys).shape, bool)
    for i in range(4):
        inside &= (c[i] - (dcdx[i] * 256) * xs + (dcdy[i] * 256) * ys) > 0
    return inside


def clip_line(pair, masks, verts: dict, scale, translate, flat_keys=()):
    """``do_clip_line`` (draw_pipe_clip.c): the clipped (i, j) pair indexing ``verts`` (may grow), or None.

    Each plane of the union of the masks, in bit order, raises ``t0`` / ``t1``
    (``t = dp / (dp - dp_other)`` at an outside end); ``t0 + t1 >= 1`` or a
    NaN / Inf distance drops the line. An outside end becomes
    ``LINTERP(t, outside, other)``, which then takes the provoking (second)
    vertex's flat attributes (``copy_flat``).
    """
    i, j = pair
    m = int(masks[i]) | int(masks[j])
    if m == 0:
        return pair
    if int(masks[i]) & int(masks[j]):
        return None
    t0 = t1 = F32(0)
    with np.errstate(all="ignore"):
        for plane in range(6):
            if not m & (1 << plane):
                continue
            dp0 = _dot4(verts["clip"][i], PLANES[plane])
            dp1 = _dot4(verts["clip"][j], PLANES[plane])
            if not (np.isfinite(dp0) and np.isfinite(dp1)):
                return None
            if dp1 < 0:
                t1 = max(t1, F32(dp1 / F32(dp1 - dp0)))
            if dp0 < 0:
                t0 = max(t0, F32(dp0 / F32(dp0 - dp1)))
            if F32(t0 + t1) >= 1:
                return None
        attrs = [k for k in verts if k not in ("clip", "win")]
        a, b = i, j
        if masks[i]:
            a = _new_vertex(verts, attrs, t0, i, j, scale, translate)
            for k in flat_keys:
                verts[k][a] = verts[k][j].copy()
        if masks[j]:
            b = _new_vertex(verts, attrs, t1, j, i, scale, translate)
            for k in flat_keys:
                verts[k][b] = verts[k][j].copy()
    return a, b


def draw_lines(ctx, mode, clip, win, colors, tc, units, flat, extras, masks, scale, translate, width: float,
               const=(None, {})):
    """Draw the lines of ``mode`` over the transformed vertices (see :func:`.draw.draw_arrays`)."""
    n = win.shape[0]
    pairs = line_pairs(mode, n)
    if masks.any():
        verts = {"clip": list(clip), "win": list(win), "color": list(colors), "tc": list(tc)}
        verts.update({k: list(v) for k, v in extras.items()})
        from .fragment import FLAT_EXTRAS

        keys = ("color",) + tuple(k for k in extras if k in FLAT_EXTRAS) if flat else ()
        clipped = [clip_line(p, masks, verts, scale, translate, keys) for p in pairs]
        kept = [q is not None for q in clipped]
        pairs = [q for q in clipped if q is not None]
        win = np.array(verts["win"], F32).reshape(-1, 4)
        colors = np.array(verts["color"], F32).reshape(-1, 4)
        tc = np.array(verts["tc"], F32).reshape(len(verts["tc"]), -1, 4)
        extras = {k: np.array(verts[k], F32).reshape(-1, 4) for k in extras}
    st = None
    if E.GL_LINE_STIPPLE in ctx.ff.enables:
        from ..core.raster_calls import raster_state

        st = raster_state(ctx)
    if st is not None and st.stipple_pattern != 0xFFFF:  # st_atom_rasterizer.c: all ones is no stipple
        resets = [mode == GL_LINES or k == 0 for k in range(len(line_pairs(mode, n)))]
        if masks.any():  # the clipper keeps each surviving line's flags
            resets = [r for r, q in zip(resets, kept) if q]
        from .fragment import FLAT_EXTRAS

        keys = ("color",) + tuple(k for k in extras if k in FLAT_EXTRAS) if flat else ()
        pairs, win, colors, tc, extras = stipple_lines(st, pairs, resets, win, colors, tc, extras, keys,
                                                       rectangular=E.GL_LINE_SMOOTH in ctx.ff.enables)
    if E.GL_LINE_SMOOTH in ctx.ff.enables:  # the draw module's aaline stage (pipeline/smooth.py)
        from .smooth import draw_aa_lines

        draw_aa_lines(ctx, pairs, win, colors, tc, units, flat, extras, width, const)
        return
    for i1, i2 in pairs:
        found = setup_line(win, i1, i2, width, ctx.width, ctx.height, ctx.draw_surfaces.flip_y)
        if found is None:
            continue
        prim, bbox, planes = found
        xs, ys, cov = pixel_groups(bbox, lambda x, y: coverage(planes, x, y))
        shade(ctx, prim, xs, ys, cov, win, colors, tc, units, flat, extras, const)


def _stipple_on(counter: int, pattern: int, factor: int) -> bool:
    return bool((1 << ((counter // factor) & 0xF)) & pattern)


def stipple_lines(st, pairs, resets, win, colors, tc, extras, flat_keys=(), rectangular=False):
    """The draw module's stipple stage (``draw_pipe_stipple.c``, ``stipple_line``) on window-space lines.

    Per line: ``length = max(|dx|, |dy|)`` (non-smooth lines; ``rectangular``,
    i.e. GL_LINE_SMOOTH: ``sqrtf(dx*dx + dy*dy)``), ``ceilf`` of it
    pixels are tested against ``pattern`` bit ``((counter + i) / factor) & 15``;
    each run of "on" pixels [start, i) becomes a line from ``t0 = start/length``
    to ``t1 = i/length`` (the last to 1.0), its ends interpolated linearly in
    window space for every attribute, position and 1/w included
    (``screen_interp``: ``v0 + t*(v1 - v0)``, float32), not perspective-correct.
    The counter resets on lines flagged DRAW_PIPE_RESET_STIPPLE (each GL_LINES
    segment, the first of a strip or loop) and otherwise runs on. With flat
    shading the flatshade stage has already copied the provoking (second)
    vertex's colours onto the first, so every piece keeps them.

    Returns (pairs, win, colors, tc, extras) with the new vertices appended.
    """
    arrays = {"win": list(win), "color": list(colors), "tc": list(tc)}
    arrays.update({k: list(v) for k, v in extras.items()})
    pattern, factor = st.stipple_pattern, st.stipple_factor
    counter = st.stipple_counter
    out = []

    def vertex(i, j, t):
        t = F32(t)
        for k, a in arrays.items():
            a.append((a[i] + (t * (a[j] - a[i]).astype(F32)).astype(F32)).astype(F32))
        return len(arrays["win"]) - 1

    def copy(i):
        for a in arrays.values():
            a.append(a[i].copy())
        return len(arrays["win"]) - 1

    def emit(i, j, t0, t1):
        a = vertex(i, j, t0) if t0 > 0 else i
        b = vertex(i, j, t1) if t1 < 1 else j
        if flat_keys and a == i:
            a = copy(i)  # the flatshade stage's dup_vert: the shared vertex keeps its own colour
        for k in flat_keys:
            for v in (a, b):
                arrays[k][v] = arrays[k][j].copy()
        out.append((a, b))

    for (i, j), reset in zip(pairs, resets):
        if reset:
            counter = 0
        p0, p1 = arrays["win"][i], arrays["win"][j]
        with np.errstate(all="ignore"):
            if rectangular:
                dx, dy = F32(p1[0] - p0[0]), F32(p1[1] - p0[1])
                length = F32(np.sqrt(F32(F32(dx * dx) + F32(dy * dy))))
            else:
                dx = F32(p0[0] - p1[0]) if p0[0] > p1[0] else F32(p1[0] - p0[0])
                dy = F32(p0[1] - p1[1]) if p0[1] > p1[1] else F32(p1[1] - p0[1])
                length = dx if dx > dy else dy  # MAX2(dx, dy)
        intlength = 0 if not np.isfinite(length) else int(np.ceil(length))
        state, start = False, F32(0)
        for k in range(intlength):
            on = _stipple_on(counter + k, pattern, factor)
            if on != state:
                if state:
                    emit(i, j, F32(start / length), F32(F32(k) / length))
                else:
                    start = F32(k)
                state = on
        if state and start < length:
            emit(i, j, F32(start / length), F32(1))
        counter += intlength
    st.stipple_counter = counter
    n = len(arrays["win"])
    return (out, np.array(arrays["win"], F32).reshape(n, 4), np.array(arrays["color"], F32).reshape(n, 4),
            np.array(arrays["tc"], F32).reshape(n, -1, 4),
            {k: np.array(arrays[k], F32).reshape(n, 4) for k in extras})
