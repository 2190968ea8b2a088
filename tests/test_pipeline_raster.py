"""Triangle setup, fill rule, planes and perspective interpolation (pipeline/raster, interp) against Mesa.

Random primitives of every triangle mode, smooth and flat, untextured and
textured (MODULATE, trilinear), with w between 0.5 and 2 and a viewport
off the framebuffer's corner; either all inside the view volume (the
direct path) or crossing every plane with some w <= 0 (the draw module's
pipeline: decomposition order and clipper); every pixel of the read-back
compared.
"""
import os

import numpy as np
import pytest

import pygl_soft
from pygl_soft import GL as S

W, H = 67, 53
MODES = (S.GL_TRIANGLES, S.GL_TRIANGLE_STRIP, S.GL_TRIANGLE_FAN, S.GL_QUADS, S.GL_QUAD_STRIP, S.GL_POLYGON)
SEEDS = range(25) if os.environ.get("PYGL_LONG") == "1" else range(3)


def _scene(g, seed, mode, flat, tex, clipped=False):
    rng = np.random.default_rng(seed)
    if tex is not None:
        g.glBindTexture(g.GL_TEXTURE_2D, g.glGenTextures(1))
        for level, im in enumerate(tex):
            g.glTexImage2D(g.GL_TEXTURE_2D, level, g.GL_RGBA8, im.shape[1], im.shape[0], 0, g.GL_RGBA,
                           g.GL_UNSIGNED_BYTE, im)
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR_MIPMAP_LINEAR)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_MODULATE)
    g.glViewport(3, -2, W - 5, H + 1)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glRotatef(float(rng.uniform(-30, 30)), 0, 0, 1)
    g.glScalef(1.6 if clipped else 0.7, 1.6 if clipped else 0.7, 1)
    if flat:
        g.glShadeModel(g.GL_FLAT)
    for _ in range(3):
        g.glBegin(mode)
        for _ in range(int(rng.integers(3, 9))):
            g.glColor4f(*[float(v) for v in rng.uniform(0, 1, 4)])
            g.glTexCoord2f(*[float(v) for v in rng.uniform(-2, 2, 2)])
            w = float(rng.uniform(-1.0 if clipped else 0.5, 2))
            x, y = rng.uniform(-0.95, 0.95, 2) * w
            z = rng.uniform(-1.5, 1.5) * w if clipped else rng.uniform(-0.9, 0.9) * w
            g.glVertex4f(float(x), float(y), float(z), w)
        g.glEnd()
    px = g.glReadPixels(0, 0, W, H, g.GL_RGBA, g.GL_UNSIGNED_BYTE)
    return np.frombuffer(px, np.uint8).reshape(H, W, 4)


@pytest.mark.mesa
@pytest.mark.parametrize("clipped", [False, True], ids=["inside", "clipped"])
@pytest.mark.parametrize("textured", [False, True], ids=["colour", "textured"])
@pytest.mark.parametrize("flat", [False, True], ids=["smooth", "flat"])
def test_random_primitives_pixel_exact(mesa, textured, flat, clipped):
    from pygl_soft.reference import fresh_mesa

    rng = np.random.default_rng(5)
    tex = [rng.integers(0, 256, (s, s, 4), dtype=np.uint8) for s in (16, 8, 4, 2, 1)] if textured else None
    covered = 0
    for seed in SEEDS:
        for mode in MODES:
            pygl_soft.create_context(W, H)
            gl = fresh_mesa(W, H)
            ours = _scene(S, seed, mode, flat, tex, clipped)
            theirs = _scene(gl, seed, mode, flat, tex, clipped)
            diff = np.abs(ours.astype(int) - theirs.astype(int)).max(axis=-1)
            assert diff.max() == 0, (seed, hex(mode), int((diff > 0).sum()), np.argwhere(diff > 0)[:5].tolist())
            covered += int((theirs.any(axis=-1)).sum())
            assert S.glGetError() == gl.glGetError() == 0
    assert covered > 1000


def test_fill_rule_shared_edges(soft):
    """Two triangles sharing an edge (a quad) cover each pixel exactly once; pixel centres on the left and
    bottom edges are in, on the right and top edges out."""
    from pygl_soft.pipeline import raster

    win = np.array([[1.5, 1.5, 0, 1], [5.5, 1.5, 0, 1], [5.5, 4.5, 0, 1], [1.5, 4.5, 0, 1]], np.float32)
    ys, xs = np.mgrid[0:8, 0:8]
    total = np.zeros((8, 8), int)
    for tri in ((0, 1, 2), (0, 2, 3)):
        s = raster.setup_triangle(win, tri, 8, 8)
        total += raster.coverage(s, xs, ys)
    assert total.max() == 1
    # centres at x + 0.5: columns 1..4 (x+0.5 in [1.5, 5.5)), rows 1..3
    assert np.array_equal(np.argwhere(total.any(axis=0)).ravel(), [1, 2, 3, 4])
    assert np.array_equal(np.argwhere(total.any(axis=1)).ravel(), [1, 2, 3])
