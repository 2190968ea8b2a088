"""glutReshapeWindow / glutFullScreen really resize the headless window, in freeglut's order (issue 5).

freeglut 3.4 on X11 without a window manager (pygl_soft/glut/window_work.py):
a request is sent to the server in the main loop's work step (glutGet
reports the new geometry from then on); the window's buffers take the
server's size at the next display after a frame ended (zeroed); the next
event step delivers the ConfigureNotify: the reshape callback (or
glViewport), then a redisplay. Checked against the real freeglut on Xvfb
(logs recorded below). Both backends resize the same way: pygl_soft's
Context.resize_window and, on Mesa, a new EGL pbuffer made current with the
same context.
"""
import json
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

import pygl_soft
from pygl_soft.core import enums as E
from pygl_soft.dropin.compare import compare

ROOT = Path(__file__).resolve().parents[1]

HEADER = """
    import sys
    from OpenGL.GL import *
    from OpenGL.GLUT import *
    def scene():
        glClearColor(0.1, 0.2, 0.3, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glBegin(GL_TRIANGLES)
        glColor3f(1.0, 0.5, 0.0); glVertex2f(-0.9, -0.9)
        glColor3f(0.0, 1.0, 0.5); glVertex2f(0.8, -0.7)
        glColor3f(0.5, 0.0, 1.0); glVertex2f(-0.3, 0.9)
        glEnd()
"""


def _program(tmp_path, body: str, name="prog.py") -> Path:
    path = tmp_path / name
    path.write_text(textwrap.dedent(HEADER) + textwrap.dedent(body))
    return path


def _log(program: Path, backend: str, frame: int, *options, mode: str) -> list:
    """Run ``program MODE`` on one backend up to ``frame`` (a fresh process) and return what it logged."""
    log = program.parent / "log.json"
    if log.exists():
        log.unlink()
    proc = subprocess.run([sys.executable, "-m", "pygl_soft.dropin.runner", "--backend", backend, "--frame",
                           str(frame), "--raw", str(program.parent / f"{backend}.npy"), *options, str(program),
                           mode], capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    return json.loads(log.read_text())


def _exact(program, frame, size, args=(), **kw):
    result = compare(program, list(args), frame, **kw)
    assert result.identical, str(result)
    assert result.size == size, str(result)


#: A program logging each reshape and display: glutGet's geometry and the extent of a full-window clear (the
#: size of the buffer drawn into). Mode "r": glutReshapeWindow(80, 50) from idle after frame 2; mode "f":
#: glutFullScreen before the main loop, then from idle glutLeaveFullScreen (after frame 3),
#: glutFullScreenToggle (7), glutReshapeWindow(70, 30) while full screen (10), glutPositionWindow(5, 7) (13).
GEOMETRY = """import json, os, sys
import numpy as np
from OpenGL.GL import *
from OpenGL.GLUT import *
if "real" in sys.argv:  # PyOpenGL's GLUT lacks it: freeglut's own
    glutLeaveFullScreen = __import__("ctypes").CDLL("libglut.so.3.12").glutLeaveFullScreen
mode = sys.argv[1]
log = []
frame = [0]
def note(*item):
    log.append(list(item))
    open("log.json", "w").write(json.dumps(log))
def reshape(w, h):
    note("reshape", frame[0], w, h)
    glViewport(0, 0, w, h)
def display():
    frame[0] += 1
    glClearColor(1.0, 0.0, 0.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glPixelStorei(GL_PACK_ALIGNMENT, 1)
    rgba = np.frombuffer(glReadPixels(0, 0, 128, 128, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8).reshape(128, 128, 4)
    ys, xs = np.nonzero(rgba[..., 0] == 255)  # what the clear reached: the buffer's size
    note("display", frame[0], glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT), glutGet(0x01FF),
         glutGet(GLUT_WINDOW_X), glutGet(GLUT_WINDOW_Y), int(xs.max()) + 1, int(ys.max()) + 1)
    glBegin(GL_TRIANGLES)  # something to compare: drawn with the viewport the last reshape set
    glColor3f(1.0, 0.5, 0.0); glVertex2f(-0.9, -0.9)
    glColor3f(0.0, 1.0, 0.5); glVertex2f(0.8, -0.7)
    glColor3f(0.5, 0.0, 1.0); glVertex2f(-0.3, 0.9)
    glEnd()
    glutSwapBuffers()
    if frame[0] >= 16 and "real" in sys.argv:
        os._exit(0)
def idle():
    f = frame[0]
    if mode == "r" and f == 2:
        glutReshapeWindow(80, 50)
    if mode == "f":
        if f == 3:
            glutLeaveFullScreen()
        elif f == 7:
            glutFullScreenToggle()
        elif f == 10:
            glutReshapeWindow(70, 30)
        elif f == 13:
            glutPositionWindow(5, 7)
    glutPostRedisplay()
glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE)
glutInitWindowSize(64, 48)
glutInitWindowPosition(3, 4)
glutCreateWindow(b"geometry")
note("screen", glutGet(GLUT_SCREEN_WIDTH), glutGet(GLUT_SCREEN_HEIGHT), glutGet(GLUT_SCREEN_WIDTH_MM),
     glutGet(GLUT_SCREEN_HEIGHT_MM))
if mode == "f":
    glutFullScreen()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutMainLoop()
"""

#: What GEOMETRY logged with the real freeglut 3.4.0 (Debian 12's libglut3.12, through PyOpenGL's GLX
#: platform, ``prog.py MODE real``) on ``Xvfb :77 -screen 0 96x72x24`` (no window manager), Mesa 22.3.
REAL_FREEGLUT = {
    "r": [
        ["screen", 96, 72, 24, 18],
        ["reshape", 0, 64, 48],
        ["display", 1, 64, 48, 0, 3, 4, 64, 48],
        ["display", 2, 64, 48, 0, 3, 4, 64, 48],
        ["display", 3, 80, 50, 0, 3, 4, 80, 50],
        ["reshape", 3, 80, 50],
        ["display", 4, 80, 50, 0, 3, 4, 80, 50],
        ["display", 5, 80, 50, 0, 3, 4, 80, 50],
        ["display", 6, 80, 50, 0, 3, 4, 80, 50],
        ["display", 7, 80, 50, 0, 3, 4, 80, 50],
        ["display", 8, 80, 50, 0, 3, 4, 80, 50],
        ["display", 9, 80, 50, 0, 3, 4, 80, 50],
        ["display", 10, 80, 50, 0, 3, 4, 80, 50],
        ["display", 11, 80, 50, 0, 3, 4, 80, 50],
        ["display", 12, 80, 50, 0, 3, 4, 80, 50],
        ["display", 13, 80, 50, 0, 3, 4, 80, 50],
        ["display", 14, 80, 50, 0, 3, 4, 80, 50],
        ["display", 15, 80, 50, 0, 3, 4, 80, 50],
        ["display", 16, 80, 50, 0, 3, 4, 80, 50],
    ],
    "f": [
        ["screen", 96, 72, 24, 18],
        ["reshape", 0, 64, 48],
        ["display", 1, 96, 72, 1, -3, -4, 64, 48],
        ["reshape", 1, 96, 72],
        ["display", 2, 96, 72, 1, -3, -4, 96, 72],
        ["display", 3, 96, 72, 1, -3, -4, 96, 72],
        ["display", 4, 96, 72, 0, -3, -4, 96, 72],
        ["display", 5, 64, 48, 0, -3, -4, 64, 48],
        ["reshape", 5, 64, 48],
        ["display", 6, 64, 48, 0, -3, -4, 64, 48],
        ["display", 7, 64, 48, 0, -3, -4, 64, 48],
        ["display", 8, 96, 72, 1, 3, 4, 96, 72],
        ["reshape", 8, 96, 72],
        ["display", 9, 96, 72, 1, 3, 4, 96, 72],
        ["display", 10, 96, 72, 1, 3, 4, 96, 72],
        ["display", 11, 64, 48, 0, 3, 4, 64, 48],
        ["reshape", 11, 64, 48],
        ["display", 12, 64, 48, 0, 3, 4, 64, 48],
        ["display", 13, 64, 48, 0, 3, 4, 64, 48],
        ["display", 14, 64, 48, 0, 5, 7, 64, 48],
        ["display", 15, 64, 48, 0, 5, 7, 64, 48],
        ["display", 16, 64, 48, 0, 5, 7, 64, 48],
    ],
}


@pytest.mark.mesa
@pytest.mark.parametrize("mode", ["r", "f"])
def test_same_order_and_sizes_as_real_freeglut(tmp_path, mode):
    """Both backends log exactly what freeglut on Xvfb logged: callbacks, glutGet values, buffer sizes.

    "r": the frame drawn in the turn that sent the request (3) already has the new buffer and glutGet's
    new size, the reshape follows it. "f": frame 1 keeps the window's size (nothing swapped yet), the
    window moves to (-x, -y); leaving takes a turn more (the toggle re-queues the size work); reshaping
    while full screen returns to the size before it (freeglut's X11 toggle overwrites the desired size).
    """
    prog = tmp_path / "geometry.py"
    prog.write_text(GEOMETRY)
    for backend in ("soft", "mesa"):
        assert _log(prog, backend, 16, "--screen", "96x72", mode=mode) == REAL_FREEGLUT[mode], backend


@pytest.mark.mesa
def test_reshape_from_idle_compared(tmp_path):
    """The geometry program's frames before, at and after the resize are exact, at the logged sizes."""
    prog = tmp_path / "geometry.py"
    prog.write_text(GEOMETRY)
    _exact(prog, 2, (64, 48), args=["r"])
    _exact(prog, 3, (80, 50), args=["r"])  # the new buffer, the old viewport
    _exact(prog, 4, (80, 50), args=["r"])


@pytest.mark.mesa
def test_reshape_from_keyboard_with_the_default_reshape(tmp_path):
    """No reshape callback: freeglut's default glViewport(0, 0, w, h) follows the resize; a shrink works too."""
    prog = _program(tmp_path, """
    def display():
        scene()
        glutSwapBuffers()
    def keyboard(key, x, y):
        glutReshapeWindow(*((96, 40) if key == b"w" else (30, 60)))
        glutPostRedisplay()
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE)
    glutInitWindowSize(64, 48)
    glutCreateWindow(b"keyboard reshape")
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutMainLoop()
    """)
    keys = "2:w,4:s"
    _exact(prog, 1, (64, 48), keys=keys)
    _exact(prog, 2, (96, 40), keys=keys)  # the key arrives before frame 2, its request goes out in that turn
    _exact(prog, 3, (96, 40), keys=keys)
    _exact(prog, 4, (30, 60), keys=keys)


@pytest.mark.mesa
def test_full_screen_takes_the_screen_size(tmp_path):
    """glutFullScreen before the main loop: frame 1 at the window's size, frame 2 at the screen's (--screen)."""
    prog = _program(tmp_path, """
    def display():
        scene()
        glutSwapBuffers()
    def keyboard(key, x, y):
        glutLeaveFullScreen()
    def idle():
        glutPostRedisplay()
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE)
    glutInitWindowSize(64, 48)
    glutCreateWindow(b"full screen")
    glutFullScreen()
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutIdleFunc(idle)
    glutMainLoop()
    """)
    screen = (96, 72)
    _exact(prog, 1, (64, 48), screen=screen)
    _exact(prog, 2, screen, screen=screen)
    # leaving takes a turn more: the toggle re-queues the size work (fghResizeFullscrToggle)
    _exact(prog, 4, screen, screen=screen, keys="4:l")
    _exact(prog, 5, (64, 48), screen=screen, keys="4:l")


@pytest.mark.mesa
def test_corpus_program_resizes():
    """examples/tutorials/reshape_window.py: 128x96 up to frame 3, 176x104 from frame 4, exact on both."""
    prog = ROOT / "examples" / "tutorials" / "reshape_window.py"
    _exact(prog, 3, (128, 96))
    _exact(prog, 4, (176, 104))


def _window_state(gl, w, h):
    """What a resized window shows: viewport, scissor, buffers, its zeroed contents, then a draw into it."""
    out = [list(map(int, gl.glGetIntegerv(E.GL_VIEWPORT))), list(map(int, gl.glGetIntegerv(E.GL_SCISSOR_BOX))),
           int(gl.glGetIntegerv(E.GL_DRAW_BUFFER)), int(gl.glGetIntegerv(E.GL_READ_BUFFER)),
           bool(gl.glIsTexture(1)), [float(v) for v in gl.glGetFloatv(E.GL_COLOR_CLEAR_VALUE)],
           float(gl.glGetFloatv(E.GL_DEPTH_CLEAR_VALUE)), int(gl.glGetIntegerv(E.GL_STENCIL_CLEAR_VALUE)),
           bool(gl.glIsEnabled(E.GL_SCISSOR_TEST)), bool(gl.glGetBooleanv(E.GL_DEPTH_WRITEMASK))]
    gl.glPixelStorei(E.GL_PACK_ALIGNMENT, 1)
    out.append(bytes(gl.glReadPixels(0, 0, w, h, E.GL_RGBA, E.GL_UNSIGNED_BYTE)))
    out.append(np.frombuffer(gl.glReadPixels(0, 0, w, h, E.GL_DEPTH_COMPONENT, E.GL_FLOAT), np.float32).tolist())
    out.append(bytes(gl.glReadPixels(0, 0, w, h, E.GL_STENCIL_INDEX, E.GL_UNSIGNED_BYTE)))
    gl.glDisable(E.GL_SCISSOR_TEST)
    gl.glViewport(0, 0, w, h)
    gl.glEnable(E.GL_DEPTH_TEST)
    gl.glDepthFunc(E.GL_ALWAYS)
    gl.glDepthMask(True)
    gl.glBegin(E.GL_TRIANGLES)
    gl.glColor3f(1.0, 0.5, 0.25); gl.glVertex3f(-0.9, -0.8, 0.5)
    gl.glColor3f(0.0, 1.0, 0.5); gl.glVertex3f(0.9, -0.6, -0.5)
    gl.glColor3f(0.5, 0.0, 1.0); gl.glVertex3f(-0.2, 0.9, 0.0)
    gl.glEnd()
    gl.glFinish()
    out.append(bytes(gl.glReadPixels(0, 0, w, h, E.GL_RGBA, E.GL_UNSIGNED_BYTE)))
    out.append(np.frombuffer(gl.glReadPixels(0, 0, w, h, E.GL_DEPTH_COMPONENT, E.GL_FLOAT), np.float32).tolist())
    out.append(int(gl.glGetError()))
    return out


def _before_resize(gl):
    gl.glBindTexture(E.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glClearColor(0.2, 0.4, 0.6, 0.8)
    gl.glClearDepth(0.25)
    gl.glClearStencil(5)
    gl.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT | E.GL_STENCIL_BUFFER_BIT)
    gl.glViewport(1, 2, 5, 4)
    gl.glScissor(2, 1, 3, 3)
    gl.glEnable(E.GL_SCISSOR_TEST)
    gl.glDrawBuffer(E.GL_FRONT)
    gl.glReadBuffer(E.GL_BACK)
    gl.glDepthMask(False)


@pytest.mark.mesa
def test_backends_resize_alike(mesa):
    """SoftBackend and MesaBackend: the same state and pixels after resize_window (a real EGL pbuffer)."""
    from pygl_soft import GL
    from pygl_soft.glut.backends import MesaBackend, SoftBackend
    from pygl_soft.reference import open_mesa

    soft = SoftBackend()
    soft.create_window(8, 6, True)
    soft.make_current()
    _before_resize(GL)
    soft.resize_window(11, 9)
    ours = _window_state(GL, 11, 9)
    pygl_soft.make_current(None)
    theirs_backend = MesaBackend()
    theirs_backend.create_window(8, 6, True)
    try:
        _before_resize(mesa)
        theirs_backend.resize_window(11, 9)
        theirs = _window_state(mesa, 11, 9)
        frame = theirs_backend.read_frame()
    finally:
        theirs_backend.egl.release()
        open_mesa()
    assert ours[:10] == [[1, 2, 5, 4], [2, 1, 3, 3], E.GL_FRONT, E.GL_BACK, True,
                         np.float32([0.2, 0.4, 0.6, 0.8]).tolist(), 0.25, 5, True, False]
    assert set(ours[10]) == {0} and set(ours[11]) == {0.0} and set(ours[12]) == {0}  # zeroed on both sides
    assert ours == theirs
    assert frame.shape == (9, 11, 4)


def test_context_resize_window_keeps_state_and_bindings():
    """Context.resize_window: new zeroed buffers, viewport / scissor / objects / bindings kept."""
    ctx = pygl_soft.create_context(6, 4, flip_y=True)
    from pygl_soft import GL

    tex = GL.glGenTextures(1)
    GL.glBindTexture(E.GL_TEXTURE_2D, tex)
    GL.glViewport(0, 0, 3, 2)
    GL.glClearColor(1.0, 0.0, 0.0, 1.0)
    GL.glClear(E.GL_COLOR_BUFFER_BIT)
    GL.glDrawBuffer(E.GL_NONE)
    ctx.resize_window(9, 5)
    assert (ctx.width, ctx.height, ctx.window_size) == (9, 5, (9, 5))
    assert ctx.window.flip_y and not ctx.window.color.any() and not ctx.window.depth.any()
    assert list(GL.glGetIntegerv(E.GL_VIEWPORT)) == [0, 0, 3, 2]
    assert GL.glGetIntegerv(E.GL_TEXTURE_BINDING_2D) == tex
    GL.glClear(E.GL_COLOR_BUFFER_BIT)  # draw buffer GL_NONE: nothing written, into a 9x5 scratch
    assert not ctx.window.color.any() and ctx.draw_surfaces.color.shape == (5, 9, 4)
    GL.glDrawBuffer(E.GL_BACK)
    GL.glClear(E.GL_COLOR_BUFFER_BIT)
    assert (ctx.window.color[..., 0] == 255).all()
    # a bound framebuffer object stays bound and drawn into
    fbo = GL.glGenFramebuffers(1)
    GL.glBindFramebuffer(E.GL_FRAMEBUFFER, fbo)
    ctx.resize_window(4, 4)
    assert GL.glGetIntegerv(E.GL_FRAMEBUFFER_BINDING) == fbo and ctx.draw_surfaces is not ctx.window
    GL.glBindFramebuffer(E.GL_FRAMEBUFFER, 0)
    assert ctx.draw_surfaces is ctx.window and ctx.window.color.shape == (4, 4, 4)
    with pytest.raises(ValueError):
        ctx.resize_window(0, 3)
    pygl_soft.make_current(None)


def test_requests_need_a_window_and_a_positive_size():
    """freeglut exits without a current window; a zero size fails on the X server (at the work step)."""
    from pygl_soft import glut
    from pygl_soft.glut import window_work
    from pygl_soft.glut.state import GLUT

    GLUT.reset()
    try:
        glut.glutInit([])
        with pytest.raises(RuntimeError, match="no current window"):
            glut.glutReshapeWindow(10, 10)
        with pytest.raises(RuntimeError, match="no current window"):
            glut.glutFullScreen()
        glut.glutCreateWindow(b"w")
        glut.glutReshapeWindow(0, 10)
        assert glut.glutGet(glut.GLUT_WINDOW_WIDTH) == 300  # not sent yet
        with pytest.raises(RuntimeError, match="BadValue"):
            window_work.process_work(GLUT)
        assert glut.glutGet(glut.GLUT_SCREEN_WIDTH) == 1920 and glut.glutGet(glut.GLUT_SCREEN_HEIGHT_MM) == 274
    finally:
        GLUT.reset()
        pygl_soft.make_current(None)
