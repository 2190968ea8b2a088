"""GL_COMBINE texture environments against Mesa: glTexEnv validation, glGetTexEnv, pixel-exact scenes.

Scenes: conformance/scenes_fragment.py (every RGB mode with sampled alpha
modes, random sources / operands / scales, on unit 1 over unit 0, unit 0
alone, both units in COMBINE). PYGL_LONG=1 runs every RGB x alpha pair with
three seeds.
"""
import numpy as np
import pytest

from conformance import scenes_fragment as F
from pygl_soft.core import enums as E

ENV = E.GL_TEXTURE_ENV

#: every combiner pname glGetTexEnv answers (SOURCE3/OPERAND3: NV_texture_env_combine4)
PNAMES = (E.GL_TEXTURE_ENV_MODE, E.GL_COMBINE_RGB, E.GL_COMBINE_ALPHA, E.GL_RGB_SCALE, E.GL_ALPHA_SCALE,
          E.GL_SOURCE0_RGB, E.GL_SOURCE1_RGB, E.GL_SOURCE2_RGB, 0x8583,
          E.GL_SOURCE0_ALPHA, E.GL_SOURCE1_ALPHA, E.GL_SOURCE2_ALPHA, 0x858B,
          E.GL_OPERAND0_RGB, E.GL_OPERAND1_RGB, E.GL_OPERAND2_RGB, 0x8593,
          E.GL_OPERAND0_ALPHA, E.GL_OPERAND1_ALPHA, E.GL_OPERAND2_ALPHA, 0x859B)


def _getters():
    out = [("glGetTexEnviv", (ENV, p)) for p in PNAMES] + [("glGetTexEnvfv", (ENV, p)) for p in PNAMES]
    out += [("glGetTexEnvfv", (ENV, E.GL_TEXTURE_ENV_COLOR)), ("glGetTexEnviv", (ENV, E.GL_TEXTURE_ENV_COLOR)),
            ("glGetTexEnviv", (E.GL_POINT_SPRITE, E.GL_COORD_REPLACE))]
    return out


def _run(calls, units=(0, 3)):
    """The calls, then every getter on each of ``units`` (one run per unit)."""
    for u in units:
        F.assert_same(list(calls) + [("glActiveTexture", (E.GL_TEXTURE0 + u,))], _getters())


@pytest.mark.mesa
def test_defaults(mesa):
    _run([])


@pytest.mark.mesa
def test_valid_settings_read_back(mesa):
    calls = [("glActiveTexture", (E.GL_TEXTURE3,)),
             ("glTexEnvi", (ENV, E.GL_TEXTURE_ENV_MODE, E.GL_COMBINE)),
             ("glTexEnvi", (ENV, E.GL_COMBINE_RGB, E.GL_DOT3_RGBA)),
             ("glTexEnvi", (ENV, E.GL_COMBINE_ALPHA, E.GL_ADD_SIGNED)),
             ("glTexEnvi", (ENV, E.GL_SOURCE0_RGB, E.GL_TEXTURE7)),
             ("glTexEnvi", (ENV, E.GL_SOURCE1_RGB, E.GL_ZERO)),
             ("glTexEnvi", (ENV, E.GL_SOURCE2_RGB, E.GL_ONE)),
             ("glTexEnvi", (ENV, 0x8583, E.GL_PRIMARY_COLOR)),
             ("glTexEnvf", (ENV, E.GL_SOURCE0_ALPHA, float(E.GL_CONSTANT))),
             ("glTexEnvi", (ENV, E.GL_SOURCE2_ALPHA, E.GL_PREVIOUS)),
             ("glTexEnvi", (ENV, E.GL_OPERAND0_RGB, E.GL_ONE_MINUS_SRC_ALPHA)),
             ("glTexEnvi", (ENV, E.GL_OPERAND2_RGB, E.GL_ONE_MINUS_SRC_COLOR)),
             ("glTexEnvi", (ENV, E.GL_OPERAND1_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)),
             ("glTexEnvf", (ENV, E.GL_RGB_SCALE, 4.0)),
             ("glTexEnvi", (ENV, E.GL_ALPHA_SCALE, 2)),
             ("glTexEnvfv", (ENV, E.GL_TEXTURE_ENV_COLOR, np.array([-0.5, 0.25, 1.5, 0.75], np.float32))),
             ("glTexEnvi", (E.GL_POINT_SPRITE, E.GL_COORD_REPLACE, 1)),
             ("glActiveTexture", (E.GL_TEXTURE0,)),
             ("glTexEnvi", (ENV, E.GL_TEXTURE_ENV_MODE, 0x8503)),  # COMBINE4_NV
             ("glTexEnvi", (ENV, E.GL_COMBINE_RGB, 0x8745)),  # MODULATE_SIGNED_ADD_ATI
             ("glTexEnvi", (ENV, E.GL_COMBINE_ALPHA, 0x8746)),
             ("glTexEnviv", (ENV, E.GL_TEXTURE_ENV_COLOR, np.array([2 ** 30, -5, 2 ** 31 - 1, 7], np.int32))),
             ("glTexEnviv", (ENV, E.GL_OPERAND0_ALPHA, np.array([E.GL_ONE_MINUS_SRC_ALPHA], np.int32)))]
    _run(calls)


ERROR_CALLS = [
    ("glTexEnvi", (ENV, E.GL_COMBINE_RGB, 0x1234)),
    ("glTexEnvi", (ENV, E.GL_COMBINE_ALPHA, E.GL_DOT3_RGB)),
    ("glTexEnvi", (ENV, E.GL_COMBINE_ALPHA, 0x8741)),  # DOT3_RGBA_EXT
    ("glTexEnvi", (ENV, E.GL_COMBINE_RGB, 0x8740)),  # DOT3_RGB_EXT: valid
    ("glTexEnvi", (ENV, E.GL_SOURCE0_RGB, E.GL_TEXTURE0 + 8)),
    ("glTexEnvi", (ENV, E.GL_SOURCE1_ALPHA, E.GL_SRC_COLOR)),
    ("glTexEnvi", (ENV, E.GL_OPERAND0_ALPHA, E.GL_SRC_COLOR)),
    ("glTexEnvi", (ENV, E.GL_OPERAND1_ALPHA, E.GL_ONE_MINUS_SRC_COLOR)),
    ("glTexEnvi", (ENV, E.GL_OPERAND2_RGB, E.GL_TEXTURE)),
    ("glTexEnvf", (ENV, E.GL_RGB_SCALE, 3.0)),
    ("glTexEnvf", (ENV, E.GL_ALPHA_SCALE, 0.0)),
    ("glTexEnvf", (ENV, E.GL_ALPHA_SCALE, 1.5)),
    ("glTexEnvf", (ENV, E.GL_RGB_SCALE, 2.0)),
    ("glTexEnvi", (ENV, E.GL_TEXTURE_ENV_MODE, 0x1234)),
    ("glTexEnvi", (ENV, 0x1234, E.GL_REPLACE)),
    ("glTexEnvi", (0x1234, E.GL_TEXTURE_ENV_MODE, E.GL_REPLACE)),
    ("glTexEnvi", (E.GL_POINT_SPRITE, E.GL_COORD_REPLACE, 2)),
    ("glTexEnvi", (E.GL_POINT_SPRITE, E.GL_TEXTURE_ENV_MODE, 1)),
    ("glTexEnvf", (ENV, E.GL_TEXTURE_ENV_COLOR, 0.5)),  # glTexEnvf: (0.5, 0, 0, 0)
    # units above the fixed-function ones: silently ignored
    ("glActiveTexture", (E.GL_TEXTURE0 + 9,)),
    ("glTexEnvi", (ENV, E.GL_COMBINE_RGB, E.GL_SUBTRACT)),
    ("glTexEnvi", (ENV, E.GL_COMBINE_RGB, 0x1234)),
    ("glActiveTexture", (E.GL_TEXTURE0,)),
]


@pytest.mark.mesa
def test_errors_and_what_they_leave(mesa):
    _run(ERROR_CALLS, units=(0, 9))


@pytest.mark.mesa
@pytest.mark.parametrize("case", F.combine_cases(), ids=lambda c: c.id)
def test_combine_scene_pixel_exact(mesa, case):
    fig = F.run_case(case)
    assert fig.errors == (0, 0)
    if case.id in F.EXPECTED_FAILURES:  # long sweep only: bounded, see the reason there
        assert fig.pixels - fig.exact <= 8 and fig.max_diff <= 1, str(fig)
    else:
        assert fig.exact == fig.pixels, str(fig)


@pytest.mark.mesa
@pytest.mark.parametrize("mode", ["ADD_SIGNED", "INTERPOLATE", "MODULATE_SIGNED_ADD_ATI"])
def test_operand_folding_sweep(mesa, mode):
    """Every source/operand pair of the modes whose constants NIR folds (ADD_SIGNED, INTERPOLATE, ATI)."""
    import itertools

    m = getattr(E, "GL_" + mode, None) or 0x8745
    ops = (E.GL_SRC_COLOR, E.GL_ONE_MINUS_SRC_COLOR, E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)
    srcs = (E.GL_TEXTURE, E.GL_PRIMARY_COLOR) if mode != "ADD_SIGNED" else (E.GL_TEXTURE, E.GL_PRIMARY_COLOR,
                                                                             E.GL_CONSTANT)
    n = 2 if mode == "ADD_SIGNED" else 3
    bad = []
    combos = list(itertools.product(itertools.product(srcs, ops), repeat=n))
    # a stride prime to the operand count, so that every position varies; PYGL_LONG=1: all 144 / 512
    step = 1 if F.LONG else (5 if mode == "ADD_SIGNED" else 17)
    for k, combo in enumerate(combos):
        if k % step:
            continue
        calls = [F._env(E.GL_TEXTURE_ENV_MODE, E.GL_COMBINE), F._env(E.GL_COMBINE_RGB, m),
                 F._env(E.GL_COMBINE_ALPHA, m if mode != "ADD_SIGNED" else E.GL_ADD_SIGNED),
                 ("glTexEnvfv", (ENV, E.GL_TEXTURE_ENV_COLOR, np.array([0.3, 0.6, 0.2, 0.7], np.float32)))]
        for i, (src, op) in enumerate(combo):
            calls += [F._env(E.GL_SOURCE0_RGB + i, src), F._env(E.GL_OPERAND0_RGB + i, op),
                      F._env(E.GL_SOURCE0_ALPHA + i, src),
                      F._env(E.GL_OPERAND0_ALPHA + i, op if op in ops[2:] else ops[2])]
        fig = F.run_case(F.Case("x", tuple(calls), units=(0,), viewport=(16, 16), tex_size=16))
        if fig.exact != fig.pixels:
            bad.append((combo, str(fig)))
    assert not bad, bad[:3]
