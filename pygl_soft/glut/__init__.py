"""A headless GLUT with freeglut's behaviour, for running legacy GLUT programs unmodified.

``from pygl_soft.glut import *`` reads like ``from OpenGL.GLUT import *``.
One window; its pixels live in a backend (:mod:`.backends`: pygl_soft by
default, Mesa through an EGL pbuffer for ``pygl-soft compare``). The main
loop (:mod:`.loop`) runs freeglut's order of work on a deterministic clock
with scripted key presses; the run ends when the requested frame has been
captured (:mod:`pygl_soft.dropin.runner`).

The window behaves as a freeglut window on an X server without a window
manager: glutReshapeWindow, glutPositionWindow and glutFullScreen (with
glutLeaveFullScreen, glutFullScreenToggle) are sent to the server in the
main loop's work step, the window's buffers take the new size at the next
display after a frame ended, and the reshape notification comes at the next
event step (:mod:`.window_work`). The
screen is ``GLUT.screen_size``, 1920 x 1080 unless the runner's
``--screen WxH`` says otherwise.
"""
from __future__ import annotations

from . import constants as _C
from .constants import *  # noqa: F401,F403
from .loop import FrameCaptured, ProgramStalled, Timer
from .loop import run as _run
from .state import GLUT, Window
from . import fonts as _fonts
from . import shapes as _shapes
from . import window_work as _work
from .fonts import *  # noqa: F401,F403
from .shapes import *  # noqa: F401,F403

__all__ = list(_C.__all__) + [
    "glutInit", "glutInitDisplayMode", "glutInitWindowSize", "glutInitWindowPosition", "glutCreateWindow",
    "glutDestroyWindow", "glutSetWindowTitle", "glutSetIconTitle", "glutFullScreen", "glutLeaveFullScreen",
    "glutFullScreenToggle", "glutReshapeWindow",
    "glutPositionWindow", "glutDisplayFunc", "glutReshapeFunc", "glutIdleFunc", "glutTimerFunc",
    "glutKeyboardFunc", "glutKeyboardUpFunc", "glutSpecialFunc", "glutSpecialUpFunc", "glutMouseFunc",
    "glutMotionFunc", "glutPassiveMotionFunc", "glutVisibilityFunc", "glutEntryFunc", "glutCloseFunc",
    "glutWMCloseFunc", "glutWindowStatusFunc", "glutMainLoop", "glutMainLoopEvent", "glutLeaveMainLoop",
    "glutPostRedisplay", "glutPostWindowRedisplay", "glutSwapBuffers", "glutGet", "glutGetModifiers",
    "glutGetWindow", "glutSetWindow", "glutSetOption", "glutSetCursor", "glutWarpPointer",
    "glutIgnoreKeyRepeat", "glutSetKeyRepeat", "glutShowWindow", "glutHideWindow", "glutIconifyWindow",
    "glutDeviceGet", "glutExtensionSupported", "glutReportErrors",
] + list(_shapes.__all__) + list(_fonts.__all__)


def _text(value) -> str:
    return value.decode("latin-1") if isinstance(value, (bytes, bytearray)) else str(value)


def glutInit(*args):
    """Initialise GLUT; returns the command-line arguments GLUT did not consume (PyOpenGL's convention)."""
    argv = list(args[0]) if len(args) == 1 and isinstance(args[0], (list, tuple)) else list(args)
    GLUT.initialised = True
    return [a if isinstance(a, str) else _text(a) for a in argv]


def _need_init(name: str) -> None:
    if not GLUT.initialised:
        # freeglut: fgError(" ERROR:  Function <%s> called without first calling 'glutInit'.") and exit(1)
        raise RuntimeError(f"freeglut ERROR: Function <{name}> called without first calling 'glutInit'.")


def glutInitDisplayMode(mode) -> None:
    """Set the display mode of windows created later (GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH ...)."""
    GLUT.init_mode = int(mode)


def glutInitWindowSize(width, height) -> None:
    """Set the size of windows created later (unless the runner imposes one)."""
    GLUT.init_size = (int(width), int(height))


def glutInitWindowPosition(x, y) -> None:
    """Set the position of windows created later (headless: only reported by glutGet)."""
    GLUT.init_pos = (int(x), int(y))


def glutCreateWindow(title=b"") -> int:
    """Create the window and its GL context, and make it current; returns the window id (1)."""
    _need_init("glutCreateWindow")
    if GLUT.window is not None:
        raise NotImplementedError("pygl_soft's headless GLUT has one window; glutCreateWindow was called twice")
    w, h = GLUT.forced_size or GLUT.init_size
    if w <= 0 or h <= 0:
        w, h = 300, 300  # freeglut falls back to its default size
    GLUT.window = Window(w, h, _text(title), GLUT.init_mode, *[max(v, 0) for v in GLUT.init_pos])
    GLUT.backend.create_window(w, h, GLUT.window.double_buffered)
    GLUT.loop.redisplay = True
    return 1


def glutDestroyWindow(window) -> None:
    """Destroy the window: the main loop ends with it."""
    if GLUT.window is not None and GLUT.callbacks.close is not None:
        GLUT.callbacks.close()
    GLUT.window = None


def glutSetWindowTitle(title) -> None:
    if GLUT.window is not None:
        GLUT.window.title = _text(title)


def glutSetIconTitle(title) -> None:
    """Accepted; a headless window has no icon."""


def _need_window(name: str):
    _need_init(name)
    if GLUT.window is None:
        # freeglut: FREEGLUT_EXIT_IF_NO_WINDOW -> fgError, exit(1)
        raise RuntimeError(f"freeglut ERROR: Function <{name}> called with no current window defined.")
    return GLUT.window


def glutFullScreen() -> None:
    """Make the window cover the screen (``GLUT.screen_size``) at the next turn of the loop (:mod:`.window_work`)."""
    _work.request_full_screen(_need_window("glutFullScreen"), "enter")


def glutLeaveFullScreen() -> None:
    """Give a full-screen window back its earlier size (two turns later, as freeglut's X11 code does)."""
    _work.request_full_screen(_need_window("glutFullScreen"), "leave")  # freeglut names glutFullScreen here


def glutFullScreenToggle() -> None:
    """Enter or leave full screen."""
    _work.request_full_screen(_need_window("glutFullScreenToggle"), "toggle")


def glutReshapeWindow(width, height) -> None:
    """Ask for a new window size: sent in this turn's work step, the reshape follows next turn (:mod:`.window_work`)."""
    _work.request_size(_need_window("glutReshapeWindow"), width, height)


def glutPositionWindow(x, y) -> None:
    """Ask for a new window position (sent in the work step; glutGet(GLUT_WINDOW_X / Y) reports it from then on)."""
    _work.request_position(_need_window("glutPositionWindow"), x, y)


def _setter(field: str):
    def set_callback(func) -> None:
        setattr(GLUT.callbacks, field, func or None)

    set_callback.__name__ = set_callback.__qualname__ = "glut" + "".join(
        p.capitalize() for p in field.split("_")) + "Func"
    set_callback.__doc__ = f"Set (or with None, remove) the {field.replace('_', ' ')} callback."
    return set_callback


glutDisplayFunc = _setter("display")
glutReshapeFunc = _setter("reshape")
glutIdleFunc = _setter("idle")
glutKeyboardFunc = _setter("keyboard")
glutKeyboardUpFunc = _setter("keyboard_up")
glutSpecialFunc = _setter("special")
glutSpecialUpFunc = _setter("special_up")
glutMouseFunc = _setter("mouse")
glutMotionFunc = _setter("motion")
glutPassiveMotionFunc = _setter("passive_motion")
glutVisibilityFunc = _setter("visibility")
glutEntryFunc = _setter("entry")
glutCloseFunc = _setter("close")
glutWMCloseFunc = _setter("close")
glutWindowStatusFunc = _setter("window_status")


def glutTimerFunc(msecs, func, value) -> None:
    """Call ``func(value)`` once, ``msecs`` milliseconds of the run's clock from now."""
    loop = GLUT.loop
    loop.timer_order += 1
    loop.timers.append(Timer(loop.now_ms + max(int(msecs), 0), loop.timer_order, func, int(value)))


def glutMainLoop() -> None:
    """Run the main loop (:mod:`.loop`); with the default GLUT_ACTION_EXIT, leaving it exits the program."""
    _need_init("glutMainLoop")
    _run(GLUT)
    if GLUT.action_on_close == _C.GLUT_ACTION_EXIT:
        raise SystemExit(0)


def glutMainLoopEvent() -> None:
    """One turn of the loop's event and timer work, and the display if one is pending."""
    from .loop import _events, _timers

    _events(GLUT)
    _timers(GLUT)
    _work.process_work(GLUT)
    if GLUT.loop.redisplay and GLUT.callbacks.display is not None and GLUT.window is not None:
        GLUT.loop.redisplay = False
        _work.sync_buffers(GLUT)
        GLUT.callbacks.display()


def glutLeaveMainLoop() -> None:
    """End the main loop after the current callback returns."""
    GLUT.loop.running = False


def glutPostRedisplay() -> None:
    """Ask for the display callback to run in the next turn of the loop."""
    GLUT.loop.redisplay = True


def glutPostWindowRedisplay(window) -> None:
    GLUT.loop.redisplay = True


def glutSwapBuffers() -> None:
    """End a frame: it is counted, and captured when it is the one asked for."""
    GLUT.frame_done()


def frame_hook() -> None:
    """glFlush / glFinish: in a single-buffered window they end a frame (called by the drop-in GL)."""
    if GLUT.window is not None and not GLUT.window.double_buffered:
        GLUT.frame_done()


def glutGetWindow() -> int:
    return 1 if GLUT.window is not None else 0


def glutSetWindow(window) -> None:
    GLUT.make_current()


def glutSetOption(what, value) -> None:
    if int(what) == _C.GLUT_ACTION_ON_WINDOW_CLOSE:
        GLUT.action_on_close = int(value)
    elif int(what) == _C.GLUT_STROKE_FONT_DRAW_JOIN_DOTS:
        GLUT.stroke_join_dots = bool(value)  # fgState.StrokeFontDrawJoinDots (glutStrokeCharacter)


def glutGetModifiers() -> int:
    """No modifier is held during a scripted press."""
    return 0


def glutSetCursor(cursor) -> None:
    """Accepted; a headless window has no cursor."""


def glutWarpPointer(x, y) -> None:
    """Accepted; a headless window has no pointer."""


def glutIgnoreKeyRepeat(ignore) -> None:
    """Accepted; scripted presses do not repeat."""


def glutSetKeyRepeat(mode) -> None:
    """Accepted; scripted presses do not repeat."""


def glutShowWindow() -> None:
    GLUT.loop.redisplay = True


def glutHideWindow() -> None:
    """Accepted."""


def glutIconifyWindow() -> None:
    """Accepted."""


def glutDeviceGet(what) -> int:
    """No devices: 0 for every query (keyboard and mouse are scripted)."""
    return 0


def glutExtensionSupported(name) -> int:
    return 0


def glutReportErrors() -> None:
    """Accepted."""


def glutGet(state) -> int:
    """Window, screen and clock state, as freeglut's glutGet answers it (-1 for what it does not know)."""
    state = int(state)
    win = GLUT.window
    C = _C
    table = {
        C.GLUT_ELAPSED_TIME: GLUT.loop.now_ms,
        C.GLUT_SCREEN_WIDTH: GLUT.screen_size[0], C.GLUT_SCREEN_HEIGHT: GLUT.screen_size[1],
        C.GLUT_SCREEN_WIDTH_MM: _work.screen_mm(GLUT.screen_size[0]),
        C.GLUT_SCREEN_HEIGHT_MM: _work.screen_mm(GLUT.screen_size[1]),
        C.GLUT_INIT_WINDOW_X: GLUT.init_pos[0], C.GLUT_INIT_WINDOW_Y: GLUT.init_pos[1],
        C.GLUT_INIT_WINDOW_WIDTH: GLUT.init_size[0], C.GLUT_INIT_WINDOW_HEIGHT: GLUT.init_size[1],
        C.GLUT_INIT_DISPLAY_MODE: GLUT.init_mode,
        C.GLUT_DISPLAY_MODE_POSSIBLE: 1,
        C.GLUT_INIT_STATE: int(GLUT.initialised),
    }
    if win is not None:
        table.update({
            # the server's geometry (fg_state_x11.c: XTranslateCoordinates, XGetWindowAttributes)
            C.GLUT_WINDOW_X: win.x, C.GLUT_WINDOW_Y: win.y,
            C.GLUT_WINDOW_WIDTH: win.server_size[0], C.GLUT_WINDOW_HEIGHT: win.server_size[1],
            # freeglut 3's GLUT_FULL_SCREEN is 0x01FF; PyOpenGL's constant is 0x01: both answer
            C.GLUT_FULL_SCREEN: int(win.fullscreen), 0x01FF: int(win.fullscreen),
            C.GLUT_WINDOW_BUFFER_SIZE: 32, C.GLUT_WINDOW_RED_SIZE: 8, C.GLUT_WINDOW_GREEN_SIZE: 8,
            C.GLUT_WINDOW_BLUE_SIZE: 8, C.GLUT_WINDOW_ALPHA_SIZE: 8,
            C.GLUT_WINDOW_DEPTH_SIZE: 24, C.GLUT_WINDOW_STENCIL_SIZE: 8,
            C.GLUT_WINDOW_DOUBLEBUFFER: int(win.double_buffered), C.GLUT_WINDOW_RGBA: 1,
            C.GLUT_WINDOW_NUM_SAMPLES: 0, C.GLUT_WINDOW_STEREO: 0, C.GLUT_WINDOW_PARENT: 0,
            C.GLUT_WINDOW_NUM_CHILDREN: 0, C.GLUT_WINDOW_CURSOR: 0, C.GLUT_WINDOW_FORMAT_ID: 0,
        })
    return int(table.get(state, -1))
