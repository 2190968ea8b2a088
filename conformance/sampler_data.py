"""Tables and small helpers shared by the sampler conformance suite and the sampler tests.

One definition each of what conformance/sampler_suite.py and
tests/test_sampler_*.py used to declare each on their own: the GL enums of
the client uploads, the colour-format table (:data:`FORMATS`, the suite's
formats, and :data:`COLOUR_FORMATS`, those plus the ones only texelFetch
tests), the client type -> numpy dtype map, the case seed, the (N, k) ->
(N, 4) input padding, pygl_soft's stored texels for client data, and the
bitwise figures the tests print.
"""
from __future__ import annotations

import zlib

import numpy as np

F32 = np.float32

__all__ = ["GL_BYTE", "GL_UNSIGNED_BYTE", "GL_SHORT", "GL_UNSIGNED_SHORT", "GL_INT", "GL_UNSIGNED_INT", "GL_FLOAT",
           "GL_RGB", "GL_RGBA", "GL_RGBA_INTEGER", "US_565", "US_4444", "US_5551", "GL_RED", "GL_GREEN",
           "GL_BLUE", "GL_ALPHA", "GL_ZERO", "GL_ONE", "FORMATS", "COLOUR_FORMATS", "DTYPE", "seed_of", "pad4",
           "mip_sizes", "random_texels", "stored_texels", "figures", "report"]

GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT = 0x1400, 0x1401, 0x1402, 0x1403
GL_INT, GL_UNSIGNED_INT, GL_FLOAT = 0x1404, 0x1405, 0x1406
GL_RGB, GL_RGBA, GL_RGBA_INTEGER = 0x1907, 0x1908, 0x8D99
US_565, US_4444, US_5551 = 0x8363, 0x8033, 0x8034
UI_10F_11F_11F, UI_5_9_9_9 = 0x8C3B, 0x8C3E  # packed float client types
GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_ZERO, GL_ONE = 0x1903, 0x1904, 0x1905, 0x1906, 0, 1

#: the suite's colour formats (order: the suite's case order):
#: name -> (internalformat, client format, client type, components (0: packed))
FORMATS = {
    "RGBA8": (0x8058, GL_RGBA, GL_UNSIGNED_BYTE, 4),
    "RGB8": (0x8051, GL_RGBA, GL_UNSIGNED_BYTE, 4),
    "R8": (0x8229, GL_RGBA, GL_UNSIGNED_BYTE, 4),
    "RG8": (0x822B, GL_RGBA, GL_UNSIGNED_BYTE, 4),
    "LUMINANCE8": (0x8040, GL_RGBA, GL_UNSIGNED_BYTE, 4),
    "ALPHA8": (0x803C, GL_RGBA, GL_UNSIGNED_BYTE, 4),
    "LUMINANCE8_ALPHA8": (0x8045, GL_RGBA, GL_UNSIGNED_BYTE, 4),
    "INTENSITY8": (0x804B, GL_RGBA, GL_UNSIGNED_BYTE, 4),
    "RGBA4": (0x8056, GL_RGBA, US_4444, 0),
    "RGB565": (0x8D62, GL_RGB, US_565, 0),
    "RGB5_A1": (0x8057, GL_RGBA, US_5551, 0),
    "SRGB8_ALPHA8": (0x8C43, GL_RGBA, GL_UNSIGNED_BYTE, 4),
    "RGBA16": (0x805B, GL_RGBA, GL_UNSIGNED_SHORT, 4),
    "RGBA16F": (0x881A, GL_RGBA, GL_FLOAT, 4),
    "RGBA32F": (0x8814, GL_RGBA, GL_FLOAT, 4),
    "RGBA8_SNORM": (0x8F97, GL_RGBA, GL_BYTE, 4),
    "R11F_G11F_B10F": (0x8C3A, GL_RGB, UI_10F_11F_11F, 0),
    "RGB9_E5": (0x8C3D, GL_RGB, UI_5_9_9_9, 0),
}
#: every colour format a sampler test uploads: :data:`FORMATS` and the texelFetch-only ones
#: (tests pick their own subsets, in their own order, by name)
COLOUR_FORMATS = dict(FORMATS, **{
    "SRGB8": (0x8C41, GL_RGBA, GL_UNSIGNED_BYTE, 4),
    "RGB16F": (0x881B, GL_RGBA, GL_FLOAT, 4),
    "RGBA16_SNORM": (0x8F9B, GL_RGBA, GL_SHORT, 4),
})
#: client type -> numpy dtype of one client word (packed types: the whole texel)
DTYPE = {GL_UNSIGNED_BYTE: np.uint8, GL_BYTE: np.int8, GL_UNSIGNED_SHORT: np.uint16, GL_SHORT: np.int16,
         GL_FLOAT: np.float32, GL_INT: np.int32, GL_UNSIGNED_INT: np.uint32, US_565: np.uint16,
         US_4444: np.uint16, US_5551: np.uint16, UI_10F_11F_11F: np.uint32, UI_5_9_9_9: np.uint32}


def seed_of(*parts) -> int:
    """A stable seed from any repr-able parts."""
    return zlib.crc32(repr(parts).encode())


def mip_sizes(dims):
    """x-first sizes of each level of a complete chain from ``dims``: halved (floor, at least 1) down to all 1."""
    out, sizes = [], list(dims)
    while True:
        out.append(list(sizes))
        if all(s == 1 for s in sizes):
            return out
        sizes = [max(1, s // 2) for s in sizes]


def pad4(a):
    """(N,) or (N, k <= 4) values as the (N, 4) float32 rows of a probe input (zeros after k)."""
    a = np.asarray(a, F32).reshape(len(a), -1)
    p = np.zeros((len(a), 4), F32)
    p[:, :a.shape[1]] = a
    return p


def random_texels(rng, dt, shape):
    """Random client words of dtype ``dt``: uniform in [-3, 3] for float32, else the type's whole range."""
    if dt == np.float32:
        return rng.uniform(-3, 3, shape).astype(F32)
    info = np.iinfo(dt)
    return rng.integers(info.min, info.max + 1, shape, dtype=dt)


def stored_texels(f, levels, fmt, typ, comps):
    """pygl_soft's stored texels (``convert.to_storage``) of client ``levels`` uploaded as ``fmt`` / ``typ``.

    ``f`` is the :class:`pygl_soft.formats.internal` format; ``comps`` 0 marks
    packed client types (no trailing component axis), else the client arrays
    end in a component / word axis.
    """
    from pygl_soft.formats import client, convert

    out = []
    for lv in levels:
        shape = lv.shape[:-1] if comps else lv.shape
        raw = client.decode(np.ascontiguousarray(lv).tobytes(), fmt, typ, int(np.prod(shape)))
        out.append(convert.to_storage(f, raw, fmt, typ).reshape(shape + (f.channels,)))
    return out


def figures(ref, got):
    """(samples, share of bitwise-exact samples, largest absolute difference)."""
    exact = (ref.view(np.uint32) == got.view(np.uint32)).all(axis=1)
    with np.errstate(invalid="ignore"):
        d = np.abs(ref.astype(np.float64) - got)
        diff = float(np.nanmax(np.where(exact[:, None], 0, d))) if ref.size else 0.0
    return len(ref), float(exact.mean()), diff


def report(case_id, n, share, diff):
    """Print a case's figures; returns its failure line, or None when every sample is exact."""
    print(f"{case_id}: {n} samples, {share * 100:.2f}% exact")
    return None if share == 1.0 else f"{case_id}: {share:.4f} exact of {n}, max diff {diff:.3g}"
