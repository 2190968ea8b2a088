"""Where texels live: gallium resources as Mesa's state tracker allocates them.

GL keeps one image per (face, level); Mesa's state tracker stores images in
gallium *resources* (``st_cb_texture.c``): the texture object owns one
resource (``stObj->pt``) sized from a guess of the base level, and an image
that does not fit it gets a private single-level resource. This is
invisible while a texture is consistent, but not when it is not: an image
whose resource was the object's but no longer is, is read and written at
level 0 of its resource (``st_texture_image_map``). So after an incompatible
level-0 upload, glGetTexImage of an earlier level > 0 image returns zeros on
Mesa 22.3 (measured; ``tests/test_residency.py``). Modelling the bookkeeping
makes pygl_soft return the same bytes.

Followed: ``st_AllocTextureImageBuffer``, ``guess_and_alloc_texture``,
``guess_base_level_size``, ``allocate_full_mipmap``, ``st_texture_match_image``,
``st_texture_image_map`` and ``st_finalize_texture``.
"""
from __future__ import annotations

import numpy as np

from . import enums as E

_NO_MIPMAPS = {E.GL_TEXTURE_RECTANGLE, E.GL_TEXTURE_BUFFER, E.GL_TEXTURE_2D_MULTISAMPLE,
               E.GL_TEXTURE_2D_MULTISAMPLE_ARRAY}
_CUBES = (E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_CUBE_MAP_ARRAY)


def storage_key(fmt):
    """The gallium format an image is stored in (what Mesa compares)."""
    return getattr(fmt, "pipe", fmt)


def minify(size: int, level: int) -> int:
    """``u_minify``."""
    return max(1, size >> level)


def pipe_dims(target: int, w: int, h: int, d: int) -> tuple[int, int, int, int]:
    """``st_gl_texture_dims_to_pipe_dims``: (width, height, depth, layers)."""
    if target == E.GL_TEXTURE_1D_ARRAY:
        return w, 1, 1, h
    if target == E.GL_TEXTURE_CUBE_MAP:
        return w, h, 1, 6
    if target in (E.GL_TEXTURE_2D_ARRAY, E.GL_TEXTURE_CUBE_MAP_ARRAY):
        return w, h, 1, d
    return w, h, d, 1


def max_levels(target: int, w: int, h: int, d: int) -> int:
    """``_mesa_get_tex_max_num_levels`` for a level-0 size."""
    if target in _NO_MIPMAPS:
        return 1
    if target in (E.GL_TEXTURE_1D, E.GL_TEXTURE_1D_ARRAY, *_CUBES):
        size = w
    elif target == E.GL_TEXTURE_3D:
        size = max(w, h, d)
    else:
        size = max(w, h)
    return max(size, 1).bit_length()


class Resource:
    """A gallium texture resource: every level of every layer, zero-filled.

    ``levels[i]`` has the image layout (Z, H, W, channels): Z is the depth of
    a 3-D level or the layer count (6 for a cube map); a 1-D array keeps its
    layers in H.
    """

    def __init__(self, target, fmt, width0, height0, depth0, layers, last_level):
        self.target, self.fmt, self.key = target, fmt, storage_key(fmt)
        self.width0, self.height0, self.depth0, self.layers = width0, height0, depth0, layers
        self.last_level = last_level
        self.levels = []
        for level in range(last_level + 1):
            w, h, d = (minify(s, level) for s in (width0, height0, depth0))
            shape = (1, layers, w) if target == E.GL_TEXTURE_1D_ARRAY else (d if layers == 1 else layers, h, w)
            self.levels.append(np.zeros(shape + (fmt.channels,), dtype=fmt.dtype))

    def level_size(self, level: int) -> tuple[int, int, int]:
        """(width, height, depth) of an image at ``level``, in GL terms."""
        w, h, d = (minify(s, level) for s in (self.width0, self.height0, self.depth0))
        if self.target == E.GL_TEXTURE_1D_ARRAY:
            return w, self.layers, 1
        if self.target == E.GL_TEXTURE_CUBE_MAP:
            return w, h, 1
        return (w, h, self.layers) if self.layers > 1 else (w, h, d)


def matches(res, image) -> bool:
    """``st_texture_match_image``: can ``image`` live at its level in ``res``?"""
    if res is None or image.border or res.key != storage_key(image.fmt):
        return False
    w, h, d, layers = pipe_dims(res.target, image.width, image.height, image.depth)
    lvl = image.level
    return (w == minify(res.width0, lvl) and h == minify(res.height0, lvl) and d == minify(res.depth0, lvl)
            and layers == res.layers and lvl <= res.last_level)


def _guess_base_size(target, w, h, d, level):
    """``guess_base_level_size``: the level-0 size an image of ``level`` suggests."""
    if level > 0:
        if target in (E.GL_TEXTURE_1D, E.GL_TEXTURE_1D_ARRAY):
            w <<= level
        elif target in (E.GL_TEXTURE_2D, E.GL_TEXTURE_2D_ARRAY):
            if w == 1 or h == 1:
                return None
            w, h = w << level, h << level
        elif target in _CUBES:
            w, h = w << level, h << level
        elif target == E.GL_TEXTURE_3D:
            if w == 1 or h == 1 or d == 1:
                return None
            w, h, d = w << level, h << level, d << level
    return w, h, d


def _full_mipmap(tex, image) -> bool:
    """``allocate_full_mipmap``: will this texture likely get a mip chain?"""
    if tex.target in _NO_MIPMAPS:
        return False
    if image.level > 0 or tex.generate_mipmap:
        return True
    if tex.max_level < 15 and tex.max_level - tex.base_level > 0:
        return True
    if image.fmt.base_format in (E.GL_DEPTH_COMPONENT, E.GL_DEPTH_STENCIL):
        return False
    if tex.base_level == 0 and tex.max_level == 0:
        return False
    if tex.sampler.min_filter in (E.GL_NEAREST, E.GL_LINEAR, E.GL_NEAREST_MIPMAP_LINEAR):
        return False
    return tex.target != E.GL_TEXTURE_3D


def _guess_and_alloc(tex, image, full=None):
    """``guess_and_alloc_texture``: a new object resource, or None if no guess."""
    size = None
    first = tex.image(0, tex.base_level)
    if first is not None and first.width and first.height and first.depth:
        size = _guess_base_size(tex.target, first.width, first.height, first.depth, first.level)
        if size is not None and (image.width, image.height, image.depth) != tuple(
                minify(s, image.level) for s in size):
            size = None
    if size is None:
        size = _guess_base_size(tex.target, image.width, image.height, image.depth, image.level)
    if size is None:
        return None
    full = _full_mipmap(tex, image) if full is None else full
    last = max_levels(tex.target, *size) - 1 if full else 0
    return Resource(tex.target, image.fmt, *pipe_dims(tex.target, *size), last)


def allocate(tex, image, full=None) -> None:
    """``st_AllocTextureImageBuffer``: give a newly specified image its storage.

    ``full`` overrides ``allocate_full_mipmap`` (mipmap generation forces it).
    """
    image.resource = None
    if image.width * image.height * image.depth == 0:
        return
    res = tex.resource
    if res is None or res.last_level == 0 or image.level == 0:
        if matches(res, image):
            image.resource = res
            return
        tex.resource = _guess_and_alloc(tex, image, full)
    if matches(tex.resource, image):
        image.resource = tex.resource
    else:
        image.resource = Resource(tex.target, image.fmt,
                                  *pipe_dims(tex.target, image.width, image.height, image.depth), 0)


def _face_slice(tex, array, face):
    return array[face:face + 1] if tex.target == E.GL_TEXTURE_CUBE_MAP else array


def view(tex, image) -> np.ndarray:
    """The texels of ``image`` as Mesa maps them (``st_texture_image_map``).

    An image whose resource is not the object's is addressed at level 0 of
    its resource, whichever level the image is.
    """
    res = image.resource
    if res is None:
        return np.zeros((image.depth, image.height, image.width, image.fmt.channels), image.fmt.dtype)
    data = _face_slice(tex, res.levels[image.level if res is tex.resource else 0], image.face)
    return data[:image.depth, :image.height, :image.width]


def _fits_level(tex, img, res, level: int) -> bool:
    """``st_finalize_texture``'s test for pulling a level > 0 image into ``res``.

    The image must have the resource's size at its level, and its depth must
    be the resource's layer count for every target but 3-D and cube maps
    (``depth = ptLayers``). A 1-D array image's depth is 1, so with more than
    one layer its level > 0 images are never pulled in (Mesa 22.3; measured:
    tests/test_mipgen_mesa.py ``test_emulator_1d_array_levels``).
    """
    if (img.width, img.height, img.depth) != res.level_size(level):
        return False
    return tex.target != E.GL_TEXTURE_1D_ARRAY or res.layers == img.depth


def finalize(tex, last_level: int) -> None:
    """``st_finalize_texture`` for levels base..``last_level``: gather images into one resource.

    Runs before mipmap generation (and, with the sampler, before drawing).
    """
    if tex.immutable_format:
        return
    first = tex.image(0, tex.base_level)
    if first is None or first.resource is None:
        return
    if first.resource is not tex.resource and (
            tex.resource is None or first.resource.last_level >= tex.resource.last_level):
        tex.resource = first.resource
    w, h, d, layers = pipe_dims(tex.target, first.width, first.height, first.depth)
    res, lvl = tex.resource, first.level
    if res is not None and (minify(res.width0, lvl), minify(res.height0, lvl), minify(res.depth0, lvl)) == (w, h, d):
        w0, h0, d0 = res.width0, res.height0, res.depth0
    else:
        w0, h0, d0 = (s << lvl if s > 1 else 1 for s in (w, h, d))
        if (w0, h0, d0) == (1, 1, 1):
            w0 <<= lvl
            if tex.target in _CUBES:
                h0 = w0
    if res is not None and (res.key != storage_key(first.fmt) or res.last_level < last_level
                            or (res.width0, res.height0, res.depth0, res.layers) != (w0, h0, d0, layers)):
        res = None
    if res is None:
        res = Resource(tex.target, first.fmt, w0, h0, d0, layers, last_level)
    tex.resource = res
    for face in range(len(tex.images)):
        for level in range(tex.base_level, last_level + 1):
            img = tex.image(face, level)
            if img is None or img.resource is res:
                continue
            if level == 0 or _fits_level(tex, img, res, level):
                # copy_image_data_to_texture: from level 0 of a single-level
                # resource, else from the image's own level.
                if img.resource is not None:
                    src_level = 0 if img.resource.last_level == 0 else level
                    src = _face_slice(tex, img.resource.levels[src_level], face)
                    dst = _face_slice(tex, res.levels[level], face)
                    z, y, x = (min(a, b) for a, b in zip(src.shape[:3], dst.shape[:3]))
                    dst[:z, :y, :x] = src[:z, :y, :x]
                img.resource = res
