"""Issue one recorded GL call on Mesa, the way PyOpenGL would.

PyOpenGL's image wrappers only know the client types of their
``TYPE_TO_ARRAYTYPE`` table: glTexImage*, glTexSubImage* and glGetTexImage
with GL_UNSIGNED_INT_10F_11F_11F_REV, 5_9_9_9_REV, 24_8,
FLOAT_32_UNSIGNED_INT_24_8_REV (or an unknown type) raise before reaching GL.
pygl_soft accepts those types; to compare it with Mesa, :func:`call` issues
such calls through PyOpenGL's raw entry points, preceded by the same
glPixelStorei calls the wrapper would have made.
"""
from __future__ import annotations

import ctypes

import numpy as np

#: name -> (index of the type argument, image rank PyOpenGL uses for its pack reset)
IMAGE_CALLS = {
    "glTexImage1D": (6, 2), "glTexImage2D": (7, 3), "glTexImage3D": (8, 4),
    "glTexSubImage1D": (5, 2), "glTexSubImage2D": (7, 3), "glTexSubImage3D": (9, 4),
}


def _known_types():
    from OpenGL import images

    return set(images.TYPE_TO_ARRAYTYPE)


def _raw(name):
    import importlib

    for version in ("GL_1_0", "GL_1_1", "GL_1_2", "GL_1_3", "GL_3_0", "GL_3_3", "GL_4_5"):
        module = importlib.import_module(f"OpenGL.raw.GL.VERSION.{version}")
        if hasattr(module, name):
            return getattr(module, name)
    raise AttributeError(name)


def _pack_reset(gl, rank: int) -> None:
    """PyOpenGL's setupDefaultTransferMode + rankPacking (OpenGL/GL/images.py)."""
    gl.glPixelStorei(gl.GL_PACK_SWAP_BYTES, 0)
    gl.glPixelStorei(gl.GL_PACK_LSB_FIRST, 0)
    if rank == 2:
        gl.glPixelStorei(gl.GL_PACK_ROW_LENGTH, 0)
        gl.glPixelStorei(gl.GL_PACK_SKIP_ROWS, 0)
    elif rank == 3:
        gl.glPixelStorei(gl.GL_PACK_SKIP_IMAGES, 0)
        gl.glPixelStorei(gl.GL_PACK_IMAGE_HEIGHT, 0)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)


def call(gl, name: str, args: tuple):
    """Call ``name(*args)`` on the reference device ``gl`` (PyOpenGL's ``OpenGL.GL``)."""
    if name in IMAGE_CALLS:
        index, rank = IMAGE_CALLS[name]
        if int(args[index]) not in _known_types():
            _pack_reset(gl, rank)
            args = list(args)
            data = args[-1]
            if data is not None and not isinstance(data, (bytes, bytearray)):
                data = np.ascontiguousarray(data).tobytes()
            args[-1] = data
            return _raw(name)(*args)
    try:
        return getattr(gl, name)(*args)
    except (KeyError, ValueError):
        # PyOpenGL sizes getter outputs from its own table of pnames and
        # raises for one it does not know; GL itself answers (usually an
        # error). Ask GL directly with a 16-value output buffer.
        if name.startswith("glGet") and name.endswith(("iv", "fv", "Iiv", "Iuiv")):
            dtype = {"fv": np.float32, "Iuiv": np.uint32}.get(name[-4:] if name.endswith("Iuiv") else name[-2:],
                                                               np.int32)
            out = np.zeros(16, dtype=dtype)
            _raw(name)(*args, out.ctypes.data_as(ctypes.c_void_p))
            return out[0]
        raise


def get_tex_image(gl, target: int, level: int, format: int, type: int, size: int) -> bytes:
    """glGetTexImage into a zero-initialised buffer of ``size`` bytes, for any type."""
    buf = np.full(size, 0xAB, dtype=np.uint8)
    _raw("glGetTexImage")(target, level, format, type, buf.ctypes.data_as(ctypes.c_void_p))
    return buf.tobytes()
