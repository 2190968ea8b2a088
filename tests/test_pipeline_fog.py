"""Fog against Mesa: glFog / glFogCoord / glHint validation and queries, pixel-exact fogged scenes.

Scenes (conformance/scenes_fragment.py): LINEAR, EXP, EXP2 under each
GL_FOG_DISTANCE_MODE_NV (eye plane absolute, eye plane, radial) over a
receding textured quad, GL_FOG_COORD_SRC = GL_FOG_COORD with a glFogCoord
per vertex, untextured with glHint(GL_FOG_HINT), the initial EXP mode,
START == END, fog over a COMBINE environment.
"""
import numpy as np
import pytest

from conformance import scenes_fragment as F
from pygl_soft.core import enums as E

GETTERS = [("glGetFloatv", (p,)) for p in (E.GL_FOG_COLOR, E.GL_FOG_DENSITY, E.GL_FOG_START, E.GL_FOG_END,
                                             E.GL_FOG_INDEX, 0x8453)]
GETTERS += [("glGetIntegerv", (p,)) for p in (E.GL_FOG_MODE, E.GL_FOG_COORD_SRC, 0x855A, E.GL_FOG_HINT,
                                                E.GL_PERSPECTIVE_CORRECTION_HINT, E.GL_GENERATE_MIPMAP_HINT)]
GETTERS += [("glIsEnabled", (E.GL_FOG,))]


@pytest.mark.mesa
def test_defaults(mesa):
    F.assert_same([], GETTERS)


@pytest.mark.mesa
def test_settings_and_errors(mesa):
    calls = [("glEnable", (E.GL_FOG,)),
             ("glFogi", (E.GL_FOG_MODE, E.GL_LINEAR)),
             ("glFogf", (E.GL_FOG_MODE, float(E.GL_EXP2))),
             ("glFogi", (E.GL_FOG_MODE, 0x1234)),
             ("glFogf", (E.GL_FOG_DENSITY, 0.75)),
             ("glFogf", (E.GL_FOG_DENSITY, -0.5)),
             ("glFogf", (E.GL_FOG_START, -3.5)),
             ("glFogi", (E.GL_FOG_END, 12)),
             ("glFogf", (E.GL_FOG_INDEX, 2.5)),
             ("glFogfv", (E.GL_FOG_COLOR, np.array([1.5, -0.25, 0.5, 0.75], np.float32))),
             ("glFogiv", (E.GL_FOG_COLOR, np.array([2 ** 30, 0, 2 ** 31 - 1, -7], np.int32))),
             ("glFogi", (E.GL_FOG_COORD_SRC, E.GL_FOG_COORD)),
             ("glFogi", (E.GL_FOG_COORD_SRC, E.GL_FOG_MODE)),
             ("glFogi", (0x855A, E.GL_EYE_PLANE)),
             ("glFogi", (0x855A, E.GL_EYE_LINEAR)),
             ("glFogi", (0x1234, 1)),
             ("glFogCoordf", (-4.5,)),
             ("glFogCoordd", (2.25,)),
             ("glHint", (E.GL_FOG_HINT, E.GL_NICEST)),
             ("glHint", (E.GL_FOG_HINT, 0x1234)),
             ("glHint", (0x1234, E.GL_FASTEST)),
             ("glHint", (0x1234, 0x1234)),
             ("glHint", (E.GL_PERSPECTIVE_CORRECTION_HINT, E.GL_FASTEST))]
    F.assert_same(calls, GETTERS)


@pytest.mark.mesa
@pytest.mark.parametrize("case", F.fog_cases(), ids=lambda c: c.id)
def test_fog_scene_pixel_exact(mesa, case):
    fig = F.run_case(case)
    assert fig.errors == (0, 0)
    assert fig.exact == fig.pixels, str(fig)


def test_exp2_polynomial_points():
    """gallivm's exp2: exact at integers, clamped below -126.99999, NaN kept."""
    from pygl_soft.pipeline.fog import exp2_gallivm

    x = np.array([0.0, 1.0, -1.0, -3.0, 4.0, -200.0, np.nan], np.float32)
    y = exp2_gallivm(x)
    assert y[:5].tolist() == [1.0, 2.0, 0.5, 0.125, 16.0]
    assert y[5] == 0.0 and np.isnan(y[6])  # floor(-126.99999) = -127: a zero exponent field


# ----------------------------------------------------------------------------------------------
# The colour sum (GL_COLOR_SUM, glSecondaryColor), which Mesa adds just before fog

@pytest.mark.mesa
def test_secondary_color_state(mesa):
    import pygl_soft
    from pygl_soft import GL
    from pygl_soft.reference import fresh_mesa

    calls = [("glEnable", (E.GL_COLOR_SUM,)), ("glSecondaryColor3ub", (200, 17, 90)),
             ("glSecondaryColor3s", (-200, 16000, 32767)), ("glSecondaryColor3bv", (np.array([-128, 5, 127], np.int8),)),
             ("glSecondaryColor3f", (1.5, -0.25, 0.5)), ("glSecondaryColor3ui", (2 ** 31, 7, 2 ** 32 - 1)),
             ("glSecondaryColor3dv", (np.array([0.25, 0.5, 2.0]),))]
    pygl_soft.create_context(8, 8)
    gl = fresh_mesa(8, 8)
    try:
        for name, args in calls:
            getattr(GL, name)(*args)
            getattr(gl, name)(*args)
            # PyOpenGL sizes GL_CURRENT_SECONDARY_COLOR as one value: give Mesa a 4-float array
            theirs = np.zeros(4, np.float32)
            gl.glGetFloatv(E.GL_CURRENT_SECONDARY_COLOR, theirs)
            ours = np.asarray(GL.glGetFloatv(E.GL_CURRENT_SECONDARY_COLOR), np.float32)
            assert ours.tolist() == theirs.tolist(), name
            assert int(GL.glGetError()) == int(gl.glGetError()) == 0
        assert bool(GL.glIsEnabled(E.GL_COLOR_SUM)) and bool(gl.glIsEnabled(E.GL_COLOR_SUM))
    finally:
        pygl_soft.make_current(None)


@pytest.mark.mesa
@pytest.mark.parametrize("case", F.color_sum_cases(), ids=lambda c: c.id)
def test_color_sum_scene_pixel_exact(mesa, case):
    fig = F.run_case(case)
    assert fig.errors == (0, 0)
    assert fig.exact == fig.pixels, str(fig)
