"""Triangle setup, fill rule, planes and perspective interpolation (pipeline/raster, interp) against Mesa.

Random primitives of every triangle mode, smooth and flat, untextured and
textured (MODULATE, trilinear), with w between 0.5 and 2 and a viewport
off the framebuffer's corner; either all inside the view volume (the
direct path) or crossing every plane with some w <= 0 (the draw module's
pipeline: decomposition order and clipper); every pixel of the read-back
compared. Then raster.triangle_groups (the batched coverage) against
raster.coverage pixel by pixel, its order included (PYGL_LONG=1: 20 seeds).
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


# ----------------------------------------------------------------------------------------------
# raster.triangle_groups against a per-pixel reference (raster.coverage, one triangle at a time)

def _reference_groups(s, box, tiled):
    """(tri, gx, gy, cov) from :func:`raster.coverage` over each box's groups, in the documented order."""
    from pygl_soft.pipeline import raster

    out = []
    for i in range(box.shape[0]):
        st = raster.Setup(None, s.c[i], s.dcdx[i], s.dcdy[i], None)
        x0, y0, x1, y1 = (int(v) for v in box[i])
        gx = np.arange(x0 >> 2, (x1 >> 2) + 1)
        gy = np.arange(y0 >> 1, (y1 >> 1) + 1)
        ys, xs = np.mgrid[gy[0] * 2:gy[-1] * 2 + 2, gx[0] * 4:gx[-1] * 4 + 4]
        inside = raster.coverage(st, xs, ys) & (xs >= x0) & (xs <= x1) & (ys >= y0) & (ys <= y1)
        cov = inside.reshape(gy.size, 2, gx.size, 4).transpose(0, 2, 1, 3).reshape(gy.size, gx.size, 8)
        G, X = np.meshgrid(gy, gx, indexing="ij")
        live = cov.any(axis=-1)
        g_y, g_x, c = G[live], X[live], cov[live]
        order = (np.lexsort((g_x & 3, g_y & 3, g_x >> 2, g_y >> 2)) if tiled else np.lexsort((g_x, g_y)))
        out.append((np.full(order.size, i), g_x[order], g_y[order], c[order]))
    return tuple(np.concatenate([o[k] for o in out]) if out else np.zeros(0) for k in range(4))


def _random_win(rng, n, w, h, kind):
    """(3n, 4) window positions of n triangles of one kind of size."""
    if kind == "subpixel":
        centre = rng.uniform(-2, [w + 2, h + 2], (n, 1, 2))
        xy = centre + rng.uniform(-0.8, 0.8, (n, 3, 2))
    elif kind == "small":
        xy = rng.uniform(-2, [w + 2, h + 2], (n, 1, 2)) + rng.uniform(-9, 9, (n, 3, 2))
    elif kind == "sliver":
        a = rng.uniform(-10, [w + 10, h + 10], (n, 1, 2))
        b = rng.uniform(-10, [w + 10, h + 10], (n, 1, 2))
        t = rng.uniform(0, 1, (n, 1, 1))
        c = a + (b - a) * t + rng.uniform(-0.6, 0.6, (n, 1, 2))
        xy = np.concatenate([a, b, c], axis=1)
    elif kind == "axis":  # horizontal and vertical edges on pixel centres and half-pixels
        xy = np.round(rng.uniform(-4, [w + 4, h + 4], (n, 3, 2)) * 2) / 2
        xy[:, 1, 1] = xy[:, 0, 1]
        xy[:, 2, 0] = xy[:, 1, 0]
    elif kind == "medium":
        xy = rng.uniform(-0.3, 1.3, (n, 3, 2)) * [w, h]
    elif kind == "huge":  # far past the framebuffer on every side
        xy = rng.uniform(-6, 7, (n, 3, 2)) * [w, h]
    else:  # "mixed": small triangles in a batch of large ones (the tile order for all)
        return np.concatenate([_random_win(rng, n // 2, w, h, "small"), _random_win(rng, n - n // 2, w, h, "medium")])
    win = np.zeros((n * 3, 4), np.float32)
    win[:, :2] = xy.reshape(-1, 2)
    win[:, 3] = 1
    return win


def _check_groups(s, box):
    from pygl_soft.pipeline import raster

    got = raster.triangle_groups(s, box)
    tiled = box.shape[0] > 0 and raster.group_counts(box).mean() >= raster.TILE_FROM
    ref = _reference_groups(s, box, tiled)
    assert [a.dtype for a in got] == [np.int64, np.int64, np.int64, np.bool_]
    assert got[3].shape == (got[0].size, 8)
    for a, b in zip(got, ref):
        assert np.array_equal(a, b.reshape(a.shape))
    # the earlier implementation (block edge tests, now the fallback) gives the same arrays
    for a, b in zip(got, raster._groups_by_edges(s, box)):
        assert a.dtype == b.dtype and np.array_equal(a, b)
    return got[0].size, tiled


KINDS = ("subpixel", "small", "sliver", "axis", "medium", "huge", "mixed")


@pytest.mark.parametrize("seed", range(20) if os.environ.get("PYGL_LONG") == "1" else range(1))
@pytest.mark.parametrize("bottom_edge", [False, True], ids=["fbo", "window"])
@pytest.mark.parametrize("kind", KINDS)
def test_triangle_groups_against_coverage(kind, bottom_edge, seed):
    """Every size of triangle, both fill conventions, boxes cut by a scissor or not: the groups, their
    coverage and their order are :func:`coverage`'s over the box (and the earlier implementation's)."""
    from pygl_soft.pipeline import raster

    rng = np.random.default_rng([KINDS.index(kind), int(bottom_edge), seed])
    w, h = (67, 53) if kind in ("subpixel", "small", "sliver", "axis") else (150, 97)
    n = {"subpixel": 400, "small": 300, "sliver": 200, "axis": 200, "medium": 40, "huge": 24, "mixed": 60}[kind]
    win = _random_win(rng, n, w, h, kind)
    s = raster.setup_triangles(win, np.arange(n * 3).reshape(-1, 3), w, h, bottom_edge)
    assert s.index.size > n // 8
    covered, modes = 0, set()
    for cut in range(4):
        box = s.bbox.copy()
        if cut:  # a scissor
            sx, sy = rng.integers(0, w // 2), rng.integers(0, h // 2)
            sw, sh = rng.integers(1, w), rng.integers(1, h)
            box[:, 0], box[:, 1] = np.maximum(box[:, 0], sx), np.maximum(box[:, 1], sy)
            box[:, 2], box[:, 3] = np.minimum(box[:, 2], sx + sw - 1), np.minimum(box[:, 3], sy + sh - 1)
        live = (box[:, 2] >= box[:, 0]) & (box[:, 3] >= box[:, 1])
        for sel in (live, np.flatnonzero(live)[:3]):  # the whole batch, and a few of its triangles
            g, tiled = _check_groups(s.take(sel), box[sel])
            covered += g
            modes.add(tiled)
    assert covered > (30 if kind == "subpixel" else 100)
    if kind in ("medium", "huge", "mixed"):
        assert True in modes


def test_triangle_groups_tile_order_and_rows():
    """A batch whose boxes average TILE_FROM groups or more comes tile by tile, one below that row by row;
    a full-screen quad's two triangles as the benchmark draws them; an empty batch."""
    from pygl_soft.pipeline import raster

    w, h = 128, 96
    win = np.array([[0, 0, 0, 1], [w, 0, 0, 1], [w, h, 0, 1], [0, h, 0, 1]], np.float32)
    s = raster.setup_triangles(win, np.array([[0, 1, 2], [0, 2, 3]]), w, h)
    g, tiled = _check_groups(s, s.bbox)
    assert tiled and g > (w // 4) * (h // 2)  # the diagonal's groups twice
    tri, gx, gy, cov = raster.triangle_groups(s, s.bbox)
    assert (np.diff(tri) >= 0).all()
    first = tri == 0
    assert not np.array_equal(np.lexsort((gx[first], gy[first])), np.arange(first.sum()))  # not row-major
    small = s.bbox.copy()
    small[:, 2:] = small[:, :2] + [[30, 12]]   # 8 x 7 groups each: row by row
    assert not _check_groups(s, small)[1]
    e = raster.triangle_groups(s.take(np.zeros(0, int)), np.zeros((0, 4), np.int64))
    assert [a.shape for a in e] == [(0,), (0,), (0,), (0, 8)]


def test_triangle_groups_outside_the_exact_domain():
    """Window positions far outside any viewport (edge constants past 2^51) take the block edge tests."""
    from pygl_soft.pipeline import raster

    win = np.array([[-3e6, -10, 0, 1], [3e6, 20, 0, 1], [40, 5e6, 0, 1], [10, 10, 0, 1], [50, 12, 0, 1],
                    [30, 40, 0, 1]], np.float32)
    s = raster.setup_triangles(win, np.array([[0, 1, 2], [3, 4, 5]]), 64, 48)
    assert raster._span_params(s, s.bbox) is None
    assert _check_groups(s, s.bbox)[0] > 0
