"""Texturing on glBitmap, glDrawPixels and glCopyPixels against Mesa llvmpipe (pipeline/pixelrect.py).

The probes draw into an RGBA32F framebuffer object with a texture whose
texels hold their own column and row (NEAREST, GL_REPLACE): the read-back
says which texel -- which texture coordinate -- each fragment used, and the
same calls on pygl_soft must give the same floats bit for bit. The images of
``conformance/scenes_pixels.py``'s ``textured-*`` scenes (RGBA8, on a
framebuffer object and on a y-inverted window, where the bitmap quad's t
runs with GL window y) are compared by tests/test_pixelrect.py's
``test_scene_exact``.
"""
import numpy as np
import pytest

import pygl_soft
from pygl_soft.core import enums as E
from conformance import scenes_pixels as S
from pygl_soft.reference import on_both

_W = 32
_TS = 64
_FULL = bytes([0xFF] * 8)


def _both(fn):
    """``fn(g)`` on pygl_soft and on a fresh Mesa context; returns (ours, theirs)."""
    return on_both(fn, _W)


def _coord_texture(g, unit=0, tag=0.0, filt=E.GL_NEAREST, env=E.GL_REPLACE):
    """A 64 x 64 RGBA32F texture on ``unit``: texel (i, j) is (i, j, tag, 1)."""
    g.glActiveTexture(E.GL_TEXTURE0 + unit)
    name = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, name)
    j, i = np.mgrid[0:_TS, 0:_TS]
    img = np.zeros((_TS, _TS, 4), np.float32)
    img[..., 0], img[..., 1], img[..., 2], img[..., 3] = i, j, tag, 1
    g.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA32F, _TS, _TS, 0, E.GL_RGBA, E.GL_FLOAT, img)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, filt)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, filt)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, env)
    g.glEnable(E.GL_TEXTURE_2D)
    g.glActiveTexture(E.GL_TEXTURE0)
    return name


def _float_target(g):
    fbo = g.glGenFramebuffers(1)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    rb = g.glGenRenderbuffers(1)
    g.glBindRenderbuffer(E.GL_RENDERBUFFER, rb)
    g.glRenderbufferStorage(E.GL_RENDERBUFFER, E.GL_RGBA32F, _W, _W)
    g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_RENDERBUFFER, rb)
    g.glViewport(0, 0, _W, _W)
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(0, _W, 0, _W, -1, 1)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glClearColor(-1, -1, -1, -1)
    g.glClear(E.GL_COLOR_BUFFER_BIT)
    g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 1)


def _read(g):
    g.glFinish()
    out = g.glReadPixels(0, 0, _W, _W, E.GL_RGBA, E.GL_FLOAT)
    return np.array(out, np.float32).reshape(_W, _W, 4)


def _same(ours, theirs):
    """Bit-exact floats, NaN (any payload) where the other is NaN."""
    a, b = np.asarray(ours, np.float32), np.asarray(theirs, np.float32)
    nan = np.isnan(a)
    assert (nan == np.isnan(b)).all(), np.argwhere(nan != np.isnan(b))[:5]
    assert (a.view(np.uint32)[~nan] == b.view(np.uint32)[~nan]).all(), np.argwhere((a != b) & ~nan)[:5]


_IMAGE = np.zeros((8, 8, 4), np.float32)
_IMAGE[..., 0], _IMAGE[..., 1], _IMAGE[..., 2], _IMAGE[..., 3] = 0.25, 0.5, np.arange(8)[None, :], 1


def _quad(g, units=(0,), color=True):
    g.glBegin(E.GL_QUADS)
    for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
        if color:
            g.glColor4f(1, 1, 1, 1)
        for u in units:
            g.glMultiTexCoord2f(E.GL_TEXTURE0 + u, 0.9, 0.9)
        g.glVertex2f(x + 28, y + 28)
    g.glEnd()


def _arrays(g, tc):
    v = np.array([[28, 28], [29, 28], [29, 29], [28, 29]], np.float32)
    t = np.full((4, 2), 0.9, np.float32)
    g.glEnableClientState(E.GL_VERTEX_ARRAY)
    g.glVertexPointer(2, E.GL_FLOAT, 0, v)
    if tc:
        g.glEnableClientState(E.GL_TEXTURE_COORD_ARRAY)
        g.glTexCoordPointer(2, E.GL_FLOAT, 0, t)
    g.glDrawArrays(E.GL_QUADS, 0, 4)
    g.glDisableClientState(E.GL_VERTEX_ARRAY)
    g.glDisableClientState(E.GL_TEXTURE_COORD_ARRAY)


def _pop_vertex_arrays(g):
    _quad(g)
    g.glPushClientAttrib(E.GL_CLIENT_VERTEX_ARRAY_BIT)
    g.glPopClientAttrib()  # _mesa_set_draw_vao(EmptyVAO): no input varies any more


def _color_after_end(g):
    _quad(g, color=False)
    g.glColor4f(1, 1, 1, 1)  # a new attribute: the held quad is drawn, the format grows ...
    g.glRasterPos2i(0, 0)  # ... and this flush resets it: the next quad carries no coordinate
    _quad(g, units=(), color=False)


def _texgen(g):
    g.glTexGeni(E.GL_S, E.GL_TEXTURE_GEN_MODE, E.GL_OBJECT_LINEAR)
    g.glEnable(E.GL_TEXTURE_GEN_S)


def _texmat(g):
    g.glMatrixMode(E.GL_TEXTURE)
    g.glTranslatef(0.25, 0.0, 0.0)
    g.glMatrixMode(E.GL_MODELVIEW)


_HISTORIES = {
    "fresh": lambda g: None,
    "immediate-with-texcoords": lambda g: _quad(g, units=(0, 1)),
    "immediate-unit0-only": lambda g: _quad(g, units=(0,)),
    "immediate-without-texcoords": lambda g: _quad(g, units=()),
    "arrays-with-texcoords": lambda g: _arrays(g, True),
    "arrays-vertex-only": lambda g: _arrays(g, False),
    "pop-client-vertex-array": _pop_vertex_arrays,
    "color-after-glEnd": _color_after_end,
    "texgen": _texgen,
    "texture-matrix": _texmat,
    "point-sprite": lambda g: g.glEnable(E.GL_POINT_SPRITE),
}


@pytest.mark.parametrize("op", ["bitmap", "drawpixels", "copypixels"])
@pytest.mark.parametrize("history", list(_HISTORIES))
def test_coordinate_sources(op, history, mesa):
    """Which coordinate each unit samples: the bitmap quad's own (unit 0) or (0, 0, 0, 0) when varying,
    the current one when constant; glDrawPixels / glCopyPixels: unit 0 the current one, the others zeros."""
    def fn(g):
        _float_target(g)
        _coord_texture(g, 0)
        _coord_texture(g, 1, tag=1.0, env=E.GL_ADD)
        if op == "copypixels":  # a source: a filled rectangle, through the draw path (zoom)
            g.glDisable(E.GL_TEXTURE_2D)
            g.glActiveTexture(E.GL_TEXTURE1)
            g.glDisable(E.GL_TEXTURE_2D)
            g.glColor4f(0.25, 0.5, 0.75, 1.0)
            g.glBegin(E.GL_QUADS)
            for x, y in ((16, 16), (24, 16), (24, 24), (16, 24)):
                g.glVertex2f(x, y)
            g.glEnd()
            g.glEnable(E.GL_TEXTURE_2D)
            g.glActiveTexture(E.GL_TEXTURE0)
            g.glEnable(E.GL_TEXTURE_2D)
        _HISTORIES[history](g)
        g.glMultiTexCoord2f(E.GL_TEXTURE1, 0.1, 0.2)
        g.glTexCoord2f(0.3, 0.6)
        g.glColor4f(0.5, 0.5, 0.5, 1)
        g.glRasterPos2i(4, 4)
        if op == "bitmap":
            g.glBitmap(8, 8, 0, 0, 0, 0, _FULL)
        elif op == "drawpixels":
            g.glDrawPixels(8, 8, E.GL_RGBA, E.GL_FLOAT, _IMAGE)
        else:
            g.glPixelZoom(1.0, 1.5)
            g.glCopyPixels(16, 16, 8, 8, E.GL_COLOR)
        return _read(g)

    ours, theirs = _both(fn)
    _same(ours, theirs)


def _stale_1(g):
    g.glTexCoord2f(0.3, 0.6)
    g.glRasterPos2i(4, 4)
    g.glTexCoord2f(0.7, 0.2)  # FLUSH_CURRENT left FLUSH_STORED set: glBitmap's flush copies it
    g.glBitmap(8, 8, 0, 0, 0, 0, _FULL)


def _stale_2(g):
    g.glTexCoord2f(0.3, 0.6)
    g.glRasterPos2i(4, 4)
    g.glClear(E.GL_DEPTH_BUFFER_BIT)  # a full flush: NeedFlush 0
    g.glTexCoord2f(0.7, 0.2)  # only FLUSH_UPDATE_CURRENT: glBitmap does not copy it
    g.glBitmap(8, 8, 0, 0, 0, 0, _FULL)


def _stale_3(g):
    g.glTexCoord2f(0.3, 0.6)
    g.glRasterPos2i(4, 4)
    g.glBitmap(8, 8, 0, 0, 0, 0, _FULL)
    g.glTexCoord2f(0.7, 0.2)  # after the batched bitmap: the read-back's flush does not copy it


def _stale_4(g):
    _stale_3(g)
    g.glGetFloatv(E.GL_CURRENT_TEXTURE_COORDS)  # FLUSH_CURRENT: the batch sees it


def _stale_5(g):
    g.glRasterPos2i(4, 4)
    g.glTexCoord2f(0.3, 0.6)  # never copied: the batch reads the initial (0, 0, 0, 1)
    g.glBitmap(8, 8, 0, 0, 0, 0, _FULL)


def _stale_6(g):
    g.glTexCoord2f(0.5, 0.9)
    g.glRasterPos2i(4, 4)
    g.glBitmap(8, 8, 0, 0, 0, 0, _FULL)
    g.glTexCoord2f(0.3, 0.6)
    g.glBitmap(8, 8, 0, 0, 0, 0, _FULL)  # its FLUSH_VERTICES copies it (FLUSH_STORED still set)


def _stale_7(g):
    g.glRasterPos2i(4, 4)
    g.glClear(E.GL_DEPTH_BUFFER_BIT)
    g.glTexCoord2f(0.7, 0.2)
    g.glDrawPixels(8, 8, E.GL_RGBA, E.GL_FLOAT, _IMAGE)  # the same for glDrawPixels
    g.glTexCoord2f(0.1, 0.4)
    g.glRasterPos2i(14, 4)
    g.glDrawPixels(8, 8, E.GL_RGBA, E.GL_FLOAT, _IMAGE)


def _stale_8(g):
    g.glPushAttrib(E.GL_CURRENT_BIT)
    g.glTexCoord2f(0.7, 0.2)
    g.glRasterPos2i(4, 4)
    g.glPopAttrib()  # the pushed (initial) coordinate comes back into the context
    g.glBitmap(8, 8, 0, 0, 0, 0, _FULL)


def _list_quad(g, x0):
    g.glBegin(E.GL_QUADS)
    for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
        g.glTexCoord2f(0.3 + 0.1 * x, 0.6)
        g.glVertex2f(x + x0, y + 28)
    g.glEnd()


def _stale_list_attribute(g):
    g.glTexCoord2f(0.1, 0.1)
    g.glRasterPos2i(4, 4)
    lst = g.glGenLists(1)
    g.glNewList(lst, E.GL_COMPILE)
    g.glTexCoord2f(0.3, 0.6)  # runs as outside a list: not copied before the bitmap
    g.glEndList()
    g.glCallList(lst)
    g.glBitmap(8, 8, 0, 0, 0, 0, _FULL)


def _stale_list_quad(g):
    g.glTexCoord2f(0.1, 0.1)
    g.glRasterPos2i(4, 4)
    lst = g.glGenLists(1)
    g.glNewList(lst, E.GL_COMPILE)
    _list_quad(g, 28)  # a vertex list: its last coordinate goes straight into the context
    g.glEndList()
    g.glCallList(lst)
    g.glBegin(E.GL_QUADS)  # a quad without coordinates: the bitmap's are constant
    for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
        g.glVertex2f(x + 20, y + 28)
    g.glEnd()
    g.glBitmap(8, 8, 0, 0, 0, 0, _FULL)
    g.glListBase(lst - 1)
    g.glCallLists(2, E.GL_UNSIGNED_BYTE, bytes([1, 1]))  # the same through glCallLists: varying now
    g.glRasterPos2i(14, 4)
    g.glBitmap(8, 8, 0, 0, 0, 0, _FULL)


@pytest.mark.parametrize("body", [_stale_1, _stale_2, _stale_3, _stale_4, _stale_5, _stale_6, _stale_7, _stale_8,
                                  _stale_list_attribute, _stale_list_quad], ids=lambda f: f.__name__)
def test_current_coordinate_when_copied(body, mesa):
    """A constant coordinate is ``ctx->Current``'s, which the vbo updates lazily (core/vbo_exec.py VboExec)."""
    def fn(g):
        _float_target(g)
        _coord_texture(g, 0)
        body(g)
        return _read(g)

    ours, theirs = _both(fn)
    _same(ours, theirs)


def test_stale_coordinate_is_not_the_latest(mesa):
    """The case that shows the model matters: Mesa samples the old coordinate (0.3, 0.6), not (0.7, 0.2)."""
    def fn(g):
        _float_target(g)
        _coord_texture(g, 0)
        _stale_2(g)
        return _read(g)

    ours, theirs = _both(fn)
    assert tuple(theirs[4, 4]) == (19.0, 38.0, 0.0, 1.0)
    _same(ours, theirs)


_LINEAR_NAN = dict(filt=E.GL_LINEAR, env=E.GL_MODULATE)


@pytest.mark.parametrize("op", ["bitmap", "drawpixels"])
def test_zero_coordinates_give_nan(op, mesa):
    """Unit 1 reads (0, 0, 0, 0) (a varying the quad's shader does not write, or glDrawPixels' any): NaN
    after the projection, NaN texels under GL_LINEAR."""
    def fn(g):
        _float_target(g)
        _coord_texture(g, 0)
        _coord_texture(g, 1, tag=1.0, **_LINEAR_NAN)
        _quad(g, units=(0, 1))
        g.glRasterPos2i(4, 4)
        if op == "bitmap":
            g.glBitmap(8, 8, 0, 0, 0, 0, _FULL)
        else:
            g.glDrawPixels(8, 8, E.GL_RGBA, E.GL_FLOAT, _IMAGE)
        return _read(g)

    ours, theirs = _both(fn)
    assert np.isnan(theirs[4:12, 4:12]).all()
    _same(ours, theirs)


def _pre_bound(g):
    other = _coord_texture(g, 0, tag=5.0)  # bound at the glBitmap: the batch samples it
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_BLEND)
    g.glTexEnvfv(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_COLOR, (0.1, 0.2, 0.3, 0.4))
    return other


_AFTER = {
    "env-color": lambda g, first: g.glTexEnvfv(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_COLOR, (0.9, 0.8, 0.7, 0.6)),
    "env-mode": lambda g, first: g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_REPLACE),
    "mag-filter": lambda g, first: g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, E.GL_LINEAR),
    "rebind": lambda g, first: g.glBindTexture(E.GL_TEXTURE_2D, first),
}


@pytest.mark.parametrize("flush", ["read", "clear", "draw"])
@pytest.mark.parametrize("change", list(_AFTER))
def test_batch_flush_after_a_texture_change(change, flush, mesa):
    """A batch draws with the last glBitmap's program and sampler states, the environment colour current at
    the flush, and the textures of the glBitmap (flushed by a read-back or glClear) or bound now (a draw)."""
    def fn(g):
        _float_target(g)
        first = _coord_texture(g, 0)
        _pre_bound(g)
        g.glTexCoord2f(0.3, 0.6)
        g.glColor4f(0.5, 0.25, 0.125, 1)
        g.glRasterPos2i(4, 4)
        g.glBitmap(8, 8, 0, 0, 0, 0, _FULL)
        _AFTER[change](g, first)
        if flush == "clear":
            g.glClear(E.GL_DEPTH_BUFFER_BIT)
        elif flush == "draw":
            g.glBegin(E.GL_POINTS)
            g.glVertex2f(30.5, 30.5)
            g.glEnd()
        return _read(g)

    ours, theirs = _both(fn)
    _same(ours, theirs)


def _sec_quad(g, secondary):
    g.glBegin(E.GL_QUADS)
    for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
        if secondary:
            g.glSecondaryColor3f(0.9, 0.9, 0.9)
        g.glVertex2f(x + 28, y + 28)
    g.glEnd()


_SEC_HISTORIES = {
    "fresh": lambda g: None,
    "quad-with-secondary": lambda g: _sec_quad(g, True),
    "quad-without": lambda g: _sec_quad(g, False),
    "arrays-with-secondary": lambda g: _sec_arrays(g),
}


def _sec_arrays(g):
    v = np.array([[28, 28], [29, 28], [29, 29], [28, 29]], np.float32)
    c = np.full((4, 3), 0.9, np.float32)
    g.glEnableClientState(E.GL_VERTEX_ARRAY)
    g.glVertexPointer(2, E.GL_FLOAT, 0, v)
    g.glEnableClientState(E.GL_SECONDARY_COLOR_ARRAY)
    g.glSecondaryColorPointer(3, E.GL_FLOAT, 0, c)
    g.glDrawArrays(E.GL_QUADS, 0, 4)
    g.glDisableClientState(E.GL_VERTEX_ARRAY)
    g.glDisableClientState(E.GL_SECONDARY_COLOR_ARRAY)


@pytest.mark.parametrize("textured", [False, True])
@pytest.mark.parametrize("op", ["bitmap", "drawpixels", "copypixels"])
@pytest.mark.parametrize("history", list(_SEC_HISTORIES))
def test_color_sum(history, op, textured, mesa):
    """GL_COLOR_SUM: a bitmap adds the current secondary colour (clamped) when no vertex of the last draw
    carried one, else zero; glDrawPixels / glCopyPixels add zero (``_mesa_set_vp_override``)."""
    def fn(g):
        _float_target(g)
        if textured:
            _coord_texture(g, 0, env=E.GL_MODULATE)
        if op == "copypixels":
            g.glColor4f(0.25, 0.5, 0.75, 1.0)
            g.glBegin(E.GL_QUADS)
            for x, y in ((16, 16), (24, 16), (24, 24), (16, 24)):
                g.glVertex2f(x, y)
            g.glEnd()
        g.glEnable(E.GL_COLOR_SUM)
        _SEC_HISTORIES[history](g)
        g.glSecondaryColor3f(0.1, 0.2, 1.3)
        g.glTexCoord2f(0.3, 0.6)
        g.glColor4f(0.5, 0.25, 0.125, 1)
        g.glRasterPos2i(4, 4)
        if op == "bitmap":
            g.glBitmap(8, 8, 0, 0, 0, 0, _FULL)
        elif op == "drawpixels":
            g.glDrawPixels(8, 8, E.GL_RGBA, E.GL_FLOAT, _IMAGE)
        else:
            g.glPixelZoom(1.0, 1.5)
            g.glCopyPixels(16, 16, 8, 8, E.GL_COLOR)
        g.glDisable(E.GL_COLOR_SUM)
        return _read(g)

    ours, theirs = _both(fn)
    _same(ours, theirs)


def test_not_modelled_raise():
    """What Mesa does not do reliably, or what the call log does not tell, raises NotImplementedError."""
    from pygl_soft import GL as g

    pygl_soft.create_context(_W, _W)
    try:
        _float_target(g)
        _coord_texture(g, 0)
        g.glRasterPos2i(4, 4)
        g.glBitmap(8, 8, 0, 0, 0, 0, _FULL)
        g.glDisable(E.GL_TEXTURE_2D)
        # a unit disabled under a pending textured batch: Mesa 22.3 segfaults when a draw flushes it
        with pytest.raises(NotImplementedError, match="disabled"):
            g.glFlush()
        g.glEnable(E.GL_TEXTURE_2D)
        g.glFlush()
        # a coordinate set by glArrayElement: its value in Mesa's context is not known here
        g.glEnableClientState(E.GL_VERTEX_ARRAY)
        g.glEnableClientState(E.GL_TEXTURE_COORD_ARRAY)
        g.glVertexPointer(2, E.GL_FLOAT, 0, np.zeros((1, 2), np.float32))
        g.glTexCoordPointer(2, E.GL_FLOAT, 0, np.full((1, 2), 0.5, np.float32))
        g.glArrayElement(0)
        g.glDisableClientState(E.GL_VERTEX_ARRAY)
        g.glDisableClientState(E.GL_TEXTURE_COORD_ARRAY)
        g.glBitmap(8, 8, 0, 0, 0, 0, _FULL)  # batched: the constant is read when the batch is drawn
        with pytest.raises(NotImplementedError, match="current texture coordinate"):
            g.glFlush()
        with pytest.raises(NotImplementedError, match="current texture coordinate"):
            g.glDrawPixels(8, 8, E.GL_RGBA, E.GL_FLOAT, _IMAGE)
        g.glTexCoord2f(0.5, 0.5)
        g.glRasterPos2i(4, 4)  # copied: known again (and the batch, unchanged, draws)
        g.glBitmap(8, 8, 0, 0, 0, 0, _FULL)
        # colour sum with a secondary colour the vbo has not copied into the context yet
        g.glEnable(E.GL_COLOR_SUM)
        g.glClear(E.GL_DEPTH_BUFFER_BIT)
        g.glSecondaryColor3f(0.5, 0.5, 0.5)
        with pytest.raises(NotImplementedError, match="secondary colour"):
            g.glBitmap(8, 8, 0, 0, 0, 0, _FULL)
            g.glFlush()
        g.glRasterPos2i(4, 4)  # FLUSH_CURRENT: copied, the pending batch can be drawn
        g.glDisable(E.GL_COLOR_SUM)
        g.glFinish()
        # an image changed under a pending batch (Mesa would have drawn the batch before the upload)
        g.glBitmap(8, 8, 0, 0, 0, 0, _FULL)
        g.glTexSubImage2D(E.GL_TEXTURE_2D, 0, 0, 0, 1, 1, E.GL_RGBA, E.GL_FLOAT, np.ones(4, np.float32))
        with pytest.raises(NotImplementedError, match="image"):
            g.glFinish()
        assert int(g.glGetError()) == 0
    finally:
        pygl_soft.make_current(None)


@pytest.mark.parametrize("case", [c for c in S.cases() if c.name.startswith("textured-")], ids=lambda c: c.id)
def test_textured_scene_exact(case, mesa):
    """The ``textured-*`` scenes (also in tests/test_pixelrect.py's sweep), on a framebuffer object and on a
    y-inverted window: the bitmap quad's t runs with GL window y on both."""
    fig = S.run_case(case)
    assert fig.exact == fig.pixels, fig
    assert fig.errors == (0, 0), fig


def test_textured_scenes_listed():
    names = {c.name for c in S.cases() if c.name.startswith("textured-")}
    assert {"textured-bitmap-text-modulate", "textured-bitmap-text-replace-mipmaps", "textured-bitmap-cache",
            "textured-bitmap-display-lists", "textured-drawpixels", "textured-copypixels",
            "textured-multitexture", "textured-texgen-texmat"} <= names
    assert {c.window for c in S.cases() if c.name.startswith("textured-")} == {False, True}


# --- which state calls flush (core/vbo_exec.py _RULES) -----------------------------------------------------------
# After glRasterPos's FLUSH_CURRENT, NeedFlush keeps FLUSH_STORED_VERTICES: glTexCoord(B); X; glTexCoord(C);
# glBitmap samples B when X flushed (the copy of B, then C only marked FLUSH_UPDATE_CURRENT), C when it did not.

def _tex1d_deleted(g):
    t = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_1D, t)
    g.glDeleteTextures([t])  # unbinds it: the 1D binding is 0 again


def _bound_1d(g):
    g.glBindTexture(E.GL_TEXTURE_1D, g.glGenTextures(1))
    g.glTexParameteri(E.GL_TEXTURE_1D, E.GL_TEXTURE_WRAP_S, E.GL_CLAMP_TO_EDGE)


def _pushed(mask, *calls):
    def setup(g):
        g.glPushAttrib(mask)
        for c in calls:
            c(g)
        g.glPopAttrib()
    return setup


def _nothing(g):
    return None


_BLEND_ON = lambda g: g.glEnable(E.GL_BLEND)  # noqa: E731
_FLUSH_CASES = [  # (id, setup, X, Mesa flushes)
    ("enable-redundant", _nothing, lambda g: g.glEnable(E.GL_TEXTURE_2D), False),
    ("disable-redundant", _nothing, lambda g: g.glDisable(E.GL_BLEND), False),
    ("enable-dither-default-on", _nothing, lambda g: g.glEnable(E.GL_DITHER), False),
    ("enable-change", _nothing, _BLEND_ON, True),
    ("enable-again", _BLEND_ON, _BLEND_ON, False),
    ("disable-texture-unit1-redundant", lambda g: g.glActiveTexture(E.GL_TEXTURE1),
     lambda g: g.glDisable(E.GL_TEXTURE_2D), False),
    ("enable-color-material", _nothing, lambda g: g.glEnable(E.GL_COLOR_MATERIAL), True),
    ("enable-invalid", _nothing, lambda g: g.glEnable(0x1234), False),
    ("popattrib-enable-restores", _pushed(E.GL_ENABLE_BIT, _BLEND_ON), lambda g: g.glDisable(E.GL_BLEND), False),
    ("popattrib-colorbuffer-restores-blend", _pushed(E.GL_COLOR_BUFFER_BIT, _BLEND_ON),
     lambda g: g.glDisable(E.GL_BLEND), False),
    ("popattrib-line-keeps-blend", _pushed(E.GL_LINE_BIT, _BLEND_ON), lambda g: g.glEnable(E.GL_BLEND), False),
    ("bindtexture-same", _nothing, lambda g: g.glBindTexture(E.GL_TEXTURE_2D, 1), False),
    ("bindtexture-other", _nothing, lambda g: g.glBindTexture(E.GL_TEXTURE_3D, g.glGenTextures(1)), True),
    ("bindtexture-after-delete", _tex1d_deleted, lambda g: g.glBindTexture(E.GL_TEXTURE_1D, 0), False),
    ("texenv-same", _nothing, lambda g: g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_REPLACE), False),
    ("texenv-unit1-default", lambda g: g.glActiveTexture(E.GL_TEXTURE1),
     lambda g: g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE), False),
    ("texenv-source-default", _nothing, lambda g: g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_SRC0_RGB, E.GL_TEXTURE), True),
    ("texenv-combine-default", _nothing,
     lambda g: g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_COMBINE_RGB, E.GL_MODULATE), False),
    ("texenv-scale-default", _nothing, lambda g: g.glTexEnvf(E.GL_TEXTURE_ENV, E.GL_RGB_SCALE, 1.0), False),
    ("texenv-color-change", _nothing, lambda g: g.glTexEnvfv(E.GL_TEXTURE_ENV, 0x2201, (0.5, 0, 0, 0)), True),
    ("texparameter-same", _nothing,
     lambda g: g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST), False),
    ("texparameter-default", _nothing,
     lambda g: g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_WRAP_S, E.GL_REPEAT), False),
    ("texparameter-change", _nothing,
     lambda g: g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_WRAP_S, E.GL_MIRRORED_REPEAT), True),
    ("texparameter-other-object", _bound_1d,
     lambda g: g.glTexParameteri(E.GL_TEXTURE_1D, E.GL_TEXTURE_WRAP_S, E.GL_CLAMP_TO_EDGE), False),
    ("color-outside-begin", _nothing, lambda g: g.glColor4f(1, 0, 1, 1), False),
    ("material-outside-begin", _nothing, lambda g: g.glMaterialfv(E.GL_FRONT, E.GL_DIFFUSE, (0.5, 0.8, 0.8, 1)),
     False),
    ("matrixmode-same", _nothing, lambda g: g.glMatrixMode(E.GL_MODELVIEW), False),
    ("matrixmode-change", _nothing, lambda g: g.glMatrixMode(E.GL_PROJECTION), False),
    ("matrixmode-texture", _nothing, lambda g: g.glMatrixMode(E.GL_TEXTURE), False),
    ("loadidentity", _nothing, lambda g: g.glLoadIdentity(), True),
    ("translate-zero", _nothing, lambda g: g.glTranslatef(0, 0, 0), True),
    ("rotate-zero", _nothing, lambda g: g.glRotatef(0, 0, 0, 1), True),
    ("multmatrix-identity", _nothing, lambda g: g.glMultMatrixf(np.eye(4, dtype=np.float32)), False),
    ("multmatrix-other", _nothing, lambda g: g.glMultMatrixf(np.eye(4, dtype=np.float32) * 2), True),
    ("pushmatrix", _nothing, lambda g: g.glPushMatrix(), False),
    ("push-popmatrix", _nothing, lambda g: (g.glPushMatrix(), g.glPopMatrix()), False),
    ("popmatrix-after-change", lambda g: (g.glPushMatrix(), g.glTranslatef(0, 0, 0.25)),
     lambda g: g.glPopMatrix(), True),
    ("popmatrix-unchanged", lambda g: (g.glPushMatrix(), g.glPushMatrix(), g.glPopMatrix()),
     lambda g: g.glPopMatrix(), False),
    ("pixelstore-change", _nothing, lambda g: g.glPixelStorei(E.GL_PACK_ALIGNMENT, 8), False),
    ("clearcolor-change", _nothing, lambda g: g.glClearColor(0.5, 0, 0, 0), False),
    ("cleardepth-change", _nothing, lambda g: g.glClearDepth(0.5), False),
    ("viewport-same", _nothing, lambda g: g.glViewport(0, 0, _W, _W), False),
    ("viewport-change", _nothing, lambda g: g.glViewport(0, 0, _W - 1, _W), True),
    ("blendfunc-same", _nothing, lambda g: g.glBlendFunc(E.GL_ONE, E.GL_ZERO), False),
    ("blendfunc-change", _nothing, lambda g: g.glBlendFunc(E.GL_ONE, E.GL_ONE), True),
    ("alphafunc-same", _nothing, lambda g: g.glAlphaFunc(E.GL_ALWAYS, 0), False),
    ("alphafunc-change", _nothing, lambda g: g.glAlphaFunc(E.GL_ALWAYS, 0.5), True),
    ("depthfunc-same", _nothing, lambda g: g.glDepthFunc(E.GL_LESS), False),
    ("depthfunc-change", _nothing, lambda g: g.glDepthFunc(E.GL_LEQUAL), True),
    ("depthfunc-invalid", _nothing, lambda g: g.glDepthFunc(0x1234), False),
    ("activetexture-same", _nothing, lambda g: g.glActiveTexture(E.GL_TEXTURE0), False),
    ("activetexture-change", _nothing, lambda g: g.glActiveTexture(E.GL_TEXTURE1), True),
    ("clientactivetexture-change", _nothing, lambda g: g.glClientActiveTexture(E.GL_TEXTURE1), False),
    ("linewidth-same", _nothing, lambda g: g.glLineWidth(1), False),
    ("linewidth-change", _nothing, lambda g: g.glLineWidth(2), True),
    ("pointsize-same", _nothing, lambda g: g.glPointSize(1), False),
    ("pointsize-change", _nothing, lambda g: g.glPointSize(3), True),
    ("shademodel-same", _nothing, lambda g: g.glShadeModel(E.GL_SMOOTH), False),
    ("shademodel-change", _nothing, lambda g: g.glShadeModel(E.GL_FLAT), True),
    ("hint-same", _nothing, lambda g: g.glHint(E.GL_FOG_HINT, E.GL_DONT_CARE), False),
    ("hint-change", _nothing, lambda g: g.glHint(E.GL_FOG_HINT, E.GL_NICEST), True),
    ("fog-same", _nothing, lambda g: g.glFogf(E.GL_FOG_DENSITY, 1.0), False),
    ("fog-change", _nothing, lambda g: g.glFogf(E.GL_FOG_DENSITY, 0.5), True),
    ("light-same", _nothing, lambda g: g.glLightfv(E.GL_LIGHT1, E.GL_DIFFUSE, (0, 0, 0, 1)), False),
    ("light0-diffuse-same", _nothing, lambda g: g.glLightfv(E.GL_LIGHT0, E.GL_DIFFUSE, (1, 1, 1, 1)), False),
    ("light-change", _nothing, lambda g: g.glLightfv(E.GL_LIGHT1, E.GL_DIFFUSE, (0.5, 0, 0, 1)), True),
    ("lightmodel-same", _nothing, lambda g: g.glLightModelfv(E.GL_LIGHT_MODEL_AMBIENT, (0.2, 0.2, 0.2, 1)), False),
    ("cullface-same", _nothing, lambda g: g.glCullFace(E.GL_BACK), False),
    ("polygonmode-same", _nothing, lambda g: g.glPolygonMode(E.GL_FRONT_AND_BACK, E.GL_FILL), False),
    ("colormask-same", _nothing, lambda g: g.glColorMask(1, 1, 1, 1), False),
    ("depthmask-same", _nothing, lambda g: g.glDepthMask(1), False),
    ("pixelzoom-same", _nothing, lambda g: g.glPixelZoom(1, 1), False),
    ("texgen-mode-same", _nothing, lambda g: g.glTexGeni(E.GL_S, E.GL_TEXTURE_GEN_MODE, E.GL_EYE_LINEAR), False),
    ("enableclientstate", _nothing, lambda g: g.glEnableClientState(E.GL_VERTEX_ARRAY), False),
    ("gentextures", _nothing, lambda g: g.glGenTextures(1), False),
    ("genlists", _nothing, lambda g: g.glGenLists(1), True),
    ("getinteger", _nothing, lambda g: g.glGetIntegerv(E.GL_DEPTH_FUNC), False),
    ("isenabled", _nothing, lambda g: g.glIsEnabled(E.GL_BLEND), False),
    ("getmaterial", _nothing, lambda g: g.glGetMaterialfv(E.GL_FRONT, E.GL_DIFFUSE), True),
    # compared first too (core/vbo_exec.py; the same calls probed through glPopAttrib: tests/test_attrib.py)
    ("linestipple-same", _nothing, lambda g: g.glLineStipple(1, 0xFFFF), False),
    ("linestipple-change", _nothing, lambda g: g.glLineStipple(3, 0xFFFF), True),
    ("blendcolor-same", _nothing, lambda g: g.glBlendColor(0, 0, 0, 0), False),
    ("blendequation-same", _nothing, lambda g: g.glBlendEquation(0x8006), False),
    ("depthrange-same", _nothing, lambda g: g.glDepthRange(0, 1), False),
    ("pointparameter-same", _nothing, lambda g: g.glPointParameterf(0x8128, 1.0), False),
    ("pixeltransfer-same", _nothing, lambda g: g.glPixelTransferf(0x0D14, 1.0), False),
    ("genframebuffers", _nothing, lambda g: g.glGenFramebuffers(1), False),
    ("bindframebuffer-same", _nothing,
     lambda g: g.glBindFramebuffer(E.GL_FRAMEBUFFER, int(np.ravel(g.glGetIntegerv(E.GL_FRAMEBUFFER_BINDING))[0])),
     False),
    ("popclientattrib", lambda g: g.glPushClientAttrib(E.GL_CLIENT_PIXEL_STORE_BIT),
     lambda g: g.glPopClientAttrib(), False),
    ("calllist-empty", lambda g: (g.glNewList(77, E.GL_COMPILE), g.glEndList()), lambda g: g.glCallList(77), False),
]


@pytest.mark.parametrize("setup, call, flushes", [c[1:] for c in _FLUSH_CASES], ids=[c[0] for c in _FLUSH_CASES])
def test_state_call_flush(setup, call, flushes, mesa):
    """Mesa flushes the vbo at a state call only when it changes the state (and is valid), or not at all."""
    def fn(g):
        _float_target(g)
        _coord_texture(g, 0)
        setup(g)
        g.glTexCoord2f(0.1, 0.1)
        g.glRasterPos2i(4, 4)
        g.glTexCoord2f(0.3, 0.6)
        call(g)
        g.glTexCoord2f(0.7, 0.2)
        g.glBitmap(8, 8, 0, 0, 0, 0, _FULL)
        while g.glGetError():
            pass
        return _read(g)

    ours, theirs = _both(fn)
    assert tuple(theirs[4, 4, :2]) == ((19.0, 38.0) if flushes else (44.0, 12.0))
    _same(ours, theirs)


_AFTER_QUAD = ["enable-redundant", "enable-change", "clearcolor-change", "matrixmode-change", "bindtexture-same",
               "texparameter-same", "texparameter-change", "pixelstore-change", "push-popmatrix", "getmaterial"]


@pytest.mark.parametrize("case", [c for c in _FLUSH_CASES if c[0] in _AFTER_QUAD], ids=lambda c: c[0])
def test_state_call_flush_after_a_quad(case, mesa):
    """The same with glEnd's FLUSH_STORED_VERTICES (a held quad without coordinates): X draws it, or the bitmap."""
    _, setup, call, flushes = case

    def fn(g):
        _float_target(g)
        _coord_texture(g, 0)
        setup(g)
        g.glRasterPos2i(4, 4)
        _quad(g, units=())
        g.glTexCoord2f(0.3, 0.6)  # a new attribute: the held quad is drawn, FLUSH_STORED_VERTICES stays
        call(g)
        g.glTexCoord2f(0.7, 0.2)
        g.glBitmap(8, 8, 0, 0, 0, 0, _FULL)
        while g.glGetError():
            pass
        return _read(g)

    ours, theirs = _both(fn)
    assert tuple(theirs[4, 4, :2]) == ((19.0, 38.0) if flushes else (44.0, 12.0))
    _same(ours, theirs)
