"""Framebuffer objects against Mesa llvmpipe (core/fbo_calls.py, core/fbo_objects.py,
reference/window.py, conformance/scenes_fbo.py).

* every scene of conformance/scenes_fbo.py pixel-exact, every query result along the way equal;
* renderbuffer formats: which glRenderbufferStorage accepts, their sizes and statuses;
* texture formats as attachments: the status of each at a colour, depth and stencil point;
* the window's draw / read buffers against a real Mesa default framebuffer (an EGL pbuffer);
* formats that are not modelled raise NotImplementedError when drawn into.
"""
import numpy as np
import pytest

import pygl_soft
from conformance import scenes_fbo as S
from pygl_soft.core import enums as E
from pygl_soft.formats import internal


def _plain(value):
    return S._plain(value)


def _same(steps, size=8):
    """Run ``steps`` on pygl_soft and, replayed, on Mesa; every call's result on each, as tuples."""
    from pygl_soft import GL
    from pygl_soft.reference import fresh_mesa
    from pygl_soft.reference.window import WindowReplay

    ctx = pygl_soft.create_context(size, size)
    ours = [getattr(GL, name)(*args) for name, args in steps]
    log = list(ctx.call_log)
    pygl_soft.make_current(None)
    gl = fresh_mesa(size, size)
    issue = WindowReplay()  # reference/calls.py: PyOpenGL with the raw fallbacks
    theirs = [issue(gl, name, args) for name, args in log]
    norm = lambda values: [None if v is None else _plain(v) for v in values]  # noqa: E731
    return norm(ours), norm(theirs)


@pytest.mark.mesa
@pytest.mark.parametrize("case", S.cases(), ids=lambda c: c.id)
def test_scene_pixel_exact(mesa, case):
    fig = S.run_case(case)
    assert fig.errors[0] == fig.errors[1], str(fig)
    assert fig.exact == fig.pixels, f"{fig}; query mismatches {S.MISMATCHES.get(case.id)}"


_RB_PNAMES = (E.GL_RENDERBUFFER_INTERNAL_FORMAT, E.GL_RENDERBUFFER_WIDTH, E.GL_RENDERBUFFER_RED_SIZE,
              E.GL_RENDERBUFFER_GREEN_SIZE, E.GL_RENDERBUFFER_BLUE_SIZE, E.GL_RENDERBUFFER_ALPHA_SIZE,
              E.GL_RENDERBUFFER_DEPTH_SIZE, E.GL_RENDERBUFFER_STENCIL_SIZE)
_FB_PNAMES = (E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, E.GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE,
              E.GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE, E.GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE,
              E.GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, E.GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE,
              E.GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING)


def _point(fmt_enum):
    base = internal.INTERNAL_FORMATS.get(fmt_enum)
    return {E.GL_DEPTH_COMPONENT: E.GL_DEPTH_ATTACHMENT, E.GL_DEPTH_STENCIL: E.GL_DEPTH_ATTACHMENT,
            E.GL_STENCIL_INDEX: E.GL_STENCIL_ATTACHMENT}.get(base, E.GL_COLOR_ATTACHMENT0)


@pytest.mark.mesa
def test_renderbuffer_formats(mesa):
    """glRenderbufferStorage for every internal format (and a few bad ones): error, sizes, status."""
    formats = sorted(internal.INTERNAL_FORMATS) + [1, 2, 3, 4, 0x1234, E.GL_COMPRESSED_RGBA]
    steps = [("glGenFramebuffers", (1,)), ("glBindFramebuffer", (E.GL_FRAMEBUFFER, 1)),
             ("glGenRenderbuffers", (1,)), ("glBindRenderbuffer", (E.GL_RENDERBUFFER, 1))]
    for f in formats:
        point = _point(f)
        steps += [("glRenderbufferStorage", (E.GL_RENDERBUFFER, f, 3, 5)), ("glGetError", ())]
        steps += [("glGetRenderbufferParameteriv", (E.GL_RENDERBUFFER, p)) for p in _RB_PNAMES]
        steps += [("glFramebufferRenderbuffer", (E.GL_FRAMEBUFFER, point, E.GL_RENDERBUFFER, 1)),
                  ("glCheckFramebufferStatus", (E.GL_FRAMEBUFFER,))]
        steps += [("glGetFramebufferAttachmentParameteriv", (E.GL_FRAMEBUFFER, point, p)) for p in _FB_PNAMES]
        steps += [("glGetError", ()), ("glFramebufferRenderbuffer", (E.GL_FRAMEBUFFER, point, E.GL_RENDERBUFFER, 0))]
    ours, theirs = _same(steps)
    bad = [(steps[i], a, b) for i, (a, b) in enumerate(zip(ours, theirs)) if a != b]
    assert not bad, bad[:10]


@pytest.mark.mesa
def test_texture_attachment_formats(mesa):
    """Every texture internal format attached at a colour, the depth and the stencil point: the status."""
    steps = [("glGenFramebuffers", (1,)), ("glBindFramebuffer", (E.GL_FRAMEBUFFER, 1))]
    for i, f in enumerate(sorted(internal.INTERNAL_FORMATS)):
        base = internal.INTERNAL_FORMATS[f]
        fmt, typ = {E.GL_DEPTH_COMPONENT: (E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT),
                    E.GL_DEPTH_STENCIL: (E.GL_DEPTH_STENCIL, E.GL_UNSIGNED_INT_24_8),
                    E.GL_STENCIL_INDEX: (E.GL_STENCIL_INDEX, E.GL_UNSIGNED_BYTE)}.get(base, (E.GL_RGBA, E.GL_FLOAT))
        if internal.is_integer_internal(f):
            fmt = E.GL_RGBA_INTEGER
            typ = E.GL_INT
        name = 10 + i
        steps += [("glBindTexture", (E.GL_TEXTURE_2D, name)),
                  ("glTexImage2D", (E.GL_TEXTURE_2D, 0, f, 4, 4, 0, fmt, typ, None)), ("glGetError", ())]
        for point in (E.GL_COLOR_ATTACHMENT1, E.GL_DEPTH_ATTACHMENT, E.GL_STENCIL_ATTACHMENT):
            steps += [("glFramebufferTexture2D", (E.GL_FRAMEBUFFER, point, E.GL_TEXTURE_2D, name, 0)),
                      ("glCheckFramebufferStatus", (E.GL_FRAMEBUFFER,)),
                      ("glGetFramebufferAttachmentParameteriv",
                       (E.GL_FRAMEBUFFER, point, E.GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE)),
                      ("glGetFramebufferAttachmentParameteriv",
                       (E.GL_FRAMEBUFFER, point, E.GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING)),
                      ("glGetError", ()),
                      ("glFramebufferTexture2D", (E.GL_FRAMEBUFFER, point, E.GL_TEXTURE_2D, 0, 0))]
    ours, theirs = _same(steps)
    bad = [(steps[i], a, b) for i, (a, b) in enumerate(zip(ours, theirs)) if a != b]
    assert not bad, bad[:10]


@pytest.mark.mesa
def test_initial_state_and_limits(mesa):
    gets = [E.GL_FRAMEBUFFER_BINDING, E.GL_READ_FRAMEBUFFER_BINDING, E.GL_RENDERBUFFER_BINDING,
            E.GL_MAX_COLOR_ATTACHMENTS, E.GL_MAX_DRAW_BUFFERS, E.GL_MAX_RENDERBUFFER_SIZE]
    steps = [(q, (p,)) for p in gets for q in ("glGetIntegerv", "glGetBooleanv", "glGetFloatv")]
    steps += [("glGenFramebuffers", (3,)), ("glGenRenderbuffers", (2,)), ("glIsFramebuffer", (1,)),
              ("glBindFramebuffer", (E.GL_DRAW_FRAMEBUFFER, 2)), ("glIsFramebuffer", (2,)),
              ("glGetIntegerv", (E.GL_FRAMEBUFFER_BINDING,)), ("glGetIntegerv", (E.GL_READ_FRAMEBUFFER_BINDING,)),
              ("glGetIntegerv", (E.GL_DRAW_BUFFER,)), ("glGetIntegerv", (E.GL_READ_BUFFER,)),
              ("glGetIntegerv", (E.GL_DRAW_BUFFER0,)), ("glGetIntegerv", (E.GL_DRAW_BUFFER0 + 1,)),
              ("glBindFramebuffer", (E.GL_READ_FRAMEBUFFER, 3)), ("glGetIntegerv", (E.GL_READ_FRAMEBUFFER_BINDING,)),
              ("glGetIntegerv", (E.GL_READ_BUFFER,)), ("glCheckFramebufferStatus", (E.GL_READ_FRAMEBUFFER,)),
              ("glBindFramebuffer", (0x1234, 1)), ("glGetError", ()),
              ("glBindFramebuffer", (E.GL_FRAMEBUFFER, 0)), ("glGetIntegerv", (E.GL_FRAMEBUFFER_BINDING,)),
              ("glGetIntegerv", (E.GL_READ_FRAMEBUFFER_BINDING,)), ("glGetIntegerv", (E.GL_DRAW_BUFFER,)),
              ("glBindRenderbuffer", (E.GL_RENDERBUFFER, 7)), ("glIsRenderbuffer", (7,)),
              ("glGetIntegerv", (E.GL_RENDERBUFFER_BINDING,)), ("glGetRenderbufferParameteriv",
                                                                (E.GL_RENDERBUFFER, E.GL_RENDERBUFFER_INTERNAL_FORMAT)),
              ("glGetError", ())]
    ours, theirs = _same(steps)
    assert ours == theirs


_VISUAL = [E.GL_RED_BITS, E.GL_GREEN_BITS, E.GL_BLUE_BITS, E.GL_ALPHA_BITS, E.GL_DEPTH_BITS, E.GL_STENCIL_BITS,
           E.GL_DOUBLEBUFFER, E.GL_STEREO, E.GL_SAMPLES, E.GL_SAMPLE_BUFFERS]


@pytest.mark.mesa
def test_visual_bits(mesa):
    """GL_RED_BITS .. GL_STENCIL_BITS of the window and of framebuffer objects of several formats."""
    steps = [("glGetIntegerv", (p,)) for p in _VISUAL]
    configs = [((E.GL_COLOR_ATTACHMENT0, E.GL_RGBA8), (E.GL_DEPTH_STENCIL_ATTACHMENT, E.GL_DEPTH24_STENCIL8)),
               ((E.GL_COLOR_ATTACHMENT2, E.GL_RGB565), (E.GL_DEPTH_ATTACHMENT, E.GL_DEPTH_COMPONENT16)),
               ((E.GL_COLOR_ATTACHMENT0, E.GL_LUMINANCE8_ALPHA8), (E.GL_COLOR_ATTACHMENT1, E.GL_RGBA16F)),
               ((E.GL_DEPTH_ATTACHMENT, E.GL_DEPTH_COMPONENT32F),),
               ((E.GL_STENCIL_ATTACHMENT, E.GL_STENCIL_INDEX8), (E.GL_COLOR_ATTACHMENT5, E.GL_R11F_G11F_B10F))]
    name = 1
    for k, config in enumerate(configs):
        steps += [("glBindFramebuffer", (E.GL_FRAMEBUFFER, 1 + k))]
        for point, fmt in config:
            steps += [("glBindRenderbuffer", (E.GL_RENDERBUFFER, name)),
                      ("glRenderbufferStorage", (E.GL_RENDERBUFFER, fmt, 4, 4)),
                      ("glFramebufferRenderbuffer", (E.GL_FRAMEBUFFER, point, E.GL_RENDERBUFFER, name))]
            name += 1
        steps += [("glCheckFramebufferStatus", (E.GL_FRAMEBUFFER,))]
        steps += [("glGetIntegerv", (p,)) for p in _VISUAL] + [("glGetError", ())]
    steps += [("glBindFramebuffer", (E.GL_FRAMEBUFFER, 0))] + [("glGetIntegerv", (p,)) for p in _VISUAL]
    ours, theirs = _same(steps)
    bad = [(steps[i], a, b) for i, (a, b) in enumerate(zip(ours, theirs)) if a != b]
    assert not bad, bad[:10]


def _pbuffer_window(width=8, height=8):
    """A fresh llvmpipe context on a real EGL pbuffer (default framebuffer), made current."""
    from pygl_soft.reference.egl import EGLContext

    return EGLContext(width, height)


@pytest.mark.mesa
def test_window_buffers_match_a_real_default_framebuffer(mesa):
    """pygl_soft's window takes glDrawBuffer / glReadBuffer as Mesa's single-buffered EGL pbuffer does."""
    from pygl_soft.reference import open_mesa

    bufs = [E.GL_NONE, E.GL_FRONT, E.GL_BACK, E.GL_LEFT, E.GL_RIGHT, E.GL_FRONT_LEFT, E.GL_FRONT_RIGHT,
            E.GL_BACK_LEFT, E.GL_BACK_RIGHT, E.GL_FRONT_AND_BACK, E.GL_AUX0, E.GL_AUX3, E.GL_COLOR_ATTACHMENT0,
            E.GL_COLOR_ATTACHMENT0 + 9, E.GL_COLOR_ATTACHMENT0 + 31, E.GL_COLOR_ATTACHMENT0 + 32, 0x1234, E.GL_DEPTH]

    def run(gl):
        out = [int(gl.glGetIntegerv(E.GL_DRAW_BUFFER)), int(gl.glGetIntegerv(E.GL_READ_BUFFER)),
               int(gl.glGetIntegerv(E.GL_FRAMEBUFFER_BINDING)), int(gl.glCheckFramebufferStatus(E.GL_FRAMEBUFFER))]
        out += [int(gl.glGetIntegerv(p)) for p in _VISUAL]
        for b in bufs:
            gl.glDrawBuffer(b)
            out.append((int(gl.glGetError()), int(gl.glGetIntegerv(E.GL_DRAW_BUFFER))))
            gl.glReadBuffer(b)
            out.append((int(gl.glGetError()), int(gl.glGetIntegerv(E.GL_READ_BUFFER))))
        # front and back are one buffer; GL_NONE draws nothing and cannot be read
        gl.glDrawBuffer(E.GL_BACK)
        gl.glReadBuffer(E.GL_FRONT)
        gl.glClearColor(0.2, 0.4, 0.6, 0.8)
        gl.glClear(E.GL_COLOR_BUFFER_BIT)
        out.append(bytes(gl.glReadPixels(0, 0, 2, 2, E.GL_RGBA, E.GL_UNSIGNED_BYTE)))
        gl.glDrawBuffer(E.GL_NONE)
        gl.glClearColor(1.0, 0.0, 0.0, 1.0)
        gl.glClear(E.GL_COLOR_BUFFER_BIT)
        gl.glReadBuffer(E.GL_BACK)
        out.append(bytes(gl.glReadPixels(0, 0, 2, 2, E.GL_RGBA, E.GL_UNSIGNED_BYTE)))
        gl.glReadBuffer(E.GL_NONE)
        gl.glReadPixels(0, 0, 1, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE)
        out.append(int(gl.glGetError()))
        out.append([int(gl.glGetFramebufferAttachmentParameteriv(E.GL_FRAMEBUFFER, att, p))
                    for att in (E.GL_BACK_LEFT, E.GL_DEPTH, E.GL_STENCIL)
                    for p in (E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, E.GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE,
                              E.GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, E.GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE)])
        gl.glGetFramebufferAttachmentParameteriv(E.GL_FRAMEBUFFER, E.GL_BACK, E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME)
        out.append(int(gl.glGetError()))
        gl.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_RENDERBUFFER, 0)
        out.append(int(gl.glGetError()))
        return out

    pygl_soft.create_context(8, 8)
    from pygl_soft import GL

    ours = run(GL)
    pygl_soft.make_current(None)
    egl = _pbuffer_window()
    try:
        theirs = run(mesa)
    finally:
        egl.release()
        open_mesa()
    assert ours == theirs


def _fbo_with(g, internalformat, point=E.GL_COLOR_ATTACHMENT0, texture=True):
    if texture:
        t = g.glGenTextures(1)
        g.glBindTexture(E.GL_TEXTURE_2D, t)
        fmt, typ = ((E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT) if point == E.GL_DEPTH_ATTACHMENT
                    else (E.GL_RGBA_INTEGER if internal.is_integer_internal(internalformat) else E.GL_RGBA,
                          E.GL_UNSIGNED_BYTE))
        g.glTexImage2D(E.GL_TEXTURE_2D, 0, internalformat, 8, 8, 0, fmt, typ, None)
    f = g.glGenFramebuffers(1)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, f)
    if texture:
        g.glFramebufferTexture2D(E.GL_FRAMEBUFFER, point, E.GL_TEXTURE_2D, t, 0)
    else:
        rb = g.glGenRenderbuffers(1)
        g.glBindRenderbuffer(E.GL_RENDERBUFFER, rb)
        g.glRenderbufferStorage(E.GL_RENDERBUFFER, internalformat, 8, 8)
        g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, point, E.GL_RENDERBUFFER, rb)
    if point != E.GL_COLOR_ATTACHMENT0:
        c = g.glGenRenderbuffers(1)
        g.glBindRenderbuffer(E.GL_RENDERBUFFER, c)
        g.glRenderbufferStorage(E.GL_RENDERBUFFER, E.GL_RGBA8, 8, 8)
        g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_RENDERBUFFER, c)
    assert g.glCheckFramebufferStatus(E.GL_FRAMEBUFFER) == E.GL_FRAMEBUFFER_COMPLETE


@pytest.mark.parametrize("fmt", [E.GL_RGBA8UI, E.GL_RGBA8_SNORM, E.GL_RGB16, E.GL_RG16,
                                 E.GL_RGBA16_SNORM])  # (float, 565/4444/5551, 10_10_10_2, RGBA16: modelled now)
def test_unmodelled_colour_formats_raise(soft, fmt):
    _fbo_with(soft, fmt)
    with pytest.raises(NotImplementedError, match="not modelled"):
        soft.glClear(E.GL_COLOR_BUFFER_BIT)


@pytest.mark.parametrize("fmt", [E.GL_DEPTH_COMPONENT16, E.GL_DEPTH_COMPONENT32, E.GL_DEPTH_COMPONENT32F])
def test_other_depth_formats_draw(soft, fmt):
    """Z16, Z32 and Z32F are modelled now (tests/test_pipeline_fbo_formats.py compares them with Mesa)."""
    _fbo_with(soft, fmt, E.GL_DEPTH_ATTACHMENT, texture=False)
    soft.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)
    soft.glEnable(E.GL_DEPTH_TEST)
    soft.glBegin(E.GL_TRIANGLES)
    soft.glVertex2f(-1, -1)
    soft.glVertex2f(1, -1)
    soft.glVertex2f(0, 1)
    soft.glEnd()
    assert soft.glGetError() == E.GL_NO_ERROR


def test_texture_image_is_the_source_of_truth(soft):
    """glTexSubImage2D into an attached texture shows in the framebuffer's next read."""
    t = soft.glGenTextures(1)
    soft.glBindTexture(E.GL_TEXTURE_2D, t)
    soft.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 4, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, None)
    f = soft.glGenFramebuffers(1)
    soft.glBindFramebuffer(E.GL_FRAMEBUFFER, f)
    soft.glFramebufferTexture2D(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_TEXTURE_2D, t, 0)
    soft.glClearColor(1.0, 0.0, 0.0, 1.0)
    soft.glClear(E.GL_COLOR_BUFFER_BIT)
    assert bytes(soft.glReadPixels(0, 0, 1, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE)) == b"\xff\x00\x00\xff"
    soft.glTexSubImage2D(E.GL_TEXTURE_2D, 0, 0, 0, 1, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE,
                         np.array([1, 2, 3, 4], np.uint8))
    assert bytes(soft.glReadPixels(0, 0, 2, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE)) == b"\x01\x02\x03\x04\xff\x00\x00\xff"
    got = np.frombuffer(bytes(soft.glGetTexImage(E.GL_TEXTURE_2D, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE)), np.uint8)
    assert got[4:8].tolist() == [255, 0, 0, 255]
    # a new image of another size: the framebuffer follows it
    soft.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 2, 3, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, None)
    from pygl_soft.core.entry import current_context

    ctx = current_context()
    assert (ctx.width, ctx.height) == (2, 3)


def test_srgb_encoding_not_modelled(soft):
    """sRGB attachments are exact while GL_FRAMEBUFFER_SRGB is off; with it on a draw raises."""
    _fbo_with(soft, E.GL_SRGB8_ALPHA8)
    soft.glClear(E.GL_COLOR_BUFFER_BIT)
    soft.glEnable(E.GL_FRAMEBUFFER_SRGB)
    with pytest.raises(NotImplementedError, match="GL_FRAMEBUFFER_SRGB"):
        soft.glClear(E.GL_COLOR_BUFFER_BIT)


def test_no_depth_buffer_means_no_depth_test(soft):
    """Without depth / stencil attachments the tests pass everything (st_atom_depth: depthBits 0)."""
    _fbo_with(soft, E.GL_RGBA8)
    soft.glEnable(E.GL_DEPTH_TEST)
    soft.glDepthFunc(E.GL_NEVER)
    soft.glEnable(E.GL_STENCIL_TEST)
    soft.glStencilFunc(E.GL_NEVER, 0, 0xFF)
    soft.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT | E.GL_STENCIL_BUFFER_BIT)
    soft.glColor4f(1.0, 0.5, 0.25, 1.0)
    soft.glBegin(E.GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        soft.glVertex2f(x, y)
    soft.glEnd()
    px = np.frombuffer(bytes(soft.glReadPixels(0, 0, 8, 8, E.GL_RGBA, E.GL_UNSIGNED_BYTE)), np.uint8).reshape(-1, 4)
    assert (px == (255, 128, 64, 255)).all()
    assert soft.glGetError() == E.GL_NO_ERROR
