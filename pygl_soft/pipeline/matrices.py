"""Mesa's fixed-function matrices: float32 arithmetic and the type flags.

Follows ``src/mesa/math/m_matrix.c`` (Mesa 22.3). A matrix is 16 float32
values, column-major (``m[col*4 + row]``), with Mesa's ``flags`` word. The
flags matter for the pixels only through the choice of product routine:
``matmul34`` (both operands "3D": bottom row forced to (0, 0, 0, 1), the
products with the bottom row skipped) or ``matmul4``. The two give the same
numbers except for signed zeros, which glGetFloatv shows.

Every product and sum is rounded to float32 separately, left to right
(``((a0*b0 + a1*b1) + a2*b2) + a3*b3``): Mesa's C code is compiled for
generic x86-64, without fused multiply-add.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import math

import numpy as np

F32 = np.float32

__all__ = ["Matrix", "matmul4", "matmul34", "IDENTITY", "FLAG_GENERAL", "FLAG_ROTATION", "FLAG_TRANSLATION",
           "FLAG_UNIFORM_SCALE", "FLAG_GENERAL_SCALE", "FLAG_GENERAL_3D", "FLAG_PERSPECTIVE", "FLAG_SINGULAR",
           "DIRTY_TYPE", "DIRTY_FLAGS", "DIRTY_INVERSE", "sinf", "cosf"]

# MAT_FLAG_* and MAT_DIRTY_* of m_matrix.c
FLAG_GENERAL, FLAG_ROTATION, FLAG_TRANSLATION = 0x1, 0x2, 0x4
FLAG_UNIFORM_SCALE, FLAG_GENERAL_SCALE, FLAG_GENERAL_3D = 0x8, 0x10, 0x20
FLAG_PERSPECTIVE, FLAG_SINGULAR = 0x40, 0x80
DIRTY_TYPE, DIRTY_FLAGS, DIRTY_INVERSE = 0x100, 0x200, 0x400
DIRTY = DIRTY_TYPE | DIRTY_FLAGS | DIRTY_INVERSE
FLAGS_GEOMETRY = 0xFF
FLAGS_3D = FLAG_ROTATION | FLAG_TRANSLATION | FLAG_UNIFORM_SCALE | FLAG_GENERAL_SCALE | FLAG_GENERAL_3D

IDENTITY = np.eye(4, dtype=F32).reshape(-1)
GENERAL_TYPE = 0  # MATRIX_GENERAL

_libm = ctypes.CDLL(ctypes.util.find_library("m") or "libm.so.6")
_libm.sinf.restype = _libm.cosf.restype = ctypes.c_float
_libm.sinf.argtypes = _libm.cosf.argtypes = [ctypes.c_float]


def sinf(x) -> np.float32:
    """glibc's ``sinf`` (what Mesa calls; not always correctly rounded)."""
    return F32(_libm.sinf(float(x)))


def cosf(x) -> np.float32:
    """glibc's ``cosf``."""
    return F32(_libm.cosf(float(x)))


def _test_flags(flags: int, allowed: int) -> bool:
    """``TEST_MAT_FLAGS``: every geometry flag set is within ``allowed``."""
    return (FLAGS_GEOMETRY & ~allowed & flags) == 0


def matmul4(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``matmul4``: the column-major product a * b, rounded after every operation."""
    A = a.reshape(4, 4).T  # A[row, col]
    B = b.reshape(4, 4).T
    with np.errstate(all="ignore"):
        p = A[:, 0:1] * B[0:1, :]
        for k in range(1, 4):
            p = p + A[:, k:k + 1] * B[k:k + 1, :]
    return np.ascontiguousarray(p.astype(F32).T).reshape(-1)


def matmul34(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``matmul34``: product of two matrices whose bottom row is (0, 0, 0, 1)."""
    A = a.reshape(4, 4).T
    B = b.reshape(4, 4).T
    with np.errstate(all="ignore"):
        p = A[:3, 0:1] * B[0:1, :]
        for k in range(1, 3):
            p = p + A[:3, k:k + 1] * B[k:k + 1, :]
        p[:, 3] = p[:, 3] + A[:3, 3]
    out = np.zeros((4, 4), F32)
    out[:3] = p
    out[3, 3] = 1
    return np.ascontiguousarray(out.T).reshape(-1)


class Matrix:
    """One ``GLmatrix``: 16 float32 values (column-major) and Mesa's flags.

    ``type`` and ``inv`` are Mesa's matrix type and inverse, valid after
    :meth:`analyse` (the inverse feeds normals and eye planes).
    """

    __slots__ = ("m", "flags", "type", "inv")

    def __init__(self, m=None, flags: int = 0, mtype: int = 1, inv=None):
        self.m = IDENTITY.copy() if m is None else np.asarray(m, F32).reshape(-1).copy()
        self.flags = int(flags)
        self.type = mtype  # MATRIX_IDENTITY for a new matrix (_math_matrix_ctr)
        self.inv = IDENTITY.copy() if inv is None else np.asarray(inv, F32).copy()

    def same_as(self, other: "Matrix") -> bool:
        """Bitwise equality of value, inverse, flags and type (``memcmp`` of two GLmatrix)."""
        return (self.flags == other.flags and self.type == other.type
                and np.array_equal(self.m.view(np.uint32), other.m.view(np.uint32))
                and np.array_equal(self.inv.view(np.uint32), other.inv.view(np.uint32)))

    def copy(self) -> "Matrix":
        """An independent copy (value, flags, type and inverse: ``_math_matrix_copy``)."""
        return Matrix(self.m, self.flags, self.type, self.inv)

    # -- products -----------------------------------------------------------
    def _multf(self, m: np.ndarray, flags: int) -> None:
        """``matrix_multf``: Top = Top * m, joining the flags."""
        self.flags |= flags | DIRTY_TYPE | DIRTY_INVERSE
        self.m = matmul34(self.m, m) if _test_flags(self.flags, FLAGS_3D) else matmul4(self.m, m)

    def mul_floats(self, m) -> None:
        """``_math_matrix_mul_floats`` (glMultMatrix): always the general product."""
        self.flags |= FLAG_GENERAL | DIRTY_TYPE | DIRTY_INVERSE | DIRTY_FLAGS
        self.m = matmul4(self.m, np.asarray(m, F32).reshape(-1))

    @staticmethod
    def product(a: "Matrix", b: "Matrix") -> "Matrix":
        """``_math_matrix_mul_matrix``: a * b with the joined flags."""
        flags = a.flags | b.flags | DIRTY_TYPE | DIRTY_INVERSE
        m = matmul34(a.m, b.m) if _test_flags(flags, FLAGS_3D) else matmul4(a.m, b.m)
        return Matrix(m, flags, GENERAL_TYPE)

    # -- loads --------------------------------------------------------------
    def set_identity(self) -> None:
        """``_math_matrix_set_identity``: the geometry flags survive (a Mesa quirk)."""
        self.m = IDENTITY.copy()
        self.inv = IDENTITY.copy()
        self.type = 1
        self.flags &= ~(DIRTY_FLAGS | DIRTY_TYPE | DIRTY_INVERSE)

    def loadf(self, m) -> None:
        """``_math_matrix_loadf``: flags become GENERAL and dirty."""
        self.m = np.asarray(m, F32).reshape(-1).copy()
        self.flags = FLAG_GENERAL | DIRTY

    # -- elementary transforms ----------------------------------------------
    def translate(self, x, y, z) -> None:
        """``_math_matrix_translate``: ``m[12+i] = m[i]*x + m[4+i]*y + m[8+i]*z + m[12+i]``."""
        x, y, z = F32(x), F32(y), F32(z)
        m = self.m
        with np.errstate(all="ignore"):
            m[12:16] = ((m[0:4] * x + m[4:8] * y) + m[8:12] * z) + m[12:16]
        self.flags |= FLAG_TRANSLATION | DIRTY_TYPE | DIRTY_INVERSE

    def scale(self, x, y, z) -> None:
        """``_math_matrix_scale``: columns 0-2 scaled in place."""
        x, y, z = F32(x), F32(y), F32(z)
        m = self.m
        with np.errstate(all="ignore"):
            m[0:4] *= x
            m[4:8] *= y
            m[8:12] *= z
            uniform = abs(F32(x - y)) < F32(1e-8) and abs(F32(x - z)) < F32(1e-8)
        self.flags |= (FLAG_UNIFORM_SCALE if uniform else FLAG_GENERAL_SCALE) | DIRTY_TYPE | DIRTY_INVERSE

    def rotate(self, angle, x, y, z) -> None:
        """``_math_matrix_rotate`` (angle in degrees, all float32).

        ``s = sinf(angle * M_PI / 180.0)``: the radians in double, cast to
        float for glibc's ``sinf`` / ``cosf``. Axis-aligned axes (two
        components exactly zero) get the exact elementary matrix; otherwise
        the axis is normalised (skipped when its length <= 1e-4).
        """
        angle, x, y, z = F32(angle), F32(x), F32(y), F32(z)
        rad = F32(float(angle) * math.pi / 180.0)
        s, c = sinf(rad), cosf(rad)
        M = np.eye(4, dtype=F32)  # M[row, col]
        optimized = False
        if x == 0:
            if y == 0:
                if z != 0:
                    optimized = True
                    M[0, 0] = c
                    M[1, 1] = c
                    M[0, 1], M[1, 0] = (s, -s) if z < 0 else (-s, s)
            elif z == 0:
                optimized = True
                M[0, 0] = c
                M[2, 2] = c
                M[0, 2], M[2, 0] = (-s, s) if y < 0 else (s, -s)
        elif y == 0 and z == 0:
            optimized = True
            M[1, 1] = c
            M[2, 2] = c
            M[1, 2], M[2, 1] = (s, -s) if x < 0 else (-s, s)
        if not optimized:
            with np.errstate(all="ignore"):
                mag = np.sqrt(F32(F32(x * x + y * y) + z * z))
                if mag <= F32(1.0e-4):
                    return
                x, y, z = F32(x / mag), F32(y / mag), F32(z / mag)
                xx, yy, zz = F32(x * x), F32(y * y), F32(z * z)
                xy, yz, zx = F32(x * y), F32(y * z), F32(z * x)
                xs, ys, zs = F32(x * s), F32(y * s), F32(z * s)
                one_c = F32(F32(1) - c)
                M[0, 0] = F32(one_c * xx) + c
                M[0, 1] = F32(one_c * xy) - zs
                M[0, 2] = F32(one_c * zx) + ys
                M[1, 0] = F32(one_c * xy) + zs
                M[1, 1] = F32(one_c * yy) + c
                M[1, 2] = F32(one_c * yz) - xs
                M[2, 0] = F32(one_c * zx) - ys
                M[2, 1] = F32(one_c * yz) + xs
                M[2, 2] = F32(one_c * zz) + c
        self._multf(np.ascontiguousarray(M.T).reshape(-1), FLAG_ROTATION)

    def frustum(self, left, right, bottom, top, nearval, farval) -> None:
        """``_math_matrix_frustum`` with float32 arguments and arithmetic."""
        l, r, b, t, n, f = (F32(v) for v in (left, right, bottom, top, nearval, farval))
        with np.errstate(all="ignore"):
            x = F32(F32(2) * n) / F32(r - l)
            y = F32(F32(2) * n) / F32(t - b)
            a = F32(r + l) / F32(r - l)
            bb = F32(t + b) / F32(t - b)
            c = F32(-F32(f + n)) / F32(f - n)
            d = F32(-F32(F32(F32(2) * f) * n)) / F32(f - n)
        M = np.zeros((4, 4), F32)
        M[0, 0], M[0, 2] = x, a
        M[1, 1], M[1, 2] = y, bb
        M[2, 2], M[2, 3] = c, d
        M[3, 2] = -1
        self._multf(np.ascontiguousarray(M.T).reshape(-1), FLAG_PERSPECTIVE)

    def ortho(self, left, right, bottom, top, nearval, farval) -> None:
        """``_math_matrix_ortho`` (``_math_float_ortho``) in float32."""
        l, r, b, t, n, f = (F32(v) for v in (left, right, bottom, top, nearval, farval))
        M = np.eye(4, dtype=F32)
        with np.errstate(all="ignore"):
            M[0, 0] = F32(2) / F32(r - l)
            M[0, 3] = F32(-F32(r + l)) / F32(r - l)
            M[1, 1] = F32(2) / F32(t - b)
            M[1, 3] = F32(-F32(t + b)) / F32(t - b)
            M[2, 2] = F32(-2) / F32(f - n)
            M[2, 3] = F32(-F32(f + n)) / F32(f - n)
        self._multf(np.ascontiguousarray(M.T).reshape(-1), FLAG_GENERAL_SCALE | FLAG_TRANSLATION)

    # -- analysis -----------------------------------------------------------
    def analyse(self) -> None:
        """``_math_matrix_analyse``: type, flags and inverse brought up to date.

        With ``DIRTY_FLAGS`` (after glLoadMatrix / glMultMatrix) the type and
        geometry flags are recomputed from the values
        (``analyse_from_scratch``), otherwise the type from the flags; then a
        dirty inverse is recomputed, a failure setting ``FLAG_SINGULAR``.
        """
        from . import inverse

        if self.flags & DIRTY_TYPE:
            if self.flags & DIRTY_FLAGS:
                self.flags = (self.flags & ~FLAGS_GEOMETRY) | _flags_from_scratch(self.m)
                self.type = inverse.type_from_scratch(self.m)
            else:
                self.type = inverse.type_from_flags(self.m, self.flags)
        if self.flags & DIRTY_INVERSE:
            inv = inverse.invert(self.m, self.type, self.flags)
            if inv is None:
                self.flags |= FLAG_SINGULAR
                self.inv = IDENTITY.copy()
            else:
                self.flags &= ~FLAG_SINGULAR
                self.inv = inv
            self.flags &= ~DIRTY_INVERSE
        self.flags &= ~(DIRTY_FLAGS | DIRTY_TYPE)


def _flags_from_scratch(m: np.ndarray) -> int:
    """The geometry flags ``analyse_from_scratch`` derives from the values."""
    m = np.asarray(m, F32)
    zero = [bool(v == 0) for v in m]
    one = {i: bool(m[i] == 1) for i in (0, 5, 10, 15)}
    flags = 0
    if not (zero[12] and zero[13] and zero[14]):
        flags |= FLAG_TRANSLATION

    def z(*idx):
        return all(zero[i] for i in idx)

    def o(*idx):
        return all(one[i] for i in idx)

    eps2 = F32(1e-6) * F32(1e-6)

    def sq(v):
        return F32(F32(v) * F32(v))

    with np.errstate(all="ignore"):
        if o(0, 5, 10, 15) and z(4, 8, 12, 1, 9, 13, 2, 6, 14, 3, 7, 11):
            pass  # identity
        elif z(4, 8, 1, 9, 2, 6, 14, 3, 7, 11) and o(10, 15):  # MASK_2D_NO_ROT
            if not o(0, 5):
                flags |= FLAG_GENERAL_SCALE
        elif z(8, 9, 2, 6, 14, 3, 7, 11) and o(10, 15):  # MASK_2D
            mm = F32(m[0] * m[0] + m[1] * m[1])
            m4m4 = F32(m[4] * m[4] + m[5] * m[5])
            mm4 = F32(m[0] * m[4] + m[1] * m[5])
            if sq(mm - 1) > eps2 or sq(m4m4 - 1) > eps2:
                flags |= FLAG_GENERAL_SCALE
            flags |= FLAG_GENERAL_3D if sq(mm4) > eps2 else FLAG_ROTATION
        elif z(4, 8, 1, 9, 2, 6, 3, 7, 11) and o(15):  # MASK_3D_NO_ROT
            if sq(m[0] - m[5]) < eps2 and sq(m[0] - m[10]) < eps2:
                if sq(m[0] - F32(1)) > eps2:
                    flags |= FLAG_UNIFORM_SCALE
            else:
                flags |= FLAG_GENERAL_SCALE
        elif z(3, 7, 11) and o(15):  # MASK_3D
            def dot3(i, j):
                return F32(F32(F32(m[i] * m[j]) + F32(m[i + 1] * m[j + 1])) + F32(m[i + 2] * m[j + 2]))
            c1, c2, c3, d1 = dot3(0, 0), dot3(4, 4), dot3(8, 8), dot3(0, 4)
            if sq(c1 - c2) < eps2 and sq(c1 - c3) < eps2:
                if sq(c1 - F32(1)) > eps2:
                    flags |= FLAG_UNIFORM_SCALE
            else:
                flags |= FLAG_GENERAL_SCALE
            if sq(d1) < eps2:
                cp = np.array([m[1] * m[6] - m[2] * m[5], m[2] * m[4] - m[0] * m[6], m[0] * m[5] - m[1] * m[4]],
                              F32)
                cp = (cp - m[8:11]).astype(F32)
                ln = F32(F32(F32(cp[0] * cp[0]) + F32(cp[1] * cp[1])) + F32(cp[2] * cp[2]))
                flags |= FLAG_ROTATION if ln < eps2 else FLAG_GENERAL_3D
            else:
                flags |= FLAG_GENERAL_3D
        else:
            flags |= FLAG_GENERAL  # perspective or general
    return flags
