"""Pixel store state (glPixelStore) and client-memory addressing.

Three parts:

* the entry points ``glPixelStorei`` / ``glPixelStoref`` and
  :func:`get_pixel_store` (for glGet), following Mesa 22.3
  ``src/mesa/main/pixelstore.c``;
* :func:`client_bytes`, which turns what a PyOpenGL caller passes as pixel
  data (bytes, arrays, nested lists) into the bytes GL would read;
* the addressing of images in client memory, GL 4.6 section 8.4.4.1 as Mesa
  computes it in ``_mesa_image_offset`` (``src/mesa/main/image.c``):
  :func:`unpack_image` (client memory -> tight bytes), :func:`pack_image`
  (tight bytes -> client memory) and :func:`required_size`.

Mesa's addressing, for a pixel ``(img, row, column)`` of a
``width x height`` image of ``bpp``-byte pixels::

    pixels_per_row = ROW_LENGTH or width
    rows_per_image = IMAGE_HEIGHT or height
    row_stride     = pixels_per_row * bpp rounded up to ALIGNMENT
    image_stride   = row_stride * rows_per_image
    skip_images    = SKIP_IMAGES if dims == 3 else 0
    offset = (skip_images + img) * image_stride
             + (SKIP_ROWS + row) * row_stride + (SKIP_PIXELS + column) * bpp

``SKIP_ROWS`` and ``ROW_LENGTH`` apply to 1D images too (measured on
llvmpipe, and so says the comment in ``_mesa_image_offset``); only
``SKIP_IMAGES`` depends on ``dims``. ``IMAGE_HEIGHT`` is used whenever an
image has more than one slice. With ``GL_PACK_INVERT_MESA`` the rows of each
image are addressed bottom-up (negative row stride from the last row).

``GL_BITMAP`` data has one bit per pixel: the row stride is
``ceil(pixels_per_row / (8 * ALIGNMENT)) * ALIGNMENT`` bytes, SKIP_PIXELS
moves the first bit, LSB_FIRST picks the bit order, and pixels come out as
one 0/1 byte each (``_mesa_unpack_bitmap`` / ``_mesa_pack_bitmap`` in
``src/mesa/main/pack.c``).

Where Mesa 22.3 departs from the spec under SWAP_BYTES see
:func:`mesa_swap_unpack_broken` (uploads) and the ``swap_folded`` argument
of :func:`pack_image` (read-backs into overlapping rows).
"""
from __future__ import annotations

import ctypes
import math
from dataclasses import dataclass

import numpy as np

from . import enums as E
from .entry import entry
from .errors import invalid_enum, invalid_value

#: ``GL_MESA_pack_invert`` (exposed by llvmpipe; not in the generated enums).
GL_PACK_INVERT_MESA = 0x8758

__all__ = ["glPixelStorei", "glPixelStoref", "GL_PACK_INVERT_MESA"]


@dataclass
class PixelStore:
    """One direction (pack or unpack) of the pixel store state (GL 4.6 table 8.1).

    ``invert`` (``GL_PACK_INVERT_MESA``) is only ever set on the pack state;
    Mesa keeps it in a ``GLboolean``, so it holds ``param & 0xFF`` and means
    "invert" when non-zero. The compressed-block fields are stored for glGet
    only (they matter to compressed images, which are not emulated here).
    """

    swap_bytes: bool = False
    lsb_first: bool = False
    row_length: int = 0
    skip_rows: int = 0
    skip_pixels: int = 0
    alignment: int = 4
    image_height: int = 0
    skip_images: int = 0
    invert: int = 0
    compressed_block_width: int = 0
    compressed_block_height: int = 0
    compressed_block_depth: int = 0
    compressed_block_size: int = 0


# --------------------------------------------------------------------------
# glPixelStore

# How ``pixel_storei`` (pixelstore.c) treats each kind of parameter.
_BOOL, _NONNEG, _ALIGN, _BYTE = "bool", "nonneg", "align", "byte"

_FIELDS = (
    ("SWAP_BYTES", "swap_bytes", _BOOL),
    ("LSB_FIRST", "lsb_first", _BOOL),
    ("ROW_LENGTH", "row_length", _NONNEG),
    ("SKIP_ROWS", "skip_rows", _NONNEG),
    ("SKIP_PIXELS", "skip_pixels", _NONNEG),
    ("ALIGNMENT", "alignment", _ALIGN),
    ("IMAGE_HEIGHT", "image_height", _NONNEG),
    ("SKIP_IMAGES", "skip_images", _NONNEG),
    ("COMPRESSED_BLOCK_WIDTH", "compressed_block_width", _NONNEG),
    ("COMPRESSED_BLOCK_HEIGHT", "compressed_block_height", _NONNEG),
    ("COMPRESSED_BLOCK_DEPTH", "compressed_block_depth", _NONNEG),
    ("COMPRESSED_BLOCK_SIZE", "compressed_block_size", _NONNEG),
)

#: pname -> (direction attribute on the context, PixelStore field, kind).
PIXEL_STORE_PNAMES = {}
for _suffix, _field, _kind in _FIELDS:
    PIXEL_STORE_PNAMES[getattr(E, f"GL_PACK_{_suffix}")] = ("pack", _field, _kind)
    PIXEL_STORE_PNAMES[getattr(E, f"GL_UNPACK_{_suffix}")] = ("unpack", _field, _kind)
PIXEL_STORE_PNAMES[GL_PACK_INVERT_MESA] = ("pack", "invert", _BYTE)
del _suffix, _field, _kind


def _wrap_int32(value: int) -> int:
    """Reduce an integer to a C ``GLint`` (two's complement, 32 bits)."""
    return ((int(value) + 2**31) % 2**32) - 2**31


def _lroundf_to_glint(value: float) -> int:
    """``(GLint) lroundf(value)`` as glibc on x86-64 computes it.

    Halves round away from zero; the ``long`` result is truncated to 32 bits;
    NaN, infinities and magnitudes of 2**63 and more give ``LONG_MIN``,
    whose low 32 bits are 0 (measured: glPixelStoref(ROW_LENGTH, 1e10)
    stores 1410065408, 3e9 is negative -> INVALID_VALUE, NaN/inf store 0).
    """
    if not math.isfinite(value) or abs(value) >= 2.0**63:
        return 0
    # value is a float32, so |value| + 0.5 is exact in double precision.
    rounded = math.floor(abs(value) + 0.5)
    return _wrap_int32(rounded if value >= 0 else -rounded)


def _pixel_store(ctx, pname: int, param: int) -> None:
    """Mesa's ``pixel_storei``: validate ``param`` for ``pname``, then store it."""
    spec = PIXEL_STORE_PNAMES.get(pname)
    if spec is None:
        raise invalid_enum(f"glPixelStore(pname=0x{pname:04X})")
    direction, field, kind = spec
    if kind == _BOOL:
        value = param != 0
    elif kind == _NONNEG:
        if param < 0:
            raise invalid_value(f"glPixelStore(param={param})")
        value = param
    elif kind == _ALIGN:
        if param not in (1, 2, 4, 8):
            raise invalid_value(f"glPixelStore(param={param})")
        value = param
    else:  # _BYTE: ctx->Pack.Invert is a GLboolean, the int is truncated
        value = param & 0xFF
    setattr(getattr(ctx, direction), field, value)


@entry()
def glPixelStorei(ctx, pname, param):
    """Set one pixel store parameter (``_mesa_PixelStorei``).

    ``param`` is converted as ctypes converts a ``GLint`` argument (as
    PyOpenGL does): integers wrap to 32 bits, floats raise ``TypeError``.
    """
    pname = int(pname)
    param = ctypes.c_int(param).value
    _pixel_store(ctx, pname, param)


@entry()
def glPixelStoref(ctx, pname, param):
    """Set one pixel store parameter from a float (``_mesa_PixelStoref``).

    Mesa 22.3 stores ``lroundf(param)`` truncated to a ``GLint`` (see
    :func:`_lroundf_to_glint`): 0.5 -> 1, 0.49999997 -> 0, -0.5 -> -1
    (INVALID_VALUE for a length), 2.5 -> 3.
    """
    pname = int(pname)
    param = ctypes.c_float(param).value  # the GLfloat the C call receives
    _pixel_store(ctx, pname, _lroundf_to_glint(param))


def get_pixel_store(ctx, pname: int) -> int | None:
    """The value glGetIntegerv returns for a pixel store ``pname``.

    Parameters
    ----------
    ctx : Context
        The context whose ``pack`` / ``unpack`` state is read.
    pname : int
        Any GL enum.

    Returns
    -------
    int or None
        The stored value (booleans as 0/1), or ``None`` when ``pname`` is not
        a pixel store parameter.
    """
    spec = PIXEL_STORE_PNAMES.get(int(pname))
    if spec is None:
        return None
    direction, field, _kind = spec
    return int(getattr(getattr(ctx, direction), field))


# --------------------------------------------------------------------------
# Client data

#: numpy dtype PyOpenGL uses for each pixel type (``images.TYPE_TO_ARRAYTYPE``
#: then ``numpymodule.GL_TYPE_TO_ARRAY_MAPPING``); packed types use their
#: element type. The last four have no PyOpenGL entry (its glTexImage raises
#: KeyError for them); the dtypes here are this package's choice.
_TYPE_DTYPES = {
    E.GL_UNSIGNED_BYTE: np.uint8,
    E.GL_BYTE: np.int8,
    E.GL_UNSIGNED_SHORT: np.uint16,
    E.GL_SHORT: np.int16,
    E.GL_UNSIGNED_INT: np.uint32,
    E.GL_INT: np.int32,
    E.GL_FLOAT: np.float32,
    E.GL_DOUBLE: np.float64,
    E.GL_HALF_FLOAT: np.float16,
    E.GL_BITMAP: np.uint8,
    E.GL_UNSIGNED_BYTE_3_3_2: np.uint8,
    E.GL_UNSIGNED_BYTE_2_3_3_REV: np.uint8,
    E.GL_UNSIGNED_SHORT_4_4_4_4: np.uint16,
    E.GL_UNSIGNED_SHORT_4_4_4_4_REV: np.uint16,
    E.GL_UNSIGNED_SHORT_5_5_5_1: np.uint16,
    E.GL_UNSIGNED_SHORT_1_5_5_5_REV: np.uint16,
    E.GL_UNSIGNED_SHORT_5_6_5: np.uint16,
    E.GL_UNSIGNED_SHORT_5_6_5_REV: np.uint16,
    E.GL_UNSIGNED_INT_8_8_8_8: np.uint32,
    E.GL_UNSIGNED_INT_8_8_8_8_REV: np.uint32,
    E.GL_UNSIGNED_INT_10_10_10_2: np.uint32,
    E.GL_UNSIGNED_INT_2_10_10_10_REV: np.uint32,
    # not in PyOpenGL's tables:
    E.GL_UNSIGNED_INT_10F_11F_11F_REV: np.uint32,
    E.GL_UNSIGNED_INT_5_9_9_9_REV: np.uint32,
    E.GL_UNSIGNED_INT_24_8: np.uint32,
}
#: Types PyOpenGL has no array type for: numpy arrays pass as raw bytes.
_NO_PYOPENGL_DTYPE = {
    E.GL_UNSIGNED_INT_10F_11F_11F_REV,
    E.GL_UNSIGNED_INT_5_9_9_9_REV,
    E.GL_UNSIGNED_INT_24_8,
    E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV,
}
#: One GL_FLOAT_32_UNSIGNED_INT_24_8_REV pixel: float depth, then the stencil word.
_Z32F_S8 = np.dtype([("depth", "<f4"), ("stencil", "<u4")])


def _flat_bytes(arr: np.ndarray) -> np.ndarray:
    """The raw bytes of a C-contiguous array as a 1-D uint8 view."""
    return arr.reshape(-1).view(np.uint8)


def _memoryview_bytes(view: memoryview) -> np.ndarray:
    """A C-contiguous memoryview as a flat uint8 array sharing its memory."""
    if view.ndim == 1 and view.itemsize == 1:
        return np.frombuffer(view, dtype=np.uint8)
    return np.frombuffer(view.cast("B"), dtype=np.uint8)


def _cast(values, dtype) -> np.ndarray:
    """Cast like C (wrapping integers), without numpy's cast warnings."""
    with np.errstate(all="ignore"):
        return np.ascontiguousarray(values, dtype=dtype)


def _list_to_array(data, type: int) -> np.ndarray:
    """Convert nested lists / scalars as PyOpenGL's list handler does."""
    values = np.asarray(data)
    if values.dtype == object:
        raise TypeError(f"pixel data lists must be regular and numeric, got {data!r:.60}")
    if type == E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV:
        if values.ndim == 0 or values.shape[-1] != 2:
            raise ValueError("GL_FLOAT_32_UNSIGNED_INT_24_8_REV data must be (depth, stencil) pairs")
        pairs = values.reshape(-1, 2)
        out = np.empty(len(pairs), dtype=_Z32F_S8)
        out["depth"] = _cast(pairs[:, 0], np.float32)
        out["stencil"] = _cast(pairs[:, 1].astype(np.int64), np.uint32)
        return out
    # Lists of GL_HALF_FLOAT hold the raw 16-bit patterns (PyOpenGL's list
    # handler has no half type and raises).
    dtype = np.dtype(np.uint16 if type == E.GL_HALF_FLOAT else _TYPE_DTYPES.get(type, np.uint8))
    if dtype.kind in "iu":
        if values.dtype.kind == "f":
            # ctypes integer arrays refuse floats (PyOpenGL raises TypeError).
            raise TypeError("pixel data for an integer GL type must hold integers, not floats")
        values = values.astype(np.int64)
    return _cast(values, dtype)


def client_bytes(data, type: int, *, raw_arrays: bool = False):
    """Normalise client pixel data to the bytes GL reads.

    Parameters
    ----------
    data : None, bytes-like, numpy.ndarray, list or scalar
        What a PyOpenGL caller passes as ``pixels``. ``None`` means no data
        (``glTexImage`` with ``NULL``).
    type : int
        The pixel type (``GL_UNSIGNED_BYTE``, ``GL_FLOAT`` ...).
    raw_arrays : bool
        Take numpy arrays as their raw bytes whatever their dtype, instead of
        converting them as PyOpenGL does.

    Returns
    -------
    numpy.ndarray or None
        A 1-D uint8 array (a view where possible), or ``None``.

    Notes
    -----
    As PyOpenGL 3.1 does (``numpymodule.contiguous``, measured on Mesa):
    bytes, bytearray and memoryview are taken raw; a C-contiguous numpy array
    whose dtype character equals the type's dtype is taken raw (so a
    big-endian ``>u2`` array passes unswapped); any other array is converted
    *by value* with ``numpy.ascontiguousarray(array, dtype)``, e.g. a float64
    array with ``GL_UNSIGNED_BYTE`` becomes uint8 values (300.0 -> 44) and a
    uint16 array with ``GL_HALF_FLOAT`` becomes float16 values. Lists are
    converted with the type's dtype, integers wrapping (260 -> 4). For
    ``GL_HALF_FLOAT`` lists hold raw uint16 patterns; for
    ``GL_FLOAT_32_UNSIGNED_INT_24_8_REV`` they hold ``(depth, stencil)``
    pairs. Types PyOpenGL has no array type for (the 24_8 depth/stencil
    types, 10F_11F_11F, 5_9_9_9) take numpy arrays raw.
    """
    if data is None:
        return None
    type = int(type)
    if isinstance(data, (bytes, bytearray)):
        return np.frombuffer(data, dtype=np.uint8)
    if isinstance(data, memoryview):
        if data.c_contiguous:
            return _memoryview_bytes(data)
        return np.frombuffer(data.tobytes(), dtype=np.uint8)  # C-order copy
    if isinstance(data, np.ndarray):
        if raw_arrays or type in _NO_PYOPENGL_DTYPE or type not in _TYPE_DTYPES:
            return _flat_bytes(np.ascontiguousarray(data))
        want = np.dtype(_TYPE_DTYPES[type])
        if data.flags.c_contiguous and data.dtype.char == want.char:
            return _flat_bytes(data)
        return _flat_bytes(_cast(data, want))
    if isinstance(data, (list, tuple, int, float, np.generic)):
        return _flat_bytes(_list_to_array(data, type))
    try:  # any other buffer-protocol object (array.array, ctypes arrays)
        view = memoryview(data)
    except TypeError:
        raise TypeError(f"cannot use a {data.__class__.__name__} as pixel data") from None
    return client_bytes(view, type)


# --------------------------------------------------------------------------
# Addressing

_TYPE_NAMES = {
    getattr(E, name): name
    for name in (
        "GL_UNSIGNED_BYTE", "GL_BYTE", "GL_UNSIGNED_SHORT", "GL_SHORT", "GL_UNSIGNED_INT", "GL_INT",
        "GL_FLOAT", "GL_DOUBLE", "GL_HALF_FLOAT", "GL_BITMAP", "GL_UNSIGNED_BYTE_3_3_2",
        "GL_UNSIGNED_BYTE_2_3_3_REV", "GL_UNSIGNED_SHORT_4_4_4_4", "GL_UNSIGNED_SHORT_4_4_4_4_REV",
        "GL_UNSIGNED_SHORT_5_5_5_1", "GL_UNSIGNED_SHORT_1_5_5_5_REV", "GL_UNSIGNED_SHORT_5_6_5",
        "GL_UNSIGNED_SHORT_5_6_5_REV", "GL_UNSIGNED_INT_8_8_8_8", "GL_UNSIGNED_INT_8_8_8_8_REV",
        "GL_UNSIGNED_INT_10_10_10_2", "GL_UNSIGNED_INT_2_10_10_10_REV",
        "GL_UNSIGNED_INT_10F_11F_11F_REV", "GL_UNSIGNED_INT_5_9_9_9_REV", "GL_UNSIGNED_INT_24_8",
        "GL_FLOAT_32_UNSIGNED_INT_24_8_REV",
    )
}


@dataclass(frozen=True)
class _Layout:
    """Where the rows of an image lie in client memory (byte offsets).

    Row ``(z, y)`` starts at ``origin + z * image_stride + y * row_stride``
    and spans ``row_bytes`` bytes.
    """

    origin: int
    image_stride: int
    row_stride: int
    row_bytes: int
    depth: int
    height: int

    def row_offsets(self) -> np.ndarray:
        """Start of every row, shape (depth, height), int64."""
        z = np.arange(self.depth, dtype=np.int64)[:, None] * self.image_stride
        y = np.arange(self.height, dtype=np.int64)[None, :] * self.row_stride
        return self.origin + z + y

    def extent(self) -> tuple[int, int]:
        """(lowest byte, one past the highest byte) touched; (0, 0) if none."""
        if self.depth == 0 or self.height == 0 or self.row_bytes == 0:
            return 0, 0
        last_z = (self.depth - 1) * self.image_stride
        last_y = (self.height - 1) * self.row_stride
        low = self.origin + min(0, last_z) + min(0, last_y)
        high = self.origin + max(0, last_z) + max(0, last_y) + self.row_bytes
        return low, high

    def overlaps(self) -> bool:
        """Whether two rows share a byte (ROW_LENGTH < width and the like)."""
        if self.depth == 0 or self.height == 0 or self.row_bytes == 0:
            return False
        rows = self.height > 1 and abs(self.row_stride) < self.row_bytes
        image_span = (self.height - 1) * abs(self.row_stride) + self.row_bytes
        images = self.depth > 1 and self.image_stride < image_span
        return rows or images


def _check_dims(width, height, depth, dims) -> tuple[int, int, int, int]:
    width, height, depth, dims = int(width), int(height), int(depth), int(dims)
    if min(width, height, depth) < 0:
        raise ValueError(f"image size must not be negative, got {width}x{height}x{depth}")
    if dims not in (1, 2, 3):
        raise ValueError(f"dims must be 1, 2 or 3, got {dims}")
    return width, height, depth, dims


def _bitmap_row_bytes(store: PixelStore, width: int, packing: bool) -> int:
    """Bytes of one bitmap row that Mesa reads (unpack) or writes (pack).

    Reading covers the bytes holding bits ``s .. s + width - 1`` (``s`` =
    SKIP_PIXELS % 8). ``_mesa_pack_bitmap`` writes whole bytes: with ``s``
    zero it copies ``ceil(width / 8)`` bytes; otherwise it zeroes every byte
    it enters, including one past the last pixel when ``s + width`` is a
    multiple of 8.
    """
    if width == 0:
        return 0
    s = store.skip_pixels % 8
    if packing and s:
        return (s + width) // 8 + 1
    return (s + width - 1) // 8 + 1


def _layout(store: PixelStore, width, height, depth, bytes_per_pixel, dims, type, packing) -> _Layout:
    """Mesa's ``_mesa_image_offset`` for every row of an image."""
    pixels_per_row = store.row_length if store.row_length > 0 else width
    rows_per_image = store.image_height if store.image_height > 0 else height
    skip_images = store.skip_images if dims == 3 else 0
    alignment = store.alignment
    if type == E.GL_BITMAP:
        # One bit per pixel; GL_PACK_INVERT_MESA is not applied to bitmaps.
        row_stride = alignment * -(-pixels_per_row // (8 * alignment))
        image_stride = row_stride * rows_per_image
        origin = skip_images * image_stride + store.skip_rows * row_stride + store.skip_pixels // 8
        return _Layout(origin, image_stride, row_stride, _bitmap_row_bytes(store, width, packing),
                       depth, height)
    bpp = int(bytes_per_pixel)
    if bpp <= 0:
        raise ValueError(f"bytes_per_pixel must be positive, got {bytes_per_pixel}")
    row_stride = -(-pixels_per_row * bpp // alignment) * alignment
    image_stride = row_stride * rows_per_image
    top = 0
    if store.invert:
        # _mesa_image_offset: start at the last row and step backwards.
        top = row_stride * (height - 1)
        row_stride = -row_stride
    origin = skip_images * image_stride + top + store.skip_rows * row_stride + store.skip_pixels * bpp
    return _Layout(origin, image_stride, row_stride, width * bpp, depth, height)


def required_size(store: PixelStore, width, height, depth, bytes_per_pixel, element_size=1, dims=2,
                  type: int = 0, packing: bool = False) -> int:
    """Bytes of client memory an image transfer touches.

    Parameters
    ----------
    store : PixelStore
        The pack or unpack state.
    width, height, depth : int
        Image size in pixels (1 for unused dimensions).
    bytes_per_pixel : int
        Bytes of one pixel (ignored for ``GL_BITMAP``).
    element_size : int
        Bytes of one element (does not change the size; kept for symmetry).
    dims : int
        1, 2 or 3: whether ``SKIP_IMAGES`` applies (only for 3).
    type : int
        The pixel type; only ``GL_BITMAP`` changes the addressing.
    packing : bool
        Size for :func:`pack_image` rather than :func:`unpack_image`; differs
        only for ``GL_BITMAP``, where Mesa writes whole bytes.

    Returns
    -------
    int
        One past the last byte GL reads (unpack) or writes (pack): the end of
        the last pixel, not of the padded last row. 0 for an empty image.
    """
    width, height, depth, dims = _check_dims(width, height, depth, dims)
    if width * height * depth == 0:
        return 0
    lay = _layout(store, width, height, depth, bytes_per_pixel, dims, int(type), packing=packing)
    return lay.extent()[1]


def _describe(width, height, depth, dims, type, bytes_per_pixel, pixel_desc) -> str:
    size = {1: f"{width}", 2: f"{width}x{height}"}.get(dims, f"{width}x{height}x{depth}")
    if dims < 3 and depth > 1:
        size = f"{width}x{height}x{depth}"
    if pixel_desc:
        return f"a {size} {pixel_desc} image"
    if type == E.GL_BITMAP:
        return f"a {size} GL_BITMAP image"
    name = _TYPE_NAMES.get(type, f"type 0x{type:04X}")
    return f"a {size} image of {bytes_per_pixel}-byte {name} pixels"


def _swap_elements(rows: np.ndarray, element_size: int) -> np.ndarray:
    """Reverse the bytes inside every ``element_size``-byte element (SWAP_BYTES)."""
    element_size = int(element_size)
    if element_size <= 1 or rows.shape[-1] == 0:
        return rows
    if rows.shape[-1] % element_size:
        raise ValueError(f"row of {rows.shape[-1]} bytes is not whole {element_size}-byte elements")
    shape = rows.shape
    return np.ascontiguousarray(rows.reshape(-1, element_size)[:, ::-1]).reshape(shape)


def _gather_rows(buf: np.ndarray, lay: _Layout) -> np.ndarray:
    """Copy the rows of ``lay`` out of ``buf``, shape (depth, height, row_bytes)."""
    shape = (lay.depth, lay.height, lay.row_bytes)
    if lay.row_stride >= 0:
        view = np.lib.stride_tricks.as_strided(buf[lay.origin:], shape=shape,
                                               strides=(lay.image_stride, lay.row_stride, 1),
                                               writeable=False)
        return view.copy()
    # Bottom-up rows: view them in address order, then flip.
    first = lay.origin + (lay.height - 1) * lay.row_stride
    view = np.lib.stride_tricks.as_strided(buf[first:], shape=shape,
                                           strides=(lay.image_stride, -lay.row_stride, 1),
                                           writeable=False)
    return view[:, ::-1].copy()


def unpack_image(store: PixelStore, data, width, height, depth, bytes_per_pixel, element_size, dims,
                 type, what: str = "glTexImage", pixel_desc: str | None = None):
    """Read an image out of client memory laid out by the unpack state.

    Parameters
    ----------
    store : PixelStore
        The unpack state.
    data : object
        The client data as the caller passed it (see :func:`client_bytes`);
        ``None`` for no data.
    width, height, depth : int
        Image size (1 for unused dimensions). A 1D array texture is a 2D
        image (``height`` = layers), a 2D array a 3D one.
    bytes_per_pixel, element_size : int
        Bytes per pixel and per element (what SWAP_BYTES reverses: 2 for
        ``GL_UNSIGNED_SHORT`` and the 16-bit packed types, 4 for
        ``GL_FLOAT``, ``GL_UNSIGNED_INT`` and the 32-bit packed types).
        ``bytes_per_pixel`` is ignored for ``GL_BITMAP``.
    dims : int
        1, 2 or 3; ``SKIP_IMAGES`` applies only for 3.
    type : int
        The pixel type. ``GL_BITMAP`` reads one bit per pixel, honouring
        LSB_FIRST (``_mesa_unpack_bitmap``); LSB_FIRST has no effect
        otherwise, SWAP_BYTES none on bitmaps.
    what : str
        The GL call, for error messages (``"glTexImage2D"``).
    pixel_desc : str, optional
        Format/type for error messages (``"GL_RGBA/GL_UNSIGNED_BYTE"``).

    Returns
    -------
    numpy.ndarray or None
        uint8, shape ``(depth, height, width * bytes_per_pixel)``: the tight
        bytes, swapped to native order when SWAP_BYTES is set; for
        ``GL_BITMAP`` shape ``(depth, height, width)`` of 0/1. ``None`` if
        ``data`` is ``None``.

    Raises
    ------
    ValueError
        If ``data`` holds fewer bytes than the layout addresses.
    """
    width, height, depth, dims = _check_dims(width, height, depth, dims)
    type = int(type)
    buf = client_bytes(data, type)
    if buf is None:
        return None
    bitmap = type == E.GL_BITMAP
    row_width = width if bitmap else width * int(bytes_per_pixel)
    if width * height * depth == 0:
        return np.zeros((depth, height, row_width), dtype=np.uint8)
    lay = _layout(store, width, height, depth, bytes_per_pixel, dims, type, packing=False)
    need = lay.extent()[1]
    if buf.size < need:
        raise ValueError(
            f"{what}: pixel data too short: {need} bytes needed for "
            f"{_describe(width, height, depth, dims, type, bytes_per_pixel, pixel_desc)} "
            f"with the unpack state, {buf.size} given")
    rows = _gather_rows(buf, lay)
    if bitmap:
        # Pixel x of a row is bit (SKIP_PIXELS % 8 + x) counted from the row's
        # first byte, most significant bit first unless LSB_FIRST.
        bits = np.unpackbits(rows, axis=-1, bitorder="little" if store.lsb_first else "big")
        s = store.skip_pixels % 8
        return np.ascontiguousarray(bits[..., s:s + width])
    if store.swap_bytes:
        rows = _swap_elements(rows, element_size)
    return rows


def mesa_swap_unpack_broken(store: PixelStore, width, height, bytes_per_pixel, element_size,
                            dims, memcpy: bool = False) -> bool:
    """Whether Mesa 22.3 mishandles this SWAP_BYTES upload (no result can match).

    ``texstore_rgba`` (``src/mesa/main/texstore.c``) byte-swaps ``height``
    rows of ``width`` pixels, one row stride apart, from the *unskipped*
    client pointer into a temporary of one image stride
    (``_mesa_image_image_stride``), then applies SKIP_PIXELS / SKIP_ROWS
    (and SKIP_IMAGES for 3D) to that temporary. So any skip reads unswapped,
    uninitialised or out-of-bounds memory, and when the swapped rows do not
    fit in one image stride (ROW_LENGTH < width, or 0 < IMAGE_HEIGHT <
    height) the swap writes past the temporary: heap corruption (measured:
    the process aborts later). Only 2- and 4-byte elements take that path;
    :func:`unpack_image` follows the GL spec. Mesa stores a 1D array one
    layer at a time: pass ``height=1`` for it.

    ``memcpy``: the texture's format equals what (format, type) describe
    with the bytes swapped (``_mesa_texstore_can_use_memcpy``, e.g. an RGBA8
    texture from ``GL_RGBA/GL_UNSIGNED_INT_8_8_8_8``); Mesa then copies with
    the right addressing and nothing is broken (measured).
    """
    if memcpy or not store.swap_bytes or int(element_size) not in (2, 4):
        return False
    if store.skip_pixels or store.skip_rows or (dims == 3 and store.skip_images):
        return True
    lay = _layout(store, int(width), int(height), 1, bytes_per_pixel, dims, 0, packing=False)
    rows_per_image = store.image_height if store.image_height > 0 else int(height)
    return lay.extent()[1] > lay.row_stride * rows_per_image


def _writable_bytes(out) -> np.ndarray:
    """A writable flat uint8 view of a caller's output buffer."""
    if isinstance(out, np.ndarray):
        if not out.flags.c_contiguous:
            raise ValueError("the output array must be C-contiguous")
        if not out.flags.writeable:
            raise ValueError("the output array is read-only")
        return _flat_bytes(out)
    try:
        view = memoryview(out)
    except TypeError:
        raise TypeError(f"cannot write pixels into a {type(out).__name__}") from None
    if view.readonly:
        raise ValueError("the output buffer is read-only")
    if not view.c_contiguous:
        raise ValueError("the output buffer must be C-contiguous")
    return _memoryview_bytes(view)


def _scatter_rows(dst: np.ndarray, lay: _Layout, rows: np.ndarray, swap_size: int,
                  swap_folded: bool = False) -> None:
    """Write ``rows`` (depth, height, row_bytes), in native order, where ``lay`` puts them.

    ``swap_size`` > 1 applies SWAP_BYTES. Mesa's pack loops
    (``get_tex_rgba_uncompressed`` in texgetimage.c) convert a whole image
    row by row, top row first, then byte-swap that image's rows in place;
    the order matters only where rows share bytes (ROW_LENGTH < width,
    IMAGE_HEIGHT < height, bitmap rows with SKIP_PIXELS % 8), and there the
    writes are replayed in that order. With ``swap_folded`` (Mesa's memcpy
    paths) rows are swapped before they are written.
    """
    if swap_size > 1 and swap_folded:
        rows, swap_size = _swap_elements(rows, swap_size), 1
    if lay.overlaps():
        # Rows share bytes, so the order of writes decides: replay Mesa's
        # loops exactly, one numpy slice per row (never per pixel).
        offsets = lay.row_offsets().tolist()
        flat_rows = rows.reshape(lay.depth * lay.height, lay.row_bytes) if rows.size else rows
        for z in range(lay.depth):
            image = offsets[z]
            for y, start in enumerate(image):
                dst[start:start + lay.row_bytes] = flat_rows[z * lay.height + y]
            if swap_size > 1:  # _mesa_swap_bytes_2d_image, in place, row by row
                for start in image:
                    span = dst[start:start + lay.row_bytes]
                    span[...] = _swap_elements(span.copy(), swap_size)
        return
    if swap_size > 1:
        rows = _swap_elements(rows, swap_size)
    shape = (lay.depth, lay.height, lay.row_bytes)
    if lay.row_stride >= 0:
        view = np.lib.stride_tricks.as_strided(dst[lay.origin:], shape=shape,
                                               strides=(lay.image_stride, lay.row_stride, 1))
        view[...] = rows
    else:
        first = lay.origin + (lay.height - 1) * lay.row_stride
        view = np.lib.stride_tricks.as_strided(dst[first:], shape=shape,
                                               strides=(lay.image_stride, -lay.row_stride, 1))
        view[...] = rows[:, ::-1]


def _bitmap_rows(store: PixelStore, bits: np.ndarray, width: int, row_bytes: int) -> np.ndarray:
    """Pack 0/1 pixels into the bytes ``_mesa_pack_bitmap`` writes per row."""
    d, h = bits.shape[:2]
    s = store.skip_pixels % 8
    padded = np.zeros((d, h, row_bytes * 8), dtype=np.uint8)
    padded[..., s:s + width] = bits
    return np.packbits(padded, axis=-1, bitorder="little" if store.lsb_first else "big")


def pack_image(store: PixelStore, tight, width, height, depth, bytes_per_pixel, element_size, dims,
               type, out=None, what: str = "glGetTexImage", swap_folded: bool = False):
    """Write tight pixels into client memory laid out by the pack state.

    Parameters
    ----------
    store : PixelStore
        The pack state (honours GL_PACK_INVERT_MESA).
    tight : numpy.ndarray
        The pixels in native order, ``depth * height * width * bytes_per_pixel``
        bytes (any shape; raw bytes in C order). For ``GL_BITMAP``:
        ``depth * height * width`` values, non-zero meaning a set bit.
    width, height, depth, bytes_per_pixel, element_size, dims, type
        As for :func:`unpack_image`. For a ``GL_TEXTURE_1D_ARRAY`` read-back
        pass ``height=1, depth=layers, dims=2``: Mesa's glGetTexImage
        (``texgetimage.c``) treats each layer as an image of height 1, so
        PACK_IMAGE_HEIGHT sets the layer stride and SKIP_ROWS is applied
        once (measured).
    out : numpy.ndarray or bytearray, optional
        A writable C-contiguous buffer (PyOpenGL's output array); only the
        bytes GL writes are changed.
    what : str
        The GL call, for error messages.
    swap_folded : bool
        Mesa copies the image with ``memcpy`` because the stored format equals
        what (format, type) describe with SWAP_BYTES (an RGBA8 image read as
        ``GL_RGBA/GL_UNSIGNED_INT_8_8_8_8``): rows are written already
        swapped. Otherwise Mesa writes an image, then swaps its rows in
        place. The two differ only where rows share bytes (ROW_LENGTH <
        width or IMAGE_HEIGHT < height). Measured: glReadPixels takes the
        memcpy path whenever the formats match; glGetTexImage only for 1D,
        2D (and, per ``get_tex_memcpy`` in texgetimage.c, rectangle and cube
        face) targets, never for 3D or array textures.

    Returns
    -------
    bytes or None
        Without ``out``: the client memory, exactly :func:`required_size`
        bytes, zero where GL writes nothing. With ``out``: ``None``.

    Raises
    ------
    ValueError
        If ``out`` is too short, or the layout starts before the buffer
        (GL_PACK_INVERT_MESA with SKIP_ROWS, which makes Mesa write before
        the pointer).
    """
    width, height, depth, dims = _check_dims(width, height, depth, dims)
    type = int(type)
    bitmap = type == E.GL_BITMAP
    if bitmap:
        bits = (np.asarray(tight).reshape(-1) != 0).astype(np.uint8)
        if bits.size != width * height * depth:
            raise ValueError(f"{what}: {bits.size} bitmap pixels given for a "
                             f"{width}x{height}x{depth} image")
    else:
        data = _flat_bytes(np.ascontiguousarray(tight))
        expected = width * height * depth * int(bytes_per_pixel)
        if data.size != expected:
            raise ValueError(f"{what}: {data.size} tight bytes given, {expected} expected for "
                             f"{width}x{height}x{depth} pixels of {bytes_per_pixel} bytes")
    if width * height * depth == 0:
        return None if out is not None else b""
    lay = _layout(store, width, height, depth, bytes_per_pixel, dims, type, packing=True)
    low, high = lay.extent()
    if low < 0:
        raise ValueError(f"{what}: the pack state addresses {-low} bytes before the start of the "
                         f"buffer (GL_PACK_INVERT_MESA with GL_PACK_SKIP_ROWS)")
    swap_size = 1
    if bitmap:
        rows = _bitmap_rows(store, bits.reshape(depth, height, width), width, lay.row_bytes)
    else:
        rows = data.reshape(depth, height, lay.row_bytes)
        if store.swap_bytes:
            swap_size = int(element_size)
            if swap_size > 1 and lay.row_bytes % swap_size:
                raise ValueError(f"{what}: {bytes_per_pixel}-byte pixels are not whole "
                                 f"{swap_size}-byte elements")
    if out is None:
        dst = np.zeros(high, dtype=np.uint8)
        _scatter_rows(dst, lay, rows, swap_size, swap_folded)
        return dst.tobytes()
    dst = _writable_bytes(out)
    if dst.size < high:
        raise ValueError(
            f"{what}: output buffer too short: {high} bytes needed for "
            f"{_describe(width, height, depth, dims, type, bytes_per_pixel, None)} "
            f"with the pack state, {dst.size} given")
    _scatter_rows(dst, lay, rows, swap_size, swap_folded)
    return None
