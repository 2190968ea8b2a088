"""glPixelStore and client-memory addressing, against Mesa llvmpipe.

The addressing tests upload through Mesa with random unpack states and read
the texture back tight, then check that :func:`unpack_image` picks exactly
the bytes Mesa stored; the pack tests read back with random pack states into
a sentinel-filled buffer and compare every byte with :func:`pack_image`.
Internal formats are chosen so that no conversion is involved (RGBA8,
RGB8, RGBA16, RGB565, R32F). Bitmaps go through glPolygonStipple /
glGetPolygonStipple, which Mesa unpacks and packs with the pixel store.
Mesa is called through PyOpenGL's raw entry points (plain pointers) so that
PyOpenGL's wrappers neither convert the data nor touch the pixel store.
"""
import ctypes
import dataclasses

import numpy as np
import pytest

from pygl_soft.core.entry import make_current
from pygl_soft.core import enums as E
from pygl_soft.core import pixelstore as P
from pygl_soft.core.pixelstore import PixelStore, client_bytes, pack_image, required_size, unpack_image

pytestmark = pytest.mark.mesa

_FIELD_ENUMS = {
    "swap_bytes": "SWAP_BYTES",
    "lsb_first": "LSB_FIRST",
    "row_length": "ROW_LENGTH",
    "skip_rows": "SKIP_ROWS",
    "skip_pixels": "SKIP_PIXELS",
    "alignment": "ALIGNMENT",
    "image_height": "IMAGE_HEIGHT",
    "skip_images": "SKIP_IMAGES",
}


# --------------------------------------------------------------------------
# helpers


def _raw():
    from OpenGL.raw.GL.VERSION import GL_1_0, GL_1_2, GL_1_5

    return GL_1_0, GL_1_2, GL_1_5


def _ptr(arr: np.ndarray):
    return ctypes.c_void_p(arr.ctypes.data)


def _geti(pname: int) -> int:
    """Mesa's glGetIntegerv through the raw entry point (any pname)."""
    r0, _, _ = _raw()
    out = np.full(4, -7, dtype=np.int32)
    r0.glGetIntegerv(pname, out)
    return int(out[0])


def _mesa_set(gl, prefix: str, store: PixelStore) -> None:
    for field, suffix in _FIELD_ENUMS.items():
        gl.glPixelStorei(getattr(E, f"GL_{prefix}_{suffix}"), int(getattr(store, field)))
    if prefix == "PACK":
        gl.glPixelStorei(P.GL_PACK_INVERT_MESA, int(store.invert))


def _mesa_reset(gl) -> None:
    _mesa_set(gl, "PACK", PixelStore())
    _mesa_set(gl, "UNPACK", PixelStore())
    for pname, (_direction, field, _kind) in P.PIXEL_STORE_PNAMES.items():
        if field.startswith("compressed"):
            gl.glPixelStorei(pname, 0)


@pytest.fixture
def gl(mesa_clean):
    """Mesa with the pixel store at its defaults before and after."""
    _mesa_reset(mesa_clean)
    yield mesa_clean
    _mesa_reset(mesa_clean)


class _StoreContext:
    """The part of a context the glPixelStore entry points touch.

    Keeps these tests independent of the rest of the package.
    """

    def __init__(self):
        self.error = E.GL_NO_ERROR
        self.error_messages = []
        self.call_log = []
        self.pack = PixelStore()
        self.unpack = PixelStore()

    def record_error(self, code, message):
        self.error_messages.append(message)
        if self.error == E.GL_NO_ERROR:
            self.error = code


@pytest.fixture
def ctx():
    context = _StoreContext()
    make_current(context)
    yield context
    make_current(None)


def _soft_error(context) -> int:
    err, context.error = context.error, E.GL_NO_ERROR
    return err


# (name, internal format, format, type, bytes per pixel, element size,
#  whether Mesa copies with memcpy under SWAP_BYTES: RGBA8 is what
#  GL_RGBA/GL_UNSIGNED_INT_8_8_8_8 describes with its bytes swapped)
FORMATS = [
    ("RGBA8", E.GL_RGBA8, E.GL_RGBA, E.GL_UNSIGNED_BYTE, 4, 1, False),
    ("RGB8", E.GL_RGB8, E.GL_RGB, E.GL_UNSIGNED_BYTE, 3, 1, False),
    ("RGBA16", E.GL_RGBA16, E.GL_RGBA, E.GL_UNSIGNED_SHORT, 8, 2, False),
    ("RGB565", E.GL_RGB565, E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5, 2, 2, False),
    ("R32F", E.GL_R32F, E.GL_RED, E.GL_FLOAT, 4, 4, False),
    ("RGBA8_8888", E.GL_RGBA8, E.GL_RGBA, E.GL_UNSIGNED_INT_8_8_8_8, 4, 4, True),
    ("RGBA8_BGRA_8888REV", E.GL_RGBA8, E.GL_BGRA, E.GL_UNSIGNED_INT_8_8_8_8_REV, 4, 4, False),
]

# (name, target, dims for the pixel store, glTexImage dimensionality)
TARGETS = [
    ("1D", E.GL_TEXTURE_1D, 1, 1),
    ("2D", E.GL_TEXTURE_2D, 2, 2),
    ("1D_ARRAY", E.GL_TEXTURE_1D_ARRAY, 2, 2),
    ("3D", E.GL_TEXTURE_3D, 3, 3),
    ("2D_ARRAY", E.GL_TEXTURE_2D_ARRAY, 3, 3),
]


def _random_size(rng, call_dims):
    w = int(rng.integers(1, 10))
    h = int(rng.integers(1, 6)) if call_dims >= 2 else 1
    d = int(rng.integers(1, 5)) if call_dims == 3 else 1
    return w, h, d


def _random_store(rng, w, h, packing=False, invert=False, bpp=1, elem=1, dims=2, layers=False,
                  memcpy=False) -> PixelStore:
    store = PixelStore(
        swap_bytes=bool(rng.integers(2)),
        lsb_first=bool(rng.integers(2)),  # no effect on non-bitmap types
        alignment=int(rng.choice([1, 2, 4, 8])),
        row_length=int(rng.choice([0, 0, w, w + int(rng.integers(1, 5)),
                                   max(1, w - int(rng.integers(1, w + 1)))])),
        skip_pixels=int(rng.integers(0, 4)),
        skip_rows=int(rng.integers(0, 4)),
        image_height=int(rng.choice([0, 0, h, h + int(rng.integers(1, 4)), max(1, h - 1)])),
        skip_images=int(rng.integers(0, 3)),
    )
    if packing and invert:
        store.invert = 1
        store.skip_rows = 0  # with SKIP_ROWS Mesa would write before the pointer
    slice_h = 1 if layers else h  # Mesa stores a 1D array layer by layer
    if not packing and P.mesa_swap_unpack_broken(store, w, slice_h, bpp, elem, dims, memcpy):
        # Mesa 22.3 reads garbage (or corrupts its heap) here: keep the swap,
        # drop what breaks it (see mesa_swap_unpack_broken).
        store.skip_pixels = store.skip_rows = store.skip_images = 0
        if store.image_height < slice_h:
            store.image_height = 0
        if store.row_length < w:
            store.row_length = 0
        assert not P.mesa_swap_unpack_broken(store, w, slice_h, bpp, elem, dims)
    return store


def _client_buffer(rng, size: int, type: int, swap: bool) -> np.ndarray:
    """Random client bytes; for GL_FLOAT every aligned word is a normal float."""
    if type == E.GL_FLOAT:
        words = rng.uniform(-1000, 1000, size // 4 + 1).astype(np.float32)
        if swap:
            words = words.byteswap()
        return words.view(np.uint8)[:size].copy()
    return rng.integers(0, 256, size, dtype=np.uint8)


def _tex_image(gl, target, call_dims, internal, fmt, type, w, h, d, pointer):
    r0, r2, _ = _raw()
    if call_dims == 1:
        r0.glTexImage1D(target, 0, internal, w, 0, fmt, type, pointer)
    elif call_dims == 2:
        r0.glTexImage2D(target, 0, internal, w, h, 0, fmt, type, pointer)
    else:
        r2.glTexImage3D(target, 0, internal, w, h, d, 0, fmt, type, pointer)


def _get_tex_image(target, fmt, type, out: np.ndarray) -> None:
    r0, _, _ = _raw()
    r0.glGetTexImage(target, 0, fmt, type, _ptr(out))


def _store_dims(target_name, dims, w, h, d, packing):
    """(width, height, depth, dims) for the pixel-store functions.

    Mesa reads a 1D array texture back (texgetimage.c) as ``layers`` images
    of height 1, so PACK_IMAGE_HEIGHT is its layer stride.
    """
    if packing and target_name == "1D_ARRAY":
        return w, 1, h, 2
    return w, h, d, dims


# --------------------------------------------------------------------------
# glPixelStore values and errors

_INT_PARAMS = [-2**31, -5, -1, 0, 1, 2, 3, 4, 5, 7, 8, 9, 16, 255, 256, 257, 1000, 2**31 - 1]
_FLOAT_PARAMS = [0.0, 0.25, 0.49999997, 0.5, 0.75, 1.0, 1.4999999, 1.5, 2.5, 3.5, 3.6, 7.5, 8.4, -0.4,
                 -0.49999997, -0.5, -1.5, 255.5, 256.0, 1e10, 3e9, 2147483520.0, 2147483648.0,
                 4294967296.0, 4296016000.0, 9e18, 1e19, -1e10, 1e-30, float("nan"), float("inf"),
                 float("-inf")]
_BAD_PNAMES = [0, 0x0CF6, 0x0D06, 0x93A4, 0x85B2, E.GL_TEXTURE_2D, E.GL_PIXEL_PACK_BUFFER,
               E.GL_PIXEL_UNPACK_BUFFER_BINDING, 0x9126, 0x912F, 0xFFFF]


def _pname_name(pname):
    for name, value in vars(E).items():
        if value == pname and ("PACK" in name):
            return name
    return "GL_PACK_INVERT_MESA" if pname == P.GL_PACK_INVERT_MESA else hex(pname)


@pytest.mark.parametrize("pname", sorted(P.PIXEL_STORE_PNAMES), ids=_pname_name)
def test_pixel_storei_matches_mesa(gl, ctx, pname):
    for param in _INT_PARAMS:
        gl.glPixelStorei(pname, param)
        mesa = (gl.glGetError(), _geti(pname))
        P.glPixelStorei(pname, param)
        soft = (_soft_error(ctx), P.get_pixel_store(ctx, pname))
        assert soft == mesa, f"glPixelStorei({_pname_name(pname)}, {param})"


@pytest.mark.parametrize("pname", [E.GL_UNPACK_ROW_LENGTH, E.GL_PACK_SKIP_IMAGES, E.GL_UNPACK_ALIGNMENT,
                                   E.GL_PACK_SWAP_BYTES, P.GL_PACK_INVERT_MESA], ids=_pname_name)
def test_pixel_storef_matches_mesa(gl, ctx, pname):
    for param in _FLOAT_PARAMS:
        gl.glPixelStoref(pname, param)
        mesa = (gl.glGetError(), _geti(pname))
        P.glPixelStoref(pname, param)
        soft = (_soft_error(ctx), P.get_pixel_store(ctx, pname))
        assert soft == mesa, f"glPixelStoref({_pname_name(pname)}, {param!r})"


def test_bad_pnames_match_mesa_and_change_nothing(gl, ctx):
    P.glPixelStorei(E.GL_UNPACK_ROW_LENGTH, 3)
    gl.glPixelStorei(E.GL_UNPACK_ROW_LENGTH, 3)
    before = dataclasses.replace(ctx.unpack), dataclasses.replace(ctx.pack)
    for pname in _BAD_PNAMES:
        for call in ("glPixelStorei", "glPixelStoref"):
            getattr(gl, call)(pname, 1)
            mesa_err = gl.glGetError()
            getattr(P, call)(pname, 1)
            assert _soft_error(ctx) == mesa_err == E.GL_INVALID_ENUM, (call, hex(pname))
            assert P.get_pixel_store(ctx, pname) is None
    assert (ctx.unpack, ctx.pack) == before
    for pname in P.PIXEL_STORE_PNAMES:
        assert P.get_pixel_store(ctx, pname) == _geti(pname), _pname_name(pname)


def test_defaults_match_mesa(gl, ctx):
    for pname in P.PIXEL_STORE_PNAMES:
        assert P.get_pixel_store(ctx, pname) == _geti(pname), _pname_name(pname)


def test_invalid_value_changes_nothing(ctx):
    P.glPixelStorei(E.GL_PACK_ALIGNMENT, 2)
    P.glPixelStorei(E.GL_PACK_ALIGNMENT, 3)
    assert _soft_error(ctx) == E.GL_INVALID_VALUE
    assert ctx.pack.alignment == 2
    P.glPixelStorei(E.GL_UNPACK_SKIP_ROWS, -1)
    assert _soft_error(ctx) == E.GL_INVALID_VALUE
    assert ctx.unpack == PixelStore()


def test_storei_argument_conversion(ctx):
    # ctypes GLint conversion, as PyOpenGL passes it: wrap, and refuse floats.
    P.glPixelStorei(E.GL_UNPACK_ROW_LENGTH, 2**32 + 5)
    assert ctx.unpack.row_length == 5
    P.glPixelStorei(E.GL_UNPACK_ROW_LENGTH, np.int64(7))
    assert ctx.unpack.row_length == 7
    with pytest.raises(TypeError):
        P.glPixelStorei(E.GL_UNPACK_ROW_LENGTH, 1.5)
    with pytest.raises(TypeError):
        P.glPixelStoref(E.GL_UNPACK_ROW_LENGTH, "2")
    assert ctx.unpack.row_length == 7 and _soft_error(ctx) == E.GL_NO_ERROR


# --------------------------------------------------------------------------
# unpack addressing


@pytest.mark.parametrize("target_name,target,dims,call_dims", TARGETS, ids=[t[0] for t in TARGETS])
@pytest.mark.parametrize("fmt_name,internal,fmt,type,bpp,elem,memcpy", FORMATS, ids=[f[0] for f in FORMATS])
def test_unpack_matches_mesa(gl, target_name, target, dims, call_dims, fmt_name, internal, fmt, type,
                             bpp, elem, memcpy):
    rng = np.random.default_rng([1, target, type])
    tex = gl.glGenTextures(1)
    gl.glBindTexture(target, tex)
    try:
        for case in range(16):
            w, h, d = _random_size(rng, call_dims)
            store = PixelStore() if case == 0 else _random_store(
                rng, w, h, bpp=bpp, elem=elem, dims=dims, layers=target_name == "1D_ARRAY", memcpy=memcpy)
            need = required_size(store, w, h, d, bpp, elem, dims)
            data = _client_buffer(rng, need + int(rng.integers(0, 9)), type, store.swap_bytes)
            _mesa_set(gl, "UNPACK", store)
            _tex_image(gl, target, call_dims, internal, fmt, type, w, h, d, _ptr(data))
            _mesa_set(gl, "UNPACK", PixelStore())
            _mesa_set(gl, "PACK", PixelStore(alignment=1))
            stored = np.zeros(w * h * d * bpp, dtype=np.uint8)
            _get_tex_image(target, fmt, type, stored)
            assert gl.glGetError() == E.GL_NO_ERROR
            soft = unpack_image(store, data.tobytes(), w, h, d, bpp, elem, dims, type)
            assert soft.shape == (d, h, w * bpp)
            assert soft.tobytes() == stored.tobytes(), f"{w}x{h}x{d} {store}"
    finally:
        gl.glDeleteTextures([tex])


@pytest.mark.parametrize("target_name,target,dims,call_dims", TARGETS, ids=[t[0] for t in TARGETS])
def test_required_size_matches_mesa_pbo_bounds(gl, target_name, target, dims, call_dims):
    """Mesa's PBO bounds check (_mesa_validate_pbo_access) needs exactly required_size bytes."""
    _, _, r15 = _raw()
    rng = np.random.default_rng([2, target])
    tex = gl.glGenTextures(1)
    gl.glBindTexture(target, tex)
    pbo = gl.glGenBuffers(1)
    gl.glBindBuffer(E.GL_PIXEL_UNPACK_BUFFER, pbo)
    try:
        for _ in range(12):
            name, internal, fmt, type, bpp, elem, memcpy = FORMATS[int(rng.integers(len(FORMATS)))]
            w, h, d = _random_size(rng, call_dims)
            store = _random_store(rng, w, h, bpp=bpp, elem=elem, dims=dims,
                                  layers=target_name == "1D_ARRAY", memcpy=memcpy)
            need = required_size(store, w, h, d, bpp, elem, dims)
            _mesa_set(gl, "UNPACK", store)
            for size, error in ((need, E.GL_NO_ERROR), (need - 1, E.GL_INVALID_OPERATION)):
                data = _client_buffer(rng, size, type, store.swap_bytes)
                r15.glBufferData(E.GL_PIXEL_UNPACK_BUFFER, size, _ptr(data), E.GL_STREAM_DRAW)
                _tex_image(gl, target, call_dims, internal, fmt, type, w, h, d, ctypes.c_void_p(0))
                assert gl.glGetError() == error, f"{name} {w}x{h}x{d} {store} size {size} (need {need})"
    finally:
        gl.glBindBuffer(E.GL_PIXEL_UNPACK_BUFFER, 0)
        gl.glDeleteBuffers(1, [pbo])
        gl.glDeleteTextures([tex])


def test_short_buffer_message():
    store = PixelStore()
    with pytest.raises(ValueError, match=r"glTexImage2D: pixel data too short: 1024 bytes needed .*"
                                         r"16x16 GL_RGBA/GL_UNSIGNED_BYTE image.* 1000 given"):
        unpack_image(store, bytes(1000), 16, 16, 1, 4, 1, 2, E.GL_UNSIGNED_BYTE, what="glTexImage2D",
                     pixel_desc="GL_RGBA/GL_UNSIGNED_BYTE")
    # The end of the last pixel, not of the padded last row: 3 RGB pixels
    # and two rows need 12 + 9 bytes (16 + 9 with alignment 8).
    assert required_size(store, 3, 2, 1, 3, 1, 2) == 12 + 9
    assert required_size(PixelStore(alignment=8), 3, 2, 1, 3, 1, 2) == 16 + 9
    tight = unpack_image(PixelStore(alignment=8), bytes(25), 3, 2, 1, 3, 1, 2, E.GL_UNSIGNED_BYTE)
    assert tight.shape == (1, 2, 9)
    with pytest.raises(ValueError, match="25 bytes needed.*24 given"):
        unpack_image(PixelStore(alignment=8), bytes(24), 3, 2, 1, 3, 1, 2, E.GL_UNSIGNED_BYTE)
    assert unpack_image(store, None, 4, 4, 1, 4, 1, 2, E.GL_UNSIGNED_BYTE) is None
    assert unpack_image(store, b"", 0, 4, 1, 4, 1, 2, E.GL_UNSIGNED_BYTE).shape == (1, 4, 0)


def test_skip_images_only_for_3d_and_image_height_for_slices():
    store = PixelStore(skip_images=2, image_height=5, skip_rows=1, row_length=4)
    # dims 2: no SKIP_IMAGES; SKIP_ROWS and ROW_LENGTH apply (also for 1D)
    assert required_size(store, 2, 3, 1, 1, 1, 2) == 4 * 1 + 4 * 2 + 2
    assert required_size(store, 2, 1, 1, 1, 1, 1) == 4 + 2
    assert required_size(store, 2, 3, 2, 1, 1, 3) == 20 * 3 + 4 + 4 * 2 + 2


# --------------------------------------------------------------------------
# pack addressing


@pytest.mark.parametrize("target_name,target,dims,call_dims", TARGETS, ids=[t[0] for t in TARGETS])
@pytest.mark.parametrize("fmt_name,internal,fmt,type,bpp,elem,memcpy", FORMATS, ids=[f[0] for f in FORMATS])
def test_pack_matches_mesa(gl, target_name, target, dims, call_dims, fmt_name, internal, fmt, type, bpp,
                           elem, memcpy):
    rng = np.random.default_rng([3, target, type])
    tex = gl.glGenTextures(1)
    gl.glBindTexture(target, tex)
    try:
        for case in range(16):
            w, h, d = _random_size(rng, call_dims)
            tight = _client_buffer(rng, w * h * d * bpp, type, False)
            _mesa_set(gl, "UNPACK", PixelStore(alignment=1))
            _tex_image(gl, target, call_dims, internal, fmt, type, w, h, d, _ptr(tight))
            pw, ph, pd, pdims = _store_dims(target_name, dims, w, h, d, packing=True)
            store = PixelStore() if case == 0 else _random_store(rng, pw, ph, packing=True,
                                                                 invert=case % 3 == 2)
            need = required_size(store, pw, ph, pd, bpp, elem, pdims)
            sentinel = np.full(need + 16, 0xAB, dtype=np.uint8)
            _mesa_set(gl, "PACK", store)
            _get_tex_image(target, fmt, type, sentinel)
            _mesa_set(gl, "PACK", PixelStore())
            assert gl.glGetError() == E.GL_NO_ERROR
            out = np.full(need + 16, 0xAB, dtype=np.uint8)
            args = (store, tight, pw, ph, pd, bpp, elem, pdims, type)
            # get_tex_memcpy (texgetimage.c) serves only 1D/2D/rect/cube faces
            folded = memcpy and target_name in ("1D", "2D")
            assert pack_image(*args, out=out, swap_folded=folded) is None
            assert out.tobytes() == sentinel.tobytes(), f"{w}x{h}x{d} {store}"
            zeros = np.zeros(need, dtype=np.uint8)
            pack_image(*args, out=zeros, swap_folded=folded)
            assert pack_image(*args, swap_folded=folded) == zeros.tobytes()
    finally:
        gl.glDeleteTextures([tex])


_READ_FORMATS = [
    # (format, type, bytes per pixel, element size, memcpy under SWAP_BYTES from RGBA8)
    (E.GL_RGBA, E.GL_UNSIGNED_BYTE, 4, 1, False),
    (E.GL_RGB, E.GL_UNSIGNED_BYTE, 3, 1, False),
    (E.GL_RGBA, E.GL_UNSIGNED_SHORT, 8, 2, False),
    (E.GL_RGBA, E.GL_UNSIGNED_INT_8_8_8_8, 4, 4, True),
    (E.GL_BGRA, E.GL_UNSIGNED_INT_8_8_8_8_REV, 4, 4, False),
    (E.GL_RGBA, E.GL_FLOAT, 16, 4, False),
]


def test_read_pixels_pack_matches_mesa(gl):
    """glReadPixels from an RGBA8 framebuffer with random pack states."""
    r0, _, _ = _raw()
    rng = np.random.default_rng(6)
    width, height = 7, 5
    tex = gl.glGenTextures(1)
    fbo = gl.glGenFramebuffers(1)
    try:
        gl.glBindTexture(E.GL_TEXTURE_2D, tex)
        colours = rng.integers(0, 256, width * height * 4, dtype=np.uint8)
        _mesa_set(gl, "UNPACK", PixelStore(alignment=1))
        _tex_image(gl, E.GL_TEXTURE_2D, 2, E.GL_RGBA8, E.GL_RGBA, E.GL_UNSIGNED_BYTE, width, height, 1,
                   _ptr(colours))
        gl.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
        gl.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, tex, 0)
        assert gl.glCheckFramebufferStatus(E.GL_FRAMEBUFFER) == E.GL_FRAMEBUFFER_COMPLETE
        gl.glReadBuffer(E.GL_COLOR_ATTACHMENT0)
        for case in range(60):
            fmt, type, bpp, elem, memcpy = _READ_FORMATS[case % len(_READ_FORMATS)]
            x, y = int(rng.integers(0, 3)), int(rng.integers(0, 2))
            w, h = int(rng.integers(1, width - x + 1)), int(rng.integers(1, height - y + 1))
            _mesa_set(gl, "PACK", PixelStore(alignment=1))
            tight = np.zeros(w * h * bpp, dtype=np.uint8)
            r0.glReadPixels(x, y, w, h, fmt, type, _ptr(tight))
            store = _random_store(rng, w, h, packing=True, invert=case % 3 == 0)
            need = required_size(store, w, h, 1, bpp, elem, 2)
            mesa = np.full(need + 16, 0xAB, dtype=np.uint8)
            _mesa_set(gl, "PACK", store)
            r0.glReadPixels(x, y, w, h, fmt, type, _ptr(mesa))
            _mesa_set(gl, "PACK", PixelStore())
            assert gl.glGetError() == E.GL_NO_ERROR
            out = np.full(need + 16, 0xAB, dtype=np.uint8)
            pack_image(store, tight, w, h, 1, bpp, elem, 2, type, out=out, what="glReadPixels",
                       swap_folded=memcpy)
            assert out.tobytes() == mesa.tobytes(), f"0x{type:04X} {w}x{h} {store}"
    finally:
        gl.glBindFramebuffer(E.GL_FRAMEBUFFER, 0)
        gl.glDeleteFramebuffers(1, [fbo])
        gl.glDeleteTextures([tex])


def test_pack_1d_array_layer_stride_is_image_height(gl):
    """Mesa's glGetTexImage of a 1D array: PACK_IMAGE_HEIGHT spaces the layers."""
    tex = gl.glGenTextures(1)
    gl.glBindTexture(E.GL_TEXTURE_1D_ARRAY, tex)
    try:
        tight = np.arange(1, 3 * 2 * 4 + 1, dtype=np.uint8)
        _mesa_set(gl, "UNPACK", PixelStore(alignment=1))
        _tex_image(gl, E.GL_TEXTURE_1D_ARRAY, 2, E.GL_RGBA8, E.GL_RGBA, E.GL_UNSIGNED_BYTE, 3, 2, 1,
                   _ptr(tight))
        store = PixelStore(image_height=3, skip_rows=1, invert=1)
        with pytest.raises(ValueError, match="12 bytes before the start"):
            pack_image(store, tight, 3, 1, 2, 4, 1, 2, E.GL_UNSIGNED_BYTE)
        store.invert = 0
        need = required_size(store, 3, 1, 2, 4, 1, 2)
        assert need == 12 + 36 + 12  # skip one row, layer 1 three rows on
        mesa_out = np.zeros(need, dtype=np.uint8)
        _mesa_set(gl, "PACK", store)
        _get_tex_image(E.GL_TEXTURE_1D_ARRAY, E.GL_RGBA, E.GL_UNSIGNED_BYTE, mesa_out)
        assert pack_image(store, tight, 3, 1, 2, 4, 1, 2, E.GL_UNSIGNED_BYTE) == mesa_out.tobytes()
        assert gl.glGetError() == E.GL_NO_ERROR
    finally:
        gl.glDeleteTextures([tex])


def test_pack_output_checks():
    store = PixelStore(row_length=8)
    tight = np.arange(2 * 2 * 4, dtype=np.uint8)
    need = required_size(store, 2, 2, 1, 4, 1, 2)
    assert need == 32 + 8
    with pytest.raises(ValueError, match="40 bytes needed.*39 given"):
        pack_image(store, tight, 2, 2, 1, 4, 1, 2, E.GL_UNSIGNED_BYTE, out=bytearray(39))
    buf = bytearray(b"\xee" * 40)
    pack_image(store, tight, 2, 2, 1, 4, 1, 2, E.GL_UNSIGNED_BYTE, out=buf)
    assert buf[:8] == bytes(range(8)) and buf[8:32] == b"\xee" * 24 and buf[32:] == bytes(range(8, 16))
    words = np.zeros(10, dtype=np.uint32)  # any dtype: its raw bytes are written
    pack_image(store, tight, 2, 2, 1, 4, 1, 2, E.GL_UNSIGNED_BYTE, out=words)
    assert words.view(np.uint8)[32:40].tolist() == list(range(8, 16))
    read_only = np.zeros(40, np.uint8)
    read_only.setflags(write=False)
    for target in (read_only, bytes(40)):
        with pytest.raises(ValueError, match="read-only"):
            pack_image(store, tight, 2, 2, 1, 4, 1, 2, E.GL_UNSIGNED_BYTE, out=target)
    with pytest.raises(ValueError, match="C-contiguous"):
        pack_image(store, tight, 2, 2, 1, 4, 1, 2, E.GL_UNSIGNED_BYTE, out=np.zeros(80, np.uint8)[::2])
    with pytest.raises(ValueError, match="tight bytes"):
        pack_image(store, tight[:-1], 2, 2, 1, 4, 1, 2, E.GL_UNSIGNED_BYTE)


def test_swap_bytes_unit():
    store = PixelStore(swap_bytes=True)
    data = bytes(range(8))
    swapped4, swapped2 = bytes([3, 2, 1, 0, 7, 6, 5, 4]), bytes([1, 0, 3, 2, 5, 4, 7, 6])
    assert unpack_image(store, data, 2, 1, 1, 4, 4, 2, E.GL_FLOAT).tobytes() == swapped4
    assert unpack_image(store, data, 2, 1, 1, 4, 2, 2, E.GL_UNSIGNED_SHORT).tobytes() == swapped2
    assert unpack_image(store, data, 2, 1, 1, 4, 1, 2, E.GL_UNSIGNED_BYTE).tobytes() == data
    assert pack_image(store, np.frombuffer(data, np.uint8), 2, 1, 1, 4, 4, 2, E.GL_FLOAT) == swapped4


# --------------------------------------------------------------------------
# bitmaps (glPolygonStipple / glGetPolygonStipple)


def _random_bitmap_store(rng) -> PixelStore:
    return PixelStore(
        swap_bytes=bool(rng.integers(2)),  # no effect on bitmaps
        lsb_first=bool(rng.integers(2)),
        alignment=int(rng.choice([1, 2, 4, 8])),
        row_length=int(rng.choice([0, 0, 32, int(rng.integers(33, 50))])),
        skip_pixels=int(rng.integers(0, 17)),
        skip_rows=int(rng.integers(0, 4)),
        image_height=int(rng.choice([0, 40])),
        skip_images=int(rng.integers(0, 3)),
    )


def test_bitmap_unpack_matches_mesa_polygon_stipple(gl):
    r0, _, _ = _raw()
    rng = np.random.default_rng(4)
    for case in range(60):
        store = PixelStore() if case == 0 else _random_bitmap_store(rng)
        need = required_size(store, 32, 32, 1, 1, 1, 2, type=E.GL_BITMAP)
        data = rng.integers(0, 256, need + int(rng.integers(0, 4)), dtype=np.uint8)
        _mesa_set(gl, "UNPACK", store)
        r0.glPolygonStipple(_ptr(data))
        _mesa_set(gl, "UNPACK", PixelStore())
        mesa = np.zeros(128, dtype=np.uint8)
        r0.glGetPolygonStipple(_ptr(mesa))  # default pack state: 4 bytes a row, MSB first
        assert gl.glGetError() == E.GL_NO_ERROR
        bits = unpack_image(store, data, 32, 32, 1, 1, 1, 2, E.GL_BITMAP)
        assert bits.shape == (1, 32, 32) and set(np.unique(bits)) <= {0, 1}
        assert np.packbits(bits.reshape(32, 32), axis=-1).tobytes() == mesa.tobytes(), store
        with pytest.raises(ValueError, match="too short"):
            unpack_image(store, data[:need - 1], 32, 32, 1, 1, 1, 2, E.GL_BITMAP)


def test_bitmap_pack_matches_mesa_polygon_stipple(gl):
    r0, _, _ = _raw()
    rng = np.random.default_rng(5)
    for case in range(60):
        pattern = rng.integers(0, 256, 128, dtype=np.uint8)
        _mesa_set(gl, "UNPACK", PixelStore())
        r0.glPolygonStipple(_ptr(pattern))
        store = PixelStore() if case == 0 else _random_bitmap_store(rng)
        store.invert = int(rng.integers(2))  # not applied to bitmaps
        need = required_size(store, 32, 32, 1, 1, 1, 2, type=E.GL_BITMAP, packing=True)
        mesa = np.full(need + 8, 0xAB, dtype=np.uint8)
        _mesa_set(gl, "PACK", store)
        r0.glGetPolygonStipple(_ptr(mesa))
        _mesa_set(gl, "PACK", PixelStore())
        assert gl.glGetError() == E.GL_NO_ERROR
        bits = np.unpackbits(pattern).reshape(1, 32, 32)
        out = np.full(need + 8, 0xAB, dtype=np.uint8)
        pack_image(store, bits, 32, 32, 1, 1, 1, 2, E.GL_BITMAP, out=out)
        assert out.tobytes() == mesa.tobytes(), store
        assert len(pack_image(store, bits, 32, 32, 1, 1, 1, 2, E.GL_BITMAP)) == need


# --------------------------------------------------------------------------
# client data, against PyOpenGL's own conversion


def _pyopengl_upload(gl, internal, fmt, type, w, data, read_type, nbytes):
    """glTexImage2D through PyOpenGL's wrapper (its conversion), read back raw."""
    tex = gl.glGenTextures(1)
    gl.glBindTexture(E.GL_TEXTURE_2D, tex)
    try:
        gl.glTexImage2D(E.GL_TEXTURE_2D, 0, internal, w, 1, 0, fmt, type, data)
        _mesa_set(gl, "PACK", PixelStore(alignment=1))
        out = np.zeros(nbytes, dtype=np.uint8)
        _get_tex_image(E.GL_TEXTURE_2D, fmt, read_type, out)
        assert gl.glGetError() == E.GL_NO_ERROR
        return out.tobytes()
    finally:
        gl.glDeleteTextures([tex])


_PYOPENGL_CASES = [
    # (id, data, internal, format, type, width, bytes)
    ("u8", np.arange(8, dtype=np.uint8), E.GL_RGBA8, E.GL_RGBA, E.GL_UNSIGNED_BYTE, 2, 8),
    ("f64_as_u8", np.array([1.0, 2.0, 3.0, 300.0, 255.0, 0.0, 7.9, 8.0]), E.GL_RGBA8, E.GL_RGBA,
     E.GL_UNSIGNED_BYTE, 2, 8),
    ("u16_as_u8", np.array([1, 2, 0x1234, 0xFFFF, 5, 6, 7, 8], np.uint16), E.GL_RGBA8, E.GL_RGBA,
     E.GL_UNSIGNED_BYTE, 2, 8),
    ("i64_2d", np.array([[1, 2, 3, 4], [5, 6, 7, 8]], np.int64), E.GL_RGBA8, E.GL_RGBA, E.GL_UNSIGNED_BYTE,
     2, 8),
    ("noncontig", np.arange(16, dtype=np.uint8)[::2], E.GL_RGBA8, E.GL_RGBA, E.GL_UNSIGNED_BYTE, 2, 8),
    ("fortran", np.asfortranarray(np.arange(8, dtype=np.uint8).reshape(2, 4)), E.GL_RGBA8, E.GL_RGBA,
     E.GL_UNSIGNED_BYTE, 2, 8),
    ("big_endian_u16", np.arange(0x0102, 0x0102 + 8, dtype=">u2"), E.GL_RGBA16, E.GL_RGBA,
     E.GL_UNSIGNED_SHORT, 2, 16),
    ("big_endian_noncontig", np.arange(0x0102, 0x0102 + 16, dtype=">u2")[::2], E.GL_RGBA16, E.GL_RGBA,
     E.GL_UNSIGNED_SHORT, 2, 16),
    ("u16_as_half", np.array([1, 2, 15360, 0x3800], np.uint16), E.GL_RGBA16F, E.GL_RGBA,
     E.GL_HALF_FLOAT, 1, 8),
    ("f16", np.array([1.5, -2, 0.25, 65504], np.float16), E.GL_RGBA16F, E.GL_RGBA, E.GL_HALF_FLOAT, 1, 8),
    ("f32_as_float", np.array([0.5, 1.25, -3.0, 1e-3], np.float32), E.GL_RGBA32F, E.GL_RGBA, E.GL_FLOAT, 1,
     16),
    ("i32_as_float", np.array([1, 2, 3, -4], np.int32), E.GL_RGBA32F, E.GL_RGBA, E.GL_FLOAT, 1, 16),
    ("list_u8_wrap", [[1, 2, 3, 260], [255, 0, 9, 10]], E.GL_RGBA8, E.GL_RGBA, E.GL_UNSIGNED_BYTE, 2, 8),
    ("list_float", [0.5, 1.25, -3.0, 2.0], E.GL_RGBA32F, E.GL_RGBA, E.GL_FLOAT, 1, 16),
    ("list_565", [0xF800, 0x07E0], E.GL_RGB565, E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5, 2, 4),
    ("list_u16", [1, 2, 3, 65535], E.GL_RGBA16, E.GL_RGBA, E.GL_UNSIGNED_SHORT, 1, 8),
    ("bytearray", bytearray(range(10, 18)), E.GL_RGBA8, E.GL_RGBA, E.GL_UNSIGNED_BYTE, 2, 8),
    ("memoryview", memoryview(bytes(range(20, 28))), E.GL_RGBA8, E.GL_RGBA, E.GL_UNSIGNED_BYTE, 2, 8),
]


@pytest.mark.parametrize("case", _PYOPENGL_CASES, ids=[c[0] for c in _PYOPENGL_CASES])
def test_client_bytes_matches_pyopengl(gl, case):
    _id, data, internal, fmt, type, w, nbytes = case
    mesa = _pyopengl_upload(gl, internal, fmt, type, w, data, type, nbytes)
    assert client_bytes(data, type)[:nbytes].tobytes() == mesa


def test_client_bytes_forms():
    assert client_bytes(None, E.GL_UNSIGNED_BYTE) is None
    assert client_bytes(b"\x01\x02", E.GL_FLOAT).tolist() == [1, 2]
    assert client_bytes(7, E.GL_UNSIGNED_BYTE).tolist() == [7]
    assert client_bytes(1.5, E.GL_FLOAT).tobytes() == np.float32(1.5).tobytes()
    raw = np.array([1.0], np.float64)
    assert client_bytes(raw, E.GL_UNSIGNED_BYTE, raw_arrays=True).tobytes() == raw.tobytes()
    # lists of half floats are raw 16-bit patterns
    assert client_bytes([0x3C00, 1], E.GL_HALF_FLOAT).tobytes() == np.array([0x3C00, 1], np.uint16).tobytes()
    assert client_bytes([0xFFFFFF01], E.GL_UNSIGNED_INT_24_8).tobytes() == np.uint32(0xFFFFFF01).tobytes()
    pair = client_bytes([[0.5, 3]], E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV).tobytes()
    assert pair == np.float32(0.5).tobytes() + np.uint32(3).tobytes()
    with pytest.raises(ValueError):
        client_bytes([0.5, 3, 4], E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV)
    # no PyOpenGL array type: arrays pass raw
    z = np.array([1.0, 2.0], np.float64)
    assert client_bytes(z, E.GL_UNSIGNED_INT_24_8).tobytes() == z.tobytes()
    with pytest.raises(TypeError):
        client_bytes([1.5], E.GL_UNSIGNED_BYTE)
    with pytest.raises(TypeError):
        client_bytes(object(), E.GL_UNSIGNED_BYTE)
    import array

    assert client_bytes(array.array("H", [1, 2]), E.GL_UNSIGNED_BYTE).tolist() == [1, 0, 2, 0]
    mv = memoryview(bytes(range(12)))[::2]
    assert client_bytes(mv, E.GL_UNSIGNED_BYTE).tolist() == [0, 2, 4, 6, 8, 10]
    mv2 = memoryview(np.arange(6, dtype=np.uint16).reshape(2, 3))
    assert client_bytes(mv2, E.GL_UNSIGNED_BYTE).tobytes() == np.arange(6, dtype=np.uint16).tobytes()
