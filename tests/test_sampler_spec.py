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
    # implicit LOD on other targets / formats: derivs.sample_nd_implicit (llvmpipe), spec.sample_implicit
    from pygl_soft.soft.sampler.derivs import sample_nd_implicit
    lv1 = [levels[0][0]]
    assert np.array_equal(profiles.sample(lv1, RGBA8, st, c[:, :1], target="1D"),
                          sample_nd_implicit(lv1, RGBA8, st, c[:, :1], target="1D"))
    assert np.array_equal(profiles.sample(lv1, RGBA8, st, c[:, :1], target="1D", profile="spec"),
                          sample_implicit(lv1, RGBA8, st, c[:, :1], 256, target="1D"))
    # texture() with offsets needs a LOD stage to be unmodelled: with LINEAR / LINEAR
    # (no LOD computed) it is textureLodOffset at the base level
    with pytest.raises(NotImplementedError):
        profiles.sample(levels, RGBA8, dict(st, min_filter="LINEAR_MIPMAP_LINEAR"), c, target="2D", offsets=(1, 1))


def test_profile_switch_features():
    """Grad, bias, offsets, compare, fetch and size dispatch to the profile's functions."""
    from pygl_soft.soft.sampler.derivs import sample_nd_implicit
    from pygl_soft.soft.sampler.fetch import texel_fetch, texture_size
    from pygl_soft.soft.sampler.sample2d import fragment_groups
    from pygl_soft.soft.sampler.sample_nd import sample_nd

    rng = np.random.default_rng(8)
    levels = [rng.uniform(0, 1, (8 >> k, 8 >> k, 4)).astype(F32) for k in range(4)]
    c = rng.uniform(0, 1, (512, 2)).astype(F32)
    g = (rng.uniform(-0.2, 0.2, (512, 2)).astype(F32), rng.uniform(-0.2, 0.2, (512, 2)).astype(F32))
    st = dict(min_filter="LINEAR_MIPMAP_LINEAR", mag_filter="LINEAR")
    assert np.array_equal(profiles.sample(levels, RGBA32F, st, c, grads=g),
                          sample_nd_implicit(levels, RGBA32F, st, c, grads=g))
    assert np.array_equal(profiles.sample(levels, RGBA32F, st, c, grads=g, profile="spec"),
                          entry.sample_grad(levels, RGBA32F, st, c, *g))
    lodv = rng.uniform(0, 3, 512).astype(F32)
    assert np.array_equal(profiles.sample(levels, RGBA32F, st, c, lodv, offsets=(1, -2)),
                          sample_nd(levels, RGBA32F, st, c, lodv, groups=fragment_groups(np.arange(512)),
                                    offsets=(1, -2)))
    assert np.array_equal(profiles.sample(levels, RGBA32F, st, c, lodv, offsets=(1, -2), profile="spec"),
                          sample(levels, RGBA32F, st, c, lodv, offsets=(1, -2)))
    ic = rng.integers(-1, 9, (64, 2))
    il = rng.integers(0, 3, 64)
    assert np.array_equal(profiles.texel_fetch(levels, RGBA32F, ic, il), texel_fetch(levels, RGBA32F, ic, il))
    assert np.array_equal(profiles.texture_size(levels, il, profile="spec"), texture_size(levels, il))


# ---------------------------------------------------------------- 8.14.2: texel offsets
def test_offsets_added_to_integer_locations():
    # NEAREST: i = wrap(floor(u) + o). u = -7 (s = -0.875 on 8 texels), o = -8 -> -15;
    # MIRRORED_REPEAT on 8: fmod(-15, 16) - 8 = -7 -> mirror 6 -> 7 - 6 = 1
    i, inside = wrap.nearest_taps(np.array([-7.0]), 8, MIRRORED_REPEAT, -8)
    assert i[0] == 1 and inside[0]
    # v = -1 on 4 texels, o = +7 -> 6 -> 3 - mirror(6 - 4) = 1 (the float mirror of
    # t + 7/4 = 1.5 lands on the boundary 2: llvmpipe reads texel 2 there)
    assert wrap.nearest_taps(np.array([-1.0]), 4, MIRRORED_REPEAT, 7)[0][0] == 1
    # LINEAR: i0 = floor(u - 1/2) + o, alpha unchanged: u = 1.75, o = 3 on 4 texels, REPEAT
    i0, i1, a, _, _ = wrap.linear_taps(np.array([1.75]), 4, REPEAT, 3)
    assert (i0[0], i1[0], a[0]) == (0, 1, 0.25)     # 1 + 3 = 4 -> 0, 5 -> 1
    # CLAMP_TO_BORDER: the offset can move a tap into the border
    _, _, _, in0, in1 = wrap.linear_taps(np.array([3.75]), 4, CLAMP_TO_BORDER, 1)
    assert not in0[0] and not in1[0]


@pytest.mark.parametrize("flt", ["NEAREST", "LINEAR"])
def test_offset_equals_shifted_coordinates_under_repeat(flt):
    """Under REPEAT an offset o is a shift of o / size (exact for power-of-two sizes)."""
    rng = np.random.default_rng(11)
    levels = [rng.uniform(0, 1, (4, 8, 4)).astype(F32)]
    c = rng.uniform(-1, 2, (256, 2)).astype(F32)
    st = dict(min_filter=flt, mag_filter=flt, wrap_s="REPEAT", wrap_t="REPEAT")
    off = sample(levels, RGBA32F, st, c, np.zeros(256, F32), offsets=(-3, 2))
    shifted = (c + np.array([-3 / 8, 2 / 4], F32)).astype(F32)
    plain = sample(levels, RGBA32F, st, shifted, np.zeros(256, F32))
    assert np.allclose(off, plain, rtol=0, atol=1e-6)


# ---------------------------------------------------------------- 8.23.1: depth compare, depth mode
D16 = internal.lookup(0x81A5)
D32F = internal.lookup(0x8CAC)


def test_depth_decode_and_mode_table():
    st = np.array([[0], [65535], [13107]], np.uint16)
    assert texels.depth_decode(D16, st).tolist() == [0.0, 1.0, 13107 / 65535]
    lv = [np.array([[[13107]]], np.uint16)]                     # D = 0.2, 1x1
    c = np.full((1, 2), 0.5, F32)
    want = {None: [0.2, 0.2, 0.2, 1.0], "LUMINANCE": [0.2, 0.2, 0.2, 1.0], "INTENSITY": [0.2] * 4,
            "ALPHA": [0.0, 0.0, 0.0, 0.2], "RED": [0.2, 0.0, 0.0, 1.0]}
    st = dict(min_filter="NEAREST", mag_filter="NEAREST")
    for mode, w in want.items():
        got = sample(lv, D16, st, c, np.zeros(1, F32), depth_mode=mode)
        assert got[0].tolist() == np.array(w, F32).tolist(), mode


def test_compare_per_texel_then_filter():
    """2x1 depths (0.2, 0.8) at the centre u = 1: weights 1/2, 1/2 of the 0 / 1 results."""
    lv = [np.array([[[0.2], [0.8]]], F32)]
    st = dict(min_filter="LINEAR", mag_filter="LINEAR", wrap_s="CLAMP_TO_EDGE", wrap_t="CLAMP_TO_EDGE")
    c = np.full((5, 2), 0.5, F32)
    ref = np.array([0.5, 0.1, 0.9, np.nan, 0.8], F32)
    got = sample(lv, D32F, st, c, np.zeros(5, F32), compare=("LEQUAL", ref))[:, 0]
    # 0.5 <= 0.2: 0, 0.5 <= 0.8: 1 -> 0.5 (a filtered depth 0.5 compared would give 1)
    assert got.tolist() == [0.5, 1.0, 0.0, 0.0, 0.5]
    ne = sample(lv, D32F, st, c, np.zeros(5, F32), compare=("NOTEQUAL", ref))[:, 0]
    assert ne.tolist() == [1.0, 1.0, 1.0, 1.0, 0.5]         # NaN != D is true


def test_compare_reference_clamp_fixed_point_only():
    # D = 1.0 stored: ref 1.5 clamps to 1 for unorm depth (1 <= 1 true), not for float depth
    c = np.full((1, 2), 0.5, F32)
    st = dict(min_filter="NEAREST", mag_filter="NEAREST")
    ref = np.array([1.5], F32)
    unorm = sample([np.array([[[65535]]], np.uint16)], D16, st, c, np.zeros(1, F32), compare=("LEQUAL", ref))
    flt = sample([np.array([[[1.0]]], F32)], D32F, st, c, np.zeros(1, F32), compare=("LEQUAL", ref))
    assert unorm[0, 0] == 1.0 and flt[0, 0] == 0.0
    # the depth border: the border colour's red, clamped for fixed-point depth
    assert texels.depth_border(D16, (1.5, 0, 0, 0)).tolist() == [1.0] * 4
    assert texels.depth_border(D32F, (1.5, 0, 0, 0)).tolist() == [1.5] * 4


# ---------------------------------------------------------------- 8.13.1: seamless cube maps
def _face_cube(size=2):
    """RGBA32F cube whose face k holds k everywhere (one level)."""
    return [np.broadcast_to(np.arange(6, dtype=F32)[:, None, None, None], (6, size, size, 4)).copy()]


def test_seamless_corner_is_the_average_of_three():
    """(1, 1, 1) on a 2x2 face: +Z (ties: z), footprint texels (1, -1), (2, -1), (1, 0), (2, 0).

    (1, 0) is +Z's own texel (4); (2, 0) lies past +Z's +x edge: +X (0); (1, -1)
    past its top edge (tc = -1 is y = +1): +Y (2); (2, -1) is the corner: the
    average of +Z, +X and +Y = 2. Bilinear weights 1/4 each: (4 + 0 + 2 + 2) / 4 = 2.
    """
    st = dict(min_filter="LINEAR", mag_filter="LINEAR")
    d = np.array([[1.0, 1.0, 1.0]], F32)
    got = sample(_face_cube(), RGBA32F, st, d, np.zeros(1, F32), target="CUBE", seamless=True)
    assert got[0].tolist() == [2.0] * 4
    # without seamless filtering the face's own (clamped) texels only
    plain = sample(_face_cube(), RGBA32F, dict(st, wrap_s="CLAMP_TO_EDGE", wrap_t="CLAMP_TO_EDGE"), d,
                   np.zeros(1, F32), target="CUBE")
    assert plain[0].tolist() == [4.0] * 4


def test_seamless_edge_takes_the_adjacent_face():
    """(1, -0.999, 0): +X, s = 1/2, t = (0.999 + 1) / 2 on 2x2 faces.

    u = 1: taps i = 0, 1 with weights 1/2 (both on the face); v = 2t = 1.999: taps
    j = 1 (own face, 0) and j = 2, past the edge towards -y: -Y (face 3), with
    weight beta = v - 1/2 - 1. The result is 3 beta.
    """
    st = dict(min_filter="LINEAR", mag_filter="LINEAR")
    d = np.array([[1.0, -0.999, 0.0]], F32)
    got = sample(_face_cube(), RGBA32F, st, d, np.zeros(1, F32), target="CUBE", seamless=True)
    beta = 2.0 * (0.5 * (float(F32(0.999)) + 1.0)) - 1.5
    assert got[0, 0] == F32(3.0 * beta)


def test_seamless_neighbour_is_the_nearest_texel_across_the_edge():
    """Every border location next to a face maps to the adjacent face's texel nearest in angle."""
    S = 4
    tex = np.arange(6 * S * S, dtype=np.float64).reshape(6, S, S, 1)
    face, i, j = [], [], []
    for f in range(6):
        for k in range(S):
            for (ii, jj) in ((-1, k), (S, k), (k, -1), (k, S)):
                face.append(f)
                i.append(ii)
                j.append(jj)
    face, i, j = np.array(face), np.array(i), np.array(j)
    got = wrap.seamless_texel(tex, face, i, j)[:, 0].astype(np.int64)
    # brute force: the border texel centre's direction against every texel centre of every face
    def centre_dirs(fc, ii, jj):
        dv = wrap.face_direction(fc, (2.0 * ii + 1) / S - 1, (2.0 * jj + 1) / S - 1)
        return dv / np.linalg.norm(dv, axis=1, keepdims=True)
    bd = centre_dirs(face, i, j)
    af, aj, ai = np.meshgrid(np.arange(6), np.arange(S), np.arange(S), indexing="ij")
    all_d = centre_dirs(af.ravel(), ai.ravel(), aj.ravel())
    own = af.ravel()[None, :] == face[:, None]
    score = np.where(own, -np.inf, bd @ all_d.T)
    assert np.array_equal(got, np.argmax(score, axis=1))   # tex's value is the flat texel index


def test_seamless_corner_compare_averages_compared_texels():
    lv = [np.broadcast_to(np.array([0.1, 0.9, 0.1, 0.9, 0.1, 0.9], F32)[:, None, None, None], (6, 2, 2, 1)).copy()]
    st = dict(min_filter="LINEAR", mag_filter="LINEAR")
    d = np.array([[1.0, 1.0, 1.0]], F32)   # +Z own 0.1; +X 0.1; +Y 0.1; corner avg of +Z, +X, +Y
    got = sample(lv, D32F, st, d, np.zeros(1, F32), target="CUBE", seamless=True,
                 compare=("LESS", np.array([0.5], F32)))
    assert got[0, 0] == 0.0     # 0.5 < 0.1 nowhere
    lv[0][2] = 0.9              # +Y now 0.9: taps (1,-1) -> 1, corner -> 1/3, own 0, +X 0
    got = sample(lv, D32F, st, d, np.zeros(1, F32), target="CUBE", seamless=True,
                 compare=("LESS", np.array([0.5], F32)))
    assert abs(got[0, 0] - 0.25 * (1 + 1 / 3)) < 1e-7


# ---------------------------------------------------------------- 8.14.1: textureGrad, bias, cube, anisotropy
def _level_chain(size=16):
    """RGBA32F 2D chain whose level k holds k: LINEAR_MIPMAP_LINEAR returns lambda (clamped)."""
    out, k = [], 0
    while size >> k:
        out.append(np.full((size >> k, size >> k, 4), k, F32))
        k += 1
    return out


def test_texture_grad_lambda_and_shader_bias():
    levels = _level_chain()
    st = dict(min_filter="LINEAR_MIPMAP_LINEAR", mag_filter="LINEAR")
    c = np.full((3, 2), 0.5, F32)
    # rho = max(|(1/4, 0)| * 16, |(0, 1/16)| * 16) = 4 -> lambda 2; (3/16, 4/16) -> |(3, 4)| = 5
    ddx = np.array([[0.25, 0], [0.25, 0], [3 / 16, 4 / 16]], F32)
    ddy = np.array([[0, 1 / 16], [0, 1 / 16], [0, 0]], F32)
    got = entry.sample_grad(levels, RGBA32F, st, c, ddx, ddy)[:, 0]
    assert got[0] == 2.0 and got[2] == F32(math.log2(5.0))
    # texture(.., bias): lambda_base + bias (+ TEXTURE_LOD_BIAS + unit bias), one clamp
    g = entry.sample_grad(levels, RGBA32F, dict(st, lod_bias=0.25), c, ddx, ddy, unit_bias=0.5)[:, 0]
    assert g[0] == 2.75
    # 2 + clamp(10 + 10 - 3, -16, 16) = 18
    assert lod.adjust_lambda(np.array([2.0]), _params(lod_bias=10.0), shader_bias=10.0, unit_bias=-3.0)[0] == 18.0


def test_implicit_shader_bias_per_sample():
    levels = _level_chain()
    c = np.zeros((2, 256, 2), F32)
    c[:, :, 0] = np.arange(256) / 64.0        # ds/dx = 1/64 -> 1/4 texel; dt/dy = 1/8 -> 2 texels: lambda 1
    c[:, :, 1] = np.arange(2)[:, None] / 8.0
    c = c.reshape(-1, 2).astype(F32)
    bias = np.where(np.arange(512) % 2, 0.5, -2.0).astype(F32)
    got = sample_implicit(levels, RGBA32F, dict(min_filter="LINEAR_MIPMAP_LINEAR", mag_filter="LINEAR"), c, 256,
                          bias=bias)[:, 0]
    # lambda 1 + 0.5 = 1.5 (minified, blend 1.5); 1 - 2 = -1: magnified, level 0
    assert set(got[1::2].tolist()) == {1.5} and set(got[0::2].tolist()) == {0.0}


def test_cube_face_derivatives_chain_rule():
    v = np.array([[0.2, 0.3, 1.0], [-2.0, 0.5, 0.25]])
    h = 1e-6
    for k in range(3):
        dv = np.zeros((2, 3))
        dv[:, k] = 1.0
        fdx, _ = lod.cube_face_derivatives(v, dv, dv)
        _, s0, t0 = wrap.cube_faces(v)
        _, s1, t1 = wrap.cube_faces(v + h * dv)
        assert np.allclose(fdx, np.stack([(s1 - s0) / h, (t1 - t0) / h], 1), atol=1e-5)
    # +Z, x = 0.2, z = 1: s = (x / z + 1) / 2 -> ds/dx = 1 / (2 z) = 0.5
    fdx, _ = lod.cube_face_derivatives(v[:1], np.array([[1.0, 0, 0]]), np.zeros((1, 3)))
    assert fdx[0].tolist() == [0.5, 0.0]


def test_aniso_ext_reference_formula():
    ddx = np.array([[8.0, 0], [8.0, 0], [0, 1.0], [3.0, 4.0], [0, 0]])
    ddy = np.array([[0, 2.0], [0, 2.0], [0, 0], [0, 1.0], [0, 0]])
    n, lam, along_x = lod.aniso_ext(ddx, ddy, 16.0)
    # Pmax 8, Pmin 2 -> N 4, lambda log2(8 / 4) = 1; Pmin 0 -> N = maxAniso; (5, 1) -> N 5
    assert n.tolist() == [4, 4, 16, 5, 1]
    assert lam[:2].tolist() == [1.0, 1.0] and lam[3] == 0.0 and lam[4] == -np.inf
    assert along_x.tolist() == [True, True, True, True, False]   # Px > Py (else along y)
    n2, lam2, _ = lod.aniso_ext(ddx[:1], ddy[:1], 2.9)       # N capped at floor(2.9) = 2
    assert n2[0] == 2 and lam2[0] == 2.0


def test_aniso_probes_average_along_the_major_axis():
    """A 1-texel-high stripe texture: 4 probes at x + (-1/2 + i/5) dPdx, i = 1..4, averaged."""
    tex = np.zeros((1, 64, 4), F32)
    tex[0, :, 0] = np.arange(64)
    levels = [np.repeat(tex, 64, axis=0)]
    st = dict(min_filter="NEAREST", mag_filter="NEAREST")
    c = np.array([[0.5, 0.5]], F32)
    ddx, ddy = np.array([[8 / 64, 0]], F32), np.array([[0, 2 / 64]], F32)
    got = entry.sample_aniso(levels, RGBA32F, st, c, 16.0, grads=(ddx, ddy))
    # u = 32 + 8 (-1/2 + i/5) -> 29.6, 31.2, 32.8, 34.4 -> texels 29, 31, 32, 34
    assert got[0, 0] == (29 + 31 + 32 + 34) / 4


# ---------------------------------------------------------------- texelFetch, textureSize, integer textures
def test_texel_fetch_exact_and_out_of_range():
    rng = np.random.default_rng(2)
    levels = [rng.integers(0, 256, (4 >> k, 8 >> k, 4), dtype=np.uint8) for k in range(3)]
    co = np.array([[1, 2], [7, 3], [8, 0], [-1, 0], [3, 1], [1, 1], [0, 0]])
    lodv = np.array([0, 0, 0, 0, 1, 3, -1])
    got = entry.texel_fetch(levels, RGBA8, co, lodv)
    assert np.array_equal(got[0], (levels[0][2, 1] / 255).astype(F32))
    assert np.array_equal(got[1], (levels[0][3, 7] / 255).astype(F32))
    assert np.array_equal(got[4], (levels[1][1, 3] / 255).astype(F32))
    assert (got[[2, 3, 5, 6]] == 0).all()                    # outside the image or the levels: zero
    # BASE_LEVEL 1: lod 0 is level 1; offsets added before the bounds test
    got = entry.texel_fetch(levels, RGBA8, np.array([[2, 0], [3, 1]]), 0, base_level=1, offsets=(1, 1))
    assert np.array_equal(got[0], (levels[1][1, 3] / 255).astype(F32)) and (got[1] == 0).all()


def test_texture_size_per_level():
    levels = [np.zeros((3, 5 >> k or 1, 13 >> k or 1, 4), np.uint8) for k in range(4)]   # 2D array, 3 layers
    got = entry.texture_size(levels, np.array([0, 1, 2, 3, 4, -1]), target="2D_ARRAY")
    assert got.tolist() == [[13, 5, 3], [6, 2, 3], [3, 1, 3], [1, 1, 3], [0, 0, 0], [0, 0, 0]]
    got = entry.texture_size(levels, np.array([0, 1, 2]), target="2D_ARRAY", base_level=1, max_level=2)
    assert got.tolist() == [[6, 2, 3], [3, 1, 3], [0, 0, 0]]
    cube = [np.zeros((6, 8 >> k, 8 >> k, 4), np.uint8) for k in range(4)]
    assert entry.texture_size(cube, np.array([0, 2]), target="CUBE").tolist() == [[8, 8], [2, 2]]


def test_integer_textures_nearest_border_incomplete():
    u8 = internal.lookup(0x8D7C)          # RGBA8UI
    tex = [np.arange(8 * 4 * 4, dtype=np.uint8).reshape(4, 8, 4)]
    c = np.array([[0.5 / 8, 0.5 / 4], [1.1, 0.5]], F32)
    st = dict(min_filter="NEAREST", mag_filter="NEAREST", wrap_s="CLAMP_TO_BORDER", wrap_t="CLAMP_TO_BORDER")
    got = entry.sample_integer(tex, u8, st, c, np.zeros(2, F32), border_color_i=(300, -5, 7, 1))
    assert got.dtype == np.uint32
    assert got[0].tolist() == tex[0][0, 0].tolist()
    assert got[1].tolist() == [255, 255, 7, 1]                # words clamped to 8 bits (-5 is 0xFFFFFFFB)
    # GL min filter NEAREST: level_base only (no mipmapping), whatever the LOD
    two = tex + [np.full((2, 4, 4), 9, np.uint8)]
    assert entry.sample_integer(two, u8, st, c[:1], np.array([3.0], F32))[0].tolist() == tex[0][0, 0].tolist()
    lin = entry.sample_integer(tex, u8, dict(st, mag_filter="LINEAR"), c, np.zeros(2, F32))
    assert lin.tolist() == [[0, 0, 0, 1]] * 2                 # incomplete (8.17)


def test_seamless_spec_agrees_with_llvmpipe_away_from_rounding():
    """RGBA32F seamless LINEAR at LOD 0 on edge / corner directions: the two profiles agree to float32 rounding.

    llvmpipe's seamless filter (cube.seamless_linear, bit-exact against Mesa)
    also takes the adjacent faces' texels and the average of three at a corner,
    so apart from its float32 arithmetic it is the spec's rule.
    """
    from pygl_soft.soft.sampler.sample2d import fragment_groups
    from pygl_soft.soft.sampler.sample_nd import sample_nd

    rng = np.random.default_rng(4)
    levels = [rng.uniform(-3, 3, (6, 4, 4, 4)).astype(F32)]
    n = 2048
    d = (rng.uniform(0.6, 1, (n, 3)) * rng.choice([-1, 1], (n, 3))).astype(F32)
    d[np.arange(n), rng.integers(0, 3, n)] = rng.choice(np.array([-1, 1], F32), n)   # near edges and corners
    st = dict(min_filter="LINEAR", mag_filter="LINEAR")
    a = sample_nd(levels, RGBA32F, st, d, np.zeros(n, F32), target="CUBE", groups=fragment_groups(np.arange(n)),
                  seamless=True)
    b = sample(levels, RGBA32F, st, d, np.zeros(n, F32), target="CUBE", seamless=True)
    assert np.abs(a.astype(np.float64) - b).max() < 1e-5
