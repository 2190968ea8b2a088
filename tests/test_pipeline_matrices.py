"""Matrix stacks and arithmetic (pygl_soft.pipeline.matrices, core/matrix_calls) against Mesa, bit for bit."""
import random

import numpy as np
import pytest

import pygl_soft
from pygl_soft import GL as S
from pygl_soft.pipeline.matrices import Matrix, matmul4

F32 = np.float32
QUERIES = (S.GL_MODELVIEW_MATRIX, S.GL_PROJECTION_MATRIX, S.GL_TEXTURE_MATRIX, S.GL_TRANSPOSE_MODELVIEW_MATRIX,
           S.GL_TRANSPOSE_PROJECTION_MATRIX, S.GL_MODELVIEW_STACK_DEPTH, S.GL_PROJECTION_STACK_DEPTH,
           S.GL_TEXTURE_STACK_DEPTH, S.GL_MATRIX_MODE)


def _value(rng):
    return rng.choice([0.0, 1.0, -1.0, 0.5, 2.0, -0.0, rng.uniform(-10, 10), rng.uniform(-1, 1) * 1e-3,
                       float(F32(rng.uniform(-3, 3)))])


def _random_ops(rng, n):
    """A random matrix call stream; 'DRAW' is a degenerate triangle and 'EMPTY' an empty glBegin/glEnd
    (both run Mesa's state update, which analyses changed matrices)."""
    ops = []
    for _ in range(n):
        k = rng.randrange(18)
        v = lambda: _value(rng)  # noqa: E731
        if k == 0:
            ops.append(("glMatrixMode", (rng.choice([S.GL_MODELVIEW, S.GL_PROJECTION, S.GL_TEXTURE]),)))
        elif k == 1:
            ops.append(("glLoadIdentity", ()))
        elif k == 2:
            ops.append((rng.choice(["glTranslatef", "glTranslated"]), (v(), v(), v())))
        elif k == 3:
            ops.append((rng.choice(["glRotatef", "glRotated"]),
                        (rng.uniform(-360, 360),) + tuple(rng.choice([0.0, v()]) for _ in range(3))))
        elif k == 4:
            ops.append((rng.choice(["glScalef", "glScaled"]), (v(), v(), v())))
        elif k == 5:
            ops.append(("glPushMatrix", ()))
        elif k == 6:
            ops.append(("glPopMatrix", ()))
        elif k == 7:
            l, b, n_ = rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(0.01, 5)
            ops.append(("glFrustum", (l, l + rng.uniform(0.1, 5), b, b + rng.uniform(0.1, 5), n_,
                                      n_ + rng.uniform(0.1, 100))))
        elif k == 8:
            ops.append(("glOrtho", tuple(rng.uniform(-10, 10) for _ in range(6))))
        elif k == 9:
            m = np.array([rng.choice([0.0, 1.0, v()]) for _ in range(16)], F32)
            ops.append((rng.choice(["glLoadMatrixf", "glMultMatrixf", "glLoadTransposeMatrixf",
                                    "glMultTransposeMatrixf"]), (m,)))
        elif k == 10:
            m = np.array([rng.choice([0.0, 1.0, v()]) for _ in range(16)], np.float64)
            ops.append((rng.choice(["glLoadMatrixd", "glMultMatrixd", "glLoadTransposeMatrixd",
                                    "glMultTransposeMatrixd"]), (m,)))
        elif k in (11, 12):
            ops.append(("glLoadMatrixf", (np.eye(4, dtype=F32),)))
        elif k == 13:
            ops.append(("glMultMatrixf", (np.eye(4, dtype=F32),)))
        elif k == 14:
            ops.append(("DRAW", ()))
        elif k == 17:
            ops.append(("EMPTY", ()))
        elif k == 15:
            ops.append(("glReadPixels", (0, 0, 1, 1, S.GL_RGBA, S.GL_UNSIGNED_BYTE)))
        elif k == 16:
            ops.append(("glActiveTexture", (S.GL_TEXTURE0 + rng.randrange(3),)))
    return ops


def _run(g, name, args):
    if name == "EMPTY":  # glBegin alone runs the state update
        g.glBegin(g.GL_TRIANGLES)
        g.glEnd()
    elif name == "DRAW":
        g.glBegin(g.GL_TRIANGLES)
        for _ in range(3):
            g.glVertex3f(0.25, 0.5, 0.125)
        g.glEnd()
    else:
        getattr(g, name)(*args)


def _bits(a):
    return np.asarray(a).astype(np.float32).reshape(-1).view(np.uint32).tolist()


@pytest.mark.mesa
def test_random_matrix_streams_bit_exact(mesa):
    """120 random streams: after every call, the error and every matrix query equal Mesa's (signed zeros too)."""
    from pygl_soft.reference import fresh_mesa

    compared = 0
    for seed in range(120):
        rng = random.Random(seed)
        ops = _random_ops(rng, rng.randrange(1, 25))
        pygl_soft.create_context(8, 8)
        gl = fresh_mesa(8, 8)
        for i, (name, args) in enumerate(ops):
            _run(S, name, args)
            _run(gl, name, args)
            assert S.glGetError() == gl.glGetError(), (seed, i, name)
            for q in QUERIES:
                assert _bits(S.glGetFloatv(q)) == _bits(gl.glGetFloatv(q)), (seed, i, name, hex(q))
                compared += 1
    assert compared > 10000


def test_matmul_order_and_flags():
    """Left-to-right float32 sums; glLoadIdentity keeps the geometry flags (Mesa quirk)."""
    a = Matrix()
    a.scale(2, 3, 4)
    assert a.flags & 0x10  # GENERAL_SCALE
    a.set_identity()
    assert a.flags & 0x10 and np.array_equal(a.m, np.eye(4, dtype=F32).reshape(-1))
    x = np.array([1e8, 1, -1e8, 1] + [0] * 12, F32)
    y = np.zeros(16, F32)
    y[0] = y[1] = y[2] = y[3] = 1
    # ((1e8 + 1) + -1e8) + 1 in float32 is 1, not 2
    assert matmul4(x.reshape(4, 4).T.reshape(-1), y)[0] == F32(1)


@pytest.mark.mesa
def test_stack_depths_and_errors(soft, mesa_clean):
    from pygl_soft.reference import fresh_mesa

    gl = fresh_mesa(8, 8)
    import OpenGL.GL.ARB.vertex_program as VP

    for g in (soft, gl):
        for pname in (S.GL_MAX_MODELVIEW_STACK_DEPTH, S.GL_MAX_PROJECTION_STACK_DEPTH,
                      S.GL_MAX_TEXTURE_STACK_DEPTH, VP.GL_MAX_PROGRAM_MATRICES_ARB,
                      VP.GL_MAX_PROGRAM_MATRIX_STACK_DEPTH_ARB):
            assert int(soft.glGetIntegerv(pname)) == int(gl.glGetIntegerv(pname))
    results = {}
    for g in (soft, gl):
        log = []
        for mode, pushes in ((S.GL_MODELVIEW, 33), (S.GL_PROJECTION, 33), (S.GL_TEXTURE, 11),
                             (VP.GL_MATRIX0_ARB, 5)):
            g.glMatrixMode(mode)
            for _ in range(pushes):
                g.glPushMatrix()
                log.append(int(g.glGetError()))
            log.append(int(g.glGetIntegerv(VP.GL_CURRENT_MATRIX_STACK_DEPTH_ARB)))
            for _ in range(pushes + 1):
                g.glPopMatrix()
                log.append(int(g.glGetError()))
        for mode in (S.GL_TEXTURE0 + 1, S.GL_TEXTURE0 + 9, VP.GL_MATRIX0_ARB + 7, VP.GL_MATRIX0_ARB + 8, 0x1234,
                     S.GL_PROJECTION):
            g.glMatrixMode(mode)
            log.append((int(g.glGetError()), int(g.glGetIntegerv(S.GL_MATRIX_MODE))))
        g.glFrustum(0, 1, 0, 1, 0, 1)
        log.append(int(g.glGetError()))
        g.glFrustum(0, 1, 0, 1, 1, 1)
        log.append(int(g.glGetError()))
        g.glOrtho(0, 0, 0, 1, -1, 1)
        log.append(int(g.glGetError()))
        g.glOrtho(0, 1, 0, 1, 1, 1)
        log.append(int(g.glGetError()))
        g.glLoadMatrixf(np.array([1, 0.5, -1, 0.25, 2, -0.3, 1e-9, 3.7, 0, 0, 0, 0, 0, 0, 0, 1], F32))
        log.append(np.asarray(g.glGetIntegerv(S.GL_PROJECTION_MATRIX)).reshape(-1).tolist())
        log.append(np.asarray(g.glGetBooleanv(S.GL_PROJECTION_MATRIX)).reshape(-1).tolist())
        log.append(np.asarray(g.glGetDoublev(S.GL_PROJECTION_MATRIX)).reshape(-1).tolist())
        g.glMatrixMode(S.GL_MODELVIEW)
        results[g] = log
    assert results[soft] == results[gl]
