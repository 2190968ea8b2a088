"""The batched triangle path (pipeline/tribatch.py) against the one-by-one path and against Mesa.

Every scene draws many overlapping random triangles in one draw, so that
pixels are hit many times within a batch: the depth test, depth writes,
blending, stencil operations (per face), the alpha test, culling, the
scissor, polygon offset, flat shading, fog, colour masks and several
texture units must give each pixel what drawing the triangles one by one
gives (``draw.TRIANGLE_BATCH = False``, :func:`pygl_soft.pipeline.draw._draw_triangle`):
colour, depth and stencil buffers are compared bit for bit. A few scenes
are replayed on Mesa too. Also: :func:`pygl_soft.pipeline.interp.fma_f32`
(the float64 form with the double-rounding fix) against the exact
round-to-odd form, and the layer split.
"""
import numpy as np
import pytest

import pygl_soft
from pygl_soft import GL as S
from pygl_soft.pipeline import draw, interp, tribatch
from pygl_soft.soft.linearf import fma_f32 as fma_exact

W, H = 61, 47
F32 = np.float32


def _texture(g, seed, size=16):
    rng = np.random.default_rng(seed)
    tex = g.glGenTextures(1)
    g.glBindTexture(g.GL_TEXTURE_2D, tex)
    level, n = 0, size
    while n >= 1:
        img = rng.integers(0, 256, (n, n, 4), dtype=np.uint8)
        g.glTexImage2D(g.GL_TEXTURE_2D, level, g.GL_RGBA8, n, n, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, img)
        level, n = level + 1, n // 2
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR_MIPMAP_LINEAR)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_MODULATE)


#: name -> state set before the triangles (each a list of (function, args)); glClear* values are set
#: before the buffers are cleared, the rest after
STATES = {
    "depth": [("glEnable", ("GL_DEPTH_TEST",))],
    "depth-greater": [("glEnable", ("GL_DEPTH_TEST",)), ("glDepthFunc", ("GL_GREATER",)), ("glClearDepth", (0.0,))],
    "depth-nomask": [("glEnable", ("GL_DEPTH_TEST",)), ("glDepthFunc", ("GL_LEQUAL",)), ("glClearDepth", (0.7,)),
                     ("glDepthMask", (False,))],
    "depth-lequal": [("glEnable", ("GL_DEPTH_TEST",)), ("glDepthFunc", ("GL_LEQUAL",))],
    "depth-gequal": [("glEnable", ("GL_DEPTH_TEST",)), ("glDepthFunc", ("GL_GEQUAL",)), ("glClearDepth", (0.25,))],
    "depth-equal": [("glEnable", ("GL_DEPTH_TEST",)), ("glDepthFunc", ("GL_EQUAL",)), ("glClearDepth", (0.5,))],
    "no-depth-mask": [("glColorMask", (False, True, True, False))],
    "blend": [("glEnable", ("GL_BLEND",)), ("glBlendFunc", ("GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA"))],
    "depth-blend-alpha": [("glEnable", ("GL_DEPTH_TEST",)), ("glEnable", ("GL_BLEND",)),
                          ("glBlendFunc", ("GL_ONE", "GL_ONE")), ("glEnable", ("GL_ALPHA_TEST",)),
                          ("glAlphaFunc", ("GL_GREATER", 0.4))],
    "stencil": [("glEnable", ("GL_STENCIL_TEST",)), ("glStencilFunc", ("GL_GEQUAL", 2, 0xFF)),
                ("glStencilOpSeparate", ("GL_FRONT", "GL_KEEP", "GL_INCR", "GL_INCR")),
                ("glStencilOpSeparate", ("GL_BACK", "GL_KEEP", "GL_DECR_WRAP", "GL_INVERT")),
                ("glEnable", ("GL_DEPTH_TEST",))],
    "cull-scissor-offset": [("glEnable", ("GL_CULL_FACE",)), ("glCullFace", ("GL_BACK",)),
                            ("glEnable", ("GL_SCISSOR_TEST",)), ("glScissor", (5, 7, 40, 30)),
                            ("glEnable", ("GL_DEPTH_TEST",)), ("glEnable", ("GL_POLYGON_OFFSET_FILL",)),
                            ("glPolygonOffset", (1.5, 2.0))],
    "flat-fog-mask": [("glShadeModel", ("GL_FLAT",)), ("glEnable", ("GL_FOG",)),
                      ("glFogi", ("GL_FOG_MODE", "GL_LINEAR")),
                      ("glFogf", ("GL_FOG_START", 0.5)), ("glFogf", ("GL_FOG_END", 2.5)),
                      ("glColorMask", (True, False, True, True)), ("glEnable", ("GL_DEPTH_TEST",))],
}


def _arg(g, a):
    return getattr(g, a) if isinstance(a, str) else a


def scene(g, seed, state, textured=True, units=1, clipped=False, count=120):
    """Draw ``count`` random triangles in one glBegin(GL_TRIANGLES) under ``state``; return the read-back.

    Every other triangle lies at one of three constant depths, so that
    overlapping ones tie (the depth functions' tie rules).
    """
    rng = np.random.default_rng(seed)
    g.glViewport(0, 0, W, H)
    for u in range(units if textured else 0):
        g.glActiveTexture(g.GL_TEXTURE0 + u)
        _texture(g, seed + u)
    g.glActiveTexture(g.GL_TEXTURE0)
    g.glClearColor(0.2, 0.1, 0.3, 0.5)
    for clear in (True, False):
        for name, args in STATES[state]:
            if name.startswith("glClear") == clear:
                getattr(g, name)(*(_arg(g, a) for a in args))
        if clear:
            g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT | g.GL_STENCIL_BUFFER_BIT)
    g.glBegin(g.GL_TRIANGLES)
    for k in range(count):
        # a shared centre region, so that the triangles pile up on the same pixels
        c = rng.uniform(-0.4, 0.4, 2)
        level = float(rng.choice([-0.5, 0.0, 0.5])) if k % 2 else None
        for _ in range(3):
            g.glColor4f(*[float(v) for v in rng.uniform(0, 1, 4)])
            for u in range(units):
                g.glMultiTexCoord2f(g.GL_TEXTURE0 + u, *[float(v) for v in rng.uniform(-2, 2, 2)])
            w = float(rng.uniform(0.6, 1.8)) if not clipped or rng.random() < 0.8 else float(rng.uniform(-0.5, 0.3))
            x, y = (c + rng.uniform(-0.6, 0.6, 2) * (1.8 if clipped else 1.0)) * w
            z = float((rng.uniform(-0.95, 0.95) if level is None else level) * w)
            g.glVertex4f(float(x), float(y), z, w)
    g.glEnd()
    return g.glReadPixels(0, 0, W, H, g.GL_RGBA, g.GL_UNSIGNED_BYTE)


def _draw(batch, *args, **kw):
    old = draw.TRIANGLE_BATCH
    draw.TRIANGLE_BATCH = batch
    try:
        ctx = pygl_soft.create_context(W, H)
        image = scene(S, *args, **kw)
        assert S.glGetError() == 0
        out = (bytes(image), ctx.depth.copy(), ctx.stencil.copy(), ctx)
    finally:
        draw.TRIANGLE_BATCH = old
        pygl_soft.make_current(None)
    return out


CASES = [(state, 1, False) for state in STATES] + [("depth", 3, False), ("blend", 2, True), ("stencil", 1, True)]


@pytest.mark.parametrize("state,units,clipped", CASES, ids=[f"{s}-u{u}{'-clipped' if c else ''}" for s, u, c in CASES])
def test_batch_equals_one_by_one(state, units, clipped):
    seed = 3 + 7 * CASES.index((state, units, clipped))
    a = _draw(True, seed, state, units=units, clipped=clipped)
    b = _draw(False, seed, state, units=units, clipped=clipped)
    assert a[0] == b[0], "colour buffers differ"
    assert np.array_equal(a[1], b[1]), "depth buffers differ"
    assert np.array_equal(a[2], b[2]), "stencil buffers differ"


def test_batch_untextured_equals_one_by_one():
    a = _draw(True, 5, "depth-blend-alpha", textured=False)
    b = _draw(False, 5, "depth-blend-alpha", textured=False)
    assert a[0] == b[0] and np.array_equal(a[1], b[1])


@pytest.mark.mesa
@pytest.mark.parametrize("state", ["depth", "blend", "stencil"])
def test_batch_scene_equals_mesa(mesa, state):
    """The same scenes replayed on llvmpipe: every pixel equal."""
    from conformance.scenes_quads import run_stream

    fig = run_stream(lambda g: scene(g, 11, state, units=2), (W, H))
    assert fig.errors == (0, 0)
    assert fig.exact == fig.pixels, str(fig)


def test_small_chunks_equal_one_chunk(monkeypatch):
    """Chunking (a chunk after another) and grid rows (few groups per row) change no bit."""
    a = _draw(True, 21, "depth-blend-alpha", units=2)
    monkeypatch.setattr(tribatch, "CHUNK_GROUPS", 7)
    monkeypatch.setattr(tribatch, "ROW_GROUPS", 3)
    b = _draw(True, 21, "depth-blend-alpha", units=2)
    assert a[0] == b[0] and np.array_equal(a[1], b[1])


def test_layers_rank_fragments_by_pixel():
    lin = np.array([5, 3, 5, 9, 5, 3, 0])
    out = tribatch.layers(lin, 16, False)
    assert [sorted(int(i) for i in x) for x in out] == [[0, 1, 3, 6], [2, 5], [4]]
    assert tribatch.layers(np.array([1, 2, 3]), 16, False) == [slice(None)]
    assert tribatch.layers(np.array([1, 1]), 16, True) == [slice(None)]


def _bits_equal(a, b):
    return np.array_equal(a.view(np.uint32), b.view(np.uint32)) or bool(
        np.all((a.view(np.uint32) == b.view(np.uint32)) | (np.isnan(a) & np.isnan(b))))


def test_fast_fma_equals_exact_form():
    rng = np.random.default_rng(0)
    n = 200_000
    with np.errstate(all="ignore"):
        vals = [rng.integers(0, 2 ** 32, n, dtype=np.uint64).astype(np.uint32).view(F32),
                (rng.standard_normal(n) * 10.0 ** rng.integers(-40, 38, n)).astype(F32),
                rng.integers(-600, 600, n).astype(F32)]
        for a in vals:
            for b in vals:
                c = rng.permutation(vals[(len(a) + int(b[0] != 0)) % 3])
                want = fma_exact(a, b, c)
                assert _bits_equal(interp.fma_f32(a, b, c), want)
                assert _bits_equal(interp.fma_f32_flat(a, b, c), want)
                # sums cancelling to tiny (denormal-range) results
                c2 = (-(a.astype(np.float64) * b)).astype(F32)
                assert _bits_equal(interp.fma_f32_flat(a, b, c2), fma_exact(a, b, c2))
    # a float64 sum rounded onto a float32 midpoint: the one case the plain float64 form gets wrong
    a = np.full(3, 2 ** -12 * (1 + 2 ** -23), F32)
    b = np.full(3, 2 ** -12 * (1 - 2 ** -23), F32)
    c = np.full(3, 1 + 2 ** -23, F32)
    assert (a.astype(np.float64) * b + c).astype(F32)[0] != fma_exact(a, b, c)[0]
    assert _bits_equal(interp.fma_f32(a, b, c), fma_exact(a, b, c))
    assert _bits_equal(interp.fma_f32_flat(a, b, c), fma_exact(a, b, c))


def test_evaluate_rows_equals_evaluate():
    rng = np.random.default_rng(4)
    t, k = 5, 3
    plane = tuple(rng.standard_normal((t, k)).astype(F32) * F32(10) for _ in range(3))
    tri4 = np.repeat(rng.integers(0, t, (2, 6)), 4, axis=1)
    x4 = rng.integers(0, 300, (2, 24)).astype(F32)
    y4 = rng.integers(0, 300, (2, 24)).astype(F32)
    got = interp.evaluate_rows(plane, tri4, x4, y4)
    for r in range(2):
        for dy in range(2):
            for i in range(24):
                tr = tri4[r, i]
                want = interp.evaluate(tuple(p[tr] for p in plane), np.array([int(x4[r, i])]),
                                       np.array([int(y4[r, i]) + dy]))[0]
                assert np.array_equal(got[:, r, dy, i].view(np.uint32), want.view(np.uint32))


def test_evaluate_rows_fused_on_midpoints():
    # dadx * 641 = 2^-24 + 2^-56 (641 * 6700417 = 2^32 + 1): 1 + that rounds in float64 onto the
    # float32 midpoint 1 + 2^-24, and then to 1.0; the fused result is 1 + 2^-23, in the inner fma
    # (x = 641) and in the outer one (y = 641)
    m = F32(6700417 * 2.0 ** -56)
    one, zero = F32(1), F32(0)
    assert F32(np.float64(m) * 641 + 1) == one
    plane = (np.array([[one], [one]], F32), np.array([[m], [zero]], F32), np.array([[zero], [m]], F32))
    assert not interp.exact_columns(plane, 642, 642).any()
    tri4 = np.array([[0, 0, 1, 1]])
    x4 = np.array([[641, 642, 0, 1]], F32)
    y4 = np.array([[0, 0, 641, 641]], F32)
    got = interp.evaluate_rows(plane, tri4, x4, y4)
    assert got[0, 0, 0, 0] == F32(1 + 2 ** -23) and got[0, 0, 0, 2] == F32(1 + 2 ** -23)
    at = interp.evaluate_at(plane, np.array([0, 1]), np.array([641, 0]), np.array([0, 641]))
    assert (at[:, 0] == F32(1 + 2 ** -23)).all()


def test_exact_columns_never_wrong():
    # columns exact_columns passes are computed with one rounding: check them against the exact fma
    # over coefficients of every relative scale, zeros, denormals and non-finite values included
    rng = np.random.default_rng(12)
    t, k = 64, 40
    spread = np.arange(k)  # column j: exponents within +-j of its own base
    base = rng.integers(-60, 40, k)

    def coeffs():
        v = rng.standard_normal((t, k)) * 2.0 ** (base + rng.integers(-spread, spread + 1, (t, k)))
        v[rng.random((t, k)) < 0.1] = 0
        v[:, 30:34][rng.random((t, 4)) < 0.02] = 1e-40
        return v.astype(F32)
    plane = tuple(coeffs() for _ in range(3))
    plane[0][0, 0], plane[1][1, 1] = np.inf, np.nan
    xmax, ymax = 700, 300
    ok = interp.exact_columns(plane, xmax, ymax)
    assert 5 < ok.sum() < k  # both outcomes are exercised
    tri = rng.integers(0, t, 4000)
    xs, ys = rng.integers(0, xmax + 1, 4000), rng.integers(0, ymax + 1, 4000)
    xs[:8], ys[:8] = xmax, ymax
    got = interp.evaluate_at(plane, tri, xs, ys)
    for j in range(k):
        a0, dx, dy = (p[tri, j] for p in plane)
        want = fma_exact(dy, ys.astype(F32), fma_exact(dx, xs.astype(F32), a0))
        assert _bits_equal(got[:, j], want), j


def test_evaluate_rows_shortcuts_never_wrong():
    # evaluate_rows' shortcuts (a column constant along x, no denormal check of a normal grain, exact
    # columns) against the exact fma, over columns with dadx = +-0, a0 = +-0, denormal and non-finite
    # coefficients, wide and narrow exponent spreads
    rng = np.random.default_rng(21)
    t, k = 6, 24
    a0 = (rng.standard_normal((t, k)) * 2.0 ** rng.integers(-30, 20, (t, k))).astype(F32)
    dx = (rng.standard_normal((t, k)) * 2.0 ** rng.integers(-60, 0, (t, k))).astype(F32)
    dy = (rng.standard_normal((t, k)) * 2.0 ** rng.integers(-60, 0, (t, k))).astype(F32)
    dx[:, :12] = F32(0)
    dx[::2, :6] = F32(-0.0)
    a0[0, 3], a0[:, 4] = F32(-0.0), F32(0)
    a0[1, 7], a0[2, 8], dy[:, 9] = np.inf, np.nan, F32(0)
    a0[:, 10], dy[:, 10] = F32(1e-40), F32(1e-41)
    dx[:, 13], a0[:, 13] = F32(3e-39), F32(-2e-39)
    dy[:, 14] = F32(-(dx[0, 14]))
    plane = (a0, dx, dy)
    tri4 = np.repeat(rng.integers(0, t, (3, 64)), 2, axis=1)
    x4 = rng.integers(0, 600, (3, 128)).astype(F32)
    y4 = rng.integers(0, 600, (3, 128)).astype(F32)
    got = interp.evaluate_rows(plane, tri4, x4, y4)
    for dyy in (0, 1):
        ys = (y4 + F32(dyy)).reshape(-1)
        tr = tri4.reshape(-1)
        for j in range(k):
            want = fma_exact(dy[tr, j], ys, fma_exact(dx[tr, j], x4.reshape(-1), a0[tr, j]))
            assert _bits_equal(got[j, :, dyy].reshape(-1), want), j
