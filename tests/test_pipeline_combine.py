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


# ----------------------------------------------------------------------------------------------
# Signed sums NIR leaves unfolded (texenv.plan_folds): (s0 + s1) + -0.5 keeps its order when CSE
# gives a fadd a second use. Measured bit for bit on an RGBA32F render target.

def test_after_modulate_intensity_regression(mesa):
    """The long sweep's former expected failure: unit 1's rgb (scale 4) and alpha (scale 1) share one ADD_SIGNED sum.

    ``sat(((1 - ta*pa) + ta) - 0.5)``, not the folded ``(0.5 - ta*pa) + ta``
    (3/1024 alpha values were off by 1).
    """
    case = next(c for c in F.combine_cases(long=True) if c.id == "combine-after-MODULATE-INTENSITY8")
    fig = F.run_case(case)
    assert fig.errors == (0, 0) and fig.exact == fig.pixels, str(fig)


@pytest.mark.parametrize("case", F.shared_sum_cases(), ids=lambda c: c.id)
def test_shared_sum_scenes(mesa, case):
    fig = F.run_case(case)
    assert fig.errors == (0, 0)
    if case.id in F.EXPECTED_FAILURES:  # needs fragment.apply_units to pass texenv.plan_folds
        assert fig.max_diff <= 1, str(fig)
    else:
        assert fig.exact == fig.pixels, str(fig)


F32 = np.float32
A, OMA, C, OMC = E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA, E.GL_SRC_COLOR, E.GL_ONE_MINUS_SRC_COLOR
P, T0, T1, T2, TX, PC, K = (E.GL_PREVIOUS, E.GL_TEXTURE0, E.GL_TEXTURE1, E.GL_TEXTURE2, E.GL_TEXTURE,
                            E.GL_PRIMARY_COLOR, E.GL_CONSTANT)
AS, ADD, MA, MSA, C4 = E.GL_ADD_SIGNED, E.GL_ADD, 0x8744, 0x8745, 0x8503


def _comb(mode_rgb, mode_a, src_rgb, src_a, op_rgb, op_a, scale_rgb=1, scale_a=1):
    from pygl_soft.pipeline.fragstate import Combine

    c = Combine()
    c.mode_rgb, c.mode_a = mode_rgb, mode_a
    c.source_rgb = list(src_rgb) + [E.GL_ZERO] * (4 - len(src_rgb))
    c.source_a = list(src_a) + [E.GL_ZERO] * (4 - len(src_a))
    c.operand_rgb = list(op_rgb) + [A] * (4 - len(op_rgb))
    c.operand_a = list(op_a) + [A] * (4 - len(op_a))
    c.shift_rgb, c.shift_a = (scale_rgb.bit_length() - 1, scale_a.bit_length() - 1)
    return c


def _float_probe(units, codes, color):
    """Draw the unit chain on Mesa into an RGBA32F target (one texel per pixel); (N, 4) float32.

    ``units``: unit -> ("legacy", GL mode, env colour) or (GL_COMBINE / COMBINE4_NV, Combine, env colour).
    """
    from pygl_soft.reference import fresh_mesa

    size = next(iter(codes.values())).shape[0]
    g = fresh_mesa(size, size)
    target = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, target)
    g.glTexImage2D(E.GL_TEXTURE_2D, 0, 0x8814, size, size, 0, E.GL_RGBA, E.GL_FLOAT, None)  # RGBA32F
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, g.glGenFramebuffers(1))
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, target, 0)
    assert g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER) == E.GL_FRAMEBUFFER_COMPLETE
    for unit, (kind, st, col) in units.items():
        g.glActiveTexture(E.GL_TEXTURE0 + unit)
        g.glBindTexture(E.GL_TEXTURE_2D, g.glGenTextures(1))
        g.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA8, size, size, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, codes[unit])
        g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST)
        g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, E.GL_NEAREST)
        g.glEnable(E.GL_TEXTURE_2D)
        g.glTexEnvfv(ENV, E.GL_TEXTURE_ENV_COLOR, np.asarray(col, F32))
        if kind == "legacy":
            g.glTexEnvi(ENV, E.GL_TEXTURE_ENV_MODE, st)
            continue
        g.glTexEnvi(ENV, E.GL_TEXTURE_ENV_MODE, kind)
        g.glTexEnvi(ENV, E.GL_COMBINE_RGB, st.mode_rgb)
        g.glTexEnvi(ENV, E.GL_COMBINE_ALPHA, st.mode_a)
        for i in range(4 if kind == C4 else 3):
            g.glTexEnvi(ENV, E.GL_SOURCE0_RGB + i, st.source_rgb[i])
            g.glTexEnvi(ENV, E.GL_SOURCE0_ALPHA + i, st.source_a[i])
            g.glTexEnvi(ENV, E.GL_OPERAND0_RGB + i, st.operand_rgb[i])
            g.glTexEnvi(ENV, E.GL_OPERAND0_ALPHA + i, st.operand_a[i])
        g.glTexEnvf(ENV, E.GL_RGB_SCALE, float(1 << st.shift_rgb))
        g.glTexEnvf(ENV, E.GL_ALPHA_SCALE, float(1 << st.shift_a))
    g.glViewport(0, 0, size, size)
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(0, 1, 0, 1, -1, 1)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glBegin(E.GL_QUADS)
    for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
        g.glColor4f(*color)  # the same at every corner: the primary colour is exact
        for unit in units:
            g.glMultiTexCoord2f(E.GL_TEXTURE0 + unit, x, y)
        g.glVertex2f(x, y)
    g.glEnd()
    out = np.frombuffer(g.glReadPixels(0, 0, size, size, E.GL_RGBA, E.GL_FLOAT), F32).reshape(-1, 4)
    assert g.glGetError() == 0
    return out


def _float_model(units, codes, color, plan=True):
    """The same chain through pygl_soft.pipeline.texenv (``plan``: with plan_folds; False: every sum folded)."""
    from pygl_soft.pipeline import texenv as T

    n = next(iter(codes.values())).shape[0] ** 2
    texels = {u: (c.reshape(-1, 4).astype(F32) * (F32(1) / F32(255))).astype(F32) for u, c in codes.items()}
    primary = np.broadcast_to(np.asarray(color, F32), (n, 4)).copy()
    chain = [(u, st if kind == "legacy" else kind, None if kind == "legacy" else st, T.GL_RGBA)
             for u, (kind, st, _) in units.items()]
    folds = T.plan_folds(chain)
    out = T.Value(primary)
    for u, (kind, st, col) in units.items():
        if kind == "legacy":  # RGBA textures: MODULATE gives fmuls, REPLACE plain values
            k = T.MUL if st == E.GL_MODULATE else T.LEAF
            out = T.Value(T.apply_env(st, texels[u], out.v, col), k, k)
        else:
            out = T.apply_combine(st, u, texels, out, primary, col, kind, first=u == chain[0][0],
                                  folds=folds[u] if plan else (2, 2))
    return out.v


MOD0 = ("legacy", E.GL_MODULATE, (0, 0, 0, 0))
Z = (0, 0, 0, 0)
#: id -> (units, code ranges per unit, primary colour, whether a sum stays unfolded)
FLOAT_PROBES = {}
for _sr, _sa in ((1, 1), (1, 2), (1, 4), (2, 1), (2, 2), (2, 4), (4, 1), (4, 2), (4, 4)):
    _shared = _sr > 1 and _sr != _sa
    FLOAT_PROBES[f"one-combine-{_sr}-{_sa}"] = (
        {0: MOD0, 1: (E.GL_COMBINE, _comb(AS, AS, (P, TX), (P, TX), (OMA, A), (OMA, A), _sr, _sa), Z)},
        {0: (170, 255), 1: (0, 60)}, (0.8, 0.6, 0.4, 0.7), _shared)
    FLOAT_PROBES[f"two-combines-{_sr}-{_sa}"] = (
        {0: MOD0, 1: (E.GL_COMBINE, _comb(AS, AS, (P, TX), (P, T1), (OMA, A), (OMA, A), _sr, _sa), Z)},
        {0: (170, 255), 1: (0, 60)}, (0.8, 0.6, 0.4, 0.7), _sr != _sa)
    FLOAT_PROBES[f"fmul-operand-swapped-{_sr}-{_sa}"] = (
        {0: MOD0, 1: (E.GL_COMBINE, _comb(AS, AS, (TX, P), (P, TX), (A, A), (A, A), _sr, _sa), Z)},
        {0: (0, 120), 1: (0, 255)}, (0.8, 0.6, 0.4, 0.7), _sr != _sa)
for _sr, _sa in ((1, 1), (2, 1), (1, 4)):
    FLOAT_PROBES[f"vector-rgb-{_sr}-{_sa}"] = (
        {0: MOD0, 1: (E.GL_COMBINE, _comb(AS, AS, (P, TX), (P, TX), (OMC, C), (OMA, A), _sr, _sa), Z)},
        {0: (120, 255), 1: (0, 60)}, (0.8, 0.6, 0.4, 0.7), False)
    FLOAT_PROBES[f"inner-ADD-ADD_SIGNED-{_sr}-{_sa}"] = (
        {0: MOD0, 1: (E.GL_COMBINE, _comb(ADD, AS, (TX, P), (P, TX), (A, OMA), (OMA, A), _sr, _sa), Z)},
        {0: (170, 255), 1: (0, 60)}, (0.8, 0.6, 0.4, 0.7), True)
    FLOAT_PROBES[f"inner-ATI-{_sr}-{_sa}"] = (
        {0: MOD0, 1: (E.GL_COMBINE, _comb(MA, MSA, (P, TX, K), (P, TX, K), (OMA, A, A), (OMA, A, A), _sr, _sa),
                      (0, 0, 0, 0.5))},
        {0: (170, 255), 1: (0, 60)}, (0.8, 0.6, 0.4, 0.7), True)
    FLOAT_PROBES[f"unit0-primary-{_sr}-{_sa}"] = (
        {0: (E.GL_COMBINE, _comb(AS, AS, (P, TX), (PC, TX), (OMA, A), (OMA, A), _sr, _sa), Z)},
        {0: (0, 255)}, (0.3, 0.5, 0.9, 0.45), _sr != _sa)
    # COMBINE4_NV: a sum of two fmuls folds when only its inner sum is used once
    FLOAT_PROBES[f"combine4-one-combine-{_sr}-{_sa}"] = (
        {0: MOD0, 1: (C4, _comb(AS, AS, (P, TX, K, P), (P, TX, K, P), (OMA, A, A, A), (OMA, A, A, A), _sr, _sa),
                      (0.1, 0.5, 0.9, 0.35))},
        {0: (0, 255), 1: (0, 255)}, (0.8, 0.6, 0.4, 0.7), False)
    FLOAT_PROBES[f"combine4-inner-{_sr}-{_sa}"] = (
        {0: MOD0, 1: (C4, _comb(ADD, AS, (P, TX, K, P), (TX, P, P, K), (OMA, A, A, A), (A, OMA, A, A), _sr, _sa),
                      (0.1, 0.5, 0.9, 0.35))},
        {0: (0, 255), 1: (0, 255)}, (0.8, 0.6, 0.4, 0.7), True)
# across units (CSE sees the whole shader; dead code is gone first)
def _cu(*args, **kw):
    return (E.GL_COMBINE, _comb(*args, **kw), Z)


_PC = (0.3, 0.5, 0.9, 0.45)
_U0ADD = _cu(E.GL_MODULATE, ADD, (TX, PC), (TX, PC), (C, C), (A, A))
_U0ADD2 = _cu(E.GL_MODULATE, ADD, (TX, PC), (T2, PC), (C, C), (A, A))
_U2AS = _cu(E.GL_REPLACE, AS, (P,), (T2, PC), (A,), (A, A))
FLOAT_PROBES.update({
    "across-units-inner": ({0: _U0ADD, 1: _cu(E.GL_REPLACE, AS, (P,), (T0, PC), (A,), (A, A))}, {}, _PC, True),
    # unit 1 reads PREVIOUS.rgb only: unit 0's alpha sum is dead
    "across-units-unit0-alpha-dead": ({0: _U0ADD, 1: _cu(E.GL_REPLACE, AS, (P,), (T0, PC), (C,), (A, A))},
                                      {}, _PC, False),
    "across-units-rgb-scalar-live": ({0: _cu(ADD, E.GL_MODULATE, (TX, PC), (TX, PC), (A, A), (A, A)),
                                      1: _cu(E.GL_REPLACE, AS, (P,), (T0, PC), (C,), (A, A))}, {}, _PC, True),
    "across-units-forward": ({0: _cu(E.GL_MODULATE, AS, (TX, PC), (T1, PC), (C, C), (A, A)),
                              1: _cu(E.GL_REPLACE, ADD, (P,), (T1, PC), (A,), (A, A))}, {}, _PC, True),
    "across-units-signed-twice-1-2": ({0: _cu(E.GL_MODULATE, AS, (TX, PC), (T1, PC), (C, C), (A, A)),
                                       1: _cu(E.GL_REPLACE, AS, (P,), (T1, PC), (A,), (A, A), 1, 2)}, {}, _PC, True),
    # REPLACE of an RGBA texture reads no PREVIOUS: unit 0 is dead
    "three-units-replace-between": ({0: _U0ADD2, 1: ("legacy", E.GL_REPLACE, Z), 2: _U2AS}, {}, _PC, False),
    "three-units-modulate-between": ({0: _U0ADD2, 1: ("legacy", E.GL_MODULATE, Z), 2: _U2AS}, {}, _PC, True),
})


@pytest.mark.parametrize("name", list(FLOAT_PROBES))
def test_signed_sum_folding_float(mesa, name):
    """4096 random texels per unit: every float32 channel bit-equal to Mesa's.

    A probe where a sum stays unfolded must also tell the rules apart: the
    model that folds every sum differs there.
    """
    units, ranges, color, unfolded = FLOAT_PROBES[name]
    rng = np.random.default_rng(sum(map(ord, name)))
    codes = {u: rng.integers(ranges.get(u, (0, 255))[0], ranges.get(u, (0, 255))[1] + 1, (64, 64, 4)).astype(np.uint8)
             for u in units}
    got = _float_probe(units, codes, color).view(np.uint32)
    want = _float_model(units, codes, color).view(np.uint32)
    assert np.array_equal(got, want), f"{np.sum(got != want)} of {got.size} float32 values differ"
    if unfolded:
        assert np.any(_float_model(units, codes, color, plan=False).view(np.uint32) != got)


def test_plan_folds_rules():
    """plan_folds on its own: 2 both fadds used once (folds), 1 the outer one shared (folds only a sum of two
    fmuls), 0 the inner one shared (literal)."""
    from pygl_soft.pipeline.texenv import plan_folds

    def one(comb, mode=E.GL_COMBINE):
        return plan_folds([(0, E.GL_MODULATE, None, E.GL_RGBA), (1, mode, comb, E.GL_RGBA)])[1]

    scalar = ((P, TX), (P, TX), (OMA, A), (OMA, A))
    assert one(_comb(AS, AS, *scalar)) == (2, 2)
    assert one(_comb(AS, AS, *scalar, 4, 1)) == (1, 1)  # x * 4 and sat(x)
    assert one(_comb(AS, AS, *scalar, 1, 4)) == (2, 2)  # one combine, saturated before the scales
    assert one(_comb(AS, AS, (P, TX), (P, T1), (OMA, A), (OMA, A), 1, 4)) == (1, 1)  # two combines
    assert one(_comb(AS, AS, (P, TX), (P, TX), (OMC, C), (OMA, A), 4, 1)) == (2, 2)  # vector rgb: no sharing
    assert one(_comb(ADD, AS, *scalar)) == (2, 0)  # the inner sum is the rgb ADD
    assert one(_comb(AS, AS, (P, TX, K, P), (P, TX, K, P), (OMA, A, A, A), (OMA, A, A, A), 2, 1), C4) == (1, 1)
