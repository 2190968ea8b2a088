"""Client formats and types: legality against Mesa, layouts, decode/encode."""
import ctypes

import numpy as np
import pytest

from pygl_soft.core import enums as E
from pygl_soft.formats import client as C

# Internal formats that agree with every client format of their class, so a
# glTexImage2D error can only come from the (format, type) check.
_AGREEING = {
    **{f: E.GL_RGBA8 for f in C.FORMATS},
    **{f: E.GL_RGBA8UI for f in C.FORMATS if C.is_integer_format(f)},
    E.GL_DEPTH_COMPONENT: E.GL_DEPTH_COMPONENT24,
    E.GL_DEPTH_STENCIL: E.GL_DEPTH24_STENCIL8,
    E.GL_STENCIL_INDEX: E.GL_STENCIL_INDEX8,
    C.GL_YCBCR_MESA: C.GL_YCBCR_MESA,
}
_EXTRA_FORMATS = [E.GL_INTENSITY, E.GL_R8, E.GL_DEPTH_COMPONENT16, E.GL_RGBA8, 0x1234]
_EXTRA_TYPES = [E.GL_DOUBLE, E.GL_2_BYTES, 0x1234]


def _skip_on_mesa(format, type):
    """Pairs whose upload hangs Mesa 22.3 (``_mesa_format_from_format_and_type``
    reaches ``unreachable()`` for GL_STENCIL_INDEX with GL_BITMAP)."""
    return format == E.GL_STENCIL_INDEX and type == E.GL_BITMAP


def test_check_format_type_matches_mesa_on_every_pair(mesa_clean):
    gl = mesa_clean
    # imported after the fixture turned PyOpenGL's error checking off
    from OpenGL.raw.GL.VERSION.GL_1_0 import glTexImage2D as raw_tex_image_2d

    buf = ctypes.create_string_buffer(64)
    tried = mismatched = 0
    bad = []
    for format in list(C.FORMATS) + _EXTRA_FORMATS:
        internal = _AGREEING.get(format, E.GL_RGBA8)
        for type in list(C.TYPES) + _EXTRA_TYPES:
            if _skip_on_mesa(format, type):
                continue
            tex = gl.glGenTextures(1)
            gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
            raw_tex_image_2d(gl.GL_TEXTURE_2D, 0, internal, 1, 1, 0, format, type, buf)
            got = gl.glGetError()
            gl.glDeleteTextures([tex])
            err = C.check_format_type(format, type)
            want = err[0] if err else E.GL_NO_ERROR
            tried += 1
            if got != want:
                mismatched += 1
                bad.append((hex(format), hex(type), hex(got), hex(want)))
    assert tried > 1000
    assert not bad, f"{mismatched}/{tried} pairs differ from Mesa: {bad[:20]}"


@pytest.mark.parametrize("format,type,comps,bpp,elem,packed", [
    (E.GL_RGBA, E.GL_UNSIGNED_BYTE, 4, 4, 1, False),
    (E.GL_RGB, E.GL_SHORT, 3, 6, 2, False),
    (E.GL_LUMINANCE_ALPHA, E.GL_FLOAT, 2, 8, 4, False),
    (E.GL_RGBA, E.GL_HALF_FLOAT, 4, 8, 2, False),
    (E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5, 3, 2, 2, True),
    (E.GL_BGRA, E.GL_UNSIGNED_INT_2_10_10_10_REV, 4, 4, 4, True),
    (E.GL_RGB, E.GL_UNSIGNED_BYTE_3_3_2, 3, 1, 1, True),
    (E.GL_DEPTH_STENCIL, E.GL_UNSIGNED_INT_24_8, 2, 4, 4, True),
    (E.GL_DEPTH_STENCIL, E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV, 2, 8, 4, True),
    (E.GL_COLOR_INDEX, E.GL_BITMAP, 1, 0, 1, True),
])
def test_layout(format, type, comps, bpp, elem, packed):
    lay = C.layout(format, type)
    assert (lay.components, lay.bytes_per_pixel, lay.element_size, lay.packed) == (comps, bpp, elem, packed)


def _all_legal_pairs():
    return [(f, t) for f in C.FORMATS for t in C.TYPES
            if C.check_format_type(f, t) is None and t != E.GL_BITMAP]


def test_decode_encode_roundtrip_every_legal_pair():
    rng = np.random.default_rng(7)
    pairs = _all_legal_pairs()
    assert len(pairs) > 150
    for f, t in pairs:
        lay = C.layout(f, t)
        data = rng.integers(0, 256, 37 * lay.bytes_per_pixel, dtype=np.uint8).tobytes()
        raw = C.decode(data, f, t, 37)
        assert raw.shape == (37, lay.components), (hex(f), hex(t))
        assert C.encode(raw, f, t) == data, (hex(f), hex(t))


def test_decode_keeps_client_order_and_fields():
    # GL_BGRA / GL_UNSIGNED_SHORT_4_4_4_4: B in the top nibble
    raw = C.decode(np.array([0x1234], "<u2").tobytes(), E.GL_BGRA, E.GL_UNSIGNED_SHORT_4_4_4_4, 1)
    assert raw.tolist() == [[1, 2, 3, 4]]
    raw = C.decode(np.array([0x1234], "<u2").tobytes(), E.GL_RGBA, E.GL_UNSIGNED_SHORT_4_4_4_4_REV, 1)
    assert raw.tolist() == [[4, 3, 2, 1]]
    raw = C.decode(np.array([0xF800], "<u2").tobytes(), E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5, 1)
    assert raw.tolist() == [[31, 0, 0]]
    raw = C.decode(np.array([0x12345678], "<u4").tobytes(), E.GL_DEPTH_STENCIL, E.GL_UNSIGNED_INT_24_8, 1)
    assert raw.tolist() == [[0x123456, 0x78]]
    assert C.channels(C.GL_ABGR_EXT) == ("A", "B", "G", "R")


def test_decode_half_and_packed_floats():
    h = np.array([0x3C00, 0xC000, 0x7C00, 0x0001], "<u2").tobytes()
    raw = C.decode(h, E.GL_RGBA, E.GL_HALF_FLOAT, 1)
    assert raw.dtype == np.float32
    assert raw[0, :3].tolist() == [1.0, -2.0, np.inf] and raw[0, 3] == np.float32(2.0 ** -24)
    # R = 1.0 (uf11 exponent 15), G = 0.5, B = 2.0 (uf10 exponent 16)
    w = (15 << 6) | ((14 << 6) << 11) | ((16 << 5) << 22)
    raw = C.decode(np.array([w], "<u4").tobytes(), E.GL_RGB, E.GL_UNSIGNED_INT_10F_11F_11F_REV, 1)
    assert raw.tolist() == [[1.0, 0.5, 2.0]]
    # 9E5: mantissas 256 with exponent 16 -> 256 * 2**(16-24) = 1.0
    w = 256 | (128 << 9) | (0 << 18) | (16 << 27)
    raw = C.decode(np.array([w], "<u4").tobytes(), E.GL_RGB, E.GL_UNSIGNED_INT_5_9_9_9_REV, 1)
    assert raw.tolist() == [[1.0, 0.5, 0.0]]


def test_bitmap_decode_msb_first():
    raw = C.decode(bytes([0b10100000]), E.GL_COLOR_INDEX, E.GL_BITMAP, 3)
    assert raw[:, 0].tolist() == [1, 0, 1]
