"""pygl_soft.GLU's quadrics against libGLU 9.0.2 (quad.c) on Mesa.

GL feedback mode returns every vertex Mesa receives as floats, so three
feedback passes recover exactly what a quadric emitted: the texture
coordinates (texgen off), the normals (GL_NORMAL_MAP texgen with an identity
modelview) and the object positions (GL_OBJECT_LINEAR texgen with the unit
planes), together with the order and the primitive structure. libGLU's
quadric and pygl_soft's, issuing its calls to the same Mesa context, must
give identical feedback streams. The pixel tests then draw with pygl_soft's
GLU on pygl_soft, and its call log replayed on Mesa, against libGLU on Mesa.
"""
import ctypes
import random

import numpy as np
import pytest

import pygl_soft
from pygl_soft.glu import _backend
from pygl_soft.glu import quadrics as Q
from pygl_soft.glu.constants import (GLU_FILL, GLU_FLAT, GLU_INSIDE, GLU_INVALID_ENUM, GLU_INVALID_VALUE,
                                     GLU_LINE, GLU_NONE, GLU_OUTSIDE, GLU_POINT, GLU_SILHOUETTE, GLU_SMOOTH)

GL_S, GL_T, GL_R, GL_Q = 0x2000, 0x2001, 0x2002, 0x2003
GEN = {GL_S: 0x0C60, GL_T: 0x0C61, GL_R: 0x0C62, GL_Q: 0x0C63}
N_FLOATS = 1 << 20


@pytest.fixture(scope="module")
def glu(mesa):
    """A fresh Mesa context with a window (drawing, hence feedback, needs one) and OpenGL.GLU."""
    from pygl_soft.reference import fresh_mesa

    gl = fresh_mesa(64, 64)
    import OpenGL.GLU

    return gl, OpenGL.GLU


def _feedback(gl, draw):
    from OpenGL.raw.GL.VERSION.GL_1_0 import glFeedbackBuffer, glRenderMode

    buf = (ctypes.c_float * N_FLOATS)()
    glFeedbackBuffer(N_FLOATS, 0x0602, buf)  # GL_4D_COLOR_TEXTURE
    glRenderMode(0x1C01)  # GL_FEEDBACK
    draw()
    n = glRenderMode(0x1C00)  # GL_RENDER
    assert n >= 0, "feedback buffer overflow"
    return np.frombuffer(buf, np.float32, n).copy()


def _texgen(gl, mode):
    for coord in (GL_S, GL_T, GL_R, GL_Q):
        if mode is None:
            gl.glDisable(GEN[coord])
            continue
        if mode == "normal" and coord == GL_Q:
            gl.glDisable(GEN[coord])
            continue
        gl.glTexGeni(coord, 0x2500, 0x8511 if mode == "normal" else 0x2401)  # NORMAL_MAP / OBJECT_LINEAR
        if mode == "object":
            plane = [0.0, 0.0, 0.0, 0.0]
            plane["STRQ".index("STRQ"[coord - GL_S])] = 1.0
            gl.glTexGenfv(coord, 0x2501, plane)  # GL_OBJECT_PLANE
        gl.glEnable(GEN[coord])


def _streams(gl, draw):
    """The three feedback passes (raw texcoords, normals, positions) of one draw."""
    gl.glMatrixMode(0x1701)
    gl.glLoadIdentity()
    gl.glOrtho(-8, 8, -8, 8, -8, 8)
    gl.glMatrixMode(0x1700)
    gl.glLoadIdentity()
    gl.glNormal3f(0.25, 0.5, 0.75)
    gl.glTexCoord4f(0.125, 0.375, 0.0, 1.0)
    out = []
    for mode in (None, "normal", "object"):
        _texgen(gl, mode)
        out.append(_feedback(gl, draw))
    _texgen(gl, None)
    return out


def _setup(lib, quad, normals, texture, orientation, style):
    lib.gluQuadricNormals(quad, normals)
    lib.gluQuadricTexture(quad, texture)
    lib.gluQuadricOrientation(quad, orientation)
    lib.gluQuadricDrawStyle(quad, style)


SHAPES = {
    "sphere": ("gluSphere", (1.25, 9, 5)),
    "cylinder": ("gluCylinder", (1.0, 0.4, 2.5, 7, 3)),
    "cone": ("gluCylinder", (0.8, 0.0, 1.5, 5, 2)),
    "disk": ("gluDisk", (0.5, 2.0, 8, 3)),
    "fan_disk": ("gluDisk", (0.0, 1.5, 6, 2)),
    "partial": ("gluPartialDisk", (0.3, 1.7, 7, 2, 30.0, -135.0)),
}


def _undefined(shape, normals, style):
    """libGLU reads unfilled normal caches there (FLAT with GLU_POINT / GLU_SILHOUETTE)."""
    return shape in ("sphere", "cylinder", "cone") and normals == GLU_FLAT and style in (GLU_POINT, GLU_SILHOUETTE)


def _compare(gl, real, fn, args, state):
    q_real = real.gluNewQuadric()
    _setup(real, q_real, *state)
    theirs = _streams(gl, lambda: getattr(real, fn)(q_real, *args))
    real.gluDeleteQuadric(q_real)
    q_mine = Q.gluNewQuadric()
    _setup(Q, q_mine, *state)

    def draw():
        with _backend.use(gl):
            getattr(Q, fn)(q_mine, *args)
    mine = _streams(gl, draw)
    assert gl.glGetError() == 0
    assert theirs[0].size > 0
    for pass_name, a, b in zip(("texcoords", "normals", "positions"), theirs, mine):
        assert a.size == b.size and np.array_equal(a.view(np.uint32), b.view(np.uint32)), (fn, args, state, pass_name)


COMBOS = [(shape, n, t, o, s) for shape in SHAPES for n in (GLU_NONE, GLU_FLAT, GLU_SMOOTH) for t in (False, True)
          for o in (GLU_OUTSIDE, GLU_INSIDE) for s in (GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT)
          if not _undefined(shape, n, s)]


@pytest.mark.parametrize("shape", list(SHAPES))
def test_every_state_combination(glu, shape):
    gl, real = glu
    fn, args = SHAPES[shape]
    for _, n, t, o, s in (c for c in COMBOS if c[0] == shape):
        _compare(gl, real, fn, args, (n, t, o, s))


def test_random_parameters(glu):
    gl, real = glu
    rnd = random.Random(4)
    for _ in range(60):
        shape = rnd.choice(["sphere", "cylinder", "disk", "partial"])
        slices, stacks = rnd.choice([2, 3, 4, 5, 7, 8, 12, 16, 33, 250]), rnd.choice([1, 2, 3, 4, 6, 9])
        if shape == "sphere":
            fn, args = "gluSphere", (rnd.uniform(0, 4), slices, min(stacks, slices))
        elif shape == "cylinder":
            fn, args = "gluCylinder", (rnd.choice([0.0, rnd.uniform(0, 3)]), rnd.choice([0.0, rnd.uniform(0, 3)]),
                                       rnd.uniform(0, 4), slices, stacks)
        else:
            outer = rnd.uniform(0.1, 3)
            inner = rnd.choice([0.0, outer, outer * rnd.random()])
            fn, args = "gluDisk", (inner, outer, slices, stacks)
            if shape == "partial":
                fn, args = "gluPartialDisk", args + (rnd.uniform(-400, 400),
                                                     rnd.choice([360.0, -90.0, 400.0, -400.0, rnd.uniform(-400, 400)]))
        n = rnd.choice([GLU_NONE, GLU_FLAT, GLU_SMOOTH])
        s = rnd.choice([GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT])
        if fn in ("gluSphere", "gluCylinder") and _undefined("sphere", n, s):
            n = GLU_SMOOTH
        _compare(gl, real, fn, args, (n, rnd.random() < 0.5, rnd.choice([GLU_OUTSIDE, GLU_INSIDE]), s))


def test_errors_go_to_the_callback_and_draw_nothing(glu, soft):
    gl, real = glu
    ctx = pygl_soft.core.entry.current_context()
    bad = [("gluSphere", (1.0, 1, 4)), ("gluSphere", (-1.0, 8, 4)), ("gluCylinder", (1.0, 1.0, 0.0, 8, 2)),
           ("gluCylinder", (1.0, -1.0, 2.0, 8, 2)), ("gluDisk", (2.0, 1.0, 8, 2)),
           ("gluPartialDisk", (0.0, 0.0, 8, 2, 0.0, 90.0)), ("gluDisk", (0.0, 1.0, 8, 0))]
    for fn, args in bad:
        got, theirs = [], []
        q = Q.gluNewQuadric()
        Q.gluQuadricCallback(q, 100103, got.append)
        before = len(ctx.call_log)
        getattr(Q, fn)(q, *args)
        assert len(ctx.call_log) == before
        # PyOpenGL 3.1.10's gluQuadricCallback fails on gluNewQuadric's pointer: use ctypes
        lib = ctypes.CDLL("libGLU.so.1")
        lib.gluNewQuadric.restype = ctypes.c_void_p
        rq = ctypes.c_void_p(lib.gluNewQuadric())
        callback = ctypes.CFUNCTYPE(None, ctypes.c_uint)(theirs.append)
        lib.gluQuadricCallback(rq, 100103, callback)
        D = ctypes.c_double
        getattr(lib, fn)(rq, *[D(v) if isinstance(v, float) else v for v in args])
        lib.gluDeleteQuadric(rq)
        assert got == [GLU_INVALID_VALUE] and [int(v) for v in theirs] == got, (fn, args)
    q = Q.gluNewQuadric()
    got = []
    Q.gluQuadricCallback(q, 100103, got.append)
    Q.gluQuadricNormals(q, 5)
    Q.gluQuadricDrawStyle(q, 5)
    Q.gluQuadricOrientation(q, 5)
    assert got == [GLU_INVALID_ENUM] * 3
    assert (q.normals, q.drawStyle, q.orientation) == (GLU_SMOOTH, GLU_FILL, GLU_OUTSIDE)


# --------------------------------------------------------------------------
# pixels: pygl_soft's GLU on pygl_soft (and replayed on Mesa) vs libGLU on Mesa

SIZE = 48


def _scene(g, glu_lib, variant):
    """A textured quadric scene through GLU only: projection, view, mipmaps, quadric."""
    g.glViewport(0, 0, SIZE, SIZE)
    g.glClearColor(0.1, 0.2, 0.3, 1.0)
    g.glClear(0x4000 | 0x0100)
    g.glEnable(0x0B71)  # GL_DEPTH_TEST
    g.glMatrixMode(0x1701)
    g.glLoadIdentity()
    glu_lib.gluPerspective(50.0, 1.0, 0.5, 20.0)
    g.glMatrixMode(0x1700)
    g.glLoadIdentity()
    glu_lib.gluLookAt(0.7, 1.9, 4.2, 0.0, 0.1, 0.0, 0.0, 1.0, 0.0)
    tex = g.glGenTextures(1)
    g.glBindTexture(0x0DE1, tex)
    yy, xx = np.mgrid[0:20, 0:27]
    image = np.stack([(xx * 9) % 256, (yy * 13) % 256, ((xx ^ yy) & 4) * 60, np.full_like(xx, 255)], -1)
    g.glPixelStorei(0x0CF5, 1)
    glu_lib.gluBuild2DMipmaps(0x0DE1, 0x1907, 27, 20, 0x1908, 0x1401, image.astype(np.uint8).tobytes())
    g.glTexParameteri(0x0DE1, 0x2801, 0x2703)  # LINEAR_MIPMAP_LINEAR
    g.glTexParameteri(0x0DE1, 0x2800, 0x2601)
    g.glEnable(0x0DE1)
    q = glu_lib.gluNewQuadric()
    glu_lib.gluQuadricTexture(q, True)
    glu_lib.gluQuadricOrientation(q, GLU_OUTSIDE if variant != "inside" else GLU_INSIDE)
    if variant == "lines":
        glu_lib.gluQuadricDrawStyle(q, GLU_LINE)
    glu_lib.gluSphere(q, 1.2, 14, 9)
    g.glTranslatef(0.0, -1.3, 0.0)
    g.glRotatef(-90.0, 1.0, 0.0, 0.0)
    glu_lib.gluCylinder(q, 1.4, 0.6, 0.9, 11, 3)
    glu_lib.gluPartialDisk(q, 0.2, 1.9, 13, 2, 20.0, 250.0)
    glu_lib.gluDeleteQuadric(q)
    return np.frombuffer(bytes(g.glReadPixels(0, 0, SIZE, SIZE, 0x1908, 0x1401)), np.uint8).copy()


@pytest.mark.parametrize("variant", ["fill", "inside", "lines"])
def test_scene_pixels(mesa, variant):
    from pygl_soft import GL
    from pygl_soft import GLU as soft_glu
    from pygl_soft.reference import fresh_mesa
    from pygl_soft.reference.replay import replay

    ctx = pygl_soft.create_context(SIZE, SIZE)
    ours = _scene(GL, soft_glu, variant)
    assert GL.glGetError() == 0
    gl = fresh_mesa(SIZE, SIZE)
    import OpenGL.GLU as real

    theirs = _scene(gl, real, variant)
    assert gl.glGetError() == 0
    replay(ctx, SIZE, SIZE)
    from pygl_soft.reference import open_mesa

    replayed = np.frombuffer(bytes(open_mesa().glReadPixels(0, 0, SIZE, SIZE, 0x1908, 0x1401)), np.uint8)
    pygl_soft.make_current(None)
    assert np.array_equal(replayed, theirs), "pygl_soft's GLU calls replayed on Mesa differ from libGLU's"
    assert np.array_equal(ours, theirs), f"{np.count_nonzero(ours != theirs)} bytes differ from libGLU on Mesa"
