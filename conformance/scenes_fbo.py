"""Framebuffer objects through the GL API: pygl_soft against Mesa llvmpipe, every pixel (issue 4).

Each case is a named GL call stream (:class:`Case`) that renders into
framebuffer objects (textures and renderbuffers), then uses what it drew
(texturing the window with it, copying from it, reading it back). The
stream runs on pygl_soft, its call log is replayed on a fresh Mesa context
through :class:`pygl_soft.reference.window.WindowReplay` (framebuffer 0 is
the window on both), and compared:

* the last glReadPixels of each device, pixel by pixel;
* every value a query returned along the way (glGetError,
  glCheckFramebufferStatus, glGetIntegerv, glIsFramebuffer ...), one by
  one, and the texels of the textures the case names (glGetTexImage after
  the replay); these join the figures' pixel and exact counts.

Families: render to a texture then draw with it (mipmaps generated after
rendering, LINEAR_MIPMAP_LINEAR), render into cube-map faces, depth and
stencil in the framebuffer, no depth buffer, glCopyTexSubImage2D and
glReadPixels from a framebuffer, colour formats with fewer channels, draw
and read buffers, deleting what is bound, and the error cases (incomplete
framebuffers, bad attachments, every status).

Run as a script for the table: ``python -m conformance.scenes_fbo``.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from pygl_soft.core import enums as E
from conformance.scenes_quads import run_stream, run_table

#: known inexact cases: id -> (figures, reason)
EXPECTED_FAILURES: dict = {}

SIZE = 48
#: case id -> [(index, pygl_soft's, Mesa's)] of the query results that differed in the last run
MISMATCHES: dict = {}
#: the calls whose results are compared one by one
QUERIES = {"glGetError", "glCheckFramebufferStatus", "glGetIntegerv", "glIsFramebuffer", "glIsRenderbuffer",
           "glGetFramebufferAttachmentParameteriv", "glGetRenderbufferParameteriv", "glGenFramebuffers",
           "glGenRenderbuffers", "glIsEnabled", "glReadPixels"}


@dataclass(frozen=True)
class Case:
    """One scene: ``body(g)`` draws; the window is read back at the end (or the bound read framebuffer).

    ``textures``: ``(target, name, level[, format, type])`` of texture images compared texel by texel
    after the replay (glGetTexImage, RGBA / UNSIGNED_BYTE by default).
    """

    id: str
    body: Callable
    size: int = SIZE
    textures: tuple = field(default_factory=tuple)


class _Recorder:
    """Wraps a GL module; keeps the result of every query call, in call order."""

    def __init__(self, gl):
        self._gl, self.results = gl, []

    def __getattr__(self, name):
        fn = getattr(self._gl, name)
        if name not in QUERIES:
            return fn

        def recorded(*args):
            value = fn(*args)
            self.results.append((name, _plain(value)))
            return value

        return recorded


def _plain(value):
    if isinstance(value, (bytes, bytearray)):
        return (bytes(value),)
    array = np.asarray(value)
    return tuple(int(v) for v in array.ravel()) if array.dtype.kind in "iub" else tuple(array.ravel().tolist())


def _same_result(ours, theirs) -> bool:
    """Equal results; a glReadPixels that recorded an error returns None on pygl_soft and PyOpenGL's
    zero-filled array on Mesa (a return-value convention of core/readpixels.py, not pixels): equal."""
    if ours == theirs:
        return True
    if ours[0] == theirs[0] == "glReadPixels" and ours[1] == (None,):
        values = theirs[1]
        return all((v == b"\0" * len(v)) if isinstance(v, bytes) else v == 0 for v in values)
    return False


def run_case(case: Case, keep_images: bool = False):
    """Draw ``case`` on pygl_soft, replay it on Mesa, compare; returns :class:`Figures` (and images)."""
    from pygl_soft.reference.window import WindowReplay

    theirs: list = []
    ours_holder = {}
    translate = WindowReplay()

    def replay(gl, name, args):
        value = translate(gl, name, args)
        if name in QUERIES:
            theirs.append((name, _plain(value)))
        return value

    def fn(g):
        rec = _Recorder(g)
        ours_holder["rec"] = rec
        case.body(rec)
        return rec.glReadPixels(0, 0, case.size, case.size, E.GL_RGBA, E.GL_UNSIGNED_BYTE)

    def buffers(ctx, gl):
        from pygl_soft import GL

        ours = ours_holder["rec"].results
        # run_stream's own glGetError after the stream is replayed too: the last of Mesa's
        mesa = theirs[:-1] if theirs and theirs[-1][0] == "glGetError" else theirs
        values = max(len(ours), len(mesa))
        exact = sum(1 for a, b in zip(ours, mesa) if _same_result(a, b))
        MISMATCHES[case.id] = [(i, a, b) for i, (a, b) in enumerate(zip(ours, mesa)) if not _same_result(a, b)]
        worst = 0 if exact == values else 255
        for spec in case.textures:
            a = _texels(GL, *spec)
            b = _texels(gl, *spec)
            values += a.size // 4
            if a.shape == b.shape:
                d = np.abs(a.astype(np.int16) - b.astype(np.int16)).reshape(-1, 4).max(axis=1)
                exact += int((d == 0).sum())
                worst = max(worst, int(d.max()) if d.size else 0)
            else:
                worst = 255
        return values, exact, worst

    return run_stream(fn, (case.size, case.size), keep_images, replay=replay, buffers=buffers)


_BINDING_TARGET = {E.GL_TEXTURE_CUBE_MAP_POSITIVE_X + i: E.GL_TEXTURE_CUBE_MAP for i in range(6)}


def _texels(gl, target, name, level, fmt=E.GL_RGBA, typ=E.GL_UNSIGNED_BYTE):
    """The texels of one image (all slices / layers) as a flat (n, 4) uint8 array
    (a depth image read as GL_DEPTH_COMPONENT / GL_UNSIGNED_INT: one 32-bit value a texel)."""
    gl.glBindTexture(_BINDING_TARGET.get(target, target), name)
    data = gl.glGetTexImage(target, level, fmt, typ)
    raw = np.asarray(data).tobytes() if not isinstance(data, (bytes, bytearray)) else bytes(data)
    return np.frombuffer(raw, np.uint8).reshape(-1, 4)


# ----------------------------------------------------------------------------------------------
# helpers

def _source_texture(g, size=16, seed=3):
    """A seeded RGBA8 texture with its mip chain on unit 0 (MODULATE, LINEAR_MIPMAP_LINEAR)."""
    rng = np.random.default_rng(seed)
    tex = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, tex)
    w, level = size, 0
    while True:
        g.glTexImage2D(E.GL_TEXTURE_2D, level, E.GL_RGBA8, w, w, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE,
                       rng.integers(0, 256, (w, w, 4), dtype=np.uint8))
        if w == 1:
            break
        w, level = w // 2, level + 1
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_LINEAR_MIPMAP_LINEAR)
    return tex


def _color_texture(g, w, h, internal=E.GL_RGBA8, target=E.GL_TEXTURE_2D, filt=E.GL_NEAREST):
    tex = g.glGenTextures(1)
    g.glBindTexture(target, tex)
    g.glTexImage2D(target, 0, internal, w, h, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, None)
    g.glTexParameteri(target, E.GL_TEXTURE_MIN_FILTER, filt)
    g.glTexParameteri(target, E.GL_TEXTURE_MAG_FILTER, filt)
    return tex


def _renderbuffer(g, internal, w, h):
    rb = g.glGenRenderbuffers(1)
    g.glBindRenderbuffer(E.GL_RENDERBUFFER, rb)
    g.glRenderbufferStorage(E.GL_RENDERBUFFER, internal, w, h)
    return rb


def _perspective(g, rotate=0.0):
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    g.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 20.0)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glLoadIdentity()
    if rotate:
        g.glRotatef(rotate, 0.3, 1.0, 0.1)


def _ortho(g):
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glLoadIdentity()


def _quad(g, corners, color=(1.0, 1.0, 1.0, 1.0), tc=((0, 0), (1, 0), (1, 1), (0, 1))):
    g.glColor4f(*color)
    g.glBegin(E.GL_QUADS)
    for (x, y, z), (s, t) in zip(corners, tc):
        g.glTexCoord2f(s, t)
        g.glVertex3f(x, y, z)
    g.glEnd()


def _floor(g, y=-1.0, z0=-1.2, z1=-12.0, reps=3.0):
    _quad(g, ((-2.5, y, z0), (2.5, y, z0), (2.5, y, z1), (-2.5, y, z1)),
          tc=((0, 0), (reps, 0), (reps, reps), (0, reps)))


def _scene_into_fbo(g, size, depth=True):
    """A textured perspective scene: two intersecting quads (the depth test decides) over a clear."""
    src = _source_texture(g)
    g.glViewport(0, 0, size, size)
    g.glClearColor(0.1, 0.2, 0.3, 0.4)
    g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)
    g.glEnable(E.GL_TEXTURE_2D)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE)
    if depth:
        g.glEnable(E.GL_DEPTH_TEST)
    _perspective(g, rotate=20.0)
    _quad(g, ((-1.5, -1.2, -3.0), (1.2, -1.0, -2.0), (1.0, 1.3, -4.5), (-1.3, 1.0, -5.0)),
          color=(1.0, 0.8, 0.6, 0.9))
    _quad(g, ((-1.4, 0.9, -2.2), (1.3, 1.2, -4.8), (1.1, -1.3, -4.0), (-1.2, -1.1, -2.1)),
          color=(0.5, 1.0, 0.7, 1.0), tc=((0, 0), (2, 0), (2, 2), (0, 2)))
    g.glDisable(E.GL_DEPTH_TEST)
    g.glBindTexture(E.GL_TEXTURE_2D, 0)
    return src


def _show(g, tex, size, target=E.GL_TEXTURE_2D, filt=E.GL_LINEAR_MIPMAP_LINEAR):
    """Map ``tex`` onto a perspective floor in the window (framebuffer 0)."""
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, 0)
    g.glViewport(0, 0, size, size)
    g.glClearColor(0.0, 0.0, 0.0, 0.0)
    g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)
    g.glEnable(target)
    g.glBindTexture(target, tex)
    g.glTexParameteri(target, E.GL_TEXTURE_MIN_FILTER, filt)
    g.glTexParameteri(target, E.GL_TEXTURE_MAG_FILTER, E.GL_LINEAR)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_REPLACE)
    _perspective(g)
    _floor(g)
    _quad(g, ((-1.0, -0.2, -3.0), (1.0, -0.2, -3.0), (1.0, 1.3, -3.5), (-1.0, 1.3, -3.5)))
    g.glDisable(target)


# ----------------------------------------------------------------------------------------------
# cases

def _rtt_mipmap(g):
    """The issue's case: a 64x64 RGBA8 texture with a depth renderbuffer, mipmaps generated after."""
    tex = _color_texture(g, 64, 64)
    depth = _renderbuffer(g, E.GL_DEPTH_COMPONENT24, 64, 64)
    fbo = g.glGenFramebuffers(1)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, tex, 0)
    g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_DEPTH_ATTACHMENT, E.GL_RENDERBUFFER, depth)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    g.glGetIntegerv(E.GL_FRAMEBUFFER_BINDING)
    _scene_into_fbo(g, 64)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, 0)
    g.glBindTexture(E.GL_TEXTURE_2D, tex)
    g.glGenerateMipmap(E.GL_TEXTURE_2D)
    g.glGetError()
    _show(g, tex, SIZE)
    g.glGetError()


def _rtt_twice(g):
    """Render, draw with it, render again into the same texture (the texture changes under the FBO)."""
    tex = _color_texture(g, 32, 32)
    fbo = g.glGenFramebuffers(1)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, tex, 0)
    _scene_into_fbo(g, 32, depth=False)
    _show(g, tex, SIZE, filt=E.GL_LINEAR)
    # a glTexSubImage2D into the attached texture, then blend over it in the framebuffer
    g.glBindTexture(E.GL_TEXTURE_2D, tex)
    g.glTexSubImage2D(E.GL_TEXTURE_2D, 0, 4, 4, 8, 8, E.GL_RGBA, E.GL_UNSIGNED_BYTE,
                      np.full((8, 8, 4), (250, 10, 130, 77), np.uint8))
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    g.glViewport(0, 0, 32, 32)
    _ortho(g)
    g.glEnable(E.GL_BLEND)
    g.glBlendFunc(E.GL_DST_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)
    _quad(g, ((-0.9, -0.9, 0.0), (0.7, -0.8, 0.0), (0.9, 0.9, 0.0), (-0.8, 0.6, 0.0)), color=(0.2, 0.9, 0.4, 0.6))
    g.glDisable(E.GL_BLEND)
    _show(g, tex, SIZE, filt=E.GL_NEAREST)


def _cube_faces(g):
    """Render into two faces of a cube map (and a level-1 face), then sample it with 3-D coordinates."""
    size = 16
    cube = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_CUBE_MAP, cube)
    for face in range(6):
        for level, w in enumerate((size, size // 2, size // 4, size // 8, size // 16)):
            g.glTexImage2D(E.GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, level, E.GL_RGBA8, w, w, 0, E.GL_RGBA,
                           E.GL_UNSIGNED_BYTE, np.full((w, w, 4), (40 * face, 255 - 40 * face, 60 + level * 30, 255),
                                                       np.uint8))
    fbo = g.glGenFramebuffers(1)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    src = None
    for face, level, color in ((E.GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, (0.2, 0.3, 1.0, 0.8)),
                               (E.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, (1.0, 0.5, 0.2, 1.0)),
                               (E.GL_TEXTURE_CUBE_MAP_POSITIVE_X, 1, (0.6, 1.0, 0.3, 1.0))):
        g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, face, cube, level)
        g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
        w = size >> level
        g.glViewport(0, 0, w, w)
        if src is None:
            src = _source_texture(g, seed=face)
        g.glEnable(E.GL_TEXTURE_2D)
        g.glBindTexture(E.GL_TEXTURE_2D, src)
        _perspective(g, rotate=10.0 * (face - E.GL_TEXTURE_CUBE_MAP_POSITIVE_X))
        _quad(g, ((-1.2, -1.0, -2.5), (1.0, -1.3, -2.0), (1.3, 1.0, -3.0), (-1.0, 1.2, -2.8)), color=color)
        g.glDisable(E.GL_TEXTURE_2D)
    g.glGetFramebufferAttachmentParameteriv(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0,
                                            E.GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE)
    g.glGetFramebufferAttachmentParameteriv(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0,
                                            E.GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, 0)
    g.glViewport(0, 0, SIZE, SIZE)
    g.glClear(E.GL_COLOR_BUFFER_BIT)
    g.glEnable(E.GL_TEXTURE_CUBE_MAP)
    g.glBindTexture(E.GL_TEXTURE_CUBE_MAP, cube)
    g.glTexParameteri(E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_MIN_FILTER, E.GL_LINEAR_MIPMAP_LINEAR)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_REPLACE)
    _ortho(g)
    g.glBegin(E.GL_QUADS)
    for (x, y), st in zip(((-1, -1), (1, -1), (1, 1), (-1, 1)),
                          ((0.4, 1.0, -0.9), (1.0, 0.6, -0.5), (0.7, 1.0, 0.8), (-0.3, 1.0, -1.0))):
        g.glTexCoord3f(*st)
        g.glVertex2f(x, y)
    g.glEnd()
    g.glDisable(E.GL_TEXTURE_CUBE_MAP)


def _depth_stencil_fbo(g):
    """Depth and stencil tests in a framebuffer object (D24S8 renderbuffer), read back from it."""
    color = _renderbuffer(g, E.GL_RGBA8, SIZE, SIZE)
    ds = _renderbuffer(g, E.GL_DEPTH24_STENCIL8, SIZE, SIZE)
    fbo = g.glGenFramebuffers(1)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_RENDERBUFFER, color)
    g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_DEPTH_STENCIL_ATTACHMENT, E.GL_RENDERBUFFER, ds)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    g.glGetFramebufferAttachmentParameteriv(E.GL_FRAMEBUFFER, E.GL_DEPTH_STENCIL_ATTACHMENT,
                                            E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME)
    g.glClearStencil(0)
    g.glClear(E.GL_STENCIL_BUFFER_BIT)
    # a stencil mask from a triangle, then the scene where the stencil is 1
    g.glEnable(E.GL_STENCIL_TEST)
    g.glStencilFunc(E.GL_ALWAYS, 1, 0xFF)
    g.glStencilOp(E.GL_KEEP, E.GL_KEEP, E.GL_REPLACE)
    _ortho(g)
    g.glColorMask(0, 0, 0, 0)
    g.glBegin(E.GL_TRIANGLES)
    g.glVertex2f(-0.9, -0.8)
    g.glVertex2f(0.95, -0.3)
    g.glVertex2f(-0.2, 0.9)
    g.glEnd()
    g.glColorMask(1, 1, 1, 1)
    g.glStencilFunc(E.GL_EQUAL, 1, 0xFF)
    g.glStencilOp(E.GL_KEEP, E.GL_KEEP, E.GL_KEEP)
    _scene_into_fbo(g, SIZE)
    g.glDisable(E.GL_STENCIL_TEST)
    g.glReadBuffer(E.GL_COLOR_ATTACHMENT0)
    g.glGetIntegerv(E.GL_READ_FRAMEBUFFER_BINDING)
    g.glGetIntegerv(E.GL_READ_BUFFER)
    # the window is drawn too: the read-back below must come from the object
    g.glBindFramebuffer(E.GL_DRAW_FRAMEBUFFER, 0)
    g.glClearColor(1.0, 1.0, 0.0, 1.0)
    g.glClear(E.GL_COLOR_BUFFER_BIT)
    g.glGetIntegerv(E.GL_FRAMEBUFFER_BINDING)
    g.glGetIntegerv(E.GL_READ_FRAMEBUFFER_BINDING)


def _depth_texture(g):
    """A DEPTH_COMPONENT24 texture as the depth attachment, then drawn as a luminance texture."""
    tex = _color_texture(g, 32, 32)
    dtex = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, dtex)
    g.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_DEPTH_COMPONENT24, 32, 32, 0, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT,
                   None)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST)
    fbo = g.glGenFramebuffers(1)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, tex, 0)
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_DEPTH_ATTACHMENT, E.GL_TEXTURE_2D, dtex, 0)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    _scene_into_fbo(g, 32)
    _show(g, dtex, SIZE, filt=E.GL_NEAREST)


def _depth_copies(g):
    """Depth drawn into DEPTH_COMPONENT24 / DEPTH24_STENCIL8 attachments, copied to depth textures."""
    copies = g.glGenTextures(6)  # names 1..6; the attached depth textures are 7 and 9
    for k, (internal, point) in enumerate(((E.GL_DEPTH_COMPONENT24, E.GL_DEPTH_ATTACHMENT),
                                           (E.GL_DEPTH24_STENCIL8, E.GL_DEPTH_STENCIL_ATTACHMENT))):
        color = _renderbuffer(g, E.GL_RGBA8, 32, 32)
        dtex = g.glGenTextures(1)
        g.glBindTexture(E.GL_TEXTURE_2D, dtex)
        fmt, typ = ((E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT) if point == E.GL_DEPTH_ATTACHMENT
                    else (E.GL_DEPTH_STENCIL, E.GL_UNSIGNED_INT_24_8))
        g.glTexImage2D(E.GL_TEXTURE_2D, 0, internal, 32, 32, 0, fmt, typ, None)
        fbo = g.glGenFramebuffers(1)
        g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
        g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_RENDERBUFFER, color)
        g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, point, E.GL_TEXTURE_2D, dtex, 0)
        g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
        g.glClearDepth(0.3 + 0.2 * k)
        _scene_into_fbo(g, 32)
        for j, dst_format in enumerate((E.GL_DEPTH_COMPONENT16, E.GL_DEPTH_COMPONENT24, E.GL_DEPTH_COMPONENT32F)):
            g.glBindTexture(E.GL_TEXTURE_2D, copies[3 * k + j])
            g.glCopyTexImage2D(E.GL_TEXTURE_2D, 0, dst_format, 2, 3, 24, 20, 0)
            g.glGetError()
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, 0)
    g.glClearDepth(1.0)


def _no_depth(g):
    """A colour-only framebuffer with GL_DEPTH_TEST and GL_STENCIL_TEST on: both act as disabled."""
    tex = _color_texture(g, SIZE, SIZE)
    fbo = g.glGenFramebuffers(1)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, tex, 0)
    g.glEnable(E.GL_STENCIL_TEST)
    g.glStencilFunc(E.GL_NEVER, 0, 0xFF)
    g.glDepthFunc(E.GL_NEVER)
    _scene_into_fbo(g, SIZE)
    g.glDisable(E.GL_STENCIL_TEST)
    g.glDepthFunc(E.GL_LESS)
    g.glIsEnabled(E.GL_STENCIL_TEST)


def _copy_from_fbo(g):
    """glCopyTexSubImage2D and glCopyTexImage2D from a framebuffer object into other textures."""
    tex = _color_texture(g, 32, 32)
    fbo = g.glGenFramebuffers(1)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, tex, 0)
    _scene_into_fbo(g, 32, depth=False)
    dst = _color_texture(g, 32, 32)
    g.glTexSubImage2D(E.GL_TEXTURE_2D, 0, 0, 0, 32, 32, E.GL_RGBA, E.GL_UNSIGNED_BYTE,
                      np.full((32, 32, 4), (9, 99, 199, 255), np.uint8))
    g.glCopyTexSubImage2D(E.GL_TEXTURE_2D, 0, 3, 5, 2, 1, 24, 20)
    copy = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, copy)
    g.glCopyTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGB8, 4, 2, 16, 16, 0)
    g.glGetError()
    _show(g, dst, SIZE, filt=E.GL_LINEAR)
    g.glEnable(E.GL_TEXTURE_2D)
    g.glBindTexture(E.GL_TEXTURE_2D, copy)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST)
    _ortho(g)
    _quad(g, ((-1.0, -1.0, 0.0), (-0.2, -1.0, 0.0), (-0.2, -0.2, 0.0), (-1.0, -0.2, 0.0)))
    g.glDisable(E.GL_TEXTURE_2D)


def _read_from_fbo(g):
    """glReadPixels from a renderbuffer framebuffer while the window holds something else."""
    color = _renderbuffer(g, E.GL_RGBA8, SIZE, SIZE)
    fbo = g.glGenFramebuffers(1)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_RENDERBUFFER, color)
    _scene_into_fbo(g, SIZE, depth=False)
    g.glBindFramebuffer(E.GL_DRAW_FRAMEBUFFER, 0)
    g.glClearColor(0.0, 1.0, 1.0, 1.0)
    g.glClear(E.GL_COLOR_BUFFER_BIT)
    g.glReadPixels(0, 0, 8, 8, E.GL_RGBA, E.GL_FLOAT)
    g.glGetError()


def _format_case(internal):
    """Blend into a texture of ``internal`` (dst colour and alpha read back), then show it."""
    def body(g):
        tex = _color_texture(g, 32, 32, internal)
        g.glTexSubImage2D(E.GL_TEXTURE_2D, 0, 0, 0, 32, 32, E.GL_RGBA, E.GL_UNSIGNED_BYTE,
                          np.random.default_rng(internal).integers(0, 256, (32, 32, 4), dtype=np.uint8))
        fbo = g.glGenFramebuffers(1)
        g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
        g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, tex, 0)
        g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
        g.glViewport(0, 0, 32, 32)
        _ortho(g)
        g.glEnable(E.GL_BLEND)
        g.glBlendFuncSeparate(E.GL_DST_ALPHA, E.GL_DST_COLOR, E.GL_ONE_MINUS_DST_ALPHA, E.GL_SRC_ALPHA)
        _quad(g, ((-0.9, -1.0, 0.0), (0.8, -0.7, 0.0), (1.0, 0.9, 0.0), (-0.7, 0.8, 0.0)), color=(0.3, 0.6, 0.9, 0.7))
        g.glBlendFunc(E.GL_ONE_MINUS_DST_ALPHA, E.GL_DST_ALPHA)
        _quad(g, ((-0.5, -0.5, 0.0), (0.6, -0.4, 0.0), (0.5, 0.6, 0.0), (-0.6, 0.4, 0.0)), color=(0.9, 0.1, 0.5, 0.3))
        g.glDisable(E.GL_BLEND)
        g.glReadPixels(0, 0, 32, 32, E.GL_RGBA, E.GL_UNSIGNED_BYTE)
        g.glReadPixels(3, 5, 7, 4, E.GL_RGBA, E.GL_FLOAT)
        copy = g.glGenTextures(1)  # name 2
        g.glBindTexture(E.GL_TEXTURE_2D, copy)
        g.glCopyTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 0, 0, 32, 32, 0)
        g.glGetError()
        _show(g, tex, SIZE, filt=E.GL_NEAREST)
    return body


def _draw_read_buffers(g):
    """Two colour attachments: glDrawBuffer picks which is drawn, glReadBuffer which is read; GL_NONE."""
    a = _color_texture(g, SIZE, SIZE)
    b = _color_texture(g, SIZE, SIZE)
    fbo = g.glGenFramebuffers(1)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, a, 0)
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT3, E.GL_TEXTURE_2D, b, 0)
    g.glClearColor(0.5, 0.25, 0.75, 1.0)
    g.glClear(E.GL_COLOR_BUFFER_BIT)
    g.glDrawBuffer(E.GL_COLOR_ATTACHMENT3)
    g.glGetIntegerv(E.GL_DRAW_BUFFER)
    g.glClearColor(0.0, 0.0, 1.0, 1.0)
    g.glClear(E.GL_COLOR_BUFFER_BIT)
    _scene_into_fbo(g, SIZE, depth=False)
    g.glDrawBuffer(E.GL_NONE)
    g.glClearColor(1.0, 0.0, 0.0, 1.0)
    g.glClear(E.GL_COLOR_BUFFER_BIT)  # writes nothing
    g.glDrawBuffer(E.GL_BACK)  # INVALID_OPERATION on an object
    g.glGetError()
    g.glDrawBuffer(E.GL_COLOR_ATTACHMENT1)  # an empty point: allowed, draws nothing
    g.glGetError()
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    _quad(g, ((-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)))
    g.glReadBuffer(E.GL_COLOR_ATTACHMENT2)  # empty: no colour to read
    g.glReadPixels(0, 0, 2, 2, E.GL_RGBA, E.GL_UNSIGNED_BYTE)
    g.glGetError()
    g.glReadPixels(0, 0, 2, 2, E.GL_DEPTH_COMPONENT, E.GL_FLOAT)  # no depth attachment
    g.glGetError()
    t = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, t)
    g.glCopyTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 0, 0, 4, 4, 0)
    g.glGetError()
    g.glCopyTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_DEPTH_COMPONENT24, 0, 0, 4, 4, 0)
    g.glGetError()
    g.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 4, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, None)
    g.glCopyTexSubImage2D(E.GL_TEXTURE_2D, 0, 0, 0, 0, 0, 4, 4)
    g.glGetError()
    g.glReadBuffer(E.GL_NONE)
    g.glCopyTexSubImage2D(E.GL_TEXTURE_2D, 0, 0, 0, 0, 0, 4, 4)
    g.glGetError()
    g.glGetIntegerv(E.GL_READ_BUFFER)
    g.glReadBuffer(E.GL_COLOR_ATTACHMENT8)
    g.glGetError()
    g.glReadBuffer(E.GL_FRONT)
    g.glGetError()
    g.glReadBuffer(E.GL_COLOR_ATTACHMENT3)
    g.glGetIntegerv(E.GL_READ_BUFFER)
    # the window's buffers
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, 0)
    g.glGetIntegerv(E.GL_DRAW_BUFFER)
    g.glGetIntegerv(E.GL_READ_BUFFER)
    for buf in (E.GL_COLOR_ATTACHMENT0, E.GL_RIGHT, E.GL_AUX1, 0x1234, E.GL_FRONT_LEFT):
        g.glDrawBuffer(buf)
        g.glGetError()
    g.glGetIntegerv(E.GL_DRAW_BUFFER)
    g.glDrawBuffer(E.GL_NONE)
    g.glClearColor(1.0, 0.0, 1.0, 1.0)
    g.glClear(E.GL_COLOR_BUFFER_BIT)  # writes nothing
    g.glDrawBuffer(E.GL_BACK)
    g.glClearColor(0.0, 0.0, 0.0, 0.0)
    g.glClear(E.GL_COLOR_BUFFER_BIT)
    g.glBindFramebuffer(E.GL_READ_FRAMEBUFFER, fbo)
    g.glBlendFunc(E.GL_ONE, E.GL_ONE)
    # what the object's attachment 3 holds, copied into the window through a texture
    _show(g, b, SIZE, filt=E.GL_NEAREST)
    g.glBindFramebuffer(E.GL_READ_FRAMEBUFFER, fbo)
    g.glReadPixels(0, 0, SIZE, SIZE, E.GL_RGBA, E.GL_UNSIGNED_BYTE)
    g.glBindFramebuffer(E.GL_READ_FRAMEBUFFER, 0)


def _incomplete(g):
    """Every way to an incomplete framebuffer, the status of each, and what draws then do."""
    fbo = g.glGenFramebuffers(1)
    g.glIsFramebuffer(fbo)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    g.glIsFramebuffer(fbo)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)  # no attachments
    g.glClear(E.GL_COLOR_BUFFER_BIT)
    g.glGetError()
    g.glBegin(E.GL_TRIANGLES)
    g.glGetError()
    g.glVertex2f(0.0, 0.0)
    g.glEnd()
    g.glGetError()
    g.glDrawArrays(E.GL_TRIANGLES, 0, 0)
    g.glGetError()
    g.glDrawArrays(E.GL_TRIANGLES, 0, -1)
    g.glGetError()
    g.glReadPixels(0, 0, 1, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE)
    g.glGetError()
    t = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, t)
    g.glCopyTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 0, 0, 4, 4, 0)
    g.glGetError()
    g.glCopyTexImage2D(E.GL_TEXTURE_2D, -1, E.GL_RGBA8, 0, 0, 4, 4, 0)
    g.glGetError()
    g.glCopyTexSubImage2D(E.GL_TEXTURE_2D, 0, 0, 0, 0, 0, 4, 4)
    g.glGetError()
    # a texture with no image at level 0 / a level past the chain
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, t, 0)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    g.glGetFramebufferAttachmentParameteriv(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0,
                                            E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE)
    g.glGetFramebufferAttachmentParameteriv(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0,
                                            E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME)
    g.glGetFramebufferAttachmentParameteriv(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0,
                                            E.GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE)
    g.glGetError()
    g.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 8, 8, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, None)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, t, 1)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)  # level 1 without a chain: not mipmap complete
    g.glTexImage2D(E.GL_TEXTURE_2D, 1, E.GL_RGBA8, 4, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, None)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, t, 0)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    # a depth format at a colour point, a colour format at the depth point
    rd = _renderbuffer(g, E.GL_DEPTH_COMPONENT16, 8, 8)
    g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT1, E.GL_RENDERBUFFER, rd)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT1, E.GL_RENDERBUFFER, 0)
    rc = _renderbuffer(g, E.GL_RGBA8, 8, 8)
    g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_DEPTH_ATTACHMENT, E.GL_RENDERBUFFER, rc)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    # a zero-size renderbuffer
    rz = _renderbuffer(g, E.GL_DEPTH_COMPONENT24, 0, 0)
    g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_DEPTH_ATTACHMENT, E.GL_RENDERBUFFER, rz)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    # separate depth and stencil renderbuffers: unsupported by the state tracker
    g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_DEPTH_ATTACHMENT, E.GL_RENDERBUFFER, rd)
    rs = _renderbuffer(g, E.GL_STENCIL_INDEX8, 8, 8)
    g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_STENCIL_ATTACHMENT, E.GL_RENDERBUFFER, rs)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    g.glClear(E.GL_COLOR_BUFFER_BIT)
    g.glGetError()
    # a depth texture with a stencil renderbuffer
    dt = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, dt)
    g.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_DEPTH_COMPONENT24, 8, 8, 0, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT,
                   None)
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_DEPTH_ATTACHMENT, E.GL_TEXTURE_2D, dt, 0)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_STENCIL_ATTACHMENT, E.GL_RENDERBUFFER, 0)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    # RGB9_E5 cannot be rendered to
    r9 = _renderbuffer(g, E.GL_RGB9_E5, 8, 8)
    g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT2, E.GL_RENDERBUFFER, r9)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT2, E.GL_RENDERBUFFER, 0)
    # different sizes are complete (the framebuffer is the intersection)
    g.glCheckFramebufferStatus(E.GL_DRAW_FRAMEBUFFER)
    g.glCheckFramebufferStatus(E.GL_READ_FRAMEBUFFER)
    g.glCheckFramebufferStatus(E.GL_TEXTURE_2D)
    g.glGetError()
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, 0)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    g.glClearColor(0.3, 0.6, 0.9, 1.0)
    g.glClear(E.GL_COLOR_BUFFER_BIT)
    g.glGetError()


def _bad_attachments(g):
    """The errors of glFramebufferTexture2D / glFramebufferRenderbuffer / the queries, call by call."""
    t2 = _color_texture(g, 8, 8)
    cube = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_CUBE_MAP, cube)
    rect = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_RECTANGLE, rect)
    g.glTexImage2D(E.GL_TEXTURE_RECTANGLE, 0, E.GL_RGBA8, 8, 8, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, None)
    unbound = g.glGenTextures(1)
    rb = _renderbuffer(g, E.GL_RGBA8, 8, 8)
    gen_only = g.glGenRenderbuffers(1)
    # the window is bound: attaching is an error after the other checks
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, t2, 0)
    g.glGetError()
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, t2, 99)
    g.glGetError()
    g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_RENDERBUFFER, rb)
    g.glGetError()
    fbo = g.glGenFramebuffers(1)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    calls = [
        (E.GL_TEXTURE_2D, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, t2, 0),
        (0x1234, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, t2, 0),
        (E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT8, E.GL_TEXTURE_2D, t2, 0),
        (E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0 + 16, E.GL_TEXTURE_2D, t2, 0),
        (E.GL_FRAMEBUFFER, E.GL_DEPTH, E.GL_TEXTURE_2D, t2, 0),
        (E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_3D, t2, 0),
        (E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_CUBE_MAP, cube, 0),
        (E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_CUBE_MAP_POSITIVE_X, t2, 0),
        (E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, cube, 0),
        (E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, 0x1234, t2, 0),
        (E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, unbound, 0),
        (E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, 777, 0),
        (E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, t2, -1),
        (E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, t2, 15),
        (E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, t2, 14),
        (E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_RECTANGLE, rect, 1),
        (E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_RECTANGLE, rect, 0),
        (E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, cube, 3),
        (E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, 0x1234, 0, 0),
        (E.GL_FRAMEBUFFER, 0x1234, E.GL_TEXTURE_2D, 0, 0),
    ]
    for args in calls:
        g.glFramebufferTexture2D(*args)
        g.glGetError()
        g.glGetFramebufferAttachmentParameteriv(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0,
                                                E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME)
        g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    for args in [(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT1, E.GL_RENDERBUFFER, rb),
                 (E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT1, E.GL_TEXTURE_2D, rb),
                 (E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT1, E.GL_RENDERBUFFER, gen_only),
                 (E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT1, E.GL_RENDERBUFFER, 999),
                 (E.GL_FRAMEBUFFER, E.GL_DEPTH_STENCIL_ATTACHMENT, E.GL_RENDERBUFFER, rb),
                 (E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT9, E.GL_RENDERBUFFER, rb),
                 (E.GL_FRAMEBUFFER, E.GL_BACK, E.GL_RENDERBUFFER, rb),
                 (0, E.GL_COLOR_ATTACHMENT1, E.GL_RENDERBUFFER, rb)]:
        g.glFramebufferRenderbuffer(*args)
        g.glGetError()
    # the queries
    for att, pname in [(E.GL_COLOR_ATTACHMENT0, E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE),
                       (E.GL_COLOR_ATTACHMENT0, E.GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL),
                       (E.GL_COLOR_ATTACHMENT0, E.GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE),
                       (E.GL_COLOR_ATTACHMENT0, E.GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER),
                       (E.GL_COLOR_ATTACHMENT0, E.GL_FRAMEBUFFER_ATTACHMENT_LAYERED),
                       (E.GL_COLOR_ATTACHMENT0, E.GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING),
                       (E.GL_COLOR_ATTACHMENT0, E.GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE),
                       (E.GL_COLOR_ATTACHMENT0, E.GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE),
                       (E.GL_COLOR_ATTACHMENT0, E.GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE),
                       (E.GL_COLOR_ATTACHMENT0, 0x1234),
                       (E.GL_COLOR_ATTACHMENT1, E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE),
                       (E.GL_COLOR_ATTACHMENT1, E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME),
                       (E.GL_COLOR_ATTACHMENT1, E.GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL),
                       (E.GL_COLOR_ATTACHMENT1, E.GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE),
                       (E.GL_COLOR_ATTACHMENT5, E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE),
                       (E.GL_COLOR_ATTACHMENT5, E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME),
                       (E.GL_COLOR_ATTACHMENT5, E.GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE),
                       (E.GL_COLOR_ATTACHMENT5, E.GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL),
                       (E.GL_DEPTH_STENCIL_ATTACHMENT, E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE),
                       (E.GL_COLOR_ATTACHMENT8, E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE),
                       (E.GL_BACK, E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE)]:
        g.glGetFramebufferAttachmentParameteriv(E.GL_FRAMEBUFFER, att, pname)
        g.glGetError()
    g.glBindRenderbuffer(E.GL_RENDERBUFFER, rb)
    for pname in (E.GL_RENDERBUFFER_WIDTH, E.GL_RENDERBUFFER_HEIGHT, E.GL_RENDERBUFFER_INTERNAL_FORMAT,
                  E.GL_RENDERBUFFER_RED_SIZE, E.GL_RENDERBUFFER_ALPHA_SIZE, E.GL_RENDERBUFFER_DEPTH_SIZE,
                  E.GL_RENDERBUFFER_SAMPLES, 0x1234):
        g.glGetRenderbufferParameteriv(E.GL_RENDERBUFFER, pname)
        g.glGetError()
    for args in [(E.GL_RENDERBUFFER, 0x1234, 4, 4), (E.GL_RENDERBUFFER, E.GL_RGBA8, -1, 4),
                 (E.GL_RENDERBUFFER, E.GL_RGBA8, 4, 16385), (E.GL_TEXTURE_2D, E.GL_RGBA8, 4, 4),
                 (E.GL_RENDERBUFFER, 4, 4, 4), (E.GL_RENDERBUFFER, E.GL_SRGB, 4, 4),
                 (E.GL_RENDERBUFFER, E.GL_DEPTH_COMPONENT32, 4, 4)]:
        g.glRenderbufferStorage(*args)
        g.glGetError()
    g.glGetRenderbufferParameteriv(E.GL_RENDERBUFFER, E.GL_RENDERBUFFER_INTERNAL_FORMAT)
    g.glGetRenderbufferParameteriv(E.GL_RENDERBUFFER, E.GL_RENDERBUFFER_DEPTH_SIZE)
    g.glBindRenderbuffer(E.GL_RENDERBUFFER, 0)
    g.glRenderbufferStorage(E.GL_RENDERBUFFER, E.GL_RGBA8, 4, 4)
    g.glGetError()
    g.glGetRenderbufferParameteriv(E.GL_RENDERBUFFER, E.GL_RENDERBUFFER_WIDTH)
    g.glGetError()
    g.glBindRenderbuffer(E.GL_FRAMEBUFFER, rb)
    g.glGetError()
    g.glBindFramebuffer(E.GL_RENDERBUFFER, fbo)
    g.glGetError()
    g.glIsRenderbuffer(gen_only)
    g.glIsRenderbuffer(rb)
    g.glGetIntegerv(E.GL_RENDERBUFFER_BINDING)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, 0)
    g.glClearColor(0.2, 0.4, 0.6, 0.8)
    g.glClear(E.GL_COLOR_BUFFER_BIT)


def _deletes(g):
    """Deleting a bound texture, renderbuffer and framebuffer detaches and unbinds as GL says."""
    tex = _color_texture(g, SIZE, SIZE)
    tex2 = _color_texture(g, SIZE, SIZE)
    rb = _renderbuffer(g, E.GL_DEPTH_COMPONENT24, SIZE, SIZE)
    a, b = g.glGenFramebuffers(2)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, b)
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, tex2, 0)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, a)
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, tex, 0)
    g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_DEPTH_ATTACHMENT, E.GL_RENDERBUFFER, rb)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    g.glDeleteRenderbuffers(1, [rb])
    g.glGetIntegerv(E.GL_RENDERBUFFER_BINDING)
    g.glGetFramebufferAttachmentParameteriv(E.GL_FRAMEBUFFER, E.GL_DEPTH_ATTACHMENT,
                                            E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE)
    g.glIsRenderbuffer(rb)
    g.glDeleteTextures([tex])
    g.glGetFramebufferAttachmentParameteriv(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0,
                                            E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    # tex2 is deleted while b is not bound: b keeps it and still draws into it
    g.glDeleteTextures([tex2])
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, b)
    g.glGetFramebufferAttachmentParameteriv(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0,
                                            E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE)
    g.glGetFramebufferAttachmentParameteriv(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0,
                                            E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    g.glClearColor(0.9, 0.5, 0.1, 1.0)
    g.glClear(E.GL_COLOR_BUFFER_BIT)
    g.glReadPixels(0, 0, 4, 4, E.GL_RGBA, E.GL_UNSIGNED_BYTE)
    g.glDeleteFramebuffers(1, [b])
    g.glGetIntegerv(E.GL_FRAMEBUFFER_BINDING)
    g.glGetIntegerv(E.GL_READ_FRAMEBUFFER_BINDING)
    g.glIsFramebuffer(b)
    g.glDeleteFramebuffers(1, [a, 0, 12345])
    g.glDeleteFramebuffers(-1, [a])
    g.glGetError()
    g.glIsFramebuffer(a)
    g.glClearColor(0.1, 0.7, 0.3, 1.0)
    g.glClear(E.GL_COLOR_BUFFER_BIT)  # the window again


def _targets(g):
    """glFramebufferTexture1D / 3D / Layer and a rectangle texture: render into each, compare the texels."""
    src = None
    t1 = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_1D, t1)
    g.glTexImage1D(E.GL_TEXTURE_1D, 0, E.GL_RGBA8, 32, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, None)
    t3 = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_3D, t3)
    g.glTexImage3D(E.GL_TEXTURE_3D, 0, E.GL_RGBA8, 16, 12, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE,
                   np.full((4, 12, 16, 4), 77, np.uint8))
    ta = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D_ARRAY, ta)
    g.glTexImage3D(E.GL_TEXTURE_2D_ARRAY, 0, E.GL_RGBA8, 16, 16, 3, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE,
                   np.full((3, 16, 16, 4), 150, np.uint8))
    tr = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_RECTANGLE, tr)
    g.glTexImage2D(E.GL_TEXTURE_RECTANGLE, 0, E.GL_RGBA8, 20, 10, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, None)
    fbo = g.glGenFramebuffers(1)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    attach = [lambda: g.glFramebufferTexture1D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_1D, t1, 0),
              lambda: g.glFramebufferTexture3D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_3D, t3, 0, 2),
              lambda: g.glFramebufferTextureLayer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, ta, 0, 1),
              lambda: g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_RECTANGLE, tr,
                                               0)]
    for k, fn in enumerate(attach):
        fn()
        g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
        g.glGetFramebufferAttachmentParameteriv(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0,
                                                E.GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER)
        g.glGetError()
        g.glViewport(0, 0, 32, 32)
        if src is None:
            src = _source_texture(g)
        g.glEnable(E.GL_TEXTURE_2D)
        g.glBindTexture(E.GL_TEXTURE_2D, src)
        _perspective(g, rotate=15.0 * k)
        _quad(g, ((-1.2, -1.0, -2.5), (1.0, -1.3, -2.0), (1.3, 1.0, -3.0), (-1.0, 1.2, -2.8)),
              color=(1.0, 0.5 + 0.1 * k, 0.3, 1.0))
        g.glDisable(E.GL_TEXTURE_2D)
    # errors: a layer past the texture's (incomplete), bad layers, a 2-D texture given to the layer call
    g.glFramebufferTextureLayer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, ta, 0, 3)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    g.glFramebufferTextureLayer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, ta, 0, -1)
    g.glGetError()
    g.glFramebufferTextureLayer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, ta, 0, 2048)
    g.glGetError()
    g.glFramebufferTexture3D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_3D, t3, 0, 4)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    g.glFramebufferTexture3D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_3D, t3, 0, 2048)
    g.glGetError()
    g.glFramebufferTexture3D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, src, 0, 0)
    g.glGetError()
    g.glFramebufferTexture1D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, src, 0)
    g.glGetError()
    g.glFramebufferTextureLayer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, src, 0, 0)
    g.glGetError()
    g.glFramebufferTextureLayer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT9, src, 0, 0)  # the point first
    g.glGetError()
    g.glFramebufferTextureLayer(E.GL_FRAMEBUFFER, 0x1234, ta, 0, -1)
    g.glGetError()
    g.glFramebufferTextureLayer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, ta, 99, 1)
    g.glGetError()
    g.glFramebufferTextureLayer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, 4321, 0, 0)
    g.glGetError()
    cube = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_CUBE_MAP, cube)
    for face in range(6):
        g.glTexImage2D(E.GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, E.GL_RGBA8, 8, 8, 0, E.GL_RGBA,
                       E.GL_UNSIGNED_BYTE, None)
    g.glFramebufferTextureLayer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, cube, 0, 6)
    g.glGetError()
    g.glFramebufferTextureLayer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, cube, 0, 4)
    g.glGetError()
    g.glGetFramebufferAttachmentParameteriv(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0,
                                            E.GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    g.glClearColor(0.25, 0.5, 1.0, 1.0)
    g.glClear(E.GL_COLOR_BUFFER_BIT)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, 0)


def _mip_levels(g):
    """Render into levels 1 and 2 of a texture with a full chain, then sample it trilinearly."""
    tex = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, tex)
    w = 64
    for level in range(7):
        g.glTexImage2D(E.GL_TEXTURE_2D, level, E.GL_RGBA8, w, w, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE,
                       np.full((w, w, 4), (30 * level, 200 - 25 * level, 90, 255), np.uint8))
        w //= 2
    fbo = g.glGenFramebuffers(1)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    for level in (1, 2):
        g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, tex, level)
        g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
        _scene_into_fbo(g, 64 >> level, depth=False)
    g.glBindTexture(E.GL_TEXTURE_2D, tex)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_BASE_LEVEL, 1)
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, tex, 0)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_BASE_LEVEL, 0)
    _show(g, tex, SIZE)


def _sizes(g):
    """Attachments of different sizes: the framebuffer is their intersection (draws, clears, reads)."""
    tex = _color_texture(g, 40, 24)
    depth = _renderbuffer(g, E.GL_DEPTH24_STENCIL8, 28, 36)
    fbo = g.glGenFramebuffers(1)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, tex, 0)
    g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_DEPTH_STENCIL_ATTACHMENT, E.GL_RENDERBUFFER, depth)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    g.glClearColor(0.9, 0.9, 0.2, 1.0)
    g.glClear(E.GL_COLOR_BUFFER_BIT)
    g.glEnable(E.GL_SCISSOR_TEST)
    g.glScissor(4, 2, 100, 100)
    _scene_into_fbo(g, 40)
    g.glDisable(E.GL_SCISSOR_TEST)
    g.glReadPixels(20, 10, 16, 16, E.GL_RGBA, E.GL_UNSIGNED_BYTE)
    # inside the 28x24 intersection: a depth read that runs past it comes back with rows shifted on
    # Mesa 22.3 when the attachments differ in size (measured: rows 1.. of a 40x24 read; not modelled)
    g.glReadPixels(0, 0, 28, 24, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT)
    g.glReadPixels(0, 0, 28, 24, E.GL_STENCIL_INDEX, E.GL_UNSIGNED_BYTE)
    g.glGetError()
    _show(g, tex, SIZE, filt=E.GL_NEAREST)


def _lists(g):
    """Display lists: glDrawBuffer compiled, draws executed into an object, and into an incomplete one."""
    tex = _color_texture(g, SIZE, SIZE)
    fbo, empty = g.glGenFramebuffers(2)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, tex, 0)
    g.glClear(E.GL_COLOR_BUFFER_BIT)
    lst = g.glGenLists(2)
    g.glNewList(lst, E.GL_COMPILE)
    g.glDrawBuffer(E.GL_NONE)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)  # not compiled: executed now
    g.glEndList()
    g.glGetIntegerv(E.GL_DRAW_BUFFER)
    g.glNewList(lst + 1, E.GL_COMPILE)
    g.glDrawBuffer(E.GL_COLOR_ATTACHMENT0)
    g.glColor4f(0.8, 0.3, 0.1, 1.0)
    g.glBegin(E.GL_TRIANGLES)
    g.glVertex2f(-0.9, -0.9)
    g.glVertex2f(0.9, -0.5)
    g.glVertex2f(0.1, 0.9)
    g.glEnd()
    g.glEndList()
    g.glCallList(lst)
    g.glGetIntegerv(E.GL_DRAW_BUFFER)
    g.glCallList(lst + 1)
    g.glGetIntegerv(E.GL_DRAW_BUFFER)
    g.glGetError()
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, empty)
    g.glCallList(lst + 1)
    g.glGetError()
    g.glNewList(lst, E.GL_COMPILE_AND_EXECUTE)
    g.glBegin(E.GL_TRIANGLES)
    g.glVertex2f(0.0, 0.0)
    g.glVertex2f(1.0, 0.0)
    g.glVertex2f(0.0, 1.0)
    g.glEnd()
    g.glEndList()
    g.glGetError()
    _show(g, tex, SIZE, filt=E.GL_NEAREST)


def _lines_points(g):
    """Lines and wide points with the depth test into a texture + D24S8 framebuffer."""
    tex = _color_texture(g, 32, 32)
    rb = _renderbuffer(g, E.GL_DEPTH24_STENCIL8, 32, 32)
    fbo = g.glGenFramebuffers(1)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, tex, 0)
    g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_DEPTH_STENCIL_ATTACHMENT, E.GL_RENDERBUFFER, rb)
    g.glViewport(0, 0, 32, 32)
    g.glClearColor(0.1, 0.1, 0.1, 1.0)
    g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)
    g.glEnable(E.GL_DEPTH_TEST)
    _ortho(g)
    g.glBegin(E.GL_LINES)
    for x0, y0, x1, y1, z in ((-0.9, -0.8, 0.7, 0.9, 0.2), (-0.5, 0.9, 0.9, -0.7, -0.3), (-1, 0.1, 1, 0.13, 0.0)):
        g.glColor3f(1.0, 0.5 + z, 0.2)
        g.glVertex3f(x0, y0, z)
        g.glVertex3f(x1, y1, z)
    g.glEnd()
    g.glPointSize(3.0)
    g.glBegin(E.GL_POINTS)
    for i in range(10):
        g.glColor3f(0.1 * i, 1.0, 0.5)
        g.glVertex3f(-0.9 + 0.19 * i, 0.5 - 0.1 * i, 0.5 - 0.1 * i)
    g.glEnd()
    g.glPointSize(1.0)
    g.glDisable(E.GL_DEPTH_TEST)
    _show(g, tex, SIZE, filt=E.GL_NEAREST)


def cases() -> list:
    """Every case, in a fixed order."""
    out = [Case("rtt-mipmap-64", _rtt_mipmap), Case("rtt-texsubimage-blend", _rtt_twice),
           Case("cube-faces", _cube_faces), Case("depth-stencil-renderbuffer", _depth_stencil_fbo),
           Case("depth-texture", _depth_texture), Case("no-depth-no-stencil", _no_depth),
           Case("copy-from-fbo", _copy_from_fbo), Case("readpixels-from-fbo", _read_from_fbo),
           Case("draw-read-buffers", _draw_read_buffers), Case("incomplete", _incomplete),
           Case("bad-attachments", _bad_attachments), Case("deletes", _deletes),
           Case("texture-targets", _targets, textures=((E.GL_TEXTURE_1D, 1, 0), (E.GL_TEXTURE_3D, 2, 0),
                                                       (E.GL_TEXTURE_2D_ARRAY, 3, 0),
                                                       (E.GL_TEXTURE_RECTANGLE, 4, 0),
                                                       (E.GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 6, 0))),
           Case("mip-levels", _mip_levels, textures=((E.GL_TEXTURE_2D, 1, 1), (E.GL_TEXTURE_2D, 1, 2))),
           Case("sizes-intersection", _sizes), Case("display-lists", _lists),
           Case("lines-points", _lines_points),
           Case("depth-copies", _depth_copies,
                textures=tuple((E.GL_TEXTURE_2D, n, 0, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT)
                               for n in (1, 2, 3, 4, 5, 6, 7, 9)))]
    for internal, name in ((E.GL_RGB8, "rgb8"), (E.GL_R8, "r8"), (E.GL_RG8, "rg8"), (E.GL_RGBA, "rgba"),
                           (E.GL_ALPHA8, "alpha8"), (E.GL_LUMINANCE8, "luminance8"),
                           (E.GL_LUMINANCE8_ALPHA8, "luminance8-alpha8"), (E.GL_INTENSITY8, "intensity8"),
                           (E.GL_SRGB8_ALPHA8, "srgb8-alpha8"), (E.GL_SRGB8, "srgb8")):
        out.append(Case(f"format-{name}", _format_case(internal), textures=((E.GL_TEXTURE_2D, 2, 0),)))
    return out


def main() -> int:
    """Print one line per case and the totals."""
    _, _, bad = run_table(cases(), run_case, lambda fig: fig.exact != fig.pixels or fig.errors[0] != fig.errors[1],
                          EXPECTED_FAILURES, show_errors=True)
    print(f"{len(bad)} unexpected inexact cases: {bad}")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
