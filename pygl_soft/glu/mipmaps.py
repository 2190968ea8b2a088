"""gluScaleImage, gluBuild1DMipmaps / gluBuild2DMipmaps (and their *Levels variants),
as libGLU 9.0.2 computes them (``src/libutil/mipmap.c``): its own CPU filters,
then the same glPixelStorei / glTexImage calls, so each uploaded level carries
the same bytes as with libGLU.

What libGLU does, step by step (and so what happens here):

- argument checks return GLU error codes (GLU_INVALID_ENUM for an unknown
  format or type or GL_STENCIL_INDEX, GLU_INVALID_OPERATION for a packed type
  with the wrong format, GLU_INVALID_VALUE for a size < 1); the internal
  format is not checked (the GL reports it);
- ``closestFit`` picks the level-0 size: each side rounded to the *nearest*
  power of two (``nearestPower``: 3 -> 4, 5 -> 4, 6 -> 8), then a proxy
  upload of level 1 (``glTexImage2D(GL_PROXY_TEXTURE_2D, 1, ...)``; 1D:
  GL_PROXY_TEXTURE_1D; cube faces: GL_PROXY_TEXTURE_CUBE_MAP) and
  ``glGetTexLevelParameteriv(..., GL_TEXTURE_WIDTH)`` halve it until it fits;
- 2D: the pixel-store state is read with glGetIntegerv, skip rows / pixels
  and row length are folded into the source pointer and reset to 0; a
  power-of-two image is uploaded as level 0 directly (with the application's
  row length, alignment and swap), otherwise it is resized by
  scale_internal_<type>; the levels below come from the 2x2 box of
  halveImage_<type>, uploaded with GL_UNPACK_SWAP_BYTES off and rows padded
  to the application's alignment; the five unpack values are restored;
- 1D (and gluScaleImage) go through the older GLushort working image:
  fill_image, scale_internal, and glTexImage1D(..., GL_UNSIGNED_SHORT, ...)
  with GL_UNPACK_ALIGNMENT 2.

Not implemented (a clear NotImplementedError): GL_BITMAP and the packed pixel
types (GL_UNSIGNED_SHORT_5_6_5 etc.).
"""
from __future__ import annotations

import builtins
import re

import numpy as np

from . import _backend
from ._boxfilter import Image, halve, packed, scale, scale_ushort
from ._pixels import DTYPES, GL_BITMAP, as_bytes, row_stride
from ._ushort_image import empty_image, fill_image
from .constants import GLU_INVALID_ENUM, GLU_INVALID_OPERATION, GLU_INVALID_VALUE

__all__ = ["gluScaleImage", "gluBuild1DMipmaps", "gluBuild2DMipmaps", "gluBuild1DMipmapLevels",
           "gluBuild2DMipmapLevels"]

# GL enumerants used here
GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST, GL_UNPACK_ROW_LENGTH = 0x0CF0, 0x0CF1, 0x0CF2
GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT = 0x0CF3, 0x0CF4, 0x0CF5
GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST, GL_PACK_ROW_LENGTH = 0x0D00, 0x0D01, 0x0D02
GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_PACK_ALIGNMENT = 0x0D03, 0x0D04, 0x0D05
GL_MAX_TEXTURE_SIZE, GL_VERSION, GL_TEXTURE_WIDTH = 0x0D33, 0x1F02, 0x1000
GL_TEXTURE_1D, GL_TEXTURE_2D, GL_PROXY_TEXTURE_1D, GL_PROXY_TEXTURE_2D = 0x0DE0, 0x0DE1, 0x8063, 0x8064
GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_PROXY_TEXTURE_CUBE_MAP = 0x8515, 0x851B
GL_UNSIGNED_SHORT = 0x1403
GL_COLOR_INDEX, GL_STENCIL_INDEX, GL_DEPTH_COMPONENT = 0x1900, 0x1901, 0x1902
GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_RGB, GL_RGBA = 0x1903, 0x1904, 0x1905, 0x1906, 0x1907, 0x1908
GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_BGR, GL_BGRA = 0x1909, 0x190A, 0x80E0, 0x80E1

_FORMATS = {GL_COLOR_INDEX, GL_STENCIL_INDEX, GL_DEPTH_COMPONENT, GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_RGB,
            GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_BGR, GL_BGRA}
#: packed types and the formats mipmap.c's isLegalFormatForPackedPixelType allows them with
_PACKED_RGB = {0x8032, 0x8362, 0x8363, 0x8364}  # 3_3_2, 2_3_3_REV, 5_6_5, 5_6_5_REV
_PACKED_RGBA = {0x8033, 0x8365, 0x8034, 0x8366, 0x8035, 0x8367, 0x8036, 0x8368}  # 4444 .. 2_10_10_10_REV
_TYPES = set(DTYPES) | {GL_BITMAP} | _PACKED_RGB | _PACKED_RGBA

_UNPACK_NAMES = (("unpack_alignment", GL_UNPACK_ALIGNMENT), ("unpack_row_length", GL_UNPACK_ROW_LENGTH),
                 ("unpack_skip_rows", GL_UNPACK_SKIP_ROWS), ("unpack_skip_pixels", GL_UNPACK_SKIP_PIXELS),
                 ("unpack_lsb_first", GL_UNPACK_LSB_FIRST), ("unpack_swap_bytes", GL_UNPACK_SWAP_BYTES))
_PACK_NAMES = (("pack_alignment", GL_PACK_ALIGNMENT), ("pack_row_length", GL_PACK_ROW_LENGTH),
               ("pack_skip_rows", GL_PACK_SKIP_ROWS), ("pack_skip_pixels", GL_PACK_SKIP_PIXELS),
               ("pack_lsb_first", GL_PACK_LSB_FIRST), ("pack_swap_bytes", GL_PACK_SWAP_BYTES))


def _legal_packed(format_, type_) -> bool:
    if type_ in _PACKED_RGB:
        return format_ == GL_RGB
    if type_ in _PACKED_RGBA:
        return format_ in (GL_RGBA, GL_BGRA)
    return True


def _check_args(format_, type_) -> int:
    """mipmap.c checkMipmapArgs (the internal format is not looked at)."""
    if format_ not in _FORMATS or type_ not in _TYPES or format_ == GL_STENCIL_INDEX:
        return GLU_INVALID_ENUM
    if not _legal_packed(format_, type_):
        return GLU_INVALID_OPERATION
    return 0


def _unsupported(call: str, type_: int) -> None:
    if type_ not in DTYPES:
        raise NotImplementedError(f"{call}: pixel type 0x{type_:04X} (GL_BITMAP or a packed type) is not "
                                  "supported by pygl_soft's GLU")


def _components(format_: int) -> int:
    """elements_per_group for a plain type."""
    return {GL_RGB: 3, GL_BGR: 3, GL_LUMINANCE_ALPHA: 2, GL_RGBA: 4, GL_BGRA: 4}.get(format_, 1)


def _store_modes(with_pack: bool = True) -> dict:
    """retrieveStoreModes: the unpack values, then the pack values, by glGetIntegerv."""
    g = _backend.gl()
    names = _UNPACK_NAMES + (_PACK_NAMES if with_pack else ())
    return {key: int(np.asarray(g.glGetIntegerv(pname)).reshape(-1)[0]) for key, pname in names}


def _user_data(data, width, height, format_, type_, call) -> np.ndarray:
    """The application's pixels as bytes, checked against the unpack layout before any GL call."""
    buf = as_bytes(data, f"{call}(data)")
    _check_size(buf, _store_modes(with_pack=False), width, height, _components(format_), type_, call)
    return buf


def _restore(psm: dict) -> None:
    g = _backend.gl()
    g.glPixelStorei(GL_UNPACK_ALIGNMENT, psm["unpack_alignment"])
    g.glPixelStorei(GL_UNPACK_SKIP_ROWS, psm["unpack_skip_rows"])
    g.glPixelStorei(GL_UNPACK_SKIP_PIXELS, psm["unpack_skip_pixels"])
    g.glPixelStorei(GL_UNPACK_ROW_LENGTH, psm["unpack_row_length"])
    g.glPixelStorei(GL_UNPACK_SWAP_BYTES, psm["unpack_swap_bytes"])


def _check_size(buf: np.ndarray, psm: dict, width: int, height: int, comps: int, type_: int, call: str) -> None:
    """A Python error (before any GL call changes state) for a buffer shorter than the unpack layout."""
    group = np.dtype(DTYPES[type_]).itemsize * comps
    rowsize = row_stride(psm["unpack_row_length"] or width, group, psm["unpack_alignment"])
    need = (psm["unpack_skip_rows"] + height - 1) * rowsize + (psm["unpack_skip_pixels"] + width) * group
    if buf.size < need:
        raise ValueError(f"{call}: the {width}x{height} image needs {need} bytes under the unpack state, "
                         f"data has {buf.size}")


def _compute_log(value: int) -> int:
    """computeLog: log2 of a power of two, -1 otherwise."""
    if value <= 0 or value & (value - 1):
        return -1
    return value.bit_length() - 1


def _nearest_power(value: int) -> int:
    """nearestPower: the power of two nearest ``value`` (a tie such as 3 or 6 goes up)."""
    i = 1
    while True:
        if value == 1:
            return i
        if value == 3:
            return i * 4
        value >>= 1
        i *= 2


def _gl_version() -> float:
    """strtod(glGetString(GL_VERSION)): the leading number of the version string."""
    s = _backend.gl().glGetString(GL_VERSION) or b""
    if isinstance(s, bytes):
        s = s.decode("latin-1")
    m = re.match(r"\s*[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?", s)
    return float(m.group(0)) if m else 0.0


def _closest_fit(target, width, height, internal_format, format_, type_):
    """mipmap.c closestFit: level-0 size whose level 1 the proxy target accepts."""
    g = _backend.gl()
    if _gl_version() >= 1.1:
        w, h = _nearest_power(width), _nearest_power(height)
        while True:
            w1, h1 = (w >> 1 if w > 1 else w), (h >> 1 if h > 1 else h)
            if target in (GL_TEXTURE_2D, GL_PROXY_TEXTURE_2D):
                proxy = GL_PROXY_TEXTURE_2D
                g.glTexImage2D(proxy, 1, internal_format, w1, h1, 0, format_, type_, None)
            elif GL_TEXTURE_CUBE_MAP_POSITIVE_X <= target < GL_TEXTURE_CUBE_MAP_POSITIVE_X + 6:
                proxy = GL_PROXY_TEXTURE_CUBE_MAP
                g.glTexImage2D(proxy, 1, internal_format, w1, h1, 0, format_, type_, None)
            else:
                proxy = GL_PROXY_TEXTURE_1D
                g.glTexImage1D(proxy, 1, internal_format, w1, 0, format_, type_, None)
            if int(np.asarray(g.glGetTexLevelParameteriv(proxy, 1, GL_TEXTURE_WIDTH)).reshape(-1)[0]) != 0:
                return w, h
            if w == 1 and h == 1:
                break  # "an 1x1 texture couldn't fit": fall back to GL_MAX_TEXTURE_SIZE
            w, h = w1, h1
    maxsize = int(np.asarray(g.glGetIntegerv(GL_MAX_TEXTURE_SIZE)).reshape(-1)[0])
    return min(_nearest_power(width), maxsize), min(_nearest_power(height), maxsize)


# --------------------------------------------------------------------------
# gluScaleImage


def gluScaleImage(format, wIn, hIn, typeIn, dataIn, wOut, hOut, typeOut, dataOut=None):
    """Resize an image with libGLU's box filter (through its GLushort working image).

    Parameters follow PyOpenGL; ``dataOut`` is a writable buffer (numpy array,
    bytearray, ctypes array) filled with the pack state applied. Returns 0 or
    a GLU error code. When ``dataOut`` is None (a pygl_soft convenience) a
    successful call returns the packed output as ``bytes`` instead of 0.
    """
    format_, type_in, type_out = int(format), int(typeIn), int(typeOut)
    w_in, h_in, w_out, h_out = int(wIn), int(hIn), int(wOut), int(hOut)
    if w_in == 0 or h_in == 0 or w_out == 0 or h_out == 0:
        return 0
    if w_in < 0 or h_in < 0 or w_out < 0 or h_out < 0:
        return GLU_INVALID_VALUE
    if format_ not in _FORMATS or type_in not in _TYPES or type_out not in _TYPES:
        return GLU_INVALID_ENUM
    if not _legal_packed(format_, type_in) or not _legal_packed(format_, type_out):
        return GLU_INVALID_OPERATION
    _unsupported("gluScaleImage(typein)", type_in)
    _unsupported("gluScaleImage(typeout)", type_out)
    src = as_bytes(dataIn, "gluScaleImage(datain)")
    psm = _store_modes()
    index = format_ in (GL_COLOR_INDEX, GL_STENCIL_INDEX)
    comps = _components(format_)
    _check_size(src, psm, w_in, h_in, comps, type_in, "gluScaleImage")
    before = fill_image(src, w_in, h_in, comps, type_in, index, psm)
    after = scale_ushort(before, w_out, h_out)
    if dataOut is None:
        esize = np.dtype(DTYPES[type_out]).itemsize
        rowsize = row_stride(psm["pack_row_length"] or w_out, esize * comps, psm["pack_alignment"])
        size = (psm["pack_skip_rows"] + h_out) * rowsize + psm["pack_skip_pixels"] * esize * comps
        out = np.zeros(size, dtype=np.uint8)
        empty_image(after, out, type_out, index, psm)
        return out.tobytes()
    if isinstance(dataOut, np.ndarray):
        target = dataOut.reshape(-1).view(np.uint8)
    else:
        target = np.frombuffer(memoryview(dataOut).cast("B"), dtype=np.uint8)
    if not target.flags.writeable:
        raise TypeError("gluScaleImage: dataOut must be a writable buffer")
    empty_image(after, target, type_out, index, psm)
    return 0


# --------------------------------------------------------------------------
# 1-D mipmaps: the GLushort path


def _build_1d_core(target, internal_format, width, width_pot, format_, type_, user_level, base_level,
                   max_level, buf):
    g = _backend.gl()
    levels = _compute_log(width_pot) + user_level
    psm = _store_modes()
    comps = _components(format_)
    image = fill_image(buf, width, 1, comps, type_, format_ in (GL_COLOR_INDEX, GL_STENCIL_INDEX), psm)
    g.glPixelStorei(GL_UNPACK_ALIGNMENT, 2)
    g.glPixelStorei(GL_UNPACK_SKIP_ROWS, 0)
    g.glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0)
    g.glPixelStorei(GL_UNPACK_ROW_LENGTH, 0)
    g.glPixelStorei(GL_UNPACK_SWAP_BYTES, 0)
    new_width = width_pot
    for level in range(user_level, levels + 1):
        if image.shape[1] != new_width:
            image = scale_ushort(image, new_width, 1)
        if base_level <= level <= max_level:
            g.glTexImage1D(target, level, internal_format, image.shape[1], 0, format_, GL_UNSIGNED_SHORT,
                           image.tobytes())
        if new_width > 1:
            new_width //= 2
    _restore(psm)
    return 0


def gluBuild1DMipmaps(target, internalFormat, width, format, type, data):
    """Build and upload a 1-D mipmap chain as libGLU does; returns 0 or a GLU error code."""
    format_, type_, width = int(format), int(type), int(width)
    rc = _check_args(format_, type_)
    if rc:
        return rc
    if width < 1:
        return GLU_INVALID_VALUE
    _unsupported("gluBuild1DMipmaps(type)", type_)
    buf = _user_data(data, width, 1, format_, type_, "gluBuild1DMipmaps")
    w_pot, _ = _closest_fit(int(target), width, 1, int(internalFormat), format_, type_)
    return _build_1d_core(int(target), int(internalFormat), width, w_pot, format_, type_, 0, 0,
                          _compute_log(w_pot), buf)


def _legal_levels(user_level, base_level, max_level, total) -> bool:
    return not (base_level < 0 or base_level < user_level or max_level < base_level or total < max_level)


def gluBuild1DMipmapLevels(target, internalFormat, width, format, type, level, base, max, data):
    """gluBuild1DMipmaps for levels ``base`` .. ``max`` of a power-of-two image starting at ``level``."""
    format_, type_, width = int(format), int(type), int(width)
    rc = _check_args(format_, type_)
    if rc:
        return rc
    if width < 1:
        return GLU_INVALID_VALUE
    levels = _compute_log(width) + int(level)
    if not _legal_levels(int(level), int(base), int(max), levels):
        return GLU_INVALID_VALUE
    _unsupported("gluBuild1DMipmapLevels(type)", type_)
    buf = _user_data(data, width, 1, format_, type_, "gluBuild1DMipmapLevels")
    return _build_1d_core(int(target), int(internalFormat), width, width, format_, type_, int(level), int(base),
                          int(max), buf)


# --------------------------------------------------------------------------
# 2-D mipmaps: the direct path


def _upload_2d(target, level, internal_format, values: np.ndarray, format_, type_, alignment: int) -> None:
    """glTexImage2D of a scratch image whose rows are padded to ``alignment`` (pad bytes zero)."""
    h, w, c = values.shape
    rows = np.ascontiguousarray(values).reshape(h, -1).view(np.uint8)
    stride = row_stride(rows.shape[1], 1, alignment)
    if stride != rows.shape[1]:
        padded = np.zeros((h, stride), dtype=np.uint8)
        padded[:, :rows.shape[1]] = rows
        rows = padded
    _backend.gl().glTexImage2D(target, level, internal_format, w, h, 0, format_, type_, rows.tobytes())


def _build_2d_core(target, internal_format, width, height, w_pot, h_pot, format_, type_, user_level,
                   base_level, max_level, buf):
    g = _backend.gl()
    levels = max(_compute_log(w_pot), _compute_log(h_pot)) + user_level
    psm = _store_modes()
    comps = _components(format_)
    esize = np.dtype(DTYPES[type_]).itemsize
    group = esize * comps
    rowsize = row_stride(psm["unpack_row_length"] or width, group, psm["unpack_alignment"])
    offset = psm["unpack_skip_rows"] * rowsize + psm["unpack_skip_pixels"] * group
    user = Image(buf, offset, width, height, comps, type_, rowsize, psm["unpack_swap_bytes"])
    g.glPixelStorei(GL_UNPACK_SKIP_ROWS, 0)
    g.glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0)
    g.glPixelStorei(GL_UNPACK_ROW_LENGTH, 0)
    level = user_level
    if width == w_pot and height == h_pot:
        if base_level <= level <= max_level:
            g.glPixelStorei(GL_UNPACK_ROW_LENGTH, psm["unpack_row_length"])
            g.glTexImage2D(target, level, internal_format, width, height, 0, format_, type_,
                           buf[offset:].tobytes())
        g.glPixelStorei(GL_UNPACK_ROW_LENGTH, 0)
        if levels == 0:
            _restore(psm)
            return 0
        src = halve(user)
        level = user_level + 1
    else:
        src = scale(user, w_pot, h_pot)
    g.glPixelStorei(GL_UNPACK_SWAP_BYTES, 0)
    # the first scratch level goes up tightly packed under the application's alignment: when a
    # row is not a multiple of it the GL reads the rows skewed, and past the buffer's end (whose
    # bytes are whatever follows libGLU's malloc block; zeros here)
    if base_level <= level <= max_level:
        h, w, _ = src.shape
        tight = np.ascontiguousarray(src).reshape(-1).view(np.uint8)
        need = (h - 1) * row_stride(w * group, 1, psm["unpack_alignment"]) + w * group
        if need > tight.size:
            tight = np.concatenate([tight, np.zeros(need - tight.size, dtype=np.uint8)])
        g.glTexImage2D(target, level, internal_format, w, h, 0, format_, type_, tight.tobytes())
    for level in range(level + 1, levels + 1):
        src = halve(packed(src))
        if base_level <= level <= max_level:
            _upload_2d(target, level, internal_format, src, format_, type_, psm["unpack_alignment"])
    _restore(psm)
    return 0


def gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data):
    """Build and upload a 2-D mipmap chain as libGLU does; returns 0 or a GLU error code.

    A non-power-of-two image is first resized to the nearest powers of two
    (``nearestPower``) with libGLU's box filter; ``data`` is bytes, a buffer or
    a numpy array laid out by the current unpack state.
    """
    format_, type_ = int(format), int(type)
    width, height = int(width), int(height)
    rc = _check_args(format_, type_)
    if rc:
        return rc
    if width < 1 or height < 1:
        return GLU_INVALID_VALUE
    _unsupported("gluBuild2DMipmaps(type)", type_)
    buf = _user_data(data, width, height, format_, type_, "gluBuild2DMipmaps")
    w_pot, h_pot = _closest_fit(int(target), width, height, int(internalFormat), format_, type_)
    return _build_2d_core(int(target), int(internalFormat), width, height, w_pot, h_pot, format_, type_,
                          0, 0, max(_compute_log(w_pot), _compute_log(h_pot)), buf)


def gluBuild2DMipmapLevels(target, internalFormat, width, height, format, type, level, base, max, data):
    """gluBuild2DMipmaps for levels ``base`` .. ``max`` of an image taken as level ``level`` (no resize)."""
    format_, type_ = int(format), int(type)
    width, height = int(width), int(height)
    rc = _check_args(format_, type_)
    if rc:
        return rc
    if width < 1 or height < 1:
        return GLU_INVALID_VALUE
    levels = builtins.max(_compute_log(width), _compute_log(height)) + int(level)
    if not _legal_levels(int(level), int(base), int(max), levels):
        return GLU_INVALID_VALUE
    _unsupported("gluBuild2DMipmapLevels(type)", type_)
    buf = _user_data(data, width, height, format_, type_, "gluBuild2DMipmapLevels")
    return _build_2d_core(int(target), int(internalFormat), width, height, width, height, format_, type_,
                          int(level), int(base), int(max), buf)

