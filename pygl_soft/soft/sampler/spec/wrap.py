"""The ``spec`` profile's coordinate wrapping and texel selection (GL 4.6, 8.14.2; 8.13 cube maps).

Per axis of size ``size`` (float64 throughout; ``u = s * size`` is exact for
float32 ``s``):

* CLAMP (compatibility profile; GL 1.1 section 3.8) first clamps ``s`` to [0, 1];
* NEAREST: ``i = wrap(floor(u))``; LINEAR: ``i0 = wrap(floor(u - 1/2))``,
  ``i1 = wrap(floor(u - 1/2) + 1)``, ``alpha = frac(u - 1/2)`` (eq. 8.9, 8.10);
* ``wrap`` is Table 8.20 applied to the integer texel location:
  REPEAT ``fmod(i, size)``; CLAMP_TO_EDGE ``clamp(i, 0, size - 1)``;
  CLAMP_TO_BORDER ``clamp(i, -1, size)``; CLAMP as CLAMP_TO_EDGE for NEAREST
  and as CLAMP_TO_BORDER for LINEAR; MIRRORED_REPEAT
  ``(size - 1) - mirror(fmod(i, 2 size) - size)``; MIRROR_CLAMP_TO_EDGE
  ``clamp(mirror(i), 0, size - 1)``, with ``mirror(a) = a`` for ``a >= 0``
  else ``-(1 + a)`` and ``fmod(a, b) = a - b floor(a / b)``. A location
  outside ``[0, size)`` after the wrap is a border texel;
* rectangle textures take ``u = s`` (unnormalised);
* array layers: ``l = clamp(floor(r + 1/2), 0, layers - 1)`` (8.14.2; ties round
  up, unlike llvmpipe's round-half-even);
* cube maps (8.13, Table 8.19): the major axis is the largest magnitude (ties,
  which the spec leaves to the implementation: z over y over x), ``s = (sc /
  |ma| + 1) / 2``, ``t = (tc / |ma| + 1) / 2``; without seamless filtering the
  face is then sampled as a 2D texture with the texture's own wrap modes;
* texel offsets (8.14.2, ``textureOffset`` / ``texelFetchOffset``): the
  constant offset is added to the integer texel location (``floor(u) + o``,
  ``floor(u - 1/2) + o``) before the wrap;
* seamless cube maps (8.13.1): NEAREST uses CLAMP_TO_EDGE on the face;
  LINEAR uses CLAMP_TO_BORDER locations, and a border location is replaced
  by the adjacent face's texel (:func:`seamless_texel`); a location in the
  border in both ``u`` and ``v`` (a cube corner) has no unique neighbour and
  is the average of the three available texels (the recommended method).

Undefined inputs: NaN locations are taken as 0 and infinite or huge ones
saturate at +-2^62 before ``floor`` (the spec does not define them; this
keeps every index finite).
"""
from __future__ import annotations

import numpy as np

from ..state import CLAMP, CLAMP_TO_BORDER, CLAMP_TO_EDGE, MIRRORED_REPEAT, REPEAT

F64 = np.float64
MIRROR_CLAMP_TO_EDGE = 0x8743
_BIG = 2.0 ** 62

__all__ = ["texel_space", "wrap_index", "nearest_taps", "linear_taps", "layer_index", "cube_faces",
           "face_direction", "seamless_texel", "MIRROR_CLAMP_TO_EDGE"]


def _finite(u):
    u = np.nan_to_num(np.asarray(u, F64), nan=0.0, posinf=_BIG, neginf=-_BIG)
    return np.clip(u, -_BIG, _BIG)


def texel_space(s: np.ndarray, size: int, wrap: int, normalized: bool = True) -> np.ndarray:
    """``u`` of one axis: ``s * size`` (``s`` clamped to [0, 1] first for CLAMP), or ``s``."""
    s = np.asarray(s, F64)
    if wrap == CLAMP:
        s = np.clip(s, 0.0, float(size) if not normalized else 1.0)
    return _finite(s * size if normalized else s)


def _mirror(a):
    return np.where(a >= 0, a, -(1 + a))


def wrap_index(i: np.ndarray, size: int, wrap: int, linear: bool) -> np.ndarray:
    """Table 8.20 on int64 texel locations."""
    if wrap == REPEAT:
        return np.mod(i, size)
    if wrap == CLAMP_TO_EDGE or (wrap == CLAMP and not linear):
        return np.clip(i, 0, size - 1)
    if wrap in (CLAMP_TO_BORDER, CLAMP):
        return np.clip(i, -1, size)
    if wrap == MIRRORED_REPEAT:
        return (size - 1) - _mirror(np.mod(i, 2 * size) - size)
    if wrap == MIRROR_CLAMP_TO_EDGE:
        return np.clip(_mirror(i), 0, size - 1)
    raise ValueError(f"unsupported wrap mode 0x{wrap:04X}")


def nearest_taps(u: np.ndarray, size: int, wrap: int, offset=0):
    """(index clamped into the image, inside) of a NEAREST axis at texel-space ``u``.

    ``offset``: the texel offset (8.14.2), added to ``floor(u)`` before the wrap.
    """
    i = wrap_index(np.floor(u).astype(np.int64) + np.asarray(offset, np.int64), size, wrap, False)
    inside = (i >= 0) & (i < size)
    return np.clip(i, 0, size - 1), inside


def linear_taps(u: np.ndarray, size: int, wrap: int, offset=0):
    """(i0, i1, alpha, in0, in1) of a LINEAR axis at texel-space ``u`` (alpha weights i1).

    ``offset``: the texel offset (8.14.2), added to ``floor(u - 1/2)`` before the wrap.
    """
    x = u - 0.5
    fl = np.floor(x)
    alpha = x - fl
    i0 = fl.astype(np.int64) + np.asarray(offset, np.int64)
    j0 = wrap_index(i0, size, wrap, True)
    j1 = wrap_index(i0 + 1, size, wrap, True)
    in0, in1 = (j0 >= 0) & (j0 < size), (j1 >= 0) & (j1 < size)
    return np.clip(j0, 0, size - 1), np.clip(j1, 0, size - 1), alpha, in0, in1


def layer_index(r: np.ndarray, layers: int) -> np.ndarray:
    """``clamp(floor(r + 1/2), 0, layers - 1)`` (NaN: layer 0)."""
    return np.clip(np.floor(_finite(r) + 0.5), 0, layers - 1).astype(np.int64)


def cube_faces(v: np.ndarray):
    """(face, s, t) of (N, 3) directions; faces +X, -X, +Y, -Y, +Z, -Z (Table 8.19)."""
    v = np.asarray(v, F64)
    x, y, z = v[:, 0], v[:, 1], v[:, 2]
    ax, ay, az = np.abs(x), np.abs(y), np.abs(z)
    zmaj = az >= np.maximum(ax, ay)
    ymaj = ~zmaj & (ay >= ax)
    face = np.where(zmaj, 4 + np.signbit(z), np.where(ymaj, 2 + np.signbit(y), np.signbit(x))).astype(np.int64)
    ma = np.where(zmaj, az, np.where(ymaj, ay, ax))
    conds = [face == k for k in range(6)]
    sc = np.select(conds, [-z, z, x, x, x, -x])
    tc = np.select(conds, [-y, -y, z, -z, -y, -y])
    with np.errstate(divide="ignore", invalid="ignore"):
        return face, 0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0)


def face_direction(face: np.ndarray, sc: np.ndarray, tc: np.ndarray) -> np.ndarray:
    """(N, 3) direction with major axis 1 whose Table 8.19 face coordinates are ``(sc, tc)``.

    The inverse of Table 8.19 (``ma = 1``): +X ``(1, -tc, -sc)``, -X ``(-1, -tc, sc)``,
    +Y ``(sc, 1, tc)``, -Y ``(sc, -1, -tc)``, +Z ``(sc, -tc, 1)``, -Z ``(-sc, -tc, -1)``.
    """
    one = np.ones_like(sc)
    conds = [face == k for k in range(6)]
    x = np.select(conds, [one, -one, sc, sc, sc, -sc])
    y = np.select(conds, [-tc, -tc, one, -one, -tc, -tc])
    z = np.select(conds, [-sc, sc, tc, -tc, one, -one])
    return np.stack([x, y, z], 1)


def _neighbour(face, i, j, size):
    """(face, i, j) of the texel across the edge for a location one texel outside in one axis.

    The border texel's centre, ``((2 i + 1) / size - 1, (2 j + 1) / size - 1)`` in
    face coordinates, is turned into a direction and projected again: its
    out-of-range coordinate (magnitude ``1 + 1 / size`` > 1) becomes the major
    axis, i.e. the adjacent face, and the projection moves the other coordinate
    by less than half a texel towards the face centre, so the texel index is
    the adjacent face's edge texel next to ``(i, j)``.
    """
    sc = (2.0 * i + 1.0) / size - 1.0
    tc = (2.0 * j + 1.0) / size - 1.0
    f2, s2, t2 = cube_faces(face_direction(face, sc, tc))
    i2 = np.clip(np.floor(s2 * size), 0, size - 1).astype(np.int64)
    j2 = np.clip(np.floor(t2 * size), 0, size - 1).astype(np.int64)
    return f2, i2, j2


def seamless_texel(texels: np.ndarray, face: np.ndarray, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """Texel ``(i, j)`` of ``face`` for locations in ``[-1, size]`` (8.13.1), (N, C) float64.

    ``texels`` is one level's decoded (6, size, size, C) array. Inside the face:
    the texel itself; outside in one axis: the adjacent face's texel; outside
    in both (a corner): the average of the three texels meeting at that corner
    (this face's corner texel and the two adjacent faces' edge texels).
    """
    size = texels.shape[1]
    i, j = np.asarray(i, np.int64), np.asarray(j, np.int64)
    out_i = (i < 0) | (i >= size)
    out_j = (j < 0) | (j >= size)
    ci, cj = np.clip(i, 0, size - 1), np.clip(j, 0, size - 1)
    res = texels[face, cj, ci].astype(F64)
    one = out_i ^ out_j
    if one.any():
        f2, i2, j2 = _neighbour(face[one], i[one], j[one], size)
        res[one] = texels[f2, j2, i2]
    both = out_i & out_j
    if both.any():
        fb = face[both]
        fa, ia, ja = _neighbour(fb, i[both], cj[both], size)      # across the u edge
        fc, ic, jc = _neighbour(fb, ci[both], j[both], size)      # across the v edge
        with np.errstate(invalid="ignore", over="ignore"):
            res[both] = (texels[fb, cj[both], ci[both]].astype(F64) + texels[fa, ja, ia] + texels[fc, jc, ic]) / 3.0
    return res
