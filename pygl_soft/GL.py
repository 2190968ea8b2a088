"""The GL namespace: every enum and entry point, shaped like ``OpenGL.GL``.

``from pygl_soft.GL import *`` reads like ``from OpenGL.GL import *``; the
calls act on the current :func:`pygl_soft.create_context` context.
"""
from .core.enums import *  # noqa: F401,F403
from .core import textures as _textures
from .core import pixelstore as _pixelstore
from .core import texparam as _texparam
from .core import samplers as _samplers
from .core import teximage as _teximage
from .core import queries as _queries
from .core import mipmap as _mipmap
from .core import framebuffer as _framebuffer

_MODULES = (_textures, _pixelstore, _texparam, _samplers, _teximage, _queries, _mipmap, _framebuffer)
for _module in _MODULES:
    for _name in _module.__all__:
        globals()[_name] = getattr(_module, _name)
del _module, _name
