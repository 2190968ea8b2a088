"""One texture unit under a constant colour as a table of the texel's 8-bit codes.

llvmpipe's 8-bit sampling path ends in unorm8 codes (``lp_build_sample_aos``),
converted to float ``v * fl(1/255)`` for the fragment shader. When the only
per-fragment input of the fixed-function colour is that texel -- one unit,
the primary colour a constant (``filter_fp_input_mask``), no colour sum, no
fog -- and each output channel reads only the same channel of the texel
(REPLACE, MODULATE, ADD, BLEND; DECAL except on an RGBA texture, whose rgb
reads the texel's alpha), the colour stored for a fragment is a function of
one byte per channel. The table holds that function for all 256 codes,
computed by the pipeline's own stages (:func:`.fragment.apply_units`,
:func:`.fragment.to_unorm8`, :func:`.fragment.alpha_passes`) on 256
synthetic texels: the stored bytes are theirs by construction, and the
fragments skip the float conversion, the environment and the store
conversion. A scene pays for the table only when it draws this way.
"""
from __future__ import annotations

import numpy as np

from ..core import enums as E
from ..soft.sampler.filterf import to_float

__all__ = ["TexelTable", "texel_table"]

F32 = np.float32

#: legacy environments whose output channel c reads texel channel c only (GL_DECAL: see texel_table)
_SEPARABLE = {E.GL_REPLACE, E.GL_MODULATE, E.GL_ADD, E.GL_BLEND, E.GL_DECAL}
#: lane c of a packed texel (16-bit lanes) indexes table row c * 256 + code
_LANE_OFFSETS = np.uint64(0x0300_0200_0100_0000)
#: texels per block of :meth:`TexelTable.stored`
_BLOCK = 4096


class TexelTable:
    """The stored RGBA8 bytes (and alpha-test verdicts) of a fragment from its texel's codes.

    Attributes
    ----------
    colors : numpy.ndarray
        (1024,) uint8: entry ``c * 256 + v`` is channel ``c`` stored for a
        texel whose channel ``c`` holds code ``v``.
    alpha_ok : numpy.ndarray or None
        (256,) bool by the texel's alpha code: whether the alpha test
        passes; None with GL_ALPHA_TEST off.
    """

    def __init__(self, colors: np.ndarray, alpha_ok):
        self.colors = colors
        self.alpha_ok = alpha_ok

    def stored(self, packed: np.ndarray) -> np.ndarray:
        """(N, 4) uint8 bytes to store for (N,) packed texels (uint64, 16-bit lanes of codes 0..255)."""
        n = packed.shape[0]
        out = np.empty(4 * n, np.uint8)
        lanes = np.empty(min(n, _BLOCK), np.uint64)
        idx = np.empty(4 * lanes.size, np.intp)
        # block by block: the index scratch stays in cache
        for i in range(0, n, _BLOCK):
            j = min(i + _BLOCK, n)
            t, ix = lanes[:j - i], idx[:4 * (j - i)]
            np.add(packed[i:j], _LANE_OFFSETS, out=t)     # no carry: every lane stays below 1024
            np.copyto(ix, t.view(np.uint16))
            self.colors.take(ix, out=out[4 * i:4 * j], mode="wrap")  # (in range: "wrap" skips the check)
        return out.reshape(-1, 4)

    def passes(self, packed: np.ndarray):
        """(N,) bool alpha-test verdicts of packed texels, or None with the test off."""
        if self.alpha_ok is None:
            return None
        return self.alpha_ok.take(packed.view(np.uint16)[3::4])


def texel_table(ctx, units, const_color, extras: dict):
    """A :class:`TexelTable` for a draw whose colour is a function of one unit's texel codes, else None.

    ``units`` and ``const_color`` are :func:`.tribatch.draw_triangles`'
    arguments; ``extras`` the per-vertex varyings the fragment stage reads
    (a colour sum or fog coordinate rules the table out). The colour
    buffer must be a plain RGBA8 one (no codec, one draw buffer, the
    alpha test on unorm8 alpha).
    """
    from .fragment import alpha_passes, apply_units, to_unorm8

    if const_color is None or len(units) != 1 or extras.keys() & {"secondary", "fog"}:
        return None
    unit, (target, tex, state, verdict) = units[0]
    env = ctx.ff.texenv[unit]
    fmt = tex.images[0][verdict.base_level].fmt
    base = tex.depth_texture_mode if fmt.is_depth else fmt.base_format
    if env.mode not in _SEPARABLE or (env.mode == E.GL_DECAL and base == E.GL_RGBA):
        return None
    surf = ctx.draw_surfaces
    if (ctx.color is None or ctx.color.dtype != np.uint8 or getattr(surf, "color_codec", None) is not None
            or getattr(surf, "extra_draw_points", None) or getattr(surf, "alpha_in_float", False)):
        return None
    # texel k: code k in every channel, as the 8-bit path hands it to the shader
    texels = to_float(np.repeat(np.arange(256, dtype=np.uint16), 4).reshape(256, 4))
    primary = np.broadcast_to(np.asarray(const_color, F32), (256, 4))
    color = apply_units(ctx, units, {unit: texels}, primary)
    colors = np.ascontiguousarray(to_unorm8(color).T).reshape(-1)
    ok = alpha_passes(ctx, color)
    return TexelTable(colors, None if ok is None else np.asarray(ok, bool))
