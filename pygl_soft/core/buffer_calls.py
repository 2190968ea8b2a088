"""Buffer objects: glGenBuffers, glBindBuffer, glBufferData, glBufferSubData, glGetBufferSubData,
glGetBufferParameteriv, glDeleteBuffers, glIsBuffer.

Validation as ``src/mesa/main/bufferobj.c`` (Mesa 22.3), measured on llvmpipe:

* glGenBuffers reserves names; the object exists only once bound, so
  glIsBuffer of a generated, never bound name is GL_FALSE. Binding a name
  never generated creates it (compatibility profile); names are never
  reused (``NameTable``).
* glBindBuffer: an unknown target is GL_INVALID_ENUM.
* glBufferData: target (INVALID_ENUM), then no buffer bound
  (INVALID_OPERATION), then size < 0 (INVALID_VALUE), then usage
  (INVALID_ENUM). Without data the store reads back as zeros (measured).
* glBufferSubData / glGetBufferSubData: target, no buffer
  (INVALID_OPERATION), offset < 0 or size < 0 or offset + size > the
  buffer's size (INVALID_VALUE).
* glDeleteBuffers: n < 0 is INVALID_VALUE; a deleted buffer is unbound
  from every binding point and from the vertex arrays that use it (their
  GL_*_ARRAY_BUFFER_BINDING reads 0, measured).

Only the vertex targets (GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER) take
part in drawing; GL_PIXEL_PACK_BUFFER is written by glReadPixels
(core/readpixels.py; glGetTexImage does not write buffers yet and raises
NotImplementedError while one is bound); binding a non-zero buffer to
GL_PIXEL_UNPACK_BUFFER raises NotImplementedError (the uploads do not read
buffers yet). PyOpenGL's call shapes are followed:
``glBufferData(target, size, data, usage)`` or ``(target, data, usage)``,
``glBufferSubData(target, offset, size, data)`` or ``(target, offset, data)``.
"""
from __future__ import annotations

import numpy as np

from . import enums as E
from .entry import entry
from .errors import invalid_enum, invalid_operation, invalid_value

__all__ = ["glGenBuffers", "glBindBuffer", "glBufferData", "glBufferSubData", "glGetBufferSubData",
           "glGetBufferParameteriv", "glDeleteBuffers", "glIsBuffer"]

#: every target Mesa 22.3 accepts in a 4.5 compatibility context (``get_buffer_target``)
BUFFER_TARGETS = {
    E.GL_ARRAY_BUFFER: E.GL_ARRAY_BUFFER_BINDING, E.GL_ELEMENT_ARRAY_BUFFER: E.GL_ELEMENT_ARRAY_BUFFER_BINDING,
    E.GL_PIXEL_PACK_BUFFER: E.GL_PIXEL_PACK_BUFFER_BINDING, E.GL_PIXEL_UNPACK_BUFFER: E.GL_PIXEL_UNPACK_BUFFER_BINDING,
    E.GL_COPY_READ_BUFFER: 0x8F36, E.GL_COPY_WRITE_BUFFER: 0x8F37, E.GL_QUERY_BUFFER: 0x9193,
    E.GL_DRAW_INDIRECT_BUFFER: 0x8F43, 0x80EE: 0x80EF, E.GL_DISPATCH_INDIRECT_BUFFER: 0x90EF,
    E.GL_TRANSFORM_FEEDBACK_BUFFER: 0x8C8F, E.GL_TEXTURE_BUFFER: 0x8C2A, E.GL_UNIFORM_BUFFER: 0x8A28,
    E.GL_SHADER_STORAGE_BUFFER: 0x90D3, E.GL_ATOMIC_COUNTER_BUFFER: 0x92C1,
}

_PIXEL_TARGETS = {E.GL_PIXEL_PACK_BUFFER, E.GL_PIXEL_UNPACK_BUFFER}

USAGES = {E.GL_STREAM_DRAW, E.GL_STREAM_READ, E.GL_STREAM_COPY, E.GL_STATIC_DRAW, E.GL_STATIC_READ,
          E.GL_STATIC_COPY, E.GL_DYNAMIC_DRAW, E.GL_DYNAMIC_READ, E.GL_DYNAMIC_COPY}


class BufferObject:
    """A buffer object's data store (a flat ``uint8`` array) and usage."""

    def __init__(self, name: int):
        self.name = name
        self.data = np.zeros(0, np.uint8)
        self.usage = E.GL_STATIC_DRAW


def client_bytes(data, what: str) -> np.ndarray:
    """The bytes of client data as a flat ``uint8`` array (a view of a contiguous numpy array).

    Accepts numpy arrays, bytes, bytearray and memoryview (as PyOpenGL
    passes a void pointer: raw memory, whatever the dtype).
    """
    if isinstance(data, np.ndarray):
        return np.ascontiguousarray(data).reshape(-1).view(np.uint8)
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(bytes(data), np.uint8)
    raise TypeError(f"{what}: client data must be a numpy array or bytes, not {type(data).__name__}")


def _binding(ctx, target: int, what: str):
    """The buffer bound to ``target`` (None when 0); INVALID_ENUM for an unknown target."""
    target = int(target)
    if target not in BUFFER_TARGETS:
        raise invalid_enum(f"{what}(target=0x{target:04X})")
    return ctx.buffer_bindings.get(target)


def _bound(ctx, target: int, what: str) -> BufferObject:
    buf = _binding(ctx, target, what)
    if buf is None:
        raise invalid_operation(f"{what}(no buffer bound)")
    return buf


@entry(default=None)
def glGenBuffers(ctx, n):
    """Reserve ``n`` buffer names (an int for n == 1, else a uint32 array, as PyOpenGL returns)."""
    n = int(n)
    if n < 0:
        raise invalid_value("glGenBuffers(n < 0)")
    names = ctx.buffers.allocate(n)
    if n == 1:
        return np.uint32(names[0])
    return np.array(names, np.uint32)


@entry()
def glBindBuffer(ctx, target, buffer):
    """Bind ``buffer`` (0 unbinds) to ``target``, creating the object on first bind."""
    target, name = int(target), int(buffer)
    _binding(ctx, target, "glBindBuffer")
    if name == 0:
        ctx.buffer_bindings[target] = None
        return
    if target == E.GL_PIXEL_UNPACK_BUFFER:
        raise NotImplementedError("glBindBuffer: pixel unpack buffers are not modelled yet")
    buf = ctx.buffers.get(name)
    if buf is None:
        buf = BufferObject(name)
        ctx.buffers.insert(name, buf)
    ctx.buffer_bindings[target] = buf


def _split_data_args(args, what):
    """PyOpenGL's (size, data, usage) or (data, usage)."""
    if len(args) == 3:
        return args
    if len(args) == 2:
        return None, args[0], args[1]
    raise TypeError(f"{what} takes (target, size, data, usage) or (target, data, usage)")


@entry()
def glBufferData(ctx, target, *args):
    """Create the data store of the buffer bound to ``target`` (``data`` None: zeros)."""
    size, data, usage = _split_data_args(args, "glBufferData")
    buf = _bound(ctx, target, "glBufferData")
    raw = None if data is None else client_bytes(data, "glBufferData")
    if size is None:
        size = 0 if raw is None else raw.size
    size = int(size)
    if size < 0:
        raise invalid_value("glBufferData(size < 0)")
    if int(usage) not in USAGES:
        raise invalid_enum(f"glBufferData(usage=0x{int(usage):04X})")
    if raw is not None and raw.size < size:
        raise ValueError(f"glBufferData: size {size} but the data has only {raw.size} bytes")
    store = np.zeros(size, np.uint8)
    if raw is not None:
        store[:] = raw[:size]
    buf.data = store
    buf.usage = int(usage)


def _range(buf, offset, size, what):
    if offset < 0 or size < 0:
        raise invalid_value(f"{what}(offset or size < 0)")
    if offset + size > buf.data.size:
        raise invalid_value(f"{what}(offset {offset} + size {size} > buffer size {buf.data.size})")


@entry()
def glBufferSubData(ctx, target, offset, *args):
    """Replace part of the bound buffer's data: ``(size, data)`` or ``(data,)``."""
    if len(args) == 1:
        size, data = None, args[0]
    elif len(args) == 2:
        size, data = args
    else:
        raise TypeError("glBufferSubData takes (target, offset, size, data) or (target, offset, data)")
    buf = _bound(ctx, target, "glBufferSubData")
    raw = client_bytes(data, "glBufferSubData")
    size = raw.size if size is None else int(size)
    offset = int(offset)
    _range(buf, offset, size, "glBufferSubData")
    if raw.size < size:
        raise ValueError(f"glBufferSubData: size {size} but the data has only {raw.size} bytes")
    buf.data[offset:offset + size] = raw[:size]


@entry(default=None)
def glGetBufferSubData(ctx, target, offset, size):
    """Return ``size`` bytes of the bound buffer from ``offset`` (a uint8 array, as PyOpenGL)."""
    buf = _bound(ctx, target, "glGetBufferSubData")
    offset, size = int(offset), int(size)
    _range(buf, offset, size, "glGetBufferSubData")
    return buf.data[offset:offset + size].copy()


@entry(default=np.int32(0))
def glGetBufferParameteriv(ctx, target, pname):
    """GL_BUFFER_SIZE, GL_BUFFER_USAGE, GL_BUFFER_ACCESS, GL_BUFFER_MAPPED of the bound buffer.

    GL_BUFFER_USAGE comes back as a 4-element array: PyOpenGL's size table
    gives it 4 values (measured).
    """
    buf = _bound(ctx, target, "glGetBufferParameteriv")
    pname = int(pname)
    if pname == E.GL_BUFFER_SIZE:
        return np.int32(buf.data.size)
    if pname == E.GL_BUFFER_USAGE:
        return np.array([buf.usage, 0, 0, 0], np.int32)
    if pname == E.GL_BUFFER_ACCESS:
        return np.int32(E.GL_READ_WRITE)
    if pname == E.GL_BUFFER_MAPPED:
        return np.int32(0)
    raise invalid_enum(f"glGetBufferParameteriv(pname=0x{pname:04X})")


@entry()
def glDeleteBuffers(ctx, n, buffers):
    """Delete buffers: unbound from every target and from the arrays that use them."""
    n = int(n)
    if n < 0:
        raise invalid_value("glDeleteBuffers(n < 0)")
    names = [int(v) for v in np.asarray(buffers).reshape(-1)[:n]]
    for name in names:
        buf = ctx.buffers.get(name)
        if buf is None:
            continue
        for target, bound in list(ctx.buffer_bindings.items()):
            if bound is buf:
                ctx.buffer_bindings[target] = None
        for arr in _all_arrays(ctx):
            if arr.buffer is buf:
                arr.buffer = None
        ctx.buffers.remove(name)


def _all_arrays(ctx):
    a = ctx.arrays
    return [a.vertex, a.normal, a.color, a.secondary_color, a.fog_coord, a.index, a.edge_flag, *a.texcoord]


@entry(default=np.uint8(0))
def glIsBuffer(ctx, buffer):
    """GL_TRUE for a buffer that was bound at least once and not deleted."""
    return np.uint8(ctx.buffers.get(int(buffer)) is not None)


def _register_queries():
    from . import queries

    for target, pname in BUFFER_TARGETS.items():
        queries.register(pname, lambda ctx, target=target: [
            ctx.buffer_bindings.get(target).name if ctx.buffer_bindings.get(target) is not None else 0])


_register_queries()
