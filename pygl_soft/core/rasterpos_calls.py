"""glRasterPos*, glWindowPos* and the current raster position state (GL 4.6 compatibility, 14.7).

Mesa 22.3 (``main/rastpos.c``): with the fixed-function vertex stage,
``st_RasterPos`` calls ``_mesa_RasterPos``, a C float computation on the
CPU (not the draw module):

* ``eye = MV * obj``, ``clip = P * eye`` by ``TRANSFORM_POINT``
  (``((m0*x + m4*y) + m8*z) + m12*w`` per row, every operation rounded
  to float);
* the position is invalid when ``z < -w`` or ``z > w`` (each skipped while
  GL_DEPTH_CLAMP is on), ``|x| > w`` or ``|y| > w``, or an enabled user
  clip plane gives a negative ``dot(clip, plane)``;
* ``d = 1/w`` (1 when ``w == 0``), ``ndc = clip * d``, window ``ndc *
  scale + translate`` (``_mesa_get_viewport_xform``, no y inversion: the
  raster position is in GL window coordinates even on a Y_0_TOP window),
  ``RasterPos[3] = clip w`` (clamped to the depth range while
  GL_DEPTH_CLAMP is on: Mesa clamps w, not z);
* the distance is ``sqrtf(ex*ex + ey*ey + ez*ez)`` (or the current fog
  coordinate when GL_FOG_COORD_SRC is GL_FOG_COORD);
* colours are the current colours, unclamped; with GL_LIGHTING
  ``shade_rastpos``'s C lighting (:func:`_shade_rastpos`: not the vertex
  program's, measured 46% equal to it); texture coordinates the current ones
  (OBJECT_LINEAR / EYE_LINEAR texgen applied) times each unit's texture
  matrix.

``window_pos3f``: ``RasterPos = (x, y, clamp(z, 0, 1) * (f - n) + n, 1)``,
valid, colours clamped to [0, 1], texture coordinates as current (no
texture matrix), distance 0 (or the fog coordinate).

The state lives on ``ctx.ff.rasterpos`` (:func:`raster_state`).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import enums as E
from . import queries
from .entry import entry
from .errors import invalid_operation

F32 = np.float32

__all__: list = []

_MAX_COORDS = 8


@dataclass
class RasterState:
    """``ctx->Current.RasterPos`` and friends with their initial values (``_mesa_init_current``)."""

    pos: np.ndarray = field(default_factory=lambda: np.array([0, 0, 0, 1], F32))
    valid: bool = True
    color: np.ndarray = field(default_factory=lambda: np.array([1, 1, 1, 1], F32))
    secondary: np.ndarray = field(default_factory=lambda: np.array([0, 0, 0, 1], F32))
    texcoords: np.ndarray = field(default_factory=lambda: np.tile(np.array([0, 0, 0, 1], F32), (_MAX_COORDS, 1)))
    distance: float = 0.0


def raster_state(ctx) -> RasterState:
    """The context's :class:`RasterState` (created on first use)."""
    rs = getattr(ctx.ff, "rasterpos", None)
    if rs is None:
        rs = RasterState()
        ctx.ff.rasterpos = rs
    return rs


def _transform_point(m, p) -> np.ndarray:
    """``TRANSFORM_POINT`` (m_xform.h): row i = ``((m[i]*p0 + m[4+i]*p1) + m[8+i]*p2) + m[12+i]*p3`` in float."""
    m = np.asarray(m, F32).reshape(-1)
    p = np.asarray(p, F32)
    out = np.empty(4, F32)
    with np.errstate(all="ignore"):
        for i in range(4):
            s = F32(m[i] * p[0])
            for k in (1, 2, 3):
                s = F32(s + F32(m[4 * k + i] * p[k]))
            out[i] = s
    return out


def _dot4(a, b) -> F32:
    with np.errstate(all="ignore"):
        s = F32(F32(a[0]) * F32(b[0]))
        for k in (1, 2, 3):
            s = F32(s + F32(F32(a[k]) * F32(b[k])))
    return s


def _secondary(ctx) -> np.ndarray:
    from ..pipeline.fragstate import fragment_state

    return np.asarray(fragment_state(ctx).secondary, F32)


def _fog_coord_distance(ctx):
    """The current fog coordinate when GL_FOG_COORD_SRC is GL_FOG_COORD, else None."""
    from ..pipeline.fragstate import fragment_state

    fog = fragment_state(ctx).fog
    if fog.coord_src == E.GL_FOG_COORDINATE:
        return float(F32(fog.coord))
    return None


def _texgen(ctx, unit: int, obj, eye, tc) -> np.ndarray:
    """``compute_texgen`` for the linear modes (the normal-based ones: NotImplementedError)."""
    from ..pipeline.texgen import texgen_units

    st = texgen_units(ctx)[unit]
    tc = np.array(tc, F32)
    for k in range(4):
        if not st.enabled & (1 << k):
            continue
        mode = st.modes[k]
        if mode == E.GL_OBJECT_LINEAR:
            tc[k] = _dot4(obj, st.object_planes[k])
        elif mode == E.GL_EYE_LINEAR:
            tc[k] = _dot4(eye, st.eye_planes[k])
        else:
            raise NotImplementedError(
                "glRasterPos with GL_SPHERE_MAP / GL_REFLECTION_MAP / GL_NORMAL_MAP texgen (rastpos.c "
                "compute_texgen) is not modelled")
    return tc


def _c3(op, a, b) -> np.ndarray:
    with np.errstate(all="ignore"):
        return np.array([F32(op(F32(a[k]), F32(b[k]))) for k in range(3)], F32)


def _dot3(a, b) -> F32:
    with np.errstate(all="ignore"):
        return F32(F32(F32(F32(a[0]) * F32(b[0])) + F32(F32(a[1]) * F32(b[1]))) + F32(F32(a[2]) * F32(b[2])))


def _transform_normal(n, m) -> np.ndarray:
    """``TRANSFORM_NORMAL(to, n, m)``: ``to[i] = (n0*m[4i] + n1*m[4i+1]) + n2*m[4i+2]``."""
    m = np.asarray(m, F32).reshape(-1)
    return np.array([F32(F32(F32(n[0] * m[4 * i]) + F32(n[1] * m[4 * i + 1])) + F32(n[2] * m[4 * i + 2]))
                     for i in range(3)], F32)


def _acc_scale(dst, s, v) -> np.ndarray:
    """``ACC_SCALE_SCALAR_3V(dst, s, v)``: ``dst += s * v``."""
    with np.errstate(all="ignore"):
        return np.array([F32(dst[k] + F32(F32(s) * F32(v[k]))) for k in range(3)], F32)


def _powf(x, y) -> F32:
    """glibc's ``powf`` (numpy's float32 power differs from it in ~20% of cases: measured)."""
    global _LIBM_POWF
    if _LIBM_POWF is None:
        import ctypes
        import ctypes.util

        libm = ctypes.CDLL(ctypes.util.find_library("m") or "libm.so.6")
        libm.powf.restype = ctypes.c_float
        libm.powf.argtypes = [ctypes.c_float, ctypes.c_float]
        _LIBM_POWF = libm.powf
    return F32(_LIBM_POWF(float(x), float(y)))


_LIBM_POWF = None


def _shade_rastpos(ctx, obj, norm):
    """``shade_rastpos`` (rastpos.c): Mesa's own C lighting of the raster position, front face only.

    Not the fixed-function vertex program: the light positions and directions of
    ``compute_light_positions`` (object space unless ``_NeedEyeCoords``), the
    *object* position as the vertex even in eye space, libm ``powf``, C float
    arithmetic left to right. Returns (colour, secondary colour), clamped.
    """
    from ..pipeline.lighting import _normalize3_c as normalize, need_eye_coords
    from ..pipeline.matrices import DIRTY
    from .light_calls import (FRONT_AMBIENT, FRONT_DIFFUSE, FRONT_EMISSION, FRONT_SHININESS, FRONT_SPECULAR,
                              light_state, sync_color_material)

    sync_color_material(ctx)
    st = light_state(ctx)
    mat = st.material
    mv = ctx.ff.matrices.modelview.top
    if mv.flags & DIRTY:
        mv.analyse()
    need = need_eye_coords(ctx)
    eye_z = np.array([0, 0, 1], F32)
    eye_z_dir = eye_z if need else _transform_normal(eye_z, mv.m)
    add = lambda a, b: a + b  # noqa: E731
    mul = lambda a, b: a * b  # noqa: E731
    # _mesa_update_material: _BaseColor = emission + material ambient * model ambient
    base = _c3(add, mat[FRONT_EMISSION], _c3(mul, mat[FRONT_AMBIENT], st.model_ambient))
    diffuse_color = np.array([*base, min(max(F32(mat[FRONT_DIFFUSE][3]), F32(0)), F32(1))], F32)
    specular_color = np.array([0, 0, 0, 1], F32)
    vertex = np.asarray(obj, F32)
    shine = F32(mat[FRONT_SHININESS][0])
    with np.errstate(all="ignore"):
        for i, light in enumerate(st.lights):
            if E.GL_LIGHT0 + i not in ctx.ff.enables:
                continue
            mat_amb = _c3(mul, light.ambient, mat[FRONT_AMBIENT])
            mat_dif = _c3(mul, light.diffuse, mat[FRONT_DIFFUSE])
            mat_spe = _c3(mul, light.specular, mat[FRONT_SPECULAR])
            # compute_light_positions
            pos = np.array(light.position, F32) if need else _transform_point(mv.inv, light.position)
            positional = light.position[3] != 0
            spot = light.spot_cutoff != F32(180)
            nsd = None
            if spot:
                if need:
                    nsd = normalize(light.spot_direction)
                else:
                    nsd = _transform_normal(normalize(light.spot_direction), mv.m)
                nsd = normalize(nsd)
            attenuation = F32(1)
            if not positional:
                vp = normalize(pos[:3])
                h_inf = normalize(_c3(add, vp, eye_z_dir)) if not st.local_viewer else None
                if spot:
                    pv_dot_dir = F32(-_dot3(vp, nsd))
                    attenuation = (_powf(pv_dot_dir, light.spot_exponent)
                                   if pv_dot_dir > F32(light.cos_cutoff) else F32(0))
            else:
                w_inv = F32(F32(1) / pos[3])
                pos = np.array([F32(pos[0] * w_inv), F32(pos[1] * w_inv), F32(pos[2] * w_inv), pos[3]], F32)
                vp = _c3(lambda a, b: a - b, pos, vertex)
                d = F32(np.sqrt(F32(F32(F32(vp[0] * vp[0]) + F32(vp[1] * vp[1])) + F32(vp[2] * vp[2]))))
                if d > F32(1e-6):
                    invd = F32(F32(1) / d)
                    vp = (vp * invd).astype(F32)
                c, lin, q = (F32(v) for v in light.attenuation)
                attenuation = F32(F32(1) / F32(c + F32(d * F32(lin + F32(d * q)))))
                if spot:
                    pv_dot_dir = F32(-_dot3(vp, nsd))
                    if pv_dot_dir < F32(light.cos_cutoff):
                        continue
                    attenuation = F32(attenuation * _powf(pv_dot_dir, light.spot_exponent))
            if attenuation < F32(1e-3):
                continue
            n_dot_vp = _dot3(norm, vp)
            if n_dot_vp < F32(0):
                diffuse_color[:3] = _acc_scale(diffuse_color, attenuation, mat_amb)
                continue
            diffuse_contrib = _acc_scale(mat_amb, n_dot_vp, mat_dif)
            specular_contrib = np.zeros(3, F32)
            if st.local_viewer:
                v = normalize(vertex[:3])
                h = normalize(_c3(lambda a, b: a - b, vp, v))
            elif positional:
                h = normalize(_c3(add, vp, eye_z_dir))
            else:
                h = h_inf
            n_dot_h = _dot3(norm, h)
            if n_dot_h > F32(0):
                spec_coef = _powf(n_dot_h, shine)
                if spec_coef > F32(1.0e-10):
                    if st.color_control == E.GL_SEPARATE_SPECULAR_COLOR:
                        specular_contrib = _acc_scale(specular_contrib, spec_coef, mat_spe)
                    else:
                        diffuse_contrib = _acc_scale(diffuse_contrib, spec_coef, mat_spe)
            diffuse_color[:3] = _acc_scale(diffuse_color, attenuation, diffuse_contrib)
            specular_color[:3] = _acc_scale(specular_color, attenuation, specular_contrib)
    return (np.clip(diffuse_color, F32(0), F32(1)).astype(F32), np.clip(specular_color, F32(0), F32(1)).astype(F32))


def _depth_clamp(ctx) -> bool:
    return E.GL_DEPTH_CLAMP in ctx.ff.enables


def _track_current(ctx) -> None:
    """Bring pixelrect's replay of Mesa's vbo flush flags up to this call (it reads the call log, which a
    display list swaps out while it runs: a raster position outside a list anchors it to the real one)."""
    from ..pipeline.vbo_shadow import track_current

    track_current(ctx)


def set_raster_pos(ctx, obj) -> None:
    """``_mesa_RasterPos`` for the object position ``obj`` (4 floats)."""
    from ..pipeline.geomstate import user_clip_planes
    from ..pipeline.transform import viewport_xform

    rs = raster_state(ctx)
    _track_current(ctx)
    obj = np.asarray(obj, F32)
    mats = ctx.ff.matrices
    eye = _transform_point(mats.modelview.top.m, obj)
    clip = _transform_point(mats.projection.top.m, eye)
    x, y, z, w = (F32(v) for v in clip)
    clamp = _depth_clamp(ctx)
    # a NaN compares false everywhere: such a position stays valid, as in C
    if (not clamp and (z < -w or z > w)) or x > w or x < -w or y > w or y < -w:
        rs.valid = False
        return
    for _i, plane in user_clip_planes(ctx):
        if _dot4(clip, plane) < F32(0):
            rs.valid = False
            return
    # texture coordinates first (the only step that may raise NotImplementedError): nothing changes before
    tcs = np.array(ctx.ff.texcoord, F32)
    out_tc = np.empty((_MAX_COORDS, 4), F32)
    for u in range(_MAX_COORDS):
        tc = tcs[u]
        from ..pipeline.texgen import texgen_units

        if texgen_units(ctx)[u].enabled:
            tc = _texgen(ctx, u, obj, eye, tc)
        stack = mats.texture_if_any(u) if hasattr(mats, "texture_if_any") else None
        out_tc[u] = tc if stack is None else _transform_point(stack.top.m, tc)
    with np.errstate(all="ignore"):
        d = F32(1) if w == 0 else F32(F32(1) / w)
        ndc = (clip[:3] * d).astype(F32)
        scale, translate = viewport_xform(ctx.ff.viewport, ctx.ff.depth_range)
        win = ((ndc * scale).astype(F32) + translate).astype(F32)
    pos = np.array([win[0], win[1], win[2], w], F32)
    if clamp:
        n, f = (F32(v) for v in ctx.ff.depth_range)
        pos[3] = min(max(pos[3], n), f)
    fc = _fog_coord_distance(ctx)
    if fc is None:
        with np.errstate(all="ignore"):
            e = eye
            fc = float(np.sqrt(F32(F32(F32(e[0] * e[0]) + F32(e[1] * e[1])) + F32(e[2] * e[2]))))
    if E.GL_LIGHTING in ctx.ff.enables:
        from ..pipeline.lighting import need_eye_coords
        from ..pipeline.matrices import DIRTY
        from ..pipeline.normals import current_normal

        norm = np.asarray(current_normal(ctx), F32)
        if need_eye_coords(ctx):  # TRANSFORM_NORMAL(eyenorm, objnorm, inverse modelview)
            mv = mats.modelview.top
            if mv.flags & DIRTY:
                mv.analyse()
            norm = _transform_normal(norm, mv.inv)
        color, secondary = _shade_rastpos(ctx, obj, norm)
    else:
        color, secondary = np.array(ctx.ff.color, F32), _secondary(ctx).copy()
    rs.pos = pos
    rs.distance = fc
    rs.color = color
    rs.secondary = secondary
    rs.texcoords = out_tc
    rs.valid = True


def set_window_pos(ctx, x, y, z) -> None:
    """``window_pos3f``."""
    rs = raster_state(ctx)
    _track_current(ctx)
    n, f = (F32(v) for v in ctx.ff.depth_range)
    x, y, z = F32(x), F32(y), F32(z)
    with np.errstate(all="ignore"):
        zc = F32(min(max(z, F32(0)), F32(1))) if not np.isnan(z) else z
        z2 = F32(F32(zc * F32(f - n)) + n)
    rs.pos = np.array([x, y, z2, 1], F32)
    rs.valid = True
    fc = _fog_coord_distance(ctx)
    rs.distance = 0.0 if fc is None else fc
    rs.color = np.clip(np.asarray(ctx.ff.color, F32), F32(0), F32(1)).astype(F32)
    rs.secondary = np.clip(_secondary(ctx), F32(0), F32(1)).astype(F32)
    rs.texcoords = np.array(ctx.ff.texcoord, F32)


# --------------------------------------------------------------------------
# entry points: every type and vector form

def _scalar(v, kind):
    # (GLfloat) of the given type: doubles round to float, integers convert (large ones round)
    if kind in "si":
        return F32(int(v))
    return F32(v)


def _vec(v, n, kind):
    a = np.asarray(v).reshape(-1)
    if a.size < n:
        raise ValueError(f"expected {n} values, got {a.size}")
    return [_scalar(a[i], kind) for i in range(n)]


def _make_rasterpos(n: int, kind: str, vector: bool):
    name = f"glRasterPos{n}{kind}{'v' if vector else ''}"

    def pad(vals):
        return list(vals) + [F32(0), F32(1)][len(vals) - 2:] if len(vals) < 4 else list(vals)

    if vector:
        def impl(ctx, v):
            set_raster_pos(ctx, pad(_vec(v, n, kind)))
    else:
        def impl(ctx, *args):
            if len(args) != n:
                raise TypeError(f"{name} takes {n} arguments ({len(args)} given)")
            set_raster_pos(ctx, pad([_scalar(a, kind) for a in args]))
    impl.__name__ = impl.__qualname__ = name
    impl.__doc__ = f"``{name}``: set the current raster position (``_mesa_RasterPos``)."
    return entry()(impl)


def _make_windowpos(n: int, kind: str, vector: bool):
    name = f"glWindowPos{n}{kind}{'v' if vector else ''}"

    if vector:
        def impl(ctx, v):
            vals = _vec(v, n, kind)
            set_window_pos(ctx, vals[0], vals[1], vals[2] if n == 3 else F32(0))
    else:
        def impl(ctx, *args):
            if len(args) != n:
                raise TypeError(f"{name} takes {n} arguments ({len(args)} given)")
            vals = [_scalar(a, kind) for a in args]
            set_window_pos(ctx, vals[0], vals[1], vals[2] if n == 3 else F32(0))
    impl.__name__ = impl.__qualname__ = name
    impl.__doc__ = f"``{name}``: set the raster position in window coordinates (``window_pos3f``)."
    return entry()(impl)


for _n in (2, 3, 4):
    for _k in "sifd":
        for _v in (False, True):
            _f = _make_rasterpos(_n, _k, _v)
            globals()[_f.gl_name] = _f
            __all__.append(_f.gl_name)
for _n in (2, 3):
    for _k in "sifd":
        for _v in (False, True):
            _f = _make_windowpos(_n, _k, _v)
            globals()[_f.gl_name] = _f
            __all__.append(_f.gl_name)
del _n, _k, _v, _f


# --------------------------------------------------------------------------
# queries (get_hash_params.py)

def _raster_tc(ctx):
    # extra_valid_texture_unit: the active unit must be a texture coordinate unit
    if ctx.active_unit >= _MAX_COORDS:
        raise invalid_operation("glGet(GL_CURRENT_RASTER_TEXTURE_COORDS: active unit >= MAX_TEXTURE_COORDS)")
    return [float(v) for v in raster_state(ctx).texcoords[ctx.active_unit]]


queries.register(E.GL_CURRENT_RASTER_POSITION, lambda ctx: [float(v) for v in raster_state(ctx).pos])
queries.register(E.GL_CURRENT_RASTER_POSITION_VALID, lambda ctx: [int(raster_state(ctx).valid)])
queries.register(E.GL_CURRENT_RASTER_COLOR, lambda ctx: [float(v) for v in raster_state(ctx).color],
                 normalized=True)
queries.register(E.GL_CURRENT_RASTER_SECONDARY_COLOR, lambda ctx: [float(v) for v in raster_state(ctx).secondary],
                 normalized=True)
queries.register(E.GL_CURRENT_RASTER_TEXTURE_COORDS, _raster_tc)
queries.register(E.GL_CURRENT_RASTER_DISTANCE, lambda ctx: [float(raster_state(ctx).distance)])
queries.register(E.GL_CURRENT_RASTER_INDEX, lambda ctx: [1])
