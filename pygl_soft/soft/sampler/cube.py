"""Cube maps as llvmpipe samples them: face selection, seamless filtering, cube derivatives.

Followed: ``lp_build_cube_lookup`` and ``lp_build_cube_new_coords``
(``gallivm/lp_bld_sample.c``) and the seamless branch of
``lp_build_sample_image_linear`` (``gallivm/lp_bld_sample_soa.c``), Mesa 22.3.

* :func:`cube_lookup` -- major axis, face and face coordinates of direction
  vectors. Two forms: without derivatives (``textureLod``, or ``texture``
  when no LOD is needed) ``s = fl(sc * ima) + 0.5`` with
  ``ima = |ma| == 0 ? 0 : fl(0.5 / |ma|)`` (so the direction (0, 0, 0) gives
  (0.5, 0.5) on +Z); with derivatives (``texture`` / ``textureGrad`` with a
  mip filter or different min and mag filters) ``ima = fl(1 / ma)``,
  ``s = fl(sc * |fl(0.5 * ima)|) + 0.5`` (the direction (0, 0, 0) gives NaN
  there) and the per-pixel face derivatives of :func:`cube_derivatives`.
* :func:`seamless_linear` -- GL_TEXTURE_CUBE_MAP_SEAMLESS under LINEAR: taps
  that leave the face are re-mapped to the neighbouring face; where a tap
  leaves the face on both axes (a corner texel, where three faces meet) the
  missing texel is dropped and its bilinear weight shared out in thirds to
  the other three (llvmpipe's ``ACCURATE_CUBE_CORNERS``). That corner branch
  is taken per SIMD vector of 8 fragments: every lane of a vector holding a
  corner lane is filtered as ``w00*t00 + w01*t01 + w10*t10 + w11*t11``
  (separate roundings) instead of the usual fused lerps. With a shadow
  compare the corner vectors sum the passing texels' weights instead.
* :func:`sample_cube_implicit` -- ``texture(samplerCube, dir[, bias])`` and
  ``textureGrad``: per-pixel derivatives (``ddx`` along the pixel's own quad
  row, ``ddy`` along its own column, ``lp_build_ddx`` / ``lp_build_ddy``),
  carried onto each pixel's face by :func:`cube_derivatives`, rho^2 per
  pixel, LOD per pixel with a mip filter (per quad from the top-left pixel
  without one, for ``texture()`` without bias).

Measured on llvmpipe (tests/test_sampler_cube.py; every figure there):

* seamless + a LINEAR min or mag filter never takes the 8-bit AoS path: an
  RGBA8 cube is filtered in float (texel ``v * fl(1/255)``, fused lerps),
  so even samples well inside a face differ from the non-seamless result;
  with both filters NEAREST the results equal the non-seamless ones;
* wrap modes and the border colour are ignored (seamless or not);
* the corner sum is not fused (a fused form matches 24%), and the corner
  branch is per 8-lane vector (per-lane logic matches ~51%);
* channels the format fixes (RGB565's alpha, R8's green/blue, A8's RGB)
  stay exact constants through the corner sum;
* the derivative algebra is not fused (a fused ``dc - q*c`` matches ~96%);
* face selection compares unordered (NaN makes a comparison true) and takes
  ``maxps`` for ``max(|x|, |y|)``; taps of an infinite face coordinate
  (INT32_MIN) wrap through int32 address arithmetic back into the level.

Faces are numbered +X, -X, +Y, -Y, +Z, -Z (0..5); a face image is indexed
``[row = t, column = s]``.
"""
from __future__ import annotations

import re

import numpy as np

from ..linearf import flush_denormals
from . import filterf
from .filter8 import cvt_i32
from .state import LINEAR, image_filter, mip_filter
from .shadow import DEPTH_KINDS as _DEPTH_KINDS
from .texels import fits_8unorm, rebase_index

F32 = np.float32
_SIGN = np.uint32(0x80000000)
_HALF = F32(0.5)
_THIRD = F32(1.0 / 3.0)

__all__ = ["cube_lookup", "cube_faces", "cube_derivatives", "quad_derivatives", "cube_rho2", "new_coords",
           "seamless_linear", "needs_derivs", "implicit_selection", "sample_cube_implicit"]


def _xor_sign(a_bits, b):
    """float32 ``b`` with ``a_bits`` (uint32 masks) xor-ed into its bits."""
    return (np.asarray(b, F32).view(np.uint32) ^ a_bits).view(F32)


def _major(x, y, z):
    """(sel_x, sel_z) of ``lp_build_cube_lookup``'s major-axis choice.

    ``as_ge_at = |x| > |y|``; ``maxasat = maxps(|x|, |y|)`` (``|y|`` when
    either is NaN); ``ar_ge = |z| >= maxasat``. z wins when ``ar_ge``, else x
    when ``as_ge_at``, else y (ties: z over y over x). gallivm's
    ``lp_build_cmp`` compares *unordered* (``fcmp ugt`` / ``uge``), so a NaN
    operand makes a comparison true (measured: (NaN, NaN, NaN) samples +Z,
    (NaN, inf, 0) samples +X).
    """
    ax, ay, az = np.abs(x), np.abs(y), np.abs(z)
    with np.errstate(invalid="ignore"):
        sel_x = ~(ax <= ay)
        maxasat = np.where(ax > ay, ax, ay)    # maxps: ordered, second operand on NaN
        sel_z = ~(az < maxasat)
    return sel_x, sel_z


def _select3(sel_x, sel_z, vx, vy, vz):
    return np.where(sel_z, vz, np.where(sel_x, vx, vy))


def _mirror(v, sel_x, sel_z):
    """(face, sc, tc, ma, signmabit) with the sign flips done on the bits (NaN payloads kept)."""
    x, y, z = (np.ascontiguousarray(v[:, k], F32) for k in range(3))
    ma = _select3(sel_x, sel_z, x, y, z).astype(F32)
    signbit = ma.view(np.uint32) & _SIGN
    # snewx = signma ^ -r; tnewx = -t; snewy = s; tnewy = signma ^ r;
    # snewz = signma ^ s; tnewz = -t
    tneg = _xor_sign(_SIGN, y)
    sc = _select3(sel_x, sel_z, _xor_sign(signbit ^ _SIGN, z), x, _xor_sign(signbit, x)).astype(F32)
    tc = _select3(sel_x, sel_z, tneg, _xor_sign(signbit, z), tneg).astype(F32)
    face = _select3(sel_x, sel_z, 0, 2, 4).astype(np.int64) | (signbit >> 31).astype(np.int64)
    return face, sc, tc, ma, signbit


def cube_lookup(v: np.ndarray, need_derivs: bool = False):
    """(face, s, t) of (N, 3) float32 directions, as ``lp_build_cube_lookup``.

    Parameters
    ----------
    v : numpy.ndarray
        (N, 3) float32 directions (denormals are expected flushed already).
    need_derivs : bool
        The derivative form of the projection (``ima = 1 / ma``), used when
        llvmpipe computes an implicit or gradient LOD for the cube.

    Returns
    -------
    face : numpy.ndarray
        (N,) int64, 0..5.
    s, t : numpy.ndarray
        (N,) float32 face coordinates (NaN where the direction has NaN or
        infinite minor components, or, in the derivative form, is zero).
    """
    v = np.asarray(v, F32).reshape(-1, 3)
    sel_x, sel_z = _major(v[:, 0], v[:, 1], v[:, 2])
    face, sc, tc, ma, _ = _mirror(v, sel_x, sel_z)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        if need_derivs:
            ima = (F32(1) / ma).astype(F32)
            imahalfpos = np.abs((_HALF * ima).astype(F32))
        else:
            am = np.abs(ma)
            # lp_build_cube_imapos: 0.5 / |ma| where |ma| > 0 (unordered: NaN
            # passes and gives NaN), 0 where |ma| == 0
            imahalfpos = np.where(am == 0, F32(0), (_HALF / np.where(am == 0, F32(1), am)).astype(F32))
        imahalfpos = flush_denormals(imahalfpos)
        s = flush_denormals((sc * imahalfpos).astype(F32))
        t = flush_denormals((tc * imahalfpos).astype(F32))
        return face, (s + _HALF).astype(F32), (t + _HALF).astype(F32)


def cube_faces(v: np.ndarray):
    """(face, s, t) without derivatives (``textureLod``): :func:`cube_lookup` ``(v)``.

    Measured 100% on 2048 random directions (LINEAR RGBA32F, not seamless);
    the face coordinate is ``fl(sc * fl(0.5 / |ma|)) + 0.5``, not fused.
    """
    return cube_lookup(v, need_derivs=False)


def cube_derivatives(v: np.ndarray, ddx: np.ndarray, ddy: np.ndarray):
    """Face coordinates and their derivatives, the ``need_derivs`` form of ``lp_build_cube_lookup``.

    ``dx.s = fl(fl(dx.sc - fl(fl(dx.ma * ima) * sc)) * fl(0.5 * ima))`` with
    ``ima = fl(1 / ma)`` (signed), and likewise for t and for y; the minor
    derivatives get the same sign flips as the coordinates.

    Parameters
    ----------
    v, ddx, ddy : numpy.ndarray
        (N, 3) float32 directions and their screen-space derivatives.

    Returns
    -------
    face, s, t : numpy.ndarray
        As :func:`cube_lookup` ``(v, need_derivs=True)``.
    dsdx, dtdx, dsdy, dtdy : numpy.ndarray
        (N,) float32.
    """
    v = np.asarray(v, F32).reshape(-1, 3)
    ddx = np.asarray(ddx, F32).reshape(-1, 3)
    ddy = np.asarray(ddy, F32).reshape(-1, 3)
    sel_x, sel_z = _major(v[:, 0], v[:, 1], v[:, 2])
    face, sc, tc, ma, signbit = _mirror(v, sel_x, sel_z)

    def minor(d):
        dx, dy, dz = (np.ascontiguousarray(d[:, k], F32) for k in range(3))
        tneg = _xor_sign(_SIGN, dy)
        ds = _select3(sel_x, sel_z, _xor_sign(signbit ^ _SIGN, dz), dx, _xor_sign(signbit, dx)).astype(F32)
        dt = _select3(sel_x, sel_z, tneg, _xor_sign(signbit, dz), tneg).astype(F32)
        dma = _select3(sel_x, sel_z, dx, dy, dz).astype(F32)
        return ds, dt, dma

    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        ima = flush_denormals((F32(1) / ma).astype(F32))
        imahalf = flush_denormals((_HALF * ima).astype(F32))
        out = []
        for d in (ddx, ddy):
            ds, dt, dma = minor(d)
            q = flush_denormals((dma * ima).astype(F32))
            for c, dc in ((sc, ds), (tc, dt)):
                tmp = flush_denormals((q * c).astype(F32))
                tmp = flush_denormals((dc - tmp).astype(F32))
                out.append(flush_denormals((tmp * imahalf).astype(F32)))
        imahalfpos = np.abs(imahalf)
        s = (flush_denormals((sc * imahalfpos).astype(F32)) + _HALF).astype(F32)
        t = (flush_denormals((tc * imahalfpos).astype(F32)) + _HALF).astype(F32)
    dsdx, dtdx, dsdy, dtdy = out
    return face, s, t, dsdx, dtdx, dsdy, dtdy


def quad_derivatives(c: np.ndarray, width: int):
    """Per-pixel ``ddx`` / ``ddy`` of (N, k) values in the probe's layout (``lp_build_ddx``).

    Within a 2x2 quad (TL, TR, BL, BR): ``ddx = right - left`` of the pixel's
    own row, ``ddy = bottom - top`` of its own column. N must be a multiple
    of ``2 * width``.
    """
    c = np.asarray(c, F32)
    k = c.shape[1]
    g = c.reshape(-1, 2, width // 2, 2, k)          # (qrow, y in quad, qcol, x in quad, k)
    dx = (g[:, :, :, 1:2] - g[:, :, :, 0:1]).astype(F32)
    dy = (g[:, 1:2] - g[:, 0:1]).astype(F32)
    ddx = np.broadcast_to(dx, g.shape).reshape(-1, k)
    ddy = np.broadcast_to(dy, g.shape).reshape(-1, k)
    return ddx, ddy


def cube_rho2(dsdx, dtdx, dsdy, dtdy, size: int) -> np.ndarray:
    """Per-pixel rho^2 from face derivatives (``lp_build_rho`` with explicit derivatives).

    ``max(fl(S*dsdx)^2 + fl(S*dtdx)^2, fl(S*dsdy)^2 + fl(S*dtdy)^2)``, each
    operation rounded, S the base level's size; an infinite or NaN rho^2 is 0.
    """
    S = F32(size)
    with np.errstate(invalid="ignore", over="ignore"):
        def sq(a):
            a = flush_denormals((S * a).astype(F32))
            return flush_denormals((a * a).astype(F32))
        rx = flush_denormals((sq(dsdx) + sq(dtdx)).astype(F32))
        ry = flush_denormals((sq(dsdy) + sq(dtdy)).astype(F32))
        rho = np.where(rx > ry, rx, ry).astype(F32)     # maxps(rx, ry)
        return np.where(np.isfinite(rho), rho, F32(0)).astype(F32)


# --------------------------------------------------------------------------- seamless filtering
def new_coords(face, x0, x1, y0, y1, maxc):
    """``lp_build_cube_new_coords``: faces and texel coordinates across each edge.

    Returns ``(nf, nx, ny)``: ``nf[k]`` the neighbouring face across edge k
    (x < 0, x > max, y < 0, y > max), ``nx[k][j]`` / ``ny[k][j]`` the
    coordinates there of the lower (j = 0) and upper (j = 1) tap of the
    other axis (y0 / y1 for the x edges, x0 / x1 for the y edges).

    The tables it encodes (faces +X -X +Y -Y +Z -Z; ``m`` = size - 1)::

        next face   x < 0: 4 5 1 1 1 0   x > m: 5 4 0 0 0 1
                    y < 0: 2 2 5 4 2 2   y > m: 3 3 4 5 3 3
        new x       x < 0: m m t m-t m m   x > m: 0 0 m-t t 0 0
                    y < 0: m 0 m-s s s m-s y > m: m 0 s m-s s m-s
        new y       x edges: t t 0 m t t
                    y < 0: m-s s 0 m m 0   y > m: s m-s 0 m 0 m
    """
    f = face
    sel_f2345 = f > 1
    fand1 = f & 1
    nf0 = np.where(sel_f2345, np.where(f == 5, 0, 1), fand1 + 4)
    nf = [nf0, nf0 ^ 1, None, None]
    sel_f23 = (f & ~4) > 1
    nf[3] = np.where(sel_f23, f + 2, 3)
    nf[2] = nf[3] ^ 1
    sel_f2 = f == 2
    nx = [[None, None], [None, None], [None, None], [None, None]]
    ny = [[None, None], [None, None], [None, None], [None, None]]
    for j, yy in enumerate((y0, y1)):
        nx[1][j] = np.where(sel_f23, np.where(sel_f2, maxc - yy, yy), 0)
        nx[0][j] = maxc - nx[1][j]
    sel_fand1 = fand1 == 1
    tmpsel = np.where(sel_fand1, 0, maxc)
    for j, xx in enumerate((x0, x1)):
        nx[3][j] = np.where(sel_f2345, np.where(sel_fand1, maxc - xx, xx), tmpsel)
        nx[2][j] = np.where(sel_f23, maxc - nx[3][j], nx[3][j])
    tmp = np.where(sel_f2, 0, maxc)
    ny[0][0] = np.where(sel_f23, tmp, y0)
    ny[1][0] = ny[0][0]
    ny[0][1] = np.where(sel_f23, tmp, y1)
    ny[1][1] = ny[0][1]
    for j, xx in enumerate((x0, x1)):
        tsel = np.where(sel_fand1, maxc - xx, xx)
        t2 = np.where(sel_fand1, maxc, 0)
        ny[3][j] = np.where(sel_f2345, t2, tsel)
        ny[2][j] = np.where(sel_f23, ny[3][j], maxc - ny[3][j])
    return nf, nx, ny


def _axis(u, Sf):
    """Seamless axis: ``x = fl(maxps(u, 0) * S) - 0.5``; (i0, weight).

    ``u = +inf`` (an infinite minor component whose major axis was chosen
    past a NaN) gives ``i0 = INT32_MIN`` (``cvttps2dq``) and a NaN weight.
    """
    with np.errstate(invalid="ignore"):
        u = np.where(u > 0, u, F32(0)).astype(F32)    # maxps(u, 0): NaN and -0 -> +0
        x = ((u * Sf).astype(F32) - _HALF).astype(F32)
        fl = np.floor(x)
        return cvt_i32(fl), (x - fl).astype(F32)


def texel_bytes(fmt) -> int:
    """Bytes per texel of ``fmt``'s gallium format (``R8G8B8X8_UNORM`` -> 4, ``Z24_UNORM_S8_UINT`` -> 4)."""
    return sum(int(b) for b in re.findall(r"[A-Z](\d+)", fmt.pipe)) // 8


def _fetch(tex, x, y, z, bpp):
    """Texels at int32 (x, y, face) as ``lp_build_sample_texel_soa`` addresses them.

    The byte offset ``x*bpp + y*row_stride + face*img_stride`` is int32
    arithmetic (wrapping), on llvmpipe's layout (``llvmpipe_texture_layout``:
    width and height padded to multiples of 4, rows to 64 bytes). Tap
    coordinates far outside the face (INT32_MIN from an infinite or huge
    face coordinate) thus wrap back into the level (measured: INT32_MIN + 1
    reads texel x = 1 of the row). Offsets that land in padding or outside
    the level read memory we do not have: 0 here (not verified).
    """
    S = tex.shape[1]
    inside = (x >= 0) & (x < S) & (y >= 0) & (y < S) & (z >= 0) & (z < 6)
    if inside.all():  # the usual case: no address arithmetic needed
        return tex[z, y, x]
    pad = -(-S // 4) * 4
    rs = -(-(pad * bpp) // 64) * 64
    img = rs * pad
    with np.errstate(over="ignore"):
        off = (x.astype(np.int32) * np.int32(bpp) + y.astype(np.int32) * np.int32(rs)
               + z.astype(np.int32) * np.int32(img)).astype(np.int64)
    fz, r = np.divmod(off, img)
    fy, r = np.divmod(r, rs)
    fx, r = np.divmod(r, bpp)
    ok = (off >= 0) & (fz < 6) & (fy < S) & (fx < S) & (r == 0)
    v = tex[np.where(ok, fz, 0), np.where(ok, fy, 0), np.where(ok, fx, 0)]
    return np.where(ok[:, None], v, F32(0)).astype(F32)


def any_in_group(mask: np.ndarray, groups) -> np.ndarray:
    """Per sample: whether any sample of its SIMD vector (``groups``) has ``mask`` set."""
    if groups is None:
        return mask.copy()
    _, inv = np.unique(np.asarray(groups, np.int64), return_inverse=True)
    anyg = np.zeros(inv.max() + 1 if mask.size else 0, bool)
    np.logical_or.at(anyg, inv, mask)
    return anyg[inv]


def seamless_linear(level_texels, lv, face, s, t, nearest_mask=None, groups=None, fmt=None,
                    compare=None) -> np.ndarray:
    """Seamless LINEAR filtering of cube samples, each on its own level.

    Parameters
    ----------
    level_texels : callable
        ``level_texels(L)`` -> (6, S, S, 4) float32 texels of level L.
    lv : numpy.ndarray
        (N,) int level of each sample.
    face : numpy.ndarray
        (N,) int faces from :func:`cube_lookup`.
    s, t : numpy.ndarray
        (N,) float32 face coordinates.
    nearest_mask : numpy.ndarray, optional
        Samples that wanted NEAREST in a vector filtered linearly: their
        weights become ``w > 0.5`` (before the corner test, as llvmpipe does).
    groups : numpy.ndarray, optional
        SIMD-vector ids: the corner branch is taken per vector.
    fmt : pygl_soft.formats.internal.InternalFormat, optional
        The channels the format fixes at 0 or 1 (RGB565's alpha, R8's green,
        ...) come out as exactly that constant, also from the corner sum
        whose weights need not add up to 1 (measured: RGB565 alpha is 1.0
        where the sum gives 1 - 2^-23); without ``fmt`` every channel is
        filtered.
    compare : tuple, optional
        ``(func, refs)``: shadow compare of each texel before filtering
        (:mod:`.shadow`); the x axis reduces with ``lp_build_masklerp``, y
        with the fused lerp, and corner vectors sum the passing texels'
        (re-shared) weights, ``w00&m00 + w01&m01 + w10&m10 + w11&m11`` in
        that order. The result goes to all four channels.

    Returns
    -------
    numpy.ndarray
        (N, 4) float32.
    """
    n = lv.shape[0]
    lv = np.asarray(lv, np.int64)
    levels = np.unique(lv)
    texs = {int(L): flush_denormals(level_texels(int(L))) for L in levels}
    size = np.zeros(n, np.int32)
    for L in levels:
        size[lv == L] = texs[int(L)].shape[1]
    Sf = size.astype(F32)
    maxc = size - 1
    # tap arithmetic in int32, wrapping like llvmpipe's vectors
    x0, sw = _axis(np.asarray(s, F32), Sf)
    y0, tw = _axis(np.asarray(t, F32), Sf)
    x0, y0 = x0.astype(np.int32), y0.astype(np.int32)
    one = np.int32(1)
    with np.errstate(over="ignore"):
        x1, y1 = x0 + one, y0 + one
    face = np.asarray(face).astype(np.int32)
    fo = [x0 < 0, x1 > maxc, y0 < 0, y1 > maxc]
    y0c = np.maximum(y0, np.int32(0))
    y1c = np.minimum(y1, maxc)
    with np.errstate(over="ignore"):
        nf, nx, ny = new_coords(face, x0, x1, y0c, y1c, maxc)
    # x edges first ...
    X = {"00": np.where(fo[0], nx[0][0], x0), "10": np.where(fo[0], nx[0][1], x0),
         "01": np.where(fo[1], nx[1][0], x1), "11": np.where(fo[1], nx[1][1], x1)}
    Y = {"00": np.where(fo[0], ny[0][0], y0c), "10": np.where(fo[0], ny[0][1], y1c),
         "01": np.where(fo[1], ny[1][0], y0c), "11": np.where(fo[1], ny[1][1], y1c)}
    z0 = np.where(fo[0], nf[0], face)
    z1 = np.where(fo[1], nf[1], face)
    Z = {"00": z0, "10": z0, "01": z1, "11": z1}
    # ... then y edges, only for taps that did not leave on x ("cheap corners")
    for key, yk, xk, fy, fx in (("00", 2, 0, fo[2], fo[0]), ("01", 2, 1, fo[2], fo[1]),
                                ("10", 3, 0, fo[3], fo[0]), ("11", 3, 1, fo[3], fo[1])):
        m = fy & ~fx
        X[key] = np.where(m, nx[yk][xk], X[key])
        Y[key] = np.where(m, ny[yk][xk], Y[key])
        Z[key] = np.where(m, nf[yk], Z[key])

    if nearest_mask is not None:
        with np.errstate(invalid="ignore"):
            # lp_build_cmp GREATER is unordered: a NaN weight becomes 1
            sw = np.where(nearest_mask, (~(sw <= _HALF)).astype(F32), sw).astype(F32)
            tw = np.where(nearest_mask, (~(tw <= _HALF)).astype(F32), tw).astype(F32)

    bpp = texel_bytes(fmt) if fmt is not None else 16
    texel = {}
    at = {int(L): np.nonzero(lv == L)[0] for L in levels} if len(levels) > 1 else None
    for key in ("00", "01", "10", "11"):
        if at is None:  # one level: no per-level split
            texel[key] = _fetch(texs[int(levels[0])], X[key], Y[key], Z[key], bpp) if n else np.empty((0, 4), F32)
            continue
        v = np.empty((n, 4), F32)
        for L, i in at.items():
            v[i] = _fetch(texs[L], X[key][i], Y[key][i], Z[key][i], bpp)
        texel[key] = v

    corner_lane = (fo[0] | fo[1]) & (fo[2] | fo[3])
    corner_vec = any_in_group(corner_lane, groups)
    if compare is not None:
        return _compared(sw, tw, fo, texel, corner_vec, compare)
    out = np.empty((n, 4), F32)
    plain = ~corner_vec
    if plain.any():
        p = np.nonzero(plain)[0]
        a, b = sw[p, None], tw[p, None]
        top = _lerp_daz(a, texel["00"][p], texel["01"][p])
        bot = _lerp_daz(a, texel["10"][p], texel["11"][p])
        out[p] = _lerp_daz(b, top, bot)
    if corner_vec.any():
        c = np.nonzero(corner_vec)[0]
        out[c] = _corner_filter(sw[c], tw[c], [f[c] for f in fo], {k: v[c] for k, v in texel.items()})
    if fmt is not None and fmt.kind not in _DEPTH_KINDS:
        # constant channels are not filtered (gallivm keeps them as constants)
        for k, src in enumerate(rebase_index(fmt)):
            if src in ("Z", "O"):
                out[:, k] = F32(src == "O")
    return out


def _compared(sw, tw, fo, texel, corner_vec, compare):
    """Seamless LINEAR with COMPARE_REF_TO_TEXTURE (see :func:`seamless_linear`)."""
    from .shadow import compare_mask, masklerp

    func, ref = compare
    m = {k: compare_mask(func, ref, v[:, 0]) for k, v in texel.items()}
    res = np.empty(sw.shape, F32)
    p = np.nonzero(~corner_vec)[0]
    if p.size:
        # lp_build_masklerp2d
        top = masklerp(sw[p], m["00"][p], m["01"][p])
        bot = masklerp(sw[p], m["10"][p], m["11"][p])
        res[p] = _lerp_daz(tw[p, None], top[:, None], bot[:, None])[:, 0]
    c = np.nonzero(corner_vec)[0]
    if c.size:
        w = _corner_weights(sw[c], tw[c], [f[c] for f in fo])
        f = flush_denormals
        acc = np.where(m["00"][c], w["00"], F32(0)).astype(F32)
        for k in ("01", "10", "11"):
            acc = f((np.where(m[k][c], w[k], F32(0)) + acc).astype(F32))
        res[c] = acc
    return np.repeat(res[:, None], 4, axis=1)


def _lerp_daz(w, a, b):
    return flush_denormals(filterf.lerpf(w, flush_denormals(a), flush_denormals(b)))


def _corner_weights(sw, tw, fo):
    """Bilinear weights with the missing corner texel's weight shared out in thirds."""
    with np.errstate(invalid="ignore", over="ignore"):
        f = flush_denormals
        wx0 = f((F32(1) - sw).astype(F32))
        wy0 = f((F32(1) - tw).astype(F32))
        w = {"00": f((wx0 * wy0).astype(F32)), "01": f((sw * wy0).astype(F32)),
             "10": f((wx0 * tw).astype(F32)), "11": f((sw * tw).astype(F32))}
        c = {"00": fo[0] & fo[2], "01": fo[1] & fo[2], "10": fo[0] & fo[3], "11": fo[1] & fo[3]}
        cw = np.zeros(sw.shape, F32)
        for k in ("00", "01", "10", "11"):
            cw = np.where(c[k], w[k], cw)
        cw = f((cw * _THIRD).astype(F32))
        for k in w:
            w[k] = np.where(c[k], F32(0), f((w[k] + cw).astype(F32))).astype(F32)
        return w


def _corner_filter(sw, tw, fo, tx):
    """The ACCURATE_CUBE_CORNERS sum: the corner texel's weight shared out in thirds."""
    with np.errstate(invalid="ignore", over="ignore"):
        f = flush_denormals
        w = _corner_weights(sw, tw, fo)
        acc = f((w["00"][:, None] * tx["00"]).astype(F32))
        for k in ("01", "10", "11"):
            acc = f((f((w[k][:, None] * tx[k]).astype(F32)) + acc).astype(F32))
        return acc


# --------------------------------------------------------------------------- implicit LOD
def needs_derivs(params) -> bool:
    """Whether ``texture(samplerCube, dir)`` takes the derivative form of the cube lookup.

    ``lp_build_sample_common``: a LOD is needed (a mip filter, or different
    min and mag image filters) and MIN_LOD != MAX_LOD
    (``min_max_lod_equal``, with MIN_LOD clamped at 0 as :mod:`.lod` does).
    """
    needed = mip_filter(params.min_filter) is not None or \
        image_filter(params.min_filter) != image_filter(params.mag_filter)
    return needed and not (float(params.max_lod) <= max(float(params.min_lod), 0.0))


def _biased_levels(rho2, bias, params, n_levels):
    """:func:`.implicit.implicit_levels` with a shader bias added to ``0.5 * log2(rho^2)``.

    ``lp_build_lod_selector``: with a shader bias there is no integer
    shortcut; ``lambda = fl(fl(0.5 * fast_log2(rho^2)) + bias)``, then the
    sampler bias and MIN/MAX_LOD (:func:`.lod.adjust_lambda`) and the level
    rules of an explicit LOD.
    """
    from .implicit import fast_log2
    from .lod import adjust_lambda, level_range

    lam = (F32(0.5) * fast_log2(rho2)).astype(F32)
    lam = adjust_lambda((lam + np.asarray(bias, F32)).astype(F32), params)
    is_min = lam > 0
    first, last = level_range(params, n_levels)
    n = lam.shape[0]
    mf = mip_filter(params.min_filter)
    if mf is None:
        lv = np.full(n, first, np.int64)
        return is_min, lv, lv, np.zeros(n, F32)
    with np.errstate(invalid="ignore"):
        if mf != LINEAR:
            lv = np.clip(first + cvt_i32(np.rint(lam)), first, last)
            return is_min, lv, lv, np.zeros(n, F32)
        ip = np.floor(lam)
        frac = (lam - ip).astype(F32)
        l0 = first + cvt_i32(ip)
    low, high = l0 < first, l0 >= last
    l0 = np.where(low, first, np.where(high, last, l0))
    l1 = np.where(low | high, l0, l0 + 1)
    return is_min, l0, l1, np.where(low | high, F32(0), frac).astype(F32)


def implicit_selection(dirs, params, n_levels: int, base_size: int, width: int = 256, ddx=None, ddy=None,
                       bias=None):
    """(is_min, level0, level1, frac) of ``texture()`` / ``textureGrad()`` on a cube.

    Derivatives: per pixel from the 2x2 quads of the probe's layout
    (:func:`quad_derivatives`) unless ``ddx`` / ``ddy`` are given; projected
    on each pixel's own face (:func:`cube_derivatives`); rho^2 per pixel
    (:func:`cube_rho2`). With a mip filter the LOD is per pixel
    (llvmpipe's cube special case); without one (different min and mag
    filters) it is per quad for ``texture()``, taken from the quad's
    top-left pixel (``lp_build_pack_aos_scalars``), and per pixel for
    ``textureGrad`` (``num_lods = type.length`` with explicit derivatives).
    Then :func:`.implicit.implicit_levels`.
    """
    from .implicit import implicit_levels

    dirs = np.asarray(dirs, F32).reshape(-1, 3)
    n = dirs.shape[0]
    implicit = ddx is None
    if implicit:
        ddx, ddy = quad_derivatives(dirs, width)
    face, s, t, dsdx, dtdx, dsdy, dtdy = cube_derivatives(dirs, ddx, ddy)
    rho2 = cube_rho2(dsdx, dtdx, dsdy, dtdy, base_size)
    if implicit and bias is None and mip_filter(params.min_filter) is None:
        # per quad: the top-left pixel's rho
        g = rho2.reshape(-1, 2, width // 2, 2)
        rho2 = np.broadcast_to(g[:, 0:1, :, 0:1], g.shape).reshape(n)
    rho2 = np.ascontiguousarray(rho2, F32)
    if bias is not None:
        return _biased_levels(rho2, bias, params, n_levels)
    return implicit_levels(rho2, params, n_levels)


def sample_cube_implicit(levels, fmt, params, dirs, *, width: int = 256, seamless: bool = False,
                         groups=None, ddx=None, ddy=None, bias=None, compare=None, depth_mode=None) -> np.ndarray:
    """``texture(samplerCube, dir)`` (or ``textureGrad`` with ``ddx`` / ``ddy``) as llvmpipe samples it.

    Parameters
    ----------
    levels : list of numpy.ndarray
        Stored texels per level, (6, S, S, C).
    fmt : pygl_soft.formats.internal.InternalFormat
    params : SamplerParams or dict
    dirs : numpy.ndarray
        (N, 3) float32 directions, sample ``i`` at pixel ``(i % width, i // width)``;
        N a multiple of ``2 * width`` when the derivatives come from the quads.
    width : int
        Framebuffer width of the layout (the probe's is 256).
    seamless : bool
        GL_TEXTURE_CUBE_MAP_SEAMLESS.
    groups : numpy.ndarray, optional
        SIMD-vector ids (default: :func:`.sample2d.fragment_groups` of the layout).
    ddx, ddy : numpy.ndarray, optional
        (N, 3) explicit gradients (``textureGrad``).
    bias : numpy.ndarray, optional
        (N,) float32 shader bias (``texture(samplerCube, dir, bias)``); the
        LOD is then per pixel whatever the filters.
    compare, depth_mode
        As :func:`.sample_nd.sample_nd` (``samplerCubeShadow``: ``compare =
        (func, refs)``; the result's channel R is the shadow value).

    Returns
    -------
    numpy.ndarray
        (N, 4) float32.
    """
    from .sample2d import fragment_groups
    from .sample_nd import _split_params, sample_nd

    p, _, _ = _split_params(params)
    dirs = np.asarray(dirs, F32).reshape(-1, 3)
    n = dirs.shape[0]
    if groups is None:
        groups = fragment_groups(np.arange(n), width)
    zero = np.zeros(n, F32)
    if not levels:
        return sample_nd(levels, fmt, params, dirs, zero, target="CUBE", groups=groups, seamless=seamless)
    from .lod import level_range

    kw = dict(compare=compare, depth_mode=depth_mode)

    if needs_derivs(p):
        with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
            first, _ = level_range(p, len(levels))
            sel = implicit_selection(flush_denormals(dirs), p, len(levels), levels[first].shape[1], width,
                                     None if ddx is None else flush_denormals(ddx),
                                     None if ddy is None else flush_denormals(ddy),
                                     None if bias is None else flush_denormals(np.broadcast_to(
                                         np.asarray(bias, F32), (n,))))
        minf, magf = image_filter(p.min_filter), image_filter(p.mag_filter)
        seamless_lin = seamless and LINEAR in (minf, magf)
        if (ddx is None and bias is None and mip_filter(p.min_filter) is None and minf != magf
                and fits_8unorm(fmt) and not seamless_lin and compare is None):
            # per-quad LOD and an 8-bit format: llvmpipe splits the vector into
            # 4-wide quads on its AoS path, each filtered with the min or the
            # mag filter as its own LOD says (measured: the float path's
            # per-vector choice matches 24-54% of RGBA8 samples)
            return _aos_per_quad(levels, fmt, params, dirs, sel[0], groups)
        return sample_nd(levels, fmt, params, dirs, zero, target="CUBE", groups=groups, seamless=seamless,
                         sel=sel, cube_derivs=True, **kw)
    # no LOD needed (or MIN_LOD == MAX_LOD): as textureLod, which ignores the LOD value here
    lod = zero if float(p.max_lod) > max(float(p.min_lod), 0.0) else np.full(n, F32(max(float(p.min_lod), 0.0)))
    return sample_nd(levels, fmt, params, dirs, lod, target="CUBE", groups=groups, seamless=seamless, **kw)


def _aos_per_quad(levels, fmt, params, dirs, is_min, groups):
    """Samples filtered with the min filter where ``is_min``, else the mag filter, on the AoS path."""
    from dataclasses import fields

    from .sample_nd import _split_params, sample_nd

    p, wrap_r, swizzle = _split_params(params)
    d = {f.name: getattr(p, f.name) for f in fields(p)}
    if swizzle is not None:
        d["swizzle"] = swizzle
    n = dirs.shape[0]
    out = np.empty((n, 4), F32)
    zero = np.zeros(n, F32)
    # the derivative form of the face projection, as with any computed LOD
    for mask, filt in ((is_min, p.min_filter), (~is_min, p.mag_filter)):
        if mask.any():
            d2 = dict(d, min_filter=image_filter(filt), mag_filter=image_filter(filt))
            i = np.nonzero(mask)[0]
            out[i] = sample_nd(levels, fmt, d2, dirs[i], zero[i], target="CUBE", groups=groups[i],
                               cube_derivs=True)
    return out
