"""Mesa's matrix types and inverses (``m_matrix.c`` ``analyse_*`` and ``invert_matrix_*``).

The inverse routine is chosen by the matrix *type*, which Mesa derives from
the flags (or from the values when the flags are dirty). A failed inverse
sets ``MAT_FLAG_SINGULAR``, which is a geometry flag outside the "3D" set:
every later product into that matrix then takes the general ``matmul4``
(measured: a glScalef(0, ...) followed by glPushMatrix changes the signed
zeros of later rotations). All arithmetic is float32, one rounding per
operation, in the C source's order.
"""
from __future__ import annotations

import numpy as np

F32 = np.float32

__all__ = ["GENERAL", "IDENTITY_T", "NO_ROT_3D", "PERSPECTIVE", "T_2D", "NO_ROT_2D", "T_3D", "type_from_flags",
           "invert"]

# enum GLmatrixtype (m_matrix.h)
GENERAL, IDENTITY_T, NO_ROT_3D, PERSPECTIVE, T_2D, NO_ROT_2D, T_3D = range(7)

_GEOM = 0xFF
_TRANSLATION, _UNIFORM_SCALE, _GENERAL_SCALE, _ROTATION = 0x4, 0x8, 0x10, 0x2
_3D = 0x2 | 0x4 | 0x8 | 0x10 | 0x20
_ANGLE_PRESERVING = 0x2 | 0x4 | 0x8


def _test(flags, allowed):
    return (_GEOM & ~allowed & flags) == 0


def type_from_flags(m: np.ndarray, flags: int) -> int:
    """``analyse_from_flags``: the type implied by accurate flags."""
    if _test(flags, 0):
        return IDENTITY_T
    if _test(flags, _TRANSLATION | _UNIFORM_SCALE | _GENERAL_SCALE):
        return NO_ROT_2D if (m[10] == 1 and m[14] == 0) else NO_ROT_3D
    if _test(flags, _3D):
        if m[8] == 0 and m[9] == 0 and m[2] == 0 and m[6] == 0 and m[10] == 1 and m[14] == 0:
            return T_2D
        return T_3D
    if (m[4] == 0 and m[12] == 0 and m[1] == 0 and m[13] == 0 and m[2] == 0 and m[6] == 0 and m[3] == 0
            and m[7] == 0 and m[11] == -1 and m[15] == 0):
        return PERSPECTIVE
    return GENERAL


def type_from_scratch(m: np.ndarray) -> int:
    """The type ``analyse_from_scratch`` assigns (its flags: :func:`.matrices._flags_from_scratch`)."""
    z = [bool(v == 0) for v in m]

    def zero(*i):
        return all(z[k] for k in i)

    if (m[0] == 1 and m[5] == 1 and m[10] == 1 and m[15] == 1
            and zero(4, 8, 12, 1, 9, 13, 2, 6, 14, 3, 7, 11)):
        return IDENTITY_T
    if zero(4, 8, 1, 9, 2, 6, 14, 3, 7, 11) and m[10] == 1 and m[15] == 1:
        return NO_ROT_2D
    if zero(8, 9, 2, 6, 14, 3, 7, 11) and m[10] == 1 and m[15] == 1:
        return T_2D
    if zero(4, 8, 1, 9, 2, 6, 3, 7, 11) and m[15] == 1:
        return NO_ROT_3D
    if zero(3, 7, 11) and m[15] == 1:
        return T_3D
    if zero(4, 12, 1, 13, 2, 6, 3, 7, 15) and m[11] == -1:
        return PERSPECTIVE
    return GENERAL


def _ident():
    return np.eye(4, dtype=F32).reshape(-1)


def _invert_general(m):
    """``util_invert_mat4x4``: Gauss-Jordan with partial pivoting, float32."""
    M = lambda r, c: F32(m[c * 4 + r])  # noqa: E731
    rows = []
    for r in range(4):
        row = [M(r, 0), M(r, 1), M(r, 2), M(r, 3)] + [F32(0)] * 4
        row[4 + r] = F32(1)
        rows.append(row)
    r0, r1, r2, r3 = rows
    # first pivot
    if abs(r3[0]) > abs(r2[0]):
        r3, r2 = r2, r3
    if abs(r2[0]) > abs(r1[0]):
        r2, r1 = r1, r2
    if abs(r1[0]) > abs(r0[0]):
        r1, r0 = r0, r1
    if r0[0] == 0:
        return None
    m1, m2, m3 = F32(r1[0] / r0[0]), F32(r2[0] / r0[0]), F32(r3[0] / r0[0])
    for j in range(1, 8):
        s = r0[j]
        if j < 4 or s != 0:
            r1[j] = F32(r1[j] - F32(m1 * s))
            r2[j] = F32(r2[j] - F32(m2 * s))
            r3[j] = F32(r3[j] - F32(m3 * s))
    if abs(r3[1]) > abs(r2[1]):
        r3, r2 = r2, r3
    if abs(r2[1]) > abs(r1[1]):
        r2, r1 = r1, r2
    if r1[1] == 0:
        return None
    m2, m3 = F32(r2[1] / r1[1]), F32(r3[1] / r1[1])
    for j in range(2, 8):
        s = r1[j]
        if j < 4 or s != 0:
            r2[j] = F32(r2[j] - F32(m2 * s))
            r3[j] = F32(r3[j] - F32(m3 * s))
    if abs(r3[2]) > abs(r2[2]):
        r3, r2 = r2, r3
    if r2[2] == 0:
        return None
    m3 = F32(r3[2] / r2[2])
    for j in range(3, 8):
        r3[j] = F32(r3[j] - F32(m3 * r2[j]))
    if r3[3] == 0:
        return None
    s = F32(F32(1) / r3[3])
    for j in range(4, 8):
        r3[j] = F32(r3[j] * s)
    m2 = r2[3]
    s = F32(F32(1) / r2[2])
    for j in range(4, 8):
        r2[j] = F32(s * F32(r2[j] - F32(r3[j] * m2)))
    m1 = r1[3]
    for j in range(4, 8):
        r1[j] = F32(r1[j] - F32(r3[j] * m1))
    m0 = r0[3]
    for j in range(4, 8):
        r0[j] = F32(r0[j] - F32(r3[j] * m0))
    m1 = r1[2]
    s = F32(F32(1) / r1[1])
    for j in range(4, 8):
        r1[j] = F32(s * F32(r1[j] - F32(r2[j] * m1)))
    m0 = r0[2]
    for j in range(4, 8):
        r0[j] = F32(r0[j] - F32(r2[j] * m0))
    m0 = r0[1]
    s = F32(F32(1) / r0[0])
    for j in range(4, 8):
        r0[j] = F32(s * F32(r0[j] - F32(r1[j] * m0)))
    out = np.zeros(16, F32)
    for r, row in enumerate((r0, r1, r2, r3)):
        for c in range(4):
            out[c * 4 + r] = row[4 + c]
    return out


def _translation_part(m, out):
    """``out[:3, 3] = -(in[:3, 3] . out rows)`` in the C order."""
    MI = lambda r, c: F32(m[c * 4 + r])  # noqa: E731
    MO = lambda r, c: F32(out[c * 4 + r])  # noqa: E731
    for r in range(3):
        v = F32(F32(F32(MI(0, 3) * MO(r, 0)) + F32(MI(1, 3) * MO(r, 1))) + F32(MI(2, 3) * MO(r, 2)))
        out[3 * 4 + r] = -v


def _invert_3d_general(m):
    MI = lambda r, c: F32(m[c * 4 + r])  # noqa: E731
    pos = neg = F32(0)
    for t in (F32(F32(MI(0, 0) * MI(1, 1)) * MI(2, 2)), F32(F32(MI(1, 0) * MI(2, 1)) * MI(0, 2)),
              F32(F32(MI(2, 0) * MI(0, 1)) * MI(1, 2)), F32(F32(-MI(2, 0) * MI(1, 1)) * MI(0, 2)),
              F32(F32(-MI(1, 0) * MI(0, 1)) * MI(2, 2)), F32(F32(-MI(0, 0) * MI(2, 1)) * MI(1, 2))):
        if t >= 0:
            pos = F32(pos + t)
        else:
            neg = F32(neg + t)
    det = F32(pos + neg)
    if abs(det) < F32(1e-25):  # a NaN determinant passes, as in C
        return None
    det = F32(F32(1) / det)
    out = _ident()

    def cof(a, b, c, d):
        return F32(F32(MI(*a) * MI(*b)) - F32(MI(*c) * MI(*d)))

    vals = {
        (0, 0): F32(cof((1, 1), (2, 2), (2, 1), (1, 2)) * det),
        (0, 1): F32(-cof((0, 1), (2, 2), (2, 1), (0, 2)) * det),
        (0, 2): F32(cof((0, 1), (1, 2), (1, 1), (0, 2)) * det),
        (1, 0): F32(-cof((1, 0), (2, 2), (2, 0), (1, 2)) * det),
        (1, 1): F32(cof((0, 0), (2, 2), (2, 0), (0, 2)) * det),
        (1, 2): F32(-cof((0, 0), (1, 2), (1, 0), (0, 2)) * det),
        (2, 0): F32(cof((1, 0), (2, 1), (2, 0), (1, 1)) * det),
        (2, 1): F32(-cof((0, 0), (2, 1), (2, 0), (0, 1)) * det),
        (2, 2): F32(cof((0, 0), (1, 1), (1, 0), (0, 1)) * det),
    }
    for (r, c), v in vals.items():
        out[c * 4 + r] = v
    _translation_part(m, out)
    return out


def _invert_3d(m, flags):
    if not _test(flags, _ANGLE_PRESERVING):
        return _invert_3d_general(m)
    MI = lambda r, c: F32(m[c * 4 + r])  # noqa: E731
    out = _ident()
    if flags & _UNIFORM_SCALE:
        scale = F32(F32(F32(MI(0, 0) * MI(0, 0)) + F32(MI(0, 1) * MI(0, 1))) + F32(MI(0, 2) * MI(0, 2)))
        if scale == 0:
            return None
        scale = F32(F32(1) / scale)
        for r in range(3):
            for c in range(3):
                out[c * 4 + r] = F32(scale * MI(c, r))
    elif flags & _ROTATION:
        for r in range(3):
            for c in range(3):
                out[c * 4 + r] = MI(c, r)
    else:
        out[12], out[13], out[14] = -MI(0, 3), -MI(1, 3), -MI(2, 3)
        return out
    if flags & _TRANSLATION:
        _translation_part(m, out)
    else:
        out[12] = out[13] = out[14] = 0
    return out


def _invert_no_rot(m, flags, dims):
    MI = lambda r, c: F32(m[c * 4 + r])  # noqa: E731
    if any(MI(i, i) == 0 for i in range(dims)):
        return None
    out = _ident()
    for i in range(dims):
        out[i * 5] = F32(F32(1) / MI(i, i))
    if flags & _TRANSLATION:
        for i in range(dims):
            out[12 + i] = -F32(MI(i, 3) * F32(out[i * 5]))
    return out


def invert(m: np.ndarray, mtype: int, flags: int):
    """``inv_mat_tab[type]``: the inverse, or None where Mesa's routine fails."""
    with np.errstate(all="ignore"):
        if mtype == IDENTITY_T:
            return _ident()
        if mtype in (GENERAL, PERSPECTIVE):
            return _invert_general(m)
        if mtype == NO_ROT_3D:
            return _invert_no_rot(m, flags, 3)
        if mtype == NO_ROT_2D:
            return _invert_no_rot(m, flags, 2)
        return _invert_3d(m, flags)
