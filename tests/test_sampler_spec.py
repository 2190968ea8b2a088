"""The ``spec`` sampler profile (pygl_soft.soft.sampler.spec) against textbook values.

Each test computes the GL 4.6 answer by hand (the formula and its numbers
in the test) and checks the profile gives it: the scale factor and exact
log2 LOD for known derivatives, the level choice at the switch points
(8.14.3, ties of the NEAREST mip filter rounding down), bilinear weights
(eq. 8.11), wrap Table 8.20, layer rounding, cube faces (Table 8.19), texel
decode (unorm, sRGB, snorm), completeness. The last tests check that the
spec and llvmpipe profiles differ only by small amounts where neither sits
on a rounding boundary, and that the profile switch dispatches.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from pygl_soft.formats import internal
from pygl_soft.soft.sampler import profiles
from pygl_soft.soft.sampler.spec import entry, filter as sfilter, lod, texels, wrap
from pygl_soft.soft.sampler.spec import sample, sample_implicit
from pygl_soft.soft.sampler.state import (CLAMP_TO_BORDER, CLAMP_TO_EDGE, LINEAR, MIRRORED_REPEAT, REPEAT,
                                          SamplerParams)

F32 = np.float32
RGBA8 = internal.lookup(0x8058)
RGBA32F = internal.lookup(0x8814)


def _params(**kw):
    return SamplerParams.from_dict(kw)


# ---------------------------------------------------------------- 8.14.1: scale factor, LOD
def test_scale_factor_and_exact_log2():
    # rho = max(sqrt(3^2 + 4^2), sqrt(0.6^2 + 0.8^2)) = 5; lambda = log2(5)
    rho = lod.scale_factor(np.array([[3.0, 4.0]]), np.array([[0.6, 0.8]]))
    assert rho[0] == 5.0
    assert lod.lambda_base(rho)[0] == math.log2(5.0) == 2.321928094887362
    # 3D: sqrt(2^2 + 3^2 + 6^2) = 7 in y
    assert lod.scale_factor(np.array([[1.0, 0, 0]]), np.array([[2.0, 3.0, 6.0]]))[0] == 7.0
    # zero derivatives: log2(0) = -inf (magnification)
    assert lod.lambda_base(np.array([0.0]))[0] == -np.inf


def test_quad_derivatives_of_the_probe_layout():
    """TR - TL and BL - TL per 2x2 quad, times the level-base size (16 x 8)."""
    c = np.zeros((2, 256, 2), F32)
    # quad 0: ds/dx = 1/4 (u: 4 texels), dt/dy = 3/8 (v: 3 texels) -> rho = 4, lambda = 2
    c[0, 1] = (0.25, 0)
    c[1, 0] = (0, 0.375)
    c[1, 1] = (0.25, 0.375)
    # quad 1: ds/dx = 3/16, dt/dx = 4/8 -> |(3, 4)| = 5
    c[0, 2], c[0, 3] = (0.5, 0.5), (0.5 + 3 / 16, 1.0)
    c[1, 2], c[1, 3] = (0.5, 0.5), (0.5 + 3 / 16, 1.0)
    lam = entry.quad_lambda_base(c.reshape(-1, 2), 256, (16, 8))
    assert lam[0] == lam[1] == lam[256] == lam[257] == 2.0
    assert lam[2] == math.log2(5.0)


def test_bias_and_lod_clamps():
    p = _params(lod_bias=0.75, min_lod=0.5, max_lod=3.0)
    got = lod.adjust_lambda(np.array([-10.0, 0.0, 1.0, 2.5, 10.0]), p)
    assert got.tolist() == [0.5, 0.75, 1.75, 3.0, 3.0]
    # bias clamped to MAX_TEXTURE_LOD_BIAS (16, measured on Mesa) -- not quantised
    assert lod.adjust_lambda(np.array([0.0]), _params(lod_bias=100.0))[0] == 16.0
    assert lod.adjust_lambda(np.array([0.0]), _params(lod_bias=-17.0))[0] == -16.0
    assert lod.adjust_lambda(np.array([0.0]), _params(lod_bias=1 / 1000))[0] == 1 / 1000


# ---------------------------------------------------------------- 8.14.3: level choice
def _sel(lams, **kw):
    p = _params(**kw)
    return lod.select_levels(np.asarray(lams, np.float64), p, 5, (16, 16))


def test_nearest_mip_level_at_the_switch_points():
    # d = base for lambda <= 1/2, else ceil(base + lambda + 1/2) - 1, at most q = 4
    lams = [-1, 0, 1e-300, 0.5, np.nextafter(0.5, 1), 1.0, 1.5, np.nextafter(1.5, 2), 2.5, 3.5, 4.5, 9, np.inf]
    is_min, d1, d2, w = _sel(lams, min_filter="NEAREST_MIPMAP_NEAREST", mag_filter="LINEAR")
    assert is_min.tolist() == [False, False] + [True] * 11  # c = 0
    assert d1.tolist() == [0, 0, 0, 0, 1, 1, 1, 2, 2, 3, 4, 4, 4]
    assert (d1 == d2).all() and (w == 0).all()
    # with BASE_LEVEL 1: lambda 1.5 -> ceil(1 + 1.5 + 0.5) - 1 = 2
    _, d1, _, _ = _sel([0.4, 1.5, 1.6], min_filter="NEAREST_MIPMAP_NEAREST", base_level=1)
    assert d1.tolist() == [1, 2, 3]


def test_linear_mip_levels_and_weight():
    lams = [0.25, 1.0, 1.75, 3.999, 4.0, 7.0]
    is_min, d1, d2, w = _sel(lams, min_filter="LINEAR_MIPMAP_LINEAR")
    assert d1.tolist() == [0, 1, 1, 3, 4, 4]
    assert d2.tolist() == [1, 2, 2, 4, 4, 4]
    assert w[:3].tolist() == [0.25, 0.0, 0.75]
    assert abs(w[3] - 0.999) < 1e-12
    # MAX_LEVEL 2 caps q
    _, d1, d2, _ = _sel([1.5, 2.5], min_filter="LINEAR_MIPMAP_LINEAR", max_level=2)
    assert d1.tolist() == [1, 2] and d2.tolist() == [2, 2]


def test_nan_lambda_is_magnification():
    is_min, d1, _, _ = _sel([np.nan], min_filter="LINEAR_MIPMAP_LINEAR")
    assert not is_min[0] and d1[0] == 0


# ---------------------------------------------------------------- 8.14.2: wrap, taps, weights
def test_wrap_table_8_20():
    i = np.array([-5, -1, 0, 3, 4, 5, 8])
    assert wrap.wrap_index(i, 4, REPEAT, False).tolist() == [3, 3, 0, 3, 0, 1, 0]
    assert wrap.wrap_index(i, 4, CLAMP_TO_EDGE, True).tolist() == [0, 0, 0, 3, 3, 3, 3]
    assert wrap.wrap_index(i, 4, CLAMP_TO_BORDER, True).tolist() == [-1, -1, 0, 3, 4, 4, 4]
    # (size - 1) - mirror(fmod(i, 2 size) - size): ... 3 2 1 0 | 0 1 2 3 | 3 2 1 0 | 0 ...
    assert wrap.wrap_index(i, 4, MIRRORED_REPEAT, True).tolist() == [3, 0, 0, 3, 3, 2, 0]
    assert wrap.wrap_index(i, 4, wrap.MIRROR_CLAMP_TO_EDGE, True).tolist() == [3, 0, 0, 3, 3, 3, 3]


def test_bilinear_weights_eq_8_11():
    # u = 1.75, v = 2.25 on a 4x4: i0 = 1, alpha = 0.25; j0 = 1, beta = 0.75
    u, v = np.array([1.75]), np.array([2.25])
    i0, i1, a, _, _ = wrap.linear_taps(u, 4, REPEAT)
    j0, j1, b, _, _ = wrap.linear_taps(v, 4, REPEAT)
    assert (i0[0], i1[0], a[0], j0[0], j1[0], b[0]) == (1, 2, 0.25, 1, 2, 0.75)
    # texel (i, j) = 10 j + i: 0.1875*11 + 0.0625*12 + 0.5625*21 + 0.1875*22 = 18.75
    tex = (10.0 * np.arange(4)[:, None] + np.arange(4)[None, :])[..., None] * np.ones(4)
    out = sfilter.filter_level(tex, [u, v], [REPEAT, REPEAT], LINEAR, np.zeros(4))
    assert out[0, 0] == 18.75
    # the same through the entry: s = 1.75 / 4, t = 2.25 / 4, RGBA32F, explicit LOD 0
    levels = [tex.astype(F32)]
    got = sample(levels, RGBA32F, dict(min_filter="LINEAR", mag_filter="LINEAR"),
                 np.array([[1.75 / 4, 2.25 / 4]], F32), np.zeros(1, F32))
    assert got[0].tolist() == [18.75] * 4


def test_border_and_clamp():
    tex = np.full((2, 2, 4), 1.0)
    # CLAMP_TO_BORDER at u = 0.25: taps -1 (border) and 0, alpha 0.75
    out = sfilter.filter_level(tex, [np.array([0.25]), np.array([1.0])], [CLAMP_TO_BORDER, CLAMP_TO_EDGE],
                               LINEAR, np.full(4, 0.5))
    assert out[0, 0] == 0.25 * 0.5 + 0.75 * 1.0


def test_zero_weight_inf_texel_makes_no_nan():
    tex = np.array([[[1.0] * 4, [np.inf] * 4]])  # 2x1
    out = sfilter.filter_level(tex, [np.array([0.5]), np.array([0.5])], [CLAMP_TO_EDGE] * 2, LINEAR, np.zeros(4))
    assert out[0, 0] == 1.0  # u = 0.5 is texel 0's centre: weight 0 on the Inf


def test_layers_round_half_up():
    assert wrap.layer_index(np.array([-1, 0.49, 0.5, 1.5, 2.5, 9, np.nan]), 3).tolist() == [0, 0, 1, 2, 2, 2, 0]


def test_cube_faces_table_8_19():
    face, s, t = wrap.cube_faces(np.array([[1.0, 0.5, -0.25], [0.2, -2.0, 1.0], [0.5, 0.5, -0.5]]))
    # +X: sc = -z, tc = -y, ma = 1; -Y: sc = x, tc = -z, ma = 2; tie -> z: -Z: sc = -x, tc = -y
    assert face.tolist() == [0, 3, 5]
    assert s.tolist() == [0.625, 0.55, 0.0] and t.tolist() == [0.25, 0.25, 0.0]


# ---------------------------------------------------------------- texel decode
def test_texel_decode_exact():
    assert texels.srgb_to_linear(np.array([0, 10, 128, 255])).tolist() == [
        0.0, 10 / 255 / 12.92, ((128 / 255 + 0.055) / 1.055) ** 2.4, 1.0]
    rgb565 = internal.lookup(0x8D62)
    v = texels.decode(rgb565, np.array([[31, 32, 1]], np.uint8))
    assert v[0].tolist() == [1.0, 32 / 63, 1 / 31, 1.0]
    snorm = internal.lookup(0x8F97)
    v = texels.decode(snorm, np.array([[-128, -127, 64, 127]], np.int8))
    assert v[0].tolist() == [-1.0, -1.0, 64 / 127, 1.0]
    l8 = internal.lookup(0x8040)
    assert texels.decode(l8, np.array([[51]], np.uint8))[0].tolist() == [0.2, 0.2, 0.2, 1.0]


# ---------------------------------------------------------------- entries
def test_magnification_switch_is_c_zero():
    """min LINEAR / mag NEAREST: lambda = 0 magnifies (nearest), the next double minifies."""
    tex = [np.array([[[0, 0, 0, 0], [255, 255, 255, 255]]], np.uint8)]  # 2x1
    st = dict(min_filter="LINEAR", mag_filter="NEAREST", wrap_s="CLAMP_TO_EDGE", wrap_t="CLAMP_TO_EDGE")
    c = np.array([[0.5, 0.5], [0.5, 0.5]], F32)  # u = 1.0: nearest texel 1, linear 50 / 50
    got = sample(tex, RGBA8, st, c, np.array([0.0, 1e-30], F32))
    assert got[0, 0] == 1.0 and got[1, 0] == 0.5


def test_incomplete_and_min_lod_above_max_lod():
    rng = np.random.default_rng(1)
    levels = [rng.integers(0, 256, (4 >> k, 4 >> k, 4), dtype=np.uint8) for k in range(3)]
    c = np.full((3, 2), 0.3, F32)
    lodv = np.array([0, 1, 5], F32)
    got = sample(levels, RGBA8, dict(min_filter="NEAREST_MIPMAP_NEAREST", base_level=2, max_level=1), c, lodv)
    assert (got == np.array([0, 0, 0, 1], F32)).all()
    assert (sample([], RGBA8, {}, c, lodv) == np.array([0, 0, 0, 1], F32)).all()
    # MIN_LOD 2 > MAX_LOD 1: the piecewise rule gives MAX_LOD above it, MIN_LOD otherwise
    st = dict(min_filter="NEAREST_MIPMAP_NEAREST", mag_filter="NEAREST", min_lod=2.0, max_lod=1.0)
    got = sample(levels, RGBA8, st, c, np.array([0.0, 1.5, 5.0], F32))
    # lambda = 2, 1, 1 -> levels 2 (1x1), 1, 1; s = t = 0.3 is texel (0, 0) on both
    want = np.array([levels[k][0, 0] / 255 for k in (2, 1, 1)]).astype(F32)
    assert np.array_equal(got, want)


def test_implicit_sample_matches_explicit_lambda():
    rng = np.random.default_rng(3)
    levels = [rng.integers(0, 256, (16 >> k, 16 >> k, 4), dtype=np.uint8) for k in range(5)]
    c = np.zeros((2, 256, 2), F32)
    c[:, :, 0] = np.arange(256) / 64.0   # ds/dx = 1/64: u steps 0.25 texel ... per pixel pair 1/4 * 16
    c[:, :, 1] = np.arange(2)[:, None] / 8.0
    c = c.reshape(-1, 2).astype(F32)
    st = dict(min_filter="LINEAR_MIPMAP_LINEAR", mag_filter="LINEAR")
    # rho = max(16/64, 16/8) = 2 -> lambda 1 everywhere
    imp = sample_implicit(levels, RGBA8, st, c, 256)
    exp = sample(levels, RGBA8, st, c, np.ones(len(c), F32))
    assert np.array_equal(imp, exp)


@pytest.mark.parametrize("fmt_enum,tol", [(0x8058, 2.01 / 255), (0x8814, 1e-5)])
def test_spec_and_llvmpipe_differ_only_slightly_on_random_case(fmt_enum, tol):
    """Trilinear at random interior coordinates and LODs away from the switch points."""
    fmt = internal.lookup(fmt_enum)
    rng = np.random.default_rng(20261212)
    levels = []
    for k in range(6):
        s = 32 >> k
        levels.append(rng.integers(0, 256, (s, s, 4), dtype=np.uint8) if fmt_enum == 0x8058
                      else rng.uniform(0, 1, (s, s, 4)).astype(F32))
    n = 4096
    c = rng.uniform(-1.5, 2.5, (n, 2)).astype(F32)
    lodv = rng.uniform(0.05, 5.5, n).astype(F32)
    st = dict(min_filter="LINEAR_MIPMAP_LINEAR", mag_filter="LINEAR", wrap_s="REPEAT", wrap_t="REPEAT")
    a = profiles.sample(levels, fmt, st, c, lodv, profile="llvmpipe")
    b = profiles.sample(levels, fmt, st, c, lodv, profile="spec")
    d = np.abs(a.astype(np.float64) - b)
    assert d.max() <= tol
    assert d.mean() < tol / 2


def test_profile_switch():
    rng = np.random.default_rng(5)
    levels = [rng.integers(0, 256, (4, 4, 4), dtype=np.uint8)]
    c = rng.uniform(0, 1, (512, 2)).astype(F32)
    st = dict(min_filter="LINEAR", mag_filter="LINEAR")
    assert np.array_equal(profiles.sample(levels, RGBA8, st, c, profile="spec"),
                          sample_implicit(levels, RGBA8, st, c, 256))
    with pytest.raises(ValueError):
        profiles.sample(levels, RGBA8, st, c, np.zeros(512, F32), profile="textbook")
    with pytest.raises(NotImplementedError):
        profiles.sample(levels, RGBA8, st, c[:, :1], target="1D")
