"""NaN and +-Inf texture coordinates on llvmpipe's float ("SoA") path, bit for bit.

Each test measures one fact on Mesa (conformance/probe.py) and checks that
pygl_soft's sampler gives the same bits:

* MIRRORED_REPEAT: ``lp_build_coord_mirror`` ends with ``maxps(|m|, 0)``, so a
  NaN / +-Inf coordinate mirrors to 0 (texel 0, NEAREST and LINEAR);
* CLAMP / CLAMP_TO_EDGE under LINEAR: ``minps(u*S, S)`` returns its second
  operand on NaN, so NaN samples as ``u*S = S`` (taps S-1 and S, weight 0.5;
  S is the border for CLAMP, clamped to S-1 for CLAMP_TO_EDGE);
* NEAREST CLAMP / CLAMP_TO_EDGE: ``cvttps2dq`` gives INT32_MIN for NaN and
  +-Inf, clamped to texel 0 (even for +Inf);
* NPOT REPEAT: ``fract_safe`` = ``minps(fract, 1 - 2^-24)`` makes NEAREST take
  texel S-1; LINEAR's ``x < 0`` test is unordered, so NaN gives taps S-1, 0
  and a NaN weight;
* the weight of a NEAREST sample in a linearly filtered vector is ``w > 0.5``,
  unordered: a NaN weight becomes 1 (the second tap);
* NaN results keep x86's operand order: the weight's NaN, then ``b - a``'s
  (``b``'s over ``a``'s), then ``a``'s; ``Inf - Inf`` gives 0xFFC00000.

The 14 ``nan-inf-coords-*`` suite cases that were EXPECTED_FAILURES are
checked exact by name.
"""
from __future__ import annotations

import functools
import itertools

import numpy as np
import pytest

from conformance import sampler_suite as S
from conformance.probe import probe_tex
from pygl_soft.soft.sampler import filterf
from pygl_soft.soft.sampler.profiles import sample

pytestmark = pytest.mark.mesa
F32 = np.float32


def _f(bits):
    return np.array([bits], np.uint32).view(F32)[0]


PNAN, NNAN = _f(0x7FC00000), _f(0xFFC00000)
SPECIALS = np.array([PNAN, NNAN, np.inf, -np.inf], F32)
BORDER = (0.25, 0.5, 0.75, 1.0)

#: the suite cases listed in EXPECTED_FAILURES until 2026-12-12 (3 raised, 11 inexact)
STIFF_CASES = [
    "nan-inf-coords-NEAREST-NEAREST-MIRRORED_REPEAT",
    "nan-inf-coords-LINEAR-LINEAR-MIRRORED_REPEAT",
    "nan-inf-coords-LINEAR-LINEAR-CLAMP",
    "nan-inf-coords-LINEAR_MIPMAP_LINEAR-LINEAR-MIRRORED_REPEAT",
    "nan-inf-coords-LINEAR_MIPMAP_LINEAR-LINEAR-CLAMP",
    "nan-inf-coords-NEAREST_MIPMAP_NEAREST-NEAREST-MIRRORED_REPEAT",
    "nan-inf-coords-LINEAR_MIPMAP_NEAREST-NEAREST-REPEAT",
    "nan-inf-coords-LINEAR_MIPMAP_NEAREST-NEAREST-CLAMP_TO_EDGE",
    "nan-inf-coords-LINEAR_MIPMAP_NEAREST-NEAREST-MIRRORED_REPEAT",
    "nan-inf-coords-LINEAR_MIPMAP_NEAREST-NEAREST-CLAMP",
    "nan-inf-coords-NEAREST_MIPMAP_LINEAR-LINEAR-REPEAT",
    "nan-inf-coords-NEAREST_MIPMAP_LINEAR-LINEAR-CLAMP_TO_EDGE",
    "nan-inf-coords-NEAREST_MIPMAP_LINEAR-LINEAR-MIRRORED_REPEAT",
    "nan-inf-coords-NEAREST_MIPMAP_LINEAR-LINEAR-CLAMP",
]


@functools.lru_cache(maxsize=1)
def _registry():
    return {e[0]: e for e in S.registry()}


def _bits_equal(a, b):
    return np.array_equal(np.asarray(a, F32).view(np.uint32), np.asarray(b, F32).view(np.uint32))


def _blocks(vals):
    """(K, m) values -> (N, m) samples, each value filling one 4x2 SIMD vector of the probe's
    layout (sample i at pixel (i % 256, i // 256)); returns the samples and each value's first sample."""
    vals = np.asarray(vals, F32)
    rows = 2 * -(-len(vals) // 64)
    i = np.arange(rows * 256)
    blk = (i // 256 // 2) * 64 + (i % 256) // 4
    out = vals[np.where(blk < len(vals), blk, 0)]
    first = np.array([np.nonzero(blk == k)[0][0] for k in range(len(vals))])
    return out, first


def _both(levels, state, coords, lod, fmt="RGBA8", target="2D"):
    """(Mesa, pygl_soft) results for client ``levels`` of suite format ``fmt``."""
    ifmt, cfmt, ctype, _ = S.FORMATS[fmt]
    ref = probe_tex(levels, state, coords, lod, target=target, internalformat=ifmt, format=cfmt, type=ctype)
    f, stored = S.stored_levels(fmt, levels)
    got = sample(stored, f, state, coords, lod, target=target)
    return ref, got


def _ramp(w, h, fmt="RGBA8"):
    """Texel (x, y) = (16x, 16y, 200, 255) / 255 (RGBA8) or (x, y, 0.5, 1) (RGBA32F): taps are readable."""
    yy, xx = np.mgrid[0:h, 0:w]
    if fmt == "RGBA32F":
        return np.stack([xx, yy, np.full_like(xx, 0.5), np.ones_like(xx)], -1).astype(F32)
    return np.stack([xx * 16, yy * 16, np.full_like(xx, 200), np.full_like(xx, 255)], -1).astype(np.uint8)


def _texel(tex, x, y):
    t = tex[y, x]
    return t.astype(F32) if t.dtype == F32 else filterf.to_float(t)


# ---------------------------------------------------------------- the suite's named cases
@pytest.mark.parametrize("name", STIFF_CASES)
def test_nan_inf_suite_case_exact(mesa_clean, name):
    assert name not in S.EXPECTED_FAILURES
    res = S.run_case(S.build(_registry()[name]), profiles=("llvmpipe",))["llvmpipe"]
    assert not isinstance(res, Exception), res
    fig = res[0]
    assert fig["exact"] == fig["samples"] and fig["samples"] > 400, fig


# ---------------------------------------------------------------- per-step facts (uniform vectors)
@pytest.mark.parametrize("flt", ["NEAREST", "LINEAR"])
def test_mirrored_repeat_nan_inf_mirror_to_zero(mesa_clean, flt):
    tex = _ramp(4, 4)
    vals = [(s, t, 0) for s, t in itertools.product(list(SPECIALS) + [0.3], repeat=2)]
    c, first = _blocks(vals)
    st = dict(min_filter=flt, mag_filter=flt, wrap_s="MIRRORED_REPEAT", wrap_t="MIRRORED_REPEAT")
    ref, got = _both([tex], st, c[:, :2], c[:, 2])
    assert _bits_equal(ref, got)
    both_special = [k for k, (s, t, _) in enumerate(vals) if s != F32(0.3) and t != F32(0.3)]
    # u = 0 -> NEAREST texel 0; LINEAR x = -0.5: taps max(-1, 0) = 0 and 0, weight 0.5 -> texel 0
    for k in both_special:
        assert _bits_equal(ref[first[k]], _texel(tex, 0, 0))


def test_clamp_linear_nan_is_the_upper_edge(mesa_clean):
    tex = _ramp(4, 4)
    vals = [(s, 0.375, 0) for s in SPECIALS]
    c, first = _blocks(vals)
    st = dict(min_filter="LINEAR", mag_filter="LINEAR", wrap_s="CLAMP", wrap_t="CLAMP", border_color=BORDER)
    ref, got = _both([tex], st, c[:, :2], c[:, 2])
    assert _bits_equal(ref, got)
    b = np.asarray(BORDER, F32)
    # t = 0.375: y = 1.0 exactly -> row 1 only (weight 0); x: NaN, +Inf -> taps 3, 4 (border) at 0.5,
    # -Inf -> taps -1 (border), 0 at 0.5
    upper = filterf.lerpf(F32(0.5), _texel(tex, 3, 1), b)
    lower = filterf.lerpf(F32(0.5), b, _texel(tex, 0, 1))
    for k, expect in enumerate([upper, upper, upper, lower]):
        assert _bits_equal(ref[first[k]], expect), (vals[k], ref[first[k]], expect)


@pytest.mark.parametrize("fmt,mn,mg", [("RGBA32F", "LINEAR", "LINEAR"), ("RGBA8", "LINEAR_MIPMAP_NEAREST", "NEAREST")])
def test_clamp_to_edge_linear_nan_is_the_last_texel(mesa_clean, fmt, mn, mg):
    """Float path (a float format, or RGBA8 with different min / mag filters): NaN, +Inf -> texel S-1."""
    tex = _ramp(4, 4, fmt)
    vals = [(s, 0.375, 1.0) for s in SPECIALS]       # LOD 1 > 0: the min (LINEAR) filter, level 0 kept
    c, first = _blocks(vals)
    st = dict(min_filter=mn, mag_filter=mg, wrap_s="CLAMP_TO_EDGE", wrap_t="CLAMP_TO_EDGE", max_level=0)
    ref, got = _both([tex], st, c[:, :2], c[:, 2], fmt=fmt)
    assert _bits_equal(ref, got)
    for k, x in enumerate([3, 3, 3, 0]):
        assert _bits_equal(ref[first[k]], _texel(tex, x, 1)), (vals[k], ref[first[k]])


@pytest.mark.parametrize("wrap", ["CLAMP_TO_EDGE", "CLAMP"])
def test_nearest_clamp_nan_and_both_infinities_take_texel_zero(mesa_clean, wrap):
    tex = _ramp(4, 4, "RGBA32F")
    vals = [(s, 0.375, 0) for s in SPECIALS]
    c, first = _blocks(vals)
    st = dict(min_filter="NEAREST", mag_filter="NEAREST", wrap_s=wrap, wrap_t=wrap)
    ref, got = _both([tex], st, c[:, :2], c[:, 2], fmt="RGBA32F")
    assert _bits_equal(ref, got)
    for k in range(4):   # itrunc -> INT32_MIN (cvttps2dq) -> clamped to 0, for +Inf too
        assert _bits_equal(ref[first[k]], _texel(tex, 0, 1))


def test_npot_repeat_nan_inf(mesa_clean):
    tex = _ramp(5, 3, "RGBA32F")
    vals = [(s, 0.5, 0) for s in SPECIALS]
    c, first = _blocks(vals)
    for flt in ("NEAREST", "LINEAR"):
        st = dict(min_filter=flt, mag_filter=flt)
        ref, got = _both([tex], st, c[:, :2], c[:, 2], fmt="RGBA32F")
        assert _bits_equal(ref, got), flt
        for k in range(4):
            r = ref[first[k]]
            if flt == "NEAREST":      # fract_safe -> 1 - 2^-24 -> texel S-1
                assert _bits_equal(r, _texel(tex, 4, 1))
            else:                     # NaN weight
                assert np.isnan(r).all()


@pytest.mark.parametrize("w,h,special_x", [(8, 4, 1), (5, 3, 0)])
def test_nearest_weight_of_nan_is_one(mesa_clean, w, h, special_x):
    """One lane wants NEAREST (LOD < 0) in a vector filtered linearly: its NaN weight becomes 1.

    POT REPEAT: taps INT32_MIN & 7 = 0 and 1 -> texel 1; NPOT REPEAT: taps S-1 and 0 -> texel 0.
    """
    tex = _ramp(w, h, "RGBA32F")
    for s in SPECIALS:
        c = np.full((512, 2), 0.3, F32)
        lod = np.ones(512, F32)
        c[259, 0], lod[259] = s, -1.0          # lane 7 of the vector of pixels (0..3, 0..1)
        st = dict(min_filter="LINEAR", mag_filter="NEAREST")
        ref, got = _both([tex, tex[:1, :max(w // 2, 1)]], st, c, lod, fmt="RGBA32F")
        assert _bits_equal(ref, got), s
        ty = int(np.floor(F32(0.3) * F32(h) - F32(0.5)) + (np.modf(F32(0.3) * F32(h) - F32(0.5))[0] > 0.5))
        assert _bits_equal(ref[259], _texel(tex, special_x, ty)), (s, ref[259])


def test_nan_propagation_order(mesa_clean):
    """Which NaN comes out of ``fma(w, b - a, a)``: w's, then b's, then a's; Inf - Inf: 0xFFC00000."""
    pa, na = _f(0x7FC12345), _f(0xFFC54321)
    pairs = [(pa, na), (na, pa), (pa, 2), (na, 2), (1, pa), (1, na), (pa, pa), (na, na), (1, 2)]
    tex = np.zeros((3, 1, 2, 4), F32)
    for k, (a, b) in enumerate(pairs + [(1, 2)] * 3):
        tex[k // 4, 0, 0, k % 4], tex[k // 4, 0, 1, k % 4] = a, b
    svals = [0.375, PNAN, NNAN, np.inf, -np.inf, _f(0x7FD00000)]
    vals = [(s, 0.5, ly, 0) for s in svals for ly in range(3)]
    c, first = _blocks(vals)
    st = dict(min_filter="LINEAR", mag_filter="LINEAR", wrap_s="REPEAT", wrap_t="REPEAT")
    ref, got = _both([tex], st, c[:, :3], c[:, 3], fmt="RGBA32F", target="2D_ARRAY")
    assert _bits_equal(ref, got)
    rbits = ref.view(np.uint32)
    for k, (s, _, ly, _) in enumerate(vals):
        for ch in range(4):
            a, b = (pairs + [(1, 2)] * 3)[int(ly) * 4 + ch]
            got_bits = rbits[first[k], ch]
            if np.isnan(s):
                assert got_bits == np.asarray(s, F32).view(np.uint32) | 0x00400000
            elif np.isinf(s):
                assert got_bits == 0xFFC00000            # weight Inf - floor(Inf)
            elif np.isnan(b):
                assert got_bits == np.asarray(b, F32).view(np.uint32)
            elif np.isnan(a):
                assert got_bits == np.asarray(a, F32).view(np.uint32)


# ---------------------------------------------------------------- every target, mixed vectors
_TARGETS = {"1D": ((16,), None), "2D-npot": ((5, 3), None), "3D": ((8, 4, 4), None), "3D-npot": ((5, 3, 6), None),
            "2D_ARRAY": ((8, 4), 3), "1D_ARRAY": ((16,), 4), "RECT": ((5, 3), None), "CUBE": ((8, 8), None)}
_SWEEP_FILTERS = [("NEAREST", "NEAREST"), ("LINEAR", "LINEAR"), ("LINEAR_MIPMAP_NEAREST", "NEAREST"),
                  ("NEAREST_MIPMAP_LINEAR", "LINEAR")]


def _special_case(fmt, tg, mn, mg, wrap):
    target = tg.replace("-npot", "")
    dims, layers = _TARGETS[tg]
    name = f"nan-sweep-{fmt}-{tg}-{mn}-{mg}-{wrap}"
    case = S.nd_case(name, "nan-sweep", fmt, target if target != "CUBE" else "2D", dims,
                     S._state(mn, mg, wrap, wrap, **({} if target == "RECT" else {"wrap_r": wrap})), layers=layers)
    case.target = target
    rng = np.random.default_rng(S.seed_of(name) + 1)
    if target == "RECT":
        case.client = case.client[:1]
        case.coords = S.rect_coords(rng, dims, len(case.coords))
    elif target == "CUBE":
        case.client = [np.stack([S.client_levels(rng, fmt, (n, n))[0] for _ in range(6)]) for n in (8, 4, 2, 1)]
        case.coords = S.cube_dirs(rng, 512)
        case.lod = rng.choice(S.LODS_ND, len(case.coords)).astype(F32)
    m = rng.random(case.coords.shape) < 0.3        # layer coordinates included
    case.coords[m] = rng.choice(SPECIALS, int(m.sum()))
    return case


@pytest.mark.parametrize("tg", list(_TARGETS))
def test_every_target_float_path_with_nan_inf_coords(mesa_clean, tg):
    wraps = ["CLAMP_TO_EDGE", "CLAMP", "CLAMP_TO_BORDER"] if tg == "RECT" else S.WRAPS
    filters = _SWEEP_FILTERS[:2] if tg == "RECT" else _SWEEP_FILTERS
    for (mn, mg), wrap in itertools.product(filters, wraps):
        case = _special_case("RGBA32F", tg, mn, mg, wrap)
        res = S.run_case(case, profiles=("llvmpipe",))["llvmpipe"]
        assert not isinstance(res, Exception), (case.name, res)
        assert res[0]["exact"] == res[0]["samples"], (case.name, res[0])


@pytest.mark.parametrize("tg", ["1D", "3D", "2D_ARRAY", "CUBE"])
def test_rgba8_with_nan_inf_coords_exact_and_finite_on_the_8bit_path(mesa_clean, tg):
    """RGBA8, power-of-two sizes: exact on both paths; where llvmpipe takes its 8-bit AoS path
    (REPEAT / CLAMP_TO_EDGE, equal min / mag filters) no NaN reaches the result."""
    for (mn, mg), wrap in itertools.product(_SWEEP_FILTERS, S.WRAPS):
        case = _special_case("RGBA8", tg, mn, mg, wrap)
        ref, _ = S._probe(case)
        f, stored = S.stored_levels(case.fmt, case.client)
        with np.errstate(all="ignore"):
            got = sample(stored, f, case.state, case.coords, case.lod, target=case.target)
        assert _bits_equal(ref, got), case.name
        if wrap in ("REPEAT", "CLAMP_TO_EDGE") and mn.split("_")[0] == mg:
            assert np.isfinite(got).all(), case.name


_AOS_SPECIALS = np.array([PNAN, np.inf, -np.inf, 0.3, 1e30, -1e30, NNAN, 2.5], F32)


@pytest.mark.parametrize("target,dims", [("2D", (5, 3)), ("2D", (7, 12)), ("3D", (5, 3, 6))])
@pytest.mark.parametrize("min_filter,mag_filter", [("NEAREST", "NEAREST"), ("NEAREST_MIPMAP_NEAREST", "NEAREST"),
                                                   ("LINEAR", "LINEAR"), ("LINEAR_MIPMAP_LINEAR", "LINEAR")])
def test_aos_path_npot_repeat_nan_inf(mesa_clean, target, dims, min_filter, mag_filter):
    """The 8-bit path, NPOT REPEAT: NaN / +-Inf take texel S-1 under NEAREST (``fract_safe``), no crash.

    Every (s, t[, r]) pair of special and ordinary values, each repeated over
    whole SIMD vectors; explicit LOD 0 and, for 2D, ``texture()`` on quads.
    """
    from pygl_soft.formats.internal import lookup
    from pygl_soft.soft.sampler.plan import plan_for

    rng = np.random.default_rng(sum(dims))
    shape = tuple(reversed(dims)) + (4,)
    levels = [rng.integers(0, 256, shape, dtype=np.uint8)]
    state = {"min_filter": min_filter, "mag_filter": mag_filter, "max_level": 0}
    grids = np.meshgrid(*([_AOS_SPECIALS] * len(dims)))
    pairs = np.stack(grids, -1).reshape(-1, len(dims)).astype(F32)
    co = np.repeat(pairs, 4, axis=0)[np.arange(2048) % (4 * len(pairs))]  # 4 lanes per value
    lod = np.zeros(len(co), F32)
    plan = plan_for(target, lookup(0x8058), state)
    assert plan.path == "aos8"
    ref = probe_tex(levels, state, co, lod, target=target)
    got = plan.sample(levels, co, lod)
    assert np.array_equal(got.view(np.uint32), ref.view(np.uint32))
    assert not np.isnan(got).any()
    if target == "2D":
        ref = probe_tex(levels, state, co[:512], target="2D", mode="implicit")
        got = plan.sample(levels, co[:512], width=256)
        assert np.array_equal(got.view(np.uint32), ref.view(np.uint32))
