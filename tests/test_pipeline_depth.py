"""The depth test (GL_DEPTH_TEST, glDepthFunc, glDepthMask, glDepthRange) on the 24-bit depth buffer, against Mesa.

Random triangles crossing the view volume (clipped, some w <= 0) at random
depths, every depth function, depth writes on and off; the colour buffer and
the whole depth buffer compared (Mesa's depth read back as GL_UNSIGNED_INT,
whose top 24 bits are the stored value).
"""
import numpy as np
import pytest

import pygl_soft
from pygl_soft import GL as S

W, H = 61, 47
FUNCS = (S.GL_NEVER, S.GL_LESS, S.GL_EQUAL, S.GL_LEQUAL, S.GL_GREATER, S.GL_NOTEQUAL, S.GL_GEQUAL, S.GL_ALWAYS)


def _scene(g, seed, func, mask):
    rng = np.random.default_rng(seed)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glDepthFunc(func)
    # clear values whose float32 and double conversions agree (see the report on glClear)
    g.glClearDepth((1.0, 0.5, 0.75)[seed % 3])
    g.glClear(g.GL_DEPTH_BUFFER_BIT)
    g.glDepthRange(float(rng.uniform(0, 0.3)), float(rng.uniform(0.6, 1)))
    for k in range(6):
        if k == 3:
            g.glDepthMask(mask)
        g.glBegin(g.GL_TRIANGLES)
        for _ in range(3):
            g.glColor4f(*[float(v) for v in rng.uniform(0, 1, 4)])
            w = float(rng.uniform(-1.0, 2))
            x, y = rng.uniform(-1.3, 1.3, 2) * w
            g.glVertex4f(float(x), float(y), float(rng.uniform(-1.2, 1.2) * w), w)
        g.glEnd()
    return np.frombuffer(g.glReadPixels(0, 0, W, H, g.GL_RGBA, g.GL_UNSIGNED_BYTE), np.uint8).reshape(H, W, 4)


@pytest.mark.mesa
@pytest.mark.parametrize("mask", [True, False], ids=["write", "nowrite"])
@pytest.mark.parametrize("func", FUNCS, ids=lambda f: hex(f))
def test_depth_test_matches_mesa(mesa, func, mask):
    from pygl_soft.reference import fresh_mesa

    for seed in range(2):
        ctx = pygl_soft.create_context(W, H)
        gl = fresh_mesa(W, H)
        ours, theirs = _scene(S, seed, func, mask), _scene(gl, seed, func, mask)
        assert np.array_equal(ours, theirs), (seed, int((ours != theirs).any(-1).sum()))
        depth = np.frombuffer(gl.glReadPixels(0, 0, W, H, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_INT),
                              np.uint32).reshape(H, W) >> 8
        assert np.array_equal(depth, ctx.depth), (seed, int((depth != ctx.depth).sum()))
        assert S.glGetError() == gl.glGetError() == 0


@pytest.mark.mesa
def test_depth_state_queries(mesa_clean):
    from pygl_soft.reference import fresh_mesa

    pygl_soft.create_context(8, 8)
    gl = fresh_mesa(8, 8)
    out = {}
    for g in (S, gl):
        log = [int(g.glGetIntegerv(g.GL_DEPTH_FUNC)), int(g.glGetIntegerv(g.GL_DEPTH_WRITEMASK)),
               int(g.glIsEnabled(g.GL_DEPTH_TEST))]
        g.glDepthFunc(0x1234)
        log.append(int(g.glGetError()))
        g.glDepthFunc(g.GL_GEQUAL)
        g.glDepthMask(False)
        g.glEnable(g.GL_DEPTH_TEST)
        log += [int(g.glGetIntegerv(g.GL_DEPTH_FUNC)), int(g.glGetIntegerv(g.GL_DEPTH_WRITEMASK)),
                int(g.glIsEnabled(g.GL_DEPTH_TEST))]
        out[g] = log
    assert out[S] == out[gl]
