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

import numpy as np
import pytest

from conformance.probe import probe_2d
from conformance.sampler_suite import (BORDER, MAG_FILTERS, MIN_FILTERS, SIZES, WRAP_PAIRS, WRAPS,
                                       edge_coords_2d as test_coords, lod_states, mip_chain, quad_coords)
from conformance.sampler_suite import LODS_2D as LODS
from conformance.sampler_suite import seed_of as _seed
from pygl_soft.soft.sampler import fragment_groups, sample_2d, sample_2d_implicit

pytestmark = pytest.mark.mesa

#: case id -> (exact share, largest difference in 1/255 steps, reason)
EXPECTED_FAILURES: dict[str, tuple[float, float, str]] = {}


# generators shared with the conformance suite (conformance/sampler_suite.py)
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


LOD_STATES = list(lod_states())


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
