"""The GLU namespace, shaped like ``OpenGL.GLU``.

``from pygl_soft.GLU import *`` reads like ``from OpenGL.GLU import *``: the
functions compute what libGLU (libglu1-mesa 9.0.2) computes and issue the
same GL calls on the current pygl_soft context. See :mod:`pygl_soft.glu`.
"""
from .glu import *  # noqa: F401,F403
from .glu import __all__  # noqa: F401
