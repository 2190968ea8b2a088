"""Texture formats, targets and the per-base-format texture environments through the GL path, against Mesa.

A full-viewport quad textured from a 16-texel mip chain (uploaded as RGBA
bytes, so GL converts to each internal format), with glColor and
GL_TEXTURE_ENV_COLOR set, under REPLACE, MODULATE, DECAL, BLEND and ADD;
1D, 2D, 3D and rectangle targets; MIRRORED_REPEAT and CLAMP; the unit's
GL_TEXTURE_LOD_BIAS. Every pixel compared.
"""
import itertools
import os

import numpy as np
import pytest

import pygl_soft
from pygl_soft import GL as S
from pygl_soft.core import enums as E

W = H = 32
FORMATS = (E.GL_RGBA8, E.GL_RGB8, E.GL_LUMINANCE8, E.GL_ALPHA8, E.GL_LUMINANCE8_ALPHA8, E.GL_INTENSITY8, E.GL_R8,
           E.GL_RG8, E.GL_RGBA4, E.GL_RGB565, E.GL_RGBA16F, E.GL_RGBA32F, E.GL_SRGB8_ALPHA8, E.GL_RGBA16)
MODES = (E.GL_REPLACE, E.GL_MODULATE, E.GL_DECAL, E.GL_BLEND, E.GL_ADD)
CONFIGS = {  # target, min filter, mag filter, wrap, unit LOD bias
    "2D-trilinear": (E.GL_TEXTURE_2D, E.GL_LINEAR_MIPMAP_LINEAR, E.GL_LINEAR, E.GL_REPEAT, 0.0),
    "2D-nearest-clamp-bias": (E.GL_TEXTURE_2D, E.GL_NEAREST_MIPMAP_LINEAR, E.GL_NEAREST, E.GL_CLAMP, 0.75),
    "1D-mirrored": (E.GL_TEXTURE_1D, E.GL_LINEAR_MIPMAP_NEAREST, E.GL_LINEAR, E.GL_MIRRORED_REPEAT, 0.0),
    "3D-bias": (E.GL_TEXTURE_3D, E.GL_LINEAR_MIPMAP_LINEAR, E.GL_LINEAR, E.GL_REPEAT, -0.5),
    "RECT": (E.GL_TEXTURE_RECTANGLE, E.GL_LINEAR, E.GL_LINEAR, E.GL_CLAMP_TO_EDGE, 0.0),
}
LONG = os.environ.get("PYGL_LONG") == "1"


def _scene(g, ifmt, mode, target, minf, magf, wrap, bias):
    rng = np.random.default_rng(7)
    g.glBindTexture(target, g.glGenTextures(1))
    size, level = 16, 0
    while size >= 1:
        if target == E.GL_TEXTURE_1D:
            img = rng.integers(0, 256, (size, 4), dtype=np.uint8)
            g.glTexImage1D(target, level, ifmt, size, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, img)
        elif target == E.GL_TEXTURE_3D:
            img = rng.integers(0, 256, (size, size, size, 4), dtype=np.uint8)
            g.glTexImage3D(target, level, ifmt, size, size, size, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, img)
        else:
            img = rng.integers(0, 256, (size, size, 4), dtype=np.uint8)
            g.glTexImage2D(target, level, ifmt, size, size, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, img)
        if target == E.GL_TEXTURE_RECTANGLE:
            break
        size //= 2
        level += 1
    g.glTexParameteri(target, E.GL_TEXTURE_MIN_FILTER, minf)
    g.glTexParameteri(target, E.GL_TEXTURE_MAG_FILTER, magf)
    for pname in (E.GL_TEXTURE_WRAP_S, E.GL_TEXTURE_WRAP_T, E.GL_TEXTURE_WRAP_R):
        g.glTexParameteri(target, pname, wrap)
    g.glEnable(target)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, mode)
    g.glTexEnvfv(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_COLOR, np.array([0.2, 0.9, 0.4, 0.6], np.float32))
    if bias:
        g.glTexEnvf(E.GL_TEXTURE_FILTER_CONTROL, E.GL_TEXTURE_LOD_BIAS, bias)
    g.glColor4f(0.3, 0.6, 0.9, 0.7)
    scale = 16.0 if target == E.GL_TEXTURE_RECTANGLE else 1.0
    g.glBegin(E.GL_QUADS)
    for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
        g.glTexCoord3f((x * 2 - 0.25) * scale, (y * 0.5 + 0.125) * scale, 0.375)
        g.glVertex2f(2 * x - 1, 2 * y - 1)
    g.glEnd()
    return g.glReadPixels(0, 0, W, H, E.GL_RGBA, E.GL_UNSIGNED_BYTE)


def _cases():
    out = []
    for name, cfg in CONFIGS.items():
        fmts = FORMATS if (LONG or name == "2D-trilinear") else FORMATS[::4]
        for ifmt, mode in itertools.product(fmts, MODES):
            out.append(pytest.param(ifmt, mode, cfg, id=f"{name}-0x{ifmt:04X}-0x{mode:04X}"))
    return out


@pytest.mark.mesa
@pytest.mark.parametrize("ifmt,mode,cfg", _cases())
def test_format_env_target_pixel_exact(mesa, ifmt, mode, cfg):
    from pygl_soft.reference import fresh_mesa

    pygl_soft.create_context(W, H)
    gl = fresh_mesa(W, H)
    ours, theirs = _scene(S, ifmt, mode, *cfg), _scene(gl, ifmt, mode, *cfg)
    assert S.glGetError() == gl.glGetError() == 0
    a = np.frombuffer(ours, np.uint8).astype(int)
    b = np.frombuffer(theirs, np.uint8).astype(int)
    assert np.abs(a - b).max() == 0, int((np.abs(a - b).reshape(H, W, 4).max(-1) > 0).sum())
