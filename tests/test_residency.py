"""Where texels live (pygl_soft.core.residency) against Mesa.

Only visible with inconsistent image specifications, which is why each
case is one: the read-backs must equal Mesa's byte for byte.
"""
import numpy as np
import pytest

from pygl_soft.core import enums as E


def readback(gl, target, level, fmt=E.GL_RGBA, typ=E.GL_UNSIGNED_BYTE, size=4096, soft=False):
    if soft:
        buf = np.full(size, 0xAB, np.uint8)
        gl.glGetTexImage(target, level, fmt, typ, buf)
        return buf.tobytes()
    from pygl_soft.reference.calls import get_tex_image

    return get_tex_image(gl, target, level, fmt, typ, size)


def run_both(soft, steps, reads):
    import pygl_soft
    from pygl_soft.reference import fresh_mesa
    from pygl_soft.reference.calls import call

    out = {}
    for who in ("soft", "mesa"):
        if who == "soft":
            pygl_soft.create_context(8, 8)
            gl = soft
        else:
            gl = fresh_mesa()
        for name, *args in steps:
            if who == "soft":
                getattr(gl, name)(*args)
            else:
                call(gl, name, tuple(args))
        out[who] = [readback(gl, *r, soft=who == "soft") for r in reads]
        out[who + "_error"] = int(gl.glGetError())
    return out


rgba = bytes(range(1, 256)) * 4


def test_stale_level_reads_as_zero_after_incompatible_base(soft):
    # A level-1 face lives in the object's guessed resource; a level-0 face of
    # another format replaces that resource, and the level-1 image is then
    # mapped at level 0 of its old resource: zeros on Mesa 22.3.
    steps = [("glBindTexture", E.GL_TEXTURE_CUBE_MAP, 1),
             ("glTexImage2D", E.GL_TEXTURE_CUBE_MAP_NEGATIVE_X, 1, E.GL_RGBA8, 3, 3, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE,
              rgba),
             ("glTexImage2D", E.GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, E.GL_LUMINANCE_ALPHA, 5, 5, 0, E.GL_RGBA,
              E.GL_UNSIGNED_BYTE, rgba)]
    out = run_both(soft, steps, [(E.GL_TEXTURE_CUBE_MAP_NEGATIVE_X, 1)])
    assert out["soft"] == out["mesa"]
    assert out["mesa"][0][:36] == bytes(36)  # the measured Mesa behaviour itself
    assert out["soft_error"] == out["mesa_error"] == 0


def test_respecifying_without_data_keeps_texels(soft):
    steps = [("glBindTexture", E.GL_TEXTURE_2D, 1),
             ("glTexImage2D", E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 4, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, rgba),
             ("glTexImage2D", E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 4, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, None)]
    out = run_both(soft, steps, [(E.GL_TEXTURE_2D, 0)])
    assert out["soft"] == out["mesa"]
    assert out["mesa"][0][:64] == rgba[:64]


@pytest.mark.parametrize("min_filter", [E.GL_LINEAR, E.GL_LINEAR_MIPMAP_LINEAR])
def test_levels_specified_out_of_order_then_generated(soft, min_filter):
    steps = [("glBindTexture", E.GL_TEXTURE_2D, 1),
             ("glTexParameteri", E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, min_filter),
             ("glTexImage2D", E.GL_TEXTURE_2D, 2, E.GL_RGBA8, 2, 2, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, rgba),
             ("glTexImage2D", E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 8, 8, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, rgba),
             ("glTexImage2D", E.GL_TEXTURE_2D, 1, E.GL_RGB8, 4, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, rgba[7:]),
             ("glGenerateMipmap", E.GL_TEXTURE_2D)]
    out = run_both(soft, steps, [(E.GL_TEXTURE_2D, level) for level in range(4)])
    assert out["soft"] == out["mesa"]
