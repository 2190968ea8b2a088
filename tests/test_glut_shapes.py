"""GLUT's geometric objects: pygl_soft's GLUT against the real freeglut 3.4.0, and pygl_soft against Mesa.

* ``test_same_as_libglut``: in a subprocess (a crash cannot take pytest
  down), the installed libglut.so.3.12 draws each object on Mesa (called
  through ctypes with the minimum freeglut state set:
  :func:`pygl_soft.glut.freeglut_lib.probe`), and pygl_soft's
  :mod:`pygl_soft.glut.shapes` draws it on the same Mesa context through
  PyOpenGL, lit and textured so that normals and texture coordinates show;
  the images must be identical, and where freeglut keeps its arrays
  (polyhedra, the tea set) the vertex, normal and texture-coordinate arrays
  read back through glGetPointerv must equal the ones pygl_soft passed.
* ``test_soft_equals_mesa``: the same GLUT code drawing through pygl_soft
  (a y-inverted window, as ``pygl-soft run`` has) and through PyOpenGL on a
  Mesa pbuffer window (as ``pygl-soft compare`` has): every pixel equal.
  Unlit with the solid teapot textured, and lit (``test_soft_equals_mesa_lit``).
"""
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import pygl_soft
from pygl_soft.glut import GLUT, shapes
from pygl_soft.glut.backends import MesaBackend, SoftBackend

ROOT = Path(__file__).resolve().parents[1]

#: (call, args, compare freeglut's arrays)
SHAPES = [
    ("glutSolidTeapot", [0.6], True), ("glutSolidTeapot", [0.5], True), ("glutWireTeapot", [0.7], True),
    ("glutSolidCube", [1.0], True), ("glutSolidCube", [0.7], False), ("glutWireCube", [1.2], False),
    ("glutSolidSphere", [0.8, 16, 12], False), ("glutWireSphere", [0.8, 10, 7], False),
    ("glutSolidTorus", [0.2, 0.6, 10, 16], False), ("glutWireTorus", [0.15, 0.6, 8, 12], False),
    ("glutSolidCone", [0.6, 1.2, 12, 5], False), ("glutWireCone", [0.6, 1.2, 9, 3], False),
    ("glutSolidCylinder", [0.5, 1.0, 10, 4], False), ("glutWireCylinder", [0.5, 1.0, 7, 2], False),
    ("glutSolidDodecahedron", [], True), ("glutWireDodecahedron", [], True),
    ("glutSolidIcosahedron", [], True), ("glutWireIcosahedron", [], True),
    ("glutSolidOctahedron", [], True), ("glutWireOctahedron", [], True),
    ("glutSolidTetrahedron", [], True), ("glutWireTetrahedron", [], True),
    ("glutSolidRhombicDodecahedron", [], True), ("glutWireRhombicDodecahedron", [], True),
    ("glutSolidSierpinskiSponge", [2, [0.1, 0.0, -0.1], 1.2], False),
    ("glutWireSierpinskiSponge", [1, [0.0, 0.0, 0.0], 1.0], False),
    ("glutSolidTeacup", [1.0], True), ("glutWireTeacup", [1.0], True),
    ("glutSolidTeaspoon", [1.5], True), ("glutWireTeaspoon", [1.5], True),
]


def run_probe(cases):
    """:func:`pygl_soft.glut.freeglut_lib.probe` in a subprocess; its per-case results."""
    proc = subprocess.run([sys.executable, "-m", "pygl_soft.glut.freeglut_lib"], input=json.dumps(cases),
                          capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert proc.returncode == 0, f"the freeglut probe failed (status {proc.returncode}):\n{proc.stderr[-3000:]}"
    return json.loads(proc.stdout.strip().splitlines()[-1])


def test_same_as_libglut():
    cases = [{"call": c, "args": a, "scene": "lit", "arrays": arr} for c, a, arr in SHAPES]
    results = run_probe(cases)
    bad = [(r["call"], r["args"], r["differ"], r["arrays"]) for r in results
           if not r["exact"] or r["error"] or (r["arrays"] is not None and not r["arrays"])]
    assert not bad, bad
    assert all(r["lit"] > 20 for r in results), [(r["call"], r["lit"]) for r in results]
    assert [r["arrays"] for r in results] == [arr or None for _, _, arr in SHAPES]


# -- pygl_soft against Mesa ------------------------------------------------------------------------------

SIZE = 64


def _scene(gl, textured: bool) -> None:
    gl.glViewport(0, 0, SIZE, SIZE)
    gl.glClearColor(0.1, 0.1, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.6, 1.6, -1.6, 1.6, -4, 4)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glRotatef(25.0, 1.0, 0.0, 0.0)
    gl.glRotatef(-35.0, 0.0, 1.0, 0.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glColor3f(0.9, 0.8, 0.3)
    if textured:
        checker = (np.indices((8, 8)).sum(0) % 2 * 200 + 40).astype(np.uint8)
        rgba = np.ascontiguousarray(np.stack([checker, 255 - checker, checker // 2, np.full_like(checker, 255)], -1))
        tex = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 8, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, rgba)
        gl.glEnable(gl.GL_TEXTURE_2D)
    else:
        gl.glDisable(gl.GL_TEXTURE_2D)


@pytest.fixture(scope="module")
def backends(mesa):
    """(draw(backend, fn) -> frame, soft factory, the Mesa backend); restores the session's Mesa context after."""
    from pygl_soft.reference import _state

    mesa_backend = MesaBackend()
    mesa_backend.create_window(SIZE, SIZE, True)
    saved = GLUT._backend, GLUT.initialised
    GLUT.initialised = True

    def draw(backend, fn, textured=False):
        GLUT.backend = backend
        backend.make_current()
        _scene(backend.gl, textured)
        fn()
        return backend.read_frame()

    yield draw, mesa_backend
    GLUT._backend, GLUT.initialised = saved
    pygl_soft.make_current(None)
    _state["egl"].make_current()


def _soft():
    backend = SoftBackend()
    backend.create_window(SIZE, SIZE, True)
    return backend


@pytest.mark.parametrize("call,args", [(c, a) for c, a, _ in SHAPES], ids=lambda v: str(v))
def test_soft_equals_mesa(backends, call, args):
    draw, mesa_backend = backends
    textured = call == "glutSolidTeapot"
    fn = lambda: getattr(shapes, call)(*args)  # noqa: E731
    theirs = draw(mesa_backend, fn, textured)
    ours = draw(_soft(), fn, textured)
    assert int(mesa_backend.gl.glGetError()) == 0
    background = theirs[0, 0]
    assert (theirs != background).any(-1).sum() > 20, "the object should cover some pixels"
    differ = int((ours != theirs).any(-1).sum())
    assert differ == 0, f"{differ} of {SIZE * SIZE} pixels differ"


LIT = [("glutSolidTeapot", [0.6]), ("glutWireTeapot", [0.6]), ("glutSolidSphere", [0.8, 16, 12]),
       ("glutSolidTorus", [0.2, 0.6, 10, 16]), ("glutSolidCube", [1.0]), ("glutSolidDodecahedron", []),
       ("glutSolidCone", [0.6, 1.2, 12, 5]), ("glutSolidCylinder", [0.5, 1.0, 10, 4]),
       ("glutSolidTeacup", [1.0])]


@pytest.mark.parametrize("call,args", LIT, ids=lambda v: str(v))
def test_soft_equals_mesa_lit(backends, call, args):
    """Lit (one directional light, colour material) under a perspective projection: the normals show."""
    draw, mesa_backend = backends

    def fn():
        gl = GLUT.backend.gl
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.5, 20.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glTranslatef(0.0, 0.0, -3.5)
        gl.glRotatef(25.0, 1.0, 0.0, 0.0)
        gl.glRotatef(-35.0, 0.0, 1.0, 0.0)
        for cap in (gl.GL_LIGHTING, gl.GL_LIGHT0, gl.GL_COLOR_MATERIAL):
            gl.glEnable(cap)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.6, 1.0, 0.0))
        gl.glColor3f(0.8, 0.6, 0.2)
        getattr(shapes, call)(*args)
        for cap in (gl.GL_LIGHTING, gl.GL_LIGHT0, gl.GL_COLOR_MATERIAL):
            gl.glDisable(cap)

    theirs = draw(mesa_backend, fn)
    ours = draw(_soft(), fn)
    assert int(mesa_backend.gl.glGetError()) == 0
    assert (theirs != theirs[0, 0]).any(-1).sum() > 20
    differ = int((ours != theirs).any(-1).sum())
    assert differ == 0, f"{differ} of {SIZE * SIZE} pixels differ"


def test_client_state_left_as_freeglut_leaves_it(backends):
    """After a solid teapot the arrays are disabled again and the pointers stay set (fghDrawGeometrySolid11)."""
    from pygl_soft import GL

    draw, _ = backends
    draw(_soft(), lambda: shapes.glutSolidTeapot(1.0), True)
    for cap in (GL.GL_VERTEX_ARRAY, GL.GL_NORMAL_ARRAY, GL.GL_TEXTURE_COORD_ARRAY):
        assert not GL.glIsEnabled(cap)
    assert int(GL.glGetIntegerv(GL.GL_VERTEX_ARRAY_SIZE)) == 3
    assert int(GL.glGetIntegerv(GL.GL_TEXTURE_COORD_ARRAY_SIZE)) == 2


def test_teapot_normals_from_first_scale():
    """freeglut computes the tea set's normals once, from the first call's scale (fghTeaset's cache)."""
    shapes.reset_caches()
    first = shapes.teaset("teapot", False).arrays(np.float32(0.5))[1].copy()
    verts_a = shapes.teaset("teapot", False).arrays(np.float32(2.0))[0].copy()
    assert np.array_equal(shapes.teaset("teapot", False).norms, first, equal_nan=True)
    shapes.reset_caches()
    verts_b = shapes.teaset("teapot", False).arrays(np.float32(2.0))[0]
    assert np.array_equal(verts_a, verts_b)
    shapes.reset_caches()


def test_not_initialised_and_bad_counts():
    saved = GLUT.initialised
    GLUT.initialised = False
    try:
        with pytest.raises(RuntimeError, match="glutSolidTeapot.*glutInit"):
            shapes.glutSolidTeapot(1.0)
    finally:
        GLUT.initialised = saved
    GLUT.initialised = True
    try:
        with pytest.raises(ValueError, match="negative"):
            shapes.glutSolidSphere(1.0, -3, 4)
        shapes.glutSolidSphere(1.0, 0, 4)  # nothing to draw: no GL call at all
        shapes.glutSolidTorus(0.1, 1.0, 1, 5)
    finally:
        GLUT.initialised = saved
