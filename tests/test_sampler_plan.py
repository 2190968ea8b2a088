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


# ---------------------------------------------------------------- one entry point, every feature
from conformance.probe import probe_glsl  # noqa: E402
from conformance.sampler_suite import client_levels, cube_dirs, quad_coords, stored_levels  # noqa: E402

GL_DEPTH_COMPONENT, GL_FLOAT, GL_LEQUAL = 0x1902, 0x1406, 0x0203


def _exact(got, ref, what):
    got = np.asarray(got)
    same = (got.view(np.uint32) == ref.view(np.uint32)).all(1) if got.dtype.kind == "f" else (got == ref).all(1)
    assert same.all(), f"{what}: {int((~same).sum())} of {len(same)} samples differ"


def _grid(rng, k=2):
    """Whole 2x2 quads of a 256-wide grid with chosen derivatives, k coordinates (x first)."""
    q = quad_coords(rng)
    if k == 2:
        return q
    extra = rng.uniform(-1, 2, (len(q), k - 2)).astype(np.float32)
    return np.concatenate([q, extra], 1)


def test_plan_implicit_lod_on_3d_with_bias(mesa_clean):
    rng = np.random.default_rng(7)
    client = client_levels(rng, "RGBA8", (8, 8, 8))
    fmt, levels = stored_levels("RGBA8", client)
    state = {"min_filter": "LINEAR_MIPMAP_LINEAR", "mag_filter": "NEAREST"}
    coords = _grid(rng, 3)
    bias = rng.uniform(-2, 2, len(coords)).astype(np.float32)
    inp = np.concatenate([coords, bias[:, None]], 1)
    ref = probe_glsl(client, state, [inp], "texture(tex, c.xyz, c.w)", target="3D")
    got = plan_for("3D", fmt, state).sample(levels, coords, bias=bias)
    _exact(got, ref, "3D texture(bias)")


def test_plan_shadow_2d_linear(mesa_clean):
    rng = np.random.default_rng(8)
    depth = rng.random((8, 8), dtype=np.float32)
    state = {"min_filter": "LINEAR", "mag_filter": "LINEAR", "wrap_s": "CLAMP_TO_EDGE"}
    coords = rng.uniform(-0.2, 1.2, (512, 2)).astype(np.float32)
    refs = rng.random(512, dtype=np.float32)
    inp = np.concatenate([coords, np.zeros((512, 1), np.float32), refs[:, None]], 1)
    mst = dict(state, compare_mode="COMPARE_REF_TO_TEXTURE", compare_func="LEQUAL")
    ref = probe_glsl([depth], mst, [inp], "vec4(textureLod(tex, vec3(c.xy, c.w), 0.0))",
                     sampler_type="sampler2DShadow", internalformat=0x81A6, format=GL_DEPTH_COMPONENT, type=GL_FLOAT)
    from pygl_soft.formats import convert, internal
    fmt = internal.lookup(0x81A6, GL_DEPTH_COMPONENT, GL_FLOAT)
    stored = convert.to_storage(fmt, depth.reshape(-1, 1).astype(np.float64), GL_DEPTH_COMPONENT, GL_FLOAT)
    got = plan_for("2D", fmt, state, compare_func=GL_LEQUAL).sample([stored.reshape(8, 8, -1)], coords,
                                                                    np.zeros(512, np.float32), refs=refs)
    _exact(np.repeat(got[:, :1], 4, 1), ref, "sampler2DShadow")


def test_plan_seamless_cube_implicit(mesa_clean):
    rng = np.random.default_rng(9)
    client = [rng.integers(0, 256, (6, 8 >> i, 8 >> i, 4), dtype=np.uint8) for i in range(4)]
    fmt = lookup(E.GL_RGBA8)
    levels = [lv for lv in client]
    state = {"min_filter": "LINEAR_MIPMAP_LINEAR", "mag_filter": "LINEAR"}
    dirs = cube_dirs(rng, 512)
    ref = probe_glsl(client, state, [dirs], "texture(tex, c.xyz)", target="CUBE", seamless=True)
    got = plan_for("CUBE", fmt, state, seamless=True).sample(levels, dirs)
    _exact(got, ref, "seamless samplerCube texture()")


def test_plan_anisotropic_2d(mesa_clean):
    rng = np.random.default_rng(10)
    client = client_levels(rng, "RGBA8", (16, 16))
    fmt, levels = stored_levels("RGBA8", client)
    state = {"min_filter": "LINEAR_MIPMAP_LINEAR", "mag_filter": "LINEAR"}
    coords = _grid(rng)
    ref = probe_glsl(client, dict(state, max_anisotropy=8.0), [coords], "texture(tex, c.xy)")
    plan = plan_for("2D", fmt, state, max_anisotropy=8.0)
    assert "anisotropic filter" in plan.stages() and not plan.fast_2d
    _exact(plan.sample(levels, coords), ref, "anisotropic texture()")


def test_plan_integer_fetch_and_size(mesa_clean):
    rng = np.random.default_rng(11)
    client = [rng.integers(0, 2 ** 16, (4 >> i, 8 >> i, 4), dtype=np.uint16) for i in range(3)]
    from pygl_soft.formats import client as cl, convert, internal
    fmt = internal.lookup(E.GL_RGBA16UI, E.GL_RGBA_INTEGER, E.GL_UNSIGNED_SHORT)
    levels = [convert.to_storage(fmt, cl.decode(lv.tobytes(), E.GL_RGBA_INTEGER, E.GL_UNSIGNED_SHORT, lv.size // 4),
                                 E.GL_RGBA_INTEGER, E.GL_UNSIGNED_SHORT).reshape(lv.shape) for lv in client]
    state = {"min_filter": "NEAREST_MIPMAP_NEAREST", "mag_filter": "NEAREST"}
    texel = rng.integers(-1, 9, (512, 2)).astype(np.float32)
    lod = rng.integers(-1, 4, 512).astype(np.float32)
    inp = np.concatenate([texel, lod[:, None], np.zeros((512, 1), np.float32)], 1)
    kw = dict(sampler_type="usampler2D", internalformat=E.GL_RGBA16UI, format=E.GL_RGBA_INTEGER,
              type=E.GL_UNSIGNED_SHORT, out="uvec4")
    ref = probe_glsl(client, state, [inp], "texelFetch(tex, ivec2(c.xy), int(c.z))", **kw)
    plan = plan_for("2D", fmt, state)
    assert plan.path == "integer"
    _exact(plan.fetch(levels, texel.astype(np.int32), lod.astype(np.int32)), ref, "usampler2D texelFetch")
    ref = probe_glsl(client, state, [inp], "uvec4(textureSize(tex, int(c.z)), 0, 0)", **kw)
    got = plan.size(levels, lod.astype(np.int32), groups=fragment_groups(np.arange(512)))
    _exact(np.concatenate([got, np.zeros((512, 2), got.dtype)], 1).astype(np.uint32), ref, "textureSize")
