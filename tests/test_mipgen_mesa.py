"""glGenerateMipmap: pygl_soft.soft.mipgen against real Mesa llvmpipe, byte for byte.

The cases live in conformance/mipgen_cases.py (each uploads random texels,
calls glGenerateMipmap on Mesa, and compares every level with
``generate_mipmaps`` run on Mesa's own level 0). Known inexact cases live in
EXPECTED_FAILURES with their figures: the test checks they do not get worse
and that they still fail. ``PYGL_LONG=1`` runs the long sweep, which the
conformance command also runs.
"""
from __future__ import annotations

import ctypes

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


# ------------------------------------------------------------ the emulator, stale 1-D array levels
_1D = E.GL_TEXTURE_1D_ARRAY
_PRESETS = {  # texture parameters set before the level-0 upload
    "default": [],
    "min-lml": [(E.GL_TEXTURE_MIN_FILTER, E.GL_LINEAR_MIPMAP_LINEAR)],  # allocate_full_mipmap: chain
    "min-linear": [(E.GL_TEXTURE_MIN_FILTER, E.GL_LINEAR)],
    "max-level-3": [(E.GL_TEXTURE_MAX_LEVEL, 3)],  # allocate_full_mipmap: chain
    "max-level-1": [(E.GL_TEXTURE_MAX_LEVEL, 1)],
    "generate-mipmap": [(E.GL_GENERATE_MIPMAP, E.GL_TRUE)],  # the upload generates (full chain)
}


def _emulate_1d_array(gl, soft, name, size, preset, twice, sub_level1=False):
    """Run the same calls on Mesa (``soft`` False) or pygl_soft; every level's bytes."""
    ifmt_enum, fmt, typ, kind = FORMATS[name]
    w, layers = size
    data = np.ascontiguousarray(_random_client(np.random.default_rng(3), kind, fmt, typ, w * layers))
    tex = 1 if soft else int(gl.glGenTextures(1))
    gl.glBindTexture(_1D, tex)
    try:
        gl.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 1)
        gl.glPixelStorei(E.GL_PACK_ALIGNMENT, 1)
        for pname, value in _PRESETS[preset]:
            gl.glTexParameteri(_1D, pname, value)
        if soft:
            gl.glTexImage2D(_1D, 0, ifmt_enum, w, layers, 0, fmt, typ, data)
        else:
            _upload(gl, _1D, 0, ifmt_enum, w, layers, 1, fmt, typ, data)
        for i in range(1 + twice):
            gl.glGenerateMipmap(_1D)
            if sub_level1 and i == 0:  # texels 1-2 of level 1, every layer
                patch = np.ascontiguousarray(data.reshape(layers, w, -1)[:, -2:][::-1])
                if soft:
                    gl.glTexSubImage2D(_1D, 1, 1, 0, 2, layers, fmt, typ, patch)
                else:
                    from OpenGL.raw.GL.VERSION.GL_1_1 import glTexSubImage2D
                    glTexSubImage2D(_1D, 1, 1, 0, 2, layers, fmt, typ, patch.ctypes.data_as(ctypes.c_void_p))
        assert gl.glGetError() == 0
        out, level = [], 0
        while True:
            if soft:
                lw = int(gl.glGetTexLevelParameteriv(_1D, level, E.GL_TEXTURE_WIDTH))
                if lw == 0:
                    break
                buf = np.zeros((layers, lw) + data.shape[1:], data.dtype)
                gl.glGetTexImage(_1D, level, fmt, typ, buf)
            else:
                buf = _read_level(gl, _1D, level, fmt, typ)
                if buf is None:
                    break
            out.append(buf.tobytes())
            level += 1
        return out
    finally:
        if not soft:
            gl.glDeleteTextures([tex])
        gl.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 4)
        gl.glPixelStorei(E.GL_PACK_ALIGNMENT, 4)


@pytest.mark.parametrize("twice", [False, True], ids=["once", "twice"])
@pytest.mark.parametrize("preset", list(_PRESETS))
@pytest.mark.parametrize("size", [(13, 2), (7, 5), (8, 3), (7, 1)], ids=lambda s: "x".join(map(str, s)))
@pytest.mark.parametrize("name", ["SLUMINANCE8", "SRG8", "RGB9_E5", "LUMINANCE8", "RGBA16F"])
def test_emulator_1d_array_levels(mesa_clean, soft, name, size, preset, twice):
    """pygl_soft's glGenerateMipmap on 1-D arrays reads back as Mesa's, byte for byte.

    Where Mesa leaves the levels in a stale resource (odd width, several
    layers, no chain allocated with level 0) they read as zeros on the blit
    path and scrambled on the CPU path; a MIN_FILTER with mipmaps or a
    MAX_LEVEL set before the upload allocates the chain and avoids it.
    """
    ref = _emulate_1d_array(mesa_clean, False, name, size, preset, twice)
    mine = _emulate_1d_array(soft, True, name, size, preset, twice)
    assert len(mine) == len(ref)
    assert mine == ref


@pytest.mark.parametrize("size", [(13, 2), (8, 3)], ids=lambda s: "x".join(map(str, s)))
@pytest.mark.parametrize("name", ["SLUMINANCE8", "LUMINANCE8"])
def test_emulator_1d_array_subimage_into_stale_level(mesa_clean, soft, name, size):
    """glTexSubImage into a stale level 1 writes the rows levels 2, 3... share
    too, and a second blit glGenerateMipmap leaves them (it renders into the
    object's resource); the CPU path rewrites them from level 0."""
    ref = _emulate_1d_array(mesa_clean, False, name, size, "default", True, sub_level1=True)
    mine = _emulate_1d_array(soft, True, name, size, "default", True, sub_level1=True)
    assert mine == ref


def test_stale_readback_shows_the_smallest_level_reaching_each_texel():
    """The measured 13-texel pattern: level 1 reads [L3[0], L2[1], L2[2], L1[3], L1[4], L1[5]]."""
    from pygl_soft.core.mipmap_mesa_bugs import stale_1d_array_readback

    levels = [np.full((1, 2, w, 1), lvl, np.uint8) for lvl, w in ((1, 6), (2, 3), (3, 1))]
    out = stale_1d_array_readback(levels)
    assert out[0][0, 0, :, 0].tolist() == [3, 2, 2, 1, 1, 1]
    assert out[1][0, 1, :, 0].tolist() == [3, 2, 2]
    assert out[2][0, 0, :, 0].tolist() == [3]


@pytest.mark.parametrize("srgb_decode", [True, False])
def test_cpu_fallback_agrees_with_the_device(srgb_decode):
    """core's blit-or-CPU decision is the one the soft device filters by."""
    from pygl_soft.core.mipmap_mesa_bugs import uses_cpu_fallback

    for name, (ifmt_enum, fmt, typ, _) in FORMATS.items():
        f = lookup(ifmt_enum, fmt, typ)
        path = mipmap_path(f, srgb_decode)
        if path != "none":
            assert uses_cpu_fallback(f, srgb_decode) == path.startswith("cpu"), name


if __name__ == "__main__":  # a per-case table: python tests/test_mipgen_mesa.py
    from pygl_soft.reference import open_mesa

    gl = open_mesa()
    for c in CASES:
        print(f"{c.id:48s} {run_case(gl, c)}")
