"""Texture image specification and read-back.

glTexImage*, glTexSubImage*, glTexStorage*, glGetTexImage and
glGetTexLevelParameter*, validated in the order Mesa 22.3 validates them
(``teximage()`` and ``texture_error_check`` in ``src/mesa/main/teximage.c``,
``texstorage.c``, ``texgetimage.c``, ``get_tex_level_parameter_image`` in
``texparam.c``). Pixels travel: client memory -> pixel store addressing
(:mod:`.pixelstore`) -> raw client values (:mod:`pygl_soft.formats.client`)
-> stored texels (:mod:`pygl_soft.formats.convert`), and back.
"""
from __future__ import annotations

import dataclasses

import numpy as np

from . import enums as E
from . import mipmap, pixelstore, residency
from . import targets as T
from .entry import entry
from .errors import GLErrorSignal, invalid_enum, invalid_operation, invalid_value
from .texobj import TextureImage, TextureObject
from ..formats import client, convert, internal

#: RGBA32F: texstore_rgba's float working image under transfer ops.
_RGBA32F = internal.lookup(E.GL_RGBA32F)

__all__ = [
    "glTexImage1D", "glTexImage2D", "glTexImage3D",
    "glTexSubImage1D", "glTexSubImage2D", "glTexSubImage3D",
    "glTexStorage1D", "glTexStorage2D", "glTexStorage3D",
    "glGetTexImage", "glGetTexLevelParameteriv", "glGetTexLevelParameterfv",
]


# --------------------------------------------------------------------------
# Where images live


def target_object(ctx, target: int) -> TextureObject:
    """The object a (possibly face or proxy) target addresses on the active unit."""
    if target in T.PROXIES:
        proxies = ctx.__dict__.setdefault("proxy_textures", {})
        if target not in proxies:
            tex = TextureObject(0)
            tex.set_target(T.PROXIES[target])
            proxies[target] = tex
        return proxies[target]
    return ctx.bound_texture(T.object_target(target))


def choose_format(tex, target: int, level: int, internalformat: int, format: int = 0, type: int = 0):
    """The storage format of a new image (``_mesa_choose_texture_format``).

    A level above 0 asking for the internal format of the same face's level 0
    gets level 0's storage, whatever its own client format and type; otherwise
    the driver chooses, and for unsized formats the client pair can matter.
    """
    if level > 0:
        first = tex.image(T.face_index(target), 0)
        if first is not None and first.internal_format == internalformat:
            return first.fmt
    return internal.lookup(internalformat, format, type)


def _signal(err) -> None:
    """Raise a formats-module ``(code, message)`` error, if any."""
    if err is not None:
        raise GLErrorSignal(err[0], err[1])


def _int(value, what: str) -> int:
    try:
        return int(value)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{what} must be an integer, got {value!r}") from exc


#: Compressed internal formats (every GL_COMPRESSED_* enum but the glGet pname). Measured on Mesa
#: 22.3: glTexImage2D / glCopyTexImage2D accept the generic ones, S3TC, RGTC and BPTC (no error)
#: and refuse ETC2 / EAC with GL_INVALID_OPERATION (``_mesa_format_no_online_compression``);
#: glTexStorage2D accepts all but the generic ALPHA, LUMINANCE(_ALPHA), INTENSITY, RGB(A),
#: SRGB(_ALPHA), SLUMINANCE(_ALPHA) (GL_INVALID_ENUM). None of it is modelled.
COMPRESSED_FORMATS = frozenset(getattr(E, n) for n in dir(E)
                               if n.startswith("GL_COMPRESSED_") and n != "GL_COMPRESSED_TEXTURE_FORMATS")


def check_not_compressed(internalformat: int, name: str) -> None:
    """Raise NotImplementedError for a compressed internal format (Mesa takes it; pygl_soft has no codec).

    Called where an unknown internal format gets its GL error, so every
    check before that point is still exact.
    """
    if internalformat in COMPRESSED_FORMATS:
        label = next((n for n in sorted(dir(E)) if n.startswith("GL_COMPRESSED_")
                      and getattr(E, n) == internalformat), hex(internalformat))
        raise NotImplementedError(f"{name} with the compressed internal format {label} (0x{internalformat:04X}) "
                                  "is not modelled (texture compression is not emulated)")


def _client_values(data, format, type, w, h, d, unpack, dims, what, fmt=None):
    """Read client pixels as raw client values, shape (count, components).

    ``fmt`` is the destination format: a Z32F_S8 texture reads its rows with
    Mesa's truncated row stride (:func:`_z32f_s8_rows`).
    Raises ValueError for a short buffer before anything changes.
    """
    lay = client.layout(format, type)
    tight = pixelstore.unpack_image(unpack, data, w, h, d, lay.bytes_per_pixel, lay.element_size,
                                    dims, type, what=what)
    if fmt is not None and fmt.pipe == "Z32_FLOAT_S8X24_UINT" and tight is not None and w * h * d:
        tight = _z32f_s8_rows(unpack, data, w, h, d, lay, dims, type, tight)
    return client.decode(np.ascontiguousarray(tight).reshape(-1), format, type, w * h * d)


def _z32f_s8_rows(unpack, data, w, h, d, lay, dims, type, tight):
    """The client rows as ``_mesa_texstore_z32f_x24s8`` (Mesa 22.3 texstore.c) reads them.

    It steps through the rows of an image with an ``int32_t`` pointer advanced
    by ``_mesa_image_row_stride(...) / sizeof(int32_t)`` elements: the row
    stride in bytes rounded *down* to a multiple of 4. Each image starts where
    ``_mesa_image_address`` puts it (skips and image stride exact). So a
    GL_DEPTH_COMPONENT upload (GL_STENCIL_INDEX into this format is
    GL_INVALID_OPERATION; GL_DEPTH_STENCIL rows are 4 or 8 bytes a pixel) with UNSIGNED_BYTE or
    UNSIGNED_SHORT rows whose stride is not a multiple of 4 (UNPACK_ALIGNMENT 1
    or 2) reads row ``y`` from ``y * (stride // 4 * 4)`` bytes past the first:
    width 3, UNSIGNED_BYTE, alignment 1 repeats row 0 on every row; UNSIGNED_SHORT
    alignment 2 shifts row 1 by one texel. Measured:
    tests/test_depth_stencil_upload.py. The rounded offsets are never past the
    exact ones, so the size check already made covers them.
    """
    layout = pixelstore._layout(unpack, w, h, d, lay.bytes_per_pixel, dims, type, packing=False)
    if layout.row_stride % 4 == 0 or h <= 1:
        return tight
    layout = dataclasses.replace(layout, row_stride=layout.row_stride // 4 * 4)
    rows = pixelstore._gather_rows(pixelstore.client_bytes(data, type), layout)
    if unpack.swap_bytes:
        rows = pixelstore._swap_elements(rows, lay.element_size)
    return rows


def upload_transfer(ctx, fmt, format, name):
    """The pixel-transfer state when texstore applies a colour scale/bias to an upload into ``fmt``.

    ``_mesa_texstore_needs_transfer_ops``: colour textures that are not
    integer take IMAGE_SCALE_BIAS_BIT (the depth scale/bias does not touch
    them); depth and depth/stencil textures take the depth scale/bias unless
    the upload is GL_STENCIL_INDEX (``_mesa_texstore_z24_s8`` keeps the
    depth then); stencil textures take neither. Returns None when nothing
    applies (the default: today's paths, unchanged).
    """
    from .pixeltransfer import transfer_state

    ps = transfer_state(ctx)
    if ps is None or fmt.base_format == E.GL_STENCIL_INDEX:
        return None
    if fmt.base_format in (E.GL_DEPTH_COMPONENT, E.GL_DEPTH_STENCIL):
        if not ps.depth_transfer or format == E.GL_STENCIL_INDEX:
            return None
        if fmt.pipe not in ("Z16_UNORM", "Z24X8_UNORM", "Z32_UNORM", "Z32_FLOAT", "Z24_UNORM_S8_UINT",
                            "Z32_FLOAT_S8X24_UINT"):
            raise NotImplementedError(f"{name} into a {fmt.pipe} texture with a glPixelTransfer depth scale/bias "
                                      "is not modelled")
        return ps
    if fmt.is_integer or not ps.color_transfer:
        return None
    if fmt.compressed or format == E.GL_COLOR_INDEX:
        raise NotImplementedError(f"{name} into a compressed texture or from GL_COLOR_INDEX with a "
                                  "glPixelTransfer colour scale/bias is not modelled")
    return ps


def _transfer_unpack(unpack, ps, fmt):
    """The unpack state texstore_rgba's transfer path reads with.

    Measured (and so in Mesa 22.3's ``texstore_rgba``): with transfer ops the
    RGBA float image is converted from the *start* of the client image
    (``srcAddr``, not ``_mesa_image_address``), so GL_UNPACK_SKIP_PIXELS,
    SKIP_ROWS and SKIP_IMAGES are ignored (row length, alignment and image
    height still set the strides) -- a texture border is then not skipped either.
    Depth uploads (``texstore_depth_stencil``) address the image as usual.
    """
    if ps is None or _is_depth_base(fmt) or not (unpack.skip_pixels or unpack.skip_rows or unpack.skip_images):
        return unpack
    return dataclasses.replace(unpack, skip_pixels=0, skip_rows=0, skip_images=0)


def _is_depth_base(fmt) -> bool:
    return fmt.base_format in (E.GL_DEPTH_COMPONENT, E.GL_DEPTH_STENCIL)


def _store_depth_transfer(dst: np.ndarray, fmt, raw, format, type, ps) -> None:
    """``_mesa_unpack_depth_span`` under a depth scale/bias (every texstore_z* calls it).

    Its special cases (UINT -> USHORT ``>> 16`` etc.) need the default scale/bias, so
    every type takes the general path: the type's float conversion, then
    ``fl(fl(z * scale) + bias)`` clamped to [0, 1], then the texture's conversion --
    what an upload of those floats as GL_DEPTH_COMPONENT / GL_FLOAT stores. A
    GL_DEPTH_STENCIL upload stores its stencil as usual.
    """
    from .pixeltransfer import scale_bias_depth

    prev = dst.reshape(-1, fmt.channels)
    count, width = prev.shape[0], dst.shape[2]
    tight = client.encode(raw, format, type)
    z, _ = convert._depth_values(tight, type, count)
    z = scale_bias_depth(ps, z)
    if format == E.GL_DEPTH_STENCIL:
        prev = convert.upload_bytes(fmt, tight, format, type, count, prev, width)
    stored = convert.upload_bytes(fmt, z.astype("<f4").tobytes(), E.GL_DEPTH_COMPONENT, E.GL_FLOAT, count, prev,
                                  width)
    dst[...] = np.asarray(stored).reshape(dst.shape)


def _store(dst: np.ndarray, fmt, raw, format, type, ps=None, swapped: bool = False) -> None:
    """Convert raw client values into the stored texels ``dst`` (a view).

    Components the upload does not carry keep what ``dst`` held, as Mesa's
    texstore keeps the stencil of DEPTH32F_STENCIL8 when only depth is given
    (``_mesa_texstore_z32f_x24s8``) and the depth of DEPTH24_STENCIL8 given
    GL_STENCIL_INDEX. Given only depth, Mesa 22.3's ``_mesa_texstore_z24_s8`` /
    ``_s8_z24`` write an uninitialised ``malloc`` buffer as the stencil of every
    row they store (measured: heap garbage, different from run to run; the GL
    spec leaves it undefined), which no emulation can match: the old stencil is kept.
    ``ps`` (:func:`upload_transfer`): texstore_rgba's transfer path -- the
    client image converted to RGBA float (``_mesa_format_convert`` without a
    rebase: luminance is (L, L, L, 1), alpha (0, 0, 0, A)), scaled and biased
    (``_mesa_apply_rgba_transfer_ops``, no clamp), then stored from
    GL_RGBA / GL_FLOAT as any float upload is. ``swapped``: the unpack state's
    SWAP_BYTES (``raw`` holds the swapped values): see :func:`_store_swapped_depth`.
    """
    if ps is not None and _is_depth_base(fmt):
        return _store_depth_transfer(dst, fmt, raw, format, type, ps)
    if swapped and _is_depth_base(fmt) and client.layout(format, type).element_size > 1:
        return _store_swapped_depth(dst, fmt, raw, format, type)
    prev = dst.reshape(-1, fmt.channels)
    if ps is not None:
        from .pixeltransfer import scale_bias_rgba

        count = prev.shape[0]
        rgba = convert.to_storage(_RGBA32F, raw, format, type, width=dst.shape[2])
        rgba = scale_bias_rgba(ps, np.asarray(rgba, np.float32).reshape(count, 4))
        stored = convert.upload_bytes(fmt, rgba.astype("<f4").tobytes(), E.GL_RGBA, E.GL_FLOAT, count, prev,
                                      dst.shape[2])
        dst[...] = np.asarray(stored).reshape(dst.shape)
        return
    # (raw may be a PackedFloatArray carrying the client words: passed as is;
    # the width lets a stencil texture given colour pixels read row starts.)
    stored = convert.to_storage(fmt, raw, format, type, prev=prev, width=dst.shape[2])
    dst[...] = np.asarray(stored).reshape(dst.shape)


def _store_swapped_depth(dst: np.ndarray, fmt, raw, format, type) -> None:
    """A depth upload under UNPACK_SWAP_BYTES (elements wider than a byte): never the memcpy.

    ``_mesa_format_matches_format_and_type`` matches no format to swapped
    multi-byte data, so ``_mesa_texstore_can_use_memcpy`` refuses it and
    texstore_z16 / z32 / z24_s8 unpack the rows through
    ``_mesa_unpack_depth_span``'s float path: Z16 from swapped
    UNSIGNED_SHORT loses a code where the memcpy would not. Its
    UNSIGNED_INT_24_8 -> 24-bit special case ignores SwapBytes: the depth is
    the *unswapped* word ``>> 8`` while the stencil is swapped (measured:
    tests/test_pixelrect.py ``test_drawpixels_depth_stencil_types``,
    tests/test_teximage.py ``test_swapped_depth_uploads``).
    """
    prev = dst.reshape(-1, fmt.channels)
    n, width = prev.shape[0], dst.shape[2]
    tight = client.encode(raw, format, type)
    stored = np.array(convert._store_depth(fmt, tight, format, type, n, prev, width))
    if type == E.GL_UNSIGNED_INT_24_8:
        stored[:, 0] = np.frombuffer(tight, "<u4")[:n].byteswap() >> 8
    dst[...] = stored.reshape(dst.shape)


def new_image(tex, target, level, width, height, depth, internalformat, fmt, border=0, proxy=False):
    """Put a new image at (face, level) of ``tex`` and give it storage.

    The image is in place before its storage is chosen, as in Mesa
    (``_mesa_init_teximage_fields`` comes before ``st_AllocTextureImageBuffer``).
    Proxies get no storage.
    """
    face = T.face_index(target)
    img = TextureImage(width, height, depth, border, internalformat, fmt, level, face, None if proxy else tex)
    tex.images[face][level] = img
    if not proxy:
        residency.allocate(tex, img)
    return img


# --------------------------------------------------------------------------
# Size limits

#: llvmpipe refuses resources past this size (measured through proxies on
#: Mesa 22.3.6: a 4096^2 RGBA32F cube map and 512^3 RGBA32F 3-D texture fail,
#: 8192x8193 RGBA32F and 8192^2 x 5 RGBA8 arrays pass). The model counts the
#: whole mip chain, each level's width and height rounded up to 4-texel tiles
#: and each level aligned to 64 bytes; it reproduces those measurements but
#: its exact boundary is not yet confirmed.
RESOURCE_LIMIT = 1 << 31


def size_ok(fmt, target, width, height, depth) -> bool:
    """Would llvmpipe create this texture (``st_TestProxyTexImage``)?"""
    texel = np.dtype(fmt.dtype).itemsize * fmt.channels
    base = T.object_target(target)
    layers = 6 if base == E.GL_TEXTURE_CUBE_MAP else 1
    total = 0
    for level in range(T.max_chain_levels(target, width, height, depth)):
        w, h, d = T.level_size(target, level, width, height, depth)
        size = -(-w // 4) * 4 * (-(-h // 4) * 4) * d * texel * layers
        total += -(-size // 64) * 64
    return total <= RESOURCE_LIMIT


# --------------------------------------------------------------------------
# glTexImage


def _strip_border(target, w, h, d, unpack):
    """Mesa drops a texture border on upload (``strip_texture_border``).

    The stored image is the interior; the unpack state skips the border.
    """
    store = dataclasses.replace(unpack)
    if store.row_length == 0:
        store.row_length = w
    if store.image_height == 0:
        store.image_height = h
    store.skip_pixels += 1
    w -= 2
    base = T.object_target(target)
    if h >= 3 and base != E.GL_TEXTURE_1D_ARRAY:
        store.skip_rows += 1
        h -= 2
    if d >= 3 and base not in (E.GL_TEXTURE_2D_ARRAY, E.GL_TEXTURE_CUBE_MAP_ARRAY):
        store.skip_images += 1
        d -= 2
    return w, h, d, store


def _teximage(ctx, dims, target, level, internalformat, width, height, depth, border, format, type,
              pixels):
    name = f"glTexImage{dims}D"
    # PyOpenGL's pixel-argument converter resets part of the pack state before
    # every glTexImage call, whatever follows (ImageInputConverter).
    _pyopengl_pack_defaults(ctx, dims + 1)
    target, level, internalformat = int(target), _int(level, "level"), int(internalformat)
    width, height, depth, border = int(width), int(height), int(depth), int(border)
    format, type = int(format), int(type)
    if target not in T.TEXIMAGE_TARGETS[dims]:
        raise invalid_enum(f"{name}(target=0x{target:04X})")
    tex = target_object(ctx, target)
    # texture_error_check, in Mesa's order.
    if not 0 <= level < T.max_levels(ctx, target):
        raise invalid_value(f"{name}(level={level})")
    base = T.object_target(target)
    if border < 0 or border > 1 or (base == E.GL_TEXTURE_RECTANGLE and border != 0):
        raise invalid_value(f"{name}(border={border})")
    if width < 0 or height < 0 or depth < 0:
        raise invalid_value(f"{name}(width, height or depth < 0)")
    _signal(client.check_format_type(format, type))
    if internal.lookup(internalformat) is None:
        check_not_compressed(internalformat, name)
        raise invalid_value(f"{name}(internalFormat=0x{internalformat:04X})")
    if not internal.formats_agree(internalformat, format):
        raise invalid_operation(f"{name}(incompatible internalFormat = 0x{internalformat:04X}, format = 0x{format:04X})")
    if not internal.legal_for_target(base, internalformat):
        raise invalid_operation(f"{name}(bad target for texture)")
    if internal.integer_mismatch(internalformat, format):
        raise invalid_operation(f"{name}(integer/non-integer format mismatch)")
    if tex.immutable_format and target not in T.PROXIES:
        raise invalid_operation(f"{name}(immutable texture)")
    fmt = choose_format(tex, target, level, internalformat, format, type)
    dims_ok = T.legal_dimensions(ctx, target, level, width, height, depth, border)
    fits = dims_ok and size_ok(fmt, target, width, height, depth)
    face = T.face_index(target)
    if target in T.PROXIES:
        if fits:
            new_image(tex, target, level, width, height, depth, internalformat, fmt, border, proxy=True)
        else:
            tex.images[face][level] = None
        return
    if not dims_ok:
        raise invalid_value(f"{name}(invalid width={width} or height={height} or depth={depth})")
    if not fits:
        raise GLErrorSignal(E.GL_OUT_OF_MEMORY, f"{name}(image too large: {width} x {height} x {depth})")
    unpack = ctx.unpack
    if border:
        width, height, depth, unpack = _strip_border(target, width, height, depth, unpack)
    raw = None
    ps = None
    if pixels is not None and width * height * depth:
        ps = upload_transfer(ctx, fmt, format, name)
        # Read the client memory first: a short buffer raises before anything changes.
        raw = _client_values(pixels, format, type, width, height, depth, _transfer_unpack(unpack, ps, fmt), dims, name,
                             fmt)
    img = new_image(tex, target, level, width, height, depth, internalformat, fmt)
    if raw is not None:
        # No data leaves whatever the storage held (zeros when it is new).
        _store(img.data, fmt, raw, format, type, ps, bool(ctx.unpack.swap_bytes))
    ctx.on_texture_changed(tex, face, level)
    mipmap.auto_generate(ctx, tex, target, level)


@entry()
def glTexImage1D(ctx, target, level, internalformat, width, border, format, type, pixels):
    """Specify a 1-D texture image."""
    _teximage(ctx, 1, target, level, internalformat, width, 1, 1, border, format, type, pixels)


@entry()
def glTexImage2D(ctx, target, level, internalformat, width, height, border, format, type, pixels):
    """Specify a 2-D texture image (2D, rectangle, cube face or 1-D array)."""
    _teximage(ctx, 2, target, level, internalformat, width, height, 1, border, format, type, pixels)


@entry()
def glTexImage3D(ctx, target, level, internalformat, width, height, depth, border, format, type, pixels):
    """Specify a 3-D texture image (3D or 2-D array)."""
    _teximage(ctx, 3, target, level, internalformat, width, height, depth, border, format, type, pixels)


# --------------------------------------------------------------------------
# glTexSubImage


def _texsubimage(ctx, dims, target, level, x, y, z, width, height, depth, format, type, pixels):
    name = f"glTexSubImage{dims}D"
    _pyopengl_pack_defaults(ctx, dims + 1)
    target, level = int(target), _int(level, "level")
    x, y, z, width, height, depth = (int(v) for v in (x, y, z, width, height, depth))
    format, type = int(format), int(type)
    if target not in T.TEXSUBIMAGE_TARGETS[dims]:
        raise invalid_enum(f"{name}(target=0x{target:04X})")
    if not 0 <= level < T.max_levels(ctx, target):
        raise invalid_value(f"{name}(level={level})")
    if width < 0 or height < 0 or depth < 0:
        raise invalid_value(f"{name}(width, height or depth < 0)")
    tex = target_object(ctx, target)
    face = T.face_index(target)
    img = tex.image(face, level)
    if img is None:
        raise invalid_operation(f"{name}(invalid texture level {level})")
    _signal(client.check_format_type(format, type))
    if not internal.formats_agree(img.internal_format, format):
        raise invalid_operation(f"{name}(incompatible internalFormat = 0x{img.internal_format:04X}, "
                                f"format = 0x{format:04X})")
    # error_check_subtexture_dimensions (the border is always stripped here).
    if x < 0 or x + width > img.width:
        raise invalid_value(f"{name}(xoffset {x} + width {width} > {img.width})")
    if dims >= 2 and (y < 0 or y + height > img.height):
        raise invalid_value(f"{name}(yoffset {y} + height {height} > {img.height})")
    if dims == 3 and (z < 0 or z + depth > img.depth):
        raise invalid_value(f"{name}(zoffset {z} + depth {depth} > {img.depth})")
    if img.fmt.is_integer != client.is_integer_format(format):
        raise invalid_operation(f"{name}(integer/non-integer format mismatch)")
    if width * height * depth == 0 or pixels is None:
        return
    ps = upload_transfer(ctx, img.fmt, format, name)
    raw = _client_values(pixels, format, type, width, height, depth, _transfer_unpack(ctx.unpack, ps, img.fmt),
                         dims, name, img.fmt)
    _store(img.data[z:z + depth, y:y + height, x:x + width], img.fmt, raw, format, type, ps,
           bool(ctx.unpack.swap_bytes))
    ctx.on_texture_changed(tex, face, level)
    mipmap.auto_generate(ctx, tex, target, level)


@entry()
def glTexSubImage1D(ctx, target, level, xoffset, width, format, type, pixels):
    """Replace part of a 1-D texture image."""
    _texsubimage(ctx, 1, target, level, xoffset, 0, 0, width, 1, 1, format, type, pixels)


@entry()
def glTexSubImage2D(ctx, target, level, xoffset, yoffset, width, height, format, type, pixels):
    """Replace part of a 2-D texture image."""
    _texsubimage(ctx, 2, target, level, xoffset, yoffset, 0, width, height, 1, format, type, pixels)


@entry()
def glTexSubImage3D(ctx, target, level, xoffset, yoffset, zoffset, width, height, depth, format, type,
                    pixels):
    """Replace part of a 3-D texture image."""
    _texsubimage(ctx, 3, target, level, xoffset, yoffset, zoffset, width, height, depth, format, type,
                 pixels)


# --------------------------------------------------------------------------
# glTexStorage


#: Unsized formats glTexStorage refuses (``_mesa_is_legal_tex_storage_format``).
_UNSIZED = {
    E.GL_ALPHA, E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA, E.GL_INTENSITY, E.GL_RED, E.GL_RG, E.GL_RGB,
    E.GL_RGBA, E.GL_BGRA, E.GL_DEPTH_COMPONENT, E.GL_DEPTH_STENCIL, E.GL_COMPRESSED_ALPHA,
    E.GL_COMPRESSED_LUMINANCE_ALPHA, E.GL_COMPRESSED_LUMINANCE, E.GL_COMPRESSED_INTENSITY,
    E.GL_COMPRESSED_RGB, E.GL_COMPRESSED_RGBA, E.GL_COMPRESSED_SRGB, E.GL_COMPRESSED_SRGB_ALPHA,
    E.GL_COMPRESSED_SLUMINANCE, E.GL_COMPRESSED_SLUMINANCE_ALPHA, E.GL_RED_INTEGER, E.GL_GREEN_INTEGER,
    E.GL_BLUE_INTEGER, E.GL_ALPHA_INTEGER, E.GL_RGB_INTEGER, E.GL_RGBA_INTEGER, E.GL_BGR_INTEGER,
    E.GL_BGRA_INTEGER, E.GL_LUMINANCE_INTEGER_EXT, E.GL_LUMINANCE_ALPHA_INTEGER_EXT,
}


def _legal_storage_format(internalformat: int) -> bool:
    return internalformat not in _UNSIZED and internal.lookup(internalformat) is not None


def _texstorage(ctx, dims, target, levels, internalformat, width, height, depth):
    name = f"glTexStorage{dims}D"
    target, levels, internalformat = int(target), int(levels), int(internalformat)
    width, height, depth = int(width), int(height), int(depth)
    if target not in T.TEXSTORAGE_TARGETS[dims]:
        raise invalid_enum(f"{name}(illegal target=0x{target:04X})")
    if not _legal_storage_format(internalformat):
        if internalformat not in _UNSIZED:  # the generic compressed formats are INVALID_ENUM (measured)
            check_not_compressed(internalformat, name)
        raise invalid_enum(f"{name}(internalformat = 0x{internalformat:04X})")
    tex = target_object(ctx, target)
    proxy = target in T.PROXIES
    # tex_storage_error_check
    if width < 1 or height < 1 or depth < 1:
        raise invalid_value(f"{name}(width, height or depth < 1)")
    if levels < 1:
        raise invalid_value(f"{name}(levels < 1)")
    if levels > T.max_levels(ctx, target):
        raise invalid_operation(f"{name}(levels too large)")
    if levels > T.max_chain_levels(target, width, height, depth):
        raise invalid_operation(f"{name}(too many levels for max texture dimension)")
    if not proxy and tex.name == 0:
        raise invalid_operation(f"{name}(texture object 0)")
    if not proxy and tex.immutable_format:
        raise invalid_operation(f"{name}(immutable)")
    base = T.object_target(target)
    if not internal.legal_for_target(base, internalformat):
        raise invalid_operation(f"{name}(bad target for texture)")
    fmt = internal.lookup(internalformat)
    dims_ok = T.legal_dimensions(ctx, target, 0, width, height, depth, 0)
    if not dims_ok and not proxy:
        raise invalid_value(f"{name}(invalid width, height or depth)")
    fits = dims_ok and size_ok(fmt, target, width, height, depth)
    if not fits and not proxy:
        raise GLErrorSignal(E.GL_OUT_OF_MEMORY, f"{name}(texture too large)")
    dims_ok = fits
    faces = len(tex.images)
    if not proxy:
        tex.resource = residency.Resource(tex.target, fmt, *residency.pipe_dims(tex.target, width, height, depth),
                                          levels - 1)
    # initialize_texture_fields: levels past `levels` keep what they held;
    # a proxy that does not fit is cleared whole (clear_texture_fields).
    for face in range(faces):
        for level in range(len(tex.images[face])):
            if not dims_ok:
                tex.images[face][level] = None
            elif level < levels:
                w, h, d = T.level_size(target, level, width, height, depth)
                img = TextureImage(w, h, d, 0, internalformat, fmt, level, face, None if proxy else tex)
                img.resource = None if proxy else tex.resource
                tex.images[face][level] = img
    if not proxy:
        tex.immutable_format = True
        tex.immutable_levels = levels
        # _mesa_set_texture_view_state: the whole storage is the view.
        tex.view_num_levels = levels
        tex.view_num_layers = {E.GL_TEXTURE_CUBE_MAP: 6, E.GL_TEXTURE_2D_ARRAY: depth,
                               E.GL_TEXTURE_1D_ARRAY: height}.get(base, 1)
        for face in range(faces):
            ctx.on_texture_changed(tex, face, None)


@entry()
def glTexStorage1D(ctx, target, levels, internalformat, width):
    """Allocate an immutable 1-D texture."""
    _texstorage(ctx, 1, target, levels, internalformat, width, 1, 1)


@entry()
def glTexStorage2D(ctx, target, levels, internalformat, width, height):
    """Allocate an immutable 2-D, rectangle, cube or 1-D array texture."""
    _texstorage(ctx, 2, target, levels, internalformat, width, height, 1)


@entry()
def glTexStorage3D(ctx, target, levels, internalformat, width, height, depth):
    """Allocate an immutable 3-D or 2-D array texture."""
    _texstorage(ctx, 3, target, levels, internalformat, width, height, depth)


# --------------------------------------------------------------------------
# glGetTexImage


#: What PyOpenGL's glGetTexImage (no output array) sets before reading:
#: setupDefaultTransferMode and rankPacking for the image's rank
#: (OpenGL/images.py, OpenGL/GL/images.py).
def _pyopengl_pack_defaults(ctx, rank: int) -> None:
    ctx.pack.swap_bytes = False
    ctx.pack.lsb_first = False
    if rank == 2:
        ctx.pack.row_length = 0
        ctx.pack.skip_rows = 0
    elif rank == 3:
        ctx.pack.skip_images = 0
        ctx.pack.image_height = 0
    ctx.pack.alignment = 1


#: Formats and types PyOpenGL can size a result array for
#: (``OpenGL.images.COMPONENT_COUNTS`` and ``TYPE_TO_ARRAYTYPE``, 3.1.x).
_PYOPENGL_FORMATS = {
    E.GL_ALPHA: 1, E.GL_ALPHA_INTEGER: 1, E.GL_BGR: 3, E.GL_BGRA: 4, E.GL_BITMAP: 1, E.GL_BLUE: 1,
    E.GL_BLUE_INTEGER: 1, E.GL_COLOR_INDEX: 1, E.GL_DEPTH_COMPONENT: 1, E.GL_GREEN: 1, E.GL_GREEN_INTEGER: 1,
    E.GL_LUMINANCE: 1, E.GL_LUMINANCE_ALPHA: 2, E.GL_RED: 1, E.GL_RED_INTEGER: 1, E.GL_RGB: 3, E.GL_RGBA: 4,
    E.GL_RGBA_INTEGER: 4, E.GL_RGB_INTEGER: 3, E.GL_STENCIL_INDEX: 1,
}
_PYOPENGL_TIGHT = {
    E.GL_UNSIGNED_BYTE_3_3_2: 3, E.GL_UNSIGNED_BYTE_2_3_3_REV: 3, E.GL_UNSIGNED_SHORT_4_4_4_4: 4,
    E.GL_UNSIGNED_SHORT_4_4_4_4_REV: 4, E.GL_UNSIGNED_SHORT_5_5_5_1: 4, E.GL_UNSIGNED_SHORT_1_5_5_5_REV: 4,
    E.GL_UNSIGNED_SHORT_5_6_5: 3, E.GL_UNSIGNED_SHORT_5_6_5_REV: 3, E.GL_UNSIGNED_INT_8_8_8_8: 4,
    E.GL_UNSIGNED_INT_8_8_8_8_REV: 4, E.GL_UNSIGNED_INT_10_10_10_2: 4, E.GL_UNSIGNED_INT_2_10_10_10_REV: 4,
    E.GL_BITMAP: 8,
}
_PYOPENGL_TYPES = {
    E.GL_BYTE, E.GL_UNSIGNED_BYTE, E.GL_SHORT, E.GL_UNSIGNED_SHORT, E.GL_INT, E.GL_UNSIGNED_INT, E.GL_FLOAT,
    E.GL_DOUBLE, E.GL_HALF_FLOAT, *_PYOPENGL_TIGHT,
}


def _pyopengl_result_check(format: int, type: int) -> None:
    """Refuse what PyOpenGL's glGetTexImage cannot allocate a result for."""
    if format not in _PYOPENGL_FORMATS:
        raise ValueError(f"glGetTexImage: unrecognised image format 0x{format:04X} for a returned array "
                         "(PyOpenGL cannot size it); pass an output array")
    count = _PYOPENGL_FORMATS[format]
    if count > 1 and type in _PYOPENGL_TIGHT and _PYOPENGL_TIGHT[type] < count:
        raise ValueError(f"glGetTexImage: image type 0x{type:04X} supports {_PYOPENGL_TIGHT[type]} components, "
                         f"but format 0x{format:04X} requires {count}")


def _pyopengl_dims(target, img) -> tuple:
    """The dims PyOpenGL reads with glGetTexLevelParameter before a read-back."""
    if target == E.GL_TEXTURE_1D:
        return (img.width,) if img else (0,)
    if target == E.GL_TEXTURE_2D:
        return (img.width, img.height) if img else (0, 0)
    return (img.width, img.height, img.depth) if img else (0, 0, 0)


@entry()
def glGetTexImage(ctx, target, level, format, type, array=None):
    """Read a texture image back, with PyOpenGL's conventions.

    With no ``array``, PyOpenGL first resets part of the pack state (as
    :func:`_pyopengl_pack_defaults` records: swap bytes and LSB-first off,
    alignment 1, and rows/images skips of the image's rank) and returns
    ``bytes`` for GL_UNSIGNED_BYTE, else a numpy array shaped
    ``dims + (components,)``. With ``array`` (a writable buffer) the data is
    written there under the full pack state and nothing is returned.
    """
    target, level, format, type = int(target), _int(level, "level"), int(format), int(type)
    name = "glGetTexImage"
    face = T.face_index(target)
    tex = target_object(ctx, target) if target in T.GETTEXIMAGE_TARGETS else None
    img = tex.image(face, level) if tex is not None and 0 <= level < 15 else None
    owned = array is None
    if ctx.buffer_bindings.get(E.GL_PIXEL_PACK_BUFFER) is not None:
        raise NotImplementedError("glGetTexImage into a pixel pack buffer is not modelled yet")
    if owned:
        if type not in _PYOPENGL_TYPES:
            raise ValueError(f"glGetTexImage: PyOpenGL has no array type for type 0x{type:04X}; "
                             "pass an output array")
        dims = _pyopengl_dims(target, img)
        # PyOpenGL issues these glPixelStorei calls itself, before glGetTexImage.
        _pyopengl_pack_defaults(ctx, len(dims) + 1)
        _pyopengl_result_check(format, type)
    if target not in T.GETTEXIMAGE_TARGETS:
        raise invalid_enum(f"{name}(target=0x{target:04X})")
    if not 0 <= level < T.max_levels(ctx, target):
        raise invalid_value(f"{name}(level = {level})")
    _signal(client.check_format_type(format, type))
    if img is None or img.width * img.height * img.depth == 0:
        return _empty_result(format, type, dims) if owned else None
    _signal(convert.check_readback(img.fmt, format, type))
    lay = client.layout(format, type)
    raw = convert.from_storage(img.fmt, img.data.reshape(-1, img.fmt.channels), format, type)
    tight = np.frombuffer(client.encode(raw, format, type), dtype=np.uint8)
    base = T.object_target(target)
    image_dims = 3 if base in (E.GL_TEXTURE_3D, E.GL_TEXTURE_2D_ARRAY) else 2
    # Mesa reads a 1-D array back as `layers` images of one row each: the
    # pack IMAGE_HEIGHT is then the layer stride (texgetimage.c).
    w, h, d = (img.width, 1, img.height) if base == E.GL_TEXTURE_1D_ARRAY else (img.width, img.height, img.depth)
    store = ctx.pack
    if format == E.GL_STENCIL_INDEX and lay.bytes_per_pixel > 1:
        # Mesa writes stencil read-backs as one byte per texel whatever the
        # type, at the addresses the type's size gives (measured: each row's
        # w bytes at the start of a w*sizeof(type) row, the rest untouched).
        # Modelled as byte pixels in rows `sizeof(type)` times as long.
        size = lay.bytes_per_pixel
        tight = tight[:w * h * d]  # the stencil bytes, in texel order
        store = dataclasses.replace(store, row_length=(store.row_length or w) * size,
                                    skip_pixels=store.skip_pixels * size)
        if owned:
            full = np.zeros(w * h * d * size, np.uint8)
            pixelstore.pack_image(dataclasses.replace(store, alignment=1), tight, w, h, d, 1, 1, image_dims, type,
                                  out=full)
            tight = full
        lay = client.Layout(1, 1, 1, False) if not owned else lay
    if owned:
        size = pixelstore.required_size(ctx.pack, w, h, d, lay.bytes_per_pixel, lay.element_size, image_dims)
        if size > tight.size:
            raise ValueError(
                f"{name}: the pack state (row length {ctx.pack.row_length}, skip pixels "
                f"{ctx.pack.skip_pixels}, skip rows {ctx.pack.skip_rows}) needs {size} bytes but "
                f"PyOpenGL's result array holds {tight.size}; pass an output array")
        return _as_pyopengl_result(tight.tobytes(), format, type, dims)
    pixelstore.pack_image(store, tight, w, h, d, lay.bytes_per_pixel, lay.element_size, image_dims, type,
                          out=array)
    return None


def _result_dtype(type: int):
    return {
        E.GL_UNSIGNED_BYTE: np.uint8, E.GL_BYTE: np.int8, E.GL_UNSIGNED_SHORT: np.uint16,
        E.GL_SHORT: np.int16, E.GL_UNSIGNED_INT: np.uint32, E.GL_INT: np.int32,
        E.GL_FLOAT: np.float32, E.GL_HALF_FLOAT: np.float16,
    }.get(type)


def _as_pyopengl_result(data: bytes, format: int, type: int, dims: tuple):
    """Shape read-back bytes as PyOpenGL's glGetTexImage returns them."""
    if type == E.GL_UNSIGNED_BYTE:
        return data
    lay = client.layout(format, type)
    dtype = _result_dtype(type)
    if dtype is None:  # packed types: one element of the packed size per pixel
        dtype = {1: np.uint8, 2: np.uint16, 4: np.uint32, 8: np.uint32}[lay.element_size]
    array = np.frombuffer(data, dtype=dtype).copy()
    per_pixel = array.size // max(1, int(np.prod(dims)))
    return array.reshape(dims + ((per_pixel,) if per_pixel > 1 else ()))


def _empty_result(format, type, dims):
    return _as_pyopengl_result(b"", format, type, tuple(0 for _ in dims)) if type != E.GL_UNSIGNED_BYTE else b""


# --------------------------------------------------------------------------
# glGetTexLevelParameter


#: Format-dependent pnames answered by ``internal.level_parameter``.
_FORMAT_PNAMES = {
    E.GL_TEXTURE_RED_SIZE, E.GL_TEXTURE_GREEN_SIZE, E.GL_TEXTURE_BLUE_SIZE, E.GL_TEXTURE_ALPHA_SIZE,
    E.GL_TEXTURE_INTENSITY_SIZE, E.GL_TEXTURE_LUMINANCE_SIZE, E.GL_TEXTURE_DEPTH_SIZE, E.GL_TEXTURE_STENCIL_SIZE,
    E.GL_TEXTURE_SHARED_SIZE, E.GL_TEXTURE_COMPRESSED, E.GL_TEXTURE_RED_TYPE, E.GL_TEXTURE_GREEN_TYPE,
    E.GL_TEXTURE_BLUE_TYPE, E.GL_TEXTURE_ALPHA_TYPE, E.GL_TEXTURE_LUMINANCE_TYPE, E.GL_TEXTURE_INTENSITY_TYPE,
    E.GL_TEXTURE_DEPTH_TYPE,
}
#: Pnames with a fixed answer for every image that is not a buffer texture.
_FIXED_PNAMES = {
    E.GL_TEXTURE_SAMPLES: 0, E.GL_TEXTURE_FIXED_SAMPLE_LOCATIONS: E.GL_TRUE,
    E.GL_TEXTURE_BUFFER_DATA_STORE_BINDING: 0, E.GL_TEXTURE_BUFFER_OFFSET: 0, E.GL_TEXTURE_BUFFER_SIZE: 0,
}


def _level_parameter(ctx, target, level, pname, name):
    """``get_tex_level_parameter_image`` (texparam.c).

    An undefined image answers from a dummy image (internal format GL_RGBA,
    sizes 0, types GL_NONE), but the pname is still checked.
    """
    target, level, pname = int(target), _int(level, "level"), int(pname)
    if target not in T.LEVELPARAM_TARGETS:
        raise invalid_enum(f"{name}(target=0x{target:04X})")
    if not 0 <= level < T.max_levels(ctx, target):
        raise invalid_value(f"{name}(level out of range)")
    img = target_object(ctx, target).image(T.face_index(target), level)
    if pname in _FIXED_PNAMES:
        return _FIXED_PNAMES[pname]
    if pname == E.GL_TEXTURE_COMPRESSED_IMAGE_SIZE:
        raise invalid_operation(f"{name}(pname=GL_TEXTURE_COMPRESSED_IMAGE_SIZE)")
    if pname == E.GL_TEXTURE_INTERNAL_FORMAT:
        return E.GL_RGBA if img is None else img.internal_format
    sizes = {E.GL_TEXTURE_WIDTH: "width", E.GL_TEXTURE_HEIGHT: "height", E.GL_TEXTURE_DEPTH: "depth",
             E.GL_TEXTURE_BORDER: "border"}
    if pname in sizes:
        return 0 if img is None else getattr(img, sizes[pname])
    if pname in _FORMAT_PNAMES:
        return 0 if img is None else internal.level_parameter(img.fmt, pname)
    raise invalid_enum(f"{name}(pname=0x{pname:04X})")


@entry(default=np.int32(0))
def glGetTexLevelParameteriv(ctx, target, level, pname):
    """Query one parameter of one texture image, as an int32."""
    return np.int32(_level_parameter(ctx, target, level, pname, "glGetTexLevelParameteriv"))


@entry(default=np.float32(0))
def glGetTexLevelParameterfv(ctx, target, level, pname):
    """Query one parameter of one texture image, as a float32."""
    return np.float32(_level_parameter(ctx, target, level, pname, "glGetTexLevelParameterfv"))
