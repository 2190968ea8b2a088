"""Texture completeness (GL 4.6 section 8.17) and its explanation in words.

Follows Mesa's ``_mesa_test_texture_completeness`` (``texobj.c``) and the
sampler-dependent rules of ``_mesa_is_texture_complete`` (``samplerobj.h``).
An incomplete texture samples as (0, 0, 0, 1).
"""
from __future__ import annotations

from dataclasses import dataclass

from . import enums as E
from . import targets as T

MIPMAP_FILTERS = {E.GL_NEAREST_MIPMAP_NEAREST, E.GL_NEAREST_MIPMAP_LINEAR, E.GL_LINEAR_MIPMAP_NEAREST,
                  E.GL_LINEAR_MIPMAP_LINEAR}
LINEAR_FILTERS = {E.GL_LINEAR, E.GL_LINEAR_MIPMAP_NEAREST, E.GL_NEAREST_MIPMAP_LINEAR,
                  E.GL_LINEAR_MIPMAP_LINEAR}

FILTER_NAMES = {
    E.GL_NEAREST: "GL_NEAREST", E.GL_LINEAR: "GL_LINEAR",
    E.GL_NEAREST_MIPMAP_NEAREST: "GL_NEAREST_MIPMAP_NEAREST",
    E.GL_NEAREST_MIPMAP_LINEAR: "GL_NEAREST_MIPMAP_LINEAR",
    E.GL_LINEAR_MIPMAP_NEAREST: "GL_LINEAR_MIPMAP_NEAREST",
    E.GL_LINEAR_MIPMAP_LINEAR: "GL_LINEAR_MIPMAP_LINEAR",
}


def enum_name(value: int) -> str:
    """The GL_* name of an enum value (first match), or its hex value."""
    from . import enums

    for key, val in vars(enums).items():
        if key.startswith("GL_") and val == value and not key.endswith(("_ARB", "_EXT")):
            return key
    return f"0x{value:04X}"


@dataclass(frozen=True)
class Completeness:
    """The verdict: complete or not, why, and the levels a draw may sample."""

    complete: bool
    reason: str
    base_level: int = 0
    last_level: int = 0


def check(tex, sampler) -> Completeness:
    """Decide whether ``tex`` is complete when sampled with ``sampler``.

    Parameters
    ----------
    tex : TextureObject
    sampler : SamplerState
        The effective sampling state (a bound sampler object's, or the
        texture's own).
    """
    base = tex.base_level
    if base > tex.max_level:
        return Completeness(False, f"GL_TEXTURE_BASE_LEVEL ({base}) is greater than GL_TEXTURE_MAX_LEVEL ({tex.max_level})")
    if base >= len(tex.images[0]):
        return Completeness(False, f"GL_TEXTURE_BASE_LEVEL ({base}) is beyond the last possible level")
    faces = range(len(tex.images))
    first = tex.images[0][base]
    if first is None or first.width * first.height * first.depth == 0:
        return Completeness(False, f"level {base} (the base level) has no image" if first is None
                            else f"level {base} (the base level) has zero size")
    if tex.target == E.GL_TEXTURE_CUBE_MAP:
        if first.width != first.height:
            return Completeness(False, "cube map base images must be square")
        for face in faces:
            img = tex.images[face][base]
            if img is None or (img.width, img.height) != (first.width, first.height) \
                    or img.internal_format != first.internal_format:
                return Completeness(False, f"cube face {enum_name(E.GL_TEXTURE_CUBE_MAP_POSITIVE_X + face)} "
                                    f"is missing or differs from the others at level {base}")
    if first.fmt.is_integer and (sampler.min_filter in LINEAR_FILTERS or sampler.mag_filter == E.GL_LINEAR):
        return Completeness(False, "an integer texture must use NEAREST filters (no filtering of integers)")
    last = base
    if sampler.min_filter in MIPMAP_FILTERS:
        size_dims = T.image_dims(tex.target)
        sizes = (first.width, first.height, first.depth)[:size_dims]
        last = min(base + max(sizes).bit_length() - 1, tex.max_level)
        if tex.immutable_format:
            last = min(last, tex.immutable_levels - 1)
        for level in range(base + 1, last + 1):
            expect = T.level_size(tex.target, level - base, first.width, first.height, first.depth)
            for face in faces:
                img = tex.images[face][level] if level < len(tex.images[face]) else None
                where = f"level {level}" + (f" of face {face}" if len(tex.images) > 1 else "")
                if img is None:
                    return Completeness(False, f"the min filter {FILTER_NAMES[sampler.min_filter]} uses mipmaps, "
                                        f"but {where} is missing (levels {base}..{last} are needed)")
                if (img.width, img.height, img.depth) != expect:
                    return Completeness(False, f"{where} is {img.width}x{img.height}x{img.depth}, "
                                        f"expected {expect[0]}x{expect[1]}x{expect[2]}")
                if img.internal_format != first.internal_format:
                    return Completeness(False, f"{where} has internal format {enum_name(img.internal_format)}, "
                                        f"unlike the base level's {enum_name(first.internal_format)}")
    return Completeness(True, "complete", base, last)


def explain(ctx, target_or_name: int) -> str:
    """Describe in words what a texture will sample, or why it is incomplete."""
    from .samplers import effective_sampler
    from .texobj import TEXTURE_TARGETS

    value = int(target_or_name)
    if value in TEXTURE_TARGETS:
        tex = ctx.bound_texture(value)
        unit = ctx.active_unit
        what = f"the texture bound to {enum_name(value)} on unit {unit} (name {tex.name})"
    else:
        tex = ctx.textures.get(value)
        if tex is None:
            return f"{value} is not a texture name"
        if tex.target is None:
            return f"texture {value} was generated but never bound, so it has no target yet"
        unit = ctx.active_unit
        what = f"texture {value} ({enum_name(tex.target)})"
    sampler = effective_sampler(ctx, unit, tex) if ctx.units[unit].bound.get(tex.target) is tex else tex.sampler
    verdict = check(tex, sampler)
    if not verdict.complete:
        return f"{what} is incomplete and samples as (0, 0, 0, 1): {verdict.reason}."
    img = tex.images[0][verdict.base_level]
    size = "x".join(str(s) for s in (img.width, img.height, img.depth)[:T.image_dims(tex.target)])
    levels = (f"level {verdict.base_level}" if verdict.last_level == verdict.base_level
              else f"levels {verdict.base_level}..{verdict.last_level}")
    return (f"{what} is complete: it samples {levels} of a {size} {enum_name(img.internal_format)} image "
            f"with min filter {FILTER_NAMES[sampler.min_filter]} and mag filter "
            f"{FILTER_NAMES[sampler.mag_filter]}, wrap S/T/R {enum_name(sampler.wrap_s)}/"
            f"{enum_name(sampler.wrap_t)}/{enum_name(sampler.wrap_r)}.")
