"""glReadPixels of every (format, type) under a set of pack states, against Mesa.

Two framebuffer contents, each on both devices:

* ``scene``: the same GL call stream drawn by pygl_soft and replayed on
  Mesa (glClear of colour, depth and stencil, then overlapping smooth
  triangles at several depths with the depth test and stencil operations
  on), so colour, depth and stencil hold what the pipeline wrote;
* ``noise``: random RGBA8 colours, Z24 depths and stencil values, drawn on
  Mesa with glDrawPixels, read back raw (GL_RGBA/GL_UNSIGNED_BYTE and
  GL_DEPTH_STENCIL/GL_UNSIGNED_INT_24_8) and stored into pygl_soft's
  buffers as they are, so every conversion sees all 256 channel values.

Each case reads one rectangle (inside, or partly or wholly outside the
framebuffer) with one (format, type) -- legal or not -- and one pack state
into a buffer pre-filled with 0xAB on both devices (Mesa through the raw
entry point): the GL error and every byte must agree. Pack-buffer cases read
into a GL_PIXEL_PACK_BUFFER at an offset (and out of bounds, and at
misaligned offsets) and compare the buffer's bytes; glReadnPixels cases
compare the bufSize check.

``run(long)`` returns ``[(case, ok, figures)]``; ``main()`` prints a table.
"""
from __future__ import annotations

import ctypes
import time
from dataclasses import dataclass, field

import numpy as np

from pygl_soft.core import enums as E
from pygl_soft.core.pixelstore import PixelStore, required_size
from pygl_soft.formats import client, internal

W, H = 13, 11
#: The "ramp" content: 256 pixels, every channel taking every 8-bit value once.
RW, RH = 64, 4

FORMATS = [E.GL_RED, E.GL_GREEN, E.GL_BLUE, E.GL_ALPHA, E.GL_RG, E.GL_RGB, E.GL_BGR, E.GL_RGBA, E.GL_BGRA,
           client.GL_ABGR_EXT, E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA, E.GL_RED_INTEGER, E.GL_RGBA_INTEGER,
           E.GL_COLOR_INDEX, E.GL_DEPTH_COMPONENT, E.GL_STENCIL_INDEX, E.GL_DEPTH_STENCIL, 0x1234,
           E.GL_INTENSITY, E.GL_RG_INTEGER, E.GL_RGB_INTEGER, E.GL_BGR_INTEGER, E.GL_BGRA_INTEGER,
           E.GL_LUMINANCE_INTEGER_EXT, client.GL_YCBCR_MESA, E.GL_DEPTH, E.GL_STENCIL]
TYPES = [E.GL_UNSIGNED_BYTE, E.GL_BYTE, E.GL_UNSIGNED_SHORT, E.GL_SHORT, E.GL_UNSIGNED_INT, E.GL_INT,
         E.GL_HALF_FLOAT, E.GL_FLOAT, E.GL_UNSIGNED_BYTE_3_3_2, E.GL_UNSIGNED_BYTE_2_3_3_REV,
         E.GL_UNSIGNED_SHORT_5_6_5, E.GL_UNSIGNED_SHORT_5_6_5_REV, E.GL_UNSIGNED_SHORT_4_4_4_4,
         E.GL_UNSIGNED_SHORT_4_4_4_4_REV, E.GL_UNSIGNED_SHORT_5_5_5_1, E.GL_UNSIGNED_SHORT_1_5_5_5_REV,
         E.GL_UNSIGNED_INT_8_8_8_8, E.GL_UNSIGNED_INT_8_8_8_8_REV, E.GL_UNSIGNED_INT_10_10_10_2,
         E.GL_UNSIGNED_INT_2_10_10_10_REV, E.GL_UNSIGNED_INT_10F_11F_11F_REV, E.GL_UNSIGNED_INT_5_9_9_9_REV,
         E.GL_UNSIGNED_INT_24_8, E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV, E.GL_BITMAP, 0x1234,
         client.GL_HALF_FLOAT_OES, client.GL_UNSIGNED_SHORT_8_8_MESA, E.GL_DOUBLE]

#: Cases expected to differ from Mesa, with the reason (none).
EXPECTED_FAILURES: dict = {}

#: The colour formats among FORMATS.
_COLOR_FORMATS = [f for f in FORMATS if internal.is_color_format(f)]

#: Pack states: (name, PixelStore fields).
PACKS = [
    ("default", dict()),
    ("align1", dict(alignment=1)),
    ("align8+row+skip", dict(alignment=8, row_length=W + 3, skip_pixels=2, skip_rows=1)),
    ("align2+skip", dict(alignment=2, skip_pixels=1, skip_rows=2)),
    ("swap", dict(swap_bytes=True, alignment=1)),
    ("swap+row+skip", dict(swap_bytes=True, row_length=W + 1, skip_pixels=1, skip_rows=1)),
    ("swap+overlap", dict(swap_bytes=True, alignment=1, row_length=3)),
    ("overlap", dict(alignment=1, row_length=2)),
    ("lsb", dict(lsb_first=True, alignment=1)),
    ("invert", dict(invert=1, alignment=2, row_length=W + 2, skip_pixels=1)),
]

#: Rectangles: (name, x, y, width, height).
RECTS = [
    ("inside", 1, 2, 7, 5),
    ("full", 0, 0, W, H),
    ("left-bottom-out", -3, -2, 8, 6),
    ("right-top-out", W - 4, H - 3, 9, 7),
    ("around", -2, -1, W + 5, H + 3),
    ("outside", W + 1, 0, 4, 3),
    ("empty", 2, 2, 0, 3),
]


@dataclass(frozen=True)
class Case:
    """One read: framebuffer content, rectangle, format, type, pack state, where."""

    content: str
    rect: tuple
    format: int
    type: int
    pack: str
    target: str = "client"     # "client", "pbo", "readn"
    offset: int = 0            # pbo: byte offset; readn: bufSize delta from the exact size


@dataclass
class Figures:
    """What one case produced on both devices."""

    soft_error: int = 0
    mesa_error: int = 0
    bytes: int = 0
    equal: int = 0
    soft_seconds: float = 0.0
    mesa_seconds: float = 0.0
    note: str = ""
    first_diff: list = field(default_factory=list)


_VENDORS = ("_EXT", "_ARB", "_OES", "_NV", "_ATI", "_SGIS", "_SGIX", "_APPLE", "_MESA", "_KHR", "_IBM", "_SUN",
            "_HP", "_INTEL", "_AMD", "_3DFX", "_IMG", "_OML", "_INGR", "_PGI", "_REND", "_WIN")


def _name(value: int) -> str:
    for key, v in vars(E).items():
        if key.startswith("GL_") and v == value and not key.endswith(_VENDORS):
            return key[3:]
    return {client.GL_ABGR_EXT: "ABGR_EXT"}.get(value, f"0x{value:04X}")


def describe(case: Case) -> str:
    """A short case label."""
    rect = next(name for name, *r in RECTS if tuple(r) == case.rect) if case.rect in [tuple(r[1:]) for r in RECTS] \
        else str(case.rect)
    extra = f" {case.target}@{case.offset}" if case.target != "client" else ""
    return f"{case.content} {rect} {_name(case.format)}/{_name(case.type)} {case.pack}{extra}"


def _hangs(format: int, type: int) -> bool:
    # measured: Mesa 22.3 loops for ever on glReadPixels(GL_STENCIL_INDEX, GL_BITMAP)
    return format == E.GL_STENCIL_INDEX and type == E.GL_BITMAP


def _safe(pack: str, rect: tuple) -> bool:
    """GL_PACK_INVERT_MESA with a rectangle clipped at the bottom makes Mesa write before the pointer
    (the clip adds SKIP_ROWS, which the inverted addressing subtracts): not run."""
    return not (dict(PACKS)[pack].get("invert") and rect[1] < 0)


def cases(long: bool, seed: int = 7) -> list:
    """The case list: every (format, type) x pack x rect in the long run; a fixed-seed slice otherwise."""
    rng = np.random.default_rng(seed)
    out = []
    rects = [tuple(r[1:]) for r in RECTS]
    for content in ("scene", "noise"):
        for f in FORMATS:
            for t in TYPES:
                if _hangs(f, t):
                    continue
                if long:
                    for pack, _ in PACKS:
                        for rect in rects:
                            if _safe(pack, rect):
                                out.append(Case(content, rect, f, t, pack))
                else:
                    # every pair once, inside and on a clipped rectangle, with a random pack state
                    out.append(Case(content, rects[0], f, t, PACKS[int(rng.integers(len(PACKS)))][0]))
                    if content == "noise" and client.check_format_type(f, t) is None:
                        rect, pack = rects[int(rng.integers(2, len(rects)))], PACKS[int(rng.integers(len(PACKS)))][0]
                        out.append(Case(content, rect, f, t, pack if _safe(pack, rect) else "default"))
    for f in FORMATS:
        for t in TYPES:
            if client.check_format_type(f, t) is None and not _hangs(f, t):
                for pack in (("default", "swap+overlap") if long else ("default",)):
                    out.append(Case("ramp", (0, 0, RW, RH), f, t, pack))
    legal = [(f, t) for f in FORMATS for t in TYPES if client.check_format_type(f, t) is None
             and internal.is_color_format(f) | (f in (E.GL_DEPTH_COMPONENT, E.GL_STENCIL_INDEX, E.GL_DEPTH_STENCIL))
             and not client.is_integer_format(f) and not _hangs(f, t)]
    picks = legal if long else [legal[int(i)] for i in rng.choice(len(legal), 12, replace=False)]
    for f, t in picks:
        for offset in (0, 8, 3, 1 << 20):
            out.append(Case("noise", rects[2], f, t, "align1" if offset != 8 else "align8+row+skip", "pbo", offset))
        for delta in (0, -1):
            out.append(Case("noise", rects[0], f, t, "default", "readn", delta))
    return out


# --------------------------------------------------------------------------
# Framebuffer contents


def _scene(g) -> None:
    """The drawn scene (any GL module: pygl_soft's or PyOpenGL's)."""
    g.glClearColor(0.2, 0.45, 0.7, 0.9)
    g.glClearDepth(0.625)
    g.glClearStencil(0x5A)
    g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT | E.GL_STENCIL_BUFFER_BIT)
    g.glEnable(E.GL_DEPTH_TEST)
    g.glDepthFunc(E.GL_LESS)
    g.glEnable(E.GL_STENCIL_TEST)
    g.glStencilFunc(E.GL_ALWAYS, 0x33, 0xFF)
    g.glStencilOp(E.GL_KEEP, E.GL_INCR, E.GL_REPLACE)
    g.glShadeModel(E.GL_SMOOTH)
    g.glBegin(E.GL_TRIANGLES)
    for (r, gr, b, a), (x, y, z) in [
        ((1.0, 0.0, 0.1, 1.0), (-0.9, -0.8, 0.5)), ((0.0, 1.0, 0.3, 0.5), (0.8, -0.7, -0.9)),
        ((0.1, 0.2, 1.0, 0.0), (-0.2, 0.9, 0.1)),
        ((0.9, 0.9, 0.0, 0.25), (-1.0, 0.6, -0.3)), ((0.3, 0.0, 0.9, 0.75), (0.95, 0.4, 0.7)),
        ((0.6, 0.5, 0.4, 1.0), (0.1, -1.0, 0.2)),
    ]:
        g.glColor4f(r, gr, b, a)
        g.glVertex3f(x, y, z)
    g.glEnd()
    g.glDisable(E.GL_DEPTH_TEST)
    g.glDisable(E.GL_STENCIL_TEST)


def _raw_gl():
    from OpenGL.raw.GL.VERSION import GL_1_0, GL_1_4, GL_1_5, GL_4_5

    return GL_1_0, GL_1_4, GL_1_5, GL_4_5


def _ptr(arr: np.ndarray):
    return ctypes.c_void_p(arr.ctypes.data)


def _mesa_read_raw(gl, x, y, w, h, format, type) -> np.ndarray:
    r0, _, _, _ = _raw_gl()
    bpp = client.layout(format, type).bytes_per_pixel
    out = np.zeros(w * h * bpp, np.uint8)
    for pname in (E.GL_PACK_ALIGNMENT,):
        gl.glPixelStorei(pname, 1)
    r0.glReadPixels(x, y, w, h, format, type, _ptr(out))
    gl.glPixelStorei(E.GL_PACK_ALIGNMENT, 4)
    return out


def setup(content: str, seed: int = 3):
    """Both devices holding ``content``: returns (soft GL module, Mesa GL module)."""
    import pygl_soft
    from pygl_soft import GL as soft
    from pygl_soft.reference import fresh_mesa

    w, h = (RW, RH) if content == "ramp" else (W, H)
    ctx = pygl_soft.create_context(w, h)
    gl = fresh_mesa(w, h)
    if content == "scene":
        _scene(soft)
        for name, args in ctx.call_log:
            getattr(gl, name)(*args)
        ctx.call_log.clear()
    else:
        rng = np.random.default_rng(seed)
        colour = rng.integers(0, 256, (h, w, 4), dtype=np.uint8)
        colour[0, :4] = [[0, 0, 0, 0], [255, 255, 255, 255], [128, 127, 1, 254], [255, 0, 255, 0]]
        depth = rng.integers(0, 1 << 24, (h, w), dtype=np.uint32)
        stencil = rng.integers(0, 256, (h, w), dtype=np.uint8)
        if content == "ramp":
            i = np.arange(w * h)
            colour = np.stack([i, 255 - i, (i * 7 + 3) % 256, (i * 13 + 5) % 256], axis=1).astype(np.uint8)
            colour = colour.reshape(h, w, 4)
            stencil = i.astype(np.uint8).reshape(h, w)
            # depths at the rounding edges of every conversion: k/255, k/65535 and half steps
            edges = np.concatenate([np.rint(np.arange(0, 256, 3) / 255 * 0xFFFFFF),
                                    np.rint(np.arange(0, 65536, 769) / 65535 * 0xFFFFFF) + 1,
                                    [0, 1, 2, 0x7FFFFF, 0x800000, 0xFFFFFE, 0xFFFFFF]])
            depth = depth.reshape(-1)
            depth[:edges.size] = np.clip(edges, 0, 0xFFFFFF).astype(np.uint32)
            depth = depth.reshape(h, w)
        depth[0, :4] = [0, 0xFFFFFF, 0x800000, 1]
        r0, r14, _, _ = _raw_gl()
        r14.glWindowPos2i(0, 0)
        gl.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 1)
        # measured: glDrawPixels(GL_DEPTH_COMPONENT, GL_FLOAT) of fl(z / 0xffffff) stores z exactly
        # (GL_UNSIGNED_INT and GL_DEPTH_STENCIL/24_8 sources are off by one on about half the values)
        zf = np.ascontiguousarray((depth.astype(np.float64) / 0xFFFFFF).astype(np.float32))
        gl.glEnable(E.GL_DEPTH_TEST)
        gl.glDepthFunc(E.GL_ALWAYS)
        r14.glWindowPos2i(0, 0)
        r0.glDrawPixels(w, h, E.GL_DEPTH_COMPONENT, E.GL_FLOAT, _ptr(zf))
        r14.glWindowPos2i(0, 0)
        r0.glDrawPixels(w, h, E.GL_STENCIL_INDEX, E.GL_UNSIGNED_BYTE, _ptr(np.ascontiguousarray(stencil)))
        gl.glDepthFunc(E.GL_LESS)
        gl.glDisable(E.GL_DEPTH_TEST)
        r14.glWindowPos2i(0, 0)  # last: a depth glDrawPixels writes the raster colour too
        r0.glDrawPixels(w, h, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _ptr(np.ascontiguousarray(colour)))
        gl.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 4)
        # whatever glDrawPixels stored, pygl_soft gets the same raw values
        c = _mesa_read_raw(gl, 0, 0, w, h, E.GL_RGBA, E.GL_UNSIGNED_BYTE).reshape(h, w, 4)
        ds = _mesa_read_raw(gl, 0, 0, w, h, E.GL_DEPTH_STENCIL, E.GL_UNSIGNED_INT_24_8).view("<u4").reshape(h, w)
        # the raw values must be what was drawn (else the content is not what it claims)
        if content == "ramp" and not (np.array_equal(c, colour) and np.array_equal(ds >> 8, depth)
                                      and np.array_equal(ds & 0xFF, stencil)):
            raise AssertionError(
                f"glDrawPixels did not store the ramp exactly: colour {np.array_equal(c, colour)} depth "
                f"{np.count_nonzero((ds >> 8) != depth)} stencil {np.array_equal(ds & 0xFF, stencil)}")
        ctx.window.color[...] = c
        ctx.window.depth[...] = ds >> 8
        ctx.window.stencil[...] = (ds & 0xFF).astype(np.uint8)
    while gl.glGetError():
        pass
    return soft, gl


# --------------------------------------------------------------------------
# Running one case

_PACK_ENUMS = {"swap_bytes": E.GL_PACK_SWAP_BYTES, "lsb_first": E.GL_PACK_LSB_FIRST,
               "row_length": E.GL_PACK_ROW_LENGTH, "skip_rows": E.GL_PACK_SKIP_ROWS,
               "skip_pixels": E.GL_PACK_SKIP_PIXELS, "alignment": E.GL_PACK_ALIGNMENT,
               "invert": 0x8758}  # GL_PACK_INVERT_MESA


def _set_pack(g, fields: dict) -> None:
    store = PixelStore(**fields)
    for key, pname in _PACK_ENUMS.items():
        g.glPixelStorei(pname, int(getattr(store, key)))


def _buffer_size(case: Case, store: PixelStore) -> int:
    _, _, w, h = case.rect
    try:
        lay = client.layout(case.format, case.type)
    except KeyError:
        return 64
    bpp = max(lay.bytes_per_pixel, 1)
    need = required_size(store, max(w, 1), max(h, 1), 1, bpp, 1, 2, case.type, packing=True)
    return need + 32


def run_case(case: Case, soft, gl) -> Figures:
    """Read ``case`` on both devices (already holding the content) and compare."""
    r0, _, r15, r45 = _raw_gl()
    fields = dict(PACKS)[case.pack]
    store = PixelStore(**fields)
    x, y, w, h = case.rect
    size = _buffer_size(case, store)
    fig = Figures()
    while gl.glGetError():
        pass
    soft.glGetError()
    if case.target == "client":
        ours = np.full(size, 0xAB, np.uint8)
        theirs = np.full(size, 0xAB, np.uint8)
        _set_pack(soft, fields)
        t0 = time.perf_counter()
        soft.glReadPixels(x, y, w, h, case.format, case.type, ours)
        fig.soft_seconds = time.perf_counter() - t0
        fig.soft_error = int(soft.glGetError())
        _set_pack(gl, fields)
        t0 = time.perf_counter()
        r0.glReadPixels(x, y, w, h, case.format, case.type, _ptr(theirs))
        fig.mesa_seconds = time.perf_counter() - t0
        fig.mesa_error = int(gl.glGetError())
    elif case.target == "readn":
        ours = np.full(size, 0xAB, np.uint8)
        theirs = np.full(size, 0xAB, np.uint8)
        lay = client.layout(case.format, case.type)
        exact = required_size(store, w, h, 1, lay.bytes_per_pixel, 1, 2, case.type)
        bufsize = exact + case.offset
        _set_pack(soft, fields)
        soft.glReadnPixels(x, y, w, h, case.format, case.type, bufsize, ours)
        fig.soft_error = int(soft.glGetError())
        _set_pack(gl, fields)
        r45.glReadnPixels(x, y, w, h, case.format, case.type, bufsize, _ptr(theirs))
        fig.mesa_error = int(gl.glGetError())
    else:
        init = np.full(size + 16, 0xAB, np.uint8)
        offset = case.offset if case.offset < (1 << 20) else size
        results = []
        for g, raw in ((soft, None), (gl, r0)):
            name = g.glGenBuffers(1)
            g.glBindBuffer(E.GL_PIXEL_PACK_BUFFER, name)
            g.glBufferData(E.GL_PIXEL_PACK_BUFFER, init.size, init, E.GL_STREAM_READ)
            _set_pack(g, fields)
            if raw is None:
                g.glReadPixels(x, y, w, h, case.format, case.type, offset)
            else:
                raw.glReadPixels(x, y, w, h, case.format, case.type, ctypes.c_void_p(offset))
            err = int(g.glGetError())
            data = np.asarray(g.glGetBufferSubData(E.GL_PIXEL_PACK_BUFFER, 0, init.size)).view(np.uint8)
            g.glBindBuffer(E.GL_PIXEL_PACK_BUFFER, 0)
            g.glDeleteBuffers(1, [name])
            results.append((err, np.array(data, np.uint8).reshape(-1)))
        (fig.soft_error, ours), (fig.mesa_error, theirs) = results
    _set_pack(soft, {})
    _set_pack(gl, {})
    fig.bytes = int(theirs.size)
    fig.equal = int(np.count_nonzero(ours == theirs))
    if fig.equal != fig.bytes:
        fig.first_diff = [int(i) for i in np.flatnonzero(ours != theirs)[:8]]
    return fig


def run(long: bool = False, progress=None) -> list:
    """Run the sweep; returns ``[(case, ok, figures)]``."""
    out = []
    by_content = {}
    for case in cases(long):
        by_content.setdefault(case.content, []).append(case)
    for content, todo in by_content.items():
        soft, gl = setup(content)
        for case in todo:
            fig = run_case(case, soft, gl)
            ok = fig.soft_error == fig.mesa_error and fig.equal == fig.bytes
            out.append((case, ok, fig))
            if progress is not None:
                progress(case, ok, fig)
    return out


def main(argv=None) -> int:
    """Print the sweep's table; ``--long`` runs every combination."""
    import sys

    argv = sys.argv[1:] if argv is None else argv
    long = "--long" in argv
    t0 = time.perf_counter()
    results = run(long)
    bad = [(c, f) for c, ok, f in results if not ok]
    accepted = sum(1 for c, ok, f in results if f.mesa_error == 0)
    soft_t = sum(f.soft_seconds for _, _, f in results)
    mesa_t = sum(f.mesa_seconds for _, _, f in results)
    print(f"{len(results)} cases ({accepted} without a GL error on Mesa), {len(results) - len(bad)} equal, "
          f"{len(bad)} different; read time soft {soft_t:.2f} s, Mesa {mesa_t:.2f} s; "
          f"wall {time.perf_counter() - t0:.1f} s")
    for case, fig in bad[:60]:
        print(f"  DIFF {describe(case)}: error soft 0x{fig.soft_error:04X} mesa 0x{fig.mesa_error:04X}, "
              f"bytes {fig.equal}/{fig.bytes} equal, first at {fig.first_diff}")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
