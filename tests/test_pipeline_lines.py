"""Lines as llvmpipe draws them (pipeline/lines.py, conformance/scenes_lines.py): every pixel equal to Mesa's.

Width 1 and wider, every angle, endpoints on pixel centres / edges /
corners, strips and loops, flat and smooth colour, textures, perspective,
depth, view-volume clipping, glDrawArrays, GL_LINE_STIPPLE; seeded random
sweeps of endpoints at pixel fractions and widths; the line state's
entry points and queries against Mesa's.
"""
import math

import numpy as np
import pytest

from conformance import scenes_lines as S
from pygl_soft import GL
from pygl_soft.core import enums as E
from pygl_soft.pipeline.lines import iround, line_pairs

LINE_CASES = [n for n in S.cases() if not n.startswith(("points", "arrays-points", "inset", "special-points"))]


def _assert_exact(name, fn=None):
    fig = S.run_case(name, fn)
    assert fig.errors == (0, 0)
    assert fig.exact == fig.pixels, f"{name}: {fig}"


@pytest.mark.mesa
@pytest.mark.parametrize("name", LINE_CASES)
def test_line_scene_pixel_exact(mesa, name):
    assert name not in S.EXPECTED_FAILURES
    _assert_exact(name)


def _random_lines(seed):
    rng = np.random.default_rng(seed)

    def fn(g):
        S._ortho(g)
        g.glLineWidth(float(rng.choice([1.0, 1.0, 2.0, 3.0, 1.5, 5.0])))
        g.glBegin(E.GL_LINES)
        for _ in range(60):
            p = rng.random(4) * 68 - 2
            if rng.random() < 0.6:  # endpoints on pixel centres, edges, quarters (the diamond's ties)
                p = np.floor(p) + rng.choice([0, 0.25, 0.5, 0.75, 0.125, 0.375], 4)
            if rng.random() < 0.2:  # short lines
                p[2:] = p[:2] + rng.choice([-1, -0.5, 0, 0.5, 1, 1.5, 2], 2)
            if rng.random() < 0.15:
                p[3] = p[1]
            if rng.random() < 0.15:
                p[2] = p[0]
            if rng.random() < 0.1:  # 45 degrees
                p[2] = p[0] + (p[3] - p[1])
            g.glColor4f(*(float(v) for v in rng.random(4)))
            g.glVertex2f(float(p[0]), float(p[1]))
            g.glColor4f(*(float(v) for v in rng.random(4)))
            g.glVertex2f(float(p[2]), float(p[3]))
        g.glEnd()
        return S._read(g)

    return fn


@pytest.mark.mesa
@pytest.mark.parametrize("seed", range(20))
def test_random_lines_pixel_exact(mesa, seed):
    _assert_exact("random", _random_lines(seed))


def test_iround_is_half_away_from_zero():
    # util_iround on x86-64: (int)(f + 0.5f), with the float32 add
    assert [iround(v) for v in (0.5, 1.5, 2.5, -0.5, -1.5, 0.49999997)] == [1, 2, 3, -1, -2, 1]


def test_line_pairs():
    assert line_pairs(E.GL_LINES, 5) == [(0, 1), (2, 3)]
    assert line_pairs(E.GL_LINE_STRIP, 3) == [(0, 1), (1, 2)]
    assert line_pairs(E.GL_LINE_LOOP, 3) == [(0, 1), (1, 2), (2, 0)]


def _getf(g, pname, n=1):
    v = np.zeros(4, np.float32)
    g.glGetFloatv(pname, v) if g is not GL else None
    return list(v[:n]) if g is not GL else list(np.atleast_1d(GL.glGetFloatv(pname)).astype(np.float32)[:n])


@pytest.mark.mesa
def test_line_state_matches_mesa(mesa_clean, soft):
    m = mesa_clean
    m.glLineWidth(1.0)  # the scenes' replays leave their state on the shared context
    m.glLineStipple(1, 0xFFFF)
    for pname, n in ((E.GL_ALIASED_LINE_WIDTH_RANGE, 2), (E.GL_SMOOTH_LINE_WIDTH_RANGE, 2),
                     (E.GL_SMOOTH_LINE_WIDTH_GRANULARITY, 1), (E.GL_LINE_WIDTH, 1),
                     (E.GL_LINE_STIPPLE_PATTERN, 1), (E.GL_LINE_STIPPLE_REPEAT, 1)):
        assert _getf(GL, pname, n) == _getf(m, pname, n), hex(pname)
    for width, err in ((0.0, E.GL_INVALID_VALUE), (-1.0, E.GL_INVALID_VALUE), (300.0, 0), (2.5, 0)):
        m.glLineWidth(width)
        GL.glLineWidth(width)
        assert int(m.glGetError()) == err == int(GL.glGetError())
        assert _getf(GL, E.GL_LINE_WIDTH) == _getf(m, E.GL_LINE_WIDTH)
    GL.glLineWidth(float("nan"))  # accepted (Mesa tests width <= 0)
    assert int(GL.glGetError()) == 0 and math.isnan(_getf(GL, E.GL_LINE_WIDTH)[0])
    for factor, pattern in ((0, 0xAAAA), (300, 0x1C47), (3, 0xFFFF)):
        m.glLineStipple(factor, pattern)
        GL.glLineStipple(factor, pattern)
        assert int(m.glGetError()) == 0 == int(GL.glGetError())
        for pname in (E.GL_LINE_STIPPLE_PATTERN, E.GL_LINE_STIPPLE_REPEAT):
            assert _getf(GL, pname) == _getf(m, pname)
    m.glLineWidth(1.0)
    m.glLineStipple(1, 0xFFFF)


def test_line_width_inside_begin_end_is_invalid_operation(soft):
    GL.glBegin(E.GL_LINES)
    GL.glLineWidth(2.0)
    GL.glEnd()
    assert int(GL.glGetError()) == E.GL_INVALID_OPERATION
    assert _getf(GL, E.GL_LINE_WIDTH) == [1.0]
