"""Texture names, binding, deletion and units, against Mesa."""
import numpy as np
import pytest

from pygl_soft.core import enums as E

TARGETS = [E.GL_TEXTURE_1D, E.GL_TEXTURE_2D, E.GL_TEXTURE_3D, E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_1D_ARRAY,
           E.GL_TEXTURE_2D_ARRAY, E.GL_TEXTURE_RECTANGLE]
BINDING = {
    E.GL_TEXTURE_1D: E.GL_TEXTURE_BINDING_1D, E.GL_TEXTURE_2D: E.GL_TEXTURE_BINDING_2D,
    E.GL_TEXTURE_3D: E.GL_TEXTURE_BINDING_3D, E.GL_TEXTURE_CUBE_MAP: E.GL_TEXTURE_BINDING_CUBE_MAP,
    E.GL_TEXTURE_1D_ARRAY: E.GL_TEXTURE_BINDING_1D_ARRAY, E.GL_TEXTURE_2D_ARRAY: E.GL_TEXTURE_BINDING_2D_ARRAY,
    E.GL_TEXTURE_RECTANGLE: E.GL_TEXTURE_BINDING_RECTANGLE,
}


def both(soft, mesa, script):
    """Run ``script(gl)`` on a fresh context of each device; return both transcripts."""
    from pygl_soft.reference import fresh_mesa

    fresh_mesa()
    return script(soft), script(mesa)


def transcript(gl, steps):
    out = []
    for name, *args in steps:
        result = getattr(gl, name)(*args)
        err = int(gl.glGetError())
        if isinstance(result, np.ndarray):
            result = result.tolist()
        elif result is not None and not isinstance(result, bytes):
            result = np.asarray(result).tolist()
        out.append((name, args, result, hex(err)))
    return out


def test_names_are_allocated_as_mesa_does(soft, mesa):
    steps = [("glGenTextures", 5), ("glDeleteTextures", [2, 4]), ("glGenTextures", 3),
             ("glBindTexture", E.GL_TEXTURE_2D, 100), ("glGenTextures", 2), ("glIsTexture", 1),
             ("glBindTexture", E.GL_TEXTURE_2D, 1), ("glIsTexture", 1), ("glIsTexture", 0), ("glIsTexture", 2),
             ("glIsTexture", 100), ("glIsTexture", 5000)]
    ours, theirs = both(soft, mesa, lambda gl: transcript(gl, steps))
    assert ours == theirs


def test_binding_rules(soft, mesa):
    steps = []
    for target in TARGETS:
        steps += [("glBindTexture", target, 7), ("glGetIntegerv", BINDING[target])]
    steps += [("glBindTexture", E.GL_TEXTURE_2D, 1), ("glBindTexture", E.GL_TEXTURE_3D, 1),
              ("glGetIntegerv", E.GL_TEXTURE_BINDING_3D), ("glBindTexture", E.GL_TEXTURE_CUBE_MAP_POSITIVE_X, 2),
              ("glBindTexture", E.GL_PROXY_TEXTURE_2D, 2), ("glBindTexture", 0x1234, 2),
              ("glBindTexture", E.GL_TEXTURE_2D, 0), ("glGetIntegerv", E.GL_TEXTURE_BINDING_2D)]
    ours, theirs = both(soft, mesa, lambda gl: transcript(gl, steps))
    assert ours == theirs


def test_delete_unbinds_from_every_unit(soft, mesa):
    steps = [("glGenTextures", 2), ("glActiveTexture", E.GL_TEXTURE3), ("glBindTexture", E.GL_TEXTURE_2D, 1),
             ("glActiveTexture", E.GL_TEXTURE0), ("glBindTexture", E.GL_TEXTURE_2D, 1),
             ("glBindTexture", E.GL_TEXTURE_3D, 2), ("glDeleteTextures", [1, 0, 77]),
             ("glGetIntegerv", E.GL_TEXTURE_BINDING_2D), ("glGetIntegerv", E.GL_TEXTURE_BINDING_3D),
             ("glActiveTexture", E.GL_TEXTURE3), ("glGetIntegerv", E.GL_TEXTURE_BINDING_2D),
             ("glIsTexture", 1), ("glBindTexture", E.GL_TEXTURE_3D, 1), ("glGetIntegerv", E.GL_TEXTURE_BINDING_3D)]
    ours, theirs = both(soft, mesa, lambda gl: transcript(gl, steps))
    assert ours == theirs


@pytest.mark.parametrize("unit", [0, 1, 7, 8, 31, 191, 192, 193, -1])
def test_active_texture_range(soft, mesa, unit):
    steps = [("glActiveTexture", E.GL_TEXTURE0 + unit), ("glGetIntegerv", E.GL_ACTIVE_TEXTURE)]
    ours, theirs = both(soft, mesa, lambda gl: transcript(gl, steps))
    assert ours == theirs


def test_gen_textures_counts_like_pyopengl(soft, mesa):
    for gl in (soft, mesa):
        with pytest.raises(ValueError):
            gl.glGenTextures(-1)
    empty = [gl.glGenTextures(0) for gl in (soft, mesa)]
    assert [(e.dtype, e.shape) for e in empty] == [(np.dtype(np.uint32), (0,))] * 2


LIMITS = [E.GL_MAX_TEXTURE_SIZE, E.GL_MAX_3D_TEXTURE_SIZE, E.GL_MAX_CUBE_MAP_TEXTURE_SIZE,
          E.GL_MAX_ARRAY_TEXTURE_LAYERS, E.GL_MAX_TEXTURE_UNITS, E.GL_MAX_TEXTURE_IMAGE_UNITS,
          E.GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, E.GL_MAX_TEXTURE_LOD_BIAS, E.GL_MAX_TEXTURE_MAX_ANISOTROPY,
          E.GL_MAX_RECTANGLE_TEXTURE_SIZE, E.GL_MAX_TEXTURE_COORDS]


@pytest.mark.parametrize("pname", LIMITS)
def test_limits_match_llvmpipe(soft, mesa, pname):
    for getter in ("glGetIntegerv", "glGetFloatv", "glGetBooleanv"):
        ours, theirs = getattr(soft, getter)(pname), getattr(mesa, getter)(pname)
        assert np.asarray(ours).tolist() == np.asarray(theirs).tolist(), getter
        assert np.asarray(ours).dtype == np.asarray(theirs).dtype, getter
    assert int(soft.glGetError()) == int(mesa.glGetError()) == 0


def test_get_error_keeps_the_first(soft, mesa):
    steps = [("glBindTexture", 0x1234, 1), ("glActiveTexture", 0)]

    def script(gl):
        for name, *args in steps:
            getattr(gl, name)(*args)
        return [int(gl.glGetError()), int(gl.glGetError())]

    ours, theirs = both(soft, mesa, script)
    assert ours == theirs == [E.GL_INVALID_ENUM, 0]
