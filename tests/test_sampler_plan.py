"""The sampler specialised from its state (pygl_soft.soft.sampler.plan), against llvmpipe."""
import numpy as np
import pytest

from conformance.probe import probe_tex
from pygl_soft.core import enums as E
from pygl_soft.formats.internal import lookup
from pygl_soft.soft.sampler import fragment_groups
from pygl_soft.soft.sampler.plan import plan_for

RGBA8 = lookup(E.GL_RGBA8)
RGB565 = lookup(E.GL_RGB565)
RGBA32F = lookup(E.GL_RGBA32F)


def test_plan_is_cached_per_state():
    a = plan_for("2D", RGBA8, {"min_filter": "NEAREST", "mag_filter": "NEAREST"})
    b = plan_for("2D", RGBA8, {"min_filter": "NEAREST", "mag_filter": "NEAREST"})
    c = plan_for("2D", RGBA8, {"min_filter": "LINEAR", "mag_filter": "NEAREST"})
    assert a is b and a is not c


@pytest.mark.parametrize("minf,magf,lod", [
    ("NEAREST", "NEAREST", "none"), ("LINEAR", "LINEAR", "none"), ("LINEAR", "NEAREST", "per-sample"),
    ("NEAREST_MIPMAP_NEAREST", "NEAREST", "per-sample"), ("LINEAR_MIPMAP_LINEAR", "LINEAR", "per-sample")])
def test_lod_stage_only_when_needed(minf, magf, lod):
    p = plan_for("2D", RGBA8, {"min_filter": minf, "mag_filter": magf})
    assert p.lod == lod
    assert ("lod" in p.stages()) == (lod != "none")


def test_stages_follow_the_state():
    p = plan_for("2D", RGBA8, {"min_filter": "LINEAR", "mag_filter": "LINEAR"})
    assert p.path == "aos8" and p.convert is None and not p.border and p.fast_2d
    p = plan_for("2D", RGB565, {"min_filter": "LINEAR", "mag_filter": "LINEAR", "wrap_s": "CLAMP_TO_BORDER"})
    assert p.path == "float" and p.convert == "to float" and p.border and not p.fast_2d
    p = plan_for("2D", RGB565, {"min_filter": "NEAREST", "mag_filter": "NEAREST"})
    assert p.path == "aos8" and p.convert == "to 8-bit codes"
    # CLAMP reaches the border only when some filter is LINEAR
    assert not plan_for("2D", RGBA32F, {"min_filter": "NEAREST", "mag_filter": "NEAREST",
                                        "wrap_s": "CLAMP"}).border
    p = plan_for("2D", RGBA8, {"min_filter": "LINEAR", "mag_filter": "LINEAR"},
                 swizzle=(E.GL_RED, E.GL_GREEN, E.GL_BLUE, E.GL_ALPHA))
    assert p.swizzle is None and "swizzle" not in p.stages()


def _chain(rng, size=16):
    from pygl_soft.soft.mipgen import generate_mipmaps

    base = rng.integers(0, 256, (size, size, 4), dtype=np.uint8)
    return [base] + [lv[0] for lv in generate_mipmaps(RGBA8, E.GL_TEXTURE_2D, base[None], size.bit_length() - 1)]


STATES = [{"min_filter": "NEAREST", "mag_filter": "NEAREST"},
          {"min_filter": "LINEAR", "mag_filter": "LINEAR", "wrap_s": "CLAMP_TO_EDGE"},
          {"min_filter": "LINEAR_MIPMAP_LINEAR", "mag_filter": "NEAREST", "wrap_t": "MIRRORED_REPEAT"},
          {"min_filter": "LINEAR", "mag_filter": "LINEAR", "wrap_s": "CLAMP_TO_BORDER",
           "border_color": (0.25, 0.5, 1.0, 0.0)}]


@pytest.mark.parametrize("i", range(len(STATES)))
def test_plan_matches_llvmpipe(mesa_clean, i):
    """textureLod and texture() through the plan, bit for bit (512 samples each)."""
    rng = np.random.default_rng(100 + i)
    levels = _chain(rng)
    state = STATES[i]
    coords = (rng.random((512, 2), dtype=np.float32) * 3 - 1).astype(np.float32)
    lod = (rng.random(512, dtype=np.float32) * 6 - 1).astype(np.float32)
    plan = plan_for("2D", RGBA8, state)
    ref = probe_tex(levels, state, coords, lod, target="2D")
    # the probe's SIMD vectors (llvmpipe decides mixed filters per 8 fragments)
    got = plan.sample(levels, coords, lod, groups=fragment_groups(np.arange(512)))
    assert np.array_equal(got.view(np.uint32), ref.view(np.uint32)), f"{(got != ref).any(1).sum()} of 512 differ"
    # texture(): the probe's 256-wide fragment grid, quads of small derivatives
    y, x = np.mgrid[0:2, 0:256].astype(np.float32)
    quads = np.stack([x / np.float32(37) + coords[0, 0], y / np.float32(11) - coords[0, 1]], -1).reshape(-1, 2)
    ref = probe_tex(levels, state, quads, target="2D", mode="implicit")
    got = plan.sample(levels, quads, width=256)
    assert np.array_equal(got.view(np.uint32), ref.view(np.uint32)), f"{(got != ref).any(1).sum()} of 512 differ"
