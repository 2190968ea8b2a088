"""glGenerateMipmap (and GL_GENERATE_MIPMAP) as Mesa 22.3 llvmpipe computes it.

``st_generate_mipmap`` (src/mesa/state_tracker/st_gen_mipmap.c) first tries
``util_gen_mipmap`` (src/gallium/auxiliary/util/u_gen_mipmap.c): level L is
a LINEAR, CLAMP_TO_EDGE blit of level L-1's stored texels, drawn by llvmpipe
like any quad, so the result is llvmpipe's own sampler and render-target
store (:mod:`.blitquad`, :mod:`.linear8`, :mod:`.linearf`, :mod:`.rtstore`).
Where llvmpipe cannot render to the format, util_gen_mipmap refuses and
Mesa's CPU box filter runs instead (:mod:`.boxmip`).

Paths per storage format (measured; see tests/test_mipgen_mesa.py):

* blit, 8-bit integer filter: unorm formats with every channel <= 8 bits
  (RGBA8, RGB8/RGBX8, RG8, R8, BGRA8, L8, A8, I8, L8A8, L4A4, B5G6R5,
  B5G5R5A1, B5G5R5X1, B4G4R4A4, B4G4R4X4, B2G3R3), and sRGB formats when
  GL_TEXTURE_SRGB_DECODE_EXT is GL_SKIP_DECODE_EXT.
* blit, float filter: unorm > 8 bits (RGBA16, R16, RG16, RGB16, L16..., RGB10_A2),
  snorm, half, float, R11F_G11F_B10F, SRGB8 / SRGB8_ALPHA8 (decoded,
  filtered in linear, re-encoded), depth components (Z16, Z24X8, Z32, Z32F).
* CPU box filter: SLUMINANCE8, SLUMINANCE8_ALPHA8, SR8, SRG8 (their codes
  are averaged without linearisation) and RGB9_E5.
* none: integer and depth-stencil / stencil formats.  Mesa's
  glGenerateMipmap raises GL_INVALID_OPERATION for them before any work
  (``_mesa_is_valid_generate_texture_mipmap_internalformat``);
  :func:`generate_mipmaps` raises ValueError.

Targets: 1D and 2D images, cube faces, and each layer of 1D / 2D / cube-map
arrays are filtered as 2D images (layers do not shrink); 3D levels are one
trilinear blit per destination slice (:func:`.blitquad.layer_coords_3d`).

Where the levels land is not decided here: a *mutable* GL_TEXTURE_1D_ARRAY
with more than one layer and an odd base width keeps its generated levels in
a stale resource (zeros on the blit path, levels written over each other on
the CPU path), which :mod:`pygl_soft.core.mipmap_mesa_bugs` models from the
texture's residency; the emulator's glGenerateMipmap asks for the plain chain
(``immutable=True``). The ``immutable=False`` zeros rule below serves the
conformance model's blit-path cases.
"""
from __future__ import annotations

import numpy as np

from ..core import enums as E
from . import boxmip, linear8, linearf
from .blitquad import layer_coords_3d, quad_coords
from .rtstore import codec_for

__all__ = ["generate_mipmaps", "mipmap_path"]

_LAYERED_2D = {E.GL_TEXTURE_1D, E.GL_TEXTURE_2D, E.GL_TEXTURE_2D_ARRAY, E.GL_TEXTURE_CUBE_MAP,
               E.GL_TEXTURE_CUBE_MAP_ARRAY, E.GL_TEXTURE_CUBE_MAP_POSITIVE_X,
               E.GL_TEXTURE_CUBE_MAP_NEGATIVE_X, E.GL_TEXTURE_CUBE_MAP_POSITIVE_Y,
               E.GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, E.GL_TEXTURE_CUBE_MAP_POSITIVE_Z,
               E.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z}
_CPU_SRGB = {"L8_SRGB", "L8A8_SRGB", "R8_SRGB", "R8G8_SRGB"}


def mipmap_path(fmt, srgb_decode: bool = True) -> str:
    """Which code Mesa runs for ``fmt``: 'aos', 'soa', 'cpu_ub', 'cpu_rgb9e5' or 'none'.

    Parameters
    ----------
    fmt : pygl_soft.formats.internal.InternalFormat
        The base level's format.
    srgb_decode : bool
        The texture's GL_TEXTURE_SRGB_DECODE_EXT is GL_DECODE_EXT (default).
    """
    if fmt.is_integer or fmt.kind in ("depth_stencil", "stencil"):
        return "none"
    if fmt.kind == "shared_exp":
        return "cpu_rgb9e5"
    if fmt.kind == "srgb" and srgb_decode and fmt.pipe in _CPU_SRGB:
        return "cpu_ub"
    return codec_for(fmt, srgb_decode).path


def _next_size(shape, volume: bool):
    d, h, w = shape[:3]
    return (max(1, d >> 1) if volume else d), max(1, h >> 1), max(1, w >> 1)


def _blit_level(codec, stored: np.ndarray, volume: bool) -> np.ndarray:
    d, h, w = _next_size(stored.shape, volume)
    s, t = quad_coords(w, h)
    r = layer_coords_3d(d, stored.shape[0]) if volume else None
    sampler = linear8 if codec.path == "aos" else linearf
    return codec.encode(sampler.filter_level(codec.decode(stored), s, t, r))


def generate_mipmaps(fmt, target: int, base: np.ndarray, levels: int, *,
                     srgb_decode: bool = True, immutable: bool = False) -> list:
    """Levels base+1 .. base+levels of a texture image, as Mesa generates them.

    Parameters
    ----------
    fmt : pygl_soft.formats.internal.InternalFormat
        The base level's format; ``base`` holds its stored texels.
    target : int
        GL_TEXTURE_1D, _2D, _3D, _1D_ARRAY, _2D_ARRAY, _CUBE_MAP_ARRAY, or a
        cube face (or GL_TEXTURE_CUBE_MAP for one face's image).
    base : numpy.ndarray
        (depth, height, width, channels) stored texels of the base level, in
        ``fmt``'s storage convention.  1D: (1, 1, w, c); 1D array: (1, layers,
        w, c); 2D array: (layers, h, w, c).
    levels : int
        How many levels to generate (>= 0); each must be smaller than the last.
    srgb_decode : bool, keyword-only
        False for GL_TEXTURE_SRGB_DECODE_EXT = GL_SKIP_DECODE_EXT (the
        texture's own sampler state): sRGB data is then filtered as unorm.
    immutable : bool, keyword-only
        The texture was made with glTexStorage* (only matters for the 1D
        array quirk described in the module docstring).

    Returns
    -------
    list of numpy.ndarray
        One (depth, height, width, channels) array per generated level, in
        ``fmt.dtype``.

    Raises
    ------
    ValueError
        For integer, stencil and depth-stencil formats (GL_INVALID_OPERATION
        in Mesa's validation), unknown targets, a base that does not match
        ``fmt``, or more levels than the base can shrink to.
    """
    path = mipmap_path(fmt, srgb_decode)
    if path == "none":
        raise ValueError(f"Mesa does not generate mipmaps for {fmt.pipe}: "
                         "glGenerateMipmap gives GL_INVALID_OPERATION")
    base = np.asarray(base)
    if base.ndim != 4 or base.shape[3] != fmt.channels:
        raise ValueError(f"base must be (depth, height, width, {fmt.channels}), got {base.shape}")
    if target == E.GL_TEXTURE_3D:
        volume, rows_are_layers = True, False
    elif target == E.GL_TEXTURE_1D_ARRAY:
        volume, rows_are_layers = False, True
    elif target in _LAYERED_2D:
        volume, rows_are_layers = False, False
    else:
        raise ValueError(f"no mipmaps for target {target:#x}")

    # A 1D array's layers are its rows: filter (layers, 1, w, c) images.
    current = base.reshape(-1, 1, base.shape[2], base.shape[3]) if rows_are_layers else base
    shrinkable = current.shape[1:3] if not volume else current.shape[:3]
    max_levels = int(np.floor(np.log2(max(shrinkable))))
    if not 0 <= levels <= max_levels:
        raise ValueError(f"{levels} levels requested, a {base.shape[:3]} base has {max_levels} below it")

    zeroed = (rows_are_layers and not immutable and base.shape[1] > 1 and base.shape[2] % 2 == 1
              and path in ("aos", "soa"))
    codec = codec_for(fmt, srgb_decode) if path in ("aos", "soa") else None
    out = []
    for _ in range(levels):
        if zeroed:
            current = np.zeros(_next_size(current.shape, volume) + (fmt.channels,), fmt.dtype)
        elif codec is not None:
            current = _blit_level(codec, current, volume)
        else:
            current = boxmip.box_level(current, "ub" if path == "cpu_ub" else "rgb9e5", volume)
        current = current.astype(fmt.dtype, copy=False)
        out.append(current.reshape(1, -1, current.shape[2], current.shape[3]) if rows_are_layers else current)
    return out
