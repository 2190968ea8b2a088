"""Sampler state for :mod:`pygl_soft.soft.sampler` (a plain, frozen dataclass).

Values are GL enums (ints) and floats as the application set them;
:meth:`SamplerParams.from_dict` also takes the names
``'NEAREST'``, ``'LINEAR_MIPMAP_LINEAR'``, ``'CLAMP_TO_BORDER'``, ... .
"""
from __future__ import annotations

from dataclasses import dataclass, fields

__all__ = ["SamplerParams", "ENUMS", "NEAREST", "LINEAR", "REPEAT", "CLAMP", "CLAMP_TO_EDGE",
           "CLAMP_TO_BORDER", "MIRRORED_REPEAT", "MIRROR_CLAMP_TO_EDGE", "image_filter", "mip_filter"]

NEAREST, LINEAR = 0x2600, 0x2601
NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST = 0x2700, 0x2701
NEAREST_MIPMAP_LINEAR, LINEAR_MIPMAP_LINEAR = 0x2702, 0x2703
REPEAT, CLAMP, CLAMP_TO_EDGE, CLAMP_TO_BORDER, MIRRORED_REPEAT = 0x2901, 0x2900, 0x812F, 0x812D, 0x8370
MIRROR_CLAMP_TO_EDGE = 0x8743

ENUMS = {
    "NEAREST": NEAREST, "LINEAR": LINEAR,
    "NEAREST_MIPMAP_NEAREST": NEAREST_MIPMAP_NEAREST, "LINEAR_MIPMAP_NEAREST": LINEAR_MIPMAP_NEAREST,
    "NEAREST_MIPMAP_LINEAR": NEAREST_MIPMAP_LINEAR, "LINEAR_MIPMAP_LINEAR": LINEAR_MIPMAP_LINEAR,
    "REPEAT": REPEAT, "CLAMP": CLAMP, "CLAMP_TO_EDGE": CLAMP_TO_EDGE,
    "CLAMP_TO_BORDER": CLAMP_TO_BORDER, "MIRRORED_REPEAT": MIRRORED_REPEAT,
    "MIRROR_CLAMP_TO_EDGE": MIRROR_CLAMP_TO_EDGE,
}

#: mip filter of a min filter: None (no mipmapping), NEAREST or LINEAR
_MIP = {NEAREST: None, LINEAR: None,
        NEAREST_MIPMAP_NEAREST: NEAREST, LINEAR_MIPMAP_NEAREST: NEAREST,
        NEAREST_MIPMAP_LINEAR: LINEAR, LINEAR_MIPMAP_LINEAR: LINEAR}
_IMG = {NEAREST: NEAREST, LINEAR: LINEAR,
        NEAREST_MIPMAP_NEAREST: NEAREST, LINEAR_MIPMAP_NEAREST: LINEAR,
        NEAREST_MIPMAP_LINEAR: NEAREST, LINEAR_MIPMAP_LINEAR: LINEAR}


def image_filter(f: int) -> int:
    """The image (within-level) filter of a GL min/mag filter: NEAREST or LINEAR."""
    return _IMG[f]


def mip_filter(f: int):
    """The mip filter of a GL min filter: None, NEAREST or LINEAR."""
    return _MIP[f]


@dataclass(frozen=True)
class SamplerParams:
    """The GL sampler state the 2D sampler reads (GL defaults except the filter).

    Attributes
    ----------
    min_filter, mag_filter : int
        GL filter enums (GL default min filter is NEAREST_MIPMAP_LINEAR).
    wrap_s, wrap_t : int
        GL wrap enums.
    border_color : tuple of 4 float
        As set with glTexParameterfv (clamped to [0, 1] when sampled, for unorm).
    min_lod, max_lod, lod_bias : float
    base_level, max_level : int
        ``max_level`` is clamped to the last level given to the sampler.
    """

    min_filter: int = NEAREST_MIPMAP_LINEAR
    mag_filter: int = LINEAR
    wrap_s: int = REPEAT
    wrap_t: int = REPEAT
    border_color: tuple = (0.0, 0.0, 0.0, 0.0)
    min_lod: float = -1000.0
    max_lod: float = 1000.0
    lod_bias: float = 0.0
    base_level: int = 0
    max_level: int = 1000

    @classmethod
    def from_dict(cls, d: dict) -> "SamplerParams":
        """Build from a dict with the attribute names as keys (names or enums as values)."""
        known = {f.name for f in fields(cls)}
        bad = set(d) - known
        if bad:
            raise KeyError(f"SamplerParams: unknown entries {sorted(bad)}")
        conv = {k: (ENUMS[v] if isinstance(v, str) else v) for k, v in d.items()}
        if "border_color" in conv:
            conv["border_color"] = tuple(float(c) for c in conv["border_color"])
        return cls(**conv)
