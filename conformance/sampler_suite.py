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

Feature families (:class:`FeatureCase`: a GLSL expression for
:func:`probe_glsl` and, per profile, the function computing it): depth
sampled as a colour, shadow compare (2D, the other shadow targets, texture()
with quad derivatives), DEPTH_TEXTURE_MODE under swizzles, seamless cube
maps, cube-map implicit LOD, texelFetch (float and integer formats),
textureSize, texel offsets, integer textures, implicit LOD / textureGrad /
shader bias / unit bias on every non-cube target (cube textureGrad and bias
too) and anisotropy. Their data come from the generators and tables of the
feature's test file (tests/test_sampler_shadow.py, test_sampler_cube.py,
test_sampler_fetch.py, test_sampler_lod.py, imported from tests/); the
llvmpipe profile runs the functions those tests call, the spec profile the
matching :mod:`pygl_soft.soft.sampler.spec.entry` function. The builders the
tests share (:func:`shadow_case`, :func:`shadow_implicit_case`,
:func:`fetch_case`, :func:`offset_case`, :func:`integer_case`,
:func:`lod_case`, :func:`aniso_texture`, :func:`nd_case`) are the one
definition of those cases: a test passes its own generator (``rng=``), probes
Mesa with :func:`probe_feature` and calls ``case.soft['llvmpipe']``. Families whose
results are integers (``isampler`` / ``usampler``, textureSize) are compared
as integers (:func:`compare_int`): their names end in ``[int units]`` and their
"max diff" and RMSE columns are in integer units, not 1/255 steps.

The generators shared with tests/test_sampler_probe.py and
tests/test_sampler_formats.py live here (those tests import them); the format
table, GL enums, dtype map and small helpers shared with every sampler test
live in :mod:`conformance.sampler_data`.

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
from dataclasses import dataclass, field

import numpy as np

from .sampler_data import (DTYPE, FORMATS, GL_ALPHA, GL_BLUE, GL_GREEN, GL_ONE, GL_RED, GL_ZERO, mip_sizes, pad4,
                           random_texels, seed_of, stored_texels)

F32 = np.float32

__all__ = ["Case", "FeatureCase", "Figures", "compare_int", "INT_UNITS", "registry", "select", "build", "run_case",
           "run_suite", "compare",
           "texture_complete", "EXPECTED_FAILURES", "FORMATS", "mip_chain", "edge_coords_2d", "quad_coords",
           "lod_states", "client_levels",
           "stored_levels", "make_coords", "rect_coords", "cube_dirs", "special_floats", "seed_of",
           "probe_feature", "nd_case", "shadow_case", "shadow_implicit_case", "fetch_case", "offset_case",
           "integer_case", "lod_case", "aniso_texture"]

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
    dt = DTYPE[typ]
    out = []
    for sizes in mip_sizes(dims):
        shape = tuple(reversed(sizes)) + ((comps,) if comps else ())
        out.append(special_floats(rng, shape) if special and dt == np.float32 else random_texels(rng, dt, shape))
    return out


def stored_levels(name, levels):
    """pygl_soft's stored texels for the same client data (``convert.to_storage``)."""
    from pygl_soft.formats import internal

    ifmt, fmt, typ, comps = FORMATS[name]
    f = internal.lookup(ifmt, fmt, typ)
    return f, stored_texels(f, levels, fmt, typ, comps)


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


#: case name -> (exact share, largest difference in 1/255 steps, reason) under the llvmpipe profile
#: (figures of the full suite run; math.inf: the case raises). Empty: the 14 nan-inf-coords-* cases
#: listed until 2026-12-12 are exact since the float path models x86 minps / maxps, the unordered
#: nearest-weight compare and NaN propagation (tests/test_sampler_nan.py).
EXPECTED_FAILURES: dict[str, tuple[float, float, str]] = {}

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


def nd_case(name, family, fmt, target, dims, state, layers=None, special=False, lods=LODS_ND, rng=None):
    """A format / target case: the case of tests/test_sampler_formats.py ``run_case`` (``rng`` gives the
    data; None: the case name's)."""
    rng = _rng(name) if rng is None else rng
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
            yield name, "formats-2d", (lambda name=name, fmt=fmt, mn=mn, mg=mg, wrap=wrap: nd_case(
                name, "formats-2d", fmt, "2D", (8, 4), _state(mn, mg, wrap, wrap)))
    swz = [(GL_ALPHA, GL_ONE, GL_RED, GL_ZERO), (GL_GREEN, GL_GREEN, GL_BLUE, GL_RED),
           (GL_ZERO, GL_ONE, GL_ALPHA, GL_ALPHA)]
    for fmt in ["RGBA8", "LUMINANCE8_ALPHA8", "ALPHA8", "RGB565", "RGBA32F", "RGBA8_SNORM"]:
        for i, sw in enumerate(swz):
            for wrap in ["REPEAT", "CLAMP_TO_BORDER"]:
                for (mn, mg) in FILTERS[:3]:
                    name = f"{fmt}-swizzle{i}-{wrap}-{mn}"
                    yield name, "swizzle", (lambda name=name, fmt=fmt, mn=mn, mg=mg, wrap=wrap, sw=sw: nd_case(
                        name, "swizzle", fmt, "2D", (8, 4), _state(mn, mg, wrap, wrap, swizzle=[int(v) for v in sw])))


def _target_cases():
    tfmts = ["RGBA8", "RGB565", "SRGB8_ALPHA8", "RGBA32F"]
    for target, dims, layers in [("1D", (16,), None), ("3D", (8, 4, 4), None), ("2D_ARRAY", (8, 4), 3),
                                 ("1D_ARRAY", (16,), 4)]:
        fam = f"target-{target}"
        for fmt, (mn, mg), wrap in itertools.product(tfmts, FILTERS, WRAPS):
            name = f"{fmt}-{target}-{mn}-{mg}-{wrap}"
            yield name, fam, (lambda name=name, fam=fam, fmt=fmt, target=target, dims=dims, layers=layers, mn=mn,
                              mg=mg, wrap=wrap: nd_case(name, fam, fmt, target, dims,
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


def _chain16_case(name, family, state):
    """A 16x16 RGBA8 chain sampled at edge coordinates and :data:`LODS_2D` under ``state``."""
    rng = _rng(name)
    coords = edge_coords_2d(rng, 16, 16, 256)[:512]
    lod = rng.choice(LODS_2D, len(coords)).astype(F32)
    return Case(name, family, "RGBA8", "2D", mip_chain(rng, 16, 16), state, coords, lod)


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
            st = _state(mn, "NEAREST", "REPEAT", "REPEAT", min_lod=lo, max_lod=hi)
            yield name, F + "min-lod-gt-max-lod", (lambda name=name, st=st: _chain16_case(
                name, F + "min-lod-gt-max-lod", st))
    # BASE_LEVEL > MAX_LEVEL
    for base, top in ((2, 1), (4, 0), (3, 2)):
        for mn in ("NEAREST", "LINEAR", "NEAREST_MIPMAP_NEAREST", "LINEAR_MIPMAP_LINEAR"):
            name = f"base-level{base}-gt-max-level{top}-{mn}"
            st = _state(mn, "LINEAR", "REPEAT", "REPEAT", base_level=base, max_level=top)
            yield name, F + "base-level-gt-max-level", (lambda name=name, st=st: _chain16_case(
                name, F + "base-level-gt-max-level", st))
    # 1x1 textures
    for fmt in ("RGBA8", "RGBA32F", "SRGB8_ALPHA8"):
        for (mn, mg), wrap in itertools.product(FILTERS, WRAPS):
            name = f"1x1-{fmt}-{mn}-{mg}-{wrap}"
            yield name, F + "1x1-texture", (lambda name=name, fmt=fmt, mn=mn, mg=mg, wrap=wrap: nd_case(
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
            yield name, F + "float-specials-linear", (lambda name=name, fmt=fmt, mn=mn, mg=mg, wrap=wrap: nd_case(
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


# ---------------------------------------------------------------- feature families (issue 3)
# Depth / shadow, cube maps (seamless, implicit LOD), texelFetch, integer textures,
# textureSize, texel offsets, LOD for every target (implicit, textureGrad, shader bias,
# unit bias) and anisotropy. Each case is built from the generators of the feature's
# test file (tests/test_sampler_shadow.py, test_sampler_cube.py, test_sampler_fetch.py,
# test_sampler_lod.py, imported as the tests import each other) and runs the llvmpipe
# profile through the same functions those tests call; the public builders below are
# what those tests build their cases with.

def _tests(name):
    """A module of tests/ (the feature tests' generators), imported as pytest imports it."""
    import importlib
    import os
    import sys

    d = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tests")
    if d not in sys.path:
        sys.path.insert(0, d)
    return importlib.import_module(name)


@dataclass
class FeatureCase:
    """A case given by its GLSL expression and, per profile, the function computing it.

    ``client``, ``state``, ``inputs``, ``expr`` and ``probe_kw`` go to
    :func:`conformance.probe.probe_glsl`; ``soft[profile]()`` returns pygl_soft's
    (N, 4) result under that profile. ``integer``: the results are int32 / uint32,
    compared as integers (:func:`compare_int`).
    """

    name: str
    family: str
    client: list
    state: dict
    inputs: list
    expr: str
    probe_kw: dict
    soft: dict
    integer: bool = False

    @property
    def samples(self) -> int:
        return int(len(self.inputs[0]))


#: the unit of the figures of integer families (they say so in their family name)
INT_UNITS = " [int units]"
_SOFT_KEYS = ("min_filter", "mag_filter", "wrap_s", "wrap_t", "wrap_r", "border_color", "min_lod", "max_lod",
              "lod_bias", "base_level", "max_level", "swizzle")


def _soft_params(state):
    return {k: v for k, v in state.items() if k in _SOFT_KEYS}


def _groups(n):
    from pygl_soft.soft.sampler.sample2d import fragment_groups

    return fragment_groups(np.arange(n))


def _spec():
    from pygl_soft.soft.sampler import spec

    return spec.entry


def _rng(name):
    """The generator a case named ``name`` draws its data from."""
    return np.random.default_rng(seed_of(name))


def probe_feature(case: FeatureCase, timing=False):
    """Mesa's result of a :class:`FeatureCase` (:func:`conformance.probe.probe_glsl`; ``timing``: with seconds)."""
    from .probe import probe_glsl

    return probe_glsl(case.client, case.state, case.inputs, case.expr, timing=timing, **case.probe_kw)


# ------------------------------------------------ depth / shadow (tests/test_sampler_shadow.py)
def shadow_case(case_name, family, name, target, state, rng, *, func=None, form="lod", n=512, swizzle=None,
                depth_mode=None, mip=True, seamless=False):
    """Depth sampled as a colour or compared: the case of tests/test_sampler_shadow.py ``run_case``.

    ``func`` None samples the depth as a colour, else COMPARE_REF_TO_TEXTURE
    with that function (the shadow result in all four channels); ``form``
    'lod' is textureLod where GLSL has it, 'implicit' texture() constant over
    each 2x2 quad. ``rng`` gives the data.
    """
    from pygl_soft.soft.sampler import shadow
    from pygl_soft.soft.sampler.implicit import expand_quads
    from pygl_soft.soft.sampler.sample_nd import sample_nd

    TS = _tests("test_sampler_shadow")
    TS._pyopengl_types()
    d, layered, stype, cexpr, has_lod = TS.TARGETS[target]
    dims, layers = TS.SIZES[target]
    if target == "RECT":
        mip, form = False, "implicit"
    if not has_lod and func is not None:
        form = "implicit"
    cl = TS.client_levels(rng, name, dims, layers, levels=mip)
    f, st = TS.stored_levels(name, cl)
    ifmt, fmt, typ, _ = TS.FORMATS[name]
    if form == "implicit":
        q = TS.make_coords(rng, target, n // 4)
        rows = n // 256
        coords = np.stack([expand_quads(q[:, k].reshape(rows // 2, 128)) for k in range(q.shape[1])], 1)
        refs = expand_quads(TS.make_refs(rng, f, st, n // 4).reshape(rows // 2, 128)).astype(F32)
        lod = np.full(n, F32(-1))
    else:
        coords = TS.make_coords(rng, target, n)
        refs = TS.make_refs(rng, f, st, n)
        lod = rng.choice(TS.LODS, n).astype(F32)
    inp = pad4(coords)
    inp[:, 3] = refs
    lodin = pad4(lod)
    mst = dict(state)
    if swizzle is not None:
        mst["swizzle"] = [int(v) for v in swizzle]
    if depth_mode is not None:
        mst["depth_mode"] = depth_mode
    skw = None
    if func is None:
        ckey = {"1D": "c.x", "RECT": "c.xy", "CUBE": "c.xyz", "2D_ARRAY": "c.xyz"}.get(target, "c.xy")
        expr = f"texture(tex, {ckey})" if form == "implicit" else f"textureLod(tex, {ckey}, c1.x)"
    else:
        mst.update(compare_mode="COMPARE_REF_TO_TEXTURE", compare_func=func)
        expr = (f"vec4(texture(tex, {cexpr}))" if form == "implicit" else f"vec4(textureLod(tex, {cexpr}, c1.x))")
        skw = stype
    params = _soft_params(state)
    if swizzle is not None:
        params["swizzle"] = [int(v) for v in swizzle]
    cmp = None if func is None else (shadow.COMPARE_FUNCS[func], refs)
    coords = coords.astype(F32)

    def shadow_r(got):
        return np.repeat(got[:, :1], 4, axis=1) if func is not None else got

    def ll():
        return shadow_r(sample_nd(st, f, params, coords, lod, target=target, groups=_groups(n), compare=cmp,
                                  depth_mode=depth_mode, seamless=seamless))

    def sp():
        E = _spec()
        if form == "implicit":
            got = E.sample_implicit(st, f, params, coords, 256, target, compare=cmp, depth_mode=depth_mode,
                                    seamless=seamless)
        else:
            got = E.sample(st, f, params, coords, lod, target, compare=cmp, depth_mode=depth_mode, seamless=seamless)
        return shadow_r(got)

    return FeatureCase(case_name, family, cl, mst, [inp, lodin], expr,
                       dict(target=target, sampler_type=skw, internalformat=ifmt, format=fmt, type=typ,
                            seamless=seamless), {"llvmpipe": ll, "spec": sp})


def shadow_implicit_case(case_name, family, name, target, state, rng, func, n=512):
    """texture() on shadow samplers with real quad derivatives: the case of tests/test_sampler_shadow.py
    ``implicit_case`` (``rng`` gives the data)."""
    from pygl_soft.soft.sampler import cube, derivs, shadow
    from pygl_soft.soft.sampler.sample_nd import sample_nd
    from pygl_soft.soft.sampler.state import SamplerParams

    TS = _tests("test_sampler_shadow")
    TS._pyopengl_types()
    d, layered, stype, cexpr, _ = TS.TARGETS[target]
    dims, layers = TS.SIZES[target]
    cl = TS.client_levels(rng, name, dims, layers)
    f, st = TS.stored_levels(name, cl)
    ifmt, fmt, typ, _ = TS.FORMATS[name]
    rows = n // 256
    base = TS.make_coords(rng, target, n // 4)
    if target == "CUBE":
        d = 3
    scale = (2.0 ** rng.uniform(-4, 4, (n // 4, d)) / np.array(dims[:1] * d if target == "CUBE" else dims, F32)
             * rng.choice([-1, 1], (n // 4, d)))
    dx = np.where(rng.random((n // 4, 1)) < 0.5, scale, scale * rng.uniform(-1, 1, (n // 4, d))).astype(F32)
    dy = (scale[:, ::-1] if d >= 2 else scale * F32(0.5)).astype(F32)
    g = np.zeros((rows, 256, base.shape[1]), F32)
    bq = base.reshape(rows // 2, 128, -1)
    for oy in (0, 1):
        for ox in (0, 1):
            v = bq.copy()
            v[..., :d] = (bq[..., :d] + (ox * dx + oy * dy).reshape(rows // 2, 128, d)).astype(F32)
            g[oy::2, ox::2] = v
    coords = g.reshape(n, -1)
    refs = TS.make_refs(rng, f, st, n)
    inp = pad4(coords)
    inp[:, 3] = refs
    mst = dict(state, compare_mode="COMPARE_REF_TO_TEXTURE", compare_func=func)
    cmp = (shadow.COMPARE_FUNCS[func], refs)

    def ll():
        p = SamplerParams.from_dict({k: v for k, v in state.items() if k not in ("wrap_r",)})
        if target == "CUBE":
            with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
                sel = cube.implicit_selection(coords, p, len(st), st[0].shape[1], 256, None, None, None)
        else:
            ddx, ddy = derivs.quad_derivatives(coords[:, :d])
            size = [max(1, s >> p.base_level) for s in dims]
            rho, squared = derivs.compute_rho(ddx, ddy, size, d, explicit=False)
            sel = derivs.select_lod(rho, squared, p, len(st))
        got = sample_nd(st, f, state, coords, 0.0, target=target, groups=_groups(n), compare=cmp, sel=sel,
                        cube_derivs=target == "CUBE")
        return np.repeat(got[:, :1], 4, axis=1)

    def sp():
        got = _spec().sample_implicit(st, f, _soft_params(state), coords, 256, target, compare=cmp)
        return np.repeat(got[:, :1], 4, axis=1)

    return FeatureCase(case_name, family, cl, mst, [inp], f"vec4(texture(tex, {cexpr}))",
                       dict(target=target, sampler_type=stype, internalformat=ifmt, format=fmt, type=typ),
                       {"llvmpipe": ll, "spec": sp})


def _depth_cases():
    TS = _tests("test_sampler_shadow")

    def st(mn, mg, wrap, border):
        return dict(min_filter=mn, mag_filter=mg, wrap_s=wrap, wrap_t=wrap, wrap_r=wrap, border_color=border)
    # depth sampled as a colour: every format x filter pair, wraps rotated (test_depth_as_colour)
    for name in TS.FORMATS:
        for i, (mn, mg) in enumerate(TS.FILTERS):
            wrap = TS.WRAPS[i % 5]
            cn = f"depth-colour-{name}-{mn}-{mg}-{wrap}"
            yield cn, "depth-as-colour", (lambda cn=cn, name=name, s=st(mn, mg, wrap, TS.BORDERS[i % 3]): shadow_case(
                cn, "depth-as-colour", name, "2D", s, _rng(cn)))
    # 2D compare: every format x function, filters / wraps / borders rotated (test_compare_2d)
    for name in TS.FORMATS:
        for j, func in enumerate(TS.FUNCS):
            for i in (j % 8, (j + 3) % 8):
                mn, mg = TS.FILTERS[i]
                wrap = TS.WRAPS[(i + j) % 5]
                cn = f"shadow-{name}-{func}-{mn}-{mg}-{wrap}"
                s = st(mn, mg, wrap, TS.BORDERS[(i + j) % 3])
                yield cn, "shadow-compare", (lambda cn=cn, name=name, func=func, s=s:
                                             shadow_case(cn, "shadow-compare", name, "2D", s, _rng(cn), func=func))
    # the other shadow targets (test_compare_targets)
    for target in ("1D", "RECT", "CUBE", "1D_ARRAY", "2D_ARRAY"):
        t = list(TS.TARGETS).index(target)
        filters, wraps = ((TS.FILTERS[:2] + TS.FILTERS[6:], TS.WRAPS[1:2] + TS.WRAPS[3:]) if target == "RECT"
                          else (TS.FILTERS, TS.WRAPS))
        for name in TS.FORMATS:
            for k in range(2):
                func = TS.FUNCS[(2 * k + t + len(name)) % 8]
                mn, mg = filters[(k + t) % len(filters)]
                wrap = wraps[(k + 2 * t) % len(wraps)]
                cn = f"shadow-{target}-{name}-{func}-{mn}-{mg}-{wrap}"
                yield cn, "shadow-compare-targets", (
                    lambda cn=cn, name=name, target=target, func=func, s=st(mn, mg, wrap, TS.BORDERS[k % 3]):
                    shadow_case(cn, "shadow-compare-targets", name, target, s, _rng(cn), func=func))
    # seamless shadow cubes (test_compare_cube_seamless)
    for name in ("DEPTH_COMPONENT24", "DEPTH_COMPONENT32F"):
        for (mn, mg), func in zip([("LINEAR", "LINEAR"), ("LINEAR_MIPMAP_LINEAR", "LINEAR"), ("NEAREST", "LINEAR")],
                                  ("LEQUAL", "GREATER", "NOTEQUAL")):
            cn = f"shadow-cube-seamless-{name}-{func}-{mn}-{mg}"
            s = st(mn, mg, "REPEAT", TS.BORDERS[0])
            yield cn, "shadow-compare-targets", (lambda cn=cn, name=name, func=func, s=s:
                                                 shadow_case(cn, "shadow-compare-targets", name, "CUBE", s,
                                                              _rng(cn), func=func, n=1024, seamless=True))
    # texture() on shadow samplers with quad derivatives (test_compare_implicit_lod)
    for target in ("1D", "2D", "1D_ARRAY", "2D_ARRAY", "CUBE"):
        for name in ("DEPTH_COMPONENT24", "DEPTH_COMPONENT32F"):
            for (mn, mg), func in zip(TS.FILTERS[2:6], ("LEQUAL", "GREATER", "NOTEQUAL", "LESS")):
                wrap = "CLAMP_TO_BORDER" if mn.startswith("LINEAR") else "REPEAT"
                cn = f"shadow-implicit-{target}-{name}-{func}-{mn}-{mg}"
                yield cn, "shadow-compare-implicit-lod", (
                    lambda cn=cn, target=target, name=name, func=func, s=st(mn, mg, wrap, TS.BORDERS[0]):
                    shadow_implicit_case(cn, "shadow-compare-implicit-lod", name, target, s, _rng(cn), func))
    # DEPTH_TEXTURE_MODE under TEXTURE_SWIZZLE, plain and compared (test_depth_mode_swizzle)
    for mode in (None, "LUMINANCE", "INTENSITY", "ALPHA", "RED"):
        for name in ("DEPTH_COMPONENT16", "DEPTH32F_STENCIL8"):
            for i, sw in enumerate(TS.SWIZZLES):
                for func in (None, "LEQUAL"):
                    cn = f"depth-mode-{mode}-{name}-swizzle{i}-{func}"
                    yield cn, "depth-texture-mode", (
                        lambda cn=cn, name=name, func=func, sw=sw, mode=mode: shadow_case(
                            cn, "depth-texture-mode", name, "2D",
                            st("LINEAR_MIPMAP_LINEAR", "LINEAR", "CLAMP_TO_BORDER", TS.BORDERS[1]), _rng(cn),
                            func=func, swizzle=sw, depth_mode=mode))


# ------------------------------------------------ cube maps (tests/test_sampler_cube.py)
def _cube_lod_case(cn, family, name, state, seamless):
    """test_seamless_filters: textureLod on a cube, an 8-4-2-1 chain, LODs at the switch points."""
    from pygl_soft.soft.sampler.sample_nd import sample_nd

    TC = _tests("test_sampler_cube")
    rng = np.random.default_rng(seed_of(cn))
    cl = TC.cube_client(rng, name)
    coords = TC.mixed_dirs(rng)
    lod = rng.choice(TC.LODS, len(coords)).astype(F32)
    f, st = TC.stored(name, cl)
    ifmt, fmt, typ, _ = TC.FORMATS[name]
    inp = pad4(coords)
    inp[:, 3] = lod
    n = len(coords)
    return FeatureCase(cn, family, cl, state, [inp], "textureLod(tex, c.xyz, c.w)",
                       dict(target="CUBE", internalformat=ifmt, format=fmt, type=typ, seamless=seamless),
                       {"llvmpipe": lambda: sample_nd(st, f, state, coords, lod, target="CUBE", groups=_groups(n),
                                                      seamless=seamless),
                        "spec": lambda: _spec().sample(st, f, state, coords, lod, "CUBE", seamless=seamless)})


def _cube_implicit_case(cn, family, name, state, seamless, mode, rows=8):
    """test_implicit_lod / test_texture_grad / test_implicit_shader_bias on cubes."""
    from pygl_soft.soft.sampler.cube import sample_cube_implicit

    TC = _tests("test_sampler_cube")
    rng = np.random.default_rng(seed_of(cn))
    ifmt, fmt, typ, _ = TC.FORMATS[name]
    kw, skw = {}, {}
    if mode == "grad":
        n = rows * 256
        dirs = rng.uniform(-1, 1, (n, 3)).astype(F32)
        sc = (10.0 ** rng.uniform(-4, 0, (n, 1))).astype(F32)
        g = ((rng.standard_normal((n, 3)) * sc).astype(F32), (rng.standard_normal((n, 3)) * sc).astype(F32))
        inputs = [pad4(dirs), pad4(g[0]), pad4(g[1])]
        expr = "textureGrad(tex, c.xyz, c1.xyz, c2.xyz)"
        kw = dict(ddx=g[0], ddy=g[1])
    else:
        dirs = TC.quad_dirs(rng, rows)
        inputs = [pad4(dirs)]
        expr = "texture(tex, c.xyz)"
        if mode == "bias":
            bias = rng.choice(np.array([-2, -0.5, 0, 0.25, 1, 3, 17, -17], F32), len(dirs))
            inputs[0][:, 3] = bias
            expr = "texture(tex, c.xyz, c.w)"
            kw = skw = dict(bias=bias)
    cl = TC.cube_client(rng, name, (16, 8, 4, 2, 1))
    f, st = TC.stored(name, cl)

    def sp():
        E = _spec()
        if mode == "grad":
            return E.sample_grad(st, f, state, dirs, kw["ddx"], kw["ddy"], "CUBE", seamless=seamless)
        return E.sample_implicit(st, f, state, dirs, 256, "CUBE", seamless=seamless, **skw)

    return FeatureCase(cn, family, cl, state, inputs, expr,
                       dict(target="CUBE", internalformat=ifmt, format=fmt, type=typ, seamless=seamless),
                       {"llvmpipe": lambda: sample_cube_implicit(st, f, state, dirs, seamless=seamless, **kw),
                        "spec": sp})


def _cube_cases():
    TC = _tests("test_sampler_cube")
    for name in ["RGBA8", "RGBA32F", "RGB565", "SRGB8_ALPHA8", "RGBA16F", "RGBA8_SNORM", "R8", "LUMINANCE8_ALPHA8",
                 "ALPHA8", "RGB8", "RGBA16"]:
        filters = TC.FILTERS if name in ("RGBA8", "RGBA32F") else TC.FILTERS[:3] + TC.FILTERS[6:7]
        for mn, mg in filters:
            wrap = TC.WRAPS[seed_of(name, mn, mg) % len(TC.WRAPS)]
            state = dict(min_filter=mn, mag_filter=mg, wrap_s=wrap, wrap_t=wrap, border_color=(0.25, 1.5, -1.0, 0.7))
            cn = f"cube-seamless-{name}-{mn}-{mg}-{wrap}"
            yield cn, "cube-seamless", (lambda cn=cn, name=name, state=state: _cube_lod_case(
                cn, "cube-seamless", name, state, True))
    for name in ("RGBA8", "RGBA32F"):
        for seamless in (False, True):
            for mn, mg in TC.FILTERS:
                cn = f"cube-implicit-{name}-{'seamless' if seamless else 'plain'}-{mn}-{mg}"
                st = dict(min_filter=mn, mag_filter=mg)
                yield cn, "cube-implicit-lod", (lambda cn=cn, name=name, s=seamless, st=st:
                                                _cube_implicit_case(cn, "cube-implicit-lod", name, st, s, "implicit"))
    for i, extra in enumerate([dict(lod_bias=1.25), dict(min_lod=1.5), dict(max_lod=1.25), dict(base_level=1),
                               dict(min_lod=2.0, max_lod=2.0), dict(min_lod=2.5, max_lod=-1.0)]):
        for mn, mg in [("LINEAR_MIPMAP_LINEAR", "LINEAR"), ("NEAREST_MIPMAP_NEAREST", "LINEAR")]:
            cn = f"cube-implicit-state{i}-{mn}-{mg}"
            st = dict(extra, min_filter=mn, mag_filter=mg)
            yield cn, "cube-implicit-lod", (lambda cn=cn, st=st: _cube_implicit_case(
                cn, "cube-implicit-lod", "RGBA32F", st, True, "implicit", rows=4))


# ------------------------------------------------ texelFetch, integer textures, textureSize, offsets
def fetch_case(cn, family, target, ifmt, spec_, comps, dims, n_levels, layers, state, out="vec4", offsets=None,
               rng=None):
    """texelFetch (+Offset): the case of tests/test_sampler_fetch.py ``run_fetch`` (``rng`` gives the data;
    None: the case name's)."""
    from pygl_soft.soft.sampler.fetch import texel_fetch

    TF = _tests("test_sampler_fetch")
    rng = _rng(cn) if rng is None else rng
    cl, st, f = TF.make_levels(rng, ifmt, spec_, comps, dims, n_levels, layers)
    cexpr, d, layered = TF.FETCH_EXPR[target]
    inp = TF.fetch_inputs(rng, list(dims) + ([layers] if layered else []), n_levels + 1,
                          base=state.get("base_level", 0), layered=layered)
    lod = "" if target == "RECT" else ", int(c.w)"
    if offsets is None:
        expr = f"texelFetch(tex, {cexpr}{lod})"
    else:
        ot = "int" if d == 1 else f"ivec{d}"
        expr = f"texelFetchOffset(tex, {cexpr}{lod}, {ot}({', '.join(map(str, offsets))}))"
    ncoord = d + layered
    kw = dict(target=target, base_level=state.get("base_level", 0), max_level=state.get("max_level", len(cl) - 1),
              offsets=offsets, swizzle=state.get("swizzle"))
    ic, il = inp[:, :ncoord].astype(np.int64), inp[:, 3].astype(np.int64)
    return FeatureCase(cn, family, cl, state, [inp], expr,
                       dict(target=target, sampler_type=TF._PREFIX[out] + TF._SAMPLER[target], internalformat=ifmt,
                            format=spec_[0], type=spec_[1], out=out),
                       {"llvmpipe": lambda: texel_fetch(st, f, ic, il, **kw),
                        "spec": lambda: _spec().texel_fetch(st, f, ic, il, **kw)}, integer=out != "vec4")


def _size_case(cn, family, target, dims, layers, state):
    """tests/test_sampler_fetch.py ``test_texture_size``: LODs -100..100, uniform per SIMD vector."""
    from pygl_soft.soft.sampler.fetch import texture_size

    TF = _tests("test_sampler_fetch")
    rng = np.random.default_rng(seed_of("size", target, dims))
    levels = TF._size_levels(rng, target, dims, layers)
    lods = np.zeros(512, np.int64)
    per = np.repeat(TF.SIZE_LODS, 4)
    lods[: per.size] = per
    lods[256: 256 + per.size] = per
    inp = np.zeros((512, 4), F32)
    inp[:, 3] = lods
    kw = dict(target=target, base_level=state.get("base_level", 0), max_level=state.get("max_level", len(levels) - 1))

    def full(fn):
        def run():
            got = fn(levels, lods, **kw)
            out = np.zeros((512, 4), np.int32)
            out[:, :got.shape[1]] = got
            return out
        return run
    return FeatureCase(cn, family, levels, state, [inp], TF.SIZE_EXPR[target], dict(target=target, out="ivec4"),
                       {"llvmpipe": full(texture_size), "spec": full(lambda *a, **k: _spec().texture_size(*a, **k))},
                       integer=True)


def _offset_coords(rng, target, dims, layers):
    """tests/test_sampler_fetch.py ``offset_coords`` (unnormalised on RECT), a random layer column on arrays."""
    coords = _tests("test_sampler_fetch").offset_coords(rng, dims)  # looked up per call: a test swaps it
    if target == "RECT":
        coords = coords * np.array(dims, F32)
    if layers is not None:
        lay = rng.choice(np.array([-1, 0, 0.5, 1.5, 2, 7], F32), len(coords))
        coords = np.concatenate([coords, lay[:, None]], 1)
    return coords


def offset_case(cn, family, target, name, dims, layers, state, offsets, implicit=False, rng=None):
    """textureLodOffset / textureOffset: the case of tests/test_sampler_fetch.py ``run_offset`` (``rng``
    gives the data; None: the case name's)."""
    from pygl_soft.soft.sampler.sample_nd import sample_nd

    TF = _tests("test_sampler_fetch")
    rng = _rng(cn) if rng is None else rng
    ifmt, spec_, comps = TF.float_spec(name)
    n_levels = 1 if target == "RECT" else 20
    cl, st, f = TF.make_levels(rng, ifmt, spec_, comps, dims, n_levels, layers)
    d = len(dims)
    coords = _offset_coords(rng, target, dims, layers).astype(F32)
    lod = rng.choice(TF.LODS, len(coords)).astype(F32)
    inp = pad4(coords)
    inp[:, 3] = lod
    offs = offsets[:d]
    ot = "int" if d == 1 else f"ivec{d}"
    ostr = f"{ot}({', '.join(map(str, offs))})"
    if target == "RECT" or implicit:
        expr = f"textureOffset(tex, {TF.LOD_EXPR[target]}, {ostr})"
        lod = np.zeros(len(coords), F32)
    else:
        expr = f"textureLodOffset(tex, {TF.LOD_EXPR[target]}, c.w, {ostr})"
    n = len(coords)
    return FeatureCase(cn, family, cl, state, [inp], expr,
                       dict(target=target, internalformat=ifmt, format=spec_[0], type=spec_[1]),
                       {"llvmpipe": lambda: sample_nd(st, f, state, coords, lod, target=target, groups=_groups(n),
                                                      offsets=offs),
                        "spec": lambda: _spec().sample(st, f, state, coords, lod, target, offsets=offs)})


def integer_case(cn, family, target, ienum, dims, layers, state, offsets=None, lod_expr=True, rng=None):
    """texture / textureLod (+Offset) on integer textures: the case of tests/test_sampler_fetch.py
    ``run_integer`` (``rng`` gives the data; None: the case name's)."""
    from pygl_soft.formats import internal
    from pygl_soft.soft.sampler.sample_nd import sample_nd

    TF = _tests("test_sampler_fetch")
    rng = _rng(cn) if rng is None else rng
    ifmt, spec_, comps = TF.int_spec(ienum)
    f = internal.lookup(ienum)
    out = "ivec4" if f.kind == "int" else "uvec4"
    n_levels = 1 if (target == "RECT" or not lod_expr) else 20
    if target == "CUBE":
        S = dims[0]
        cl = [np.stack([TF.random_client(rng, spec_, (S >> k, S >> k), comps) for _ in range(6)]) for k in range(4)]
        st = stored_texels(f, cl, spec_[0], spec_[1], comps)
        coords = rng.uniform(-1, 1, (384, 3)).astype(F32)
    else:
        cl, st, f = TF.make_levels(rng, ifmt, spec_, comps, dims, n_levels, layers)
        coords = _offset_coords(rng, target, dims, layers)
    coords = coords.astype(F32)
    lod = rng.choice(TF.LODS, len(coords)).astype(F32)
    inp = pad4(coords)
    inp[:, 3] = lod
    d = len(dims)
    ostr = "" if offsets is None else f", {'int' if d == 1 else f'ivec{d}'}({', '.join(map(str, offsets[:d]))})"
    fn = "texture" if (target == "RECT" or not lod_expr) else "textureLod"
    fn += "Offset" if offsets is not None else ""
    lodarg = "" if fn.startswith("textureOffset") or fn == "texture" else ", c.w"
    expr = f"{fn}(tex, {TF.LOD_EXPR.get(target, 'c.xyz')}{lodarg}{ostr})"
    if not lod_expr or target == "RECT":
        lod = np.zeros(len(coords), F32)
    offs = None if offsets is None else offsets[:d]
    n = len(coords)
    sp_params = _soft_params(state)
    return FeatureCase(cn, family, cl, state, [inp], expr,
                       dict(target=target, sampler_type=TF._PREFIX[out] + TF._SAMPLER.get(target, "samplerCube"),
                            internalformat=ifmt, format=spec_[0], type=spec_[1], out=out),
                       {"llvmpipe": lambda: sample_nd(st, f, state, coords, lod, target=target, groups=_groups(n),
                                                      offsets=offs),
                        "spec": lambda: _spec().sample_integer(st, f, sp_params, coords, lod, target, offsets=offs,
                                                               border_color_i=state.get("border_color_i"))},
                       integer=True)


def _fetch_cases():
    TF = _tests("test_sampler_fetch")
    from pygl_soft.formats import internal

    FI = "texel-fetch-integer" + INT_UNITS
    for name in TF.FLOAT_FORMATS:
        ifmt, spec_, comps = TF.float_spec(name)
        for i, state in enumerate(TF.LEVEL_STATES):
            cn = f"fetch-{name}-2D-{i}"
            yield cn, "texel-fetch", (lambda cn=cn, a=(ifmt, spec_, comps), state=state: fetch_case(
                cn, "texel-fetch", "2D", *a, (8, 4), 4, None, state))
    for k, ifmt in enumerate(TF.INT_FORMATS):
        f = internal.lookup(ifmt)
        state = TF.LEVEL_STATES[k % 4]
        cn = f"fetch-{f.pipe}-2D-{k % 4}"
        yield cn, FI, (lambda cn=cn, ifmt=ifmt, state=state, out="ivec4" if f.kind == "int" else "uvec4": fetch_case(
            cn, FI, "2D", *TF.int_spec(ifmt), (8, 4), 4, None, state, out=out))
    for target, dims, layers in TF.TARGETS:
        n_levels = 1 if target == "RECT" else 4
        d = TF.FETCH_EXPR[target][1]
        for name, ienum in TF.TARGET_FORMATS:
            for offsets in [None, (-8, 7, 3)[:d], (1, -1, -2)[:d]]:
                for base in ([0] if target == "RECT" or offsets is not None else [0, 1]):
                    state = dict(TF.NEAREST, base_level=base) if base else dict(TF.NEAREST)
                    cn = f"fetch-{name}-{target}-off{offsets}-base{base}"
                    *a, out = TF.format_spec(name, ienum)
                    fam = "texel-fetch" if ienum is None else FI
                    yield cn, fam, (lambda cn=cn, fam=fam, target=target, a=a, dims=dims, nl=n_levels, layers=layers,
                                    state=state, out=out, offsets=offsets: fetch_case(
                                        cn, fam, target, *a, dims, nl, layers, state, out=out, offsets=offsets))
    for i, sw in enumerate(TF.SWIZZLES):
        for name, ienum in [("RGBA8", None), ("LUMINANCE8_ALPHA8", None), ("RGB565", None), ("RGBA8UI", 0x8D7C),
                            ("RG16I", 0x8239), ("LUMINANCE32UI", 0x8D74)]:
            *a, out = TF.format_spec(name, ienum)
            fam = "texel-fetch" if ienum is None else FI
            cn = f"fetch-{name}-swizzle{i}"
            yield cn, fam, (lambda cn=cn, fam=fam, a=a, out=out, st=dict(TF.NEAREST, swizzle=[int(v) for v in sw]):
                            fetch_case(cn, fam, "2D", *a, (8, 4), 3, None, st, out=out))
    # textureSize
    FS = "texture-size" + INT_UNITS
    for target, dims, layers in TF.SIZE_CASES:
        states = [dict(TF.NEAREST)] if target == "RECT" else \
            [dict(TF.NEAREST), dict(TF.NEAREST, base_level=1), dict(TF.NEAREST, base_level=2),
             dict(min_filter="NEAREST_MIPMAP_NEAREST", mag_filter="NEAREST", base_level=1, max_level=2),
             dict(TF.NEAREST, max_level=0)]
        for i, state in enumerate(states):
            if max(dims) == 1 and state.get("base_level", 0) >= 1:
                continue  # a 1x1 texture has one level
            cn = f"size-{target}-{'x'.join(map(str, dims))}-{i}"
            yield cn, FS, (lambda cn=cn, t=target, dims=dims, layers=layers, state=state: _size_case(
                cn, FS, t, dims, layers, state))
    # texel offsets: textureLodOffset per target, formats, rectangles, textureOffset
    for target, dims, layers in TF.OFFSET_TARGETS:
        for name in ("RGBA8", "RGBA32F"):
            for i, (mn, mg) in enumerate(TF.OFF_FILTERS):
                wrap = TF.WRAPS[(i + len(dims) + len(name)) % 5]
                offs = TF.OFFSET_SETS[i % 3]
                state = dict(min_filter=mn, mag_filter=mg, wrap_s=wrap, wrap_t=wrap, wrap_r=wrap,
                             border_color=TF.BORDER)
                cn = f"offset-{name}-{target}{'x'.join(map(str, dims))}-{mn}-{mg}-{wrap}-{offs}"
                yield cn, "texture-offset", (lambda cn=cn, t=target, name=name, dims=dims, layers=layers, st=state,
                                             offs=offs: offset_case(cn, "texture-offset", t, name, dims, layers, st,
                                                                     offs))
    for name in ["RGB565", "SRGB8_ALPHA8", "RGBA16F", "LUMINANCE8_ALPHA8"]:
        for i, (mn, mg) in enumerate(TF.OFF_FILTERS):
            wrap = TF.WRAPS[(i + len(name)) % 5]
            state = dict(min_filter=mn, mag_filter=mg, wrap_s=wrap, wrap_t=wrap, border_color=TF.BORDER)
            cn = f"offset-{name}-2D-{mn}-{mg}-{wrap}"
            yield cn, "texture-offset", (lambda cn=cn, name=name, st=state, offs=TF.OFFSET_SETS[i % 3]: offset_case(
                cn, "texture-offset", "2D", name, (8, 4), None, st, offs))
    for name in ("RGBA8", "RGBA32F"):
        for flt in ("NEAREST", "LINEAR"):
            for wrap in ("CLAMP_TO_EDGE", "CLAMP", "CLAMP_TO_BORDER"):
                state = dict(min_filter=flt, mag_filter=flt, wrap_s=wrap, wrap_t=wrap, border_color=TF.BORDER)
                cn = f"offset-{name}-RECT-{flt}-{wrap}"
                yield cn, "texture-offset", (lambda cn=cn, name=name, st=state: offset_case(
                    cn, "texture-offset", "RECT", name, (7, 5), None, st, TF.OFFSET_SETS[1]))
            for target, dims, layers in [("2D", (5, 3), None), ("2D_ARRAY", (8, 4), 3)]:
                for wrap in ("REPEAT", "MIRRORED_REPEAT"):
                    state = dict(min_filter=flt, mag_filter=flt, wrap_s=wrap, wrap_t=wrap, wrap_r=wrap,
                                 border_color=TF.BORDER)
                    cn = f"offset-{name}-{target}-textureOffset-{flt}-{wrap}"
                    yield cn, "texture-offset", (lambda cn=cn, name=name, t=target, dims=dims, layers=layers, st=state:
                                                 offset_case(cn, "texture-offset", t, name, dims, layers, st,
                                                              TF.OFFSET_SETS[0], implicit=True))
    # integer textures: texture / textureLod (+Offset), every wrap, integer borders
    FN = "integer-textures" + INT_UNITS
    formats = [0x8D7C, 0x8D88, 0x8236, 0x8D7D]  # RGBA8UI, RGBA16I, R32UI, RGB8UI
    for target, dims, layers in TF.INT_TARGETS:
        wraps = ["CLAMP_TO_EDGE", "CLAMP", "CLAMP_TO_BORDER"] if target == "RECT" else TF.WRAPS
        for mn in (["NEAREST"] if target == "RECT" else ["NEAREST", "NEAREST_MIPMAP_NEAREST"]):
            for wi, wrap in enumerate(wraps):
                ienum = formats[(wi + len(mn)) % 4]
                border = TF.INT_BORDERS[(wi + ienum) % len(TF.INT_BORDERS)]
                state = dict(min_filter=mn, mag_filter="NEAREST", wrap_s=wrap, wrap_t=wrap, wrap_r=wrap, **border)
                offsets = None if (target == "CUBE" or wi % 2) else (-8, 7, 3)
                cn = f"int-{ienum:x}-{target}{'x'.join(map(str, dims))}-{mn}-{wrap}-off{offsets}"
                yield cn, FN, (lambda cn=cn, t=target, ienum=ienum, dims=dims, layers=layers, st=state, o=offsets:
                               integer_case(cn, FN, t, ienum, dims, layers, st, o))
    for mn, mg in [("NEAREST", "LINEAR"), ("LINEAR", "NEAREST"), ("NEAREST_MIPMAP_LINEAR", "NEAREST")]:
        for ienum in (0x8D7C, 0x8D88):
            cn = f"int-incomplete-{ienum:x}-{mn}-{mg}"
            yield cn, FN, (lambda cn=cn, ienum=ienum, st=dict(min_filter=mn, mag_filter=mg): integer_case(
                cn, FN, "2D", ienum, (8, 4), None, st))


# ------------------------------------------------ LOD for every target (tests/test_sampler_lod.py)
def lod_case(cn, family, name, target, state, mode, unit_bias=0.0, special=False, rng=None):
    """texture(), texture(.., bias), textureGrad, textureLod on a non-cube target: the case of
    tests/test_sampler_lod.py ``run`` (``rng`` gives the data; None: the case name's)."""
    from pygl_soft.soft.sampler.derivs import sample_nd_implicit

    TL = _tests("test_sampler_lod")
    rng = _rng(cn) if rng is None else rng
    ifmt, fmt, typ, _ = FORMATS[name]
    cl, f, st = TL.make_levels(rng, name, target)
    cs, gs, d = TL.SWZ[target]
    k = d + (TL.SIZES[target][1] is not None)
    c = TL.quad_coords(rng, k, d)
    n = len(c)
    both = np.concatenate([TL.SPECIALS, -TL.SPECIALS])
    kw, extra = {}, []
    if mode == "implicit":
        if special:  # NaN / Inf / huge coordinates make the quad's derivatives special
            m = rng.random(c.shape) < 0.03
            c[m] = rng.choice(TL.SPECIALS, int(m.sum()))
        expr = f"texture(tex, {cs})"
    elif mode in ("bias", "lod"):
        v = rng.uniform(-20, 20, n).astype(F32) if mode == "bias" else rng.uniform(-3, 12, n).astype(F32)
        if special:
            m = rng.random(n) < 0.2
            v[m] = rng.choice(both, int(m.sum()))
        expr = f"texture(tex, {cs}, c1.x)" if mode == "bias" else f"textureLod(tex, {cs}, c1.x)"
        extra, kw = [v], {mode: v}
    else:
        sc = (2.0 ** rng.uniform(-12, 6, (n, 1))).astype(F32)
        g1 = (rng.uniform(-1, 1, (n, d)) * sc).astype(F32)
        g2 = (rng.uniform(-1, 1, (n, d)) * sc).astype(F32)
        if special:
            for g in (g1, g2):
                m = rng.random(g.shape) < 0.1
                g[m] = rng.choice(both, int(m.sum()))
        expr = f"textureGrad(tex, {cs}, c1.{gs}, c2.{gs})"
        extra, kw = [g1, g2], {"grads": (g1, g2)}

    def sp():
        E = _spec()
        if mode == "implicit":
            return E.sample_implicit(st, f, state, c, 256, target, unit_bias=unit_bias)
        if mode == "bias":
            return E.sample_implicit(st, f, state, c, 256, target, bias=kw["bias"], unit_bias=unit_bias)
        if mode == "lod":
            return E.sample(st, f, state, c, kw["lod"], target, unit_bias=unit_bias)
        return E.sample_grad(st, f, state, c, *kw["grads"], target, unit_bias=unit_bias)

    return FeatureCase(cn, family, cl, state, [pad4(c)] + [pad4(e) for e in extra], expr,
                       dict(target=target, internalformat=ifmt, format=fmt, type=typ, unit_lod_bias=unit_bias),
                       {"llvmpipe": lambda: sample_nd_implicit(st, f, state, c, target=target, unit_bias=unit_bias,
                                                               **kw),
                        "spec": sp})


def aniso_texture(rng, name, target, size):
    """The texture and quads of tests/test_sampler_lod.py ``test_anisotropic``.

    Returns ``(client levels, InternalFormat, stored levels, coordinates, GLSL
    coordinate swizzle, gradient swizzle)``: a ``size`` chain of ``name`` (3
    layers on 2D_ARRAY) and that test file's ``aniso_quads`` coordinates.
    """
    TL = _tests("test_sampler_lod")
    layers = 3 if target == "2D_ARRAY" else None
    cl = client_levels(rng, name, size)
    if layers:
        cl = [np.stack([client_levels(rng, name, lv.shape[-2::-1])[0] for _ in range(layers)]) for lv in cl]
    f, st = stored_levels(name, cl)
    k = 3 if target in ("2D_ARRAY", "3D") else 2
    cs, gs = ("c.xyz", "xyz" if target == "3D" else "xy") if k == 3 else ("c.xy", "xy")
    return cl, f, st, TL.aniso_quads(rng, k), cs, gs


def _aniso_case(cn, name, target, size, state, mode):
    """tests/test_sampler_lod.py ``test_anisotropic``: MAX_ANISOTROPY under texture() / textureGrad."""
    from pygl_soft.soft.sampler.derivs import sample_nd_implicit

    ifmt, fmt, typ, _ = FORMATS[name]
    rng = _rng(cn)
    cl, f, st, c, cs, gs = aniso_texture(rng, name, target, size)
    n = len(c)
    inputs, kw = [pad4(c)], {}
    if mode == "implicit":
        expr = f"texture(tex, {cs})"
    else:
        g1 = rng.uniform(-0.1, 0.1, (n, len(gs))).astype(F32)
        g2 = rng.uniform(-0.1, 0.1, (n, len(gs))).astype(F32)
        inputs += [pad4(g1), pad4(g2)]
        expr = f"textureGrad(tex, {cs}, c1.{gs}, c2.{gs})"
        kw["grads"] = (g1, g2)
    params = {k_: v for k_, v in state.items() if k_ != "max_anisotropy"}
    return FeatureCase(cn, "anisotropy", cl, state, inputs, expr,
                       dict(target=target, internalformat=ifmt, format=fmt, type=typ),
                       {"llvmpipe": lambda: sample_nd_implicit(st, f, state, c, target=target, **kw),
                        "spec": lambda: _spec().sample_aniso(st, f, params, c, state["max_anisotropy"], target=target,
                                                             **kw)})


def _lod_nd_cases():
    TL = _tests("test_sampler_lod")
    fams = {"implicit": "implicit-lod-nd", "grad": "texture-grad", "bias": "shader-bias", "lod": "unit-bias-lod"}
    for target in TL.SWZ:
        for name in TL.FORMATS:
            for mn, mg in TL.FILTERS:
                for mode in ("implicit", "grad", "bias"):
                    cn = f"lodnd-{mode}-{name}-{target}-{mn}-{mg}"
                    st = dict(min_filter=mn, mag_filter=mg)
                    yield cn, fams[mode], (lambda cn=cn, fam=fams[mode], name=name, t=target, st=st, mode=mode:
                                           lod_case(cn, fam, name, t, st, mode))
    for i, (extra, ub) in enumerate(TL.LOD_STATES):
        for name, target in (("RGBA8", "2D"), ("RGBA32F", "3D")):
            for mode in ("implicit", "bias", "grad", "lod"):
                fam = fams[mode]
                mn = ("LINEAR_MIPMAP_LINEAR", "NEAREST_MIPMAP_NEAREST")[i % 2]
                st = dict(min_filter=mn, mag_filter="NEAREST", **extra)
                cn = f"lodstate-{i}-{mode}-{name}-{target}-{mn}-ub{ub:g}"
                yield cn, fam, (lambda cn=cn, fam=fam, name=name, t=target, st=st, mode=mode, ub=ub:
                                lod_case(cn, fam, name, t, st, mode, unit_bias=ub))
    TC = _tests("test_sampler_cube")
    for name in ("RGBA8", "RGBA32F"):
        for seamless in (False, True):
            for mn, mg in TC.FILTERS:
                for mode, fam in (("grad", "texture-grad"), ("bias", "shader-bias")):
                    if mode == "bias" and (mn, mg) == TC.FILTERS[0]:
                        continue
                    cn = f"cube-{mode}-{name}-{'seamless' if seamless else 'plain'}-{mn}-{mg}"
                    yield cn, fam, (lambda cn=cn, fam=fam, name=name, s=seamless, mode=mode,
                                    st=dict(min_filter=mn, mag_filter=mg): _cube_implicit_case(
                                        cn, fam, name, st, s, mode, rows=8 if mode == "grad" else 4))
    for name, target, size in TL.ANISO_CASES:
        for i, (mn, mg) in enumerate([("LINEAR_MIPMAP_LINEAR", "LINEAR"), ("NEAREST_MIPMAP_NEAREST", "NEAREST"),
                                      ("NEAREST_MIPMAP_LINEAR", "LINEAR"), ("LINEAR", "NEAREST")]):
            for j, extra in enumerate(TL.ANISO_STATES):
                state = dict(min_filter=mn, mag_filter=mg, max_anisotropy=(2.0, 16.0, 8.0, 3.7, 64.0)[j], **extra)
                for mode in ("implicit", "grad"):
                    if mn == "LINEAR" and mode != "implicit":
                        continue  # llvmpipe segfaults there (test_anisotropic)
                    if (i + j + (mode == "grad")) % 2:
                        continue  # half of the grid keeps the default suite short
                    cn = f"aniso-{name}-{target}-{mn}-{mg}-{j}-{mode}"
                    yield cn, "anisotropy", (lambda cn=cn, name=name, t=target, size=size, st=state, mode=mode:
                                             _aniso_case(cn, name, t, size, st, mode))


def _mirror_clamp_cases():
    """GL_MIRROR_CLAMP_TO_EDGE on every axis (float path), 1D / 2D / 3D / 2D_ARRAY, four formats."""
    wrap = "MIRROR_CLAMP_TO_EDGE"
    for fmt, (mn, mg), (target, dims, layers) in itertools.product(
            ["RGBA8", "RGB565", "SRGB8_ALPHA8", "RGBA32F"], FILTERS,
            [("1D", (16,), None), ("2D", (8, 5), None), ("3D", (4, 4, 8), None), ("2D_ARRAY", (8, 4), 3)]):
        name = f"{fmt}-{target}-{mn}-{mg}-{wrap}"
        yield name, "wrap-mirror-clamp-to-edge", (
            lambda name=name, fmt=fmt, target=target, dims=dims, layers=layers, mn=mn, mg=mg:
            nd_case(name, "wrap-mirror-clamp-to-edge", fmt, target, dims, _state(mn, mg, wrap, wrap, wrap_r=wrap),
                    layers=layers))


def registry() -> list:
    """Every case of the suite as ``(name, family, builder)``; ``builder()`` returns the :class:`Case`."""
    out = []
    for gen in (_grid_cases, _mip_cases, _lod_param_cases, _implicit_cases, _format_cases, _target_cases,
                _stiff_cases, _depth_cases, _cube_cases, _fetch_cases, _lod_nd_cases, _mirror_clamp_cases):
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

    @property
    def units(self) -> str:
        """The unit of ``max_diff`` and the RMSE: ``'integer'`` for integer families, else ``'1/255'``."""
        return "integer" if self.family.endswith(INT_UNITS) else "1/255"

    def row(self) -> dict:
        """The figures as a JSON-able dict (``units``: see :attr:`units`; the ``*_255`` keys are in it)."""
        return dict(family=self.family, profile=self.profile, units=self.units, cases=self.cases, samples=self.samples,
                    exact_share=self.share, max_diff_255=self.max_diff, rmse_255=self.rmse,
                    nonfinite_mismatches=self.nonfinite, soft_s_per_msample=self.soft_per_msample,
                    mesa_s_per_msample=self.mesa_per_msample, soft_seconds=self.soft_seconds,
                    mesa_seconds=self.mesa_seconds, inexact_cases=len(self.inexact_cases), raised=self.raised)


def compare(ref: np.ndarray, got: np.ndarray) -> dict:
    """Per-case figures of two (N, 4) float32 results (see the module docstring)."""
    ref = np.asarray(ref, F32)
    got = np.asarray(got, F32)
    exact = (ref.view(np.uint32) == got.view(np.uint32)).all(axis=1)
    with np.errstate(invalid="ignore"):  # signalling NaNs (R11G11B10 NaN codes) raise "invalid" when widened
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

    if isinstance(case, FeatureCase):
        return _run_feature(case, profiles)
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


def compare_int(ref: np.ndarray, got: np.ndarray) -> dict:
    """Per-case figures of two (N, 4) integer results, compared as integers.

    A sample is exact when its four integers are equal; ``max_diff`` and the
    squared sum are in integer units (int64 differences; uint32 and int32 read
    as their own values), every channel counts as finite.
    """
    ref = np.asarray(ref)
    got = np.asarray(got)
    assert ref.shape == got.shape, (ref.shape, got.shape)
    r, g = ref.astype(np.int64), got.astype(np.int64)
    exact = (r == g).all(axis=1)
    d = np.abs(r - g).astype(np.float64)
    return dict(samples=len(ref), exact=int(exact.sum()), max_diff=float(d.max()) if d.size else 0.0,
                sq_sum=float((d * d).sum()), finite=int(d.size), nonfinite=0)


def _run_feature(case: FeatureCase, profiles):
    ref, mesa_s = probe_feature(case, timing=True)
    out = {"mesa_seconds": mesa_s}
    cmp = compare_int if case.integer else compare
    for p in profiles:
        t0 = time.perf_counter()
        try:
            with np.errstate(all="ignore"):
                got = case.soft[p]()
        except Exception as exc:  # a crash is a failure of its own; the suite goes on
            out[p] = exc
            continue
        out[p] = (cmp(ref, got), time.perf_counter() - t0)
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
