"""glGenerateMipmap cases: pygl_soft.soft.mipgen against real Mesa llvmpipe, byte for byte.

Used by tests/test_mipgen_mesa.py (the default slice) and by the
conformance command (the long sweep).

Each case uploads deterministic random texels to Mesa in a client format
that is exact for the storage, calls glGenerateMipmap, reads every level
back the same way, converts them to stored texels (``InternalFormat``
columns) and compares them with ``generate_mipmaps`` run on Mesa's own
level 0 (so the upload conversion does not matter).

Known inexact cases live in EXPECTED_FAILURES with their figures: the test
checks they do not get worse and that they still fail (a fix must update
the table).  ``PYGL_LONG=1`` widens the sweep (more sizes, every target for
every format).  ``python -m conformance.mipgen_cases [--long] [--table]``
prints the family's figures (``--table``: one line per case).

Fresh mutable 1-D arrays with an odd width and several layers hit a Mesa
bug (their generated levels stay in a stale resource): the model's levels
are zeros on the blit path (``generate_mipmaps``) and go through
``stale_1d_array_readback`` on the CPU path (pygl_soft.core.mipmap_mesa_bugs).
"""
from __future__ import annotations

import ctypes
import os
from dataclasses import dataclass

import numpy as np

from pygl_soft.core import enums as E
from pygl_soft.core.mipmap_mesa_bugs import stale_1d_array_readback, uses_cpu_fallback
from pygl_soft.formats.internal import lookup
from pygl_soft.soft.mipgen import generate_mipmaps, mipmap_path

LONG = os.environ.get("PYGL_LONG") == "1"  # the test slice widens to the long sweep

# ------------------------------------------------------------ format table
# name: (internal format, read/upload format, type, data kind)
FORMATS = {
    "RGBA8": (E.GL_RGBA8, E.GL_RGBA, E.GL_UNSIGNED_BYTE, "int"),
    "RGB8": (E.GL_RGB8, E.GL_RGB, E.GL_UNSIGNED_BYTE, "int"),
    "RG8": (E.GL_RG8, E.GL_RG, E.GL_UNSIGNED_BYTE, "int"),
    "R8": (E.GL_R8, E.GL_RED, E.GL_UNSIGNED_BYTE, "int"),
    "RGBA/BGRA": (E.GL_RGBA, E.GL_BGRA, E.GL_UNSIGNED_BYTE, "int"),  # stored B8G8R8A8
    "RGBA8/BGRA": (E.GL_RGBA8, E.GL_BGRA, E.GL_UNSIGNED_BYTE, "int"),
    "LUMINANCE8": (E.GL_LUMINANCE8, E.GL_LUMINANCE, E.GL_UNSIGNED_BYTE, "int"),
    "ALPHA8": (E.GL_ALPHA8, E.GL_ALPHA, E.GL_UNSIGNED_BYTE, "int"),
    "LUMINANCE8_ALPHA8": (E.GL_LUMINANCE8_ALPHA8, E.GL_LUMINANCE_ALPHA, E.GL_UNSIGNED_BYTE, "int"),
    "INTENSITY8": (E.GL_INTENSITY8, E.GL_RED, E.GL_UNSIGNED_BYTE, "int"),
    "LUMINANCE4_ALPHA4": (E.GL_LUMINANCE4_ALPHA4, E.GL_LUMINANCE_ALPHA, E.GL_UNSIGNED_BYTE, "int"),
    "3": (3, E.GL_RGB, E.GL_UNSIGNED_BYTE, "int"),
    "4": (4, E.GL_RGBA, E.GL_UNSIGNED_BYTE, "int"),
    "RGB": (E.GL_RGB, E.GL_RGB, E.GL_UNSIGNED_BYTE, "int"),
    "LUMINANCE": (E.GL_LUMINANCE, E.GL_LUMINANCE, E.GL_UNSIGNED_BYTE, "int"),
    "LUMINANCE_ALPHA": (E.GL_LUMINANCE_ALPHA, E.GL_LUMINANCE_ALPHA, E.GL_UNSIGNED_BYTE, "int"),
    "INTENSITY": (E.GL_INTENSITY, E.GL_RED, E.GL_UNSIGNED_BYTE, "int"),
    "ALPHA": (E.GL_ALPHA, E.GL_ALPHA, E.GL_UNSIGNED_BYTE, "int"),
    "RGBA": (E.GL_RGBA, E.GL_RGBA, E.GL_UNSIGNED_BYTE, "int"),
    "RGBA/US": (E.GL_RGBA, E.GL_RGBA, E.GL_UNSIGNED_SHORT, "int"),  # stored R16G16B16A16
    "RGBA/4444": (E.GL_RGBA, E.GL_RGBA, E.GL_UNSIGNED_SHORT_4_4_4_4, "int"),
    "RGBA/5551": (E.GL_RGBA, E.GL_RGBA, E.GL_UNSIGNED_SHORT_5_5_5_1, "int"),
    "RGB/332": (E.GL_RGB, E.GL_RGB, E.GL_UNSIGNED_BYTE_3_3_2, "int"),
    "SRGB8": (E.GL_SRGB8, E.GL_RGB, E.GL_UNSIGNED_BYTE, "int"),
    "SRGB8_ALPHA8": (E.GL_SRGB8_ALPHA8, E.GL_RGBA, E.GL_UNSIGNED_BYTE, "int"),
    "SLUMINANCE8": (E.GL_SLUMINANCE8, E.GL_LUMINANCE, E.GL_UNSIGNED_BYTE, "int"),
    "SLUMINANCE8_ALPHA8": (E.GL_SLUMINANCE8_ALPHA8, E.GL_LUMINANCE_ALPHA, E.GL_UNSIGNED_BYTE, "int"),
    "SR8": (0x8FBD, E.GL_RED, E.GL_UNSIGNED_BYTE, "int"),
    "SRG8": (0x8FBE, E.GL_RG, E.GL_UNSIGNED_BYTE, "int"),
    "RGBA16": (E.GL_RGBA16, E.GL_RGBA, E.GL_UNSIGNED_SHORT, "int"),
    "RGB16": (E.GL_RGB16, E.GL_RGB, E.GL_UNSIGNED_SHORT, "int"),
    "RG16": (E.GL_RG16, E.GL_RG, E.GL_UNSIGNED_SHORT, "int"),
    "R16": (E.GL_R16, E.GL_RED, E.GL_UNSIGNED_SHORT, "int"),
    "LUMINANCE16": (E.GL_LUMINANCE16, E.GL_LUMINANCE, E.GL_UNSIGNED_SHORT, "int"),
    "LUMINANCE12_ALPHA4": (E.GL_LUMINANCE12_ALPHA4, E.GL_LUMINANCE_ALPHA, E.GL_UNSIGNED_SHORT, "int"),
    "RGB565": (E.GL_RGB565, E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5, "int"),
    "RGB/565": (E.GL_RGB, E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5, "int"),
    "RGBA4": (E.GL_RGBA4, E.GL_RGBA, E.GL_UNSIGNED_SHORT_4_4_4_4, "int"),
    "RGB4": (E.GL_RGB4, E.GL_RGBA, E.GL_UNSIGNED_SHORT_4_4_4_4, "int"),
    "RGBA2": (E.GL_RGBA2, E.GL_RGBA, E.GL_UNSIGNED_SHORT_4_4_4_4, "int"),
    "RGB5_A1": (E.GL_RGB5_A1, E.GL_RGBA, E.GL_UNSIGNED_SHORT_5_5_5_1, "int"),
    "RGB5": (E.GL_RGB5, E.GL_RGBA, E.GL_UNSIGNED_SHORT_5_5_5_1, "int"),
    "R3_G3_B2": (E.GL_R3_G3_B2, E.GL_RGB, E.GL_UNSIGNED_BYTE_3_3_2, "int"),
    "RGB10_A2": (E.GL_RGB10_A2, E.GL_RGBA, E.GL_UNSIGNED_INT_2_10_10_10_REV, "int"),
    "RGB10": (E.GL_RGB10, E.GL_RGBA, E.GL_UNSIGNED_INT_2_10_10_10_REV, "int"),
    "R8_SNORM": (E.GL_R8_SNORM, E.GL_RED, E.GL_BYTE, "int"),
    "RGB8_SNORM": (E.GL_RGB8_SNORM, E.GL_RGB, E.GL_BYTE, "int"),
    "RGBA8_SNORM": (E.GL_RGBA8_SNORM, E.GL_RGBA, E.GL_BYTE, "int"),
    "RG16_SNORM": (E.GL_RG16_SNORM, E.GL_RG, E.GL_SHORT, "int"),
    "RGBA16_SNORM": (E.GL_RGBA16_SNORM, E.GL_RGBA, E.GL_SHORT, "int"),
    "LUMINANCE8_SNORM": (E.GL_LUMINANCE8_SNORM, E.GL_LUMINANCE, E.GL_BYTE, "int"),
    "INTENSITY8_SNORM": (E.GL_INTENSITY8_SNORM, E.GL_RED, E.GL_BYTE, "int"),
    "LUMINANCE16_ALPHA16_SNORM": (E.GL_LUMINANCE16_ALPHA16_SNORM, E.GL_LUMINANCE_ALPHA, E.GL_SHORT, "int"),
    "ALPHA8_SNORM": (E.GL_ALPHA8_SNORM, E.GL_ALPHA, E.GL_BYTE, "int"),
    "RGB12": (E.GL_RGB12, E.GL_RGB, E.GL_UNSIGNED_SHORT, "int"),
    "ALPHA12": (E.GL_ALPHA12, E.GL_ALPHA, E.GL_UNSIGNED_SHORT, "int"),
    "R16F": (E.GL_R16F, E.GL_RED, E.GL_HALF_FLOAT, "half"),
    "RG16F": (E.GL_RG16F, E.GL_RG, E.GL_HALF_FLOAT, "half"),
    "RGB16F": (E.GL_RGB16F, E.GL_RGB, E.GL_HALF_FLOAT, "half"),
    "RGBA16F": (E.GL_RGBA16F, E.GL_RGBA, E.GL_HALF_FLOAT, "half"),
    "LUMINANCE16F": (E.GL_LUMINANCE16F_ARB, E.GL_LUMINANCE, E.GL_HALF_FLOAT, "half"),
    "INTENSITY16F": (E.GL_INTENSITY16F_ARB, E.GL_RED, E.GL_HALF_FLOAT, "half"),
    "LUMINANCE_ALPHA32F": (E.GL_LUMINANCE_ALPHA32F_ARB, E.GL_LUMINANCE_ALPHA, E.GL_FLOAT, "float"),
    "R32F": (E.GL_R32F, E.GL_RED, E.GL_FLOAT, "float"),
    "RG32F": (E.GL_RG32F, E.GL_RG, E.GL_FLOAT, "float"),
    "RGB32F": (E.GL_RGB32F, E.GL_RGB, E.GL_FLOAT, "float"),
    "RGBA32F": (E.GL_RGBA32F, E.GL_RGBA, E.GL_FLOAT, "float"),
    "ALPHA32F": (E.GL_ALPHA32F_ARB, E.GL_ALPHA, E.GL_FLOAT, "float"),
    # every bit pattern: NaNs, infinities, denormals, huge values
    "RGBA32F/bits": (E.GL_RGBA32F, E.GL_RGBA, E.GL_FLOAT, "bits"),
    "RGBA16F/bits": (E.GL_RGBA16F, E.GL_RGBA, E.GL_HALF_FLOAT, "bits"),
    "R11F_G11F_B10F": (E.GL_R11F_G11F_B10F, E.GL_RGB, E.GL_UNSIGNED_INT_10F_11F_11F_REV, "r11g11b10"),
    "RGB9_E5": (E.GL_RGB9_E5, E.GL_RGB, E.GL_UNSIGNED_INT_5_9_9_9_REV, "int"),
    "DEPTH_COMPONENT16": (E.GL_DEPTH_COMPONENT16, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_SHORT, "int"),
    "DEPTH_COMPONENT24": (E.GL_DEPTH_COMPONENT24, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT, "int"),
    "DEPTH_COMPONENT32": (E.GL_DEPTH_COMPONENT32, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT, "int"),
    "DEPTH_COMPONENT32F": (E.GL_DEPTH_COMPONENT32F, E.GL_DEPTH_COMPONENT, E.GL_FLOAT, "unit"),
}
_DEPTH_NAMES = {n for n in FORMATS if n.startswith("DEPTH")}

_NCOMP = {E.GL_RGBA: 4, E.GL_BGRA: 4, E.GL_RGB: 3, E.GL_RG: 2, E.GL_RED: 1, E.GL_LUMINANCE: 1,
          E.GL_ALPHA: 1, E.GL_LUMINANCE_ALPHA: 2, E.GL_DEPTH_COMPONENT: 1}
_ARRAY_TYPES = {E.GL_UNSIGNED_BYTE: np.uint8, E.GL_BYTE: np.int8, E.GL_UNSIGNED_SHORT: np.uint16,
                E.GL_SHORT: np.int16, E.GL_UNSIGNED_INT: np.uint32, E.GL_HALF_FLOAT: np.float16,
                E.GL_FLOAT: np.float32}
# packed type: (word dtype, fields MSB..LSB as (shift, bits) in R, G, B, A order)
_PACKED = {
    E.GL_UNSIGNED_SHORT_5_6_5: (np.uint16, [(11, 5), (5, 6), (0, 5)]),
    E.GL_UNSIGNED_SHORT_4_4_4_4: (np.uint16, [(12, 4), (8, 4), (4, 4), (0, 4)]),
    E.GL_UNSIGNED_SHORT_5_5_5_1: (np.uint16, [(11, 5), (6, 5), (1, 5), (0, 1)]),
    E.GL_UNSIGNED_BYTE_3_3_2: (np.uint8, [(5, 3), (2, 3), (0, 2)]),
    E.GL_UNSIGNED_INT_2_10_10_10_REV: (np.uint32, [(0, 10), (10, 10), (20, 10), (30, 2)]),
    E.GL_UNSIGNED_INT_10F_11F_11F_REV: (np.uint32, None),
    E.GL_UNSIGNED_INT_5_9_9_9_REV: (np.uint32, None),
}
_CUBE_FACES = [E.GL_TEXTURE_CUBE_MAP_POSITIVE_X + i for i in range(6)]
TARGET_NAMES = {E.GL_TEXTURE_1D: "1D", E.GL_TEXTURE_2D: "2D", E.GL_TEXTURE_3D: "3D",
                E.GL_TEXTURE_1D_ARRAY: "1D_ARRAY", E.GL_TEXTURE_2D_ARRAY: "2D_ARRAY",
                E.GL_TEXTURE_CUBE_MAP: "CUBE", E.GL_TEXTURE_CUBE_MAP_ARRAY: "CUBE_ARRAY"}


def _layout(fmt, typ):
    if typ in _PACKED:
        return _PACKED[typ][0], 1
    return _ARRAY_TYPES[typ], _NCOMP[fmt]


def _random_client(rng, kind, fmt, typ, texels):
    """Deterministic random client data of ``texels`` pixels."""
    dtype, nc = _layout(fmt, typ)
    shape = (texels, nc)
    if kind == "half":
        return rng.uniform(-4, 4, shape).astype(np.float16)
    if kind == "float":
        return rng.uniform(-3, 3, shape).astype(np.float32)
    if kind == "unit":
        return rng.uniform(0, 1, shape).astype(np.float32)
    if kind == "bits":
        width = np.dtype(dtype).itemsize * 8
        return rng.integers(0, 1 << width, shape, dtype=np.uint64).astype(f"u{width // 8}").view(dtype)
    if kind == "r11g11b10":  # finite codes in every field
        def field(mbits):
            return (rng.integers(0, 31, texels) << mbits) | rng.integers(0, 1 << mbits, texels)
        return (field(6) | (field(6) << 11) | (field(5) << 22)).astype(np.uint32)[:, None]
    info = np.iinfo(dtype)
    return rng.integers(info.min, info.max, shape, endpoint=True, dtype=np.int64).astype(dtype)


def _to_stored(ifmt, name, raw, fmt, typ):
    """Read-back client texels (..., nc) -> the InternalFormat's stored columns."""
    if typ in (E.GL_UNSIGNED_INT_10F_11F_11F_REV, E.GL_UNSIGNED_INT_5_9_9_9_REV):
        return raw.astype(ifmt.dtype)
    if typ in _PACKED:
        fields = _PACKED[typ][1]
        word = raw[..., 0].astype(np.int64)
        cols = [(word >> s) & ((1 << b) - 1) for s, b in fields][:ifmt.channels]
        return np.stack(cols, -1).astype(ifmt.dtype)
    if name == "DEPTH_COMPONENT24":
        return (raw.astype(np.int64) >> 8).astype(ifmt.dtype)  # Z24 read as UNSIGNED_INT
    if fmt == E.GL_BGRA:
        raw = raw[..., [2, 1, 0, 3]]
    if ifmt.kind == "unorm" and max(ifmt.bits) < 8 and typ == E.GL_UNSIGNED_BYTE:
        # 4-bit channels read as bytes: Mesa widens by replication (v * 17)
        return np.stack([raw[..., c].astype(np.int64) // (255 // ((1 << b) - 1))
                         for c, b in enumerate(ifmt.bits)], -1).astype(ifmt.dtype)
    return raw.astype(ifmt.dtype)


# ------------------------------------------------------------ Mesa side
@dataclass
class Case:
    name: str
    target: int
    size: tuple
    immutable: bool = False
    srgb_skip: bool = False

    @property
    def id(self):
        extra = ("/immutable" if self.immutable else "") + ("/skip_decode" if self.srgb_skip else "")
        return f"{self.name}/{TARGET_NAMES[self.target]}/{'x'.join(map(str, self.size))}{extra}"


def _dims(target, size):
    w = size[0]
    h = size[1] if len(size) > 1 else 1
    d = size[2] if len(size) > 2 else 1
    return w, h, d


def _upload(gl, target, level, ifmt, w, h, d, fmt, typ, data):
    from OpenGL.raw.GL.VERSION.GL_1_0 import glTexImage1D, glTexImage2D
    from OpenGL.raw.GL.VERSION.GL_1_2 import glTexImage3D

    buf = np.ascontiguousarray(data)
    ptr = buf.ctypes.data_as(ctypes.c_void_p)
    if target == E.GL_TEXTURE_1D:
        glTexImage1D(target, level, ifmt, w, 0, fmt, typ, ptr)
    elif target in (E.GL_TEXTURE_2D, E.GL_TEXTURE_1D_ARRAY) or target in _CUBE_FACES:
        glTexImage2D(target, level, ifmt, w, h, 0, fmt, typ, ptr)
    else:
        glTexImage3D(target, level, ifmt, w, h, d, 0, fmt, typ, ptr)


def _subupload(gl, target, w, h, d, fmt, typ, data):
    from OpenGL.raw.GL.VERSION.GL_1_1 import glTexSubImage1D, glTexSubImage2D
    from OpenGL.raw.GL.VERSION.GL_1_2 import glTexSubImage3D

    buf = np.ascontiguousarray(data)
    ptr = buf.ctypes.data_as(ctypes.c_void_p)
    if target == E.GL_TEXTURE_1D:
        glTexSubImage1D(target, 0, 0, w, fmt, typ, ptr)
    elif target in (E.GL_TEXTURE_2D, E.GL_TEXTURE_1D_ARRAY):
        glTexSubImage2D(target, 0, 0, 0, w, h, fmt, typ, ptr)
    else:
        glTexSubImage3D(target, 0, 0, 0, 0, w, h, d, fmt, typ, ptr)


def _read_level(gl, image_target, level, fmt, typ):
    from OpenGL.raw.GL.VERSION.GL_1_1 import glGetTexImage

    w = int(gl.glGetTexLevelParameteriv(image_target, level, E.GL_TEXTURE_WIDTH))
    if w == 0:
        return None
    h = int(gl.glGetTexLevelParameteriv(image_target, level, E.GL_TEXTURE_HEIGHT))
    d = int(gl.glGetTexLevelParameteriv(image_target, level, E.GL_TEXTURE_DEPTH))
    dtype, nc = _layout(fmt, typ)
    out = np.zeros((d, h, w, nc), dtype)
    glGetTexImage(image_target, level, fmt, typ, out.ctypes.data_as(ctypes.c_void_p))
    return out


def _read_level_by_copy(gl, tex, target, face, level, ifmt, fmt, typ):
    """Read a level through glCopyImageSubData into 2D textures (raw texels).

    Mesa's glGetTexImage of Z32_UNORM array and cube textures goes through
    float and is not exact (2D textures are: they take the memcpy path),
    so those levels are copied layer by layer into 2D textures first.
    """
    assert target != E.GL_TEXTURE_1D_ARRAY, "Mesa refuses glCopyImageSubData of Z32 1D arrays"
    image_target = face if target == E.GL_TEXTURE_CUBE_MAP else target
    w = int(gl.glGetTexLevelParameteriv(image_target, level, E.GL_TEXTURE_WIDTH))
    if w == 0:
        return None
    h = int(gl.glGetTexLevelParameteriv(image_target, level, E.GL_TEXTURE_HEIGHT))
    d = int(gl.glGetTexLevelParameteriv(image_target, level, E.GL_TEXTURE_DEPTH))
    if target == E.GL_TEXTURE_CUBE_MAP:
        slices = [(face - E.GL_TEXTURE_CUBE_MAP_POSITIVE_X, w, h)]
    else:
        slices = [(z, w, h) for z in range(d)]
    out = []
    for z, sw, sh in slices:
        tmp = int(gl.glGenTextures(1))
        gl.glBindTexture(E.GL_TEXTURE_2D, tmp)
        gl.glTexStorage2D(E.GL_TEXTURE_2D, 1, ifmt, sw, sh)
        gl.glCopyImageSubData(tex, target, level, 0, 0, z, tmp, E.GL_TEXTURE_2D, 0, 0, 0, 0, sw, sh, 1)
        assert gl.glGetError() == 0, "glCopyImageSubData failed"
        out.append(_read_level(gl, E.GL_TEXTURE_2D, 0, fmt, typ)[0])
        gl.glDeleteTextures([tmp])
    gl.glBindTexture(target, tex)
    return np.stack(out)


def _storage_call(gl, target, levels, ifmt, w, h, d):
    if target == E.GL_TEXTURE_1D:
        gl.glTexStorage1D(target, levels, ifmt, w)
    elif target in (E.GL_TEXTURE_2D, E.GL_TEXTURE_1D_ARRAY, E.GL_TEXTURE_CUBE_MAP):
        gl.glTexStorage2D(target, levels, ifmt, w, h)
    else:
        gl.glTexStorage3D(target, levels, ifmt, w, h, d)


def _num_levels(target, w, h, d):
    dims = [w] if target in (E.GL_TEXTURE_1D, E.GL_TEXTURE_1D_ARRAY) else \
        [w, h, d] if target == E.GL_TEXTURE_3D else [w, h]
    return int(np.floor(np.log2(max(dims)))) + 1


def mesa_generate(gl, case: Case, seed: int):
    """Upload, generate, read back. Returns (images, error) with images a list
    (one per face) of lists of stored-texel levels."""
    ifmt_enum, fmt, typ, kind = FORMATS[case.name]
    w, h, d = _dims(case.target, case.size)
    rng = np.random.default_rng(seed)
    faces = _CUBE_FACES if case.target == E.GL_TEXTURE_CUBE_MAP else [case.target]
    tex = int(gl.glGenTextures(1))
    gl.glBindTexture(case.target, tex)
    try:
        for pname in (E.GL_UNPACK_ALIGNMENT, E.GL_PACK_ALIGNMENT):
            gl.glPixelStorei(pname, 1)
        if case.srgb_skip:
            gl.glTexParameteri(case.target, E.GL_TEXTURE_SRGB_DECODE_EXT, E.GL_SKIP_DECODE_EXT)
        if case.immutable:
            _storage_call(gl, case.target, _num_levels(case.target, w, h, d), ifmt_enum, w, h, d)
        for face in faces:
            data = _random_client(rng, kind, fmt, typ, w * h * d)
            if case.immutable:
                _subupload(gl, face, w, h, d, fmt, typ, data)
            else:
                _upload(gl, face, 0, ifmt_enum, w, h, d, fmt, typ, data)
        assert gl.glGetError() == 0, f"{case.id}: upload failed"
        gl.glGenerateMipmap(case.target)
        err = gl.glGetError()
        images = []
        by_copy = case.name == "DEPTH_COMPONENT32" and case.target not in (E.GL_TEXTURE_1D, E.GL_TEXTURE_2D)
        for face in faces:
            levels, lvl = [], 0
            while True:
                if by_copy:
                    raw = _read_level_by_copy(gl, tex, case.target, face, lvl, ifmt_enum, fmt, typ)
                else:
                    raw = _read_level(gl, face, lvl, fmt, typ)
                if raw is None:
                    break
                levels.append(raw)
                lvl += 1
            images.append(levels)
        return images, err
    finally:
        gl.glDeleteTextures([tex])
        gl.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 4)
        gl.glPixelStorei(E.GL_PACK_ALIGNMENT, 4)


# ------------------------------------------------------------ comparison
@dataclass
class Figures:
    compared: int
    exact: int
    max_diff: float

    @property
    def share(self):
        return self.exact / self.compared if self.compared else 1.0

    def __str__(self):
        return f"{self.exact}/{self.compared} exact ({100 * self.share:.2f}%), max diff {self.max_diff:g}"


def run_case(gl, case: Case, seed: int = 1) -> Figures:
    """Compare Mesa and the model for one case (every face, every level)."""
    images, err = mesa_generate(gl, case, seed)
    assert err == 0, f"{case.id}: glGenerateMipmap error {err:#x}"
    _, fmt, typ, _ = FORMATS[case.name]
    compared = exact = 0
    max_diff = 0.0
    for face_levels in images:
        stored = [_to_stored(_format(case), case.name, lv, fmt, typ) for lv in face_levels]
        assert stored[0].view(np.uint8).any(), f"{case.id}: level 0 read back as zeros"
        target = E.GL_TEXTURE_CUBE_MAP_POSITIVE_X if case.target == E.GL_TEXTURE_CUBE_MAP else case.target
        model = generate_mipmaps(_format(case), target, stored[0], len(stored) - 1,
                                 srgb_decode=not case.srgb_skip, immutable=case.immutable)
        if stale_1d_array_levels(case) and uses_cpu_fallback(_format(case), not case.srgb_skip):
            model = stale_1d_array_readback(model)  # the blit path's zeros come from generate_mipmaps
        assert len(model) == len(stored) - 1
        for mine, ref in zip(model, stored[1:]):
            assert mine.shape == ref.shape, f"{case.id}: shape {mine.shape} vs {ref.shape}"
            mine_bytes = mine.view(np.uint8).reshape(mine.shape + (-1,))
            same = (mine_bytes == ref.view(np.uint8).reshape(ref.shape + (-1,))).all(axis=-1)
            compared += same.size
            exact += int(same.sum())
            with np.errstate(invalid="ignore"):
                diff = np.abs(mine.astype(np.float64) - ref.astype(np.float64))
            if diff.size and not same.all():
                max_diff = max(max_diff, float(np.nanmax(np.where(same, 0, np.nan_to_num(diff, nan=np.inf)))))
    return Figures(compared, exact, max_diff)


def stale_1d_array_levels(case: Case) -> bool:
    """Does Mesa leave this fresh texture's generated levels in a stale resource?

    A mutable 1-D array with more than one layer and an odd width, uploaded
    with the default MIN_FILTER and MAX_LEVEL (no mip chain allocated with
    level 0): see :mod:`pygl_soft.core.mipmap_mesa_bugs`.
    """
    w, layers, _ = _dims(case.target, case.size)
    return case.target == E.GL_TEXTURE_1D_ARRAY and not case.immutable and layers > 1 and w % 2 == 1


def _format(case: Case):
    ifmt_enum, fmt, typ, _ = FORMATS[case.name]
    return lookup(ifmt_enum, fmt, typ)


# ------------------------------------------------------------ the cases
def _sizes(long: bool):
    sizes_2d = [(5, 7), (16, 16), (33, 20)] + ([(1, 9), (13, 1), (64, 1), (1, 64), (100, 60), (255, 129),
                                                 (256, 256), (128, 3)] if long else [])
    target_sizes = {
        E.GL_TEXTURE_1D: [(7,), (64,)] + ([(1,), (255,), (256,)] if long else []),
        E.GL_TEXTURE_3D: [(5, 7, 3), (8, 4, 16)] + ([(1, 1, 13), (6, 1, 7), (16, 16, 5), (33, 9, 17)]
                                                   if long else []),
        E.GL_TEXTURE_1D_ARRAY: [(8, 3), (33, 1)] + ([(64, 5), (1, 4)] if long else []),
        E.GL_TEXTURE_2D_ARRAY: [(7, 5, 3)] + ([(16, 16, 2), (1, 9, 4), (33, 20, 3)] if long else []),
        E.GL_TEXTURE_CUBE_MAP: [(7, 7), (16, 16)] + ([(33, 33), (1, 1), (64, 64)] if long else []),
        E.GL_TEXTURE_CUBE_MAP_ARRAY: [(5, 5, 12)] + ([(16, 16, 6)] if long else []),
    }
    return sizes_2d, target_sizes
_CPU_FALLBACK_NAMES = ("SLUMINANCE8", "SLUMINANCE8_ALPHA8", "SR8", "SRG8", "RGB9_E5")
_STALE_1D_SIZES = [(7, 1), (7, 2), (13, 3), (13, 5), (15, 2), (9, 5), (3, 3), (33, 2), (8, 3), (16, 5),
                   (2, 2), (64, 1)]
TARGET_FORMATS = ["RGBA8", "RGBA32F", "RGB565", "SRGB8_ALPHA8", "SLUMINANCE8", "RGB9_E5",
                  "RGBA16F", "DEPTH_COMPONENT24"]


def cases(long: bool = LONG):
    """Every case of the sweep (``long``: the full one)."""
    sizes_2d, target_sizes = _sizes(long)
    out = []
    for name in FORMATS:
        for size in sizes_2d:
            out.append(Case(name, E.GL_TEXTURE_2D, size))
    extra_2d = [(1, 9), (13, 1), (256, 256), (100, 60)]
    for name in ("RGBA8", "RGBA32F"):
        out += [Case(name, E.GL_TEXTURE_2D, s) for s in extra_2d if s not in sizes_2d]
    for name in (FORMATS if long else TARGET_FORMATS):
        for target, sizes in target_sizes.items():
            if name in _DEPTH_NAMES and target == E.GL_TEXTURE_3D:
                continue  # depth formats are not legal 3D textures
            if name == "DEPTH_COMPONENT32" and target == E.GL_TEXTURE_1D_ARRAY:
                continue  # no exact read-back: glGetTexImage goes through float, no CopyImage
            out += [Case(name, target, s) for s in sizes]
    # immutable storage (glTexStorage) and the 1D-array quirk of mutable textures
    for name in ("RGBA8", "RGBA32F", "SLUMINANCE8"):
        out.append(Case(name, E.GL_TEXTURE_1D_ARRAY, (7, 3), immutable=True))
        out.append(Case(name, E.GL_TEXTURE_1D_ARRAY, (7, 3)))
    # the stale 1-D array levels on the CPU path (scrambled) and the blit path
    # (zeros): odd and even widths, 1, 2, 3 and 5 layers
    seen = {c.id for c in out}
    for name in _CPU_FALLBACK_NAMES + ("RGBA8", "RGBA16F"):
        for size in _STALE_1D_SIZES:
            for immutable in (False, True) if size == (13, 5) else (False,):
                case = Case(name, E.GL_TEXTURE_1D_ARRAY, size, immutable=immutable)
                if case.id not in seen:
                    out.append(case)
                    seen.add(case.id)
        # 2-D and cube-map arrays take the same allocation path and are not hit
        for target, size in ((E.GL_TEXTURE_2D_ARRAY, (7, 5, 3)), (E.GL_TEXTURE_2D_ARRAY, (13, 3, 2)),
                             (E.GL_TEXTURE_2D_ARRAY, (5, 1, 5)), (E.GL_TEXTURE_CUBE_MAP_ARRAY, (5, 5, 12))):
            case = Case(name, target, size)
            if case.id not in seen:
                out.append(case)
                seen.add(case.id)
    out.append(Case("RGBA8", E.GL_TEXTURE_2D, (33, 20), immutable=True))
    for name in ("SRGB8_ALPHA8", "SRGB8", "SLUMINANCE8", "SLUMINANCE8_ALPHA8"):
        out.append(Case(name, E.GL_TEXTURE_2D, (33, 20), srgb_skip=True))
    return out


CASES = cases()

#: Known inexact cases: id -> (exact share, max difference, reason).
EXPECTED_FAILURES: dict = {}




def main(argv=None) -> int:
    """``python -m conformance.mipgen_cases [--long] [--table]``: the family's figures.

    Prints every inexact case (and with ``--table`` every case), then the
    totals; returns 1 if a case not in EXPECTED_FAILURES is inexact.
    """
    import argparse

    from pygl_soft.reference import fresh_mesa

    parser = argparse.ArgumentParser(description=main.__doc__.splitlines()[0])
    parser.add_argument("--long", action="store_true", default=LONG, help="the long sweep (PYGL_LONG=1)")
    parser.add_argument("--table", action="store_true", help="one line per case")
    args = parser.parse_args(argv)
    gl = fresh_mesa()
    all_cases = cases(args.long)
    compared = exact = exact_cases = new = 0
    for case in all_cases:
        figures = run_case(gl, case)
        compared += figures.compared
        exact += figures.exact
        exact_cases += figures.exact == figures.compared
        inexact = figures.exact != figures.compared
        if inexact and case.id not in EXPECTED_FAILURES:
            new += 1
        if args.table or inexact:
            tag = "" if not inexact else ("  expected failure" if case.id in EXPECTED_FAILURES else "  NEW")
            print(f"{case.id:48s} {figures}{tag}")
    print(f"{'long sweep' if args.long else 'default slice'}: {exact_cases}/{len(all_cases)} cases exact, "
          f"{exact}/{compared} stored values exact, {len(EXPECTED_FAILURES)} expected failures, "
          f"{new} new inexact")
    return 1 if new else 0


if __name__ == "__main__":
    raise SystemExit(main())
