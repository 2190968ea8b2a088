"""Image specification, read-back and level queries against Mesa."""
import numpy as np
import pytest

from pygl_soft.core import enums as E


def run(gl, steps, mesa=False):
    """Run steps on ``gl``; return (result, error) per step, results made comparable."""
    from pygl_soft.reference.calls import call

    out = []
    for name, *args in steps:
        result = call(gl, name, tuple(args)) if mesa else getattr(gl, name)(*args)
        err = int(gl.glGetError())
        if isinstance(result, bytes):
            pass
        elif result is not None:
            result = np.asarray(result).tolist()
        out.append((name, result, hex(err)))
    return out


def compare(soft, steps):
    from pygl_soft.reference import fresh_mesa
    import pygl_soft

    pygl_soft.create_context(64, 64)
    ours = run(soft, steps)
    theirs = run(fresh_mesa(), steps, mesa=True)
    for a, b, step in zip(ours, theirs, steps):
        assert a == b, f"{step[0]}{tuple(x if not isinstance(x, bytes) else len(x) for x in step[1:])}"


LEVEL_PNAMES = [E.GL_TEXTURE_WIDTH, E.GL_TEXTURE_HEIGHT, E.GL_TEXTURE_DEPTH, E.GL_TEXTURE_BORDER,
                E.GL_TEXTURE_INTERNAL_FORMAT, E.GL_TEXTURE_RED_SIZE, E.GL_TEXTURE_ALPHA_SIZE]


def level_queries(target, level=0):
    return [("glGetTexLevelParameteriv", target, level, p) for p in LEVEL_PNAMES]


def test_border_is_stripped(soft):
    data = bytes(range(144))
    steps = [("glBindTexture", E.GL_TEXTURE_2D, 1),
             ("glTexImage2D", E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 6, 6, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE, data),
             *level_queries(E.GL_TEXTURE_2D),
             ("glGetTexImage", E.GL_TEXTURE_2D, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
             ("glTexImage2D", E.GL_PROXY_TEXTURE_2D, 0, E.GL_RGBA8, 6, 6, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE, None),
             *level_queries(E.GL_PROXY_TEXTURE_2D)]
    compare(soft, steps)


BAD_TEXIMAGE = [
    # (target, level, internalformat, w, h, border, format, type)
    (0x1234, 0, E.GL_RGBA8, 4, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
    (E.GL_TEXTURE_CUBE_MAP, 0, E.GL_RGBA8, 4, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
    (E.GL_TEXTURE_3D, 0, E.GL_RGBA8, 4, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
    (E.GL_TEXTURE_2D, -1, E.GL_RGBA8, 4, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
    (E.GL_TEXTURE_2D, 15, E.GL_RGBA8, 4, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
    (E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 4, 4, 2, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
    (E.GL_TEXTURE_RECTANGLE, 0, E.GL_RGBA8, 4, 4, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
    (E.GL_TEXTURE_RECTANGLE, 1, E.GL_RGBA8, 4, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
    (E.GL_TEXTURE_2D, 0, E.GL_RGBA8, -1, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
    (E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 4, 4, 0, 0x1234, E.GL_UNSIGNED_BYTE),
    (E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 4, 4, 0, E.GL_RGBA, 0x1234),
    (E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 4, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_SHORT_5_6_5),
    (E.GL_TEXTURE_2D, 0, 0x1234, 4, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
    (E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 4, 4, 0, E.GL_DEPTH_COMPONENT, E.GL_FLOAT),
    (E.GL_TEXTURE_2D, 0, E.GL_DEPTH_COMPONENT24, 4, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
    (E.GL_TEXTURE_3D, 0, E.GL_DEPTH_COMPONENT24, 4, 4, 0, E.GL_DEPTH_COMPONENT, E.GL_FLOAT),
    (E.GL_TEXTURE_2D, 0, E.GL_RGBA8UI, 4, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
    (E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 4, 4, 0, E.GL_RGBA_INTEGER, E.GL_UNSIGNED_BYTE),
    (E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 16385, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
    (E.GL_TEXTURE_2D, 3, E.GL_RGBA8, 4096, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
    (E.GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, E.GL_RGBA8, 4, 8, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
    (E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 1, 4, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
]


@pytest.mark.parametrize("args", BAD_TEXIMAGE, ids=lambda a: "-".join(hex(v) for v in a))
def test_teximage2d_errors_and_no_change(soft, args):
    good = ("glTexImage2D", E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 2, 2, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, bytes(range(16)))
    steps = [("glBindTexture", E.GL_TEXTURE_2D, 1), good, ("glTexImage2D", *args, bytes(4 * 4 * 16)),
             *level_queries(E.GL_TEXTURE_2D), ("glGetTexImage", E.GL_TEXTURE_2D, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE)]
    compare(soft, steps)


def test_subimage_rules(soft):
    data = bytes(range(64))
    steps = [("glBindTexture", E.GL_TEXTURE_2D, 1),
             ("glTexSubImage2D", E.GL_TEXTURE_2D, 0, 0, 0, 1, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE, data),
             ("glTexImage2D", E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 4, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, bytes(64)),
             ("glTexSubImage2D", E.GL_TEXTURE_2D, 0, 1, 1, 2, 2, E.GL_RGBA, E.GL_UNSIGNED_BYTE, data),
             ("glTexSubImage2D", E.GL_TEXTURE_2D, 0, 3, 3, 2, 2, E.GL_RGBA, E.GL_UNSIGNED_BYTE, data),
             ("glTexSubImage2D", E.GL_TEXTURE_2D, 0, -1, 0, 1, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE, data),
             ("glTexSubImage2D", E.GL_TEXTURE_2D, 0, 0, 0, -1, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE, data),
             ("glTexSubImage2D", E.GL_TEXTURE_2D, 1, 0, 0, 1, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE, data),
             ("glTexSubImage2D", E.GL_TEXTURE_2D, 0, 0, 0, 1, 1, E.GL_RGBA_INTEGER, E.GL_UNSIGNED_BYTE, data),
             ("glTexSubImage2D", E.GL_PROXY_TEXTURE_2D, 0, 0, 0, 1, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE, data),
             ("glGetTexImage", E.GL_TEXTURE_2D, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE)]
    compare(soft, steps)


def test_storage_rules(soft):
    steps = [("glTexStorage2D", E.GL_TEXTURE_2D, 1, E.GL_RGBA8, 4, 4),  # object 0
             ("glBindTexture", E.GL_TEXTURE_2D, 1),
             ("glTexStorage2D", E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 4, 4),
             ("glTexStorage2D", E.GL_TEXTURE_2D, 4, E.GL_RGBA8, 4, 4),
             ("glTexStorage2D", E.GL_TEXTURE_2D, 1, E.GL_RGBA, 4, 4),
             ("glTexStorage2D", E.GL_TEXTURE_2D, 1, E.GL_RGBA8, 0, 4),
             ("glTexStorage2D", E.GL_TEXTURE_2D, 3, E.GL_RGBA8, 8, 4),
             *level_queries(E.GL_TEXTURE_2D, 2), *level_queries(E.GL_TEXTURE_2D, 3),
             ("glGetTexParameteriv", E.GL_TEXTURE_2D, E.GL_TEXTURE_IMMUTABLE_FORMAT),
             ("glGetTexParameteriv", E.GL_TEXTURE_2D, E.GL_TEXTURE_IMMUTABLE_LEVELS),
             ("glTexStorage2D", E.GL_TEXTURE_2D, 1, E.GL_RGBA8, 4, 4),
             ("glTexImage2D", E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 8, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, bytes(128)),
             ("glTexSubImage2D", E.GL_TEXTURE_2D, 1, 0, 0, 4, 2, E.GL_RGBA, E.GL_UNSIGNED_BYTE, bytes(range(32))),
             ("glGetTexImage", E.GL_TEXTURE_2D, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
             ("glBindTexture", E.GL_TEXTURE_CUBE_MAP, 2),
             ("glTexStorage2D", E.GL_TEXTURE_CUBE_MAP, 2, E.GL_RGBA8, 4, 2),
             ("glTexStorage2D", E.GL_TEXTURE_CUBE_MAP, 2, E.GL_RGBA8, 4, 4),
             *level_queries(E.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 1)]
    compare(soft, steps)


def test_cube_and_array_targets(soft):
    face = bytes(range(64))
    steps = [("glBindTexture", E.GL_TEXTURE_CUBE_MAP, 1)]
    for f in range(6):
        steps.append(("glTexImage2D", E.GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, E.GL_RGBA8, 4, 4, 0, E.GL_RGBA,
                      E.GL_UNSIGNED_BYTE, face))
    steps += [*level_queries(E.GL_TEXTURE_CUBE_MAP_POSITIVE_Y),
              ("glGetTexImage", E.GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
              ("glGetTexLevelParameteriv", E.GL_TEXTURE_CUBE_MAP, 0, E.GL_TEXTURE_WIDTH),
              ("glBindTexture", E.GL_TEXTURE_1D_ARRAY, 2),
              ("glTexImage2D", E.GL_TEXTURE_1D_ARRAY, 0, E.GL_RGBA8, 4, 3, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, face),
              *level_queries(E.GL_TEXTURE_1D_ARRAY),
              ("glGetTexImage", E.GL_TEXTURE_1D_ARRAY, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
              ("glBindTexture", E.GL_TEXTURE_2D_ARRAY, 3),
              ("glTexImage3D", E.GL_TEXTURE_2D_ARRAY, 0, E.GL_RGBA8, 2, 2, 3, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, face),
              *level_queries(E.GL_TEXTURE_2D_ARRAY),
              ("glGetTexImage", E.GL_TEXTURE_2D_ARRAY, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
              ("glBindTexture", E.GL_TEXTURE_3D, 4),
              ("glTexImage3D", E.GL_TEXTURE_3D, 1, E.GL_RGBA8, 2, 2, 2, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, face),
              *level_queries(E.GL_TEXTURE_3D, 1)]
    compare(soft, steps)


def test_generate_mipmap_rules(soft):
    steps = [("glGenerateMipmap", E.GL_TEXTURE_RECTANGLE), ("glGenerateMipmap", 0x1234),
             ("glBindTexture", E.GL_TEXTURE_2D, 1), ("glGenerateMipmap", E.GL_TEXTURE_2D),
             ("glTexImage2D", E.GL_TEXTURE_2D, 0, E.GL_RGBA8UI, 4, 4, 0, E.GL_RGBA_INTEGER, E.GL_UNSIGNED_BYTE,
              bytes(64)),
             ("glGenerateMipmap", E.GL_TEXTURE_2D),
             ("glTexImage2D", E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 4, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE,
              bytes(range(64))),
             ("glGenerateMipmap", E.GL_TEXTURE_2D), *level_queries(E.GL_TEXTURE_2D, 2),
             ("glGetTexImage", E.GL_TEXTURE_2D, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
             ("glBindTexture", E.GL_TEXTURE_CUBE_MAP, 2), ("glGenerateMipmap", E.GL_TEXTURE_CUBE_MAP)]
    compare(soft, steps)


def test_short_buffer_is_a_value_error(soft):
    import pygl_soft

    pygl_soft.create_context(8, 8)
    soft.glBindTexture(E.GL_TEXTURE_2D, 1)
    with pytest.raises(ValueError, match=r"64 bytes needed.*63 given"):
        soft.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 4, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, bytes(63))
    assert int(soft.glGetTexLevelParameteriv(E.GL_TEXTURE_2D, 0, E.GL_TEXTURE_WIDTH)) == 0
    assert int(soft.glGetError()) == 0


def test_explain_texture(soft):
    import pygl_soft

    pygl_soft.create_context(8, 8)
    soft.glBindTexture(E.GL_TEXTURE_2D, 1)
    soft.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 4, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, bytes(64))
    text = pygl_soft.explain_texture(E.GL_TEXTURE_2D)
    assert "incomplete" in text and "level 1" in text and "GL_NEAREST_MIPMAP_LINEAR" in text
    soft.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_LINEAR)
    text = pygl_soft.explain_texture(1)
    assert "is complete" in text and "4x4 GL_RGBA8" in text


_GENERIC_COMPRESSED = [E.GL_COMPRESSED_RGB, E.GL_COMPRESSED_RGBA, E.GL_COMPRESSED_ALPHA, E.GL_COMPRESSED_LUMINANCE,
                       E.GL_COMPRESSED_LUMINANCE_ALPHA, E.GL_COMPRESSED_INTENSITY, E.GL_COMPRESSED_SRGB,
                       E.GL_COMPRESSED_SRGB_ALPHA, E.GL_COMPRESSED_SLUMINANCE, E.GL_COMPRESSED_SLUMINANCE_ALPHA]
_SPECIFIC_COMPRESSED = [E.GL_COMPRESSED_RED, E.GL_COMPRESSED_RG, E.GL_COMPRESSED_RGB_S3TC_DXT1_EXT,
                        E.GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, E.GL_COMPRESSED_RED_RGTC1, E.GL_COMPRESSED_RG_RGTC2,
                        E.GL_COMPRESSED_RGBA_BPTC_UNORM, E.GL_COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT]
_ETC2 = [E.GL_COMPRESSED_RGB8_ETC2, E.GL_COMPRESSED_RGBA8_ETC2_EAC, E.GL_COMPRESSED_R11_EAC]


def test_compressed_internal_formats(soft, mesa_clean):
    """Compressed internal formats: what Mesa answers, and pygl_soft's NotImplementedError (nothing changed).

    Measured: glTexImage2D and glCopyTexImage2D take the generic, S3TC, RGTC and
    BPTC formats with no error and refuse ETC2 / EAC with GL_INVALID_OPERATION;
    glTexStorage2D takes all but the generic ALPHA ... SLUMINANCE_ALPHA ones
    (GL_INVALID_ENUM, which pygl_soft gives too; COMPRESSED_RED and RG are taken).
    """
    from pygl_soft.reference import fresh_mesa
    from pygl_soft.reference.calls import call
    import pygl_soft

    gl = fresh_mesa(16, 16)
    pygl_soft.create_context(16, 16)
    data = bytes(range(256))
    for internal in _GENERIC_COMPRESSED + _SPECIFIC_COMPRESSED + _ETC2:
        calls = [("glTexImage2D", E.GL_TEXTURE_2D, 0, internal, 8, 8, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, data),
                 ("glCopyTexImage2D", E.GL_TEXTURE_2D, 0, internal, 0, 0, 8, 8, 0),
                 ("glTexStorage2D", E.GL_TEXTURE_2D, 1, internal, 8, 8)]
        for k, (name, *args) in enumerate(calls):
            call(gl, "glBindTexture", (E.GL_TEXTURE_2D, 30 + k))
            call(gl, name, tuple(args))
            err = int(gl.glGetError())
            gl.glDeleteTextures([30 + k])
            storage_enum = name == "glTexStorage2D" and internal in _GENERIC_COMPRESSED
            expect = E.GL_INVALID_ENUM if storage_enum else (
                E.GL_INVALID_OPERATION if internal in _ETC2 and name != "glTexStorage2D" else 0)
            assert err == expect, (hex(internal), name)
            soft.glBindTexture(E.GL_TEXTURE_2D, 30 + k)
            if storage_enum:
                getattr(soft, name)(*args)
                assert int(soft.glGetError()) == E.GL_INVALID_ENUM
                continue
            with pytest.raises(NotImplementedError, match=f"0x{internal:04X}"):
                getattr(soft, name)(*args)
            assert int(soft.glGetError()) == 0
            assert int(soft.glGetTexLevelParameteriv(E.GL_TEXTURE_2D, 0, E.GL_TEXTURE_WIDTH)) == 0


_SWAP_CASES = [  # internal format, format, type, client dtype, read type, read dtype, channels read
    ("Z16-US", E.GL_DEPTH_COMPONENT16, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_SHORT, np.uint16,
     E.GL_UNSIGNED_SHORT, np.uint16),
    ("Z24-UI", E.GL_DEPTH_COMPONENT24, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT, np.uint32, E.GL_UNSIGNED_INT, np.uint32),
    ("Z24-US", E.GL_DEPTH_COMPONENT24, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_SHORT, np.uint16, E.GL_UNSIGNED_INT, np.uint32),
    ("Z32F-US", E.GL_DEPTH_COMPONENT32F, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_SHORT, np.uint16, E.GL_FLOAT, np.float32),
    ("Z16-F", E.GL_DEPTH_COMPONENT16, E.GL_DEPTH_COMPONENT, E.GL_FLOAT, np.float32, E.GL_UNSIGNED_SHORT, np.uint16),
    ("D24S8-248", E.GL_DEPTH24_STENCIL8, E.GL_DEPTH_STENCIL, E.GL_UNSIGNED_INT_24_8, np.uint32,
     E.GL_UNSIGNED_INT_24_8, np.uint32),
]


@pytest.mark.mesa
@pytest.mark.parametrize("case", _SWAP_CASES, ids=[c[0] for c in _SWAP_CASES])
def test_swapped_depth_uploads(mesa_clean, case):
    """Depth data under UNPACK_SWAP_BYTES: never Mesa's memcpy (teximage._store_swapped_depth)."""
    from pygl_soft.reference import on_both

    _, internal, fmt, typ, dtype, rtype, rdtype = case
    rng = np.random.default_rng(5)
    w, h = 64, 16
    if dtype is np.float32:
        data = rng.random(w * h).astype(np.float32)
    else:
        data = rng.integers(0, np.iinfo(dtype).max, w * h, dtype=np.uint64, endpoint=True).astype(dtype)

    def fn(g):
        from pygl_soft import GL
        from pygl_soft.reference.calls import call, get_tex_image

        soft = g is GL
        # (PyOpenGL's image wrappers refuse UNSIGNED_INT_24_8: the raw entry points on Mesa)
        issue = (lambda name, *a: getattr(g, name)(*a)) if soft else (lambda name, *a: call(g, name, a))
        t = g.glGenTextures(1)
        g.glBindTexture(E.GL_TEXTURE_2D, t)
        g.glPixelStorei(E.GL_UNPACK_SWAP_BYTES, 1)
        g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 1)
        issue("glTexImage2D", E.GL_TEXTURE_2D, 0, internal, w, h, 0, fmt, typ, data)
        issue("glTexSubImage2D", E.GL_TEXTURE_2D, 0, 3, 2, 20, 5, fmt, typ, data[::-1].copy())
        g.glPixelStorei(E.GL_UNPACK_SWAP_BYTES, 0)
        if soft:
            out = np.zeros(w * h, rdtype)
            g.glGetTexImage(E.GL_TEXTURE_2D, 0, fmt, rtype, out)
        else:
            size = w * h * np.dtype(rdtype).itemsize
            out = np.frombuffer(get_tex_image(g, E.GL_TEXTURE_2D, 0, fmt, rtype, size), rdtype)
        err = int(g.glGetError())
        g.glDeleteTextures([t])
        return out, err

    (ours, e0), (theirs, e1) = on_both(fn, 8)
    assert (e0, e1) == (0, 0)
    assert ours.tobytes() == theirs.tobytes(), int((ours != theirs).sum())
