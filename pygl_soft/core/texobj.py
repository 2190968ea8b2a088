"""Texture objects, their images and their sampling state (data only).

The fields mirror Mesa's ``struct gl_texture_object``,
``struct gl_texture_image`` and ``struct gl_sampler_object``
(``src/mesa/main/mtypes.h``). Behaviour (validation, binding rules) lives in
the API modules; this module only holds state and its GL defaults.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from . import enums as E

#: Targets that glBindTexture accepts on Mesa's compatibility profile.
#: The first seven are implemented fully; the rest can be bound (as on Mesa)
#: but their images are not emulated.
TEXTURE_TARGETS = (
    E.GL_TEXTURE_1D,
    E.GL_TEXTURE_2D,
    E.GL_TEXTURE_3D,
    E.GL_TEXTURE_CUBE_MAP,
    E.GL_TEXTURE_1D_ARRAY,
    E.GL_TEXTURE_2D_ARRAY,
    E.GL_TEXTURE_RECTANGLE,
    E.GL_TEXTURE_CUBE_MAP_ARRAY,
    E.GL_TEXTURE_BUFFER,
    E.GL_TEXTURE_2D_MULTISAMPLE,
    E.GL_TEXTURE_2D_MULTISAMPLE_ARRAY,
)

#: The binding query enum of each target (glGetIntegerv).
TARGET_BINDINGS = {
    E.GL_TEXTURE_1D: E.GL_TEXTURE_BINDING_1D,
    E.GL_TEXTURE_2D: E.GL_TEXTURE_BINDING_2D,
    E.GL_TEXTURE_3D: E.GL_TEXTURE_BINDING_3D,
    E.GL_TEXTURE_CUBE_MAP: E.GL_TEXTURE_BINDING_CUBE_MAP,
    E.GL_TEXTURE_1D_ARRAY: E.GL_TEXTURE_BINDING_1D_ARRAY,
    E.GL_TEXTURE_2D_ARRAY: E.GL_TEXTURE_BINDING_2D_ARRAY,
    E.GL_TEXTURE_RECTANGLE: E.GL_TEXTURE_BINDING_RECTANGLE,
    E.GL_TEXTURE_CUBE_MAP_ARRAY: E.GL_TEXTURE_BINDING_CUBE_MAP_ARRAY,
    E.GL_TEXTURE_BUFFER: E.GL_TEXTURE_BINDING_BUFFER,
    E.GL_TEXTURE_2D_MULTISAMPLE: E.GL_TEXTURE_BINDING_2D_MULTISAMPLE,
    E.GL_TEXTURE_2D_MULTISAMPLE_ARRAY: E.GL_TEXTURE_BINDING_2D_MULTISAMPLE_ARRAY,
}

#: Cube map faces in GL's order; a face's index is ``face - POSITIVE_X``.
CUBE_FACES = tuple(range(E.GL_TEXTURE_CUBE_MAP_POSITIVE_X, E.GL_TEXTURE_CUBE_MAP_POSITIVE_X + 6))

#: Mesa's MAX_TEXTURE_LEVELS for a 16384 maximum size: levels 0..14.
MAX_TEXTURE_LEVELS = 15


@dataclass
class SamplerState:
    """Sampling parameters shared by texture objects and sampler objects.

    Defaults are GL 4.6 compatibility profile, table 23.18 and 23.19.
    """

    wrap_s: int = E.GL_REPEAT
    wrap_t: int = E.GL_REPEAT
    wrap_r: int = E.GL_REPEAT
    min_filter: int = E.GL_NEAREST_MIPMAP_LINEAR
    mag_filter: int = E.GL_LINEAR
    #: Border colour as stored; ``border_kind`` tells how it was given
    #: ('f' floats, 'i' signed ints via glTexParameterIiv, 'ui' unsigned).
    border_color: tuple = (0.0, 0.0, 0.0, 0.0)
    border_kind: str = "f"
    min_lod: float = -1000.0
    max_lod: float = 1000.0
    lod_bias: float = 0.0
    compare_mode: int = E.GL_NONE
    compare_func: int = E.GL_LEQUAL
    max_anisotropy: float = 1.0
    srgb_decode: int = E.GL_DECODE_EXT
    cube_map_seamless: bool = False
    #: GL_TEXTURE_REDUCTION_MODE (ARB_texture_filter_minmax): 0x9367 is
    #: GL_WEIGHTED_AVERAGE; GL_MIN and GL_MAX are the other values.
    reduction_mode: int = 0x9367

    def copy(self) -> "SamplerState":
        """Return an independent copy."""
        return dataclasses.replace(self)

    @classmethod
    def for_target(cls, target: int) -> "SamplerState":
        """Return the initial sampler state of a texture of ``target``.

        Rectangle textures start with CLAMP_TO_EDGE and a LINEAR min filter
        (ARB_texture_rectangle; Mesa ``_mesa_initialize_texture_object``).
        Multisample textures start with CLAMP_TO_EDGE and NEAREST for both
        filters (measured on Mesa 22.3 with glGetTexParameteriv).
        """
        state = cls()
        if target == E.GL_TEXTURE_RECTANGLE:
            state.wrap_s = state.wrap_t = state.wrap_r = E.GL_CLAMP_TO_EDGE
            state.min_filter = E.GL_LINEAR
        elif target in (E.GL_TEXTURE_2D_MULTISAMPLE, E.GL_TEXTURE_2D_MULTISAMPLE_ARRAY):
            state.wrap_s = state.wrap_t = state.wrap_r = E.GL_CLAMP_TO_EDGE
            state.min_filter = state.mag_filter = E.GL_NEAREST
        return state


@dataclass(eq=False)
class TextureImage:
    """One mip level of one face (or the whole layer stack of an array level).

    Attributes
    ----------
    width, height, depth : int
        Sizes including the border, as GL reports them.
    border : int
        0 or 1 as given to glTexImage (always 0 once stored: Mesa strips it).
    internal_format : int
        The internal format as the application asked for it (what
        GL_TEXTURE_INTERNAL_FORMAT reports).
    fmt : object
        The :class:`pygl_soft.formats.internal.InternalFormat` chosen for it.
    level, face : int
        Where the image sits in its texture object.
    owner : TextureObject or None
        The texture object (None for proxies, which hold no texels).
    resource : pygl_soft.core.residency.Resource or None
        The storage the texels live in, as Mesa's state tracker chose it.
    """

    width: int
    height: int
    depth: int
    border: int
    internal_format: int
    fmt: object
    level: int = 0
    face: int = 0
    owner: object = None
    resource: object = None

    @property
    def data(self) -> np.ndarray:
        """The stored texels, shape ``(depth, height, width, channels)``, as Mesa maps them.

        A view: writing into it stores texels.
        """
        from .residency import view

        return view(self.owner, self)


@dataclass
class TextureObject:
    """A texture object (``struct gl_texture_object``).

    ``target`` is ``None`` until the name is first bound, which is also when
    glIsTexture starts answering true.
    """

    name: int
    target: int | None = None
    sampler: SamplerState = field(default_factory=SamplerState)
    base_level: int = 0
    max_level: int = 1000
    swizzle: list = field(default_factory=lambda: [E.GL_RED, E.GL_GREEN, E.GL_BLUE, E.GL_ALPHA])
    depth_texture_mode: int = E.GL_LUMINANCE
    depth_stencil_mode: int = E.GL_DEPTH_COMPONENT
    generate_mipmap: bool = False
    priority: float = 1.0
    immutable_format: bool = False
    immutable_levels: int = 0
    #: GL_TEXTURE_TILING_EXT (EXT_memory_object); Mesa keeps it in 16 bits.
    tiling: int = 0
    #: ARB_texture_view state (read-only through glGetTexParameter).
    view_min_level: int = 0
    view_num_levels: int = 0
    view_min_layer: int = 0
    view_num_layers: int = 0
    #: GL_IMAGE_FORMAT_COMPATIBILITY_TYPE; 0x90C8 is ..._BY_SIZE.
    image_format_compatibility_type: int = 0x90C8
    #: images[face][level] -> TextureImage or None; one face except cube maps.
    images: list = field(default_factory=list)
    #: The object's own gallium resource (``stObj->pt``), see :mod:`.residency`.
    resource: object = None

    def set_target(self, target: int) -> None:
        """Give a fresh object its target and that target's initial state."""
        self.target = target
        self.sampler = SamplerState.for_target(target)
        faces = 6 if target == E.GL_TEXTURE_CUBE_MAP else 1
        self.images = [[None] * MAX_TEXTURE_LEVELS for _ in range(faces)]

    def image(self, face: int, level: int) -> TextureImage | None:
        """Return the image at ``(face, level)``, or ``None`` if undefined."""
        if not self.images or not 0 <= level < MAX_TEXTURE_LEVELS:
            return None
        return self.images[face][level]


@dataclass
class SamplerObject:
    """A sampler object (``struct gl_sampler_object``)."""

    name: int
    state: SamplerState = field(default_factory=SamplerState)
    #: False between glGenSamplers and the first glBindSampler.
    bound_once: bool = False
