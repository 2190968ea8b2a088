"""Level of detail against llvmpipe: ``texture()``, bias, ``textureGrad``, ``textureLod`` on every non-cube target.

pygl_soft's :func:`pygl_soft.soft.sampler.derivs.sample_nd_implicit` and
llvmpipe (conformance/probe.py ``probe_glsl``) sample the same client data
at the same float32 inputs; results are compared bitwise. Implicit
derivatives come from the probe's fragment layout (2x2 quads of random
derivatives, sample ``i`` at pixel ``(i % 256, i // 256)``).
"""
from __future__ import annotations

import numpy as np
import pytest

import test_sampler_formats as TF
from conformance import sampler_suite as suite
from conformance.probe import probe_glsl
from conformance.sampler_data import pad4 as _pad4
from conformance.sampler_data import report
from pygl_soft.soft.sampler.derivs import compute_rho, select_lod, sample_nd_implicit, unit_bias_total
from pygl_soft.soft.sampler.lod import select_levels
from pygl_soft.soft.sampler.state import SamplerParams

pytestmark = pytest.mark.mesa
F32 = np.float32

#: target -> (coordinate swizzle, gradient swizzle, filtered dimensions)
SWZ = {"1D": ("c.x", "x", 1), "2D": ("c.xy", "xy", 2), "3D": ("c.xyz", "xyz", 3),
       "1D_ARRAY": ("c.xy", "x", 1), "2D_ARRAY": ("c.xyz", "xy", 2)}
#: target -> (level 0 size x first, layers)
SIZES = {"1D": ((16,), None), "2D": ((8, 4), None), "3D": ((8, 4, 4), None),
         "1D_ARRAY": ((16,), 3), "2D_ARRAY": ((8, 4), 3)}
SPECIALS = np.array([0, -0.0, np.inf, -np.inf, np.nan, 1e30, 1e20, 1e-30, 1e-40, 3e38, 1e-3], F32)


def quad_coords(rng, k, d, rows=4, lo=-10.0, hi=2.0):
    """(rows * 512, k) coordinates in 2x2 quads of random derivatives (the layer not differentiated)."""
    shape = (rows, 128)
    base = rng.uniform(-1.5, 2.5, shape + (k,)).astype(F32)
    sc = (2.0 ** rng.uniform(lo, hi, shape + (1,))).astype(F32)
    dx = (rng.uniform(-1, 1, shape + (k,)) * sc).astype(F32)
    dy = (rng.uniform(-1, 1, shape + (k,)) * sc).astype(F32)
    dx[..., d:] = 0
    dy[..., d:] = 0
    c = np.zeros((rows * 2, 256, k), F32)
    c[0::2, 0::2], c[0::2, 1::2] = base, base + dx
    c[1::2, 0::2], c[1::2, 1::2] = base + dy, base + dx + dy
    c = c.reshape(-1, k)
    if k > d:
        c[:, d] = rng.choice(np.array([-1, 0, 0.5, 1, 1.5, 2, 7], F32), len(c))
    return c


def make_levels(rng, name, target):
    dims, layers = SIZES[target]
    cl = TF.client_levels(rng, name, dims)
    if layers is not None:  # arrays: every level keeps the layer count
        comps = TF.FORMATS[name][3]
        cl = [np.stack([TF.client_levels(rng, name, lv.shape[-2::-1] if comps else lv.shape[::-1])[0]
                        for _ in range(layers)]) for lv in cl]
    f, st = TF.stored_levels(name, cl)
    return cl, f, st


def run(name, target, state, mode, rng, *, unit_bias=0.0, special=False):
    """Sample on both sides (the case: :func:`conformance.sampler_suite.lod_case`); returns (figures, ref, got).

    ``mode``: 'implicit' texture(), 'bias' texture(.., bias), 'grad' textureGrad,
    'lod' textureLod; ``special`` mixes NaN / Inf / huge values into the
    coordinates (implicit: they make the quad's derivatives special), biases,
    LODs or gradients.
    """
    case = suite.lod_case("", "", name, target, state, mode, unit_bias, special, rng=rng)
    ref = suite.probe_feature(case)
    got = case.soft["llvmpipe"]()
    return TF.figures(ref, got), ref, got


def _report(case_id, figs):
    return report(case_id, *figs)


FILTERS = [("LINEAR_MIPMAP_LINEAR", "LINEAR"), ("NEAREST_MIPMAP_NEAREST", "LINEAR"),
           ("LINEAR_MIPMAP_NEAREST", "NEAREST"), ("LINEAR", "NEAREST"), ("NEAREST_MIPMAP_LINEAR", "NEAREST")]
FORMATS = ["RGBA8", "RGB565", "SRGB8_ALPHA8", "RGBA16F", "RGBA32F"]


@pytest.mark.parametrize("target", list(SWZ))
@pytest.mark.parametrize("name", FORMATS)
def test_targets_formats(mesa_clean, name, target):
    """texture(), texture(.., bias), textureGrad: every non-cube target and format family, mixed filters."""
    failures = []
    for i, (mn, mg) in enumerate(FILTERS):
        wrap = ("REPEAT", "CLAMP_TO_EDGE", "MIRRORED_REPEAT")[i % 3]
        for mode in ("implicit", "bias", "grad"):
            rng = np.random.default_rng(TF._seed("lod", name, target, mn, mg, mode))
            state = dict(min_filter=mn, mag_filter=mg, wrap_s=wrap, wrap_t=wrap, wrap_r=wrap)
            r = _report(f"{name}-{target}-{mn}-{mg}-{wrap}-{mode}", run(name, target, state, mode, rng)[0])
            if r:
                failures.append(r)
    assert not failures, "\n".join(failures)


#: (sampler state, unit LOD bias)
LOD_STATES = [
    (dict(lod_bias=1.5), 0.0), (dict(lod_bias=-2.3), 0.0), (dict(lod_bias=16), 16.0), (dict(lod_bias=40), 0.0),
    (dict(lod_bias=-40), -3.0), (dict(min_lod=1.5), 0.5), (dict(max_lod=2.2), -1.0),
    (dict(min_lod=2.5, max_lod=-1), 0.0), (dict(min_lod=1, max_lod=1), 2.0), (dict(min_lod=-1, max_lod=0), 0.0),
    (dict(min_lod=3, max_lod=1.5), 0.0), (dict(base_level=1), 0.0), (dict(base_level=1, max_level=2), 1.0),
    (dict(max_level=0), 0.0), (dict(base_level=2, max_level=2), 0.0), (dict(max_lod=14.9), 0.0),
    (dict(max_lod=15), 0.0), (dict(max_lod=0), 0.0), (dict(max_lod=-0.5), 0.0), (dict(lod_bias=0.001), -0.001),
    (dict(lod_bias=0.3, min_lod=0.7, max_lod=2.5), 17.0), (dict(lod_bias=0.5), -0.5),
]


@pytest.mark.parametrize("i", range(len(LOD_STATES)))
def test_lod_state(mesa_clean, i):
    """Sampler + unit LOD bias (each clamped to +-16, summed), MIN/MAX_LOD (also MIN > MAX), BASE/MAX_LEVEL.

    Every mode, with special inputs too: NaN / Inf / huge / denormal biases, LODs and
    gradients, and NaN / Inf coordinates under texture() (there only with equal min and mag
    image filters: the float path's handling of NaN coordinates with mixed filters is
    sample_nd's, not the LOD's).
    """
    extra, ub = LOD_STATES[i]
    failures = []
    for name, target in (("RGBA8", "2D"), ("RGBA32F", "2D"), ("RGBA8", "1D"), ("RGBA32F", "3D")):
        for mn, mg in (("LINEAR_MIPMAP_LINEAR", "NEAREST"), ("NEAREST_MIPMAP_NEAREST", "NEAREST")):
            for mode in ("implicit", "bias", "grad", "lod"):
                for special in (False, True):
                    if special and mode == "implicit" and name != "RGBA8" and mn.split("_")[0] != mg:
                        continue
                    rng = np.random.default_rng(TF._seed("lodstate", i, name, target, mn, mode, special))
                    state = dict(min_filter=mn, mag_filter=mg, **extra)
                    figs, ref, got = run(name, target, state, mode, rng, unit_bias=ub, special=special)
                    r = _report(f"lodstate{i}-{name}-{target}-{mn}-{mode}-{'special' if special else 'plain'}",
                                figs)
                    if r:
                        failures.append(r)
    assert not failures, "\n".join(failures)


# ---------------------------------------------------------------- named extreme cases on level-valued textures

def level_texture(target, size, layers=None):
    """RGBA32F chain whose level k holds k everywhere: the LINEAR_MIPMAP_LINEAR result is lambda clamped."""
    out, sizes, k = [], list(size), 0
    while True:
        shape = tuple(reversed(sizes))
        if layers is not None:
            shape = (layers,) + shape
        out.append(np.full(shape + (4,), k, F32))
        if all(s == 1 for s in sizes):
            return out
        sizes = [max(1, s // 2) for s in sizes]
        k += 1


def _level_probe(target, size, state, inputs, expr, unit_bias=0.0, layers=None):
    lv = level_texture(target, size, layers)
    ref = probe_glsl(lv, state, [_pad4(a) for a in inputs], expr, target=target, internalformat=0x8814,
                     format=0x1908, type=0x1406, unit_lod_bias=unit_bias)
    return lv, ref


def _quads_1d(exps, width=4096):
    """1D quads whose rho is exactly 2^exps (s differences in x, none in y)."""
    exps = np.asarray(exps)
    rows = -(-exps.size // 128)
    e = np.resize(exps, (rows, 128))
    dx = (2.0 ** e / width).astype(F32)
    c = np.zeros((rows * 2, 256), F32)
    c[0::2, 0::2], c[0::2, 1::2] = 0.25, F32(0.25) + dx
    c[1::2, 0::2], c[1::2, 1::2] = 0.25, F32(0.25) + dx
    return c.reshape(-1, 1)


@pytest.mark.parametrize("sampler_bias,unit_bias,shader_bias", [
    (16, 16, 0), (20, 20, 0), (-16, -16, 0), (-20, -20, 0), (0.3, 0.0017, 0), (0.0019, 0.0019, 0),
    (1.5, -2.25, 0.5), (16, 16, -40), (0, 0, 100), (0, 0, -100), (0, 0, 1e30), (0, 0, np.inf), (0, 0, -np.inf),
    (0, 0, np.nan), (0, 0, 1e-40)])
def test_bias_extremes(mesa_clean, sampler_bias, unit_bias, shader_bias):
    """Bias at +-16, +-32 (sampler + unit) and beyond; a huge / infinite / NaN shader bias."""
    state = dict(min_filter="LINEAR_MIPMAP_LINEAR", mag_filter="LINEAR", lod_bias=sampler_bias)
    c = _quads_1d(np.random.default_rng(1).integers(-40, 40, 256))
    b = np.full(len(c), shader_bias, F32)
    lv, ref = _level_probe("1D", (4096,), state, [c, b], "texture(tex, c.x, c1.x)", unit_bias)
    got = sample_nd_implicit(lv, _fmt32(), state, c, target="1D", bias=b, unit_bias=unit_bias)
    assert _report(f"bias-{sampler_bias}-{unit_bias}-{shader_bias}", TF.figures(ref, got)) is None


def _fmt32():
    from pygl_soft.formats import internal
    return internal.lookup(0x8814, 0x1908, 0x1406)


@pytest.mark.parametrize("target,size,layers", [("1D", (256,), None), ("2D", (64, 128), None),
                                                ("3D", (32, 16, 64), None), ("1D_ARRAY", (256,), 3),
                                                ("2D_ARRAY", (64, 32), 3)])
def test_gradient_extremes(mesa_clean, target, size, layers):
    """textureGrad per pixel: zero (log of 0), huge (past the last level; overflowing to the base level), NaN, Inf."""
    rng = np.random.default_rng(TF._seed("gradx", target))
    cs, gs, d = SWZ[target]
    n = 2048
    k = d + (layers is not None)
    c = rng.uniform(-1, 2, (n, k)).astype(F32)
    if layers is not None:
        c[:, -1] = rng.integers(0, 3, n)
    sc = (2.0 ** rng.uniform(-12, 4, (n, 1))).astype(F32)
    gx = (rng.uniform(-1, 1, (n, d)) * sc).astype(F32)
    gy = (rng.uniform(-1, 1, (n, d)) * sc).astype(F32)
    for g in (gx, gy):
        m = rng.random((n, d)) < 0.15
        g[m] = rng.choice(SPECIALS, int(m.sum()))
    gx[:192] = 0
    gy[:192] = 0                                 # zero gradients: lambda = 0.5 * fast_log2(0) = -63.5
    gx[64:128, 0] = 1e12                         # far past the last level
    gx[128:192, 0] = 3e38                        # (W * dx)^2 overflows: rho -> 0, the base level
    for mn in ("LINEAR_MIPMAP_LINEAR", "NEAREST_MIPMAP_NEAREST"):
        state = dict(min_filter=mn, mag_filter="LINEAR")
        lv, ref = _level_probe(target, size, state, [c, gx, gy], f"textureGrad(tex, {cs}, c1.{gs}, c2.{gs})",
                               layers=layers)
        got = sample_nd_implicit(lv, _fmt32(), state, c, target=target, grads=(gx, gy))
        assert _report(f"grad-extremes-{target}-{mn}", TF.figures(ref, got)) is None
        assert (ref[128:192, 0] == 0).all() and (ref[64:128, 0] == len(lv) - 1).all()


def test_implicit_nan_derivatives(mesa_clean):
    """NaN / Inf in a quad: maxps picks rho_y when rho_x is NaN; a NaN rho^2 minifies at the last level."""
    nan, inf = F32(np.nan), F32(np.inf)
    for target, size in (("1D", (256,)), ("2D", (64, 64))):
        d = len(size)
        b, e = np.full(d, 0.3, F32), np.full(d, 0.01, F32)
        cases = [[np.full(d, nan)] * 4, [np.full(d, inf), b + e, b, b + e], [b, np.full(d, nan), b + e, b + e],
                 [b, b + e, np.full(d, nan), b + e], [np.full(d, inf)] * 4, [b, b + F32(1e30), b, b], [b] * 4,
                 [b, b + e, b + e, np.full(d, nan)]]
        c = np.zeros((2, 256, d), F32)
        for i, (tl, tr, bl, br) in enumerate(cases):
            c[0, 2 * i], c[0, 2 * i + 1], c[1, 2 * i], c[1, 2 * i + 1] = tl, tr, bl, br
        c = c.reshape(-1, d)
        for mn in ("NEAREST_MIPMAP_NEAREST", "LINEAR_MIPMAP_LINEAR", "NEAREST_MIPMAP_LINEAR"):
            state = dict(min_filter=mn, mag_filter="NEAREST")
            lv, ref = _level_probe(target, size, state, [c], f"texture(tex, {SWZ[target][0]})")
            got = sample_nd_implicit(lv, _fmt32(), state, c, target=target)
            assert _report(f"implicit-nan-{target}-{mn}", TF.figures(ref, got)) is None


def test_no_nan_in_8bit(mesa_clean):
    """Whatever the LOD inputs (NaN / Inf biases, LODs, gradients), an RGBA8 texture never returns NaN."""
    rng = np.random.default_rng(3)
    for mode in ("bias", "grad", "lod"):
        for mn, mg in (("LINEAR_MIPMAP_LINEAR", "NEAREST"), ("NEAREST_MIPMAP_LINEAR", "LINEAR")):
            figs, ref, got = run("RGBA8", "2D", dict(min_filter=mn, mag_filter=mg), mode, rng, special=True)
            assert figs[1] == 1.0
            assert not np.isnan(got).any() and not np.isnan(ref).any()


# ---------------------------------------------------------------- model-only checks (no Mesa)

def test_select_lod_rules():
    """The exponent-bit paths and the unordered compares, on chosen values."""
    p = SamplerParams(min_filter=0x2700, mag_filter=0x2601)      # NEAREST_MIPMAP_NEAREST / LINEAR
    rho2 = np.array([0, 1, 1.0000001, 2, 3.99, 4, 8, np.inf, np.nan], F32)
    is_min, l0, _, _ = select_lod(rho2, True, p, 13)
    assert is_min.tolist() == [False, False, True, True, True, True, True, True, True]
    assert l0.tolist() == [0, 0, 0, 1, 1, 1, 2, 12, 12]
    # 1D: rho not squared, level = exponent of rho * sqrt(2)
    rho = np.array([0.5, 1.4142, 1.4143, 2.8284, 2.8285], F32)
    assert select_lod(rho, False, p, 13)[1].tolist() == [0, 0, 1, 1, 2]
    # explicit LOD: NaN minifies at the base level; past int32 also the base level
    lv = select_levels(np.array([np.nan, 1e30, -np.inf, 2.5, 3.5], F32), p, 13)
    assert lv[0].tolist() == [True, True, False, True, True]
    assert lv[1].tolist() == [0, 0, 0, 2, 4]
    assert unit_bias_total(20, 20) == 32 and unit_bias_total(-20, -17) == -32
    assert unit_bias_total(0.0019, 0.0019) == 0 and unit_bias_total(0.3, 0.0017) == F32(77 / 256)


def test_compute_rho_maxps_and_grads():
    dx = np.array([[np.nan, 0.0], [0.5, 0.0], [np.inf, 0]], F32)
    dy = np.array([[0.25, 0.0], [np.nan, 0.0], [0.0, 0]], F32)
    rho, sq = compute_rho(dx, dy, (4, 4), 2, explicit=False)
    assert sq and rho[0] == 1.0 and np.isnan(rho[1]) and np.isinf(rho[2])
    rho, _ = compute_rho(dx, dy, (4, 4), 2, explicit=True)
    assert rho.tolist() == [1.0, 0.0, 0.0]


# ---------------------------------------------------------------- anisotropic filtering (llvmpipe's EWA)

def aniso_quads(rng, k, rows=4):
    """Quads with one long and one short axis at random orientations (the layer / r random)."""
    shape = (rows, 128)
    base = rng.uniform(-1.5, 2.5, shape + (k,)).astype(F32)
    long_ = (2.0 ** rng.uniform(-7, -2, shape)).astype(F32)
    short = (long_ * 2.0 ** -rng.uniform(0, 5, shape)).astype(F32)
    ang = rng.uniform(0, np.pi, shape)
    dx = np.zeros(shape + (k,), F32)
    dy = np.zeros(shape + (k,), F32)
    dx[..., 0], dx[..., 1] = long_ * np.cos(ang), long_ * np.sin(ang)
    dy[..., 0], dy[..., 1] = -short * np.sin(ang), short * np.cos(ang)
    c = np.zeros((rows * 2, 256, k), F32)
    c[0::2, 0::2], c[0::2, 1::2] = base, base + dx
    c[1::2, 0::2], c[1::2, 1::2] = base + dy, base + dx + dy
    c = c.reshape(-1, k)
    if k > 2:
        c[:, 2] = rng.uniform(-0.5, 2.5, len(c))
    return c


#: (format, target, level-0 size); llvmpipe 22.3 segfaults on 1D textures with anisotropy (measured)
ANISO_CASES = [("RGBA8", "2D", (64, 32)), ("SRGB8_ALPHA8", "2D", (48, 20)), ("RGBA16F", "2D_ARRAY", (32, 16)),
               ("RGBA32F", "3D", (32, 16, 8)), ("RGB565", "2D", (16, 64))]
ANISO_STATES = [dict(), dict(wrap_s="CLAMP_TO_BORDER", wrap_t="MIRRORED_REPEAT", border_color=(0.2, 0.5, 1.5, -1)),
                dict(lod_bias=1.25, base_level=1), dict(min_lod=1.5, max_lod=3),
                dict(swizzle=(0x1904, 0x1903, 1, 0), wrap_s="CLAMP_TO_EDGE")]


@pytest.mark.parametrize("name,target,size", ANISO_CASES, ids=[f"{n}-{t}" for n, t, _ in ANISO_CASES])
def test_anisotropic(mesa_clean, name, target, size):
    """MAX_ANISOTROPY 2..16: the EWA filter under texture(), bias, textureGrad (gradients ignored), textureLod."""
    ifmt, fmt, typ, _ = TF.FORMATS[name]
    rng = np.random.default_rng(TF._seed("aniso", name, target))
    cl, f, st, c, cs, gs = suite.aniso_texture(rng, name, target, size)
    n = len(c)
    failures = []
    for i, (mn, mg) in enumerate([("LINEAR_MIPMAP_LINEAR", "LINEAR"), ("NEAREST_MIPMAP_NEAREST", "NEAREST"),
                                  ("NEAREST_MIPMAP_LINEAR", "LINEAR"), ("LINEAR", "NEAREST")]):
        for j, extra in enumerate(ANISO_STATES):
            state = dict(min_filter=mn, mag_filter=mg, max_anisotropy=(2.0, 16.0, 8.0, 3.7, 64.0)[j], **extra)
            for mode in ("implicit", "bias", "grad", "lod"):
                if mn == "LINEAR" and mode != "implicit":
                    # llvmpipe segfaults on a per-pixel LOD (bias, LOD; gradients not risked) when the
                    # min filter has no mipmaps and differs from the mag filter (measured, data dependent)
                    continue
                inputs, kw = [_pad4(c)], {}
                if mode == "implicit":
                    expr = f"texture(tex, {cs})"
                elif mode in ("bias", "lod"):
                    v = rng.uniform(-2, 3, n).astype(F32)
                    inputs.append(_pad4(v))
                    expr = f"texture(tex, {cs}, c1.x)" if mode == "bias" else f"textureLod(tex, {cs}, c1.x)"
                    kw[mode] = v
                else:
                    gd = len(gs)
                    g1 = rng.uniform(-0.1, 0.1, (n, gd)).astype(F32)
                    g2 = rng.uniform(-0.1, 0.1, (n, gd)).astype(F32)
                    inputs += [_pad4(g1), _pad4(g2)]
                    expr = f"textureGrad(tex, {cs}, c1.{gs}, c2.{gs})"
                    kw["grads"] = (g1, g2)
                ref = probe_glsl(cl, state, inputs, expr, target=target, internalformat=ifmt, format=fmt, type=typ)
                got = sample_nd_implicit(st, f, state, c, target=target, **kw)
                r = _report(f"aniso-{name}-{target}-{mn}-{mg}-{j}-{mode}", TF.figures(ref, got))
                if r:
                    failures.append(r)
    assert not failures, "\n".join(failures)


def test_anisotropy_below_two_is_isotropic(mesa_clean):
    """gallium's 5-bit max_anisotropy truncates: 1.5 and 1.99 sample exactly as 1; 2 does not."""
    rng = np.random.default_rng(21)
    cl, f, st = make_levels(rng, "RGBA8", "2D")
    c = aniso_quads(rng, 2)
    base = dict(min_filter="LINEAR_MIPMAP_LINEAR", mag_filter="LINEAR")
    ref1 = probe_glsl(cl, dict(base, max_anisotropy=1.0), [_pad4(c)], "texture(tex, c.xy)")
    for a in (1.5, 1.99):
        assert (probe_glsl(cl, dict(base, max_anisotropy=a), [_pad4(c)], "texture(tex, c.xy)") == ref1).all()
        assert TF.figures(ref1, sample_nd_implicit(st, f, dict(base, max_anisotropy=a), c))[1] == 1.0
    ref2 = probe_glsl(cl, dict(base, max_anisotropy=2.0), [_pad4(c)], "texture(tex, c.xy)")
    assert not (ref2 == ref1).all(1).any()
    assert TF.figures(ref2, sample_nd_implicit(st, f, dict(base, max_anisotropy=2.0), c))[1] == 1.0


def test_aniso_weight_table():
    """1024 weights, exp(-2 r^2) at 6 decimals: 1.0 first, monotone, last exp(-2)."""
    from pygl_soft.soft.sampler.aniso import weight_table
    w = weight_table()
    assert w.shape == (1024,) and w[0] == 1.0 and w[1] == F32(0.998047) and w[-1] == F32(0.135335)
    assert (np.diff(w) <= 0).all()
