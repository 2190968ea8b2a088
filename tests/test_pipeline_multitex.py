"""Several fixed-function texture units in one draw (pipeline/draw.py), against Mesa."""
import numpy as np
import pytest

import pygl_soft
from pygl_soft import GL as S

W, H = 48, 40


def _stream(g, modes, skip_unit=None):
    rng = np.random.default_rng(3)
    for unit, mode in enumerate(modes):
        g.glActiveTexture(g.GL_TEXTURE0 + unit)
        g.glBindTexture(g.GL_TEXTURE_2D, g.glGenTextures(1))
        size = 16 >> unit
        level = 0
        while size >= 1:
            img = rng.integers(0, 256, (size, size, 4), dtype=np.uint8)
            g.glTexImage2D(g.GL_TEXTURE_2D, level, g.GL_RGBA8, size, size, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, img)
            size //= 2
            level += 1
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER,
                          (g.GL_LINEAR_MIPMAP_LINEAR, g.GL_NEAREST_MIPMAP_NEAREST, g.GL_LINEAR)[unit % 3])
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_WRAP_S, (g.GL_REPEAT, g.GL_CLAMP, g.GL_CLAMP_TO_EDGE)[unit % 3])
        if unit != skip_unit:
            g.glEnable(g.GL_TEXTURE_2D)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, mode)
        g.glTexEnvfv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR, np.array([0.1, 0.8, 0.3, 0.5], np.float32))
    g.glActiveTexture(g.GL_TEXTURE0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glRotatef(12.0, 0, 0, 1)
    g.glBegin(g.GL_TRIANGLE_FAN)
    for x, y in ((-0.8, -0.7), (0.9, -0.8), (0.7, 0.9), (-0.6, 0.8), (-0.9, 0.0)):
        g.glColor4f(0.5 + 0.4 * x, 0.5 - 0.3 * y, 0.7, 0.9)
        for unit in range(len(modes)):
            g.glMultiTexCoord2f(g.GL_TEXTURE0 + unit, x * (unit + 1) * 0.7, y * 1.3 - unit * 0.2)
        g.glVertex2f(x, y)
    g.glEnd()
    return g.glReadPixels(0, 0, W, H, g.GL_RGBA, g.GL_UNSIGNED_BYTE)


@pytest.mark.mesa
@pytest.mark.parametrize("modes,skip", [
    ((S.GL_MODULATE, S.GL_MODULATE), None),
    ((S.GL_REPLACE, S.GL_ADD, S.GL_DECAL), None),
    ((S.GL_MODULATE, S.GL_BLEND, S.GL_MODULATE, S.GL_ADD), 1),
], ids=["modulate2", "replace-add-decal", "four-with-a-gap"])
def test_units_chain_like_mesa(mesa_clean, modes, skip):
    from pygl_soft.reference import fresh_mesa

    pygl_soft.create_context(W, H)
    gl = fresh_mesa(W, H)
    ours, theirs = _stream(S, modes, skip), _stream(gl, modes, skip)
    assert S.glGetError() == gl.glGetError() == 0
    a = np.frombuffer(ours, np.uint8).reshape(H, W, 4).astype(int)
    b = np.frombuffer(theirs, np.uint8).reshape(H, W, 4).astype(int)
    assert b.any()
    assert np.abs(a - b).max() == 0, int((np.abs(a - b).max(-1) > 0).sum())
