"""Attachment formats of framebuffer objects against Mesa llvmpipe (pipeline/depthstore.py,
core/fbo_objects.py, core/readpixels.py, core/framebuffer.py, core/fbo_calls.py glDrawBuffers).

The scene cases of conformance/scenes_fbo.py for these formats (``depth-*``, ``shadow-*``, ``format-*f``,
``format-scene-*``, ``format-rgb565`` ..., ``draw-buffers-*``) run in tests/test_pipeline_fbo.py
(``test_scene_pixel_exact``, every case of the module); the tests here probe each conversion directly:

* depth formats (DEPTH_COMPONENT16/24/32/32F, generic DEPTH_COMPONENT,
  DEPTH24_STENCIL8, DEPTH32F_STENCIL8; textures and renderbuffers): the sizes reported, the depth test
  at the format's precision, the clear value, polygon offset's mrd, glReadPixels in every depth type,
  glCopyTexImage of depth, and shadow mapping from the rendered texture -- each exact;
* the fragment z conversion for each format over many distinct z values (a steep triangle), read back
  unquantised where the format allows;
* colour formats: float (RGBA/RGB/RG/R, 16 and 32 bits), RGB565, RGBA4, RGB5_A1, RGB10_A2, RGBA16 -- the
  store of each, clears, blending where modelled -- and several draw buffers (glDrawBuffers, its errors);
* what is not modelled keeps raising NotImplementedError.
"""
import numpy as np
import pytest

import pygl_soft
from conformance import scenes_fbo as S
from pygl_soft.core import enums as E

#: (internal format, texture upload or None (renderbuffer), the depth read-back type that shows every bit)
_RAW = ((E.GL_DEPTH_COMPONENT16, None, E.GL_UNSIGNED_INT), (E.GL_DEPTH_COMPONENT24, None, E.GL_UNSIGNED_INT),
        (E.GL_DEPTH_COMPONENT32, None, E.GL_UNSIGNED_INT), (E.GL_DEPTH_COMPONENT32F, None, E.GL_FLOAT),
        (E.GL_DEPTH32F_STENCIL8, None, E.GL_FLOAT),
        (E.GL_DEPTH_COMPONENT, (E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT), E.GL_UNSIGNED_INT))


def _z_stream(g, internal, upload, read_type, seed, offset=None, func=E.GL_ALWAYS):
    """Steep random triangles into a 64x64 depth buffer of ``internal``; the depth read back raw."""
    rng = np.random.default_rng(seed)
    point = E.GL_DEPTH_STENCIL_ATTACHMENT if internal == E.GL_DEPTH32F_STENCIL8 else E.GL_DEPTH_ATTACHMENT
    S._depth_fbo(g, internal, upload, point, 64)
    g.glViewport(0, 0, 64, 64)
    g.glClearDepth(float(rng.random()))
    g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)
    g.glEnable(E.GL_DEPTH_TEST)
    g.glDepthFunc(func)
    if offset is not None:
        g.glEnable(E.GL_POLYGON_OFFSET_FILL)
        g.glPolygonOffset(*offset)
    g.glBegin(E.GL_TRIANGLES)
    for _ in range(12):
        for _ in range(3):
            g.glColor4f(*rng.random(4))
            g.glVertex3f(*(rng.random(3) * np.array([2.4, 2.4, 2.6]) - np.array([1.2, 1.2, 1.3])))
    g.glEnd()
    g.glDisable(E.GL_POLYGON_OFFSET_FILL)
    return g.glReadPixels(0, 0, 64, 64, E.GL_DEPTH_COMPONENT, read_type)


def _both(fn, every_read=True):
    """Run ``fn`` on pygl_soft, replay its log on Mesa; every glReadPixels' bytes of each, concatenated."""
    from pygl_soft import GL
    from pygl_soft.reference import fresh_mesa
    from pygl_soft.reference.window import WindowReplay

    ctx = pygl_soft.create_context(64, 64)
    ours = []
    real = GL.glReadPixels

    def read(*args):
        value = real(*args)
        ours.append(value)
        return value

    fn(_Reads(GL, read))
    log = list(ctx.call_log)
    pygl_soft.make_current(None)
    gl = fresh_mesa(64, 64)
    issue = WindowReplay()
    theirs = []
    for name, args in log:
        value = issue(gl, name, args)
        if name == "glReadPixels":
            theirs.append(value)
    assert gl.glGetError() == 0
    if not every_read:
        ours, theirs = ours[-1:], theirs[-1:]
    flat = lambda values: np.frombuffer(b"".join(bytes(np.asarray(v)) for v in values), np.uint8)  # noqa: E731
    return flat(ours), flat(theirs)


class _Reads:
    """``GL`` with glReadPixels replaced (to keep every read-back)."""

    def __init__(self, gl, read):
        self._gl, self.glReadPixels = gl, read

    def __getattr__(self, name):
        return getattr(self._gl, name)


@pytest.mark.parametrize("internal, upload, read_type", _RAW, ids=lambda v: f"0x{v:04X}" if isinstance(v, int) else "")
@pytest.mark.parametrize("seed", [1, 2])
def test_fragment_depth_conversion(mesa, internal, upload, read_type, seed):
    """GL_ALWAYS writes every fragment's converted z: the stored values equal Mesa's bit for bit."""
    ours, theirs = _both(lambda g: _z_stream(g, internal, upload, read_type, seed))
    assert (ours == theirs).all(), int((ours != theirs).sum())


@pytest.mark.parametrize("internal", [E.GL_DEPTH_COMPONENT16, E.GL_DEPTH_COMPONENT32, E.GL_DEPTH_COMPONENT32F])
@pytest.mark.parametrize("offset", [(0.0, 1.0), (0.0, -3.0), (1.5, 2.0)])
def test_polygon_offset_per_format(mesa, internal, offset):
    """Polygon offset's units scale with the format (mrd 1/(2^b - 1); float: 2^(exp(max |z|) - 23))."""
    read_type = E.GL_FLOAT if internal == E.GL_DEPTH_COMPONENT32F else E.GL_UNSIGNED_INT
    ours, theirs = _both(lambda g: _z_stream(g, internal, None, read_type, 7, offset=offset))
    assert (ours == theirs).all(), int((ours != theirs).sum())


@pytest.mark.parametrize("internal", [E.GL_DEPTH_COMPONENT16, E.GL_DEPTH_COMPONENT24, E.GL_DEPTH_COMPONENT32,
                                      E.GL_DEPTH_COMPONENT32F, E.GL_DEPTH32F_STENCIL8])
def test_clear_values(mesa, internal):
    """glClear's depth (util_pack_z) for 200 random clear depths, read back in every bit."""
    depths = np.random.default_rng(internal).random(200)
    depths[:4] = (0.0, 1.0, 0.5, 1.0 / 3.0)
    read_type = E.GL_FLOAT if internal in (E.GL_DEPTH_COMPONENT32F, E.GL_DEPTH32F_STENCIL8) else E.GL_UNSIGNED_INT
    point = E.GL_DEPTH_STENCIL_ATTACHMENT if internal == E.GL_DEPTH32F_STENCIL8 else E.GL_DEPTH_ATTACHMENT

    def body(g):
        S._depth_fbo(g, internal, None, point, 64)
        for d in depths:
            g.glClearDepth(float(d))
            g.glClear(E.GL_DEPTH_BUFFER_BIT)
            g.glReadPixels(0, 0, 1, 1, E.GL_DEPTH_COMPONENT, read_type)
        # scissored clears: llvmpipe has no scissored clear, st_Clear draws a quad (the fragment path's
        # conversion of fl(fl(d * 2 - 1) * 0.5 + 0.5)); a box covering the buffer clears directly
        g.glEnable(E.GL_SCISSOR_TEST)
        for k, d in enumerate(depths[:100]):
            g.glScissor(k % 7, 1, 60, 63 if k % 2 else 64)
            g.glClearDepth(float(d))
            g.glClear(E.GL_DEPTH_BUFFER_BIT)
            g.glReadPixels(10, 10, 1, 1, E.GL_DEPTH_COMPONENT, read_type)
        g.glScissor(0, 0, 64, 64)
        g.glClearDepth(0.123456789)
        g.glClear(E.GL_DEPTH_BUFFER_BIT)
        g.glScissor(5, 7, 20, 9)
        g.glClearDepth(0.3)
        g.glClear(E.GL_DEPTH_BUFFER_BIT)
        g.glDisable(E.GL_SCISSOR_TEST)
        return g.glReadPixels(0, 0, 64, 64, E.GL_DEPTH_COMPONENT, read_type)

    ours, theirs = _both(body)
    assert (ours == theirs).all()


@pytest.mark.parametrize("internal", [E.GL_DEPTH24_STENCIL8, E.GL_DEPTH32F_STENCIL8])
@pytest.mark.parametrize("stencil_mask", [0xFF, 0x0F])
def test_clear_depth_with_masked_stencil(mesa, internal, stencil_mask):
    """Depth and stencil clear together: a partial stencil write mask sends the depth clear down the
    quad path too (st_cb_clear.c), visible in the depth's low bits."""
    read_type = E.GL_FLOAT if internal == E.GL_DEPTH32F_STENCIL8 else E.GL_UNSIGNED_INT

    def body(g):
        S._depth_fbo(g, internal, None, E.GL_DEPTH_STENCIL_ATTACHMENT, 64)
        g.glStencilMask(stencil_mask)
        g.glClearStencil(0x5A)
        for d in np.random.default_rng(11).random(60):
            g.glClearDepth(float(d))
            g.glClear(E.GL_DEPTH_BUFFER_BIT | E.GL_STENCIL_BUFFER_BIT)
            g.glReadPixels(3, 3, 1, 1, E.GL_DEPTH_COMPONENT, read_type)
            g.glReadPixels(3, 3, 1, 1, E.GL_STENCIL_INDEX, E.GL_UNSIGNED_BYTE)
        g.glStencilMask(0xFF)
        return g.glReadPixels(0, 0, 64, 64, E.GL_DEPTH_COMPONENT, read_type)

    ours, theirs = _both(body, every_read=True)
    assert (ours == theirs).all()


@pytest.mark.parametrize("fmt", [E.GL_LUMINANCE16, E.GL_RGBA8_SNORM, E.GL_RGB16, E.GL_RGBA16_SNORM])
def test_unmodelled_colour_formats_still_raise(soft, fmt):
    """Colour formats whose store is not measured keep raising NotImplementedError."""
    t = soft.glGenTextures(1)
    soft.glBindTexture(E.GL_TEXTURE_2D, t)
    soft.glTexImage2D(E.GL_TEXTURE_2D, 0, fmt, 8, 8, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, None)
    f = soft.glGenFramebuffers(1)
    soft.glBindFramebuffer(E.GL_FRAMEBUFFER, f)
    soft.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, t, 0)
    with pytest.raises(NotImplementedError, match="not modelled"):
        soft.glClear(E.GL_COLOR_BUFFER_BIT)


def _color_fbo(g, internal, size=64):
    t = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, t)
    g.glTexImage2D(E.GL_TEXTURE_2D, 0, internal, size, size, 0, E.GL_RGBA, E.GL_FLOAT, None)
    f = g.glGenFramebuffers(1)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, f)
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, t, 0)
    g.glViewport(0, 0, size, size)
    return t


def _random_triangles(g, seed, n=40):
    rng = np.random.default_rng(seed)
    g.glBegin(E.GL_TRIANGLES)
    for _ in range(3 * n):
        g.glColor4f(*rng.random(4))
        g.glVertex2f(*(rng.random(2) * 2.4 - 1.2))
    g.glEnd()


#: (internal format, the glReadPixels (format, type) that shows every stored bit)
_STORES = ((E.GL_RGBA32F, E.GL_RGBA, E.GL_FLOAT), (E.GL_RGBA16F, E.GL_RGBA, E.GL_HALF_FLOAT),
           (E.GL_R11F_G11F_B10F, E.GL_RGB, E.GL_FLOAT),
           (E.GL_RGB565, E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5), (E.GL_RGBA4, E.GL_RGBA, E.GL_UNSIGNED_SHORT_4_4_4_4),
           (E.GL_RGB5_A1, E.GL_RGBA, E.GL_UNSIGNED_SHORT_5_5_5_1),
           (E.GL_RGB10_A2, E.GL_RGBA, E.GL_UNSIGNED_INT_10_10_10_2), (E.GL_RGBA16, E.GL_RGBA, E.GL_UNSIGNED_SHORT))


@pytest.mark.parametrize("internal, fmt, typ", _STORES, ids=lambda v: f"0x{v:04X}")
def test_colour_store(mesa, internal, fmt, typ):
    """Smooth-shaded random triangles: every stored bit equal (the fragment colour's conversion per format),
    then 100 random clears (util_iround / float to half toward zero), each read back."""
    def body(g):
        _color_fbo(g, internal)
        g.glClearColor(0.0, 0.0, 0.0, 0.0)
        g.glClear(E.GL_COLOR_BUFFER_BIT)
        _random_triangles(g, internal)
        g.glReadPixels(0, 0, 64, 64, fmt, typ)
        for c in np.random.default_rng(internal + 1).random((100, 4)) * 1.2 - 0.1:
            g.glClearColor(*map(float, c))
            g.glClear(E.GL_COLOR_BUFFER_BIT)
            g.glReadPixels(0, 0, 1, 1, fmt, typ)
        return None

    ours, theirs = _both(body)
    assert (ours == theirs).all(), int((ours != theirs).sum())


@pytest.mark.parametrize("internal", [E.GL_RGB565, E.GL_RGBA4, E.GL_RGB5_A1])
def test_blend_into_packed_formats(mesa, internal):
    """Overlapping blended triangles in one draw: each fragment blends with the stored (expanded) bits."""
    fmt, typ = {E.GL_RGB565: (E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5),
                E.GL_RGBA4: (E.GL_RGBA, E.GL_UNSIGNED_SHORT_4_4_4_4),
                E.GL_RGB5_A1: (E.GL_RGBA, E.GL_UNSIGNED_SHORT_5_5_5_1)}[internal]

    def body(g):
        _color_fbo(g, internal)
        g.glClearColor(0.3, 0.5, 0.7, 0.9)
        g.glClear(E.GL_COLOR_BUFFER_BIT)
        g.glEnable(E.GL_BLEND)
        g.glBlendFunc(E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)
        _random_triangles(g, 5)
        g.glBlendFuncSeparate(E.GL_DST_COLOR, E.GL_SRC_COLOR, E.GL_ONE, E.GL_ONE_MINUS_DST_ALPHA)
        _random_triangles(g, 6)
        g.glBlendFunc(E.GL_ONE_MINUS_DST_ALPHA, E.GL_DST_ALPHA)  # RGB565: the destination alpha reads 1
        _random_triangles(g, 10)
        g.glDisable(E.GL_BLEND)
        g.glEnable(E.GL_ALPHA_TEST)
        g.glAlphaFunc(E.GL_GREATER, 0.5)
        _random_triangles(g, 7)
        g.glDisable(E.GL_ALPHA_TEST)
        g.glColorMask(1, 0, 1, 0)
        _random_triangles(g, 8, n=10)
        g.glColorMask(1, 1, 1, 1)
        return g.glReadPixels(0, 0, 64, 64, fmt, typ)

    ours, theirs = _both(body)
    assert (ours == theirs).all(), int((ours != theirs).sum())


_FLOAT_BLENDS = (
    (E.GL_FUNC_ADD, E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA, E.GL_ONE, E.GL_ONE_MINUS_SRC_ALPHA),
    (E.GL_FUNC_ADD, E.GL_ONE, E.GL_ONE, E.GL_ONE, E.GL_ONE),
    (E.GL_FUNC_ADD, E.GL_DST_COLOR, E.GL_SRC_COLOR, E.GL_DST_ALPHA, E.GL_ZERO),
    (E.GL_FUNC_ADD, E.GL_SRC_ALPHA, E.GL_SRC_ALPHA, E.GL_ONE_MINUS_DST_ALPHA, E.GL_ONE_MINUS_DST_ALPHA),
    (E.GL_FUNC_SUBTRACT, E.GL_ONE_MINUS_DST_COLOR, E.GL_ONE_MINUS_SRC_COLOR, E.GL_SRC_ALPHA, E.GL_DST_ALPHA),
    (E.GL_FUNC_REVERSE_SUBTRACT, E.GL_CONSTANT_COLOR, E.GL_ONE_MINUS_CONSTANT_ALPHA, E.GL_CONSTANT_ALPHA,
     E.GL_ONE),
    (E.GL_FUNC_ADD, E.GL_SRC_ALPHA_SATURATE, E.GL_ONE, E.GL_SRC_ALPHA_SATURATE, E.GL_ONE_MINUS_SRC_ALPHA),
    (E.GL_MIN, E.GL_ONE, E.GL_ONE, E.GL_ONE, E.GL_ONE), (E.GL_MAX, E.GL_ONE, E.GL_ONE, E.GL_ONE, E.GL_ONE),
    # the destination alpha of a format without alpha reads 1, also between the fragments of one draw
    (E.GL_FUNC_ADD, E.GL_ONE_MINUS_DST_ALPHA, E.GL_DST_ALPHA, E.GL_ONE, E.GL_ONE))


@pytest.mark.parametrize("internal", [E.GL_RGBA32F, E.GL_RGBA16F, E.GL_RG32F, E.GL_R11F_G11F_B10F])
@pytest.mark.parametrize("blend", _FLOAT_BLENDS, ids=lambda b: "-".join(f"{v:x}" for v in b))
def test_float_blending(mesa, internal, blend):
    """Blending into a float buffer: float32 arithmetic on the stored destination, the unclamped blend
    colour, out-of-range clears (then the 16-bit store toward zero)."""
    eq, srgb, drgb, sa, da = blend

    def body(g):
        _color_fbo(g, internal)
        g.glClearColor(1.5, -0.25, 0.4, 0.7)
        g.glClear(E.GL_COLOR_BUFFER_BIT)
        _random_triangles(g, 3, n=20)
        g.glEnable(E.GL_BLEND)
        g.glBlendColor(1.25, 0.5, -0.5, 0.3)
        g.glBlendEquation(eq)
        g.glBlendFuncSeparate(srgb, drgb, sa, da)
        _random_triangles(g, 4)
        g.glDisable(E.GL_BLEND)
        return g.glReadPixels(0, 0, 64, 64, E.GL_RGBA, E.GL_FLOAT)

    ours, theirs = _both(body)
    assert (ours == theirs).all(), int((ours != theirs).sum())


@pytest.mark.parametrize("internal", [E.GL_RGB10_A2, E.GL_RGBA16])
def test_blending_not_modelled_on_wide_formats(soft, internal):
    """Blending into RGB10_A2 / RGBA16 (llvmpipe blends in unorm16) raises NotImplementedError."""
    _color_fbo(soft, internal, 8)
    soft.glEnable(E.GL_BLEND)
    with pytest.raises(NotImplementedError, match="not modelled"):
        _random_triangles(soft, 1, n=2)
        soft.glClear(E.GL_DEPTH_BUFFER_BIT)  # draws what glEnd held back


def test_draw_buffers_state(soft):
    """glDrawBuffers sets DRAW_BUFFERi; glDrawBuffer resets the others to NONE; the errors change nothing."""
    _color_fbo(soft, E.GL_RGBA8, 8)
    soft.glDrawBuffers(3, [E.GL_COLOR_ATTACHMENT2, E.GL_NONE, E.GL_COLOR_ATTACHMENT0])
    assert [int(soft.glGetIntegerv(E.GL_DRAW_BUFFER0 + i)) for i in range(4)] == [
        E.GL_COLOR_ATTACHMENT2, E.GL_NONE, E.GL_COLOR_ATTACHMENT0, E.GL_NONE]
    soft.glDrawBuffers(2, [E.GL_COLOR_ATTACHMENT1, E.GL_COLOR_ATTACHMENT1])
    assert soft.glGetError() == E.GL_INVALID_OPERATION
    assert int(soft.glGetIntegerv(E.GL_DRAW_BUFFER0)) == E.GL_COLOR_ATTACHMENT2
    soft.glDrawBuffer(E.GL_COLOR_ATTACHMENT1)
    assert int(soft.glGetIntegerv(E.GL_DRAW_BUFFER2)) == E.GL_NONE


@pytest.mark.parametrize("internal", [E.GL_RGBA8, E.GL_RGB8, E.GL_SRGB8_ALPHA8, E.GL_R8, E.GL_RG8, E.GL_ALPHA8,
                                      E.GL_LUMINANCE8, E.GL_LUMINANCE8_ALPHA8, E.GL_RGB565, E.GL_RGBA16F,
                                      E.GL_RGBA32F, E.GL_RGB10_A2, E.GL_RGBA16])
@pytest.mark.parametrize("func", [E.GL_GREATER, E.GL_LEQUAL, E.GL_EQUAL])
def test_alpha_test_precision(mesa, internal, func):
    """lp_bld_alpha: in 8 bits into an RGBA8 variant (RGBA8, RGB8, SRGB8_ALPHA8), in float into any other
    buffer 0 (R8, RG8, ALPHA8, LUMINANCE8, ..., RGB565, float, RGB10_A2, RGBA16)."""
    def body(g):
        _color_fbo(g, internal)
        g.glClearColor(0.1, 0.2, 0.3, 0.4)
        g.glClear(E.GL_COLOR_BUFFER_BIT)
        g.glEnable(E.GL_ALPHA_TEST)
        g.glAlphaFunc(func, 0.5 if func != E.GL_EQUAL else 128 / 255)
        _random_triangles(g, 9, n=60)
        g.glDisable(E.GL_ALPHA_TEST)
        return g.glReadPixels(0, 0, 64, 64, E.GL_RGBA, E.GL_FLOAT)

    ours, theirs = _both(body)
    assert (ours == theirs).all(), int((ours != theirs).sum())
