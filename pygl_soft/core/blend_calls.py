"""glAlphaFunc, glBlendFunc(Separate), glBlendEquation(Separate), glBlendColor, glColorMask; their queries.

Validation as ``src/mesa/main/blend.c`` (Mesa 22.3):

* glAlphaFunc: NEVER .. ALWAYS, else GL_INVALID_ENUM; the reference is
  stored clamped to [0, 1].
* glBlendFunc(Separate): source factors ZERO, ONE, (ONE_MINUS_)SRC/DST
  COLOR/ALPHA, SRC_ALPHA_SATURATE, (ONE_MINUS_)CONSTANT_COLOR/ALPHA,
  (ONE_MINUS_)SRC1_COLOR/ALPHA; destination factors the same
  (SRC_ALPHA_SATURATE included: ARB_blend_func_extended). Checked in the
  order sRGB, dRGB, sA, dA; GL_INVALID_ENUM.
* glBlendEquation: FUNC_ADD, FUNC_SUBTRACT, FUNC_REVERSE_SUBTRACT, MIN, MAX,
  and KHR_blend_equation_advanced's modes (llvmpipe has it); Separate only
  the five simple ones (GL_INVALID_ENUM, modeRGB checked first).
* glBlendColor: stored as given and clamped (the clamped one is used and
  read back on a fixed-point framebuffer).
"""
from __future__ import annotations

import numpy as np

from . import enums as E
from .entry import entry
from .errors import invalid_enum
from ..pipeline import blend as B
from ..pipeline.fragstate import fragment_state

F32 = np.float32

__all__ = ["glAlphaFunc", "glBlendFunc", "glBlendFuncSeparate", "glBlendEquation", "glBlendEquationSeparate",
           "glBlendColor", "glColorMask"]

GL_BLEND_COLOR, GL_BLEND_DST_RGB, GL_BLEND_SRC_ALPHA = 0x8005, 0x80C8, 0x80CB

_SRC1 = (B.GL_SRC1_COLOR, B.GL_SRC1_ALPHA, B.GL_ONE_MINUS_SRC1_COLOR, B.GL_ONE_MINUS_SRC1_ALPHA)
_LEGAL_FACTORS = set(B.FACTORS) | set(_SRC1)
#: KHR_blend_equation_advanced: MULTIPLY .. HSL_LUMINOSITY (0x9294 .. 0x92B0)
_ADVANCED = {0x9294, 0x9295, 0x9296, 0x9297, 0x9298, 0x9299, 0x929A, 0x929B, 0x929C, 0x929E, 0x92A0,
             0x92AD, 0x92AE, 0x92AF, 0x92B0}
_FUNCS = (E.GL_NEVER, E.GL_LESS, E.GL_EQUAL, E.GL_LEQUAL, E.GL_GREATER, E.GL_NOTEQUAL, E.GL_GEQUAL, E.GL_ALWAYS)


def _clamp01(v):
    return float(min(max(F32(v), F32(0)), F32(1)))


@entry()
def glAlphaFunc(ctx, func, ref):
    """The alpha test's comparison and reference (clamped to [0, 1])."""
    func = int(func)
    if func not in _FUNCS:
        raise invalid_enum("glAlphaFunc(func)")
    b = fragment_state(ctx).blend
    b.alpha_func = func
    b.alpha_ref = _clamp01(ref)


def _blend_func(ctx, name, srgb, drgb, sa, da):
    srgb, drgb, sa, da = int(srgb), int(drgb), int(sa), int(da)
    for value, what in ((srgb, "sfactorRGB"), (drgb, "dfactorRGB"), (sa, "sfactorA"), (da, "dfactorA")):
        if value not in _LEGAL_FACTORS:
            raise invalid_enum(f"{name}({what} = 0x{value:04X})")
    b = fragment_state(ctx).blend
    b.src_rgb, b.dst_rgb, b.src_a, b.dst_a = srgb, drgb, sa, da


@entry()
def glBlendFunc(ctx, sfactor, dfactor):
    """The blend factors for rgb and alpha."""
    _blend_func(ctx, "glBlendFunc", sfactor, dfactor, sfactor, dfactor)


@entry()
def glBlendFuncSeparate(ctx, sfactorRGB, dfactorRGB, sfactorAlpha, dfactorAlpha):
    """Separate rgb and alpha blend factors."""
    _blend_func(ctx, "glBlendFuncSeparate", sfactorRGB, dfactorRGB, sfactorAlpha, dfactorAlpha)


@entry()
def glBlendEquation(ctx, mode):
    """The blend equation for rgb and alpha."""
    mode = int(mode)
    if mode not in B.EQUATIONS and mode not in _ADVANCED:
        raise invalid_enum("glBlendEquation")
    b = fragment_state(ctx).blend
    b.eq_rgb = b.eq_a = mode


@entry()
def glBlendEquationSeparate(ctx, modeRGB, modeAlpha):
    """Separate rgb and alpha blend equations (simple ones only)."""
    modeRGB, modeAlpha = int(modeRGB), int(modeAlpha)
    if modeRGB not in B.EQUATIONS:
        raise invalid_enum("glBlendEquationSeparateEXT(modeRGB)")
    if modeAlpha not in B.EQUATIONS:
        raise invalid_enum("glBlendEquationSeparateEXT(modeA)")
    b = fragment_state(ctx).blend
    b.eq_rgb, b.eq_a = modeRGB, modeAlpha


@entry()
def glBlendColor(ctx, red, green, blue, alpha):
    """The constant blend colour (stored clamped for use)."""
    c = (F32(red), F32(green), F32(blue), F32(alpha))
    b = fragment_state(ctx).blend
    b.color_unclamped = tuple(float(v) for v in c)
    b.color = tuple(_clamp01(v) for v in c)


@entry()
def glColorMask(ctx, red, green, blue, alpha):
    """Which colour channels draws write."""
    fragment_state(ctx).blend.color_mask = tuple(bool(v) for v in (red, green, blue, alpha))


def _register_queries():
    from . import queries

    reg = queries.register
    b = lambda ctx: fragment_state(ctx).blend  # noqa: E731
    reg(E.GL_ALPHA_TEST_FUNC, lambda ctx: [b(ctx).alpha_func])
    reg(E.GL_ALPHA_TEST_REF, lambda ctx: [b(ctx).alpha_ref], normalized=True)
    reg(E.GL_BLEND_SRC, lambda ctx: [b(ctx).src_rgb])  # == GL_BLEND_SRC_RGB's value
    reg(E.GL_BLEND_SRC_RGB, lambda ctx: [b(ctx).src_rgb])
    reg(E.GL_BLEND_DST, lambda ctx: [b(ctx).dst_rgb])
    reg(GL_BLEND_DST_RGB, lambda ctx: [b(ctx).dst_rgb])
    reg(GL_BLEND_SRC_ALPHA, lambda ctx: [b(ctx).src_a])
    reg(E.GL_BLEND_DST_ALPHA, lambda ctx: [b(ctx).dst_a])
    reg(E.GL_BLEND_EQUATION_RGB, lambda ctx: [b(ctx).eq_rgb])
    reg(E.GL_BLEND_EQUATION_ALPHA, lambda ctx: [b(ctx).eq_a])
    reg(GL_BLEND_COLOR, lambda ctx: list(b(ctx).color), normalized=True)
    reg(E.GL_COLOR_WRITEMASK, lambda ctx: [int(v) for v in b(ctx).color_mask])


_register_queries()
