"""The installed freeglut library, read with ctypes: its exported font structures.

Used by scripts/extract_freeglut_data.py (to generate the data modules) and
by the tests (to check the generated modules still equal the library). The
structure layouts are freeglut 3.4.0's ``fg_internal.h``::

    struct SFG_Font       { char *Name; int Quantity; int Height; const GLubyte **Characters;
                            float xorig, yorig; };
    struct SFG_StrokeFont { char *Name; int Quantity; GLfloat Height; const SFG_StrokeChar **Characters; };
    struct SFG_StrokeChar { GLfloat Right; int Number; const SFG_StrokeStrip *Strips; };
    struct SFG_StrokeStrip{ int Number; const SFG_StrokeVertex *Vertices; };
    struct SFG_StrokeVertex { GLfloat X, Y; };

Nothing here is needed at run time: pygl_soft's GLUT draws from the
generated modules.
"""
from __future__ import annotations

import ctypes

#: Debian 12's freeglut 3.4.0 (package libglut3.12)
LIBRARY = "libglut.so.3.12"

#: exported bitmap fonts, in GLUT's font-id order from GLUT_BITMAP_9_BY_15 on
BITMAP_SYMBOLS = ("fgFontFixed9x15", "fgFontFixed8x13", "fgFontTimesRoman10", "fgFontTimesRoman24",
                  "fgFontHelvetica10", "fgFontHelvetica12", "fgFontHelvetica18")
STROKE_SYMBOLS = ("fgStrokeRoman", "fgStrokeMonoRoman")


class SFG_Font(ctypes.Structure):
    _fields_ = [("Name", ctypes.c_char_p), ("Quantity", ctypes.c_int), ("Height", ctypes.c_int),
                ("Characters", ctypes.POINTER(ctypes.POINTER(ctypes.c_ubyte))),
                ("xorig", ctypes.c_float), ("yorig", ctypes.c_float)]


class SFG_StrokeVertex(ctypes.Structure):
    _fields_ = [("X", ctypes.c_float), ("Y", ctypes.c_float)]


class SFG_StrokeStrip(ctypes.Structure):
    _fields_ = [("Number", ctypes.c_int), ("Vertices", ctypes.POINTER(SFG_StrokeVertex))]


class SFG_StrokeChar(ctypes.Structure):
    _fields_ = [("Right", ctypes.c_float), ("Number", ctypes.c_int), ("Strips", ctypes.POINTER(SFG_StrokeStrip))]


class SFG_StrokeFont(ctypes.Structure):
    _fields_ = [("Name", ctypes.c_char_p), ("Quantity", ctypes.c_int), ("Height", ctypes.c_float),
                ("Characters", ctypes.POINTER(ctypes.POINTER(SFG_StrokeChar)))]


def load(path: str = LIBRARY) -> ctypes.CDLL:
    """The library (raises OSError naming the Debian package when it is missing)."""
    try:
        return ctypes.CDLL(path)
    except OSError as exc:
        raise OSError(f"{exc}; install the Debian package libglut3.12 (freeglut 3.4.0)") from exc


def library_file(lib) -> str:
    """The file the loaded library ``lib`` was mapped from (read from /proc/self/maps)."""
    name = lib._name.rsplit("/", 1)[-1]
    with open("/proc/self/maps") as maps:
        for line in maps:
            path = line.split()[-1] if len(line.split()) >= 6 else ""
            if path.rsplit("/", 1)[-1].startswith(name):
                return path
    raise OSError(f"cannot find the file of the loaded library {lib._name}")


def read_bitmap_font(lib, symbol: str):
    """(name, height, xorig, yorig, glyphs): each glyph None or bytes (width, then height rows)."""
    font = SFG_Font.in_dll(lib, symbol)
    glyphs = []
    for c in range(font.Quantity):
        face = font.Characters[c]
        if not face:
            glyphs.append(None)
            continue
        width = face[0]
        glyphs.append(bytes(face[i] for i in range(1 + font.Height * ((width + 7) // 8))))
    return font.Name.decode("latin-1"), font.Height, font.xorig, font.yorig, tuple(glyphs)


def read_stroke_font(lib, symbol: str):
    """(name, height, chars): each char None or (right, strips), a strip a flat (x0, y0, x1, ...) tuple."""
    font = SFG_StrokeFont.in_dll(lib, symbol)
    chars = []
    for c in range(font.Quantity):
        ptr = font.Characters[c]
        if not ptr:
            chars.append(None)
            continue
        ch = ptr.contents
        strips = []
        for s in range(ch.Number):
            strip = ch.Strips[s]
            strips.append(tuple(v for k in range(strip.Number) for v in (strip.Vertices[k].X, strip.Vertices[k].Y)))
        chars.append((ch.Right, tuple(strips)))
    return font.Name.decode("latin-1"), font.Height, tuple(chars)


# -- the reference probe: the real freeglut drawing on Mesa, next to pygl_soft's GLUT code on Mesa ----------

#: fgState.Initialised's offset (the byte FREEGLUT_EXIT_IF_NOT_INITIALISED tests: ``cmpb $0, 0x1c(fgState)``
#: in libglut.so.3.12's glutSolidTeapot) and fgStructure.CurrentWindow's (``mov 0x30(fgStructure)`` in
#: fghDrawGeometrySolid); a zeroed window reads as: no shader attributes' HasOpenGL20 path, no normals shown
STATE_INITIALISED = 0x1C
STRUCTURE_CURRENT_WINDOW = 0x30


def _fake_init(lib):
    """The least freeglut state its shape and font calls read: Initialised, and a zeroed current window."""
    state = ctypes.addressof(ctypes.c_uint8.in_dll(lib, "fgState"))
    ctypes.c_uint8.from_address(state + STATE_INITIALISED).value = 1
    window = (ctypes.c_uint8 * 65536)()
    structure = ctypes.addressof(ctypes.c_uint8.in_dll(lib, "fgStructure"))
    ctypes.c_void_p.from_address(structure + STRUCTURE_CURRENT_WINDOW).value = ctypes.addressof(window)
    return window


def _c_call(lib, name: str, args):
    fn = getattr(lib, name)
    conv = []
    for a in args:
        if isinstance(a, float):
            conv.append(ctypes.c_double(a))
        elif isinstance(a, int):
            conv.append(ctypes.c_int(a))
        elif isinstance(a, (list, tuple)):
            conv.append((ctypes.c_double * len(a))(*a))
        else:
            conv.append(a)
    fn.restype = None
    fn(*conv)


def probe(cases, size=(96, 96)) -> list:
    """Draw each case with the real freeglut and with :mod:`.shapes` / :mod:`.fonts`, both on Mesa.

    ``cases``: a list of dicts ``{"call": "glutSolidTeapot", "args": [0.6], "scene": "lit" | "flat" |
    "text", "arrays": bool}``. Returns per case ``{"exact": bool, "differ": int, "lit": int,
    "arrays": None | bool}``: the two images compared pixel for pixel, and (``arrays``) freeglut's own
    vertex / normal / texture-coordinate arrays (read back through glGetPointerv: freeglut leaves its
    cached arrays bound) against the ones pygl_soft's GLUT passed. Meant to run in a subprocess
    (``python -m pygl_soft.glut.freeglut_lib``): calling into freeglut this way could crash.
    """
    import numpy as np
    import OpenGL

    OpenGL.ERROR_CHECKING = False
    from ..reference.egl import EGLContext

    w, h = size
    EGLContext(w, h)
    import OpenGL.GL as gl

    from . import GLUT, fonts, shapes

    class _Backend:
        name = "mesa-probe"

    _Backend.gl = gl
    GLUT.backend = _Backend()
    GLUT.initialised = True
    lib = load()
    keep = _fake_init(lib)
    tex = int(gl.glGenTextures(1))
    checker = (np.indices((16, 16)).sum(0) % 2 * 200 + 40).astype(np.uint8)
    rgba = np.stack([checker, 255 - checker, checker // 2, np.full_like(checker, 255)], -1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 16, 16, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, rgba)

    def scene(kind):
        gl.glViewport(0, 0, w, h)
        gl.glClearColor(0.1, 0.1, 0.2, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        for cap in (gl.GL_LIGHTING, gl.GL_LIGHT0, gl.GL_DEPTH_TEST, gl.GL_TEXTURE_2D, gl.GL_COLOR_MATERIAL):
            gl.glDisable(cap)
        gl.glColor3f(0.9, 0.8, 0.3)
        if kind == "text":
            gl.glOrtho(0, w, 0, h, -1, 1)
            gl.glRasterPos2f(3.0, 40.0)
            return
        gl.glOrtho(-1.6, 1.6, -1.6, 1.6, -4, 4)
        gl.glRotatef(25.0, 1.0, 0.0, 0.0)
        gl.glRotatef(-35.0, 0.0, 1.0, 0.0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        if kind == "lit":
            gl.glEnable(gl.GL_LIGHTING)
            gl.glEnable(gl.GL_LIGHT0)
            gl.glEnable(gl.GL_COLOR_MATERIAL)
            gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.6, 1.0, 0.0))
            gl.glEnable(gl.GL_TEXTURE_2D)

    def frame():
        gl.glFinish()
        return np.frombuffer(gl.glReadPixels(0, 0, w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8).copy()

    def read(pname, count):
        addr = gl.glGetPointerv(pname)
        if isinstance(addr, (int, np.integer)):
            addr = int(addr)  # PyOpenGL answers a numpy integer
        elif addr is not None:
            addr = getattr(addr, "value", None)
        if not addr or not count:
            return None
        return np.ctypeslib.as_array((ctypes.c_float * count).from_address(addr)).copy()

    passed = {}
    real_solid, real_wire = shapes.draw_solid, shapes.draw_wire

    def spy_solid(v, n, t, *rest):
        passed.update(v=v, n=n, t=t)
        real_solid(v, n, t, *rest)

    def spy_wire(v, n, *rest):
        passed.update(v=v, n=n, t=None)
        real_wire(v, n, *rest)

    shapes.draw_solid, shapes.draw_wire = spy_solid, spy_wire
    out = []
    for case in cases:
        name, args, kind = case["call"], list(case["args"]), case.get("scene", "flat")
        font_call = name.startswith(("glutBitmap", "glutStroke"))
        c_args = list(args)
        py_args = list(args)
        if font_call:
            font = getattr(fonts, args[0])
            c_args[0] = ctypes.c_void_p(ctypes.addressof(ctypes.c_void_p.in_dll(lib, _GLUT_FONT_SYMBOL[args[0]])))
            py_args[0] = font
            if isinstance(args[1], str):
                c_args[1] = ctypes.c_char_p(args[1].encode("latin-1"))
        scene(kind)
        _c_call(lib, name, c_args)
        theirs = frame()
        sizes = {}
        if case.get("arrays"):
            passed.clear()
            scene(kind)
            getattr(shapes, name)(*py_args)
            v, n, t = passed["v"], passed["n"], passed["t"]
            scene(kind)
            _c_call(lib, name, c_args)
            fv = read(gl.GL_VERTEX_ARRAY_POINTER, len(v))
            fn = read(gl.GL_NORMAL_ARRAY_POINTER, len(n))
            ft = read(gl.GL_TEXTURE_COORD_ARRAY_POINTER, len(t)) if t is not None else None
            same = bool(np.array_equal(fv, v, equal_nan=True) and np.array_equal(fn, n, equal_nan=True)
                        and (t is None or np.array_equal(ft, t, equal_nan=True)))
            sizes = {"arrays": same, "vertices": len(v) // 3}
        scene(kind)
        getattr(fonts if font_call else shapes, name)(*py_args)
        ours = frame()
        err = int(gl.glGetError())
        differ = int((ours.reshape(-1, 4) != theirs.reshape(-1, 4)).any(1).sum())
        background = theirs.reshape(-1, 4)[0]
        lit = int((theirs.reshape(-1, 4) != background).any(1).sum())
        out.append(dict(call=name, args=args, exact=differ == 0, differ=differ, lit=lit, error=err,
                        arrays=sizes.get("arrays"), vertices=sizes.get("vertices")))
    del keep
    return out


#: GLUT font handle name -> the libglut data symbol whose address is the handle (freeglut_std.h)
_GLUT_FONT_SYMBOL = {
    "GLUT_STROKE_ROMAN": "glutStrokeRoman", "GLUT_STROKE_MONO_ROMAN": "glutStrokeMonoRoman",
    "GLUT_BITMAP_9_BY_15": "glutBitmap9By15", "GLUT_BITMAP_8_BY_13": "glutBitmap8By13",
    "GLUT_BITMAP_TIMES_ROMAN_10": "glutBitmapTimesRoman10", "GLUT_BITMAP_TIMES_ROMAN_24": "glutBitmapTimesRoman24",
    "GLUT_BITMAP_HELVETICA_10": "glutBitmapHelvetica10", "GLUT_BITMAP_HELVETICA_12": "glutBitmapHelvetica12",
    "GLUT_BITMAP_HELVETICA_18": "glutBitmapHelvetica18",
}


if __name__ == "__main__":
    import json
    import sys

    print(json.dumps(probe(json.loads(sys.stdin.read()))))
