"""Framebuffer and renderbuffer objects: data, completeness, and the buffers a draw uses.

The data mirrors Mesa's ``struct gl_framebuffer`` / ``gl_renderbuffer`` /
``gl_renderbuffer_attachment`` (``src/mesa/main/mtypes.h``); completeness
follows ``_mesa_test_framebuffer_completeness`` and the state tracker's
``do_validate_framebuffer`` (``src/mesa/main/fbobject.c``, Mesa 22.3) for a
compatibility 4.5 context on llvmpipe (ARB_framebuffer_object,
ARB_framebuffer_no_attachments and ARB_ES2_compatibility present, so the
draw-buffer / read-buffer completeness rules do not apply).

Rendering: the pipeline keeps drawing into RGBA8 colour, Z24 depth and S8
stencil working arrays (:class:`FramebufferSurfaces`). The attached images
stay the source of truth: the working arrays are (re)built from them when
anything changed (any texture image, any attachment; one global version
counter), and :meth:`FramebufferSurfaces.written` stores them back into the
attached images after each draw or clear, converted to the image's format.
Only formats whose store is exact are modelled: 8-bit unorm colour formats
(working arrays RGBA8), float colour formats (16- and 32-bit RGBA / RGB / RG
/ R and R11F_G11F_B10F: working arrays float32 RGBA holding the stored
values), RGB565 / RGBA4 / RGB5_A1 (RGBA8 working arrays holding the stored
bits expanded) and RGB10_A2 / RGBA16 (float32, ``v / (2^b - 1)``) -- see
:class:`..pipeline.depthstore.ColorCodec` --, every depth format (Z16, Z24,
Z32 unorm, Z32F, with or without stencil: a uint32 working array in every
format, :data:`..pipeline.depthstore.DEPTH_KINDS`) and 8-bit stencil; a
draw, clear or read that would touch any other format raises
NotImplementedError. glDrawBuffers' several buffers are written one after
the other (:func:`..pipeline.depthstore.write_all_buffers`), each in its own
format.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

from . import enums as E
from .names import NameTable
from .surfaces import Surfaces
from ..pipeline.depthstore import (DEPTH_KINDS, ColorCodec, from_working, r11g11b10_pack, r11g11b10_unpack,
                                   to_working)

__all__ = ["Renderbuffer", "Attachment", "Framebuffer", "FBOState", "fbo_state", "COLOR_POINTS",
           "MAX_COLOR_ATTACHMENTS", "MAX_RENDERBUFFER_SIZE", "framebuffer_status", "check_draw_complete",
           "check_read_complete", "refresh_bindings", "FramebufferSurfaces"]

#: GL_MAX_COLOR_ATTACHMENTS and GL_MAX_DRAW_BUFFERS on llvmpipe (measured: 8 and 8).
MAX_COLOR_ATTACHMENTS = 8
#: GL_MAX_RENDERBUFFER_SIZE on llvmpipe (measured: 16384).
MAX_RENDERBUFFER_SIZE = 16384
COLOR_POINTS = tuple(E.GL_COLOR_ATTACHMENT0 + i for i in range(MAX_COLOR_ATTACHMENTS))
#: The attachment points Mesa keeps (depth-stencil is depth and stencil at once).
POINTS = COLOR_POINTS + (E.GL_DEPTH_ATTACHMENT, E.GL_STENCIL_ATTACHMENT)


@dataclass(eq=False)
class Renderbuffer:
    """A renderbuffer object (``struct gl_renderbuffer``).

    ``data``: the stored pixels, ``(1, height, width, channels)`` in ``fmt``'s
    storage convention (as a texture image's ``data``), zero-filled by
    glRenderbufferStorage. ``bound``: False between glGenRenderbuffers and
    the first glBindRenderbuffer (Mesa's DummyRenderbuffer).
    """

    name: int
    internal_format: int = E.GL_RGBA
    width: int = 0
    height: int = 0
    fmt: object = None
    data: object = None
    bound: bool = False


@dataclass(eq=False)
class Attachment:
    """One attachment point (``struct gl_renderbuffer_attachment``)."""

    kind: int = E.GL_NONE  # GL_NONE, GL_TEXTURE or GL_RENDERBUFFER
    texture: object = None
    renderbuffer: object = None
    level: int = 0
    face: int = 0
    #: the textarget given (a cube face for cube maps), for the queries
    textarget: int = 0
    #: Zoffset: the 3-D slice or array layer
    layer: int = 0
    layered: bool = False

    def same_image(self, other: "Attachment") -> bool:
        """Whether both name the same image (Mesa shares depth and stencil then)."""
        return (self.kind == other.kind and self.texture is other.texture
                and self.renderbuffer is other.renderbuffer and self.level == other.level
                and self.face == other.face and self.layer == other.layer)

    def image(self):
        """The attached image: a TextureImage, a Renderbuffer, or None."""
        if self.kind == E.GL_RENDERBUFFER:
            return self.renderbuffer
        if self.kind == E.GL_TEXTURE and self.texture is not None:
            return self.texture.image(self.face, self.level)
        return None


class Framebuffer:
    """A framebuffer object (``struct gl_framebuffer``, user-created)."""

    def __init__(self, name: int):
        self.name = name
        self.bound = False
        self.attachments = {p: Attachment() for p in POINTS}
        #: glDrawBuffers / glReadBuffer state of the object (ColorDrawBuffer[i]; initially COLOR_ATTACHMENT0)
        self.draw_buffers = (E.GL_COLOR_ATTACHMENT0,)
        self.read_buffer = E.GL_COLOR_ATTACHMENT0
        self.draw_view = FramebufferSurfaces(self, "draw")
        self.read_view = FramebufferSurfaces(self, "read")
        #: working arrays: {point: array} and the version they were built at
        self.cache: dict = {}
        self.cache_version = -1
        self.cache_size = (0, 0)
        self.context = None

    @property
    def draw_buffer(self) -> int:
        """ColorDrawBuffer[0] (GL_DRAW_BUFFER): the buffer a draw's colour goes to first (GL_NONE: none)."""
        return self.draw_buffers[0] if self.draw_buffers else E.GL_NONE

    @draw_buffer.setter
    def draw_buffer(self, buf: int) -> None:
        # glDrawBuffer: _mesa_drawbuffers with one buffer, the others GL_NONE
        self.draw_buffers = (buf,)


class FBOState:
    """The context's framebuffer-object state (created on first use: :func:`fbo_state`)."""

    def __init__(self):
        self.framebuffers = NameTable()
        self.renderbuffers = NameTable()
        self.draw: Framebuffer | None = None  # None: the window
        self.read: Framebuffer | None = None
        self.renderbuffer: Renderbuffer | None = None
        #: the window's glDrawBuffer / glReadBuffer, as Mesa 22.3 starts a single-buffered
        #: EGL pbuffer (measured: GL_BACK and GL_FRONT; front and back are one buffer)
        self.window_draw_buffer = E.GL_BACK
        self.window_read_buffer = E.GL_FRONT
        #: bumped by every change of a texture image or an attachment
        self.version = 0
        self.window_scratch = None


def fbo_state(ctx) -> FBOState:
    """Return ``ctx``'s framebuffer-object state, creating it on first use."""
    st = getattr(ctx, "fbo", None)
    if st is None:
        st = ctx.fbo = FBOState()
    return st


# --------------------------------------------------------------------------
# Completeness (fbobject.c: test_attachment_completeness, _mesa_test_framebuffer_completeness,
# do_validate_framebuffer)

_COLOR_BASES = {E.GL_RGB, E.GL_RGBA, E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA, E.GL_INTENSITY, E.GL_ALPHA, E.GL_RED,
                E.GL_RG}
_LAYER_TARGETS = {E.GL_TEXTURE_3D: "depth", E.GL_TEXTURE_2D_ARRAY: "depth", E.GL_TEXTURE_CUBE_MAP_ARRAY: "depth",
                  E.GL_TEXTURE_1D_ARRAY: "height"}


def _attachment_complete(att: Attachment, role: str) -> bool:
    """``test_attachment_completeness``; ``role`` is 'color', 'depth' or 'stencil'."""
    if att.kind == E.GL_NONE:
        return True
    if att.kind == E.GL_TEXTURE:
        tex = att.texture
        img = att.image()
        if img is None:
            return False
        if att.level > tex.base_level and not _mipmap_complete(tex):
            return False
        if img.width < 1 or img.height < 1:
            return False
        extent = _LAYER_TARGETS.get(tex.target)
        if extent is not None and att.layer >= getattr(img, extent):
            return False
        base = img.fmt.base_format
        if role == "color":
            return base in _COLOR_BASES  # compressed formats are not modelled (lookup gives None)
        if role == "depth":
            return base in (E.GL_DEPTH_COMPONENT, E.GL_DEPTH_STENCIL)
        return base in (E.GL_DEPTH_STENCIL, E.GL_STENCIL_INDEX)  # ARB_texture_stencil8
    rb = att.renderbuffer
    if not rb.internal_format or rb.fmt is None or rb.width < 1 or rb.height < 1:
        return False
    base = rb.fmt.base_format
    if role == "color":
        return base in _COLOR_BASES
    if role == "depth":
        return base in (E.GL_DEPTH_COMPONENT, E.GL_DEPTH_STENCIL)
    return base in (E.GL_STENCIL_INDEX, E.GL_DEPTH_STENCIL)


def _mipmap_complete(tex) -> bool:
    """``_MipmapComplete``: the whole chain from the base level exists (any filter)."""
    from .completeness import check
    from .texobj import SamplerState

    return check(tex, SamplerState(min_filter=E.GL_NEAREST_MIPMAP_NEAREST, mag_filter=E.GL_NEAREST)).complete


#: pipe formats llvmpipe cannot render to (do_validate_attachment: is_format_supported with
#: PIPE_BIND_RENDER_TARGET): measured GL_FRAMEBUFFER_UNSUPPORTED for RGB9_E5 (renderbuffer and texture)
#: and for SLUMINANCE*, SR8, SRG8 textures at a colour point
_UNRENDERABLE = {"R9G9B9E5_FLOAT", "L8_SRGB", "L8A8_SRGB", "R8_SRGB", "R8G8_SRGB"}


def framebuffer_status(fb: Framebuffer | None) -> int:
    """glCheckFramebufferStatus's answer for ``fb`` (None: the window, always complete)."""
    if fb is None:
        return E.GL_FRAMEBUFFER_COMPLETE
    atts = fb.attachments
    depth, stencil = atts[E.GL_DEPTH_ATTACHMENT], atts[E.GL_STENCIL_ATTACHMENT]
    if not _attachment_complete(depth, "depth") or not _attachment_complete(stencil, "stencil"):
        return E.GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT
    images = 0
    for point in (E.GL_DEPTH_ATTACHMENT, E.GL_STENCIL_ATTACHMENT) + COLOR_POINTS:
        att = atts[point]
        if point in COLOR_POINTS and not _attachment_complete(att, "color"):
            return E.GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT
        if att.kind == E.GL_NONE:
            continue
        images += 1
        img = att.image()
        if att.kind == E.GL_TEXTURE:
            # is_format_color_renderable || is_legal_depth_format || STENCIL_INDEX
            if img.fmt.base_format not in _COLOR_BASES | {E.GL_DEPTH_COMPONENT, E.GL_DEPTH_STENCIL,
                                                          E.GL_STENCIL_INDEX}:
                return E.GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT
    # layered attachments (glFramebufferTexture) are not created here: layer checks pass
    if images == 0:
        # ARB_framebuffer_no_attachments with the default width/height 0
        return E.GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT
    # do_validate_framebuffer (the state tracker)
    if depth.kind and stencil.kind and depth.kind != stencil.kind:
        return E.GL_FRAMEBUFFER_UNSUPPORTED
    if depth.kind == E.GL_RENDERBUFFER == stencil.kind and depth.renderbuffer is not stencil.renderbuffer:
        return E.GL_FRAMEBUFFER_UNSUPPORTED
    if depth.kind == E.GL_TEXTURE == stencil.kind and depth.texture is not stencil.texture:
        return E.GL_FRAMEBUFFER_UNSUPPORTED
    for point in POINTS:
        img = atts[point].image()
        if img is not None and img.fmt.pipe in _UNRENDERABLE:
            return E.GL_FRAMEBUFFER_UNSUPPORTED
    return E.GL_FRAMEBUFFER_COMPLETE


def check_draw_complete(ctx, what: str) -> None:
    """Raise GL_INVALID_FRAMEBUFFER_OPERATION when the draw framebuffer is incomplete.

    Mesa reports it from ``_mesa_valid_prim_mode`` (draws: ``ctx->DrawGLError``,
    after the mode is known to be a supported one) and ``glClear``.
    """
    st = getattr(ctx, "fbo", None)
    if st is not None and st.draw is not None and framebuffer_status(st.draw) != E.GL_FRAMEBUFFER_COMPLETE:
        from .errors import GLErrorSignal

        raise GLErrorSignal(E.GL_INVALID_FRAMEBUFFER_OPERATION, f"{what}(incomplete framebuffer)")


def check_read_complete(ctx, what: str) -> None:
    """Raise GL_INVALID_FRAMEBUFFER_OPERATION when the read framebuffer is incomplete
    (glReadPixels after its state update; glCopyTexImage* / glCopyTexSubImage*)."""
    st = getattr(ctx, "fbo", None)
    if st is not None and st.read is not None and framebuffer_status(st.read) != E.GL_FRAMEBUFFER_COMPLETE:
        from .errors import GLErrorSignal

        raise GLErrorSignal(E.GL_INVALID_FRAMEBUFFER_OPERATION, f"{what}(incomplete framebuffer)")


# --------------------------------------------------------------------------
# The buffers a draw writes

#: 8-bit unorm colour formats stored exactly: channel name -> RGBA component it takes, and
#: the RGBA value of a component the format lacks (what llvmpipe's blend reads back)
#: sRGB formats store the blended value unconverted while GL_FRAMEBUFFER_SRGB is disabled
#: (measured: SRGB8, SRGB8_ALPHA8, SRGB, SRGB_ALPHA 100% with blending); enabled, a draw raises
_EXACT_COLOR_KINDS = ("unorm", "srgb")
LUMINANCE_LOAD = "RGB"  # measured: only dst alpha (1) can reach the stored red
INTENSITY_LOAD = "RGB"  # measured: dst alpha reads 1, not I (77.7% exact with I)


#: stored channel -> (the RGBA component stored into it, the RGBA components it loads into);
#: luminance and intensity render targets store red and read back as replicated
_CHANNEL_PLAN = {"R": ("R", "R"), "G": ("G", "G"), "B": ("B", "B"), "A": ("A", "A"),
                 "L": ("R", LUMINANCE_LOAD), "I": ("R", INTENSITY_LOAD)}


def _color_plan(fmt):
    """How a colour format's stored channels map to RGBA8, or None if not modelled."""
    if fmt.kind not in _EXACT_COLOR_KINDS or any(b != 8 for b in fmt.bits):
        return None
    if not set(fmt.channel_names) <= set(_CHANNEL_PLAN):
        return None
    return [_CHANNEL_PLAN[n] for n in fmt.channel_names]


#: float colour formats (RGBA / RGB / RG / R, 16- and 32-bit): working arrays float32 (H, W, 4)
_FLOAT_KINDS = ("float", "half")


def _float_plan(fmt):
    """The RGBA component of each stored channel of a float colour format, or None if not one."""
    if fmt.kind not in _FLOAT_KINDS or not set(fmt.channel_names) <= set("RGBA"):
        return None
    return ["RGBA".index(n) for n in fmt.channel_names]


#: unorm colour formats of other widths, stored as llvmpipe's blend and store do (depthstore.ColorCodec;
#: measured: tests/test_pipeline_fbo_formats.py)
#: util_format_is_rgba8_variant: four 8-bit unorm (or padding) channels
_RGBA8_VARIANT = re.compile(r"^([RGBAX]8){4}_(UNORM|SRGB)$")
_CODEC_PIPES = {"B5G6R5_UNORM", "B4G4R4A4_UNORM", "B5G5R5A1_UNORM", "R10G10B10A2_UNORM", "R16G16B16A16_UNORM"}


def _codec(fmt):
    """The :class:`~pygl_soft.pipeline.depthstore.ColorCodec` of ``fmt``, or None for any other format."""
    return ColorCodec(fmt) if fmt.pipe in _CODEC_PIPES else None


def _unsupported(what: str, fmt) -> NotImplementedError:
    return NotImplementedError(
        f"rendering into a {what} attachment of internal format 0x{fmt.enum:04X} "
        f"(stored as {fmt.pipe}) is not modelled: only 8-bit unorm colour (RGBA, RGB, RG, R, ALPHA, LUMINANCE, "
        "LUMINANCE_ALPHA, INTENSITY, and sRGB with GL_FRAMEBUFFER_SRGB disabled), 16- and 32-bit float RGBA, RGB, "
        "RG and R, R11F_G11F_B10F, RGB565, RGBA4, RGB5_A1, RGB10_A2 and RGBA16, "
        "every depth format and 8-bit stencil are stored exactly as llvmpipe stores them")


def _plane(att: Attachment, img):
    """The stored array ``(height, width, channels)`` of the attached image (a view)."""
    data = img.data
    layer = att.layer if att.kind == E.GL_TEXTURE and att.texture.target in _LAYER_TARGETS else 0
    if att.kind == E.GL_TEXTURE and att.texture.target == E.GL_TEXTURE_1D_ARRAY:
        return data[0, layer:layer + 1]
    return data[layer]


def _load_color(fmt, plane) -> np.ndarray:
    if fmt.pipe == "R11G11B10_FLOAT":
        h, w = plane.shape[:2]
        out = np.ones((h, w, 4), np.float32)
        out[..., :3] = r11g11b10_unpack(plane[..., 0])
        return out
    if fmt.pipe in _CODEC_PIPES:
        return _codec(fmt).from_stored(plane)
    fplan = _float_plan(fmt)
    if fplan is not None:
        h, w = plane.shape[:2]
        out = np.zeros((h, w, 4), np.float32)
        out[..., 3] = 1.0
        for k, comp in enumerate(fplan):
            out[..., comp] = plane[..., k]
        return out
    plan = _color_plan(fmt)
    if plan is None:
        raise _unsupported("colour", fmt)
    h, w = plane.shape[:2]
    out = np.zeros((h, w, 4), np.uint8)
    out[..., 3] = 255
    for k, (_, loads) in enumerate(plan):
        for comp in loads:
            out[..., "RGBA".index(comp)] = plane[..., k]
    return out


def _store_color(fmt, plane, work) -> None:
    h, w = work.shape[:2]
    if fmt.pipe == "R11G11B10_FLOAT":
        plane[:h, :w, 0] = r11g11b10_pack(work[..., :3])
        return
    if fmt.pipe in _CODEC_PIPES:
        plane[:h, :w] = _codec(fmt).to_stored(work).astype(plane.dtype)
        return
    fplan = _float_plan(fmt)
    if fplan is not None:
        # the working values are already what the format holds (depthstore.write_float_colors)
        for k, comp in enumerate(fplan):
            plane[:h, :w, k] = work[..., comp].astype(plane.dtype)
        return
    for k, (src, _) in enumerate(_color_plan(fmt)):
        plane[:h, :w, k] = work[..., "RGBA".index(src)]


_Z24 = {"Z24X8_UNORM", "X8Z24_UNORM", "Z24_UNORM_S8_UINT", "S8_UINT_Z24_UNORM"}


class FramebufferSurfaces(Surfaces):
    """The draw or read buffers of one framebuffer object, as the pipeline addresses them.

    ``role`` 'draw': the colour buffer is the draw buffer's attachment (a
    scratch array when the draw buffer is GL_NONE or names an empty point:
    the fragments are discarded), depth and stencil the object's. 'read':
    the read buffer's attachment (None when none).
    """

    def __init__(self, fbo: Framebuffer, role: str):  # noqa: D107 - no Surfaces.__init__: properties
        self.fbo, self.role = fbo, role
        #: the draw buffer being written while several are (glDrawBuffers; None: the first)
        self.active = None

    def draw_points(self) -> list:
        """The attachment points of the enabled draw buffers that hold an image, in glDrawBuffers order."""
        atts = self.fbo.attachments
        return [p for p in self.fbo.draw_buffers if p in COLOR_POINTS and atts[p].image() is not None]

    @property
    def extra_draw_points(self) -> list:
        """The draw points after the first (glDrawBuffers with several buffers), or [] (the usual case)."""
        if self.role != "draw" or len(self.fbo.draw_buffers) < 2:
            return []
        return self.draw_points()[1:]

    def _point(self) -> int:
        """The colour point the role addresses now (a draw: the active one of several, else the first)."""
        if self.role == "read":
            return self.fbo.read_buffer
        if self.active is not None:
            return self.active
        if len(self.fbo.draw_buffers) > 1:
            points = self.draw_points()
            return points[0] if points else E.GL_NONE
        return self.fbo.draw_buffer

    def _size(self):
        """The smallest width and height of the attached images (``fb->Width`` / ``Height``).

        A 1-D array layer is one row high.
        """
        ws, hs = [], []
        for att in self.fbo.attachments.values():
            img = att.image()
            if img is not None:
                ws.append(img.width)
                one_row = att.kind == E.GL_TEXTURE and att.texture.target == E.GL_TEXTURE_1D_ARRAY
                hs.append(1 if one_row else img.height)
        return (min(ws), min(hs)) if ws else (0, 0)

    @property
    def width(self) -> int:
        """The framebuffer's width (0 without attachments)."""
        return self._size()[0]

    @property
    def height(self) -> int:
        """The framebuffer's height (0 without attachments)."""
        return self._size()[1]

    def _sync(self) -> dict:
        """The cache ``{point: [kind, fmt, working array or None]}``, rebuilt when anything changed."""
        fbo = self.fbo
        st = fbo.context.fbo
        if fbo.cache_version == st.version:
            return fbo.cache
        cache = {}
        for point in POINTS:
            img = fbo.attachments[point].image()
            if img is None:
                continue
            kind = "color" if point in COLOR_POINTS else "depth" if point == E.GL_DEPTH_ATTACHMENT else "stencil"
            cache[point] = [kind, img.fmt, None]
        fbo.cache = cache
        fbo.cache_version = st.version
        fbo.cache_size = self._size()
        return cache

    def _plane(self, point):
        """The stored pixels of ``point``'s image, cropped to the framebuffer size (a view)."""
        att = self.fbo.attachments[point]
        w, h = self.fbo.cache_size
        return _plane(att, att.image())[:h, :w]

    def _work(self, point):
        """The working array of ``point`` (built from the stored image on first use)."""
        entry = self._sync().get(point)
        if entry is None:
            return None
        kind, fmt, work = entry
        if work is None:
            plane = self._plane(point)
            if kind == "color":
                work = _load_color(fmt, plane)
            elif kind == "depth":
                if fmt.pipe not in DEPTH_KINDS:
                    raise _unsupported("depth", fmt)
                work = to_working(DEPTH_KINDS[fmt.pipe], plane[..., 0])
            else:
                if fmt.pipe not in _Z24 | {"S8_UINT", "Z32_FLOAT_S8X24_UINT"}:
                    raise _unsupported("stencil", fmt)
                work = np.ascontiguousarray(plane[..., fmt.channel_names.index("S")]).astype(np.uint8)
            entry[2] = work
        return work

    @property
    def color(self):
        """The role's RGBA8 working colour array (draw: a discarded scratch array without one)."""
        fbo = self.fbo
        point = self._point()
        work = self._work(point) if point in COLOR_POINTS else None
        if work is not None and self.role == "draw" and fbo.cache[point][1].is_srgb \
                and E.GL_FRAMEBUFFER_SRGB in getattr(getattr(fbo.context, "ff", None), "enables", ()):
            raise NotImplementedError("drawing into an sRGB attachment with GL_FRAMEBUFFER_SRGB enabled "
                                      "(linear-to-sRGB encoding on store) is not modelled")
        if work is None and self.role == "draw":
            w, h = self._size()
            scratch = getattr(self, "_scratch", None)
            if scratch is None or scratch.shape[:2] != (h, w):
                scratch = self._scratch = np.zeros((h, w, 4), np.uint8)
            return scratch
        if work is not None and self.role == "read" and fbo.cache[point][1].channel_names == ("I",):
            # a copy samples the intensity buffer: I, I, I, I (a draw's blend reads alpha 1)
            work = work.copy()
            work[..., 3] = work[..., 0]
        return work

    @property
    def depth(self):
        """The working depth array (uint32, encoded as :data:`.depthstore.DEPTH_KINDS`), or None."""
        return self._work(E.GL_DEPTH_ATTACHMENT)

    @property
    def depth_kind(self) -> str:
        """The depth attachment's encoding ('z16', 'z24', 'z32', 'z32f'; 'z24' without one)."""
        img = self.fbo.attachments[E.GL_DEPTH_ATTACHMENT].image()
        return DEPTH_KINDS.get(img.fmt.pipe, "z24") if img is not None else "z24"

    @property
    def stencil(self):
        """The 8-bit working stencil array, or None without a stencil attachment."""
        return self._work(E.GL_STENCIL_ATTACHMENT)

    @property
    def status(self) -> int:
        """glCheckFramebufferStatus of the object (:mod:`.readpixels` reads it)."""
        return framebuffer_status(self.fbo)

    @property
    def read_buffer(self) -> int:
        """The object's read buffer (GL_NONE: no colour to read)."""
        return self.fbo.read_buffer if self.role == "read" else self.fbo.draw_buffer

    @property
    def alpha_in_float(self) -> bool:
        """Whether the alpha test compares in float: colour buffer 0 (ColorDrawBuffer[0]'s image) is not
        an RGBA8 variant, or is missing (lp_bld_alpha.c: ``util_format_is_rgba8_variant``)."""
        img = self.fbo.attachments[self.fbo.draw_buffer].image() if self.fbo.draw_buffer in COLOR_POINTS else None
        return img is None or _RGBA8_VARIANT.match(img.fmt.pipe) is None

    @property
    def color_codec(self):
        """The draw (or read) colour attachment's :class:`~pygl_soft.pipeline.depthstore.ColorCodec`, or None."""
        point = self._point()
        entry = self._sync().get(point) if point in COLOR_POINTS else None
        if entry is None or entry[1].pipe not in _CODEC_PIPES:
            return None
        cached = getattr(self, "_codec_cache", None)  # (the cache entry it was made for, the codec)
        if cached is None or cached[0] is not entry:
            cached = self._codec_cache = (entry, _codec(entry[1]))
        return cached[1]

    @property
    def color_format(self):
        """The :class:`~pygl_soft.formats.internal.InternalFormat` of the role's colour attachment, or None."""
        point = self._point()
        img = self.fbo.attachments[point].image() if point in COLOR_POINTS else None
        return img.fmt if img is not None else None

    @property
    def color_base_format(self) -> int:
        """The base format of the role's colour attachment (GL_RGBA without one)."""
        point = self._point()
        img = self.fbo.attachments[point].image() if point in COLOR_POINTS else None
        return img.fmt.base_format if img is not None else E.GL_RGBA

    def has_color(self) -> bool:
        """Whether the role's colour buffer is an attached image."""
        point = self._point()
        return point in COLOR_POINTS and self.fbo.attachments[point].image() is not None

    def written(self) -> None:
        """Store the working arrays into the attached images (a draw or clear happened)."""
        fbo = self.fbo
        ctx = fbo.context
        st = ctx.fbo
        if fbo.cache_version != st.version:
            return  # nothing was built since the images changed: nothing drawn here
        touched = []
        for point, entry in fbo.cache.items():
            kind, fmt, work = entry
            if work is None or (kind == "color" and point not in fbo.draw_buffers):
                continue
            plane = self._plane(point)
            if kind == "color":
                _store_color(fmt, plane, work)
                if fmt.channel_names != ("R", "G", "B", "A") or fmt.pipe in _CODEC_PIPES:
                    # the next draw reads back what the format kept (missing: 0, 0, 0, 1)
                    entry[2] = _load_color(fmt, plane)
            elif kind == "depth":
                plane[..., 0] = from_working(DEPTH_KINDS[fmt.pipe], work, plane.dtype)
            else:
                plane[..., fmt.channel_names.index("S")] = work.astype(plane.dtype)
            att = fbo.attachments[point]
            if att.kind == E.GL_TEXTURE:
                touched.append(att)
        for att in touched:
            ctx.on_texture_changed(att.texture, att.face, att.level)
        # the working arrays equal the images again: keep them
        fbo.cache_version = st.version


class _WindowView(Surfaces):
    """The window's buffers with its colour buffer replaced (draw / read buffer GL_NONE)."""

    def __init__(self, window: Surfaces, color):
        super().__init__(window.width, window.height, color, window.depth, window.stencil)
        self.window = window
        #: read by core/readpixels.py: no colour buffer is read
        self.read_buffer = E.GL_NONE if color is None else E.GL_BACK

    def written(self) -> None:
        self.window.written()


def refresh_bindings(ctx) -> None:
    """Point ``ctx.draw_surfaces`` / ``ctx.read_surfaces`` at the bound framebuffers' buffers."""
    st = fbo_state(ctx)
    if st.draw is None:
        if st.window_draw_buffer == E.GL_NONE:
            win = ctx.window
            scratch = st.window_scratch
            if scratch is None or scratch.shape[:2] != (win.height, win.width):
                scratch = st.window_scratch = np.zeros((win.height, win.width, 4), np.uint8)
            ctx.draw_surfaces = _WindowView(win, scratch)
        else:
            ctx.draw_surfaces = ctx.window
    else:
        st.draw.context = ctx
        ctx.draw_surfaces = st.draw.draw_view
    if st.read is None:
        ctx.read_surfaces = ctx.window if st.window_read_buffer != E.GL_NONE else _WindowView(ctx.window, None)
    else:
        st.read.context = ctx
        ctx.read_surfaces = st.read.read_view


def texture_changed(ctx, tex) -> None:
    """A texture image changed: working arrays built from images are stale."""
    st = getattr(ctx, "fbo", None)
    if st is not None:
        st.version += 1


def texture_deleted(ctx, tex) -> None:
    """glDeleteTextures: detach ``tex`` from the bound draw and read framebuffers.

    Mesa (``unbind_texobj_from_fbo``) detaches it from the currently bound
    framebuffers only; other framebuffer objects keep referring to it.
    """
    st = getattr(ctx, "fbo", None)
    if st is None:
        return
    for fb in {id(f): f for f in (st.draw, st.read) if f is not None}.values():
        for att in fb.attachments.values():
            if att.kind == E.GL_TEXTURE and att.texture is tex:
                _clear(att)
    st.version += 1


def _clear(att: Attachment) -> None:
    att.kind, att.texture, att.renderbuffer = E.GL_NONE, None, None
    att.level = att.face = att.layer = att.textarget = 0
    att.layered = False
