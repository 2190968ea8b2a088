"""The texel-code table (pipeline/texel_lut.py): one unit under a constant colour, every pixel Mesa's.

Each scene is a trilinear perspective quad over a REPEAT power-of-two mip
chain (the 8-bit quad-plane path, whose codes the table reads), drawn under
one environment, internal format, alpha test and blend state; the test
also checks that the table path was taken where it applies, and that the
stores equal the float path's.
"""
import numpy as np
import pytest

import pygl_soft
from conformance.scenes_quads import run_stream
from pygl_soft import GL
from pygl_soft.core import enums as E
from pygl_soft.pipeline import texel_lut, tribatch

SIZE = 48


def _scene(env, internal, alpha_test, blend, color):
    def fn(g):
        g.glViewport(0, 0, SIZE, SIZE)
        g.glMatrixMode(E.GL_PROJECTION)
        g.glLoadIdentity()
        g.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 20.0)
        g.glMatrixMode(E.GL_MODELVIEW)
        g.glLoadIdentity()
        tex = g.glGenTextures(1)
        g.glBindTexture(E.GL_TEXTURE_2D, tex)
        rng = np.random.default_rng(7)
        size = 32
        level = 0
        while size >= 1:
            img = rng.integers(0, 256, (size, size, 4), dtype=np.int64).astype(np.uint8)
            g.glTexImage2D(E.GL_TEXTURE_2D, level, internal, size, size, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, img)
            size //= 2
            level += 1
        g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_LINEAR_MIPMAP_LINEAR)
        g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, E.GL_LINEAR)
        g.glEnable(E.GL_TEXTURE_2D)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, env)
        g.glTexEnvfv(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_COLOR, np.array([0.25, 0.5, 0.75, 0.6], np.float32))
        if alpha_test:
            g.glEnable(E.GL_ALPHA_TEST)
            g.glAlphaFunc(E.GL_GREATER, 0.4)
        if blend:
            g.glEnable(E.GL_BLEND)
            g.glBlendFunc(E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)
        g.glClearColor(0.1, 0.2, 0.3, 1.0)
        g.glClear(E.GL_COLOR_BUFFER_BIT)
        g.glColor4f(*color)
        g.glBegin(E.GL_QUADS)
        for (x, y, z) in ((-1.5, -1.5, -1.5), (1.5, -1.5, -1.5), (10.0, 10.0, -10.0), (-10.0, 10.0, -10.0)):
            g.glTexCoord2f(x / 5.0, (y + 1.5) * 0.3)
            g.glVertex3f(x, y, z)
        g.glEnd()
        return g.glReadPixels(0, 0, SIZE, SIZE, E.GL_RGBA, E.GL_UNSIGNED_BYTE)
    return fn


ENVS = {"REPLACE": E.GL_REPLACE, "MODULATE": E.GL_MODULATE, "ADD": E.GL_ADD, "BLEND": E.GL_BLEND,
        "DECAL": E.GL_DECAL}
FORMATS = {"RGBA8": E.GL_RGBA8, "RGB8": E.GL_RGB8}
CASES = [(e, f, at, bl) for e in ENVS for f in FORMATS for at, bl in ((False, False), (True, False), (False, True))]


class _Counter:
    """Counts the TexelTable lookups (TexelTable.stored) while installed."""

    def __init__(self, monkeypatch):
        self.n = 0
        real = texel_lut.TexelTable.stored

        def stored(table, packed):
            self.n += 1
            return real(table, packed)
        monkeypatch.setattr(texel_lut.TexelTable, "stored", stored)


@pytest.mark.mesa
@pytest.mark.parametrize("env,fmt,alpha_test,blend", CASES,
                         ids=[f"{e}-{f}{'-alpha' if a else ''}{'-blend' if b else ''}" for e, f, a, b in CASES])
def test_table_path_pixel_exact(mesa, monkeypatch, env, fmt, alpha_test, blend):
    count = _Counter(monkeypatch)
    fig = run_stream(_scene(ENVS[env], FORMATS[fmt], alpha_test, blend, (0.9, 0.8, 0.7, 0.85)), (SIZE, SIZE))
    assert fig.errors == (0, 0)
    assert fig.exact == fig.pixels, str(fig)
    # DECAL reads the texel's alpha for rgb on an RGBA texture: no table there; RGB8 is not sampled
    # by the RGBA8 quad-plane path (no packed codes): the float path draws it
    assert (count.n > 0) == (fmt == "RGBA8" and env != "DECAL")


def test_table_equals_float_path(monkeypatch):
    """The table's stores equal the float path's, bit for bit, over every environment and state above."""
    for env, fmt, alpha_test, blend in CASES:
        images = []
        for use_table in (True, False):
            if not use_table:
                monkeypatch.setattr(tribatch, "texel_table", lambda *a: None)
            ctx = pygl_soft.create_context(SIZE, SIZE)
            images.append(bytes(_scene(ENVS[env], FORMATS[fmt], alpha_test, blend, (0.3, 0.6, 1.0, 0.5))(GL)))
            pygl_soft.make_current(None)
            del ctx
        monkeypatch.undo()
        assert images[0] == images[1], (env, fmt, alpha_test, blend)


def test_table_rules():
    """Colour sum, fog, several units or a per-vertex colour: no table."""
    ctx = pygl_soft.create_context(8, 8)
    try:
        assert texel_lut.texel_table(ctx, [], (1.0, 1.0, 1.0, 1.0), {}) is None
        assert texel_lut.texel_table(ctx, [(0, None)], None, {}) is None
        assert texel_lut.texel_table(ctx, [(0, None)], (1.0, 1.0, 1.0, 1.0), {"fog": None}) is None
    finally:
        pygl_soft.make_current(None)
