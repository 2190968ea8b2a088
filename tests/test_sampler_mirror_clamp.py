"""GL_MIRROR_CLAMP_TO_EDGE (GL 4.4) on llvmpipe's float path, bit for bit.

``lp_build_sample_wrap_nearest``: ``itrunc(|fl(u*S)|)`` then an unsigned
min with S-1 (NaN / +-Inf / huge take the last texel);
``lp_build_sample_wrap_linear``: ``max(minps(|fl(u*S)|, S) - 0.5, 0)``, taps
``floor`` and ``min(floor + 1, S - 1)``. The format's 8-bit AoS path never
takes this wrap (it is for REPEAT / CLAMP_TO_EDGE only).
"""
import numpy as np
import pytest

from conformance.probe import probe_glsl, probe_tex
from conformance.sampler_suite import boundaries_nd, client_levels, stored_levels
from pygl_soft.soft.sampler.plan import plan_for

F32 = np.float32
MCE = 0x8743
FILTERS = [("NEAREST", "NEAREST"), ("LINEAR", "LINEAR"), ("LINEAR_MIPMAP_LINEAR", "NEAREST"),
           ("NEAREST_MIPMAP_NEAREST", "LINEAR")]
SPECIALS = np.array([np.nan, np.inf, -np.inf, 1e30, -1e30, 1e7, -1e7, -0.0], F32)


def _coords(rng, sizes, n=1024):
    rand = rng.uniform(-3, 3, (n // 2, len(sizes))).astype(F32)
    edge = np.stack([rng.choice(boundaries_nd(s), n // 2 - 64) for s in sizes], 1).astype(F32)
    spec = np.repeat(rng.choice(SPECIALS, (16, len(sizes))), 4, axis=0)  # whole SIMD half-vectors
    return np.concatenate([rand, edge, spec]).astype(F32)


@pytest.mark.mesa
@pytest.mark.parametrize("target,dims", [("1D", (16,)), ("2D", (8, 5)), ("3D", (4, 4, 8)), ("2D_ARRAY", (8, 4))])
@pytest.mark.parametrize("name", ["RGBA8", "RGBA32F"])
@pytest.mark.parametrize("minf,magf", FILTERS)
def test_mirror_clamp_to_edge(mesa_clean, target, dims, name, minf, magf):
    rng = np.random.default_rng(hash((target, name, minf, magf)) % 2 ** 32)
    layered = target == "2D_ARRAY"
    client = client_levels(rng, name, dims + ((3,) if layered else ()))
    if layered:  # the layer count is not halved down the chain
        client = [lv for lv in client if lv.shape[0] == 3]
    fmt, levels = stored_levels(name, client)
    k = len(dims)
    state = {"min_filter": minf, "mag_filter": magf, "wrap_s": MCE, "wrap_t": MCE, "wrap_r": MCE}
    coords = _coords(rng, dims)
    if layered:
        coords = np.concatenate([coords, rng.integers(0, 3, (len(coords), 1)).astype(F32)], 1)
    lod = rng.uniform(-1, 4, len(coords)).astype(F32)
    ref = probe_tex(client, state, coords, lod, target=target, internalformat=fmt.enum,
                    format=0x1908, type=0x1406 if name == "RGBA32F" else 0x1401)
    plan = plan_for(target, fmt, {kk: v for kk, v in state.items() if kk != "wrap_r"}, wrap_r=MCE)
    assert plan.path == "float"
    got = plan.sample(levels, coords, lod)
    same = (got.view(np.uint32) == ref.view(np.uint32)).all(1)
    assert same.all(), f"{int((~same).sum())} of {len(same)} samples differ, first at {np.nonzero(~same)[0][:4]}"


@pytest.mark.mesa
@pytest.mark.parametrize("minf", ["NEAREST", "LINEAR"])
def test_mirror_clamp_to_edge_with_offsets(mesa_clean, minf):
    """textureLodOffset: the offset is added to ``fl(u*S)`` before the absolute value."""
    rng = np.random.default_rng(3)
    client = client_levels(rng, "RGBA32F", (8, 8))[:1]
    fmt, levels = stored_levels("RGBA32F", client)
    state = {"min_filter": minf, "mag_filter": minf, "wrap_s": MCE, "wrap_t": MCE, "max_level": 0}
    coords = _coords(rng, (8, 8), 512)
    inp = np.concatenate([coords, np.zeros((len(coords), 2), F32)], 1)
    plan = plan_for("2D", fmt, state)
    for off in [(-3, 2), (5, -8), (7, 7)]:
        ref = probe_glsl(client, state, [inp], f"textureLodOffset(tex, c.xy, 0.0, ivec2({off[0]}, {off[1]}))",
                         internalformat=fmt.enum, format=0x1908, type=0x1406)
        got = plan.sample(levels, coords, np.zeros(len(coords), F32), offsets=off)
        same = (got.view(np.uint32) == ref.view(np.uint32)).all(1)
        assert same.all(), f"offset {off}: {int((~same).sum())} of {len(same)} differ"
