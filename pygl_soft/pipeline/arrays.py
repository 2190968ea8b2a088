"""Vertex arrays: the client array state and the fetch of attributes as Mesa 22.3 llvmpipe converts them.

Two conversions exist, measured on llvmpipe (transform feedback of
``gl_Color`` / ``gl_MultiTexCoord0`` from colour / texture-coordinate
arrays of every type, docs in the report of issue 4's array slice):

* **draw** (glDrawArrays, glDrawElements, glDrawRangeElements): the vertex
  fetch of llvmpipe's draw module (``gallivm/lp_bld_format*.c``,
  ``lp_build_unsigned_norm_to_float``). Normalised integers become
  ``fl(fl(x) * fl(1 / max))`` for UNSIGNED_BYTE / UNSIGNED_SHORT,
  ``max(fl(x) * fl(1 / max), -1)`` for BYTE / SHORT / INT (the GL 4.2 signed
  rule), and for UNSIGNED_INT ``fl((x >> 9) * 2^-23) * fl(2^23 / (2^23 - 1))``
  (the value is cut to 23 bits first). Unnormalised integers are plain
  round-to-nearest casts; DOUBLE is rounded to float, HALF_FLOAT exact.
  The packed 2_10_10_10 types: each field ``fl(x) * fl(1 / max)`` (max
  1023 and 3; signed 511 and 1, then ``max(., -1)``), unnormalised fields
  plain integers; GL_BGRA swaps x and z.
* **immediate** (glArrayElement, and draws compiled into a display list,
  which Mesa's ``vbo_save_api.c`` turns into ``_mesa_array_element`` calls):
  ``api_arrayelt.c`` calls the glVertexAttrib*NV functions with
  ``main/macros.h``'s conversions, the same as glColor4ub and friends
  (:func:`pygl_soft.core.immediate_calls._color_float`).

Components the array lacks are (0, 0, 0, 1) (colour size 3: alpha 1). A
size given as GL_BGRA reads 4 unsigned bytes in B, G, R, A order.

An array's data is either client memory (a ``uint8`` numpy view of the
array the application passed; like GL, the draw reads it at draw time) or
a buffer object and a byte offset into it.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..core import enums as E

F32 = np.float32

__all__ = ["VertexArray", "ClientArrays", "COMPONENT_DTYPES", "PACKED_TYPES", "element_size", "fetch",
           "NUM_TEXCOORD_ARRAYS"]

#: client (texture coordinate) arrays: one per GL_MAX_TEXTURE_COORDS unit
NUM_TEXCOORD_ARRAYS = 8

#: the numpy type of each component type (little-endian, as the host)
COMPONENT_DTYPES = {
    E.GL_BYTE: np.dtype(np.int8), E.GL_UNSIGNED_BYTE: np.dtype(np.uint8), E.GL_SHORT: np.dtype("<i2"),
    E.GL_UNSIGNED_SHORT: np.dtype("<u2"), E.GL_INT: np.dtype("<i4"), E.GL_UNSIGNED_INT: np.dtype("<u4"),
    E.GL_HALF_FLOAT: np.dtype("<f2"), E.GL_FLOAT: np.dtype("<f4"), E.GL_DOUBLE: np.dtype("<f8"),
}

#: packed types (one 32-bit word for four components, x in the low bits)
PACKED_TYPES = {E.GL_INT_2_10_10_10_REV, E.GL_UNSIGNED_INT_2_10_10_10_REV}

_MAX = {E.GL_BYTE: 127, E.GL_SHORT: 32767, E.GL_INT: 2147483647, E.GL_UNSIGNED_BYTE: 255,
        E.GL_UNSIGNED_SHORT: 65535}


@dataclass
class VertexArray:
    """One conventional array's state (GL 4.6 compatibility, table 23.4).

    ``memory`` is the client data (a flat ``uint8`` array) when ``buffer``
    is None; ``offset`` is the byte offset into it or into the buffer.
    ``address`` keeps a raw client pointer given as an integer (not
    readable here; a draw that needs it raises).
    """

    size: int = 4
    type: int = E.GL_FLOAT
    stride: int = 0
    normalized: bool = False
    bgra: bool = False
    enabled: bool = False
    buffer: object = None
    memory: np.ndarray | None = None
    offset: int = 0
    address: int | None = None

    @property
    def reported_size(self) -> int:
        """GL_*_ARRAY_SIZE: GL_BGRA when the size was given as GL_BGRA (measured)."""
        return E.GL_BGRA if self.bgra else self.size

    @property
    def buffer_name(self) -> int:
        return self.buffer.name if self.buffer is not None else 0


def element_size(size: int, type_: int) -> int:
    """Bytes of one element (``_mesa_bytes_per_vertex_attrib``)."""
    if type_ in PACKED_TYPES:
        return 4
    return size * COMPONENT_DTYPES[type_].itemsize


@dataclass
class ClientArrays:
    """The default vertex array object's conventional arrays and the client active texture."""

    vertex: VertexArray = field(default_factory=lambda: VertexArray(size=4))
    normal: VertexArray = field(default_factory=lambda: VertexArray(size=3, normalized=True))
    color: VertexArray = field(default_factory=lambda: VertexArray(size=4, normalized=True))
    secondary_color: VertexArray = field(default_factory=lambda: VertexArray(size=3, normalized=True))
    fog_coord: VertexArray = field(default_factory=lambda: VertexArray(size=1))
    index: VertexArray = field(default_factory=lambda: VertexArray(size=1))
    edge_flag: VertexArray = field(default_factory=lambda: VertexArray(size=1, type=E.GL_UNSIGNED_BYTE))
    texcoord: list = field(default_factory=lambda: [VertexArray(size=4) for _ in range(NUM_TEXCOORD_ARRAYS)])
    #: glClientActiveTexture, as a unit index
    client_active: int = 0

    def by_cap(self, cap: int):
        """The array a glEnableClientState capability names, or None."""
        return {E.GL_VERTEX_ARRAY: self.vertex, E.GL_NORMAL_ARRAY: self.normal, E.GL_COLOR_ARRAY: self.color,
                E.GL_SECONDARY_COLOR_ARRAY: self.secondary_color, E.GL_FOG_COORD_ARRAY: self.fog_coord,
                E.GL_INDEX_ARRAY: self.index, E.GL_EDGE_FLAG_ARRAY: self.edge_flag,
                E.GL_TEXTURE_COORD_ARRAY: self.texcoord[self.client_active]}.get(int(cap))


def _source(arr: VertexArray, what: str) -> np.ndarray:
    if arr.buffer is not None:
        return arr.buffer.data
    if arr.memory is not None:
        return arr.memory
    if arr.address is not None:
        raise ValueError(f"{what}: the array points at a raw client address ({arr.address:#x}) with no buffer "
                         "object bound; pass the data as a numpy array or bytes")
    raise ValueError(f"{what}: the array is enabled with a NULL pointer and no buffer object")


def _unpack_2_10_10_10(words: np.ndarray, signed: bool) -> np.ndarray:
    """(n,) uint32 words -> (n, 4) int64 fields x, y, z (10 bits), w (2 bits), low bits first."""
    out = []
    for shift, bits in ((0, 10), (10, 10), (20, 10), (30, 2)):
        v = ((words >> np.uint32(shift)) & np.uint32((1 << bits) - 1)).astype(np.int64)
        if signed:
            v = np.where(v >= 1 << (bits - 1), v - (1 << bits), v)
        out.append(v)
    return np.stack(out, axis=1)


def _components(arr: VertexArray, indices: np.ndarray, what: str) -> np.ndarray:
    """The raw components (n, size) of the elements ``indices``, in their own dtype (packed: int64 fields)."""
    data = _source(arr, what)
    if arr.type in PACKED_TYPES:
        dtype = np.dtype("<u4")
        esize = 4
    else:
        dtype = COMPONENT_DTYPES[arr.type]
        esize = element_size(arr.size, arr.type)
    stride = arr.stride if arr.stride != 0 else esize
    idx = np.asarray(indices, np.int64).reshape(-1)
    if idx.size == 0:
        return np.zeros((0, arr.size), dtype)
    start = arr.offset + idx * stride
    if start.min() < 0 or start.max() + esize > data.size:
        raise ValueError(f"{what}: elements {int(idx.min())}..{int(idx.max())} read bytes outside the "
                         f"{data.size}-byte {'buffer object' if arr.buffer is not None else 'client array'}")
    # the source as rows of ``esize`` bytes ``stride`` apart (a view), then one row gather
    rows = (data.size - arr.offset - esize) // stride + 1
    view = np.lib.stride_tricks.as_strided(data[arr.offset:], shape=(rows, esize), strides=(stride, 1),
                                           writeable=False)
    raw = view.take(idx, axis=0)  # (n, esize) uint8
    if arr.type in PACKED_TYPES:
        return _unpack_2_10_10_10(raw.view(dtype).reshape(-1), arr.type == E.GL_INT_2_10_10_10_REV)
    return raw.view(dtype).reshape(idx.size, arr.size)


def _normalized_draw(v: np.ndarray, t: int) -> np.ndarray:
    """llvmpipe's vertex-fetch normalisation (measured bit for bit)."""
    if t in PACKED_TYPES:
        # measured: fl(x) * fl(1 / max) per field (max 1023 / 3, or 511 / 1 signed, then max(-1))
        signed = t == E.GL_INT_2_10_10_10_REV
        mx = (511.0, 511.0, 511.0, 1.0) if signed else (1023.0, 1023.0, 1023.0, 3.0)
        scale = np.array([F32(1.0) / F32(m) for m in mx], F32)
        out = (v.astype(F32) * scale).astype(F32)
        return np.maximum(out, F32(-1.0)) if signed else out
    if t == E.GL_UNSIGNED_INT:
        # lp_build_unsigned_norm_to_float, src_width 32 > 23 mantissa bits: keep the top 23 bits
        top = (v.astype(np.uint32) >> np.uint32(9)).astype(F32) * F32(2.0 ** -23)
        return (top * F32(2.0 ** 23 / (2.0 ** 23 - 1))).astype(F32)
    scale = F32(F32(1.0) / F32(_MAX[t]))
    out = (v.astype(F32) * scale).astype(F32)
    if t in (E.GL_BYTE, E.GL_SHORT, E.GL_INT):
        out = np.maximum(out, F32(-1.0))
    return out


_IMM_TYPE = {E.GL_BYTE: "b", E.GL_UNSIGNED_BYTE: "ub", E.GL_SHORT: "s", E.GL_UNSIGNED_SHORT: "us",
             E.GL_INT: "i", E.GL_UNSIGNED_INT: "ui"}


def _normalized_immediate(v: np.ndarray, t: int) -> np.ndarray:
    """``main/macros.h``'s conversions (glColor*), vectorised."""
    x = v.astype(np.float64)
    if t == E.GL_UNSIGNED_BYTE:
        # _mesa_ubyte_to_float_color_tab: correctly rounded u / 255
        return (v.astype(F32) / F32(255.0)).astype(F32)
    if t == E.GL_UNSIGNED_SHORT:
        return (v.astype(F32) * F32(F32(1.0) / F32(65535.0))).astype(F32)
    if t in (E.GL_BYTE, E.GL_SHORT):
        inv = F32(F32(1.0) / F32(255.0 if t == E.GL_BYTE else 65535.0))
        return ((F32(2.0) * v.astype(F32) + F32(1.0)).astype(F32) * inv).astype(F32)
    if t == E.GL_UNSIGNED_INT:
        return (x * (1.0 / 4294967295.0)).astype(F32)
    if t == E.GL_INT:
        two_i = (F32(2.0) * v.astype(F32)).astype(F32)
        return (((two_i + F32(1.0)).astype(F32)).astype(np.float64) * (1.0 / 4294967294.0)).astype(F32)
    raise AssertionError(t)


def fetch(arr: VertexArray, indices, defaults=(0.0, 0.0, 0.0, 1.0), conversion: str = "draw",
          what: str = "draw") -> np.ndarray:
    """The attribute of elements ``indices`` as float32 (n, 4).

    Parameters
    ----------
    arr : VertexArray
        The (enabled) array.
    indices : array_like
        Element numbers.
    defaults : tuple
        The values of components the array does not have.
    conversion : {"draw", "immediate"}
        Which of Mesa's two conversions applies (module docstring).
    what : str
        The calling entry point, for messages.
    """
    if conversion == "immediate" and arr.type in PACKED_TYPES:
        # measured: Mesa 22.3's glArrayElement (api_arrayelt.c) returns garbage for packed arrays
        raise NotImplementedError(f"{what}: packed 2_10_10_10 arrays through glArrayElement / display lists "
                                  "(Mesa 22.3 reads them wrongly there)")
    comps = _components(arr, indices, what)
    t = arr.type
    if arr.normalized and t not in (E.GL_FLOAT, E.GL_DOUBLE, E.GL_HALF_FLOAT):
        vals = (_normalized_draw if conversion == "draw" else _normalized_immediate)(comps, t)
    else:
        vals = comps.astype(F32)
    if arr.bgra:
        vals = vals[:, [2, 1, 0, 3]]
    out = np.tile(np.asarray(defaults, F32), (vals.shape[0], 1))
    out[:, :vals.shape[1]] = vals
    return out
