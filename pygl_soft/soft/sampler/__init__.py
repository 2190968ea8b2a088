"""llvmpipe's texture sampler in numpy (issue 3): 2D RGBA8 with explicit LOD so far.

Modules: :mod:`.state` (sampler state), :mod:`.lod` (level selection),
:mod:`.filter8` (AoS 8-bit path), :mod:`.filterf` (float path),
:mod:`.sample2d` (path choice and the public :func:`sample_2d`).
"""
from .sample2d import fragment_groups, sample_2d, uses_aos
from .state import SamplerParams

__all__ = ["sample_2d", "uses_aos", "fragment_groups", "SamplerParams"]
