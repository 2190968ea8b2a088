"""The software device object the GL layer hands pixel work to."""
from __future__ import annotations


class SoftDevice:
    """Device operations of the software renderer.

    The GL layer (``pygl_soft.core``) never imports this package; the
    context holds a device and calls these methods.
    """

    def generate_mipmaps(self, fmt, target, base, levels, *, srgb_decode=True, immutable=False):
        """Levels base+1..base+levels from the base level's stored texels.

        See :func:`pygl_soft.soft.mipgen.generate_mipmaps`.
        """
        from .mipgen import generate_mipmaps

        return generate_mipmaps(fmt, target, base, levels, srgb_decode=srgb_decode, immutable=immutable)


DEVICE = SoftDevice()
