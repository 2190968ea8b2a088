"""Internal formats: validity, storage choice, level parameters, against Mesa."""
import ctypes

import numpy as np
import pytest

from pygl_soft.core import enums as E
from pygl_soft.formats import client as C
from pygl_soft.formats import internal as I

_INVALID_INTERNAL = [0, 5, 0x1234, E.GL_RED_INTEGER, E.GL_RGBA_INTEGER, E.GL_BGRA, E.GL_BGR,
                     E.GL_COLOR_INDEX, E.GL_RGBA32UI + 100]
_ERR_TYPES = [E.GL_UNSIGNED_BYTE, E.GL_FLOAT, E.GL_INT, E.GL_UNSIGNED_SHORT_5_6_5,
              E.GL_UNSIGNED_INT_24_8, E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV, E.GL_BITMAP,
              E.GL_UNSIGNED_INT_5_9_9_9_REV, E.GL_HALF_FLOAT]


def _raw(name):
    """A raw PyOpenGL entry point, imported once the ``mesa`` fixture turned
    error checking off (a raw function binds the flag when first imported)."""
    import OpenGL.raw.GL.VERSION.GL_1_0 as v10
    import OpenGL.raw.GL.VERSION.GL_1_2 as v12
    return getattr(v10, name, None) or getattr(v12, name)


def predict_teximage_error(target, internal, format, type):
    """glTexImage's format checks in Mesa's order (teximage.c texture_error_check)."""
    err = C.check_format_type(format, type)
    if err:
        return err[0]
    if I.base_format(internal) is None:
        return E.GL_INVALID_VALUE
    if not I.formats_agree(internal, format):
        return E.GL_INVALID_OPERATION
    if not I.legal_for_target(target, internal):
        return E.GL_INVALID_OPERATION
    if I.integer_mismatch(internal, format):
        return E.GL_INVALID_OPERATION
    return E.GL_NO_ERROR


def _hangs_mesa(internal, format, type):
    # Mesa 22.3 reaches unreachable() (and hangs) uploading GL_STENCIL_INDEX
    # with GL_BITMAP into a stencil texture.
    return (format == E.GL_STENCIL_INDEX and type == E.GL_BITMAP
            and I.base_format(internal) == E.GL_STENCIL_INDEX)


def test_teximage_errors_match_mesa(mesa_clean):
    gl = mesa_clean
    tex_image_2d = _raw("glTexImage2D")
    buf = ctypes.create_string_buffer(64)
    formats = list(C.FORMATS) + [E.GL_INTENSITY, E.GL_R8]
    internals = list(I.INTERNAL_FORMATS) + _INVALID_INTERNAL
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    bad, tried = [], 0
    for internal in internals:
        for format in formats:
            for type in _ERR_TYPES:
                if _hangs_mesa(internal, format, type):
                    continue
                tex_image_2d(gl.GL_TEXTURE_2D, 0, internal, 1, 1, 0, format, type, buf)
                got = gl.glGetError()
                want = predict_teximage_error(E.GL_TEXTURE_2D, internal, format, type)
                tried += 1
                if got != want:
                    bad.append((hex(internal), hex(format), hex(type), hex(got), hex(want)))
    gl.glDeleteTextures([tex])
    assert tried > 40000
    assert not bad, f"{len(bad)}/{tried} differ: {bad[:20]}"


_TARGETS = [  # (target, dims)
    (E.GL_TEXTURE_1D, 1), (E.GL_TEXTURE_2D, 2), (E.GL_TEXTURE_RECTANGLE, 2),
    (E.GL_TEXTURE_CUBE_MAP_POSITIVE_X, 2), (E.GL_TEXTURE_1D_ARRAY, 2), (E.GL_TEXTURE_3D, 3),
    (E.GL_TEXTURE_2D_ARRAY, 3), (E.GL_TEXTURE_CUBE_MAP_ARRAY, 3),
]
_BIND = {E.GL_TEXTURE_CUBE_MAP_POSITIVE_X: E.GL_TEXTURE_CUBE_MAP}


@pytest.mark.parametrize("internal", [E.GL_DEPTH_COMPONENT24, E.GL_DEPTH24_STENCIL8,
                                      E.GL_STENCIL_INDEX8, E.GL_DEPTH_COMPONENT32F, E.GL_RGBA8])
def test_legal_for_target_matches_mesa(mesa_clean, internal):
    gl = mesa_clean
    fns = {1: _raw("glTexImage1D"), 2: _raw("glTexImage2D"), 3: _raw("glTexImage3D")}
    base = I.base_format(internal)
    format = {E.GL_DEPTH_COMPONENT: E.GL_DEPTH_COMPONENT, E.GL_DEPTH_STENCIL: E.GL_DEPTH_STENCIL,
              E.GL_STENCIL_INDEX: E.GL_STENCIL_INDEX}.get(base, E.GL_RGBA)
    type = E.GL_UNSIGNED_INT_24_8 if base == E.GL_DEPTH_STENCIL else E.GL_UNSIGNED_BYTE
    buf = ctypes.create_string_buffer(6 * 64)
    for target, dims in _TARGETS:
        tex = gl.glGenTextures(1)
        gl.glBindTexture(_BIND.get(target, target), tex)
        if dims == 1:
            fns[1](target, 0, internal, 1, 0, format, type, buf)
        elif dims == 2:
            fns[2](target, 0, internal, 1, 1, 0, format, type, buf)
        else:
            fns[3](target, 0, internal, 1, 1, 6, 0, format, type, buf)
        got = gl.glGetError()
        gl.glDeleteTextures([tex])
        want = E.GL_NO_ERROR if I.legal_for_target(target, internal) else E.GL_INVALID_OPERATION
        assert got == want, (hex(internal), hex(target), hex(got))


def _upload_pairs(internal):
    for f in C.FORMATS:
        for t in C.TYPES:
            if t == E.GL_BITMAP or C.check_format_type(f, t) is not None:
                continue
            if I.formats_agree(internal, f) and not I.integer_mismatch(internal, f):
                yield f, t


def test_level_parameters_match_mesa(mesa_clean):
    """Every internal format (every legal upload pair for the unsized ones,
    whose storage depends on it), every format-dependent pname."""
    gl = mesa_clean
    tex_image_2d = _raw("glTexImage2D")
    get_level = _raw("glGetTexLevelParameteriv")
    buf = ctypes.create_string_buffer(64)
    out = ctypes.c_int()
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    bad, queries, images = [], 0, 0
    for internal in I.INTERNAL_FORMATS:
        ups = list(_upload_pairs(internal))
        if internal not in I._UNSIZED:
            ups = ups[:1]
        for f, t in ups:
            tex_image_2d(gl.GL_TEXTURE_2D, 0, internal, 1, 1, 0, f, t, buf)
            assert gl.glGetError() == 0, (hex(internal), hex(f), hex(t))
            fmt = I.lookup(internal, f, t)
            images += 1
            for pname in I.LEVEL_PNAMES:
                get_level(gl.GL_TEXTURE_2D, 0, pname, ctypes.byref(out))
                assert gl.glGetError() == 0
                queries += 1
                ours = I.level_parameter(fmt, pname)
                if out.value != ours:
                    bad.append((hex(internal), fmt.pipe, hex(f), hex(t), hex(pname), out.value, ours))
    gl.glDeleteTextures([tex])
    assert images > 500 and queries > 10000
    assert not bad, f"{len(bad)}/{queries} differ: {bad[:20]}"


@pytest.mark.parametrize("internal,format,type,pipe", [
    (E.GL_RGB8, E.GL_RGB, E.GL_UNSIGNED_BYTE, "R8G8B8X8_UNORM"),
    (E.GL_RGBA, E.GL_RGBA, E.GL_UNSIGNED_SHORT, "R16G16B16A16_UNORM"),
    (E.GL_RGBA, E.GL_BGRA, E.GL_UNSIGNED_BYTE, "B8G8R8A8_UNORM"),
    (E.GL_RGB, E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5, "B5G6R5_UNORM"),
    (E.GL_RGB, E.GL_RGB, E.GL_UNSIGNED_SHORT, "R8G8B8X8_UNORM"),
    (E.GL_RGBA, E.GL_RGBA, E.GL_UNSIGNED_SHORT_4_4_4_4, "A4B4G4R4_UNORM"),
    (E.GL_LUMINANCE, E.GL_LUMINANCE, E.GL_UNSIGNED_SHORT, "L16_UNORM"),
    (E.GL_LUMINANCE, E.GL_LUMINANCE, E.GL_FLOAT, "L8_UNORM"),
    (E.GL_DEPTH_COMPONENT, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT, "Z32_UNORM"),
    (E.GL_DEPTH_COMPONENT, E.GL_DEPTH_COMPONENT, E.GL_FLOAT, "Z24X8_UNORM"),
    (E.GL_RGB16F, E.GL_RGB, E.GL_FLOAT, "R16G16B16X16_FLOAT"),
    (E.GL_RGB8I, E.GL_RGB_INTEGER, E.GL_INT, "R8G8B8X8_SINT"),
    (E.GL_INTENSITY16, E.GL_RED, E.GL_UNSIGNED_SHORT, "I16_UNORM"),
])
def test_lookup_storage(internal, format, type, pipe):
    fmt = I.lookup(internal, format, type)
    assert fmt.pipe == pipe
    assert fmt.channels == len(fmt.channel_names)


def test_lookup_details():
    assert I.lookup(0x1234) is None
    assert I.lookup(E.GL_COMPRESSED_RGBA) is None  # compressed: not modelled
    f = I.lookup(E.GL_LUMINANCE8_ALPHA8)
    assert (f.base_format, f.channel_names, f.dtype, f.kind) == (E.GL_LUMINANCE_ALPHA, ("L", "A"),
                                                                 np.uint8, "unorm")
    f = I.lookup(E.GL_SRGB8_ALPHA8)
    assert f.is_srgb and not f.is_integer and f.channels == 4
    f = I.lookup(E.GL_DEPTH32F_STENCIL8)
    assert f.is_depth and f.is_stencil and f.channel_names == ("D", "S")
    f = I.lookup(E.GL_RGBA16UI)
    assert f.is_integer and f.dtype == np.uint16
    f = I.lookup(E.GL_RGB9_E5)
    assert f.kind == "shared_exp" and f.channel_names == ("RGB",) and f.dtype == np.uint32
    f = I.lookup(E.GL_RGBA16F)
    assert f.kind == "half" and f.dtype == np.float16
    assert I.integer_mismatch(E.GL_RGBA8UI, E.GL_RGBA)
    assert not I.integer_mismatch(E.GL_RGBA8UI, E.GL_BGRA_INTEGER)
    assert not I.formats_agree(E.GL_DEPTH24_STENCIL8, E.GL_STENCIL_INDEX)
    assert I.formats_agree(E.GL_RGBA8, E.GL_COLOR_INDEX)
    assert not I.legal_for_target(E.GL_TEXTURE_3D, E.GL_DEPTH_COMPONENT16)
