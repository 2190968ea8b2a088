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
    """

    def __init__(self, width: int, height: int, device=None):
        if int(width) <= 0 or int(height) <= 0:
            raise ValueError(f"framebuffer size must be positive, got {width}x{height}")
        self.width, self.height = int(width), int(height)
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
        #: Rows bottom to top, as GL addresses the window.
        self.color = np.zeros((self.height, self.width, 4), dtype=np.uint8)
        self.depth = np.full((self.height, self.width), 0xFFFFFF, dtype=np.uint32)
        #: The 8-bit stencil buffer (rows bottom to top); its state: pipeline/stencil.py.
        self.stencil = np.zeros((self.height, self.width), dtype=np.uint8)
        from ..pipeline.stencil import StencilState

        self.stencil_state = StencilState()
        from ..pipeline.state import PipelineState

        #: Fixed-function drawing state (matrices, viewport, current attributes,
        #: glBegin/glEnd, texture enables and environments): pygl_soft.pipeline.
        self.ff = PipelineState(self.width, self.height)
        from ..pipeline.arrays import ClientArrays

        #: Buffer objects (core/buffer_calls.py) and the buffer bound to each target (None: 0).
        self.buffers = NameTable()
        self.buffer_bindings: dict = {}
        #: The conventional vertex arrays of the default vertex array object (core/array_calls.py).
        self.arrays = ClientArrays()
        from .list_calls import ListState

        #: Display lists (core/list_calls.py): names, the list being compiled, glListBase.
        self.lists = ListState()

    def record_error(self, code: int, message: str) -> None:
        """Record a GL error; only the first one stays until glGetError."""
        self.error_messages.append(message)
        if self.error == E.GL_NO_ERROR:
            self.error = code

    def on_texture_deleted(self, tex) -> None:
        """Detach a texture being deleted from everything that refers to it.

        Framebuffer attachments join here when framebuffer objects arrive.
        """

    def on_texture_changed(self, tex, face: int, level) -> None:
        """Note that an image of ``tex`` changed (``level`` None: all of them).

        Automatic mipmap generation (GL_GENERATE_MIPMAP) and sampler caches
        hook in here.
        """

    def bound_texture(self, target: int, unit: int | None = None) -> TextureObject:
        """Return the texture object bound to ``target`` on ``unit`` (default: active)."""
        unit = self.active_unit if unit is None else unit
        return self.units[unit].bound.get(target) or self.default_textures[target]
