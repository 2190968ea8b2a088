"""Depth textures against llvmpipe: depth texels, DEPTH_TEXTURE_MODE, swizzles, shadow compare.

Every case uploads the same client data to Mesa (conformance/probe.py
``probe_glsl``) and to pygl_soft's storage (``convert.to_storage``), samples
both, and compares float32 results bitwise (pygl_soft.soft.sampler.shadow
holds the facts each case shows). References are taken on and around the
texel values (the texel's own float value and one ulp either side), random
in [-0.25, 1.25], outside [0, 1], +-Inf, NaN, +-0 and denormals.

Cases print ``samples compared`` and the exact share (``pytest -s``). A
longer sweep (every format x function x filter x wrap) runs with
PYGL_LONG=1.
"""
from __future__ import annotations

import itertools
import os

import numpy as np
import pytest

from conformance import sampler_suite as suite
from conformance.probe import probe_glsl
from conformance.sampler_data import GL_ALPHA, GL_BLUE, GL_GREEN, GL_ONE, GL_RED, GL_ZERO, figures, mip_sizes, report
from conformance.sampler_data import seed_of as _seed
from conformance.sampler_data import stored_texels
from pygl_soft.formats import internal
from pygl_soft.soft.sampler import fragment_groups
from pygl_soft.soft.sampler import shadow
from pygl_soft.soft.sampler.sample_nd import sample_nd

pytestmark = pytest.mark.mesa
F32 = np.float32
LONG = os.environ.get("PYGL_LONG") == "1"

GL_DEPTH_COMPONENT, GL_DEPTH_STENCIL = 0x1902, 0x84F9
GL_UNSIGNED_INT, GL_FLOAT, GL_UNSIGNED_INT_24_8, GL_FLOAT_32_UNSIGNED_INT_24_8_REV = 0x1405, 0x1406, 0x84FA, 0x8DAD

#: name -> (internalformat, client format, client type, client words per texel)
FORMATS = {
    "DEPTH_COMPONENT16": (0x81A5, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, 1),
    "DEPTH_COMPONENT24": (0x81A6, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, 1),
    "DEPTH_COMPONENT32": (0x81A7, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, 1),
    "DEPTH_COMPONENT32F": (0x8CAC, GL_DEPTH_COMPONENT, GL_FLOAT, 1),
    "DEPTH_COMPONENT": (0x1902, GL_DEPTH_COMPONENT, GL_FLOAT, 1),
    "DEPTH24_STENCIL8": (0x88F0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, 1),
    "DEPTH32F_STENCIL8": (0x8CAD, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, 2),
}
FUNCS = ["NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS"]
FILTERS = [("NEAREST", "NEAREST"), ("LINEAR", "LINEAR"), ("LINEAR_MIPMAP_LINEAR", "LINEAR"),
           ("NEAREST_MIPMAP_NEAREST", "NEAREST"), ("LINEAR_MIPMAP_NEAREST", "NEAREST"),
           ("NEAREST_MIPMAP_LINEAR", "LINEAR"), ("LINEAR", "NEAREST"), ("NEAREST", "LINEAR")]
WRAPS = ["REPEAT", "CLAMP_TO_EDGE", "MIRRORED_REPEAT", "CLAMP_TO_BORDER", "CLAMP"]
BORDERS = [(0.375, 0.9, 0.1, 0.2), (1.5, 0, 0, 0), (-0.5, 1, 1, 1)]
LODS = np.array([-1, 0, 0.25, 0.5, 0.75, 1, 1.5, 2, 2.5, 3, 9], F32)

#: target -> (filtered dims, layered, GLSL shadow sampler, coordinate expr with ref c.w, textureLod allowed)
TARGETS = {
    "1D": (1, False, "sampler1DShadow", "vec3(c.x, 0.0, c.w)", True),
    "2D": (2, False, "sampler2DShadow", "vec3(c.xy, c.w)", True),
    "RECT": (2, False, "sampler2DRectShadow", "vec3(c.xy, c.w)", False),
    "CUBE": (2, True, "samplerCubeShadow", "vec4(c.xyz, c.w)", False),
    "1D_ARRAY": (1, True, "sampler1DArrayShadow", "vec3(c.xy, c.w)", True),
    "2D_ARRAY": (2, True, "sampler2DArrayShadow", "vec4(c.xyz, c.w)", False),
}
#: level-0 size (x first) and layers per target
SIZES = {"1D": ((16,), None), "2D": ((8, 4), None), "RECT": ((7, 5), None), "CUBE": ((8, 8), 6),
         "1D_ARRAY": ((16,), 3), "2D_ARRAY": ((8, 4), 3)}


def _pyopengl_types():
    """Let PyOpenGL upload numpy arrays with the packed depth-stencil types (it lacks them)."""
    import OpenGL.images as images

    images.TYPE_TO_ARRAYTYPE.setdefault(GL_UNSIGNED_INT_24_8, GL_UNSIGNED_INT)
    images.TYPE_TO_ARRAYTYPE.setdefault(GL_FLOAT_32_UNSIGNED_INT_24_8_REV, GL_UNSIGNED_INT)


# ---------------------------------------------------------------- data
# float depth uploads are clamped to [0, 1] (NaN -> 0); the denormal survives to the sampler
_SPECIAL_DEPTH = np.array([0.0, 1.0, 0.5, -0.0, 1e-40, 2.0 ** -24, 1 - 2.0 ** -24, 0.25, 1.5, -0.5,
                           np.nan, np.inf], F32)


def _client_image(rng, name, shape):
    """Client data of ``shape`` texels (memory order) for ``name``, trailing word axis."""
    _, fmt, typ, words = FORMATS[name]
    n = int(np.prod(shape))
    if typ == GL_FLOAT or typ == GL_FLOAT_32_UNSIGNED_INT_24_8_REV:
        d = rng.uniform(0, 1, n).astype(F32)
        pick = rng.random(n) < 0.25
        d[pick] = rng.choice(_SPECIAL_DEPTH, int(pick.sum()))
        if typ == GL_FLOAT:
            return d.reshape(shape + (1,))
        out = np.zeros((n, 2), np.uint32)
        out[:, 0] = d.view(np.uint32)
        out[:, 1] = rng.integers(0, 256, n)
        return out.reshape(shape + (2,))
    w = rng.integers(0, 2 ** 32, n, dtype=np.uint64).astype(np.uint32)
    pick = rng.random(n) < 0.2
    w[pick] = rng.choice(np.array([0, 0xFFFFFFFF, 0x80000000, 0x7FFFFFFF, 0x100, 0xFFFFFF00], np.uint32),
                         int(pick.sum()))
    return w.reshape(shape + (1,))


def client_levels(rng, name, dims, layers=None, levels=True):
    """Per-level client arrays: (W, k) 1D, (H, W, k) 2D / RECT / 1D_ARRAY, (L, H, W, k) arrays / cube."""
    out = []
    for sizes in (mip_sizes(dims) if levels else [dims]):
        shape = tuple(reversed(sizes))
        if layers is not None:
            shape = (layers,) + shape
        out.append(_client_image(rng, name, shape))
    return out


def stored_levels(name, levels):
    """pygl_soft's stored texels for the same client data."""
    ifmt, fmt, typ, words = FORMATS[name]
    f = internal.lookup(ifmt, fmt, typ)
    return f, stored_texels(f, levels, fmt, typ, words)


def make_refs(rng, f, stored, n):
    """(n,) references: texel values and their neighbours, random, out of range and specials."""
    vals = np.unique(np.concatenate([shadow.depth_values(f, s).reshape(-1) for s in stored]))
    pick = rng.choice(vals, n)
    near = np.where(rng.random(n) < 0.5, np.nextafter(pick, F32(np.inf)), np.nextafter(pick, F32(-np.inf)))
    specials = np.array([np.nan, -np.nan, np.inf, -np.inf, 0.0, -0.0, 1.0, 1e-40, -1e-40, 1.5, -0.5, 2.0,
                         np.nextafter(F32(1), F32(2)), np.nextafter(F32(0), F32(-1)), 3e38], F32)
    kind = rng.integers(0, 5, n)
    out = np.select([kind == 0, kind == 1, kind == 2, kind == 3],
                    [pick, near, rng.uniform(-0.25, 1.25, n).astype(F32), rng.choice(specials, n)],
                    rng.uniform(0, 1, n).astype(F32))
    return out.astype(F32)


def _boundaries(size):
    k = np.arange(-size, 2 * size + 1)
    b = (k / size).astype(F32)
    return np.concatenate([b, np.nextafter(b, F32(np.inf)), np.nextafter(b, F32(-np.inf)),
                           ((k + 0.5) / size).astype(F32)])


def make_coords(rng, target, n):
    """(n, k) coordinates: random and on / around texel boundaries (unnormalised for RECT)."""
    d, layered, *_ = TARGETS[target]
    dims, layers = SIZES[target]
    if target == "CUBE":
        rand = rng.uniform(-1, 1, (n, 3)).astype(F32)
        b = (np.arange(-8, 9) / 8.0).astype(F32)
        pts = rng.choice(np.concatenate([b, np.nextafter(b, F32(2)), np.nextafter(b, F32(-2))]), (n, 3))
        maj = rng.integers(0, 3, n)
        pts[np.arange(n), maj] = rng.choice(np.array([-1, 1], F32), n)
        return np.where((rng.random(n) < 0.5)[:, None], rand, pts).astype(F32)
    cols = []
    for S in dims:
        if target == "RECT":
            k = np.arange(-S, 2 * S + 1).astype(F32)
            b = np.concatenate([k, np.nextafter(k, F32(np.inf)), np.nextafter(k, F32(-np.inf)), k + F32(0.5)])
            r = rng.uniform(-S, 2 * S, n).astype(F32)
        else:
            b = _boundaries(S)
            r = rng.uniform(-1.5, 2.5, n).astype(F32)
        cols.append(np.where(rng.random(n) < 0.5, r, rng.choice(b, n)).astype(F32))
    if layered:
        cols.append(rng.choice(np.array([-1, -0.5, 0, 0.4999, 0.5, 1.5, 2.5, 3, 10], F32), n))
    return np.stack(cols, 1).astype(F32)


# ---------------------------------------------------------------- one case
def run_case(name, target, state, rng, *, func=None, form="lod", n=512, swizzle=None, depth_mode=None,
             mip=True, seamless=False):
    """Sample ``name`` on ``target`` on both sides; returns (ref, got) (N, 4) float32.

    The case is :func:`conformance.sampler_suite.shadow_case`: ``func`` None
    samples the depth as a colour (plain sampler, the whole vec4 compared);
    otherwise COMPARE_REF_TO_TEXTURE with that function through the shadow
    sampler (its float result in all four channels). ``form`` 'lod' is
    textureLod (where GLSL has it), 'implicit' is texture() with coordinates
    constant over each 2x2 quad (zero derivatives: the base level, magnified).
    """
    case = suite.shadow_case("", "", name, target, state, rng, func=func, form=form, n=n, swizzle=swizzle,
                             depth_mode=depth_mode, mip=mip, seamless=seamless)
    return suite.probe_feature(case), case.soft["llvmpipe"]()


def implicit_case(name, target, state, rng, func, n=512):
    """texture() on a shadow sampler with real per-quad derivatives (1D, 2D, 1D / 2D arrays, cube).

    The case is :func:`conformance.sampler_suite.shadow_implicit_case`:
    pygl_soft's side takes the LOD from :mod:`pygl_soft.soft.sampler.derivs`
    (``quad_derivatives``, ``compute_rho``, ``select_lod``; cube maps:
    ``cube.implicit_selection``) and filters with ``sample_nd(sel=...,
    compare=...)``.
    """
    case = suite.shadow_implicit_case("", "", name, target, state, rng, func, n)
    return suite.probe_feature(case), case.soft["llvmpipe"]()


def _state(mn, mg, wrap, border):
    return dict(min_filter=mn, mag_filter=mg, wrap_s=wrap, wrap_t=wrap, wrap_r=wrap, border_color=border)


# ---------------------------------------------------------------- tests
@pytest.mark.parametrize("name", list(FORMATS))
def test_depth_as_colour(mesa_clean, name):
    """Depth sampled through sampler2D (no compare): (D, D, D, 1), every filter pair, two wraps each."""
    failures = []
    for i, (mn, mg) in enumerate(FILTERS):
        for wrap in (WRAPS[i % 5], WRAPS[(i + 2) % 5]):
            rng = np.random.default_rng(_seed("colour", name, mn, mg, wrap))
            r = report(f"{name}-colour-{mn}-{mg}-{wrap}",
                       *figures(*run_case(name, "2D", _state(mn, mg, wrap, BORDERS[i % 3]), rng)))
            if r:
                failures.append(r)
    assert not failures, "\n".join(failures)


@pytest.mark.parametrize("name,func", list(itertools.product(FORMATS, FUNCS)))
def test_compare_2d(mesa_clean, name, func):
    """sampler2DShadow + textureLod: each function x every filter pair (wraps and borders rotated)."""
    failures = []
    j = FUNCS.index(func)
    for i, (mn, mg) in enumerate(FILTERS):
        wrap = WRAPS[(i + j) % 5]
        rng = np.random.default_rng(_seed("cmp2d", name, func, mn, mg, wrap))
        r = report(f"{name}-{func}-{mn}-{mg}-{wrap}",
                   *figures(*run_case(name, "2D", _state(mn, mg, wrap, BORDERS[(i + j) % 3]), rng, func=func)))
        if r:
            failures.append(r)
    assert not failures, "\n".join(failures)


@pytest.mark.parametrize("target", ["1D", "RECT", "CUBE", "1D_ARRAY", "2D_ARRAY"])
@pytest.mark.parametrize("name", list(FORMATS))
def test_compare_targets(mesa_clean, target, name):
    """Every other shadow sampler type: four functions each, filters / wraps rotated.

    1D and 1D arrays use textureLod; RECT, CUBE and 2D arrays texture() with
    quad-constant coordinates (the base level, magnified).
    """
    failures = []
    t = list(TARGETS).index(target)
    filters, wraps = (FILTERS[:2] + FILTERS[6:], WRAPS[1:2] + WRAPS[3:]) if target == "RECT" else (FILTERS, WRAPS)
    for k in range(4):
        func = FUNCS[(2 * k + t) % 8]
        mn, mg = filters[(k + t) % len(filters)]
        wrap = wraps[(k + 2 * t) % len(wraps)]
        rng = np.random.default_rng(_seed("targets", target, name, func, mn, wrap))
        r = report(f"{name}-{target}-{func}-{mn}-{mg}-{wrap}",
                   *figures(*run_case(name, target, _state(mn, mg, wrap, BORDERS[k % 3]), rng, func=func)))
        if r:
            failures.append(r)
    assert not failures, "\n".join(failures)


def test_compare_cube_seamless(mesa_clean):
    """samplerCubeShadow with GL_TEXTURE_CUBE_MAP_SEAMLESS: compare before the seamless filter."""
    failures = []
    for name in ("DEPTH_COMPONENT24", "DEPTH_COMPONENT32F"):
        for (mn, mg), func in zip([("LINEAR", "LINEAR"), ("LINEAR_MIPMAP_LINEAR", "LINEAR"), ("NEAREST", "LINEAR")],
                                  ("LEQUAL", "GREATER", "NOTEQUAL")):
            rng = np.random.default_rng(_seed("seamless", name, func, mn))
            r = report(f"{name}-CUBE-seamless-{func}-{mn}-{mg}",
                       *figures(*run_case(name, "CUBE", _state(mn, mg, "REPEAT", BORDERS[0]), rng, func=func,
                                          n=1024, seamless=True)))
            if r:
                failures.append(r)
    assert not failures, "\n".join(failures)


@pytest.mark.parametrize("target", ["1D", "2D", "1D_ARRAY", "2D_ARRAY", "CUBE"])
def test_compare_implicit_lod(mesa_clean, target):
    """texture() on shadow samplers with real quad derivatives: minification, mip blend, compare."""
    failures = []
    for name in ("DEPTH_COMPONENT24", "DEPTH_COMPONENT32F"):
        for (mn, mg), func in zip(FILTERS[2:6], ("LEQUAL", "GREATER", "NOTEQUAL", "LESS")):
            wrap = "CLAMP_TO_BORDER" if mn.startswith("LINEAR") else "REPEAT"
            rng = np.random.default_rng(_seed("implicit", target, name, mn, func))
            r = report(f"{name}-{target}-implicit-{func}-{mn}-{mg}",
                       *figures(*implicit_case(name, target, _state(mn, mg, wrap, BORDERS[0]), rng, func)))
            if r:
                failures.append(r)
    assert not failures, "\n".join(failures)


SWIZZLES = [None, (GL_ALPHA, GL_ONE, GL_RED, GL_ZERO), (GL_GREEN, GL_BLUE, GL_ALPHA, GL_RED),
            (GL_ZERO, GL_RED, GL_ONE, GL_GREEN), (GL_ONE, GL_ZERO, GL_ZERO, GL_ZERO)]


@pytest.mark.parametrize("mode", [None, "LUMINANCE", "INTENSITY", "ALPHA", "RED"])
def test_depth_mode_swizzle(mesa_clean, mode):
    """DEPTH_TEXTURE_MODE composed under TEXTURE_SWIZZLE, plain and compared (GLSL 4.00: ALPHA = XXXX)."""
    failures = []
    for name in ("DEPTH_COMPONENT16", "DEPTH32F_STENCIL8"):
        for i, sw in enumerate(SWIZZLES):
            for func in (None, "LEQUAL"):
                rng = np.random.default_rng(_seed("mode", mode, name, i, func))
                st = _state("LINEAR_MIPMAP_LINEAR", "LINEAR", "CLAMP_TO_BORDER", BORDERS[1])
                r = report(f"{name}-{mode}-swizzle{i}-{func}",
                           *figures(*run_case(name, "2D", st, rng, func=func, swizzle=sw, depth_mode=mode)))
                if r:
                    failures.append(r)
    assert not failures, "\n".join(failures)


def test_depth_swizzle_rules():
    """The format swizzles of the four depth modes, and ALPHA for pre-1.30 lookups."""
    X, Z, O = GL_RED, GL_ZERO, GL_ONE
    assert shadow.depth_swizzle("LUMINANCE") == (X, X, X, O)
    assert shadow.depth_swizzle("INTENSITY") == (X, X, X, X)
    assert shadow.depth_swizzle("RED") == (X, Z, Z, O)
    assert shadow.depth_swizzle("ALPHA") == (X, X, X, X)
    assert shadow.depth_swizzle(GL_ALPHA, glsl130=False) == (Z, Z, Z, X)
    assert shadow.compose_swizzle((GL_GREEN, GL_ALPHA, GL_ONE, GL_RED), (X, Z, Z, O)) == (Z, O, O, X)


_REF_TABLE = np.array([np.nan, -np.nan, np.inf, -np.inf, 1e-40, -1e-40, -0.0, 2.0, -1.0, 0.25,
                       np.nextafter(F32(0.25), F32(1)), np.nextafter(F32(1), F32(0))], F32)


@pytest.mark.parametrize("name", ["DEPTH_COMPONENT16", "DEPTH_COMPONENT32F", "DEPTH24_STENCIL8",
                                  "DEPTH32F_STENCIL8"])
def test_reference_specials(mesa_clean, name):
    """NaN / Inf / denormal / out-of-range references against texels 0, 0.25, 0.5, 1 (NEAREST).

    Unorm depth: NaN compares as 1 (clamp = max(min(ref, 1), 0), SSE
    operand order), out-of-range refs clamp, denormals are 0. Float depth:
    no clamp; NaN is false for every ordered function, true for NOTEQUAL.
    """
    _pyopengl_types()
    ifmt, fmt, typ, words = FORMATS[name]
    depth = np.array([0.0, 0.25, 0.5, 1.0], F32)
    if typ == GL_FLOAT_32_UNSIGNED_INT_24_8_REV:
        cl = np.zeros((1, 4, 2), np.uint32)
        cl[0, :, 0] = depth.view(np.uint32)
    elif typ == GL_UNSIGNED_INT_24_8:
        cl = (np.round(depth.astype(np.float64) * 0xFFFFFF).astype(np.uint32) << 8).reshape(1, 4, 1)
    elif typ == GL_UNSIGNED_INT:
        cl = np.round(depth.astype(np.float64) * 0xFFFFFFFF).astype(np.uint32).reshape(1, 4, 1)
    else:
        cl = depth.reshape(1, 4, 1)
    f, st = stored_levels(name, [cl])
    refs = np.repeat(_REF_TABLE, 4)
    inp = np.zeros((len(refs), 4), F32)
    inp[:, 0] = np.tile((np.arange(4) + 0.5) / 4, len(_REF_TABLE))
    inp[:, 1] = 0.5
    inp[:, 3] = refs
    failures = []
    for func in FUNCS:
        state = dict(min_filter="NEAREST", mag_filter="NEAREST")
        ref = probe_glsl([cl], dict(state, compare_mode="COMPARE_REF_TO_TEXTURE", compare_func=func), [inp],
                         "vec4(texture(tex, vec3(c.xy, c.w)))", sampler_type="sampler2DShadow",
                         internalformat=ifmt, format=fmt, type=typ)
        got = sample_nd(st, f, state, inp[:, :2], 0.0, compare=(shadow.COMPARE_FUNCS[func], refs))
        r = report(f"{name}-specials-{func}", *figures(ref, np.repeat(got[:, :1], 4, axis=1)))
        if r:
            failures.append(r)
    assert not failures, "\n".join(failures)


def test_reference_clamp_facts(mesa_clean):
    """The clamp of the reference, spelled out (DEPTH_COMPONENT16 vs DEPTH_COMPONENT32F)."""
    f16 = internal.lookup(0x81A5, GL_DEPTH_COMPONENT, GL_FLOAT)
    f32 = internal.lookup(0x8CAC, GL_DEPTH_COMPONENT, GL_FLOAT)
    r = np.array([np.nan, 2.0, -1.0, 1e-40, 0.5], F32)
    assert shadow.clamp_ref(f16, r).tolist() == [1.0, 1.0, 0.0, 0.0, 0.5]
    c = shadow.clamp_ref(f32, r)
    assert np.isnan(c[0]) and c[1:].tolist() == [2.0, -1.0, 0.0, 0.5]


@pytest.mark.parametrize("target", ["2D", "1D", "CUBE", "2D_ARRAY"])
def test_stencil_index_mode(mesa_clean, target):
    """DEPTH_STENCIL_TEXTURE_MODE = STENCIL_INDEX through usampler*: (S, S, S, 1), modes, borders.

    LINEAR (or a LINEAR mip filter) makes the texture incomplete: (0, 0, 0,
    0x3F800000) on an unsigned sampler; COMPARE_MODE is ignored.
    """
    _pyopengl_types()
    failures = []
    stype = {"1D": "usampler1D", "2D": "usampler2D", "2D_ARRAY": "usampler2DArray", "CUBE": "usamplerCube"}[target]
    ckey = {"1D": "c.x", "2D": "c.xy"}.get(target, "c.xyz")
    filters = [("NEAREST", "NEAREST"), ("NEAREST_MIPMAP_NEAREST", "NEAREST"), ("LINEAR", "NEAREST"),
               ("NEAREST", "LINEAR"), ("NEAREST_MIPMAP_LINEAR", "NEAREST")]
    for name in ("DEPTH24_STENCIL8", "DEPTH32F_STENCIL8"):
        for i, (mn, mg) in enumerate(filters):
            wrap = WRAPS[(i + len(name)) % 5]
            rng = np.random.default_rng(_seed("stencil", target, name, mn, mg, wrap))
            dims, layers = SIZES[target]
            cl = client_levels(rng, name, dims, layers)
            f, st = stored_levels(name, cl)
            ifmt, fmt, typ, _ = FORMATS[name]
            n = 512
            co = make_coords(rng, target, n)
            lod = rng.choice(LODS, n).astype(F32)
            inp = np.zeros((n, 4), F32)
            inp[:, :co.shape[1]] = co
            inp[:, 3] = lod
            bi = [int(rng.integers(-5, 400)), 1, 2, 3]
            mode = ["LUMINANCE", "RED", "ALPHA", "INTENSITY", None][i]
            sw = SWIZZLES[(i + 1) % len(SWIZZLES)]
            state = dict(min_filter=mn, mag_filter=mg, wrap_s=wrap, wrap_t=wrap, wrap_r=wrap)
            mst = dict(state, depth_stencil_mode=0x1901, border_color_i=bi, compare_mode="COMPARE_REF_TO_TEXTURE",
                       compare_func="LESS")
            if mode:
                mst["depth_mode"] = mode
            if sw:
                mst["swizzle"] = list(sw)
                state["swizzle"] = list(sw)
            ref = probe_glsl(cl, mst, [inp], f"textureLod(tex, {ckey}, c.w)", target=target, sampler_type=stype,
                             internalformat=ifmt, format=fmt, type=typ, out="uvec4")
            got = shadow.sample_stencil(st, f, state, co, lod, target=target, groups=fragment_groups(np.arange(n)),
                                        depth_mode=mode, border_color_i=bi)
            share = float((ref == got).all(1).mean())
            print(f"{name}-{target}-stencil-{mn}-{mg}-{wrap}: {n} samples, {share * 100:.2f}% exact")
            if share < 1:
                failures.append(f"{name}-{target}-stencil-{mn}-{mg}-{wrap}: {share:.4f}")
    assert not failures, "\n".join(failures)


def test_compare_mismatched_samplers(mesa_clean):
    """Measured, not modelled by sample_nd (GL leaves both undefined).

    A compared depth texture read through a plain sampler2D returns (0, 0, 0,
    1); a shadow sampler on a texture with COMPARE_MODE NONE returns the
    depth itself.
    """
    _pyopengl_types()
    cl = np.array([[0.0, 0.25, 0.5, 1.0]], F32)[..., None]
    inp = np.zeros((16, 4), F32)
    inp[:, 0] = np.tile((np.arange(4) + 0.5) / 4, 4)
    inp[:, 1] = 0.5
    inp[:, 3] = np.repeat([0.1, 0.3, 0.6, 2], 4)
    st = dict(min_filter="NEAREST", mag_filter="NEAREST")
    r = probe_glsl([cl], dict(st, compare_mode="COMPARE_REF_TO_TEXTURE", compare_func="LESS"), [inp],
                   "textureLod(tex, c.xy, 0.0)", internalformat=0x8CAC, format=GL_DEPTH_COMPONENT, type=GL_FLOAT)
    assert (r == np.array([0, 0, 0, 1], F32)).all()
    r = probe_glsl([cl], st, [inp], "vec4(texture(tex, vec3(c.xy, c.w)))", sampler_type="sampler2DShadow",
                   internalformat=0x8CAC, format=GL_DEPTH_COMPONENT, type=GL_FLOAT)
    assert (r[:, 0] == np.tile(cl.reshape(-1), 4)).all()


if LONG:  # the long sweep exists only with PYGL_LONG=1
    @pytest.mark.parametrize("target", list(TARGETS))
    def test_long_sweep(mesa_clean, target):
        """Every format x (no compare + 8 functions) x filter pair x wrap, per target (collected with PYGL_LONG=1)."""
        failures = []
        filters, wraps = (FILTERS[:2] + FILTERS[6:], ["CLAMP_TO_EDGE", "CLAMP", "CLAMP_TO_BORDER"]) \
            if target == "RECT" else (FILTERS, WRAPS)
        k = 0
        for name in FORMATS:
            for func in [None] + FUNCS:
                for (mn, mg) in filters:
                    for wrap in wraps:
                        rng = np.random.default_rng(_seed("long", target, name, func, mn, mg, wrap))
                        r = report(f"{name}-{target}-{func}-{mn}-{mg}-{wrap}",
                                   *figures(*run_case(name, target, _state(mn, mg, wrap, BORDERS[k % 3]), rng,
                                                      func=func)))
                        k += 1
                        if r:
                            failures.append(r)
        assert not failures, "\n".join(failures)
