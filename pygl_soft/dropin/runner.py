"""Run an unmodified PyOpenGL + GLUT program headless and capture one frame.

:func:`run_program` runs the program in this process, in its own folder,
with ``sys.argv`` set as if it had been started itself, on one of two
backends:

- ``soft``: ``import OpenGL...`` resolves to pygl_soft (:mod:`.finder`);
- ``mesa``: real PyOpenGL on Mesa's llvmpipe (EGL, no X server), with only
  ``OpenGL.GLUT`` replaced by the headless GLUT, whose window is an EGL
  pbuffer.

The GLUT main loop runs on the deterministic clock of
:mod:`pygl_soft.glut.loop`; at the requested frame the window is read
back and the run ends. Run as ``python -m pygl_soft.dropin.runner``
(what ``pygl-soft compare`` starts for each backend, so that each run has a
fresh process).
"""
from __future__ import annotations

import argparse
import json
import os
import runpy
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

#: key names for --keys: special keys (GLUT_KEY_*) and named ASCII keys
_SPECIAL = {**{f"F{i}": i for i in range(1, 13)}, "LEFT": 100, "UP": 101, "RIGHT": 102, "DOWN": 103,
            "PAGE_UP": 104, "PAGE_DOWN": 105, "HOME": 106, "END": 107, "INSERT": 108}
_ASCII = {"ESC": b"\x1b", "ESCAPE": b"\x1b", "ENTER": b"\r", "RETURN": b"\r", "SPACE": b" ", "TAB": b"\t",
          "BACKSPACE": b"\x08", "DELETE": b"\x7f", "COMMA": b","}


def parse_keys(spec: str | None) -> dict:
    """``"3:a,5:UP,5:ESC"`` -> {3: [("key", b"a")], 5: [("special", 101), ("key", b"\\x1b")]}.

    A key is one character, or the name of a special key (F1..F12, LEFT, UP,
    RIGHT, DOWN, PAGE_UP, PAGE_DOWN, HOME, END, INSERT) or of a control key
    (ESC, ENTER, SPACE, TAB, BACKSPACE, DELETE, COMMA).
    """
    out: dict = {}
    if not spec:
        return out
    for item in spec.split(","):
        frame, sep, key = item.partition(":")
        if not sep or not frame.strip().isdigit() or not key:
            raise ValueError(f"--keys: {item!r} is not FRAME:KEY (e.g. 3:a or 5:UP)")
        name = key.upper()
        if len(key) == 1:
            press = ("key", key.encode("latin-1"))
        elif name in _SPECIAL:
            press = ("special", _SPECIAL[name])
        elif name in _ASCII:
            press = ("key", _ASCII[name])
        else:
            raise ValueError(f"--keys: unknown key {key!r}")
        out.setdefault(int(frame), []).append(press)
    return out


def parse_size(spec: str | None, option: str = "--size"):
    if spec is None:
        return None
    w, sep, h = spec.lower().partition("x")
    if not sep or not w.isdigit() or not h.isdigit() or int(w) <= 0 or int(h) <= 0:
        raise ValueError(f"{option}: {spec!r} is not WIDTHxHEIGHT")
    return int(w), int(h)


@dataclass
class RunResult:
    """What a run gave: the frame (RGBA rows bottom to top) or why there is none."""

    frame: np.ndarray | None
    frames: int
    seconds: float
    error: str | None = None
    backend: str = "soft"
    size: tuple = field(default=(0, 0))


def run_program(program: str, args: list, frame: int, backend: str = "soft", size=None, keys=None,
                step_ms: int = 16, screen=None) -> RunResult:
    """Run ``program`` until its ``frame``-th frame; see the module docstring.

    ``size`` imposes the window's size, ``screen`` the headless screen's
    (GLUT_SCREEN_WIDTH / HEIGHT, what glutFullScreen gives; 1920 x 1080 by
    default).

    Returns
    -------
    RunResult
        ``frame`` is None and ``error`` says why when the program ended,
        stalled or failed before that frame (a traceback of the program's own
        exception is printed to stderr).
    """
    from .. import glut
    from ..glut.loop import FrameCaptured, ProgramStalled, Script
    from ..glut.state import GLUT

    program = str(Path(program).resolve())
    if backend == "soft":
        from .finder import install

        install()
        from ..glut.backends import SoftBackend

        GLUT.backend = SoftBackend()
    elif backend == "mesa":
        os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
        import OpenGL.GL as real_gl

        from .finder import install
        from .pyopengl import _frame_ending

        install(glut_only=True)
        for name in ("glFlush", "glFinish"):  # single-buffered windows end frames there
            setattr(real_gl, name, _frame_ending(getattr(real_gl, name)))
        from ..glut.backends import MesaBackend

        GLUT.backend = MesaBackend()
    else:
        raise ValueError(f"unknown backend {backend!r} (soft or mesa)")
    GLUT.script = Script(step_ms=int(step_ms), keys=keys or {}, frame=int(frame))
    GLUT.reset()
    GLUT.forced_size = size
    if screen is not None:
        GLUT.screen_size = tuple(screen)
    folder = os.path.dirname(program)
    old_cwd, old_argv, old_path = os.getcwd(), sys.argv, list(sys.path)
    os.chdir(folder)
    sys.argv = [program] + list(args)
    sys.path.insert(0, folder)
    start = time.perf_counter()
    error = None
    try:
        runpy.run_path(program, run_name="__main__")
        error = f"the program returned after {GLUT.loop.frames} frame(s), before frame {frame}"
    except FrameCaptured:
        pass
    except SystemExit as exc:
        error = f"the program exited (status {exc.code}) after {GLUT.loop.frames} frame(s), before frame {frame}"
    except ProgramStalled as exc:
        error = str(exc)
    finally:
        seconds = time.perf_counter() - start
        os.chdir(old_cwd)
        sys.argv, sys.path[:] = old_argv, old_path
    w, h = GLUT.window.buffer_size if GLUT.window is not None else (0, 0)  # the frames' size
    del glut
    return RunResult(GLUT.last_frame if error is None else None, GLUT.loop.frames, seconds, error, backend, (w, h))


def save_png(frame: np.ndarray, path: str) -> None:
    """Write a frame as an RGB PNG the right way up (the window as shown; alpha is not displayed)."""
    from PIL import Image

    Image.fromarray(np.ascontiguousarray(frame[::-1, :, :3])).save(path)


def split_args(argv: list, options: dict) -> tuple:
    """Separate our options (``--name value`` or ``--name=value``) from the program's arguments.

    ``options`` maps option names to defaults; ``--`` ends our options.
    Returns ``(values, program_args)``.
    """
    values, rest = dict(options), []
    it = iter(argv)
    for token in it:
        if token == "--":
            rest.extend(it)
            break
        name, eq, value = token.partition("=")
        if name in options:
            if not eq:
                value = next(it, None)
                if value is None:
                    raise ValueError(f"{name} needs a value")
            values[name] = value
        else:
            rest.append(token)
    return values, rest


def main(argv=None) -> int:
    """``python -m pygl_soft.dropin.runner --backend B --frame K --raw OUT.npy [--json F] PROGRAM [args]``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--backend", choices=("soft", "mesa"), default="soft")
    parser.add_argument("--frame", type=int, required=True)
    parser.add_argument("--raw", required=True, help="where to write the frame (numpy .npy, RGBA bottom-up)")
    parser.add_argument("--json", help="where to write the figures")
    parser.add_argument("--size")
    parser.add_argument("--screen")
    parser.add_argument("--keys")
    parser.add_argument("--step-ms", type=int, default=16)
    parser.add_argument("program")
    parser.add_argument("args", nargs=argparse.REMAINDER)
    a = parser.parse_args(argv)
    result = run_program(a.program, a.args, a.frame, a.backend, parse_size(a.size), parse_keys(a.keys),
                         a.step_ms, parse_size(a.screen, "--screen"))
    if result.frame is not None:
        np.save(a.raw, result.frame)
    if a.json:
        Path(a.json).write_text(json.dumps({"frames": result.frames, "seconds": result.seconds,
                                            "error": result.error, "size": result.size}))
    if result.error:
        print(f"pygl-soft ({a.backend}): {result.error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
