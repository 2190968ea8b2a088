"""pygl_soft dressed as PyOpenGL: what ``import OpenGL...`` gives a program run by ``pygl-soft run``.

The modules keep PyOpenGL's conventions:

- ``OpenGL`` carries the configuration flags (``ERROR_CHECKING`` and the
  others); as in PyOpenGL, ``ERROR_CHECKING`` is read when ``OpenGL.GL`` is
  first imported.
- ``OpenGL.GL``: with error checking on, every call is followed by a
  check of the error flag, and a GL error raises
  :class:`GLError` (``err``, ``baseOperation``, ``pyArgs``, ``cArgs``,
  ``description``) as PyOpenGL's ``_ErrorChecker`` does. Between glBegin
  and glEnd nothing is checked (PyOpenGL's ``onBegin`` / ``onEnd``), so an
  error raised there is reported by glEnd.
- ``OpenGL.GL.<VENDOR>.<extension>`` (``OpenGL.GL.ARB.multitexture``)
  gives the suffixed names (glActiveTextureARB, GL_TEXTURE0_ARB) as the
  core calls they became, and ``glInit<Extension><VENDOR>()`` (True);
  ``OpenGL.GL.VERSION.GL_1_3`` and the like give the core names.
- ``OpenGL.GLU`` is :mod:`pygl_soft.GLU`, ``OpenGL.GLUT`` the headless GLUT
  (:mod:`pygl_soft.glut`), ``OpenGL.error`` the exception classes.

Every name PyOpenGL exports exists (:mod:`.names`): a call pygl_soft does
not implement yet raises NotImplementedError naming it, never a bare
NameError or a silent wrong image.
"""
from __future__ import annotations

import functools
import re
import types

from . import names

#: OpenGL's configuration flags and their defaults (PyOpenGL 3.1, OpenGL/__init__.py)
FLAGS = {
    "ERROR_CHECKING": True, "ERROR_LOGGING": False, "ERROR_ON_COPY": False, "ARRAY_SIZE_CHECKING": True,
    "STORE_POINTERS": True, "WARN_ON_FORMAT_UNAVAILABLE": False, "FORWARD_COMPATIBLE_ONLY": False,
    "SIZE_1_ARRAY_UNPACK": True, "USE_ACCELERATE": True, "CONTEXT_CHECKING": False, "FULL_LOGGING": False,
    "ALLOW_NUMPY_SCALARS": False, "UNSIGNED_BYTE_IMAGES_AS_STRING": True, "MODULE_ANNOTATIONS": False,
    "TYPE_ANNOTATIONS": False,
}

#: libGLU's gluErrorString texts, which PyOpenGL puts in GLError.description
ERROR_STRINGS = {
    0x0500: b"invalid enumerant", 0x0501: b"invalid value", 0x0502: b"invalid operation",
    0x0503: b"stack overflow", 0x0504: b"stack underflow", 0x0505: b"out of memory",
    0x0506: b"invalid framebuffer operation",
}


class Error(Exception):
    """Base class of PyOpenGL's exceptions."""


class NoContext(Error):
    """A GL call without a current context."""


class CopyError(Error):
    """An array would have to be copied (ERROR_ON_COPY)."""


class NullFunctionError(Error):
    """A GL function that is not available."""


class GLError(Error):
    """A GL error reported after a call, with PyOpenGL's attributes."""

    def __init__(self, err=None, result=None, cArguments=None, baseOperation=None, pyArgs=None, cArgs=None,
                 description=None):
        super().__init__(err)
        self.err, self.result, self.cArguments = err, result, cArguments
        self.baseOperation, self.pyArgs, self.cArgs, self.description = baseOperation, pyArgs, cArgs, description

    def __str__(self):
        name = getattr(self.baseOperation, "__name__", self.baseOperation)
        return (f"GLError(\n\terr = {self.err},\n\tdescription = {self.description!r},\n\t"
                f"baseOperation = {name},\n\tpyArgs = {self.pyArgs!r}\n)")

    __repr__ = __str__


class GLUError(Error):
    """A GLU error."""


class GLUTError(Error):
    """A GLUT error."""


def not_implemented(name: str):
    """A stand-in for a call pygl_soft does not implement: it raises an error naming the call."""
    def call(*args, **kwargs):
        raise NotImplementedError(f"{name} is not implemented by pygl_soft (yet); the program called it")

    call.__name__ = call.__qualname__ = name
    call.__doc__ = f"{name}: not implemented by pygl_soft; calling it raises NotImplementedError."
    return call


class ErrorChecker:
    """PyOpenGL's ``_ErrorChecker``: after each call, a GL error becomes :class:`GLError`."""

    def __init__(self):
        self.in_begin = False

    def check(self, fn, args, result):
        if self.in_begin:
            return
        import pygl_soft

        try:
            ctx = pygl_soft.current_context()
        except RuntimeError:  # no window yet: the call itself raised already
            return
        if ctx.error == 0:
            return
        code, ctx.error = int(ctx.error), 0
        raise GLError(err=code, result=result, baseOperation=fn, pyArgs=args, cArgs=args,
                      description=ERROR_STRINGS.get(code, b"unknown error"))


def _checked(fn, checker: ErrorChecker, name: str):
    @functools.wraps(fn)
    def call(*args, **kwargs):
        if name == "glBegin":
            checker.in_begin = True
        elif name == "glEnd":
            checker.in_begin = False
        result = fn(*args, **kwargs)
        checker.check(call, args, result)
        return result

    return call


def _frame_ending(fn):
    """glFlush / glFinish: they end a frame of a single-buffered GLUT window."""
    @functools.wraps(fn)
    def call(*args, **kwargs):
        result = fn(*args, **kwargs)
        from .. import glut

        glut.frame_hook()
        return result

    return call


def gl_namespace(error_checking: bool) -> dict:
    """Every name of ``OpenGL.GL``: pygl_soft's calls (checked, when asked) and constants, stubs for the rest."""
    from .. import GL

    ns = {name: value for name, value in names.GL_CONSTANTS.items()}
    checker = ErrorChecker()
    for name in dir(GL):
        if name.startswith("GL_"):
            ns[name] = getattr(GL, name)
    for name in names.GL_FUNCTIONS:
        if not hasattr(GL, name):
            ns[name] = not_implemented(name)
    for name in dir(GL):
        value = getattr(GL, name)
        if name.startswith("gl") and callable(value):
            if name in ("glFlush", "glFinish"):
                value = _frame_ending(value)
            ns[name] = _checked(value, checker, name) if error_checking and name != "glGetError" else value
    return ns


def make_module(name: str, namespace: dict, package: bool = False, doc: str = "") -> types.ModuleType:
    """A module object holding ``namespace``, with ``__all__`` its public names."""
    mod = types.ModuleType(name, doc)
    mod.__dict__.update(namespace)
    mod.__all__ = sorted(k for k in namespace if not k.startswith("_"))
    if package:
        mod.__path__ = []
    return mod


_VENDORS = ("ARB", "EXT", "NV", "ATI", "SGIS", "SGIX", "APPLE", "MESA", "IBM", "HP", "SUN", "INTEL", "KHR",
            "OES", "AMD", "SGI", "3DFX", "S3", "IMG", "WIN", "PGI", "REND", "INGR", "OML", "GREMEDY", "NVX")


def extension_namespace(gl_ns: dict, vendor: str, extension: str) -> dict:
    """``OpenGL.GL.<vendor>.<extension>``: the core names with the vendor's suffix, and glInit...()."""
    ns = {}
    for name, value in gl_ns.items():
        if name.startswith("gl"):
            ns[name + vendor] = value
        elif name.startswith("GL_"):
            ns[name + "_" + vendor] = value
    init = "glInit" + "".join(p.capitalize() for p in re.split(r"_+", extension) if p) + vendor
    ns[init] = lambda: True
    ns[init].__name__ = init
    return ns


def glu_namespace() -> dict:
    """``OpenGL.GLU``: pygl_soft.GLU's calls and constants, stubs for the rest."""
    ns = dict(names.GLU_CONSTANTS)
    try:
        from .. import GLU
    except ImportError:  # pragma: no cover - GLU is part of the package
        GLU = None
    for name in names.GLU_FUNCTIONS:
        ns[name] = getattr(GLU, name, None) or not_implemented(name)
    if GLU is not None:
        ns.update({k: getattr(GLU, k) for k in getattr(GLU, "__all__", [])})
    return ns


def glut_namespace() -> dict:
    """``OpenGL.GLUT``: the headless GLUT's calls and constants, stubs for the rest."""
    from .. import glut

    ns = {name: not_implemented(name) for name in names.GLUT_FUNCTIONS}
    ns.update({k: getattr(glut, k) for k in glut.__all__})
    return ns


def error_namespace() -> dict:
    return {"Error": Error, "GLError": GLError, "NoContext": NoContext, "CopyError": CopyError,
            "NullFunctionError": NullFunctionError, "GLUError": GLUError, "GLUTError": GLUTError}


def is_vendor(part: str) -> bool:
    return part in _VENDORS
