"""The numeric-profile switch of the sampler: ``llvmpipe`` (bit-exact, the default) or ``spec``.

Both profiles run through the same stages (LOD -> level selection -> wrap /
taps -> texel decode -> filter -> swizzle); a profile changes the formulas,
not the structure:

=======================  ==============================================  ==========================
lookup                   ``llvmpipe``                                    ``spec``
=======================  ==============================================  ==========================
``textureLod``           :func:`.sample_nd.sample_nd`                    :func:`.spec.entry.sample`
``texture()``, 2D RGBA8  :func:`.sample2d.sample_2d_implicit`            :func:`.spec.entry.sample_implicit`
``texture()`` / bias /   :func:`.derivs.sample_nd_implicit` (cubes:      :func:`.spec.entry.sample_implicit`,
``textureGrad``          :func:`.cube.sample_cube_implicit`)             :func:`.spec.entry.sample_grad`
anisotropy               :func:`.derivs.sample_nd_implicit` (EWA)        :func:`.spec.entry.sample_aniso`
``texelFetch``           :func:`.fetch.texel_fetch`                      :func:`.spec.entry.texel_fetch`
``textureSize``          :func:`.fetch.texture_size`                     :func:`.spec.entry.texture_size`
=======================  ==============================================  ==========================

Depth compare, DEPTH_TEXTURE_MODE, texel offsets and seamless cube maps are
keywords of :func:`sample` (``compare``, ``depth_mode``, ``offsets``,
``seamless``) for explicit LODs on both profiles.

Samples are laid out as the conformance probe lays them: sample ``i`` is
fragment ``(i % width, i // width)``; llvmpipe's per-SIMD-vector decisions
follow that layout (:func:`.sample2d.fragment_groups`) unless ``groups`` is
given.
"""
from __future__ import annotations

import numpy as np

PROFILES = ("llvmpipe", "spec")

__all__ = ["sample", "texel_fetch", "texture_size", "PROFILES"]

_RGBA8 = "R8G8B8A8_UNORM"


def _check(profile):
    if profile not in PROFILES:
        raise ValueError(f"unknown sampler profile {profile!r} (one of {PROFILES})")


def _aniso(params):
    return float(dict(params).get("max_anisotropy", 1.0)) if isinstance(params, dict) else 1.0


def sample(levels, fmt, params, coords: np.ndarray, lod=None, *, target: str = "2D",
           profile: str = "llvmpipe", width: int = 256, groups=None, bias=None, grads=None, offsets=None,
           compare=None, depth_mode=None, seamless: bool = False, unit_bias: float = 0.0) -> np.ndarray:
    """Sample a texture under a numeric profile.

    Parameters
    ----------
    levels, fmt, params, coords, target
        As :func:`.sample_nd.sample_nd` (a dict ``params`` may hold
        ``max_anisotropy``).
    lod : numpy.ndarray, optional
        (N,) float32 explicit LODs; ``None`` for ``texture()`` (implicit LOD
        from each 2x2 quad; ``coords`` must then fill whole rows of quads of a
        ``width``-wide framebuffer).
    profile : {'llvmpipe', 'spec'}
    width : int
        Framebuffer width of the sample layout (256: the probe's).
    groups : numpy.ndarray, optional
        llvmpipe's SIMD-vector ids (default: those of the layout).
    bias : numpy.ndarray, optional
        (N,) shader bias (``texture(tex, P, bias)``; implicit LOD).
    grads : tuple of numpy.ndarray, optional
        ``(dPdx, dPdy)`` (``textureGrad``).
    offsets, compare, depth_mode, seamless
        Texel offsets, ``(func, ref)`` depth compare, DEPTH_TEXTURE_MODE,
        TEXTURE_CUBE_MAP_SEAMLESS (explicit LOD).
    unit_bias : float
        The texture unit's TEXTURE_LOD_BIAS.

    Returns
    -------
    numpy.ndarray
        (N, 4) float32.

    Notes
    -----
    A thin front of :func:`.plan.plan_for`'s plan, which does the routing
    for both profiles. Offsets are modelled with an explicit LOD only
    (NotImplementedError otherwise).
    """
    _check(profile)
    plan, refs = _plan(fmt, params, target, profile, compare, depth_mode, seamless)
    return plan.sample(levels, coords, lod, width=width, bias=bias, grads=grads, refs=refs, offsets=offsets,
                       unit_bias=unit_bias, groups=groups)


def _plan(fmt, params, target, profile, compare=None, depth_mode=None, seamless=False):
    """The :func:`.plan.plan_for` plan of a params dict (which may carry wrap_r, swizzle, max_anisotropy)."""
    from .plan import plan_for
    from .state import REPEAT, SamplerParams

    if isinstance(params, SamplerParams):
        d = {k: getattr(params, k) for k in params.__dataclass_fields__}
    else:
        d = dict(params)
    wrap_r = d.pop("wrap_r", REPEAT)
    if isinstance(wrap_r, str):
        from .state import ENUMS
        wrap_r = ENUMS[wrap_r]
    swizzle = d.pop("swizzle", None)
    aniso = float(d.pop("max_anisotropy", 1.0))
    plan = plan_for(target, fmt, d, wrap_r=wrap_r, swizzle=swizzle,
                    compare_func=None if compare is None else compare[0], depth_mode=depth_mode,
                    seamless=seamless, max_anisotropy=aniso, profile=profile)
    return plan, None if compare is None else compare[1]


def texel_fetch(levels, fmt, coords, lod=0, *, profile: str = "llvmpipe", **kw) -> np.ndarray:
    """``texelFetch`` under a profile; keywords as :func:`.fetch.texel_fetch`."""
    _check(profile)
    if profile == "spec":
        from .spec.entry import texel_fetch as f
    else:
        from .fetch import texel_fetch as f
    return f(levels, fmt, coords, lod, **kw)


def texture_size(levels, lod=0, *, profile: str = "llvmpipe", **kw) -> np.ndarray:
    """``textureSize`` under a profile; keywords as :func:`.fetch.texture_size` (``groups``: llvmpipe only)."""
    _check(profile)
    if profile == "spec":
        from .spec.entry import texture_size as f

        kw.pop("groups", None)
    else:
        from .fetch import texture_size as f
    return f(levels, lod, **kw)
