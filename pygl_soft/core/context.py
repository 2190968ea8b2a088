"""The GL context: the error flag, object namespaces, units and buffers."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import enums as E
from .limits import LIMITS
from .names import NameTable
from .texobj import TEXTURE_TARGETS, TextureObject


@dataclass
class TextureUnit:
    """One texture image unit: a binding per target and a sampler binding."""

    bound: dict = field(default_factory=dict)
    sampler: object = None


class Context:
    """A headless GL context with an RGBA8 colour, a 24-bit depth and an 8-bit stencil buffer.

    Parameters
    ----------
    width, height : int
        Size of the default framebuffer.
    device : object
        The pixel device: an object with the device operations
        (``generate_mipmaps``); :func:`pygl_soft.create_context` passes the
        software device.
    flip_y : bool
        Draw the window as Mesa draws a window-system framebuffer, y-inverted
        (``Y_0_TOP``; :class:`pygl_soft.core.surfaces.Surfaces`). Off by
        default: the conformance suite's reference window is a framebuffer
        object.
    """

    def __init__(self, width: int, height: int, device=None, flip_y: bool = False):
        if int(width) <= 0 or int(height) <= 0:
            raise ValueError(f"framebuffer size must be positive, got {width}x{height}")
        width, height = int(width), int(height)
        #: The window's size (the draw framebuffer's: :attr:`width` / :attr:`height`).
        self.window_size = (width, height)
        #: The device that does the pixel work (``pygl_soft.soft`` by default).
        self.device = device
        self.error = E.GL_NO_ERROR
        #: Message of every error recorded, newest last (for explanations).
        self.error_messages: list[str] = []
        #: Every successful-in-Python GL call, for replay on the reference device.
        self.call_log: list[tuple] = []
        self.limits = LIMITS
        self.textures = NameTable()
        self.samplers = NameTable()
        # The default texture object of each target is name 0, never in the table.
        self.default_textures = {}
        for target in TEXTURE_TARGETS:
            tex = TextureObject(0)
            tex.set_target(target)
            self.default_textures[target] = tex
        self.units = [TextureUnit() for _ in range(self.limits.max_combined_texture_image_units)]
        self.active_unit = 0
        from .pixelstore import PixelStore

        self.unpack = PixelStore()
        self.pack = PixelStore()
        from .surfaces import window_surfaces

        #: The window's colour, depth and stencil buffers (core/surfaces.py); a draw
        #: writes ``draw_surfaces`` and a read reads ``read_surfaces`` (framebuffer objects).
        self.window = window_surfaces(width, height, flip_y)
        self.draw_surfaces = self.window
        self.read_surfaces = self.window
        from ..pipeline.stencil import StencilState

        self.stencil_state = StencilState()
        from ..pipeline.state import PipelineState

        #: Fixed-function drawing state (matrices, viewport, current attributes,
        #: glBegin/glEnd, texture enables and environments): pygl_soft.pipeline.
        self.ff = PipelineState(width, height)
        from ..pipeline.arrays import ClientArrays

        #: Buffer objects (core/buffer_calls.py) and the buffer bound to each target (None: 0).
        self.buffers = NameTable()
        self.buffer_bindings: dict = {}
        #: The conventional vertex arrays of the default vertex array object (core/array_calls.py).
        self.arrays = ClientArrays()
        from .list_calls import ListState

        #: Display lists (core/list_calls.py): names, the list being compiled, glListBase.
        self.lists = ListState()

    # The draw framebuffer's arrays and size, as the pipeline stages address them.
    @property
    def color(self):
        """The draw framebuffer's RGBA8 colour array (rows bottom to top), or None."""
        return self.draw_surfaces.color

    @property
    def depth(self):
        """The draw framebuffer's Z24 depth array, or None."""
        return self.draw_surfaces.depth

    @property
    def stencil(self):
        """The draw framebuffer's 8-bit stencil array, or None."""
        return self.draw_surfaces.stencil

    @property
    def width(self) -> int:
        """The draw framebuffer's width."""
        return self.draw_surfaces.width

    @property
    def height(self) -> int:
        """The draw framebuffer's height."""
        return self.draw_surfaces.height

    def resize_window(self, width: int, height: int) -> None:
        """Give the window new buffers of ``width`` x ``height`` (the window system resized it).

        Mesa's counterpart is a new surface of the new size made current with
        the same context (or an X window's buffers reallocated): every object
        and all state stay, the viewport and the scissor box included (only a
        context's first make-current sets them), and bound framebuffer objects
        stay bound. GL leaves the new buffers' contents undefined; measured on
        a new EGL pbuffer, colour, depth and stencil all read back as 0, so
        that is what they hold here (:class:`pygl_soft.reference.egl.EGLContext`
        ``resize``). Batched work (glBegin/glEnd vertices, glBitmap's cache)
        must have been flushed into the old buffers first, as Mesa flushes on
        eglMakeCurrent.
        """
        width, height = int(width), int(height)
        if width <= 0 or height <= 0:
            raise ValueError(f"window size must be positive, got {width}x{height}")
        from .surfaces import window_surfaces

        window = window_surfaces(width, height, self.window.flip_y)
        window.depth.fill(0)  # a new pbuffer's depth reads 0, not the 1.0 of glClearDepth's default
        self.window = window
        self.window_size = (width, height)
        if getattr(self, "fbo", None) is not None:
            from .fbo_objects import refresh_bindings

            refresh_bindings(self)  # window views (draw / read buffer GL_NONE) follow the new buffers
        else:
            self.draw_surfaces = self.read_surfaces = window

    def record_error(self, code: int, message: str) -> None:
        """Record a GL error; only the first one stays until glGetError."""
        self.error_messages.append(message)
        if self.error == E.GL_NO_ERROR:
            self.error = code

    def on_texture_deleted(self, tex) -> None:
        """Detach a texture being deleted from everything that refers to it.

        The bound framebuffer objects drop their attachments of it
        (core/fbo_objects.py ``texture_deleted``).
        """
        if getattr(self, "fbo", None) is not None:
            from .fbo_objects import texture_deleted

            texture_deleted(self, tex)

    def on_texture_changed(self, tex, face: int, level) -> None:
        """Note that an image of ``tex`` changed (``level`` None: all of them).

        Automatic mipmap generation (GL_GENERATE_MIPMAP) and sampler caches
        hook in here; framebuffer objects re-read their attached images
        (core/fbo_objects.py ``texture_changed``).
        """
        if getattr(self, "fbo", None) is not None:
            self.fbo.version += 1

    def bound_texture(self, target: int, unit: int | None = None) -> TextureObject:
        """Return the texture object bound to ``target`` on ``unit`` (default: active)."""
        unit = self.active_unit if unit is None else unit
        return self.units[unit].bound.get(target) or self.default_textures[target]
