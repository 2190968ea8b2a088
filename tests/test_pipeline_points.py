"""Points as llvmpipe draws them (pipeline/points.py, conformance/scenes_lines.py): every pixel equal to Mesa's.

Sizes 1 to 9.5 (fractional sizes round as llvmpipe's legacy points do),
positions on pixel centres, edges and corners, flat and smooth colour,
textures, depth, the view-volume cull, glDrawArrays; random sweeps in a
perspective view with mipmapped textures; glPointSize and its queries
against Mesa's.
"""
import numpy as np
import pytest

from conformance import scenes_lines as S
from conformance.scenes_quads import mip_chain
from pygl_soft import GL
from pygl_soft.core import enums as E
from pygl_soft.pipeline.points import point_box

POINT_CASES = [n for n in S.cases() if n.startswith(("points", "arrays-points", "inset", "special-points"))]


def _assert_exact(name, fn=None):
    fig = S.run_case(name, fn)
    assert fig.errors == (0, 0)
    assert fig.exact == fig.pixels, f"{name}: {fig}"


@pytest.mark.mesa
@pytest.mark.parametrize("name", POINT_CASES)
def test_point_scene_pixel_exact(mesa, name):
    assert name not in S.EXPECTED_FAILURES
    _assert_exact(name)


def _random_perspective(seed, mode):
    rng = np.random.default_rng(seed)

    def fn(g):
        S.case_perspective_setup(g)
        g.glRotatef(float(rng.random() * 90 - 45), 1.0, 0.3, 0.0)
        t = g.glGenTextures(1)
        g.glBindTexture(E.GL_TEXTURE_2D, t)
        for level, img in enumerate(mip_chain((32, 32), seed)):
            g.glTexImage2D(E.GL_TEXTURE_2D, level, E.GL_RGBA8, img.shape[1], img.shape[0], 0, E.GL_RGBA,
                           E.GL_UNSIGNED_BYTE, img)
        g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_LINEAR_MIPMAP_LINEAR)
        g.glEnable(E.GL_TEXTURE_2D)
        if rng.random() < 0.5:
            g.glEnable(E.GL_DEPTH_TEST)
        if rng.random() < 0.3:
            g.glShadeModel(E.GL_FLAT)
        g.glPointSize(float(rng.choice([1.0, 2.0, 3.0, 4.5, 6.0, 0.5])))
        g.glLineWidth(float(rng.choice([1.0, 2.0, 3.0, 0.5])))
        g.glBegin(mode)
        for _ in range(50):
            g.glColor4f(*(float(v) for v in rng.random(4)))
            g.glTexCoord2f(*(float(v) for v in rng.random(2) * 8 - 4))
            g.glVertex3f(*(float(v) for v in rng.random(3) * 5 - 2.5))
        g.glEnd()
        return S._read(g)

    return fn


@pytest.mark.mesa
@pytest.mark.parametrize("seed", range(12))
def test_random_perspective_points_and_lines(mesa, seed):
    mode = (E.GL_POINTS, E.GL_LINES, E.GL_LINE_STRIP)[seed % 3]
    _assert_exact("random", _random_perspective(seed, mode))


def test_point_box_rounding():
    # legacy points: the size becomes whole pixels ((iround(256*size) + 127) & ~255), 1.5 -> 1, 2.5 -> 2
    assert point_box(10.3, 20.7, 1.0) == (10, 20, 10, 20)
    assert point_box(10.3, 20.7, 1.5) == (10, 20, 10, 20)
    assert point_box(10.3, 20.7, 2.5) == (9, 20, 10, 21)  # even: centred on the nearest pixel corner
    assert point_box(10.6, 20.4, 2.0) == (10, 19, 11, 20)
    assert point_box(10.5, 20.5, 3.0) == (9, 19, 11, 21)


def _getf(g, pname, n=1):
    if g is GL:
        return list(np.atleast_1d(GL.glGetFloatv(pname)).astype(np.float32)[:n])
    v = np.zeros(4, np.float32)
    g.glGetFloatv(pname, v)
    return list(v[:n])


@pytest.mark.mesa
def test_point_state_matches_mesa(mesa_clean, soft):
    m = mesa_clean
    m.glPointSize(1.0)  # the scenes' replays leave their state on the shared context
    for pname, n in ((E.GL_ALIASED_POINT_SIZE_RANGE, 2), (E.GL_SMOOTH_POINT_SIZE_RANGE, 2),
                     (E.GL_SMOOTH_POINT_SIZE_GRANULARITY, 1), (E.GL_POINT_SIZE, 1), (E.GL_POINT_SIZE_MIN, 1),
                     (E.GL_POINT_SIZE_MAX, 1), (E.GL_POINT_FADE_THRESHOLD_SIZE, 1)):
        assert _getf(GL, pname, n) == _getf(m, pname, n), hex(pname)
    for size, err in ((0.0, E.GL_INVALID_VALUE), (-2.0, E.GL_INVALID_VALUE), (1000.0, 0), (3.5, 0)):
        m.glPointSize(size)
        GL.glPointSize(size)
        assert int(m.glGetError()) == err == int(GL.glGetError())
        assert _getf(GL, E.GL_POINT_SIZE) == _getf(m, E.GL_POINT_SIZE)
    m.glPointSize(1.0)


def test_point_size_inside_begin_end_is_invalid_operation(soft):
    GL.glBegin(E.GL_POINTS)
    GL.glPointSize(2.0)
    GL.glEnd()
    assert int(GL.glGetError()) == E.GL_INVALID_OPERATION
    assert _getf(GL, E.GL_POINT_SIZE) == [1.0]
