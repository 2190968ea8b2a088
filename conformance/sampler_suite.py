"""The sampler conformance suite: named cases run on llvmpipe and on pygl_soft under each profile.

A case (:class:`Case`) is a texture (client data per level, a format from
:data:`FORMATS`, a target), sampler state, (N, k) float32 coordinates and
(N,) float32 LODs, or ``lod=None`` for ``texture()`` (implicit LOD from the
probe's 2x2 quads). Mesa samples it through :func:`conformance.probe.probe_glsl`
(coordinates fed in through an RGBA32F texture read with ``texelFetch``, so
the sampler sees exactly these float32 values); pygl_soft samples the same
stored texels with :func:`pygl_soft.soft.sampler.profiles.sample` under each
profile, and the float32 results are compared bitwise.

The registry (:func:`registry`) lists ``(name, family, builder)`` triples;
a case's data is only built when it runs (each builder seeds its own
generator from the case name, so any slice of the suite gives the same
cases). Families: the 2D RGBA8 filter x wrap x size grid (1xN, Nx1 and
non-power-of-two sizes), mip chains of 1..13 levels at LODs on and around
every switch point, the LOD parameters, implicit LOD in 2D, formats,
swizzles, each target, and the stiff cases, one family each (``stiff:...``).

The generators shared with tests/test_sampler_probe.py and
tests/test_sampler_formats.py live here (those tests import them).

Figures per family and profile (:class:`Figures`): cases, samples, share of
exact samples (all 4 channels bit-equal), largest difference and RMSE in
1/255 steps over the samples where both values are finite (pairs where one
side is NaN / infinite and the other is not, or the infinities differ, are
counted apart as ``nonfinite``), pygl_soft's time per million samples and
llvmpipe's for the same samples (one timed draw + read-back after a warm-up
draw, :func:`probe_glsl` with ``timing=True``).

Under the ``llvmpipe`` profile every case must be exact; a case that is not
is a failure unless :data:`EXPECTED_FAILURES` lists it with its figures.
"""
from __future__ import annotations

import itertools
import math
import time
import zlib
from dataclasses import dataclass, field

import numpy as np

F32 = np.float32

__all__ = ["Case", "Figures", "registry", "select", "build", "run_case", "run_suite", "compare",
           "texture_complete", "EXPECTED_FAILURES", "FORMATS", "mip_chain", "edge_coords_2d", "quad_coords",
           "lod_states", "client_levels",
           "stored_levels", "make_coords", "rect_coords", "cube_dirs", "special_floats", "seed_of"]

# ---------------------------------------------------------------- shared generators
# (moved here from tests/test_sampler_probe.py and tests/test_sampler_formats.py,
# unchanged: the tests import them)

SIZES = [(1, 1), (4, 4), (5, 3), (16, 16), (256, 1)]
MIN_FILTERS = ["NEAREST", "LINEAR", "NEAREST_MIPMAP_NEAREST", "LINEAR_MIPMAP_NEAREST",
               "NEAREST_MIPMAP_LINEAR", "LINEAR_MIPMAP_LINEAR"]
MAG_FILTERS = ["NEAREST", "LINEAR"]
WRAPS = ["REPEAT", "CLAMP_TO_EDGE", "MIRRORED_REPEAT", "CLAMP_TO_BORDER", "CLAMP"]
# (wrap_s, wrap_t): each wrap on both axes, and each paired with REPEAT
# (which moves the other axis's float formulas onto the float path too).
WRAP_PAIRS = [(w, w) for w in WRAPS] + [(w, "REPEAT") for w in WRAPS[1:]] + [("REPEAT", w) for w in WRAPS[1:]]
BORDER = (0.25, 1.5, -1.0, 0.7)  # out-of-range channels: clamped to [0, 1] when sampled
#: LODs on and around the switch points (tests/test_sampler_probe.py)
LODS_2D = np.array([-3, -1, -0.5, -1e-7, 0, 1e-7, 0.25, 0.4999999, 0.5, 0.5000001, 0.75, 1, 1.25, 1.4999999,
                    1.5, 1.5000001, 2, 2.5, 3, 3.5, 4, 5, 8, 9, 20], np.float32)
#: LODs of the format / target cases (tests/test_sampler_formats.py)
LODS_ND = np.array([-1, 0, 0.25, 0.5, 0.75, 1, 1.5, 2, 2.5, 3, 9], np.float32)
FILTERS = [("NEAREST", "NEAREST"), ("LINEAR", "LINEAR"), ("LINEAR_MIPMAP_LINEAR", "LINEAR"),
           ("NEAREST_MIPMAP_NEAREST", "NEAREST"), ("LINEAR_MIPMAP_NEAREST", "NEAREST"),
           ("NEAREST_MIPMAP_LINEAR", "LINEAR")]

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


def seed_of(*parts) -> int:
    """A stable seed from any repr-able parts."""
    return zlib.crc32(repr(parts).encode())


def mip_chain(rng, w, h):
    """A complete random RGBA8 chain, level 0 first."""
    levels = []
    while True:
        levels.append(rng.integers(0, 256, (h, w, 4), dtype=np.uint8))
        if w == 1 and h == 1:
            return levels
        w, h = max(1, w // 2), max(1, h // 2)


def boundaries_2d(size):
    """``k / size`` for k in [-2 size, 3 size], one ulp either side, and texel centres."""
    k = np.arange(-2 * size, 3 * size + 1)
    b = (k / size).astype(np.float32)
    up, down = np.nextafter(b, np.float32(np.inf)), np.nextafter(b, np.float32(-np.inf))
    return np.concatenate([b, up, down, ((k + 0.5) / size).astype(np.float32)])


def edge_coords_2d(rng, w, h, n_random=256):
    """(N, 2) float32: random in [-2, 3], then boundary values of both axes."""
    rand = rng.uniform(-2, 3, (n_random, 2)).astype(np.float32)
    bs, bt = boundaries_2d(w), boundaries_2d(h)
    m = min(max(bs.size, bt.size), 512)
    edge = np.stack([rng.choice(bs, m), rng.choice(bt, m)], 1).astype(np.float32)
    return np.concatenate([rand, edge])


def lod_states(n=48):
    """``(i, (w, h), sampler_state)``: base / max level, min / max LOD and LOD bias mixes."""
    rng = np.random.default_rng(20261212)
    for i in range(n):
        w, h = [(16, 16), (5, 3), (8, 2), (32, 8)][i % 4]
        nlev = len(mip_chain(np.random.default_rng(0), w, h))
        st = dict(min_filter=MIN_FILTERS[i % 6], mag_filter=MAG_FILTERS[(i // 6) % 2],
                  wrap_s=WRAPS[(i // 12) % 5], wrap_t=WRAPS[i % 5], border_color=BORDER)
        r = rng.random(5)
        if r[0] < 0.6:
            st["base_level"] = int(rng.integers(0, nlev))
        if r[1] < 0.6:
            st["max_level"] = max(st.get("base_level", 0), int(rng.integers(0, nlev + 1)))
        if r[2] < 0.6:
            st["min_lod"] = float(rng.choice([-2, -0.5, 0, 0.3, 0.5, 1, 1.7, 2.5]))
        if r[3] < 0.6:
            st["max_lod"] = float(rng.choice([-1, 0, 0.3, 0.5, 1, 1.7, 2.5, 14.9, 15, 16]))
        if r[4] < 0.6:
            st["lod_bias"] = float(rng.choice([-20, -1.3, -0.5, -0.5 / 256, 0.5 / 256, 0.75 / 256, 0.3, 1, 2.5, 17]))
        yield i, (w, h), st


def quad_coords(rng, quad_rows=2):
    """Coordinates for ``texture()``: whole 2x2 quads with chosen derivatives.

    Each quad: a random top-left in [-2, 3], ``dx`` / ``dy`` random with a
    scale 2^-10 .. 2, and for 30% of quads exact power-of-two axis-aligned
    derivatives (the LOD then lands on integers); TR = TL + dx,
    BL = TL + dy, BR = TL + dx + dy.
    """
    shape = (quad_rows, 128)
    base = rng.uniform(-2, 3, shape + (2,)).astype(np.float32)
    sc = (2.0 ** rng.uniform(-10, 1, shape + (1,))).astype(np.float32)
    dx = (rng.uniform(-1, 1, shape + (2,)) * sc).astype(np.float32)
    dy = (rng.uniform(-1, 1, shape + (2,)) * sc).astype(np.float32)
    k = rng.random(shape) < 0.3
    p2 = (2.0 ** rng.integers(-9, 2, shape)).astype(np.float32)
    zero = np.zeros(int(k.sum()), np.float32)
    dx[k] = np.stack([p2[k], zero], 1)
    dy[k] = np.stack([zero, p2[k]], 1)
    return _assemble_quads(base, dx, dy)


def _assemble_quads(base, dx, dy):
    quad_rows = base.shape[0]
    c = np.zeros((quad_rows * 2, 256, 2), np.float32)
    with np.errstate(invalid="ignore", over="ignore"):  # non-finite derivatives (stiff cases)
        c[0::2, 0::2], c[0::2, 1::2] = base, base + dx
        c[1::2, 0::2], c[1::2, 1::2] = base + dy, base + dx + dy
    return c.reshape(-1, 2)


def special_floats(rng, shape):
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
            out.append(special_floats(rng, shape) if special else rng.uniform(-3, 3, shape).astype(F32))
        else:
            info = np.iinfo(dt)
            out.append(rng.integers(info.min, info.max + 1, shape, dtype=dt))
        if all(s == 1 for s in sizes):
            return out
        sizes = [max(1, s // 2) for s in sizes]


def stored_levels(name, levels):
    """pygl_soft's stored texels for the same client data (``convert.to_storage``)."""
    from pygl_soft.formats import client, convert, internal

    ifmt, fmt, typ, comps = FORMATS[name]
    f = internal.lookup(ifmt, fmt, typ)
    out = []
    for lv in levels:
        shape = lv.shape[:-1] if comps else lv.shape
        count = int(np.prod(shape))
        raw = client.decode(np.ascontiguousarray(lv).tobytes(), fmt, typ, count)
        out.append(convert.to_storage(f, raw, fmt, typ).reshape(shape + (f.channels,)))
    return f, out


def boundaries_nd(size):
    """``k / size`` for k in [-size, 2 size], one ulp either side, and texel centres."""
    k = np.arange(-size, 2 * size + 1)
    b = (k / size).astype(F32)
    return np.concatenate([b, np.nextafter(b, F32(np.inf)), np.nextafter(b, F32(-np.inf)),
                           ((k + 0.5) / size).astype(F32)])


def make_coords(rng, sizes, n_random=256, n_edge=256):
    """(N, len(sizes)) float32: random in [-1.5, 2.5] plus per-axis texel boundaries."""
    rand = rng.uniform(-1.5, 2.5, (n_random, len(sizes))).astype(F32)
    edge = np.stack([rng.choice(boundaries_nd(s), n_edge) for s in sizes], 1).astype(F32)
    return np.concatenate([rand, edge])


def rect_coords(rng, sizes, n=512):
    """Unnormalised coordinates: random in [-S, 2S] and integer / half-integer boundaries +-1 ulp."""
    cols = []
    for S in sizes:
        k = np.arange(-S, 2 * S + 1).astype(F32)
        b = np.concatenate([k, np.nextafter(k, F32(np.inf)), np.nextafter(k, F32(-np.inf)), k + F32(0.5)])
        col = np.concatenate([rng.uniform(-S, 2 * S, n // 2).astype(F32), rng.choice(b, n - n // 2)])
        cols.append(col)
    return np.stack(cols, 1).astype(F32)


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


# ---------------------------------------------------------------- cases
@dataclass
class Case:
    """One sampler case: texture, state, coordinates, LODs (``None``: ``texture()``)."""

    name: str
    family: str
    fmt: str                     # key of FORMATS
    target: str
    client: list                 # client data per level (what Mesa gets)
    state: dict
    coords: np.ndarray           # (N, k) float32
    lod: np.ndarray | None       # (N,) float32, or None for implicit LOD

    @property
    def samples(self) -> int:
        return int(self.coords.shape[0])


_NAN_COORDS = ("NaN / +-Inf coordinates on the float path (MIRRORED_REPEAT, CLAMP, or mixed min / mag "
               "filters): Mesa returns finite texels where sample_nd returns NaN or other texels (measured "
               "by this case); not modelled yet")
_CRASH = ("sample_nd raises IndexError: a NaN / +-Inf coordinate under MIRRORED_REPEAT NEAREST becomes index "
          "INT32_MIN (filterf.nearest_taps) and is not clamped; a crash to fix")

#: case name -> (exact share, largest difference in 1/255 steps, reason) under the llvmpipe profile
#: (figures of the full suite run on 2026-12-12; math.inf: the case raises)
EXPECTED_FAILURES: dict[str, tuple[float, float, str]] = {
    "nan-inf-coords-NEAREST-NEAREST-MIRRORED_REPEAT": (0.0, math.inf, _CRASH),
    "nan-inf-coords-LINEAR-LINEAR-MIRRORED_REPEAT": (0.3857, 0.01, _NAN_COORDS),
    "nan-inf-coords-LINEAR-LINEAR-CLAMP": (0.6857, 0.01, _NAN_COORDS),
    "nan-inf-coords-LINEAR_MIPMAP_LINEAR-LINEAR-MIRRORED_REPEAT": (0.3547, 0.01, _NAN_COORDS),
    "nan-inf-coords-LINEAR_MIPMAP_LINEAR-LINEAR-CLAMP": (0.6285, 0.01, _NAN_COORDS),
    "nan-inf-coords-NEAREST_MIPMAP_NEAREST-NEAREST-MIRRORED_REPEAT": (0.0, math.inf, _CRASH),
    "nan-inf-coords-LINEAR_MIPMAP_NEAREST-NEAREST-REPEAT": (0.8642, 234.01, _NAN_COORDS),
    "nan-inf-coords-LINEAR_MIPMAP_NEAREST-NEAREST-CLAMP_TO_EDGE": (0.6476, 220.01, _NAN_COORDS),
    "nan-inf-coords-LINEAR_MIPMAP_NEAREST-NEAREST-MIRRORED_REPEAT": (0.5023, 0.01, _NAN_COORDS),
    "nan-inf-coords-LINEAR_MIPMAP_NEAREST-NEAREST-CLAMP": (0.6619, 240.0, _NAN_COORDS),
    "nan-inf-coords-NEAREST_MIPMAP_LINEAR-LINEAR-REPEAT": (0.7714, 240.01, _NAN_COORDS),
    "nan-inf-coords-NEAREST_MIPMAP_LINEAR-LINEAR-CLAMP_TO_EDGE": (0.7976, 202.01, _NAN_COORDS),
    "nan-inf-coords-NEAREST_MIPMAP_LINEAR-LINEAR-MIRRORED_REPEAT": (0.0, math.inf, _CRASH),
    "nan-inf-coords-NEAREST_MIPMAP_LINEAR-LINEAR-CLAMP": (0.8214, 253.01, _NAN_COORDS),
}

_COORD_SWZ = {"1D": 1, "2D": 2, "3D": 3, "1D_ARRAY": 2, "2D_ARRAY": 3, "RECT": 2, "CUBE": 3}
_GLSL_COORDS = {1: "c.x", 2: "c.xy", 3: "c.xyz"}


def _state(mn, mg, ws, wt, **kw):
    return dict(min_filter=mn, mag_filter=mg, wrap_s=ws, wrap_t=wt, border_color=BORDER, **kw)


def _grid_cases():
    sizes = SIZES + [(1, 256), (1, 7), (13, 1), (7, 12)]
    for (w, h), mn, mg in itertools.product(sizes, MIN_FILTERS, MAG_FILTERS):
        pairs = WRAP_PAIRS if (w, h) in SIZES else [(x, x) for x in WRAPS]
        for ws, wt in pairs:
            name = f"{w}x{h}-{mn}-{mg}-{ws}-{wt}"

            def build(name=name, w=w, h=h, mn=mn, mg=mg, ws=ws, wt=wt):
                rng = np.random.default_rng(seed_of(name))
                levels = mip_chain(rng, w, h)
                coords = edge_coords_2d(rng, w, h)
                lod = rng.choice(LODS_2D, len(coords)).astype(F32)
                return Case(name, "2d-rgba8-filter-wrap-size", "RGBA8", "2D", levels, _state(mn, mg, ws, wt),
                            coords, lod)
            yield name, "2d-rgba8-filter-wrap-size", build


def switch_lods(n_levels):
    """LODs at and one ulp around every switch point of an ``n_levels`` chain (j and j + 1/2)."""
    pts = np.arange(-1, n_levels + 2, 0.5).astype(F32)
    return np.unique(np.concatenate([pts, np.nextafter(pts, F32(np.inf)), np.nextafter(pts, F32(-np.inf))]))


def _mip_cases():
    for k in range(1, 14):
        w = 1 << (k - 1)
        h = max(1, w >> 5)
        for mn in MIN_FILTERS[2:]:
            for wrap in ("REPEAT", "CLAMP_TO_EDGE", "MIRRORED_REPEAT"):
                name = f"mip{k}-{w}x{h}-{mn}-{wrap}"

                def build(name=name, w=w, h=h, mn=mn, wrap=wrap, k=k):
                    rng = np.random.default_rng(seed_of(name))
                    levels = mip_chain(rng, w, h)
                    assert len(levels) == k
                    # texel boundaries (+-1 ulp) of a random level per sample
                    m = 768
                    lv = rng.integers(0, k, m)
                    ws, hs = np.maximum(w >> lv, 1), np.maximum(h >> lv, 1)
                    ks = rng.integers(-2 * ws, 3 * ws + 1)
                    kt = rng.integers(-2 * hs, 3 * hs + 1)
                    s = (ks / ws).astype(F32)
                    t = ((kt + rng.choice([0, 0.5], m)) / hs).astype(F32)
                    ulp = rng.integers(-1, 2, m)
                    s = np.where(ulp > 0, np.nextafter(s, F32(np.inf)),
                                 np.where(ulp < 0, np.nextafter(s, F32(-np.inf)), s))
                    coords = np.concatenate([np.stack([s, t], 1), rng.uniform(-2, 3, (256, 2))]).astype(F32)
                    lod = rng.choice(switch_lods(k), len(coords)).astype(F32)
                    return Case(name, "mip-chains-1-13", "RGBA8", "2D", levels, _state(mn, "LINEAR", wrap, wrap),
                                coords, lod)
                yield name, "mip-chains-1-13", build


def _lod_param_cases():
    for i, (w, h), st in lod_states():
        for implicit in (False, True):
            name = f"{'implicit-' if implicit else ''}lodstate{i}"
            fam = "implicit-lod-parameters" if implicit else "lod-parameters"

            def build(name=name, w=w, h=h, st=st, implicit=implicit, fam=fam):
                rng = np.random.default_rng(seed_of(name))
                levels = mip_chain(rng, w, h)
                if implicit:
                    return Case(name, fam, "RGBA8", "2D", levels, st, quad_coords(rng), None)
                coords = edge_coords_2d(rng, w, h, 128)[:384]
                lod = rng.choice(LODS_2D, len(coords)).astype(F32)
                return Case(name, fam, "RGBA8", "2D", levels, st, coords, lod)
            yield name, fam, build


def _implicit_cases():
    for (w, h), mn, mg in itertools.product(SIZES, MIN_FILTERS, MAG_FILTERS):
        for ws, wt in [(x, x) for x in WRAPS] + [("CLAMP_TO_EDGE", "REPEAT")]:
            name = f"implicit-{w}x{h}-{mn}-{mg}-{ws}-{wt}"

            def build(name=name, w=w, h=h, mn=mn, mg=mg, ws=ws, wt=wt):
                rng = np.random.default_rng(seed_of(name))
                levels = mip_chain(rng, w, h)
                return Case(name, "implicit-lod-2d", "RGBA8", "2D", levels, _state(mn, mg, ws, wt),
                            quad_coords(rng), None)
            yield name, "implicit-lod-2d", build


def _nd_case(name, family, fmt, target, dims, state, layers=None, special=False, lods=LODS_ND):
    """A format / target case built as tests/test_sampler_formats.py's ``run_case`` builds it."""
    rng = np.random.default_rng(seed_of(name))
    cl = client_levels(rng, fmt, dims, special)
    if layers is not None:  # arrays: every level keeps the layer count
        cl = [np.stack([client_levels(rng, fmt, lv.shape[-2::-1] if FORMATS[fmt][3] else lv.shape[::-1],
                                      special)[0] for _ in range(layers)]) for lv in cl]
    coords = make_coords(rng, dims)
    if layers is not None:
        lay = rng.choice(np.array([-1, -0.5, 0, 0.4999, 0.5, 1.5, 2.5, 3, 10], F32), len(coords))
        coords = np.concatenate([coords, lay[:, None]], 1)
    lod = rng.choice(lods, len(coords)).astype(F32)
    return Case(name, family, fmt, target, cl, state, coords.astype(F32), lod)


def _format_cases():
    for fmt in FORMATS:
        for (mn, mg), wrap in itertools.product(FILTERS, WRAPS):
            name = f"{fmt}-2D-{mn}-{mg}-{wrap}"
            yield name, "formats-2d", (lambda name=name, fmt=fmt, mn=mn, mg=mg, wrap=wrap: _nd_case(
                name, "formats-2d", fmt, "2D", (8, 4), _state(mn, mg, wrap, wrap)))
    swz = [(GL_ALPHA, GL_ONE, GL_RED, GL_ZERO), (GL_GREEN, GL_GREEN, GL_BLUE, GL_RED),
           (GL_ZERO, GL_ONE, GL_ALPHA, GL_ALPHA)]
    for fmt in ["RGBA8", "LUMINANCE8_ALPHA8", "ALPHA8", "RGB565", "RGBA32F", "RGBA8_SNORM"]:
        for i, sw in enumerate(swz):
            for wrap in ["REPEAT", "CLAMP_TO_BORDER"]:
                for (mn, mg) in FILTERS[:3]:
                    name = f"{fmt}-swizzle{i}-{wrap}-{mn}"
                    yield name, "swizzle", (lambda name=name, fmt=fmt, mn=mn, mg=mg, wrap=wrap, sw=sw: _nd_case(
                        name, "swizzle", fmt, "2D", (8, 4), _state(mn, mg, wrap, wrap, swizzle=[int(v) for v in sw])))


def _target_cases():
    tfmts = ["RGBA8", "RGB565", "SRGB8_ALPHA8", "RGBA32F"]
    for target, dims, layers in [("1D", (16,), None), ("3D", (8, 4, 4), None), ("2D_ARRAY", (8, 4), 3),
                                 ("1D_ARRAY", (16,), 4)]:
        fam = f"target-{target}"
        for fmt, (mn, mg), wrap in itertools.product(tfmts, FILTERS, WRAPS):
            name = f"{fmt}-{target}-{mn}-{mg}-{wrap}"
            yield name, fam, (lambda name=name, fam=fam, fmt=fmt, target=target, dims=dims, layers=layers, mn=mn,
                              mg=mg, wrap=wrap: _nd_case(name, fam, fmt, target, dims,
                                                         _state(mn, mg, wrap, wrap, wrap_r=wrap), layers=layers))
    for fmt in ["RGBA8", "RGB565", "SRGB8_ALPHA8", "RGBA32F", "LUMINANCE8_ALPHA8"]:
        for flt, wrap in itertools.product(["NEAREST", "LINEAR"], ["CLAMP_TO_EDGE", "CLAMP", "CLAMP_TO_BORDER"]):
            name = f"{fmt}-RECT-{flt}-{wrap}"

            def build(name=name, fmt=fmt, flt=flt, wrap=wrap):
                rng = np.random.default_rng(seed_of(name))
                cl = client_levels(rng, fmt, (7, 5))[:1]
                coords = rect_coords(rng, (7, 5))
                return Case(name, "target-RECT", fmt, "RECT", cl, _state(flt, flt, wrap, wrap), coords,
                            np.zeros(len(coords), F32))
            yield name, "target-RECT", build
    for fmt in ["RGBA8", "RGB565", "SRGB8_ALPHA8", "RGBA32F"]:
        for (mn, mg), wrap in itertools.product(FILTERS, ["REPEAT", "MIRRORED_REPEAT", "CLAMP_TO_BORDER"]):
            name = f"{fmt}-CUBE-{mn}-{mg}-{wrap}"

            def build(name=name, fmt=fmt, mn=mn, mg=mg, wrap=wrap):
                rng = np.random.default_rng(seed_of(name))
                cl = [np.stack([client_levels(rng, fmt, (S, S))[0] for _ in range(6)]) for S in (8, 4, 2, 1)]
                coords = cube_dirs(rng)
                lod = rng.choice(LODS_ND, len(coords)).astype(F32)
                return Case(name, "target-CUBE", fmt, "CUBE", cl, _state(mn, mg, wrap, wrap), coords, lod)
            yield name, "target-CUBE", build


# ---------------------------------------------------------------- stiff cases
_SPECIAL_COORDS = np.array([np.nan, np.inf, -np.inf, -np.nan], F32)
_SPECIAL_LODS = np.array([np.nan, np.inf, -np.inf, 1e30, -1e30, 2.2e9, -2.2e9], F32)


def _huge_coords(rng, n=768, top=1e7):
    """Coordinates up to +-``top`` (float32 keeps no fraction past 2^23) and exact powers of two +-1 ulp."""
    c = (rng.uniform(-1, 1, (n, 2)) * 10.0 ** rng.uniform(0, np.log10(top), (n, 1))).astype(F32)
    p = np.array([2.0 ** 22, 2.0 ** 23, 2.0 ** 24, 1e7, 16777215.0, 8388607.5], F32)
    p = np.concatenate([p, -p, np.nextafter(p, F32(np.inf)), np.nextafter(p, F32(-np.inf))])
    c[:256] = rng.choice(p, (256, 2))
    return c


def _stiff_cases():
    F = "stiff:"
    # coordinates up to 1e7 under REPEAT / MIRRORED_REPEAT
    for wrap in ("REPEAT", "MIRRORED_REPEAT"):
        fam = F + f"huge-coords-{wrap.lower().replace('_', '-')}"
        for (w, h), mn, mg in itertools.product([(16, 16), (5, 3)], MIN_FILTERS, MAG_FILTERS):
            name = f"{fam[6:]}-{w}x{h}-{mn}-{mg}"

            def build(name=name, fam=fam, w=w, h=h, mn=mn, mg=mg, wrap=wrap):
                rng = np.random.default_rng(seed_of(name))
                coords = _huge_coords(rng)
                lod = rng.choice(LODS_2D, len(coords)).astype(F32)
                return Case(name, fam, "RGBA8", "2D", mip_chain(rng, w, h), _state(mn, mg, wrap, wrap), coords, lod)
            yield name, fam, build
    # NaN / +-Inf coordinates, then LODs
    for what in ("coords", "lods"):
        fam = F + f"nan-inf-{what}"
        for (mn, mg), wrap in itertools.product(FILTERS, WRAPS):
            name = f"nan-inf-{what}-{mn}-{mg}-{wrap}"

            def build(name=name, fam=fam, mn=mn, mg=mg, wrap=wrap, what=what):
                rng = np.random.default_rng(seed_of(name))
                coords = edge_coords_2d(rng, 8, 8, 256)[:512]
                lod = rng.choice(LODS_2D, len(coords)).astype(F32)
                m = rng.random(coords.shape) < 0.4
                if what == "coords":
                    coords[m] = rng.choice(_SPECIAL_COORDS, int(m.sum()))
                else:
                    lod[m[:, 0]] = rng.choice(_SPECIAL_LODS, int(m[:, 0].sum()))
                return Case(name, fam, "RGBA8", "2D", mip_chain(rng, 8, 8), _state(mn, mg, wrap, wrap), coords, lod)
            yield name, fam, build
    # denormal coordinates and LODs (llvmpipe's JIT reads them as zero)
    fam = F + "denormals"
    for (mn, mg), wrap in itertools.product(FILTERS, WRAPS):
        name = f"denormals-{mn}-{mg}-{wrap}"

        def build(name=name, mn=mn, mg=mg, wrap=wrap):
            rng = np.random.default_rng(seed_of(name))
            den = np.array([1e-45, -1e-45, 1e-40, -1e-40, 1.1754942e-38, -1.1754942e-38, 0.0, -0.0], F32)
            coords = rng.choice(den, (512, 2)).astype(F32)
            coords[256:, 1] = rng.uniform(0, 1, 256).astype(F32)
            lod = rng.choice(np.concatenate([den, LODS_2D]), 512).astype(F32)
            return Case(name, F + "denormals", "RGBA8", "2D", mip_chain(rng, 8, 8), _state(mn, mg, wrap, wrap),
                        coords, lod)
        yield name, fam, build
    # LOD bias at +-16 and beyond (clamped to MAX_TEXTURE_LOD_BIAS = 16)
    for bias in (-1000.0, -17.0, -16.5, -16.0, -15.99, 15.99, 16.0, 16.5, 17.0, 1e30):
        for mn in ("NEAREST_MIPMAP_NEAREST", "LINEAR_MIPMAP_LINEAR"):
            name = f"lod-bias{bias:+g}-{mn}"

            def build(name=name, bias=bias, mn=mn):
                rng = np.random.default_rng(seed_of(name))
                coords = edge_coords_2d(rng, 16, 16, 256)[:512]
                lod = rng.choice(np.concatenate([LODS_2D, -LODS_2D, [-16, -15.5, 15.5, 16, 20, -20]]),
                                 len(coords)).astype(F32)
                return Case(name, F + "lod-bias-16", "RGBA8", "2D", mip_chain(rng, 16, 16),
                            _state(mn, "LINEAR", "REPEAT", "REPEAT", lod_bias=bias), coords, lod)
            yield name, F + "lod-bias-16", build
    # MIN_LOD > MAX_LOD
    for lo, hi in ((2.5, -1.0), (1.0, 0.5), (3.0, 2.0), (0.5, 0.25), (20.0, 1.0)):
        for mn in ("NEAREST_MIPMAP_NEAREST", "LINEAR_MIPMAP_LINEAR", "LINEAR"):
            name = f"min-lod{lo:g}-gt-max-lod{hi:g}-{mn}"

            def build(name=name, lo=lo, hi=hi, mn=mn):
                rng = np.random.default_rng(seed_of(name))
                coords = edge_coords_2d(rng, 16, 16, 256)[:512]
                lod = rng.choice(LODS_2D, len(coords)).astype(F32)
                return Case(name, F + "min-lod-gt-max-lod", "RGBA8", "2D", mip_chain(rng, 16, 16),
                            _state(mn, "NEAREST", "REPEAT", "REPEAT", min_lod=lo, max_lod=hi), coords, lod)
            yield name, F + "min-lod-gt-max-lod", build
    # BASE_LEVEL > MAX_LEVEL
    for base, top in ((2, 1), (4, 0), (3, 2)):
        for mn in ("NEAREST", "LINEAR", "NEAREST_MIPMAP_NEAREST", "LINEAR_MIPMAP_LINEAR"):
            name = f"base-level{base}-gt-max-level{top}-{mn}"

            def build(name=name, base=base, top=top, mn=mn):
                rng = np.random.default_rng(seed_of(name))
                coords = edge_coords_2d(rng, 16, 16, 256)[:512]
                lod = rng.choice(LODS_2D, len(coords)).astype(F32)
                return Case(name, F + "base-level-gt-max-level", "RGBA8", "2D", mip_chain(rng, 16, 16),
                            _state(mn, "LINEAR", "REPEAT", "REPEAT", base_level=base, max_level=top), coords, lod)
            yield name, F + "base-level-gt-max-level", build
    # 1x1 textures
    for fmt in ("RGBA8", "RGBA32F", "SRGB8_ALPHA8"):
        for (mn, mg), wrap in itertools.product(FILTERS, WRAPS):
            name = f"1x1-{fmt}-{mn}-{mg}-{wrap}"
            yield name, F + "1x1-texture", (lambda name=name, fmt=fmt, mn=mn, mg=mg, wrap=wrap: _nd_case(
                name, F + "1x1-texture", fmt, "2D", (1, 1), _state(mn, mg, wrap, wrap), lods=LODS_2D))
    # a 16384-texel-wide texture (15 levels)
    for mn, wrap in itertools.product(("NEAREST", "LINEAR", "NEAREST_MIPMAP_NEAREST", "LINEAR_MIPMAP_LINEAR"),
                                      ("REPEAT", "CLAMP_TO_EDGE", "MIRRORED_REPEAT")):
        name = f"wide-16384x1-{mn}-{wrap}"

        def build(name=name, mn=mn, wrap=wrap):
            rng = np.random.default_rng(seed_of(name))
            levels = mip_chain(rng, 16384, 1)
            k = rng.integers(-16384, 2 * 16384, 512)
            s = (k / 16384).astype(F32)
            s = np.concatenate([s, np.nextafter(s[:128], F32(np.inf)), rng.uniform(-1, 2, 128).astype(F32)])
            coords = np.stack([s, rng.uniform(0, 1, s.size).astype(F32)], 1).astype(F32)
            lod = rng.choice(switch_lods(15), s.size).astype(F32)
            return Case(name, F + "wide-16384", "RGBA8", "2D", levels, _state(mn, "LINEAR", wrap, wrap), coords, lod)
        yield name, F + "wide-16384", build
    # float textures holding Inf, NaN, denormals and 65504 under linear filtering
    for fmt in ("RGBA32F", "RGBA16F"):
        for (mn, mg), wrap in itertools.product([f for f in FILTERS if "LINEAR" in f[0] + f[1]], WRAPS):
            name = f"float-specials-{fmt}-{mn}-{mg}-{wrap}"
            yield name, F + "float-specials-linear", (lambda name=name, fmt=fmt, mn=mn, mg=mg, wrap=wrap: _nd_case(
                name, F + "float-specials-linear", fmt, "2D", (8, 4), _state(mn, mg, wrap, wrap), special=True))
    # implicit LOD: zero derivatives (log2 of 0), derivatives far past the last level, and
    # NaN / +-Inf derivatives (a non-finite corner, or finite corners 3e38 apart: rho overflows)
    for kind in ("zero-derivatives", "huge-derivatives", "nan-inf-derivatives"):
        for mn, mg in itertools.product(MIN_FILTERS, MAG_FILTERS):
            name = f"implicit-{kind}-{mn}-{mg}"

            def build(name=name, kind=kind, mn=mn, mg=mg):
                rng = np.random.default_rng(seed_of(name))
                base = rng.uniform(-2, 3, (2, 128, 2)).astype(F32)
                if kind == "zero-derivatives":
                    dx = dy = np.zeros_like(base)
                elif kind == "nan-inf-derivatives":
                    sc = (2.0 ** rng.uniform(-8, 0, (2, 128, 1))).astype(F32)
                    dx = (rng.uniform(-1, 1, base.shape) * sc).astype(F32)
                    dy = (rng.uniform(-1, 1, base.shape) * sc).astype(F32)
                    special = np.array([np.nan, np.inf, -np.inf, 3e38, -3e38], F32)
                    m = rng.random(base.shape) < 0.25
                    dx[m] = rng.choice(special, int(m.sum()))
                    m = rng.random(base.shape) < 0.25
                    dy[m] = rng.choice(special, int(m.sum()))
                else:
                    sc = (10.0 ** rng.uniform(2, 7, (2, 128, 1))).astype(F32)
                    dx = (rng.uniform(-1, 1, base.shape) * sc).astype(F32)
                    dy = (rng.uniform(-1, 1, base.shape) * sc).astype(F32)
                return Case(name, F + "implicit-" + kind, "RGBA8", "2D", mip_chain(rng, 16, 16),
                            _state(mn, mg, "REPEAT", "REPEAT"), _assemble_quads(base, dx, dy), None)
            yield name, F + "implicit-" + kind, build
    # cube maps: direction (0, 0, 0), face edges and corners (|x| = |y| = |z|)
    for fmt in ("RGBA8", "RGBA32F"):
        for mn, mg in FILTERS:
            name = f"cube-zero-edges-corners-{fmt}-{mn}-{mg}"

            def build(name=name, fmt=fmt, mn=mn, mg=mg):
                rng = np.random.default_rng(seed_of(name))
                cl = [np.stack([client_levels(rng, fmt, (S, S))[0] for _ in range(6)]) for S in (8, 4, 2, 1)]
                v = rng.choice(np.array([-1, 1], F32), (256, 3)) * rng.uniform(0.1, 4, (256, 1)).astype(F32)
                corners = v.astype(F32)                                  # |x| = |y| = |z|
                edges = corners.copy()
                edges[np.arange(256), rng.integers(0, 3, 256)] *= rng.choice(np.array([0.25, 0.5, 0.999], F32), 256)
                zero = np.zeros((128, 3), F32)
                zero[64:] = rng.choice(np.array([0.0, -0.0, 1e-40], F32), (64, 3))
                coords = np.concatenate([corners, edges, zero, cube_dirs(rng, 384)]).astype(F32)
                lod = rng.choice(LODS_ND, len(coords)).astype(F32)
                return Case(name, F + "cube-zero-edges-corners", fmt, "CUBE", cl,
                            _state(mn, mg, "CLAMP_TO_EDGE", "CLAMP_TO_EDGE"), coords, lod)
            yield name, F + "cube-zero-edges-corners", build


def registry() -> list:
    """Every case of the suite as ``(name, family, builder)``; ``builder()`` returns the :class:`Case`."""
    out = []
    for gen in (_grid_cases, _mip_cases, _lod_param_cases, _implicit_cases, _format_cases, _target_cases,
                _stiff_cases):
        out.extend(gen())
    names = [n for n, _, _ in out]
    assert len(names) == len(set(names)), "duplicate sampler case names"
    return out


def select(entries: list, n: int | None, seed: int = 1) -> list:
    """``n`` cases spread over every family (at least one each), a fixed-seed choice; all for None."""
    if n is None or n >= len(entries):
        return list(entries)
    fams = {}
    for e in entries:
        fams.setdefault(e[1], []).append(e)
    rng = np.random.default_rng(seed)
    order = {f: list(rng.permutation(len(v))) for f, v in fams.items()}
    chosen = []
    while len(chosen) < n:
        grew = False
        for f, v in fams.items():
            if order[f] and len(chosen) < n:
                chosen.append(v[order[f].pop(0)])
                grew = True
        if not grew:
            break
    return chosen


def build(entry) -> Case:
    """The :class:`Case` of a registry entry."""
    return entry[2]()


# ---------------------------------------------------------------- running and figures
@dataclass
class Figures:
    """Accumulated figures of one family under one profile."""

    family: str
    profile: str
    cases: int = 0
    samples: int = 0
    exact: int = 0
    max_diff: float = 0.0          # in 1/255 steps, over finite pairs
    sq_sum: float = 0.0            # sum of squared differences (1/255 steps) over finite pairs
    finite: int = 0                # sample channels where both sides are finite
    nonfinite: int = 0             # sample channels where the non-finite classes differ
    raised: int = 0                # cases where this profile raised (not in the figures)
    soft_seconds: float = 0.0
    mesa_seconds: float = 0.0
    inexact_cases: list = field(default_factory=list)

    @property
    def share(self) -> float:
        return 1.0 if self.samples == 0 else self.exact / self.samples

    @property
    def rmse(self) -> float:
        return math.sqrt(self.sq_sum / self.finite) if self.finite else 0.0

    @property
    def soft_per_msample(self) -> float:
        return self.soft_seconds / self.samples * 1e6 if self.samples else float("nan")

    @property
    def mesa_per_msample(self) -> float:
        return self.mesa_seconds / self.samples * 1e6 if self.samples else float("nan")

    def row(self) -> dict:
        """The figures as a JSON-able dict."""
        return dict(family=self.family, profile=self.profile, cases=self.cases, samples=self.samples,
                    exact_share=self.share, max_diff_255=self.max_diff, rmse_255=self.rmse,
                    nonfinite_mismatches=self.nonfinite, soft_s_per_msample=self.soft_per_msample,
                    mesa_s_per_msample=self.mesa_per_msample, soft_seconds=self.soft_seconds,
                    mesa_seconds=self.mesa_seconds, inexact_cases=len(self.inexact_cases), raised=self.raised)


def compare(ref: np.ndarray, got: np.ndarray) -> dict:
    """Per-case figures of two (N, 4) float32 results (see the module docstring)."""
    ref = np.asarray(ref, F32)
    got = np.asarray(got, F32)
    exact = (ref.view(np.uint32) == got.view(np.uint32)).all(axis=1)
    r, g = ref.astype(np.float64), got.astype(np.float64)
    fin = np.isfinite(r) & np.isfinite(g)
    same_class = (np.isnan(r) & np.isnan(g)) | (np.isinf(r) & (r == g))
    d = np.abs(np.where(fin, r, 0.0) - np.where(fin, g, 0.0)) * 255.0
    return dict(samples=len(ref), exact=int(exact.sum()), max_diff=float(d.max()) if d.size else 0.0,
                sq_sum=float((d * d).sum()), finite=int(fin.sum()), nonfinite=int((~fin & ~same_class).sum()))


def _probe(case: Case):
    from .probe import probe_glsl

    ifmt, fmt, typ, _ = FORMATS[case.fmt]
    k = _COORD_SWZ[case.target]
    packed = np.zeros((case.samples, 4), F32)
    packed[:, :k] = case.coords[:, :k]
    if case.lod is not None:
        packed[:, 3] = case.lod
    cs = _GLSL_COORDS[k]
    if case.target == "RECT" or case.lod is None:
        expr = f"texture(tex, {cs})"
    else:
        expr = f"textureLod(tex, {cs}, c.w)"
    return probe_glsl(case.client, case.state, [packed], expr, target=case.target, internalformat=ifmt,
                      format=fmt, type=typ, timing=True)


_MIPMAPPED = {"NEAREST_MIPMAP_NEAREST", "LINEAR_MIPMAP_NEAREST", "NEAREST_MIPMAP_LINEAR", "LINEAR_MIPMAP_LINEAR",
              0x2700, 0x2701, 0x2702, 0x2703}


def texture_complete(case: Case) -> bool:
    """GL's completeness test (GL 4.6 8.17) for what the suite uploads: every level it
    uploads is consistent, so only ``BASE_LEVEL > MAX_LEVEL`` under a mipmapped min filter
    (not mipmap complete) and a missing base image make it incomplete (measured: Mesa
    samples (0, 0, 0, 1) for BASE_LEVEL 3 > MAX_LEVEL 2 with NEAREST_MIPMAP_NEAREST)."""
    st = case.state
    base = int(st.get("base_level", 0))
    top = int(st.get("max_level", len(case.client) - 1))
    if not case.client or base >= len(case.client):
        return False
    return not (st.get("min_filter", "NEAREST_MIPMAP_LINEAR") in _MIPMAPPED and base > top)


def run_case(case: Case, profiles=("llvmpipe", "spec")):
    """Run one case on Mesa and under each profile.

    Returns
    -------
    dict
        ``{'mesa_seconds': float, profile: (compare() figures, seconds) or the
        exception the profile raised, ...}``.
    """
    from pygl_soft.soft.sampler.profiles import sample

    ref, mesa_s = _probe(case)
    f, stored = stored_levels(case.fmt, case.client)
    if not texture_complete(case):
        stored = []  # the GL layer hands an incomplete texture to the sampler as no levels
    out = {"mesa_seconds": mesa_s}
    for p in profiles:
        t0 = time.perf_counter()
        try:
            with np.errstate(all="ignore"):
                got = sample(stored, f, case.state, case.coords, case.lod, target=case.target, profile=p)
        except Exception as exc:  # a crash is a failure of its own; the suite goes on
            out[p] = exc
            continue
        out[p] = (compare(ref, got), time.perf_counter() - t0)
    return out


def run_suite(entries: list, profiles=("llvmpipe", "spec"), progress=None):
    """Run registry entries; returns ``(figures, failures)``.

    ``figures`` is a list of :class:`Figures`, one per (profile, family), in
    registry order; ``failures`` lists ``(case name, text, 'NEW' or 'expected
    failure')`` for every llvmpipe-profile case that is not exact or raised,
    and every case where the spec profile raised (always NEW). A case that
    raises is left out of its profile's figures (``Figures.raised`` counts it).
    """
    figs: dict = {}
    failures = []
    for i, entry in enumerate(entries):
        name, family = entry[0], entry[1]
        res = run_case(build(entry), profiles)
        for p in profiles:
            fg = figs.setdefault((p, family), Figures(family, p))
            if isinstance(res[p], Exception):
                fg.raised += 1
                text = f"{p} profile raised {type(res[p]).__name__}: {res[p]}"
                known = p == "llvmpipe" and name in EXPECTED_FAILURES
                failures.append((name, text, "expected failure" if known else "NEW"))
                continue
            c, secs = res[p]
            fg.cases += 1
            fg.samples += c["samples"]
            fg.exact += c["exact"]
            fg.max_diff = max(fg.max_diff, c["max_diff"])
            fg.sq_sum += c["sq_sum"]
            fg.finite += c["finite"]
            fg.nonfinite += c["nonfinite"]
            fg.soft_seconds += secs
            fg.mesa_seconds += res["mesa_seconds"]
            if c["exact"] != c["samples"]:
                fg.inexact_cases.append(name)
                if p == "llvmpipe":
                    failures.append(_failure(name, c))
            elif p == "llvmpipe" and name in EXPECTED_FAILURES:
                failures.append((name, "exact now: remove it from EXPECTED_FAILURES", "expected failure, now exact"))
        if progress:
            progress(i + 1, len(failures))
    order = {f: k for k, f in enumerate(dict.fromkeys(e[1] for e in entries))}
    out = sorted(figs.values(), key=lambda g: (profiles.index(g.profile), order[g.family]))
    return out, failures


def _failure(name, c):
    share = c["exact"] / c["samples"]
    text = (f"{c['exact']}/{c['samples']} exact ({100 * share:.2f}%), max diff {c['max_diff']:.4g}/255, "
            f"{c['nonfinite']} non-finite mismatches")
    if name in EXPECTED_FAILURES:
        e_share, e_diff, reason = EXPECTED_FAILURES[name]
        worse = share < e_share - 1e-4 or c["max_diff"] > e_diff + 1e-6
        return (name, text + f" (recorded {e_share:.4f}, {e_diff:g}: {reason})",
                "NEW (worse than recorded)" if worse else "expected failure")
    return (name, text, "NEW")
