"""GL_DEPTH_COMPONENT / GL_DEPTH_STENCIL uploads into DEPTH32F_STENCIL8 (and neighbours), against Mesa.

Mesa 22.3's ``_mesa_texstore_z32f_x24s8`` (texstore.c) walks the client rows
with an ``int32_t`` pointer advanced by ``row_stride_bytes / 4`` elements: a
row stride that is not a multiple of 4 (UNSIGNED_BYTE / UNSIGNED_SHORT rows
under UNPACK_ALIGNMENT 1 or 2) is rounded down, so row ``y`` is read from
``y * (stride // 4 * 4)`` bytes past row 0 -- "one texel off" for a width-3
UNSIGNED_SHORT image at alignment 2, row 0 repeated for a width-3
UNSIGNED_BYTE image at alignment 1. The skips and the image stride are exact.
"""
import itertools

import numpy as np
import pytest

from pygl_soft.core import enums as E

TYPES = {E.GL_UNSIGNED_BYTE: "u1", E.GL_UNSIGNED_SHORT: "<u2", E.GL_UNSIGNED_INT: "<u4", E.GL_FLOAT: "<f4"}
#: depth as float, then depth + stencil as FLOAT_32_UNSIGNED_INT_24_8_REV (8 bytes a texel)
READS = ((E.GL_DEPTH_COMPONENT, E.GL_FLOAT, 4), (E.GL_DEPTH_STENCIL, E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV, 8))
A, RL, SP, SR, SI, IH, SW = (E.GL_UNPACK_ALIGNMENT, E.GL_UNPACK_ROW_LENGTH, E.GL_UNPACK_SKIP_PIXELS,
                             E.GL_UNPACK_SKIP_ROWS, E.GL_UNPACK_SKIP_IMAGES, E.GL_UNPACK_IMAGE_HEIGHT,
                             E.GL_UNPACK_SWAP_BYTES)
STORES = [(), ((A, 1),), ((A, 2),), ((A, 8),), ((RL, 9),), ((RL, 9), (A, 1)), ((SP, 2), (A, 1)), ((SR, 1), (A, 2)),
          ((SW, 1), (A, 2)), ((RL, 9), (SP, 1), (SR, 2), (A, 1))]
DEFAULTS = {A: 4}


def client_depths(typ: int, n: int, seed: int) -> bytes:
    """``n`` depth values of type ``typ`` (0, 1 and 0.5 first for FLOAT)."""
    rng = np.random.default_rng(seed)
    if typ == E.GL_FLOAT:
        z = rng.random(n, dtype=np.float32)
        z[:3] = (0.0, 1.0, 0.5)
        return z.astype("<f4").tobytes()
    dt = np.dtype(TYPES[typ])
    return rng.integers(0, np.iinfo(dt).max, n, endpoint=True, dtype=np.uint64).astype(dt).tobytes()


def run(gl, who, steps, reads, size):
    """Replay ``steps`` on ``gl``; the errors after each, then every read (``size`` bytes each)."""
    from pygl_soft.reference.calls import call, get_tex_image

    errors = []
    for name, *args in steps:
        getattr(gl, name)(*args) if who == "soft" else call(gl, name, tuple(args))
        errors.append(int(gl.glGetError()))
    got = []
    for target, fmt, typ in reads:
        if who == "soft":
            buf = np.full(size, 0xAB, np.uint8)
            gl.glGetTexImage(target, 0, fmt, typ, buf)
            got.append(buf.tobytes())
        else:
            got.append(get_tex_image(gl, target, 0, fmt, typ, size))
        errors.append(int(gl.glGetError()))
    gl.glDeleteTextures([11]) if who == "mesa" else gl.glDeleteTextures(1, [11])
    return errors, got


def compare(soft, mesa, steps, reads, size):
    s, m = run(soft, "soft", steps, reads, size), run(mesa, "mesa", steps, reads, size)
    assert s[0] == m[0]
    for k, (a, b) in enumerate(zip(s[1], m[1])):
        first = np.nonzero(np.frombuffer(a, np.uint8) != np.frombuffer(b, np.uint8))[0][:1]
        assert a == b, f"read {k}: first difference at byte {first}"
    return m


def with_store(store, body):
    """Set the unpack state, run ``body``, restore the defaults (the Mesa context is shared)."""
    return ([("glPixelStorei", k, v) for k, v in store] + body
            + [("glPixelStorei", k, DEFAULTS.get(k, 0)) for k, _ in store])


@pytest.mark.parametrize("typ", list(TYPES), ids=["ubyte", "ushort", "uint", "float"])
def test_z32f_s8_depth_upload(soft, mesa_clean, typ):
    """glTexImage2D and glTexSubImage2D of GL_DEPTH_COMPONENT into DEPTH32F_STENCIL8: every store, odd sizes."""
    bpp = int(TYPES[typ][-1])
    data = client_depths(typ, 2048 // bpp, seed=typ)
    t2d = E.GL_TEXTURE_2D
    reads = [(t2d, f, ty) for f, ty, _ in READS]
    for store, (w, h), sub in itertools.product(STORES, ((3, 2), (5, 3), (7, 1), (1, 3), (6, 4)), (False, True)):
        if sub:
            xo, yo, sw, sh = 1, 1, max(w - 2, 1), max(h - 1, 1)
            body = [("glTexImage2D", t2d, 0, E.GL_DEPTH32F_STENCIL8, w, h, 0, E.GL_DEPTH_COMPONENT, E.GL_FLOAT, None),
                    ("glTexSubImage2D", t2d, 0, xo, yo, sw, sh, E.GL_DEPTH_COMPONENT, typ, data)]
        else:
            body = [("glTexImage2D", t2d, 0, E.GL_DEPTH32F_STENCIL8, w, h, 0, E.GL_DEPTH_COMPONENT, typ, data)]
        steps = [("glBindTexture", t2d, 11)] + with_store(store, body)
        compare(soft, mesa_clean, steps, reads, w * h * 8 + 32)


def test_z32f_s8_row_stride_rounds_down(soft, mesa_clean):
    """Mesa fact: width 3, UNSIGNED_BYTE, alignment 1 gives every row row 0's depths; UNSIGNED_SHORT at
    alignment 2 starts row 1 one texel early (its stride 6 read as 4); DEPTH_COMPONENT32F reads the rows exactly."""
    ramp = bytes(range(0, 240, 20))  # 12 bytes: 3 x 4 unsigned bytes or 3 x 2 unsigned shorts
    t2d = E.GL_TEXTURE_2D
    reads = [(t2d, E.GL_DEPTH_COMPONENT, E.GL_FLOAT)]
    z = {}
    for internal, typ, align, h in ((E.GL_DEPTH32F_STENCIL8, E.GL_UNSIGNED_BYTE, 1, 4),
                                    (E.GL_DEPTH32F_STENCIL8, E.GL_UNSIGNED_SHORT, 2, 2),
                                    (E.GL_DEPTH_COMPONENT32F, E.GL_UNSIGNED_BYTE, 1, 4)):
        steps = [("glBindTexture", t2d, 11)] + with_store(((A, align),), [
            ("glTexImage2D", t2d, 0, internal, 3, h, 0, E.GL_DEPTH_COMPONENT, typ, ramp)])
        _, (got,) = compare(soft, mesa_clean, steps, reads, 3 * h * 4)
        z[internal, typ] = np.frombuffer(got, "<f4")[:3 * h].reshape(h, 3)
    ub = z[E.GL_DEPTH32F_STENCIL8, E.GL_UNSIGNED_BYTE]
    assert (ub == ub[0]).all() and not (ub[0] == ub[0, 0]).all()
    us = np.frombuffer(ramp, "<u2")
    expect = (us[[0, 1, 2, 2, 3, 4]].astype(np.float64) / 65535).astype(np.float32).reshape(2, 3)
    assert (z[E.GL_DEPTH32F_STENCIL8, E.GL_UNSIGNED_SHORT] == expect).all()
    exact = (np.frombuffer(ramp, np.uint8).astype(np.float64) / 255).astype(np.float32).reshape(4, 3)
    assert (z[E.GL_DEPTH_COMPONENT32F, E.GL_UNSIGNED_BYTE] == exact).all()


def test_z32f_s8_depth_keeps_stencil(soft, mesa_clean):
    """A GL_DEPTH_COMPONENT sub-upload keeps the stencil a GL_DEPTH_STENCIL upload gave (odd width, alignment 1)."""
    w, h = 5, 3
    rng = np.random.default_rng(3)
    words = np.zeros((w * h, 2), "<u4")
    words[:, 0] = rng.random(w * h, dtype=np.float32).view("<u4")
    words[:, 1] = rng.integers(0, 256, w * h)
    t2d = E.GL_TEXTURE_2D
    for typ in TYPES:
        steps = [("glBindTexture", t2d, 11),
                 ("glTexImage2D", t2d, 0, E.GL_DEPTH32F_STENCIL8, w, h, 0, E.GL_DEPTH_STENCIL,
                  E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV, words.tobytes())]
        steps += with_store(((A, 1), (SP, 1)), [("glTexSubImage2D", t2d, 0, 1, 0, 3, 3, E.GL_DEPTH_COMPONENT, typ,
                                                 client_depths(typ, 64, typ))])
        compare(soft, mesa_clean, steps, [(t2d, f, ty) for f, ty, _ in READS], w * h * 8 + 32)


@pytest.mark.parametrize("typ", [E.GL_UNSIGNED_BYTE, E.GL_UNSIGNED_SHORT], ids=["ubyte", "ushort"])
def test_z32f_s8_array_images(soft, mesa_clean, typ):
    """2-D array uploads: each layer starts at its exact image offset (SKIP_IMAGES, IMAGE_HEIGHT), rows rounded."""
    bpp = int(TYPES[typ][-1])
    data = client_depths(typ, 1024 // bpp, seed=7)
    t = E.GL_TEXTURE_2D_ARRAY
    w, h, d = 3, 3, 3
    reads = [(t, f, ty) for f, ty, _ in READS]
    for store in (((A, 1),), ((A, 1), (IH, 5), (SI, 1)), ((A, 2), (RL, 5), (SR, 1))):
        steps = [("glBindTexture", t, 11)] + with_store(store, [
            ("glTexImage3D", t, 0, E.GL_DEPTH32F_STENCIL8, w, h, d, 0, E.GL_DEPTH_COMPONENT, typ, data),
            ("glTexSubImage3D", t, 0, 1, 0, 1, 2, 3, 2, E.GL_DEPTH_COMPONENT, typ, data[5:])])
        compare(soft, mesa_clean, steps, reads, w * h * d * 8 + 32)


@pytest.mark.parametrize("internal", [E.GL_DEPTH_COMPONENT16, E.GL_DEPTH_COMPONENT24, E.GL_DEPTH_COMPONENT32,
                                      E.GL_DEPTH_COMPONENT32F, E.GL_DEPTH24_STENCIL8])
def test_other_depth_formats_read_exact_rows(soft, mesa_clean, internal):
    """The other depth texstores step by the exact row stride (only the depth is compared: a
    DEPTH_COMPONENT upload into DEPTH24_STENCIL8 leaves the stencil uninitialised in Mesa)."""
    t2d = E.GL_TEXTURE_2D
    for typ in TYPES:
        bpp = int(TYPES[typ][-1])
        data = client_depths(typ, 512 // bpp, seed=typ + 1)
        for store in (((A, 1),), ((A, 2), (SP, 1)), ((RL, 7), (A, 1), (SR, 1))):
            steps = [("glBindTexture", t2d, 11)] + with_store(store, [
                ("glTexImage2D", t2d, 0, internal, 5, 3, 0, E.GL_DEPTH_COMPONENT, typ, data)])
            compare(soft, mesa_clean, steps, [(t2d, E.GL_DEPTH_COMPONENT, E.GL_FLOAT)], 5 * 3 * 4 + 32)


def test_z32f_s8_depth_scale_and_stencil_index(soft, mesa_clean):
    """The rounded row stride under a depth scale / bias; a GL_STENCIL_INDEX sub-upload into
    DEPTH32F_STENCIL8 is GL_INVALID_OPERATION (measured) and changes nothing."""
    t2d = E.GL_TEXTURE_2D
    w, h = 5, 3
    reads = [(t2d, f, ty) for f, ty, _ in READS]
    for typ in (E.GL_UNSIGNED_BYTE, E.GL_UNSIGNED_SHORT):
        data = client_depths(typ, 64, typ)
        steps = [("glBindTexture", t2d, 11), ("glPixelTransferf", E.GL_DEPTH_SCALE, 0.5),
                 ("glPixelTransferf", E.GL_DEPTH_BIAS, 0.25)] + with_store(((A, 1),), [
            ("glTexImage2D", t2d, 0, E.GL_DEPTH32F_STENCIL8, w, h, 0, E.GL_DEPTH_COMPONENT, typ, data)]) + [
            ("glPixelTransferf", E.GL_DEPTH_SCALE, 1.0), ("glPixelTransferf", E.GL_DEPTH_BIAS, 0.0)]
        compare(soft, mesa_clean, steps, reads, w * h * 8 + 32)
        steps = [("glBindTexture", t2d, 11),
                 ("glTexImage2D", t2d, 0, E.GL_DEPTH32F_STENCIL8, w, h, 0, E.GL_DEPTH_COMPONENT, E.GL_FLOAT,
                  client_depths(E.GL_FLOAT, w * h, 9))] + with_store(((A, 1),), [
            ("glTexSubImage2D", t2d, 0, 1, 0, 3, 3, E.GL_STENCIL_INDEX, typ, data)])
        compare(soft, mesa_clean, steps, reads, w * h * 8 + 32)
