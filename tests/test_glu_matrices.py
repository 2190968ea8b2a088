"""pygl_soft.GLU's matrix helpers against the system libGLU (libglu1-mesa 9.0.2) on Mesa.

Each case runs three times: libGLU through PyOpenGL on Mesa, pygl_soft's GLU
issuing its calls to Mesa (isolates GLU from the pipeline), and pygl_soft's
GLU on pygl_soft; the resulting matrices must be bit-identical.
"""
import ctypes
import math
import random

import numpy as np
import pytest

import pygl_soft
from pygl_soft.glu import _backend
from pygl_soft.glu import matrices as M

NAN, INF = math.nan, math.inf


@pytest.fixture
def glu(mesa_clean):
    """``(OpenGL.GL, OpenGL.GLU)`` on Mesa (GLU imported after the fixture turned error checks off)."""
    import OpenGL.GLU

    return mesa_clean, OpenGL.GLU


def _value(rnd):
    return rnd.choice([0.0, -0.0, 1.0, -1.0, 0.5, 1e-30, 1e30, 45.0, 90.0, 180.0, 360.0, NAN, INF, -INF,
                       rnd.uniform(-10, 10), rnd.uniform(-1000, 1000), rnd.uniform(0.01, 100)])


def _cases(n, seed):
    rnd = random.Random(seed)
    cases = []
    for _ in range(n):
        kind = rnd.choice(["persp", "look", "pick", "ortho"])
        args = [_value(rnd) for _ in range(9)]
        if kind == "look" and rnd.random() < 0.25:
            args[3:6] = args[0:3]  # eye == center
        if kind == "look" and rnd.random() < 0.25:
            args[6:9] = [args[3] - args[0], args[4] - args[1], args[5] - args[2]]  # up along the view
        vp = [rnd.randint(-4, 4), rnd.randint(-4, 4), rnd.randint(0, 900), rnd.randint(0, 700)]
        cases.append((kind, args, vp, rnd.choice([0x1700, 0x1701])))
    cases += [("persp", [0.0, 1.0, 1.0, 10.0], None, 0x1701), ("persp", [60.0, 0.0, 1.0, 10.0], None, 0x1701),
              ("persp", [60.0, 1.0, 5.0, 5.0], None, 0x1701), ("persp", [360.0, 1.5, 0.1, 100.0], None, 0x1701),
              ("look", [1, 2, 3, 1, 2, 3, 0, 1, 0], None, 0x1700), ("look", [0, 0, 5, 0, 0, 0, 0, 0, 1], None, 0x1700),
              ("pick", [10, 10, 0, 5], [0, 0, 64, 64], 0x1701), ("pick", [10, 10, 5, -1], [0, 0, 64, 64], 0x1701)]
    return cases


def _apply(lib, kind, args, vp):
    if kind == "persp":
        lib.gluPerspective(*args[:4])
    elif kind == "look":
        lib.gluLookAt(*args)
    elif kind == "ortho":
        lib.gluOrtho2D(*args[:4])
    else:
        lib.gluPickMatrix(*args[:4], vp)


def _run(g, lib, kind, args, vp, mode):
    g.glMatrixMode(mode)
    g.glLoadIdentity()
    g.glRotatef(17.0, 0.3, 0.5, 0.8)
    with _backend.use(g):
        _apply(lib, kind, args, vp)
    m = np.asarray(g.glGetFloatv(0x0BA6 if mode == 0x1700 else 0x0BA7), dtype=np.float32).copy()
    while g.glGetError():
        pass
    g.glLoadIdentity()
    return m


def _same(a, b, nan_sign_free):
    if np.array_equal(a.view(np.uint32), b.view(np.uint32)):
        return True
    # NaN payloads / signs of gluLookAt with non-finite input follow libGLU's compiled operand order
    return nan_sign_free and np.array_equal(np.isnan(a), np.isnan(b)) and \
        np.array_equal(np.nan_to_num(a).view(np.uint32), np.nan_to_num(b).view(np.uint32))


@pytest.mark.parametrize("seed", [1, 2])
def test_matrix_helpers_bit_identical(glu, soft, seed):
    gl, real = glu
    for kind, args, vp, mode in _cases(150, seed):
        theirs = _run(gl, real, kind, args, vp, mode)
        mine_on_mesa = _run(gl, M, kind, args, vp, mode)
        mine_on_soft = _run(soft, M, kind, args, vp, mode)
        loose = kind == "look" and not all(math.isfinite(v) for v in args)
        assert _same(theirs, mine_on_mesa, loose), (kind, args, vp)
        assert _same(theirs, mine_on_soft, loose), (kind, args, vp)


def test_project_unproject_same_doubles(glu):
    gl, real = glu
    rnd = random.Random(5)
    lib = ctypes.CDLL("libGLU.so.1")
    D = ctypes.c_double
    for _ in range(200):
        m = [rnd.uniform(-3, 3) for _ in range(16)]
        p = [rnd.uniform(-3, 3) for _ in range(16)]
        vp = [rnd.randint(-5, 5), rnd.randint(-5, 5), rnd.randint(1, 900), rnd.randint(1, 900)]
        o = [rnd.uniform(-5, 5) for _ in range(3)]
        assert real.gluProject(*o, m, p, vp) == M.gluProject(*o, m, p, vp)
        assert real.gluUnProject(*o, m, p, vp) == M.gluUnProject(*o, m, p, vp)
        # PyOpenGL 3.1.10's gluUnProject4 wrapper drops near/far (a TypeError): call libGLU directly
        out = [D() for _ in range(4)]
        rc = lib.gluUnProject4(*[D(v) for v in o], D(0.7), (D * 16)(*m), (D * 16)(*p), (ctypes.c_int * 4)(*vp),
                               D(0.1), D(0.9), *[ctypes.byref(v) for v in out])
        assert rc == 1
        assert tuple(v.value for v in out) == M.gluUnProject4(*o, 0.7, m, p, vp, 0.1, 0.9)


def test_project_failures_raise_like_pyopengl(glu):
    gl, real = glu
    singular = [0.0] * 16
    ident = [1.0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
    w_zero = ident[:15] + [0.0]
    for fn in ("gluUnProject",):
        with pytest.raises(ValueError):
            getattr(real, fn)(1, 2, 3, singular, ident, [0, 0, 64, 64])
        with pytest.raises(ValueError, match="Projection failed"):
            getattr(M, fn)(1, 2, 3, singular, ident, [0, 0, 64, 64])
    with pytest.raises(ValueError):
        real.gluProject(0, 0, 0, w_zero, ident, [0, 0, 64, 64])
    with pytest.raises(ValueError, match="Projection failed"):
        M.gluProject(0, 0, 0, w_zero, ident, [0, 0, 64, 64])


def test_project_defaults_read_current_state(glu, soft):
    gl, real = glu
    for g in (gl, soft):
        g.glMatrixMode(0x1701)
        g.glLoadIdentity()
        g.glFrustum(-1, 1, -0.75, 0.75, 1, 20)
        g.glMatrixMode(0x1700)
        g.glLoadIdentity()
        g.glTranslatef(0.25, -0.5, -4.0)
        g.glViewport(3, 5, 50, 40)
    expect = real.gluProject(0.3, 0.2, -1.0), real.gluUnProject(20.0, 17.5, 0.25)
    with _backend.use(gl):
        assert (M.gluProject(0.3, 0.2, -1.0), M.gluUnProject(20.0, 17.5, 0.25)) == expect
    assert (M.gluProject(0.3, 0.2, -1.0), M.gluUnProject(20.0, 17.5, 0.25)) == expect
    for g in (gl, soft):
        g.glViewport(0, 0, 64, 64)
        g.glLoadIdentity()
        g.glMatrixMode(0x1701)
        g.glLoadIdentity()
        g.glMatrixMode(0x1700)


def test_error_strings(glu):
    gl, real = glu
    codes = [0, 0x500, 0x501, 0x502, 0x503, 0x504, 0x505, 0x506, 0x507, 0x8031, 12345]
    codes += list(range(100899, 100906)) + list(range(100150, 100160)) + list(range(100250, 100290))
    for code in codes:
        assert M.gluErrorString(code) == real.gluErrorString(code), code


def test_namespace_reads_like_pyopengl():
    import pygl_soft.GLU as G

    for name in ("gluPerspective", "gluLookAt", "gluOrtho2D", "gluPickMatrix", "gluProject", "gluUnProject",
                 "gluErrorString", "gluScaleImage", "gluBuild1DMipmaps", "gluBuild2DMipmaps", "gluNewQuadric",
                 "gluDeleteQuadric", "gluQuadricTexture", "gluQuadricNormals", "gluQuadricOrientation",
                 "gluQuadricDrawStyle", "gluSphere", "gluCylinder", "gluDisk", "gluPartialDisk",
                 "GLU_FILL", "GLU_SMOOTH", "GLU_OUTSIDE", "GLU_INVALID_VALUE"):
        assert name in G.__all__ and hasattr(G, name), name
    assert pygl_soft.GLU.GLU_FILL == 100012


def test_glu_strings(glu):
    gl, real = glu
    for name in (100800, 100801, 5):
        assert M.gluGetString(name) == real.gluGetString(name)
    ext = b"GL_ARB_one GL_ARB_two_more"
    for name in (b"GL_ARB_one", b"GL_ARB_two", b"GL_ARB_two_more", b"GL_ARB"):
        assert M.gluCheckExtension(name, ext) == bool(real.gluCheckExtension(name, ext))
