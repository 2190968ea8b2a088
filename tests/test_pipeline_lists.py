"""Display lists against Mesa llvmpipe (core/list_calls.py, conformance/scenes_arrays.py).

* the list paths of the textured scenes (COMPILE then glCallList,
  COMPILE_AND_EXECUTE, draws from arrays compiled into a list, one list per
  row called by glCallLists with glListBase and GL_2_BYTES names), pixel-exact;
* nesting (GL_MAX_LIST_NESTING), names (glGenLists, glIsList, glDeleteLists),
  glCallLists with every name type, which calls execute at once inside
  glNewList, compile-time errors, the unpack state of a compiled
  glTexImage2D, the current colour after a list: the same calls on both
  devices, every result compared.
"""
import numpy as np
import pytest

from conformance import scenes_arrays as S
from pygl_soft.core import enums as E
from pygl_soft.core.list_calls import COMPILED

LIST_PATHS = ("list_compile", "list_compile_execute", "list_arrays", "list_call_lists")


@pytest.mark.mesa
@pytest.mark.parametrize("case", [c for c in S.path_cases() if c.path in LIST_PATHS], ids=lambda c: c.id)
def test_list_scene_pixel_exact(mesa, case):
    fig = S.run_case(case)
    assert fig.errors == (0, 0)
    assert fig.exact == fig.pixels, str(fig)


def nesting(g):
    g.glNewList(1, E.GL_COMPILE); g.glTranslatef(1, 0, 0); g.glCallList(1); g.glEndList()
    g.glMatrixMode(E.GL_MODELVIEW); g.glLoadIdentity(); g.glCallList(1)
    return [g.glGetFloatv(E.GL_MODELVIEW_MATRIX)[3][0], g.glGetError()]
def islist_during(g):
    g.glNewList(7, E.GL_COMPILE); a = g.glIsList(7); l = g.glGetIntegerv(E.GL_LIST_INDEX); g.glEndList(); return [a, l, g.glIsList(7), g.glGetError()]
def compile_errors(g):
    out = []
    g.glNewList(2, E.GL_COMPILE); g.glDrawArrays(20, 0, 3); g.glDrawArrays(E.GL_TRIANGLES, 0, -1); g.glEndList(); out.append(g.glGetError())
    g.glCallList(2); out += [g.glGetError(), g.glGetError()]
    g.glNewList(3, E.GL_COMPILE_AND_EXECUTE); g.glDrawArrays(20, 0, 3); g.glEndList(); out.append(g.glGetError())
    g.glCallList(3); out.append(g.glGetError())
    g.glNewList(4, E.GL_COMPILE); g.glDrawElements(E.GL_TRIANGLES, 3, E.GL_INT, np.zeros(3, np.int32)); g.glEndList(); out.append(g.glGetError())
    g.glCallList(4); out.append(g.glGetError())
    g.glNewList(5, E.GL_COMPILE); g.glEnable(0x1234); g.glEndList(); out.append(g.glGetError()); g.glCallList(5); out.append(g.glGetError())
    g.glCallList(0); out.append(g.glGetError())
    g.glNewList(6, E.GL_COMPILE); g.glCallList(0); g.glEndList(); g.glCallList(6); out.append(g.glGetError())
    return out
def immediate_in_list(g):
    out = []
    g.glNewList(1, E.GL_COMPILE)
    t = g.glGenTextures(1); out.append(int(t)); out.append(g.glIsTexture(t)); out.append(g.glGetError())
    g.glEnable(0x1234); out.append(g.glGetError())
    g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 2); out.append(g.glGetIntegerv(E.GL_UNPACK_ALIGNMENT))
    g.glEnable(E.GL_DEPTH_TEST); out.append(g.glIsEnabled(E.GL_DEPTH_TEST))
    g.glEndList(); g.glCallList(1); out.append(g.glIsEnabled(E.GL_DEPTH_TEST)); out.append(g.glGetError())
    return out
def call_lists_types(g):
    out = []
    base = g.glGenLists(10); out.append(base)
    for k in range(10):
        g.glNewList(base + k, E.GL_COMPILE); g.glTranslatef(float(2 ** k), 0, 0); g.glEndList()
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glListBase(base)
    cases = [(E.GL_BYTE, np.array([1, 3], np.int8)), (E.GL_UNSIGNED_BYTE, np.array([0, 9], np.uint8)),
             (E.GL_SHORT, np.array([2, 4], np.int16)), (E.GL_UNSIGNED_SHORT, np.array([5], np.uint16)),
             (E.GL_INT, np.array([6, 7], np.int32)), (E.GL_UNSIGNED_INT, np.array([8], np.uint32)),
             (E.GL_FLOAT, np.array([2.7, 1.2, -0.5], np.float32)), (E.GL_2_BYTES, np.array([0, 3, 0, 1], np.uint8)),
             (E.GL_3_BYTES, np.array([0, 0, 4], np.uint8)), (E.GL_4_BYTES, np.array([0, 0, 0, 5, 0, 0, 0, 6], np.uint8))]
    for t, arr in cases:
        n = {E.GL_2_BYTES: 2, E.GL_3_BYTES: 3, E.GL_4_BYTES: 4}.get(t, 1)
        g.glLoadIdentity(); g.glCallLists(arr.size // n, t, arr)
        out.append([t, g.glGetFloatv(E.GL_MODELVIEW_MATRIX)[3][0], g.glGetError()])
    g.glLoadIdentity(); g.glCallLists(b"\x01\x02"); out.append(g.glGetFloatv(E.GL_MODELVIEW_MATRIX)[3][0])
    g.glLoadIdentity(); g.glCallLists(np.array([3, 4], np.uint32)); out.append(g.glGetFloatv(E.GL_MODELVIEW_MATRIX)[3][0])
    g.glCallLists(1, E.GL_DOUBLE, np.zeros(1)); out.append(g.glGetError())
    g.glCallLists(-1, E.GL_DOUBLE, np.zeros(1)); out.append(g.glGetError())
    g.glListBase(base + 100); g.glLoadIdentity(); g.glCallLists(1, E.GL_BYTE, np.array([-100 + 2], np.int8)); out.append(g.glGetFloatv(E.GL_MODELVIEW_MATRIX)[3][0])
    g.glDeleteLists(base, 3); out += [g.glIsList(base), g.glIsList(base + 3), g.glGetError()]
    return out
def texupload_unpack(g):
    t = g.glGenTextures(1); g.glBindTexture(E.GL_TEXTURE_2D, t)
    g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 1)
    data = np.arange(3 * 3 * 3, dtype=np.uint8)
    g.glNewList(1, E.GL_COMPILE); g.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGB8, 3, 3, 0, E.GL_RGB, E.GL_UNSIGNED_BYTE, data); g.glEndList()
    g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 8)
    g.glCallList(1)
    g.glPixelStorei(E.GL_PACK_ALIGNMENT, 1)
    img = g.glGetTexImage(E.GL_TEXTURE_2D, 0, E.GL_RGB, E.GL_UNSIGNED_BYTE)
    return [np.frombuffer(img, np.uint8) if isinstance(img, bytes) else np.asarray(img).reshape(-1), g.glGetIntegerv(E.GL_UNPACK_ALIGNMENT), g.glGetError()]
def current_after(g):
    g.glEnableClientState(E.GL_VERTEX_ARRAY); g.glEnableClientState(E.GL_COLOR_ARRAY)
    g.glVertexPointer(2, E.GL_FLOAT, 0, np.array([0, 0, 1, 0, 0, 1], np.float32))
    g.glColorPointer(4, E.GL_UNSIGNED_BYTE, 0, np.array([255, 0, 0, 255, 0, 255, 0, 255, 10, 20, 30, 40], np.uint8))
    out = [g.glGetFloatv(E.GL_CURRENT_COLOR)]
    g.glDrawArrays(E.GL_TRIANGLES, 0, 3); out.append(g.glGetFloatv(E.GL_CURRENT_COLOR))
    g.glNewList(1, E.GL_COMPILE); g.glDrawArrays(E.GL_TRIANGLES, 0, 3); g.glEndList(); out.append(g.glGetFloatv(E.GL_CURRENT_COLOR))
    g.glCallList(1); out.append(g.glGetFloatv(E.GL_CURRENT_COLOR))
    g.glColor4f(0.5, 0.5, 0.5, 0.5); g.glArrayElement(2); out.append(g.glGetFloatv(E.GL_CURRENT_COLOR))
    out.append(g.glGetError())
    return out


SCRIPTS = [nesting, islist_during, compile_errors, immediate_in_list, call_lists_types, texupload_unpack,
           current_after]


@pytest.mark.mesa
@pytest.mark.parametrize("script", SCRIPTS, ids=lambda f: f.__name__)
def test_list_behaviour_matches_mesa(mesa, script):
    ours, theirs = S.run_both(script)
    assert ours == theirs


def names_and_errors(g):
    out = [g.glGetIntegerv(E.GL_MAX_LIST_NESTING), g.glGetIntegerv(E.GL_LIST_BASE),
           g.glGetIntegerv(E.GL_LIST_INDEX), g.glGetIntegerv(E.GL_LIST_MODE)]
    g.glNewList(0, E.GL_COMPILE)
    out.append(g.glGetError())
    g.glNewList(1, 0x1234)
    out.append(g.glGetError())
    g.glNewList(0, 0x1234)
    out.append(g.glGetError())
    g.glEndList()
    out.append(g.glGetError())
    g.glNewList(5, E.GL_COMPILE_AND_EXECUTE)
    g.glNewList(6, E.GL_COMPILE)
    out += [g.glGetError(), g.glGetIntegerv(E.GL_LIST_INDEX), g.glGetIntegerv(E.GL_LIST_MODE)]
    g.glEndList()
    out += [g.glGetError(), g.glIsList(5), g.glIsList(6)]
    out += [g.glGenLists(3), g.glGenLists(0), g.glGetError(), g.glGenLists(-1), g.glGetError()]
    out += [g.glIsList(7), g.glIsList(9), g.glIsList(10), g.glIsList(0)]
    g.glDeleteLists(1, -1)
    out.append(g.glGetError())
    g.glDeleteLists(7, 0)
    out += [g.glGetError(), g.glIsList(7)]
    g.glDeleteLists(6, 2)
    out += [g.glGetError(), g.glIsList(6), g.glIsList(7), g.glIsList(8)]
    g.glCallList(999)
    out.append(g.glGetError())
    g.glBegin(E.GL_TRIANGLES)
    g.glNewList(9, E.GL_COMPILE)
    g.glEnd()
    out += [g.glGetError(), g.glGetIntegerv(E.GL_LIST_INDEX)]
    g.glBegin(E.GL_TRIANGLES)
    g.glCallList(5)  # allowed between glBegin and glEnd
    g.glEnd()
    out.append(g.glGetError())
    g.glListBase(0xFFFFFFFF)
    out.append(g.glGetIntegerv(E.GL_LIST_BASE))
    out.append(g.glGenLists(2))
    return out


@pytest.mark.mesa
def test_names_and_errors_match_mesa(mesa):
    ours, theirs = S.run_both(names_and_errors)
    assert ours == theirs


def matrices_and_state_in_lists(g):
    """State calls compiled and replayed: matrices, enables, texture environment, nested lists."""
    out = []
    g.glNewList(1, E.GL_COMPILE)
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(-2, 2, -1, 1, -3, 3)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glPushMatrix()
    g.glRotatef(30, 0, 0, 1)
    g.glEndList()
    g.glNewList(2, E.GL_COMPILE)
    g.glCallList(1)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_REPLACE)
    g.glEnable(E.GL_DEPTH_TEST)
    g.glActiveTexture(E.GL_TEXTURE2)
    g.glEndList()
    out += [g.glGetFloatv(E.GL_PROJECTION_MATRIX), g.glGetIntegerv(E.GL_MODELVIEW_STACK_DEPTH),
            g.glIsEnabled(E.GL_DEPTH_TEST), g.glGetIntegerv(E.GL_ACTIVE_TEXTURE)]
    g.glCallList(2)
    out += [g.glGetFloatv(E.GL_PROJECTION_MATRIX), g.glGetFloatv(E.GL_MODELVIEW_MATRIX),
            g.glGetIntegerv(E.GL_MODELVIEW_STACK_DEPTH), g.glIsEnabled(E.GL_DEPTH_TEST),
            g.glGetIntegerv(E.GL_ACTIVE_TEXTURE), g.glGetTexEnviv(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE),
            g.glGetError()]
    g.glActiveTexture(E.GL_TEXTURE0)
    g.glNewList(3, E.GL_COMPILE_AND_EXECUTE)
    g.glPopMatrix()
    g.glPopMatrix()  # underflow: raised now and when the list runs
    g.glEndList()
    out += [g.glGetError(), g.glGetIntegerv(E.GL_MODELVIEW_STACK_DEPTH)]
    g.glCallList(3)
    out += [g.glGetError(), g.glGetIntegerv(E.GL_MODELVIEW_STACK_DEPTH)]
    return out


@pytest.mark.mesa
def test_state_calls_in_lists_match_mesa(mesa):
    ours, theirs = S.run_both(matrices_and_state_in_lists)
    assert ours == theirs


def test_compiled_set_follows_mesa_dispatch():
    for name in ("glBegin", "glEnd", "glVertex3f", "glColor4ub", "glTexCoord2f", "glMultiTexCoord2f",
                 "glBindTexture", "glTexImage2D", "glTexParameteri", "glEnable", "glMatrixMode", "glCallList",
                 "glCallLists", "glListBase", "glDrawArrays", "glDrawElements", "glArrayElement", "glActiveTexture"):
        assert name in COMPILED, name
    for name in ("glNewList", "glEndList", "glGenLists", "glIsList", "glDeleteLists", "glGenTextures",
                 "glDeleteTextures", "glGetIntegerv", "glGetError", "glIsEnabled", "glPixelStorei", "glReadPixels",
                 "glVertexPointer", "glEnableClientState", "glClientActiveTexture", "glInterleavedArrays",
                 "glGenBuffers", "glBindBuffer", "glBufferData", "glGenerateMipmap", "glTexStorage2D"):
        assert name not in COMPILED, name


def test_list_calls_stay_out_of_the_call_log(soft):
    """The replay on Mesa compiles the same list: only the application's own calls are logged."""
    import pygl_soft

    g = soft
    g.glNewList(1, E.GL_COMPILE)
    g.glTranslatef(1, 2, 3)
    g.glEndList()
    g.glCallList(1)
    g.glCallList(1)
    names = [n for n, _ in pygl_soft.current_context().call_log]
    assert names == ["glNewList", "glTranslatef", "glEndList", "glCallList", "glCallList"]
    assert g.glGetFloatv(E.GL_MODELVIEW_MATRIX)[3][:3].tolist() == [2.0, 4.0, 6.0]


@pytest.mark.mesa
@pytest.mark.parametrize("name", [n for n in S.attribute_scripts() if n.endswith("-list")])
def test_attribute_arrays_compiled_into_lists_match_mesa(mesa, name):
    """Normal / fog-coordinate / secondary-colour arrays read when a glDrawElements is compiled."""
    ours, theirs = S.run_both(S.attribute_scripts()[name], 32, 32)
    assert ours == theirs


def colour_from_run_time(g):
    """A list compiled from arrays without a colour array uses the colour current when it runs."""
    g.glMatrixMode(E.GL_PROJECTION)
    g.glOrtho(-1, 1, -1, 1, -1, 1)
    g.glEnableClientState(E.GL_VERTEX_ARRAY)
    g.glVertexPointer(2, E.GL_FLOAT, 0, np.array([-1, -1, 1, -1, 1, 1, -1, 1], np.float32))
    g.glColor4f(1, 0, 0, 1)
    g.glNewList(1, E.GL_COMPILE)
    g.glDrawArrays(E.GL_QUADS, 0, 4)
    g.glEndList()
    g.glColor4f(0, 0.5, 1, 1)
    g.glCallList(1)
    return [np.frombuffer(g.glReadPixels(0, 0, 4, 4, E.GL_RGBA, E.GL_UNSIGNED_BYTE), np.uint8), g.glGetError()]


@pytest.mark.mesa
def test_list_without_colour_array_uses_current_colour(mesa):
    ours, theirs = S.run_both(colour_from_run_time)
    assert ours == theirs
    assert ours[0][:4] == [0, 128, 255, 255]


def compile_and_execute_defers_vertices(g):
    """COMPILE_AND_EXECUTE runs a primitive when its vertex list closes: after glBegin the context is
    not inside glBegin/glEnd yet, so immediate calls answer normally (measured)."""
    out = []
    g.glNewList(1, E.GL_COMPILE_AND_EXECUTE)
    g.glBegin(E.GL_TRIANGLES)
    g.glGenTextures(1)
    out += [g.glGetError(), g.glGetIntegerv(E.GL_LIST_INDEX), g.glGetError()]
    g.glVertex2f(0, 0)
    g.glVertex2f(1, 0)
    g.glVertex2f(0, 1)
    g.glEnd()
    g.glEndList()
    out += [g.glGetError(), g.glGetIntegerv(E.GL_LIST_INDEX)]
    g.glNewList(2, E.GL_COMPILE)
    g.glBegin(E.GL_TRIANGLES)
    g.glEnable(E.GL_DEPTH_TEST)  # compiled; INVALID_OPERATION only when the list runs
    out.append(g.glGetError())
    g.glEnd()
    g.glEndList()
    out += [g.glGetError(), g.glIsEnabled(E.GL_DEPTH_TEST)]
    g.glCallList(2)
    out += [g.glGetError(), g.glIsEnabled(E.GL_DEPTH_TEST)]
    return out


@pytest.mark.mesa
def test_compile_and_execute_defers_vertex_commands(mesa):
    ours, theirs = S.run_both(compile_and_execute_defers_vertices)
    assert ours == theirs
    assert ours[1] == 1


def lists_inside_begin_end(g):
    """A list called between glBegin and glEnd: vertices join the primitive; a list that begins
    primitives is skipped whole with GL_INVALID_OPERATION (measured)."""
    g.glMatrixMode(E.GL_PROJECTION); g.glOrtho(0, 16, 0, 16, -1, 1)
    g.glNewList(1, E.GL_COMPILE)
    g.glBegin(E.GL_TRIANGLES); g.glColor3f(1, 0, 0); g.glVertex2f(0, 0); g.glVertex2f(16, 0); g.glVertex2f(0, 16); g.glEnd()
    g.glEndList()
    g.glNewList(2, E.GL_COMPILE)
    g.glColor3f(0, 0, 1); g.glVertex2f(16, 16)
    g.glEndList()
    out = []
    g.glBegin(E.GL_TRIANGLES); g.glColor3f(0, 1, 0); g.glVertex2f(16, 0); g.glCallList(1); g.glVertex2f(16, 16); g.glVertex2f(0, 16); g.glEnd()
    out.append(g.glGetError())
    out.append(np.frombuffer(g.glReadPixels(0, 0, 16, 16, E.GL_RGBA, E.GL_UNSIGNED_BYTE), np.uint8))
    g.glClear(E.GL_COLOR_BUFFER_BIT)
    g.glBegin(E.GL_TRIANGLES); g.glColor3f(0, 1, 0); g.glVertex2f(0, 0); g.glVertex2f(16, 0); g.glCallList(2); g.glEnd()
    out.append(g.glGetError()); out.append(g.glGetFloatv(E.GL_CURRENT_COLOR))
    out.append(np.frombuffer(g.glReadPixels(0, 0, 16, 16, E.GL_RGBA, E.GL_UNSIGNED_BYTE), np.uint8))
    return out


@pytest.mark.mesa
def test_lists_called_inside_begin_end_match_mesa(mesa):
    ours, theirs = S.run_both(lists_inside_begin_end)
    assert ours == theirs
