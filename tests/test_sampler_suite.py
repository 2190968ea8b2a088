"""The sampler conformance suite (conformance/sampler_suite.py) and its report.

A fixed-seed slice of the suite runs against llvmpipe: under the
``llvmpipe`` profile every case is exact except those EXPECTED_FAILURES
lists (which must still fail, no worse than recorded); the ``spec`` profile
is measured, not required to be exact. The report gets the per-profile,
per-family table and the error / run-time SVG plot.
"""
from __future__ import annotations

import json
import xml.dom.minidom

import numpy as np
import pytest

from conformance import sampler_suite as S
from conformance.probe import probe_glsl
from conformance.report import FamilyResult, error_time_svg, sampler_table, write

pytestmark = pytest.mark.mesa

SLICE_CASES = 60
SLICE_SEED = 3
#: the feature families (depth / shadow, cubes, fetch / integer / size / offsets, LOD, anisotropy)
FEATURE_FAMILIES = ["depth-as-colour", "shadow-compare", "shadow-compare-targets", "shadow-compare-implicit-lod",
                    "depth-texture-mode", "cube-seamless", "cube-implicit-lod", "texel-fetch",
                    "texel-fetch-integer" + S.INT_UNITS, "texture-size" + S.INT_UNITS, "texture-offset",
                    "integer-textures" + S.INT_UNITS, "implicit-lod-nd", "texture-grad", "shader-bias",
                    "unit-bias-lod", "anisotropy"]


def test_registry_names_families_and_selection():
    reg = S.registry()
    names = [n for n, _, _ in reg]
    assert len(names) == len(set(names)) and len(reg) > 3000
    fams = {f for _, f, _ in reg}
    for f in ["2d-rgba8-filter-wrap-size", "mip-chains-1-13", "lod-parameters", "implicit-lod-2d", "formats-2d",
              "target-1D", "target-3D", "target-2D_ARRAY", "target-1D_ARRAY", "target-RECT", "target-CUBE",
              "stiff:huge-coords-repeat", "stiff:huge-coords-mirrored-repeat", "stiff:nan-inf-coords",
              "stiff:nan-inf-lods", "stiff:denormals", "stiff:lod-bias-16", "stiff:min-lod-gt-max-lod",
              "stiff:base-level-gt-max-level", "stiff:1x1-texture", "stiff:wide-16384",
              "stiff:float-specials-linear", "stiff:implicit-zero-derivatives", "stiff:cube-zero-edges-corners",
              ] + FEATURE_FAMILIES:
        assert f in fams, f
    assert set(S.EXPECTED_FAILURES) <= set(names)
    sel = S.select(reg, len(fams))
    assert {f for _, f, _ in sel} == fams            # one case of every family
    assert [e[0] for e in S.select(reg, 50)] == [e[0] for e in S.select(reg, 50)]
    # mip chains of 1 to 13 levels; the 16384-wide texture has 15
    levels = {len(S.build(e).client) for e in reg if e[1] == "mip-chains-1-13"}
    assert levels == set(range(1, 14))
    wide = S.build(next(e for e in reg if e[1] == "stiff:wide-16384"))
    assert wide.client[0].shape == (1, 16384, 4) and len(wide.client) == 15


def test_probe_timing_keyword(mesa_clean):
    rng = np.random.default_rng(0)
    tex = [rng.integers(0, 256, (4, 4, 4), dtype=np.uint8)]
    c = np.zeros((300, 4), np.float32)
    c[:, :2] = rng.uniform(0, 1, (300, 2))
    st = dict(min_filter="LINEAR", mag_filter="LINEAR")
    plain = probe_glsl(tex, st, [c], "textureLod(tex, c.xy, 0.0)")
    timed, secs = probe_glsl(tex, st, [c], "textureLod(tex, c.xy, 0.0)", timing=True)
    assert isinstance(plain, np.ndarray) and np.array_equal(plain.view(np.uint32), timed.view(np.uint32))
    assert 0 < secs < 10


def test_quick_slice_llvmpipe_exact(mesa_clean, tmp_path):
    entries = S.select(S.registry(), SLICE_CASES, SLICE_SEED)
    figs, failures = S.run_suite(entries)
    rows = [f.row() for f in figs]
    print("\n" + sampler_table(rows))
    new = [f for f in failures if not f[2].startswith("expected failure")]
    assert not new, new
    known = set(S.EXPECTED_FAILURES)
    for f in figs:
        assert f.raised == 0 or f.profile == "llvmpipe", (f.family, f.profile, "raised")
        if f.profile == "llvmpipe" and not set(f.inexact_cases) & known:
            assert f.exact == f.samples and f.max_diff == 0, f.row()
    ll = [f for f in figs if f.profile == "llvmpipe"]
    assert sum(f.cases + f.raised for f in ll) == SLICE_CASES
    spec = [f for f in figs if f.profile == "spec"]
    assert sum(f.cases for f in spec) == SLICE_CASES and 0 < sum(f.exact for f in spec) < sum(f.samples for f in spec)
    # the report: per-profile per-family table and the plot, in index.html and summary.json
    result = FamilyResult("sampler-suite (llvmpipe profile)", cases=SLICE_CASES,
                          compared=sum(f.samples for f in ll), agreed=sum(f.exact for f in ll), mismatches=failures)
    write(tmp_path, [result], {"reference": "llvmpipe"}, rows)
    page = (tmp_path / "index.html").read_text()
    assert "<svg" in page and "Sampler: error against run time" in page
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert len(summary["sampler"]) == len(rows) and {r["profile"] for r in summary["sampler"]} == {"llvmpipe", "spec"}
    xml.dom.minidom.parseString((tmp_path / "error_time.svg").read_text())


def test_expected_failures_still_fail_no_worse(mesa_clean):
    """Each EXPECTED_FAILURES case: still inexact (or raising), and not worse than its figures."""
    reg = {e[0]: e for e in S.registry()}
    _, failures = S.run_suite([reg[n] for n in S.EXPECTED_FAILURES], profiles=("llvmpipe",))
    assert {f[0] for f in failures} == set(S.EXPECTED_FAILURES)
    assert all(f[2] == "expected failure" for f in failures), [f for f in failures if f[2] != "expected failure"]


def test_svg_plot_handles_exact_and_off_scale_points():
    rows = [dict(family="a", profile="llvmpipe", cases=1, samples=10, exact_share=1.0, max_diff_255=0.0,
                 rmse_255=0.0, nonfinite_mismatches=0, soft_s_per_msample=2.0, mesa_s_per_msample=0.2),
            dict(family="a", profile="spec", cases=1, samples=10, exact_share=0.1, max_diff_255=1e40,
                 rmse_255=3.5, nonfinite_mismatches=2, soft_s_per_msample=1.5, mesa_s_per_msample=0.2)]
    svg = error_time_svg(rows)
    xml.dom.minidom.parseString(svg)
    assert svg.count("<circle") >= 2 and "off scale" in svg and "0 (exact)" in svg


def test_compare_int_counts_integer_units():
    ref = np.array([[1, 2, 3, 4], [0, 0, 0, 1], [4000000000, 0, 0, 0]], np.uint32)
    got = np.array([[1, 2, 3, 4], [0, 0, 0, 0], [3999999990, 0, 0, 0]], np.uint32)
    c = S.compare_int(ref, got)
    assert (c["samples"], c["exact"], c["max_diff"], c["sq_sum"], c["finite"], c["nonfinite"]) == (3, 1, 10.0, 101.0,
                                                                                                 12, 0)


def test_feature_families_slice_both_profiles(mesa_clean):
    """Two fixed-seed cases of every feature family: llvmpipe exact, the spec profile measured, nothing raises."""
    reg = [e for e in S.registry() if e[1] in FEATURE_FAMILIES]
    entries = S.select(reg, 2 * len(FEATURE_FAMILIES), SLICE_SEED)
    assert {e[1] for e in entries} == set(FEATURE_FAMILIES)
    figs, failures = S.run_suite(entries)
    assert not failures, failures
    by = {(f.profile, f.family): f for f in figs}
    for fam in FEATURE_FAMILIES:
        ll, sp = by[("llvmpipe", fam)], by[("spec", fam)]
        assert ll.exact == ll.samples > 0 and ll.max_diff == 0 and ll.raised == 0, ll.row()
        assert sp.samples == ll.samples and sp.raised == 0, sp.row()
        assert ll.mesa_seconds > 0 and sp.soft_seconds > 0
    assert all(isinstance(S.build(e), S.FeatureCase) for e in entries)
