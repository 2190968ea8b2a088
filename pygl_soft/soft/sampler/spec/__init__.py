"""The ``spec`` numeric profile: GL 4.6's sampling formulas in float64 (issue 3).

Modules, one per stage as in the llvmpipe profile: :mod:`.lod` (8.14.1
scale factor and LOD, 8.14.3 level choice), :mod:`.wrap` (8.14.2 wrap and
texel selection, 8.13 cube faces), :mod:`.texels` (exact decode),
:mod:`.filter` (NEAREST / LINEAR / mip blend), :mod:`.entry` (the entries).
It is the textbook answer, not Mesa's: the conformance report shows how far
apart the two are.
"""
from .entry import TARGET_DIMS, sample, sample_implicit

__all__ = ["sample", "sample_implicit", "TARGET_DIMS"]
