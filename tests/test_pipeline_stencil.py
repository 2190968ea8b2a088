"""The stencil test (GL_STENCIL_TEST, glStencilFunc/Op/Mask[Separate], glClearStencil) against Mesa.

Scenes drawn on pygl_soft and on a fresh Mesa context (RGBA8 + D24S8
stand-in window); the colour, stencil (read as GL_STENCIL_INDEX bytes) and
depth buffers are compared pixel for pixel.
"""
import numpy as np
import pytest

import pygl_soft
from pygl_soft import GL as S

W, H = 53, 41
FUNCS = (S.GL_NEVER, S.GL_LESS, S.GL_EQUAL, S.GL_LEQUAL, S.GL_GREATER, S.GL_NOTEQUAL, S.GL_GEQUAL, S.GL_ALWAYS)
OPS = (S.GL_KEEP, S.GL_ZERO, S.GL_REPLACE, S.GL_INCR, S.GL_INCR_WRAP, S.GL_DECR, S.GL_DECR_WRAP, S.GL_INVERT)


def _buffers(g):
    color = np.frombuffer(g.glReadPixels(0, 0, W, H, g.GL_RGBA, g.GL_UNSIGNED_BYTE), np.uint8).reshape(H, W, 4)
    return color.copy()


def _compare(ctx, gl, ours, theirs, tag):
    assert np.array_equal(ours, theirs), (tag, int((ours != theirs).any(-1).sum()))
    st = np.frombuffer(gl.glReadPixels(0, 0, W, H, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE), np.uint8).reshape(H, W)
    assert np.array_equal(st, ctx.stencil), (tag, int((st != ctx.stencil).sum()))
    depth = np.frombuffer(gl.glReadPixels(0, 0, W, H, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_INT),
                          np.uint32).reshape(H, W) >> 8
    assert np.array_equal(depth, ctx.depth), (tag, int((depth != ctx.depth).sum()))


def _tri(g, rng, color=None):
    g.glBegin(g.GL_TRIANGLES)
    g.glColor4f(*[float(v) for v in (rng.uniform(0, 1, 4) if color is None else color)])
    for _ in range(3):
        x, y = rng.uniform(-1.2, 1.2, 2)
        g.glVertex3f(float(x), float(y), float(rng.uniform(-1, 1)))
    g.glEnd()


def _random_scene(g, seed):
    """Random triangles of both windings, random per-face stencil state, depth test on or off."""
    rng = np.random.default_rng(seed)
    g.glClearStencil(int(rng.integers(-300, 600)))
    g.glStencilMask(int(rng.integers(0, 1 << 32)))
    g.glClear(g.GL_STENCIL_BUFFER_BIT)
    g.glEnable(g.GL_STENCIL_TEST)
    if seed % 2:
        g.glEnable(g.GL_DEPTH_TEST)
        g.glDepthFunc(int(rng.choice(FUNCS[1:7])))
        g.glDepthMask(bool(seed % 4 == 1))
    if seed % 3 == 0:  # the alpha test comes first: its failing fragments leave the stencil alone
        g.glEnable(g.GL_ALPHA_TEST)
        g.glAlphaFunc(g.GL_GREATER, 0.5)
    for k in range(10):
        for face in (g.GL_FRONT, g.GL_BACK):
            # refs outside [0, 255] and masks with high bits exercise the clamp and the 8-bit use
            g.glStencilFuncSeparate(face, int(rng.choice(FUNCS)), int(rng.integers(-20, 280)),
                                    int(rng.integers(0, 1 << 32)))
            g.glStencilOpSeparate(face, *[int(v) for v in rng.choice(OPS, 3)])
            g.glStencilMaskSeparate(face, int(rng.choice([0xFF, 0x0F, 0xF3, 0x100, int(rng.integers(0, 256))])))
        _tri(g, rng)
    return _buffers(g)


@pytest.mark.mesa
@pytest.mark.parametrize("seed", range(8))
def test_random_stencil_scenes_match_mesa(mesa, seed):
    from pygl_soft.reference import fresh_mesa

    ctx = pygl_soft.create_context(W, H)
    gl = fresh_mesa(W, H)
    ours, theirs = _random_scene(S, seed), _random_scene(gl, seed)
    _compare(ctx, gl, ours, theirs, seed)
    assert S.glGetError() == gl.glGetError() == 0


def _mask_scene(g, op):
    """Draw a stencil mask (colour writes off), then colour where it passes and where it fails."""
    rng = np.random.default_rng(5)
    g.glClearStencil(0x40)
    g.glClear(g.GL_STENCIL_BUFFER_BIT | g.GL_COLOR_BUFFER_BIT)
    g.glEnable(g.GL_STENCIL_TEST)
    g.glColorMask(False, False, False, False)
    g.glStencilFunc(g.GL_ALWAYS, 0x41, 0xFF)
    g.glStencilOp(g.GL_KEEP, g.GL_KEEP, op)
    for _ in range(3):
        _tri(g, rng)
    g.glColorMask(True, True, True, True)
    g.glStencilOp(g.GL_KEEP, g.GL_KEEP, g.GL_KEEP)
    g.glStencilFunc(g.GL_EQUAL, 0x40, 0xFF)
    g.glBegin(g.GL_QUADS)
    g.glColor4f(1, 0, 0, 1)
    for v in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        g.glVertex2f(*v)
    g.glEnd()
    g.glStencilFunc(g.GL_NOTEQUAL, 0x40, 0xFF)
    g.glBegin(g.GL_QUADS)
    g.glColor4f(0, 0, 1, 1)
    for v in ((-1, -1), (-1, 1), (1, 1), (1, -1)):  # clockwise: a back face
        g.glVertex2f(*v)
    g.glEnd()
    return _buffers(g)


@pytest.mark.mesa
@pytest.mark.parametrize("op", OPS, ids=lambda o: hex(o))
def test_stencil_mask_then_colour(mesa, op):
    from pygl_soft.reference import fresh_mesa

    ctx = pygl_soft.create_context(W, H)
    gl = fresh_mesa(W, H)
    ours, theirs = _mask_scene(S, op), _mask_scene(gl, op)
    _compare(ctx, gl, ours, theirs, op)
    assert len(np.unique(ours.reshape(-1, 4), axis=0)) >= (1 if op == S.GL_KEEP else 2)


def _depth_ops_scene(g):
    """Stencil fail / depth fail / depth pass counted by distinct INCR / DECR / INVERT, front and back."""
    rng = np.random.default_rng(11)
    g.glClearStencil(0x80)
    g.glClearDepth(0.5)
    g.glClear(g.GL_STENCIL_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
    g.glEnable(g.GL_STENCIL_TEST)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glStencilFuncSeparate(g.GL_FRONT, g.GL_LEQUAL, 0x7F, 0xFF)
    g.glStencilFuncSeparate(g.GL_BACK, g.GL_GEQUAL, 0x81, 0xFE)
    g.glStencilOpSeparate(g.GL_FRONT, g.GL_INCR, g.GL_DECR, g.GL_INVERT)
    g.glStencilOpSeparate(g.GL_BACK, g.GL_DECR_WRAP, g.GL_INCR_WRAP, g.GL_REPLACE)
    g.glEnable(g.GL_CULL_FACE)  # culling one face leaves the other's stencil state in use
    for k in range(12):
        g.glCullFace((g.GL_FRONT, g.GL_BACK)[k % 2] if k < 8 else g.GL_FRONT)
        if k == 8:
            g.glDisable(g.GL_CULL_FACE)
        _tri(g, rng)
    return _buffers(g)


@pytest.mark.mesa
def test_stencil_depth_ops_both_faces(mesa):
    from pygl_soft.reference import fresh_mesa

    ctx = pygl_soft.create_context(W, H)
    gl = fresh_mesa(W, H)
    ours, theirs = _depth_ops_scene(S), _depth_ops_scene(gl)
    _compare(ctx, gl, ours, theirs, "ops")
    assert len(np.unique(ctx.stencil)) >= 4


def _clear_scene(g):
    g.glClearStencil(0x1234)  # low 8 bits: 0x34
    g.glClear(g.GL_STENCIL_BUFFER_BIT)
    g.glEnable(g.GL_SCISSOR_TEST)
    g.glScissor(5, 7, 20, 13)
    g.glStencilMask(0x0F)
    g.glClearStencil(0xAB)
    g.glClear(g.GL_STENCIL_BUFFER_BIT)
    g.glStencilMaskSeparate(g.GL_BACK, 0xFF)  # the back mask does not act on glClear
    g.glStencilMaskSeparate(g.GL_FRONT, 0x00)
    g.glClearStencil(0xFF)
    g.glClear(g.GL_STENCIL_BUFFER_BIT)
    g.glDisable(g.GL_SCISSOR_TEST)
    return _buffers(g)


@pytest.mark.mesa
def test_clear_stencil_scissor_and_mask(mesa):
    from pygl_soft.reference import fresh_mesa

    ctx = pygl_soft.create_context(W, H)
    gl = fresh_mesa(W, H)
    ours, theirs = _clear_scene(S), _clear_scene(gl)
    _compare(ctx, gl, ours, theirs, "clear")
    assert set(np.unique(ctx.stencil)) == {0x34, 0x3B}


_QUERIES = ("GL_STENCIL_FUNC", "GL_STENCIL_REF", "GL_STENCIL_VALUE_MASK", "GL_STENCIL_FAIL",
            "GL_STENCIL_PASS_DEPTH_FAIL", "GL_STENCIL_PASS_DEPTH_PASS", "GL_STENCIL_WRITEMASK",
            "GL_STENCIL_BACK_FUNC", "GL_STENCIL_BACK_REF", "GL_STENCIL_BACK_VALUE_MASK", "GL_STENCIL_BACK_FAIL",
            "GL_STENCIL_BACK_PASS_DEPTH_FAIL", "GL_STENCIL_BACK_PASS_DEPTH_PASS", "GL_STENCIL_BACK_WRITEMASK",
            "GL_STENCIL_CLEAR_VALUE", "GL_STENCIL_BITS")


def _state(g):
    out = []
    for name in _QUERIES:
        p = getattr(g, name)
        out.append((name, int(g.glGetIntegerv(p)), float(g.glGetFloatv(p)), int(g.glGetBooleanv(p))))
    out.append(int(g.glIsEnabled(g.GL_STENCIL_TEST)))
    return out


@pytest.mark.mesa
def test_stencil_queries_and_errors(mesa_clean):
    from pygl_soft.reference import fresh_mesa

    pygl_soft.create_context(8, 8)
    gl = fresh_mesa(8, 8)
    logs = {}
    for g in (S, gl):
        log = [_state(g)]
        bad = [lambda: g.glStencilFunc(0x1234, 0, 0), lambda: g.glStencilOp(0x1234, g.GL_KEEP, g.GL_KEEP),
               lambda: g.glStencilOp(g.GL_KEEP, g.GL_KEEP, g.GL_ONE),
               lambda: g.glStencilFuncSeparate(g.GL_FRONT, 0x1234, 0, 0),
               lambda: g.glStencilFuncSeparate(0x1234, g.GL_LESS, 0, 0),
               lambda: g.glStencilFuncSeparate(g.GL_FRONT_LEFT, g.GL_LESS, 0, 0),
               lambda: g.glStencilOpSeparate(0x1234, g.GL_KEEP, g.GL_KEEP, g.GL_KEEP),
               lambda: g.glStencilMaskSeparate(0x1234, 1)]
        for call in bad:
            call()
            log.append(int(g.glGetError()))
        log.append(_state(g))  # invalid calls changed nothing
        g.glEnable(g.GL_STENCIL_TEST)
        g.glStencilFunc(g.GL_LESS, 300, 0x1FF)
        g.glStencilFuncSeparate(g.GL_BACK, g.GL_GREATER, -5, 0xFFFFFFFF)
        g.glStencilOp(g.GL_INCR, g.GL_DECR_WRAP, g.GL_INVERT)
        g.glStencilOpSeparate(g.GL_FRONT, g.GL_ZERO, g.GL_REPLACE, g.GL_INCR_WRAP)
        g.glStencilMask(0x80000000)
        g.glStencilMaskSeparate(g.GL_FRONT, 0x1234)
        g.glClearStencil(-3)
        log.append(_state(g))
        g.glStencilFuncSeparate(g.GL_FRONT_AND_BACK, g.GL_EQUAL, 7, 0xF0)
        g.glStencilOpSeparate(g.GL_FRONT_AND_BACK, g.GL_KEEP, g.GL_DECR, g.GL_REPLACE)
        g.glStencilMaskSeparate(g.GL_FRONT_AND_BACK, 0xFFFFFFFF)
        g.glClearStencil(0x1234)
        log.append(_state(g))
        g.glBegin(g.GL_TRIANGLES)
        g.glStencilFunc(g.GL_LESS, 0, 0)
        g.glEnd()
        log.append(int(g.glGetError()))
        log.append(int(g.glGetError()))
        logs[g] = log
    assert logs[S] == logs[gl]


def _saturate_scene(g, op):
    """INCR / DECR clamp and the _WRAP forms wrap: overlapping triangles near 255 / 0."""
    rng = np.random.default_rng(3)
    g.glClearStencil(0xFE if op in (g.GL_INCR, g.GL_INCR_WRAP) else 0x01)
    g.glClear(g.GL_STENCIL_BUFFER_BIT)
    g.glEnable(g.GL_STENCIL_TEST)
    g.glStencilFunc(g.GL_ALWAYS, 0, 0xFF)
    g.glStencilOp(g.GL_KEEP, g.GL_KEEP, op)
    for _ in range(5):
        _tri(g, rng)
    g.glStencilFunc(g.GL_LESS, 0x80, 0xFF)  # colour where the stencil value is above 0x80
    g.glStencilOp(g.GL_KEEP, g.GL_KEEP, g.GL_KEEP)
    _tri(g, rng, (0.2, 0.9, 0.4, 1.0))
    return _buffers(g)


@pytest.mark.mesa
@pytest.mark.parametrize("op", (S.GL_INCR, S.GL_INCR_WRAP, S.GL_DECR, S.GL_DECR_WRAP), ids=lambda o: hex(o))
def test_stencil_saturate_and_wrap(mesa, op):
    from pygl_soft.reference import fresh_mesa

    ctx = pygl_soft.create_context(W, H)
    gl = fresh_mesa(W, H)
    ours, theirs = _saturate_scene(S, op), _saturate_scene(gl, op)
    _compare(ctx, gl, ours, theirs, op)
    assert len(np.unique(ctx.stencil)) >= (2 if op in (S.GL_INCR, S.GL_DECR) else 3)
