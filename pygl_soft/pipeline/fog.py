"""Fixed-function fog, as Mesa's generated vertex and fragment programs compute it.

* The fog coordinate is a per-vertex output (``build_fog``,
  ``main/ffvertex_prog.c``), interpolated like any varying:
  GL_FOG_COORD source: ``|fc|``; GL_FRAGMENT_DEPTH with
  GL_EYE_PLANE_ABSOLUTE_NV (the default): ``|Ze|``, GL_EYE_PLANE: ``Ze``,
  with ``Ze`` the DP4 of the vertex and modelview row 2 (summed from the
  last term: ``((w*m3 + z*m2) + y*m1) + x*m0``); GL_EYE_RADIAL_NV:
  ``sqrtf(dp3(e, e))`` of the eye position (the MUL + 3 MAD chain),
  summed ``(z*z + y*y) + x*x``.
* Parameters (``STATE_FOG_PARAMS_OPTIMIZED``, ``program/prog_statevars.c``):
  ``p0 = -1/(end - start)`` in float (1.0 when end == start),
  ``p1 = end * -p0``, ``p2 = (float)(density * log2(e))``,
  ``p3 = (float)(density / sqrt(ln 2))``.
* The factor per fragment (``emit_fog_instructions``,
  ``main/ff_fragment_shader.cpp``): LINEAR ``sat(fc*p0 + p1)``, EXP
  ``sat(exp2(-(fc*p2)))``, EXP2 ``t = fc*p3``, ``sat(exp2(-(t*t)))``, with
  gallivm's exp2 (:func:`exp2_gallivm`); then rgb
  ``fogcolor*(1 - f) + colour*f``, alpha unchanged. No fused
  multiply-adds except inside exp2's polynomial.
* glHint(GL_FOG_HINT) changes nothing (Mesa stores it only).
"""
from __future__ import annotations

import math

import numpy as np

F32 = np.float32
F64 = np.float64

__all__ = ["fog_params", "vertex_fog", "fog_factor", "apply_fog", "exp2_gallivm"]

GL_LINEAR, GL_EXP, GL_EXP2 = 0x2601, 0x0800, 0x0801
GL_FOG_COORD, GL_FRAGMENT_DEPTH = 0x8451, 0x8452
GL_EYE_RADIAL_NV, GL_EYE_PLANE, GL_EYE_PLANE_ABSOLUTE_NV = 0x855B, 0x2502, 0x855C

#: lp_build_exp2_polynomial (EXP_POLY_DEGREE 5), as float32 constants
_EXP2_POLY = tuple(F32(c) for c in (1.0, 0.693153073200168932794, 0.240153617044375388211,
                                     0.0558263180532956664775, 0.00898934009049466391101,
                                     0.00187757667519147912699))


def _fma(a, b, c):
    """float32 fused multiply-add (the float32 product is exact in float64)."""
    return (np.asarray(a, F64) * np.asarray(b, F64) + np.asarray(c, F64)).astype(F32)


def exp2_gallivm(x: np.ndarray) -> np.ndarray:
    """``lp_build_exp2``: clamp to [-126.99999, 128], split at floor, a degree-5 polynomial, times 2^i.

    The polynomial is ``lp_build_polynomial``'s: even and odd terms in x^2
    by fused multiply-adds (``llvm.fmuladd``), then ``odd*x + even`` fused.
    """
    x = np.asarray(x, F32)
    with np.errstate(all="ignore"):
        nan = np.isnan(x)
        x = np.minimum(np.maximum(x, F32(-126.99999)), F32(128.0)).astype(F32)
        ip = np.floor(x).astype(F32)
        fp = (x - ip).astype(F32)
        x2 = (fp * fp).astype(F32)
        c = _EXP2_POLY
        even = _fma(x2, _fma(x2, c[4], c[2]), c[0])
        odd = _fma(x2, _fma(x2, c[5], c[3]), c[1])
        poly = _fma(odd, fp, even)
        e = ((ip.astype(np.int32) + 127) << 23).astype(np.int32).view(F32)
        out = (e * poly).astype(F32)
        out[nan] = np.nan
    return out


def fog_params(fog) -> tuple:
    """(p0, p1, p2, p3) float32 of ``STATE_FOG_PARAMS_OPTIMIZED``."""
    start, end, density = F32(fog.start), F32(fog.end), float(F32(fog.density))
    with np.errstate(all="ignore"):
        p0 = F32(1.0) if end == start else F32(F32(-1.0) / F32(end - start))
        p1 = F32(end * -p0)
    p2 = F32(density * (1.0 / math.log(2.0)))
    p3 = F32(density * 1.201122408786449815)
    return p0, p1, p2, p3


def _dp4_rev(p, row):
    t = [(p[:, i] * row[i]).astype(F32) for i in range(4)]
    return (((t[3] + t[2]).astype(F32) + t[1]).astype(F32) + t[0]).astype(F32)


def vertex_fog(fog, positions: np.ndarray, modelview: np.ndarray, fog_coords: np.ndarray) -> np.ndarray:
    """(N,) float32 per-vertex fog coordinates (``build_fog``).

    ``modelview`` is the 4x4 column-major float32 matrix as stored
    (``m[col*4 + row]`` flattened, i.e. ``modelview.reshape(4, 4)[col, row]``);
    ``fog_coords`` the glFogCoord value of each vertex.
    """
    from .transform import transform_points

    p = np.asarray(positions, F32)
    m = np.asarray(modelview, F32).reshape(4, 4)
    with np.errstate(all="ignore"):
        if fog.coord_src == GL_FOG_COORD:
            return np.abs(np.asarray(fog_coords, F32))
        if fog.distance_mode == GL_EYE_RADIAL_NV:
            e = transform_points(m, p)
            d = ((e[:, 2] * e[:, 2]).astype(F32) + (e[:, 1] * e[:, 1]).astype(F32)).astype(F32)
            d = (d + (e[:, 0] * e[:, 0]).astype(F32)).astype(F32)
            return np.sqrt(d).astype(F32)
        ze = _dp4_rev(p, m[:, 2])
        return ze if fog.distance_mode == GL_EYE_PLANE else np.abs(ze)


def fog_factor(fog, fc: np.ndarray) -> np.ndarray:
    """(N,) float32 fog factor f of fragments with fog coordinate ``fc``."""
    p0, p1, p2, p3 = fog_params(fog)
    fc = np.asarray(fc, F32)
    with np.errstate(all="ignore"):
        if fog.mode == GL_LINEAR:
            f = ((fc * p0).astype(F32) + p1).astype(F32)
        elif fog.mode == GL_EXP:
            f = exp2_gallivm(-(fc * p2).astype(F32))
        else:
            t = (fc * p3).astype(F32)
            f = exp2_gallivm(-(t * t).astype(F32))
        return np.clip(f, F32(0), F32(1)).astype(F32)


def apply_fog(fog, color: np.ndarray, fc: np.ndarray) -> np.ndarray:
    """Colour after fog: rgb ``fogcolor*(1 - f) + colour*f``, alpha unchanged."""
    f = fog_factor(fog, fc)[:, None]
    color = np.asarray(color, F32)
    out = color.copy()
    fcol = np.asarray(fog.color[:3], F32)
    with np.errstate(all="ignore"):
        out[:, :3] = ((fcol * (F32(1) - f).astype(F32)).astype(F32) + (color[:, :3] * f).astype(F32)).astype(F32)
    return out
