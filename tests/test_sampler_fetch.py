"""texelFetch, integer textures, textureSize and texture offsets against llvmpipe, bit for bit.

pygl_soft.soft.sampler.fetch (``texel_fetch``, ``texture_size``, and
``sample_integer`` through ``sample_nd``'s dispatch of pure-integer formats)
and the ``offsets`` keyword of ``sample_nd`` are compared
with conformance/probe.py ``probe_glsl`` on the same client data: results
are compared bitwise (float32 / int32 / uint32). Each case prints its
sample count and exact share (``pytest -s``).

Run time: about 6 s with Mesa's shader cache warm, 47 s with it disabled
(``MESA_SHADER_CACHE_DISABLE=true``; llvmpipe compiles one variant per
sampler state and offset).
"""
from __future__ import annotations

import numpy as np
import pytest

from conformance import sampler_suite as suite
from conformance.probe import probe_glsl
from conformance.sampler_data import (COLOUR_FORMATS, DTYPE, GL_ALPHA, GL_BLUE, GL_BYTE, GL_GREEN, GL_INT, GL_ONE,
                                      GL_RED, GL_RGBA, GL_RGBA_INTEGER, GL_SHORT, GL_UNSIGNED_BYTE, GL_UNSIGNED_INT,
                                      GL_UNSIGNED_SHORT, GL_ZERO, mip_sizes, stored_texels)
from conformance.sampler_data import seed_of as _seed
from pygl_soft.formats import internal
from pygl_soft.soft.sampler import fragment_groups
from pygl_soft.soft.sampler.fetch import texel_fetch, texture_size

pytestmark = pytest.mark.mesa
F32 = np.float32

#: float-result formats: name -> (internalformat, client format, client type, components (0: packed))
FLOAT_FORMATS = {n: COLOUR_FORMATS[n] for n in [
    "RGBA8", "RGB8", "R8", "RG8", "LUMINANCE8", "ALPHA8", "LUMINANCE8_ALPHA8", "INTENSITY8", "RGBA4", "RGB565",
    "SRGB8_ALPHA8", "SRGB8", "RGBA16", "RGBA16F", "RGB16F", "RGBA32F", "RGBA8_SNORM", "RGBA16_SNORM"]}

#: every pure-integer internal format modelled
INT_FORMATS = sorted(f.enum for f in (internal.lookup(e) for e in internal.INTERNAL_FORMATS)
                     if f is not None and f.is_integer)


def int_client(ifmt):
    """(client format, client type, dtype, value range) uploading ``ifmt`` losslessly."""
    f = internal.lookup(ifmt)
    signed = f.kind == "int"
    w = max(f.bits)
    w = 8 if w <= 8 else 16 if w <= 16 else 32
    typ = {(True, 8): GL_BYTE, (False, 8): GL_UNSIGNED_BYTE, (True, 16): GL_SHORT,
           (False, 16): GL_UNSIGNED_SHORT, (True, 32): GL_INT, (False, 32): GL_UNSIGNED_INT}[(signed, w)]
    dt = np.dtype(DTYPE[typ])
    info = np.iinfo(dt)
    lo, hi = int(info.min), int(info.max)
    if f.pipe == "R10G10B10A2_UINT":
        hi = 1023  # the 2-bit alpha keeps its low bits (checked through the storage)
    return GL_RGBA_INTEGER, typ, dt, (lo, hi)


def level_dims(dims, n_levels, layers=None):
    """x-first sizes of the first ``n_levels`` levels (at most the chain); the layer count (last) kept."""
    return [sizes + ([layers] if layers is not None else []) for sizes in mip_sizes(dims)[:n_levels]]


def random_client(rng, spec, shape_xfirst, comps):
    """Client data of one level: ``spec`` = (format, type, dtype, (lo, hi)) or a float format entry."""
    _, typ, dt, rng_ = spec
    shape = tuple(reversed(shape_xfirst)) + ((comps,) if comps else ())
    if np.dtype(dt) == np.float32:
        return rng.uniform(-3, 3, shape).astype(F32)
    lo, hi = rng_
    return rng.integers(lo, hi + 1, shape, dtype=np.int64).astype(dt)


def float_spec(name):
    ifmt, fmt, typ, comps = FLOAT_FORMATS[name]
    dt = np.dtype(DTYPE[typ])
    r = (0, 0) if dt == np.float32 else (int(np.iinfo(dt).min), int(np.iinfo(dt).max))
    return ifmt, (fmt, typ, dt, r), comps


def int_spec(ifmt):
    return ifmt, int_client(ifmt), 4


def format_spec(name, ienum):
    """(internalformat, client spec, components, GLSL result type): float format ``name`` when ``ienum``
    is None, else the pure-integer format ``ienum`` (``ivec4`` / ``uvec4`` by its signedness)."""
    if ienum is None:
        return (*float_spec(name), "vec4")
    return (*int_spec(ienum), "ivec4" if internal.lookup(ienum).kind == "int" else "uvec4")


def make_levels(rng, ifmt, spec, comps, dims, n_levels, layers=None):
    """(client levels, stored levels, InternalFormat)."""
    fmt, typ = spec[0], spec[1]
    cl = [random_client(rng, spec, d, comps) for d in level_dims(dims, n_levels, layers)]
    f = internal.lookup(ifmt, fmt, typ)
    return cl, stored_texels(f, cl, fmt, typ, comps), f


def assert_exact(fails):
    """Assert that no case failed: ``fails`` holds each case's failure line (or None where it was exact)."""
    fails = [f for f in fails if f]
    assert not fails, "\n".join(fails)


def compare(case_id, ref, got):
    """Bitwise comparison; returns a failure line or None."""
    ref = np.ascontiguousarray(ref)
    got = np.ascontiguousarray(got)
    assert ref.shape == got.shape and got.dtype.itemsize == 4, (ref.shape, got.shape, got.dtype)
    exact = (ref.view(np.uint32) == got.view(np.uint32)).all(axis=1)
    print(f"{case_id}: {len(ref)} samples, {exact.mean() * 100:.2f}% exact")
    if exact.all():
        return None
    i = int(np.argmin(exact))
    return f"{case_id}: {exact.mean():.4f} exact of {len(ref)}; first bad #{i}: mesa {ref[i]} got {got[i]}"


# ------------------------------------------------------------------ texelFetch

#: target -> (GLSL coordinate expression, texel dims, layered)
FETCH_EXPR = {
    "1D": ("int(c.x)", 1, False),
    "2D": ("ivec2(c.xy)", 2, False),
    "3D": ("ivec3(c.xyz)", 3, False),
    "1D_ARRAY": ("ivec2(c.xy)", 1, True),
    "2D_ARRAY": ("ivec3(c.xyz)", 2, True),
    "RECT": ("ivec2(c.xy)", 2, False),
}
_PREFIX = {"vec4": "", "ivec4": "i", "uvec4": "u"}
_SAMPLER = {"1D": "sampler1D", "2D": "sampler2D", "3D": "sampler3D", "1D_ARRAY": "sampler1DArray",
            "2D_ARRAY": "sampler2DArray", "RECT": "sampler2DRect"}


def fetch_inputs(rng, dims_layer, n_lods, base=0, layered=False, n=384):
    """(N, 4) float32 integer texel coordinates (x, y, z / layer) and LODs (w) in [-1, n_lods].

    Three quarters of the coordinates lie inside the chosen level (its size
    from ``dims_layer`` minified by ``lod + base``; the layer count is not),
    the rest in [-2, size + 1].
    """
    c = np.zeros((n, 4), F32)
    lod = rng.integers(-1, n_lods + 1, n)
    lod[: n // 2] = np.clip(lod[: n // 2], 0, None)
    c[:, 3] = lod
    inner = rng.random(n) < 0.75
    nd = len(dims_layer)
    for k, s in enumerate(dims_layer):
        lv = np.clip(lod + base, 0, 30)
        size = np.full(n, s) if (layered and k == nd - 1) else np.maximum(s >> lv, 1)
        c[:, k] = np.where(inner, (rng.random(n) * size).astype(np.int64), rng.integers(-2, s + 2, n))
    return c


def run_fetch(case_id, target, ifmt, spec, comps, dims, n_levels, layers, state, rng, out="vec4",
              offsets=None):
    """texelFetch (+Offset) on both sides (the case: :func:`conformance.sampler_suite.fetch_case`)."""
    case = suite.fetch_case(case_id, "", target, ifmt, spec, comps, dims, n_levels, layers, state, out=out,
                            offsets=offsets, rng=rng)
    return compare(case_id, suite.probe_feature(case), case.soft["llvmpipe"]())


NEAREST = dict(min_filter="NEAREST", mag_filter="NEAREST")
LEVEL_STATES = [dict(NEAREST), dict(NEAREST, base_level=1), dict(NEAREST, max_level=1),
                dict(min_filter="NEAREST_MIPMAP_NEAREST", mag_filter="NEAREST", base_level=1, max_level=2),
                dict(min_filter="LINEAR_MIPMAP_LINEAR", mag_filter="LINEAR")]


@pytest.mark.parametrize("name", list(FLOAT_FORMATS))
def test_fetch_float_formats(mesa_clean, name):
    """2D 8x4 chain, every float-result family: coordinates, levels, BASE/MAX_LEVEL, out of range."""
    ifmt, spec, comps = float_spec(name)
    fails = []
    for i, state in enumerate(LEVEL_STATES):
        rng = np.random.default_rng(_seed("ff", name, i))
        fails.append(run_fetch(f"{name}-2D-{i}", "2D", ifmt, spec, comps, (8, 4), 4, None, state, rng))
    assert_exact(fails)


def test_fetch_integer_formats(mesa_clean):
    """All 49 integer formats, 2D 8x4 chain, through isampler2D / usampler2D."""
    fails = []
    for ifmt in INT_FORMATS:
        f = internal.lookup(ifmt)
        out = "ivec4" if f.kind == "int" else "uvec4"
        for i, state in enumerate(LEVEL_STATES[:4]):
            rng = np.random.default_rng(_seed("fi", ifmt, i))
            fails.append(run_fetch(f"{f.pipe}-2D-{i}", "2D", *int_spec(ifmt), (8, 4), 4, None, state, rng, out=out))
    assert_exact(fails)


TARGETS = [("1D", (16,), None), ("3D", (8, 4, 4), None), ("1D_ARRAY", (8,), 3), ("2D_ARRAY", (8, 4), 3),
           ("RECT", (7, 5), None), ("2D", (5, 3), None)]
TARGET_FORMATS = [("RGBA8", None), ("RGB565", None), ("RGBA32F", None), ("RGBA16I", 0x8D88),
                  ("R32UI", 0x8236), ("RGB8UI", 0x8D7D)]


@pytest.mark.parametrize("target,dims,layers", TARGETS, ids=[t[0] for t in TARGETS])
def test_fetch_targets(mesa_clean, target, dims, layers):
    """Every texelFetch target, with and without texelFetchOffset, BASE_LEVEL 0 and 1."""
    fails = []
    n_levels = 1 if target == "RECT" else 4
    for name, ienum in TARGET_FORMATS:
        ifmt, spec, comps, out = format_spec(name, ienum)
        d = FETCH_EXPR[target][1]
        for offsets in [None, (-8, 7, 3)[:d], (1, -1, -2)[:d]]:
            for base in ([0] if target == "RECT" or offsets is not None else [0, 1]):
                state = dict(NEAREST, base_level=base) if base else dict(NEAREST)
                rng = np.random.default_rng(_seed("ft", target, name, offsets, base))
                fails.append(run_fetch(f"{name}-{target}-off{offsets}-base{base}", target, ifmt, spec, comps, dims,
                                       n_levels, layers, state, rng, out=out, offsets=offsets))
    assert_exact(fails)


SWIZZLES = [(GL_ALPHA, GL_ONE, GL_RED, GL_ZERO), (GL_GREEN, GL_GREEN, GL_BLUE, GL_RED),
            (GL_ZERO, GL_ONE, GL_ALPHA, GL_ALPHA)]


def test_fetch_swizzle(mesa_clean):
    """TEXTURE_SWIZZLE after the fetch, out-of-range zeros included, float and integer formats."""
    fails = []
    for name, ienum in [("RGBA8", None), ("LUMINANCE8_ALPHA8", None), ("RGB565", None), ("RGBA8UI", 0x8D7C),
                        ("RG16I", 0x8239), ("LUMINANCE32UI", 0x8D74)]:
        ifmt, spec, comps, out = format_spec(name, ienum)
        for i, sw in enumerate(SWIZZLES):
            rng = np.random.default_rng(_seed("fs", name, i))
            state = dict(NEAREST, swizzle=[int(v) for v in sw])
            fails.append(run_fetch(f"{name}-swizzle{i}", "2D", ifmt, spec, comps, (8, 4), 3, None, state, rng, out=out))
    assert_exact(fails)


def test_fetch_incomplete(mesa_clean):
    """Incomplete textures fetch Mesa's 1x1 (0, 0, 0, 1) fallback (float bits through isampler)."""
    rng = np.random.default_rng(_seed("finc"))
    inp = np.zeros((64, 4), F32)
    inp[:, :3] = rng.integers(-1, 3, (64, 3))
    inp[:, 3] = rng.integers(-1, 3, 64)
    inp[:16] = 0
    inp[8:16, 3] = 1
    fails = []
    rgba8 = internal.lookup(0x8058, GL_RGBA, GL_UNSIGNED_BYTE)
    u8 = internal.lookup(0x8D7C, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE)
    chain = [rng.integers(0, 256, (8, 8, 4), dtype=np.uint8), rng.integers(0, 256, (4, 4, 4), dtype=np.uint8)]
    cases = [
        ("no-image", [], {}, "2D", 0x8058, GL_RGBA, GL_UNSIGNED_BYTE, "vec4", rgba8),
        ("no-image-swizzle", [], dict(swizzle=[GL_ALPHA, GL_ONE, GL_RED, GL_ZERO]), "2D", 0x8058, GL_RGBA,
         GL_UNSIGNED_BYTE, "vec4", rgba8),
        ("mip-chain-short", chain, dict(min_filter="NEAREST_MIPMAP_NEAREST", max_level=1000), "2D", 0x8058, GL_RGBA,
         GL_UNSIGNED_BYTE, "vec4", rgba8),
        ("int-linear-mag", chain[:1], dict(min_filter="NEAREST", mag_filter="LINEAR"), "2D", 0x8D7C,
         GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, "uvec4", u8),
        ("int-default-filters", chain[:1], {}, "2D", 0x8D7C, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, "uvec4", u8),
        ("int-no-image-3d", [], {}, "3D", 0x8D7C, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, "uvec4", u8),
        ("no-image-2d-array", [], {}, "2D_ARRAY", 0x8058, GL_RGBA, GL_UNSIGNED_BYTE, "vec4", rgba8),
    ]
    for cid, levels, state, target, ifmt, fmt, typ, out, f in cases:
        cexpr, d, layered = FETCH_EXPR[target]
        stype = _PREFIX[out] + _SAMPLER[target]
        ref = probe_glsl(levels, state, [inp], f"texelFetch(tex, {cexpr}, int(c.w))", target=target,
                         sampler_type=stype, internalformat=ifmt, format=fmt, type=typ, out=out)
        # the caller decides completeness: an incomplete texture is passed as no levels
        got = texel_fetch([], f, inp[:, :d + layered].astype(np.int64), inp[:, 3].astype(np.int64), target=target,
                          swizzle=state.get("swizzle"))
        fails.append(compare(f"incomplete-{cid}", ref, got))
    assert_exact(fails)


# ------------------------------------------------------------------ textureSize

SIZE_EXPR = {"1D": "ivec4(textureSize(tex, int(c.w)), 0, 0, 0)",
             "2D": "ivec4(textureSize(tex, int(c.w)), 0, 0)",
             "3D": "ivec4(textureSize(tex, int(c.w)), 0)",
             "1D_ARRAY": "ivec4(textureSize(tex, int(c.w)), 0, 0)",
             "2D_ARRAY": "ivec4(textureSize(tex, int(c.w)), 0)",
             "CUBE": "ivec4(textureSize(tex, int(c.w)), 0, 0)",
             "RECT": "ivec4(textureSize(tex), 0, 0)"}
SIZE_CASES = [("1D", (13,), None), ("2D", (5, 3), None), ("2D", (1, 1), None), ("2D", (64, 2), None),
              ("3D", (8, 3, 5), None), ("1D_ARRAY", (9,), 4), ("2D_ARRAY", (6, 10), 3), ("CUBE", (8, 8), None),
              ("RECT", (7, 5), None)]
SIZE_LODS = np.array([-100, -2, -1, 0, 1, 2, 3, 4, 5, 6, 7, 8, 15, 16, 31, 32, 33, 100], np.int64)


def _size_levels(rng, target, dims, layers):
    if target == "CUBE":
        S = dims[0]
        return [rng.integers(0, 256, (6, s, s, 4), dtype=np.uint8) for s in [S >> k for k in range(4) if S >> k]]
    n = 1 if target == "RECT" else 20
    return [rng.integers(0, 256, tuple(reversed(d)) + (4,), dtype=np.uint8)
            for d in level_dims(dims, n, layers)]


@pytest.mark.parametrize("target,dims,layers", SIZE_CASES,
                         ids=[f"{t}-{'x'.join(map(str, d))}" for t, d, _ in SIZE_CASES])
def test_texture_size(mesa_clean, target, dims, layers):
    """textureSize per level for BASE_LEVEL 0 / 1 / 2 and MAX_LEVEL, LODs from -100 to 100.

    The LOD is uniform per 8-lane vector here (each vector's samples share
    one); :func:`test_texture_size_per_vector` covers mixed LODs.
    """
    rng = np.random.default_rng(_seed("size", target, dims))
    levels = _size_levels(rng, target, dims, layers)
    # sample i is pixel (i % 256, i // 256): vectors are 4x2 pixels, so with
    # 2 rows of 256 a vector holds samples x..x+3 of both rows
    lods = np.zeros(512, np.int64)
    per = np.repeat(SIZE_LODS, 4)
    lods[: per.size] = per
    lods[256: 256 + per.size] = per
    inp = np.zeros((512, 4), F32)
    inp[:, 3] = lods
    fails = []
    states = [dict(NEAREST)] if target == "RECT" else \
        [dict(NEAREST), dict(NEAREST, base_level=1), dict(NEAREST, base_level=2),
         dict(min_filter="NEAREST_MIPMAP_NEAREST", mag_filter="NEAREST", base_level=1, max_level=2),
         dict(NEAREST, max_level=0)]
    for i, state in enumerate(states):
        if state.get("base_level", 0) >= len(levels):
            continue
        ref = probe_glsl(levels, state, [inp], SIZE_EXPR[target], target=target, out="ivec4")
        got = texture_size(levels, lods, target=target, base_level=state.get("base_level", 0),
                           max_level=state.get("max_level", len(levels) - 1))
        full = np.zeros((512, 4), np.int32)
        full[:, :got.shape[1]] = got
        fails.append(compare(f"size-{target}-{dims}-{i}", ref, full))
    assert_exact(fails)


def test_texture_size_per_vector(mesa_clean):
    """A LOD that differs within an 8-lane vector: the vector's first lane decides (lp_build_size_query_soa)."""
    rng = np.random.default_rng(_seed("size-vec"))
    levels = _size_levels(rng, "2D", (32, 16), None)
    lods = rng.integers(-1, 8, 1024)
    inp = np.zeros((1024, 4), F32)
    inp[:, 3] = lods
    ref = probe_glsl(levels, dict(NEAREST), [inp], SIZE_EXPR["2D"], target="2D", out="ivec4")
    got = texture_size(levels, lods, target="2D", groups=fragment_groups(np.arange(1024)))
    full = np.zeros((1024, 4), np.int32)
    full[:, :2] = got
    own = texture_size(levels, lods, target="2D")
    assert (own != got).any(), "the case must tell per-sample from per-vector LODs apart"
    r = compare("size-per-vector", ref, full)
    assert r is None, r


def test_texture_size_incomplete(mesa_clean):
    """No image: the fallback 1x1 texture's sizes at LOD 0, zeros elsewhere."""
    inp = np.zeros((512, 4), F32)
    inp[:, 3] = np.repeat(np.array([-1, 0, 1, 2], np.int64), 128)
    fails = []
    for target in ["2D", "3D", "2D_ARRAY", "1D"]:
        ref = probe_glsl([], {}, [inp], SIZE_EXPR[target], target=target, out="ivec4")
        got = texture_size([], inp[:, 3].astype(np.int64), target=target, groups=fragment_groups(np.arange(512)))
        full = np.zeros((512, 4), np.int32)
        full[:, :got.shape[1]] = got
        fails.append(compare(f"size-incomplete-{target}", ref, full))
    assert_exact(fails)


# ------------------------------------------------------------------ texture offsets

LOD_EXPR = {"1D": "c.x", "2D": "c.xy", "3D": "c.xyz", "1D_ARRAY": "c.xy", "2D_ARRAY": "c.xyz", "RECT": "c.xy"}
OFFSET_SETS = [(-8, 7, 3), (1, -1, -2), (0, 5, -5)]
OFF_FILTERS = [("NEAREST", "NEAREST"), ("LINEAR", "LINEAR"), ("LINEAR_MIPMAP_LINEAR", "LINEAR"),
               ("NEAREST_MIPMAP_NEAREST", "NEAREST"), ("LINEAR_MIPMAP_NEAREST", "NEAREST")]
WRAPS = ["REPEAT", "CLAMP_TO_EDGE", "MIRRORED_REPEAT", "CLAMP_TO_BORDER", "CLAMP"]
BORDER = (0.25, 1.5, -1.0, 0.7)
LODS = np.array([-1, 0, 0.25, 0.5, 0.75, 1, 1.5, 2, 9], F32)


def offset_coords(rng, sizes, n=384):
    """Random coordinates in [-1.5, 2.5] plus texel boundaries and centres (+-1 ulp) per axis."""
    rand = rng.uniform(-1.5, 2.5, (n // 2, len(sizes))).astype(F32)
    cols = []
    for S in sizes:
        k = np.arange(-S, 2 * S + 1)
        b = (k / S).astype(F32)
        b = np.concatenate([b, np.nextafter(b, F32(np.inf)), np.nextafter(b, F32(-np.inf)),
                            ((k + 0.5) / S).astype(F32)])
        cols.append(rng.choice(b, n - n // 2))
    return np.concatenate([rand, np.stack(cols, 1)]).astype(F32)


def run_offset(case_id, target, name, dims, layers, state, offsets, rng, implicit=False):
    """textureLodOffset / textureOffset on both sides (the case: :func:`conformance.sampler_suite.offset_case`,
    coordinates from this module's ``offset_coords``)."""
    case = suite.offset_case(case_id, "", target, name, dims, layers, state, offsets, implicit, rng=rng)
    return compare(case_id, suite.probe_feature(case), case.soft["llvmpipe"]())


OFFSET_TARGETS = [("2D", (8, 4), None), ("2D", (5, 3), None), ("1D", (16,), None), ("3D", (4, 4, 2), None),
                  ("2D_ARRAY", (8, 4), 3), ("1D_ARRAY", (6,), 3)]


@pytest.mark.parametrize("target,dims,layers", OFFSET_TARGETS,
                         ids=[f"{t}-{'x'.join(map(str, d))}" for t, d, _ in OFFSET_TARGETS])
@pytest.mark.parametrize("name", ["RGBA8", "RGBA32F"])
def test_lod_offset(mesa_clean, target, dims, layers, name):
    """textureLodOffset: every filter pair x wrap, offsets -8..7; RGBA8 covers the AoS 8-bit path.

    Each (filter, wrap) takes one of OFFSET_SETS (rotating); every wrap meets every set.
    """
    fails = []
    for fi, (mn, mg) in enumerate(OFF_FILTERS):
        for wi, wrap in enumerate(WRAPS):
            # one offset set per (filter, wrap), rotating, so each pair of them meets each set once
            # over the filters (keeps the shader variants, i.e. the cold run time, down)
            for j in [(fi + wi) % len(OFFSET_SETS)]:
                offsets = OFFSET_SETS[j]
                rng = np.random.default_rng(_seed("off", target, dims, name, mn, wrap, j))
                state = dict(min_filter=mn, mag_filter=mg, wrap_s=wrap, wrap_t=wrap, wrap_r=wrap, border_color=BORDER)
                fails.append(run_offset(f"{name}-{target}{dims}-{mn}-{wrap}-off{j}", target, name, dims, layers, state,
                                        offsets, rng))
    assert_exact(fails)


@pytest.mark.parametrize("name", ["RGB565", "SRGB8_ALPHA8", "RGBA16F", "LUMINANCE8_ALPHA8"])
def test_lod_offset_formats(mesa_clean, name):
    """Other families, 2D 8x4 and 6x3 chains, each wrap, LINEAR_MIPMAP_LINEAR and NEAREST."""
    fails = []
    for dims in [(8, 4), (6, 3)]:
        for mn, mg in [OFF_FILTERS[0], OFF_FILTERS[2]]:
            for wrap in WRAPS:
                rng = np.random.default_rng(_seed("offf", name, dims, mn, wrap))
                state = dict(min_filter=mn, mag_filter=mg, wrap_s=wrap, wrap_t=wrap, border_color=BORDER)
                fails.append(run_offset(f"{name}-{dims}-{mn}-{wrap}", "2D", name, dims, None, state, OFFSET_SETS[0],
                                        rng))
    assert_exact(fails)


@pytest.mark.parametrize("name", ["RGBA8", "RGBA32F"])
def test_rect_offset(mesa_clean, name):
    """textureOffset on GL_TEXTURE_RECTANGLE (unnormalised), each legal wrap, NEAREST and LINEAR."""
    fails = []
    for flt in ["NEAREST", "LINEAR"]:
        for wrap in ["CLAMP_TO_EDGE", "CLAMP", "CLAMP_TO_BORDER"]:
            for j, offsets in enumerate(OFFSET_SETS):
                rng = np.random.default_rng(_seed("offr", name, flt, wrap, j))
                state = dict(min_filter=flt, mag_filter=flt, wrap_s=wrap, wrap_t=wrap, border_color=BORDER)
                fails.append(run_offset(f"{name}-RECT-{flt}-{wrap}-off{j}", "RECT", name, (7, 5), None, state,
                                        offsets, rng))
    assert_exact(fails)


# ------------------------------------------------------------------ texture() on integer textures

_SAMPLER["CUBE"] = "samplerCube"
LOD_EXPR["CUBE"] = "c.xyz"
INT_TARGETS = [("2D", (8, 4), None), ("2D", (5, 3), None), ("1D", (16,), None), ("3D", (4, 4, 2), None),
               ("2D_ARRAY", (8, 4), 3), ("1D_ARRAY", (6,), 3), ("RECT", (7, 5), None), ("CUBE", (8, 8), None)]
INT_BORDERS = [dict(border_color_i=(300, -5, 70000, -100000)), dict(border_color_i=(-1, 2, 3, 4)),
               dict(border_color=(0.5, 1.0, -2.0, 3.0))]


def run_integer(case_id, target, ienum, dims, layers, state, rng, offsets=None, lod_expr=True):
    """texture / textureLod (+Offset) on an integer texture, both sides (the case:
    :func:`conformance.sampler_suite.integer_case`). texture(): one level, as the implicit LOD
    is not this test's business (integer textures sample as NEAREST_MIPMAP_NEAREST whatever
    the GL min filter)."""
    case = suite.integer_case(case_id, "", target, ienum, dims, layers, state, offsets, lod_expr, rng=rng)
    return compare(case_id, suite.probe_feature(case), case.soft["llvmpipe"]())


@pytest.mark.parametrize("target,dims,layers", INT_TARGETS,
                         ids=[f"{t}-{'x'.join(map(str, d))}" for t, d, _ in INT_TARGETS])
def test_integer_sampling(mesa_clean, target, dims, layers):
    """textureLod / texture (RECT) on integer textures: NEAREST and NEAREST_MIPMAP_NEAREST, every wrap,
    the integer border, with and without offsets."""
    fails = []
    wraps = ["CLAMP_TO_EDGE", "CLAMP", "CLAMP_TO_BORDER"] if target == "RECT" else WRAPS
    formats = [0x8D7C, 0x8D88, 0x8236, 0x8D7D]  # RGBA8UI, RGBA16I, R32UI, RGB8UI
    for mn in (["NEAREST"] if target == "RECT" else ["NEAREST", "NEAREST_MIPMAP_NEAREST"]):
        for wi, wrap in enumerate(wraps):
            for ienum in (formats[wi % 4], formats[(wi + 2) % 4]):  # each wrap: two of the formats
                border = INT_BORDERS[(wi + ienum) % len(INT_BORDERS)]
                state = dict(min_filter=mn, mag_filter="NEAREST", wrap_s=wrap, wrap_t=wrap, wrap_r=wrap, **border)
                for offsets in ([None, (-8, 7, 3)] if target != "CUBE" else [None]):
                    rng = np.random.default_rng(_seed("int", target, dims, ienum, mn, wrap, offsets))
                    fails.append(run_integer(f"{ienum:x}-{target}{dims}-{mn}-{wrap}-off{offsets}", target, ienum, dims,
                                             layers, state, rng, offsets))
    assert_exact(fails)


def test_integer_incomplete_filters(mesa_clean):
    """A LINEAR (or mipmap-LINEAR) filter makes an integer texture incomplete: (0, 0, 0, 0x3F800000)."""
    fails = []
    for mn, mg in [("NEAREST", "LINEAR"), ("LINEAR", "NEAREST"), ("NEAREST_MIPMAP_LINEAR", "NEAREST"),
                   ("LINEAR_MIPMAP_LINEAR", "LINEAR")]:
        for ienum in [0x8D7C, 0x8D88]:
            for lod_expr in [True, False]:
                rng = np.random.default_rng(_seed("intinc", mn, mg, ienum, lod_expr))
                state = dict(min_filter=mn, mag_filter=mg)
                fails.append(run_integer(f"{ienum:x}-{mn}-{mg}-{'lod' if lod_expr else 'texture'}", "2D", ienum, (8, 4),
                                         None, state, rng, lod_expr=lod_expr))
    assert_exact(fails)


def test_integer_texture_implicit(mesa_clean):
    """texture() on an integer texture with NEAREST filters (no LOD needed), with textureOffset too."""
    fails = []
    for ienum in [0x8D7C, 0x8D8E, 0x823C]:  # RGBA8UI, RGBA8I, RG32UI
        for wrap in WRAPS:
            for offsets in [None, (1, -1)]:
                rng = np.random.default_rng(_seed("intimp", ienum, wrap, offsets))
                state = dict(NEAREST, wrap_s=wrap, wrap_t=wrap, border_color_i=(1, 2, 3, 4))
                fails.append(run_integer(f"{ienum:x}-texture-{wrap}-off{offsets}", "2D", ienum, (8, 4), None, state,
                                         rng, offsets, lod_expr=False))
    assert_exact(fails)


@pytest.mark.parametrize("name", ["RGBA8", "RGBA32F"])
def test_texture_offset_implicit(mesa_clean, name):
    """textureOffset (implicit LOD) with min == mag filter and no mipmaps, so no LOD is involved."""
    fails = []
    for target, dims, layers in [("2D", (8, 4), None), ("2D", (5, 3), None), ("3D", (4, 4, 2), None),
                                 ("2D_ARRAY", (8, 4), 3)]:
        for flt in ["NEAREST", "LINEAR"]:
            for wrap in WRAPS:
                rng = np.random.default_rng(_seed("offi", name, target, dims, flt, wrap))
                state = dict(min_filter=flt, mag_filter=flt, wrap_s=wrap, wrap_t=wrap, wrap_r=wrap,
                             border_color=BORDER)
                fails.append(run_offset(f"{name}-{target}{dims}-textureOffset-{flt}-{wrap}", target, name, dims, layers,
                                         state, OFFSET_SETS[0], rng, implicit=True))
    assert_exact(fails)


def huge_coords(rng, sizes, n=384):
    """|coordinates| in [1e4, 3e7] (float32 keeps little or no fraction), a third on texel boundaries."""
    mag = 10 ** rng.uniform(4, 7.5, (n, len(sizes)))
    c = (mag * rng.choice([-1, 1], (n, len(sizes)))).astype(F32)
    c[::3] = (np.rint(c[::3] * sizes[0]) / sizes[0]).astype(F32)
    c[1::3] = ((np.rint(c[1::3] * sizes[0]) + 0.5) / sizes[0]).astype(F32)
    return c


@pytest.mark.parametrize("name", ["RGBA8", "RGBA32F"])
def test_offset_huge_coords(mesa_clean, name, monkeypatch):
    """Offsets on coordinates up to +-3e7 (POT and NPOT, every wrap, LINEAR and NEAREST)."""
    monkeypatch.setitem(globals(), "offset_coords", huge_coords)
    fails = []
    for dims in [(8, 4), (5, 3)]:
        for wi, wrap in enumerate(WRAPS):
            mn = ["LINEAR", "NEAREST"][wi % 2]
            rng = np.random.default_rng(_seed("offh", name, dims, wrap))
            state = dict(min_filter=mn, mag_filter=mn, wrap_s=wrap, wrap_t=wrap, border_color=BORDER)
            fails.append(run_offset(f"{name}-{dims}-huge-{mn}-{wrap}", "2D", name, dims, None, state,
                                    OFFSET_SETS[wi % len(OFFSET_SETS)], rng))
    assert_exact(fails)


def test_fetch_bad_base_level(mesa_clean):
    """Non-mipmap filter: BASE_LEVEL > MAX_LEVEL (every fetch out of bounds, sizes 0) and BASE_LEVEL
    past the chain (no sampler view: (0, 0, 0, 0), sizes 0); mipmapped: the fallback texture."""
    rng = np.random.default_rng(_seed("badbase"))
    inp = np.zeros((512, 4), F32)
    inp[:, 3] = np.repeat(np.array([-1, 0, 1, 2], np.int64), 128)
    inp[::2, :2] = rng.integers(0, 3, (256, 2))
    groups = fragment_groups(np.arange(512))
    fails = []
    for name, ienum in [("RGB8", None), ("RGBA8", None), ("RGB8UI", 0x8D7D)]:
        if ienum is None:
            ifmt, spec, comps = float_spec(name)
            out = "vec4"
        else:
            ifmt, spec, comps = int_spec(ienum)
            out = "uvec4"
        cl, st, f = make_levels(rng, ifmt, spec, comps, (16, 16), 5, None)
        sw = dict(swizzle=[GL_ALPHA, GL_ONE, GL_RED, GL_ZERO])
        for i, state in enumerate([dict(NEAREST, base_level=2, max_level=1),
                                   dict(NEAREST, base_level=2, max_level=1, **sw),
                                   dict(NEAREST, base_level=6, **sw), dict(NEAREST, base_level=5)]):
            stype = _PREFIX[out] + "sampler2D"
            ref = probe_glsl(cl, state, [inp], "texelFetch(tex, ivec2(c.xy), int(c.w))", sampler_type=stype,
                             internalformat=ifmt, format=spec[0], type=spec[1], out=out)
            got = texel_fetch(st, f, inp[:, :2].astype(np.int64), inp[:, 3].astype(np.int64),
                              base_level=state["base_level"], max_level=state.get("max_level", 1000),
                              swizzle=state.get("swizzle"))
            fails.append(compare(f"badbase-{name}-{i}", ref, got))
            ref = probe_glsl(cl, state, [inp], SIZE_EXPR["2D"], sampler_type=stype, internalformat=ifmt,
                             format=spec[0], type=spec[1], out="ivec4")
            got = np.zeros((512, 4), np.int32)
            got[:, :2] = texture_size(st, inp[:, 3].astype(np.int64), base_level=state["base_level"],
                                      max_level=state.get("max_level", 1000), groups=groups)
            fails.append(compare(f"badbase-size-{name}-{i}", ref, got))
        # mipmapped: incomplete, the caller passes no levels -> the fallback
        state = dict(min_filter="NEAREST_MIPMAP_NEAREST", mag_filter="NEAREST", base_level=2, max_level=1)
        ref = probe_glsl(cl, state, [inp], "texelFetch(tex, ivec2(c.xy), int(c.w))",
                         sampler_type=_PREFIX[out] + "sampler2D", internalformat=ifmt, format=spec[0], type=spec[1],
                         out=out)
        got = texel_fetch([], f, inp[:, :2].astype(np.int64), inp[:, 3].astype(np.int64))
        fails.append(compare(f"badbase-mip-{name}", ref, got))
    assert_exact(fails)


def test_fetch_offset_incomplete(mesa_clean):
    """texelFetchOffset on the fallback texture: the offset texel (0, 0) alone gives (0, 0, 0, 1)."""
    f = internal.lookup(0x8058, GL_RGBA, GL_UNSIGNED_BYTE)
    inp = np.zeros((64, 4), F32)
    inp[:, :2] = np.array([[x, y] for x in range(-2, 6) for y in range(-2, 6)])
    ref = probe_glsl([], {}, [inp], "texelFetchOffset(tex, ivec2(c.xy), 0, ivec2(1, -1))")
    got = texel_fetch([], f, inp[:, :2].astype(np.int64), 0, offsets=(1, -1))
    r = compare("incomplete-fetch-offset", ref, got)
    assert r is None, r
    assert got[:, 3].sum() == 1
