"""Differential fuzzer of the texture state machine: pygl_soft against Mesa.

A sequence is a list of GL calls ``(name, args)`` with valid and invalid
arguments, drawn from pools that hit every validation branch. Each call runs
on both devices; the error after every call and each query's result must
agree, and at the end every queryable state is compared: bindings, texture
and sampler parameters, level parameters, pixel store and the texels of every
defined level (glGetTexImage, compared byte for byte).

Run it long with ``pygl-soft conformance --fuzz-sequences N`` (fixed seeds,
crash-proof worker processes); the test suite runs a fixed-seed slice and a
hypothesis-driven one (``st.randoms`` feeding the same generator).
"""
from __future__ import annotations

import random
from dataclasses import dataclass, field

import numpy as np

from pygl_soft.core import enums as E
from pygl_soft.reference.calls import call, get_tex_image

TARGETS = [E.GL_TEXTURE_1D, E.GL_TEXTURE_2D, E.GL_TEXTURE_3D, E.GL_TEXTURE_CUBE_MAP,
           E.GL_TEXTURE_1D_ARRAY, E.GL_TEXTURE_2D_ARRAY, E.GL_TEXTURE_RECTANGLE]
BINDINGS = {
    E.GL_TEXTURE_1D: E.GL_TEXTURE_BINDING_1D, E.GL_TEXTURE_2D: E.GL_TEXTURE_BINDING_2D,
    E.GL_TEXTURE_3D: E.GL_TEXTURE_BINDING_3D, E.GL_TEXTURE_CUBE_MAP: E.GL_TEXTURE_BINDING_CUBE_MAP,
    E.GL_TEXTURE_1D_ARRAY: E.GL_TEXTURE_BINDING_1D_ARRAY, E.GL_TEXTURE_2D_ARRAY: E.GL_TEXTURE_BINDING_2D_ARRAY,
    E.GL_TEXTURE_RECTANGLE: E.GL_TEXTURE_BINDING_RECTANGLE,
}
FACES = list(range(E.GL_TEXTURE_CUBE_MAP_POSITIVE_X, E.GL_TEXTURE_CUBE_MAP_POSITIVE_X + 6))
BAD_ENUMS = [0, 0x1234, E.GL_NONE, E.GL_TEXTURE_CUBE_MAP_POSITIVE_X, E.GL_PROXY_TEXTURE_2D, E.GL_RGBA]

IMAGE_TARGETS = {
    1: [E.GL_TEXTURE_1D, E.GL_PROXY_TEXTURE_1D],
    2: [E.GL_TEXTURE_2D, E.GL_TEXTURE_RECTANGLE, E.GL_TEXTURE_1D_ARRAY, E.GL_PROXY_TEXTURE_2D, *FACES],
    3: [E.GL_TEXTURE_3D, E.GL_TEXTURE_2D_ARRAY, E.GL_PROXY_TEXTURE_3D],
}
STORAGE_TARGETS = {
    1: [E.GL_TEXTURE_1D],
    2: [E.GL_TEXTURE_2D, E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_RECTANGLE, E.GL_TEXTURE_1D_ARRAY],
    3: [E.GL_TEXTURE_3D, E.GL_TEXTURE_2D_ARRAY],
}

INTERNAL_FORMATS = [
    E.GL_RGBA8, E.GL_RGB8, E.GL_RGBA, E.GL_RGB, 1, 2, 3, 4, E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA, E.GL_ALPHA,
    E.GL_INTENSITY, E.GL_INTENSITY8, E.GL_LUMINANCE8, E.GL_ALPHA8, E.GL_R8, E.GL_RG8, E.GL_RED, E.GL_RG,
    E.GL_R16, E.GL_RGBA16, E.GL_RGB565, E.GL_RGBA4, E.GL_RGB5_A1, E.GL_RGB10_A2, E.GL_R3_G3_B2, E.GL_RGB4,
    E.GL_SRGB8, E.GL_SRGB8_ALPHA8, E.GL_R8_SNORM, E.GL_RGBA16_SNORM, E.GL_R16F, E.GL_RGBA16F, E.GL_R32F,
    E.GL_RGBA32F, E.GL_R11F_G11F_B10F, E.GL_RGB9_E5, E.GL_R8I, E.GL_RGBA8UI, E.GL_R32I, E.GL_RGBA32UI,
    E.GL_RGB10_A2UI, E.GL_DEPTH_COMPONENT, E.GL_DEPTH_COMPONENT16, E.GL_DEPTH_COMPONENT24,
    E.GL_DEPTH_COMPONENT32F, E.GL_DEPTH24_STENCIL8, E.GL_DEPTH_STENCIL,
]
BAD_INTERNAL = [0, 5, 0x1234, E.GL_RGBA_INTEGER, E.GL_BGRA, E.GL_UNSIGNED_BYTE]

FORMAT_TYPES = [
    (E.GL_RGBA, E.GL_UNSIGNED_BYTE), (E.GL_RGB, E.GL_UNSIGNED_BYTE), (E.GL_BGRA, E.GL_UNSIGNED_BYTE),
    (E.GL_LUMINANCE, E.GL_UNSIGNED_BYTE), (E.GL_LUMINANCE_ALPHA, E.GL_UNSIGNED_BYTE), (E.GL_RED, E.GL_UNSIGNED_BYTE),
    (E.GL_RG, E.GL_UNSIGNED_BYTE), (E.GL_ALPHA, E.GL_UNSIGNED_BYTE), (E.GL_RGBA, E.GL_FLOAT), (E.GL_RED, E.GL_FLOAT),
    (E.GL_RGB, E.GL_HALF_FLOAT), (E.GL_RGBA, E.GL_UNSIGNED_SHORT), (E.GL_RGBA, E.GL_BYTE), (E.GL_RGBA, E.GL_SHORT),
    (E.GL_RGBA, E.GL_INT), (E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5), (E.GL_RGBA, E.GL_UNSIGNED_SHORT_4_4_4_4),
    (E.GL_BGRA, E.GL_UNSIGNED_INT_8_8_8_8_REV), (E.GL_RGBA, E.GL_UNSIGNED_INT_2_10_10_10_REV),
    (E.GL_RGB, E.GL_UNSIGNED_INT_10F_11F_11F_REV), (E.GL_RGB, E.GL_UNSIGNED_INT_5_9_9_9_REV),
    (E.GL_RGBA_INTEGER, E.GL_UNSIGNED_BYTE), (E.GL_RED_INTEGER, E.GL_INT), (E.GL_RGBA_INTEGER, E.GL_UNSIGNED_INT),
    (E.GL_DEPTH_COMPONENT, E.GL_FLOAT), (E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_SHORT),
    (E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT), (E.GL_DEPTH_STENCIL, E.GL_UNSIGNED_INT_24_8),
    # invalid pairs and enums
    (E.GL_RGBA, E.GL_UNSIGNED_SHORT_5_6_5), (E.GL_RGB, E.GL_UNSIGNED_INT_8_8_8_8), (0x1234, E.GL_UNSIGNED_BYTE),
    (E.GL_RGBA, 0x1234), (E.GL_DEPTH_STENCIL, E.GL_FLOAT), (E.GL_RGBA8, E.GL_UNSIGNED_BYTE),
]

#: Texture parameters and value pools (valid and invalid).
PARAM_VALUES = {
    E.GL_TEXTURE_WRAP_S: [E.GL_REPEAT, E.GL_CLAMP, E.GL_CLAMP_TO_EDGE, E.GL_CLAMP_TO_BORDER, E.GL_MIRRORED_REPEAT,
                          E.GL_MIRROR_CLAMP_TO_EDGE, E.GL_LINEAR, 0],
    E.GL_TEXTURE_WRAP_T: [E.GL_REPEAT, E.GL_CLAMP_TO_EDGE, E.GL_MIRRORED_REPEAT, E.GL_NEAREST],
    E.GL_TEXTURE_WRAP_R: [E.GL_CLAMP_TO_BORDER, E.GL_REPEAT, E.GL_CLAMP],
    E.GL_TEXTURE_MIN_FILTER: [E.GL_NEAREST, E.GL_LINEAR, E.GL_NEAREST_MIPMAP_NEAREST, E.GL_LINEAR_MIPMAP_NEAREST,
                              E.GL_NEAREST_MIPMAP_LINEAR, E.GL_LINEAR_MIPMAP_LINEAR, E.GL_REPEAT, 0x1234],
    E.GL_TEXTURE_MAG_FILTER: [E.GL_NEAREST, E.GL_LINEAR, E.GL_LINEAR_MIPMAP_LINEAR],
    E.GL_TEXTURE_MIN_LOD: [-1000.0, 0.0, 2.5, -3.25, 1e30],
    E.GL_TEXTURE_MAX_LOD: [1000.0, 3.0, 0.5, -1.0],
    E.GL_TEXTURE_LOD_BIAS: [0.0, 1.5, -20.0, 17.0],
    # Not >= 15: Mesa 22.3 then reads Image[face][BASE_LEVEL] past its array
    # when a later upload guesses the texture's size, and crashes or not
    # depending on memory (measured: BASE_LEVEL 1000 on a cube map, then a
    # level-2 face upload).
    E.GL_TEXTURE_BASE_LEVEL: [0, 1, 2, 5, -1, 14],
    E.GL_TEXTURE_MAX_LEVEL: [1000, 0, 1, 3, -1],
    E.GL_TEXTURE_COMPARE_MODE: [E.GL_NONE, E.GL_COMPARE_REF_TO_TEXTURE, E.GL_LESS],
    E.GL_TEXTURE_COMPARE_FUNC: [E.GL_LEQUAL, E.GL_GEQUAL, E.GL_NEVER, E.GL_ALWAYS, E.GL_NONE],
    E.GL_TEXTURE_SWIZZLE_R: [E.GL_RED, E.GL_GREEN, E.GL_ZERO, E.GL_ONE, E.GL_ALPHA, E.GL_RGBA],
    E.GL_TEXTURE_SWIZZLE_A: [E.GL_ALPHA, E.GL_ONE, E.GL_BLUE],
    E.GL_TEXTURE_MAX_ANISOTROPY: [1.0, 4.0, 16.0, 100.0, 0.5],
    E.GL_GENERATE_MIPMAP: [E.GL_FALSE, E.GL_TRUE],
    E.GL_DEPTH_TEXTURE_MODE: [E.GL_LUMINANCE, E.GL_INTENSITY, E.GL_ALPHA, E.GL_RED, E.GL_RGBA],
    E.GL_DEPTH_STENCIL_TEXTURE_MODE: [E.GL_DEPTH_COMPONENT, E.GL_STENCIL_INDEX, E.GL_RED],
    E.GL_TEXTURE_PRIORITY: [0.5, 1.0, 2.0, -1.0],
    0x1234: [0],
    E.GL_TEXTURE_IMMUTABLE_FORMAT: [1],
}
VECTOR_PARAMS = {
    E.GL_TEXTURE_BORDER_COLOR: [[0.0, 0.5, 1.0, 2.0], [-1.0, 0.25, 0.125, 1.0]],
    E.GL_TEXTURE_SWIZZLE_RGBA: [[E.GL_ALPHA, E.GL_BLUE, E.GL_GREEN, E.GL_RED], [E.GL_ONE, E.GL_ZERO, E.GL_RED, 0]],
}
QUERY_PNAMES = [p for p in PARAM_VALUES if p != 0x1234] + list(VECTOR_PARAMS) + [
    E.GL_TEXTURE_IMMUTABLE_LEVELS, E.GL_TEXTURE_RESIDENT, E.GL_TEXTURE_SWIZZLE_G, E.GL_TEXTURE_SWIZZLE_B]
LEVEL_PNAMES = [
    E.GL_TEXTURE_WIDTH, E.GL_TEXTURE_HEIGHT, E.GL_TEXTURE_DEPTH, E.GL_TEXTURE_BORDER, E.GL_TEXTURE_INTERNAL_FORMAT,
    E.GL_TEXTURE_RED_SIZE, E.GL_TEXTURE_GREEN_SIZE, E.GL_TEXTURE_BLUE_SIZE, E.GL_TEXTURE_ALPHA_SIZE,
    E.GL_TEXTURE_LUMINANCE_SIZE, E.GL_TEXTURE_INTENSITY_SIZE, E.GL_TEXTURE_DEPTH_SIZE, E.GL_TEXTURE_STENCIL_SIZE,
    E.GL_TEXTURE_RED_TYPE, E.GL_TEXTURE_ALPHA_TYPE, E.GL_TEXTURE_DEPTH_TYPE, E.GL_TEXTURE_COMPRESSED,
]
UNPACK_PNAMES = [E.GL_UNPACK_ALIGNMENT, E.GL_UNPACK_ROW_LENGTH, E.GL_UNPACK_SKIP_PIXELS, E.GL_UNPACK_SKIP_ROWS,
                 E.GL_UNPACK_IMAGE_HEIGHT, E.GL_UNPACK_SKIP_IMAGES, E.GL_UNPACK_SWAP_BYTES]
SIZES = [0, 1, 2, 3, 4, 5, 8, 16]
BAD_SIZES = [-1, 1 << 20]


@dataclass
class Model:
    """What the generator knows while it writes a sequence."""

    textures: list = field(default_factory=list)
    samplers: list = field(default_factory=list)
    max_name: int = 0
    unpack: dict = field(default_factory=lambda: {p: 0 for p in UNPACK_PNAMES} | {E.GL_UNPACK_ALIGNMENT: 4})


def _pick(rng, good, bad, p_bad=0.1):
    return rng.choice(bad) if bad and rng.random() < p_bad else rng.choice(good)


def _pixels(rng, model, w, h, d):
    """Client bytes long enough for any format/type at these sizes and unpack state."""
    u = model.unpack
    w, h, d = max(w, 0), max(h, 0), max(d, 0)
    row = max(u[E.GL_UNPACK_ROW_LENGTH], w) + u[E.GL_UNPACK_SKIP_PIXELS] + 8
    rows = max(u[E.GL_UNPACK_IMAGE_HEIGHT], h) + u[E.GL_UNPACK_SKIP_ROWS] + 1
    size = (d + u[E.GL_UNPACK_SKIP_IMAGES] + 1) * rows * row * 16 + 64
    return rng.randbytes(min(size, 1 << 22))


def random_call(rng, model, available):
    """Draw one call ``(name, args)`` and update the model."""
    kinds = [k for k in _GENERATORS if k in available]
    name = rng.choices(kinds, weights=[_GENERATORS[k][0] for k in kinds])[0]
    return name, _GENERATORS[name][1](rng, model)


def _name(rng, model):
    pool = model.textures + [0, model.max_name + 1, model.max_name + 2]
    return rng.choice(pool)


def _gen_textures(rng, model):
    n = rng.choice([1, 1, 2, 3])
    first = model.max_name + 1
    model.max_name += n
    model.textures += list(range(first, first + n))
    return (n,)


def _bind(rng, model):
    name = _name(rng, model)
    model.max_name = max(model.max_name, name)
    if name and name not in model.textures:
        model.textures.append(name)
    return (_pick(rng, TARGETS, BAD_ENUMS), name)


def _delete(rng, model):
    names = rng.sample(model.textures + [0, 99999], k=min(2, len(model.textures) + 2))
    return (names,)


def _active(rng, model):
    return (E.GL_TEXTURE0 + rng.choice([0, 0, 1, 2, 7, 8, 191, 192, -1]),)


def _scalar_param(rng):
    """(target, pname, value) for a scalar glTexParameter call.

    Mesa 22.3 crashes when GL_GENERATE_MIPMAP is on for a cube map and one
    face is specified while others are missing (measured: a NULL face), so
    the generator never turns it on for cube maps.
    """
    target = _pick(rng, TARGETS, BAD_ENUMS, 0.05)
    pname = rng.choice(list(PARAM_VALUES))
    value = rng.choice(PARAM_VALUES[pname])
    if pname == E.GL_GENERATE_MIPMAP and target == E.GL_TEXTURE_CUBE_MAP:
        value = E.GL_FALSE
    return target, pname, value


def _texparam_i(rng, model):
    target, pname, value = _scalar_param(rng)
    return (target, pname, int(value))


def _texparam_f(rng, model):
    target, pname, value = _scalar_param(rng)
    return (target, pname, float(value))


def _texparam_fv(rng, model):
    pname = rng.choice(list(VECTOR_PARAMS) + [p for p in PARAM_VALUES if p != E.GL_GENERATE_MIPMAP])
    values = rng.choice(VECTOR_PARAMS[pname]) if pname in VECTOR_PARAMS else [rng.choice(PARAM_VALUES[pname])]
    return (rng.choice(TARGETS), pname, np.array(values, dtype=np.float32))


def _texparam_iv(rng, model):
    pname = rng.choice(list(VECTOR_PARAMS) + [p for p in PARAM_VALUES if p != E.GL_GENERATE_MIPMAP])
    values = rng.choice(VECTOR_PARAMS[pname]) if pname in VECTOR_PARAMS else [rng.choice(PARAM_VALUES[pname])]
    ints = [int(min(max(v, -2**31), 2**31 - 1)) for v in values]
    return (rng.choice(TARGETS), pname, np.array(ints, dtype=np.int32))


def _level(rng):
    return rng.choice([0, 0, 0, 1, 2, 3, -1, 15])


def _format_type(rng):
    return rng.choice(FORMAT_TYPES)


def _size(rng):
    return _pick(rng, SIZES, BAD_SIZES, 0.05)


_DEPTH_STENCIL_INTERNAL = {E.GL_DEPTH24_STENCIL8, E.GL_DEPTH_STENCIL, E.GL_DEPTH32F_STENCIL8}


def _teximage(dims):
    def gen(rng, model):
        target = _pick(rng, IMAGE_TARGETS[dims], BAD_ENUMS, 0.05)
        internal = _pick(rng, INTERNAL_FORMATS, BAD_INTERNAL, 0.05)
        fmt, typ = _format_type(rng)
        if internal in _DEPTH_STENCIL_INTERNAL and fmt == E.GL_DEPTH_COMPONENT:
            # A new depth-stencil image given only depth has undefined stencil
            # (GL 4.6 section 8.5); llvmpipe leaves garbage there on cube and
            # array targets (measured), so give both.
            fmt, typ = E.GL_DEPTH_STENCIL, E.GL_UNSIGNED_INT_24_8
        w, h, d = _size(rng), (_size(rng) if dims > 1 else 1), (_size(rng) if dims > 2 else 1)
        if target in FACES and rng.random() < 0.8:
            h = w
        border = rng.choice([0, 0, 0, 0, 1, 2])
        if border == 1 and model.unpack[E.GL_UNPACK_SWAP_BYTES]:
            # Mesa strips a border by adding unpack skips, which with
            # SWAP_BYTES reads out of bounds (see _pixelstore).
            border = 0
        sizes = [w, h, d][:dims]
        pixels = None if rng.random() < 0.1 else _pixels(rng, model, w, h, d)
        return (target, _level(rng), internal, *sizes, border, fmt, typ, pixels)

    return gen


def _texsubimage(dims):
    def gen(rng, model):
        target = _pick(rng, [t for t in IMAGE_TARGETS[dims] if t not in (E.GL_PROXY_TEXTURE_1D, E.GL_PROXY_TEXTURE_2D,
                                                                         E.GL_PROXY_TEXTURE_3D)], BAD_ENUMS, 0.05)
        fmt, typ = _format_type(rng)
        if fmt == E.GL_DEPTH_COMPONENT:
            # Depth alone into a depth-stencil image leaves stencil undefined
            # (GL 4.6 section 8.6); llvmpipe writes uninitialised bytes there
            # (measured: different on every run), so only whole pairs go in.
            fmt, typ = E.GL_DEPTH_STENCIL, E.GL_UNSIGNED_INT_24_8
        offsets = [rng.choice([0, 0, 1, 2, -1]) for _ in range(dims)]
        sizes = [rng.choice([0, 1, 2, 3, 4, 8]) for _ in range(dims)]
        w, h, d = (sizes + [1, 1])[:3]
        return (target, _level(rng), *offsets, *sizes, fmt, typ, _pixels(rng, model, w, h, d))

    return gen


def _texstorage(dims):
    def gen(rng, model):
        target = _pick(rng, STORAGE_TARGETS[dims], BAD_ENUMS, 0.05)
        internal = _pick(rng, INTERNAL_FORMATS, BAD_INTERNAL, 0.1)
        levels = rng.choice([1, 1, 2, 3, 5, 0, 20])
        sizes = [rng.choice([1, 2, 4, 5, 8, 16, 0]) for _ in range(dims)]
        if target == E.GL_TEXTURE_CUBE_MAP and dims == 2 and rng.random() < 0.8:
            sizes[1] = sizes[0]
        return (target, levels, internal, *sizes)

    return gen


def _pixelstore(rng, model):
    """A glPixelStorei call on the unpack state.

    Mesa 22.3 reads and writes out of bounds when UNPACK_SWAP_BYTES is on
    together with skips, a short ROW_LENGTH or IMAGE_HEIGHT (measured; see
    docs/mesa-behaviour.md), so the generator never combines them.
    """
    pname = rng.choice(UNPACK_PNAMES + [0x1234])
    u = model.unpack
    layout = [E.GL_UNPACK_ROW_LENGTH, E.GL_UNPACK_SKIP_PIXELS, E.GL_UNPACK_SKIP_ROWS, E.GL_UNPACK_IMAGE_HEIGHT,
              E.GL_UNPACK_SKIP_IMAGES]
    if u[E.GL_UNPACK_SWAP_BYTES] and pname in layout:
        return (pname, rng.choice([0, -1]))
    if pname == E.GL_UNPACK_SWAP_BYTES and any(u[p] for p in layout):
        return (pname, 0)
    if pname == E.GL_UNPACK_ALIGNMENT:
        value = rng.choice([1, 2, 4, 8, 3, 0])
    elif pname == E.GL_UNPACK_SWAP_BYTES:
        value = rng.choice([0, 1])
    else:
        value = rng.choice([0, 0, 1, 2, 3, 7, -1])
    ok = (pname in model.unpack and value >= 0
          and (pname != E.GL_UNPACK_ALIGNMENT or value in (1, 2, 4, 8)))
    if ok:
        model.unpack[pname] = value
    return (pname, value)


def _gen_samplers(rng, model):
    n = rng.choice([1, 2])
    start = (model.samplers[-1] if model.samplers else 0) + 1
    model.samplers += list(range(start, start + n))
    return (n,)


def _bind_sampler(rng, model):
    return (rng.choice([0, 0, 1, 3, 191, 192]), rng.choice(model.samplers + [0, 0, 77]))


def _sampler_param(rng, model):
    pname = rng.choice([p for p in PARAM_VALUES if p not in (E.GL_TEXTURE_BASE_LEVEL,)] + [E.GL_TEXTURE_BASE_LEVEL])
    return (rng.choice(model.samplers + [0, 77]) if model.samplers else 77, pname, int(rng.choice(PARAM_VALUES[pname])))


def _get_texparam(rng, model):
    return (_pick(rng, TARGETS, BAD_ENUMS, 0.1), _pick(rng, QUERY_PNAMES, [0x1234, E.GL_TEXTURE_WIDTH], 0.1))


def _get_level(rng, model):
    target = _pick(rng, TARGETS[:3] + FACES[:2] + [E.GL_PROXY_TEXTURE_2D, E.GL_TEXTURE_1D_ARRAY],
                   [E.GL_TEXTURE_CUBE_MAP, 0x1234], 0.1)
    return (target, _level(rng), _pick(rng, LEVEL_PNAMES, [0x1234, E.GL_TEXTURE_MIN_FILTER], 0.1))


def _no_args(rng, model):
    return ()


def _generate_mipmap(rng, model):
    return (_pick(rng, TARGETS, BAD_ENUMS, 0.1),)


#: name -> (weight, generator)
_GENERATORS = {
    "glGenTextures": (4, _gen_textures),
    "glBindTexture": (8, _bind),
    "glDeleteTextures": (1, _delete),
    "glActiveTexture": (2, _active),
    "glTexParameteri": (5, _texparam_i),
    "glTexParameterf": (3, _texparam_f),
    "glTexParameterfv": (1, _texparam_fv),
    "glTexParameteriv": (1, _texparam_iv),
    "glTexImage1D": (2, _teximage(1)),
    "glTexImage2D": (8, _teximage(2)),
    "glTexImage3D": (2, _teximage(3)),
    "glTexSubImage1D": (1, _texsubimage(1)),
    "glTexSubImage2D": (3, _texsubimage(2)),
    "glTexSubImage3D": (1, _texsubimage(3)),
    "glTexStorage1D": (1, _texstorage(1)),
    "glTexStorage2D": (2, _texstorage(2)),
    "glTexStorage3D": (1, _texstorage(3)),
    "glPixelStorei": (2, _pixelstore),
    "glGenSamplers": (1, _gen_samplers),
    "glBindSampler": (1, _bind_sampler),
    "glSamplerParameteri": (1, _sampler_param),
    "glGetTexParameteriv": (2, _get_texparam),
    "glGetTexLevelParameteriv": (2, _get_level),
    "glGetError": (1, _no_args),
    "glGenerateMipmap": (1, _generate_mipmap),
}


def random_sequence(rng, length, available):
    """Draw a whole sequence of ``length`` calls (the model evolves as it goes)."""
    model = Model()
    return [random_call(rng, model, available) for _ in range(length)]


# --------------------------------------------------------------------------
# Running and comparing


def _normalise(value):
    """Results as comparable bytes/tuples (PyOpenGL and pygl_soft return types differ)."""
    if value is None:
        return None
    if isinstance(value, (bytes, bytearray)):
        return ("bytes", bytes(value))
    array = np.asarray(value)
    if array.dtype.kind in "fc":
        return (array.dtype.str, array.shape, array.tobytes())
    return ("int", array.shape, tuple(int(v) for v in array.ravel()))


def _dump_queries(gl, active_unit):
    """The queries that make up the final state, as calls (name, args)."""
    calls = []
    for unit in (0, 1):
        calls.append(("glActiveTexture", (E.GL_TEXTURE0 + unit,)))
        for target in TARGETS:
            calls.append(("glGetIntegerv", (BINDINGS[target],)))
            for pname in QUERY_PNAMES:
                calls.append(("glGetTexParameteriv", (target, pname)))
                calls.append(("glGetTexParameterfv", (target, pname)))
            faces = FACES if target == E.GL_TEXTURE_CUBE_MAP else [target]
            for face in faces:
                for level in range(4):
                    for pname in LEVEL_PNAMES:
                        calls.append(("glGetTexLevelParameteriv", (face, level, pname)))
    calls.append(("glActiveTexture", (E.GL_TEXTURE0 + active_unit,)))
    for pname in UNPACK_PNAMES:
        calls.append(("glGetIntegerv", (pname,)))
    return calls


_READBACKS = {
    "color": [(E.GL_RGBA, E.GL_FLOAT), (E.GL_RGBA, E.GL_UNSIGNED_BYTE)],
    "integer": [(E.GL_RGBA_INTEGER, E.GL_INT)],
    "depth": [(E.GL_DEPTH_COMPONENT, E.GL_FLOAT)],
    "depth_stencil": [(E.GL_DEPTH_COMPONENT, E.GL_FLOAT), (E.GL_DEPTH_STENCIL, E.GL_UNSIGNED_INT_24_8)],
}


def _image_queries(soft_gl, unit_count=2):
    """glGetTexImage calls for every defined level bound on units 0..unit_count-1."""
    from pygl_soft.core.entry import current_context

    ctx = current_context()
    calls = []
    for unit in range(unit_count):
        calls.append(("glActiveTexture", (E.GL_TEXTURE0 + unit,)))
        for target in TARGETS:
            tex = ctx.bound_texture(target, unit)
            faces = FACES if target == E.GL_TEXTURE_CUBE_MAP else [target]
            for f_i, face in enumerate(faces):
                for level in range(4):
                    img = tex.image(f_i, level)
                    if img is None or img.width * img.height * img.depth == 0:
                        continue
                    fmt = img.fmt
                    kind = ("depth_stencil" if fmt.base_format == E.GL_DEPTH_STENCIL else
                            "depth" if fmt.is_depth else "integer" if fmt.is_integer else "color")
                    size = img.width * img.height * img.depth * 16 + 256
                    for format, type in _READBACKS[kind]:
                        calls.append(("readback", (face, level, format, type, size)))
    return calls


@dataclass
class SequenceResult:
    """The outcome of one sequence on both devices."""

    calls: int
    compared: int
    mismatches: list


def run_sequence(seq, soft_gl, mesa_gl, new_contexts):
    """Run ``seq`` on both devices, then compare the final state.

    ``new_contexts()`` must make fresh current contexts on both devices.
    """
    new_contexts()
    mismatches = []
    compared = 0

    def both(name, args, phase):
        nonlocal compared
        if name == "readback":
            # glGetTexImage into an explicit buffer on both devices (PyOpenGL
            # cannot size results for every format): compare the whole buffer.
            *image, size = args
            buf = np.full(size, 0xAB, dtype=np.uint8)
            try:
                soft_gl.glGetTexImage(*image, buf)
                r_soft = buf.tobytes()
            except Exception as exc:
                r_soft = ("exception", type(exc).__name__, str(exc))
            r_mesa = get_tex_image(mesa_gl, *image, size)
            name = "glGetTexImage"
        else:
            try:
                r_soft = getattr(soft_gl, name)(*args)
            except Exception as exc:  # a Python error on our side is a finding too
                r_soft = ("exception", type(exc).__name__, str(exc))
            r_mesa = call(mesa_gl, name, args)
        e_soft, e_mesa = int(soft_gl.glGetError()), int(mesa_gl.glGetError())
        compared += 1
        if isinstance(r_soft, tuple) and r_soft and r_soft[0] == "exception":
            mismatches.append((phase, name, _short(args), "pygl_soft raised", r_soft[1:], e_mesa))
            return
        if e_soft != e_mesa:
            mismatches.append((phase, name, _short(args), "error", hex(e_soft), hex(e_mesa)))
        elif name.startswith(("glGet", "glIs")) and name != "glGetError":
            if _normalise(r_soft) != _normalise(r_mesa):
                mismatches.append((phase, name, _short(args), "result", _brief(r_soft), _brief(r_mesa)))

    for name, args in seq:
        if name in ("glGenTextures", "glGenSamplers"):
            # Names must agree; compare them as results.
            r_soft, r_mesa = getattr(soft_gl, name)(*args), getattr(mesa_gl, name)(*args)
            soft_gl.glGetError(), mesa_gl.glGetError()
            compared += 1
            if _normalise(r_soft) != _normalise(r_mesa):
                mismatches.append(("call", name, args, "names", _brief(r_soft), _brief(r_mesa)))
            continue
        both(name, args, "call")
    active = int(soft_gl.glGetIntegerv(E.GL_ACTIVE_TEXTURE)) - E.GL_TEXTURE0
    mesa_gl.glGetError()
    for name, args in _dump_queries(soft_gl, active) + _image_queries(soft_gl):
        both(name, args, "state")
    return SequenceResult(len(seq), compared, mismatches)


def _short(args):
    return tuple(f"<{len(a)} bytes>" if isinstance(a, (bytes, bytearray)) else a for a in args)


def _brief(value):
    text = repr(value)
    return text if len(text) < 120 else text[:117] + "..."


# --------------------------------------------------------------------------
# Many sequences, in crash-proof worker processes


def sequence_seed(seed: int, index: int) -> int:
    """The random seed of sequence ``index`` of a run seeded ``seed``."""
    return seed * 1_000_003 + index


@dataclass
class RunTotals:
    """Figures of a fuzzer run."""

    sequences: int = 0
    calls: int = 0
    compared: int = 0
    mismatches: list = field(default_factory=list)
    #: Sequences that crashed Mesa every time they ran alone (three fresh processes).
    mesa_crashes: list = field(default_factory=list)
    #: Worker crashes that did not recur when the sequence ran alone.
    flaky_crashes: int = 0


def _run_worker(seed, length, indices):
    """Run ``indices`` in a worker process; return (results by index, crashed)."""
    import json
    import os
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    env = dict(os.environ, PYTHONPATH=str(root) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    proc = subprocess.run([sys.executable, "-m", "conformance.fuzz_worker", str(seed), str(length),
                           *map(str, indices)], capture_output=True, text=True, env=env, cwd=root)
    results = {}
    for line in proc.stdout.splitlines():
        if line.startswith("{"):
            item = json.loads(line)
            results[item["i"]] = item
    if proc.returncode != 0 and proc.returncode > 0 and not results and "Traceback" in proc.stderr:
        raise RuntimeError(f"fuzz worker failed:\n{proc.stderr[-3000:]}")
    return results, proc.returncode != 0


def run_many(seed: int, count: int, length: int, workers: int = 2, chunk: int = 40, progress=None) -> RunTotals:
    """Run sequences 0..count-1 of ``seed`` against Mesa in worker processes.

    A worker that dies (Mesa crashed) is replaced; the sequence it died on is
    run again alone, and counted as a Mesa crash only if it crashes again.
    """
    from concurrent.futures import ThreadPoolExecutor

    totals = RunTotals()
    pending = [list(range(start, min(start + chunk, count))) for start in range(0, count, chunk)]

    def work(indices):
        done = {}
        todo = list(indices)
        crashes = []
        flaky = 0
        while todo:
            results, crashed = _run_worker(seed, length, todo)
            done.update(results)
            todo = [i for i in todo if i not in done]
            if crashed and todo:
                # The sequence the worker died on runs alone, up to three
                # times: a crash every time is a finding, else it was flaky.
                suspect = todo.pop(0)
                for _ in range(3):
                    alone, _crashed = _run_worker(seed, length, [suspect])
                    if suspect in alone:
                        done.update(alone)
                        flaky += 1
                        break
                else:
                    crashes.append(suspect)
        return done, crashes, flaky

    with ThreadPoolExecutor(max_workers=workers) as pool:
        for done, crashes, flaky in pool.map(work, pending):
            for item in done.values():
                totals.sequences += 1
                totals.calls += item["calls"]
                totals.compared += item["compared"]
                totals.mismatches += [(item["i"], m) for m in item["mismatches"]]
            totals.mesa_crashes += crashes
            totals.flaky_crashes += flaky
            if progress is not None:
                progress(totals)
    return totals
