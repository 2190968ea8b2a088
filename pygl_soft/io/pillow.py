"""PNG, BMP, JPEG, TIFF (and whatever else Pillow reads), imported lazily.

Pillow modes map to :class:`~pygl_soft.io.Image` like this:

=============================  =============================================
Pillow mode                    Image
=============================  =============================================
``1``                          1 channel uint8, 0/1, maxval 1 (as PBM reads)
``L``, ``LA``, ``RGB``,        1, 2, 3, 4 channels uint8, maxval 255
``RGBA``
``P`` / ``PA``                 palette expanded: RGBA when the image has
                               transparency (``info["transparency"]``, an
                               RGBA palette, or ``PA``), else RGB
``I;16``, ``I;16L/B/N``        1 channel uint16 (native order), maxval 65535
``I`` (32-bit int)             uint16 maxval 65535 when every value fits
                               0..65535, else ImageFileError
``F`` (32-bit float)           1 channel float32, maxval 1.0
``La``, ``RGBa``               un-premultiplied to LA / RGBA (Pillow)
``CMYK``, ``YCbCr``, ``LAB``,  converted to RGB by Pillow
``HSV``, ``RGBX``
=============================  =============================================

Only the first frame of a multi-frame file is read. Pillow itself reads
16-bit-per-channel RGB PNGs as 8-bit RGB; that precision is lost there.
"""
from __future__ import annotations

import os

import numpy as np

from . import MAX_RASTER_BYTES, Image, ImageFileError

__all__ = ["read_pillow"]

_INSTALL_HINT = (
    "reading PNG, BMP, JPEG or TIFF files needs Pillow: pip install pygl-soft[images]"
)
_AS_IS = {"L": 1, "LA": 2, "RGB": 3, "RGBA": 4}
_TO_RGB = {"CMYK", "YCbCr", "LAB", "HSV", "RGBX"}
_16BIT = {"I;16", "I;16L", "I;16B", "I;16N"}


def _import_pillow():
    """Return ``PIL.Image``, or raise ImportError with the install hint."""
    try:
        from PIL import Image as PILImage
    except ImportError as exc:
        raise ImportError(_INSTALL_HINT) from exc
    return PILImage


def _bands(im) -> tuple[int, int]:
    """(channels, bytes per sample) that ``im`` will decode to, for the size check."""
    mode = im.mode
    if mode in _16BIT or mode == "I":
        return 1, 2
    if mode == "F":
        return 1, 4
    if mode in ("P", "PA"):
        return 4, 1
    return max(1, min(4, len(im.getbands()))), 1


def _to_array(im, src):
    """Decode ``im`` into ``(pixels, maxval)`` per the module's mode table."""
    mode = im.mode
    if mode == "1":
        return np.asarray(im).astype(np.uint8), 1
    if mode in _AS_IS:
        return np.asarray(im, dtype=np.uint8), 255
    if mode in ("P", "PA"):
        alpha = (
            mode == "PA"
            or "transparency" in im.info
            or (im.palette is not None and im.palette.mode == "RGBA")
        )
        return np.asarray(im.convert("RGBA" if alpha else "RGB"), dtype=np.uint8), 255
    if mode in _16BIT:
        return np.asarray(im).astype(np.uint16), 65535
    if mode == "I":
        a = np.asarray(im)
        lo, hi = int(a.min()), int(a.max())
        if lo < 0 or hi > 65535:
            raise ImageFileError(
                src, f"32-bit integer samples {lo}..{hi} do not fit 0..65535"
            )
        return a.astype(np.uint16), 65535
    if mode == "F":
        return np.asarray(im, dtype=np.float32), 1.0
    if mode == "La":
        return np.asarray(im.convert("LA"), dtype=np.uint8), 255
    if mode == "RGBa":
        return np.asarray(im.convert("RGBA"), dtype=np.uint8), 255
    if mode in _TO_RGB:
        return np.asarray(im.convert("RGB"), dtype=np.uint8), 255
    try:
        conv = im.convert("RGBA")
    except (ValueError, OSError) as exc:
        raise ImageFileError(src, f"unsupported Pillow image mode {mode!r}") from exc
    return np.asarray(conv, dtype=np.uint8), 255


def read_pillow(path) -> Image:
    """Read an image file with Pillow (first frame).

    Parameters
    ----------
    path : str or os.PathLike

    Returns
    -------
    Image
        Rows top first; modes mapped as in this module's table; ``format`` is
        Pillow's format name.

    Raises
    ------
    ImportError
        Pillow is not installed (``pip install pygl-soft[images]``).
    ImageFileError
        Not an image Pillow can identify, a corrupt or truncated file, or
        one too large (over 2**31 bytes decoded).
    OSError
        The file cannot be opened.
    """
    PILImage = _import_pillow()
    from PIL import UnidentifiedImageError

    src = os.fspath(path)
    with open(path, "rb") as f:  # missing file: the plain OSError
        try:
            with PILImage.open(f) as im:
                fmt = im.format
                width, height = im.size
                channels, nbytes = _bands(im)
                if width * height * channels * nbytes > MAX_RASTER_BYTES:
                    raise ImageFileError(
                        src,
                        f"image size {width}x{height}x{channels} of {nbytes}-byte "
                        f"samples exceeds {MAX_RASTER_BYTES} bytes",
                    )
                im.load()
                pixels, maxval = _to_array(im, src)
        except ImageFileError:
            raise
        except UnidentifiedImageError as exc:
            raise ImageFileError(src, "not an image file (Pillow cannot identify it)") from exc
        except PILImage.DecompressionBombError as exc:
            raise ImageFileError(src, f"image too large: {exc}") from exc
        except (OSError, SyntaxError, ValueError, EOFError, IndexError) as exc:
            # Pillow reports truncated / corrupt data with these.
            raise ImageFileError(src, f"cannot decode image: {exc}") from exc
    return Image(pixels, maxval, src, fmt)
