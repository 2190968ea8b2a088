"""Texture targets: which calls accept which, faces, proxies and level counts.

Follows Mesa's ``legal_teximage_target``, ``legal_texsubimage_target``,
``_mesa_max_texture_levels`` and ``_mesa_tex_target_to_face``
(``src/mesa/main/teximage.c``, ``texobj.c``).
"""
from __future__ import annotations

from . import enums as E
from .texobj import CUBE_FACES

PROXIES = {
    E.GL_PROXY_TEXTURE_1D: E.GL_TEXTURE_1D,
    E.GL_PROXY_TEXTURE_2D: E.GL_TEXTURE_2D,
    E.GL_PROXY_TEXTURE_3D: E.GL_TEXTURE_3D,
    E.GL_PROXY_TEXTURE_CUBE_MAP: E.GL_TEXTURE_CUBE_MAP,
    E.GL_PROXY_TEXTURE_1D_ARRAY: E.GL_TEXTURE_1D_ARRAY,
    E.GL_PROXY_TEXTURE_2D_ARRAY: E.GL_TEXTURE_2D_ARRAY,
    E.GL_PROXY_TEXTURE_RECTANGLE: E.GL_TEXTURE_RECTANGLE,
}

#: glTexImage{1,2,3}D targets (compatibility profile, Mesa 22.3).
TEXIMAGE_TARGETS = {
    1: {E.GL_TEXTURE_1D, E.GL_PROXY_TEXTURE_1D},
    2: {E.GL_TEXTURE_2D, E.GL_PROXY_TEXTURE_2D, E.GL_PROXY_TEXTURE_CUBE_MAP, E.GL_TEXTURE_RECTANGLE,
        E.GL_PROXY_TEXTURE_RECTANGLE, E.GL_TEXTURE_1D_ARRAY, E.GL_PROXY_TEXTURE_1D_ARRAY, *CUBE_FACES},
    3: {E.GL_TEXTURE_3D, E.GL_PROXY_TEXTURE_3D, E.GL_TEXTURE_2D_ARRAY, E.GL_PROXY_TEXTURE_2D_ARRAY},
}

#: glTexSubImage / glCopyTexSubImage targets: no proxies.
TEXSUBIMAGE_TARGETS = {dims: {t for t in targets if t not in PROXIES} for dims, targets in TEXIMAGE_TARGETS.items()}

#: glTexStorage targets (``legal_texobj_target``): cube maps as a whole.
TEXSTORAGE_TARGETS = {
    1: {E.GL_TEXTURE_1D, E.GL_PROXY_TEXTURE_1D},
    2: {E.GL_TEXTURE_2D, E.GL_PROXY_TEXTURE_2D, E.GL_TEXTURE_CUBE_MAP, E.GL_PROXY_TEXTURE_CUBE_MAP,
        E.GL_TEXTURE_RECTANGLE, E.GL_PROXY_TEXTURE_RECTANGLE, E.GL_TEXTURE_1D_ARRAY,
        E.GL_PROXY_TEXTURE_1D_ARRAY},
    3: {E.GL_TEXTURE_3D, E.GL_PROXY_TEXTURE_3D, E.GL_TEXTURE_2D_ARRAY, E.GL_PROXY_TEXTURE_2D_ARRAY},
}

#: glGetTexImage targets (``legal_getteximage_target``, non-DSA).
GETTEXIMAGE_TARGETS = {E.GL_TEXTURE_1D, E.GL_TEXTURE_2D, E.GL_TEXTURE_3D, E.GL_TEXTURE_1D_ARRAY,
                       E.GL_TEXTURE_2D_ARRAY, E.GL_TEXTURE_RECTANGLE, *CUBE_FACES}

#: glGetTexLevelParameter targets (``valid_tex_level_parameteriv_target``, non-DSA).
LEVELPARAM_TARGETS = (GETTEXIMAGE_TARGETS | set(PROXIES)) | {E.GL_TEXTURE_CUBE_MAP_ARRAY,
                                                             E.GL_PROXY_TEXTURE_CUBE_MAP_ARRAY}

#: glCopyTexImage targets (no proxies, no 3-D).
COPYTEXIMAGE_TARGETS = {
    1: {E.GL_TEXTURE_1D},
    2: {E.GL_TEXTURE_2D, E.GL_TEXTURE_RECTANGLE, E.GL_TEXTURE_1D_ARRAY, *CUBE_FACES},
}


def object_target(target: int) -> int:
    """The texture-object target behind a face or proxy target."""
    if target in CUBE_FACES:
        return E.GL_TEXTURE_CUBE_MAP
    return PROXIES.get(target, target)


def face_index(target: int) -> int:
    """0..5 for cube faces, 0 for everything else."""
    return target - E.GL_TEXTURE_CUBE_MAP_POSITIVE_X if target in CUBE_FACES else 0


def max_levels(ctx, target: int) -> int:
    """Number of mip levels a target allows (``_mesa_max_texture_levels``)."""
    base = object_target(target)
    if base in (E.GL_TEXTURE_RECTANGLE, E.GL_TEXTURE_BUFFER, E.GL_TEXTURE_2D_MULTISAMPLE,
                E.GL_TEXTURE_2D_MULTISAMPLE_ARRAY):
        return 1
    if base == E.GL_TEXTURE_3D:
        return ctx.limits.max_3d_texture_size.bit_length()
    if base in (E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_CUBE_MAP_ARRAY):
        return ctx.limits.max_cube_map_texture_size.bit_length()
    return ctx.limits.max_texture_size.bit_length()


def image_dims(target: int) -> int:
    """How many of (width, height, depth) shrink with the mip level."""
    base = object_target(target)
    return {E.GL_TEXTURE_1D: 1, E.GL_TEXTURE_1D_ARRAY: 1, E.GL_TEXTURE_3D: 3}.get(base, 2)


def legal_dimensions(ctx, target: int, level: int, width: int, height: int, depth: int,
                     border: int) -> bool:
    """``_mesa_legal_texture_dimensions``: are the sizes legal for the level?"""
    base = object_target(target)
    lim = ctx.limits
    b2 = 2 * border

    def fits(size, maximum):
        return b2 <= size <= b2 + (maximum >> level)

    if base == E.GL_TEXTURE_1D:
        return fits(width, lim.max_texture_size)
    if base == E.GL_TEXTURE_2D:
        return fits(width, lim.max_texture_size) and fits(height, lim.max_texture_size)
    if base == E.GL_TEXTURE_3D:
        return all(fits(s, lim.max_3d_texture_size) for s in (width, height, depth))
    if base == E.GL_TEXTURE_RECTANGLE:
        return (0 <= width <= lim.max_rectangle_texture_size and 0 <= height <= lim.max_rectangle_texture_size
                and level == 0)
    if base == E.GL_TEXTURE_CUBE_MAP:
        return (fits(width, lim.max_cube_map_texture_size) and fits(height, lim.max_cube_map_texture_size)
                and width == height)
    if base == E.GL_TEXTURE_1D_ARRAY:
        return fits(width, lim.max_texture_size) and 0 <= height <= lim.max_array_texture_layers
    if base == E.GL_TEXTURE_2D_ARRAY:
        return (fits(width, lim.max_texture_size) and fits(height, lim.max_texture_size)
                and 0 <= depth <= lim.max_array_texture_layers)
    return False


def level_size(target: int, level: int, width: int, height: int, depth: int) -> tuple[int, int, int]:
    """Size of ``level`` of a chain whose level 0 is (width, height, depth).

    Array layers do not shrink (``_mesa_next_mipmap_level_size``).
    """
    base = object_target(target)
    w = max(1, width >> level)
    h = height if base == E.GL_TEXTURE_1D_ARRAY else max(1, height >> level)
    d = depth if base in (E.GL_TEXTURE_2D_ARRAY, E.GL_TEXTURE_CUBE_MAP_ARRAY) else max(1, depth >> level)
    if base in (E.GL_TEXTURE_1D,):
        h = d = 1
    if base in (E.GL_TEXTURE_2D, E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_RECTANGLE, E.GL_TEXTURE_1D_ARRAY):
        d = 1
    return w, h, d


def max_chain_levels(target: int, width: int, height: int, depth: int) -> int:
    """``_mesa_get_tex_max_num_levels``: levels down to 1x1 for these sizes."""
    base = object_target(target)
    if base == E.GL_TEXTURE_RECTANGLE:
        return 1
    if base in (E.GL_TEXTURE_1D, E.GL_TEXTURE_1D_ARRAY, E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_CUBE_MAP_ARRAY):
        size = width  # cube maps are square: Mesa looks at the width alone
    elif base == E.GL_TEXTURE_3D:
        size = max(width, height, depth)
    else:
        size = max(width, height)
    return max(size, 1).bit_length()
