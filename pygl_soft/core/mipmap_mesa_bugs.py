"""Where glGenerateMipmap's levels land in Mesa 22.3, stale 1-D array levels included.

``st_generate_mipmap`` (src/mesa/state_tracker/st_gen_mipmap.c) prepares the
missing levels, finalizes the texture (``st_finalize_texture``) and then
either renders the levels into the object's resource ``stObj->pt``
(``util_gen_mipmap``, the *blit* path) or, for formats llvmpipe cannot render
to, runs core Mesa's CPU box filter (``_mesa_generate_mipmap``,
src/mesa/main/mipmap.c), which writes each level through
``st_MapTextureImage`` of the level's *image*.

The two differ when a level's image does not live in ``stObj->pt``:
``st_texture_image_map`` then maps level 0 of the image's own resource.

Mesa 22.3 bug (measured, tests/test_mipgen_mesa.py): for a GL_TEXTURE_1D_ARRAY,
``st_finalize_texture`` pulls a level > 0 image into the object's resource
only if ``stImage->Depth == ptLayers``; a 1-D array image's depth is 1, so
with several layers its levels are never pulled in (``residency.finalize``
follows that test, :func:`pygl_soft.core.residency._fits_level`).  They stay where
``_mesa_prepare_mipmap_levels`` put them.  For a mutable 1-D array whose
level 0 was allocated without a mip chain (``allocate_full_mipmap`` false:
default MIN_FILTER, MAX_LEVEL unset) and whose width is odd, that is a stale
resource: level 1's image fails ``guess_and_alloc_texture``'s compatibility
test (it minifies the layer count), so the guess comes from level 1 alone,
width ``2 * (w >> 1) = w - 1``; finalize then replaces the object's resource
with a ``w``-wide one, and every level > 0 image keeps the old one, all of
them mapped at its level 0.  (Even widths guess right and the old resource
is kept as the object's; one layer passes the depth test.)  So:

* blit path: the levels are rendered into the new resource; the images show
  the stale resource's contents (zeros: it was never written).
* CPU path: level ``L`` is written at x = 0 .. w_L - 1 of the same stale rows
  as every other level, so level ``L``'s texel ``x`` reads as the texel ``x``
  of the smallest level still that wide: for 13 texels, level 1 reads
  ``[L3[0], L2[1], L2[2], L1[3], L1[4], L1[5]]``.  Each level is still
  filtered from the correct previous one: the box filter reads texels
  2i, 2i+1 before it writes texel i of the same row.
"""
from __future__ import annotations

import numpy as np

from . import enums as E

__all__ = ["uses_cpu_fallback", "store_level", "stale_1d_array_readback"]

# Formats util_gen_mipmap refuses on llvmpipe, so that st_generate_mipmap
# falls back to _mesa_generate_mipmap: sRGB formats with fewer than three
# channels are not llvmpipe render targets (their linear twins are, which
# GL_SKIP_DECODE_EXT selects), nor is the shared-exponent RGB9E5.
_CPU_SRGB_PIPES = frozenset({"L8_SRGB", "L8A8_SRGB", "R8_SRGB", "R8G8_SRGB"})


def uses_cpu_fallback(fmt, srgb_decode: bool = True) -> bool:
    """Does Mesa generate ``fmt``'s mipmaps on the CPU (``_mesa_generate_mipmap``)?

    Parameters
    ----------
    fmt : pygl_soft.formats.internal.InternalFormat
        The base level's storage format.
    srgb_decode : bool
        GL_TEXTURE_SRGB_DECODE_EXT is GL_DECODE_EXT (GL_SKIP_DECODE_EXT makes
        ``st_generate_mipmap`` use the linear twin, which llvmpipe renders).

    Returns
    -------
    bool
        True for the CPU box filter, False for the blit (rendering) path.
    """
    if fmt.kind == "shared_exp":
        return True
    return fmt.kind == "srgb" and srgb_decode and fmt.pipe in _CPU_SRGB_PIPES




def store_level(tex, img, data: np.ndarray, cpu: bool) -> None:
    """Store one generated level as Mesa's path for it does.

    Parameters
    ----------
    tex : TextureObject
        The texture being generated.
    img : TextureImage
        The level's image (its ``resource`` as Mesa leaves it).
    data : numpy.ndarray
        The filtered level, (depth, height, width, channels).
    cpu : bool
        True for ``_mesa_generate_mipmap``: written through the image's map
        (level 0 of a resource that is not the object's).  False for
        ``util_gen_mipmap``: rendered into the object's resource at the
        image's level, whatever resource the image itself lives in.
    """
    if cpu or img.resource is tex.resource:
        img.data[...] = data
        return
    res = tex.resource
    if res is None or img.level > res.last_level:
        return
    level = res.levels[img.level]
    if tex.target == E.GL_TEXTURE_CUBE_MAP:
        level = level[img.face:img.face + 1]
    d, h, w = data.shape[:3]
    if level.shape[:3] == (d, h, w):
        level[...] = data


def stale_1d_array_readback(levels: list) -> list:
    """What glGetTexImage returns for CPU-generated levels that share stale rows.

    Parameters
    ----------
    levels : list of numpy.ndarray
        The correctly filtered levels base+1, base+2, ... of a 1-D array,
        each (1, layers, width, channels), as generated in that order.

    Returns
    -------
    list of numpy.ndarray
        The same levels after every one was written at x = 0 of the same
        rows (level 0 of the stale resource): texel x of a level shows the
        last-written level that reaches x.
    """
    if not levels:
        return []
    first = levels[0]
    rows = np.zeros(first.shape[:2] + (max(lv.shape[2] for lv in levels),) + first.shape[3:], first.dtype)
    for lv in levels:
        rows[:, :, :lv.shape[2]] = lv
    return [rows[:, :, :lv.shape[2]].copy() for lv in levels]

