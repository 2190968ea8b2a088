"""gluScaleImage / gluBuild1DMipmaps / gluBuild2DMipmaps against libGLU 9.0.2 on Mesa.

libGLU runs through PyOpenGL on Mesa; pygl_soft's GLU runs with its GL calls
sent to the same Mesa context (and, for a subset, on pygl_soft itself). The
uploaded levels (read back with glGetTexImage as floats), the return code,
the GL error flag and the restored unpack state must all be identical.
"""
import ctypes

import numpy as np
import pytest

from pygl_soft.glu import _backend
from pygl_soft.glu import mipmaps as MM
from pygl_soft.glu.constants import GLU_INVALID_ENUM, GLU_INVALID_OPERATION, GLU_INVALID_VALUE

GL_TEXTURE_1D, GL_TEXTURE_2D = 0x0DE0, 0x0DE1
UBYTE, BYTE, USHORT, SHORT, UINT, INT, FLOAT = 0x1401, 0x1400, 0x1403, 0x1402, 0x1405, 0x1404, 0x1406
RGB, RGBA, LUM, LUM_A, ALPHA, BGRA = 0x1907, 0x1908, 0x1909, 0x190A, 0x1906, 0x80E1
COMPS = {RGB: 3, RGBA: 4, LUM: 1, LUM_A: 2, ALPHA: 1, BGRA: 4}
# RGBA8, RGBA32F, RGBA16, RGBA8_SNORM, RGBA16_SNORM, and RGBA32F for the normalized 32-bit integers
INTERNAL = {UBYTE: 0x8058, FLOAT: 0x8814, USHORT: 0x805B, BYTE: 0x8F97, SHORT: 0x8F9B, INT: 0x8814, UINT: 0x8814}
ESIZE = {UBYTE: 1, BYTE: 1, USHORT: 2, SHORT: 2, UINT: 4, INT: 4, FLOAT: 4}
UNPACK = (0x0CF5, 0x0CF2, 0x0CF3, 0x0CF4, 0x0CF0)  # alignment, row length, skip rows, skip pixels, swap
PACK = (0x0D05, 0x0D02, 0x0D03, 0x0D04, 0x0D00)


@pytest.fixture
def glu(mesa_clean):
    import OpenGL.GLU

    return mesa_clean, OpenGL.GLU


def _set(g, pnames, values):
    for p, v in zip(pnames, values):
        g.glPixelStorei(p, v)


def _levels(g, target):
    out = []
    for level in range(16):
        if not g.glGetTexLevelParameteriv(target, level, 0x1000):
            break
        out.append(np.asarray(g.glGetTexImage(target, level, RGBA, FLOAT), dtype=np.float32).copy())
    return out


def _build(g, build, target, args, store):
    tex = g.glGenTextures(1)
    g.glBindTexture(target, tex)
    _set(g, UNPACK, store)
    rc = build(*args)
    state = [int(np.asarray(g.glGetIntegerv(p)).reshape(-1)[0]) for p in UNPACK]
    _set(g, UNPACK, (4, 0, 0, 0, 0))
    err = int(g.glGetError())
    levels = _levels(g, target)
    g.glDeleteTextures([tex])
    return rc, state, err, levels


def _mine(g, name):
    def call(*args):
        with _backend.use(g):
            return getattr(MM, name)(*args)
    return call


def _assert_same(a, b, case):
    assert a[:3] == b[:3], case
    assert len(a[3]) == len(b[3]), case
    assert a[0] != 0 or a[3], ("nothing was uploaded", case)
    for level, (x, y) in enumerate(zip(a[3], b[3])):
        assert x.shape == y.shape and np.array_equal(x.view(np.uint32), y.view(np.uint32)), (case, level)


def _data(rng, type_, nbytes):
    if type_ == FLOAT:
        return rng.uniform(-0.2, 1.3, nbytes // 4 + 1).astype(np.float32).tobytes()
    return rng.integers(0, 256, nbytes, dtype=np.uint8).tobytes()


def _cases_2d(n, seed, sizes=(1, 2, 3, 4, 5, 6, 7, 8, 9, 12, 16, 17, 31), swap=None):
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        w, h = int(rng.choice(sizes)), int(rng.choice(sizes))
        fmt, type_ = int(rng.choice(list(COMPS))), int(rng.choice(list(INTERNAL)))
        align = int(rng.choice([1, 2, 4, 8]))
        store = (align, int(rng.choice([0, 0, w + 3])), int(rng.choice([0, 0, 2])), int(rng.choice([0, 0, 1])),
                 int(rng.choice([0, 0, 1])) if swap is None else swap)
        wp, hp = MM._nearest_power(w), MM._nearest_power(h)
        w1, h1 = (max(wp // 2, 1), max(hp // 2, 1)) if (wp, hp) == (w, h) else (wp, hp)
        if (w1 * COMPS[fmt] * ESIZE[type_]) % align and h1 > 1:
            # libGLU uploads its first scratch level tightly packed under the application's
            # alignment and so reads past its malloc block: undefined, left out
            continue
        rowlen = store[1] or w
        stride = -(-rowlen * COMPS[fmt] * ESIZE[type_] // align) * align
        out.append((w, h, fmt, type_, store, _data(rng, type_, (store[2] + h + 1) * stride + 64)))
    return out


@pytest.mark.parametrize("seed", [0, 1, "shrink"])
def test_build2d_levels_identical(glu, seed):
    """Random sizes; "shrink": sizes that scale down by up to 1.4 (boxes over 3 rows and columns),
    with GL_UNPACK_SWAP_BYTES set (scale_internal_short/_int/_float then add the edge columns'
    two products one at a time)."""
    gl, real = glu
    cases = _cases_2d(45, seed) if seed != "shrink" else _cases_2d(40, 9, (10, 11, 21, 22, 23, 45, 46, 90), 1)
    for w, h, fmt, type_, store, data in cases:
        args = (GL_TEXTURE_2D, INTERNAL[type_], w, h, fmt, type_, data)
        theirs = _build(gl, real.gluBuild2DMipmaps, GL_TEXTURE_2D, args, store)
        mine = _build(gl, _mine(gl, "gluBuild2DMipmaps"), GL_TEXTURE_2D, args, store)
        _assert_same(theirs, mine, (w, h, fmt, type_, store))


def test_build2d_on_pygl_soft(glu, soft):
    """The calls pygl_soft's GLU makes give pygl_soft the texture libGLU gives Mesa."""
    gl, real = glu
    rng = np.random.default_rng(7)
    for w, h, fmt, type_, store in [(8, 8, RGB, UBYTE, (4, 0, 0, 0, 0)), (5, 3, RGBA, UBYTE, (1, 0, 0, 0, 0)),
                                    (12, 7, LUM, UBYTE, (2, 0, 1, 1, 0)), (6, 6, RGBA, FLOAT, (4, 0, 0, 0, 0)),
                                    (17, 4, RGB, UBYTE, (1, 20, 0, 0, 0))]:
        data = _data(rng, type_, 4 * (w + 20) * (h + 2) * 4)
        args = (GL_TEXTURE_2D, INTERNAL[type_], w, h, fmt, type_, data)
        theirs = _build(gl, real.gluBuild2DMipmaps, GL_TEXTURE_2D, args, store)
        ours = _build(soft, MM.gluBuild2DMipmaps, GL_TEXTURE_2D, args, store)
        _assert_same(theirs, ours, (w, h, fmt, type_, store))


def test_build1d_levels_identical(glu):
    gl, real = glu
    rng = np.random.default_rng(3)
    for _ in range(50):
        fmt = int(rng.choice([RGB, RGBA, LUM, LUM_A]))
        type_ = int(rng.choice([UBYTE, BYTE, USHORT, SHORT, UINT, INT, FLOAT]))
        w = int(rng.choice([1, 2, 3, 5, 6, 8, 13, 16, 33, 100]))
        internal = int(rng.choice([0x8058, 0x805B, 0x8814, 0x8051, 3]))
        store = (int(rng.choice([1, 2, 4, 8])), 0, 0, int(rng.choice([0, 1])), int(rng.choice([0, 1])))
        args = (GL_TEXTURE_1D, internal, w, fmt, type_, _data(rng, type_, 16384))
        theirs = _build(gl, real.gluBuild1DMipmaps, GL_TEXTURE_1D, args, store)
        mine = _build(gl, _mine(gl, "gluBuild1DMipmaps"), GL_TEXTURE_1D, args, store)
        _assert_same(theirs, mine, (fmt, type_, w, internal, store))


def test_scale_image_identical(glu):
    gl, real = glu
    rng = np.random.default_rng(11)
    types = [UBYTE, BYTE, USHORT, SHORT, UINT, INT, FLOAT]
    for _ in range(120):
        fmt = int(rng.choice([RGB, RGBA, LUM, LUM_A, 0x1900]))
        t_in, t_out = int(rng.choice(types)), int(rng.choice(types))
        wi, hi, wo, ho = (int(rng.choice([1, 2, 3, 4, 5, 7, 8, 13, 16])) for _ in range(4))
        unpack = (int(rng.choice([1, 2, 4, 8])), int(rng.choice([0, wi + 2])), int(rng.choice([0, 1])),
                  int(rng.choice([0, 1])), int(rng.choice([0, 1])))
        pack = (int(rng.choice([1, 2, 4, 8])), int(rng.choice([0, wo + 1])), int(rng.choice([0, 1])),
                int(rng.choice([0, 1])), int(rng.choice([0, 1])))
        data = _data(rng, t_in, 8192)
        _set(gl, UNPACK, unpack)
        _set(gl, PACK, pack)
        out1 = (ctypes.c_ubyte * 16384)(*([0xAB] * 16384))
        rc1 = real.gluScaleImage(fmt, wi, hi, t_in, data, wo, ho, t_out, out1)
        out2 = np.full(16384, 0xAB, dtype=np.uint8)
        with _backend.use(gl):
            rc2 = MM.gluScaleImage(fmt, wi, hi, t_in, data, wo, ho, t_out, out2)
        case = (fmt, t_in, t_out, (wi, hi, wo, ho), unpack, pack)
        assert rc1 == rc2 == 0, case
        assert bytes(out1) == out2.tobytes(), case
    _set(gl, UNPACK, (4, 0, 0, 0, 0))
    _set(gl, PACK, (4, 0, 0, 0, 0))


def test_scale_image_without_output_buffer(soft):
    data = bytes(range(48))
    out = MM.gluScaleImage(RGB, 4, 4, UBYTE, data, 2, 2, UBYTE)
    assert isinstance(out, bytes) and len(out) == 2 * 8  # rows padded to the pack alignment (4)
    buf = np.zeros(16, dtype=np.uint8)
    assert MM.gluScaleImage(RGB, 4, 4, UBYTE, data, 2, 2, UBYTE, buf) == 0
    assert buf.tobytes() == out


def test_error_codes_match(glu):
    gl, real = glu
    data = bytes(64)
    calls = [
        (GL_TEXTURE_2D, 0x8058, 4, 4, 0x1234, UBYTE), (GL_TEXTURE_2D, 0x8058, 4, 4, RGB, 0x1234),
        (GL_TEXTURE_2D, 0x8058, 4, 4, 0x1901, UBYTE), (GL_TEXTURE_2D, 0x8058, 4, 4, RGBA, 0x8363),
        (GL_TEXTURE_2D, 0x8058, 0, 4, RGB, UBYTE), (GL_TEXTURE_2D, 0x8058, 4, -1, RGB, UBYTE),
    ]
    expected = [GLU_INVALID_ENUM, GLU_INVALID_ENUM, GLU_INVALID_ENUM, GLU_INVALID_OPERATION, GLU_INVALID_VALUE,
                GLU_INVALID_VALUE]
    for args, code in zip(calls, expected):
        assert real.gluBuild2DMipmaps(*args, data) == code
        with _backend.use(gl):
            assert MM.gluBuild2DMipmaps(*args, data) == code
    one_d = [(GL_TEXTURE_1D, 0x8058, 4, 0x1234, UBYTE), (GL_TEXTURE_1D, 0x8058, 0, RGB, UBYTE)]
    for args, code in zip(one_d, (GLU_INVALID_ENUM, GLU_INVALID_VALUE)):
        assert real.gluBuild1DMipmaps(*args, data) == code
        with _backend.use(gl):
            assert MM.gluBuild1DMipmaps(*args, data) == code
    out = (ctypes.c_ubyte * 64)()
    for args in [(RGB, 0, 4, UBYTE, data, 2, 2, UBYTE), (RGB, -1, 4, UBYTE, data, 2, 2, UBYTE),
                 (0x1234, 4, 4, UBYTE, data, 2, 2, UBYTE), (RGBA, 2, 2, 0x8363, data, 2, 2, UBYTE)]:
        with _backend.use(gl):
            assert MM.gluScaleImage(*args, np.zeros(64, np.uint8)) == real.gluScaleImage(*args, out)
    assert gl.glGetError() == 0


def test_unsupported_types_say_so(soft):
    with pytest.raises(NotImplementedError, match="not supported"):
        MM.gluBuild2DMipmaps(GL_TEXTURE_2D, 0x8058, 4, 4, RGBA, 0x8033, bytes(64))  # GL_UNSIGNED_SHORT_4_4_4_4
    with pytest.raises(NotImplementedError, match="not supported"):
        MM.gluBuild2DMipmaps(GL_TEXTURE_2D, 0x8058, 4, 4, 0x1900, 0x1A00, bytes(64))  # GL_BITMAP
    with pytest.raises(NotImplementedError, match="not supported"):
        MM.gluScaleImage(RGB, 4, 4, 0x8363, bytes(64), 2, 2, UBYTE, bytearray(64))  # 5_6_5


def test_short_buffer_is_a_python_error_before_any_change(soft):
    import pygl_soft

    ctx = pygl_soft.core.entry.current_context()
    before = len(ctx.call_log)
    with pytest.raises(ValueError, match="needs 48 bytes"):
        MM.gluBuild2DMipmaps(GL_TEXTURE_2D, 0x8058, 4, 4, RGB, UBYTE, bytes(47))
    with pytest.raises(TypeError, match="pixel data"):
        MM.gluBuild1DMipmaps(GL_TEXTURE_1D, 0x8058, 4, RGB, UBYTE, [1, 2, 3])
    # only the glGetIntegerv queries of the unpack state were made
    assert {name for name, _ in ctx.call_log[before:]} <= {"glGetIntegerv"}
