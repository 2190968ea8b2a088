"""Alpha test, blending and colour mask against Mesa: validation, queries, pixel-exact scenes.

Scenes (conformance/scenes_fragment.py): every blend factor as source and
as destination (30 pairs; PYGL_LONG=1 all 225), every equation, glBlendFuncSeparate
with glBlendEquationSeparate, glBlendColor, glColorMask with and without
blending, the eight alpha functions, the alpha test before the depth test,
and everything with a combiner and fog.
"""
import numpy as np
import pytest

from conformance import scenes_fragment as F
from pygl_soft.core import enums as E

GETTERS = [("glGetIntegerv", (p,)) for p in (E.GL_ALPHA_TEST_FUNC, E.GL_BLEND_SRC, E.GL_BLEND_DST,
                                               E.GL_BLEND_SRC_RGB, 0x80C8, 0x80CB, E.GL_BLEND_DST_ALPHA,
                                               E.GL_BLEND_EQUATION_RGB, E.GL_BLEND_EQUATION_ALPHA)]
GETTERS += [("glGetFloatv", (E.GL_ALPHA_TEST_REF,)), ("glGetFloatv", (0x8005,)),
            ("glGetBooleanv", (E.GL_COLOR_WRITEMASK,)), ("glGetIntegerv", (E.GL_COLOR_WRITEMASK,)),
            ("glIsEnabled", (E.GL_BLEND,)), ("glIsEnabled", (E.GL_ALPHA_TEST,)), ("glIsEnabled", (E.GL_COLOR_SUM,))]


@pytest.mark.mesa
def test_defaults(mesa):
    F.assert_same([], GETTERS)


@pytest.mark.mesa
def test_settings_and_errors(mesa):
    calls = [("glEnable", (E.GL_BLEND,)), ("glEnable", (E.GL_ALPHA_TEST,)),
             ("glAlphaFunc", (E.GL_GEQUAL, 1.5)),
             ("glAlphaFunc", (0x1234, 0.5)),
             ("glBlendFunc", (E.GL_SRC_ALPHA_SATURATE, E.GL_SRC_ALPHA_SATURATE)),
             ("glBlendFunc", (0x1234, E.GL_ONE)),
             ("glBlendFunc", (E.GL_ONE, 0x1234)),
             ("glBlendFuncSeparate", (E.GL_DST_COLOR, E.GL_ONE_MINUS_SRC_ALPHA, 0x8003, 0x1234)),
             ("glBlendFuncSeparate", (E.GL_DST_COLOR, E.GL_ONE_MINUS_SRC_ALPHA, 0x8003, 0x8004)),
             ("glBlendEquation", (0x1234,)),
             ("glBlendEquation", (0x9294,)),  # GL_MULTIPLY_KHR (KHR_blend_equation_advanced)
             ("glBlendEquationSeparate", (0x9294, 0x8006)),
             ("glBlendEquationSeparate", (0x800B, 0x1234)),
             ("glBlendEquationSeparate", (0x800B, 0x8008)),
             ("glBlendColor", (-1.0, 0.25, 2.0, 0.5)),
             ("glColorMask", (1, 0, 5, 0))]
    F.assert_same(calls, GETTERS)


@pytest.mark.mesa
@pytest.mark.parametrize("case", F.blend_cases(), ids=lambda c: c.id)
def test_blend_scene_pixel_exact(mesa, case):
    fig = F.run_case(case)
    assert fig.errors == (0, 0)
    assert fig.exact == fig.pixels, str(fig)


def test_unorm8_magic_rounding():
    """fl(fl(x*255/256) + 32768): round to nearest even of x*255 after the first rounding."""
    from pygl_soft.pipeline.blend import unorm8_magic

    x = np.array([0.0, 1.0, 0.5, 1.5 / 255, 2.5 / 255, -1.0, 2.0, np.nan], np.float32)
    assert unorm8_magic(x).tolist() == [0, 255, 128, 2, 2, 0, 255, 0]
