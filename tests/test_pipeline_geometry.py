"""Stiff geometry and the vbo exec quirks (conformance/scenes_geometry.py): every pixel equals Mesa's.

Also checks the vertex-format bookkeeping of pygl_soft/core/immediate_calls.py
directly: which primitives glEnd holds back and joins (``vbo_merge_draws``),
what flushes them, and which attributes the fragment shader reads as
constants (``filter_fp_input_mask``).
"""
import pytest

import pygl_soft
from pygl_soft import GL
from pygl_soft.core import enums as E
from conformance import scenes_geometry as G


@pytest.mark.mesa
@pytest.mark.parametrize("case", [c for c in G.cases() if not c.id.startswith(("cull-", "scissor-"))],
                         ids=lambda c: c.id)
def test_geometry_pixel_exact(mesa, case):
    fig = G.run_case(case)
    if case.id in G.EXPECTED_FAILURES:
        pytest.xfail(G.EXPECTED_FAILURES[case.id])
    assert fig.errors[0] == fig.errors[1]
    assert fig.exact == fig.pixels, str(fig)


def _quad(z=0.0):
    for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
        GL.glVertex3f(x, y, z)


@pytest.fixture
def ctx():
    c = pygl_soft.create_context(8, 8)
    yield c
    pygl_soft.make_current(None)


def test_glend_holds_and_joins_quads(ctx):
    for _ in range(2):
        GL.glBegin(E.GL_QUADS)
        _quad()
        GL.glEnd()
    held = ctx.ff.immediate.pending
    assert held is not None and held.count == 8 and held.mode == E.GL_QUADS
    GL.glGetError()  # does not flush
    assert ctx.ff.immediate.pending is held
    GL.glMatrixMode(E.GL_MODELVIEW)  # redundant: does not flush
    assert ctx.ff.immediate.pending is held
    GL.glLoadIdentity()  # flushes, and resets the vertex format
    assert ctx.ff.immediate.pending is None and ctx.ff.immediate.fmt == {}


def test_different_modes_are_not_joined(ctx):
    GL.glBegin(E.GL_TRIANGLES)
    for v in ((0, 0), (1, 0), (0, 1)):
        GL.glVertex2f(*v)
    GL.glEnd()
    GL.glBegin(E.GL_QUADS)
    _quad()
    GL.glEnd()
    assert ctx.ff.immediate.pending.count == 4


def test_three_vertex_fan_joins_triangles(ctx):
    GL.glBegin(E.GL_TRIANGLE_FAN)
    for v in ((0, 0), (1, 0), (0, 1)):
        GL.glVertex2f(*v)
    GL.glEnd()
    GL.glBegin(E.GL_TRIANGLES)
    for v in ((0, 0), (1, 0), (0, 1)):
        GL.glVertex2f(*v)
    GL.glEnd()
    assert ctx.ff.immediate.pending.count == 6 and ctx.ff.immediate.pending.mode == E.GL_TRIANGLES


def test_color_before_begin_is_a_constant(ctx):
    GL.glColor4f(0.5, 0.25, 1.0, 1.0)
    GL.glBegin(E.GL_QUADS)
    _quad()
    GL.glEnd()
    assert ctx.ff.immediate.pending.const_color
    GL.glColor4f(0.5, 0.25, 1.0, 1.0)  # the format keeps the colour until a flush: now carried
    GL.glBegin(E.GL_QUADS)
    GL.glColor4f(0.5, 0.25, 1.0, 1.0)
    _quad()
    GL.glEnd()
    assert not ctx.ff.immediate.pending.const_color


def test_larger_attribute_flushes(ctx):
    GL.glBegin(E.GL_QUADS)
    GL.glTexCoord2f(0, 0)
    _quad()
    GL.glEnd()
    first = ctx.ff.immediate.pending
    GL.glTexCoord4f(0, 0, 0, 1)  # grows the format: the held quad is drawn first
    assert ctx.ff.immediate.pending is None and first.count == 4


@pytest.mark.mesa
def test_viewport_bounds_clamp(mesa):
    from conformance.scenes_fragment import assert_same

    assert_same([("glViewport", (-1000000, 2000000, 20000, 5)), ("glViewport", (-40000, 40000, 3, -1))],
                [("glGetIntegerv", (E.GL_VIEWPORT,)), ("glGetFloatv", (E.GL_VIEWPORT,)),
                 ("glGetFloatv", (0x825D,))])  # GL_VIEWPORT_BOUNDS_RANGE
