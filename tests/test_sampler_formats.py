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

import numpy as np
import pytest

from conformance.probe import probe_tex
from conformance.sampler_data import GL_ALPHA, GL_BLUE, GL_GREEN, GL_ONE, GL_RED, GL_RGBA, GL_UNSIGNED_BYTE, GL_ZERO
from conformance.sampler_data import figures, report
from conformance.sampler_suite import (BORDER, FILTERS, FORMATS, WRAPS, client_levels, make_coords, nd_case,
                                       stored_levels)
from conformance.sampler_suite import LODS_ND as LODS
from conformance.sampler_suite import cube_dirs, rect_coords as _rect_coords
from conformance.sampler_suite import seed_of as _seed
from pygl_soft.formats import internal
from pygl_soft.soft.sampler import fragment_groups
from pygl_soft.soft.sampler.sample_nd import sample_nd

pytestmark = pytest.mark.mesa
F32 = np.float32

#: case id -> (exact share, largest absolute difference, reason)
EXPECTED_FAILURES: dict[str, tuple[float, float, str]] = {}


def check(case_id, n, share, diff):
    line = report(case_id, n, share, diff)
    if case_id in EXPECTED_FAILURES:
        e_share, e_diff, reason = EXPECTED_FAILURES[case_id]
        assert share < 1.0, f"{case_id} is exact now: remove it from EXPECTED_FAILURES"
        assert share >= e_share - 1e-4 and diff <= e_diff + 1e-6, \
            f"{case_id} got worse: {share:.4f} exact, max {diff:.3g} (recorded {e_share}, {e_diff}; {reason})"
        return None
    return line


def run_case(name, target, dims, state, rng, layers=None, special=False, lods=LODS):
    """Upload, sample on both sides, return figures (the case: :func:`conformance.sampler_suite.nd_case`)."""
    ifmt, fmt, typ, _ = FORMATS[name]
    case = nd_case("", "", name, target, dims, state, layers, special, lods, rng=rng)
    f, st = stored_levels(name, case.client)
    ref = probe_tex(case.client, state, case.coords, case.lod, target=target, internalformat=ifmt, format=fmt,
                    type=typ)
    got = sample_nd(st, f, state, case.coords, case.lod, target=target,
                    groups=fragment_groups(np.arange(case.samples)))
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


@pytest.mark.parametrize("internal,typ", [(0x8C3A, 0x8C3B), (0x8C3D, 0x8C3E)],
                         ids=["R11F_G11F_B10F", "RGB9_E5"])
@pytest.mark.parametrize("minf,magf", [("NEAREST", "NEAREST"), ("LINEAR", "LINEAR"), ("LINEAR_MIPMAP_LINEAR", "LINEAR")])
@pytest.mark.parametrize("wrap", ["REPEAT", "CLAMP_TO_BORDER"])
def test_packed_float_formats(mesa_clean, internal, typ, minf, magf, wrap):
    """R11F_G11F_B10F and RGB9_E5 decode exactly (every field value, Inf/NaN codes of R11G11B10 included)."""
    from pygl_soft.formats import client as C, convert, internal as I
    from pygl_soft.soft.sampler.plan import plan_for

    rng = np.random.default_rng(internal + len(minf) + len(wrap))
    client = [rng.integers(0, 2 ** 32, (8 >> k, 8 >> k), dtype=np.uint32) for k in range(4)]
    fmt = I.lookup(internal, 0x1907, typ)
    levels = [convert.to_storage(fmt, C.decode(lv.tobytes(), 0x1907, typ, lv.size), 0x1907, typ).reshape(lv.shape + (1,))
              for lv in client]
    state = {"min_filter": minf, "mag_filter": magf, "wrap_s": wrap, "wrap_t": wrap,
             "border_color": (-0.5, 2.0, 70000.0, 0.25)}
    coords = (rng.random((1024, 2), dtype=np.float32) * 3 - 1).astype(np.float32)
    lod = (rng.random(1024, dtype=np.float32) * 4 - 0.5).astype(np.float32)
    ref = probe_tex(client, state, coords, lod, internalformat=internal, format=0x1907, type=typ)
    got = plan_for("2D", fmt, state).sample(levels, coords, lod)
    same = (got.view(np.uint32) == ref.view(np.uint32)).all(1)
    assert same.all(), f"{int((~same).sum())} of 1024 differ: {got[~same][:2]} vs {ref[~same][:2]}"
