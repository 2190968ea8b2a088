"""Texture coordinate generation (glTexGen) in the vertex stage, as Mesa's fixed-function vertex program.

State (``main/texgen.c``, initial values measured with glGetTexGen): per
coordinate unit, S, T, R and Q each have a mode (EYE_LINEAR), an object
plane and an eye plane ((1,0,0,0), (0,1,0,0), 0, 0 for S, T, R, Q) and an
enable bit (glEnable(GL_TEXTURE_GEN_S..Q) on the active unit). An eye plane
is stored as ``plane * inverse(MV)`` of the modelview current at the call
(``_mesa_transform_vector``: ``u[i] = ((v0*inv[4i] + v1*inv[4i+1]) +
v2*inv[4i+2]) + v3*inv[4i+3]``, C float, the modelview analysed first).

Per vertex (``ffvertex_prog.c`` ``build_texture_transform``; only units the
fragment stage samples, ``_EnabledCoordUnits``), in float32 with every
operation rounded (llvmpipe; DP3/DP4 sum in reverse order, see
:mod:`.normals`):

* OBJECT_LINEAR ``DP4(obj, plane)``; EYE_LINEAR ``DP4(eye, plane)`` with
  ``eye`` the modelview's MUL + 3 MAD chain.
* SPHERE_MAP and REFLECTION_MAP: ``u = eye * RSQ(DP3(eye, eye))``, ``n`` the
  eye normal, ``t = DP3(n, u)``, ``t = t + t``, ``r = (-t)*n + u``
  (an unfused MAD). SPHERE_MAP then ``m = RSQ(DP3(z', z'))`` of
  ``(r.x, r.y, z')`` with ``z' = u.z + ((-t)*n.z + 1)`` (the shader
  compiler reassociates ``r.z + 1``; measured in the shared notes) unless
  a REFLECTION_MAP on R also uses ``r.z``, then ``z' = r.z + 1``
  (measured), and ``out = r*(m*0.5) + 0.5``.
* NORMAL_MAP: the eye normal. A coordinate without generation keeps the
  vertex's texture coordinate.

The texture matrix (:mod:`.draw`) is applied afterwards.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..core import enums as E
from .normals import dp3, dp4, eye_normals, rsq

F32 = np.float32

__all__ = ["TexGenUnit", "texgen_units", "generate", "eye_plane", "set_enabled", "is_enabled", "MODES", "GEN_CAPS",
           "COORDS"]

COORDS = (E.GL_S, E.GL_T, E.GL_R, E.GL_Q)
GEN_CAPS = (E.GL_TEXTURE_GEN_S, E.GL_TEXTURE_GEN_T, E.GL_TEXTURE_GEN_R, E.GL_TEXTURE_GEN_Q)
#: mode -> the coordinates (0..3) that accept it (texgen.c ``texgenfv``)
MODES = {E.GL_OBJECT_LINEAR: (0, 1, 2, 3), E.GL_EYE_LINEAR: (0, 1, 2, 3), E.GL_SPHERE_MAP: (0, 1),
         E.GL_REFLECTION_MAP: (0, 1, 2), E.GL_NORMAL_MAP: (0, 1, 2)}

_INITIAL_PLANES = ((1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 0, 0), (0, 0, 0, 0))


@dataclass
class TexGenUnit:
    """One unit's texgen state: modes, planes (float32, (4, 4): row = coordinate) and the enable bits."""

    modes: list = field(default_factory=lambda: [E.GL_EYE_LINEAR] * 4)
    object_planes: np.ndarray = field(default_factory=lambda: np.array(_INITIAL_PLANES, F32))
    eye_planes: np.ndarray = field(default_factory=lambda: np.array(_INITIAL_PLANES, F32))
    #: bit k set: glEnable(GL_TEXTURE_GEN_S + k)
    enabled: int = 0


def texgen_units(ctx) -> list:
    """The context's texgen state, one :class:`TexGenUnit` per coordinate unit (created on first use)."""
    units = getattr(ctx.ff, "texgen", None)
    if units is None:
        from .state import MAX_TEXTURE_COORDS

        units = [TexGenUnit() for _ in range(MAX_TEXTURE_COORDS)]
        ctx.ff.texgen = units
    return units


def eye_plane(ctx, plane) -> np.ndarray:
    """``plane * inverse(MV)`` as glTexGen(GL_EYE_PLANE) stores it (the modelview analysed first)."""
    mv = ctx.ff.matrices.modelview.top
    from .matrices import DIRTY

    if mv.flags & DIRTY:
        mv.analyse()
    inv = np.asarray(mv.inv, F32)
    v = np.asarray(plane, F32)
    out = np.empty(4, F32)
    with np.errstate(all="ignore"):
        for i in range(4):
            s = F32(v[0] * inv[4 * i])
            for k in (1, 2, 3):
                s = F32(s + F32(v[k] * inv[4 * i + k]))
            out[i] = s
    return out


def _mv_eye(ctx, positions):
    from .transform import transform_points

    return transform_points(ctx.ff.matrices.modelview.top.m, positions)


def generate(ctx, units, positions: np.ndarray, normals: np.ndarray, tc: np.ndarray) -> np.ndarray:
    """Texture coordinates after generation, before the texture matrix.

    Parameters
    ----------
    units : iterable of int
        The units the fragment stage samples (texgen elsewhere has no effect).
    positions : (N, 4) float32 object coordinates.
    normals : (N, 3) float32 object normals.
    tc : (N, U, 4) float32 texture coordinates (not modified).

    Returns
    -------
    numpy.ndarray
        (N, U, 4) float32, ``tc`` itself when no unit generates.
    """
    state = texgen_units(ctx)
    active = [u for u in units if u < len(state) and state[u].enabled]
    if not active:
        return tc
    tc = np.array(tc, F32)
    pos = np.asarray(positions, F32)
    cache = {}

    def eye():
        if "eye" not in cache:
            cache["eye"] = _mv_eye(ctx, pos)
        return cache["eye"]

    def normal():
        if "n" not in cache:
            cache["n"] = eye_normals(ctx, normals)
        return cache["n"]

    def reflect():
        if "r" not in cache:
            e = eye()
            with np.errstate(all="ignore"):
                u = (e[:, :3] * rsq(dp3(e, e))[:, None]).astype(F32)
                n = normal()
                t = dp3(n, u)
                t = (t + t).astype(F32)
                r = ((-t[:, None] * n).astype(F32) + u).astype(F32)
            cache["r"] = (u, n, t, r)
        return cache["r"]

    # r.z + 1 of SPHERE_MAP is reassociated only while r.z has no other use: a REFLECTION_MAP on R
    # shares it (the compiler merges the identical reflection vectors), and then it is literal
    # (measured on unit 0 with GL feedback: reassociated 976-1015 of 1024 components exact, literal 100%)
    reflect_z_live = any(state[u].enabled & 4 and state[u].modes[2] == E.GL_REFLECTION_MAP for u in active)
    for unit in active:
        st = state[unit]
        for k in range(4):
            if not st.enabled & (1 << k):
                continue
            mode = st.modes[k]
            if mode == E.GL_OBJECT_LINEAR:
                tc[:, unit, k] = dp4(pos, st.object_planes[k])
            elif mode == E.GL_EYE_LINEAR:
                tc[:, unit, k] = dp4(eye(), st.eye_planes[k])
            elif mode == E.GL_REFLECTION_MAP:
                tc[:, unit, k] = reflect()[3][:, k]
            elif mode == E.GL_NORMAL_MAP:
                tc[:, unit, k] = normal()[:, k]
            elif mode == E.GL_SPHERE_MAP:
                if "sphere" not in cache:
                    u, n, t, r = reflect()
                    half = F32(0.5)
                    with np.errstate(all="ignore"):
                        if reflect_z_live:
                            z = (r[:, 2] + F32(1)).astype(F32)
                        else:
                            z = (u[:, 2] + ((-t * n[:, 2]).astype(F32) + F32(1)).astype(F32)).astype(F32)
                        v = np.stack([r[:, 0], r[:, 1], z], axis=1)
                        inv_m = (rsq(dp3(v, v)) * half).astype(F32)
                        cache["sphere"] = ((r * inv_m[:, None]).astype(F32) + half).astype(F32)
                tc[:, unit, k] = cache["sphere"][:, k]
    return tc


def set_enabled(ctx, cap: int, state: bool) -> None:
    """glEnable/glDisable(GL_TEXTURE_GEN_S..Q) on the active unit (``enable.c``).

    Unit >= GL_MAX_TEXTURE_COORDS: GL_INVALID_OPERATION ``get_texcoord_unit``
    (measured on unit 8).
    """
    from ..core.errors import invalid_operation

    units = texgen_units(ctx)
    if ctx.active_unit >= len(units):
        raise invalid_operation("glEnable/Disable(texcoord unit)")
    bit = 1 << GEN_CAPS.index(cap)
    st = units[ctx.active_unit]
    st.enabled = (st.enabled | bit) if state else (st.enabled & ~bit)


def is_enabled(ctx, cap: int) -> bool:
    """glIsEnabled(GL_TEXTURE_GEN_S..Q) on the active unit (the same error past unit 7)."""
    from ..core.errors import invalid_operation

    units = texgen_units(ctx)
    if ctx.active_unit >= len(units):
        raise invalid_operation("glIsEnabled(texcoord unit)")
    return bool(units[ctx.active_unit].enabled & (1 << GEN_CAPS.index(cap)))
