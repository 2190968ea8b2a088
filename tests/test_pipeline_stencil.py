"""The stencil test (GL_STENCIL_TEST, glStencilFunc/Op/Mask[Separate], glClearStencil) against Mesa.

The scenes are conformance/scenes_stencil.py's (part of the main job):
drawn on pygl_soft, replayed on a fresh Mesa context; the colour, stencil
(read as GL_STENCIL_INDEX bytes) and depth buffers are compared value for
value. The queries and errors are compared here.
"""
import pytest

import pygl_soft
from pygl_soft import GL as S
from conformance import scenes_stencil


@pytest.mark.mesa
@pytest.mark.parametrize("case", scenes_stencil.cases(long=False), ids=lambda c: c.id)
def test_stencil_scene_matches_mesa(mesa, case):
    fig = scenes_stencil.run_case(case)
    assert fig.errors == (0, 0)
    assert fig.exact == fig.pixels, str(fig)


_QUERIES = ("GL_STENCIL_FUNC", "GL_STENCIL_REF", "GL_STENCIL_VALUE_MASK", "GL_STENCIL_FAIL",
            "GL_STENCIL_PASS_DEPTH_FAIL", "GL_STENCIL_PASS_DEPTH_PASS", "GL_STENCIL_WRITEMASK",
            "GL_STENCIL_BACK_FUNC", "GL_STENCIL_BACK_REF", "GL_STENCIL_BACK_VALUE_MASK", "GL_STENCIL_BACK_FAIL",
            "GL_STENCIL_BACK_PASS_DEPTH_FAIL", "GL_STENCIL_BACK_PASS_DEPTH_PASS", "GL_STENCIL_BACK_WRITEMASK",
            "GL_STENCIL_CLEAR_VALUE", "GL_STENCIL_BITS")


def _state(g):
    out = []
    for name in _QUERIES:
        p = getattr(g, name)
        out.append((name, int(g.glGetIntegerv(p)), float(g.glGetFloatv(p)), int(g.glGetBooleanv(p))))
    out.append(int(g.glIsEnabled(g.GL_STENCIL_TEST)))
    return out


@pytest.mark.mesa
def test_stencil_queries_and_errors(mesa_clean):
    from pygl_soft.reference import fresh_mesa

    pygl_soft.create_context(8, 8)
    gl = fresh_mesa(8, 8)
    logs = {}
    for g in (S, gl):
        log = [_state(g)]
        bad = [lambda: g.glStencilFunc(0x1234, 0, 0), lambda: g.glStencilOp(0x1234, g.GL_KEEP, g.GL_KEEP),
               lambda: g.glStencilOp(g.GL_KEEP, g.GL_KEEP, g.GL_ONE),
               lambda: g.glStencilFuncSeparate(g.GL_FRONT, 0x1234, 0, 0),
               lambda: g.glStencilFuncSeparate(0x1234, g.GL_LESS, 0, 0),
               lambda: g.glStencilFuncSeparate(g.GL_FRONT_LEFT, g.GL_LESS, 0, 0),
               lambda: g.glStencilOpSeparate(0x1234, g.GL_KEEP, g.GL_KEEP, g.GL_KEEP),
               lambda: g.glStencilMaskSeparate(0x1234, 1)]
        for call in bad:
            call()
            log.append(int(g.glGetError()))
        log.append(_state(g))  # invalid calls changed nothing
        g.glEnable(g.GL_STENCIL_TEST)
        g.glStencilFunc(g.GL_LESS, 300, 0x1FF)
        g.glStencilFuncSeparate(g.GL_BACK, g.GL_GREATER, -5, 0xFFFFFFFF)
        g.glStencilOp(g.GL_INCR, g.GL_DECR_WRAP, g.GL_INVERT)
        g.glStencilOpSeparate(g.GL_FRONT, g.GL_ZERO, g.GL_REPLACE, g.GL_INCR_WRAP)
        g.glStencilMask(0x80000000)
        g.glStencilMaskSeparate(g.GL_FRONT, 0x1234)
        g.glClearStencil(-3)
        log.append(_state(g))
        g.glStencilFuncSeparate(g.GL_FRONT_AND_BACK, g.GL_EQUAL, 7, 0xF0)
        g.glStencilOpSeparate(g.GL_FRONT_AND_BACK, g.GL_KEEP, g.GL_DECR, g.GL_REPLACE)
        g.glStencilMaskSeparate(g.GL_FRONT_AND_BACK, 0xFFFFFFFF)
        g.glClearStencil(0x1234)
        log.append(_state(g))
        g.glBegin(g.GL_TRIANGLES)
        g.glStencilFunc(g.GL_LESS, 0, 0)
        g.glEnd()
        log.append(int(g.glGetError()))
        log.append(int(g.glGetError()))
        logs[g] = log
    assert logs[S] == logs[gl]
