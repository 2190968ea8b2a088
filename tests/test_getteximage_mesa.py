"""glGetTexImage byte for byte against Mesa, for every internal format.

Each case uploads a deterministic pattern (all byte values for byte types,
extremes and random words for wider ones, ramps, values outside [0, 1],
NaN, infinities and denormals for float types) to a 16x16 texture with one
(format, type) pair, then reads it back with EVERY legal (format, type) and
compares with Mesa's glGetTexImage of the same texture.  Ours runs
``client.decode -> convert.to_storage -> convert.from_storage ->
client.encode``; the readback error codes come from ``convert.check_readback``.

By default a few upload pairs per internal format run (about 15 s); with
``PYGL_LONG=1`` every legal upload pair does (some minutes).

Mesa 22.3 cannot be asked some things: a GL_COLOR_INDEX readback of a
depth/stencil texture crashes it, and GL_STENCIL_INDEX with GL_BITMAP (upload
into a stencil texture, or readback) hangs it (``unreachable()`` in
``_mesa_format_from_format_and_type``); those are skipped.  A depth/stencil
texture uploaded with GL_DEPTH_COMPONENT has undefined stencil (Mesa leaves
malloc'ed memory there), so its stencil bytes are not compared; nor is a
stencil texture given GL_UNSIGNED_INT_10F_11F_11F_REV or 5_9_9_9_REV data
(undefined behaviour in Mesa's ``extract_uint_indexes``: the stencil is
uninitialised memory).
"""
import ctypes
import os
from collections import Counter

import numpy as np
import pytest

from pygl_soft.core import enums as E
from pygl_soft.formats import client as C
from pygl_soft.formats import convert as V
from pygl_soft.formats import internal as I

W = H = 16
COUNT = W * H
LONG = os.environ.get("PYGL_LONG") == "1"

#: Combinations known to differ from Mesa: (internal, upload format, upload
#: type, readback format, readback type) -> reason.  Empty: none found.
EXPECTED_FAILURES = {}

TOTALS = Counter()

_FLOAT_SPECIALS = np.array([
    np.nan, np.inf, -np.inf, 0.0, -0.0, 1.0, -1.0, 0.5, 2.0, 1e-40, -1e-40, 1.17549435e-38,
    65504.0, 65520.0, 70000.0, 1e30, -1e30, 0.49999997, 0.50000006, 0.99999994, 1.00000012,
    -0.99999994, 2.0 ** -25, 6.1e-5, 64512.0, 65024.0, 65025.0, 4294967296.0, 1.5, -0.5,
], np.float32)


def _floats(n, rng):
    """Specials, unorm8 rounding boundaries, a ramp across [-0.5, 1.5], randoms."""
    k = np.arange(256, dtype=np.float32)
    bounds = ((k + np.float32(0.5)) / np.float32(255)).astype(np.float32)
    parts = [_FLOAT_SPECIALS, bounds, np.nextafter(bounds, np.float32(2)),
             np.linspace(-0.5, 1.5, 257).astype(np.float32),
             rng.random(n).astype(np.float32), (rng.random(n) * 4 - 2).astype(np.float32)]
    v = np.concatenate(parts)
    return v[:n] if v.size >= n else np.resize(v, n)


def pattern(format, type, count, seed=0):
    """Deterministic client bytes for ``count`` pixels of (format, type)."""
    rng = np.random.default_rng(seed + type * 7 + format)
    lay = C.layout(format, type)
    if type == E.GL_BITMAP:
        return rng.integers(0, 256, (count + 7) // 8, dtype=np.uint8).tobytes()
    nvals = count * lay.components
    if type == E.GL_FLOAT:
        return _floats(nvals, rng).astype("<f4").tobytes()
    if type == E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV:
        w = np.empty((count, 2), "<u4")
        w[:, 0] = _floats(count, rng).view(np.uint32)
        w[:, 1] = rng.integers(0, 2**32, count, dtype=np.uint64).astype(np.uint32)
        return w.tobytes()
    if type in (E.GL_HALF_FLOAT, C.GL_HALF_FLOAT_OES):
        spec = np.array([0x7E00, 0x7C01, 0x7C00, 0xFC00, 0x0000, 0x8000, 0x3C00, 0xBC00, 0x0001,
                         0x83FF, 0x7BFF, 0x3800, 0x3BFF, 0x3C01], np.uint16)
        ramp = np.linspace(-0.5, 1.5, 300).astype(np.float16).view(np.uint16)
        rnd = rng.integers(0, 65536, nvals, dtype=np.uint32).astype(np.uint16)
        return np.resize(np.concatenate([spec, ramp, rnd]), nvals).astype("<u2").tobytes()
    if lay.element_size == 1 and not lay.packed:
        t = np.arange(count)[:, None]
        c = np.arange(lay.components)[None, :]
        return ((t + 67 * c) % 256).astype(np.uint8).tobytes()
    if lay.packed and lay.element_size == 1:
        return (np.arange(count) % 256).astype(np.uint8).tobytes()
    nbytes = count * lay.bytes_per_pixel
    data = rng.integers(0, 256, nbytes, dtype=np.uint8)
    esize = lay.element_size
    extremes = {2: [0, 0xFFFF, 0x8000, 0x7FFF, 1, 0xFFFE, 0x0080, 0x00FF],
                4: [0, 0xFFFFFFFF, 0x80000000, 0x7FFFFFFF, 1, 0xFFFFFFFE, 0x00FFFFFF,
                    0xFF000000, 0x3F800000, 0x7F800000]}[esize]
    ex = np.array(extremes, {2: "<u2", 4: "<u4"}[esize]).view(np.uint8)
    data[:ex.size] = ex[:nbytes]
    return data.tobytes()


def _readback_pairs():
    return [(f, t) for f in C.FORMATS for t in C.TYPES if C.check_format_type(f, t) is None]


def _upload_pairs(internal):
    out = []
    for f in C.FORMATS:
        for t in C.TYPES:
            if C.check_format_type(f, t) is not None:
                continue
            if not I.formats_agree(internal, f) or I.integer_mismatch(internal, f):
                continue
            if f == C.GL_YCBCR_MESA:
                continue
            if f == E.GL_STENCIL_INDEX and t == E.GL_BITMAP:
                continue  # hangs Mesa
            out.append((f, t))
    return out


_NATURAL = {  # preferred first upload per base format
    E.GL_RGBA: (E.GL_RGBA, E.GL_UNSIGNED_BYTE), E.GL_RGB: (E.GL_RGB, E.GL_UNSIGNED_BYTE),
    E.GL_RG: (E.GL_RG, E.GL_UNSIGNED_BYTE), E.GL_RED: (E.GL_RED, E.GL_UNSIGNED_BYTE),
    E.GL_ALPHA: (E.GL_ALPHA, E.GL_UNSIGNED_BYTE), E.GL_LUMINANCE: (E.GL_LUMINANCE, E.GL_UNSIGNED_BYTE),
    E.GL_LUMINANCE_ALPHA: (E.GL_LUMINANCE_ALPHA, E.GL_UNSIGNED_BYTE),
    E.GL_INTENSITY: (E.GL_RED, E.GL_UNSIGNED_BYTE),
    E.GL_DEPTH_COMPONENT: (E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT),
    E.GL_DEPTH_STENCIL: (E.GL_DEPTH_STENCIL, E.GL_UNSIGNED_INT_24_8),
    E.GL_STENCIL_INDEX: (E.GL_STENCIL_INDEX, E.GL_UNSIGNED_BYTE),
}
_EXTRA = {  # more uploads for the formats most programs use
    E.GL_RGBA8: [(E.GL_BGRA, E.GL_UNSIGNED_BYTE), (E.GL_RGBA, E.GL_UNSIGNED_SHORT_4_4_4_4),
                 (E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5), (E.GL_LUMINANCE_ALPHA, E.GL_FLOAT),
                 (E.GL_RGBA, E.GL_HALF_FLOAT), (E.GL_RGBA, E.GL_SHORT)],
    E.GL_RGBA: [(E.GL_RGBA, E.GL_UNSIGNED_SHORT), (E.GL_BGRA, E.GL_UNSIGNED_INT_8_8_8_8_REV),
                (E.GL_RGBA, E.GL_UNSIGNED_SHORT_5_5_5_1)],
    E.GL_RGB: [(E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5), (E.GL_RGB, E.GL_UNSIGNED_BYTE_3_3_2)],
    E.GL_LUMINANCE: [(E.GL_LUMINANCE, E.GL_UNSIGNED_SHORT), (E.GL_RGBA, E.GL_UNSIGNED_BYTE)],
    E.GL_RGBA16F: [(E.GL_RGBA, E.GL_HALF_FLOAT)],
    E.GL_RGBA32F: [(E.GL_RGBA, E.GL_HALF_FLOAT), (E.GL_RGB, E.GL_UNSIGNED_INT_10F_11F_11F_REV)],
    E.GL_RGB9_E5: [(E.GL_RGB, E.GL_UNSIGNED_INT_5_9_9_9_REV)],
    E.GL_R11F_G11F_B10F: [(E.GL_RGB, E.GL_UNSIGNED_INT_10F_11F_11F_REV)],
    E.GL_DEPTH_COMPONENT24: [(E.GL_DEPTH_COMPONENT, E.GL_FLOAT), (E.GL_DEPTH_COMPONENT, E.GL_SHORT)],
    E.GL_DEPTH_COMPONENT32F: [(E.GL_DEPTH_COMPONENT, E.GL_FLOAT)],
    E.GL_DEPTH32F_STENCIL8: [(E.GL_DEPTH_STENCIL, E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV)],
    E.GL_RGBA8_SNORM: [(E.GL_RGBA, E.GL_BYTE)],
    E.GL_SRGB8_ALPHA8: [(E.GL_RGBA, E.GL_FLOAT)],
}


def _cases(internal):
    pairs = _upload_pairs(internal)
    if LONG:
        return pairs
    base = I.base_format(internal)
    chosen = []
    nat = _NATURAL.get(base)
    if I.is_integer_internal(internal):
        nat = {E.GL_RGBA: (E.GL_RGBA_INTEGER, E.GL_INT), E.GL_RGB: (E.GL_RGB_INTEGER, E.GL_UNSIGNED_INT),
               E.GL_RG: (E.GL_RG_INTEGER, E.GL_SHORT), E.GL_RED: (E.GL_RED_INTEGER, E.GL_UNSIGNED_SHORT),
               E.GL_ALPHA: (E.GL_ALPHA_INTEGER, E.GL_BYTE),
               E.GL_LUMINANCE: (E.GL_LUMINANCE_INTEGER_EXT, E.GL_INT),
               E.GL_LUMINANCE_ALPHA: (E.GL_LUMINANCE_ALPHA_INTEGER_EXT, E.GL_UNSIGNED_INT),
               E.GL_INTENSITY: (E.GL_RED_INTEGER, E.GL_UNSIGNED_INT)}[base]
    if nat in pairs:
        chosen.append(nat)
    elif pairs:
        chosen.append(pairs[0])
    if base not in (E.GL_DEPTH_COMPONENT, E.GL_DEPTH_STENCIL, E.GL_STENCIL_INDEX) \
            and not I.is_integer_internal(internal):
        fl = (E.GL_RGBA, E.GL_FLOAT)
        if fl in pairs and fl not in chosen:
            chosen.append(fl)
    chosen += [p for p in _EXTRA.get(internal, []) if p in pairs and p not in chosen]
    # and two more from across the legal list, so every kind of source
    # (array, packed, float, depth...) meets every storage
    for k in (1, 2):
        p = pairs[k * len(pairs) // 3]
        if p not in chosen:
            chosen.append(p)
    return chosen


def _mask_undefined_stencil(fmt, upload_format, upload_type, rf, rt, a: bytes, b: bytes):
    """Blank the stencil bytes Mesa leaves undefined (depth-only upload into a
    depth/stencil texture; GL_UNSIGNED_INT_10F_11F_11F_REV or 5_9_9_9_REV data
    into a stencil texture, where ``extract_uint_indexes`` reaches ``unreachable()`` and this
    build returns memory garbage).  Returns (a, b, skip_compare)."""
    if fmt.base_format == E.GL_STENCIL_INDEX and upload_type in (E.GL_UNSIGNED_INT_10F_11F_11F_REV,
                                                                 E.GL_UNSIGNED_INT_5_9_9_9_REV):
        return a, b, True
    if not (fmt.base_format == E.GL_DEPTH_STENCIL and upload_format == E.GL_DEPTH_COMPONENT):
        return a, b, False
    if rf == E.GL_STENCIL_INDEX:
        return a, b, True
    if rf == E.GL_DEPTH_STENCIL:
        x = np.frombuffer(a, np.uint32).copy()
        y = np.frombuffer(b, np.uint32).copy()
        if rt == E.GL_UNSIGNED_INT_24_8:
            x &= 0xFFFFFF00
            y &= 0xFFFFFF00
        else:
            x[1::2] = 0
            y[1::2] = 0
        return x.tobytes(), y.tobytes(), False
    return a, b, False


def _run_internal(gl, internal):
    from OpenGL.raw.GL.VERSION.GL_1_0 import glGetTexImage, glTexImage2D

    counts = Counter()
    bad = []
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    readbacks = _readback_pairs()
    for uf, ut in _cases(internal):
        data = pattern(uf, ut, COUNT)
        tex = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
        src = ctypes.create_string_buffer(data, len(data))
        glTexImage2D(gl.GL_TEXTURE_2D, 0, internal, W, H, 0, uf, ut, src)
        assert gl.glGetError() == 0, ("upload refused", hex(internal), hex(uf), hex(ut))
        counts["uploads"] += 1
        fmt = I.lookup(internal, uf, ut)
        raw = C.decode(data, uf, ut, COUNT)
        stored = V.to_storage(fmt, raw, uf, ut, width=W)
        assert stored.shape == (COUNT, fmt.channels) and stored.dtype == fmt.dtype
        for rf, rt in readbacks:
            if rf == E.GL_COLOR_INDEX and (fmt.is_depth or fmt.is_stencil):
                continue  # crashes Mesa
            if rf == E.GL_STENCIL_INDEX and rt == E.GL_BITMAP:
                continue  # hangs Mesa
            counts["tried"] += 1
            lay = C.layout(rf, rt)
            size = COUNT * max(lay.bytes_per_pixel, 1)
            out = ctypes.create_string_buffer(size)
            glGetTexImage(gl.GL_TEXTURE_2D, 0, rf, rt, out)
            got_err = gl.glGetError()
            err = V.check_readback(fmt, rf, rt)
            key = (internal, uf, ut, rf, rt)
            if got_err or err:
                if (err[0] if err else 0) != got_err:
                    bad.append((*map(hex, key), "error", hex(got_err), err))
                else:
                    counts["error_match"] += 1
                continue
            counts["accepted"] += 1
            if rt == E.GL_BITMAP:
                ours = V.download_bytes(fmt, stored, rf, rt, W)  # bits: not raw values
            else:
                ours = C.encode(V.from_storage(fmt, stored, rf, rt, W), rf, rt)
            a, b, skip = _mask_undefined_stencil(fmt, uf, ut, rf, rt, ours, out.raw)
            if skip:
                counts["undefined"] += 1
                continue
            if a == b:
                counts["exact"] += 1
            elif key in EXPECTED_FAILURES:
                counts["expected_failure"] += 1
            else:
                x, y = np.frombuffer(a, np.uint8), np.frombuffer(b, np.uint8)
                where = np.nonzero(x != y)[0] if x.size == y.size else np.array([-1])
                bad.append((*map(hex, key), fmt.pipe, f"{where.size} bytes differ at {where[:4]}",
                            x[where[:4]].tolist() if x.size == y.size else x.size,
                            y[where[:4]].tolist() if x.size == y.size else y.size))
        gl.glDeleteTextures([tex])
    return counts, bad


@pytest.mark.parametrize("internal", list(I.INTERNAL_FORMATS), ids=lambda v: f"0x{v:04X}")
def test_getteximage_bytes_match_mesa(mesa_clean, internal):
    counts, bad = _run_internal(mesa_clean, internal)
    TOTALS.update(counts)
    TOTALS["internal_formats"] += 1
    assert counts["tried"] > 0
    assert not bad, f"{len(bad)} combinations differ from Mesa, e.g. {bad[:5]}"


def test_summary():
    """Totals over the cases above (shown with ``pytest -s``)."""
    if TOTALS["internal_formats"] < len(I.INTERNAL_FORMATS):
        return  # a partial run (-k ...): no totals to check
    print(f"\nglGetTexImage vs Mesa: {TOTALS['internal_formats']} internal formats, "
          f"{TOTALS['uploads']} uploads, "
          f"{TOTALS['tried']} readback combinations tried, {TOTALS['error_match']} errors matched, "
          f"{TOTALS['accepted']} accepted by Mesa, {TOTALS['exact']} byte-exact, "
          f"{TOTALS['undefined']} with undefined stencil skipped, "
          f"{TOTALS['expected_failure']} expected failures")
    assert TOTALS["exact"] + TOTALS["undefined"] + TOTALS["expected_failure"] == TOTALS["accepted"]
