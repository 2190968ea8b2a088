"""glReadPixels and glReadnPixels: the read framebuffer into client memory or a pack buffer.

Followed: ``read_pixels`` / ``_mesa_readpixels`` in Mesa 22.3's
``src/mesa/main/readpix.c``. llvmpipe prefers no blit-based transfers, so
``st_ReadPixels`` always falls back to ``_mesa_readpixels``, on the CPU:

* **errors**, in Mesa's order: width or height < 0 (GL_INVALID_VALUE); an
  incomplete read framebuffer (GL_INVALID_FRAMEBUFFER_OPERATION); no
  renderbuffer for the format (``_mesa_get_read_renderbuffer_for_format``:
  colour formats the colour read buffer, depth and depth/stencil formats the
  depth buffer, every other enum -- bad ones included -- the stencil buffer:
  GL_INVALID_OPERATION); ``_mesa_error_check_format_and_type``; the source
  buffers of the format (``_mesa_source_buffer_exists``: GL_COLOR_INDEX and
  GL_YCBCR_MESA are GL_INVALID_OPERATION, GL_DEPTH_STENCIL needs both
  buffers); integer formats from the non-integer colour buffer
  (GL_INVALID_OPERATION). Then the rectangle is clipped
  (``_mesa_clip_readpixels``); only a non-empty clipped read checks the pack
  buffer or ``bufSize`` (``_mesa_validate_pbo_access``, with the *unclipped*
  pack state and the *clipped* size, as Mesa does): out of bounds or an
  offset not a multiple of the type's size is GL_INVALID_OPERATION.
* **clipping**: pixels outside the framebuffer are not written at all --
  the client memory there keeps what it held. ROW_LENGTH becomes the
  requested width and the clipped columns / rows are added to SKIP_PIXELS /
  SKIP_ROWS.
* **colour**: the buffer converted by ``_mesa_format_convert``
  (:func:`pygl_soft.formats.convert.download_bytes` of an image of the
  buffer's format: no clamping, the buffer is UNORM), except GL_LUMINANCE
  and GL_LUMINANCE_ALPHA from an RG, RGB or RGBA buffer, which Mesa computes
  as ``L = clamp(R + G + B, 0, 1)`` in float
  (``_mesa_pack_luminance_from_rgba_float``; unlike glGetTexImage's
  ``L = R``, which a GL_R8 buffer gives). SWAP_BYTES swaps the converted
  image's rows in place (``_mesa_swap_bytes_2d_image``), except on the
  memcpy path, which writes swapped rows.
* **depth** (``read_depth_pixels``): GL_UNSIGNED_INT without SWAP_BYTES
  gives ``z24 << 8 | z24 >> 16`` (``z24_unorm_to_z32_unorm``); every other
  type converts ``(float)(z24 * (1.0 / 0xffffff))`` with
  ``_mesa_pack_depth_span``, row by row (swapping each row as written).
* **stencil** (``_mesa_pack_stencil_span``): the 8-bit index as the type,
  GL_BYTE keeping only the low 7 bits.
* **depth/stencil** (``read_depth_stencil_pixels``): GL_UNSIGNED_INT_24_8
  without swapping is ``z24 << 8 | s``; with it, and for
  GL_FLOAT_32_UNSIGNED_INT_24_8_REV, ``_mesa_pack_depth_stencil_span``, whose
  SWAP_BYTES swaps only the first ``width`` words of each row.

The read framebuffer is ``ctx.read_surfaces`` (:mod:`.surfaces`); besides
its arrays (any may be None: that buffer is missing) these optional
attributes are read: ``status`` (a GL_FRAMEBUFFER_* value or a callable
giving one; default complete), ``read_buffer`` (GL_NONE: no colour buffer
is read -- measured: the renderbuffer check then passes, so a bad type is
still GL_INVALID_ENUM, and the read is GL_INVALID_OPERATION after it; the
window's is ``ctx.fbo.window_read_buffer``), ``color_internal_format`` or
``color_base_format`` (default RGBA: GL_RGBA8; the other 8-bit UNORM
colour buffers -- GL_RGB8 stored R8G8B8X8, RG8, R8, ALPHA8, LUMINANCE8,
LUMINANCE8_ALPHA8, INTENSITY8 -- keep their channels in the RGBA8 working
array, luminance and intensity in red).

PyOpenGL's conventions: without an output array the wrapper first resets
PACK_SWAP_BYTES, PACK_LSB_FIRST, PACK_SKIP_IMAGES, PACK_IMAGE_HEIGHT and sets
PACK_ALIGNMENT to 1, allocates a zeroed array and returns it (``bytes`` for
GL_UNSIGNED_BYTE). With a pack buffer bound the ``array`` argument is the
byte offset into it (an int or a ``ctypes.c_void_p``).

The pixel-transfer state (glPixelTransfer) lives in :mod:`.pixeltransfer`.
A colour scale/bias (IMAGE_SCALE_BIAS_BIT) sends an 8-bit colour read
through ``read_rgba_pixels``' float path (:func:`_color_bytes_transfer`); a
depth scale/bias sends every depth and depth/stencil read through
``_mesa_pack_depth_span`` / ``_mesa_pack_depth_stencil_span``
(:func:`_depth_bytes_transfer`). Stencil reads ignore both. A colour
scale/bias on a float or non-8-bit colour buffer raises NotImplementedError.
"""
from __future__ import annotations

import ctypes
import dataclasses
import functools

import numpy as np

from . import enums as E
from . import pixelstore
from .entry import entry
from .errors import GLErrorSignal, invalid_enum, invalid_operation, invalid_value
from ..formats import client, convert, internal
from ..formats import numeric as N
from ..formats.engine import format_convert
from ..formats.mesa import ArrayFmt

__all__ = ["glReadPixels", "glReadnPixels"]

F32 = np.float32
INT_MAX = 2 ** 31 - 1


@functools.lru_cache(maxsize=None)
def _lookup(internalformat: int):
    """``internal.lookup``, cached (it runs on every read)."""
    return internal.lookup(internalformat)


#: The window's colour buffer storage (surfaces.py keeps RGBA8 working arrays).
_RGBA8 = _lookup(E.GL_RGBA8)
_RGBA_FLOAT = ArrayFmt("f", 32, 4, (0, 1, 2, 3), True)

#: (format, type) pairs ``_mesa_format_matches_format_and_type`` finds equal to
#: the RGBA8 buffer (R8G8B8A8_UNORM) without and with SWAP_BYTES: Mesa then
#: copies rows with memcpy (already swapped, ``swap_folded``).
_MEMCPY = {E.GL_RGBA: {E.GL_UNSIGNED_BYTE, E.GL_UNSIGNED_INT_8_8_8_8_REV},
           client.GL_ABGR_EXT: {E.GL_UNSIGNED_INT_8_8_8_8}}
_MEMCPY_SWAPPED = {E.GL_RGBA: {E.GL_UNSIGNED_INT_8_8_8_8}, client.GL_ABGR_EXT: {E.GL_UNSIGNED_INT_8_8_8_8_REV}}

#: ``renderbuffer_exists``'s colour formats (every other non-depth, non-stencil
#: format -- GL_COLOR_INDEX, GL_YCBCR_MESA -- has no source buffer).
_COLOR_SOURCES = {
    E.GL_RED, E.GL_GREEN, E.GL_BLUE, E.GL_ALPHA, E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA, E.GL_INTENSITY,
    E.GL_RG, E.GL_RGB, E.GL_BGR, E.GL_RGBA, E.GL_BGRA, client.GL_ABGR_EXT, E.GL_RED_INTEGER, E.GL_RG_INTEGER,
    E.GL_GREEN_INTEGER, E.GL_BLUE_INTEGER, E.GL_ALPHA_INTEGER, E.GL_RGB_INTEGER, E.GL_RGBA_INTEGER,
    E.GL_BGR_INTEGER, E.GL_BGRA_INTEGER, E.GL_LUMINANCE_INTEGER_EXT, E.GL_LUMINANCE_ALPHA_INTEGER_EXT,
}


# --------------------------------------------------------------------------
# Entry points


@entry()
def glReadPixels(ctx, x, y, width, height, format, type, array=None):
    """Read a rectangle of the read framebuffer, with PyOpenGL's conventions.

    Parameters
    ----------
    x, y, width, height : int
        The rectangle, in window coordinates of the read framebuffer.
    format, type : int
        The client pixel format and type.
    array : numpy.ndarray, bytearray, int or ctypes.c_void_p, optional
        Without a pack buffer: a writable buffer the pixels are written into
        under the full pack state (only the bytes GL writes change). With
        GL_PIXEL_PACK_BUFFER bound: the byte offset into that buffer.

    Returns
    -------
    bytes, numpy.ndarray or None
        Without ``array``: PyOpenGL's result (``bytes`` for
        GL_UNSIGNED_BYTE, else an array shaped ``(width, height)`` plus a
        component axis where the type holds one value per component), zero
        where nothing was read. With ``array``: None.
    """
    return _read_pixels(ctx, "glReadPixels", x, y, width, height, format, type, INT_MAX, array,
                        owned=array is None)


@entry()
def glReadnPixels(ctx, x, y, width, height, format, type, bufSize, data=None):
    """glReadPixels writing at most ``bufSize`` bytes of client memory (GL 4.5, ``_mesa_ReadnPixelsARB``).

    ``data`` is the output buffer (or the pack buffer offset); a read that
    would write past ``bufSize`` bytes is GL_INVALID_OPERATION and writes
    nothing. Without ``data`` (a null pointer) nothing is written.
    """
    return _read_pixels(ctx, "glReadnPixels", x, y, width, height, format, type, int(bufSize), data,
                        owned=False)


# --------------------------------------------------------------------------
# Validation


def _offset(value) -> int:
    """A pack-buffer offset from what PyOpenGL accepts as a pointer argument."""
    if value is None:
        return 0
    if isinstance(value, ctypes.c_void_p):
        return int(value.value or 0)
    if isinstance(value, (int, np.integer)):
        return int(value)
    raise TypeError(f"glReadPixels: with GL_PIXEL_PACK_BUFFER bound the last argument is a byte offset "
                    f"(int), not {type(value).__name__}")


def _read_buffer(ctx, src) -> int:
    """The read buffer: the surfaces' ``read_buffer``, else the window's (core/fbo_objects.py)."""
    mode = getattr(src, "read_buffer", None)
    if mode is None:
        st = getattr(ctx, "fbo", None)
        if st is not None and getattr(st, "read", None) is None:
            mode = getattr(st, "window_read_buffer", None)
    return E.GL_BACK if mode is None else int(mode)


def _source(ctx, src, format):
    """``_mesa_get_read_renderbuffer_for_format``: (kind, array or None)."""
    if internal.is_color_format(format):
        if _read_buffer(ctx, src) == E.GL_NONE:
            # measured: with glReadBuffer(GL_NONE) this check passes (Mesa indexes
            # Attachment[] with BUFFER_NONE) and a bad type is GL_INVALID_ENUM;
            # _mesa_source_buffer_exists then gives GL_INVALID_OPERATION
            return "color", True
        return "color", src.color
    if internal.is_depth_format(format) or internal.is_depthstencil_format(format):
        return "depth", src.depth
    return "stencil", src.stencil


def _source_exists(ctx, src, format) -> bool:
    """``_mesa_source_buffer_exists`` (``renderbuffer_exists`` in framebuffer.c)."""
    if format in _COLOR_SOURCES:
        return src.color is not None and _read_buffer(ctx, src) != E.GL_NONE
    if format == E.GL_DEPTH_COMPONENT:
        return src.depth is not None
    if format == E.GL_STENCIL_INDEX:
        return src.stencil is not None
    if format == E.GL_DEPTH_STENCIL:
        return src.depth is not None and src.stencil is not None
    return False  # Mesa: "Unexpected format in renderbuffer_exists" (GL_COLOR_INDEX, GL_YCBCR_MESA)


def _clip(src, x, y, width, height, pack):
    """``_mesa_clip_readpixels``: the clipped rectangle and pack state, or None if empty."""
    row_length = pack.row_length or width
    skip_pixels, skip_rows = pack.skip_pixels, pack.skip_rows
    if x < 0:
        skip_pixels += -x
        width += x
        x = 0
    if x + width > src.width:
        width -= x + width - src.width
    if width <= 0:
        return None
    if y < 0:
        skip_rows += -y
        height += y
        y = 0
    if y + height > src.height:
        height -= y + height - src.height
    if height <= 0:
        return None
    clipped = dataclasses.replace(pack, row_length=row_length, skip_pixels=skip_pixels, skip_rows=skip_rows)
    return x, y, width, height, clipped


def _image_offset(store, width, height, bpp, type, row, column) -> int:
    """``_mesa_image_offset`` of (row, column) in a 2-D image."""
    per_row = store.row_length if store.row_length > 0 else width
    if type == E.GL_BITMAP:
        stride = store.alignment * -(-per_row // (8 * store.alignment))
        return (store.skip_rows + row) * stride + (store.skip_pixels + column) // 8
    stride = -(-per_row * bpp // store.alignment) * store.alignment
    top = 0
    if store.invert:
        top, stride = stride * (height - 1), -stride
    return top + (store.skip_rows + row) * stride + (store.skip_pixels + column) * bpp


def _access_ok(store, pbo, width, height, bpp, type, buf_size, offset) -> bool:
    """``_mesa_validate_pbo_access`` for a 2-D pack (start and end inside the memory)."""
    if pbo is None:
        offset, size = 0, (2 ** 64 - 1 if buf_size == INT_MAX else buf_size % 2 ** 64)
    else:
        size = pbo.data.size
        elem = _sizeof_packed_type(type)
        if type != E.GL_BITMAP and offset % elem:
            return False
    if size == 0:
        return False
    # uintptr_t arithmetic: a negative offset wraps to a huge one
    start = (_image_offset(store, width, height, bpp, type, 0, 0) + offset) % 2 ** 64
    end = (_image_offset(store, width, height, bpp, type, height - 1, width) + offset) % 2 ** 64
    return start <= size and end <= size


def _sizeof_packed_type(type: int) -> int:
    """``_mesa_sizeof_packed_type`` (FLOAT_32_UNSIGNED_INT_24_8_REV counts 8)."""
    if type == E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV:
        return 8
    if type in (E.GL_UNSIGNED_INT_24_8, E.GL_UNSIGNED_INT_10F_11F_11F_REV, E.GL_UNSIGNED_INT_5_9_9_9_REV):
        return 4
    fmt = E.GL_RGBA
    if type in (E.GL_UNSIGNED_BYTE_3_3_2, E.GL_UNSIGNED_BYTE_2_3_3_REV, E.GL_UNSIGNED_SHORT_5_6_5,
                E.GL_UNSIGNED_SHORT_5_6_5_REV):
        fmt = E.GL_RGB
    return client.layout(fmt, type).element_size


def _pyopengl_check(format, type, width, height):
    """What PyOpenGL's wrapper refuses before it calls GL (no output array)."""
    from .teximage import _PYOPENGL_TYPES, _pyopengl_result_check

    if type not in _PYOPENGL_TYPES:
        raise ValueError(f"glReadPixels: PyOpenGL has no array type for type 0x{type:04X}; pass an output array")
    if width < 0 or height < 0:
        raise ValueError(f"glReadPixels: negative dimensions {width}x{height} (PyOpenGL cannot allocate "
                         "the result)")
    try:
        _pyopengl_result_check(format, type)
    except ValueError as exc:
        raise ValueError(str(exc).replace("glGetTexImage", "glReadPixels")) from None


def _pyopengl_array(format, type, width, height) -> np.ndarray:
    """The zeroed array PyOpenGL allocates (``createTargetArray``): shape ``(width, height[, count])``."""
    from .teximage import _PYOPENGL_FORMATS, _PYOPENGL_TIGHT, _result_dtype

    count = _PYOPENGL_FORMATS[format]
    if type in _PYOPENGL_TIGHT:
        size = client.layout(E.GL_RGBA if count == 4 else E.GL_RGB, type).element_size
        dtype = {1: np.uint8, 2: np.uint16, 4: np.uint32}[size]
        return np.zeros((width, height), dtype)
    shape = (width, height) + ((count,) if count > 1 else ())
    return np.zeros(shape, _result_dtype(type))


def _owned_result(array: np.ndarray, type: int):
    """PyOpenGL's ``returnFormat``: ``bytes`` for GL_UNSIGNED_BYTE, else the array."""
    return array.tobytes() if type == E.GL_UNSIGNED_BYTE else array


# --------------------------------------------------------------------------
# The read


def _read_pixels(ctx, name, x, y, width, height, format, type, buf_size, array, owned):
    """Validate and read; without an output array, under PyOpenGL's pack reset.

    PyOpenGL resets the pack state before it calls GL, so a GL error leaves
    the reset in place; a Python refusal (the read would overrun PyOpenGL's
    array) changes nothing.
    """
    from .teximage import _pyopengl_pack_defaults

    x, y, width, height, format, type = (int(v) for v in (x, y, width, height, format, type))
    if not owned:
        return _read(ctx, ctx.pack, name, x, y, width, height, format, type, buf_size, array, False)
    # PyOpenGL sizes and allocates its array, then issues its glPixelStorei calls.
    _pyopengl_check(format, type, width, height)
    saved = dataclasses.replace(ctx.pack)
    _pyopengl_pack_defaults(ctx, 3)
    reset = dataclasses.replace(ctx.pack)
    _assign(ctx.pack, saved)
    try:
        result = _read(ctx, reset, name, x, y, width, height, format, type, buf_size, None, True)
    except GLErrorSignal:
        _assign(ctx.pack, reset)
        raise
    _assign(ctx.pack, reset)
    return result


def _assign(store, values) -> None:
    """Copy every field of the PixelStore ``values`` into ``store`` (kept by identity)."""
    for f in dataclasses.fields(store):
        setattr(store, f.name, getattr(values, f.name))


def _read(ctx, pack, name, x, y, width, height, format, type, buf_size, array, owned):
    """glReadPixels under the pack state ``pack`` (see the module docstring)."""
    from ..pipeline.validate import update_state

    pbo = ctx.buffer_bindings.get(E.GL_PIXEL_PACK_BUFFER)
    if width < 0 or height < 0:
        raise invalid_value(f"{name}(width={width} height={height})")
    update_state(ctx)  # readpix.c: _mesa_update_state runs here (it analyses changed matrices)
    src = ctx.read_surfaces
    status = getattr(src, "status", E.GL_FRAMEBUFFER_COMPLETE)
    status = status() if callable(status) else status
    if status != E.GL_FRAMEBUFFER_COMPLETE:
        raise GLErrorSignal(E.GL_INVALID_FRAMEBUFFER_OPERATION, f"{name}(incomplete framebuffer)")
    kind, buffer = _source(ctx, src, format)
    if buffer is None:
        raise invalid_operation(f"{name}(read buffer)")
    err = client.check_format_type(format, type)
    if err is not None:
        raise GLErrorSignal(err[0], f"{name}(invalid format 0x{format:04X} and/or type 0x{type:04X})")
    if not _source_exists(ctx, src, format):
        raise invalid_operation(f"{name}(no readbuffer)")
    if kind == "color" and client.is_integer_format(format):
        raise invalid_operation(f"{name}(integer / non-integer format mismatch")
    if format == E.GL_STENCIL_INDEX and type == E.GL_BITMAP:
        # measured: Mesa 22.3 loops for ever printing "Unsupported format/type"
        raise ValueError(f"{name}(GL_STENCIL_INDEX, GL_BITMAP) hangs Mesa 22.3; not modelled")
    lay = client.layout(format, type)
    result = _pyopengl_array(format, type, width, height) if owned else None
    clip = _clip(src, x, y, width, height, pack)
    if clip is None:
        return _owned_result(result, type) if owned else None
    cx, cy, cw, ch, store = clip
    offset = _offset(array) if pbo is not None else 0
    if owned and pbo is not None:
        offset = 1 << 47  # PyOpenGL's array address taken as an offset: never inside the buffer
    if not _access_ok(pack, pbo, cw, ch, lay.bytes_per_pixel, type, buf_size, offset):
        if owned and pbo is not None:
            # PyOpenGL passes its array's address as the offset: always out of bounds.
            ctx.record_error(E.GL_INVALID_OPERATION, f"{name}: {name}(out of bounds PBO access)")
            return _owned_result(result, type)
        raise invalid_operation(f"{name}(out of bounds {'PBO ' if pbo is not None else ''}access)")
    from .pixeltransfer import transfer_state

    tight, folded, swapped = _tight(src, kind, format, type, cx, cy, cw, ch, store, transfer_state(ctx))
    if swapped:
        store = dataclasses.replace(store, swap_bytes=False)
    if owned:
        if (cw, ch) == (width, height) and _is_tight(store, width, lay):
            # the pack state lays the pixels out as they are: PyOpenGL's array is the tight bytes
            if type == E.GL_UNSIGNED_BYTE:
                return bytes(tight)
            return np.frombuffer(tight, result.dtype).reshape(result.shape).copy()
        need = pixelstore.required_size(store, cw, ch, 1, lay.bytes_per_pixel, lay.element_size, 2, type)
        if need > result.nbytes:
            raise ValueError(
                f"{name}: the pack state (row length {pack.row_length}, skip pixels "
                f"{pack.skip_pixels}, skip rows {pack.skip_rows}) needs {need} bytes but "
                f"PyOpenGL's result array holds {result.nbytes}; pass an output array")
        _pack(store, tight, cw, ch, lay, type, result, folded, name)
        return _owned_result(result, type)
    if pbo is not None:
        _pack(store, tight, cw, ch, lay, type, pbo.data[offset:], folded, name)
    elif array is not None:
        _pack(store, tight, cw, ch, lay, type, array, folded, name)
    return None


def _is_tight(store, width, lay) -> bool:
    """Whether ``store`` packs ``width``-pixel rows back to back, unswapped, from offset 0."""
    row = width * lay.bytes_per_pixel
    return (store.row_length in (0, width) and not store.skip_pixels and not store.skip_rows
            and not store.invert and row % store.alignment == 0 and (not store.swap_bytes or lay.element_size == 1))


def _pack(store, tight, width, height, lay, type, out, folded, name):
    pixelstore.pack_image(store, tight, width, height, 1, lay.bytes_per_pixel, lay.element_size, 2, type,
                          out=out, what=name, swap_folded=folded)


def _tight(src, kind, format, type, x, y, w, h, store, ps=None):
    """The clipped rectangle as tight client bytes: ``(tight, folded, swapped)``.

    ``ps``: the :class:`.pixeltransfer.PixelState` when a colour or depth
    scale/bias is set (None: the default, the fast paths below).

    ``folded`` is True where Mesa writes each row already swapped (memcpy
    paths and the span packers that swap per row); False where it converts
    the whole image and then swaps its rows in place (``read_rgba_pixels``).
    ``swapped``: SWAP_BYTES is already applied to ``tight`` (pack unswapped).
    """
    swap = bool(store.swap_bytes)
    rows = src.gl_rows  # a y-inverted window stores its top row first
    if kind == "color":
        rgba = np.ascontiguousarray(rows(src.color)[y:y + h, x:x + w]).reshape(-1, 4)
        if rgba.dtype != np.uint8 or getattr(src, "color_codec", None) is not None:
            # a float or other unorm colour attachment (core/fbo_objects.py)
            return _float_color_bytes(src, rgba, format, type, swap, ps), True, False
        if ps is not None and ps.color_transfer:
            # readpixels_memcpy refuses (transfer ops): read_rgba_pixels' float path, swapped after
            fmt = _color_format(src)
            stored = rgba[:, [_CHANNEL_OF[c] for c in fmt.channel_names]]
            return _color_bytes_transfer(stored, format, type, fmt, ps), False, False
        folded = type in (_MEMCPY_SWAPPED if swap else _MEMCPY).get(format, ())
        return _color_bytes(rgba, format, type, _color_format(src)), folded, False
    if format == E.GL_STENCIL_INDEX:
        s = np.ascontiguousarray(rows(src.stencil)[y:y + h, x:x + w]).reshape(-1)
        return _stencil_bytes(s, type), True, False
    from ..pipeline.depthstore import depth_kind

    zkind = depth_kind(src)
    z = np.ascontiguousarray(rows(src.depth)[y:y + h, x:x + w]).reshape(-1).astype(np.int64)
    if zkind == "z24":
        z &= 0xFFFFFF
    if ps is not None and ps.depth_transfer:
        s = None
        if format == E.GL_DEPTH_STENCIL:
            s = np.ascontiguousarray(rows(src.stencil)[y:y + h, x:x + w]).reshape(-1)
        return _depth_bytes_transfer(z, s, type, swap, zkind, w, ps), True, \
            type == E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV
    if format == E.GL_DEPTH_COMPONENT:
        return _depth_bytes(z, type, swap, zkind), True, False
    s = np.ascontiguousarray(rows(src.stencil)[y:y + h, x:x + w]).reshape(-1)
    if zkind != "z24":  # (DEPTH32F_STENCIL8: not measured yet)
        raise NotImplementedError(f"glReadPixels(GL_DEPTH_STENCIL, 0x{type:04X}) from a {zkind} depth buffer "
                                  "is not modelled")
    return _depth_stencil_bytes(z, s, type, swap, w), True, type == E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV


# --------------------------------------------------------------------------
# Conversions


#: RGBA8 components of each client format read as GL_UNSIGNED_BYTE (no conversion).
_UBYTE_CHANNELS = {E.GL_RED: [0], E.GL_GREEN: [1], E.GL_BLUE: [2], E.GL_ALPHA: [3], E.GL_RG: [0, 1],
                   E.GL_RGB: [0, 1, 2], E.GL_BGR: [2, 1, 0], E.GL_BGRA: [2, 1, 0, 3],
                   client.GL_ABGR_EXT: [3, 2, 1, 0]}

#: The 8-bit UNORM storage llvmpipe gives a colour buffer of each base format
#: (framebuffer objects: core/fbo_objects.py models exactly these).
_BASE_STORAGE = {
    E.GL_RGBA: E.GL_RGBA8, E.GL_RGB: E.GL_RGB8, E.GL_RG: E.GL_RG8, E.GL_RED: E.GL_R8, E.GL_ALPHA: E.GL_ALPHA8,
    E.GL_LUMINANCE: E.GL_LUMINANCE8, E.GL_LUMINANCE_ALPHA: E.GL_LUMINANCE8_ALPHA8, E.GL_INTENSITY: E.GL_INTENSITY8,
}
#: The RGBA8 working component each stored channel is kept in (luminance and intensity: red).
_CHANNEL_OF = {"R": 0, "G": 1, "B": 2, "A": 3, "L": 0, "I": 0}


def _float_color_bytes(src, rgba: np.ndarray, format: int, type: int, swap: bool, ps=None) -> bytes:
    """``read_rgba_pixels`` from a float (or non-8-bit unorm) colour buffer: the stored channels converted as
    ``_mesa_format_convert`` converts them (what glGetTexImage gives from the same image).

    ``ps`` (a colour scale/bias): the float path of :func:`_color_bytes_transfer`.
    """
    fmt = src.color_format
    if swap or format in (E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA):
        raise NotImplementedError("glReadPixels from a float colour buffer with SWAP_BYTES or into LUMINANCE "
                                  "is not modelled")
    codec = getattr(src, "color_codec", None)
    if fmt.pipe == "R11G11B10_FLOAT":
        from ..pipeline.depthstore import r11g11b10_pack
        stored = r11g11b10_pack(rgba[:, :3])[:, None]
    elif codec is not None:
        stored = codec.to_stored(rgba).astype(fmt.dtype)
    else:
        stored = rgba[:, ["RGBA".index(c) for c in fmt.channel_names]].astype(fmt.dtype)
    if ps is not None and ps.color_transfer:
        return _color_bytes_transfer(stored, format, type, fmt, ps)
    return convert.download_bytes(fmt, stored, format, type)


def _color_format(src):
    """The colour buffer's storage format.

    ``color_internal_format`` if the surfaces give one, else the 8-bit
    storage of ``color_base_format`` (default RGBA: GL_RGBA8). The surfaces
    hold RGBA8 working values; a buffer of fewer channels (GL_RGB8 is stored
    R8G8B8X8) keeps its channels there, luminance and intensity in red.
    """
    internalformat = getattr(src, "color_internal_format", None)
    if internalformat is None:
        internalformat = _BASE_STORAGE.get(getattr(src, "color_base_format", E.GL_RGBA), 0)
    fmt = _color_storage(int(internalformat))
    if fmt is None:
        raise NotImplementedError(f"glReadPixels from a colour buffer of internal format 0x{internalformat:04X} "
                                  "is not modelled")
    return fmt


@functools.lru_cache(maxsize=None)
def _color_storage(internalformat: int):
    """The storage of an 8-bit UNORM colour buffer, or None for any other."""
    fmt = _lookup(internalformat)
    if fmt is None or fmt.dtype != np.uint8 or fmt.is_integer or fmt.mformat.datatype != "unorm" \
            or not set(fmt.channel_names) <= set(_CHANNEL_OF):
        return None
    return fmt


def _color_bytes(rgba: np.ndarray, format: int, type: int, fmt=_RGBA8) -> bytes:
    """``read_rgba_pixels`` of RGBA8 pixels, shape (n, 4), from a buffer stored as ``fmt``."""
    from ..formats.convert import _engine_to_bytes

    if fmt is _RGBA8 and type in _MEMCPY.get(format, ()):
        return rgba.tobytes()  # readpixels_memcpy: the stored bytes
    if fmt is _RGBA8 and type == E.GL_UNSIGNED_BYTE and format in _UBYTE_CHANNELS:
        # ubyte to ubyte: _mesa_swizzle_and_convert only reorders the bytes (a fast path)
        return np.ascontiguousarray(rgba[:, _UBYTE_CHANNELS[format]]).tobytes()
    stored = rgba[:, [_CHANNEL_OF[c] for c in fmt.channel_names]]
    if format not in (E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA):
        # _mesa_format_convert (or memcpy) with read_rgba_pixels' rebase -- luminance and
        # intensity as (L, 0, 0, 1), luminance-alpha (L, 0, 0, A): what glGetTexImage
        # computes for these formats from an UNORM image
        return convert.download_bytes(fmt, stored, format, type)
    src_mf = fmt.mformat.linear()
    data = convert.storage_to_engine(fmt, stored)
    rebase = _rebase(fmt, src_mf)
    dst = internal.client_mformat(format, type)
    if fmt.base_format not in (E.GL_RG, E.GL_RGB, E.GL_RGBA):
        # no L = R + G + B conversion and no transfer ops on an UNORM buffer: a direct convert
        return _engine_to_bytes(dst, format_convert(dst, src_mf, data, rebase))
    # _mesa_need_rgb_to_luminance_conversion: RGBA float, clamped (IMAGE_CLAMP_BIT
    # stays set for luminance), L = clamp(R + G + B, 0, 1) in float32, then
    # _mesa_format_convert from LUMINANCE(_ALPHA)/FLOAT to the client format
    f = np.asarray(format_convert(_RGBA_FLOAT, src_mf, data, rebase), np.float32)
    total = ((f[:, 0] + f[:, 1]).astype(F32) + f[:, 2]).astype(F32)
    lum = np.minimum(np.maximum(total, F32(0)), F32(1)).astype(F32)
    lum = lum[:, None] if format == E.GL_LUMINANCE else np.stack([lum, f[:, 3]], axis=1)
    src = internal.client_mformat(format, E.GL_FLOAT)
    return _engine_to_bytes(dst, format_convert(dst, src, lum, None))


def _rebase(fmt, src_mf):
    """``read_rgba_pixels``' rebase swizzle for a buffer stored as ``fmt`` (None: none)."""
    from ..formats.engine import rgba2base2rgba
    from ..formats.internal import _BASE_NAMES
    from ..formats.mesa import SW_ONE, SW_ZERO

    base = _BASE_NAMES[fmt.base_format]
    if base in ("LUMINANCE", "INTENSITY"):
        return [0, SW_ZERO, SW_ZERO, SW_ONE]
    if base == "LUMINANCE_ALPHA":
        return [0, SW_ZERO, SW_ZERO, 3]
    if src_mf.base != base:
        need, m = rgba2base2rgba(base)
        return m if need else None
    return None


#: The types ``_mesa_get_readpixels_transfer_ops`` does not clamp for (a float buffer).
_FLOAT_TYPES = (E.GL_FLOAT, E.GL_HALF_FLOAT, client.GL_HALF_FLOAT_OES, E.GL_UNSIGNED_INT_10F_11F_11F_REV)


def _color_bytes_transfer(stored: np.ndarray, format: int, type: int, fmt, ps) -> bytes:
    """``read_rgba_pixels`` with IMAGE_SCALE_BIAS_BIT, from a colour buffer stored as ``fmt``.

    The stored texels converted to RGBA float (``_mesa_format_convert``, with
    the rebase swizzle), ``_mesa_apply_rgba_transfer_ops``: scale and bias,
    then a clamp to [0, 1] where ``_mesa_get_readpixels_transfer_ops`` keeps
    IMAGE_CLAMP_BIT: an UNORM buffer only when the read converts RGB to
    luminance (L = R + G + B); a float buffer (GL_CLAMP_READ_COLOR's default
    GL_FIXED_ONLY does not clamp it) for every type but FLOAT, HALF_FLOAT and
    10F_11F_11F_REV. Otherwise the unclamped floats are packed (GL_FLOAT
    reads give values outside [0, 1]; the normalized types clamp in their own
    conversion, signed ones to [-1, 1]).
    """
    from ..formats.convert import _engine_to_bytes
    from .pixeltransfer import scale_bias_rgba

    src_mf = fmt.mformat.linear()
    data = convert.storage_to_engine(fmt, stored)
    f = np.asarray(format_convert(_RGBA_FLOAT, src_mf, data, _rebase(fmt, src_mf)), F32)
    f = scale_bias_rgba(ps, f)
    dst = internal.client_mformat(format, type)
    unorm = fmt.mformat.datatype == "unorm"
    if not unorm and type not in _FLOAT_TYPES:
        f = np.minimum(np.maximum(f, F32(0)), F32(1)).astype(F32)  # IMAGE_CLAMP_BIT
    if format in (E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA) and fmt.base_format in (E.GL_RG, E.GL_RGB, E.GL_RGBA):
        f = np.minimum(np.maximum(f, F32(0)), F32(1)).astype(F32)  # IMAGE_CLAMP_BIT
        total = ((f[:, 0] + f[:, 1]).astype(F32) + f[:, 2]).astype(F32)
        lum = np.minimum(np.maximum(total, F32(0)), F32(1)).astype(F32)
        lum = lum[:, None] if format == E.GL_LUMINANCE else np.stack([lum, f[:, 3]], axis=1)
        return _engine_to_bytes(dst, format_convert(dst, internal.client_mformat(format, E.GL_FLOAT), lum, None))
    return _engine_to_bytes(dst, format_convert(dst, _RGBA_FLOAT, f, None))


def _stencil_bytes(s: np.ndarray, type: int) -> bytes:
    """``_mesa_pack_stencil_span``: the 8-bit index in the client type."""
    s = s.astype(np.int64)
    if type == E.GL_UNSIGNED_BYTE:
        return s.astype("<u1").tobytes()
    if type == E.GL_BYTE:
        return (s & 0x7F).astype("<i1").tobytes()  # (GLbyte) (source[i] & 0x7f)
    if type in (E.GL_UNSIGNED_SHORT, E.GL_SHORT):
        return s.astype("<u2").tobytes()
    if type in (E.GL_UNSIGNED_INT, E.GL_INT):
        return s.astype("<u4").tobytes()
    if type == E.GL_FLOAT:
        return s.astype("<f4").tobytes()
    if type in (E.GL_HALF_FLOAT, client.GL_HALF_FLOAT_OES):
        return N.float_to_half(s.astype(F32)).astype("<u2").tobytes()
    raise ValueError(f"bad stencil type 0x{type:04X}")


def _z_float(z: np.ndarray) -> np.ndarray:
    """``z24_unorm_to_z32_float``: ``(float)(z * (1.0 / 0xffffff))`` in double."""
    return (z.astype(np.float64) * (1.0 / 0xFFFFFF)).astype(F32)


def _depth_bytes(z: np.ndarray, type: int, swap: bool, kind: str = "z24") -> bytes:
    """``read_depth_pixels`` of depth values of ``kind`` (:data:`..pipeline.depthstore.DEPTH_KINDS`)."""
    from ..pipeline import depthstore

    if kind == "z24":
        if type == E.GL_UNSIGNED_INT and not swap:
            # read_uint_depth_pixels: z24_unorm_to_z32_unorm
            return ((z << 8) | (z >> 16)).astype("<u4").tobytes()
        return convert._pack_depth(_z_float(z), type)
    if kind == "z16" and type == E.GL_UNSIGNED_SHORT and not swap:
        return z.astype("<u2").tobytes()  # readpixels_memcpy: the format matches
    if type == E.GL_UNSIGNED_INT and not swap and kind != "z32f":
        # read_uint_depth_pixels (unorm buffers only): util_format_unpack_z_32unorm
        return depthstore.unpack_uint(kind, z.astype(np.uint32)).astype("<u4").tobytes()
    return convert._pack_depth(depthstore.unpack_float(kind, z.astype(np.uint32)), type)


def _depth_bytes_transfer(z, s, type: int, swap: bool, kind: str, width: int, ps) -> bytes:
    """``read_depth_pixels`` / ``read_depth_stencil_pixels`` under a depth scale/bias.

    ``_mesa_readpixels_needs_slow_path`` refuses the memcpy paths and
    ``read_uint_depth_pixels`` / the fast 24/8 read refuse too, so every type
    goes through ``_mesa_pack_depth_span`` (or ``_mesa_pack_depth_stencil_span``):
    the float depth (``_mesa_unpack_float_z_row``), ``_mesa_scale_and_bias_depth``
    (float32, clamped to [0, 1]), then the type's conversion.
    """
    from ..pipeline import depthstore
    from .pixeltransfer import scale_bias_depth

    zf = _z_float(z) if kind == "z24" else depthstore.unpack_float(kind, z.astype(np.uint32))
    zf = scale_bias_depth(ps, zf)
    if s is None:
        return convert._pack_depth(zf, type)
    if kind != "z24":
        raise NotImplementedError(f"glReadPixels(GL_DEPTH_STENCIL) from a {kind} depth buffer is not modelled")
    return _depth_stencil_bytes(z, s, type, swap, width, zf)


def _depth_stencil_bytes(z: np.ndarray, s: np.ndarray, type: int, swap: bool, width: int, zf=None) -> bytes:
    """``read_depth_stencil_pixels`` of Z24 + S8 values (rows of ``width`` pixels).

    ``zf``: the float depths already scaled and biased (the slow path only).
    """
    s = s.astype(np.int64) & 0xFF
    if type == E.GL_UNSIGNED_INT_24_8:
        if not swap and zf is None:
            # fast_read_depth_stencil_pixels: the packed words as stored
            return ((z << 8) | s).astype("<u4").tobytes()
        # _mesa_pack_depth_stencil_span: (GLuint)(depthVals[i] * 0xffffff), a float product
        z24 = N.trunc_f(((_z_float(z) if zf is None else zf) * F32(0xFFFFFF)).astype(F32)) & 0xFFFFFFFF
        return ((z24 << 8) | s).astype("<u4").tobytes()
    words = np.empty((z.size, 2), np.uint32)
    words[:, 0] = (_z_float(z) if zf is None else zf).view(np.uint32)
    words[:, 1] = s
    if swap:
        # _mesa_swap4(dest, n) swaps n of the 2n words a row holds: only the
        # first half of each row (the caller then packs without swapping).
        rows = words.reshape(-1, 2 * width)
        half = rows[:, :width].copy()
        rows[:, :width] = half.byteswap()
    return words.astype("<u4").tobytes()
