"""Fragment stage: texture unit lookup, sampling, colour store.

* A fixed-function unit samples when one of its enabled targets holds a
  complete texture; the first complete one in the order CUBE_MAP, 3D,
  RECTANGLE, 2D, 1D is used; with none complete the unit is skipped
  (``update_ff_texture_state``, ``main/texstate.c``).
* Texture coordinates reach the sampler divided by q: ``c * fl(1/q)``
  (``tex->projector``, lowered to a reciprocal and a multiply; an exact
  no-op when q is 1).
* Sampling goes through the sampler's plan
  (:func:`pygl_soft.soft.sampler.plan_for`): ``texture()`` with the LOD of
  each 2x2 quad, the unit's GL_TEXTURE_LOD_BIAS added.
* Store to RGBA8: ``round_half_even(fl(clamp(x, 0, 1) * 255))``, NaN to 0
  (the shared notes: 22,813 values, 100%).
"""
from __future__ import annotations

import numpy as np

from ..core import enums as E
from ..core.completeness import check
from ..core.samplers import effective_sampler
from ..soft.sampler import SamplerParams, plan_for

F32 = np.float32

__all__ = ["unit_texture", "sampler_inputs", "sample_unit", "to_unorm8", "TARGET_NAMES"]

_PRECEDENCE = (E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_3D, E.GL_TEXTURE_RECTANGLE, E.GL_TEXTURE_2D, E.GL_TEXTURE_1D)

#: GL target -> (sampler target name, coordinates used)
TARGET_NAMES = {E.GL_TEXTURE_1D: ("1D", 1), E.GL_TEXTURE_2D: ("2D", 2), E.GL_TEXTURE_3D: ("3D", 3),
                E.GL_TEXTURE_RECTANGLE: ("RECT", 2)}


def unit_texture(ctx, unit: int):
    """(target, texture, sampler state, completeness) the unit samples, or None (unit off)."""
    enabled = ctx.ff.texture_enables.get(unit, ())
    for target in _PRECEDENCE:
        if target not in enabled:
            continue
        tex = ctx.bound_texture(target, unit)
        state = effective_sampler(ctx, unit, tex)
        verdict = check(tex, state) if tex.target is not None and tex.images else None
        if verdict is not None and verdict.complete:
            return target, tex, state, verdict
    return None


def _level_data(img, target):
    data = img.data  # (depth, height, width, channels)
    if target == E.GL_TEXTURE_1D:
        return np.ascontiguousarray(data[0, 0])
    if target == E.GL_TEXTURE_3D:
        return np.ascontiguousarray(data)
    return np.ascontiguousarray(data[0])


def sampler_inputs(target, tex, state, verdict):
    """(levels, SamplerParams) for the sampler: stored texels of every level up to the last sampled."""
    levels = []
    base = tex.images[0][verdict.base_level]
    for level in range(verdict.last_level + 1):
        img = tex.images[0][level]
        if img is None:
            # below the base level nothing is sampled; keep the list indexable with the base's layout
            img = base
        levels.append(_level_data(img, target))
    params = SamplerParams(min_filter=state.min_filter, mag_filter=state.mag_filter, wrap_s=state.wrap_s,
                           wrap_t=state.wrap_t, border_color=tuple(float(v) for v in state.border_color),
                           min_lod=float(state.min_lod), max_lod=float(state.max_lod),
                           lod_bias=float(state.lod_bias), base_level=int(verdict.base_level),
                           max_level=int(verdict.last_level))
    return levels, params


def sample_unit(target, tex, state, verdict, coords: np.ndarray, width: int, unit_bias: float = 0.0):
    """(N, 4) float32 texels for fragments laid out in rows of ``width`` (whole 2x2 quads).

    ``coords`` are the projected (s, t, r); the target keeps the ones it uses.
    """
    if target not in TARGET_NAMES:
        raise NotImplementedError(f"fixed-function texturing of target 0x{target:04X} is not implemented yet")
    if state.compare_mode == E.GL_COMPARE_REF_TO_TEXTURE:
        raise NotImplementedError("fixed-function shadow comparison is not implemented yet")
    name, dims = TARGET_NAMES[target]
    fmt = tex.images[0][verdict.base_level].fmt
    levels, params = sampler_inputs(target, tex, state, verdict)
    depth_mode = tex.depth_texture_mode if fmt.is_depth else None
    plan = plan_for(name, fmt, params, wrap_r=state.wrap_r, swizzle=tex.swizzle, depth_mode=depth_mode,
                    max_anisotropy=float(state.max_anisotropy))
    out = plan.sample(levels, np.ascontiguousarray(coords[:, :dims], F32), width=width,
                      unit_bias=float(unit_bias))
    if out.dtype != F32:
        raise NotImplementedError("fixed-function texturing of integer textures is undefined")
    return out


def to_unorm8(c: np.ndarray) -> np.ndarray:
    """float32 colours -> uint8 as llvmpipe stores them."""
    with np.errstate(invalid="ignore"):
        c = np.nan_to_num(np.asarray(c, F32), nan=0.0)
        c = np.clip(c, F32(0), F32(1)).astype(F32)
        return np.rint((c * F32(255)).astype(F32)).astype(np.uint8)
