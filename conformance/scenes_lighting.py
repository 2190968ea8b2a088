"""Fixed-function lighting through the GL API: pygl_soft against Mesa llvmpipe, every pixel (issue 5).

Each case is a named GL call stream (:class:`Case`): a perspective view of
lit geometry -- gluSphere spheres, cubes (optionally textured, GL_MODULATE),
a tessellated two-sided sheet, a finely tessellated floor under spot lights
-- with the case's lights, light model and materials, then glReadPixels. The
stream is drawn by pygl_soft, its call log replayed on a fresh Mesa context
and the read-backs compared pixel by pixel (:func:`run_case`; figures as
:class:`conformance.scenes_quads.Figures`).

Families: directional and positional lights, attenuation, spot lights
(cutoff, exponent), several lights, local viewer, separate specular, two-
sided lighting (and with glFrontFace(GL_CW), culling, flat shading),
GL_COLOR_MATERIAL modes, glMaterial between glBegin/glEnd, GL_NORMALIZE and
GL_RESCALE_NORMAL under scaled modelviews, shininess 0 / 128, emission and
the light-model ambient, a textured lit cube, lit points and lines, and a
flipped (window-system) framebuffer.

Run as a script for the table: ``python -m conformance.scenes_lighting``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from pygl_soft.core import enums as E
from conformance.scenes_quads import run_stream, run_table

#: known inexact cases: id -> (figures, reason)
EXPECTED_FAILURES: dict = {}

SIZE = 64


@dataclass(frozen=True)
class Case:
    """One scene: ``body(g)`` sets the lighting state and draws, after the common set-up."""

    id: str
    body: Callable
    size: int = SIZE
    flip: bool = False


def _setup(g, case: Case):
    g.glViewport(0, 0, case.size, case.size)
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    g.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glClearColor(0.1, 0.1, 0.15, 1.0)
    g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)
    g.glEnable(E.GL_DEPTH_TEST)


def draw(g, case: Case) -> bytes:
    """Issue the case through ``g``; return the read-back."""
    _setup(g, case)
    case.body(g)
    return g.glReadPixels(0, 0, case.size, case.size, E.GL_RGBA, E.GL_UNSIGNED_BYTE)


def run_case(case: Case, keep_images: bool = False):
    """Draw ``case`` on pygl_soft, replay it on Mesa, compare; returns :class:`Figures` (and images)."""
    if case.flip:
        from conformance.scenes_window import run_stream_window

        return run_stream_window(lambda g: draw(g, case), (case.size, case.size), keep_images)
    return run_stream(lambda g: draw(g, case), (case.size, case.size), keep_images)


# ----------------------------------------------------------------------------------------------
# geometry

def _sphere(g, radius=1.0, slices=24, stacks=16):
    from pygl_soft import GLU

    q = GLU.gluNewQuadric()
    GLU.gluQuadricNormals(q, GLU.GLU_SMOOTH)
    GLU.gluSphere(q, radius, slices, stacks)
    GLU.gluDeleteQuadric(q)


_CUBE = (((0, 0, 1), ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1))),
         ((0, 0, -1), ((-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1))),
         ((0, 1, 0), ((-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1))),
         ((0, -1, 0), ((-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1))),
         ((1, 0, 0), ((1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1))),
         ((-1, 0, 0), ((-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1))))
_TC = ((0, 0), (1, 0), (1, 1), (0, 1))


def _cube(g, colors=False):
    g.glBegin(E.GL_QUADS)
    for f, (n, quad) in enumerate(_CUBE):
        g.glNormal3f(*n)
        if colors:
            g.glColor3f(0.3 + 0.1 * f, 0.9 - 0.12 * f, 0.2 + 0.13 * f)
        for tc, v in zip(_TC, quad):
            g.glTexCoord2f(*tc)
            g.glVertex3f(*v)
    g.glEnd()


def _sheet(g, n=8, wave=0.35):
    """A wavy sheet of triangle strips, normals from the surface (its back shows at the top)."""
    for j in range(n):
        g.glBegin(E.GL_TRIANGLE_STRIP)
        for i in range(n + 1):
            for jj in (j, j + 1):
                x, y = -1 + 2 * i / n, -1 + 2 * jj / n
                z = wave * math.sin(2.5 * x) * math.cos(2.0 * y)
                dzdx = wave * 2.5 * math.cos(2.5 * x) * math.cos(2.0 * y)
                dzdy = -wave * 2.0 * math.sin(2.5 * x) * math.sin(2.0 * y)
                g.glNormal3f(-dzdx, -dzdy, 1.0)
                g.glVertex3f(x, y, z)
        g.glEnd()


def _floor(g, n=12):
    g.glNormal3f(0, 1, 0)
    for j in range(n):
        g.glBegin(E.GL_QUAD_STRIP)
        for i in range(n + 1):
            x = -3 + 6 * i / n
            g.glVertex3f(x, -1, -1 - 10 * j / n)
            g.glVertex3f(x, -1, -1 - 10 * (j + 1) / n)
        g.glEnd()


def _texture(g):
    rng = np.random.default_rng(11)
    img = rng.integers(0, 256, (16, 16, 4), dtype=np.uint8)
    img[::4] = 255
    tex = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, tex)
    g.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 16, 16, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, img)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_LINEAR)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, E.GL_LINEAR)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE)
    g.glEnable(E.GL_TEXTURE_2D)


# ----------------------------------------------------------------------------------------------
# lighting set-ups

def _light0(g, pos=(1.0, 1.5, 2.0, 0.0), spec=True, shininess=20.0):
    g.glEnable(E.GL_LIGHTING)
    g.glEnable(E.GL_LIGHT0)
    g.glLightfv(E.GL_LIGHT0, E.GL_POSITION, pos)
    g.glLightfv(E.GL_LIGHT0, E.GL_AMBIENT, (0.1, 0.1, 0.12, 1.0))
    g.glLightfv(E.GL_LIGHT0, E.GL_DIFFUSE, (0.9, 0.85, 0.8, 1.0))
    g.glLightfv(E.GL_LIGHT0, E.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    g.glMaterialfv(E.GL_FRONT_AND_BACK, E.GL_AMBIENT, (0.3, 0.2, 0.2, 1.0))
    g.glMaterialfv(E.GL_FRONT_AND_BACK, E.GL_DIFFUSE, (0.8, 0.3, 0.25, 1.0))
    if spec:
        g.glMaterialfv(E.GL_FRONT_AND_BACK, E.GL_SPECULAR, (0.9, 0.9, 0.9, 1.0))
        g.glMaterialf(E.GL_FRONT_AND_BACK, E.GL_SHININESS, shininess)


def _at(g, z=-4.0, angle=0.0, axis=(0, 1, 0)):
    g.glTranslatef(0, 0, z)
    if angle:
        g.glRotatef(angle, *axis)


def _sphere_dir(g):
    _light0(g)
    _at(g)
    _sphere(g)


def _sphere_diffuse(g):
    _light0(g, spec=False)
    _at(g)
    _sphere(g)


def _sphere_positional(g):
    _light0(g, pos=(1.5, 1.0, -2.0, 1.0))
    _at(g)
    _sphere(g)


def _sphere_attenuated(g):
    g.glLightf(E.GL_LIGHT0, E.GL_CONSTANT_ATTENUATION, 0.5)
    g.glLightf(E.GL_LIGHT0, E.GL_LINEAR_ATTENUATION, 0.2)
    g.glLightf(E.GL_LIGHT0, E.GL_QUADRATIC_ATTENUATION, 0.05)
    _sphere_positional(g)


def _sphere_local_viewer(g):
    g.glLightModeli(E.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    _sphere_positional(g)


def _sphere_separate(g):
    g.glLightModeli(E.GL_LIGHT_MODEL_COLOR_CONTROL, E.GL_SEPARATE_SPECULAR_COLOR)
    _light0(g, shininess=8.0)
    _at(g)
    _sphere(g)


def _sphere_separate_textured(g):
    _texture(g)
    from pygl_soft import GLU

    g.glLightModeli(E.GL_LIGHT_MODEL_COLOR_CONTROL, E.GL_SEPARATE_SPECULAR_COLOR)
    _light0(g, shininess=8.0)
    _at(g, angle=30)
    q = GLU.gluNewQuadric()
    GLU.gluQuadricTexture(q, 1)
    GLU.gluSphere(q, 1.0, 20, 14)
    GLU.gluDeleteQuadric(q)


def _sphere_shiny(g):
    _light0(g, shininess=128.0)
    _at(g)
    _sphere(g)


def _sphere_emission(g):
    g.glLightModelfv(E.GL_LIGHT_MODEL_AMBIENT, (0.4, 0.3, 0.5, 1.0))
    _light0(g)
    g.glMaterialfv(E.GL_FRONT, E.GL_EMISSION, (0.1, 0.2, 0.05, 1.0))
    _at(g)
    _sphere(g)


def _three_lights(g):
    _light0(g)
    for i, (pos, dif) in enumerate((((-2, 0, 1, 1), (0.2, 0.5, 0.9, 1)), ((0, -2, -1, 0), (0.4, 0.9, 0.2, 1))), 1):
        g.glEnable(E.GL_LIGHT0 + i)
        g.glLightfv(E.GL_LIGHT0 + i, E.GL_POSITION, pos)
        g.glLightfv(E.GL_LIGHT0 + i, E.GL_DIFFUSE, dif)
        g.glLightfv(E.GL_LIGHT0 + i, E.GL_SPECULAR, (0.5, 0.5, 0.5, 1))
    _at(g)
    _sphere(g)


def _spot_floor(g):
    g.glEnable(E.GL_LIGHTING)
    g.glEnable(E.GL_LIGHT1)
    g.glLightfv(E.GL_LIGHT1, E.GL_POSITION, (0.0, 2.0, -5.0, 1.0))
    g.glLightfv(E.GL_LIGHT1, E.GL_DIFFUSE, (1.0, 0.9, 0.6, 1.0))
    g.glLightfv(E.GL_LIGHT1, E.GL_SPOT_DIRECTION, (0.2, -1.0, -0.3))
    g.glLightf(E.GL_LIGHT1, E.GL_SPOT_CUTOFF, 35.0)
    g.glLightf(E.GL_LIGHT1, E.GL_SPOT_EXPONENT, 12.0)
    _floor(g)


def _spot_sphere(g):
    _light0(g, pos=(0.0, 0.0, 0.0, 1.0))
    g.glLightfv(E.GL_LIGHT0, E.GL_SPOT_DIRECTION, (0.1, 0.05, -1.0))
    g.glLightf(E.GL_LIGHT0, E.GL_SPOT_CUTOFF, 12.0)
    g.glLightf(E.GL_LIGHT0, E.GL_SPOT_EXPONENT, 2.0)
    _at(g)
    _sphere(g)


def _back_light(g):
    # a second light from below, so that both sides of the tilted sheet show lit colours
    g.glEnable(E.GL_LIGHT1)
    g.glLightfv(E.GL_LIGHT1, E.GL_POSITION, (0.0, -1.0, 0.4, 0.0))
    g.glLightfv(E.GL_LIGHT1, E.GL_DIFFUSE, (0.5, 0.7, 1.0, 1.0))
    g.glLightfv(E.GL_LIGHT1, E.GL_SPECULAR, (0.6, 0.6, 1.0, 1.0))


def _two_side(g):
    g.glLightModeli(E.GL_LIGHT_MODEL_TWO_SIDE, 1)
    _light0(g)
    _back_light(g)
    g.glMaterialfv(E.GL_BACK, E.GL_DIFFUSE, (0.2, 0.4, 0.9, 1.0))
    g.glMaterialf(E.GL_BACK, E.GL_SHININESS, 5.0)
    _at(g, z=-3.2, angle=-65, axis=(1, 0.3, 0))
    _sheet(g)


def _two_side_cw(g):
    g.glFrontFace(E.GL_CW)
    _two_side(g)


def _two_side_separate(g):
    g.glLightModeli(E.GL_LIGHT_MODEL_COLOR_CONTROL, E.GL_SEPARATE_SPECULAR_COLOR)
    _two_side(g)


def _two_side_flat_cull(g):
    g.glShadeModel(E.GL_FLAT)
    g.glEnable(E.GL_CULL_FACE)
    g.glCullFace(E.GL_FRONT)
    _two_side(g)


def _two_side_clipped(g):
    g.glLightModeli(E.GL_LIGHT_MODEL_TWO_SIDE, 1)
    _light0(g)
    _back_light(g)
    g.glMaterialfv(E.GL_BACK, E.GL_DIFFUSE, (0.2, 0.4, 0.9, 1.0))
    _at(g, z=-1.6, angle=-70, axis=(1, 0.2, 0))
    g.glScalef(1.5, 1.5, 1.5)
    _sheet(g)


def _color_material(g):
    _light0(g)
    g.glEnable(E.GL_COLOR_MATERIAL)
    _at(g, angle=35, axis=(1, 1, 0))
    _cube(g, colors=True)


def _color_material_specular(g):
    _light0(g)
    g.glColorMaterial(E.GL_FRONT, E.GL_SPECULAR)
    g.glEnable(E.GL_COLOR_MATERIAL)
    g.glColor3f(0.2, 0.9, 0.4)
    _at(g)
    _sphere(g)


def _color_material_emission_const(g):
    _light0(g)
    g.glColor3f(0.3, 0.1, 0.2)
    g.glColorMaterial(E.GL_FRONT_AND_BACK, E.GL_EMISSION)
    g.glEnable(E.GL_COLOR_MATERIAL)
    _at(g)
    _sphere(g)


def _material_per_vertex(g):
    _light0(g)
    _at(g, angle=30, axis=(1, 1, 0))
    g.glBegin(E.GL_QUADS)
    for f, (n, quad) in enumerate(_CUBE):
        g.glNormal3f(*n)
        g.glMaterialfv(E.GL_FRONT, E.GL_DIFFUSE, (0.2 + 0.13 * f, 0.8 - 0.1 * f, 0.3, 1.0))
        g.glMaterialf(E.GL_FRONT, E.GL_SHININESS, 4.0 + 10 * f)
        for v in quad:
            g.glVertex3f(*v)
    g.glEnd()


def _normalize_scaled(g):
    _light0(g)
    _at(g)
    g.glScalef(0.5, 0.9, 0.7)
    g.glEnable(E.GL_NORMALIZE)
    _sphere(g, radius=1.4)


def _rescale_uniform(g):
    _light0(g)
    _at(g)
    g.glScalef(0.6, 0.6, 0.6)
    g.glEnable(E.GL_RESCALE_NORMAL)
    _sphere(g, radius=1.6)


def _unnormalized_scaled(g):
    _light0(g)
    _at(g)
    g.glScalef(0.5, 0.5, 0.5)
    _sphere(g, radius=2.0)


def _rotated_object_space(g):
    # directional light, rotation and translation only: Mesa lights in object space
    _light0(g)
    _at(g, angle=40, axis=(1, 2, 0.5))
    _cube(g)


def _textured_cube(g):
    _texture(g)
    _light0(g, pos=(0.5, 1.0, 1.0, 0.0))
    g.glMaterialfv(E.GL_FRONT_AND_BACK, E.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    _at(g, z=-4.5, angle=35, axis=(1, 1, 0))
    _cube(g)


def _lit_points_lines(g):
    _light0(g)
    _at(g)
    g.glPointSize(3.0)
    g.glBegin(E.GL_POINTS)
    for k in range(40):
        a = k * 0.4
        g.glNormal3f(math.cos(a), math.sin(a), 0.5)
        g.glVertex3f(math.cos(a) * (0.3 + k / 50), math.sin(a) * (0.3 + k / 50), 0)
    g.glEnd()
    g.glBegin(E.GL_LINE_STRIP)
    for k in range(30):
        a = k * 0.3
        g.glNormal3f(0, math.cos(a), math.sin(a))
        g.glVertex3f(-1.5 + k * 0.1, math.sin(a) * 0.8, 0.2)
    g.glEnd()


def _no_lights(g):
    g.glEnable(E.GL_LIGHTING)
    g.glLightModelfv(E.GL_LIGHT_MODEL_AMBIENT, (0.5, 0.6, 0.7, 1.0))
    _at(g)
    _sphere(g)


def _flipped(g):
    g.glLightModeli(E.GL_LIGHT_MODEL_TWO_SIDE, 1)
    _light0(g)
    _back_light(g)
    g.glMaterialfv(E.GL_BACK, E.GL_DIFFUSE, (0.2, 0.4, 0.9, 1.0))
    _at(g, z=-3.2, angle=-65, axis=(1, 0.3, 0))
    _sheet(g)


def _arrays_sphere(g):
    # glDrawElements with normal and colour arrays (GL_COLOR_MATERIAL), a latitude-longitude sphere
    _light0(g)
    g.glEnable(E.GL_COLOR_MATERIAL)
    _at(g, angle=20, axis=(1, 0, 0))
    st, sl = 10, 16
    th, ph = np.meshgrid(np.linspace(0, math.pi, st + 1), np.linspace(0, 2 * math.pi, sl + 1), indexing="ij")
    nrm = np.stack([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)], -1).reshape(-1, 3).astype(np.float32)
    col = np.concatenate([0.5 + 0.5 * nrm, np.ones((len(nrm), 1))], 1).astype(np.float32)
    idx = []
    for i in range(st):
        for j in range(sl):
            a, b = i * (sl + 1) + j, (i + 1) * (sl + 1) + j
            idx += [a, b, b + 1, a, b + 1, a + 1]
    g.glEnableClientState(E.GL_VERTEX_ARRAY)
    g.glEnableClientState(E.GL_NORMAL_ARRAY)
    g.glEnableClientState(E.GL_COLOR_ARRAY)
    g.glVertexPointer(3, E.GL_FLOAT, 0, nrm)
    g.glNormalPointer(E.GL_FLOAT, 0, nrm)
    g.glColorPointer(4, E.GL_FLOAT, 0, col)
    g.glDrawElements(E.GL_TRIANGLES, len(idx), E.GL_UNSIGNED_INT, np.array(idx, np.uint32))
    g.glDisableClientState(E.GL_COLOR_ARRAY)
    g.glDisableClientState(E.GL_NORMAL_ARRAY)
    g.glDisableClientState(E.GL_VERTEX_ARRAY)


def _display_list(g):
    lst = g.glGenLists(1)
    g.glNewList(lst, E.GL_COMPILE)
    _light0(g, pos=(-1.0, 2.0, 1.0, 0.0))
    g.glMaterialfv(E.GL_FRONT, E.GL_DIFFUSE, (0.3, 0.7, 0.4, 1.0))
    _cube(g)
    g.glEndList()
    _at(g, angle=30, axis=(1, 1, 0))
    g.glCallList(lst)


def _color_material_then_off(g):
    # the material keeps the last tracked colour after GL_COLOR_MATERIAL is disabled
    _light0(g)
    g.glEnable(E.GL_COLOR_MATERIAL)
    g.glColor3f(0.2, 0.3, 0.9)
    g.glDisable(E.GL_COLOR_MATERIAL)
    g.glColor3f(1.0, 0.0, 0.0)
    _at(g)
    _sphere(g)


def _two_side_lines(g):
    g.glPolygonMode(E.GL_FRONT_AND_BACK, E.GL_LINE)
    _two_side(g)


def _smooth_cube(g, two_side=True):
    # GL_QUADS with per-vertex normals (the corner directions): the colours vary across each quad,
    # so the triangle split of the quads shows (two-sided lighting takes the draw module's pipeline)
    if two_side:
        g.glLightModeli(E.GL_LIGHT_MODEL_TWO_SIDE, 1)
        g.glMaterialfv(E.GL_BACK, E.GL_DIFFUSE, (0.2, 0.4, 0.9, 1.0))
    _light0(g, pos=(0.5, 1.0, 1.0, 0.0))
    _at(g, z=-4.5, angle=35, axis=(1, 1, 0))
    g.glBegin(E.GL_QUADS)
    for _, quad in _CUBE:
        for v in quad:
            g.glNormal3f(*v)
            g.glVertex3f(*v)
    g.glEnd()


def _open_box(g):
    # a cube without its front face, seen from the front: the inside shows its back faces
    g.glLightModeli(E.GL_LIGHT_MODEL_TWO_SIDE, 1)
    _light0(g, pos=(0.3, 0.6, 1.0, 0.0))
    g.glMaterialfv(E.GL_BACK, E.GL_DIFFUSE, (0.9, 0.8, 0.2, 1.0))
    _at(g, z=-4.0, angle=20, axis=(1, 1, 0))
    g.glBegin(E.GL_QUADS)
    for n, quad in _CUBE[1:]:
        g.glNormal3f(*n)
        for v in quad:
            g.glVertex3f(*v)
    g.glEnd()


def _flat_sphere(g):
    g.glShadeModel(E.GL_FLAT)
    _sphere_dir(g)


def _single_color_with_color_sum(g):
    # lighting without separate specular: GL_COLOR_SUM and glSecondaryColor change nothing
    g.glEnable(E.GL_COLOR_SUM)
    g.glSecondaryColor3f(0.5, 0.0, 0.5)
    _sphere_dir(g)


def _translucent_fog(g):
    g.glEnable(E.GL_BLEND)
    g.glBlendFunc(E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)
    g.glEnable(E.GL_FOG)
    g.glFogi(E.GL_FOG_MODE, E.GL_LINEAR)
    g.glFogf(E.GL_FOG_START, 3.0)
    g.glFogf(E.GL_FOG_END, 6.0)
    _light0(g)
    g.glMaterialfv(E.GL_FRONT, E.GL_DIFFUSE, (0.3, 0.8, 0.4, 0.55))
    _at(g)
    _sphere(g)


# ----------------------------------------------------------------------------------------------
# the colour material and the attribute stack: when Mesa's vbo copies the current colour and the
# material into the context (core/vbo_exec.py, the one model of the vbo)

def _light0_settled(g):
    """:func:`_light0`, then its materials copied into the context and the vbo reset (a query, glFlush).

    Without it the glMaterial calls stay in Mesa's vbo and the next full flush copies them back over
    what the colour material wrote (which the scenes below would then not show).
    """
    _light0(g)
    g.glGetMaterialfv(E.GL_FRONT, E.GL_AMBIENT)
    g.glFlush()

def _cm_mode_change(g):
    # glColor reaches the material at the next flush, under the glColorMaterial mode of then: the
    # mode change flushes it into SPECULAR, the diffuse keeps what glEnable copied (the current white)
    _light0_settled(g)
    g.glColorMaterial(E.GL_FRONT, E.GL_DIFFUSE)
    g.glEnable(E.GL_COLOR_MATERIAL)
    g.glColor4f(0.3, 0.3, 0.7, 0.5)
    g.glColorMaterial(E.GL_FRONT, E.GL_SPECULAR)
    g.glDisable(E.GL_COLOR_MATERIAL)
    g.glColor3f(1.0, 0.0, 0.0)
    _at(g)
    _sphere(g)


def _cm_enable_copies(g):
    # glEnable(GL_COLOR_MATERIAL) copies the current colour into the material at once
    _light0_settled(g)
    g.glColor3f(0.2, 0.6, 0.3)
    g.glEnable(E.GL_COLOR_MATERIAL)
    g.glDisable(E.GL_COLOR_MATERIAL)
    g.glColor3f(1.0, 1.0, 1.0)
    _at(g)
    _sphere(g)


def _cm_mode_change_enabled(g):
    # glColorMaterial while enabled: the new components take the current colour at once (and keep it)
    _light0_settled(g)
    g.glEnable(E.GL_COLOR_MATERIAL)
    g.glColor3f(0.9, 0.5, 0.1)
    g.glColorMaterial(E.GL_FRONT_AND_BACK, E.GL_EMISSION)
    g.glColor3f(0.1, 0.1, 0.3)
    _at(g)
    _sphere(g)


def _push_current_lighting_material(g):
    # glPushAttrib(CURRENT | LIGHTING), glMaterial, glPopAttrib: the pop's FLUSH_CURRENT marks the group and
    # restores the old material, but the material stays in the vbo and comes back at the next flush
    _light0_settled(g)
    g.glPushAttrib(E.GL_CURRENT_BIT | E.GL_LIGHTING_BIT)
    g.glMaterialfv(E.GL_FRONT_AND_BACK, E.GL_DIFFUSE, (0.2, 0.3, 0.9, 1.0))
    g.glPopAttrib()
    _at(g)
    _sphere(g)


def _push_lighting_flushed_color(g):
    # a glColor inside a lighting push reaches the colour material at glShadeModel's flush; the pop
    # puts the pushed material back, the colour stays
    _light0_settled(g)
    g.glEnable(E.GL_COLOR_MATERIAL)
    g.glColor3f(0.3, 0.7, 0.4)
    g.glPushAttrib(E.GL_LIGHTING_BIT)
    g.glColor3f(0.9, 0.1, 0.1)
    g.glShadeModel(E.GL_FLAT)
    g.glPopAttrib()
    g.glDisable(E.GL_COLOR_MATERIAL)
    _at(g)
    _sphere(g)


def _push_current_keeps_material(g):
    # popping GL_CURRENT_BIT restores the colour, not the colour material it reached
    _light0_settled(g)
    g.glEnable(E.GL_COLOR_MATERIAL)
    g.glColor3f(0.3, 0.3, 0.7)
    g.glGetMaterialfv(E.GL_FRONT, E.GL_DIFFUSE)
    g.glPushAttrib(E.GL_CURRENT_BIT)
    g.glColor3f(0.9, 0.8, 0.1)
    g.glGetFloatv(E.GL_CURRENT_COLOR)
    g.glPopAttrib()
    g.glDisable(E.GL_COLOR_MATERIAL)
    _at(g)
    _sphere(g)


def _push_enable_color_material(g):
    # glEnable(GL_COLOR_MATERIAL) inside glPushAttrib(GL_ENABLE_BIT): the pop turns it off, the material
    # keeps the colour the enable copied
    _light0_settled(g)
    g.glColor3f(0.8, 0.7, 0.2)
    g.glPushAttrib(E.GL_ENABLE_BIT)
    g.glEnable(E.GL_COLOR_MATERIAL)
    g.glPopAttrib()
    g.glColor3f(0.0, 0.0, 1.0)
    _at(g)
    _sphere(g)


def _nested_set_and_back(g):
    # an outer group marked by a change made and undone after an inner pop: Mesa's flags restore it
    # (BLEND off again), where comparing values would not
    g.glBlendFunc(E.GL_ONE, E.GL_ONE)
    g.glPushAttrib(E.GL_ALL_ATTRIB_BITS)
    g.glPushAttrib(E.GL_CURRENT_BIT)
    g.glEnable(E.GL_BLEND)
    g.glPopAttrib()
    g.glDisable(E.GL_BLEND)
    g.glEnable(E.GL_BLEND)
    g.glPopAttrib()
    _sphere_dir(g)
    g.glLoadIdentity()
    g.glTranslatef(0.6, 0.3, -5.0)
    _sphere(g, 0.8)


def _matrix_mode_texture_pop(g):
    # glMatrixMode(GL_TEXTURE) marks GL_TRANSFORM_BIT even when it is the mode already: the outer pop
    # puts GL_MODELVIEW back, and the translation below moves the sphere
    g.glPushAttrib(E.GL_ALL_ATTRIB_BITS)
    g.glPushAttrib(E.GL_CURRENT_BIT)
    g.glMatrixMode(E.GL_TEXTURE)
    g.glPopAttrib()
    g.glMatrixMode(E.GL_TEXTURE)
    g.glPopAttrib()
    g.glTranslatef(-0.7, 0.0, 0.0)
    _sphere_dir(g)


def _draw_buffers_pop_other_fbo(g):
    # glPushAttrib(GL_COLOR_BUFFER_BIT) saves every draw buffer of the bound object; a pop with another
    # object bound gives that one the saved list (glDrawBuffers): the sphere lands in both attachments
    def fbo():
        fb = g.glGenFramebuffers(1)
        g.glBindFramebuffer(E.GL_FRAMEBUFFER, fb)
        for i in range(2):
            rb = g.glGenRenderbuffers(1)
            g.glBindRenderbuffer(E.GL_RENDERBUFFER, rb)
            g.glRenderbufferStorage(E.GL_RENDERBUFFER, E.GL_RGBA8, SIZE, SIZE)
            g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0 + i, E.GL_RENDERBUFFER, rb)
        depth = g.glGenRenderbuffers(1)
        g.glBindRenderbuffer(E.GL_RENDERBUFFER, depth)
        g.glRenderbufferStorage(E.GL_RENDERBUFFER, E.GL_DEPTH_COMPONENT24, SIZE, SIZE)
        g.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_DEPTH_ATTACHMENT, E.GL_RENDERBUFFER, depth)
        return fb

    fbo()
    g.glDrawBuffers(2, np.array([E.GL_COLOR_ATTACHMENT0 + 1, E.GL_COLOR_ATTACHMENT0], np.uint32))
    g.glPushAttrib(E.GL_COLOR_BUFFER_BIT)
    fbo()
    g.glClearColor(0.1, 0.1, 0.15, 1.0)  # marks the group (glClearColor always does)
    g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)  # the new object's first attachment only
    g.glPopAttrib()
    g.glClear(E.GL_DEPTH_BUFFER_BIT)
    _sphere_dir(g)
    g.glReadBuffer(E.GL_COLOR_ATTACHMENT0)  # the list's second buffer (restoring the first alone misses it)


def cases() -> list:
    """Every named lighting scene."""
    return [Case(*a) if isinstance(a, tuple) else a for a in (
        ("sphere-directional", _sphere_dir),
        ("sphere-diffuse-only", _sphere_diffuse),
        ("sphere-positional", _sphere_positional),
        ("sphere-attenuated", _sphere_attenuated),
        ("sphere-local-viewer", _sphere_local_viewer),
        ("sphere-separate-specular", _sphere_separate),
        ("sphere-separate-specular-textured", _sphere_separate_textured),
        ("sphere-shininess-128", _sphere_shiny),
        ("sphere-emission-model-ambient", _sphere_emission),
        ("sphere-three-lights", _three_lights),
        ("floor-spot-light", _spot_floor),
        ("sphere-spot-narrow", _spot_sphere),
        ("sheet-two-sided", _two_side),
        ("sheet-two-sided-cw", _two_side_cw),
        ("sheet-two-sided-separate", _two_side_separate),
        ("sheet-two-sided-flat-cull-front", _two_side_flat_cull),
        ("sheet-two-sided-clipped", _two_side_clipped),
        ("cube-color-material", _color_material),
        ("sphere-color-material-specular", _color_material_specular),
        ("sphere-color-material-emission-const", _color_material_emission_const),
        ("cube-material-per-vertex", _material_per_vertex),
        ("sphere-normalize-scaled", _normalize_scaled),
        ("sphere-rescale-normal", _rescale_uniform),
        ("sphere-unnormalized-scaled", _unnormalized_scaled),
        ("cube-object-space", _rotated_object_space),
        ("cube-textured-modulate", _textured_cube),
        ("points-lines-lit", _lit_points_lines),
        ("sphere-no-lights", _no_lights),
        ("sphere-arrays-color-material", _arrays_sphere),
        ("cube-display-list", _display_list),
        ("sphere-color-material-then-off", _color_material_then_off),
        ("sheet-two-sided-polygon-mode-line", _two_side_lines),
        ("cube-two-sided-quads-smooth", _smooth_cube),
        ("cube-one-sided-quads-smooth", lambda g: _smooth_cube(g, two_side=False)),
        ("box-two-sided-inside", _open_box),
        ("sphere-flat-shaded", _flat_sphere),
        ("sphere-single-color-color-sum", _single_color_with_color_sum),
        ("sphere-translucent-fog", _translucent_fog),
        ("points-lines-lit-separate-two-sided", lambda g: (
            g.glLightModeli(E.GL_LIGHT_MODEL_COLOR_CONTROL, E.GL_SEPARATE_SPECULAR_COLOR),
            g.glLightModeli(E.GL_LIGHT_MODEL_TWO_SIDE, 1), _lit_points_lines(g))),
        ("sphere-color-material-mode-change", _cm_mode_change),
        ("sphere-color-material-enable-copies", _cm_enable_copies),
        ("sphere-color-material-mode-change-enabled", _cm_mode_change_enabled),
        ("sphere-push-current-lighting-material", _push_current_lighting_material),
        ("sphere-push-lighting-flushed-color", _push_lighting_flushed_color),
        ("sphere-push-current-keeps-material", _push_current_keeps_material),
        ("sphere-push-enable-color-material", _push_enable_color_material),
        ("spheres-nested-set-and-back", _nested_set_and_back),
        ("sphere-matrix-mode-texture-pop", _matrix_mode_texture_pop),
        ("sphere-draw-buffers-pop-other-fbo", _draw_buffers_pop_other_fbo),
        Case("sphere-color-material-mode-change-window", _cm_mode_change, flip=True),
        Case("sphere-push-current-lighting-material-window", _push_current_lighting_material, flip=True),
        Case("sheet-two-sided-window", _flipped, flip=True),
        Case("box-two-sided-inside-window", _open_box, flip=True),
    )]


def main() -> int:
    """Print one line per case and the totals."""
    total, exact, bad = run_table(cases(), run_case, lambda fig: fig.exact != fig.pixels, EXPECTED_FAILURES)
    print(f"{exact}/{total} pixels exact; {len(bad)} inexact cases")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
