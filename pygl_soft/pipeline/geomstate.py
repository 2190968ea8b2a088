"""Rasteriser state a draw reads besides the view volume: culling, polygon mode and offset, scissor.

Kept on ``ctx.ff`` as a :class:`GeomState` (``ctx.ff.geom``, created on
first use); the entry points are in ``core/state_calls.py``. The draw
(:mod:`.draw`) applies:

* face culling (``lp_setup_tri.c``: ``triangle_ccw`` / ``triangle_cw`` /
  ``triangle_nop``; ``draw_pipe_cull.c`` on the draw module's pipeline);
* user clip planes (:func:`user_clip_planes`, clipped by :mod:`.clip`);
* the scissor box (GL_SCISSOR_TEST): only covered pixels inside the box are
  written; the 2x2 quads and their derivatives are unchanged.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

__all__ = ["GeomState", "geom_state", "stored_geom_state", "scissored", "is_front", "culled", "user_clip_planes",
           "MAX_CLIP_PLANES"]

#: GL_MAX_CLIP_PLANES of llvmpipe (measured: 8)
MAX_CLIP_PLANES = 8
GL_CLIP_PLANE0 = 0x3000

GL_FRONT, GL_BACK, GL_FRONT_AND_BACK = 0x0404, 0x0405, 0x0408
GL_CW, GL_CCW = 0x0900, 0x0901
GL_FILL = 0x1B02
GL_SCISSOR_TEST = 0x0C11


@dataclass
class GeomState:
    """glCullFace, glFrontFace, glPolygonMode, glPolygonOffset and glScissor, with GL's initial values."""

    cull_face: int = GL_BACK
    front_face: int = GL_CCW
    #: glPolygonMode per face (front, back)
    polygon_mode: list = field(default_factory=lambda: [GL_FILL, GL_FILL])
    offset_factor: float = 0.0
    offset_units: float = 0.0
    #: (x, y, width, height); the initial box is the window's size
    scissor: tuple = (0, 0, 0, 0)
    #: glClipPlane's planes in eye coordinates (``EyeUserPlane``), float32 (8, 4)
    eye_planes: np.ndarray = field(default_factory=lambda: np.zeros((MAX_CLIP_PLANES, 4), np.float32))


def stored_geom_state(ctx) -> GeomState:
    """The context's :class:`GeomState` as GL sets and queries it (created with the window-sized scissor box)."""
    g = getattr(ctx.ff, "geom", None)
    if g is None:
        g = GeomState(scissor=(0, 0, int(ctx.width), int(ctx.height)))
        ctx.ff.geom = g
    return g


def geom_state(ctx) -> GeomState:
    """The state as the rasteriser sees it on the draw framebuffer.

    The stored state itself, except on a y-inverted (window-system)
    framebuffer, where a copy has the front face inverted
    (st_atom_rasterizer.c ``front_ccw``) and the scissor box flipped
    (st_atom_scissor.c: rows ``H - (y + h) .. H - y``).
    """
    g = stored_geom_state(ctx)
    surfaces = getattr(ctx, "draw_surfaces", None)
    if surfaces is None or not surfaces.flip_y:
        return g
    x, y, w, h = g.scissor
    return replace(g, front_face=GL_CW if g.front_face == GL_CCW else GL_CCW,
                   scissor=(x, int(surfaces.height) - (y + h), w, h))


def scissored(ctx, xs: np.ndarray, ys: np.ndarray, cov: np.ndarray, extra_row: bool = False) -> np.ndarray:
    """``cov`` limited to the scissor box (as the rasteriser sees it) when GL_SCISSOR_TEST is enabled.

    ``extra_row``: the box's last row (in rows as stored) plus one, as llvmpipe
    clips point sprites on a y-inverted window (measured: a sprite crossing the
    box's lower GL edge is drawn one row below it; points, lines and
    triangles are not).
    """
    if GL_SCISSOR_TEST not in ctx.ff.enables:
        return cov
    sx, sy, sw, sh = geom_state(ctx).scissor
    return cov & (xs >= sx) & (xs < sx + sw) & (ys >= sy) & (ys < sy + sh + int(extra_row))


def is_front(area_negative: bool, front_face: int) -> bool:
    """Whether a triangle faces front, from the sign of llvmpipe's fixed-point area.

    ``calc_fixed_position``'s area is negative for a counter-clockwise
    triangle in GL window coordinates (y up); llvmpipe calls area > 0
    "ccw" and st_atom_rasterizer.c flips ``front_ccw`` for a framebuffer
    object (Y_0_BOTTOM), so with GL_CCW the front faces have area < 0.
    """
    return area_negative if front_face == GL_CCW else not area_negative


def culled(g: GeomState, front: bool) -> bool:
    """Whether glCullFace's mode removes a triangle facing ``front``."""
    if g.cull_face == GL_FRONT_AND_BACK:
        return True
    return front if g.cull_face == GL_FRONT else not front


def user_clip_planes(ctx) -> list:
    """[(i, plane)] for the enabled GL_CLIP_PLANEi, each plane in clip coordinates (float32 (4,)).

    ``_mesa_update_clip_plane``: ``_ClipUserPlane = EyeUserPlane * inverse(P)``
    by ``_mesa_transform_vector`` (``u[j] = ((v0*m[4j] + v1*m[4j+1]) +
    v2*m[4j+2]) + v3*m[4j+3]``, float32), with the current projection
    analysed; st_atom_clip.c hands these to the draw module.
    """
    enabled = [i for i in range(MAX_CLIP_PLANES) if GL_CLIP_PLANE0 + i in ctx.ff.enables]
    if not enabled:
        return []
    from .matrices import DIRTY

    proj = ctx.ff.matrices.projection.top
    if proj.flags & DIRTY:
        proj.analyse()
    inv = np.asarray(proj.inv, np.float32)
    g = geom_state(ctx)
    out = []
    with np.errstate(all="ignore"):
        for i in enabled:
            v = g.eye_planes[i]
            u = np.empty(4, np.float32)
            for j in range(4):
                acc = np.float32(v[0] * inv[4 * j])
                for k in (1, 2, 3):
                    acc = np.float32(acc + np.float32(v[k] * inv[4 * j + k]))
                u[j] = acc
            out.append((i, u))
    return out
