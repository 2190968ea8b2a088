"""Vertex arrays: the gl*Pointer calls, client state, glDrawArrays / glDrawElements / glDrawRangeElements,
glArrayElement, glInterleavedArrays.

Validation follows ``src/mesa/main/varray.c`` and ``draw.c`` (Mesa 22.3),
measured on llvmpipe:

* gl*Pointer: a negative stride or one above GL_MAX_VERTEX_ATTRIB_STRIDE
  (2048) records GL_INVALID_VALUE **and the call still goes on**
  (``validate_array`` returns nothing; measured: glVertexPointer(3, FLOAT,
  -4, p) is INVALID_VALUE and VERTEX_ARRAY_STRIDE then reads -4). Then a
  type the call does not take is INVALID_ENUM, a GL_BGRA size with a type
  other than UNSIGNED_BYTE / 2_10_10_10 is INVALID_OPERATION, a size out
  of range INVALID_VALUE, a 2_10_10_10 type with size != 4
  INVALID_OPERATION; any of these leaves the array as it was.
* glClientActiveTexture(unit >= 8) and an unknown glEnableClientState
  capability are INVALID_ENUM.
* draws: count < 0 is INVALID_VALUE, then a mode above GL_PATCHES is
  INVALID_ENUM and GL_PATCHES (no tessellation) INVALID_OPERATION, then
  for elements a type other than UNSIGNED_BYTE / SHORT / INT INVALID_ENUM;
  glDrawRangeElements checks end < start (INVALID_VALUE) first. A negative
  ``first`` is not an error (measured). An element-buffer offset that is
  not a multiple of the index size, or past the buffer's end, draws
  nothing without an error (``_mesa_validated_drawrangeelements``).
* glInterleavedArrays: stride < 0 INVALID_VALUE, format INVALID_ENUM; it
  disables the edge-flag and index arrays and sets the texture-coordinate
  (client active unit), colour, normal and vertex arrays
  (``_mesa_get_interleaved_layout``).

Pointers follow PyOpenGL: glVertexPointer, glColorPointer,
glTexCoordPointer, glNormalPointer and glDrawElements convert a numpy
array (or list) to the GL type (no copy when it already has it: the draw
reads the live array, as GL reads client memory); glSecondaryColorPointer,
glFogCoordPointer, glInterleavedArrays and glDrawRangeElements take the
array's raw bytes. With a buffer bound the pointer is an offset: ``None``
or ``ctypes.c_void_p(offset)``.

Attribute conversion is :mod:`pygl_soft.pipeline.arrays`. A draw reads
positions, colours, texture coordinates, normals (texgen), fog
coordinates and secondary colours; the last two reach the fragment stages
the way glFogCoord / glSecondaryColor inside glBegin/glEnd do
(``fragstate.vertex_events``). glDrawElements and glDrawRangeElements draw
indexed (GL_QUADS split as (0, 1, 3), (1, 2, 3), :mod:`pygl_soft.pipeline.draw`).
"""
from __future__ import annotations

import ctypes

import numpy as np

from . import enums as E
from .entry import entry
from .errors import invalid_enum, invalid_operation, invalid_value
from ..pipeline import arrays as A
from ..pipeline.state import MAX_TEXTURE_COORDS

F32 = np.float32

__all__ = ["glVertexPointer", "glColorPointer", "glTexCoordPointer", "glNormalPointer",
           "glSecondaryColorPointer", "glFogCoordPointer", "glEnableClientState", "glDisableClientState",
           "glClientActiveTexture", "glDrawArrays", "glDrawElements", "glDrawRangeElements", "glArrayElement",
           "glInterleavedArrays"]

_MAX_STRIDE = 2048  # GL_MAX_VERTEX_ATTRIB_STRIDE of llvmpipe
GL_PATCHES = 0xE

_B, _UB, _S, _US, _I, _UI = E.GL_BYTE, E.GL_UNSIGNED_BYTE, E.GL_SHORT, E.GL_UNSIGNED_SHORT, E.GL_INT, E.GL_UNSIGNED_INT
_H, _F, _D = E.GL_HALF_FLOAT, E.GL_FLOAT, E.GL_DOUBLE
_P = tuple(A.PACKED_TYPES)

#: legal types (``legalTypes`` of each _mesa_*Pointer, desktop GL)
_VERTEX_TYPES = {_S, _I, _F, _D, _H, *_P}
_COLOR_TYPES = {_B, _UB, _S, _US, _I, _UI, _H, _F, _D, *_P}
_TEXCOORD_TYPES = {_S, _I, _H, _F, _D, *_P}
_NORMAL_TYPES = {_B, _S, _I, _H, _F, _D, *_P}
_FOG_TYPES = {_H, _F, _D}

_CLIENT_CAPS = {E.GL_VERTEX_ARRAY, E.GL_NORMAL_ARRAY, E.GL_COLOR_ARRAY, E.GL_INDEX_ARRAY,
                E.GL_TEXTURE_COORD_ARRAY, E.GL_EDGE_FLAG_ARRAY, E.GL_FOG_COORD_ARRAY, E.GL_SECONDARY_COLOR_ARRAY}


# --------------------------------------------------------------------------
# pointers

def _pointer_source(ctx, pointer, type_, convert: bool, what: str):
    """(buffer, memory, offset, address) for a pointer argument, PyOpenGL-style (module docstring)."""
    buf = ctx.buffer_bindings.get(E.GL_ARRAY_BUFFER)
    return _resolve(buf, pointer, type_, convert, what)


def _resolve(buf, pointer, type_, convert, what):
    if pointer is None:
        return buf, None, 0, None
    if isinstance(pointer, ctypes.c_void_p):
        value = int(pointer.value or 0)
        if buf is not None:
            return buf, None, value, None
        return None, None, 0, (value or None)
    if isinstance(pointer, (bool, int, np.integer)):
        raise TypeError(f"{what}: an integer pointer is ambiguous (PyOpenGL makes it a one-element array); "
                        "pass ctypes.c_void_p(offset) for a buffer offset, or the data as an array")
    if buf is not None:
        raise TypeError(f"{what}: client data given while a buffer is bound to GL_ARRAY_BUFFER (GL would read "
                        "the pointer as an offset); pass None or ctypes.c_void_p(offset)")
    return None, _client_memory(pointer, type_, convert, what), 0, None


def _client_memory(pointer, type_, convert, what):
    from .buffer_calls import client_bytes

    if isinstance(pointer, (list, tuple)):
        if not convert or type_ not in A.COMPONENT_DTYPES:
            raise TypeError(f"{what}: a list needs a conversion PyOpenGL does not make here; pass an array")
        return np.asarray(pointer, A.COMPONENT_DTYPES[type_]).reshape(-1).view(np.uint8)
    if convert and isinstance(pointer, np.ndarray) and type_ in A.COMPONENT_DTYPES:
        # PyOpenGL's AsArrayOfType: the array in the GL type (the same array when it has it)
        return np.ascontiguousarray(pointer, A.COMPONENT_DTYPES[type_]).reshape(-1).view(np.uint8)
    return client_bytes(pointer, what)


def _check_array(ctx, what, legal, size, size_min, size_max, type_, stride, bgra_ok=False):
    """Mesa's validate_array (recorded, not fatal) + validate_array_format (fatal). Returns (size, bgra)."""
    if stride < 0:
        ctx.record_error(E.GL_INVALID_VALUE, f"{what}(stride={stride})")
    elif stride > _MAX_STRIDE:
        ctx.record_error(E.GL_INVALID_VALUE, f"{what}(stride={stride} > GL_MAX_VERTEX_ATTRIB_STRIDE)")
    bgra = bgra_ok and size == E.GL_BGRA
    if bgra:
        size = 4
    if type_ not in legal:
        raise invalid_enum(f"{what}(type=0x{type_:04X})")
    if bgra:
        if type_ not in (E.GL_UNSIGNED_BYTE, *_P):
            raise invalid_operation(f"{what}(size=GL_BGRA and type=0x{type_:04X})")
    elif size < size_min or size > size_max or size > 4:
        raise invalid_value(f"{what}(size={size})")
    if type_ in A.PACKED_TYPES and size != 4:
        raise invalid_operation(f"{what}(size={size})")
    return size, bgra


def _set_pointer(ctx, arr, what, legal, size, size_min, size_max, type_, stride, pointer, convert,
                 bgra_ok=False):
    size, type_, stride = int(size), int(type_), int(stride)
    source = None
    if type_ in legal:
        source = _pointer_source(ctx, pointer, type_, convert, what)  # TypeError before any state changes
    size, bgra = _check_array(ctx, what, legal, size, size_min, size_max, type_, stride, bgra_ok)
    arr.size, arr.type, arr.stride, arr.bgra = size, type_, stride, bgra
    arr.buffer, arr.memory, arr.offset, arr.address = source


@entry()
def glVertexPointer(ctx, size, type, stride, pointer):
    """Position array: size 2-4; SHORT, INT, HALF_FLOAT, FLOAT, DOUBLE, 2_10_10_10."""
    _set_pointer(ctx, ctx.arrays.vertex, "glVertexPointer", _VERTEX_TYPES, size, 2, 4, type, stride, pointer,
                 True)


@entry()
def glColorPointer(ctx, size, type, stride, pointer):
    """Colour array: size 3, 4 or GL_BGRA; every integer type normalised."""
    _set_pointer(ctx, ctx.arrays.color, "glColorPointer", _COLOR_TYPES, size, 3, 4, type, stride, pointer, True,
                 bgra_ok=True)


@entry()
def glTexCoordPointer(ctx, size, type, stride, pointer):
    """Texture-coordinate array of the client active unit: size 1-4."""
    arr = ctx.arrays.texcoord[ctx.arrays.client_active]
    _set_pointer(ctx, arr, "glTexCoordPointer", _TEXCOORD_TYPES, size, 1, 4, type, stride, pointer, True)


@entry()
def glNormalPointer(ctx, type, stride, pointer):
    """Normal array (state only: lighting and texgen are not modelled yet)."""
    _set_pointer(ctx, ctx.arrays.normal, "glNormalPointer", _NORMAL_TYPES, 3, 3, 3, type, stride, pointer, True)


@entry()
def glSecondaryColorPointer(ctx, size, type, stride, pointer):
    """Secondary-colour array (state only); PyOpenGL passes the array's raw bytes."""
    _set_pointer(ctx, ctx.arrays.secondary_color, "glSecondaryColorPointer", _COLOR_TYPES, size, 3, 4, type,
                 stride, pointer, False, bgra_ok=True)


@entry()
def glFogCoordPointer(ctx, type, stride, pointer):
    """Fog-coordinate array (state only); HALF_FLOAT, FLOAT, DOUBLE; raw bytes."""
    _set_pointer(ctx, ctx.arrays.fog_coord, "glFogCoordPointer", _FOG_TYPES, 1, 1, 1, type, stride, pointer,
                 False)


def _client_cap(ctx, cap, what):
    arr = ctx.arrays.by_cap(int(cap)) if int(cap) in _CLIENT_CAPS else None
    if arr is None:
        raise invalid_enum(f"{what}(0x{int(cap):04X})")
    return arr


@entry()
def glEnableClientState(ctx, cap):
    """Enable a client array (GL_TEXTURE_COORD_ARRAY: of the client active unit)."""
    _client_cap(ctx, cap, "glEnableClientState").enabled = True


@entry()
def glDisableClientState(ctx, cap):
    """Disable a client array."""
    _client_cap(ctx, cap, "glDisableClientState").enabled = False


@entry()
def glClientActiveTexture(ctx, texture):
    """Select the unit glTexCoordPointer and GL_TEXTURE_COORD_ARRAY act on (GL_TEXTURE0..7)."""
    unit = (int(texture) - E.GL_TEXTURE0) & 0xFFFFFFFF
    if unit >= MAX_TEXTURE_COORDS:
        raise invalid_enum(f"glClientActiveTexture(texture=0x{int(texture):04X})")
    ctx.arrays.client_active = unit


# --------------------------------------------------------------------------
# gathering vertices

def gather(ctx, indices, conversion: str = "draw", what: str = "draw"):
    """(positions (n, 4), colours (n, 4), texcoords (n, units, 4)) float32 of elements ``indices``.

    Disabled arrays give the current attribute (glColor, glTexCoord).
    ``positions`` is None when GL_VERTEX_ARRAY is disabled (no vertices).
    """
    a = ctx.arrays
    idx = np.asarray(indices, np.int64).reshape(-1)
    n = idx.size
    pos = A.fetch(a.vertex, idx, (0, 0, 0, 1), conversion, what) if a.vertex.enabled else None
    if a.color.enabled:
        col = A.fetch(a.color, idx, (0, 0, 0, 1), conversion, what)
    else:
        col = np.tile(ctx.ff.color, (n, 1)).astype(F32)
    tc = np.tile(ctx.ff.texcoord[None, :, :], (n, 1, 1)).astype(F32)
    for unit, arr in enumerate(a.texcoord):
        if arr.enabled:
            tc[:, unit] = A.fetch(arr, idx, (0, 0, 0, 1), conversion, what)
    return pos, col, tc


def gather_extras(ctx, indices, conversion: str = "draw", what: str = "draw") -> dict:
    """The other enabled arrays of elements ``indices``: ``normal`` (n, 3), ``fog`` (n,), ``secondary`` (n, 4).

    Only the enabled arrays appear (a missing one means: the current value).
    """
    a = ctx.arrays
    idx = np.asarray(indices, np.int64).reshape(-1)
    out = {}
    if a.normal.enabled:
        out["normal"] = A.fetch(a.normal, idx, (0, 0, 0, 1), conversion, what)[:, :3]
    if a.fog_coord.enabled:
        out["fog"] = A.fetch(a.fog_coord, idx, (0, 0, 0, 1), conversion, what)[:, 0]
    if a.secondary_color.enabled:
        sec = A.fetch(a.secondary_color, idx, (0, 0, 0, 1), conversion, what)
        sec[:, 3] = 1.0  # the secondary colour's alpha is not used (always 1 here, as glSecondaryColor)
        out["secondary"] = sec
    return out


def feed_extras(ctx, extras: dict):
    """Hand per-vertex fog coordinates / secondary colours to the fragment stages, as glFogCoord and
    glSecondaryColor inside glBegin/glEnd do (``fragstate.vertex_events``); returns the normals or None."""
    if "fog" in extras or "secondary" in extras:
        from ..pipeline.fragstate import fragment_state

        fs = fragment_state(ctx)
        for kind, conv in (("fog", float), ("secondary", lambda v: tuple(float(c) for c in v))):
            if kind in extras:
                fs.vertex_events[kind][:] = [(i, conv(v), None) for i, v in enumerate(extras[kind])]
    return extras.get("normal")


def _validate_mode(mode):
    if mode >= 32 or mode > GL_PATCHES:
        raise invalid_enum(f"draw(mode=0x{mode:04X})")
    if mode == GL_PATCHES:
        raise invalid_operation("draw(mode=GL_PATCHES without a tessellation program)")


def validate_draw(mode, count):
    """Mesa's validate_draw_arrays: count, then mode."""
    if count < 0:
        raise invalid_value(f"draw(count={count} < 0)")
    _validate_mode(mode)
    # _mesa_valid_prim_mode: a supported mode on an incomplete framebuffer is DrawGLError
    from .entry import current_context
    from .fbo_objects import check_draw_complete

    check_draw_complete(current_context(), "draw")


def validate_elements(mode, count, type_):
    """validate_DrawElements_common: count, mode, then the index type."""
    validate_draw(mode, count)
    if type_ not in (E.GL_UNSIGNED_BYTE, E.GL_UNSIGNED_SHORT, E.GL_UNSIGNED_INT):
        raise invalid_enum(f"glDrawElements(type=0x{type_:04X})")


def _state_update(ctx):
    # _mesa_DrawArrays: _mesa_update_state runs before the arguments are checked (as glBegin's)
    from ..pipeline.validate import update_state

    update_state(ctx)


def _draw_indices(ctx, mode, idx, indexed=False):
    from ..pipeline.draw import draw_arrays

    if idx.size == 0 or not ctx.arrays.vertex.enabled:
        return  # no position array: no vertices are generated
    lo, hi = int(idx.min()), int(idx.max())
    elements = None
    if hi - lo < idx.size - 1:
        # shared vertices: each is fetched and transformed once (the vertex stage is a function of
        # the vertex alone), then the elements pick theirs, as llvmpipe's vertex cache does
        idx, elements = np.arange(lo, hi + 1, dtype=np.int64), idx - lo
    pos, col, tc = gather(ctx, idx)
    normals = feed_extras(ctx, gather_extras(ctx, idx))
    # the vertex format is the enabled arrays (_VaryingInputs): a disabled colour or texture
    # coordinate array leaves the fragment shader reading the current value as a constant
    a = ctx.arrays
    varying = (a.color.enabled, {u for u, arr in enumerate(a.texcoord) if arr.enabled})
    draw_arrays(ctx, mode, pos, col, tc, normals=normals, indexed=indexed, varying=varying, elements=elements)


@entry()
def glDrawArrays(ctx, mode, first, count):
    """Draw elements ``first .. first + count - 1`` of the enabled arrays."""
    mode, first, count = int(mode), int(first), int(count)
    _state_update(ctx)
    validate_draw(mode, count)
    _draw_indices(ctx, mode, np.arange(first, first + count, dtype=np.int64))


_INDEX_DTYPES = {E.GL_UNSIGNED_BYTE: np.dtype(np.uint8), E.GL_UNSIGNED_SHORT: np.dtype("<u2"),
                 E.GL_UNSIGNED_INT: np.dtype("<u4")}


def element_indices(ctx, count, type_, indices, convert, what):
    """The ``count`` indices as int64, from the element buffer or client memory; None: nothing drawn."""
    dtype = _INDEX_DTYPES[type_]
    buf = ctx.buffer_bindings.get(E.GL_ELEMENT_ARRAY_BUFFER)
    if buf is not None:
        _, _, offset, _ = _resolve(buf, indices, type_, convert, what)
        if offset % dtype.itemsize or offset > buf.data.size:
            return None  # misaligned or past the end: the draw is skipped, no error
        data = buf.data[offset:]
    else:
        if indices is None or isinstance(indices, ctypes.c_void_p):
            raise ValueError(f"{what}: no element buffer bound and no index data given")
        _, data, _, _ = _resolve(None, indices, type_, convert, what)
    need = count * dtype.itemsize
    if data.size < need:
        raise ValueError(f"{what}: {count} indices need {need} bytes, the data has {data.size}")
    return np.ascontiguousarray(data[:need]).view(dtype).astype(np.int64)


@entry()
def glDrawElements(ctx, mode, count, type, indices):
    """Draw ``count`` elements whose numbers are ``indices`` (UNSIGNED_BYTE/SHORT/INT)."""
    mode, count, type_ = int(mode), int(count), int(type)
    _state_update(ctx)
    validate_elements(mode, count, type_)
    if count == 0:
        return
    idx = element_indices(ctx, count, type_, indices, True, "glDrawElements")
    if idx is not None:
        _draw_indices(ctx, mode, idx, indexed=True)


@entry()
def glDrawRangeElements(ctx, mode, start, end, count, type, indices):
    """glDrawElements with the promise that every index is in [start, end] (not checked, as Mesa)."""
    mode, count, type_ = int(mode), int(count), int(type)
    start, end = int(start) & 0xFFFFFFFF, int(end) & 0xFFFFFFFF
    _state_update(ctx)
    if end < start:
        raise invalid_value("glDrawRangeElements(end < start)")
    validate_elements(mode, count, type_)
    if count == 0:
        return
    idx = element_indices(ctx, count, type_, indices, False, "glDrawRangeElements")
    if idx is not None:
        _draw_indices(ctx, mode, idx, indexed=True)


def array_element_values(ctx, i):
    """What glArrayElement(i) issues: (colour or None, {unit: texcoord}, position or None), immediate conversion."""
    if i < 0:
        raise ValueError(f"glArrayElement: negative element {i}")
    a = ctx.arrays
    idx = np.array([i], np.int64)
    color = A.fetch(a.color, idx, (0, 0, 0, 1), "immediate", "glArrayElement")[0] if a.color.enabled else None
    tcs = {u: A.fetch(arr, idx, (0, 0, 0, 1), "immediate", "glArrayElement")[0]
           for u, arr in enumerate(a.texcoord) if arr.enabled}
    pos = A.fetch(a.vertex, idx, (0, 0, 0, 1), "immediate", "glArrayElement")[0] if a.vertex.enabled else None
    extras = {k: v[0] for k, v in gather_extras(ctx, idx, "immediate", "glArrayElement").items()}
    return color, tcs, pos, extras


def apply_array_element(ctx, values):
    """Issue glArrayElement's attributes: the current colour / texcoords, then the vertex (api_arrayelt.c)."""
    from .immediate_calls import _vertex

    color, tcs, pos, extras = values
    if "normal" in extras:
        ctx.ff.normal = np.array(extras["normal"], F32)
    if color is not None:
        ctx.ff.color = np.array(color, F32)
    if "secondary" in extras:
        from .secondary_calls import _set_secondary

        _set_secondary(ctx, [float(v) for v in extras["secondary"][:3]], "f")
    if "fog" in extras:
        from .fog_calls import _fog_coord

        _fog_coord(ctx, float(extras["fog"]))
    for unit, tc in tcs.items():
        ctx.ff.texcoord[unit] = tc
    if pos is not None:
        _vertex(ctx, list(pos))


@entry()
def glArrayElement(ctx, i):
    """Issue element ``i`` of the enabled arrays as glColor / glTexCoord / glVertex calls would."""
    apply_array_element(ctx, array_element_values(ctx, int(i)))


# --------------------------------------------------------------------------
# glInterleavedArrays

_f = 4
_c = 4  # four unsigned bytes take one float's room
#: format -> (tcomps, ccomps, ctype, ncomps, vcomps, toff, coff, noff, voff, defstride) (varray.c)
_LAYOUTS = {
    E.GL_V2F: (0, 0, None, 0, 2, 0, 0, 0, 0, 2 * _f),
    E.GL_V3F: (0, 0, None, 0, 3, 0, 0, 0, 0, 3 * _f),
    E.GL_C4UB_V2F: (0, 4, _UB, 0, 2, 0, 0, 0, _c, _c + 2 * _f),
    E.GL_C4UB_V3F: (0, 4, _UB, 0, 3, 0, 0, 0, _c, _c + 3 * _f),
    E.GL_C3F_V3F: (0, 3, _F, 0, 3, 0, 0, 0, 3 * _f, 6 * _f),
    E.GL_N3F_V3F: (0, 0, None, 3, 3, 0, 0, 0, 3 * _f, 6 * _f),
    E.GL_C4F_N3F_V3F: (0, 4, _F, 3, 3, 0, 0, 4 * _f, 7 * _f, 10 * _f),
    E.GL_T2F_V3F: (2, 0, None, 0, 3, 0, 0, 0, 2 * _f, 5 * _f),
    E.GL_T4F_V4F: (4, 0, None, 0, 4, 0, 0, 0, 4 * _f, 8 * _f),
    E.GL_T2F_C4UB_V3F: (2, 4, _UB, 0, 3, 0, 2 * _f, 0, _c + 2 * _f, _c + 5 * _f),
    E.GL_T2F_C3F_V3F: (2, 3, _F, 0, 3, 0, 2 * _f, 0, 5 * _f, 8 * _f),
    E.GL_T2F_N3F_V3F: (2, 0, None, 3, 3, 0, 0, 2 * _f, 5 * _f, 8 * _f),
    E.GL_T2F_C4F_N3F_V3F: (2, 4, _F, 3, 3, 0, 2 * _f, 6 * _f, 9 * _f, 12 * _f),
    E.GL_T4F_C4F_N3F_V4F: (4, 4, _F, 3, 4, 0, 4 * _f, 8 * _f, 11 * _f, 15 * _f),
}


def _interleaved_set(arr, size, type_, stride, source, extra):
    buf, memory, offset, address = source
    arr.enabled = True
    arr.size, arr.type, arr.stride, arr.bgra = size, type_, stride, False
    arr.buffer, arr.memory, arr.offset = buf, memory, offset + extra
    arr.address = None if address is None else address + extra


@entry()
def glInterleavedArrays(ctx, format, stride, pointer):
    """Set up the arrays of one of the 14 interleaved formats (raw bytes of ``pointer``)."""
    fmt, stride = int(format), int(stride)
    if stride < 0:
        raise invalid_value("glInterleavedArrays(stride)")
    if fmt not in _LAYOUTS:
        raise invalid_enum(f"glInterleavedArrays(format=0x{fmt:04X})")
    tcomps, ccomps, ctype, ncomps, vcomps, toff, coff, noff, voff, defstride = _LAYOUTS[fmt]
    stride = stride or defstride
    source = _pointer_source(ctx, pointer, _F, False, "glInterleavedArrays")
    a = ctx.arrays
    a.edge_flag.enabled = False
    a.index.enabled = False
    tex = a.texcoord[a.client_active]
    if tcomps:
        _interleaved_set(tex, tcomps, _F, stride, source, toff)
    else:
        tex.enabled = False
    if ccomps:
        _interleaved_set(a.color, ccomps, ctype, stride, source, coff)
    else:
        a.color.enabled = False
    if ncomps:
        _interleaved_set(a.normal, 3, _F, stride, source, noff)
    else:
        a.normal.enabled = False
    _interleaved_set(a.vertex, vcomps, _F, stride, source, voff)


# --------------------------------------------------------------------------
# queries

def _register_queries():
    from . import queries

    reg = queries.register
    a = lambda ctx: ctx.arrays  # noqa: E731
    tex = lambda ctx: ctx.arrays.texcoord[ctx.arrays.client_active]  # noqa: E731
    for prefix, get in (("VERTEX", lambda c: a(c).vertex), ("COLOR", lambda c: a(c).color),
                        ("SECONDARY_COLOR", lambda c: a(c).secondary_color), ("TEXTURE_COORD", tex)):
        reg(getattr(E, f"GL_{prefix}_ARRAY_SIZE"), lambda c, get=get: [get(c).reported_size])
    for prefix, get in (("VERTEX", lambda c: a(c).vertex), ("COLOR", lambda c: a(c).color),
                        ("SECONDARY_COLOR", lambda c: a(c).secondary_color), ("TEXTURE_COORD", tex),
                        ("NORMAL", lambda c: a(c).normal), ("FOG_COORD", lambda c: a(c).fog_coord)):
        reg(getattr(E, f"GL_{prefix}_ARRAY_TYPE"), lambda c, get=get: [get(c).type])
        reg(getattr(E, f"GL_{prefix}_ARRAY_STRIDE"), lambda c, get=get: [get(c).stride])
        reg(getattr(E, f"GL_{prefix}_ARRAY_BUFFER_BINDING"), lambda c, get=get: [get(c).buffer_name])
    for cap in _CLIENT_CAPS:
        reg(cap, lambda c, cap=cap: [int(c.arrays.by_cap(cap).enabled)])
    reg(E.GL_CLIENT_ACTIVE_TEXTURE, lambda c: [E.GL_TEXTURE0 + c.arrays.client_active])
    reg(0x82E5, lambda c: [_MAX_STRIDE])  # GL_MAX_VERTEX_ATTRIB_STRIDE


_register_queries()
