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
framebuffers, bad attachments, every status). Attachment formats: every
depth format, texture and renderbuffer (``depth-*``: a clear, a depth-tested
scene and a polygon-offset ladder, depth read back in four types, copied
into Z24 and Z32F textures), shadow maps rendered into each depth texture
format and compared through the texture matrix (``shadow-*``, with and
without polygon offset: ``shadow-acne-*``), float colour formats
(``format-rgba32f`` ... : the fragment colour read back unquantised, clears
out of range, scissored and channel-masked), the other unorm widths
(``format-scene-*``, and blending into RGB565 / RGBA4 / RGB5_A1) and several
draw buffers of mixed formats (``draw-buffers-*``, with glDrawBuffers'
errors).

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


def _format_case(internal, copy=True):
    """Blend into a texture of ``internal`` (dst colour and alpha read back), then show it
    (``copy``: glCopyTexImage2D from it too)."""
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
        if copy:
            copied = g.glGenTextures(1)  # name 2
            g.glBindTexture(E.GL_TEXTURE_2D, copied)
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


# ----------------------------------------------------------------------------------------------
# depth formats (FBO-format helper): every depth format a program can ask for, texture and renderbuffer

#: (id, internal format, texture upload (format, type) or None for a renderbuffer, attachment point)
DEPTH_FORMATS = (
    ("z16-tex", E.GL_DEPTH_COMPONENT16, (E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_SHORT), E.GL_DEPTH_ATTACHMENT),
    ("z16-rb", E.GL_DEPTH_COMPONENT16, None, E.GL_DEPTH_ATTACHMENT),
    ("z24-tex", E.GL_DEPTH_COMPONENT24, (E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT), E.GL_DEPTH_ATTACHMENT),
    ("z24-rb", E.GL_DEPTH_COMPONENT24, None, E.GL_DEPTH_ATTACHMENT),
    ("z32-tex", E.GL_DEPTH_COMPONENT32, (E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT), E.GL_DEPTH_ATTACHMENT),
    ("z32-rb", E.GL_DEPTH_COMPONENT32, None, E.GL_DEPTH_ATTACHMENT),
    ("z32f-tex", E.GL_DEPTH_COMPONENT32F, (E.GL_DEPTH_COMPONENT, E.GL_FLOAT), E.GL_DEPTH_ATTACHMENT),
    ("z32f-rb", E.GL_DEPTH_COMPONENT32F, None, E.GL_DEPTH_ATTACHMENT),
    ("depth-uint-tex", E.GL_DEPTH_COMPONENT, (E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT), E.GL_DEPTH_ATTACHMENT),
    ("depth-float-tex", E.GL_DEPTH_COMPONENT, (E.GL_DEPTH_COMPONENT, E.GL_FLOAT), E.GL_DEPTH_ATTACHMENT),
    ("depth-rb", E.GL_DEPTH_COMPONENT, None, E.GL_DEPTH_ATTACHMENT),
    ("d24s8-tex", E.GL_DEPTH24_STENCIL8, (E.GL_DEPTH_STENCIL, E.GL_UNSIGNED_INT_24_8), E.GL_DEPTH_STENCIL_ATTACHMENT),
    ("d24s8-rb", E.GL_DEPTH24_STENCIL8, None, E.GL_DEPTH_STENCIL_ATTACHMENT),
    ("d32fs8-tex", E.GL_DEPTH32F_STENCIL8, (E.GL_DEPTH_STENCIL, E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV),
     E.GL_DEPTH_STENCIL_ATTACHMENT),
    ("d32fs8-rb", E.GL_DEPTH32F_STENCIL8, None, E.GL_DEPTH_STENCIL_ATTACHMENT),
)
#: the read-backs each depth case records: (format, type)
DEPTH_READS = ((E.GL_DEPTH_COMPONENT, E.GL_FLOAT), (E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT),
               (E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_SHORT), (E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_BYTE))


def _depth_fbo(g, internal, upload, point, size, color=True):
    """A framebuffer with an RGBA8 colour texture (name returned) and a depth attachment of ``internal``.

    Returns (fbo, colour texture or 0, depth texture or renderbuffer name).
    """
    tex = _color_texture(g, size, size) if color else 0
    if upload is None:
        depth = _renderbuffer(g, internal, size, size)
        g.glGetRenderbufferParameteriv(E.GL_RENDERBUFFER, E.GL_RENDERBUFFER_DEPTH_SIZE)
        g.glGetRenderbufferParameteriv(E.GL_RENDERBUFFER, E.GL_RENDERBUFFER_STENCIL_SIZE)
    else:
        depth = g.glGenTextures(1)
        g.glBindTexture(E.GL_TEXTURE_2D, depth)
        g.glTexImage2D(E.GL_TEXTURE_2D, 0, internal, size, size, 0, upload[0], upload[1], None)
        g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST)
        g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, E.GL_NEAREST)
    fbo = g.glGenFramebuffers(1)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    if color:
        g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, tex, 0)
    else:
        g.glDrawBuffer(E.GL_NONE)
        g.glReadBuffer(E.GL_NONE)
    if upload is None:
        g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, point, E.GL_RENDERBUFFER, depth)
    else:
        g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, point, E.GL_TEXTURE_2D, depth, 0)
    g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
    for pname in (E.GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, E.GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE,
                  E.GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE):
        g.glGetFramebufferAttachmentParameteriv(E.GL_FRAMEBUFFER, E.GL_DEPTH_ATTACHMENT, pname)
    return fbo, tex, depth


def _offset_ladder(g, func=E.GL_LESS):
    """Coplanar sloped quads redrawn with growing polygon offsets (units and factor): what passes shows the mrd."""
    g.glEnable(E.GL_DEPTH_TEST)
    g.glDepthFunc(func)
    _perspective(g, rotate=25.0)
    base = ((-1.4, -1.1, -2.5), (1.3, -1.2, -3.5), (1.2, 1.1, -6.0), (-1.1, 1.3, -4.0))
    _quad(g, base, color=(0.2, 0.2, 0.9, 1.0))
    g.glEnable(E.GL_POLYGON_OFFSET_FILL)
    for k, (factor, units) in enumerate(((0.0, -0.5), (0.0, -1.0), (0.0, -2.0), (-0.25, -1.0), (-1.0, 0.0))):
        g.glPolygonOffset(factor, units)
        x0 = -1.0 + 0.4 * k
        part = ((x0, -1.0, -3.0), (x0 + 0.35, -1.0, -3.2), (x0 + 0.35, 1.0, -4.8), (x0, 1.0, -4.6))
        g.glDepthFunc(func)
        # the same plane as ``base``: drawn on the base quad's plane by interpolating its corners
        g.glColor4f(0.9, 0.3 + 0.15 * k, 0.1, 1.0)
        g.glBegin(E.GL_QUADS)
        for (x, y, _z) in part:
            u, v = (x + 1.4) / 2.7, (y + 1.2) / 2.5
            p = [(1 - u) * (1 - v) * a + u * (1 - v) * b + u * v * c + (1 - u) * v * d
                 for a, b, c, d in zip(base[0], base[1], base[2], base[3])]
            g.glVertex3f(x, y, p[2])
        g.glEnd()
    g.glDisable(E.GL_POLYGON_OFFSET_FILL)
    g.glPolygonOffset(0.0, 0.0)
    g.glDepthFunc(E.GL_LESS)


def _depth_format_case(internal, upload, point, clear=0.6180339887):
    """Clear, a depth-tested scene and a polygon-offset ladder into a depth attachment of ``internal``;
    depth read back in four types, copied into a Z24 and a Z32F texture, then the colour shown."""
    def body(g):
        copies = g.glGenTextures(2)  # names 1, 2
        fbo, tex, depth = _depth_fbo(g, internal, upload, point, 32)
        g.glClearDepth(clear)
        g.glViewport(0, 0, 32, 32)
        g.glClearColor(0.1, 0.2, 0.3, 0.4)
        g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)
        for fmt, typ in DEPTH_READS:
            g.glReadPixels(0, 0, 4, 4, fmt, typ)
        g.glEnable(E.GL_DEPTH_TEST)
        _perspective(g, rotate=20.0)
        _quad(g, ((-1.5, -1.2, -3.0), (1.2, -1.0, -2.0), (1.0, 1.3, -4.5), (-1.3, 1.0, -5.0)),
              color=(1.0, 0.8, 0.6, 0.9))
        _quad(g, ((-1.4, 0.9, -2.2), (1.3, 1.2, -4.8), (1.1, -1.3, -4.0), (-1.2, -1.1, -2.1)),
              color=(0.5, 1.0, 0.7, 1.0))
        g.glDepthFunc(E.GL_GREATER)
        _quad(g, ((-0.4, -0.4, -2.6), (0.5, -0.4, -2.6), (0.5, 0.5, -9.0), (-0.4, 0.5, -9.0)),
              color=(0.0, 0.0, 1.0, 1.0))
        g.glDepthFunc(E.GL_LESS)
        g.glClearDepth(1.0)
        g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)
        _offset_ladder(g)
        g.glDisable(E.GL_DEPTH_TEST)
        for fmt, typ in DEPTH_READS:
            g.glReadPixels(0, 0, 32, 32, fmt, typ)
        g.glGetError()
        for name, dst in zip(copies, (E.GL_DEPTH_COMPONENT24, E.GL_DEPTH_COMPONENT32F)):
            g.glBindTexture(E.GL_TEXTURE_2D, name)
            g.glCopyTexImage2D(E.GL_TEXTURE_2D, 0, dst, 1, 2, 28, 27, 0)
        g.glGetError()
        _show(g, tex, SIZE, filt=E.GL_NEAREST)
    return body


def _depth_format_cases() -> list:
    out = []
    for cid, internal, upload, point in DEPTH_FORMATS:
        textures = [(E.GL_TEXTURE_2D, 1, 0, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT),
                    (E.GL_TEXTURE_2D, 2, 0, E.GL_DEPTH_COMPONENT, E.GL_FLOAT)]
        if upload is not None:  # the attached depth texture itself: 4 (after the colour texture 3)
            textures.append((E.GL_TEXTURE_2D, 4, 0, E.GL_DEPTH_COMPONENT, E.GL_FLOAT))
        out.append(Case(f"depth-{cid}", _depth_format_case(internal, upload, point), textures=tuple(textures)))
    return out


def _shadow_case(internal, upload, point, filt=E.GL_NEAREST, func=E.GL_LEQUAL, offset=(1.1, 2.0)):
    """Shadow mapping: depth rendered from the light into a depth texture of ``internal``, then the scene
    drawn in the window with the texture compared (COMPARE_REF_TO_TEXTURE) through the texture matrix."""
    def body(g):
        fbo, _, depth = _depth_fbo(g, internal, upload, point, 32, color=False)
        g.glViewport(0, 0, 32, 32)
        g.glClearDepth(1.0)
        g.glClear(E.GL_DEPTH_BUFFER_BIT)
        g.glEnable(E.GL_DEPTH_TEST)
        g.glEnable(E.GL_POLYGON_OFFSET_FILL)
        g.glPolygonOffset(*offset)  # (0, 0): self-shadowing acne, the most precision-sensitive image
        _perspective(g, rotate=15.0)  # the light's view
        _quad(g, ((-0.6, -0.5, -2.8), (0.5, -0.6, -3.0), (0.6, 0.5, -3.4), (-0.5, 0.6, -3.2)))
        _floor(g, y=-1.0, z0=-1.5, z1=-9.0)
        g.glDisable(E.GL_POLYGON_OFFSET_FILL)
        g.glPolygonOffset(0.0, 0.0)
        g.glBindFramebuffer(E.GL_FRAMEBUFFER, 0)
        g.glViewport(0, 0, SIZE, SIZE)
        g.glClearColor(0.0, 0.0, 0.0, 0.0)
        g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)
        g.glBindTexture(E.GL_TEXTURE_2D, depth)
        g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, filt)
        g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, filt)
        g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_WRAP_S, E.GL_CLAMP_TO_EDGE)
        g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_WRAP_T, E.GL_CLAMP_TO_EDGE)
        g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_COMPARE_MODE, E.GL_COMPARE_REF_TO_TEXTURE)
        g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_COMPARE_FUNC, func)
        g.glEnable(E.GL_TEXTURE_2D)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE)
        # texture matrix: bias * the light's projection * the light's view (the object coordinates are
        # passed as texture coordinates, so the texture matrix maps them into the light's clip space)
        g.glMatrixMode(E.GL_TEXTURE)
        g.glLoadIdentity()
        g.glTranslatef(0.5, 0.5, 0.5)
        g.glScalef(0.5, 0.5, 0.5)
        g.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 20.0)
        g.glRotatef(15.0, 0.3, 1.0, 0.1)
        _perspective(g, rotate=0.0)  # the eye's view: above and beside the light
        g.glTranslatef(0.0, -0.4, -0.6)
        g.glRotatef(22.0, 1.0, 0.0, 0.0)
        g.glRotatef(-18.0, 0.0, 1.0, 0.0)
        g.glTranslatef(0.3, 0.0, 0.6)
        g.glColor4f(1.0, 0.9, 0.7, 1.0)
        for quad in (((-0.6, -0.5, -2.8), (0.5, -0.6, -3.0), (0.6, 0.5, -3.4), (-0.5, 0.6, -3.2)),
                     ((-2.5, -1.0, -1.5), (2.5, -1.0, -1.5), (2.5, -1.0, -9.0), (-2.5, -1.0, -9.0))):
            g.glBegin(E.GL_QUADS)
            for v in quad:
                g.glTexCoord4f(v[0], v[1], v[2], 1.0)
                g.glVertex3f(*v)
            g.glEnd()
        g.glMatrixMode(E.GL_TEXTURE)
        g.glLoadIdentity()
        g.glMatrixMode(E.GL_MODELVIEW)
        g.glDisable(E.GL_TEXTURE_2D)
        g.glDisable(E.GL_DEPTH_TEST)
    return body


def _shadow_cases() -> list:
    out = []
    for cid, internal, upload, point in DEPTH_FORMATS:
        if upload is None or cid in ("z24-tex",):
            continue
        out.append(Case(f"shadow-{cid}", _shadow_case(internal, upload, point)))
        out.append(Case(f"shadow-acne-{cid}", _shadow_case(internal, upload, point, offset=(0.0, 0.0))))
    out.append(Case("shadow-z24-tex-linear", _shadow_case(E.GL_DEPTH_COMPONENT24, (E.GL_DEPTH_COMPONENT,
                                                                              E.GL_UNSIGNED_INT),
                                                       E.GL_DEPTH_ATTACHMENT, filt=E.GL_LINEAR)))
    out.append(Case("shadow-z16-tex-linear-greater",
                    _shadow_case(E.GL_DEPTH_COMPONENT16, (E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_SHORT),
                                 E.GL_DEPTH_ATTACHMENT, filt=E.GL_LINEAR, func=E.GL_GREATER)))
    out.append(Case("shadow-z32f-tex-linear",
                    _shadow_case(E.GL_DEPTH_COMPONENT32F, (E.GL_DEPTH_COMPONENT, E.GL_FLOAT),
                                 E.GL_DEPTH_ATTACHMENT, filt=E.GL_LINEAR)))
    return out


# ----------------------------------------------------------------------------------------------
# float colour formats (FBO-format helper): the fragment colour stored unquantised

FLOAT_FORMATS = (("rgba32f", E.GL_RGBA32F), ("rgba16f", E.GL_RGBA16F), ("rgb16f", E.GL_RGB16F),
                 ("rgb32f", E.GL_RGB32F), ("rg16f", E.GL_RG16F), ("r32f", E.GL_R32F), ("r16f", E.GL_R16F),
                 ("r11f-g11f-b10f", E.GL_R11F_G11F_B10F))


def _float_format_case(internal, depth=False):
    """A smooth-shaded, textured, fogged scene into a float texture of ``internal``; the floats read back
    (every bit of the fragment colour), clears (out-of-range, scissored, channel-masked), then shown."""
    def body(g):
        tex = g.glGenTextures(1)  # name 1
        g.glBindTexture(E.GL_TEXTURE_2D, tex)
        g.glTexImage2D(E.GL_TEXTURE_2D, 0, internal, 32, 32, 0, E.GL_RGBA, E.GL_FLOAT, None)
        g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST)
        g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, E.GL_NEAREST)
        fbo = g.glGenFramebuffers(1)
        g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
        g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, tex, 0)
        if depth:
            rb = _renderbuffer(g, E.GL_DEPTH_COMPONENT32F, 32, 32)
            g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_DEPTH_ATTACHMENT, E.GL_RENDERBUFFER, rb)
        g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
        g.glGetFramebufferAttachmentParameteriv(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0,
                                                E.GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE)
        g.glGetFramebufferAttachmentParameteriv(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0,
                                                E.GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE)
        g.glViewport(0, 0, 32, 32)
        g.glClearColor(1.7, -0.3, 0.3, 70000.0)  # unclamped in a float buffer; 16-bit: to nearest even
        g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)
        g.glReadPixels(0, 0, 2, 2, E.GL_RGBA, E.GL_FLOAT)
        g.glReadPixels(0, 0, 2, 2, E.GL_RGBA, E.GL_UNSIGNED_BYTE)
        g.glEnable(E.GL_SCISSOR_TEST)  # a scissored clear: a quad, stored by the fragment path
        g.glScissor(20, 0, 12, 32)
        g.glClearColor(0.3, 0.7, -2.5, 0.1)
        g.glClear(E.GL_COLOR_BUFFER_BIT)
        g.glDisable(E.GL_SCISSOR_TEST)
        g.glColorMask(1, 0, 1, 1)  # a channel-masked clear: a quad too
        g.glClearColor(0.6, 0.6, 0.9, 0.45)
        g.glClear(E.GL_COLOR_BUFFER_BIT)
        g.glColorMask(1, 1, 1, 1)
        g.glReadPixels(0, 0, 32, 32, E.GL_RGBA, E.GL_FLOAT)
        g.glClearColor(0.05, 0.1, 0.15, 0.2)
        g.glClear(E.GL_COLOR_BUFFER_BIT)
        _source_texture(g)
        g.glEnable(E.GL_TEXTURE_2D)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE)
        g.glEnable(E.GL_FOG)
        g.glFogi(E.GL_FOG_MODE, E.GL_LINEAR)
        g.glFogf(E.GL_FOG_START, 1.0)
        g.glFogf(E.GL_FOG_END, 8.0)
        g.glFogfv(E.GL_FOG_COLOR, (0.3, 0.4, 0.5, 1.0))
        if depth:
            g.glEnable(E.GL_DEPTH_TEST)
        _perspective(g, rotate=20.0)
        g.glShadeModel(E.GL_SMOOTH)
        g.glBegin(E.GL_TRIANGLES)
        for color, vertex, tc in (((1.0, 0.2, 0.1, 0.9), (-1.5, -1.2, -3.0), (0, 0)),
                                  ((0.1, 0.9, 0.3, 0.6), (1.3, -1.0, -2.0), (2, 0)),
                                  ((0.2, 0.4, 1.0, 0.3), (0.2, 1.3, -6.5), (1, 2))):
            g.glColor4f(*color)
            g.glTexCoord2f(*tc)
            g.glVertex3f(*vertex)
        g.glEnd()
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_ADD)  # sums past 1: saturated?
        _quad(g, ((-1.4, 0.9, -2.2), (1.3, 1.2, -4.8), (1.1, -1.3, -4.0), (-1.2, -1.1, -2.1)),
              color=(0.5, 0.9, 0.7, 0.8))
        g.glDisable(E.GL_FOG)
        g.glDisable(E.GL_TEXTURE_2D)
        g.glDisable(E.GL_DEPTH_TEST)
        g.glBindTexture(E.GL_TEXTURE_2D, 0)
        g.glReadPixels(0, 0, 32, 32, E.GL_RGBA, E.GL_FLOAT)
        g.glReadPixels(0, 0, 32, 32, E.GL_RGBA, E.GL_UNSIGNED_BYTE)
        g.glReadPixels(0, 0, 32, 32, E.GL_RED, E.GL_HALF_FLOAT)
        _show(g, tex, SIZE, filt=E.GL_NEAREST)
    return body


def _float_format_cases() -> list:
    out = [Case(f"format-{name}", _float_format_case(internal),
                textures=((E.GL_TEXTURE_2D, 1, 0, E.GL_RGBA, E.GL_FLOAT),)) for name, internal in FLOAT_FORMATS]
    out.append(Case("format-rgba16f-z32f", _float_format_case(E.GL_RGBA16F, depth=True),
                    textures=((E.GL_TEXTURE_2D, 1, 0, E.GL_RGBA, E.GL_FLOAT),)))
    # unorm formats of other widths: the same scene (no blending), and for the 8-bit blend types the
    # blending case of the 8-bit formats
    for name, internal in UNORM_FORMATS:
        out.append(Case(f"format-scene-{name}", _float_format_case(internal),
                        textures=((E.GL_TEXTURE_2D, 1, 0, E.GL_RGBA, E.GL_FLOAT),)))
    for name, internal in UNORM_FORMATS[:3]:
        out.append(Case(f"format-{name}", _format_case(internal, copy=False), textures=((E.GL_TEXTURE_2D, 1, 0),)))
    return out


UNORM_FORMATS = (("rgb565", E.GL_RGB565), ("rgba4", E.GL_RGBA4), ("rgb5-a1", E.GL_RGB5_A1),
                 ("rgb10-a2", E.GL_RGB10_A2), ("rgba16", E.GL_RGBA16))


# ----------------------------------------------------------------------------------------------
# several draw buffers (glDrawBuffers)

def _draw_buffers_case(formats, blend):
    """glDrawBuffers over colour attachments of ``formats`` (None: an empty point, named GL_NONE in the
    list): a clear, a scene (blended or not) into every buffer, each read back in its own format."""
    def body(g):
        fbo = g.glGenFramebuffers(1)
        g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
        textures = []
        for i, internal in enumerate(formats):
            if internal is None:
                continue
            tex = g.glGenTextures(1)
            textures.append(tex)
            g.glBindTexture(E.GL_TEXTURE_2D, tex)
            g.glTexImage2D(E.GL_TEXTURE_2D, 0, internal, 32, 32, 0, E.GL_RGBA, E.GL_FLOAT, None)
            g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST)
            g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0 + i, E.GL_TEXTURE_2D, tex, 0)
        depth = _renderbuffer(g, E.GL_DEPTH_COMPONENT24, 32, 32)
        g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_DEPTH_ATTACHMENT, E.GL_RENDERBUFFER, depth)
        bufs = [E.GL_NONE if f is None else E.GL_COLOR_ATTACHMENT0 + i for i, f in enumerate(formats)]
        # errors first: nothing changes
        for bad in ([E.GL_BACK], [E.GL_FRONT_LEFT], [E.GL_COLOR_ATTACHMENT0, E.GL_COLOR_ATTACHMENT0],
                    [E.GL_COLOR_ATTACHMENT0 + 8], [0x1234], [E.GL_COLOR_ATTACHMENT1, E.GL_FRONT_AND_BACK],
                    [E.GL_AUX0]):
            g.glDrawBuffers(len(bad), bad)
            g.glGetError()
        g.glDrawBuffers(9, [E.GL_NONE] * 9)
        g.glGetError()
        g.glDrawBuffers(len(bufs), bufs)
        g.glGetError()
        for i in range(8):
            g.glGetIntegerv(E.GL_DRAW_BUFFER0 + i)
        g.glGetIntegerv(E.GL_DRAW_BUFFER)
        g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
        g.glViewport(0, 0, 32, 32)
        g.glClearColor(0.2, 0.4, 0.6, 0.8)
        g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)
        g.glEnable(E.GL_SCISSOR_TEST)
        g.glScissor(0, 20, 32, 12)
        g.glClearColor(0.9, 0.1, 0.3, 0.35)
        g.glClear(E.GL_COLOR_BUFFER_BIT)
        g.glDisable(E.GL_SCISSOR_TEST)
        _source_texture(g)
        g.glEnable(E.GL_TEXTURE_2D)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE)
        g.glEnable(E.GL_DEPTH_TEST)
        if blend:
            g.glEnable(E.GL_BLEND)
            g.glBlendFunc(E.GL_SRC_ALPHA, E.GL_ONE_MINUS_DST_COLOR)
        _perspective(g, rotate=20.0)
        _quad(g, ((-1.5, -1.2, -3.0), (1.2, -1.0, -2.0), (1.0, 1.3, -4.5), (-1.3, 1.0, -5.0)),
              color=(1.0, 0.8, 0.6, 0.7))
        _quad(g, ((-1.4, 0.9, -2.2), (1.3, 1.2, -4.8), (1.1, -1.3, -4.0), (-1.2, -1.1, -2.1)),
              color=(0.5, 1.0, 0.7, 0.6), tc=((0, 0), (2, 0), (2, 2), (0, 2)))
        g.glDisable(E.GL_BLEND)
        g.glDisable(E.GL_TEXTURE_2D)
        g.glDisable(E.GL_DEPTH_TEST)
        g.glBindTexture(E.GL_TEXTURE_2D, 0)
        for i, internal in enumerate(formats):
            if internal is None:
                continue
            g.glReadBuffer(E.GL_COLOR_ATTACHMENT0 + i)
            g.glReadPixels(0, 0, 32, 32, E.GL_RGBA, E.GL_FLOAT)
        # glDrawBuffer (one buffer) again: DRAW_BUFFER1.. read NONE
        g.glDrawBuffer(E.GL_COLOR_ATTACHMENT0 + next(i for i, f in enumerate(formats) if f is not None))
        g.glGetIntegerv(E.GL_DRAW_BUFFER1)
        _show(g, textures[-1], SIZE, filt=E.GL_NEAREST)
    return body


def _draw_buffers_cases() -> list:
    rows = (("draw-buffers-rgba8-565-none-4444", (E.GL_RGBA8, E.GL_RGB565, None, E.GL_RGBA4), True),
            ("draw-buffers-rgba8-16f-32f-1010102", (E.GL_RGBA8, None, E.GL_RGBA16F, E.GL_RGBA32F, E.GL_RGB10_A2),
             False),
            ("draw-buffers-none-first", (None, E.GL_RGBA8, E.GL_RG8, E.GL_RGB5_A1), True))
    return [Case(cid, _draw_buffers_case(formats, blend)) for cid, formats, blend in rows]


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
    out += _depth_format_cases() + _shadow_cases() + _float_format_cases() + _draw_buffers_cases()
    return out


def main() -> int:
    """Print one line per case and the totals."""
    _, _, bad = run_table(cases(), run_case, lambda fig: fig.exact != fig.pixels or fig.errors[0] != fig.errors[1],
                          EXPECTED_FAILURES, show_errors=True)
    print(f"{len(bad)} unexpected inexact cases: {bad}")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
