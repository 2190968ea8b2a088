"""Face culling, the scissor test, glPolygonMode and glPolygonOffset: state, errors and pixels against Mesa.

Pixels: the cull-* and scissor-* cases of conformance/scenes_geometry.py
(both windings under every glCullFace mode and glFrontFace, on the direct
path and on the draw module's clipping path). State: glGet answers and
the GL errors after each call equal Mesa's (conformance.scenes_fragment.assert_same).
"""
import pytest

import pygl_soft
from pygl_soft import GL
from pygl_soft.core import enums as E
from conformance import scenes_geometry as G
from conformance.scenes_fragment import assert_same

_GETS = [("glGetIntegerv", (E.GL_CULL_FACE_MODE,)), ("glGetIntegerv", (E.GL_FRONT_FACE,)),
         ("glGetIntegerv", (E.GL_POLYGON_MODE,)), ("glGetFloatv", (E.GL_POLYGON_OFFSET_FACTOR,)),
         ("glGetFloatv", (E.GL_POLYGON_OFFSET_UNITS,)), ("glGetIntegerv", (E.GL_SCISSOR_BOX,)),
         ("glIsEnabled", (E.GL_CULL_FACE,)), ("glIsEnabled", (E.GL_SCISSOR_TEST,)),
         ("glIsEnabled", (E.GL_POLYGON_OFFSET_FILL,))]


@pytest.mark.mesa
@pytest.mark.parametrize("case", [c for c in G.cases() if c.id.startswith(("cull-", "scissor-"))],
                         ids=lambda c: c.id)
def test_cull_scissor_pixel_exact(mesa, case):
    fig = G.run_case(case)
    assert fig.errors == (0, 0)
    assert fig.exact == fig.pixels, str(fig)


@pytest.mark.mesa
def test_initial_state(mesa):
    # GL_SCISSOR_BOX left out: pygl_soft starts with the window's size, as Mesa does for a real
    # window; the reference's stand-in framebuffer object (reference/attach_window) leaves Mesa's
    # (0, 0, 0, 0), measured
    assert_same([], [g for g in _GETS if g[1] != (E.GL_SCISSOR_BOX,)])


@pytest.mark.mesa
@pytest.mark.parametrize("calls", [
    [("glCullFace", (E.GL_FRONT,)), ("glFrontFace", (E.GL_CW,)), ("glEnable", (E.GL_CULL_FACE,))],
    [("glCullFace", (E.GL_FRONT_AND_BACK,)), ("glCullFace", (E.GL_CCW,)), ("glCullFace", (0,))],
    [("glFrontFace", (E.GL_FRONT,)), ("glFrontFace", (E.GL_CW,)), ("glFrontFace", (E.GL_CCW,))],
    [("glPolygonMode", (E.GL_FRONT_AND_BACK, E.GL_LINE)), ("glPolygonMode", (E.GL_BACK, E.GL_POINT)),
     ("glPolygonMode", (E.GL_FRONT, E.GL_FILL)), ("glPolygonMode", (E.GL_FRONT, E.GL_CW)),
     ("glPolygonMode", (E.GL_CCW, E.GL_LINE))],
    [("glPolygonOffset", (2.5, -3.0)), ("glPolygonOffset", (1e30, float("inf"))),
     ("glEnable", (E.GL_POLYGON_OFFSET_FILL,))],
    [("glScissor", (1, 2, 3, 4)), ("glScissor", (-5, -6, 7, 8)), ("glScissor", (0, 0, -1, 3)),
     ("glScissor", (0, 0, 3, -1)), ("glEnable", (E.GL_SCISSOR_TEST,))],
    [("glScissor", (0, 0, 1 << 20, 1 << 20))],
], ids=["cull", "cullface-errors", "frontface-errors", "polygonmode", "offset", "scissor", "scissor-huge"])
def test_state_and_errors(mesa, calls):
    # the window-sized box first (see test_initial_state)
    assert_same([("glScissor", (0, 0, 8, 8))] + calls, _GETS)


def test_unfilled_drawing_is_modelled():
    """glPolygonMode GL_LINE draws now (pipeline/polymode.py; its scenes: tests/test_pipeline_polymode.py)."""
    pygl_soft.create_context(8, 8)
    try:
        GL.glPolygonMode(E.GL_FRONT_AND_BACK, E.GL_LINE)
        GL.glBegin(E.GL_TRIANGLES)
        for v in ((-0.9, -0.9), (0.9, -0.9), (-0.9, 0.9)):
            GL.glVertex2f(*v)
        GL.glEnd()
        img = bytes(GL.glReadPixels(0, 0, 8, 8, E.GL_RGBA, E.GL_UNSIGNED_BYTE))
        assert any(img)
    finally:
        pygl_soft.make_current(None)


_PLANE_GETS = [("glGetClipPlane", (E.GL_CLIP_PLANE0 + i,)) for i in (0, 3, 7)] + [
    ("glIsEnabled", (E.GL_CLIP_PLANE0 + 7,)), ("glGetIntegerv", (E.GL_MAX_CLIP_PLANES,))]


@pytest.mark.mesa
@pytest.mark.parametrize("calls", [
    [],
    [("glClipPlane", (E.GL_CLIP_PLANE0, [1.0, 2.0, 3.0, 4.0])),
     ("glClipPlane", (E.GL_CLIP_PLANE0 + 8, [1.0, 0.0, 0.0, 0.0])),
     ("glClipPlane", (E.GL_CLIP_PLANE0 - 1, [1.0, 0.0, 0.0, 0.0])), ("glEnable", (E.GL_CLIP_PLANE0 + 7,)),
     ("glEnable", (E.GL_CLIP_PLANE0 + 8,))],
    # the modelview's inverse at the time of the call (a rotation, a scale, a singular matrix)
    [("glTranslatef", (1.0, -2.0, 0.5)), ("glRotatef", (37.0, 0.2, 0.9, -0.3)),
     ("glClipPlane", (E.GL_CLIP_PLANE0 + 3, [0.3, -0.7, 1e-3, 2.5])), ("glScalef", (0.0, 2.0, 1.0)),
     ("glClipPlane", (E.GL_CLIP_PLANE0 + 7, [1.0, 1.0, 1.0, 1.0])), ("glLoadIdentity", ()),
     ("glScalef", (3.0, 0.5, 7.0)), ("glClipPlane", (E.GL_CLIP_PLANE0, [1e38, -1e-38, 0.1, 3.0e38]))],
], ids=["initial", "errors", "inverse-modelview"])
def test_clip_plane_state(mesa, calls):
    assert_same(calls, _PLANE_GETS)
