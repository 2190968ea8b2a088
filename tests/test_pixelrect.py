"""glRasterPos / glWindowPos, glBitmap, glDrawPixels, glCopyPixels, glPixelZoom and glPixelTransfer
against Mesa llvmpipe: exact images, state queries and errors (pipeline/pixelrect.py, core/rasterpos_calls.py,
core/pixeltransfer.py)."""
import numpy as np
import pytest

import pygl_soft
from pygl_soft.core import enums as E
from conformance import scenes_pixels as S
from pygl_soft.reference import on_both


# ----------------------------------------------------------------------------------------------
# images: every scene of conformance/scenes_pixels.py, on a framebuffer object and on a flipped window

@pytest.mark.parametrize("case", S.cases(), ids=lambda c: c.id)
def test_scene_exact(case, mesa):
    fig = S.run_case(case)
    assert fig.exact == fig.pixels, fig
    assert fig.errors == (0, 0), fig


def test_scenes_cover_the_brief():
    names = {c.name for c in S.cases()}
    assert len(names) >= 25
    assert {c.window for c in S.cases()} == {False, True}


# ----------------------------------------------------------------------------------------------
# queries: the same calls on pygl_soft and on a fresh Mesa context

_W = 32


def _both(fn):
    """``fn(g)`` on pygl_soft and on a fresh Mesa context; returns (ours, theirs)."""
    return on_both(fn, _W)


def _getf(g, pname):
    try:
        return np.asarray(g.glGetFloatv(pname), np.float64).reshape(-1).tolist()
    except KeyError:  # PyOpenGL does not size GL_CURRENT_RASTER_SECONDARY_COLOR: pass an output array
        out = np.zeros(4, np.float32)
        g.glGetFloatv(pname, out)
        return out.astype(np.float64).tolist()


def _raster_state(g):
    out = [_getf(g, p) for p in (E.GL_CURRENT_RASTER_POSITION, E.GL_CURRENT_RASTER_COLOR, E.GL_CURRENT_RASTER_SECONDARY_COLOR,
                     E.GL_CURRENT_RASTER_TEXTURE_COORDS, E.GL_CURRENT_RASTER_DISTANCE, E.GL_CURRENT_RASTER_INDEX)]
    out.append(bool(g.glGetBooleanv(E.GL_CURRENT_RASTER_POSITION_VALID)))
    out.append(np.asarray(g.glGetIntegerv(E.GL_CURRENT_RASTER_POSITION)).reshape(-1).tolist())
    out.append(np.asarray(g.glGetIntegerv(E.GL_CURRENT_RASTER_COLOR)).reshape(-1).tolist())
    out.append(int(g.glGetError()))
    return out


def _assert_same(ours, theirs):
    for a, b in zip(ours, theirs):
        if isinstance(a, list):
            assert np.array_equal(np.asarray(a), np.asarray(b), equal_nan=True), (ours, theirs)
        else:
            assert a == b, (ours, theirs)


def test_initial_raster_state(mesa):
    _assert_same(*_both(_raster_state))


@pytest.mark.parametrize("variant", range(6))
def test_raster_position_transform(variant, mesa):
    def fn(g):
        g.glMatrixMode(E.GL_PROJECTION)
        if variant % 2:
            g.glFrustum(-1.1, 0.9, -0.8, 1.3, 1.0, 30.0)
        else:
            g.glOrtho(-3.0, 5.0, -2.0, 7.0, -4.0, 9.0)
        g.glMatrixMode(E.GL_MODELVIEW)
        g.glTranslatef(0.3, -0.7, -5.0)
        g.glRotatef(17.0 * variant, 0.2, 0.9, 0.1)
        g.glScalef(1.1, 0.9, 1.3)
        g.glViewport(3, -2, 29, 23)
        g.glDepthRange(0.2, 0.9)
        g.glColor4f(1.5, -0.25, 0.3, 0.7)  # raster colours keep them unclamped
        g.glSecondaryColor3f(0.25, 2.0, -1.0)
        g.glTexCoord4f(0.1, 0.2, 0.3, 0.9)
        g.glMatrixMode(E.GL_TEXTURE)
        g.glRotatef(33.0, 0.0, 0.0, 1.0)
        g.glMatrixMode(E.GL_MODELVIEW)
        out = []
        for p in ((0.1, 0.2, 0.3), (1.7, -1.3, 0.9), (-2.5, 0.4, -1.1), (0.0, 0.0, 20.0)):
            g.glRasterPos3f(*p)
            out += _raster_state(g)
        g.glRasterPos4d(0.5, 0.25, 0.125, 1.5)
        out += _raster_state(g)
        g.glRasterPos2sv(np.array([1, -1], np.int16))
        out += _raster_state(g)
        return out
    _assert_same(*_both(fn))


def test_raster_position_texgen_fog_and_clamp(mesa):
    def fn(g):
        g.glMatrixMode(E.GL_PROJECTION)
        g.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0)
        g.glMatrixMode(E.GL_MODELVIEW)
        g.glTranslatef(0.2, 0.1, -4.0)
        g.glTexGeni(E.GL_S, E.GL_TEXTURE_GEN_MODE, E.GL_OBJECT_LINEAR)
        g.glTexGenfv(E.GL_S, E.GL_OBJECT_PLANE, (0.5, 0.25, 0.0, 0.1))
        g.glTexGeni(E.GL_T, E.GL_TEXTURE_GEN_MODE, E.GL_EYE_LINEAR)
        g.glTexGenfv(E.GL_T, E.GL_EYE_PLANE, (0.0, 1.0, 0.5, 0.2))
        g.glEnable(E.GL_TEXTURE_GEN_S)
        g.glEnable(E.GL_TEXTURE_GEN_T)
        g.glRasterPos3f(0.3, -0.4, 0.5)
        out = _raster_state(g)
        g.glFogi(E.GL_FOG_COORD_SRC, E.GL_FOG_COORD)
        g.glFogCoordf(2.5)
        g.glRasterPos3f(0.3, -0.4, 0.5)
        out += _raster_state(g)
        g.glWindowPos3f(4.5, 7.25, 0.5)
        out += _raster_state(g)
        g.glFogi(E.GL_FOG_COORD_SRC, E.GL_FRAGMENT_DEPTH)
        g.glWindowPos2i(-3, 40)
        out += _raster_state(g)
        # GL_DEPTH_CLAMP: no near/far clipping; Mesa clamps RasterPos[3] (w) to the depth range
        g.glEnable(E.GL_DEPTH_CLAMP)
        g.glRasterPos3f(0.0, 0.0, 4.0)  # in front of the near plane
        out += _raster_state(g)
        g.glRasterPos3f(0.0, 0.0, -30.0)  # beyond the far plane
        out += _raster_state(g)
        g.glDisable(E.GL_DEPTH_CLAMP)
        g.glRasterPos3f(0.0, 0.0, 4.0)
        out += _raster_state(g)
        g.glActiveTexture(E.GL_TEXTURE5)
        g.glTexCoord2f(0.7, 0.8)
        out.append(np.asarray(g.glGetFloatv(E.GL_CURRENT_RASTER_TEXTURE_COORDS)).tolist())
        g.glActiveTexture(E.GL_TEXTURE0)
        return out
    _assert_same(*_both(fn))


def _lit_setup(g, variant):
    g.glMatrixMode(E.GL_PROJECTION)
    g.glOrtho(-2, 2, -2, 2, -5, 5)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glRotatef(20, 0.3, 1, 0.1)
    if variant >= 3:
        g.glScalef(1.2, 0.8, 1.0)  # not length preserving: eye coordinates
    g.glEnable(E.GL_LIGHTING)
    g.glEnable(E.GL_LIGHT0)
    g.glEnable(E.GL_LIGHT1)
    g.glLightfv(E.GL_LIGHT0, E.GL_POSITION, (0.3, 0.5, 1.0, 0.0 if variant % 2 == 0 else 1.0))
    g.glLightfv(E.GL_LIGHT0, E.GL_DIFFUSE, (0.8, 0.7, 0.6, 1.0))
    g.glLightfv(E.GL_LIGHT0, E.GL_AMBIENT, (0.1, 0.2, 0.05, 1.0))
    g.glLightfv(E.GL_LIGHT1, E.GL_POSITION, (-1.0, 0.5, 2.0, 1.0))
    g.glLightfv(E.GL_LIGHT1, E.GL_DIFFUSE, (0.3, 0.3, 0.9, 1.0))
    g.glLightf(E.GL_LIGHT1, E.GL_LINEAR_ATTENUATION, 0.3)
    if variant == 2:
        g.glLightf(E.GL_LIGHT1, E.GL_SPOT_CUTOFF, 40.0)
        g.glLightf(E.GL_LIGHT1, E.GL_SPOT_EXPONENT, 3.0)
        g.glLightModeli(E.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    if variant == 4:
        g.glLightModeli(E.GL_LIGHT_MODEL_COLOR_CONTROL, E.GL_SEPARATE_SPECULAR_COLOR)
        g.glEnable(E.GL_COLOR_MATERIAL)
    g.glMaterialfv(E.GL_FRONT_AND_BACK, E.GL_DIFFUSE, (0.9, 0.5, 0.3, 0.8))
    g.glMaterialfv(E.GL_FRONT_AND_BACK, E.GL_SPECULAR, (0.9, 0.9, 0.9, 1.0))
    g.glMaterialfv(E.GL_FRONT_AND_BACK, E.GL_EMISSION, (0.05, 0.0, 0.1, 1.0))
    g.glMaterialfv(E.GL_FRONT_AND_BACK, E.GL_SHININESS, (20.0,))


@pytest.mark.parametrize("variant", range(5))
def test_lit_raster_position(variant, mesa):
    """``shade_rastpos``: directional, positional, spot + local viewer, eye space, separate specular with
    GL_COLOR_MATERIAL (the sweep behind it: 750 of 750 raster colours bit-exact)."""
    rng = np.random.default_rng(variant)
    points = [(rng.normal(size=3).astype(np.float32), rng.uniform(-1, 1, 3).astype(np.float32),
               rng.uniform(0, 1, 4).astype(np.float32)) for _ in range(24)]

    def fn(g):
        _lit_setup(g, variant)
        out = []
        for n, p, c in points:
            g.glColor4f(*c)
            g.glNormal3f(*n)
            g.glRasterPos3f(*p)
            out += [_getf(g, E.GL_CURRENT_RASTER_COLOR), _getf(g, E.GL_CURRENT_RASTER_SECONDARY_COLOR)]
        return out
    _assert_same(*_both(fn))


def test_window_pos_forms(mesa):
    def fn(g):
        g.glDepthRange(0.75, 0.25)
        g.glColor4f(2.0, -1.0, 0.5, 0.25)
        out = []
        for name, args in (("glWindowPos2i", (3, 4)), ("glWindowPos2s", (-5, 6)), ("glWindowPos2f", (1.5, 2.25)),
                           ("glWindowPos2d", (7.125, -8.5)), ("glWindowPos3i", (1, 2, 3)),
                           ("glWindowPos3f", (1.0, 2.0, -0.5)), ("glWindowPos3d", (1.0, 2.0, 0.3)),
                           ("glWindowPos3s", (9, 8, 0)), ("glWindowPos2iv", (np.array([5, 6], np.int32),)),
                           ("glWindowPos3fv", (np.array([1.5, 2.5, 0.75], np.float32),)),
                           ("glWindowPos3dv", (np.array([1.5, 2.5, 0.1]),)),
                           ("glWindowPos2sv", (np.array([7, 7], np.int16),)),
                           ("glRasterPos2fv", (np.array([0.5, 0.5], np.float32),)),
                           ("glRasterPos3iv", (np.array([0, 0, 0], np.int32),)),
                           ("glRasterPos4sv", (np.array([1, 0, 0, 2], np.int16),)),
                           ("glRasterPos4fv", (np.array([0.1, 0.2, 0.3, 1.0], np.float32),))):
            getattr(g, name)(*args)
            out += _raster_state(g)
        return out
    _assert_same(*_both(fn))


def test_bitmap_moves_and_invalid_position(mesa):
    def fn(g):
        g.glMatrixMode(E.GL_PROJECTION)
        g.glOrtho(0, _W, 0, _W, -1, 1)
        g.glMatrixMode(E.GL_MODELVIEW)
        g.glRasterPos2f(3.25, 4.5)
        g.glBitmap(0, 0, 0.0, 0.0, 2.5, -1.75, None)
        out = _raster_state(g)
        g.glBitmap(8, 1, 0.0, 0.0, 1e6, 3.0, bytes([0xFF]))
        out += _raster_state(g)
        g.glRasterPos2f(-1.0, 4.0)  # invalid: the move does nothing
        g.glBitmap(0, 0, 0.0, 0.0, 5.0, 5.0, None)
        out += _raster_state(g)
        return out
    _assert_same(*_both(fn))


def test_pixel_state_queries(mesa):
    def fn(g):
        out = []
        g.glPixelZoom(-2.5, 0.125)
        for p, v in ((E.GL_RED_SCALE, 0.5), (E.GL_GREEN_BIAS, -0.25), (E.GL_DEPTH_SCALE, 3.0),
                     (E.GL_ALPHA_BIAS, 1e-3), (E.GL_BLUE_SCALE, -1.0)):
            g.glPixelTransferf(p, v)
        g.glPixelTransferi(E.GL_DEPTH_BIAS, 2)
        for p in (E.GL_ZOOM_X, E.GL_ZOOM_Y, E.GL_RED_SCALE, E.GL_GREEN_BIAS, E.GL_DEPTH_SCALE, E.GL_ALPHA_BIAS,
                  E.GL_BLUE_SCALE, E.GL_DEPTH_BIAS, E.GL_RED_BIAS, E.GL_MAP_COLOR, E.GL_INDEX_SHIFT):
            out.append(float(g.glGetFloatv(p)))
            out.append(int(g.glGetIntegerv(p)))
        out.append(int(g.glGetError()))
        return out
    ours, theirs = _both(fn)
    assert ours == theirs


# ----------------------------------------------------------------------------------------------
# errors and their order

def _call(g, name, args):
    from pygl_soft import GL

    if name == "glDrawPixels" and g is not GL:  # PyOpenGL's wrapper refuses unknown types itself
        from OpenGL.raw.GL.VERSION.GL_1_0 import glDrawPixels as raw

        return raw(*args[:4], np.ascontiguousarray(args[4]).tobytes())
    return getattr(g, name)(*args)


def _errors(calls):
    def fn(g):
        out = []
        for name, *args in calls:
            _call(g, name, args)
            out.append(int(g.glGetError()))
        return out
    return fn


def test_errors(mesa):
    px = np.zeros(64, np.uint8)
    calls = [
        ("glBitmap", -1, 2, 0.0, 0.0, 0.0, 0.0, px),
        ("glBitmap", 2, -1, 0.0, 0.0, 0.0, 0.0, px),
        ("glDrawPixels", -1, 2, E.GL_RGBA, E.GL_UNSIGNED_BYTE, px),
        ("glDrawPixels", -1, 2, 0x1234, E.GL_UNSIGNED_BYTE, px),  # the size first
        ("glDrawPixels", 2, 2, 0x1234, E.GL_UNSIGNED_BYTE, px),
        ("glDrawPixels", 2, 2, E.GL_RGBA, 0x1234, px),
        ("glDrawPixels", 2, 2, E.GL_RGBA_INTEGER, E.GL_UNSIGNED_BYTE, px),
        ("glDrawPixels", 2, 2, E.GL_RGBA_INTEGER, 0x1234, px),  # integer before the type
        ("glDrawPixels", 0, 2, E.GL_COLOR_INDEX, E.GL_UNSIGNED_BYTE, px),  # no error: the maps have size 1
        ("glDrawPixels", 2, 2, E.GL_RGB, E.GL_UNSIGNED_SHORT_4_4_4_4, px),
        ("glDrawPixels", 2, 2, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_INT_24_8, px),
        ("glDrawPixels", 0, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, px),
        ("glCopyPixels", 0, 0, -1, 1, E.GL_COLOR),
        ("glCopyPixels", 0, 0, -1, 1, 0x1234),  # the size first
        ("glCopyPixels", 0, 0, 1, 1, 0x1234),
        ("glCopyPixels", 0, 0, 0, 1, 0x886E),  # GL_DEPTH_STENCIL_TO_RGBA_NV: llvmpipe has NV_copy_depth_to_color
        ("glCopyPixels", 0, 0, 0, 1, 0x8870),
        ("glCopyPixels", 0, 0, 0, 0, E.GL_COLOR),
        ("glPixelTransferf", 0x1234, 1.0),
        ("glPixelTransferi", E.GL_PACK_ALIGNMENT, 1),
    ]
    ours, theirs = _both(_errors(calls))
    assert ours == theirs


def test_errors_inside_begin_end(mesa):
    def fn(g):
        g.glBegin(E.GL_POINTS)
        g.glRasterPos2i(1, 1)
        g.glWindowPos2i(1, 1)
        g.glBitmap(0, 0, 0, 0, 1, 1, None)
        g.glPixelZoom(2.0, 2.0)
        g.glEnd()
        return [int(g.glGetError()), float(g.glGetFloatv(E.GL_ZOOM_X)),
                np.asarray(g.glGetFloatv(E.GL_CURRENT_RASTER_POSITION)).tolist()]
    ours, theirs = _both(fn)
    assert ours == theirs


def test_raster_texcoords_past_coord_units(mesa):
    def fn(g):
        g.glActiveTexture(E.GL_TEXTURE0 + 8)
        out = [int(g.glGetError())]
        try:
            g.glGetFloatv(E.GL_CURRENT_RASTER_TEXTURE_COORDS)
        except Exception:  # PyOpenGL may refuse to size the output
            pass
        out.append(int(g.glGetError()))
        g.glActiveTexture(E.GL_TEXTURE0)
        return out
    ours, theirs = _both(fn)
    assert ours == theirs == [0, E.GL_INVALID_OPERATION]


# ----------------------------------------------------------------------------------------------
# what is not modelled says so

def test_not_modelled_raise():
    from pygl_soft import GL as g

    pygl_soft.create_context(16, 16)
    try:
        g.glTexGeni(E.GL_S, E.GL_TEXTURE_GEN_MODE, E.GL_SPHERE_MAP)
        g.glEnable(E.GL_TEXTURE_GEN_S)
        with pytest.raises(NotImplementedError, match="texgen"):
            g.glRasterPos2i(0, 0)
        g.glDisable(E.GL_TEXTURE_GEN_S)
        tex = g.glGenTextures(1)
        g.glBindTexture(E.GL_TEXTURE_2D, tex)
        g.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 1, 1, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, bytes(4))
        g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST)
        # texturing and colour sum are modelled (tests/test_pixelrect_textured.py); logic ops are not
        g.glEnable(E.GL_COLOR_LOGIC_OP)
        with pytest.raises(NotImplementedError, match="GL_COLOR_LOGIC_OP"):
            g.glBitmap(1, 1, 0, 0, 0, 0, bytes([0x80]))
        with pytest.raises(NotImplementedError, match="GL_COLOR_LOGIC_OP"):
            g.glDrawPixels(1, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE, bytes(4))
        g.glDisable(E.GL_COLOR_LOGIC_OP)
        # scale/bias in glReadPixels / glTexImage is modelled now (tests/test_pixel_transfer.py)
        g.glPixelTransferf(E.GL_RED_SCALE, 2.0)
        g.glReadPixels(0, 0, 1, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE)
        g.glPixelTransferf(E.GL_RED_SCALE, 1.0)
        with pytest.raises(NotImplementedError):
            g.glPixelTransferi(E.GL_MAP_COLOR, 1)
        # every client type is modelled now (test_drawpixels_color_types); colour index data is not
        with pytest.raises(NotImplementedError):
            g.glDrawPixels(1, 1, E.GL_COLOR_INDEX, E.GL_UNSIGNED_BYTE, bytes(8))
        with pytest.raises(NotImplementedError):
            g.glDrawPixels(1, 1, E.GL_STENCIL_INDEX, E.GL_BITMAP, bytes(8))
        assert int(g.glGetError()) == 0
        # the calls that raised changed nothing
        assert float(g.glGetFloatv(E.GL_MAP_COLOR)) == 0.0
        assert bool(g.glGetBooleanv(E.GL_CURRENT_RASTER_POSITION_VALID))
    finally:
        pygl_soft.make_current(None)


def test_bitmap_short_data_raises():
    from pygl_soft import GL as g

    pygl_soft.create_context(16, 16)
    try:
        with pytest.raises(ValueError):
            g.glBitmap(16, 4, 0, 0, 3, 3, bytes(3))
        assert np.asarray(g.glGetFloatv(E.GL_CURRENT_RASTER_POSITION)).tolist() == [0, 0, 0, 1]
    finally:
        pygl_soft.make_current(None)


def test_incomplete_framebuffer_is_invalid_operation(mesa):
    """``DrawPixValid``: an incomplete draw framebuffer makes the pixel-rectangle calls INVALID_OPERATION,
    before glDrawPixels' format checks."""
    def fn(g):
        fbo = g.glGenFramebuffers(1)
        g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
        calls = [("glDrawPixels", 1, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE, bytes(4)),
                 ("glDrawPixels", 1, 1, 0x1234, E.GL_UNSIGNED_BYTE, bytes(4)),
                 ("glDrawPixels", -1, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE, bytes(4)),
                 ("glDrawPixels", 1, 1, E.GL_DEPTH_COMPONENT, E.GL_FLOAT, bytes(4)),
                 ("glBitmap", 1, 1, 0.0, 0.0, 0.0, 0.0, bytes(1)),
                 ("glCopyPixels", 0, 0, 1, 1, E.GL_COLOR),
                 ("glCopyPixels", 0, 0, 1, 1, 0x1234)]
        out = _errors(calls)(g)
        g.glBindFramebuffer(E.GL_FRAMEBUFFER, 0)
        return out
    ours, theirs = _both(fn)
    assert ours == theirs


# ----------------------------------------------------------------------------------------------
# glDrawPixels of every client type (pipeline/pixelrect.py drawpix_format / drawpix_texture): the image
# as Mesa's temporary texture stores it, read back exactly from an RGBA32F framebuffer object

_DW, _DH = 128, 64
_DP_FORMATS = ("GL_RED", "GL_GREEN", "GL_BLUE", "GL_ALPHA", "GL_RG", "GL_RGB", "GL_BGR", "GL_RGBA", "GL_BGRA",
               "GL_LUMINANCE", "GL_LUMINANCE_ALPHA")
_DP_ARRAY_TYPES = ("GL_UNSIGNED_BYTE", "GL_BYTE", "GL_UNSIGNED_SHORT", "GL_SHORT", "GL_UNSIGNED_INT", "GL_INT",
                   "GL_HALF_FLOAT", "GL_FLOAT")
_DP_PACKED = {"GL_UNSIGNED_BYTE_3_3_2": ("GL_RGB",), "GL_UNSIGNED_BYTE_2_3_3_REV": ("GL_RGB",),
              "GL_UNSIGNED_SHORT_5_6_5": ("GL_RGB", "GL_BGR"), "GL_UNSIGNED_SHORT_5_6_5_REV": ("GL_RGB", "GL_BGR"),
              "GL_UNSIGNED_SHORT_4_4_4_4": ("GL_RGBA", "GL_BGRA"), "GL_UNSIGNED_SHORT_4_4_4_4_REV": ("GL_RGBA", "GL_BGRA"),
              "GL_UNSIGNED_SHORT_5_5_5_1": ("GL_RGBA", "GL_BGRA"), "GL_UNSIGNED_SHORT_1_5_5_5_REV": ("GL_RGBA", "GL_BGRA"),
              "GL_UNSIGNED_INT_8_8_8_8": ("GL_RGBA", "GL_BGRA"), "GL_UNSIGNED_INT_8_8_8_8_REV": ("GL_RGBA", "GL_BGRA"),
              "GL_UNSIGNED_INT_10_10_10_2": ("GL_RGBA", "GL_BGRA"),
              "GL_UNSIGNED_INT_2_10_10_10_REV": ("GL_RGBA", "GL_BGRA"),
              "GL_UNSIGNED_INT_10F_11F_11F_REV": ("GL_RGB",), "GL_UNSIGNED_INT_5_9_9_9_REV": ("GL_RGB",)}


def _dp_data(fmt, typ, w, h, seed=0):
    """Client data for a (w, h) image, three times what it needs (room for row lengths and skips):
    16-bit elements a permutation of all 65536 values; floats with NaN, +-Inf, denormals; else random bytes."""
    from pygl_soft.formats import client

    lay = client.layout(fmt, typ)
    rng = np.random.default_rng(seed)
    n = lay.bytes_per_pixel * w * h * 3
    if lay.element_size == 2:
        v = np.concatenate([rng.permutation(65536).astype(np.uint16) for _ in range(n // 131072 + 1)])
        return v[:n // 2].tobytes()
    if typ == E.GL_FLOAT:
        v = rng.uniform(-2, 3, n // 4).astype(np.float32)
        v[::17], v[1::23], v[2::29], v[3::31] = np.nan, np.inf, -np.inf, np.float32(3e-39)
        return v.tobytes()
    return rng.integers(0, 256, n, dtype=np.uint8).tobytes()


def _draw_pixels(g, w, h, fmt, typ, data):
    """glDrawPixels; on Mesa through PyOpenGL's raw entry (its wrapper knows no 10F_11F_11F / 5_9_9_9 / 24_8)."""
    from pygl_soft import GL

    if g is GL:
        g.glDrawPixels(w, h, fmt, typ, data)
    else:
        from OpenGL.raw.GL.VERSION.GL_1_0 import glDrawPixels as raw

        raw(w, h, fmt, typ, data)


def _fbo(g, color, ds=None):
    fbo = g.glGenFramebuffers(1)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    rbs = [g.glGenRenderbuffers(1) for _ in range(2 if ds else 1)]
    for rb, fmt, att in zip(rbs, (color, ds), (E.GL_COLOR_ATTACHMENT0, E.GL_DEPTH_STENCIL_ATTACHMENT)):
        g.glBindRenderbuffer(E.GL_RENDERBUFFER, rb)
        g.glRenderbufferStorage(E.GL_RENDERBUFFER, fmt, _DW, _DH)
        g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, att, E.GL_RENDERBUFFER, rb)
    g.glViewport(0, 0, _DW, _DH)
    return fbo, rbs


def _drop_fbo(g, fbo, rbs):
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, 0)
    g.glDeleteFramebuffers(1, [fbo])
    g.glDeleteRenderbuffers(len(rbs), rbs)


def _color_images(pairs, target=E.GL_RGBA32F, setup=None, w=_DW, h=_DH):
    """Each (format, type) drawn over a clear at window (0, 0), read back (FLOAT from RGBA32F)."""
    def fn(g):
        fbo, rbs = _fbo(g, target)
        out = []
        for fmt, typ in pairs:
            g.glClearColor(0.25, 0.5, 0.75, 0.125)
            g.glClear(E.GL_COLOR_BUFFER_BIT)
            g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 1)
            if setup:
                setup(g)
            g.glWindowPos2i(0, 0)
            _draw_pixels(g, w, h, fmt, typ, _dp_data(fmt, typ, w, h))
            for c in "RED", "GREEN", "BLUE", "ALPHA":  # no transfer on the read-back
                g.glPixelTransferf(getattr(E, f"GL_{c}_SCALE"), 1.0)
                g.glPixelTransferf(getattr(E, f"GL_{c}_BIAS"), 0.0)
            read_type = E.GL_FLOAT if target == E.GL_RGBA32F else E.GL_UNSIGNED_BYTE
            img = np.frombuffer(bytes(g.glReadPixels(0, 0, _DW, _DH, E.GL_RGBA, read_type)),
                                np.float32 if read_type == E.GL_FLOAT else np.uint8)
            out.append((img.copy(), int(g.glGetError())))
            for p in (E.GL_UNPACK_SWAP_BYTES, E.GL_UNPACK_ROW_LENGTH, E.GL_UNPACK_SKIP_PIXELS, E.GL_UNPACK_SKIP_ROWS):
                g.glPixelStorei(p, 0)
        _drop_fbo(g, fbo, rbs)
        return out
    return fn


def _assert_images_equal(pairs, ours, theirs):
    bad = []
    for (fmt, typ), (a, ea), (b, eb) in zip(pairs, ours, theirs):
        same = (a == b) if a.dtype != np.float32 else \
            (a.view(np.uint32) == b.view(np.uint32)) | (np.isnan(a) & np.isnan(b))
        if not same.all() or ea != eb:
            bad.append((hex(fmt), hex(typ), int(same.sum()), same.size, ea, eb))
    assert not bad, bad


def _names(*names):
    return [(getattr(E, f), getattr(E, t)) for f, t in names]


@pytest.mark.parametrize("typ", _DP_ARRAY_TYPES)
def test_drawpixels_color_types(typ, mesa):
    """Every colour format with every array type: the float the shader got, bit for bit (RGBA32F target).

    Mesa's texture per type (st_choose_matching_format, else internal_format): e.g. RGB / UNSIGNED_SHORT is
    RGBA16 (llvmpipe samples no 48-bit RGB16), UNSIGNED_INT RGBA16, INT RGBA16_SNORM, HALF_FLOAT RGBA16F."""
    pairs = _names(*[(f, typ) for f in _DP_FORMATS])
    ours, theirs = _both(_color_images(pairs))
    _assert_images_equal(pairs, ours, theirs)


def test_drawpixels_packed_types(mesa):
    """The packed types (8-bit-fitting ones sampled through llvmpipe's 8-bit path: bits replicated, then /255)."""
    pairs = _names(*[(f, t) for t, fs in _DP_PACKED.items() for f in fs])
    ours, theirs = _both(_color_images(pairs))
    _assert_images_equal(pairs, ours, theirs)
    # (BGR, 5_6_5(_REV)) is GL_INVALID_OPERATION in Mesa 22.3: nothing drawn, on both
    assert [e for (f, t), (_, e) in zip(pairs, theirs) if f == E.GL_BGR] == [E.GL_INVALID_OPERATION] * 2


def test_drawpixels_types_into_rgba8(mesa):
    pairs = _names(("GL_RGBA", "GL_UNSIGNED_SHORT"), ("GL_RGB", "GL_SHORT"), ("GL_LUMINANCE_ALPHA", "GL_INT"),
                   ("GL_BGRA", "GL_UNSIGNED_INT"), ("GL_RG", "GL_HALF_FLOAT"), ("GL_RGBA", "GL_BYTE"),
                   ("GL_RGB", "GL_UNSIGNED_SHORT_5_6_5"), ("GL_BGRA", "GL_UNSIGNED_SHORT_1_5_5_5_REV"),
                   ("GL_RGBA", "GL_UNSIGNED_INT_10_10_10_2"), ("GL_RGB", "GL_UNSIGNED_INT_10F_11F_11F_REV"),
                   ("GL_RGB", "GL_UNSIGNED_INT_5_9_9_9_REV"), ("GL_RGB", "GL_UNSIGNED_BYTE_2_3_3_REV"))
    ours, theirs = _both(_color_images(pairs, target=E.GL_RGBA8))
    _assert_images_equal(pairs, ours, theirs)


def _store_and_transfer(g):
    g.glPixelStorei(E.GL_UNPACK_SWAP_BYTES, 1)
    g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 8)
    g.glPixelStorei(E.GL_UNPACK_ROW_LENGTH, 150)
    g.glPixelTransferf(E.GL_RED_SCALE, 1.7)
    g.glPixelTransferf(E.GL_GREEN_BIAS, -0.3)
    g.glPixelTransferf(E.GL_ALPHA_SCALE, 0.6)
    g.glPixelTransferf(E.GL_BLUE_BIAS, 0.25)


def _skips(g):
    g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 4)
    g.glPixelStorei(E.GL_UNPACK_ROW_LENGTH, 131)
    g.glPixelStorei(E.GL_UNPACK_SKIP_PIXELS, 3)
    g.glPixelStorei(E.GL_UNPACK_SKIP_ROWS, 2)


@pytest.mark.parametrize("setup", [_store_and_transfer, _skips], ids=["swap-rowlength-scale-bias", "skips"])
def test_drawpixels_types_unpack_and_transfer(setup, mesa):
    """Swapped bytes, alignment, row length, skips and a colour scale / bias (applied after the texture)."""
    pairs = _names(("GL_RGBA", "GL_UNSIGNED_SHORT"), ("GL_RGBA", "GL_SHORT"), ("GL_RGB", "GL_INT"),
                   ("GL_LUMINANCE", "GL_UNSIGNED_INT"), ("GL_RGBA", "GL_HALF_FLOAT"), ("GL_BGRA", "GL_FLOAT"),
                   ("GL_RGB", "GL_UNSIGNED_SHORT_5_6_5"), ("GL_RGBA", "GL_UNSIGNED_INT_8_8_8_8"),
                   ("GL_BGRA", "GL_UNSIGNED_INT_8_8_8_8_REV"), ("GL_RGBA", "GL_UNSIGNED_INT_2_10_10_10_REV"),
                   ("GL_RGB", "GL_UNSIGNED_INT_10F_11F_11F_REV"), ("GL_RGBA", "GL_BYTE"))
    ours, theirs = _both(_color_images(pairs, setup=setup, w=100, h=40))
    _assert_images_equal(pairs, ours, theirs)


def test_drawpixels_swap_with_skips_not_modelled():
    """Mesa 22.3 reads undefined memory there (texstore_rgba swaps a copy from the unskipped address)."""
    from pygl_soft import GL as g

    pygl_soft.create_context(16, 16)
    try:
        g.glPixelStorei(E.GL_UNPACK_SWAP_BYTES, 1)
        g.glPixelStorei(E.GL_UNPACK_SKIP_ROWS, 1)
        g.glWindowPos2i(0, 0)
        before = np.array(pygl_soft.current_context().color)
        with pytest.raises(NotImplementedError, match="SWAP_BYTES"):
            g.glDrawPixels(2, 2, E.GL_RGBA, E.GL_UNSIGNED_SHORT, bytes(64))
        assert np.array_equal(before, pygl_soft.current_context().color)
        g.glDrawPixels(2, 2, E.GL_RGBA, E.GL_UNSIGNED_INT_8_8_8_8, bytes(64))  # a matching format: fine
        g.glDrawPixels(2, 2, E.GL_DEPTH_COMPONENT, E.GL_UNSIGNED_SHORT, bytes(64))  # depth: row by row, fine
        assert int(g.glGetError()) == 0
    finally:
        pygl_soft.make_current(None)


# depth and stencil images of every type, into D24S8 and D32F_S8

_ZS_TYPES = ("GL_UNSIGNED_BYTE", "GL_BYTE", "GL_UNSIGNED_SHORT", "GL_SHORT", "GL_UNSIGNED_INT", "GL_INT",
             "GL_HALF_FLOAT", "GL_FLOAT")


def _zs_images(draws, ds):
    """Each (format, type, setup) drawn at window (3, 2) over cleared buffers; depth (FLOAT), stencil, colour."""
    w, h = 100, 40

    def fn(g):
        fbo, rbs = _fbo(g, E.GL_RGBA8, ds)
        out = []
        for fmt, typ, setup in draws:
            data = _dp_data(fmt, typ, w, h)
            if fmt == E.GL_DEPTH_COMPONENT and typ == E.GL_FLOAT:
                v = np.frombuffer(data, np.float32).copy()
                v[::5] = np.random.default_rng(1).uniform(0, 1, v[::5].size)
                data = v.tobytes()
            g.glClearColor(0.25, 0.5, 0.75, 0.125)
            g.glClearDepth(0.5)
            g.glClearStencil(0x5A)
            g.glStencilMask(0xFF)
            g.glDepthMask(True)
            g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT | E.GL_STENCIL_BUFFER_BIT)
            g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 1)
            g.glEnable(E.GL_DEPTH_TEST)
            g.glDepthFunc(E.GL_ALWAYS)
            g.glColor4f(0.2, 0.4, 0.6, 0.8)
            if setup:
                setup(g)
            g.glWindowPos2i(3, 2)
            _draw_pixels(g, w, h, fmt, typ, data)
            err = int(g.glGetError())
            z = np.frombuffer(bytes(g.glReadPixels(0, 0, _DW, _DH, E.GL_DEPTH_COMPONENT, E.GL_FLOAT)), np.float32)
            s = np.frombuffer(bytes(g.glReadPixels(0, 0, _DW, _DH, E.GL_STENCIL_INDEX, E.GL_UNSIGNED_BYTE)), np.uint8)
            c = np.frombuffer(bytes(g.glReadPixels(0, 0, _DW, _DH, E.GL_RGBA, E.GL_UNSIGNED_BYTE)), np.uint8)
            out.append((z.copy(), s.copy(), c.copy(), err))
            for p in (E.GL_UNPACK_SWAP_BYTES, E.GL_UNPACK_SKIP_PIXELS, E.GL_UNPACK_SKIP_ROWS):
                g.glPixelStorei(p, 0)
            g.glPixelTransferf(E.GL_DEPTH_SCALE, 1.0)
            g.glPixelTransferf(E.GL_DEPTH_BIAS, 0.0)
            g.glDisable(E.GL_DEPTH_TEST)
        _drop_fbo(g, fbo, rbs)
        return out
    return fn


def _depth_scale(g):
    g.glPixelTransferf(E.GL_DEPTH_SCALE, -1.3)
    g.glPixelTransferf(E.GL_DEPTH_BIAS, 0.9)


def _zs_swap(g):
    g.glPixelStorei(E.GL_UNPACK_SWAP_BYTES, 1)
    g.glPixelStorei(E.GL_UNPACK_SKIP_ROWS, 1)
    g.glPixelStorei(E.GL_UNPACK_SKIP_PIXELS, 2)


def _zs_masks(g):
    g.glStencilMask(0x3C)
    g.glDepthMask(False)


def _zs_no_depth_test(g):
    g.glDisable(E.GL_DEPTH_TEST)


@pytest.mark.parametrize("ds", [E.GL_DEPTH24_STENCIL8, E.GL_DEPTH32F_STENCIL8], ids=["d24s8", "d32fs8"])
def test_drawpixels_depth_stencil_types(ds, mesa):
    """DEPTH_COMPONENT and STENCIL_INDEX of every type (plain, depth scale / bias, swapped with skips),
    GL_DEPTH_STENCIL (UNSIGNED_INT_24_8, FLOAT_32_UNSIGNED_INT_24_8_REV: depth written under the depth
    mask even without GL_DEPTH_TEST, stencil under the write mask, no colour; denormal depths flushed)."""
    draws = []
    for t in _ZS_TYPES:
        for setup in (None, _depth_scale, _zs_swap):
            draws.append((E.GL_DEPTH_COMPONENT, getattr(E, t), setup))
        for setup in (None, _zs_swap, _zs_masks):
            draws.append((E.GL_STENCIL_INDEX, getattr(E, t), setup))
    for t in (E.GL_UNSIGNED_INT_24_8, E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV):
        for setup in (None, _depth_scale, _zs_swap, _zs_masks, _zs_no_depth_test):
            draws.append((E.GL_DEPTH_STENCIL, t, setup))
    ours, theirs = _both(_zs_images(draws, ds))
    bad = []
    for (fmt, typ, setup), o, t in zip(draws, ours, theirs):
        if not all(np.array_equal(a, b) for a, b in zip(o[:3], t[:3])) or o[3] != t[3]:
            bad.append((hex(fmt), hex(typ), getattr(setup, "__name__", None),
                        [int((a == b).sum()) for a, b in zip(o[:3], t[:3])], o[3], t[3]))
    assert not bad, bad


def test_drawpixels_format_type_errors(mesa):
    """Every format x type pair (653 calls, an invalid raster position: errors only): Mesa's codes and order
    (integer formats INVALID_OPERATION first, then _mesa_error_check_format_and_type)."""
    formats = ("GL_RED", "GL_GREEN", "GL_BLUE", "GL_ALPHA", "GL_RG", "GL_RGB", "GL_BGR", "GL_RGBA", "GL_BGRA",
               "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_RED_INTEGER", "GL_GREEN_INTEGER", "GL_BLUE_INTEGER",
               "GL_ALPHA_INTEGER", "GL_RG_INTEGER", "GL_RGB_INTEGER", "GL_BGR_INTEGER", "GL_RGBA_INTEGER",
               "GL_BGRA_INTEGER", "GL_DEPTH_COMPONENT", "GL_STENCIL_INDEX", "GL_DEPTH_STENCIL", "GL_COLOR_INDEX",
               "GL_INTENSITY")
    types = _DP_ARRAY_TYPES + tuple(_DP_PACKED) + ("GL_BITMAP", "GL_DOUBLE", "GL_UNSIGNED_INT_24_8",
                                                   "GL_FLOAT_32_UNSIGNED_INT_24_8_REV")
    combos = [(getattr(E, f), getattr(E, t)) for f in formats for t in types]
    combos += [(0x1234, E.GL_UNSIGNED_BYTE), (E.GL_RGBA, 0x1234), (0x1234, 0x1234)]

    def fn(g):
        g.glRasterPos3f(0, 0, 5)  # outside the view volume: nothing is drawn, the errors still come
        out = []
        for f, t in combos:
            _draw_pixels(g, 1, 1, f, t, bytes(64))
            out.append(int(g.glGetError()))
        return out
    ours, theirs = _both(fn)
    assert len(combos) == 653
    assert ours == theirs, [(hex(f), hex(t), o, m) for (f, t), o, m in zip(combos, ours, theirs) if o != m]
