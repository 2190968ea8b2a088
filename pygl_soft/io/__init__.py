"""Image files for textures: netpbm (PBM/PGM/PPM) natively, the rest via Pillow.

Every reader returns an :class:`Image` whose ``pixels`` hold the rows as the
file stores them, top row first. OpenGL's image origin is the *lower* left
(glTexImage2D's first row is t = 0, the bottom of the texture; GL 4.6
compatibility spec section 8.5, "Texture Image Specification"), so
:meth:`Image.for_gl` flips the rows unless told not to.

>>> from pygl_soft.io import read_image
>>> img = read_image("brick.ppm")                      # doctest: +SKIP
>>> w, h, fmt, typ, data = img.for_gl()                # doctest: +SKIP
>>> glPixelStorei(GL_UNPACK_ALIGNMENT, img.row_alignment)   # doctest: +SKIP
>>> glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, w, h, 0, fmt, typ, data)  # doctest: +SKIP

Sample scaling
--------------
A netpbm ``maxval`` other than 255 or 65535 is kept as is in ``pixels`` (and
recorded in ``maxval``). :meth:`Image.for_gl` then rescales to the full
range ``full`` (255 for 8-bit samples, 65535 for 16-bit ones) with integer
round-half-up arithmetic::

    out = (2 * v * full + maxval) // (2 * maxval)      # = floor(v*full/maxval + 1/2)

which equals netpbm's own ``(v * full + maxval / 2) / maxval`` (C integer
division) for every maxval, odd or even.
"""
from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from ..core.enums import (
    GL_FLOAT,
    GL_LUMINANCE,
    GL_LUMINANCE_ALPHA,
    GL_RGB,
    GL_RGBA,
    GL_UNSIGNED_BYTE,
    GL_UNSIGNED_SHORT,
)

__all__ = [
    "Image",
    "ImageFileError",
    "read_image",
    "read_netpbm",
    "read_netpbm_all",
    "decode_netpbm",
    "decode_netpbm_all",
    "encode_netpbm",
    "write_netpbm",
    "read_pillow",
    "checkerboard",
    "red_book_check_image",
]

#: Largest raster (in bytes) a reader will allocate: width*height*channels*bytes.
MAX_RASTER_BYTES = 2**31

_GL_FORMATS = {1: GL_LUMINANCE, 2: GL_LUMINANCE_ALPHA, 3: GL_RGB, 4: GL_RGBA}
_GL_TYPES = {
    np.dtype(np.uint8): GL_UNSIGNED_BYTE,
    np.dtype(np.uint16): GL_UNSIGNED_SHORT,
    np.dtype(np.float32): GL_FLOAT,
}
_FULL = {np.dtype(np.uint8): 255, np.dtype(np.uint16): 65535}


class ImageFileError(ValueError):
    """A file that is not a valid image (or one this package cannot hold).

    Parameters
    ----------
    source : str or None
        The file (path) the problem is in.
    problem : str
        What is wrong, in words.

    Attributes
    ----------
    source, problem : str
        As given; ``str(error)`` is ``"<source>: <problem>"``.
    """

    def __init__(self, source, problem: str):
        self.source = "<bytes>" if source is None else str(source)
        self.problem = problem
        super().__init__(f"{self.source}: {problem}")


def _rescale(pixels: np.ndarray, maxval) -> np.ndarray:
    """Scale integer samples in 0..maxval to the dtype's full range.

    Round half up: ``(2*v*full + maxval) // (2*maxval)`` (see module notes).
    Floats and full-range samples are returned unchanged (not copied).
    """
    full = _FULL.get(pixels.dtype)
    if full is None or maxval == full:
        return pixels
    # uint64 holds 2 * 65535 * 65535 + 65535 comfortably.
    wide = pixels.astype(np.uint64)
    m = np.uint64(maxval)
    out = (wide * np.uint64(2 * full) + m) // (np.uint64(2) * m)
    return out.astype(pixels.dtype)


@dataclass(frozen=True, eq=False)
class Image:
    """A decoded image, rows top to bottom as stored in the file.

    Parameters
    ----------
    pixels : numpy.ndarray
        Shape (height, width, channels) with 1 to 4 channels (L, LA, RGB,
        RGBA); a 2-D array is taken as one channel. dtype uint8, uint16 or
        float32. Stored C-contiguous and read-only.
    maxval : int or float
        The largest sample value (netpbm's maxval): 1..255 for uint8,
        1..65535 for uint16, 1.0 for float32. Samples above it are refused.
    source : str or None
        The file it came from.
    format : str or None
        The file format: a netpbm magic (``"P1"`` .. ``"P6"``) or Pillow's
        format name (``"PNG"``, ``"JPEG"``, ...).
    """

    pixels: np.ndarray
    maxval: int | float
    source: str | None = None
    format: str | None = None

    def __post_init__(self):
        px = np.asarray(self.pixels)
        if px.ndim == 2:
            px = px[:, :, None]
        if px.ndim != 3 or not 1 <= px.shape[2] <= 4:
            raise ValueError(
                f"Image pixels must have shape (height, width, 1..4); got {px.shape}"
            )
        if px.shape[0] < 1 or px.shape[1] < 1:
            raise ValueError(f"Image pixels must not be empty; got shape {px.shape}")
        if px.dtype not in _GL_TYPES:
            raise ValueError(
                f"Image pixels must be uint8, uint16 or float32; got {px.dtype}"
            )
        if px.dtype == np.float32:
            if self.maxval != 1.0:
                raise ValueError("float32 Image must have maxval 1.0")
        else:
            full = _FULL[px.dtype]
            if isinstance(self.maxval, bool) or not isinstance(
                self.maxval, (int, np.integer)
            ) or not 1 <= self.maxval <= full:
                raise ValueError(
                    f"maxval must be an integer in 1..{full} for {px.dtype}; "
                    f"got {self.maxval!r}"
                )
            if self.maxval < full and int(px.max()) > self.maxval:
                raise ValueError(
                    f"sample value {int(px.max())} exceeds maxval {self.maxval}"
                )
            object.__setattr__(self, "maxval", int(self.maxval))
        px = np.ascontiguousarray(px).view()
        px.flags.writeable = False
        object.__setattr__(self, "pixels", px)
        if self.source is not None:
            object.__setattr__(self, "source", os.fspath(self.source))

    # --- shape -------------------------------------------------------------
    @property
    def height(self) -> int:
        """Number of rows."""
        return self.pixels.shape[0]

    @property
    def width(self) -> int:
        """Number of pixels per row."""
        return self.pixels.shape[1]

    @property
    def channels(self) -> int:
        """Samples per pixel: 1 (L), 2 (LA), 3 (RGB) or 4 (RGBA)."""
        return self.pixels.shape[2]

    # --- row order -----------------------------------------------------------
    @property
    def rows_top_to_bottom(self) -> np.ndarray:
        """The pixels in file order: row 0 is the top of the picture."""
        return self.pixels

    @property
    def rows_bottom_to_top(self) -> np.ndarray:
        """The pixels in GL order: row 0 is the bottom (t = 0) row (a view)."""
        return self.pixels[::-1]

    # --- GL ------------------------------------------------------------------
    @property
    def gl_format(self) -> int:
        """GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_RGB or GL_RGBA by channel count."""
        return _GL_FORMATS[self.channels]

    @property
    def gl_type(self) -> int:
        """GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT or GL_FLOAT by sample dtype."""
        return _GL_TYPES[self.pixels.dtype]

    @property
    def row_alignment(self) -> int:
        """Largest GL_UNPACK_ALIGNMENT (8, 4, 2 or 1) the tightly packed rows meet.

        :meth:`for_gl` returns rows with no padding; GL's default unpack
        alignment is 4, so an RGB or luminance image whose row length is not
        a multiple of 4 bytes needs ``glPixelStorei(GL_UNPACK_ALIGNMENT,
        image.row_alignment)`` before glTexImage2D.
        """
        row_bytes = self.width * self.channels * self.pixels.dtype.itemsize
        for a in (8, 4, 2):
            if row_bytes % a == 0:
                return a
        return 1

    def full_range(self) -> np.ndarray:
        """Pixels rescaled from 0..maxval to 0..255 or 0..65535 (file row order).

        Uses the round-half-up formula in the module notes; returns
        ``pixels`` itself when no rescaling is needed.
        """
        return _rescale(self.pixels, self.maxval)

    def for_gl(self, *, flipped: bool = True):
        """Arguments for glTexImage2D: ``(width, height, format, type, data)``.

        Parameters
        ----------
        flipped : bool, default True
            True (the default) flips the rows vertically, so the file's bottom
            row comes first, as GL's lower-left image origin expects. Pass
            ``flipped=False`` to keep the file's top row first.

        Returns
        -------
        tuple
            ``width, height`` (int), ``format`` (GL_LUMINANCE,
            GL_LUMINANCE_ALPHA, GL_RGB or GL_RGBA), ``type``
            (GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT with native-endian uint16
            data, or GL_FLOAT), and ``data``: a fresh, writable, C-contiguous
            array of shape (height, width, channels), rescaled to the full
            range when ``maxval`` is not 255 / 65535. Rows are tightly
            packed: see :attr:`row_alignment`.
        """
        data = self.full_range()
        data = data[::-1] if flipped else data
        data = np.array(data, order="C", copy=True)
        return self.width, self.height, self.gl_format, self.gl_type, data


def read_image(path) -> Image:
    """Read an image file: netpbm (by its magic number) or anything Pillow reads.

    Parameters
    ----------
    path : str or os.PathLike
        The file. netpbm P1..P6 is decoded here; PNG, BMP, JPEG, TIFF, GIF
        ... go through Pillow (imported only then; install it with
        ``pip install pygl-soft[images]``).

    Returns
    -------
    Image

    Raises
    ------
    ImageFileError
        The file is not a valid image (its message names file and problem).
    ImportError
        A non-netpbm file and Pillow is not installed.
    OSError
        The file cannot be opened (missing, permissions).
    """
    with open(path, "rb") as f:
        head = f.read(2)
    if netpbm.is_netpbm_magic(head):
        return netpbm.read_netpbm(path)
    return pillow.read_pillow(path)


from . import netpbm, pillow  # noqa: E402  (after Image/ImageFileError: they import them)
from .netpbm import (  # noqa: E402
    decode_netpbm,
    decode_netpbm_all,
    encode_netpbm,
    read_netpbm,
    read_netpbm_all,
    write_netpbm,
)
from .patterns import checkerboard, red_book_check_image  # noqa: E402
from .pillow import read_pillow  # noqa: E402
