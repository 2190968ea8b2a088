"""Cube maps against llvmpipe, bit for bit: seamless filtering, stiff directions, implicit LOD.

Every case uploads the same client data to Mesa (conformance/probe.py) and
to pygl_soft's storage and compares the float32 results bitwise; each case
prints its figures (``pytest -s``): samples compared, exact share, largest
absolute difference. See pygl_soft/soft/sampler/cube.py for the model.
"""
from __future__ import annotations

import numpy as np
import pytest

from conformance.probe import probe_glsl, probe_tex
from conformance.sampler_data import (COLOUR_FORMATS, DTYPE, GL_FLOAT, GL_RGBA, GL_UNSIGNED_SHORT, figures,
                                      random_texels, stored_texels)
from conformance.sampler_data import seed_of as _seed
from pygl_soft.formats import internal
from pygl_soft.soft.sampler import fragment_groups
from pygl_soft.soft.sampler.cube import _axis, cube_faces, cube_lookup, sample_cube_implicit
from pygl_soft.soft.sampler.sample_nd import sample_nd

pytestmark = pytest.mark.mesa
F32 = np.float32

#: name -> (internalformat, client format, client type, components (0: packed))
FORMATS = {n: COLOUR_FORMATS[n] for n in ["RGBA8", "RGB8", "R8", "LUMINANCE8_ALPHA8", "ALPHA8", "RGB565",
                                          "SRGB8_ALPHA8", "RGBA16", "RGBA16F", "RGBA32F", "RGBA8_SNORM"]}

LODS = np.array([-1, 0, 0.25, 0.5, 0.75, 1, 1.5, 2, 2.5, 3, 9], F32)
FILTERS = [("NEAREST", "NEAREST"), ("LINEAR", "LINEAR"), ("LINEAR_MIPMAP_LINEAR", "LINEAR"),
           ("NEAREST_MIPMAP_NEAREST", "NEAREST"), ("LINEAR_MIPMAP_NEAREST", "NEAREST"),
           ("NEAREST_MIPMAP_LINEAR", "LINEAR"), ("LINEAR", "NEAREST"), ("NEAREST", "LINEAR"),
           ("LINEAR_MIPMAP_LINEAR", "NEAREST")]
WRAPS = ["REPEAT", "CLAMP_TO_EDGE", "MIRRORED_REPEAT", "CLAMP_TO_BORDER", "CLAMP"]


def cube_client(rng, name, sizes=(8, 4, 2, 1)):
    """Random client data per level, (6, S, S, C) (packed types: (6, S, S))."""
    ifmt, fmt, typ, comps = FORMATS[name]
    return [random_texels(rng, DTYPE[typ], (6, S, S) + ((comps,) if comps else ())) for S in sizes]


def stored(name, levels):
    """(InternalFormat, stored levels) for the same client data (``convert.to_storage``)."""
    ifmt, fmt, typ, comps = FORMATS[name]
    f = internal.lookup(ifmt, fmt, typ)
    return f, stored_texels(f, levels, fmt, typ, comps)


def report(case_id, ref, got):
    n, share, diff = figures(ref, got)
    print(f"{case_id}: {n} samples, {share * 100:.2f}% exact, largest difference {diff:.3g}")
    return None if share == 1.0 else f"{case_id}: {share * 100:.2f}% exact, largest difference {diff:.3g}"


def edge_dirs(rng, n, lo=0.8):
    """Directions near face edges and corners: major +-1, minors in +-[lo, 1]."""
    e = (rng.uniform(lo, 1, (n, 3)) * rng.choice([-1, 1], (n, 3))).astype(F32)
    m = rng.integers(0, 3, n)
    e[np.arange(n), m] = rng.choice(np.array([-1, 1], F32), n)
    return e


def mixed_dirs(rng, n=768):
    """Random directions, exact edge/corner ties, and texel-boundary points of an 8-texel face."""
    rand = rng.uniform(-1, 1, (n // 3, 3)).astype(F32)
    t = rng.uniform(-1, 1, n // 3).astype(F32)
    ties = np.stack([t, t, rng.uniform(-1, 1, n // 3).astype(F32)], 1)
    ties = np.take_along_axis(ties, rng.permuted(np.tile(np.arange(3), (n // 3, 1)), axis=1), 1)
    ties = (ties * rng.choice(np.array([-1, 1], F32), (n // 3, 3))).astype(F32)
    k = n - 2 * (n // 3)
    b = (np.arange(-4, 5) / 4.0).astype(F32)
    pts = rng.choice(b, (k, 3)).astype(F32)
    pts[np.arange(k), rng.integers(0, 3, k)] = rng.choice(np.array([-1, 1], F32), k)
    return np.concatenate([rand, ties, pts, edge_dirs(rng, 1280)]).astype(F32)


def _both(cl, name, state, coords, lod, seamless):
    ifmt, fmt, typ, comps = FORMATS[name]
    f, st = stored(name, cl)
    ref = probe_tex(cl, state, coords, lod, target="CUBE", internalformat=ifmt, format=fmt, type=typ,
                    seamless=seamless)
    got = sample_nd(st, f, state, coords, lod, target="CUBE", groups=fragment_groups(np.arange(len(coords))),
                    seamless=seamless)
    return ref, got


# --------------------------------------------------------------------------- seamless, textureLod
@pytest.mark.parametrize("name", ["RGBA8", "RGBA32F", "RGB565", "SRGB8_ALPHA8", "RGBA16F", "RGBA8_SNORM",
                                  "R8", "LUMINANCE8_ALPHA8", "ALPHA8", "RGB8", "RGBA16"])
def test_seamless_filters(mesa_clean, name):
    """GL_TEXTURE_CUBE_MAP_SEAMLESS, every filter pair, an 8-4-2-1 chain, LODs at the switch points."""
    failures = []
    filters = FILTERS if name in ("RGBA8", "RGBA32F") else FILTERS[:3] + FILTERS[6:7]
    for mn, mg in filters:
        rng = np.random.default_rng(_seed("seamless", name, mn, mg))
        cl = cube_client(rng, name)
        coords = mixed_dirs(rng)
        lod = rng.choice(LODS, len(coords)).astype(F32)
        # wrap modes and the border colour are ignored on cubes (seamless or not)
        wrap = WRAPS[_seed(name, mn, mg) % len(WRAPS)]
        state = dict(min_filter=mn, mag_filter=mg, wrap_s=wrap, wrap_t=wrap, border_color=(0.25, 1.5, -1.0, 0.7))
        ref, got = _both(cl, name, state, coords, lod, True)
        failures.append(report(f"{name}-seamless-{mn}-{mg}-{wrap}", ref, got))
    failures = [f for f in failures if f]
    assert not failures, "\n".join(failures)


@pytest.mark.parametrize("size", [1, 2, 3, 5, 16])
def test_seamless_sizes(mesa_clean, size):
    """Seamless LINEAR on one level of odd and power-of-two sizes, directions near edges and corners."""
    rng = np.random.default_rng(_seed("sizes", size))
    cl = cube_client(rng, "RGBA32F", (size,))
    coords = np.concatenate([edge_dirs(rng, 1024, 0.5), edge_dirs(rng, 1024, 0.97)])
    ref, got = _both(cl, "RGBA32F", dict(min_filter="LINEAR", mag_filter="LINEAR"), coords,
                     np.zeros(len(coords), F32), True)
    assert report(f"RGBA32F-seamless-{size}x{size}", ref, got) is None


@pytest.mark.parametrize("name", ["RGBA8", "RGBA32F"])
def test_seamless_npot_chain(mesa_clean, name):
    """Seamless trilinear on a 5-2-1 chain with BASE_LEVEL / MAX_LEVEL."""
    failures = []
    for state in (dict(), dict(base_level=1), dict(max_level=1), dict(min_lod=0.5, max_lod=1.75)):
        rng = np.random.default_rng(_seed("npot", name, repr(state)))
        cl = cube_client(rng, name, (5, 2, 1))
        coords = mixed_dirs(rng)
        lod = rng.choice(LODS, len(coords)).astype(F32)
        st = dict(state, min_filter="LINEAR_MIPMAP_LINEAR", mag_filter="LINEAR")
        ref, got = _both(cl, name, st, coords, lod, True)
        failures.append(report(f"{name}-seamless-5x5-{state}", ref, got))
    failures = [f for f in failures if f]
    assert not failures, "\n".join(failures)


def test_seamless_corner_branch_is_per_vector(mesa_clean):
    """The corner sum is taken by whole 8-lane vectors (measured: per-lane corner logic is ~50% exact)."""
    rng = np.random.default_rng(_seed("corner-vector"))
    name, S = "RGBA32F", 8
    cl = cube_client(rng, name, (S,))
    f, st = stored(name, cl)
    coords = rng.uniform(-1, 1, (4096, 3)).astype(F32)
    k = rng.random(len(coords)) < 0.1
    coords[k] = (np.sign(coords[k]) * rng.uniform(0.97, 1, (int(k.sum()), 3))).astype(F32)
    lod = np.zeros(len(coords), F32)
    state = dict(min_filter="LINEAR", mag_filter="LINEAR")
    ref = probe_tex(cl, state, coords, lod, target="CUBE", internalformat=0x8814, format=GL_RGBA, type=GL_FLOAT,
                    seamless=True)
    grouped = sample_nd(st, f, state, coords, lod, target="CUBE", groups=fragment_groups(np.arange(len(coords))),
                        seamless=True)
    per_lane = sample_nd(st, f, state, coords, lod, target="CUBE", seamless=True)
    assert report("corner-branch-grouped", ref, grouped) is None
    _, share, diff = figures(ref, per_lane)
    print(f"corner-branch-per-lane: {share * 100:.2f}% exact, largest difference {diff:.3g}")
    assert share < 0.9 and diff < 1e-5
    # the corners themselves: every lane of a vector at a corner
    face, s, t = cube_faces(coords)
    x0, _ = _axis(s, np.full(len(s), S, F32))
    y0, _ = _axis(t, np.full(len(t), S, F32))
    corner = ((x0 < 0) | (x0 + 1 > S - 1)) & ((y0 < 0) | (y0 + 1 > S - 1))
    print(f"corner lanes: {int(corner.sum())} of {len(corner)}")
    assert corner.sum() > 50


def test_seamless_rgba8_takes_float_path(mesa_clean):
    """RGBA8 + seamless + LINEAR runs on llvmpipe's float path (not the 8-bit AoS one), even inside a face."""
    rng = np.random.default_rng(_seed("rgba8-float"))
    cl = cube_client(rng, "RGBA8", (8,))
    f, st = stored("RGBA8", cl)
    # well inside a face: seamless changes no tap, only the arithmetic path
    coords = rng.uniform(-0.6, 0.6, (2048, 3)).astype(F32)
    coords[np.arange(2048), rng.integers(0, 3, 2048)] = rng.choice(np.array([-1, 1], F32), 2048)
    lod = np.zeros(len(coords), F32)
    state = dict(min_filter="LINEAR", mag_filter="LINEAR")
    ref_seamless = probe_tex(cl, state, coords, lod, target="CUBE", seamless=True)
    ref_plain = probe_tex(cl, state, coords, lod, target="CUBE", seamless=False)
    got = sample_nd(st, f, state, coords, lod, target="CUBE", seamless=True)
    aos = sample_nd(st, f, state, coords, lod, target="CUBE", seamless=False)
    assert report("RGBA8-seamless-interior", ref_seamless, got) is None
    assert report("RGBA8-plain-interior (AoS)", ref_plain, aos) is None
    _, share, _ = figures(ref_seamless, ref_plain)
    print(f"seamless vs plain on llvmpipe, interior: {share * 100:.2f}% equal")
    assert share < 0.5


def test_seamless_nearest_equals_plain(mesa_clean):
    """Seamless NEAREST (both filters) samples as non-seamless NEAREST: measured equal on llvmpipe."""
    rng = np.random.default_rng(_seed("nearest-equal"))
    for name in ("RGBA8", "RGBA32F"):
        cl = cube_client(rng, name)
        coords = mixed_dirs(rng)
        lod = rng.choice(LODS, len(coords)).astype(F32)
        st = dict(min_filter="NEAREST_MIPMAP_NEAREST", mag_filter="NEAREST")
        a, got = _both(cl, name, st, coords, lod, True)
        b, _ = _both(cl, name, st, coords, lod, False)
        assert report(f"{name}-seamless-nearest", a, got) is None
        assert (a.view(np.uint32) == b.view(np.uint32)).all()


# --------------------------------------------------------------------------- stiff directions
def _signs(v):
    sg = np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1])).reshape(3, -1).T.astype(F32)
    return (np.asarray(v, F32)[None, :] * sg).astype(F32)


def _up(a):
    return np.nextafter(F32(a), F32(np.inf))


def _dn(a):
    return np.nextafter(F32(a), F32(-np.inf))


def stiff_cases():
    """name -> (N, 3) float32 directions."""
    cases = {"zero": np.array([[0, 0, 0], [-0., 0, 0], [0, -0., 0], [0, 0, -0.], [-0., -0., -0.]], F32)}
    m = []
    for a in (1.0, 0.5, 3.0, 1e-3):
        for d in ((a, a, a), (_up(a), a, a), (a, _up(a), a), (a, a, _up(a)),
                  (_dn(a), a, a), (a, _dn(a), a), (a, a, _dn(a))):
            m.append(_signs(d))
    cases["corners_ulp"] = np.concatenate(m)
    m = []
    for a in (1.0, 2.0):
        for b in (0.0, 0.3, -0.7):
            for d in ((a, a, b), (a, b, a), (b, a, a), (_up(a), a, b), (a, _up(a), b), (a, b, _up(a)),
                      (b, _up(a), a), (_dn(a), a, b), (b, a, _dn(a))):
                m.append(_signs(d))
    cases["edges_ulp"] = np.concatenate(m)
    sp = np.array([np.nan, -np.nan, np.inf, -np.inf, 0.0, 1.0, -0.5, 3e38, 1e-40], F32)
    g = np.array(np.meshgrid(sp, sp, sp)).reshape(3, -1).T.astype(F32)
    cases["nan_inf"] = g[~np.isfinite(g).all(1)]
    rng = np.random.default_rng(_seed("magnitudes"))
    cases["magnitudes"] = np.concatenate([(rng.uniform(-1, 1, (64, 3)) * s).astype(F32)
                                          for s in (1e30, 3e38, 1e-30, 1e-38, 1e-40, 1e-45)])
    return cases


STIFF = stiff_cases()


@pytest.mark.parametrize("case", sorted(STIFF))
@pytest.mark.parametrize("seamless", [False, True])
def test_stiff_directions(mesa_clean, case, seamless):
    """Directions (0,0,0), |x|=|y|=|z| and +-1 ulp, face edges +-1 ulp, NaN/Inf parts, huge and denormal."""
    failures = []
    nan8 = 0
    for name in ("RGBA8", "RGBA32F"):
        rng = np.random.default_rng(_seed("stiff", case, seamless, name))
        cl = cube_client(rng, name, (4, 2, 1))
        coords = STIFF[case]
        for mn, mg in [("NEAREST", "NEAREST"), ("LINEAR", "LINEAR"), ("LINEAR_MIPMAP_LINEAR", "LINEAR"),
                       ("NEAREST_MIPMAP_NEAREST", "LINEAR")]:
            lod = rng.choice(LODS, len(coords)).astype(F32)
            ref, got = _both(cl, name, dict(min_filter=mn, mag_filter=mg), coords, lod, seamless)
            failures.append(report(f"{case}-{'seamless' if seamless else 'plain'}-{name}-{mn}-{mg}", ref, got))
            if name == "RGBA8":
                nan8 += int(np.isnan(got).any(axis=1).sum())
    print(f"{case}: RGBA8 samples returning NaN (as llvmpipe does): {nan8}")
    if case != "nan_inf" or not seamless:
        assert nan8 == 0
    failures = [f for f in failures if f]
    assert not failures, "\n".join(failures)


def test_cube_lookup_zero_direction():
    """(0, 0, 0): +Z at (0.5, 0.5) without derivatives, NaN coordinates in the derivative form."""
    face, s, t = cube_lookup(np.zeros((1, 3), F32))
    assert face[0] == 4 and s[0] == 0.5 and t[0] == 0.5
    face, s, t = cube_lookup(np.zeros((1, 3), F32), need_derivs=True)
    assert face[0] == 4 and np.isnan(s[0]) and np.isnan(t[0])


# --------------------------------------------------------------------------- implicit LOD, textureGrad
W = 256  # the probe's framebuffer width


def quad_dirs(rng, rows=8, lo=-4.0, hi=0.0):
    """Directions in the probe's layout: per 2x2 quad a base direction plus per-pixel offsets of 10^[lo, hi]."""
    n = rows * W
    nq = n // 4
    base = rng.uniform(-1, 1, (nq, 3)).astype(F32)
    scale = (10.0 ** rng.uniform(lo, hi, nq)).astype(F32)
    d = (rng.standard_normal((nq, 4, 3)) * scale[:, None, None]).astype(F32)
    q = (base[:, None, :] + d).astype(F32).reshape(rows // 2, W // 2, 2, 2, 3)   # (qrow, qcol, dy, dx)
    return q.transpose(0, 2, 1, 3, 4).reshape(n, 3)


def _vec4(a):
    out = np.zeros((len(a), 4), F32)
    out[:, :3] = a
    return out


def _implicit_both(rng, name, state, dirs, seamless, sizes=(16, 8, 4, 2, 1), grad=None):
    ifmt, fmt, typ, comps = FORMATS[name]
    cl = cube_client(rng, name, sizes)
    f, st = stored(name, cl)
    if grad is None:
        ref = probe_glsl(cl, state, [_vec4(dirs)], "texture(tex, c.xyz)", target="CUBE", internalformat=ifmt,
                         format=fmt, type=typ, seamless=seamless)
        got = sample_cube_implicit(st, f, state, dirs, seamless=seamless)
    else:
        ref = probe_glsl(cl, state, [_vec4(dirs), _vec4(grad[0]), _vec4(grad[1])],
                         "textureGrad(tex, c.xyz, c1.xyz, c2.xyz)", target="CUBE", internalformat=ifmt,
                         format=fmt, type=typ, seamless=seamless)
        got = sample_cube_implicit(st, f, state, dirs, seamless=seamless, ddx=grad[0], ddy=grad[1])
    return ref, got, (f, st)


def _each_filter(kind, name, seamless, sample):
    """Every filter pair: ``sample(rng, state)`` -> (ref, got) with the pair's own generator; all must be exact."""
    failures = []
    for mn, mg in FILTERS:
        rng = np.random.default_rng(_seed(kind, name, seamless, mn, mg))
        ref, got = sample(rng, dict(min_filter=mn, mag_filter=mg))
        failures.append(report(f"{kind}-{name}-{'seamless' if seamless else 'plain'}-{mn}-{mg}", ref, got))
    failures = [f for f in failures if f]
    assert not failures, "\n".join(failures)


@pytest.mark.parametrize("name", ["RGBA8", "RGBA32F"])
@pytest.mark.parametrize("seamless", [False, True])
def test_implicit_lod(mesa_clean, name, seamless):
    """texture(samplerCube, dir): per-pixel cube derivatives from the 2x2 quads, every filter pair."""
    _each_filter("implicit", name, seamless,
                 lambda rng, state: _implicit_both(rng, name, state, quad_dirs(rng), seamless)[:2])


@pytest.mark.parametrize("state", [dict(lod_bias=1.25), dict(min_lod=1.5), dict(max_lod=1.25),
                                   dict(base_level=1), dict(min_lod=2.0, max_lod=2.0),
                                   dict(min_lod=2.5, max_lod=-1.0)], ids=str)
def test_implicit_lod_state(mesa_clean, state):
    """texture() on cubes with sampler LOD bias, MIN_LOD / MAX_LOD (also equal and crossed), BASE_LEVEL."""
    failures = []
    for mn, mg in [("LINEAR_MIPMAP_LINEAR", "LINEAR"), ("NEAREST_MIPMAP_NEAREST", "LINEAR")]:
        rng = np.random.default_rng(_seed("implicit-state", repr(state), mn))
        st = dict(state, min_filter=mn, mag_filter=mg)
        ref, got, _ = _implicit_both(rng, "RGBA32F", st, quad_dirs(rng, 4), True)
        failures.append(report(f"implicit-state-{state}-{mn}-{mg}", ref, got))
    failures = [f for f in failures if f]
    assert not failures, "\n".join(failures)


def test_implicit_lod_is_per_pixel_on_the_face(mesa_clean):
    """llvmpipe derives the LOD from per-pixel face derivatives (not the 2D rule on projected s, t)."""
    from pygl_soft.soft.sampler.implicit import implicit_levels, quad_rho2

    rng = np.random.default_rng(_seed("implicit-2d-rule"))
    dirs = quad_dirs(rng, 8, -3, -1)
    state = dict(min_filter="LINEAR_MIPMAP_LINEAR", mag_filter="LINEAR")
    ref, got, (f, st) = _implicit_both(rng, "RGBA32F", state, dirs, False)
    assert report("implicit-per-pixel", ref, got) is None
    # the 2D rule: TL-anchored quad differences of the projected face coordinates
    face, s, t = cube_faces(dirs)
    from pygl_soft.soft.sampler.state import SamplerParams
    p = SamplerParams.from_dict(state)
    sel = implicit_levels(quad_rho2(np.stack([s, t], 1), W, (16, 16)), p, len(st))
    naive = sample_nd(st, f, state, dirs, np.zeros(len(dirs), F32), target="CUBE", sel=sel,
                      groups=fragment_groups(np.arange(len(dirs))))
    _, share, diff = figures(ref, naive)
    print(f"2D rule on projected coordinates: {share * 100:.2f}% exact, largest difference {diff:.3g}")
    assert share < 0.9
    # coarse (top-left anchored) derivatives instead of per-row ddx / per-column ddy
    g = dirs.reshape(-1, 2, W // 2, 2, 3)
    cdx = np.broadcast_to((g[:, 0:1, :, 1:2] - g[:, 0:1, :, 0:1]).astype(F32), g.shape).reshape(-1, 3)
    cdy = np.broadcast_to((g[:, 1:2, :, 0:1] - g[:, 0:1, :, 0:1]).astype(F32), g.shape).reshape(-1, 3)
    coarse = sample_cube_implicit(st, f, state, dirs, ddx=np.ascontiguousarray(cdx), ddy=np.ascontiguousarray(cdy))
    _, share, diff = figures(ref, coarse)
    print(f"coarse quad derivatives: {share * 100:.2f}% exact, largest difference {diff:.3g}")
    assert share < 0.9


@pytest.mark.parametrize("name", ["RGBA8", "RGBA32F"])
@pytest.mark.parametrize("seamless", [False, True])
def test_texture_grad(mesa_clean, name, seamless):
    """textureGrad(samplerCube, dir, ddx, ddy): per-pixel LOD from the given gradients."""
    def sample(rng, state):
        n = 2048
        dirs = rng.uniform(-1, 1, (n, 3)).astype(F32)
        sc = (10.0 ** rng.uniform(-4, 0, (n, 1))).astype(F32)
        grad = ((rng.standard_normal((n, 3)) * sc).astype(F32), (rng.standard_normal((n, 3)) * sc).astype(F32))
        return _implicit_both(rng, name, state, dirs, seamless, grad=grad)[:2]

    _each_filter("grad", name, seamless, sample)


@pytest.mark.parametrize("case", sorted(STIFF))
def test_implicit_stiff(mesa_clean, case):
    """texture() with stiff directions in every pixel of a quad (NaN/Inf derivatives, zero direction, ...)."""
    base = STIFF[case]
    rng = np.random.default_rng(_seed("implicit-stiff", case))
    n = 2 * W
    dirs = base[rng.integers(0, len(base), n)]
    # half of the quads: the stiff direction in one pixel, ordinary ones around it
    ordinary = quad_dirs(rng, 2)
    keep = rng.random(n) < 0.5
    dirs = np.where(keep[:, None], dirs, ordinary).astype(F32)
    failures = []
    for name in ("RGBA8", "RGBA32F"):
        for seamless in (False, True):
            for mn, mg in [("LINEAR_MIPMAP_LINEAR", "LINEAR"), ("NEAREST_MIPMAP_NEAREST", "NEAREST"),
                           ("LINEAR", "NEAREST")]:
                ref, got, _ = _implicit_both(rng, name, dict(min_filter=mn, mag_filter=mg), dirs, seamless,
                                             sizes=(4, 2, 1))
                failures.append(report(f"implicit-stiff-{case}-{name}-{seamless}-{mn}-{mg}", ref, got))
    failures = [f for f in failures if f]
    assert not failures, "\n".join(failures)


@pytest.mark.parametrize("name", ["RGBA8", "RGBA32F"])
def test_implicit_shader_bias(mesa_clean, name):
    """texture(samplerCube, dir, bias): bias added to 0.5 * log2(rho^2), LOD per pixel, biases up to +-17."""
    failures = []
    for seamless in (False, True):
        for mn, mg in FILTERS[1:]:
            rng = np.random.default_rng(_seed("bias", name, seamless, mn, mg))
            dirs = quad_dirs(rng, 4)
            bias = rng.choice(np.array([-2, -0.5, 0, 0.25, 1, 3, 17, -17], F32), len(dirs))
            ifmt, fmt, typ, comps = FORMATS[name]
            cl = cube_client(rng, name, (16, 8, 4, 2, 1))
            f, st = stored(name, cl)
            c = _vec4(dirs)
            c[:, 3] = bias
            state = dict(min_filter=mn, mag_filter=mg)
            ref = probe_glsl(cl, state, [c], "texture(tex, c.xyz, c.w)", target="CUBE", internalformat=ifmt,
                             format=fmt, type=typ, seamless=seamless)
            got = sample_cube_implicit(st, f, state, dirs, seamless=seamless, bias=bias)
            failures.append(report(f"bias-{name}-{seamless}-{mn}-{mg}", ref, got))
    failures = [f for f in failures if f]
    assert not failures, "\n".join(failures)


# the long sweep exists only with PYGL_LONG=1 (not collected otherwise, so CI shows no skips)
if __import__("os").environ.get("PYGL_LONG"):
    @pytest.mark.parametrize("name", sorted(FORMATS))
    def test_long_sweep(mesa_clean, name):
        """PYGL_LONG=1: every format x filter pair x seamless x chain size, textureLod and texture()."""
        failures = []
        for seamless in (False, True):
            for mn, mg in FILTERS:
                for sizes in ((3, 1), (8, 4, 2, 1), (32, 16, 8, 4, 2, 1)):
                    rng = np.random.default_rng(_seed("long", name, seamless, mn, mg, sizes))
                    cl = cube_client(rng, name, sizes)
                    coords = mixed_dirs(rng, 3072)
                    lod = rng.uniform(-1, len(sizes), len(coords)).astype(F32)
                    state = dict(min_filter=mn, mag_filter=mg)
                    ref, got = _both(cl, name, state, coords, lod, seamless)
                    failures.append(report(f"long-lod-{name}-{seamless}-{mn}-{mg}-{sizes[0]}", ref, got))
                    ifmt, fmt, typ, comps = FORMATS[name]
                    f, st = stored(name, cl)
                    dirs = quad_dirs(rng, 8, -4, 0)
                    ref = probe_glsl(cl, state, [_vec4(dirs)], "texture(tex, c.xyz)", target="CUBE", internalformat=ifmt,
                                     format=fmt, type=typ, seamless=seamless)
                    got = sample_cube_implicit(st, f, state, dirs, seamless=seamless)
                    failures.append(report(f"long-implicit-{name}-{seamless}-{mn}-{mg}-{sizes[0]}", ref, got))
        failures = [f for f in failures if f]
        assert not failures, "\n".join(failures)


def test_per_texture_seamless_flag(mesa_clean):
    """glTexParameteri(CUBE, TEXTURE_CUBE_MAP_SEAMLESS, TRUE) with the global enable off samples seamlessly.

    st_atom_sampler.c ORs the texture's flag into the context's; the model
    takes the result as ``seamless=``.
    """
    rng = np.random.default_rng(_seed("per-texture"))
    cl = cube_client(rng, "RGBA32F", (4,))
    f, st = stored("RGBA32F", cl)
    coords = edge_dirs(rng, 2048, 0.5)
    lod = np.zeros(len(coords), F32)
    state = dict(min_filter="LINEAR", mag_filter="LINEAR")
    kw = dict(target="CUBE", internalformat=0x8814, format=GL_RGBA, type=GL_FLOAT)
    ref = probe_tex(cl, dict(state, cube_map_seamless=1), coords, lod, seamless=False, **kw)
    off = probe_tex(cl, state, coords, lod, seamless=False, **kw)
    got = sample_nd(st, f, state, coords, lod, target="CUBE", groups=fragment_groups(np.arange(len(coords))),
                    seamless=True)
    assert report("per-texture-seamless", ref, got) is None
    _, share, _ = figures(ref, off)
    print(f"per-texture seamless vs off: {share * 100:.2f}% equal")
    assert share < 0.5


#: depth formats: internalformat, client format, client type, dtype
DEPTH = {"DEPTH_COMPONENT32F": (0x8CAC, 0x1902, GL_FLOAT, np.float32),
         "DEPTH_COMPONENT16": (0x81A5, 0x1902, GL_UNSIGNED_SHORT, np.uint16),
         "DEPTH_COMPONENT24": (0x81A6, 0x1902, 0x1405, np.uint32)}


@pytest.mark.parametrize("name", sorted(DEPTH))
@pytest.mark.parametrize("seamless", [False, True])
def test_shadow_cube(mesa_clean, name, seamless):
    """samplerCubeShadow with texture(): seamless compare filtering (corner sums of passing weights)."""
    from pygl_soft.soft.sampler import shadow

    ifmt, fmt, typ, dt = DEPTH[name]
    f = internal.lookup(ifmt, fmt, typ)
    failures = []
    for mn, mg in [("LINEAR", "LINEAR"), ("LINEAR_MIPMAP_LINEAR", "LINEAR"), ("NEAREST", "LINEAR"),
                   ("LINEAR_MIPMAP_NEAREST", "NEAREST")]:
        for func in ("LEQUAL", "GREATER", "NOTEQUAL"):
            rng = np.random.default_rng(_seed("shadow", name, seamless, mn, mg, func))
            cl = [rng.uniform(0, 1, (6, S, S)).astype(F32) if dt == np.float32
                  else rng.integers(0, np.iinfo(dt).max, (6, S, S), dtype=dt) for S in (8, 4, 2, 1)]
            st = stored_texels(f, cl, fmt, typ, 0)
            dirs = np.concatenate([quad_dirs(rng, 4, -3, -1), edge_dirs(rng, 1024, 0.7)])
            refs = rng.uniform(0, 1, len(dirs)).astype(F32)
            c = _vec4(dirs)
            c[:, 3] = refs
            state = dict(min_filter=mn, mag_filter=mg)
            ref = probe_glsl(cl, dict(state, compare_mode="COMPARE_REF_TO_TEXTURE", compare_func=func), [c],
                             "vec4(texture(tex, c))", target="CUBE", sampler_type="samplerCubeShadow",
                             internalformat=ifmt, format=fmt, type=typ, seamless=seamless)
            got = sample_cube_implicit(st, f, state, dirs, seamless=seamless,
                                       compare=(shadow.COMPARE_FUNCS[func], refs))
            got = np.repeat(got[:, :1], 4, axis=1)  # the shadow lookup's float is channel R
            failures.append(report(f"shadow-{name}-{seamless}-{mn}-{mg}-{func}", ref, got))
    failures = [f for f in failures if f]
    assert not failures, "\n".join(failures)
