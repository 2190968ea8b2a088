"""pygl_soft.io: netpbm read/write, Pillow formats, Image.for_gl, checkerboards."""
import sys
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pygl_soft.core.enums import (
    GL_FLOAT,
    GL_LUMINANCE,
    GL_LUMINANCE_ALPHA,
    GL_RGB,
    GL_RGBA,
    GL_UNSIGNED_BYTE,
    GL_UNSIGNED_SHORT,
)
from pygl_soft.io import (
    Image,
    ImageFileError,
    checkerboard,
    decode_netpbm,
    decode_netpbm_all,
    encode_netpbm,
    read_image,
    read_netpbm,
    read_netpbm_all,
    red_book_check_image,
    write_netpbm,
)

from PIL import Image as PIL  # Pillow is in the test extra


def _rand(shape, maxval, seed=0):
    dtype = np.uint8 if maxval < 256 else np.uint16
    return np.random.default_rng(seed).integers(0, maxval + 1, shape).astype(dtype)


def _write(tmp_path, data: bytes, name="x.pnm"):
    p = tmp_path / name
    p.write_bytes(data)
    return p


def _error(tmp_path, data: bytes, *words):
    """Read ``data`` from a file; assert ImageFileError naming file and words."""
    p = _write(tmp_path, data, "bad.pnm")
    with pytest.raises(ImageFileError) as info:
        read_netpbm(p)
    msg = str(info.value)
    assert str(p) in msg
    for w in words:
        assert w in msg, msg
    return msg


# --- round trips -------------------------------------------------------------

CASES = [("P1", 1), ("P4", 1)] + [
    (m, v) for m in ("P2", "P3", "P5", "P6") for v in (1, 255, 256, 65535)
]


@pytest.mark.parametrize("magic,maxval", CASES)
def test_round_trip(tmp_path, magic, maxval):
    channels = 3 if magic in ("P3", "P6") else 1
    binary = magic in ("P4", "P5", "P6")
    a = _rand((5, 11, channels), maxval, seed=maxval)
    p = tmp_path / "rt.pnm"
    write_netpbm(p, a, binary=binary, maxval=maxval, pbm=magic in ("P1", "P4"))
    assert p.read_bytes()[:2] == magic.encode()
    img = read_netpbm(p)
    assert img.format == magic and img.maxval == maxval and img.source == str(p)
    assert img.pixels.dtype == (np.uint8 if maxval < 256 else np.uint16)
    assert img.pixels.shape == (5, 11, channels)
    np.testing.assert_array_equal(img.pixels, a)
    assert read_image(p).format == magic  # dispatch by magic


def test_binary_layouts():
    # 16-bit samples are big-endian; 8-bit when maxval < 256.
    a = np.array([[0x0102, 0xFFFE]], dtype=np.uint16)
    assert encode_netpbm(a, maxval=65535) == b"P5\n2 1\n65535\n\x01\x02\xff\xfe"
    assert encode_netpbm(a.astype(np.uint8) % 2, maxval=255) == b"P5\n2 1\n255\n\x00\x00"
    # P4: MSB first, 1 = black, rows padded to whole bytes.
    data = b"P4\n10 2\n" + bytes([0b10000000, 0b01000000, 0xFF, 0b11000000])
    px = decode_netpbm(data).pixels[..., 0]
    np.testing.assert_array_equal(px[0], [0, 1, 1, 1, 1, 1, 1, 1, 1, 0])
    np.testing.assert_array_equal(px[1], [0] * 10)
    assert encode_netpbm(px, pbm=True) == data
    # Padding bits written as 0.
    assert encode_netpbm(np.ones((1, 3), np.uint8), pbm=True) == b"P4\n3 1\n\x00"


def test_plain_lines_at_most_70_chars():
    a = _rand((3, 40, 3), 65535)
    text = encode_netpbm(a, binary=False)
    assert max(len(line) for line in text.split(b"\n")) <= 70
    ones = encode_netpbm(np.zeros((2, 150), np.uint8), binary=False, pbm=True)
    assert ones.split(b"\n")[2:4] == [b"1" * 70, b"1" * 70]


def test_pbm_is_grey_sense():
    # P1 "1" is black: read as grey 0 with maxval 1; for_gl gives 0 / 255.
    img = decode_netpbm(b"P1\n2 1\n1 0\n")
    np.testing.assert_array_equal(img.pixels[..., 0], [[0, 1]])
    assert img.maxval == 1
    np.testing.assert_array_equal(img.for_gl()[4][..., 0], [[0, 255]])


# --- comments and whitespace ------------------------------------------------------


def test_comments_everywhere_in_header():
    header = b"P5#m\n#a\n\t3#w\n\r\x0b\x0c2 # h\n#\n255#last: the comment is the delimiter\n"
    data = header + bytes(range(6))
    img = decode_netpbm(data)
    np.testing.assert_array_equal(img.pixels[..., 0], [[0, 1, 2], [3, 4, 5]])


def test_comment_splits_a_token_like_pm_getc():
    # libnetpbm pm_getc reads a comment as its closing newline: "1#x\n2" is 1, 2.
    img = decode_netpbm(b"P2\n1#x\n2 9\n4 5\n")
    assert img.pixels.shape == (2, 1, 1)
    np.testing.assert_array_equal(img.pixels[..., 0], [[4], [5]])


def test_cr_line_endings_and_raster_comments():
    data = b"P3\r# c\r2 1\r65535\r1 2 3 # one pixel\r#\r 65535\t0#x\r7"
    img = decode_netpbm(data)
    np.testing.assert_array_equal(img.pixels, [[[1, 2, 3], [65535, 0, 7]]])


def test_p1_unseparated_digits_and_comments():
    img = decode_netpbm(b"P1 4 2\n01#1111\n10 0\n1 01")
    np.testing.assert_array_equal(img.pixels[..., 0], [[1, 0, 0, 1], [1, 0, 1, 0]])


def test_binary_raster_may_begin_with_whitespace_byte():
    # Exactly one delimiter after maxval: the raster's first byte may be "\n".
    img = decode_netpbm(b"P5 2 1 255\n\n\x20")
    np.testing.assert_array_equal(img.pixels[..., 0], [[10, 32]])


def test_long_plain_raster_with_long_comment(tmp_path):
    # The plain scanner works in growing windows: a long comment and many
    # samples must not confuse it.
    a = _rand((40, 50, 3), 65535, seed=3)
    body = encode_netpbm(a, binary=False)
    head, raster = body.split(b"65535\n", 1)
    data = head + b"65535\n# " + b"x" * 20000 + b"\n" + raster
    np.testing.assert_array_equal(decode_netpbm(data).pixels, a)


# --- several images ---------------------------------------------------------------


def test_multiple_images(tmp_path):
    a, b, c = _rand((2, 3, 3), 255, 1), _rand((4, 2, 1), 300, 2), _rand((3, 9, 1), 1, 3)
    data = (
        encode_netpbm(a, binary=True)
        + encode_netpbm(b, binary=False, maxval=300)
        + b"\n# between\n"
        + encode_netpbm(c, binary=False, pbm=True)
        + encode_netpbm(c, pbm=True)
        + b"\n\n# trailing comment"
    )
    p = _write(tmp_path, data)
    first = read_netpbm(p)
    np.testing.assert_array_equal(first.pixels, a)
    images = read_netpbm_all(p)
    assert [im.format for im in images] == ["P6", "P2", "P1", "P4"]
    for im, want in zip(images, (a, b, c, c)):
        np.testing.assert_array_equal(im.pixels, want)


def test_multiple_images_junk_after_last(tmp_path):
    data = encode_netpbm(_rand((2, 2, 1), 255)) + b"garbage"
    assert decode_netpbm(data).pixels.shape == (2, 2, 1)  # first image only: fine
    with pytest.raises(ImageFileError, match=r"wrong magic number b'ga' \(image 2, at byte 15\)"):
        read_netpbm_all(_write(tmp_path, data))


def test_multiple_images_second_truncated(tmp_path):
    data = encode_netpbm(_rand((2, 2, 3), 255)) + b"P6 2 2 255\n\x00\x00"
    with pytest.raises(ImageFileError, match=r"truncated raster \(image 2"):
        read_netpbm_all(_write(tmp_path, data))


# --- errors -----------------------------------------------------------------------


def test_error_wrong_magic(tmp_path):
    _error(tmp_path, b"P9 1 1 255\n\x00", "wrong magic number", "P1..P6")
    _error(tmp_path, b"P7\nWIDTH 1\n", "PAM is not supported")
    _error(tmp_path, b"\x89PNG\r\n", "wrong magic number")


def test_error_empty_file(tmp_path):
    _error(tmp_path, b"", "truncated header", "no magic")


@pytest.mark.parametrize(
    "data,what",
    [
        (b"P6", "before width"),
        (b"P6 12", "after width"),
        (b"P6 1 1", "after height"),
        (b"P6 1 1 ", "before maxval"),
        (b"P6 1 1 255", "after maxval"),
        (b"P2 1 1 # never closed", "comment runs to end of file"),
        (b"P5 1 1 255# never closed", "comment after maxval runs to end of file"),
    ],
)
def test_error_truncated_header(tmp_path, data, what):
    _error(tmp_path, data, "truncated header", what)


@pytest.mark.parametrize(
    "data",
    [
        b"P6 2 2 255\n" + b"\x00" * 11,
        b"P5 2 2 256\n" + b"\x00" * 7,
        b"P4 9 2\n\x00\x00\x00",
        b"P2 2 2 255\n1 2 3\n",
        b"P3 1 1 255\n1 2 # 3\n",
        b"P1 3 1\n0 1 ",
        b"P1 3 1\n0 1 #1\n",
    ],
)
def test_error_truncated_raster(tmp_path, data):
    _error(tmp_path, data, "truncated raster")


def test_error_maxval_out_of_range(tmp_path):
    _error(tmp_path, b"P5 1 1 0\n\x00", "maxval 0 is out of range 1..65535")
    _error(tmp_path, b"P5 1 1 65536\n\x00\x00", "maxval 65536 is out of range")


def test_error_non_numeric_header(tmp_path):
    _error(tmp_path, b"P5 abc 1 255\n\x00", "non-numeric token 'abc' for width")
    _error(tmp_path, b"P5 1 1 25x5\n\x00", "non-numeric token '25x5' for maxval")
    _error(tmp_path, b"P5 1 1.5 255\n\x00", "non-numeric token '1.5' for height")


def test_error_non_numeric_raster(tmp_path):
    _error(tmp_path, b"P2 2 1 255\n1 x\n", "non-numeric token 'x' in plain raster at byte 13")
    _error(tmp_path, b"P2 2 1 255\n1 2x\n", "non-numeric token")
    _error(tmp_path, b"P1 2 1\n0 2\n", "invalid character b'2' in plain PBM raster")


def test_error_negative_numbers(tmp_path):
    _error(tmp_path, b"P5 -1 1 255\n\x00", "negative number '-1' for width")
    _error(tmp_path, b"P2 2 1 255\n1 -2\n", "negative number '-2' in plain raster")


@pytest.mark.parametrize(
    "data,where",
    [
        (b"P5 2 1 200\n\x05\xc9", "sample value 201 exceeds maxval 200 at row 0, column 1"),
        (b"P5 1 2 1000\n\x00\x01\x03\xe9", "value 1001 exceeds maxval 1000 at row 1, column 0"),
        (b"P6 1 1 1\n\x01\x01\x02", "value 2 exceeds maxval 1 at row 0, column 0, channel 2"),
        (b"P2 1 1 7\n8\n", "sample value 8 exceeds maxval 7"),
        (b"P3 1 1 65534\n0 0 65535\n", "sample value 65535 exceeds maxval 65534"),
        (b"P2 1 1 65535\n99999999999999999999\n", "value '99999999999999999999' exceeds"),
        (
            b"P2 2 1 65535\n0000000000000000000000012 0000100000\n",
            "value '0000100000' exceeds maxval 65535 at row 0, column 1",
        ),
    ],
)
def test_error_sample_above_maxval(tmp_path, data, where):
    _error(tmp_path, data, where)


def test_error_empty_size(tmp_path):
    _error(tmp_path, b"P5 0 1 255\n", "image size 0x1 is empty")
    _error(tmp_path, b"P4 1 0\n", "image size 1x0 is empty")


def test_error_absurd_size_checked_before_allocating(tmp_path, monkeypatch):
    # Sizes over 2**31 bytes of raster are refused from the header alone.
    _error(tmp_path, b"P6 65536 16384 65535\n\x00", "exceeds 2147483648 bytes")
    _error(tmp_path, b"P5 99999999999999999999999 1 255\n", "absurdly large")
    # A size that fits the limit but not the file: refused before numpy
    # allocates (frombuffer is never reached).
    import pygl_soft.io.netpbm as nb

    def boom(*a, **k):
        raise AssertionError("allocated")

    monkeypatch.setattr(nb.np, "frombuffer", boom)
    _error(tmp_path, b"P6 20000 20000 255\n\x00\x00", "truncated raster", "needs 1200000000 bytes")
    _error(tmp_path, b"P3 20000 20000 255\n1 2 3", "truncated raster", "at least 2399999999")


def test_nothing_half_loaded(tmp_path):
    # read_netpbm_all returns every image or raises: no partial list.
    data = encode_netpbm(_rand((1, 1, 1), 255)) + b"P5 1 1 255\n"
    with pytest.raises(ImageFileError):
        read_netpbm_all(_write(tmp_path, data))


def test_image_file_error_is_value_error():
    err = ImageFileError("f.ppm", "bad")
    assert isinstance(err, ValueError) and str(err) == "f.ppm: bad"
    assert err.source == "f.ppm" and err.problem == "bad"


# --- writing errors ---------------------------------------------------------------


@pytest.mark.parametrize(
    "array,kw,match",
    [
        (np.zeros((2, 2, 4), np.uint8), {}, "shape"),
        (np.zeros((2, 2, 2), np.uint8), {}, "shape"),
        (np.zeros(5, np.uint8), {}, "shape"),
        (np.zeros((0, 3), np.uint8), {}, "empty"),
        (np.zeros((2, 2), np.float32), {}, "integers"),
        (np.full((2, 2), 256, np.uint16), {"maxval": 255}, "exceeds maxval 255"),
        (np.full((2, 2), 2, np.uint8), {"maxval": 1}, "exceeds maxval 1"),
        (np.full((2, 2), -1, np.int32), {}, "negative"),
        (np.zeros((2, 2), np.uint8), {"maxval": 0}, "out of range"),
        (np.zeros((2, 2), np.uint8), {"maxval": 65536}, "out of range"),
        (np.zeros((2, 2), np.uint8), {"maxval": 2.0}, "integer"),
        (np.zeros((2, 2), np.uint8), {"pbm": True, "maxval": 255}, "maxval 1"),
        (np.zeros((2, 2, 3), np.uint8), {"pbm": True}, "one channel"),
        (np.full((2, 2), 2, np.uint8), {"pbm": True}, "exceeds maxval 1"),
    ],
)
def test_write_rejects(tmp_path, array, kw, match):
    p = tmp_path / "out.pgm"
    with pytest.raises(ValueError, match=match):
        write_netpbm(p, array, **kw)
    assert not p.exists()  # validated before anything is written


def test_write_defaults_and_comment(tmp_path):
    assert encode_netpbm(np.zeros((1, 1), np.uint8)).startswith(b"P5\n1 1\n255\n")
    assert encode_netpbm(np.zeros((1, 1), np.uint16)).startswith(b"P5\n1 1\n65535\n")
    assert encode_netpbm(np.zeros((1, 1), bool), pbm=True).startswith(b"P4\n1 1\n")
    assert encode_netpbm(np.ones((1, 1), bool)) == b"P5\n1 1\n1\n\x01"
    data = encode_netpbm(np.zeros((1, 1, 3), np.uint8), comment="made by\ntest")
    assert data.startswith(b"P6\n# made by\n# test\n1 1\n255\n")
    img = decode_netpbm(encode_netpbm(np.full((1, 1), 7, np.uint8), maxval=9))
    assert encode_netpbm(img).startswith(b"P5\n1 1\n9\n")  # an Image keeps its maxval


# --- hypothesis round trip ------------------------------------------------------------


@settings(derandomize=True, max_examples=30, deadline=None)
@given(
    height=st.integers(1, 6),
    width=st.integers(1, 20),
    kind=st.sampled_from(["pbm", "grey", "rgb"]),
    binary=st.booleans(),
    maxval=st.sampled_from([1, 2, 7, 255, 256, 1000, 65535]),
    seed=st.integers(0, 2**16),
    comment=st.one_of(st.none(), st.text("ab #\n\r", max_size=8)),
)
def test_round_trip_property(height, width, kind, binary, maxval, seed, comment):
    if kind == "pbm":
        maxval = 1
    channels = 3 if kind == "rgb" else 1
    a = _rand((height, width, channels), maxval, seed)
    data = encode_netpbm(a, binary=binary, maxval=maxval, comment=comment, pbm=kind == "pbm")
    img = decode_netpbm(data)
    assert img.maxval == maxval
    np.testing.assert_array_equal(img.pixels, a)
    assert len(decode_netpbm_all(data + data)) == 2


# --- Pillow formats -------------------------------------------------------------------


def _pil_save(tmp_path, array, mode, name, **kw):
    im = PIL.fromarray(array, mode) if mode else PIL.fromarray(array)
    p = tmp_path / name
    im.save(p, **kw)
    return p


@pytest.mark.parametrize(
    "shape,ext",
    [((5, 7), "png"), ((5, 7, 2), "png"), ((5, 7, 3), "png"), ((5, 7, 4), "png"),
     ((5, 7, 3), "bmp"), ((5, 7), "bmp"),  # (Pillow drops alpha on 32-bit BMP)
     ((5, 7, 3), "tiff"), ((5, 7, 4), "tiff"), ((5, 7, 2), "tiff")],
)
def test_pillow_lossless_8bit(tmp_path, shape, ext):
    a = _rand(shape, 255, seed=len(shape) * 10 + len(ext))
    p = _pil_save(tmp_path, a, None, f"img.{ext}")
    img = read_image(p)
    assert img.format == {"png": "PNG", "bmp": "BMP", "tiff": "TIFF"}[ext]
    assert img.maxval == 255 and img.pixels.dtype == np.uint8
    np.testing.assert_array_equal(img.pixels, a.reshape(5, 7, -1))


def test_pillow_16bit_png_and_tiff(tmp_path):
    a = _rand((4, 6), 65535, seed=9)
    for ext in ("png", "tiff"):
        img = read_image(_pil_save(tmp_path, a, None, f"g16.{ext}"))
        assert img.pixels.dtype == np.uint16 and img.maxval == 65535
        np.testing.assert_array_equal(img.pixels[..., 0], a)
        w, h, fmt, typ, data = img.for_gl()
        assert (fmt, typ) == (GL_LUMINANCE, GL_UNSIGNED_SHORT)
        assert data.dtype.isnative


def test_pillow_modes_1_p_i_f(tmp_path):
    bits = _rand((3, 10), 1, seed=4).astype(bool)
    img = read_image(_pil_save(tmp_path, bits, None, "bits.png"))
    assert img.maxval == 1
    np.testing.assert_array_equal(img.pixels[..., 0], bits)

    pal = PIL.fromarray(_rand((3, 4), 3, seed=5)).convert("P")
    pal.putpalette([10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120])
    pal.save(tmp_path / "p.png")
    img = read_image(tmp_path / "p.png")
    assert img.channels == 3
    np.testing.assert_array_equal(img.pixels, np.asarray(pal.convert("RGB")))
    pal.save(tmp_path / "pt.png", transparency=1)
    img = read_image(tmp_path / "pt.png")
    assert img.channels == 4
    want = np.asarray(PIL.open(tmp_path / "pt.png").convert("RGBA"))
    np.testing.assert_array_equal(img.pixels, want)
    assert set(img.pixels[..., 3].ravel()) <= {0, 255}

    ints = np.array([[0, 70000]], np.int32)
    with pytest.raises(ImageFileError, match="do not fit 0..65535"):
        read_image(_pil_save(tmp_path, ints, None, "i.tiff"))
    img = read_image(_pil_save(tmp_path, ints // 2, None, "i2.tiff"))
    assert img.pixels.dtype == np.uint16
    np.testing.assert_array_equal(img.pixels[..., 0], [[0, 35000]])

    f = np.array([[0.25, -1.5]], np.float32)
    img = read_image(_pil_save(tmp_path, f, None, "f.tiff"))
    assert img.pixels.dtype == np.float32 and img.maxval == 1.0
    assert img.for_gl()[2:4] == (GL_LUMINANCE, GL_FLOAT)
    np.testing.assert_array_equal(img.pixels[..., 0], f)


@pytest.mark.parametrize("shape", [(8, 12, 3), (8, 12)])
def test_pillow_jpeg_matches_pillow_decode(tmp_path, shape):
    a = _rand(shape, 255, seed=11)
    p = _pil_save(tmp_path, a, None, "j.jpg", quality=80)
    img = read_image(p)
    assert img.format == "JPEG"
    np.testing.assert_array_equal(img.pixels, np.asarray(PIL.open(p)).reshape(8, 12, -1))


def test_pillow_not_an_image(tmp_path):
    p = _write(tmp_path, b"this is not an image at all", "x.png")
    with pytest.raises(ImageFileError, match="not an image file") as info:
        read_image(p)
    assert str(p) in str(info.value)
    assert type(info.value.__cause__).__name__ == "UnidentifiedImageError"
    with pytest.raises(ImageFileError, match="not an image file"):
        read_image(_write(tmp_path, b"", "empty.bin"))


def test_pillow_truncated_png(tmp_path):
    p = _pil_save(tmp_path, _rand((40, 40, 3), 255), None, "t.png")
    data = p.read_bytes()
    p.write_bytes(data[: len(data) // 2])
    with pytest.raises(ImageFileError, match="cannot decode") as info:
        read_image(p)
    assert str(p) in str(info.value)


def test_missing_file_is_os_error(tmp_path):
    with pytest.raises(FileNotFoundError):
        read_image(tmp_path / "nope.png")


def test_pillow_missing_gives_install_hint(tmp_path, monkeypatch):
    ppm = tmp_path / "ok.ppm"
    write_netpbm(ppm, np.zeros((1, 1, 3), np.uint8))
    png = _pil_save(tmp_path, np.zeros((1, 1), np.uint8), None, "ok.png")
    monkeypatch.setitem(sys.modules, "PIL", None)
    monkeypatch.setitem(sys.modules, "PIL.Image", None)
    with pytest.raises(ImportError, match=r"pip install pygl-soft\[images\]"):
        read_image(png)
    assert read_image(ppm).format == "P6"  # netpbm needs no Pillow


# --- Image and for_gl --------------------------------------------------------------------


@pytest.mark.parametrize(
    "channels,fmt", [(1, GL_LUMINANCE), (2, GL_LUMINANCE_ALPHA), (3, GL_RGB), (4, GL_RGBA)]
)
def test_for_gl_flip_and_format(channels, fmt):
    a = _rand((3, 5, channels), 255, seed=channels)
    img = Image(a, 255)
    w, h, f, t, data = img.for_gl()
    assert (w, h, f, t) == (5, 3, fmt, GL_UNSIGNED_BYTE)
    np.testing.assert_array_equal(data, a[::-1])  # file's bottom row first
    np.testing.assert_array_equal(img.rows_bottom_to_top, a[::-1])
    assert data.flags.c_contiguous and data.flags.writeable
    w, h, f, t, top = img.for_gl(flipped=False)
    np.testing.assert_array_equal(top, a)
    np.testing.assert_array_equal(img.rows_top_to_bottom, a)
    assert top.flags.c_contiguous and top.flags.writeable


def test_for_gl_16bit_native():
    a = _rand((2, 3, 3), 65535, seed=2)
    w, h, f, t, data = Image(a, 65535).for_gl()
    assert (f, t) == (GL_RGB, GL_UNSIGNED_SHORT)
    assert data.dtype == np.dtype(np.uint16) and data.dtype.isnative
    np.testing.assert_array_equal(data, a[::-1])
    # From a file with big-endian samples too.
    img = decode_netpbm(b"P5 1 1 65535\n\x12\x34")
    assert img.for_gl()[4].item() == 0x1234


@pytest.mark.parametrize("maxval", [1, 2, 3, 7, 100, 254, 256, 257, 1000, 4095, 65534])
def test_for_gl_rescale_round_half_up(maxval):
    full = 255 if maxval < 256 else 65535
    v = np.arange(maxval + 1)
    img = Image(v.astype(np.uint8 if maxval < 256 else np.uint16).reshape(1, -1), maxval)
    got = img.for_gl(flipped=False)[4].reshape(-1).astype(int)
    # Exact reference: floor(v * full / maxval + 1/2) with rationals.
    step = max(1, maxval // 997)  # about a thousand values each
    want = [int(Fraction(int(x) * full, maxval) + Fraction(1, 2)) for x in v[::step]]
    np.testing.assert_array_equal(got[::step], want)
    assert got[0] == 0 and got[-1] == full
    assert img.full_range().dtype == img.pixels.dtype


def test_for_gl_full_range_untouched():
    a = _rand((2, 2, 1), 255)
    img = Image(a, 255)
    assert img.full_range() is img.pixels
    np.testing.assert_array_equal(Image(a, 255).for_gl()[4], a[::-1])


def test_row_alignment():
    assert Image(np.zeros((1, 3, 3), np.uint8), 255).row_alignment == 1
    assert Image(np.zeros((1, 2, 1), np.uint8), 255).row_alignment == 2
    assert Image(np.zeros((1, 1, 4), np.uint8), 255).row_alignment == 4
    assert Image(np.zeros((1, 2, 4), np.uint16), 65535).row_alignment == 8


def test_image_is_frozen_and_read_only():
    img = Image(np.zeros((2, 2), np.uint8), 255, "a.pgm")
    assert img.pixels.shape == (2, 2, 1)
    with pytest.raises(Exception):
        img.maxval = 3
    with pytest.raises(ValueError):
        img.pixels[0, 0, 0] = 1


@pytest.mark.parametrize(
    "pixels,maxval",
    [
        (np.zeros((2, 2, 5), np.uint8), 255),
        (np.zeros((0, 2, 1), np.uint8), 255),
        (np.zeros((2, 2), np.int32), 255),
        (np.zeros((2, 2), np.uint8), 256),
        (np.zeros((2, 2), np.uint8), 0),
        (np.full((2, 2), 9, np.uint8), 8),
        (np.zeros((2, 2), np.float32), 255),
    ],
)
def test_image_validates(pixels, maxval):
    with pytest.raises(ValueError):
        Image(pixels, maxval)


def test_for_gl_uploads_to_mesa(mesa_clean):
    """Upload for_gl()'s data to llvmpipe and read it back: the first row GL
    holds (t = 0) is the file's bottom row; 16-bit data is native-endian."""
    gl = mesa_clean
    cases = [
        (decode_netpbm(encode_netpbm(_rand((3, 5, 3), 255, 1))), gl.GL_RGB8),
        (decode_netpbm(encode_netpbm(_rand((2, 3, 1), 1000, 2), maxval=1000)), gl.GL_LUMINANCE16),
    ]
    for img, internal in cases:
        w, h, fmt, typ, data = img.for_gl()
        tex = gl.glGenTextures(1)
        try:
            gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
            gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, img.row_alignment)
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, internal, w, h, 0, fmt, typ, data)
            out = np.zeros_like(data)
            gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
            gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, fmt, typ, out)
            assert gl.glGetError() == 0
        finally:
            gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
            gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 4)
            gl.glDeleteTextures([tex])
        np.testing.assert_array_equal(out[0], img.full_range()[-1])
        np.testing.assert_array_equal(out, data)


# --- checkerboards ------------------------------------------------------------------------


def test_red_book_check_image_exact():
    want = np.zeros((64, 64, 4), np.uint8)
    for i in range(64):  # the Red Book's makeCheckImage, literally
        for j in range(64):
            c = (((i & 0x8) == 0) ^ ((j & 0x8) == 0)) * 255
            want[i, j] = (c, c, c, 255)
    got = red_book_check_image()
    assert got.dtype == np.uint8
    np.testing.assert_array_equal(got, want)
    np.testing.assert_array_equal(checkerboard(), want)
    np.testing.assert_array_equal(checkerboard(check_size=8), want)


def test_checkerboard_variants():
    b = checkerboard(4, 2, check_size=1, colors=(9, 1), channels=1)
    np.testing.assert_array_equal(b[..., 0], [[1, 9, 1, 9], [9, 1, 9, 1]])
    b = checkerboard(6, 4, squares=2, colors=((1, 2, 3, 4), (5, 6, 7, 8)), channels=2)
    assert b.shape == (4, 6, 2) and b.dtype == np.uint8
    np.testing.assert_array_equal(b[0, 0], [5, 8])
    np.testing.assert_array_equal(b[0, 3], [1, 4])
    np.testing.assert_array_equal(b[2, 0], [1, 4])
    np.testing.assert_array_equal(b[3, 5], [5, 8])
    rgb = checkerboard(16, 16, squares=4, channels=3)
    assert rgb.shape == (16, 16, 3)
    np.testing.assert_array_equal(rgb[0, 4], [255, 255, 255])
    np.testing.assert_array_equal(rgb[0, 3], [0, 0, 0])


@pytest.mark.parametrize(
    "kw",
    [
        {"squares": 2, "check_size": 2},
        {"squares": 0},
        {"check_size": 0},
        {"channels": 5},
        {"colors": ((256, 0, 0, 0), (0, 0, 0, 0))},
        {"colors": ((1, 2), (3, 4)), "channels": 3},
        {"colors": ((1, 2, 3, 4),)},
    ],
)
def test_checkerboard_rejects(kw):
    with pytest.raises(ValueError):
        checkerboard(**kw)


def test_plain_leading_zeros():
    img = decode_netpbm(b"P2 3 1 65535\n0000000000000000000000000065535 000007 0\n")
    np.testing.assert_array_equal(img.pixels[..., 0], [[65535, 7, 0]])
