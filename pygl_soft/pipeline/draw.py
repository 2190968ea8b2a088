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
A draw's triangles go through these stages together
(:func:`.tribatch.draw_triangles`: every pixel ends as when the triangles
are drawn one by one, by :func:`_draw_triangle`, the reference it is
tested against; ``TRIANGLE_BATCH = False`` draws that way).

After the environments (:func:`.fragment.apply_units`) come the colour
sum and fog (:func:`.fragment.color_ops`, :mod:`.fog`), the alpha test
(:func:`.fragment.alpha_passes`), the depth test (GL_DEPTH_TEST,
glDepthFunc, glDepthMask, on the 24-bit depth buffer), then blending and
the colour mask (:func:`.fragment.write_colors`, :mod:`.blend`). Points
and lines take their own setup (:mod:`.points`, :mod:`.lines`) and the same
fragment stages (:mod:`.primshade`, the stencil test included). glPolygonMode
GL_LINE / GL_POINT (and polygon offset while llvmpipe hands its rasteriser
state to the draw module) runs the draw module's pipeline in :mod:`.polymode`.
Smooth points and lines: :mod:`.smooth`. Not modelled yet (a draw using them
raises NotImplementedError): logic ops. Lighting: :mod:`.lighting`.

Geometry state (:mod:`.geomstate`): user clip planes join the six view
planes in the clip masks and the clipper (:mod:`.clip`); face culling
uses llvmpipe's fixed-point area on the direct path, and on the draw
module's pipeline first ``draw_pipe_cull``'s float determinant; the
scissor box masks the written pixels; glPolygonOffset adds
:func:`polygon_offset` to each fragment's z (llvmpipe's setup applies it
whenever any of GL_POLYGON_OFFSET_FILL / LINE / POINT is enabled:
measured).

A draw is split in two (:func:`prepare`: the vertex stage; :func:`render`:
assembly, clipping, rasterisation) so that glEnd can hold a primitive
back and join the next one of the same mode to it, as Mesa's vbo exec
buffer does (``core/immediate_calls.py``): the draw module decides per
draw whether the clipping path runs, so one vertex outside the view
volume sends the joined primitives down that path (measured: two
perspective quads, the first crossing the near plane, 87.2% without
joining, 100% with).
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..core import enums as E
from . import interp, raster, transform
from .clip import clip_masks, clip_triangle, pipeline_triangles
from .geomstate import culled, geom_state, is_front, scissored, user_clip_planes
from .fragment import (FLAT_EXTRAS, FRAGMENT_CAPS, alpha_passes, apply_units, color_ops, interpolate_extras,
                       sample_unit, unit_texture, vertex_extras)
from .primitives import triangle_indices
from .depthstore import depth_mrd, depth_values, float_depth_units, store
from .texgen import generate
from .state import MAX_TEXTURE_UNITS
from .validate import update_state

F32 = np.float32

__all__ = ["draw_arrays", "prepare", "render", "merge", "Prepared"]

#: capabilities a draw handles: modelled (the depth test) or without effect here (dither,
#: multisample on a single-sample target; seamless cube filtering is read by the texture stage)
_HARMLESS = {E.GL_DITHER, E.GL_MULTISAMPLE, E.GL_TEXTURE_CUBE_MAP_SEAMLESS, E.GL_DEPTH_TEST,
             E.GL_STENCIL_TEST,  # triangles: pipeline/stencil.py (points and lines: not yet)
             E.GL_NORMALIZE, E.GL_RESCALE_NORMAL,  # normals: pipeline/normals.py (texgen)
             E.GL_LINE_STIPPLE,  # pipeline/lines.py (stipple_lines); polygons ignore it
             E.GL_CULL_FACE, E.GL_SCISSOR_TEST,  # pipeline/geomstate.py (the scissor: every primitive)
             *range(0x3000, 0x3008),  # GL_CLIP_PLANE0..7: pipeline/clip.py
             E.GL_POLYGON_OFFSET_FILL, E.GL_POLYGON_OFFSET_LINE, E.GL_POLYGON_OFFSET_POINT,
             E.GL_POINT_SPRITE,  # pipeline/points.py (sprite quads, GL_COORD_REPLACE)
             E.GL_POINT_SMOOTH, E.GL_LINE_SMOOTH,  # pipeline/smooth.py (aapoint / aaline)
             E.GL_LIGHTING, E.GL_COLOR_MATERIAL, *range(0x4000, 0x4008),  # pipeline/lighting.py (GL_LIGHT0..7)
             E.GL_POLYGON_STIPPLE}  # pipeline/stipple.py (filled triangles)

#: st_atom_rasterizer.c passes glPolygonOffset's values when any of these is enabled, and
#: llvmpipe's triangle setup applies them whenever they are nonzero (lp_state_setup.c)
_OFFSET_CAPS = {E.GL_POLYGON_OFFSET_FILL, E.GL_POLYGON_OFFSET_LINE, E.GL_POLYGON_OFFSET_POINT}

#: draw a draw's triangles together (:func:`.tribatch.draw_triangles`); False: one by one
#: (:func:`_draw_triangle`, the reference the batched path is tested against)
TRIANGLE_BATCH = True


def _check_supported(ctx):
    bad = [c for c in ctx.ff.enables if c not in _HARMLESS and c not in FRAGMENT_CAPS]
    if bad:
        raise NotImplementedError("glEnable state not modelled yet: " + ", ".join(f"0x{c:04X}" for c in sorted(bad)))


@dataclass
class Prepared:
    """A draw transformed up to primitive assembly (what :func:`prepare` returns, :func:`render` draws).

    ``varying``: whether the colour, and which units' texture coordinates,
    vary per vertex (see :func:`prepare`). Two prepared draws of the same
    mode concatenate (:func:`merge`) the way ``vbo_merge_draws`` joins
    consecutive glBegin/glEnd primitives into one draw.
    """

    mode: int
    clip: np.ndarray
    win: np.ndarray
    colors: np.ndarray
    tc: np.ndarray
    extras: dict
    units: list
    flat: bool
    indexed: bool
    scale: np.ndarray
    translate: np.ndarray
    const_color: bool = False
    const_units: frozenset = frozenset()
    #: two-sided lighting: the lit back colours (BFC0) and back secondary colours (BFC1), clamped
    back_colors: np.ndarray | None = None
    back_secondary: np.ndarray | None = None

    @property
    def count(self) -> int:
        return int(self.clip.shape[0])

    def take(self, elements: np.ndarray) -> "Prepared":
        """The draw whose vertices are these vertices ``elements`` (indices), in that order."""
        pick = lambda a: np.take(a, elements, axis=0)  # noqa: E731 (faster than a[elements] on rows)
        opt = lambda a: None if a is None else pick(a)  # noqa: E731
        return replace(self, clip=pick(self.clip), win=pick(self.win), colors=pick(self.colors), tc=pick(self.tc),
                       extras={k: pick(v) for k, v in self.extras.items()},
                       back_colors=opt(self.back_colors), back_secondary=opt(self.back_secondary))


def prepare(ctx, mode: int, positions: np.ndarray, colors: np.ndarray, texcoords: np.ndarray,
            normals: np.ndarray | None = None, indexed: bool = False, varying=None, materials=None) -> Prepared:
    """Transform a draw's vertices (the vertex stage); see :func:`draw_arrays` for the arguments.

    ``varying`` is None (every attribute varies) or ``(color, units)``: whether
    the draw's vertex format carries a colour, and the set of units whose
    texture coordinates it carries. ``filter_fp_input_mask``
    (``main/ff_fragment_shader.cpp``) then makes the fragment shader read
    the current colour as a constant when no vertex carries one (and
    lighting is off), and unit u's current texture coordinate when no
    vertex carries one and neither texgen nor a texture matrix is enabled
    on u: the value is not interpolated (measured: a constant colour over a
    perspective floor, 100% with, 95.1% without).

    With GL_LIGHTING the colours are :func:`.lighting.light_vertices`' lit
    ones (``materials``: per-vertex glMaterial values, see there), clamped
    to [0, 1]; separate specular gives the secondary colour, two-sided
    lighting the back colours (:attr:`Prepared.back_colors`).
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
    flip = ctx.height if ctx.draw_surfaces.flip_y else None  # a window-system framebuffer: Y_0_TOP
    scale, translate = transform.viewport_xform(ff.viewport, ff.depth_range, flip)
    win = transform.to_window(clip, scale, translate)
    # colours are clamped to [0, 1] at the vertex (GL_CLAMP_VERTEX_COLOR is TRUE); a NaN
    # component becomes 1 (measured: NaN in r, g or a draws as 1.0 exactly)
    raw = np.asarray(colors, F32)
    colors = np.clip(np.nan_to_num(raw, nan=1.0), F32(0), F32(1)).astype(F32)
    tc = np.array(texcoords, F32).reshape(n, -1, 4)
    if normals is None:  # the current normal for every vertex
        from .normals import current_normal

        normals = np.broadcast_to(current_normal(ctx), (n, 3))
    lit = None
    if E.GL_LIGHTING in ff.enables:  # pipeline/lighting.py; a draw without lighting pays nothing
        from .lighting import clamp_lit, light_vertices

        lit = light_vertices(ctx, positions, normals, raw, materials)
        colors = clamp_lit(lit.front)
    # glTexGen on the units that sample (pipeline/texgen.py), then the texture matrix
    tc = generate(ctx, [u for u, _ in units], positions, normals, tc)
    for u in ff.matrices.texmat_enabled:
        # ffvertex_prog.c: the texture matrix as MUL + 3 MAD over its columns, like the MVP
        tc[:, u] = transform.transform_points(ff.matrices.texture(u).top.m, tc[:, u])
    if E.GL_POINT_SPRITE in ff.enables:
        # ffvertex_prog.c (build_texture_transform): with point sprites on, a unit whose
        # GL_COORD_REPLACE is set gets no texture coordinate output at all; an unwritten output
        # reads as (0, 0, 0, 0) for every primitive (measured: lines and polygons drawn with it)
        from .fragstate import fragment_state

        replace = fragment_state(ctx).coord_replace
        for u in range(tc.shape[1]):
            if replace >> u & 1:
                tc[:, u] = 0
    extras = vertex_extras(ctx, positions)  # fog coordinate (pipeline/fragment.py)
    from .points import size_extra

    extras.update(size_extra(ctx, mode, positions))  # attenuated point sizes (pipeline/points.py)
    back = back2 = None
    if lit is not None:
        from .lighting import clamp_lit

        if lit.front_secondary is not None:  # separate specular: the colour sum adds it (fragment.py)
            extras["secondary"] = clamp_lit(lit.front_secondary)
        if lit.back is not None:
            back = clamp_lit(lit.back)
            back2 = clamp_lit(lit.back_secondary) if lit.back_secondary is not None else None
    const_color, const_units = False, frozenset()
    # the draw's vertex format is Mesa's VertexProgram._VaryingInputs from now on: glBitmap reads
    # it for its texture coordinates (pipeline/pixelrect.py)
    from .vbo_shadow import note_draw

    note_draw(ctx, varying)
    if varying is not None:
        has_color, has_units = varying
        const_color = not has_color and E.GL_LIGHTING not in ff.enables
        texgen = {u for u, _ in units if _texgen_on(ctx, u)}
        # filter_fp_input_mask: with GL_POINT_SPRITE every texture varying may be read
        const_units = frozenset(u for u, _ in units if u not in has_units and u not in texgen
                                and u not in ff.matrices.texmat_enabled and E.GL_POINT_SPRITE not in ff.enables)
    if const_color:
        # the current colour as the fragment shader's constant: clamped too, but NaN becomes 0
        # there (measured), unlike a vertex's NaN (1); every vertex holds the same value
        colors = np.clip(np.nan_to_num(raw, nan=0.0), F32(0), F32(1)).astype(F32)
    return Prepared(mode, clip, win, colors, tc, extras, units, flat, indexed, scale, translate,
                    const_color, const_units, back, back2)


def _texgen_on(ctx, unit: int) -> bool:
    """Whether any of glTexGen's S/T/R/Q is enabled on ``unit`` (``Texture._TexGenEnabled``)."""
    from .texgen import texgen_units

    state = texgen_units(ctx)
    return unit < len(state) and bool(state[unit].enabled)


#: modes whose consecutive draws ``vbo_merge_draws`` joins, with the vertex multiple it needs
_MERGEABLE = {0x0: 1, 0x1: 2, 0x4: 3, 0x7: 4}


def merge(a: Prepared, b: Prepared) -> Prepared | None:
    """``b`` appended to ``a`` when ``vbo_merge_draws`` would join them (same mode, whole primitives), else None."""
    if a.mode != b.mode or a.mode not in _MERGEABLE or a.count % _MERGEABLE[a.mode]:
        return None
    if (a.flat, a.indexed, a.const_color, a.const_units) != (b.flat, b.indexed, b.const_color, b.const_units):
        return None
    cat = lambda x, y: np.concatenate([x, y])  # noqa: E731
    if set(a.extras) != set(b.extras):
        return None
    if (a.back_colors is None) != (b.back_colors is None) or (a.back_secondary is None) != (b.back_secondary is None):
        return None
    opt = lambda x, y: None if x is None else cat(x, y)  # noqa: E731
    return Prepared(a.mode, cat(a.clip, b.clip), cat(a.win, b.win), cat(a.colors, b.colors), cat(a.tc, b.tc),
                    {k: cat(a.extras[k], b.extras[k]) for k in a.extras}, a.units, a.flat, a.indexed,
                    a.scale, a.translate, a.const_color, a.const_units,
                    opt(a.back_colors, b.back_colors), opt(a.back_secondary, b.back_secondary))


def draw_arrays(ctx, mode: int, positions: np.ndarray, colors: np.ndarray, texcoords: np.ndarray,
                normals: np.ndarray | None = None, indexed: bool = False, varying=None,
                elements: np.ndarray | None = None) -> None:
    """Draw ``positions`` (N, 4 object coordinates) as primitive ``mode``.

    ``colors`` is (N, 4), ``texcoords`` (N, units, 4) float32, ``normals``
    (N, 3) (default: the current normal), as captured by glVertex. When a
    vertex lies outside the view volume the draw takes the draw module's
    pipeline (decomposition order and clipper of :mod:`.clip`).

    ``indexed``: the draw is indexed (glDrawElements, a display list's
    vertices: ``vbo_save`` draws them with an index buffer). llvmpipe's
    vbuf then splits GL_QUADS as (0, 1, 3), (1, 2, 3) even when smooth
    (``lp_setup_draw_elements``; measured). A list replayed by glCallList
    (``ctx.lists.replaying``) is indexed. ``varying``: see :func:`prepare`.
    ``elements``: the draw's vertices are ``positions[elements]`` (and so
    on): the arrays hold each distinct vertex once, transformed once.

    Immediate-mode primitives still held back (:func:`pygl_soft.core.immediate_calls.flush_vertices`)
    are drawn first.
    """
    from ..core.immediate_calls import flush_vertices

    flush_vertices(ctx)
    d = prepare(ctx, mode, positions, colors, texcoords, normals, indexed, varying)
    render(ctx, d if elements is None else d.take(elements))


def render(ctx, d: Prepared) -> None:
    """Assemble, clip and rasterise a prepared draw.

    The draw module decides per draw (``llvm_pipeline_generic``): when any
    of its vertices is outside the view volume, all its primitives take
    the pipeline path (decomposition order and clipper of :mod:`.clip`).
    """
    if getattr(ctx.ff, "polygon_stipple_version", 0) != getattr(ctx.ff, "polygon_stipple_handed", 0):
        from .stipple import hand_over  # a new glPolygonStipple pattern goes to gallium (pipeline/stipple.py)

        hand_over(ctx)
    if d.mode >= 0x4:  # unfilled polygons (and the draw module's offset): pipeline/polymode.py
        from .polymode import needs_pipeline, render_unfilled

        if needs_pipeline(ctx, d):
            render_unfilled(ctx, d)
            ctx.draw_surfaces.written()
            return
    win, colors, tc, extras, flat = d.win, d.colors, d.tc, d.extras, d.flat
    ucp = user_clip_planes(ctx)
    masks = clip_masks(d.clip, ucp)
    if d.mode in (0x0, 0x1, 0x2, 0x3):  # points and lines: pipeline/points.py, lines.py
        _render_points_lines(ctx, d, masks & 63)  # user clip planes: triangles only so far
        ctx.draw_surfaces.written()
        return
    back, back2 = d.back_colors, d.back_secondary
    if not masks.any():
        tris = triangle_indices(d.mode, d.count, flat=flat or d.indexed)
    else:
        verts = {"clip": list(d.clip), "win": list(win), "color": list(colors), "tc": list(tc)}
        verts.update({k: list(v) for k, v in extras.items()})
        if back is not None:  # the clipper interpolates the back colours too
            verts["bcolor"] = list(back)
            if back2 is not None:
                verts["bsecondary"] = list(back2)
        tris = []
        cull = geom_state(ctx) if E.GL_CULL_FACE in ctx.ff.enables else None
        for t in pipeline_triangles(d.mode, d.count):
            out = clip_triangle(t, masks, verts, d.scale, d.translate,
                                ("color",) + tuple(k for k in extras if k in FLAT_EXTRAS) if flat else (), ucp)
            if cull is not None:
                out = [o for o in out if not _pipe_culled(cull, verts["win"], o)]
            tris += out
        win = np.array(verts["win"], F32).reshape(-1, 4)
        colors = np.array(verts["color"], F32).reshape(-1, 4)
        tc = np.array(verts["tc"], F32).reshape(len(verts["tc"]), -1, 4)
        extras = {k: np.array(verts[k], F32).reshape(-1, 4) for k in extras}
        if back is not None:
            back = np.array(verts["bcolor"], F32).reshape(-1, 4)
            back2 = np.array(verts["bsecondary"], F32).reshape(-1, 4) if back2 is not None else None
    if back is not None:
        # two-sided lighting without the draw module's pipeline: llvmpipe's setup picks the back
        # colours (BFC0/BFC1) of back-facing triangles (lp_state_setup.c lp_twoside)
        tris, win, colors, tc, extras = _twoside_direct(ctx, np.asarray(tris, np.int64).reshape(-1, 3), win, colors,
                                                        tc, extras, back, back2)
    const = (d.colors[0] if d.const_color and d.count else None, {u: d.tc[0, u] for u in d.const_units})
    if TRIANGLE_BATCH:
        # every triangle at once, each pixel as if drawn one by one (pipeline/tribatch.py)
        from .tribatch import draw_triangles

        draw_triangles(ctx, np.asarray(tris, np.int64).reshape(-1, 3), win, colors, tc, d.units, flat, extras,
                       const)
    else:
        for t in tris:
            _draw_triangle(ctx, t, win, colors, tc, d.units, flat, extras, const)
    ctx.draw_surfaces.written()  # a framebuffer object stores into its attachments


def _twoside_direct(ctx, tris, win, colors, tc, extras, back, back2):
    """Each triangle's own copies of its vertices, with the back colours where it faces back.

    The facing is llvmpipe setup's (the fixed-point area's sign, as culling and
    the stencil test read it: :func:`.raster.setup_triangles`); a triangle that
    setup drops keeps its front colours (it draws nothing).
    """
    if tris.shape[0] == 0:
        return tris, win, colors, tc, extras
    s = raster.setup_triangles(np.asarray(win, F32), tris, ctx.width, ctx.height,
                               bottom_edge=ctx.draw_surfaces.flip_y)
    g = geom_state(ctx)
    backs = np.zeros(tris.shape[0], bool)
    backs[s.index] = ~np.where(s.swapped, is_front(True, g.front_face), is_front(False, g.front_face))
    idx = tris.reshape(-1)
    sel = np.repeat(backs, 3)
    colors = np.where(sel[:, None], back[idx], colors[idx]).astype(F32)
    extras = {k: v[idx] for k, v in extras.items()}
    if back2 is not None and "secondary" in extras:
        extras["secondary"] = np.where(sel[:, None], back2[idx], extras["secondary"]).astype(F32)
    return np.arange(idx.size, dtype=np.int64).reshape(-1, 3), win[idx], colors, tc[idx], extras


def _render_points_lines(ctx, d: Prepared, masks) -> None:
    """GL_POINTS (:mod:`.points`) and GL_LINES / LINE_LOOP / LINE_STRIP (:mod:`.lines`)."""
    from ..core.raster_calls import raster_state
    from .lines import draw_lines
    from .points import draw_points

    st = raster_state(ctx)
    const = (d.colors[0] if d.const_color and d.count else None, {u: d.tc[0, u] for u in d.const_units})
    if d.mode == 0x0:
        extras = dict(d.extras)
        psize = extras.pop("psize", None)  # GL_POINT_DISTANCE_ATTENUATION: per-vertex sizes
        draw_points(ctx, d.win, d.colors, d.tc, d.units, d.flat, extras, masks,
                    st.draw_point_size() if psize is None else psize[:, 0], const, per_vertex=psize is not None)
        if (masks.any() and (masks == 0).any() and E.GL_LINE_STIPPLE in ctx.ff.enables
                and st.stipple_pattern != 0xFFFF):
            # a vertex outside sends the draw down the draw module's pipeline, where a point that
            # survives clip_point passes the stipple stage: stipple_reset_point zeroes the counter
            st.stipple_counter = 0
    else:
        draw_lines(ctx, d.mode, d.clip, d.win, d.colors, d.tc, d.units, d.flat, d.extras, masks, d.scale,
                   d.translate, st.draw_line_width(), const)


def _pipe_culled(g, win, tri) -> bool:
    """``draw_pipe_cull.c``'s ``cull_tri``: the float determinant of the window positions.

    ``det = ex*fy - ey*fx`` with ``e = v0 - v2``, ``f = v1 - v2`` (float32,
    unfused); det < 0 is "ccw" (the same sense as llvmpipe's area > 0); a
    zero det counts as a back face.
    """
    v0, v1, v2 = (win[i] for i in tri)
    with np.errstate(all="ignore"):
        ex, ey = F32(v0[0] - v2[0]), F32(v0[1] - v2[1])
        fx, fy = F32(v1[0] - v2[0]), F32(v1[1] - v2[1])
        det = F32(F32(ex * fy) - F32(ey * fx))
    if det == 0:
        return culled(g, False)
    # det < 0 is llvmpipe's area > 0 (a NaN det is neither: "cw")
    return culled(g, is_front(not det < 0, g.front_face))


def polygon_offset(g, p, mrd=1.0 / ((1 << 24) - 1)) -> np.float32:
    """llvmpipe's depth offset of one triangle (``lp_do_offset_tri``), float32, unfused.

    ``p`` holds the setup-order window positions. With ``d01 = v0 - v1``,
    ``d20 = v2 - v0`` and ``ooa = 1 / (dx01*dy20 - dy01*dx20)``:
    ``dzdx = |(dz20*dy01 - dy20*dz01) * ooa|``, ``dzdy = |(dx20*dz01 -
    dz20*dx01) * ooa|``, ``offset = units' + max(dzdx, dzdy) * factor``
    (the max takes dzdx when unordered) with ``units' = (float)(units *
    mrd * 2)`` in double, ``mrd = 1 / (2^bits - 1)`` of the unorm depth
    buffer (:func:`.depthstore.depth_mrd`); ``mrd`` None (float depth):
    ``units' = units * 2^(exponent(max |z|) - 23)``
    (:func:`.depthstore.float_depth_units`, lp_state_setup.c). The
    fragment's z is ``plane(z) + offset`` before the clamp.
    """
    if g.offset_factor == 0.0 and g.offset_units == 0.0:
        return F32(0)
    p = np.asarray(p, F32)
    with np.errstate(all="ignore"):
        d01 = (p[0, :3] - p[1, :3]).astype(F32)
        d20 = (p[2, :3] - p[0, :3]).astype(F32)
        ooa = F32(F32(1) / F32(F32(d01[0] * d20[1]) - F32(d01[1] * d20[0])))
        res1 = F32(F32(d20[2] * d01[1]) - F32(d20[1] * d01[2]))
        res2 = F32(F32(d20[0] * d01[2]) - F32(d20[2] * d01[0]))
        dzdx, dzdy = abs(F32(res1 * ooa)), abs(F32(res2 * ooa))
        big = dzdx if not (dzdx <= dzdy) else dzdy  # LLVMRealUGT: unordered picks dzdx
        if mrd is None:
            units = float_depth_units(g.offset_units, p[:, 2][None])[0]
        else:
            units = F32(float(F32(g.offset_units)) * mrd * 2)
        return F32(units + F32(big * F32(g.offset_factor)))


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


def _draw_triangle(ctx, t, win, colors, tc, units, flat, extras=None, const=(None, {})):
    s = raster.setup_triangle(win, t, ctx.width, ctx.height, bottom_edge=ctx.draw_surfaces.flip_y)
    if s is None:
        return
    if E.GL_CULL_FACE in ctx.ff.enables:
        # lp_setup_tri.c: the sign of the fixed-point area (setup swapped v0, v1 when negative)
        g = geom_state(ctx)
        if culled(g, is_front(s.order[0] != int(t[0]), g.front_face)):
            return
    xs, ys, cov = _shaded_groups(s)
    cov = scissored(ctx, xs, ys, cov)
    if E.GL_POLYGON_STIPPLE in ctx.ff.enables:  # the stipple shader's kill (pipeline/stipple.py)
        from .stipple import mask as stipple_mask

        cov = cov & stipple_mask(ctx, xs, ys)
    if not cov.any():
        return
    order = list(s.order)
    p = win[order]
    terms = interp.plane_setup(p)
    oow = p[:, 3:4]
    w_plane = interp.planes(terms, oow)
    with np.errstate(all="ignore"):
        r = (F32(1) / interp.evaluate(w_plane, xs, ys)[:, 0]).astype(F32)[:, None]
    const_color, const_tc = const
    if const_color is not None:  # filter_fp_input_mask: the current colour, a constant
        color = np.broadcast_to(const_color, (xs.size, 4))
    elif flat:
        color = np.broadcast_to(colors[order[2]], (xs.size, 4))
    else:
        cp = (colors[order] * oow).astype(F32)
        color = (interp.evaluate(interp.planes(terms, cp), xs, ys) * r).astype(F32)
    texels = {}
    for unit, (target, tex, state, verdict) in units:
        if unit in const_tc:  # filter_fp_input_mask: the current coordinate, a constant
            st = np.broadcast_to(const_tc[unit], (xs.size, 4)).astype(F32)
        else:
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
    zi = None
    if E.GL_DEPTH_TEST in ctx.ff.enables and ctx.depth is not None:  # no depth buffer: no test
        # position z is a linear (not perspective) plane; lp_bld_depth: the fragment z, clamped
        # to [0, 1], becomes round_half_even(fl(z * 16777215)) and is compared as an integer
        zp = interp.planes(terms, p[:, 2:3])
        z = interp.evaluate(zp, px, py)[:, 0]
        if _OFFSET_CAPS & ctx.ff.enables:
            with np.errstate(all="ignore"):
                z = (z + polygon_offset(geom_state(ctx), p, depth_mrd(ctx))).astype(F32)
        zi = depth_values(z, ctx)
    # the back-face stencil state for back-facing triangles (the facing as culling reads it)
    face = 0 if is_front(s.order[0] != int(t[0]), geom_state(ctx).front_face) else 1
    store(ctx, face, px, py, zi, out)
