"""glPushAttrib / glPopAttrib and glPushClientAttrib / glPopClientAttrib against Mesa 22.3 llvmpipe.

Each case runs the same call stream on pygl_soft and on a fresh Mesa
context: a first set of non-default values, a push of one group (or all,
or nested pushes), every group changed again, the pops; then a query
sweep (every glGet pname pygl_soft answers, every capability per unit,
texture environments, texgen, clip planes, the bound textures'
parameters, the polygon stipple) is compared value for value.
"""
from __future__ import annotations

import ctypes
import os

import numpy as np
import pytest

import pygl_soft
from pygl_soft import GL
from pygl_soft.core import enums as E
from pygl_soft.core import queries
from pygl_soft.core.state_calls import DEFAULT_ON, OTHER_CAPS, TEXTURE_TARGET_CAPS
from pygl_soft.pipeline.texgen import GEN_CAPS
from pygl_soft.reference import on_both

SIZE = 16


def _pattern(seed: int) -> np.ndarray:
    return np.random.default_rng(seed).integers(0, 256, 128, dtype=np.uint8)


def change_all(g, v: int) -> None:
    """Set (almost) every piece of state pygl_soft has, to values depending on ``v`` (0 or 1)."""
    a = 0.1 + 0.2 * v
    # current
    g.glColor4f(a, 0.3, 0.4 + a, 0.5)
    g.glTexCoord4f(1 + v, 2, 3, 4)
    g.glMultiTexCoord4f(E.GL_TEXTURE2, 5, 6 + v, 7, 8)
    g.glNormal3f(0.1, 0.2 + a, 0.3)
    g.glSecondaryColor3f(0.1, a, 0.3)
    g.glFogCoordf(2.5 + v)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glWindowPos3f(2.0 + v, 3.5, 0.25)  # glRasterPos with GL_LIGHTING on is not modelled
    # pixel mode
    g.glPixelZoom(2.0 + v, -1.5)
    g.glPixelTransferf(E.GL_RED_SCALE, 0.5 + v)
    g.glPixelTransferf(E.GL_DEPTH_BIAS, 0.25 * v)
    # point
    g.glPointSize(3.0 + v)
    g.glPointParameterf(E.GL_POINT_SIZE_MIN, 2.0 + v)
    g.glPointParameterf(E.GL_POINT_SIZE_MAX, 10.0 + v)
    g.glPointParameterf(E.GL_POINT_FADE_THRESHOLD_SIZE, 0.5 + v)
    g.glPointParameterfv(E.GL_POINT_DISTANCE_ATTENUATION, np.array([1.0, 2.0 + v, 3.0], np.float32))
    g.glPointParameteri(E.GL_POINT_SPRITE_COORD_ORIGIN, (E.GL_LOWER_LEFT, E.GL_UPPER_LEFT)[v])
    g.glTexEnvi(E.GL_POINT_SPRITE, E.GL_COORD_REPLACE, 1 - v)
    # line
    g.glLineWidth(2.5 + v)
    g.glLineStipple(3 + v, 0xF0F0 + v)
    # polygon
    g.glCullFace((E.GL_FRONT, E.GL_FRONT_AND_BACK)[v])
    g.glFrontFace((E.GL_CW, E.GL_CCW)[v])
    g.glPolygonMode(E.GL_FRONT, (E.GL_LINE, E.GL_POINT)[v])
    g.glPolygonMode(E.GL_BACK, (E.GL_POINT, E.GL_LINE)[v])
    g.glPolygonOffset(1.5 + v, 2.0)
    g.glPolygonStipple(_pattern(v))
    # lighting
    g.glShadeModel((E.GL_FLAT, E.GL_SMOOTH)[v])
    g.glLightfv(E.GL_LIGHT1, E.GL_DIFFUSE, np.array([a, 0.5, 0.6, 1.0], np.float32))
    g.glLightModelfv(E.GL_LIGHT_MODEL_AMBIENT, np.array([0.3, a, 0.1, 1.0], np.float32))
    g.glMaterialfv(E.GL_FRONT, E.GL_SPECULAR, np.array([0.4, 0.4, a, 1.0], np.float32))
    g.glColorMaterial(E.GL_FRONT, (E.GL_DIFFUSE, E.GL_SPECULAR)[v])
    # fog
    g.glFogfv(E.GL_FOG_COLOR, np.array([0.2, a, 0.4, 0.5], np.float32))
    g.glFogf(E.GL_FOG_DENSITY, 0.25 + v)
    g.glFogf(E.GL_FOG_START, 1.0 + v)
    g.glFogf(E.GL_FOG_END, 9.0 + v)
    g.glFogi(E.GL_FOG_MODE, (E.GL_LINEAR, E.GL_EXP2)[v])
    g.glFogi(E.GL_FOG_COORD_SRC, (E.GL_FOG_COORD, E.GL_FRAGMENT_DEPTH)[v])
    # depth, stencil
    g.glDepthFunc((E.GL_GREATER, E.GL_EQUAL)[v])
    g.glClearDepth(0.25 + 0.5 * v)
    g.glDepthMask(v)
    g.glClearStencil(5 + v)
    g.glStencilFuncSeparate(E.GL_FRONT, E.GL_LESS, 3 + v, 0x0F)
    g.glStencilFuncSeparate(E.GL_BACK, E.GL_GREATER, 7, 0xF0 + v)
    g.glStencilOpSeparate(E.GL_FRONT, E.GL_INCR, E.GL_DECR, (E.GL_INVERT, E.GL_ZERO)[v])
    g.glStencilOpSeparate(E.GL_BACK, E.GL_REPLACE, E.GL_KEEP, E.GL_INCR_WRAP)
    g.glStencilMaskSeparate(E.GL_FRONT, 0x3C + v)
    g.glStencilMaskSeparate(E.GL_BACK, 0xC3)
    # viewport, transform, scissor
    g.glViewport(1 + v, 2, 13, 11)
    g.glDepthRange(0.2, 0.7 + 0.1 * v)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glClipPlane(E.GL_CLIP_PLANE2, np.array([1.0, 2.0 + v, 3.0, 4.0]))
    g.glMatrixMode((E.GL_TEXTURE, E.GL_PROJECTION)[v])
    g.glScissor(1, 2 + v, 3, 4)
    # colour buffer
    g.glClearColor(0.1, 0.2 + a, 0.3, 0.4)
    g.glColorMask(1, v, 1, 0)
    g.glAlphaFunc((E.GL_GREATER, E.GL_LESS)[v], 0.3 + a)
    g.glBlendFuncSeparate(E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA, (E.GL_ONE, E.GL_DST_COLOR)[v], E.GL_ZERO)
    g.glBlendEquationSeparate((E.GL_FUNC_SUBTRACT, E.GL_MAX)[v], E.GL_FUNC_REVERSE_SUBTRACT)
    g.glBlendColor(0.5, a, 0.25, 1.0)
    # hints, list base
    mode = (E.GL_NICEST, E.GL_FASTEST)[v]
    for h in (E.GL_PERSPECTIVE_CORRECTION_HINT, E.GL_POINT_SMOOTH_HINT, E.GL_LINE_SMOOTH_HINT,
              E.GL_POLYGON_SMOOTH_HINT, E.GL_FOG_HINT, E.GL_TEXTURE_COMPRESSION_HINT, E.GL_GENERATE_MIPMAP_HINT,
              E.GL_FRAGMENT_SHADER_DERIVATIVE_HINT):
        g.glHint(h, mode)
    g.glListBase(7 + v)
    # enables: each toggled
    on = g.glEnable if v == 0 else g.glDisable
    off = g.glDisable if v == 0 else g.glEnable
    for cap in (E.GL_POINT_SMOOTH, E.GL_POINT_SPRITE, E.GL_LINE_SMOOTH, E.GL_LINE_STIPPLE, E.GL_POLYGON_SMOOTH,
                E.GL_POLYGON_STIPPLE, E.GL_CULL_FACE, E.GL_POLYGON_OFFSET_POINT, E.GL_POLYGON_OFFSET_LINE,
                E.GL_POLYGON_OFFSET_FILL, E.GL_LIGHTING, E.GL_LIGHT0, E.GL_LIGHT3, E.GL_FOG,
                E.GL_COLOR_SUM, E.GL_DEPTH_TEST, E.GL_STENCIL_TEST, E.GL_CLIP_PLANE2, E.GL_NORMALIZE,
                E.GL_RESCALE_NORMAL, E.GL_DEPTH_CLAMP, E.GL_ALPHA_TEST, E.GL_BLEND, E.GL_COLOR_LOGIC_OP,
                E.GL_FRAMEBUFFER_SRGB, E.GL_SCISSOR_TEST, E.GL_SAMPLE_COVERAGE, E.GL_SAMPLE_ALPHA_TO_COVERAGE,
                E.GL_PROGRAM_POINT_SIZE, E.GL_AUTO_NORMAL, E.GL_PRIMITIVE_RESTART, E.GL_TEXTURE_CUBE_MAP_SEAMLESS):
        on(cap)
    for cap in (E.GL_DITHER, E.GL_MULTISAMPLE):
        off(cap)


def change_textures(g, v: int, names) -> None:
    """Texture state: bindings on units 0, 1, 3, parameters, environments, texgen, enables; active unit 3 or 1."""
    on = g.glEnable if v == 0 else g.glDisable
    g.glActiveTexture(E.GL_TEXTURE0)
    g.glBindTexture(E.GL_TEXTURE_2D, 0)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, (E.GL_NEAREST, E.GL_LINEAR)[v])
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAX_LEVEL, 9 + v)
    on(E.GL_TEXTURE_2D)
    g.glActiveTexture(E.GL_TEXTURE1)
    g.glBindTexture(E.GL_TEXTURE_2D, names[v])
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_WRAP_S, (E.GL_CLAMP, E.GL_MIRRORED_REPEAT)[v])
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_BASE_LEVEL, 1 + v)
    g.glTexParameterf(E.GL_TEXTURE_2D, E.GL_TEXTURE_PRIORITY, 0.5 - 0.25 * v)
    g.glTexParameterf(E.GL_TEXTURE_2D, E.GL_TEXTURE_LOD_BIAS, 0.75 + v)
    g.glTexParameterfv(E.GL_TEXTURE_2D, E.GL_TEXTURE_BORDER_COLOR, np.array([0.1, 0.2 + 0.5 * v, 0.3, 0.4], np.float32))
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_DEPTH_STENCIL_TEXTURE_MODE, (E.GL_STENCIL_INDEX, E.GL_DEPTH_COMPONENT)[v])
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, (E.GL_ADD, E.GL_COMBINE)[v])
    g.glTexEnvfv(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_COLOR, np.array([0.1, 0.2, 0.3 + 0.1 * v, 0.4], np.float32))
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_COMBINE_RGB, (E.GL_INTERPOLATE, E.GL_ADD_SIGNED)[v])
    g.glTexEnvf(E.GL_TEXTURE_FILTER_CONTROL, E.GL_TEXTURE_LOD_BIAS, 0.5 + v)
    g.glTexGeni(E.GL_S, E.GL_TEXTURE_GEN_MODE, (E.GL_OBJECT_LINEAR, E.GL_SPHERE_MAP)[v])
    g.glTexGenfv(E.GL_T, E.GL_OBJECT_PLANE, np.array([1.0, 2.0, 3.0 + v, 4.0], np.float32))
    on(E.GL_TEXTURE_GEN_S)
    on(E.GL_TEXTURE_CUBE_MAP)
    g.glActiveTexture(E.GL_TEXTURE3)
    g.glBindTexture(E.GL_TEXTURE_2D, names[1 - v])
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, (E.GL_NEAREST, E.GL_LINEAR)[v])
    g.glActiveTexture((E.GL_TEXTURE3, E.GL_TEXTURE1)[v])


def change_client(g, v: int, buf) -> None:
    g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, (1, 8)[v])
    g.glPixelStorei(E.GL_PACK_ROW_LENGTH, 7 + v)
    g.glPixelStorei(E.GL_UNPACK_LSB_FIRST, 1 - v)
    g.glPixelStorei(E.GL_PACK_SKIP_ROWS, 2 + v)
    g.glPixelStorei(E.GL_UNPACK_COMPRESSED_BLOCK_WIDTH, 4 + v)
    g.glBindBuffer(E.GL_ARRAY_BUFFER, buf if v == 0 else 0)
    g.glClientActiveTexture((E.GL_TEXTURE1, E.GL_TEXTURE2)[v])
    (g.glEnableClientState if v == 0 else g.glDisableClientState)(E.GL_TEXTURE_COORD_ARRAY)
    (g.glEnableClientState if v == 0 else g.glDisableClientState)(E.GL_COLOR_ARRAY)
    (g.glEnable if v == 0 else g.glDisable)(E.GL_PRIMITIVE_RESTART)


def _mesa_stipple(gl) -> bytes:
    # PyOpenGL 3.1.10's wrapper fails; the raw function, into a buffer large enough for any pack state here
    from OpenGL.raw.GL.VERSION.GL_1_0 import glGetPolygonStipple as raw

    out = (ctypes.c_ubyte * 4096)()
    raw(out)
    return bytes(out)


def _soft_stipple(g) -> bytes:
    out = np.zeros(4096, np.uint8)
    g.glGetPolygonStipple(out)
    return bytes(out)


def _stipple(g, soft: bool) -> list:
    return list(_soft_stipple(g) if soft else _mesa_stipple(g))


def _safe(fn):
    try:
        r = fn()
    except Exception as exc:  # noqa: BLE001 - a failing query is a value to compare too
        return f"raised {type(exc).__name__}"
    a = np.asarray(r, np.float64).round(6).reshape(-1)
    return float(a[0]) if a.size == 1 else a.tolist()


def sweep(g, soft: bool) -> dict:
    """Every state query the comparison reads; errors are drained."""
    out = {}
    pnames = sorted(queries._GETTERS)
    for p in pnames:
        value = _safe(lambda p=p: g.glGetFloatv(p))
        if soft:
            out[f"get 0x{p:04X}"] = value
        else:
            # PyOpenGL's size table is short for a few pnames (GL_CURRENT_SECONDARY_COLOR...): read 16 floats raw
            from OpenGL.raw.GL.VERSION.GL_1_0 import glGetFloatv as raw

            buf = (ctypes.c_float * 16)()
            raw(p, buf)
            out[f"get 0x{p:04X}"] = np.asarray(buf[:], np.float64).round(6)
        out[f"get 0x{p:04X} err"] = int(g.glGetError())
    if not soft:  # as many values as pygl_soft gives
        for p in pnames:
            key = f"get 0x{p:04X}"
            n = np.size(_SOFT_SHAPES.get(key, 1))
            out[key] = out[key][:max(n, 1)].tolist() if n > 1 else float(out[key][0])
    for cap in sorted(OTHER_CAPS | DEFAULT_ON):
        out[f"enabled 0x{cap:04X}"] = _safe(lambda c=cap: g.glIsEnabled(c))
    for i in range(8):
        out[f"clip {i}"] = _safe(lambda i=i: g.glGetClipPlane(E.GL_CLIP_PLANE0 + i))
    out["stipple"] = _stipple(g, soft)
    for light in (E.GL_LIGHT0, E.GL_LIGHT1):
        for pn in (E.GL_DIFFUSE, E.GL_POSITION):
            out[f"light {light} 0x{pn:04X}"] = _safe(lambda li=light, pn=pn: g.glGetLightfv(li, pn))
    for pn in (E.GL_SPECULAR, E.GL_DIFFUSE):
        out[f"material 0x{pn:04X}"] = _safe(lambda pn=pn: g.glGetMaterialfv(E.GL_FRONT, pn))
    active = g.glGetIntegerv(E.GL_ACTIVE_TEXTURE)
    for u in range(8):
        g.glActiveTexture(E.GL_TEXTURE0 + u)
        for cap in TEXTURE_TARGET_CAPS + GEN_CAPS:
            out[f"u{u} enabled 0x{cap:04X}"] = _safe(lambda c=cap: g.glIsEnabled(c))
        for pn in (E.GL_TEXTURE_ENV_MODE, E.GL_TEXTURE_ENV_COLOR, E.GL_COMBINE_RGB, E.GL_COMBINE_ALPHA):
            out[f"u{u} env 0x{pn:04X}"] = _safe(lambda pn=pn: g.glGetTexEnvfv(E.GL_TEXTURE_ENV, pn))
        out[f"u{u} lod bias"] = _safe(lambda: g.glGetTexEnvfv(E.GL_TEXTURE_FILTER_CONTROL, E.GL_TEXTURE_LOD_BIAS))
        for c in (E.GL_S, E.GL_T):
            out[f"u{u} gen {c}"] = _safe(lambda c=c: g.glGetTexGeniv(c, E.GL_TEXTURE_GEN_MODE))
            out[f"u{u} plane {c}"] = _safe(lambda c=c: g.glGetTexGenfv(c, E.GL_OBJECT_PLANE))
        out[f"u{u} binding"] = _safe(lambda: g.glGetIntegerv(E.GL_TEXTURE_BINDING_2D))
        for pn in (E.GL_TEXTURE_MIN_FILTER, E.GL_TEXTURE_MAG_FILTER, E.GL_TEXTURE_WRAP_S, E.GL_TEXTURE_BASE_LEVEL,
                   E.GL_TEXTURE_MAX_LEVEL, E.GL_TEXTURE_PRIORITY, E.GL_TEXTURE_LOD_BIAS, E.GL_TEXTURE_BORDER_COLOR,
                   E.GL_DEPTH_STENCIL_TEXTURE_MODE):
            out[f"u{u} param 0x{pn:04X}"] = _safe(lambda pn=pn: g.glGetTexParameterfv(E.GL_TEXTURE_2D, pn))
    g.glActiveTexture(int(active))
    out["final error"] = int(g.glGetError())
    return out


_SOFT_SHAPES: dict = {}


def run_both(stream) -> tuple:
    """``stream(g)`` on pygl_soft and a fresh Mesa context; the two sweeps."""
    from pygl_soft.reference import fresh_mesa

    pygl_soft.create_context(SIZE, SIZE)
    GL.glScissor(0, 0, SIZE, SIZE)  # the stand-in window's initial box is (0, 0, 0, 0) (documented)
    stream(GL)
    ours = sweep(GL, True)
    _SOFT_SHAPES.update({k: np.zeros(np.size(v)) for k, v in ours.items() if k.startswith("get ")
                         and not isinstance(v, str)})
    pygl_soft.make_current(None)
    gl = fresh_mesa(SIZE, SIZE)
    while gl.glGetError():
        pass
    gl.glScissor(0, 0, SIZE, SIZE)
    stream(gl)
    theirs = sweep(gl, False)
    return ours, theirs


_BASELINE = {}


def _baseline_diffs() -> set:
    """Keys that already differ without any push or pop (known, documented elsewhere)."""
    if "keys" not in _BASELINE:
        def stream(g):
            names = g.glGenTextures(2)
            buf = g.glGenBuffers(1)
            change_all(g, 0)
            change_textures(g, 0, names)
            change_client(g, 0, buf)
        ours, theirs = run_both(stream)
        _BASELINE["keys"] = {k for k in ours if ours[k] != theirs.get(k)}
    return _BASELINE["keys"]


def _compare(stream) -> None:
    ours, theirs = run_both(stream)
    known = _baseline_diffs()
    bad = {k: (ours[k], theirs.get(k)) for k in ours if k not in known and ours[k] != theirs.get(k)}
    assert not bad, bad


GROUPS = ["GL_CURRENT_BIT", "GL_POINT_BIT", "GL_LINE_BIT", "GL_POLYGON_BIT", "GL_POLYGON_STIPPLE_BIT",
          "GL_PIXEL_MODE_BIT", "GL_LIGHTING_BIT", "GL_FOG_BIT", "GL_DEPTH_BUFFER_BIT", "GL_ACCUM_BUFFER_BIT",
          "GL_STENCIL_BUFFER_BIT", "GL_VIEWPORT_BIT", "GL_TRANSFORM_BIT", "GL_ENABLE_BIT", "GL_COLOR_BUFFER_BIT",
          "GL_HINT_BIT", "GL_EVAL_BIT", "GL_LIST_BIT", "GL_TEXTURE_BIT", "GL_SCISSOR_BIT", "GL_MULTISAMPLE_BIT",
          "GL_ALL_ATTRIB_BITS"]


@pytest.mark.parametrize("group", GROUPS)
def test_push_change_pop_sweep(group):
    bit = getattr(E, group)

    def stream(g):
        names = g.glGenTextures(2)
        change_all(g, 0)
        change_textures(g, 0, names)
        g.glPushAttrib(bit)
        change_all(g, 1)
        change_textures(g, 1, names)
        g.glPopAttrib()

    _compare(stream)


@pytest.mark.parametrize("inner", ["GL_CURRENT_BIT", "GL_ENABLE_BIT", "GL_TEXTURE_BIT"])
def test_nested_pops_forget_inner_changes(inner):
    """An inner pop puts back the outer push's change bits: changes inside it are not restored by the outer pop."""
    def stream(g):
        names = g.glGenTextures(2)
        change_all(g, 0)
        change_textures(g, 0, names)
        g.glPushAttrib(E.GL_ALL_ATTRIB_BITS)
        g.glPushAttrib(getattr(E, inner))
        change_all(g, 1)
        change_textures(g, 1, names)
        g.glPopAttrib()
        g.glPopAttrib()

    _compare(stream)


def test_nested_blend_stays_enabled():
    def stream(g):
        g.glPushAttrib(E.GL_ALL_ATTRIB_BITS)
        g.glPushAttrib(E.GL_CURRENT_BIT)
        g.glEnable(E.GL_BLEND)
        g.glPopAttrib()
        g.glPopAttrib()

    ours, theirs = run_both(stream)
    key = f"enabled 0x{E.GL_BLEND:04X}"
    assert ours[key] == theirs[key] == 1.0


def test_nested_change_after_inner_pop_restores():
    def stream(g):
        g.glPushAttrib(E.GL_ALL_ATTRIB_BITS)
        g.glPushAttrib(E.GL_CURRENT_BIT)
        g.glEnable(E.GL_BLEND)
        g.glPopAttrib()
        g.glEnable(E.GL_DEPTH_TEST)  # marks the enable group changed again: BLEND is restored too
        g.glPopAttrib()

    _compare(stream)


@pytest.mark.parametrize("mask", ["GL_CLIENT_PIXEL_STORE_BIT", "GL_CLIENT_VERTEX_ARRAY_BIT",
                                  "GL_CLIENT_ALL_ATTRIB_BITS"])
def test_client_push_change_pop_sweep(mask):
    bit = getattr(E, mask)

    def stream(g):
        buf = g.glGenBuffers(1)
        change_client(g, 0, buf)
        g.glPushClientAttrib(bit)
        change_client(g, 1, buf)
        g.glPopClientAttrib()

    _compare(stream)


def test_stack_depths_and_errors():
    def stream(g):
        out = []
        for _ in range(17):
            g.glPushAttrib(E.GL_ALL_ATTRIB_BITS)
        out.append((g.glGetError(), g.glGetIntegerv(E.GL_ATTRIB_STACK_DEPTH)))
        for _ in range(17):
            g.glPopAttrib()
        out.append((g.glGetError(), g.glGetIntegerv(E.GL_ATTRIB_STACK_DEPTH)))
        for _ in range(17):
            g.glPushClientAttrib(E.GL_CLIENT_ALL_ATTRIB_BITS)
        out.append((g.glGetError(), g.glGetIntegerv(E.GL_CLIENT_ATTRIB_STACK_DEPTH)))
        for _ in range(17):
            g.glPopClientAttrib()
        out.append((g.glGetError(), g.glGetIntegerv(E.GL_CLIENT_ATTRIB_STACK_DEPTH)))
        g.glBegin(E.GL_TRIANGLES)
        g.glPushAttrib(E.GL_ALL_ATTRIB_BITS)
        g.glPushClientAttrib(E.GL_CLIENT_ALL_ATTRIB_BITS)
        g.glEnd()
        out.append((g.glGetError(), g.glGetIntegerv(E.GL_ATTRIB_STACK_DEPTH),
                    g.glGetIntegerv(E.GL_CLIENT_ATTRIB_STACK_DEPTH)))
        out.append((g.glGetIntegerv(E.GL_MAX_ATTRIB_STACK_DEPTH), g.glGetIntegerv(E.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH)))
        return [tuple(int(x) for x in o) for o in out]

    from pygl_soft.reference import fresh_mesa

    pygl_soft.create_context(SIZE, SIZE)
    ours = stream(GL)
    pygl_soft.make_current(None)
    theirs = stream(fresh_mesa(SIZE, SIZE))
    assert ours == theirs
    assert ours[0] == (E.GL_STACK_OVERFLOW, 16) and ours[1] == (E.GL_STACK_UNDERFLOW, 0)
    assert ours[4] == (E.GL_INVALID_OPERATION, 0, 0) and ours[5] == (16, 16)


def test_display_lists():
    """glPushAttrib is compiled into a list; glPushClientAttrib runs at once."""
    def stream(g):
        out = []
        n = g.glGenLists(1)
        g.glNewList(n, E.GL_COMPILE)
        g.glPushAttrib(E.GL_ENABLE_BIT)
        g.glEnable(E.GL_BLEND)
        g.glPushClientAttrib(E.GL_CLIENT_ALL_ATTRIB_BITS)
        g.glEndList()
        out.append((g.glGetIntegerv(E.GL_ATTRIB_STACK_DEPTH), g.glGetIntegerv(E.GL_CLIENT_ATTRIB_STACK_DEPTH),
                    g.glIsEnabled(E.GL_BLEND)))
        g.glCallList(n)
        out.append((g.glGetIntegerv(E.GL_ATTRIB_STACK_DEPTH), g.glGetIntegerv(E.GL_CLIENT_ATTRIB_STACK_DEPTH),
                    g.glIsEnabled(E.GL_BLEND)))
        m = g.glGenLists(1)
        g.glNewList(m, E.GL_COMPILE_AND_EXECUTE)
        g.glPopAttrib()
        g.glEndList()
        out.append((g.glGetIntegerv(E.GL_ATTRIB_STACK_DEPTH), g.glIsEnabled(E.GL_BLEND), g.glGetError()))
        return [tuple(int(x) for x in o) for o in out]

    from pygl_soft.reference import fresh_mesa

    pygl_soft.create_context(SIZE, SIZE)
    ours = stream(GL)
    pygl_soft.make_current(None)
    theirs = stream(fresh_mesa(SIZE, SIZE))
    assert ours == theirs == [(0, 1, 0), (1, 1, 1), (0, 0, 0)]


def test_polygon_stipple_unpack_and_pack():
    """glPolygonStipple reads with the unpack state, glGetPolygonStipple writes with the pack state."""
    data = np.random.default_rng(3).integers(0, 256, 400, dtype=np.uint8)

    def stream(g, soft):
        out = []
        for align, lsb, row, skip_p, skip_r in ((4, 0, 0, 0, 0), (1, 1, 0, 3, 1), (8, 0, 40, 5, 2), (2, 1, 33, 9, 0)):
            g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, align)
            g.glPixelStorei(E.GL_UNPACK_LSB_FIRST, lsb)
            g.glPixelStorei(E.GL_UNPACK_ROW_LENGTH, row)
            g.glPixelStorei(E.GL_UNPACK_SKIP_PIXELS, skip_p)
            g.glPixelStorei(E.GL_UNPACK_SKIP_ROWS, skip_r)
            g.glPolygonStipple(data)
            out.append(_stipple(g, soft))
        g.glPixelStorei(E.GL_PACK_LSB_FIRST, 1)
        g.glPixelStorei(E.GL_PACK_ROW_LENGTH, 37)
        g.glPixelStorei(E.GL_PACK_SKIP_PIXELS, 3)
        g.glPixelStorei(E.GL_PACK_SKIP_ROWS, 2)
        g.glPixelStorei(E.GL_PACK_ALIGNMENT, 8)
        out.append(_stipple(g, soft))
        out.append(int(g.glGetError()))
        return out

    from pygl_soft.reference import fresh_mesa

    pygl_soft.create_context(SIZE, SIZE)
    ours = stream(GL, True)
    pygl_soft.make_current(None)
    theirs = stream(fresh_mesa(SIZE, SIZE), False)
    assert ours == theirs


def test_material_change_bits_wait_for_a_flush():
    """glMaterial marks GL_LIGHTING_BIT only when the vbo copies it (FLUSH_CURRENT: a glGetMaterial, a draw...)."""
    def stream(g):
        out = []
        spec = lambda: [round(float(x), 6) for x in g.glGetMaterialfv(E.GL_FRONT, E.GL_SPECULAR)]
        g.glMaterialfv(E.GL_FRONT, E.GL_SPECULAR, np.array([0.4, 0.4, 0.4, 1.0], np.float32))
        out.append(spec())
        g.glPushAttrib(E.GL_LIGHTING_BIT)
        g.glMaterialfv(E.GL_FRONT, E.GL_SPECULAR, np.array([0.9, 0.9, 0.9, 1.0], np.float32))
        out.append(spec())           # flushed here: the pop restores 0.4
        g.glPopAttrib()
        out.append(spec())
        g.glPushAttrib(E.GL_LIGHTING_BIT)
        g.glMaterialfv(E.GL_FRONT, E.GL_SPECULAR, np.array([0.2, 0.2, 0.2, 1.0], np.float32))
        g.glPopAttrib()              # not flushed: the group is not marked, 0.2 stays
        out.append(spec())
        g.glPushAttrib(E.GL_LIGHTING_BIT)
        g.glMaterialfv(E.GL_FRONT, E.GL_SPECULAR, np.array([0.6, 0.6, 0.6, 1.0], np.float32))
        g.glShadeModel(E.GL_FLAT)    # marks the group: restored (0.2)
        g.glPopAttrib()
        out.append(spec())
        g.glPushAttrib(E.GL_LIGHTING_BIT)  # the Red Book pattern: a material for one object
        g.glMaterialfv(E.GL_FRONT, E.GL_SPECULAR, np.array([0.7, 0.7, 0.7, 1.0], np.float32))
        g.glBegin(E.GL_TRIANGLES)          # the draw copies the material (and marks the group)
        g.glVertex2f(0, 0)
        g.glVertex2f(1, 0)
        g.glVertex2f(0, 1)
        g.glEnd()
        g.glPopAttrib()
        out.append(spec())
        out.append(int(g.glGetIntegerv(E.GL_SHADE_MODEL)))
        g.glFlush()                        # the vbo reset (NeedFlush 0)
        g.glPushAttrib(E.GL_CURRENT_BIT | E.GL_LIGHTING_BIT)
        g.glMaterialfv(E.GL_FRONT, E.GL_SPECULAR, np.array([0.3, 0.3, 0.3, 1.0], np.float32))
        g.glPopAttrib()                    # restored by the memcpy, copied back by the next flush: 0.3
        out.append(spec())
        return out

    from pygl_soft.reference import fresh_mesa

    pygl_soft.create_context(SIZE, SIZE)
    ours = stream(GL)
    pygl_soft.make_current(None)
    theirs = stream(fresh_mesa(SIZE, SIZE))
    assert ours == theirs
    assert theirs[2][0] == 0.4 and theirs[3][0] == 0.2 and theirs[4][0] == 0.2 and theirs[5][0] == 0.2
    assert theirs[7][0] == pytest.approx(0.3)


# ----------------------------------------------------------------------------------------------
# Mesa's change flags (PopAttribState) and its vbo's copies of the current values, call by call

def _mat(g, face=E.GL_FRONT, pname=E.GL_DIFFUSE):
    return [float(x) for x in np.ravel(g.glGetMaterialfv(face, pname))]


def _color(g):
    return [float(x) for x in np.ravel(g.glGetFloatv(E.GL_CURRENT_COLOR))]


def _f4(*v):
    return np.array(v, np.float32)


def _both(stream):
    """``stream(g)`` on pygl_soft and on a fresh Mesa context; returns (ours, theirs)."""
    return on_both(stream, SIZE)


def _flags_set_and_back(g):
    g.glPushAttrib(E.GL_ALL_ATTRIB_BITS)
    g.glPushAttrib(E.GL_CURRENT_BIT)
    g.glEnable(E.GL_BLEND)
    g.glPopAttrib()
    g.glDisable(E.GL_BLEND)   # a change and its undoing both mark GL_ENABLE_BIT
    g.glEnable(E.GL_BLEND)
    g.glPopAttrib()
    return bool(g.glIsEnabled(E.GL_BLEND))


def _flags_redundant_enable(g):
    g.glPushAttrib(E.GL_ALL_ATTRIB_BITS)
    g.glPushAttrib(E.GL_CURRENT_BIT)
    g.glEnable(E.GL_BLEND)
    g.glPopAttrib()
    g.glEnable(E.GL_BLEND)    # already on: _mesa_set_enable returns before marking
    g.glPopAttrib()
    return bool(g.glIsEnabled(E.GL_BLEND))


def _flags_matrix_mode_texture(g):
    g.glPushAttrib(E.GL_ALL_ATTRIB_BITS)
    g.glPushAttrib(E.GL_CURRENT_BIT)
    g.glMatrixMode(E.GL_TEXTURE)
    g.glPopAttrib()
    g.glMatrixMode(E.GL_TEXTURE)  # the mode already: GL_TEXTURE is never redundant (matrix.c)
    g.glPopAttrib()
    return int(np.ravel(g.glGetIntegerv(E.GL_MATRIX_MODE))[0])


def _flags_matrix_mode_redundant(g):
    g.glPushAttrib(E.GL_ALL_ATTRIB_BITS)
    g.glPushAttrib(E.GL_CURRENT_BIT)
    g.glMatrixMode(E.GL_PROJECTION)
    g.glPopAttrib()
    g.glMatrixMode(E.GL_PROJECTION)  # redundant: no mark
    g.glPopAttrib()
    return int(np.ravel(g.glGetIntegerv(E.GL_MATRIX_MODE))[0])


def _flags_clear_color_always(g):
    g.glPushAttrib(E.GL_ALL_ATTRIB_BITS)
    g.glPushAttrib(E.GL_CURRENT_BIT)
    g.glClearColor(0.5, 0.5, 0.5, 0.5)
    g.glPopAttrib()
    g.glClearColor(0.5, 0.5, 0.5, 0.5)  # the same value: glClearColor marks without comparing
    g.glPopAttrib()
    return [float(x) for x in g.glGetFloatv(E.GL_COLOR_CLEAR_VALUE)]


def _flags_shade_model(g):
    g.glPushAttrib(E.GL_ALL_ATTRIB_BITS)
    g.glPushAttrib(E.GL_CURRENT_BIT)
    g.glShadeModel(E.GL_FLAT)
    g.glPopAttrib()
    g.glShadeModel(E.GL_SMOOTH)
    g.glShadeModel(E.GL_FLAT)
    g.glPopAttrib()
    return int(np.ravel(g.glGetIntegerv(E.GL_SHADE_MODEL))[0])


def _vbo_cm_mode_change(g):
    g.glColorMaterial(E.GL_FRONT, E.GL_DIFFUSE)
    g.glEnable(E.GL_COLOR_MATERIAL)
    g.glColor4f(0.3, 0.3, 0.7, 0.5)
    g.glColorMaterial(E.GL_FRONT, E.GL_SPECULAR)  # its FLUSH_CURRENT copies the colour into SPECULAR only
    g.glDisable(E.GL_COLOR_MATERIAL)
    return _mat(g), _mat(g, pname=E.GL_SPECULAR)


def _vbo_cm_enable_copies(g):
    g.glColor4f(0.3, 0.3, 0.7, 0.5)
    g.glEnable(E.GL_COLOR_MATERIAL)   # _mesa_update_color_material at once
    g.glDisable(E.GL_COLOR_MATERIAL)
    return _mat(g), _mat(g, pname=E.GL_AMBIENT)


def _vbo_cm_pending_material_wins(g):
    g.glMaterialfv(E.GL_FRONT, E.GL_AMBIENT, _f4(0.1, 0.2, 0.3, 1.0))
    g.glColor4f(0.9, 0.8, 0.7, 1.0)
    g.glEnable(E.GL_COLOR_MATERIAL)   # copies the colour over the material ...
    g.glDisable(E.GL_COLOR_MATERIAL)  # ... whose glMaterial, still in the vbo, this flush copies back
    return _mat(g, pname=E.GL_AMBIENT), _mat(g)


def _vbo_cm_tracked_material_is_nothing(g):
    g.glBegin(E.GL_POINTS)
    g.glColor4f(0.75, 0.625, 0.25, 1.0)
    g.glVertex2f(0.1, 0.2)
    g.glEnd()
    g.glEnable(E.GL_COLOR_MATERIAL)
    g.glMaterialfv(E.GL_BACK, E.GL_DIFFUSE, _f4(0, 0.25, 0.875, 0))  # tracked: no vbo attribute at all
    g.glColorMaterial(E.GL_FRONT, E.GL_SPECULAR)
    g.glColor4f(1.0, 0.625, 0.875, 0.75)
    g.glColorMaterial(E.GL_FRONT, E.GL_EMISSION)
    return [_mat(g, pname=p) for p in (E.GL_AMBIENT, E.GL_SPECULAR, E.GL_EMISSION)]


def _vbo_push_current_lighting_material(g):
    g.glPushAttrib(E.GL_CURRENT_BIT | E.GL_LIGHTING_BIT)
    g.glMaterialfv(E.GL_FRONT, E.GL_SPECULAR, _f4(0.3, 0.3, 0.3, 1.0))
    g.glPopAttrib()  # restores the material, which the vbo still holds and copies back
    return _mat(g, pname=E.GL_SPECULAR)


def _vbo_push_lighting_flushed_by_setter(g):
    g.glEnable(E.GL_COLOR_MATERIAL)
    g.glColor4f(0.3, 0.3, 0.7, 0.5)
    g.glPushAttrib(E.GL_LIGHTING_BIT)
    g.glColor4f(0.9, 0.1, 0.1, 1.0)
    g.glShadeModel(E.GL_FLAT)  # FLUSH_VERTICES copies the colour (into the material) and marks the group
    g.glPopAttrib()
    return _mat(g), _color(g)


def _vbo_pop_current_keeps_material(g):
    g.glEnable(E.GL_COLOR_MATERIAL)
    g.glColor4f(0.3, 0.3, 0.7, 0.5)
    _mat(g)
    g.glPushAttrib(E.GL_CURRENT_BIT)
    g.glColor4f(0.9, 0.1, 0.1, 1.0)
    _color(g)
    g.glPopAttrib()  # the colour comes back, the material it reached stays
    return _mat(g), _color(g)


def _vbo_push_enable_color_material(g):
    g.glColor4f(0.3, 0.3, 0.7, 0.5)
    g.glPushAttrib(E.GL_ENABLE_BIT)
    g.glEnable(E.GL_COLOR_MATERIAL)
    g.glPopAttrib()
    return _mat(g), bool(g.glIsEnabled(E.GL_COLOR_MATERIAL))


def _vbo_pop_color_buffer_flushes(g):
    # on the framebuffer-object window every pop of a marked GL_COLOR_BUFFER_BIT calls glDrawBuffer, whose
    # FLUSH_VERTICES resets the vbo before GL_CURRENT_BIT's memcpy: the restored colour stays
    g.glPushAttrib(E.GL_CURRENT_BIT | E.GL_COLOR_BUFFER_BIT)
    g.glColor4f(0.375, 0.875, 0.0, 0.375)
    g.glClearColor(0.5, 0.5, 0.5, 0.5)
    g.glPopAttrib()
    _mat(g)
    return _color(g)


def _vbo_pop_current_pending_wins(g):
    g.glPushAttrib(E.GL_CURRENT_BIT | E.GL_ENABLE_BIT)
    g.glColor4f(0.375, 0.875, 0.0, 0.375)
    g.glEnable(E.GL_BLEND)
    g.glPopAttrib()  # the pop's FLUSH_CURRENT leaves the colour in the vbo: the next flush copies it back
    _mat(g)
    return _color(g)


def _vbo_pop_lighting_no_setter(g):
    g.glColorMaterial(E.GL_FRONT, E.GL_AMBIENT)
    g.glPushAttrib(E.GL_ENABLE_BIT | E.GL_LIGHTING_BIT)
    g.glEnable(E.GL_COLOR_MATERIAL)
    g.glGetMaterialfv(E.GL_FRONT, E.GL_AMBIENT)
    g.glMaterialfv(E.GL_FRONT, E.GL_DIFFUSE, _f4(0.5, 0.5, 0.5, 0.125))
    g.glPopAttrib()  # no flushing setter in the lighting pop: the vbo's diffuse wins over the memcpy
    return _mat(g)


def _vbo_material_in_begin_end_with_cm(g):
    g.glColorMaterial(E.GL_FRONT, E.GL_DIFFUSE)
    g.glEnable(E.GL_COLOR_MATERIAL)
    g.glBegin(E.GL_TRIANGLES)
    g.glMaterialfv(E.GL_FRONT, E.GL_DIFFUSE, _f4(0.0, 1.0, 0.0, 1.0))   # tracked: nothing
    g.glMaterialfv(E.GL_FRONT, E.GL_SPECULAR, _f4(0.5, 0.25, 0.125, 1.0))  # per vertex, then the context's
    g.glColor4f(0.2, 0.4, 0.6, 0.8)
    for v in ((0, 0), (1, 0), (0, 1)):
        g.glVertex2f(*v)
    g.glEnd()
    inside = [_mat(g), _mat(g, pname=E.GL_SPECULAR)]
    g.glDisable(E.GL_COLOR_MATERIAL)
    return inside, _mat(g)


def _vbo_get_after_pop_answers_context(g):
    g.glMaterialfv(E.GL_FRONT, E.GL_AMBIENT, _f4(0.4, 0.4, 0.4, 1.0))
    g.glPushAttrib(E.GL_CURRENT_BIT)
    g.glEnable(E.GL_COLOR_MATERIAL)
    g.glColor4f(0.75, 0.5, 0.25, 0.75)
    g.glPopAttrib()  # FLUSH_CURRENT (marks), memcpy: the vbo keeps the colour, NeedFlush lacks UPDATE now
    return _color(g), _mat(g, pname=E.GL_AMBIENT), _color(g)  # the restored colour, then the copied-back one


def _vbo_new_fbo_validation_flushes(g):
    _fbo(g, 2)  # a new object: Mesa tests its completeness (FLUSH_VERTICES) at the next state validation
    g.glMaterialf(E.GL_FRONT, E.GL_SHININESS, 8.0)
    g.glRasterPos2f(0, 0)  # FLUSH_CURRENT, then the completeness test's full flush
    g.glMaterialfv(E.GL_FRONT_AND_BACK, E.GL_AMBIENT, _f4(1.0, 0.625, 0.625, 0.875))
    g.glEnable(E.GL_COLOR_MATERIAL)  # current-only flush: the ambient stays in the vbo, copied back below
    return _mat(g, pname=E.GL_AMBIENT)


_A0 = E.GL_COLOR_ATTACHMENT0


def _fbo(g, n=3):
    fb = g.glGenFramebuffers(1)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, fb)
    for i in range(n):
        rb = g.glGenRenderbuffers(1)
        g.glBindRenderbuffer(E.GL_RENDERBUFFER, rb)
        g.glRenderbufferStorage(E.GL_RENDERBUFFER, E.GL_RGBA8, 8, 8)
        g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, _A0 + i, E.GL_RENDERBUFFER, rb)
    return fb


def _draw_buffers(g):
    return [int(np.ravel(g.glGetIntegerv(E.GL_DRAW_BUFFER0 + i))[0]) for i in range(4)] + [int(g.glGetError())]


def _db_all_restored(g):
    _fbo(g)
    g.glDrawBuffers(3, np.array([_A0, _A0 + 1, _A0 + 2], np.uint32))
    g.glPushAttrib(E.GL_COLOR_BUFFER_BIT)
    g.glDrawBuffer(_A0 + 1)
    inside = _draw_buffers(g)
    g.glPopAttrib()
    return inside, _draw_buffers(g)


def _db_other_fbo(g):
    first = _fbo(g)
    g.glDrawBuffers(2, np.array([_A0 + 1, _A0], np.uint32))
    g.glPushAttrib(E.GL_COLOR_BUFFER_BIT)
    _fbo(g)
    g.glClearColor(0.1, 0.2, 0.3, 0.4)  # marks the group: the pop gives the second object the list
    g.glPopAttrib()
    second = _draw_buffers(g)
    g.glBindFramebuffer(E.GL_FRAMEBUFFER, first)
    return second, _draw_buffers(g)


def _db_other_fbo_unmarked(g):
    _fbo(g)
    g.glDrawBuffers(2, np.array([_A0 + 1, _A0], np.uint32))
    g.glPushAttrib(E.GL_COLOR_BUFFER_BIT)
    _fbo(g)  # glBindFramebuffer marks no group
    g.glPopAttrib()
    return _draw_buffers(g)


def _db_window_to_fbo(g):
    g.glPushAttrib(E.GL_COLOR_BUFFER_BIT)
    _fbo(g)
    g.glDrawBuffer(_A0 + 2)
    g.glPopAttrib()  # the window's buffer is COLOR_ATTACHMENT0 of Mesa's stand-in object
    return _draw_buffers(g)


def _db_fewer_attachments(g):
    _fbo(g, 1)
    g.glDrawBuffers(3, np.array([_A0, _A0 + 1, _A0 + 2], np.uint32))
    g.glPushAttrib(E.GL_COLOR_BUFFER_BIT)
    g.glDrawBuffer(_A0)
    g.glPopAttrib()
    return _draw_buffers(g)


CORNERS = {f.__name__[1:]: f for f in (
    _flags_set_and_back, _flags_redundant_enable, _flags_matrix_mode_texture, _flags_matrix_mode_redundant,
    _flags_clear_color_always, _flags_shade_model, _vbo_cm_mode_change, _vbo_cm_enable_copies,
    _vbo_cm_pending_material_wins, _vbo_cm_tracked_material_is_nothing, _vbo_push_current_lighting_material,
    _vbo_push_lighting_flushed_by_setter, _vbo_pop_current_keeps_material, _vbo_push_enable_color_material,
    _vbo_pop_color_buffer_flushes, _vbo_pop_current_pending_wins, _vbo_pop_lighting_no_setter,
    _vbo_material_in_begin_end_with_cm, _vbo_get_after_pop_answers_context, _vbo_new_fbo_validation_flushes,
    _db_all_restored, _db_other_fbo, _db_other_fbo_unmarked, _db_window_to_fbo, _db_fewer_attachments)}


@pytest.mark.parametrize("name", sorted(CORNERS))
def test_change_flags_and_vbo_corners(mesa, name):
    """Each corner where comparing values, or copying the vbo at once, would part from Mesa."""
    ours, theirs = _both(CORNERS[name])
    assert ours == theirs


def test_corner_values_are_mesas(mesa):
    """The measured values themselves (so that a change on both sides shows)."""
    assert _both(_flags_set_and_back)[1] is False
    assert _both(_flags_matrix_mode_texture)[1] == E.GL_MODELVIEW
    assert _both(_flags_clear_color_always)[1] == [0.0, 0.0, 0.0, 0.0]
    diffuse, specular = _both(_vbo_cm_mode_change)[1]
    assert diffuse == [1.0, 1.0, 1.0, 1.0] and specular == pytest.approx([0.3, 0.3, 0.7, 0.5])
    assert _both(_vbo_cm_enable_copies)[1][1] == pytest.approx([0.3, 0.3, 0.7, 0.5])
    assert _both(_vbo_cm_pending_material_wins)[1][0] == pytest.approx([0.1, 0.2, 0.3, 1.0])
    assert _both(_vbo_push_current_lighting_material)[1] == pytest.approx([0.3, 0.3, 0.3, 1.0])
    assert _both(_vbo_pop_color_buffer_flushes)[1] == [1.0, 1.0, 1.0, 1.0]
    assert _both(_vbo_pop_current_pending_wins)[1] == [0.375, 0.875, 0.0, 0.375]
    assert _both(_vbo_get_after_pop_answers_context)[1][0] == [1.0, 1.0, 1.0, 1.0]
    assert _both(_vbo_new_fbo_validation_flushes)[1] == [1.0, 0.625, 0.625, 0.875]
    assert _both(_db_all_restored)[1][1] == [_A0, _A0 + 1, _A0 + 2, 0, 0]
    assert _both(_db_other_fbo)[1] == ([_A0 + 1, _A0, 0, 0, 0], [_A0 + 1, _A0, 0, 0, 0])


# -- a fixed-seed random sweep of push / state change / pop sequences over the groups touched here ----------

_FACES = (E.GL_FRONT, E.GL_BACK, E.GL_FRONT_AND_BACK)
_PNAMES = (E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR, E.GL_EMISSION, E.GL_AMBIENT_AND_DIFFUSE)
_MASKS = (E.GL_CURRENT_BIT, E.GL_LIGHTING_BIT, E.GL_CURRENT_BIT | E.GL_LIGHTING_BIT, E.GL_ENABLE_BIT,
          E.GL_ALL_ATTRIB_BITS, E.GL_COLOR_BUFFER_BIT, E.GL_TRANSFORM_BIT, E.GL_ENABLE_BIT | E.GL_LIGHTING_BIT)
_OPS = ("color", "color", "material", "material", "shininess", "colormat", "cm", "cm", "cap", "getmat", "getcolor",
        "push", "push", "pop", "pop", "shade", "point", "normal", "mode", "clear", "rastpos", "drawbuf", "bindfb",
        "blendfunc", "texcoord")


def _sweep_ops(seed: int, n: int) -> list:
    rng = np.random.default_rng(seed)
    return [(_OPS[rng.integers(len(_OPS))], int(rng.integers(1 << 30)),
             tuple(float(np.float32(x)) for x in rng.integers(0, 9, 4) / 8)) for _ in range(n)]


def _sweep_run(g, ops) -> list:
    out = []
    depth = 0
    fbs = [_fbo(g), _fbo(g, 2)]
    for op, r, vals in ops:
        if op == "color":
            g.glColor4f(*vals)
        elif op == "material":
            g.glMaterialfv(_FACES[r % 3], _PNAMES[r // 3 % 5], np.array(vals, np.float32))
        elif op == "shininess":
            g.glMaterialf(_FACES[r % 3], E.GL_SHININESS, float(r % 100))
        elif op == "colormat":
            g.glColorMaterial(_FACES[r % 3], _PNAMES[r // 3 % 5])
        elif op == "cm":
            (g.glEnable if r % 2 else g.glDisable)(E.GL_COLOR_MATERIAL)
        elif op == "cap":
            (g.glEnable if r % 2 else g.glDisable)((E.GL_LIGHTING, E.GL_BLEND, E.GL_LIGHT1, E.GL_CULL_FACE)[r // 2 % 4])
        elif op == "getmat":
            out.append(_mat(g, _FACES[r % 2], _PNAMES[r // 2 % 4]))
        elif op == "getcolor":
            out.append(_color(g))
        elif op == "push" and depth < 10:
            g.glPushAttrib(_MASKS[r % len(_MASKS)])
            depth += 1
        elif op == "pop" and depth:
            g.glPopAttrib()
            depth -= 1
        elif op == "shade":
            g.glShadeModel((E.GL_FLAT, E.GL_SMOOTH)[r % 2])
        elif op == "point":
            g.glBegin(E.GL_POINTS)
            if r % 3 == 0:
                g.glColor4f(*vals)
            if r % 5 == 0:
                g.glMaterialfv(E.GL_FRONT, E.GL_DIFFUSE, np.array(vals[::-1], np.float32))
            g.glVertex2f(0.1, 0.2)
            g.glEnd()
        elif op == "normal":
            g.glNormal3f(*vals[:3])
        elif op == "mode":
            g.glMatrixMode((E.GL_MODELVIEW, E.GL_PROJECTION, E.GL_TEXTURE)[r % 3])
        elif op == "clear":
            g.glClearColor(*vals)
        elif op == "rastpos":
            g.glRasterPos2f(0.0, 0.0)
        elif op == "drawbuf":
            if r % 3 == 0:
                g.glDrawBuffers(2, np.array([_A0 + r // 3 % 2, _A0 + 2 - r // 3 % 2], np.uint32))
            else:
                g.glDrawBuffer(_A0 + r % 3)
        elif op == "bindfb":
            g.glBindFramebuffer(E.GL_FRAMEBUFFER, fbs[r % 2])
        elif op == "blendfunc":
            g.glBlendFunc(E.GL_SRC_ALPHA, (E.GL_ONE, E.GL_ZERO)[r % 2])
        elif op == "texcoord":
            g.glTexCoord2f(*vals[:2])
    while depth:
        g.glPopAttrib()
        depth -= 1
    final = {}
    for face in (E.GL_FRONT, E.GL_BACK):
        for pn in (E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR, E.GL_EMISSION, E.GL_SHININESS):
            final[f"material 0x{face:X} 0x{pn:X}"] = _mat(g, face, pn)
    for pn in (E.GL_CURRENT_COLOR, E.GL_CURRENT_NORMAL, E.GL_COLOR_CLEAR_VALUE, E.GL_CURRENT_TEXTURE_COORDS):
        final[f"get 0x{pn:X}"] = [float(x) for x in np.ravel(g.glGetFloatv(pn))]
    for pn in (E.GL_COLOR_MATERIAL_FACE, E.GL_COLOR_MATERIAL_PARAMETER, E.GL_SHADE_MODEL, E.GL_MATRIX_MODE,
               E.GL_BLEND_DST_RGB, E.GL_DRAW_BUFFER0, E.GL_DRAW_BUFFER1, E.GL_FRAMEBUFFER_BINDING):
        final[f"get 0x{pn:X}"] = int(np.ravel(g.glGetIntegerv(pn))[0])
    for cap in (E.GL_COLOR_MATERIAL, E.GL_LIGHTING, E.GL_BLEND, E.GL_LIGHT1, E.GL_CULL_FACE):
        final[f"enabled 0x{cap:X}"] = bool(g.glIsEnabled(cap))
    final["error"] = int(g.glGetError())
    return out + [final]


_SWEEP_SEEDS = range(1000, 1400) if os.environ.get("PYGL_LONG") == "1" else range(60)
_SWEEP_LEN = 50 if os.environ.get("PYGL_LONG") == "1" else 30


def test_push_state_pop_random_sweep(mesa):
    """Random sequences of glColor, glMaterial, glColorMaterial, enables, queries, pushes and pops, draws,
    draw buffers: every intermediate query and the final state equal Mesa's (60 sequences; PYGL_LONG=1: 400)."""
    bad = []
    for seed in _SWEEP_SEEDS:
        ops = _sweep_ops(seed, _SWEEP_LEN)
        ours, theirs = _both(lambda g: _sweep_run(g, ops))
        if ours != theirs:
            bad.append(seed)
    assert not bad, f"sequences that differ (seeds): {bad}"


# --- one model of Mesa's vbo (core/vbo_exec.py): which calls flush, probed through glPopAttrib ----------------
# glPushAttrib(CURRENT); glColor(green) (FLUSH_UPDATE_CURRENT only); glPopAttrib: its FLUSH_CURRENT copies
# green and leaves FLUSH_STORED_VERTICES set with green still in the exec vertex, the memcpy restores white.
# A call X then: green comes back into ctx->Current (glGet answers it) if and only if X ran FLUSH_VERTICES.

def _vbo_settle(g):
    g.glColor4f(1, 1, 1, 1)
    g.glGetFloatv(E.GL_CURRENT_COLOR)  # FLUSH_CURRENT, then a real change: NeedFlush = 0
    g.glDepthFunc(E.GL_GREATER)
    g.glDepthFunc(E.GL_LESS)


def _vbo_color_after(g, call, before_pop: bool) -> float:
    while g.glGetError():
        pass
    _empty_list(g)
    _vbo_settle(g)
    g.glPushAttrib(E.GL_CURRENT_BIT)
    g.glColor4f(0, 1, 0, 1)
    if before_pop:
        call(g)
    g.glPopAttrib()
    if before_pop:
        g.glDepthFunc(E.GL_GREATER)  # a flush: whatever the exec vertex still holds comes back
    else:
        call(g)
    red = float(np.asarray(g.glGetFloatv(E.GL_CURRENT_COLOR), np.float32).ravel()[0])
    while g.glGetError():
        pass
    return red


_LIST = 77  # an empty list made before the probe (glGenLists itself flushes)


def _empty_list(g):
    g.glNewList(_LIST, E.GL_COMPILE)
    g.glEndList()


_PIX = np.zeros(16, np.uint8)
#: (id, X, Mesa flushes): red 0 (green came back) when X flushed
_VBO_FLUSH_CASES = [
    ("depthfunc-same", lambda g: g.glDepthFunc(E.GL_LESS), False),
    ("depthfunc-change", lambda g: g.glDepthFunc(E.GL_GREATER), True),
    ("disable-same", lambda g: g.glDisable(E.GL_DEPTH_TEST), False),
    ("shademodel-same", lambda g: g.glShadeModel(E.GL_SMOOTH), False),
    ("linestipple-same", lambda g: g.glLineStipple(1, 0xFFFF), False),
    ("linestipple-change", lambda g: g.glLineStipple(2, 0xFFFF), True),
    ("blendcolor-same", lambda g: g.glBlendColor(0, 0, 0, 0), False),
    ("blendcolor-change", lambda g: g.glBlendColor(0.5, 0, 0, 0), True),
    ("blendequation-same", lambda g: g.glBlendEquation(0x8006), False),
    ("blendequation-change", lambda g: g.glBlendEquation(0x8007), True),
    ("depthrange-same", lambda g: g.glDepthRange(0, 1), False),
    ("depthrange-out-of-range-same-clamped", lambda g: g.glDepthRange(-1, 2), True),  # compared unclamped
    ("depthrange-change", lambda g: g.glDepthRange(0.25, 1), True),
    ("pointparameter-same", lambda g: g.glPointParameterf(0x8128, 1.0), False),
    ("pointparameter-change", lambda g: g.glPointParameterf(0x8128, 2.0), True),
    ("pixeltransfer-same", lambda g: g.glPixelTransferf(0x0D14, 1.0), False),
    ("pixeltransfer-change", lambda g: g.glPixelTransferf(0x0D14, 2.0), True),
    ("stencilfunc-same", lambda g: g.glStencilFunc(E.GL_ALWAYS, 0, 0xFFFFFFFF), True),
    ("stencilmask-same", lambda g: g.glStencilMask(0xFFFFFFFF), True),
    ("scissor", lambda g: g.glScissor(0, 0, 1, 1), True),
    ("genlists", lambda g: g.glGenLists(1), True),
    ("gentextures", lambda g: g.glGenTextures(1), False),
    ("genframebuffers", lambda g: g.glGenFramebuffers(1), False),
    ("genrenderbuffers", lambda g: g.glGenRenderbuffers(1), False),
    ("pushclientattrib", lambda g: g.glPushClientAttrib(E.GL_CLIENT_ALL_ATTRIB_BITS), False),
    ("push-popclientattrib", lambda g: (g.glPushClientAttrib(E.GL_CLIENT_ALL_ATTRIB_BITS),
                                        g.glPopClientAttrib()), False),
    ("calllist-empty", lambda g: g.glCallList(_LIST), False),
    ("calllist-missing", lambda g: g.glCallList(_LIST + 1), False),
    ("isenabled", lambda g: g.glIsEnabled(E.GL_BLEND), False),
    ("matrixmode", lambda g: g.glMatrixMode(E.GL_MODELVIEW), False),
    ("clearcolor", lambda g: g.glClearColor(0, 0, 0, 0), False),
    ("flush", lambda g: g.glFlush(), True),
    ("bitmap", lambda g: g.glBitmap(1, 1, 0, 0, 0, 0, _PIX), True),
    ("activetexture-same", lambda g: g.glActiveTexture(E.GL_TEXTURE0), False),
    ("bindtexture-same", lambda g: g.glBindTexture(E.GL_TEXTURE_2D, 0), False),
]


@pytest.mark.parametrize("call, flushes", [c[1:] for c in _VBO_FLUSH_CASES], ids=[c[0] for c in _VBO_FLUSH_CASES])
def test_vbo_flush_after_pop(call, flushes):
    """A redundant setter does not flush (Mesa compares first: glDepthFunc, glLineStipple, glBlendColor,
    glBlendEquation, glDepthRange, glPointParameter, glPixelTransfer ...), glStencilFunc / glStencilMask /
    glScissor always do, glGenLists does, the other name generators and the client stack do not,
    glCallList only copies (FLUSH_CURRENT); pygl_soft's glPopAttrib / glGet follow the one vbo model."""
    from pygl_soft.reference import on_both

    ours, theirs = on_both(lambda g: _vbo_color_after(g, call, False), SIZE)
    assert theirs == (0.0 if flushes else 1.0)
    assert ours == theirs


#: (id, X, Mesa runs FLUSH_CURRENT): then the pop's FLUSH_VERTICES resets the vbo first, white stays
_VBO_CURRENT_CASES = [
    ("nothing", lambda g: None, False),
    ("bitmap", lambda g: g.glBitmap(1, 1, 0, 0, 0, 0, _PIX), False),
    ("bitmap-empty", lambda g: g.glBitmap(0, 0, 0, 0, 0, 0, None), False),
    ("drawpixels", lambda g: g.glDrawPixels(1, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE, _PIX), False),
    ("copypixels", lambda g: g.glCopyPixels(0, 0, 1, 1, E.GL_COLOR), False),
    ("rasterpos", lambda g: g.glRasterPos2f(0, 0), True),
    ("getmaterial", lambda g: g.glGetMaterialfv(E.GL_FRONT, E.GL_DIFFUSE), True),
    ("get-current-normal", lambda g: g.glGetFloatv(E.GL_CURRENT_NORMAL), True),
    ("get-depth-func", lambda g: g.glGetFloatv(E.GL_DEPTH_FUNC), False),
    ("enable-disable-color-material", lambda g: (g.glEnable(E.GL_COLOR_MATERIAL),
                                                 g.glDisable(E.GL_COLOR_MATERIAL)), True),
    ("readpixels", lambda g: g.glReadPixels(0, 0, 1, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE), False),
    ("clear", lambda g: g.glClear(E.GL_COLOR_BUFFER_BIT), False),
    ("calllist-empty", lambda g: g.glCallList(_LIST), True),
    ("newlist-endlist", lambda g: (g.glNewList(_LIST + 2, E.GL_COMPILE), g.glEndList()), True),
    ("genlists", lambda g: g.glGenLists(1), False),
]


@pytest.mark.parametrize("call, current", [c[1:] for c in _VBO_CURRENT_CASES], ids=[c[0] for c in _VBO_CURRENT_CASES])
def test_vbo_flush_current_before_pop(call, current):
    """glBitmap, glDrawPixels and glCopyPixels run FLUSH_VERTICES only (drawpix.c: FLUSH_CURRENT is in the
    feedback path); glRasterPos, glGetMaterial, a glGet of a current value, glEnable(GL_COLOR_MATERIAL),
    glCallList and glNewList run FLUSH_CURRENT."""
    from pygl_soft.reference import on_both

    ours, theirs = on_both(lambda g: _vbo_color_after(g, call, True), SIZE)
    assert theirs == (1.0 if current else 0.0)
    assert ours == theirs


# display lists run call by call through the same vbo model: a glColor alone in a list stays in the exec vertex,
# a vertex list copies its last values into the context (vbo_save_draw.c playback_copy_to_current)
_VBO_LISTS = {
    "color": lambda g: g.glColor4f(0, 1, 0, 1),
    "points-color": lambda g: (g.glBegin(E.GL_POINTS), g.glColor4f(0, 1, 0, 1), g.glVertex2f(0, 0), g.glEnd()),
    "material": lambda g: g.glMaterialfv(E.GL_FRONT_AND_BACK, E.GL_DIFFUSE, (0, 1, 0, 1)),
    "push-color-pop": lambda g: (g.glPushAttrib(E.GL_CURRENT_BIT), g.glColor4f(0, 1, 0, 1), g.glPopAttrib()),
    "color-then-flush": lambda g: (g.glColor4f(0, 1, 0, 1), g.glDepthFunc(E.GL_GREATER), g.glDepthFunc(E.GL_LESS)),
}
_VBO_LIST_USES = {
    "call": lambda g: g.glCallList(5),
    "push-call-pop-flush": lambda g: (g.glPushAttrib(E.GL_CURRENT_BIT), g.glCallList(5), g.glPopAttrib(),
                                      g.glDepthFunc(E.GL_GREATER)),
    "push-call-pop": lambda g: (g.glPushAttrib(E.GL_CURRENT_BIT | E.GL_LIGHTING_BIT), g.glCallList(5),
                                g.glPopAttrib()),
    "cm-push-lighting-call-pop": lambda g: (g.glEnable(E.GL_COLOR_MATERIAL), g.glPushAttrib(E.GL_LIGHTING_BIT),
                                            g.glCallList(5), g.glPopAttrib(), g.glDepthFunc(E.GL_GREATER)),
    "compile-and-execute": None,
}


@pytest.mark.parametrize("use", sorted(_VBO_LIST_USES))
@pytest.mark.parametrize("body", sorted(_VBO_LISTS))
def test_vbo_display_lists(body, use):
    """The current colour and the front diffuse material after a display list, pushed and popped around it."""
    from pygl_soft.reference import on_both

    def fn(g):
        _vbo_settle(g)
        if use == "compile-and-execute":
            g.glPushAttrib(E.GL_CURRENT_BIT | E.GL_LIGHTING_BIT)
            g.glNewList(5, E.GL_COMPILE_AND_EXECUTE)
            _VBO_LISTS[body](g)
            g.glEndList()
            g.glPopAttrib()
            g.glDepthFunc(E.GL_GREATER)
        else:
            g.glNewList(5, E.GL_COMPILE)
            _VBO_LISTS[body](g)
            g.glEndList()
            _VBO_LIST_USES[use](g)
        color = np.asarray(g.glGetFloatv(E.GL_CURRENT_COLOR), np.float32).ravel().tolist()
        diffuse = np.asarray(g.glGetMaterialfv(E.GL_FRONT, E.GL_DIFFUSE), np.float32).ravel().tolist()
        while g.glGetError():
            pass
        return color, diffuse

    ours, theirs = on_both(fn, SIZE)
    assert ours == theirs
