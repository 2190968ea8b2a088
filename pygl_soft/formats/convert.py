"""Client pixels <-> stored texels, as Mesa 22.3 converts them on llvmpipe.

llvmpipe asks for no blit-based transfers (``PIPE_CAP_TEXTURE_TRANSFER_MODES``
is 0), so every upload runs ``_mesa_texstore`` (``src/mesa/main/texstore.c``)
and every glGetTexImage runs ``_mesa_GetTexSubImage_sw``
(``src/mesa/main/texgetimage.c``), both on the CPU:

* colour uploads: a memcpy when the storage format matches (format, type)
  exactly, else ``_mesa_format_convert`` from the client format to the
  storage format (sRGB storage taken as UNORM: no encoding);
* depth / stencil uploads: ``_mesa_unpack_depth_span`` (float intermediate,
  clamped for signed/float sources, *truncated* to the storage's integer
  codes) and ``_mesa_unpack_stencil_span`` (low 8 bits);
* colour readback: a memcpy when the formats match, else
  ``_mesa_format_convert`` with the base-format rebase (luminance and
  intensity come back as (L, 0, 0, 1), luminance-alpha as (L, 0, 0, A));
  when the client type is unsigned and the storage is float, half, snorm,
  or the client format is LUMINANCE(_ALPHA), the values go through an RGBA
  float image clamped to [0, 1] first;
* depth readback: ``_mesa_unpack_float_z_row`` then ``_mesa_pack_depth_span``
  (truncating casts for byte/short/int types, round-to-even for ushort).

The ``*_bytes`` functions work on tight bytes and are the exact primitives;
:func:`to_storage` / :func:`from_storage` wrap them for the raw-value
interface of :mod:`pygl_soft.formats.client`.
"""
from __future__ import annotations

import numpy as np

from ..core import enums as E
from . import client as C
from . import numeric as N
from .engine import format_convert, rgba2base2rgba
from .internal import (InternalFormat, client_mformat, is_color_format, is_depth_format,
                       is_depthstencil_format, is_stencil_format, matching_mformat, _BASE_NAMES)
from .mesa import ArrayFmt, MFormat, SW_ONE, SW_ZERO, mformat

__all__ = ["to_storage", "from_storage", "check_readback", "upload_bytes", "download_bytes",
           "storage_to_engine", "engine_to_storage"]

F32 = np.float32


# ------------------------------------------------------ storage <-> engine
def storage_to_engine(fmt: InternalFormat, stored: np.ndarray):
    """Stored texels -> the engine's data for ``fmt``'s (linear) Mesa format."""
    mf = fmt.mformat.linear()
    stored = np.asarray(stored)
    n = stored.shape[0]
    if fmt.channel_names == ("RGB",):
        return stored[:, 0].astype(np.uint32)
    idx = fmt.stored_channel_index()
    af = mf.array_format
    if af is not None:
        out = np.zeros((n, af.nch), af.dtype)
        for k, ch in enumerate(idx):
            col = stored[:, k]
            if af.kind == "f" and af.bits == 16:
                col = col.astype(np.float16).view(np.uint16)
            out[:, ch] = col
        return out
    codes = [None] * len(mf.chans)
    for k, ch in enumerate(idx):
        codes[ch] = stored[:, k]
    return mf.codes_to_words(codes)


def engine_to_storage(fmt: InternalFormat, data) -> np.ndarray:
    """The engine's data for ``fmt``'s Mesa format -> stored texels."""
    mf = fmt.mformat.linear()
    data = np.asarray(data)
    n = data.shape[0]
    out = np.zeros((n, fmt.channels), fmt.dtype)
    if fmt.channel_names == ("RGB",):
        out[:, 0] = data.reshape(n)
        return out
    idx = fmt.stored_channel_index()
    if data.ndim == 2:
        for k, ch in enumerate(idx):
            col = data[:, ch]
            if fmt.dtype == np.float16:
                col = col.astype(np.uint16).view(np.float16)
            out[:, k] = col
        return out
    codes = mf.words_to_codes(data)
    for k, ch in enumerate(idx):
        out[:, k] = codes[ch]
    return out


def _client_data(f, tight: bytes, count: int):
    """Tight client bytes -> the engine's data for client format ``f``."""
    buf = np.frombuffer(tight, np.uint8)
    if isinstance(f, ArrayFmt):
        return buf[:count * f.nch * f.bits // 8].view(f.dtype.newbyteorder("<")).reshape(count, f.nch) \
            .astype(f.dtype)
    width = f.block_bits // 8
    af = f.array_format
    if af is not None:
        return buf[:count * width].view(af.dtype.newbyteorder("<")).reshape(count, af.nch).astype(af.dtype)
    return buf[:count * width].view({1: "<u1", 2: "<u2", 4: "<u4"}[width]).astype(np.uint32)


def _engine_to_bytes(f, data) -> bytes:
    if isinstance(f, ArrayFmt):
        return np.ascontiguousarray(data, f.dtype).astype(f.dtype.newbyteorder("<")).tobytes()
    af = f.array_format
    if af is not None:
        return np.ascontiguousarray(data).astype(af.dtype.newbyteorder("<")).tobytes()
    width = f.block_bits // 8
    return np.asarray(data).astype({1: "<u1", 2: "<u2", 4: "<u4"}[width]).tobytes()


# ------------------------------------------------------------------ upload
def _memcpy_ok(fmt: InternalFormat, format: int, type: int) -> bool:
    """``_mesa_texstore_can_use_memcpy`` with no transfer ops and no swapping."""
    mf = fmt.mformat
    if _BASE_NAMES[fmt.base_format] != mf.base:
        return False
    m = matching_mformat(format, type)
    if m is None:
        return False
    # _mesa_format_matches_format_and_type compares the linear, "intensity as
    # red" storage format with the client's.
    lin = mf.linear()
    if lin.base == "INTENSITY":
        lin = mformat(lin.name.replace("I", "R", 1))
    if lin.name != m.name:
        return False
    if fmt.is_depth and type in (E.GL_FLOAT, E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV):
        return False
    return True


def _depth_values(tight: bytes, type: int, count: int):
    """``_mesa_unpack_depth_span``'s float conversion: (values, need_clamp)."""
    raw = C.decode(tight, E.GL_DEPTH_STENCIL if type in (E.GL_UNSIGNED_INT_24_8,
                   E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV) else E.GL_DEPTH_COMPONENT, type, count)
    v = raw[:, 0]
    if type == E.GL_BYTE:
        b = v.astype(np.float32)
        f = np.where(v == 0, F32(0), (F32(2.0) * b + F32(1.0)) * (F32(1.0) / F32(255.0)))
        return f.astype(np.float32), True
    if type == E.GL_UNSIGNED_BYTE:
        return (v.astype(np.float32) / F32(255.0)).astype(np.float32), False
    if type == E.GL_SHORT:
        s = v.astype(np.float32)
        f = np.where(v == 0, F32(0), (F32(2.0) * s + F32(1.0)) * (F32(1.0) / F32(65535.0)))
        return f.astype(np.float32), True
    if type == E.GL_UNSIGNED_SHORT:
        return (v.astype(np.float32) * (F32(1.0) / F32(65535.0))).astype(np.float32), False
    if type == E.GL_INT:
        t = (F32(2.0) * v.astype(np.float32) + F32(1.0)).astype(np.float32)
        return (t.astype(np.float64) * (1.0 / 4294967294.0)).astype(np.float32), True
    if type == E.GL_UNSIGNED_INT:
        return (v.astype(np.float64) * (1.0 / 4294967295.0)).astype(np.float32), False
    if type == E.GL_UNSIGNED_INT_24_8:
        return (v.astype(np.float32) * (F32(1.0) / F32(0xFFFFFF))).astype(np.float32), False
    if type in (E.GL_FLOAT, E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV):
        return v.astype(np.float32), True
    if type in (E.GL_HALF_FLOAT, C.GL_HALF_FLOAT_OES):
        h = np.frombuffer(tight, "<u2")[:count]
        return N.half_to_float(h), True
    raise ValueError(f"bad depth type 0x{type:04X}")


def _unpack_depth(tight: bytes, type: int, count: int, dst: str, depth_max: int):
    """``_mesa_unpack_depth_span`` to ``dst`` ('uint', 'ushort' or 'float')."""
    raw_u = None
    if type == E.GL_UNSIGNED_INT:
        raw_u = np.frombuffer(tight, "<u4")[:count].astype(np.int64)
    if dst == "ushort" and type == E.GL_UNSIGNED_INT:
        return raw_u >> 16
    if dst == "uint" and type == E.GL_UNSIGNED_SHORT and depth_max == 0xFFFFFFFF:
        s = np.frombuffer(tight, "<u2")[:count].astype(np.int64)
        return s | (s << 16)
    if dst == "uint" and type == E.GL_UNSIGNED_INT_24_8 and depth_max == 0xFFFFFF:
        return np.frombuffer(tight, "<u4")[:count].astype(np.int64) >> 8
    f, clamp = _depth_values(tight, type, count)
    if clamp:
        f = np.asarray(np.where(f > F32(0), np.where(f > F32(1), F32(1), f), F32(0)), np.float32)
    if dst == "float":
        return f
    if depth_max <= 0xFFFFFF:
        return N.trunc_f((f * F32(depth_max)).astype(np.float32)) & 0xFFFFFFFF
    z = f.astype(np.float64) * float(depth_max)
    return np.where(z >= float(0xFFFFFFFF), 0xFFFFFFFF, N.trunc_f(z) & 0xFFFFFFFF)


_STENCIL_ARRAY = {E.GL_UNSIGNED_BYTE: "<u1", E.GL_BYTE: "<i1", E.GL_UNSIGNED_SHORT: "<u2",
                  E.GL_SHORT: "<i2", E.GL_UNSIGNED_INT: "<u4", E.GL_INT: "<i4"}


def _unpack_stencil(tight: bytes, format: int, type: int, count: int, width=None):
    """``_mesa_unpack_stencil_span`` to ubyte: the low 8 bits of each index.

    Mesa reads ``width`` single values of ``type`` from the start of each row
    whatever ``format`` is (``_mesa_texstore_s8`` is also reached with colour
    formats such as GL_RGBA), rows being ``width * bytes_per_pixel(format,
    type)`` apart.  For packed colour types ``extract_uint_indexes`` hits
    ``unreachable()``; this build then behaves as for GL_BITMAP (measured), or
    gives 0 for the packed-float types.
    """
    width = count if not width else width
    lay = C.layout(format, type)
    stride = (width + 7) // 8 if type == E.GL_BITMAP else width * lay.bytes_per_pixel
    nrows = (count + width - 1) // width
    buf = np.frombuffer(tight, np.uint8)
    buf = np.concatenate([buf, np.zeros(max(0, nrows * stride - buf.size), np.uint8)])
    rows = buf[:nrows * stride].reshape(nrows, stride)
    vals = _stencil_row(rows, type, width)
    return vals.reshape(-1)[:count] & 0xFF


def _stencil_row(rows: np.ndarray, type: int, n: int):
    """``extract_uint_indexes`` for the first ``n`` pixels of each row (uint8 rows)."""
    rows = np.atleast_2d(rows)
    def view(dt, k=1):
        return np.ascontiguousarray(rows[:, :n * k * np.dtype(dt).itemsize]).view(dt)
    if type in _STENCIL_ARRAY:
        return view(_STENCIL_ARRAY[type]).astype(np.int64)
    if type == E.GL_UNSIGNED_INT_24_8:
        return view("<u4").astype(np.int64)
    if type == E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV:
        return view("<u4", 2)[:, 1::2].astype(np.int64)
    if type == E.GL_FLOAT:
        return N.trunc_f(view("<f4"))
    if type in (E.GL_HALF_FLOAT, C.GL_HALF_FLOAT_OES):
        return N.trunc_f(N.half_to_float(view("<u2")))
    if type in (E.GL_UNSIGNED_INT_10F_11F_11F_REV, E.GL_UNSIGNED_INT_5_9_9_9_REV):
        return np.zeros((rows.shape[0], n), np.int64)
    # GL_BITMAP, and what unreachable() does for the other packed types
    return np.unpackbits(rows[:, :(n + 7) // 8], axis=1)[:, :n].astype(np.int64)


def _store_depth(fmt: InternalFormat, tight: bytes, format: int, type: int, count: int, prev,
                 width=None):
    pipe = fmt.pipe
    out = np.zeros((count, fmt.channels), fmt.dtype) if prev is None else np.array(prev, fmt.dtype)
    if pipe == "S8_UINT":
        out[:, 0] = _unpack_stencil(tight, format, type, count, width)
        return out
    if pipe in ("Z16_UNORM", "Z24X8_UNORM", "Z32_UNORM", "Z32_FLOAT"):
        dst, dmax = {"Z16_UNORM": ("ushort", 0xFFFF), "Z24X8_UNORM": ("uint", 0xFFFFFF),
                     "Z32_UNORM": ("uint", 0xFFFFFFFF), "Z32_FLOAT": ("float", 0)}[pipe]
        out[:, 0] = _unpack_depth(tight, type, count, dst, dmax)
        return out
    if pipe == "Z24_UNORM_S8_UINT":
        if format != E.GL_STENCIL_INDEX:
            out[:, 0] = _unpack_depth(tight, type, count, "uint", 0xFFFFFF) & 0xFFFFFF
        if format != E.GL_DEPTH_COMPONENT:
            out[:, 1] = _unpack_stencil(tight, format, type, count, width)
        return out
    if pipe == "Z32_FLOAT_S8X24_UINT":
        if format != E.GL_STENCIL_INDEX:
            out[:, 0] = _unpack_depth(tight, type, count, "float", 0)
        if format != E.GL_DEPTH_COMPONENT:
            out[:, 1] = _unpack_stencil(tight, format, type, count, width)
        return out
    raise ValueError(pipe)


def _color_index_rgba(count: int):
    """GL_COLOR_INDEX upload with the default pixel maps: every index maps
    through the one-entry I_TO_R/G/B/A maps (all 0.0) to RGBA (0, 0, 0, 0)."""
    return np.zeros((count, 4), np.uint8)


def upload_bytes(fmt: InternalFormat, tight, format: int, type: int, count: int,
                 prev=None, width=None) -> np.ndarray:
    """Tight client bytes -> stored texels (``_mesa_texstore``).

    ``prev`` (stored texels) supplies what an upload leaves unwritten: the
    depth of a combined depth/stencil texture given only stencil, or the
    stencil given only depth (Mesa leaves those uninitialised / unchanged).
    ``width`` (pixels per row; default: one row) matters only where Mesa
    reads fewer bytes than a row holds: stencil textures given colour data.
    """
    tight = bytes(tight)
    if fmt.base_format in (E.GL_DEPTH_COMPONENT, E.GL_DEPTH_STENCIL, E.GL_STENCIL_INDEX):
        if _memcpy_ok(fmt, format, type):
            src = client_mformat(format, type)
            data = _client_data(src if isinstance(src, ArrayFmt) else mformat(src.name), tight, count)
            if isinstance(src, ArrayFmt):
                return data.reshape(count, 1).astype(fmt.dtype)
        return _store_depth(fmt, tight, format, type, count, prev, width)
    dst = fmt.mformat.linear()
    if format == E.GL_COLOR_INDEX:
        src = ArrayFmt("u", 8, 4, (0, 1, 2, 3), True)
        data = _color_index_rgba(count)
    else:
        src = client_mformat(format, type)
        data = _client_data(src, tight, count)
        if _memcpy_ok(fmt, format, type):
            if isinstance(src, ArrayFmt):
                af = dst.array_format
                return engine_to_storage(fmt, data.astype(af.dtype) if af is not None else data)
            return engine_to_storage(fmt, data)
    base = _BASE_NAMES[fmt.base_format]
    rebase = None
    if dst.base != base:
        need, m = rgba2base2rgba(base)
        rebase = m if need else None
    return engine_to_storage(fmt, format_convert(dst, src, data, rebase))


def to_storage(fmt: InternalFormat, raw: np.ndarray, format: int, type: int, prev=None,
               width=None) -> np.ndarray:
    """Client raw values (from :func:`client.decode`) -> stored texels.

    Returns an array of shape ``(count, fmt.channels)`` and dtype
    ``fmt.dtype``, converted as Mesa's texstore converts for this
    (internal format, format, type); see the module docstring.
    """
    tight = C.encode(raw, format, type)
    count = np.asarray(raw).shape[0]
    return upload_bytes(fmt, tight, format, type, count, prev, width)


# ---------------------------------------------------------------- readback
def check_readback(fmt: InternalFormat, format: int, type: int):
    """The format-related errors of glGetTexImage, or None.

    ``_mesa_error_check_format_and_type`` first, then texgetimage.c
    ``teximage_error_check`` against the storage's base format.
    """
    err = C.check_format_type(format, type)
    if err is not None:
        return err
    base = fmt.mformat.base
    base_enum = getattr(E, "GL_" + base)
    op = E.GL_INVALID_OPERATION
    if is_color_format(format) and not is_color_format(base_enum):
        return op, "glGetTexImage(format mismatch)"
    if is_depth_format(format) and not is_depth_format(base_enum) \
            and not is_depthstencil_format(base_enum):
        return op, "glGetTexImage(format mismatch)"
    if is_stencil_format(format) and base not in ("DEPTH_STENCIL", "STENCIL_INDEX"):
        return op, "glGetTexImage(format mismatch)"
    if format == C.GL_YCBCR_MESA:
        return op, "glGetTexImage(format mismatch)"
    if is_depthstencil_format(format) and base != "DEPTH_STENCIL":
        return op, "glGetTexImage(format mismatch)"
    if not is_stencil_format(format) and C.is_integer_format(format) != fmt.mformat.is_integer:
        return op, "glGetTexImage(format mismatch)"
    return None


def _pack_depth(z, type: int) -> bytes:
    """``_mesa_pack_depth_span`` of float depths."""
    z = N.f32(z)
    if type == E.GL_UNSIGNED_BYTE:
        v = N.trunc_f((z * F32(255.0)).astype(np.float32)).astype(np.int64) & 0xFF
        return v.astype("<u1").tobytes()
    if type == E.GL_BYTE:
        t = N.trunc_f((F32(255.0) * z).astype(np.float32))
        t = np.where((t > 2**31 - 1) | (t < -2**31), -2**31, t)
        v = np.fix((t - 1) / 2).astype(np.int64)  # C integer division truncates
        return (v & 0xFF).astype("<u1").tobytes()
    if type == E.GL_UNSIGNED_SHORT:
        v = N.lrint_f((z * F32(65535.0)).astype(np.float32)) & 0xFFFF
        return v.astype("<u2").tobytes()
    if type == E.GL_SHORT:
        t = N.trunc_f((F32(65535.0) * z).astype(np.float32))
        t = np.where((t > 2**31 - 1) | (t < -2**31), -2**31, t)
        v = np.fix((t - 1) / 2).astype(np.int64)
        return (v & 0xFFFF).astype("<u2").tobytes()
    if type == E.GL_UNSIGNED_INT:
        v = N.trunc_f(z.astype(np.float64) * 4294967295.0) & 0xFFFFFFFF
        return v.astype("<u4").tobytes()
    if type == E.GL_INT:
        t = N.trunc_f(z.astype(np.float64) * 2147483647.0)
        t = np.where((t > 2**31 - 1) | (t < -2**31), -2**31, t)
        return (t & 0xFFFFFFFF).astype("<u4").tobytes()
    if type == E.GL_FLOAT:
        return z.astype("<f4").tobytes()
    if type in (E.GL_HALF_FLOAT, C.GL_HALF_FLOAT_OES):
        return N.float_to_half(z).astype("<u2").tobytes()
    raise ValueError(f"bad depth type 0x{type:04X}")


def _unpack_float_z(fmt: InternalFormat, stored) -> np.ndarray:
    """``_mesa_unpack_float_z_row`` (u_format_zs.c)."""
    d = np.asarray(stored)[:, 0]
    pipe = fmt.pipe
    if pipe == "Z16_UNORM":
        return (d.astype(np.float32) * F32(1.0 / 0xFFFF)).astype(np.float32)
    if pipe in ("Z24X8_UNORM", "Z24_UNORM_S8_UINT"):
        return (d.astype(np.float64) * (1.0 / 0xFFFFFF)).astype(np.float32)
    if pipe == "Z32_UNORM":
        return (d.astype(np.float64) * (1.0 / 0xFFFFFFFF)).astype(np.float32)
    return d.astype(np.float32)


def _byte_per_pixel_image(values, format, type, width):
    """One byte a pixel at the start of each row of the (format, type) image,
    as Mesa writes GL_STENCIL_INDEX and GL_COLOR_INDEX readbacks whatever the
    type; the rest stays 0.  With GL_BITMAP the rows are ``ceil(width / 8)``
    bytes apart, so a row's bytes run over the next rows' (the last row
    written wins) and past the image's end."""
    n = values.shape[0]
    width = n if not width else width
    lay = C.layout(format, type)
    if type == E.GL_BITMAP:
        stride = (width + 7) // 8
    else:
        stride = width * lay.bytes_per_pixel
    nrows = (n + width - 1) // width
    size = max(n * max(lay.bytes_per_pixel, 1), (nrows - 1) * stride + width)
    buf = np.zeros(size, np.uint8)
    i = np.arange(n)
    # numpy keeps the last of repeated indices: later rows win, as in Mesa
    buf[(i // width) * stride + i % width] = values
    return buf.tobytes()


def _download_depthstencil(fmt, stored, format, type, width=None):
    stored = np.asarray(stored)
    n = stored.shape[0]
    if format == E.GL_DEPTH_COMPONENT:
        return _pack_depth(_unpack_float_z(fmt, stored), type)
    if format == E.GL_STENCIL_INDEX:
        # get_tex_stencil writes one ubyte per pixel whatever the type.
        s = stored[:, fmt.channel_names.index("S")].astype(np.int64) & 0xFF
        return _byte_per_pixel_image(s.astype(np.uint8), format, type, width)
    # GL_DEPTH_STENCIL
    d = stored[:, 0]
    s = stored[:, 1].astype(np.int64) & 0xFF
    if type == E.GL_UNSIGNED_INT_24_8:
        if fmt.pipe == "Z32_FLOAT_S8X24_UINT":
            z24 = N.trunc_f((d.astype(np.float32) * F32(0xFFFFFF)).astype(np.float32)) & 0xFFFFFFFF
        else:
            z24 = d.astype(np.int64)
        return (((z24 << 8) | s) & 0xFFFFFFFF).astype("<u4").tobytes()
    w = np.zeros((n, 2), np.uint32)
    if fmt.pipe == "Z32_FLOAT_S8X24_UINT":
        w[:, 0] = d.astype(np.float32).view(np.uint32)
        w[:, 1] = np.asarray(stored[:, 1]).astype(np.uint32)
    else:
        w[:, 0] = (d.astype(np.float64) * (1.0 / 0xFFFFFF)).astype(np.float32).view(np.uint32)
        w[:, 1] = s
    return w.astype("<u4").tobytes()


# texgetimage.c type_needs_clamping: types that can hold negative values.
# GL_HALF_FLOAT_OES is not among them (so it clamps to [0, 1]), unlike
# GL_HALF_FLOAT.
_NEEDS_CLAMP_FREE = {E.GL_BYTE, E.GL_SHORT, E.GL_INT, E.GL_FLOAT, E.GL_HALF_FLOAT,
                     E.GL_UNSIGNED_INT_10F_11F_11F_REV, E.GL_UNSIGNED_INT_5_9_9_9_REV}


def download_bytes(fmt: InternalFormat, stored: np.ndarray, format: int, type: int,
                   width: int | None = None) -> bytes:
    """Stored texels -> the tight bytes glGetTexImage writes (``_mesa_GetTexSubImage_sw``).

    For GL_STENCIL_INDEX and GL_COLOR_INDEX Mesa writes one byte per pixel
    whatever ``type``, at the start of each row of the (format, type) image:
    ``width`` (pixels per row, default all in one row) places them; the
    bytes Mesa leaves alone come back as 0 here.
    """
    stored = np.asarray(stored)
    n = stored.shape[0]
    mf = fmt.mformat
    base = _BASE_NAMES[fmt.base_format]
    # get_tex_memcpy: same base format and a format matching (format, type)
    if mf.base == base and format != E.GL_COLOR_INDEX:
        m = matching_mformat(format, type)
        lin = mf.linear()
        if lin.base == "INTENSITY":
            lin = mformat(lin.name.replace("I", "R", 1))
        if m is not None and m.name == lin.name:
            src = client_mformat(format, type)
            if fmt.is_depth or fmt.is_stencil:
                if isinstance(src, ArrayFmt):
                    return stored[:, :1].astype(src.dtype).astype(src.dtype.newbyteorder("<")).tobytes()
            else:
                data = storage_to_engine(fmt, stored)
                if isinstance(src, ArrayFmt):
                    return _engine_to_bytes(src, data.astype(src.dtype))
                return _engine_to_bytes(m, data)
    if format == E.GL_STENCIL_INDEX and type == E.GL_BITMAP:
        raise ValueError("glGetTexImage(GL_STENCIL_INDEX, GL_BITMAP) hangs Mesa")
    if format == E.GL_COLOR_INDEX and (fmt.is_depth or fmt.is_stencil):
        raise ValueError("glGetTexImage(GL_COLOR_INDEX) of a depth/stencil texture crashes Mesa")
    if format in (E.GL_DEPTH_COMPONENT, E.GL_DEPTH_STENCIL, E.GL_STENCIL_INDEX):
        return _download_depthstencil(fmt, stored, format, type, width)
    # get_tex_rgba
    dt = mf.datatype
    clamp = False
    if type not in _NEEDS_CLAMP_FREE:
        if dt in ("float", "snorm") or format in (E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA):
            clamp = True
    src_mf = mf.linear()
    # teximage_needs_rebase
    if base in ("LUMINANCE", "INTENSITY"):
        rebase = [0, SW_ZERO, SW_ZERO, SW_ONE]
    elif base == "LUMINANCE_ALPHA":
        rebase = [0, SW_ZERO, SW_ZERO, 3]
    elif base != src_mf.base:
        need, m = rgba2base2rgba(base)
        rebase = m if need else None
    else:
        rebase = None
    dst = client_mformat(format, type)
    if dst is None:
        # GL_COLOR_INDEX: _mesa_format_from_format_and_type gives
        # MESA_FORMAT_NONE, one unnormalised byte (R * 1 / 255 for ubyte
        # input): Mesa writes one byte a pixel, whatever the type.
        dst = mformat("NONE")
    data = storage_to_engine(fmt, stored)
    if clamp:
        rgba_f = ArrayFmt("f", 32, 4, (0, 1, 2, 3), True)
        tmp = format_convert(rgba_f, src_mf, data, rebase)
        tmp = np.asarray(tmp, np.float32)
        with np.errstate(invalid="ignore"):
            tmp = np.where(tmp > F32(0), np.where(tmp > F32(1), F32(1), tmp), F32(0)).astype(np.float32)
        out = format_convert(dst, rgba_f, tmp, None)
    else:
        out = format_convert(dst, src_mf, data, rebase)
    if isinstance(dst, MFormat) and dst.name == "NONE":
        return _byte_per_pixel_image(np.asarray(out).reshape(n).astype(np.uint8), format, type, width)
    return _engine_to_bytes(dst, out)


def from_storage(fmt: InternalFormat, stored: np.ndarray, format: int, type: int,
                 width: int | None = None) -> np.ndarray:
    """Stored texels -> raw client values, as glGetTexImage computes them.

    The result feeds :func:`client.encode`; see :func:`download_bytes` (and
    its ``width``) for what Mesa writes.
    """
    stored = np.asarray(stored)
    tight = download_bytes(fmt, stored, format, type, width)
    return C.decode(tight, format, type, stored.shape[0])
