"""The texture matrix in the vertex stage, and Mesa 22.3's rule for when it applies (pipeline/validate.py)."""
import numpy as np
import pytest

import pygl_soft
from pygl_soft import GL as S


def _stream(g):
    rng = np.random.default_rng(0)
    img = rng.integers(0, 256, (8, 8, 4), dtype=np.uint8)
    g.glBindTexture(g.GL_TEXTURE_2D, g.glGenTextures(1))
    g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGBA8, 8, 8, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, img)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_NEAREST)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, g.GL_LINEAR)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
    shots = []

    def quad():
        g.glBegin(g.GL_QUADS)
        for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
            g.glTexCoord2f(x * 0.9 + 0.05, y * 0.7 - 0.1)
            g.glVertex2f(2 * x - 1, 2 * y - 1)
        g.glEnd()
        shots.append(g.glReadPixels(0, 0, 32, 32, g.GL_RGBA, g.GL_UNSIGNED_BYTE))

    quad()
    g.glMatrixMode(g.GL_TEXTURE)
    g.glScalef(2, 1.5, 1)
    g.glRotatef(17, 0, 0, 1)
    g.glTranslatef(0.125, -0.3, 0)
    quad()                                       # applied
    g.glActiveTexture(g.GL_TEXTURE1)
    g.glTranslatef(0.5, 0, 0)                    # unit 1's matrix
    g.glActiveTexture(g.GL_TEXTURE0)
    quad()                                       # unit 0's still applied
    g.glPushMatrix()
    g.glRotatef(90, 0, 0, 1)
    quad()
    g.glPopMatrix()
    quad()                                       # Mesa 22.3: dropped (the matrix is no longer dirty)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR)
    quad()                                       # texture state update: applied again
    g.glLoadIdentity()
    quad()
    return shots


@pytest.mark.mesa
def test_texture_matrix_draws_match_mesa(mesa_clean):
    from pygl_soft.reference import fresh_mesa

    pygl_soft.create_context(32, 32)
    gl = fresh_mesa(32, 32)
    ours, theirs = _stream(S), _stream(gl)
    assert S.glGetError() == gl.glGetError() == 0
    for i, (a, b) in enumerate(zip(ours, theirs)):
        assert a == b, i
    # the quirk is real: the draw after glPopMatrix equals the untransformed one
    assert theirs[4] == theirs[0] and theirs[5] == theirs[1] != theirs[0]
