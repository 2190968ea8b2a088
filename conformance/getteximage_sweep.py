"""glGetTexImage of every (internal format, client format, type), against Mesa.

For each internal format, a 4x3 image is uploaded on both devices from the
same client bytes (a few upload pairs per format), then read back with every
client (format, type) pair of the lists below, legal or not, into a buffer
pre-filled with 0xAB: the GL error and every byte of the buffer must agree.
A combination is *accepted* when Mesa gives no error.
"""
from __future__ import annotations

import numpy as np

from pygl_soft.core import enums as E

FORMATS = [E.GL_RED, E.GL_GREEN, E.GL_BLUE, E.GL_ALPHA, E.GL_RG, E.GL_RGB, E.GL_BGR, E.GL_RGBA, E.GL_BGRA,
           E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA, E.GL_RED_INTEGER, E.GL_RG_INTEGER, E.GL_RGB_INTEGER,
           E.GL_RGBA_INTEGER, E.GL_BGRA_INTEGER, E.GL_DEPTH_COMPONENT, E.GL_DEPTH_STENCIL, E.GL_STENCIL_INDEX]
TYPES = [E.GL_UNSIGNED_BYTE, E.GL_BYTE, E.GL_UNSIGNED_SHORT, E.GL_SHORT, E.GL_UNSIGNED_INT, E.GL_INT,
         E.GL_HALF_FLOAT, E.GL_FLOAT, E.GL_UNSIGNED_BYTE_3_3_2, E.GL_UNSIGNED_BYTE_2_3_3_REV,
         E.GL_UNSIGNED_SHORT_5_6_5, E.GL_UNSIGNED_SHORT_5_6_5_REV, E.GL_UNSIGNED_SHORT_4_4_4_4,
         E.GL_UNSIGNED_SHORT_4_4_4_4_REV, E.GL_UNSIGNED_SHORT_5_5_5_1, E.GL_UNSIGNED_SHORT_1_5_5_5_REV,
         E.GL_UNSIGNED_INT_8_8_8_8, E.GL_UNSIGNED_INT_8_8_8_8_REV, E.GL_UNSIGNED_INT_10_10_10_2,
         E.GL_UNSIGNED_INT_2_10_10_10_REV, E.GL_UNSIGNED_INT_10F_11F_11F_REV, E.GL_UNSIGNED_INT_5_9_9_9_REV,
         E.GL_UNSIGNED_INT_24_8, E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV]

INTERNAL = [
    1, 2, 3, 4, E.GL_ALPHA, E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA, E.GL_INTENSITY, E.GL_RED, E.GL_RG, E.GL_RGB,
    E.GL_RGBA, E.GL_R8, E.GL_RG8, E.GL_RGB8, E.GL_RGBA8, E.GL_R3_G3_B2, E.GL_RGB4, E.GL_RGB5, E.GL_RGB565,
    E.GL_RGBA2, E.GL_RGBA4, E.GL_RGB5_A1, E.GL_RGB10_A2, E.GL_RGB10_A2UI, E.GL_R16, E.GL_RG16, E.GL_RGB16,
    E.GL_RGBA16, E.GL_SRGB8, E.GL_SRGB8_ALPHA8, E.GL_R8_SNORM, E.GL_RG8_SNORM, E.GL_RGB8_SNORM,
    E.GL_RGBA8_SNORM, E.GL_R16_SNORM, E.GL_RG16_SNORM, E.GL_RGB16_SNORM, E.GL_RGBA16_SNORM, E.GL_R16F,
    E.GL_RG16F, E.GL_RGB16F, E.GL_RGBA16F, E.GL_R32F, E.GL_RG32F, E.GL_RGB32F, E.GL_RGBA32F,
    E.GL_R11F_G11F_B10F, E.GL_RGB9_E5, E.GL_R8I, E.GL_R8UI, E.GL_R16I, E.GL_R16UI, E.GL_R32I, E.GL_R32UI,
    E.GL_RG8I, E.GL_RG8UI, E.GL_RG16I, E.GL_RG16UI, E.GL_RG32I, E.GL_RG32UI, E.GL_RGB8I, E.GL_RGB8UI,
    E.GL_RGB16I, E.GL_RGB16UI, E.GL_RGB32I, E.GL_RGB32UI, E.GL_RGBA8I, E.GL_RGBA8UI, E.GL_RGBA16I,
    E.GL_RGBA16UI, E.GL_RGBA32I, E.GL_RGBA32UI, E.GL_DEPTH_COMPONENT, E.GL_DEPTH_COMPONENT16,
    E.GL_DEPTH_COMPONENT24, E.GL_DEPTH_COMPONENT32, E.GL_DEPTH_COMPONENT32F, E.GL_DEPTH_STENCIL,
    E.GL_DEPTH24_STENCIL8, E.GL_DEPTH32F_STENCIL8, E.GL_ALPHA8, E.GL_ALPHA16, E.GL_LUMINANCE8,
    E.GL_LUMINANCE16, E.GL_LUMINANCE8_ALPHA8, E.GL_LUMINANCE16_ALPHA16, E.GL_INTENSITY8, E.GL_INTENSITY16,
    E.GL_STENCIL_INDEX8,
]


def upload_pairs(internal: int) -> list:
    """Client pairs to upload ``internal`` from: one natural pair and one converting pair."""
    from pygl_soft.formats import internal as I

    fmt = I.lookup(internal)
    if fmt.base_format == E.GL_DEPTH_STENCIL:
        return [(E.GL_DEPTH_STENCIL, E.GL_UNSIGNED_INT_24_8), (E.GL_DEPTH_STENCIL, E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV)]
    if fmt.base_format == E.GL_DEPTH_COMPONENT:
        return [(E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT), (E.GL_DEPTH_COMPONENT, E.GL_FLOAT)]
    if fmt.base_format == E.GL_STENCIL_INDEX:
        return [(E.GL_STENCIL_INDEX, E.GL_UNSIGNED_BYTE)]
    if fmt.is_integer:
        return [(E.GL_RGBA_INTEGER, E.GL_INT), (E.GL_RGBA_INTEGER, E.GL_UNSIGNED_BYTE)]
    return [(E.GL_RGBA, E.GL_UNSIGNED_BYTE), (E.GL_RGBA, E.GL_FLOAT)]


def _client_data(rng, format, type, count):
    if type == E.GL_FLOAT:
        # values in and around [0, 1] with a few specials, not raw bit noise
        vals = rng.uniform(-0.25, 1.25, count * 4).astype(np.float32)
        vals[:4] = [0.0, 1.0, -0.0, 0.5]
        return vals.tobytes()
    if type == E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV:
        d = rng.uniform(0, 1, count).astype(np.float32).view(np.uint32)
        s = rng.integers(0, 256, count).astype(np.uint32)
        return np.stack([d, s], axis=1).tobytes()
    return rng.integers(0, 256, count * 16, dtype=np.uint8).tobytes()


def run(internals=INTERNAL, seed: int = 1, progress=None):
    """Sweep; returns (tried, accepted, exact, mismatches)."""
    import pygl_soft
    from pygl_soft import GL as soft
    from pygl_soft.reference import fresh_mesa
    from pygl_soft.reference.calls import call, get_tex_image

    rng = np.random.default_rng(seed)
    tried = accepted = exact = 0
    mismatches = []
    w, h = 4, 3
    for k, internal in enumerate(internals):
        for up_format, up_type in upload_pairs(internal):
            data = _client_data(rng, up_format, up_type, w * h)
            mesa = fresh_mesa(8, 8)
            pygl_soft.create_context(8, 8)
            for gl, is_mesa in ((soft, False), (mesa, True)):
                gl.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 1)
                gl.glPixelStorei(E.GL_PACK_ALIGNMENT, 1)
                gl.glBindTexture(E.GL_TEXTURE_2D, 1)
                args = (E.GL_TEXTURE_2D, 0, internal, w, h, 0, up_format, up_type, data)
                call(gl, "glTexImage2D", args) if is_mesa else gl.glTexImage2D(*args)
            up_err = (int(soft.glGetError()), int(mesa.glGetError()))
            if up_err != (0, 0):
                mismatches.append(("upload", hex(internal), hex(up_format), hex(up_type), up_err))
                continue
            for format in FORMATS:
                for typ in TYPES:
                    size = w * h * 16 + 64
                    buf = np.full(size, 0xAB, np.uint8)
                    try:
                        soft.glGetTexImage(E.GL_TEXTURE_2D, 0, format, typ, buf)
                        ours = buf.tobytes()
                    except Exception as exc:  # a Python error is a finding
                        ours = f"{type(exc).__name__}: {exc}"
                    theirs = get_tex_image(mesa, E.GL_TEXTURE_2D, 0, format, typ, size)
                    e_soft, e_mesa = int(soft.glGetError()), int(mesa.glGetError())
                    tried += 1
                    accepted += e_mesa == 0
                    if e_soft == e_mesa and ours == theirs:
                        exact += e_mesa == 0
                    else:
                        mismatches.append(("readback", hex(internal), hex(up_format), hex(up_type), hex(format),
                                           hex(typ), hex(e_soft), hex(e_mesa)))
        if progress is not None:
            progress(k + 1, tried, accepted, exact, len(mismatches))
    return tried, accepted, exact, mismatches


def _natural_readbacks(fmt):
    if fmt.base_format == E.GL_DEPTH_STENCIL:
        return [(E.GL_DEPTH_STENCIL, E.GL_UNSIGNED_INT_24_8), (E.GL_DEPTH_COMPONENT, E.GL_FLOAT)]
    if fmt.base_format == E.GL_DEPTH_COMPONENT:
        return [(E.GL_DEPTH_COMPONENT, E.GL_FLOAT), (E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT)]
    if fmt.base_format == E.GL_STENCIL_INDEX:
        return [(E.GL_STENCIL_INDEX, E.GL_UNSIGNED_BYTE)]
    if fmt.is_integer:
        return [(E.GL_RGBA_INTEGER, E.GL_INT), (E.GL_RGBA_INTEGER, E.GL_UNSIGNED_INT)]
    return [(E.GL_RGBA, E.GL_FLOAT), (E.GL_RGBA, E.GL_UNSIGNED_BYTE)]


#: Known gaps of the upload sweep: (internal format, client format) -> reason
#: (none at present; kept for the report and the test).
KNOWN_UPLOAD_GAPS = {}


#: Uploads whose result GL leaves undefined, so not compared: depth alone into
#: a depth-stencil image leaves the stencil undefined (GL 4.6 section 8.5), and
#: llvmpipe's stencil bytes there differ from run to run (measured).
UNDEFINED_UPLOADS = {(E.GL_DEPTH_STENCIL, E.GL_DEPTH_COMPONENT), (E.GL_DEPTH24_STENCIL8, E.GL_DEPTH_COMPONENT),
                     (E.GL_DEPTH32F_STENCIL8, E.GL_DEPTH_COMPONENT)}
#: Likewise per type: a stencil texture given packed-float colour pixels gets
#: uninitialised bytes from Mesa (its stencil unpacking has no case for them).
UNDEFINED_TYPED_UPLOADS = {(E.GL_STENCIL_INDEX8, E.GL_RGB, E.GL_UNSIGNED_INT_10F_11F_11F_REV),
                           (E.GL_STENCIL_INDEX8, E.GL_RGB, E.GL_UNSIGNED_INT_5_9_9_9_REV)}


def run_uploads(internals=INTERNAL, seed: int = 2, progress=None):
    """Every client (format, type) as the *upload* of every internal format.

    Each upload's error must agree, and an accepted one is read back in the
    format's natural pairs; returns (tried, accepted, exact, mismatches).
    """
    import pygl_soft
    from pygl_soft import GL as soft
    from pygl_soft.formats import internal as I
    from pygl_soft.reference import fresh_mesa
    from pygl_soft.reference.calls import call, get_tex_image

    rng = np.random.default_rng(seed)
    tried = accepted = exact = 0
    mismatches = []
    w, h = 4, 3
    mesa = fresh_mesa(8, 8)
    pygl_soft.create_context(8, 8)
    for gl in (soft, mesa):
        gl.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 1)
    for k, internal in enumerate(internals):
        reads = _natural_readbacks(I.lookup(internal))
        for format in FORMATS:
            for typ in TYPES:
                data = _client_data(rng, format, typ, w * h)
                args = (E.GL_TEXTURE_2D, 0, internal, w, h, 0, format, typ, data)
                for gl in (soft, mesa):
                    gl.glBindTexture(E.GL_TEXTURE_2D, 1)
                soft.glTexImage2D(*args)
                call(mesa, "glTexImage2D", args)
                errors = (int(soft.glGetError()), int(mesa.glGetError()))
                tried += 1
                if errors[0] != errors[1]:
                    mismatches.append(("upload error", hex(internal), hex(format), hex(typ), errors))
                    continue
                if errors[1] or (internal, format) in UNDEFINED_UPLOADS \
                        or (internal, format, typ) in UNDEFINED_TYPED_UPLOADS:
                    continue
                accepted += 1
                same = True
                for rf, rt in reads:
                    size = w * h * 16 + 64
                    buf = np.full(size, 0xAB, np.uint8)
                    soft.glPixelStorei(E.GL_PACK_ALIGNMENT, 4)
                    soft.glGetTexImage(E.GL_TEXTURE_2D, 0, rf, rt, buf)
                    theirs = get_tex_image(mesa, E.GL_TEXTURE_2D, 0, rf, rt, size)
                    if buf.tobytes() != theirs:
                        same = False
                        mismatches.append(("upload texels", hex(internal), hex(format), hex(typ), hex(rf), hex(rt)))
                exact += same
        if progress is not None:
            progress(k + 1, tried, accepted, exact, len(mismatches))
    return tried, accepted, exact, mismatches
