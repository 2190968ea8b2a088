"""The draw module's clipper (``gallium/auxiliary/draw/draw_pipe_clip.c``, Mesa 22.3), plain float32 C.

When any vertex of a draw lies outside the view volume, llvmpipe's draw
module runs its whole "pipeline" for that draw: primitives are decomposed
in ``draw_decompose_tmp.h``'s order (:func:`pipeline_triangles`, which for
fans, quads and quad strips differs from the direct path of
:mod:`.primitives`), and each triangle goes through :func:`clip_triangle`:

* a triangle whose vertices are all inside passes; one with all three
  outside the same plane is dropped;
* otherwise Sutherland-Hodgman over the planes in order x <= w, -w <= x,
  y <= w, -w <= y, -w <= z, z <= w, with ``dp = w -+ c`` (``dot4`` with the
  plane); a vertex is kept when ``dp >= 0``; a NaN distance drops the
  triangle; the new vertex is interpolated from the vertex with the smaller
  ``|dp|`` (``t = dp_s / (dp_s - dp_o)``, ``new = o + t*(s - o)``: LINTERP
  with ``out`` the start), position and every attribute alike;
* a new vertex's window position is ``fl(fl(c * oow) * scale) + translate``
  with ``oow = 1/w`` (no fused multiply-add, unlike the vertex shader's);
* the polygon is emitted as the fan (v[i-1], v[i], v0); with flat shading,
  v0 first receives the provoking (original third) vertex's flat attributes.
"""
from __future__ import annotations

import numpy as np

F32 = np.float32

__all__ = ["pipeline_triangles", "clip_masks", "clip_triangle"]

GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN = 0x4, 0x5, 0x6
GL_QUADS, GL_QUAD_STRIP, GL_POLYGON = 0x7, 0x8, 0x9

#: draw->plane[0..5] (draw_context.c)
PLANES = np.array([[-1, 0, 0, 1], [1, 0, 0, 1], [0, -1, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [0, 0, -1, 1]], F32)


def pipeline_triangles(mode: int, n: int) -> np.ndarray:
    """(T, 3) vertex indices in ``draw_decompose_tmp.h`` order (last-vertex convention)."""
    if mode == GL_TRIANGLES:
        t = np.arange(n - n % 3).reshape(-1, 3)
    elif mode == GL_TRIANGLE_STRIP:
        i = np.arange(max(n - 2, 0))
        odd = (i & 1) == 1
        t = np.stack([np.where(odd, i + 1, i), np.where(odd, i, i + 1), i + 2], axis=1)
    elif mode == GL_TRIANGLE_FAN:
        i = np.arange(max(n - 2, 0))
        t = np.stack([np.zeros_like(i), i + 1, i + 2], axis=1)
    elif mode == GL_POLYGON:
        i = np.arange(max(n - 2, 0))
        t = np.stack([i + 1, i + 2, np.zeros_like(i)], axis=1)
    elif mode == GL_QUADS:
        b = np.arange(0, n - 3, 4)
        t = np.stack([np.stack([b, b + 1, b + 3], 1), np.stack([b + 1, b + 2, b + 3], 1)], 1).reshape(-1, 3)
    elif mode == GL_QUAD_STRIP:
        i = np.arange(0, n - 3, 2)
        t = np.stack([np.stack([i + 2, i, i + 3], 1), np.stack([i, i + 1, i + 3], 1)], 1).reshape(-1, 3)
    else:
        raise NotImplementedError(f"primitive mode 0x{mode:X} is not drawn yet")
    return np.asarray(t, np.int64).reshape(-1, 3)


def _dot4(v, p):
    """``dot4`` of draw_pipe_clip.c: ``((a0*b0 + a1*b1) + a2*b2) + a3*b3`` in float32."""
    v = v.astype(F32)
    return F32(F32(F32(F32(v[0] * p[0]) + F32(v[1] * p[1])) + F32(v[2] * p[2])) + F32(v[3] * p[3]))


def clip_masks(clip: np.ndarray, user_planes=()) -> np.ndarray:
    """(N,) int clip masks: bit k set when the vertex is outside plane k (NaN: inside, as the comparisons).

    ``user_planes``: [(i, plane)] of the enabled user clip planes (clip
    coordinates); bit 6 + i is set when ``0 > dot`` with ``dot = ((x*p0 +
    y*p1) + z*p2) + w*p3`` (``draw_llvm.c`` ``generate_clipmask``).
    """
    with np.errstate(all="ignore"):
        x, y, z, w = clip.T
        outs = [x > w, -w > x, y > w, -w > y, -w > z, z > w]
        mask = np.zeros(clip.shape[0], np.int64)
        for k, o in enumerate(outs):
            mask |= o.astype(np.int64) << k
        c = clip.astype(F32)
        for i, p in user_planes:
            d = (c[:, 0] * p[0]).astype(F32)
            for k in (1, 2, 3):
                d = (d + (c[:, k] * p[k]).astype(F32)).astype(F32)
            mask |= (F32(0) > d).astype(np.int64) << (6 + i)
    return mask


def clip_triangle(tri, masks, verts: dict, scale, translate, flat_keys=(), user_planes=()):
    """Clip one triangle; returns a list of (i, j, k) triangles indexing ``verts`` (which may grow).

    ``verts`` maps 'clip' and 'win' and attribute names to lists of float32
    (4,) arrays; new vertices are appended to every list. ``user_planes``
    as for :func:`clip_masks`: clipped after the six view planes, in
    ascending order (``u_bit_scan`` over the mask bits 6 + i).
    """
    i0, i1, i2 = (int(v) for v in tri)
    m = masks[i0] | masks[i1] | masks[i2]
    if m == 0:
        return [(i0, i1, i2)]
    if masks[i0] & masks[i1] & masks[i2]:
        return []
    attrs = [k for k in verts if k not in ("clip", "win")]
    inlist = [i0, i1, i2]
    planes = [(k, PLANES[k]) for k in range(6)] + [(6 + i, np.asarray(p, F32)) for i, p in user_planes]
    with np.errstate(all="ignore"):
        for plane, p in planes:
            if not m & (1 << plane) or len(inlist) < 3:
                continue
            out = []
            prev = inlist[0]
            dp_prev = _dot4(verts["clip"][prev], p)
            if not np.isfinite(dp_prev):
                return []
            ring = inlist + [inlist[0]]
            for vert in ring[1:]:
                dp = _dot4(verts["clip"][vert], p)
                if not np.isfinite(dp):
                    return []
                if dp_prev >= 0:
                    out.append(prev)
                    different = dp < 0
                else:
                    different = not (dp < 0)
                if different:
                    denom = F32(dp - dp_prev)
                    if dp < 0:
                        if -dp < dp_prev:
                            t, o, i = F32(dp / denom), vert, prev
                        else:
                            t, o, i = F32(-dp_prev / denom), prev, vert
                    else:
                        if -dp_prev < dp:
                            t, o, i = F32(-dp_prev / denom), prev, vert
                        else:
                            t, o, i = F32(dp / denom), vert, prev
                    out.append(_new_vertex(verts, attrs, t, o, i, scale, translate))
                prev, dp_prev = vert, dp
            inlist = out
    if len(inlist) < 3:
        return []
    if flat_keys and inlist[0] != i2:
        # copy_flat: the provoking vertex's flat attributes onto a duplicate of v0
        dup = _duplicate(verts, inlist[0])
        for k in flat_keys:
            verts[k][dup] = verts[k][i2].copy()
        inlist[0] = dup
    return [(inlist[i - 1], inlist[i], inlist[0]) for i in range(2, len(inlist))]


def _lerp(t, out, inn):
    """LINTERP(t, out, in) = out + t * (in - out), float32, unfused."""
    return (out + (t * (inn - out).astype(F32)).astype(F32)).astype(F32)


def _new_vertex(verts, attrs, t, out, inn, scale, translate):
    pos = _lerp(t, verts["clip"][out], verts["clip"][inn])
    oow = F32(F32(1) / pos[3])
    win = np.empty(4, F32)
    for k in range(3):
        win[k] = F32(F32(F32(pos[k] * oow) * scale[k]) + translate[k])
    win[3] = oow
    verts["clip"].append(pos)
    verts["win"].append(win)
    for a in attrs:
        verts[a].append(_lerp(t, verts[a][out], verts[a][inn]))
    return len(verts["clip"]) - 1


def _duplicate(verts, i):
    for k in verts:
        verts[k].append(verts[k][i].copy())
    return len(verts["clip"]) - 1
