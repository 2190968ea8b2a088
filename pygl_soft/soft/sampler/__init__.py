"""llvmpipe's texture sampler in numpy (issue 3), and the GL specification's as the ``spec`` profile.

The entry point is :func:`plan_for` (:mod:`.plan`): the sampler specialised
from its state, whose :meth:`~.plan.SamplerPlan.sample`,
:meth:`~.plan.SamplerPlan.fetch` and :meth:`~.plan.SamplerPlan.size` are
GLSL's ``texture*``, ``texelFetch`` and ``textureSize``.

Stages and the modules that model them:
:mod:`.state` (sampler state), :mod:`.lod` and :mod:`.derivs` (level of
detail: explicit, implicit per 2x2 quad, gradients, biases),
:mod:`.implicit` (the 2D RGBA8 per-quad LOD), :mod:`.texels` (stored texels
to the values filtered), :mod:`.filter8` (the 8-bit AoS path),
:mod:`.filterf` (the float path), :mod:`.unnorm` (rectangle textures),
:mod:`.cube` (cube faces, seamless filtering, cube derivatives),
:mod:`.shadow` (depth textures, compare), :mod:`.aniso` (anisotropic
filtering), :mod:`.fetch` (texelFetch, textureSize, integer textures),
:mod:`.sample2d` (the packed RGBA8 2D fast path), :mod:`.sample_nd` (every
other target and format), :mod:`.spec` (the ``spec`` profile),
:mod:`.profiles` (the profile switch used by the conformance suite).
"""
from .plan import PROFILES, SamplerPlan, plan_for
from .sample2d import fragment_groups, sample_2d, sample_2d_implicit, uses_aos
from .state import SamplerParams

__all__ = ["plan_for", "SamplerPlan", "PROFILES", "SamplerParams", "fragment_groups", "sample_2d",
           "sample_2d_implicit", "uses_aos"]
