"""llvmpipe's texture sampler in numpy (issue 3): 2D RGBA8, explicit and implicit LOD so far.

Modules: :mod:`.state` (sampler state), :mod:`.lod` (level selection),
:mod:`.implicit` (per-quad LOD of ``texture()``),
:mod:`.filter8` (AoS 8-bit path), :mod:`.filterf` (float path),
:mod:`.sample2d` (path choice and the public :func:`sample_2d`),
:mod:`.plan` (the sampler specialised from its state: :func:`plan_for`).
"""
from .sample2d import fragment_groups, sample_2d, sample_2d_implicit, uses_aos
from .plan import SamplerPlan, plan_for
from .state import SamplerParams

__all__ = ["sample_2d", "sample_2d_implicit", "uses_aos", "fragment_groups", "SamplerParams", "SamplerPlan",
           "plan_for"]
