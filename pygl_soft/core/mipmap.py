"""glGenerateMipmap and legacy automatic mipmap generation (GL_GENERATE_MIPMAP).

Validation follows Mesa's ``genmipmap.c`` (``_mesa_GenerateMipmap``,
``generate_texture_mipmap``) and the level range ``st_generate_mipmap``
(``state_tracker/st_gen_mipmap.c``) computes; the texels come from the
device (``ctx.device.generate_mipmaps``), which filters as llvmpipe does,
and land where Mesa's blit or CPU path puts them (:mod:`.mipmap_mesa_bugs`:
a mutable 1-D array's stale levels read as zeros or scrambled).
"""
from __future__ import annotations

from . import enums as E
from . import mipmap_mesa_bugs as bugs
from . import targets as T
from .entry import entry
from .errors import invalid_enum, invalid_operation
from .texobj import TextureImage

__all__ = ["glGenerateMipmap"]

_TARGETS = {E.GL_TEXTURE_1D, E.GL_TEXTURE_2D, E.GL_TEXTURE_3D, E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_1D_ARRAY,
            E.GL_TEXTURE_2D_ARRAY, E.GL_TEXTURE_CUBE_MAP_ARRAY}


def _cube_complete(tex) -> bool:
    """``_mesa_cube_complete``: six square base images of one size and format."""
    base = tex.base_level
    if not 0 <= base < len(tex.images[0]):
        return False
    first = tex.images[0][base]
    if first is None or first.width == 0 or first.width != first.height:
        return False
    return all(img is not None and (img.width, img.height) == (first.width, first.height)
               and img.internal_format == first.internal_format
               for img in (tex.images[f][base] for f in range(6)))


def generate(ctx, tex, faces) -> None:
    """Build levels base+1..last of ``faces`` from the base level (``st_generate_mipmap``).

    As Mesa does: the missing levels get images (``_mesa_prepare_mipmap_levels``,
    allocated as for a full chain), the texture is finalized so that every
    level lives in the object's resource (except the 1-D array levels Mesa's
    finalize leaves out), and the device filters level after level into it.
    A texture with no resource of its own generates nothing.
    """
    from . import residency

    base = tex.base_level
    if tex.resource is None:
        return
    for face in faces:
        src = tex.images[face][base]
        if src is None or src.width * src.height * src.depth == 0:
            continue
        last = min(base + T.max_chain_levels(tex.target, src.width, src.height, src.depth) - 1, tex.max_level,
                   len(tex.images[face]) - 1)
        if tex.immutable_format:
            last = min(last, tex.immutable_levels - 1)
        if last <= base:
            continue
        for level in range(base + 1, last + 1):
            w, h, d = T.level_size(tex.target, level - base, src.width, src.height, src.depth)
            img = tex.images[face][level]
            if img is None or (img.width, img.height, img.depth, img.border, img.fmt) != (w, h, d, 0, src.fmt):
                img = TextureImage(w, h, d, 0, src.internal_format, src.fmt, level, face, tex)
                tex.images[face][level] = img
                residency.allocate(tex, img, full=True)
        residency.finalize(tex, last)  # (a mutable 1-D array's level > 0 images may stay outside: stale)
        srgb_decode = tex.sampler.srgb_decode != E.GL_SKIP_DECODE_EXT
        # The device filters the chain; where each level lands (the stale
        # 1-D array levels above) is decided here from the residency, so the
        # device is asked for the plain chain (immutable=True: no quirk).
        levels = ctx.device.generate_mipmaps(src.fmt, tex.target, src.data, last - base,
                                             srgb_decode=srgb_decode, immutable=True)
        cpu = bugs.uses_cpu_fallback(src.fmt, srgb_decode)
        for offset, data in enumerate(levels, start=1):
            img = tex.images[face][base + offset]
            # in order: the CPU path's levels may share memory (mipmap_mesa_bugs)
            bugs.store_level(tex, img, data, cpu)
        ctx.on_texture_changed(tex, face, None)


def _unmipmappable(fmt) -> bool:
    """Integer (RGB10_A2UI too), depth-stencil and stencil formats refuse
    mipmap generation; depth-only formats generate (measured)."""
    return fmt.is_integer or fmt.base_format in (E.GL_DEPTH_STENCIL, E.GL_STENCIL_INDEX)


@entry()
def glGenerateMipmap(ctx, target):
    """Generate the mip chain of the texture bound to ``target`` from its base level."""
    target = int(target)
    if target not in _TARGETS:
        raise invalid_enum(f"glGenerateMipmap(target=0x{target:04X})")
    tex = ctx.bound_texture(target)
    if tex.base_level >= tex.max_level:
        return
    if target == E.GL_TEXTURE_CUBE_MAP and not _cube_complete(tex):
        raise invalid_operation("glGenerateMipmap(incomplete cube map)")
    src = tex.image(0, tex.base_level)
    if src is None:
        raise invalid_operation("glGenerateMipmap(zero size base image)")
    if _unmipmappable(src.fmt):
        raise invalid_operation("glGenerateMipmap(invalid internal format)")
    generate(ctx, tex, range(len(tex.images)))


def auto_generate(ctx, tex, target: int, level: int) -> None:
    """GL_GENERATE_MIPMAP: regenerate after the base level changed (``check_gen_mipmap``)."""
    if tex.generate_mipmap and level == tex.base_level and level < tex.max_level:
        generate(ctx, tex, [T.face_index(target)])
