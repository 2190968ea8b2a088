"""Fixed-function lighting as Mesa 22.3's fixed-function vertex program computes it on llvmpipe.

``main/ffvertex_prog.c`` ``build_lighting`` emits the program; the
constants come from ``program/prog_statevars.c`` (``STATE_LIGHTPROD``,
``STATE_LIGHTMODEL_SCENECOLOR``, ``STATE_LIGHT_POSITION_NORMALIZED``,
``STATE_LIGHT_HALF_VECTOR``, ``STATE_LIGHT_SPOT_DIR_NORMALIZED``) and
``main/light.c`` (``compute_light_positions``, ``_mesa_update_lighting``);
``prog_to_nir`` lowers LIT, and llvmpipe runs it (``lower_ffma32``: every MAD
is a rounded product then a rounded sum; POW is ``lp_build_pow``).

Per vertex, float32, every operation rounded:

* the space: eye coordinates when ``_NeedEyeCoords`` (a positional or spot
  light, local viewer, separate specular, a modelview that is not length
  preserving, eye-needing texgen, point attenuation), else object
  coordinates (light directions through the inverse modelview, the normal
  untransformed; :func:`need_eye_coords`);
* ``col0 = (lm_ambient*mat_ambient + mat_emission, mat_diffuse.a)``,
  ``col1 = (0, 0, 0, 1)`` (separate specular) or col0 itself;
* per enabled light in order: ``VP`` (normalized position, or ``P - V``
  times ``RSQ(DP3)``), the attenuation (spot: ``SLT(cos_cutoff, DP3(-VP,
  dir)) * POW(|DP3|, exponent)``; distance: ``RCP(DP3(att, (r*(1/r), 1/r,
  (1/r)*(1/r))))`` with ``r = RSQ(d^2)``), the half vector (local viewer
  ``normalize(VP - normalize(V))``, directional ``STATE_LIGHT_HALF_VECTOR``,
  else ``normalize(VP + (0, 0, 1))``), ``LIT`` of ``(n.VP, n.H, -, shininess)``
  (or the degenerate ``max(0, n.VP)``, ``SLT(0, n.VP)`` when every active
  shininess is 0), then ``col0 += att*ambient`` (or ``+= ambient``), ``col0
  = y*diffuse + col0``, ``col1 = z*specular + col1``, products ``light * material``;
* the back colours (two-sided lighting) from the negated dot products and
  the back material.

DP3 sums reversed, ``(z + y) + x`` (:func:`.normals.dp3`); RSQ is ``1/sqrt``.
NIR rewrites the distance vector: ``RCP(RSQ(d2))`` becomes ``sqrt(d2)`` and its
square ``|d2|`` (``~frcp(frsq(a))``, ``~fsqrt(a)*fsqrt(a)``). POW is
``exp2(log2(x) * y)`` with gallivm's polynomials (log2 of degree 4, exp2 of
degree 5, fused multiply-adds), 0 for x == 0. Lit colours are clamped at the
vertex (a NaN becomes 1: :func:`clamp_lit`).

Two-sided lighting: llvmpipe's triangle setup picks BFC0/BFC1 for a
back-facing triangle (``lp_twoside``, the fixed-point area's facing, as culling
reads it: :func:`.draw._twoside_direct`); when the draw module's pipeline runs
for unfilled polygons, smooth or stippled primitives, its twoside stage does it
(``det * sign < 0``, :mod:`.polymode`). Points and lines take the front colours.

glRasterPos does not use the vertex program: :func:`rastpos_lighting` is
``rastpos.c``'s ``shade_rastpos``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..core import enums as E
from .fog import _fma, exp2_gallivm
from .normals import dp3, rsq
from .transform import transform_points

F32 = np.float32

__all__ = ["Lit", "light_vertices", "need_eye_coords", "pow_gallivm", "log2_gallivm", "lit_enabled", "clamp_lit",
           "rastpos_lighting"]

#: lp_build_log2_polynomial (LOG_POLY_DEGREE is 4 in lp_bld_arit.c: five coefficients), as float32
#: constants (measured: 2048 of 2048 POW results bit-exact with these, 85% with the degree-5 table)
_LOG2_POLY = tuple(F32(c) for c in (2.88539009343309178325, 0.961791550404184197881, 0.577440339438736392009,
                                     0.403343858251329912514, 0.406718052498846252698))
#: MAT_ATTRIB_* (core/light_calls.py)
_AMB, _DIF, _SPE, _EMI, _SHI = 0, 2, 4, 6, 8
_LENGTH_PRESERVING = 0x4 | 0x2  # MAT_FLAG_TRANSLATION | MAT_FLAG_ROTATION
_GEOMETRY = 0xFF


@dataclass
class Lit:
    """Lit vertex colours (unclamped float32): COL0, BFC0, COL1, BFC1 of the vertex program."""

    front: np.ndarray
    back: np.ndarray | None = None
    front_secondary: np.ndarray | None = None
    back_secondary: np.ndarray | None = None


def lit_enabled(ctx) -> bool:
    """Whether a draw lights its vertices (GL_LIGHTING)."""
    return E.GL_LIGHTING in ctx.ff.enables


def _polynomial(x: np.ndarray, coeffs) -> np.ndarray:
    """``lp_build_polynomial``: even and odd terms in x^2 by fused multiply-adds, then ``odd*x + even``."""
    x2 = (x * x).astype(F32)
    even = odd = None
    for i in range(len(coeffs) - 1, -1, -1):
        if i % 2 == 0:
            even = coeffs[i] if even is None else _fma(x2, even, coeffs[i])
        else:
            odd = coeffs[i] if odd is None else _fma(x2, odd, coeffs[i])
    return _fma(odd, x, even)


def log2_gallivm(x: np.ndarray) -> np.ndarray:
    """``lp_build_log2_safe``: exponent + ``y * P(y^2)``, ``y = (m - 1)/(m + 1)``.

    Edge cases: 0 -> -inf, inf -> inf, x < 0 -> NaN (a NaN goes through the arithmetic).
    """
    x = np.asarray(x, F32)
    with np.errstate(all="ignore"):
        i = x.view(np.uint32)
        logexp = (((i & 0x7F800000) >> 23).astype(np.int32) - 127).astype(F32)
        mant = ((i & 0x007FFFFF) | 0x3F800000).astype(np.uint32).view(F32)
        y = ((mant - F32(1)).astype(F32) / (mant + F32(1)).astype(F32)).astype(F32)
        z = (y * y).astype(F32)
        pz = _polynomial(z, _LOG2_POLY)
        res = _fma(y, pz, logexp)
        res = np.where(x >= F32(np.inf), F32(np.inf), res)
        res = np.where(x == 0, F32(-np.inf), res)
        res = np.where(x < 0, F32(np.nan), res)
    return res.astype(F32)


def pow_gallivm(x: np.ndarray, y) -> np.ndarray:
    """``lp_build_pow``: ``x == 0 ? 0 : exp2(log2_safe(x) * y)`` (gallivm's approximations)."""
    x = np.asarray(x, F32)
    with np.errstate(all="ignore"):
        r = exp2_gallivm((log2_gallivm(x) * np.asarray(y, F32)).astype(F32))
    return np.where(x == 0, F32(0), r).astype(F32)


def _normalize3_c(v) -> np.ndarray:
    """``NORMALIZE_3FV`` in C float: ``len = x*x + y*y + z*z``; if nonzero ``v *= 1.0f/sqrtf(len)``."""
    v = np.array(v, F32)
    with np.errstate(all="ignore"):
        n = F32(F32(F32(v[0] * v[0]) + F32(v[1] * v[1])) + F32(v[2] * v[2]))
        if n:
            s = F32(F32(1) / np.sqrt(n))
            v[:3] = (v[:3] * s).astype(F32)
    return v


def _transform_point_c(m, p) -> np.ndarray:
    """``TRANSFORM_POINT(q, m, p)`` in C float, left to right."""
    m = np.asarray(m, F32)
    p = np.asarray(p, F32)
    q = np.zeros(4, F32)
    with np.errstate(all="ignore"):
        for r in range(4):
            q[r] = F32(F32(F32(F32(m[r] * p[0]) + F32(m[4 + r] * p[1])) + F32(m[8 + r] * p[2])) + F32(m[12 + r] * p[3]))
    return q


def need_eye_coords(ctx) -> bool:
    """``ctx->_NeedEyeCoords`` with lighting on (light.c ``_mesa_update_lighting``, ``_mesa_update_tnl_spaces``)."""
    from ..core.light_calls import light_state

    st = light_state(ctx)
    en = ctx.ff.enables
    for i, L in enumerate(st.lights):
        if E.GL_LIGHT0 + i in en and (L.position[3] != 0 or L.spot_cutoff != 180):
            return True
    if st.local_viewer or st.color_control == E.GL_SEPARATE_SPECULAR_COLOR:
        return True
    if (_GEOMETRY & ~_LENGTH_PRESERVING & ctx.ff.matrices.modelview.top.flags) != 0:
        return True
    from .fragment import unit_texture
    from .texgen import texgen_units

    # TEXGEN_NEED_EYE_COORD: an enabled mode other than OBJECT_LINEAR, on a unit of _EnabledCoordUnits
    # (one with an enabled, complete texture: texstate.c update_texgen; measured: texgen on a unit
    # without a texture leaves the lighting in object space)
    for i, u in enumerate(texgen_units(ctx)):
        if u.enabled and any(u.enabled >> k & 1 and u.modes[k] != E.GL_OBJECT_LINEAR for k in range(4)):
            if unit_texture(ctx, i) is not None:
                return True
    from ..core.raster_calls import raster_state

    return bool(getattr(raster_state(ctx), "attenuated", False))


def _lit(dx, dy, dw):
    """prog_to_nir's LIT: (1, max(x, 0), x <= 0 ? 0 : pow(max(y, 0), clamp(w, -128, 128)), 1); returns (y, z)."""
    with np.errstate(all="ignore"):
        ly = np.fmax(dx, F32(0)).astype(F32)
        w = np.fmax(np.fmin(dw, F32(128)), F32(-128)).astype(F32)
        z = pow_gallivm(np.fmax(dy, F32(0)).astype(F32), w)
        z = np.where(np.greater_equal(F32(0), dx), F32(0), z).astype(F32)
    return ly, z


def light_vertices(ctx, positions: np.ndarray, normals: np.ndarray, colors: np.ndarray,
                   materials=None) -> Lit:
    """Lit colours of N vertices, exactly as Mesa's fixed-function vertex program on llvmpipe.

    Parameters
    ----------
    positions : (N, 4) object coordinates.
    normals : (N, 3) object normals.
    colors : (N, 4) the vertices' colours (the current colour when not given per vertex), unclamped;
        with GL_COLOR_MATERIAL they drive the chosen material components.
    materials : optional ``(mats, attribs)``: (N, 12, 4) per-vertex materials (glMaterial between
        glBegin and glEnd) and the set of MAT_ATTRIB indices given per vertex.

    Returns
    -------
    Lit
        ``front`` (N, 4); ``back`` with GL_LIGHT_MODEL_TWO_SIDE; ``*_secondary`` with
        GL_SEPARATE_SPECULAR_COLOR (their alpha is 1). Not clamped (GL_CLAMP_VERTEX_COLOR is the caller's).
    """
    from ..core.light_calls import light_state, sync_color_material
    from .normals import eye_normals

    sync_color_material(ctx)  # the material as Mesa's vbo left it at the draw's flush
    st = light_state(ctx)
    en = ctx.ff.enables
    n = positions.shape[0]
    positions = np.asarray(positions, F32)
    colors = np.asarray(colors, F32)
    mv = ctx.ff.matrices.modelview.top  # analysed by the state update (pipeline/validate.py)
    # the material per vertex: the stored one, per-vertex glMaterial values, then GL_COLOR_MATERIAL
    mats_given = frozenset()
    if materials is not None:
        mat, mats_given = np.array(materials[0], F32), frozenset(materials[1])
    else:
        mat = np.broadcast_to(st.material, (n, 12, 4)).copy()
    if E.GL_COLOR_MATERIAL in en:
        for a in range(8):
            if st.cm_bitmask >> a & 1:
                mat[:, a] = colors
    twoside = st.two_side
    separate = st.color_control == E.GL_SEPARATE_SPECULAR_COLOR
    # check_active_shininess: a shininess given per vertex, or a nonzero stored one (front, or back when
    # two-sided); the stored values are those before the draw's glMaterial calls reach the current state
    def active(a):
        return a in mats_given or st.material[a, 0] != 0

    shin_zero = not (active(_SHI) or (twoside and active(_SHI + 1)))
    eye = need_eye_coords(ctx)
    with np.errstate(all="ignore"):
        if eye:
            nrm = eye_normals(ctx, normals)
        else:
            nrm = np.asarray(normals, F32)[:, :3].astype(F32)
            if E.GL_NORMALIZE in en:
                nrm = (nrm * rsq(dp3(nrm, nrm))[:, None]).astype(F32)
        lights = [(i, L) for i, L in enumerate(st.lights) if E.GL_LIGHT0 + i in en]
        V = None
        if eye and (st.local_viewer or any(L.position[3] != 0 for _, L in lights)):
            V = transform_points(mv.m, positions)
        eye_hat = None
        if V is not None and st.local_viewer:
            eye_hat = (V[:, :3] * rsq(dp3(V, V))[:, None]).astype(F32)
        # EyeZDir: (0, 0, 1) in eye space; in object space TRANSFORM_NORMAL(eye_z, m) = (m2, m6, m10)
        m = np.asarray(mv.m, F32)
        eye_z = np.array([0, 0, 1], F32) if eye else np.array([m[2], m[6], m[10]], F32)

        def scene(side):
            lm = st.model_ambient
            out = np.empty((n, 4), F32)
            out[:, :3] = ((lm[:3] * mat[:, _AMB + side, :3]).astype(F32) + mat[:, _EMI + side, :3]).astype(F32)
            out[:, 3] = mat[:, _DIF + side, 3]
            return out

        col0 = scene(0)
        col1 = np.zeros((n, 4), F32) if separate else None
        if separate:
            col1[:, 3] = 1
        bfc0 = scene(1) if twoside else None
        bfc1 = None
        if twoside and separate:
            bfc1 = np.zeros((n, 4), F32)
            bfc1[:, 3] = 1
        shin_f = mat[:, _SHI, 0]
        shin_b = mat[:, _SHI + 1, 0]
        for i, L in lights:
            pos = L.position if eye else _transform_point_c(mv.inv, L.position)
            positional = L.position[3] != 0
            dist = None
            if not positional:
                vp3 = _normalize3_c(pos)[:3]
                VP = np.broadcast_to(vp3, (n, 3)).astype(F32)
            else:
                p = pos.copy()
                w_inv = F32(F32(1) / p[3])
                p[:3] = (p[:3] * w_inv).astype(F32)
                VP = (p[:3] - V[:, :3]).astype(F32)
                d2 = dp3(VP, VP)
                r = rsq(d2)
                VP = (VP * r[:, None]).astype(F32)
                dist = r
            att = None
            if L.spot_cutoff != 180:
                sd = _normalize3_c(_normalize3_c(L.spot_direction))  # eye space (spot lights force it)
                sp = dp3(-VP, sd)
                slt = (L.cos_cutoff < sp).astype(F32)
                sp = pow_gallivm(np.abs(sp).astype(F32), L.spot_exponent)
                att = (slt * sp).astype(F32)
            attenuated = bool(L.attenuation[0] != 1 or L.attenuation[1] != 0 or L.attenuation[2] != 0)
            if attenuated and dist is not None:
                # RCP dist.yz of RSQ(d2): NIR's ~frcp(frsq(a)) -> fsqrt(a), then ~fsqrt(a)*fsqrt(a) -> |a|
                inv = np.sqrt(d2).astype(F32)
                x = (dist * inv).astype(F32)
                z = np.abs(d2).astype(F32)
                c, lin, q = L.attenuation
                d = (((q * z).astype(F32) + (lin * inv).astype(F32)).astype(F32) + (c * x).astype(F32)).astype(F32)
                da = (F32(1) / d).astype(F32)
                att = da if att is None else (da * att).astype(F32)
            half = None
            if not shin_zero:
                if st.local_viewer:
                    half = (VP - eye_hat).astype(F32)
                    half = (half * rsq(dp3(half, half))[:, None]).astype(F32)
                elif not positional:
                    h = (vp3 + eye_z).astype(F32)  # STATE_LIGHT_HALF_VECTOR: normalize(normalize(P) + EyeZDir)
                    half = np.broadcast_to(_normalize3_c(h)[:3], (n, 3)).astype(F32)
                else:
                    half = (VP + np.array([0, 0, 1], F32)).astype(F32)
                    half = (half * rsq(dp3(half, half))[:, None]).astype(F32)
            nl = dp3(nrm, VP)
            nh = dp3(nrm, half) if half is not None else nl
            for side in ((0, 1) if twoside else (0,)):
                sgn = F32(1) if side == 0 else F32(-1)
                dx, dy = (nl * sgn).astype(F32), (nh * sgn).astype(F32)
                if shin_zero:
                    dw = dx
                else:
                    dw = shin_f if side == 0 else shin_b
                amb = (L.ambient[:3] * mat[:, _AMB + side, :3]).astype(F32)
                dif = (L.diffuse[:3] * mat[:, _DIF + side, :3]).astype(F32)
                spe = (L.specular[:3] * mat[:, _SPE + side, :3]).astype(F32)
                if att is not None or not shin_zero:
                    ly, lz = _lit(dx, dy, dw)
                else:  # emit_degenerate_lit: MAX(id, dots), SLT(0, dots)
                    ly = np.fmax(F32(0), dx).astype(F32)
                    lz = (F32(0) < dx).astype(F32)
                c0 = col0 if side == 0 else bfc0
                c1 = (col1 if side == 0 else bfc1) if separate else c0
                if att is not None:
                    ly, lz = (ly * att).astype(F32), (lz * att).astype(F32)
                    c0[:, :3] = ((att[:, None] * amb).astype(F32) + c0[:, :3]).astype(F32)
                else:
                    c0[:, :3] = (amb + c0[:, :3]).astype(F32)
                c0[:, :3] = ((ly[:, None] * dif).astype(F32) + c0[:, :3]).astype(F32)
                c1[:, :3] = ((lz[:, None] * spe).astype(F32) + c1[:, :3]).astype(F32)
    return Lit(col0, bfc0, col1, bfc1)


def clamp_lit(c: np.ndarray) -> np.ndarray:
    """GL_CLAMP_VERTEX_COLOR on a lit colour: [0, 1], a NaN component becoming 1 (measured, as unlit colours)."""
    return np.clip(np.nan_to_num(np.asarray(c, F32), nan=1.0), F32(0), F32(1)).astype(F32)


# ----------------------------------------------------------------------------------------------
# glRasterPos: Mesa's C lighting (main/rastpos.c shade_rastpos), not the vertex program

def _powf(x, y) -> np.float32:
    """glibc's ``powf`` (what rastpos.c calls)."""
    import ctypes

    from .matrices import _libm

    if _libm.powf.restype is not ctypes.c_float:
        _libm.powf.restype = ctypes.c_float
        _libm.powf.argtypes = [ctypes.c_float, ctypes.c_float]
    return F32(_libm.powf(float(x), float(y)))


def _dot3_c(a, b) -> np.float32:
    """``DOT3`` in C float: ``a0*b0 + a1*b1 + a2*b2``, left to right."""
    with np.errstate(all="ignore"):
        return F32(F32(F32(F32(a[0]) * F32(b[0])) + F32(F32(a[1]) * F32(b[1]))) + F32(F32(a[2]) * F32(b[2])))


def rastpos_lighting(ctx, vertex, normal):
    """The lit raster colour and secondary colour of glRasterPos (``shade_rastpos``, C float32).

    With fixed-function vertex processing st_RasterPos falls back to
    ``_mesa_RasterPos`` (st_cb_rasterpos.c), which lights on the CPU: glibc
    ``powf``, early outs (attenuation < 1e-3, a spot cone, n.VP < 0 adds the
    ambient only, a specular coefficient <= 1e-10 adds nothing), and it is
    handed the OBJECT position ``vertex`` even when lighting in eye space
    (Mesa passes ``vObj``). ``normal`` is the current normal, through
    ``TRANSFORM_NORMAL(n, inv)`` when ``_NeedEyeCoords`` (no GL_NORMALIZE).

    Returns
    -------
    (color, secondary) : two (4,) float32 arrays, clamped to [0, 1] by ``CLAMP`` (NaN stays).
    """
    from ..core.light_calls import light_state, sync_color_material

    sync_color_material(ctx)
    st = light_state(ctx)
    en = ctx.ff.enables
    mat = st.material
    mv = ctx.ff.matrices.modelview.top
    m, inv = np.asarray(mv.m, F32), np.asarray(mv.inv, F32)
    eye = need_eye_coords(ctx)
    vertex = np.asarray(vertex, F32)
    n = np.asarray(normal, F32)[:3]
    with np.errstate(all="ignore"):
        if eye:
            n = np.array([_dot3_c(n, inv[4 * i:4 * i + 3]) for i in range(3)], F32)  # TRANSFORM_NORMAL(n, inv)
        eye_z = np.array([0, 0, 1], F32) if eye else np.array([m[2], m[6], m[10]], F32)
        # _BaseColor = emission + ambient * model ambient (COPY_3V, ACC_SCALE_3V)
        diffuse = np.zeros(4, F32)
        diffuse[:3] = (mat[_EMI, :3] + (mat[_AMB, :3] * st.model_ambient[:3]).astype(F32)).astype(F32)
        a = mat[_DIF, 3]
        diffuse[3] = F32(0) if a < 0 else (F32(1) if a > 1 else a)
        specular = np.array([0, 0, 0, 1], F32)
        separate = st.color_control == E.GL_SEPARATE_SPECULAR_COLOR
        for i, L in enumerate(st.lights):
            if E.GL_LIGHT0 + i not in en:
                continue
            mat_amb = (L.ambient[:3] * mat[_AMB, :3]).astype(F32)
            mat_dif = (L.diffuse[:3] * mat[_DIF, :3]).astype(F32)
            mat_spe = (L.specular[:3] * mat[_SPE, :3]).astype(F32)
            pos = L.position.copy() if eye else _transform_point_c(inv, L.position)
            positional = L.position[3] != 0
            spot = L.spot_cutoff != 180
            if spot:
                if eye:
                    sd = _normalize3_c(L.spot_direction)
                else:
                    s0 = _normalize3_c(L.spot_direction)
                    sd = np.array([_dot3_c(s0, m[4 * r:4 * r + 3]) for r in range(3)], F32)  # TRANSFORM_NORMAL
                sd = _normalize3_c(sd)
            if not positional:
                vp = _normalize3_c(pos[:3])
                att = F32(1)
                if spot:
                    pv = F32(-_dot3_c(vp, sd))
                    att = _powf(pv, L.spot_exponent) if pv > L.cos_cutoff else F32(0)
            else:
                w_inv = F32(F32(1) / pos[3])
                p = (pos[:3] * w_inv).astype(F32)
                vp = (p - vertex[:3]).astype(F32)
                d = F32(np.sqrt(F32(F32(F32(vp[0] * vp[0]) + F32(vp[1] * vp[1])) + F32(vp[2] * vp[2]))))
                if d > F32(1e-6):
                    vp = (vp * F32(F32(1) / d)).astype(F32)
                c, lin, q = L.attenuation
                att = F32(F32(1) / F32(c + F32(d * F32(lin + F32(d * q)))))
                if spot:
                    pv = F32(-_dot3_c(vp, sd))
                    if pv < L.cos_cutoff:
                        continue
                    att = F32(att * _powf(pv, L.spot_exponent))
            if att < F32(1e-3):
                continue
            ndv = _dot3_c(n, vp)
            if ndv < 0:
                diffuse[:3] = (diffuse[:3] + (att * mat_amb).astype(F32)).astype(F32)
                continue
            dcon = (mat_amb + (ndv * mat_dif).astype(F32)).astype(F32)
            scon = np.zeros(3, F32)
            if st.local_viewer:
                v = _normalize3_c(vertex[:3])
                h = _normalize3_c((vp - v[:3]).astype(F32))
            elif positional:
                h = _normalize3_c((vp + eye_z).astype(F32))
            else:
                h = _normalize3_c((vp + eye_z).astype(F32))  # _h_inf_norm
            ndh = _dot3_c(n, h)
            if ndh > 0:
                coef = _powf(ndh, mat[_SHI, 0])
                if coef > F32(1e-10):
                    if separate:
                        scon = (scon + (coef * mat_spe).astype(F32)).astype(F32)
                    else:
                        dcon = (dcon + (coef * mat_spe).astype(F32)).astype(F32)
            diffuse[:3] = (diffuse[:3] + (att * dcon).astype(F32)).astype(F32)
            specular[:3] = (specular[:3] + (att * scon).astype(F32)).astype(F32)

    def clamp(v):  # CLAMP(x, 0, 1): NaN stays NaN
        return np.where(v < 0, F32(0), np.where(v > 1, F32(1), v)).astype(F32)

    return clamp(diffuse), clamp(specular)
