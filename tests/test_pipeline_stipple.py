"""Polygon stipple (GL_POLYGON_STIPPLE) against Mesa 22.3 llvmpipe, and its state.

Every case of conformance/scenes_stipple.py (both windows, odd sizes, the
primitives it must not touch, push/pop scenes) must be pixel-exact; the
unit tests pin the pattern's bit order and the mask's window origin.
"""
from __future__ import annotations

import numpy as np
import pytest

import pygl_soft
from pygl_soft import GL
from pygl_soft.core import enums as E
from pygl_soft.pipeline import stipple
from conformance import scenes_stipple as S

_CASES = [c for c in S.cases() if c.id not in S.EXPECTED_FAILURES]


@pytest.mark.parametrize("case", _CASES, ids=[c.id for c in _CASES])
def test_scene_exact(case):
    fig = S.run_case(case)
    assert fig.exact == fig.pixels, str(fig)
    assert fig.errors[0] == fig.errors[1]


def test_enough_cases():
    ids = {c.id for c in S.cases()}
    assert len([i for i in ids if not i.startswith("push_")]) >= 12
    assert any(i.endswith("@window") for i in ids) and any("push_" in i for i in ids)


def test_bit_order_and_origin():
    """Bit 7 of the first byte is column 0 of row 0; the FBO-like window reads row y & 31, column x & 31."""
    ctx = pygl_soft.create_context(40, 40)
    try:
        data = np.zeros(128, np.uint8)
        data[0] = 0x80          # row 0, column 0
        data[4 * 3 + 1] = 0x01  # row 3, column 15
        GL.glPolygonStipple(data)
        t = stipple.bit_table(ctx)
        assert t[0, 0] and t[3, 15] and t.sum() == 2
        stipple.hand_over(ctx)
        xs = np.array([0, 32, 15, 47, 1])
        ys = np.array([0, 32, 3, 35, 0])
        assert stipple.mask(ctx, xs, ys).tolist() == [True, True, True, True, False]
        back = np.asarray(GL.glGetPolygonStipple(), np.uint8)
        assert back.tolist() == data.tolist()
    finally:
        pygl_soft.make_current(None)


def test_flipped_window_rows():
    """On a y-inverted window of height H gallium row r reads GL row (H - 1 - r) & 31."""
    ctx = pygl_soft.create_context(8, 38, flip_y=True)
    try:
        data = np.zeros(128, np.uint8)
        data[4 * 5] = 0x80  # GL row 5, column 0
        GL.glPolygonStipple(data)
        stipple.hand_over(ctx)
        rows = np.arange(38)
        kept = stipple.mask(ctx, np.zeros(38, np.int64), rows)
        # GL y = 37 - r; kept where (GL y) & 31 == 5: GL y 37 (r 0) and GL y 5 (r 32)
        assert np.nonzero(kept)[0].tolist() == [0, 32]
    finally:
        pygl_soft.make_current(None)


def test_mask_groups_matches_mask():
    ctx = pygl_soft.create_context(16, 16)
    try:
        GL.glPolygonStipple(np.random.default_rng(2).integers(0, 256, 128, dtype=np.uint8))
        stipple.hand_over(ctx)
        gx, gy = np.array([0, 3, 9]), np.array([0, 5, 17])
        cov = np.ones((3, 8), bool)
        got = stipple.mask_groups(ctx, gx, gy, cov)
        for g in range(3):
            for k in range(8):
                x, y = gx[g] * 4 + k % 4, gy[g] * 2 + k // 4
                assert got[g, k] == stipple.mask(ctx, np.array([x]), np.array([y]))[0]
    finally:
        pygl_soft.make_current(None)


def test_unstippled_draw_pays_nothing():
    """A draw without glPolygonStipple / GL_POLYGON_STIPPLE never builds stipple state."""
    ctx = pygl_soft.create_context(16, 16)
    try:
        GL.glBegin(E.GL_TRIANGLES)
        for v in ((-1, -1), (1, -1), (0, 1)):
            GL.glVertex2f(*v)
        GL.glEnd()
        GL.glFinish()
        assert not hasattr(ctx.ff, "polygon_stipple_table") and not hasattr(ctx.ff, "polygon_stipple")
    finally:
        pygl_soft.make_current(None)


def test_invalid_calls():
    ctx = pygl_soft.create_context(8, 8)
    try:
        with pytest.raises(ValueError):
            GL.glPolygonStipple(np.zeros(20, np.uint8))  # too short for the unpack state: Python error
        assert GL.glGetError() == E.GL_NO_ERROR
        GL.glBegin(E.GL_TRIANGLES)
        GL.glPolygonStipple(np.zeros(128, np.uint8))
        GL.glEnd()
        assert GL.glGetError() == E.GL_INVALID_OPERATION
        assert stipple.bit_table(ctx).all()  # unchanged
    finally:
        pygl_soft.make_current(None)
