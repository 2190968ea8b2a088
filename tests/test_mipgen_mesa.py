"""glGenerateMipmap: pygl_soft.soft.mipgen against real Mesa llvmpipe, byte for byte.

The cases live in conformance/mipgen_cases.py (each uploads random texels,
calls glGenerateMipmap on Mesa, and compares every level with
``generate_mipmaps`` run on Mesa's own level 0). Known inexact cases live in
EXPECTED_FAILURES with their figures: the test checks they do not get worse
and that they still fail. ``PYGL_LONG=1`` runs the long sweep, which the
conformance command also runs.
"""
from __future__ import annotations

import numpy as np
import pytest

from conformance.mipgen_cases import *  # noqa: F401,F403
from conformance.mipgen_cases import (CASES, EXPECTED_FAILURES, FORMATS, E, generate_mipmaps, lookup,
                                      mipmap_path, run_case, _format, _num_levels, _random_client, _read_level, _to_stored, _upload)


@pytest.fixture(scope="module", autouse=True)
def _default_mesa_state(mesa):
    """Start this module on a fresh llvmpipe context.

    Uploads and read-backs here rely on default pixel-transfer, pixel-store
    and buffer-binding state, which other test modules (the state fuzzer)
    leave changed; a new context restores every default at once.
    """
    from pygl_soft.reference import fresh_mesa

    yield fresh_mesa()


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_generate_mipmap_matches_mesa(mesa_clean, case):
    figures = run_case(mesa_clean, case)
    if case.id in EXPECTED_FAILURES:
        share, max_diff, reason = EXPECTED_FAILURES[case.id]
        assert figures.share < 1.0, f"{case.id} is exact now ({figures}): remove it from EXPECTED_FAILURES"
        assert figures.share >= share - 1e-4 and figures.max_diff <= max_diff, \
            f"{case.id} got worse: {figures} (recorded {share:.4f}, {max_diff}; {reason})"
    else:
        assert figures.share == 1.0, f"{case.id}: {figures}"


def test_expected_failures_are_cases():
    ids = {c.id for c in CASES}
    assert set(EXPECTED_FAILURES) <= ids


# ------------------------------------------------------------ paths and errors
@pytest.mark.parametrize("name, path", [
    ("RGBA8", "aos"), ("RGB565", "aos"), ("LUMINANCE4_ALPHA4", "aos"), ("RGBA16", "soa"),
    ("RGB10_A2", "soa"), ("SRGB8_ALPHA8", "soa"), ("SLUMINANCE8", "cpu_ub"), ("SR8", "cpu_ub"),
    ("RGB9_E5", "cpu_rgb9e5"), ("R11F_G11F_B10F", "soa"), ("DEPTH_COMPONENT24", "soa"),
])
def test_paths(name, path):
    ifmt_enum, fmt, typ, _ = FORMATS[name]
    assert mipmap_path(lookup(ifmt_enum, fmt, typ)) == path


def test_skip_decode_paths():
    assert mipmap_path(lookup(E.GL_SRGB8_ALPHA8), srgb_decode=False) == "aos"
    assert mipmap_path(lookup(E.GL_SLUMINANCE8), srgb_decode=False) == "aos"


@pytest.mark.parametrize("ifmt, fmt, typ", [
    (E.GL_RGBA8UI, E.GL_RGBA_INTEGER, E.GL_UNSIGNED_BYTE),
    (E.GL_R32I, E.GL_RED_INTEGER, E.GL_INT),
    (E.GL_RGB10_A2UI, E.GL_RGBA_INTEGER, E.GL_UNSIGNED_INT_2_10_10_10_REV),
    (E.GL_DEPTH24_STENCIL8, E.GL_DEPTH_STENCIL, E.GL_UNSIGNED_INT_24_8),
    (E.GL_DEPTH32F_STENCIL8, E.GL_DEPTH_STENCIL, E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV),
])
def test_refused_formats(mesa_clean, ifmt, fmt, typ):
    """Mesa: GL_INVALID_OPERATION and no levels; the model refuses too."""
    from OpenGL.raw.GL.VERSION.GL_1_0 import glTexImage2D

    gl = mesa_clean
    tex = int(gl.glGenTextures(1))
    gl.glBindTexture(E.GL_TEXTURE_2D, tex)
    try:
        glTexImage2D(E.GL_TEXTURE_2D, 0, ifmt, 4, 4, 0, fmt, typ, None)
        assert gl.glGetError() == 0
        gl.glGenerateMipmap(E.GL_TEXTURE_2D)
        assert gl.glGetError() == E.GL_INVALID_OPERATION
        assert int(gl.glGetTexLevelParameteriv(E.GL_TEXTURE_2D, 1, E.GL_TEXTURE_WIDTH)) == 0
    finally:
        gl.glDeleteTextures([tex])
    f = lookup(ifmt, fmt, typ)
    with pytest.raises(ValueError):
        generate_mipmaps(f, E.GL_TEXTURE_2D, np.zeros((1, 4, 4, f.channels), f.dtype), 2)


def test_too_many_levels():
    f = lookup(E.GL_RGBA8)
    with pytest.raises(ValueError):
        generate_mipmaps(f, E.GL_TEXTURE_2D, np.zeros((1, 4, 4, 4), np.uint8), 3)
    assert generate_mipmaps(f, E.GL_TEXTURE_2D, np.zeros((1, 4, 4, 4), np.uint8), 0) == []


@pytest.mark.parametrize("name, size", [("RGBA8", (33, 20)), ("RGBA32F", (5, 7)), ("SLUMINANCE8", (13, 6))])
def test_generate_mipmap_parameter(mesa_clean, name, size):
    """GL_GENERATE_MIPMAP = GL_TRUE: the upload of the base level builds the
    same levels as glGenerateMipmap."""
    gl = mesa_clean
    ifmt_enum, fmt, typ, kind = FORMATS[name]
    w, h = size
    data = _random_client(np.random.default_rng(7), kind, fmt, typ, w * h)
    tex = int(gl.glGenTextures(1))
    gl.glBindTexture(E.GL_TEXTURE_2D, tex)
    try:
        gl.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 1)
        gl.glPixelStorei(E.GL_PACK_ALIGNMENT, 1)
        gl.glTexParameteri(E.GL_TEXTURE_2D, E.GL_GENERATE_MIPMAP, E.GL_TRUE)
        _upload(gl, E.GL_TEXTURE_2D, 0, ifmt_enum, w, h, 1, fmt, typ, data)
        assert gl.glGetError() == 0
        levels, lvl = [], 0
        while (raw := _read_level(gl, E.GL_TEXTURE_2D, lvl, fmt, typ)) is not None:
            levels.append(raw)
            lvl += 1
    finally:
        gl.glDeleteTextures([tex])
        gl.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 4)
        gl.glPixelStorei(E.GL_PACK_ALIGNMENT, 4)
    f = lookup(ifmt_enum, fmt, typ)
    stored = [_to_stored(f, name, lv, fmt, typ) for lv in levels]
    assert len(stored) == _num_levels(E.GL_TEXTURE_2D, w, h, 1)
    model = generate_mipmaps(f, E.GL_TEXTURE_2D, stored[0], len(stored) - 1)
    for mine, ref in zip(model, stored[1:]):
        assert np.array_equal(mine.view(np.uint8), ref.view(np.uint8))


if __name__ == "__main__":  # a per-case table: python tests/test_mipgen_mesa.py
    from pygl_soft.reference import open_mesa

    gl = open_mesa()
    for c in CASES:
        print(f"{c.id:48s} {run_case(gl, c)}")
