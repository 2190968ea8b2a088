"""glClear, glReadPixels and glCopyTex(Sub)Image from the colour buffer, against Mesa."""
import numpy as np
import pytest

from pygl_soft.core import enums as E


def both(soft, steps, reads, size=(16, 16)):
    import pygl_soft
    from pygl_soft.reference import fresh_mesa
    from pygl_soft.reference.calls import call, get_tex_image

    out = {}
    for who in ("soft", "mesa"):
        gl = soft if who == "soft" else fresh_mesa(*size)
        if who == "soft":
            pygl_soft.create_context(*size)
        errors = []
        for name, *args in steps:
            (getattr(gl, name)(*args) if who == "soft" else call(gl, name, tuple(args)))
            errors.append(int(gl.glGetError()))
        got = []
        for target, level, fmt, typ in reads:
            if who == "soft":
                buf = np.full(4096, 0xAB, np.uint8)
                gl.glGetTexImage(target, level, fmt, typ, buf)
                got.append(buf.tobytes())
            else:
                got.append(get_tex_image(gl, target, level, fmt, typ, 4096))
        out[who] = (errors, got)
    return out


CLEAR = [("glClearColor", 0.25, 0.5, 0.75, 1.0), ("glClear", E.GL_COLOR_BUFFER_BIT)]


@pytest.mark.parametrize("internal", [E.GL_RGBA8, E.GL_RGB8, E.GL_RGBA, E.GL_LUMINANCE, E.GL_ALPHA8, E.GL_RGB565,
                                      E.GL_RGBA4, E.GL_R8, E.GL_RG8, E.GL_RGBA16F, E.GL_RGBA32F, E.GL_SRGB8_ALPHA8])
def test_copyteximage2d_formats(soft, internal):
    steps = CLEAR + [("glBindTexture", E.GL_TEXTURE_2D, 1),
                     ("glCopyTexImage2D", E.GL_TEXTURE_2D, 0, internal, 2, 3, 8, 4, 0)]
    out = both(soft, steps, [(E.GL_TEXTURE_2D, 0, E.GL_RGBA, E.GL_FLOAT)])
    assert out["soft"] == out["mesa"]


def test_copy_errors_and_clipping(soft):
    steps = CLEAR + [("glBindTexture", E.GL_TEXTURE_2D, 1),
                     ("glCopyTexImage2D", E.GL_TEXTURE_2D, 0, 3, 0, 0, 4, 4, 0),        # legacy 3: INVALID_ENUM
                     ("glCopyTexImage2D", E.GL_TEXTURE_2D, 0, 0x1234, 0, 0, 4, 4, 0),   # bad format
                     ("glCopyTexImage2D", E.GL_TEXTURE_2D, -1, E.GL_RGBA8, 0, 0, 4, 4, 0),
                     ("glCopyTexImage2D", E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 0, 0, 4, 4, 2),
                     ("glCopyTexImage2D", E.GL_TEXTURE_2D, 0, E.GL_RGBA8UI, 0, 0, 4, 4, 0),
                     ("glCopyTexImage2D", E.GL_PROXY_TEXTURE_2D, 0, E.GL_RGBA8, 0, 0, 4, 4, 0),
                     ("glCopyTexImage2D", E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 12, 12, 8, 8, 0),   # partly outside
                     ("glClearColor", 1.0, 0.0, 0.0, 1.0), ("glClear", E.GL_COLOR_BUFFER_BIT),
                     ("glCopyTexSubImage2D", E.GL_TEXTURE_2D, 0, 1, 1, 0, 0, 2, 2),
                     ("glCopyTexSubImage2D", E.GL_TEXTURE_2D, 0, 7, 7, 0, 0, 2, 2),           # out of range
                     ("glCopyTexSubImage2D", E.GL_TEXTURE_2D, 1, 0, 0, 0, 0, 2, 2)]           # no level 1
    out = both(soft, steps, [(E.GL_TEXTURE_2D, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE)])
    assert out["soft"] == out["mesa"]


def test_copy_into_1d_3d_cube_and_arrays(soft):
    steps = CLEAR + [("glBindTexture", E.GL_TEXTURE_1D, 1),
                     ("glCopyTexImage1D", E.GL_TEXTURE_1D, 0, E.GL_RGBA8, 3, 5, 6, 0),
                     ("glCopyTexSubImage1D", E.GL_TEXTURE_1D, 0, 2, 0, 0, 3),
                     ("glBindTexture", E.GL_TEXTURE_3D, 2),
                     ("glTexImage3D", E.GL_TEXTURE_3D, 0, E.GL_RGBA8, 4, 4, 3, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE,
                      bytes(range(192))),
                     ("glCopyTexSubImage3D", E.GL_TEXTURE_3D, 0, 1, 1, 2, 0, 0, 2, 2),
                     ("glBindTexture", E.GL_TEXTURE_CUBE_MAP, 3),
                     ("glCopyTexImage2D", E.GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, E.GL_RGBA8, 0, 0, 4, 4, 0),
                     ("glCopyTexImage2D", E.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, E.GL_RGBA8, 0, 0, 4, 3, 0),
                     ("glBindTexture", E.GL_TEXTURE_1D_ARRAY, 4),
                     ("glCopyTexImage2D", E.GL_TEXTURE_1D_ARRAY, 0, E.GL_RGBA8, 0, 0, 4, 3, 0)]
    reads = [(E.GL_TEXTURE_1D, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE), (E.GL_TEXTURE_3D, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
             (E.GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
             (E.GL_TEXTURE_1D_ARRAY, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE)]
    out = both(soft, steps, reads)
    assert out["soft"] == out["mesa"]


@pytest.mark.parametrize("color", [(0.0, 1.0, 0.5, 0.25), (1 / 255, 0.5 / 255, 127.5 / 255, 2.0), (-1.0, 0.3, 0.7, 0.9)])
def test_clear_and_read_pixels(soft, color):
    import pygl_soft
    from pygl_soft.reference import fresh_mesa

    results = []
    for gl in (soft, None):
        if gl is None:
            gl = fresh_mesa(8, 8)
        else:
            pygl_soft.create_context(8, 8)
        gl.glClearColor(*color)
        gl.glClear(E.GL_COLOR_BUFFER_BIT)
        results.append((gl.glReadPixels(1, 2, 3, 2, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
                        np.asarray(gl.glReadPixels(0, 0, 2, 2, E.GL_RGB, E.GL_FLOAT)).tobytes(),
                        int(gl.glGetError())))
    assert results[0] == results[1]


@pytest.mark.parametrize("internal", [E.GL_DEPTH_COMPONENT16, E.GL_DEPTH_COMPONENT24, E.GL_DEPTH_COMPONENT32F,
                                      E.GL_DEPTH24_STENCIL8, E.GL_DEPTH_COMPONENT, E.GL_DEPTH_COMPONENT32])
def test_copy_depth_formats(soft, internal):
    """glClear of the 24-bit depth buffer, then glCopyTexImage2D into a depth texture, read back.

    The clear is ``lrint(double(depth) * 0xffffff)`` (util_pack_z; a float32
    product differs on ~21% of depths); the copy is a blit: the Z24 value
    read as ``fl(z * fl(1/0xffffff))`` and packed into the texture's format
    (Z16 ``rint(z * 65535)``, Z24 unchanged, Z32F the float, Z32_UNORM
    ``(r << 1) - (r >> 31)`` with ``r = trunc(z * 2^31)``: the depth
    0.0027452064 is the one that ``fl(z * 2^32)`` got wrong).
    """
    rng = np.random.default_rng(internal)
    for d in [0.3599531, 0.5 + 2 ** -26, 0.0027452064082378325, 1.0, 0.0, *rng.random(10)]:
        steps = [("glClearDepth", float(d)), ("glClear", E.GL_DEPTH_BUFFER_BIT),
                 ("glBindTexture", E.GL_TEXTURE_2D, 1),
                 ("glCopyTexImage2D", E.GL_TEXTURE_2D, 0, internal, 0, 0, 4, 4, 0)]
        out = both(soft, steps, [(E.GL_TEXTURE_2D, 0, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT)])
        assert out["soft"] == out["mesa"], d


def test_matrix_queries_are_4x4(soft):
    """glGet* of a matrix gives a (4, 4) array, as PyOpenGL's does."""
    from pygl_soft.reference import fresh_mesa

    gl = fresh_mesa()
    for getter in ("glGetFloatv", "glGetDoublev", "glGetIntegerv", "glGetBooleanv"):
        for pname in (E.GL_MODELVIEW_MATRIX, E.GL_PROJECTION_MATRIX, E.GL_TEXTURE_MATRIX,
                      E.GL_TRANSPOSE_MODELVIEW_MATRIX):
            a, b = getattr(soft, getter)(pname), getattr(gl, getter)(pname)
            assert a.shape == b.shape == (4, 4) and a.dtype == b.dtype and (a == b).all()


@pytest.mark.parametrize("mask", [(1, 1, 1, 1), (1, 0, 1, 0), (0, 0, 0, 1)])
@pytest.mark.parametrize("depth_mask", [1, 0])
def test_clear_scissor_and_masks(soft, mask, depth_mask):
    """glClear inside the scissor box, per colour channel of glColorMask, depth only with glDepthMask."""
    steps = [("glClearColor", 0.25, 0.5, 0.75, 1.0), ("glClearDepth", 1.0),
             ("glClear", E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT),
             ("glEnable", E.GL_SCISSOR_TEST), ("glScissor", 2, 3, 5, 4),
             ("glColorMask", *mask), ("glDepthMask", depth_mask),
             ("glClearColor", 1.0, 0.0, 0.5, 0.0), ("glClearDepth", 0.25),
             ("glClear", E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT),
             ("glColorMask", 1, 1, 1, 1), ("glDisable", E.GL_SCISSOR_TEST),
             ("glBindTexture", E.GL_TEXTURE_2D, 1),
             ("glCopyTexImage2D", E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 0, 0, 16, 16, 0),
             ("glBindTexture", E.GL_TEXTURE_2D, 2),
             ("glCopyTexImage2D", E.GL_TEXTURE_2D, 0, E.GL_DEPTH_COMPONENT24, 0, 0, 16, 16, 0)]
    reads = [(E.GL_TEXTURE_2D, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE)]
    out = both(soft, steps + [("glBindTexture", E.GL_TEXTURE_2D, 1)], reads)
    assert out["soft"] == out["mesa"]
    out = both(soft, steps, [(E.GL_TEXTURE_2D, 0, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT)])
    assert out["soft"] == out["mesa"]


# --------------------------------------------------------------------------
# Every 8-bit value copied into every colour format (the blit's store conversion)

def _sweep_image(width=256, height=4):
    """RGBA8 source: a grey ramp 0..255, a ramp per channel in other orders, then random colours."""
    v = np.arange(width) % 256
    img = np.zeros((height, width, 4), np.uint8)
    img[0] = np.stack([v, v, v, v], -1)
    img[1] = np.stack([v, 255 - v, (v * 7) % 256, (v * 13) % 256], -1)
    img[2:] = np.random.default_rng(1).integers(0, 256, (height - 2, width, 4), dtype=np.uint8)
    return img


#: (format, type, bytes per pixel) read back from every texture, plus the format's own packed type.
_SWEEP_READS = [(E.GL_RGBA, E.GL_FLOAT, 16), (E.GL_RGBA, E.GL_UNSIGNED_BYTE, 4), (E.GL_RGBA, E.GL_UNSIGNED_SHORT, 8)]
_PACKED_READ = {"RGB565": (E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5, 2),
                "RGBA4": (E.GL_RGBA, E.GL_UNSIGNED_SHORT_4_4_4_4, 2),
                "RGB5_A1": (E.GL_RGBA, E.GL_UNSIGNED_SHORT_5_5_5_1, 2),
                "RGB5": (E.GL_RGBA, E.GL_UNSIGNED_SHORT_5_5_5_1, 2),
                "R3_G3_B2": (E.GL_RGB, E.GL_UNSIGNED_BYTE_3_3_2, 1),
                "RGB4": (E.GL_RGBA, E.GL_UNSIGNED_SHORT_4_4_4_4, 2),
                "RGBA2": (E.GL_RGBA, E.GL_UNSIGNED_SHORT_4_4_4_4, 2),
                "RGB10_A2": (E.GL_RGBA, E.GL_UNSIGNED_INT_2_10_10_10_REV, 4),
                "R11F_G11F_B10F": (E.GL_RGB, E.GL_UNSIGNED_INT_10F_11F_11F_REV, 4),
                "RGB9_E5": (E.GL_RGB, E.GL_UNSIGNED_INT_5_9_9_9_REV, 4)}
_SWEEP_FORMATS = ["RGB565", "RGB5_A1", "RGB5", "R3_G3_B2", "RGBA4", "RGB4", "RGBA2", "RGB10_A2", "R11F_G11F_B10F",
                  "RGB9_E5", "LUMINANCE8", "ALPHA8", "INTENSITY8", "LUMINANCE8_ALPHA8", "LUMINANCE16", "ALPHA16",
                  "INTENSITY16", "LUMINANCE16_ALPHA16", "LUMINANCE4", "LUMINANCE12_ALPHA4", "RGBA16", "RGB16", "R16",
                  "RGBA16F", "RGB16F", "R16F", "RGBA32F", "RG32F", "SRGB8", "SRGB8_ALPHA8", "SLUMINANCE8_ALPHA8",
                  "RGBA8", "RGB8", "RG8", "RGBA12", "RGB10", "RGBA8_SNORM", "RGBA16_SNORM", "LUMINANCE_ALPHA",
                  "INTENSITY"]


def _copy_sweep(who, internal, reads, sub, transfer):
    import pygl_soft
    from pygl_soft.reference import fresh_mesa
    from pygl_soft.reference.calls import call, get_tex_image

    img = _sweep_image()
    h, w = img.shape[:2]
    if who == "soft":
        pygl_soft.create_context(w, h)
        from pygl_soft import GL as gl
        c = lambda name, *args: getattr(gl, name)(*args)  # noqa: E731
    else:
        gl = fresh_mesa(w, h)
        c = lambda name, *args: call(gl, name, args)  # noqa: E731
    c("glWindowPos2i", 0, 0)
    c("glDrawPixels", w, h, E.GL_RGBA, E.GL_UNSIGNED_BYTE, img.tobytes())
    back = np.zeros(w * h * 4, np.uint8)
    gl.glReadPixels(0, 0, w, h, E.GL_RGBA, E.GL_UNSIGNED_BYTE, back)
    assert (back.reshape(h, w, 4) == img).all(), f"{who}: the source image did not survive glDrawPixels"
    for pname, value in transfer:
        c("glPixelTransferf", pname, value)
    c("glBindTexture", E.GL_TEXTURE_2D, 5)
    if sub:
        c("glTexImage2D", E.GL_TEXTURE_2D, 0, internal, w + 2, h + 1, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, None)
        c("glCopyTexSubImage2D", E.GL_TEXTURE_2D, 0, 1, 1, 0, 0, w, h)
    else:
        c("glCopyTexImage2D", E.GL_TEXTURE_2D, 0, internal, 0, 0, w, h, 0)
    errors = [int(gl.glGetError())]
    got = []
    for fmt, typ, bpp in reads:
        size = (w + 2) * (h + 1) * bpp
        if who == "soft":
            buf = np.full(size, 0xAB, np.uint8)
            gl.glGetTexImage(E.GL_TEXTURE_2D, 0, fmt, typ, buf)
            got.append(buf.tobytes())
        else:
            got.append(get_tex_image(gl, E.GL_TEXTURE_2D, 0, fmt, typ, size))
        errors.append(int(gl.glGetError()))
    return errors, got


@pytest.mark.parametrize("name", _SWEEP_FORMATS)
def test_copy_packed_sweep(soft, mesa_clean, name):
    """glCopyTexImage2D / glCopyTexSubImage2D of every 8-bit value (and random colours) into ``name``.

    Measured: llvmpipe's blit stores RGB565, RGB5_A1, RGB5 and R3_G3_B2 as its
    colour buffers do (``u8 >> (8 - b)`` for 5 and 6 bits, ``scale_bits`` for 3
    and 2), not as texstore rounds (RGB565 was 58% exact before); every other
    format equals a glTexImage of the same GL_RGBA / GL_UNSIGNED_BYTE pixels.
    """
    internal = getattr(E, "GL_" + name)
    reads = _SWEEP_READS + ([_PACKED_READ[name]] if name in _PACKED_READ else [])
    for sub in (False, True):
        assert _copy_sweep("soft", internal, reads, sub, ()) == _copy_sweep("mesa", internal, reads, sub, ()), sub


@pytest.mark.parametrize("name", ["RGB565", "RGB5_A1", "R3_G3_B2", "RGBA4", "RGB10_A2", "R11F_G11F_B10F", "RGB9_E5",
                                  "LUMINANCE16", "RGBA16F", "SRGB8_ALPHA8"])
def test_copy_packed_sweep_with_transfer(soft, mesa_clean, name):
    """The same sweep under a colour scale / bias: Mesa's CPU fallback (texstore from float), exact too."""
    internal = getattr(E, "GL_" + name)
    reads = _SWEEP_READS + ([_PACKED_READ[name]] if name in _PACKED_READ else [])
    transfer = [(E.GL_RED_SCALE, 0.75), (E.GL_BLUE_BIAS, 0.125)]
    ours = _copy_sweep("soft", internal, reads, False, transfer)
    assert ours == _copy_sweep("mesa", internal, reads, False, transfer)


def test_copy_rgb565_is_a_shift(mesa_clean):
    """Mesa fact: a copied RGB565 texel is ``(r >> 3, g >> 2, b >> 3)`` of the RGBA8 source (not rounded)."""
    img = _sweep_image()
    _, (packed,) = _copy_sweep("mesa", E.GL_RGB565, [(E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5, 2)], False, ())
    h, w = img.shape[:2]
    v = np.frombuffer(packed, "<u2")[:w * h].reshape(h, w).astype(np.int64)
    src = img.astype(np.int64)
    expect = ((src[..., 0] >> 3) << 11) | ((src[..., 1] >> 2) << 5) | (src[..., 2] >> 3)
    assert (v == expect).all()


def test_copy_packed_from_window(mesa_clean):
    """The same store conversions copying from a y-inverted window (Mesa's EGL pbuffer), with sub-copies."""
    import pygl_soft
    from pygl_soft.reference import clear_window, open_mesa, replace_context
    from pygl_soft.reference.calls import call, get_tex_image

    img = _sweep_image()
    h, w = img.shape[:2]
    cases = [(E.GL_RGB565, _PACKED_READ["RGB565"]), (E.GL_RGB5_A1, _PACKED_READ["RGB5_A1"]),
             (E.GL_R3_G3_B2, _PACKED_READ["R3_G3_B2"]), (E.GL_RGBA8, (E.GL_RGBA, E.GL_UNSIGNED_BYTE, 4))]
    res = {}
    for who in ("soft", "mesa"):
        if who == "soft":
            pygl_soft.create_context(w, h, flip_y=True)
            from pygl_soft import GL as gl
            c = lambda name, *args: getattr(gl, name)(*args)  # noqa: E731
        else:
            gl = open_mesa()
            gl.glFinish()
            replace_context(w, h)
            gl.glViewport(0, 0, w, h)
            clear_window(gl)
            c = lambda name, *args: call(gl, name, args)  # noqa: E731
        c("glWindowPos2i", 0, 0)
        c("glDrawPixels", w, h, E.GL_RGBA, E.GL_UNSIGNED_BYTE, img.tobytes())
        out = []
        for internal, (fmt, typ, bpp) in cases:
            c("glBindTexture", E.GL_TEXTURE_2D, 3)
            c("glCopyTexImage2D", E.GL_TEXTURE_2D, 0, internal, 0, 1, w, h - 1, 0)
            c("glCopyTexSubImage2D", E.GL_TEXTURE_2D, 0, 3, 0, 0, 0, 50, 2)
            if who == "soft":
                buf = np.full(w * h * bpp, 0xAB, np.uint8)
                gl.glGetTexImage(E.GL_TEXTURE_2D, 0, fmt, typ, buf)
                out.append((int(gl.glGetError()), buf.tobytes()))
            else:
                out.append((int(gl.glGetError()), get_tex_image(gl, E.GL_TEXTURE_2D, 0, fmt, typ, w * h * bpp)))
        res[who] = out
    pygl_soft.make_current(None)
    assert res["soft"] == res["mesa"]


def _depth_stencil_fbo(rb_internal, point):
    return [("glBindFramebuffer", E.GL_FRAMEBUFFER, 1), ("glBindRenderbuffer", E.GL_RENDERBUFFER, 1),
            ("glRenderbufferStorage", E.GL_RENDERBUFFER, rb_internal, 16, 16),
            ("glFramebufferRenderbuffer", E.GL_FRAMEBUFFER, point, E.GL_RENDERBUFFER, 1),
            ("glBindRenderbuffer", E.GL_RENDERBUFFER, 2),
            ("glRenderbufferStorage", E.GL_RENDERBUFFER, E.GL_RGBA8, 16, 16),
            ("glFramebufferRenderbuffer", E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_RENDERBUFFER, 2)]


_DS_SOURCES = {"window": [],
               "fbo-depth24": _depth_stencil_fbo(E.GL_DEPTH_COMPONENT24, E.GL_DEPTH_ATTACHMENT),
               "fbo-d24s8": _depth_stencil_fbo(E.GL_DEPTH24_STENCIL8, E.GL_DEPTH_STENCIL_ATTACHMENT),
               "fbo-d24s8-depth-only": _depth_stencil_fbo(E.GL_DEPTH24_STENCIL8, E.GL_DEPTH_ATTACHMENT),
               "fbo-d32fs8": _depth_stencil_fbo(E.GL_DEPTH32F_STENCIL8, E.GL_DEPTH_STENCIL_ATTACHMENT)}


@pytest.mark.parametrize("source", list(_DS_SOURCES))
@pytest.mark.parametrize("internal", [E.GL_DEPTH24_STENCIL8, E.GL_DEPTH32F_STENCIL8])
def test_copy_depth_stencil(soft, mesa_clean, source, internal):
    """glCopyTex(Sub)Image2D into a DEPTH_STENCIL texture copies the stencil with the depth.

    Measured: st_CopyTexSubImage's blit mask is ZS (``st_get_blit_mask``), so
    the texture's stencil is the read buffer's (it was left 0); without a
    stencil attachment (a depth-only FBO, even a D24S8 attached as depth
    only) both calls are GL_INVALID_OPERATION (``renderbuffer_exists``).
    """
    ds_type = E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV if internal == E.GL_DEPTH32F_STENCIL8 else E.GL_UNSIGNED_INT_24_8
    word = np.array([0, 0x99], "<u4") if internal == E.GL_DEPTH32F_STENCIL8 else np.array([0x99], "<u4")
    both_bits = E.GL_DEPTH_BUFFER_BIT | E.GL_STENCIL_BUFFER_BIT
    pattern = [("glClearDepth", 0.7), ("glClearStencil", 0x37), ("glClear", both_bits),
               ("glEnable", E.GL_SCISSOR_TEST), ("glScissor", 1, 2, 2, 3), ("glClearDepth", 0.25),
               ("glClearStencil", 0xC4), ("glClear", both_bits),
               ("glDisable", E.GL_SCISSOR_TEST)]
    steps = _DS_SOURCES[source] + pattern + [
        ("glBindTexture", E.GL_TEXTURE_2D, 1), ("glCopyTexImage2D", E.GL_TEXTURE_2D, 0, internal, 0, 0, 5, 6, 0),
        ("glBindTexture", E.GL_TEXTURE_2D, 2),
        ("glTexImage2D", E.GL_TEXTURE_2D, 0, internal, 6, 6, 0, E.GL_DEPTH_STENCIL, ds_type,
         np.tile(word, 36).tobytes()),
        ("glCopyTexSubImage2D", E.GL_TEXTURE_2D, 0, 1, 1, 0, 1, 4, 4),
        ("glCopyTexSubImage2D", E.GL_TEXTURE_2D, 0, 4, 0, 14, 14, 2, 3)]  # partly outside the framebuffer
    reads = [(E.GL_TEXTURE_2D, 0, E.GL_DEPTH_STENCIL, ds_type), (E.GL_TEXTURE_2D, 0, E.GL_DEPTH_COMPONENT, E.GL_FLOAT)]
    for tex in (1, 2):
        out = both(soft, steps + [("glBindTexture", E.GL_TEXTURE_2D, tex)], reads)
        assert out["soft"] == out["mesa"], tex
