"""A longer GLU sweep: pygl_soft's GLU against the system libGLU, call for call.

libGLU (libglu1-mesa 9.0.2) is loaded in a subprocess after a small recording
library that defines the GL entry points it imports (glBegin, glVertex3f,
glMultMatrixd, glTexImage2D, ...); the dynamic linker binds libGLU to those,
so every GL call libGLU makes is written out with its exact float / double
arguments (``%a``). pygl_soft's GLU runs against a Python recorder with the
same output format, and the two streams must be identical.

This needs a C compiler (``cc``) and is not part of the test suite (the
tests compare through Mesa instead: feedback streams, matrices, texture
levels). Run as ``python -m conformance.glu_cases [N] [SEED]``.
"""
from __future__ import annotations

import math
import os
import random
import subprocess
import sys
import tempfile

import numpy as np

from pygl_soft.glu import _backend
from pygl_soft.glu import matrices as M
from pygl_soft.glu import quadrics as Q
from pygl_soft.glu.constants import (GLU_FILL, GLU_FLAT, GLU_INSIDE, GLU_LINE, GLU_NONE, GLU_OUTSIDE, GLU_POINT,
                                     GLU_SILHOUETTE, GLU_SMOOTH)

_SHIM = r"""
#include <stdio.h>
static FILE *out;
void shim_open(const char *p){ out = fopen(p, "w"); }
void shim_close(void){ fclose(out); }
void shim_mark(void){ fprintf(out, "MARK\n"); }
#define L(...) fprintf(out, __VA_ARGS__)
void glBegin(unsigned m){ L("glBegin %u\n", m); }
void glEnd(void){ L("glEnd\n"); }
void glNormal3f(float a,float b,float c){ L("glNormal3f %a %a %a\n",a,b,c); }
void glTexCoord2f(float a,float b){ L("glTexCoord2f %a %a\n",a,b); }
void glVertex3f(float a,float b,float c){ L("glVertex3f %a %a %a\n",a,b,c); }
void glMultMatrixd(const double *m){ L("glMultMatrixd"); for(int i=0;i<16;i++) L(" %a", m[i]); L("\n"); }
void glMultMatrixf(const float *m){ L("glMultMatrixf"); for(int i=0;i<16;i++) L(" %a", m[i]); L("\n"); }
void glTranslated(double a,double b,double c){ L("glTranslated %a %a %a\n",a,b,c); }
void glTranslatef(float a,float b,float c){ L("glTranslatef %a %a %a\n",a,b,c); }
void glScalef(float a,float b,float c){ L("glScalef %a %a %a\n",a,b,c); }
void glOrtho(double a,double b,double c,double d,double e,double f){ L("glOrtho %a %a %a %a %a %a\n",a,b,c,d,e,f); }
"""

_DRIVER = r"""
import ctypes, sys
shim = ctypes.CDLL(sys.argv[1], mode=ctypes.RTLD_GLOBAL)
glu = ctypes.CDLL("libGLU.so.1")
glu.gluNewQuadric.restype = ctypes.c_void_p
D = ctypes.c_double
nan, inf = float("nan"), float("inf")
shim.shim_open(sys.argv[2].encode())
q = ctypes.c_void_p(glu.gluNewQuadric())
exec(open(sys.argv[3]).read())
shim.shim_close()
"""


def _hex(x: float) -> str:
    """C's ``%a`` of a double (NaN / inf as glibc prints them)."""
    if math.isnan(x):
        return "-nan" if math.copysign(1.0, x) < 0 else "nan"
    if math.isinf(x):
        return "-inf" if x < 0 else "inf"
    s = x.hex()
    if s in ("0x0.0p+0", "-0x0.0p+0"):
        return s.replace("0x0.0p+0", "0x0p+0")
    mant, exp = s.split("p")
    return mant.rstrip("0").rstrip(".") + "p" + exp


class Recorder:
    """A GL namespace that prints the calls in the shim's format."""

    def __init__(self):
        self.lines = []

    def _f(self, v):
        return _hex(float(np.float32(v)))

    def glBegin(self, m):
        self.lines.append(f"glBegin {int(m)}")

    def glEnd(self):
        self.lines.append("glEnd")

    def glNormal3f(self, *a):
        self.lines.append("glNormal3f " + " ".join(map(self._f, a)))

    def glTexCoord2f(self, *a):
        self.lines.append("glTexCoord2f " + " ".join(map(self._f, a)))

    def glVertex3f(self, *a):
        self.lines.append("glVertex3f " + " ".join(map(self._f, a)))

    def glMultMatrixd(self, m):
        self.lines.append("glMultMatrixd " + " ".join(_hex(float(v)) for v in m))

    def glMultMatrixf(self, m):
        self.lines.append("glMultMatrixf " + " ".join(map(self._f, m)))

    def glTranslated(self, *a):
        self.lines.append("glTranslated " + " ".join(_hex(float(v)) for v in a))

    def glTranslatef(self, *a):
        self.lines.append("glTranslatef " + " ".join(map(self._f, a)))

    def glScalef(self, *a):
        self.lines.append("glScalef " + " ".join(map(self._f, a)))

    def glOrtho(self, *a):
        self.lines.append("glOrtho " + " ".join(_hex(float(v)) for v in a))


_QFN = {"sphere": "gluSphere", "cylinder": "gluCylinder", "disk": "gluDisk", "partial": "gluPartialDisk"}


def undefined(case) -> bool:
    """Where libGLU emits uninitialised stack memory (see pygl_soft/glu/quadrics.py)."""
    kind, state, args = case
    if kind in ("sphere", "cylinder") and state[0] == GLU_FLAT and state[3] in (GLU_POINT, GLU_SILHOUETTE):
        return True
    return kind == "sphere" and args[2] > args[1]


def quadric_cases(n: int, seed: int) -> list:
    rnd = random.Random(seed)
    cases = []
    while len(cases) < n:
        kind = rnd.choice(list(_QFN))
        state = (rnd.choice([GLU_NONE, GLU_FLAT, GLU_SMOOTH]), rnd.random() < 0.5,
                 rnd.choice([GLU_OUTSIDE, GLU_INSIDE]), rnd.choice([GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT]))
        sl, st = rnd.choice([2, 3, 4, 5, 7, 8, 12, 16, 20, 32, 33, 250]), rnd.choice([1, 2, 3, 4, 5, 8, 10, 16])
        if kind == "sphere":
            args = (rnd.choice([0.0, 0.5, 1.0, rnd.uniform(0, 5)]), sl, st)
        elif kind == "cylinder":
            args = (rnd.choice([0.0, 1.0, rnd.uniform(0, 3)]), rnd.choice([0.0, 0.7, rnd.uniform(0, 3)]),
                    rnd.choice([0.0, 1.0, rnd.uniform(0, 4)]), sl, st)
        else:
            outer = rnd.choice([1.0, 2.0, rnd.uniform(0.1, 3)])
            args = (rnd.choice([0.0, outer, outer * rnd.random()]), outer, sl, st)
            if kind == "partial":
                args += (rnd.choice([0.0, -45.0, rnd.uniform(-400, 400)]),
                         rnd.choice([360.0, 90.0, -90.0, 400.0, -400.0, rnd.uniform(-400, 400)]))
        case = (kind, state, args)
        if not undefined(case):
            cases.append(case)
    return cases


def matrix_cases(n: int, seed: int) -> list:
    rnd = random.Random(seed)

    def val():
        return rnd.choice([0.0, 1.0, -1.0, 0.5, 1e-30, 1e30, 45.0, 90.0, 180.0, rnd.uniform(-10, 10),
                           rnd.uniform(-1000, 1000), rnd.uniform(0, 180)])
    cases = []
    for _ in range(n):
        kind = rnd.choice(["gluPerspective", "gluLookAt", "gluPickMatrix", "gluOrtho2D"])
        args = [val() for _ in range(9 if kind == "gluLookAt" else 4)]
        if kind == "gluLookAt" and rnd.random() < 0.3:
            args[3:6] = args[0:3]
        if kind == "gluPickMatrix":
            args.append([rnd.randint(-5, 5), rnd.randint(-5, 5), rnd.randint(0, 800), rnd.randint(0, 600)])
        cases.append((kind, args))
    return cases


def _program(quads, mats) -> str:
    lines = []
    for kind, (normals, tex, orient, style), args in quads:
        lines.append(f"glu.gluQuadricNormals(q,{normals}); glu.gluQuadricTexture(q,{int(tex)}); "
                     f"glu.gluQuadricOrientation(q,{orient}); glu.gluQuadricDrawStyle(q,{style})")
        a = ",".join(f"D({v!r})" if isinstance(v, float) else str(v) for v in args)
        lines.append(f"shim.shim_mark(); glu.{_QFN[kind]}(q,{a})")
    for kind, args in mats:
        if kind == "gluPickMatrix":
            a = ",".join(f"D({v!r})" for v in args[:4]) + f",(ctypes.c_int*4)(*{args[4]!r})"
        else:
            a = ",".join(f"D({v!r})" for v in args)
        lines.append(f"shim.shim_mark(); glu.{kind}({a})")
    return "\n".join(lines) + "\n"


def _ours(quads, mats) -> list:
    out = []
    for kind, state, args in quads:
        rec = Recorder()
        q = Q.gluNewQuadric()
        Q.gluQuadricNormals(q, state[0])
        Q.gluQuadricTexture(q, state[1])
        Q.gluQuadricOrientation(q, state[2])
        Q.gluQuadricDrawStyle(q, state[3])
        with _backend.use(rec):
            getattr(Q, _QFN[kind])(q, *args)
        out.append(rec.lines)
    for kind, args in mats:
        rec = Recorder()
        with _backend.use(rec):
            getattr(M, kind)(*args)
        out.append(rec.lines)
    return out


def run(n: int = 400, seed: int = 1) -> tuple:
    """Compare ``n`` quadric and ``n`` matrix cases; returns (cases, mismatching case descriptions)."""
    quads, mats = quadric_cases(n, seed), matrix_cases(n, seed)
    with tempfile.TemporaryDirectory() as tmp:
        shim_c, shim_so = os.path.join(tmp, "shim.c"), os.path.join(tmp, "libglushim.so")
        with open(shim_c, "w") as f:
            f.write(_SHIM)
        subprocess.run(["cc", "-O1", "-shared", "-fPIC", "-o", shim_so, shim_c], check=True)
        prog, log = os.path.join(tmp, "prog.py"), os.path.join(tmp, "calls.log")
        with open(prog, "w") as f:
            f.write(_program(quads, mats))
        subprocess.run([sys.executable, "-c", _DRIVER, shim_so, log, prog], check=True)
        with open(log) as f:
            theirs = [chunk.splitlines() for chunk in f.read().split("MARK\n")[1:]]
    ours = _ours(quads, mats)
    cases = [("quadric",) + c for c in quads] + [("matrix",) + tuple(c) for c in mats]
    bad = [case for case, a, b in zip(cases, theirs, ours) if a != b]
    return len(cases), bad


def main() -> int:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 400
    seed = int(sys.argv[2]) if len(sys.argv) > 2 else 1
    total, bad = run(n, seed)
    print(f"GLU call streams: {total - len(bad)}/{total} identical to libGLU's")
    for case in bad[:10]:
        print("  differs:", case)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
