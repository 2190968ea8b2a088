"""The software device: the pixel work (sampling, mipmap generation, later
rasterization), written on numpy to match llvmpipe bit for bit."""
from .device import DEVICE

__all__ = ["DEVICE"]
