"""The headless GLUT main loop: one window, a deterministic clock, scripted input.

The order of work follows freeglut 3.2's ``glutMainLoop`` (fg_main.c): each
turn of the loop first handles the window system's events (here: the
window's first reshape and visibility, the ConfigureNotify of a resize,
and the scripted key presses), then the timers that are due
(``fgCheckTimers``), then the window's work list (``fgProcessWork``: the
geometry requests of glutReshapeWindow / glutPositionWindow /
glutFullScreen go to the server, :mod:`.window_work`, then the display
callback when a redisplay is pending), and last the idle callback (when
there is none, freeglut sleeps until an event comes; here the clock jumps
to the next timer).

The clock is not the wall clock: ``glutGet(GLUT_ELAPSED_TIME)`` reads
``now_ms``, which advances by ``step_ms`` at every glutSwapBuffers (or
glFlush / glFinish in a single-buffered window), so a frame number always
means the same image. A key scripted for frame N is delivered before
frame N is drawn (after N - 1 frames).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

from .window_work import deliver_configure, process_work, sync_buffers


class FrameCaptured(BaseException):
    """Raised when the requested frame has been captured: the run ends (cleanly) here.

    A BaseException so that a program's ``except Exception`` does not stop it.
    """


class ProgramStalled(RuntimeError):
    """The main loop can make no more frames: nothing is pending, no idle callback, no timer, no input."""


@dataclass
class Timer:
    """A glutTimerFunc registration."""

    due_ms: int
    order: int
    func: Callable
    value: int


@dataclass
class Callbacks:
    """The window's and the loop's callbacks (None: not set)."""

    display: Callable | None = None
    reshape: Callable | None = None
    idle: Callable | None = None
    keyboard: Callable | None = None
    keyboard_up: Callable | None = None
    special: Callable | None = None
    special_up: Callable | None = None
    mouse: Callable | None = None
    motion: Callable | None = None
    passive_motion: Callable | None = None
    visibility: Callable | None = None
    entry: Callable | None = None
    close: Callable | None = None
    window_status: Callable | None = None


@dataclass
class Script:
    """What the run is told from outside: the clock step, the key presses, the frame to capture.

    ``keys`` maps a frame number (1-based: the frame about to be drawn) to
    the presses delivered before it, each ``("key", b"a")`` or ``("special",
    GLUT_KEY_UP)``. ``capture(frame_number)`` is called at the frame
    ``frame``; it returns nothing and the loop then raises FrameCaptured.
    """

    step_ms: int = 16
    keys: dict = field(default_factory=dict)
    frame: int | None = None
    capture: Callable | None = None
    #: turns of the loop without a new frame before the run is declared stalled
    max_idle_turns: int = 100000


@dataclass
class LoopState:
    """The state of the loop: the clock, the frame count, the pending work."""

    now_ms: int = 0
    frames: int = 0
    redisplay: bool = True
    shown: bool = False
    running: bool = False
    timers: list = field(default_factory=list)
    timer_order: int = 0
    delivered_keys: set = field(default_factory=set)


def run(glut) -> None:
    """Run the main loop of ``glut`` (a :class:`pygl_soft.glut.state.Glut`) until it stops.

    Stops when glutLeaveMainLoop is called, the window is destroyed, the
    requested frame is captured (FrameCaptured propagates) or nothing can
    happen any more (ProgramStalled).
    """
    loop, cb = glut.loop, glut.callbacks
    loop.running = True
    idle_turns = 0
    while loop.running and glut.window is not None:
        frames_before = loop.frames
        busy = _events(glut)
        if not loop.running or glut.window is None:
            break
        busy |= _timers(glut)
        busy |= process_work(glut)
        if loop.redisplay and cb.display is not None and glut.window is not None:
            loop.redisplay = False
            sync_buffers(glut)
            glut.make_current()
            cb.display()
            busy = True
        if not loop.running or glut.window is None:
            break
        if cb.idle is not None:
            cb.idle()
            busy = True
        elif not busy:
            if not _sleep_until_next(glut):
                raise ProgramStalled(
                    f"the program drew {loop.frames} frame(s) and then waited for input that never comes "
                    "(no idle callback, no timer, no redisplay pending; keys scripted for later frames "
                    "cannot arrive before those frames are drawn)")
        idle_turns = 0 if loop.frames != frames_before else idle_turns + 1
        if idle_turns > glut.script.max_idle_turns:
            raise ProgramStalled(f"{idle_turns} turns of the main loop without a new frame "
                                 f"(after frame {loop.frames})")


def _reshape(glut, w: int, h: int) -> None:
    """A reshape notification (fghOnReshapeNotify): the reshape callback, or freeglut's default."""
    glut.make_current()
    if glut.callbacks.reshape is not None:
        glut.callbacks.reshape(w, h)
    else:  # freeglut's default reshape (fghDefaultReshape)
        glut.backend.gl.glViewport(0, 0, w, h)
    glut.loop.redisplay = True


def _resized(glut, w: int, h: int) -> None:
    """A ConfigureNotify with a new size: freeglut's State.Width / Height take it, then the notification."""
    glut.window.width, glut.window.height = w, h
    _reshape(glut, w, h)


def _events(glut) -> bool:
    """The window system's events: first show (reshape, visibility, entry), resizes, scripted keys."""
    loop, cb = glut.loop, glut.callbacks
    busy = False
    if not loop.shown:
        loop.shown = True
        _reshape(glut, glut.window.width, glut.window.height)
        if cb.visibility is not None:
            cb.visibility(glut.constants.GLUT_VISIBLE)
        if cb.window_status is not None:
            cb.window_status(glut.constants.GLUT_FULLY_RETAINED)
        if cb.entry is not None:
            cb.entry(glut.constants.GLUT_ENTERED)
        loop.redisplay = True
        busy = True
    busy |= deliver_configure(glut, _resized)
    if glut.window is None:
        return busy
    frame = loop.frames + 1
    for when in sorted(glut.script.keys):
        if when > frame or when in loop.delivered_keys:
            continue
        loop.delivered_keys.add(when)
        for kind, key in glut.script.keys[when]:
            glut.make_current()
            glut.deliver_key(kind, key)
            busy = True
    return busy


def _timers(glut) -> bool:
    """Fire every timer whose time has come, earliest first (then in the order registered)."""
    loop = glut.loop
    fired = False
    while True:
        due = [t for t in loop.timers if t.due_ms <= loop.now_ms]
        if not due:
            return fired
        t = min(due, key=lambda t: (t.due_ms, t.order))
        loop.timers.remove(t)
        glut.make_current()
        t.func(t.value)
        fired = True


def _sleep_until_next(glut) -> bool:
    """Nothing to do: jump the clock to the next timer (freeglut would sleep until it).

    Returns False when nothing will ever happen. A key scripted for a later
    frame does not count: frames are counted by swaps, and a program that
    only redraws on input never reaches that frame.
    """
    loop = glut.loop
    if loop.timers:
        loop.now_ms = max(loop.now_ms, min(t.due_ms for t in loop.timers))
        return True
    return False
