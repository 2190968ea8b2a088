"""Matrix helpers of GLU: gluPerspective, gluLookAt, gluOrtho2D, gluPickMatrix,
gluProject, gluUnProject(4), and gluErrorString.

Each one computes in the precision libGLU uses (SGI's reference GLU,
``src/libutil/project.c`` / ``error.c``, libglu1-mesa 9.0.2 on x86-64: SSE
arithmetic, no FMA contraction, libm ``sin``/``cos`` in double), then issues
the same GL calls libGLU issues, so the matrix stack ends bit-identical:

- gluPerspective builds the matrix in double and calls ``glMultMatrixd``;
- gluLookAt works in *float* (its vectors are ``float[3]``), calls
  ``glMultMatrixf`` then ``glTranslated(-eye)``;
- gluOrtho2D is ``glOrtho(l, r, b, t, -1, 1)``;
- gluPickMatrix computes in double and calls ``glTranslatef`` / ``glScalef``;
- gluProject / gluUnProject are pure double arithmetic, evaluated in
  libGLU's term order (the cofactor inverse contributed for Mesa bug #6748).

Python floats are IEEE doubles and evaluate ``a*b*c - d*e*f`` left to right
as C does; float steps are done on ``numpy.float32`` scalars.
"""
from __future__ import annotations

import math

import numpy as np

from . import _backend, _libm
from .constants import (GLU_INCOMPATIBLE_GL_VERSION, GLU_INVALID_ENUM, GLU_INVALID_OPERATION,
                        GLU_INVALID_VALUE, GLU_OUT_OF_MEMORY)

__all__ = ["gluPerspective", "gluLookAt", "gluOrtho2D", "gluPickMatrix", "gluProject", "gluUnProject",
           "gluUnProject4", "gluErrorString", "gluGetString", "gluCheckExtension"]

F32 = np.float32
_PI = 3.14159265358979323846  # project.c __glPi


def gluOrtho2D(left, right, bottom, top):
    """Multiply the current matrix by a 2-D orthographic projection (``glOrtho`` with z in [-1, 1])."""
    _backend.gl().glOrtho(float(left), float(right), float(bottom), float(top), -1.0, 1.0)


def gluPerspective(fovy, aspect, zNear, zFar):
    """Multiply the current matrix by a perspective projection.

    As libGLU, nothing happens when ``zFar == zNear``, ``sin(fovy/2) == 0``
    or ``aspect == 0`` (NaN arguments pass those tests and give NaN entries).
    """
    fovy, aspect, zNear, zFar = float(fovy), float(aspect), float(zNear), float(zFar)
    radians = fovy / 2 * _PI / 180
    delta_z = zFar - zNear
    sine = _libm.sin(radians)
    if delta_z == 0 or sine == 0 or aspect == 0:
        return
    cotangent = _libm.cos(radians) / sine
    m = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]
    m[0] = cotangent / aspect
    m[5] = cotangent
    m[10] = -(zFar + zNear) / delta_z
    m[11] = -1.0
    m[14] = -2 * zNear * zFar / delta_z
    m[15] = 0.0
    _backend.gl().glMultMatrixd(m)


def _normalize(v: list) -> None:
    """project.c normalize(): in float, left alone when the length is 0."""
    r = F32(np.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]))
    if r == 0.0:
        return
    for i in range(3):
        v[i] = v[i] / r


def _cross(a: list, b: list) -> list:
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def gluLookAt(eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ):
    """Multiply the current matrix by a viewing transform (libGLU: float vectors).

    ``eye == center`` leaves ``forward`` zero (normalize skips it) and an ``up``
    parallel to the view direction gives a zero side vector: the matrix is then
    degenerate exactly as libGLU's.
    """
    eye = [float(eyeX), float(eyeY), float(eyeZ)]
    center = [float(centerX), float(centerY), float(centerZ)]
    with np.errstate(all="ignore"):
        # the differences are taken in double, then stored into float[3]
        forward = [F32(center[i] - eye[i]) for i in range(3)]
        up = [F32(upX), F32(upY), F32(upZ)]
        _normalize(forward)
        side = _cross(forward, up)
        _normalize(side)
        up = _cross(side, forward)
        m = [F32(0.0)] * 16
        m[15] = F32(1.0)
        m[0], m[4], m[8] = side
        m[1], m[5], m[9] = up
        m[2], m[6], m[10] = -forward[0], -forward[1], -forward[2]
    g = _backend.gl()
    g.glMultMatrixf(np.array(m, dtype=F32))
    g.glTranslated(-eye[0], -eye[1], -eye[2])


def gluPickMatrix(x, y, delX, delY, viewport=None):
    """Restrict drawing to a ``delX`` x ``delY`` region around window point (x, y).

    ``viewport`` defaults to the current GL_VIEWPORT (PyOpenGL requires it;
    the default is a convenience). Non-positive deltas change nothing.
    """
    x, y, delX, delY = float(x), float(y), float(delX), float(delY)
    if viewport is None:
        viewport = _backend.gl().glGetIntegerv(0x0BA2)  # GL_VIEWPORT
    vp = [int(v) for v in np.asarray(viewport).reshape(-1)[:4]]
    if delX <= 0 or delY <= 0:
        return
    g = _backend.gl()
    # double expressions, converted to float by glTranslatef/glScalef's prototypes
    with np.errstate(over="ignore"):
        tx, ty = F32((vp[2] - 2 * (x - vp[0])) / delX), F32((vp[3] - 2 * (y - vp[1])) / delY)
        sx, sy = F32(vp[2] / delX), F32(vp[3] / delY)
    g.glTranslatef(float(tx), float(ty), 0.0)
    g.glScalef(float(sx), float(sy), 1.0)


def _matrix16(m, name: str) -> list:
    a = np.asarray(m, dtype=np.float64).reshape(-1)
    if a.size < 16:
        raise ValueError(f"{name}: a matrix needs 16 values, got {a.size}")
    return [float(v) for v in a[:16]]


def _defaults(model, proj, view):
    """PyOpenGL's defaults: the current modelview, projection and viewport."""
    g = _backend.gl()
    if model is None:
        model = g.glGetDoublev(0x0BA6)  # GL_MODELVIEW_MATRIX
    if proj is None:
        proj = g.glGetDoublev(0x0BA7)  # GL_PROJECTION_MATRIX
    if view is None:
        view = g.glGetIntegerv(0x0BA2)  # GL_VIEWPORT
    vp = [int(v) for v in np.asarray(view).reshape(-1)[:4]]
    if len(vp) < 4:
        raise ValueError("a viewport needs 4 values")
    return _matrix16(model, "model"), _matrix16(proj, "proj"), vp


def _mult_vec(m: list, v: list) -> list:
    """project.c __gluMultMatrixVecd: out[i] = sum_k in[k] * m[k*4+i], left to right."""
    return [v[0] * m[i] + v[1] * m[4 + i] + v[2] * m[8 + i] + v[3] * m[12 + i] for i in range(4)]


def _mult_matrices(a: list, b: list) -> list:
    """project.c __gluMultMatricesd: r[i*4+j] = sum_k a[i*4+k] * b[k*4+j]."""
    return [a[i * 4] * b[j] + a[i * 4 + 1] * b[4 + j] + a[i * 4 + 2] * b[8 + j] + a[i * 4 + 3] * b[12 + j]
            for i in range(4) for j in range(4)]


def _invert(m: list):
    """The cofactor inverse of project.c (__gluInvertMatrixd), in its term order; None if singular."""
    inv = [0.0] * 16
    inv[0] = (m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15]
              + m[9] * m[7] * m[14] + m[13] * m[6] * m[11] - m[13] * m[7] * m[10])
    inv[4] = (-m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15]
              - m[8] * m[7] * m[14] - m[12] * m[6] * m[11] + m[12] * m[7] * m[10])
    inv[8] = (m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15]
              + m[8] * m[7] * m[13] + m[12] * m[5] * m[11] - m[12] * m[7] * m[9])
    inv[12] = (-m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14]
               - m[8] * m[6] * m[13] - m[12] * m[5] * m[10] + m[12] * m[6] * m[9])
    inv[1] = (-m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15]
              - m[9] * m[3] * m[14] - m[13] * m[2] * m[11] + m[13] * m[3] * m[10])
    inv[5] = (m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15]
              + m[8] * m[3] * m[14] + m[12] * m[2] * m[11] - m[12] * m[3] * m[10])
    inv[9] = (-m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15]
              - m[8] * m[3] * m[13] - m[12] * m[1] * m[11] + m[12] * m[3] * m[9])
    inv[13] = (m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14]
               + m[8] * m[2] * m[13] + m[12] * m[1] * m[10] - m[12] * m[2] * m[9])
    inv[2] = (m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15]
              + m[5] * m[3] * m[14] + m[13] * m[2] * m[7] - m[13] * m[3] * m[6])
    inv[6] = (-m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15]
              - m[4] * m[3] * m[14] - m[12] * m[2] * m[7] + m[12] * m[3] * m[6])
    inv[10] = (m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15]
               + m[4] * m[3] * m[13] + m[12] * m[1] * m[7] - m[12] * m[3] * m[5])
    inv[14] = (-m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14]
               - m[4] * m[2] * m[13] - m[12] * m[1] * m[6] + m[12] * m[2] * m[5])
    inv[3] = (-m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11]
              - m[5] * m[3] * m[10] - m[9] * m[2] * m[7] + m[9] * m[3] * m[6])
    inv[7] = (m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11]
              + m[4] * m[3] * m[10] + m[8] * m[2] * m[7] - m[8] * m[3] * m[6])
    inv[11] = (-m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11]
               - m[4] * m[3] * m[9] - m[8] * m[1] * m[7] + m[8] * m[3] * m[5])
    inv[15] = (m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10]
               + m[4] * m[2] * m[9] + m[8] * m[1] * m[6] - m[8] * m[2] * m[5])
    det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12]
    if det == 0:
        return None
    det = 1.0 / det
    return [v * det for v in inv]


def _fail():
    # PyOpenGL's wrappers (OpenGL/GLU/projection.py) raise this when libGLU answers GL_FALSE
    raise ValueError("Projection failed!")


def gluProject(objX, objY, objZ, model=None, proj=None, view=None):
    """Map object coordinates to window coordinates; returns ``(winX, winY, winZ)``.

    The matrices and viewport default to the current ones, as in PyOpenGL.
    Raises ``ValueError("Projection failed!")`` when the clip w is 0.
    """
    m, p, vp = _defaults(model, proj, view)
    with np.errstate(all="ignore"):
        v = _mult_vec(p, _mult_vec(m, [float(objX), float(objY), float(objZ), 1.0]))
    if v[3] == 0.0:
        _fail()
    x, y, z = v[0] / v[3], v[1] / v[3], v[2] / v[3]
    x, y, z = x * 0.5 + 0.5, y * 0.5 + 0.5, z * 0.5 + 0.5
    return x * vp[2] + vp[0], y * vp[3] + vp[1], z


def _unproject(win, m, p, vp, near=None, far=None):
    final = _invert(_mult_matrices(m, p))
    if final is None:
        _fail()
    v = list(win)
    v[0] = (v[0] - vp[0]) / vp[2] if vp[2] else _div0(v[0] - vp[0])
    v[1] = (v[1] - vp[1]) / vp[3] if vp[3] else _div0(v[1] - vp[1])
    if near is not None:
        d = far - near
        v[2] = (v[2] - near) / d if d else _div0(v[2] - near)
    v[0], v[1], v[2] = v[0] * 2 - 1, v[1] * 2 - 1, v[2] * 2 - 1
    out = _mult_vec(final, v)
    if out[3] == 0.0:
        _fail()
    return out


def _div0(num: float) -> float:
    """C's ``num / 0`` for doubles (IEEE: signed infinity, NaN for 0/0)."""
    return math.nan if num == 0 or math.isnan(num) else math.copysign(math.inf, num)


def gluUnProject(winX, winY, winZ, model=None, proj=None, view=None):
    """Map window coordinates back to object coordinates; returns ``(objX, objY, objZ)``.

    Raises ``ValueError("Projection failed!")`` for a singular matrix or w == 0.
    """
    m, p, vp = _defaults(model, proj, view)
    out = _unproject([float(winX), float(winY), float(winZ), 1.0], m, p, vp)
    return out[0] / out[3], out[1] / out[3], out[2] / out[3]


def gluUnProject4(winX, winY, winZ, clipW, model=None, proj=None, view=None, near=0.0, far=1.0):
    """gluUnProject with a clip w and a depth range; returns ``(objX, objY, objZ, objW)``."""
    m, p, vp = _defaults(model, proj, view)
    out = _unproject([float(winX), float(winY), float(winZ), float(clipW)], m, p, vp, float(near), float(far))
    return tuple(out)


#: gluErrorString's table (measured from libGLU.so.1 9.0.2 through ctypes):
#: the GL errors, the GLU errors, and the tessellator / NURBS messages.
_ERROR_STRINGS = {
    0: b"no error", 0x0500: b"invalid enumerant", 0x0501: b"invalid value", 0x0502: b"invalid operation",
    0x0503: b"stack overflow", 0x0504: b"stack underflow", 0x0505: b"out of memory",
    0x0506: b"invalid framebuffer operation", 0x8031: b"table too large",
    GLU_INVALID_ENUM: b"invalid enumerant", GLU_INVALID_VALUE: b"invalid value",
    GLU_OUT_OF_MEMORY: b"out of memory", GLU_INCOMPATIBLE_GL_VERSION: b"incompatible gl version",
    GLU_INVALID_OPERATION: b"invalid operation",
    100151: b"gluTessBeginPolygon() must precede a gluTessEndPolygon()",
    100152: b"gluTessBeginContour() must precede a gluTessEndContour()",
    100153: b"gluTessEndPolygon() must follow a gluTessBeginPolygon()",
    100154: b"gluTessEndContour() must follow a gluTessBeginContour()",
    100155: b"a coordinate is too large", 100156: b"need combine callback",
}
_NURBS_STRINGS = (
    b"spline order un-supported", b"too few knots", b"valid knot range is empty",
    b"decreasing knot sequence knot", b"knot multiplicity greater than order of spline",
    b"gluEndCurve() must follow gluBeginCurve()", b"gluBeginCurve() must precede gluEndCurve()",
    b"missing or extra geometric data", b"can't draw piecewise linear trimming curves",
    b"missing or extra domain data", b"missing or extra domain data",
    b"gluEndTrim() must precede gluEndSurface()", b"gluBeginSurface() must precede gluEndSurface()",
    b"curve of improper type passed as trim curve", b"gluBeginSurface() must precede gluBeginTrim()",
    b"gluEndTrim() must follow gluBeginTrim()", b"gluBeginTrim() must precede gluEndTrim()",
    b"invalid or missing trim curve", b"gluBeginTrim() must precede gluPwlCurve()",
    b"piecewise linear trimming curve referenced twice",
    b"piecewise linear trimming curve and nurbs curve mixed", b"improper usage of trim data type",
    b"nurbs curve referenced twice", b"nurbs curve and piecewise linear trimming curve mixed",
    b"nurbs surface referenced twice", b"invalid property", b"gluEndSurface() must follow gluBeginSurface()",
    b"intersecting or misoriented trim curves", b"intersecting trim curves", b"UNUSED",
    b"unconnected trim curves", b"unknown knot error", b"negative vertex count encountered",
    b"negative byte-stride encounteed", b"unknown type descriptor", b"null control point reference",
    b"duplicate point on piecewise linear trimming curve",
)
_ERROR_STRINGS.update({100251 + i: s for i, s in enumerate(_NURBS_STRINGS)})


def gluErrorString(error):
    """The message for a GL or GLU error code, as bytes (PyOpenGL's ``c_char_p``); None if unknown."""
    return _ERROR_STRINGS.get(int(error))


#: gluGetString's answers (measured from libGLU.so.1 9.0.2)
_GLU_STRINGS = {100800: b"1.3", 100801: b"GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess "}


def gluGetString(name):
    """GLU_VERSION or GLU_EXTENSIONS as bytes; None for another name."""
    return _GLU_STRINGS.get(int(name))


def gluCheckExtension(extName, extString):
    """Whether ``extName`` is one of the space-separated names of ``extString`` (GLU 1.3)."""
    def as_bytes(v):
        return v if isinstance(v, bytes) else str(v).encode("latin-1")
    return bool(extString) and as_bytes(extName) in as_bytes(extString).split()
