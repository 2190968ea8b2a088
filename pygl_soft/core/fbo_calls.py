"""Framebuffer objects, renderbuffers, glDrawBuffer and glReadBuffer (Mesa 22.3 ``fbobject.c``, ``buffers.c``).

The objects and their completeness live in :mod:`.fbo_objects`; this
module holds the entry points and their validation, in Mesa's order:

* glBindFramebuffer: target, then the name (an unused name creates the
  object: compatibility profile); name 0 is the window.
* glFramebufferTexture1D/2D/3D: target, the texture (non-zero and never bound:
  INVALID_OPERATION), the textarget (unknown: INVALID_ENUM, not fitting the
  call's dimensions or the texture: INVALID_OPERATION), the layer, the
  level, then the attachment point (the window bound: INVALID_OPERATION;
  COLOR_ATTACHMENTi past the 8 llvmpipe has: INVALID_OPERATION; anything
  else unknown: INVALID_ENUM) -- ``framebuffer_texture_with_dims``;
  glFramebufferTextureLayer checks the attachment point right after the
  texture, then the texture's target, the layer and the level
  (``frame_buffer_texture``).
* glFramebufferRenderbuffer: target, renderbuffer target, the renderbuffer
  (never bound: INVALID_OPERATION), then the attachment point as above and,
  for DEPTH_STENCIL_ATTACHMENT, a depth-stencil format.
* glDrawBuffer / glReadBuffer: ``draw_buffer`` / ``read_buffer``: an enum
  that names no buffer at all is INVALID_ENUM, one the framebuffer does not
  have INVALID_OPERATION. The window is single-buffered, without stereo or
  aux buffers (as Mesa's EGL pbuffer: GL_BACK means the front buffer); a
  framebuffer object has COLOR_ATTACHMENT0..7.
"""
from __future__ import annotations

import numpy as np

from . import enums as E
from . import queries
from . import targets as T
from .entry import entry
from .errors import GLErrorSignal, invalid_enum, invalid_operation, invalid_value
from .fbo_objects import (COLOR_POINTS, MAX_COLOR_ATTACHMENTS, MAX_RENDERBUFFER_SIZE, Framebuffer, Renderbuffer,
                          _clear, fbo_state, framebuffer_status, refresh_bindings)
from .textures import as_names, gen_names

__all__ = ["glGenFramebuffers", "glDeleteFramebuffers", "glIsFramebuffer", "glBindFramebuffer",
           "glFramebufferTexture1D", "glFramebufferTexture2D", "glFramebufferTexture3D", "glFramebufferTextureLayer",
           "glGenRenderbuffers", "glDeleteRenderbuffers", "glIsRenderbuffer", "glBindRenderbuffer",
           "glRenderbufferStorage", "glFramebufferRenderbuffer", "glCheckFramebufferStatus",
           "glGetFramebufferAttachmentParameteriv", "glGetRenderbufferParameteriv", "glDrawBuffer", "glDrawBuffers",
           "glReadBuffer"]

_FB_TARGETS = (E.GL_FRAMEBUFFER, E.GL_DRAW_FRAMEBUFFER, E.GL_READ_FRAMEBUFFER)


def _target_fb(ctx, target: int, what: str):
    """``get_framebuffer_target``: (is_valid, the bound object or None for the window)."""
    target = int(target)
    if target not in _FB_TARGETS:
        raise invalid_enum(f"{what}(invalid target 0x{target:04X})")
    st = fbo_state(ctx)
    return st.read if target == E.GL_READ_FRAMEBUFFER else st.draw


def _deletion_args(args, what):
    if len(args) == 2:
        n, names = int(args[0]), as_names(args[1], what)
        if n < 0:
            raise invalid_value(f"{what}(n < 0)")
        return names[:n]
    if len(args) == 1:
        return as_names(args[0], what)
    raise TypeError(f"{what}(n, names) or {what}(names)")


# --------------------------------------------------------------------------
# Framebuffer objects


@entry()
def glGenFramebuffers(ctx, n):
    """Reserve ``n`` framebuffer names (the objects are created at first bind)."""
    st = fbo_state(ctx)
    names, result = gen_names(st.framebuffers, n, "Framebuffers")
    for name in names:
        st.framebuffers.insert(name, Framebuffer(name))
    return result


@entry()
def glDeleteFramebuffers(ctx, *args):
    """Delete framebuffer objects; a bound one is replaced by the window (``_mesa_DeleteFramebuffers``)."""
    names = _deletion_args(args, "glDeleteFramebuffers")
    st = fbo_state(ctx)
    for name in names:
        fb = st.framebuffers.get(name) if name else None
        if fb is None:
            continue
        if st.draw is fb:
            st.draw = None
        if st.read is fb:
            st.read = None
        st.framebuffers.remove(name)
    st.version += 1
    refresh_bindings(ctx)


@entry(default=E.GL_FALSE)
def glIsFramebuffer(ctx, framebuffer):
    """True for a framebuffer name that has been bound (not just generated)."""
    fb = fbo_state(ctx).framebuffers.get(int(framebuffer)) if int(framebuffer) else None
    return E.GL_TRUE if fb is not None and fb.bound else E.GL_FALSE


@entry()
def glBindFramebuffer(ctx, target, framebuffer):
    """Bind ``framebuffer`` (0: the window) for drawing, reading or both."""
    target, name = int(target), int(framebuffer)
    if target not in _FB_TARGETS:
        raise invalid_enum("glBindFramebufferEXT(target)")
    st = fbo_state(ctx)
    fb = None
    if name:
        fb = st.framebuffers.get(name)
        if fb is None:
            fb = Framebuffer(name)
            st.framebuffers.insert(name, fb)
        fb.bound = True
        fb.context = ctx
    if target in (E.GL_FRAMEBUFFER, E.GL_DRAW_FRAMEBUFFER):
        st.draw = fb
    if target in (E.GL_FRAMEBUFFER, E.GL_READ_FRAMEBUFFER):
        st.read = fb
    st.version += 1
    refresh_bindings(ctx)


def _attachment(ctx, fb, attachment: int, what: str):
    """``_mesa_get_and_validate_attachment``: the point(s) ``attachment`` names."""
    if fb is None:
        raise invalid_operation(f"{what}(window-system framebuffer)")
    attachment = int(attachment)
    if attachment == E.GL_DEPTH_STENCIL_ATTACHMENT:
        return (E.GL_DEPTH_ATTACHMENT, E.GL_STENCIL_ATTACHMENT)
    if attachment in (E.GL_DEPTH_ATTACHMENT, E.GL_STENCIL_ATTACHMENT):
        return (attachment,)
    if E.GL_COLOR_ATTACHMENT0 <= attachment <= E.GL_COLOR_ATTACHMENT0 + 15:
        if attachment - E.GL_COLOR_ATTACHMENT0 >= MAX_COLOR_ATTACHMENTS:
            raise invalid_operation(f"{what}(invalid color attachment 0x{attachment:04X})")
        return (attachment,)
    raise invalid_enum(f"{what}(invalid attachment 0x{attachment:04X})")


#: check_textarget: textarget -> the call dimensions it belongs to
_TEXTARGET_DIMS = {E.GL_TEXTURE_1D: 1, E.GL_TEXTURE_1D_ARRAY: 1, E.GL_TEXTURE_2D: 2, E.GL_TEXTURE_2D_ARRAY: 2,
                   E.GL_TEXTURE_2D_MULTISAMPLE: 2, E.GL_TEXTURE_2D_MULTISAMPLE_ARRAY: 2,
                   E.GL_TEXTURE_RECTANGLE: 2, E.GL_TEXTURE_3D: 3,
                   **{E.GL_TEXTURE_CUBE_MAP_POSITIVE_X + i: 2 for i in range(6)}}


def _texture_for(ctx, texture: int, what: str, layered: bool = False):
    if not texture:
        return None
    tex = ctx.textures.get(texture)
    if tex is None or tex.target is None:
        err = E.GL_INVALID_VALUE if layered else E.GL_INVALID_OPERATION
        raise GLErrorSignal(err, f"{what}(non-existent texture {texture})")
    return tex


def _check_level(ctx, tex, textarget: int, level: int, what: str) -> None:
    limit = tex.immutable_levels if tex.immutable_format else T.max_levels(ctx, textarget)
    if level < 0 or level >= limit:
        raise invalid_value(f"{what}(invalid level {level})")


def _check_layer(ctx, target: int, layer: int, what: str) -> None:
    """``check_layer``."""
    if layer < 0:
        raise invalid_value(f"{what}(layer {layer} < 0)")
    if target == E.GL_TEXTURE_3D:
        if layer >= 1 << (T.max_levels(ctx, E.GL_TEXTURE_3D) - 1):
            raise invalid_value(f"{what}(invalid layer {layer})")
    elif target in (E.GL_TEXTURE_1D_ARRAY, E.GL_TEXTURE_2D_ARRAY, E.GL_TEXTURE_CUBE_MAP_ARRAY,
                    E.GL_TEXTURE_2D_MULTISAMPLE_ARRAY):
        if layer >= ctx.limits.max_array_texture_layers:
            raise invalid_value(f"{what}(layer {layer} >= GL_MAX_ARRAY_TEXTURE_LAYERS)")
    elif target == E.GL_TEXTURE_CUBE_MAP and layer >= 6:
        raise invalid_value(f"{what}(layer {layer} >= 6)")


def _framebuffer_texture(ctx, dims, what, target, attachment, textarget, texture, level, layer=0):
    target, attachment, textarget = int(target), int(attachment), int(textarget)
    texture, level, layer = int(texture), int(level), int(layer)
    fb = _target_fb(ctx, target, what)
    tex = _texture_for(ctx, texture, what)
    if tex is not None:
        if textarget not in _TEXTARGET_DIMS and textarget not in (E.GL_TEXTURE_CUBE_MAP,
                                                                  E.GL_TEXTURE_CUBE_MAP_ARRAY):
            raise invalid_enum(f"{what}(unknown textarget 0x{textarget:x})")
        if _TEXTARGET_DIMS.get(textarget) != dims:
            raise invalid_operation(f"{what}(invalid textarget 0x{textarget:04X})")
        if tex.target == E.GL_TEXTURE_CUBE_MAP:
            if not E.GL_TEXTURE_CUBE_MAP_POSITIVE_X <= textarget <= E.GL_TEXTURE_CUBE_MAP_POSITIVE_X + 5:
                raise invalid_operation(f"{what}(mismatched texture target)")
        elif tex.target != textarget:
            raise invalid_operation(f"{what}(mismatched texture target)")
        if dims == 3:
            _check_layer(ctx, tex.target, layer, what)
        _check_level(ctx, tex, textarget, level, what)
    points = _attachment(ctx, fb, attachment, what)
    face = textarget - E.GL_TEXTURE_CUBE_MAP_POSITIVE_X if tex is not None and \
        tex.target == E.GL_TEXTURE_CUBE_MAP else 0
    _set_texture(ctx, fb, points, tex, textarget, level, face, layer)


def _set_texture(ctx, fb, points, tex, textarget, level, face, layer) -> None:
    for point in points:
        att = fb.attachments[point]
        if tex is None:
            _clear(att)
            continue
        att.kind, att.texture, att.renderbuffer = E.GL_TEXTURE, tex, None
        att.level, att.face, att.layer, att.textarget, att.layered = level, face, layer, textarget, False
    fbo_state(ctx).version += 1


@entry()
def glFramebufferTexture1D(ctx, target, attachment, textarget, texture, level):
    """Attach a level of a 1-D texture."""
    _framebuffer_texture(ctx, 1, "glFramebufferTexture1D", target, attachment, textarget, texture, level)


@entry()
def glFramebufferTexture2D(ctx, target, attachment, textarget, texture, level):
    """Attach a level of a 2-D or rectangle texture, or of one cube map face."""
    _framebuffer_texture(ctx, 2, "glFramebufferTexture2D", target, attachment, textarget, texture, level)


@entry()
def glFramebufferTexture3D(ctx, target, attachment, textarget, texture, level, zoffset):
    """Attach one slice of a level of a 3-D texture."""
    _framebuffer_texture(ctx, 3, "glFramebufferTexture3D", target, attachment, textarget, texture, level,
                         zoffset)


#: frame_buffer_texture's legal targets for glFramebufferTextureLayer (check_texture_target)
_LAYER_CALL_TARGETS = {E.GL_TEXTURE_3D, E.GL_TEXTURE_1D_ARRAY, E.GL_TEXTURE_2D_ARRAY, E.GL_TEXTURE_CUBE_MAP_ARRAY,
                       E.GL_TEXTURE_2D_MULTISAMPLE_ARRAY, E.GL_TEXTURE_CUBE_MAP}


@entry()
def glFramebufferTextureLayer(ctx, target, attachment, texture, level, layer):
    """Attach one layer of a level of a 3-D, array or cube map texture (``frame_buffer_texture``)."""
    what = "glFramebufferTextureLayer"
    target, attachment, texture, level, layer = (int(v) for v in (target, attachment, texture, level, layer))
    fb = _target_fb(ctx, target, what)
    tex = _texture_for(ctx, texture, what)
    # frame_buffer_texture: the attachment point is validated before the texture's target,
    # layer and level (unlike framebuffer_texture_with_dims)
    points = _attachment(ctx, fb, attachment, what)
    if tex is not None:
        if tex.target not in _LAYER_CALL_TARGETS:
            raise invalid_operation(f"{what}(invalid texture target 0x{tex.target:04X})")
        _check_layer(ctx, tex.target, layer, what)
        _check_level(ctx, tex, tex.target, level, what)
    face = 0
    textarget = tex.target if tex is not None else 0
    if tex is not None and tex.target == E.GL_TEXTURE_CUBE_MAP:
        face, layer = layer, 0
        textarget = E.GL_TEXTURE_CUBE_MAP_POSITIVE_X + face
    _set_texture(ctx, fb, points, tex, textarget, level, face, layer)


# --------------------------------------------------------------------------
# Renderbuffers


@entry()
def glGenRenderbuffers(ctx, n):
    """Reserve ``n`` renderbuffer names (the objects are created at first bind)."""
    st = fbo_state(ctx)
    names, result = gen_names(st.renderbuffers, n, "Renderbuffers")
    for name in names:
        st.renderbuffers.insert(name, Renderbuffer(name))
    return result


@entry()
def glDeleteRenderbuffers(ctx, *args):
    """Delete renderbuffers: unbound, and detached from the bound framebuffers (``_mesa_DeleteRenderbuffers``)."""
    names = _deletion_args(args, "glDeleteRenderbuffers")
    st = fbo_state(ctx)
    for name in names:
        rb = st.renderbuffers.get(name) if name else None
        if rb is None:
            continue
        if st.renderbuffer is rb:
            st.renderbuffer = None
        for fb in {id(f): f for f in (st.draw, st.read) if f is not None}.values():
            for att in fb.attachments.values():
                if att.kind == E.GL_RENDERBUFFER and att.renderbuffer is rb:
                    _clear(att)
        st.renderbuffers.remove(name)
    st.version += 1


@entry(default=E.GL_FALSE)
def glIsRenderbuffer(ctx, renderbuffer):
    """True for a renderbuffer name that has been bound (not just generated)."""
    rb = fbo_state(ctx).renderbuffers.get(int(renderbuffer)) if int(renderbuffer) else None
    return E.GL_TRUE if rb is not None and rb.bound else E.GL_FALSE


@entry()
def glBindRenderbuffer(ctx, target, renderbuffer):
    """Bind ``renderbuffer`` to GL_RENDERBUFFER (an unused name creates it)."""
    target, name = int(target), int(renderbuffer)
    if target != E.GL_RENDERBUFFER:
        raise invalid_enum("glBindRenderbufferEXT(target)")
    st = fbo_state(ctx)
    rb = None
    if name:
        rb = st.renderbuffers.get(name)
        if rb is None:
            rb = Renderbuffer(name)
            st.renderbuffers.insert(name, rb)
        rb.bound = True
    st.renderbuffer = rb


#: unsized / legacy internal formats _mesa_base_fbo_format refuses (measured: INVALID_ENUM)
_NOT_RENDERBUFFER = {1, 2, 3, 4, E.GL_SRGB, E.GL_SRGB_ALPHA, E.GL_SLUMINANCE, E.GL_SLUMINANCE_ALPHA,
                     E.GL_SLUMINANCE8, E.GL_SLUMINANCE8_ALPHA8, 0x8FBD, 0x8FBE}


def _renderbuffer_format(internalformat: int):
    """``_mesa_base_fbo_format``: the format of a renderbuffer of ``internalformat``, or None."""
    from ..formats import internal

    if internalformat in _NOT_RENDERBUFFER:
        return None
    return internal.lookup(internalformat)


@entry()
def glRenderbufferStorage(ctx, target, internalformat, width, height):
    """Allocate the bound renderbuffer's storage (zero-filled; its old content is gone)."""
    target, internalformat, width, height = (int(v) for v in (target, internalformat, width, height))
    if target != E.GL_RENDERBUFFER:
        raise invalid_enum("glRenderbufferStorage(target)")
    st = fbo_state(ctx)
    rb = st.renderbuffer
    if rb is None:
        raise invalid_operation("glRenderbufferStorage(no renderbuffer bound)")
    fmt = _renderbuffer_format(internalformat)
    if fmt is None:
        raise invalid_enum(f"glRenderbufferStorage(internalFormat=0x{internalformat:04X})")
    if width < 0 or width > MAX_RENDERBUFFER_SIZE:
        raise invalid_value(f"glRenderbufferStorage(invalid width {width})")
    if height < 0 or height > MAX_RENDERBUFFER_SIZE:
        raise invalid_value(f"glRenderbufferStorage(invalid height {height})")
    rb.internal_format, rb.fmt, rb.width, rb.height = internalformat, fmt, width, height
    rb.data = np.zeros((1, height, width, fmt.channels), dtype=fmt.dtype)
    st.version += 1


@entry()
def glFramebufferRenderbuffer(ctx, target, attachment, renderbuffertarget, renderbuffer):
    """Attach a renderbuffer (0: detach) to an attachment point of the bound framebuffer."""
    what = "glFramebufferRenderbuffer"
    target, attachment, rbtarget, name = (int(v) for v in (target, attachment, renderbuffertarget, renderbuffer))
    fb = _target_fb(ctx, target, what)
    if rbtarget != E.GL_RENDERBUFFER:
        raise invalid_enum(f"{what}(renderbuffertarget is not GL_RENDERBUFFER)")
    st = fbo_state(ctx)
    rb = None
    if name:
        rb = st.renderbuffers.get(name)
        if rb is None or not rb.bound:
            raise invalid_operation(f"{what}(non-existent renderbuffer {name})")
    points = _attachment(ctx, fb, attachment, what)
    if attachment == E.GL_DEPTH_STENCIL_ATTACHMENT and rb is not None and rb.fmt is not None \
            and rb.fmt.base_format != E.GL_DEPTH_STENCIL:
        raise invalid_operation(f"{what}(renderbuffer is not DEPTH_STENCIL format)")
    for point in points:
        att = fb.attachments[point]
        _clear(att)
        if rb is not None:
            att.kind, att.renderbuffer = E.GL_RENDERBUFFER, rb
    st.version += 1


@entry(default=0)
def glCheckFramebufferStatus(ctx, target):
    """GL_FRAMEBUFFER_COMPLETE or why the bound framebuffer is not (0 for a bad target)."""
    fb = _target_fb(ctx, target, "glCheckFramebufferStatus")
    return framebuffer_status(fb)


# --------------------------------------------------------------------------
# Queries

_SIZE_PNAMES = {E.GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE: "R", E.GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE: "G",
                E.GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE: "B", E.GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE: "A",
                E.GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE: "D", E.GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE: "S"}
_RB_SIZE_PNAMES = {E.GL_RENDERBUFFER_RED_SIZE: "R", E.GL_RENDERBUFFER_GREEN_SIZE: "G",
                   E.GL_RENDERBUFFER_BLUE_SIZE: "B", E.GL_RENDERBUFFER_ALPHA_SIZE: "A",
                   E.GL_RENDERBUFFER_DEPTH_SIZE: "D", E.GL_RENDERBUFFER_STENCIL_SIZE: "S"}


#: the packed formats' channel sizes (``_mesa_get_format_bits``)
_PACKED_BITS = {"R11G11B10_FLOAT": {"R": 11, "G": 11, "B": 10}, "R9G9B9E5_FLOAT": {"R": 9, "G": 9, "B": 9}}
#: pipe formats llvmpipe cannot render to: a renderbuffer of one gets MESA_FORMAT_NONE (measured: RGB9_E5's
#: sizes and component type read 0)
_NO_RENDERBUFFER_FORMAT = {"R9G9B9E5_FLOAT"}


def _bits(fmt, channel: str) -> int:
    """``_mesa_get_format_bits``: luminance and intensity count as neither red nor alpha."""
    if fmt is None:
        return 0
    if fmt.pipe in _PACKED_BITS:
        return _PACKED_BITS[fmt.pipe].get(channel, 0)
    names = fmt.channel_names
    if channel in names:
        return int(fmt.bits[names.index(channel)])
    return 0


def _component_type(fmt, point: int) -> int:
    """GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE: ``_mesa_get_format_datatype``, except that
    stencil-only storage and the stencil of Z32F_S8 answer GL_INDEX (measured)."""
    if fmt.pipe == "S8_UINT":
        return E.GL_INDEX
    if fmt.pipe == "Z32_FLOAT_S8X24_UINT":
        return E.GL_INDEX if point == E.GL_STENCIL_ATTACHMENT else E.GL_FLOAT
    if fmt.kind == "depth_stencil" and fmt.dtype == np.float64:
        return E.GL_FLOAT
    return {"unorm": E.GL_UNSIGNED_NORMALIZED, "srgb": E.GL_UNSIGNED_NORMALIZED, "depth": E.GL_UNSIGNED_NORMALIZED,
            "depth_stencil": E.GL_UNSIGNED_NORMALIZED, "snorm": E.GL_SIGNED_NORMALIZED, "float": E.GL_FLOAT,
            "half": E.GL_FLOAT, "depth_float": E.GL_FLOAT, "packed_float": E.GL_FLOAT, "shared_exp": E.GL_FLOAT,
            "uint": E.GL_UNSIGNED_INT, "int": E.GL_INT}.get(fmt.kind, E.GL_UNSIGNED_NORMALIZED)


def _query_format(att):
    """The format the attachment queries describe (None: MESA_FORMAT_NONE)."""
    img = att.image()
    if img is None:
        return None
    if att.kind == E.GL_RENDERBUFFER and img.fmt is not None and img.fmt.pipe in _NO_RENDERBUFFER_FORMAT:
        return None
    return img.fmt


@entry(default=np.int32(0))
def glGetFramebufferAttachmentParameteriv(ctx, target, attachment, pname):
    """An attachment's parameter (``get_framebuffer_attachment_parameter``), as an int32."""
    what = "glGetFramebufferAttachmentParameteriv"
    attachment, pname = int(attachment), int(pname)
    fb = _target_fb(ctx, target, what)
    if fb is None:
        return np.int32(_window_attachment_parameter(attachment, pname, what))
    points = _attachment_point(attachment, what)
    att = fb.attachments[points[0]]
    if attachment == E.GL_DEPTH_STENCIL_ATTACHMENT:
        if pname == E.GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE:
            raise invalid_operation(f"{what}(GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE is invalid for depth+stencil)")
        if not att.same_image(fb.attachments[E.GL_STENCIL_ATTACHMENT]) or \
                att.renderbuffer is not fb.attachments[E.GL_STENCIL_ATTACHMENT].renderbuffer:
            raise invalid_operation(f"{what}(DEPTH/STENCIL attachments differ)")
    none = att.kind == E.GL_NONE
    if pname == E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE:
        return np.int32(att.kind)
    if pname == E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME:
        obj = att.texture if att.kind == E.GL_TEXTURE else att.renderbuffer
        return np.int32(0 if obj is None else obj.name)
    texture_only = {E.GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL, E.GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE,
                    E.GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER, E.GL_FRAMEBUFFER_ATTACHMENT_LAYERED}
    all_pnames = texture_only | set(_SIZE_PNAMES) | {E.GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING,
                                                     E.GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE}
    if pname not in all_pnames:
        raise invalid_enum(f"{what}(invalid pname 0x{pname:04X})")
    if none:
        raise invalid_operation(f"{what}(invalid pname 0x{pname:04X})")
    if pname in texture_only:
        if att.kind != E.GL_TEXTURE:
            raise invalid_enum(f"{what}(invalid pname 0x{pname:04X})")
        if pname == E.GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL:
            return np.int32(att.level)
        if pname == E.GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE:
            return np.int32(att.textarget if att.texture.target == E.GL_TEXTURE_CUBE_MAP else 0)
        if pname == E.GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER:
            return np.int32(att.layer if att.texture.target in (E.GL_TEXTURE_3D, E.GL_TEXTURE_2D_ARRAY) else 0)
        return np.int32(int(att.layered))
    fmt = _query_format(att)
    if pname == E.GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING:
        return np.int32(E.GL_SRGB if fmt is not None and fmt.is_srgb else E.GL_LINEAR)
    if pname == E.GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE:
        return np.int32(_component_type(fmt, points[0]) if fmt is not None else E.GL_NONE)
    return np.int32(_bits(fmt, _SIZE_PNAMES[pname]))


def _attachment_point(attachment: int, what: str):
    if attachment == E.GL_DEPTH_STENCIL_ATTACHMENT:
        return (E.GL_DEPTH_ATTACHMENT, E.GL_STENCIL_ATTACHMENT)
    if attachment in (E.GL_DEPTH_ATTACHMENT, E.GL_STENCIL_ATTACHMENT):
        return (attachment,)
    if E.GL_COLOR_ATTACHMENT0 <= attachment <= E.GL_COLOR_ATTACHMENT0 + 15:
        if attachment - E.GL_COLOR_ATTACHMENT0 >= MAX_COLOR_ATTACHMENTS:
            raise invalid_operation(f"{what}(invalid color attachment 0x{attachment:04X})")
        return (attachment,)
    raise invalid_enum(f"{what}(invalid attachment 0x{attachment:04X})")


#: get_fb0_attachment on a single-buffered window without stereo
_WINDOW_POINTS = {E.GL_FRONT_LEFT: "color", E.GL_FRONT: "color", E.GL_LEFT: "color", E.GL_BACK: "color",
                  E.GL_BACK_LEFT: "color", E.GL_DEPTH: "depth", E.GL_STENCIL: "stencil"}
#: measured on an EGL pbuffer: depth and stencil are one Z24S8 buffer, both report 24 and 8
_WINDOW_BITS = {"color": {"R": 8, "G": 8, "B": 8, "A": 8}, "depth": {"D": 24, "S": 8}, "stencil": {"D": 24, "S": 8}}


def _window_attachment_parameter(attachment: int, pname: int, what: str) -> int:
    """The window's attachments (``get_fb0_attachment``), as Mesa answers for its EGL pbuffer
    (tests/test_pipeline_fbo.py compares the sizes and types on one)."""
    if pname == E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME:
        raise invalid_enum(f"{what}(GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME of the window)")
    kind = _WINDOW_POINTS.get(attachment)
    if kind is None:
        raise invalid_enum(f"{what}(invalid attachment 0x{attachment:04X})")
    if pname == E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE:
        return E.GL_FRAMEBUFFER_DEFAULT
    if pname in _SIZE_PNAMES:
        return _WINDOW_BITS[kind].get(_SIZE_PNAMES[pname], 0)
    if pname == E.GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING:
        return E.GL_LINEAR
    if pname == E.GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE:
        return E.GL_UNSIGNED_NORMALIZED
    raise invalid_enum(f"{what}(invalid pname 0x{pname:04X})")


@entry(default=np.int32(0))
def glGetRenderbufferParameteriv(ctx, target, pname):
    """A parameter of the bound renderbuffer (``get_render_buffer_parameteriv``), as an int32."""
    target, pname = int(target), int(pname)
    what = "glGetRenderbufferParameteriv"
    if target != E.GL_RENDERBUFFER:
        raise invalid_enum(f"{what}(target)")
    rb = fbo_state(ctx).renderbuffer
    if rb is None:
        raise invalid_operation(f"{what}(no renderbuffer bound)")
    if pname == E.GL_RENDERBUFFER_WIDTH:
        return np.int32(rb.width)
    if pname == E.GL_RENDERBUFFER_HEIGHT:
        return np.int32(rb.height)
    if pname == E.GL_RENDERBUFFER_INTERNAL_FORMAT:
        return np.int32(rb.internal_format)
    if pname in _RB_SIZE_PNAMES:
        fmt = None if rb.fmt is not None and rb.fmt.pipe in _NO_RENDERBUFFER_FORMAT else rb.fmt
        return np.int32(_bits(fmt, _RB_SIZE_PNAMES[pname]))
    if pname == E.GL_RENDERBUFFER_SAMPLES:
        return np.int32(0)
    raise invalid_enum(f"{what}(invalid pname=0x{pname:04X})")


# --------------------------------------------------------------------------
# glDrawBuffer / glReadBuffer (buffers.c)

_WINDOW_BUFFERS = {E.GL_FRONT, E.GL_BACK, E.GL_LEFT, E.GL_FRONT_LEFT, E.GL_BACK_LEFT, E.GL_FRONT_AND_BACK}
#: names of buffers that exist in GL but not in this window or object: INVALID_OPERATION
_KNOWN_BUFFERS = _WINDOW_BUFFERS | {E.GL_RIGHT, E.GL_FRONT_RIGHT, E.GL_BACK_RIGHT, E.GL_AUX0, E.GL_AUX0 + 1,
                                    E.GL_AUX0 + 2, E.GL_AUX0 + 3} | set(range(E.GL_COLOR_ATTACHMENT0,
                                                                              E.GL_COLOR_ATTACHMENT0 + 32))


def _buffer_check(fb, buffer: int, what: str) -> None:
    """``draw_buffer`` / ``read_buffer``'s errors for one buffer name."""
    if buffer == E.GL_NONE:
        return
    if buffer not in _KNOWN_BUFFERS:
        raise invalid_enum(f"{what}(invalid buffer 0x{buffer:04X})")
    ok = buffer in _WINDOW_BUFFERS if fb is None else buffer in COLOR_POINTS
    if not ok:
        raise invalid_operation(f"{what}(invalid buffer 0x{buffer:04X})")


@entry()
def glDrawBuffer(ctx, buf):
    """Choose the colour buffer draws write (the bound draw framebuffer's state)."""
    buf = int(buf)
    st = fbo_state(ctx)
    _buffer_check(st.draw, buf, "glDrawBuffer")
    if st.draw is None:
        st.window_draw_buffer = buf
    else:
        st.draw.draw_buffer = buf
    st.version += 1
    refresh_bindings(ctx)


#: glDrawBuffers' names that may mean several buffers (buffers.c draw_buffers: INVALID_ENUM; GL_BACK is
#: allowed on the window alone, with n = 1)
_MULTIPLE = {E.GL_FRONT, E.GL_LEFT, E.GL_RIGHT, E.GL_FRONT_AND_BACK, E.GL_BACK}
#: draw_buffer_enum_to_bitmask's names (others: BAD_MASK, INVALID_ENUM); AUXi and COLOR_ATTACHMENT8-31 are
#: known but never supported (INVALID_OPERATION)
_DRAW_NAMES = _KNOWN_BUFFERS


@entry()
def glDrawBuffers(ctx, *args):
    """Choose the colour buffers draws write: ``glDrawBuffers(n, bufs)`` or ``glDrawBuffers(bufs)``.

    Mesa's ``draw_buffers`` (buffers.c), output by output: n < 0 or n > MAX_DRAW_BUFFERS
    INVALID_VALUE; FRONT, LEFT, RIGHT, FRONT_AND_BACK (and BACK but on the window with n = 1)
    INVALID_ENUM; an unknown name INVALID_ENUM; COLOR_ATTACHMENTm, m >= 8, INVALID_OPERATION; a
    buffer the framebuffer lacks INVALID_OPERATION; a buffer named twice INVALID_OPERATION.
    """
    if len(args) == 2:
        n = int(args[0])
        bufs = [int(b) for b in np.asarray(args[1], dtype=np.int64).reshape(-1)[:max(n, 0)]]
    elif len(args) == 1:
        bufs = [int(b) for b in np.asarray(args[0], dtype=np.int64).reshape(-1)]
        n = len(bufs)
    else:
        raise TypeError("glDrawBuffers(n, bufs) or glDrawBuffers(bufs)")
    if n < 0:
        raise invalid_value("glDrawBuffers(n < 0)")
    if n > MAX_COLOR_ATTACHMENTS:
        raise invalid_value("glDrawBuffers(n > maximum number of draw buffers)")
    if len(bufs) < n:
        raise ValueError(f"glDrawBuffers: {n} buffers asked for, {len(bufs)} given")
    st = fbo_state(ctx)
    fb = st.draw
    used = set()
    for buf in bufs:
        if buf == E.GL_BACK and fb is None:
            if n != 1:
                raise invalid_operation("glDrawBuffers(with GL_BACK n must be 1)")
        elif buf in _MULTIPLE:
            raise invalid_enum(f"glDrawBuffers(invalid buffer 0x{buf:04X})")
        if buf != E.GL_NONE and buf not in _DRAW_NAMES:
            raise invalid_enum(f"glDrawBuffers(invalid buffer 0x{buf:04X})")
        if buf == E.GL_NONE:
            continue
        if fb is not None and buf >= E.GL_COLOR_ATTACHMENT0 + MAX_COLOR_ATTACHMENTS:
            raise invalid_operation("glDrawBuffers(buffer >= maximum number of draw buffers)")
        # the window (a single-buffered pbuffer) has the front-left buffer; BACK / BACK_LEFT name it too
        supported = buf in COLOR_POINTS if fb is not None else buf in (E.GL_BACK, E.GL_FRONT_LEFT, E.GL_BACK_LEFT)
        if not supported:
            raise invalid_operation(f"glDrawBuffers(unsupported buffer 0x{buf:04X})")
        if buf in used:
            raise invalid_operation(f"glDrawBuffers(duplicated buffer 0x{buf:04X})")
        used.add(buf)
    if fb is None:
        if n > 1 and sum(b != E.GL_NONE for b in bufs) > 1:
            raise NotImplementedError("glDrawBuffers with several of the window's buffers is not modelled")
        st.window_draw_buffer = next((b for b in bufs if b != E.GL_NONE), E.GL_NONE)
    else:
        fb.draw_buffers = tuple(bufs)
    st.version += 1
    refresh_bindings(ctx)


@entry()
def glReadBuffer(ctx, mode):
    """Choose the colour buffer glReadPixels and glCopyTex* read."""
    mode = int(mode)
    st = fbo_state(ctx)
    _buffer_check(st.read, mode, "glReadBuffer")
    if st.read is None:
        st.window_read_buffer = mode
    else:
        st.read.read_buffer = mode
    st.version += 1
    refresh_bindings(ctx)


def _draw_buffer(ctx) -> int:
    st = fbo_state(ctx)
    return st.window_draw_buffer if st.draw is None else st.draw.draw_buffer


def _draw_buffer_i(ctx, i: int) -> int:
    """GL_DRAW_BUFFERi: ColorDrawBuffer[i] (GL_NONE past the buffers glDrawBuffers named)."""
    fb = fbo_state(ctx).draw
    if fb is None:
        return E.GL_NONE
    return fb.draw_buffers[i] if i < len(fb.draw_buffers) else E.GL_NONE


def _read_buffer(ctx) -> int:
    st = fbo_state(ctx)
    return st.window_read_buffer if st.read is None else st.read.read_buffer


_VISUAL_PNAMES = {E.GL_RED_BITS: "R", E.GL_GREEN_BITS: "G", E.GL_BLUE_BITS: "B", E.GL_ALPHA_BITS: "A",
                  E.GL_DEPTH_BITS: "D", E.GL_STENCIL_BITS: "S"}
#: the window's visual: RGBA8, 24-bit depth, 8-bit stencil
_WINDOW_VISUAL = {"R": 8, "G": 8, "B": 8, "A": 8, "D": 24, "S": 8}


def _visual_bits(ctx, channel: str) -> int:
    """``_mesa_update_framebuffer_visual``: colour sizes of the first colour attachment in
    attachment order (not the draw buffer's), depth and stencil sizes of those attachments."""
    fb = fbo_state(ctx).draw
    if fb is None:
        return _WINDOW_VISUAL[channel]
    if channel in "DS":
        att = fb.attachments[E.GL_DEPTH_ATTACHMENT if channel == "D" else E.GL_STENCIL_ATTACHMENT]
        return _bits(_query_format(att), channel)
    for point in COLOR_POINTS:
        fmt = _query_format(fb.attachments[point])
        if fmt is not None:
            return _bits(fmt, channel)
    return 0


def _register() -> None:
    name = lambda fb: 0 if fb is None else fb.name  # noqa: E731
    queries.register(E.GL_FRAMEBUFFER_BINDING, lambda ctx: [name(fbo_state(ctx).draw)])
    queries.register(E.GL_READ_FRAMEBUFFER_BINDING, lambda ctx: [name(fbo_state(ctx).read)])
    queries.register(E.GL_RENDERBUFFER_BINDING, lambda ctx: [name(fbo_state(ctx).renderbuffer)])
    queries.register(E.GL_DRAW_BUFFER, lambda ctx: [_draw_buffer(ctx)])
    queries.register(E.GL_DRAW_BUFFER0, lambda ctx: [_draw_buffer(ctx)])
    for i in range(1, MAX_COLOR_ATTACHMENTS):
        queries.register(E.GL_DRAW_BUFFER0 + i, lambda ctx, i=i: [_draw_buffer_i(ctx, i)])
    queries.register(E.GL_READ_BUFFER, lambda ctx: [_read_buffer(ctx)])
    queries.register(E.GL_MAX_COLOR_ATTACHMENTS, lambda ctx: [MAX_COLOR_ATTACHMENTS])
    queries.register(E.GL_MAX_DRAW_BUFFERS, lambda ctx: [MAX_COLOR_ATTACHMENTS])
    queries.register(E.GL_MAX_RENDERBUFFER_SIZE, lambda ctx: [MAX_RENDERBUFFER_SIZE])
    for pname, channel in _VISUAL_PNAMES.items():
        queries.register(pname, lambda ctx, channel=channel: [_visual_bits(ctx, channel)])
    # single-sampled, single-buffered, no stereo (the window as Mesa's EGL pbuffer, and objects)
    for pname in (E.GL_DOUBLEBUFFER, E.GL_STEREO, E.GL_SAMPLES, E.GL_SAMPLE_BUFFERS):
        queries.register(pname, lambda ctx: [0])


_register()
