"""Many triangles through the fragment stages at once, each pixel's result that of drawing them one by one.

What :func:`.draw._draw_triangle` does per triangle (setup, coverage over
the 4x2 groups of its box, planes, texturing, environments, fog, alpha
test, depth and stencil tests, blending) is done here for a draw's
triangles at once:

* setup, culling and the pixel box of every triangle
  (:func:`.raster.setup_triangles`), then the covered groups of all of them
  (:func:`.raster.triangle_groups`), in triangle order;
* the groups laid side by side as one fragment grid (:class:`_Grid`): a
  group stays an 8-wide vector of two 2x2 quads (the sampler's LOD comes
  from the quads, its per-vector decisions from the group), so one
  sampling call gives each fragment the bits it gets when its triangle is
  drawn alone. When every unit's lookup is decided per quad
  (:func:`.fragment.unit_quad_local`: llvmpipe's 8-bit ``texture()``
  path), a group's quads without coverage are left out;
* the attribute planes per triangle (:func:`.interp.planes_batch`, the
  float32 operations of the one-by-one setup, elementwise) evaluated over
  the grid (:func:`.interp.evaluate_rows`, the same fused multiply-adds);
  only what a stage reads is evaluated (the coordinates a target uses; a
  q of 1 at every vertex reuses 1/w's values, its plane being 1/w's);
* texturing, environments, colour sum, fog and the alpha test read nothing
  of the framebuffer: they run once over the whole batch;
* the depth and stencil tests and the colour write read what earlier
  triangles wrote. Fragments of one triangle hit distinct pixels and those
  operations act on each pixel alone, so the fragments are split into
  *layers* by their rank among the fragments of the same pixel
  (:func:`layers`), and the layers run in order: every pixel then sees its
  fragments in triangle order. Without blending and the stencil test the
  outcome per pixel has a closed form (:func:`_resolve_last`: the last
  passing fragment, or the least / greatest z with the depth function's
  tie rule), used instead. With the depth test and that closed form, the
  depths are resolved first and only the fragments that end in the
  framebuffer are shaded (:func:`_early_depth`, as llvmpipe tests depth
  before the shader when nothing the shader does can discard a fragment).

Triangles are taken in chunks of at most :data:`CHUNK_GROUPS` groups of
their boxes (memory), chunk after chunk, and a chunk's covered groups are
shaded :data:`SHADE_GROUPS` at a time, in order (the fragment arrays then
stay in cache: measured 42 -> 35 ms on a full-screen quad). A stage that is off costs
nothing: its varyings are neither interpolated nor its operations run.
"""
from __future__ import annotations

import numpy as np

from ..core import enums as E
from . import interp, raster
from .fragment import (FLAT_EXTRAS, TARGET_NAMES, alpha_passes, apply_units, color_ops, sample_unit,
                       unit_quad_local, write_colors)
from .geomstate import culled, geom_state, is_front
from .depthstore import DEPTH_TESTS, depth_mrd, depth_values, float_depth_units
from .stencil import stencil_depth
from .texel_lut import texel_table
from ..soft.sampler.filter8 import levels_scope

F32 = np.float32

__all__ = ["draw_triangles", "CHUNK_GROUPS", "SHADE_GROUPS", "polygon_offsets", "layers"]

#: the most 4x2 groups of triangle boxes one chunk rasterises (a larger triangle is a chunk alone)
CHUNK_GROUPS = 1 << 17

#: the extra varyings :func:`.fragment.color_ops` reads, and how many of their components
_FRAGMENT_EXTRAS = {"secondary": 3, "fog": 1}

_OFFSET_CAPS = {E.GL_POLYGON_OFFSET_FILL, E.GL_POLYGON_OFFSET_LINE, E.GL_POLYGON_OFFSET_POINT}


def _fronts(swapped: np.ndarray, front_face: int) -> np.ndarray:
    """:func:`.geomstate.is_front` over an array of "area negative" flags."""
    return swapped if is_front(True, front_face) else ~swapped


def polygon_offsets(g, p: np.ndarray, mrd=1.0 / ((1 << 24) - 1)) -> np.ndarray:
    """:func:`.draw.polygon_offset` for T triangles (``p`` (T, 3, >=3) setup-order positions): (T,) float32."""
    if g.offset_factor == 0.0 and g.offset_units == 0.0:
        return np.zeros(p.shape[0], F32)
    p = np.asarray(p, F32)
    with np.errstate(all="ignore"):
        d01 = p[:, 0, :3] - p[:, 1, :3]
        d20 = p[:, 2, :3] - p[:, 0, :3]
        ooa = F32(1) / (d01[:, 0] * d20[:, 1] - d01[:, 1] * d20[:, 0])
        res1 = d20[:, 2] * d01[:, 1] - d20[:, 1] * d01[:, 2]
        res2 = d20[:, 0] * d01[:, 2] - d20[:, 2] * d01[:, 0]
        dzdx, dzdy = np.abs(res1 * ooa), np.abs(res2 * ooa)
        big = np.where(~(dzdx <= dzdy), dzdx, dzdy)  # LLVMRealUGT: unordered picks dzdx
        if mrd is None:  # float depth: lp_state_setup.c scales units by the largest |z|'s exponent
            units = float_depth_units(g.offset_units, p[:, :, 2])
        else:
            units = F32(float(F32(g.offset_units)) * mrd * 2)
        return (units + big * F32(g.offset_factor)).astype(F32)


def layers(lin: np.ndarray, n_pixels: int, single: bool):
    """Index arrays splitting fragments at flat pixel indices ``lin`` into layers (see the module docstring).

    ``single``: the fragments are known to hit distinct pixels (one layer).
    Layer ``k`` holds each pixel's ``k``-th fragment in the given order; a
    single layer is ``slice(None)`` (every fragment).
    """
    n = lin.shape[0]
    if single or n < 2:
        return [slice(None)]
    # each fragment stamps its index on its pixel: a pixel hit twice keeps one stamp only (whichever),
    # so its other fragments read another's. Only the pixels hit are written and read (np.empty: the
    # untouched pages of the framebuffer-sized scratch are never even mapped)
    stamp = np.empty(n_pixels, np.int32)
    own = np.arange(n, dtype=np.int32)
    stamp[lin] = own
    clash = stamp[lin] != own
    if not clash.any():
        return [slice(None)]
    stamp[lin] = 0
    stamp[lin[clash]] = 1
    multi = stamp[lin] == 1
    once = np.nonzero(~multi)[0]
    multi = np.nonzero(multi)[0]
    # the fragments of pixels hit more than once, by pixel (stable: in order within a pixel)
    o = multi[np.argsort(lin[multi], kind="stable")]
    sl = lin[o]
    start = np.ones(o.size, bool)
    start[1:] = sl[1:] != sl[:-1]
    pos = np.arange(o.size)
    rank = pos - np.maximum.accumulate(np.where(start, pos, 0))
    out = []
    for k in range(int(rank.max()) + 1):
        sel = o[rank == k]
        if k == 0:
            sel = np.sort(np.concatenate([once, sel]))
        out.append(sel)
    return out


def _rows(a: np.ndarray, sel: np.ndarray) -> np.ndarray:
    """``a[sel]`` for an (N, 4) float32 array, gathering each row as one 16-byte element."""
    a = np.ascontiguousarray(a, F32)
    return a.view(np.complex128)[:, 0][sel].view(F32).reshape(-1, 4)


def _unit_rows(tc: np.ndarray, unit: int) -> np.ndarray:
    """``tc[:, unit]`` ((N, units, 4) float32) as contiguous (N, 4) rows, each copied as one 16-byte item."""
    if tc.flags.c_contiguous and tc.dtype == F32 and tc.shape[-1] == 4:
        return np.ascontiguousarray(tc.view(np.complex128)[:, unit, 0]).view(F32).reshape(-1, 4)
    return np.ascontiguousarray(tc[:, unit], F32)


def draw_triangles(ctx, tris, win, colors, tc, units, flat, extras=None, const=(None, {})) -> None:
    """Draw the triangles ``tris`` ((T, 3) vertex indices, in order) as :func:`.draw._draw_triangle` draws each.

    The arguments are :func:`.draw._draw_triangle`'s: window positions
    ``win`` (N, 4), ``colors`` (N, 4), ``tc`` (N, units, 4), the sampling
    ``units``, ``flat``, the extra varyings and the constant inputs.
    """
    tris = np.asarray(tris, np.int64).reshape(-1, 3)
    if tris.shape[0] == 0:
        return
    win = np.asarray(win, F32)
    s = raster.setup_triangles(win, tris, ctx.width, ctx.height, bottom_edge=ctx.draw_surfaces.flip_y)
    enables = ctx.ff.enables
    g = geom_state(ctx)
    front = _fronts(s.swapped, g.front_face)
    if E.GL_CULL_FACE in enables:
        # lp_setup_tri.c: the sign of the fixed-point area (setup swapped v0, v1 when negative)
        cull = np.where(front, culled(g, True), culled(g, False))
        s, front = s.take(~cull), front[~cull]
    box = s.bbox.copy()
    if E.GL_SCISSOR_TEST in enables:
        # the scissor only masks writes: groups it removes entirely are not shaded, which no other
        # group's bits depend on
        sx, sy, sw, sh = g.scissor
        box[:, 0] = np.maximum(box[:, 0], sx)
        box[:, 1] = np.maximum(box[:, 1], sy)
        box[:, 2] = np.minimum(box[:, 2], sx + sw - 1)
        box[:, 3] = np.minimum(box[:, 3], sy + sh - 1)
        live = (box[:, 2] >= box[:, 0]) & (box[:, 3] >= box[:, 1])
        s, front, box = s.take(live), front[live], box[live]
    t = box.shape[0]
    if t == 0:
        return
    # each sampling unit's coordinates as their own (N, 4) rows, gathered per batch
    tc = {u: _unit_rows(tc, u) for u, _ in units}
    extras = extras or {}
    # the stored colour as a function of one unit's texel codes, where it is one (pipeline/texel_lut.py)
    table = texel_table(ctx, units, const[0], {k: v for k, v in extras.items() if k in _FRAGMENT_EXTRAS})
    csum = np.cumsum(raster.group_counts(box))
    start = 0
    with levels_scope():  # the textures' 8-bit layouts are built once for the draw's batches
        while start < t:
            base = int(csum[start - 1]) if start else 0
            end = max(int(np.searchsorted(csum, base + CHUNK_GROUPS, side="right")), start + 1)
            _draw_chunk(ctx, s.take(slice(start, end)), front[start:end], box[start:end], win, colors, tc, units,
                        flat, extras, const, g, table)
            start = end


#: cells (4x2 groups or 2x2 quads) laid side by side in one row pair of the fragment grid
ROW_GROUPS = 256


class _Grid:
    """A chunk's cells as a fragment grid: rows of ``L = w * per_row`` pixels, two rows per row of cells.

    A cell is a 4x2 group (``w = 4``) or a 2x2 quad (``w = 2``) at pixel
    ``(cx, cy)``; cell ``i`` sits in row pair ``i // per_row``, columns
    ``w * (i % per_row)`` .. +w-1: its 2x2 quads stay 2x2 quads and, for
    groups, the grid's 4x2 vectors are the groups, so the sampler (``width =
    L``) sees each as when its triangle is drawn alone. The last row pair is
    padded with copies of the last cell (never covered). Fragment arrays are
    (R * 2 * L,) in the grid's row-major order: fragments of one pixel come
    in their cells' order (triangle order).
    """

    def __init__(self, tri, cx, cy, cov, w: int):
        g = tri.size
        self.per_row = per = min(g, ROW_GROUPS)
        self.rows = rows = -(-g // per)
        pad = rows * per - g
        if pad:
            tri, cx, cy = (np.concatenate([a, np.repeat(a[-1:], pad)]) for a in (tri, cx, cy))
            cov = np.concatenate([cov, np.zeros((pad, 2, w), bool)])
        self.width = w * per
        self.n = rows * 2 * self.width
        self.w, self.tri, self.cx, self.cy = w, tri, cx, cy
        shape = (rows, per * w)
        self.tri4 = np.repeat(tri, w).reshape(shape)
        x = np.repeat(cx.astype(F32), w).reshape(-1, w)
        for dx in range(1, w):  # (long strided loops: numpy is slow on a short innermost axis)
            x[:, dx] += F32(dx)
        self.x4f = x.reshape(shape)
        self.y4f = np.repeat(cy.astype(F32), w).reshape(shape)
        self.y2f = np.stack([self.y4f, self.y4f + F32(1)], axis=1)   # both rows of each cell row
        self.extent = (float(cx.max()) + w - 1, float(cy.max()) + 1)     # the largest pixel x and y
        # (cell, dy, dx) -> (row pair, dy, cell in row, dx): a cell row's w coverage bytes moved as one item
        row = {2: np.uint16, 4: np.uint32}[w]
        self.cov = np.ascontiguousarray(cov.reshape(-1, w).view(row).reshape(rows, per, 2).transpose(0, 2, 1)
                                        ).view(bool).reshape(-1)

    def per_cell(self, a: np.ndarray) -> np.ndarray:
        """(n,) per fragment: each fragment's cell's value of ``a`` (one per cell, padded cells included)."""
        a = np.repeat(np.asarray(a), self.w).reshape(self.rows, 1, self.width)
        return np.broadcast_to(a, (self.rows, 2, self.width)).reshape(-1)

    def pixels(self, fb_width: int) -> np.ndarray:
        """(n,) int64 flat framebuffer index ``y * fb_width + x`` of every fragment."""
        base = (self.cy * fb_width + self.cx).reshape(self.rows, self.per_row)
        out = np.empty((self.rows, 2, self.per_row, self.w), np.int64)
        for dy in (0, 1):  # (long strided loops: numpy is slow on a short innermost axis)
            for dx in range(self.w):
                np.add(base, dy * fb_width + dx, out=out[:, dy, :, dx])
        return out.reshape(-1)

    @classmethod
    def of_groups(cls, tri, gx, gy, cov, quads: bool):
        """The grid of 4x2 groups (``cov`` (G, 8)), or with ``quads`` of their 2x2 quads holding coverage."""
        cov = cov.reshape(-1, 2, 4)
        if not quads:
            return cls(tri, gx * 4, gy * 2, cov, 4)
        # (group, dy, quad, dx) -> (group, quad, dy, dx): each group's left quad, then its right one
        # (a quad row's two coverage bytes moved as one uint16)
        qc = np.ascontiguousarray(np.ascontiguousarray(cov).view(np.uint16).reshape(-1, 2, 2).transpose(0, 2, 1))
        words = qc.reshape(-1, 2).view(np.uint32)[:, 0]   # a quad's 4 coverage bytes as one word
        keep = np.nonzero(words)[0]
        g = keep >> 1
        return cls(tri[g], gx[g] * 4 + (keep & 1) * 2, gy[g] * 2, words[keep].view(bool).reshape(-1, 2, 2), 2)

    def evaluate(self, plane) -> np.ndarray:
        """(n, K) plane values (a transposed view of a (K, n) array)."""
        v = interp.evaluate_rows(plane, self.tri4, self.x4f, self.y4f, self.y2f, self.extent)
        return v.reshape(v.shape[0], -1).T


#: the most covered groups shaded at once: a triangle's groups may be split between batches (its
#: fragments hit distinct pixels), and batches of this size keep the fragment arrays in cache
SHADE_GROUPS = 1 << 13


def _draw_chunk(ctx, s, front, box, win, colors, tc, units, flat, extras, const, g, table) -> None:
    tri, gx, gy, cov = raster.triangle_groups(s, box)
    if tri.size == 0:
        return
    enables = ctx.ff.enables
    if E.GL_POLYGON_STIPPLE in enables:
        # the stipple shader's kill (pipeline/stipple.py); stippled draws take the draw module's
        # pipeline today (pipeline/polymode.py needs_pipeline), this keeps the batched path right too
        from .stipple import mask_groups

        cov = mask_groups(ctx, gx, gy, cov)
    seamless = E.GL_TEXTURE_CUBE_MAP_SEAMLESS in enables
    # every stage per fragment, the lookups per quad: the quads of a group without coverage are left out
    quads = all(unit_quad_local(*found, ctx.ff.unit_lod_bias.get(u, 0.0), seamless) for u, found in units)
    for a in range(0, tri.size, SHADE_GROUPS):
        b = min(a + SHADE_GROUPS, tri.size)
        t0, t1 = int(tri[a]), int(tri[b - 1]) + 1   # the groups come triangle by triangle
        _shade(ctx, s.take(slice(t0, t1)), front[t0:t1], tri[a:b] - t0, gx[a:b], gy[a:b], cov[a:b], quads,
               seamless, win, colors, tc, units, flat, extras, const, g, table)


def _shade(ctx, s, front, tri, gx, gy, cov, quads, seamless, win, colors, tc, units, flat, extras, const,
           g, table) -> None:
    """Shade and resolve the covered groups ``(tri, gx, gy, cov)`` of the triangles ``s`` (in order).

    ``table``: a :class:`.texel_lut.TexelTable` or None; where the unit's
    lookup returns packed codes, the table gives the stored bytes.
    """
    enables = ctx.ff.enables
    rows = lambda a: np.take(a, s.order, axis=0)  # noqa: E731 (per-vertex rows in setup order)
    p = rows(win)                                      # (T, 3, 4) setup order
    terms = interp.plane_setup_batch(p)
    early = _early_depth(ctx, s)
    if early:
        # only the fragments that end in the framebuffer are shaded (their depth is stored here)
        cov = _depth_winners(ctx, terms, p, g, tri, gx, gy, cov)
        live = np.nonzero(cov.view(np.uint64)[:, 0])[0]
        if live.size == 0:
            return
        tri, gx, gy, cov = tri[live], gx[live], gy[live], cov[live]
    grid = _Grid.of_groups(tri, gx, gy, cov, quads)
    n = grid.n
    oow = p[:, :, 3:4]
    const_color, const_tc = const
    # the perspective-correct inputs evaluated at once (one set of checks and buffers; the columns
    # are independent): 1/w, then the smooth colour and each unit's (s, t, r[, q]) over w
    inputs = {}
    if const_color is None and not flat:
        inputs["color"] = rows(colors)
    used = {}
    for unit, (target, tex, state, verdict) in units:
        used[unit] = cols = _used_coords(target, tex, state, verdict)
        if unit not in const_tc:  # (filter_fp_input_mask: a constant coordinate is the current one)
            vals = rows(tc[unit])[:, :, cols]
            # q = 1 at every vertex (glTexCoord2f): q's plane is 1/w's (1 * oow == oow), its values w_eval's
            inputs[unit] = vals[..., :-1] if np.all(vals[..., -1] == 1) else vals
    with np.errstate(all="ignore"):
        planes = np.concatenate([oow] + [v * oow for v in inputs.values()], axis=2)
    values = grid.evaluate(interp.planes_batch(terms, planes))
    w_eval = values[:, :1]
    with np.errstate(all="ignore"):
        r = F32(1) / w_eval
        at, k = {}, 1
        for key, v in inputs.items():
            at[key] = values[:, k:k + v.shape[2]] * r
            k += v.shape[2]

    def smooth(values):  # (T, 3, K) vertex values -> (n, K) perspective-correct at the fragments
        with np.errstate(all="ignore"):
            return grid.evaluate(interp.planes_batch(terms, values * oow)) * r

    def provoking(values):  # the last vertex's values, per fragment
        return values[s.order[:, 2]][grid.per_cell(grid.tri)]

    if const_color is not None:  # filter_fp_input_mask: the current colour, a constant
        color = np.broadcast_to(np.asarray(const_color, F32), (n, 4))
    elif flat:
        color = provoking(colors)
    else:
        color = at["color"]
    texels = {}
    for unit, (target, tex, state, verdict) in units:
        cols = used[unit]
        if unit in const_tc:  # filter_fp_input_mask: the current coordinate, a constant
            st = np.broadcast_to(np.asarray(const_tc[unit], F32)[cols], (n, len(cols)))
            st, q = st[:, :-1], st[:, -1]
        elif at[unit].shape[1] < len(cols):  # q = 1 at every vertex
            st = at[unit]
            with np.errstate(all="ignore"):
                q = w_eval[:, 0] * r[:, 0]
        else:
            st, q = at[unit][:, :-1], at[unit][:, -1]
        with np.errstate(all="ignore"):
            rq = F32(1) / q
            coords = st * rq[:, None]
            if len(cols) == 4:
                # all projected: a cube map's shadow reference is q * (1/q) (pipeline/fragment.py)
                coords = np.column_stack([coords, q * rq])
        texels[unit] = sample_unit(target, tex, state, verdict, coords, grid.width,
                                   ctx.ff.unit_lod_bias.get(unit, 0.0),
                                   seamless=seamless, packed=table is not None)
    packed = texels[units[0][0]] if table is not None else None
    if packed is not None and packed.dtype == np.uint64:
        out = None
        passed = table.passes(packed)
    else:
        packed = None
        out = apply_units(ctx, units, texels, np.asarray(color, F32))
        # the varyings the colour sum and fog read (a point size for GL_POINT polygons is not one)
        ex = {k: provoking(v) if flat and k in FLAT_EXTRAS else smooth(rows(v)[:, :, :_FRAGMENT_EXTRAS[k]])
              for k, v in extras.items() if k in _FRAGMENT_EXTRAS}
        out = color_ops(ctx, out, ex)
        passed = alpha_passes(ctx, out)
    keep = grid.cov
    if passed is not None:
        keep = keep & passed
    sel = np.nonzero(keep)[0]
    if sel.size == 0:
        return
    fb_w = ctx.width
    lin = grid.pixels(fb_w)[sel]
    # (N, 4) float32 colours, or the bytes to store (uint8) from the packed texels
    out = _rows(out, sel) if packed is None else table.stored(packed[sel])
    if early:  # one fragment a pixel, its depth test passed and its depth stored
        _resolve(ctx, slice(None), lin, out, None, None)
        return
    ftri = grid.per_cell(grid.tri)[sel] if E.GL_DEPTH_TEST in enables or E.GL_STENCIL_TEST in enables else None
    zi = None
    if E.GL_DEPTH_TEST in enables and ctx.depth is not None:  # no depth buffer: no test
        # position z is a linear (not perspective) plane; lp_bld_depth: the fragment z, clamped
        # to [0, 1], becomes round_half_even(fl(z * 16777215)) and is compared as an integer
        if fb_w & (fb_w - 1) == 0:
            py, px = lin >> (fb_w.bit_length() - 1), lin & (fb_w - 1)
        else:
            py, px = np.divmod(lin, fb_w)
        z = interp.evaluate_at(interp.planes_batch(terms, p[:, :, 2:3]), ftri, px, py)[:, 0]
        if _OFFSET_CAPS & enables:
            with np.errstate(all="ignore"):
                z = (z + polygon_offsets(g, p, depth_mrd(ctx))[ftri]).astype(F32)
        zi = depth_values(z, ctx)
    stencil = E.GL_STENCIL_TEST in enables and ctx.stencil is not None  # no stencil buffer: no test
    face = np.where(front[ftri], 0, 1) if stencil else None
    if not stencil and E.GL_BLEND not in enables and s.order.shape[0] > 1 and _resolve_last(ctx, lin, out, zi):
        return
    for lay in layers(lin, ctx.width * ctx.height, s.order.shape[0] == 1):
        if stencil:
            for f in (0, 1):
                part = np.nonzero(face == f)[0] if isinstance(lay, slice) else lay[face[lay] == f]
                if part.size:
                    _resolve(ctx, part, lin, out, zi, f)
        else:
            _resolve(ctx, lay, lin, out, zi, None)


def _early_depth(ctx, s) -> bool:
    """Whether the depth test may run before shading, leaving only the fragments that end in the framebuffer.

    With the depth test on and nothing else deciding which fragments are
    stored (no alpha test, stencil test or blending), a pixel ends with the
    colour of one fragment, found from the depths alone
    (:func:`_resolve_last`'s closed form): the others need no colour. Their
    quads are left out, which changes no other quad's values (each quad's
    lookups, LOD included, come from its own pixels: :func:`.fragment.unit_quad_local`;
    with 4x2 groups, a group is kept or left out whole).
    """
    e = ctx.ff.enables
    if E.GL_DEPTH_TEST not in e or ctx.depth is None or _pixels(ctx.depth) is None or s.order.shape[0] < 2:
        return False
    if E.GL_ALPHA_TEST in e or E.GL_BLEND in e or (E.GL_STENCIL_TEST in e and ctx.stencil is not None):
        return False
    return not ctx.ff.depth_mask or ctx.ff.depth_func in _WINNERS


def _depth_winners(ctx, terms, p, g, tri, gx, gy, cov) -> np.ndarray:
    """The coverage ``cov`` (G, 8) cut to the fragments that end in the framebuffer; their depths are stored.

    The fragments in order (group by group, pixel by pixel) meet the depth
    test as :func:`_resolve_last` resolves it.
    """
    frag = np.nonzero(cov.reshape(-1))[0]
    grp, k = frag >> 3, frag & 7
    px, py = gx[grp] * 4 + raster.GROUP_DX[k], gy[grp] * 2 + raster.GROUP_DY[k]
    ftri = tri[grp]
    z = interp.evaluate_at(interp.planes_batch(terms, p[:, :, 2:3]), ftri, px, py)[:, 0]
    if _OFFSET_CAPS & ctx.ff.enables:
        with np.errstate(all="ignore"):
            z = (z + polygon_offsets(g, p, depth_mrd(ctx))[ftri]).astype(F32)
    keep = _winners(ctx, py * ctx.width + px, depth_values(z, ctx))
    out = np.zeros(cov.size, bool)
    out[frag[keep]] = True
    return out.reshape(cov.shape)


#: depth functions whose sequence of tests and writes leaves each pixel the fragment of least (most) z:
#: (take the largest z, ties to the later fragment)
_WINNERS = {E.GL_LESS: (False, False), E.GL_LEQUAL: (False, True), E.GL_GREATER: (True, False),
            E.GL_GEQUAL: (True, True)}


def _resolve_last(ctx, lin, out, zi) -> bool:
    """The colour (and depth) writes of fragments in order, without layers, where the order is simple.

    :func:`_winners` finds each pixel's fragment; False where it cannot (the
    caller draws the layers).
    """
    keep = _winners(ctx, lin, zi)
    if keep is None:
        return False
    _resolve(ctx, slice(None), lin if keep is True else lin[keep], out if keep is True else out[keep], None, None)
    return True


def _winners(ctx, lin, zi):
    """Which fragments (at flat pixels ``lin``, depths ``zi`` or None) end in the framebuffer; depths stored.

    Without blending and the stencil test a pixel ends with the colour of
    the last fragment that passed (the colour mask keeps the same masked
    channels for every one) and, with depth writes, the depth of the one
    that won. No depth test: the last fragment wins. The depth test without
    depth writes: each fragment meets the stored depth, the last passing one
    wins. With depth writes and LESS (LEQUAL): the fragment of least z wins,
    the first (last) of those with that z, if it passes the stored depth --
    a later one meets a depth at most its own, an earlier one is outdone
    (GREATER, GEQUAL: the same with the largest z). Returns a bool mask (at
    most one fragment a pixel), True for every fragment, or None (nothing
    done) for the other depth functions.
    """
    n = lin.shape[0]
    idx = np.arange(n, dtype=np.int64)
    # pixels hit once (the common case where triangles meet edge to edge) need no per-pixel reduction
    stamp = np.empty(ctx.width * ctx.height, np.int64)
    stamp[lin] = idx
    once = bool((stamp[lin] == idx).all())
    keep = True
    if zi is not None:
        depth = _pixels(ctx.depth)
        if depth is None:
            return None
        old = depth[lin]
        if ctx.ff.depth_mask and not once:
            if ctx.ff.depth_func not in _WINNERS:
                return None
            largest, later = _WINNERS[ctx.ff.depth_func]
            # one 64-bit key per fragment: z above, the order below (reversed where the earlier wins ties)
            z = zi.astype(np.uint64)
            if largest:
                z = np.uint64(0xFFFFFFFF) - z  # every depth format's values fit 32 bits
            key = (z << np.uint64(32)) | (np.uint64(n) - idx.astype(np.uint64) if later else idx.astype(np.uint64))
            best = np.empty(ctx.width * ctx.height, np.uint64)
            best[lin] = np.uint64(2 ** 64 - 1)
            np.minimum.at(best, lin, key)
            won = best[lin] == key
            once = True  # one winner per pixel left
        else:
            won = None
        passed = DEPTH_TESTS[ctx.ff.depth_func](zi, old)
        keep = passed if won is None else passed & won
        if ctx.ff.depth_mask:
            depth[lin[keep]] = zi[keep]
    if not once:
        # the last of the (passing) fragments of each pixel
        sel = idx if keep is True else idx[keep]
        last = stamp
        last[lin[sel]] = -1
        np.maximum.at(last, lin[sel], sel)
        last_mask = np.zeros(n, bool)
        last_mask[sel] = last[lin[sel]] == sel
        keep = last_mask
    return keep


def _pixels(a: np.ndarray | None):
    """A 1-D view of a framebuffer array, one element per pixel (an RGBA8 pixel as one uint32), or None."""
    if a is None or not a.flags.c_contiguous or (a.ndim == 3 and a.dtype != np.uint8):
        return None  # (a float colour buffer: written through fragment.write_colors)
    return (a.view(np.uint32) if a.ndim == 3 else a).reshape(-1)


def _resolve(ctx, idx, lin, out, zi, face) -> None:
    """Depth / stencil tests and the colour write of fragments ``idx`` (distinct pixels, flat indices ``lin``)."""
    from .fragstate import fragment_state
    from .fragment import GL_BLEND, to_unorm8

    lin, out = lin[idx], out[idx]
    zi = None if zi is None else zi[idx]
    depth = _pixels(ctx.depth) if zi is not None else None
    if face is not None:
        py, px = np.divmod(lin, ctx.width)
        # pipeline/stencil.py: the stencil test, then the depth test on what passes it
        test = None if zi is None else (
            lambda m: DEPTH_TESTS[ctx.ff.depth_func](zi[m], ctx.depth[py[m], px[m]]))
        s_pass, z_pass = stencil_depth(ctx, face, px, py, test)
        passed = s_pass & z_pass
    elif zi is not None:
        passed = DEPTH_TESTS[ctx.ff.depth_func](
            zi, ctx.depth[lin // ctx.width, lin % ctx.width] if depth is None else depth[lin])
    else:
        passed = None
    if passed is not None:
        lin, out = lin[passed], out[passed]
        if zi is not None:
            zi = zi[passed]
            if ctx.ff.depth_mask:
                if depth is None:
                    ctx.depth[lin // ctx.width, lin % ctx.width] = zi
                else:
                    depth[lin] = zi
    if getattr(ctx.draw_surfaces, "extra_draw_points", None):  # several draw buffers (glDrawBuffers)
        from .depthstore import write_all_buffers
        write_all_buffers(ctx, lin // ctx.width, lin % ctx.width, out)
        return
    color = _pixels(ctx.color)
    if color is None:
        y, x = lin // ctx.width, lin % ctx.width
        ctx.color[y, x] = write_colors(ctx, out, ctx.color[y, x])
        return
    b = fragment_state(ctx).blend
    if GL_BLEND not in ctx.ff.enables and all(b.color_mask):
        # blend_colors without blending and with every channel written: the source as stored
        src = to_unorm8(out)
    else:
        src = write_colors(ctx, out, color[lin].view(np.uint8).reshape(-1, 4))
    color[lin] = np.ascontiguousarray(src).view(np.uint32).reshape(-1)


def _used_coords(target, tex, state, verdict) -> list:
    """The coordinate columns a unit's lookup reads, q last (:func:`.fragment.sample_unit`)."""
    name, dims = TARGET_NAMES.get(target, (None, 4))
    if name is None:
        return [0, 1, 2, 3]
    fmt = tex.images[0][verdict.base_level].fmt
    shadow = state.compare_mode == E.GL_COMPARE_REF_TO_TEXTURE and fmt.is_depth
    used = list(range(dims + (1 if shadow else 0)))
    return used if used[-1] == 3 else used + [3]
