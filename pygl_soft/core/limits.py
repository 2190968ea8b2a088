"""Implementation limits, as Mesa 22.3 llvmpipe reports them.

Read from the real context (glGetIntegerv) on Debian 12's Mesa 22.3.6,
LLVM 15, 256-bit vectors; tests/test_limits.py checks them against Mesa.
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Limits:
    """The values that glGet reports for each limit."""

    max_texture_size: int = 16384
    max_3d_texture_size: int = 2048
    max_cube_map_texture_size: int = 16384
    max_array_texture_layers: int = 2048
    max_rectangle_texture_size: int = 16384
    max_texture_units: int = 8
    max_texture_coords: int = 8
    max_texture_image_units: int = 32
    max_combined_texture_image_units: int = 192
    max_texture_lod_bias: float = 16.0
    max_texture_max_anisotropy: float = 16.0


LIMITS = Limits()
