"""fill_image / empty_image of ``mipmap.c``: the application's pixels to and from
libGLU's GLushort working image, honouring the pixel-store state (alignment,
row length, skip rows / pixels, swap bytes) and each type's rough conversion.
"""
from __future__ import annotations

import numpy as np

from ._pixels import DTYPES, GL_BYTE, GL_FLOAT, GL_INT, GL_SHORT, GL_UNSIGNED_BYTE, GL_UNSIGNED_INT, \
    GL_UNSIGNED_SHORT, f_to_int, gather, grid_offsets, row_stride

F = np.float32


def _layout(width, height, comps, type_, row_length, skip_rows, skip_pixels, alignment):
    esize = np.dtype(DTYPES[type_]).itemsize
    group = esize * comps
    rowsize = row_stride(row_length if row_length > 0 else width, group, alignment)
    base = skip_rows * rowsize + skip_pixels * group
    return grid_offsets(base, np.arange(height), np.arange(width), comps, rowsize, group, esize), esize


def fill_image(buf, width, height, comps, type_, index, psm) -> np.ndarray:
    """The (height, width, comps) ``uint16`` working image of the user's pixels (unpack state)."""
    off, esize = _layout(width, height, comps, type_, psm["unpack_row_length"], psm["unpack_skip_rows"],
                         psm["unpack_skip_pixels"], psm["unpack_alignment"])
    swap = bool(psm["unpack_swap_bytes"]) and esize > 1
    v = gather(buf, off, esize, DTYPES[type_], swap)
    if type_ == GL_FLOAT:
        # 65535 * widget.f: a float product stored into a GLushort
        with np.errstate(over="ignore", invalid="ignore"):
            return f_to_int(v if index else F(65535) * v, np.uint16)
    v = v.astype(np.int64)
    if not index:
        v = {GL_UNSIGNED_BYTE: lambda x: x * 257, GL_BYTE: lambda x: x * 516,  # "rough approx"
             GL_UNSIGNED_SHORT: lambda x: x, GL_SHORT: lambda x: x * 2,
             GL_UNSIGNED_INT: lambda x: x >> 16, GL_INT: lambda x: x >> 15}[type_](v)
    return (v & 0xFFFF).astype(np.uint16)


def empty_image(image, out_buf: np.ndarray, type_, index, psm) -> None:
    """Store the ``uint16`` working image into ``out_buf`` (a writable uint8 array) as ``type_`` (pack state)."""
    height, width, comps = image.shape
    off, esize = _layout(width, height, comps, type_, psm["pack_row_length"], psm["pack_skip_rows"],
                         psm["pack_skip_pixels"], psm["pack_alignment"])
    v = image.astype(np.int64)
    if type_ == GL_FLOAT:
        vals = (image.astype(np.float32) if index else image.astype(np.float32) / F(65535)).view(np.uint32)
    else:
        if not index:
            v = {GL_UNSIGNED_BYTE: lambda x: x >> 8, GL_BYTE: lambda x: x >> 9, GL_UNSIGNED_SHORT: lambda x: x,
                 GL_SHORT: lambda x: x >> 1, GL_UNSIGNED_INT: lambda x: x * 65537,
                 GL_INT: lambda x: (x * 65537) // 2}[type_](v)
        vals = (v & ((1 << (8 * esize)) - 1)).astype(np.uint64)
    need = int(off.max()) + esize
    if need > out_buf.size:
        raise ValueError(f"gluScaleImage: dataOut holds {out_buf.size} bytes, the packed image needs {need}")
    swap = bool(psm["pack_swap_bytes"]) and esize > 1
    vals = vals.astype(np.uint64)
    for b in range(esize):
        shift = 8 * (esize - 1 - b) if swap else 8 * b
        out_buf[off + b] = ((vals >> np.uint64(shift)) & np.uint64(0xFF)).astype(np.uint8)
