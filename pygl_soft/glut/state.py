"""The headless GLUT's state: the one window, its callbacks, the loop and the script."""
from __future__ import annotations

from dataclasses import dataclass, field

from . import constants
from .loop import Callbacks, FrameCaptured, LoopState, Script
from .window_work import DEFAULT_SCREEN


@dataclass
class Window:
    """The program's window (headless: a size, a title and a display mode).

    ``width`` / ``height`` are the size of the last reshape notification
    (freeglut's ``State.Width``); ``x``, ``y`` and ``server_size`` are the
    geometry the headless X server has, which glutGet reports;
    ``buffer_size`` is the size of the window's buffers, which frames have
    (:mod:`.window_work`).
    """

    width: int
    height: int
    title: str
    mode: int
    x: int = 0
    y: int = 0
    #: the server's size (XGetWindowAttributes); None: (width, height)
    server_size: tuple | None = None
    #: pending geometry work (window_work.*_WORK bits) and what it asks for
    work: int = 0
    desired_size: tuple = (0, 0)
    desired_pos: tuple = (0, 0)
    #: freeglut's State.IsFullscreen and the size saved on entering full screen (pWState.OldWidth/Height)
    fullscreen: bool = False
    old_size: tuple = (-1, -1)
    #: ConfigureNotify events the server has queued, (x, y, width, height) each
    configure: list = field(default_factory=list)
    #: the size of the window's buffers (the backend's), and whether a frame ended since it was set
    buffer_size: tuple | None = None
    frame_ended: bool = False

    def __post_init__(self):
        if self.server_size is None:
            self.server_size = (self.width, self.height)
        if self.buffer_size is None:
            self.buffer_size = (self.width, self.height)

    @property
    def double_buffered(self) -> bool:
        return bool(self.mode & constants.GLUT_DOUBLE)


class Glut:
    """Everything glut* calls act on; one per process (:data:`pygl_soft.glut.GLUT`).

    Parameters
    ----------
    backend : object
        Where the window's pixels live (:mod:`.backends`); set by the runner.
    """

    constants = constants

    def __init__(self, backend=None):
        self._backend = backend
        self.reset()

    @property
    def backend(self):
        """The backend; pygl_soft's (:class:`.backends.SoftBackend`) unless the runner set another."""
        if self._backend is None:
            from .backends import SoftBackend

            self._backend = SoftBackend()
        return self._backend

    @backend.setter
    def backend(self, value) -> None:
        self._backend = value

    def reset(self) -> None:
        """Back to the state before glutInit."""
        self.initialised = False
        self.init_size = (300, 300)  # freeglut's default window size
        self.init_pos = (-1, -1)
        self.init_mode = constants.GLUT_RGBA | constants.GLUT_SINGLE | constants.GLUT_DEPTH
        #: the size the runner imposes (--size), over glutInitWindowSize
        self.forced_size = None
        #: the headless screen's size (GLUT_SCREEN_WIDTH / HEIGHT, glutFullScreen); the runner's --screen
        self.screen_size = DEFAULT_SCREEN
        self.window: Window | None = None
        self.callbacks = Callbacks()
        self.loop = LoopState()
        self.script = getattr(self, "script", None) or Script()
        self.action_on_close = constants.GLUT_ACTION_EXIT
        self.last_frame = None

    def make_current(self) -> None:
        if self.window is not None:
            self.backend.make_current()

    def deliver_key(self, kind: str, key) -> None:
        """A scripted press: the keyboard (then keyboard-up) or special (then special-up) callback."""
        cb = self.callbacks
        if kind == "key":
            if cb.keyboard is not None:
                cb.keyboard(key, 0, 0)
            if cb.keyboard_up is not None:
                cb.keyboard_up(key, 0, 0)
        else:
            if cb.special is not None:
                cb.special(key, 0, 0)
            if cb.special_up is not None:
                cb.special_up(key, 0, 0)

    def frame_done(self) -> None:
        """A frame is complete (glutSwapBuffers, or glFlush / glFinish when single-buffered).

        The requested frame is read back and handed to the script's capture,
        then the run ends (FrameCaptured); otherwise the clock moves on.
        """
        if self.window is None:
            return
        self.window.frame_ended = True  # Mesa sizes the buffers again at the next draw (window_work)
        self.loop.frames += 1
        if self.script.frame is not None and self.loop.frames == self.script.frame:
            self.last_frame = self.backend.read_frame()
            if self.script.capture is not None:
                self.script.capture(self.last_frame)
            raise FrameCaptured(self.loop.frames)
        self.loop.now_ms += self.script.step_ms


#: the process's GLUT
GLUT = Glut()
