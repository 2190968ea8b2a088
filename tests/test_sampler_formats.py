"""pygl_soft.soft.sampler.sample_nd against llvmpipe: formats, targets, swizzles, bit for bit.

Each case uploads the same client data to Mesa (conformance/probe.py
``probe_tex``) and to pygl_soft's storage (``convert.to_storage``), samples
with ``textureLod`` at random + texel-boundary coordinates and LODs around
the switch points, and compares the float32 results bitwise. Every case
prints ``samples compared`` and the exact share (``pytest -s``).

A case not yet exact goes into EXPECTED_FAILURES with its figures (exact
share, largest absolute difference) and the reason: the test then asserts
that it still fails and has not got worse.
"""
from __future__ import annotations

import zlib

import numpy as np
import pytest

from conformance.probe import probe_tex
from pygl_soft.formats import client, convert, internal
from pygl_soft.soft.sampler import fragment_groups
from pygl_soft.soft.sampler.sample_nd import sample_nd

pytestmark = pytest.mark.mesa
F32 = np.float32

GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT = 0x1401, 0x1400, 0x1403, 0x1406
GL_RGB, GL_RGBA = 0x1907, 0x1908
US_565, US_4444, US_5551 = 0x8363, 0x8033, 0x8034
GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_ZERO, GL_ONE = 0x1903, 0x1904, 0x1905, 0x1906, 0, 1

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
}
_DTYPE = {GL_UNSIGNED_BYTE: np.uint8, GL_BYTE: np.int8, GL_UNSIGNED_SHORT: np.uint16, GL_FLOAT: np.float32,
          US_565: np.uint16, US_4444: np.uint16, US_5551: np.uint16}

BORDER = (0.25, 1.5, -1.0, 0.7)
LODS = np.array([-1, 0, 0.25, 0.5, 0.75, 1, 1.5, 2, 2.5, 3, 9], np.float32)
FILTERS = [("NEAREST", "NEAREST"), ("LINEAR", "LINEAR"), ("LINEAR_MIPMAP_LINEAR", "LINEAR"),
           ("NEAREST_MIPMAP_NEAREST", "NEAREST"), ("LINEAR_MIPMAP_NEAREST", "NEAREST"),
           ("NEAREST_MIPMAP_LINEAR", "LINEAR")]
WRAPS = ["REPEAT", "CLAMP_TO_EDGE", "MIRRORED_REPEAT", "CLAMP_TO_BORDER", "CLAMP"]

#: case id -> (exact share, largest absolute difference, reason)
EXPECTED_FAILURES: dict[str, tuple[float, float, str]] = {}


def _seed(*parts) -> int:
    return zlib.crc32(repr(parts).encode())


def _special_floats(rng, shape):
    """float32 texels with NaN, +-Inf, denormals, +-0 and huge values mixed in."""
    v = rng.uniform(-4, 4, shape).astype(F32)
    pick = rng.random(shape)
    specials = np.array([np.nan, np.inf, -np.inf, 1e-40, -1e-40, 0.0, -0.0, 3e38, -3e38, 65504, 1e-7],
                        F32)
    m = pick < 0.15
    v[m] = rng.choice(specials, int(m.sum()))
    return v


def client_levels(rng, name, dims, special=False):
    """Random client data per level for ``dims`` (x first sizes; the layer count not halved)."""
    ifmt, fmt, typ, comps = FORMATS[name]
    dt = _DTYPE[typ]
    out = []
    sizes = list(dims)
    while True:
        shape = tuple(reversed(sizes)) + ((comps,) if comps else ())
        if dt == np.float32:
            out.append(_special_floats(rng, shape) if special else rng.uniform(-3, 3, shape).astype(F32))
        else:
            info = np.iinfo(dt)
            out.append(rng.integers(info.min, info.max + 1, shape, dtype=dt))
        if all(s == 1 for s in sizes):
            return out
        sizes = [max(1, s // 2) for s in sizes]


def stored_levels(name, levels):
    """pygl_soft's stored texels for the same client data (``convert.to_storage``)."""
    ifmt, fmt, typ, comps = FORMATS[name]
    f = internal.lookup(ifmt, fmt, typ)
    out = []
    for lv in levels:
        shape = lv.shape[:-1] if comps else lv.shape
        count = int(np.prod(shape))
        raw = client.decode(np.ascontiguousarray(lv).tobytes(), fmt, typ, count)
        out.append(convert.to_storage(f, raw, fmt, typ).reshape(shape + (f.channels,)))
    return f, out


def _boundaries(size):
    k = np.arange(-size, 2 * size + 1)
    b = (k / size).astype(F32)
    return np.concatenate([b, np.nextafter(b, F32(np.inf)), np.nextafter(b, F32(-np.inf)),
                           ((k + 0.5) / size).astype(F32)])


def make_coords(rng, sizes, n_random=256, n_edge=256):
    """(N, len(sizes)) float32: random in [-1.5, 2.5] plus per-axis texel boundaries."""
    rand = rng.uniform(-1.5, 2.5, (n_random, len(sizes))).astype(F32)
    edge = np.stack([rng.choice(_boundaries(s), n_edge) for s in sizes], 1).astype(F32)
    return np.concatenate([rand, edge])


def figures(ref, got):
    """(samples, share of bitwise-exact samples, largest absolute difference)."""
    exact = (ref.view(np.uint32) == got.view(np.uint32)).all(axis=1)
    with np.errstate(invalid="ignore"):
        d = np.abs(ref.astype(np.float64) - got)
        diff = float(np.nanmax(np.where(exact[:, None], 0, d))) if ref.size else 0.0
    return len(ref), float(exact.mean()), diff


def check(case_id, n, share, diff):
    print(f"{case_id}: {n} samples, {share * 100:.2f}% exact")
    if case_id in EXPECTED_FAILURES:
        e_share, e_diff, reason = EXPECTED_FAILURES[case_id]
        assert share < 1.0, f"{case_id} is exact now: remove it from EXPECTED_FAILURES"
        assert share >= e_share - 1e-4 and diff <= e_diff + 1e-6, \
            f"{case_id} got worse: {share:.4f} exact, max {diff:.3g} (recorded {e_share}, {e_diff}; {reason})"
        return None
    return None if share == 1.0 else f"{case_id}: {share:.4f} exact of {n}, max diff {diff:.3g}"


def run_case(name, target, dims, state, rng, layers=None, special=False, lods=LODS):
    """Upload, sample on both sides, return figures."""
    ifmt, fmt, typ, _ = FORMATS[name]
    cl = client_levels(rng, name, dims, special)
    if layers is not None:  # arrays: every level keeps the layer count
        cl = [np.stack([client_levels(rng, name, lv.shape[-2::-1] if FORMATS[name][3] else lv.shape[::-1],
                                      special)[0] for _ in range(layers)]) for lv in cl]
    f, st = stored_levels(name, cl)
    coords = make_coords(rng, dims)
    if layers is not None:
        lay = rng.choice(np.array([-1, -0.5, 0, 0.4999, 0.5, 1.5, 2.5, 3, 10], F32), len(coords))
        coords = np.concatenate([coords, lay[:, None]], 1)
    lod = rng.choice(lods, len(coords)).astype(F32)
    ref = probe_tex(cl, state, coords, lod, target=target, internalformat=ifmt, format=fmt, type=typ)
    got = sample_nd(st, f, state, coords, lod, target=target, groups=fragment_groups(np.arange(len(coords))))
    return figures(ref, got)


@pytest.mark.parametrize("name", list(FORMATS))
def test_formats_2d(mesa_clean, name):
    """Every modelled format, 2D 8x4 chain: each filter pair under each wrap (both axes)."""
    failures = []
    for (mn, mg) in FILTERS:
        for wrap in WRAPS:
            rng = np.random.default_rng(_seed(name, mn, mg, wrap))
            state = dict(min_filter=mn, mag_filter=mg, wrap_s=wrap, wrap_t=wrap, border_color=BORDER)
            case_id = f"{name}-2D-{mn}-{mg}-{wrap}"
            r = check(case_id, *run_case(name, "2D", (8, 4), state, rng))
            if r:
                failures.append(r)
    assert not failures, "\n".join(failures)


@pytest.mark.parametrize("name", ["RGBA32F", "RGBA16F"])
def test_float_specials(mesa_clean, name):
    """NaN, +-Inf, denormal, +-0 and huge texels under every filter pair and wrap."""
    failures = []
    for (mn, mg) in FILTERS:
        for wrap in WRAPS:
            rng = np.random.default_rng(_seed("special", name, mn, mg, wrap))
            state = dict(min_filter=mn, mag_filter=mg, wrap_s=wrap, wrap_t=wrap, border_color=BORDER)
            case_id = f"{name}-special-{mn}-{mg}-{wrap}"
            r = check(case_id, *run_case(name, "2D", (8, 4), state, rng, special=True))
            if r:
                failures.append(r)
    assert not failures, "\n".join(failures)


TARGET_CASES = [("1D", (16,), None), ("3D", (8, 4, 4), None), ("2D_ARRAY", (8, 4), 3)]
TARGET_FORMATS = ["RGBA8", "RGB565", "SRGB8_ALPHA8", "RGBA32F"]


@pytest.mark.parametrize("target,dims,layers", TARGET_CASES, ids=[t for t, _, _ in TARGET_CASES])
def test_targets(mesa_clean, target, dims, layers):
    """1D, 3D (trilinear within a level) and 2D arrays (layer = rne(r), clamped)."""
    failures = []
    for name in TARGET_FORMATS:
        for (mn, mg) in FILTERS:
            for wrap in WRAPS:
                rng = np.random.default_rng(_seed(target, name, mn, mg, wrap))
                state = dict(min_filter=mn, mag_filter=mg, wrap_s=wrap, wrap_t=wrap, wrap_r=wrap,
                             border_color=BORDER)
                case_id = f"{name}-{target}-{mn}-{mg}-{wrap}"
                r = check(case_id, *run_case(name, target, dims, state, rng, layers=layers))
                if r:
                    failures.append(r)
    assert not failures, "\n".join(failures)


SWIZZLES = [(GL_ALPHA, GL_ONE, GL_RED, GL_ZERO), (GL_GREEN, GL_GREEN, GL_BLUE, GL_RED),
            (GL_ZERO, GL_ONE, GL_ALPHA, GL_ALPHA)]


@pytest.mark.parametrize("name", ["RGBA8", "LUMINANCE8_ALPHA8", "ALPHA8", "RGB565", "RGBA32F", "RGBA8_SNORM"])
def test_swizzle(mesa_clean, name):
    """TEXTURE_SWIZZLE_RGBA applied after filtering (the border colour included), both paths."""
    failures = []
    for i, sw in enumerate(SWIZZLES):
        for wrap in ["REPEAT", "CLAMP_TO_BORDER"]:
            for (mn, mg) in FILTERS[:3]:
                rng = np.random.default_rng(_seed("swz", name, i, wrap, mn))
                state = dict(min_filter=mn, mag_filter=mg, wrap_s=wrap, wrap_t=wrap, border_color=BORDER,
                             swizzle=[int(v) for v in sw])
                r = check(f"{name}-swizzle{i}-{wrap}-{mn}", *run_case(name, "2D", (8, 4), state, rng))
                if r:
                    failures.append(r)
    assert not failures, "\n".join(failures)


def test_incomplete(mesa_clean):
    """No image, and a mipmapped filter on a one-level chain: (0, 0, 0, 1), swizzle ignored."""
    rng = np.random.default_rng(_seed("incomplete"))
    coords = make_coords(rng, (4, 4))
    lod = rng.choice(LODS, len(coords)).astype(F32)
    f = internal.lookup(0x8058, GL_RGBA, GL_UNSIGNED_BYTE)
    one = [rng.integers(0, 256, (4, 4, 4), dtype=np.uint8)]
    for levels, state in [([], {}), (one, dict(min_filter="LINEAR_MIPMAP_LINEAR", max_level=1000)),
                          ([], dict(swizzle=[GL_ALPHA, GL_ONE, GL_RED, GL_ZERO]))]:
        ref = probe_tex(levels, state, coords, lod)
        # pygl_soft: completeness is the caller's business; incomplete -> no levels
        got = sample_nd([], f, {k: v for k, v in state.items() if k != "max_level"}, coords, lod)
        r = check(f"incomplete-{len(levels)}-{sorted(state)}", *figures(ref, got))
        assert r is None, r


def _rect_coords(rng, sizes, n=512):
    """Unnormalised coordinates: random in [-S, 2S] and integer / half-integer boundaries +-1 ulp."""
    cols = []
    for S in sizes:
        k = np.arange(-S, 2 * S + 1).astype(F32)
        b = np.concatenate([k, np.nextafter(k, F32(np.inf)), np.nextafter(k, F32(-np.inf)), k + F32(0.5)])
        col = np.concatenate([rng.uniform(-S, 2 * S, n // 2).astype(F32), rng.choice(b, n - n // 2)])
        cols.append(col)
    return np.stack(cols, 1).astype(F32)


@pytest.mark.parametrize("name", ["RGBA8", "RGB565", "SRGB8_ALPHA8", "RGBA32F", "LUMINANCE8_ALPHA8"])
def test_rectangle(mesa_clean, name):
    """GL_TEXTURE_RECTANGLE (texture(), unnormalised coordinates), 7x5, each legal wrap and filter."""
    ifmt, fmt, typ, _ = FORMATS[name]
    failures = []
    for flt in ["NEAREST", "LINEAR"]:
        for wrap in ["CLAMP_TO_EDGE", "CLAMP", "CLAMP_TO_BORDER"]:
            rng = np.random.default_rng(_seed("rect", name, flt, wrap))
            cl = client_levels(rng, name, (7, 5))[:1]
            f, st = stored_levels(name, cl)
            coords = _rect_coords(rng, (7, 5))
            state = dict(min_filter=flt, mag_filter=flt, wrap_s=wrap, wrap_t=wrap, border_color=BORDER)
            ref = probe_tex(cl, state, coords, target="RECT", internalformat=ifmt, format=fmt, type=typ)
            got = sample_nd(st, f, state, coords, np.zeros(len(coords), F32), target="RECT")
            r = check(f"{name}-RECT-{flt}-{wrap}", *figures(ref, got))
            if r:
                failures.append(r)
    assert not failures, "\n".join(failures)


def cube_dirs(rng, n=768):
    """Directions: random, exact |x| = |y| = |z| ties (each sign), and face-edge coordinates."""
    rand = rng.uniform(-1, 1, (n // 3, 3)).astype(F32)
    t = rng.uniform(-1, 1, n // 3).astype(F32)
    o = rng.uniform(-1, 1, n // 3).astype(F32)
    sg = rng.choice(np.array([-1, 1], F32), (n // 3, 3))
    kind = rng.integers(0, 4, n // 3)
    ties = np.where((kind == 0)[:, None], np.stack([t, t, o], 1),
                    np.where((kind == 1)[:, None], np.stack([t, o, t], 1),
                             np.where((kind == 2)[:, None], np.stack([o, t, t], 1), np.stack([t, t, t], 1))))
    ties = (ties * sg).astype(F32)
    # on a face: major = +-1, minor coordinates on texel boundaries of an 8-texel face
    maj = rng.integers(0, 3, n - 2 * (n // 3))
    b = ((np.arange(-4, 5) / 4.0).astype(F32))
    pts = np.stack([rng.choice(b, maj.size), rng.choice(b, maj.size), rng.choice(b, maj.size)], 1).astype(F32)
    pts[np.arange(maj.size), maj] = rng.choice(np.array([-1, 1], F32), maj.size)
    return np.concatenate([rand, ties, pts]).astype(F32)


@pytest.mark.parametrize("name", ["RGBA8", "RGB565", "SRGB8_ALPHA8", "RGBA32F"])
def test_cube(mesa_clean, name):
    """GL_TEXTURE_CUBE_MAP (not seamless) with textureLod: face choice, face coordinates, wrap ignored."""
    ifmt, fmt, typ, comps = FORMATS[name]
    failures = []
    for (mn, mg) in FILTERS:
        for wrap in ["REPEAT", "MIRRORED_REPEAT", "CLAMP_TO_BORDER"]:
            rng = np.random.default_rng(_seed("cube", name, mn, mg, wrap))
            cl = [np.stack([client_levels(rng, name, (S, S))[0] for _ in range(6)]) for S in (8, 4, 2, 1)]
            f, st = stored_levels(name, cl)
            coords = cube_dirs(rng)
            lod = rng.choice(LODS, len(coords)).astype(F32)
            state = dict(min_filter=mn, mag_filter=mg, wrap_s=wrap, wrap_t=wrap, border_color=BORDER)
            ref = probe_tex(cl, state, coords, lod, target="CUBE", internalformat=ifmt, format=fmt, type=typ)
            got = sample_nd(st, f, state, coords, lod, target="CUBE",
                            groups=fragment_groups(np.arange(len(coords))))
            r = check(f"{name}-CUBE-{mn}-{mg}-{wrap}", *figures(ref, got))
            if r:
                failures.append(r)
    assert not failures, "\n".join(failures)
