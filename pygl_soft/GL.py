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
from .core import readpixels as _readpixels
from .core import matrix_calls as _matrix_calls
from .core import immediate_calls as _immediate_calls
from .core import state_calls as _state_calls
from .core import array_calls as _array_calls
from .core import buffer_calls as _buffer_calls
from .core import list_calls as _list_calls
from .core import texgen_calls as _texgen_calls
from .core import fog_calls as _fog_calls
from .core import blend_calls as _blend_calls
from .core import secondary_calls as _secondary_calls
from .core import raster_calls as _raster_calls
from .core import stencil_calls as _stencil_calls
from .core import fbo_calls as _fbo_calls
from .core import light_calls as _light_calls
from .core import attrib_calls as _attrib_calls
from .core import rasterpos_calls as _rasterpos_calls
from .core import pixeltransfer as _pixeltransfer
from .pipeline import pixelrect as _pixelrect

_MODULES = (_textures, _pixelstore, _texparam, _samplers, _teximage, _queries, _mipmap, _framebuffer, _readpixels,
            _matrix_calls, _immediate_calls, _state_calls, _texgen_calls, _fog_calls, _blend_calls,
            _array_calls, _buffer_calls, _list_calls, _secondary_calls, _raster_calls,
            _stencil_calls, _fbo_calls, _light_calls, _attrib_calls,
            _rasterpos_calls, _pixeltransfer, _pixelrect)
for _module in _MODULES:
    for _name in _module.__all__:
        # between glBegin and glEnd most entry points are GL_INVALID_OPERATION; between
        # glNewList and glEndList the compiled ones go into the list (core/list_calls.py)
        globals()[_name] = _list_calls.compiling(_immediate_calls.guard(getattr(_module, _name)))
del _module, _name
