"""glReadPixels / glReadnPixels against Mesa: formats, types, pack state, clipping, pack buffers, errors.

The fixed-seed fast slice of ``conformance/readpixels_sweep.py`` (every
(format, type) pair, legal or not, on a drawn scene and on random buffer
contents, under random pack states and clipped rectangles, into client
memory, pack buffers and glReadnPixels), plus PyOpenGL's own result
convention and the errors of framebuffers that lack a buffer.
"""
import ctypes

import numpy as np
import pytest

import pygl_soft
from pygl_soft.core import enums as E
from pygl_soft.core.surfaces import Surfaces
from pygl_soft.formats import client

from conformance import readpixels_sweep as S


def _ptr(arr):
    return ctypes.c_void_p(arr.ctypes.data)


def test_sweep_fast_slice(mesa):
    """Every (format, type) pair: the GL error and every byte equal Mesa's."""
    results = S.run(long=False)
    bad = [(S.describe(c), f.soft_error, f.mesa_error, f.equal, f.bytes) for c, ok, f in results if not ok]
    assert len(results) > 1000
    assert sum(1 for _, _, f in results if f.mesa_error == 0) > 400  # many legal reads
    assert not bad, bad[:10]


#: (format, type) pairs PyOpenGL can allocate a result for.
_OWNED = [
    (E.GL_RGBA, E.GL_UNSIGNED_BYTE), (E.GL_RGB, E.GL_FLOAT), (E.GL_LUMINANCE_ALPHA, E.GL_SHORT),
    (E.GL_BGRA, E.GL_UNSIGNED_INT_8_8_8_8_REV), (E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5), (E.GL_ALPHA, E.GL_HALF_FLOAT),
    (E.GL_LUMINANCE, E.GL_UNSIGNED_BYTE), (E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT),
    (E.GL_DEPTH_COMPONENT, E.GL_FLOAT), (E.GL_STENCIL_INDEX, E.GL_UNSIGNED_BYTE), (E.GL_STENCIL_INDEX, E.GL_SHORT),
    (E.GL_RED, E.GL_BYTE),
]


def _pack_state(g):
    from OpenGL.raw.GL.VERSION import GL_1_0

    out = []
    for pname in (E.GL_PACK_ALIGNMENT, E.GL_PACK_SWAP_BYTES, E.GL_PACK_LSB_FIRST, E.GL_PACK_ROW_LENGTH,
                  E.GL_PACK_SKIP_PIXELS, E.GL_PACK_SKIP_ROWS, E.GL_PACK_SKIP_IMAGES, E.GL_PACK_IMAGE_HEIGHT):
        if g is None:
            value = np.zeros(4, np.int32)
            GL_1_0.glGetIntegerv(pname, value)
            out.append(int(value[0]))
        else:
            out.append(int(np.asarray(g.glGetIntegerv(pname)).reshape(-1)[0]))
    return out


@pytest.mark.parametrize("pre", [{}, {"swap_bytes": True, "alignment": 8, "image_height": 3},
                                 {"row_length": 2, "lsb_first": True}])
def test_pyopengl_result_convention(mesa, pre):
    """Without an array: PyOpenGL's pack reset, its zeroed array, its result type and shape."""
    soft, gl = S.setup("noise")
    for fmt, typ in _OWNED:
        for x, y, w, h in [(1, 2, 5, 4), (-2, -1, 6, 4), (S.W - 2, 0, 4, 3), (S.W + 1, 0, 3, 2), (0, 0, 0, 2)]:
            for g in (soft, gl):
                for key, pname in S._PACK_ENUMS.items():
                    if key in pre:
                        g.glPixelStorei(pname, int(pre[key]))
                g.glPixelStorei(E.GL_PACK_IMAGE_HEIGHT, int(pre.get("image_height", 0)))
            ours = soft.glReadPixels(x, y, w, h, fmt, typ)
            theirs = gl.glReadPixels(x, y, w, h, fmt, typ)
            label = (hex(fmt), hex(typ), x, y, w, h)
            assert int(soft.glGetError()) == int(gl.glGetError()) == 0, label
            assert type(ours) is type(theirs), label
            if isinstance(theirs, np.ndarray):
                assert (ours.dtype, ours.shape) == (theirs.dtype, theirs.shape), label
                assert ours.tobytes() == theirs.tobytes(), label
            else:
                assert ours == theirs, label
            assert _pack_state(soft) == _pack_state(None), label
            S._set_pack(soft, {})
            S._set_pack(gl, {})


def test_pyopengl_result_would_overflow():
    """A pack state that writes past PyOpenGL's array is refused, before any state changes."""
    pygl_soft.create_context(8, 6)
    from pygl_soft import GL as g

    g.glPixelStorei(E.GL_PACK_ROW_LENGTH, 12)
    g.glPixelStorei(E.GL_PACK_SWAP_BYTES, 1)
    with pytest.raises(ValueError, match="pass an output array"):
        g.glReadPixels(0, 0, 4, 3, E.GL_RGBA, E.GL_FLOAT)
    with pytest.raises(ValueError, match="hangs Mesa"):
        g.glReadPixels(0, 0, 4, 3, E.GL_STENCIL_INDEX, E.GL_BITMAP, np.zeros(64, np.uint8))
    with pytest.raises(ValueError, match="array type"):
        g.glReadPixels(0, 0, 4, 3, E.GL_DEPTH_STENCIL, E.GL_UNSIGNED_INT_24_8)
    assert int(g.glGetIntegerv(E.GL_PACK_SWAP_BYTES)) == 1  # the ROW_LENGTH refusal came after the reset
    assert int(g.glGetError()) == 0


def test_pack_buffer(mesa):
    """Reads into a GL_PIXEL_PACK_BUFFER at an offset; PyOpenGL's own array as the offset fails."""
    soft, gl = S.setup("scene")
    init = np.arange(600, dtype=np.uint32).astype(np.uint8)
    got = []
    for g in (soft, gl):
        name = g.glGenBuffers(1)
        g.glBindBuffer(E.GL_PIXEL_PACK_BUFFER, name)
        g.glBufferData(E.GL_PIXEL_PACK_BUFFER, init.size, init, E.GL_STREAM_READ)
        g.glReadPixels(-1, 2, 6, 3, E.GL_BGRA, E.GL_UNSIGNED_SHORT, 16)
        g.glReadPixels(3, 3, 4, 4, E.GL_DEPTH_COMPONENT, E.GL_FLOAT, ctypes.c_void_p(400))
        errors = [int(g.glGetError())]
        owned = g.glReadPixels(0, 0, 2, 2, E.GL_RGBA, E.GL_UNSIGNED_BYTE)  # PyOpenGL passes its array's address
        errors.append(int(g.glGetError()))
        g.glReadPixels(0, 0, 4, 4, E.GL_RGBA, E.GL_FLOAT, 400)  # past the end
        errors.append(int(g.glGetError()))
        data = np.asarray(g.glGetBufferSubData(E.GL_PIXEL_PACK_BUFFER, 0, init.size)).view(np.uint8).copy()
        g.glBindBuffer(E.GL_PIXEL_PACK_BUFFER, 0)
        g.glDeleteBuffers(1, [name])
        got.append((errors, owned, data))
    (e0, o0, d0), (e1, o1, d1) = got
    assert e0 == e1 == [0, E.GL_INVALID_OPERATION, E.GL_INVALID_OPERATION]
    assert o0 == o1 == bytes(16)
    assert d0.tobytes() == d1.tobytes()
    assert d0.tobytes() != init.tobytes()


def _fbo(gl, attachments, read_buffer=None):
    fbo = gl.glGenFramebuffers(1)
    gl.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    rbs = []
    for attachment, internal in attachments:
        rb = gl.glGenRenderbuffers(1)
        gl.glBindRenderbuffer(E.GL_RENDERBUFFER, rb)
        gl.glRenderbufferStorage(E.GL_RENDERBUFFER, internal, 8, 6)
        gl.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, attachment, E.GL_RENDERBUFFER, rb)
        rbs.append(rb)
    if read_buffer is not None:
        gl.glDrawBuffer(read_buffer)
        gl.glReadBuffer(read_buffer)
    return fbo, rbs


_ERROR_PAIRS = [
    (E.GL_RGBA, E.GL_UNSIGNED_BYTE), (E.GL_RGBA, 0x1234), (E.GL_DEPTH_COMPONENT, E.GL_FLOAT),
    (E.GL_DEPTH_COMPONENT, 0x1234), (E.GL_STENCIL_INDEX, E.GL_UNSIGNED_BYTE),
    (E.GL_DEPTH_STENCIL, E.GL_UNSIGNED_INT_24_8),
    (0x1234, E.GL_UNSIGNED_BYTE), (E.GL_COLOR_INDEX, E.GL_UNSIGNED_BYTE), (E.GL_RGBA_INTEGER, E.GL_INT),
]


@pytest.mark.parametrize("layout", ["color", "depth", "color+none", "depthstencil"])
def test_missing_buffers(mesa_clean, layout):
    """Framebuffers without a colour, depth or stencil buffer, or reading GL_NONE: Mesa's errors."""
    from OpenGL.raw.GL.VERSION import GL_1_0

    gl = mesa_clean
    z = np.zeros((6, 8), np.uint32)
    attach = {"color": [(E.GL_COLOR_ATTACHMENT0, E.GL_RGBA8)], "color+none": [(E.GL_COLOR_ATTACHMENT0, E.GL_RGBA8)],
              "depth": [(E.GL_DEPTH_ATTACHMENT, E.GL_DEPTH_COMPONENT24)],
              "depthstencil": [(E.GL_DEPTH_STENCIL_ATTACHMENT, E.GL_DEPTH24_STENCIL8)]}[layout]
    none = layout in ("depth", "color+none", "depthstencil")
    before = int(np.asarray(gl.glGetIntegerv(E.GL_FRAMEBUFFER_BINDING)).reshape(-1)[0])
    fbo, rbs = _fbo(gl, attach, E.GL_NONE if none else None)
    ctx = pygl_soft.create_context(8, 6)
    from pygl_soft import GL as soft

    src = Surfaces(8, 6, color=np.zeros((6, 8, 4), np.uint8) if "color" in layout else None,
                   depth=z.copy() if "depth" in layout else None,
                   stencil=np.zeros((6, 8), np.uint8) if layout == "depthstencil" else None)
    if none:
        src.read_buffer = E.GL_NONE
    ctx.read_surfaces = src
    try:
        assert gl.glCheckFramebufferStatus(E.GL_FRAMEBUFFER) == E.GL_FRAMEBUFFER_COMPLETE
        for fmt, typ in _ERROR_PAIRS:
            buf = np.zeros(1024, np.uint8)
            GL_1_0.glReadPixels(0, 0, 2, 2, fmt, typ, _ptr(buf))
            theirs = int(gl.glGetError())
            soft.glReadPixels(0, 0, 2, 2, fmt, typ, np.zeros(1024, np.uint8))
            assert int(soft.glGetError()) == theirs, (layout, hex(fmt), hex(typ))
    finally:
        gl.glBindFramebuffer(E.GL_FRAMEBUFFER, before)
        gl.glDeleteFramebuffers(1, [fbo])
        gl.glDeleteRenderbuffers(len(rbs), rbs)


def test_incomplete_read_framebuffer(mesa_clean):
    """An incomplete read framebuffer: GL_INVALID_FRAMEBUFFER_OPERATION, after the size check."""
    from OpenGL.raw.GL.VERSION import GL_1_0

    gl = mesa_clean
    before = int(np.asarray(gl.glGetIntegerv(E.GL_FRAMEBUFFER_BINDING)).reshape(-1)[0])
    fbo = gl.glGenFramebuffers(1)
    gl.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    ctx = pygl_soft.create_context(8, 6)
    from pygl_soft import GL as soft

    src = Surfaces(8, 6)
    src.status = E.GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT
    ctx.read_surfaces = src
    try:
        buf = np.zeros(64, np.uint8)
        for w in (2, -2):
            GL_1_0.glReadPixels(0, 0, w, 2, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _ptr(buf))
            soft.glReadPixels(0, 0, w, 2, E.GL_RGBA, E.GL_UNSIGNED_BYTE, buf)
            assert int(soft.glGetError()) == int(gl.glGetError()) == (
                E.GL_INVALID_FRAMEBUFFER_OPERATION if w > 0 else E.GL_INVALID_VALUE)
    finally:
        gl.glBindFramebuffer(E.GL_FRAMEBUFFER, before)
        gl.glDeleteFramebuffers(1, [fbo])


def test_readn_null_and_zero_size(mesa):
    """glReadnPixels: a null pointer writes nothing; bufSize 0 with pixels to write is an error."""
    soft, gl = S.setup("noise")
    from OpenGL.raw.GL.VERSION import GL_4_5

    for bufsize, x in [(1 << 20, 0), (0, 0), (0, S.W + 2), (-1, 0)]:
        GL_4_5.glReadnPixels(x, 0, 2, 2, E.GL_RGBA, E.GL_UNSIGNED_BYTE, bufsize, None)
        soft.glReadnPixels(x, 0, 2, 2, E.GL_RGBA, E.GL_UNSIGNED_BYTE, bufsize, None)
        assert int(soft.glGetError()) == int(gl.glGetError()), (bufsize, x)


_COLOR_PAIRS = [(f, t) for f in S.FORMATS for t in S.TYPES
                if f in S._COLOR_FORMATS and not client.is_integer_format(f)
                and client.check_format_type(f, t) is None]


#: colour attachment -> (base format, glGetTexImage format giving its stored channels, stored -> RGBA8 loads)
_ATTACHMENTS = {
    E.GL_RGBA8: (E.GL_RGBA, E.GL_RGBA, "R G B A"), E.GL_RGB8: (E.GL_RGB, E.GL_RGB, "R G B"),
    E.GL_RG8: (E.GL_RG, E.GL_RG, "R G"), E.GL_R8: (E.GL_RED, E.GL_RED, "R"),
    E.GL_ALPHA8: (E.GL_ALPHA, E.GL_ALPHA, "A"), E.GL_LUMINANCE8: (E.GL_LUMINANCE, E.GL_LUMINANCE, "RGB"),
    E.GL_LUMINANCE8_ALPHA8: (E.GL_LUMINANCE_ALPHA, E.GL_LUMINANCE_ALPHA, "RGB A"),
    E.GL_INTENSITY8: (E.GL_INTENSITY, E.GL_RED, "RGB"),
}


@pytest.mark.parametrize("internal", list(_ATTACHMENTS))
def test_colour_buffer_formats(mesa_clean, internal):
    """8-bit colour attachments of every base (the FBO surfaces' ``color_base_format``): missing channels
    read as 0 / 1, luminance and intensity as (L, 0, 0, 1), and GL_LUMINANCE sums R + G + B only for
    RG, RGB and RGBA buffers (L = R from a GL_R8 buffer)."""
    from OpenGL.raw.GL.VERSION import GL_1_0, GL_1_4

    gl = mesa_clean
    base, get_format, loads = _ATTACHMENTS[internal]
    w, h = 16, 16
    before = int(np.asarray(gl.glGetIntegerv(E.GL_FRAMEBUFFER_BINDING)).reshape(-1)[0])
    tex = gl.glGenTextures(1)
    gl.glBindTexture(E.GL_TEXTURE_2D, tex)
    gl.glTexImage2D(E.GL_TEXTURE_2D, 0, internal, w, h, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, None)
    fbo = gl.glGenFramebuffers(1)
    gl.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    gl.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, tex, 0)
    i = np.arange(w * h)
    colour = np.stack([i, 255 - i, (i * 7 + 3) % 256, (i * 13 + 5) % 256], axis=1).astype(np.uint8)
    try:
        assert gl.glCheckFramebufferStatus(E.GL_FRAMEBUFFER) == E.GL_FRAMEBUFFER_COMPLETE
        gl.glViewport(0, 0, w, h)
        GL_1_4.glWindowPos2i(0, 0)
        gl.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 1)
        GL_1_0.glDrawPixels(w, h, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _ptr(colour))
        gl.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 4)
        channels = loads.split()
        stored = np.zeros(w * h * len(channels), np.uint8)
        gl.glPixelStorei(E.GL_PACK_ALIGNMENT, 1)
        GL_1_0.glGetTexImage(E.GL_TEXTURE_2D, 0, get_format, E.GL_UNSIGNED_BYTE, _ptr(stored))
        gl.glPixelStorei(E.GL_PACK_ALIGNMENT, 4)
        stored = stored.reshape(w * h, len(channels))
        work = np.zeros((w * h, 4), np.uint8)
        work[:, 3] = 255
        for k, comps in enumerate(channels):  # as core/fbo_objects.py loads a stored channel
            for comp in comps:
                work[:, "RGBA".index(comp)] = stored[:, k]
        ctx = pygl_soft.create_context(w, h)
        from pygl_soft import GL as soft

        src = Surfaces(w, h, color=work.reshape(h, w, 4))
        src.color_base_format = base
        ctx.read_surfaces = src
        for fmt, typ in _COLOR_PAIRS:
            size = w * h * 16 + 64
            theirs = np.full(size, 0xAB, np.uint8)
            ours = np.full(size, 0xAB, np.uint8)
            GL_1_0.glReadPixels(0, 0, w, h, fmt, typ, _ptr(theirs))
            soft.glReadPixels(0, 0, w, h, fmt, typ, ours)
            assert int(soft.glGetError()) == int(gl.glGetError()) == 0, (hex(fmt), hex(typ))
            assert ours.tobytes() == theirs.tobytes(), (hex(fmt), hex(typ))
    finally:
        gl.glBindFramebuffer(E.GL_FRAMEBUFFER, before)
        gl.glDeleteFramebuffers(1, [fbo])
        gl.glDeleteTextures([tex])


def test_pixel_transfer_defaults_only(mesa_clean):
    """glPixelTransfer: a bad pname GL_INVALID_ENUM (as Mesa); maps and index shift/offset not modelled;
    scale/bias stored (core/pixeltransfer.py) but a read under them not modelled."""
    gl = mesa_clean
    pygl_soft.create_context(8, 6)
    from pygl_soft import GL as soft

    calls = [("glPixelTransferf", E.GL_RED_SCALE, 1.0), ("glPixelTransferi", E.GL_MAP_COLOR, 0),
             ("glPixelTransferf", E.GL_DEPTH_BIAS, 0.0), ("glPixelTransferf", E.GL_INDEX_SHIFT, 0.4),
             ("glPixelTransferi", 0x1234, 0), ("glPixelTransferf", E.GL_PACK_ALIGNMENT, 1.0)]
    for name, pname, value in calls:
        getattr(soft, name)(pname, value)
        getattr(gl, name)(pname, value)
        assert int(soft.glGetError()) == int(gl.glGetError()), (name, hex(pname))
    for name, pname, value in [("glPixelTransferi", E.GL_MAP_STENCIL, 1), ("glPixelTransferi", E.GL_INDEX_OFFSET, -1)]:
        with pytest.raises(NotImplementedError):
            getattr(soft, name)(pname, value)
    soft.glPixelTransferf(E.GL_RED_SCALE, 2.0)
    # modelled now (tests/test_pixel_transfer.py): a scale/bias read is the float path
    assert soft.glReadPixels(0, 0, 1, 1, E.GL_RGBA, E.GL_FLOAT).shape == (1, 1, 4)
    soft.glPixelTransferf(E.GL_RED_SCALE, 1.0)
    with pytest.raises(NotImplementedError):
        soft.glPixelMapfv(E.GL_PIXEL_MAP_I_TO_R, 1, np.zeros(1, np.float32))
    assert int(soft.glGetError()) == 0


def test_get_tex_image_refuses_pack_buffer():
    """glGetTexImage does not write pack buffers yet: NotImplementedError while one is bound."""
    pygl_soft.create_context(8, 6)
    from pygl_soft import GL as g

    name = g.glGenBuffers(1)
    g.glBindBuffer(E.GL_PIXEL_PACK_BUFFER, name)
    assert int(g.glGetIntegerv(E.GL_PIXEL_PACK_BUFFER_BINDING)) == int(name)
    with pytest.raises(NotImplementedError):
        g.glGetTexImage(E.GL_TEXTURE_2D, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, 0)
    g.glBindBuffer(E.GL_PIXEL_PACK_BUFFER, 0)
    with pytest.raises(NotImplementedError):
        g.glBindBuffer(E.GL_PIXEL_UNPACK_BUFFER, name)
    assert int(g.glGetError()) == 0
