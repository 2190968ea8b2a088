"""The drop-in runner: unmodified PyOpenGL + GLUT programs on pygl_soft, and compared with Mesa (issue 5).

The programs are small ones written here (and the corpus in
examples/tutorials/); each run happens in a fresh process, as the
``pygl-soft`` command runs it.
"""
import json
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from conformance import tutorials

ROOT = Path(__file__).resolve().parents[1]


def _cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "pygl_soft.cli", *map(str, args)], capture_output=True, text=True,
                          cwd=cwd or ROOT)


def _program(tmp_path, body: str, name="prog.py") -> Path:
    path = tmp_path / name
    path.write_text(textwrap.dedent(body))
    return path


HEADER = """
    import sys
    from OpenGL.GL import *
    from OpenGL.GLUT import *
"""


@pytest.mark.mesa
@pytest.mark.parametrize("case", tutorials.cases(), ids=lambda c: c.id)
def test_corpus_against_mesa(tmp_path, case):
    """Each corpus case is identical to Mesa's frame, or a listed expected failure with its figures."""
    result = tutorials.run_case(case, output=tmp_path / "cmp")
    assert result.soft_error is None and result.mesa_error is None, str(result)
    if case.id in tutorials.EXPECTED_FAILURES:
        figures, _ = tutorials.EXPECTED_FAILURES[case.id]
        assert not result.identical, f"{case.id} is now exact: take it off EXPECTED_FAILURES"
        assert str(result).split(": ", 1)[1].startswith(figures.split(" pixels")[0]), str(result)
    else:
        assert result.identical, str(result)
    figures = json.loads((tmp_path / "cmp" / "figures.json").read_text())
    assert figures["exact"] == result.exact and figures["pixels"] == result.pixels
    for name in ("pygl_soft.png", "mesa.png", "diff.png"):
        assert (tmp_path / "cmp" / name).stat().st_size > 0


def test_compare_command_exit_status(tmp_path):
    """``pygl-soft compare`` exits 0 only for identical frames (1 otherwise)."""
    good = _cli("compare", ROOT / "examples/tutorials/checkerboard.py", "--frame", 5, "--output", tmp_path / "a")
    assert good.returncode == 0, good.stdout + good.stderr
    assert "12288/12288 pixels exact" in good.stdout
    static = _program(tmp_path, HEADER + """
    def display():
        glClear(GL_COLOR_BUFFER_BIT)
        glutSwapBuffers()
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA)
    glutCreateWindow(b"s")
    glutDisplayFunc(display)
    glutMainLoop()
    """)
    bad = _cli("compare", static, "--frame", 3, "--output", tmp_path / "b")  # never drawn: nothing to compare
    assert bad.returncode == 1 and "not compared" in bad.stdout, bad.stdout + bad.stderr


def test_run_writes_png_and_honours_size(tmp_path):
    out = tmp_path / "f.png"
    proc = _cli("run", ROOT / "examples/tutorials/checkerboard.py", "--frame", 2, "--output", out, "--size", "40x30")
    assert proc.returncode == 0, proc.stderr
    from PIL import Image

    with Image.open(out) as im:
        assert im.size == (40, 30)


def test_gl_error_raises_glerror_and_checking_can_be_turned_off(tmp_path):
    body = HEADER + """
    import OpenGL.error
    glutInit(sys.argv)
    glutCreateWindow(b"x")
    try:
        glEnable(0x1234)
    except OpenGL.error.GLError as exc:
        print("raised", exc.err, exc.description, exc.baseOperation.__name__)
    glBegin(GL_TRIANGLES)
    glEnable(GL_TEXTURE_2D)   # not allowed inside glBegin: reported by glEnd, not here
    print("inside begin: no raise")
    try:
        glEnd()
    except OpenGL.error.GLError as exc:
        print("glEnd raised", exc.err)
    """
    prog = _program(tmp_path, body)
    proc = subprocess.run([sys.executable, "-c", "import sys; from pygl_soft.dropin.finder import install; install();"
                           f"import runpy; runpy.run_path({str(prog)!r}, run_name='__main__')"],
                          capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert lines[0] == "raised 1280 b'invalid enumerant' glEnable"
    assert lines[1] == "inside begin: no raise"
    assert lines[2] == "glEnd raised 1282"
    body_off = "import OpenGL\nOpenGL.ERROR_CHECKING = False\n" + textwrap.dedent(HEADER) + textwrap.dedent("""
    glutInit(sys.argv)
    glutCreateWindow(b"x")
    glEnable(0x1234)
    print("no raise", glGetError())
    """)
    prog = _program(tmp_path, body_off, "off.py")
    proc = subprocess.run([sys.executable, "-c", "from pygl_soft.dropin.finder import install; install();"
                           f"import runpy; runpy.run_path({str(prog)!r}, run_name='__main__')"],
                          capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "no raise 1280"


def test_extension_modules_give_suffixed_names():
    code = ("from pygl_soft.dropin.finder import install; install()\n"
            "from OpenGL.GL.ARB.multitexture import *\n"
            "import OpenGL.GL as GL\n"
            "print(glActiveTextureARB is GL.glActiveTexture, GL_TEXTURE1_ARB == GL.GL_TEXTURE1,"
            " glInitMultitextureARB())\n"
            "from OpenGL.GL.EXT.texture_env_combine import GL_COMBINE_EXT\n"
            "print(GL_COMBINE_EXT == GL.GL_COMBINE)\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == ["True", "True", "True", "True"]


def test_unimplemented_call_is_named(tmp_path):
    body = HEADER + """
    glutInit(sys.argv)
    glutCreateWindow(b"x")
    glAccum(GL_LOAD, 1.0)
    """
    out = tmp_path / "f.png"
    proc = _cli("run", _program(tmp_path, body), "--frame", 1, "--output", out)
    assert proc.returncode != 0
    assert "glAccum is not implemented by pygl_soft" in proc.stderr


def test_keys_timers_and_clock_are_deterministic(tmp_path):
    body = HEADER + """
    log = []
    def display():
        log.append(("display", glutGet(GLUT_ELAPSED_TIME)))
        glClear(GL_COLOR_BUFFER_BIT)
        glutSwapBuffers()
    def timer(v):
        log.append(("timer", v, glutGet(GLUT_ELAPSED_TIME)))
        glutPostRedisplay()
        glutTimerFunc(100, timer, v + 1)
    def key(k, x, y):
        log.append(("key", k))
    def special(k, x, y):
        log.append(("special", k))
    def reshape(w, h):
        log.append(("reshape", w, h))
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA)
    glutInitWindowSize(20, 10)
    glutCreateWindow(b"t")
    glutDisplayFunc(display); glutReshapeFunc(reshape); glutKeyboardFunc(key); glutSpecialFunc(special)
    glutTimerFunc(100, timer, 0)
    import atexit
    atexit.register(lambda: print(log))
    glutMainLoop()
    """
    code = ("from pygl_soft.dropin.runner import run_program, parse_keys\n"
            f"r = run_program({str(_program(tmp_path, body))!r}, [], 4, 'soft', keys=parse_keys('2:a,3:UP'))\n"
            "print(r.error, r.frames)\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    first, log = proc.stdout.splitlines()
    assert first == "None 4"
    # reshape, display (frame 1 at 0 ms), key 'a' before frame 2, the timer at 100 ms (the clock jumped),
    # display (frame 2), the special key before frame 3, the timer at 200 ms, frame 3 ...
    assert log == str([("reshape", 20, 10), ("display", 0), ("key", b"a"), ("timer", 0, 100), ("display", 100),
                       ("special", 101), ("timer", 1, 200), ("display", 200), ("timer", 2, 300), ("display", 300)])


def test_static_program_stalls_with_a_clear_error(tmp_path):
    body = HEADER + """
    def display():
        glClear(GL_COLOR_BUFFER_BIT)
        glutSwapBuffers()
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA)
    glutCreateWindow(b"s")
    glutDisplayFunc(display)
    glutMainLoop()
    """
    prog = _program(tmp_path, body)
    ok = _cli("run", prog, "--frame", 1, "--output", tmp_path / "a.png")
    assert ok.returncode == 0, ok.stderr
    stalled = _cli("run", prog, "--frame", 3, "--output", tmp_path / "b.png")
    assert stalled.returncode == 1
    assert "drew 1 frame(s) and then waited for input that never comes" in stalled.stderr


def test_single_buffered_frames_end_at_glflush(tmp_path):
    body = HEADER + """
    n = [0]
    def display():
        n[0] += 1
        glClearColor(0.1 * n[0], 0, 0, 1)
        glClear(GL_COLOR_BUFFER_BIT)
        glFlush()
        glutPostRedisplay()
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
    glutInitWindowSize(8, 8)
    glutCreateWindow(b"s")
    glutDisplayFunc(display)
    glutMainLoop()
    """
    prog = _program(tmp_path, body)
    out = tmp_path / "f.png"
    proc = _cli("run", prog, "--frame", 3, "--output", out)
    assert proc.returncode == 0, proc.stderr
    from PIL import Image

    with Image.open(out) as im:  # the third frame's clear: fl(0.3) * 255 = 76.5, rounded to even
        assert np.asarray(im)[0, 0].tolist() == [76, 0, 0]
    same = _cli("compare", prog, "--frame", 3, "--output", tmp_path / "cmp")
    assert same.returncode == 0, same.stdout + same.stderr
