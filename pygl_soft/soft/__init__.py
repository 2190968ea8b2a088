"""The software device: Mesa 22.3 llvmpipe's pixel work, modelled in numpy.

``device``   :data:`DEVICE`, the object a context hands pixel work to.
``mipgen``   glGenerateMipmap / GL_GENERATE_MIPMAP: the util_gen_mipmap blit
             (``blitquad`` texture coordinates, ``linear8`` and ``linearf``
             bilinear/trilinear filters, ``rtstore`` texel decode and
             render-target store, ``srgb`` conversions) and Mesa's CPU
             fallback (``boxmip``).
"""
from .device import DEVICE

__all__ = ["DEVICE"]
