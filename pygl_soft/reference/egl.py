"""A headless Mesa context through EGL's surfaceless platform.

The reference device runs on Mesa's llvmpipe: ``EGL_MESA_platform_surfaceless``
gives a display with no window system, ``eglBindAPI(EGL_OPENGL_API)`` and a
context created with no attributes give the compatibility profile (4.5 on
Mesa 22.3), so fixed-function calls work. The surfaceless platform's EGL
pbuffer surfaces give a context a real default framebuffer (the reference's
"window", :func:`pygl_soft.reference.fresh_mesa`).
"""
from __future__ import annotations

import ctypes
import os

EGL_PLATFORM_SURFACELESS_MESA = 0x31DD
EGL_OPENGL_API = 0x30A2
EGL_RENDERABLE_TYPE = 0x3040
EGL_OPENGL_BIT = 0x0008
EGL_SURFACE_TYPE = 0x3033
EGL_PBUFFER_BIT = 0x0001
EGL_RED_SIZE, EGL_GREEN_SIZE, EGL_BLUE_SIZE, EGL_ALPHA_SIZE = 0x3024, 0x3023, 0x3022, 0x3021
EGL_DEPTH_SIZE, EGL_STENCIL_SIZE, EGL_SAMPLES = 0x3025, 0x3026, 0x3031
EGL_WIDTH, EGL_HEIGHT = 0x3057, 0x3056
EGL_NONE = 0x3038

MISSING_MESA = (
    "Mesa's EGL/llvmpipe could not be loaded ({why}). The reference device needs the "
    "Debian packages libegl1, libegl-mesa0 and libgl1-mesa-dri: run the README's set-up "
    "command (it installs them) or `apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri`."
)


class MesaUnavailable(RuntimeError):
    """Mesa's EGL or llvmpipe driver is missing or refused to start."""


class EGLContext:
    """A current EGL context on llvmpipe, surfaceless or with a pbuffer "window".

    Creating one makes it current on the calling thread; PyOpenGL and
    moderngl calls made afterwards act on it.

    Parameters
    ----------
    width, height : int, optional
        When given, the context draws into an EGL pbuffer surface of that
        size (RGBA8, 24-bit depth, 8-bit stencil, single-sampled) as its
        default framebuffer; without them it has none (surfaceless).
        Measured on Mesa 22.3: the pbuffer is single-buffered
        (GL_DOUBLEBUFFER 0) yet starts with GL_DRAW_BUFFER GL_BACK and
        GL_READ_BUFFER GL_FRONT, and front and back name the same pixels;
        its colour buffer reports GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING
        GL_SRGB (GL_FRAMEBUFFER_SRGB is off, so values are stored linearly).
        Mesa draws it with y flipped (a window-system framebuffer), so its
        pixels differ slightly from a framebuffer object's for the same calls.
    """

    def __init__(self, width: int | None = None, height: int | None = None):
        os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
        # Force the software rasterizer even where a GPU driver exists.
        os.environ.setdefault("LIBGL_ALWAYS_SOFTWARE", "1")
        os.environ.setdefault("GALLIUM_DRIVER", "llvmpipe")
        try:
            egl = ctypes.CDLL("libEGL.so.1")
        except OSError as exc:
            raise MesaUnavailable(MISSING_MESA.format(why=exc)) from exc
        self._egl = egl
        vp = ctypes.c_void_p
        egl.eglGetProcAddress.restype = vp
        egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]
        egl.eglInitialize.argtypes = [vp, vp, vp]
        egl.eglBindAPI.argtypes = [ctypes.c_uint]
        egl.eglChooseConfig.argtypes = [vp, vp, vp, ctypes.c_int, vp]
        egl.eglCreateContext.restype = vp
        egl.eglCreateContext.argtypes = [vp, vp, vp, vp]
        egl.eglMakeCurrent.argtypes = [vp, vp, vp, vp]
        egl.eglDestroyContext.argtypes = [vp, vp]
        address = egl.eglGetProcAddress(b"eglGetPlatformDisplayEXT")
        if not address:
            raise MesaUnavailable(MISSING_MESA.format(why="no eglGetPlatformDisplayEXT"))
        get_display = ctypes.CFUNCTYPE(vp, ctypes.c_uint, vp, vp)(address)
        self.display = get_display(EGL_PLATFORM_SURFACELESS_MESA, None, None)
        major, minor = ctypes.c_int(), ctypes.c_int()
        if not self.display or not egl.eglInitialize(self.display, ctypes.byref(major), ctypes.byref(minor)):
            raise MesaUnavailable(MISSING_MESA.format(why="eglInitialize failed on the surfaceless platform"))
        if not egl.eglBindAPI(EGL_OPENGL_API):
            raise MesaUnavailable(MISSING_MESA.format(why="eglBindAPI(EGL_OPENGL_API) failed"))
        egl.eglCreatePbufferSurface.restype = vp
        egl.eglCreatePbufferSurface.argtypes = [vp, vp, vp]
        self.surface = None
        if width is None:
            attrs = (ctypes.c_int * 5)(EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE)
        else:
            attrs = (ctypes.c_int * 19)(EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                        EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                        EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8, EGL_SAMPLES, 0, EGL_NONE)
        config, count = ctypes.c_void_p(), ctypes.c_int()
        if not egl.eglChooseConfig(self.display, attrs, ctypes.byref(config), 1, ctypes.byref(count)) or not count.value:
            raise MesaUnavailable(MISSING_MESA.format(why="no EGL config for desktop OpenGL"))
        self.config = config
        if width is not None:
            self.surface = self._pbuffer(width, height)
        self.context = egl.eglCreateContext(self.display, config, None, None)
        if not self.context:
            raise MesaUnavailable(MISSING_MESA.format(why="eglCreateContext failed"))
        self.make_current()

    def _pbuffer(self, width: int, height: int):
        """A new pbuffer surface of this context's config."""
        size = (ctypes.c_int * 5)(EGL_WIDTH, int(width), EGL_HEIGHT, int(height), EGL_NONE)
        surface = self._egl.eglCreatePbufferSurface(self.display, self.config, size)
        if not surface:
            raise MesaUnavailable(MISSING_MESA.format(why="eglCreatePbufferSurface failed"))
        return surface

    def resize(self, width: int, height: int) -> None:
        """Give the context a new pbuffer "window" of ``width`` x ``height`` (the old one is destroyed).

        The new surface is made current with the same context, so every object
        and all state stay. Measured on Mesa 22.3: the viewport and scissor box
        keep their values (only a context's first make-current sets them); the
        new pbuffer's colour, depth and stencil read back as 0; GL_DRAW_BUFFER
        keeps the context's value when the window is bound, but GL_READ_BUFFER
        becomes the new surface's default (GL_FRONT), and with a framebuffer
        object bound both window buffers are the new surface's defaults.
        """
        if self.surface is None:
            raise ValueError("a surfaceless EGLContext has no window to resize")
        old, self.surface = self.surface, self._pbuffer(width, height)
        self.make_current()
        self._egl.eglDestroySurface.argtypes = [ctypes.c_void_p, ctypes.c_void_p]
        self._egl.eglDestroySurface(self.display, old)

    def make_current(self) -> None:
        """Make this context current on the calling thread."""
        if not self._egl.eglMakeCurrent(self.display, self.surface, self.surface, self.context):
            raise MesaUnavailable(MISSING_MESA.format(why="eglMakeCurrent failed"))

    def release(self) -> None:
        """Destroy the context and its pbuffer (nothing is current afterwards)."""
        if self.context:
            self._egl.eglMakeCurrent(self.display, None, None, None)
            self._egl.eglDestroyContext(self.display, self.context)
            self.context = None
        if self.surface is not None:
            self._egl.eglDestroySurface.argtypes = [ctypes.c_void_p, ctypes.c_void_p]
            self._egl.eglDestroySurface(self.display, self.surface)
            self.surface = None
