"""Immediate mode (core/immediate_calls.py): attribute conversions and the glBegin/glEnd rules, against Mesa."""
import numpy as np
import pytest

import pygl_soft
from pygl_soft import GL as S

VALUES = {"b": [-128, -127, -1, 0, 1, 64, 127], "ub": [0, 1, 127, 128, 254, 255],
          "s": [-32768, -1, 0, 1, 12345, 32767], "us": [0, 1, 65535, 40000],
          "i": [-2 ** 31, -1, 0, 1, 2 ** 31 - 1, 123456789], "ui": [0, 1, 2 ** 32 - 1, 3000000000],
          "f": [0.3, -2.5, 1e-40, 1.7], "d": [0.1, 1 / 3, -7.25]}
DTYPES = {"b": np.int8, "ub": np.uint8, "s": np.int16, "us": np.uint16, "i": np.int32, "ui": np.uint32,
          "f": np.float32, "d": np.float64}


def _bits(a):
    return np.asarray(a, np.float32).reshape(-1).view(np.uint32).tolist()


@pytest.mark.mesa
def test_color_conversions_bit_exact(mesa_clean):
    """Every glColor variant: GL_CURRENT_COLOR equals Mesa's bit for bit (192 calls)."""
    from pygl_soft.reference import fresh_mesa

    gl = fresh_mesa(8, 8)
    pygl_soft.create_context(8, 8)
    rng = np.random.default_rng(0)
    n_calls = 0
    for t, vs in VALUES.items():
        for n in (3, 4):
            for vec in (False, True):
                name = f"glColor{n}{t}{'v' if vec else ''}"
                for _ in range(6):
                    args = [vs[int(i)] for i in rng.integers(0, len(vs), n)]
                    a = (np.array(args, DTYPES[t]),) if vec else tuple(args)
                    getattr(S, name)(*a)
                    getattr(gl, name)(*a)
                    assert _bits(S.glGetFloatv(S.GL_CURRENT_COLOR)) == _bits(gl.glGetFloatv(gl.GL_CURRENT_COLOR)), \
                        (name, a)
                    n_calls += 1
    assert n_calls == 192
    assert S.glGetError() == gl.glGetError() == 0


@pytest.mark.mesa
def test_texcoord_variants(mesa_clean):
    from pygl_soft.reference import fresh_mesa

    gl = fresh_mesa(8, 8)
    pygl_soft.create_context(8, 8)
    for g in (S, gl):
        g.glActiveTexture(g.GL_TEXTURE0)
    calls = [("glTexCoord1f", (0.3,)), ("glTexCoord2d", (1 / 3, -2.0)), ("glTexCoord3i", (1, -7, 100000)),
             ("glTexCoord4s", (1, 2, 3, -4)), ("glTexCoord2fv", (np.array([0.1, 0.2], np.float32),)),
             ("glTexCoord4dv", (np.array([0.1, 0.2, 0.3, 0.4]),)), ("glMultiTexCoord2f", (S.GL_TEXTURE1, 5.5, -1)),
             ("glMultiTexCoord3sv", (S.GL_TEXTURE0, np.array([1, 2, 3], np.int16)))]
    for name, args in calls:
        getattr(S, name)(*args)
        getattr(gl, name)(*args)
        for unit in (0, 1):
            S.glActiveTexture(S.GL_TEXTURE0 + unit)
            gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
            assert _bits(S.glGetFloatv(S.GL_CURRENT_TEXTURE_COORDS)) == \
                _bits(gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)), name
        S.glActiveTexture(S.GL_TEXTURE0)
        gl.glActiveTexture(gl.GL_TEXTURE0)
    assert S.glGetError() == gl.glGetError() == 0


def _begin_end_stream(g):
    """Errors and state around calls Mesa refuses between glBegin and glEnd."""
    log = []
    g.glBegin(g.GL_TRIANGLES)
    log.append(int(g.glGetError()))          # generic_nop: returns 0, records INVALID_OPERATION
    g.glEnd()
    log.append(int(g.glGetError()))
    g.glBegin(g.GL_TRIANGLES)
    g.glLoadIdentity()
    g.glEnable(g.GL_TEXTURE_2D)
    g.glViewport(0, 0, 3, 3)
    g.glBegin(g.GL_QUADS)
    g.glColor3f(0.25, 0.5, 0.75)             # allowed
    g.glEnd()
    log.append(int(g.glGetError()))
    log.append(int(g.glIsEnabled(g.GL_TEXTURE_2D)))
    log.append(np.asarray(g.glGetIntegerv(g.GL_VIEWPORT)).tolist())
    log.append(_bits(g.glGetFloatv(g.GL_CURRENT_COLOR)))
    g.glEnd()
    log.append(int(g.glGetError()))          # glEnd outside
    g.glBegin(0x20)
    log.append(int(g.glGetError()))          # bad mode
    g.glEnd()
    log.append(int(g.glGetError()))
    g.glBegin(g.GL_POLYGON)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR)
    g.glEnd()
    log.append(int(g.glGetError()))
    log.append(int(g.glGetTexParameteriv(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER)))
    for mode in range(10):
        g.glBegin(mode)
        g.glEnd()
        log.append(int(g.glGetError()))
    return log


@pytest.mark.mesa
def test_begin_end_rules(mesa_clean):
    from pygl_soft.reference import fresh_mesa

    gl = fresh_mesa(8, 8)
    pygl_soft.create_context(8, 8)
    assert _begin_end_stream(S) == _begin_end_stream(gl)


def test_invalid_call_changes_nothing(soft):
    soft.glBegin(soft.GL_TRIANGLES)
    soft.glMatrixMode(soft.GL_PROJECTION)
    soft.glEnd()
    assert soft.glGetError() == soft.GL_INVALID_OPERATION
    assert int(soft.glGetIntegerv(soft.GL_MATRIX_MODE)) == soft.GL_MODELVIEW


@pytest.mark.mesa
def test_vertex_colours_are_clamped(mesa_clean):
    """Colours outside [0, 1] are clamped per vertex before interpolation (GL_CLAMP_VERTEX_COLOR)."""
    from pygl_soft.reference import fresh_mesa

    def scene(g):
        g.glBegin(g.GL_TRIANGLES)
        for c, v in (((2.0, -1.0, 0.5, 1.5), (-1, -1)), ((-1.0, 2.0, 1.5, -0.5), (1, -1)),
                     ((0.5, 0.5, -2.0, 3.0), (-1, 1))):
            g.glColor4f(*c)
            g.glVertex2f(*v)
        g.glEnd()
        return g.glReadPixels(0, 0, 32, 32, g.GL_RGBA, g.GL_UNSIGNED_BYTE)

    pygl_soft.create_context(32, 32)
    gl = fresh_mesa(32, 32)
    assert scene(S) == scene(gl)
