"""glPolygonMode, the stencil test on points and lines, glPointParameter: every pixel equal to Mesa's.

The scenes are conformance/scenes_lines.py's ``polymode-*``, ``stencil-*``,
``stipple-offset-*``, ``stipple-points-between-*``, ``points-attenuation-*`` and
``points-size-min-max-*``, ``sprites-*`` and ``smooth-*``
cases (pipeline/polymode.py, primshade.py, points.py, smooth.py), with the stencil and
depth buffers compared too where the case name says so; seeded random
unfilled scenes (modes, faces, culling, offsets, clipping, flat shading,
stipple, perspective); glPointParameter's errors and queries against Mesa's.
"""
import numpy as np
import pytest

from conformance import scenes_lines as S
from pygl_soft import GL
from pygl_soft.core import enums as E
from pygl_soft.pipeline.polymode import ALL, EDGE0, EDGE1, EDGE2, RESET, decompose, effective_modes

NEW_CASES = [n for n in S.cases() if n.startswith(("polymode-", "stencil-", "stipple-offset-", "points-attenuation-",
                                                    "points-size-min-max-", "stipple-points-between-",
                                                    "stipple-triangles-between-", "sprites-", "smooth-"))]


def _assert_exact(name, fn=None):
    fig = S.run_case(name, fn)
    assert fig.errors == (0, 0)
    assert fig.exact == fig.pixels, f"{name}: {fig}"


@pytest.mark.mesa
@pytest.mark.parametrize("name", NEW_CASES)
def test_scene_pixel_exact(mesa, name):
    assert name not in S.EXPECTED_FAILURES
    _assert_exact(name)


_MODES = (E.GL_TRIANGLES, E.GL_TRIANGLE_STRIP, E.GL_TRIANGLE_FAN, E.GL_QUADS, E.GL_QUAD_STRIP, E.GL_POLYGON)
_FILLS = (E.GL_LINE, E.GL_POINT, E.GL_FILL)


def _random_scene(seed):
    rng = np.random.default_rng(seed)

    def fn(g):
        perspective = rng.random() < 0.4
        if perspective:
            S.case_perspective_setup(g)
        else:
            S._ortho(g)
        front, back = (int(rng.choice(_FILLS)) for _ in range(2))
        if front == back == E.GL_FILL:
            back = E.GL_LINE
        g.glPolygonMode(E.GL_FRONT, front)
        g.glPolygonMode(E.GL_BACK, back)
        if rng.random() < 0.3:
            g.glFrontFace(E.GL_CW)
        if rng.random() < 0.3:
            g.glEnable(E.GL_CULL_FACE)
            g.glCullFace(int(rng.choice([E.GL_FRONT, E.GL_BACK])))
        if rng.random() < 0.3:
            g.glShadeModel(E.GL_FLAT)
        if rng.random() < 0.4:
            g.glEnable(E.GL_DEPTH_TEST)
            if rng.random() < 0.6:
                for cap in rng.choice([E.GL_POLYGON_OFFSET_FILL, E.GL_POLYGON_OFFSET_LINE, E.GL_POLYGON_OFFSET_POINT],
                                      int(rng.integers(1, 4)), replace=False):
                    g.glEnable(int(cap))
                g.glPolygonOffset(float(rng.uniform(-3, 3)), float(rng.uniform(-50, 50)))
        if rng.random() < 0.25:
            g.glEnable(E.GL_LINE_STIPPLE)
            g.glLineStipple(int(rng.integers(1, 4)), int(rng.integers(1, 0xFFFF)))
        if rng.random() < 0.3:
            g.glEnable(E.GL_BLEND)
            g.glBlendFunc(E.GL_ONE, E.GL_ONE)
        g.glLineWidth(float(rng.choice([1.0, 1.0, 2.0, 3.5])))
        g.glPointSize(float(rng.choice([1.0, 2.0, 3.0, 4.5])))
        for _ in range(int(rng.integers(1, 4))):
            mode = int(rng.choice(_MODES))
            n = int(rng.integers(3, 14))
            g.glBegin(mode)
            for _ in range(n):
                g.glColor4f(*(float(v) for v in rng.random(4) * 0.6))
                if perspective:
                    g.glVertex3f(*(float(v) for v in rng.random(3) * 5 - 2.5))
                else:
                    p = rng.random(2) * 90 - 13  # some outside the view volume
                    g.glVertex3f(float(p[0]), float(p[1]), float(rng.random() * 2.2 - 1.1))
            g.glEnd()
        return S._read(g)

    return fn


@pytest.mark.mesa
@pytest.mark.parametrize("seed", range(24))
def test_random_unfilled_scenes(mesa, seed):
    _assert_exact(f"random-{seed}", _random_scene(seed))


def _random_points_lines(seed):
    """Points and lines with smoothing, sprites, attenuation, stipple, stencil and blending, some unfilled."""
    rng = np.random.default_rng(1000 + seed)

    def fn(g):
        perspective = rng.random() < 0.5
        if perspective:
            S.case_perspective_setup(g)
        else:
            S._ortho(g)
        smooth = rng.random() < 0.5
        sprite = not smooth and rng.random() < 0.4
        if rng.random() < 0.5:
            S._texture(g, 8, int(rng.integers(0, 9)))
        if smooth:
            g.glEnable(E.GL_LINE_SMOOTH)
            g.glEnable(E.GL_POINT_SMOOTH)
        if sprite:
            g.glEnable(E.GL_POINT_SPRITE)
            g.glTexEnvi(E.GL_POINT_SPRITE, E.GL_COORD_REPLACE, int(rng.integers(0, 2)))
            g.glPointParameteri(E.GL_POINT_SPRITE_COORD_ORIGIN, int(rng.choice([E.GL_LOWER_LEFT, E.GL_UPPER_LEFT])))
        if rng.random() < 0.4:
            g.glPointParameterfv(E.GL_POINT_DISTANCE_ATTENUATION,
                                 np.array(rng.choice([[0, 0, 1], [0.5, 0.2, 0.1], [0, 1, 0]]), np.float32))
            g.glPointParameterf(E.GL_POINT_SIZE_MAX, float(rng.choice([255.0, 9.0])))
        if rng.random() < 0.3:
            g.glEnable(E.GL_LINE_STIPPLE)
            g.glLineStipple(int(rng.integers(1, 4)), int(rng.integers(1, 0xFFFF)))
        if rng.random() < 0.5:
            g.glEnable(E.GL_BLEND)
            g.glBlendFunc(E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)
        if rng.random() < 0.3:
            g.glEnable(E.GL_STENCIL_TEST)
            g.glStencilFuncSeparate(E.GL_BACK, E.GL_NOTEQUAL, 1, 0xFF)
            g.glStencilOp(E.GL_KEEP, E.GL_KEEP, E.GL_INCR)
        if rng.random() < 0.3:
            g.glShadeModel(E.GL_FLAT)
        if rng.random() < 0.3:
            g.glEnable(E.GL_DEPTH_TEST)
        g.glLineWidth(float(rng.choice([1.0, 1.5, 2.0, 3.0])))
        g.glPointSize(float(rng.choice([1.0, 2.0, 3.5, 6.0, 11.0])))
        for _ in range(int(rng.integers(1, 4))):
            mode = int(rng.choice([E.GL_POINTS, E.GL_LINES, E.GL_LINE_STRIP, E.GL_LINE_LOOP, E.GL_TRIANGLES,
                                   E.GL_QUADS]))
            if mode >= E.GL_TRIANGLES:
                g.glPolygonMode(E.GL_FRONT_AND_BACK, int(rng.choice([E.GL_LINE, E.GL_POINT])))
            g.glBegin(mode)
            for _ in range(int(rng.integers(2, 16))):
                g.glColor4f(*(float(v) for v in rng.random(4)))
                g.glTexCoord2f(*(float(v) for v in rng.random(2)))
                if perspective:
                    g.glVertex3f(*(float(v) for v in rng.random(3) * 5 - 2.5))
                else:
                    p = rng.random(2) * 80 - 8
                    g.glVertex3f(float(p[0]), float(p[1]), float(rng.random() * 1.8 - 0.9))
            g.glEnd()
        return S._read(g)

    return fn


@pytest.mark.mesa
@pytest.mark.parametrize("seed", list(range(16)) + [74, 99])  # 74, 99: flat lines sharing vertices
def test_random_points_and_lines(mesa, seed):
    _assert_exact(f"random-pl-{seed}", _random_points_lines(seed))


def test_decompose_edge_flags():
    """draw_decompose_tmp.h with the last vertex last: the triangles and their edge / reset flags."""
    tris, flags = decompose(E.GL_QUADS, 8)
    assert tris.tolist() == [[0, 1, 3], [1, 2, 3], [4, 5, 7], [5, 6, 7]]
    assert flags == [RESET | EDGE0 | EDGE2, EDGE0 | EDGE1] * 2
    tris, flags = decompose(E.GL_POLYGON, 5)
    assert tris.tolist() == [[1, 2, 0], [2, 3, 0], [3, 4, 0]]
    assert flags == [RESET | EDGE0 | EDGE2, EDGE0, EDGE0 | EDGE1]
    tris, flags = decompose(E.GL_POLYGON, 3)
    assert flags == [RESET | ALL]
    tris, flags = decompose(E.GL_QUAD_STRIP, 6)
    assert tris.tolist() == [[2, 0, 3], [0, 1, 3], [4, 2, 5], [2, 3, 5]]
    tris, _ = decompose(E.GL_TRIANGLE_STRIP, 5)
    assert tris.tolist() == [[0, 1, 2], [2, 1, 3], [2, 3, 4]]


def test_culling_folds_into_the_modes(soft):
    """st_atom_rasterizer.c: culled faces take the other face's mode."""
    GL.glPolygonMode(E.GL_FRONT, E.GL_LINE)
    GL.glPolygonMode(E.GL_BACK, E.GL_POINT)
    from pygl_soft.core.entry import current_context

    ctx = current_context()
    assert effective_modes(ctx) == (E.GL_LINE, E.GL_POINT)
    GL.glEnable(E.GL_CULL_FACE)
    assert effective_modes(ctx) == (E.GL_LINE, E.GL_LINE)  # GL_BACK culled: back takes front's
    GL.glCullFace(E.GL_FRONT)
    assert effective_modes(ctx) == (E.GL_POINT, E.GL_POINT)


# --------------------------------------------------------------------------- glPointParameter


def _point_state(g):
    f = lambda p: [float(v) for v in np.atleast_1d(g.glGetFloatv(p))]  # noqa: E731
    return (f(E.GL_POINT_SIZE_MIN), f(E.GL_POINT_SIZE_MAX), f(E.GL_POINT_FADE_THRESHOLD_SIZE),
            f(E.GL_POINT_DISTANCE_ATTENUATION), int(g.glGetIntegerv(E.GL_POINT_SPRITE_COORD_ORIGIN)),
            [int(v) for v in np.atleast_1d(g.glGetIntegerv(E.GL_POINT_DISTANCE_ATTENUATION))],
            [int(v) for v in np.atleast_1d(g.glGetIntegerv(E.GL_POINT_SIZE_MAX))],
            [bool(v) for v in np.atleast_1d(g.glGetBooleanv(E.GL_POINT_FADE_THRESHOLD_SIZE))])


_CALLS = [
    ("glPointParameterf", E.GL_POINT_SIZE_MIN, -1.0), ("glPointParameterf", E.GL_POINT_SIZE_MIN, 2.5),
    ("glPointParameterf", E.GL_POINT_SIZE_MAX, 1000.0), ("glPointParameterf", E.GL_POINT_SIZE_MAX, 0.5),
    ("glPointParameterf", E.GL_POINT_SIZE_MAX, float("nan")), ("glPointParameterf", E.GL_POINT_SIZE_MIN, -0.0),
    ("glPointParameterf", E.GL_POINT_FADE_THRESHOLD_SIZE, -2.0),
    ("glPointParameterf", E.GL_POINT_FADE_THRESHOLD_SIZE, 3.0),
    ("glPointParameterf", E.GL_POINT_DISTANCE_ATTENUATION, 2.0),
    ("glPointParameteri", E.GL_POINT_DISTANCE_ATTENUATION, 3),
    ("glPointParameterfv", E.GL_POINT_DISTANCE_ATTENUATION, np.array([1.0, 0.5, 0.25], np.float32)),
    ("glPointParameteriv", E.GL_POINT_DISTANCE_ATTENUATION, np.array([2, -3, 4], np.int32)),
    ("glPointParameterfv", E.GL_POINT_DISTANCE_ATTENUATION, np.array([-1.0, float("nan"), 1e30], np.float32)),
    ("glPointParameteri", E.GL_POINT_SPRITE_COORD_ORIGIN, E.GL_LOWER_LEFT),
    ("glPointParameteri", E.GL_POINT_SPRITE_COORD_ORIGIN, 5),
    ("glPointParameterf", E.GL_POINT_SPRITE_COORD_ORIGIN, float(E.GL_UPPER_LEFT) + 0.7),
    ("glPointParameterf", E.GL_POINT_SPRITE_COORD_ORIGIN, -1.0),
    ("glPointParameterfv", E.GL_POINT_SPRITE_COORD_ORIGIN, np.array([float(E.GL_LOWER_LEFT)], np.float32)),
    ("glPointParameteri", E.GL_POINT_SIZE, 3), ("glPointParameteri", 0x1234, 3),
    ("glPointParameteri", E.GL_POINT_SIZE_MIN, -3),
    ("glPointParameteriv", E.GL_POINT_SIZE_MAX, np.array([7], np.int32)),
    ("glPointParameterfv", E.GL_POINT_FADE_THRESHOLD_SIZE, np.array([0.0], np.float32)),
]


def _restore(g):
    g.glPointParameterf(E.GL_POINT_SIZE_MIN, 0.0)
    g.glPointParameterf(E.GL_POINT_SIZE_MAX, 255.0)
    g.glPointParameterf(E.GL_POINT_FADE_THRESHOLD_SIZE, 1.0)
    g.glPointParameterfv(E.GL_POINT_DISTANCE_ATTENUATION, np.array([1.0, 0.0, 0.0], np.float32))
    g.glPointParameteri(E.GL_POINT_SPRITE_COORD_ORIGIN, E.GL_UPPER_LEFT)


@pytest.mark.mesa
def test_point_parameters_match_mesa(mesa_clean, soft):
    m = mesa_clean
    _restore(m)
    assert _point_state(GL) == _point_state(m)
    try:
        for name, pname, value in _CALLS:
            getattr(m, name)(pname, value)
            getattr(GL, name)(pname, value)
            theirs, ours = int(m.glGetError()), int(GL.glGetError())
            assert ours == theirs, (name, hex(pname), value)
            a, b = _point_state(GL), _point_state(m)
            assert repr(a) == repr(b), (name, hex(pname), value, a, b)  # repr: NaN == NaN
    finally:
        _restore(m)


def test_point_parameter_inside_begin_end_is_invalid_operation(soft):
    GL.glBegin(E.GL_POINTS)
    GL.glPointParameterf(E.GL_POINT_SIZE_MIN, 2.0)
    GL.glEnd()
    assert int(GL.glGetError()) == E.GL_INVALID_OPERATION
    assert float(GL.glGetFloatv(E.GL_POINT_SIZE_MIN)) == 0.0
