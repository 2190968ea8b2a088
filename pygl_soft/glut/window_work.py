"""Window geometry requests (glutReshapeWindow, glutPositionWindow, glutFullScreen) as freeglut's X11 code runs them.

The headless window behaves as a freeglut 3.4 window on an X server with
no window manager (Xvfb, say), in three steps:

1. The request only records work (fg_window.c): glutReshapeWindow sets
   ``GLUT_SIZE_WORK`` and the desired size, glutPositionWindow
   ``GLUT_POSITION_WORK``, glutFullScreen / glutLeaveFullScreen /
   glutFullScreenToggle ``GLUT_FULL_SCREEN_WORK``; glutReshapeWindow and
   glutPositionWindow first leave full screen.
2. The main loop's work step (fg_main.c ``fgProcessWork``, after the
   timers and before the display callback) sends it to the server
   (fg_main_x11.c ``fgPlatformPosResZordWork``: full screen first, then
   position, then size). Without a window manager the EWMH full-screen
   message is not available (fg_init_x11.c finds no ``_NET_WM_STATE``), so
   the toggle is fg_window_x11.c's ``fghResizeFullscrToggle``: entering
   saves the window's size and moves-and-resizes it to the screen (to
   ``(-x, -y)``, freeglut's correction for a decoration frame that is
   absent here); leaving re-queues ``GLUT_SIZE_WORK`` with the saved size,
   which is sent one turn later. The server applies the request at once:
   ``glutGet(GLUT_WINDOW_WIDTH / HEIGHT / X / Y)`` (XGetWindowAttributes,
   XTranslateCoordinates) report the new geometry from then on, and a
   ConfigureNotify event is queued.
3. The window's buffers: Mesa (the drisw loader an Xvfb server gets) reads
   the drawable's size again at the first draw after a frame ended (a
   swap, or a glFlush of a single-buffered window). Here the buffers take
   the server's size when the display callback starts, if a frame ended
   since they were last sized (:func:`sync_buffers`; the backend's
   ``resize_window``, contents zero). A program that draws after its swap
   but before the display callback (in idle, say) would have Mesa size the
   buffers at that draw instead: not modelled.
4. The next turn's event step delivers the ConfigureNotify (fg_main_x11.c
   -> ``fghOnReshapeNotify``): when the size changed, the reshape callback
   is called with it (without one, freeglut's default reshape:
   ``glViewport(0, 0, w, h)``) and a redisplay is posted.

So a request made in an idle, timer or keyboard callback reaches the server
in that turn's work step: the frame drawn then already has the new size
and glutGet reports it, but the viewport is still the one the last reshape
set; the reshape follows before the next frame. A request made before the
first frame (glutFullScreen before glutMainLoop) leaves frame 1 at the old
size (nothing was swapped yet). Measured against freeglut 3.4.0 (Debian's
libglut3.12) on Xvfb 21.1 with Mesa 22.3: the order of reshape and display
callbacks, glutGet's values and the size of each frame's buffer agree
(tests/test_glut_reshape.py holds the logs). One consequence kept from
freeglut: glutReshapeWindow while full screen returns the window to its
size before full screen (the toggle overwrites the desired size), not to
the size asked for.
"""
from __future__ import annotations

#: freeglut's work bits (fg_internal.h), those this module handles
POSITION_WORK = 1 << 2
SIZE_WORK = 1 << 3
FULL_SCREEN_WORK = 1 << 5

#: the headless X screen's size in pixels unless the runner sets another (``--screen WxH``)
DEFAULT_SCREEN = (1920, 1080)
#: the screen's dots per inch, for GLUT_SCREEN_WIDTH_MM / HEIGHT_MM: Xvfb's default (measured: a
#: 1920x1080 Xvfb screen reports 488 x 274 mm through freeglut, a 96x72 one 24 x 18)
SCREEN_DPI = 100


def screen_mm(pixels: int) -> int:
    """A screen dimension in millimetres, as miScreenInit (mi/miscrinit.c) derives it from the dpi."""
    return (pixels * 254 + SCREEN_DPI * 5) // (SCREEN_DPI * 10)


def request_size(win, width: int, height: int) -> None:
    """glutReshapeWindow (fg_window.c): leave full screen, then ``GLUT_SIZE_WORK`` with the size."""
    if win.fullscreen:
        request_full_screen(win, "leave")
    win.work |= SIZE_WORK
    win.desired_size = (int(width), int(height))


def request_position(win, x: int, y: int) -> None:
    """glutPositionWindow (fg_window.c): leave full screen, then ``GLUT_POSITION_WORK``."""
    if win.fullscreen:
        request_full_screen(win, "leave")
    win.work |= POSITION_WORK
    win.desired_pos = (int(x), int(y))


def request_full_screen(win, how: str) -> None:
    """glutFullScreen ('enter'), glutLeaveFullScreen ('leave'), glutFullScreenToggle ('toggle')."""
    if how == "toggle" or (how == "enter") != win.fullscreen:
        win.work |= FULL_SCREEN_WORK


def _configure(win, x: int, y: int, width: int, height: int) -> None:
    """The server applies a move / resize: its geometry changes now, the ConfigureNotify comes next turn."""
    if width <= 0 or height <= 0:
        # XResizeWindow with a zero size fails on the server; Xlib's default handler exits
        raise RuntimeError(f"X Error of failed request: BadValue (window size {width}x{height})")
    win.x, win.y, win.server_size = int(x), int(y), (int(width), int(height))
    win.configure.append((win.x, win.y) + win.server_size)


def process_work(glut) -> bool:
    """The work step's geometry part (fgProcessWork -> fgPlatformPosResZordWork); True if any was sent."""
    win = glut.window
    if win is None or not win.work:
        return False
    mask, win.work = win.work, 0
    if mask & FULL_SCREEN_WORK:  # fgPlatformFullScreenToggle -> fghResizeFullscrToggle
        if win.fullscreen:
            win.work = SIZE_WORK  # an assignment in freeglut: sent in the next turn
            win.desired_size = win.old_size
        else:
            win.old_size = (win.width, win.height)
            _configure(win, -win.x, -win.y, *glut.screen_size)
        win.fullscreen = not win.fullscreen
    if mask & POSITION_WORK:  # fgPlatformPositionWindow: XMoveWindow
        _configure(win, *win.desired_pos, *win.server_size)
    if mask & SIZE_WORK:  # fgPlatformReshapeWindow: XResizeWindow
        _configure(win, win.x, win.y, *win.desired_size)
    return True


def sync_buffers(glut) -> None:
    """Before the display callback: after a frame ended, the window's buffers take the server's size."""
    win = glut.window
    if win is None or not win.frame_ended:
        return
    win.frame_ended = False
    if win.buffer_size != win.server_size:
        glut.backend.resize_window(*win.server_size)
        win.buffer_size = win.server_size


def deliver_configure(glut, reshape) -> bool:
    """The event step's ConfigureNotify events (fghOnReshapeNotify); True if any was delivered.

    ``reshape(glut, w, h)`` records the new size, calls the reshape callback
    (or the default) and posts a redisplay; it is called only when the size
    changed (``forceNotify`` is false for server events).
    """
    win = glut.window
    delivered = False
    while win is not None and win.configure:
        _, _, width, height = win.configure.pop(0)
        delivered = True
        if (width, height) != (win.width, win.height):
            reshape(glut, width, height)
        win = glut.window
    return delivered
