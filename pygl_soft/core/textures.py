"""Texture object names, binding and units (Mesa ``src/mesa/main/texobj.c``,
``texstate.c``)."""
from __future__ import annotations

import numpy as np

from . import enums as E
from .entry import entry
from .errors import invalid_enum, invalid_operation, invalid_value
from .texobj import TEXTURE_TARGETS, TextureObject

__all__ = ["glGenTextures", "glBindTexture", "glDeleteTextures", "glIsTexture", "glActiveTexture"]


def as_names(values, what: str) -> list[int]:
    """Turn a name, a sequence or an array of names into a list of ints."""
    array = np.asarray(values)
    if array.ndim == 0:
        array = array.reshape(1)
    if array.size and not np.issubdtype(array.dtype, np.integer):
        raise TypeError(f"{what}: object names must be integers, got {array.dtype}")
    return [int(v) & 0xFFFFFFFF for v in array.ravel()]


def gen_names(table, n, what: str):
    """Reserve names for glGen*, returned as PyOpenGL 3.1.10 returns them.

    One name comes back as a ``numpy.uint32`` scalar, other counts as a
    uint32 array (``n == 0`` gives an empty one); PyOpenGL raises ValueError
    for ``n < 0`` before reaching GL, so the GL error cannot be reached.

    Returns
    -------
    names : list of int
    result : numpy.uint32 or numpy.ndarray
    """
    n = int(n)
    if n < 0:
        raise ValueError(f"glGen{what}: negative dimensions are not allowed")
    names = table.allocate(n)
    return names, (np.uint32(names[0]) if n == 1 else np.array(names, dtype=np.uint32))


@entry()
def glGenTextures(ctx, n):
    """Reserve ``n`` texture names; the objects get a target at first bind."""
    names, result = gen_names(ctx.textures, n, "Textures")
    for name in names:
        ctx.textures.insert(name, TextureObject(name))
    return result


@entry()
def glBindTexture(ctx, target, texture):
    """Bind ``texture`` to ``target`` on the active unit (GL 4.6 section 8.1).

    A name bound before to another target gives GL_INVALID_OPERATION; an
    unused name creates the object (compatibility profile).
    """
    target, texture = int(target), int(texture)
    if target not in TEXTURE_TARGETS:
        raise invalid_enum(f"glBindTexture(target = 0x{target:04X})")
    unit = ctx.units[ctx.active_unit]
    if texture == 0:
        unit.bound.pop(target, None)
        return
    tex = ctx.textures.get(texture)
    if tex is not None and tex.target is not None and tex.target != target:
        raise invalid_operation("glBindTexture(wrong dimensionality)")
    if tex is None:
        tex = TextureObject(texture)
        ctx.textures.insert(texture, tex)
    if tex.target is None:
        tex.set_target(target)
    unit.bound[target] = tex


@entry()
def glDeleteTextures(ctx, *args):
    """Delete textures; accepts ``(names)`` as PyOpenGL does, or ``(n, names)``.

    Deleted objects are unbound from every unit (their targets revert to the
    default object 0); names 0 and unknown names are ignored silently.
    """
    if len(args) == 2:
        n, names = int(args[0]), as_names(args[1], "glDeleteTextures")
        if n < 0:
            raise invalid_value("glDeleteTextures(n < 0)")
        names = names[:n]
    elif len(args) == 1:
        names = as_names(args[0], "glDeleteTextures")
    else:
        raise TypeError("glDeleteTextures(textures) or glDeleteTextures(n, textures)")
    for name in names:
        tex = ctx.textures.get(name) if name else None
        if tex is None:
            continue
        for unit in ctx.units:
            if unit.bound.get(tex.target) is tex:
                del unit.bound[tex.target]
        ctx.on_texture_deleted(tex)
        ctx.textures.remove(name)


@entry(default=E.GL_FALSE)
def glIsTexture(ctx, texture):
    """True for a name that names a texture that has been bound at least once."""
    tex = ctx.textures.get(int(texture)) if int(texture) else None
    return E.GL_TRUE if tex is not None and tex.target is not None else E.GL_FALSE


@entry()
def glActiveTexture(ctx, texture):
    """Select the active texture unit (``GL_TEXTURE0 + i``).

    Mesa allows ``i < max(MAX_COMBINED_TEXTURE_IMAGE_UNITS,
    MAX_TEXTURE_COORDS)`` and gives GL_INVALID_ENUM otherwise
    (``active_texture`` in texstate.c).
    """
    unit = int(texture) - E.GL_TEXTURE0
    limit = max(ctx.limits.max_combined_texture_image_units, ctx.limits.max_texture_coords)
    if not 0 <= unit < limit:
        raise invalid_enum(f"glActiveTexture(texture=0x{int(texture):X})")
    ctx.active_unit = unit
