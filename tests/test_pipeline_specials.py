"""Stiff texel values through the GL API: a float texture holding NaN, +-Inf, denormals and 65504.

The sampler returns these as floats (NaN where llvmpipe's does); the pixel
is what the framebuffer's float-to-unorm8 conversion makes of them. Drawn
on pygl_soft, replayed on Mesa, every pixel compared.
"""
import numpy as np
import pytest

import pygl_soft
from pygl_soft import GL

F32 = np.float32
SPECIALS = np.array([np.nan, -np.nan, np.inf, -np.inf, 1e-40, -1e-40, 65504, -65504, 0.5, 1.0, 2.0, -0.0,
                     0.25, 3e38, 0.0039, 0.998], F32)


def _scene(g, texels, minf, magf, env):
    g.glViewport(0, 0, 32, 32)
    g.glClearColor(0.2, 0.4, 0.6, 0.8)
    g.glClear(g.GL_COLOR_BUFFER_BIT)
    tex = g.glGenTextures(1)
    g.glBindTexture(g.GL_TEXTURE_2D, tex)
    g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGBA32F, 4, 4, 0, g.GL_RGBA, g.GL_FLOAT, texels)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, minf)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, magf)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, env)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glBegin(g.GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        g.glColor4f(1.0, 0.5, 0.25, 1.0)
        g.glTexCoord2f(s, t)
        g.glVertex2f(2 * s - 1, 2 * t - 1)
    g.glEnd()
    return g.glReadPixels(0, 0, 32, 32, g.GL_RGBA, g.GL_UNSIGNED_BYTE)


@pytest.mark.mesa
@pytest.mark.parametrize("minf,magf", [("GL_NEAREST", "GL_NEAREST"), ("GL_LINEAR", "GL_LINEAR")])
@pytest.mark.parametrize("env", ["GL_REPLACE", "GL_MODULATE"])
def test_float_specials_reach_the_framebuffer_as_mesa(mesa, minf, magf, env):
    from pygl_soft.reference import fresh_mesa

    rng = np.random.default_rng(5)
    texels = rng.permutation(np.tile(SPECIALS, 4)).reshape(4, 4, 4).astype(F32)
    pygl_soft.create_context(32, 32)
    ours = _scene(GL, texels, getattr(GL, minf), getattr(GL, magf), getattr(GL, env))
    gl = fresh_mesa(32, 32)
    theirs = _scene(gl, texels, getattr(gl, minf), getattr(gl, magf), getattr(gl, env))
    pygl_soft.make_current(None)
    a = np.frombuffer(ours, np.uint8).reshape(32, 32, 4)
    b = np.frombuffer(bytes(theirs), np.uint8).reshape(32, 32, 4)
    diff = np.abs(a.astype(int) - b.astype(int)).max(-1)
    assert (diff == 0).all(), f"{int((diff > 0).sum())} of 1024 pixels differ, max {diff.max()}"
