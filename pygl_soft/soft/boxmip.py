"""Mesa's CPU mipmap generation (``_mesa_generate_mipmap``, src/mesa/main/mipmap.c).

st_generate_mipmap falls back to it when util_gen_mipmap cannot render to
the format.  On llvmpipe that is the sRGB formats with fewer than three
channels (L8_SRGB, L8A8_SRGB, R8_SRGB, R8G8_SRGB: ``llvmpipe_is_format_supported``
refuses them as render targets) and R9G9B9E5_FLOAT (not a plain layout),
unless GL_SKIP_DECODE_EXT turns the sRGB ones into their linear twins.

It is a box filter over the *stored* values, texels 2i and 2i+1 on each axis
(an odd last texel is dropped; an axis of size 1 uses its texel twice):

* 8-bit codes (sRGB codes are averaged as they are, not linearised):
  1D/2D ``(a + b + c + d) / 4`` truncated; 3D ``(sum of 8 + 4) >> 3``.
* RGB9E5: decode each texel to float, ``(((a + b) + c) + d) * 0.25f``
  (3D: the 8 in order, ``* 0.125f``), re-encode with ``float3_to_rgb9e5``.

Measured 100% on 2D sizes 1x9 .. 200x3 and 3D sizes up to 8x2x16.
"""
from __future__ import annotations

import numpy as np

from ..formats import numeric as N

F32 = np.float32

__all__ = ["box_level"]


def _pairs(size: int):
    n = max(1, size >> 1)
    first = np.arange(n) * 2 if size > 1 else np.zeros(1, np.int64)
    return first, (first + 1 if size > 1 else first)


def _average(terms, integer: bool):
    if integer:
        total = sum(t.astype(np.int64) for t in terms)
        return total // 4 if len(terms) == 4 else (total + 4) >> 3
    acc = terms[0].astype(F32)
    for t in terms[1:]:
        acc = (acc + t).astype(F32)
    return (acc * F32(0.25 if len(terms) == 4 else 0.125)).astype(F32)


def box_level(src: np.ndarray, kind: str, volume: bool) -> np.ndarray:
    """One level of the CPU box filter.

    Parameters
    ----------
    src : numpy.ndarray
        (depth, height, width, channels) stored texels: 8-bit codes, or the
        RGB9E5 words in one channel.
    kind : str
        'ub' for 8-bit codes, 'rgb9e5' for shared-exponent words.
    volume : bool
        True for a 3D texture (depth shrinks, 8 texels per result); False
        filters every layer as a 2D image (1D, 2D, cube faces, arrays).

    Returns
    -------
    numpy.ndarray
        The next level in the same representation.
    """
    D, H, W = src.shape[:3]
    values = N.rgb9e5_to_float3(src[..., 0]) if kind == "rgb9e5" else src
    xa, xb = _pairs(W)
    ya, yb = _pairs(H)
    zs = _pairs(D) if volume else (np.arange(D), None)
    terms = []
    for z in zs:
        if z is None:
            continue
        for y in (ya, yb):
            for x in (xa, xb):
                terms.append(values[z][:, y][:, :, x])
    out = _average(terms, kind == "ub")
    if kind == "rgb9e5":
        return N.float3_to_rgb9e5(out)[..., None]
    return out.astype(src.dtype)
