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
    The llvmpipe profile models compare, depth mode and offsets with an
    explicit LOD only, except on cube maps (compare and depth mode under
    ``texture()`` too); NotImplementedError otherwise.
    """
    _check(profile)
    implicit = lod is None or bias is not None or grads is not None
    extras = dict(offsets=offsets, compare=compare, depth_mode=depth_mode)
    if profile == "spec":
        from .spec import entry as E

        p = {k: v for k, v in params.items() if k != "max_anisotropy"} if isinstance(params, dict) else params
        if implicit and _aniso(params) > 1.0 and target != "CUBE":
            if any(v is not None for v in extras.values()):
                raise NotImplementedError("spec profile: anisotropy with offsets / compare / depth mode")
            return E.sample_aniso(levels, fmt, p, coords, _aniso(params), width=width, target=target, grads=grads,
                                  bias=bias)
        if grads is not None:
            return E.sample_grad(levels, fmt, p, coords, grads[0], grads[1], target, offsets=offsets,
                                 compare=compare, seamless=seamless, unit_bias=unit_bias)
        if lod is None:
            return E.sample_implicit(levels, fmt, p, coords, width, target, bias=bias, seamless=seamless,
                                     unit_bias=unit_bias, **extras)
        return E.sample(levels, fmt, p, coords, lod, target, seamless=seamless, unit_bias=unit_bias, **extras)
    from .sample2d import fragment_groups

    if groups is None:
        groups = fragment_groups(np.arange(len(coords)), width)
    if implicit or unit_bias:
        if target == "CUBE":
            from .cube import sample_cube_implicit

            if lod is not None or unit_bias:
                raise NotImplementedError("llvmpipe profile: cube textureLod with a unit bias")
            ddx, ddy = (None, None) if grads is None else grads
            return sample_cube_implicit(levels, fmt, params, coords, width=width, seamless=seamless, bias=bias,
                                        ddx=ddx, ddy=ddy, compare=compare, depth_mode=depth_mode, groups=groups)
        if any(v is not None for v in extras.values()):
            raise NotImplementedError("llvmpipe profile: offsets / compare / depth mode need an explicit LOD")
        if (lod is None and bias is None and grads is None and not unit_bias and target == "2D"
                and getattr(fmt, "pipe", _RGBA8) == _RGBA8 and _aniso(params) <= 1.0):
            from .sample2d import sample_2d_implicit

            return sample_2d_implicit(levels, params, coords, width)
        from .derivs import sample_nd_implicit

        return sample_nd_implicit(levels, fmt, params, coords, target=target, bias=bias, grads=grads,
                                  lod=None if implicit else lod, unit_bias=unit_bias, groups=groups, width=width)
    from .sample_nd import sample_nd

    return sample_nd(levels, fmt, params, coords, lod, target=target, groups=groups, seamless=seamless, **extras)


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
