"""Pixel store state (glPixelStore) and client-memory addressing.

Owned by the pixel-transfer work: see the module functions' docstrings.
"""
from __future__ import annotations

from dataclasses import dataclass

__all__ = []  # public GL entry points defined here (glPixelStorei, glPixelStoref)


@dataclass
class PixelStore:
    """One direction (pack or unpack) of the pixel store state (GL 4.6 table 8.1)."""

    swap_bytes: bool = False
    lsb_first: bool = False
    row_length: int = 0
    skip_rows: int = 0
    skip_pixels: int = 0
    alignment: int = 4
    image_height: int = 0
    skip_images: int = 0
