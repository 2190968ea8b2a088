"""The stencil test through the GL API: pygl_soft against Mesa llvmpipe, colour, stencil and depth (issue 4).

Each case is a GL call stream (a function of the GL module) on a 53x41
window with the RGBA8 + D24S8 buffers: random triangles of both windings
under random per-face glStencilFuncSeparate / glStencilOpSeparate /
glStencilMaskSeparate state (refs outside [0, 255], masks with high
bits), a stencil mask drawn with colour writes off then used, the
stencil / depth fail / depth pass operations of both faces, glClear's
stencil part under the scissor box and the write mask, and INCR / DECR
saturating against the _WRAP forms. The stream is drawn by pygl_soft,
replayed on a fresh Mesa context, and three buffers are compared: the
colour read-back, the stencil buffer (Mesa's read as GL_STENCIL_INDEX
bytes) and the depth buffer (GL_DEPTH_COMPONENT as GL_UNSIGNED_INT,
shifted to 24 bits); a case's figures count every value of the three.

Run as a script for the table: ``python -m conformance.scenes_stencil``
(``PYGL_LONG=1`` for more random seeds).
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Callable

import numpy as np

from pygl_soft.core import enums as E
from conformance.scenes_quads import run_stream, run_table

LONG = os.environ.get("PYGL_LONG") == "1"

#: known inexact cases: id -> (figures, reason)
EXPECTED_FAILURES: dict = {}

W, H = 53, 41
FUNCS = (E.GL_NEVER, E.GL_LESS, E.GL_EQUAL, E.GL_LEQUAL, E.GL_GREATER, E.GL_NOTEQUAL, E.GL_GEQUAL, E.GL_ALWAYS)
OPS = (E.GL_KEEP, E.GL_ZERO, E.GL_REPLACE, E.GL_INCR, E.GL_INCR_WRAP, E.GL_DECR, E.GL_DECR_WRAP, E.GL_INVERT)


@dataclass(frozen=True)
class Case:
    """One scene: ``body(g)`` draws into the cleared window; the colour read-back follows."""

    id: str
    body: Callable


def _read_color(g):
    return g.glReadPixels(0, 0, W, H, E.GL_RGBA, E.GL_UNSIGNED_BYTE)


def compare_buffers(ctx, gl):
    """(values, exact values, max difference) of the stencil and depth buffers, pygl_soft's against Mesa's."""
    st = np.frombuffer(gl.glReadPixels(0, 0, W, H, E.GL_STENCIL_INDEX, E.GL_UNSIGNED_BYTE), np.uint8).reshape(H, W)
    depth = np.frombuffer(gl.glReadPixels(0, 0, W, H, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT),
                          np.uint32).reshape(H, W) >> 8
    ours_st, ours_depth = ctx.window.gl_rows(ctx.window.stencil), ctx.window.gl_rows(ctx.window.depth)
    d_st = np.abs(st.astype(np.int64) - ours_st)
    d_z = np.abs(depth.astype(np.int64) - ours_depth)
    return st.size + depth.size, int((d_st == 0).sum() + (d_z == 0).sum()), int(max(d_st.max(), d_z.max()))


def run_case(case: Case, keep_images: bool = False):
    """Draw ``case`` on pygl_soft, replay it on Mesa, compare colour, stencil and depth."""
    return run_stream(lambda g: (case.body(g), _read_color(g))[1], (W, H), keep_images, buffers=compare_buffers)


def tri(g, rng, color=None):
    """One triangle with random positions and depths (and colour unless given)."""
    g.glBegin(E.GL_TRIANGLES)
    g.glColor4f(*[float(v) for v in (rng.uniform(0, 1, 4) if color is None else color)])
    for _ in range(3):
        x, y = rng.uniform(-1.2, 1.2, 2)
        g.glVertex3f(float(x), float(y), float(rng.uniform(-1, 1)))
    g.glEnd()


def random_scene(seed: int):
    """Random triangles of both windings, random per-face stencil state, depth test on or off."""
    def body(g):
        rng = np.random.default_rng(seed)
        g.glClearStencil(int(rng.integers(-300, 600)))
        g.glStencilMask(int(rng.integers(0, 1 << 32)))
        g.glClear(E.GL_STENCIL_BUFFER_BIT)
        g.glEnable(E.GL_STENCIL_TEST)
        if seed % 2:
            g.glEnable(E.GL_DEPTH_TEST)
            g.glDepthFunc(int(rng.choice(FUNCS[1:7])))
            g.glDepthMask(bool(seed % 4 == 1))
        if seed % 3 == 0:  # the alpha test comes first: its failing fragments leave the stencil alone
            g.glEnable(E.GL_ALPHA_TEST)
            g.glAlphaFunc(E.GL_GREATER, 0.5)
        for _ in range(10):
            for face in (E.GL_FRONT, E.GL_BACK):
                # refs outside [0, 255] and masks with high bits exercise the clamp and the 8-bit use
                g.glStencilFuncSeparate(face, int(rng.choice(FUNCS)), int(rng.integers(-20, 280)),
                                        int(rng.integers(0, 1 << 32)))
                g.glStencilOpSeparate(face, *[int(v) for v in rng.choice(OPS, 3)])
                g.glStencilMaskSeparate(face, int(rng.choice([0xFF, 0x0F, 0xF3, 0x100, int(rng.integers(0, 256))])))
            tri(g, rng)
    return body


def mask_scene(op: int):
    """Draw a stencil mask (colour writes off), then colour where it passes and where it fails."""
    def body(g):
        rng = np.random.default_rng(5)
        g.glClearStencil(0x40)
        g.glClear(E.GL_STENCIL_BUFFER_BIT | E.GL_COLOR_BUFFER_BIT)
        g.glEnable(E.GL_STENCIL_TEST)
        g.glColorMask(False, False, False, False)
        g.glStencilFunc(E.GL_ALWAYS, 0x41, 0xFF)
        g.glStencilOp(E.GL_KEEP, E.GL_KEEP, op)
        for _ in range(3):
            tri(g, rng)
        g.glColorMask(True, True, True, True)
        g.glStencilOp(E.GL_KEEP, E.GL_KEEP, E.GL_KEEP)
        g.glStencilFunc(E.GL_EQUAL, 0x40, 0xFF)
        g.glBegin(E.GL_QUADS)
        g.glColor4f(1, 0, 0, 1)
        for v in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            g.glVertex2f(*v)
        g.glEnd()
        g.glStencilFunc(E.GL_NOTEQUAL, 0x40, 0xFF)
        g.glBegin(E.GL_QUADS)
        g.glColor4f(0, 0, 1, 1)
        for v in ((-1, -1), (-1, 1), (1, 1), (1, -1)):  # clockwise: a back face
            g.glVertex2f(*v)
        g.glEnd()
    return body


def depth_ops_scene(g):
    """Stencil fail / depth fail / depth pass counted by distinct INCR / DECR / INVERT, front and back."""
    rng = np.random.default_rng(11)
    g.glClearStencil(0x80)
    g.glClearDepth(0.5)
    g.glClear(E.GL_STENCIL_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)
    g.glEnable(E.GL_STENCIL_TEST)
    g.glEnable(E.GL_DEPTH_TEST)
    g.glStencilFuncSeparate(E.GL_FRONT, E.GL_LEQUAL, 0x7F, 0xFF)
    g.glStencilFuncSeparate(E.GL_BACK, E.GL_GEQUAL, 0x81, 0xFE)
    g.glStencilOpSeparate(E.GL_FRONT, E.GL_INCR, E.GL_DECR, E.GL_INVERT)
    g.glStencilOpSeparate(E.GL_BACK, E.GL_DECR_WRAP, E.GL_INCR_WRAP, E.GL_REPLACE)
    g.glEnable(E.GL_CULL_FACE)  # culling one face leaves the other's stencil state in use
    for k in range(12):
        g.glCullFace((E.GL_FRONT, E.GL_BACK)[k % 2] if k < 8 else E.GL_FRONT)
        if k == 8:
            g.glDisable(E.GL_CULL_FACE)
        tri(g, rng)


def clear_scene(g):
    """glClear's stencil part: the low 8 bits of the value, the scissor box, the front write mask only."""
    g.glClearStencil(0x1234)  # low 8 bits: 0x34
    g.glClear(E.GL_STENCIL_BUFFER_BIT)
    g.glEnable(E.GL_SCISSOR_TEST)
    g.glScissor(5, 7, 20, 13)
    g.glStencilMask(0x0F)
    g.glClearStencil(0xAB)
    g.glClear(E.GL_STENCIL_BUFFER_BIT)
    g.glStencilMaskSeparate(E.GL_BACK, 0xFF)  # the back mask does not act on glClear
    g.glStencilMaskSeparate(E.GL_FRONT, 0x00)
    g.glClearStencil(0xFF)
    g.glClear(E.GL_STENCIL_BUFFER_BIT)
    g.glDisable(E.GL_SCISSOR_TEST)


def saturate_scene(op: int):
    """INCR / DECR clamp and the _WRAP forms wrap: overlapping triangles near 255 / 0."""
    def body(g):
        rng = np.random.default_rng(3)
        g.glClearStencil(0xFE if op in (E.GL_INCR, E.GL_INCR_WRAP) else 0x01)
        g.glClear(E.GL_STENCIL_BUFFER_BIT)
        g.glEnable(E.GL_STENCIL_TEST)
        g.glStencilFunc(E.GL_ALWAYS, 0, 0xFF)
        g.glStencilOp(E.GL_KEEP, E.GL_KEEP, op)
        for _ in range(5):
            tri(g, rng)
        g.glStencilFunc(E.GL_LESS, 0x80, 0xFF)  # colour where the stencil value is above 0x80
        g.glStencilOp(E.GL_KEEP, E.GL_KEEP, E.GL_KEEP)
        tri(g, rng, (0.2, 0.9, 0.4, 1.0))
    return body


_OP_NAMES = {E.GL_KEEP: "KEEP", E.GL_ZERO: "ZERO", E.GL_REPLACE: "REPLACE", E.GL_INCR: "INCR",
             E.GL_INCR_WRAP: "INCR_WRAP", E.GL_DECR: "DECR", E.GL_DECR_WRAP: "DECR_WRAP", E.GL_INVERT: "INVERT"}


def cases(long: bool = LONG) -> list:
    """Every stencil case (``long``: 64 random scenes instead of 16)."""
    out = [Case(f"stencil-random-{seed}", random_scene(seed)) for seed in range(64 if long else 16)]
    out += [Case(f"stencil-mask-{_OP_NAMES[op]}", mask_scene(op)) for op in OPS]
    out.append(Case("stencil-depth-ops-both-faces", depth_ops_scene))
    out.append(Case("stencil-clear-scissor-mask", clear_scene))
    out += [Case(f"stencil-saturate-{_OP_NAMES[op]}", saturate_scene(op))
            for op in (E.GL_INCR, E.GL_INCR_WRAP, E.GL_DECR, E.GL_DECR_WRAP)]
    return out


def main() -> int:
    """Print one line per case and the totals."""
    total, exact, bad = run_table(cases(), run_case,
                                  lambda fig: fig.exact != fig.pixels or fig.errors[0] != fig.errors[1],
                                  EXPECTED_FAILURES, show_errors=True)
    print(f"{exact}/{total} values exact; {len(bad)} unexpected inexact cases: {bad}")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
