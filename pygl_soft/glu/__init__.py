"""GLU for pygl_soft: libGLU 9.0.2's results, computed in Python, issuing GL calls to pygl_soft.GL.

Modules: :mod:`.matrices` (projection and viewing helpers, gluErrorString),
:mod:`.mipmaps` (gluScaleImage, gluBuild*DMipmaps), :mod:`.quadrics`;
:mod:`._backend` selects the GL namespace the calls go to.
"""
from .constants import *  # noqa: F401,F403
from .constants import __all__ as _constants_all
from .matrices import *  # noqa: F401,F403
from .matrices import __all__ as _matrices_all
from .mipmaps import *  # noqa: F401,F403
from .mipmaps import __all__ as _mipmaps_all
from .quadrics import *  # noqa: F401,F403
from .quadrics import __all__ as _quadrics_all

__all__ = list(_constants_all) + list(_matrices_all) + list(_mipmaps_all) + list(_quadrics_all)
