"""The default framebuffer: clearing and copying into textures (glReadPixels: :mod:`.readpixels`).

The colour buffer is RGBA8 (rows bottom to top, as GL addresses windows)
and the depth buffer 24-bit. glClear converts the clear colour as llvmpipe
packs it: ``round_half_even(fl(clamp(c, 0, 1) * 255))`` (measured on 4,768
values, 100%; ``floor(c*255 + 0.5)`` matched 97.3%). glCopyTexImage* and
glCopyTexSubImage* follow ``copytexture_error_check`` /
``copytexsubimage_error_check`` in Mesa's ``teximage.c`` and clip the source
rectangle to the framebuffer (``_mesa_clip_copytexsubimage``): texels whose
source lies outside keep what they held (zero for a new image).
"""
from __future__ import annotations

import numpy as np

from . import enums as E
from . import targets as T
from .entry import entry
from .errors import GLErrorSignal, invalid_enum, invalid_operation, invalid_value
from ..formats import convert, internal

__all__ = ["glClearColor", "glClearDepth", "glClear", "glCopyTexImage1D", "glCopyTexImage2D",
           "glCopyTexSubImage1D", "glCopyTexSubImage2D", "glCopyTexSubImage3D"]


@entry()
def glClearColor(ctx, red, green, blue, alpha):
    """Set the clear colour (stored as given; clamped when the buffer is cleared)."""
    ctx.clear_color = tuple(float(np.float32(v)) for v in (red, green, blue, alpha))


@entry()
def glClearDepth(ctx, depth):
    """Set the clear depth, clamped to [0, 1] (GL 4.6 section 17.4.3)."""
    ctx.clear_depth = float(min(max(float(depth), 0.0), 1.0))


_CLEAR_BITS = E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT | E.GL_STENCIL_BUFFER_BIT | E.GL_ACCUM_BUFFER_BIT


@entry()
def glClear(ctx, mask):
    """Clear the colour, depth and/or stencil buffer (GL 4.6 section 17.4.3).

    The clear is confined to the scissor box when GL_SCISSOR_TEST is
    enabled, honours glColorMask per channel, glDepthMask and the front
    glStencilMask (the stencil buffer: glClearStencil's value, low 8 bits).
    """
    mask = int(mask)
    if mask & ~_CLEAR_BITS:
        raise invalid_value(f"glClear(0x{mask:x})")
    from .fbo_objects import check_draw_complete

    check_draw_complete(ctx, "glClear")  # clear.c: after the mask check
    if getattr(getattr(ctx, "ff", None), "bitmap_cache", None) is not None:
        from ..pipeline.pixelrect import flush_bitmap_cache

        flush_bitmap_cache(ctx)  # st_Clear: batched glBitmap calls are drawn first
    ff = getattr(ctx, "ff", None)
    region = (slice(None), slice(None))
    if ff is not None and E.GL_SCISSOR_TEST in ff.enables:
        from ..pipeline.geomstate import geom_state
        x, y, w, h = geom_state(ctx).scissor
        region = (slice(max(y, 0), max(y + h, 0)), slice(max(x, 0), max(x + w, 0)))
    if mask & E.GL_COLOR_BUFFER_BIT:
        surfaces = ctx.draw_surfaces
        if getattr(surfaces, "extra_draw_points", None):  # glDrawBuffers: every buffer, each in its format
            try:
                for point in surfaces.draw_points():
                    surfaces.active = point
                    _clear_color(ctx, ff, region)
            finally:
                surfaces.active = None
        else:
            _clear_color(ctx, ff, region)
    if mask & E.GL_DEPTH_BUFFER_BIT and (ff is None or ff.depth_mask) and ctx.depth is not None:
        # util_pack_z: for Z24 lrint(double(depth) * 0xffffff), in double (measured: a float32
        # product differs on ~21% of random depths); every depth format: depthstore.clear_value
        from ..pipeline.depthstore import clear_value, depth_kind, depth_values
        depth = float(getattr(ctx, "clear_depth", 1.0))
        if _depth_clear_by_quad(ctx, mask, region):
            # st_cb_clear.c clear_with_quad: a quad at ndc z = (float)(Clear * 2.0 - 1.0) (double
            # arithmetic), viewport z * 0.5 + 0.5, stored by the fragment path (lp_bld_depth's conversion)
            ndc = np.float32(depth * 2.0 - 1.0)
            win = np.float32(np.float32(ndc * np.float32(0.5)) + np.float32(0.5))
            ctx.depth[region] = depth_values(np.array([win], np.float32), ctx)[0]
        else:
            ctx.depth[region] = clear_value(depth_kind(ctx.draw_surfaces), depth)
    stencil = getattr(ctx, "stencil", None)
    if mask & E.GL_STENCIL_BUFFER_BIT and stencil is not None:
        # the clear value's low 8 bits through the front write mask (st_Clear; measured:
        # glClearStencil(0x1234) clears to 0x34; write mask 0x0F keeps the high nibble)
        from ..pipeline.stencil import stencil_state
        st = stencil_state(ctx)
        wm = st.write_mask[0] & 0xFF
        if wm:
            old = stencil[region]
            stencil[region] = (old & ~np.uint8(wm)) | np.uint8(st.clear & wm)
    ctx.draw_surfaces.written()


def _clear_color(ctx, ff, region) -> None:
    """Clear the colour buffer ``ctx.color`` addresses (glClearColor through glColorMask, in the scissor box)."""
    color = ctx.color
    channels = [0, 1, 2, 3]
    if ff is not None:
        from ..pipeline.fragstate import fragment_state
        channels = [k for k, on in enumerate(fragment_state(ctx).blend.color_mask) if on]
    codec = getattr(ctx.draw_surfaces, "color_codec", None)
    if color.dtype != np.uint8 or codec is not None:
        # a float or other unorm colour buffer (depthstore.float_clear_values / ColorCodec); a
        # scissored or channel-masked clear is st_Clear's quad (the fragment path's conversion)
        from ..pipeline.depthstore import float_clear_values
        fmt = ctx.draw_surfaces.color_format
        surf = {"RGBA".index(c) for c in "".join(fmt.channel_names)}
        by_quad = _partial(ctx, region) or not surf <= set(channels)
        clear = getattr(ctx, "clear_color", (0.0, 0.0, 0.0, 0.0))
        value = codec.clear_values(clear, by_quad) if codec is not None else \
            float_clear_values(ctx, clear, by_quad)
    else:
        rgba = np.clip(np.array(getattr(ctx, "clear_color", (0.0, 0.0, 0.0, 0.0)), dtype=np.float32), 0, 1)
        rgba = np.nan_to_num(rgba, nan=0.0)
        value = np.rint(rgba * np.float32(255)).astype(np.uint8)
    for k in channels:
        color[region + (k,)] = value[k]


def _partial(ctx, region) -> bool:
    """``is_scissor_enabled`` (st_cb_clear.c): the scissor box leaves part of the buffer out."""
    ys, xs = region
    return ((xs.start or 0) > 0 or (ys.start or 0) > 0 or (xs.stop is not None and xs.stop < ctx.width)
            or (ys.stop is not None and ys.stop < ctx.height))


def _depth_clear_by_quad(ctx, mask: int, region) -> bool:
    """Whether st_Clear clears the depth buffer with a quad (st_cb_clear.c) rather than ``pipe->clear``.

    llvmpipe lacks PIPE_CAP_CLEAR_SCISSORED: a scissor box that leaves part of the buffer out draws a
    quad (``is_scissor_enabled``); depth and stencil are always cleared together, so a stencil clear
    through a partial write mask (``is_stencil_masked``) takes the depth clear along with it.
    """
    if _partial(ctx, region):
        return True
    if mask & E.GL_STENCIL_BUFFER_BIT and getattr(ctx, "stencil", None) is not None:
        from ..pipeline.stencil import stencil_state
        wm = stencil_state(ctx).write_mask[0] & 0xFF
        return wm not in (0, 0xFF)
    return False


# --------------------------------------------------------------------------
# Copies from the framebuffer into textures


def _framebuffer_texels(ctx, fmt, x, y, width, height, is_depth):
    """The source rectangle converted to ``fmt``, and the mask of texels inside the framebuffer."""
    from .pixeltransfer import transfer_state

    src = ctx.read_surfaces
    ps = transfer_state(ctx)
    if ps is not None and (ps.depth_transfer if is_depth else ps.color_transfer):
        # _mesa_texstore_needs_transfer_ops: st_CopyTexSubImage's blit is refused (core/pixeltransfer.py)
        return _fallback_texels(ctx, src, fmt, x, y, width, height, is_depth, ps)
    inside = np.zeros((height, width), dtype=bool)
    x0, y0 = max(x, 0), max(y, 0)
    x1, y1 = min(x + width, src.width), min(y + height, src.height)
    if is_depth:
        region = np.zeros((height, width), dtype=np.uint32)
        if x1 > x0 and y1 > y0:
            region[y0 - y:y1 - y, x0 - x:x1 - x] = src.gl_rows(src.depth)[y0:y1, x0:x1]
        # llvmpipe copies depth with a blit: the Z24 value is read as the
        # sampler reads it, fl(z * fl(1 / 0xffffff)), and stored into the
        # texture's format from that float (measured on Z16, Z24, Z32, Z32F,
        # Z24S8: tests/test_copyteximage.py::test_copy_depth_formats)
        # llvmpipe's depth store then packs that float: Z16 rint(z * 65535),
        # Z24 the value itself (the round trip is exact), Z32 unorm as
        # lp_build_clamped_float_to_unsigned_norm's widest case: r = fptoui(z * 2^31),
        # then (r << 1) - (r >> 31) mod 2^32 (1.0 -> 0xffffffff), float depth z
        # (the source in any depth format: read as the sampler reads it, depthstore.sampled_depth)
        from ..pipeline.depthstore import depth_kind, sampled_depth
        kind = depth_kind(src)
        raw = region.reshape(-1, 1)
        z = sampled_depth(kind, raw)
        stored = convert.to_storage(fmt, z, E.GL_DEPTH_COMPONENT, E.GL_FLOAT)
        if fmt.kind in ("depth", "depth_stencil") and fmt.bits[0] != 32 or fmt.pipe == "Z32_UNORM":
            bits = fmt.bits[0]
            if bits == 16:
                d = np.rint(z * np.float32(65535))
            elif bits == 24 and kind == "z24":
                d = raw
            elif bits == 24:
                d = np.rint(z * np.float32(16777215))
            else:
                r = (z * np.float32(2.0 ** 31)).astype(np.float64).astype(np.uint64)
                d = ((r << np.uint64(1)) - (r >> np.uint64(31))) & np.uint64(0xFFFFFFFF)
            stored[:, :1] = d.astype(stored.dtype)
        if "S" in fmt.channel_names:
            # st_get_blit_mask: a DEPTH_STENCIL texture from the read depth buffer, which is a packed
            # depth-stencil one whenever the copy is legal (_no_source), copies the stencil too
            # (PIPE_MASK_ZS; measured: tests/test_copyteximage.py::test_copy_depth_stencil)
            st = np.zeros((height, width), dtype=np.uint8)
            if x1 > x0 and y1 > y0:
                st[y0 - y:y1 - y, x0 - x:x1 - x] = src.gl_rows(src.stencil)[y0:y1, x0:x1]
            stored[:, fmt.channel_names.index("S")] = st.reshape(-1).astype(stored.dtype)
    else:
        if src.color is not None and (src.color.dtype != np.uint8 or getattr(src, "color_codec", None) is not None):
            raise NotImplementedError("glCopyTexImage from a float, RGB565, RGBA4, RGB5_A1, RGB10_A2 or RGBA16 "
                                      "colour buffer is not modelled")
        region = np.zeros((height, width, 4), dtype=np.uint8)
        if x1 > x0 and y1 > y0:
            region[y0 - y:y1 - y, x0 - x:x1 - x] = src.gl_rows(src.color)[y0:y1, x0:x1]
        stored = _blit_color_store(fmt, region.reshape(-1, 4))
    if x1 > x0 and y1 > y0:
        inside[y0 - y:y1 - y, x0 - x:x1 - x] = True
    return np.asarray(stored).reshape(height, width, fmt.channels), inside


#: Destination formats whose blit store differs from texstore's: llvmpipe packs 5-, 3- and 2-bit
#: channels from unorm8 by ``scale_bits`` (``u8 >> 3`` for 5 and 6 bits), where texstore rounds.
_BLIT_STORE_8 = frozenset({"B5G6R5_UNORM", "B5G5R5A1_UNORM", "B5G5R5X1_UNORM", "B2G3R3_UNORM",
                           "B4G4R4A4_UNORM", "B4G4R4X4_UNORM"})


def _blit_color_store(fmt, rgba8: np.ndarray) -> np.ndarray:
    """(N, 4) uint8 RGBA from the colour buffer stored into ``fmt`` as st_CopyTexSubImage's blit does.

    The blit (``pipe->blit``: util_blitter's textured quad) samples the RGBA8
    source as float and stores the fragment colour into the texture as a
    render target, i.e. llvmpipe's colour store (lp_state_fs.c): for RGB565,
    RGB5_A1, RGB5, R3_G3_B2 (and RGBA4, RGB4, RGBA2, where texstore agrees)
    the unorm8 value scaled down by ``scale_bits`` (``u8 >> (8 - b)`` for 5
    and 6 bits; :class:`pygl_soft.pipeline.depthstore.ColorCodec`), not
    texstore's rounding (measured on all 256 values per channel:
    tests/test_copyteximage.py::test_copy_packed_sweep). Every other
    uncompressed colour format measured equal to texstore from
    GL_RGBA / GL_UNSIGNED_BYTE on the same sweep.
    """
    if fmt.pipe in _BLIT_STORE_8:
        from ..pipeline.depthstore import ColorCodec
        return ColorCodec(fmt).to_stored(rgba8).astype(fmt.dtype)
    return convert.to_storage(fmt, rgba8, E.GL_RGBA, E.GL_UNSIGNED_BYTE)


def _fallback_texels(ctx, src, fmt, x, y, width, height, is_depth, ps):
    """``fallback_copy_texsubimage`` (st_cb_texture.c), taken when a scale/bias applies to the copy.

    Depth: the source as 32-bit unorm (``util_format_unpack_z_32unorm``: Z24
    gives ``z << 8 | z >> 16``), ``_mesa_scale_and_bias_depth_uint`` (double,
    clamped, truncated), packed into the texture (``util_format_pack_z_32unorm``:
    Z16 ``>> 16``, Z24 ``>> 8``, Z32 as is, Z32F ``(float)(z * (1.0 / 0xffffffff))``).
    Colour: ``pipe_get_tile_rgba`` (``x * (1.0f / 255)``), then ``_mesa_texstore``
    from GL_RGBA / GL_FLOAT with the transfer ops (scale and bias, no clamp).
    """
    from .pixeltransfer import scale_bias_depth_uint, scale_bias_rgba
    from .teximage import _RGBA32F

    inside = np.zeros((height, width), dtype=bool)
    x0, y0 = max(x, 0), max(y, 0)
    x1, y1 = min(x + width, src.width), min(y + height, src.height)
    if x1 > x0 and y1 > y0:
        inside[y0 - y:y1 - y, x0 - x:x1 - x] = True
    if is_depth:
        from ..pipeline.depthstore import depth_kind
        if depth_kind(src) != "z24" or fmt.kind not in ("depth", "depth_float"):
            raise NotImplementedError("glCopyTex(Sub)Image with a depth scale/bias is modelled from a Z24 depth "
                                      "buffer into a DEPTH_COMPONENT texture only")
        region = np.zeros((height, width), dtype=np.uint32)
        if x1 > x0 and y1 > y0:
            region[y0 - y:y1 - y, x0 - x:x1 - x] = src.gl_rows(src.depth)[y0:y1, x0:x1]
        z24 = region.reshape(-1).astype(np.uint32) & np.uint32(0xFFFFFF)
        z32 = scale_bias_depth_uint(ps, (z24 << np.uint32(8)) | (z24 >> np.uint32(16)))
        bits = 32 if fmt.kind == "depth_float" else fmt.bits[0]
        if fmt.kind == "depth_float":
            stored = (z32.astype(np.float64) * (1.0 / 0xFFFFFFFF)).astype(np.float32)
        else:
            stored = (z32 >> np.uint32(32 - bits)).astype(fmt.dtype)
        return stored.reshape(height, width, 1), inside
    if src.color is not None and (src.color.dtype != np.uint8 or getattr(src, "color_codec", None) is not None):
        raise NotImplementedError("glCopyTexImage from a float or non-8-bit colour buffer is not modelled")
    if getattr(src, "flip_y", False):
        # Mesa 22.3 bug: fallback_copy_texsubimage sets unpack.Invert for a Y_0_TOP
        # framebuffer and texstore_rgba's transfer path then converts from srcAddr
        # with a negative row stride -- it reads outside its temporary image
        raise NotImplementedError("glCopyTex(Sub)Image with a glPixelTransfer colour scale/bias from a "
                                  "window-system (y-flipped) framebuffer: Mesa 22.3 reads outside its buffer")
    from .readpixels import _RGBA8, _color_format
    if _color_format(src) is not _RGBA8 or fmt.compressed:
        raise NotImplementedError("glCopyTex(Sub)Image with a glPixelTransfer colour scale/bias is modelled from "
                                  "an RGBA8 colour buffer into an uncompressed texture only")
    region = np.zeros((height, width, 4), dtype=np.uint8)
    if x1 > x0 and y1 > y0:
        region[y0 - y:y1 - y, x0 - x:x1 - x] = src.gl_rows(src.color)[y0:y1, x0:x1]
    count = width * height
    rgba = convert.to_storage(_RGBA32F, region.reshape(-1, 4), E.GL_RGBA, E.GL_UNSIGNED_BYTE)
    rgba = scale_bias_rgba(ps, np.asarray(rgba, np.float32).reshape(count, 4))
    stored = convert.upload_bytes(fmt, rgba.astype("<f4").tobytes(), E.GL_RGBA, E.GL_FLOAT, count, None, width)
    return np.asarray(stored).reshape(height, width, fmt.channels), inside


@entry()
def glCopyTexImage1D(ctx, target, level, internalformat, x, y, width, border):
    """Define a 1-D texture image from a row of the framebuffer."""
    _copyteximage(ctx, 1, target, level, internalformat, x, y, width, 1, border)


@entry()
def glCopyTexImage2D(ctx, target, level, internalformat, x, y, width, height, border):
    """Define a 2-D texture image from a rectangle of the framebuffer."""
    _copyteximage(ctx, 2, target, level, internalformat, x, y, width, height, border)


def _no_source(ctx, fmt) -> bool:
    """``_mesa_get_read_renderbuffer_for_format`` is NULL: no read colour buffer / depth buffer."""
    src = ctx.read_surfaces
    if fmt.base_format == E.GL_DEPTH_STENCIL:
        # renderbuffer_exists (framebuffer.c): a DEPTH_STENCIL copy needs both a depth and a stencil
        # attachment (measured: INVALID_OPERATION from an FBO with a depth attachment only)
        return src.depth is None or getattr(src, "stencil", None) is None
    if fmt.is_depth:
        return src.depth is None
    return src.color is None


def _copyteximage(ctx, dims, target, level, internalformat, x, y, width, height, border):
    from .teximage import choose_format, new_image, size_ok, target_object
    from .mipmap import auto_generate

    name = f"glCopyTexImage{dims}D"
    target, level, internalformat = int(target), int(level), int(internalformat)
    x, y, width, height, border = int(x), int(y), int(width), int(height), int(border)
    if target not in T.COPYTEXIMAGE_TARGETS[dims]:
        raise invalid_enum(f"{name}(target=0x{target:04X})")
    if not 0 <= level < T.max_levels(ctx, target):
        raise invalid_value(f"{name}(level={level})")
    from .fbo_objects import check_read_complete

    check_read_complete(ctx, name)  # copytexture_error_check: after the level check
    base = T.object_target(target)
    if border < 0 or border > 1 or (base == E.GL_TEXTURE_RECTANGLE and border != 0):
        raise invalid_value(f"{name}(border={border})")
    if 1 <= internalformat <= 4 or internal.lookup(internalformat) is None:
        from .teximage import check_not_compressed
        check_not_compressed(internalformat, name)
        raise invalid_enum(f"{name}(internalFormat=0x{internalformat:04X})")
    tex = target_object(ctx, target)
    fmt = choose_format(tex, target, level, internalformat)
    if fmt.base_format in (E.GL_STENCIL_INDEX,) or _no_source(ctx, fmt):
        raise invalid_operation(f"{name}(read buffer)")
    if fmt.is_integer:
        raise invalid_operation(f"{name}(integer vs non-integer)")
    if tex.immutable_format:
        raise invalid_operation(f"{name}(immutable texture)")
    if border:
        x, width = x + border, width - 2 * border
        if dims == 2:
            y, height = y + border, height - 2 * border
        border = 0
    if not internal.legal_for_target(base, internalformat):
        raise invalid_operation(f"{name}(bad target for texture)")
    if not T.legal_dimensions(ctx, target, level, width, height, 1, 0):
        raise invalid_value(f"{name}(invalid width={width} or height={height})")
    if not size_ok(fmt, target, width, height, 1):
        raise GLErrorSignal(E.GL_OUT_OF_MEMORY, f"{name}(image too large)")
    # the texels first: what is not modelled raises before the new image replaces the old
    texels = _framebuffer_texels(ctx, fmt, x, y, width, height, fmt.is_depth) if width * height else None
    img = new_image(tex, target, level, width, height, 1, internalformat, fmt)
    if texels is not None:
        texels, inside = texels
        img.data[0][inside] = texels[inside]
    face = T.face_index(target)
    ctx.on_texture_changed(tex, face, level)
    auto_generate(ctx, tex, target, level)


def _copytexsubimage(ctx, dims, target, level, xoffset, yoffset, zoffset, x, y, width, height):
    from .teximage import target_object
    from .mipmap import auto_generate

    name = f"glCopyTexSubImage{dims}D"
    target, level = int(target), int(level)
    xoffset, yoffset, zoffset, x, y, width, height = (int(v) for v in (xoffset, yoffset, zoffset, x, y, width,
                                                                       height))
    if target not in T.TEXSUBIMAGE_TARGETS[dims]:
        raise invalid_enum(f"{name}(target=0x{target:04X})")
    from .fbo_objects import check_read_complete

    check_read_complete(ctx, name)  # copytexsubimage_error_check: first
    if not 0 <= level < T.max_levels(ctx, target):
        raise invalid_value(f"{name}(level={level})")
    tex = target_object(ctx, target)
    face = T.face_index(target)
    img = tex.image(face, level)
    if img is None:
        raise invalid_operation(f"{name}(invalid texture level {level})")
    if width < 0 or height < 0:
        raise invalid_value(f"{name}(width={width}, height={height})")
    # The copied rectangle is one row (1-D), or a 2-D slice at zoffset (3-D / arrays).
    if xoffset < 0 or xoffset + width > img.width:
        raise invalid_value(f"{name}(xoffset {xoffset} + width {width} > {img.width})")
    if dims >= 2 and (yoffset < 0 or yoffset + height > img.height):
        raise invalid_value(f"{name}(yoffset {yoffset} + height {height} > {img.height})")
    if dims == 3 and (zoffset < 0 or zoffset + 1 > img.depth):
        raise invalid_value(f"{name}(zoffset {zoffset} + depth 1 > {img.depth})")
    if img.fmt.is_integer:
        raise invalid_operation(f"{name}(integer vs non-integer)")
    if _no_source(ctx, img.fmt):
        raise invalid_operation(f"{name}(read buffer)")
    if width * height == 0:
        return
    texels, inside = _framebuffer_texels(ctx, img.fmt, x, y, width, height, img.fmt.is_depth)
    # A 1-D array takes successive source rows as layers: its layers are rows here too.
    dst = img.data[zoffset, yoffset:yoffset + height, xoffset:xoffset + width]
    dst[inside] = texels[inside]
    ctx.on_texture_changed(tex, face, level)
    auto_generate(ctx, tex, target, level)


@entry()
def glCopyTexSubImage1D(ctx, target, level, xoffset, x, y, width):
    """Replace part of a 1-D texture image from the framebuffer."""
    _copytexsubimage(ctx, 1, target, level, xoffset, 0, 0, x, y, width, 1)


@entry()
def glCopyTexSubImage2D(ctx, target, level, xoffset, yoffset, x, y, width, height):
    """Replace part of a 2-D texture image from the framebuffer."""
    _copytexsubimage(ctx, 2, target, level, xoffset, yoffset, 0, x, y, width, height)


@entry()
def glCopyTexSubImage3D(ctx, target, level, xoffset, yoffset, zoffset, x, y, width, height):
    """Replace a rectangle of one slice of a 3-D or array texture from the framebuffer."""
    _copytexsubimage(ctx, 3, target, level, xoffset, yoffset, zoffset, x, y, width, height)
