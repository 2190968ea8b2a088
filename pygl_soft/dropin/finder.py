"""The import hook: ``import OpenGL...`` in a program run by ``pygl-soft run`` resolves to pygl_soft.

:func:`install` puts a finder at the front of ``sys.meta_path`` and drops
any real ``OpenGL`` modules already imported. With ``glut_only`` (the Mesa
side of ``pygl-soft compare``) only ``OpenGL.GLUT`` is taken over: real
PyOpenGL draws on Mesa, and the headless GLUT gives it its window.
"""
from __future__ import annotations

import importlib.abc
import importlib.machinery
import sys

from . import pyopengl as P


class _Loader(importlib.abc.Loader):
    def __init__(self, finder, fullname):
        self.finder, self.fullname = finder, fullname

    def create_module(self, spec):
        return self.finder.build(self.fullname)

    def exec_module(self, module):
        pass


class DropInFinder(importlib.abc.MetaPathFinder):
    """Builds the drop-in ``OpenGL`` modules on first import (see :mod:`.pyopengl`)."""

    def __init__(self, glut_only: bool = False):
        self.glut_only = glut_only
        self._gl_ns = None

    def _ours(self, fullname: str) -> bool:
        if self.glut_only:
            return fullname == "OpenGL.GLUT" or fullname.startswith("OpenGL.GLUT.")
        return fullname == "OpenGL" or fullname.startswith("OpenGL.")

    def find_spec(self, fullname, path=None, target=None):
        if not self._ours(fullname):
            return None
        return importlib.machinery.ModuleSpec(fullname, _Loader(self, fullname), is_package=True)

    def build(self, fullname: str):
        parts = fullname.split(".")
        if fullname == "OpenGL":
            return P.make_module("OpenGL", dict(P.FLAGS, __version__="3.1.10"), package=True,
                                 doc="PyOpenGL's configuration flags (pygl_soft drop-in)")
        if fullname == "OpenGL.error":
            return P.make_module(fullname, P.error_namespace())
        if fullname == "OpenGL.version":
            return P.make_module(fullname, {"__version__": "3.1.10"})
        if fullname == "OpenGL.GL":
            return P.make_module(fullname, self.gl_namespace(), package=True, doc="pygl_soft as OpenGL.GL")
        if parts[:2] == ["OpenGL", "GL"]:
            return self._gl_submodule(fullname, parts[2:])
        if fullname == "OpenGL.GLU" or fullname.startswith("OpenGL.GLU."):
            return P.make_module(fullname, P.glu_namespace(), package=True, doc="pygl_soft.GLU as OpenGL.GLU")
        if fullname == "OpenGL.GLUT" or fullname.startswith("OpenGL.GLUT."):
            return P.make_module(fullname, P.glut_namespace(), package=True,
                                 doc="pygl_soft's headless GLUT as OpenGL.GLUT")
        raise ImportError(f"{fullname} is not provided by pygl_soft's drop-in PyOpenGL "
                          "(it offers OpenGL, OpenGL.GL and its extension modules, OpenGL.GLU, OpenGL.GLUT, "
                          "OpenGL.error)", name=fullname)

    def gl_namespace(self) -> dict:
        if self._gl_ns is None:
            flags = sys.modules.get("OpenGL")
            checking = bool(getattr(flags, "ERROR_CHECKING", True))
            self._gl_ns = P.gl_namespace(checking)
        return self._gl_ns

    def _gl_submodule(self, fullname: str, rest: list):
        ns = self.gl_namespace()
        if len(rest) == 1 and (P.is_vendor(rest[0]) or rest[0] == "VERSION"):
            return P.make_module(fullname, {}, package=True)
        if len(rest) == 2 and rest[0] == "VERSION":
            return P.make_module(fullname, ns)
        if len(rest) == 2 and P.is_vendor(rest[0]):
            return P.make_module(fullname, P.extension_namespace(ns, rest[0], rest[1]))
        raise ImportError(f"{fullname} is not provided by pygl_soft's drop-in PyOpenGL", name=fullname)


def install(glut_only: bool = False) -> DropInFinder:
    """Make ``import OpenGL...`` resolve to pygl_soft (only ``OpenGL.GLUT`` with ``glut_only``)."""
    finder = DropInFinder(glut_only)
    for name in list(sys.modules):
        if finder._ours(name):
            del sys.modules[name]
    sys.meta_path.insert(0, finder)
    return finder
