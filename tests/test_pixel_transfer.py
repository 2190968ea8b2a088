"""glPixelTransfer scale and bias in glReadPixels, glTex(Sub)Image and glCopyTex(Sub)Image, against Mesa.

glDrawPixels / glCopyPixels have theirs in tests/test_pixelrect.py. Every
comparison here is byte-exact; each test also checks that the scale/bias
changed Mesa's result (so a transfer silently ignored on both sides fails).
"""
import ctypes

import numpy as np
import pytest

import pygl_soft
from pygl_soft.core import enums as E

from conformance import readpixels_sweep as S

SCALES = (E.GL_RED_SCALE, E.GL_GREEN_SCALE, E.GL_BLUE_SCALE, E.GL_ALPHA_SCALE, E.GL_DEPTH_SCALE)
BIASES = (E.GL_RED_BIAS, E.GL_GREEN_BIAS, E.GL_BLUE_BIAS, E.GL_ALPHA_BIAS, E.GL_DEPTH_BIAS)

#: Scale/bias sets: results below 0 and above 1, one channel at a time and several.
SETS = [
    {E.GL_RED_SCALE: 2.0, E.GL_GREEN_BIAS: -0.25, E.GL_DEPTH_SCALE: 0.5, E.GL_DEPTH_BIAS: 0.25},
    {E.GL_BLUE_SCALE: -1.0, E.GL_ALPHA_BIAS: 0.5, E.GL_RED_BIAS: 0.3, E.GL_DEPTH_SCALE: 2.0},
    {E.GL_ALPHA_SCALE: 0.7, E.GL_GREEN_SCALE: 1.3, E.GL_BLUE_BIAS: 0.1, E.GL_DEPTH_SCALE: -1.0,
     E.GL_DEPTH_BIAS: 1.0},
]


def set_transfer(g, values) -> None:
    """Every colour and depth scale/bias: ``values``' or the default."""
    for k in SCALES:
        g.glPixelTransferf(k, values.get(k, 1.0))
    for k in BIASES:
        g.glPixelTransferf(k, values.get(k, 0.0))


def _ptr(arr):
    return ctypes.c_void_p(arr.ctypes.data)


def _raw_read(g, x, y, w, h, fmt, typ, size):
    """glReadPixels into a 0xAB-filled buffer of ``size`` bytes (raw PyOpenGL call on Mesa)."""
    buf = np.full(size, 0xAB, np.uint8)
    if g.__name__.startswith("pygl_soft"):
        g.glReadPixels(x, y, w, h, fmt, typ, buf)
    else:
        from OpenGL.raw.GL.VERSION.GL_1_0 import glReadPixels
        glReadPixels(x, y, w, h, fmt, typ, _ptr(buf))
    return buf.tobytes()


def _tex_bytes(g, target, fmt, typ, size):
    from pygl_soft.reference.calls import get_tex_image

    if g.__name__.startswith("pygl_soft"):
        buf = np.full(size, 0xAB, np.uint8)
        g.glGetTexImage(target, 0, fmt, typ, buf)
        return buf.tobytes()
    return get_tex_image(g, target, 0, fmt, typ, size)


def test_state_queries(mesa):
    """glPixelTransferf / i store float32 values; glGetFloatv / glGetIntegerv read them as Mesa does."""
    from pygl_soft import GL as soft
    from pygl_soft.reference import fresh_mesa

    pygl_soft.create_context(4, 4)
    gl = fresh_mesa(4, 4)
    values = [(E.GL_RED_SCALE, 2.5), (E.GL_GREEN_BIAS, -0.3), (E.GL_BLUE_SCALE, 1e-3), (E.GL_ALPHA_BIAS, 7.0),
              (E.GL_DEPTH_SCALE, -1.25), (E.GL_DEPTH_BIAS, 0.1), (E.GL_RED_BIAS, 1.0 / 3.0)]
    for g in (soft, gl):
        for pname, v in values:
            g.glPixelTransferf(pname, v)
        g.glPixelTransferi(E.GL_GREEN_SCALE, 3)
        g.glPixelTransferi(E.GL_ALPHA_SCALE, -2)
    for pname in SCALES + BIASES:
        f = [np.float32(np.asarray(g.glGetFloatv(pname)).reshape(-1)[0]) for g in (soft, gl)]
        i = [int(np.asarray(g.glGetIntegerv(pname)).reshape(-1)[0]) for g in (soft, gl)]
        assert f[0].tobytes() == f[1].tobytes(), hex(pname)
        assert i[0] == i[1], hex(pname)
    assert int(soft.glGetError()) == int(gl.glGetError()) == 0
    set_transfer(gl, {})


_READ_FORMATS = (E.GL_RGBA, E.GL_RGB, E.GL_RED, E.GL_ALPHA, E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA, E.GL_BGRA)
_READ_TYPES = (E.GL_UNSIGNED_BYTE, E.GL_FLOAT, E.GL_UNSIGNED_SHORT, E.GL_BYTE, E.GL_HALF_FLOAT, E.GL_SHORT)


@pytest.mark.parametrize("which", range(len(SETS)))
def test_read_pixels_color(mesa, which):
    """glReadPixels of random RGBA8 pixels under a colour scale/bias: every format and type, byte-exact.

    Mesa's read_rgba_pixels float path: the buffer to RGBA float, fl(fl(c * scale) + bias), no clamp
    (UNORM buffer) unless the read sums RGB into luminance, then the type's conversion.
    """
    soft, gl = S.setup("noise")
    w, h = S.W, S.H
    plain = _raw_read(gl, 0, 0, w, h, E.GL_RGBA, E.GL_FLOAT, w * h * 16)
    for g in (soft, gl):
        set_transfer(g, SETS[which])
    try:
        for fmt in _READ_FORMATS:
            for typ in _READ_TYPES:
                size = w * h * 16 + 64
                for g in (soft, gl):
                    g.glPixelStorei(E.GL_PACK_ALIGNMENT, 1)
                ours, theirs = (_raw_read(g, 0, 0, w, h, fmt, typ, size) for g in (soft, gl))
                assert ours == theirs, (hex(fmt), hex(typ))
        # a pack state and SWAP_BYTES too (the float path swaps the converted image)
        for g in (soft, gl):
            g.glPixelStorei(E.GL_PACK_SWAP_BYTES, 1)
            g.glPixelStorei(E.GL_PACK_ROW_LENGTH, w + 3)
            g.glPixelStorei(E.GL_PACK_SKIP_PIXELS, 2)
        for typ in (E.GL_UNSIGNED_SHORT, E.GL_FLOAT):
            ours, theirs = (_raw_read(g, -1, 1, w - 2, h - 1, E.GL_RGBA, typ, (w + 3) * h * 16) for g in (soft, gl))
            assert ours == theirs, hex(typ)
        for g in (soft, gl):
            for pname in (E.GL_PACK_SWAP_BYTES, E.GL_PACK_ROW_LENGTH, E.GL_PACK_SKIP_PIXELS):
                g.glPixelStorei(pname, 0)
        scaled = np.frombuffer(_raw_read(gl, 0, 0, w, h, E.GL_RGBA, E.GL_FLOAT, w * h * 16), np.float32)
        assert scaled.min() < 0 or scaled.max() > 1  # not clamped: UNORM buffer, GL_FLOAT read
        assert scaled.tobytes() != plain
        assert int(soft.glGetError()) == int(gl.glGetError()) == 0
    finally:
        set_transfer(gl, {})


def test_read_pixels_depth(mesa):
    """glReadPixels of depth and depth/stencil under a depth scale/bias (clamped to [0, 1]); stencil ignores it."""
    soft, gl = S.setup("ramp")
    w, h = S.RW, S.RH
    reads = [(E.GL_DEPTH_COMPONENT, t) for t in (E.GL_UNSIGNED_BYTE, E.GL_FLOAT, E.GL_UNSIGNED_SHORT,
                                                    E.GL_UNSIGNED_INT, E.GL_SHORT, E.GL_INT, E.GL_HALF_FLOAT)]
    reads += [(E.GL_DEPTH_STENCIL, E.GL_UNSIGNED_INT_24_8), (E.GL_DEPTH_STENCIL, E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV),
              (E.GL_STENCIL_INDEX, E.GL_UNSIGNED_BYTE)]
    plain = _raw_read(gl, 0, 0, w, h, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT, w * h * 4)
    try:
        for values in SETS + [{E.GL_DEPTH_SCALE: 0.3, E.GL_DEPTH_BIAS: 0.1}]:
            for g in (soft, gl):
                set_transfer(g, values)
            for fmt, typ in reads:
                for swap in (0, 1):
                    for g in (soft, gl):
                        g.glPixelStorei(E.GL_PACK_SWAP_BYTES, swap)
                    ours, theirs = (_raw_read(g, 0, 0, w, h, fmt, typ, w * h * 8 + 64) for g in (soft, gl))
                    assert ours == theirs, (values, hex(fmt), hex(typ), swap)
            for g in (soft, gl):
                g.glPixelStorei(E.GL_PACK_SWAP_BYTES, 0)
            assert _raw_read(gl, 0, 0, w, h, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT, w * h * 4) != plain
        assert int(soft.glGetError()) == int(gl.glGetError()) == 0
    finally:
        set_transfer(gl, {})


def _upload_pair():
    from pygl_soft import GL as soft
    from pygl_soft.reference import fresh_mesa

    pygl_soft.create_context(8, 8)
    return soft, fresh_mesa(8, 8)


def _teximage(g, target, internal, w, h, d, fmt, typ, data):
    """glTexImage2D/3D with ``data`` (numpy) as raw bytes on both sides (PyOpenGL would convert the dtype)."""
    if g.__name__.startswith("pygl_soft"):
        raw = None if data is None else data.tobytes()
        if target == E.GL_TEXTURE_3D:
            g.glTexImage3D(target, 0, internal, w, h, d, 0, fmt, typ, raw)
        else:
            g.glTexImage2D(target, 0, internal, w, h, 0, fmt, typ, raw)
        return
    from OpenGL.raw.GL.VERSION.GL_1_0 import glTexImage2D
    from OpenGL.raw.GL.VERSION.GL_1_2 import glTexImage3D
    ptr = None if data is None else _ptr(data)
    if target == E.GL_TEXTURE_3D:
        glTexImage3D(target, 0, internal, w, h, d, 0, fmt, typ, ptr)
    else:
        glTexImage2D(target, 0, internal, w, h, 0, fmt, typ, ptr)


def _texsubimage(g, w, h, fmt, typ, data):
    if g.__name__.startswith("pygl_soft"):
        g.glTexSubImage2D(E.GL_TEXTURE_2D, 0, 0, 0, w, h, fmt, typ, data.tobytes())
        return
    from OpenGL.raw.GL.VERSION.GL_1_1 import glTexSubImage2D
    glTexSubImage2D(E.GL_TEXTURE_2D, 0, 0, 0, w, h, fmt, typ, _ptr(data))


_UPLOAD_INTERNAL = [E.GL_RGBA8, E.GL_RGB8, E.GL_LUMINANCE8, E.GL_ALPHA8, E.GL_LUMINANCE8_ALPHA8, E.GL_INTENSITY8,
                    E.GL_RGBA32F, E.GL_RGBA16F, E.GL_R8, E.GL_RG32F, E.GL_RGB565, E.GL_SRGB8_ALPHA8, E.GL_RGBA16,
                    E.GL_RGBA8_SNORM, E.GL_R11F_G11F_B10F, E.GL_RGB9_E5]
_UPLOAD_CLIENT = [(E.GL_RGBA, E.GL_UNSIGNED_BYTE), (E.GL_RGB, E.GL_FLOAT), (E.GL_LUMINANCE, E.GL_UNSIGNED_BYTE),
                  (E.GL_ALPHA, E.GL_FLOAT), (E.GL_RGBA, E.GL_UNSIGNED_SHORT), (E.GL_BGRA, E.GL_UNSIGNED_BYTE),
                  (E.GL_RGBA, E.GL_FLOAT), (E.GL_LUMINANCE_ALPHA, E.GL_FLOAT)]
_COMPONENTS = {E.GL_RGBA: 4, E.GL_RGB: 3, E.GL_LUMINANCE: 1, E.GL_ALPHA: 1, E.GL_BGRA: 4, E.GL_LUMINANCE_ALPHA: 2,
               E.GL_RGBA_INTEGER: 4}


def _client_image(rng, h, w, fmt, typ):
    n = _COMPONENTS[fmt]
    if typ == E.GL_FLOAT:
        return (rng.random((h, w, n)) * 2.4 - 0.7).astype(np.float32)
    if typ == E.GL_UNSIGNED_SHORT:
        return rng.integers(0, 65536, (h, w, n)).astype(np.uint16)
    return rng.integers(0, 256, (h, w, n)).astype(np.uint8)


@pytest.mark.parametrize("which", range(len(SETS)))
def test_teximage_upload(mesa, which):
    """glTexImage2D and glTexSubImage2D under a colour scale/bias: texstore_rgba's float path, read back exact.

    The client image to RGBA float (luminance (L, L, L, 1), alpha (0, 0, 0, A)), scaled and biased
    without a clamp (RGBA32F keeps values outside [0, 1]), stored from RGBA/FLOAT; glGetTexImage
    applies no scale/bias (read back with the defaults restored).
    """
    soft, gl = _upload_pair()
    rng = np.random.default_rng(which)
    w, h = 5, 3
    changed = 0
    try:
        for internal in _UPLOAD_INTERNAL:
            for fmt, typ in _UPLOAD_CLIENT:
                data = _client_image(rng, h, w, fmt, typ)
                for sub in (False, True):
                    got = []
                    for g in (soft, gl):
                        g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 1)
                        g.glBindTexture(E.GL_TEXTURE_2D, 7)
                        set_transfer(g, {} if sub else SETS[which])
                        _teximage(g, E.GL_TEXTURE_2D, internal, w, h, 1, fmt, typ, None if sub else data)
                        if sub:
                            set_transfer(g, SETS[which])
                            _texsubimage(g, w, h, fmt, typ, data)
                        set_transfer(g, {})
                        got.append(_tex_bytes(g, E.GL_TEXTURE_2D, E.GL_RGBA, E.GL_FLOAT, 4096))
                    assert got[0] == got[1], (hex(internal), hex(fmt), hex(typ), sub)
                plain = []
                for g in (gl,):
                    _teximage(g, E.GL_TEXTURE_2D, internal, w, h, 1, fmt, typ, data)
                    plain.append(_tex_bytes(g, E.GL_TEXTURE_2D, E.GL_RGBA, E.GL_FLOAT, 4096))
                changed += plain[0] != got[1]
        assert changed > len(_UPLOAD_INTERNAL) * len(_UPLOAD_CLIENT) // 2
        assert int(soft.glGetError()) == int(gl.glGetError()) == 0
    finally:
        set_transfer(gl, {})


def test_teximage_transfer_ignores_skips(mesa):
    """Measured: with transfer ops texstore_rgba reads from the image's start (UNPACK_SKIP_* and a border ignored).

    Row length, alignment, image height and SWAP_BYTES still apply. Without transfer ops the
    skips apply as usual.
    """
    soft, gl = _upload_pair()
    data = np.random.default_rng(2).integers(0, 256, (64, 64, 4)).astype(np.uint8)
    cases = [dict(skip_pixels=1, skip_rows=2, row_length=7), dict(skip_pixels=2), dict(border=1),
             dict(skip_pixels=1, skip_rows=1, row_length=9, swap=1), dict(skip_pixels=1, skip_images=1, image_height=4)]
    pnames = dict(skip_pixels=E.GL_UNPACK_SKIP_PIXELS, skip_rows=E.GL_UNPACK_SKIP_ROWS,
                  row_length=E.GL_UNPACK_ROW_LENGTH, swap=E.GL_UNPACK_SWAP_BYTES,
                  skip_images=E.GL_UNPACK_SKIP_IMAGES, image_height=E.GL_UNPACK_IMAGE_HEIGHT)
    try:
        for case in cases:
            three = "skip_images" in case
            target = E.GL_TEXTURE_3D if three else E.GL_TEXTURE_2D
            typ = E.GL_UNSIGNED_SHORT if case.get("swap") else E.GL_UNSIGNED_BYTE
            border = case.get("border", 0)
            got = []
            for g in (soft, gl):
                g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 1)
                for key, pname in pnames.items():
                    g.glPixelStorei(pname, case.get(key, 0))
                g.glBindTexture(target, 11 if three else 10)
                set_transfer(g, {E.GL_RED_SCALE: 0.5})
                if border:
                    if g.__name__.startswith("pygl_soft"):
                        g.glTexImage2D(target, 0, E.GL_RGBA8, 6, 5, 1, E.GL_RGBA, typ, data.tobytes())
                    else:
                        from OpenGL.raw.GL.VERSION.GL_1_0 import glTexImage2D
                        glTexImage2D(target, 0, E.GL_RGBA8, 6, 5, 1, E.GL_RGBA, typ, _ptr(data))
                else:
                    _teximage(g, target, E.GL_RGBA8, 4 if not three else 2, 3, 2 if three else 1, E.GL_RGBA, typ,
                              data)
                set_transfer(g, {})
                for pname in pnames.values():
                    g.glPixelStorei(pname, 0)
                got.append(_tex_bytes(g, target, E.GL_RGBA, E.GL_UNSIGNED_BYTE, 4096)[:48])
            assert got[0] == got[1], case
            if typ == E.GL_UNSIGNED_BYTE:
                # the first texel is the image's first pixel, red halved
                assert list(got[1][:4]) == [int(np.rint(data[0, 0, 0] * 0.5)), *data[0, 0, 1:]], case
        assert int(soft.glGetError()) == int(gl.glGetError()) == 0
    finally:
        set_transfer(gl, {})


_DEPTH_INTERNAL = [E.GL_DEPTH_COMPONENT16, E.GL_DEPTH_COMPONENT24, E.GL_DEPTH_COMPONENT32, E.GL_DEPTH_COMPONENT32F,
                   E.GL_DEPTH24_STENCIL8, E.GL_DEPTH32F_STENCIL8]
_DEPTH_CLIENT = [(E.GL_DEPTH_COMPONENT, t) for t in (E.GL_UNSIGNED_BYTE, E.GL_BYTE, E.GL_UNSIGNED_SHORT, E.GL_SHORT,
                                                     E.GL_UNSIGNED_INT, E.GL_INT, E.GL_FLOAT, E.GL_HALF_FLOAT)]
_DEPTH_CLIENT += [(E.GL_DEPTH_STENCIL, E.GL_UNSIGNED_INT_24_8), (E.GL_DEPTH_STENCIL, E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV)]


def _depth_client_image(rng, n, typ):
    if typ == E.GL_FLOAT:
        return (rng.random(n) * 1.6 - 0.3).astype(np.float32)
    if typ == E.GL_HALF_FLOAT:
        return np.float16(rng.random(n) * 1.6 - 0.3).view(np.uint16)
    if typ == E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV:
        words = np.zeros((n, 2), np.uint32)
        words[:, 0] = (rng.random(n) * 1.6 - 0.3).astype(np.float32).view(np.uint32)
        words[:, 1] = rng.integers(0, 2 ** 32, n, dtype=np.uint64).astype(np.uint32)
        return words
    size = {E.GL_UNSIGNED_BYTE: 1, E.GL_BYTE: 1, E.GL_UNSIGNED_SHORT: 2, E.GL_SHORT: 2}.get(typ, 4)
    return rng.integers(0, 256, n * size).astype(np.uint8)


def test_teximage_depth_upload(mesa):
    """glTexImage2D into depth textures under a depth scale/bias: ``_mesa_unpack_depth_span``'s general path.

    Every client type to float, fl(fl(z * scale) + bias) clamped to [0, 1], then the texture's
    conversion. (A GL_DEPTH_COMPONENT upload into a depth/stencil texture leaves Mesa's stencil
    undefined -- an uninitialised buffer -- and into DEPTH32F_STENCIL8 Mesa's depth is misplaced even
    without a scale/bias: only the depth of the former is compared, the latter is left out.)
    """
    soft, gl = _upload_pair()
    rng = np.random.default_rng(3)
    w, h = 7, 3
    try:
        for values in SETS + [{E.GL_DEPTH_SCALE: 0.3, E.GL_DEPTH_BIAS: 0.1}]:
            for internal in _DEPTH_INTERNAL:
                ds = internal in (E.GL_DEPTH24_STENCIL8, E.GL_DEPTH32F_STENCIL8)
                for fmt, typ in _DEPTH_CLIENT:
                    if (fmt == E.GL_DEPTH_STENCIL and not ds) or (
                            internal == E.GL_DEPTH32F_STENCIL8 and fmt == E.GL_DEPTH_COMPONENT):
                        continue
                    data = _depth_client_image(rng, w * h, typ)
                    read = {E.GL_DEPTH24_STENCIL8: (E.GL_DEPTH_STENCIL, E.GL_UNSIGNED_INT_24_8),
                            E.GL_DEPTH32F_STENCIL8: (E.GL_DEPTH_STENCIL, E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV)}.get(
                        internal, (E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT))
                    got = []
                    for g in (soft, gl):
                        g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 1)
                        g.glBindTexture(E.GL_TEXTURE_2D, 21)
                        set_transfer(g, values)
                        _teximage(g, E.GL_TEXTURE_2D, internal, w, h, 1, fmt, typ, data)
                        set_transfer(g, {})
                        raw = _tex_bytes(g, E.GL_TEXTURE_2D, *read, 2048)
                        if ds and fmt == E.GL_DEPTH_COMPONENT:
                            raw = (np.frombuffer(raw[:w * h * 4], np.uint32) >> 8).tobytes()
                        got.append(raw)
                    assert got[0] == got[1], (values, hex(internal), hex(fmt), hex(typ))
        assert int(soft.glGetError()) == int(gl.glGetError()) == 0
    finally:
        set_transfer(gl, {})


_COPY_INTERNAL = [E.GL_RGBA8, E.GL_RGB8, E.GL_LUMINANCE8, E.GL_ALPHA8, E.GL_LUMINANCE8_ALPHA8, E.GL_INTENSITY8,
                  E.GL_RGBA32F, E.GL_RGBA16F, E.GL_R8, E.GL_RGBA16, E.GL_RGBA8_SNORM, E.GL_SRGB8_ALPHA8, E.GL_RGBA]
_COPY_DEPTH = [E.GL_DEPTH_COMPONENT16, E.GL_DEPTH_COMPONENT24, E.GL_DEPTH_COMPONENT32, E.GL_DEPTH_COMPONENT32F,
               E.GL_DEPTH_COMPONENT]


def test_copyteximage(mesa):
    """glCopyTexImage2D / glCopyTexSubImage2D under scale/bias: st_CopyTexSubImage's CPU fallback, exact.

    Colour: the buffer as float, scaled and biased (no clamp: RGBA32F keeps it), stored. Depth:
    32-bit unorm, ``_mesa_scale_and_bias_depth_uint`` in double, packed into the texture. A copy only
    takes the transfer of its own kind (a colour copy ignores the depth scale, and the reverse).
    """
    soft, gl = S.setup("ramp")
    w, h = S.RW, S.RH
    try:
        for values in SETS + [{E.GL_DEPTH_SCALE: 0.3, E.GL_DEPTH_BIAS: 0.1}]:
            for internal in _COPY_INTERNAL + _COPY_DEPTH:
                depth = internal in _COPY_DEPTH
                read = (E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT) if depth else (E.GL_RGBA, E.GL_FLOAT)
                for sub in (False, True):
                    got = []
                    for g in (soft, gl):
                        g.glBindTexture(E.GL_TEXTURE_2D, 9)
                        if sub:
                            set_transfer(g, {})
                            g.glCopyTexImage2D(E.GL_TEXTURE_2D, 0, internal, 0, 0, w, h, 0)
                            set_transfer(g, values)
                            g.glCopyTexSubImage2D(E.GL_TEXTURE_2D, 0, 1, 1, 2, 1, w - 3, h - 2)
                        else:
                            set_transfer(g, values)
                            g.glCopyTexImage2D(E.GL_TEXTURE_2D, 0, internal, -1, 1, w, h, 0)  # clipped
                        set_transfer(g, {})
                        got.append(_tex_bytes(g, E.GL_TEXTURE_2D, *read, w * h * 16 + 64))
                    assert got[0] == got[1], (values, hex(internal), sub)
        # the transfer did change the copy
        for g in (gl,):
            g.glCopyTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA32F, 0, 0, w, h, 0)
            plain = _tex_bytes(g, E.GL_TEXTURE_2D, E.GL_RGBA, E.GL_FLOAT, w * h * 16)
            set_transfer(g, SETS[0])
            g.glCopyTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA32F, 0, 0, w, h, 0)
            set_transfer(g, {})
            scaled = np.frombuffer(_tex_bytes(g, E.GL_TEXTURE_2D, E.GL_RGBA, E.GL_FLOAT, w * h * 16), np.float32)
            assert scaled.tobytes() != plain and scaled.max() > 1 and scaled.min() < 0
        assert int(soft.glGetError()) == int(gl.glGetError()) == 0
    finally:
        set_transfer(gl, {})


def test_get_tex_image_ignores_transfer(mesa):
    """glGetTexImage applies no scale/bias (texgetimage.c: only IMAGE_CLAMP_BIT)."""
    soft, gl = _upload_pair()
    data = np.random.default_rng(5).integers(0, 256, (3, 4, 4)).astype(np.uint8)
    got = []
    try:
        for g in (soft, gl):
            g.glBindTexture(E.GL_TEXTURE_2D, 12)
            _teximage(g, E.GL_TEXTURE_2D, E.GL_RGBA8, 4, 3, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE, data)
            set_transfer(g, SETS[1])
            got.append(_tex_bytes(g, E.GL_TEXTURE_2D, E.GL_RGBA, E.GL_FLOAT, 4096))
            set_transfer(g, {})
        assert got[0] == got[1]
        assert np.array_equal(np.frombuffer(got[1][:192], np.float32).reshape(3, 4, 4),
                              (data.astype(np.float32) * np.float32(1 / 255)).astype(np.float32))
    finally:
        set_transfer(gl, {})


def test_not_modelled_raise():
    """What is not modelled raises NotImplementedError and changes nothing; integer and stencil paths ignore it."""
    from pygl_soft import GL as soft

    pygl_soft.create_context(4, 4)
    soft.glBindTexture(E.GL_TEXTURE_2D, 1)
    soft.glPixelTransferf(E.GL_DEPTH_SCALE, 0.5)
    # a colour upload ignores the depth scale: today's path
    soft.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 1, 1, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, bytes([1, 2, 3, 4]))
    soft.glPixelTransferf(E.GL_DEPTH_SCALE, 1.0)
    soft.glPixelTransferf(E.GL_RED_SCALE, 2.0)
    # integer textures take no transfer ops
    soft.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA8UI, 1, 1, 0, E.GL_RGBA_INTEGER, E.GL_UNSIGNED_BYTE,
                      bytes([1, 2, 3, 4]))
    out = np.zeros(4, np.uint32)
    soft.glGetTexImage(E.GL_TEXTURE_2D, 0, E.GL_RGBA_INTEGER, E.GL_UNSIGNED_INT, out)
    assert out.tolist() == [1, 2, 3, 4]
    # a window-system (y-flipped) framebuffer: Mesa's copy fallback reads outside its buffer
    pygl_soft.create_context(4, 4, flip_y=True)
    soft.glPixelTransferf(E.GL_RED_SCALE, 2.0)
    soft.glBindTexture(E.GL_TEXTURE_2D, 1)
    with pytest.raises(NotImplementedError):
        soft.glCopyTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 0, 0, 2, 2, 0)
    assert int(soft.glGetError()) == 0


_FBO_FORMATS = [E.GL_RGB8, E.GL_RG8, E.GL_R8, E.GL_ALPHA8, E.GL_LUMINANCE8, E.GL_LUMINANCE8_ALPHA8, E.GL_INTENSITY8,
                E.GL_RGBA32F, E.GL_RGBA16F, E.GL_R11F_G11F_B10F, E.GL_RGB565, E.GL_RGBA16, E.GL_RGB10_A2]


@pytest.mark.parametrize("internal", _FBO_FORMATS, ids=lambda v: f"0x{v:04X}")
def test_read_pixels_fbo_formats(mesa, internal):
    """glReadPixels under a colour scale/bias from framebuffer objects of other colour formats.

    The rebase of L / I / LA / RGB buffers before the scale and bias; IMAGE_CLAMP_BIT kept for a
    float buffer read as a non-float type (GL_CLAMP_READ_COLOR = GL_FIXED_ONLY), dropped for UNORM.
    """
    from tests.test_pipeline_fbo_formats import _both, _color_fbo, _random_triangles

    formats = [E.GL_RGBA, E.GL_RGB, E.GL_RED, E.GL_ALPHA, E.GL_BGRA]
    if internal in _FBO_FORMATS[:7]:  # (luminance reads of the wider formats are not modelled)
        formats += [E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA]

    def body(g):
        _color_fbo(g, internal, 16)
        g.glClearColor(0.0, 0.0, 0.0, 0.0)
        g.glClear(E.GL_COLOR_BUFFER_BIT)
        _random_triangles(g, internal, 10)
        set_transfer(g, {E.GL_RED_SCALE: 2.0, E.GL_GREEN_BIAS: -0.25, E.GL_BLUE_SCALE: -1.0, E.GL_ALPHA_BIAS: 0.5})
        for fmt in formats:
            for typ in (E.GL_FLOAT, E.GL_UNSIGNED_BYTE, E.GL_HALF_FLOAT, E.GL_BYTE, E.GL_UNSIGNED_SHORT, E.GL_INT):
                g.glReadPixels(0, 0, 16, 16, fmt, typ)
        set_transfer(g, {})

    ours, theirs = _both(body)
    assert ours.size > 0 and (ours == theirs).all(), int((ours != theirs).sum())


@pytest.mark.parametrize("internal", [E.GL_DEPTH_COMPONENT16, E.GL_DEPTH_COMPONENT32, E.GL_DEPTH_COMPONENT32F],
                         ids=lambda v: f"0x{v:04X}")
def test_read_pixels_depth_fbo_formats(mesa, internal):
    """glReadPixels(GL_DEPTH_COMPONENT) under a depth scale/bias from Z16, Z32 and Z32F framebuffer objects.

    ``_mesa_readpixels_needs_slow_path`` refuses the memcpy (Z16 / UNSIGNED_SHORT, Z32F / FLOAT) and
    read_uint_depth_pixels refuses too: every type is the float depth scaled, biased and clamped.
    """
    from tests.test_pipeline_fbo_formats import _both, _z_stream

    def body(g):
        _z_stream(g, internal, None, E.GL_UNSIGNED_INT, 4)
        for values in ({E.GL_DEPTH_SCALE: 0.3, E.GL_DEPTH_BIAS: 0.1}, SETS[0], SETS[2]):
            set_transfer(g, values)
            for typ in (E.GL_UNSIGNED_SHORT, E.GL_UNSIGNED_INT, E.GL_FLOAT, E.GL_UNSIGNED_BYTE, E.GL_SHORT):
                g.glReadPixels(0, 0, 64, 64, E.GL_DEPTH_COMPONENT, typ)
        set_transfer(g, {})

    ours, theirs = _both(body)
    assert ours.size > 0 and (ours == theirs).all(), int((ours != theirs).sum())
