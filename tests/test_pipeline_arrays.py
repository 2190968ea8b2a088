"""Vertex arrays and buffer objects against Mesa llvmpipe (core/array_calls.py, core/buffer_calls.py,
pipeline/arrays.py, conformance/scenes_arrays.py).

* every geometry path of the textured scenes, pixel-exact;
* the attribute conversion of each array type, bit-exact with llvmpipe's
  vertex fetch (read back from Mesa by transform feedback of gl_Color and
  gl_MultiTexCoord0);
* the errors and the glGet state of the gl*Pointer calls, client state,
  draws, glInterleavedArrays and buffer objects, call for call.
"""
import ctypes

import numpy as np
import pytest

from conformance import scenes_arrays as S
from pygl_soft.core import enums as E
from pygl_soft.pipeline import arrays as A

NON_ARRAY_PATHS = {"immediate", "list_compile", "list_compile_execute", "list_call_lists"}


@pytest.mark.mesa
@pytest.mark.parametrize("case", [c for c in S.path_cases() if c.path not in NON_ARRAY_PATHS] + S.type_cases(),
                         ids=lambda c: c.id)
def test_array_scene_pixel_exact(mesa, case):
    fig = S.run_case(case)
    assert fig.errors == (0, 0)
    assert fig.exact == fig.pixels, str(fig)


def test_scene_cases_cover_every_path_and_type():
    cases = S.path_cases() + S.type_cases()
    assert {c.path for c in cases} == set(S.PATHS)
    assert {c.color_type for c in cases} >= {E.GL_BYTE, E.GL_UNSIGNED_BYTE, E.GL_SHORT, E.GL_UNSIGNED_SHORT,
                                            E.GL_INT, E.GL_UNSIGNED_INT, E.GL_FLOAT, E.GL_DOUBLE}
    assert {c.vertex_type for c in cases} == {E.GL_SHORT, E.GL_INT, E.GL_FLOAT, E.GL_DOUBLE}
    assert not S.EXPECTED_FAILURES


# --------------------------------------------------------------------------
# conversions, read back from Mesa by transform feedback

_NP = {E.GL_UNSIGNED_BYTE: np.uint8, E.GL_BYTE: np.int8, E.GL_UNSIGNED_SHORT: np.uint16, E.GL_SHORT: np.int16,
       E.GL_UNSIGNED_INT: np.uint32, E.GL_INT: np.int32}


@pytest.fixture(scope="module")
def feedback(mesa):
    """fetch(color_type, colors, tex_type, texcoords) -> (gl_Color, gl_MultiTexCoord0) captured on Mesa."""
    from pygl_soft.reference import fresh_mesa
    import OpenGL.GL as G

    gl = fresh_mesa(8, 8)
    vs = gl.glCreateShader(gl.GL_VERTEX_SHADER)
    gl.glShaderSource(vs, ["#version 130\nout vec4 c; out vec4 t;\n"
                           "void main() { c = gl_Color; t = gl_MultiTexCoord0; gl_Position = gl_Vertex; }"])
    gl.glCompileShader(vs)
    prog = gl.glCreateProgram()
    gl.glAttachShader(prog, vs)
    names = (ctypes.c_char_p * 2)(b"c", b"t")
    G.glTransformFeedbackVaryings(prog, 2, ctypes.cast(names, ctypes.POINTER(ctypes.POINTER(ctypes.c_char))),
                                  gl.GL_INTERLEAVED_ATTRIBS)
    gl.glLinkProgram(prog)
    gl.glUseProgram(prog)
    tfb = gl.glGenBuffers(1)
    keep = []

    def run(ctype, colors, ttype, texcoords, bgra=False):
        n = colors.shape[0]
        gl.glBindBuffer(gl.GL_TRANSFORM_FEEDBACK_BUFFER, tfb)
        gl.glBufferData(gl.GL_TRANSFORM_FEEDBACK_BUFFER, n * 32, None, gl.GL_STATIC_READ)
        gl.glBindBufferBase(gl.GL_TRANSFORM_FEEDBACK_BUFFER, 0, tfb)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(4, gl.GL_FLOAT, 0, np.zeros((n, 4), np.float32))
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        from OpenGL.raw.GL.VERSION.GL_1_1 import glColorPointer, glTexCoordPointer

        keep[:] = [colors, texcoords]
        if bgra or ctype in A.PACKED_TYPES:
            # PyOpenGL's wrapper takes neither GL_BGRA as a size nor packed types: the raw entry point
            size = E.GL_BGRA if bgra else 4
            glColorPointer(size, ctype, 0, colors.ctypes.data_as(ctypes.c_void_p))
        else:
            gl.glColorPointer(colors.shape[1], ctype, 0, colors)
        gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
        if ttype in A.PACKED_TYPES:
            glTexCoordPointer(4, ttype, 0, texcoords.ctypes.data_as(ctypes.c_void_p))
        else:
            gl.glTexCoordPointer(texcoords.shape[1], ttype, 0, texcoords)
        gl.glEnable(gl.GL_RASTERIZER_DISCARD)
        gl.glBeginTransformFeedback(gl.GL_POINTS)
        gl.glDrawArrays(gl.GL_POINTS, 0, n)
        gl.glEndTransformFeedback()
        gl.glDisable(gl.GL_RASTERIZER_DISCARD)
        out = np.frombuffer(gl.glGetBufferSubData(gl.GL_TRANSFORM_FEEDBACK_BUFFER, 0, n * 32), np.float32)
        assert gl.glGetError() == 0
        return out.reshape(n, 8)[:, :4], out.reshape(n, 8)[:, 4:]

    return run


def _sample(dtype, rng, n=4096):
    info = np.iinfo(dtype)
    if info.bits <= 16:
        return np.arange(info.min, info.max + 1, dtype=np.int64).astype(dtype)
    edge = [info.min, info.max, 0, 1, info.max - 1, 2 ** 9 - 1, 2 ** 9, 2 ** 31 - 512]
    edge = [v for v in edge if info.min <= v <= info.max]
    vals = rng.integers(info.min, info.max, n, dtype=np.int64, endpoint=True)
    return np.concatenate([np.array(edge, np.int64), vals]).astype(dtype)


def _as_array(values, size, gl_type):
    vals = values[: len(values) // size * size].reshape(-1, size)
    arr = A.VertexArray(size=size, type=gl_type, normalized=True, enabled=True)
    arr.memory = np.ascontiguousarray(vals).reshape(-1).view(np.uint8)
    return vals, arr


@pytest.mark.mesa
@pytest.mark.parametrize("gl_type", list(_NP), ids=lambda t: hex(t))
def test_normalised_colour_fetch_bit_exact(feedback, gl_type):
    rng = np.random.default_rng(7)
    vals, arr = _as_array(_sample(_NP[gl_type], rng), 4, gl_type)
    theirs, _ = feedback(gl_type, vals, E.GL_FLOAT, np.zeros((vals.shape[0], 4), np.float32))
    ours = A.fetch(arr, np.arange(vals.shape[0]))
    assert ours.view(np.uint32).tolist() == theirs.view(np.uint32).tolist()


@pytest.mark.mesa
@pytest.mark.parametrize("gl_type", [E.GL_SHORT, E.GL_INT, E.GL_DOUBLE, E.GL_HALF_FLOAT], ids=hex)
def test_texcoord_fetch_and_padding_bit_exact(feedback, gl_type):
    rng = np.random.default_rng(8)
    if gl_type == E.GL_DOUBLE:
        vals = rng.normal(0, 1e3, (2048, 3))
        dt = np.float64
    elif gl_type == E.GL_HALF_FLOAT:
        vals = rng.normal(0, 100, (2048, 3)).astype(np.float16)
        dt = np.float16
    else:
        dt = _NP[gl_type]
        vals = _sample(dt, rng, 6000)[:6000].reshape(-1, 3)
    vals = np.ascontiguousarray(vals, dt)
    _, theirs = feedback(E.GL_UNSIGNED_BYTE, np.zeros((vals.shape[0], 4), np.uint8), gl_type, vals)
    arr = A.VertexArray(size=3, type=gl_type, enabled=True)
    arr.memory = vals.reshape(-1).view(np.uint8)
    ours = A.fetch(arr, np.arange(vals.shape[0]))
    assert ours.view(np.uint32).tolist() == theirs.view(np.uint32).tolist()


@pytest.mark.mesa
def test_colour_size3_and_bgra_fetch(feedback):
    rng = np.random.default_rng(9)
    vals = rng.integers(0, 256, (300, 4), dtype=np.int64).astype(np.uint8)
    rgb = np.ascontiguousarray(vals[:, :3])
    theirs3, _ = feedback(E.GL_UNSIGNED_BYTE, rgb, E.GL_FLOAT, np.zeros((300, 4), np.float32))
    arr = A.VertexArray(size=3, type=E.GL_UNSIGNED_BYTE, normalized=True, enabled=True)
    arr.memory = rgb.reshape(-1)
    assert A.fetch(arr, np.arange(300)).view(np.uint32).tolist() == theirs3.view(np.uint32).tolist()
    theirs, _ = feedback(E.GL_UNSIGNED_BYTE, vals, E.GL_FLOAT, np.zeros((300, 4), np.float32), bgra=True)
    arr = A.VertexArray(size=4, type=E.GL_UNSIGNED_BYTE, normalized=True, bgra=True, enabled=True)
    arr.memory = vals.reshape(-1)
    assert A.fetch(arr, np.arange(300)).view(np.uint32).tolist() == theirs.view(np.uint32).tolist()


@pytest.mark.mesa
@pytest.mark.parametrize("gl_type", sorted(A.PACKED_TYPES), ids=hex)
@pytest.mark.parametrize("bgra", [False, True])
def test_packed_2_10_10_10_fetch_bit_exact(feedback, gl_type, bgra):
    rng = np.random.default_rng(10)
    words = np.concatenate([rng.integers(0, 2 ** 32, 8000, dtype=np.uint64).astype(np.uint32),
                            np.array([0, 0xFFFFFFFF, 0x3FF, 0x200, 0x1FF, 0xC0000000, 0x80000000], np.uint32)])
    col, tc = feedback(gl_type, words.reshape(-1, 1), gl_type, words.reshape(-1, 1), bgra=bgra)
    arr = A.VertexArray(size=4, type=gl_type, normalized=True, bgra=bgra, enabled=True)
    arr.memory = words.view(np.uint8)
    assert A.fetch(arr, np.arange(words.size)).view(np.uint32).tolist() == col.view(np.uint32).tolist()
    arr = A.VertexArray(size=4, type=gl_type, enabled=True)
    arr.memory = words.view(np.uint8)
    assert A.fetch(arr, np.arange(words.size)).view(np.uint32).tolist() == tc.view(np.uint32).tolist()


def test_immediate_conversion_matches_glcolor():
    """glArrayElement's conversion is glColor's (main/macros.h), as immediate_calls implements it."""
    from pygl_soft.core.immediate_calls import _color_float

    for gl_type, t in ((E.GL_UNSIGNED_BYTE, "ub"), (E.GL_BYTE, "b"), (E.GL_UNSIGNED_SHORT, "us"),
                       (E.GL_SHORT, "s"), (E.GL_INT, "i"), (E.GL_UNSIGNED_INT, "ui")):
        vals = _sample(_NP[gl_type], np.random.default_rng(1), 512)[:512]
        _, arr = _as_array(vals, 4, gl_type)
        ours = A.fetch(arr, np.arange(vals.size // 4), conversion="immediate").reshape(-1)
        ref = np.array([_color_float(v, t) for v in vals[: ours.size]], np.float32)
        assert ours.view(np.uint32).tolist() == ref.view(np.uint32).tolist(), t


# --------------------------------------------------------------------------
# errors and state, the same calls on both devices

def _errors_pointers(g):
    from pygl_soft.reference.calls import call

    def gi(p):
        return call(g, "glGetIntegerv", (p,)) if g is not S.GL else g.glGetIntegerv(p)

    a = np.zeros(64, np.float32)
    out = [[gi(p) for p in (E.GL_VERTEX_ARRAY_SIZE, E.GL_VERTEX_ARRAY_TYPE, E.GL_VERTEX_ARRAY_STRIDE,
                            E.GL_COLOR_ARRAY_SIZE, E.GL_COLOR_ARRAY_TYPE, E.GL_NORMAL_ARRAY_TYPE,
                            E.GL_FOG_COORD_ARRAY_TYPE, E.GL_SECONDARY_COLOR_ARRAY_SIZE,
                            E.GL_SECONDARY_COLOR_ARRAY_TYPE, E.GL_TEXTURE_COORD_ARRAY_SIZE,
                            E.GL_TEXTURE_COORD_ARRAY_TYPE, E.GL_CLIENT_ACTIVE_TEXTURE,
                            E.GL_ARRAY_BUFFER_BINDING, E.GL_VERTEX_ARRAY)]]
    steps = [
        lambda: g.glVertexPointer(3, E.GL_FLOAT, -4, a),          # INVALID_VALUE, and still set
        lambda: g.glVertexPointer(3, E.GL_FLOAT, 4000, a),        # above GL_MAX_VERTEX_ATTRIB_STRIDE
        lambda: g.glVertexPointer(3, E.GL_FLOAT, 2048, a),
        lambda: g.glVertexPointer(1, E.GL_FLOAT, 0, a),
        lambda: g.glVertexPointer(3, E.GL_BYTE, 0, a),
        lambda: g.glVertexPointer(1, E.GL_BYTE, -4, a),
        lambda: g.glVertexPointer(4, E.GL_UNSIGNED_BYTE, 0, a),
        lambda: g.glVertexPointer(2, E.GL_SHORT, 6, a),
        lambda: g.glColorPointer(2, E.GL_FLOAT, 0, a),
        lambda: g.glColorPointer(5, E.GL_FLOAT, 0, a),
        lambda: g.glColorPointer(3, E.GL_UNSIGNED_SHORT, 8, a),
        lambda: g.glColorPointer(E.GL_BGRA, E.GL_FLOAT, 0, a),          # INVALID_OPERATION
        lambda: g.glColorPointer(E.GL_BGRA, E.GL_UNSIGNED_BYTE, 0, a),  # size then reads GL_BGRA
        lambda: g.glTexCoordPointer(1, E.GL_BYTE, 0, a),
        lambda: g.glTexCoordPointer(1, E.GL_FLOAT, 0, a),
        lambda: g.glNormalPointer(E.GL_UNSIGNED_BYTE, 0, a),
        lambda: g.glNormalPointer(E.GL_SHORT, 12, a),
        lambda: g.glFogCoordPointer(E.GL_INT, 0, a),
        lambda: g.glFogCoordPointer(E.GL_DOUBLE, 16, a),
        lambda: g.glSecondaryColorPointer(2, E.GL_FLOAT, 0, a),
        lambda: g.glSecondaryColorPointer(4, E.GL_UNSIGNED_BYTE, 4, a),
        lambda: g.glClientActiveTexture(E.GL_TEXTURE0 + 7),
        lambda: g.glClientActiveTexture(E.GL_TEXTURE0 + 8),
        lambda: g.glClientActiveTexture(0x1234),
        lambda: g.glClientActiveTexture(E.GL_TEXTURE0 + 3),
        lambda: g.glTexCoordPointer(3, E.GL_SHORT, 12, a),
        lambda: g.glEnableClientState(E.GL_TEXTURE_COORD_ARRAY),
        lambda: g.glClientActiveTexture(E.GL_TEXTURE0),
        lambda: g.glEnableClientState(E.GL_TEXTURE_2D),
        lambda: g.glEnableClientState(E.GL_FOG_COORD_ARRAY),
        lambda: g.glEnableClientState(E.GL_VERTEX_ARRAY),
        lambda: g.glDisableClientState(0x1234),
        lambda: g.glInterleavedArrays(0x1234, -1, None),
        lambda: g.glInterleavedArrays(0x1234, 0, None),
    ]
    for step in steps:
        step()
        out.append([g.glGetError()] + [gi(p) for p in (
            E.GL_VERTEX_ARRAY_SIZE, E.GL_VERTEX_ARRAY_TYPE, E.GL_VERTEX_ARRAY_STRIDE, E.GL_COLOR_ARRAY_SIZE,
            E.GL_COLOR_ARRAY_TYPE, E.GL_COLOR_ARRAY_STRIDE, E.GL_TEXTURE_COORD_ARRAY_SIZE,
            E.GL_TEXTURE_COORD_ARRAY_TYPE, E.GL_TEXTURE_COORD_ARRAY_STRIDE, E.GL_NORMAL_ARRAY_TYPE,
            E.GL_NORMAL_ARRAY_STRIDE, E.GL_FOG_COORD_ARRAY_TYPE, E.GL_FOG_COORD_ARRAY_STRIDE,
            E.GL_SECONDARY_COLOR_ARRAY_SIZE, E.GL_SECONDARY_COLOR_ARRAY_STRIDE, E.GL_CLIENT_ACTIVE_TEXTURE,
            E.GL_TEXTURE_COORD_ARRAY, E.GL_FOG_COORD_ARRAY, E.GL_VERTEX_ARRAY)])
    return out


@pytest.mark.mesa
def test_pointer_errors_and_state_match_mesa(mesa):
    ours, theirs = S.run_both(_errors_pointers)
    assert ours == theirs


def _interleaved_state(g):
    out = []
    data = np.arange(64, dtype=np.float32)
    for fmt in (E.GL_V2F, E.GL_V3F, E.GL_C4UB_V2F, E.GL_C4UB_V3F, E.GL_C3F_V3F, E.GL_N3F_V3F, E.GL_C4F_N3F_V3F,
                E.GL_T2F_V3F, E.GL_T4F_V4F, E.GL_T2F_C4UB_V3F, E.GL_T2F_C3F_V3F, E.GL_T2F_N3F_V3F,
                E.GL_T2F_C4F_N3F_V3F, E.GL_T4F_C4F_N3F_V4F):
        for stride in (0, 64):
            g.glInterleavedArrays(fmt, stride, data)
            out.append([g.glGetError()] + [int(np.asarray(g.glGetIntegerv(p))) for p in (
                E.GL_VERTEX_ARRAY, E.GL_VERTEX_ARRAY_SIZE, E.GL_VERTEX_ARRAY_STRIDE, E.GL_COLOR_ARRAY,
                E.GL_COLOR_ARRAY_SIZE, E.GL_COLOR_ARRAY_TYPE, E.GL_COLOR_ARRAY_STRIDE, E.GL_NORMAL_ARRAY,
                E.GL_NORMAL_ARRAY_STRIDE, E.GL_TEXTURE_COORD_ARRAY, E.GL_TEXTURE_COORD_ARRAY_SIZE,
                E.GL_TEXTURE_COORD_ARRAY_STRIDE, E.GL_INDEX_ARRAY, E.GL_EDGE_FLAG_ARRAY)])
    return out


@pytest.mark.mesa
def test_interleaved_arrays_state_all_14_formats(mesa):
    ours, theirs = S.run_both(_interleaved_state)
    assert ours == theirs


def _interleaved_pixels(g):
    """Each format's vertices drawn as a triangle fan: colours, texcoords and positions from the layout."""
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(-1, 1, -1, 1, -1, 1)
    tex = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, tex)
    img = np.random.default_rng(2).integers(0, 256, (8, 8, 4), dtype=np.int64).astype(np.uint8)
    g.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 8, 8, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, img)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST)
    g.glEnable(E.GL_TEXTURE_2D)
    rng = np.random.default_rng(4)
    out = []
    layouts = {E.GL_C4UB_V3F: ("c4ub", "v3"), E.GL_T2F_C4UB_V3F: ("t2", "c4ub", "v3"),
               E.GL_T2F_C3F_V3F: ("t2", "c3", "v3"), E.GL_T4F_C4F_N3F_V4F: ("t4", "c4", "n3", "v4"),
               E.GL_C3F_V3F: ("c3", "v3"), E.GL_T2F_V3F: ("t2", "v3"), E.GL_V2F: ("v2",)}
    corners = np.array([[-0.8, -0.7], [0.9, -0.6], [0.7, 0.8], [-0.6, 0.9]], np.float32)
    for fmt, parts in layouts.items():
        fields = []
        for p in parts:
            k = int(p[1])
            fields.append((p, "u1" if p.endswith("ub") else "<f4", k))
        rec = np.zeros(4, dtype=[(f, t, k) for f, t, k in fields])
        for f, t, k in fields:
            if f.startswith("v"):
                v = np.zeros((4, k), np.float32)
                v[:, :2] = corners
                if k == 4:
                    v[:, 3] = 1
                rec[f] = v
            elif t == "u1":
                rec[f] = rng.integers(0, 256, (4, k))
            else:
                rec[f] = rng.random((4, k))
        g.glClear(E.GL_COLOR_BUFFER_BIT)
        g.glInterleavedArrays(fmt, 0, rec.view(np.uint8).reshape(-1))
        g.glDrawArrays(E.GL_TRIANGLE_FAN, 0, 4)
        out.append(np.frombuffer(g.glReadPixels(0, 0, 16, 16, E.GL_RGBA, E.GL_UNSIGNED_BYTE), np.uint8))
    out.append(g.glGetError())
    return out


@pytest.mark.mesa
def test_interleaved_arrays_draw_pixel_exact(mesa):
    ours, theirs = S.run_both(_interleaved_pixels)
    assert ours == theirs


def _buffer_errors(g):
    out = []
    b = g.glGenBuffers(1)
    out += [int(b), g.glIsBuffer(b)]
    g.glBindBuffer(E.GL_ARRAY_BUFFER, b)
    out += [g.glIsBuffer(b), g.glGetError(), [int(v) for v in np.asarray(g.glGenBuffers(3)).reshape(-1)]]
    g.glBindBuffer(E.GL_ARRAY_BUFFER, 77)
    out += [g.glGetError(), g.glIsBuffer(77), int(g.glGenBuffers(1))]
    g.glBindBuffer(0x1234, b)
    out.append(g.glGetError())
    g.glBindBuffer(E.GL_ARRAY_BUFFER, b)
    for args in ((-1, None, E.GL_STATIC_DRAW), (16, None, 0x1234), (-1, None, 0x1234)):
        g.glBufferData(E.GL_ARRAY_BUFFER, *args)
        out.append(g.glGetError())
    g.glBufferData(0x1234, 16, None, E.GL_STATIC_DRAW)
    out.append(g.glGetError())
    g.glBufferData(E.GL_ARRAY_BUFFER, 16, None, E.GL_STATIC_DRAW)
    out.append(np.asarray(g.glGetBufferSubData(E.GL_ARRAY_BUFFER, 0, 16)))
    g.glBufferData(E.GL_ARRAY_BUFFER, np.arange(8, dtype=np.float32), E.GL_DYNAMIC_DRAW)
    out += [g.glGetError(), g.glGetBufferParameteriv(E.GL_ARRAY_BUFFER, E.GL_BUFFER_SIZE),
            g.glGetBufferParameteriv(E.GL_ARRAY_BUFFER, E.GL_BUFFER_USAGE),
            g.glGetBufferParameteriv(E.GL_ARRAY_BUFFER, E.GL_BUFFER_ACCESS),
            g.glGetBufferParameteriv(E.GL_ARRAY_BUFFER, E.GL_BUFFER_MAPPED)]
    g.glBufferSubData(E.GL_ARRAY_BUFFER, 28, np.arange(2, dtype=np.float32))
    out.append(g.glGetError())
    g.glBufferSubData(E.GL_ARRAY_BUFFER, -4, np.arange(1, dtype=np.float32))
    out.append(g.glGetError())
    g.glBufferSubData(E.GL_ARRAY_BUFFER, 4, np.arange(1, dtype=np.float32) + 9)
    g.glBufferSubData(E.GL_ARRAY_BUFFER, 8, 4, b"\x01\x02\x03\x04")
    out += [g.glGetError(), np.asarray(g.glGetBufferSubData(E.GL_ARRAY_BUFFER, 0, 32))]
    g.glGetBufferSubData(E.GL_ARRAY_BUFFER, 30, 4)
    out.append(g.glGetError())
    g.glVertexPointer(2, E.GL_FLOAT, 0, ctypes.c_void_p(8))
    out += [g.glGetError(), g.glGetIntegerv(E.GL_VERTEX_ARRAY_BUFFER_BINDING),
            g.glGetIntegerv(E.GL_ARRAY_BUFFER_BINDING)]
    g.glDeleteBuffers(1, [b])
    out += [g.glGetError(), g.glGetIntegerv(E.GL_ARRAY_BUFFER_BINDING),
            g.glGetIntegerv(E.GL_VERTEX_ARRAY_BUFFER_BINDING), g.glIsBuffer(b)]
    g.glBindBuffer(E.GL_ARRAY_BUFFER, 0)
    g.glBufferData(E.GL_ARRAY_BUFFER, 16, None, E.GL_STATIC_DRAW)
    out.append(g.glGetError())
    g.glBufferSubData(E.GL_ARRAY_BUFFER, 0, np.arange(1, dtype=np.float32))
    out.append(g.glGetError())
    g.glDeleteBuffers(-1, [b])
    out += [g.glGetError(), g.glIsBuffer(0)]
    eb = g.glGenBuffers(1)
    g.glBindBuffer(E.GL_ELEMENT_ARRAY_BUFFER, eb)
    out.append(g.glGetIntegerv(E.GL_ELEMENT_ARRAY_BUFFER_BINDING))
    return out


@pytest.mark.mesa
def test_buffer_object_errors_and_state_match_mesa(mesa):
    ours, theirs = S.run_both(_buffer_errors)
    assert ours == theirs


def _draw_errors(g):
    out = []
    a = np.zeros(64, np.float32)
    g.glEnableClientState(E.GL_VERTEX_ARRAY)
    g.glVertexPointer(2, E.GL_FLOAT, 0, a)
    calls = [
        lambda: g.glDrawArrays(E.GL_TRIANGLES, 0, -1),
        lambda: g.glDrawArrays(0xF, 0, 3),
        lambda: g.glDrawArrays(0xF, 0, -3),
        lambda: g.glDrawArrays(0xE, 0, 3),             # GL_PATCHES without tessellation
        lambda: g.glDrawArrays(E.GL_TRIANGLES, 0, 0),
        lambda: g.glDrawElements(E.GL_TRIANGLES, 3, E.GL_INT, np.zeros(3, np.int32)),
        lambda: g.glDrawElements(E.GL_TRIANGLES, -3, E.GL_INT, np.zeros(3, np.int32)),
        lambda: g.glDrawElements(0xE, 3, E.GL_INT, np.zeros(3, np.int32)),
        lambda: g.glDrawElements(0xF, 3, E.GL_INT, np.zeros(3, np.int32)),
        lambda: g.glDrawElements(E.GL_TRIANGLES, 3, E.GL_UNSIGNED_BYTE, np.zeros(3, np.uint8)),
        lambda: g.glDrawRangeElements(E.GL_TRIANGLES, 5, 2, 3, E.GL_UNSIGNED_INT, np.zeros(3, np.uint32)),
        lambda: g.glDrawRangeElements(E.GL_TRIANGLES, 5, 2, 3, E.GL_INT, np.zeros(3, np.uint32)),
        lambda: g.glDrawRangeElements(E.GL_TRIANGLES, 0, 2, -1, E.GL_INT, np.zeros(3, np.uint32)),
        lambda: g.glDrawRangeElements(E.GL_TRIANGLES, 0, 2, 3, E.GL_INT, np.zeros(3, np.uint32)),
        lambda: (g.glBegin(E.GL_TRIANGLES), g.glVertexPointer(3, E.GL_FLOAT, 0, a), g.glEnd()),
        lambda: (g.glBegin(E.GL_TRIANGLES), g.glEnableClientState(E.GL_COLOR_ARRAY), g.glEnd()),
        lambda: (g.glBegin(E.GL_TRIANGLES), g.glDrawArrays(E.GL_TRIANGLES, 0, 0), g.glEnd()),
        lambda: (g.glBegin(E.GL_TRIANGLES), g.glClientActiveTexture(E.GL_TEXTURE1), g.glEnd()),
        lambda: (g.glBegin(E.GL_TRIANGLES), g.glGenBuffers(1), g.glEnd()),
        lambda: (g.glBegin(E.GL_TRIANGLES), g.glArrayElement(0), g.glEnd()),
    ]
    for c in calls:
        c()
        out.append([g.glGetError(), g.glGetIntegerv(E.GL_CLIENT_ACTIVE_TEXTURE), g.glGetBooleanv(E.GL_COLOR_ARRAY)])
    return out


@pytest.mark.mesa
def test_draw_errors_match_mesa(mesa):
    ours, theirs = S.run_both(_draw_errors)
    assert ours == theirs


def _element_buffer_offsets(g):
    """Indices from an element buffer at an offset; misaligned and past-the-end offsets draw nothing."""
    g.glMatrixMode(E.GL_PROJECTION)
    g.glOrtho(-1, 1, -1, 1, -1, 1)
    pos = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1], [0, -1], [0, 1]], np.float32) * 0.9
    col = np.array([[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [0, 0, 0, 255], [255, 255, 0, 255],
                    [0, 255, 255, 255]], np.uint8)
    vb = g.glGenBuffers(1)
    g.glBindBuffer(E.GL_ARRAY_BUFFER, vb)
    g.glBufferData(E.GL_ARRAY_BUFFER, pos.tobytes() + col.tobytes(), E.GL_STATIC_DRAW)
    g.glEnableClientState(E.GL_VERTEX_ARRAY)
    g.glEnableClientState(E.GL_COLOR_ARRAY)
    g.glVertexPointer(2, E.GL_FLOAT, 0, None)
    g.glColorPointer(4, E.GL_UNSIGNED_BYTE, 0, ctypes.c_void_p(pos.nbytes))
    eb = g.glGenBuffers(1)
    g.glBindBuffer(E.GL_ELEMENT_ARRAY_BUFFER, eb)
    g.glBufferData(E.GL_ELEMENT_ARRAY_BUFFER, np.array([9, 0, 1, 2, 3, 0, 4, 5, 2], np.uint16), E.GL_STATIC_DRAW)
    out = []
    for mode, count, offset in ((E.GL_QUADS, 4, 2), (E.GL_TRIANGLES, 3, 6), (E.GL_TRIANGLES, 3, 3),
                                (E.GL_TRIANGLES, 3, 20), (E.GL_QUAD_STRIP, 4, 10), (E.GL_POLYGON, 5, 8)):
        g.glClear(E.GL_COLOR_BUFFER_BIT)
        g.glDrawElements(mode, count, E.GL_UNSIGNED_SHORT, ctypes.c_void_p(offset))
        out.append([g.glGetError(), np.frombuffer(g.glReadPixels(0, 0, 16, 16, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
                                                   np.uint8)])
    return out


@pytest.mark.mesa
def test_element_buffer_offsets_match_mesa(mesa):
    ours, theirs = S.run_both(_element_buffer_offsets)
    assert ours == theirs


def test_client_array_is_read_at_draw_time(soft):
    """GL reads client memory when it draws: an array changed after glVertexPointer draws the new data."""
    g = soft
    g.glMatrixMode(E.GL_PROJECTION)
    g.glOrtho(0, 64, 0, 64, -1, 1)
    pos = np.zeros((3, 2), np.float32)
    g.glEnableClientState(E.GL_VERTEX_ARRAY)
    g.glVertexPointer(2, E.GL_FLOAT, 0, pos)
    pos[:] = [[0, 0], [64, 0], [0, 64]]
    g.glDrawArrays(E.GL_TRIANGLES, 0, 3)
    img = np.frombuffer(g.glReadPixels(0, 0, 64, 64, E.GL_RGBA, E.GL_UNSIGNED_BYTE), np.uint8)
    assert img.reshape(64, 64, 4)[1, 1].tolist() == [255, 255, 255, 255]


def test_python_errors_for_undefined_client_data(soft):
    g = soft
    g.glEnableClientState(E.GL_VERTEX_ARRAY)
    with pytest.raises(TypeError):
        g.glVertexPointer(2, E.GL_FLOAT, 0, 16)  # an int pointer is ambiguous in PyOpenGL
    g.glVertexPointer(2, E.GL_FLOAT, 0, np.zeros(4, np.float32))
    with pytest.raises(ValueError):
        g.glDrawArrays(E.GL_TRIANGLES, 0, 3)  # reads past the 2 vertices given
    b = g.glGenBuffers(1)
    g.glBindBuffer(E.GL_ARRAY_BUFFER, b)
    with pytest.raises(TypeError):
        g.glVertexPointer(2, E.GL_FLOAT, 0, np.zeros(4, np.float32))  # client data with a buffer bound
    assert g.glGetError() == 0


@pytest.mark.mesa
@pytest.mark.parametrize("name", [n for n in S.attribute_scripts() if not n.endswith("-list")])
def test_normal_fog_secondary_arrays_match_mesa(mesa, name):
    """Normal arrays through SPHERE_MAP texgen, fog-coordinate arrays through GL_FOG_COORD fog, secondary
    colours through GL_COLOR_SUM: pixels, errors and the current normal after glArrayElement."""
    ours, theirs = S.run_both(S.attribute_scripts()[name], 32, 32)
    assert ours == theirs


def _every_binding_point(g):
    from pygl_soft.core.buffer_calls import BUFFER_TARGETS, _PIXEL_TARGETS

    out = []
    names = g.glGenBuffers(len(BUFFER_TARGETS))
    for (target, pname), name in zip(BUFFER_TARGETS.items(), names):
        if target in _PIXEL_TARGETS:
            continue  # not modelled (NotImplementedError)
        g.glBindBuffer(target, int(name))
        out.append([target, g.glGetError(), g.glGetIntegerv(pname)])
    return out


@pytest.mark.mesa
def test_every_buffer_binding_point_matches_mesa(mesa):
    ours, theirs = S.run_both(_every_binding_point)
    assert ours == theirs
