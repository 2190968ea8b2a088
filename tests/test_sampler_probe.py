"""pygl_soft.soft.sampler (2D RGBA8, textureLod and texture) against llvmpipe, bit for bit.

Every case samples a random RGBA8 mip chain on Mesa through
conformance/probe.py (coordinates fed in through an RGBA32F texture) and
with :func:`pygl_soft.soft.sampler.sample_2d`, and compares the float32
results bitwise. Coordinates: random in [-2, 3], plus exact texel
boundaries ``k / size``, texel centres and one ulp either side of each
boundary (this includes denormals around 0); LODs on and around every
switch point (0, 0.5, 1, 1.5, ..., negative, past the last level). The
implicit-LOD cases (``texture``) feed whole 2x2 quads with chosen
derivatives instead (:func:`quad_coords`).

Run time: ~7 s with Mesa's shader cache warm, ~47 s cold (llvmpipe compiles
one shader variant per sampler state).

A case not yet exact goes into EXPECTED_FAILURES with its figures
(exact share, largest difference in 1/255 steps) and the reason: the test
then checks it still fails and has not got worse.
"""
from __future__ import annotations

import itertools
import zlib

import numpy as np
import pytest

from conformance.probe import probe_2d
from pygl_soft.soft.sampler import fragment_groups, sample_2d, sample_2d_implicit

pytestmark = pytest.mark.mesa

SIZES = [(1, 1), (4, 4), (5, 3), (16, 16), (256, 1)]
MIN_FILTERS = ["NEAREST", "LINEAR", "NEAREST_MIPMAP_NEAREST", "LINEAR_MIPMAP_NEAREST",
               "NEAREST_MIPMAP_LINEAR", "LINEAR_MIPMAP_LINEAR"]
MAG_FILTERS = ["NEAREST", "LINEAR"]
WRAPS = ["REPEAT", "CLAMP_TO_EDGE", "MIRRORED_REPEAT", "CLAMP_TO_BORDER", "CLAMP"]
# (wrap_s, wrap_t): each wrap on both axes, and each paired with REPEAT
# (which moves the other axis's float formulas onto the float path too).
WRAP_PAIRS = [(w, w) for w in WRAPS] + [(w, "REPEAT") for w in WRAPS[1:]] + [("REPEAT", w) for w in WRAPS[1:]]
BORDER = (0.25, 1.5, -1.0, 0.7)  # out-of-range channels: clamped to [0, 1] when sampled
LODS = np.array([-3, -1, -0.5, -1e-7, 0, 1e-7, 0.25, 0.4999999, 0.5, 0.5000001, 0.75, 1, 1.25, 1.4999999,
                 1.5, 1.5000001, 2, 2.5, 3, 3.5, 4, 5, 8, 9, 20], np.float32)

#: case id -> (exact share, largest difference in 1/255 steps, reason)
EXPECTED_FAILURES: dict[str, tuple[float, float, str]] = {}


def _seed(*parts) -> int:
    return zlib.crc32(repr(parts).encode())


def mip_chain(rng, w, h):
    """A complete random RGBA8 chain, level 0 first."""
    levels = []
    while True:
        levels.append(rng.integers(0, 256, (h, w, 4), dtype=np.uint8))
        if w == 1 and h == 1:
            return levels
        w, h = max(1, w // 2), max(1, h // 2)


def _boundaries(size):
    k = np.arange(-2 * size, 3 * size + 1)
    b = (k / size).astype(np.float32)
    up, down = np.nextafter(b, np.float32(np.inf)), np.nextafter(b, np.float32(-np.inf))
    return np.concatenate([b, up, down, ((k + 0.5) / size).astype(np.float32)])


def test_coords(rng, w, h, n_random=256):
    """(N, 2) float32: random in [-2, 3], then boundary values of both axes."""
    rand = rng.uniform(-2, 3, (n_random, 2)).astype(np.float32)
    bs, bt = _boundaries(w), _boundaries(h)
    m = min(max(bs.size, bt.size), 512)
    edge = np.stack([rng.choice(bs, m), rng.choice(bt, m)], 1).astype(np.float32)
    return np.concatenate([rand, edge])


test_coords.__test__ = False  # a helper, not a test


def figures(ref: np.ndarray, got: np.ndarray):
    """(share of bitwise-exact samples, largest difference in 1/255 steps)."""
    exact = (ref.view(np.uint32) == got.view(np.uint32)).all(axis=1)
    with np.errstate(invalid="ignore"):
        diff = float(np.nanmax(np.abs(ref.astype(np.float64) - got)) * 255) if ref.size else 0.0
    return float(exact.mean()), diff


def run_case(levels, state, coords, lod):
    ref = probe_2d(levels, state, coords, lod)
    got = sample_2d(levels, state, coords, lod, groups=fragment_groups(np.arange(len(coords))))
    return figures(ref, got)


def check(case_id, share, diff):
    if case_id in EXPECTED_FAILURES:
        e_share, e_diff, reason = EXPECTED_FAILURES[case_id]
        assert share < 1.0, f"{case_id} is exact now: remove it from EXPECTED_FAILURES"
        assert share >= e_share - 1e-4 and diff <= e_diff + 1e-6, \
            f"{case_id} got worse: {share:.4f} exact, max {diff:.3f}/255 (recorded {e_share:.4f}, {e_diff}; {reason})"
    else:
        assert share == 1.0, f"{case_id}: {share:.4f} exact, max diff {diff:.3f}/255"


FAMILIES = list(itertools.product(SIZES, MIN_FILTERS, MAG_FILTERS))


@pytest.mark.parametrize("size,min_filter,mag_filter", FAMILIES,
                         ids=[f"{w}x{h}-{mn}-{mg}" for (w, h), mn, mg in FAMILIES])
def test_filter_wrap_lod(mesa_clean, size, min_filter, mag_filter):
    """Every wrap pair for one (size, min, mag) family, random + boundary coordinates."""
    w, h = size
    failures = []
    for ws, wt in WRAP_PAIRS:
        rng = np.random.default_rng(_seed(w, h, min_filter, mag_filter, ws, wt))
        levels = mip_chain(rng, w, h)
        coords = test_coords(rng, w, h)
        lod = rng.choice(LODS, len(coords)).astype(np.float32)
        state = dict(min_filter=min_filter, mag_filter=mag_filter, wrap_s=ws, wrap_t=wt, border_color=BORDER)
        case_id = f"{w}x{h}-{min_filter}-{mag_filter}-{ws}-{wt}"
        share, diff = run_case(levels, state, coords, lod)
        try:
            check(case_id, share, diff)
        except AssertionError as exc:
            failures.append(str(exc))
    assert not failures, "\n".join(failures)


def _lod_states(n=48):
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


LOD_STATES = list(_lod_states())


@pytest.mark.parametrize("i,size,state", LOD_STATES, ids=[f"lodstate{i}" for i, _, _ in LOD_STATES])
def test_lod_parameters(mesa_clean, i, size, state):
    """base/max level, min/max LOD (including max < min) and the quantised LOD bias."""
    w, h = size
    rng = np.random.default_rng(_seed("lod", i))
    levels = mip_chain(rng, w, h)
    coords = test_coords(rng, w, h, 128)[:384]
    lod = rng.choice(LODS, len(coords)).astype(np.float32)
    share, diff = run_case(levels, state, coords, lod)
    check(f"lodstate{i}", share, diff)


def test_mixed_vector_forces_linear_weights(mesa_clean):
    """min NEAREST / mag LINEAR: one magnified sample turns its 4x2 vector linear.

    At ``u * W == 2`` exactly true NEAREST takes texel 2, the forced-weight
    linear filter (``w = 0.5`` is not ``> 0.5``) takes texel 1; only the 8
    samples of the mixed vector show it.
    """
    tex = np.zeros((4, 4, 4), np.uint8)
    tex[:, 1], tex[:, 2] = 100, 200
    n = 256 * 4
    coords = np.full((n, 2), 0.5, np.float32)
    lod = np.full(n, 1.0, np.float32)
    lod[256 * 2 + 9] = -1.0  # pixel (9, 2): its vector is x 8..11, rows 2..3
    state = dict(min_filter="NEAREST", mag_filter="LINEAR", wrap_s="CLAMP_TO_EDGE", wrap_t="CLAMP_TO_EDGE")
    ref = probe_2d([tex], state, coords, lod)
    got = sample_2d([tex], state, coords, lod, groups=fragment_groups(np.arange(n)))
    assert np.array_equal(ref.view(np.uint32), got.view(np.uint32))
    forced = np.nonzero(np.round(ref[:, 0] * 255) == 100)[0]
    assert set(forced.tolist()) == {y * 256 + x for y in (2, 3) for x in range(8, 12)} - {256 * 2 + 9}


HUGE_FAMILIES = list(itertools.product([(5, 3), (16, 16)], MIN_FILTERS, MAG_FILTERS))


@pytest.mark.parametrize("size,min_filter,mag_filter", HUGE_FAMILIES,
                         ids=[f"huge-{w}x{h}-{mn}-{mg}" for (w, h), mn, mg in HUGE_FAMILIES])
def test_huge_coords_and_lods(mesa_clean, size, min_filter, mag_filter):
    """Coordinates up to 1e9 and LODs past 2^31 / infinite: x86 int32 conversion rules.

    Measured: ``|u * S * 256| >= 2^31`` on the 8-bit path turns into INT32_MIN,
    and a LOD of 2.2e9 or +inf selects the *base* level (its integer part
    overflows to INT32_MIN and is clamped to the base).
    """
    w, h = size
    failures = []
    for ws in WRAPS:
        rng = np.random.default_rng(_seed("huge", w, h, min_filter, mag_filter, ws))
        levels = mip_chain(rng, w, h)
        coords = (rng.uniform(-1, 1, (512, 2)) * 10.0 ** rng.uniform(0, 9, (512, 1))).astype(np.float32)
        lod = rng.choice(np.concatenate([LODS, np.array([1e9, 2.2e9, 1e30, np.inf, -np.inf, -1e10], np.float32)]),
                         len(coords)).astype(np.float32)
        state = dict(min_filter=min_filter, mag_filter=mag_filter, wrap_s=ws, wrap_t=ws, border_color=BORDER)
        case_id = f"huge-{w}x{h}-{min_filter}-{mag_filter}-{ws}"
        share, diff = run_case(levels, state, coords, lod)
        try:
            check(case_id, share, diff)
        except AssertionError as exc:
            failures.append(str(exc))
    assert not failures, "\n".join(failures)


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
    c = np.zeros((quad_rows * 2, 256, 2), np.float32)
    c[0::2, 0::2], c[0::2, 1::2] = base, base + dx
    c[1::2, 0::2], c[1::2, 1::2] = base + dy, base + dx + dy
    return c.reshape(-1, 2)


@pytest.mark.parametrize("size,min_filter,mag_filter", FAMILIES,
                         ids=[f"implicit-{w}x{h}-{mn}-{mg}" for (w, h), mn, mg in FAMILIES])
def test_implicit_lod(mesa_clean, size, min_filter, mag_filter):
    """``texture()``: per-quad LOD from the coordinates' differences, every wrap pair."""
    w, h = size
    failures = []
    for ws, wt in WRAP_PAIRS:
        rng = np.random.default_rng(_seed("implicit", w, h, min_filter, mag_filter, ws, wt))
        levels = mip_chain(rng, w, h)
        coords = quad_coords(rng)
        state = dict(min_filter=min_filter, mag_filter=mag_filter, wrap_s=ws, wrap_t=wt, border_color=BORDER)
        case_id = f"implicit-{w}x{h}-{min_filter}-{mag_filter}-{ws}-{wt}"
        ref = probe_2d(levels, state, coords, None, mode="implicit")
        share, diff = figures(ref, sample_2d_implicit(levels, state, coords))
        try:
            check(case_id, share, diff)
        except AssertionError as exc:
            failures.append(str(exc))
    assert not failures, "\n".join(failures)


@pytest.mark.parametrize("i,size,state", LOD_STATES, ids=[f"implicit-lodstate{i}" for i, _, _ in LOD_STATES])
def test_implicit_lod_parameters(mesa_clean, i, size, state):
    """``texture()`` with base/max level, min/max LOD and LOD bias (rho uses the base level's size)."""
    w, h = size
    rng = np.random.default_rng(_seed("implicit-lod", i))
    levels = mip_chain(rng, w, h)
    coords = quad_coords(rng)
    ref = probe_2d(levels, state, coords, None, mode="implicit")
    share, diff = figures(ref, sample_2d_implicit(levels, state, coords))
    check(f"implicit-lodstate{i}", share, diff)
