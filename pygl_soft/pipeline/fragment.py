"""Fragment stage: texture unit lookup, sampling, colour store.

* A fixed-function unit samples when one of its enabled targets holds a
  complete texture; the first complete one in the order CUBE_MAP, 3D,
  RECTANGLE, 2D, 1D is used; with none complete the unit is skipped
  (``update_ff_texture_state``, ``main/texstate.c``).
* Texture coordinates reach the sampler divided by q: ``c * fl(1/q)``
  (``tex->projector``, lowered to a reciprocal and a multiply; an exact
  no-op when q is 1).
* Cube maps sample the direction (s, t, r) / q; shadow samplers compare
  with the next coordinate / q (:func:`sample_unit`).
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

__all__ = ["unit_texture", "sampler_inputs", "sample_unit", "unit_quad_local", "apply_units", "to_unorm8",
           "TARGET_NAMES", "vertex_extras", "interpolate_extras", "color_ops", "alpha_passes", "write_colors",
           "FRAGMENT_CAPS", "FLAT_EXTRAS"]

_PRECEDENCE = (E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_3D, E.GL_TEXTURE_RECTANGLE, E.GL_TEXTURE_2D, E.GL_TEXTURE_1D)

#: GL target -> (sampler target name, coordinates used)
TARGET_NAMES = {E.GL_TEXTURE_1D: ("1D", 1), E.GL_TEXTURE_2D: ("2D", 2), E.GL_TEXTURE_3D: ("3D", 3),
                E.GL_TEXTURE_RECTANGLE: ("RECT", 2), E.GL_TEXTURE_CUBE_MAP: ("CUBE", 3)}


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


def _level_data(img, target, tex=None):
    if target == E.GL_TEXTURE_CUBE_MAP:
        # the sampler takes the six faces stacked: (6, size, size, channels), +X -X +Y -Y +Z -Z
        return np.ascontiguousarray(np.stack([tex.images[f][img.level].data[0] for f in range(6)]))
    data = img.data  # (depth, height, width, channels)
    if target == E.GL_TEXTURE_1D:
        return np.ascontiguousarray(data[0, 0])
    if target == E.GL_TEXTURE_3D:
        return np.ascontiguousarray(data)
    return np.ascontiguousarray(data[0])


def sampler_inputs(target, tex, state, verdict, levels: bool = True):
    """(levels, SamplerParams) for the sampler: stored texels of every level up to the last sampled.

    ``levels=False``: the parameters only (the levels list is empty).
    """
    base = tex.images[0][verdict.base_level]
    want, levels = levels, []
    for level in range(verdict.last_level + 1 if want else 0):
        img = tex.images[0][level]
        if img is None:
            # below the base level nothing is sampled; keep the list indexable with the base's layout
            img = base
        levels.append(_level_data(img, target, tex))
    params = SamplerParams(min_filter=state.min_filter, mag_filter=state.mag_filter, wrap_s=state.wrap_s,
                           wrap_t=state.wrap_t, border_color=tuple(float(v) for v in state.border_color),
                           min_lod=float(state.min_lod), max_lod=float(state.max_lod),
                           lod_bias=float(state.lod_bias), base_level=int(verdict.base_level),
                           max_level=int(verdict.last_level))
    return levels, params


def sample_unit(target, tex, state, verdict, coords: np.ndarray, width: int, unit_bias: float = 0.0,
                seamless: bool = False, packed: bool = False):
    """(N, 4) float32 texels for fragments laid out in rows of ``width`` (whole 2x2 quads).

    ``coords`` are the projected (s, t, r[, q]); the target keeps the ones
    it uses (a cube map the direction (s, t, r) / q). ``seamless``: the context's
    GL_TEXTURE_CUBE_MAP_SEAMLESS (OR the texture's own flag).

    Shadow (``ff_fragment_shader.cpp`` ``load_texture``): with COMPARE_MODE
    COMPARE_REF_TO_TEXTURE on a depth texture the unit uses a shadow
    sampler whose reference is the coordinate after the ones the target
    uses, projected like them: ``t/q`` for 1D, ``r/q`` for 2D and RECT,
    ``q * (1/q)`` for a cube map (``nir_lower_tex`` ``project_src``
    multiplies it by ``1/q`` too); the
    result follows DEPTH_TEXTURE_MODE (GLSL 1.20 shadow functions).

    ``packed``: the lookup may return (N,) uint64 unorm8 codes in 16-bit
    lanes where llvmpipe's 8-bit path serves it (:meth:`.SamplerPlan.sample`).
    """
    if target not in TARGET_NAMES:
        raise NotImplementedError(f"fixed-function texturing of target 0x{target:04X} is not implemented yet")
    name, dims = TARGET_NAMES[target]
    fmt = tex.images[0][verdict.base_level].fmt
    shadow = state.compare_mode == E.GL_COMPARE_REF_TO_TEXTURE and fmt.is_depth
    if shadow and coords.shape[1] <= dims:
        raise ValueError("sample_unit: a shadow lookup needs the reference coordinate (s, t, r, q) / q")
    if target == E.GL_TEXTURE_CUBE_MAP and unit_bias:
        raise NotImplementedError("GL_TEXTURE_LOD_BIAS on a cube map unit is not implemented yet")
    levels, params = sampler_inputs(target, tex, state, verdict)
    plan = _unit_plan(name, fmt, tex, state, params, shadow, seamless)
    refs = np.ascontiguousarray(coords[:, dims], F32) if shadow else None
    out = plan.sample(levels, np.asarray(coords[:, :dims], F32), width=width,
                      unit_bias=float(unit_bias), refs=refs, packed=packed)
    if packed and out.dtype == np.uint64:
        return out
    if out.dtype != F32:
        raise NotImplementedError("fixed-function texturing of integer textures is undefined")
    return out


def _unit_plan(name, fmt, tex, state, params, shadow: bool, seamless: bool):
    """The sampler plan (:func:`pygl_soft.soft.sampler.plan_for`, cached) of a unit's lookup."""
    depth_mode = tex.depth_texture_mode if fmt.is_depth else None
    return plan_for(name, fmt, params, wrap_r=state.wrap_r, swizzle=tex.swizzle, depth_mode=depth_mode,
                    max_anisotropy=float(state.max_anisotropy),
                    compare_func=int(state.compare_func) if shadow else None,
                    seamless=bool(seamless or state.cube_map_seamless),
                    srgb_decode=int(state.srgb_decode) != E.GL_SKIP_DECODE_EXT)


def unit_quad_local(target, tex, state, verdict, unit_bias: float = 0.0, seamless: bool = False) -> bool:
    """Whether :func:`sample_unit` gives each 2x2 quad of fragments its bits from that quad alone.

    (:meth:`pygl_soft.soft.sampler.plan.SamplerPlan.quad_local`): then the
    quads of a 4x2 vector without coverage need not be shaded.
    """
    if target not in TARGET_NAMES:
        return False
    name, _ = TARGET_NAMES[target]
    fmt = tex.images[0][verdict.base_level].fmt
    shadow = state.compare_mode == E.GL_COMPARE_REF_TO_TEXTURE and fmt.is_depth
    _, params = sampler_inputs(target, tex, state, verdict, levels=False)
    return _unit_plan(name, fmt, tex, state, params, shadow, seamless).quad_local(float(unit_bias))


def to_unorm8(c: np.ndarray) -> np.ndarray:
    """float32 colours -> uint8 as llvmpipe stores them (uint8 ones, already stored bytes, as they are)."""
    if isinstance(c, np.ndarray) and c.dtype == np.uint8:
        return c
    c = np.asarray(c, F32)
    flat = np.ascontiguousarray(c).reshape(-1)
    out = np.empty(flat.shape, np.uint8)
    tmp = np.empty(min(_UNORM_BLOCK, flat.size), F32)
    with np.errstate(invalid="ignore"):
        # block by block (the scratch stays in cache); fmax drops a NaN (-> 0) and clamps below,
        # minimum clamps above (+inf -> 1): the values of nan_to_num(nan=0) then clip
        for i in range(0, flat.size, _UNORM_BLOCK):
            j = min(i + _UNORM_BLOCK, flat.size)
            t = tmp[:j - i]
            np.fmax(flat[i:j], F32(0), out=t)
            np.minimum(t, F32(1), out=t)
            np.multiply(t, F32(255), out=t)
            np.rint(t, out=t)
            np.copyto(out[i:j], t, casting="unsafe")  # integers 0..255: exact
    return out.reshape(c.shape)


_UNORM_BLOCK = 1 << 16


GL_COMBINE, GL_COMBINE4_NV = 0x8570, 0x8503
_MODULATE, _RGBA = 0x2100, 0x1908
GL_LIGHTING = 0x0B50


def apply_units(ctx, units, texels: dict, primary: np.ndarray) -> np.ndarray:
    """The colour after every enabled unit's texture environment, in unit order.

    ``units`` lists (unit, (target, tex, state, verdict)) of the units with a
    complete texture, ``texels`` their sampled (N, 4) texels; a legacy mode
    goes through :func:`.texenv.apply_env` with the texture's base format,
    GL_COMBINE through :func:`.texenv.apply_combine`.
    """
    from .fragstate import fragment_state
    from .texenv import Value, apply_combine, apply_env, plan_folds

    folds = {}
    if any(ctx.ff.texenv[u].mode in (GL_COMBINE, GL_COMBINE4_NV) for u, _ in units):
        # NIR reassociates a signed sum only where its additions have one use across the
        # whole shader (texenv.plan_folds): the chain of units decides, not each unit alone
        chain = []
        for unit, (target, tex, state, verdict) in units:
            env = ctx.ff.texenv[unit]
            fmt = tex.images[0][verdict.base_level].fmt
            base = tex.depth_texture_mode if fmt.is_depth else fmt.base_format
            chain.append((unit, env.mode, fragment_state(ctx).combine[unit]
                          if env.mode in (GL_COMBINE, GL_COMBINE4_NV) else None, base))
        folds = plan_folds(chain)
    out = Value(primary)
    for unit, (target, tex, state, verdict) in units:
        env = ctx.ff.texenv[unit]
        if env.mode in (GL_COMBINE, GL_COMBINE4_NV):
            comb = fragment_state(ctx).combine[unit]
            out = apply_combine(comb, unit, texels, out, primary, env.color, env.mode, first=unit == units[0][0],
                                folds=folds.get(unit))
        else:
            fmt = tex.images[0][verdict.base_level].fmt
            base = tex.depth_texture_mode if fmt.is_depth else fmt.base_format
            if env.mode == _MODULATE and base == _RGBA:
                # apply_env's MODULATE of an RGBA texture (t.rgb * p.rgb, t.a * p.a) as one product
                out = Value(_modulate(texels[unit], out.v), *_legacy_kinds(env.mode, base, out))
                continue
            out = Value(apply_env(env.mode, texels[unit], out.v, env.color, base),
                        *_legacy_kinds(env.mode, base, out))
    return out.v


def _modulate(t: np.ndarray, p: np.ndarray) -> np.ndarray:
    """``t * p`` (float32, (N, 4)); a constant ``p`` (one row broadcast) multiplied as flat runs, block by block."""
    with np.errstate(all="ignore"):
        if p.ndim != 2 or p.strides[0] != 0 or t.shape[1] != 4:
            return np.multiply(t, p, dtype=F32)
        flat = np.ascontiguousarray(t, F32).reshape(-1)
        out = np.empty(flat.shape, F32)
        row = np.tile(np.asarray(p[0], F32), _UNORM_BLOCK // 4)
        for i in range(0, flat.size, row.size):
            j = min(i + row.size, flat.size)
            np.multiply(flat[i:j], row[:j - i], out=out[i:j])
        return out.reshape(-1, 4)


def _legacy_kinds(mode, base, prev):
    """Expression kinds (:mod:`.texenv`) of a legacy environment's rgb and alpha results.

    What a later unit's constant folding sees: ``t*p`` is an fmul, a channel
    passed through keeps the previous unit's kind, anything else is plain.
    """
    from .texenv import (GL_ADD, GL_ALPHA, GL_BLEND, GL_DECAL, GL_INTENSITY, GL_MODULATE, GL_RED, GL_REPLACE, GL_RG,
                         GL_RGB, GL_RGBA, LEAF, MUL, _RGB_LIKE)

    alpha_tex, rgb_like = base == GL_ALPHA, base in _RGB_LIKE
    if alpha_tex or (mode == GL_DECAL and base not in (GL_RGBA, GL_RGB, GL_RG, GL_RED)):
        k_rgb = prev.k_rgb  # the previous rgb passes (every mode for ALPHA; DECAL of L, LA, I)
    else:
        k_rgb = MUL if mode == GL_MODULATE else LEAF
    if rgb_like or mode == GL_DECAL:  # the previous alpha passes
        k_a = prev.k_a
    elif mode == GL_MODULATE or (mode in (GL_BLEND, GL_ADD) and base != GL_INTENSITY):
        k_a = MUL  # ta * pa (INTENSITY in BLEND / ADD: an interpolation / a clamped sum)
    else:
        k_a = LEAF
    assert mode in (GL_MODULATE, GL_BLEND, GL_ADD, GL_DECAL, GL_REPLACE)
    return k_rgb, k_a


# ----------------------------------------------------------------------------------------------
# Per-fragment operations after texturing: fog, alpha test, blending, colour mask

GL_FOG, GL_ALPHA_TEST, GL_BLEND, GL_COLOR_SUM = 0x0B60, 0x0BC0, 0x0BE2, 0x8458

#: capabilities the fragment operations below model (for the draw's capability check)
FRAGMENT_CAPS = frozenset((GL_FOG, GL_ALPHA_TEST, GL_BLEND, GL_COLOR_SUM))
#: extra varyings that flat shading takes from the provoking vertex
FLAT_EXTRAS = ("secondary",)


def vertex_extras(ctx, positions: np.ndarray) -> dict:
    """Extra per-vertex varyings (name -> (N, 4) float32) the fragment operations need.

    ``"fog"``: the fog coordinate (:func:`.fog.vertex_fog`) in x, when GL_FOG
    is enabled; ``"secondary"``: the secondary colour, clamped to [0, 1], when
    GL_COLOR_SUM is. Consumes the per-vertex glFogCoord / glSecondaryColor
    values of the primitive.
    """
    from ..core.fog_calls import vertex_values
    from .fog import vertex_fog
    from .fragstate import fragment_state

    fs = fragment_state(ctx)
    n = positions.shape[0]
    use_secondary = GL_COLOR_SUM in ctx.ff.enables and GL_LIGHTING not in ctx.ff.enables
    use_fog = GL_FOG in ctx.ff.enables
    # a stage that is off reads nothing: its values are only consumed (no per-vertex array built)
    coords = vertex_values(ctx, "fog", n, fs.fog.coord) if use_fog else fs.vertex_events["fog"].clear()
    secondary = (vertex_values(ctx, "secondary", n, fs.secondary) if use_secondary
                 else fs.vertex_events["secondary"].clear())
    out = {}
    if use_secondary:
        out["secondary"] = np.clip(np.nan_to_num(secondary.astype(F32), nan=0.0), F32(0), F32(1)).astype(F32)
    if use_fog:
        fc = vertex_fog(fs.fog, positions, ctx.ff.matrices.modelview.top.m, coords)
        v = np.zeros((n, 4), F32)
        v[:, 0], v[:, 3] = fc, 1
        out["fog"] = v
    return out


def color_ops(ctx, color: np.ndarray, extras: dict) -> np.ndarray:
    """The colour after the colour sum and fog (``emit_instructions``' tail)."""
    from .fog import apply_fog
    from .fragstate import fragment_state

    if "secondary" in extras:
        color = np.array(color, F32)
        with np.errstate(all="ignore"):
            color[:, :3] = (color[:, :3] + extras["secondary"][:, :3]).astype(F32)
    if "fog" in extras:
        color = apply_fog(fragment_state(ctx).fog, color, extras["fog"][:, 0])
    return color


def interpolate_extras(extras: dict, order, terms, oow, r, xs, ys, flat: bool) -> dict:
    """The extra varyings at the fragments: perspective-correct planes, or the provoking vertex's when flat."""
    from . import interp

    out = {}
    for k, v in extras.items():
        if flat and k in FLAT_EXTRAS:
            out[k] = np.broadcast_to(v[order[2]], (xs.size, 4))
        else:
            out[k] = (interp.evaluate(interp.planes(terms, (v[order] * oow).astype(F32)), xs, ys) * r).astype(F32)
    return out


def alpha_passes(ctx, color: np.ndarray):
    """(N,) bool of fragments passing the alpha test, or None with GL_ALPHA_TEST off."""
    from .blend import alpha_test
    from .fragstate import fragment_state

    if GL_ALPHA_TEST not in ctx.ff.enables:
        return None
    b = fragment_state(ctx).blend
    if getattr(ctx.draw_surfaces, "alpha_in_float", False):  # lp_bld_alpha: not an RGBA8 variant buffer 0
        from .depthstore import alpha_test_float
        return alpha_test_float(b.alpha_func, b.alpha_ref, np.asarray(color, F32)[:, 3])
    return alpha_test(b.alpha_func, b.alpha_ref, np.asarray(color, F32)[:, 3])


def write_colors(ctx, color: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """(N, 4) uint8 to store: the colour as unorm8, blended with ``dst`` and masked."""
    from .blend import blend_colors
    from .fragstate import fragment_state

    if dst.dtype != np.uint8 or getattr(ctx.draw_surfaces, "color_codec", None) is not None:
        # a float, RGB565 / RGBA4 / RGB5_A1, RGB10_A2 / RGBA16 colour buffer (core/fbo_objects.py)
        from .depthstore import write_other_colors
        return write_other_colors(ctx, color, dst)

    return blend_colors(fragment_state(ctx).blend, to_unorm8(color), dst, GL_BLEND in ctx.ff.enables)
