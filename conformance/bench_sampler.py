"""Sampler benchmark: pygl_soft against llvmpipe, the same work in the same run.

512x512 samples of a 256x256 RGBA8 mip chain, trilinear (LINEAR_MIPMAP_LINEAR,
REPEAT), coordinates of a plane seen in perspective, so that the LOD varies
over the image. llvmpipe draws a full-screen quad into a 512x512 RGBA8
framebuffer with ``texture()`` (render + glFinish timed, best of 5, after a
warm-up); pygl_soft evaluates the same per-pixel coordinates with
:func:`pygl_soft.soft.sampler.plan.plan_for`'s plan (best of 5 too, after a
warm-up). Also times a
nearest-filtered magnification (a plan with no LOD stage) against the
trilinear minification, to show that a scene pays only for the filtering it
uses.

Run: ``.venv/bin/python -m conformance.bench_sampler [--repeat N]``. With
``--repeat N`` the llvmpipe / pygl_soft pair is timed N times, alternately,
and the ratio reported is the median of the N same-run ratios (each run's
times are best-of as above); the machine's noise then moves it less.
"""
from __future__ import annotations

import time

import numpy as np

SIZE = 512
TEX = 256

_FS = """
#version 330
uniform sampler2D tex;
out vec4 color;
void main() {
    vec2 p = gl_FragCoord.xy / %d.0 * 2.0 - 1.0;
    float z = p.y + 1.05;
    color = texture(tex, vec2(p.x / z * 2.0, 4.0 / z));
}
""" % SIZE
_VS = """
#version 330
in vec2 pos;
void main() { gl_Position = vec4(pos, 0.0, 1.0); }
"""


def plane_coords() -> np.ndarray:
    """The shader's coordinates, per pixel, row-major from the bottom row (float32)."""
    f32 = np.float32
    y, x = np.mgrid[0:SIZE, 0:SIZE].astype(f32)
    px = (x + f32(0.5)) / f32(SIZE) * f32(2) - f32(1)
    py = (y + f32(0.5)) / f32(SIZE) * f32(2) - f32(1)
    z = py + f32(1.05)
    return np.stack([px / z * f32(2), f32(4) / z], axis=-1).reshape(-1, 2).astype(f32)


def mip_chain(rng) -> list:
    """A random 256x256 RGBA8 base level and the levels llvmpipe would generate."""
    from pygl_soft.core import enums as E
    from pygl_soft.formats.internal import lookup
    from pygl_soft.soft.mipgen import generate_mipmaps

    base = rng.integers(0, 256, (TEX, TEX, 4), dtype=np.uint8)
    fmt = lookup(E.GL_RGBA8)
    levels = generate_mipmaps(fmt, E.GL_TEXTURE_2D, base[None], TEX.bit_length() - 1)
    return [base] + [lv[0] for lv in levels]


def best_of(fn, repeats=5):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def time_mesa(levels) -> float:
    """llvmpipe: render the trilinear plane (plus glFinish), best of 5."""
    from conformance.probe import _context

    gl, ctx, _ = _context()
    tex = ctx.texture((TEX, TEX), 4, levels[0].tobytes())
    tex.build_mipmaps()  # allocates the chain; the levels are then written as given
    for i, lv in enumerate(levels[1:], start=1):
        tex.write(lv.tobytes(), level=i)
    import moderngl

    tex.filter = (moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR)
    tex.repeat_x = tex.repeat_y = True
    prog = ctx.program(vertex_shader=_VS, fragment_shader=_FS)
    vbo = ctx.buffer(np.array([-1, -1, 1, -1, -1, 1, 1, 1], "f4").tobytes())
    vao = ctx.vertex_array(prog, [(vbo, "2f", "pos")])
    fbo = ctx.simple_framebuffer((SIZE, SIZE), components=4)
    fbo.use()
    tex.use(0)
    prog["tex"].value = 0

    def draw():
        vao.render(moderngl.TRIANGLE_STRIP)
        ctx.finish()

    draw()
    seconds = best_of(draw)
    for obj in (vao, vbo, prog, fbo, tex):
        obj.release()
    from conformance.probe import back_to_main

    back_to_main()
    return seconds


def time_soft(levels, coords, params) -> float:
    """pygl_soft: the plan for ``params`` (:mod:`pygl_soft.soft.sampler.plan`) over the fragment grid."""
    from pygl_soft.core import enums as E
    from pygl_soft.formats.internal import lookup
    from pygl_soft.soft.sampler.plan import plan_for

    plan = plan_for("2D", lookup(E.GL_RGBA8), params)
    plan.sample(levels, coords, width=SIZE)  # warm
    # best of 5, as llvmpipe's time
    return best_of(lambda: plan.sample(levels, coords, width=SIZE), repeats=5)


def main(repeat: int = 1) -> dict:
    """Run the benchmark and print (and return) the figures.

    Parameters
    ----------
    repeat : int
        Number of alternating llvmpipe / pygl_soft timing pairs; the
        trilinear times and ratio reported are the medians over the pairs
        (``ratios`` lists each pair's ratio).
    """
    from pygl_soft.soft.sampler.state import SamplerParams

    rng = np.random.default_rng(1)
    levels = mip_chain(rng)
    coords = plane_coords()
    trilinear = SamplerParams.from_dict({"min_filter": "LINEAR_MIPMAP_LINEAR", "mag_filter": "LINEAR",
                                         "wrap_s": "REPEAT", "wrap_t": "REPEAT"})
    nearest = SamplerParams.from_dict({"min_filter": "NEAREST", "mag_filter": "NEAREST",
                                       "wrap_s": "REPEAT", "wrap_t": "REPEAT"})
    pairs = []
    for _ in range(max(1, int(repeat))):
        pairs.append((time_mesa(levels), time_soft(levels, coords, trilinear)))
    ratios = sorted(s / m for m, s in pairs)
    mesa = float(np.median([m for m, _ in pairs]))
    soft = float(np.median([s for _, s in pairs]))
    magnified = (coords * np.float32(1 / 64)).astype(np.float32)  # every quad magnifies
    soft_nearest = time_soft(levels, magnified, nearest)
    soft_tri_mag = time_soft(levels, magnified, trilinear)
    samples = SIZE * SIZE
    figures = {
        "samples": samples,
        "mesa_trilinear_ms": 1e3 * mesa,
        "soft_trilinear_ms": 1e3 * soft,
        "ratio_soft_over_mesa": float(np.median(ratios)),
        "soft_ms_per_million": 1e3 * soft / samples * 1e6,
        "mesa_ms_per_million": 1e3 * mesa / samples * 1e6,
        "soft_nearest_magnification_ms": 1e3 * soft_nearest,
        "soft_trilinear_state_magnified_ms": 1e3 * soft_tri_mag,
    }
    for key, value in figures.items():
        print(f"{key:36s} {value:12.2f}")
    if len(ratios) > 1:
        print(f"{'ratios (sorted)':36s} " + " ".join(f"{r:.2f}" for r in ratios))
    figures["ratios"] = ratios
    return figures


if __name__ == "__main__":
    import argparse

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=1, help="alternating timing pairs (median ratio reported)")
    main(ap.parse_args().repeat)
