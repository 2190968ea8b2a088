"""Pipeline benchmark (issue 4, "Figures"): whole draws, pygl_soft against Mesa llvmpipe in the same run.

Each benchmark is one GL call stream written once (a set-up, then a frame:
glClear, the draw, glReadPixels) and issued through both devices:
``pygl_soft.GL`` on a 512x512 pygl_soft context and PyOpenGL on a fresh
512x512 llvmpipe context (:func:`pygl_soft.reference.fresh_mesa`). A frame's
time is the draw plus the read-back (glReadPixels waits for llvmpipe to
finish); each device's time is the median of ``repeat`` frames, after one
warm-up frame, the two devices' frames alternating so that the machine's
load moves both alike. On a shared machine the load still moves them apart
now and then, so two steadier figures come with the ratio of medians: the
ratio of the fastest frames (best of ``repeat``, what each device does when
nothing else runs) and the median of the ratios of each soft frame to the
Mesa frame that follows it. Every benchmark also compares the last frame's two
images pixel by pixel: a fast wrong image is worthless.

Benchmarks:

* ``quad``: a full-screen perspective quad (glFrustum; the quad recedes
  from z = -1.5 at the bottom of the screen to z = -10 at the top, its
  corners on the screen's corners), one 256x256 RGBA8 mipmapped texture,
  LINEAR_MIPMAP_LINEAR / LINEAR, REPEAT, GL_MODULATE;
* ``mesh``: a tessellated sphere of 10,000 triangles (100 slices x 50
  stacks, glDrawElements from client arrays), the same texture, the depth
  test on and no culling (the back half is drawn and hidden by the depth
  test), in perspective;
* ``quad-4units``, ``quad-fog``, ``quad-4units-fog``: the quad with four
  texture units (each its own texture and coordinates, GL_MODULATE), with
  linear fog, and with both: ``quad`` against these shows what each stage
  costs when on;
* ``quad-4bound-1on-fogoff``: the four-unit quad's state and coordinates
  with units 1-3 disabled (textures still bound) and the fog state set but
  GL_FOG off: a stage that is off must cost nothing, so this should time
  as ``quad``.

Run: ``.venv/bin/python -m conformance.bench_pipeline [--repeat N] [--only NAME ...] [--default-malloc]``;
:func:`run` returns the figures.

pygl_soft's first context tunes glibc's malloc so that a frame's large
temporaries stay in the heap (:mod:`pygl_soft.core.allocator`);
``--default-malloc`` (the same as ``PYGL_SOFT_TUNE_MALLOC=0``) times the
untuned process instead: its frames map their pages afresh, some 6,000 page
faults (24 MB) a frame of the quad (measured with ``getrusage``).
"""
from __future__ import annotations

import time

import numpy as np

from pygl_soft.core import enums as E

SIZE = 512
TEX = 256
BENCHMARKS = ("quad", "mesh", "quad-4units", "quad-fog", "quad-4units-fog", "quad-4bound-1on-fogoff")

__all__ = ["BENCHMARKS", "run", "main", "sphere"]


def _texture(g, seed: int) -> int:
    """A 256x256 RGBA8 texture with a full chain of seeded random levels, trilinear, REPEAT."""
    from .scenes_quads import mip_chain

    tex = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, tex)
    for level, img in enumerate(mip_chain((TEX, TEX), seed)):
        g.glTexImage2D(E.GL_TEXTURE_2D, level, E.GL_RGBA8, img.shape[1], img.shape[0], 0, E.GL_RGBA,
                       E.GL_UNSIGNED_BYTE, img)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_LINEAR_MIPMAP_LINEAR)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, E.GL_LINEAR)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_WRAP_S, E.GL_REPEAT)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_WRAP_T, E.GL_REPEAT)
    return tex


def _units(g, count: int) -> None:
    """Textures on units 0 .. count-1, each enabled with GL_MODULATE."""
    for u in range(count):
        g.glActiveTexture(E.GL_TEXTURE0 + u)
        _texture(g, 11 + u)
        g.glEnable(E.GL_TEXTURE_2D)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE)
    g.glActiveTexture(E.GL_TEXTURE0)


def _projection(g) -> None:
    g.glViewport(0, 0, SIZE, SIZE)
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    # 2n/(r-l) = 1: a point (x, y, z) lands on the screen at x / -z, y / -z
    g.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 20.0)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glLoadIdentity()


#: the quad's corners: on the screen's corners (x / -z = +-1), receding from z = -1.5 to -10
_QUAD = ((-1.5, -1.5, -1.5), (1.5, -1.5, -1.5), (10.0, 10.0, -10.0), (-10.0, 10.0, -10.0))
#: texture coordinates affine in the plane (s = x / 5, t = (y + 1.5) * 0.3): a textured plane, magnified
#: about 3x at the bottom of the screen, minified towards the top
_QUAD_TC = tuple((x / 5.0, (y + 1.5) * 0.3) for x, y, _ in _QUAD)
#: per-unit texture coordinate scales and offsets of the four-unit quad
_UNIT_TC = ((1.0, 0.0), (0.5, 0.25), (2.0, -0.5), (0.75, 0.125))


def _quad_setup(units: int, fog: bool, enabled: int | None = None):
    """The quad over ``units`` textured units (the first ``enabled`` of them enabled), with or without fog.

    ``enabled`` < ``units``: the other units keep their textures, environments
    and coordinates but GL_TEXTURE_2D is off there, and the fog state is set
    but GL_FOG is off unless ``fog``: what is off must cost nothing.
    """
    enabled = units if enabled is None else enabled

    def setup(g):
        _projection(g)
        _units(g, units)
        for u in range(enabled, units):
            g.glActiveTexture(E.GL_TEXTURE0 + u)
            g.glDisable(E.GL_TEXTURE_2D)
        g.glActiveTexture(E.GL_TEXTURE0)
        if fog or enabled < units:
            if fog:
                g.glEnable(E.GL_FOG)
            g.glFogi(E.GL_FOG_MODE, E.GL_LINEAR)
            g.glFogf(E.GL_FOG_START, 2.0)
            g.glFogf(E.GL_FOG_END, 12.0)
            g.glFogfv(E.GL_FOG_COLOR, np.array([0.6, 0.7, 0.8, 1.0], np.float32))
        g.glClearColor(0.1, 0.2, 0.3, 1.0)

    def frame(g):
        g.glClear(E.GL_COLOR_BUFFER_BIT)
        g.glColor4f(0.9, 0.8, 0.7, 1.0)
        g.glBegin(E.GL_QUADS)
        for (x, y, z), (s, t) in zip(_QUAD, _QUAD_TC):
            for u in range(units):
                k, o = _UNIT_TC[u]
                g.glMultiTexCoord2f(E.GL_TEXTURE0 + u, s * k + o, t * k + o)
            g.glVertex3f(x, y, z)
        g.glEnd()
        return g.glReadPixels(0, 0, SIZE, SIZE, E.GL_RGBA, E.GL_UNSIGNED_BYTE)

    return setup, frame


def sphere(slices: int = 100, stacks: int = 50):
    """(positions (n, 3), texcoords (n, 2), colours (n, 4) ubyte, indices) of a UV sphere of radius 1.

    ``2 * slices * stacks`` triangles (the pole rows' triangles are
    degenerate on one side: they still count and still go through setup).
    """
    th = np.linspace(0.0, np.pi, stacks + 1)
    ph = np.linspace(0.0, 2 * np.pi, slices + 1)
    t, p = np.meshgrid(th, ph, indexing="ij")
    pos = np.stack([np.sin(t) * np.cos(p), np.cos(t), np.sin(t) * np.sin(p)], axis=-1).reshape(-1, 3)
    tc = np.stack([p / (2 * np.pi) * 4, t / np.pi * 2], axis=-1).reshape(-1, 2)
    rng = np.random.default_rng(5)
    col = rng.integers(128, 256, (pos.shape[0], 4), dtype=np.int64).astype(np.uint8)
    w = slices + 1
    i, j = np.mgrid[0:stacks, 0:slices]
    a = (i * w + j).ravel()
    b, c, d = a + 1, a + w + 1, a + w
    idx = np.stack([a, d, c, a, c, b], axis=1).reshape(-1).astype(np.uint32)
    return pos.astype(np.float32), tc.astype(np.float32), col, idx


def _mesh_setup():
    pos, tc, col, idx = sphere()

    def setup(g):
        _projection(g)
        g.glTranslatef(0.0, 0.0, -2.6)
        g.glRotatef(30.0, 1.0, 0.0, 0.0)
        g.glRotatef(20.0, 0.0, 1.0, 0.0)
        _units(g, 1)
        g.glEnable(E.GL_DEPTH_TEST)
        g.glClearColor(0.1, 0.2, 0.3, 1.0)
        for cap in (E.GL_VERTEX_ARRAY, E.GL_COLOR_ARRAY, E.GL_TEXTURE_COORD_ARRAY):
            g.glEnableClientState(cap)

    def frame(g):
        g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)
        g.glVertexPointer(3, E.GL_FLOAT, 0, pos)
        g.glColorPointer(4, E.GL_UNSIGNED_BYTE, 0, col)
        g.glTexCoordPointer(2, E.GL_FLOAT, 0, tc)
        g.glDrawElements(E.GL_TRIANGLES, len(idx), E.GL_UNSIGNED_INT, idx)
        return g.glReadPixels(0, 0, SIZE, SIZE, E.GL_RGBA, E.GL_UNSIGNED_BYTE)

    return setup, frame, len(idx) // 3


def _streams():
    out = {"quad": _quad_setup(1, False)}
    setup, frame, _ = _mesh_setup()
    out["mesh"] = (setup, frame)
    out["quad-4units"] = _quad_setup(4, False)
    out["quad-fog"] = _quad_setup(1, True)
    out["quad-4units-fog"] = _quad_setup(4, True)
    out["quad-4bound-1on-fogoff"] = _quad_setup(4, False, enabled=1)
    return out


def _time(fn, g) -> tuple:
    start = time.perf_counter()
    image = fn(g)
    return time.perf_counter() - start, image


def bench(name: str, repeat: int = 5) -> dict:
    """Time one benchmark on both devices (alternating frames); the figures and the image comparison."""
    import pygl_soft
    from pygl_soft import GL
    from pygl_soft.reference import fresh_mesa

    from .scenes_quads import compare

    setup, frame = _streams()[name]
    ctx = pygl_soft.create_context(SIZE, SIZE)
    setup(GL)
    gl = fresh_mesa(SIZE, SIZE)
    setup(gl)
    soft_t, mesa_t = [], []
    for k in range(max(1, int(repeat)) + 1):  # frame 0 warms both up
        pygl_soft.make_current(ctx)
        ts, ours = _time(frame, GL)
        tm, theirs = _time(frame, gl)
        if k:
            soft_t.append(ts)
            mesa_t.append(tm)
    ctx.call_log.clear()
    errors = (int(GL.glGetError()), int(gl.glGetError()))
    pygl_soft.make_current(None)
    exact, max_diff, worst, _ = compare(bytes(ours), bytes(theirs), SIZE, SIZE)
    soft, mesa = float(np.median(soft_t)), float(np.median(mesa_t))
    return {"name": name, "soft_ms": 1e3 * soft, "mesa_ms": 1e3 * mesa, "ratio": soft / mesa,
            "ratio_best": min(soft_t) / min(mesa_t),
            "ratio_paired": float(np.median(np.asarray(soft_t) / np.asarray(mesa_t))),
            "soft_ms_all": [1e3 * t for t in soft_t], "mesa_ms_all": [1e3 * t for t in mesa_t],
            "pixels": SIZE * SIZE, "exact": exact, "exact_share": exact / (SIZE * SIZE), "max_diff": max_diff,
            "worst": worst, "errors": errors}


def run(repeat: int = 5, only=None) -> dict:
    """Run the benchmarks (``only``: a subset of :data:`BENCHMARKS`); name -> figures (see :func:`bench`).

    Each figures dict holds ``soft_ms`` / ``mesa_ms`` (medians over
    ``repeat`` frames of draw + glReadPixels), ``ratio`` (soft / mesa),
    ``ratio_best`` (fastest frame against fastest frame), ``ratio_paired``
    (the median of the frame-by-frame ratios),
    ``exact_share`` (the share of pixel-identical pixels of the last
    frame), ``max_diff`` and the per-frame times.
    """
    return {name: bench(name, repeat) for name in (only or BENCHMARKS)}


def main(repeat: int = 5, only=None) -> dict:
    """Print one line per benchmark and return :func:`run`'s figures."""
    figures = {}
    for name in (only or BENCHMARKS):
        f = bench(name, repeat)
        figures[name] = f
        print(f"{name:16s} soft {f['soft_ms']:9.1f} ms  mesa {f['mesa_ms']:7.1f} ms  ratio {f['ratio']:7.1f}x  "
              f"(best {f['ratio_best']:.1f}x, paired {f['ratio_paired']:.1f}x)  exact {f['exact']}/{f['pixels']} ({100 * f['exact_share']:.3f}%) max diff {f['max_diff']}"
              + (f" errors {f['errors']}" if any(f["errors"]) else ""), flush=True)
    return figures


if __name__ == "__main__":
    import argparse

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5, help="timed frames per device (medians reported)")
    ap.add_argument("--only", nargs="*", choices=BENCHMARKS, help="a subset of the benchmarks")
    ap.add_argument("--default-malloc", action="store_true",
                    help="leave glibc's malloc untuned (PYGL_SOFT_TUNE_MALLOC=0; see pygl_soft.core.allocator)")
    args = ap.parse_args()
    if args.default_malloc:
        import os

        os.environ["PYGL_SOFT_TUNE_MALLOC"] = "0"
    main(args.repeat, args.only)
