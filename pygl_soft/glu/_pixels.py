"""Client memory as libGLU walks it: element gathers and the GLushort working image.

libGLU addresses the application's image as raw bytes: an element of
component ``k`` of group (row, col) sits at ``base + row*ysize + col*group +
k*element_size``, with ``ysize`` the aligned row stride. The gathers here do
the same on a flat ``uint8`` view (zero-padded past the end, where libGLU
would read whatever follows the buffer).
"""
from __future__ import annotations

import numpy as np

GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT = 0x1401, 0x1400, 0x1403, 0x1402
GL_UNSIGNED_INT, GL_INT, GL_FLOAT, GL_BITMAP = 0x1405, 0x1404, 0x1406, 0x1A00

#: numpy dtype of each plain (non-packed) element type, little-endian as on x86-64
DTYPES = {GL_UNSIGNED_BYTE: np.uint8, GL_BYTE: np.int8, GL_UNSIGNED_SHORT: np.uint16, GL_SHORT: np.int16,
          GL_UNSIGNED_INT: np.uint32, GL_INT: np.int32, GL_FLOAT: np.float32}
_UNSIGNED = {1: np.uint8, 2: np.uint16, 4: np.uint32}


def as_bytes(data, what: str) -> np.ndarray:
    """The application's pixels as a flat read-only ``uint8`` array."""
    if data is None:
        raise ValueError(f"{what}: no pixel data (NULL)")
    if isinstance(data, np.ndarray):
        return np.ascontiguousarray(data).reshape(-1).view(np.uint8)
    try:
        return np.frombuffer(memoryview(data).cast("B"), dtype=np.uint8)
    except TypeError as exc:
        raise TypeError(f"{what}: pixel data must be bytes, a buffer or a numpy array, "
                        f"not {type(data).__name__}") from exc


def gather(buf: np.ndarray, offsets: np.ndarray, element_size: int, dtype, swap: bool) -> np.ndarray:
    """Read elements of ``dtype`` at byte ``offsets`` of ``buf`` (zero beyond its end)."""
    offsets = np.asarray(offsets, dtype=np.int64)
    need = int(offsets.max()) + element_size if offsets.size else 0
    if need > buf.size:
        buf = np.concatenate([buf, np.zeros(need - buf.size, dtype=np.uint8)])
    raw = np.zeros(offsets.shape, dtype=_UNSIGNED[element_size])
    for b in range(element_size):
        shift = 8 * (element_size - 1 - b) if swap else 8 * b
        raw |= buf[offsets + b].astype(raw.dtype) << raw.dtype.type(shift)
    return raw.view(dtype)


def grid_offsets(base: int, rows, cols, comps: int, ysize: int, group: int, element_size: int) -> np.ndarray:
    """Byte offsets of every component of the (rows x cols) groups: shape (R, C, comps)."""
    rows = np.asarray(rows, dtype=np.int64)[:, None, None]
    cols = np.asarray(cols, dtype=np.int64)[None, :, None]
    k = np.arange(comps, dtype=np.int64)[None, None, :]
    return base + rows * ysize + cols * group + k * element_size


def row_stride(groups_per_line: int, group_size: int, alignment: int) -> int:
    """A row's byte length padded to ``alignment`` (fill_image's ``rowsize``)."""
    rowsize = groups_per_line * group_size
    padding = rowsize % alignment if alignment > 0 else 0
    return rowsize + (alignment - padding if padding else 0)


def f_to_int(values: np.ndarray, dtype) -> np.ndarray:
    """C's float-to-small-integer conversion on x86-64: ``cvtts?2si`` to int32, keep the low bits.

    Out-of-range and NaN values give int32's "integer indefinite" 0x80000000 first.
    """
    v = np.asarray(values, dtype=np.float64)
    with np.errstate(invalid="ignore"):
        bad = ~(np.abs(v) < 2147483648.0)
        i = np.where(bad, 0, np.trunc(np.where(bad, 0, v))).astype(np.int64)
    i = np.where(bad, -2147483648, i)
    return (i & 0xFFFFFFFF).astype(np.uint32).astype(_UNSIGNED[np.dtype(dtype).itemsize]).view(dtype)


def c_div(a: np.ndarray, b: int) -> np.ndarray:
    """C integer division (truncating toward zero) of int64 arrays."""
    q = np.abs(a) // b
    return np.where(a < 0, -q, q)
