"""Per-fragment fixed-function scenes: pygl_soft against Mesa llvmpipe, every pixel.

Each case is a GL call stream (:func:`draw`): up to two RGBA8 textures of
seeded random texels (NEAREST, one texel per pixel, so sampling is exact)
on units 0 and 1, a list of state calls (``Case.calls``: the texture
combiners, fog, alpha test, blending, colour mask under test), then a
quad (or two overlapping ones, for blending) with a different colour at
each corner, so the primary colour sweeps many values, and glReadPixels.
The stream is drawn by pygl_soft, its call log replayed on a fresh Mesa
context and the read-backs compared pixel by pixel
(:func:`conformance.scenes_quads.compare`).

Case families: :func:`combine_cases` (GL_COMBINE), :func:`shared_sum_cases`
(signed sums NIR leaves unfolded), :func:`fog_cases`, :func:`blend_cases`
(alpha test, blending, colour mask).

Known, outside these stages: Mesa draws consecutive glBegin/glEnd
primitives as one draw, so a vertex of one quad outside the view volume
sends the other quad through the draw module's pipeline too; pygl_soft
draws each glEnd alone. Two quads under glFrustum, the first touching the
near plane, reach 55.8% exact pixels (the same eight vertices in one
glBegin/glEnd: 100%), so the perspective cases draw a single quad.

Run as a script for the table: ``python -m conformance.scenes_fragment``.
"""
from __future__ import annotations

import itertools
import os
from dataclasses import dataclass

import numpy as np

import pygl_soft
from pygl_soft import GL
from pygl_soft.core import enums as E
from conformance.scenes_quads import run_stream, run_table

LONG = os.environ.get("PYGL_LONG") == "1"

#: known inexact cases: id -> reason
EXPECTED_FAILURES: dict = {
}


@dataclass(frozen=True)
class Case:
    """One scene: ``calls`` are (GL function name, args) issued after the textures are set up.

    ``quads`` lists quads as (corners (x0, y0, x1, y1) in [0, 1], z, four corner
    colours); ``perspective`` draws them under glFrustum at depth ``-z``.
    """

    id: str
    calls: tuple = ()
    units: tuple = (0,)
    quads: tuple = (((0.0, 0.0, 1.0, 1.0), 0.0,
                     ((0.1, 0.9, 0.3, 0.8), (0.9, 0.2, 0.6, 0.1), (0.5, 0.4, 1.0, 0.6), (0.0, 0.7, 0.2, 0.95))),)
    viewport: tuple = (32, 32)
    perspective: bool = False
    clear: tuple = (0.0, 0.0, 0.0, 0.0)
    tex_size: int = 32
    seed: int = 1
    #: glTexImage internal format for the textures
    internal: int = E.GL_RGBA8
    #: perspective: how much deeper the top edge is than the bottom one
    tilt: float = 0.0
    #: glFogCoordf before each corner's glVertex (None: not called)
    fog_coords: tuple | None = None
    #: glSecondaryColor3f before each corner's glVertex (None: not called)
    secondary: tuple | None = None


def _texture(g, unit: int, size: int, seed: int, internal: int):
    rng = np.random.default_rng(seed + 17 * unit)
    img = rng.integers(0, 256, (size, size, 4), dtype=np.uint8)
    g.glActiveTexture(E.GL_TEXTURE0 + unit)
    tex = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, tex)
    g.glTexImage2D(E.GL_TEXTURE_2D, 0, internal, size, size, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, img)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, E.GL_NEAREST)
    g.glEnable(E.GL_TEXTURE_2D)


def draw(g, case: Case) -> bytes:
    """Issue the case's calls through ``g`` (``pygl_soft.GL`` or PyOpenGL on Mesa); return the read-back."""
    vw, vh = case.viewport
    for unit in case.units:
        _texture(g, unit, case.tex_size, case.seed, case.internal)
    g.glActiveTexture(E.GL_TEXTURE0)
    g.glViewport(0, 0, vw, vh)
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    if case.perspective:
        g.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0)
    else:
        g.glOrtho(0.0, 1.0, 0.0, 1.0, -10.0, 10.0)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glClearColor(*case.clear)
    g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)
    for name, args in case.calls:
        getattr(g, name)(*args)
    for (x0, y0, x1, y1), z, colors in case.quads:
        g.glBegin(E.GL_QUADS)
        corners = ((x0, y0, 0, 0), (x1, y0, 1, 0), (x1, y1, 1, 1), (x0, y1, 0, 1))
        for k, ((x, y, u, v), col) in enumerate(zip(corners, colors)):
            g.glColor4f(*col)
            for unit in case.units:
                g.glMultiTexCoord2f(E.GL_TEXTURE0 + unit, u, v)
            if case.fog_coords is not None:
                g.glFogCoordf(case.fog_coords[k])
            if case.secondary is not None:
                g.glSecondaryColor3f(*case.secondary[k])
            if case.perspective:
                d = 1.0 + z + case.tilt * y
                g.glVertex3f((x - 0.5) * d, (y - 0.5) * d, -d)
            else:
                g.glVertex3f(x, y, z)
        g.glEnd()
    return g.glReadPixels(0, 0, vw, vh, E.GL_RGBA, E.GL_UNSIGNED_BYTE)


def run_case(case: Case, keep_images: bool = False):
    """Draw ``case`` on pygl_soft, replay it on Mesa, compare; returns :class:`Figures` (and images)."""
    return run_stream(lambda g: draw(g, case), case.viewport, keep_images)


# ----------------------------------------------------------------------------------------------
# GL_COMBINE

def _env(pname, value):
    return ("glTexEnvi", (E.GL_TEXTURE_ENV, pname, value))


_SOURCES = (E.GL_TEXTURE, E.GL_TEXTURE0, E.GL_TEXTURE1, E.GL_CONSTANT, E.GL_PRIMARY_COLOR, E.GL_PREVIOUS)
_OPS_RGB = (E.GL_SRC_COLOR, E.GL_ONE_MINUS_SRC_COLOR, E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)
_OPS_A = (E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)
COMBINE_MODES_RGB = ("REPLACE", "MODULATE", "ADD", "ADD_SIGNED", "INTERPOLATE", "SUBTRACT", "DOT3_RGB",
                     "DOT3_RGBA")
COMBINE_MODES_A = ("REPLACE", "MODULATE", "ADD", "ADD_SIGNED", "INTERPOLATE", "SUBTRACT")


def combine_calls(rng, mode_rgb: str, mode_a: str, unit: int = 1, units=(0, 1)) -> tuple:
    """Random sources, operands and scales for a COMBINE environment on ``unit``.

    TEXTUREn sources name only units in ``units`` (with a texture): a unit
    without one reads undefined values in Mesa (only .x is written, measured).
    """
    sources = [s for s in _SOURCES if not (E.GL_TEXTURE0 <= s < E.GL_TEXTURE0 + 8)
               or s - E.GL_TEXTURE0 in units]
    calls = [("glActiveTexture", (E.GL_TEXTURE0 + unit,)),
             _env(E.GL_TEXTURE_ENV_MODE, E.GL_COMBINE),
             _env(E.GL_COMBINE_RGB, getattr(E, "GL_" + mode_rgb)),
             _env(E.GL_COMBINE_ALPHA, getattr(E, "GL_" + mode_a)),
             ("glTexEnvfv", (E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_COLOR,
                             np.array(rng.integers(0, 256, 4) / 255.0, np.float32)))]
    for i in range(3):
        calls.append(_env(E.GL_SOURCE0_RGB + i, int(rng.choice(sources))))
        calls.append(_env(E.GL_SOURCE0_ALPHA + i, int(rng.choice(sources))))
        calls.append(_env(E.GL_OPERAND0_RGB + i, int(rng.choice(_OPS_RGB))))
        calls.append(_env(E.GL_OPERAND0_ALPHA + i, int(rng.choice(_OPS_A))))
    calls.append(("glTexEnvf", (E.GL_TEXTURE_ENV, E.GL_RGB_SCALE, float(rng.choice((1.0, 1.0, 2.0, 4.0))))))
    calls.append(("glTexEnvf", (E.GL_TEXTURE_ENV, E.GL_ALPHA_SCALE, float(rng.choice((1.0, 1.0, 2.0, 4.0))))))
    calls.append(("glActiveTexture", (E.GL_TEXTURE0,)))
    return tuple(calls)


def combine_cases(long: bool = LONG) -> list:
    """Each RGB mode against each alpha mode (random sources, operands, scales), on unit 1 over a unit-0 MODULATE.

    Plus unit 0 alone in COMBINE, and a case where unit 0 is COMBINE too. The
    default slice takes every RGB mode with two alpha modes; the long sweep
    every pair, with three seeds each.
    """
    out = []
    pairs = list(itertools.product(COMBINE_MODES_RGB, COMBINE_MODES_A))
    seeds = (1, 2, 3) if long else (1,)
    for k, (mr, ma) in enumerate(pairs):
        if not long and k % 3:
            continue
        for seed in seeds:
            rng = np.random.default_rng(1000 * k + seed)
            out.append(Case(f"combine-{mr}-{ma}-s{seed}", combine_calls(rng, mr, ma), units=(0, 1), seed=seed))
    for k, mr in enumerate(COMBINE_MODES_RGB):
        rng = np.random.default_rng(77 + k)
        ma = COMBINE_MODES_A[k % len(COMBINE_MODES_A)]
        calls = combine_calls(rng, mr, ma, unit=0, units=(0,))
        out.append(Case(f"combine-unit0-{mr}-{ma}", calls, units=(0,), seed=k))
        calls = combine_calls(rng, mr, ma, unit=0) + combine_calls(rng, ma, mr if mr in COMBINE_MODES_A else ma)
        out.append(Case(f"combine-both-{mr}-{ma}", calls, units=(0, 1), seed=k + 50))
    # a legacy environment on unit 0 (each base format) under a combiner reading PREVIOUS on unit 1
    for k, (env, fmt) in enumerate(itertools.product(("REPLACE", "MODULATE", "DECAL", "BLEND", "ADD"),
                                                     ("RGBA8", "LUMINANCE8", "ALPHA8", "INTENSITY8"))):
        if not long and k % 2:
            continue
        rng = np.random.default_rng(300 + k)
        calls = (_env(E.GL_TEXTURE_ENV_MODE, getattr(E, "GL_" + env)),
                 ("glTexEnvfv", (E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_COLOR, np.array([0.2, 0.7, 0.4, 0.6], np.float32))))
        calls += combine_calls(rng, ("ADD_SIGNED", "INTERPOLATE")[k % 2 == 0 and k % 4 == 0], "ADD_SIGNED")
        calls += (_env(E.GL_SOURCE0_RGB, E.GL_PREVIOUS),)  # PREVIOUS where the folding can see through it
        calls = calls[:-1] + (("glActiveTexture", (E.GL_TEXTURE1,)), _env(E.GL_SOURCE0_RGB, E.GL_PREVIOUS),
                              _env(E.GL_SOURCE0_ALPHA, E.GL_PREVIOUS), ("glActiveTexture", (E.GL_TEXTURE0,)))
        out.append(Case(f"combine-after-{env}-{fmt}", calls, units=(0, 1), seed=k,
                        internal=getattr(E, "GL_" + fmt)))
    return out + combine4_cases(long)


def combine4_cases(long: bool = LONG) -> list:
    """NV_texture_env_combine4 (GL_COMBINE4_NV): ADD and ADD_SIGNED of four random terms, on unit 0."""
    srcs = (E.GL_TEXTURE, E.GL_PRIMARY_COLOR, E.GL_CONSTANT)
    out = []
    rng = np.random.default_rng(3)
    for mode in ("ADD", "ADD_SIGNED"):
        for k in range(12 if long else 4):
            m = getattr(E, "GL_" + mode)
            calls = [_env(E.GL_TEXTURE_ENV_MODE, 0x8503), _env(E.GL_COMBINE_RGB, m), _env(E.GL_COMBINE_ALPHA, m),
                     ("glTexEnvfv", (E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_COLOR,
                                     np.array([0.3, 0.6, 0.2, 0.7], np.float32)))]
            for i in range(4):
                src = int(rng.choice(srcs))
                calls += [_env(E.GL_SOURCE0_RGB + i, src), _env(E.GL_OPERAND0_RGB + i, int(rng.choice(_OPS_RGB))),
                          _env(E.GL_SOURCE0_ALPHA + i, src), _env(E.GL_OPERAND0_ALPHA + i, int(rng.choice(_OPS_A)))]
            out.append(Case(f"combine4-{mode}-{k}", tuple(calls), units=(0,), seed=k))
    return out


def _comb(unit, mode_rgb, mode_a, src_rgb, src_a, op_rgb, op_a, scale_rgb=1.0, scale_a=1.0,
          color=(0.3, 0.6, 0.2, 0.7), env_mode=E.GL_COMBINE):
    """One unit's combiner, every term given (COMBINE4_NV: four terms)."""
    calls = [("glActiveTexture", (E.GL_TEXTURE0 + unit,)), _env(E.GL_TEXTURE_ENV_MODE, env_mode),
             _env(E.GL_COMBINE_RGB, mode_rgb), _env(E.GL_COMBINE_ALPHA, mode_a),
             ("glTexEnvfv", (E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_COLOR, np.array(color, np.float32)))]
    for i, (sr, orgb) in enumerate(zip(src_rgb, op_rgb)):
        calls += [_env(E.GL_SOURCE0_RGB + i, sr), _env(E.GL_OPERAND0_RGB + i, orgb)]
    for i, (sa, oa) in enumerate(zip(src_a, op_a)):
        calls += [_env(E.GL_SOURCE0_ALPHA + i, sa), _env(E.GL_OPERAND0_ALPHA + i, oa)]
    calls += [("glTexEnvf", (E.GL_TEXTURE_ENV, E.GL_RGB_SCALE, float(scale_rgb))),
              ("glTexEnvf", (E.GL_TEXTURE_ENV, E.GL_ALPHA_SCALE, float(scale_a))),
              ("glActiveTexture", (E.GL_TEXTURE0,))]
    return tuple(calls)


def shared_sum_cases(long: bool = LONG) -> list:
    """Signed sums NIR cannot reassociate because CSE shares a fadd (:func:`pygl_soft.pipeline.texenv.plan_folds`).

    64x64 pixels each: a literal ``(s0 + s1) - 0.5`` against the folded
    ``(s0 - 0.5) + s1`` changes 0.1-0.3% of the 8-bit values here (about 9%
    when both operands are texels, 8-bit values themselves).
    """
    A, OMA, C = E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA, E.GL_SRC_COLOR
    P, T0, T1, TX, PC = E.GL_PREVIOUS, E.GL_TEXTURE0, E.GL_TEXTURE1, E.GL_TEXTURE, E.GL_PRIMARY_COLOR
    AS = E.GL_ADD_SIGNED
    mod0 = (_env(E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE),)
    big = dict(units=(0, 1), viewport=(64, 64), tex_size=64)
    out = []
    # one combine for both groups (args_match), consumed as x * 4 and sat(x): the outer sum has two uses
    # (rgb scale 1: every channel reads sat(x), one use: folded, the control)
    for sr, sa in ((4, 1), (2, 4), (1, 4)):
        out.append(Case(f"shared-outer-one-combine-{sr}-{sa}",
                        mod0 + _comb(1, AS, AS, (P, TX), (P, TX), (OMA, A), (OMA, A), sr, sa), seed=sr + 3 * sa, **big))
    # two combines (TEXTURE and TEXTURE1 are one value): sat(x) and x * 2 differ as well
    for sr, sa in ((1, 2), (4, 1)):
        out.append(Case(f"shared-outer-two-combines-{sr}-{sa}",
                        mod0 + _comb(1, AS, AS, (P, TX), (P, T1), (OMA, A), (OMA, A), sr, sa), seed=7 + sr, **big))
    # the inner sum is the other group's ADD / MODULATE_ADD_ATI
    out.append(Case("shared-inner-ADD-ADD_SIGNED",
                    mod0 + _comb(1, E.GL_ADD, AS, (TX, P), (P, TX), (A, OMA), (OMA, A)), seed=11, **big))
    # (ATI and COMBINE4 sums of products rarely change an 8-bit value: tests/test_pipeline_combine.py
    # measures them on a float render target)
    # across units: unit 0's live ADD(1 - t0.a, t1.a) is unit 1's inner sum (texels: 8-bit exact operands)
    out.append(Case("shared-inner-across-units",
                    _comb(0, E.GL_MODULATE, E.GL_ADD, (TX, PC), (T0, T1), (C, C), (OMA, A))
                    + _comb(1, E.GL_REPLACE, AS, (P,), (T0, T1), (A,), (OMA, A)), seed=15, **big))
    return out


# ----------------------------------------------------------------------------------------------
# Fog

def fog_cases(long: bool = LONG) -> list:
    """Each fog mode over a receding textured quad, with each distance mode and the fog coordinate source."""
    out = []
    color = ("glFogfv", (E.GL_FOG_COLOR, np.array([0.8, 0.3, 0.55, 0.9], np.float32)))
    base = (("glEnable", (E.GL_FOG,)), color)
    modes = {"LINEAR": (("glFogi", (E.GL_FOG_MODE, E.GL_LINEAR)), ("glFogf", (E.GL_FOG_START, 1.5)),
                        ("glFogf", (E.GL_FOG_END, 9.0))),
             "EXP": (("glFogi", (E.GL_FOG_MODE, E.GL_EXP)), ("glFogf", (E.GL_FOG_DENSITY, 0.35))),
             "EXP2": (("glFogi", (E.GL_FOG_MODE, E.GL_EXP2)), ("glFogf", (E.GL_FOG_DENSITY, 0.21)))}
    dists = {"abs": (), "plane": (("glFogi", (0x855A, E.GL_EYE_PLANE)),), "radial": (("glFogi", (0x855A, 0x855B)),)}
    for (mname, mcalls), (dname, dcalls) in itertools.product(modes.items(), dists.items()):
        out.append(Case(f"fog-{mname}-{dname}", base + mcalls + dcalls, perspective=True, tilt=8.0))
    for (mname, mcalls), hint in zip(modes.items(), (E.GL_NICEST, E.GL_FASTEST, E.GL_DONT_CARE)):
        out.append(Case(f"fog-{mname}-fogcoord", base + mcalls + (("glFogi", (E.GL_FOG_COORD_SRC, E.GL_FOG_COORD)),),
                        perspective=True, tilt=3.0, fog_coords=(0.5, 7.5, -12.0, 3.25)))
        # the default mode (EXP, density 1) and hints, then the coordinate given outside glBegin
        out.append(Case(f"fog-{mname}-untextured-hint{hint:x}", base + mcalls + (("glHint", (E.GL_FOG_HINT, hint)),),
                        units=(), perspective=True, tilt=12.0))
    out.append(Case("fog-default-exp", base, perspective=True, tilt=4.0))
    out.append(Case("fog-current-fogcoord", base + modes["LINEAR"] + (
        ("glFogi", (E.GL_FOG_COORD_SRC, E.GL_FOG_COORD)), ("glFogCoordf", (-4.0,))), perspective=True, tilt=2.0))
    out.append(Case("fog-linear-start-eq-end", base + (("glFogi", (E.GL_FOG_MODE, E.GL_LINEAR)),
                                                       ("glFogf", (E.GL_FOG_START, 3.0)), ("glFogf", (E.GL_FOG_END, 3.0))),
                    perspective=True, tilt=6.0))
    out.append(Case("fog-combine", base + modes["EXP"] + combine_calls(np.random.default_rng(5), "INTERPOLATE", "ADD"),
                    units=(0, 1), perspective=True, tilt=5.0))
    return out


# ----------------------------------------------------------------------------------------------
# Alpha test, blending, colour mask

_Q2 = ((0.25, 0.2, 0.95, 0.85), -0.5,
       ((0.7, 0.1, 0.9, 0.3), (0.2, 0.8, 0.4, 0.9), (0.95, 0.6, 0.05, 0.55), (0.4, 0.35, 0.8, 0.05)))
TWO_QUADS = Case("").quads + (_Q2,)
BLEND_FACTORS = ("ZERO", "ONE", "SRC_COLOR", "ONE_MINUS_SRC_COLOR", "SRC_ALPHA", "ONE_MINUS_SRC_ALPHA", "DST_ALPHA",
                 "ONE_MINUS_DST_ALPHA", "DST_COLOR", "ONE_MINUS_DST_COLOR", "SRC_ALPHA_SATURATE", "CONSTANT_COLOR",
                 "ONE_MINUS_CONSTANT_COLOR", "CONSTANT_ALPHA", "ONE_MINUS_CONSTANT_ALPHA")
BLEND_EQUATIONS = ("FUNC_ADD", "FUNC_SUBTRACT", "FUNC_REVERSE_SUBTRACT", "MIN", "MAX")
ALPHA_FUNCS = ("NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS")


def _e(name):
    v = getattr(E, "GL_" + name, None)
    return v if v is not None else {"CONSTANT_COLOR": 0x8001, "ONE_MINUS_CONSTANT_COLOR": 0x8002,
                                                "CONSTANT_ALPHA": 0x8003, "ONE_MINUS_CONSTANT_ALPHA": 0x8004,
                                                "FUNC_ADD": 0x8006, "MIN": 0x8007, "MAX": 0x8008,
                                                "FUNC_SUBTRACT": 0x800A, "FUNC_REVERSE_SUBTRACT": 0x800B}[name]


def color_sum_cases(long: bool = LONG) -> list:
    """GL_COLOR_SUM: the secondary colour added after texturing, before fog; flat shading; current value."""
    sec = ((0.5, 0.1, 0.0), (0.0, 0.3, 0.7), (0.9, 0.9, 0.2), (0.25, 0.0, 0.45))
    on = ("glEnable", (E.GL_COLOR_SUM,))
    fog = (("glEnable", (E.GL_FOG,)), ("glFogi", (E.GL_FOG_MODE, E.GL_EXP)), ("glFogf", (E.GL_FOG_DENSITY, 0.3)),
           ("glFogfv", (E.GL_FOG_COLOR, np.array([0.1, 0.2, 0.9, 1.0], np.float32))))
    return [
        Case("colorsum-modulate", (on,), secondary=sec),
        Case("colorsum-off", (), secondary=sec),
        Case("colorsum-untextured", (on,), units=(), secondary=sec),
        Case("colorsum-flat", (on, ("glShadeModel", (E.GL_FLAT,))), secondary=sec),
        Case("colorsum-current-ub", (on, ("glSecondaryColor3ub", (200, 17, 90)))),
        Case("colorsum-fog-persp", (on,) + fog, secondary=sec, perspective=True, tilt=7.0),
        Case("colorsum-combine", (on,) + combine_calls(np.random.default_rng(12), "ADD_SIGNED", "MODULATE"),
             units=(0, 1), secondary=sec),
    ]


def blend_cases(long: bool = LONG) -> list:
    """Every factor as source and as destination, every equation, separate functions, the colour mask, the alpha test."""
    out = []
    clear = (0.2, 0.55, 0.7, 0.4)
    bcolor = ("glBlendColor", (0.3, 0.65, 0.1, 0.45))
    n = len(BLEND_FACTORS)
    pairs = [(BLEND_FACTORS[i], BLEND_FACTORS[(5 * i + 3) % n]) for i in range(n)]
    pairs += [(BLEND_FACTORS[(4 * i + 1) % n], BLEND_FACTORS[i]) for i in range(n)]
    if long:
        pairs = list(itertools.product(BLEND_FACTORS, BLEND_FACTORS))
    for k, (sf, df) in enumerate(pairs):
        eq = BLEND_EQUATIONS[k % 3]
        calls = (("glEnable", (E.GL_BLEND,)), bcolor, ("glBlendFunc", (_e(sf), _e(df))),
                 ("glBlendEquation", (_e(eq),)))
        out.append(Case(f"blend-{sf}-{df}-{eq}", calls, quads=TWO_QUADS, clear=clear))
    for k, eq in enumerate(BLEND_EQUATIONS):
        calls = (("glEnable", (E.GL_BLEND,)), ("glBlendFunc", (E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)),
                 ("glBlendEquation", (_e(eq),)))
        out.append(Case(f"blend-equation-{eq}", calls, quads=TWO_QUADS, clear=clear))
        calls = (("glEnable", (E.GL_BLEND,)), bcolor,
                 ("glBlendFuncSeparate", (E.GL_ONE_MINUS_DST_COLOR, _e("CONSTANT_COLOR"), E.GL_DST_ALPHA,
                                          E.GL_ONE_MINUS_SRC_ALPHA)),
                 ("glBlendEquationSeparate", (_e(eq), _e(BLEND_EQUATIONS[(k + 2) % 5]))))
        out.append(Case(f"blend-separate-{eq}-{BLEND_EQUATIONS[(k + 2) % 5]}", calls, quads=TWO_QUADS, clear=clear))
    out.append(Case("colormask-blend", (("glEnable", (E.GL_BLEND,)), ("glBlendFunc", (E.GL_ONE, E.GL_ONE)),
                                        ("glColorMask", (1, 0, 1, 0))), quads=TWO_QUADS, clear=clear))
    out.append(Case("colormask", (("glColorMask", (0, 1, 0, 1)),), quads=TWO_QUADS, clear=clear))
    for k, fn in enumerate(ALPHA_FUNCS):
        ref = (0.0, 0.5, 0.62, 1.0, 0.3, 0.47, 0.75, 0.2)[k]
        calls = (("glEnable", (E.GL_ALPHA_TEST,)), ("glAlphaFunc", (_e(fn), ref)))
        out.append(Case(f"alpha-{fn}-{ref:g}", calls, quads=TWO_QUADS, clear=clear))
    # references on and next to the rounding boundaries of the 8-bit conversion
    grad = (((0.0, 0.0, 1.0, 1.0), 0.0, ((1, 1, 1, 0.0), (1, 1, 1, 0.6), (1, 1, 1, 1.0), (1, 1, 1, 0.4))),)
    for k, ref in enumerate((100.5 / 255, 0.5, 37.5 / 255, float(np.nextafter(np.float32(200.5 / 255), 1)))):
        fn = ("EQUAL", "LESS", "GEQUAL", "NOTEQUAL")[k]
        calls = (("glEnable", (E.GL_ALPHA_TEST,)), ("glAlphaFunc", (_e(fn), ref)))
        out.append(Case(f"alpha-boundary-{fn}-{ref:.6f}", calls, units=(), quads=grad, clear=clear,
                        viewport=(64, 64)))
    # alpha test before the depth test: rejected fragments write no depth
    out.append(Case("alpha-depth", (("glEnable", (E.GL_ALPHA_TEST,)), ("glAlphaFunc", (E.GL_GREATER, 0.5)),
                                    ("glEnable", (E.GL_DEPTH_TEST,)), ("glDepthFunc", (E.GL_LEQUAL,))),
                    quads=(_Q2,) + Case("").quads, clear=clear))
    # everything at once: combiner, fog, alpha test, blending
    out.append(Case("all-stages", combine_calls(np.random.default_rng(9), "MODULATE", "INTERPOLATE") +
                    (("glEnable", (E.GL_FOG,)), ("glFogi", (E.GL_FOG_MODE, E.GL_EXP2)),
                     ("glFogf", (E.GL_FOG_DENSITY, 0.2)),
                     ("glEnable", (E.GL_ALPHA_TEST,)), ("glAlphaFunc", (E.GL_GEQUAL, 0.25)),
                     ("glEnable", (E.GL_BLEND,)), ("glBlendFunc", (E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA))),
                    units=(0, 1), perspective=True, tilt=6.0, clear=clear))
    # the same over an earlier quad, in one orthographic view (two glBegin/glEnd in perspective: see
    # the module docstring)
    out.append(Case("all-stages-ortho", out[-1].calls, units=(0, 1), quads=TWO_QUADS, clear=clear))
    return out


# ----------------------------------------------------------------------------------------------
# State: the same calls on both devices, errors and queries compared

def _norm(v):
    a = np.asarray(v)
    if a.dtype == np.bool_ or a.dtype.kind in "iub":
        return a.astype(np.int64).reshape(-1).tolist()
    return a.astype(np.float64).reshape(-1).tolist()


def run_both(calls, getters):
    """Issue ``calls`` (name, args) on both; return ((errors, values) soft, (errors, values) mesa).

    ``errors`` holds glGetError after each call; ``values`` the result of each
    getter (name, args) afterwards.
    """
    from pygl_soft.reference import fresh_mesa

    out = []
    for side in ("soft", "mesa"):
        if side == "soft":
            pygl_soft.create_context(8, 8)
            g = GL
        else:
            g = fresh_mesa(8, 8)
            while g.glGetError():
                pass
        errors, values = [], []
        for name, args in calls:
            getattr(g, name)(*args)
            errors.append(int(g.glGetError()))
        for name, args in getters:
            values.append(_norm(getattr(g, name)(*args)))
            errors.append(int(g.glGetError()))
        if side == "soft":
            pygl_soft.make_current(None)
        out.append((errors, values))
    return out


def assert_same(calls, getters):
    """Errors after every call and every getter's value must equal Mesa's."""
    (se, sv), (me, mv) = run_both(calls, getters)
    names = [c[0] for c in calls] + [g[0] for g in getters]
    for i, (a, b) in enumerate(zip(se, me)):
        assert a == b, f"call {i} {names[i]} {(calls + getters)[i][1]}: error 0x{a:04X} != Mesa 0x{b:04X}"
    for (name, args), a, b in zip(getters, sv, mv):
        assert np.allclose(a, b, rtol=0, atol=0), f"{name}{args}: {a} != Mesa {b}"


def main() -> int:
    """Print one line per case and the totals."""
    total, exact, bad = run_table(all_cases(), run_case,
                                  lambda fig: fig.exact != fig.pixels or fig.errors != (0, 0), EXPECTED_FAILURES)
    print(f"{exact}/{total} pixels exact; {len(bad)} inexact cases")
    return 1 if bad else 0


def all_cases(long: bool = LONG) -> list:
    """Every family."""
    out = combine_cases(long)
    for name in ("shared_sum_cases", "fog_cases", "color_sum_cases", "blend_cases"):
        fn = globals().get(name)
        if fn is not None:
            out += fn(long)
    return out


if __name__ == "__main__":
    raise SystemExit(main())
