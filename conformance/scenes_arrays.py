"""The same textured scenes through every geometry path: immediate mode, client arrays, glDrawElements,
glDrawRangeElements, glArrayElement, glInterleavedArrays, buffer objects and display lists.

A scene is a tessellated plane (a grid of quads split into triangles, or
drawn as GL_QUADS / strips) seen in perspective, with a mipmapped RGBA8
texture under GL_MODULATE and a colour per vertex. Each path issues the
same geometry its own way; the call log is replayed on Mesa
(:func:`conformance.scenes_quads.compare`) and every pixel must match.

The vertex positions and texture coordinates are small integers (scaled
by the modelview and texture matrices), so every array type -- SHORT,
INT, FLOAT, DOUBLE for positions and texture coordinates; UNSIGNED_BYTE,
BYTE, UNSIGNED_SHORT, SHORT, UNSIGNED_INT, INT, FLOAT, DOUBLE for colours
(normalised) -- carries the same geometry; the colours then go through
each type's conversion (draw-time vertex fetch for draws, glColor's for
glArrayElement and for draws compiled into lists).

Run as a script for the table: ``python -m conformance.scenes_arrays``.
"""
from __future__ import annotations

import ctypes
import time
from dataclasses import dataclass

import numpy as np

import pygl_soft
from pygl_soft import GL
from pygl_soft.core import enums as E

from .scenes_quads import mip_chain, run_stream, run_table

#: known inexact cases: id -> (figures, reason); must stay empty
EXPECTED_FAILURES: dict = {}

PATHS = ("immediate", "arrays", "elements", "range_elements", "array_element", "interleaved", "buffer",
         "buffer_elements", "list_compile", "list_compile_execute", "list_arrays", "list_call_lists")

_NP = {E.GL_BYTE: np.int8, E.GL_UNSIGNED_BYTE: np.uint8, E.GL_SHORT: np.int16, E.GL_UNSIGNED_SHORT: np.uint16,
       E.GL_INT: np.int32, E.GL_UNSIGNED_INT: np.uint32, E.GL_FLOAT: np.float32, E.GL_DOUBLE: np.float64}


@dataclass(frozen=True)
class Case:
    """One scene drawn through one path."""

    path: str
    mode: str = "TRIANGLES"         # TRIANGLES (indexed grid), QUADS or TRIANGLE_STRIP (rows)
    grid: int = 6                   # quads per side
    vertex_type: int = E.GL_FLOAT
    color_type: int = E.GL_UNSIGNED_BYTE
    tex_type: int = E.GL_FLOAT
    viewport: tuple = (64, 64)
    seed: int = 3
    #: False: an orthographic view with the whole grid inside the view volume (the draw module's
    #: direct path, where GL_QUADS split differently for indexed draws and display lists)
    perspective: bool = True
    #: which of the colour and texture coordinate arrays are enabled; a disabled one leaves the
    #: current value (glColor4f / glTexCoord2f given first), which the fragment shader reads as a constant
    arrays: str = "ct"

    @property
    def id(self) -> str:
        names = {v: k for k, v in vars(E).items() if k.startswith("GL_") and isinstance(v, int)}
        short = lambda t: names.get(t, hex(t))[3:].replace("UNSIGNED_", "U")  # noqa: E731
        return (f"{self.path}-{self.mode}-g{self.grid}-v{short(self.vertex_type)}-c{short(self.color_type)}"
                f"-t{short(self.tex_type)}-vp{self.viewport[0]}x{self.viewport[1]}"
                f"{'' if self.perspective else '-ortho'}" + ("" if self.arrays == "ct" else f"-arrays-{self.arrays}"))


def geometry(case: Case):
    """(positions (n, 3) ints, texcoords (n, 2) ints, colours (n, 4) raw of the colour type, indices, mode enum)."""
    g = case.grid
    ys, xs = np.mgrid[0:g + 1, 0:g + 1]
    pos = np.stack([xs.ravel() * 2 - g, ys.ravel() * 2 - g, (xs.ravel() + ys.ravel()) % 3 - 1], axis=1)
    tex = np.stack([xs.ravel(), ys.ravel()], axis=1)  # scaled by the texture matrix
    rng = np.random.default_rng(case.seed)
    ct = case.color_type
    if ct in (E.GL_FLOAT, E.GL_DOUBLE):
        col = rng.random((pos.shape[0], 4)).astype(_NP[ct])
    else:
        info = np.iinfo(_NP[ct])
        lo = 0 if info.min == 0 else info.max // 4  # signed: positive colours (negatives clamp to 0)
        col = rng.integers(lo, info.max, (pos.shape[0], 4), dtype=np.int64, endpoint=True).astype(_NP[ct])
    w = g + 1
    quads = [(y * w + x, y * w + x + 1, (y + 1) * w + x + 1, (y + 1) * w + x) for y in range(g) for x in range(g)]
    if case.mode == "TRIANGLES":
        idx = [i for a, b, c, d in quads for i in (a, b, c, a, c, d)]
        mode = E.GL_TRIANGLES
    elif case.mode == "QUADS":
        idx = [i for q in quads for i in q]
        mode = E.GL_QUADS
    else:
        # one long strip over the first row pair of quads (a strip per row would need several draws)
        idx = [i for x in range(w) for i in (x, w + x)]
        mode = E.GL_TRIANGLE_STRIP
    return pos, tex, col, np.array(idx, np.uint32), mode


def _setup(g, case: Case):
    vw, vh = case.viewport
    tex = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, tex)
    for level, img in enumerate(mip_chain((32, 32), case.seed)):
        g.glTexImage2D(E.GL_TEXTURE_2D, level, E.GL_RGBA8, img.shape[1], img.shape[0], 0, E.GL_RGBA,
                       E.GL_UNSIGNED_BYTE, img)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_LINEAR_MIPMAP_LINEAR)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, E.GL_LINEAR)
    g.glViewport(0, 0, vw, vh)
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    if case.perspective:
        g.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0)
    else:
        g.glOrtho(-1.5, 1.5, -1.5, 1.5, -1.0, 1.0)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glLoadIdentity()
    if case.perspective:
        g.glTranslatef(0.0, 0.1, -2.2)
        g.glRotatef(-55.0, 1.0, 0.0, 0.0)
    g.glRotatef(20.0, 0.0, 0.0, 1.0)
    g.glScalef(1.0 / case.grid, 1.0 / case.grid, 0.05)
    g.glMatrixMode(E.GL_TEXTURE)
    g.glLoadIdentity()
    g.glScalef(0.75, 0.5, 1.0)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glEnable(E.GL_TEXTURE_2D)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE)


_IMM_COLOR = {E.GL_BYTE: "glColor4bv", E.GL_UNSIGNED_BYTE: "glColor4ubv", E.GL_SHORT: "glColor4sv",
              E.GL_UNSIGNED_SHORT: "glColor4usv", E.GL_INT: "glColor4iv", E.GL_UNSIGNED_INT: "glColor4uiv",
              E.GL_FLOAT: "glColor4fv", E.GL_DOUBLE: "glColor4dv"}
_IMM_SUFFIX = {E.GL_SHORT: "sv", E.GL_INT: "iv", E.GL_FLOAT: "fv", E.GL_DOUBLE: "dv"}


def _immediate(g, case, pos, tex, col, idx, mode):
    g.glBegin(mode)
    vsuf, tsuf = _IMM_SUFFIX[case.vertex_type], _IMM_SUFFIX[case.tex_type]
    for i in idx:
        getattr(g, _IMM_COLOR[case.color_type])(col[i])
        getattr(g, "glTexCoord2" + tsuf)(tex[i].astype(_NP[case.tex_type]))
        getattr(g, "glVertex3" + vsuf)(pos[i].astype(_NP[case.vertex_type]))
    g.glEnd()


def _client_arrays(g, case, pos, tex, col, source=None):
    """Point the three arrays at client data (``source`` None) or at a buffer (offsets in ``source``)."""
    g.glColor4f(0.7, 0.45, 0.3, 1.0)      # x.5/255 values: an interpolated constant would round both ways
    g.glTexCoord2f(1.3, 2.6)
    for cap, key in ((E.GL_VERTEX_ARRAY, ""), (E.GL_COLOR_ARRAY, "c"), (E.GL_TEXTURE_COORD_ARRAY, "t")):
        if key in case.arrays:
            g.glEnableClientState(cap)
    if source is None:
        g.glVertexPointer(3, case.vertex_type, 0, pos.astype(_NP[case.vertex_type]))
        g.glColorPointer(4, case.color_type, 0, col)
        g.glTexCoordPointer(2, case.tex_type, 0, tex.astype(_NP[case.tex_type]))
    else:
        voff, coff, toff = source
        g.glVertexPointer(3, case.vertex_type, 0, ctypes.c_void_p(voff))
        g.glColorPointer(4, case.color_type, 0, ctypes.c_void_p(coff))
        g.glTexCoordPointer(2, case.tex_type, 0, ctypes.c_void_p(toff))


def _upload(g, case, pos, tex, col):
    """One GL_ARRAY_BUFFER with positions, colours, texcoords back to back; returns the offsets."""
    parts = [pos.astype(_NP[case.vertex_type]).tobytes(), col.tobytes(), tex.astype(_NP[case.tex_type]).tobytes()]
    offsets, at = [], 0
    for p in parts:
        offsets.append(at)
        at += (len(p) + 7) // 8 * 8
    data = bytearray(at)
    for off, p in zip(offsets, parts):
        data[off:off + len(p)] = p
    buf = g.glGenBuffers(1)
    g.glBindBuffer(E.GL_ARRAY_BUFFER, buf)
    g.glBufferData(E.GL_ARRAY_BUFFER, len(data), bytes(data), E.GL_STATIC_DRAW)
    return offsets


def _expand(pos, tex, col, idx):
    return pos[idx], tex[idx], col[idx]


def _interleaved(g, case, pos, tex, col, idx, mode):
    # GL_T2F_C4UB_V3F: 2 floats, 4 unsigned bytes, 3 floats per vertex (24 bytes)
    p, t, c = _expand(pos, tex, col, idx)
    rec = np.zeros(len(idx), dtype=[("t", "<f4", 2), ("c", "u1", 4), ("v", "<f4", 3)])
    rec["t"], rec["c"], rec["v"] = t, c, p
    g.glInterleavedArrays(E.GL_T2F_C4UB_V3F, 0, rec.view(np.uint8).reshape(-1))
    g.glDrawArrays(mode, 0, len(idx))


def draw(g, case: Case) -> bytes:
    """Issue the case's calls through ``g`` (pygl_soft.GL); return the read-back."""
    vw, vh = case.viewport
    _setup(g, case)
    pos, tex, col, idx, mode = geometry(case)
    path = case.path
    if path == "immediate":
        _immediate(g, case, pos, tex, col, idx, mode)
    elif path == "arrays":
        p, t, c = _expand(pos, tex, col, idx)
        _client_arrays(g, case, p, t, c)
        g.glDrawArrays(mode, 0, len(idx))
    elif path == "elements":
        _client_arrays(g, case, pos, tex, col)
        g.glDrawElements(mode, len(idx), E.GL_UNSIGNED_SHORT, idx.astype(np.uint16))
    elif path == "range_elements":
        _client_arrays(g, case, pos, tex, col)
        g.glDrawRangeElements(mode, int(idx.min()), int(idx.max()), len(idx), E.GL_UNSIGNED_INT, idx)
    elif path == "array_element":
        _client_arrays(g, case, pos, tex, col)
        g.glBegin(mode)
        for i in idx:
            g.glArrayElement(int(i))
        g.glEnd()
    elif path == "interleaved":
        if case.color_type != E.GL_UNSIGNED_BYTE:
            raise ValueError("the interleaved path uses GL_T2F_C4UB_V3F (unsigned-byte colours)")
        _interleaved(g, case, pos, tex, col, idx, mode)
    elif path in ("buffer", "buffer_elements"):
        if path == "buffer":
            pos, tex, col = _expand(pos, tex, col, idx)
        offsets = _upload(g, case, pos, tex, col)
        _client_arrays(g, case, pos, tex, col, offsets)
        if path == "buffer":
            g.glDrawArrays(mode, 0, len(idx))
        else:
            ebo = g.glGenBuffers(1)
            g.glBindBuffer(E.GL_ELEMENT_ARRAY_BUFFER, ebo)
            g.glBufferData(E.GL_ELEMENT_ARRAY_BUFFER, idx.astype(np.uint8 if idx.max() < 256 else np.uint32),
                           E.GL_STATIC_DRAW)
            g.glDrawElements(mode, len(idx), E.GL_UNSIGNED_BYTE if idx.max() < 256 else E.GL_UNSIGNED_INT, None)
    elif path in ("list_compile", "list_compile_execute"):
        lst = g.glGenLists(1)
        g.glNewList(lst, E.GL_COMPILE if path == "list_compile" else E.GL_COMPILE_AND_EXECUTE)
        _immediate(g, case, pos, tex, col, idx, mode)
        g.glEndList()
        if path == "list_compile":
            g.glCallList(lst)
    elif path == "list_arrays":
        # arrays read when the list is compiled; changing them afterwards must not matter
        p, t, c = _expand(pos, tex, col, idx)
        _client_arrays(g, case, p, t, c)
        lst = g.glGenLists(1)
        g.glNewList(lst, E.GL_COMPILE)
        g.glDrawArrays(mode, 0, len(idx))
        g.glEndList()
        g.glDisableClientState(E.GL_COLOR_ARRAY)
        g.glColor4f(0.0, 1.0, 0.0, 1.0)
        g.glCallList(lst)
    elif path == "list_call_lists":
        # the geometry split into one list per row, called with glListBase + GL_2_BYTES names
        per = len(idx) // case.grid if mode != E.GL_TRIANGLE_STRIP else len(idx)
        base = g.glGenLists(case.grid + 2)
        names = []
        for k, start in enumerate(range(0, len(idx), per)):
            g.glNewList(base + 1 + k, E.GL_COMPILE)
            _immediate(g, case, pos, tex, col, idx[start:start + per], mode)
            g.glEndList()
            names.append(1 + k)
        g.glListBase(base)
        two = np.array([(n >> 8, n & 255) for n in names], np.uint8).reshape(-1)
        g.glCallLists(len(names), E.GL_2_BYTES, two)
    else:
        raise ValueError(f"unknown path {path!r}")
    return g.glReadPixels(0, 0, vw, vh, E.GL_RGBA, E.GL_UNSIGNED_BYTE)


def run_case(case: Case, keep_images: bool = False):
    """Draw ``case`` on pygl_soft, replay it on Mesa, compare (:class:`~conformance.scenes_quads.Figures`).

    Replayed through :func:`pygl_soft.reference.calls.call` (raw fallbacks for
    pointer types PyOpenGL's wrappers reject).
    """
    from pygl_soft.reference.calls import call

    return run_stream(lambda g: draw(g, case), case.viewport, keep_images, replay=call)


def path_cases() -> list:
    """Every path over the indexed triangle grid and GL_QUADS, unsigned-byte colours, float geometry."""
    return [Case(p, m) for p in PATHS for m in ("TRIANGLES", "QUADS")] + [
        Case(p, "TRIANGLE_STRIP") for p in ("immediate", "arrays", "elements", "list_arrays")] + [
        Case(p, "QUADS", grid=2, perspective=False) for p in PATHS] + [
        # the current colour / coordinate instead of an array (measured: 94.6% when the constant colour
        # was interpolated over a perspective torus)
        Case(p, "TRIANGLES", arrays=a) for p in ("arrays", "elements", "buffer_elements", "list_arrays")
        for a in ("t", "c", "")]


def type_cases() -> list:
    """Each array type for positions, texture coordinates and colours, through arrays, buffers and lists."""
    out = []
    for vt in (E.GL_SHORT, E.GL_INT, E.GL_DOUBLE):
        out.append(Case("arrays", vertex_type=vt, tex_type=vt))
    for ct in (E.GL_BYTE, E.GL_UNSIGNED_SHORT, E.GL_SHORT, E.GL_UNSIGNED_INT, E.GL_INT, E.GL_FLOAT, E.GL_DOUBLE):
        for path in ("arrays", "buffer_elements", "array_element", "list_arrays"):
            out.append(Case(path, color_type=ct, seed=5))
    return out


def main() -> int:
    """Print one line per case and the totals."""
    total, exact, bad = run_table(path_cases() + type_cases(), run_case,
                                  lambda fig: fig.exact != fig.pixels or fig.errors != (0, 0))
    for name, script in attribute_scripts().items():
        start = time.perf_counter()
        ours, theirs = run_both(script, 32, 32)
        a, b = np.array(ours[0]).reshape(-1, 4), np.array(theirs[0]).reshape(-1, 4)
        same = int((a == b).all(axis=1).sum())
        total += a.shape[0]
        exact += same
        print(f"{name}: {same}/{a.shape[0]} exact, max diff {int(np.abs(a - b).max())}, "
              f"state {'equal' if ours[1:] == theirs[1:] else 'DIFFERENT'} ({time.perf_counter() - start:.2f} s both)")
        if ours != theirs:
            bad.append(name)
    print(f"{exact}/{total} pixels exact; {len(bad)} inexact cases")
    return 1 if bad else 0



def _plain(value):
    """A comparable form of a GL return value (numpy, ctypes and PyOpenGL results alike)."""
    if value is None or isinstance(value, (str, bytes)):
        return value
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    arr = np.asarray(value)
    if arr.dtype.kind == "f":
        return arr.astype(np.float64).tolist()
    return arr.astype(np.int64).tolist()


def run_both(script, width: int = 16, height: int = 16):
    """Run ``script(g)`` on a fresh pygl_soft context and on a fresh Mesa context.

    ``script`` issues GL calls through ``g`` (``pygl_soft.GL`` or PyOpenGL's
    ``OpenGL.GL``) and returns a list of observations (glGetError codes,
    glGet values, read-backs); both lists come back in plain-Python form.
    """
    from pygl_soft.reference import fresh_mesa

    pygl_soft.create_context(width, height)
    try:
        ours = _plain(script(GL))
    finally:
        pygl_soft.make_current(None)
    gl = fresh_mesa(width, height)
    theirs = _plain(script(gl))
    while gl.glGetError():
        pass
    return ours, theirs


# --------------------------------------------------------------------------
# the other attribute arrays: normals (SPHERE_MAP texgen), fog coordinates, secondary colours
# (run_both scripts, 32x32: the read-back, the error, and for normals GL_CURRENT_NORMAL)

def _attribute_base(g):
    """A textured 5x5 quad grid in perspective; returns (positions, normals, quad indices, rng)."""
    g.glMatrixMode(E.GL_PROJECTION); g.glLoadIdentity(); g.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0)
    g.glMatrixMode(E.GL_MODELVIEW); g.glLoadIdentity(); g.glTranslatef(0, 0, -2.0); g.glRotatef(-40, 1, 0, 0)
    tex = g.glGenTextures(1); g.glBindTexture(E.GL_TEXTURE_2D, tex)
    for level, img in enumerate(mip_chain((16, 16), 3)):
        g.glTexImage2D(E.GL_TEXTURE_2D, level, E.GL_RGBA8, img.shape[1], img.shape[0], 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, img)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_LINEAR_MIPMAP_LINEAR)
    g.glEnable(E.GL_TEXTURE_2D)
    n = 5
    ys, xs = np.mgrid[0:n + 1, 0:n + 1]
    pos = np.stack([xs.ravel() / n - 0.5, ys.ravel() / n - 0.5, np.zeros(xs.size)], 1).astype(np.float32)
    rng = np.random.default_rng(1)
    nrm = rng.normal(0, 1, (xs.size, 3)); nrm[:, 2] = np.abs(nrm[:, 2]) + 0.5
    w = n + 1
    idx = np.array([i for y in range(n) for x in range(n) for i in (y*w+x, y*w+x+1, (y+1)*w+x+1, (y+1)*w+x)], np.uint16)
    return pos, nrm, idx, rng

def sphere_scene(normal_type, path):
    def script(g):
        pos, nrm, idx, rng = _attribute_base(g)
        for c in (E.GL_S, E.GL_T):
            g.glTexGeni(c, E.GL_TEXTURE_GEN_MODE, E.GL_SPHERE_MAP)
        g.glEnable(E.GL_TEXTURE_GEN_S); g.glEnable(E.GL_TEXTURE_GEN_T)
        if normal_type == E.GL_BYTE:
            nr = np.clip(nrm / np.abs(nrm).max(1, keepdims=True) * 127, -128, 127).astype(np.int8)
        elif normal_type == E.GL_SHORT:
            nr = np.clip(nrm / np.abs(nrm).max(1, keepdims=True) * 32767, -32768, 32767).astype(np.int16)
        else:
            nr = nrm.astype(np.float32)
        g.glEnableClientState(E.GL_VERTEX_ARRAY); g.glEnableClientState(E.GL_NORMAL_ARRAY)
        g.glVertexPointer(3, E.GL_FLOAT, 0, pos); g.glNormalPointer(normal_type, 0, nr)
        if path == "elements":
            g.glDrawElements(E.GL_QUADS, idx.size, E.GL_UNSIGNED_SHORT, idx)
        elif path == "list":
            g.glNewList(1, E.GL_COMPILE); g.glDrawElements(E.GL_QUADS, idx.size, E.GL_UNSIGNED_SHORT, idx); g.glEndList()
            g.glDisableClientState(E.GL_NORMAL_ARRAY); g.glCallList(1)
        elif path == "array_element":
            g.glBegin(E.GL_QUADS)
            for i in idx: g.glArrayElement(int(i))
            g.glEnd()
        return [np.frombuffer(g.glReadPixels(0, 0, 32, 32, E.GL_RGBA, E.GL_UNSIGNED_BYTE), np.uint8), g.glGetError(), g.glGetFloatv(E.GL_CURRENT_NORMAL)]
    return script

def fog_coord_scene(path):
    def script(g):
        pos, nrm, idx, rng = _attribute_base(g)
        g.glEnable(E.GL_FOG); g.glFogi(E.GL_FOG_MODE, E.GL_LINEAR); g.glFogf(E.GL_FOG_START, 0.0); g.glFogf(E.GL_FOG_END, 4.0)
        g.glFogfv(E.GL_FOG_COLOR, np.array([0.2, 0.9, 0.4, 1.0], np.float32))
        g.glFogi(E.GL_FOG_COORD_SRC, E.GL_FOG_COORD)
        fc = (rng.random(pos.shape[0]) * 5).astype(np.float32)
        g.glEnableClientState(E.GL_VERTEX_ARRAY); g.glEnableClientState(E.GL_FOG_COORD_ARRAY)
        g.glVertexPointer(3, E.GL_FLOAT, 0, pos); g.glFogCoordPointer(E.GL_FLOAT, 0, fc)
        if path == "elements":
            g.glDrawElements(E.GL_QUADS, idx.size, E.GL_UNSIGNED_SHORT, idx)
        elif path == "list":
            g.glNewList(1, E.GL_COMPILE); g.glDrawElements(E.GL_QUADS, idx.size, E.GL_UNSIGNED_SHORT, idx); g.glEndList(); g.glCallList(1)
        elif path == "array_element":
            g.glBegin(E.GL_QUADS)
            for i in idx: g.glArrayElement(int(i))
            g.glEnd()
        return [np.frombuffer(g.glReadPixels(0, 0, 32, 32, E.GL_RGBA, E.GL_UNSIGNED_BYTE), np.uint8), g.glGetError()]
    return script

def secondary_scene(path):
    def script(g):
        pos, nrm, idx, rng = _attribute_base(g)
        g.glEnable(E.GL_COLOR_SUM)
        g.glColor4f(0.3, 0.3, 0.3, 1.0)
        sc = rng.integers(0, 256, (pos.shape[0], 3), dtype=np.int64).astype(np.uint8)
        g.glEnableClientState(E.GL_VERTEX_ARRAY); g.glEnableClientState(E.GL_SECONDARY_COLOR_ARRAY)
        g.glVertexPointer(3, E.GL_FLOAT, 0, pos); g.glSecondaryColorPointer(3, E.GL_UNSIGNED_BYTE, 0, sc)
        if path == "elements":
            g.glDrawElements(E.GL_QUADS, idx.size, E.GL_UNSIGNED_SHORT, idx)
        elif path == "list":
            g.glNewList(1, E.GL_COMPILE); g.glDrawElements(E.GL_QUADS, idx.size, E.GL_UNSIGNED_SHORT, idx); g.glEndList(); g.glCallList(1)
        elif path == "array_element":
            g.glBegin(E.GL_QUADS)
            for i in idx: g.glArrayElement(int(i))
            g.glEnd()
        return [np.frombuffer(g.glReadPixels(0, 0, 32, 32, E.GL_RGBA, E.GL_UNSIGNED_BYTE), np.uint8), g.glGetError()]
    return script


def attribute_scripts() -> dict:
    """id -> run_both script for every attribute-array scene (glDrawElements, a list, glArrayElement)."""
    out = {}
    for p in ("elements", "list", "array_element"):
        for t, name in ((E.GL_FLOAT, "FLOAT"), (E.GL_BYTE, "BYTE"), (E.GL_SHORT, "SHORT")):
            out[f"sphere-normals{name}-{p}"] = sphere_scene(t, p)
        out[f"fogcoord-{p}"] = fog_coord_scene(p)
        out[f"secondary-{p}"] = secondary_scene(p)
    return out


if __name__ == "__main__":
    raise SystemExit(main())
