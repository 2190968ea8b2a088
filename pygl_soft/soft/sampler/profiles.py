"""The numeric-profile switch of the sampler: ``llvmpipe`` (bit-exact, the default) or ``spec``.

Both profiles run through the same stages (LOD -> level selection -> wrap /
taps -> texel decode -> filter -> swizzle); a profile changes the formulas,
not the structure:

=============  ==========================================  =======================================
profile        explicit LOD (``textureLod``)               implicit LOD (``texture``)
=============  ==========================================  =======================================
``llvmpipe``   :func:`.sample_nd.sample_nd`                :func:`.sample2d.sample_2d_implicit`
``spec``       :func:`.spec.sample`                        :func:`.spec.sample_implicit`
=============  ==========================================  =======================================

Samples are laid out as the conformance probe lays them: sample ``i`` is
fragment ``(i % width, i // width)``; llvmpipe's per-SIMD-vector decisions
follow that layout (:func:`.sample2d.fragment_groups`) unless ``groups`` is
given.
"""
from __future__ import annotations

import numpy as np

PROFILES = ("llvmpipe", "spec")

__all__ = ["sample", "PROFILES"]

_RGBA8 = "R8G8B8A8_UNORM"


def sample(levels, fmt, params, coords: np.ndarray, lod=None, *, target: str = "2D",
           profile: str = "llvmpipe", width: int = 256, groups=None) -> np.ndarray:
    """Sample a texture under a numeric profile.

    Parameters
    ----------
    levels, fmt, params, coords, target
        As :func:`.sample_nd.sample_nd`.
    lod : numpy.ndarray, optional
        (N,) float32 explicit LODs; ``None`` for ``texture()`` (implicit LOD
        from each 2x2 quad; ``coords`` must then fill whole rows of quads of a
        ``width``-wide framebuffer).
    profile : {'llvmpipe', 'spec'}
    width : int
        Framebuffer width of the sample layout (256: the probe's).
    groups : numpy.ndarray, optional
        llvmpipe's SIMD-vector ids (default: those of the layout).

    Returns
    -------
    numpy.ndarray
        (N, 4) float32.

    Notes
    -----
    The llvmpipe profile's implicit LOD is modelled for 2D RGBA8 only
    (NotImplementedError otherwise).
    """
    if profile == "spec":
        from . import spec

        if lod is None:
            return spec.sample_implicit(levels, fmt, params, coords, width, target=target)
        return spec.sample(levels, fmt, params, coords, lod, target=target)
    if profile != "llvmpipe":
        raise ValueError(f"unknown sampler profile {profile!r} (one of {PROFILES})")
    if lod is None:
        if target != "2D" or getattr(fmt, "pipe", _RGBA8) != _RGBA8:
            raise NotImplementedError("llvmpipe profile: implicit LOD is modelled for 2D RGBA8 only")
        from .sample2d import sample_2d_implicit

        return sample_2d_implicit(levels, params, coords, width)
    from .sample2d import fragment_groups
    from .sample_nd import sample_nd

    if groups is None:
        groups = fragment_groups(np.arange(len(coords)), width)
    return sample_nd(levels, fmt, params, coords, lod, target=target, groups=groups)
