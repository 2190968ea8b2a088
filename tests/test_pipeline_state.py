"""glViewport, glDepthRange, glEnable/glIsEnabled of texture targets, glTexEnv (core/state_calls.py) against Mesa."""
import numpy as np
import pytest

import pygl_soft
from pygl_soft import GL as S


def _stream(g):
    log = []

    def err():
        log.append(int(g.glGetError()))

    g.glViewport(1, 2, 30, 40)
    log.append(np.asarray(g.glGetIntegerv(g.GL_VIEWPORT)).tolist())
    g.glViewport(0, 0, -1, 5)
    err()
    g.glViewport(-5, -6, 100000, 7)
    log.append(np.asarray(g.glGetIntegerv(g.GL_VIEWPORT)).tolist())
    g.glDepthRange(-0.5, 2.0)
    log.append(np.asarray(g.glGetDoublev(g.GL_DEPTH_RANGE)).tolist())
    g.glDepthRange(0.25, 0.125)
    log.append(np.asarray(g.glGetFloatv(g.GL_DEPTH_RANGE)).tolist())
    for unit in (0, 3, 7, 8, 12):
        g.glActiveTexture(g.GL_TEXTURE0 + unit)
        g.glEnable(g.GL_TEXTURE_2D)
        err()
        log.append(int(g.glIsEnabled(g.GL_TEXTURE_2D)))
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
        err()
        log.append(int(g.glGetTexEnviv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE)))
        err()
    g.glActiveTexture(g.GL_TEXTURE0)
    g.glDisable(g.GL_TEXTURE_2D)
    log.append(int(g.glIsEnabled(g.GL_TEXTURE_2D)))
    for mode in (g.GL_MODULATE, g.GL_DECAL, g.GL_BLEND, g.GL_ADD, g.GL_COMBINE, 0x8062, g.GL_LINEAR, 0):
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, mode)
        err()
        log.append(int(g.glGetTexEnviv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE)))
    g.glTexEnvf(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, float(g.GL_REPLACE))
    err()
    log.append(int(g.glGetTexEnviv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE)))
    g.glTexEnvfv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR, np.array([0.25, -1, 2, 0.5], np.float32))
    log.append(np.asarray(g.glGetTexEnvfv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR)).tolist())
    g.glTexEnvi(0x1234, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
    err()
    g.glTexEnvi(g.GL_TEXTURE_ENV, 0x1234, g.GL_REPLACE)
    err()
    g.glEnable(0x1234)
    err()
    for unit in (0, 9):
        g.glActiveTexture(g.GL_TEXTURE0 + unit)
        g.glTexEnvf(g.GL_TEXTURE_FILTER_CONTROL, g.GL_TEXTURE_LOD_BIAS, 1.2345678)
        err()
        log.append(float(g.glGetTexEnvfv(g.GL_TEXTURE_FILTER_CONTROL, g.GL_TEXTURE_LOD_BIAS)))
        err()
        g.glTexEnvf(g.GL_TEXTURE_FILTER_CONTROL, g.GL_TEXTURE_ENV_MODE, 1.0)
        err()
    g.glActiveTexture(g.GL_TEXTURE0)
    g.glShadeModel(g.GL_FLAT)
    log.append(int(g.glGetIntegerv(g.GL_SHADE_MODEL)))
    g.glShadeModel(0x1234)
    err()
    return log


@pytest.mark.mesa
def test_state_calls_match_mesa(mesa_clean):
    from pygl_soft.reference import fresh_mesa

    gl = fresh_mesa(16, 16)
    pygl_soft.create_context(16, 16)
    assert _stream(S) == _stream(gl)
