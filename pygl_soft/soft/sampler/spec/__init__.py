"""The ``spec`` numeric profile: GL 4.6's sampling formulas in float64 (issue 3).

Modules, one per stage as in the llvmpipe profile: :mod:`.lod` (8.14.1
scale factor and LOD, 8.14.3 level choice), :mod:`.wrap` (8.14.2 wrap and
texel selection, 8.13 cube faces), :mod:`.texels` (exact decode),
:mod:`.filter` (NEAREST / LINEAR / mip blend), :mod:`.entry` (the entries).
The entries cover ``textureLod`` / ``texture()`` / ``textureGrad`` / shader and
unit bias, texel offsets, depth compare and DEPTH_TEXTURE_MODE, seamless cube
maps, anisotropy (EXT_texture_filter_anisotropic's reference), integer
textures, ``texelFetch`` and ``textureSize``. It is the textbook answer, not
Mesa's: the conformance report shows how far apart the two are.
"""
from .entry import (TARGET_DIMS, sample, sample_aniso, sample_grad, sample_implicit, sample_integer, texel_fetch,
                    texture_size)

__all__ = ["sample", "sample_implicit", "sample_grad", "sample_aniso", "sample_integer", "texel_fetch",
           "texture_size", "TARGET_DIMS"]
