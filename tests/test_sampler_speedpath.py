"""The quad-plane fast path of ``texture()`` (sample2d._filter_aos_quads, filter8.filter_quads).

Its bits must equal the reference path's: :func:`sample_nd` with the same
per-sample level selection (``sel``), which filters with the int64 reference
formulas (:func:`.filter8.linear_taps`, :func:`.filter8.lerp8`). The level
selection itself is checked against the formula the fast path replaced
(rho^2 with :func:`flush_denormals` after every operation), and a few states
against llvmpipe.
"""
import numpy as np
import pytest

from conformance.bench_sampler import mip_chain, plane_coords
from conformance.probe import probe_glsl
from pygl_soft.core import enums as E
from pygl_soft.formats.internal import lookup
from pygl_soft.soft.linearf import flush_denormals
from pygl_soft.soft.sampler import sample2d
from pygl_soft.soft.sampler.implicit import expand_quads, ftz, implicit_levels, quad_rho2_grid
from pygl_soft.soft.sampler.lod import level_range
from pygl_soft.soft.sampler.plan import plan_for
from pygl_soft.soft.sampler.sample_nd import sample_nd
from pygl_soft.soft.sampler.state import SamplerParams

F32 = np.float32
RGBA8 = lookup(E.GL_RGBA8)
TRILINEAR = {"min_filter": "LINEAR_MIPMAP_LINEAR", "mag_filter": "LINEAR", "wrap_s": "REPEAT", "wrap_t": "REPEAT"}


def _ref_rho2_grid(coords, width, size):
    """The formula the fast rho^2 replaced: flush_denormals after every float32 operation."""
    W, H = size
    c = flush_denormals(np.asarray(coords, F32)).reshape(-1, width, 2)
    tl = c[0::2, 0::2]
    ddx = flush_denormals((c[0::2, 1::2] - tl).astype(F32))
    ddy = flush_denormals((c[1::2, 0::2] - tl).astype(F32))
    dim = np.array([W, H], F32)

    def sq(d):
        v = flush_denormals((d * dim).astype(F32))
        v = flush_denormals((v * v).astype(F32))
        return flush_denormals((v[..., 0] + v[..., 1]).astype(F32))

    a, b = sq(ddx), sq(ddy)
    return np.where(a > b, a, b).astype(F32)


def _reference(levels, params, coords, width):
    """sample_nd (the reference filters) with the level selection of texture()."""
    params = SamplerParams.from_dict(params)
    first = level_range(params, len(levels))[0]
    hb, wb = levels[first].shape[:2]
    with np.errstate(invalid="ignore", over="ignore"):
        rho2 = _ref_rho2_grid(coords, width, (wb, hb))
        sel = tuple(expand_quads(np.asarray(v).reshape(rho2.shape))
                    for v in implicit_levels(rho2.reshape(-1), params, len(levels)))
    return sample_nd(levels, RGBA8, params, coords, 0.0, target="2D", sel=sel)


def _fast(levels, params, coords, width):
    return plan_for("2D", RGBA8, params).sample(levels, coords, width=width)


def _same_bits(a, b):
    return np.array_equal(np.asarray(a, F32).view(np.uint32), np.asarray(b, F32).view(np.uint32))


def _chain(rng, w, h):
    from pygl_soft.soft.mipgen import generate_mipmaps

    base = rng.integers(0, 256, (h, w, 4), dtype=np.uint8)
    n = max(w, h).bit_length() - 1
    return [base] + [lv[0] for lv in generate_mipmaps(RGBA8, E.GL_TEXTURE_2D, base[None], n)]


def _special_floats(rng, n):
    """Coordinates mixing ordinary, tiny, denormal, huge, infinite and NaN values."""
    pool = np.array([0.0, -0.0, 1e-39, -1e-39, 1e-45, 2.0 ** -126, 1.0, -1.0, 0.5, 2.0 ** 20, -(2.0 ** 21),
                     2.0 ** 31, 1e30, np.inf, -np.inf, np.nan], F32)
    out = (rng.standard_normal((n, 2)) * 4).astype(F32)
    pick = rng.random((n, 2)) < 0.05
    out[pick] = rng.choice(pool, pick.sum())
    return out


def test_ftz_equals_flush_denormals():
    rng = np.random.default_rng(3)
    bits = rng.integers(0, 2 ** 32, 20000, dtype=np.uint64).astype(np.uint32)
    bits[:4000] &= np.uint32(0x807FFFFF)  # denormals and zeros of both signs
    x = bits.view(F32)
    assert _same_bits(ftz(x), flush_denormals(x))
    y = x.copy()
    assert _same_bits(ftz(y, inplace=True), flush_denormals(x))
    normal = np.array([1.0, -2.0, 0.0, np.nan], F32)
    assert ftz(normal) is normal  # nothing to flush: no copy


@pytest.mark.parametrize("seed", range(12))
def test_rho2_grid_equals_the_flush_every_step_formula(seed):
    # scales from 1e-40 to 1e2 (differences whose squares are denormal among them: the exact
    # fallback), special values, both memory orders of the (N, 2) coordinates
    rng = np.random.default_rng(seed)
    width = 32
    base = (rng.standard_normal((width * 8, 2)) * 10.0 ** rng.integers(-40, 3)).astype(F32)
    if seed % 2:
        base = _special_floats(rng, width * 8)
    for size in [(256, 256), (64, 8), (1, 1), (16384, 2)]:
        with np.errstate(invalid="ignore", over="ignore"):
            want = _ref_rho2_grid(base, width, size)
            assert _same_bits(quad_rho2_grid(base, width, size), want)
            assert _same_bits(quad_rho2_grid(ftz(base), width, size, flushed=True), want)
            assert _same_bits(quad_rho2_grid(np.asfortranarray(ftz(base)), width, size, flushed=True), want)


@pytest.mark.parametrize("rows", [(0, 24), (200, 232), (488, 512)])
def test_benchmark_coordinates_bits_equal_reference(rows):
    levels = mip_chain(np.random.default_rng(1))
    width = 512
    coords = plane_coords()[rows[0] * width:rows[1] * width]
    params = SamplerParams.from_dict(TRILINEAR)
    per_quad = implicit_levels(quad_rho2_grid(coords, width, (256, 256)).reshape(-1), params, len(levels))
    assert sample2d._quads_path(levels, params, per_quad)  # the fast path is the one tested
    assert _same_bits(_fast(levels, TRILINEAR, coords, width), _reference(levels, TRILINEAR, coords, width))


def _random_state(rng):
    state = {"min_filter": str(rng.choice(["LINEAR", "LINEAR_MIPMAP_NEAREST", "LINEAR_MIPMAP_LINEAR"])),
             "mag_filter": "LINEAR", "wrap_s": "REPEAT", "wrap_t": "REPEAT"}
    if rng.random() < 0.5:
        state["lod_bias"] = float(rng.choice([-1.5, -0.25, 0.3, 2.0]))
    if rng.random() < 0.3:
        state["min_lod"] = float(rng.uniform(-1, 3))
        state["max_lod"] = float(rng.uniform(0, 6))
    if rng.random() < 0.3:
        state["base_level"] = int(rng.integers(0, 3))
        state["max_level"] = int(rng.integers(1, 8))
    return state


def _random_coords(rng, width, rows, kind):
    y, x = np.mgrid[0:rows, 0:width].astype(F32)
    if kind == "perspective":
        z = (y / F32(rows) + F32(rng.uniform(0.02, 0.5))).astype(F32)
        c = np.stack([(x / F32(width) - F32(0.5)) / z, F32(rng.uniform(0.5, 4)) / z], -1)
    elif kind == "random":
        scale = F32(10.0 ** rng.uniform(-3, 1))
        c = rng.standard_normal((rows, width, 2)).astype(F32) * scale
    else:  # special values: NaN, infinities, denormals, huge values (the careful rounding)
        c = _special_floats(rng, rows * width).reshape(rows, width, 2)
    return np.ascontiguousarray(c, F32).reshape(-1, 2)


@pytest.mark.parametrize("seed", range(12))
def test_random_states_bits_equal_reference(seed):
    rng = np.random.default_rng(100 + seed)
    w, h = [(16, 16), (32, 8), (4, 64), (1, 2), (64, 64), (8, 1)][seed % 6]
    levels = _chain(rng, w, h)
    state = _random_state(rng)
    width, rows = int(rng.choice([8, 32, 64])), int(rng.choice([2, 6, 16]))
    for kind in ("perspective", "random", "special"):
        coords = _random_coords(rng, width, rows, kind)
        params = SamplerParams.from_dict(state)
        first = level_range(params, len(levels))[0]
        hb, wb = levels[first].shape[:2]
        with np.errstate(invalid="ignore", over="ignore"):
            per_quad = implicit_levels(quad_rho2_grid(coords, width, (wb, hb)).reshape(-1), params, len(levels))
        assert sample2d._quads_path(levels, params, per_quad)
        got, ref = _fast(levels, state, coords, width), _reference(levels, state, coords, width)
        assert _same_bits(got, ref), (state, kind, np.argwhere(got != ref)[:5])


def test_block_edges_and_partial_blocks():
    """More quad rows than one block, not a multiple of it (the last block is short)."""
    rng = np.random.default_rng(7)
    levels = _chain(rng, 64, 64)
    width = 64
    rows = 2 * (sample2d.QUAD_BLOCK // (4 * (width // 2))) + 6
    coords = _random_coords(rng, width, rows, "perspective")
    assert _same_bits(_fast(levels, TRILINEAR, coords, width), _reference(levels, TRILINEAR, coords, width))


def test_other_states_keep_their_path():
    """NPOT levels, CLAMP_TO_EDGE or NEAREST filters do not take the quad-plane path."""
    rng = np.random.default_rng(8)
    p = SamplerParams.from_dict(TRILINEAR)
    npot = [rng.integers(0, 256, (6, 10, 4), dtype=np.uint8)]
    sel = implicit_levels(np.ones(4, F32), p, 1)
    assert not sample2d._quads_path(npot, p, sel)
    clamp = SamplerParams.from_dict(dict(TRILINEAR, wrap_t="CLAMP_TO_EDGE"))
    assert not sample2d._quads_path(_chain(rng, 8, 8), clamp, sel)
    nearest = SamplerParams.from_dict(dict(TRILINEAR, mag_filter="NEAREST"))
    assert not sample2d._quads_path(_chain(rng, 8, 8), nearest, sel)


@pytest.mark.parametrize("seed", range(3))
def test_fast_path_equals_llvmpipe(mesa_clean, seed):
    rng = np.random.default_rng(200 + seed)
    levels = _chain(rng, [64, 32, 128][seed], [64, 16, 8][seed])
    state = TRILINEAR if seed == 0 else _random_state(rng)
    coords = _random_coords(rng, 256, 16, ["perspective", "random", "perspective"][seed])
    ref = probe_glsl(levels, state, [np.concatenate([coords, np.zeros_like(coords)], 1)], "texture(tex, c.xy)")
    assert _same_bits(_fast(levels, state, coords, 256), ref)


@pytest.mark.parametrize("huge", [False, True])
def test_filter_quads_equals_sample_packed(huge):
    """filter8.filter_quads on its own (bound computed, K = 1 and 2) against filter8.sample_packed."""
    from pygl_soft.soft.sampler import filter8
    from pygl_soft.soft.sampler.state import LINEAR, REPEAT

    rng = np.random.default_rng(9)
    levels = _chain(rng, 32, 16)
    padded = filter8.PaddedLevels(levels, 0, len(levels) - 1)
    packed = filter8.PackedLevels(levels, 0, len(levels) - 1)
    q = 37
    s = (rng.standard_normal((4, q)) * 3).astype(F32)
    t = (rng.standard_normal((4, q)) * 3).astype(F32)
    if huge:  # out of the magic-number range: the x86-conversion branch
        s[0, :5] = F32(2.0 ** 30)
        t[1, :3] = np.array([np.nan, np.inf, -3e9], F32)
    lv = rng.integers(0, len(levels), (2, q))
    got = filter8.filter_quads(padded, s, t, lv)
    for k in range(2):
        want = filter8.sample_packed(packed, s.reshape(-1), t.reshape(-1), np.broadcast_to(lv[k], (4, q)).reshape(-1),
                                     LINEAR, REPEAT, REPEAT)
        assert np.array_equal(got[k].reshape(-1), want)
    assert np.array_equal(filter8.filter_quads(padded, s, t, lv[:1])[0], got[0])


def test_fragment_groups_equals_the_division_formula():
    rng = np.random.default_rng(10)
    for w in (1, 2, 4, 8, 256, 512, 3, 6, 100):
        for idx in (np.arange(140000), rng.integers(-2 ** 40, 2 ** 40, 1001), np.array(7),
                    rng.integers(-1000, 1000, (3, 50)), np.arange(0)):
            x, y = idx % w, idx // w
            ref = (y // 2) * ((w + 3) // 4) + x // 4
            got = sample2d.fragment_groups(idx, w)
            assert got.shape == ref.shape and got.dtype == np.int64 and np.array_equal(got, ref), (w, idx.shape)


def test_padded_levels_built_once_per_scope():
    from pygl_soft.soft.sampler import filter8

    rng = np.random.default_rng(3)
    levels = [rng.integers(0, 256, (8 >> k, 8 >> k, 4), dtype=np.uint8) for k in range(4)]
    other = [lv.copy() for lv in levels]
    assert filter8.padded_levels(levels, 0, 1) is not filter8.padded_levels(levels, 0, 1)  # no scope: no memo
    with filter8.levels_scope():
        a = filter8.padded_levels(levels, 1, 2)
        assert filter8.padded_levels(levels, 1, 2) is a
        b = filter8.padded_levels(levels, 0, 3)          # a wider range: rebuilt over both
        assert b is not a and filter8.padded_levels(levels, 2, 3) is b
        assert filter8.padded_levels(other, 0, 3) is not b  # other texels at other addresses
        assert np.array_equal(b.texels, filter8.PaddedLevels(levels, 0, 3).texels)
    assert filter8.padded_levels(levels, 0, 3) is not b
