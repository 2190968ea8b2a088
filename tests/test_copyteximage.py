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
