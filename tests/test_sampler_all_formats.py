"""Every colour internal format of the foundation issue, sampled on llvmpipe and by the model.

One case per distinct stored format (the internal formats GL maps to the same
gallium format share it): a 2-level chain uploaded from random GL_RGBA /
GL_FLOAT data in [-0.25, 1.25] (so clamping and every conversion take part),
LINEAR_MIPMAP_LINEAR with a LINEAR mag filter, REPEAT and CLAMP_TO_BORDER, 512
samples at random coordinates and LODs, compared bit for bit. Integer, depth
and stencil formats have their own tests (fetch, shadow).
"""
import numpy as np
import pytest

from conformance.probe import probe_glsl, probe_tex
from pygl_soft.formats import client as C, convert, internal as I
from pygl_soft.soft.sampler.fetch import fetch_dtype
from pygl_soft.soft.sampler.plan import plan_for

GL_RGBA, GL_FLOAT = 0x1908, 0x1406
_COMPRESSED_OR_SPECIAL = ("ETC", "DXT", "RGTC", "BPTC", "ASTC", "LATC", "YUV", "UYVY", "YUYV", "FXT")


def _colour_formats():
    seen = {}
    for enum in sorted(I.INTERNAL_FORMATS):
        try:
            fmt = I.lookup(enum, GL_RGBA, GL_FLOAT)
        except Exception:  # noqa: BLE001 - not valid with RGBA/FLOAT client data
            continue
        if fmt.kind in ("depth", "depth_float", "depth_stencil", "stencil") or any(
                k in fmt.pipe for k in _COMPRESSED_OR_SPECIAL):
            continue
        if np.dtype(fetch_dtype(fmt)).kind in "iu":
            continue
        seen.setdefault(fmt.pipe, enum)
    return sorted(seen.items())


FORMATS = _colour_formats()


@pytest.mark.mesa
@pytest.mark.parametrize("pipe,enum", FORMATS, ids=[p for p, _ in FORMATS])
@pytest.mark.parametrize("wrap", ["REPEAT", "CLAMP_TO_BORDER"])
def test_every_colour_format(mesa_clean, pipe, enum, wrap):
    rng = np.random.default_rng(enum)
    client = [rng.uniform(-0.25, 1.25, (8 >> k, 8 >> k, 4)).astype(np.float32) for k in range(2)]
    fmt = I.lookup(enum, GL_RGBA, GL_FLOAT)
    levels = [convert.to_storage(fmt, C.decode(lv.tobytes(), GL_RGBA, GL_FLOAT, lv.size // 4), GL_RGBA, GL_FLOAT)
              .reshape(lv.shape[:2] + (-1,)) for lv in client]
    state = {"min_filter": "LINEAR_MIPMAP_LINEAR", "mag_filter": "LINEAR", "wrap_s": wrap, "wrap_t": wrap,
             "border_color": (0.25, 1.5, -1.0, 0.7)}
    coords = rng.uniform(-1, 2, (512, 2)).astype(np.float32)
    lod = rng.uniform(-1, 2, 512).astype(np.float32)
    ref = probe_tex(client, state, coords, lod, internalformat=enum, format=GL_RGBA, type=GL_FLOAT)
    got = plan_for("2D", fmt, state).sample(levels, coords, lod)
    same = (got.view(np.uint32) == ref.view(np.uint32)).all(1)
    assert same.all(), f"{pipe}: {int((~same).sum())} of 512 differ, e.g. {got[~same][:1]} vs {ref[~same][:1]}"


@pytest.mark.mesa
@pytest.mark.parametrize("wrap", ["REPEAT", "CLAMP_TO_EDGE", "CLAMP_TO_BORDER"])
def test_stencil_index8(mesa_clean, wrap):
    """STENCIL_INDEX8 through a usampler2D: texelFetch and textureLod give (S, S, S, 1); out of range (0, 0, 0, 1)."""
    from pygl_soft.core import enums as E

    rng = np.random.default_rng(8)
    client = [rng.integers(0, 256, (4, 8), dtype=np.uint8)]
    fmt = I.lookup(E.GL_STENCIL_INDEX8, E.GL_STENCIL_INDEX, E.GL_UNSIGNED_BYTE)
    levels = [convert.to_storage(fmt, C.decode(client[0].tobytes(), E.GL_STENCIL_INDEX, E.GL_UNSIGNED_BYTE, 32),
                                 E.GL_STENCIL_INDEX, E.GL_UNSIGNED_BYTE).reshape(4, 8, 1)]
    state = {"min_filter": "NEAREST", "mag_filter": "NEAREST", "wrap_s": wrap, "wrap_t": wrap, "max_level": 0}
    texel = rng.integers(-2, 10, (512, 2)).astype(np.float32)
    st = (rng.uniform(-1, 2, (512, 2))).astype(np.float32)
    inp = np.concatenate([texel, st], 1)
    kw = dict(sampler_type="usampler2D", internalformat=E.GL_STENCIL_INDEX8, format=E.GL_STENCIL_INDEX,
              type=E.GL_UNSIGNED_BYTE, out="uvec4")
    plan = plan_for("2D", fmt, state)
    ref = probe_glsl(client, state, [inp], "texelFetch(tex, ivec2(c.xy), 0)", **kw)
    assert (plan.fetch(levels, texel.astype(np.int32), 0) == ref).all()
    ref = probe_glsl(client, state, [inp], "textureLod(tex, c.zw, 0.0)", **kw)
    assert (plan.sample(levels, st, np.zeros(512, np.float32)) == ref).all()


@pytest.mark.mesa
@pytest.mark.parametrize("enum", [0x8C43, 0x8C41, 0x8FBD, 0x8C45], ids=["SRGB8_ALPHA8", "SRGB8", "SR8", "SLUMINANCE8_ALPHA8"])
@pytest.mark.parametrize("minf,magf", [("NEAREST", "NEAREST"), ("LINEAR_MIPMAP_LINEAR", "LINEAR"),
                                       ("LINEAR", "NEAREST")])
def test_srgb_skip_decode(mesa_clean, enum, minf, magf):
    """GL_TEXTURE_SRGB_DECODE_EXT = GL_SKIP_DECODE_EXT: the codes sampled as the linear twin format."""
    rng = np.random.default_rng(enum + len(minf))
    client = [rng.integers(0, 256, (8 >> k, 8 >> k, 4), dtype=np.uint8) for k in range(2)]
    fmt = I.lookup(enum, GL_RGBA, 0x1401)
    levels = [convert.to_storage(fmt, C.decode(lv.tobytes(), GL_RGBA, 0x1401, lv.size // 4), GL_RGBA, 0x1401)
              .reshape(lv.shape[:2] + (-1,)) for lv in client]
    state = {"min_filter": minf, "mag_filter": magf}
    coords = rng.uniform(-1, 2, (512, 2)).astype(np.float32)
    lod = rng.uniform(-1, 2, 512).astype(np.float32)
    ref = probe_tex(client, dict(state, srgb_decode="SKIP_DECODE_EXT"), coords, lod, internalformat=enum,
                    format=GL_RGBA, type=0x1401)
    plan = plan_for("2D", fmt, state, srgb_decode=False)
    got = plan.sample(levels, coords, lod)
    same = (got.view(np.uint32) == ref.view(np.uint32)).all(1)
    assert same.all(), f"{int((~same).sum())} of 512 differ"
